/* test_sweep.c: sweep designs and execution, and the analysis on
 * synthetic data with known answers.
 *
 *  - log-uniform design: ln Lambda uniform on [ln 1, ln 3000] (KS, 20000
 *    samples, p > 1e-3), the two rates uncorrelated (|r| < 4/sqrt(n));
 *  - grid design: exactly the asked values, in order;
 *  - common random numbers: every row of a unit sees the same arrivals;
 *  - execution: the same rows in the same order for 1 and 3 threads, for
 *    two interleaved "ranks", and a stop emits exactly a prefix;
 *  - binning: counts, means, standard deviations and t-based confidence
 *    half-widths computed by hand; edges, ordering, min-count;
 *  - exponential fits: exact data recovered to 1e-8, R^2 = 1; noisy data
 *    within 2%; the slope table from synthetic cells;
 *  - validation RMS and maximum on cells with known differences;
 *  - the CSV reader on good and bad files.
 */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../src/analyze.h"
#include "../src/csv.h"
#include "../src/grow.h"
#include "../src/rng.h"
#include "../src/sweep.h"
#include "../src/sweep_csv.h"
#include "../src/theory.h"
#include "testlib.h"

/* ---- designs ---------------------------------------------------------------- */

static double uniform_cdf(double x, const void *c)
{
    const double *ab = c;
    return x <= ab[0] ? 0 : x >= ab[1] ? 1 : (x - ab[0]) / (ab[1] - ab[0]);
}

/* A sweep of design d over the default parameters, seed 3. */
static void sweep_of(const rwy_design *d, rwy_sweep *s)
{
    rwy_params p;
    rwy_params_default(&p);
    char err[256];
    CHECK(rwy_sweep_init(s, d, &p, RWY_ENGINE_EVENT, 3, err, sizeof err) == 0, "%s", err);
}

static void test_loguniform(void)
{
    rwy_design d;
    rwy_design_default(&d);
    rwy_sweep s;
    sweep_of(&d, &s);
    CHECK(s.n_points == 20000 && s.n_units == 20000 && s.rows_per_unit == 12,
          "paper design: %llu points, %zu rows per unit",
          (unsigned long long)s.n_points, s.rows_per_unit);
    size_t n = s.n_points;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    for (size_t i = 0; i < n; i++) {
        x[i] = log(s.lambda_si[i]);
        y[i] = log(s.lambda_dw[i]);
    }
    double mx = tl_mean(x, n), my = tl_mean(y, n), sxy = 0;
    for (size_t i = 0; i < n; i++)
        sxy += (x[i] - mx) * (y[i] - my);
    double r = sxy / (double)(n - 1) / sqrt(tl_var(x, n) * tl_var(y, n));
    CHECK(fabs(r) < 4 / sqrt((double)n), "Lambda_SI and Lambda_DW correlated: %g", r);
    double ab[2] = { 0, log(3000) }, dks;
    double p1 = tl_ks1(x, n, uniform_cdf, ab, &dks);
    CHECK(p1 > 1e-3, "ln Lambda_SI not uniform: D %.4f p %.2g", dks, p1);
    double p2 = tl_ks1(y, n, uniform_cdf, ab, &dks);
    CHECK(p2 > 1e-3, "ln Lambda_DW not uniform: D %.4f p %.2g", dks, p2);
    /* negative control: not uniform on [ln 1, ln 2500] */
    double ab2[2] = { 0, log(2500) };
    CHECK(tl_ks1(x, n, uniform_cdf, ab2, &dks) < 1e-6, "KS cannot tell the range");
    for (size_t i = 0; i < n; i++)
        CHECK(fabs(s.beta_si[i] - rwy_beta_from_lambda(s.lambda_si[i], 64)) < 1e-12,
              "beta of sample %zu", i);
    free(x);
    free(y);
    rwy_sweep_free(&s);
}

static void test_grid(void)
{
    rwy_design d;
    rwy_design_default(&d);
    d.kind = RWY_DESIGN_GRID;
    d.si_lo = 10, d.si_hi = 30, d.si_step = 10;
    d.dw_lo = 5, d.dw_hi = 7, d.dw_step = 1;
    d.reps = 2;
    rwy_sweep s;
    sweep_of(&d, &s);
    CHECK(s.n_points == 9 && s.n_units == 18, "grid: %llu points",
          (unsigned long long)s.n_points);
    for (size_t i = 0; i < 9; i++) {
        double bsi = 10 + 10 * (double)(i / 3), bdw = 5 + (double)(i % 3);
        CHECK(s.beta_si[i] == bsi && s.beta_dw[i] == bdw,
              "node %zu: (%g, %g), want (%g, %g)", i, s.beta_si[i], s.beta_dw[i],
              bsi, bdw);
        CHECK(fabs(rwy_beta_from_lambda(s.lambda_si[i], 64) - bsi) < 1e-9,
              "node %zu: lambda does not give beta", i);
    }
    rwy_sweep_free(&s);
    rwy_params p;
    rwy_params_default(&p);
    char err[256];
    d.si_hi = 60;
    CHECK(rwy_sweep_init(&s, &d, &p, RWY_ENGINE_EVENT, 3, err, sizeof err) ==
              RWY_EINVAL && strstr(err, "grid-si"), "beta above 3600/tsep: '%s'", err);
}

/* ---- common random numbers and execution -------------------------------------- */

static rwy_sweep small_sweep(uint64_t samples)
{
    rwy_design d;
    rwy_design_default(&d);
    d.samples = samples;
    rwy_params p;
    rwy_params_default(&p);
    rwy_sweep s;
    rwy_sweep_init(&s, &d, &p, RWY_ENGINE_EVENT, 11, NULL, 0);
    return s;
}

static void test_crn(void)
{
    rwy_sweep s = small_sweep(30);
    rwy_sweep_row rows[12];
    rwy_engine *e = NULL;
    int same = 0;
    for (uint64_t u = 0; u < s.n_units; u++) {
        CHECK(rwy_sweep_unit(&s, u, &e, rows) == 0, "unit %llu", (unsigned long long)u);
        bool eq = true;
        for (int r = 1; r < 12; r++)
            eq &= rows[r].m.n_si == rows[0].m.n_si &&
                  rows[r].m.n_downwind == rows[0].m.n_downwind;
        same += eq;
    }
    CHECK(same == 30, "arrivals differ between modes or P_A in %d of 30 units",
          30 - same);
    rwy_engine_free(e);
    rwy_sweep_free(&s);
}

typedef struct collect {
    rwy_sweep_row *rows;
    uint64_t *units;
    size_t n, per;
    size_t stop_after;
    volatile sig_atomic_t *stop;
} collect;

static int collect_emit(void *ctx, uint64_t unit, const rwy_sweep_row *rows)
{
    collect *c = ctx;
    memcpy(c->rows + c->n * c->per, rows, c->per * sizeof *rows);
    c->units[c->n++] = unit;
    if (c->stop && c->n == c->stop_after)
        *c->stop = 1;
    return 0;
}

static void run_exec(const rwy_sweep *s, unsigned threads, uint64_t stride,
                     uint64_t offset, collect *c, volatile sig_atomic_t *stop,
                     int *rc)
{
    c->n = 0;
    rwy_sweep_exec x = { .s = s, .first = 0, .stride = stride, .offset = offset,
                         .threads = threads, .stop = stop, .emit = collect_emit,
                         .ctx = c };
    char err[256];
    *rc = rwy_sweep_execute(&x, err, sizeof err);
}

static void test_execute(void)
{
    rwy_sweep s = small_sweep(40);
    size_t per = s.rows_per_unit, total = s.n_units * per;
    collect a = { .rows = calloc(total, sizeof(rwy_sweep_row)),
                  .units = calloc(s.n_units, sizeof(uint64_t)), .per = per };
    collect b = { .rows = calloc(total, sizeof(rwy_sweep_row)),
                  .units = calloc(s.n_units, sizeof(uint64_t)), .per = per };
    int rc;
    run_exec(&s, 1, 1, 0, &a, NULL, &rc);
    CHECK(rc == 0 && a.n == 40, "one thread: rc %d, %zu units", rc, a.n);
    run_exec(&s, 3, 1, 0, &b, NULL, &rc);
    CHECK(rc == 0 && b.n == 40 && memcmp(a.rows, b.rows, total * sizeof *a.rows) == 0,
          "three threads give other rows");
    bool ordered = true;
    for (size_t i = 0; i < b.n; i++)
        ordered &= b.units[i] == i;
    CHECK(ordered, "units not emitted in order");
    /* two ranks: interleaved subsets that together make the whole */
    for (uint64_t r = 0; r < 2; r++) {
        run_exec(&s, 2, 2, r, &b, NULL, &rc);
        bool ok = rc == 0 && b.n == 20;
        for (size_t i = 0; ok && i < b.n; i++)
            ok = b.units[i] == 2 * i + r &&
                 memcmp(b.rows + i * per, a.rows + b.units[i] * per,
                        per * sizeof *a.rows) == 0;
        CHECK(ok, "rank %llu of 2 differs", (unsigned long long)r);
    }
    /* a stop after 7 units: exactly units 0..k-1 for some k >= 7 */
    volatile sig_atomic_t stop = 0;
    b.stop = &stop;
    b.stop_after = 7;
    run_exec(&s, 3, 1, 0, &b, &stop, &rc);
    bool prefix = rc == 1 && b.n >= 7 && b.n < 40;
    for (size_t i = 0; prefix && i < b.n; i++)
        prefix = b.units[i] == i &&
                 memcmp(b.rows + i * per, a.rows + i * per, per * sizeof *a.rows) == 0;
    CHECK(prefix, "stop: rc %d after %zu units", rc, b.n);
    free(a.rows);
    free(a.units);
    free(b.rows);
    free(b.units);
    rwy_sweep_free(&s);
}

/* ---- analysis ------------------------------------------------------------------ */

static void add(rwy_samples *s, rwy_mode m, double pa, double bsi, double bdw,
                double thr, double imm, double hold)
{
    if (RWY_GROW(s->v, s->n + 1, s->cap) != 0)
        abort();
    s->v[s->n++] = (rwy_sample){ bsi, bdw, m, pa, thr, imm, hold, NAN, NAN, NAN, false };
}

static const rwy_cell *find_cell(const rwy_cells *c, rwy_mode m, double pa,
                                 double si_lo, double dw_lo)
{
    for (size_t i = 0; i < c->n; i++)
        if (c->v[i].mode == m && c->v[i].pa == pa && c->v[i].si_lo == si_lo &&
            c->v[i].dw_lo == dw_lo)
            return &c->v[i];
    return NULL;
}

static void test_binning(void)
{
    rwy_samples s = { .tsep = 64 };
    /* cell voice/1/[10,12)x[20,22): thr 30 and 34, hold 100 and NaN */
    add(&s, RWY_MODE_VOICE, 1, 10, 20, 30, 0.5, 100);
    add(&s, RWY_MODE_VOICE, 1, 11.9, 21.9, 34, NAN, NAN);
    /* on an edge: 12 belongs to [12, 14) */
    add(&s, RWY_MODE_VOICE, 1, 12, 20, 40, 0.25, 50);
    /* another group, listed first in the file but sorted after */
    add(&s, RWY_MODE_DATALINK, 0.5, 10, 20, 31, 0.1, 10);
    add(&s, RWY_MODE_VOICE, 0.5, 10, 20, 29, 0.2, 20);
    /* outside the edges: left out */
    add(&s, RWY_MODE_VOICE, 1, 57, 20, 1, 1, 1);
    double edges[29];   /* 0, 2, ..., 56 */
    for (int i = 0; i < 29; i++)
        edges[i] = 2.0 * i;
    rwy_cells c;
    char err[256];
    CHECK(rwy_analyze_cells(&s, edges, 29, 2, 1, &c, err, sizeof err) == 0, "%s", err);
    CHECK(c.n == 4, "%zu cells, want 4", c.n);
    const rwy_cell *x = find_cell(&c, RWY_MODE_VOICE, 1, 10, 20);
    CHECK(x && x->thr.n == 2 && x->thr.mean == 32, "cell throughput mean");
    if (x) {
        /* sd of {30, 34} = 2 sqrt(2); ci95 = t_{0.975,1} sd / sqrt 2 = 12.7062 * 2 */
        CHECK(fabs(x->thr.sd - 2 * sqrt(2)) < 1e-12, "sd %.15g", x->thr.sd);
        CHECK(fabs(x->thr.ci95 - 12.706204736174707 * 2) < 1e-9, "ci95 %.15g",
              x->thr.ci95);
        CHECK(x->hold.n == 1 && x->hold.mean == 100 && isnan(x->hold.sd),
              "undefined holding must be left out");
        CHECK(fabs(x->si_mean - 10.95) < 1e-12 && fabs(x->dw_mean - 20.95) < 1e-12,
              "mean betas %g %g", x->si_mean, x->dw_mean);
        double th = (rwy_theory_throughput(10, 20, 64) +
                     rwy_theory_throughput(11.9, 21.9, 64)) / 2;
        CHECK(fabs(x->theory - th) < 1e-12, "theory mean %g vs %g", x->theory, th);
    }
    CHECK(find_cell(&c, RWY_MODE_VOICE, 1, 12, 20) != NULL, "edge sample misplaced");
    /* order: voice 1, voice 1, voice 0.5, datalink 0.5 */
    CHECK(c.v[0].mode == RWY_MODE_VOICE && c.v[0].pa == 1 && c.v[2].pa == 0.5 &&
              c.v[3].mode == RWY_MODE_DATALINK, "cell order");
    rwy_cells_free(&c);
    rwy_analyze_cells(&s, edges, 29, 2, 2, &c, err, sizeof err);
    CHECK(c.n == 1, "min-count 2 keeps %zu cells, want 1", c.n);
    rwy_cells_free(&c);

    /* validation: differences 1, -2, 2 -> rms sqrt(3), max 2 */
    rwy_cell cells[3] = { { .theory = 10 }, { .theory = 20 }, { .theory = 30 } };
    cells[0].thr.mean = 11;
    cells[1].thr.mean = 18;
    cells[2].thr.mean = 32;
    rwy_cells vc = { .v = cells, .n = 3 };
    double rms, max;
    rwy_analyze_validation(&vc, &rms, &max);
    CHECK(fabs(rms - sqrt(3)) < 1e-12 && max == 2, "validation rms %g max %g", rms, max);
    free(s.v);
}

/* The capacity-delay curve: samples within the mix band, by demand. */
static void test_capacity_delay(void)
{
    rwy_samples s = { .tsep = 64 };
    /* share 0.3 at demand 10 and 11 (one bin of 4 /h: [8, 12)), 0.32 at
     * 30 ([28, 32)), 0.5 outside the band */
    add(&s, RWY_MODE_VOICE, 1, 7, 3, 10, 0.5, 100);
    add(&s, RWY_MODE_VOICE, 1, 7.7, 3.3, 11, 0.5, 200);
    add(&s, RWY_MODE_VOICE, 1, 20.4, 9.6, 28, 0.2, 900);
    add(&s, RWY_MODE_VOICE, 1, 15, 15, 29, 0.2, 5000);
    add(&s, RWY_MODE_DATALINK, 0.5, 14, 6, 19, NAN, NAN);
    rwy_cells c;
    char err[256];
    CHECK(rwy_analyze_capacity_delay(&s, 0.3, 0.05, 4, 1, &c, err, sizeof err) == 0, "%s", err);
    CHECK(c.n == 3, "%zu points, want 3", c.n);
    if (c.n == 3) {
        const rwy_cell *a = &c.v[0], *b = &c.v[1], *d = &c.v[2];
        CHECK(a->mode == RWY_MODE_VOICE && a->si_lo == 8 && a->si_hi == 12 &&
                  fabs(a->si_mean - 10.5) < 1e-12 && a->thr.n == 2 && a->thr.mean == 10.5 &&
                  a->hold.mean == 150 && fabs(a->dw_mean - 0.3) < 1e-12 &&
                  a->dw_lo == 0.25 && a->dw_hi == 0.35,
              "bin [8, 12): demand %g thr %g hold %g share %g", a->si_mean, a->thr.mean,
              a->hold.mean, a->dw_mean);
        CHECK(b->si_lo == 28 && b->thr.mean == 28 && b->hold.mean == 900 &&
                  fabs(b->dw_mean - 0.32) < 1e-12 &&
                  fabs(b->theory - rwy_theory_throughput(20.4, 9.6, 64)) < 1e-9,
              "bin [28, 32) without the 0.5 share: thr %g hold %g", b->thr.mean, b->hold.mean);
        CHECK(d->mode == RWY_MODE_DATALINK && d->pa == 0.5 && d->si_lo == 20 &&
                  d->hold.n == 0, "datalink after voice, undefined holding left out");
    }
    rwy_cells_free(&c);
    CHECK(rwy_analyze_capacity_delay(&s, 0.3, 0.05, 4, 2, &c, err, sizeof err) == 0 && c.n == 1,
          "min count 2 keeps the one bin of two");
    rwy_cells_free(&c);
    CHECK(rwy_analyze_capacity_delay(&s, 0.9, 0.01, 4, 1, &c, err, sizeof err) == 0 && c.n == 0,
          "no sample in the band: no points");
    CHECK(rwy_analyze_capacity_delay(&s, 1.5, 0.05, 4, 1, &c, err, sizeof err) == RWY_EINVAL,
          "a mix beyond 1 refused");
    s.counts = true;
    CHECK(rwy_analyze_capacity_delay(&s, 0.3, 0.05, 4, 1, &c, err, sizeof err) == RWY_EINPUT,
          "counts data refused");
    free(s.v);
}

static void test_fits(void)
{
    double x[20], y[20];
    for (int i = 0; i < 20; i++) {
        x[i] = 2.0 * i + 1;
        y[i] = 30 * exp(0.08 * x[i]);
    }
    rwy_fit f;
    CHECK(rwy_fit_exponential(x, y, 20, &f) == 0, "fit");
    CHECK(fabs(f.a - 30) < 1e-8 * 30 && fabs(f.rate - 0.08) < 1e-10 &&
              fabs(f.r2 - 1) < 1e-12 && strcmp(f.method, "nonlinear") == 0,
          "exact: a %.12g rate %.12g r2 %.15g (%s)", f.a, f.rate, f.r2, f.method);
    /* additive noise of sd 2 s (what least squares assumes); seed 5 */
    gsl_rng *r = rwy_rng_new();
    gsl_rng_set(r, 5);
    double xn[200], yn[200];
    for (int i = 0; i < 200; i++) {
        xn[i] = 0.25 * i;
        yn[i] = 12 * exp(0.1 * xn[i]) + gsl_ran_gaussian(r, 2);
    }
    int fit_rc = rwy_fit_exponential(xn, yn, 200, &f);
    CHECK(fit_rc == 0 && fabs(f.rate / 0.1 - 1) < 0.02 &&
              fabs(f.a / 12 - 1) < 0.05 && f.r2 > 0.95 && f.r2 < 1,
          "noisy: a %g rate %g r2 %g", f.a, f.rate, f.r2);
    /* the nonlinear fit is least squares in seconds: its residual sum is
     * no larger than the log-linear start's */
    double c0 = 0, c1 = 0;
    {
        double lx[200];
        for (int i = 0; i < 200; i++)
            lx[i] = log(yn[i]);
        double cov00, cov01, cov11, ss;
        gsl_fit_linear(xn, 1, lx, 1, 200, &c0, &c1, &cov00, &cov01, &cov11, &ss);
    }
    double ss_nl = 0, ss_ll = 0;
    for (int i = 0; i < 200; i++) {
        ss_nl += pow(yn[i] - f.a * exp(f.rate * xn[i]), 2);
        ss_ll += pow(yn[i] - exp(c0) * exp(c1 * xn[i]), 2);
    }
    CHECK(ss_nl <= ss_ll * (1 + 1e-12), "nonlinear fit worse than its start");
    /* the rate's standard error against the rates' spread over 400 data
     * sets of that law (20 points each, noise sd 2 s; seed 5): the mean
     * reported error within 15% of the sample sd (the sd's own sampling
     * error is about 3.5%) */
    {
        enum { SETS = 400, PTS = 20 };
        double rates[SETS], se_sum = 0, xs[PTS], ys[PTS];
        for (int s2 = 0; s2 < SETS; s2++) {
            for (int i = 0; i < PTS; i++) {
                xs[i] = 2.5 * i;
                ys[i] = 12 * exp(0.1 * xs[i]) + gsl_ran_gaussian(r, 2);
            }
            rwy_fit g;
            rwy_fit_exponential(xs, ys, PTS, &g);
            rates[s2] = g.rate;
            se_sum += g.rate_se;
        }
        double sd = sqrt(tl_var(rates, SETS)), se = se_sum / SETS;
        CHECK(fabs(se / sd - 1) < 0.15, "rate_se: mean %.3g vs the rates' sd %.3g", se, sd);
    }
    /* two points: exact; one point or non-positive values: no fit */
    double x2[2] = { 1, 3 }, y2[2] = { 2, 8 };
    CHECK(rwy_fit_exponential(x2, y2, 2, &f) == 0 && fabs(f.rate - log(2)) < 1e-12 &&
              fabs(f.a - 1) < 1e-12 && strcmp(f.method, "log-linear") == 0,
          "two points: a %g rate %g", f.a, f.rate);
    CHECK(isnan(f.rate_se), "two points: no standard error (%g)", f.rate_se);
    double y0[2] = { 0, -1 };
    CHECK(rwy_fit_exponential(x2, y0, 2, &f) == RWY_EFAIL, "fit without positive values");
    CHECK(rwy_fit_exponential(x2, y2, 1, &f) == RWY_EFAIL, "fit of one point");
    gsl_rng_free(r);

    /* the slope table: two bands with known laws, one sample per cell, and
     * a third of RWY_FIT_MIN_POINTS - 1 cells, which is not fitted */
    rwy_samples s = { .tsep = 64 };
    for (int i = 0; i < 25; i++) {
        double bdw = 2.0 * i + 1;
        add(&s, RWY_MODE_DATALINK, 0.8, 5, bdw, 20, 0.5, 3 * exp(0.1 * bdw));
        add(&s, RWY_MODE_DATALINK, 0.8, 15, bdw, 20, 0.5, 40 * exp(0.05 * bdw));
        if (i < RWY_FIT_MIN_POINTS - 1)
            add(&s, RWY_MODE_DATALINK, 0.8, 25, bdw, 20, 0.5, 9 * exp(0.2 * bdw));
    }
    double bands[] = { 0, 10, 20, 30 };
    rwy_cells c;
    rwy_slopes sl;
    char err[256];
    rwy_analyze_cells(&s, bands, 4, 2, 1, &c, err, sizeof err);
    int src = rwy_analyze_slopes(&c, &sl, err, sizeof err);
    CHECK(src == 0 && sl.n == 2,
          "slopes: %zu (the band of %d cells left out)", sl.n, RWY_FIT_MIN_POINTS - 1);
    if (sl.n == 2) {
        CHECK(sl.v[0].si_lo == 0 && fabs(sl.v[0].fit.rate - 0.1) < 1e-9 &&
                  fabs(sl.v[0].fit.a - 3) < 1e-7 && sl.v[0].fit.points == 25,
              "band 0-10: a %g rate %g", sl.v[0].fit.a, sl.v[0].fit.rate);
        CHECK(sl.v[1].si_lo == 10 && fabs(sl.v[1].fit.rate - 0.05) < 1e-9 &&
                  fabs(sl.v[1].fit.a - 40) < 1e-6,
              "band 10-20: a %g rate %g", sl.v[1].fit.a, sl.v[1].fit.rate);
    }
    rwy_slopes_free(&sl);
    rwy_cells_free(&c);
    free(s.v);
}

/* ---- the reader ----------------------------------------------------------------- */

static void expect_read_error(const char *text, const char *want)
{
    rwy_samples s = { .tsep = 64 };
    char err[512] = "";
    const char *p = tl_write_tmp("samples.csv", text);
    CHECK(rwy_samples_read(&s, p, err, sizeof err) == RWY_EINPUT && strstr(err, want) &&
              s.n == 0, "reading should fail with '%s', got '%s'", want, err);
    rwy_samples_free(&s);
    unlink(p);
}

static void test_reader(void)
{
    const char *good =
        "# rwycap 0.1.0 sweep\n"
        "# params: tsep=70 tbase=60 ideal=true\n"
        "sample,rep,beta_si,beta_dw,mode,pa,throughput,immediate_fraction,mean_hold_s\n"
        "0,0,10,20,voice,1,30,0.5,12.5\n"
        "0,0,10,20,datalink,0.9,31,,\n";
    rwy_samples s = { .tsep = 64 };
    char err[512];
    const char *p = tl_write_tmp("samples.csv", good);
    CHECK(rwy_samples_read(&s, p, err, sizeof err) == 0, "%s", err);
    CHECK(s.n == 2 && s.tsep == 70 && s.ideal && s.v[0].hold == 12.5 &&
              s.v[1].mode == RWY_MODE_DATALINK && s.v[1].pa == 0.9 &&
              isnan(s.v[1].hold) && isnan(s.v[1].immediate),
          "good file read wrongly");
    rwy_samples_free(&s);
    unlink(p);
    expect_read_error("", "no header line");
    expect_read_error("beta_si,beta_dw,mode,pa,throughput,mean_hold_s\n",
                      ":1: no column 'immediate_fraction'");
    expect_read_error("beta_si,beta_dw,mode,pa,throughput,immediate_fraction,"
                      "mean_hold_s\n1,2,voice,1,3,0.5\n", ":2: 6 fields, the header has 7");
    expect_read_error("beta_si,beta_dw,mode,pa,throughput,immediate_fraction,"
                      "mean_hold_s\n1,2,voice,1.5,3,0.5,1\n", ":2: column 'pa': '1.5'");
    expect_read_error("beta_si,beta_dw,mode,pa,throughput,immediate_fraction,"
                      "mean_hold_s\n# c\n1,x,voice,1,3,0.5,1\n", ":3: column 'beta_dw': 'x'");
    expect_read_error("beta_si,beta_dw,mode,pa,throughput,immediate_fraction,"
                      "mean_hold_s\n1,2,radio,1,3,0.5,1\n", "'radio' is not voice");
    expect_read_error("beta_si,beta_dw,mode,pa,throughput,immediate_fraction,"
                      "mean_hold_s\n1,2,voice,1,,0.5,1\n", "column 'throughput'");
    CHECK(rwy_samples_read(&s, "/nonexistent/x.csv", err, sizeof err) == RWY_EINPUT &&
              strstr(err, "No such file"), "missing file: '%s'", err);
}

/* ---- the writers' pieces ------------------------------------------------------- */

/* What rwy_csv_num writes for x, in buf. */
static const char *num_text(double x, int digits, char *buf, size_t n)
{
    FILE *f = fmemopen(buf, n, "w");
    if (!f)
        return "(fmemopen failed)";
    rwy_csv_num(f, x, digits);
    fclose(f);
    return buf;
}

static void test_writers(void)
{
    static const struct { double x; int digits; const char *want; } cases[] = {
        { 0.1, 0, "0.1" },        { 1.0 / 3, 0, "0.3333333333333333" },
        { 1e300, 0, "1e+300" },   { NAN, 0, "" },
        { INFINITY, 0, "" },      { -INFINITY, 0, "" },
        { 1.0 / 3, 6, "0.333333" }, { 1.0 / 3, 10, "0.3333333333" },
        { 12.5, 10, "12.5" },     { NAN, 10, "" },
        { INFINITY, 10, "inf" },  { -INFINITY, 6, "-inf" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char buf[64] = "";
        const char *got = num_text(cases[i].x, cases[i].digits, buf, sizeof buf);
        CHECK(strcmp(got, cases[i].want) == 0, "rwy_csv_num(%g, %d): '%s', want '%s'",
              cases[i].x, cases[i].digits, got, cases[i].want);
    }
    /* growth: at least 16, then doubling; need beyond that taken as it is */
    int *v = NULL;
    size_t cap = 0;
    CHECK(RWY_GROW(v, 1, cap) == 0 && v && cap == 16, "first growth: cap %zu", cap);
    int *was = v;
    CHECK(RWY_GROW(v, 16, cap) == 0 && v == was && cap == 16, "no growth needed");
    CHECK(RWY_GROW(v, 17, cap) == 0 && cap == 32, "doubling: cap %zu", cap);
    CHECK(RWY_GROW(v, 100, cap) == 0 && cap == 100, "to need: cap %zu", cap);
    v[99] = 7;
    was = v;
    CHECK(RWY_GROW(v, SIZE_MAX / 2, cap) == RWY_ENOMEM && v == was && cap == 100 &&
              v[99] == 7, "overflow refused, array kept");
    free(v);
}

int main(void)
{
    rwy_lib_init();
    test_writers();
    test_loguniform();
    test_grid();
    test_crn();
    test_execute();
    test_binning();
    test_capacity_delay();
    test_fits();
    test_reader();
    return tl_done();
}
