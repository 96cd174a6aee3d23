/* test_rng.c: the model's distributions against GSL's CDFs, and stream
 * seeding.
 *
 * Every sample is drawn from a fixed seed (given below), so the outcome is
 * the same on every run.  Moments are checked within 5 standard errors,
 * goodness of fit (Kolmogorov-Smirnov against the CDF, chi-squared in 50
 * equiprobable bins) at p > 1e-3.  Each law also gets a negative control: the
 * same sample against a slightly wrong law must be rejected (p < 1e-6), so
 * the tests have the power they claim.
 */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../src/rng.h"
#include "testlib.h"

#define N 200000
#define BINS 50

static double x[N];

/* ---- reference laws, computed from GSL's CDFs only ------------------------ */

typedef struct shexp { double shift, mean; } shexp;
static double shexp_cdf(double v, const void *c)
{
    const shexp *s = c;
    return v < s->shift ? 0 : gsl_cdf_exponential_P(v - s->shift, s->mean);
}
static double shexp_q(double p, const void *c)
{
    const shexp *s = c;
    return s->shift + gsl_cdf_exponential_Pinv(p, s->mean);
}

typedef struct gam { double shape, scale; } gam;
static double gam_cdf(double v, const void *c)
{
    const gam *g = c;
    return gsl_cdf_gamma_P(v, g->shape, g->scale);
}
static double gam_q(double p, const void *c)
{
    const gam *g = c;
    return gsl_cdf_gamma_Pinv(p, g->shape, g->scale);
}

/* Truncated normal from the normal CDF directly, not rwy_truncnorm_cdf(). */
typedef struct tn { double mu, sigma, a, b; } tn;
static double tn_cdf(double v, const void *c)
{
    const tn *t = c;
    if (v <= t->a)
        return 0;
    if (v >= t->b)
        return 1;
    double pa = gsl_cdf_gaussian_P(t->a - t->mu, t->sigma);
    double pb = gsl_cdf_gaussian_P(t->b - t->mu, t->sigma);
    return (gsl_cdf_gaussian_P(v - t->mu, t->sigma) - pa) / (pb - pa);
}
static double tn_q(double p, const void *c)
{
    /* bisection on tn_cdf: independent of the sampler's inversion */
    const tn *t = c;
    double lo = t->a, hi = t->b;
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (tn_cdf(mid, c) < p)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}
static void tn_moments(const tn *t, double *mean, double *var)
{
    double al = (t->a - t->mu) / t->sigma, be = (t->b - t->mu) / t->sigma;
    double z = gsl_cdf_ugaussian_P(be) - gsl_cdf_ugaussian_P(al);
    double pa = gsl_ran_ugaussian_pdf(al), pb = gsl_ran_ugaussian_pdf(be);
    *mean = t->mu + t->sigma * (pa - pb) / z;
    *var = t->sigma * t->sigma *
           (1 + (al * pa - be * pb) / z - ((pa - pb) / z) * ((pa - pb) / z));
}

/* ---- helpers -------------------------------------------------------------------- */

static void check_fit(const char *what, double (*cdf)(double, const void *),
                      double (*q)(double, const void *), const void *ctx)
{
    double stat, d;
    double pc = tl_chisq(x, N, q, ctx, BINS, &stat);
    CHECK(pc > 1e-3, "%s: chi-squared %.1f on %d dof, p = %.2g", what, stat,
          BINS - 1, pc);
    double *copy = malloc(N * sizeof *copy);
    memcpy(copy, x, N * sizeof *copy);
    double pk = tl_ks1(copy, N, cdf, ctx, &d);
    CHECK(pk > 1e-3, "%s: KS D = %.5f, p = %.2g", what, d, pk);
    free(copy);
}

static void check_rejects(const char *what, double (*cdf)(double, const void *),
                          const void *ctx)
{
    double *copy = malloc(N * sizeof *copy);
    memcpy(copy, x, N * sizeof *copy);
    double d, p = tl_ks1(copy, N, cdf, ctx, &d);
    CHECK(p < 1e-6, "%s: a wrong law was not rejected (KS D = %.5f, p = %.2g)",
          what, d, p);
    free(copy);
}

static void check_moments(const char *what, double mean, double var,
                          double mu4_over_var2)
{
    double m = tl_mean(x, N), v = tl_var(x, N);
    double se_m = sqrt(var / N), se_v = var * sqrt((mu4_over_var2 - 1) / N);
    CHECK(fabs(m - mean) < 5 * se_m, "%s: mean %.5f, expected %.5f (se %.2g)",
          what, m, mean, se_m);
    CHECK(fabs(v - var) < 5 * se_v, "%s: variance %.5f, expected %.5f (se %.2g)",
          what, v, var, se_v);
}

static gsl_rng *seeded(unsigned long s)
{
    gsl_rng *r = rwy_rng_new();
    gsl_rng_set(r, s);
    return r;
}

/* ---- the laws ------------------------------------------------------------------- */

static void test_shifted_exponential(void)
{
    /* H = T_sep + Exp(Lambda), T_sep 64 s, Lambda 60 /h: seed 11 */
    gsl_rng *r = seeded(11);
    const double rate = 60.0 / 3600.0;
    double mn = INFINITY;
    for (size_t i = 0; i < N; i++) {
        x[i] = rwy_rand_shifted_exp(r, 64, rate);
        mn = fmin(mn, x[i]);
    }
    CHECK(mn >= 64, "shifted exponential below its shift: %g", mn);
    /* Exp: variance m^2, fourth central moment 9 m^4 */
    check_moments("shifted exp", 64 + 1 / rate, 1 / (rate * rate), 9);
    shexp ok = { 64, 1 / rate }, bad = { 64, 1.02 / rate };
    check_fit("shifted exp", shexp_cdf, shexp_q, &ok);
    check_rejects("shifted exp vs mean +2%", shexp_cdf, &bad);
    gsl_rng_free(r);
}

/* The ziggurat's tail (beyond R = 7.697, drawn as R + a fresh Exp(1)) and
 * its far tail: P(X > R) = e^-R, P(X > 12) = e^-12, binomial 5 se over 4e6
 * draws (about 1,810 and 25 expected). */
static void test_exp_tail(void)
{
    gsl_rng *r = rwy_rng_new();
    rwy_rng_key(r, 11, 0, 0);
    const long n = 4000000;
    long over_r = 0, over_12 = 0;
    for (long i = 0; i < n; i++) {
        double v = rwy_rand_exp1(r);
        over_r += v > 7.69711747013104972;
        over_12 += v > 12;
    }
    const double th[2] = { 7.69711747013104972, 12 };
    const long got[2] = { over_r, over_12 };
    for (int k = 0; k < 2; k++) {
        double p = exp(-th[k]), se = sqrt(p * (1 - p) / (double)n);
        CHECK(fabs((double)got[k] / (double)n - p) < 5 * se,
              "Exp(1) tail beyond %g: %ld of %ld, expected %.1f", th[k], got[k], n, p * n);
    }
    gsl_rng_free(r);
}

static void test_gamma(void)
{
    /* eta ~ Gamma(shape 4, mean 5 s): seed 12 */
    gsl_rng *r = seeded(12);
    for (size_t i = 0; i < N; i++)
        x[i] = rwy_rand_gamma_mean(r, 5, 4);
    double k = 4, th = 5.0 / 4;
    /* Gamma: mu4 / var^2 = 3 + 6 / k */
    check_moments("gamma", k * th, k * th * th, 3 + 6 / k);
    gam ok = { k, th }, bad = { 4.2, 5.0 / 4.2 };
    check_fit("gamma", gam_cdf, gam_q, &ok);
    check_rejects("gamma vs shape 4.2 (same mean)", gam_cdf, &bad);
    /* mean 0: no delay at all */
    CHECK(rwy_rand_gamma_mean(r, 0, 4) == 0, "gamma with mean 0 is not 0");
    gsl_rng_free(r);
}

static void test_truncnorm_case(const char *what, tn t, unsigned long seed,
                                int want_reject)
{
    gsl_rng *r = seeded(seed);
    rwy_truncnorm s;
    CHECK(rwy_truncnorm_init(&s, t.mu, t.sigma, t.a, t.b) == 0, "%s: init", what);
    CHECK(s.reject == want_reject, "%s: method %d, expected %d", what, s.reject,
          want_reject);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < N; i++) {
        x[i] = rwy_truncnorm_draw(&s, r);
        lo = fmin(lo, x[i]);
        hi = fmax(hi, x[i]);
    }
    CHECK(lo >= t.a && hi <= t.b, "%s: draws outside [%g, %g]: [%g, %g]", what,
          t.a, t.b, lo, hi);
    double mean, var;
    tn_moments(&t, &mean, &var);
    CHECK(fabs(rwy_truncnorm_mean(&s) - mean) < 1e-9 * (1 + fabs(mean)),
          "%s: rwy_truncnorm_mean %.12g, expected %.12g", what,
          rwy_truncnorm_mean(&s), mean);
    /* Bounded law: mu4/var^2 is at most that of two points, about 1/p(1-p);
     * 6 is a safe bound for these shapes. */
    check_moments(what, mean, var, 6);
    check_fit(what, tn_cdf, tn_q, &t);
    /* wrong by a location shift of 2% of its standard deviation */
    double shift = 0.02 * sqrt(var);
    tn bad = { t.mu + shift, t.sigma, t.a + shift, t.b + shift };
    check_rejects(what, tn_cdf, &bad);
    for (double v = t.a; v <= t.b; v += (t.b - t.a) / 37)
        CHECK(fabs(rwy_truncnorm_cdf(&s, v) - tn_cdf(v, &t)) < 1e-9,
              "%s: cdf at %g: %.12g vs %.12g", what, v, rwy_truncnorm_cdf(&s, v),
              tn_cdf(v, &t));
    gsl_rng_free(r);
}

static void test_truncnorm(void)
{
    /* the voice default: rejection; seed 13 */
    test_truncnorm_case("TN(4,1;[2,7])", (tn){ 4, 1, 2, 7 }, 13, 1);
    /* low mass, by inversion: upper tail, lower tail, two-sided; seeds 14-16 */
    test_truncnorm_case("TN(4,1;[6,9])", (tn){ 4, 1, 6, 9 }, 14, 0);
    test_truncnorm_case("TN(0,1;[-5,-2.5])", (tn){ 0, 1, -5, -2.5 }, 15, 0);
    test_truncnorm_case("TN(4,3;[3.5,4.2])", (tn){ 4, 3, 3.5, 4.2 }, 16, 0);

    rwy_truncnorm s;
    gsl_rng *r = seeded(17);
    CHECK(rwy_truncnorm_init(&s, 4, 0, 2, 7) == 0 && rwy_truncnorm_draw(&s, r) == 4,
          "sd 0 is the constant mean");
    CHECK(rwy_truncnorm_init(&s, 4, 1, 3, 3) == 0 && rwy_truncnorm_draw(&s, r) == 3,
          "a == b is the constant bound");
    CHECK(rwy_truncnorm_init(&s, 4, 1, 7, 2) != 0, "a > b accepted");
    CHECK(rwy_truncnorm_init(&s, 4, 0, 5, 7) != 0, "constant outside bounds accepted");
    CHECK(rwy_truncnorm_init(&s, 0, 1, 100, 101) != 0, "massless interval accepted");
    gsl_rng_free(r);
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t u = *(const uint64_t *)a, v = *(const uint64_t *)b;
    return (u > v) - (u < v);
}

/* The generator against its authors' published outputs: xoshiro256** from
 * the state {1, 2, 3, 4} (as in the reference implementation's and Rust
 * rand_xoshiro's tests), SplitMix64 from 1234567. */
static void test_known_answers(void)
{
    static const uint64_t want[] = { 11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL,
                                     1216172134540287360ULL, 607988272756665600ULL,
                                     16172922978634559625ULL, 8476171486693032832ULL };
    gsl_rng *r = rwy_rng_new();
    CHECK(strcmp(gsl_rng_name(r), RWY_RNG_NAME) == 0, "generator %s", gsl_rng_name(r));
    uint64_t *s = r->state;
    s[0] = 1, s[1] = 2, s[2] = 3, s[3] = 4;
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        unsigned long g = gsl_rng_get(r);
        CHECK(g == (unsigned long)(want[i] >> 32), "output %zu: %lu, want %llu >> 32", i, g,
              (unsigned long long)want[i]);
    }
    s[0] = 1, s[1] = 2, s[2] = 3, s[3] = 4;
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        double u = gsl_rng_uniform(r);
        CHECK(u == (double)(want[i] >> 11) * 0x1.0p-53, "uniform %zu: %.17g", i, u);
    }
    static const uint64_t sm[] = { 6457827717110365317ULL, 3203168211198807973ULL,
                                   9817491932198370423ULL, 4593380528125082431ULL };
    for (uint64_t i = 0; i < 4; i++)
        CHECK(rwy_splitmix64(1234567 + i * 0x9e3779b97f4a7c15ULL) == sm[i],
              "splitmix64 output %llu", (unsigned long long)i);
    gsl_rng_free(r);
}

static void test_seeds(void)
{
    /* every (rep, source) of a run starts its own stream: the first 64 bits
     * of 1.6 million streams all differ (a chance repeat: p ~ 1e-7) */
    const size_t reps = 200000, ns = RWY_RNG_NSTREAMS + RWY_RNG_X_N, n = reps * ns;
    uint64_t *s = malloc(n * sizeof *s);
    gsl_rng *r = rwy_rng_new();
    for (size_t i = 0; i < reps; i++)
        for (unsigned k = 0; k < ns; k++) {
            rwy_rng_key(r, 42, i, k);
            uint64_t hi = gsl_rng_get(r);
            s[i * ns + k] = hi << 32 | gsl_rng_get(r);
        }
    qsort(s, n, sizeof *s, cmp_u64);
    size_t dup = 0;
    for (size_t i = 1; i < n; i++)
        dup += s[i] == s[i - 1];
    CHECK(dup == 0, "%zu repeated stream starts among %zu", dup, n);
    /* a function of its key, and of the seed */
    rwy_rng_key(r, 7, 3, RWY_RNG_TAU);
    unsigned long a = gsl_rng_get(r);
    rwy_rng_key(r, 7, 3, RWY_RNG_TAU);
    CHECK(gsl_rng_get(r) == a, "keying is not a function");
    rwy_rng_key(r, 8, 3, RWY_RNG_TAU);
    CHECK(gsl_rng_get(r) != a, "the user seed does not matter");
    /* neighbouring keys are uncorrelated: the mean product of centred
     * uniforms of replication i and i + 1 (and of sources k, k + 1) is
     * 0 with sd 1 / (12 sqrt(n)); within 5 sd */
    gsl_rng *q = rwy_rng_new();
    const int m = 20000, per = 50;
    double sum_rep = 0, sum_src = 0;
    for (int i = 0; i < m; i++) {
        gsl_rng *pair[2] = { r, q };
        for (int kind = 0; kind < 2; kind++) {
            rwy_rng_key(pair[0], 9, (uint64_t)i, kind ? 1u : 2u);
            rwy_rng_key(pair[1], 9, (uint64_t)i + (kind ? 0 : 1), kind ? 2u : 2u);
            double acc = 0;
            for (int j = 0; j < per; j++)
                acc += (gsl_rng_uniform(pair[0]) - 0.5) * (gsl_rng_uniform(pair[1]) - 0.5);
            *(kind ? &sum_src : &sum_rep) += acc;
        }
    }
    double sd = 1 / (12 * sqrt((double)m * per));
    CHECK(fabs(sum_rep / (m * per)) < 5 * sd, "replications i, i+1 correlate: %.3g (sd %.2g)",
          sum_rep / (m * per), sd);
    CHECK(fabs(sum_src / (m * per)) < 5 * sd, "sources 1, 2 correlate: %.3g (sd %.2g)",
          sum_src / (m * per), sd);
    gsl_rng_free(q);
    gsl_rng_free(r);
    free(s);
}

static void test_ks_reference(void)
{
    /* the Kolmogorov law's 5% point is 1.3581 / sqrt(n) */
    double p = tl_ks_p(1.3581 / sqrt(1e6), 1e6);
    CHECK(fabs(p - 0.05) < 0.002, "KS p at the 5%% point: %g", p);
}

int main(void)
{
    rwy_lib_init();
    test_ks_reference();
    test_shifted_exponential();
    test_gamma();
    test_truncnorm();
    test_known_answers();
    test_exp_tail();
    test_seeds();
    return tl_done();
}
