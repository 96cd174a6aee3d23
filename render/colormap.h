/* colormap.h: colours of the figures.  Sequential data use viridis
 * (perceptually uniform, readable in grey and by colour-blind readers);
 * categories use matplotlib's ten-colour palette. */
#ifndef RWY_COLORMAP_H
#define RWY_COLORMAP_H

#include <cairo.h>

typedef struct rwy_rgb {
    double r, g, b;
} rwy_rgb;

/* viridis at t in [0, 1] (clamped), interpolated between its 256 entries */
rwy_rgb rwy_viridis(double t);
/* the i-th categorical colour (cycles) */
rwy_rgb rwy_palette(int i);
rwy_rgb rwy_rgb_hex(unsigned hex);

void rwy_set_color(cairo_t *cr, rwy_rgb c, double alpha);

#endif
