/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Free cooling against kinetic theory: the homogeneous cooling state of one
 * species (Haff's law with Enskog's rate, van Noije and Ernst's a2), of a
 * binary mixture (Garzo and Dufty), of rough disks (Huthmann and
 * Zippelius; Luding, Huthmann, McNamara and Zippelius), and of viscoelastic
 * disks (Schwager and Poeschel). Runs are sampled every half collision per
 * disk, in "scaled time" tau = collisions per disk. */
#include <math.h>
#include <stdlib.h>

#include "kinetic_theory.h"
#include "report.h"

#define MAX_SAMPLES 4096

/* A cooling run sampled from tau_from to tau_to in steps of 0.5: the
 * samples' tau, t, the state of each species. */
typedef struct samples {
    int n;
    double tau[MAX_SAMPLES], t[MAX_SAMPLES];
    species_state st[MAX_SAMPLES];
} samples;

static void sample_cooling(gg_sim* sim, double tau_from, double tau_to, samples* out) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    run_check(gg_sim_get_config(sim, &c), "gg_sim_get_config");
    const int64_t step = c.n_particles / 4 > 0 ? c.n_particles / 4 : 1;  /* half a collision per disk */
    if (tau_from > 0) run_check(gg_sim_advance_collisions(sim, (int64_t)(tau_from * c.n_particles / 2)), "advance");
    out->n = 0;
    while (out->n < MAX_SAMPLES) {
        out->tau[out->n] = collisions_per_disk(sim);
        out->t[out->n] = time_of(sim);
        out->st[out->n] = state_of(sim);
        ++out->n;
        if (collisions_per_disk(sim) >= tau_to) break;
        run_check(gg_sim_advance_collisions(sim, step), "advance");
    }
}

static gg_config cooling_config(const scale* sc, double alpha, uint64_t seed) {
    return free_config(sc->n, 0.05, alpha, seed);
}

static samples* scratch(void) {
    static samples s;
    return &s;
}

/* -d ln T / d tau of one free-cooling run of n disks (phi = 0.05) over the window. */
static double cooling_slope(int64_t n, double alpha, uint64_t seed, double tau_from, double tau_to) {
    gg_config c = free_config(n, 0.05, alpha, seed);
    gg_sim* sim = NULL;
    run_check(gg_sim_create(&c, &sim), "gg_sim_create");
    samples* sm = scratch();
    sample_cooling(sim, tau_from, tau_to, sm);
    double lnT[MAX_SAMPLES];
    for (int k = 0; k < sm->n; ++k) lnT[k] = log(sm->st[k].T[0]);
    gg_sim_destroy(sim);
    return -slope_of(sm->tau, lnT, sm->n, NULL);
}

/* One species: per seed, the cooling per collision -d ln T / d tau, a2, and
 * Haff's coefficient d T^(-1/2) / dt over a window of the cooling state. */
static void hcs_point(FILE* out, const scale* sc, double alpha) {
    const int seeds = sc->seeds;
    const double rate0 = kt_cooling_per_collision(alpha, 0.0);
    /* From 3 collisions per disk (a2 has relaxed) until T has fallen e-fold,
       at most 12 more: the earliest cooling state, before the velocity
       correlations and the clustering instability grow (tests at N = 1000
       and 4000 showed the rate per collision drifting down after that, more
       in the larger box). */
    const double tau_from = 3.0, tau_to = tau_from + fmin(12.0, 1.0 / rate0) * (sc->quick ? 0.5 : 1.0);
    double cool[64], cool_small[64], a2[64], haff[64], cool_tiny[256];
    /* A box of N / 16 disks (250 of 4000, 11 mean free paths wide): about
       the shear instability's critical wavelength at R <= 0.8 (some 12 to
       17 mean free paths), so that it holds few or no growing vortex modes.
       Four times the seeds, the runs being short. */
    const int tiny_seeds = 4 * seeds <= 256 ? 4 * seeds : 256;
    const int64_t tiny_n = sc->n / 16 >= 16 ? sc->n / 16 : 16;
    for (int s = 0; s < tiny_seeds; ++s)
        cool_tiny[s] = cooling_slope(tiny_n, alpha, 3700 + (uint64_t)s, tau_from, tau_to);
    const double a2_theory = kt_hcs_a2(alpha, 2);
    double haff_theory = 0.0;
    for (int s = 0; s < seeds; ++s) {
        /* The same window in a box of a quarter of the disks: the same rate
           while both boxes hold many vortex modes (docs/mixtures.md). */
        cool_small[s] = cooling_slope(sc->n / 4, alpha, 3500 + (uint64_t)s, tau_from, tau_to);
        gg_config c = cooling_config(sc, alpha, 3000 + (uint64_t)s);
        gg_sim* sim = NULL;
        run_check(gg_sim_create(&c, &sim), "gg_sim_create");
        gg_config back;
        gg_config_default(&back, sizeof back);
        run_check(gg_sim_get_config(sim, &back), "gg_sim_get_config");
        samples* sm = scratch();
        sample_cooling(sim, tau_from, tau_to, sm);
        double lnT[MAX_SAMPLES], inv[MAX_SAMPLES], mean_a2 = 0.0;
        for (int k = 0; k < sm->n; ++k) {
            lnT[k] = log(sm->st[k].T[0]);
            inv[k] = 1.0 / sqrt(sm->st[k].T[0]);
            mean_a2 += sm->st[k].a2[0] / sm->n;
        }
        cool[s] = -slope_of(sm->tau, lnT, sm->n, NULL);
        a2[s] = mean_a2;
        haff[s] = slope_of(sm->t, inv, sm->n, NULL);
        /* d T^(-1/2) / dt = zeta / (2 sqrt T) = (n sigma chi sqrt(pi / m)) (1 - a2/16) zeta/omega. */
        const double n = (double)c.n_particles, chi = kt_chi_henderson(0.05);
        haff_theory = n * back.diameter * chi * sqrt(KT_PI / back.mass) * (1.0 - a2_theory / 16.0) *
                      kt_cooling_per_collision(alpha, a2_theory);
        gg_sim_destroy(sim);
    }
    char q[160], note[200];
    snprintf(q, sizeof q, "-d ln T / d tau, R = %.2g (tau %.0f to %.0f)", alpha, tau_from, tau_to);
    snprintf(note, sizeof note, "without a2: %.5g", rate0);
    row(out, q, estimate_of(cool, seeds), kt_cooling_per_collision(alpha, a2_theory), 0.01, note);
    snprintf(q, sizeof q, "the same, N = %lld", (long long)(sc->n / 4));
    row(out, q, estimate_of(cool_small, seeds), kt_cooling_per_collision(alpha, a2_theory), 0.01, "");
    snprintf(q, sizeof q, "the same, N = %lld", (long long)tiny_n);
    row(out, q, estimate_of(cool_tiny, tiny_seeds), kt_cooling_per_collision(alpha, a2_theory), 0.01,
        "a box of about the vortex instability's length");
    snprintf(q, sizeof q, "a2 of the cooling state, R = %.2g", alpha);
    /* a2 is small: its tolerance is absolute, 0.01 (the first Sonine order's error at moderate R). */
    row_abs(out, q, estimate_of(a2, seeds), a2_theory, 0.01, "");
    snprintf(q, sizeof q, "Haff: d T^(-1/2) / dt, R = %.2g (m = 1)", alpha);
    row(out, q, estimate_of(haff, seeds), haff_theory, 0.02, "Enskog, Henderson's chi");
}

static void mixture_cooling_point(FILE* out, const scale* sc, double m1) {
    const int seeds = sc->seeds;
    double ratio[64], theory = 0.0;
    for (int s = 0; s < seeds; ++s) {
        gg_config c = cooling_config(sc, 0.9, 4000 + (uint64_t)s);
        binary b = {sc->n, 0.05, 1.0, m1, 0.9, 0.0, 0.0};
        gg_sim* sim = make_binary(&b, &c);
        kt_mixture x;
        theory_of(sim, 0.9, &x);
        theory = kt_cooling_ratio(&x);
        samples* sm = scratch();
        sample_cooling(sim, 10.0, 30.0 * (sc->quick ? 0.5 : 1.0), sm);
        double r = 0.0;
        for (int k = 0; k < sm->n; ++k) r += sm->st[k].T[1] / sm->st[k].T[0] / sm->n;
        ratio[s] = r;
        gg_sim_destroy(sim);
    }
    char q[160];
    snprintf(q, sizeof q, "T_1 / T_0 in free cooling, m_1 / m_0 = %g (tau 10 to 30)", m1);
    row(out, q, estimate_of(ratio, seeds), theory, 0.03, "");
}

void section_cooling(FILE* out, const scale* sc) {
    fprintf(out,
            "\n## Free cooling: the homogeneous cooling state\n\n"
            "N = %lld equal disks (m = 1), phi = 0.05, no rotation, started at kT = 1e-3, sampled every "
            "half collision per disk (tau: collisions per disk). Per seed: the slope of ln T against tau "
            "(the cooling rate per collision, which no contact value enters), the mean a2 of the window, "
            "and the slope of T^(-1/2) against t (Haff's law T = T0 / (1 + t / t0)^2 makes it a constant, "
            "zeta / (2 sqrt T), with Enskog's frequency and Henderson's contact value). The window starts at "
            "3 collisions per disk (a2 has relaxed from 0) and ends where T has fallen e-fold (at most 12 "
            "more). Theory: zeta / omega = (1 - R^2)/2 (1 + 3 a2/16) / (1 - a2/16) with van Noije and "
            "Ernst's first-Sonine a2 in d = 2 (both re-derived here exactly, kinetic_theory.h; the a2^2 "
            "terms and a3 change the rate by less than 0.1 %% at R >= 0.5); both assume molecular chaos and "
            "a homogeneous gas. Where the rate falls below the theory (R <= 0.8), the missing energy loss "
            "is energy held in growing shear (vortex) flows, the onset of the clustering instability: the "
            "deficit does not depend on N once the box is larger than the instability's critical length "
            "(N = 1000 and 4000), and shrinks in a box of N / 16 disks, at about that length "
            "(docs/mixtures.md).\n\n",
            (long long)sc->n);
    fprintf(out, "| quantity | ours | theory | tolerance | verdict |\n|---|---|---|---|---|\n");
    const double alphas[5] = {0.95, 0.9, 0.8, 0.7, 0.5};
    for (int k = 0; k < 5; ++k) hcs_point(out, sc, alphas[k]);
    fprintf(out,
            "\n### A binary mixture cooling freely\n\n"
            "Half of each species, equal diameters, masses 1 : m_1, R = 0.9 for every pair, phi = 0.05; "
            "T_1 / T_0 averaged over tau from 10 to 30, against the cooling state of Garzo and Dufty at "
            "its Gaussian order (both species cool at one rate), derived in kinetic_theory.h.\n\n");
    fprintf(out, "| quantity | ours | theory | tolerance | verdict |\n|---|---|---|---|---|\n");
    const double masses[4] = {1.0, 2.0, 4.0, 10.0};
    for (int k = 0; k < 4; ++k) mixture_cooling_point(out, sc, masses[k]);
}
