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
    s->head = s->hint = 0;
}

/* The index of the first live slot after x, galloping from the hint:
 * O(log d) for a query d slots from the last one. */
static size_t sched_find(rwy_sched *s, double x)
{
    const double *v = s->s.v;
    size_t n = s->s.n, lo, hi;
    size_t h = s->hint < s->head ? s->head : s->hint > n ? n : s->hint;
    if (h > s->head && v[h - 1] > x) {
        /* backwards: v[hi - 1] > x; find lo with lo == head or v[lo - 1] <= x */
        hi = h - 1;
        size_t step = 1;
        lo = hi;
        while (lo > s->head && v[lo - 1] > x) {
            hi = lo - 1;
            lo = hi > s->head + step ? hi - step : s->head;
            step *= 2;
        }
    } else {
        /* forwards: v[lo - 1] <= x (or lo == head) */
        lo = h;
        size_t step = 1;
        hi = lo;
        while (hi < n && v[hi] <= x) {
            lo = hi + 1;
            hi = n - lo > step ? lo + step : n;
            step *= 2;
        }
    }
    /* the answer lies in [lo, hi] */
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (v[mid] <= x)
            lo = mid + 1;
        else
            hi = mid;
    }
    s->hint = lo;
    return lo;
}

double rwy_sched_sep(const rwy_sched *s, rwy_lander a, rwy_lander b)
{
    /* fmax(T_mu, 0) is T_mu itself: one class without occupancy is the
     * paper's T_sep to the last bit */
    double m = s->mu[a.cls][b.cls];
    return a.rot > m ? a.rot : m;
}

int rwy_sched_insert_as(rwy_sched *s, double t, rwy_lander who)
{
    if (s->s.n == s->s.cap && dvec_reserve(&s->s, s->s.n + 1) != 0)
        return RWY_ENOMEM;
    if (RWY_GROW(s->who, s->s.n + 1, s->who_cap) != 0)
        return RWY_ENOMEM;
    size_t i = sched_find(s, t);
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

size_t rwy_sched_count_le(rwy_sched *s, double t)
{
    return sched_find(s, t) - s->head;
}

void rwy_sched_forget(rwy_sched *s, double t)
{
    size_t i = sched_find(s, t);
    if (i <= s->head + 1)
        return;
    s->head = i - 1;
    /* compact once the dead prefix outweighs the live part */
    if (s->head > 1024 && s->head * 2 > s->s.n) {
        size_t live = s->s.n - s->head;
        memmove(s->s.v, s->s.v + s->head, live * sizeof *s->s.v);
        memmove(s->who, s->who + s->head, live * sizeof *s->who);
        s->s.n = live;
        s->hint -= s->head;
        s->head = 0;
    }
}

/* The window between slot i-1 and slot i (i in 0..n) for who; empty when
 * start > end.  The same expressions as rwy_sched_open_as(), so the two
 * agree to the last bit. */
static void window(const rwy_sched *s, size_t i, rwy_lander who, double *start, double *end)
{
    *start = i == s->head ? -INFINITY : s->s.v[i - 1] + rwy_sched_sep(s, s->who[i - 1], who);
    *end = i == s->s.n ? INFINITY : s->s.v[i] - rwy_sched_sep(s, who, s->who[i]);
}

bool rwy_sched_open_as(rwy_sched *s, double x, rwy_lander who)
{
    double start, end;
    window(s, sched_find(s, x), who, &start, &end);
    return start <= x && x <= end;
}

bool rwy_sched_open(rwy_sched *s, double x)
{
    return rwy_sched_open_as(s, x, nobody);
}

double rwy_sched_next_open_as(rwy_sched *s, double x, rwy_lander who)
{
    size_t i = sched_find(s, x);
    for (;; i++) {
        double start, end;
        window(s, i, who, &start, &end);
        if (start <= end && x <= end)
            return start > x ? start : x;
        /* i == n always returns: its window is [S_last + sep, inf). */
    }
}

double rwy_sched_next_open(rwy_sched *s, double x)
{
    return rwy_sched_next_open_as(s, x, nobody);
}
