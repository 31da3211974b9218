/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mixtures against kinetic theory: elastic equipartition and Enskog's
 * collision rates per pair of species; the temperature ratio of a binary
 * mixture driven by kicks (Barrat-Trizac, Pagnani-Marconi-Puglisi) and of
 * one cooling freely (Garzo-Dufty). */
#include <math.h>
#include <stdlib.h>

#include "granulargas/measure.h"
#include "kinetic_theory.h"
#include "report.h"

static gg_measure* species_measure(gg_sim* sim, double interval, double from) {
    gg_measure_def d;
    run_check(gg_measure_def_default(&d, GG_MEASURE_SPECIES, sizeof d), "gg_measure_def_default");
    d.interval = interval;
    d.fit_min = from;
    gg_measure* m = NULL;
    run_check(gg_measure_create(sim, &d, &m), "gg_measure_create");
    return m;
}

static void get(const gg_measure* m, const char* name, double* out, int64_t capacity) {
    int64_t len = 0;
    run_check(gg_measure_get(m, name, out, capacity, &len), name);
}

/* Elastic: species 1 starts four times hotter; after relaxation the ratio
 * and the rates per pair, against equipartition and Enskog. */
static void elastic_point(FILE* out, const scale* sc, double phi, int first) {
    const int seeds = sc->seeds;
    double ratio[64], rate[4][64];
    for (int s = 0; s < seeds; ++s) {
        gg_config c;
        gg_config_default(&c, sizeof c);
        c.drive = GG_DRIVE_NONE;
        c.rotation_max = 0.0;
        c.seed = 1000 + (uint64_t)s;
        c.init_positions = phi > 0.35 ? GG_INIT_COMPRESSED : GG_INIT_RANDOM;
        binary b = {sc->n, phi, 1.4, 4.0, 1.0, 0.0, 0.0};
        gg_sim* sim = make_binary(&b, &c);
        scale_species(sim, 1, 2.0);
        kt_mixture x;
        theory_of(sim, b.alpha, &x);
        /* An elastic gas exchanges energy between the species in a few
         * collisions per disk: measure from 20 to 20 + 60 of them. */
        const double per = 2.0 * kt_rate(&x, (double[]){1e-3, 1e-3}, 0, 0);
        const double t_relax = 20.0 / per, t_run = 60.0 * sc->length / per;
        gg_measure* m = species_measure(sim, 0.5 / per, t_relax);
        run_check(gg_sim_advance_time(sim, t_relax + t_run), "advance");
        double r[2], T[2], nu[4];
        get(m, "T_ratio", r, 2);
        get(m, "T_mean", T, 2);
        get(m, "collision_rate", nu, 4);
        ratio[s] = r[1];
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) rate[2 * i + j][s] = nu[2 * i + j] / kt_rate(&x, T, i, j);
        gg_measure_destroy(m);
        gg_sim_destroy(sim);
    }
    char q[160];
    const double tol = phi < 0.2 ? 0.01 : phi < 0.4 ? 0.02 : 0.05;
    if (first) {
        snprintf(q, sizeof q, "T_1 / T_0, elastic, m_1 / m_0 = 4, phi = %.2g, started at 4", phi);
        row(out, q, estimate_of(ratio, seeds), 1.0, 0.0, "equipartition");
    }
    /* nu_10 = nu_01 N_0 / N_1: with N_0 = N_1 the same number, not shown. */
    const char* pair[4] = {"0-0", "0-1", "1-0", "1-1"};
    for (int k = 0; k < 4; ++k) {
        if (k == 2) continue;
        snprintf(q, sizeof q, "nu_%s / Enskog, phi = %.2g", pair[k], phi);
        row(out, q, estimate_of(rate[k], seeds), 1.0, tol, "");
    }
}

void section_mixtures(FILE* out, const scale* sc) {
    fprintf(out, "\n## Elastic binary mixture\n\n"
                 "N = %lld disks, half of each species, diameters 1 : 1.4, masses 1 : 4, R = 1, no drive; "
                 "species 1 starts four times hotter than species 0 (velocities scaled by 2), and the "
                 "measurement (GG_MEASURE_SPECIES) starts after 20 collisions per disk, for 60 more. Enskog's "
                 "rate of one disk of species i with disks of species j, nu_ij = n_j chi_ij sigma_ij "
                 "sqrt(2 pi (T_i/m_i + T_j/m_j)), with Jenkins and Mancini's contact values chi_ij and the "
                 "run's own mean temperatures. Tolerances: what Enskog with these contact values is allowed "
                 "(1 %% at phi = 0.1, 2 %% at 0.3, 5 %% at 0.5, where velocity correlations and the contact "
                 "value's own error grow).\n\n",
            (long long)sc->n);
    fprintf(out, "| quantity | ours | theory | tolerance | verdict |\n|---|---|---|---|---|\n");
    elastic_point(out, sc, 0.1, 1);
    elastic_point(out, sc, 0.3, 1);
    elastic_point(out, sc, 0.5, 0);
}

/* A binary driven by kicks every T_k of amplitudes dV_0, dV_1: T_1 / T_0 and
 * T_0 in the steady state against the Gaussian theory with the same energy
 * input per disk, P_i = m_i dV_i^2 / (3 T_k). */
static void driven_point(FILE* out, const scale* sc, double m1, int equal_power) {
    const int seeds = sc->seeds;
    const double tk = 0.001, dv0 = 0.002, dv1 = equal_power ? dv0 / sqrt(m1) : dv0;
    double ratio[64], t0[64], theory[2] = {0, 0};
    for (int s = 0; s < seeds; ++s) {
        gg_config c;
        gg_config_default(&c, sizeof c);
        c.rotation_max = 0.0;
        c.kick_period = tk;
        c.kick_amplitude = dv0;
        c.seed = 2000 + (uint64_t)s;
        binary b = {sc->n, 0.1, 1.0, m1, 0.9, dv0, dv1};
        gg_sim* sim = make_binary(&b, &c);
        kt_mixture x;
        theory_of(sim, b.alpha, &x);
        const double power[2] = {dv0 * dv0 / (3.0 * tk), m1 * dv1 * dv1 / (3.0 * tk)};
        kt_driven_binary(&x, power, theory);
        gg_measure* m = species_measure(sim, 0.5, 20.0);
        run_check(gg_sim_advance_time(sim, 20.0 + 100.0 * sc->length), "advance");
        double r[2], T[2];
        get(m, "T_ratio", r, 2);
        get(m, "T_mean", T, 2);
        ratio[s] = r[1];
        t0[s] = T[0];
        gg_measure_destroy(m);
        gg_sim_destroy(sim);
    }
    char q[200];
    snprintf(q, sizeof q, "T_1 / T_0, m_1 / m_0 = %g, %s", m1,
             equal_power ? "equal energy input per disk" : "equal kick amplitude");
    row(out, q, estimate_of(ratio, seeds), theory[1] / theory[0], 0.03, "");
    snprintf(q, sizeof q, "T_0 (m_0 = 1), same runs");
    row(out, q, estimate_of(t0, seeds), theory[0], 0.03, "");
}

void section_driven(FILE* out, const scale* sc) {
    fprintf(out,
            "\n## Driven binary mixture: the temperature ratio\n\n"
            "N = %lld disks, half of each species, equal diameters, phi = 0.1, R = 0.9 for every pair, no "
            "rotation; kicks every T_k = 0.001 (a few hundred per collision time, each a few per cent of the "
            "thermal speed: close to the white noise of the theories), species 0 with dV_0 = 0.002. The "
            "theory is that of Barrat and Trizac and of Pagnani, Marconi and Puglisi at its Gaussian order, "
            "as derived in tests/theory/kinetic_theory.h (their text could not be read here): each species "
            "gains P_i per disk and per unit time from the noise and loses what Enskog's collisions with "
            "Gaussian velocities take, P_i = loss_i(T_0, T_1). Their white noise and our kicks put in the "
            "same mean energy per unit time, P_i = m_i dV_i^2 / (3 T_k), exactly (a kick is independent of "
            "the velocity it meets); the centre-of-mass removal takes back O(1/N) of it. Two drives: the "
            "same energy input per disk (dV_1 = dV_0 / sqrt(m_1), P_0 = P_1, the case the comparison is "
            "made for), and the same kick amplitude (P_i proportional to m_i). Measured from t = 20 for 100 "
            "time units (about 400 collisions per disk). Tolerance 3 %%: the Gaussian order neglects a2.\n\n",
            (long long)sc->n);
    fprintf(out, "| quantity | ours | theory | tolerance | verdict |\n|---|---|---|---|---|\n");
    const double masses[4] = {1.0, 2.0, 4.0, 10.0};
    for (int k = 0; k < 4; ++k) driven_point(out, sc, masses[k], 1);
    for (int k = 1; k < 4; ++k) driven_point(out, sc, masses[k], 0);
}
