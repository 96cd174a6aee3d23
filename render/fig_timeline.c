/* fig_timeline.c: one run over time: above, throughput in windows of
 * --window seconds (straight-in slots and downwind merges stacked, as
 * rwy_engine_metrics counts an interval) against the run's mean and the
 * runway's bound; below, each downwind aircraft's holding at its merge,
 * the window means, and those still holding at the horizon. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../src/pairs.h"
#include "../src/trace.h"
#include "figure.h"
#include "text.h"

/* The aircraft of the trace, or of a run of the model over its horizon. */
static int timeline_aircraft(const rwy_fig_opts *o, rwy_trace *tr, char *err, size_t errlen)
{
    if (o->trace)
        return rwy_fig_trace(o, tr, err, errlen);
    return rwy_fig_run(&o->p, o->engine, o->seed, o->p.horizon, tr, err, errlen);
}

/* The runway's bound [1/h]: 1/T_sep, or with a fleet one over its closest
 * pair of the classes that land (pairs.h), a trace's by its own table and
 * pair rule; *fleet says which. */
static double runway_bound(const rwy_fig_opts *o, const rwy_trace *tr, bool *fleet)
{
    rwy_params p = rwy_fig_trace_params(o, tr);
    double mu[RWY_NCLASS][RWY_NCLASS], least = INFINITY;
    bool present[RWY_NCLASS] = { false };
    *fleet = o->trace ? tr->classes : rwy_params_any_fleet(&o->p);
    if (!*fleet || rwy_pairs_table(&p, &tr->wake, mu) != 0) {
        *fleet = false;
        return 3600.0 / rwy_params_tsep_eff(&p);
    }
    for (size_t i = 0; i < tr->n; i++)
        if (tr->v[i].cls < RWY_NCLASS)
            present[tr->v[i].cls] = true;
    for (int a = 0; a < tr->wake.n; a++)
        for (int b = 0; b < tr->wake.n; b++)
            if (present[a] && present[b])
                least = fmin(least, mu[a][b]);
    return isfinite(least) ? 3600.0 / least : 3600.0 / rwy_params_tsep_eff(&p);
}

/* The run's horizon: --horizon for a run; for a trace, what its statuses
 * allow (at or after its last landing, before anything after it):
 * --horizon when given or when the default lies there, else the roundest
 * time there.  0, or RWY_EINPUT when a given --horizon contradicts them. */
static int timeline_horizon(const rwy_fig_opts *o, const rwy_trace *tr, double *h, char *err,
                            size_t errlen)
{
    *h = o->p.horizon;
    if (!o->trace)
        return 0;
    /* the trace's times are written to a microsecond */
    double lo = tr->horizon_lo - 1e-6, hi = tr->horizon_hi + 1e-6;
    if (*h >= lo && *h < hi)
        return 0;
    if (o->horizon_given)
        return rwy_fail(err, errlen, RWY_EINPUT, "--horizon: %g s, but %s's statuses put "
                        "its run's horizon at or after %g s and before %g s", *h, o->trace,
                        tr->horizon_lo, tr->horizon_hi);
    static const double round_to[] = { 3600, 600, 60, 1 };
    for (size_t k = 0; k < sizeof round_to / sizeof round_to[0]; k++) {
        double t = ceil(tr->horizon_lo / round_to[k] - 1e-9) * round_to[k];
        if (t >= lo && t < hi && t > 0) {
            *h = t;
            return 0;
        }
    }
    *h = tr->horizon_lo > 0 ? tr->horizon_lo : o->p.horizon;
    return 0;
}

/* Each merge (hx, hy: time in unit, holding) and each aircraft still
 * holding at the horizon with the time it has held so far (ux, uy: its
 * holding is at least that); their counts, and the largest holding into
 * *hmax. */
static void timeline_holds(const rwy_trace *tr, double horizon, double unit, double *hx,
                           double *hy, size_t *nh, double *ux, double *uy, size_t *nu,
                           double *hmax)
{
    *nh = *nu = 0;
    for (size_t i = 0; i < tr->n; i++) {
        const rwy_aircraft *a = &tr->v[i];
        if (a->stream != RWY_DW || !(a->t_entry > 0 && a->t_entry <= horizon))
            continue;
        if (a->merged && a->t_merge <= horizon) {
            hx[*nh] = a->t_merge / unit;
            hy[(*nh)++] = a->t_hold;
            *hmax = fmax(*hmax, a->t_hold);
        } else if (!a->merged || a->t_merge > horizon) {
            double held = isfinite(a->t_turn) && a->t_turn <= horizon ? a->t_hold
                                                                        : horizon - a->t_entry;
            ux[*nu] = horizon / unit;
            uy[(*nu)++] = held;
            *hmax = fmax(*hmax, held);
        }
    }
}

/* The two panels' titles: the source and the whole run's figures. */
static void timeline_titles(const rwy_fig_opts *o, const rwy_metrics *all, double horizon,
                            char ttl[2][320])
{
    char src[200];
    if (o->trace)
        snprintf(src, sizeof src, "trace %s", o->trace);
    else
        snprintf(src, sizeof src, "a run: %s, P<sub>A</sub> %g, Λ<sub>SI</sub> %g, "
                 "Λ<sub>DW</sub> %g /h, seed %llu", rwy_mode_name(o->p.mode), o->p.pa,
                 o->p.lambda_si, o->p.lambda_dw, (unsigned long long)o->seed);
    snprintf(ttl[0], 320, "Throughput in %g s windows (%s): %.1f aircraft/h over %.4g h",
             o->window, src, all->throughput, horizon / 3600);
    if (all->n_merged > 0)
        snprintf(ttl[1], 320, "Holding of each downwind merge: mean %.0f s over %llu, "
                 "immediate turns %.0f%%", all->mean_hold, (unsigned long long)all->n_merged,
                 100 * all->immediate_fraction);
    else
        snprintf(ttl[1], 320, "Holding of each downwind merge: none merged");
}

int rwy_fig_timeline(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    rwy_trace tr = { 0 };
    int rc = timeline_aircraft(o, &tr, err, errlen);
    if (rc != 0)
        return rc;
    double horizon;
    if ((rc = timeline_horizon(o, &tr, &horizon, err, errlen)) != 0) {
        rwy_trace_free(&tr);
        return rc;
    }
    rwy_metrics *w = NULL, all = { .t_from = 0, .t_to = horizon };
    size_t nw = 0;
    if ((rc = rwy_trace_windows(tr.v, tr.n, horizon, o->window, &w, &nw)) != 0) {
        rc = rc == RWY_EINVAL
                 ? rwy_fail(err, errlen, RWY_EINPUT, "--window: %g s makes more than %d "
                            "windows of a %g s run", o->window, RWY_TRACE_MAX_WINDOWS, horizon)
                 : rwy_fail(err, errlen, rc, "out of memory");
        rwy_trace_free(&tr);
        return rc;
    }
    for (size_t i = 0; i < tr.n; i++)
        rwy_metrics_count(&all, &tr.v[i]);
    rwy_metrics_finish(&all);
    /* hours on a long run, minutes on a short one */
    bool hours = horizon > 3 * 3600;
    double unit = hours ? 3600 : 60;
    size_t n_ac = tr.n + 2 * nw + 8;
    double *edges = malloc((nw + 1) * sizeof *edges), *si = malloc(nw * sizeof *si);
    double *tot = malloc(nw * sizeof *tot);
    double *mx = malloc(2 * nw * sizeof *mx), *my = malloc(2 * nw * sizeof *my);
    double *hx = malloc(n_ac * sizeof *hx), *hy = malloc(n_ac * sizeof *hy);
    double *ux = malloc(n_ac * sizeof *ux), *uy = malloc(n_ac * sizeof *uy);
    if (!edges || !si || !tot || !mx || !my || !hx || !hy || !ux || !uy) {
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        goto out;
    }
    bool fleet;
    double top = runway_bound(o, &tr, &fleet);
    double tmax = top, hmax = 0;
    for (size_t k = 0; k < nw; k++) {
        double per_h = 3600.0 / (w[k].t_to - w[k].t_from);
        edges[k] = w[k].t_from / unit;
        si[k] = (double)w[k].n_si * per_h;
        tot[k] = w[k].throughput;
        tmax = fmax(tmax, tot[k]);
        /* the window's mean holding as a step */
        mx[2 * k] = w[k].t_from / unit;
        mx[2 * k + 1] = w[k].t_to / unit;
        my[2 * k] = my[2 * k + 1] = w[k].mean_hold;
    }
    edges[nw] = horizon / unit;
    size_t nh, nu;
    timeline_holds(&tr, horizon, unit, hx, hy, &nh, ux, uy, &nu, &hmax);
    cairo_t *cr = cv->cr;
    double f = o->font, t[32], step;
    rwy_nice_ticks(0, tmax, 6, t, 32, &step);
    double ttop = ceil(tmax * 1.05 / step - 1e-9) * step;
    int nt = rwy_nice_ticks(0, hmax > 0 ? hmax : 1, 6, t, 32, &step);
    double htop = nt > 0 && hmax > 0 ? ceil(hmax * 1.05 / step - 1e-9) * step : 60;

    char ttl[2][320];
    timeline_titles(o, &all, horizon, ttl);
    const char *tp[2] = { ttl[0], ttl[1] };
    rwy_rgb c_si = rwy_palette(0), c_dw = rwy_palette(1), c_hold = rwy_palette(2);
    rwy_legend_entry key[6] = {
        { "straight-in slots", { .color = c_si }, true },
        { "downwind merges", { .color = c_dw }, true },
        { "the run's throughput", { .color = { 0.1, 0.1, 0.1 }, .width = 1.1,
                                    .dash = RWY_DASHED }, false },
        { fleet ? "1/min T<sub>sep</sub>, the runway's bound"
                : "1/T<sub>sep</sub>, the runway's bound",
          { .color = { 0.4, 0.4, 0.4 }, .width = 0.9, .dash = RWY_DOTTED }, false },
        { "holding of a merge; window mean", { .color = c_hold, .width = 1.3,
                                               .marker = RWY_CIRCLE, .marker_size = 3.4 },
          false },
        { "still holding at the horizon (so far)", { .color = rwy_palette(3),
                                                    .marker = RWY_TRIANGLE,
                                                    .marker_size = 3.6 }, false },
    };
    size_t nkey = nu > 0 ? 6 : 5;
    rwy_panel_text pt = { .font = f, .xlabel = hours ? "Time [h]" : "Time [min]",
                          .ylabel = "Throughput [aircraft/h]", .titles = tp, .ylo = 0,
                          .yhi = fmax(ttop, htop) };
    rwy_axes ax[2];
    rwy_panels_fit(cr, cv->width, cv->height, 2, 1, &pt, ax);
    double key_w = cv->width - ax[0].x - f;
    pt.bottom = rwy_legend_below_height(cr, key, nkey, key_w, f * 0.85) + f * 0.6;
    rwy_panels_fit(cr, cv->width, cv->height, 2, 1, &pt, ax);
    rwy_legend_below(cr, ax[0].x, cv->height - pt.bottom + f * 0.3, key_w, key, nkey,
                     f * 0.85);
    rwy_axes *a = &ax[0], *b = &ax[1];
    /* room past the horizon for the markers of those still holding */
    double xend = horizon / unit * (nu > 0 ? 1.025 : 1);
    *a = (rwy_axes){ a->x, a->y, a->w, a->h, 0, xend, 0, ttop };
    *b = (rwy_axes){ b->x, b->y, b->w, b->h, 0, xend, 0, htop };

    rwy_rgb edge = { 1, 1, 1 };
    rwy_plot_bars(cr, a, edges, tot, nw, c_dw, 0.9, edge);
    rwy_plot_bars(cr, a, edges, si, nw, c_si, 0.9, edge);
    double lx[2] = { 0, horizon / unit }, ly[2] = { all.throughput, all.throughput };
    double by[2] = { top, top };
    rwy_style mean = { .color = { 0.1, 0.1, 0.1 }, .width = 1.1, .dash = RWY_DASHED };
    rwy_style bound = { .color = { 0.4, 0.4, 0.4 }, .width = 0.9, .dash = RWY_DOTTED };
    rwy_plot_line(cr, a, lx, ly, 2, &mean);
    rwy_plot_line(cr, a, lx, by, 2, &bound);
    rwy_axis_opts ao = { .ylabel = pt.ylabel, .xlabel = pt.xlabel, .title = ttl[0],
                         .title_size = pt.title_size, .font = f, .grid = true,
                         .hide_xticklabels = true };
    rwy_axes_draw(cr, a, &ao);

    rwy_style dots = { .color = c_hold, .marker = RWY_CIRCLE, .marker_size = 3.4, .alpha = 0.8 };
    rwy_plot_markers(cr, b, hx, hy, nh, &dots);
    rwy_style steps = { .color = c_hold, .width = 1.3 };
    rwy_plot_line(cr, b, mx, my, 2 * nw, &steps);
    rwy_style open = { .color = rwy_palette(3), .marker = RWY_TRIANGLE, .marker_size = 3.6 };
    rwy_plot_markers(cr, b, ux, uy, nu, &open);
    rwy_axis_opts bo = { .ylabel = "Holding [s]", .xlabel = pt.xlabel, .title = ttl[1],
                         .title_size = pt.title_size, .font = f, .grid = true };
    rwy_axes_draw(cr, b, &bo);
out:
    free(edges);
    free(si);
    free(tot);
    free(mx);
    free(my);
    free(hx);
    free(hy);
    free(ux);
    free(uy);
    free(w);
    rwy_trace_free(&tr);
    return rc;
}
