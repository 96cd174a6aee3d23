/* testlib.h: checks and the statistical tests the test programs share.
 * A test program calls tl_check() (through CHECK) and ends with
 * `return tl_done();`, which prints a summary and gives the exit status the
 * automake harness reads (0 pass, 1 fail). */
#ifndef RWY_TESTLIB_H
#define RWY_TESTLIB_H

#include <stddef.h>

#include "../src/params.h"

void tl_check(int ok, const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
#define CHECK(cond, ...) tl_check(!!(cond), __FILE__, __LINE__, __VA_ARGS__)
int tl_done(void);

/* Two-sided p-value of the Kolmogorov distribution at statistic d for an
 * effective sample size ne (Stephens' correction). */
double tl_ks_p(double d, double ne);
/* One-sample KS of x[0..n) (sorted in place) against cdf. */
double tl_ks1(double *x, size_t n, double (*cdf)(double, const void *),
              const void *ctx, double *d);
/* Two-sample KS (both sorted in place). */
double tl_ks2(double *a, size_t na, double *b, size_t nb, double *d);
/* Chi-squared goodness of fit in `bins` equiprobable bins cut at the
 * quantiles of the reference law; p-value from GSL's chi-squared law. */
double tl_chisq(const double *x, size_t n,
                double (*quantile)(double, const void *), const void *ctx,
                int bins, double *stat);
/* Welch's two-sample t test of equal means: two-sided p-value. */
double tl_welch(const double *a, size_t na, const double *b, size_t nb,
                double *t);
/* Writes text to /tmp/rwycap-test-PID-NAME and returns that path (a
 * static buffer, overwritten by the next call). */
const char *tl_write_tmp(const char *name, const char *text);
double tl_mean(const double *x, size_t n);
double tl_var(const double *x, size_t n);
/* The hand-worked schedules' parameters: the model's defaults in the
 * ideal setting (no delays, P_A 1, datalink), dt 1 s, horizon 3600 s. */
rwy_params tl_hand_params(void);
/* Copies the finite values of x into out; returns how many. */
size_t tl_finite(const double *x, size_t n, double *out);

#endif
