/* sched.h: the landing schedule S and the gap rule of doc/model.md.
 *
 * S holds slot times at the merge point, ascending: straight-in slots and
 * the merges of downwind aircraft, each with who lands there (its wake
 * class and runway occupancy time).  A time x is open to an aircraft of
 * class c and occupancy r when its neighbours S_k <= x < S_{k+1} satisfy
 * S_k + sep(k, c) <= x <= S_{k+1} - sep(c, k + 1), where the separation
 * behind a leader is max(T_mu(leader, trailer), the leader's occupancy);
 * a missing neighbour (before the first slot, after the last) imposes
 * nothing.  With one class whose T_mu is T_sep and no occupancy (the
 * paper's model, the functions without _as), sep is T_sep throughout.
 * The owner of a rwy_sched owns its storage; rwy_sched_free() releases it.
 */
#ifndef RWY_SCHED_H
#define RWY_SCHED_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "dvec.h"
#include "error.h"

#include "params.h"

/* Who lands in a slot. */
typedef struct rwy_lander {
    uint8_t cls;        /* wake class, 0 .. RWY_NCLASS - 1 */
    double rot;         /* runway occupancy time [s]; 0 for none */
} rwy_lander;

typedef struct rwy_sched {
    dvec s;
    rwy_lander *who;    /* aligned with s */
    size_t who_cap;
    size_t head;        /* slots before it are forgotten */
    size_t hint;        /* where the last search ended: query times mostly
                           creep forward, so the next one starts there */
    double mu[RWY_NCLASS][RWY_NCLASS];   /* T_mu [leader][trailer] [s] */
} rwy_sched;

/* One class: every T_mu is tsep. */
void rwy_sched_init(rwy_sched *s, double tsep);
void rwy_sched_set_mu(rwy_sched *s, const double mu[RWY_NCLASS][RWY_NCLASS]);
void rwy_sched_free(rwy_sched *s);
void rwy_sched_clear(rwy_sched *s);

/* The separation behind leader a of trailer b [s]. */
double rwy_sched_sep(const rwy_sched *s, rwy_lander a, rwy_lander b);

/* 0 or RWY_ENOMEM.  Equal times keep their order of insertion.  t must
 * not lie before the last forget point. */
int rwy_sched_insert_as(rwy_sched *s, double t, rwy_lander who);
int rwy_sched_insert(rwy_sched *s, double t);

/* The gap rule at x for who.  (Searches move the hint: not const.) */
bool rwy_sched_open_as(rwy_sched *s, double x, rwy_lander who);
bool rwy_sched_open(rwy_sched *s, double x);

/* For x not open: the start of the first window after x, i.e. a y > x such
 * that no time in (x, y) is open.  When the slots end first, the window
 * after the last slot: exact if no slot is added later, a lower bound
 * otherwise.  For x open, x itself. */
double rwy_sched_next_open_as(rwy_sched *s, double x, rwy_lander who);
double rwy_sched_next_open(rwy_sched *s, double x);

/* Slots at or before t, of those not forgotten. */
size_t rwy_sched_count_le(rwy_sched *s, double t);

/* No query, insertion or window will lie before t again: every slot
 * before the last one at or before t is dropped, so that searches and
 * insertions cost the same at any horizon. */
void rwy_sched_forget(rwy_sched *s, double t);

#endif
