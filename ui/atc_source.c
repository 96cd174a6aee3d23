/* atc_source.c: what the atc subcommands share: where their tracks come
 * from, and the search bounds of their plans. */
#include <stdio.h>
#include <string.h>

#include "../src/atc/demo.h"
#include "../src/atc/model.h"
#include "atc.h"
#include "options.h"

void atc_source_default(atc_track_source *s)
{
    *s = (atc_track_source){ .airport = ATC_DEFAULT_AIRPORT, .cut = { 25, 3, 1500 },
                             .flights = 40, .seed = 1 };
}

int atc_source_option(atc_track_source *s, const char *key, const char *arg, char *err,
                      size_t n)
{
    if (strcmp(key, "tracks") == 0) {
        s->tracks = arg;
        return 0;
    }
    if (strcmp(key, "airport") == 0)
        return atc_parse_airport(arg, &s->airport, err, n);
    if (strcmp(key, "strict") == 0) {
        s->strict = true;
        return 0;
    }
    if (strcmp(key, "flights") == 0) {
        uint64_t v;
        if (rwy_parse_uint(arg, 1, 100000, &v, err, n) != 0)
            return -1;
        s->flights = (size_t)v;
        return 0;
    }
    /* cut */
    double v[3];
    size_t k;
    if (rwy_parse_list(arg, v, 3, &k, err, n) != 0 || k != 3 || !(v[0] > 0 && v[0] <= 500) ||
        !(v[1] > 0 && v[1] <= 20) || !(v[2] >= 60 && v[2] <= 86400)) {
        snprintf(err, n, "'%s' is not RADIUS,CEILING,SECONDS (km 0 to 500, km 0 to 20, "
                 "60 to 86400 s)", arg);
        return -1;
    }
    memcpy(s->cut, v, sizeof v);
    return 0;
}

int atc_source_load(const atc_track_source *s, const char *cmd, atc_tracks *out, char *what,
                    size_t n)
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
    char err[512];
    if (atc_tracks_read(s->tracks, s->airport, s->strict, out, &rep, err, sizeof err) != 0) {
        rwy_error(cmd, "--tracks %s", err);
        return RWY_EXIT_USAGE;
    }
    for (size_t i = 0; i < rep.skipped && i < 5; i++)
        rwy_error(cmd, "skipped %s", rep.first[i]);
    if (rep.skipped > 5)
        rwy_error(cmd, "skipped %zu rows in all", rep.skipped);
    size_t read = out->n;
    size_t dropped = atc_tracks_cut(out, s->cut[0], s->cut[1], s->cut[2]);
    if (out->n == 0) {
        rwy_error(cmd, "--tracks %s: none of its %zu tracks is an arrival within %g km and "
                  "below %g km", s->tracks, read, s->cut[0], s->cut[1]);
        atc_tracks_free(out);
        return RWY_EXIT_USAGE;
    }
    snprintf(what, n, "%s: %zu arrivals (%zu other tracks dropped)", s->tracks, out->n,
             dropped);
    return RWY_EXIT_OK;
}

int atc_plan_option(atc_plan_opts *o, const char *key, const char *arg, char *err, size_t n)
{
    if (strcmp(key, "plan-seconds") == 0)
        return rwy_parse_range(arg, 0, 3600, &o->time_budget_s, err, n);
    uint64_t v;
    if (rwy_parse_uint(arg, 100, 100000000, &v, err, n) != 0)
        return -1;
    o->max_expansions = (size_t)v;
    return 0;
}

/* The option setters: ctx is a command's options, whose first member is
 * its atc_track_source. */
#define SOURCE_SETTER(fn, key)                                                   \
    int fn(void *ctx, const char *a, char *err, size_t n)                        \
    {                                                                            \
        return atc_source_option(ctx, key, a, err, n);                           \
    }
SOURCE_SETTER(atc_source_set_tracks, "tracks")
SOURCE_SETTER(atc_source_set_airport, "airport")
SOURCE_SETTER(atc_source_set_cut, "cut")
SOURCE_SETTER(atc_source_set_strict, "strict")
SOURCE_SETTER(atc_source_set_flights, "flights")

int atc_model_load(const char *cmd, const char *path, atc_model *m)
{
    if (!path) {
        rwy_error(cmd, "--model: required (a model file from atc train)");
        return RWY_EXIT_USAGE;
    }
    char err[512];
    if (atc_model_read(path, m, err, sizeof err) != 0) {
        rwy_error(cmd, "--model %s", err);
        return RWY_EXIT_USAGE;
    }
    return RWY_EXIT_OK;
}
