/* demo.c: synthetic human vectoring. */
#include "demo.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../rng.h"

#define GLIDE 0.0524      /* tan 3 degrees */
#define DW_X 8.0          /* downwind leg east of final [km] */
#define TURN_R 4.0        /* the planner's slowest turn */
#define DW_Y0 (-14.0)     /* downwind entry */
#define SI_Y0 22.0        /* straight-in entry */
#define DW_Z 0.9          /* downwind altitude [km] */

void atc_demo_default(atc_demo_opts *o)
{
    *o = (atc_demo_opts){ .flights = 40, .seed = 1, .gap_s = 90, .mean_gap_s = 150,
                          .sep_s = 75, .dt = 10, .noise_km = 0.04,
                          .turn_km = NAN };
}

/* The nominal path of a flight as a function of distance flown s [km]. */
typedef struct flight {
    atc_stream stream;
    double t0, v, y_turn;
} flight;

static double path_length(const flight *f)
{
    if (f->stream == ATC_SI)
        return SI_Y0;
    return (f->y_turn - DW_Y0) + M_PI * TURN_R + f->y_turn;
}

static void path_at(const flight *f, double s, double *x, double *y, double *z)
{
    if (f->stream == ATC_SI) {
        *x = 0;
        *y = SI_Y0 - s;
        *z = GLIDE * *y;
        return;
    }
    double leg = f->y_turn - DW_Y0, arc = M_PI * TURN_R;
    double z_join = fmin(DW_Z, GLIDE * f->y_turn);
    if (s <= leg) {
        *x = DW_X;
        *y = DW_Y0 + s;
        *z = DW_Z;
    } else if (s <= leg + arc) {
        double th = (s - leg) / TURN_R;   /* counter-clockwise from east */
        *x = DW_X - TURN_R + TURN_R * cos(th);
        *y = f->y_turn + TURN_R * sin(th);
        *z = DW_Z + (z_join - DW_Z) * th / M_PI;
    } else {
        *x = 0;
        *y = f->y_turn - (s - leg - arc);
        *z = fmin(z_join, GLIDE * *y);
    }
}

int atc_demo_generate(const atc_demo_opts *o, atc_tracks *out, double **y_turn)
{
    *out = (atc_tracks){ 0 };
    gsl_rng *r = rwy_rng_new_mt();
    flight *fl = calloc(o->flights ? o->flights : 1, sizeof *fl);
    double *landing = calloc(o->flights ? o->flights : 1, sizeof *landing);
    out->v = calloc(o->flights ? o->flights : 1, sizeof *out->v);
    if (y_turn)
        *y_turn = calloc(o->flights ? o->flights : 1, sizeof **y_turn);
    if (!r || !fl || !landing || !out->v || (y_turn && !*y_turn))
        goto oom;
    gsl_rng_set(r, rwy_rng_seed32(o->seed, 0, RWY_RNG_SI));
    /* entry times per stream */
    double next[2] = { 0, 60 };
    for (size_t i = 0; i < o->flights; i++) {
        flight *f = &fl[i];
        f->stream = i % 2 == 0 ? ATC_DW : ATC_SI;
        int s = f->stream == ATC_DW ? 0 : 1;
        f->t0 = next[s];
        next[s] += o->gap_s + gsl_ran_exponential(r, o->mean_gap_s);
        f->v = 0.09 + 0.02 * gsl_rng_uniform(r);
    }
    /* sequence in entry order: straight-in aircraft land when they land;
     * each downwind one gets the shortest extension that keeps sep_s.
     * Landings differ by at least |t0_i - t0_j| - (the longest flight), so
     * only flights entering within the longest flight + sep_s of each
     * other can conflict: the rest are not looked at (entry times rise
     * along each stream), which keeps this linear in the flights. */
    double longest = 0;
    for (size_t i = 0; i < o->flights; i++) {
        flight g = fl[i];
        g.y_turn = isnan(o->turn_km) ? 15.0001 : fmax(o->turn_km, 15.0001);
        longest = fmax(longest, path_length(&g) / g.v);
    }
    double reach = longest + o->sep_s;
    for (size_t i = 0; i < o->flights; i++) {
        flight *f = &fl[i];
        f->y_turn = NAN;
        if (f->stream == ATC_DW && !isnan(o->turn_km)) {
            f->y_turn = o->turn_km;
        } else if (f->stream == ATC_DW) {
            for (double yt = 3; yt <= 15.0001; yt += 0.25) {
                f->y_turn = yt;
                double land = f->t0 + path_length(f) / f->v;
                bool ok = true;
                /* earlier flights, back until both streams entered too early */
                bool early[2] = { false, false };
                for (size_t j = i; j-- > 0 && ok && !(early[0] && early[1]);) {
                    if (fl[j].t0 < f->t0 - reach) {
                        early[fl[j].stream == ATC_DW ? 0 : 1] = true;
                        continue;
                    }
                    ok = fabs(land - (fl[j].t0 + path_length(&fl[j]) / fl[j].v)) >= o->sep_s;
                }
                /* later straight-in flights, until they enter too late */
                for (size_t j = i + 1; j < o->flights && ok; j++) {
                    if (fl[j].stream == ATC_DW)
                        continue;
                    if (fl[j].t0 > f->t0 + reach)
                        break;
                    ok = fabs(land - (fl[j].t0 + path_length(&fl[j]) / fl[j].v)) >= o->sep_s;
                }
                if (ok)
                    break;
            }
        }
        landing[i] = f->t0 + path_length(f) / f->v;
        if (y_turn)
            (*y_turn)[i] = f->y_turn;
    }
    for (size_t i = 0; i < o->flights; i++) {
        const flight *f = &fl[i];
        atc_track *tr = &out->v[out->n++];
        snprintf(tr->id, sizeof tr->id, "%s-%04zu", f->stream == ATC_SI ? "SI" : "DW",
                 i + 1);
        tr->stream = f->stream;
        double dur = path_length(f) / f->v;
        size_t n = (size_t)floor(dur / o->dt) + 2;
        tr->p = malloc(n * sizeof *tr->p);
        if (!tr->p)
            goto oom;
        /* smooth lateral noise: an AR(1) process at the point spacing */
        double noise = 0, rho = exp(-o->dt / 60);
        for (size_t k = 0; k < n; k++) {
            double t = fmin((double)k * o->dt, dur);
            /* a last point hard on the one before would turn the noise
             * into a heading: land there instead */
            if (t < dur && t > dur - o->dt / 2)
                t = dur;
            double x, y, z;
            path_at(f, f->v * t, &x, &y, &z);
            noise = rho * noise + sqrt(1 - rho * rho) * gsl_ran_gaussian(r, o->noise_km);
            /* noise across the track: x on the legs, radial in the turn */
            double fade = fmin(1, y > 0 && fabs(x) < 0.5 ? y / 3 : 1);
            tr->p[k] = (atc_point){ f->t0 + t, x + noise * fade, y, fmax(z, 0), 0 };
            tr->n++;
            if (t >= dur)
                break;
        }
        atc_track_headings(tr);
    }
    free(fl);
    free(landing);
    gsl_rng_free(r);
    return 0;
oom:
    free(fl);
    free(landing);
    if (r)
        gsl_rng_free(r);
    atc_tracks_free(out);
    if (y_turn) {
        free(*y_turn);
        *y_turn = NULL;
    }
    return RWY_ENOMEM;
}
