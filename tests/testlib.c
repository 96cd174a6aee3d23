/* testlib.c: checks and statistical tests for the test programs. */
#include "testlib.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static int n_checks, n_failed;

void tl_check(int ok, const char *file, int line, const char *fmt, ...)
{
    n_checks++;
    /* TL_VERBOSE=1 shows the figures of passing checks too */
    if (ok && !getenv("TL_VERBOSE"))
        return;
    n_failed += !ok;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s %s:%d: ", ok ? "ok" : "FAIL", file, line);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

int tl_done(void)
{
    printf("%d checks, %d failed\n", n_checks, n_failed);
    return n_failed ? 1 : 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double tl_ks_p(double d, double ne)
{
    double s = sqrt(ne);
    double lambda = (s + 0.12 + 0.11 / s) * d;
    if (lambda < 0.2)
        return 1.0;
    double sum = 0, sign = 1;
    for (int k = 1; k <= 100; k++) {
        double term = sign * exp(-2.0 * k * k * lambda * lambda);
        sum += term;
        if (fabs(term) < 1e-12)
            break;
        sign = -sign;
    }
    double p = 2 * sum;
    return p < 0 ? 0 : p > 1 ? 1 : p;
}

double tl_ks1(double *x, size_t n, double (*cdf)(double, const void *),
              const void *ctx, double *d)
{
    qsort(x, n, sizeof *x, cmp_double);
    double dmax = 0;
    for (size_t i = 0; i < n; i++) {
        double f = cdf(x[i], ctx);
        double lo = f - (double)i / (double)n, hi = (double)(i + 1) / (double)n - f;
        if (lo > dmax)
            dmax = lo;
        if (hi > dmax)
            dmax = hi;
    }
    *d = dmax;
    return tl_ks_p(dmax, (double)n);
}

double tl_ks2(double *a, size_t na, double *b, size_t nb, double *d)
{
    qsort(a, na, sizeof *a, cmp_double);
    qsort(b, nb, sizeof *b, cmp_double);
    size_t i = 0, j = 0;
    double dmax = 0;
    while (i < na && j < nb) {
        double v = a[i] < b[j] ? a[i] : b[j];
        while (i < na && a[i] <= v)
            i++;
        while (j < nb && b[j] <= v)
            j++;
        double diff = fabs((double)i / (double)na - (double)j / (double)nb);
        if (diff > dmax)
            dmax = diff;
    }
    *d = dmax;
    return tl_ks_p(dmax, (double)na * (double)nb / (double)(na + nb));
}

double tl_chisq(const double *x, size_t n,
                double (*quantile)(double, const void *), const void *ctx,
                int bins, double *stat)
{
    double *cut = malloc((size_t)bins * sizeof *cut);
    long *count = calloc((size_t)bins, sizeof *count);
    for (int k = 0; k < bins - 1; k++)
        cut[k] = quantile((double)(k + 1) / bins, ctx);
    cut[bins - 1] = INFINITY;
    for (size_t i = 0; i < n; i++) {
        int lo = 0, hi = bins - 1;
        while (lo < hi) {
            int mid = (lo + hi) / 2;
            if (x[i] <= cut[mid])
                hi = mid;
            else
                lo = mid + 1;
        }
        count[lo]++;
    }
    double e = (double)n / bins, s = 0;
    for (int k = 0; k < bins; k++)
        s += (count[k] - e) * (count[k] - e) / e;
    free(cut);
    free(count);
    *stat = s;
    return gsl_cdf_chisq_Q(s, bins - 1);
}

double tl_mean(const double *x, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < n; i++)
        s += x[i];
    return s / (double)n;
}

double tl_var(const double *x, size_t n)
{
    double m = tl_mean(x, n), s = 0;
    for (size_t i = 0; i < n; i++)
        s += (x[i] - m) * (x[i] - m);
    return s / (double)(n - 1);
}

double tl_welch(const double *a, size_t na, const double *b, size_t nb,
                double *t)
{
    double va = tl_var(a, na) / (double)na, vb = tl_var(b, nb) / (double)nb;
    if (va + vb == 0) {
        *t = tl_mean(a, na) == tl_mean(b, nb) ? 0 : INFINITY;
        return *t == 0 ? 1 : 0;
    }
    *t = (tl_mean(a, na) - tl_mean(b, nb)) / sqrt(va + vb);
    double df = (va + vb) * (va + vb) /
                (va * va / (double)(na - 1) + vb * vb / (double)(nb - 1));
    return 2 * gsl_cdf_tdist_Q(fabs(*t), df);
}

size_t tl_finite(const double *x, size_t n, double *out)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(x[i]))
            out[k++] = x[i];
    return k;
}

const char *tl_write_tmp(const char *name, const char *text)
{
    static char path[128];
    snprintf(path, sizeof path, "/tmp/rwycap-test-%d-%s", (int)getpid(), name);
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    return path;
}

rwy_params tl_hand_params(void)
{
    rwy_params p;
    rwy_params_default(&p);
    rwy_params_make_ideal(&p);
    p.dt = 1;
    p.horizon = 3600;
    return p;
}
