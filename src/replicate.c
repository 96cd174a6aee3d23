/* replicate.c: replications on the ordered parallel map. */
#include "replicate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "parallel.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

typedef struct job {
    const rwy_params *p;
    rwy_engine_kind kind;
    uint64_t seed, first;
    rwy_metrics *out;
    int (*fn)(void *ctx, uint64_t i, const rwy_metrics *m);   /* or this */
    void *fn_ctx;
    uint64_t reps, block;    /* a map unit is a block of replications */
} job;

/* A worker's engine, reset for each replication. */
static int engine_new(void *ctx, void **state, char *err, size_t errlen)
{
    const job *j = ctx;
    rwy_engine *e = rwy_engine_new(j->p, j->kind, j->seed, j->first, err, errlen);
    if (!e)
        return RWY_ENOMEM;   /* the parameters were checked */
    *state = e;
    return RWY_OK;
}

static void engine_free(void *ctx, void *state)
{
    rwy_engine_free(state);
}

/* Whether every downwind aircraft that entered by T has merged. */
static bool drained(const rwy_engine *e, double T)
{
    for (size_t i = rwy_engine_count(e, RWY_DW); i-- > 0;) {
        const rwy_aircraft *a = rwy_engine_aircraft(e, RWY_DW, i);
        if (a->t_entry <= T && (!a->merged || a->t_merge > rwy_engine_now(e)))
            return false;
        if (a->merged && a->t_merge <= rwy_engine_now(e) && a->t_entry <= T)
            return true;   /* they merge in order: the earlier ones too */
    }
    return true;
}

static int dcmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The steady-state figures of rwy_metrics over (W, T]. */
static int steady(const rwy_engine *e, double W, double T, rwy_metrics *m)
{
    size_t n = rwy_engine_count(e, RWY_DW), k = 0;
    double *h = malloc((n ? n : 1) * sizeof *h), mid = 0.5 * (W + T);
    if (!h)
        return RWY_ENOMEM;
    double s1 = 0, s2 = 0;
    uint64_t n1 = 0, n2 = 0;
    m->ss_open = 0;
    m->ss_stuck = 0;
    /* the mean holding's population by class: these, not the merges in
     * (W, T] (which include aircraft that entered before W) */
    memset(m->c_hn, 0, sizeof m->c_hn);
    memset(m->c_hs, 0, sizeof m->c_hs);
    double bs[RWY_SS_BATCHES] = { 0 };
    uint64_t bn[RWY_SS_BATCHES] = { 0 };
    for (size_t i = 0; i < n; i++) {
        const rwy_aircraft *a = rwy_engine_aircraft(e, RWY_DW, i);
        if (!(a->t_entry > W && a->t_entry <= T))
            continue;
        if (a->t_entry <= mid && (!a->merged || a->t_merge > T))
            m->ss_stuck++;
        if (!a->merged) {
            m->ss_open++;
            continue;
        }
        h[k++] = a->t_hold;
        m->c_hn[a->cls < RWY_NCLASS ? a->cls : 0]++;
        m->c_hs[a->cls < RWY_NCLASS ? a->cls : 0] += a->t_hold;
        /* its batch by entry time: the tenths of (W, T] */
        int bi = (int)((a->t_entry - W) / (T - W) * RWY_SS_BATCHES);
        bi = bi < 0 ? 0 : bi >= RWY_SS_BATCHES ? RWY_SS_BATCHES - 1 : bi;
        bs[bi] += a->t_hold;
        bn[bi]++;

        if (a->t_entry <= mid) {
            s1 += a->t_hold;
            n1++;
        } else {
            s2 += a->t_hold;
            n2++;
        }
    }
    qsort(h, k, sizeof *h, dcmp);
    m->ss_n = k;
    double sum = 0;
    for (size_t i = 0; i < k; i++)
        sum += h[i];
    m->ss_hold = k ? sum / (double)k : NAN;
    /* the headline holding is this population's (doc/model.md: the
     * downwind aircraft entering after the warmup) */
    m->mean_hold = m->ss_hold;
    m->ss_p50 = k ? gsl_stats_quantile_from_sorted_data(h, 1, k, 0.5) : NAN;
    m->ss_p90 = k ? gsl_stats_quantile_from_sorted_data(h, 1, k, 0.9) : NAN;
    m->ss_p95 = k ? gsl_stats_quantile_from_sorted_data(h, 1, k, 0.95) : NAN;
    m->ss_max = k ? h[k - 1] : NAN;
    m->ss_first = n1 ? s1 / (double)n1 : NAN;
    m->ss_second = n2 ? s2 / (double)n2 : NAN;
    for (int i = 0; i < RWY_SS_BATCHES; i++)
        m->ss_bm[i] = bn[i] ? bs[i] / (double)bn[i] : NAN;
    free(h);
    return RWY_OK;
}

int rwy_replication_run(rwy_engine *e, const rwy_params *p, rwy_metrics *m)
{
    int rc = rwy_engine_advance(e, p->horizon);
    /* the drain: on, a horizon at a time, until the queue is gone (at
     * most RWY_DRAIN_HORIZONS more) */
    for (int k = 0; rc == RWY_OK && p->drain && !drained(e, p->horizon) &&
                    k < RWY_DRAIN_HORIZONS; k++)
        rc = rwy_engine_advance(e, rwy_engine_now(e) + p->horizon);
    if (rc != RWY_OK)
        return rc;
    rwy_engine_metrics(e, p->warmup, p->horizon, m);
    m->ss_n = 0;
    m->ss_hold = m->ss_p50 = m->ss_p90 = m->ss_p95 = m->ss_max = NAN;
    m->ss_first = m->ss_second = NAN;
    m->ss_on = p->warmup > 0 || p->drain;
    m->ss_drain = p->drain;
    m->ss_open = 0;
    m->ss_stuck = 0;
    for (int i = 0; i < RWY_SS_BATCHES; i++)
        m->ss_bm[i] = NAN;
    return m->ss_on ? steady(e, p->warmup, p->horizon, m) : RWY_OK;
}

static int run_rep(void *ctx, void *state, uint64_t i, void *result, char *err,
                   size_t errlen)
{
    const job *j = ctx;
    rwy_engine *e = state;
    int rc = rwy_engine_reset(e, j->seed, j->first + i);
    if (rc == RWY_OK)
        rc = rwy_replication_run(e, j->p, result);
    if (rc != RWY_OK)
        return rwy_fail(err, errlen, rc, "%s", rwy_strerror(rc));
    return RWY_OK;
}

static int keep_rep(void *ctx, uint64_t i, const void *result)
{
    const job *j = ctx;
    if (j->fn)
        return j->fn(j->fn_ctx, i, result);
    j->out[i] = *(const rwy_metrics *)result;
    return 0;
}

static int run_block(void *ctx, void *state, uint64_t unit, void *result, char *err,
                     size_t errlen)
{
    const job *j = ctx;
    rwy_metrics *m = result;
    for (uint64_t i = unit * j->block; i < j->reps && i < (unit + 1) * j->block; i++) {
        int rc = run_rep(ctx, state, i, m++, err, errlen);
        if (rc != RWY_OK)
            return rc;
    }
    return RWY_OK;
}

static int keep_block(void *ctx, uint64_t unit, const void *result)
{
    const job *j = ctx;
    const rwy_metrics *m = result;
    for (uint64_t i = unit * j->block; i < j->reps && i < (unit + 1) * j->block; i++) {
        int rc = keep_rep(ctx, i, m++);
        if (rc != 0)
            return rc;
    }
    return 0;
}

uint64_t rwy_block_items(double seconds, uint64_t cap)
{
    double b = ceil(300.0 * 3600.0 / seconds);
    return b >= (double)cap ? cap : b >= 1 ? (uint64_t)b : 1;
}

static int replicate(job *j, uint64_t reps, unsigned threads, char *err, size_t errlen)
{
    const rwy_params *p = j->p;
    if (!isfinite(p->horizon))
        return rwy_fail(err, errlen, RWY_EINVAL,
                        "horizon: replications need a finite horizon");
    if (rwy_params_check(p, err, errlen, NULL) != 0)
        return RWY_EINVAL;
    j->reps = reps;
    j->block = rwy_block_items(p->horizon, 256);
    rwy_par_spec s = { .n = (reps + j->block - 1) / j->block, .threads = threads,
                       .result_size = j->block * sizeof(rwy_metrics), .ctx = j,
                       .run = run_block, .state_new = engine_new,
                       .state_free = engine_free };
    return rwy_par_map(&s, keep_block, j, err, errlen);
}

int rwy_replicate_each(const rwy_params *p, rwy_engine_kind kind, uint64_t seed,
                       uint64_t first, uint64_t reps, unsigned threads,
                       int (*fn)(void *ctx, uint64_t i, const rwy_metrics *m), void *ctx,
                       char *err, size_t errlen)
{
    job j = { .p = p, .kind = kind, .seed = seed, .first = first, .fn = fn, .fn_ctx = ctx };
    return replicate(&j, reps, threads, err, errlen);
}

int rwy_replicate(const rwy_params *p, rwy_engine_kind kind, uint64_t seed,
                  uint64_t first, uint64_t reps, unsigned threads,
                  rwy_metrics *out, char *err, size_t errlen)
{
    job j = { .p = p, .kind = kind, .seed = seed, .first = first, .out = out };
    return replicate(&j, reps, threads, err, errlen);
}

/* Replications in blocks here too: one result at a time meant a lock and
 * a wake-up per 3 us replication, which cost a live view's frames more
 * than the replications themselves. */
#define STREAM_BLOCK 32

struct rwy_rep_stream {
    rwy_params p;
    job j;
    rwy_par *par;
    rwy_metrics buf[STREAM_BLOCK];   /* the block being taken from */
    size_t buf_n, buf_i;
};

rwy_rep_stream *rwy_rep_stream_start(const rwy_params *p, rwy_engine_kind kind,
                                     uint64_t seed, uint64_t first, uint64_t max_reps,
                                     unsigned threads, char *err, size_t errlen)
{
    if (!isfinite(p->horizon)) {
        rwy_fail(err, errlen, RWY_EINVAL, "horizon: replications need a finite horizon");
        return NULL;
    }
    if (rwy_params_check(p, err, errlen, NULL) != 0)
        return NULL;
    rwy_rep_stream *s = calloc(1, sizeof *s);
    if (!s) {
        rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        return NULL;
    }
    s->p = *p;
    uint64_t block = rwy_block_items(p->horizon, STREAM_BLOCK);
    s->j = (job){ .p = &s->p, .kind = kind, .seed = seed, .first = first, .reps = max_reps,
                  .block = block };
    rwy_par_spec spec = { .n = (max_reps + block - 1) / block, .threads = threads ? threads : 1,
                          .result_size = block * sizeof(rwy_metrics), .ctx = &s->j,
                          .run = run_block, .state_new = engine_new,
                          .state_free = engine_free, .background = true };
    if (!(s->par = rwy_par_start(&spec, err, errlen))) {
        free(s);
        return NULL;
    }
    return s;
}

int rwy_rep_stream_take(rwy_rep_stream *s, rwy_metrics *out, size_t max, size_t *got,
                        char *err, size_t errlen)
{
    *got = 0;
    while (*got < max) {
        if (s->buf_i < s->buf_n) {
            out[(*got)++] = s->buf[s->buf_i++];
            continue;
        }
        uint64_t unit;
        void *result;
        int rc = rwy_par_poll(s->par, 0, &unit, &result, err, errlen);
        if (rc == RWY_PAR_WAIT)
            return 0;
        if (rc != RWY_PAR_READY)
            return rc;
        uint64_t from = unit * s->j.block;
        s->buf_n = (size_t)(s->j.reps - from < s->j.block ? s->j.reps - from : s->j.block);
        s->buf_i = 0;
        memcpy(s->buf, result, s->buf_n * sizeof *s->buf);
    }
    return 0;
}

void rwy_rep_stream_stop(rwy_rep_stream *s)
{
    if (!s)
        return;
    rwy_par_cancel(s->par);
    rwy_par_finish(s->par);
    free(s);
}

void rwy_batch_acc_init(rwy_batch_acc *a)
{
    *a = (rwy_batch_acc){ .b = { .reps = 0 } };
}

/* x / n, NAN for n 0 (undefined, left out of the summary) */
static double ratio(double x, uint64_t n)
{
    return n ? x / (double)n : NAN;
}

/* One replication's streams and classes into the accumulators. */
static void acc_parts(rwy_batch_acc *a, const rwy_metrics *m)
{
    rwy_batch *b = &a->b;
    double hours = (m->t_to - m->t_from) / 3600.0;
    rwy_acc_add(&a->delay, ratio(m->sum_hold, m->n_si + m->n_merged));
    rwy_acc_add(&a->s_thr[0], (double)m->n_si / hours);
    rwy_acc_add(&a->s_thr[1], (double)m->n_merged / hours);
    rwy_acc_add(&a->s_delay[0], m->n_si ? 0 : NAN);
    rwy_acc_add(&a->s_delay[1], ratio(m->sum_hold, m->n_merged));
    for (int c = 0; c < RWY_NCLASS; c++) {
        uint64_t landed = m->c_si[c] + m->c_merged[c];
        if (!a->c_seen[c]) {
            if (landed == 0 && m->c_dw[c] == 0) {
                a->c_quiet[c]++;   /* nothing of it but a throughput of 0 */
                continue;
            }
            a->c_seen[c] = true;
            for (uint64_t k = 0; k < a->c_quiet[c]; k++)
                rwy_acc_add(&a->c_thr[c], 0);
        }
        b->c_si[c] += m->c_si[c];
        b->c_merged[c] += m->c_merged[c];
        b->c_dw[c] += m->c_dw[c];
        rwy_acc_add(&a->c_thr[c], (double)landed / hours);
        rwy_acc_add(&a->c_imm[c], ratio((double)m->c_imm[c], m->c_dw[c]));
        rwy_acc_add(&a->c_hold[c], ratio(m->c_hs[c], m->c_hn[c]));
        rwy_acc_add(&a->c_delay[c], ratio(m->c_sum[c], landed));
    }
}

void rwy_batch_acc_add(rwy_batch_acc *a, const rwy_metrics *m)
{
    rwy_batch *b = &a->b;
    if (b->reps++ == 0) {
        a->m0 = *m;
        b->steady = m->ss_on;
    }
    b->n_si += m->n_si;
    b->n_downwind += m->n_downwind;
    b->n_merged += m->n_merged;
    b->n_open += m->n_open;
    b->n_immediate += m->n_immediate;
    rwy_acc_add(&a->thr, m->throughput);
    rwy_acc_add(&a->imm, m->immediate_fraction);
    rwy_acc_add(&a->hold, m->mean_hold);
    acc_parts(a, m);
    if (!b->steady)
        return;
    /* a half without merges: no evidence of growth */
    bool both = !isnan(m->ss_first) && !isnan(m->ss_second);
    const double x[6] = { m->ss_hold, m->ss_p50, m->ss_p90, m->ss_p95, m->ss_max,
                          both ? m->ss_second - m->ss_first : 0 };
    for (int k = 0; k < 6; k++)
        rwy_acc_add(&a->ss[k], x[k]);
    if (!isnan(m->ss_first)) {
        a->first += m->ss_first;
        a->nf++;
    }
    b->ss_undrained += m->ss_drain ? m->ss_open : 0;
    b->ss_stuck += m->ss_stuck;
}

/* The steady-state verdict and, for one replication, its batch means'
 * intervals. */
static int steady_finish(rwy_batch_acc *a, rwy_batch *b)
{
    rwy_stat *st[6] = { &b->ss_hold, &b->ss_p50, &b->ss_p90, &b->ss_p95, &b->ss_max,
                        &b->ss_growth };
    int rc = 0;
    for (int k = 0; k < 6; k++)
        if (rwy_acc_stat(&a->ss[k], st[k]) != 0)
            rc = RWY_EGSL;
    b->ss_first = a->nf ? a->first / (double)a->nf : NAN;
    /* one replication: intervals from its batch means, when every tenth
     * has merges (the batches of a long run are nearly independent) */
    b->ss_batched = false;
    const rwy_metrics *m0 = &a->m0;
    if (b->reps == 1 && rc == 0) {
        bool all = true;
        for (int i = 0; i < RWY_SS_BATCHES; i++)
            all = all && isfinite(m0->ss_bm[i]);
        rwy_stat bm, lo, hi;
        enum { H = RWY_SS_BATCHES / 2 };
        if (all && rwy_stat_compute(m0->ss_bm, RWY_SS_BATCHES, &bm) == 0 &&
            rwy_stat_compute(m0->ss_bm, H, &lo) == 0 &&
            rwy_stat_compute(m0->ss_bm + H, H, &hi) == 0) {
            b->ss_batched = true;
            b->ss_hold.sd = bm.sd;   /* the batch means' */
            b->ss_hold.ci95 = bm.ci95;
            b->ss_hold.n = RWY_SS_BATCHES;
            /* the halves' difference: pooled variance, 2 (H - 1) degrees */
            double sp = sqrt(0.5 * (lo.sd * lo.sd + hi.sd * hi.sd));
            double se = sp * sqrt(2.0 / H);
            b->ss_growth.mean = hi.mean - lo.mean;
            b->ss_growth.sd = se;
            b->ss_growth.ci95 = gsl_cdf_tdist_Pinv(0.975, 2.0 * (H - 1)) * se;
            b->ss_growth.n = RWY_SS_BATCHES;
        }
    }
    double lower = b->ss_growth.mean - (isfinite(b->ss_growth.ci95) ? b->ss_growth.ci95 : 0);
    /* a drain that did not empty the queue in its horizons, or an aircraft
     * of the first half still holding at T (it waited over half of it,
     * where a half without merges shows no growth): a growing queue */
    b->stable = !(lower > 0 && b->ss_growth.mean > 0.1 * (a->nf ? b->ss_first : 0)) &&
                b->ss_undrained == 0 && b->ss_stuck == 0;
    return rc;
}

int rwy_batch_acc_finish(rwy_batch_acc *a, rwy_batch *b)
{
    *b = a->b;
    /* all three, even when one fails */
    int rc[3] = { rwy_acc_stat(&a->thr, &b->throughput), rwy_acc_stat(&a->imm, &b->immediate),
                  rwy_acc_stat(&a->hold, &b->hold) };
    int r = rc[0] ? rc[0] : rc[1] ? rc[1] : rc[2];
    const struct { const rwy_acc *acc; rwy_stat *st; } parts[] = {
        { &a->delay, &b->delay }, { &a->s_thr[0], &b->s_thr[0] }, { &a->s_thr[1], &b->s_thr[1] },
        { &a->s_delay[0], &b->s_delay[0] }, { &a->s_delay[1], &b->s_delay[1] },
    };
    for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
        if (rwy_acc_stat(parts[i].acc, parts[i].st) != 0 && r == 0)
            r = RWY_EGSL;
    for (int c = 0; c < RWY_NCLASS; c++)
        for (uint64_t k = 0; !a->c_seen[c] && k < a->c_quiet[c]; k++)
            rwy_acc_add(&a->c_thr[c], 0);   /* it never landed: 0 an hour */
    for (int c = 0; c < RWY_NCLASS; c++)
        if ((rwy_acc_stat(&a->c_thr[c], &b->c_thr[c]) | rwy_acc_stat(&a->c_imm[c], &b->c_imm[c]) |
             rwy_acc_stat(&a->c_hold[c], &b->c_hold[c]) |
             rwy_acc_stat(&a->c_delay[c], &b->c_delay[c])) != 0 && r == 0)
            r = RWY_EGSL;
    if (r == 0 && b->steady && b->reps > 0)
        r = steady_finish(a, b);
    else
        b->steady = false;
    return r;
}

int rwy_batch_summarise(const rwy_metrics *m, uint64_t reps, rwy_batch *b)
{
    rwy_batch_acc a;
    rwy_batch_acc_init(&a);
    for (uint64_t i = 0; i < reps; i++)
        rwy_batch_acc_add(&a, &m[i]);
    return rwy_batch_acc_finish(&a, b);
}

unsigned rwy_online_cpus(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (unsigned)n : 1;
}
