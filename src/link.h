/* link.h: the communication link, an on/off continuous-time Markov chain.
 *
 * Up-durations are Exp(lambda_off), down-durations Exp(mu_on), with
 * lambda_off = mu_on (1 - P_A) / P_A; the state at time 0 is drawn from the
 * stationary law.  Two ways to realise it, with the same law at every
 * query:
 *
 *  - full history: every switch, generated as queries reach further (an
 *    open horizon costs nothing up front), kept back to the last
 *    rwy_link_forget() point, so queries may go back that far (the live
 *    view draws the past).  Each duration is an Exp(1) draw scaled by its
 *    rate.
 *  - lazy: only what queries ask.  A query at t beyond the known period
 *    draws the state at t from the chain's transition law given the state
 *    where the period ended, P(up at s + d | up at s) = P_A + (1 - P_A)
 *    e^{-(lambda_off + mu_on) d} and P(up | down) = P_A (1 - e^{...}), then
 *    the residual of that period, which by memorylessness is Exp(rate of
 *    the state), whatever its age.  Two draws a query that leaves the known
 *    period instead of one per switch (at P_A 0.5 an hour has ~3,600
 *    switches, the event engine asks ~700 times).  Queries must not go
 *    back before the last one.
 *
 * The owner of a rwy_link owns its storage, not its generator.  Return
 * values (error.h): 0, RWY_ENOMEM, or RWY_EINVAL for a query into forgotten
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
    /* lazy: the link is known to be lazy_up over [lazy_from, lazy_end) and
     * to switch at lazy_end */
    bool lazy, lazy_up;
    double lazy_from, lazy_end;
    double mean[2];           /* mean down [0] and up [1] period [s] */
} rwy_link;

/* Random link with its full history: draws the state at 0.  *l must be
 * zeroed, or a link initialised before (its storage is reused).  0 or
 * RWY_ENOMEM. */
int rwy_link_init(rwy_link *l, double pa, double mu_on, const gsl_rng *r);
/* Random link drawn lazily: the state at 0 and its residual.  As
 * rwy_link_init(); always 0. */
int rwy_link_init_lazy(rwy_link *l, double pa, double mu_on, const gsl_rng *r);
/* Scripted link: state up0 at 0, flipping at the given ascending times
 * (the array is not copied and must outlive the link); constant after.
 * Always 0. */
int rwy_link_init_script(rwy_link *l, bool up0, const double *switches,
                         size_t n);
void rwy_link_free(rwy_link *l);

/* The state at t and when the current period ends (INFINITY if never).
 * 0, RWY_ENOMEM, or RWY_EINVAL when t lies before the forgotten part. */
int rwy_link_period(rwy_link *l, double t, bool *up, double *end);

/* The first period at or after the one holding s that is up for longer
 * than len from max(s, its start): its start (s itself if that is the
 * one) in *from and its end in *end; or, when every period starting by
 * limit fails, the first switch after limit in *from.  What the event
 * engine asks while it waits for a message to fit; walking a lazy link's
 * periods costs a draw each.  Returns as rwy_link_period(). */
int rwy_link_seek_up(rwy_link *l, double s, double len, double limit, double *from,
                     double *end);

/* Whether a message of length tau sent at t gets through: up over all of
 * [t, t + tau].  Returns as rwy_link_period(). */
int rwy_link_pass(rwy_link *l, double t, double tau, bool *ok);

/* From time t on, new rates (P_A, mu_on).  By memorylessness the residual
 * of the current period is redrawn, so the change holds at once.  0 or
 * RWY_ENOMEM. */
int rwy_link_set_rates(rwy_link *l, double t, double pa, double mu_on);

/* History before t may be dropped (a lazy link keeps none anyway). */
void rwy_link_forget(rwy_link *l, double t);

/* lambda_off for (P_A, mu_on). */
double rwy_link_lambda_off(double pa, double mu_on);

#endif
