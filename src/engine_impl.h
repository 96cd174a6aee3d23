/* engine_impl.h: the engine's state, shared by engine.c (arrivals, records,
 * the clearance of steps 3-4) and the two searches engine_step.c and
 * engine_event.c (steps 1-2).  Private to the model library. */
#ifndef RWY_ENGINE_IMPL_H
#define RWY_ENGINE_IMPL_H

#include <gsl/gsl_rng.h>

#include "engine.h"
#include "link.h"
#include "rng.h"
#include "sched.h"

typedef struct acvec {
    rwy_aircraft *v;
    size_t n, cap;
} acvec;

/* One arrival stream: a shifted Poisson process H = T_sep + Exp(Lambda),
 * or a script.  The next arrival is max(last + T_sep, floor) + Exp(Lambda):
 * floor is where a rate change took effect (memorylessness makes that the
 * process continued with the new rate), -INF otherwise. */
typedef struct arrivals {
    acvec ac;
    double rate;        /* [1/s] */
    double last;        /* last arrival (0 before the first) */
    double floor;
    double cap;         /* no arrival after this */
    bool done;
    bool scripted;      /* arrivals come from script[], not the rate */
    const double *script;
    size_t nscript, script_pos;
    /* a fleet: the classes' cumulative shares, the last arrival's lander;
     * without one every arrival is of class `only` */
    bool fleet;
    double cum[RWY_NCLASS];
    int ncls;                      /* the wake table's classes */
    uint8_t only;
    rwy_lander last_who;
} arrivals;

struct rwy_engine {
    rwy_params p;
    rwy_engine_kind kind;
    const rwy_script *script;
    size_t eta_pos;
    gsl_rng *rng[RWY_RNG_NSTREAMS];
    gsl_rng *rng_x[RWY_RNG_X_N];   /* classes and occupancy, when used */
    rwy_truncnorm rot;             /* occupancy's law, when rot_on ... */
    bool rot_on;
    bool rot_each;                 /* ... or a law per class (rot_has) */
    rwy_truncnorm rot_cls[RWY_NCLASS];
    bool rot_has[RWY_NCLASS];

    /* derived from p */
    rwy_truncnorm tau;
    double tau_lo, tau_hi; /* support of tau_msg */
    double c_nom;          /* E[eps] + E[eta] + T_base */
    /* by class: the proposal's and the merge's lead over the evaluation
     * and the turn, to the slot (pairs.h: a slot is the merge plus the
     * class's offset) */
    double c_nom_cls[RWY_NCLASS], tbase_cls[RWY_NCLASS];
    double vis;            /* visible part of final: T_base + 2 T_sep */
    double inv_dt;         /* 1 / dt: estimates only, the grid's own
                              expression decides */

    double now;
    rwy_sched sched;
    rwy_link link;
    arrivals si, dw;

    /* the downwind aircraft being evaluated: dw.ac.v[cur] */
    size_t cur;
    bool cur_started;
    bool cur_at_entry;     /* its first evaluation was at its entry */
    double base;           /* evaluation times are base + n dt */
    uint64_t n;
    double prev_turn;      /* turn of aircraft cur - 1; -INF for the first */

    rwy_observer observer;
    void *observer_ctx;

    uint64_t seed, rep;    /* the streams' key */
    bool derived;          /* the fields derived from p are its */
    bool link_full;        /* the link's full history, not lazy */
};

/* Who lands as an aircraft: its class and occupancy. */
static inline rwy_lander rwy_lander_of(const rwy_aircraft *a)
{
    return (rwy_lander){ a->cls, a->rot };
}

/* Reports an event to the observer, if any. */
static inline void rwy_engine_emit(rwy_engine *e, rwy_event ev)
{
    if (e->observer) {
        ev.dw_id = e->dw.ac.v[e->cur].id;
        e->observer(e->observer_ctx, &ev);
    }
}

/* Evaluation time n of the current grid: the one expression both searches
 * use, so they agree to the last bit. */
static inline double rwy_grid_time(const rwy_engine *e, uint64_t n)
{
    return e->base + (double)n * e->p.dt;
}

/* Straight-in slots generated until one lies beyond x (or none will).
 * 0 or RWY_ENOMEM. */
int rwy_engine_si_ensure(rwy_engine *e, double x);

/* Message time of one evaluation (0 for datalink). */
double rwy_engine_draw_tau(rwy_engine *e);

/* Steps 3-4 for the current aircraft at evaluation time t, whose message
 * took tau (NaN: not drawn, as the event engine skips the draw where any
 * tau would pass; drawn here when the clearance waits for it): draws the
 * pilot delay, turns, checks the merge.  1 merged; 0 final check failed (the
 * grid restarts at the turn time); negative on error. */
int rwy_engine_clear(rwy_engine *e, double t, double tau);

/* The searches: evaluate the current aircraft up to time limit.
 * 1 cleared and merged, 0 next evaluation lies after limit, negative on
 * error. */
int rwy_search_step(rwy_engine *e, double limit);
int rwy_search_event(rwy_engine *e, double limit);

#endif
