/* figdata.c: loading and gridding the data the figures draw. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/sweep_csv.h"
#include "../src/tables.h"
#include "figure.h"
#include "text.h"

void rwy_fig_opts_default(rwy_fig_opts *o)
{
    *o = (rwy_fig_opts){
        .seed = 1, .engine = RWY_ENGINE_EVENT, .at = 1800, .window = 90,
        .metric = RWY_METRIC_THROUGHPUT,
        .pa = { 1.0, 0.8, 0.6 }, .n_pa = 3,
        .bin = 2,
        .bands = { 0, 10, 20, 30, 40, 50, 56.25 }, .n_bands = 7,
        .smooth = 2, .font = 8.5, .mix = 0.3, .mix_tol = 0.05,
        .runway = { { 47.4502, -122.3088, 131 }, 180 },   /* KSEA, as atc's default */
    };
    rwy_params_default(&o->p);
}

const char *rwy_metric_name(rwy_metric m)
{
    return m == RWY_METRIC_IMMEDIATE ? "immediate"
         : m == RWY_METRIC_HOLDING   ? "holding"
                                     : "throughput";
}

const char *rwy_metric_label_of(rwy_metric m, const rwy_cells *c)
{
    if (m == RWY_METRIC_HOLDING && c->steady && !c->counts)
        return "Steady-state holding [s]";
    return rwy_metric_label(m, c->counts);
}

const char *rwy_metric_label(rwy_metric m, bool counts)
{
    return m == RWY_METRIC_IMMEDIATE ? "Immediate-turn fraction"
         : m == RWY_METRIC_HOLDING   ? (counts ? "Mean holding distance [km]"
                                               : "Mean holding time [s]")
                                     : "Throughput [aircraft/h]";
}

double rwy_cell_ci(const rwy_cell *c, rwy_metric m)
{
    return m == RWY_METRIC_IMMEDIATE ? c->imm.ci95
         : m == RWY_METRIC_HOLDING   ? c->hold.ci95
                                     : c->thr.ci95;
}

double rwy_cell_value(const rwy_cell *c, rwy_metric m, uint64_t *n)
{
    /* a growing queue's holding depends on the horizon: no steady value */
    if (m == RWY_METRIC_HOLDING && !c->stable) {
        *n = 0;
        return NAN;
    }
    const rwy_stat *s = m == RWY_METRIC_IMMEDIATE ? &c->imm
                      : m == RWY_METRIC_HOLDING   ? &c->hold
                                                  : &c->thr;
    *n = s->n;
    return s->mean;
}

/* The cells are ordered by mode, P_A, beta_SI, beta_DW: the two modes' cells
 * at pa pair up in order. */
bool rwy_cells_modes_alike(const rwy_cells *c, double pa, rwy_metric m)
{
    size_t v = 0, d = 0, pairs = 0;
    for (;;) {
        while (v < c->n && !(c->v[v].mode == RWY_MODE_VOICE && c->v[v].pa == pa))
            v++;
        while (d < c->n && !(c->v[d].mode == RWY_MODE_DATALINK && c->v[d].pa == pa))
            d++;
        if (v == c->n || d == c->n)
            return v == c->n && d == c->n && pairs > 0;
        const rwy_cell *x = &c->v[v++], *y = &c->v[d++];
        uint64_t a, b;
        double p = rwy_cell_value(x, m, &a), q = rwy_cell_value(y, m, &b);
        if (x->si_lo != y->si_lo || x->dw_lo != y->dw_lo || a != b ||
            !(p == q || (isnan(p) && isnan(q))))
            return false;
        pairs++;
    }
}

int rwy_fig_run(const rwy_params *p, rwy_engine_kind engine, uint64_t seed, double until,
                rwy_trace *tr, char *err, size_t errlen)
{
    *tr = (rwy_trace){ 0 };
    rwy_engine *e = rwy_engine_new(p, engine, seed, 0, err, errlen);
    if (!e)
        return RWY_EINPUT;
    int rc = rwy_engine_advance(e, until);
    size_t nsi = rwy_engine_count(e, RWY_SI), ndw = rwy_engine_count(e, RWY_DW);
    tr->v = malloc((nsi + ndw + 1) * sizeof *tr->v);
    if (rc == RWY_OK && !tr->v)
        rc = RWY_ENOMEM;
    if (rc != RWY_OK) {
        rwy_engine_free(e);
        rwy_trace_free(tr);
        return rwy_fail(err, errlen, rc, "%s", rwy_strerror(rc));
    }
    for (size_t i = 0; i < nsi; i++)
        tr->v[tr->n++] = *rwy_engine_aircraft(e, RWY_SI, i);
    for (size_t i = 0; i < ndw; i++)
        tr->v[tr->n++] = *rwy_engine_aircraft(e, RWY_DW, i);
    rwy_engine_free(e);
    return 0;
}

int rwy_fig_cells(const rwy_fig_opts *o, bool bands, rwy_cells *c, double *tsep,
                  bool *ideal, char *err, size_t errlen)
{
    *c = (rwy_cells){ 0 };
    *tsep = 64;
    *ideal = false;
    if (!o->input) {
        snprintf(err, errlen, "--input: this figure draws data; give a sweep CSV "
                 "or a table of rwycap analyze");
        return RWY_EINPUT;
    }
    rwy_table_kind kind;
    int rc = rwy_table_kind_of(o->input, &kind, err, errlen);
    if (rc != RWY_OK)
        return rc;
    if (kind == RWY_TABLE_SLOPES) {
        snprintf(err, errlen, "%s: a slope table has no cells; give the sweep or "
                 "its surfaces or curves table", o->input);
        return RWY_EINPUT;
    }
    if (kind == RWY_TABLE_THEORY) {
        snprintf(err, errlen, "%s: a table of rwycap theory, which only contours draws "
                 "(a map of the closed forms); give a sweep or a table of analyze",
                 o->input);
        return RWY_EINPUT;
    }
    if (kind == RWY_TABLE_CELLS) {
        if ((rc = rwy_cells_read(o->input, c, err, errlen)) != RWY_OK)
            return rc;
        /* with the pairs the axes run to the streams' ceiling (the
         * analysis's provenance says it; its bins where it does not) */
        if (c->pairs && !c->counts && c->top > 0)
            *tsep = 3600.0 / c->top;
        for (size_t i = 0; c->pairs && !c->counts && c->top == 0 && i < c->n; i++)
            *tsep = fmin(*tsep, 3600.0 / fmax(c->v[i].si_hi, c->v[i].dw_hi));
    } else {
        rwy_samples s = { .tsep = 64 };
        if ((rc = rwy_samples_read(&s, o->input, err, errlen)) != RWY_OK) {
            rwy_samples_free(&s);   /* what it grew before the bad row */
            return rc;
        }
        /* the axes run to the streams' ceiling: 3600 / T_sep, or with a
         * fleet 3600 / the least mean separation (pairs.h) */
        *tsep = s.top > 0 && s.top != 3600.0 / s.tsep ? 3600.0 / s.top : s.tsep;
        *ideal = s.ideal;
        double *edges = NULL, bin = s.counts && !o->bin_given ? 1 : o->bin;
        size_t ne = o->n_bands;
        rc = bands ? (edges = malloc(ne * sizeof *edges)) ? 0 : RWY_ENOMEM
                   : rwy_analyze_edges(&s, bin, &edges, &ne);
        if (rc != 0) {
            rwy_samples_free(&s);
            return rc == RWY_EINVAL
                       ? rwy_fail(err, errlen, rc, "--bin: %g gives more than %g bins", bin,
                                  RWY_ANALYZE_MAX_BINS)
                       : rwy_fail(err, errlen, rc, "out of memory");
        }
        if (bands)
            memcpy(edges, o->bands, ne * sizeof *edges);
        rc = rwy_analyze_cells(&s, edges, ne, bin, 1, c, err, errlen);
        free(edges);
        rwy_samples_free(&s);
        if (rc != RWY_OK)
            return rc;
    }
    if (c->n == 0) {
        snprintf(err, errlen, "%s: no data", o->input);
        rwy_cells_free(c);
        return RWY_EINPUT;
    }
    return 0;
}

void rwy_grid_free(rwy_grid *g)
{
    free(g->x);
    free(g->y);
    free(g->z);
    free(g->ci);
    *g = (rwy_grid){ 0 };
}

/* The value at the node (offsets 0) of the weighted least-squares plane
 * z = a + b dx + c dy through the kernel's cells: a local linear
 * regression, which unlike the kernel's weighted mean has no first-order
 * bias at the data's edge (where the weighted mean pulls a slope's
 * contours towards the interior).  Where the cells do not span a plane
 * (one row of them, say), their weighted mean. */
static double local_linear(double s0, double sx, double sy, double sxx, double sxy,
                           double syy, double vs, double vx, double vy, double wx, double wy)
{
    double mean = vs / s0;
    /* centred about the weighted mean offset: the 2 x 2 system of the
     * slopes, then the intercept */
    double mx = sx / s0, my = sy / s0;
    double cxx = sxx / s0 - mx * mx, cxy = sxy / s0 - mx * my, cyy = syy / s0 - my * my;
    double cxz = vx / s0 - mx * mean, cyz = vy / s0 - my * mean;
    double det = cxx * cyy - cxy * cxy;
    /* cells spread over a tenth of a bin squared each way, and not along
     * one line (correlation under 0.95): else the slopes are guesses */
    if (!(cxx >= 0.1 * wx * wx) || !(cyy >= 0.1 * wy * wy) || !(det >= 0.1 * cxx * cyy))
        return mean;
    double b = (cxz * cyy - cyz * cxy) / det, c = (cyz * cxx - cxz * cxy) / det;
    return mean - b * mx - c * my;
}

/* g's nodes (bin centres, nx by ny from x0, y0 in bins wdw by wsi) with
 * the bins' outer edges added, out to the cells' far edges dw_max, si_max:
 * the fills then reach the frame (bin centres stop half a bin short of
 * it).  Frees g on failure. */
static int grid_edges(rwy_grid *g, size_t nx, size_t ny, double x0, double y0, double wdw,
                      double wsi, double dw_max, double si_max, double smooth, char *err,
                      size_t errlen)
{
    size_t px = nx + 2, py = ny + 2;
    double *x2 = malloc(px * sizeof *x2), *y2 = malloc(py * sizeof *y2);
    double *z2 = malloc(px * py * sizeof *z2);
    if (!x2 || !y2 || !z2) {
        free(x2);
        free(y2);
        free(z2);
        rwy_grid_free(g);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    x2[0] = x0;
    /* to the cells' far edge, which a last narrower bin (to 1/T_sep) may
     * put beyond the whole bins' */
    x2[px - 1] = fmax(x0 + (double)nx * wdw, dw_max);
    for (size_t i = 0; i < nx; i++)
        x2[i + 1] = g->x[i];
    y2[0] = y0;
    y2[py - 1] = fmax(y0 + (double)ny * wsi, si_max);
    for (size_t j = 0; j < ny; j++)
        y2[j + 1] = g->y[j];
    double zlo = INFINITY, zhi = -INFINITY;
    for (size_t k = 0; k < nx * ny; k++)
        if (isfinite(g->z[k])) {
            zlo = fmin(zlo, g->z[k]);
            zhi = fmax(zhi, g->z[k]);
        }
    for (size_t j = 0; j < py; j++)
        for (size_t i = 0; i < px; i++) {
            size_t si = i == 0 ? 0 : i > nx ? nx - 1 : i - 1;
            size_t sj = j == 0 ? 0 : j > ny ? ny - 1 : j - 1;
            double z = g->z[sj * nx + si];
            /* a smoothed surface goes on with its slope the half bin to the
             * edge (within the values it has), so that contours cross the
             * frame as they run; cells as they are keep their value */
            if (smooth > 0 && isfinite(z)) {
                double dz = 0;
                if ((i == 0 || i == px - 1) && nx > 1) {
                    size_t in2 = i == 0 ? 1 : nx - 2;
                    double z2x = g->z[sj * nx + in2];
                    if (isfinite(z2x))
                        dz += 0.5 * (z - z2x);
                }
                if ((j == 0 || j == py - 1) && ny > 1) {
                    size_t jn2 = j == 0 ? 1 : ny - 2;
                    double z2y = g->z[jn2 * nx + si];
                    if (isfinite(z2y))
                        dz += 0.5 * (z - z2y);
                }
                z = fmin(zhi, fmax(zlo, z + dz));
            }
            z2[j * px + i] = z;
        }
    free(g->x);
    free(g->y);
    free(g->z);
    g->x = x2;
    g->y = y2;
    g->z = z2;
    g->f = (rwy_field){ px, py, g->x, g->y, g->z };
    return 0;
}

int rwy_fig_grid(const rwy_cells *c, rwy_mode mode, double pa, rwy_metric m,
                 double smooth, rwy_grid *g, char *err, size_t errlen)
{
    *g = (rwy_grid){ 0 };
    /* the extent of all the cells, so that every panel's grid has the same
     * nodes (and a difference of two is taken node by node) */
    double wsi = 0, wdw = 0, si_max = 0, dw_max = 0;
    for (size_t i = 0; i < c->n; i++) {
        const rwy_cell *x = &c->v[i];
        si_max = fmax(si_max, x->si_hi);
        dw_max = fmax(dw_max, x->dw_hi);
        if (x->mode != mode || x->pa != pa)
            continue;
        wsi = x->si_hi - x->si_lo;
        wdw = x->dw_hi - x->dw_lo;
    }
    if (!(wsi > 0) || !(wdw > 0))
        return 0;   /* nothing for this panel */
    /* rate bins start at 0, count bins half a bin below (centred on counts) */
    double x0 = c->counts ? -wdw / 2 : 0, y0 = c->counts ? -wsi / 2 : 0;
    double fx = round((dw_max - x0) / wdw), fy = round((si_max - y0) / wsi);
    if (!(fx >= 1 && fy >= 1 && fx <= RWY_FIG_MAX_BINS && fy <= RWY_FIG_MAX_BINS))
        return rwy_fail(err, errlen, RWY_EINPUT, "cells %g wide reaching %g make "
                        "%.3g x %.3g bins; a figure takes at most %d a side", wdw, dw_max,
                        fx, fy, RWY_FIG_MAX_BINS);
    size_t nx = (size_t)fx, ny = (size_t)fy;
    /* a kernel far narrower than a bin smooths nothing (and its weights
     * would underflow) */
    if (smooth < 1e-3 * fmin(wdw, wsi))
        smooth = 0;
    g->x = malloc(nx * sizeof *g->x);
    g->y = malloc(ny * sizeof *g->y);
    g->z = malloc(nx * ny * sizeof *g->z);
    g->ci = malloc(nx * ny * sizeof *g->ci);
    double *sum = calloc(nx * ny, sizeof *sum), *cnt = calloc(nx * ny, sizeof *cnt);
    /* where each cell's samples lie on average: the kernel regresses on
     * those, not on bin centres (sampling need not be uniform in a bin) */
    double *pos = calloc(2 * nx * ny, sizeof *pos);
    if (!g->x || !g->y || !g->z || !g->ci || !sum || !cnt || !pos) {
        free(pos);
        free(sum);
        free(cnt);
        rwy_grid_free(g);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    g->bx = nx;
    g->by = ny;
    g->bx0 = x0;
    g->by0 = y0;
    g->bw = wdw;
    g->bh = wsi;
    for (size_t k = 0; k < nx * ny; k++)
        g->ci[k] = NAN;
    for (size_t i = 0; i < nx; i++)
        g->x[i] = x0 + (i + 0.5) * wdw;
    for (size_t j = 0; j < ny; j++)
        g->y[j] = y0 + (j + 0.5) * wsi;
    for (size_t i = 0; i < c->n; i++) {
        const rwy_cell *x = &c->v[i];
        if (x->mode != mode || x->pa != pa)
            continue;
        uint64_t n;
        double v = rwy_cell_value(x, m, &n);
        if (n == 0 || !isfinite(v))
            continue;
        long a = lround((x->dw_lo - x0) / wdw), b = lround((x->si_lo - y0) / wsi);
        if (a < 0 || b < 0 || (size_t)a >= nx || (size_t)b >= ny)
            continue;
        sum[(size_t)b * nx + (size_t)a] = v * (double)n;
        double mx = isfinite(x->dw_mean) ? x->dw_mean : 0.5 * (x->dw_lo + x->dw_hi);
        double my = isfinite(x->si_mean) ? x->si_mean : 0.5 * (x->si_lo + x->si_hi);
        pos[2 * ((size_t)b * nx + (size_t)a)] = mx;
        pos[2 * ((size_t)b * nx + (size_t)a) + 1] = my;
        cnt[(size_t)b * nx + (size_t)a] = (double)n;
        /* one sample: a half-width that is not known counts as too wide */
        double ci = rwy_cell_ci(x, m);
        g->ci[(size_t)b * nx + (size_t)a] = isfinite(ci) ? ci : INFINITY;
    }
    /* Nadaraya-Watson over the cells: weights are the samples behind each
     * cell times a Gaussian of its distance, so sparse cells count little.
     * A node without data of its own is filled when data lie within about
     * the kernel's width (half a sample's weight); farther out it stays
     * empty: holes inside the data are bridged, nothing is extrapolated. */
    long rx = smooth > 0 ? (long)fmin(ceil(3 * smooth / wdw), (double)nx) : 0;
    long ry = smooth > 0 ? (long)fmin(ceil(3 * smooth / wsi), (double)ny) : 0;
    if ((double)nx * (double)ny * (double)(2 * rx + 1) * (double)(2 * ry + 1) >
        RWY_FIG_MAX_KERNEL) {
        free(pos);
        free(sum);
        free(cnt);
        rwy_grid_free(g);
        return rwy_fail(err, errlen, RWY_EINVAL, "--smooth: %g is too wide for %zu x %zu "
                        "bins of %g x %g; a smaller kernel", smooth, nx, ny, wdw, wsi);
    }
    for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++) {
            size_t k = j * nx + i;
            if (smooth <= 0) {
                g->z[k] = cnt[k] > 0 ? sum[k] / cnt[k] : NAN;
                g->cells += cnt[k] > 0;
                continue;
            }
            /* weighted sums of a plane's normal equations about the node */
            double s0 = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, vs = 0, vx = 0, vy = 0;
            double zmin = INFINITY, zmax = -INFINITY;
            for (long b = (long)j - ry; b <= (long)j + ry; b++)
                for (long a = (long)i - rx; a <= (long)i + rx; a++) {
                    if (a < 0 || b < 0 || (size_t)a >= nx || (size_t)b >= ny)
                        continue;
                    size_t q = (size_t)b * nx + (size_t)a;
                    if (cnt[q] == 0)
                        continue;
                    double dx = pos[2 * q] - g->x[i], dy = pos[2 * q + 1] - g->y[j];
                    double w = exp(-(dx * dx + dy * dy) / (2 * smooth * smooth)) * cnt[q];
                    double zq = sum[q] / cnt[q];
                    s0 += w;
                    sx += w * dx;
                    sy += w * dy;
                    sxx += w * dx * dx;
                    sxy += w * dx * dy;
                    syy += w * dy * dy;
                    vs += w * zq;
                    vx += w * dx * zq;
                    vy += w * dy * zq;
                    zmin = fmin(zmin, zq);
                    zmax = fmax(zmax, zq);
                }
            bool keep = cnt[k] > 0 || s0 >= 0.5;
            /* a plane through steep, sparse cells (at saturation) can
             * overshoot them: no value beyond those it is made of (a
             * holding time below 0, say) */
            g->z[k] = keep ? fmin(zmax, fmax(zmin, local_linear(s0, sx, sy, sxx, sxy, syy, vs,
                                                                 vx, vy, wdw, wsi)))
                           : NAN;
            g->cells += keep;
        }
    free(pos);
    free(sum);
    free(cnt);
    return grid_edges(g, nx, ny, x0, y0, wdw, wsi, dw_max, si_max, smooth, err, errlen);
}

size_t rwy_fig_levels(const rwy_fig_opts *o, double lo, double hi, double *lv,
                      size_t max)
{
    double first, last, step;
    if (o->levels_given) {
        first = o->levels[0];
        last = o->levels[1];
        step = o->levels[2];
    } else {
        double t[64];
        rwy_nice_ticks(lo, hi, 12, t, 64, &step);
        /* whole steps around the data, so every value has a band */
        first = floor(lo / step + 1e-9) * step;
        last = ceil(hi / step - 1e-9) * step;
        if (last <= first)
            last = first + step;
    }
    size_t n = 0;
    for (double v = first; v <= last + step * 1e-9 && n < max;
         v = first + (double)n * step)
        lv[n++] = fabs(v) < step * 1e-9 ? 0 : v;
    return n;
}

int rwy_grid_transpose(rwy_grid *g, char *err, size_t errlen)
{
    size_t nx = g->f.nx, ny = g->f.ny;
    if (!g->z)
        return 0;
    double *z = malloc(nx * ny * sizeof *z);
    double *ci = g->ci ? malloc(g->bx * g->by * sizeof *ci + 1) : NULL;
    if (!z || (g->ci && !ci)) {
        free(z);
        free(ci);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++)
            z[i * ny + j] = g->z[j * nx + i];
    for (size_t j = 0; ci && j < g->by; j++)
        for (size_t i = 0; i < g->bx; i++)
            ci[i * g->by + j] = g->ci[j * g->bx + i];
    free(g->z);
    g->z = z;
    free(g->ci);
    g->ci = ci;
    size_t tb = g->bx;
    g->bx = g->by;
    g->by = tb;
    double t0 = g->bx0, tw = g->bw;
    g->bx0 = g->by0;
    g->by0 = t0;
    g->bw = g->bh;
    g->bh = tw;
    double *t = g->x;
    g->x = g->y;
    g->y = t;
    g->f = (rwy_field){ ny, nx, g->x, g->y, g->z };
    return 0;
}

int rwy_grid_hatch(cairo_t *cr, const rwy_axes *a, const rwy_grid *g, double limit)
{
    size_t nb = g->bx * g->by;
    if (!g->ci || nb == 0)
        return 0;
    bool *mask = calloc(nb, sizeof *mask);
    if (!mask)
        return RWY_ENOMEM;
    bool any = false;
    for (size_t k = 0; k < nb; k++)
        any |= mask[k] = !isnan(g->ci[k]) && g->ci[k] > limit;
    if (any)
        rwy_hatch_cells(cr, a, mask, g->bx, g->by, g->bx0, g->by0, g->bw, g->bh);
    free(mask);
    return 0;
}

void rwy_hatch_key_text(double share, double limit, const char *unit, char *buf, size_t n)
{
    char v[32];
    snprintf(v, sizeof v, "%.3g", limit);
    snprintf(buf, n, "Hatched: bins whose mean's 95%% confidence half-width exceeds %g%% of "
             "the colour scale (%s%s%s), or that hold one sample", share * 100, v,
             unit[0] ? " " : "", unit);
}

/* The swatch's side [pt]. */
static double hatch_swatch(double font)
{
    return font * 1.3;
}

double rwy_hatch_key_height(cairo_t *cr, const char *text, double w, double font)
{
    double tw, th, sw = hatch_swatch(font);
    rwy_text_fit_extent(cr, text, font, font * 0.8, w - sw - font * 0.5, &tw, &th);
    return fmax(th, sw);
}

void rwy_hatch_key(cairo_t *cr, const char *text, double x, double y, double w, double font)
{
    double sw = hatch_swatch(font), h = rwy_hatch_key_height(cr, text, w, font);
    rwy_axes box = { x, y + (h - sw) / 2, sw, sw, 0, 1, 0, 1 };
    bool on = true;
    cairo_save(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_rectangle(cr, box.x, box.y, sw, sw);
    cairo_fill(cr);
    rwy_hatch_cells(cr, &box, &on, 1, 1, 0, 0, 1, 1);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(cr, 0.5);
    cairo_rectangle(cr, box.x, box.y, sw, sw);
    cairo_stroke(cr);
    cairo_restore(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    rwy_text_fit(cr, RWY_TEXT_ANNOTATION, text, font, font * 0.8, x + sw + font * 0.5,
                 y + h / 2, 0, 0.5, w - sw - font * 0.5);
}

int rwy_fig_trace(const rwy_fig_opts *o, rwy_trace *tr, char *err, size_t errlen)
{
    int rc = rwy_trace_read(o->trace, tr, err, errlen);
    if (rc == 0 && tr->own_wake && memcmp(&o->p.wake, &rwy_wake_paper, sizeof o->p.wake) != 0 &&
        memcmp(&o->p.wake, &tr->wake, sizeof o->p.wake) != 0) {
        rwy_trace_free(tr);
        return rwy_fail(err, errlen, RWY_EINPUT, "--wake: %s has a table of its own (its '# "
                        "wake:' line), which its rows' classes name; leave --wake out",
                        o->trace);
    }
    /* its pair rule is the run's: an option that says otherwise would be
     * silently overruled */
    static const char *const keys[] = { "vref", "mrs", "vapp", "approach-path", "headwind",
                                        "separation" };
    for (size_t i = 0; rc == 0 && i < sizeof keys / sizeof keys[0]; i++) {
        int k = rwy_param_key_find(keys[i]);
        char a[RWY_KEY_TEXT], b[RWY_KEY_TEXT];
        rwy_param_key_format(&o->p, k, a, sizeof a);
        rwy_param_key_format(&tr->pairs, k, b, sizeof b);
        if (!rwy_param_key_is_default(&o->p, k) && strcmp(a, b) != 0) {
            rwy_trace_free(tr);
            return rwy_fail(err, errlen, RWY_EINPUT, "--%s: %s records the run's pair rule "
                            "(%s=%s; its '# pairs:' line, or none for the defaults); leave "
                            "--%s out", keys[i], o->trace, keys[i], b, keys[i]);
        }
    }
    return rc;
}

rwy_params rwy_fig_trace_params(const rwy_fig_opts *o, const rwy_trace *tr)
{
    if (!o->trace)
        return o->p;
    rwy_params p = tr->pairs;
    p.wake = tr->wake;
    return p;
}
