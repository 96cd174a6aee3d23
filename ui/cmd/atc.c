/* atc.c: `rwycap atc`, the group of the planner's commands, and what
 * they share. */
#include "atc.h"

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

static const rwy_opt source_opts[] = {
    { .name = "airport", .kind = RWY_OPT_CUSTOM, RWY_AT(atc_track_source, airport),
      .arg = "LAT,LON,ELEV", .parse = atc_opt_parse_airport,
      .format = atc_opt_format_airport,
      .help = "the runway threshold the tracks are seen from" },
    { .name = "cut", .kind = RWY_OPT_LIST, RWY_AT(atc_track_source, cut),
      .arg = "KM,KM,S", .what = "RADIUS,CEILING,SECONDS",
      .ranges = (const rwy_range[]){ { 0, 500, true, false }, { 0, 20, true, false },
                                     { 60, 86400, false, false } },
      .help = "keep each arrival's last S seconds within KM of the airport and "
              "below KM high (the reference's)" },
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
};
const rwy_opt_group atc_measure_group = { measure_opts, RWY_NOPTS(measure_opts) };

void atc_source_default(atc_track_source *s)
{
    *s = (atc_track_source){ .airport = ATC_DEFAULT_AIRPORT, .cut = { 25, 3, 1500 },
                             .flights = 40, .seed = 1 };
}

/* ---- loading ----------------------------------------------------------------- */

int atc_source_load(const atc_track_source *s, const char *cmd, atc_tracks *out,
                    char *what, size_t n)
{
    if (!s->tracks) {
        atc_demo_opts d;
        atc_demo_default(&d);
        d.flights = s->flights;
        d.seed = s->seed;
        if (atc_demo_generate(&d, out, NULL) != 0) {
            rwy_error(cmd, "out of memory");
            return RWY_EXIT_FAIL;
        }
        snprintf(what, n, "%zu synthetic flights (atc demo, seed %llu)", s->flights,
                 (unsigned long long)s->seed);
        return RWY_EXIT_OK;
    }
    atc_read_report rep;
    char err[RWY_ERRLEN];
    int rc = atc_tracks_read(s->tracks, s->airport, s->strict, out, &rep, err, sizeof err);
    if (rc != 0) {
        rwy_error(cmd, "--tracks %s", err);
        return rwy_exit_of(rc);
    }
    size_t read = out->n;
    size_t dropped = atc_tracks_cut(out, s->cut[0], s->cut[1], s->cut[2]);
    if (out->n == 0) {
        /* say where from: a file of another airport against the default
         * threshold reads as no arrivals at all */
        rwy_error(cmd, "--tracks %s: none of its %zu tracks is an arrival within %g km of "
                  "the threshold at %.4f,%.4f and below %g km%s", s->tracks, read, s->cut[0],
                  s->airport.lat, s->airport.lon, s->cut[1],
                  s->airport.lat == ATC_DEFAULT_AIRPORT.lat &&
                          s->airport.lon == ATC_DEFAULT_AIRPORT.lon
                      ? " (the default, Seattle-Tacoma: give --airport)"
                      : "");
        atc_tracks_free(out);
        return RWY_EXIT_USAGE;
    }
    /* the rows left out, once the file is taken (a refusal is one line) */
    for (size_t i = 0; i < rep.skipped && i < 5; i++)
        rwy_error(cmd, "skipped %s", rep.first[i]);
    if (rep.skipped > 5)
        rwy_error(cmd, "skipped %zu rows in all", rep.skipped);
    snprintf(what, n, "%s: %zu arrivals (%zu other tracks dropped)", s->tracks, out->n,
             dropped);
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
