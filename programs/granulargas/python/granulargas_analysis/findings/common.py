# SPDX-License-Identifier: GPL-3.0-or-later
"""What every section of the findings shares: the runs of the findings' plan,
the lines a section prints, the paper's numbers and the seed-error format."""
import numpy as np

from ..paper.context import PAPER, paper_fit  # noqa: F401 (the sections' import point)
from ..stats import mean_err
from .views import campaign_runs

N0, PHI = 1024, 0.16


class Section:
    """The runs folder and the lines of one section (results/SECTION.txt)."""

    def __init__(self, folder):
        self.folder, self.lines = folder, []
        self.extra = {}  # other files of the section: name -> text

    def say(self, *a):
        self.lines.append(" ".join(str(x) for x in a))

    def runs(self, campaign, **params):
        return campaign_runs(self.folder, campaign, **params)

    def text(self):
        return "\n".join(self.lines) + "\n"


def fmt(v, digits=3):
    """'mean +- error (n)' over the finite values of v (the investigation's format)."""
    m, e, n = mean_err(v)
    return f"{m:.{digits}g} +- {e:.2g} ({n})"


def mean_cpu(runs):
    """Mean CPU seconds of one run (user + system of its own thread)."""
    return float(np.nanmean([r["cpu"] for r in runs])) if runs else float("nan")
