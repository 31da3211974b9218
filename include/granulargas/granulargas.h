/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file granulargas.h
 * @brief The granulargas C interface: a randomly driven two-dimensional
 *        granular gas of inelastic hard disks, simulated exactly by
 *        event-driven dynamics.
 *
 * The model is that of G. Peng and T. Ohta, "Steady state properties of a
 * driven granular medium" (section II): N equal disks in a periodic square
 * box collide with restitution R, the post-collision relative velocity is
 * rotated by a small random angle (Deltour and Barrat), and every disk
 * receives a random velocity increment at every kick.
 *
 * Conventions that hold for the whole interface:
 * - Every function returns a ::gg_status (GG_OK on success) unless stated.
 *   On failure a readable message is available from gg_sim_last_error()
 *   (per handle) and gg_last_error() (per thread). No C++ exception and no
 *   abort() ever leaves the library.
 * - Units are the caller's: lengths in units of the box side unless the
 *   caller changes box_length, times in the caller's time unit, masses in
 *   units of the disk mass. Energies are (1/2) m v^2.
 * - Arrays of 2D vectors are interleaved: x0, y0, x1, y1, ...; their length
 *   is always passed as a number of doubles and checked.
 * - Threads: one ::gg_sim handle must not be used by two threads at once;
 *   any number of handles may run in parallel in different threads. A call
 *   on a handle that another thread is using at that moment is refused
 *   with GG_ERR_BUSY and does nothing (an ownership flag taken for the
 *   duration of each call; callbacks on the thread that runs the handle
 *   may call its functions as documented).
 * - Ownership: the library owns everything behind a handle; arrays passed
 *   in are copied, arrays passed out are filled in the caller's memory.
 * - ABI: structs passed by pointer begin with `struct_size`: fill option
 *   structs with their `*_default()` function and output structs with their
 *   `*_init()` function (or set `struct_size` yourself). Fields are only ever
 *   appended. Every call accepts each `struct_size` that some released
 *   version had (docs/abi.md lists them): fields an older caller does not
 *   have take their defaults, and output structs are written only up to
 *   the caller's size. Other sizes are refused with GG_ERR_STRUCT_SIZE.
 *   Enum values and status codes are append-only; released signatures never
 *   change. Event records delivered as arrays (gg_collision_event, ...) have
 *   no `struct_size`: their layout is frozen, and a richer record comes with
 *   its own registration function (gg_sim_observe_collision_details()).
 */
#ifndef GRANULARGAS_GRANULARGAS_H
#define GRANULARGAS_GRANULARGAS_H

#include <stdint.h>

#include "granulargas/export.h"
#include "granulargas/version.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------ */
/** @name Status codes                                                      */
/* ------------------------------------------------------------------------ */
/**@{*/

/** Result of every call: one of the GG_OK / GG_STOPPED / GG_ERR_* values. */
typedef int32_t gg_status;

/** Status codes. Append-only: a released value never changes meaning. */
enum gg_status_code {
    GG_OK = 0,                 /**< Success. */
    GG_STOPPED = 1,            /**< Not an error: an observer or gg_sim_request_stop() asked the
                                    run to stop. */
    GG_ERR_NULL_POINTER = 2,   /**< A required pointer argument was NULL. */
    GG_ERR_STRUCT_SIZE = 3,    /**< An option struct's struct_size is not one this library knows. */
    GG_ERR_NOT_FINITE = 4,     /**< A parameter or array entry is NaN or infinite. */
    GG_ERR_OUT_OF_RANGE = 5,   /**< A parameter lies outside its documented range. */
    GG_ERR_INVALID_ARGUMENT = 6, /**< Parameters are inconsistent with each other. */
    GG_ERR_ARRAY_LENGTH = 7,   /**< An array length does not match what the call needs. */
    GG_ERR_OVERLAP = 8,        /**< Two disks overlap beyond ::GG_OVERLAP_TOLERANCE. */
    GG_ERR_OUTSIDE_BOX = 9,    /**< A position lies outside [0, L). */
    GG_ERR_PLACEMENT_FAILED = 10, /**< Random placement could not fit the disks; use a lattice. */
    GG_ERR_OUT_OF_MEMORY = 11, /**< An allocation failed. */
    GG_ERR_IN_CALLBACK = 12,   /**< The function may not be called from inside an observer callback. */
    GG_ERR_NOT_FOUND = 13,     /**< No observer with that id is registered, or (measure.h) no
                                    result with that name. */
    GG_ERR_CALLBACK_FAILED = 14, /**< An observer callback returned an error value. */
    GG_ERR_INTERNAL = 15,      /**< A bug in granulargas; the message says where. Please report it. */
    GG_ERR_NO_EVENTS = 16,     /**< The requested count of collisions or events is never reached:
                                    nothing can happen any more, or no collision came within the
                                    bound of gg_sim_advance_collisions(). */
    GG_ERR_COLLAPSE = 17,      /**< Inelastic collapse: collisions (or, for disks too fast for
                                    the clock's resolution, cell crossings) pile up without the
                                    clock advancing (see gg_sim_advance_until()); the state stays
                                    valid and the handle stays collapsed until its state or
                                    collision model is set anew. */
    GG_ERR_CHECKPOINT = 18,    /**< A checkpoint is truncated, damaged, of another format
                                    version or byte order, or describes an impossible state. */
    GG_ERR_IO = 19,            /**< A file could not be opened, read or written (message says why). */
    GG_ERR_NOT_ENOUGH_DATA = 20, /**< A measurement result needs more data than recorded so far
                                      (for example a fit with too few points). */
    GG_ERR_FIT_FAILED = 21,    /**< A fit did not converge or is degenerate (message says why). */
    GG_ERR_BUSY = 22           /**< The handle is in use by another thread at this moment; the call
                                    did nothing (one handle, one thread at a time). Since 0.2. */
};

/**
 * @brief Short English description of a status code.
 * @param status Any value; unknown values give "unknown status".
 * @return A static string; never NULL; never to be freed. Thread-safe.
 */
GG_API const char* gg_status_string(gg_status status);

/**
 * @brief Message of the last failing call made by this thread.
 * @return A thread-local string, valid until the next failing call on this
 *         thread; "" if nothing failed yet. Never NULL. Thread-safe.
 */
GG_API const char* gg_last_error(void);

/**
 * @brief The field of the caller's struct that the last failing call made
 *        by this thread was about, by name; "" if it was about none.
 *
 * Names the member of the struct the call was given whose value it
 * refused, as the C header spells it: a member of ::gg_config for
 * gg_sim_create() and gg_measure_create_detached() (for example
 * "kick_period"; for a diameter that cannot be, "diameter" or
 * "area_fraction", whichever of the two the caller set, "area_fraction"
 * when both or neither), of ::gg_collision_model for gg_sim_set_collision_model()
 * ("restitution", ...), of ::gg_measure_def for the fields every kind of
 * measurement shares ("start", "stop", "frame", "window", "blocks",
 * "interval", "kind", "repeat_window") and for those a kind reads
 * ("capacity", "bins", "cell_size", "range_max", "fit_min", "particles",
 * ...), and "struct_size" for any struct's size. The same
 * failure as gg_last_error() describes, in words: both are set by one
 * failing call, and neither changes on success. Failures about no one
 * field (a NULL pointer, a damaged checkpoint, a collapse) give "". So
 * that a host that maps
 * its own settings to these fields (a configuration file's keys) can point
 * at the one to change without reading the English message.
 * @return A static string; never NULL; never to be freed. Thread-safe
 *         (thread-local, like gg_last_error()). Since 0.3.
 */
GG_API const char* gg_last_error_field(void);

/**@}*/

/* ------------------------------------------------------------------------ */
/** @name Version                                                           */
/* ------------------------------------------------------------------------ */
/**@{*/

/**
 * @brief Version of the loaded library.
 *
 * Compare with ::GG_VERSION_NUMBER from the headers the program was built
 * with. Thread-safe; cannot fail.
 * @return MAJOR * 10000 + MINOR * 100 + PATCH.
 */
GG_API uint32_t gg_version(void);

/**
 * @brief Version of the loaded library as "MAJOR.MINOR.PATCH".
 * @return A static string. Thread-safe; cannot fail.
 */
GG_API const char* gg_version_string(void);

/**@}*/

/* ------------------------------------------------------------------------ */
/** @name Limits                                                            */
/* ------------------------------------------------------------------------ */
/**@{*/

/**
 * @brief Largest magnitude the library lets its arithmetic reach, so that no
 *        energy, squared speed or sum of them overflows double precision
 *        (DBL_MAX is 1.8e308; the margin of 10^28 covers the sums over N
 *        disks and the products of the collision rule).
 *
 * One rule, for what enters and for what the library computes: every disk
 * of every state a simulation holds has each velocity component v within
 * m N v^2 <= GG_MAGNITUDE_LIMIT and (v L)^2 <= GG_MAGNITUDE_LIMIT (m its
 * own mass, N disks, box side L), and each spin w within
 * I w^2 N <= GG_MAGNITUDE_LIMIT (I its moment of inertia).
 *
 * - Where values enter they are refused with GG_ERR_OUT_OF_RANGE, naming
 *   the value: gg_sim_create() and gg_sim_create_mixture() (also a mass
 *   with m N > GG_MAGNITUDE_LIMIT or m < 1 / GG_MAGNITUDE_LIMIT, a q m
 *   below 1 / GG_MAGNITUDE_LIMIT (q = I / (m r^2): a rough collision
 *   divides by q m as by m), a kick amplitude dV or initial thermal speed
 *   beyond the speed above),
 *   gg_sim_set_velocities(), gg_sim_set_angular_velocities(), loading a
 *   checkpoint (GG_ERR_CHECKPOINT), gg_measure_feed_sample().
 * - A run never passes it: an advance stops with GG_ERR_OUT_OF_RANGE, its
 *   message naming GG_MAGNITUDE_LIMIT, the event and the disk, before a kick
 *   or collision that would take a disk past it. That event is not made and
 *   the state is the one before it (velocities, spins, random streams,
 *   counters; the time is that of the last event before a refused kick, and
 *   that of the contact for a refused collision, as for a collision a host's
 *   restitution law refuses), valid, readable and savable, and its
 *   checkpoint loads. Every
 *   further advance stops there again until gg_sim_set_velocities() (or
 *   gg_sim_set_angular_velocities()) gives new values. A kick amplitude may
 *   be as large as the limit itself, so a gas kicked near it stops within
 *   a few kicks; one that heats up stops once its speeds reach it.
 * - What the library writes it reads: a checkpoint holds a state within the
 *   limit, which the loader accepts.
 *
 * The cost is nil in practice: kicks and collisions are checked one by one
 * only while the kinetic energy (injected less dissipated since the state
 * was set) is within a factor of about N of what the limit allows; a kick
 * otherwise costs one comparison.
 */
#define GG_MAGNITUDE_LIMIT 1e280

/**
 * @brief Smallest sample interval, as a fraction of the system's time scale
 *        tau, that a sample observer or a measurement accepts.
 *
 * tau is fixed when the observer is registered: the kick period T for a
 * driven gas; otherwise sigma / u, u the rms speed relative to the centre of
 * mass; 1 time unit for a gas at rest without drive. A smaller
 * interval would make an advance deliver billions of samples per collision.
 */
#define GG_MIN_SAMPLE_FRACTION 1e-6

/**
 * @brief Smallest kick period, as a fraction of the driven system's time
 *        scale tau = sigma / u, that gg_sim_create() accepts (since 0.3).
 *
 * u = max(dV, sqrt(2 kT / m)), the larger of the kick amplitude and the
 * initial thermal speed (kT counts only for GG_INIT_MAXWELL); tau = 1 time
 * unit when u = 0. Each kick costs O(N), so a smaller period would give
 * more than 10^7 kicks while a disk crosses its own diameter, and an
 * advance of one time unit would practically never end. The paper's Fig. 1
 * system accepts T >= 3.5e-8 (it uses 2e-3). The same bound holds for the
 * period 2 pi / omega of a moving vibrating wall (gg_config::vibration_frequency),
 * with tau = sigma / u as above (dV counting only with a drive; since 0.4):
 * a disk within the wall's reach needs a step of the wall's contact search
 * per period. A long advance can always be stopped with gg_sim_request_stop().
 */
#define GG_MIN_KICK_PERIOD_FRACTION 1e-7

/**@}*/

/* ------------------------------------------------------------------------ */
/** @name Configuration                                                     */
/* ------------------------------------------------------------------------ */
/**@{*/

/** How the Deltour-Barrat rotation treats a rotated relative velocity that
 *  would make the pair approach again (see docs/model.md for the effect). */
enum gg_rotation_policy {
    /** Rotate anyway (the default, the paper's rule read literally): a pair
     *  left touching and approaching collides again at once, and each repeat
     *  is counted and observed as a collision. Reproduces the paper's
     *  collision rates (docs/model.md). */
    GG_ROTATION_ROTATE_ANYWAY = 0,
    /** Draw the angle again until the pair separates: the accepted angle is
     *  uniform on the separating part of (-theta_max, theta_max). */
    GG_ROTATION_RESAMPLE = 1,
    /** Keep the unrotated post-collision velocity for that collision. */
    GG_ROTATION_SKIP = 2
};

/** Where the Deltour-Barrat angles come from (gg_config::rotation_draws).
 *  Since 0.4. See docs/model.md, "Where the angles come from". */
enum gg_rotation_draws {
    /** One random stream of the seed, drawn in the order the collisions are
     *  processed (the default, and every earlier version's trajectory bit
     *  for bit). */
    GG_ROTATION_DRAWS_STREAM = 0,
    /** Each collision's angles (the first, and GG_ROTATION_RESAMPLE's second)
     *  are a function of the seed, the two disks' ids, the collision time
     *  and the two disks' velocities just before it (which tell apart an
     *  immediate repeat at the same time) alone, independent of the order
     *  events are processed in (so that collisions of disjoint groups of
     *  disks may be processed in any order and give the same trajectory).
     *  A different trajectory from GG_ROTATION_DRAWS_STREAM for the same
     *  seed; statistically the same gas: the same uniform law of the angle
     *  and the same policies. */
    GG_ROTATION_DRAWS_KEYED = 1
};

/** When energy is injected. */
enum gg_drive_kind {
    GG_DRIVE_NONE = 0,     /**< No driving: a free (cooling or elastic) gas. */
    GG_DRIVE_PERIODIC = 1, /**< A kick at every t = k T, k = 1, 2, ... (the paper's). */
    GG_DRIVE_POISSON = 2,  /**< Kicks at Poisson times with mean spacing T. */
    GG_DRIVE_THERMOSTAT = 3 /**< No kicks: at every t = k T the velocities relative to the flow
                                 (sheared: u_x = gamma_dot (y - L/2); else the mean velocity)
                                 are scaled by one factor so that the kinetic temperature
                                 sum m |c|^2 / (2 N) equals gg_config::init_kT (which must then
                                 be > 0). Its energy is in gg_stats::energy_injected (either
                                 sign). See docs/shear.md. Since 0.4. */
};

/** The random velocity increment of one disk at one kick. */
enum gg_kick_distribution {
    /** Each component uniform in [-dV, dV] (the paper's eq. 3). */
    GG_KICK_UNIFORM = 0,
    /** Each component Gaussian with the same variance dV^2 / 3. */
    GG_KICK_GAUSSIAN = 1
};

/** What happens to the centre-of-mass velocity, which kicks do not conserve. */
enum gg_com_policy {
    /** Subtract the mean velocity from every disk after each kick (the paper's). */
    GG_COM_SUBTRACT = 0,
    /** Leave the centre of mass free to diffuse. */
    GG_COM_FREE = 1
};

/** Initial positions. */
enum gg_init_positions {
    /** Random sequential addition of non-overlapping disks (phi up to about 0.5). */
    GG_INIT_RANDOM = 0,
    /** A square lattice of ceil(sqrt(N))^2 sites, the first N filled (phi < pi/4). */
    GG_INIT_SQUARE_LATTICE = 1,
    /** A triangular lattice (rows offset by half a spacing), the densest
     *  start: up to about phi = 0.85 for N = 10^3, closer to 0.9069 for large N. */
    GG_INIT_HEX_LATTICE = 2,
    /** Random positions at the target area fraction, then compressed out of
     *  their overlaps (soft-disk overlap relaxation, docs/mixtures.md): for
     *  dense gases and mixtures where random addition finds no room, up to
     *  phi = 0.7 and beyond (a bidisperse 1:1.4 mixture jams near 0.84).
     *  Since 0.3. */
    GG_INIT_COMPRESSED = 3
};

/** Where a collision's normal restitution comes from (gg_config::restitution_law).
 *  Since 0.3. */
enum gg_restitution_law {
    /** gg_config::restitution, or a pair of species' own (gg_mixture::restitution). */
    GG_RESTITUTION_CONSTANT = 0,
    /** Viscoelastic spheres (Brilliantov and Poeschel): e(g) = 1 - C1 delta g^(1/5)
     *  + C2 delta^2 g^(2/5) with g the normal impact speed, C1 = 1.15344, C2 = (3/5) C1^2 and
     *  delta = gg_config::viscoelastic_delta; e tends to 1 for slow impacts. See
     *  gg_viscoelastic_restitution() and docs/mixtures.md. */
    GG_RESTITUTION_VISCOELASTIC = 1,
    /** The host's function, set with gg_sim_set_restitution_callback(), gives each
     *  collision's restitution from the impact; an advance without one fails with
     *  GG_ERR_INVALID_ARGUMENT. */
    GG_RESTITUTION_HOST = 2
};

/** Initial velocities. */
enum gg_init_velocities {
    /** Gaussian components, total momentum removed, rescaled so that the
     *  kinetic energy is exactly N kT (2D: kT = m <v^2> / 2). A single disk
     *  (N = 1) with its momentum removed is at rest: its energy is 0
     *  whatever kT (give it a velocity with gg_sim_set_velocities()). */
    GG_INIT_MAXWELL = 0,
    /** All disks at rest. */
    GG_INIT_AT_REST = 1
};

/** What bounds the box along one axis (gg_config::boundary_x, boundary_y).
 *  Since 0.4. See docs/walls.md. */
enum gg_boundary {
    /** Periodic: a disk leaving at one side enters at the other (the paper's box). */
    GG_BOUNDARY_PERIODIC = 0,
    /** A flat hard wall at each end, the lines x = 0 and x = L (y for the y axis):
     *  a disk's centre stays at least its radius from each, and a disk meeting
     *  one reverses its normal velocity times gg_config::wall_restitution. A wall
     *  on one side only is not offered (the other side would be periodic into a
     *  wall). */
    GG_BOUNDARY_WALLS = 1
};

/** The path the vibrating wall follows (gg_config::vibration_path), inward
 *  from its place by A (1 + f(phase + omega t)). Since 0.4. See docs/walls.md. */
enum gg_vibration_path {
    GG_VIBRATION_SINE = 0,    /**< f = sin: velocity A omega cos(phase + omega t). */
    /** f = the sawtooth 2 frac(theta / (2 pi)) - 1: the wall moves inward at the
     *  constant speed A omega / pi from 0 to 2 A, then drops back at once, away
     *  from the gas (no disk is met by the drop). Contact times are exact: a
     *  quadratic per stretch of the path. */
    GG_VIBRATION_SAWTOOTH = 1
};

/** Which wall vibrates (gg_config::vibrating_wall). The wall must be one of
 *  a walled axis. Since 0.4. See docs/walls.md. */
enum gg_wall {
    GG_WALL_NONE = 0,   /**< No wall moves. */
    GG_WALL_X_LOW = 1,  /**< The wall at x = 0. */
    GG_WALL_X_HIGH = 2, /**< The wall at x = L. */
    GG_WALL_Y_LOW = 3,  /**< The wall at y = 0 (a vibrated bed's floor, with gravity -y). */
    GG_WALL_Y_HIGH = 4  /**< The wall at y = L. */
};

/**
 * @brief Everything that defines a simulation. Fill with gg_config_default().
 *
 * Exactly one of `diameter` and `area_fraction` must be positive; the other
 * must be 0 and is derived from phi = pi N sigma^2 / (4 L^2).
 */
typedef struct gg_config {
    uint32_t struct_size;   /**< sizeof(gg_config) of the caller; set by gg_config_default(). */
    uint32_t reserved0;     /**< Must be 0 (padding kept explicit for other languages). */
    int64_t n_particles;    /**< N >= 1. Default 1024. */
    double box_length;      /**< L > 0, side of the periodic square box. Default 1. */
    double diameter;        /**< sigma > 0, or 0 to derive it from area_fraction. Default 0. */
    double area_fraction;   /**< phi in (0, pi/(2 sqrt 3)], or 0 to derive it from diameter. Default 0.16. */
    double mass;            /**< m > 0, mass of every disk, within ::GG_MAGNITUDE_LIMIT. Default 1. */
    double restitution;     /**< R in [0, 1]. Default 0.8. */
    double rotation_max;    /**< theta_max in radians, in [0, pi]; 0 turns the rotation off. Default 5 degrees. */
    int32_t rotation_policy; /**< A ::gg_rotation_policy. Default GG_ROTATION_ROTATE_ANYWAY. */
    int32_t drive;          /**< A ::gg_drive_kind. Default GG_DRIVE_PERIODIC. */
    double kick_period;     /**< T > 0 (required when drive != NONE), and at least
                                 ::GG_MIN_KICK_PERIOD_FRACTION of the system's time scale;
                                 with GG_DRIVE_THERMOSTAT the interval of its rescalings.
                                 Default 0.002. */
    double kick_amplitude;  /**< dV >= 0, in velocity units, within ::GG_MAGNITUDE_LIMIT (a run
                                 stops before a kick would take a disk past the limit). Default 0.001. */
    int32_t kick_distribution; /**< A ::gg_kick_distribution. Default GG_KICK_UNIFORM. */
    int32_t com_policy;     /**< A ::gg_com_policy. Default GG_COM_SUBTRACT. */
    int32_t init_positions; /**< A ::gg_init_positions. Default GG_INIT_RANDOM. */
    int32_t init_velocities; /**< A ::gg_init_velocities. Default GG_INIT_MAXWELL. */
    double init_kT;         /**< kT >= 0 of the initial Maxwellian, energy units; the velocities it
                                 gives must lie within ::GG_MAGNITUDE_LIMIT. With
                                 GG_DRIVE_THERMOSTAT (since 0.4) also the thermostat's
                                 temperature, then > 0 (GG_ERR_OUT_OF_RANGE). Default 1e-3. */
    uint64_t seed;          /**< Seed of all random streams; same seed, same run. Default 1. */
    double tc_time;         /**< TC model (Luding and McNamara) against inelastic collapse: a
                                 collision within tc_time of either disk's previous collision is
                                 elastic (R = 1). 0 turns it off. Default 0. */
    double tangential_restitution; /**< beta in [-1, 1], rough disks: the tangential relative
                                 velocity of the contact points becomes -beta times itself; -1 is
                                 smooth (no spin is kept), +1 perfectly rough. Independent of the
                                 rotation (rotation_max). Default -1. Since 0.3. */
    int32_t restitution_law; /**< A ::gg_restitution_law. Default GG_RESTITUTION_CONSTANT. Since 0.3. */
    int32_t reserved1;      /**< Must be 0. Since 0.3. */
    double viscoelastic_delta; /**< delta >= 0 of GG_RESTITUTION_VISCOELASTIC, in (velocity)^(-1/5)
                                 (ignored by the other laws). Default 0. Since 0.3. */
    double inertia;         /**< q = I / (m r^2) in (0, 1] of every disk (1/2 for a uniform disk,
                                 1 for a ring), with q m >= 1 / ::GG_MAGNITUDE_LIMIT (else
                                 GG_ERR_OUT_OF_RANGE); matters only for rough disks. A mixture's species
                                 have their own (gg_mixture::inertia). Default 0.5. Since 0.3. */
    int32_t boundary_x;     /**< A ::gg_boundary for the x axis. Default GG_BOUNDARY_PERIODIC.
                                 With walls on an axis only GG_INIT_RANDOM places disks clear of
                                 them (a start that puts a disk into a wall fails with
                                 GG_ERR_PLACEMENT_FAILED), and gg_sim_set_positions() refuses a disk
                                 closer than its radius to a wall (GG_ERR_OVERLAP). Since 0.4. */
    int32_t boundary_y;     /**< A ::gg_boundary for the y axis. Default GG_BOUNDARY_PERIODIC. Since 0.4. */
    double wall_restitution; /**< e_w in [0, 1]: a disk meeting a wall at normal speed u leaves
                                 it at e_w u (the tangential velocity and the spin are kept unless
                                 wall_tangential_restitution makes the walls rough). Default 1.
                                 Since 0.4. */
    double wall_elastic_speed; /**< u_e >= 0, velocity units: impacts on a wall slower than u_e
                                 are elastic (as the TC model makes disk collisions), so that a
                                 disk bouncing under gravity on an inelastic wall makes finitely
                                 many bounces per unit time. 0 = off: such a disk then ends in an
                                 inelastic collapse at the wall (GG_ERR_COLLAPSE). Default 0.
                                 Since 0.4. */
    double gravity_x;       /**< g_x, acceleration (length / time^2), finite; nonzero only along
                                 an axis with walls (along a periodic axis the disks would
                                 accelerate without bound), and N m |g| L within
                                 GG_MAGNITUDE_LIMIT's energy bound (GG_ERR_OUT_OF_RANGE).
                                 Default 0. Since 0.4. */
    double gravity_y;       /**< g_y, as gravity_x. Default 0. Since 0.4. */
    int32_t vibrating_wall; /**< A ::gg_wall: the wall that moves, inward from its place by
                                 A (1 + sin(phase + omega t)) (so it never leaves the box; or the
                                 sawtooth of vibration_path). It
                                 must bound a walled axis (GG_ERR_INVALID_ARGUMENT). A disk meeting
                                 it leaves at the wall's velocity plus wall_restitution times the
                                 relative normal velocity, reversed; the work the wall does is
                                 gg_stats::energy_injected_walls. Default GG_WALL_NONE. Since 0.4. */
    int32_t vibration_path; /**< A ::gg_vibration_path: the vibrating wall's path (another value:
                                 GG_ERR_OUT_OF_RANGE). Default GG_VIBRATION_SINE. Since 0.4. */
    double vibration_amplitude; /**< A >= 0, length, with 2 A + the largest diameter below L / 2
                                 (GG_ERR_OUT_OF_RANGE). 0: the wall stays put (the fixed wall's
                                 trajectory, bit for bit). Default 0. Since 0.4. */
    double vibration_frequency; /**< omega >= 0, radians per time unit, with A omega within a
                                 quarter of the speed limit and, while the wall moves (A > 0),
                                 a period 2 pi / omega of at least ::GG_MIN_KICK_PERIOD_FRACTION
                                 of the time scale tau that the kick period obeys
                                 (GG_ERR_OUT_OF_RANGE). 0: the wall stays put at its place, as
                                 for A = 0. Default 0. Since 0.4. */
    double vibration_phase; /**< The phase at t = 0, radians, finite. Default 0. Since 0.4. */
    int32_t threads;        /**< Threads one simulation runs its kicks on, in [1, ::GG_MAX_THREADS]
                                 (0, negative or larger: GG_ERR_OUT_OF_RANGE). The trajectory,
                                 every counter and every energy are bit for bit the same for
                                 every value: only where the work runs changes, so a checkpoint
                                 does not keep it (a loaded simulation runs on 1 until
                                 gg_sim_set_threads()). Split over the threads: the uniform kick of
                                 equal disks, the removal of the mean velocity, the near list's
                                 predictions after each kick and its pair search, when each
                                 thread gets at least 32768 disks and timing the passes finds
                                 them faster split (so a smaller gas runs as on one); or from
                                 as many disks per thread as the environment variable
                                 GRANULARGAS_SPLIT_THRESHOLD gives when the library loads (a
                                 whole number in [0, 2^30]; anything else is ignored), untimed,
                                 for tests. Where those passes split, a window's events between
                                 two kicks run by independent groups of disks over the threads
                                 too, if the disks are of one kind, smooth, in a periodic box,
                                 with the rotation off or its angles keyed by the collision
                                 (rotation_draws), and nothing is to stop or be observed inside
                                 the window (no end time, collision count, sample or collision
                                 observer before the next kick; docs/parallel_events.md).
                                 Everything else runs on the calling thread. On a 2-core
                                 machine shared with other work, 2 threads have measured 0.5-1.3
                                 times as fast as 1 (docs/parallel_events.md). The threads are
                                 the library's own,
                                 started at creation (or by gg_sim_set_threads()) and ended by
                                 gg_sim_destroy(); they work only inside the gg_sim_advance_*()
                                 calls, sleep between kicks, and never call the host's callbacks
                                 (observers and a host's restitution law run on the calling
                                 thread). A process that forks must not use such a simulation in
                                 the child (its threads stay in the parent). Default 1 (no thread
                                 is started). Since 0.4. */
    int32_t rotation_draws; /**< A ::gg_rotation_draws: where the rotation angles come from
                                 (another value: GG_ERR_OUT_OF_RANGE). Fixed at creation
                                 (gg_sim_set_collision_model() keeps it) and kept by
                                 checkpoints. Default GG_ROTATION_DRAWS_STREAM. Since 0.4. */
    double shear_rate;      /**< gamma_dot >= 0, 1 / time: Lees-Edwards boundaries (uniform shear
                                 flow u_x = gamma_dot (y - L/2)); the image of the box above it
                                 slides at +gamma_dot L along x. 0 (the default) is the periodic
                                 box, bit for bit. Requires both axes periodic and no gravity
                                 (GG_ERR_INVALID_ARGUMENT); any drive may act; gamma_dot L must
                                 be within a quarter of the speed limit (GG_ERR_OUT_OF_RANGE).
                                 The boundary's work is gg_stats::energy_injected_shear. See
                                 docs/shear.md. Since 0.4. */
    double wall_tangential_restitution; /**< beta_w in [-1, 1], the walls' tangential restitution,
                                 in the convention of tangential_restitution: the tangential
                                 velocity of a disk's contact point with the wall (in the wall's
                                 frame) becomes -beta_w times itself, exchanging momentum along
                                 the wall with the disk's spin (moment of inertia q m r^2, q =
                                 inertia or the species' gg_mixture::inertia). -1 (the default,
                                 and what a caller of an older, shorter gg_config gets) is the
                                 smooth wall: tangential velocity and spin kept, every trajectory
                                 as before bit for bit; +1 perfectly rough. Any other value on a
                                 scene with walls keeps every disk's spin (also with smooth
                                 disk-disk collisions) and counts the energy lost,
                                 (m q / (1 + q)) (1 - beta_w^2) g_t^2 / 2, in
                                 gg_stats::energy_dissipated_walls. Non-finite:
                                 GG_ERR_NOT_FINITE; outside [-1, 1]: GG_ERR_OUT_OF_RANGE.
                                 See docs/walls.md. Since 0.4. */
} gg_config;

/** The largest gg_config::threads and gg_sim_set_threads() accept. */
#define GG_MAX_THREADS 256

/**
 * @brief Fill a configuration with the defaults (the paper's Fig. 1 system
 *        with m = 1).
 * @param config      Caller's struct, overwritten.
 * @param struct_size sizeof(gg_config) as the caller sees it.
 * @return GG_ERR_NULL_POINTER, GG_ERR_STRUCT_SIZE for a size this library
 *         does not know, GG_OK otherwise. Thread-safe.
 */
GG_API gg_status gg_config_default(gg_config* config, uint32_t struct_size);

/**@}*/

/* ------------------------------------------------------------------------ */
/** @name Simulation                                                        */
/* ------------------------------------------------------------------------ */
/**@{*/

/** Opaque handle to one simulation. Create with gg_sim_create(). */
typedef struct gg_sim gg_sim;

/**
 * @brief Validate a configuration and build a simulation with its initial state.
 * @param config Read only; copied (the caller keeps ownership).
 * @param out    Receives the new handle, owned by the caller until
 *               gg_sim_destroy(); set to NULL on failure (nothing leaks).
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE; GG_ERR_NOT_FINITE,
 *         GG_ERR_OUT_OF_RANGE or GG_ERR_INVALID_ARGUMENT for the first bad
 *         field, with a message naming it (gg_last_error()), including
 *         values beyond ::GG_MAGNITUDE_LIMIT;
 *         GG_ERR_PLACEMENT_FAILED when random placement cannot fit the
 *         disks; GG_ERR_OUT_OF_MEMORY. Thread-safe (touches no shared state).
 */
GG_API gg_status gg_sim_create(const gg_config* config, gg_sim** out);

/**
 * @brief Destroy a simulation and everything it owns.
 * @param sim A handle from gg_sim_create(), or NULL (then nothing happens).
 * @return GG_OK, or GG_ERR_IN_CALLBACK (and nothing is destroyed) when
 *         called from one of this simulation's observer callbacks;
 *         GG_ERR_BUSY while another thread uses the handle.
 *
 * The caller must know that no other thread is using the simulation or one of
 * its measurements and that none will start to: the handle's memory is
 * freed, and a call racing with that is a use after free. GG_ERR_BUSY
 * reports only the other thread's call that is already inside the library;
 * it cannot protect one that starts during the destruction.
 */
GG_API gg_status gg_sim_destroy(gg_sim* sim);

/**
 * @brief Message of the last failing call on this handle.
 * @param sim A handle, or NULL.
 * @return A string owned by the handle, valid until the next call on it;
 *         "" if none failed; "invalid handle" for NULL. Never NULL.
 */
GG_API const char* gg_sim_last_error(const gg_sim* sim);

/**
 * @brief The effective configuration, with the derived diameter and area
 *        fraction both filled in (they agree, so the result can be passed
 *        to gg_sim_create() again).
 * @param sim A handle.
 * @param out Caller's struct; out->struct_size must be set by the caller
 *            (gg_config_default() does); written up to that size.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE.
 */
GG_API gg_status gg_sim_get_config(const gg_sim* sim, gg_config* out);

/**
 * @brief Run until simulated time `t_end`; every event with time <= t_end
 *        is processed. Stopping does not touch the state, so a run split
 *        over several calls is bitwise identical to one call.
 * @param sim   A handle.
 * @param t_end Finite, >= the current time, in simulation time units.
 * @return GG_OK; GG_STOPPED when an observer asked to stop (the time is then
 *         that of the event being delivered, or later for batched
 *         observers) or gg_sim_request_stop() did (before the next event); GG_ERR_CALLBACK_FAILED;
 *         GG_ERR_OUT_OF_MEMORY when a measurement (measure.h) ran out of memory
 *         (the message names it); GG_ERR_IN_CALLBACK;
 *         GG_ERR_NOT_FINITE or GG_ERR_OUT_OF_RANGE for a bad t_end;
 *         GG_ERR_COLLAPSE when max(10^5, 100 N) collisions in a row happen
 *         at the same time value (inelastic collapse, typically R near 0
 *         with the rotation off); the run stops there, before the
 *         collision that would have been one too many, and the state is
 *         valid and can be read and saved. The handle then stays collapsed:
 *         every advance returns GG_ERR_COLLAPSE at once, without progress,
 *         until gg_sim_set_velocities(), gg_sim_set_positions() or
 *         gg_sim_set_collision_model() gives it a new state or model
 *         (a checkpoint keeps the collapsed state, as it keeps everything).
 *         Also GG_ERR_COLLAPSE, with its own message, when the clock
 *         cannot advance: 65536 cell crossings at one time value (checked
 *         every max(65536, 8 N) events), a disk crossing cells faster than
 *         the clock resolves
 *         there (about 10^13 box lengths per time unit at t = 1); the disks
 *         are then filed afresh where they are, and slower velocities
 *         resume the run;
 *         GG_ERR_OUT_OF_RANGE, the message naming ::GG_MAGNITUDE_LIMIT,
 *         before a kick or collision that would take a disk past that
 *         limit: the event is not made, the state is the one before it
 *         (valid, readable, savable) and every further advance stops there
 *         again until new velocities are set (see ::GG_MAGNITUDE_LIMIT);
 *         GG_ERR_NOT_FINITE if the state has become non-finite (a guard
 *         that the limits of ::GG_MAGNITUDE_LIMIT keep from firing);
 *         GG_ERR_BUSY.
 */
GG_API gg_status gg_sim_advance_until(gg_sim* sim, double t_end);

/**
 * @brief Run for a span of simulated time: gg_sim_advance_until(sim, now + duration).
 * @param sim      A handle.
 * @param duration Finite and >= 0.
 * @return As gg_sim_advance_until().
 */
GG_API gg_status gg_sim_advance_time(gg_sim* sim, double duration);

/**
 * @brief Run until `count` more collisions have happened. The time is then
 *        that of the last of them.
 * A count that may never be reached ends in bounded time with
 * GG_ERR_NO_EVENTS. Without drive (or with kicks of dV = 0, which change no
 * relative velocity): at once when nothing moves; at the first check
 * (after max(65536, 8 N) cell crossings, or at a kick) when every disk has
 * the same velocity (exactly: no pair can ever meet); otherwise at the first
 * check after no collision has happened while the disks moved, at their
 * rms speed relative to the centre of mass, 100 L^2 / sigma (a pair whose
 * relative orbit closes without touching has covered it by then;
 * docs/model_limits.md). The time is then where the search gave up, and the run
 * can go on from there.
 * @param sim   A handle.
 * @param count >= 0.
 * @return As gg_sim_advance_until(), and GG_ERR_NO_EVENTS as above.
 */
GG_API gg_status gg_sim_advance_collisions(gg_sim* sim, int64_t count);

/**
 * @brief Run until `count` more events (collisions plus kicks, the paper's
 *        definition of an event) have happened.
 * @param sim   A handle.
 * @param count >= 0.
 * @return As gg_sim_advance_collisions().
 */
GG_API gg_status gg_sim_advance_events(gg_sim* sim, int64_t count);

/**
 * @brief Ask a running advance to stop at its next event, from any thread
 *        or from a signal handler (Ctrl-C, a cancel button, a deadline).
 *
 * The advance running on `sim` (gg_sim_advance_until(), _time(),
 * _collisions(), _events()) returns GG_STOPPED before it processes its next
 * event, sample or kick, with the state consistent and usable, exactly as if
 * an observer had returned GG_STOP there: a run continued afterwards is
 * bitwise the one that never stopped. Batched observers receive what was
 * buffered before the call returns. A request made while no advance runs is
 * kept, and the next advance returns GG_STOPPED before its first event; the
 * advance that returns GG_STOPPED because of it withdraws it. Several
 * requests before that count as one. An advance that ends for another reason
 * first (its end time, an observer's GG_STOP, an error) leaves the request
 * pending for the next one.
 *
 * The request is polled once per event with one relaxed atomic load (the
 * cost is within the timing noise, docs/performance.md); between two
 * events the longest wait is one kick, O(N).
 *
 * Thread-safety: callable from any thread while another thread runs the
 * handle, and async-signal-safe (a lock-free atomic store; no allocation,
 * no lock, no message is written, not even for NULL). The caller must know
 * that the handle is alive: a request racing with gg_sim_destroy() is a use
 * after free, as for every call. Allowed from observer callbacks (the
 * advance then stops before its next event). Not saved in checkpoints.
 * @param sim A handle.
 * @return GG_OK; GG_ERR_NULL_POINTER for NULL (gg_last_error() is not
 *         changed). Since 0.3.
 */
GG_API gg_status gg_sim_request_stop(gg_sim* sim);

/**
 * @brief Withdraw a stop request that no advance has taken yet.
 *
 * A host that asks for a stop from another thread or a signal handler
 * (gg_sim_request_stop()) cannot always know whether its request came
 * before the advance ended for another reason: then the request is still
 * pending and would stop the next advance before its first event. Called
 * after the advance has returned, this withdraws such a request, so that the
 * next advance runs (a host's Ctrl-C handling: the interrupted call reports
 * the interruption, the next one is not stopped by it). A request that an
 * advance took (it returned GG_STOPPED because of it) is already withdrawn.
 *
 * Thread-safety: as gg_sim_request_stop(): any thread, async-signal-safe (one
 * lock-free atomic exchange; no allocation, no lock, no message), and the
 * caller must know that the handle is alive. Called while an advance runs,
 * it races with that advance taking the request: either may win.
 * @param sim     A handle.
 * @param pending If not NULL, receives 1 if a request was pending (it is now
 *                withdrawn), else 0.
 * @return GG_OK; GG_ERR_NULL_POINTER for a NULL sim (gg_last_error() is not
 *         changed). Since 0.3.
 */
GG_API gg_status gg_sim_withdraw_stop_request(gg_sim* sim, int32_t* pending);

/**
 * @brief Counters and energies of a simulation. Fill struct_size with
 *        gg_stats_init() (or set it) before reading.
 *
 * Sizes accepted: 112 (0.1), 120 (0.2, repeat_collisions), 128 (0.3,
 * rotational_energy), 160 (0.4, wall_collisions .. potential_energy) and 168
 * (0.4, energy_injected_shear).
 */
typedef struct gg_stats {
    uint32_t struct_size;      /**< sizeof(gg_stats) of the caller; set by gg_stats_init(). */
    uint32_t reserved0;        /**< Written as 0. */
    double time;               /**< Current simulated time. */
    int64_t n_particles;       /**< N. */
    int64_t collisions;        /**< Collisions so far. */
    int64_t kicks;             /**< Kicks so far. */
    int64_t events;            /**< collisions + kicks. */
    int64_t cell_crossings;    /**< Internal bookkeeping events (cell changes). */
    int64_t stale_events;      /**< Predictions found invalid when they came due. */
    double kinetic_energy;     /**< Sum of (1/2) m v^2, lab frame. */
    double kinetic_energy_com; /**< The same in the centre-of-mass frame. */
    double energy_injected;    /**< Total energy injected by kicks (after centre-of-mass removal) and,
                                    since 0.4, by a vibrating wall (energy_injected_walls), the
                                    Lees-Edwards boundary (energy_injected_shear) and the
                                    thermostat (GG_DRIVE_THERMOSTAT: the rest, of either sign). */
    double energy_dissipated;  /**< Total energy lost in collisions (since 0.4, with walls too:
                                    energy_dissipated_walls). */
    double initial_kinetic_energy; /**< Kinetic energy when the velocities were last set (create,
                                        gg_sim_set_velocities() or gg_sim_set_angular_velocities()),
                                        rotational energy included; 0 for a single disk created with
                                        GG_INIT_MAXWELL, which is at rest. */
    int64_t roundoff_contacts; /**< Predicted contacts that the collision found not approaching
                                    (touching pairs whose normal speed is lost in round-off):
                                    handled as resting contacts, no velocity change, not counted
                                    as collisions. See docs/model_limits.md. */
    int64_t repeat_collisions; /**< Since 0.2. Collisions that were immediate repeats (also counted
                                    in `collisions`): the pair's previous collision left it touching
                                    and approaching (GG_ROTATION_ROTATE_ANYWAY only). Defined in
                                    docs/model.md; flagged GG_COLLISION_REPEAT in
                                    gg_sim_observe_collision_details(). A checkpoint of format 2
                                    (before 0.2) restarts it at 0. */
    double rotational_energy;  /**< Since 0.3. Sum of (1/2) I w^2 of rough disks (0 for smooth ones);
                                    not in kinetic_energy. The energy balance is
                                    kinetic_energy + rotational_energy - initial_kinetic_energy =
                                    energy_injected - energy_dissipated. */
    int64_t wall_collisions; /**< Since 0.4. Collisions with walls (not in `collisions`). */
    double energy_dissipated_walls; /**< Since 0.4. Energy lost at walls; also in energy_dissipated. */
    double energy_injected_walls; /**< Since 0.4. Work done on the disks by the vibrating wall (the
                                  kinetic energy it gave, before the dissipation of the same
                                  impacts, which is in energy_dissipated_walls); also in
                                  energy_injected. */
    double potential_energy; /**< Since 0.4. -sum m g . r over the disks (0 without gravity). With
                                  gravity the energy balance between two reads of the stats is:
                                  the change of kinetic_energy + rotational_energy +
                                  potential_energy = the change of energy_injected -
                                  energy_dissipated. */
    double energy_injected_shear; /**< Since 0.4. Work done on the disks by the Lees-Edwards
                                  boundary (gg_config::shear_rate): the kinetic energy changes of
                                  disks crossing the sliding y boundary and of collisions across
                                  it, the viscous heating; also in energy_injected. 0 unsheared. */
} gg_stats;

/**
 * @brief Prepare a ::gg_stats for gg_sim_get_stats(): zeroes it and sets
 *        struct_size.
 * @param stats       Caller's struct, overwritten up to struct_size bytes.
 * @param struct_size sizeof(gg_stats) as the caller sees it.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE for a size no
 *         version had. Thread-safe. Since 0.2.
 */
GG_API gg_status gg_stats_init(gg_stats* stats, uint32_t struct_size);

/**
 * @brief Read counters and energies. O(N) for the energies.
 * @param sim A handle.
 * @param out Caller's struct; out->struct_size must be set (gg_stats_init());
 *            written up to that size.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE; GG_ERR_BUSY.
 */
GG_API gg_status gg_sim_get_stats(const gg_sim* sim, gg_stats* out);

/**
 * @brief The stress of a sheared gas (gg_config::shear_rate > 0; see
 *        docs/shear.md). Fill struct_size with gg_shear_stress_init().
 *
 * Units: stresses are momentum flux in 2D, mass / time^2 (energy per area);
 * temperature is energy (k_B = 1). Components are in the order xx, xy, yx,
 * yy, with x the flow and y the gradient. The pressure tensor is
 * P = kinetic + collisional; the viscous heating of the boundary is
 * -P_yx gamma_dot L^2 per unit time (P_yx < 0 under shear), so for an elastic
 * gas d(kinetic energy)/dt = -P_yx gamma_dot L^2 on average. Since 0.4.
 */
typedef struct gg_shear_stress {
    uint32_t struct_size;  /**< sizeof(gg_shear_stress) of the caller; set by gg_shear_stress_init(). */
    uint32_t reserved0;    /**< Written as 0. */
    double time;           /**< The simulation's time now. */
    double shear_rate;     /**< gamma_dot, 1 / time. */
    double offset;         /**< delta in [0, L), length: how far the image above the box is shifted in x now. */
    double temperature;    /**< Peculiar temperature now, sum m |c|^2 / (2 N), with c = v - u(y) and
                                u_x(y) = gamma_dot (y - L/2) the imposed flow. */
    double kinetic[4];     /**< Kinetic stress now, sum m c_a c_b / L^2. */
    double collisional[4]; /**< Collisional stress averaged over [since, time]: the sum over the
                                collisions in it of r_ij,a dp_i,b (r_ij = r_i - r_j at contact, at
                                the image that met; dp_i the impulse on i), over L^2 (time - since);
                                0 when time = since. */
    double since;          /**< Start of the collisional average: creation, gg_sim_reset_shear_stress()
                                or the load of a checkpoint (the sums are not saved). */
    int64_t collisions;    /**< Collisions in the collisional average. */
    double work;           /**< gg_stats::energy_injected_shear, energy. */
} gg_shear_stress;

/**
 * @brief Prepare a ::gg_shear_stress: zeroes it and sets struct_size.
 * @param stress      Caller's struct, overwritten up to struct_size bytes.
 * @param struct_size sizeof(gg_shear_stress) as the caller sees it.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE for a size no
 *         version had. Thread-safe. Since 0.4.
 */
GG_API gg_status gg_shear_stress_init(gg_shear_stress* stress, uint32_t struct_size);

/**
 * @brief Read the stress, temperature and boundary work of a sheared gas.
 *        O(N).
 * @param sim A handle of a sheared scene (gg_config::shear_rate > 0).
 * @param out Caller's struct; out->struct_size must be set
 *            (gg_shear_stress_init()); written up to that size.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE;
 *         GG_ERR_INVALID_ARGUMENT for a scene without shear (its collisions
 *         are not summed); GG_ERR_BUSY. Not thread-safe on one handle.
 *         Since 0.4.
 */
GG_API gg_status gg_sim_get_shear_stress(const gg_sim* sim, gg_shear_stress* out);

/**
 * @brief Start a new collisional average now (gg_shear_stress::since).
 * @param sim A handle of a sheared scene.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_INVALID_ARGUMENT without shear;
 *         GG_ERR_BUSY. Not thread-safe on one handle. Since 0.4.
 */
GG_API gg_status gg_sim_reset_shear_stress(gg_sim* sim);

/**
 * @brief The flow velocity profile now: the mean lab-frame velocity of the
 *        disks whose centres lie in each of `bins` equal slabs of y.
 * @param sim    A handle (any scene; with shear, the profile a linear
 *               u_x(y) = gamma_dot (y - L/2) is checked against).
 * @param bins   Number of slabs, in [1, N].
 * @param u      Caller's array of 2 * bins doubles (velocity units), written
 *               (u_x, u_y) per slab from y = 0 up; NaN for an empty slab.
 * @param counts Caller's array of `bins` int64_t, the disks per slab, or NULL.
 * @param length Length of u: must be 2 * bins.
 * @return GG_OK; GG_ERR_NULL_POINTER (u); GG_ERR_OUT_OF_RANGE (bins or
 *         length); GG_ERR_BUSY. Not thread-safe on one handle. The caller
 *         owns both arrays. Since 0.4.
 */
GG_API gg_status gg_sim_get_velocity_profile(const gg_sim* sim, int32_t bins, double* u, int64_t* counts,
                                             int64_t length);

/** Frame in which velocities are reported. */
enum gg_frame {
    GG_FRAME_LAB = 0, /**< As stored. */
    GG_FRAME_COM = 1  /**< Minus the mean velocity of all disks. */
};

/**
 * @brief Positions at the current time, wrapped into [0, L)^2.
 * @param sim    A handle.
 * @param xy     Caller's array of `length` doubles, filled x0, y0, x1, y1, ...
 * @param length Must be 2 N.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_ARRAY_LENGTH.
 */
GG_API gg_status gg_sim_get_positions(const gg_sim* sim, double* xy, int64_t length);

/**
 * @brief Velocities, in the lab or the centre-of-mass frame.
 * @param sim    A handle.
 * @param frame  A ::gg_frame.
 * @param v      Caller's array of `length` doubles, filled vx0, vy0, ...
 * @param length Must be 2 N.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_OUT_OF_RANGE for a bad frame;
 *         GG_ERR_ARRAY_LENGTH.
 */
GG_API gg_status gg_sim_get_velocities(const gg_sim* sim, int32_t frame, double* v, int64_t length);

/**
 * @brief Positions and velocities of the disks first, ..., first + count - 1
 *        only: what gg_sim_get_positions() and gg_sim_get_velocities() give
 *        for them, at O(count) cost in the lab frame (the centre-of-mass
 *        frame costs one O(N) mean). For observers that need a few disks.
 * @param sim    A handle.
 * @param first  First disk, in [0, N].
 * @param count  Number of disks, >= 0, first + count <= N.
 * @param frame  A ::gg_frame for the velocities.
 * @param xy     Caller's array of `length` doubles for the positions
 *               (wrapped into [0, L)), or NULL to skip them.
 * @param v      Caller's array of `length` doubles for the velocities, or
 *               NULL to skip them.
 * @param length Must be 2 count.
 * @return GG_OK; GG_ERR_NULL_POINTER (sim, or both arrays NULL);
 *         GG_ERR_OUT_OF_RANGE for a bad range or frame; GG_ERR_ARRAY_LENGTH;
 *         GG_ERR_BUSY. Allowed from callbacks. Since 0.2.
 */
GG_API gg_status gg_sim_get_disks(const gg_sim* sim, int64_t first, int64_t count, int32_t frame,
                                  double* xy, double* v, int64_t length);

/**
 * @brief Replace all positions. The array is copied.
 * @param sim    A handle.
 * @param xy     2 N doubles, interleaved, each in [0, L).
 * @param length Must be 2 N.
 * Ends a collapse (GG_ERR_COLLAPSE): the collapse watch starts afresh.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_ARRAY_LENGTH;
 *         GG_ERR_NOT_FINITE; GG_ERR_OUTSIDE_BOX; GG_ERR_OVERLAP if two disks
 *         are closer than sigma (1 - ::GG_OVERLAP_TOLERANCE) (in a sheared
 *         box, since 0.4, also through the images shifted by the offset now,
 *         gg_shear_stress::offset);
 *         GG_ERR_IN_CALLBACK; GG_ERR_BUSY. On any error the simulation is
 *         unchanged.
 */
GG_API gg_status gg_sim_set_positions(gg_sim* sim, const double* xy, int64_t length);

/**
 * @brief Replace all velocities, as given (no centre-of-mass removal). The
 *        array is copied. Resets initial_kinetic_energy, and the cumulative
 *        injected and dissipated energies to 0. Ends a collapse
 *        (GG_ERR_COLLAPSE): the collapse watch starts afresh.
 * @param sim    A handle.
 * @param v      2 N finite doubles, interleaved.
 * @param length Must be 2 N.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_ARRAY_LENGTH;
 *         GG_ERR_NOT_FINITE; GG_ERR_OUT_OF_RANGE for a component beyond
 *         ::GG_MAGNITUDE_LIMIT (the message names the disk);
 *         GG_ERR_IN_CALLBACK; GG_ERR_BUSY. On any error the simulation is
 *         unchanged.
 */
GG_API gg_status gg_sim_set_velocities(gg_sim* sim, const double* v, int64_t length);

/** Relative overlap, 1 - d / sigma, that validation accepts. */
#define GG_OVERLAP_TOLERANCE 1e-9

/**
 * @brief Check the state: all positions, velocities and energies (kinetic,
 *        injected, dissipated) finite, every disk inside the box (in the
 *        cell it is filed in), no pair closer than
 *        sigma (1 - ::GG_OVERLAP_TOLERANCE). O(N). Allowed from callbacks.
 * @param sim           A handle.
 * @param worst_overlap If not NULL, receives the largest 1 - d / sigma over
 *                      pairs closer than sigma, else 0.
 * @return GG_OK, GG_ERR_NOT_FINITE, GG_ERR_OUTSIDE_BOX, GG_ERR_OVERLAP or
 *         GG_ERR_BUSY.
 */
GG_API gg_status gg_sim_validate(const gg_sim* sim, double* worst_overlap);

/**
 * @brief The collision rule of a simulation: the part of ::gg_config that
 *        may change during a run. Fill with gg_collision_model_default() or
 *        gg_sim_get_collision_model(). Since 0.2.
 */
typedef struct gg_collision_model {
    uint32_t struct_size;    /**< sizeof(gg_collision_model) of the caller. */
    uint32_t reserved0;      /**< Must be 0. */
    double restitution;      /**< R in [0, 1], as gg_config::restitution. */
    double rotation_max;     /**< theta_max in [0, pi], as gg_config::rotation_max. */
    int32_t rotation_policy; /**< A ::gg_rotation_policy. */
    int32_t reserved1;       /**< Must be 0. */
    double tc_time;          /**< >= 0, as gg_config::tc_time (0 = off). */
    double tangential_restitution; /**< beta in [-1, 1], as gg_config::tangential_restitution. Since 0.3. */
    int32_t restitution_law; /**< A ::gg_restitution_law, as gg_config::restitution_law. Since 0.3. */
    int32_t reserved2;       /**< Must be 0. Since 0.3. */
    double viscoelastic_delta; /**< >= 0, as gg_config::viscoelastic_delta. Since 0.3. */
} gg_collision_model;

/**
 * @brief Fill a collision model with the defaults of gg_config_default().
 * @param model       Caller's struct, overwritten up to struct_size bytes.
 * @param struct_size sizeof(gg_collision_model) as the caller sees it.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE. Thread-safe.
 */
GG_API gg_status gg_collision_model_default(gg_collision_model* model, uint32_t struct_size);

/**
 * @brief Read the current collision model.
 * @param sim A handle.
 * @param out Caller's struct with struct_size set; written up to that size.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE; GG_ERR_BUSY.
 */
GG_API gg_status gg_sim_get_collision_model(const gg_sim* sim, gg_collision_model* out);

/**
 * @brief Change the collision rule of a live simulation, for the rest of the
 *        run: restitution, rotation, rotation policy, TC model (for example
 *        to leave an inelastic collapse by switching on the rotation or the
 *        TC model). Positions, velocities, clocks, counters and random
 *        streams stay, and so does gg_config::rotation_draws (fixed at
 *        creation); gg_sim_get_config() and checkpoints report the new
 *        model. When the TC model is switched on, no earlier collision
 *        counts as recent. Ends a collapse: the collapse watch starts
 *        afresh. Measurements keep the parameters they were created with.
 * @param sim   A handle.
 * @param model Read only; checked as gg_sim_create() checks these fields.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE; GG_ERR_NOT_FINITE
 *         or GG_ERR_OUT_OF_RANGE naming the field; GG_ERR_INVALID_ARGUMENT
 *         for a reserved field set; GG_ERR_IN_CALLBACK; GG_ERR_BUSY. On any
 *         error the simulation is unchanged.
 */
GG_API gg_status gg_sim_set_collision_model(gg_sim* sim, const gg_collision_model* model);

/**
 * @brief Change the number of threads a simulation runs its kicks on (see
 *        gg_config::threads), for example after gg_sim_load_checkpoint(),
 *        which starts on 1. The trajectory does not depend on it: a run
 *        continued on any number of threads gives the same bits as on one.
 *        The simulation's old threads end before this returns and the new
 *        count's start (none for 1). gg_sim_get_config() reports the count.
 * @param sim     A handle.
 * @param threads In [1, ::GG_MAX_THREADS].
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_OUT_OF_RANGE naming "threads"
 *         (then nothing changes); GG_ERR_IN_CALLBACK; GG_ERR_BUSY. Not
 *         thread-safe on one handle (as every call that changes it). Since 0.4.
 */
GG_API gg_status gg_sim_set_threads(gg_sim* sim, int32_t threads);

/**@}*/

/* ------------------------------------------------------------------------ */
/** @name Mixtures and rough disks                                          */
/* ------------------------------------------------------------------------ */
/**@{*/

/** Most species a mixture may have. Since 0.3. */
#define GG_MAX_SPECIES 64

/**
 * @brief The species of a mixture: each has a diameter, a mass, a moment of
 *        inertia and a kick amplitude, and each pair of species its own
 *        normal restitution. Fill with gg_mixture_default(); pass to
 *        gg_sim_create_mixture(). Since 0.3.
 *
 * Arrays are the caller's, read during gg_sim_create_mixture() only (copied).
 * Diameters and masses are in units of the configuration's: species s has
 * diameter diameters[s] sigma and mass masses[s] m, where sigma is
 * gg_config::diameter, or, when the configuration gives the area fraction,
 * the unit that makes the disks of all species cover that fraction of the
 * box. A mixture of one species with diameter 1 and mass 1 is the gas
 * gg_sim_create() makes (the same physics; not the same run, which takes the
 * mixture's version of the event loop). Disk ids 0 .. N - 1 belong to the
 * species in order (counts[0] disks of species 0 first, then species 1, ...)
 * unless `species` gives each disk's species.
 */
typedef struct gg_mixture {
    uint32_t struct_size;          /**< sizeof(gg_mixture); set by gg_mixture_default(). */
    int32_t species_count;         /**< S in [1, ::GG_MAX_SPECIES]. Default 1. */
    const int64_t* counts;         /**< S counts >= 0 adding up to gg_config::n_particles, or NULL
                                        when `species` is given (exactly one of the two). Default NULL. */
    const double* diameters;       /**< S diameters > 0, in units of sigma; the largest must stay below
                                        half the box, the smallest (times sigma) must square to a
                                        nonzero double. NULL: all 1. Default NULL. */
    const double* masses;          /**< S masses > 0, in units of gg_config::mass, within
                                        ::GG_MAGNITUDE_LIMIT. NULL: all 1. Default NULL. */
    const double* inertia;         /**< S moments of inertia q = I / (m r^2) in (0, 1], each with
                                        q m >= 1 / ::GG_MAGNITUDE_LIMIT (m the species' mass). NULL:
                                        all gg_config::inertia. Default NULL. */
    const double* kick_amplitudes; /**< S kick amplitudes dV >= 0 (velocity units), each species'
                                        kicks of the drive. NULL: all gg_config::kick_amplitude.
                                        Default NULL. */
    const double* restitution;     /**< S x S normal restitutions in [0, 1], row-major and symmetric
                                        (restitution[a S + b] = restitution[b S + a]), each pair's own
                                        for GG_RESTITUTION_CONSTANT; NaN for a pair that follows
                                        gg_config::restitution (and gg_sim_set_collision_model()).
                                        NULL: every pair follows it. Default NULL. */
    const int32_t* species;        /**< N species in [0, S), disk by disk, or NULL to number the disks
                                        by `counts`. Default NULL. */
} gg_mixture;

/**
 * @brief Fill a mixture with the defaults: one species, every array NULL.
 * @param mixture     Caller's struct, overwritten up to struct_size bytes.
 * @param struct_size sizeof(gg_mixture) as the caller sees it.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE. Thread-safe. Since 0.3.
 */
GG_API gg_status gg_mixture_default(gg_mixture* mixture, uint32_t struct_size);

/**
 * @brief Validate a configuration and a mixture and build a simulation of
 *        the mixture with its initial state.
 *
 * Initial positions: GG_INIT_RANDOM places the largest disks first; dense
 * mixtures need GG_INIT_COMPRESSED (lattices are spaced for the largest
 * diameter). GG_INIT_MAXWELL gives every disk velocities of temperature
 * init_kT (each species' variance kT / m_s), the total momentum removed and
 * the translational energy exactly N kT; rough disks (tangential_restitution
 * > -1) also spins of temperature kT (variance kT / I_s). The drive kicks
 * species s with amplitude kick_amplitudes[s]; the centre of mass removed
 * by GG_COM_SUBTRACT is the mass-weighted one.
 * @param config  As for gg_sim_create(); copied.
 * @param mixture The species; its arrays are copied.
 * @param out     Receives the new handle, or NULL on failure.
 * @return As gg_sim_create(): GG_ERR_NOT_FINITE, GG_ERR_OUT_OF_RANGE or
 *         GG_ERR_INVALID_ARGUMENT naming the first bad field
 *         (gg_last_error_field() gives a member of ::gg_config or of
 *         ::gg_mixture, e.g. "diameters", "restitution"); GG_ERR_NULL_POINTER
 *         for NULL pointers or a NULL where an array is required;
 *         GG_ERR_PLACEMENT_FAILED; GG_ERR_OUT_OF_MEMORY. Thread-safe. Since 0.3.
 */
GG_API gg_status gg_sim_create_mixture(const gg_config* config, const gg_mixture* mixture, gg_sim** out);

/**
 * @brief Number of species: 1 for a simulation made by gg_sim_create().
 * @param sim   A handle.
 * @param count Receives S.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_BUSY. Since 0.3.
 */
GG_API gg_status gg_sim_get_species_count(const gg_sim* sim, int32_t* count);

/**
 * @brief The species of every disk (0 for all disks of gg_sim_create()).
 * @param sim     A handle.
 * @param species Caller's array of `length` values.
 * @param length  Must be N.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_ARRAY_LENGTH; GG_ERR_BUSY. Since 0.3.
 */
GG_API gg_status gg_sim_get_species(const gg_sim* sim, int32_t* species, int64_t length);

/** One species' properties, absolute (the configuration's units applied).
 *  Prepare with gg_species_info_init(). Sizes accepted: 48 (0.3). Since 0.3. */
typedef struct gg_species_info {
    uint32_t struct_size;   /**< sizeof(gg_species_info); set by gg_species_info_init(). */
    uint32_t reserved0;     /**< Written as 0. */
    int64_t count;          /**< Disks of this species. */
    double diameter;        /**< sigma_s, length units. */
    double mass;            /**< m_s. */
    double inertia;         /**< q_s = I_s / (m_s r_s^2). */
    double kick_amplitude;  /**< dV_s (0 without a drive). */
} gg_species_info;

/**
 * @brief Prepare a ::gg_species_info: zeroes it and sets struct_size.
 * @param info        Caller's struct, overwritten up to struct_size bytes.
 * @param struct_size sizeof(gg_species_info) as the caller sees it.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE. Thread-safe. Since 0.3.
 */
GG_API gg_status gg_species_info_init(gg_species_info* info, uint32_t struct_size);

/**
 * @brief The properties of species `s`.
 * @param sim  A handle.
 * @param s    In [0, S).
 * @param out  Caller's struct with struct_size set; written up to that size.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE; GG_ERR_OUT_OF_RANGE
 *         for a bad species; GG_ERR_BUSY. Since 0.3.
 */
GG_API gg_status gg_sim_get_species_info(const gg_sim* sim, int32_t s, gg_species_info* out);

/**
 * @brief The normal restitution of collisions between species a and b under
 *        GG_RESTITUTION_CONSTANT: the pair's own, or the collision model's.
 * @param sim         A handle.
 * @param a           A species in [0, S).
 * @param b           A species in [0, S).
 * @param restitution Receives it.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_OUT_OF_RANGE; GG_ERR_BUSY. Since 0.3.
 */
GG_API gg_status gg_sim_get_pair_restitution(const gg_sim* sim, int32_t a, int32_t b, double* restitution);

/**
 * @brief Give the pair of species (a, b) its own normal restitution for the
 *        rest of the run (both orders), or NaN to let it follow the model's
 *        restitution again. Ends a collapse as gg_sim_set_collision_model() does.
 * @param sim         A handle.
 * @param a           A species in [0, S).
 * @param b           A species in [0, S).
 * @param restitution In [0, 1], or NaN.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_OUT_OF_RANGE naming "restitution"
 *         or the species; GG_ERR_IN_CALLBACK; GG_ERR_BUSY. On error nothing
 *         changes. Since 0.3.
 */
GG_API gg_status gg_sim_set_pair_restitution(gg_sim* sim, int32_t a, int32_t b, double restitution);

/**
 * @brief Angular velocities (radians per time unit, counter-clockwise) of
 *        every disk; 0 for smooth disks between smooth walls, whose spin
 *        is never kept (rough walls, gg_config::wall_tangential_restitution,
 *        keep it).
 * @param sim    A handle.
 * @param w      Caller's array of `length` values.
 * @param length Must be N.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_ARRAY_LENGTH; GG_ERR_BUSY. Allowed
 *         from callbacks. Since 0.3.
 */
GG_API gg_status gg_sim_get_angular_velocities(const gg_sim* sim, double* w, int64_t length);

/**
 * @brief Replace every disk's angular velocity (kept from now on even while
 *        the disks are smooth). Resets initial_kinetic_energy and the
 *        injected and dissipated totals as gg_sim_set_velocities() does.
 * @param sim    A handle.
 * @param w      N finite values; each with I w^2 N within ::GG_MAGNITUDE_LIMIT.
 * @param length Must be N.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_ARRAY_LENGTH; GG_ERR_NOT_FINITE;
 *         GG_ERR_OUT_OF_RANGE naming the disk; GG_ERR_IN_CALLBACK; GG_ERR_BUSY.
 *         On error nothing changes. Since 0.3.
 */
GG_API gg_status gg_sim_set_angular_velocities(gg_sim* sim, const double* w, int64_t length);

/**
 * @brief What a restitution callback is told of one impact, before it
 *        happens. Vectors are (x, y). Since 0.3.
 */
typedef struct gg_impact {
    uint32_t struct_size;     /**< sizeof(gg_impact) of the library; fields are appended only. */
    int32_t reserved0;        /**< 0. */
    double time;              /**< Time of contact. */
    int64_t i;                /**< First disk. */
    int64_t j;                /**< Second disk. */
    int32_t species_i;        /**< Species of disk i (0 without a mixture). */
    int32_t species_j;        /**< Species of disk j. */
    double normal_speed;      /**< n . (v_i - v_j) > 0, the normal impact speed. */
    double tangential_speed;  /**< Tangential relative speed of the contact points,
                                   t . (v_i - v_j) + r_i w_i + r_j w_j, t = (-n_y, n_x). */
    double normal[2];         /**< Unit vector from disk i to disk j. */
    double vi[2];             /**< Velocity of disk i. */
    double vj[2];             /**< Velocity of disk j. */
    double wi;                /**< Angular velocity of disk i (0 for smooth disks). */
    double wj;                /**< Angular velocity of disk j. */
} gg_impact;

/**
 * A host's restitution law: sets *normal_restitution (in [0, 1]) and, for
 * rough disks, may change *tangential_restitution (in [-1, 1]; it holds the
 * model's tangential_restitution on entry, and is ignored for smooth disks).
 * *normal_restitution holds gg_config::restitution on entry. Returns
 * GG_CONTINUE (0); any other value fails the advance. The TC model still
 * applies afterwards. `impact` is valid only during the call. The
 * simulation is read-only there, as in observer callbacks.
 */
typedef int32_t (*gg_restitution_callback)(void* user_data, const gg_impact* impact,
                                           double* normal_restitution, double* tangential_restitution);

/**
 * @brief Set (or, with NULL, remove) the host's restitution law used under
 *        GG_RESTITUTION_HOST: called once per collision, before it
 *        happens. Costs only scenes whose law is GG_RESTITUTION_HOST
 *        (docs/performance.md gives the cost per collision).
 *
 * A callback that fails, or answers NaN or a value outside its range, fails
 * the advance with GG_ERR_CALLBACK_FAILED and a message naming the value and
 * the collision; that collision has not happened (the simulation's time is
 * that of the contact), the state is valid, and the next advance asks again
 * (after the host mended its law, or set another). Not saved in checkpoints (a loaded simulation has none).
 * @param sim       A handle.
 * @param callback  The law, or NULL; must stay valid while set.
 * @param user_data Passed back to it; not owned.
 * @return GG_OK; GG_ERR_NULL_POINTER for sim; GG_ERR_IN_CALLBACK; GG_ERR_BUSY.
 *         Since 0.3.
 */
GG_API gg_status gg_sim_set_restitution_callback(gg_sim* sim, gg_restitution_callback callback,
                                                 void* user_data);

/**
 * @brief The viscoelastic law of GG_RESTITUTION_VISCOELASTIC, for a host to
 *        tabulate or to reuse in its own callback.
 * @param normal_speed The normal impact speed g >= 0.
 * @param delta        delta >= 0.
 * @return e(g) in [7/12, 1] (the series' minimum is kept for larger
 *         delta g^(1/5), docs/mixtures.md); NaN for a negative or non-finite
 *         argument. Thread-safe; cannot fail otherwise. Since 0.3.
 */
GG_API double gg_viscoelastic_restitution(double normal_speed, double delta);

/**@}*/

/* ------------------------------------------------------------------------ */
/** @name Checkpoints                                                       */
/* ------------------------------------------------------------------------ */
/**@{*/

/**
 * @brief Size in bytes of a checkpoint of the current state.
 * @param sim  A handle.
 * @param size Receives the number of bytes gg_sim_save_buffer() will write.
 * @return GG_OK; GG_ERR_NULL_POINTER. Cheap: it adds up the sizes of the
 *         state's arrays and copies nothing.
 */
GG_API gg_status gg_sim_checkpoint_size(const gg_sim* sim, int64_t* size);

/**
 * @brief Write a checkpoint into a caller's buffer.
 *
 * A checkpoint holds everything that determines the rest of the run: state,
 * clocks, counters, energy totals, random streams, cell lists and the event
 * calendar. A simulation loaded from it continues bitwise identically to one
 * that never stopped. Observers are not saved (they are the host's).
 * The format (versioned, with a checksum) is described in docs/abi.md.
 * @param sim      A handle.
 * @param buffer   Caller's memory of `capacity` bytes.
 * @param capacity Must be at least gg_sim_checkpoint_size().
 * @param written  Receives the number of bytes written; may be NULL.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_ARRAY_LENGTH if the buffer is
 *         too small (nothing is written).
 */
GG_API gg_status gg_sim_save_buffer(const gg_sim* sim, void* buffer, int64_t capacity,
                                    int64_t* written);

/**
 * @brief Create a simulation from a checkpoint in memory.
 *
 * Every size the data announce (N, array lengths) is checked against the
 * bytes present before anything is allocated, so a refusal costs no more
 * than the data's own size. The writer's library version must have this
 * library's major version.
 * @param buffer The checkpoint bytes; read only.
 * @param size   Their number.
 * @param out    Receives the new handle (owned by the caller), or NULL on
 *               failure: a simulation is never half loaded.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_CHECKPOINT for truncated,
 *         damaged, foreign or inconsistent data (velocities beyond
 *         ::GG_MAGNITUDE_LIMIT included); the configuration errors of
 *         gg_sim_create(); GG_ERR_OUT_OF_MEMORY. Thread-safe. Since 0.2.
 */
GG_API gg_status gg_sim_create_from_buffer(const void* buffer, int64_t size, gg_sim** out);

/**
 * @brief Create a simulation from a checkpoint file.
 *
 * Only a regular file (or a link to one) is read, and no more bytes than
 * its size: a device, pipe or directory is refused with GG_ERR_IO.
 * @param path A file written by gg_sim_save_file() or holding the bytes of
 *             gg_sim_save_buffer().
 * @param out  Receives the new handle, or NULL on failure.
 * @return As gg_sim_create_from_buffer(), and GG_ERR_IO if the file cannot
 *         be read or is not a regular file. Thread-safe. Since 0.2.
 */
GG_API gg_status gg_sim_create_from_file(const char* path, gg_sim** out);

/**
 * @brief The 0.1 name of gg_sim_create_from_buffer(), kept as an alias with
 *        the same behaviour.
 * @param buffer As gg_sim_create_from_buffer().
 * @param size   As gg_sim_create_from_buffer().
 * @param out    As gg_sim_create_from_buffer().
 * @return As gg_sim_create_from_buffer().
 */
GG_API gg_status gg_sim_load_buffer(const void* buffer, int64_t size, gg_sim** out);

/**
 * @brief Write a checkpoint to a file, atomically and durably.
 *
 * The data go to a new temporary file next to the destination
 * (destination + ".tmp." and a unique suffix, created exclusively), which is
 * flushed to the disk (fsync), renamed onto the destination, and the
 * directory is flushed too: a crash leaves either the old file or the new
 * one under `path`, never a half-written one.
 * The destination is `path` itself, or, when `path` is a symbolic link, the
 * file the link names: the link stays and its target is replaced. A
 * destination that exists and is not a regular file (a device, pipe,
 * directory), and a link whose target directory does not exist, are
 * refused with GG_ERR_IO and left untouched.
 * @param sim  A handle.
 * @param path A file name (UTF-8 / the platform's encoding).
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_IO with the system's reason;
 *         GG_ERR_BUSY.
 */
GG_API gg_status gg_sim_save_file(const gg_sim* sim, const char* path);

/**
 * @brief The 0.1 name of gg_sim_create_from_file(), kept as an alias with
 *        the same behaviour.
 * @param path As gg_sim_create_from_file().
 * @param out  As gg_sim_create_from_file().
 * @return As gg_sim_create_from_file().
 */
GG_API gg_status gg_sim_load_file(const char* path, gg_sim** out);

/**@}*/

/* ------------------------------------------------------------------------ */
/** @name Observers                                                         */
/* ------------------------------------------------------------------------ */
/**@{*/

/** Return value of a callback: continue, stop the run, or (any other value) fail. */
enum gg_callback_result {
    GG_CONTINUE = 0, /**< Keep running. */
    GG_STOP = 1      /**< Stop the run: the advance call returns GG_STOPPED. */
};

/** Identifies a registered observer (> 0). */
typedef int64_t gg_observer_id;

/** One collision. The layout is frozen (delivered as arrays): richer records
 *  come as ::gg_collision_detail. */
typedef struct gg_collision_event {
    double time;              /**< Time of contact. */
    int64_t i;                /**< First disk (index in 0..N-1). */
    int64_t j;                /**< Second disk. */
    double x;                 /**< Contact point (midpoint of the pair), x, in [0, L). */
    double y;                 /**< Contact point, y, in [0, L). */
    double normal_speed;      /**< n . (v_i - v_j) before the collision, > 0 (approach speed). */
    double energy_dissipated; /**< (m/4)(1 - R^2) normal_speed^2. */
} gg_collision_event;

/** One kick. */
typedef struct gg_kick_event {
    double time;            /**< Time of the kick. */
    int64_t index;          /**< 1 for the first kick. */
    double energy_injected; /**< Kinetic energy gained, centre-of-mass removal included (the
                                 thermostat's rescaling, GG_DRIVE_THERMOSTAT: either sign). */
} gg_kick_event;

/** One sample of the synchronised state; read it with the gg_sim_get_* calls. */
typedef struct gg_sample_event {
    double time;   /**< Sample time t0 + k dt. */
    int64_t index; /**< k, starting at 0 for t0. */
} gg_sample_event;

/**
 * Receives collisions. `events` (count >= 1, in time order) is valid only
 * during the call. Returns a ::gg_callback_result.
 */
typedef int32_t (*gg_collision_callback)(void* user_data, const gg_sim* sim,
                                         const gg_collision_event* events, int64_t count);
/**
 * Receives kicks. `events` (count >= 1, in time order) is valid only during
 * the call. Returns a ::gg_callback_result.
 */
typedef int32_t (*gg_kick_callback)(void* user_data, const gg_sim* sim,
                                    const gg_kick_event* events, int64_t count);
/** Receives one sample; the state read through `sim` is that at sample->time. */
typedef int32_t (*gg_sample_callback)(void* user_data, const gg_sim* sim,
                                      const gg_sample_event* sample);

/** Bits of gg_collision_detail::flags. Append-only. Since 0.2. */
enum gg_collision_flags {
    /** An immediate repeat (docs/model.md): the previous collision of both
     *  disks was with each other and left them touching and approaching, and
     *  neither velocity changed since; this one follows at once, at the same
     *  place. Only GG_ROTATION_ROTATE_ANYWAY produces repeats. Counted in
     *  gg_stats::repeat_collisions. */
    GG_COLLISION_REPEAT = 1,
    /** This collision left the pair touching and approaching (the rotated
     *  relative velocity points inward, kept under GG_ROTATION_ROTATE_ANYWAY):
     *  the pair's next collision is a repeat unless a velocity changes first. */
    GG_COLLISION_LEAVES_APPROACHING = 2,
    /** The TC model made this collision elastic (restitution 1). */
    GG_COLLISION_TC_ELASTIC = 4,
    /** The first rotation angle drawn pointed inward and the policy replaced
     *  it (GG_ROTATION_RESAMPLE: drawn again from the separating angles;
     *  GG_ROTATION_SKIP: no rotation). */
    GG_COLLISION_ANGLE_REDRAWN = 8
};

/**
 * @brief One collision with what custom measurements need: the basic record
 *        followed by the velocities, the geometry and the rule's choices.
 *
 * Delivered by gg_sim_observe_collision_details(); the layout is frozen
 * (records come as arrays). Built only when such an observer is registered:
 * other scenes pay nothing for it. Vectors are (x, y). Since 0.2.
 */
typedef struct gg_collision_detail {
    gg_collision_event event; /**< Byte for byte the record gg_sim_observe_collisions() delivers. */
    double vi_before[2];      /**< Velocity of disk `event.i` just before the collision. */
    double vj_before[2];      /**< Velocity of disk `event.j` just before the collision (in a sheared
                                   box, across the sliding boundary: of the image i met, v_j plus
                                   +-gamma_dot L along x; so also vj_after). */
    double vi_after[2];       /**< Velocity of disk `event.i` just after it. */
    double vj_after[2];       /**< Velocity of disk `event.j` just after it. */
    double normal[2];         /**< Unit vector n from disk i to disk j at contact (nearest periodic
                                   image); n . (v_i - v_j) before is event.normal_speed. */
    double tangential_speed;  /**< t . (v_i - v_j) before, t = (-n_y, n_x): the signed tangential
                                   relative speed (unchanged by a collision without rotation). */
    double rotation_angle;    /**< Angle, radians, by which the post-collision relative velocity was
                                   rotated (Deltour-Barrat); 0 without rotation or when
                                   GG_ROTATION_SKIP dropped it. */
    double restitution;       /**< The restitution applied: gg_config::restitution, or 1 for a
                                   collision the TC model made elastic. */
    uint32_t flags;           /**< ::gg_collision_flags bits. */
    uint32_t reserved0;       /**< 0. */
} gg_collision_detail;

/**
 * Receives detailed collisions. `events` (count >= 1, in time order) is
 * valid only during the call. Returns a ::gg_callback_result. Since 0.2.
 */
typedef int32_t (*gg_collision_detail_callback)(void* user_data, const gg_sim* sim,
                                                const gg_collision_detail* events, int64_t count);

/**
 * @brief How an observer is delivered. Fill with gg_observer_def_default().
 *
 * Batched delivery (batch_size > 1) buffers events and delivers them as an
 * array when the buffer is full and when each advance call returns: the same
 * events, fewer calls (for hosts where a call is expensive). Samples are
 * always delivered one at a time because the state is read during the call.
 */
typedef struct gg_observer_def {
    uint32_t struct_size;  /**< sizeof(gg_observer_def); set by gg_observer_def_default(). */
    uint32_t reserved0;    /**< Must be 0 (else GG_ERR_INVALID_ARGUMENT). */
    void* user_data;       /**< Passed back to the callback; not owned. Default NULL. */
    int64_t batch_size;    /**< Events per call, in [1, 2^30] (1 = each event). Default 1. */
    double sample_interval; /**< dt > 0 for sample observers (ignored otherwise). Default 0.1. */
    double sample_start;   /**< First sample time t0 (>= now); NaN means "now". Default NaN. */
} gg_observer_def;

/**
 * @brief Fill an observer definition with the defaults.
 * @param def         Caller's struct, overwritten.
 * @param struct_size sizeof(gg_observer_def) as the caller sees it.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE. Thread-safe.
 */
GG_API gg_status gg_observer_def_default(gg_observer_def* def, uint32_t struct_size);

/**
 * @brief Register a collision observer. It is called after each collision
 *        (or batch), in registration order with the other observers.
 * @param sim      A handle.
 * @param def      Delivery options; copied.
 * @param callback The function to call; must stay valid while registered.
 * @param id       Receives the observer's id.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE; GG_ERR_OUT_OF_RANGE
 *         for a bad batch_size; GG_ERR_INVALID_ARGUMENT for reserved0 set;
 *         GG_ERR_IN_CALLBACK from a callback; GG_ERR_BUSY.
 */
GG_API gg_status gg_sim_observe_collisions(gg_sim* sim, const gg_observer_def* def,
                                           gg_collision_callback callback, gg_observer_id* id);

/**
 * @brief Register a collision observer that receives ::gg_collision_detail
 *        records (the basic record plus velocities before and after, the
 *        normal, the tangential speed, the rotation angle, the restitution
 *        applied and ::gg_collision_flags). Delivered like
 *        gg_sim_observe_collisions(), in registration order with the other
 *        collision observers; the two kinds can be mixed.
 * @param sim      A handle.
 * @param def      Delivery options; copied.
 * @param callback The function to call; must stay valid while registered.
 * @param id       Receives the observer's id (removed with
 *                 gg_sim_remove_observer()).
 * @return As gg_sim_observe_collisions(). Since 0.2.
 */
GG_API gg_status gg_sim_observe_collision_details(gg_sim* sim, const gg_observer_def* def,
                                                  gg_collision_detail_callback callback,
                                                  gg_observer_id* id);

/**
 * @brief One collision of a mixture or of rough disks: the detailed record
 *        followed by the species, the spins before and after, the tangential
 *        restitution applied and the tangential speed of the contact points.
 *
 * Delivered by gg_sim_observe_collision_records() as arrays of records of
 * the size the host registered with (this header's sizeof, 224 in 0.3):
 * its layout is frozen per size, and a later release that appends fields
 * accepts every older size too. For equal smooth disks the extra fields
 * are species 0, spins 0 and tangential_restitution -1. Since 0.3.
 */
typedef struct gg_collision_record {
    gg_collision_detail detail;     /**< Byte for byte what gg_sim_observe_collision_details()
                                         delivers; detail.restitution is the normal restitution
                                         applied (the law's or the host's, 1 under the TC model). */
    int32_t species_i;              /**< Species of disk detail.event.i. */
    int32_t species_j;              /**< Species of disk detail.event.j. */
    double wi_before;               /**< Angular velocity of disk i before (0 for smooth disks). */
    double wj_before;               /**< Angular velocity of disk j before. */
    double wi_after;                /**< Angular velocity of disk i after. */
    double wj_after;                /**< Angular velocity of disk j after. */
    double tangential_restitution;  /**< beta applied (-1 for smooth disks). */
    double contact_tangential_speed; /**< t . (v_i - v_j) + r_i w_i + r_j w_j before: the tangential
                                         relative speed of the contact points (that of the centres
                                         for smooth disks). */
} gg_collision_record;

/**
 * Receives collision records. `events` (count >= 1, in time order, each of
 * the size the observer was registered with) is valid only during the call.
 * Returns a ::gg_callback_result. Since 0.3.
 */
typedef int32_t (*gg_collision_record_callback)(void* user_data, const gg_sim* sim,
                                                const gg_collision_record* events, int64_t count);

/**
 * @brief Register a collision observer that receives ::gg_collision_record
 *        records: what gg_sim_observe_collision_details() gives plus the
 *        species and the spins. Delivered like gg_sim_observe_collisions(),
 *        in registration order with the other collision observers.
 * @param sim         A handle.
 * @param def         Delivery options; copied.
 * @param record_size sizeof(gg_collision_record) as the host sees it: the
 *                    stride of the arrays it receives (224 in 0.3).
 * @param callback    The function to call; must stay valid while registered.
 * @param id          Receives the observer's id.
 * @return As gg_sim_observe_collisions(), and GG_ERR_STRUCT_SIZE for a
 *         record_size no release had. Since 0.3.
 */
GG_API gg_status gg_sim_observe_collision_records(gg_sim* sim, const gg_observer_def* def,
                                                  uint32_t record_size, gg_collision_record_callback callback,
                                                  gg_observer_id* id);

/** Bits of gg_wall_event::flags. Append-only. Since 0.4. */
enum gg_wall_event_flags {
    /** The impact was slower than gg_config::wall_elastic_speed and was made
     *  elastic (gg_wall_event::restitution is then 1). */
    GG_WALL_EVENT_ELASTIC = 1,
    /** The wall that was met is the vibrating wall (gg_config::vibrating_wall
     *  with a nonzero amplitude and frequency). */
    GG_WALL_EVENT_MOVING = 2
};

/**
 * @brief One collision of a disk with a wall (docs/walls.md), delivered by
 *        gg_sim_observe_wall_collisions().
 *
 * Delivered as arrays of records of the size the host registered with (this
 * header's sizeof, 128; 88 without the tangential part): its layout is frozen per size, and a later
 * release that appends fields accepts every older size too. Velocities are
 * along the wall's inward normal (into the box: +x at x = 0, -x at x = L,
 * and so on), in length / time; energies in units of (disk mass) length^2 /
 * time^2, with the disk's own mass. In the wall's frame the disk meets the
 * wall at u = wall_velocity - normal_velocity_before > 0 and leaves it at
 * normal_velocity_after - wall_velocity = restitution u. Every collision that
 * gg_stats::wall_collisions counts is delivered, once; the sum of
 * energy_dissipated over the events is the change of
 * gg_stats::energy_dissipated_walls, and that of energy_injected the change
 * of gg_stats::energy_injected_walls (each to round-off: the stats add with
 * compensated sums). Since 0.4.
 */
typedef struct gg_wall_event {
    double time;                   /**< Time of contact. */
    int64_t disk;                  /**< The disk (index in 0..N-1, as gg_collision_event::i). */
    int32_t wall;                  /**< The ::gg_wall that was met (never GG_WALL_NONE). */
    uint32_t flags;                /**< ::gg_wall_event_flags bits. */
    double x;                      /**< Centre of the disk at contact, x (a radius from the wall's face
                                        along the wall's axis). */
    double y;                      /**< Centre of the disk at contact, y. */
    double wall_velocity;          /**< The wall's velocity along its inward normal at contact:
                                        A omega cos(phase + omega t) for the vibrating wall (A omega /
                                        pi on the sawtooth path), 0 for a fixed one;
                                        |wall_velocity| <= A omega. */
    double normal_velocity_before; /**< The disk's velocity along the inward normal just before
                                        (less than wall_velocity: it approaches the wall). */
    double normal_velocity_after;  /**< Just after: wall_velocity + restitution u. The tangential
                                        velocity and the spin are unchanged at smooth walls. */
    double restitution;            /**< The restitution applied: gg_config::wall_restitution, or 1
                                        below the elastic speed. */
    double energy_dissipated;      /**< m (u^2 - (restitution u)^2) / 2, the loss in the wall's
                                        frame, >= 0. */
    double energy_injected;        /**< The wall's work on the disk, the kinetic energy gained plus
                                        energy_dissipated; exactly 0 at a fixed wall. */
    /* Since 0.4's rough walls (record_size 128); a host registered with 88 gets the fields above. */
    double tangential_velocity_before; /**< The disk's velocity along the wall's tangent t just
                                        before, t = (-n_y, n_x) for n the unit vector from the disk
                                        towards the wall (so -y at x = 0, +x at y = 0). */
    double tangential_velocity_after;  /**< The same just after; equal to before at a smooth wall. */
    double spin_before;            /**< The disk's angular velocity (counter-clockwise, radians /
                                        time) just before; 0 where spins are not kept. */
    double spin_after;             /**< Just after. The contact point's tangential velocity
                                        tangential_velocity + r spin becomes
                                        -tangential_restitution times itself. */
    double tangential_restitution; /**< gg_config::wall_tangential_restitution (-1: smooth). The
                                        energy_dissipated above includes the tangential loss,
                                        (m q / (1 + q)) (1 - beta_w^2) g_t^2 / 2. */
} gg_wall_event;

/**
 * Receives wall collisions. `events` (count >= 1, in time order, each of the
 * size the observer was registered with) is valid only during the call, and
 * owned by the library. Returns a ::gg_callback_result. Since 0.4.
 */
typedef int32_t (*gg_wall_callback)(void* user_data, const gg_sim* sim, const gg_wall_event* events,
                                    int64_t count);

/**
 * @brief Register an observer of the collisions of disks with the walls.
 *
 * Called after each wall collision (or batch of them), like a collision
 * observer: batched observers get what they buffered when the batch is full,
 * before every sample and when each advance call returns. Wall collisions
 * are a stream of their own: collision observers (gg_sim_observe_collisions()
 * and the other kinds) never see them, and a scene in which no wall
 * observer is registered builds no wall record. A scene without walls
 * delivers nothing. Not saved in checkpoints (no observer is): a simulation
 * restored from a checkpoint delivers, once the host registers the observer
 * again, the events the saved one would have delivered. Thread-safety as
 * for every call on the handle; the callback runs on the advancing thread
 * and the simulation is read-only inside it.
 * @param sim         A handle.
 * @param def         Delivery options (batch_size; sample fields ignored); copied.
 * @param record_size sizeof(gg_wall_event) as the host sees it: the stride
 *                    of the arrays it receives (128, or 88 for the record
 *                    without the tangential part).
 * @param callback    The function to call; must stay valid while registered.
 * @param id          Receives the observer's id (removed with
 *                    gg_sim_remove_observer()).
 * @return As gg_sim_observe_collisions(), and GG_ERR_STRUCT_SIZE for a
 *         record_size no release had. Since 0.4.
 */
GG_API gg_status gg_sim_observe_wall_collisions(gg_sim* sim, const gg_observer_def* def, uint32_t record_size,
                                                gg_wall_callback callback, gg_observer_id* id);

/**
 * @brief Register a kick observer.
 * @param sim      A handle.
 * @param def      Delivery options; copied.
 * @param callback The function to call; must stay valid while registered.
 * @param id       Receives the observer's id.
 * @return As gg_sim_observe_collisions().
 */
GG_API gg_status gg_sim_observe_kicks(gg_sim* sim, const gg_observer_def* def,
                                      gg_kick_callback callback, gg_observer_id* id);

/**
 * @brief Register a sample observer, called at t0, t0 + dt, ...; events at
 *        the sample time are processed before the sample, and events
 *        buffered for batched observers are delivered to them before it.
 * @param sim      A handle.
 * @param def      Delivery options; batch_size must be 1; sample_interval
 *                 at least ::GG_MIN_SAMPLE_FRACTION times the system's time
 *                 scale and large enough to advance the clock; sample_start
 *                 >= the current time or NaN. Copied.
 * @param callback The function to call; must stay valid while registered.
 * @param id       Receives the observer's id.
 * @return As gg_sim_observe_collisions(), and GG_ERR_NOT_FINITE or
 *         GG_ERR_OUT_OF_RANGE for bad sample times.
 */
GG_API gg_status gg_sim_observe_samples(gg_sim* sim, const gg_observer_def* def,
                                        gg_sample_callback callback, gg_observer_id* id);

/**
 * @brief Remove an observer. Allowed from callbacks, also to remove the
 *        calling observer: nothing is delivered to it after this returns,
 *        and events buffered for it are discarded.
 * @param sim A handle.
 * @param id  An id returned by one of the gg_sim_observe_* calls.
 * @return GG_OK; GG_ERR_NOT_FOUND if no such observer is registered, and
 *         for the id of an observer a measurement registered for itself
 *         (gg_measure_create()): only gg_measure_detach() and
 *         gg_measure_destroy() remove those (since 0.3; 0.2 removed it and
 *         the measurement went on with wrong results); GG_ERR_BUSY.
 */
GG_API gg_status gg_sim_remove_observer(gg_sim* sim, gg_observer_id id);

/**@}*/

#ifdef __cplusplus
}
#endif

#endif /* GRANULARGAS_GRANULARGAS_H */
