/* analyze.c: binning, exponential fits and validation of sweep samples. */
#include "analyze.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "theory.h"

typedef struct group {
    rwy_mode mode;
    double pa;
} group;

static int group_cmp(const void *a, const void *b)
{
    const group *x = a, *y = b;
    if (x->mode != y->mode)
        return x->mode < y->mode ? -1 : 1;
    return (x->pa < y->pa) - (x->pa > y->pa);   /* P_A descending */
}

typedef struct acc_cell {
    rwy_acc thr, imm, hold, p95, growth;
    uint64_t undrained;
    double si_sum, dw_sum, theory_sum;
    uint64_t n;
} acc_cell;

/* Index of the bin [e[i], e[i+1]) holding x, or -1. */
static long edge_bin(const double *e, size_t n_edges, double x)
{
    if (!(x >= e[0]) || !(x < e[n_edges - 1]))
        return -1;
    size_t lo = 0, hi = n_edges - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (e[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    return (long)lo;
}

int rwy_analyze_edges(const rwy_samples *s, double bin, double **edges, size_t *n)
{
    double top = s->top > 0 ? s->top : 3600.0 / s->tsep, off = 0;
    if (s->counts) {
        top = 0;
        for (size_t i = 0; i < s->n; i++)
            top = fmax(top, s->v[i].beta_si);
        off = bin / 2;
    }
    double bins = ceil((top + off) / bin - 1e-9) + 2;
    if (!(bins <= RWY_ANALYZE_MAX_BINS))
        return RWY_EINVAL;
    *n = (size_t)bins - 1;
    if (s->counts && (double)(*n - 1) * bin - off <= top)
        (*n)++;
    *edges = malloc(*n * sizeof **edges);
    if (!*edges)
        return RWY_ENOMEM;
    for (size_t i = 0; i < *n; i++)
        (*edges)[i] = (double)i * bin - off;
    return 0;
}

/* The samples' closed form (theory.h): the appendix's, or tabulated with
 * their fleet's pairs; one that cannot be made reads NAN. */
static void theory_curve(const rwy_samples *s, rwy_theory_curve *c)
{
    rwy_params p = s->params;
    p.tsep = s->tsep;
    (void)rwy_theory_curve_init(c, &p);
}

bool rwy_cell_steady(const rwy_cell *c)
{
    if (c->growth.n == 0)
        return true;
    double first = c->hold.mean - 0.5 * c->growth.mean;
    /* growth by half or more is overload whatever the interval says (a
     * cell mixes the samples of a bin: few, and not alike) */
    if (c->growth.mean > 0.5 * first)
        return false;
    return !(c->growth.n >= 2 && isfinite(c->growth.ci95) &&
             c->growth.mean - c->growth.ci95 > 0 && c->growth.mean > 0.1 * first);
}

int rwy_analyze_cells(const rwy_samples *s, const double *si_edges,
                      size_t n_edges, double dw_width, uint64_t min_count,
                      rwy_cells *out, char *err, size_t errlen)
{
    *out = (rwy_cells){ 0 };
    if (n_edges < 2 || !(dw_width > 0)) {
        return rwy_fail(err, errlen, RWY_EINVAL,
                        "need two edges and a positive bin width");
    }
    /* distinct (mode, P_A), sorted */
    group *g = NULL;
    size_t ng = 0, gcap = 0;
    double dw_max = 0;
    for (size_t i = 0; i < s->n; i++) {
        const rwy_sample *x = &s->v[i];
        dw_max = fmax(dw_max, x->beta_dw);
        size_t k = 0;
        while (k < ng && !(g[k].mode == x->mode && g[k].pa == x->pa))
            k++;
        if (k == ng) {
            if (ng == RWY_ANALYZE_MAX_GROUPS) {
                free(g);
                return rwy_fail(err, errlen, RWY_EINPUT, "more than %d (mode, P_A) "
                                "pairs in the data", RWY_ANALYZE_MAX_GROUPS);
            }
            if (RWY_GROW(g, ng + 1, gcap) != 0) {
                free(g);
                return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
            }
            g[ng++] = (group){ x->mode, x->pa };
        }
    }
    if (ng > 1)   /* g is NULL without rows, which qsort may not take */
        qsort(g, ng, sizeof *g, group_cmp);
    /* counts sit at bin centres, rates at edges from 0 */
    double off = s->counts ? dw_width / 2 : 0;
    double cells = (double)ng * (double)(n_edges - 1) * (floor((dw_max + off) / dw_width) + 1);
    if (!(cells <= RWY_ANALYZE_MAX_CELLS)) {
        free(g);
        return rwy_fail(err, errlen, RWY_EINVAL, "%.3g cells (%zu (mode, P_A) x %zu "
                        "x %.0f bins) of width %g; at most %g: a wider --bin", cells, ng,
                        n_edges - 1, floor((dw_max + off) / dw_width) + 1, dw_width,
                        RWY_ANALYZE_MAX_CELLS);
    }
    size_t nsi = n_edges - 1, ndw = (size_t)floor((dw_max + off) / dw_width) + 1;
    acc_cell *acc = calloc(ng * nsi * ndw + 1, sizeof *acc);
    if (!acc) {
        free(g);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    rwy_theory_curve curve;
    theory_curve(s, &curve);
    for (size_t i = 0; i < s->n; i++) {
        const rwy_sample *x = &s->v[i];
        long bs = edge_bin(si_edges, n_edges, x->beta_si);
        if (bs < 0)
            continue;
        size_t bd = (size_t)floor((x->beta_dw + off) / dw_width);
        size_t k = 0;
        while (!(g[k].mode == x->mode && g[k].pa == x->pa))
            k++;
        acc_cell *c = &acc[(k * nsi + (size_t)bs) * ndw + bd];
        c->n++;
        c->si_sum += x->beta_si;
        c->dw_sum += x->beta_dw;
        c->theory_sum += s->counts ? NAN
                                   : rwy_theory_curve_throughput(&curve, x->beta_si, x->beta_dw);
        rwy_acc_add(&c->thr, x->throughput);
        rwy_acc_add(&c->imm, x->immediate);
        rwy_acc_add(&c->hold, x->hold);
        rwy_acc_add(&c->p95, x->ss_p95);
        rwy_acc_add(&c->growth, x->ss_growth);
        c->undrained += x->undrained;
    }
    size_t total = 0;
    for (size_t i = 0; i < ng * nsi * ndw; i++)
        total += acc[i].n >= min_count && acc[i].n > 0;
    out->v = calloc(total ? total : 1, sizeof *out->v);
    int rc = 0;
    if (!out->v)
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    for (size_t k = 0; rc == 0 && k < ng; k++)
        for (size_t a = 0; rc == 0 && a < nsi; a++)
            for (size_t b = 0; b < ndw; b++) {
                const acc_cell *c = &acc[(k * nsi + a) * ndw + b];
                if (c->n == 0 || c->n < min_count)
                    continue;
                rwy_cell *o = &out->v[out->n++];
                *o = (rwy_cell){
                    .mode = g[k].mode, .pa = g[k].pa,
                    .si_lo = si_edges[a], .si_hi = si_edges[a + 1],
                    .dw_lo = (double)b * dw_width - off,
                    .dw_hi = (double)(b + 1) * dw_width - off,
                    .si_mean = c->si_sum / (double)c->n,
                    .dw_mean = c->dw_sum / (double)c->n,
                    .theory = c->theory_sum / (double)c->n,
                    .stable = true,
                };
                if (rwy_acc_stat(&c->thr, &o->thr) || rwy_acc_stat(&c->imm, &o->imm) ||
                    rwy_acc_stat(&c->hold, &o->hold) || rwy_acc_stat(&c->p95, &o->p95) ||
                    rwy_acc_stat(&c->growth, &o->growth)) {
                    rc = rwy_fail(err, errlen, RWY_EGSL,
                                  "GSL failed on a t quantile");
                    break;
                }
                if (s->steady)
                    o->stable = c->undrained == 0 && rwy_cell_steady(o);
            }
    free(acc);
    free(g);
    rwy_theory_curve_free(&curve);
    out->counts = s->counts;
    out->params = s->params;
    out->params.tsep = s->tsep;
    out->pairs = s->pairs;
    out->steady = s->steady;
    if (rc != 0)
        rwy_cells_free(out);
    return rc;
}

int rwy_analyze_capacity_delay(const rwy_samples *s, double mix, double tol, double bin,
                               uint64_t min_count, rwy_cells *out, char *err,
                               size_t errlen)
{
    *out = (rwy_cells){ 0 };
    if (!(mix >= 0 && mix <= 1) || !(tol > 0 && tol <= 0.5) || !(bin > 0))
        return rwy_fail(err, errlen, RWY_EINVAL, "a mix in [0, 1], a tolerance in "
                        "(0, 0.5] and a bin above 0");
    if (s->counts)
        return rwy_fail(err, errlen, RWY_EINPUT, "an atc sweep's axes are aircraft "
                        "counts of a window, not a demand that grows");
    /* the band's samples as (demand, share): binned as cells by demand and
     * in one share bin, they give the curve's points and their mean share */
    /* the inner binning's closed form is replaced below: it takes none */
    rwy_samples band = { .tsep = s->tsep, .top = s->top, .ideal = s->ideal, .steady = s->steady };
    rwy_params_default(&band.params);
    double most = 0;
    for (size_t i = 0; i < s->n; i++) {
        const rwy_sample *x = &s->v[i];
        double d = x->beta_si + x->beta_dw;
        if (d > 0 && fabs(x->beta_dw / d - mix) <= tol) {
            band.n++;
            most = fmax(most, d);
        }
    }
    if (band.n == 0)
        return 0;
    double nb = floor(most / bin) + 1;
    if (!(nb <= RWY_ANALYZE_MAX_BINS))
        return rwy_fail(err, errlen, RWY_EINVAL, "%.3g demand bins of %g; at most %g",
                        nb, bin, RWY_ANALYZE_MAX_BINS);
    band.v = malloc(band.n * sizeof *band.v);
    double *edges = malloc(((size_t)nb + 1) * sizeof *edges);
    if (!band.v || !edges) {
        free(band.v);
        free(edges);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    size_t k = 0;
    for (size_t i = 0; i < s->n; i++) {
        rwy_sample x = s->v[i];
        double d = x.beta_si + x.beta_dw;
        if (!(d > 0 && fabs(x.beta_dw / d - mix) <= tol))
            continue;
        x.beta_dw /= d;
        x.beta_si = d;
        band.v[k++] = x;
    }
    for (size_t i = 0; i <= (size_t)nb; i++)
        edges[i] = (double)i * bin;
    int rc = rwy_analyze_cells(&band, edges, (size_t)nb + 1, 2, min_count, out, err, errlen);
    /* the share bin is the mix band; the closed form at the cell's mean
     * demand and share (the binning took it at (demand, share)) */
    rwy_theory_curve curve;
    theory_curve(s, &curve);
    for (size_t i = 0; rc == 0 && i < out->n; i++) {
        rwy_cell *c = &out->v[i];
        c->dw_lo = mix - tol;
        c->dw_hi = mix + tol;
        c->theory = rwy_theory_curve_throughput(&curve, c->si_mean * (1 - c->dw_mean),
                                                c->si_mean * c->dw_mean);
    }
    rwy_theory_curve_free(&curve);
    out->params = s->params;
    out->params.tsep = s->tsep;
    out->pairs = s->pairs;
    free(band.v);
    free(edges);
    return rc;
}

void rwy_cells_free(rwy_cells *c)
{
    free(c->v);
    *c = (rwy_cells){ 0 };
}

/* ---- the exponential fit ------------------------------------------------- */

typedef struct pts {
    const double *x, *y;
} pts;

static int expo_f(const gsl_vector *p, void *data, gsl_vector *f)
{
    const pts *d = data;
    double a = gsl_vector_get(p, 0), k = gsl_vector_get(p, 1);
    for (size_t i = 0; i < f->size; i++)
        gsl_vector_set(f, i, a * exp(k * d->x[i]) - d->y[i]);
    return GSL_SUCCESS;
}

static int expo_df(const gsl_vector *p, void *data, gsl_matrix *J)
{
    const pts *d = data;
    double a = gsl_vector_get(p, 0), k = gsl_vector_get(p, 1);
    for (size_t i = 0; i < J->size1; i++) {
        double e = exp(k * d->x[i]);
        gsl_matrix_set(J, i, 0, e);
        gsl_matrix_set(J, i, 1, a * d->x[i] * e);
    }
    return GSL_SUCCESS;
}

static double r_squared(const double *x, const double *y, size_t n, double a,
                        double k)
{
    double mean = 0, ss_tot = 0, ss_res = 0;
    for (size_t i = 0; i < n; i++)
        mean += y[i] / (double)n;
    for (size_t i = 0; i < n; i++) {
        double r = y[i] - a * exp(k * x[i]);
        ss_res += r * r;
        ss_tot += (y[i] - mean) * (y[i] - mean);
    }
    if (ss_tot == 0)
        return ss_res == 0 ? 1 : NAN;
    return 1 - ss_res / ss_tot;
}

/* Levenberg-Marquardt from (a, k); 0 with the result, RWY_EGSL if GSL
 * fails. */
static int expo_nonlinear(const double *x, const double *y, size_t n, double *a,
                          double *k, double *k_se)
{
    pts d = { x, y };
    gsl_multifit_nlinear_fdf fdf = { .f = expo_f, .df = expo_df, .n = n, .p = 2,
                                     .params = &d };
    gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace *w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, n, 2);
    if (!w)
        return RWY_EGSL;
    double p0[2] = { *a, *k };
    gsl_vector_view v = gsl_vector_view_array(p0, 2);
    int info, rc = gsl_multifit_nlinear_init(&v.vector, &fdf, w);
    if (rc == GSL_SUCCESS)
        rc = gsl_multifit_nlinear_driver(200, 1e-12, 1e-12, 0, NULL, NULL, &info, w);
    if (rc == GSL_SUCCESS) {
        const gsl_vector *r = gsl_multifit_nlinear_position(w);
        double na = gsl_vector_get(r, 0), nk = gsl_vector_get(r, 1);
        if (isfinite(na) && isfinite(nk)) {
            *a = na;
            *k = nk;
            /* the covariance scaled by the residual variance */
            gsl_matrix *cov = gsl_matrix_alloc(2, 2);
            double chi = gsl_blas_dnrm2(gsl_multifit_nlinear_residual(w));
            *k_se = NAN;
            if (cov && n > 2 &&
                gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, cov) ==
                    GSL_SUCCESS)
                *k_se = sqrt(chi * chi / (double)(n - 2) * gsl_matrix_get(cov, 1, 1));
            if (cov)
                gsl_matrix_free(cov);
        } else {
            rc = GSL_FAILURE;
        }
    }
    gsl_multifit_nlinear_free(w);
    return rc == GSL_SUCCESS ? 0 : RWY_EGSL;
}

int rwy_fit_exponential(const double *x, const double *y, size_t n, rwy_fit *f)
{
    *f = (rwy_fit){ .a = NAN, .rate = NAN, .rate_se = NAN, .r2 = NAN };
    double *ly = malloc((n ? n : 1) * sizeof *ly);
    double *xx = malloc((n ? n : 1) * sizeof *xx);
    double *yy = malloc((n ? n : 1) * sizeof *yy);
    size_t m = 0;
    int rc = ly && xx && yy ? RWY_EFAIL : RWY_ENOMEM;
    for (size_t i = 0; ly && xx && yy && i < n; i++)
        if (y[i] > 0 && isfinite(y[i]) && isfinite(x[i])) {
            xx[m] = x[i];
            yy[m] = y[i];
            ly[m++] = log(y[i]);
        }
    double c0, c1, cov00, cov01, cov11, sumsq;
    if (m >= 2 && gsl_fit_linear(xx, 1, ly, 1, m, &c0, &c1, &cov00, &cov01, &cov11,
                                 &sumsq) == GSL_SUCCESS) {
        double a = exp(c0), k = c1;
        /* GSL's covariance is scaled by the scatter about the line */
        double k_se = m > 2 ? sqrt(cov11) : NAN;
        f->method = "log-linear";
        /* two points are fitted exactly by the log-linear line */
        if (m > 2 && expo_nonlinear(xx, yy, m, &a, &k, &k_se) == 0)
            f->method = "nonlinear";
        f->rate_se = k_se;
        f->points = m;
        f->a = a;
        f->rate = k;
        f->r2 = r_squared(xx, yy, m, a, k);
        rc = 0;
    }
    free(ly);
    free(xx);
    free(yy);
    return rc;
}

int rwy_analyze_slopes(const rwy_cells *c, rwy_slopes *out, char *err,
                       size_t errlen)
{
    *out = (rwy_slopes){ 0 };
    double *x = malloc((c->n ? c->n : 1) * sizeof *x);
    double *y = malloc((c->n ? c->n : 1) * sizeof *y);
    out->v = calloc(c->n ? c->n : 1, sizeof *out->v);
    if (!x || !y || !out->v) {
        free(x);
        free(y);
        rwy_slopes_free(out);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    /* cells of one (mode, P_A, band) are adjacent */
    for (size_t i = 0; i < c->n;) {
        const rwy_cell *h = &c->v[i];
        size_t j = i, m = 0;
        for (; j < c->n && c->v[j].mode == h->mode && c->v[j].pa == h->pa &&
               c->v[j].si_lo == h->si_lo;
             j++)
            if (c->v[j].hold.n > 0 && c->v[j].stable) {
                x[m] = c->v[j].dw_mean;
                y[m++] = c->v[j].hold.mean;
            }
        rwy_fit f;
        if (m >= RWY_FIT_MIN_POINTS && rwy_fit_exponential(x, y, m, &f) == 0)
            out->v[out->n++] = (rwy_slope){ .mode = h->mode, .pa = h->pa,
                                            .si_lo = h->si_lo, .si_hi = h->si_hi,
                                            .fit = f };
        i = j;
    }
    free(x);
    free(y);
    return 0;
}

void rwy_slopes_free(rwy_slopes *s)
{
    free(s->v);
    *s = (rwy_slopes){ 0 };
}

void rwy_analyze_validation(const rwy_cells *c, double *rms, double *max)
{
    double ss = 0, mx = 0;
    for (size_t i = 0; i < c->n; i++) {
        double d = c->v[i].thr.mean - c->v[i].theory;
        ss += d * d;
        mx = fmax(mx, fabs(d));
    }
    *rms = c->n ? sqrt(ss / (double)c->n) : NAN;
    *max = c->n ? mx : NAN;
}
