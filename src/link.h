/* link.h: the communication link, an on/off continuous-time Markov chain.
 *
 * Up-durations are Exp(lambda_off), down-durations Exp(mu_on), with
 * lambda_off = mu_on (1 - P_A) / P_A; the state at time 0 is drawn from the
 * stationary law.  The realisation is generated lazily as queries reach
 * further, so an open horizon costs nothing up front.  Each duration is an
 * Exp(1) draw scaled by its rate, so realisations at different P_A share
 * their random numbers (common random numbers across a sweep).
 *
 * Queries must not go back before the last rwy_link_forget() point.  The
 * owner of a rwy_link owns its storage, not its generator.  Return values
 * (error.h): 0, RWY_ENOMEM, or RWY_EINVAL for a query into forgotten
 * history (a bug in the caller).
 */
#ifndef RWY_LINK_H
#define RWY_LINK_H

#include <gsl/gsl_rng.h>
#include <stdbool.h>
#include <stddef.h>

#include "dvec.h"
#include "error.h"

typedef struct rwy_link {
    double lambda_off, mu_on; /* [1/s]; lambda_off = 0: never fails */
    const gsl_rng *r;         /* not owned; NULL when scripted */
    dvec sw;                  /* switch times, ascending, from index head */
    size_t head;
    bool up0;                 /* state before sw.v[head] */
    double t0;                /* history before t0 is forgotten */
    double last;              /* time of the last switch generated (0: none) */
    bool last_up;             /* state after it */
    bool forever;             /* no switch after the last one */
    const double *script;     /* scripted switch times (tests) */
    size_t nscript, script_pos;
} rwy_link;

/* Random link: draws the state at 0.  *l must be zeroed, or a link
 * initialised before (its storage is reused).  0 or RWY_ENOMEM. */
int rwy_link_init(rwy_link *l, double pa, double mu_on, const gsl_rng *r);
/* Scripted link: state up0 at 0, flipping at the given ascending times
 * (the array is not copied and must outlive the link); constant after.
 * Always 0. */
int rwy_link_init_script(rwy_link *l, bool up0, const double *switches,
                         size_t n);
void rwy_link_free(rwy_link *l);

/* The state at t and when the current period ends (INFINITY if never).
 * 0, RWY_ENOMEM, or RWY_EINVAL when t lies before the forgotten part. */
int rwy_link_period(rwy_link *l, double t, bool *up, double *end);

/* Whether a message of length tau sent at t gets through: up over all of
 * [t, t + tau].  Returns as rwy_link_period(). */
int rwy_link_pass(rwy_link *l, double t, double tau, bool *ok);

/* From time t on, new rates (P_A, mu_on).  By memorylessness the residual
 * of the current period is redrawn, so the change holds at once.  0 or
 * RWY_ENOMEM. */
int rwy_link_set_rates(rwy_link *l, double t, double pa, double mu_on);

/* History before t may be dropped. */
void rwy_link_forget(rwy_link *l, double t);

/* lambda_off for (P_A, mu_on). */
double rwy_link_lambda_off(double pa, double mu_on);

#endif
