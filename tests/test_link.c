/* test_link.c: the on/off link against its closed forms, drawn with its
 * full history and lazily (link.h); each check below runs on both.
 *
 *  - long-run up fraction is P_A: time average over 2e5 s, within 5
 *    standard errors of the alternating renewal process,
 *    sd^2 = 2 P_A (1 - P_A) / ((lambda_off + mu_on) T);
 *  - the state at 0 is up with probability P_A (20000 seeds, binomial 5 se);
 *  - continuity: of up instants, the fraction still up tau later is
 *    exp(-lambda_off tau) (binomial 5 se);
 *  - a message's interval is closed: a switch at t + tau cuts it;
 *  - a rate change holds from its instant on, leaves the past alone;
 *  - forgetting history changes no answer after the forget point.
 *  - the transition law: of links up at t = 50, the fraction up d later is
 *    P_A + (1 - P_A) exp(-(lambda_off + mu_on) d), for lags the lazy link
 *    walks (d = 0.3, 1) and jumps by the law (d = 5, 40); binomial 5 se,
 *    20000 keyed streams each;
 *  - up-period lengths are Exp(lambda_off): KS against the CDF, p > 1e-3;
 *  - rwy_link_seek_up() finds what a walk of the periods finds.
 * Negative controls: the same estimator separates P_A 0.8 from 0.78, and
 * the transition check rejects a 20% error in the rate.
 */
#include <math.h>
#include <stdlib.h>

#include "../src/link.h"
#include "../src/rng.h"
#include "testlib.h"

typedef int (*link_init_fn)(rwy_link *, double, double, const gsl_rng *);
static const link_init_fn inits[2] = { rwy_link_init, rwy_link_init_lazy };
static const char *const init_names[2] = { "full", "lazy" };
static link_init_fn link_init = rwy_link_init;

static gsl_rng *seeded(unsigned long s)
{
    gsl_rng *r = rwy_rng_new();
    gsl_rng_set(r, s);
    return r;
}

/* Up time over [0, T] walking the periods. */
static double up_fraction(rwy_link *l, double t0, double T)
{
    double t = t0, up_time = 0;
    while (t < T) {
        bool up;
        double end;
        if (rwy_link_period(l, t, &up, &end) != 0)
            return NAN;
        double e = fmin(end, T);
        if (up)
            up_time += e - t;
        t = e;
    }
    return up_time / (T - t0);
}

static void test_availability(double pa, double mu, unsigned long seed)
{
    const double T = 2e5;
    gsl_rng *r = seeded(seed);
    rwy_link l = { 0 };
    CHECK(link_init(&l, pa, mu, r) == 0, "init");
    double f = up_fraction(&l, 0, T);
    double lo = rwy_link_lambda_off(pa, mu);
    double se = sqrt(2 * pa * (1 - pa) / ((lo + mu) * T));
    CHECK(fabs(f - pa) < 5 * se + 1e-12,
          "P_A %g, mu_on %g: up fraction %.5f (se %.2g)", pa, mu, f, se);
    rwy_link_free(&l);
    gsl_rng_free(r);
}

static void test_initial_state(double pa)
{
    const int n = 20000;
    int ups = 0;
    gsl_rng *r = rwy_rng_new();
    rwy_link l = { 0 };
    for (int i = 0; i < n; i++) {
        rwy_rng_key(r, 5, (uint64_t)i, RWY_RNG_LINK);
        link_init(&l, pa, 1.0, r);
        bool up;
        double end;
        rwy_link_period(&l, 0, &up, &end);
        ups += up;
    }
    double se = sqrt(pa * (1 - pa) / n);
    CHECK(fabs((double)ups / n - pa) < 5 * se + 1e-12,
          "P_A %g: up at 0 in %.4f of runs (se %.2g)", pa, (double)ups / n, se);
    rwy_link_free(&l);
    gsl_rng_free(r);
}

static void test_continuity(double pa, double mu, double tau, unsigned long seed)
{
    gsl_rng *r = seeded(seed);
    rwy_link l = { 0 };
    link_init(&l, pa, mu, r);
    /* instants far apart relative to the periods, so nearly independent */
    long up_n = 0, kept = 0;
    for (double t = 0; t < 4e6; t += 37.3) {
        bool up, ok;
        double end;
        rwy_link_period(&l, t, &up, &end);
        if (!up)
            continue;
        up_n++;
        rwy_link_pass(&l, t, tau, &ok);
        kept += ok;
    }
    double want = exp(-rwy_link_lambda_off(pa, mu) * tau);
    double got = (double)kept / (double)up_n;
    double se = sqrt(want * (1 - want) / (double)up_n);
    CHECK(fabs(got - want) < 5 * se + 1e-12,
          "P_A %g, tau %g: continuity %.5f, expected %.5f (se %.2g, n %ld)", pa,
          tau, got, want, se, up_n);
    rwy_link_free(&l);
    gsl_rng_free(r);
}

static void test_closed_interval(void)
{
    /* up [0,5), down [5,8), up [8,9), down [9, inf) */
    static const double sw[] = { 5, 8, 9 };
    rwy_link l = { 0 };
    rwy_link_init_script(&l, true, sw, 3);
    bool ok, up;
    double end;
    rwy_link_pass(&l, 4, 0.9, &ok);
    CHECK(ok, "message [4, 4.9] should pass");
    rwy_link_pass(&l, 4, 1.0, &ok);
    CHECK(!ok, "message [4, 5] ends on the switch and must fail");
    rwy_link_pass(&l, 5, 0, &ok);
    CHECK(!ok, "down at the switch instant 5");
    rwy_link_pass(&l, 8, 0, &ok);
    CHECK(ok, "up at the switch instant 8");
    rwy_link_period(&l, 7.99, &up, &end);
    CHECK(!up && end == 8, "period at 7.99: up %d end %g", up, end);
    rwy_link_period(&l, 100, &up, &end);
    CHECK(!up && isinf(end), "after the script: down for ever (%d, %g)", up, end);
    rwy_link_free(&l);

    /* P_A = 1: never a switch */
    gsl_rng *r = seeded(3);
    link_init(&l, 1.0, 1.0, r);
    rwy_link_period(&l, 1e9, &up, &end);
    CHECK(up && isinf(end), "P_A 1 must be up for ever");
    rwy_link_free(&l);
    gsl_rng_free(r);
}

/* Instants in [0, t_end] where two links disagree on the state. */
static int state_differences(rwy_link *a, rwy_link *b, double t_end)
{
    int differ = 0;
    for (double t = 0; t <= t_end; t += 0.05) {
        bool ua, ub;
        double ea, eb;
        rwy_link_period(a, t, &ua, &ea);
        rwy_link_period(b, t, &ub, &eb);
        differ += ua != ub;
    }
    return differ;
}

static void test_rate_change(void)
{
    /* Same seed twice; one changes P_A 0.9 -> 0.5 at t = 1000, after its
     * realisation has been generated that far. */
    gsl_rng *ra = seeded(21), *rb = seeded(21);
    rwy_link a = { 0 }, b = { 0 };
    link_init(&a, 0.9, 1.0, ra);
    link_init(&b, 0.9, 1.0, rb);
    bool up;
    double end;
    rwy_link_period(&b, 1010, &up, &end);
    CHECK(rwy_link_set_rates(&b, 1000, 0.5, 1.0) == 0, "set_rates");
    int differ = state_differences(&a, &b, 1000);
    CHECK(differ == 0, "a rate change rewrote the past (%d instants)", differ);
    const double T = 1000 + 2e5;
    double f = up_fraction(&b, 1000, T);
    double se = sqrt(2 * 0.5 * 0.5 / (2.0 * 2e5));
    CHECK(fabs(f - 0.5) < 5 * se, "after the change: up fraction %.5f", f);
    rwy_link_free(&a);
    rwy_link_free(&b);
    gsl_rng_free(ra);
    gsl_rng_free(rb);
}

static void test_forget(void)
{
    gsl_rng *ra = seeded(31), *rb = seeded(31);
    rwy_link a = { 0 }, b = { 0 };
    link_init(&a, 0.5, 1.0, ra);
    link_init(&b, 0.5, 1.0, rb);
    int differ = 0;
    for (double t = 0; t < 5e4; t += 0.7) {
        bool ua, ub;
        double ea, eb;
        rwy_link_period(&a, t, &ua, &ea);
        if ((long)t % 1000 == 0)
            rwy_link_forget(&b, t - 10);
        rwy_link_period(&b, t, &ub, &eb);
        differ += ua != ub || ea != eb;
    }
    CHECK(differ == 0, "forgetting history changed %d answers", differ);
    CHECK(b.sw.n - b.head < a.sw.n / 2, "forget kept %zu of %zu switches",
          b.sw.n - b.head, a.sw.n);
    rwy_link_free(&a);
    rwy_link_free(&b);
    gsl_rng_free(ra);
    gsl_rng_free(rb);
}

/* P(up at 50 + d | up at 50) against the chain's law; 0 when it fails. */
static int transition_case(double pa, double mu, double d, double rate_scale, bool report)
{
    const int n = 20000;
    gsl_rng *r = rwy_rng_new();
    rwy_link l = { 0 };
    long up_n = 0, still = 0;
    for (int i = 0; i < n; i++) {
        rwy_rng_key(r, 77, (uint64_t)i, RWY_RNG_LINK);
        link_init(&l, pa, mu, r);
        bool up;
        double end;
        rwy_link_period(&l, 50, &up, &end);
        if (!up)
            continue;
        up_n++;
        rwy_link_period(&l, 50 + d, &up, &end);
        still += up;
    }
    double q = (rwy_link_lambda_off(pa, mu) + mu) * rate_scale;
    double want = pa + (1 - pa) * exp(-q * d);
    double got = (double)still / (double)up_n;
    double se = sqrt(want * (1 - want) / (double)up_n);
    int ok = fabs(got - want) < 5 * se + 1e-12;
    if (report)
        CHECK(ok, "%s, P_A %g, lag %g: up after up %.4f, want %.4f (se %.2g)",
              init_names[link_init == rwy_link_init_lazy], pa, d, got, want, se);
    rwy_link_free(&l);
    gsl_rng_free(r);
    return ok;
}

static void test_transition(void)
{
    static const double lags[] = { 0.3, 1, 5, 40 };
    for (size_t i = 0; i < 4; i++) {
        transition_case(0.5, 1.0, lags[i], 1, true);
        transition_case(0.8, 0.5, lags[i], 1, true);
    }
    /* power: a rate 20% off is caught where the law still moves */
    CHECK(!transition_case(0.5, 1.0, 0.3, 1.2, false),
          "%s: a 20%% error in the rate passed", init_names[link_init == rwy_link_init_lazy]);
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void test_run_lengths(double pa, double mu, unsigned long seed)
{
    enum { N = 20000 };
    static double len[N];
    gsl_rng *r = seeded(seed);
    rwy_link l = { 0 };
    link_init(&l, pa, mu, r);
    bool up;
    double end, t;
    rwy_link_period(&l, 0, &up, &end);
    int k = 0;
    /* whole up periods: from a switch into up to the next switch */
    for (t = end; k < N;) {
        rwy_link_period(&l, t, &up, &end);
        if (up)
            len[k++] = end - t;
        t = end;
    }
    qsort(len, N, sizeof len[0], cmp_d);
    double lam = rwy_link_lambda_off(pa, mu), dmax = 0;
    for (int i = 0; i < N; i++) {
        double F = 1 - exp(-lam * len[i]);
        dmax = fmax(dmax, fmax(fabs(F - (double)i / N), fabs(F - (double)(i + 1) / N)));
    }
    double p = tl_ks_p(dmax, N);
    CHECK(p > 1e-3, "%s, P_A %g: up periods not Exp(%g): KS p %.2g",
          init_names[link_init == rwy_link_init_lazy], pa, lam, p);
    rwy_link_free(&l);
    gsl_rng_free(r);
}

static void test_seek(void)
{
    /* on the same full history, seek_up and a walk of the periods agree */
    gsl_rng *ra = seeded(51), *rb = seeded(51);
    rwy_link a = { 0 }, b = { 0 };
    rwy_link_init(&a, 0.5, 1.0, ra);
    rwy_link_init(&b, 0.5, 1.0, rb);
    int differ = 0, found = 0;
    double s = 0;
    for (int i = 0; i < 2000; i++) {
        double from, end;
        rwy_link_seek_up(&a, s, 2.5, 1e9, &from, &end);
        /* the walk */
        double t = s, e2;
        bool up;
        for (;;) {
            rwy_link_period(&b, t, &up, &e2);
            if (up && t + 2.5 < e2)
                break;
            t = e2;
        }
        differ += from != t || end != e2;
        found++;
        s = end + 0.01;
    }
    CHECK(differ == 0, "seek_up differs from the walk in %d of %d", differ, found);
    /* a limit: nothing found by it gives the first switch after it */
    double from, end;
    rwy_link_seek_up(&a, s, 1e6, s + 100, &from, &end);
    CHECK(from > s + 100 && from < s + 200, "seek_up past its limit: %g (limit %g)", from,
          s + 100);
    rwy_link_free(&a);
    rwy_link_free(&b);
    gsl_rng_free(ra);
    gsl_rng_free(rb);
}

static void test_power(void)
{
    /* the availability check separates P_A 0.8 from 0.78 */
    gsl_rng *r = seeded(41);
    rwy_link l = { 0 };
    link_init(&l, 0.78, 1.0, r);
    const double T = 2e5;
    double f = up_fraction(&l, 0, T);
    double se = sqrt(2 * 0.8 * 0.2 / ((0.25 + 1) * T));
    CHECK(fabs(f - 0.8) > 5 * se, "P_A 0.78 passed for 0.8 (%.5f, se %.2g)", f, se);
    rwy_link_free(&l);
    gsl_rng_free(r);
}

int main(void)
{
    rwy_lib_init();
    static const double pas[] = { 0.5, 0.8, 0.95 };
    for (int m = 0; m < 2; m++) {
        link_init = inits[m];
        for (int i = 0; i < 3; i++) {
            test_availability(pas[i], 1.0, 100 + (unsigned long)i);
            test_availability(pas[i], 0.2, 200 + (unsigned long)i);
            test_initial_state(pas[i]);
            test_continuity(pas[i], 1.0, 4.0, 300 + (unsigned long)i);
            test_continuity(pas[i], 1.0, 7.0, 400 + (unsigned long)i);
            test_run_lengths(pas[i], 1.0, 500 + (unsigned long)i);
        }
        test_transition();
        test_power();
    }
    link_init = rwy_link_init;
    test_closed_interval();
    test_rate_change();
    test_forget();
    test_seek();
    return tl_done();
}
