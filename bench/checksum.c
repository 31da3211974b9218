/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * gg_checksum: runs a fixed set of scenes and prints, per scene, the
 * counters and an FNV-1a 64 hash of the final positions and velocities
 * (their bytes). Two builds that print the same lines simulate the same
 * trajectories bit for bit, so a refactoring that claims to change no
 * result can be checked by running this against the library before and
 * after it (bench/compare.sh does).
 *
 * The scenes cover every feature the event loop tests: free and driven
 * (periodic, Poisson, Gaussian kicks), rotation policies, restitution
 * below 1, the TC model, a free centre of mass, observers attached, the
 * storage order of large systems (N >= 16384, free and driven), and a run
 * cut by a checkpoint (saved and loaded by the same library).
 *
 * Usage: gg_checksum [--quick] [--threads N] [--split]
 *   --quick: fewer events, for a smoke run; --threads N: every simulation
 *   on N threads (gg_sim_set_threads, where the library has it), which must
 *   print the same lines as one thread. --split (the in-tree build only,
 *   bench/checksum_split.cpp): the kick's split passes forced on every
 *   simulation, even those too small to split on their own and on one
 *   thread, which must print the same lines too; each scene's count of split
 *   kicks and scans goes to stderr.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "granulargas/granulargas.h"

static int threads = 1;

#ifdef GG_CHECKSUM_SPLIT
static int split = 0;
void gg_checksum_force_split(gg_sim* sim, int32_t threads);
void gg_checksum_split_passes(const gg_sim* sim, int64_t* kicks, int64_t* scans);
#endif

static void die(const char* what, const gg_sim* sim) {
    fprintf(stderr, "gg_checksum: %s: %s\n", what, sim ? gg_sim_last_error(sim) : gg_last_error());
    exit(1);
}

static uint64_t fnv1a(const void* p, size_t n, uint64_t h) {
    const unsigned char* b = (const unsigned char*)p;
    for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 0x100000001b3ULL;
    return h;
}

static int32_t count_collisions(void* user, const gg_sim* sim, const gg_collision_event* ev, int64_t n) {
    (void)sim;
    uint64_t* h = (uint64_t*)user;
    *h = fnv1a(ev, sizeof *ev * (size_t)n, *h);
    return GG_CONTINUE;
}

static void report(const char* name, const gg_sim* sim, uint64_t observed) {
    gg_stats s;
    s.struct_size = sizeof s;
    if (gg_sim_get_stats(sim, &s) != GG_OK) die("gg_sim_get_stats", sim);
    const int64_t len = 2 * s.n_particles;
    double* a = malloc(sizeof(double) * (size_t)len);
    if (!a) die("out of memory", NULL);
    uint64_t h = 0xcbf29ce484222325ULL;
    if (gg_sim_get_positions(sim, a, len) != GG_OK) die("gg_sim_get_positions", sim);
    h = fnv1a(a, sizeof(double) * (size_t)len, h);
    if (gg_sim_get_velocities(sim, GG_FRAME_LAB, a, len) != GG_OK) die("gg_sim_get_velocities", sim);
    h = fnv1a(a, sizeof(double) * (size_t)len, h);
    free(a);
    printf("%-30s collisions=%lld kicks=%lld crossings=%lld stale=%lld roundoff=%lld t=%.17g "
           "E=%.17g state=%016llx",
           name, (long long)s.collisions, (long long)s.kicks, (long long)s.cell_crossings,
           (long long)s.stale_events, (long long)s.roundoff_contacts, s.time, s.kinetic_energy,
           (unsigned long long)h);
    if (observed) printf(" events=%016llx", (unsigned long long)observed);
    printf("\n");
    fflush(stdout);
#ifdef GG_CHECKSUM_SPLIT
    if (split) {
        int64_t kicks = 0, scans = 0;
        gg_checksum_split_passes(sim, &kicks, &scans);
        fprintf(stderr, "%-30s split kicks=%lld scans=%lld\n", name, (long long)kicks, (long long)scans);
    }
#endif
}


/* Puts sim on `threads` threads (a library without them: one), with the
   split passes forced where --split. */
static gg_sim* threaded(gg_sim* sim) {
#ifdef GG_CHECKSUM_SPLIT
    if (split) {
        gg_checksum_force_split(sim, threads);
        return sim;
    }
#endif
#ifdef GG_MAX_THREADS
    if (threads > 1 && gg_sim_set_threads(sim, threads) != GG_OK) die("gg_sim_set_threads", sim);
#endif
    return sim;
}

static gg_sim* make(const gg_config* c) {
    gg_sim* sim = NULL;
    if (gg_sim_create(c, &sim) != GG_OK) die("gg_sim_create", NULL);
    return threaded(sim);
}

static gg_config free_gas(int64_t n, double phi, uint64_t seed) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = n;
    c.area_fraction = phi;
    c.restitution = 1.0;
    c.rotation_max = 0.0;
    c.drive = GG_DRIVE_NONE;
    c.init_kT = 0.5;
    c.seed = seed;
    if (phi > 0.45) c.init_positions = GG_INIT_SQUARE_LATTICE;
    return c;
}

static gg_config driven(int64_t n, double period, uint64_t seed) {
    gg_config c;
    gg_config_default(&c, sizeof c);
    c.n_particles = n;
    c.kick_period = period;
    c.mass = 2.0;
    c.init_kT = 1.2e-3;
    c.seed = seed;
    return c;
}

static void run_collisions(const char* name, const gg_config* c, int64_t collisions) {
    gg_sim* sim = make(c);
    if (gg_sim_advance_collisions(sim, collisions) != GG_OK) die(name, sim);
    report(name, sim, 0);
    gg_sim_destroy(sim);
}

static void run_time(const char* name, const gg_config* c, double span, int observe) {
    gg_sim* sim = make(c);
    uint64_t h = 0xcbf29ce484222325ULL;
    if (observe) {
        gg_observer_def def;
        gg_observer_id id;
        gg_observer_def_default(&def, sizeof def);
        def.user_data = &h;
        def.batch_size = 64;
        if (gg_sim_observe_collisions(sim, &def, count_collisions, &id) != GG_OK) die(name, sim);
    }
    if (gg_sim_advance_time(sim, span) != GG_OK) die(name, sim);
    report(name, sim, observe ? h : 0);
    gg_sim_destroy(sim);
}

/* Half the events, a checkpoint through a buffer, the other half. */
static void run_checkpointed(const char* name, const gg_config* c, double span) {
    gg_sim* a = make(c);
    if (gg_sim_advance_time(a, 0.5 * span) != GG_OK) die(name, a);
    int64_t size = 0, written = 0;
    if (gg_sim_checkpoint_size(a, &size) != GG_OK) die(name, a);
    void* buf = malloc((size_t)size);
    if (!buf || gg_sim_save_buffer(a, buf, size, &written) != GG_OK) die(name, a);
    gg_sim_destroy(a);
    gg_sim* b = NULL;
    if (gg_sim_load_buffer(buf, written, &b) != GG_OK) die(name, NULL);
    threaded(b);
    free(buf);
    if (gg_sim_advance_time(b, 0.5 * span) != GG_OK) die(name, b);
    report(name, b, 0);
    gg_sim_destroy(b);
}

int main(int argc, char** argv) {
    int quick = 0;
    for (int a = 1; a < argc; ++a) {
        if (!strcmp(argv[a], "--quick"))
            quick = 1;
        else if (!strcmp(argv[a], "--threads") && a + 1 < argc)
            threads = atoi(argv[++a]);
#ifdef GG_CHECKSUM_SPLIT
        else if (!strcmp(argv[a], "--split"))
            split = 1;
#endif
        else {
            fprintf(stderr, "usage: gg_checksum [--quick] [--threads N] [--split]\n");
            return 2;
        }
    }
    if (threads < 1) {
        fprintf(stderr, "gg_checksum: --threads needs a count of at least 1\n");
        return 2;
    }
    const double f = quick ? 0.1 : 1.0;
    printf("# gg_checksum, granulargas %s\n", gg_version_string());

    gg_config c = free_gas(1000, 0.16, 1);
    run_collisions("free elastic phi=0.16", &c, (int64_t)(300000 * f));
    c = free_gas(1000, 0.5, 2);
    run_collisions("free elastic phi=0.5", &c, (int64_t)(300000 * f));
    c = free_gas(2000, 0.3, 3);
    c.restitution = 0.9;
    c.rotation_max = 0.1;
    run_collisions("free R=0.9 rotation", &c, (int64_t)(200000 * f));
    c = free_gas(1000, 0.2, 4);
    c.restitution = 0.7;
    c.tc_time = 1e-5;
    c.com_policy = GG_COM_FREE;
    run_collisions("free R=0.7 TC com-free", &c, (int64_t)(200000 * f));
    c = free_gas(20000, 0.16, 5);
    run_collisions("free elastic N=20000", &c, (int64_t)(600000 * f));

    c = driven(1024, 0.002, 6);
    run_time("driven fig1", &c, 20.0 * f, 0);
    run_time("driven fig1 observed", &c, 20.0 * f, 1);
    run_checkpointed("driven fig1 checkpointed", &c, 20.0 * f);
    c = driven(1024, 1e-4, 7);
    run_time("driven fig6 corner", &c, 2.0 * f, 0);
    c = driven(512, 0.002, 8);
    c.drive = GG_DRIVE_POISSON;
    c.kick_distribution = GG_KICK_GAUSSIAN;
    c.rotation_policy = GG_ROTATION_RESAMPLE;
    run_time("driven poisson gauss resample", &c, 20.0 * f, 1);
    c = driven(1024, 0.002, 9);
    c.restitution = 0.1;
    c.rotation_policy = GG_ROTATION_SKIP;
    c.tc_time = 1e-6;
    run_time("driven R=0.1 skip TC", &c, 10.0 * f, 1);
    c = driven(1024, 0.002, 10);
    c.rotation_max = 0.0;
    c.restitution = 0.5;
    run_time("driven no rotation", &c, 10.0 * f, 0);
    c = driven(16384, 0.002, 11);
    run_time("driven N=16384", &c, 0.2 * f, 0);
    c = free_gas(20000, 0.16, 12);
    run_checkpointed("free N=20000 checkpointed", &c, 1.0 * f);
    return 0;
}
