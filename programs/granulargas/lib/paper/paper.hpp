// SPDX-License-Identifier: GPL-3.0-or-later
// `granulargas paper`: every figure of Peng & Ohta reproduced in one command.
// The plan (which runs, with which seeds) and the analysis live in
// share/granulargas_paper.py; this side runs the plan's jobs on all cores,
// each in its own process (`granulargas paper-job KIND key=value ...`) so
// that every job's CPU time is measured on its own (wait4), then hands the
// run folder to the analysis, which writes docs/reproduction.md and checks
// the headline numbers against their bands.
#pragma once

namespace ggp {

// `granulargas paper ...`; returns the exit code.
int cmd_paper(int argc, char** argv);
// `granulargas paper-job KIND key=value ...`: one job, JSON on stdout.
int cmd_paper_job(int argc, char** argv);

}  // namespace ggp
