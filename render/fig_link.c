/* fig_link.c: an on/off realisation of the link over a window, message
 * attempts of length tau_msg every few seconds marked as through or cut,
 * and one message's tau_msg and latency eps dimensioned (the paper's
 * figure of communication reliability). */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>

#include "../src/link.h"
#include "../src/rng.h"
#include "figure.h"
#include "text.h"

/* One message's dimension: tau_msg above its bar, the latency eps after. */
typedef struct dimension {
    bool on;
    double x0, x1, xe, ya;  /* the bar's ends, eps's end, the line's height [px] */
    double tau;
} dimension;

static void draw_dimension(cairo_t *cr, const dimension *d, double latency, double f)
{
    double x0 = d->x0, x1 = d->x1, xe = d->xe, ya = d->ya;
    cairo_save(cr);
    rwy_set_color(cr, (rwy_rgb){ 0.1, 0.1, 0.1 }, 1);
    cairo_set_line_width(cr, 0.7);
    rwy_path_dimension(cr, x0, x1, ya, 3);
    cairo_move_to(cr, x1, ya + 9);
    cairo_line_to(cr, xe, ya + 9);
    cairo_stroke(cr);
    cairo_move_to(cr, xe, ya + 9);
    cairo_line_to(cr, xe - 3, ya + 7);
    cairo_line_to(cr, xe - 3, ya + 11);
    cairo_close_path(cr);
    cairo_fill(cr);
    cairo_restore(cr);
    char lab[64];
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    snprintf(lab, sizeof lab, "τ<sub>msg</sub> = %.1f s", d->tau);
    rwy_text(cr, RWY_TEXT_ANNOTATION, lab, f * 0.85, (x0 + x1) / 2, ya - 3, 0.5, 1, 0);
    snprintf(lab, sizeof lab, "ε = %g s", latency);
    /* on a light backing: it sits among the message bars */
    double lw, lh;
    rwy_text_extent(cr, lab, f * 0.85, &lw, &lh);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, xe + 2, ya + 9 - lh / 2, lw + 2, lh);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    rwy_text(cr, RWY_TEXT_ANNOTATION, lab, f * 0.85, xe + 3, ya + 9, 0, 0.5, 0);
}

/* The link's up periods over [0, T] shaded, its state as a step line;
 * returns the time it is up. */
static double link_state(cairo_t *cr, const rwy_axes *a, rwy_link *l, double T)
{
    double up_time = 0, t = 0;
    cairo_save(cr);
    cairo_rectangle(cr, a->x, a->y, a->w, a->h);
    cairo_clip(cr);
    rwy_set_color(cr, rwy_palette(2), 0.16);
    while (t < T) {
        bool up;
        double end;
        if (rwy_link_period(l, t, &up, &end) != 0)
            break;
        double e = fmin(end, T);
        if (up) {
            up_time += e - t;
            cairo_rectangle(cr, rwy_px(a, t), rwy_py(a, 1), rwy_px(a, e) - rwy_px(a, t),
                            rwy_py(a, 0) - rwy_py(a, 1));
            cairo_fill(cr);
        }
        t = e;
    }
    cairo_restore(cr);
    double sx[4096], sy[4096];
    size_t n = 0;
    for (t = 0; t < T && n + 2 < 4096;) {
        bool up;
        double end;
        if (rwy_link_period(l, t, &up, &end) != 0)
            break;
        double e = fmin(end, T);
        sx[n] = t, sy[n++] = up;
        sx[n] = e, sy[n++] = up;
        t = e;
    }
    rwy_style state = { .color = rwy_palette(2), .width = 1.4 };
    rwy_plot_line(cr, a, sx, sy, n, &state);
    return up_time;
}

int rwy_fig_link(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    const rwy_params *p = &o->p;
    /* more periods than a page has points to show them with */
    double periods = 2 * p->mu_on * (1 - p->pa) * o->window;
    if (periods > RWY_FIG_MAX_LINK_PERIODS)
        return rwy_fail(err, errlen, RWY_EINVAL, "--mu-on: %g /s at P_A %g makes %.3g "
                        "link periods in the %g s shown; at most %g (a shorter --window "
                        "or a lower --mu-on)", p->mu_on, p->pa, periods, o->window,
                        RWY_FIG_MAX_LINK_PERIODS);
    gsl_rng *r = rwy_rng_new(), *rt = rwy_rng_new();
    rwy_link l = { 0 };
    rwy_truncnorm tn;
    int rc;
    if (!r || !rt) {
        rc = rwy_fail(err, errlen, RWY_EGSL,
                      "GSL could not allocate a random number generator");
        goto fail;
    }
    if (rwy_truncnorm_init(&tn, p->tau_mean, p->tau_sd, p->tau_min, p->tau_max) != 0) {
        rc = rwy_fail(err, errlen, RWY_EFAIL, "tau: the truncation interval has no mass");
        goto fail;
    }
    rwy_rng_key(r, o->seed, 0, RWY_RNG_LINK);
    rwy_rng_key(rt, o->seed, 0, RWY_RNG_TAU);
    if ((rc = rwy_link_init(&l, p->pa, p->mu_on, r)) != RWY_OK) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    double T = o->window;
    cairo_t *cr = cv->cr;
    double f = o->font;
    /* margins from the text: the row names at the left, the title (its
     * longest form: every count at three digits) above, ticks and the
     * label below */
    bool voice = p->mode == RWY_MODE_VOICE;
    double w, h, left = 0, pad = f * 0.6;
    static const char *const rows[] = { "up", "down", "messages" };
    for (int i = 0; i < 3; i++) {
        rwy_text_extent(cr, rows[i], f, &w, &h);
        left = fmax(left, w);
    }
    left += 5 + 3.5 + pad;
    double aw = cv->width - left - f * 1.6;
    char longest[256];
    snprintf(longest, sizeof longest,
             "Link: P<sub>A</sub> = %g, μ<sub>on</sub> = %g /s, λ<sub>off</sub> = %.3g /s "
             "(up 100%% of this window); %s messages: 999 through, 999 cut", p->pa,
             p->mu_on, rwy_link_lambda_off(p->pa, p->mu_on), voice ? "voice" : "datalink");
    double title_size = rwy_text_fit_size(cr, longest, f * 1.1, f * 0.8, aw);
    rwy_text_fit_extent(cr, longest, title_size, title_size, aw, &w, &h);
    double head = pad + h + 5;
    rwy_text_extent(cr, "0", f, &w, &h);
    double foot = 3.5 + 1.5 + h + 3;
    rwy_text_extent(cr, "time [s]", f * 1.1, &w, &h);
    foot += h + pad;
    rwy_axes a = { left, head, aw, cv->height - head - foot, 0, T, -0.35, 2.1 };
    /* the message rows clear of the "up" label, and room above them for
     * the tau_msg dimension and its label, however short the axes: in
     * data units a point is (y1 - y0) / h, which depends on y1 */
    double tick_h, lab_h;
    rwy_text_extent(cr, "up", f, &w, &tick_h);
    rwy_text_extent(cr, "τ<sub>msg</sub>", f * 0.85, &w, &lab_h);
    double row = 1.35;
    for (int it = 0; it < 20 && a.h > 0; it++) {
        double pt = (a.y1 - a.y0) / a.h;
        row = fmax(1.35, 1 + (tick_h * 1.1 + 2.5) * pt);
        a.y1 = fmax(2.1, row + 0.18 + (lab_h + 14) * pt);
    }
    /* up periods shaded, the state as a step line */
    double up_time = link_state(cr, &a, &l, T);
    /* message attempts: sent every 4 s, through (green) or cut (red) */
    int through = 0, cut = 0;
    dimension dim = { .on = false };
    for (double ts = 1; ts < T - 1; ts += 4) {
        double tau = voice ? rwy_truncnorm_draw(&tn, rt) : 0;
        bool ok;
        rwy_link_pass(&l, ts, tau, &ok);
        through += ok;
        cut += !ok;
        rwy_rgb c = ok ? rwy_palette(2) : rwy_palette(3);
        double y = row + 0.18 * ((int)(ts / 4) % 2);
        cairo_save(cr);
        rwy_set_color(cr, c, 0.85);
        double x0 = rwy_px(&a, ts), x1 = rwy_px(&a, ts + fmax(tau, 0.25));
        cairo_rectangle(cr, x0, rwy_py(&a, y) - 2.5, fmax(x1 - x0, 1.2), 5);
        cairo_fill(cr);
        cairo_restore(cr);
        /* a message of the upper row, so its dimension sits above every bar */
        if (ok && !dim.on && voice && ts > T * 0.15 && (int)(ts / 4) % 2 == 1)
            dim = (dimension){ .on = true, .x0 = x0, .x1 = x1, .ya = rwy_py(&a, y) - 7,
                               .xe = rwy_px(&a, ts + tau + p->latency), .tau = tau };
    }
    /* after every bar, so that none is drawn over its labels */
    if (dim.on)
        draw_dimension(cr, &dim, p->latency, f);
    char title[256];
    snprintf(title, sizeof title,
             "Link: P<sub>A</sub> = %g, μ<sub>on</sub> = %g /s, λ<sub>off</sub> = %.3g /s "
             "(up %.0f%% of this window); %s messages: %d through, %d cut",
             p->pa, p->mu_on, rwy_link_lambda_off(p->pa, p->mu_on), 100 * up_time / T,
             voice ? "voice" : "datalink", through, cut);
    rwy_axis_opts ao = { .xlabel = "time [s]", .title = title, .title_size = title_size,
                         .font = f,
                         .hide_yticklabels = true, .yticks = -1 };
    rwy_axes_draw(cr, &a, &ao);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    rwy_text(cr, RWY_TEXT_TICK, "up", f, a.x - 5, rwy_py(&a, 1), 1, 0.5, 0);
    rwy_text(cr, RWY_TEXT_TICK, "down", f, a.x - 5, rwy_py(&a, 0), 1, 0.5, 0);
    rwy_text(cr, RWY_TEXT_TICK, "messages", f, a.x - 5, rwy_py(&a, row + 0.09), 1, 0.5, 0);
    rwy_link_free(&l);
    gsl_rng_free(r);
    gsl_rng_free(rt);
    return 0;
fail:
    rwy_link_free(&l);
    if (r)
        gsl_rng_free(r);
    if (rt)
        gsl_rng_free(rt);
    return rc;
}
