/* track.h: aircraft tracks in the airport's east-north-up frame.
 *
 * Read from the OpenSky Network's state-vector CSV (time, icao24, lat, lon,
 * ..., baroaltitude, geoaltitude; geometric altitude preferred) or a plain
 * id,time,lat,lon,alt CSV (alt in metres), converted to km east, north and
 * up of the airport, grouped by aircraft and sorted by time.  A row that
 * lacks a position or does not parse is reported with its line and skipped
 * (or, when strict, refused): never used silently.
 *
 * Ownership: atc_tracks owns its tracks and their points;
 * atc_tracks_free() releases them.  Return values are RWY_* codes
 * (../error.h), given with each function.
 */
#ifndef ATC_TRACK_H
#define ATC_TRACK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "../error.h"
#include "geo.h"

typedef enum atc_stream {
    ATC_UNKNOWN = 0,
    ATC_SI,            /* straight-in */
    ATC_DW             /* downwind */
} atc_stream;

typedef struct atc_point {
    double t;          /* s */
    double x, y, z;    /* km east, north, up of the airport */
    double psi;        /* heading, rad counter-clockwise from east */
} atc_point;

/* The longest id a track keeps, with its NUL: a longer one is refused
 * where it is read, never cut (two could become one). */
#define ATC_ID_LEN 128

typedef struct atc_track {
    char id[ATC_ID_LEN];
    atc_stream stream; /* from an id starting "SI" or "DW" (the demos') */
    atc_point *p;
    size_t n;
    /* A hold in a stack [s], from held[0] to held[1] (equal: none): the
     * aircraft is above its fix, outside the planner's airspace, vertically
     * separated by the stack's levels; the points bracket it. */
    double held[2];
    unsigned runway;   /* the runway it lands on (runway.h); 0 when one */
} atc_track;

typedef struct atc_tracks {
    atc_track *v;
    size_t n;
} atc_tracks;

typedef struct atc_read_report {
    size_t rows, used, skipped;
    char first[5][160];   /* the first skipped rows, "FILE:LINE: why" */
} atc_read_report;

/* Reads path: 0, or RWY_EINPUT (missing, unreadable, not a track CSV, or
 * with strict a bad row) or RWY_ENOMEM, with "PATH:LINE: why" in err. */
int atc_tracks_read(const char *path, atc_geodetic airport, bool strict,
                    atc_tracks *out, atc_read_report *rep, char *err,
                    size_t errlen);
/* The same from the open stream f (closed here), called name. */
int atc_tracks_read_stream(FILE *f, const char *name, atc_geodetic airport, bool strict,
                           atc_tracks *out, atc_read_report *rep, char *err, size_t errlen);
void atc_tracks_free(atc_tracks *t);

/* Writes the plain form (id,time,lat,lon,alt), every point; 0, or
 * RWY_EIO on a stream error. */
int atc_tracks_write(FILE *f, const atc_tracks *t, atc_geodetic airport);

/* The track at points every dt seconds (linear interpolation; headings
 * from the direction of motion).  0 or RWY_ENOMEM. */
int atc_track_resample(const atc_track *in, double dt, atc_track *out);

/* The track at points every dt seconds along a natural cubic spline
 * through its points (per coordinate, in time), headings from the
 * spline's velocity; linear for fewer than 3 points.  Keeps the first
 * and last points.  0, RWY_ENOMEM, or RWY_EGSL when GSL fails. */
int atc_track_densify(const atc_track *in, double dt, atc_track *out);

/* The position at time t, interpolated linearly; false outside the
 * track's time span and inside its hold (strictly between held[0] and
 * held[1]). */
bool atc_track_at(const atc_track *t, double time, double *x, double *y, double *z);

/* Mean horizontal distance [km] from the points of a to the polyline b,
 * and back, averaged: 0 for the same path, whatever the timing. */
double atc_track_gap(const atc_track *a, const atc_track *b);

/* Headings from the direction of motion between neighbouring points. */
void atc_track_headings(atc_track *t);

/* Path length [km] (horizontal). */
double atc_track_length(const atc_track *t);

#endif
