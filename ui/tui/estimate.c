/* estimate.c: the live view's estimate at the current knobs.  One
 * background worker (replicate.h's stream) runs one-hour replications of
 * the engine's parameters with the view's seed and engine, replication
 * 0, 1, 2, ..., so that after n the figures are those of `rwycap run
 * --reps n --seed S --engine E` at the same settings; the frame loop only
 * takes what is finished and never waits.  After the first TUI_EST_FIRST,
 * the same worker runs the curve's points (beta_DW across at the current
 * beta_SI), then goes on with the estimate from where it stopped. */
#include <math.h>
#include <stdio.h>

#include <stdint.h>
#include <time.h>

#include "../../src/pairs.h"
#include "../../src/parallel.h"
#include "tui.h"

static bool pump_some(tui *t, size_t limit);

void tui_estimate_stop(tui *t)
{
    rwy_rep_stream_stop(t->est.stream);
    t->est.stream = NULL;
}

/* Starts the worker on the estimate (point -1, from its next
 * replication) or on a curve point. */
static void start(tui *t, int point)
{
    tui_estimate *e = &t->est;
    rwy_params p = e->p;
    uint64_t first = 0, n = TUI_CURVE_REPS;
    if (point < 0) {
        first = e->reps;
        n = TUI_EST_MAX_REPS - e->reps;
    } else {
        p.lambda_dw = rwy_params_lambda(&p, true, e->curve_bdw[point]);
    }
    e->point = point;
    char err[256];
    e->stream = n > 0 ? rwy_rep_stream_start(&p, rwy_engine_kind_of(t->e), t->seed, first,
                                             n, 1, err, sizeof err)
                      : NULL;
    if (!e->stream && n > 0) {
        e->failed = true;
        tui_say(t, "estimate: %s", err);
    }
}

void tui_estimate_restart(tui *t)
{
    tui_estimate *e = &t->est;
    tui_estimate_stop(t);
    e->p = *rwy_engine_params(t->e);
    e->p.horizon = 3600;     /* as `rwycap run` takes an hour */
    e->thr = e->imm = e->hold = (rwy_acc){ 0 };
    e->reps = 0;
    e->failed = false;
    e->curve_done = false;
    for (int k = 0; k < TUI_CURVE_PTS; k++) {
        e->curve_bdw[k] = (k + 1) / 10.0 * rwy_params_beta_top(&e->p, true);
        e->curve_thr[k] = e->curve_hold[k] = (rwy_acc){ 0 };
    }
    e->started = tui_real_now();
    e->since = rwy_engine_now(t->e);
    t->dirty = true;
    if (!e->off)
        start(t, -1);
}

bool tui_estimate_pump(tui *t, size_t exactly)
{
    /* exactly n: the results one at a time, waiting for each (a headless
     * run's frames then show the same figures on any machine) */
    if (exactly > 0) {
        bool any = false;
        for (size_t k = 0; k < exactly && t->est.stream; k++) {
            struct timespec ts = { 0, 200000 };
            while (t->est.stream && !pump_some(t, 1))
                nanosleep(&ts, NULL);
            any = true;
        }
        return any;
    }
    return pump_some(t, SIZE_MAX);
}

/* Takes at most limit finished results: whether there were any. */
static bool pump_some(tui *t, size_t limit)
{
    tui_estimate *e = &t->est;
    if (!e->stream)
        return false;
    rwy_metrics m[256];
    size_t got = 0;
    char err[256];
    size_t max = sizeof m / sizeof m[0] < limit ? sizeof m / sizeof m[0] : limit;
    /* the estimate stops for the curve at TUI_EST_FIRST, not beyond */
    if (e->point < 0 && !e->curve_done && e->reps < TUI_EST_FIRST)
        max = TUI_EST_FIRST - e->reps < max ? TUI_EST_FIRST - e->reps : max;
    int rc = rwy_rep_stream_take(e->stream, m, max, &got, err, sizeof err);
    for (size_t i = 0; i < got; i++) {
        if (e->point < 0) {
            rwy_acc_add(&e->thr, m[i].throughput);
            rwy_acc_add(&e->imm, m[i].immediate_fraction);
            rwy_acc_add(&e->hold, m[i].mean_hold);
        } else {
            rwy_acc_add(&e->curve_thr[e->point], m[i].throughput);
            rwy_acc_add(&e->curve_hold[e->point], m[i].mean_hold);
        }
    }
    if (e->point < 0)
        e->reps += got;
    if (rc != 0 && rc != RWY_PAR_DONE) {
        e->failed = true;
        tui_say(t, "estimate: %s", err);
        tui_estimate_stop(t);
        return got > 0;
    }
    if (e->point < 0 && !e->curve_done && e->reps >= TUI_EST_FIRST) {
        tui_estimate_stop(t);
        start(t, 0);
    } else if (e->point >= 0 && rc == RWY_PAR_DONE) {
        tui_estimate_stop(t);
        if (e->point + 1 < TUI_CURVE_PTS) {
            start(t, e->point + 1);
        } else {
            e->curve_done = true;
            start(t, -1);
        }
    } else if (rc == RWY_PAR_DONE) {
        tui_estimate_stop(t);   /* all TUI_EST_MAX_REPS taken */
    }
    return got > 0;
}

void tui_estimate_stats(const tui *t, rwy_stat *thr, rwy_stat *imm, rwy_stat *hold)
{
    /* a failed t quantile leaves the half-width unknown (NaN), not wrong */
    if (rwy_acc_stat(&t->est.thr, thr) != 0)
        thr->ci95 = NAN;
    if (rwy_acc_stat(&t->est.imm, imm) != 0)
        imm->ci95 = NAN;
    if (rwy_acc_stat(&t->est.hold, hold) != 0)
        hold->ci95 = NAN;
}
