/* demo.h: labelled synthetic demonstrations of human vectoring onto one
 * runway, for the tests and the default demo (no outside data needed).
 *
 * The runway's threshold is the origin and landing is southbound: final
 * runs down the north axis (x = 0).  Straight-in aircraft fly final from
 * 22 km out on a 3 degree glide.  Downwind aircraft enter 14 km south,
 * 8 km east, fly north on the downwind leg, turn left through 180 degrees
 * at the 4 km radius of the planner's slowest turn onto final, and land;
 * the controller extends each one's downwind (turn point 3 to 15 km north
 * of the threshold) just enough that it lands at least `sep_s` after
 * every aircraft already sequenced.  Speeds vary by flight (0.09 to
 * 0.11 km/s), positions carry smooth noise.  Ids are "SI-0001" or
 * "DW-0002", so the stream is part of the track.
 */
#ifndef ATC_DEMO_H
#define ATC_DEMO_H

#include <stdint.h>

#include "track.h"

typedef struct atc_demo_opts {
    size_t flights;      /* alternately downwind and straight-in */
    uint64_t seed;
    double gap_s;        /* entry spacing within a stream: gap_s + Exp(mean) */
    double mean_gap_s;
    double sep_s;        /* landing separation the controller keeps */
    double dt;           /* point spacing of the tracks [s] */
    double noise_km;     /* standard deviation of the lateral noise */
    double turn_km;      /* every downwind flight turns here (3 to 15 km
                            north), ignoring the traffic; NAN: the
                            controller decides */
} atc_demo_opts;

void atc_demo_default(atc_demo_opts *o);

/* 0 or RWY_ENOMEM.  The turn points are in *y_turn (one per downwind
 * flight, NAN for straight-in) when it is not NULL. */
int atc_demo_generate(const atc_demo_opts *o, atc_tracks *out, double **y_turn);

#endif
