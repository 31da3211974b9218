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
 * (tests/test_measure_custom.c recomputes a built-in one from the raw event
 * stream and agrees bit for bit). A measurement that is not attached costs
 * nothing; an attached one costs only when its events fire.
 *
 * Life cycle: gg_measure_def_default() -> gg_measure_create() (attaches) ->
 * gg_sim_advance_*() -> gg_measure_get() at any time, as often as wanted ->
 * gg_measure_destroy(). Destroying the simulation first detaches its
 * measurements; their results stay readable. Measurements are not part of
 * checkpoints: a loaded simulation starts with none.
 *
 * Results are looked up by name (gg_measure_result_count() and
 * gg_measure_result_name() list them); a scalar is an array of length 1.
 * Names are part of the API: they are only ever added. Every kind also has
 * "callback_seconds", the wall time spent in its callbacks (its cost).
 * Each kind's results are listed with its ::gg_measure_kind value. Fit results come with their
 * standard errors (name + "_error"); fits are done with GSL, spectra and
 * correlations use FFTW (FFTW_ESTIMATE plans, so results are reproducible).
 * The first fit turns GSL's abort-on-error handler off for the process
 * (gsl_set_error_handler_off()): a library must not abort its host; every
 * GSL status is checked instead.
 *
 * Thread-safety: a measurement belongs to its simulation's thread rules: use
 * it from the thread that advances the simulation, never concurrently with
 * it. Different simulations and their measurements may be used on different
 * threads at once. None of these functions may be called from an observer
 * callback of the measurement's own simulation except the getters.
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
 * What a measurement measures. Each value lists the paper's figure, the
 * gg_measure_def fields it reads and the results it gives. Lengths: n_s =
 * samples taken, N = disks. Times are simulation time; lengths are in units
 * of the box unless "in sigma" is said; energies are m v^2 units.
 */
enum gg_measure_kind {
    /** Fig. 1. Energy per particle E = (1/N) sum (1/2) m v^2 in `frame`
     *  (default centre of mass), sampled every `interval` from `start` to
     *  `stop`. Results: "time", "energy" (n_s each); "mean", "mean_error"
     *  (over samples with t >= fit_min, error from `blocks` block averages);
     *  the fit E(t) = E_inf + A exp(-(t - t_first)/tau) over samples in
     *  [fit_min, fit_max] (NaN = all): "E_inf", "A", "tau" with "_error",
     *  "fit_residual_rms" (an unweighted fit: errors come from the residual
     *  scatter, which the samples' time correlation makes optimistic). */
    GG_MEASURE_ENERGY = 1,
    /** Fig. 2. Collision count C(t) since `start`, read every `interval`.
     *  Results: "time", "count" (n_s each); "rate" gamma (collisions per
     *  unit time, whole system), "rate_error" (from `blocks` equal time
     *  blocks), "rate_per_particle" = 2 gamma / N and its "_error". */
    GG_MEASURE_COLLISION_RATE = 2,
    /** Fig. 3(a). Configuration snapshots every `interval`, at most
     *  `capacity` of them (default 16; then recording stops). Results:
     *  "time" (n_s), "positions" and "velocities" (n_s x 2N, snapshot after
     *  snapshot, x and y interleaved per disk, velocities in `frame`),
     *  exactly as gg_sim_get_positions() and gg_sim_get_velocities() give
     *  them at those times. */
    GG_MEASURE_SNAPSHOTS = 3,
    /** Figs. 3(b) and 4. Dissipation places: the contact point of every
     *  collision in [start, stop], the first `capacity` of them (default
     *  2^22, at most 2^28; later ones are not stored). Results: "time",
     *  "x", "y" (one per place, in collision order; raw coordinates in
     *  [0, L) as the paper takes them, not unwrapped: consecutive places are
     *  anywhere in the box, so a jump across the boundary is not a
     *  displacement). Their power spectrum as a function of collision number
     *  (unit spacing; Welch: segments of `segment_length` places, default
     *  2048, 50 % overlap, `window`, mean removed per segment, x and y
     *  averaged, one-sided, normalised so that sum P df = variance):
     *  "frequency" (cycles per collision, 1/segment_length .. 1/2; the
     *  paper's f is frequency * segment_length, its f_max = 1024 is 1/2),
     *  "power" (segment_length / 2 each); the same on logarithmic bins,
     *  `bins` per decade (default 10), edges at 10^(k / bins), empty bins
     *  left out: "log_frequency" (geometric mean of the bin's frequencies),
     *  "log_power" (mean power), "log_power_error" (log_power /
     *  sqrt(ordinates * segments), the chi-square error of independent
     *  ordinates; overlap and window correlate neighbours, so it is a lower
     *  bound); the fit P ~ f^-alpha over f in [fit_min, fit_max] (NaN = all)
     *  on the log bins weighted by those errors: "alpha", "alpha_error"
     *  (scaled by sqrt(chi^2/dof) when that exceeds 1). Spectra and the fit
     *  need at least `segment_length` places (else GG_ERR_NOT_ENOUGH_DATA). */
    GG_MEASURE_DISSIPATION_PLACES = 4,
    /** Fig. 5. Velocity distribution in `frame`, sampled every `interval`.
     *  Histograms on `bins` bins (default 50, at most 10^6), counts of disk velocities
     *  over all samples: "v2_edges" (bins + 1) and "v2_counts" of v^2 on
     *  [0, range_max); "v_edges", "vx_counts", "vy_counts" of the
     *  components on [-sqrt(range_max), sqrt(range_max)). range_max = 0
     *  (the default): 10 <v^2> of the first sample with moving disks, then
     *  fixed (until gg_measure_reset()); earlier samples with all disks at
     *  rest go to the bins of 0. Values outside the range are counted in
     *  "v2_overflow" and "v_overflow" (both components together), so the
     *  counts plus the overflow are N n_s (2 N n_s for the components).
     *  Moments, values over all samples: "T_g" = <v^2> (the paper's
     *  granular temperature; per disk and sample, summed over the disks in
     *  index order within a sample, then over samples in time order,
     *  divided by N n_s), "kurtosis" = <v_a^4>/<v_a^2>^2 of the components
     *  (3 for a Gaussian), "a2" = <v^4>/(2 <v^2>^2) - 1 (the 2D Sonine
     *  coefficient, 0 for a Maxwellian); each with "_error", the jackknife
     *  over `blocks` blocks of consecutive samples. The per-sample sums
     *  behind the errors are kept for at most `capacity` (default 2^15,
     *  >= 2 blocks) samples; beyond that neighbours are merged in pairs, so
     *  memory stays bounded and blocks stay equally weighted. */
    GG_MEASURE_VELOCITY = 5,
    /** Fig. 7. Real-space correlations, eqs. (13)-(17): the disks' number,
     *  momentum (velocity in `frame`) and kinetic energy are summed on an
     *  M x M grid, M = max(1, floor(L / (`cell_size` sigma))) <= 4096, every
     *  `interval`; C(R) = (1/N) sum_c df(c) df(c + R) (periodic) with df the
     *  deviation from the sample's grid mean (N / M^2, E / M^2; momentum:
     *  the sum itself), by FFTW; the momentum tensor is projected per
     *  displacement R: C_par = rhat_a rhat_b C_ab, C_perp on the normal (at
     *  R = 0 both are (C_xx + C_yy) / 2). Radial average over minimum-image
     *  displacements on `bins` bins of width L / (2 bins) centred on
     *  multiples of the width, up to L/2 (bins = 0, the default: M/2 bins
     *  of one cell, so bin 0 is R = 0 alone); empty bins are left out.
     *  Results: "r" (bin centres, in sigma), "C_rhorho", "C_par", "C_perp",
     *  "C_ee" and each with "_error" (time averages over samples; errors
     *  from `blocks` blocks of samples, unavailable with fewer samples than
     *  blocks), "cell_size" (the actual cell side L / M, in sigma). Every
     *  field has its sample mean removed, so sum_R C(R) = 0: an
     *  uncorrelated field reads -C(0) / (M^2 - 1) at R != 0. */
    GG_MEASURE_CORRELATIONS = 6,
    /** Figs. 8 and 9. Structure factors, eq. (18), self term dropped, by
     *  exact direct sums (phase recurrences, no grid, so no aliasing) over
     *  all wave vectors k = (2 pi / L)(n_x, n_y), 0 < |k| <= range_max (0,
     *  the default: min(40 pi / L, 2 pi / sigma), the first 20 shells; at
     *  most `capacity` wave vectors of a half plane, about
     *  pi (range_max L / 2 pi)^2 / 2, else creation fails), every
     *  `interval`: S_rho(k) = |sum_j exp(-i k r_j)|^2 / N - 1,
     *  S_v(k) = |sum_j v_j exp(-i k r_j)|^2 / N - (sum_j v_j^2) / N (v in
     *  `frame`). k is in units of 1 / (box length). Radially averaged: bin b
     *  holds |k| in (b w, (b + 1) w], w = 2 pi / L when `bins` = 0 (the
     *  default), else w = range_max / bins; empty bins are left out.
     *  Results per bin: "k" (mean |k| of its wave vectors), "modes" (their
     *  number, k and -k both counted), "S_rho", "S_v" with "_error" (time
     *  averages; errors from `blocks` blocks of samples, unavailable with
     *  fewer samples than blocks). After gg_measure_set_baseline() the
     *  baseline is subtracted from "S_rho" and "S_v" (errors combined in
     *  quadrature); "S_rho_raw", "S_v_raw" (with "_error") are always the
     *  unsubtracted values. Fits over bins with k in [fit_min, fit_max]
     *  (NaN: 2 pi / L and 100 / L, the paper's range for L = 1), weighted by
     *  the errors: S ~ k^-beta on the positive bins of "S_rho" and "S_v":
     *  "beta1", "beta2" with "_error"; and S_rho = -s0 + s1 k^2 (the paper's
     *  eq. 18, for the elastic baseline, a line in k^2): "s0", "s1" with
     *  "_error"; "beta1_chi2_dof", "beta2_chi2_dof", "s_chi2_dof": chi^2
     *  per degree of freedom of each fit (the errors are not scaled by it).
     *  Cost per sample: about N x (number of wave vectors) complex
     *  multiply-adds: 10-25 ms at N = 4096 with the default range_max, 0.4 s
     *  with range_max = 2 pi / sigma. */
    GG_MEASURE_STRUCTURE = 7,
    /** Fig. 10. Distribution of the energy dissipated per collision, on
     *  logarithmic bins (`bins` per decade, default 10, fixed edges
     *  10^(k / bins), so runs combine). Reads collisions and kicks in
     *  [start, stop]. Results: "dE" (geometric bin centres of the occupied
     *  range, from the lowest to the highest non-empty bin; empty bins in
     *  between are kept), "density" P(dE) = count / (collisions * width),
     *  normalised over all collisions, zeros included (so it integrates to
     *  1 - zero_count / collisions), "density_error" (Poisson,
     *  sqrt(count) / (collisions * width)), "counts"; "zero_count"
     *  (collisions with dE = 0, which have no log bin: R = 1, or the
     *  elastic collisions of the TC model), "collisions" (all, zeros
     *  included); "series_time", "series_dE" (the first `capacity`
     *  collisions, default 4096, Fig. 10(a)); "total_dissipated" (sum of
     *  dE, event order) and "total_injected" (sum of the kicks'
     *  energy_injected); the fit P ~ dE^-mu over dE in [fit_min, fit_max]
     *  (energies > 0), weighted by the Poisson errors: "mu", "mu_error",
     *  "amplitude", "amplitude_error" (P = amplitude dE^-mu). A NaN fit_min
     *  is the lowest bin with 10 counts; a NaN fit_max is Delta / 10, found
     *  by refitting (starting from the highest bin with 10 counts) until the
     *  fitted bins stop changing, since the distribution bends down towards
     *  Delta. "rate" = collisions / elapsed and "input_rate" =
     *  total_injected / elapsed, elapsed = from `start` (or creation) to
     *  the last collision or kick seen (the measurement sees no clock
     *  between events); after gg_measure_reset() the window restarts at the
     *  last event seen. "cutoff" Delta solves rate * int_0^Delta dE
     *  amplitude dE^-mu d(dE) = input_rate (the paper's definition):
     *  Delta^(2 - mu) = (2 - mu) input_rate / (rate amplitude); unavailable
     *  (GG_ERR_FIT_FAILED) for mu >= 2 or no energy injected. */
    GG_MEASURE_DISSIPATED_ENERGY = 8,
    /** Fig. 11. Trajectories of `particle_count` marked disks (`particles`,
     *  copied, distinct indices in [0, N); NULL = disks k N / particle_count,
     *  k = 0 .. particle_count - 1; default 16), sampled every `interval`
     *  (default 0.01) from `start` to `stop`, at most `capacity` samples
     *  (default 2^16; then recording stops). Positions are always the lab
     *  frame (`frame` is not read). Unwrapping: between samples a coordinate
     *  step d = x_new - x_old with d > L/2 counts one crossing down, d < -L/2
     *  one up; the unwrapped value is x + L * crossings (so a user's observer
     *  doing the same on gg_sim_get_positions() agrees bit for bit).
     *  `interval` must be short enough that no disk moves L/2 between samples;
     *  "unwrap_warnings" counts disk steps (any disk: all are unwrapped) with
     *  a minimum-image |dx| or |dy| > L/4. Results: "time" (n_s); "x", "y"
     *  (particle_count x n_s, one row per tracer, unwrapped); "x_com",
     *  "y_com": the same minus the centre-of-mass displacement of all N disks
     *  since the first sample (identical to "x", "y" up to round-off under
     *  GG_COM_SUBTRACT, where the centre of mass does not move). Mean-square
     *  displacement |r(t + lag) - r(t)|^2 (both components summed), averaged
     *  over time origins and tracers, at lags k dt, k = 1 .. n_s / 2, dt the
     *  mean sample spacing: "lag", "msd", "msd_com" (direct sum for n_s <=
     *  512, FFTW above). The power spectrum of x(t), y(t) averaged over
     *  tracers and components (Welch, `segment_length` samples, default 0 =
     *  the whole series as one segment, `window`, one-sided, sum S df =
     *  variance): "frequency" (per unit time), "S", "S_com". Power-law slopes
     *  s of S ~ f^s, unweighted fits on log bins (`bins` per decade, default
     *  10) over [fit_min, fit_max] and [fit2_min, fit2_max]: "slope_low",
     *  "slope_high", "slope_low_com", "slope_high_com", each with "_error";
     *  automatic (NaN) ranges: low = [2 f1, 20 f1] (f1 = lowest frequency;
     *  the first bin is skipped because the window couples it to the removed
     *  mean), high = [f_N / 20, f_N / 2] (f_N = Nyquist; the top octave is
     *  left out, aliasing bends it); "fit_range_low", "fit_range_high" (2
     *  values each) give the ranges used. */
    GG_MEASURE_TRACERS = 9
};

/** Windows for spectra. */
enum gg_window {
    GG_WINDOW_HANN = 0,       /**< Hann (raised cosine); the default. */
    GG_WINDOW_RECTANGULAR = 1 /**< No window. */
};

/**
 * @brief Parameters of a measurement. Fill with gg_measure_def_default(),
 *        which sets the defaults of the chosen kind; each kind reads only
 *        the fields its ::gg_measure_kind entry names.
 */
typedef struct gg_measure_def {
    uint32_t struct_size;   /**< sizeof(gg_measure_def); set by gg_measure_def_default(). */
    int32_t kind;           /**< A ::gg_measure_kind; set by gg_measure_def_default(). */
    double interval;        /**< Sampling interval (time) > 0. Default 0.1; tracers 0.01. */
    double start;           /**< Record from this time on (>= now); NaN = now. Default NaN. */
    double stop;            /**< Record until this time; +inf = no end. Default +inf. */
    int32_t frame;          /**< A ::gg_frame for velocities. Default GG_FRAME_COM. */
    int32_t window;         /**< A ::gg_window for spectra. Default GG_WINDOW_HANN. */
    int64_t bins;           /**< Histogram or radial bins (per decade on log scales). */
    double range_min;       /**< Lower end of a histogram range (kind-specific; 0 = automatic). */
    double range_max;       /**< Upper end of a histogram or k range (0 = automatic). */
    double cell_size;       /**< Coarse-graining cell, in sigma. Default 5 (the paper's). */
    int64_t segment_length; /**< Welch segment length (points). */
    int64_t capacity;       /**< Most items stored (places, snapshots, series). */
    int64_t blocks;         /**< Blocks for error bars, in [2, 1000]. Default 16. */
    const int64_t* particles; /**< Marked disks (tracers), copied at creation; NULL = evenly spaced. */
    int64_t particle_count; /**< Number of marked disks. Default 16. */
    double fit_min;         /**< Fit range, in the unit of the fitted axis; NaN = automatic. */
    double fit_max;         /**< Fit range upper end; NaN = automatic. */
    double fit2_min;        /**< Second fit range (tracers: high frequencies); NaN = automatic. */
    double fit2_max;        /**< Second fit range upper end; NaN = automatic. */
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
 * @brief Name of result `index`.
 * @param measure A handle.
 * @param index   In [0, count).
 * @return The name, owned by the handle and valid until it is destroyed;
 *         NULL for a bad argument.
 */
GG_API const char* gg_measure_result_name(const gg_measure* measure, int64_t index);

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
 *         GG_ERR_NOT_FINITE; GG_ERR_OUTSIDE_BOX.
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

/** Result of a fit: parameters with standard errors. */
typedef struct gg_fit {
    uint32_t struct_size; /**< sizeof(gg_fit); set by the caller. */
    int32_t n_params;     /**< Parameters used in `params`. */
    double params[4];     /**< Best-fit parameters (order given by the fitting function). */
    double errors[4];     /**< One-sigma standard errors (scaled by sqrt(chi2/dof) when no
                               errors were given). */
    double chi2_dof;      /**< chi^2 per degree of freedom (weighted when errors were given). */
    int64_t dof;          /**< Degrees of freedom, n - n_params. */
} gg_fit;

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
