# SPDX-License-Identifier: GPL-3.0-or-later
"""The analysis of granulargas outputs, shared by the program's figures, the
reproduction of Peng & Ohta (`granulargas paper`) and the findings
behind its verdicts.

    tables   the CSV tables of a run folder, read by their headers
    folders  run and sweep folders as Python objects
    stats    means and errors over seeds, verdicts, fits (the library's
             gg_fit_* through the granulargas binding where it has them)
    theory   kinetic theory the report compares with
    plot     a run's or sweep's figures (`granulargas` draws them after a run)
    paper    the paper's plan (sweep files) and its report
    findings the investigations (docs/reproduction/findings.md)

Installed with the program in share/granulargas/python; the program runs
it with that folder on PYTHONPATH (docs/program_outputs.md, "Figures").
"""
