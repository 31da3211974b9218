# SPDX-License-Identifier: GPL-3.0-or-later
"""The findings behind the report's verdicts (docs/reproduction/findings.md):
the investigation's analyses of the findings' plan, one module per question
on the report's statistics (granulargas_analysis.stats) and views of the runs
(paper/campaigns.py, findings/views.py).

    granulargas paper --plan docs/reproduction/findings/plan.toml -o findings \\
        --doc docs/reproduction/findings/results.md

runs the plan (its `report` is this module) and writes each section's
numbers to results/SECTION.txt beside results.md, their index;

    python3 -m granulargas_analysis.findings report findings --plan PLAN [--section q1 ...]

prints them from the runs (PYTHONPATH = share/granulargas/python).
"""
