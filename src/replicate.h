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

typedef struct rwy_batch {
    uint64_t reps;
    rwy_stat throughput;    /* aircraft per hour */
    rwy_stat immediate;     /* fraction of downwind aircraft */
    rwy_stat hold;          /* mean holding time of merged aircraft [s] */
    uint64_t n_si, n_downwind, n_merged, n_immediate; /* summed */
} rwy_batch;

/* Runs replications first .. first + reps - 1 of a finite horizon on up to
 * `threads` threads (0 or 1: the calling thread; parallel.h), each worker
 * reusing one engine, writing each one's metrics over (0, T] to
 * out[r - first].  0, or with a reason in err RWY_EINVAL (the horizon is
 * not finite, or p is not valid) or RWY_ENOMEM. */
int rwy_replicate(const rwy_params *p, rwy_engine_kind kind, uint64_t seed,
                  uint64_t first, uint64_t reps, unsigned threads,
                  rwy_metrics *out, char *err, size_t errlen);

/* Summary of reps results.  0, RWY_ENOMEM, or RWY_EGSL when GSL fails on
 * a t quantile. */
int rwy_batch_summarise(const rwy_metrics *m, uint64_t reps, rwy_batch *b);

/* Online processors (at least 1). */
unsigned rwy_online_cpus(void);

#endif
