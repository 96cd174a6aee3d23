/* contour.c: marching squares with saddle decision by the centre value. */
#include "contour.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/grow.h"
#include "text.h"

/* A polygon vertex of a cell: a corner, or a crossing on an edge (with
 * the grid-wide id of that edge, used to join lines across cells). */
typedef struct vtx {
    double x, y;
    long edge;     /* -1 for a corner */
} vtx;

/* Horizontal edge (i,j)-(i+1,j) and vertical edge (i,j)-(i,j+1). */
static long hedge(const rwy_field *f, size_t i, size_t j)
{
    return (long)(j * (f->nx - 1) + i);
}

static long vedge(const rwy_field *f, size_t i, size_t j)
{
    return (long)(f->ny * (f->nx - 1) + j * f->nx + i);
}

static double zat(const rwy_field *f, size_t i, size_t j)
{
    return f->z[j * f->nx + i];
}

/* The crossing between grid points a and b, interpolated from a, the one
 * with the lower index, so both cells sharing the edge get the same point. */
static vtx crossing(double xa, double ya, double za, double xb, double yb,
                    double zb, double level, long edge)
{
    double t = (level - za) / (zb - za);
    return (vtx){ xa + t * (xb - xa), ya + t * (yb - ya), edge };
}

/* The polygons of {z >= level} in cell (i, j): up to 2, of up to 6
 * vertices each, counter-clockwise.  Returns the number of polygons. */
static int cell_polygons(const rwy_field *f, size_t i, size_t j, double level,
                         vtx poly[2][6], int len[2])
{
    double z[4] = { zat(f, i, j), zat(f, i + 1, j), zat(f, i + 1, j + 1),
                    zat(f, i, j + 1) };
    for (int k = 0; k < 4; k++)
        if (isnan(z[k]))
            return 0;
    double cx[4] = { f->x[i], f->x[i + 1], f->x[i + 1], f->x[i] };
    double cy[4] = { f->y[j], f->y[j], f->y[j + 1], f->y[j + 1] };
    bool hi[4];
    int nhi = 0;
    for (int k = 0; k < 4; k++)
        nhi += hi[k] = z[k] >= level;
    if (nhi == 0)
        return 0;
    /* walk the corners counter-clockwise: bottom, right, top, left edges */
    vtx walk[8];
    int n = 0;
    for (int k = 0; k < 4; k++) {
        if (hi[k])
            walk[n++] = (vtx){ cx[k], cy[k], -1 };
        int m = (k + 1) % 4;
        if (hi[k] != hi[m]) {
            /* edge k joins corner k and m; interpolate from its lower-index end */
            int a = k == 0 ? 0 : k == 1 ? 1 : k == 2 ? 3 : 0;
            int b = k == 0 ? 1 : k == 1 ? 2 : k == 2 ? 2 : 3;
            long id = k == 0 ? hedge(f, i, j) : k == 1 ? vedge(f, i + 1, j)
                    : k == 2 ? hedge(f, i, j + 1) : vedge(f, i, j);
            walk[n++] = crossing(cx[a], cy[a], z[a], cx[b], cy[b], z[b], level, id);
        }
    }
    bool saddle = nhi == 2 && hi[0] == hi[2];
    if (saddle && (z[0] + z[1] + z[2] + z[3]) / 4 < level) {
        /* the high corners are apart: two triangles around them; the walk
         * is hi, x, x, hi, x, x or x, hi, x, x, hi, x */
        int s = hi[0] ? 0 : 1;   /* index of the first high corner */
        const vtx *w = walk;
        if (s == 0) {
            poly[0][0] = w[5]; poly[0][1] = w[0]; poly[0][2] = w[1];
            poly[1][0] = w[2]; poly[1][1] = w[3]; poly[1][2] = w[4];
        } else {
            poly[0][0] = w[0]; poly[0][1] = w[1]; poly[0][2] = w[2];
            poly[1][0] = w[3]; poly[1][1] = w[4]; poly[1][2] = w[5];
        }
        len[0] = len[1] = 3;
        return 2;
    }
    memcpy(poly[0], walk, (size_t)n * sizeof *walk);
    len[0] = n;
    return 1;
}

/* Calls fn for every polygon of {z >= level} over the grid; stops at the
 * first non-zero return and gives it back. */
static int each_polygon(const rwy_field *f, double level,
                        int (*fn)(void *ctx, const vtx *p, int n), void *ctx)
{
    vtx poly[2][6];
    int len[2];
    for (size_t j = 0; j + 1 < f->ny; j++)
        for (size_t i = 0; i + 1 < f->nx; i++) {
            int np = cell_polygons(f, i, j, level, poly, len);
            for (int p = 0; p < np; p++) {
                int rc = fn(ctx, poly[p], len[p]);
                if (rc)
                    return rc;
            }
        }
    return 0;
}

typedef struct path_ctx {
    cairo_t *cr;
    const rwy_axes *a;
} path_ctx;

static int add_to_path(void *ctx, const vtx *p, int n)
{
    path_ctx *c = ctx;
    cairo_move_to(c->cr, rwy_px(c->a, p[0].x), rwy_py(c->a, p[0].y));
    for (int k = 1; k < n; k++)
        cairo_line_to(c->cr, rwy_px(c->a, p[k].x), rwy_py(c->a, p[k].y));
    cairo_close_path(c->cr);
    return 0;
}

void rwy_contour_region_path(cairo_t *cr, const rwy_axes *a, const rwy_field *f,
                             double level)
{
    path_ctx c = { cr, a };
    each_polygon(f, level, add_to_path, &c);
}

static int add_area(void *ctx, const vtx *p, int n)
{
    double *area = ctx;
    for (int k = 0; k < n; k++) {
        const vtx *u = &p[k], *v = &p[(k + 1) % n];
        *area += 0.5 * (u->x * v->y - v->x * u->y);
    }
    return 0;
}

double rwy_contour_region_area(const rwy_field *f, double level)
{
    double area = 0;
    each_polygon(f, level, add_area, &area);
    return area;
}

void rwy_contour_fill(cairo_t *cr, const rwy_axes *a, const rwy_field *f,
                      const double *levels, size_t n, rwy_cmap cm)
{
    cairo_save(cr);
    cairo_rectangle(cr, a->x, a->y, a->w, a->h);
    cairo_clip(cr);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
    /* each level paints its superlevel set over the lower ones */
    for (size_t k = 0; k + 1 < n; k++) {
        cairo_new_path(cr);
        rwy_contour_region_path(cr, a, f, levels[k]);
        rwy_set_color(cr, rwy_level_color(cm, k, n), 1);
        cairo_fill(cr);
    }
    cairo_restore(cr);
}

/* ---- lines ---------------------------------------------------------------- */

typedef struct seg {
    vtx a, b;
} seg;

typedef struct seg_ctx {
    seg *s;
    size_t n, cap;
    long *from;
    bool *is_end;
} seg_ctx;

/* The polygon's edges inside the cell (between two crossings) are the
 * level's line segments. */
static int add_segments(void *ctx, const vtx *p, int n)
{
    seg_ctx *c = ctx;
    for (int k = 0; k < n; k++) {
        const vtx *u = &p[k], *v = &p[(k + 1) % n];
        if (u->edge < 0 || v->edge < 0 || u->edge == v->edge)
            continue;
        if (RWY_GROW(c->s, c->n + 1, c->cap) != 0)
            return RWY_ENOMEM;
        c->from[u->edge] = (long)c->n;
        c->is_end[v->edge] = true;
        c->s[c->n++] = (seg){ *u, *v };
    }
    return 0;
}

int rwy_contour_lines(const rwy_field *f, double level, rwy_contour *out)
{
    *out = (rwy_contour){ 0 };
    if (f->nx < 2 || f->ny < 2)
        return 0;
    size_t nedges = f->ny * (f->nx - 1) + (f->ny - 1) * f->nx + f->nx;
    seg_ctx sc = { 0 };
    sc.from = malloc(nedges * sizeof *sc.from);
    sc.is_end = calloc(nedges, sizeof *sc.is_end);
    long *from = sc.from;
    bool *is_end = sc.is_end;
    if (!from || !is_end)
        goto oom;
    for (size_t e = 0; e < nedges; e++)
        from[e] = -1;
    if (each_polygon(f, level, add_segments, &sc) != 0)
        goto oom;
    seg *s = sc.s;
    size_t nseg = sc.n;
    bool *used = calloc(nseg ? nseg : 1, sizeof *used);
    out->v = calloc(nseg ? nseg : 1, sizeof *out->v);
    if (!used || !out->v) {
        free(used);
        goto oom;
    }
    /* open lines first (from a start no segment ends at), then loops */
    for (int pass = 0; pass < 2; pass++)
        for (size_t k = 0; k < nseg; k++) {
            if (used[k] || (pass == 0 && is_end[s[k].a.edge]))
                continue;
            size_t n = 0, cap = 0;   /* cap in doubles, two a point */
            double *xy = NULL;
            if (RWY_GROW(xy, 32, cap) != 0) {
                free(used);
                goto oom;
            }
            xy[n * 2] = s[k].a.x;
            xy[n * 2 + 1] = s[k].a.y;
            n++;
            long cur = (long)k;
            bool closed = false;
            while (cur >= 0 && !used[cur]) {
                used[cur] = true;
                if (RWY_GROW(xy, 2 * (n + 1), cap) != 0) {
                    free(xy);
                    free(used);
                    goto oom;
                }
                xy[n * 2] = s[cur].b.x;
                xy[n * 2 + 1] = s[cur].b.y;
                n++;
                long next = from[s[cur].b.edge];
                if (next == (long)k) {
                    closed = true;
                    n--;   /* the first point again */
                    break;
                }
                cur = next;
            }
            out->v[out->n++] = (rwy_polyline){ xy, n, closed };
        }
    free(used);
    free(from);
    free(is_end);
    free(s);
    return 0;
oom:
    free(sc.from);
    free(sc.is_end);
    free(sc.s);
    rwy_contour_free(out);
    return RWY_ENOMEM;
}

void rwy_contour_free(rwy_contour *c)
{
    for (size_t i = 0; i < c->n; i++)
        free(c->v[i].xy);
    free(c->v);
    *c = (rwy_contour){ 0 };
}

/* ---- labelled lines ------------------------------------------------------------ */

/* Strokes page points p[0..n) from arc length s0 to s1. */
static void stroke_between(cairo_t *cr, const double *p, size_t n, double s0,
                           double s1)
{
    double s = 0;
    bool pen = false;
    for (size_t k = 0; k + 1 < n; k++) {
        double x0 = p[2 * k], y0 = p[2 * k + 1], x1 = p[2 * k + 2], y1 = p[2 * k + 3];
        double l = hypot(x1 - x0, y1 - y0);
        if (l == 0)
            continue;
        double a = fmax(s0, s), b = fmin(s1, s + l);
        if (a < b) {
            double ta = (a - s) / l, tb = (b - s) / l;
            if (!pen)
                cairo_move_to(cr, x0 + ta * (x1 - x0), y0 + ta * (y1 - y0));
            cairo_line_to(cr, x0 + tb * (x1 - x0), y0 + tb * (y1 - y0));
            pen = true;
        } else {
            pen = false;
        }
        s += l;
    }
    cairo_stroke(cr);
}

/* The point and direction at arc length t along p. */
static void point_at(const double *p, size_t n, double t, double *x, double *y,
                     double *angle)
{
    double s = 0;
    for (size_t k = 0; k + 1 < n; k++) {
        double x0 = p[2 * k], y0 = p[2 * k + 1], x1 = p[2 * k + 2], y1 = p[2 * k + 3];
        double l = hypot(x1 - x0, y1 - y0);
        if (s + l >= t && l > 0) {
            double u = (t - s) / l;
            *x = x0 + u * (x1 - x0);
            *y = y0 + u * (y1 - y0);
            *angle = atan2(-(y1 - y0), x1 - x0) * 180 / M_PI;
            return;
        }
        s += l;
    }
    *x = p[2 * (n - 1)];
    *y = p[2 * (n - 1) + 1];
    *angle = 0;
}

static double luminance(rwy_rgb c)
{
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

int rwy_contour_draw_lines(cairo_t *cr, const rwy_axes *a, const rwy_field *f,
                           const double *levels, size_t n, const rwy_style *s,
                           bool labels, rwy_cmap fill, double font, rwy_placer *taken)
{
    double step = n > 1 ? levels[1] - levels[0] : 1;
    rwy_placer own = { .n = 0 }, *labs = taken ? taken : &own;
    cairo_save(cr);
    cairo_rectangle(cr, a->x, a->y, a->w, a->h);
    cairo_clip(cr);
    /* a level at the field's least or greatest value bounds a plateau,
     * not a slope: its line would trace the plateau's cells as boxes */
    double zlo = INFINITY, zhi = -INFINITY;
    for (size_t q = 0; q < f->nx * f->ny; q++)
        if (isfinite(f->z[q])) {
            zlo = fmin(zlo, f->z[q]);
            zhi = fmax(zhi, f->z[q]);
        }
    for (size_t k = 0; k < n; k++) {
        if (!(levels[k] > zlo && levels[k] < zhi))
            continue;
        rwy_contour c;
        int rc = rwy_contour_lines(f, levels[k], &c);
        if (rc != RWY_OK) {
            cairo_restore(cr);
            return rc;
        }
        rwy_rgb ink = s->color;
        double alpha = s->alpha > 0 ? s->alpha : 1;
        if (fill != RWY_CMAP_NONE) {
            /* the bands on either side of this level */
            rwy_rgb below = rwy_level_color(fill, k > 0 ? k - 1 : 0, n);
            rwy_rgb above = rwy_level_color(fill, k + 1 < n ? k : n - 2, n);
            if ((luminance(below) + luminance(above)) / 2 < 0.33) {
                ink = (rwy_rgb){ 1, 1, 1 };
                alpha = 0.8;
            }
        }
        char lab[64];
        rwy_tick_label(levels[k], step, lab, sizeof lab);
        double lw, lh;
        rwy_text_extent(cr, lab, font, &lw, &lh);
        for (size_t i = 0; i < c.n; i++) {
            const rwy_polyline *pl = &c.v[i];
            size_t np = pl->n + (pl->closed ? 1 : 0);
            double *p = malloc(np * 2 * sizeof *p);
            if (!p)
                continue;
            double len = 0;
            for (size_t q = 0; q < np; q++) {
                size_t src = q % pl->n;
                p[2 * q] = rwy_px(a, pl->xy[2 * src]);
                p[2 * q + 1] = rwy_py(a, pl->xy[2 * src + 1]);
                if (q > 0)
                    len += hypot(p[2 * q] - p[2 * q - 2], p[2 * q + 1] - p[2 * q - 1]);
            }
            rwy_set_color(cr, ink, alpha);
            cairo_set_line_width(cr, s->width);
            static const double dashed[] = { 4, 2.5 };
            cairo_set_dash(cr, s->dash == RWY_DASHED ? dashed : NULL,
                           s->dash == RWY_DASHED ? 2 : 0, 0);
            cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
            double gap = lw + 6;
            bool placed = false;
            /* the middle of the line, else a place further along, where
             * the label stays clear of the others and inside the axes */
            static const double at[] = { 0.5, 0.35, 0.65, 0.2, 0.8 };
            for (size_t t = 0; labels && len > 3 * gap && !placed && t < 5; t++) {
                double mid = len * at[t], x, y, ang;
                point_at(p, np, mid, &x, &y, &ang);
                /* keep the text upright */
                if (ang > 90)
                    ang -= 180;
                if (ang < -90)
                    ang += 180;
                double cs = fabs(cos(ang * M_PI / 180)), sn = fabs(sin(ang * M_PI / 180));
                double hx = (lw * cs + lh * sn) / 2 + 1, hy = (lw * sn + lh * cs) / 2 + 1;
                double box[4] = { x - hx, y - hy, x + hx, y + hy };
                bool free_here = box[0] >= a->x && box[2] <= a->x + a->w && box[1] >= a->y &&
                                 box[3] <= a->y + a->h;
                for (size_t q = 0; free_here && q < labs->n; q++)
                    free_here = !rwy_boxes_overlap(box, labs->box[q], 0);
                if (!free_here)
                    continue;
                if (labs->n == sizeof labs->box / sizeof labs->box[0])
                    continue;   /* no room to remember it: no label */
                memcpy(labs->box[labs->n++], box, sizeof box);
                stroke_between(cr, p, np, 0, mid - gap / 2);
                stroke_between(cr, p, np, mid + gap / 2, len);
                rwy_text(cr, RWY_TEXT_CONTOUR_LABEL, lab, font, x, y, 0.5, 0.5, ang);
                placed = true;
            }
            if (!placed)
                stroke_between(cr, p, np, 0, len + 1);
            free(p);
        }
        rwy_contour_free(&c);
    }
    cairo_restore(cr);
    return 0;
}

void rwy_hatch_cells(cairo_t *cr, const rwy_axes *a, const bool *mask, size_t nx, size_t ny,
                     double x0, double y0, double cw, double ch)
{
    cairo_save(cr);
    cairo_rectangle(cr, a->x, a->y, a->w, a->h);
    cairo_clip(cr);
    cairo_new_path(cr);
    bool any = false;
    for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++) {
            if (!mask[j * nx + i])
                continue;
            double px0 = rwy_px(a, x0 + (double)i * cw), px1 = rwy_px(a, x0 + (double)(i + 1) * cw);
            double py0 = rwy_py(a, y0 + (double)j * ch), py1 = rwy_py(a, y0 + (double)(j + 1) * ch);
            cairo_rectangle(cr, fmin(px0, px1), fmin(py0, py1), fabs(px1 - px0), fabs(py1 - py0));
            any = true;
        }
    if (any) {
        /* one clip of every masked cell, then lines across the axes: the
         * hatching runs on unbroken from cell to cell */
        cairo_clip(cr);
        cairo_set_source_rgba(cr, 0, 0, 0, 0.55);
        cairo_set_line_width(cr, 0.45);
        /* a few lines to a cell even where cells are small */
        double cell = fmin(fabs(rwy_px(a, x0 + cw) - rwy_px(a, x0)),
                           fabs(rwy_py(a, y0 + ch) - rwy_py(a, y0)));
        double gap = fmax(1.4, fmin(3.2, cell / 2.5));
        for (double d = -a->h; d < a->w; d += gap) {
            cairo_move_to(cr, a->x + d, a->y + a->h);
            cairo_line_to(cr, a->x + d + a->h, a->y);
        }
        cairo_stroke(cr);
    }
    cairo_restore(cr);
}
