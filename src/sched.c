/* sched.c: the landing schedule and the gap rule. */
#include "sched.h"

#include <math.h>

void rwy_sched_init(rwy_sched *s, double tsep)
{
    *s = (rwy_sched){ .tsep = tsep };
}

void rwy_sched_free(rwy_sched *s)
{
    dvec_free(&s->s);
}

void rwy_sched_clear(rwy_sched *s)
{
    s->s.n = 0;
}

int rwy_sched_insert(rwy_sched *s, double t)
{
    return dvec_insert_sorted(&s->s, t);
}

size_t rwy_sched_count_le(const rwy_sched *s, double t)
{
    return dvec_count_le(&s->s, t);
}

/* The window between slot i-1 and slot i (i in 0..n); empty when
 * start > end.  The same expressions as rwy_sched_open(), so the two agree
 * to the last bit. */
static void window(const rwy_sched *s, size_t i, double *start, double *end)
{
    *start = i == 0 ? -INFINITY : s->s.v[i - 1] + s->tsep;
    *end = i == s->s.n ? INFINITY : s->s.v[i] - s->tsep;
}

bool rwy_sched_open(const rwy_sched *s, double x)
{
    double start, end;
    window(s, dvec_count_le(&s->s, x), &start, &end);
    return start <= x && x <= end;
}

double rwy_sched_next_open(const rwy_sched *s, double x)
{
    size_t i = dvec_count_le(&s->s, x);
    for (;; i++) {
        double start, end;
        window(s, i, &start, &end);
        if (start <= end && x <= end)
            return start > x ? start : x;
        /* i == n always returns: its window is [S_last + T_sep, inf). */
    }
}
