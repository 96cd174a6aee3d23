/* theory.c: closed forms of the appendix. */
#include "theory.h"

#include "pairs.h"
#include "params.h"

#include <gsl/gsl_integration.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_randist.h>
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double rwy_theory_beta_max(double beta_si, double tsep)
{
    double b = beta_si / 3600.0;
    if (!(b > 0) || !(b * tsep < 1))
        return NAN;
    /* -expm1 keeps precision when the gaps are long (sparse traffic). */
    return beta_si / -expm1(-tsep / (1.0 / b - tsep));
}

double rwy_theory_throughput(double beta_si, double beta_dw, double tsep)
{
    return fmin(rwy_theory_beta_max(beta_si, tsep), beta_si + beta_dw);
}

double rwy_theory_immediate_sparse(double lambda_si, double tsep)
{
    double lt = lambda_si / 3600.0 * tsep;
    return exp(-lt) / (1 + lt);
}

double rwy_theory_beta_max_lambda(double lambda_si, double tsep)
{
    if (!(lambda_si > 0) || !(tsep > 0))
        return NAN;
    /* 1/beta - T_sep is the mean gap 1/Lambda itself: no cancellation */
    double gap = 3600.0 / lambda_si;
    return rwy_beta_from_lambda(lambda_si, tsep) / -expm1(-tsep / gap);
}

double rwy_theory_throughput_lambda(double lambda_si, double lambda_dw, double tsep)
{
    return fmin(rwy_theory_beta_max_lambda(lambda_si, tsep),
                rwy_beta_from_lambda(lambda_si, tsep) + rwy_beta_from_lambda(lambda_dw, tsep));
}

double rwy_theory_si_saturated(const rwy_params *p)
{
    return 3600.0 / (rwy_params_sep_mean(p) + 3600.0 / p->lambda_si);
}

/* ---- beta_max with a mixed fleet and runway occupancy ---------------------- */

/* The appendix's argument with the pairs' separations (doc/model.md,
 * "A mixed fleet..."): a saturated downwind queue fills each straight-in
 * gap greedily, first come first served.  Behind an inserted aircraft p and
 * before the straight-in trailer N, inserting d raises the gap the sequence
 * needs by delta = sep(p, d) + sep(d, N) - sep(p, N) >= 0 (the table keeps
 * the triangle inequality), so by the exponential's memorylessness d fits
 * with probability exp(-Lambda delta) given that p did.  The aircraft that
 * does not fit heads the queue at the next gap, keeping its class and
 * occupancy; the straight-in leader's occupancy is fresh.  The gaps form a
 * Markov chain on (leader class, head class, head occupancy node); the
 * throughput is its reward rate (one straight-in aircraft plus the merges)
 * over the gap's mean length.  Occupancy is integrated by Gauss-Legendre
 * nodes on the pieces between the separations, where the integrand is
 * smooth. */

#define BM_GL 6           /* nodes per sub-piece, at most */
#define BM_MAXQ 72        /* nodes of one class, at most */
/* The nodes of all classes with occupancy, at most: the outer chain has
 * (straight-in classes) x (their sum) states, and its reduction is cubic
 * in them (six classes at 72 nodes each: 2592 states, seconds; at this
 * budget 1296, about 0.3 s), each class getting at least BM_MINQ */
#define BM_QTOTAL 216
#define BM_MINQ 36
_Static_assert((RWY_NCLASS + 1) * 3 <= BM_MINQ, "a 3-node sub-piece for every piece");

typedef struct bm {
    double mu[RWY_NCLASS][RWY_NCLASS];
    double fsi[RWY_NCLASS], fdw[RWY_NCLASS];
    /* each class's occupancy nodes and weights (sum 1) */
    double r[RWY_NCLASS][BM_MAXQ], w[RWY_NCLASS][BM_MAXQ];
    int q[RWY_NCLASS];
    double lam;                    /* Lambda_SI [1/s] */
} bm;

static double bm_sep(const bm *b, int a, double ra, int c)
{
    return fmax(b->mu[a][c], ra);
}

static int cmp_double(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

/* Class c's occupancy nodes: one at 0 without occupancy; else
 * Gauss-Legendre on each piece of its truncated normal's support between
 * the separations, at most qmax nodes. */
static int bm_nodes(bm *b, int c, double m, double sd, const bool used[RWY_NCLASS], int qmax)
{
    double *r = b->r[c], *wt = b->w[c];
    double lo = fmax(0, m - 4 * sd), hi = m + 4 * sd;
    /* a support too narrow for a double to span is the point it rounds to
     * (the engine's law is that constant too) */
    if (!(m > 0) || !(sd > 0) || !(lo < hi)) {
        b->q[c] = 1;
        r[0] = m > 0 ? m : 0;
        wt[0] = 1;
        return 0;
    }
    /* its occupancy r enters only as max(mu(c, j), r) behind it: the
     * integrand bends at those of the trailers that land, at most
     * RWY_NCLASS of them */
    double cut[RWY_NCLASS + 2];
    int nc = 0;
    cut[nc++] = lo;
    for (int j = 0; j < RWY_NCLASS; j++)
        if (used[j] && b->mu[c][j] > lo && b->mu[c][j] < hi)
            cut[nc++] = b->mu[c][j];
    cut[nc++] = hi;
    qsort(cut, (size_t)nc, sizeof cut[0], cmp_double);
    /* the rule's order: BM_GL, or fewer where the pieces would not fit
     * qmax with one sub-piece each (qmax >= BM_MINQ keeps it at 3 or more) */
    size_t gl = BM_GL;
    while (gl > 2 && (size_t)(nc - 1) * gl > (size_t)qmax)
        gl--;
    gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(gl);
    if (!t)
        return -1;
    /* Above a separation c the weight is exp(-Lambda r) times the normal's
     * density, which falls at the scale 1/Lambda from c: sub-pieces start
     * that wide and double, none wider than the density's own scale (all
     * twice as wide while there would be too many nodes). */
    double w0 = fmin(1 / b->lam, sd), cap = 2 * sd, sum = 0;
    for (;;) {
        int np = 0;
        for (int k = 0; k + 1 < nc; k++)
            for (double x0 = cut[k], w = w0; x0 < cut[k + 1]; w = fmin(2 * w, cap), np++)
                x0 = cut[k + 1] - (x0 + w) < 0.25 * w ? cut[k + 1] : x0 + w;
        if ((size_t)np * gl <= (size_t)qmax)
            break;
        w0 *= 2;
        cap *= 2;
        if (!isfinite(w0)) {   /* cannot happen: a sub-piece a piece fits */
            gsl_integration_glfixed_table_free(t);
            return -1;
        }
    }
    int q = 0;
    for (int k = 0; k + 1 < nc; k++)
        for (double x0 = cut[k], w = w0; x0 < cut[k + 1]; w = fmin(2 * w, cap)) {
            double x1 = cut[k + 1] - (x0 + w) < 0.25 * w ? cut[k + 1] : x0 + w;
            for (size_t i = 0; i < gl; i++) {
                double x, g;
                gsl_integration_glfixed_point(x0, x1, i, &x, &g, t);
                r[q] = x;
                wt[q] = g * gsl_ran_gaussian_pdf(x - m, sd);
                sum += wt[q++];
            }
            x0 = x1;
        }
    gsl_integration_glfixed_table_free(t);
    b->q[c] = q;
    for (int i = 0; i < q; i++)
        wt[i] /= sum;
    return sum > 0 ? 0 : -1;
}

/* The stationary law x of the row-stochastic n x n matrix p (destroyed)
 * by Grassmann, Taksar and Heyman's state reduction: no subtraction, so a
 * head that seldom fits (dense straight-in traffic, a nearly decomposable
 * chain) keeps its precision where solving with P - I would not. */
static void bm_stationary(double *p, size_t n, double *x)
{
    for (size_t k = n - 1; k > 0; k--) {
        double s = 0;
        for (size_t j = 0; j < k; j++)
            s += p[k * n + j];
        /* a state that cannot be left: beyond double precision, the
         * rarest fit; any law on its class is as good */
        s = fmax(s, DBL_MIN);
        for (size_t i = 0; i < k; i++)
            p[i * n + k] /= s;
        for (size_t i = 0; i < k; i++) {
            double pik = p[i * n + k];
            if (pik == 0)
                continue;
            for (size_t j = 0; j < k; j++)
                p[i * n + j] += pik * p[k * n + j];
        }
    }
    double tot = x[0] = 1;
    for (size_t k = 1; k < n; k++) {
        double v = 0;
        for (size_t i = 0; i < k; i++)
            v += x[i] * p[i * n + k];
        tot += x[k] = v;
    }
    for (size_t k = 0; k < n; k++)
        x[k] /= tot;
}

/* (I - M)^-1 applied to the columns of B, in place; 0 or -1. */
static int bm_solve(gsl_matrix *im, gsl_matrix *rhs)
{
    gsl_permutation *perm = gsl_permutation_alloc(im->size1);
    if (!perm)
        return -1;
    int sign, rc = gsl_linalg_LU_decomp(im, perm, &sign);
    for (size_t j = 0; rc == 0 && j < rhs->size2; j++) {
        gsl_vector_view col = gsl_matrix_column(rhs, j);
        rc = gsl_linalg_LU_svx(im, perm, &col.vector);
    }
    gsl_permutation_free(perm);
    return rc == 0 ? 0 : -1;
}

/* The model's fleets, separations and occupancy nodes; 0, or -1 where the
 * pair argument does not apply (see theory.h). */
static int bm_init(bm *b, const rwy_params *p)
{
    if (!(p->lambda_si > 0) || !isfinite(p->lambda_si))
        return -1;
    *b = (bm){ .lam = p->lambda_si / 3600.0 };
    rwy_pairs q;
    if (rwy_pairs_init(&q, p) != 0)
        return -1;
    memcpy(b->mu, q.mu, sizeof b->mu);
    memcpy(b->fsi, q.share[0], sizeof b->fsi);
    memcpy(b->fdw, q.share[1], sizeof b->fdw);
    /* the memoryless argument needs the triangle inequality among the
     * classes that land (occupancy keeps it: max(mu, r) is subadditive
     * along a sequence) */
    for (int x = 0; x < q.n; x++)
        for (int y = 0; y < q.n; y++)
            for (int z = 0; z < q.n; z++)
                if (rwy_pairs_used(&q, x) && rwy_pairs_used(&q, y) && rwy_pairs_used(&q, z) &&
                    b->mu[x][y] + b->mu[y][z] < b->mu[x][z] - 1e-9)
                    return -1;
    bool used[RWY_NCLASS];
    int with = 0;
    for (int c = 0; c < RWY_NCLASS; c++) {
        used[c] = rwy_pairs_used(&q, c);
        with += used[c] && q.rot_mean[c] > 0 && q.rot_sd[c] > 0;
    }
    int qmax = with ? BM_QTOTAL / with : BM_MAXQ;
    qmax = qmax > BM_MAXQ ? BM_MAXQ : qmax < BM_MINQ ? BM_MINQ : qmax;
    for (int c = 0; c < RWY_NCLASS; c++)
        if (bm_nodes(b, c, used[c] ? q.rot_mean[c] : 0, used[c] ? q.rot_sd[c] : 0, used, qmax) !=
            0)
            return -1;
    return 0;
}

bool rwy_theory_pairs_ok(const rwy_params *p, char *why, size_t n)
{
    rwy_pairs q;
    if (rwy_pairs_init(&q, p) != 0) {
        snprintf(why, n, "the pairs are not defined");
        return false;
    }
    for (int x = 0; x < q.n; x++)
        for (int y = 0; y < q.n; y++)
            for (int z = 0; z < q.n; z++)
                if (rwy_pairs_used(&q, x) && rwy_pairs_used(&q, y) && rwy_pairs_used(&q, z) &&
                    q.mu[x][y] + q.mu[y][z] < q.mu[x][z] - 1e-9) {
                    const char *a = p->wake.names[x], *b = p->wake.names[y], *c = p->wake.names[z];
                    snprintf(why, n, "T(%s, %s) %.1f s > T(%s, %s) + T(%s, %s) %.1f s", a, c,
                             q.mu[x][z], a, b, b, c, q.mu[x][y] + q.mu[y][z]);
                    return false;
                }
    return true;
}

static bool bm_plain(const rwy_params *p)
{
    return !rwy_params_pairs(p);
}

double rwy_theory_immediate_sparse_params(const rwy_params *p)
{
    if (bm_plain(p))
        return rwy_theory_immediate_sparse(p->lambda_si, rwy_params_tsep_eff(p));
    bm b;
    if (bm_init(&b, p) != 0)
        return NAN;
    /* a downwind aircraft c at a uniform time in the gap behind L finds it
     * open over (X - delta)+, delta = sep(L, c) + sep(c, N) - sep(L, N):
     * E = exp(-Lambda delta) / Lambda; over the gap's mean length */
    double open = 0, len = 0;
    for (int l = 0; l < RWY_NCLASS; l++)
        for (int n = 0; n < RWY_NCLASS; n++) {
            double pln = b.fsi[l] * b.fsi[n];
            if (!(pln > 0))
                continue;
            for (int ql = 0; ql < b.q[l]; ql++) {
                double rl = b.r[l][ql], wl = pln * b.w[l][ql];
                len += wl * (bm_sep(&b, l, rl, n) + 1 / b.lam);
                for (int c = 0; c < RWY_NCLASS; c++)
                    for (int qc = 0; b.fdw[c] > 0 && qc < b.q[c]; qc++) {
                        double delta = bm_sep(&b, l, rl, c) + bm_sep(&b, c, b.r[c][qc], n) -
                                       bm_sep(&b, l, rl, n);
                        open += wl * b.fdw[c] * b.w[c][qc] * exp(-b.lam * fmax(delta, 0)) / b.lam;
                    }
            }
        }
    return open / len;
}

double rwy_theory_beta_max_params(const rwy_params *p)
{
    if (bm_plain(p))
        return rwy_theory_beta_max_lambda(p->lambda_si, rwy_params_tsep_eff(p));
    bm b;
    if (bm_init(&b, p) != 0)
        return NAN;
    /* inner states (class d, node q) over the downwind classes present */
    int sc[RWY_NCLASS * BM_MAXQ], k = 0;
    double sr[RWY_NCLASS * BM_MAXQ], sw[RWY_NCLASS * BM_MAXQ];
    for (int c = 0; c < RWY_NCLASS; c++)
        for (int q = 0; b.fdw[c] > 0 && q < b.q[c]; q++, k++) {
            sc[k] = c;
            sr[k] = b.r[c][q];
            sw[k] = b.w[c][q];
        }
    /* per straight-in trailer N: u = (I-M)^-1 M 1 (merges after p) and
     * G = (I-M)^-1 F (who heads the queue next) */
    double *u = calloc((size_t)RWY_NCLASS * (size_t)k, sizeof *u);
    double *g = calloc((size_t)RWY_NCLASS * (size_t)k * (size_t)k, sizeof *g);
    gsl_matrix *im = gsl_matrix_alloc((size_t)k, (size_t)k);
    gsl_matrix *rhs = gsl_matrix_alloc((size_t)k, (size_t)k + 1);
    double result = NAN;
    if (!u || !g || !im || !rhs)
        goto out;
    for (int n = 0; n < RWY_NCLASS; n++) {
        if (!(b.fsi[n] > 0))
            continue;
        gsl_matrix_set_identity(im);
        gsl_matrix_set_zero(rhs);
        for (int i = 0; i < k; i++) {
            int pc = sc[i];
            double pr = sr[i];
            double msum = 0;
            for (int j = 0; j < k; j++) {
                int dc = sc[j];
                double dr = sr[j];
                double delta = bm_sep(&b, pc, pr, dc) + bm_sep(&b, dc, dr, n) -
                               bm_sep(&b, pc, pr, n);
                double fit = exp(-b.lam * fmax(delta, 0));
                double pj = b.fdw[dc] * sw[j];
                gsl_matrix_set(im, (size_t)i, (size_t)j, -pj * fit + (i == j));
                gsl_matrix_set(rhs, (size_t)i, (size_t)j, pj * (1 - fit));
                msum += pj * fit;
            }
            gsl_matrix_set(rhs, (size_t)i, (size_t)k, msum);
        }
        if (bm_solve(im, rhs) != 0)
            goto out;
        for (int i = 0; i < k; i++) {
            u[n * k + i] = gsl_matrix_get(rhs, (size_t)i, (size_t)k);
            for (int j = 0; j < k; j++)
                g[((size_t)n * (size_t)k + (size_t)i) * (size_t)k + (size_t)j] =
                    gsl_matrix_get(rhs, (size_t)i, (size_t)j);
        }
    }
    /* the outer chain on (leader class L, head state h) */
    int sl[RWY_NCLASS], nl = 0;
    for (int c = 0; c < RWY_NCLASS; c++)
        if (b.fsi[c] > 0)
            sl[nl++] = c;
    size_t ns = (size_t)nl * (size_t)k;
    double *pi = calloc((size_t)RWY_NCLASS * (size_t)k, sizeof *pi);
    double *abar = calloc((size_t)RWY_NCLASS * RWY_NCLASS * (size_t)k, sizeof *abar);
    double *pm = calloc(ns * ns, sizeof *pm), *x = calloc(ns, sizeof *x);
    if (!pi || !abar || !pm || !x) {
        free(pi), free(abar), free(pm), free(x);
        goto out;
    }
    /* abar[L][N][h]: the head fits behind L (occupancy averaged), before N */
    for (int l = 0; l < RWY_NCLASS; l++)
        for (int n = 0; n < RWY_NCLASS; n++)
            for (int h = 0; h < k; h++) {
                int hc = sc[h];
                double hr = sr[h], s = 0;
                for (int ql = 0; ql < b.q[l]; ql++) {
                    double rl = b.r[l][ql];
                    double delta = bm_sep(&b, l, rl, hc) + bm_sep(&b, hc, hr, n) -
                                   bm_sep(&b, l, rl, n);
                    s += b.w[l][ql] * exp(-b.lam * fmax(delta, 0));
                }
                abar[(l * RWY_NCLASS + n) * k + h] = s;
            }
    for (int il = 0; il < nl; il++)
        for (int h = 0; h < k; h++) {
            double *row = pm + (size_t)(il * k + h) * ns;
            for (int in = 0; in < nl; in++) {
                int l = sl[il], n = sl[in];
                double a = abar[(l * RWY_NCLASS + n) * k + h], pn = b.fsi[n];
                const double *gr = g + ((size_t)n * (size_t)k + (size_t)h) * (size_t)k;
                row[in * k + h] += pn * (1 - a);
                for (int j = 0; j < k; j++)
                    row[in * k + j] += pn * a * gr[j];
            }
        }
    bm_stationary(pm, ns, x);
    for (int il = 0; il < nl; il++)
        for (int h = 0; h < k; h++)
            pi[sl[il] * k + h] = x[(size_t)(il * k + h)];
    free(pm), free(x);
    double reward = 0, len = 0;
    for (int l = 0; l < RWY_NCLASS; l++)
        for (int h = 0; h < k; h++) {
            double ph = pi[l * k + h];
            if (ph == 0)
                continue;
            for (int n = 0; n < RWY_NCLASS; n++) {
                if (!(b.fsi[n] > 0))
                    continue;
                double pn = ph * b.fsi[n], gap = 1 / b.lam;
                for (int ql = 0; ql < b.q[l]; ql++)
                    gap += b.w[l][ql] * bm_sep(&b, l, b.r[l][ql], n);
                reward += pn * (1 + abar[(l * RWY_NCLASS + n) * k + h] * (1 + u[n * k + h]));
                len += pn * gap;
            }
        }
    result = 3600.0 * reward / len;
    free(pi), free(abar);
out:
    free(u), free(g);
    gsl_matrix_free(im);
    gsl_matrix_free(rhs);
    return result;
}

double rwy_theory_demand_params(const rwy_params *p)
{
    return 3600.0 / (rwy_params_sep_mean_stream(p, false) + 3600.0 / p->lambda_si) +
           3600.0 / (rwy_params_sep_mean_stream(p, true) + 3600.0 / p->lambda_dw);
}

double rwy_theory_throughput_params(const rwy_params *p)
{
    if (bm_plain(p))
        return rwy_theory_throughput_lambda(p->lambda_si, p->lambda_dw, rwy_params_tsep_eff(p));
    /* undefined where beta_max is (fmin would take the demand) */
    double bmax = rwy_theory_beta_max_params(p);
    return isnan(bmax) ? NAN : fmin(bmax, rwy_theory_demand_params(p));
}

/* ---- the tabulated curve ------------------------------------------------------- */

#define CURVE_NODES 97
#define CURVE_LOW 12      /* log-spaced below the first, down to top / 1e4 */

int rwy_theory_curve_init(rwy_theory_curve *c, const rwy_params *p)
{
    *c = (rwy_theory_curve){ .p = *p, .plain = bm_plain(p) };
    if (c->plain)
        return RWY_OK;
    c->top_si = rwy_params_beta_top(p, false);
    double top = rwy_params_beta_top(p, false);
    c->n = CURVE_LOW + CURVE_NODES;
    c->beta = malloc(c->n * sizeof *c->beta);
    c->bmax = malloc(c->n * sizeof *c->bmax);
    if (!c->beta || !c->bmax) {
        rwy_theory_curve_free(c);
        return RWY_ENOMEM;
    }
    /* nodes denser toward 1/T_sep, where Lambda grows without bound, and
     * toward 0 on a log scale (a sweep's sparse cells, each exact beyond
     * the nodes, took a figure minutes with six classes of occupancy) */
    double first = top * (1 - (double)CURVE_NODES * CURVE_NODES /
                                  ((double)(CURVE_NODES + 1) * (CURVE_NODES + 1)));
    for (size_t i = 0; i < c->n; i++) {
        if (i < CURVE_LOW) {
            c->beta[i] = first * pow(1e-4 * top / first, (double)(CURVE_LOW - i) / CURVE_LOW);
        } else {
            double u = (double)(i - CURVE_LOW + 1) / (double)(CURVE_NODES + 1);
            c->beta[i] = top * (1 - (1 - u) * (1 - u));
        }
        rwy_params q = *p;
        q.lambda_si = rwy_params_lambda(p, false, c->beta[i]);
        c->bmax[i] = rwy_theory_beta_max_params(&q);
        if (!isfinite(c->bmax[i])) {
            rwy_theory_curve_free(c);
            return RWY_EINVAL;
        }
    }
    gsl_interp *it = gsl_interp_alloc(gsl_interp_steffen, c->n);
    gsl_interp_accel *acc = gsl_interp_accel_alloc();
    c->interp = it;
    c->accel = acc;
    if (!it || !acc || gsl_interp_init(it, c->beta, c->bmax, c->n) != 0) {
        rwy_theory_curve_free(c);
        return RWY_ENOMEM;
    }
    return RWY_OK;
}

double rwy_theory_curve_throughput(const rwy_theory_curve *c, double beta_si, double beta_dw)
{
    if (c->plain)
        return rwy_theory_throughput(beta_si, beta_dw, rwy_params_tsep_eff(&c->p));
    if (!c->interp || !(beta_si > 0) || !(beta_dw > 0) || !(beta_si < c->top_si))
        return NAN;
    double x = fmin(fmax(beta_si, c->beta[0]), c->beta[c->n - 1]), bmax;
    if (x != beta_si) {
        /* beyond the nodes: exact */
        rwy_params q = c->p;
        q.lambda_si = rwy_params_lambda(&c->p, false, beta_si);
        bmax = rwy_theory_beta_max_params(&q);
    } else if (gsl_interp_eval_e(c->interp, c->beta, c->bmax, x, c->accel, &bmax) != 0) {
        return NAN;
    }
    /* the demand is the rates themselves: beta_SI + beta_DW */
    return fmin(bmax, beta_si + beta_dw);
}

void rwy_theory_curve_free(rwy_theory_curve *c)
{
    if (c->interp)
        gsl_interp_free(c->interp);
    if (c->accel)
        gsl_interp_accel_free(c->accel);
    free(c->beta);
    free(c->bmax);
    c->interp = c->accel = NULL;
    c->beta = c->bmax = NULL;
}
