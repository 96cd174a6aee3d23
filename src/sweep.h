/* sweep.h: Monte Carlo sweeps over arrival rates, modes and P_A.
 *
 * A sweep has points (the paper's log-uniform samples of (Lambda_SI,
 * Lambda_DW), or the nodes of a grid in (beta_SI, beta_DW)), `reps`
 * replications per point, and for each replication one row per mode and
 * P_A.  A unit is one (point, replication); its rows run on the streams of
 * replication point * reps + rep, the same for every mode and P_A (common
 * random numbers: differences between modes and P_A are paired).
 *
 * Rows are numbered unit-major, then mode, then P_A, in the order given;
 * rwy_sweep_execute() hands complete units to its caller in that order
 * whatever the thread count, so output written from it is identical for
 * any number of threads or processes.
 *
 * Ownership: rwy_sweep_init() allocates the point table that
 * rwy_sweep_free() releases; everything else is plain data.
 */
#ifndef RWY_SWEEP_H
#define RWY_SWEEP_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "engine.h"

#define RWY_SWEEP_MAX_PA 32
/* What a whole sweep may hold (rwy_sweep_init refuses more): rows of the
 * file (about 2.4 GB of CSV), and aircraft simulated (hours of work). */
#define RWY_SWEEP_MAX_ROWS 2e7
#define RWY_SWEEP_MAX_AIRCRAFT 2e9

typedef enum rwy_design_kind {
    RWY_DESIGN_LOGUNIFORM = 0, /* Lambda pairs log-uniform on [lo, hi] */
    RWY_DESIGN_GRID = 1        /* a regular grid in beta_SI x beta_DW */
} rwy_design_kind;

typedef struct rwy_design {
    rwy_design_kind kind;
    uint64_t samples;               /* log-uniform: number of pairs */
    double lambda_lo, lambda_hi;    /* log-uniform range [1/h] */
    double si_lo, si_hi, si_step;   /* grid in beta_SI [1/h] */
    double dw_lo, dw_hi, dw_step;   /* grid in beta_DW [1/h] */
    uint64_t reps;                  /* replications per point */
    size_t n_modes;
    rwy_mode modes[2];
    size_t n_pa;
    double pa[RWY_SWEEP_MAX_PA];
} rwy_design;

/* The paper's design: 20,000 log-uniform samples on [1, 3000] /h, one
 * replication each, voice and datalink, P_A 1, 0.9, ..., 0.5; grid
 * 2..56 /h in steps of 2 when the kind is switched to grid. */
void rwy_design_default(rwy_design *d);

typedef struct rwy_sweep {
    rwy_design d;
    rwy_params base;        /* every other parameter */
    rwy_engine_kind engine;
    uint64_t seed;
    uint64_t n_points;
    double *lambda_si;      /* per point [1/h] */
    double *lambda_dw;
    double *beta_si;        /* per point [1/h]: the grid's own values, so */
    double *beta_dw;        /* they bin where they were asked for */
    uint64_t n_units;       /* n_points * reps */
    size_t rows_per_unit;   /* n_modes * n_pa */
} rwy_sweep;

typedef struct rwy_sweep_row {
    uint64_t point, rep;
    double lambda_si, lambda_dw;   /* [1/h] */
    double beta_si, beta_dw;       /* [1/h] */
    rwy_mode mode;
    double pa;
    rwy_metrics m;
} rwy_sweep_row;

/* Resolves the design into points and checks it, with every row's
 * parameters.  0, or RWY_EINVAL, RWY_ENOMEM or RWY_EGSL (no generator
 * for the design) with a reason in err. */
int rwy_sweep_init(rwy_sweep *s, const rwy_design *d, const rwy_params *base,
                   rwy_engine_kind engine, uint64_t seed, char *err,
                   size_t errlen);
void rwy_sweep_free(rwy_sweep *s);

/* The parameters of row r of unit u (0 <= r < rows_per_unit). */
void rwy_sweep_row_params(const rwy_sweep *s, uint64_t u, size_t r,
                          rwy_params *p);

/* Runs unit u into out[0 .. rows_per_unit); *e is an engine to reuse
 * (created when NULL; the caller frees it).  0, or RWY_ENOMEM (the
 * parameters were checked by rwy_sweep_init()). */
int rwy_sweep_unit(const rwy_sweep *s, uint64_t u, rwy_engine **e,
                   rwy_sweep_row *out);

/* ---- execution ------------------------------------------------------------ */

/* Receives units in increasing order on the calling thread; a non-zero
 * return stops the sweep (returned by rwy_sweep_execute). */
typedef int (*rwy_sweep_emit)(void *ctx, uint64_t unit,
                              const rwy_sweep_row *rows);

typedef struct rwy_sweep_exec {
    const rwy_sweep *s;
    uint64_t first;         /* units first .. n_units - 1 ... */
    uint64_t stride;        /* ... with (u - first) % stride == offset; */
    uint64_t offset;        /* stride 1, offset 0: all of them */
    unsigned threads;       /* workers; 0 or 1: the calling thread */
    volatile sig_atomic_t *stop; /* when set, no new unit starts; may be NULL */
    rwy_sweep_emit emit;
    void *ctx;
} rwy_sweep_exec;

/* Runs the units on the ordered parallel map (parallel.h), each worker
 * reusing one engine.  0 when every unit was emitted; 1 when *stop ended
 * it early (every unit before the first one not emitted was emitted); the
 * emit callback's non-zero return; or RWY_ENOMEM with a reason in err
 * ("sweep: unit U: ..."). */
int rwy_sweep_execute(const rwy_sweep_exec *x, char *err, size_t errlen);

#endif
