/* dvec.c: a growable array of doubles. */
#include "dvec.h"

#include <stdlib.h>
#include <string.h>

#include "grow.h"

int dvec_reserve(dvec *d, size_t cap)
{
    return RWY_GROW(d->v, cap, d->cap);
}

int dvec_push(dvec *d, double x)
{
    if (d->n == d->cap && dvec_reserve(d, d->n + 1) != 0)
        return RWY_ENOMEM;
    d->v[d->n++] = x;
    return 0;
}

int dvec_insert_sorted(dvec *d, double x)
{
    if (d->n == d->cap && dvec_reserve(d, d->n + 1) != 0)
        return RWY_ENOMEM;
    size_t i = d->n;
    while (i > 0 && d->v[i - 1] > x)
        i--;
    memmove(d->v + i + 1, d->v + i, (d->n - i) * sizeof *d->v);
    d->v[i] = x;
    d->n++;
    return 0;
}

size_t dvec_count_le(const dvec *d, double x)
{
    size_t lo = 0, hi = d->n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (d->v[mid] <= x)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

void dvec_free(dvec *d)
{
    free(d->v);
    *d = (dvec){ 0 };
}
