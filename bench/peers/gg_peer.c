/* SPDX-License-Identifier: GPL-3.0-or-later */
/* granulargas's side of the comparison with soft-sphere DEM (bench/peers/):
   one replica of the Fig. 1 system, rotation off, measured exactly as the
   LAMMPS deck in.gas.lmp measures its gas, so that the two columns of the
   table differ only in the dynamics.

   Protocol (both codes): granulargas relaxes the gas from its random
   placement and Maxwellian for `relax` time units (the energy approaches
   its steady value over tens of time units, bench/peers/README.md); that
   state is the start of both codes (--data writes it as a LAMMPS data
   file). From there: burn_in time units, then run_time more; just before
   every `every`-th kick record the kinetic energy per disk
   E = (1/N) sum (1/2) m v^2 (centre-of-mass frame), <v^4> and the control
   variate y (below). The collision rate is collisions of the whole system
   per unit time over the run part. CPU time is this process's (getrusage),
   over burn-in and run (cpu) and over the relaxation (cpu_relax).

   Prints one line of key=value pairs; --series writes the samples
   (t, E, y, <v^4>). Not part of the test suite. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "granulargas/granulargas.h"

struct options {
    unsigned long long seed;
    double restitution, relax, burn_in, run_time, kT;
    long every;
    const char* data; /* write the initial state as a LAMMPS data file */
    const char* series; /* write t, E, y, <v^4> of every sample */
    double tau;         /* time constant of the control variate */
};

static double cpu_seconds(void) {
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return (double)u.ru_utime.tv_sec + 1e-6 * (double)u.ru_utime.tv_usec +
           (double)u.ru_stime.tv_sec + 1e-6 * (double)u.ru_stime.tv_usec;
}

static int fail(const char* what, gg_sim* sim) {
    fprintf(stderr, "gg_peer: %s: %s\n", what, sim ? gg_sim_last_error(sim) : gg_last_error());
    return 1;
}

static int parse(int argc, char** argv, struct options* o) {
    *o = (struct options){1, 0.8, 0.0, 5.0, 20.0, 1.19e-3, 5, NULL, NULL, 3.0};
    for (int i = 1; i + 1 < argc; i += 2) {
        const char *k = argv[i], *v = argv[i + 1];
        if (!strcmp(k, "--seed")) o->seed = strtoull(v, NULL, 10);
        else if (!strcmp(k, "--restitution")) o->restitution = atof(v);
        else if (!strcmp(k, "--relax")) o->relax = atof(v);
        else if (!strcmp(k, "--burn-in")) o->burn_in = atof(v);
        else if (!strcmp(k, "--run")) o->run_time = atof(v);
        else if (!strcmp(k, "--kT")) o->kT = atof(v);
        else if (!strcmp(k, "--every")) o->every = atol(v);
        else if (!strcmp(k, "--data")) o->data = v;
        else if (!strcmp(k, "--series")) o->series = v;
        else if (!strcmp(k, "--tau")) o->tau = atof(v);
        else {
            fprintf(stderr, "gg_peer: unknown option %s\n", k);
            return 1;
        }
    }
    if (argc % 2 == 0 || o->every < 1 || !(o->tau > 0.0)) {
        fprintf(stderr, "usage: gg_peer [--seed S] [--restitution R] [--relax T] [--burn-in T] [--run T]"
                        " [--kT E0] [--every K] [--tau T] [--data FILE] [--series FILE]\n");
        return 1;
    }
    return 0;
}

/* The Fig. 1 system with m = 2 and the Deltour-Barrat rotation off. */
static gg_config fig1_no_rotation(const struct options* o) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = 1024;
    c.area_fraction = 0.16;
    c.mass = 2.0;
    c.restitution = o->restitution;
    c.rotation_max = 0.0;
    c.drive = GG_DRIVE_PERIODIC;
    c.kick_period = 0.002;
    c.kick_amplitude = 0.001;
    c.kick_distribution = GG_KICK_UNIFORM;
    c.com_policy = GG_COM_SUBTRACT;
    c.init_kT = o->kT;
    c.seed = o->seed;
    return c;
}

/* atom_style sphere: id type diameter density x y z; the deck sets the mass
   to 2 after reading (the density column is a placeholder). */
static int write_data(const char* path, gg_sim* sim, const gg_config* c) {
    int64_t n = c->n_particles;
    double* xy = malloc(sizeof(double) * 2 * (size_t)n);
    double* v = malloc(sizeof(double) * 2 * (size_t)n);
    FILE* f = fopen(path, "w");
    int bad = !xy || !v || !f || gg_sim_get_positions(sim, xy, 2 * n) != GG_OK ||
              gg_sim_get_velocities(sim, GG_FRAME_LAB, v, 2 * n) != GG_OK;
    if (!bad) {
        fprintf(f, "granulargas initial state, seed %llu\n\n%lld atoms\n1 atom types\n\n",
                (unsigned long long)c->seed, (long long)n);
        fprintf(f, "0 %.17g xlo xhi\n0 %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n",
                c->box_length, c->box_length);
        for (int64_t i = 0; i < n; ++i)
            fprintf(f, "%lld 1 %.17g 1 %.17g %.17g 0\n", (long long)(i + 1), c->diameter,
                    xy[2 * i], xy[2 * i + 1]);
        fprintf(f, "\nVelocities\n\n");
        for (int64_t i = 0; i < n; ++i)
            fprintf(f, "%lld %.17g %.17g 0 0 0 0\n", (long long)(i + 1), v[2 * i], v[2 * i + 1]);
        bad = ferror(f);
    }
    if (f && fclose(f) != 0) bad = 1;
    free(xy);
    free(v);
    return bad;
}

/* The control variate y(t) = sum over kicks before t of eta_j exp(-(t - t_j)/tau),
   eta_j = (energy kick j injected - its exact mean (N - 1) m dV^2 / 3) / N,
   kept up to date by a kick observer (the same quantity as the deck's y). */
struct control {
    double y, t, tau, mean, n;
};

static int32_t on_kicks(void* user, const gg_sim* sim, const gg_kick_event* k, int64_t count) {
    (void)sim;
    struct control* c = user;
    for (int64_t i = 0; i < count; ++i) {
        c->y = c->y * exp(-(k[i].time - c->t) / c->tau) + (k[i].energy_injected - c->mean) / c->n;
        c->t = k[i].time;
    }
    return GG_CONTINUE;
}

struct moments {
    double e, v2, v4, y;
    long samples;
};

/* One sample at time t (written as t - t0). */
static int sample(gg_sim* sim, int64_t n, double mass, double* v, struct moments* m, FILE* series,
                  double t, double t0, const struct control* c) {
    if (gg_sim_get_velocities(sim, GG_FRAME_COM, v, 2 * n) != GG_OK) return 1;
    double s2 = 0.0, s4 = 0.0;
    for (int64_t i = 0; i < n; ++i) {
        double w = v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1];
        s2 += w;
        s4 += w * w;
    }
    double e = 0.5 * mass * s2 / (double)n;
    m->e += e;
    m->v2 += s2 / (double)n;
    m->v4 += s4 / (double)n;
    double y = c->y * exp(-(t - c->t) / c->tau);
    m->y += y;
    m->samples++;
    if (series) fprintf(series, "%.6f %.10e %.10e %.10e\n", t - t0, e, y, s4 / (double)n);
    return 0;
}

/* Run burn-in and run from t0 (samples, the control variate from t0 on). */
static int measure(gg_sim* sim, const gg_config* c, const struct options* o, double t0,
                   FILE* series, struct moments* m, gg_stats* s0) {
    int64_t n = c->n_particles;
    double* v = malloc(sizeof(double) * 2 * (size_t)n);
    struct control cv = {0.0, t0, o->tau,
                         (double)(n - 1) * c->mass * c->kick_amplitude * c->kick_amplitude / 3.0,
                         (double)n};
    gg_observer_def def;
    gg_observer_def_default(&def, sizeof def);
    def.user_data = &cv;
    def.batch_size = 256;
    gg_observer_id id;
    if (!v || gg_sim_observe_kicks(sim, &def, on_kicks, &id) != GG_OK) return fail("observer", sim);
    long burn_kicks = lround(o->burn_in / c->kick_period);
    long run_kicks = lround(o->run_time / c->kick_period);
    if (gg_sim_advance_until(sim, t0 + (double)burn_kicks * c->kick_period) != GG_OK)
        return fail("burn-in", sim);
    gg_stats_init(s0, sizeof *s0);
    gg_sim_get_stats(sim, s0);
    for (long k = o->every; k <= run_kicks; k += o->every) {
        /* just before the kick at t, as the deck samples at a kick period's last step */
        double t = t0 + (double)(burn_kicks + k) * c->kick_period;
        if (gg_sim_advance_until(sim, nextafter(t, 0.0)) != GG_OK) return fail("run", sim);
        if (sample(sim, n, c->mass, v, m, series, t, t0, &cv)) return fail("sample", sim);
    }
    if (gg_sim_advance_until(sim, t0 + (double)(burn_kicks + run_kicks) * c->kick_period) != GG_OK)
        return fail("run", sim);
    free(v);
    return 0;
}

int main(int argc, char** argv) {
    struct options o;
    if (parse(argc, argv, &o)) return 2;
    double cpu0 = cpu_seconds();
    gg_config c = fig1_no_rotation(&o);
    gg_sim* sim = NULL;
    if (gg_sim_create(&c, &sim) != GG_OK) return fail("create", NULL);
    gg_sim_get_config(sim, &c);
    double t0 = (double)lround(o.relax / c.kick_period) * c.kick_period;
    if (gg_sim_advance_until(sim, t0) != GG_OK) return fail("relaxation", sim);
    if (o.data && write_data(o.data, sim, &c)) return fail("writing the data file", sim);
    double cpu1 = cpu_seconds();

    FILE* series = o.series ? fopen(o.series, "w") : NULL;
    if (o.series && !series) return fail("series file", sim);
    struct moments m = {0.0, 0.0, 0.0, 0.0, 0};
    gg_stats s0, s1;
    if (measure(sim, &c, &o, t0, series, &m, &s0)) return 1;
    double cpu = cpu_seconds() - cpu1;
    gg_stats_init(&s1, sizeof s1);
    gg_sim_get_stats(sim, &s1);
    double span = (double)lround(o.run_time / c.kick_period) * c.kick_period;
    double samples = m.samples > 0 ? (double)m.samples : NAN;
    double v2 = m.v2 / samples, v4 = m.v4 / samples;
    printf("code=granulargas seed=%llu R=%.17g E=%.10e y=%.10e v2=%.10e a2=%.6e rate=%.6f "
           "samples=%ld sim_time=%.6f cpu=%.4f cpu_relax=%.4f collisions=%lld injected=%.6e "
           "dissipated=%.6e\n",
           o.seed, o.restitution, m.e / samples, m.y / samples, v2, v4 / (2.0 * v2 * v2) - 1.0,
           (double)(s1.collisions - s0.collisions) / span, m.samples, s1.time - t0, cpu,
           cpu1 - cpu0, (long long)(s1.collisions - s0.collisions),
           s1.energy_injected - s0.energy_injected, s1.energy_dissipated - s0.energy_dissipated);
    if (series) fclose(series);
    gg_sim_destroy(sim);
    return 0;
}
