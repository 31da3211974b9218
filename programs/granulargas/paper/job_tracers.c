/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Question 4 (Fig. 11) of investigations/FINDINGS.md: tracer trajectories
 * (GG_MEASURE_TRACERS, 64 tracers) over a record of `record` time units
 * after `relax`, with the centre of mass subtracted or free. Writes the
 * library's spectra and MSDs (raw and with the centre-of-mass displacement
 * removed), the centre-of-mass displacement X(t), Y(t) itself (x - x_com of
 * tracer 0), the first `keep` tracers' x_com, y_com series for spectra over
 * sub-records, and the centre-of-mass velocity at the start of the record.
 *
 * Usage: granulargas paper-job tracers key=value ... (config_from_args; relax=20 record=200
 *        interval=0.01 keep=16 tracers=64)
 */
#include "job_common.h"

static void com_velocity(gg_sim* sim, int64_t n, double out[2]) {
    double* v = malloc(sizeof(double) * 2 * (size_t)n);
    CHECK(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 2 * n));
    out[0] = out[1] = 0;
    for (int64_t i = 0; i < n; ++i) {
        out[0] += v[2 * i];
        out[1] += v[2 * i + 1];
    }
    out[0] /= (double)n;
    out[1] /= (double)n;
    free(v);
}

int main(int argc, char** argv) {
    g_argc = argc;
    g_argv = argv;
    const double wall0 = wall_seconds();
    gg_config c;
    config_from_args(&c);
    const double relax = arg_num("relax", 20), record = arg_num("record", 200);
    const double interval = arg_num("interval", 0.01);
    const int64_t keep = arg_int("keep", 16), tracers = arg_int("tracers", 64);
    gg_sim* sim = NULL;
    CHECK(gg_sim_create(&c, &sim));
    CHECK(gg_sim_get_config(sim, &c));
    const int64_t N = c.n_particles;
    CHECK(gg_sim_advance_until(sim, relax));
    double v0[2], v1[2];
    com_velocity(sim, N, v0);
    gg_measure_def d;
    CHECK(gg_measure_def_default(&d, GG_MEASURE_TRACERS, sizeof d));
    d.interval = interval;
    d.particle_count = tracers;
    d.capacity = (int64_t)(record / interval) + 16;
    gg_measure* m = NULL;
    CHECK(gg_measure_create(sim, &d, &m));
    gg_stats a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    CHECK(gg_sim_get_stats(sim, &a));
    CHECK(gg_sim_advance_until(sim, relax + record));
    CHECK(gg_sim_get_stats(sim, &b));
    com_velocity(sim, N, v1);

    json_config(&c);
    json_num("relax", relax);
    json_num("record", record);
    json_num("interval", interval);
    json_num("tracers", (double)tracers);
    json_num("collisions_per_particle_C_over_N", (double)(b.collisions - a.collisions) / (double)N);
    json_num("rate", (double)(b.collisions - a.collisions) / (b.time - a.time));
    json_arr("V_com_start", v0, 2);
    json_arr("V_com_end", v1, 2);
    json_num("unwrap_warnings", result_scalar(m, "unwrap_warnings"));
    const char* arrays[] = {"frequency", "S", "S_com", "lag", "msd", "msd_com", "fit_range_low", "fit_range_high"};
    for (size_t q = 0; q < sizeof arrays / sizeof arrays[0]; ++q) json_result(arrays[q], m, arrays[q]);
    const char* scalars[] = {"slope_low", "slope_low_error", "slope_high", "slope_high_error",
                             "slope_low_com", "slope_low_com_error", "slope_high_com", "slope_high_com_error"};
    for (size_t q = 0; q < sizeof scalars / sizeof scalars[0]; ++q) json_num(scalars[q], result_scalar(m, scalars[q]));
    int64_t nt, nx;
    double* t = result_array(m, "time", &nt);
    json_arr("time", t, nt);
    const char* xy[] = {"x", "y"};
    for (int q = 0; q < 2; ++q) {
        char raw[8], com[16];
        snprintf(raw, sizeof raw, "%s", xy[q]);
        snprintf(com, sizeof com, "%s_com", xy[q]);
        double* r = result_array(m, raw, &nx);
        double* cc = result_array(m, com, &nx);
        double* X = malloc(sizeof(double) * (size_t)nt);
        for (int64_t k = 0; k < nt; ++k) X[k] = r[k] - cc[k]; /* tracer 0's row */
        char key[32];
        snprintf(key, sizeof key, "%s_comdisp", xy[q]);
        json_arr(key, X, nt);
        for (int64_t p = 0; p < keep && p < tracers; ++p) {
            snprintf(key, sizeof key, "%s_com_%lld", xy[q], (long long)p);
            json_arr(key, cc + p * nt, nt);
        }
        free(r);
        free(cc);
        free(X);
    }
    free(t);
    json_num("wall", wall_seconds() - wall0);
    json_end();
    gg_measure_destroy(m);
    gg_sim_destroy(sim);
    return 0;
}
