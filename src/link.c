/* link.c: the on/off link, generated lazily. */
#include "link.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <string.h>

#include "rng.h"

double rwy_link_lambda_off(double pa, double mu_on)
{
    return pa >= 1 ? 0 : mu_on * (1 - pa) / pa;
}

static void link_clear(rwy_link *l)
{
    dvec keep = l->sw;
    memset(l, 0, sizeof *l);
    l->sw = keep;
    l->sw.n = 0;
}

/* The mean periods, for multiplying rather than dividing in the walk. */
static void link_means(rwy_link *l)
{
    l->mean[1] = l->lambda_off > 0 ? 1 / l->lambda_off : INFINITY;
    l->mean[0] = l->mu_on > 0 ? 1 / l->mu_on : INFINITY;
}

int rwy_link_init(rwy_link *l, double pa, double mu_on, const gsl_rng *r)
{
    link_clear(l);
    l->r = r;
    l->lambda_off = rwy_link_lambda_off(pa, mu_on);
    l->mu_on = mu_on;
    link_means(l);
    /* Draw even when P_A = 1 so later draws do not shift with P_A. */
    l->up0 = gsl_rng_uniform(r) < pa;
    l->last_up = l->up0;
    l->forever = l->up0 && l->lambda_off == 0;
    return dvec_reserve(&l->sw, 256);
}

/* The residual of a period in state up, from t. */
static inline double lazy_residual(const rwy_link *l, bool up, double t)
{
    double m = l->mean[up];
    return m == INFINITY ? INFINITY : t + rwy_rand_exp1(l->r) * m;
}

int rwy_link_init_lazy(rwy_link *l, double pa, double mu_on, const gsl_rng *r)
{
    link_clear(l);
    l->r = r;
    l->lazy = true;
    l->lambda_off = rwy_link_lambda_off(pa, mu_on);
    l->mu_on = mu_on;
    link_means(l);
    /* the same first draw as the full history's, so P_A = 1 draws alike */
    l->lazy_up = gsl_rng_uniform(r) < pa;
    l->lazy_from = 0;
    l->lazy_end = lazy_residual(l, l->lazy_up, 0);
    return 0;
}

/* Whether the chain is up d after a switch into state up, x = (lambda_off +
 * mu_on) d > 0, by a uniform against P(up at d) = pa + (1 - pa) e^{-x} (from
 * up) or pa (1 - e^{-x}) (from down).  e^{-x} lies in [1 - x, 1 - x + x^2/2]
 * and below 1 / (1 + x + x^2/2): exp() is called only when u falls in the
 * band those bounds leave, a few per cent of draws. */
static bool chain_up_after(bool up, double x, double pa, double u)
{
    double lo = x < 1 ? 1 - x : 0;
    double hi = fmin(1 - x + 0.5 * x * x, 1 / (1 + x + 0.5 * x * x));
    double c_lo = up ? pa + (1 - pa) * lo : pa * (1 - hi);
    double c_hi = up ? pa + (1 - pa) * hi : pa * (1 - lo);
    if (u < c_lo)
        return true;
    if (u >= c_hi)
        return false;
    double e = exp(-x);
    return u < (up ? pa + (1 - pa) * e : pa * (1 - e));
}

/* Below this many expected switches to the query, the periods are walked
 * one draw each (the path itself); beyond, the state at t is drawn from
 * the transition law in one uniform.  Either is exact, and which is used
 * depends only on the past (the strong Markov property at the switch). */
#define LAZY_WALK 4.0

/* The period after the known one: one Exp(1), the path itself. */
static inline void lazy_step(rwy_link *l)
{
    l->lazy_from = l->lazy_end;
    l->lazy_up = !l->lazy_up;
    l->lazy_end = lazy_residual(l, l->lazy_up, l->lazy_from);
}

/* Makes the known period hold t (t >= lazy_from). */
static inline void lazy_reach(rwy_link *l, double t)
{
    if (t < l->lazy_end)
        return;
    double q = l->lambda_off + l->mu_on, x = q * (t - l->lazy_end);
    if (x < LAZY_WALK) {
        do
            lazy_step(l);
        while (l->lazy_end <= t);
        return;
    }
    l->lazy_up = chain_up_after(!l->lazy_up, x, l->mu_on / q, gsl_rng_uniform(l->r));
    l->lazy_from = t;
    l->lazy_end = lazy_residual(l, l->lazy_up, t);
}

int rwy_link_init_script(rwy_link *l, bool up0, const double *switches,
                         size_t n)
{
    link_clear(l);
    l->up0 = l->last_up = up0;
    l->script = switches;
    l->nscript = n;
    l->forever = n == 0;
    return 0;
}

void rwy_link_free(rwy_link *l)
{
    dvec_free(&l->sw);
}

/* Appends the next switch; false when there is none (forever). */
static int generate_one(rwy_link *l)
{
    double next;
    if (l->script) {
        if (l->script_pos >= l->nscript) {
            l->forever = true;
            return 0;
        }
        next = l->script[l->script_pos++];
    } else {
        double mean = l->mean[l->last_up];
        if (mean == INFINITY) {
            l->forever = true;
            return 0;
        }
        /* times the mean, as a lazy link walks: the same path */
        next = l->last + rwy_rand_exp1(l->r) * mean;
    }
    if (dvec_push(&l->sw, next) != 0)
        return RWY_ENOMEM;
    l->last = next;
    l->last_up = !l->last_up;
    return 0;
}

/* Generates until a switch lies beyond t or none ever will. */
static int extend(rwy_link *l, double t)
{
    while (!l->forever && l->last <= t)
        if (generate_one(l) != 0)
            return RWY_ENOMEM;
    return 0;
}

/* Index of the first switch after t. */
static size_t first_after(const rwy_link *l, double t)
{
    size_t lo = l->head, hi = l->sw.n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (l->sw.v[mid] <= t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

int rwy_link_period(rwy_link *l, double t, bool *up, double *end)
{
    if (l->lazy) {
        if (t < l->lazy_from)
            return RWY_EINVAL;
        lazy_reach(l, t);
        *up = l->lazy_up;
        *end = l->lazy_end;
        return 0;
    }
    if (t < l->t0)
        return RWY_EINVAL;
    if (extend(l, t) != 0)
        return RWY_ENOMEM;
    size_t i = first_after(l, t);
    *up = l->up0 ^ ((i - l->head) & 1);
    *end = i < l->sw.n ? l->sw.v[i] : INFINITY;
    return 0;
}

int rwy_link_seek_up(rwy_link *l, double s, double len, double limit, double *from,
                     double *end)
{
    if (l->lazy) {
        if (s < l->lazy_from)
            return RWY_EINVAL;
        lazy_reach(l, s);
        /* s is then each switch itself: the next period is one step */
        while (!(l->lazy_up && s + len < l->lazy_end)) {
            s = l->lazy_end;
            if (s > limit)
                break;
            lazy_step(l);
        }
        *from = s;
        *end = l->lazy_end;
        return 0;
    }
    for (;;) {
        bool up;
        int rc = rwy_link_period(l, s, &up, end);
        if (rc != 0)
            return rc;
        if (up && s + len < *end)
            break;
        s = *end;
        if (s > limit)
            break;
    }
    *from = s;
    return 0;
}

int rwy_link_pass(rwy_link *l, double t, double tau, bool *ok)
{
    bool up;
    double end;
    int rc = rwy_link_period(l, t, &up, &end);
    if (rc != 0)
        return rc;
    /* Down at the switch instant itself: the closed interval must end
     * strictly before the next switch. */
    *ok = up && t + tau < end;
    return 0;
}

int rwy_link_set_rates(rwy_link *l, double t, double pa, double mu_on)
{
    if (l->lazy) {
        if (t < l->lazy_from)
            return RWY_EINVAL;
        /* the state at t under the old rates, its residual under the new */
        lazy_reach(l, t);
        l->lambda_off = rwy_link_lambda_off(pa, mu_on);
        l->mu_on = mu_on;
        link_means(l);
        l->lazy_from = t;
        l->lazy_end = lazy_residual(l, l->lazy_up, t);
        return 0;
    }
    l->lambda_off = rwy_link_lambda_off(pa, mu_on);
    l->mu_on = mu_on;
    link_means(l);
    if (l->script)
        return 0;
    if (extend(l, t) != 0)
        return RWY_ENOMEM;
    size_t i = first_after(l, t);
    bool up = l->up0 ^ ((i - l->head) & 1);
    /* Drop what was drawn beyond t; the residual of the current period
     * starts at t and, being exponential, is drawn afresh. */
    l->sw.n = i;
    l->last = t;
    l->last_up = up;
    l->forever = false;
    return extend(l, t);
}

void rwy_link_forget(rwy_link *l, double t)
{
    if (l->lazy)
        return;
    size_t i = first_after(l, t);
    if (i == l->head)
        return;
    l->up0 ^= (i - l->head) & 1;
    l->head = i;
    l->t0 = t > l->t0 ? t : l->t0;
    /* Compact once the dead prefix outweighs the live part. */
    if (l->head > 4096 && l->head * 2 > l->sw.n) {
        memmove(l->sw.v, l->sw.v + l->head, (l->sw.n - l->head) * sizeof *l->sw.v);
        l->sw.n -= l->head;
        l->head = 0;
    }
}
