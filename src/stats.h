/* stats.h: summaries of replications (mean, standard deviation, 95%
 * confidence half-width from Student's t). */
#ifndef RWY_STATS_H
#define RWY_STATS_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"

typedef struct rwy_stat {
    uint64_t n;   /* values that were defined (NaNs are left out) */
    double mean;  /* NAN when n == 0 */
    double sd;    /* sample standard deviation; NAN when n < 2 */
    double ci95;  /* t_{0.975, n-1} sd / sqrt(n); NAN when n < 2 */
} rwy_stat;

/* Summarises x[0..n).  0, or RWY_EGSL when GSL fails on the t quantile. */
int rwy_stat_compute(const double *x, size_t n, rwy_stat *s);

/* A running summary (Welford), for values that arrive one at a time. */
typedef struct rwy_acc {
    uint64_t n;
    double mean, m2;
} rwy_acc;

/* Adds x unless it is NaN. */
void rwy_acc_add(rwy_acc *a, double x);
/* As rwy_stat_compute() over the values added. */
int rwy_acc_stat(const rwy_acc *a, rwy_stat *s);

#endif
