/* colormap.h: colours of the figures.  Sequential data use viridis
 * (perceptually uniform, readable in grey and by colour-blind readers);
 * differences use ColorBrewer's RdBu (blue, white at the middle, red;
 * colour-blind safe); categories use matplotlib's ten-colour palette. */
#ifndef RWY_COLORMAP_H
#define RWY_COLORMAP_H

#include <cairo.h>

typedef struct rwy_rgb {
    double r, g, b;
} rwy_rgb;

/* viridis at t in [0, 1] (clamped), interpolated between its 256 entries */
rwy_rgb rwy_viridis(double t);
/* RdBu reversed at t in [0, 1] (clamped): blue at 0, white at 0.5, red at 1 */
rwy_rgb rwy_diverging(double t);

/* How the bands of filled contours are coloured. */
typedef enum rwy_cmap {
    RWY_CMAP_NONE,        /* not filled (lines over a white page) */
    RWY_CMAP_VIRIDIS,     /* low to high */
    RWY_CMAP_DIVERGING,   /* below the middle level blue, above it red */
    RWY_CMAP_DIVERGING_R  /* the other way round: red below, blue above */
} rwy_cmap;
/* the i-th categorical colour (cycles) */
rwy_rgb rwy_palette(int i);
rwy_rgb rwy_rgb_hex(unsigned hex);

void rwy_set_color(cairo_t *cr, rwy_rgb c, double alpha);

#endif
