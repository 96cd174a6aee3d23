/* capacity.c: saturation and practical capacity by replications. */
#include "capacity.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "pairs.h"
#include "replicate.h"

/* beta_DW as close to 3600 / T_sep as makes no difference */
#define SATURATED_LAMBDA 1e6
#define BISECTIONS 24

typedef struct point {
    double thr, delay_all, delay_dw;   /* means over the replications */
} point;

/* The replications first .. first + n - 1 at (Lambda_SI, Lambda_DW). */
static int evaluate(const rwy_capacity_spec *s, double lsi, double ldw, uint64_t first,
                    uint64_t n, rwy_metrics *m, point *pt, char *err, size_t errlen)
{
    rwy_params p = s->p;
    p.lambda_si = lsi;
    p.lambda_dw = ldw;
    int rc = rwy_replicate(&p, s->engine, s->seed, first, n, s->threads, m, err, errlen);
    if (rc != 0)
        return rc;
    double thr = 0, all = 0, dw = 0;
    uint64_t ndw = 0;
    for (uint64_t i = 0; i < n; i++) {
        thr += m[i].throughput;
        /* every arrival of the hour: straight-in ones with no delay, merged
         * downwind ones with their holding, those still holding at the end
         * with what they held so far (a lower bound: censoring them away
         * would make the delay fall at the highest demand) */
        uint64_t arrivals = m[i].n_si + m[i].n_merged + m[i].n_open;
        all += arrivals ? (m[i].sum_hold + m[i].sum_open) / (double)arrivals : 0;
        if (m[i].n_merged) {
            dw += m[i].sum_hold / (double)m[i].n_merged;
            ndw++;
        }
    }
    *pt = (point){ thr / (double)n, all / (double)n, ndw ? dw / (double)ndw : NAN };
    return 0;
}

/* The demand at search coordinate x in (0, 1): beta_DW = x top, and
 * beta_SI the scenario's or beta_DW / mix; as Lambdas. */
static void demand(const rwy_capacity_spec *s, double x, double *lsi, double *ldw)
{
    /* each stream's ceiling, 3600 / E[its pair separation] (pairs.h) */
    double top = rwy_params_beta_top(&s->p, false), top_dw = rwy_params_beta_top(&s->p, true);
    double bsi, bdw;
    if (s->mix > 0 && top != top_dw) {
        /* along the mix up to the first stream's ceiling */
        double cap = fmin(top, top_dw / s->mix);
        bsi = fmin(x * cap, cap * 0.999999);
        bdw = s->mix * bsi;
    } else {
        /* along a mix below 1 beta_SI reaches the top first */
        bdw = x * top_dw * (s->mix > 0 && s->mix < 1 ? s->mix : 1);
        bsi = s->mix > 0 ? fmin(bdw / s->mix, top * 0.999999)
                         : rwy_params_beta(&s->p, false, s->p.lambda_si);
    }
    *lsi = rwy_params_lambda(&s->p, false, bsi);
    *ldw = rwy_params_lambda(&s->p, true, bdw);
}

int rwy_capacity_compute(const rwy_capacity_spec *s, rwy_capacity *out, char *err,
                         size_t errlen)
{
    *out = (rwy_capacity){ 0 };
    if (s->batches < 2 || s->reps < s->batches || !(s->delay > 0) || !(s->mix >= 0))
        return rwy_fail(err, errlen, RWY_EINVAL, "capacity: at least 2 batches of a "
                        "replication each, a target delay above 0 and a mix not below 0");
    rwy_metrics *m = malloc(s->reps * sizeof *m);
    if (!m)
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    /* saturation: every replication, the downwind stream saturated */
    point sat;
    int rc = evaluate(s, s->p.lambda_si, SATURATED_LAMBDA, 0, s->reps, m, &sat, err, errlen);
    if (rc == 0) {
        double *thr = malloc(s->reps * sizeof *thr);
        if (!thr)
            rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        for (uint64_t i = 0; rc == 0 && i < s->reps; i++)
            thr[i] = m[i].throughput;
        if (rc == 0 && rwy_stat_compute(thr, s->reps, &out->saturation) != 0)
            rc = rwy_fail(err, errlen, RWY_EGSL, "GSL failed on a t quantile");
        free(thr);
    }
    /* practical: a bisection per batch, each on its own replications */
    uint64_t per = s->reps / s->batches;
    double cap[64], bsi = 0, bdw = 0, dall = 0, ddw = 0;
    unsigned nb = s->batches < 64 ? s->batches : 64, reached = 0;
    for (unsigned b = 0; rc == 0 && b < nb; b++) {
        uint64_t first = (uint64_t)b * per;
        double lo = 1e-6, hi = 0.999999, lsi, ldw;
        point at;
        demand(s, hi, &lsi, &ldw);
        if ((rc = evaluate(s, lsi, ldw, first, per, m, &at, err, errlen)) != 0)
            break;
        bool got = at.delay_all >= s->delay;
        for (int k = 0; got && k < BISECTIONS; k++) {
            double mid = 0.5 * (lo + hi);
            demand(s, mid, &lsi, &ldw);
            if ((rc = evaluate(s, lsi, ldw, first, per, m, &at, err, errlen)) != 0)
                break;
            if (at.delay_all >= s->delay)
                hi = mid;
            else
                lo = mid;
        }
        if (rc != 0)
            break;
        /* the throughput where the delay crosses the target (the upper
         * bracket: at or just above it) */
        demand(s, hi, &lsi, &ldw);
        if ((rc = evaluate(s, lsi, ldw, first, per, m, &at, err, errlen)) != 0)
            break;
        cap[b] = at.thr;
        bsi += rwy_params_beta(&s->p, false, lsi);
        bdw += rwy_params_beta(&s->p, true, ldw);
        dall += at.delay_all;
        ddw += at.delay_dw;
        reached += got;
    }
    if (rc == 0) {
        rwy_stat st;
        if (rwy_stat_compute(cap, nb, &st) != 0) {
            rc = rwy_fail(err, errlen, RWY_EGSL, "GSL failed on a t quantile");
        } else {
            out->practical = st.mean;
            out->practical_ci95 = st.ci95;
            out->beta_si = bsi / nb;
            out->beta_dw = bdw / nb;
            out->delay_all = dall / nb;
            out->delay_dw = ddw / nb;
            out->reached = reached == nb;
        }
    }
    free(m);
    return rc;
}
