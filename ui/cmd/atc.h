/* atc.h: what the `rwycap atc` commands share: where their tracks come
 * from, the planner's search bounds and the measures' thresholds as
 * option groups, the airport option, and loading the model and the
 * tracks.  The group entry "atc" itself is in atc.c; each command in
 * atc_*.c. */
#ifndef RWY_CMD_ATC_H
#define RWY_CMD_ATC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "../../src/atc/eval.h"
#include "../../src/atc/geo.h"
#include "../../src/atc/model.h"
#include "../../src/atc/plan.h"
#include "../../src/atc/runway.h"
#include "../../src/atc/track.h"
#include "../cli/opt.h"

/* The runways tracks are seen from: the default (KSEA in the synthetic
 * demonstrations' frame, course 180) until an option gives the first. */
typedef struct atc_runways {
    atc_runway v[ATC_MAX_RUNWAYS];
    size_t n;
    bool given;
} atc_runways;

/* Where a command's tracks come from: a file (OpenSky or plain CSV,
 * prepared as runway.h says) or, without one, synthetic demonstrations,
 * taken through the same file form in memory so that both train alike. */
typedef struct atc_track_source {
    const char *tracks;        /* NULL: synthetic */
    atc_runways runways;
    double cut[3];             /* radius km (0: derived), ceiling km, last seconds */
    double landed[2];          /* arrivals landing in [from, to) */
    bool strict;
    size_t flights;            /* synthetic */
    uint64_t seed;             /* synthetic */
} atc_track_source;

/* The default airport of the demonstrations: Seattle-Tacoma (KSEA), the
 * reference's. */
#define ATC_DEFAULT_AIRPORT ((atc_geodetic){ 47.4502, -122.3088, 131 })
#define ATC_DEFAULT_COURSE 180.0

void atc_source_default(atc_track_source *s);

/* Option groups: --runway, --airport, --cut, --strict over an atc_track_source;
 * --expansions, --plan-seconds over an atc_plan_opts; --final,
 * --immediate over an atc_eval_opts. */
extern const rwy_opt_group atc_source_group;
extern const rwy_opt_group atc_plan_group;
extern const rwy_opt_group atc_measure_group;

/* "LAT,LON,ELEV" (degrees, degrees, metres) into an atc_geodetic. */
int atc_opt_parse_airport(void *field, const char *arg, char *err, size_t errlen);
void atc_opt_format_airport(const void *field, char *buf, size_t n);
/* "LAT,LON,ELEV,COURSE" into an atc_runway; "LAT,LON,ELEV" into one whose
 * course is NAN (to be inferred). */
int atc_opt_parse_runway(void *field, const char *arg, char *err, size_t errlen);
int atc_opt_parse_airport_runway(void *field, const char *arg, char *err, size_t errlen);
void atc_opt_format_runway(const void *field, char *buf, size_t n);

/* Loads and prepares the tracks (runway.h) into *out and says what they
 * are in what; skipped rows are reported on stderr, and unless quiet what
 * the preparation dropped, inferred and derived.  Returns RWY_EXIT_OK,
 * RWY_EXIT_USAGE (a bad file, reported) or RWY_EXIT_FAIL. */
int atc_source_load(const atc_track_source *s, const char *cmd, bool quiet, atc_tracks *out,
                    char *what, size_t n);

/* Reads the -m model (required), reporting a missing or bad one:
 * RWY_EXIT_OK or RWY_EXIT_USAGE. */
int atc_model_load(const char *cmd, const char *path, atc_model *m);

#endif
