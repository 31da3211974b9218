// SPDX-License-Identifier: GPL-3.0-or-later
// `granulargas paper`: every figure of Peng & Ohta reproduced in one
// command. The plan (paper/plan.hpp) is a list of sweep files of the
// program's own format; their runs go through the sweeps' own runner, pool
// and MPI distribution (sweep/sweep.hpp: run_sweeps), costliest first,
// into one folder per campaign with the sweeps' own outputs, and the
// program's Python package (granulargas_analysis.paper) writes the report
// and checks the headline numbers against their bands.
#pragma once

namespace ggp {

// `granulargas paper ...`; returns the exit code.
int cmd_paper(int argc, char** argv);

}  // namespace ggp
