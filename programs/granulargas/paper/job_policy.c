/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Questions 1, 2, 6 and Fig. 2 of investigations/FINDINGS.md: one steady run
 * of the paper's system with an own collision observer that finds immediate
 * same-pair repeats (the pair was both disks' previous collision, at the same
 * time), and feeds the library's measurements (detached) with three streams:
 * all collisions, the repeats left out ("norep"), and the repeats merged into
 * the collision they repeat ("merged": one place, the energies summed).
 *
 * Reports (JSON on stdout): collision rates (all, without repeats), repeat
 * statistics, Fig. 3's clustering of the places (index of dispersion of
 * place counts on M x M grids, windows of W places), Fig. 4's alpha per
 * window of W places (the paper's 20480) and over the whole record,
 * Fig. 10's P(dE) histograms and the library's automatic mu, T_g and a2,
 * and the collision-rate series of the whole run (for drift checks).
 *
 * Usage: granulargas paper-job policy key=value ...  (see config_from_args in job_common.h;
 *        relax=20 measure=100 W=20480 rate_dt=1 vel_dt=0.5 cap=2097152)
 */
#include "job_common.h"

enum { NGRID = 3, CHAIN_MAX = 64, DT_BINS = 20 };
static const double kRepeatDt = 1e-9;
static const int kGrid[NGRID] = {7, 14, 28};

/* A stream of places: window alpha, window dispersion, a long-record spectrum. */
typedef struct {
    gg_measure* window;   /* detached places, capacity W, reset per window */
    gg_measure* longrec;  /* detached places over the whole record (capacity cap) */
    int64_t in_window;
    double* wx;           /* the window's places, for the dispersion index */
    double* wy;
    double* alpha;        /* per completed window */
    double* alpha_err;
    int64_t windows, windows_cap;
    double disp_sum[NGRID], disp_sum2[NGRID];
    int64_t* cell;        /* scratch, 28 x 28 */
    double pos_sum[NGRID]; /* the disks' own dispersion at window ends */
} PlaceStream;

typedef struct {
    gg_config cfg;
    int64_t W;
    int64_t* last_partner;
    double* last_time;
    int64_t chain_len;      /* repeats since the last non-repeat of the current pair */
    int64_t collisions, repeats, misaligned;
    double de_all, de_repeats;
    int64_t chain_hist[CHAIN_MAX + 1];
    int64_t recoll_dt_hist[DT_BINS + 2]; /* same pair as both previous, log10 dt bins */
    PlaceStream ps_all, ps_norep;
    gg_measure *de_all_m, *de_norep_m, *de_merged_m, *de_rep_m;
    gg_collision_event pending; /* merged stream: the collision whose repeats are summed */
    int has_pending;
    gg_collision_event *buf_norep, *buf_merged, *buf_rep;
    int64_t buf_cap;
} State;

static void stream_init(PlaceStream* s, const gg_config* cfg, int64_t W, int64_t cap, double start) {
    gg_measure_def d;
    CHECK(gg_measure_def_default(&d, GG_MEASURE_DISSIPATION_PLACES, sizeof d));
    d.capacity = W;
    d.start = start;
    CHECK(gg_measure_create_detached(cfg, &d, &s->window));
    d.capacity = cap;
    CHECK(gg_measure_create_detached(cfg, &d, &s->longrec));
    s->in_window = 0;
    s->wx = malloc(sizeof(double) * (size_t)W);
    s->wy = malloc(sizeof(double) * (size_t)W);
    s->windows = 0;
    s->windows_cap = 64;
    s->alpha = malloc(sizeof(double) * (size_t)s->windows_cap);
    s->alpha_err = malloc(sizeof(double) * (size_t)s->windows_cap);
    for (int g = 0; g < NGRID; ++g) s->disp_sum[g] = s->disp_sum2[g] = s->pos_sum[g] = 0;
    s->cell = malloc(sizeof(int64_t) * 28 * 28);
}

static void stream_free(PlaceStream* s) {
    gg_measure_destroy(s->window);
    gg_measure_destroy(s->longrec);
    free(s->wx);
    free(s->wy);
    free(s->alpha);
    free(s->alpha_err);
    free(s->cell);
}

/* Index of dispersion var / mean of the counts of the window's places on an
   M x M grid of the unit box (1 for uniform independent places). */
static double dispersion(const PlaceStream* s, int64_t n, int M, double L) {
    int64_t* c = s->cell;
    for (int k = 0; k < M * M; ++k) c[k] = 0;
    for (int64_t i = 0; i < n; ++i) {
        int a = (int)(s->wx[i] / L * M), b = (int)(s->wy[i] / L * M);
        if (a >= M) a = M - 1;
        if (b >= M) b = M - 1;
        ++c[a * M + b];
    }
    const double mean = (double)n / (M * M);
    double var = 0;
    for (int k = 0; k < M * M; ++k) var += ((double)c[k] - mean) * ((double)c[k] - mean);
    var /= (M * M - 1);
    return var / mean;
}

static double* g_pos; /* positions scratch, 2 N */
static const gg_sim* g_sim;
static int64_t g_n;

static void stream_feed(PlaceStream* s, const gg_collision_event* ev, int64_t n, int64_t W, double L) {
    CHECK(gg_measure_feed_collisions(s->longrec, ev, n));
    int64_t k = 0;
    while (k < n) {
        const int64_t take = (n - k < W - s->in_window) ? n - k : W - s->in_window;
        CHECK(gg_measure_feed_collisions(s->window, ev + k, take));
        for (int64_t q = 0; q < take; ++q) {
            s->wx[s->in_window + q] = ev[k + q].x;
            s->wy[s->in_window + q] = ev[k + q].y;
        }
        s->in_window += take;
        k += take;
        if (s->in_window == W) {
            if (s->windows == s->windows_cap) {
                s->windows_cap *= 2;
                s->alpha = realloc(s->alpha, sizeof(double) * (size_t)s->windows_cap);
                s->alpha_err = realloc(s->alpha_err, sizeof(double) * (size_t)s->windows_cap);
            }
            s->alpha[s->windows] = result_scalar(s->window, "alpha");
            s->alpha_err[s->windows] = result_scalar(s->window, "alpha_error");
            for (int g = 0; g < NGRID; ++g) {
                const double D = dispersion(s, W, kGrid[g], L);
                s->disp_sum[g] += D;
                s->disp_sum2[g] += D * D;
            }
            /* The disks' positions now, on the same grids (scratch reuse:
               wx/wy hold the window's places, which are done). */
            CHECK(gg_sim_get_positions(g_sim, g_pos, 2 * g_n));
            for (int64_t q = 0; q < g_n; ++q) {
                s->wx[q] = g_pos[2 * q];
                s->wy[q] = g_pos[2 * q + 1];
            }
            for (int g = 0; g < NGRID; ++g) s->pos_sum[g] += dispersion(s, g_n, kGrid[g], L);
            ++s->windows;
            s->in_window = 0;
            CHECK(gg_measure_reset(s->window));
        }
    }
}

static void stream_report(const char* prefix, const PlaceStream* s) {
    char key[128];
    snprintf(key, sizeof key, "%s_alpha_windows", prefix);
    json_arr(key, s->alpha, s->windows);
    snprintf(key, sizeof key, "%s_alpha_windows_err", prefix);
    json_arr(key, s->alpha_err, s->windows);
    double mean[NGRID], err[NGRID], grid[NGRID];
    for (int g = 0; g < NGRID; ++g) {
        const double n = (double)s->windows;
        grid[g] = kGrid[g];
        mean[g] = n > 0 ? s->disp_sum[g] / n : NAN;
        err[g] = n > 1 ? sqrt((s->disp_sum2[g] / n - mean[g] * mean[g]) / (n - 1)) : NAN;
    }
    snprintf(key, sizeof key, "%s_disp_grid", prefix);
    json_arr(key, grid, NGRID);
    snprintf(key, sizeof key, "%s_disp", prefix);
    json_arr(key, mean, NGRID);
    snprintf(key, sizeof key, "%s_disp_err", prefix);
    json_arr(key, err, NGRID);
    for (int g = 0; g < NGRID; ++g) mean[g] = s->windows > 0 ? s->pos_sum[g] / (double)s->windows : NAN;
    snprintf(key, sizeof key, "%s_disk_disp", prefix);
    json_arr(key, mean, NGRID);
    snprintf(key, sizeof key, "%s_long_alpha", prefix);
    json_num(key, result_scalar(s->longrec, "alpha"));
    snprintf(key, sizeof key, "%s_long_alpha_err", prefix);
    json_num(key, result_scalar(s->longrec, "alpha_error"));
    snprintf(key, sizeof key, "%s_long_places", prefix);
    int64_t n;
    double* t = result_array(s->longrec, "time", &n);
    json_num(key, (double)n);
    free(t);
    snprintf(key, sizeof key, "%s_long_logf", prefix);
    json_result(key, s->longrec, "log_frequency");
    snprintf(key, sizeof key, "%s_long_logP", prefix);
    json_result(key, s->longrec, "log_power");
    snprintf(key, sizeof key, "%s_long_logP_err", prefix);
    json_result(key, s->longrec, "log_power_error");
}

static void de_report(const char* prefix, const gg_measure* m) {
    char key[128];
    const char* names[] = {"mu", "mu_error", "cutoff", "rate", "input_rate", "collisions",
                           "total_dissipated", "total_injected", "zero_count"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
        snprintf(key, sizeof key, "%s_%s", prefix, names[i]);
        json_num(key, result_scalar(m, names[i]));
    }
    snprintf(key, sizeof key, "%s_dE", prefix);
    json_result(key, m, "dE");
    snprintf(key, sizeof key, "%s_counts", prefix);
    json_result(key, m, "counts");
}

static void grow(State* s, int64_t n) {
    if (n <= s->buf_cap) return;
    s->buf_cap = n;
    s->buf_norep = realloc(s->buf_norep, sizeof(gg_collision_event) * (size_t)n);
    s->buf_merged = realloc(s->buf_merged, sizeof(gg_collision_event) * (size_t)n);
    s->buf_rep = realloc(s->buf_rep, sizeof(gg_collision_event) * (size_t)n);
}

static int32_t on_collisions(void* user, const gg_sim* sim, const gg_collision_event* ev, int64_t count) {
    (void)sim;
    State* s = user;
    grow(s, count + 1);
    int64_t nn = 0, nm = 0, nr = 0;
    for (int64_t k = 0; k < count; ++k) {
        const gg_collision_event* e = &ev[k];
        const int64_t i = e->i, j = e->j;
        const int same_pair = s->last_partner[i] == j && s->last_partner[j] == i;
        const double dt = e->time - s->last_time[i];
        /* Same time up to the round-off of a contact time computed as a tiny
           positive root instead of 0 (the histogram of dt shows an empty gap
           between 1e-10 and 1e-7 separating these from real recollisions). */
        const int repeat = same_pair && dt <= kRepeatDt;
        ++s->collisions;
        s->de_all += e->energy_dissipated;
        if (same_pair && !repeat && dt > 0) {
            int b = (int)floor(log10(dt)) + 16; /* 1e-16 .. 1e3 */
            if (b < 0) b = 0;
            if (b > DT_BINS + 1) b = DT_BINS + 1;
            ++s->recoll_dt_hist[b];
        }
        if (repeat) {
            ++s->repeats;
            s->de_repeats += e->energy_dissipated;
            ++s->chain_len;
            s->buf_rep[nr++] = *e;
            if (s->has_pending && ((s->pending.i == i && s->pending.j == j) ||
                                   (s->pending.i == j && s->pending.j == i)))
                s->pending.energy_dissipated += e->energy_dissipated;
            else
                ++s->misaligned;
        } else {
            if (s->chain_len > 0 || s->has_pending) {
                ++s->chain_hist[s->chain_len > CHAIN_MAX ? CHAIN_MAX : s->chain_len];
            }
            s->chain_len = 0;
            if (s->has_pending) s->buf_merged[nm++] = s->pending;
            s->pending = *e;
            s->has_pending = 1;
            s->buf_norep[nn++] = *e;
        }
        s->last_partner[i] = j;
        s->last_partner[j] = i;
        s->last_time[i] = s->last_time[j] = e->time;
    }
    const double L = s->cfg.box_length;
    stream_feed(&s->ps_all, ev, count, s->W, L);
    if (nn) stream_feed(&s->ps_norep, s->buf_norep, nn, s->W, L);
    CHECK(gg_measure_feed_collisions(s->de_all_m, ev, count));
    if (nn) CHECK(gg_measure_feed_collisions(s->de_norep_m, s->buf_norep, nn));
    if (nm) CHECK(gg_measure_feed_collisions(s->de_merged_m, s->buf_merged, nm));
    if (nr) CHECK(gg_measure_feed_collisions(s->de_rep_m, s->buf_rep, nr));
    return GG_CONTINUE;
}

static int32_t on_kicks(void* user, const gg_sim* sim, const gg_kick_event* ev, int64_t count) {
    (void)sim;
    State* s = user;
    CHECK(gg_measure_feed_kicks(s->de_all_m, ev, count));
    CHECK(gg_measure_feed_kicks(s->de_norep_m, ev, count));
    CHECK(gg_measure_feed_kicks(s->de_merged_m, ev, count));
    CHECK(gg_measure_feed_kicks(s->de_rep_m, ev, count));
    return GG_CONTINUE;
}

int main(int argc, char** argv) {
    g_argc = argc;
    g_argv = argv;
    const double wall0 = wall_seconds();
    State s;
    memset(&s, 0, sizeof s);
    config_from_args(&s.cfg);
    const double relax = arg_num("relax", 20.0), measure = arg_num("measure", 100.0);
    const double rate_dt = arg_num("rate_dt", 1.0), vel_dt = arg_num("vel_dt", 0.5);
    s.W = arg_int("W", 20480);
    const int64_t cap = arg_int("cap", 2097152);

    gg_sim* sim = NULL;
    CHECK(gg_sim_create(&s.cfg, &sim));
    CHECK(gg_sim_get_config(sim, &s.cfg));
    const int64_t N = s.cfg.n_particles;
    g_pos = malloc(sizeof(double) * 2 * (size_t)N);
    g_sim = sim;
    g_n = N;

    /* The collision-rate series over warm-up and measurement. */
    const int64_t nrate = (int64_t)ceil((relax + measure) / rate_dt - 1e-9);
    double* rate_t = malloc(sizeof(double) * (size_t)nrate);
    double* rate_v = malloc(sizeof(double) * (size_t)nrate);
    gg_stats st = {.struct_size = sizeof st};
    int64_t last = 0, ir = 0;
    double t = 0;
    while (t < relax - 1e-12) {
        const double next = fmin(t + rate_dt, relax);
        CHECK(gg_sim_advance_until(sim, next));
        CHECK(gg_sim_get_stats(sim, &st));
        rate_t[ir] = next;
        rate_v[ir++] = (double)(st.collisions - last) / (next - t);
        last = st.collisions;
        t = next;
    }
    const double wall_relax = wall_seconds() - wall0;

    /* Measurement phase. */
    s.last_partner = malloc(sizeof(int64_t) * (size_t)N);
    s.last_time = malloc(sizeof(double) * (size_t)N);
    for (int64_t i = 0; i < N; ++i) {
        s.last_partner[i] = -1;
        s.last_time[i] = -HUGE_VAL;
    }
    stream_init(&s.ps_all, &s.cfg, s.W, cap, relax);
    stream_init(&s.ps_norep, &s.cfg, s.W, cap, relax);
    gg_measure_def d;
    CHECK(gg_measure_def_default(&d, GG_MEASURE_DISSIPATED_ENERGY, sizeof d));
    d.start = relax;
    CHECK(gg_measure_create_detached(&s.cfg, &d, &s.de_all_m));
    CHECK(gg_measure_create_detached(&s.cfg, &d, &s.de_norep_m));
    CHECK(gg_measure_create_detached(&s.cfg, &d, &s.de_merged_m));
    CHECK(gg_measure_create_detached(&s.cfg, &d, &s.de_rep_m));

    gg_observer_def od;
    CHECK(gg_observer_def_default(&od, sizeof od));
    od.user_data = &s;
    od.batch_size = 4096;
    gg_observer_id id;
    CHECK(gg_sim_observe_collisions(sim, &od, on_collisions, &id));
    CHECK(gg_sim_observe_kicks(sim, &od, on_kicks, &id));
    gg_measure* vel = NULL;
    CHECK(gg_measure_def_default(&d, GG_MEASURE_VELOCITY, sizeof d));
    d.interval = vel_dt;
    CHECK(gg_measure_create(sim, &d, &vel));
    gg_stats st0 = {.struct_size = sizeof st0};
    CHECK(gg_sim_get_stats(sim, &st0));

    /* Snapshots of the dissipated-energy histograms at measurement times
       snaps=t1,t2,... (time since the start of the measurement), for mu
       against run length. */
    enum { MAX_SNAPS = 32 };
    double snaps[MAX_SNAPS];
    int nsnap = 0, isnap = 0;
    for (const char* p = arg_str("snaps", NULL); p && *p && nsnap < MAX_SNAPS;) {
        snaps[nsnap++] = atof(p);
        p = strchr(p, ',');
        if (p) ++p;
    }
    double *snap_de[MAX_SNAPS][2], *snap_counts[MAX_SNAPS][2], snap_t[MAX_SNAPS], snap_mu[MAX_SNAPS][2];
    double snap_total[MAX_SNAPS][2], snap_coll[MAX_SNAPS][2], snap_in[MAX_SNAPS];
    int64_t snap_n[MAX_SNAPS][2];
    const double t_end = relax + measure;
    double e_sum = 0;
    int64_t e_n = 0;
    while (t < t_end - 1e-12) {
        const double next = fmin(t + rate_dt, t_end);
        CHECK(gg_sim_advance_until(sim, next));
        CHECK(gg_sim_get_stats(sim, &st));
        if (ir < nrate) {
            rate_t[ir] = next;
            rate_v[ir++] = (double)(st.collisions - last) / (next - t);
        }
        e_sum += st.kinetic_energy_com / (double)N;
        while (isnap < nsnap && next - relax >= snaps[isnap] - 1e-9) {
            /* Flush nothing: the merged stream lags by its pending collision. */
            gg_measure* ms[2] = {s.de_all_m, s.de_merged_m};
            for (int q = 0; q < 2; ++q) {
                int64_t n1;
                snap_de[isnap][q] = result_array(ms[q], "dE", &snap_n[isnap][q]);
                snap_counts[isnap][q] = result_array(ms[q], "counts", &n1);
                snap_mu[isnap][q] = result_scalar(ms[q], "mu");
                snap_total[isnap][q] = result_scalar(ms[q], "total_dissipated");
                snap_coll[isnap][q] = result_scalar(ms[q], "collisions");
            }
            snap_in[isnap] = result_scalar(s.de_all_m, "total_injected");
            snap_t[isnap] = next - relax;
            ++isnap;
        }
        ++e_n;
        last = st.collisions;
        t = next;
    }
    /* Flush the pending merged collision. */
    if (s.has_pending) {
        CHECK(gg_measure_feed_collisions(s.de_merged_m, &s.pending, 1));
        ++s.chain_hist[s.chain_len > CHAIN_MAX ? CHAIN_MAX : s.chain_len];
    }
    const double elapsed = st.time - st0.time;
    const double wall = wall_seconds() - wall0;

    json_config(&s.cfg);
    json_num("sigma", s.cfg.diameter);
    json_num("relax", relax);
    json_num("measure", measure);
    json_num("W", (double)s.W);
    json_num("collisions", (double)s.collisions);
    json_num("repeats", (double)s.repeats);
    json_num("repeat_fraction", (double)s.repeats / (double)s.collisions);
    json_num("misaligned_repeats", (double)s.misaligned);
    json_num("repeat_dE_fraction", s.de_repeats / s.de_all);
    json_num("rate_all", (double)s.collisions / elapsed);
    json_num("rate_norep", (double)(s.collisions - s.repeats) / elapsed);
    json_num("roundoff_contacts", (double)(st.roundoff_contacts - st0.roundoff_contacts));
    {
        double h[CHAIN_MAX + 1];
        for (int k = 0; k <= CHAIN_MAX; ++k) h[k] = (double)s.chain_hist[k];
        json_arr("chain_hist", h, CHAIN_MAX + 1);
        double g[DT_BINS + 2];
        for (int k = 0; k < DT_BINS + 2; ++k) g[k] = (double)s.recoll_dt_hist[k];
        json_arr("recoll_log10dt_hist_from_-16", g, DT_BINS + 2);
    }
    json_num("E_com_per_particle_mean", e_sum / (double)e_n);
    json_num("T_g", result_scalar(vel, "T_g"));
    json_num("T_g_error", result_scalar(vel, "T_g_error"));
    json_num("a2", result_scalar(vel, "a2"));
    json_num("a2_error", result_scalar(vel, "a2_error"));
    json_num("kurtosis", result_scalar(vel, "kurtosis"));
    json_num("kurtosis_error", result_scalar(vel, "kurtosis_error"));
    json_num("energy_injected", st.energy_injected - st0.energy_injected);
    json_num("energy_dissipated", st.energy_dissipated - st0.energy_dissipated);
    stream_report("all", &s.ps_all);
    stream_report("norep", &s.ps_norep);
    de_report("deall", s.de_all_m);
    de_report("denorep", s.de_norep_m);
    de_report("demerged", s.de_merged_m);
    de_report("derep", s.de_rep_m);
    json_arr("snap_t", snap_t, isnap);
    for (int k = 0; k < isnap; ++k) {
        const char* nm[2] = {"all", "merged"};
        for (int q = 0; q < 2; ++q) {
            char key[64];
            snprintf(key, sizeof key, "snap%d_%s_dE", k, nm[q]);
            json_arr(key, snap_de[k][q], snap_n[k][q]);
            snprintf(key, sizeof key, "snap%d_%s_counts", k, nm[q]);
            json_arr(key, snap_counts[k][q], snap_n[k][q]);
            snprintf(key, sizeof key, "snap%d_%s_mu", k, nm[q]);
            json_num(key, snap_mu[k][q]);
            snprintf(key, sizeof key, "snap%d_%s_total_dissipated", k, nm[q]);
            json_num(key, snap_total[k][q]);
            snprintf(key, sizeof key, "snap%d_%s_collisions", k, nm[q]);
            json_num(key, snap_coll[k][q]);
        }
        char key[64];
        snprintf(key, sizeof key, "snap%d_total_injected", k);
        json_num(key, snap_in[k]);
    }
    json_arr("rate_t", rate_t, ir);
    json_arr("rate_v", rate_v, ir);
    json_num("wall_relax", wall_relax);
    json_num("wall", wall);
    json_end();
    for (int k = 0; k < isnap; ++k)
        for (int q = 0; q < 2; ++q) {
            free(snap_de[k][q]);
            free(snap_counts[k][q]);
        }
    stream_free(&s.ps_all);
    stream_free(&s.ps_norep);
    gg_measure* ms[] = {s.de_all_m, s.de_norep_m, s.de_merged_m, s.de_rep_m, vel};
    for (size_t q = 0; q < sizeof ms / sizeof ms[0]; ++q) gg_measure_destroy(ms[q]);
    gg_sim_destroy(sim);
    free(s.buf_norep);
    free(s.buf_merged);
    free(s.buf_rep);
    free(s.last_partner);
    free(s.last_time);
    free(rate_t);
    free(rate_v);
    free(g_pos);
    return 0;
}
