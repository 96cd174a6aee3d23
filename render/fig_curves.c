/* fig_curves.c: a metric against beta_DW, one curve per beta_SI band with
 * its 95% confidence band; voice and datalink side by side, a row per P_A
 * (the paper's figures of curves). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "figure.h"
#include "text.h"

static const char *const mode_titles[2] = { "Voice (VHF)", "Datalink (RPAS/CPDLC)" };

/* The colour of band k of nb: sequential, as the bands are ordered. */
static rwy_rgb band_color(size_t k, size_t nb)
{
    return rwy_viridis(nb > 1 ? 0.92 * (double)k / (double)(nb - 1) : 0.5);
}

/* Band k's points of one panel into x, y and its 95% interval lo, hi,
 * with a NaN break at each empty bin between two: their count. */
static size_t band_points(const rwy_cells *c, const rwy_fig_opts *o, rwy_mode m, double pa,
                          size_t k, double *x, double *y, double *lo, double *hi)
{
    size_t n = 0;
    double prev_hi = NAN;
    for (size_t i = 0; i < c->n; i++) {
        const rwy_cell *q = &c->v[i];
        if (q->mode != m || q->pa != pa || fabs(q->si_lo - o->bands[k]) > 1e-9)
            continue;
        uint64_t cnt;
        double v = rwy_cell_value(q, o->metric, &cnt), ci = rwy_cell_ci(q, o->metric);
        if (cnt == 0)
            continue;
        /* an empty bin between two: the curve breaks there */
        if (n > 0 && q->dw_lo > prev_hi + 1e-9) {
            x[n] = y[n] = lo[n] = hi[n] = NAN;
            n++;
        }
        prev_hi = q->dw_hi;
        x[n] = 0.5 * (q->dw_lo + q->dw_hi);
        y[n] = v;
        lo[n] = isfinite(ci) ? v - ci : NAN;
        hi[n] = isfinite(ci) ? v + ci : NAN;
        n++;
    }
    return n;
}

int rwy_fig_curves(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    rwy_cells c;
    double tsep;
    bool ideal;
    int rc = rwy_fig_cells(o, true, &c, &tsep, &ideal, err, errlen);
    if (rc != 0)
        return rc;
    size_t rows = o->n_pa, nb = o->n_bands - 1;
    rwy_axes ax[32];
    cairo_t *cr = cv->cr;
    double f = o->font, top = 3600.0 / tsep;
    if (c.counts) {
        top = 0;
        for (size_t i = 0; i < c.n; i++)
            top = fmax(top, c.v[i].dw_hi);
    }
    /* one y range for all panels */
    double ymax = 0;
    for (size_t i = 0; i < c.n; i++) {
        uint64_t n;
        double v = rwy_cell_value(&c.v[i], o->metric, &n);
        if (n > 0 && isfinite(v))
            ymax = fmax(ymax, v);
    }
    double t[32], step;
    int nt = rwy_nice_ticks(0, ymax > 0 ? ymax : 1, 6, t, 32, &step);
    double y1 = o->metric == RWY_METRIC_IMMEDIATE ? 1
              : nt > 0 ? ceil(ymax / step - 1e-9) * step : 1;
    char titles[32][160];
    const char *tp[32];
    for (size_t r = 0; r < rows && r < 16; r++)
        for (int m = 0; m < 2; m++) {
            /* at P_A = 1 no message time enters the timing: say so */
            snprintf(titles[r * 2 + (size_t)m], sizeof titles[0], "%s, P<sub>A</sub> = %g%s",
                     mode_titles[m], o->pa[r],
                     m == 1 && rwy_cells_modes_alike(&c, o->pa[r], o->metric) ? " (the same as voice)"
                                                                   : "");
            tp[r * 2 + (size_t)m] = titles[r * 2 + (size_t)m];
        }
    const char *xlabel = c.counts ? "N<sub>DW</sub> [aircraft]" : "β<sub>DW</sub> [aircraft/h]";
    const char *ylabel = rwy_metric_label_of(o->metric, &c);
    rwy_panel_text pt = { .font = f, .xlabel = xlabel, .ylabel = ylabel, .titles = tp,
                          .ylo = 0, .yhi = y1 };
    rwy_panels_fit(cr, cv->width, cv->height, (int)rows, 2, &pt, ax);
    /* every band's entry; inside the first panel when they fit there,
     * else in rows below the panels */
    static char labels[32][64];
    rwy_legend_entry all[32];
    for (size_t k = 0; k < nb && k < 32; k++) {
        snprintf(labels[k], sizeof labels[k], "%s %g–%g%s",
                 c.counts ? "N<sub>SI</sub>" : "β<sub>SI</sub>", o->bands[k], o->bands[k + 1],
                 c.counts ? " aircraft" : " /h");
        all[k] = (rwy_legend_entry){ labels[k], { .color = band_color(k, nb), .width = 1.3,
                                                  .marker = RWY_CIRCLE, .marker_size = 3.2 },
                                     false };
    }
    /* room for a break between any two points */
    size_t room = 2 * c.n + 1;
    double *x = malloc(room * sizeof *x), *y = malloc(room * sizeof *y);
    double *lo = malloc(room * sizeof *lo), *hi = malloc(room * sizeof *hi);
    double *seen_x = malloc(3 * room * sizeof *seen_x), *seen_y = malloc(3 * room * sizeof *seen_y);
    size_t nseen = 0;
    if (!x || !y || !lo || !hi || !seen_x || !seen_y) {
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        goto out;
    }
    /* the first panel's points and interval ends: where its legend would
     * cover them */
    for (size_t k = 0; k < nb; k++) {
        size_t n = band_points(&c, o, RWY_MODE_VOICE, o->pa[0], k, x, y, lo, hi);
        for (size_t i = 0; i < n; i++)
            if (isfinite(x[i])) {
                const double v[3] = { y[i], lo[i], hi[i] };
                for (int j = 0; j < 3; j++)
                    if (isfinite(v[j])) {
                        seen_x[nseen] = x[i];
                        seen_y[nseen++] = v[j];
                    }
            }
    }
    /* no corner free of data: outside, below the panels */
    int corner = 0;
    rwy_axes a0 = { ax[0].x, ax[0].y, ax[0].w, ax[0].h, 0, top, 0, y1 };
    bool below = !rwy_legend_inside(cr, &a0, all, nb, f * 0.85, seen_x, seen_y, nseen, &corner);
    double legend_w = cv->width - ax[0].x - f;
    if (below) {
        pt.bottom = rwy_legend_below_height(cr, all, nb, legend_w, f * 0.85) + f * 0.5;
        rwy_panels_fit(cr, cv->width, cv->height, (int)rows, 2, &pt, ax);
        rwy_legend_below(cr, ax[0].x, cv->height - pt.bottom, legend_w, all, nb, f * 0.85);
    }
    size_t drawn = 0;
    for (size_t r = 0; r < rows; r++)
        for (int m = 0; m < 2; m++) {
            rwy_axes *a = &ax[r * 2 + (size_t)m];
            *a = (rwy_axes){ a->x, a->y, a->w, a->h, 0, top, 0, y1 };
            for (size_t k = 0; k < nb; k++) {
                size_t n = band_points(&c, o, (rwy_mode)m, o->pa[r], k, x, y, lo, hi);
                if (n == 0)
                    continue;
                rwy_rgb col = band_color(k, nb);
                rwy_plot_band(cr, a, x, lo, hi, n, col, 0.18);
                rwy_style s = { .color = col, .width = 1.3, .marker = RWY_CIRCLE,
                                .marker_size = 3.2 };
                rwy_plot_line(cr, a, x, y, n, &s);
                drawn++;
            }
            rwy_axis_opts ao = {
                .xlabel = xlabel, .ylabel = ylabel, .title = tp[r * 2 + (size_t)m], .title_size = pt.title_size,
                .font = f, .grid = true,
                .hide_xticklabels = r + 1 < rows, .hide_yticklabels = m > 0,
            };
            rwy_axes_draw(cr, a, &ao);
            /* in the first panel's corner that covers none of its data */
            if (r == 0 && m == 0 && !below)
                rwy_legend(cr, a, all, nb, corner, f * 0.85);
        }
    if (drawn == 0) {
        snprintf(err, errlen, "%s: no cells in the bands and P_A asked for", o->input);
        rc = RWY_EINPUT;
    }
out:
    free(x);
    free(y);
    free(lo);
    free(hi);
    free(seen_x);
    free(seen_y);
    rwy_cells_free(&c);
    return rc;
}
