/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Shared by the investigation programs: key=value arguments, a minimal JSON
 * writer on stdout, checked calls, and configuration from arguments.
 */
#ifndef GG_INV_COMMON_H
#define GG_INV_COMMON_H

#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "granulargas/granulargas.h"
#include "granulargas/measure.h"

#define CHECK(call)                                                                  \
    do {                                                                             \
        gg_status st_ = (call);                                                      \
        if (st_ != GG_OK) {                                                          \
            fprintf(stderr, "%s:%d %s failed: %s (%s)\n", __FILE__, __LINE__, #call,  \
                    gg_status_string(st_), gg_last_error());                         \
            exit(1);                                                                 \
        }                                                                            \
    } while (0)

static int g_argc;
static char** g_argv;

/* Value of key=... among the arguments, or NULL. */
static const char* arg_str(const char* key, const char* def) {
    const size_t n = strlen(key);
    for (int i = 1; i < g_argc; ++i)
        if (strncmp(g_argv[i], key, n) == 0 && g_argv[i][n] == '=') return g_argv[i] + n + 1;
    return def;
}
static double arg_num(const char* key, double def) {
    const char* s = arg_str(key, NULL);
    return s ? atof(s) : def;
}
static long long arg_int(const char* key, long long def) {
    const char* s = arg_str(key, NULL);
    return s ? atoll(s) : def;
}

static double wall_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- JSON on stdout: one object, keys in order ---- */
static int g_json_first = 1;
static void json_key(const char* k) {
    printf(g_json_first ? "{\n\"%s\": " : ",\n\"%s\": ", k);
    g_json_first = 0;
}
static void json_num_value(double v) {
    if (isfinite(v))
        printf("%.10g", v);
    else
        printf("null");
}
static void json_num(const char* k, double v) {
    json_key(k);
    json_num_value(v);
}
static void json_str(const char* k, const char* v) {
    json_key(k);
    printf("\"%s\"", v);
}
static void json_arr(const char* k, const double* a, int64_t n) {
    json_key(k);
    putchar('[');
    for (int64_t i = 0; i < n; ++i) {
        if (i) putchar(',');
        json_num_value(a[i]);
    }
    putchar(']');
}
static void json_end(void) { printf("\n}\n"); }

/* A measurement result array (malloc'd; NULL and *n = 0 when unavailable). */
static double* result_array(const gg_measure* m, const char* name, int64_t* n) {
    *n = 0;
    if (gg_measure_get(m, name, NULL, 0, n) != GG_OK || *n <= 0) {
        *n = 0;
        return NULL;
    }
    double* a = malloc(sizeof(double) * (size_t)*n);
    if (!a || gg_measure_get(m, name, a, *n, n) != GG_OK) {
        free(a);
        *n = 0;
        return NULL;
    }
    return a;
}
static double result_scalar(const gg_measure* m, const char* name) {
    double v = NAN;
    if (gg_measure_get_scalar(m, name, &v) != GG_OK) return NAN;
    return v;
}
static void json_result(const char* key, const gg_measure* m, const char* name) {
    int64_t n;
    double* a = result_array(m, name, &n);
    json_arr(key, a, n);
    free(a);
}

/* The paper's system from arguments: N, phi, R, dV, T, m, policy, theta
   (degrees), tc, com, seed, init_kT, kick, drive. */
static void config_from_args(gg_config* c) {
    CHECK(gg_config_default(c, sizeof *c));
    c->n_particles = arg_int("N", 1024);
    c->area_fraction = arg_num("phi", 0.16);
    c->restitution = arg_num("R", 0.1);
    c->kick_amplitude = arg_num("dV", 0.001);
    c->kick_period = arg_num("T", 0.002);
    c->mass = arg_num("m", 1.0);
    c->seed = (uint64_t)arg_int("seed", 1);
    c->init_kT = arg_num("init_kT", 1e-3);
    c->tc_time = arg_num("tc", 0.0);
    c->rotation_max = arg_num("theta", 5.0) * 3.14159265358979323846 / 180.0;
    const char* p = arg_str("policy", "anyway");
    if (strcmp(p, "anyway") == 0)
        c->rotation_policy = GG_ROTATION_ROTATE_ANYWAY;
    else if (strcmp(p, "resample") == 0)
        c->rotation_policy = GG_ROTATION_RESAMPLE;
    else if (strcmp(p, "skip") == 0)
        c->rotation_policy = GG_ROTATION_SKIP;
    else if (strcmp(p, "off") == 0)
        c->rotation_max = 0.0;
    else {
        fprintf(stderr, "policy must be anyway, resample, skip or off\n");
        exit(2);
    }
    c->com_policy = strcmp(arg_str("com", "subtract"), "free") == 0 ? GG_COM_FREE : GG_COM_SUBTRACT;
    c->kick_distribution = strcmp(arg_str("kick", "uniform"), "gaussian") == 0 ? GG_KICK_GAUSSIAN
                                                                               : GG_KICK_UNIFORM;
    const char* d = arg_str("drive", "periodic");
    c->drive = strcmp(d, "poisson") == 0 ? GG_DRIVE_POISSON
               : strcmp(d, "none") == 0  ? GG_DRIVE_NONE
                                         : GG_DRIVE_PERIODIC;
    if (c->restitution >= 1.0 && strcmp(arg_str("elastic_drive", "no"), "yes") != 0) {
        c->drive = GG_DRIVE_NONE; /* the paper's R = 1: no energy input */
        c->rotation_max = 0.0;
    }
}

static void json_config(const gg_config* c) {
    json_num("N", (double)c->n_particles);
    json_num("phi", c->area_fraction);
    json_num("R", c->restitution);
    json_num("dV", c->kick_amplitude);
    json_num("T", c->kick_period);
    json_num("m", c->mass);
    json_num("seed", (double)c->seed);
    json_str("policy", arg_str("policy", "anyway"));
    json_num("theta_deg", c->rotation_max * 180.0 / 3.14159265358979323846);
    json_num("tc", c->tc_time);
    json_str("com", c->com_policy == GG_COM_FREE ? "free" : "subtract");
    json_num("drive", c->drive);
    json_num("kick", c->kick_distribution);
}

#endif
