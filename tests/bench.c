/* bench.c: `make bench`, the engines' speed (figures, not a test).
 *
 * Single thread.  For each operating point and engine, one-hour
 * replications run back to back on one engine (reset between them) until
 * at least 0.5 s of wall time has passed; the figures are simulated hours
 * per second of wall time, nanoseconds per aircraft (straight-in slots and
 * downwind entries within the hour) and the event engine's speed-up over
 * the stepped oracle.
 */
#include <stdio.h>
#include <time.h>

#include "../src/engine.h"
#include "../src/rng.h"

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
    return 0;
}
