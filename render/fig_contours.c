/* fig_contours.c: reliability contours of one metric over (beta_DW,
 * beta_SI), or over aircraft counts for an atc sweep: the modes in the
 * data side by side (voice, datalink), one row per P_A, filled levels
 * with labelled contour lines and one colour bar (the paper's figures 6-8,
 * 12-14 and the appendix's). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "figure.h"
#include "text.h"

static const char *const mode_titles[2] = { "Voice (VHF)", "Datalink (RPAS/CPDLC)" };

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

int rwy_fig_contours(rwy_canvas *cv, const rwy_fig_opts *o, char *err,
                     size_t errlen)
{
    rwy_cells cells;
    double tsep;
    bool ideal;
    int rc = rwy_fig_cells(o, false, &cells, &tsep, &ideal, err, errlen);
    if (rc != 0)
        return rc;
    /* a column per mode in the data (an atc sweep has datalink only) */
    int modes[2], nm = 0;
    for (int m = 0; m < 2; m++)
        for (size_t i = 0; i < cells.n; i++)
            if (cells.v[i].mode == (rwy_mode)m) {
                modes[nm++] = m;
                break;
            }
    size_t rows = o->n_pa, cols = nm ? (size_t)nm : 1, np = rows * cols;
    rwy_grid *g = calloc(np, sizeof *g);
    rwy_axes *ax = calloc(np, sizeof *ax);
    if (!g || !ax) {
        free(g);
        free(ax);
        rwy_cells_free(&cells);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    double lo = INFINITY, hi = -INFINITY;
    /* the axes' extent: rates from 0 to 1/T_sep, counts over the grids */
    double xr[2] = { 0, 3600.0 / tsep }, yr[2] = { 0, 3600.0 / tsep };
    if (cells.counts) {
        xr[0] = yr[0] = INFINITY;
        xr[1] = yr[1] = -INFINITY;
        for (size_t i = 0; i < cells.n; i++) {
            xr[0] = fmin(xr[0], cells.v[i].dw_lo);
            xr[1] = fmax(xr[1], cells.v[i].dw_hi);
            yr[0] = fmin(yr[0], cells.v[i].si_lo);
            yr[1] = fmax(yr[1], cells.v[i].si_hi);
        }
    }
    size_t with_data = 0;
    for (size_t r = 0; r < rows; r++)
        for (size_t m = 0; m < cols; m++) {
            rwy_grid *q = &g[r * cols + m];
            if ((rc = rwy_fig_grid(&cells, (rwy_mode)modes[m], o->pa[r], o->metric,
                                   o->smooth, q, err, errlen)) != 0)
                goto out;
            for (size_t k = 0; k < q->f.nx * q->f.ny; k++)
                if (isfinite(q->z[k])) {
                    lo = fmin(lo, q->z[k]);
                    hi = fmax(hi, q->z[k]);
                }
            with_data += q->cells > 0;
            /* the paper's orientation: beta_SI across */
            if (!o->swap_axes && (rc = rwy_grid_transpose(q, err, errlen)) != 0)
                goto out;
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
    double lv[64];
    size_t nl = rwy_fig_levels(o, lo, hi, lv, 64);
    cairo_t *cr = cv->cr;
    double f = o->font;
    char (*titles)[160] = calloc(np, sizeof *titles);
    const char **tp = calloc(np, sizeof *tp);
    if (!titles || !tp) {
        free(titles);
        free(tp);
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        goto out;
    }
    for (size_t r = 0; r < rows; r++)
        for (size_t m = 0; m < cols; m++) {
            /* two panels the same by the model say so (at P_A = 1 no message
             * time enters the timing: voice is datalink) */
            bool same = m == 1 && same_grid(&g[r * cols], &g[r * cols + 1]);
            snprintf(titles[r * cols + m], sizeof titles[0], "%s, P<sub>A</sub> = %g%s",
                     mode_titles[modes[m]], o->pa[r], same ? " (the same as voice)" : "");
            tp[r * cols + m] = titles[r * cols + m];
        }
    const char *dwlabel = cells.counts ? "N<sub>DW</sub> [aircraft]"
                                       : "β<sub>DW</sub> [aircraft/h]";
    const char *silabel = cells.counts ? "N<sub>SI</sub> [aircraft]"
                                       : "β<sub>SI</sub> [aircraft/h]";
    const char *xlabel = o->swap_axes ? dwlabel : silabel;
    const char *ylabel = o->swap_axes ? silabel : dwlabel;
    if (!o->swap_axes) {
        double t0 = xr[0], t1 = xr[1];
        xr[0] = yr[0], xr[1] = yr[1];
        yr[0] = t0, yr[1] = t1;
    }
    double right = rwy_colorbar_width(cr, lv, nl, rwy_metric_label(o->metric, cells.counts),
                                      f * 0.9, 1.1 * f) + 1.6 * f;
    rwy_panel_text pt = { .font = f, .xlabel = xlabel, .ylabel = ylabel, .titles = tp,
                          .ylo = yr[0], .yhi = yr[1], .right = right };
    rwy_panels_fit(cr, cv->width, cv->height, (int)rows, (int)cols, &pt, ax);
    rwy_style line = { .color = { 0.1, 0.1, 0.1 }, .alpha = 0.55, .width = 0.5 };
    for (size_t r = 0; r < rows; r++)
        for (size_t m = 0; m < cols; m++) {
            rwy_axes *a = &ax[r * cols + m];
            a->x0 = xr[0];
            a->x1 = xr[1];
            a->y0 = yr[0];
            a->y1 = yr[1];
            const rwy_grid *q = &g[r * cols + m];
            const char *title = tp[r * cols + m];
            if (q->cells > 0) {
                rwy_contour_fill(cr, a, &q->f, lv, nl);
                if (rwy_contour_draw_lines(cr, a, &q->f, lv, nl, &line, true, true,
                                           f * 0.78) != 0) {
                    rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
                    goto out;
                }
            } else {
                rwy_text(cr, RWY_TEXT_ANNOTATION, "no data", f, a->x + a->w / 2, a->y + a->h / 2, 0.5,
                         0.5, 0);
            }
            rwy_axis_opts ao = {
                .xlabel = xlabel, .ylabel = ylabel, .title = title, .font = f,
                .title_size = pt.title_size,
                .hide_xticklabels = r + 1 < rows, .hide_yticklabels = m > 0,
            };
            rwy_axes_draw(cr, a, &ao);
        }
    double bar_y = ax[0].y, bar_h = ax[np - 1].y + ax[np - 1].h - bar_y;
    rwy_colorbar(cr, cv->width - right + 1.2 * f, bar_y, 1.1 * f, bar_h, lv, nl,
                 rwy_metric_label(o->metric, cells.counts), f * 0.9);
    free(titles);
    free(tp);
out:
    for (size_t i = 0; i < np; i++)
        rwy_grid_free(&g[i]);
    free(g);
    free(ax);
    rwy_cells_free(&cells);
    return rc;
}
