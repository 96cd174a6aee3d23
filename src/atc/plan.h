/* plan.h: one aircraft's path on the lattice by ARA* (anytime repairing
 * A*, Likhachev, Gordon and Thrun 2003).
 *
 * From a start state (snapped to its cell) to a goal box around a final
 * state: |x - gx| <= tol_x, |y - gy| <= tol_y, |z - gz| <= tol_z,
 * |psi - gpsi| <= tol_psi, time not tested.  Time is part of a state's
 * identity (every primitive lasts 30 s), so a path may hold or loop to
 * meet a deadline or to keep clear of traffic.
 *
 * Edge cost = primitive length x (1 + J(child)), J >= 0 from the caller's
 * cost function at the child's cell centre and time (the learned route
 * and spacing costs; 0 gives shortest paths).
 *
 * Heuristics.  `bound`: primitives still needed to bring position, height
 * and heading into the goal box, each at most the table's largest step,
 * times the shortest primitive; consistent because J >= 0.  `dubins`
 * (the default guide): the larger of that and the Dubins length at the
 * 4 km turn radius to the goal pose, or the horizontal distance the
 * height change needs at 6 m/s; it steers the inflated passes well but
 * ignores the goal's tolerance, so the last pass (inflation 1) always
 * uses `bound` and its path is the lattice optimum.  Both are infinite
 * where the deadline cannot be met.
 *
 * Passes inflate the heuristic by eps0, then by eps_factor times the
 * last, while above 1, then 1.  The search stops when the last pass ends,
 * when the expansion bound or the time budget is spent (the best path so
 * far is returned), or when no state is left.
 */
#ifndef ATC_PLAN_H
#define ATC_PLAN_H

#include <stdbool.h>
#include <stddef.h>

#include "lattice.h"
#include "track.h"

typedef enum atc_guide { ATC_GUIDE_DUBINS = 0, ATC_GUIDE_BOUND } atc_guide;

typedef struct atc_plan_opts {
    double tol_x, tol_y, tol_z, tol_psi;  /* goal box half-widths [km, rad] */
    double eps0, eps_factor;
    double time_budget_s;                 /* wall clock; 0 = none */
    size_t max_expansions;                /* 0 = none */
    double deadline;                      /* latest arrival [s]; INFINITY = none */
    double z_floor;                       /* lowest height [km]; NAN = the
                                             lower of 0 and the goal box */
    atc_guide guide;
} atc_plan_opts;

/* 0.5, 0.5, 0.25 km, 0.125 rad; 4.0 x 0.8; 30 s; 200000 expansions; no
 * deadline; ground floor; Dubins guide. */
void atc_plan_default(atc_plan_opts *o);

/* J at a cell centre and time: >= 0, or negative / NaN for an error
 * (the search stops and returns ATC_PLAN_ECOST). */
typedef double (*atc_cost_fn)(void *ctx, double x, double y, double z, double psi, double t);

typedef struct atc_plan {
    atc_cell *cell;        /* n cells: the start's, then one per primitive */
    int *prim;             /* prim[i] leads from cell[i-1] to cell[i]; prim[0] = -1 */
    size_t n;
    double t0;             /* the start's time; cell i is at t0 + 30 i */
    double cost;
    double eps;            /* inflation of the last pass completed (1 = optimal) */
    bool optimal;
    size_t expansions, states, passes;
} atc_plan;

enum { ATC_PLAN_FOUND = 0, ATC_PLAN_NONE = 1, ATC_PLAN_ENOMEM = -1, ATC_PLAN_ECOST = -2 };

/* Fills *out (free with atc_plan_free, also after ATC_PLAN_NONE, which
 * leaves n = 0).  cost may be NULL (J = 0). */
int atc_plan_find(const atc_lattice *L, const atc_point *start, const atc_point *goal,
                  const atc_plan_opts *o, atc_cost_fn cost, void *ctx, atc_plan *out);
void atc_plan_free(atc_plan *p);

/* The heuristics at a cell and time, for the tests. */
double atc_plan_h_bound(const atc_lattice *L, atc_cell c, double t, const atc_point *goal,
                        const atc_plan_opts *o);
double atc_plan_h_dubins(const atc_lattice *L, atc_cell c, double t, const atc_point *goal,
                         const atc_plan_opts *o);

/* Whether a cell's centre lies in the goal box. */
bool atc_plan_in_goal(atc_cell c, const atc_point *goal, const atc_plan_opts *o);

/* The plan flown every dt seconds (from the start's centre), as a track
 * with the given id.  0, or -1 when out of memory. */
int atc_plan_track(const atc_lattice *L, const atc_plan *p, double dt, const char *id,
                   atc_track *out);

#endif
