/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "runs.h"

#include "kinetic_theory.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

estimate estimate_of(const double* x, int n) {
    estimate e = {0.0, NAN, n};
    for (int k = 0; k < n; ++k) e.mean += x[k] / n;
    if (n < 2) return e;
    double ss = 0.0;
    for (int k = 0; k < n; ++k) ss += (x[k] - e.mean) * (x[k] - e.mean);
    e.error = sqrt(ss / (n - 1) / n);
    return e;
}

void run_check(gg_status status, const char* what) {
    if (status == GG_OK) return;
    fprintf(stderr, "%s: %s (%s)\n", what, gg_status_string(status), gg_last_error());
    exit(1);
}

gg_sim* make_binary(const binary* b, gg_config* c) {
    int64_t counts[2] = {b->n / 2, b->n - b->n / 2};
    const double d[2] = {1.0, b->d1}, m[2] = {1.0, b->m1}, dv[2] = {b->dv0, b->dv1};
    gg_mixture mix;
    run_check(gg_mixture_default(&mix, sizeof mix), "gg_mixture_default");
    mix.species_count = 2;
    mix.counts = counts;
    mix.diameters = d;
    mix.masses = m;
    if (b->dv0 > 0 || b->dv1 > 0) mix.kick_amplitudes = dv;
    c->n_particles = b->n;
    c->area_fraction = b->phi;
    c->diameter = 0.0;
    c->restitution = b->alpha;
    gg_sim* sim = NULL;
    run_check(gg_sim_create_mixture(c, &mix, &sim), "gg_sim_create_mixture");
    return sim;
}

species_state state_of(const gg_sim* sim) {
    species_state st = {0, {0}, {0}, {0}};
    gg_stats s;
    gg_stats_init(&s, sizeof s);
    run_check(gg_sim_get_stats(sim, &s), "gg_sim_get_stats");
    const int64_t n = s.n_particles;
    int32_t count = 1;
    run_check(gg_sim_get_species_count(sim, &count), "gg_sim_get_species_count");
    st.s = count;
    double mass[RUN_MAX_SPECIES], inertia[RUN_MAX_SPECIES];
    for (int k = 0; k < count; ++k) {
        gg_species_info info;
        gg_species_info_init(&info, sizeof info);
        run_check(gg_sim_get_species_info(sim, k, &info), "gg_sim_get_species_info");
        mass[k] = info.mass;
        inertia[k] = info.inertia * info.mass * info.diameter * info.diameter / 4.0;
    }
    double* v = malloc(sizeof(double) * 2 * (size_t)n);
    double* w = malloc(sizeof(double) * (size_t)n);
    int32_t* sp = malloc(sizeof(int32_t) * (size_t)n);
    run_check(gg_sim_get_velocities(sim, GG_FRAME_COM, v, 2 * n), "gg_sim_get_velocities");
    run_check(gg_sim_get_angular_velocities(sim, w, n), "gg_sim_get_angular_velocities");
    run_check(gg_sim_get_species(sim, sp, n), "gg_sim_get_species");
    double v2[RUN_MAX_SPECIES] = {0}, v4[RUN_MAX_SPECIES] = {0}, w2[RUN_MAX_SPECIES] = {0}, k_[RUN_MAX_SPECIES] = {0};
    for (int64_t i = 0; i < n; ++i) {
        const double q = v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1];
        v2[sp[i]] += q;
        v4[sp[i]] += q * q;
        w2[sp[i]] += w[i] * w[i];
        k_[sp[i]] += 1.0;
    }
    for (int k = 0; k < count; ++k) {
        st.T[k] = 0.5 * mass[k] * v2[k] / k_[k];
        st.T_rot[k] = inertia[k] * w2[k] / k_[k];
        const double m2 = v2[k] / k_[k];
        st.a2[k] = v4[k] / k_[k] / (2.0 * m2 * m2) - 1.0;
    }
    free(v);
    free(w);
    free(sp);
    return st;
}

double collisions_per_disk(const gg_sim* sim) {
    gg_stats s;
    gg_stats_init(&s, sizeof s);
    run_check(gg_sim_get_stats(sim, &s), "gg_sim_get_stats");
    return 2.0 * (double)s.collisions / (double)s.n_particles;
}

double time_of(const gg_sim* sim) {
    gg_stats s;
    gg_stats_init(&s, sizeof s);
    run_check(gg_sim_get_stats(sim, &s), "gg_sim_get_stats");
    return s.time;
}

double total_energy(const gg_sim* sim) {
    gg_stats s;
    gg_stats_init(&s, sizeof s);
    run_check(gg_sim_get_stats(sim, &s), "gg_sim_get_stats");
    return s.kinetic_energy + s.rotational_energy;
}

gg_config free_config(int64_t n, double phi, double alpha, uint64_t seed) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = n;
    c.area_fraction = phi;
    c.drive = GG_DRIVE_NONE;
    c.rotation_max = 0.0;
    c.restitution = alpha;
    c.seed = seed;
    return c;
}

void theory_of(const gg_sim* sim, double alpha, kt_mixture* x) {
    int32_t count = 1;
    run_check(gg_sim_get_species_count(sim, &count), "gg_sim_get_species_count");
    *x = (kt_mixture){0};
    x->s = count;
    for (int k = 0; k < count && k < KT_MAX_SPECIES; ++k) {
        gg_species_info info;
        gg_species_info_init(&info, sizeof info);
        run_check(gg_sim_get_species_info(sim, k, &info), "gg_sim_get_species_info");
        x->n[k] = (double)info.count;
        x->sigma[k] = info.diameter;
        x->m[k] = info.mass;
        for (int j = 0; j < KT_MAX_SPECIES; ++j) x->alpha[k][j] = alpha;
    }
    kt_mixture_chi(x);
}

void scale_species(gg_sim* sim, int s, double f) {
    gg_stats st;
    gg_stats_init(&st, sizeof st);
    run_check(gg_sim_get_stats(sim, &st), "gg_sim_get_stats");
    const int64_t n = st.n_particles;
    double* v = malloc(sizeof(double) * 2 * (size_t)n);
    int32_t* sp = malloc(sizeof(int32_t) * (size_t)n);
    run_check(gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 2 * n), "gg_sim_get_velocities");
    run_check(gg_sim_get_species(sim, sp, n), "gg_sim_get_species");
    for (int64_t i = 0; i < n; ++i)
        if (sp[i] == s) {
            v[2 * i] *= f;
            v[2 * i + 1] *= f;
        }
    run_check(gg_sim_set_velocities(sim, v, 2 * n), "gg_sim_set_velocities");
    free(v);
    free(sp);
}

double slope_of(const double* x, const double* y, int n, double* err) {
    double sx = 0, sy = 0;
    for (int k = 0; k < n; ++k) {
        sx += x[k];
        sy += y[k];
    }
    const double mx = sx / n, my = sy / n;
    double sxx = 0, sxy = 0;
    for (int k = 0; k < n; ++k) {
        sxx += (x[k] - mx) * (x[k] - mx);
        sxy += (x[k] - mx) * (y[k] - my);
    }
    const double b = sxy / sxx;
    double ss = 0;
    for (int k = 0; k < n; ++k) {
        const double r = y[k] - my - b * (x[k] - mx);
        ss += r * r;
    }
    if (err) *err = n > 2 ? sqrt(ss / (n - 2) / sxx) : NAN;
    return b;
}
