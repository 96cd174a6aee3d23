/* theory.h: the closed forms the simulation is validated against
 * (doc/model.md, "Closed forms"; the paper's appendix A).  Rates per hour,
 * times in seconds. */
#ifndef RWY_THEORY_H
#define RWY_THEORY_H

#include "params.h"

/* Saturation throughput with no delays and P_A = 1:
 * beta_max = beta_SI / (1 - exp(-T_sep / (1/beta_SI - T_sep))).
 * NAN unless 0 < beta_SI < 3600 / T_sep. */
double rwy_theory_beta_max(double beta_si, double tsep);

/* Throughput bound min(beta_max, beta_SI + beta_DW). */
double rwy_theory_throughput(double beta_si, double beta_dw, double tsep);

/* The same from the Lambdas (per hour), as a run's parameters give them:
 * exact where beta_SI rounds to 3600 / T_sep (Lambda_SI beyond about 1e16
 * /h), where every slot is T_sep after the one before and beta_max is
 * beta_SI itself. */
double rwy_theory_beta_max_lambda(double lambda_si, double tsep);
double rwy_theory_throughput_lambda(double lambda_si, double lambda_dw, double tsep);

/* Immediate-turn fraction for sparse downwind traffic, no delays, P_A = 1:
 * the fraction of time a slot is open, exp(-L T_sep) / (1 + L T_sep) with
 * L = Lambda_SI. */
double rwy_theory_immediate_sparse(double lambda_si, double tsep);

/* The saturated straight-in throughput of a run's parameters [1/h]: a
 * stream H = sep(pair) + Exp(Lambda_SI) lands 3600 / (E[sep] + 1/Lambda_SI)
 * an hour, E[sep] over the straight-in fleet's pairs with occupancy
 * (params.h's rwy_params_sep_mean; T_sep without them: beta_SI). */
double rwy_theory_si_saturated(const rwy_params *p);

/* beta_max of a run's parameters [1/h]: the saturation throughput with no
 * delays and P_A = 1 (the appendix's setting) with the pairs' separations
 * of a mixed fleet and the leaders' occupancy; the appendix's formula
 * without them.  NAN where it does not apply: Lambda_SI not positive and
 * finite, or a wake table without the triangle inequality (there an
 * inserted aircraft can need less room than the pair it splits). */
double rwy_theory_beta_max_params(const rwy_params *p);
/* Whether the pairs keep the triangle inequality among the classes that
 * land, which the closed forms with the pairs need: true, or false with
 * the first triple that breaks it in why ("T(H, L) 300 s > T(H, M) + T(M,
 * L) 250 s"). */
bool rwy_theory_pairs_ok(const rwy_params *p, char *why, size_t n);
/* The demand beta_SI + beta_DW, each stream's rate 3600 / (E[sep within
 * it] + 1/Lambda) [1/h], and the throughput bound min(beta_max, demand). */
double rwy_theory_demand_params(const rwy_params *p);
double rwy_theory_throughput_params(const rwy_params *p);
/* The immediate-turn fraction for sparse downwind traffic with the pairs'
 * separations: the share of time a downwind aircraft of the downwind
 * fleet finds open, E[exp(-Lambda delta)] / Lambda over the mean gap,
 * delta the room it needs beyond its leader's pair; NAN as above. */
double rwy_theory_immediate_sparse_params(const rwy_params *p);

/* beta_max of a fleet or occupancy tabulated over beta_SI (the pairs'
 * rate, pairs.h) and interpolated (Steffen's monotone cubic, GSL): for the
 * many samples of a sweep, where each exact value takes milliseconds.
 * Without a fleet or occupancy it is the appendix's formula itself.
 * Within 1e-5 relative of rwy_theory_beta_max_params over (0, 3600 /
 * E[straight-in separation]). */
typedef struct rwy_theory_curve {
    rwy_params p;          /* the fleet, occupancy, table, vref, tsep */
    bool plain;
    double top_si;         /* 3600 / E[straight-in separation] [1/h] */
    size_t n;
    double *beta, *bmax;
    void *interp, *accel;  /* GSL's */
} rwy_theory_curve;

/* 0, or RWY_ENOMEM / RWY_EINVAL (the pairs' forms do not apply: a table
 * without the triangle inequality); after a failure c gives NAN (and is
 * still freed). */
int rwy_theory_curve_init(rwy_theory_curve *c, const rwy_params *p);
/* min(beta_max, beta_SI + beta_DW) at these effective rates [1/h], each
 * the stream's own 3600 / (E[sep within it] + 1/Lambda). */
double rwy_theory_curve_throughput(const rwy_theory_curve *c, double beta_si, double beta_dw);
void rwy_theory_curve_free(rwy_theory_curve *c);

#endif
