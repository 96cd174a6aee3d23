/* fig_uncertainty.c: the human and message-time models: the pilot
 * response Gamma density with a histogram of its draws, and the voice
 * message time's truncated normal with a histogram of its draws (the
 * paper's figure of uncertainty models). */
#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdio.h>

#include "../src/rng.h"
#include "figure.h"

enum { DRAWS = 20000, BINS = 40 };

/* Density-normalised histogram of x over [lo, hi) in BINS bins. */
static void histogram(const double *x, size_t n, double lo, double hi,
                      double *edges, double *h)
{
    double w = (hi - lo) / BINS;
    for (int i = 0; i <= BINS; i++)
        edges[i] = lo + w * i;
    for (int i = 0; i < BINS; i++)
        h[i] = 0;
    for (size_t k = 0; k < n; k++) {
        long b = (long)floor((x[k] - lo) / w);
        if (b >= 0 && b < BINS)
            h[b] += 1.0 / ((double)n * w);
    }
}

static double ymax_of(const double *a, size_t na, const double *b, size_t nb)
{
    double m = 0;
    for (size_t i = 0; i < na; i++)
        m = fmax(m, a[i]);
    for (size_t i = 0; i < nb; i++)
        m = fmax(m, b[i]);
    return m;
}

int rwy_fig_uncertainty(rwy_canvas *cv, const rwy_fig_opts *o, char *err,
                        size_t errlen)
{
    const rwy_params *p = &o->p;
    gsl_rng *r = rwy_rng_new();
    if (!r) {
        return rwy_fail(err, errlen, RWY_EGSL,
                        "GSL could not allocate a random number generator");
    }
    static double x[DRAWS], edges[BINS + 1], h[BINS], px[201], py[201];
    cairo_t *cr = cv->cr;
    double f = o->font;
    rwy_axes ax[2];
    rwy_panel_grid(5 * f, 3 * f, cv->width - 6.5 * f, cv->height - 7.6 * f, 1, 2,
                   5 * f, 0, ax);
    char title[200];

    /* pilot response: Gamma(shape k, mean m), seed's ETA stream */
    gsl_rng_set(r, rwy_rng_seed32(o->seed, 0, RWY_RNG_ETA));
    double k = p->pilot_shape, m = p->pilot_mean > 0 ? p->pilot_mean : 5;
    double theta = m / k, top = m + 5 * sqrt(k) * theta;
    for (size_t i = 0; i < DRAWS; i++)
        x[i] = rwy_rand_gamma_mean(r, m, k);
    histogram(x, DRAWS, 0, top, edges, h);
    for (int i = 0; i <= 200; i++) {
        px[i] = top * i / 200.0;
        py[i] = gsl_ran_gamma_pdf(px[i], k, theta);
    }
    double t[32], step;
    double ym = ymax_of(h, BINS, py, 201);
    rwy_nice_ticks(0, ym, 5, t, 32, &step);
    ax[0].x0 = 0, ax[0].x1 = top, ax[0].y0 = 0, ax[0].y1 = ceil(ym * 1.08 / step) * step;
    rwy_rgb blue = rwy_palette(0), red = rwy_palette(3);
    rwy_plot_bars(cr, &ax[0], edges, h, BINS, blue, 0.35, (rwy_rgb){ 1, 1, 1 });
    rwy_style pdf = { .color = blue, .width = 1.6 };
    rwy_plot_line(cr, &ax[0], px, py, 201, &pdf);
    snprintf(title, sizeof title, "Pilot response η ~ Gamma(k = %g, mean %g s)", k, m);
    rwy_axis_opts a0 = { .xlabel = "η [s]", .ylabel = "density [1/s]", .title = title,
                         .font = f, .grid = true };
    rwy_axes_draw(cr, &ax[0], &a0);
    rwy_legend_entry le0[2] = {
        { "Gamma density", pdf, false },
        { "20,000 draws", { .color = blue, .alpha = 0.35 }, true },
    };
    rwy_legend(cr, &ax[0], le0, 2, 0, f * 0.85);

    /* message time: TN(mean, sd; [min, max]), seed's TAU stream */
    rwy_truncnorm tn;
    if (rwy_truncnorm_init(&tn, p->tau_mean, p->tau_sd, p->tau_min, p->tau_max) != 0) {
        gsl_rng_free(r);
        snprintf(err, errlen, "tau: the truncation interval has no mass");
        return RWY_EINPUT;
    }
    gsl_rng_set(r, rwy_rng_seed32(o->seed, 0, RWY_RNG_TAU));
    for (size_t i = 0; i < DRAWS; i++)
        x[i] = rwy_truncnorm_draw(&tn, r);
    double lo = fmax(0, p->tau_min - 1), hi = p->tau_max + 1;
    histogram(x, DRAWS, lo, hi, edges, h);
    for (int i = 0; i <= 200; i++) {
        px[i] = lo + (hi - lo) * i / 200.0;
        double d = 0;
        if (!tn.constant && px[i] >= p->tau_min && px[i] <= p->tau_max) {
            double mass = tn.upper ? tn.pa - tn.pb : tn.pb - tn.pa;
            d = gsl_ran_gaussian_pdf(px[i] - p->tau_mean, p->tau_sd) / mass;
        }
        py[i] = d;
    }
    ym = ymax_of(h, BINS, py, 201);
    rwy_nice_ticks(0, ym, 5, t, 32, &step);
    ax[1].x0 = lo, ax[1].x1 = hi, ax[1].y0 = 0, ax[1].y1 = ceil(ym * 1.08 / step) * step;
    rwy_plot_bars(cr, &ax[1], edges, h, BINS, red, 0.35, (rwy_rgb){ 1, 1, 1 });
    rwy_style tpdf = { .color = red, .width = 1.6 };
    if (!tn.constant)
        rwy_plot_line(cr, &ax[1], px, py, 201, &tpdf);
    snprintf(title, sizeof title, "Voice message τ<sub>msg</sub> ~ TN(%g, %g; [%g, %g]) s",
             p->tau_mean, p->tau_sd, p->tau_min, p->tau_max);
    rwy_axis_opts a1 = { .xlabel = "τ<sub>msg</sub> [s]", .ylabel = "density [1/s]",
                         .title = title, .font = f, .grid = true };
    rwy_axes_draw(cr, &ax[1], &a1);
    rwy_legend_entry le1[2] = {
        { "truncated normal density", tpdf, false },
        { "20,000 draws", { .color = red, .alpha = 0.35 }, true },
    };
    rwy_legend(cr, &ax[1], le1, 2, 0, f * 0.85);
    gsl_rng_free(r);
    return 0;
}
