/* fig_capdelay.c: the capacity-delay curve (the FAA's, as in its
 * airfield capacity handbook): as demand grows along one traffic mix,
 * throughput rises to the runway's bound while holding grows without one.
 * Left, throughput against demand; right, mean holding against
 * throughput; a curve per mode and P_A, 95% intervals on both. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../src/sweep_csv.h"
#include "../src/tables.h"
#include "figure.h"
#include "text.h"

/* Bins with fewer samples than this are left out: their means wander. */
#define CD_MIN_SAMPLES 5

/* A mode's line and marker, a P_A's colour (the order of --pa). */
static rwy_style curve_style(rwy_mode m, size_t k)
{
    return (rwy_style){ .color = rwy_palette((int)k), .width = 1.3,
                        .dash = m == RWY_MODE_VOICE ? RWY_SOLID : RWY_DASHED,
                        .marker = m == RWY_MODE_VOICE ? RWY_CIRCLE : RWY_SQUARE,
                        .marker_size = 3.2 };
}

/* Draws the intervals: vertical (lo..hi at x) or horizontal. */
static void error_bars(cairo_t *cr, const rwy_axes *a, const double *x, const double *y,
                       const double *ex, const double *ey, size_t n, rwy_rgb col)
{
    rwy_style bar = { .color = col, .width = 0.8, .alpha = 0.55 };
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]))
            continue;
        if (isfinite(ey[i])) {
            double bx[2] = { x[i], x[i] }, by[2] = { y[i] - ey[i], y[i] + ey[i] };
            rwy_plot_line(cr, a, bx, by, 2, &bar);
        }
        if (isfinite(ex[i])) {
            double bx[2] = { x[i] - ex[i], x[i] + ex[i] }, by[2] = { y[i], y[i] };
            rwy_plot_line(cr, a, bx, by, 2, &bar);
        }
    }
}

/* Each mode's and P_A's curve in both panels (a: throughput against
 * demand, b: holding against throughput), its points blocked in pl (b's)
 * and left (a's) for the annotations to keep clear of. */
static int capdelay_curves(cairo_t *cr, const rwy_axes *a, const rwy_axes *b,
                           const rwy_fig_opts *o, const rwy_cells *c, rwy_placer *pl,
                           rwy_placer *left, char *err, size_t errlen)
{
    int rc = 0;
    size_t room = 2 * c->n + 1;
    double *x = malloc(room * sizeof *x), *y = malloc(room * sizeof *y);
    double *h = malloc(room * sizeof *h), *ex = malloc(room * sizeof *ex);
    double *ey = malloc(room * sizeof *ey), *eh = malloc(room * sizeof *eh);
    if (!x || !y || !h || !ex || !ey || !eh) {
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        goto out;
    }
    for (size_t k = 0; k < o->n_pa; k++)
        for (int m = 0; m < 2; m++) {
            size_t n = 0;
            double prev = NAN;
            for (size_t i = 0; i < c->n; i++) {
                const rwy_cell *q = &c->v[i];
                if (q->mode != (rwy_mode)m || q->pa != o->pa[k])
                    continue;
                /* an empty demand bin between two: the curve breaks there */
                if (n > 0 && q->si_lo > prev + 1e-9) {
                    x[n] = y[n] = h[n] = ex[n] = ey[n] = eh[n] = NAN;
                    n++;
                }
                prev = q->si_hi;
                x[n] = q->si_mean;
                y[n] = q->thr.mean;
                ey[n] = q->thr.ci95;
                h[n] = q->hold.n > 0 ? q->hold.mean : NAN;
                eh[n] = q->hold.ci95;
                ex[n] = NAN;
                n++;
            }
            if (n == 0)
                continue;
            rwy_style st = curve_style((rwy_mode)m, k);
            error_bars(cr, a, x, y, ex, ey, n, st.color);
            rwy_plot_line(cr, a, x, y, n, &st);
            error_bars(cr, b, y, h, ex, eh, n, st.color);
            rwy_plot_line(cr, b, y, h, n, &st);
            for (size_t i = 0; i < n; i++) {
                if (isfinite(y[i]) && isfinite(h[i]))
                    rwy_placer_block(pl, rwy_px(b, y[i]) - 3, rwy_py(b, h[i]) - 3,
                                     rwy_px(b, y[i]) + 3, rwy_py(b, h[i]) + 3);
                if (isfinite(x[i]) && isfinite(y[i]))
                    rwy_placer_block(left, rwy_px(a, x[i]) - 3, rwy_py(a, y[i]) - 3,
                                     rwy_px(a, x[i]) + 3, rwy_py(a, y[i]) + 3);
            }
        }
out:
    free(x);
    free(y);
    free(h);
    free(ex);
    free(ey);
    free(eh);
    return rc;
}

int rwy_fig_capacity_delay(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    rwy_table_kind kind;
    int rc = rwy_table_kind_of(o->input, &kind, err, errlen);
    if (rc != 0)
        return rc;
    if (kind != RWY_TABLE_SWEEP)
        return rwy_fail(err, errlen, RWY_EINPUT, "%s: a table of rwycap %s; the "
                        "capacity-delay curve bins a sweep's samples by demand: give the "
                        "sweep", o->input, kind == RWY_TABLE_THEORY ? "theory" : "analyze");
    rwy_samples s = { .tsep = 64 };
    if ((rc = rwy_samples_read(&s, o->input, err, errlen)) != 0) {
        rwy_samples_free(&s);
        return rc;
    }
    rwy_cells c;
    rc = rwy_analyze_capacity_delay(&s, o->mix, o->mix_tol, o->bin, CD_MIN_SAMPLES, &c, err,
                                    errlen);
    /* the runway's bound: 1/T_sep, or with the pairs the streams' ceiling */
    double tsep = s.tsep, top = s.top > 0 ? s.top : 3600.0 / s.tsep;
    bool pairs = s.pairs;
    rwy_samples_free(&s);
    if (rc != 0) {
        if (rc == RWY_EINPUT || rc == RWY_EINVAL) {
            char why[RWY_ERRLEN];
            snprintf(why, sizeof why, "%s", err);
            rc = rwy_fail(err, errlen, RWY_EINPUT, "%s: %s", o->input, why);
        }
        return rc;
    }
    double cap = pairs ? top : 3600.0 / tsep, dmax = 0, hmax = 0, tmax = cap;
    size_t used = 0;
    for (size_t i = 0; i < c.n; i++) {
        const rwy_cell *q = &c.v[i];
        bool asked = false;
        for (size_t k = 0; k < o->n_pa; k++)
            asked = asked || q->pa == o->pa[k];
        if (!asked)
            continue;
        used++;
        dmax = fmax(dmax, q->si_hi);
        tmax = fmax(tmax, q->thr.mean);
        /* by the means: a sparse bin's wide interval runs off the top */
        if (q->hold.n > 0)
            hmax = fmax(hmax, q->hold.mean * 1.1);
    }
    if (used == 0) {
        snprintf(err, errlen, "%s: no bin of %d samples or more within %g +- %g of the "
                 "downwind share (--mix, --mix-width) at the P_A asked for (--pa)", o->input,
                 CD_MIN_SAMPLES, o->mix, o->mix_tol);
        rwy_cells_free(&c);
        return RWY_EINPUT;
    }
    cairo_t *cr = cv->cr;
    double f = o->font, t[32], step;
    int nt = rwy_nice_ticks(0, hmax > 0 ? hmax : 1, 6, t, 32, &step);
    double htop = nt > 0 && hmax > 0 ? ceil(hmax / step - 1e-9) * step : 1;
    rwy_nice_ticks(0, tmax, 6, t, 32, &step);
    double ttop = ceil(tmax * 1.02 / step - 1e-9) * step;
    rwy_nice_ticks(0, dmax, 6, t, 32, &step);
    double dtop = ceil(dmax / step - 1e-9) * step;

    /* the key: a mode and P_A per entry, in --pa order */
    static char labels[32][128];
    rwy_legend_entry key[32];
    size_t nkey = 0;
    bool have[2] = { false, false };
    for (size_t i = 0; i < c.n; i++)
        have[c.v[i].mode == RWY_MODE_DATALINK] = true;
    for (size_t k = 0; k < o->n_pa && nkey + 2 <= 32; k++)
        for (int m = 0; m < 2; m++) {
            if (!have[m])
                continue;
            bool same = m == 1 && rwy_cells_modes_alike(&c, o->pa[k], RWY_METRIC_THROUGHPUT) &&
                        rwy_cells_modes_alike(&c, o->pa[k], RWY_METRIC_HOLDING);
            snprintf(labels[nkey], sizeof labels[nkey], "%s, P<sub>A</sub> = %g%s",
                     m == 0 ? "Voice" : "Datalink", o->pa[k],
                     same ? " (the same as voice)" : "");
            key[nkey] = (rwy_legend_entry){ labels[nkey], curve_style((rwy_mode)m, k), false };
            nkey++;
        }
    char ttl[2][200];
    snprintf(ttl[0], sizeof ttl[0], "Throughput as demand grows, β<sub>DW</sub> share "
             "%.2f ± %.2f", o->mix, o->mix_tol);
    snprintf(ttl[1], sizeof ttl[1], "Mean holding against throughput (demand bins of %g /h, ≥ %d samples)",
             o->bin, CD_MIN_SAMPLES);
    const char *t0[1] = { ttl[0] }, *t1[1] = { ttl[1] };
    double split = cv->width * 0.46;
    rwy_panel_text lp = { .font = f, .xlabel = "Demand β<sub>SI</sub> + β<sub>DW</sub> "
                                               "[aircraft/h]",
                          .ylabel = "Throughput [aircraft/h]", .titles = t0, .ylo = 0,
                          .yhi = ttop, .right = f * 1.6 };
    rwy_panel_text rp = { .font = f, .xlabel = "Throughput [aircraft/h]",
                          .ylabel = "Mean holding time [s]", .titles = t1, .ylo = 0,
                          .yhi = htop, .x0 = split };
    rwy_axes ax[2];
    rwy_panels_fit(cr, split, cv->height, 1, 1, &lp, ax);
    double key_w = cv->width - ax[0].x - f;
    lp.bottom = rp.bottom = rwy_legend_below_height(cr, key, nkey, key_w, f * 0.85) + f * 0.6;
    rwy_panels_fit(cr, split, cv->height, 1, 1, &lp, ax);
    rwy_panels_fit(cr, cv->width - split, cv->height, 1, 1, &rp, ax + 1);
    rwy_legend_below(cr, ax[0].x, cv->height - lp.bottom + f * 0.3, key_w, key, nkey,
                     f * 0.85);
    rwy_axes *a = &ax[0], *b = &ax[1];
    *a = (rwy_axes){ a->x, a->y, a->w, a->h, 0, dtop, 0, ttop };
    *b = (rwy_axes){ b->x, b->y, b->w, b->h, 0, ttop, 0, htop };

    /* the runway's bound, and throughput = demand below it */
    rwy_style bound = { .color = { 0.35, 0.35, 0.35 }, .width = 0.8, .dash = RWY_DOTTED };
    double lx[2] = { 0, fmin(dtop, ttop) }, bx[2] = { cap, cap }, by[2] = { 0, htop };
    double hx[2] = { 0, dtop }, hy[2] = { cap, cap };
    rwy_plot_line(cr, a, lx, lx, 2, &bound);
    rwy_plot_line(cr, a, hx, hy, 2, &bound);
    rwy_plot_line(cr, b, bx, by, 2, &bound);

    /* the points of each panel, for its annotation to keep clear of */
    rwy_placer pl = { .n = 0 }, left = { .n = 0 };
    if ((rc = capdelay_curves(cr, a, b, o, &c, &pl, &left, err, errlen)) != 0)
        goto out;
    rwy_axis_opts ao = { .xlabel = lp.xlabel, .ylabel = lp.ylabel, .title = ttl[0],
                         .title_size = lp.title_size, .font = f, .grid = true };
    rwy_axes_draw(cr, a, &ao);
    rwy_axis_opts bo = { .xlabel = rp.xlabel, .ylabel = rp.ylabel, .title = ttl[1],
                         .title_size = rp.title_size, .font = f, .grid = true };
    rwy_axes_draw(cr, b, &bo);
    /* name the bound where it is drawn, clear of the points */
    char bl[64];
    if (pairs)
        snprintf(bl, sizeof bl, "1/E[T<sub>sep</sub>] = %.1f /h", cap);
    else
        snprintf(bl, sizeof bl, "1/T<sub>sep</sub> = %g /h", cap);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    rwy_place_text(cr, &pl, RWY_TEXT_ANNOTATION, bl, f * 0.8, rwy_px(b, cap) - f * 0.3,
                   b->y + f * 1.2, 2, b);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    rwy_place_text(cr, &left, RWY_TEXT_ANNOTATION, bl, f * 0.8, a->x + a->w * 0.25,
                   rwy_py(a, cap) - f * 0.2, 2, a);
out:
    rwy_cells_free(&c);
    return rc;
}
