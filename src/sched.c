/* sched.c: the landing schedule and the gap rule. */
#include "sched.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"

static const rwy_lander nobody = { 0, 0 };

void rwy_sched_init(rwy_sched *s, double tsep)
{
    *s = (rwy_sched){ 0 };
    for (int a = 0; a < RWY_NCLASS; a++)
        for (int b = 0; b < RWY_NCLASS; b++)
            s->mu[a][b] = tsep;
}

void rwy_sched_set_mu(rwy_sched *s, const double mu[RWY_NCLASS][RWY_NCLASS])
{
    memcpy(s->mu, mu, sizeof s->mu);
}

void rwy_sched_free(rwy_sched *s)
{
    dvec_free(&s->s);
    free(s->who);
    s->who = NULL;
    s->who_cap = 0;
}

void rwy_sched_clear(rwy_sched *s)
{
    s->s.n = 0;
}

double rwy_sched_sep(const rwy_sched *s, rwy_lander a, rwy_lander b)
{
    /* fmax(T_mu, 0) is T_mu itself: one class without occupancy is the
     * paper's T_sep to the last bit */
    return fmax(s->mu[a.cls][b.cls], a.rot);
}

int rwy_sched_insert_as(rwy_sched *s, double t, rwy_lander who)
{
    if (s->s.n == s->s.cap && dvec_reserve(&s->s, s->s.n + 1) != 0)
        return RWY_ENOMEM;
    if (RWY_GROW(s->who, s->s.n + 1, s->who_cap) != 0)
        return RWY_ENOMEM;
    size_t i = dvec_count_le(&s->s, t);
    memmove(s->s.v + i + 1, s->s.v + i, (s->s.n - i) * sizeof *s->s.v);
    memmove(s->who + i + 1, s->who + i, (s->s.n - i) * sizeof *s->who);
    s->s.v[i] = t;
    s->who[i] = who;
    s->s.n++;
    return 0;
}

int rwy_sched_insert(rwy_sched *s, double t)
{
    return rwy_sched_insert_as(s, t, nobody);
}

size_t rwy_sched_count_le(const rwy_sched *s, double t)
{
    return dvec_count_le(&s->s, t);
}

/* The window between slot i-1 and slot i (i in 0..n) for who; empty when
 * start > end.  The same expressions as rwy_sched_open_as(), so the two
 * agree to the last bit. */
static void window(const rwy_sched *s, size_t i, rwy_lander who, double *start, double *end)
{
    *start = i == 0 ? -INFINITY : s->s.v[i - 1] + rwy_sched_sep(s, s->who[i - 1], who);
    *end = i == s->s.n ? INFINITY : s->s.v[i] - rwy_sched_sep(s, who, s->who[i]);
}

bool rwy_sched_open_as(const rwy_sched *s, double x, rwy_lander who)
{
    double start, end;
    window(s, dvec_count_le(&s->s, x), who, &start, &end);
    return start <= x && x <= end;
}

bool rwy_sched_open(const rwy_sched *s, double x)
{
    return rwy_sched_open_as(s, x, nobody);
}

double rwy_sched_next_open_as(const rwy_sched *s, double x, rwy_lander who)
{
    size_t i = dvec_count_le(&s->s, x);
    for (;; i++) {
        double start, end;
        window(s, i, who, &start, &end);
        if (start <= end && x <= end)
            return start > x ? start : x;
        /* i == n always returns: its window is [S_last + sep, inf). */
    }
}

double rwy_sched_next_open(const rwy_sched *s, double x)
{
    return rwy_sched_next_open_as(s, x, nobody);
}
