/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Fortran layer's table of live handles.

   Fortran copies derived types bitwise where it pleases (function results,
   intrinsic assignment of components), so a handle variable cannot know by
   itself whether the C handle it holds is still alive, or whether it owns
   it. Here every handle the Fortran layer made is an entry; a variable
   holds a key (entry index and generation), and the entry says whether the
   handle lives and which variable (a serial number) owns it. A destroyed
   handle's entry is released with a new generation, so a stale key never
   reaches a freed handle or a newer one at the same address. The raw
   layer's gg_sim_destroy and gg_measure_destroy come through here too, so
   that a variable whose handle was destroyed through them knows it.

   One mutex guards the table: threads may create and destroy handles at
   once (an OpenMP sweep). It is held during the destroy itself, so that no
   handle created at a freed address is registered before the old entry is
   released. Not a public interface: only granulargas.f90 calls it. */
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>

#include "granulargas/granulargas.h"
#include "granulargas/measure.h"

enum { KIND_SIM = 1, KIND_MEASURE = 2 };

typedef struct {
    void* handle; /* NULL: the entry is free */
    uint32_t generation;
    int32_t kind;
    int64_t owner; /* serial of the owning variable; 0 = none */
} entry;

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static entry* table;
static int64_t used, capacity;
static int64_t last_serial;

static int64_t key_of(int64_t index) {
    return ((int64_t)table[index].generation << 32) | (index + 1);
}

/* The entry a key names, if it is that entry's current generation. */
static entry* lookup(int64_t key, int32_t kind) {
    const int64_t index = (key & 0xffffffff) - 1;
    if (key <= 0 || index < 0 || index >= used) return NULL;
    entry* e = &table[index];
    if (!e->handle || e->kind != kind || e->generation != (uint32_t)(key >> 32)) return NULL;
    return e;
}

static void release(entry* e) {
    e->handle = NULL;
    e->owner = 0;
    e->generation = e->generation == UINT32_MAX ? 1u : e->generation + 1u;
}

static gg_status destroy(void* handle, int32_t kind) {
    return kind == KIND_SIM ? gg_sim_destroy((gg_sim*)handle) : gg_measure_destroy((gg_measure*)handle);
}

/* A new serial number for a variable taking ownership (never 0). */
int64_t granulargas_fortran_serial(void) {
    pthread_mutex_lock(&lock);
    const int64_t s = ++last_serial;
    pthread_mutex_unlock(&lock);
    return s;
}

/* Registers a handle owned by `owner`; its key, or 0 when out of memory. */
int64_t granulargas_fortran_add(void* handle, int32_t kind, int64_t owner) {
    pthread_mutex_lock(&lock);
    int64_t index = 0;
    while (index < used && table[index].handle) ++index;
    if (index == used) {
        if (used == capacity) {
            const int64_t grown = capacity ? 2 * capacity : 16;
            entry* t = grown < INT32_MAX ? realloc(table, (size_t)grown * sizeof *t) : NULL;
            if (!t) {
                pthread_mutex_unlock(&lock);
                return 0;
            }
            table = t;
            capacity = grown;
        }
        table[used++] = (entry){NULL, 1u, 0, 0};
    }
    table[index].handle = handle;
    table[index].kind = kind;
    table[index].owner = owner;
    const int64_t key = key_of(index);
    pthread_mutex_unlock(&lock);
    return key;
}

/* The live handle of a key, or NULL. */
void* granulargas_fortran_get(int64_t key, int32_t kind) {
    pthread_mutex_lock(&lock);
    const entry* e = lookup(key, kind);
    void* h = e ? e->handle : NULL;
    pthread_mutex_unlock(&lock);
    return h;
}

/* 1 if the variable with serial `serial` owns the live handle of `key`. */
int32_t granulargas_fortran_owns(int64_t key, int32_t kind, int64_t serial) {
    pthread_mutex_lock(&lock);
    const entry* e = lookup(key, kind);
    const int32_t owns = e && serial != 0 && e->owner == serial;
    pthread_mutex_unlock(&lock);
    return owns;
}

/* Hands the ownership of a live handle to the variable `serial`. */
void granulargas_fortran_give(int64_t key, int32_t kind, int64_t serial) {
    pthread_mutex_lock(&lock);
    entry* e = lookup(key, kind);
    if (e) e->owner = serial;
    pthread_mutex_unlock(&lock);
}

/* Destroys the handle of `key` if it lives: the library's status (the entry
   is released on GG_OK only); GG_OK for a key whose handle is gone. */
gg_status granulargas_fortran_destroy(int64_t key, int32_t kind) {
    pthread_mutex_lock(&lock);
    entry* e = lookup(key, kind);
    gg_status st = GG_OK;
    if (e) {
        st = destroy(e->handle, kind);
        if (st == GG_OK) release(e);
    }
    pthread_mutex_unlock(&lock);
    return st;
}

/* The raw layer's destroy: the library's call, and on success the handle's
   entry (if the Fortran layer made it) is released. */
static gg_status destroy_raw(void* handle, int32_t kind) {
    pthread_mutex_lock(&lock);
    const gg_status st = destroy(handle, kind);
    if (st == GG_OK && handle)
        for (int64_t k = 0; k < used; ++k)
            if (table[k].handle == handle && table[k].kind == kind) release(&table[k]);
    pthread_mutex_unlock(&lock);
    return st;
}

gg_status granulargas_fortran_sim_destroy(gg_sim* sim) {
    return destroy_raw(sim, KIND_SIM);
}

gg_status granulargas_fortran_measure_destroy(gg_measure* measure) {
    return destroy_raw(measure, KIND_MEASURE);
}
