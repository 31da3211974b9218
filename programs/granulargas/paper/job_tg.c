/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Questions 3 and 9 (Figs. 5, 6) of investigations/FINDINGS.md: the steady
 * granular temperature T_g = <v^2> (GG_MEASURE_VELOCITY), a2, the kurtosis,
 * the collision rate (GG_MEASURE_COLLISION_RATE) and the energy per particle
 * of one system, with run lengths in collisions per particle (2 C / N), so
 * that hot and cold systems of the (dV, T, R) grid are measured over the
 * same number of mean free times.
 *
 * Usage: granulargas paper-job tg key=value ...  (config_from_args in job_common.h, and
 *        relax_cpp=150 measure_cpp=300 sample_cpp=0.5 blocks=16)
 */
#include "job_common.h"

int main(int argc, char** argv) {
    g_argc = argc;
    g_argv = argv;
    const double wall0 = wall_seconds();
    gg_config c;
    config_from_args(&c);
    const double relax_cpp = arg_num("relax_cpp", 150), measure_cpp = arg_num("measure_cpp", 300);
    const double sample_cpp = arg_num("sample_cpp", 0.5);
    gg_sim* sim = NULL;
    CHECK(gg_sim_create(&c, &sim));
    CHECK(gg_sim_get_config(sim, &c));
    const int64_t N = c.n_particles;

    gg_stats a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    CHECK(gg_sim_advance_collisions(sim, (int64_t)(relax_cpp * (double)N / 2)));
    CHECK(gg_sim_get_stats(sim, &a));
    /* The rate over the second half of the warm-up sets the sampling interval. */
    const double per_particle_rate_guess = 2.0 * (double)a.collisions / (double)N / a.time;
    const double wall_relax = wall_seconds() - wall0;

    gg_measure_def d;
    CHECK(gg_measure_def_default(&d, GG_MEASURE_VELOCITY, sizeof d));
    d.interval = sample_cpp / per_particle_rate_guess;
    d.blocks = arg_int("blocks", 16);
    d.bins = 50;
    gg_measure* vel = NULL;
    CHECK(gg_measure_create(sim, &d, &vel));
    CHECK(gg_measure_def_default(&d, GG_MEASURE_COLLISION_RATE, sizeof d));
    d.interval = sample_cpp / per_particle_rate_guess;
    d.blocks = arg_int("blocks", 16);
    gg_measure* rate = NULL;
    CHECK(gg_measure_create(sim, &d, &rate));
    CHECK(gg_measure_def_default(&d, GG_MEASURE_ENERGY, sizeof d));
    d.interval = sample_cpp / per_particle_rate_guess;
    d.blocks = arg_int("blocks", 16);
    gg_measure* energy = NULL;
    CHECK(gg_measure_create(sim, &d, &energy));
    CHECK(gg_sim_advance_collisions(sim, (int64_t)(measure_cpp * (double)N / 2)));
    CHECK(gg_sim_get_stats(sim, &b));
    const double wall = wall_seconds() - wall0;

    json_config(&c);
    json_num("sigma", c.diameter);
    json_num("relax_cpp", relax_cpp);
    json_num("measure_cpp", measure_cpp);
    json_num("t_relax", a.time);
    json_num("t_measure", b.time - a.time);
    json_num("sample_interval", sample_cpp / per_particle_rate_guess);
    json_num("T_g", result_scalar(vel, "T_g"));
    json_num("T_g_error", result_scalar(vel, "T_g_error"));
    json_num("a2", result_scalar(vel, "a2"));
    json_num("a2_error", result_scalar(vel, "a2_error"));
    json_num("kurtosis", result_scalar(vel, "kurtosis"));
    json_num("kurtosis_error", result_scalar(vel, "kurtosis_error"));
    json_num("rate", result_scalar(rate, "rate"));
    json_num("rate_error", result_scalar(rate, "rate_error"));
    json_num("rate_direct", (double)(b.collisions - a.collisions) / (b.time - a.time));
    json_num("E_mean", result_scalar(energy, "mean"));
    json_num("E_mean_error", result_scalar(energy, "mean_error"));
    json_num("input_rate", (b.energy_injected - a.energy_injected) / (b.time - a.time));
    json_num("dissipation_rate", (b.energy_dissipated - a.energy_dissipated) / (b.time - a.time));
    json_num("kicks_per_particle_collision", (b.time - a.time) / c.kick_period /
                                                 (2.0 * (double)(b.collisions - a.collisions) / (double)N));
    json_num("roundoff_contacts", (double)b.roundoff_contacts);
    json_result("v2_edges", vel, "v2_edges");
    json_result("v2_counts", vel, "v2_counts");
    json_num("wall_relax", wall_relax);
    json_num("wall", wall);
    json_end();
    gg_measure_destroy(vel);
    gg_measure_destroy(rate);
    gg_measure_destroy(energy);
    gg_sim_destroy(sim);
    return 0;
}
