/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The theory of docs/kinetic_theory.md (tests/theory/kinetic_theory.h) in
 * the limits that can be checked without the papers, and two short runs of
 * free cooling against it: Haff's cooling per collision, and the TC model
 * and the viscoelastic law keeping a strongly inelastic gas from collapse. */
#include "support/test_support.h"
#include "theory/kinetic_theory.h"

static void assert_close(double a, double b, double tol) {
    if (!(fabs(a - b) <= tol * fmax(1.0, fabs(b)))) fail_msg("%.17g != %.17g (tolerance %g)", a, b, tol);
}

static kt_mixture binary(double m1, double s1, double alpha) {
    kt_mixture x = {0};
    x.s = 2;
    x.n[0] = x.n[1] = 1000.0;
    x.sigma[0] = 0.01;
    x.sigma[1] = 0.01 * s1;
    x.m[0] = 1.0;
    x.m[1] = m1;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) x.alpha[i][j] = alpha;
    kt_mixture_chi(&x);
    return x;
}

static void test_limits(void** state) {
    (void)state;
    /* Jenkins-Mancini: one species (or two equal ones) is Henderson's. */
    for (double phi = 0.05; phi < 0.7; phi += 0.1) {
        assert_close(kt_chi_mixture(phi, 0.3, 0.3, 0.3, 0.09), kt_chi_henderson(phi), 1e-14);
        kt_mixture x = binary(1.0, 1.0, 1.0);
        const double phi_x = 2000.0 * KT_PI * 1e-4 / 4.0;
        assert_close(x.chi[0][1], kt_chi_henderson(phi_x), 1e-14);
    }
    /* One species: Enskog's 2 n sigma chi sqrt(pi T / m); a pair of equal
     * disks at one temperature loses (1 - a^2) T per collision. */
    const kt_mixture x = binary(1.0, 1.0, 0.8);
    const double T[2] = {2e-3, 2e-3};
    assert_close(kt_rate(&x, T, 0, 0), 2.0 * 1000.0 * 0.01 * x.chi[0][0] * sqrt(KT_PI * 2e-3), 1e-14);
    assert_close(2.0 * kt_energy_change(&x, T, 0, 1), -(1.0 - 0.64) * 2e-3, 1e-14);
    /* Elastic: energy flows from the hotter species only, and is conserved. */
    const kt_mixture e = binary(4.0, 1.4, 1.0);
    const double hot[2] = {1e-3, 3e-3};
    assert_true(kt_energy_change(&e, hot, 0, 1) > 0.0 && kt_energy_change(&e, hot, 1, 0) < 0.0);
    assert_close(kt_rate(&e, hot, 0, 1) * e.n[0] * kt_energy_change(&e, hot, 0, 1),
                 -kt_rate(&e, hot, 1, 0) * e.n[1] * kt_energy_change(&e, hot, 1, 0), 1e-12);
    const double equal[2] = {2e-3, 2e-3};
    assert_close(kt_energy_change(&e, equal, 0, 1), 0.0, 1e-18);
    /* Equal species: the driven and the cooling ratios are 1; a heavier
     * species is hotter in both (the known lack of equipartition). */
    const double power[2] = {1e-3, 1e-3};
    double Td[2];
    kt_driven_binary(&x, power, Td);
    assert_close(Td[1] / Td[0], 1.0, 1e-9);
    assert_close(kt_loss(&x, Td, 0), 1e-3, 1e-9);
    assert_close(kt_cooling_ratio(&x), 1.0, 1e-9);
    const kt_mixture heavy = binary(4.0, 1.0, 0.8);
    kt_driven_binary(&heavy, power, Td);
    assert_true(Td[1] > Td[0] && kt_cooling_ratio(&heavy) > 1.0);
    /* van Noije-Ernst: 0 at a = 1 and at a = 1/sqrt(2); its 3D form. */
    assert_close(kt_hcs_a2(1.0, 2), 0.0, 1e-15);
    assert_close(kt_hcs_a2(sqrt(0.5), 2), 0.0, 1e-15);
    for (double a = 0.0; a <= 1.0; a += 0.1)
        assert_close(kt_hcs_a2(a, 3), 16.0 * (1 - a) * (1 - 2 * a * a) / (81.0 - 17.0 * a + 30.0 * a * a * (1 - a)), 1e-14);
    assert_close(kt_cooling_per_collision(0.9, 0.0), 0.5 * 0.19, 1e-15);
    /* Rough disks: beta = 1, e = 1 conserves the energy T_tr + T_rot / 2 of
     * the closure (A = B = C) and has equipartition as its fixed point, for
     * any q; beta = -1 decouples the spins (B = C = 0). */
    for (double q = 0.1; q <= 1.0; q += 0.15) {
        const kt_rough k = kt_rough_coefficients(1.0, 1.0, q);
        assert_close(k.a, k.b, 1e-14);
        assert_close(k.b, k.c, 1e-14);
        assert_close(kt_rough_ratio(1.0, 1.0, q), 1.0, 1e-12);
        const kt_rough s = kt_rough_coefficients(0.9, -1.0, q);
        assert_true(s.b == 0.0 && s.c == 0.0 && fabs(s.a - 0.5 * 0.19) < 1e-15);
    }
}

/* Free cooling of 4 x 2000 disks at R = 0.9, phi = 0.05, tau from 5 to 25:
 * the cooling per collision against (1 - R^2)/2 (1 + 3 a2/16)/(1 - a2/16)
 * with van Noije and Ernst's a2: 3 errors or 1.5 %. */
static void test_haff_per_collision(void** state) {
    (void)state;
    enum { seeds = 4, samples = 41 };
    double slope[seeds];
    for (int s = 0; s < seeds; ++s) {
        gg_config c = elastic_config(2000, 0.05, 50 + (uint64_t)s);
        c.restitution = 0.9;
        c.init_kT = 1e-3;
        gg_sim* sim = create_sim(&c);
        assert_gg_ok(gg_sim_advance_collisions(sim, 5000));
        double tau[samples], lnT[samples];
        for (int k = 0; k < samples; ++k) {
            const gg_stats st = read_stats(sim);
            tau[k] = 2.0 * (double)st.collisions / 2000.0;
            lnT[k] = log(st.kinetic_energy_com / 2000.0);
            assert_gg_ok(gg_sim_advance_collisions(sim, 500));
        }
        double mx = 0, my = 0, sxx = 0, sxy = 0;
        for (int k = 0; k < samples; ++k) {
            mx += tau[k] / samples;
            my += lnT[k] / samples;
        }
        for (int k = 0; k < samples; ++k) {
            sxx += (tau[k] - mx) * (tau[k] - mx);
            sxy += (tau[k] - mx) * (lnT[k] - my);
        }
        slope[s] = -sxy / sxx;
        assert_gg_ok(gg_sim_destroy(sim));
    }
    double mean = 0, ss = 0;
    for (int s = 0; s < seeds; ++s) mean += slope[s] / seeds;
    for (int s = 0; s < seeds; ++s) ss += (slope[s] - mean) * (slope[s] - mean);
    const double err = sqrt(ss / (seeds - 1) / seeds);
    const double theory = kt_cooling_per_collision(0.9, kt_hcs_a2(0.9, 2));
    print_message("-d ln T / d tau = %.5f +- %.5f, theory %.5f\n", mean, err, theory);
    assert_true(fabs(mean - theory) < fmax(3.0 * err, 0.015 * theory));
}

/* R = 0.1 without rotation, free cooling at phi = 0.4: with a constant
 * restitution the collapsing clusters take the collisions (300000 of them
 * reach t < 3, the rate growing without bound); the TC model (collisions
 * within tc of a disk's last one elastic) or the viscoelastic law (e -> 1
 * for slow impacts) lets the clock run on (t > 10); the gas cools and stays
 * valid. */
static void test_collapse_kept_away(void** state) {
    (void)state;
    for (int way = -1; way < 2; ++way) {
        gg_config c = elastic_config(1000, 0.4, 60);
        c.restitution = 0.1;
        c.init_kT = 1e-3;
        if (way == 0)
            c.tc_time = 1e-5;
        else if (way == 1) {
            c.restitution_law = GG_RESTITUTION_VISCOELASTIC;
            c.viscoelastic_delta = 0.5;
        }
        gg_sim* sim = create_sim(&c);
        assert_gg_ok(gg_sim_advance_collisions(sim, 300000));
        const gg_stats s = read_stats(sim);
        print_message("%s: t = %.4g after %lld collisions, E / E0 = %.3g\n",
                      way < 0 ? "constant R" : way ? "viscoelastic" : "TC model", s.time, (long long)s.collisions,
                      s.kinetic_energy / s.initial_kinetic_energy);
        assert_true(way < 0 ? s.time < 3.0 : s.time > 10.0);
        assert_true(s.kinetic_energy < s.initial_kinetic_energy);
        assert_gg_ok(gg_sim_validate(sim, NULL));
        assert_gg_ok(gg_sim_destroy(sim));
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_limits),
        cmocka_unit_test(test_haff_per_collision),
        cmocka_unit_test(test_collapse_kept_away),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
