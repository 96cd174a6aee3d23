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
#include "../../src/atc/track.h"
#include "../cli/opt.h"

/* Where a command's tracks come from: a file (OpenSky or plain CSV,
 * cut to the arrivals' terminal part) or, without one, synthetic
 * demonstrations. */
typedef struct atc_track_source {
    const char *tracks;        /* NULL: synthetic */
    atc_geodetic airport;
    double cut[3];             /* radius km, ceiling km, last seconds */
    bool strict;
    size_t flights;            /* synthetic */
    uint64_t seed;             /* synthetic */
} atc_track_source;

/* The default airport of the demonstrations: Seattle-Tacoma (KSEA), the
 * reference's. */
#define ATC_DEFAULT_AIRPORT ((atc_geodetic){ 47.4502, -122.3088, 131 })

void atc_source_default(atc_track_source *s);

/* Option groups: --airport, --cut, --strict over an atc_track_source;
 * --expansions, --plan-seconds over an atc_plan_opts; --final,
 * --immediate over an atc_eval_opts. */
extern const rwy_opt_group atc_source_group;
extern const rwy_opt_group atc_plan_group;
extern const rwy_opt_group atc_measure_group;

/* "LAT,LON,ELEV" (degrees, degrees, metres) into an atc_geodetic. */
int atc_opt_parse_airport(void *field, const char *arg, char *err, size_t errlen);
void atc_opt_format_airport(const void *field, char *buf, size_t n);

/* Loads the tracks into *out and says what they are in what; skipped
 * rows are reported on stderr.  Returns RWY_EXIT_OK, RWY_EXIT_USAGE (a
 * bad file, reported) or RWY_EXIT_FAIL. */
int atc_source_load(const atc_track_source *s, const char *cmd, atc_tracks *out,
                    char *what, size_t n);

/* Reads the -m model (required), reporting a missing or bad one:
 * RWY_EXIT_OK or RWY_EXIT_USAGE. */
int atc_model_load(const char *cmd, const char *path, atc_model *m);

#endif
