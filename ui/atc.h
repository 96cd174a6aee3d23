/* atc.h: the `rwycap atc` subcommands (one file each, listed in the
 * table of cmd_atc.c) and what they share. */
#ifndef RWY_ATC_H
#define RWY_ATC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "../src/atc/geo.h"
#include "../src/atc/plan.h"
#include "../src/atc/track.h"

int atc_cmd_demo(int argc, char **argv);
int atc_cmd_train(int argc, char **argv);
int atc_cmd_eval(int argc, char **argv);
int atc_cmd_sweep(int argc, char **argv);

/* Where a subcommand's tracks come from: a file (OpenSky or plain CSV,
 * cut to the arrivals' terminal part) or, without one, synthetic
 * demonstrations. */
typedef struct atc_track_source {
    const char *tracks;        /* NULL: synthetic */
    atc_geodetic airport;
    double cut[3];             /* radius km, ceiling km, last seconds */
    bool strict;
    size_t flights;            /* synthetic */
    uint64_t seed;             /* synthetic; the caller sets it */
} atc_track_source;

void atc_source_default(atc_track_source *s);
/* Sets the source's option key ("tracks", "airport", "cut", "strict",
 * "flights"); 0, or -1 with what is allowed in err. */
int atc_source_option(atc_track_source *s, const char *key, const char *arg, char *err,
                      size_t n);
/* Loads the tracks into *out and says what they are in what; skipped
 * rows are reported on stderr.  Returns RWY_EXIT_OK, RWY_EXIT_USAGE (a
 * bad file, reported) or RWY_EXIT_FAIL. */
int atc_source_load(const atc_track_source *s, const char *cmd, atc_tracks *out, char *what,
                    size_t n);

/* Reads the -m model (required), reporting a missing or bad one:
 * RWY_EXIT_OK or RWY_EXIT_USAGE. */
struct atc_model;
int atc_model_load(const char *cmd, const char *path, struct atc_model *m);

/* Option setters (rwy_opt.set) for a command whose options struct has
 * its atc_track_source first. */
int atc_source_set_tracks(void *ctx, const char *a, char *err, size_t n);
int atc_source_set_airport(void *ctx, const char *a, char *err, size_t n);
int atc_source_set_cut(void *ctx, const char *a, char *err, size_t n);
int atc_source_set_strict(void *ctx, const char *a, char *err, size_t n);
int atc_source_set_flights(void *ctx, const char *a, char *err, size_t n);

/* Sets a plan's search bound: "expansions" (100 to 1e8) or
 * "plan-seconds" (0 to 3600, 0 for none); 0, or -1 with err. */
int atc_plan_option(atc_plan_opts *o, const char *key, const char *arg, char *err, size_t n);

/* The setters of the options eval and sweep share (--final, --immediate,
 * --expansions, --plan-seconds), on the atc_eval_opts that EVAL(ctx)
 * points to. */
#define ATC_EVAL_SETTERS(EVAL)                                                       \
    static int set_final(void *ctx, const char *a, char *err, size_t n)              \
    {                                                                                \
        return rwy_parse_range(a, 0, 30, &EVAL(ctx)->final_km, err, n);              \
    }                                                                                \
    static int set_immediate(void *ctx, const char *a, char *err, size_t n)          \
    {                                                                                \
        return rwy_parse_range(a, 0, 50, &EVAL(ctx)->immediate_km, err, n);          \
    }                                                                                \
    static int set_expansions(void *ctx, const char *a, char *err, size_t n)         \
    {                                                                                \
        return atc_plan_option(&EVAL(ctx)->plan, "expansions", a, err, n);           \
    }                                                                                \
    static int set_plan_seconds(void *ctx, const char *a, char *err, size_t n)       \
    {                                                                                \
        return atc_plan_option(&EVAL(ctx)->plan, "plan-seconds", a, err, n);         \
    }

/* Their option entries, as eval and sweep list them after --tracks. */
#define ATC_SOURCE_OPTIONS                                                           \
    { .name = "airport", .arg = "LAT,LON,ELEV", .set = atc_source_set_airport,       \
      .help = "the runway threshold (default: KSEA 47.4502,-122.3088,131)" },        \
    { .name = "cut", .arg = "KM,KM,S", .set = atc_source_set_cut,                    \
      .help = "the arrivals' terminal part, as for atc train (default: 25,3,1500)" }, \
    { .name = "strict", .set = atc_source_set_strict,                                \
      .help = "refuse a track file with a bad row" }
#define ATC_EVAL_OPTIONS(PLAN_SECONDS_HELP)                                          \
    { .name = "final", .arg = "KM", .set = set_final,                                \
      .help = "straight final of the shortest downwind path (default: 3)" },         \
    { .name = "immediate", .arg = "KM", .set = set_immediate,                        \
      .help = "holding below which a downwind turn is immediate (default: 1)" },     \
    { .name = "expansions", .arg = "N", .set = set_expansions,                       \
      .help = "bound on a plan's search (default: 50000)" },                         \
    { .name = "plan-seconds", .arg = "S", .set = set_plan_seconds,                   \
      .help = PLAN_SECONDS_HELP }

/* Parses "LAT,LON,ELEV" (degrees, degrees, metres). */
int atc_parse_airport(const char *text, atc_geodetic *g, char *err, size_t errlen);

/* The default airport of the demonstrations: Seattle-Tacoma (KSEA), the
 * reference's. */
#define ATC_DEFAULT_AIRPORT ((atc_geodetic){ 47.4502, -122.3088, 131 })

#endif
