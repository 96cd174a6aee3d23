/* fig_contours.c: maps over (beta_SI, beta_DW), or over aircraft counts
 * for an atc sweep, a panel per mode and P_A, filled levels with labelled
 * contour lines and one colour bar:
 *   contours, a metric (the paper's figures 6-8, 12-14 and the appendix's);
 *   delta, the difference a link makes to it: each P_A against P_A = 1,
 *   or datalink against voice, on a diverging scale. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include "../src/grow.h"
#include "../src/tables.h"
#include "figure.h"
#include "text.h"

static const char *const mode_titles[2] = { "Voice (VHF)", "Datalink (RPAS/CPDLC)" };

/* The metric's unit, for the hatching's key. */
static const char *metric_unit(rwy_metric m, bool counts)
{
    return m == RWY_METRIC_IMMEDIATE ? "" : m == RWY_METRIC_HOLDING ? (counts ? "km" : "s")
                                                                     : "aircraft/h";
}

/* Whether two panels' grids hold the same values (empty nodes alike). */
static bool same_grid(const rwy_grid *a, const rwy_grid *b)
{
    if (a->cells == 0 || a->f.nx != b->f.nx || a->f.ny != b->f.ny)
        return false;
    for (size_t k = 0; k < a->f.nx * a->f.ny; k++)
        if (!(a->z[k] == b->z[k] || (isnan(a->z[k]) && isnan(b->z[k]))))
            return false;
    return true;
}

/* A page of maps: what contours and delta have drawn into grids. */
typedef struct map_page {
    size_t rows, cols;
    rwy_grid *g;              /* rows x cols, in the paper's orientation */
    const char **titles;
    double xr[2], yr[2];      /* the axes' extent */
    const char *xlabel, *ylabel, *bar_label, *unit;
    rwy_cmap cmap;
    double lo, hi;            /* the colour scale's range before levels */
    bool centred;             /* levels at odd half steps about 0 over [-hi, hi],
                                 so that one pale band holds no difference */
} map_page;

/* Levels at +-(k + 1/2) step covering [-most, most] (--levels as given):
 * the middle band straddles 0. */
static size_t centred_levels(const rwy_fig_opts *o, double most, double *lv, size_t max)
{
    if (o->levels_given)
        return rwy_fig_levels(o, -most, most, lv, max);
    double t[64], step;
    rwy_nice_ticks(-most, most, 10, t, 64, &step);
    size_t half = (size_t)fmax(0, ceil(most / step - 0.5 - 1e-9));
    if (2 * half + 2 > max)
        half = (max - 2) / 2;
    size_t n = 0;
    for (size_t k = 0; k <= 2 * half + 1; k++)
        lv[n++] = ((double)k - (double)half - 0.5) * step;
    return n;
}

/* The axes' extent (rates from 0 to 1/T_sep, counts over the cells) and
 * labels, in the orientation o asks for. */
static void map_axes(const rwy_fig_opts *o, const rwy_cells *c, double tsep, map_page *pg)
{
    double dw[2] = { 0, 3600.0 / tsep }, si[2] = { 0, 3600.0 / tsep };
    if (c->counts) {
        dw[0] = si[0] = INFINITY;
        dw[1] = si[1] = -INFINITY;
        for (size_t i = 0; i < c->n; i++) {
            dw[0] = fmin(dw[0], c->v[i].dw_lo);
            dw[1] = fmax(dw[1], c->v[i].dw_hi);
            si[0] = fmin(si[0], c->v[i].si_lo);
            si[1] = fmax(si[1], c->v[i].si_hi);
        }
    }
    const char *dwlabel = c->counts ? "N<sub>DW</sub> [aircraft]" : "β<sub>DW</sub> [aircraft/h]";
    const char *silabel = c->counts ? "N<sub>SI</sub> [aircraft]" : "β<sub>SI</sub> [aircraft/h]";
    /* the paper's orientation: beta_SI across */
    const double *x = o->swap_axes ? dw : si, *y = o->swap_axes ? si : dw;
    pg->xr[0] = x[0];
    pg->xr[1] = x[1];
    pg->yr[0] = y[0];
    pg->yr[1] = y[1];
    pg->xlabel = o->swap_axes ? dwlabel : silabel;
    pg->ylabel = o->swap_axes ? silabel : dwlabel;
}

/* Draws the page: levels over [lo, hi], panels fitted around their text,
 * fills, labelled lines, the hatching of --ci-mask and one colour bar. */
static int map_draw(rwy_canvas *cv, const rwy_fig_opts *o, const map_page *pg, char *err,
                    size_t errlen)
{
    size_t rows = pg->rows, cols = pg->cols, np = rows * cols;
    double lv[64];
    size_t nl = pg->centred ? centred_levels(o, pg->hi, lv, 64)
                            : rwy_fig_levels(o, pg->lo, pg->hi, lv, 64);
    /* a centred scale is clipped at its ends: what lies below it takes its
     * lowest band (above, the highest, as on any scale) */
    double fill_lv[64];
    memcpy(fill_lv, lv, nl * sizeof *lv);
    if (pg->centred)
        fill_lv[0] = -DBL_MAX;
    cairo_t *cr = cv->cr;
    double f = o->font;
    rwy_axes *ax = calloc(np, sizeof *ax);
    if (!ax)
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    double right = rwy_colorbar_width(cr, lv, nl, pg->bar_label, f * 0.9, 1.1 * f) + 1.6 * f;
    rwy_panel_text pt = { .font = f, .xlabel = pg->xlabel, .ylabel = pg->ylabel,
                          .titles = pg->titles, .ylo = pg->yr[0], .yhi = pg->yr[1],
                          .right = right };
    /* --ci-mask: a share of the colour scale, and its key below */
    double limit = o->ci_mask * (lv[nl - 1] - lv[0]);
    char key[256];
    if (o->ci_mask > 0) {
        rwy_hatch_key_text(o->ci_mask, limit, pg->unit, key, sizeof key);
        pt.bottom = rwy_hatch_key_height(cr, key, cv->width - 2 * f, f * 0.85) + f * 0.8;
    }
    rwy_panels_fit(cr, cv->width, cv->height, (int)rows, (int)cols, &pt, ax);
    if (o->ci_mask > 0)
        rwy_hatch_key(cr, key, ax[0].x, cv->height - pt.bottom + f * 0.3,
                      cv->width - ax[0].x - f, f * 0.85);
    rwy_style line = { .color = { 0.1, 0.1, 0.1 }, .alpha = 0.55, .width = 0.5 };
    int rc = 0;
    for (size_t r = 0; r < rows && rc == 0; r++)
        for (size_t m = 0; m < cols && rc == 0; m++) {
            rwy_axes *a = &ax[r * cols + m];
            a->x0 = pg->xr[0];
            a->x1 = pg->xr[1];
            a->y0 = pg->yr[0];
            a->y1 = pg->yr[1];
            const rwy_grid *q = &pg->g[r * cols + m];
            if (q->cells > 0) {
                rwy_contour_fill(cr, a, &q->f, fill_lv, nl, pg->cmap);
                if (rwy_contour_draw_lines(cr, a, &q->f, lv, nl, &line, true, pg->cmap,
                                           f * 0.78, NULL) != 0 ||
                    (o->ci_mask > 0 && rwy_grid_hatch(cr, a, q, limit) != 0)) {
                    rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
                    break;
                }
            } else {
                rwy_text(cr, RWY_TEXT_ANNOTATION, "no data", f, a->x + a->w / 2, a->y + a->h / 2,
                         0.5, 0.5, 0);
            }
            rwy_axis_opts ao = {
                .xlabel = pg->xlabel, .ylabel = pg->ylabel, .title = pg->titles[r * cols + m],
                .font = f, .title_size = pt.title_size,
                .hide_xticklabels = r + 1 < rows, .hide_yticklabels = m > 0,
            };
            rwy_axes_draw(cr, a, &ao);
        }
    if (rc == 0) {
        double bar_y = ax[0].y, bar_h = ax[np - 1].y + ax[np - 1].h - bar_y;
        rwy_colorbar(cr, cv->width - right + 1.2 * f, bar_y, 1.1 * f, bar_h, lv, nl, pg->cmap,
                     pg->bar_label, f * 0.9);
    }
    free(ax);
    return rc;
}

/* The modes in the data, voice first (an atc sweep has datalink only). */
static size_t data_modes(const rwy_cells *c, rwy_mode *modes)
{
    size_t nm = 0;
    for (int m = 0; m < 2; m++)
        for (size_t i = 0; i < c->n; i++)
            if (c->v[i].mode == (rwy_mode)m) {
                modes[nm++] = (rwy_mode)m;
                break;
            }
    return nm;
}

/* A page of rows x cols grids and titles of 160 bytes: 0 or RWY_ENOMEM. */
static int page_alloc(map_page *pg, size_t rows, size_t cols, char (**titles)[160], char *err,
                      size_t errlen)
{
    size_t np = rows * cols;
    pg->rows = rows;
    pg->cols = cols;
    pg->g = calloc(np, sizeof *pg->g);
    pg->titles = calloc(np, sizeof *pg->titles);
    *titles = calloc(np, sizeof **titles);
    if (!pg->g || !pg->titles || !*titles)
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    for (size_t i = 0; i < np; i++)
        pg->titles[i] = (*titles)[i];
    return 0;
}

static void page_free(map_page *pg, char (*titles)[160])
{
    for (size_t i = 0; pg->g && i < pg->rows * pg->cols; i++)
        rwy_grid_free(&pg->g[i]);
    free(pg->g);
    free(pg->titles);
    free(titles);
}

/* The metric's grid of one panel, in the paper's orientation unless
 * --swap-axes. */
static int panel_grid(const rwy_fig_opts *o, const rwy_cells *c, rwy_mode mode, double pa,
                      rwy_grid *g, char *err, size_t errlen)
{
    int rc = rwy_fig_grid(c, mode, pa, o->metric, o->smooth, g, err, errlen);
    if (rc == 0 && !o->swap_axes)
        rc = rwy_grid_transpose(g, err, errlen);
    return rc;
}

/* The closed forms of a theory table (throughput or the sparse-traffic
 * immediate-turn fraction) as one panel: their grid's nodes as they are. */
static int theory_contours(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    if (o->metric == RWY_METRIC_HOLDING)
        return rwy_fail(err, errlen, RWY_EINPUT, "%s: --metric holding: a table of rwycap "
                        "theory has throughput and immediate turns, no holding", o->input);
    rwy_theory_table t;
    int rc = rwy_theory_read(o->input, &t, err, errlen);
    if (rc != 0)
        return rc;
    map_page pg = { .cmap = RWY_CMAP_VIRIDIS, .bar_label = rwy_metric_label(o->metric, false),
                    .unit = metric_unit(o->metric, false), .lo = 0,
                    .hi = o->metric == RWY_METRIC_IMMEDIATE ? 1 : 3600.0 / t.tsep };
    char (*titles)[160] = NULL;
    if ((rc = page_alloc(&pg, 1, 1, &titles, err, errlen)) != 0)
        goto out;
    rwy_cells none = { 0 };
    map_axes(o, &none, t.tsep, &pg);
    /* no-break spaces keep "P_A = 1" on one line when the title wraps */
    snprintf(titles[0], sizeof titles[0], "%s%s: no delays, P<sub>A</sub>\u00a0=\u00a01",
             o->metric == RWY_METRIC_IMMEDIATE ? "Sparse-traffic closed form"
                                               : "Closed form",
             t.pairs ? ", fleet's pairs" : ", appendix A");
    /* the grid takes the table's arrays */
    rwy_grid *g = &pg.g[0];
    bool imm = o->metric == RWY_METRIC_IMMEDIATE;
    *g = (rwy_grid){ .x = t.si, .y = t.dw, .z = imm ? t.imm : t.thr, .cells = t.nsi * t.ndw };
    g->f = (rwy_field){ t.nsi, t.ndw, g->x, g->y, g->z };
    free(imm ? t.thr : t.imm);
    t = (rwy_theory_table){ 0 };
    if (o->swap_axes && (rc = rwy_grid_transpose(g, err, errlen)) != 0)
        goto out;
    rc = map_draw(cv, o, &pg, err, errlen);
out:
    page_free(&pg, titles);
    rwy_theory_free(&t);
    return rc;
}

int rwy_fig_contours(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    rwy_table_kind kind;
    if (o->input && rwy_table_kind_of(o->input, &kind, err, errlen) == 0 &&
        kind == RWY_TABLE_THEORY)
        return theory_contours(cv, o, err, errlen);
    rwy_cells cells;
    double tsep;
    bool ideal;
    int rc = rwy_fig_cells(o, false, &cells, &tsep, &ideal, err, errlen);
    if (rc != 0)
        return rc;
    rwy_mode modes[2];
    size_t nm = data_modes(&cells, modes);
    map_page pg = { .cmap = RWY_CMAP_VIRIDIS,
                    .bar_label = rwy_metric_label_of(o->metric, &cells),
                    .unit = metric_unit(o->metric, cells.counts) };
    char (*titles)[160] = NULL;
    size_t rows = o->n_pa, cols = nm ? nm : 1;
    if ((rc = page_alloc(&pg, rows, cols, &titles, err, errlen)) != 0)
        goto out;
    map_axes(o, &cells, tsep, &pg);
    double lo = INFINITY, hi = -INFINITY;
    size_t with_data = 0;
    for (size_t r = 0; r < rows; r++)
        for (size_t m = 0; m < nm; m++) {
            rwy_grid *q = &pg.g[r * cols + m];
            if ((rc = panel_grid(o, &cells, modes[m], o->pa[r], q, err, errlen)) != 0)
                goto out;
            for (size_t k = 0; k < q->f.nx * q->f.ny; k++)
                if (isfinite(q->z[k])) {
                    lo = fmin(lo, q->z[k]);
                    hi = fmax(hi, q->z[k]);
                }
            with_data += q->cells > 0;
        }
    if (with_data == 0) {
        snprintf(err, errlen, "%s: no cells at the P_A asked for (--pa)", o->input);
        rc = RWY_EINPUT;
        goto out;
    }
    /* one colour scale per metric, whatever the panels hold, so that the
     * main and the appendix figures compare: throughput 0 to 3600/T_sep
     * (the runway's bound), immediate turns 0 to 1, holding from 0 to the
     * most any panel shows */
    if (o->metric == RWY_METRIC_THROUGHPUT && !cells.counts) {
        lo = 0;
        hi = 3600.0 / tsep;
    } else if (o->metric == RWY_METRIC_IMMEDIATE) {
        lo = 0;
        hi = 1;
    } else {
        lo = fmin(lo, 0);
    }
    pg.lo = lo;
    pg.hi = hi;
    for (size_t r = 0; r < rows; r++)
        for (size_t m = 0; m < cols; m++) {
            /* two panels the same by the model say so (at P_A = 1 no message
             * time enters the timing: voice is datalink) */
            bool same = m == 1 && same_grid(&pg.g[r * cols], &pg.g[r * cols + 1]);
            snprintf(titles[r * cols + m], sizeof titles[0], "%s, P<sub>A</sub> = %g%s",
                     nm ? mode_titles[modes[m]] : "", o->pa[r],
                     same ? " (the same as voice)" : "");
        }
    rc = map_draw(cv, o, &pg, err, errlen);
out:
    page_free(&pg, titles);
    rwy_cells_free(&cells);
    return rc;
}

/* a - b node by node into a (NaN where either is), the half-widths as of
 * independent means (common random numbers make the true one smaller). */
static void grid_subtract(rwy_grid *a, const rwy_grid *b)
{
    size_t cells = 0;
    for (size_t k = 0; k < a->f.nx * a->f.ny; k++) {
        a->z[k] = b->cells > 0 && k < b->f.nx * b->f.ny ? a->z[k] - b->z[k] : NAN;
        cells += isfinite(a->z[k]);
    }
    for (size_t k = 0; k < a->bx * a->by; k++) {
        double cb = b->ci && k < b->bx * b->by ? b->ci[k] : NAN;
        a->ci[k] = isnan(a->ci[k]) || isnan(cb) ? NAN : hypot(a->ci[k], cb);
    }
    a->cells = cells;
}

int rwy_fig_delta(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    rwy_cells cells;
    double tsep;
    bool ideal;
    int rc = rwy_fig_cells(o, false, &cells, &tsep, &ideal, err, errlen);
    if (rc != 0)
        return rc;
    rwy_mode modes[2];
    size_t nm = data_modes(&cells, modes);
    bool vs_voice = o->against == RWY_DELTA_VOICE;
    rwy_grid base[2];
    memset(base, 0, sizeof base);
    size_t with_data = 0, nabs = 0, cap_abs = 0;
    double *mag = NULL;   /* |difference| at every node, for the scale */
    if (vs_voice && nm < 2) {
        rc = rwy_fail(err, errlen, RWY_EINPUT, "%s: --against voice needs both modes; the "
                      "data hold %s only", o->input, nm ? rwy_mode_name(modes[0]) : "neither");
        rwy_cells_free(&cells);
        return rc;
    }
    /* what the bar says: the difference, and which way is a loss */
    static char bar[160];
    const char *name = o->metric == RWY_METRIC_IMMEDIATE ? "immediate-turn fraction"
                     : o->metric == RWY_METRIC_HOLDING
                         ? (cells.counts   ? "mean holding distance [km]"
                            : cells.steady ? "mean holding time, steady state [s]"
                                           : "mean holding time [s]")
                         : "throughput [aircraft/h]";
    snprintf(bar, sizeof bar, "Δ %s; red: %s", name,
             o->metric == RWY_METRIC_HOLDING ? "more holding" : "a loss");
    map_page pg = { .bar_label = bar, .unit = metric_unit(o->metric, cells.counts),
                    .cmap = o->metric == RWY_METRIC_HOLDING ? RWY_CMAP_DIVERGING
                                                            : RWY_CMAP_DIVERGING_R };
    char (*titles)[160] = NULL;
    size_t rows = o->n_pa, cols = vs_voice ? 1 : nm ? nm : 1;
    if ((rc = page_alloc(&pg, rows, cols, &titles, err, errlen)) != 0)
        goto out;
    map_axes(o, &cells, tsep, &pg);
    /* against P_A = 1 a column's baseline is one grid; against voice a
     * row's */
    for (size_t m = 0; !vs_voice && m < cols; m++)
        if ((rc = panel_grid(o, &cells, modes[m], 1.0, &base[m], err, errlen)) != 0)
            goto out;
    for (size_t r = 0; r < rows; r++)
        for (size_t m = 0; m < cols; m++) {
            rwy_grid *q = &pg.g[r * cols + m], *b = &base[m];
            rwy_mode mode = vs_voice ? RWY_MODE_DATALINK : modes[m];
            if ((rc = panel_grid(o, &cells, mode, o->pa[r], q, err, errlen)) != 0)
                goto out;
            if (vs_voice) {
                rwy_grid_free(b);
                if ((rc = panel_grid(o, &cells, RWY_MODE_VOICE, o->pa[r], b, err, errlen)) != 0)
                    goto out;
            }
            bool no_base = b->cells == 0;
            if (q->cells > 0)
                grid_subtract(q, b);
            bool zero = q->cells > 0;
            if (q->cells > 0 && RWY_GROW(mag, nabs + q->f.nx * q->f.ny, cap_abs) != 0) {
                rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
                goto out;
            }
            for (size_t k = 0; q->cells > 0 && k < q->f.nx * q->f.ny; k++)
                if (isfinite(q->z[k])) {
                    mag[nabs++] = fabs(q->z[k]);
                    zero = zero && q->z[k] == 0;
                }
            with_data += q->cells > 0;
            char pa[48];
            snprintf(pa, sizeof pa, "P<sub>A</sub> = %g", o->pa[r]);
            if (vs_voice)
                snprintf(titles[r * cols + m], sizeof titles[0], "Datalink vs voice, %s%s", pa,
                         no_base ? " (no voice cells)" : zero ? " (the same by the model)" : "");
            else
                snprintf(titles[r * cols + m], sizeof titles[0], "%s, %s vs 1%s",
                         mode_titles[mode], pa,
                         no_base ? " (no cells at P<sub>A</sub> = 1)"
                         : zero  ? " (no difference)" : "");
        }
    if (with_data == 0) {
        snprintf(err, errlen, "%s: no cells at the P_A asked for (--pa) with cells of %s to "
                 "take them against", o->input, vs_voice ? "voice" : "P_A = 1");
        rc = RWY_EINPUT;
        goto out;
    }
    /* symmetric about 0, so that white is no difference, and spanning the
     * 98th percentile of the differences: a few sparse cells (saturated
     * holding, say) would otherwise wash out the rest; beyond it the
     * extreme bands */
    double most = 0;
    if (nabs > 0) {
        gsl_sort(mag, 1, nabs);
        most = gsl_stats_quantile_from_sorted_data(mag, 1, nabs, 0.98);
    }
    if (!(most > 0))
        most = o->metric == RWY_METRIC_IMMEDIATE ? 0.01 : 1;
    pg.lo = -most;
    pg.hi = most;
    pg.centred = true;
    rc = map_draw(cv, o, &pg, err, errlen);
out:
    rwy_grid_free(&base[0]);
    rwy_grid_free(&base[1]);
    free(mag);
    page_free(&pg, titles);
    rwy_cells_free(&cells);
    return rc;
}
