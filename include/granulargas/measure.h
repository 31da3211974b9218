/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file measure.h
 * @brief Built-in measurements of the paper's observables, and fits over
 *        sets of runs.
 *
 * A measurement is a ::gg_measure handle that attaches to one simulation,
 * accumulates while the simulation runs and hands back its results as named
 * arrays of doubles. It is an ordinary observer: it registers itself with
 * gg_sim_observe_collisions(), gg_sim_observe_kicks() and
 * gg_sim_observe_samples() exactly as a user's observer would, so a user's
 * own measurement written against granulargas.h is a first-class citizen
 * (tests/test_measure_core.c recomputes the energy series and the collision
 * count from the raw event streams in a user's observer and agrees bit for
 * bit; test_measure_dissipation.c and test_measure_structure.c do the same
 * for theirs). A measurement that is not attached costs nothing; an
 * attached one costs only when its events fire.
 *
 * Life cycle: gg_measure_def_default() -> gg_measure_create() (attaches) ->
 * gg_sim_advance_*() -> gg_measure_get() at any time, as often as wanted ->
 * gg_measure_destroy(). Destroying the simulation first detaches its
 * measurements; their results stay readable. Measurements are not part of
 * checkpoints: a loaded simulation starts with none.
 *
 * Memory: each kind keeps at most `capacity` samples, events or points
 * (::gg_measure_def), however long the run. If memory runs out even so,
 * the advance call returns GG_ERR_OUT_OF_MEMORY with a message naming the
 * measurement; it keeps what it recorded before (a sample or an event is
 * taken whole or not at all), its results stay readable, and it records
 * nothing more.
 *
 * Results are looked up by name (gg_measure_result_count() and
 * gg_measure_result_name() list them); a scalar is an array of length 1.
 * Names are part of the API: they are only ever added. Every kind also has
 * "callback_seconds", the wall time spent in its callbacks (its cost).
 * Each kind's results are listed with its ::gg_measure_kind value and
 * specified in docs/measurements_kinds.md. Fit results come with their
 * standard errors (name + "_error"); fits are done with GSL, spectra and
 * correlations use FFTW (FFTW_ESTIMATE plans, so results are reproducible).
 * The first fit turns GSL's abort-on-error handler off for the process
 * (gsl_set_error_handler_off()): a library must not abort its host; every
 * GSL status is checked instead.
 *
 * Thread-safety: a measurement belongs to its simulation's thread rules: use
 * it from the thread that advances the simulation, never concurrently with
 * it. Different simulations and their measurements may be used on different
 * threads at once (a call on a measurement whose simulation another thread
 * is using returns GG_ERR_BUSY; this does not extend to gg_sim_destroy(),
 * which must not race with any call on the simulation's measurements). None of these functions may be called from
 * an observer callback of the measurement's own simulation except the
 * getters.
 */
#ifndef GRANULARGAS_MEASURE_H
#define GRANULARGAS_MEASURE_H

#include "granulargas/granulargas.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @name Measurements                                                      */
/**@{*/

/**
 * What a measurement measures: one kind per figure of the paper. Each value
 * names the figure and the results it gives; what each result is exactly
 * (definitions, units, normalisations, the fields of ::gg_measure_def it
 * reads, defaults, fit ranges) is specified in docs/measurements_kinds.md,
 * "The kinds, exactly". Lengths: n_s = samples taken, N = disks.
 */
enum gg_measure_kind {
    /** Fig. 1, energy per particle: "time", "energy" (n_s, at most `capacity`
     *  points: beyond, neighbours are averaged in pairs); "mean", "mean_error";
     *  fit E_inf + A exp(-(t - t_first)/tau): "E_inf", "A", "tau" (each with
     *  "_error"), "fit_residual_rms". */
    GG_MEASURE_ENERGY = 1,
    /** Fig. 2, collision count and rate: "time", "count" (n_s, at most
     *  `capacity` points as for GG_MEASURE_ENERGY); "rate",
     *  "rate_error", "rate_per_particle", "rate_per_particle_error". */
    GG_MEASURE_COLLISION_RATE = 2,
    /** Fig. 3(a), configuration snapshots: "time" (n_s); "positions",
     *  "velocities" (n_s x 2N). */
    GG_MEASURE_SNAPSHOTS = 3,
    /** Figs. 3(b) and 4, dissipation places and their spectrum against
     *  collision number: "time", "x", "y"; "frequency", "power";
     *  "log_frequency", "log_power", "log_power_error"; "alpha", "alpha_error". */
    GG_MEASURE_DISSIPATION_PLACES = 4,
    /** Fig. 5, velocity distribution: "v2_edges", "v2_counts", "v_edges",
     *  "vx_counts", "vy_counts", "v2_overflow", "v_overflow"; "T_g",
     *  "kurtosis", "a2" (each with "_error"). */
    GG_MEASURE_VELOCITY = 5,
    /** Fig. 7, real-space correlations, eqs. (13)-(17): "r"; "C_rhorho",
     *  "C_par", "C_perp", "C_ee" (each with "_error"); "cell_size". */
    GG_MEASURE_CORRELATIONS = 6,
    /** Figs. 8 and 9, structure factors, eq. (18): "k", "modes"; "S_rho",
     *  "S_v", "S_rho_raw", "S_v_raw" (each with "_error"); "beta1", "beta2",
     *  "s0", "s1" (each with "_error"); "beta1_chi2_dof", "beta2_chi2_dof",
     *  "s_chi2_dof". */
    GG_MEASURE_STRUCTURE = 7,
    /** Fig. 10, energy dissipated per collision: "dE", "density",
     *  "density_error", "counts"; "zero_count", "collisions"; "series_time",
     *  "series_dE"; "mu", "mu_error", "amplitude", "amplitude_error"; "rate",
     *  "input_rate", "total_dissipated", "total_injected", "cutoff". */
    GG_MEASURE_DISSIPATED_ENERGY = 8,
    /** Fig. 11, tracer trajectories: "time"; "x", "y", "x_com", "y_com";
     *  "lag", "msd", "msd_com"; "frequency", "S", "S_com"; "slope_low",
     *  "slope_high", "slope_low_com", "slope_high_com" (each with "_error");
     *  "fit_range_low", "fit_range_high"; "unwrap_warnings"; the
     *  centre-of-mass walk "com_x", "com_y" (n_s, since 0.3). */
    GG_MEASURE_TRACERS = 9,
    /** Immediate same-pair repeats (a collision of the pair that both disks
     *  collided with last, within `repeat_window`): "collisions",
     *  "repeats", "repeat_fraction", "repeat_dissipated_fraction", "rate",
     *  "rate_without_repeats", "chain_lengths", "recollision_log10_dt",
     *  "recollision_counts". Since 0.3. */
    GG_MEASURE_REPEATS = 10,
    /** Figs. 3 and 4 over consecutive windows of `capacity` places (the
     *  paper's 20480): per window "window_time", "window_alpha",
     *  "window_alpha_error", "window_dispersion"; "windows", "alpha",
     *  "alpha_error", "dispersion", "dispersion_error", "cells",
     *  "disk_dispersion", "disk_dispersion_error". Since 0.3. */
    GG_MEASURE_PLACE_WINDOWS = 11,
    /** Beyond the paper, mixtures and rough disks, per species (docs/measurements_kinds.md):
     *  "time" (n_s); "T", "T_rot" (n_s x S: partial translational temperature m <v^2> / 2
     *  and rotational temperature I <w^2> of each species at each sample); "T_mean",
     *  "T_rot_mean", "T_ratio" (T_s / T_0), "a2" (S each, with "_error"), "collision_rate"
     *  (S x S, with "_error": collisions per unit time of one disk of species a with disks of
     *  species b); "c_edges", "c_density" (S x bins: the distribution of the speed in units of
     *  its species' thermal speed sqrt(2 T_s / m_s), sample by sample). Since 0.3. */
    GG_MEASURE_SPECIES = 12,
    /** Beyond the paper, walls, gravity and shear: time-averaged profiles along the axis z
     *  that gg_measure_def::axis names, else that of gravity, else the walled axis (y if
     *  both), else the gradient y of Lees-Edwards shear (u_t is then the flow velocity
     *  u_x(y); since 0.4 too); refused with GG_ERR_INVALID_ARGUMENT when axis is -1 and the
     *  scene has none of them. In `bins` slices of [range_min, range_max) (default the box
     *  [0, L)): "axis" (0 = x, 1 = y), "z_edges" (bins + 1, length); "density" (number per
     *  unit area), "u_z", "u_t" (mean velocity along and across z, length / time, the
     *  mass-weighted mean m v / m of the slice), "T" (temperature of the motion relative to
     *  the slice's mean velocity, sum m |v - u|^2 / (2 count), energy, k_B = 1), each bins
     *  long with "_error"; "T_mean" (the same over every slice); "com_height" (the
     *  mass-weighted mean of z over every disk, length) and "com_fluctuation" (its standard
     *  deviation over the samples), each with "_error"; "samples"; "time", "com_series"
     *  (at most `capacity` points). Frame default GG_FRAME_LAB. A slice no disk visited has
     *  NaN values. Since 0.4. */
    GG_MEASURE_PROFILE = 13
};

/** Windows for spectra. */
enum gg_window {
    GG_WINDOW_HANN = 0,       /**< Hann (raised cosine); the default. */
    GG_WINDOW_RECTANGULAR = 1 /**< No window. */
};

/**
 * @brief Parameters of a measurement. Fill with gg_measure_def_default(),
 *        which sets the defaults of the chosen kind; each kind reads only
 *        the fields docs/measurements_kinds.md names for it. Sizes accepted: 144
 *        (0.1) and 152 (0.3, repeat_window).
 */
typedef struct gg_measure_def {
    uint32_t struct_size;   /**< sizeof(gg_measure_def); set by gg_measure_def_default(). */
    int32_t kind;           /**< A ::gg_measure_kind; set by gg_measure_def_default(). */
    double interval;        /**< Sampling interval (time) > 0, and for an attached measurement at
                                 least ::GG_MIN_SAMPLE_FRACTION of the system's time scale.
                                 Default 0.1; tracers 0.01. */
    double start;           /**< Record from this time on (>= now); NaN = now. Default NaN. */
    double stop;            /**< Record until this time; +inf = no end. Default +inf. */
    int32_t frame;          /**< A ::gg_frame for velocities. Default GG_FRAME_COM. */
    int32_t window;         /**< A ::gg_window for spectra. Default GG_WINDOW_HANN. */
    int64_t bins;           /**< Histogram or radial bins (per decade on log scales). */
    double range_min;       /**< Lower end of a histogram range (kind-specific; 0 = automatic). */
    double range_max;       /**< Upper end of a histogram or k range (0 = automatic). */
    double cell_size;       /**< Coarse-graining cell, in sigma. Default 5 (the paper's). */
    int64_t segment_length; /**< Welch segment length (points). */
    int64_t capacity;       /**< Most items stored (places, snapshots, collisions of a series,
                                 sample sums, points of the energy and collision-count series:
                                 each kind's entry in docs/measurements_kinds.md says what happens
                                 at the capacity). Bounds the measurement's memory. */
    int64_t blocks;         /**< Blocks for error bars, in [2, 1000]. Default 16. */
    const int64_t* particles; /**< Marked disks (tracers), copied at creation; NULL = evenly spaced. */
    int64_t particle_count; /**< Number of marked disks. Default 16. */
    double fit_min;         /**< Fit range, in the unit of the fitted axis; NaN = automatic. */
    double fit_max;         /**< Fit range upper end; NaN = automatic. */
    double fit2_min;        /**< Second fit range (tracers: high frequencies); NaN = automatic. */
    double fit2_max;        /**< Second fit range upper end; NaN = automatic. */
    double repeat_window;   /**< Since 0.3. Kinds that take collisions leave out the immediate
                                 same-pair repeats: a collision of disks i and j whose previous
                                 collisions were with each other, at most this much time (>= 0,
                                 finite) earlier. 0 (the default) keeps every collision;
                                 ::GG_MEASURE_REPEATS counts the repeats it defines (default
                                 1e-9). Hosts built against 0.2 headers get 0. */
    int32_t axis;           /**< Since 0.4. ::GG_MEASURE_PROFILE's axis z: 0 = x, 1 = y, or -1
                                 (the default, and what hosts built against older headers get)
                                 for the scene's own: gravity's axis, else the walled one (y if
                                 both), else the gradient y of Lees-Edwards shear. Set to 0 or 1
                                 it may be any axis, also of a fully periodic box (the density
                                 of clusters along x, say). Other kinds ignore it. Outside
                                 {-1, 0, 1}: GG_ERR_OUT_OF_RANGE. */
} gg_measure_def;

/** Opaque handle to one measurement. Create with gg_measure_create(). */
typedef struct gg_measure gg_measure;

/**
 * @brief Fill a measurement definition with the defaults of a kind.
 * @param def         Caller's struct, overwritten.
 * @param kind        A ::gg_measure_kind.
 * @param struct_size sizeof(gg_measure_def) as the caller sees it.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE; GG_ERR_OUT_OF_RANGE
 *         for an unknown kind. Thread-safe.
 */
GG_API gg_status gg_measure_def_default(gg_measure_def* def, int32_t kind, uint32_t struct_size);

/**
 * @brief Create a measurement and attach it to a simulation.
 * @param sim A handle; the measurement registers its observers on it.
 * @param def Parameters; copied (also the `particles` array).
 * @param out Receives the new handle, owned by the caller (free with
 *            gg_measure_destroy()); unchanged on failure.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE; GG_ERR_OUT_OF_RANGE
 *         or GG_ERR_NOT_FINITE or GG_ERR_INVALID_ARGUMENT for a bad field
 *         (the message names it); GG_ERR_IN_CALLBACK from a callback;
 *         GG_ERR_OUT_OF_MEMORY.
 */
GG_API gg_status gg_measure_create(gg_sim* sim, const gg_measure_def* def, gg_measure** out);

/**
 * @brief Detach a measurement and free it. NULL is a no-op.
 * @param measure A handle or NULL.
 * @return GG_OK; GG_ERR_IN_CALLBACK from a callback of its simulation.
 */
GG_API gg_status gg_measure_destroy(gg_measure* measure);

/**
 * @brief Stop observing; the results so far stay readable. Idempotent.
 * @param measure A handle.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_IN_CALLBACK.
 */
GG_API gg_status gg_measure_detach(gg_measure* measure);

/**
 * @brief Discard everything recorded so far (for example the transient),
 *        keep observing.
 * @param measure A handle.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_IN_CALLBACK.
 */
GG_API gg_status gg_measure_reset(gg_measure* measure);

/**
 * @brief Number of named results of this measurement (constant per kind).
 * @param measure A handle.
 * @param count   Receives the number.
 * @return GG_OK; GG_ERR_NULL_POINTER.
 */
GG_API gg_status gg_measure_result_count(const gg_measure* measure, int64_t* count);

/**
 * @brief Name of result `index`; gg_measure_get_result_name() says why when
 *        it fails.
 * @param measure A handle.
 * @param index   In [0, count).
 * @return The name, owned by the handle and valid until it is destroyed;
 *         NULL for a bad argument.
 */
GG_API const char* gg_measure_result_name(const gg_measure* measure, int64_t index);

/**
 * @brief Name of result `index`, with a status.
 * @param measure A handle.
 * @param index   In [0, count) (gg_measure_result_count()).
 * @param name    Receives the name, owned by the handle and valid until it
 *                is destroyed; NULL on failure.
 * @return GG_OK; GG_ERR_NULL_POINTER (measure or name); GG_ERR_OUT_OF_RANGE
 *         for a bad index; GG_ERR_BUSY. Since 0.2.
 */
GG_API gg_status gg_measure_get_result_name(const gg_measure* measure, int64_t index, const char** name);

/**
 * @brief Copy one result array. Results are computed from the data so far
 *        on each call (fits included), so this costs as much as the
 *        analysis, not O(1).
 * @param measure  A handle.
 * @param name     A result name of this kind.
 * @param out      Caller's array of `capacity` doubles, or NULL to ask for
 *                 the length only.
 * @param capacity Size of `out`.
 * @param length   Receives the result's length (also when it did not fit).
 * @return GG_OK; GG_ERR_NULL_POINTER (measure, name or length);
 *         GG_ERR_NOT_FOUND for an unknown name; GG_ERR_ARRAY_LENGTH when
 *         capacity < length (nothing copied); GG_ERR_NOT_ENOUGH_DATA when
 *         this result cannot be computed yet (for example a fit with too
 *         few points; the message says why); GG_ERR_FIT_FAILED.
 */
GG_API gg_status gg_measure_get(const gg_measure* measure, const char* name, double* out,
                                int64_t capacity, int64_t* length);

/**
 * @brief Read a result of length 1.
 * @param measure A handle.
 * @param name    A scalar result name.
 * @param value   Receives the value.
 * @return As gg_measure_get(); GG_ERR_ARRAY_LENGTH if the result is not a
 *         scalar.
 */
GG_API gg_status gg_measure_get_scalar(const gg_measure* measure, const char* name, double* value);

/**
 * @brief Create a measurement that observes no simulation but is fed events
 *        and samples by the caller with gg_measure_feed_*(): to analyse
 *        recorded data, or data with a known answer, with a built-in
 *        measurement. It behaves exactly as an attached one given the same
 *        input (same window, same results).
 * @param config The system the data come from (N, L, sigma or phi, m, R,
 *               drive): checked as gg_sim_create() checks it; copied.
 * @param def    Parameters, as for gg_measure_create(); a NaN `start` means 0.
 * @param out    Receives the new handle, owned by the caller.
 * @return As gg_measure_create(), and the configuration errors of
 *         gg_sim_create(). Thread-safe.
 */
GG_API gg_status gg_measure_create_detached(const gg_config* config, const gg_measure_def* def,
                                            gg_measure** out);

/**
 * @brief Feed collisions (in time order) to a detached measurement. Kinds
 *        that do not use collisions ignore them.
 * @param measure A handle from gg_measure_create_detached().
 * @param events  count events, read during the call only.
 * @param count   >= 0.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_INVALID_ARGUMENT for an
 *         attached measurement; GG_ERR_OUT_OF_MEMORY.
 */
GG_API gg_status gg_measure_feed_collisions(gg_measure* measure, const gg_collision_event* events,
                                            int64_t count);

/**
 * @brief Feed kicks (in time order) to a detached measurement.
 * @param measure A handle from gg_measure_create_detached().
 * @param events  count events, read during the call only.
 * @param count   >= 0.
 * @return As gg_measure_feed_collisions().
 */
GG_API gg_status gg_measure_feed_kicks(gg_measure* measure, const gg_kick_event* events, int64_t count);

/**
 * @brief Feed one sample of the state to a detached measurement (samples in
 *        time order; the measurement's `interval` is not enforced).
 * @param measure    A handle from gg_measure_create_detached().
 * @param time       Time of the state.
 * @param positions  2 N values in [0, L), x and y per disk.
 * @param velocities 2 N values, already in the frame the measurement wants.
 * @param length     2 N.
 * @return As gg_measure_feed_collisions(); GG_ERR_ARRAY_LENGTH;
 *         GG_ERR_NOT_FINITE; GG_ERR_OUTSIDE_BOX; GG_ERR_OUT_OF_RANGE for a
 *         velocity component beyond ::GG_MAGNITUDE_LIMIT (the rule every
 *         state of a simulation keeps, so its lab-frame samples pass).
 */
GG_API gg_status gg_measure_feed_sample(gg_measure* measure, double time, const double* positions,
                                        const double* velocities, int64_t length);

/**
 * @brief Subtract a baseline from a structure-factor measurement (the
 *        paper's finite-size correction: S_rho of the elastic gas with the
 *        same N and phi). The baseline's current S_rho(k) and S_v(k) are
 *        copied; later changes to it are not seen.
 * @param measure  A ::GG_MEASURE_STRUCTURE measurement.
 * @param baseline Another one with the same k bins, or NULL to remove the
 *                 subtraction.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_INVALID_ARGUMENT for another
 *         kind or other bins; GG_ERR_NOT_ENOUGH_DATA if the baseline has no
 *         samples.
 */
GG_API gg_status gg_measure_set_baseline(gg_measure* measure, const gg_measure* baseline);

/**@}*/

/** @name Fits over sets of runs                                            */
/**@{*/

/** Result of a fit: parameters with standard errors. Prepare with
 *  gg_fit_init(). Sizes accepted: 88 (0.1). */
typedef struct gg_fit {
    uint32_t struct_size; /**< sizeof(gg_fit); set by gg_fit_init() or the caller. */
    int32_t n_params;     /**< Parameters used in `params`. */
    double params[4];     /**< Best-fit parameters (order given by the fitting function). */
    double errors[4];     /**< One-sigma standard errors (scaled by sqrt(chi2/dof) when no
                               errors were given). */
    double chi2_dof;      /**< chi^2 per degree of freedom (weighted when errors were given). */
    int64_t dof;          /**< Degrees of freedom, n - n_params. */
} gg_fit;

/**
 * @brief Prepare a ::gg_fit for the fitting functions: zeroes it and sets
 *        struct_size.
 * @param fit         Caller's struct, overwritten up to struct_size bytes.
 * @param struct_size sizeof(gg_fit) as the caller sees it.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE. Thread-safe. Since 0.2.
 */
GG_API gg_status gg_fit_init(gg_fit* fit, uint32_t struct_size);

/**
 * @brief Fit gamma(eps) = gamma0 + gamma1 / (1 - eps)^c, the paper's eq. (8)
 *        (Fig. 2b), by GSL nonlinear least squares.
 * @param eps       Degrees of dissipation eps = 1 - R^2 in [0, 1), n values.
 * @param gamma     Collision rates.
 * @param gamma_err Their standard errors (> 0), or NULL for an unweighted fit.
 * @param n         Number of points, >= 4.
 * @param out       Caller's struct (struct_size set); params = gamma0, gamma1, c.
 * @return GG_OK; GG_ERR_NULL_POINTER; GG_ERR_STRUCT_SIZE; GG_ERR_NOT_FINITE;
 *         GG_ERR_OUT_OF_RANGE; GG_ERR_NOT_ENOUGH_DATA; GG_ERR_FIT_FAILED.
 *         Thread-safe.
 */
GG_API gg_status gg_fit_collision_rate(const double* eps, const double* gamma,
                                       const double* gamma_err, int64_t n, gg_fit* out);

/**
 * @brief Fit y = c0 x^lambda (for T_g against zeta, the paper's eq. (9),
 *        Fig. 6) by weighted linear least squares on log y against log x.
 * @param x     Positive abscissae, n values (zeta = (dV^2 / T) / (1 - R^2)).
 * @param y     Positive ordinates (T_g).
 * @param y_err Their standard errors (> 0), or NULL for an unweighted fit.
 * @param n     Number of points, >= 3.
 * @param out   Caller's struct (struct_size set); params = c0, lambda.
 * @return As gg_fit_collision_rate(). Thread-safe.
 */
GG_API gg_status gg_fit_power_law(const double* x, const double* y, const double* y_err,
                                  int64_t n, gg_fit* out);

/**@}*/

#ifdef __cplusplus
}
#endif

#endif /* GRANULARGAS_MEASURE_H */
