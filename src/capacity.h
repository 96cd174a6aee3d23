/* capacity.h: the runway's capacities at one scenario (`rwycap capacity`).
 *
 * Saturation capacity: the throughput with the downwind stream saturated
 * (Lambda_DW so large that beta_DW is 3600 / T_sep to within 1e-6), the
 * appendix's setting; with no delays and P_A = 1 the closed form beta_max.
 *
 * Practical capacity (the FAA's, AC 150/5060-5): the throughput at which
 * the mean delay per arrival reaches a target (240 s by default), as the
 * downwind demand grows at the scenario's straight-in rate, or along
 * beta_DW = mix beta_SI.  A replication's delay per arrival is its merged
 * downwind aircraft's holding summed over all its arrivals (straight-in
 * ones count with zero delay, as the FAA's definition has them); the
 * target is found by bisection on beta_DW, every evaluation running the
 * same replications (common random numbers), so the mean delay is a
 * smooth, rising function of the demand.  The search runs in `batches`
 * independent batches of replications; the capacity is the batches' mean
 * and its 95% half-width is Student's over them.
 *
 * Return values (error.h): 0, or RWY_EINVAL (a spec out of range, with
 * err) or a replication's failure.
 */
#ifndef RWY_CAPACITY_H
#define RWY_CAPACITY_H

#include <stdbool.h>
#include <stdint.h>

#include "engine.h"
#include "stats.h"

typedef struct rwy_capacity_spec {
    rwy_params p;            /* the scenario: its Lambda_SI, link and delays */
    rwy_engine_kind engine;
    uint64_t seed;
    uint64_t reps;           /* replications of each evaluation, in all */
    unsigned threads;
    double delay;            /* target mean delay per arrival [s] */
    double mix;              /* 0: beta_DW grows at the scenario's beta_SI;
                                > 0: along beta_DW = mix beta_SI */
    unsigned batches;        /* at least 2 */
} rwy_capacity_spec;

typedef struct rwy_capacity {
    rwy_stat saturation;     /* throughput [1/h] over the replications */
    double practical, practical_ci95;   /* [1/h] */
    double beta_si, beta_dw; /* the demand there (batches' means) [1/h] */
    double delay_all;        /* mean delay per arrival there [s] */
    double delay_dw;         /* mean holding of the merged downwind ones [s] */
    bool reached;            /* the target reached below saturation demand;
                                else practical is the throughput at the
                                largest demand searched */
} rwy_capacity;

int rwy_capacity_compute(const rwy_capacity_spec *s, rwy_capacity *out, char *err,
                         size_t errlen);

#endif
