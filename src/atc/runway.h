/* runway.h: runways, the planner's frame, and arrivals made ready for it.
 *
 * The planner's frame is a runway's: its threshold at the origin, km,
 * final approach flown towards -y (the synthetic demonstrations' south-
 * bound final), z up.  A track in the east-north-up frame of a runway's
 * threshold is turned by (course - 180) degrees counter-clockwise, so a
 * model learned on one runway plans for any other.  KSEA's 180-degree
 * default is the identity.
 *
 * Preparing a file's tracks (atc_tracks_prepare):
 *   1. each track is given the runway it lands on: of those whose
 *      threshold it crosses heading within ATC_ALIGN_DEG of the course,
 *      within ATC_LAND_X_KM of the centre line and below ATC_LAND_Z_KM,
 *      not climbing ATC_CLIMB_KM within two minutes after, the one whose
 *      centre line it is nearest; a track that crosses none is not an arrival, one
 *      that passed low over a threshold before (or without) landing is a
 *      go-around; both are dropped and counted;
 *   2. it ends at that crossing (a point interpolated on the threshold
 *      line): roll-out and taxi are not the approach;
 *   3. its stream is read off what it flew within ATC_CLASS_KM of the
 *      threshold before the cut: downwind when it turned through more
 *      than 135 degrees, straight-in otherwise (a label the cut keeps);
 *   4. it keeps its last run of points within the cut radius and below
 *      the ceiling, at most last_s seconds.  A NAN radius is derived
 *      from the tracks: ATC_CUT_BEYOND_KM beyond where the median arrival
 *      joins its final, at least ATC_CUT_MIN_KM (Heathrow 27L, 2 August
 *      2017: joined at 24.2 km, so 30.2 km, which keeps the end of the
 *      downwind legs and the base turns).
 * A runway's course may be unknown (NAN, from --airport): it is then
 * inferred first, as the circular mean of the headings with which the
 * tracks that come low within 2 km of the threshold fly their last 4 km.
 *
 * Functions here do not allocate unless they say so; returns are RWY_*.
 */
#ifndef ATC_RUNWAY_H
#define ATC_RUNWAY_H

#include <stdbool.h>
#include <stddef.h>

#include "geo.h"
#include "track.h"

#define ATC_MAX_RUNWAYS 8
#define ATC_ALIGN_DEG 30.0   /* heading off the course at the crossing */
#define ATC_LAND_X_KM 1.0    /* off the centre line (5 s radar points put a
                                real 27L landing 0.70 km off at its threshold);
                                between runways the nearest centre line wins */
#define ATC_LAND_Z_KM 0.2    /* above the threshold at the crossing */
#define ATC_CLIMB_KM 0.15    /* 3 points this far up within 2 min of it: a
                                go-around */
#define ATC_CLASS_KM 60.0    /* how far out the stream is read */
/* A derived cut radius: ATC_CUT_BEYOND_KM beyond where the median arrival
 * joins its final (its last run within ATC_FINAL_X_KM of the centre line
 * and ATC_FINAL_DEG of the course), and no less than ATC_CUT_MIN_KM (the
 * reference's 25 km, which the synthetic demonstrations lie within). */
#define ATC_FINAL_X_KM 1.0
#define ATC_FINAL_DEG 20.0
#define ATC_CUT_BEYOND_KM 6.0
#define ATC_CUT_MIN_KM 25.0

typedef struct atc_runway {
    atc_geodetic thr;        /* the threshold */
    double course;           /* final approach course, degrees true; NAN:
                                infer it from the tracks */
} atc_runway;

/* The point g in runway r's frame (r->course known), and back. */
atc_enu atc_runway_to_frame(const atc_runway *r, atc_geodetic g);
atc_geodetic atc_runway_from_frame(const atc_runway *r, atc_enu p);

typedef struct atc_prep_opts {
    double radius;            /* km; NAN: derived (4. above) */
    double ceiling;           /* km: 3 */
    double last_s;            /* s: 1500 */
    double landed[2];         /* keep arrivals landing in [from, to): all */
} atc_prep_opts;

void atc_prep_default(atc_prep_opts *o);

typedef struct atc_prep_report {
    size_t tracks;                        /* read */
    size_t landed[ATC_MAX_RUNWAYS];       /* kept, per runway */
    size_t not_arrival, go_around, too_short, outside;   /* outside: landed[] */
    size_t downwind;                      /* of those kept */
    double course[ATC_MAX_RUNWAYS];       /* as used: given or inferred */
    double radius;                        /* km: the cut's, given or derived */
    double join_km;                       /* where the median arrival joined
                                             its final; NAN unless derived */
    bool inferred[ATC_MAX_RUNWAYS];
} atc_prep_report;

/* Prepares tracks read in the east-north-up frame of rw[0]'s threshold
 * (atc_tracks_read with rw[0].thr): 1 to 4 above, into each track's
 * runway frame (track.runway), keeping only arrivals that land within
 * o->landed (the rest counted in outside; the radius is derived from
 * those kept).
 * Keeps the order of the tracks it keeps.  0, RWY_EINPUT when a course
 * must be inferred and no track comes low near the threshold (err says
 * so), or RWY_ENOMEM. */
int atc_tracks_prepare(atc_tracks *t, const atc_runway *rw, size_t nrw,
                       const atc_prep_opts *o, atc_prep_report *rep, char *err, size_t errlen);

/* The course tracks in r's east-north-up frame fly onto r (as a NAN
 * course is inferred above); NAN when none comes low near it. */
double atc_runway_infer_course(const atc_tracks *t, const atc_runway *r);

/* Turns tracks in the east-north-up frame of r's threshold into r's frame
 * (course known), headings along: for tracks that are not arrivals to
 * prepare, such as plans written back. */
void atc_tracks_turn(atc_tracks *t, const atc_runway *r);

/* Writes the plain track form, each track from its runway's frame
 * (rw[track.runway], or rw[0] past nrw): as atc_tracks_write. */
int atc_tracks_write_runways(FILE *f, const atc_tracks *t, const atc_runway *rw, size_t nrw);

#endif
