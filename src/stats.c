/* stats.c: replication summaries. */
#include "stats.h"

#include <gsl/gsl_cdf.h>
#include <math.h>

/* Welford: one pass, no cancellation for long runs. */
void rwy_acc_add(rwy_acc *a, double x)
{
    if (isnan(x))
        return;
    a->n++;
    double d = x - a->mean;
    a->mean += d / (double)a->n;
    a->m2 += d * (x - a->mean);
}

int rwy_acc_stat(const rwy_acc *a, rwy_stat *s)
{
    *s = (rwy_stat){ .n = a->n, .mean = NAN, .sd = NAN, .ci95 = NAN };
    if (a->n == 0)
        return 0;
    s->mean = a->mean;
    if (a->n < 2)
        return 0;
    s->sd = sqrt(a->m2 / (double)(a->n - 1));
    double q = gsl_cdf_tdist_Pinv(0.975, (double)(a->n - 1));
    if (!isfinite(q))
        return RWY_EGSL;
    s->ci95 = q * s->sd / sqrt((double)a->n);
    return 0;
}

int rwy_stat_compute(const double *x, size_t n, rwy_stat *s)
{
    rwy_acc a = { 0 };
    for (size_t i = 0; i < n; i++)
        rwy_acc_add(&a, x[i]);
    return rwy_acc_stat(&a, s);
}
