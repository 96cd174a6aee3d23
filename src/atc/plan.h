/* plan.h: one aircraft's path on the lattice by ARA* (anytime repairing
 * A*, Likhachev, Gordon and Thrun 2003; doc/autoatc.md, "Search").
 *
 * From a start state (snapped to its cell) to a goal box around a final
 * state: |x - gx| <= tol_x, |y - gy| <= tol_y, |z - gz| <= tol_z,
 * |psi - gpsi| <= tol_psi, time not tested.  The box is tested at every
 * cost sample (every 5 s) along a primitive, and a path ends at the
 * first inside: with 3 km primitives and a 1 km box, testing only their
 * ends would make the path's length a multiple of 3 km, so a straight-in
 * flight would have to weave to fit.  Time is part of a state's
 * identity (every primitive lasts 30 s), so a path may hold or loop to
 * meet a deadline or to keep clear of traffic.
 *
 * Edge cost = primitive length x (1 + mean J), J >= 0 from the caller's
 * cost function at ATC_COST_SAMPLES points along the primitive, the last
 * the child's cell centre, each at its own time (the learned route and
 * spacing costs; J = 0 gives shortest paths).  Sampling along, not only
 * at the child as the reference does, makes the cost the line integral of
 * J that training's visit counts are the gradient of, and stops a 3 km
 * primitive from hopping over a costly cell.
 *
 * Heuristics.  `bound`: the length still needed to bring position,
 * height and heading into the goal box at the lattice's fastest rates, in
 * units of the shortest primitive; consistent because J >= 0.  `dubins`
 * (the default guide): the larger of that and the Dubins length at the
 * 4 km turn radius to the goal pose, or the horizontal distance the
 * height change needs at 6 m/s; it steers the inflated passes well but
 * ignores the goal's tolerance, so the last pass (inflation 1) always
 * uses `bound` and its path is the lattice optimum.  The cost may add a
 * guide of its own (an estimate of the cost to go from x, y, such as a
 * cost-weighted distance over J's map), which the inflated passes take
 * when larger.  Both are infinite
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
#include <stdint.h>

#include "../error.h"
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

/* The caller's cost.  j: J at a point and time, >= 0, or negative / NaN
 * for an error (the search stops and returns RWY_EINVAL).  guide (may
 * be NULL): an estimated cost to go from (x, y), NAN where it has none. */
/* Dubins lengths from cells (by x, y and heading) to one goal pose, kept
 * by the caller between searches: the flights of a stream search much
 * the same cells towards the same goal.  A search whose goal is another
 * forgets them first.  Owned by the caller, one thread at a time. */
typedef struct atc_dubins_slot {
    uint64_t key;          /* packed cell, 0 empty */
    double d;
} atc_dubins_slot;

typedef struct atc_dubins_memo {
    double gx, gy, gpsi;   /* the goal */
    atc_dubins_slot *slot;
    size_t n, cap;
} atc_dubins_memo;

void atc_dubins_memo_init(atc_dubins_memo *m);
void atc_dubins_memo_free(atc_dubins_memo *m);
/* Whether the memo holds lengths to this goal's pose. */
bool atc_dubins_memo_for(const atc_dubins_memo *m, const atc_point *goal);

/* A search's memory (its states, table, OPEN and INCONS), kept by the
 * caller between searches so that each does not grow it anew: a search's
 * result does not depend on it.  Owned by the caller, one thread at a
 * time; zeroed it is empty. */
typedef struct atc_plan_slot {
    uint64_t key;          /* the state packed */
    uint32_t id;           /* its index in the pool */
    uint32_t gen;          /* the search that wrote it */
} atc_plan_slot;

typedef struct atc_plan_work {
    void *pool;
    size_t cap;
    atc_plan_slot *table;
    size_t tcap;
    uint32_t gen;
    uint32_t *heap;
    double *key;
    size_t hcap, kcap;
    uint32_t *incons;
    size_t icap;
} atc_plan_work;

void atc_plan_work_free(atc_plan_work *w);

typedef struct atc_cost {
    double (*j)(void *ctx, double x, double y, double z, double psi, double t);
    double (*guide)(void *ctx, double x, double y);
    void *ctx;
    atc_dubins_memo *dubins;   /* may be NULL: each length computed */
    atc_plan_work *work;       /* may be NULL: the search's own */
    /* may be NULL: told before each expansion where its cost samples will
     * be (within rxy along x and y, rz in height, of a cell's centre) */
    void (*focus)(void *ctx, double x, double y, double z, double rxy, double rz);
    /* may be NULL: J in two parts, J = route + space, route not depending
     * on time: route fills J's route part at every cost sample of the
     * primitives from a cell (false when it cannot; j is asked then),
     * space gives the rest at a point and time.  The same J as j. */
    bool (*route)(void *ctx, atc_cell c, double r[ATC_NPRIM][ATC_COST_SAMPLES]);
    double (*space)(void *ctx, double x, double y, double z, double t);
} atc_cost;

typedef struct atc_plan {
    atc_cell *cell;        /* n cells: the start's, then one per primitive;
                              the last is where the goal is met */
    int *prim;             /* prim[i] leads from cell[i-1] to cell[i]; prim[0] = -1 */
    size_t n;
    double frac;           /* of the last primitive flown (a path ends where
                              it meets the goal, at a cost sample) */
    double t0, t1;         /* start and arrival; cell i < n-1 is at t0 + 30 i */
    double dur;            /* t1 = t0 + dur, as computed: the same plan
                              started later arrives dur after */
    double cost;
    double eps;            /* inflation of the last pass completed (1 = optimal) */
    bool optimal;
    size_t expansions, states, passes;
} atc_plan;

/* Fills *out (free with atc_plan_free, whatever the result).  cost may be
 * NULL (J = 0).  0 when a path was found; RWY_EFAIL when none was, within
 * the bounds (n = 0; the figures of the search are kept); RWY_ENOMEM; or
 * RWY_EINVAL when the cost returned a negative or NaN J (a bug in the
 * caller's cost). */
int atc_plan_find(const atc_lattice *L, const atc_point *start, const atc_point *goal,
                  const atc_plan_opts *o, const atc_cost *cost, atc_plan *out);

/* The time of cost sample i (0 .. ATC_COST_SAMPLES - 1) of a primitive
 * from a state at `depth` of a search started at t0, as the search
 * computes it (so that a cache can ask the others where they are then). */
static inline double atc_plan_sample_time(double t0, uint32_t depth, int i)
{
    return (t0 + depth * ATC_PRIM_S) + ATC_PRIM_S * (i + 1) / ATC_COST_SAMPLES;
}

/* The cost of the first `upto` cost samples (ATC_COST_SAMPLES: all) of
 * primitive k from cell c starting at time t: upto/ATC_COST_SAMPLES of its
 * length x (1 + mean J over them).  0 and *g, or RWY_EINVAL when the cost
 * fails. */
int atc_plan_edge(const atc_lattice *L, const atc_cost *cost, atc_cell c, int k, double t,
                  int upto, double *g);

/* The first cost sample of primitive k from c (started at t) inside the
 * goal box, at or above z_floor and by the deadline; -1 when none. */
int atc_plan_goal_sample(const atc_lattice *L, atc_cell c, int k, double t,
                         const atc_point *g, const atc_plan_opts *o, double z_floor);
void atc_plan_free(atc_plan *p);

/* The heuristics at a cell and time, for the tests. */
double atc_plan_h_bound(const atc_lattice *L, atc_cell c, double t, const atc_point *goal,
                        const atc_plan_opts *o);
double atc_plan_h_dubins(const atc_lattice *L, atc_cell c, double t, const atc_point *goal,
                         const atc_plan_opts *o, const atc_cost *cost);

/* Whether a point, or a cell's centre, lies in the goal box. */
bool atc_plan_in_goal_at(double x, double y, double z, double psi, const atc_point *g,
                         const atc_plan_opts *o);
bool atc_plan_in_goal(atc_cell c, const atc_point *goal, const atc_plan_opts *o);

/* The plan flown every dt seconds (from the start's centre), as a track
 * with the given id.  0 or RWY_ENOMEM. */
int atc_plan_track(const atc_lattice *L, const atc_plan *p, double dt, const char *id,
                   atc_track *out);

#endif
