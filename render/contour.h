/* contour.h: contours of a gridded field by marching squares.
 *
 * A field is z over a rectilinear grid; NaN marks no data (cells touching
 * it are left out).  In each cell the level crosses an edge at the point
 * interpolated linearly between its corners; the two ambiguous (saddle)
 * cases are decided by the cell's centre value, the mean of its corners:
 * the corners at or above the level are joined through the centre iff the
 * centre is at or above it.  Filled regions and lines come from the same
 * per-cell polygons of {z >= level}: a line is the polygons' edges inside
 * the cell, so lines and fills agree exactly, at saddles too.
 *
 * Ownership: rwy_contour owns its polylines; rwy_contour_free() releases
 * them.
 */
#ifndef RWY_CONTOUR_H
#define RWY_CONTOUR_H

#include <cairo.h>
#include <stdbool.h>
#include <stddef.h>

#include "../src/error.h"
#include "plot.h"

typedef struct rwy_field {
    size_t nx, ny;
    const double *x;   /* nx values, ascending */
    const double *y;   /* ny values, ascending */
    const double *z;   /* z[j * nx + i] at (x[i], y[j]) */
} rwy_field;

typedef struct rwy_polyline {
    double *xy;        /* x0, y0, x1, y1, ... in data units */
    size_t n;          /* points */
    bool closed;       /* the last point joins the first */
} rwy_polyline;

typedef struct rwy_contour {
    rwy_polyline *v;
    size_t n;
} rwy_contour;

/* The level's lines, joined across cells: closed loops, and open lines
 * that end at the grid's edge or at missing data.  Each runs with
 * {z >= level} on its left.  0 or RWY_ENOMEM. */
int rwy_contour_lines(const rwy_field *f, double level, rwy_contour *out);
void rwy_contour_free(rwy_contour *c);

/* Adds {z >= level} to cr's current path, mapped through a, as polygons of
 * one orientation (fill with the winding rule: no seams between cells). */
void rwy_contour_region_path(cairo_t *cr, const rwy_axes *a, const rwy_field *f,
                             double level);

/* The area of {z >= level} in data units (by the same polygons). */
double rwy_contour_region_area(const rwy_field *f, double level);

/* Filled contours: band i between levels[i] and levels[i + 1] in
 * rwy_level_color(cm, i, n); values below levels[0] are left unfilled. */
void rwy_contour_fill(cairo_t *cr, const rwy_axes *a, const rwy_field *f,
                      const double *levels, size_t n, rwy_cmap cm);

/* Contour lines of every level in style s, each labelled with its value
 * where the line is long enough, the line broken around the label.  Over
 * rwy_contour_fill of the same levels in map `fill` (RWY_CMAP_NONE: on a
 * white page), a level between dark bands (mean luminance below 0.33) is
 * drawn, and labelled, in white so that it stays readable.  Labels keep
 * clear of each other and of the boxes in taken (NULL: none), and are
 * added to it, so that two sets of lines label the same axes.  0 or
 * RWY_ENOMEM. */
int rwy_contour_draw_lines(cairo_t *cr, const rwy_axes *a, const rwy_field *f,
                           const double *levels, size_t n, const rwy_style *s,
                           bool labels, rwy_cmap fill, double font, rwy_placer *taken);

/* Hatches (thin diagonal lines) the rectangles of cells where mask[j * nx
 * + i] is set: nx x ny cells of cw x ch from (x0, y0) in data units. */
void rwy_hatch_cells(cairo_t *cr, const rwy_axes *a, const bool *mask, size_t nx, size_t ny,
                     double x0, double y0, double cw, double ch);

#endif
