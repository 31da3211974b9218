# SPDX-License-Identifier: GPL-3.0-or-later
"""The report of `granulargas paper` (Peng & Ohta reproduced).

    python3 -m granulargas_analysis.paper report DIR --plan PLAN [--quick [--bands FILE] [--perturbed]] [--doc FILE]
    python3 -m granulargas_analysis.paper input-hash --plan PLAN [--doc FILE] [--exe GRANULARGAS]

`granulargas paper` runs the plan's sweeps into DIR (one folder per
campaign, paper.json) and then `report`. The full run derives the --quick
bands from its own runs (bands.py) into DIR/bands.json and, with --doc,
beside the document; --quick checks against bands.json beside its plan. The physics behind every rule, band
and verdict is docs/reproduction/findings.md (quoted as FINDINGS §N).
Energies are per disk, E = (m/2) T_g, with m = 2 as in the paper.
"""
