/* sweep.c: designs, units and their ordered parallel execution. */
#include "sweep.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rng.h"

void rwy_design_default(rwy_design *d)
{
    *d = (rwy_design){
        .kind = RWY_DESIGN_LOGUNIFORM,
        .samples = 20000,
        .lambda_lo = 1, .lambda_hi = 3000,
        .si_lo = 2, .si_hi = 56, .si_step = 2,
        .dw_lo = 2, .dw_hi = 56, .dw_step = 2,
        .reps = 1,
        .n_modes = 2, .modes = { RWY_MODE_VOICE, RWY_MODE_DATALINK },
        .n_pa = 6, .pa = { 1.0, 0.9, 0.8, 0.7, 0.6, 0.5 },
    };
}

/* Grid values lo, lo + step, ... up to hi (inclusive up to rounding). */
static uint64_t grid_count(double lo, double hi, double step)
{
    return (uint64_t)floor((hi - lo) / step + 1e-9) + 1;
}

static int check_grid(const char *name, double lo, double hi, double step,
                      double tsep, char *err, size_t errlen)
{
    double top = 3600.0 / tsep;
    if (!(lo > 0) || !(hi >= lo) || !(hi < top) || !(step > 0)) {
        return rwy_fail(err, errlen, RWY_EINVAL, "%s: %g,%g,%g is not a grid "
                        "LO,HI,STEP with 0 < LO <= HI < %g /h (3600 / tsep) and "
                        "STEP > 0", name, lo, hi, step, top);
    }
    if (grid_count(lo, hi, step) > 100000)
        return rwy_fail(err, errlen, RWY_EINVAL, "%s: more than 100000 values", name);
    return 0;
}

int rwy_sweep_init(rwy_sweep *s, const rwy_design *d, const rwy_params *base,
                   rwy_engine_kind engine, uint64_t seed, char *err,
                   size_t errlen)
{
    *s = (rwy_sweep){ .d = *d, .base = *base, .engine = engine, .seed = seed };
    if (d->reps < 1 || d->n_modes < 1 || d->n_modes > 2 || d->n_pa < 1 ||
        d->n_pa > RWY_SWEEP_MAX_PA) {
        snprintf(err, errlen, "sweep: need at least one replication, mode and P_A");
        return RWY_EINVAL;
    }
    if (!isfinite(base->horizon)) {
        snprintf(err, errlen, "horizon: a sweep needs a finite horizon");
        return RWY_EINVAL;
    }
    if (d->kind == RWY_DESIGN_LOGUNIFORM) {
        if (!(d->lambda_lo > 0) || !(d->lambda_hi >= d->lambda_lo) ||
            !isfinite(d->lambda_hi)) {
            snprintf(err, errlen, "lambda-range: %g,%g is not a range LO,HI with "
                     "0 < LO <= HI", d->lambda_lo, d->lambda_hi);
            return RWY_EINVAL;
        }
        if (d->samples < 1) {
            snprintf(err, errlen, "samples: need at least one");
            return RWY_EINVAL;
        }
        s->n_points = d->samples;
    } else {
        if (check_grid("grid-si", d->si_lo, d->si_hi, d->si_step, base->tsep,
                       err, errlen) != 0 ||
            check_grid("grid-dw", d->dw_lo, d->dw_hi, d->dw_step, base->tsep,
                       err, errlen) != 0)
            return RWY_EINVAL;
        s->n_points = grid_count(d->si_lo, d->si_hi, d->si_step) *
                      grid_count(d->dw_lo, d->dw_hi, d->dw_step);
    }
    if (s->n_points > UINT64_MAX / d->reps / 8 ||
        s->n_points * d->reps > (uint64_t)1 << 40) {
        snprintf(err, errlen, "sweep: too many replications");
        return RWY_EINVAL;
    }
    s->n_units = s->n_points * d->reps;
    s->rows_per_unit = d->n_modes * d->n_pa;
    s->lambda_si = malloc(s->n_points * sizeof *s->lambda_si);
    s->lambda_dw = malloc(s->n_points * sizeof *s->lambda_dw);
    s->beta_si = malloc(s->n_points * sizeof *s->beta_si);
    s->beta_dw = malloc(s->n_points * sizeof *s->beta_dw);
    if (!s->lambda_si || !s->lambda_dw || !s->beta_si || !s->beta_dw) {
        rwy_sweep_free(s);
        snprintf(err, errlen, "%s", rwy_strerror(RWY_ENOMEM));
        return RWY_ENOMEM;
    }
    if (d->kind == RWY_DESIGN_LOGUNIFORM) {
        gsl_rng *r = rwy_rng_new();
        if (!r) {
            rwy_sweep_free(s);
            return rwy_fail(err, errlen, RWY_EGSL,
                            "GSL could not allocate a random number generator");
        }
        gsl_rng_set(r, rwy_rng_seed32_design(seed));
        double a = log(d->lambda_lo), b = log(d->lambda_hi);
        for (uint64_t i = 0; i < s->n_points; i++) {
            s->lambda_si[i] = exp(a + (b - a) * gsl_rng_uniform(r));
            s->lambda_dw[i] = exp(a + (b - a) * gsl_rng_uniform(r));
            s->beta_si[i] = rwy_beta_from_lambda(s->lambda_si[i], base->tsep);
            s->beta_dw[i] = rwy_beta_from_lambda(s->lambda_dw[i], base->tsep);
        }
        gsl_rng_free(r);
    } else {
        uint64_t ndw = grid_count(d->dw_lo, d->dw_hi, d->dw_step);
        for (uint64_t i = 0; i < s->n_points; i++) {
            double bsi = d->si_lo + (double)(i / ndw) * d->si_step;
            double bdw = d->dw_lo + (double)(i % ndw) * d->dw_step;
            s->lambda_si[i] = rwy_lambda_from_beta(bsi, base->tsep);
            s->lambda_dw[i] = rwy_lambda_from_beta(bdw, base->tsep);
            s->beta_si[i] = bsi;
            s->beta_dw[i] = bdw;
        }
    }
    /* Every combination of mode and P_A must make valid parameters; the
     * rates are positive by construction. */
    for (size_t r = 0; r < s->rows_per_unit; r++) {
        rwy_params p;
        rwy_sweep_row_params(s, 0, r, &p);
        char why[200];
        if (rwy_params_check(&p, why, sizeof why, NULL) != 0) {
            snprintf(err, errlen, "%s", why);
            rwy_sweep_free(s);
            return RWY_EINVAL;
        }
    }
    return RWY_OK;
}

void rwy_sweep_free(rwy_sweep *s)
{
    free(s->lambda_si);
    free(s->lambda_dw);
    free(s->beta_si);
    free(s->beta_dw);
    s->lambda_si = s->lambda_dw = s->beta_si = s->beta_dw = NULL;
}

void rwy_sweep_row_params(const rwy_sweep *s, uint64_t u, size_t r,
                          rwy_params *p)
{
    uint64_t point = u / s->d.reps;
    *p = s->base;
    p->lambda_si = s->lambda_si[point];
    p->lambda_dw = s->lambda_dw[point];
    p->mode = s->d.modes[r / s->d.n_pa];
    p->pa = s->d.pa[r % s->d.n_pa];
}

int rwy_sweep_unit(const rwy_sweep *s, uint64_t u, rwy_engine **e,
                   rwy_sweep_row *out)
{
    for (size_t r = 0; r < s->rows_per_unit; r++) {
        rwy_params p;
        rwy_sweep_row_params(s, u, r, &p);
        /* the same streams for every mode and P_A of the unit */
        int rc;
        if (!*e) {
            *e = rwy_engine_new(&p, s->engine, s->seed, u, NULL, 0);
            rc = *e ? RWY_OK : RWY_ENOMEM;
        } else {
            rc = rwy_engine_reset_params(*e, &p, s->seed, u, NULL, 0);
        }
        if (rc == RWY_OK)
            rc = rwy_engine_advance(*e, p.horizon);
        if (rc != RWY_OK)
            return rc;
        out[r] = (rwy_sweep_row){
            .point = u / s->d.reps, .rep = u % s->d.reps,
            .lambda_si = p.lambda_si, .lambda_dw = p.lambda_dw,
            .beta_si = s->beta_si[u / s->d.reps],
            .beta_dw = s->beta_dw[u / s->d.reps],
            .mode = p.mode, .pa = p.pa,
        };
        rwy_engine_metrics(*e, 0, p.horizon, &out[r].m);
    }
    return RWY_OK;
}

/* ---- ordered parallel execution -------------------------------------------
 * Workers take units in order and compute them into a window of slots; the
 * calling thread emits them in order.  A worker never runs more than the
 * window ahead of the emitter, so memory stays bounded. */

enum { SLOT_FREE, SLOT_BUSY, SLOT_DONE };

typedef struct slot {
    int state;
    int rc;
    uint64_t k;
    rwy_sweep_row *rows;
} slot;

typedef struct pool {
    const rwy_sweep_exec *x;
    pthread_mutex_t mu;
    pthread_cond_t cv_work, cv_done;
    uint64_t count, next_take, next_emit;
    size_t window;
    slot *slots;
    bool quit;
} pool;

static uint64_t unit_of(const rwy_sweep_exec *x, uint64_t k)
{
    return x->first + x->offset + k * x->stride;
}

static bool stopped(const pool *p)
{
    return p->x->stop && *p->x->stop;
}

static void *pool_worker(void *arg)
{
    pool *p = arg;
    rwy_engine *e = NULL;
    pthread_mutex_lock(&p->mu);
    for (;;) {
        while (!p->quit && !stopped(p) && p->next_take < p->count &&
               p->next_take >= p->next_emit + p->window)
            pthread_cond_wait(&p->cv_work, &p->mu);
        if (p->quit || stopped(p) || p->next_take >= p->count)
            break;
        uint64_t k = p->next_take++;
        slot *sl = &p->slots[k % p->window];
        sl->state = SLOT_BUSY;
        sl->k = k;
        pthread_mutex_unlock(&p->mu);
        int rc = rwy_sweep_unit(p->x->s, unit_of(p->x, k), &e, sl->rows);
        pthread_mutex_lock(&p->mu);
        sl->rc = rc;
        sl->state = SLOT_DONE;
        pthread_cond_broadcast(&p->cv_done);
    }
    pthread_mutex_unlock(&p->mu);
    rwy_engine_free(e);
    return NULL;
}

/* Waits for cv_done at most 50 ms, so a stop set by a signal handler is
 * seen without anyone signalling the condition. */
static void wait_done(pool *p)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    ts.tv_nsec += 50 * 1000 * 1000;
    if (ts.tv_nsec >= 1000000000L) {
        ts.tv_sec++;
        ts.tv_nsec -= 1000000000L;
    }
    pthread_cond_timedwait(&p->cv_done, &p->mu, &ts);
}

int rwy_sweep_execute(const rwy_sweep_exec *x, char *err, size_t errlen)
{
    const rwy_sweep *s = x->s;
    uint64_t stride = x->stride ? x->stride : 1;
    rwy_sweep_exec xx = *x;
    xx.stride = stride;
    pool p = { .x = &xx };
    uint64_t start = x->first + x->offset;
    p.count = start < s->n_units ? (s->n_units - start + stride - 1) / stride : 0;
    unsigned threads = x->threads ? x->threads : 1;
    if (threads > p.count)
        threads = p.count ? (unsigned)p.count : 1;
    p.window = 4 * (size_t)threads + 8;
    p.slots = calloc(p.window, sizeof *p.slots);
    rwy_sweep_row *rows = calloc(p.window * s->rows_per_unit, sizeof *rows);
    pthread_t *tid = calloc(threads, sizeof *tid);
    if (!p.slots || !rows || !tid) {
        free(p.slots);
        free(rows);
        free(tid);
        snprintf(err, errlen, "%s", rwy_strerror(RWY_ENOMEM));
        return RWY_ENOMEM;
    }
    for (size_t i = 0; i < p.window; i++)
        p.slots[i].rows = rows + i * s->rows_per_unit;
    pthread_mutex_init(&p.mu, NULL);
    pthread_cond_init(&p.cv_work, NULL);
    pthread_cond_init(&p.cv_done, NULL);
    unsigned started = 0;
    for (; started < threads; started++)
        if (pthread_create(&tid[started], NULL, pool_worker, &p) != 0)
            break;
    int result = 0;
    if (started == 0) {
        snprintf(err, errlen, "sweep: cannot start a thread: %s", strerror(errno));
        result = RWY_ENOMEM;
    }
    pthread_mutex_lock(&p.mu);
    for (uint64_t k = 0; result == 0 && k < p.count; k++) {
        slot *sl = &p.slots[k % p.window];
        while (!(sl->state == SLOT_DONE && sl->k == k)) {
            /* stopped, and nobody has taken unit k: the flush is complete */
            if (stopped(&p) && k >= p.next_take) {
                result = 1;
                break;
            }
            wait_done(&p);
        }
        if (result)
            break;
        if (sl->rc < 0) {
            snprintf(err, errlen, "sweep: unit %llu: %s",
                     (unsigned long long)unit_of(&xx, k), rwy_strerror(sl->rc));
            result = sl->rc;
            break;
        }
        pthread_mutex_unlock(&p.mu);
        int rc = x->emit(x->ctx, unit_of(&xx, k), sl->rows);
        pthread_mutex_lock(&p.mu);
        sl->state = SLOT_FREE;
        p.next_emit = k + 1;
        pthread_cond_broadcast(&p.cv_work);
        if (rc != 0)
            result = rc;
    }
    p.quit = true;
    pthread_cond_broadcast(&p.cv_work);
    pthread_mutex_unlock(&p.mu);
    for (unsigned i = 0; i < started; i++)
        pthread_join(tid[i], NULL);
    pthread_cond_destroy(&p.cv_work);
    pthread_cond_destroy(&p.cv_done);
    pthread_mutex_destroy(&p.mu);
    free(tid);
    free(rows);
    free(p.slots);
    return result;
}
