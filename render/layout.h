/* layout.h: where a figure's text went, for `rwycap render --layout` and
 * the layout tests.
 *
 * A rwy_layout attached to a Cairo context (rwy_layout_attach) receives
 * one item per run of text rwy_text() draws on it: its kind, its plain
 * text (markup stripped) and its box, the logical extents of the text as
 * Pango sets it, turned by the text's rotation and the context's
 * transformation, in pixels of the PNG the page would make.  Nothing is
 * recorded on a context without one.
 *
 * Ownership: the layout owns its items and their texts; the caller owns
 * the layout (rwy_layout_free) and keeps it alive while it is attached.
 * Recording that runs out of memory sets `failed` and records no more.
 */
#ifndef RWY_LAYOUT_H
#define RWY_LAYOUT_H

#include <cairo.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef enum rwy_text_kind {
    RWY_TEXT_TITLE,          /* a figure's or a panel's title line */
    RWY_TEXT_LABEL,          /* an axis label */
    RWY_TEXT_TICK,           /* a tick label */
    RWY_TEXT_LEGEND,         /* a legend entry's text */
    RWY_TEXT_CONTOUR_LABEL,  /* a level written on its contour line */
    RWY_TEXT_ANNOTATION,     /* a note placed on the data */
    RWY_TEXT_COLORBAR,       /* a colour bar's tick labels and label */
    RWY_N_TEXT_KINDS
} rwy_text_kind;

/* "title", "label", "tick", "legend", "contour-label", "annotation",
 * "colorbar". */
const char *rwy_text_kind_name(rwy_text_kind k);

typedef struct rwy_layout_item {
    rwy_text_kind kind;
    char *text;
    double box[4];           /* x0, y0, x1, y1 [px], y down */
} rwy_layout_item;

typedef struct rwy_layout {
    rwy_layout_item *v;
    size_t n, cap;
    double px_per_device;    /* 1 for a PNG; dpi / 72 for PDF and SVG */
    bool failed;             /* out of memory while recording */
} rwy_layout;

void rwy_layout_init(rwy_layout *l, double px_per_device);
void rwy_layout_free(rwy_layout *l);

/* Attaches l to cr (NULL detaches); 0, or -1 when Cairo cannot. */
int rwy_layout_attach(cairo_t *cr, rwy_layout *l);
/* The layout attached to cr, or NULL. */
rwy_layout *rwy_layout_of(cairo_t *cr);

/* Records one item (the text is copied). */
void rwy_layout_add(rwy_layout *l, rwy_text_kind kind, const char *text,
                    const double box[4]);

/* The report: {"width": W, "height": H, "items": [{"kind": ..., "text":
 * ..., "box": [x0, y0, x1, y1]}, ...]}, boxes to 0.1 px.  0, or -1 when
 * the stream fails. */
int rwy_layout_write_json(const rwy_layout *l, int width_px, int height_px, FILE *f);

/* Whether two boxes share more than `slack` px in both directions. */
bool rwy_boxes_overlap(const double a[4], const double b[4], double slack);

#endif
