/* sched.h: the landing schedule S and the gap rule of doc/model.md.
 *
 * S holds slot times at the merge point, ascending: straight-in slots and
 * the merges of downwind aircraft.  A time x is open when its neighbours
 * S_k <= x < S_{k+1} satisfy S_k + T_sep <= x <= S_{k+1} - T_sep; a missing
 * neighbour (before the first slot, after the last) imposes nothing.  The
 * owner of a rwy_sched owns its storage; rwy_sched_free() releases it.
 */
#ifndef RWY_SCHED_H
#define RWY_SCHED_H

#include <stdbool.h>
#include <stddef.h>

#include "dvec.h"
#include "error.h"

typedef struct rwy_sched {
    dvec s;
    double tsep;
} rwy_sched;

void rwy_sched_init(rwy_sched *s, double tsep);
void rwy_sched_free(rwy_sched *s);
void rwy_sched_clear(rwy_sched *s);

/* 0 or RWY_ENOMEM. */
int rwy_sched_insert(rwy_sched *s, double t);

/* The gap rule at x. */
bool rwy_sched_open(const rwy_sched *s, double x);

/* For x not open: the start of the first window after x, i.e. a y > x such
 * that no time in (x, y) is open.  When the slots end first, the window
 * after the last slot, S_last + T_sep: exact if no slot is added later,
 * a lower bound otherwise.  For x open, x itself. */
double rwy_sched_next_open(const rwy_sched *s, double x);

/* Slots at or before t. */
size_t rwy_sched_count_le(const rwy_sched *s, double t);

#endif
