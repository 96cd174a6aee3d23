/* engine.h: the merging simulation, advanced in steps.
 *
 * One engine is one replication.  Create it from parameters and a seed,
 * advance it to a time, read its aircraft and metrics, change parameters
 * between advances, advance again.  A batch run advances once to the
 * horizon; the live view advances in small chunks with an open horizon.
 * Arrivals and link changes are generated as time advances.
 *
 * Two evaluation strategies share everything but the search for a
 * holding aircraft's next clearance:
 *   RWY_ENGINE_STEP   the dt-stepped definition of doc/model.md, literally
 *                     (the oracle);
 *   RWY_ENGINE_EVENT  skips evaluations that provably fail (link down,
 *                     message surely cut by an outage, proposal in no open
 *                     window); equal to STEP in distribution, and equal
 *                     draw for draw whenever no message time is random.
 *
 * Ownership: the engine owns a copy of its parameters, its random streams
 * and every record.  Pointers from rwy_engine_aircraft() stay valid until
 * the next advance, reset, parameter change or free.  A script given to
 * rwy_engine_new_script() is not copied and must outlive the engine.
 *
 * Return values (error.h): functions returning int give 0 (RWY_OK) or a
 * negative RWY_E* code: RWY_ENOMEM, RWY_EINVAL for bad parameters or a
 * bad call, RWY_ESCRIPT when a script runs out of pilot delays, RWY_EGSL
 * when GSL cannot allocate a generator.  After RWY_ENOMEM an engine may be
 * half-way through a step: reset or free it.
 */
#ifndef RWY_ENGINE_H
#define RWY_ENGINE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "error.h"
#include "params.h"

typedef enum rwy_engine_kind {
    RWY_ENGINE_EVENT = 0,
    RWY_ENGINE_STEP = 1
} rwy_engine_kind;
const char *rwy_engine_kind_name(rwy_engine_kind k);

typedef enum rwy_stream {
    RWY_SI = 0, /* straight-in: already on final, slots never move */
    RWY_DW = 1  /* downwind: holds, turns 180 degrees, merges */
} rwy_stream;

typedef enum rwy_phase {
    RWY_PH_ENTERING, /* downwind, not yet abeam the merge point */
    RWY_PH_HOLDING,  /* downwind, abeam and not yet turning */
    RWY_PH_TURNING,  /* downwind, in the 180 degree turn */
    RWY_PH_FINAL,    /* straight-in, on final short of its slot */
    RWY_PH_LANDED    /* past its slot at the merge point (counted) */
} rwy_phase;
const char *rwy_phase_name(rwy_phase ph);

typedef struct rwy_aircraft {
    uint32_t id;        /* per stream, from 1, in entry order */
    rwy_stream stream;
    double t_entry;     /* downwind: abeam entry; straight-in: its slot */
    double t_clear;     /* evaluation that issued the final clearance; NAN until cleared */
    double t_turn;      /* start of the turn that merged: t_clear + eps + eta */
    double t_merge;     /* its slot at the merge point; NAN until cleared */
    double t_hold;      /* t_turn - t_entry; NAN until cleared */
    uint32_t attempts;  /* clearances issued (steps 1-2 passed), 0 for SI */
    bool immediate;     /* first evaluation at entry passed steps 1-4 */
    bool merged;        /* cleared: passed the final check; straight-in: always */
    uint8_t cls;        /* wake class (params.h's rwy_class_names); 0 without a fleet */
    double rot;         /* runway occupancy time [s]; 0 without --rot */
} rwy_aircraft;

/* The phase of a at time t (as far as the engine has advanced). */
rwy_phase rwy_aircraft_phase(const rwy_aircraft *a, double t);

/* Hand-built inputs for tests and replays: arrivals, link and pilot delays
 * given instead of drawn.  Message times are drawn as usual (use datalink,
 * or voice with tau-sd 0, for a fully determined run). */
typedef struct rwy_script {
    const double *si;      /* straight-in slot times, ascending */
    size_t n_si;
    const double *dw;      /* downwind entry times, ascending */
    size_t n_dw;
    const double *eta;     /* pilot delays of successive clearances, or NULL
                              to draw them */
    size_t n_eta;
    bool link_scripted;    /* false: link drawn from P_A as usual */
    bool link_up0;         /* state at 0 */
    const double *link_sw; /* switch times, ascending */
    size_t n_link_sw;
} rwy_script;

typedef struct rwy_engine rwy_engine;

/* NULL on failure, with a one-line reason in err. */
rwy_engine *rwy_engine_new(const rwy_params *p, rwy_engine_kind kind,
                           uint64_t seed, uint64_t rep, char *err,
                           size_t errlen);
rwy_engine *rwy_engine_new_script(const rwy_params *p, rwy_engine_kind kind,
                                  const rwy_script *script, char *err,
                                  size_t errlen);
void rwy_engine_free(rwy_engine *e);

/* Back to time 0 with the streams of (seed, rep); keeps parameters and
 * memory.  A scripted engine replays its script. */
int rwy_engine_reset(rwy_engine *e, uint64_t seed, uint64_t rep);

/* How the link is realised (link.h): the event engine draws it lazily,
 * only where it evaluates; the stepped oracle keeps its full history.
 * Full history lets rwy_engine_link_up() look back (the live view's strip)
 * and makes the two engines draw alike (tests).  Both have the same law.
 * Set before the first advance (the link is drawn again from its stream);
 * 0, or RWY_EINVAL after an advance. */
int rwy_engine_set_link_history(rwy_engine *e, bool full);

/* The same with new parameters (any of them), e.g. the next point of a
 * sweep on the same memory.  RWY_EINVAL with the reason in err when p is
 * not valid; the engine keeps its old parameters then. */
int rwy_engine_reset_params(rwy_engine *e, const rwy_params *p, uint64_t seed,
                            uint64_t rep, char *err, size_t errlen);

/* Advances to time t (finite, >= now).  Evaluations after the horizon are
 * never made: an aircraft still holding then stays unmerged. */
int rwy_engine_advance(rwy_engine *e, double t);
double rwy_engine_now(const rwy_engine *e);

/* New parameters from now on.  What has happened stays; what is drawn from
 * now on follows p: the next downwind entry, straight-in slots beyond the
 * visible part of final (T_base + 2 T_sep ahead), the rest of the current
 * link period (memoryless, so exact), message times and pilot delays.
 * Horizon, dt, T_sep and T_base cannot change mid-run (RWY_EINVAL, with the
 * reason in err); reset for those. */
int rwy_engine_set_params(rwy_engine *e, const rwy_params *p, char *err,
                          size_t errlen);
const rwy_params *rwy_engine_params(const rwy_engine *e);
rwy_engine_kind rwy_engine_kind_of(const rwy_engine *e);

/* Aircraft known so far, per stream, in entry order (i from 0). */
size_t rwy_engine_count(const rwy_engine *e, rwy_stream s);
const rwy_aircraft *rwy_engine_aircraft(const rwy_engine *e, rwy_stream s,
                                        size_t i);

/* Link state at t, for t within the last 600 s before now or later
 * (generating as needed) with full history; with a lazy link for t at or
 * after the last time asked (by the engine or here), and each query is a
 * draw.  1 up, 0 down, or RWY_ENOMEM, or RWY_EINVAL for a t before that. */
int rwy_engine_link_up(rwy_engine *e, double t);
/* The same with the end of the period holding t (INFINITY if none): 0 or
 * one of those codes. */
int rwy_engine_link_period(rwy_engine *e, double t, bool *up, double *end);

/* What happens inside an advance, for a live view.  MESSAGE: a link check
 * at t of a message of length tau (the step engine makes one per
 * evaluation; the event engine only those whose outcome is not certain
 * beforehand, so its stream is sparser); CLEARED: a clearance issued at t
 * (the turn follows at t_turn); FINAL_FAIL: its final check failed;
 * MERGED: it passed, merging at t_merge. */
typedef enum rwy_event_kind {
    RWY_EV_MESSAGE,
    RWY_EV_CLEARED,
    RWY_EV_FINAL_FAIL,
    RWY_EV_MERGED
} rwy_event_kind;

typedef struct rwy_event {
    rwy_event_kind kind;
    double t;            /* evaluation time */
    uint32_t dw_id;      /* the downwind aircraft */
    double tau;          /* MESSAGE: its length */
    bool ok;             /* MESSAGE: got through */
    double t_turn, t_merge;
} rwy_event;

typedef void (*rwy_observer)(void *ctx, const rwy_event *ev);

/* Calls fn for every event from now on (NULL: none); it must not call the
 * engine back. */
void rwy_engine_set_observer(rwy_engine *e, rwy_observer fn, void *ctx);

/* Batches of one long steady-state replication (replicate.h). */
#define RWY_SS_BATCHES 10

/* Metrics of doc/model.md over (t_from, t_to]: throughput counts straight-in
 * slots and downwind merges in the interval, the immediate-turn fraction
 * and mean holding time take downwind aircraft that entered, or merged, in
 * it.  A batch replication is (0, T]. */
typedef struct rwy_metrics {
    double t_from, t_to;
    uint64_t n_si;         /* straight-in slots in the interval */
    uint64_t n_downwind;   /* downwind entries in the interval */
    uint64_t n_merged;     /* downwind merges in the interval */
    uint64_t n_immediate;  /* immediate turns among those entries */
    double sum_hold;       /* of the merged */
    uint64_t n_open;       /* downwind entries in the interval still holding at
                              its end (not merged, or merging after it) */
    double sum_open;       /* their holding so far at the interval's end */
    /* steady state (replicate.h, with a warmup or drain; NAN otherwise):
     * holding of the downwind aircraft entering in the interval that have
     * merged, their mean and quantiles, and the means of those entering in
     * its first and second halves (a growing queue shows as a rise) */
    bool ss_on;            /* computed: a warmup or drain was asked for */
    uint64_t ss_n;
    double ss_hold, ss_p50, ss_p90, ss_p95, ss_max, ss_first, ss_second;
    bool ss_drain;         /* the run was drained */
    uint64_t ss_open;      /* of those entering in the interval, not merged
                              at the run's end (with a drain: its cap of
                              horizons reached, the queue never emptied) */
    uint64_t ss_stuck;     /* of those entering in its first half, still
                              holding at T: each waited over half of it */
    /* the mean holding of the merged among those entering in each tenth
     * of the interval (NAN where none merged): one long replication's
     * batch means (replicate.h) */
    double ss_bm[RWY_SS_BATCHES];
    /* by wake class (the index of the table; all of class 0 without a
     * fleet), the counts above split: straight-in landings, downwind
     * entries, merges, immediate turns and the merged ones' holding; and
     * the population of the mean holding (c_hn, c_hs: the merged, or with
     * a warmup or drain the steady state's, entering in the interval) */
    uint32_t c_si[RWY_NCLASS], c_dw[RWY_NCLASS], c_merged[RWY_NCLASS]; /* a replication */
    uint32_t c_imm[RWY_NCLASS], c_hn[RWY_NCLASS];                       /* holds < 2e6 */
    double c_sum[RWY_NCLASS], c_hs[RWY_NCLASS];
    double throughput;     /* (n_si + n_merged) per hour */
    double immediate_fraction; /* NAN when no downwind aircraft entered */
    double mean_hold;          /* NAN when none counted: the merged in the
                                  interval, or with a warmup or drain those
                                  entering in it that merged (replicate.h) */
} rwy_metrics;

void rwy_engine_metrics(const rwy_engine *e, double t_from, double t_to,
                        rwy_metrics *m);
/* The same from aircraft one at a time (a trace's): m zeroed but for
 * t_from, t_to; count each aircraft, then finish for the rates. */
void rwy_metrics_count(rwy_metrics *m, const rwy_aircraft *a);
void rwy_metrics_finish(rwy_metrics *m);

#endif
