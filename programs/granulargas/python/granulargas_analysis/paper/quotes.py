# SPDX-License-Identifier: GPL-3.0-or-later
"""Every value of the paper the report quotes, where the paper gives it and
in what words, and what the report does with it: the list the quoted values
were checked against (Peng & Ohta, the text and the figure captions). Where
the report's use of a value rests on a reading of the paper rather than on
its words, the last column says so."""

QUOTES = [
    ("E_inf = 1.21e-3, A = 4.42e-4, b' = 0.38", "Fig. 1 caption",
     "'Best fit using Eq. (7) ... E(inf) = 1.21 x 10^-3, A = 4.42 x 10^-4 and b' = 0.38'; energy per particle "
     "(1/2) m <v^2> with m = 2; N = 1024, rho = 0.16, R = 0.8, 'starting from a random initial configuration'",
     "E(0) = E_inf + A = 1.652e-3 is our start 'from above'; the fit's window is not stated"),
    ("tau = 2.63", "Sec. III A",
     "'the relaxation time tau (= 2.63 in Fig. 1) is independent of the initial state'",
     "1/2.63 = 0.380, the caption's b'; the claim of independence is tested with two starts"),
    ("gamma0 = 505.045, gamma1 = 130.064, c = 0.635", "Fig. 2 caption; Sec. III B ('c ... about 0.63')",
     "gamma = gamma0 + gamma1/(1 - eps)^c, eps = 1 - R^2; Fig. 2(a) shows R = 0.5, 0.4, 0.3, 0.2",
     "2927 is this fit at R = 0.1 and 677.7 at R = 0.8; the fit's range of R is not stated beyond Fig. 2(a)'s "
     "curves, so R = 0.1 may lie outside it and R = 0.8 does"),
    ("gamma = 2438", "Sec. III C (Fig. 4(a))", "'The upper cutoff of frequency is f_max = 1024 and the collision "
     "rate gamma = 2438', R = 0.1", "compared with our rate over the first 20480 collisions after a random start "
     "(7 time units): an inference (FINDINGS §1), the paper does not say over which time"),
    ("'about every five collision events'", "Sec. II", "'The heating period of T = 0.002 corresponds to adding "
     "energy to the system about every five collision events for R = 0.1'", "gamma of about 5 / T = 2500: "
     "consistent with 2438; not a row"),
    ("alpha = 0.49 +- 0.01", "Sec. III C and Fig. 4 caption", "P(f) ~ f^-alpha of the places' coordinates, "
     "R = 0.1; 'there are 20,480 points in Fig. 3(b)', and Fig. 4(a) 'was obtained from the same process'",
     "20480-place windows"),
    ("Gaussian velocities", "Sec. III D, Fig. 5 caption", "'found to be Gaussian for all the cases'; Fig. 5: "
     "N = 4096, rho = 0.16, R = 0.6, bins of v^2 of 1.77e-5", "no number: compared through a2 and the kurtosis"),
    ("lambda = 0.65 +- 0.01, c0 = 4.97e-3", "Sec. III D; Fig. 6 caption", "T_g = c0 zeta^lambda, zeta = (dV^2/T)"
     "/(1 - R^2), 75 systems: dV = 0.001, 0.002, 0.003, 0.005, 0.008; T = 0.0001, 0.0005, 0.001; R = 0.10, 0.45, "
     "0.63, 0.77, 0.89; N = 1024", "the grid campaign is that grid"),
    ("about 20 sigma, 15 sigma", "Sec. III E", "C_rhorho 'for distance less than about 20 sigma ... positive'; "
     "'for distance above 15 sigma, the perpendicular velocity correlation is negative'; cells 'of about 5 sigma x "
     "5 sigma'; L about 70 sigma; C_ee: 'no correlation (too weak to detect, if any)'", "10 % allowed: read off "
     "a figure"),
    ("s0 = 0.55", "Fig. 8 caption", "elastic S_rho = -s0 + s1 k^2, N = 4096, rho = 0.16, s1 = 1.35e-6",
     "s1 compared in units of L^2 (L = 1, k in units of 1/L as in Fig. 9), and with the exclusion model the paper "
     "derives eq. (18) from"),
    ("beta1 = 1.39 +- 0.02, beta2 = 1.40 +- 0.04", "Fig. 9 caption", "R = 0.1, N = 4096, 'fits ... in the range "
     "of k from 2 pi to 100'", "the same k range, in units of 1/L"),
    ("beta1 = 1.42 +- 0.06 for every R", "Sec. III F", "'keep at a constant value irrespective of R'; beta2 'is "
     "dependent of the inelasticity'; 'the power-law scaling region becomes shorter as R increases'",
     "tested against R at N = 1024 and 4096"),
    ("mu = 0.91 +- 0.02", "Sec. III G", "P(dE) ~ dE^-mu at R = 0.1; the cutoff Delta from gamma int_0^Delta dE "
     "P(dE) d(dE) = dV^2/T; mu and Delta both fall as R rises; Fig. 10(a) a series at R = 0.1", "our fit range is "
     "FINDINGS §6's rule; Delta from that power law with the measured input rate (the paper's dV^2/T is, by its own "
     "Sec. II, only proportional to it)"),
    ("512 collisions per particle; crossover f ~ 100, about 60 T", "Sec. III H", "S(f) ~ f^-2 'in the high "
     "frequency regime', f^-(2 + beta) with beta close to 2 below; the regimes 'separated by f ~ 100 which "
     "corresponds to a time period of about 60 T'", "the record length; the period f = 100 means under each "
     "reading of f, against 60 T and against our own crossover"),
    ("slopes -4.17 and -1.97 (R = 0.1); -4.16 and -1.93 (R = 0.8)", "Fig. 11 caption (b), (c)",
     "'The two lines have slopes of -4.17 and -1.97 respectively'; (c) 'Same as (b) but for R = 0.8. The two "
     "lines have slopes of -4.16 and -1.93 respectively'", "low f -4.17 / -4.16, high f -1.97 / -1.93, from the "
     "text's order"),
    ("delta of about 1.4", "Sec. III H", "<v_k v_-k> ~ k^-delta, delta = (3 beta - 1)/(beta + 1); 'the velocity "
     "correlation displayed in Fig. 9 for R = 0.1 shows that delta of about 1.4'", "the delta row: the relation "
     "with our tracer's beta against our beta2"),
    ("C(t) linear in t", "Sec. III B, Fig. 2(a) caption", "the total number of collisions is linear with time for "
     "every R < 1; Fig. 2(a): N = 1024, rho = 0.16, R = 0.5, 0.4, 0.3, 0.2 from top to bottom, real time against C",
     "the rate over each half of the record"),
    ("20 collisions per particle, 20,480 points", "Sec. III B, Fig. 3 caption", "(a) a configuration at R = 0.2 "
     "with velocity arrows; (b) the middle point of each colliding pair over 20 collisions per particle, R = 0.1; "
     "no such clustering for the elastic system (R = 1)", "the first 20480 places after the burn-in; the elastic "
     "comparison is the undriven gas"),
    ("no negative minimum in C_par", "Sec. III E", "no negative minimum in C_par for r below half the system size "
     "(L about 70 sigma); both components long-ranged", "an interior minimum looked for in every run"),
    ("a typical trajectory", "Fig. 11(a) caption", "one marked particle, N = 1024, rho = 0.16, R = 0.1",
     "no number: a figure only"),
    ("robust to the input and the density", "Sec. IV", "the scaling results hold for other dV and T, for a "
     "non-periodic energy input, and at any density in the low-density regime", "the exponents at R = 0.1 with "
     "Poisson kicks and at phi = 0.08 and 0.32, against the paper's system"),
]


def quotes_section():
    tab = ["| value | where | the paper's words | how the report uses it |", "|---|---|---|---|"]
    tab += ["| " + " | ".join(q) + " |" for q in QUOTES]
    return ["Each value quoted above, against the paper's text and captions (re-read for this report; a value in "
            "the tables that is not here is ours or theory's):", "\n".join(tab)]
