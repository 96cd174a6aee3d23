/* bench.c: `make bench`, speed figures (not a test).
 *
 * 1. The engines, single thread: for each operating point and engine,
 *    one-hour replications back to back on one engine (reset between them)
 *    until at least 0.5 s has passed; simulated hours per second,
 *    nanoseconds per aircraft (straight-in slots and downwind entries) and
 *    the event engine's speed-up over the stepped oracle.
 * 2. Cost per simulated hour against the horizon (1 to 1000 h), both
 *    engines: it must stay flat (within 20%).
 * 2b. The draw floor: the whole `rwycap run --threads 1 --reps 100000
 *    --format json` at the defaults against the random draws an hour of it
 *    needs (its exponential inter-arrivals and Gamma pilot delays, counted
 *    from the engine's records) made with GSL's MT19937 and GSL's samplers:
 *    the ratio must be at most 3.  And the same command at voice P_A 0.5
 *    against P_A 1: at most 3.  Medians of 5.
 * 3. The paper-size sweep, 2 modes x 6 P_A x 20,000 samples (240,000
 *    simulated hours), rows formatted as the CSV writer does (to
 *    /dev/null), on 1 thread and on every online processor.
 * 4. The Auto-ATC planner: one downwind U-turn onto final (J = 0) to the
 *    first path, to the last pass and to the lattice optimum; planning the
 *    40 synthetic flights against a trained model; one training epoch;
 *    one augmented scenario of the case study (atc sweep) at 8 + 8,
 *    16 + 16 and 24 + 24 aircraft in an hour, P_A 1: ms a flight; and
 *    the planner's expansions a second and microseconds an expansion on
 *    the 8 + 8 scenario, with its caches (fleet.h) and without, and the
 *    speed-up.
 * 5. The live view's frames (rwycap tui headless, 120x40, 2000 frames of
 *    30 simulated seconds each, busy traffic): ms a frame with the
 *    estimate's background replications running as they come
 *    (--estimate-per-frame 0, as on a terminal) and without them
 *    (--no-estimate), the median of 5 runs each; the estimate must not
 *    slow the frames (the bound: within 10%).
 */
#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdio.h>
#include <time.h>

#include <stdlib.h>

#include "../src/atc/augment.h"
#include "../src/atc/demo.h"
#include "../src/atc/fleet.h"
#include "../src/atc/irl.h"
#include "../src/atc/plan.h"
#include "../src/engine.h"
#include "../src/replicate.h"
#include "../src/rng.h"
#include "../src/sweep.h"
#include "../src/sweep_csv.h"

typedef struct point {
    const char *name;
    double lambda_si, lambda_dw;
} point;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct figure {
    double hours_per_s, ns_per_aircraft;
    unsigned long reps;
} figure;

static int measure(const rwy_params *p, rwy_engine_kind k, figure *f)
{
    char err[200];
    rwy_engine *e = rwy_engine_new(p, k, 1, 0, err, sizeof err);
    if (!e) {
        fprintf(stderr, "bench: %s\n", err);
        return -1;
    }
    unsigned long reps = 0, aircraft = 0;
    double t0 = now_s(), t = t0;
    while (t - t0 < 0.5 || reps < 3) {
        if (rwy_engine_reset(e, 1, reps) != RWY_OK ||
            rwy_engine_advance(e, p->horizon) != RWY_OK) {
            fprintf(stderr, "bench: engine failed\n");
            rwy_engine_free(e);
            return -1;
        }
        rwy_metrics m;
        rwy_engine_metrics(e, 0, p->horizon, &m);
        aircraft += m.n_si + m.n_downwind;
        reps++;
        t = now_s();
    }
    rwy_engine_free(e);
    f->reps = reps;
    f->hours_per_s = (double)reps * p->horizon / 3600.0 / (t - t0);
    f->ns_per_aircraft = (t - t0) * 1e9 / (double)aircraft;
    return 0;
}

/* Microseconds per simulated hour at one horizon. */
static double cost_per_hour(double hours, rwy_engine_kind k)
{
    rwy_params p;
    rwy_params_default(&p);
    p.pa = 0.8;
    /* a stable point: at the default Lambda_DW 15 and P_A 0.8 the queue
     * grows without bound, so an hour late in a long run holds more
     * waiting aircraft, and more work, than an early one */
    p.lambda_dw = 5;
    p.horizon = hours * 3600;
    rwy_engine *e = rwy_engine_new(&p, k, 1, 0, NULL, 0);
    double t0 = now_s(), t = t0, simulated = 0;
    for (uint64_t r = 0; t - t0 < 1.0; r++) {
        rwy_engine_reset(e, 1, r);
        rwy_engine_advance(e, p.horizon);
        simulated += hours;
        t = now_s();
    }
    rwy_engine_free(e);
    return (t - t0) * 1e6 / simulated;
}

/* Seconds of one command's run. */
static double run_seconds(const char *cmd)
{
    double t0 = now_s();
    if (system(cmd) != 0)
        return NAN;
    return now_s() - t0;
}

static int dcmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median of n runs of a command. */
static double median_seconds(const char *cmd, int n)
{
    double t[9];
    n = n > 9 ? 9 : n;
    for (int i = 0; i < n; i++)
        t[i] = run_seconds(cmd);
    qsort(t, (size_t)n, sizeof t[0], dcmp);
    return t[n / 2];
}

/* The draws an hour of the defaults makes: exponential inter-arrivals
 * (every arrival drawn, the one past the cap included) and Gamma pilot
 * delays (one per clearance attempt), over 20,000 replications. */
static void draws_per_hour(double *n_exp, double *n_gamma)
{
    rwy_params p;
    rwy_params_default(&p);
    rwy_engine *e = rwy_engine_new(&p, RWY_ENGINE_EVENT, 1, 0, NULL, 0);
    double ex = 0, ga = 0;
    const int reps = 20000;
    for (int r = 0; r < reps; r++) {
        rwy_engine_reset(e, 1, (uint64_t)r);
        rwy_engine_advance(e, p.horizon);
        ex += (double)(rwy_engine_count(e, RWY_SI) + rwy_engine_count(e, RWY_DW) + 2);
        for (size_t i = 0; i < rwy_engine_count(e, RWY_DW); i++)
            ga += rwy_engine_aircraft(e, RWY_DW, i)->attempts;
    }
    rwy_engine_free(e);
    *n_exp = ex / reps;
    *n_gamma = ga / reps;
}

/* Microseconds for those draws with GSL's MT19937 (seeded once) and GSL's
 * exponential and Gamma samplers: the floor. */
static double floor_us(double n_exp, double n_gamma, const rwy_params *p)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    const int hours = 200000;
    long ne = lround(n_exp * hours), ng = lround(n_gamma * hours);
    volatile double sink = 0;
    double t0 = now_s();
    double s = 0;
    for (long i = 0; i < ne; i++)
        s += gsl_ran_exponential(r, 60);
    for (long i = 0; i < ng; i++)
        s += gsl_ran_gamma(r, p->pilot_shape, p->pilot_mean / p->pilot_shape);
    double t = now_s() - t0;
    sink = s;
    (void)sink;
    gsl_rng_free(r);
    return t * 1e6 / hours;
}

static void bench_floor(void)
{
    enum { REPS = 100000, RUNS = 5 };
    rwy_params p;
    rwy_params_default(&p);
    double ne, ng;
    draws_per_hour(&ne, &ng);
    double fl = floor_us(ne, ng, &p);
    char cmd[256];
    snprintf(cmd, sizeof cmd, "./rwycap run --threads 1 --reps %d --format json > /dev/null",
             REPS);
    double t1 = median_seconds(cmd, RUNS);
    snprintf(cmd, sizeof cmd,
             "./rwycap run --threads 1 --reps %d --pa 0.5 --format json > /dev/null", REPS);
    double t5 = median_seconds(cmd, RUNS);
    double per = t1 * 1e6 / REPS;
    printf("\nthe draw floor (defaults: busy point, voice, P_A 1, event engine, one-hour "
           "replications)\n");
    printf("  an hour draws %.1f exponentials and %.1f Gamma pilot delays: %.2f us with "
           "GSL's MT19937\n", ne, ng, fl);
    printf("  rwycap run --threads 1 --reps %d --format json: %.3f s, %.2f us a "
           "replication\n", REPS, t1, per);
    printf("  against the floor: %.2fx (target at most 3)%s\n", per / fl,
           per / fl <= 3 ? "" : "  ABOVE 3");
    printf("  the same at voice P_A 0.5: %.3f s, %.2fx the P_A 1 run (target at most 3)%s\n",
           t5, t5 / t1, t5 / t1 <= 3 ? "" : "  ABOVE 3");
}

typedef struct sink {
    FILE *f;
    const rwy_sweep *s;
} sink;

static int to_sink(void *ctx, uint64_t unit, const rwy_sweep_row *rows)
{
    sink *k = ctx;
    for (size_t r = 0; r < k->s->rows_per_unit; r++)
        rwy_sweep_row_write(k->f, k->s, &rows[r]);
    return 0;
}

static double paper_sweep(unsigned threads, const rwy_sweep *s)
{
    sink k = { fopen("/dev/null", "w"), s };
    rwy_sweep_exec x = { .s = s, .threads = threads, .emit = to_sink, .ctx = &k };
    double t0 = now_s();
    char err[200];
    if (rwy_sweep_execute(&x, err, sizeof err) != 0)
        fprintf(stderr, "bench: %s\n", err);
    double t = now_s() - t0;
    fclose(k.f);
    return t;
}

static void bench_sweeps(void)
{
    printf("\ncost per simulated hour against the horizon (Lambda 60 + 5 /h, voice, "
           "P_A 0.8, a stable point; target: flat within 20%%)\n");
    static const double hours[] = { 1, 10, 100, 1000 };
    for (int k = 0; k < 2; k++) {
        rwy_engine_kind kind = k ? RWY_ENGINE_STEP : RWY_ENGINE_EVENT;
        double c[4], lo = INFINITY, hi = 0;
        for (size_t i = 0; i < 4; i++) {
            c[i] = cost_per_hour(hours[i], kind);
            lo = fmin(lo, c[i]);
            hi = fmax(hi, c[i]);
            printf("  %-5s horizon %5.0f h: %8.1f us per simulated hour (%.2fx the 1-h cost)\n",
                   rwy_engine_kind_name(kind), hours[i], c[i], c[i] / c[0]);
        }
        printf("  %-5s spread (max / min over the horizons): %.2f%s\n",
               rwy_engine_kind_name(kind), hi / lo, hi / lo <= 1.2 ? "" : "  ABOVE 1.20");
    }
    rwy_design d;
    rwy_design_default(&d);
    rwy_params p;
    rwy_params_default(&p);
    rwy_sweep s;
    char err[200];
    if (rwy_sweep_init(&s, &d, &p, RWY_ENGINE_EVENT, 1, err, sizeof err) != 0) {
        fprintf(stderr, "bench: %s\n", err);
        return;
    }
    double sim_h = (double)(s.n_units * s.rows_per_unit) * p.horizon / 3600;
    unsigned n = rwy_online_cpus();
    printf("\npaper-size sweep: 2 modes x 6 P_A x 20000 samples = %.0f "
           "simulated hours, CSV rows to /dev/null\n", sim_h);
    double t1 = paper_sweep(1, &s);
    printf("  1 thread:  %6.2f s wall, %8.0f simulated hours/s\n", t1, sim_h / t1);
    if (n > 1) {
        double tn = paper_sweep(n, &s);
        printf("  %u threads: %6.2f s wall, %8.0f simulated hours/s, speed-up %.2fx\n",
               n, tn, sim_h / tn, t1 / tn);
    }
    rwy_sweep_free(&s);
}

/* The planner's speed on a fixed workload, the 8 + 8 scenario (seed 1):
 * with fleet.h's caches but every search run (no plan kept), and without
 * any (the code path before them; the same plans): expansions a second
 * and microseconds an expansion.  Then with all of them, kept plans too:
 * the scenario's time, and the searches that a kept plan stood for. */
static int bench_expansions(const atc_lattice *L, const atc_model *m, const atc_track *si,
                            const atc_track *dw)
{
    static const char *what[3] = { "with the caches, every search run", "without the caches",
                                   "with every cache, plans kept" };
    static const unsigned use[3] = { ATC_CACHE_ALL & ~ATC_CACHE_PLANS, 0, ATC_CACHE_ALL };
    double us[3], sec[3];
    size_t exps[3];
    for (int k = 0; k < 3; k++) {
        atc_aug_opts a;
        atc_aug_default(&a);
        a.n_si = a.n_dw = 8;
        atc_fleet_cache cache;
        if (atc_fleet_cache_init(&cache, m, use[k]) != 0)
            return -1;
        atc_aug_result r;
        char err[256];
        double t0 = now_s();
        int rc = atc_aug_run_cached(&cache, L, m, si, dw, &a, 1, 0, &r, err, sizeof err);
        sec[k] = now_s() - t0;
        if (rc != 0) {
            atc_fleet_cache_free(&cache);
            return -1;
        }
        exps[k] = 0;
        for (size_t i = 0; i < r.n; i++)
            exps[k] += r.flight[i].expansions;
        us[k] = 1e6 * sec[k] / (double)(exps[k] ? exps[k] : 1);
        if (k < 2)
            printf("  planner, 8 + 8 scenario %s: %zu expansions, %.0f a second, "
                   "%.2f us an expansion\n", what[k], exps[k], 1e6 / us[k], us[k]);
        else
            printf("  planner, 8 + 8 scenario %s: %.2f s (%zu searches run, %zu plans kept "
                   "instead of one)\n", what[k], sec[k], cache.searches, cache.reused);
        atc_fleet_cache_free(&cache);
        atc_aug_free(&r);
    }
    printf("  planner speed-up of the caches: %.2fx an expansion, %.2fx the scenario with "
           "plans kept (the same %s)\n", us[1] / us[0], sec[1] / sec[2],
           exps[0] == exps[1] && exps[1] == exps[2] ? "expansions"
                                                    : "scenario, but NOT the same expansions");
    return 0;
}

static int bench_atc(void)
{
    atc_lattice *L = malloc(sizeof *L);
    if (!L)
        return -1;
    atc_lattice_init(L);
    printf("\nAuto-ATC planner (lattice %d headings, %d primitives)\n", ATC_PSI_BINS,
           ATC_NPRIM);
    atc_point s = { .t = 0, .x = 8, .y = -14, .z = 0.9, .psi = M_PI / 2 };
    atc_point g = { .x = 0, .y = 6, .z = 0.3, .psi = -M_PI / 2 };
    static const size_t bounds[] = { 1000, 20000, 1000000 };
    for (size_t i = 0; i < sizeof bounds / sizeof bounds[0]; i++) {
        atc_plan_opts o;
        atc_plan_default(&o);
        o.time_budget_s = 0;
        o.max_expansions = bounds[i];
        atc_plan p;
        double t0 = now_s();
        int rc = atc_plan_find(L, &s, &g, &o, NULL, &p);
        double dt = now_s() - t0;
        printf("  U-turn, bound %7zu: %s cost %.3f km, last pass eps %.3f%s, %zu expansions, "
               "%zu states, %.1f ms (%.2f us an expansion)\n",
               bounds[i], rc == RWY_OK ? "found" : "none", p.cost, p.eps,
               p.optimal ? " (optimal)" : "", p.expansions, p.states, 1e3 * dt,
               1e6 * dt / (double)(p.expansions ? p.expansions : 1));
        atc_plan_free(&p);
    }
    atc_demo_opts d;
    atc_demo_default(&d);
    atc_tracks demos;
    if (atc_demo_generate(&d, &demos, NULL) != 0)
        return -1;
    atc_train_opts t;
    atc_train_default(&t);
    t.epochs = 1;
    atc_model m;
    atc_model_init(&m);
    char err[256];
    double t0 = now_s();
    if (atc_train(&m, &demos, &t, NULL, NULL, err, sizeof err) != 0)
        return -1;
    double train_s = now_s() - t0;
    size_t found = 0, exps = 0;
    atc_fleet_cache cache;
    if (atc_fleet_cache_init(&cache, &m, ATC_CACHE_ALL) != 0)
        return -1;
    t0 = now_s();
    for (size_t i = 0; i < demos.n; i++) {
        atc_track ex, out;
        atc_plan info;
        if (atc_track_densify(&demos.v[i], 1, &ex) != 0)
            return -1;
        found += atc_fleet_fly(&cache, L, &m, &ex, NULL, 0, &t.plan, 0, 1, &out, &info) == RWY_OK;
        exps += info.expansions;
        free(ex.p);
        free(out.p);
    }
    double plan_s = now_s() - t0;
    atc_fleet_cache_free(&cache);
    printf("  %zu synthetic flights against the trained model: %zu found, %.1f ms a "
           "flight, %.0f expansions a flight\n",
           demos.n, found, 1e3 * plan_s / (double)demos.n, (double)exps / (double)demos.n);
    printf("  training, one epoch over %zu flights: %.2f s\n", demos.n, train_s);
    /* the case study: costlier per flight as the others crowd in */
    const atc_track *si = NULL, *dw = NULL;
    for (size_t i = 0; i < demos.n; i++) {
        if (!si && demos.v[i].stream == ATC_SI)
            si = &demos.v[i];
        if (!dw && demos.v[i].stream == ATC_DW)
            dw = &demos.v[i];
    }
    for (size_t n = 8; n <= 24; n += 8) {
        atc_aug_opts a;
        atc_aug_default(&a);
        a.n_si = a.n_dw = n;
        atc_aug_result r;
        t0 = now_s();
        if (atc_aug_run(L, &m, si, dw, &a, 1, 0, &r, err, sizeof err) != 0)
            return -1;
        double s_ = now_s() - t0;
        printf("  augmented scenario, %zu + %zu aircraft in an hour: %.2f s, %.1f ms a "
               "flight, %zu landed\n", n, n, s_, 1e3 * s_ / (double)(2 * n),
               r.landed_si + r.landed_dw);
        atc_aug_free(&r);
    }
    if (bench_expansions(L, &m, si, dw) != 0)
        return -1;
    atc_model_free(&m);
    atc_tracks_free(&demos);
    free(L);
    return 0;
}

static void bench_tui(void)
{
    enum { FRAMES = 2000, RUNS = 5 };
    printf("\nthe live view, headless 120x40, %d frames of 30 simulated s (busy traffic)\n",
           FRAMES);
    const char *modes[2] = { "", " --no-estimate" };
    double med[2];
    for (int m = 0; m < 2; m++) {
        double t[RUNS];
        char cmd[256];
        snprintf(cmd, sizeof cmd, "LC_ALL=C ./rwycap tui --size 120x40 --frames %d --speed 600 "
                 "--lambda-dw 30 --estimate-per-frame 0%s", FRAMES, modes[m]);
        for (int r = 0; r < RUNS; r++)
            t[r] = run_seconds(cmd);
        qsort(t, RUNS, sizeof t[0], dcmp);
        med[m] = t[RUNS / 2];
        printf("  %-24s %7.3f ms a frame (median of %d: %.2f s)\n",
               m ? "without the estimate" : "with the estimate", 1e3 * med[m] / FRAMES, RUNS,
               med[m]);
    }
    printf("  with / without: %.3f (bound 1.10)\n", med[0] / med[1]);
}

int main(void)
{
    rwy_lib_init();
    static const point pts[] = {
        { "light", 10, 5 },        /* beta 9.8 + 5.0 /h */
        { "busy", 60, 15 },        /* beta 29.0 + 11.8 /h, the defaults */
        { "saturated", 60, 3000 }, /* beta 29.0 + 55.2 /h > beta_max 44.3 */
    };
    static const struct { rwy_mode mode; double pa; } links[] = {
        { RWY_MODE_VOICE, 0.9 }, { RWY_MODE_VOICE, 0.5 }, { RWY_MODE_DATALINK, 0.9 },
    };
    printf("rwycap bench: one-hour replications, single thread\n\n");
    printf("%-10s %-8s %4s  %14s %14s  %14s %14s  %8s\n", "point", "mode", "P_A",
           "step sim-h/s", "step ns/ac", "event sim-h/s", "event ns/ac",
           "speed-up");
    for (size_t l = 0; l < sizeof links / sizeof links[0]; l++)
        for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
            rwy_params p;
            rwy_params_default(&p);
            p.lambda_si = pts[i].lambda_si;
            p.lambda_dw = pts[i].lambda_dw;
            p.mode = links[l].mode;
            p.pa = links[l].pa;
            figure s, e;
            if (measure(&p, RWY_ENGINE_STEP, &s) != 0 ||
                measure(&p, RWY_ENGINE_EVENT, &e) != 0)
                return 1;
            printf("%-10s %-8s %4.1f  %14.0f %14.0f  %14.0f %14.0f  %7.1fx\n",
                   pts[i].name, rwy_mode_name(p.mode), p.pa, s.hours_per_s,
                   s.ns_per_aircraft, e.hours_per_s, e.ns_per_aircraft,
                   e.hours_per_s / s.hours_per_s);
            fflush(stdout);
        }
    bench_floor();
    bench_sweeps();
    int rc = bench_atc() == 0 ? 0 : 1;
    bench_tui();
    return rc;
}
