/* sweep.c: designs, units and their ordered parallel execution. */
#include "sweep.h"

#include "replicate.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pairs.h"
#include "parallel.h"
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
                      double sep, bool pairs, char *err, size_t errlen)
{
    double top = 3600.0 / sep;
    /* a mean over pairs is rounded: clear of it by more than rounding */
    if (!(lo > 0) || !(hi >= lo) || !(hi < (pairs ? top * (1 - 1e-9) : top)) || !(step > 0)) {
        return rwy_fail(err, errlen, RWY_EINVAL, "%s: %g,%g,%g is not a grid "
                        "LO,HI,STEP with 0 < LO <= HI < %g /h (3600 / %s) and "
                        "STEP > 0", name, lo, hi, step, top,
                        pairs ? "the stream's mean separation" : "tsep");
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
        snprintf(err, errlen, "need at least one replication, mode and P_A");
        return RWY_EINVAL;
    }
    if (!isfinite(base->horizon)) {
        snprintf(err, errlen, "horizon: a sweep needs a finite horizon");
        return RWY_EINVAL;
    }
    /* the rates are each stream's own, 3600 / (E[its pair separation] +
     * 1/Lambda) (pairs.h); T_sep in the paper's model */
    double sep_si = rwy_params_sep_mean_stream(base, false);
    double sep_dw = rwy_params_sep_mean_stream(base, true);
    bool ext = rwy_params_extended(base);
    if (!(sep_si > 0) || !(sep_dw > 0))
        return rwy_params_check(base, err, errlen, NULL) != 0
                   ? RWY_EINVAL
                   : rwy_fail(err, errlen, RWY_EINVAL, "the pairs' separations are not defined");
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
        if (check_grid("grid-si", d->si_lo, d->si_hi, d->si_step, sep_si, ext, err,
                       errlen) != 0 ||
            check_grid("grid-dw", d->dw_lo, d->dw_hi, d->dw_step, sep_dw, ext, err,
                       errlen) != 0)
            return RWY_EINVAL;
        s->n_points = grid_count(d->si_lo, d->si_hi, d->si_step) *
                      grid_count(d->dw_lo, d->dw_hi, d->dw_step);
    }
    if (s->n_points > UINT64_MAX / d->reps / 8 ||
        s->n_points * d->reps > (uint64_t)1 << 40) {
        snprintf(err, errlen, "too many points times replications");
        return RWY_EINVAL;
    }
    s->n_units = s->n_points * d->reps;
    s->rows_per_unit = d->n_modes * d->n_pa;
    /* The row bound is checked before the points are allocated, so an
     * absurd design fails at once rather than after gigabytes of work. */
    double rows = (double)s->n_units * (double)s->rows_per_unit;
    if (rows > RWY_SWEEP_MAX_ROWS)
        return rwy_fail(err, errlen, RWY_EINVAL, "%.3g rows to simulate; at "
                        "most %g (fewer samples, grid nodes, replications, modes or "
                        "P_A)", rows, RWY_SWEEP_MAX_ROWS);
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
        rwy_rng_key(r, seed, 0, RWY_RNG_DESIGN);
        double a = log(d->lambda_lo), b = log(d->lambda_hi);
        for (uint64_t i = 0; i < s->n_points; i++) {
            s->lambda_si[i] = exp(a + (b - a) * gsl_rng_uniform(r));
            s->lambda_dw[i] = exp(a + (b - a) * gsl_rng_uniform(r));
            s->beta_si[i] = rwy_beta_from_lambda(s->lambda_si[i], sep_si);
            s->beta_dw[i] = rwy_beta_from_lambda(s->lambda_dw[i], sep_dw);
        }
        gsl_rng_free(r);
    } else {
        uint64_t ndw = grid_count(d->dw_lo, d->dw_hi, d->dw_step);
        for (uint64_t i = 0; i < s->n_points; i++) {
            double bsi = d->si_lo + (double)(i / ndw) * d->si_step;
            double bdw = d->dw_lo + (double)(i % ndw) * d->dw_step;
            s->lambda_si[i] = rwy_lambda_from_beta(bsi, sep_si);
            s->lambda_dw[i] = rwy_lambda_from_beta(bdw, sep_dw);
            s->beta_si[i] = bsi;
            s->beta_dw[i] = bdw;
        }
    }
    /* Every combination of mode and P_A must make valid parameters, at the
     * busiest point too (the work bounds depend on the rates), and the
     * whole sweep must stay within its bounds. */
    uint64_t busiest = 0;
    double aircraft = 0, most = -1;
    for (uint64_t i = 0; i < s->n_points; i++) {
        rwy_params p = *base;
        p.lambda_si = s->lambda_si[i];
        p.lambda_dw = s->lambda_dw[i];
        double n = rwy_params_expected_aircraft(&p);
        aircraft += n;
        if (n > most) {
            most = n;
            busiest = i;
        }
    }
    for (size_t r = 0; r < s->rows_per_unit; r++) {
        rwy_params p;
        rwy_sweep_row_params(s, busiest * d->reps, r, &p);
        char why[400];
        if (rwy_params_check(&p, why, sizeof why, NULL) != 0) {
            /* why begins with the key, which is also the option's name */
            snprintf(err, errlen, "--%s (at the design's busiest point)", why);
            rwy_sweep_free(s);
            return RWY_EINVAL;
        }
    }
    aircraft *= (double)d->reps * (double)s->rows_per_unit;
    if (aircraft > RWY_SWEEP_MAX_AIRCRAFT) {
        snprintf(err, errlen, "%.3g aircraft to simulate; at most %g (fewer "
                 "samples, grid nodes, replications, modes or P_A, or a shorter "
                 "horizon)", aircraft, RWY_SWEEP_MAX_AIRCRAFT);
        rwy_sweep_free(s);
        return RWY_EINVAL;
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
        if (rc != RWY_OK)
            return rc;
        out[r] = (rwy_sweep_row){
            .point = u / s->d.reps, .rep = u % s->d.reps,
            .lambda_si = p.lambda_si, .lambda_dw = p.lambda_dw,
            .beta_si = s->beta_si[u / s->d.reps],
            .beta_dw = s->beta_dw[u / s->d.reps],
            .mode = p.mode, .pa = p.pa,
        };
        /* as every replication runs: warmup and drain included */
        if ((rc = rwy_replication_run(*e, &p, &out[r].m)) != RWY_OK)
            return rc;
    }
    return RWY_OK;
}

/* ---- ordered parallel execution ------------------------------------------
 * Unit k of the map is sweep unit first + offset + k * stride; results are
 * the units' rows, emitted in order by the map (parallel.h). */

typedef struct exec_job {
    const rwy_sweep_exec *x;
    uint64_t stride;
    uint64_t n;             /* this call's units */
    uint64_t block;         /* units a map unit runs */
    int emit_rc;            /* the caller's emit's, when it stopped the map */
} exec_job;

/* The sweep unit of this call's k-th unit. */
static uint64_t unit_of(const exec_job *j, uint64_t k)
{
    return j->x->first + j->x->offset + k * j->stride;
}

/* A worker's engine, made by its first unit (rwy_sweep_unit). */
static int holder_new(void *ctx, void **state, char *err, size_t errlen)
{
    if (!(*state = calloc(1, sizeof(rwy_engine *))))
        return rwy_fail(err, errlen, RWY_ENOMEM, "sweep: out of memory");
    return RWY_OK;
}

static void holder_free(void *ctx, void *state)
{
    rwy_engine **e = state;
    rwy_engine_free(*e);
    free(e);
}

/* A map unit's result: how many of its units ran (fewer when a stop came
 * within it), then their rows. */
typedef struct block_head {
    uint64_t done;
    uint64_t pad;       /* keeps the rows 16-byte aligned */
} block_head;

static bool stopped(const exec_job *j)
{
    return j->x->stop && *j->x->stop;
}

/* Map unit b: units b block .. (b + 1) block - 1 of this call, stopping
 * before a unit once a stop is asked for, as the map does. */
static int run_block(void *ctx, void *state, uint64_t b, void *result, char *err,
                     size_t errlen)
{
    const exec_job *j = ctx;
    block_head *h = result;
    rwy_sweep_row *r = (rwy_sweep_row *)(h + 1);
    for (uint64_t k = b * j->block; k < j->n && k < (b + 1) * j->block; k++) {
        if (k > b * j->block && stopped(j))
            break;
        uint64_t u = unit_of(j, k);
        int rc = rwy_sweep_unit(j->x->s, u, state, r);
        if (rc != RWY_OK)
            return rwy_fail(err, errlen, rc, "sweep: unit %llu: %s", (unsigned long long)u,
                            rwy_strerror(rc));
        r += j->x->s->rows_per_unit;
        h->done++;
    }
    return RWY_OK;
}

static int emit_block(void *ctx, uint64_t b, const void *result)
{
    exec_job *j = ctx;
    const block_head *h = result;
    const rwy_sweep_row *r = (const rwy_sweep_row *)(h + 1);
    uint64_t first = b * j->block, want = j->n - first < j->block ? j->n - first : j->block;
    for (uint64_t k = 0; k < h->done; k++) {
        if ((j->emit_rc = j->x->emit(j->x->ctx, unit_of(j, first + k), r)) != 0)
            return j->emit_rc;
        r += j->x->s->rows_per_unit;
    }
    /* a block cut short by a stop: nothing after it may come out */
    return h->done < want ? RWY_ESTOP : 0;
}

/* Units handed to a worker at a time (rwy_block_items), and at least 16
 * blocks a worker, so that the work stays spread and a stop comes soon. */
static uint64_t block_units(const rwy_sweep *s, uint64_t n, unsigned threads)
{
    uint64_t b = rwy_block_items(s->base.horizon * (double)s->rows_per_unit, 64);
    uint64_t spread = n / (16 * (uint64_t)(threads ? threads : 1));
    return spread < 1 ? 1 : b < spread ? b : spread;
}

int rwy_sweep_execute(const rwy_sweep_exec *x, char *err, size_t errlen)
{
    const rwy_sweep *s = x->s;
    exec_job j = { .x = x, .stride = x->stride ? x->stride : 1 };
    uint64_t start = x->first + x->offset;
    j.n = start < s->n_units ? (s->n_units - start + j.stride - 1) / j.stride : 0;
    j.block = block_units(s, j.n, x->threads);
    rwy_par_spec spec = {
        .n = (j.n + j.block - 1) / j.block,
        .threads = x->threads,
        .result_size = sizeof(block_head) + j.block * s->rows_per_unit * sizeof(rwy_sweep_row),
        .ctx = &j, .run = run_block, .state_new = holder_new, .state_free = holder_free,
        .stop = x->stop,
    };
    int rc = rwy_par_map(&spec, emit_block, &j, err, errlen);
    if (j.emit_rc != 0)
        return j.emit_rc;
    return rc == RWY_ESTOP ? 1 : rc;
}
