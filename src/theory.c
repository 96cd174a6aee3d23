/* theory.c: closed forms of the appendix. */
#include "theory.h"

#include "params.h"

#include <math.h>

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
