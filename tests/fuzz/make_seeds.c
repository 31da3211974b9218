/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writes the initial fuzzing corpora: valid configurations, states and
   checkpoints of small scenes (free and driven, each engine feature on in
   some: rotation policies, keyed rotation draws, R < 1, the TC model, Poisson and Gaussian kicks,
   a free centre of mass), saved mid-run so that the calendar, the cell lists
   and the pending events are non-trivial; and each driven checkpoint again
   with its times forged (the checksum recomputed): the next kick at 1e10 and
   at DBL_MAX, the clock past the next kick, the epoch before the last kick.
   Mixtures (fuzz_mixture's input, and checkpoints of them and of rough
   disks): a binary and a ternary, rough, viscoelastic, a host law. Walls:
   a channel, a closed box under gravity, a vibrating floor (sine and
   sawtooth). Shear: undriven, and driven (a listed checkpoint).
   Usage: make_seeds CORPUS_DIR (writes CORPUS_DIR/{config,checkpoint,state,
   mixture}/seed_NN and CORPUS_DIR/checkpoint/time_NN_F). */
#include <float.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "granulargas/granulargas.h"

static void write_named(const char* path, const void* p, size_t n) {
    FILE* f = fopen(path, "wb");
    if (!f || fwrite(p, 1, n, f) != n) perror(path);
    if (f) fclose(f);
}

static void write_file(const char* dir, const char* sub, int k, const void* p, size_t n) {
    char path[512];
    snprintf(path, sizeof path, "%s/%s/seed_%02d", dir, sub, k);
    write_named(path, p, n);
}

/* The format's checksum: FNV-1a 64 over bytes 0..31, then the payload from 40. */
static void reseal(unsigned char* p, size_t size) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t k = 0; k < size; ++k)
        if (k < 32 || k >= 40) h = (h ^ p[k]) * 0x100000001b3ULL;
    memcpy(p + 32, &h, sizeof h);
}

/* Where the engine state begins in a checkpoint of a gas of one kind: the
   header, the configuration up to the thread count, shear_rate and
   wall_tangential_restitution, the mixture's six empty tables. */
enum { kState = 40 + (int)offsetof(gg_config, threads) + 16 + 6 * 8 };

/* Checkpoint k with one of its times (the clock, the next kick, the epoch at
   kState, + 8, + 16) forged. */
static void write_forged_times(const char* dir, int k, const unsigned char* buf, size_t n, double period) {
    double now, next;
    memcpy(&now, buf + kState, sizeof now);
    memcpy(&next, buf + kState + 8, sizeof next);
    const struct {
        int at;
        double t;
    } forged[] = {{kState + 8, 1e10}, {kState + 8, DBL_MAX}, {kState, next + period}, {kState + 16, now - 10.0 * period}};
    static unsigned char copy[1 << 20];
    for (size_t f = 0; f < sizeof forged / sizeof forged[0]; ++f) {
        memcpy(copy, buf, n);
        memcpy(copy + forged[f].at, &forged[f].t, sizeof forged[f].t);
        reseal(copy, n);
        char path[512];
        snprintf(path, sizeof path, "%s/checkpoint/time_%02d_%zu", dir, k, f);
        write_named(path, copy, n);
    }
}

/* fuzz_mixture's input (see there) for k = 0 .. 5, and a checkpoint of each. */
static void write_mixture_seeds(const char* dir) {
    for (int k = 0; k < 6; ++k) {
        unsigned char in[1024];
        size_t n = 0;
        gg_config c;
        gg_config_default(&c, sizeof c);
        c.n_particles = 12 + 8 * k;
        c.drive = k % 2 ? GG_DRIVE_PERIODIC : GG_DRIVE_NONE;
        c.tangential_restitution = k >= 2 ? 0.5 - 0.3 * k : -1.0;
        c.restitution_law = k == 4 ? GG_RESTITUTION_VISCOELASTIC : k == 5 ? GG_RESTITUTION_HOST : 0;
        c.viscoelastic_delta = 0.2;
        if (c.drive == GG_DRIVE_NONE) c.init_kT = 0.1;
        memcpy(in, &c, offsetof(gg_config, threads)); /* fuzz_mixture's layout */
        n += offsetof(gg_config, threads);
        const uint8_t s8 = k % 3 == 2 ? 2 : 1; /* 3 or 2 species */
        in[n++] = s8;
        const int s = 1 + s8;
        for (int q = 0; q < s; ++q) {
            const double props[4] = {1.0 + 0.2 * q, 1.0 + q, 0.5, 0.001 * (q + 1)};
            memcpy(in + n, props, sizeof props);
            n += sizeof props;
        }
        for (int q = 0; q < s * s; ++q) {
            const double r = 0.9 - 0.05 * (q / s + q % s);
            memcpy(in + n, &r, sizeof r);
            n += sizeof r;
        }
        in[n++] = (unsigned char)(k == 3 ? 1 : 0);
        if (k == 3)
            for (int i = 0; i < c.n_particles; ++i) in[n++] = (unsigned char)(i % s);
        const double answers[2] = {0.8, 0.3};
        memcpy(in + n, answers, sizeof answers);
        n += sizeof answers;
        write_file(dir, "mixture", k, in, n);
        /* Its checkpoint, mid-run (not for the host law: a loaded
           simulation has none). */
        if (c.restitution_law == GG_RESTITUTION_HOST) continue;
        double d[3], m[3];
        int64_t counts[3];
        for (int q = 0; q < s; ++q) {
            d[q] = 1.0 + 0.2 * q;
            m[q] = 1.0 + q;
            counts[q] = c.n_particles / s + (q < c.n_particles % s ? 1 : 0);
        }
        gg_mixture mix;
        gg_mixture_default(&mix, sizeof mix);
        mix.species_count = s;
        mix.counts = counts;
        mix.diameters = d;
        mix.masses = m;
        gg_sim* sim = NULL;
        if (gg_sim_create_mixture(&c, &mix, &sim) != GG_OK) continue;
        gg_sim_advance_events(sim, 60);
        static unsigned char buf[1 << 20];
        int64_t size = 0;
        if (gg_sim_save_buffer(sim, buf, sizeof buf, &size) == GG_OK) {
            char path[512];
            snprintf(path, sizeof path, "%s/checkpoint/mixture_%02d", dir, k);
            write_named(path, buf, (size_t)size);
        }
        gg_sim_destroy(sim);
    }
}

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    for (int k = 0; k < 16; ++k) {
        gg_config c;
        gg_config_default(&c, sizeof c);
        c.n_particles = 8 << (k % 4); /* up to 64 disks: small corpus entries */
        c.restitution = 0.2 * (k % 6);
        c.drive = k % 3;
        c.init_positions = k % 3;
        c.rotation_policy = k % 3;
        c.seed = (uint64_t)k;
        if (k == 6) c.tc_time = 1e-4;                /* the TC model */
        if (k == 3 || k == 5 || k == 13) c.rotation_draws = GG_ROTATION_DRAWS_KEYED; /* keyed angles, each policy */
        if (k == 7) c.kick_distribution = GG_KICK_GAUSSIAN;
        if (k == 8) c.com_policy = GG_COM_FREE;
        if (k >= 9 && k < 12) { /* walls (a channel, a closed box), gravity, a vibrating floor */
            c.init_positions = GG_INIT_RANDOM;
            c.boundary_y = GG_BOUNDARY_WALLS;
            c.boundary_x = k == 10 ? GG_BOUNDARY_WALLS : GG_BOUNDARY_PERIODIC;
            c.wall_restitution = 0.7;
            c.wall_elastic_speed = 1e-4;
            c.gravity_y = k >= 10 ? -0.01 : 0.0;
            c.vibrating_wall = k == 11 ? GG_WALL_Y_LOW : GG_WALL_NONE;
            c.vibration_amplitude = 0.005;
            c.vibration_frequency = 20.0;
        }
        if (k == 14) { /* a sawtooth floor under gravity */
            c.init_positions = GG_INIT_RANDOM;
            c.boundary_y = GG_BOUNDARY_WALLS;
            c.gravity_y = -0.01;
            c.vibrating_wall = GG_WALL_Y_LOW;
            c.vibration_path = GG_VIBRATION_SAWTOOTH;
            c.vibration_amplitude = 0.005;
            c.vibration_frequency = 20.0;
        }
        if (k >= 12 && k < 14) { /* Lees-Edwards shear, elastic and inelastic (undriven, periodic) */
            c.drive = GG_DRIVE_NONE;
            c.boundary_x = c.boundary_y = GG_BOUNDARY_PERIODIC;
            c.gravity_y = 0.0;
            c.vibrating_wall = GG_WALL_NONE;
            c.shear_rate = k == 12 ? 0.5 : 3.0;
        }
        if (k == 15) { /* driven Lees-Edwards shear: its windows listed */
            c.drive = GG_DRIVE_PERIODIC;
            c.shear_rate = 0.5;
        }
        if (c.drive == GG_DRIVE_NONE) c.init_kT = 0.1;
        write_file(argv[1], "config", k, &c, sizeof c);
        gg_sim* sim = NULL;
        if (gg_sim_create(&c, &sim) != GG_OK) continue;
        gg_sim_advance_events(sim, 50 + 20 * k);
        static unsigned char buf[1 << 20];
        int64_t n = 0;
        if (gg_sim_save_buffer(sim, buf, sizeof buf, &n) == GG_OK) {
            write_file(argv[1], "checkpoint", k, buf, (size_t)n);
            if (c.drive != GG_DRIVE_NONE) write_forged_times(argv[1], k, buf, (size_t)n, c.kick_period);
        }
        gg_sim_destroy(sim);
    }
    write_mixture_seeds(argv[1]);
    for (int k = 0; k < 3; ++k) { /* 16 disks on a lattice, random-ish velocities */
        double state[64];
        for (int i = 0; i < 16; ++i) {
            state[2 * i] = 0.125 + 0.25 * (i % 4);
            state[2 * i + 1] = 0.125 + 0.25 * (i / 4);
            state[32 + 2 * i] = 0.01 * ((i * 7 + k) % 5 - 2);
            state[32 + 2 * i + 1] = 0.01 * ((i * 3 + k) % 5 - 2);
        }
        write_file(argv[1], "state", k, state, sizeof state);
    }
    return 0;
}
