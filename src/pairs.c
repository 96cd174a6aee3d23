/* pairs.c: the pair rule (pairs.h). */
#include "pairs.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

#include <math.h>
#include <string.h>

/* A stream's shares by class index; a stream without a fleet is all of
 * `only` (the reference class beside a fleet, the one class without).
 * false when a name does not resolve. */
static bool stream_shares(const rwy_params *p, const rwy_fleet *f, int only,
                          double out[RWY_NCLASS])
{
    for (int i = 0; i < RWY_NCLASS; i++)
        out[i] = 0;
    if (f->n == 0) {
        if (only < 0)
            return false;
        out[only] = 1;
        return true;
    }
    for (int i = 0; i < f->n; i++) {
        int c = rwy_wake_find(&p->wake, f->names[i]);
        if (c < 0)
            return false;
        out[c] = f->share[i];
    }
    return true;
}

/* The airspeed of class c of the table [kt]: its own, or vref. */
static double class_speed(const rwy_params *p, int c)
{
    for (int i = 0; i < p->vapp.n; i++)
        if (strcmp(p->vapp.names[i], p->wake.names[c]) == 0)
            return p->vapp.kt[i];
    return p->vref;
}

/* T_mu of a pair at these speeds [s]: the closing case's expression first,
 * so that equal speeds give the table's nm / vref x 3600 to the last bit. */
static double blumstein(double d, double gamma, double vi, double vj)
{
    double t = d / vj * 3600.0;
    if (vi > vj)
        t += gamma * (3600.0 / vj - 3600.0 / vi);
    return t;
}

static void occupancy(rwy_pairs *q, const rwy_params *p)
{
    q->rot_each = p->rot.n > 0;
    for (int c = 0; c < q->n; c++) {
        q->rot_mean[c] = p->rot.mean;
        q->rot_sd[c] = p->rot.sd;
        if (!q->rot_each)
            continue;
        q->rot_mean[c] = q->rot_sd[c] = 0;
        for (int i = 0; i < p->rot.n; i++)
            if (strcmp(p->rot.names[i], p->wake.names[c]) == 0) {
                q->rot_mean[c] = p->rot.cmean[i];
                q->rot_sd[c] = p->rot.csd[i];
            }
    }
    q->rot_on = false;
    for (int c = 0; c < q->n; c++)
        q->rot_on |= q->rot_mean[c] > 0;
}

int rwy_pairs_table(const rwy_params *p, const rwy_wake *w, double mu[RWY_NCLASS][RWY_NCLASS])
{
    memset(mu, 0, sizeof(double[RWY_NCLASS][RWY_NCLASS]));
    double kt[RWY_NCLASS], gs[RWY_NCLASS], hw = p->headwind;
    bool timed = p->separation == RWY_SEP_TIME;
    if (w->n < 1 || w->n > RWY_NCLASS)
        return -1;
    for (int c = 0; c < w->n; c++) {
        kt[c] = p->vref;
        for (int i = 0; i < p->vapp.n; i++)
            if (strcmp(p->vapp.names[i], w->names[c]) == 0)
                kt[c] = p->vapp.kt[i];
        gs[c] = kt[c] - hw;
        if (!(gs[c] >= RWY_MIN_GROUND_SPEED))
            return -1;
    }
    for (int a = 0; a < w->n; a++)
        for (int b = 0; b < w->n; b++) {
            double d = w->nm[a][b] > 0 ? w->nm[a][b] : p->mrs;
            if (hw == 0)
                mu[a][b] = blumstein(d, p->approach_path, kt[a], kt[b]);
            else if (!timed)
                mu[a][b] = blumstein(d, p->approach_path, gs[a], gs[b]);
            else
                /* time-based: the wake minimum's still-air time, whatever
                 * the wind; the radar minimum stays a distance, flown at
                 * ground speed (as in time-based separation at Heathrow) */
                mu[a][b] = fmax(blumstein(d, p->approach_path, kt[a], kt[b]),
                                blumstein(fmin(d, p->mrs), p->approach_path, gs[a], gs[b]));
        }
    return 0;
}

int rwy_pairs_init(rwy_pairs *q, const rwy_params *p)
{
    memset(q, 0, sizeof *q);
    bool fleet = rwy_params_any_fleet(p);
    q->n = fleet ? p->wake.n : 1;
    if (q->n < 1 || q->n > RWY_NCLASS)
        return -1;
    double hw = p->headwind;
    if (!fleet) {
        double t = rwy_params_tsep_eff(p);
        if (!(t > 0))
            return -1;
        for (int a = 0; a < RWY_NCLASS; a++)
            for (int b = 0; b < RWY_NCLASS; b++)
                q->mu[a][b] = t;
        q->kt[0] = p->vref;
        q->gs[0] = p->vref - hw;
    } else {
        for (int c = 0; c < q->n; c++) {
            q->kt[c] = class_speed(p, c);
            q->gs[c] = q->kt[c] - hw;
        }
        if (rwy_pairs_table(p, &p->wake, q->mu) != 0)
            return -1;
        /* slots are threshold times less the reference's time from the
         * merge point; a class at vref has none to add */
        double gref = p->vref - hw;
        for (int c = 0; c < q->n; c++)
            q->off[c] = q->kt[c] == p->vref
                            ? 0
                            : p->approach_path * (3600.0 / q->gs[c] - 3600.0 / gref);
    }
    /* one stream without a fleet beside one that has: the reference class */
    int only = fleet ? p->wake.ref : 0;
    const rwy_fleet *f[2] = { &p->fleet_si, &p->fleet_dw };
    for (int k = 0; k < 2; k++) {
        q->drawn[k] = f[k]->n > 0;
        q->only[k] = q->drawn[k] ? 0 : only;
        if (!stream_shares(p, f[k], only, q->share[k]))
            return -1;
    }
    occupancy(q, p);
    return 0;
}

bool rwy_pairs_used(const rwy_pairs *q, int c)
{
    return c >= 0 && c < q->n && (q->share[0][c] > 0 || q->share[1][c] > 0);
}

double rwy_pairs_mean_max(double c, double m, double sd)
{
    if (!(m > 0))
        return c;
    if (!(sd > 0))
        return fmax(c, m);
    double a = fmax(0, m - 4 * sd), b = m + 4 * sd;
    if (c >= b)
        return c;
    double lo = fmax(a, c);
    double za = (a - m) / sd, zb = (b - m) / sd, zl = (lo - m) / sd;
    double mass = gsl_cdf_ugaussian_P(zb) - gsl_cdf_ugaussian_P(za);
    /* E[X; X > lo] over the truncated law, and c's share below lo */
    double above = m * (gsl_cdf_ugaussian_P(zb) - gsl_cdf_ugaussian_P(zl)) +
                   sd * (gsl_ran_ugaussian_pdf(zl) - gsl_ran_ugaussian_pdf(zb));
    double below = c * (gsl_cdf_ugaussian_P(zl) - gsl_cdf_ugaussian_P(za));
    return (above + below) / mass;
}

double rwy_pairs_mean(const rwy_pairs *q, bool dw)
{
    const double *w = q->share[dw];
    double e = 0;
    for (int a = 0; a < RWY_NCLASS; a++)
        for (int b = 0; b < RWY_NCLASS; b++)
            if (w[a] > 0 && w[b] > 0)
                e += w[a] * w[b] * rwy_pairs_mean_max(q->mu[a][b], q->rot_mean[a], q->rot_sd[a]);
    return e;
}

double rwy_pairs_least(const rwy_pairs *q)
{
    double least = INFINITY;
    for (int a = 0; a < q->n; a++)
        for (int b = 0; b < q->n; b++)
            if (rwy_pairs_used(q, a) && rwy_pairs_used(q, b))
                least = fmin(least, q->mu[a][b]);
    return least;
}

double rwy_pairs_widest(const rwy_pairs *q)
{
    double widest = 0;
    for (int a = 0; a < RWY_NCLASS; a++)
        for (int b = 0; b < RWY_NCLASS; b++)
            widest = fmax(widest, q->mu[a][b]);
    for (int c = 0; c < q->n; c++)
        if (q->rot_mean[c] > 0)
            widest = fmax(widest, q->rot_mean[c] + 4 * q->rot_sd[c]);
    return widest;
}

double rwy_pairs_lead(const rwy_pairs *q)
{
    double lead = 0;
    for (int c = 0; c < q->n; c++)
        if (rwy_pairs_used(q, c))
            lead = fmax(lead, q->off[c]);
    return lead;
}

/* ---- on rwy_params ----------------------------------------------------------------- */

void rwy_params_mu(const rwy_params *p, double mu[RWY_NCLASS][RWY_NCLASS])
{
    rwy_pairs q;
    (void)rwy_pairs_init(&q, p);
    memcpy(mu, q.mu, sizeof q.mu);
}

int rwy_params_shares(const rwy_params *p, bool dw, double out[RWY_NCLASS])
{
    rwy_pairs q;
    int rc = rwy_pairs_init(&q, p);
    memcpy(out, q.share[dw], sizeof q.share[dw]);
    return rc;
}

double rwy_params_tsep_eff(const rwy_params *p)
{
    /* an exact T_sep where nothing stretches it */
    if (p->headwind == 0)
        return p->tsep;
    /* time-based: the pair rule's, T_sep read as the distance it is at
     * vref: its still-air time, but as much of it as the radar minimum
     * covers stays a distance at ground speed (continuous at no wind) */
    if (p->separation == RWY_SEP_TIME)
        return fmax(p->tsep, fmin(p->tsep * p->vref / 3600.0, p->mrs) /
                                 (p->vref - p->headwind) * 3600.0);
    return p->tsep * p->vref / (p->vref - p->headwind);
}

double rwy_params_sep_mean_stream(const rwy_params *p, bool dw)
{
    if (!rwy_params_pairs(p))
        return rwy_params_tsep_eff(p);
    rwy_pairs q;
    if (rwy_pairs_init(&q, p) != 0)
        return NAN;
    return rwy_pairs_mean(&q, dw);
}

double rwy_params_sep_mean(const rwy_params *p)
{
    return rwy_params_sep_mean_stream(p, false);
}

double rwy_params_beta(const rwy_params *p, bool dw, double lambda_per_h)
{
    /* the paper's expression, 3600 / (T_sep + 3600 / Lambda) */
    return rwy_beta_from_lambda(lambda_per_h, rwy_params_sep_mean_stream(p, dw));
}

double rwy_params_lambda(const rwy_params *p, bool dw, double beta_per_h)
{
    double e = rwy_params_sep_mean_stream(p, dw);
    /* a mean over pairs is rounded: at its ceiling, as near as rounding
     * lets, Lambda would be unbounded */
    if (rwy_params_extended(p) && !(beta_per_h < 3600.0 / e * (1 - 1e-9)))
        return NAN;
    return rwy_lambda_from_beta(beta_per_h, e);
}

double rwy_params_beta_top(const rwy_params *p, bool dw)
{
    return 3600.0 / rwy_params_sep_mean_stream(p, dw);
}
