/* grow.h: room for one more element, in the spirit of git's ALLOC_GROW but
 * returning an error instead of dying.
 *
 *     if (RWY_GROW(v->items, v->n + 1, v->cap) != 0)
 *         return RWY_ENOMEM;
 *     v->items[v->n++] = x;
 *
 * The array and its capacity (in elements, a size_t) belong to the caller;
 * a NULL array of capacity 0 is an empty one.
 */
#ifndef RWY_GROW_H
#define RWY_GROW_H

#include <stddef.h>

#include "error.h"

/* When need > *cap, reallocates the array *pptr (a T ** passed as void *)
 * of elem-byte elements to max(need, 2 *cap, 16) elements.  0, or
 * RWY_ENOMEM (also when the size would overflow) with *pptr and *cap
 * unchanged. */
int rwy_grow(void *pptr, size_t elem, size_t need, size_t *cap);

#define RWY_GROW(ptr, need, cap) rwy_grow(&(ptr), sizeof *(ptr), (need), &(cap))

#endif
