/* eval.h: the planner against the demonstrations, flight by flight and
 * group by group (the paper's per-group comparison).
 *
 * Each group of overlapping flights is planned as training plans it (in
 * start order, each against the plans before it), with a fixed model,
 * and its landings sequenced `sep` apart (a flight holding at its start
 * until its slot is free; fleet.h), the earlier groups' landings that
 * holds pushed into its time included.
 * Per flight, for the demonstration and the plan alike:
 *   landing   the time of the last point;
 *   length    the path flown, and a hold's time at the planner's speed;
 *   holding   (downwind flights) the length flown beyond the shortest
 *             downwind-to-final path: the Dubins path at the 4 km radius
 *             from the first pose to the pose `final_km` before the end
 *             along the final heading, plus final_km (0 when the
 *             flight is shorter still, by a tighter turn or noise);
 *   immediate holding below `immediate_km`;
 * and the gap between plan and demonstration (atc_track_gap).  A group's
 * throughput is its flights over the time from its first entry to its
 * last landing, per hour (over all groups: all flights over the sum of
 * the windows); the plan's is NAN unless every flight of it was planned.  Flights are downwind or straight-in by their
 * id (SI-, DW-) or, failing that, by turning through more than 135
 * degrees.
 */
#ifndef ATC_EVAL_H
#define ATC_EVAL_H

#include <stdbool.h>
#include <stddef.h>

#include "model.h"
#include "plan.h"
#include "track.h"

typedef struct atc_eval_opts {
    atc_plan_opts plan;     /* time budget 0, 50000 expansions */
    double dt;              /* plans flown every dt s: 1 */
    double final_km;        /* 3 */
    double immediate_km;    /* 1 */
    double sep;             /* s between the group's landings, a rule (fleet.h);
                               0 for none: 64 */
    bool no_cache;          /* plan without fleet.h's caches: the same
                               plans, slower (for the tests and bench): false */
} atc_eval_opts;

void atc_eval_default(atc_eval_opts *o);

typedef struct atc_eval_flight {
    char id[ATC_ID_LEN];
    atc_stream stream;
    size_t group;
    bool planned;
    double entry;                       /* s */
    double landing[2];                  /* demonstration, plan */
    double length[2], holding[2];       /* km; holding NAN for straight-in */
    double gap;                         /* km, NAN when not planned */
    double held;                        /* s the plan holds at its start */
    size_t expansions;
} atc_eval_flight;

typedef struct atc_eval_group {
    size_t group, flights, planned, downwind;
    double window[2];                   /* s from first entry to last landing */
    double throughput[2];               /* /h, demonstration and plan */
    double immediate[2];                /* fraction of downwind flights */
    double holding[2];                  /* mean km over downwind flights */
    double gap;                         /* mean km */
    double closest[2];                  /* s between landings, least; NAN
                                           with fewer than 2 */
    size_t close[2];                    /* pairs of landings under sep */
} atc_eval_group;

typedef struct atc_eval {
    atc_eval_flight *flight;            /* in start order */
    size_t n;
    atc_eval_group *group;              /* then one more: all flights */
    size_t ngroups;
    atc_tracks plans;                   /* the planned tracks, same order;
                                           empty (n = 0) where none found */
} atc_eval;

/* The stream of a track: its label, or by how far it turns. */
atc_stream atc_eval_stream(const atc_track *t);

/* The medoid of a stream's tracks (of 2 points or more): the one whose
 * mean gap (atc_track_gap) to the others is least, the earliest at a tie;
 * NULL when the stream has none.  A typical path, where the earliest
 * flight may be an odd one (a gap in the radar bridged straight).
 * Quadratic in the tracks. */
const atc_track *atc_eval_medoid(const atc_tracks *t, atc_stream s);

/* The shortest downwind-to-final path of a track [km]. */
double atc_eval_shortest(const atc_track *t, double final_km);

/* Plans and measures; 0, or RWY_ENOMEM, RWY_EGSL (densifying a track) or
 * RWY_EINVAL (a failing cost) with a reason in err.  A flight without a
 * plan is not an error.  Free with atc_eval_free. */
int atc_eval_run(const atc_model *m, const atc_tracks *demos, const atc_eval_opts *o,
                 atc_eval *out, char *err, size_t errlen);
void atc_eval_free(atc_eval *e);

#endif
