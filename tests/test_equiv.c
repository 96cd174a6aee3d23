/* test_equiv.c: the event engine equals the stepped oracle in distribution.
 *
 * At each operating point, 800 one-hour replications per engine from
 * independent seeds (step: seed 1001, event: seed 2002), so the samples are
 * independent.  For each metric (throughput, immediate-turn fraction, mean
 * holding) a two-sample Kolmogorov-Smirnov test and Welch's t test must not
 * reject at p < 1e-3.  Voice message times are random here, so the engines
 * draw differently and only the laws can agree (test_engine.c checks the
 * draw-for-draw agreement where nothing is drawn).
 *
 * Power: the same tests must reject the oracle at P_A 0.5 against the event
 * engine at P_A 0.6, so a difference of that size would not slip through.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../src/replicate.h"
#include "../src/rng.h"
#include "testlib.h"

#define R 800

typedef struct point {
    const char *name;
    rwy_mode mode;
    double pa, mu_on, lambda_si, lambda_dw;
} point;

static void run(const rwy_params *p, rwy_engine_kind k, uint64_t seed,
                rwy_metrics *m)
{
    char err[200];
    int rc = rwy_replicate(p, k, seed, 0, R, 2, m, err, sizeof err);
    CHECK(rc == 0, "replicate: %s", err);
}

static void column(const rwy_metrics *m, int which, double *out, size_t *n)
{
    double v[R];
    for (size_t i = 0; i < R; i++)
        v[i] = which == 0 ? m[i].throughput
             : which == 1 ? m[i].immediate_fraction
                          : m[i].mean_hold;
    *n = tl_finite(v, R, out);
}

static const char *const metric_names[] = { "throughput", "immediate", "hold" };

/* Smallest p-value over the three metrics and two tests. */
static double compare(const char *name, const rwy_metrics *a,
                      const rwy_metrics *b, int verbose)
{
    double pmin = 1;
    for (int k = 0; k < 3; k++) {
        double x[R], y[R];
        size_t nx, ny;
        column(a, k, x, &nx);
        column(b, k, y, &ny);
        if (nx < 20 || ny < 20)
            continue;
        double t, d;
        double pw = tl_welch(x, nx, y, ny, &t);
        double mx = tl_mean(x, nx), my = tl_mean(y, ny);
        double pk = tl_ks2(x, nx, y, ny, &d);
        if (verbose)
            printf("  %-24s %-10s step %10.4f event %10.4f  Welch p %.3f  KS p %.3f\n",
                   name, metric_names[k], mx, my, pw, pk);
        pmin = fmin(pmin, fmin(pw, pk));
    }
    return pmin;
}

static rwy_params params_of(const point *pt)
{
    rwy_params p;
    rwy_params_default(&p);
    p.mode = pt->mode;
    p.pa = pt->pa;
    p.mu_on = pt->mu_on;
    p.lambda_si = pt->lambda_si;
    p.lambda_dw = pt->lambda_dw;
    return p;
}

int main(void)
{
    rwy_lib_init();
    static const point pts[] = {
        { "voice P_A 0.5 busy", RWY_MODE_VOICE, 0.5, 1.0, 60, 30 },
        { "voice P_A 0.8 dw-heavy", RWY_MODE_VOICE, 0.8, 1.0, 30, 60 },
        { "voice P_A 1 light", RWY_MODE_VOICE, 1.0, 1.0, 20, 10 },
        { "voice P_A 0.7 slow link", RWY_MODE_VOICE, 0.7, 0.2, 60, 15 },
        { "datalink P_A 0.5", RWY_MODE_DATALINK, 0.5, 1.0, 60, 30 },
    };
    static rwy_metrics a[R], b[R];
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        rwy_params p = params_of(&pts[i]);
        run(&p, RWY_ENGINE_STEP, 1001, a);
        run(&p, RWY_ENGINE_EVENT, 2002, b);
        double pmin = compare(pts[i].name, a, b, 1);
        CHECK(pmin > 1e-3, "%s: the engines differ (smallest p %.2g)",
              pts[i].name, pmin);
    }
    /* power */
    rwy_params p = params_of(&pts[0]);
    run(&p, RWY_ENGINE_STEP, 1001, a);
    p.pa = 0.6;
    run(&p, RWY_ENGINE_EVENT, 2002, b);
    double pmin = compare("power: 0.5 vs 0.6", a, b, 1);
    CHECK(pmin < 1e-3, "P_A 0.5 against 0.6 not detected (smallest p %.2g)", pmin);
    return tl_done();
}
