/* replicate.c: replications on the ordered parallel map. */
#include "replicate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "parallel.h"

typedef struct job {
    const rwy_params *p;
    rwy_engine_kind kind;
    uint64_t seed, first;
    rwy_metrics *out;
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

static int run_rep(void *ctx, void *state, uint64_t i, void *result, char *err,
                   size_t errlen)
{
    const job *j = ctx;
    rwy_engine *e = state;
    int rc = rwy_engine_reset(e, j->seed, j->first + i);
    if (rc == RWY_OK)
        rc = rwy_engine_advance(e, j->p->horizon);
    if (rc != RWY_OK)
        return rwy_fail(err, errlen, rc, "%s", rwy_strerror(rc));
    rwy_engine_metrics(e, 0, j->p->horizon, result);
    return RWY_OK;
}

static int keep_rep(void *ctx, uint64_t i, const void *result)
{
    const job *j = ctx;
    j->out[i] = *(const rwy_metrics *)result;
    return 0;
}

int rwy_replicate(const rwy_params *p, rwy_engine_kind kind, uint64_t seed,
                  uint64_t first, uint64_t reps, unsigned threads,
                  rwy_metrics *out, char *err, size_t errlen)
{
    if (!isfinite(p->horizon))
        return rwy_fail(err, errlen, RWY_EINVAL,
                        "horizon: replications need a finite horizon");
    if (rwy_params_check(p, err, errlen, NULL) != 0)
        return RWY_EINVAL;
    job j = { .p = p, .kind = kind, .seed = seed, .first = first, .out = out };
    rwy_par_spec s = { .n = reps, .threads = threads, .result_size = sizeof *out,
                       .ctx = &j, .run = run_rep, .state_new = engine_new,
                       .state_free = engine_free };
    return rwy_par_map(&s, keep_rep, &j, err, errlen);
}

struct rwy_rep_stream {
    rwy_params p;
    job j;
    rwy_par *par;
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
    s->j = (job){ .p = &s->p, .kind = kind, .seed = seed, .first = first };
    rwy_par_spec spec = { .n = max_reps, .threads = threads ? threads : 1,
                          .result_size = sizeof(rwy_metrics), .ctx = &s->j,
                          .run = run_rep, .state_new = engine_new,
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
        uint64_t unit;
        void *result;
        int rc = rwy_par_poll(s->par, 0, &unit, &result, err, errlen);
        if (rc == RWY_PAR_WAIT)
            return 0;
        if (rc != RWY_PAR_READY)
            return rc;
        out[(*got)++] = *(const rwy_metrics *)result;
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

int rwy_batch_summarise(const rwy_metrics *m, uint64_t reps, rwy_batch *b)
{
    *b = (rwy_batch){ .reps = reps };
    double *v = malloc((reps ? reps : 1) * 3 * sizeof *v);
    if (!v)
        return RWY_ENOMEM;
    double *thr = v, *imm = v + reps, *hold = v + 2 * reps;
    for (uint64_t i = 0; i < reps; i++) {
        b->n_si += m[i].n_si;
        b->n_downwind += m[i].n_downwind;
        b->n_merged += m[i].n_merged;
        b->n_immediate += m[i].n_immediate;
        thr[i] = m[i].throughput;
        imm[i] = m[i].immediate_fraction;
        hold[i] = m[i].mean_hold;
    }
    /* all three, even when one fails */
    int rc[3] = { rwy_stat_compute(thr, reps, &b->throughput),
                  rwy_stat_compute(imm, reps, &b->immediate),
                  rwy_stat_compute(hold, reps, &b->hold) };
    free(v);
    return rc[0] ? rc[0] : rc[1] ? rc[1] : rc[2];
}

unsigned rwy_online_cpus(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (unsigned)n : 1;
}
