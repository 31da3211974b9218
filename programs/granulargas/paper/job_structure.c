/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Question 5 and Fig. 8 of investigations/FINDINGS.md: the structure
 * factors S_rho(k), S_v(k) (GG_MEASURE_STRUCTURE, self term dropped, exact
 * sums over all k = 2 pi n / L up to kmax) of one run, written per time
 * segment so that the slow growth of the large-scale structure can be seen
 * and the transient left out. R = 1 gives the elastic, undriven gas (the
 * paper's baseline for S_rho).
 *
 * Usage: granulargas paper-job structure key=value ... (config_from_args; relax=50
 *        measure=200 segments=4 interval=1 ksig_max=1.5: kmax =
 *        max(100, ksig_max / sigma) in units of 1/L)
 */
#include "job_common.h"

int main(int argc, char** argv) {
    g_argc = argc;
    g_argv = argv;
    const double wall0 = wall_seconds();
    gg_config c;
    config_from_args(&c);
    const double relax = arg_num("relax", 50), measure = arg_num("measure", 200);
    const int segments = (int)arg_int("segments", 4);
    const double interval = arg_num("interval", 1.0);
    gg_sim* sim = NULL;
    CHECK(gg_sim_create(&c, &sim));
    CHECK(gg_sim_get_config(sim, &c));
    const double kmax = fmax(100.0, arg_num("ksig_max", 1.5) / c.diameter);
    CHECK(gg_sim_advance_until(sim, relax));
    const double wall_relax = wall_seconds() - wall0;

    json_config(&c);
    json_num("sigma", c.diameter);
    json_num("relax", relax);
    json_num("measure", measure);
    json_num("interval", interval);
    json_num("kmax", kmax);
    json_num("segments", segments);
    gg_stats st = {.struct_size = sizeof st};
    for (int s = 0; s < segments; ++s) {
        gg_measure_def d;
        CHECK(gg_measure_def_default(&d, GG_MEASURE_STRUCTURE, sizeof d));
        d.interval = interval;
        d.range_max = kmax;
        d.capacity = 1 << 20;
        d.blocks = 8;
        gg_measure* m = NULL;
        CHECK(gg_measure_create(sim, &d, &m));
        CHECK(gg_sim_advance_until(sim, relax + measure * (s + 1) / segments));
        char key[64];
        if (s == 0) {
            json_result("k", m, "k");
            json_result("modes", m, "modes");
        }
        const char* names[] = {"S_rho_raw", "S_rho_raw_error", "S_v_raw", "S_v_raw_error"};
        for (int q = 0; q < 4; ++q) {
            snprintf(key, sizeof key, "seg%d_%s", s, names[q]);
            json_result(key, m, names[q]);
        }
        const char* sc[] = {"beta1", "beta1_error", "beta2", "beta2_error", "s0", "s1"};
        for (int q = 0; q < 6; ++q) {
            snprintf(key, sizeof key, "seg%d_%s", s, sc[q]);
            json_num(key, result_scalar(m, sc[q]));
        }
        CHECK(gg_measure_destroy(m));
    }
    CHECK(gg_sim_get_stats(sim, &st));
    json_num("E_com_per_particle", st.kinetic_energy_com / (double)c.n_particles);
    json_num("collisions", (double)st.collisions);
    json_num("wall_relax", wall_relax);
    json_num("wall", wall_seconds() - wall0);
    json_end();
    gg_sim_destroy(sim);
    return 0;
}
