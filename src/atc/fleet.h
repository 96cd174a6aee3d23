/* fleet.h: planning flights among each other, as training and evaluation
 * both do.
 *
 * Flights of one runway whose time windows overlap, directly or through
 * others, form a group; a group is planned in start-time order, each flight against the
 * tracks already planned (J_space sees them).
 */
#ifndef ATC_FLEET_H
#define ATC_FLEET_H

#include <stdbool.h>
#include <stddef.h>

#include "field.h"
#include "lattice.h"
#include "model.h"
#include "plan.h"
#include "track.h"

/* order[0..n) gets the tracks' indices by runway and start time, group[i] the group
 * of order[i] (0, 1, ... in time), *ngroups their number.  0 or
 * RWY_ENOMEM. */
int atc_fleet_groups(const atc_tracks *t, size_t *order, size_t *group, size_t *ngroups);

/* How far around start and goal the guiding field reaches [km]: beyond
 * the longest downwind extension the demonstrations use. */
#define ATC_FIELD_MARGIN 25.0

/* Start and goal headings come from the chord over the track's first
 * and last ATC_CHORD_KM, not from single points. */
#define ATC_CHORD_KM 1.0

/* What a planner may keep between cost samples and between plans, each
 * giving the same plans bit for bit (tests/test_irl.c checks each
 * against none):
 *  - ATC_CACHE_ROUTE: the model's route map as an atc_route_index;
 *  - ATC_CACHE_FIELD: the guiding fields built (field.h), up to
 *    ATC_CACHE_FIELDS, reused for every plan whose box is theirs;
 *  - ATC_CACHE_SPACE: the others' positions per time sampled (model.h),
 *    within one plan;
 *  - ATC_CACHE_DUBINS: the heuristic's Dubins lengths (plan.h), one memo
 *    for each of up to ATC_CACHE_GOALS goals;
 *  - ATC_CACHE_PLANS: up to ATC_CACHE_PLANS_KEPT searches that met nobody (every
 *    J_space they asked for was 0), by start cell, goal, options and
 *    field, with where they sampled at each time (model.h,
 *    atc_space_rec).  A later search of the same key whose others all
 *    keep clear of those places at its own times would ask the same
 *    costs, so it is not run: its plan is the kept one, started later.
 *    Only for searches without a time budget or a deadline (the wall
 *    clock, or the start time, would change them);
 *  - ATC_CACHE_CELLS: J_route at the cost samples of each lattice cell
 *    expanded, ATC_CACHE_CELLS_KEPT cells (model.h, atc_route_memo; with
 *    ROUTE only, made on the first plan).
 * ROUTE, FIELD, PLANS and CELLS hold copies of the model: use them only
 * while it does not change (training changes it between flights: SPACE
 * and DUBINS).  The searches' memory is kept whatever `use` says.
 *
 * Ownership: the caller owns the cache, and one thread uses it at a
 * time; atc_fleet_cache_free() releases it. */
enum {
    ATC_CACHE_ROUTE = 1,
    ATC_CACHE_FIELD = 2,
    ATC_CACHE_SPACE = 4,
    ATC_CACHE_DUBINS = 8,
    ATC_CACHE_PLANS = 16,
    ATC_CACHE_CELLS = 32,
    ATC_CACHE_ALL = 63
};
#define ATC_CACHE_FIELDS 4
#define ATC_CACHE_GOALS 4
#define ATC_CACHE_PLANS_KEPT 8
#define ATC_CACHE_CELLS_KEPT ((size_t)1 << 18)

/* A search kept by ATC_CACHE_PLANS. */
typedef struct atc_kept_plan {
    bool used;
    atc_cell c0;                   /* the key: start cell, goal, options */
    atc_point goal;
    atc_plan_opts o;
    double field[8];               /* the field's box and goal box */
    int rc;                        /* the search's return */
    atc_plan plan;                 /* its plan (owned) and figures */
    atc_space_rec rec;             /* where it sampled (owned) */
} atc_kept_plan;

typedef struct atc_fleet_cache {
    unsigned use;
    const atc_model *m;
    bool have_route;               /* ROUTE and the map fits the index */
    atc_route_index route;
    atc_field field[ATC_CACHE_FIELDS];
    size_t next_field;             /* the slot the next build replaces */
    atc_space_memo space;
    atc_dubins_memo dubins[ATC_CACHE_GOALS];
    size_t next_goal;              /* the memo the next goal takes */
    atc_kept_plan kept[ATC_CACHE_PLANS_KEPT];
    size_t next_kept;              /* the slot the next search replaces */
    atc_space_rec rec;             /* the running search's */
    atc_plan_work work;            /* the searches' memory (always kept:
                                      it changes no result) */
    atc_route_memo cells;          /* CELLS, once made (cells.r set) */
    size_t field_builds;           /* fields built, for the tests */
    size_t searches, reused;       /* searches run, and plans reused
                                      instead of one (for the figures) */
} atc_fleet_cache;

/* For plans against m with the caches in `use`.  0 or RWY_ENOMEM (*c
 * then empty; free it all the same). */
int atc_fleet_cache_init(atc_fleet_cache *c, const atc_model *m, unsigned use);
void atc_fleet_cache_free(atc_fleet_cache *c);

/* Plans from the first to the last point of `track` (start pose and time,
 * goal pose) against the model and the tracks others[0..n), and flies the
 * plan every dt seconds into *out (id and stream copied; free out->p).
 * With sep > 0 the landings are sequenced as atc_fleet_plan() says, the
 * flight holding at its start when its slot is taken.  cache as for
 * atc_fleet_plan().  info (may be NULL) gets the search's figures.  Returns as
 * atc_plan_find() (RWY_EFAIL also for a track without points); *out is
 * empty unless 0. */
int atc_fleet_fly(atc_fleet_cache *cache, const atc_lattice *L, const atc_model *m,
                  const atc_track *track, const atc_track *const *others, size_t n,
                  const atc_plan_opts *o, double sep, double dt, atc_track *out,
                  atc_plan *info);

/* Landing slots.  The others' last points are their landings; a plan must
 * land at least sep seconds from each (sep 0: no rule).  When the search's
 * landing is in a taken slot, the flight holds at pose a (in a stack above
 * it: out->held, outside the airspace) until the landing would fall in the
 * first free slot after it, and is planned again from there, against the
 * others as they are then; after ATC_SLOT_REPLANS such plans the last is
 * flown later by what is still missing.  So each search is the paper's,
 * and the rule holds by construction.  With may_hold false (a flight
 * already on its way) a taken slot is RWY_EFAIL: it keeps what it had. */
#define ATC_SLOT_REPLANS 1

/* Plans from pose a (at its time) to the goal box around b, as
 * atc_fleet_fly does; out->id and out->stream are kept from the caller
 * (set them first), the rest is the plan flown.  info->expansions counts
 * every search.  cache (may be NULL: nothing kept) must be for m.  Same
 * returns. */
int atc_fleet_plan(atc_fleet_cache *cache, const atc_lattice *L, const atc_model *m,
                   const atc_point *a, const atc_point *b, const atc_track *const *others,
                   size_t n, const atc_plan_opts *o, double sep, bool may_hold, double dt,
                   atc_track *out, atc_plan *info);

/* The first time at or after t at least sep from each busy[0..n): not
 * strictly between busy - sep and busy + sep (as rounded). */
double atc_fleet_slot(const double *busy, size_t n, double sep, double t);

/* A track's start and goal poses as the planner takes them: its first
 * and last points, headed along the chords of ATC_CHORD_KM.  n >= 1. */
void atc_fleet_ends(const atc_track *track, atc_point *a, atc_point *b);

#endif
