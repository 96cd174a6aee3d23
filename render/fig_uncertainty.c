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
    static double x[DRAWS], edges[2][BINS + 1], h[2][BINS], px[2][201], py[2][201];
    cairo_t *cr = cv->cr;
    double f = o->font;
    rwy_axes ax[2];
    char title[2][200];

    /* pilot response: Gamma(shape k, mean m), seed's ETA stream */
    rwy_rng_key(r, o->seed, 0, RWY_RNG_ETA);
    double k = p->pilot_shape, m = p->pilot_mean > 0 ? p->pilot_mean : 5;
    double theta = m / k, top = m + 5 * sqrt(k) * theta;
    for (size_t i = 0; i < DRAWS; i++)
        x[i] = rwy_rand_gamma_mean(r, m, k);
    histogram(x, DRAWS, 0, top, edges[0], h[0]);
    for (int i = 0; i <= 200; i++) {
        px[0][i] = top * i / 200.0;
        py[0][i] = gsl_ran_gamma_pdf(px[0][i], k, theta);
    }
    snprintf(title[0], sizeof title[0], "Pilot response η ~ Gamma(k = %g, mean %g s)", k, m);

    /* message time: TN(mean, sd; [min, max]), seed's TAU stream */
    rwy_truncnorm tn;
    if (rwy_truncnorm_init(&tn, p->tau_mean, p->tau_sd, p->tau_min, p->tau_max) != 0) {
        gsl_rng_free(r);
        snprintf(err, errlen, "tau: the truncation interval has no mass");
        return RWY_EINPUT;
    }
    rwy_rng_key(r, o->seed, 0, RWY_RNG_TAU);
    for (size_t i = 0; i < DRAWS; i++)
        x[i] = rwy_truncnorm_draw(&tn, r);
    double lo = fmax(0, p->tau_min - 1), hi = p->tau_max + 1;
    /* bins with tau_min and tau_max on their edges: no bar straddles a
     * bound where the density has no mass beyond it */
    if (p->tau_max > p->tau_min) {
        double w = (hi - lo) / BINS;
        double n_in = fmax(1, round((p->tau_max - p->tau_min) / w));
        w = (p->tau_max - p->tau_min) / n_in;
        lo = p->tau_min - w * round((p->tau_min - lo) / w);
        hi = lo + w * BINS;
    }
    histogram(x, DRAWS, lo, hi, edges[1], h[1]);
    for (int i = 0; i <= 200; i++) {
        px[1][i] = lo + (hi - lo) * i / 200.0;
        double d = 0;
        if (!tn.constant && px[1][i] >= p->tau_min && px[1][i] <= p->tau_max) {
            double mass = tn.upper ? tn.pa - tn.pb : tn.pb - tn.pa;
            d = gsl_ran_gaussian_pdf(px[1][i] - p->tau_mean, p->tau_sd) / mass;
        }
        py[1][i] = d;
    }
    snprintf(title[1], sizeof title[1],
             "Voice message τ<sub>msg</sub> ~ TN(%g, %g; [%g, %g]) s", p->tau_mean, p->tau_sd,
             p->tau_min, p->tau_max);

    double y1[2], t[32], step;
    for (int q = 0; q < 2; q++) {
        double ym = ymax_of(h[q], BINS, py[q], 201);
        rwy_nice_ticks(0, ym, 5, t, 32, &step);
        y1[q] = ceil(ym * 1.08 / step) * step;
    }
    rwy_rgb blue = rwy_palette(0), red = rwy_palette(3);
    rwy_style pdf = { .color = blue, .width = 1.6 }, tpdf = { .color = red, .width = 1.6 };
    rwy_legend_entry le[2][2] = {
        { { "Gamma density", pdf, false },
          { "20,000 draws", { .color = blue, .alpha = 0.35 }, true } },
        { { "TN density", tpdf, false },
          { "20,000 draws", { .color = red, .alpha = 0.35 }, true } },
    };
    const char *tp[2] = { title[0], title[1] };
    rwy_panel_text pt = { .font = f, .xlabel = "η [s]", .ylabel = "density [1/s]",
                          .titles = tp, .ylo = 0, .yhi = fmax(y1[0], y1[1]), .own_y = true };
    rwy_panels_fit(cr, cv->width, cv->height, 1, 2, &pt, ax);
    /* the legends inside their panels when both fit, else below each */
    bool below = !rwy_legend_fits(cr, &ax[0], le[0], 2, f * 0.85) ||
                 !rwy_legend_fits(cr, &ax[1], le[1], 2, f * 0.85);
    if (below) {
        pt.bottom = fmax(rwy_legend_below_height(cr, le[0], 2, ax[0].w, f * 0.85),
                         rwy_legend_below_height(cr, le[1], 2, ax[1].w, f * 0.85)) + f * 0.5;
        rwy_panels_fit(cr, cv->width, cv->height, 1, 2, &pt, ax);
    }
    const double xr[2][2] = { { 0, top }, { lo, hi } };
    const rwy_rgb col[2] = { blue, red };
    const char *xlabel[2] = { "η [s]", "τ<sub>msg</sub> [s]" };
    for (int q = 0; q < 2; q++) {
        ax[q].x0 = xr[q][0], ax[q].x1 = xr[q][1], ax[q].y0 = 0, ax[q].y1 = y1[q];
        rwy_plot_bars(cr, &ax[q], edges[q], h[q], BINS, col[q], 0.35, (rwy_rgb){ 1, 1, 1 });
        if (q == 0 || !tn.constant)
            rwy_plot_line(cr, &ax[q], px[q], py[q], 201, q == 0 ? &pdf : &tpdf);
        rwy_axis_opts ao = { .xlabel = xlabel[q], .ylabel = "density [1/s]",
                             .title = tp[q], .title_size = pt.title_size, .font = f,
                             .grid = true };
        rwy_axes_draw(cr, &ax[q], &ao);
        if (below)
            rwy_legend_below(cr, ax[q].x, cv->height - pt.bottom, ax[q].w, le[q], 2,
                             f * 0.85);
        else
            rwy_legend(cr, &ax[q], le[q], 2, 0, f * 0.85);
    }
    gsl_rng_free(r);
    return 0;
}
