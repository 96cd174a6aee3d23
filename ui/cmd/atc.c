/* atc.c: `rwycap atc`, the group of the planner's commands, and what
 * they share. */
#include "atc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../src/atc/demo.h"
#include "../../src/error.h"
#include "../commands.h"

const rwy_cmd rwy_cmd_atc_entry = {
    .name = "atc",
    .summary = "the automated vectoring planner of the second case study",
    .synopsis = "The automated vectoring planner (inverse optimal planning) and the\n"
                "paper's second case study.",
};

/* ---- options -------------------------------------------------------------- */

int atc_opt_parse_airport(void *field, const char *arg, char *err, size_t errlen)
{
    double v[3];
    size_t n;
    if (rwy_parse_list(arg, v, 3, &n, err, errlen) != 0 || n != 3 ||
        !(v[0] >= -90 && v[0] <= 90) || !(v[1] >= -180 && v[1] <= 180) ||
        !(v[2] >= -500 && v[2] <= 9000)) {
        /* elevations of the lowest and the highest airports, and some */
        snprintf(err, errlen, "'%s' is not LAT,LON,ELEV (degrees in [-90, 90], degrees "
                 "in [-180, 180], metres in [-500, 9000])", arg);
        return -1;
    }
    *(atc_geodetic *)field = (atc_geodetic){ v[0], v[1], v[2] };
    return 0;
}

void atc_opt_format_airport(const void *field, char *buf, size_t n)
{
    const atc_geodetic *g = field;
    snprintf(buf, n, "%.4f,%.4f,%.0f", g->lat, g->lon, g->h);
}

/* A runway into the list: the first one given replaces the default. */
static int runways_add(atc_runways *r, atc_runway w, char *err, size_t errlen)
{
    if (!r->given) {
        r->n = 0;
        r->given = true;
    }
    if (r->n == ATC_MAX_RUNWAYS) {
        snprintf(err, errlen, "at most %d runways", ATC_MAX_RUNWAYS);
        return -1;
    }
    /* one threshold twice would take its tracks twice over (or, with two
     * courses, split them by a coin toss) */
    for (size_t i = 0; i < r->n; i++)
        if (r->v[i].thr.lat == w.thr.lat && r->v[i].thr.lon == w.thr.lon) {
            snprintf(err, errlen, "%.10g,%.10g is runway %zu's threshold already; each "
                     "runway once", w.thr.lat, w.thr.lon, i + 1);
            return -1;
        }
    r->v[r->n++] = w;
    return 0;
}

int atc_opt_parse_runway(void *field, const char *arg, char *err, size_t errlen)
{
    double v[4];
    size_t n;
    if (rwy_parse_list(arg, v, 4, &n, err, errlen) != 0 || n != 4 ||
        !(v[0] >= -90 && v[0] <= 90) || !(v[1] >= -180 && v[1] <= 180) ||
        !(v[2] >= -500 && v[2] <= 9000) || !(v[3] >= 0 && v[3] < 360)) {
        snprintf(err, errlen, "'%s' is not LAT,LON,ELEV,COURSE (the threshold: degrees in "
                 "[-90, 90], degrees in [-180, 180], metres in [-500, 9000]; the final "
                 "approach course in degrees true, [0, 360))", arg);
        return -1;
    }
    *(atc_runway *)field = (atc_runway){ { v[0], v[1], v[2] }, v[3] };
    return 0;
}

int atc_opt_parse_airport_runway(void *field, const char *arg, char *err, size_t errlen)
{
    atc_geodetic g;
    if (atc_opt_parse_airport(&g, arg, err, errlen) != 0)
        return -1;
    *(atc_runway *)field = (atc_runway){ g, NAN };
    return 0;
}

void atc_opt_format_runway(const void *field, char *buf, size_t n)
{
    const atc_runway *r = field;
    snprintf(buf, n, "%.4f,%.4f,%.0f,%.0f", r->thr.lat, r->thr.lon, r->thr.h, r->course);
}

static int parse_runway(void *field, const char *arg, char *err, size_t errlen)
{
    atc_runway w;
    return atc_opt_parse_runway(&w, arg, err, errlen) != 0 ? -1
                                                           : runways_add(field, w, err, errlen);
}

static int parse_airport_runway(void *field, const char *arg, char *err, size_t errlen)
{
    atc_runway w;
    return atc_opt_parse_airport_runway(&w, arg, err, errlen) != 0
               ? -1
               : runways_add(field, w, err, errlen);
}

static void format_runways(const void *field, char *buf, size_t n)
{
    atc_opt_format_runway(&((const atc_runways *)field)->v[0], buf, n);
}

static const rwy_opt source_opts[] = {
    { .name = "runway", .kind = RWY_OPT_CUSTOM, RWY_AT(atc_track_source, runways),
      .arg = "LAT,LON,ELEV,COURSE", .parse = parse_runway, .format = format_runways,
      /* a description: the first runway given replaces the default list */
      .def = "47.4502,-122.3088,131,180",
      .help = "a runway's threshold and final approach course (degrees true), "
              "repeatable: each track is taken on the runway it lands on, in that "
              "runway's frame, ended at its threshold" },
    { .name = "airport", .kind = RWY_OPT_CUSTOM, RWY_AT(atc_track_source, runways),
      .arg = "LAT,LON,ELEV", .parse = parse_airport_runway, .def = "none",
      .help = "a runway threshold whose course is inferred from the tracks, as --runway "
              "otherwise" },
    { .name = "cut", .kind = RWY_OPT_LIST, RWY_AT(atc_track_source, cut),
      .arg = "KM,KM,S", .what = "RADIUS,CEILING,SECONDS",
      .ranges = (const rwy_range[]){ { 0, 500, false, false }, { 0, 20, true, false },
                                     { 60, 86400, false, false } },
      .help = "keep each arrival's last S seconds within KM of its threshold and "
              "below KM high; a radius of 0 is derived from the tracks: 6 km beyond "
              "where the median arrival joins its final, 25 km at least" },
    { .name = "landed", .kind = RWY_OPT_LIST, RWY_AT(atc_track_source, landed),
      .arg = "T0,T1", .what = "FROM,TO", .def = "all",
      .ranges = (const rwy_range[]){ { -1e12, 1e12, false, false }, { -1e12, 1e12, false, false } },
      .help = "keep only arrivals landing at or after T0 and before T1 (the tracks' "
              "seconds: Unix time for real ones), as a training hour and another to "
              "evaluate on" },
    { .name = "strict", .kind = RWY_OPT_FLAG, RWY_AT(atc_track_source, strict),
      .help = "refuse a track file with a bad row (else report and skip it)" },
};
const rwy_opt_group atc_source_group = { source_opts, RWY_NOPTS(source_opts) };

static const rwy_opt plan_opts[] = {
    { .name = "expansions", .kind = RWY_OPT_UINT, RWY_AT(atc_plan_opts, max_expansions),
      .arg = "N", .min = 100, .max = 100000000, .help = "bound on a plan's search" },
    { .name = "plan-seconds", .kind = RWY_OPT_REAL, RWY_AT(atc_plan_opts, time_budget_s),
      .arg = "S", .range = { 0, 3600 }, .unit = "s",
      .help = "wall-clock bound on a plan's search, 0 for none; a bound makes "
              "the results depend on the machine" },
};
const rwy_opt_group atc_plan_group = { plan_opts, RWY_NOPTS(plan_opts) };

static const rwy_opt measure_opts[] = {
    { .name = "final", .kind = RWY_OPT_REAL, RWY_AT(atc_eval_opts, final_km), .arg = "KM",
      .range = { 0, 30 }, .unit = "km",
      .help = "straight final of the shortest downwind path" },
    { .name = "immediate", .kind = RWY_OPT_REAL, RWY_AT(atc_eval_opts, immediate_km),
      .arg = "KM", .range = { 0, 50 }, .unit = "km",
      .help = "holding below which a downwind turn is immediate" },
    { .name = "no-cache", .kind = RWY_OPT_FLAG, RWY_AT(atc_eval_opts, no_cache),
      .help = "plan without the planner's caches (kept plans, route and spacing "
              "memos, fields, Dubins lengths): the same output, slower; to check "
              "that it is" },
};
const rwy_opt_group atc_measure_group = { measure_opts, RWY_NOPTS(measure_opts) };

void atc_source_default(atc_track_source *s)
{
    *s = (atc_track_source){ .runways = { .v = { { ATC_DEFAULT_AIRPORT, ATC_DEFAULT_COURSE } },
                                          .n = 1 },
                             .cut = { 0, 3, 1500 }, .landed = { -INFINITY, INFINITY },
                             .flights = 40, .seed = 1 };
}

/* ---- loading ----------------------------------------------------------------- */

/* The synthetic demonstrations as a track file would give them: written
 * and read back in memory, so training on them equals training on the
 * file `atc demo` writes (same rounding, same order). */
static int synthetic(const atc_track_source *s, atc_tracks *out, char *err, size_t errlen)
{
    atc_demo_opts d;
    atc_demo_default(&d);
    d.flights = s->flights;
    d.seed = s->seed;
    atc_tracks t;
    if (atc_demo_generate(&d, &t, NULL) != 0)
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    int rc = f ? atc_tracks_write(f, &t, s->runways.v[0].thr) : RWY_ENOMEM;
    if (f && fclose(f) != 0 && rc == 0)
        rc = RWY_ENOMEM;
    atc_tracks_free(&t);
    if (rc == 0) {
        atc_read_report rep;
        FILE *in = fmemopen(buf, len, "r");
        rc = in ? atc_tracks_read_stream(in, "synthetic", s->runways.v[0].thr, true, out, &rep,
                                         err, errlen)
                : RWY_ENOMEM;
    }
    free(buf);
    if (rc == RWY_ENOMEM)
        snprintf(err, errlen, "out of memory");
    return rc;
}

int atc_source_load(const atc_track_source *s, const char *cmd, bool quiet, atc_tracks *out,
                    char *what, size_t n)
{
    if (!(s->landed[0] < s->landed[1])) {
        rwy_error(cmd, "--landed: %.17g,%.17g is empty; allowed FROM,TO with FROM before TO",
                  s->landed[0], s->landed[1]);
        return RWY_EXIT_USAGE;
    }
    char err[RWY_ERRLEN];
    atc_read_report rep = { 0 };
    int rc = s->tracks ? atc_tracks_read(s->tracks, s->runways.v[0].thr, s->strict, out, &rep,
                                         err, sizeof err)
                       : synthetic(s, out, err, sizeof err);
    if (rc != 0) {
        rwy_error(cmd, s->tracks ? "--tracks %s" : "%s", err);
        return rwy_exit_of(rc);
    }
    atc_prep_report prep;
    const char *name = s->tracks ? s->tracks : "the synthetic demonstrations";
    atc_prep_opts po = { .radius = s->cut[0] > 0 ? s->cut[0] : NAN, .ceiling = s->cut[1],
                         .last_s = s->cut[2], .landed = { s->landed[0], s->landed[1] } };
    rc = atc_tracks_prepare(out, s->runways.v, s->runways.n, &po, &prep, err, sizeof err);
    if (rc != 0) {
        rwy_error(cmd, "--tracks %s: %s", name, err);
        atc_tracks_free(out);
        return rwy_exit_of(rc);
    }
    if (out->n == 0 && prep.outside > 0) {
        rwy_error(cmd, "--tracks %s: none of its %zu arrivals lands within --landed %.17g,%.17g "
                  "(%zu land outside it)", name, prep.tracks - prep.not_arrival - prep.go_around,
                  s->landed[0], s->landed[1], prep.outside);
        atc_tracks_free(out);
        return RWY_EXIT_USAGE;
    }
    if (out->n == 0) {
        /* say where from: a file of another airport against the default
         * threshold reads as no arrivals at all */
        const atc_geodetic *g = &s->runways.v[0].thr;
        rwy_error(cmd, "--tracks %s: none of its %zu tracks is an arrival that lands on the "
                  "runway at %.4f,%.4f%s (within %g km and below %g km)%s",
                  name, prep.tracks, g->lat, g->lon, s->runways.n > 1 ? " or another given" : "",
                  isnan(prep.radius) ? ATC_CUT_MIN_KM : prep.radius, s->cut[1],
                  !s->runways.given ? " (the default, Seattle-Tacoma: give --runway)" : "");
        atc_tracks_free(out);
        return RWY_EXIT_USAGE;
    }
    /* the rows left out, once the file is taken (a refusal is one line) */
    for (size_t i = 0; i < rep.skipped && i < 5; i++)
        rwy_error(cmd, "skipped %s", rep.first[i]);
    if (rep.skipped > 5)
        rwy_error(cmd, "skipped %zu rows in all", rep.skipped);
    size_t dropped = prep.not_arrival + prep.go_around + prep.too_short + prep.outside;
    bool notes = s->tracks && !quiet;
    if (notes && dropped > 0)
        rwy_error(cmd, "--tracks %s: dropped %zu of %zu tracks: %zu not arrivals on the "
                  "runway%s, %zu go-arounds, %zu too short within the cut, %zu landing "
                  "outside --landed",
                  name, dropped, prep.tracks, prep.not_arrival, s->runways.n > 1 ? "s" : "",
                  prep.go_around, prep.too_short, prep.outside);
    for (size_t k = 0; notes && k < s->runways.n; k++)
        if (prep.inferred[k])
            rwy_error(cmd, "--airport %.4f,%.4f: final approach course %.1f degrees true, "
                      "inferred from the tracks", s->runways.v[k].thr.lat,
                      s->runways.v[k].thr.lon, prep.course[k]);
    if (notes && !isnan(prep.join_km))
        rwy_error(cmd, "--cut: radius %.1f km, derived: the median arrival joins its final "
                  "%.1f km out", prep.radius, prep.join_km);
    if (s->tracks)
        snprintf(what, n, "%s: %zu arrivals, %zu downwind, within %.1f km (%zu other tracks "
                 "dropped)", s->tracks, out->n, prep.downwind, prep.radius, dropped);
    else
        snprintf(what, n, "%zu synthetic flights (atc demo, seed %llu)", s->flights,
                 (unsigned long long)s->seed);
    return RWY_EXIT_OK;
}

int atc_model_load(const char *cmd, const char *path, atc_model *m)
{
    if (!path) {
        rwy_error(cmd, "--model: required (a model file from atc train)");
        return RWY_EXIT_USAGE;
    }
    char err[RWY_ERRLEN];
    if (atc_model_read(path, m, err, sizeof err) != 0) {
        rwy_error(cmd, "--model %s", err);
        return RWY_EXIT_USAGE;
    }
    return RWY_EXIT_OK;
}
