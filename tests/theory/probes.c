/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The probes behind docs/mixtures.md's readings of the disagreements with
 * kinetic theory (not part of docs/kinetic_theory.md's generator):
 *
 *   gg_theory_probes hcs R N SEEDS TAU_FROM TAU_TO [CELLS]
 *       free cooling at phi = 0.05: the rate per collision -d ln T / d tau,
 *       the dissipation per collision over the global and over a
 *       cell-subtracted temperature, the energy fraction the cells' mean
 *       velocities hold, and S_perp at the box's smallest wave vector
 *       (|sum v_perp e^{ik.r}|^2 / (N T / m), 1 in an uncorrelated gas);
 *   gg_theory_probes rough BETA N SEEDS
 *       rough disks (e = 0.9, q = 1/2) at tau = 12: T_rot / T_tr, a2, the
 *       spin-speed correlation <v^2 w^2> / (<v^2><w^2>) - 1, the spins'
 *       kurtosis excess;
 *   gg_theory_probes driven M1 N SEEDS T_K
 *       the driven binary with equal kick amplitudes (phi = 0.1, R = 0.9)
 *       at the energy input of T_k = 0.001, dV = 0.002: T_1 / T_0 and each
 *       species' a2, t from 20 to 60.
 *
 * Errors are standard errors over the seeds (independent runs). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kinetic_theory.h"
#include "runs.h"

static double g_sperp;
static double local_T(const gg_sim* sim, int64_t n, int nc, double* Tglob) {
    double* x = malloc(sizeof(double) * 2 * n); double* v = malloc(sizeof(double) * 2 * n);
    run_check(gg_sim_get_positions(sim, x, 2 * n), "pos");
    run_check(gg_sim_get_velocities(sim, GG_FRAME_COM, v, 2 * n), "vel");
    gg_config c; gg_config_default(&c, sizeof c); run_check(gg_sim_get_config(sim, &c), "cfg");
    const double L = c.box_length;
    double *ux = calloc(nc * nc, sizeof(double)), *uy = calloc(nc * nc, sizeof(double)), *s2 = calloc(nc * nc, sizeof(double));
    int* cnt = calloc(nc * nc, sizeof(int));
    double g = 0;
    for (int64_t i = 0; i < n; ++i) {
        double px = x[2*i] / L, py = x[2*i+1] / L; px -= floor(px); py -= floor(py);
        int cx = (int)(px * nc) % nc, cy = (int)(py * nc) % nc, k = cy * nc + cx;
        ux[k] += v[2*i]; uy[k] += v[2*i+1]; s2[k] += v[2*i]*v[2*i] + v[2*i+1]*v[2*i+1]; cnt[k]++;
        g += v[2*i]*v[2*i] + v[2*i+1]*v[2*i+1];
    }
    double num = 0, den = 0;
    for (int k = 0; k < nc * nc; ++k) if (cnt[k] > 1) {
        num += s2[k] - (ux[k]*ux[k] + uy[k]*uy[k]) / cnt[k]; den += cnt[k] - 1;
    }
    *Tglob = 0.5 * g / n;  /* m = 1 */
    {   /* S_perp at k = 2 pi / L along x and y: |sum v_perp e^{ikr}|^2 / (N T) */
        double re1 = 0, im1 = 0, re2 = 0, im2 = 0;
        for (int64_t i = 0; i < n; ++i) {
            const double ax = 2 * KT_PI * x[2*i] / L, ay = 2 * KT_PI * x[2*i+1] / L;
            re1 += v[2*i+1] * cos(ax); im1 += v[2*i+1] * sin(ax);   /* k along x: transverse = y */
            re2 += v[2*i] * cos(ay); im2 += v[2*i] * sin(ay);
        }
        g_sperp = 0.5 * ((re1*re1 + im1*im1) + (re2*re2 + im2*im2)) / (n * (0.5 * g / n));
    }
    free(x); free(v); free(ux); free(uy); free(s2); free(cnt);
    return 0.5 * num / den;
}

static void stats_of(const gg_sim* sim, double* ediss, double* coll) {
    gg_stats s; gg_stats_init(&s, sizeof s); run_check(gg_sim_get_stats(sim, &s), "stats");
    *ediss = s.energy_dissipated; *coll = (double)s.collisions;
}

static int probe_hcs(int argc, char** argv) {
    const double alpha = atof(argv[1]); const int64_t n = atoll(argv[2]); const int seeds = atoi(argv[3]);
    const double from = atof(argv[4]), to = atof(argv[5]);
    const int nc = argc > 6 ? atoi(argv[6]) : (int)floor(sqrt(n / 8.0));
    double rate[256], dg[256], dl[256], fl[256], sp_[256];
    for (int s = 0; s < seeds; ++s) {
        gg_config c = free_config(n, 0.05, alpha, 3000 + 7919ULL * (uint64_t)s + (uint64_t)n);
        gg_sim* sim = NULL; run_check(gg_sim_create(&c, &sim), "create");
        run_check(gg_sim_advance_collisions(sim, (int64_t)(from * n / 2)), "adv");
        double tau[4096], lnT[4096]; int k = 0; double sumg = 0, suml = 0, sumf = 0; int m = 0;
        double e0, c0, Tg0, Tl0 = local_T(sim, n, nc, &Tg0); stats_of(sim, &e0, &c0);
        for (;;) {
            tau[k] = collisions_per_disk(sim); lnT[k] = log(Tg0); ++k;
            if (tau[k-1] >= to || k >= 4096) break;
            run_check(gg_sim_advance_collisions(sim, n / 4 > 0 ? n / 4 : 1), "adv");
            double e1, c1, Tg1, Tl1 = local_T(sim, n, nc, &Tg1); stats_of(sim, &e1, &c1);
            const double dE = (e1 - e0) / (c1 - c0);
            sumg += dE / (2.0 * sqrt(Tg0 * Tg1)); suml += dE / (2.0 * sqrt(Tl0 * Tl1)); sumf += 1.0 - Tl1 / Tg1; ++m;
            e0 = e1; c0 = c1; Tg0 = Tg1; Tl0 = Tl1;
        }
        sp_[s] = g_sperp; rate[s] = -slope_of(tau, lnT, k, NULL); dg[s] = sumg / m; dl[s] = suml / m; fl[s] = sumf / m;
        gg_sim_destroy(sim);
    }
    const double a2 = kt_hcs_a2(alpha, 2), th = kt_cooling_per_collision(alpha, a2);
    estimate spp = estimate_of(sp_, seeds); estimate r = estimate_of(rate, seeds), g = estimate_of(dg, seeds), l = estimate_of(dl, seeds), f = estimate_of(fl, seeds);
    printf("R %.2f N %6lld seeds %3d tau %.1f-%.1f cells %dx%d | -dlnT/dtau %+.2f%% +- %.2f | diss/T_glob %+.2f%% +- %.2f | diss/T_loc %+.2f%% +- %.2f | flow frac %.4f +- %.4f | S_perp(k_min) at end %.2f +- %.2f\n",
           alpha, (long long)n, seeds, from, to, nc, nc, 100*(r.mean/th-1), 100*r.error/th, 100*(g.mean/th-1), 100*g.error/th,
           100*(l.mean/th-1), 100*l.error/th, f.mean, f.error, spp.mean, spp.error);
    return 0;
}

static int probe_rough(int argc, char** argv) {
    (void)argc;
    const double beta = atof(argv[1]); const int64_t n = atoll(argv[2]); const int seeds = atoi(argv[3]);
    double r[256], a2[256], cw[256], aw[256];
    for (int s = 0; s < seeds; ++s) {
        gg_config c = free_config(n, 0.05, 0.9, 5000 + 104729ULL * (uint64_t)s + (uint64_t)n);
        c.tangential_restitution = beta; c.inertia = 0.5;
        gg_sim* sim = NULL; run_check(gg_sim_create(&c, &sim), "create");
        while (collisions_per_disk(sim) < 12.0) run_check(gg_sim_advance_collisions(sim, n / 4), "adv");
        species_state st = state_of(sim);
        r[s] = st.T_rot[0] / st.T[0]; a2[s] = st.a2[0];
        double* v = malloc(16 * n); double* w = malloc(8 * n);
        gg_sim_get_velocities(sim, GG_FRAME_COM, v, 2 * n); gg_sim_get_angular_velocities(sim, w, n);
        double sv = 0, sw = 0, svw = 0, sw4 = 0;
        for (int64_t i = 0; i < n; ++i) { double x = v[2*i]*v[2*i] + v[2*i+1]*v[2*i+1], y = w[i]*w[i]; sv += x; sw += y; svw += x*y; sw4 += y*y; }
        sv /= n; sw /= n; svw /= n; sw4 /= n;
        cw[s] = svw / (sv * sw) - 1.0;       /* <v^2 w^2>/(<v^2><w^2>) - 1: 0 for independent */
        aw[s] = sw4 / (3 * sw * sw) - 1.0;   /* rotational kurtosis excess (1D Gaussian: 3) */
        free(v); free(w); gg_sim_destroy(sim);
    }
    estimate e = estimate_of(r, seeds), A = estimate_of(a2, seeds), C = estimate_of(cw, seeds), W = estimate_of(aw, seeds);
    printf("beta %+.1f N %5lld seeds %d: T_rot/T_tr(12) %.4f +- %.4f | a2_tr %.4f +- %.4f | <v2w2>/<v2><w2>-1 %.4f +- %.4f | a2_rot %.4f +- %.4f\n",
           beta, (long long)n, seeds, e.mean, e.error, A.mean, A.error, C.mean, C.error, W.mean, W.error);
    return 0;
}

static int probe_driven(int argc, char** argv) {
    (void)argc;
    const double m1 = atof(argv[1]); const int64_t n = atoll(argv[2]); const int seeds = atoi(argv[3]);
    const double tk = atof(argv[4]); const double dv0 = 0.002 * sqrt(tk / 0.001), dv1 = dv0; /* same power as T_k = 0.001 */
    double ratio[64], t0[64], a20[64], a21[64], th = 0, thT0 = 0;
    for (int s = 0; s < seeds; ++s) {
        gg_config c; gg_config_default(&c, sizeof c);
        c.rotation_max = 0.0; c.kick_period = tk; c.kick_amplitude = dv0; c.seed = 9000 + (uint64_t)s;
        binary b = {n, 0.1, 1.0, m1, 0.9, dv0, dv1};
        gg_sim* sim = make_binary(&b, &c);
        kt_mixture x; theory_of(sim, 0.9, &x);
        const double power[2] = {dv0 * dv0 / (3.0 * tk), m1 * dv1 * dv1 / (3.0 * tk)};
        double T[2]; kt_driven_binary(&x, power, T); th = T[1] / T[0]; thT0 = T[0];
        run_check(gg_sim_advance_time(sim, 20.0), "adv");
        double r = 0, T0 = 0, A0 = 0, A1 = 0; int k = 0;
        for (double t = 20.0; t < 60.0; t += 0.5) {
            run_check(gg_sim_advance_time(sim, 0.5), "adv");
            species_state st = state_of(sim);
            r += st.T[1] / st.T[0]; T0 += st.T[0]; A0 += st.a2[0]; A1 += st.a2[1]; ++k;
        }
        ratio[s] = r / k; t0[s] = T0 / k; a20[s] = A0 / k; a21[s] = A1 / k;
        gg_sim_destroy(sim);
    }
    estimate R = estimate_of(ratio, seeds), T = estimate_of(t0, seeds), A = estimate_of(a20, seeds), B = estimate_of(a21, seeds);
    printf("m1 %g N %lld Tk %g: T1/T0 %.4f +- %.4f (theory %.4f, %+.2f %%) | T0 %+.2f %% +- %.2f | a2_0 %.4f +- %.4f a2_1 %.4f +- %.4f\n",
           m1, (long long)n, tk, R.mean, R.error, th, 100 * (R.mean / th - 1), 100 * (T.mean / thT0 - 1), 100 * T.error / thT0, A.mean, A.error, B.mean, B.error);
    return 0;
}

int main(int argc, char** argv) {
    /* Seeds 2..256 (64 for driven: its arrays), at least 16 disks. */
    const int seeds = argc >= 5 ? atoi(argv[4]) : 0;
    const long long n = argc >= 4 ? atoll(argv[3]) : 0;
    const int most = argc >= 2 && !strcmp(argv[1], "driven") ? 64 : 256;
    if (seeds < 2 || seeds > most || n < 16 || n > 10000000) argc = 0;
    if (argc >= 6 && !strcmp(argv[1], "hcs")) return probe_hcs(argc - 1, argv + 1);
    if (argc == 5 && !strcmp(argv[1], "rough")) return probe_rough(argc - 1, argv + 1);
    if (argc == 6 && !strcmp(argv[1], "driven")) return probe_driven(argc - 1, argv + 1);
    fprintf(stderr, "usage: gg_theory_probes hcs R N SEEDS TAU_FROM TAU_TO [CELLS] | rough BETA N SEEDS | driven M1 N SEEDS T_K\n");
    return 2;
}
