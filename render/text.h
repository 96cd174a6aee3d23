/* text.h: labels set with Pango in one pinned face, DejaVu Sans.
 *
 * Text is Pango markup, so labels carry Greek letters and subscripts
 * ("&#946;<sub>SI</sub>" or "β<sub>SI</sub>").  Font options are fixed (grey
 * antialiasing, no hinting, unhinted metrics) so that a figure lays out the
 * same on every machine with the same fonts, at every resolution.
 */
#ifndef RWY_TEXT_H
#define RWY_TEXT_H

#include <cairo.h>

#include "layout.h"

#define RWY_FONT "DejaVu Sans"

/* Draws markup at (x, y) [pt]: halign 0 puts its left edge at x, 0.5 its
 * centre, 1 its right edge; valign likewise for top, middle, bottom;
 * rotated by angle degrees (counter-clockwise) about (x, y).  Its box goes
 * to the layout attached to cr (layout.h), as an item of that kind. */
void rwy_text(cairo_t *cr, rwy_text_kind kind, const char *markup, double size, double x,
              double y, double halign, double valign, double angle);

/* Draws markup horizontally within max_w [pt] of x, aligned as rwy_text():
 * at size when it fits, else shrunk down to min_size, else wrapped at
 * min_size onto more lines (each line a layout item).  Returns the height
 * it took [pt]. */
double rwy_text_fit(cairo_t *cr, rwy_text_kind kind, const char *markup, double size,
                    double min_size, double x, double y, double halign, double valign,
                    double max_w);
/* The width and height rwy_text_fit() would take [pt]. */
void rwy_text_fit_extent(cairo_t *cr, const char *markup, double size, double min_size,
                         double max_w, double *w, double *h);

/* The size rwy_text_fit() would set markup at. */
double rwy_text_fit_size(cairo_t *cr, const char *markup, double size, double min_size,
                         double max_w);

/* Its width and height [pt]. */
void rwy_text_extent(cairo_t *cr, const char *markup, double size, double *w,
                     double *h);

#endif
