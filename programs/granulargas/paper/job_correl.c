/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Fig. 7 of investigations/FINDINGS.md: real-space correlations
 * (GG_MEASURE_CORRELATIONS, cells of `cell` sigma) of one steady run, for
 * the zero crossings of C_rhorho and C_perp against N and the cell size.
 *
 * Usage: granulargas paper-job correl key=value ... (config_from_args; relax=30 measure=300
 *        interval=0.5 cell=5)
 */
#include "job_common.h"

int main(int argc, char** argv) {
    g_argc = argc;
    g_argv = argv;
    const double wall0 = wall_seconds();
    gg_config c;
    config_from_args(&c);
    const double relax = arg_num("relax", 30), measure = arg_num("measure", 300);
    gg_sim* sim = NULL;
    CHECK(gg_sim_create(&c, &sim));
    CHECK(gg_sim_get_config(sim, &c));
    CHECK(gg_sim_advance_until(sim, relax));
    gg_measure_def d;
    CHECK(gg_measure_def_default(&d, GG_MEASURE_CORRELATIONS, sizeof d));
    d.interval = arg_num("interval", 0.5);
    d.cell_size = arg_num("cell", 5.0);
    gg_measure* m = NULL;
    CHECK(gg_measure_create(sim, &d, &m));
    CHECK(gg_sim_advance_until(sim, relax + measure));
    json_config(&c);
    json_num("sigma", c.diameter);
    json_num("L_over_sigma", c.box_length / c.diameter);
    json_num("relax", relax);
    json_num("measure", measure);
    json_num("cell_size", result_scalar(m, "cell_size"));
    const char* names[] = {"r", "C_rhorho", "C_rhorho_error", "C_par", "C_par_error",
                           "C_perp", "C_perp_error", "C_ee", "C_ee_error"};
    for (size_t q = 0; q < sizeof names / sizeof names[0]; ++q) json_result(names[q], m, names[q]);
    json_num("wall", wall_seconds() - wall0);
    json_end();
    gg_measure_destroy(m);
    gg_sim_destroy(sim);
    return 0;
}
