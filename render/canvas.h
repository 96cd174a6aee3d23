/* canvas.h: a page to draw a figure on, and its output as PNG, PDF or SVG.
 *
 * Drawing is in points (1/72 inch) from the top left, whatever the format:
 * a page of W x H pixels at D dots per inch is 72 W / D x 72 H / D points,
 * so one figure looks the same as PNG, PDF and SVG.  PNG pages are white,
 * drawn on Cairo's image surface and written through libpng with the
 * resolution recorded (pHYs); PDF and SVG are vector, streamed as Cairo
 * writes them.  Output metadata is fixed, so the same figure gives the same
 * bytes.
 *
 * Ownership: the canvas owns its Cairo surface and context; the stream
 * belongs to the caller, who also makes the file appear whole or not at
 * all.  Return values (../src/error.h) are given with each function, with
 * a reason in err.
 */
#ifndef RWY_CANVAS_H
#define RWY_CANVAS_H

#include <cairo.h>
#include <stdio.h>

#include "../src/error.h"

typedef enum rwy_out_format {
    RWY_OUT_PNG,
    RWY_OUT_PDF,
    RWY_OUT_SVG
} rwy_out_format;

/* "png", "pdf", "svg", or a file name ending in one of them; 0, or
 * RWY_EINVAL for anything else. */
int rwy_out_format_parse(const char *name, rwy_out_format *f);
const char *rwy_out_format_name(rwy_out_format f);

typedef struct rwy_canvas {
    rwy_out_format fmt;
    int width_px, height_px;
    double dpi;
    double width, height;     /* [pt] */
    cairo_surface_t *surface;
    cairo_t *cr;              /* draw here */
    FILE *out;
    int write_error;          /* errno of a failed write, set by the stream writer */
} rwy_canvas;

/* The most pixels of a PNG page: 200 MB of image in memory. */
#define RWY_CANVAS_MAX_PIXELS 5e7

/* 0, RWY_EINVAL for a size or resolution out of range (each side 16 to
 * 20000 px, a PNG at most RWY_CANVAS_MAX_PIXELS, 10 to 2400 dpi; the
 * message names the options of rwycap render), or RWY_EFAIL when Cairo
 * cannot make the surface. */
int rwy_canvas_open(rwy_canvas *c, rwy_out_format fmt, int width_px,
                    int height_px, double dpi, FILE *out, char *err,
                    size_t errlen);

/* Finishes the page and writes it out; checks every Cairo status.  The
 * canvas is released whatever the result.  0, RWY_EIO when a write fails,
 * RWY_ENOMEM, or RWY_EFAIL for another Cairo or libpng failure. */
int rwy_canvas_close(rwy_canvas *c, char *err, size_t errlen);

/* Releases without writing (after an error). */
void rwy_canvas_discard(rwy_canvas *c);

/* 0 when the context is still in a good state, else RWY_EFAIL with
 * Cairo's reason. */
int rwy_canvas_check(rwy_canvas *c, char *err, size_t errlen);

#endif
