/* plot.h: axes and the plots drawn in them.
 *
 * An rwy_axes maps a data rectangle onto a rectangle of the page [pt].
 * Everything here draws with the context's state saved and restored, and
 * clips plots to the axes.  Ticks are "nice" numbers (1, 2 or 5 times a
 * power of ten); labels are Pango markup.
 */
#ifndef RWY_PLOT_H
#define RWY_PLOT_H

#include <cairo.h>
#include <stdbool.h>
#include <stddef.h>

#include "colormap.h"
#include "layout.h"

typedef struct rwy_axes {
    double x, y, w, h;        /* plot area on the page [pt], y down */
    double x0, x1, y0, y1;    /* data shown */
} rwy_axes;

double rwy_px(const rwy_axes *a, double x);
double rwy_py(const rwy_axes *a, double y);

/* Up to max nice ticks within [lo, hi], about `target` of them; returns the
 * count and the step in *step. */
int rwy_nice_ticks(double lo, double hi, int target, double *t, int max,
                   double *step);
/* A tick label with as many decimals as the step needs ("0.25", "40"). */
void rwy_tick_label(double v, double step, char *buf, size_t n);

typedef struct rwy_axis_opts {
    const char *xlabel, *ylabel, *title;   /* markup, or NULL */
    bool hide_xticklabels, hide_yticklabels;
    bool grid;
    double font;                           /* tick labels [pt]; labels 1.1x */
    double title_size;                     /* the title's size [pt], wrapped
                                              not shrunk; 0: 1.1 font, shrunk
                                              as it must */
    int xticks, yticks;                    /* targets, 0 for 6, -1 for none */
} rwy_axis_opts;

/* Grid, frame, ticks and labels.  Ticks are thinned until their labels
 * keep apart; the title shrinks, then wraps, within the axes' width. */
void rwy_axes_draw(cairo_t *cr, const rwy_axes *a, const rwy_axis_opts *o);
/* The x ticks rwy_axes_draw() puts (at most 32): their count. */
int rwy_axes_xticks(cairo_t *cr, const rwy_axes *a, const rwy_axis_opts *o, double *t,
                    double *step);

typedef enum rwy_dash { RWY_SOLID, RWY_DASHED, RWY_DOTTED } rwy_dash;
typedef enum rwy_marker { RWY_NONE, RWY_CIRCLE, RWY_SQUARE, RWY_TRIANGLE } rwy_marker;

typedef struct rwy_style {
    rwy_rgb color;
    double alpha;     /* 0 means 1 */
    double width;     /* line width [pt]; 0 for no line */
    rwy_dash dash;
    rwy_marker marker;
    double marker_size;
} rwy_style;

/* Adds a dimension bar to the path, page coordinates: a line from x0 to
 * x1 at y with a tick of half-height `tick` at each end (the caller sets
 * colour and width, and strokes). */
void rwy_path_dimension(cairo_t *cr, double x0, double x1, double y, double tick);

/* A polyline; NaN points break it. */
void rwy_plot_line(cairo_t *cr, const rwy_axes *a, const double *x,
                   const double *y, size_t n, const rwy_style *s);
void rwy_plot_markers(cairo_t *cr, const rwy_axes *a, const double *x,
                      const double *y, size_t n, const rwy_style *s);
/* The region between lo and hi (a confidence band); NaN points break it. */
void rwy_plot_band(cairo_t *cr, const rwy_axes *a, const double *x,
                   const double *lo, const double *hi, size_t n, rwy_rgb c,
                   double alpha);
/* Bars on [edges[i], edges[i+1]) of height h[i] (a histogram). */
void rwy_plot_bars(cairo_t *cr, const rwy_axes *a, const double *edges,
                   const double *h, size_t n, rwy_rgb fill, double alpha,
                   rwy_rgb edge);

typedef struct rwy_legend_entry {
    const char *label;    /* markup */
    rwy_style style;      /* line and/or marker */
    bool patch;           /* a filled square instead */
} rwy_legend_entry;

/* A framed legend inside the axes: corner 0 upper right, 1 upper left,
 * 2 lower right, 3 lower left. */
void rwy_legend(cairo_t *cr, const rwy_axes *a, const rwy_legend_entry *e,
                size_t n, int corner, double font);
/* The corner (as rwy_legend's) where the legend covers the fewest of the
 * n points (x, y in data units), the first of the least at a tie; how
 * many it covers there in *covered (NULL: not wanted). */
int rwy_legend_corner(cairo_t *cr, const rwy_axes *a, const rwy_legend_entry *e,
                      size_t ne, double font, const double *x, const double *y, size_t n,
                      size_t *covered);
/* Whether the legend goes inside the axes: it fits there (rwy_legend_fits)
 * and a corner covers none of the n points; that corner in *corner.  Else
 * it goes outside (rwy_legend_below). */
bool rwy_legend_inside(cairo_t *cr, const rwy_axes *a, const rwy_legend_entry *e, size_t ne,
                       double font, const double *x, const double *y, size_t n, int *corner);
/* The frame's width and height [pt]. */
void rwy_legend_size(cairo_t *cr, const rwy_legend_entry *e, size_t n, double font,
                     double *bw, double *bh);
/* Whether it fits inside the axes without hiding most of them (at most
 * 60% of their width and 70% of their height). */
bool rwy_legend_fits(cairo_t *cr, const rwy_axes *a, const rwy_legend_entry *e, size_t n,
                     double font);
/* Unframed, outside the axes: the entries in rows across w from (x, y),
 * and the height that takes [pt] (up to 64 entries). */
double rwy_legend_below_height(cairo_t *cr, const rwy_legend_entry *e, size_t n, double w,
                               double font);
void rwy_legend_below(cairo_t *cr, double x, double y, double w, const rwy_legend_entry *e,
                      size_t n, double font);

/* A vertical colour bar with one band per level interval, coloured as
 * rwy_level_color() colours filled contours. */
void rwy_colorbar(cairo_t *cr, double x, double y, double w, double h,
                  const double *levels, size_t n, rwy_cmap cm, const char *label,
                  double font);
/* The colour of band i of n - 1 between n levels in map cm. */
rwy_rgb rwy_level_color(rwy_cmap cm, size_t i, size_t n);

/* Panels of a page: rows x cols axes in the rectangle (x, y, w, h) with
 * gaps between them [pt]; out[r * cols + c]. */
void rwy_panel_grid(double x, double y, double w, double h, int rows, int cols,
                    double hgap, double vgap, rwy_axes *out);

/* The width a colour bar w wide takes with its labels [pt]. */
double rwy_colorbar_width(cairo_t *cr, const double *levels, size_t n, const char *label,
                          double font, double w);

/* Labels placed next to points without covering each other. */
typedef struct rwy_placer {
    double box[512][4];
    size_t n;
} rwy_placer;

/* Marks a box [pt] as taken (a point's marker, say). */
void rwy_placer_block(rwy_placer *pl, double x0, double y0, double x1, double y1);
/* Draws markup next to (x, y) [pt], gap away: above, else below, right or
 * left, the first place clear of the labels placed before and inside the
 * axes a.  false, and nothing drawn, when there is none. */
bool rwy_place_text(cairo_t *cr, rwy_placer *pl, rwy_text_kind kind, const char *markup,
                    double size, double x, double y, double gap, const rwy_axes *a);

/* What sits around a grid of panels, for rwy_panels_fit(). */
typedef struct rwy_panel_text {
    double font;              /* tick labels [pt]; labels and titles 1.1x */
    const char *xlabel, *ylabel;
    const char *const *titles; /* rows x cols, NULL entries for none; or NULL */
    double ylo, yhi;          /* the y range, for the widest tick label */
    bool own_x, own_y;        /* every panel labels its x (y) axis, not the
                                 bottom row (left column) alone */
    double right;             /* kept free at the right [pt] (a colour bar) */
    double bottom;            /* kept free at the bottom [pt] (a legend) */
    double x0;                /* the panels' share of the page starts here [pt] */
    double title_size;        /* out: one size for every title, the smallest
                                 any needs (rwy_axis_opts.title_size) */
} rwy_panel_text;

/* Panels over the page (w x h pt) with margins and gaps measured from the
 * text around them: the widest y tick label and the y label on the left,
 * tick labels and the x label below, each row's title (shrunk or wrapped
 * as rwy_axes_draw() sets it) above; out[r * cols + c]. */
void rwy_panels_fit(cairo_t *cr, double w, double h, int rows, int cols,
                    rwy_panel_text *t, rwy_axes *out);

#endif
