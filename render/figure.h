/* figure.h: the figures of the paper, one draw function each, listed in
 * rwy_figures[] (the table `rwycap render` dispatches from).
 *
 * Model figures (schematic, link, uncertainty) draw from the parameters and
 * a seed; data figures (contours, curves, slope, validation) from --input,
 * a sweep CSV (analysed on the fly) or a table of `rwycap analyze`.
 *
 * Draw functions return 0, or with a reason in err RWY_EINPUT for a bad
 * input file or option (the program exits 2), or another code of error.h
 * for a failure while drawing (RWY_ENOMEM, RWY_EGSL, RWY_EFAIL).
 */
#ifndef RWY_FIGURE_H
#define RWY_FIGURE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "../src/analyze.h"
#include "../src/atc/runway.h"
#include "../src/engine.h"
#include "../src/trace.h"
#include "../src/error.h"
#include "canvas.h"
#include "contour.h"

typedef enum rwy_metric {
    RWY_METRIC_THROUGHPUT,
    RWY_METRIC_IMMEDIATE,
    RWY_METRIC_HOLDING
} rwy_metric;

/* What the delta figure takes a panel's metric against. */
typedef enum rwy_delta_base {
    RWY_DELTA_PA1,           /* the same mode at P_A = 1 */
    RWY_DELTA_VOICE          /* datalink against voice at the same P_A */
} rwy_delta_base;

typedef struct rwy_fig_opts {
    rwy_params p;            /* model parameters */
    uint64_t seed;
    rwy_engine_kind engine;
    const char *input;       /* data figures */
    const char *trace;       /* schematic: a trace of rwycap run */
    const rwy_aircraft *aircraft; /* schematic: or these (a live view's) */
    size_t n_aircraft;
    double at;               /* schematic: the instant shown [s] */
    double window;           /* link: seconds shown */
    rwy_metric metric;
    double pa[16];           /* panels' P_A, in order */
    size_t n_pa;
    double bin;              /* bin width analysing a sweep [1/h] */
    bool bin_given;          /* else 1 aircraft for an atc sweep's counts */
    double bands[32];        /* beta_SI band edges [1/h] */
    size_t n_bands;
    double smooth;           /* kernel width for contours [1/h]; 0 none */
    double levels[3];        /* LO, HI, STEP of contour levels */
    bool levels_given;
    double font;             /* base font size [pt] */
    bool swap_axes;          /* contours, validation: beta_DW across, beta_SI up
                                (the paper has beta_SI across) */
    const char *tracks;      /* atc figures: demonstrated / original tracks */
    atc_runway runway;       /* atc figures: the frame, a runway's (runway.h);
                                course NAN: inferred from the tracks */
    double instants[16];     /* atc-tracks: one panel per instant [s] */
    size_t n_instants;       /* 0: one panel, whole tracks */
    double ci_mask;          /* contours, delta: hatch bins whose 95% half-width
                                exceeds this share of the colour scale; 0 none */
    rwy_delta_base against;  /* delta: the baseline */
    double mix, mix_tol;     /* capacity-delay: downwind share of demand, +- */
    bool horizon_given;      /* timeline: --horizon given, checked against a trace */
} rwy_fig_opts;

void rwy_fig_opts_default(rwy_fig_opts *o);

typedef struct rwy_figure {
    const char *name;
    const char *summary;
    bool needs_input;
    const char *input;       /* what --input is; NULL: a sweep or a table */
    int width, height;       /* default size [px] */
    int (*draw)(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen);
} rwy_figure;

/* Draws fig on cv: its draw function with o, the font made smaller on a
 * page narrower than the figure's own width (by the square root of the
 * ratio, to 75%), so that a journal column keeps room for data.  Returns
 * as the draw functions. */
int rwy_figure_draw(const rwy_figure *fig, rwy_canvas *cv, const rwy_fig_opts *o,
                    char *err, size_t errlen);

/* Sets the figure's own defaults in o where they differ from
 * rwy_fig_opts_default()'s, for the options given(ctx, "name") says were
 * not given (given NULL: none was): link P_A 0.8, timeline --window
 * 600 s, capacity-delay --bin 4 /h, delta --pa 0.9,0.7,0.5. */
void rwy_figure_defaults(const rwy_figure *fig, rwy_fig_opts *o,
                         bool (*given)(void *ctx, const char *opt), void *ctx);

extern const rwy_figure rwy_figures[];
extern const size_t rwy_n_figures;
const rwy_figure *rwy_figure_find(const char *name);

const char *rwy_metric_name(rwy_metric m);   /* "throughput", ... */
/* Markup with unit; holding is a distance for counts (atc sweep) data. */
const char *rwy_metric_label(rwy_metric m, bool counts);
/* The same for cells: a steady-state sweep's holding says so. */
const char *rwy_metric_label_of(rwy_metric m, const rwy_cells *c);

/* The figures (one file each). */
int rwy_fig_schematic(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_link(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_uncertainty(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_contours(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_curves(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_slope(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_validation(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_atc_tracks(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_atc_entry(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_atc_groups(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_delta(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_capacity_delay(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);
int rwy_fig_timeline(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t n);

/* ---- shared by the data figures (figdata.c) ------------------------------ */

/* Cells of o->input: a sweep binned by o->bin (or by o->bands when bands),
 * or a cells table as it is.  *tsep and *ideal from the sweep's header (64
 * and false for a table).  Returns as the draw functions. */
int rwy_fig_cells(const rwy_fig_opts *o, bool bands, rwy_cells *c, double *tsep,
                  bool *ideal, char *err, size_t errlen);

/* The aircraft of a run of the model with p to time `until` (as far as
 * the engine has advanced them), straight-in then downwind, into tr.
 * 0, or RWY_EINPUT (parameters refused) or another code with err. */
/* The trace of --trace, read; a --wake other than the paper's that
 * differs from the trace's own table is refused (the rows name the
 * trace's classes).  0, or RWY_EINPUT / RWY_ENOMEM with err. */
int rwy_fig_trace(const rwy_fig_opts *o, rwy_trace *tr, char *err, size_t errlen);
/* The parameters a figure of trace tr's aircraft takes its pair rule from:
 * the trace's table and separation keys where it gives them, o's
 * otherwise. */
rwy_params rwy_fig_trace_params(const rwy_fig_opts *o, const rwy_trace *tr);
int rwy_fig_run(const rwy_params *p, rwy_engine_kind engine, uint64_t seed, double until,
                rwy_trace *tr, char *err, size_t errlen);

/* Whether the voice and datalink cells at pa are the same in metric m,
 * cell by cell (as the model makes them at P_A = 1). */
bool rwy_cells_modes_alike(const rwy_cells *c, double pa, rwy_metric m);

/* A field over (beta_DW, beta_SI) bin centres of one mode and P_A: the
 * metric's cell means, kernel-smoothed by `smooth` [1/h] (weights n times a
 * Gaussian), NaN where no data lie within about that width (0: where the
 * cell has none). */
typedef struct rwy_grid {
    rwy_field f;
    double *x, *y, *z;
    size_t cells;            /* cells with data */
    /* the bins themselves, unsmoothed: bx x by of bw x bh from (bx0, by0),
     * ci[j * bx + i] the 95% half-width of the metric's mean in bin (i, j):
     * infinite with one sample, NaN with none */
    size_t bx, by;
    double bx0, by0, bw, bh;
    double *ci;
} rwy_grid;

/* The most bins along an axis, and the most kernel terms (bins x kernel
 * width x height), that a figure's grid takes. */
#define RWY_FIG_MAX_BINS 2000
#define RWY_FIG_MAX_KERNEL 2e9
/* The most on/off periods the link figure draws. */
#define RWY_FIG_MAX_LINK_PERIODS 1e5

/* The grid spans the extent of all of c's cells, whatever their mode and
 * P_A, so that the panels of one figure share their nodes.
 * 0 (an empty grid when the panel has no cells), or with err RWY_EINPUT
 * (bins beyond RWY_FIG_MAX_BINS), RWY_EINVAL (a --smooth too wide for
 * the bins) or RWY_ENOMEM. */
int rwy_fig_grid(const rwy_cells *c, rwy_mode mode, double pa, rwy_metric m,
                 double smooth, rwy_grid *g, char *err, size_t errlen);
void rwy_grid_free(rwy_grid *g);
/* Hatches g's bins whose half-width exceeds limit (rwy_hatch_cells):
 * 0 or RWY_ENOMEM. */
int rwy_grid_hatch(cairo_t *cr, const rwy_axes *a, const rwy_grid *g, double limit);
/* The hatching's key below the panels: the text (for --ci-mask share,
 * limit in unit), and the height it takes across w [pt]. */
void rwy_hatch_key_text(double share, double limit, const char *unit, char *buf, size_t n);
double rwy_hatch_key_height(cairo_t *cr, const char *text, double w, double font);
void rwy_hatch_key(cairo_t *cr, const char *text, double x, double y, double w, double font);
/* Swaps the grid's axes (its x becomes y): 0, or RWY_ENOMEM with err. */
int rwy_grid_transpose(rwy_grid *g, char *err, size_t errlen);

/* Nice contour levels spanning [lo, hi], or the user's LO,HI,STEP. */
size_t rwy_fig_levels(const rwy_fig_opts *o, double lo, double hi, double *lv,
                      size_t max);

/* The value of metric m in a cell and the samples behind it. */
double rwy_cell_value(const rwy_cell *c, rwy_metric m, uint64_t *n);
/* Its mean's 95% confidence half-width (NaN with fewer than 2 samples). */
double rwy_cell_ci(const rwy_cell *c, rwy_metric m);

#endif
