/* stats.c: replication summaries. */
#include "stats.h"

#include <gsl/gsl_cdf.h>
#include <math.h>

int rwy_stat_compute(const double *x, size_t n, rwy_stat *s)
{
    *s = (rwy_stat){ .mean = NAN, .sd = NAN, .ci95 = NAN };
    /* Welford: one pass, no cancellation for long runs. */
    double mean = 0, m2 = 0;
    uint64_t k = 0;
    for (size_t i = 0; i < n; i++) {
        double v = x[i];
        if (isnan(v))
            continue;
        k++;
        double d = v - mean;
        mean += d / (double)k;
        m2 += d * (v - mean);
    }
    s->n = k;
    if (k == 0)
        return 0;
    s->mean = mean;
    if (k < 2)
        return 0;
    s->sd = sqrt(m2 / (double)(k - 1));
    double q = gsl_cdf_tdist_Pinv(0.975, (double)(k - 1));
    if (!isfinite(q))
        return -1;
    s->ci95 = q * s->sd / sqrt((double)k);
    return 0;
}
