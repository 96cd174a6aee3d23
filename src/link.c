/* link.c: the on/off link, generated lazily. */
#include "link.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <string.h>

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

int rwy_link_init(rwy_link *l, double pa, double mu_on, const gsl_rng *r)
{
    link_clear(l);
    l->r = r;
    l->lambda_off = rwy_link_lambda_off(pa, mu_on);
    l->mu_on = mu_on;
    /* Draw even when P_A = 1 so later draws do not shift with P_A. */
    l->up0 = gsl_rng_uniform(r) < pa;
    l->last_up = l->up0;
    l->forever = l->up0 && l->lambda_off == 0;
    return dvec_reserve(&l->sw, 256);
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
        double rate = l->last_up ? l->lambda_off : l->mu_on;
        if (rate == 0) {
            l->forever = true;
            return 0;
        }
        next = l->last + gsl_ran_exponential(l->r, 1.0) / rate;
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
    if (t < l->t0)
        return RWY_EINVAL;
    if (extend(l, t) != 0)
        return RWY_ENOMEM;
    size_t i = first_after(l, t);
    *up = l->up0 ^ ((i - l->head) & 1);
    *end = i < l->sw.n ? l->sw.v[i] : INFINITY;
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
    l->lambda_off = rwy_link_lambda_off(pa, mu_on);
    l->mu_on = mu_on;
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
