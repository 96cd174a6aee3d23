/* parallel.h: the ordered parallel map, the one place the libraries start
 * threads.
 *
 * Units 0 .. n-1 go in; each gives one result, and the results come out in
 * unit order on the calling thread, whatever the number of threads.  A
 * unit's result must depend only on its index (and on what the context
 * holds, read only), never on the worker or the order it ran in: then the
 * results are the same for any thread count.  Workers take units in
 * increasing order and never more than `window` ahead of the next one to
 * be delivered, so memory stays bounded however many units there are.
 *
 * Two ways to use it: rwy_par_map() blocks and calls emit for each result
 * in order; rwy_par_start() and rwy_par_poll() hand the results out one
 * at a time to a caller that keeps doing other work (a live view that
 * keeps drawing), with rwy_par_cancel() and rwy_par_finish() to end.
 *
 * Stopping: once *stop is set (by a signal handler, say; it is looked at
 * at least every 50 ms) or rwy_par_cancel() is called, no new unit starts;
 * the ones already running finish and are still delivered, in order, and
 * then RWY_ESTOP says so: every unit before the first one not delivered
 * was delivered.  A failing unit stops the map the same way, and its code
 * and message come back once the units before it are delivered.
 *
 * Ownership: the map owns the result slots.  Whatever a result points to
 * becomes the receiver's when it is delivered (to emit, or by a poll);
 * `discard` releases the results computed but never delivered.  A unit
 * that fails must leave its result owning nothing.
 *
 * Return values (error.h): 0, RWY_ESTOP, RWY_ENOMEM, RWY_EINVAL for a spec
 * without run, emit's non-zero return, or the failing unit's code with its
 * message in err; see each function.
 */
#ifndef RWY_PARALLEL_H
#define RWY_PARALLEL_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "error.h"

typedef struct rwy_par_spec {
    uint64_t n;                   /* units 0 .. n - 1 */
    unsigned threads;             /* workers (at most n are started); 0 or
                                     1: inline on the calling thread, none
                                     created */
    size_t window;                /* most units computed ahead of delivery;
                                     0: 4 threads + 8 */
    size_t result_size;           /* bytes of one result (zeroed for run) */
    void *ctx;                    /* given to every callback; shared by the
                                     workers, so read only (or locked) */
    /* Computes unit into result; 0, or a RWY_E* code with one line in err. */
    int (*run)(void *ctx, void *state, uint64_t unit, void *result, char *err,
               size_t errlen);
    /* Optional: a worker's own state (an engine to reuse, say), made on
     * its thread before its first unit and freed when it ends; a failure
     * is that unit's. */
    int (*state_new)(void *ctx, void **state, char *err, size_t errlen);
    void (*state_free)(void *ctx, void *state);
    /* Optional: frees what a result computed but never delivered owns. */
    void (*discard)(void *ctx, void *result);
    volatile sig_atomic_t *stop;  /* optional: once set, no new unit starts */
    bool background;              /* rwy_par_start with threads 1: one worker
                                     all the same, so that polls never
                                     compute (a live view's frames) */
} rwy_par_spec;

/* Receives the results in unit order on the calling thread (also the
 * place for progress); what the result points to is its to keep or free.
 * A non-zero return stops the map and is returned by it. */
typedef int (*rwy_par_emit)(void *ctx, uint64_t unit, const void *result);

/* Runs every unit and emits its result.  0 when all were emitted;
 * RWY_ESTOP when stopped; emit's non-zero return; RWY_ENOMEM or RWY_EINVAL
 * (no run function) with err; or the failing unit's code with its
 * message. */
int rwy_par_map(const rwy_par_spec *s, rwy_par_emit emit, void *emit_ctx, char *err,
                size_t errlen);

/* ---- without blocking ------------------------------------------------------ */

typedef struct rwy_par rwy_par;

/* Starts the workers (the spec is copied).  NULL with err when out of
 * memory or the spec has no run function. */
rwy_par *rwy_par_start(const rwy_par_spec *s, char *err, size_t errlen);

/* What rwy_par_poll() returns besides a negative code. */
enum { RWY_PAR_WAIT = 0, RWY_PAR_READY = 1, RWY_PAR_DONE = 2 };

/* The next result in unit order.  Waits up to timeout_s seconds (0: not
 * at all; negative: until something happens), then returns RWY_PAR_READY
 * with *unit and *result (the slot is valid until the next poll or
 * finish), RWY_PAR_WAIT when it is not ready yet, RWY_PAR_DONE when every
 * unit was delivered, RWY_ESTOP when stopped or cancelled, or the failing
 * unit's code with its message.  The last three repeat on later polls.
 * Without threads the unit is computed here, whatever the timeout. */
int rwy_par_poll(rwy_par *p, double timeout_s, uint64_t *unit, void **result, char *err,
                 size_t errlen);

/* No new unit starts; safe from any thread, not from a signal handler
 * (use the spec's stop flag there). */
void rwy_par_cancel(rwy_par *p);

/* Waits for the units still running, discards every result not
 * delivered and frees p (NULL is allowed).  Cancel first to end early. */
void rwy_par_finish(rwy_par *p);

#endif
