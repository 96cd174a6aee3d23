/* analyze.h: the tables the figures are drawn from, computed from sweep
 * samples (sweep_csv.h).
 *
 * Cells: samples grouped by (mode, P_A), then binned by beta_SI (at given
 * edges: regular bins for surfaces, bands for curves) and by beta_DW
 * (regular bins of a given width).  Each cell has the count, mean,
 * standard deviation and 95% confidence half-width of each metric over the
 * samples where it is defined, and the mean of the appendix's closed-form
 * throughput over its samples (for validation).
 *
 * Slopes: per (mode, P_A, beta_SI band), an exponential fit
 * hold = a exp(k beta_DW) to the cells' mean holding times, by least squares
 * with GSL (a log-linear fit started, a nonlinear one refined), with R^2.
 *
 * Ownership: rwy_cells and rwy_slopes own their arrays; the _free functions
 * release them.
 */
#ifndef RWY_ANALYZE_H
#define RWY_ANALYZE_H

#include <stdbool.h>
#include <stddef.h>

#include "stats.h"
#include "sweep_csv.h"

typedef struct rwy_cell {
    rwy_mode mode;
    double pa;
    double si_lo, si_hi, dw_lo, dw_hi;    /* bin edges [1/h] */
    double si_mean, dw_mean;              /* mean beta of its samples */
    rwy_stat thr, imm, hold;
    /* steady-state cells (rwy_cells.steady; n 0 otherwise): the samples'
     * holding p95 and growth (second half's mean less the first's) [s] */
    rwy_stat p95, growth;
    /* false when steady and the cell's holding grows with the horizon: the
     * growth significant (its 95% interval above 0, over two samples at
     * least) and material (above 10% of the first half's mean), as
     * replicate.h's verdict, or above half the first half's mean at all,
     * or a drained sample whose queue did not empty;
     * its holding has no steady value then, and figures and fits leave it
     * out (rwy_cell_value, rwy_analyze_slopes) */
    bool stable;
    double theory;                        /* mean closed-form throughput */
} rwy_cell;

typedef struct rwy_cells {
    rwy_cell *v;
    size_t n;
    bool counts;    /* from an atc sweep: the betas are aircraft counts and
                       holding is in km; bins are centred on multiples of
                       the width, theory is NAN */
    bool steady;    /* from a steady-state sweep: hold is its steady-state
                       holding (sweep_csv.h), p95 and growth are set */
    rwy_params params;  /* the samples' (rwy_samples.params, with tsep) */
    bool pairs;         /* with a fleet or occupancy: theory takes the pairs */
    double top;         /* the streams' ceiling, rwy_samples.top; a table
                           read back has it from its provenance line
                           ("ceiling=") with the pairs, else 0 */
} rwy_cells;

/* Bounds on what an analysis holds, so that no file or bin width can
 * make it exhaust memory: bins along an axis, cells of a table, (mode,
 * P_A) pairs. */
#define RWY_ANALYZE_MAX_BINS 1e5
#define RWY_ANALYZE_MAX_CELLS 5e5
#define RWY_ANALYZE_MAX_GROUPS 64

/* The regular beta_SI edges of surfaces, bin apart: from 0 to 1/T_sep
 * for rates; for counts, centred on 0, bin, 2 bin, ... up to the
 * largest count.  *edges is malloc'd.  0, RWY_EINVAL (more than
 * RWY_ANALYZE_MAX_BINS edges) or RWY_ENOMEM. */
int rwy_analyze_edges(const rwy_samples *s, double bin, double **edges, size_t *n);

/* The verdict of a steady-state cell (rwy_cell.stable) from its hold and
 * growth. */
bool rwy_cell_steady(const rwy_cell *c);

/* Bins s.  si_edges (ascending, n_edges >= 2) cut beta_SI; samples outside
 * [si_edges[0], si_edges[n_edges-1]) are left out.  Cells with fewer than
 * min_count samples are dropped.  Ordered by mode (voice first), P_A
 * (descending), beta_SI, beta_DW.  0, or RWY_EINVAL (fewer than two edges,
 * a width not above 0), RWY_ENOMEM or RWY_EGSL, with a reason in err. */
int rwy_analyze_cells(const rwy_samples *s, const double *si_edges,
                      size_t n_edges, double dw_width, uint64_t min_count,
                      rwy_cells *out, char *err, size_t errlen);
void rwy_cells_free(rwy_cells *c);

/* The capacity-delay curve along a traffic mix: the samples whose
 * downwind share of demand, beta_DW / (beta_SI + beta_DW), lies within
 * [mix - tol, mix + tol], binned by demand beta_SI + beta_DW in bins of
 * `bin` from 0.  The cells say, per (mode, P_A) and in the order of
 * rwy_analyze_cells(): si_lo, si_hi the demand bin and si_mean its mean
 * demand; dw_lo, dw_hi the mix band and dw_mean the mean share; the
 * metrics as for any cell; theory the closed-form throughput at the mean demand and
 * share.  Bins
 * with fewer than min_count samples are dropped.  0 (no cells when no
 * sample is within the band), or RWY_EINVAL (mix, tol or bin out of
 * range, too many bins), RWY_EINPUT (counts data: a mix of aircraft
 * counts is not a demand), RWY_ENOMEM or RWY_EGSL, with a reason in err. */
int rwy_analyze_capacity_delay(const rwy_samples *s, double mix, double tol, double bin,
                               uint64_t min_count, rwy_cells *out, char *err,
                               size_t errlen);

typedef struct rwy_fit {
    size_t points;
    double a, rate;     /* hold = a exp(rate beta_DW): s and per (ac/h) */
    double rate_se;     /* the rate's standard error (NaN with 2 points) */
    double r2;          /* 1 - SS_res / SS_tot, in seconds */
    const char *method; /* "nonlinear" or, when that fails, "log-linear" */
} rwy_fit;

/* Fits y = a exp(k x) to n points (x, y > 0).  0, RWY_EFAIL with fewer
 * than 2 usable points (or when GSL's linear fit fails), or RWY_ENOMEM. */
int rwy_fit_exponential(const double *x, const double *y, size_t n, rwy_fit *f);

/* The fewest cells a band's slope is fitted to: with fewer, a two-parameter
 * law through them says little (three points gave R^2 0.99 on noise). */
#define RWY_FIT_MIN_POINTS 5

typedef struct rwy_slope {
    rwy_mode mode;
    double pa, si_lo, si_hi;
    rwy_fit fit;
} rwy_slope;

typedef struct rwy_slopes {
    rwy_slope *v;
    size_t n;
} rwy_slopes;

/* One fit per (mode, P_A, band) of curve cells (from rwy_analyze_cells
 * with band edges) with at least 3 cells of defined mean holding.  0, or
 * RWY_ENOMEM with a reason in err (a band that cannot be fitted is left
 * out, not an error). */
int rwy_analyze_slopes(const rwy_cells *curves, rwy_slopes *out, char *err,
                       size_t errlen);
void rwy_slopes_free(rwy_slopes *s);

/* Validation of an ideal sweep: over the cells, the RMS and the largest
 * absolute difference between simulated and closed-form mean throughput
 * [1/h]; NAN when there are no cells. */
void rwy_analyze_validation(const rwy_cells *cells, double *rms, double *max);

#endif
