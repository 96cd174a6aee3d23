/* plot.c: axes, ticks, lines, bands, bars, legends and colour bars. */
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "text.h"

static const rwy_rgb INK = { 0.15, 0.15, 0.15 };

double rwy_px(const rwy_axes *a, double x)
{
    return a->x + (x - a->x0) / (a->x1 - a->x0) * a->w;
}

double rwy_py(const rwy_axes *a, double y)
{
    return a->y + a->h - (y - a->y0) / (a->y1 - a->y0) * a->h;
}

/* ---- ticks ---------------------------------------------------------------- */

/* The nice number nearest x (round) or not below it: 1, 2, 5 x 10^k. */
static double nice_num(double x, bool round_it)
{
    double e = floor(log10(x)), f = x / pow(10, e), n;
    if (round_it)
        n = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
    else
        n = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
    return n * pow(10, e);
}

int rwy_nice_ticks(double lo, double hi, int target, double *t, int max,
                   double *step)
{
    if (!(hi > lo) || target < 2) {
        *step = 1;
        if (max > 0)
            t[0] = lo;
        return max > 0 ? 1 : 0;
    }
    double d = nice_num((hi - lo) / (target - 1), true);
    double first = ceil(lo / d - 1e-9) * d;
    int n = 0;
    for (double v = first; v <= hi + d * 1e-9 && n < max; v = first + n * d) {
        /* exact zero rather than -1e-17 */
        t[n++] = fabs(v) < d * 1e-9 ? 0 : v;
    }
    *step = d;
    return n;
}

void rwy_tick_label(double v, double step, char *buf, size_t n)
{
    int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
    /* a value between the steps (a level at half a step) keeps its digits */
    while (dec < 6 && fabs(v - round(v * pow(10, dec)) / pow(10, dec)) > 1e-9 * fmax(1, fabs(v)))
        dec++;
    snprintf(buf, n, "%.*f", dec, v);
    /* a proper minus sign */
    if (buf[0] == '-') {
        char tmp[64];
        snprintf(tmp, sizeof tmp, "\xe2\x88\x92%s", buf + 1);
        snprintf(buf, n, "%s", tmp);
    }
}

/* Ticks on [lo, hi] over len [pt], about target of them, thinned until
 * neighbouring labels keep a gap: along x their widths, along y their
 * heights, plus half the font. */
static int fitted_ticks(cairo_t *cr, double lo, double hi, int target, double len,
                        bool along_x, double font, double *t, double *step)
{
    int n = 0;
    for (int want = target; want >= 2; want--) {
        n = rwy_nice_ticks(lo, hi, want, t, 32, step);
        if (n < 2)
            return n;
        double need = 0;
        char lab[64];
        for (int i = 0; i < n; i++) {
            double w, h;
            rwy_tick_label(t[i], *step, lab, sizeof lab);
            rwy_text_extent(cr, lab, font, &w, &h);
            need = fmax(need, along_x ? w : h);
        }
        double gap = len * (*step) / (hi - lo);
        if (gap >= need + font * 0.5)
            return n;
    }
    /* not even two fit: the ends alone */
    n = rwy_nice_ticks(lo, hi, 2, t, 32, step);
    return n;
}

int rwy_axes_xticks(cairo_t *cr, const rwy_axes *a, const rwy_axis_opts *o, double *t,
                    double *step)
{
    double font = o->font > 0 ? o->font : 9;
    return fitted_ticks(cr, a->x0, a->x1, o->xticks ? o->xticks : 6, a->w, true, font, t,
                        step);
}

/* An axis label's size: lf, or smaller (to 70%) to keep within the axis
 * length it runs along (a colour bar's too). */
static double label_size(cairo_t *cr, const char *label, double lf, double len)
{
    double w, h;
    rwy_text_extent(cr, label, lf, &w, &h);
    return w <= len ? lf : fmax(lf * 0.7, lf * len / w);
}

void rwy_axes_draw(cairo_t *cr, const rwy_axes *a, const rwy_axis_opts *o)
{
    double font = o->font > 0 ? o->font : 9;
    double xt[32], yt[32], xs, ys;
    int nx = rwy_axes_xticks(cr, a, o, xt, &xs);
    int ny = o->yticks < 0 ? 0
           : fitted_ticks(cr, a->y0, a->y1, o->yticks ? o->yticks : 6, a->h, false, font,
                          yt, &ys);
    char lab[64];
    cairo_save(cr);
    if (o->grid) {
        cairo_set_line_width(cr, 0.5);
        cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
        for (int i = 0; i < nx; i++) {
            double px = rwy_px(a, xt[i]);
            cairo_move_to(cr, px, a->y);
            cairo_line_to(cr, px, a->y + a->h);
        }
        for (int i = 0; i < ny; i++) {
            double py = rwy_py(a, yt[i]);
            cairo_move_to(cr, a->x, py);
            cairo_line_to(cr, a->x + a->w, py);
        }
        cairo_stroke(cr);
    }
    /* frame and outward ticks */
    rwy_set_color(cr, INK, 1);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, a->x, a->y, a->w, a->h);
    cairo_stroke(cr);
    double tl = 3.5;
    for (int i = 0; i < nx; i++) {
        double px = rwy_px(a, xt[i]);
        cairo_move_to(cr, px, a->y + a->h);
        cairo_line_to(cr, px, a->y + a->h + tl);
        if (!o->hide_xticklabels) {
            rwy_tick_label(xt[i], xs, lab, sizeof lab);
            rwy_text(cr, RWY_TEXT_TICK, lab, font, px, a->y + a->h + tl + 1.5, 0.5, 0, 0);
        }
    }
    double ylab_w = 0;
    for (int i = 0; i < ny; i++) {
        double py = rwy_py(a, yt[i]);
        cairo_move_to(cr, a->x, py);
        cairo_line_to(cr, a->x - tl, py);
        if (!o->hide_yticklabels) {
            rwy_tick_label(yt[i], ys, lab, sizeof lab);
            double w, h;
            rwy_text_extent(cr, lab, font, &w, &h);
            ylab_w = fmax(ylab_w, w);
            rwy_text(cr, RWY_TEXT_TICK, lab, font, a->x - tl - 2, py, 1, 0.5, 0);
        }
    }
    cairo_stroke(cr);
    double lf = font * 1.1;
    rwy_set_color(cr, INK, 1);
    double xtick_w, xtick_h;
    rwy_text_extent(cr, "0", font, &xtick_w, &xtick_h);
    if (o->xlabel && !o->hide_xticklabels)
        rwy_text(cr, RWY_TEXT_LABEL, o->xlabel, label_size(cr, o->xlabel, lf, a->w),
                 a->x + a->w / 2,
                 a->y + a->h + tl + 1.5 + xtick_h + 3, 0.5, 0, 0);
    if (o->ylabel && !o->hide_yticklabels)
        rwy_text(cr, RWY_TEXT_LABEL, o->ylabel, label_size(cr, o->ylabel, lf, a->h),
                 a->x - tl - ylab_w - 6, a->y + a->h / 2, 0.5, 1,
                 90);
    if (o->title)
        rwy_text_fit(cr, RWY_TEXT_TITLE, o->title, o->title_size > 0 ? o->title_size : lf,
                     o->title_size > 0 ? o->title_size : font * 0.8, a->x + a->w / 2,
                     a->y - 5, 0.5, 1, a->w);
    cairo_restore(cr);
}

/* ---- plots ---------------------------------------------------------------- */

static void clip_to(cairo_t *cr, const rwy_axes *a)
{
    cairo_rectangle(cr, a->x, a->y, a->w, a->h);
    cairo_clip(cr);
}

static void apply_style(cairo_t *cr, const rwy_style *s)
{
    rwy_set_color(cr, s->color, s->alpha > 0 ? s->alpha : 1);
    cairo_set_line_width(cr, s->width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    static const double dashed[] = { 5, 3 }, dotted[] = { 1.2, 2.2 };
    if (s->dash == RWY_DASHED)
        cairo_set_dash(cr, dashed, 2, 0);
    else if (s->dash == RWY_DOTTED) {
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        cairo_set_dash(cr, dotted, 2, 0);
    } else
        cairo_set_dash(cr, NULL, 0, 0);
}

void rwy_path_dimension(cairo_t *cr, double x0, double x1, double y, double tick)
{
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
    cairo_move_to(cr, x0, y - tick);
    cairo_line_to(cr, x0, y + tick);
    cairo_move_to(cr, x1, y - tick);
    cairo_line_to(cr, x1, y + tick);
}

void rwy_plot_line(cairo_t *cr, const rwy_axes *a, const double *x,
                   const double *y, size_t n, const rwy_style *s)
{
    if (s->width > 0) {
        cairo_save(cr);
        clip_to(cr, a);
        apply_style(cr, s);
        bool pen = false;
        for (size_t i = 0; i < n; i++) {
            if (!isfinite(x[i]) || !isfinite(y[i])) {
                pen = false;
                continue;
            }
            if (pen)
                cairo_line_to(cr, rwy_px(a, x[i]), rwy_py(a, y[i]));
            else
                cairo_move_to(cr, rwy_px(a, x[i]), rwy_py(a, y[i]));
            pen = true;
        }
        cairo_stroke(cr);
        cairo_restore(cr);
    }
    if (s->marker != RWY_NONE)
        rwy_plot_markers(cr, a, x, y, n, s);
}

static void marker_path(cairo_t *cr, rwy_marker m, double px, double py, double r)
{
    switch (m) {
    case RWY_SQUARE:
        cairo_rectangle(cr, px - r * 0.89, py - r * 0.89, 1.78 * r, 1.78 * r);
        break;
    case RWY_TRIANGLE:
        cairo_move_to(cr, px, py - 1.2 * r);
        cairo_line_to(cr, px + 1.05 * r, py + 0.6 * r);
        cairo_line_to(cr, px - 1.05 * r, py + 0.6 * r);
        cairo_close_path(cr);
        break;
    default:
        cairo_new_sub_path(cr);
        cairo_arc(cr, px, py, r, 0, 2 * M_PI);
        break;
    }
}

void rwy_plot_markers(cairo_t *cr, const rwy_axes *a, const double *x,
                      const double *y, size_t n, const rwy_style *s)
{
    cairo_save(cr);
    clip_to(cr, a);
    double r = (s->marker_size > 0 ? s->marker_size : 4) / 2;
    rwy_marker m = s->marker == RWY_NONE ? RWY_CIRCLE : s->marker;
    for (size_t i = 0; i < n; i++)
        if (isfinite(x[i]) && isfinite(y[i]))
            marker_path(cr, m, rwy_px(a, x[i]), rwy_py(a, y[i]), r);
    rwy_set_color(cr, s->color, s->alpha > 0 ? s->alpha : 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
    cairo_restore(cr);
}

void rwy_plot_band(cairo_t *cr, const rwy_axes *a, const double *x,
                   const double *lo, const double *hi, size_t n, rwy_rgb c,
                   double alpha)
{
    cairo_save(cr);
    clip_to(cr, a);
    rwy_set_color(cr, c, alpha);
    for (size_t i = 0; i < n;) {
        /* one polygon per run of defined points */
        while (i < n && !(isfinite(x[i]) && isfinite(lo[i]) && isfinite(hi[i])))
            i++;
        size_t j = i;
        while (j < n && isfinite(x[j]) && isfinite(lo[j]) && isfinite(hi[j]))
            j++;
        if (j - i >= 2) {
            cairo_move_to(cr, rwy_px(a, x[i]), rwy_py(a, hi[i]));
            for (size_t k = i + 1; k < j; k++)
                cairo_line_to(cr, rwy_px(a, x[k]), rwy_py(a, hi[k]));
            for (size_t k = j; k-- > i;)
                cairo_line_to(cr, rwy_px(a, x[k]), rwy_py(a, lo[k]));
            cairo_close_path(cr);
            cairo_fill(cr);
        }
        i = j;
    }
    cairo_restore(cr);
}

void rwy_plot_bars(cairo_t *cr, const rwy_axes *a, const double *edges,
                   const double *h, size_t n, rwy_rgb fill, double alpha,
                   rwy_rgb edge)
{
    cairo_save(cr);
    clip_to(cr, a);
    for (size_t i = 0; i < n; i++) {
        double x0 = rwy_px(a, edges[i]), x1 = rwy_px(a, edges[i + 1]);
        double y0 = rwy_py(a, 0), y1 = rwy_py(a, h[i]);
        cairo_rectangle(cr, x0, y1, x1 - x0, y0 - y1);
    }
    rwy_set_color(cr, fill, alpha);
    cairo_fill_preserve(cr);
    rwy_set_color(cr, edge, 1);
    cairo_set_line_width(cr, 0.4);
    cairo_stroke(cr);
    cairo_restore(cr);
}

/* ---- legends and colour bars ------------------------------------------------ */

#define LEGEND_PAD 5
#define LEGEND_KEY 18
#define LEGEND_GAP 5

static double legend_line_h(double font)
{
    return font * 1.45;
}

/* One entry's key at (kx, cy) and its text after it. */
static void legend_entry(cairo_t *cr, const rwy_legend_entry *e, double kx, double cy,
                         double font)
{
    if (e->patch) {
        rwy_set_color(cr, e->style.color, e->style.alpha > 0 ? e->style.alpha : 1);
        cairo_rectangle(cr, kx + 3, cy - font * 0.35, LEGEND_KEY - 6, font * 0.7);
        cairo_fill(cr);
    } else {
        if (e->style.width > 0) {
            apply_style(cr, &e->style);
            cairo_move_to(cr, kx, cy);
            cairo_line_to(cr, kx + LEGEND_KEY, cy);
            cairo_stroke(cr);
            cairo_set_dash(cr, NULL, 0, 0);
        }
        if (e->style.marker != RWY_NONE) {
            marker_path(cr, e->style.marker, kx + LEGEND_KEY / 2, cy,
                        (e->style.marker_size > 0 ? e->style.marker_size : 4) / 2);
            rwy_set_color(cr, e->style.color, 1);
            cairo_fill(cr);
        }
    }
    rwy_set_color(cr, INK, 1);
    rwy_text(cr, RWY_TEXT_LEGEND, e->label, font, kx + LEGEND_KEY + LEGEND_GAP, cy, 0, 0.5,
             0);
}

void rwy_legend_size(cairo_t *cr, const rwy_legend_entry *e, size_t n, double font,
                     double *bw, double *bh)
{
    double wmax = 0;
    for (size_t i = 0; i < n; i++) {
        double w, h;
        rwy_text_extent(cr, e[i].label, font, &w, &h);
        wmax = fmax(wmax, w);
    }
    *bw = LEGEND_PAD * 2 + LEGEND_KEY + LEGEND_GAP + wmax;
    *bh = LEGEND_PAD * 2 + legend_line_h(font) * (double)n;
}

bool rwy_legend_fits(cairo_t *cr, const rwy_axes *a, const rwy_legend_entry *e, size_t n,
                     double font)
{
    double bw, bh;
    rwy_legend_size(cr, e, n, font, &bw, &bh);
    return bw <= a->w * 0.6 && bh <= a->h * 0.7;
}

void rwy_legend(cairo_t *cr, const rwy_axes *a, const rwy_legend_entry *e,
                size_t n, int corner, double font)
{
    if (n == 0)
        return;
    double bw, bh, line_h = legend_line_h(font);
    rwy_legend_size(cr, e, n, font, &bw, &bh);
    double bx = corner == 0 || corner == 2 ? a->x + a->w - bw - 6 : a->x + 6;
    double by = corner <= 1 ? a->y + 6 : a->y + a->h - bh - 6;
    cairo_save(cr);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.25);
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
    for (size_t i = 0; i < n; i++)
        legend_entry(cr, &e[i], bx + LEGEND_PAD, by + LEGEND_PAD + line_h * ((double)i + 0.5),
                     font);
    cairo_restore(cr);
}

/* The entries flowed into rows across w: how many rows, and each entry's
 * offset (when x is given). */
static size_t legend_flow(cairo_t *cr, const rwy_legend_entry *e, size_t n, double w,
                          double font, double *x, size_t *row)
{
    double at = 0;
    size_t rows = n ? 1 : 0;
    for (size_t i = 0; i < n; i++) {
        double tw, th;
        rwy_text_extent(cr, e[i].label, font, &tw, &th);
        double ew = LEGEND_KEY + LEGEND_GAP + tw + font * 1.5;
        if (at > 0 && at + ew > w) {
            rows++;
            at = 0;
        }
        if (x) {
            x[i] = at;
            row[i] = rows - 1;
        }
        at += ew;
    }
    return rows;
}

double rwy_legend_below_height(cairo_t *cr, const rwy_legend_entry *e, size_t n, double w,
                               double font)
{
    return (double)legend_flow(cr, e, n, w, font, NULL, NULL) * legend_line_h(font);
}

void rwy_legend_below(cairo_t *cr, double x, double y, double w, const rwy_legend_entry *e,
                      size_t n, double font)
{
    double off[64];
    size_t row[64];
    if (n > 64)
        n = 64;
    legend_flow(cr, e, n, w, font, off, row);
    cairo_save(cr);
    for (size_t i = 0; i < n; i++)
        legend_entry(cr, &e[i], x + off[i],
                     y + legend_line_h(font) * ((double)row[i] + 0.5), font);
    cairo_restore(cr);
}

rwy_rgb rwy_level_color(rwy_cmap cm, size_t i, size_t n)
{
    if (cm == RWY_CMAP_DIVERGING || cm == RWY_CMAP_DIVERGING_R) {
        /* by the band's middle, so that symmetric levels about 0 put the
         * palest bands either side of it */
        double t = n > 1 ? ((double)i + 0.5) / (double)(n - 1) : 0.5;
        return rwy_diverging(cm == RWY_CMAP_DIVERGING ? t : 1 - t);
    }
    return rwy_viridis(n > 2 ? (double)i / (double)(n - 2) : 0.5);
}

/* The widest level label of a colour bar [pt]. */
static double colorbar_label_w(cairo_t *cr, const double *levels, size_t n, double font)
{
    double step = n > 1 ? levels[1] - levels[0] : 1, most = 0, w, h;
    char lab[64];
    for (size_t i = 0; i < n; i++) {
        rwy_tick_label(levels[i], step, lab, sizeof lab);
        rwy_text_extent(cr, lab, font, &w, &h);
        most = fmax(most, w);
    }
    return most;
}

double rwy_colorbar_width(cairo_t *cr, const double *levels, size_t n, const char *label,
                          double font, double w)
{
    double lw, lh = 0;
    if (label)
        rwy_text_extent(cr, label, font * 1.1, &lw, &lh);
    return w + 5 + colorbar_label_w(cr, levels, n, font) + 4 + lh + 2;
}

void rwy_colorbar(cairo_t *cr, double x, double y, double w, double h,
                  const double *levels, size_t n, rwy_cmap cm, const char *label, double font)
{
    if (n < 2)
        return;
    cairo_save(cr);
    double span = levels[n - 1] - levels[0];
    for (size_t i = 0; i + 1 < n; i++) {
        double y0 = y + h - (levels[i] - levels[0]) / span * h;
        double y1 = y + h - (levels[i + 1] - levels[0]) / span * h;
        rwy_set_color(cr, rwy_level_color(cm, i, n), 1);
        /* overlap by a hair so no seam shows between bands */
        cairo_rectangle(cr, x, y1 - 0.2, w, y0 - y1 + 0.4);
        cairo_fill(cr);
    }
    rwy_set_color(cr, INK, 1);
    cairo_set_line_width(cr, 0.6);
    cairo_rectangle(cr, x, y, w, h);
    cairo_stroke(cr);
    /* every k-th level, k as small as keeps the labels apart */
    double tw, th;
    rwy_text_extent(cr, "0", font, &tw, &th);
    double spacing = h / (double)(n - 1);
    double need = spacing > 0 ? ceil(th * 1.1 / spacing) : (double)n;
    size_t every = !(need >= 1) ? 1 : need > (double)n ? n : (size_t)need;
    double step = n > 1 ? levels[1] - levels[0] : 1;
    char lab[64];
    for (size_t i = 0; i < n; i += every) {
        double py = y + h - (levels[i] - levels[0]) / span * h;
        cairo_move_to(cr, x + w, py);
        cairo_line_to(cr, x + w + 3, py);
        cairo_stroke(cr);
        rwy_tick_label(levels[i], step, lab, sizeof lab);
        rwy_text(cr, RWY_TEXT_COLORBAR, lab, font, x + w + 5, py, 0, 0.5, 0);
    }
    if (label) {
        double lx = x + w + 5 + colorbar_label_w(cr, levels, n, font) + 4;
        rwy_text(cr, RWY_TEXT_COLORBAR, label, label_size(cr, label, font * 1.1, h), lx,
                 y + h / 2, 0.5, 0, 90);
    }
    cairo_restore(cr);
}

void rwy_panel_grid(double x, double y, double w, double h, int rows, int cols,
                    double hgap, double vgap, rwy_axes *out)
{
    double pw = (w - hgap * (cols - 1)) / cols, ph = (h - vgap * (rows - 1)) / rows;
    for (int r = 0; r < rows; r++)
        for (int c = 0; c < cols; c++) {
            rwy_axes *a = &out[r * cols + c];
            a->x = x + c * (pw + hgap);
            a->y = y + r * (ph + vgap);
            a->w = pw;
            a->h = ph;
        }
}

/* The height a title takes over a panel w wide, as rwy_axes_draw() sets
 * it, and its gap. */
static double title_height(cairo_t *cr, const char *title, double size, double w)
{
    if (!title)
        return 0;
    double tw, th;
    rwy_text_fit_extent(cr, title, size, size, w, &tw, &th);
    return th + 5;
}

void rwy_panels_fit(cairo_t *cr, double w, double h, int rows, int cols,
                    rwy_panel_text *t, rwy_axes *out)
{
    double font = t->font > 0 ? t->font : 9, lf = font * 1.1, pad = font * 0.6;
    double tw, th;
    /* the widest y tick label over the range */
    double yt[32], ys, ytick_w = 0;
    int ny = rwy_nice_ticks(t->ylo, t->yhi, 6, yt, 32, &ys);
    char lab[64];
    for (int i = 0; i < ny; i++) {
        rwy_tick_label(yt[i], ys, lab, sizeof lab);
        rwy_text_extent(cr, lab, font, &tw, &th);
        ytick_w = fmax(ytick_w, tw);
    }
    rwy_text_extent(cr, "0", font, &tw, &th);
    double xtick_h = th, ylab_h = 0, xlab_h = 0;
    if (t->ylabel) {
        rwy_text_extent(cr, t->ylabel, lf, &tw, &th);
        ylab_h = th;
    }
    if (t->xlabel) {
        rwy_text_extent(cr, t->xlabel, lf, &tw, &th);
        xlab_h = th;
    }
    /* as rwy_axes_draw() puts them: tick 3.5, labels 2 and 6 beyond */
    double left = pad + ylab_h + 6 + ytick_w + 2 + 3.5;
    double foot = 3.5 + 1.5 + xtick_h + (t->xlabel ? 3 + xlab_h : 0) + pad;
    double hgap = t->own_y ? left : font * 1.6;
    double vfoot = t->own_x ? foot : font * 0.8;
    /* titles depend on the panels' width, which does not on them */
    /* the last x tick label is centred on the frame's right edge */
    double right = fmax(t->right, font * 1.6);
    double pw = (w - left - right - hgap * (cols - 1)) / cols;
    double heads[64] = { 0 }, sum_heads = 0;
    t->title_size = lf;
    for (int r = 0; r < rows * cols && t->titles; r++)
        if (t->titles[r])
            t->title_size = fmin(t->title_size,
                                 rwy_text_fit_size(cr, t->titles[r], lf, font * 0.8, pw));
    for (int r = 0; r < rows && r < 64; r++) {
        for (int c = 0; c < cols; c++) {
            const char *ti = t->titles ? t->titles[r * cols + c] : NULL;
            heads[r] = fmax(heads[r], title_height(cr, ti, t->title_size, pw));
        }
        heads[r] = fmax(heads[r], pad);
        sum_heads += heads[r];
    }
    double ph = (h - sum_heads - foot - t->bottom - vfoot * (rows - 1) - pad * 0.5) / rows;
    double y = pad * 0.5;
    for (int r = 0; r < rows; r++) {
        y += heads[r < 64 ? r : 63];
        for (int c = 0; c < cols; c++) {
            rwy_axes *a = &out[r * cols + c];
            a->x = t->x0 + left + c * (pw + hgap);
            a->y = y;
            a->w = pw;
            a->h = ph;
        }
        y += ph + vfoot;
    }
}

bool rwy_place_text(cairo_t *cr, rwy_placer *pl, rwy_text_kind kind, const char *markup,
                    double size, double x, double y, double gap, const rwy_axes *a)
{
    double w, h;
    rwy_text_extent(cr, markup, size, &w, &h);
    /* anchor (halign, valign) and offset of each place tried */
    static const double at[4][4] = {
        { 0.5, 1, 0, -1 }, { 0.5, 0, 0, 1 }, { 0, 0.5, 1, 0 }, { 1, 0.5, -1, 0 },
    };
    for (int k = 0; k < 4; k++) {
        double px = x + at[k][2] * gap, py = y + at[k][3] * gap;
        double box[4] = { px - at[k][0] * w, py - at[k][1] * h, px - at[k][0] * w + w,
                          py - at[k][1] * h + h };
        bool ok = box[0] >= a->x && box[2] <= a->x + a->w && box[1] >= a->y &&
                  box[3] <= a->y + a->h;
        for (size_t i = 0; ok && i < pl->n; i++)
            ok = !rwy_boxes_overlap(box, pl->box[i], 0);
        if (!ok)
            continue;
        if (pl->n < sizeof pl->box / sizeof pl->box[0])
            memcpy(pl->box[pl->n++], box, sizeof box);
        rwy_text(cr, kind, markup, size, px, py, at[k][0], at[k][1], 0);
        return true;
    }
    return false;
}

void rwy_placer_block(rwy_placer *pl, double x0, double y0, double x1, double y1)
{
    if (pl->n < sizeof pl->box / sizeof pl->box[0]) {
        double b[4] = { x0, y0, x1, y1 };
        memcpy(pl->box[pl->n++], b, sizeof b);
    }
}

int rwy_legend_corner(cairo_t *cr, const rwy_axes *a, const rwy_legend_entry *e,
                      size_t ne, double font, const double *x, const double *y, size_t n,
                      size_t *covered)
{
    double bw, bh;
    rwy_legend_size(cr, e, ne, font, &bw, &bh);
    int best = 0;
    size_t fewest = (size_t)-1;
    /* upper left, upper right, lower right, lower left: the usual order */
    static const int order[4] = { 1, 0, 2, 3 };
    for (int k = 0; k < 4; k++) {
        int c = order[k];
        double bx = c == 0 || c == 2 ? a->x + a->w - bw - 6 : a->x + 6;
        double by = c <= 1 ? a->y + 6 : a->y + a->h - bh - 6;
        size_t hits = 0;
        for (size_t i = 0; i < n; i++) {
            double px = rwy_px(a, x[i]), py = rwy_py(a, y[i]);
            hits += px >= bx - 3 && px <= bx + bw + 3 && py >= by - 3 && py <= by + bh + 3;
        }
        if (hits < fewest) {
            fewest = hits;
            best = c;
        }
    }
    if (covered)
        *covered = fewest;
    return best;
}

bool rwy_legend_inside(cairo_t *cr, const rwy_axes *a, const rwy_legend_entry *e, size_t ne,
                       double font, const double *x, const double *y, size_t n, int *corner)
{
    size_t covered = 0;
    if (!rwy_legend_fits(cr, a, e, ne, font))
        return false;
    *corner = rwy_legend_corner(cr, a, e, ne, font, x, y, n, &covered);
    return covered == 0;
}
