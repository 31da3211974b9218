/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Questions 7 and 8 of investigations/FINDINGS.md: the Fig. 1 system
 * (N = 1024, phi = 0.16, R = 0.8, dV = 0.001, T = 0.002, m = 2) relaxing from
 * a random configuration with energy per particle E0 (init_kT = E0, since the
 * initial kinetic energy is N kT), and its steady state.
 *
 * GG_MEASURE_ENERGY measurements attached from t = 0, one per fit window
 * [0, t_fit] (t_fit in fits=5,10,20,...), give E_inf, A, b' = 1/tau; the
 * energy series (every `dt`) is written for the kinetic-theory comparison
 * and for block analyses. After t_steady, further GG_MEASURE_ENERGY
 * measurements with `blocks` in blocks=... give the steady mean and their
 * block errors.
 *
 * Usage: granulargas paper-job relax key=value ... (config_from_args; defaults R=0.8 m=2
 *        init_kT=1.652e-3; t_total=40 dt=0.05 fits=5,10,15,20,30,40
 *        t_steady=40 blocks=4,8,16,32,64,128 series=1)
 */
#include "job_common.h"

static int parse_list(const char* s, double* out, int cap) {
    int n = 0;
    while (s && *s && n < cap) {
        out[n++] = atof(s);
        s = strchr(s, ',');
        if (s) ++s;
    }
    return n;
}

int main(int argc, char** argv) {
    g_argc = argc;
    g_argv = argv;
    const double wall0 = wall_seconds();
    gg_config c;
    config_from_args(&c);
    c.restitution = arg_num("R", 0.8);
    c.mass = arg_num("m", 2.0);
    c.init_kT = arg_num("init_kT", 1.652e-3);
    const double t_total = arg_num("t_total", 40), dt = arg_num("dt", 0.05);
    const double t_steady = arg_num("t_steady", 40);
    double fits[32], blocks[32];
    const int nf = parse_list(arg_str("fits", "5,10,15,20,30,40"), fits, 32);
    const int nb = parse_list(arg_str("blocks", "4,8,16,32,64,128"), blocks, 32);

    gg_sim* sim = NULL;
    CHECK(gg_sim_create(&c, &sim));
    CHECK(gg_sim_get_config(sim, &c));
    gg_measure* fit_m[32];
    gg_measure_def d;
    for (int k = 0; k < nf; ++k) {
        CHECK(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d));
        d.interval = dt;
        d.start = 0.0;
        d.stop = fits[k] + 0.5 * dt;
        d.fit_min = 0.0;
        d.fit_max = fits[k];
        CHECK(gg_measure_create(sim, &d, &fit_m[k]));
    }
    gg_measure* series = NULL;
    CHECK(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d));
    d.interval = dt;
    d.start = 0.0;
    CHECK(gg_measure_create(sim, &d, &series));
    gg_measure* steady[32];
    for (int k = 0; k < nb; ++k) {
        CHECK(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d));
        d.interval = dt;
        d.start = t_steady;
        d.blocks = (int64_t)blocks[k];
        CHECK(gg_measure_create(sim, &d, &steady[k]));
    }
    gg_measure* rate = NULL;
    CHECK(gg_measure_def_default(&d, GG_MEASURE_COLLISION_RATE, sizeof d));
    d.start = t_steady;
    d.interval = 1.0;
    CHECK(gg_measure_create(sim, &d, &rate));
    gg_measure* vel = NULL;
    CHECK(gg_measure_def_default(&d, GG_MEASURE_VELOCITY, sizeof d));
    d.start = t_steady;
    d.interval = 0.5;
    CHECK(gg_measure_create(sim, &d, &vel));
    CHECK(gg_sim_advance_until(sim, t_total));
    gg_stats st = {.struct_size = sizeof st};
    CHECK(gg_sim_get_stats(sim, &st));

    json_config(&c);
    json_num("init_kT", c.init_kT);
    json_num("t_total", t_total);
    json_arr("fit_windows", fits, nf);
    double v[5][32];
    const char* names[] = {"E_inf", "A", "tau", "tau_error", "fit_residual_rms"};
    for (int q = 0; q < 5; ++q) {
        for (int k = 0; k < nf; ++k) v[q][k] = result_scalar(fit_m[k], names[q]);
        char key[64];
        snprintf(key, sizeof key, "fit_%s", names[q]);
        json_arr(key, v[q], nf);
    }
    json_num("t_steady", t_steady);
    json_arr("steady_blocks", blocks, nb);
    for (int k = 0; k < nb; ++k) v[0][k] = result_scalar(steady[k], "mean");
    json_arr("steady_mean", v[0], nb);
    for (int k = 0; k < nb; ++k) v[0][k] = result_scalar(steady[k], "mean_error");
    json_arr("steady_mean_error", v[0], nb);
    json_num("steady_rate", result_scalar(rate, "rate"));
    json_num("steady_rate_error", result_scalar(rate, "rate_error"));
    json_num("steady_T_g", result_scalar(vel, "T_g"));
    json_num("steady_a2", result_scalar(vel, "a2"));
    json_num("energy_injected", st.energy_injected);
    json_num("kicks", (double)st.kicks);
    if (arg_int("series", 1)) {
        json_result("time", series, "time");
        json_result("energy", series, "energy");
    }
    json_num("wall", wall_seconds() - wall0);
    json_end();
    for (int k = 0; k < nf; ++k) gg_measure_destroy(fit_m[k]);
    for (int k = 0; k < nb; ++k) gg_measure_destroy(steady[k]);
    gg_measure_destroy(series);
    gg_measure_destroy(rate);
    gg_measure_destroy(vel);
    gg_sim_destroy(sim);
    return 0;
}
