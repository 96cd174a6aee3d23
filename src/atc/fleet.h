/* fleet.h: planning flights among each other, as training and evaluation
 * both do.
 *
 * Flights whose time windows overlap, directly or through others, form a
 * group; a group is planned in start-time order, each flight against the
 * tracks already planned (J_space sees them).
 */
#ifndef ATC_FLEET_H
#define ATC_FLEET_H

#include <stddef.h>

#include "lattice.h"
#include "model.h"
#include "plan.h"
#include "track.h"

/* order[0..n) gets the tracks' indices by start time, group[i] the group
 * of order[i] (0, 1, ... in time), *ngroups their number.  0 or
 * RWY_ENOMEM. */
int atc_fleet_groups(const atc_tracks *t, size_t *order, size_t *group, size_t *ngroups);

/* How far around start and goal the guiding field reaches [km]: beyond
 * the longest downwind extension the demonstrations use. */
#define ATC_FIELD_MARGIN 25.0

/* Start and goal headings come from the chord over the track's first
 * and last ATC_CHORD_KM, not from single points. */
#define ATC_CHORD_KM 1.0

/* Plans from the first to the last point of `track` (start pose and time,
 * goal pose) against the model and the tracks others[0..n), and flies the
 * plan every dt seconds into *out (id and stream copied; free out->p).
 * info (may be NULL) gets the search's figures.  Returns as
 * atc_plan_find() (RWY_EFAIL also for a track without points); *out is
 * empty unless 0. */
int atc_fleet_fly(const atc_lattice *L, const atc_model *m, const atc_track *track,
                  const atc_track *const *others, size_t n, const atc_plan_opts *o,
                  double dt, atc_track *out, atc_plan *info);

/* Plans from pose a (at its time) to the goal box around b, as
 * atc_fleet_fly does; out->id and out->stream are kept from the caller
 * (set them first), the rest is the plan flown.  Same returns. */
int atc_fleet_plan(const atc_lattice *L, const atc_model *m, const atc_point *a,
                   const atc_point *b, const atc_track *const *others, size_t n,
                   const atc_plan_opts *o, double dt, atc_track *out, atc_plan *info);

/* A track's start and goal poses as the planner takes them: its first
 * and last points, headed along the chords of ATC_CHORD_KM.  n >= 1. */
void atc_fleet_ends(const atc_track *track, atc_point *a, atc_point *b);

#endif
