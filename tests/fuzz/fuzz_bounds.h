/* Shared by the fuzz targets: keep each unit of work bounded. The engine's
   cost is legitimately proportional to N, to the kicks and to the distance
   travelled over the cell size; scenes where one unit would need millions of
   those (disks crossing the box a million times per kick, 1e-300 kick
   periods) are valid but unboundedly slow, so they are not run here. */
#ifndef GG_FUZZ_BOUNDS_H
#define GG_FUZZ_BOUNDS_H

#include <math.h>

#include "granulargas/granulargas.h"

/* Advances the simulation over about 5% of the time a typical disk needs to
   cross the box, if that is a bounded amount of work. Returns the status,
   or GG_OK when skipped. */
static gg_status run_bounded(gg_sim* sim) {
    gg_config c;
    gg_stats s;
    c.struct_size = sizeof c;
    s.struct_size = sizeof s;
    if (gg_sim_get_config(sim, &c) != GG_OK || gg_sim_get_stats(sim, &s) != GG_OK) __builtin_trap();
    if (s.n_particles > 512 || !(c.box_length >= 1e-6 && c.box_length <= 1e6)) return GG_OK;
    const double L = c.box_length;
    const double v_rms = sqrt(2.0 * s.kinetic_energy / ((double)s.n_particles * c.mass));
    double v = v_rms;
    if (c.drive != GG_DRIVE_NONE && c.kick_amplitude > v) v = c.kick_amplitude;
    if (!(v <= 1e3 * L)) return GG_OK;
    if (v < 1e-6 * L) v = 1e-6 * L;
    const double duration = 0.05 * L / v;
    if (c.drive != GG_DRIVE_NONE && !(c.kick_period >= duration / 2000.0)) return GG_OK;
    return gg_sim_advance_time(sim, duration);
}

#endif
