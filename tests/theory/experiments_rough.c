/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rough disks and viscoelastic disks in free cooling, and the energy of
 * elastic rough disks (beta = +-1, R = 1), against kinetic theory. */
#include <math.h>
#include <stdlib.h>

#include "kinetic_theory.h"
#include "report.h"

/* R = T_rot / T_tr of the Gaussian theory at scaled time tau from R(0) = r0
 * (dR/dtau = 2B - (2C - A) R - B R^2, kinetic_theory.h), by RK4. */
static double rough_ratio_at(double e, double beta, double q, double r0, double tau) {
    const kt_rough k = kt_rough_coefficients(e, beta, q);
    double r = r0;
    const int steps = 20000;
    const double h = tau / steps;
    for (int s = 0; s < steps; ++s) {
#define F(x) (2.0 * k.b - (2.0 * k.c - k.a) * (x) - k.b * (x) * (x))
        const double k1 = F(r), k2 = F(r + 0.5 * h * k1), k3 = F(r + 0.5 * h * k2), k4 = F(r + h * k3);
#undef F
        r += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return r;
}

static void rough_point(FILE* out, const scale* sc, double beta) {
    const int seeds = sc->seeds;
    /* Until 12 collisions per disk: the ratio has reached its fixed point
       for beta >= 0 (relaxation in about 4), and T_tr has fallen about
       10-fold, before clustering (the same ratios at N = 1000 and 4000). */
    const double e = 0.9, q = 0.5, tau_end = 12.0 * (sc->quick ? 0.5 : 1.0);
    double at_end[64], plateau[64], cool[64];
    for (int s = 0; s < seeds; ++s) {
        gg_config c = free_config(sc->n, 0.05, e, 5000 + (uint64_t)s);
        c.tangential_restitution = beta;
        c.inertia = q;
        gg_sim* sim = NULL;
        run_check(gg_sim_create(&c, &sim), "gg_sim_create");
        const species_state first = state_of(sim);
        const int64_t step = c.n_particles / 4;
        double sum = 0.0, taus[256], lnT[256];
        int k = 0;
        while (collisions_per_disk(sim) < tau_end) {
            run_check(gg_sim_advance_collisions(sim, step), "advance");
            const species_state st = state_of(sim);
            const double tau = collisions_per_disk(sim);
            if (tau >= 2.0 * tau_end / 3.0 && k < 256) {
                sum += st.T_rot[0] / st.T[0];
                taus[k] = tau;
                lnT[k++] = log(st.T[0]);
            }
            at_end[s] = st.T_rot[0] / st.T[0];
        }
        (void)first;
        plateau[s] = sum / k;
        cool[s] = -slope_of(taus, lnT, k, NULL);
        gg_sim_destroy(sim);
    }
    const double r_ode = rough_ratio_at(e, beta, q, 1.0, tau_end), r_star = kt_rough_ratio(e, beta, q);
    const kt_rough k = kt_rough_coefficients(e, beta, q);
    char qn[160], note[160];
    snprintf(qn, sizeof qn, "T_rot / T_tr at tau = %.0f, beta = %+.2g (from 1)", tau_end, beta);
    snprintf(note, sizeof note, "the theory's time evolution; its fixed point is %.4g", r_star);
    row(out, qn, estimate_of(at_end, seeds), r_ode, 0.05, note);
    if (fabs(r_ode - r_star) < 0.02 * r_star) {
        snprintf(qn, sizeof qn, "T_rot / T_tr, cooling state, beta = %+.2g (tau %.0f to %.0f)", beta,
                 2.0 * tau_end / 3.0, tau_end);
        row(out, qn, estimate_of(plateau, seeds), r_star, 0.05, "");
        snprintf(qn, sizeof qn, "-d ln T_tr / d tau, same window, beta = %+.2g", beta);
        row(out, qn, estimate_of(cool, seeds), k.a - k.b * r_star, 0.05, "A - B T_rot/T_tr");
    }
}

void section_rough(FILE* out, const scale* sc) {
    fprintf(out,
            "\n## Rough disks cooling freely\n\n"
            "N = %lld equal rough disks, q = I / (m r^2) = 1/2, normal restitution 0.9, phi = 0.05, started "
            "with T_rot = T_tr (kT = 1e-3); the ratio R = T_rot / T_tr is read every half collision per disk, "
            "until 12 (T_tr has then fallen about 10-fold; tests at N = 1000 and 4000 gave the same ratios). "
            "Theory: the Gaussian (Huthmann-Zippelius) closure written for 2D in kinetic_theory.h, "
            "dR/dtau = 2B - (2C - A) R - B R^2 with A = (1 - e^2)/2 + eta (1 - eta), B = eta^2 / q, "
            "C = (eta / q)(1 - eta / q), eta = q (1 + beta) / (2 (1 + q)): its value at the same tau from R = 1, "
            "and, where the run has reached it, its fixed point and the cooling rate A - B R there. The "
            "coefficients are derived here in 2D (Luding et al.'s text could not be read here), checked by "
            "Monte Carlo of the rough collision and by equipartition for beta = 1, e = 1 (test_kinetic_theory). "
            "Tolerance 5 %%: the Gaussian closure neglects the correlation of spins with velocities and the "
            "spins' non-Gaussianity; both were measured largest at beta = 0, where the ratio deviates most "
            "(docs/mixtures.md).\n\n",
            (long long)sc->n);
    fprintf(out, "| quantity | ours | theory | tolerance | verdict |\n|---|---|---|---|---|\n");
    const double betas[6] = {-0.8, -0.5, 0.0, 0.5, 0.8, 1.0};
    for (int k = 0; k < 6; ++k) rough_point(out, sc, betas[k]);
}

/* The Gaussian theory of viscoelastic cooling, integrated: one disk loses
 * (omega / 2) (m / 4) <(1 - e(g)^2) g^2> per unit time, g the normal impact
 * speed, distributed as (g / s^2) exp(-g^2 / (2 s^2)) over collisions,
 * s^2 = 2 T / m; omega Enskog's. T at the times lt (log t), from T0 at t = 0. */
static void viscoelastic_theory(double n, double sigma, double chi, double m, double delta, double T0,
                                const double* lt, int count, double* lT) {
    double T = T0, t = 0.0;
    for (int k = 0; k < count; ++k) {
        const double target = exp(lt[k]);
        while (t < target) {
            const double s2 = 2.0 * T / m, s = sqrt(s2);
            double loss = 0.0;
            const int points = 400;
            for (int q = 1; q <= points; ++q) {
                const double g = 10.0 * s * (q - 0.5) / points, e = gg_viscoelastic_restitution(g, delta);
                loss += (1.0 - e * e) * g * g * (g / s2) * exp(-g * g / (2.0 * s2)) * (10.0 * s / points);
            }
            const double omega = 2.0 * n * sigma * chi * sqrt(KT_PI * T / m);
            const double rate = 0.5 * omega * 0.25 * m * loss / T;  /* -d ln T / dt */
            const double dt = fmin(0.01 / rate, target - t);
            T *= exp(-rate * dt);
            t += dt;
        }
        lT[k] = log(T);
    }
}

/* The exponent of T(t) over the last decade of a viscoelastic run of n
 * disks, per seed; the Gaussian theory's over the same times in *theory. */
static void viscoelastic_runs(const scale* sc, int64_t n, int seeds, double delta, double t_end, double* exponent,
                              double* theory) {
    for (int s = 0; s < seeds; ++s) {
        gg_config c = free_config(n, 0.05, 1.0, 6000 + (uint64_t)s);
        c.restitution_law = GG_RESTITUTION_VISCOELASTIC;
        c.viscoelastic_delta = delta;
        gg_sim* sim = NULL;
        run_check(gg_sim_create(&c, &sim), "gg_sim_create");
        double lt[64], lT[64];
        int k = 0;
        for (double t = t_end / 10.0; t <= t_end * (1.0 + 1e-9) && k < 64; t *= pow(10.0, 1.0 / 16.0)) {
            run_check(gg_sim_advance_until(sim, t), "advance");
            lt[k] = log(t);
            lT[k++] = log(state_of(sim).T[0]);
        }
        exponent[s] = slope_of(lt, lT, k, NULL);
        if (s == 0 && theory) {
            gg_config back;
            gg_config_default(&back, sizeof back);
            run_check(gg_sim_get_config(sim, &back), "gg_sim_get_config");
            double lT_theory[64];
            viscoelastic_theory((double)c.n_particles, back.diameter, kt_chi_henderson(0.05), 1.0, delta, c.init_kT, lt,
                                k, lT_theory);
            *theory = slope_of(lt, lT_theory, k, NULL);
        }
        gg_sim_destroy(sim);
    }
    (void)sc;
}

void section_viscoelastic(FILE* out, const scale* sc) {
    const int seeds = sc->seeds < 4 ? sc->seeds : 4;
    const double delta = 0.15, t_end = (sc->quick ? 400.0 : 8000.0) * sc->length;
    double exponent[64], small[64], theory_exponent = 0.0;
    viscoelastic_runs(sc, sc->n, seeds, delta, t_end, exponent, &theory_exponent);
    viscoelastic_runs(sc, sc->n / 4, seeds, delta, t_end, small, NULL);
    fprintf(out,
            "\n## Viscoelastic disks cooling freely\n\n"
            "N = %lld disks, phi = 0.05, the viscoelastic law e(g) = 1 - C1 delta g^(1/5) + C2 delta^2 g^(2/5) "
            "with delta = %g (e of about 0.9 at the initial thermal speed, kT = 1e-3); the exponent of "
            "T(t) fitted on the last decade of the run (t from %g to %g, about 1000 initial cooling times), "
            "against Schwager and Poeschel's late-time T ~ t^(-5/3) (with 1 - e proportional to g^(1/5), "
            "d T / dt proportional to -T^(8/5) in any dimension, derived here; their prefactors were not "
            "checked against their text). "
            "Tolerance 3 %%: at the end of a finite run the exponent still approaches -5/3 (the second-order "
            "term of e(g) and t0 / t), so the second row compares with the Gaussian (Enskog) theory's own "
            "T(t), integrated with the same law over the same times.\n\n",
            (long long)sc->n, delta, t_end / 10.0, t_end);
    fprintf(out, "| quantity | ours | theory | tolerance | verdict |\n|---|---|---|---|---|\n");
    row(out, "d ln T / d ln t, last decade", estimate_of(exponent, seeds), -5.0 / 3.0, 0.03,
        "Haff's constant-e law would give -2");
    row(out, "the same, against the Gaussian theory integrated over the run (same window)", estimate_of(exponent, seeds),
        theory_exponent, 0.03, "Enskog's frequency, e(g) averaged over the impacts");
    char q[120];
    snprintf(q, sizeof q, "the same, N = %lld", (long long)(sc->n / 4));
    row(out, q, estimate_of(small, seeds), theory_exponent, 0.03, "a quarter of the box's area");
}

/* Elastic rough or smooth disks (and a mixture) conserve the total kinetic
 * energy, translational plus rotational: the relative change over a run. */
static double energy_drift(const scale* sc, double beta, int mixture, uint64_t seed) {
    gg_config c = free_config(1000, 0.3, 1.0, seed);
    c.tangential_restitution = beta;
    gg_sim* sim = NULL;
    if (mixture) {
        binary b = {1000, 0.3, 1.4, 4.0, 1.0, 0.0, 0.0};
        sim = make_binary(&b, &c);
    } else {
        run_check(gg_sim_create(&c, &sim), "gg_sim_create");
    }
    const double e0 = total_energy(sim);
    run_check(gg_sim_advance_collisions(sim, sc->quick ? 100000 : 1000000), "advance");
    const double drift = fabs(total_energy(sim) - e0) / e0;
    gg_sim_destroy(sim);
    return drift;
}

void section_conservation(FILE* out, const scale* sc) {
    fprintf(out,
            "\n## Energy of elastic rough disks\n\n"
            "1000 disks at phi = 0.3, R = 1, %d collisions: the relative change of the kinetic energy, "
            "translational plus rotational (gg_stats rotational_energy), worst over the seeds. beta = +1 "
            "reverses the contact points' tangential velocity, beta = -1 leaves it (smooth): both conserve "
            "energy exactly; what remains is round-off.\n\n",
            sc->quick ? 100000 : 1000000);
    fprintf(out, "| quantity | ours | exact | bound | verdict |\n|---|---|---|---|---|\n");
    const struct {
        const char* name;
        double beta;
        int mixture;
    } cases[] = {{"beta = +1, one species", 1.0, 0},
                 {"beta = -1, one species", -1.0, 0},
                 {"beta = +1, binary 1 : 1.4, masses 1 : 4", 1.0, 1},
                 {"beta = -1, binary 1 : 1.4, masses 1 : 4", -1.0, 1}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        double worst = 0.0;
        for (int s = 0; s < sc->seeds; ++s)
            worst = fmax(worst, energy_drift(sc, cases[k].beta, cases[k].mixture, 7000 + (uint64_t)s));
        bound_row(out, cases[k].name, worst, 1e-10, sc->seeds, "");
    }
}
