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

#define RWY_FONT "DejaVu Sans"

/* Draws markup at (x, y) [pt]: halign 0 puts its left edge at x, 0.5 its
 * centre, 1 its right edge; valign likewise for top, middle, bottom;
 * rotated by angle degrees (counter-clockwise) about (x, y). */
void rwy_text(cairo_t *cr, const char *markup, double size, double x, double y,
              double halign, double valign, double angle);

/* Its width and height [pt]. */
void rwy_text_extent(cairo_t *cr, const char *markup, double size, double *w,
                     double *h);

#endif
