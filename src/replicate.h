/* replicate.h: independent replications at one operating point.
 *
 * Replication r runs on the streams of (seed, r), so its result is the same
 * whichever thread runs it and in whatever order; summaries are taken in
 * replication order, so they are identical for any thread count.
 */
#ifndef RWY_REPLICATE_H
#define RWY_REPLICATE_H

#include <stddef.h>
#include <stdint.h>

#include "engine.h"
#include "stats.h"

/* A drain runs at most this many horizons past the horizon. */
#define RWY_DRAIN_HORIZONS 20

typedef struct rwy_batch {
    uint64_t reps;
    rwy_stat throughput;    /* aircraft per hour */
    rwy_stat immediate;     /* fraction of downwind aircraft */
    rwy_stat hold;          /* mean holding time of merged aircraft [s] */
    /* the mean delay per landing [s]: the merged downwind aircraft's
     * holding over every landing of the interval, straight-in ones at 0
     * (the FAA's delay per arrival) */
    rwy_stat delay;
    /* by stream ([0] straight-in, [1] downwind): throughput and delay per
     * landing (the downwind stream's immediate turns and holding are the
     * totals above; the straight-in stream's delay is 0 by the model) */
    rwy_stat s_thr[2], s_delay[2];
    /* by wake class (the table's index; class 0 alone without a fleet):
     * throughput, the class's downwind immediate-turn fraction and mean
     * holding, delay per landing; and its landings summed */
    rwy_stat c_thr[RWY_NCLASS], c_imm[RWY_NCLASS], c_hold[RWY_NCLASS], c_delay[RWY_NCLASS];
    uint64_t c_si[RWY_NCLASS], c_merged[RWY_NCLASS], c_dw[RWY_NCLASS];
    uint64_t n_si, n_downwind, n_merged, n_immediate; /* summed */
    /* summed: downwind aircraft entering in the counted interval still
     * holding at its end (n_downwind - n_merged without a warmup, when
     * every merge counted entered in it too) */
    uint64_t n_open;
    /* steady state (a warmup or drain): the replications' mean holding of
     * the downwind aircraft entering after the warmup, its quantiles, and
     * its growth, the second half's mean less the first's; stable unless
     * that growth is both significant (its 95% interval above 0) and
     * material (above 10% of the first half's mean), or when a drain did not
     * empty the queue: a queue that grows with the horizon */
    bool steady, stable;
    rwy_stat ss_hold, ss_p50, ss_p90, ss_p95, ss_max, ss_growth;
    double ss_first;         /* the first half's mean over replications */
    /* drained replications' downwind aircraft (entering after the warmup)
     * still holding when the drain's RWY_DRAIN_HORIZONS ran out, summed:
     * any makes the verdict not stable */
    uint64_t ss_undrained;
    /* summed: downwind aircraft entering in the first half of (warmup, T]
     * still holding at T; any makes the verdict not stable */
    uint64_t ss_stuck;
    /* one replication whose intervals (ss_hold's, ss_growth's) come from
     * its RWY_SS_BATCHES batch means by entry time: their n then counts
     * batches */
    bool ss_batched;
} rwy_batch;

/* Runs replications first .. first + reps - 1 of a finite horizon on up to
 * `threads` threads (0 or 1: the calling thread; parallel.h), each worker
 * reusing one engine, writing each one's metrics over (0, T] to
 * out[r - first].  0, or with a reason in err RWY_EINVAL (the horizon is
 * not finite, or p is not valid) or RWY_ENOMEM. */
int rwy_replicate(const rwy_params *p, rwy_engine_kind kind, uint64_t seed,
                  uint64_t first, uint64_t reps, unsigned threads,
                  rwy_metrics *out, char *err, size_t errlen);

/* One replication on an engine just reset to its streams: runs it to the
 * horizon (with --drain on until the downwind queue is gone, at most
 * RWY_DRAIN_HORIZONS more) and takes its metrics over (warmup, T], with
 * the steady-state figures when a warmup or drain is set.  What every
 * command that replicates runs, so run, sweep and capacity agree.  0, or
 * the engine's error (RWY_ENOMEM, ...). */
int rwy_replication_run(rwy_engine *e, const rwy_params *p, rwy_metrics *m);

/* The same, each replication's metrics handed to fn(ctx, r - first, m) in
 * replication order as they finish, none kept: memory stays flat in reps.
 * A non-zero return from fn stops the run and is returned. */
int rwy_replicate_each(const rwy_params *p, rwy_engine_kind kind, uint64_t seed,
                       uint64_t first, uint64_t reps, unsigned threads,
                       int (*fn)(void *ctx, uint64_t i, const rwy_metrics *m), void *ctx,
                       char *err, size_t errlen);

/* Summary of reps results.  0, RWY_ENOMEM, or RWY_EGSL when GSL fails on
 * a t quantile. */
int rwy_batch_summarise(const rwy_metrics *m, uint64_t reps, rwy_batch *b);

/* The same summary built one replication at a time (in replication
 * order, the same numbers to the last bit): init, add each, finish.  The
 * accumulator owns no memory. */
typedef struct rwy_batch_acc {
    rwy_batch b;
    rwy_acc thr, imm, hold, delay, s_thr[2], s_delay[2];
    rwy_acc c_thr[RWY_NCLASS], c_imm[RWY_NCLASS], c_hold[RWY_NCLASS], c_delay[RWY_NCLASS];
    /* replications before a class first landed or entered: its zeros of
     * throughput, added when it does (a class that never does costs no
     * summary work: a run of the paper's model has one) */
    uint64_t c_quiet[RWY_NCLASS];
    bool c_seen[RWY_NCLASS];
    rwy_acc ss[6];           /* hold, p50, p90, p95, max, growth */
    double first;            /* the first halves' sum, over nf */
    uint64_t nf;
    rwy_metrics m0;          /* the first: one replication's batch means */
} rwy_batch_acc;
void rwy_batch_acc_init(rwy_batch_acc *a);
void rwy_batch_acc_add(rwy_batch_acc *a, const rwy_metrics *m);
/* 0, or RWY_EGSL when GSL fails on a t quantile. */
int rwy_batch_acc_finish(rwy_batch_acc *a, rwy_batch *b);

/* Replications without waiting for them: first, first + 1, ... up to
 * first + max_reps - 1, run on `threads` background workers (at least one,
 * parallel.h's background), their metrics taken as they finish, in
 * replication order, so that the first n taken are those rwy_replicate()
 * gives for n.  p is copied.  NULL with err (as rwy_replicate()'s) when it
 * cannot start. */
typedef struct rwy_rep_stream rwy_rep_stream;
rwy_rep_stream *rwy_rep_stream_start(const rwy_params *p, rwy_engine_kind kind,
                                     uint64_t seed, uint64_t first, uint64_t max_reps,
                                     unsigned threads, char *err, size_t errlen);
/* Takes up to max finished replications into out without waiting; *got
 * says how many.  0 while more may come, RWY_PAR_DONE (parallel.h) when
 * all max_reps were taken, or a failing replication's code with err. */
int rwy_rep_stream_take(rwy_rep_stream *s, rwy_metrics *out, size_t max, size_t *got,
                        char *err, size_t errlen);
/* Stops the workers (a running replication finishes first) and frees s
 * (NULL is allowed). */
void rwy_rep_stream_stop(rwy_rep_stream *s);

/* How many items of `seconds` simulated each to hand a worker at once:
 * about a millisecond of work (300 simulated hours; a one-hour replication
 * takes ~3 us, less than a hand-off between threads), between 1 and cap. */
uint64_t rwy_block_items(double seconds, uint64_t cap);

/* Online processors (at least 1). */
unsigned rwy_online_cpus(void);

#endif
