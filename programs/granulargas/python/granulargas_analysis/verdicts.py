# SPDX-License-Identifier: GPL-3.0-or-later
"""The report's verdict rule, in one place, with the numbers each verdict
rests on, so that the report can state the rule, each row's allowance and
its reason, and flag the verdicts that sit near the threshold.

A comparison of ours (the mean over independent seeds, its standard error e)
with a reference value ref (the paper's, or theory's) agrees when

    |ours - ref| <= 2 sqrt(e^2 + e_sys^2 + e_ref^2 + (rel ref)^2)

e_sys: an error of ours that more seeds do not reduce (a fit range), e_ref:
the reference's own stated error, rel: an allowance for how precisely the
reference is known, given with its reason. Where a row gives neither e_ref
nor rel, rel is the rounding of the value as printed (half a unit of its
last digit).

A verdict is marginal when |ours - ref| lies within MARGIN of the threshold
on either side; the seeds that would decide it are the fewest n for which the
deviation, at the per-seed scatter measured, stands 2 standard errors clear
of the threshold (which itself shrinks with n).
"""
import math
import re

import numpy as np

MARGIN = 0.25
RULE = ("A verdict compares ours, the mean over independent seeds with its standard error e, with the reference "
        "value ref (the paper's or theory's): it is *agrees* when |ours - ref| <= 2 sqrt(e^2 + e_sys^2 + e_ref^2 + "
        "(rel ref)^2), else *disagrees*. Where the paper's value is one run's (b'), ours is also compared as one run: "
        "e is then a single run's spread about our mean, s sqrt(1 + 1/n) with s the per-seed standard deviation. "
        "e_sys is an error of ours that more seeds do not reduce (only the fit range "
        "of mu), e_ref the reference's own stated error (the paper's +-), rel an allowance for how precisely the "
        "reference is known, with its reason; where a row states neither, rel is the rounding of the value as the "
        "paper prints it (half a unit of its last digit). Where ours is one fit (lambda, c0, s0) e is that fit's "
        "error. A verdict is *marginal* when |ours - ref| is within 25 % of the threshold on either side (0.75 to "
        "1.25 of it); the seeds that would decide it are the fewest n for which the deviation, with the per-seed "
        "scatter measured here, stands two standard errors clear of the threshold, the threshold shrinking with n "
        "as e does (the deviation assumed to stay where it is).")


def rounding(printed):
    """Half a unit of the last digit of a number as printed ('1.21e-3' -> 0.005e-3), relative."""
    s = printed.strip().lower()
    mant, _, exp = s.partition("e")
    digits = len(mant.split(".")[1]) if "." in mant else 0
    step = 0.5 * 10.0 ** (-digits) * 10.0 ** (int(exp) if exp else 0)
    return abs(step / float(s))


def tolerance(e, c):
    return 2 * math.sqrt(e * e + c * c)


def seeds_to_decide(d, s, c, n, nmax=4096):
    """The fewest seeds n' >= 2 at which |d| stands 2 standard errors (s / sqrt(n')) clear of the
    threshold 2 sqrt(s^2/n' + c^2); None when no n' <= nmax does."""
    for k in range(2, nmax + 1):
        e = s / math.sqrt(k)
        if abs(abs(d) - tolerance(e, c)) >= 2 * e:
            return k
    return None


class Verdict:
    """One comparison: ours against ref, with the allowance and its reason."""

    def __init__(self, what, ours, ref, printed=None, ref_err=0.0, rel=None, why=None, sys_err=0.0, fit=False, single=False):
        if fit:
            m, e = ours
            n, s = None, float("nan")
        else:
            v = np.asarray([x for x in ours if x is not None and np.isfinite(x)], float)
            m, n = float(v.mean()) if len(v) else float("nan"), len(v)
            s = float(v.std(ddof=1)) if n > 1 else float("nan")
            e = s / math.sqrt(n) if n > 1 else 0.0
            if single and n > 1:
                e = s * math.sqrt(1 + 1 / n)  # one more run's spread about our mean
        self.what, self.m, self.e, self.n, self.s, self.ref = what, m, e, n, s, ref
        self.printed = printed if printed is not None else f"{ref:g}"
        if rel is None and ref_err:
            rel, why = 0.0, why or "the paper's stated error covers its precision"
        elif rel is None:
            rel, why = rounding(self.printed), why or f"the rounding of {self.printed} as printed"
        self.rel, self.why, self.ref_err, self.sys_err = rel, why or "", ref_err, sys_err
        self.c = math.sqrt(sys_err ** 2 + ref_err ** 2 + (rel * ref) ** 2)
        self.tol = tolerance(e if np.isfinite(e) else 0.0, self.c)
        self.d = m - ref
        self.q = abs(self.d) / self.tol if self.tol > 0 else math.inf
        self.agrees = abs(self.d) <= self.tol
        self.marginal = abs(self.q - 1) <= MARGIN
        self.single = single
        self.decide = None
        if self.marginal and n and n > 1 and s > 0 and not single:
            self.decide = seeds_to_decide(self.d, s, self.c, n)

    def word(self):
        return "agrees" if self.agrees else "disagrees"

    def seeds_text(self):
        if not self.marginal:
            return "-"
        if self.single:
            return "none: one run's spread, which more seeds do not narrow"
        if self.n is None:
            return "one fit: seeds enter only through a refit"
        if self.n < 2 or not self.s > 0:
            return "no per-seed scatter"
        if self.decide is None:
            return "more than 4096 seeds would decide it"
        if self.decide <= self.n:
            return f"decided at the {self.n} seeds here: the allowance sets the threshold"
        return f"about {self.decide} seeds would decide it (here {self.n})"

    def short(self):
        """The text in the summary table: 'agrees (+1.2 %)', with 'marginal' and the seeds when near."""
        dev = f"{(self.m / self.ref - 1) * 100:+.1f} %" if self.ref else f"{self.d:+.3g}"
        if self.single:
            dev = f"{self.printed} is {abs(self.d) / self.e:.1f} single-run sd from our mean" if self.e > 0 else dev
        if not self.marginal:
            return f"{self.word()} ({dev})"
        return f"marginal, {self.word()} ({dev}, {self.q:.2f} of the threshold; {self.seeds_text()})"

    def table_row(self):
        ours = f"{self.m:.5g} +- {self.e:.2g}" + (f" ({self.n})" if self.n else " (fit)")
        if self.single:
            ours += ", one run's spread"

        ref = self.printed + (f" +- {self.ref_err:.2g}" if self.ref_err else "")
        allow = f"{self.rel * 100:.2g} %: {self.why}" if self.rel else "none" + (f": {self.why}" if self.why else "")
        if self.sys_err:
            allow += f"; e_sys {self.sys_err:.2g}"
        q = f"{self.q:.2f}" if np.isfinite(self.q) else "- (no error, no allowance)"
        return [self.what, ours, ref, q, allow, self.word() + (" (marginal)" if self.marginal else ""),
                self.seeds_text()]


T95 = {2: 12.71, 3: 4.30}  # Student's t, two-sided 95 %, for 1 and 2 degrees of freedom


def few_seed_rows(rows):
    """The summary rows quoting a '+- e (n)' with n < 4: (quantity, sorted n's)."""
    out = []
    for r in rows:
        ns = sorted({int(x) for x in re.findall(r"\+- [0-9.e+-]+ \(([23])\)", r[2])})
        if ns:
            out.append((r[0], ns))
    return out


def rule_section(verdicts, rows=()):
    """The paragraphs and the table of every verdict the report gives."""
    tab = ["| comparison | ours | reference | deviation / threshold | allowance rel (reason) | verdict | "
           "seeds that would decide a marginal one |", "|---|---|---|---|---|---|---|"]
    for v in verdicts:
        tab.append("| " + " | ".join(x.replace("|", "/") for x in v.table_row()) + " |")
    marg = [v for v in verdicts if v.marginal]
    few = sorted({v.what for v in verdicts if v.n is not None and v.n < 4})
    paras = [RULE, "\n".join(tab),
             f"{len(marg)} of the {len(verdicts)} verdicts are marginal: " +
             ("; ".join(f"{v.what} ({v.word()}, {v.q:.2f})" for v in marg) if marg else "none") + "."]
    rows_few = few_seed_rows(rows)
    if few or rows_few:
        paras.append("Errors from fewer than 4 seeds: a standard error from n seeds is itself uncertain by about "
                     "1/sqrt(2(n - 1)) (71 % for 2 seeds, 50 % for 3), and a 95 % interval is "
                     f"{T95[2]:.1f} (2 seeds) or {T95[3]:.1f} (3 seeds) standard errors, not 2: such an error may be "
                     "several times too small. Verdicts resting on them: " + ("; ".join(few) if few else "none") +
                     ". Summary rows that quote such an error: " +
                     ("; ".join(f"{q} ({', '.join(str(n) for n in ns)} seeds)" for q, ns in rows_few)
                      if rows_few else "none") + ".")
    return paras
