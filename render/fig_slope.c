/* fig_slope.c: the slope study of mean holding time.  Per mode (rows):
 * the curve cells' mean holding time against beta_DW with the fitted
 * hold = a exp(k beta_DW) per beta_SI band, and the fitted rate k per band
 * with its R-squared (the paper's figure of rates of increase). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../src/tables.h"
#include "figure.h"
#include "text.h"

static const char *const mode_titles[2] = { "Voice (VHF)", "Datalink (RPAS/CPDLC)" };

static rwy_rgb band_color(size_t k, size_t nb)
{
    return rwy_viridis(nb > 1 ? 0.92 * (double)k / (double)(nb - 1) : 0.5);
}

/* How far a band's fit is drawn: over the axis, or for a steady-state
 * sweep only as far as its stable cells go (beyond them the queue grows
 * with the horizon and no holding is steady; the fit would be a guess). */
static double fit_reach(const rwy_cells *c, rwy_mode m, double pa, double band_lo, double top)
{
    if (!c->steady)
        return top;
    double reach = 0;
    for (size_t i = 0; i < c->n; i++) {
        const rwy_cell *q = &c->v[i];
        if (q->mode == m && q->pa == pa && q->hold.n > 0 && q->stable &&
            fabs(q->si_lo - band_lo) < 1e-9)
            reach = fmax(reach, q->dw_mean);
    }
    return reach;
}

/* The panels' tops at pa: *ytop over the stable cells' holding and the
 * fits out to their reach, *ktop over the rates' 95% intervals. */
static void slope_tops(const rwy_cells *c, const rwy_slopes *sl, double pa, double top,
                       double *ytop, double *ktop)
{
    double hmax = 0;
    for (size_t i = 0; i < c->n; i++)
        if (c->v[i].pa == pa && c->v[i].hold.n > 0 && c->v[i].stable)
            hmax = fmax(hmax, c->v[i].hold.mean);
    for (size_t i = 0; i < sl->n; i++)
        if (sl->v[i].pa == pa && isfinite(sl->v[i].fit.a))
            hmax = fmax(hmax, sl->v[i].fit.a *
                                  exp(sl->v[i].fit.rate *
                                      fit_reach(c, sl->v[i].mode, pa, sl->v[i].si_lo, top)));
    double t[32], step;
    rwy_nice_ticks(0, hmax > 0 ? hmax : 1, 6, t, 32, &step);
    *ytop = hmax > 0 ? ceil(hmax / step - 1e-9) * step : 1;
    double kmax = 0;
    for (size_t i = 0; i < sl->n; i++)
        if (sl->v[i].pa == pa && isfinite(sl->v[i].fit.rate))
            kmax = fmax(kmax, sl->v[i].fit.rate + (isfinite(sl->v[i].fit.rate_se)
                                                       ? 1.96 * sl->v[i].fit.rate_se : 0));
    rwy_nice_ticks(0, kmax > 0 ? kmax : 0.1, 5, t, 32, &step);
    *ktop = kmax > 0 ? ceil(kmax * 1.15 / step - 1e-9) * step : 0.1;
}

/* Whether a band has cells at pa but no fit. */
static bool slope_sparse(const rwy_cells *c, const rwy_slopes *sl, const rwy_fig_opts *o,
                         size_t nb, double pa)
{
    for (int m = 0; m < 2; m++)
        for (size_t k = 0; k < nb; k++) {
            bool cells_here = false, fitted = false;
            for (size_t i = 0; i < c->n && !cells_here; i++)
                cells_here = c->v[i].mode == (rwy_mode)m && c->v[i].pa == pa &&
                             c->v[i].hold.n > 0 && fabs(c->v[i].si_lo - o->bands[k]) < 1e-9;
            for (size_t i = 0; i < sl->n && !fitted; i++)
                fitted = sl->v[i].mode == (rwy_mode)m && sl->v[i].pa == pa &&
                         fabs(sl->v[i].si_lo - o->bands[k]) < 1e-9;
            if (cells_here && !fitted)
                return true;
        }
    return false;
}

/* Mode m's rates (bx: band centres, by: rates, bse: their standard
 * errors) in panel b, each with its 95% interval and its cells and R². */
static void slope_rates(cairo_t *cr, const rwy_axes *b, const rwy_slopes *sl, int m, double pa,
                        const double *bx, const double *by, const double *bse, size_t nbx,
                        double f)
{
    rwy_style rate = { .color = rwy_palette(0), .width = 1.2, .marker = RWY_SQUARE,
                       .marker_size = 4 };
    /* 95% intervals of the rates (1.96 standard errors) */
    for (size_t i = 0; i < nbx; i++)
        if (isfinite(bse[i])) {
            double ex[2] = { bx[i], bx[i] }, ey[2] = { by[i] - 1.96 * bse[i],
                                                       by[i] + 1.96 * bse[i] };
            rwy_style bar = { .color = rwy_palette(0), .width = 1.0, .alpha = 0.7 };
            rwy_plot_line(cr, b, ex, ey, 2, &bar);
        }
    rwy_plot_line(cr, b, bx, by, nbx, &rate);
    rwy_placer placer = { .n = 0 };
    for (size_t i = 0; i < nbx; i++)
        rwy_placer_block(&placer, rwy_px(b, bx[i]) - 3, rwy_py(b, by[i]) - 3,
                         rwy_px(b, bx[i]) + 3, rwy_py(b, by[i]) + 3);
    for (size_t i = 0; i < nbx; i++) {
        for (size_t j = 0; j < sl->n; j++) {
            const rwy_slope *s = &sl->v[j];
            if (s->mode == (rwy_mode)m && s->pa == pa && s->fit.rate == by[i]) {
                char lab[32];
                snprintf(lab, sizeof lab, "n %zu, R² %.2f", s->fit.points, s->fit.r2);
                cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
                rwy_place_text(cr, &placer, RWY_TEXT_ANNOTATION, lab, f * 0.75,
                               rwy_px(b, bx[i]), rwy_py(b, by[i]), 4, b);
                break;
            }
        }
    }
}

int rwy_fig_slope(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    rwy_cells c = { 0 };
    rwy_slopes sl = { 0 };
    rwy_table_kind kind;
    if (!o->input) {
        snprintf(err, errlen, "--input: give a sweep CSV or a curves or slope table");
        return RWY_EINPUT;
    }
    int rc = rwy_table_kind_of(o->input, &kind, err, errlen);
    if (rc != RWY_OK)
        return rc;
    double tsep = 64;
    if (kind == RWY_TABLE_SLOPES) {
        if ((rc = rwy_slopes_read(o->input, &sl, err, errlen)) != RWY_OK)
            return rc;
    } else {
        bool ideal;
        if ((rc = rwy_fig_cells(o, true, &c, &tsep, &ideal, err, errlen)) != 0)
            return rc;
        if ((rc = rwy_analyze_slopes(&c, &sl, err, errlen)) != RWY_OK) {
            rwy_cells_free(&c);
            return rc;
        }
    }
    double pa = o->pa[0];
    cairo_t *cr = cv->cr;
    double f = o->font, top = 3600.0 / tsep;
    rwy_axes ax[4];
    size_t nb = o->n_bands - 1, found = 0;
    double ytop, ktop;
    slope_tops(&c, &sl, pa, top, &ytop, &ktop);
    /* the fits in the wider column, the rates in the other; each sized
     * from its own text */
    char fit_titles[2][160], rate_title[160];
    const char *ft[2], *rt[2];
    for (int m = 0; m < 2; m++) {
        snprintf(fit_titles[m], sizeof fit_titles[m], "%s, P<sub>A</sub> = %g: fits%s",
                 mode_titles[m], pa, c.steady ? ", steady state" : "");
        ft[m] = fit_titles[m];
    }
    snprintf(rate_title, sizeof rate_title,
             "hold = a e<sup>k β<sub>DW</sub></sup>: rate k ± 95%%, cells n, R²");
    rt[0] = rt[1] = rate_title;
    double split = cv->width * 0.6;
    rwy_panel_text fp = { .font = f, .xlabel = "β<sub>DW</sub> [aircraft/h]",
                          .ylabel = rwy_metric_label_of(RWY_METRIC_HOLDING, &c),
                          .titles = ft, .ylo = 0,
                          .yhi = ytop, .right = f * 1.6 };
    rwy_panel_text rp = { .font = f, .xlabel = "β<sub>SI</sub> band [aircraft/h]",
                          .ylabel = "k [per aircraft/h]", .titles = rt, .ylo = 0, .yhi = ktop,
                          .x0 = split };
    /* the bands' key below the fits, where it covers none of them */
    static char labels[32][96];
    rwy_legend_entry key[32];
    for (size_t k = 0; k < nb && k < 32; k++) {
        snprintf(labels[k], sizeof labels[k], "β<sub>SI</sub> %g–%g", o->bands[k],
                 o->bands[k + 1]);
        key[k] = (rwy_legend_entry){ labels[k], { .color = band_color(k, nb), .width = 1.3 },
                                     false };
    }
    /* a band with cells but no fit (under RWY_FIT_MIN_POINTS cells) is
     * drawn faint, and the key says so */
    bool sparse = slope_sparse(&c, &sl, o, nb, pa);
    size_t nkey = nb < 31 ? nb : 31;
    static char sparse_label[96];
    if (sparse) {
        snprintf(sparse_label, sizeof sparse_label, "faint: under %d cells, not fitted",
                 RWY_FIT_MIN_POINTS);
        key[nkey++] = (rwy_legend_entry){ sparse_label, { .color = { 0.4, 0.4, 0.4 },
                                                          .alpha = 0.25,
                                                          .marker = RWY_CIRCLE,
                                                          .marker_size = 3.4 }, false };
    }
    rwy_panels_fit(cr, split, cv->height, 2, 1, &fp, ax);
    double key_w = cv->width - ax[0].x - f;
    fp.bottom = rwy_legend_below_height(cr, key, nkey, key_w, f * 0.8) + f * 0.4;
    rwy_panels_fit(cr, split, cv->height, 2, 1, &fp, ax);
    rwy_legend_below(cr, ax[0].x, cv->height - fp.bottom, key_w, key, nkey, f * 0.8);
    rp.bottom = fp.bottom;
    rwy_panels_fit(cr, cv->width - split, cv->height, 2, 1, &rp, ax + 2);
    for (int m = 0; m < 2; m++) {
        rwy_axes *a = &ax[m], *b = &ax[2 + m];
        *a = (rwy_axes){ a->x, a->y, a->w, a->h, 0, top, 0, ytop };
        *b = (rwy_axes){ b->x, b->y, b->w, b->h, 0, o->bands[nb], 0, ktop };

        double bx[32], by[32], bse[32];
        size_t nbx = 0;
        for (size_t k = 0; k < nb; k++) {
            rwy_rgb col = band_color(k, nb);
            double x[128], y[128];
            size_t n = 0;
            for (size_t i = 0; i < c.n && n < 128; i++) {
                const rwy_cell *q = &c.v[i];
                if (q->mode == (rwy_mode)m && q->pa == pa && q->hold.n > 0 && q->stable &&
                    fabs(q->si_lo - o->bands[k]) < 1e-9) {
                    x[n] = q->dw_mean;
                    y[n++] = q->hold.mean;
                }
            }
            const rwy_slope *s = NULL;
            for (size_t i = 0; i < sl.n; i++)
                if (sl.v[i].mode == (rwy_mode)m && sl.v[i].pa == pa &&
                    fabs(sl.v[i].si_lo - o->bands[k]) < 1e-9)
                    s = &sl.v[i];
            /* a band too sparse to fit: its points faint, and no curve */
            rwy_style pts = { .color = col, .marker = RWY_CIRCLE, .marker_size = 3.4,
                              .alpha = s ? 0.85 : 0.25 };
            rwy_plot_markers(cr, a, x, y, n, &pts);
            if (!s)
                continue;
            found++;
            double fx[101], fy[101], reach = fit_reach(&c, (rwy_mode)m, pa, o->bands[k], top);
            for (int i = 0; i <= 100; i++) {
                fx[i] = reach * i / 100.0;
                fy[i] = s->fit.a * exp(s->fit.rate * fx[i]);
            }
            rwy_style fit = { .color = col, .width = 1.3 };
            rwy_plot_line(cr, a, fx, fy, 101, &fit);
            bx[nbx] = 0.5 * (o->bands[k] + o->bands[k + 1]);
            bse[nbx] = s->fit.rate_se;
            by[nbx++] = s->fit.rate;
        }
        rwy_axis_opts ao = { .xlabel = fp.xlabel, .ylabel = fp.ylabel, .title = ft[m],
                             .title_size = fp.title_size, .font = f, .grid = true,
                             .hide_xticklabels = m == 0 };
        rwy_axes_draw(cr, a, &ao);

        slope_rates(cr, b, &sl, m, pa, bx, by, bse, nbx, f);
        rwy_axis_opts bo = { .xlabel = rp.xlabel, .ylabel = rp.ylabel, .title = rate_title,
                             .title_size = rp.title_size, .font = f, .grid = true,
                             .hide_xticklabels = m == 0 };
        rwy_axes_draw(cr, b, &bo);
    }
    if (found == 0) {
        snprintf(err, errlen, "%s: no fits at P_A %g", o->input, pa);
        rc = RWY_EINPUT;
    }
    rwy_slopes_free(&sl);
    rwy_cells_free(&c);
    return rc;
}
