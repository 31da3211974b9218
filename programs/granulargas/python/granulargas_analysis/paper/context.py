# SPDX-License-Identifier: GPL-3.0-or-later
"""What every figure of the report shares: the paper's numbers, the runs of
the plan's campaigns, the table of headline quantities, the numbers --quick checks and
the report's sections and figures."""
import os

import numpy as np

from ..verdicts import Verdict
from .campaigns import campaign_runs

N0, PHI = 1024, 0.16
MASS = 2.0
PAPER = {"gamma_text": 2438.0, "fit": (505.045, 130.064, 0.635), "alpha": 0.49, "mu": 0.91, "E_inf": 1.21e-3,
         "A": 4.42e-4, "b": 0.38, "lambda": 0.65, "c0": 4.97e-3, "beta1": 1.39, "beta2": 1.40, "s0": 0.55}
FINDINGS = "reproduction/findings.md"


class Ctx:
    def __init__(self, d, quick):
        self.dir, self.quick = d, quick
        self.rows, self.checks, self.sections, self.figures, self.verdicts = [], [], [], {}, []
        self.figdir = os.path.join(d, "figures")
        self.bands = None  # the full run's --quick bands (bands.py), for the document
        self.shared = {}  # what one figure's analysis hands a later one (Fig. 11's delta takes Fig. 9's beta2)

    def runs(self, campaign, **params):
        """The finished runs of a campaign, as views (campaigns.py), those with the given values."""
        return campaign_runs(self.dir, campaign, **params)

    def first(self, campaigns, **params):
        """The runs of the first of these campaigns that has any with the given values."""
        for c in campaigns:
            r = self.runs(c, **params)
            if r:
                return r
        return []

    def row(self, quantity, paper, ours, theory_, length, verdict):
        self.rows.append((quantity, paper, ours, theory_, length, verdict))

    def verdict(self, what, ours, ref, **kw):
        """A verdict under the report's rule (verdicts.py): ours the per-seed values (or, with fit=True,
        one fit's (value, error)) against ref; its summary text, and the verdict kept for the rule's table."""
        v = Verdict(what, ours, ref, **kw)
        self.verdicts.append(v)
        return v.short()

    def check(self, what, value, campaigns, sanity=None):
        """A number --quick checks: value, the mean of per-seed values from the runs of these (quick)
        campaigns. Its band is the full run's (bands.py, bands.json). sanity: why the band is a sanity
        check (something other than the model's physics fixes the value), not a test of the physics."""
        self.checks.append({"what": what, "value": float(value), "campaigns": list(campaigns), "sanity": sanity})

    def text(self, title, paragraphs, fig=None, caption=None):
        self.sections.append((title, paragraphs, fig, caption))

    def save(self, f, name):
        os.makedirs(self.figdir, exist_ok=True)
        path = os.path.join(self.figdir, name + ".png")
        f.tight_layout()
        f.savefig(path, dpi=90)
        plt().close(f)
        return name + ".png"


def paper_fit(R):
    g0, g1, c = PAPER["fit"]
    return g0 + g1 / (R * R) ** c


def plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as p
    return p
