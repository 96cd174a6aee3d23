/* grow.c: geometric growth of arrays. */
#include "grow.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int rwy_grow(void *pptr, size_t elem, size_t need, size_t *cap)
{
    if (need <= *cap)
        return RWY_OK;
    /* doubling keeps appends amortised O(1); 16 avoids tiny steps */
    size_t c = *cap <= SIZE_MAX / 2 ? 2 * *cap : SIZE_MAX;
    if (c < need)
        c = need;
    if (c < 16)
        c = 16;
    if (elem > 0 && c > SIZE_MAX / elem)
        return RWY_ENOMEM;
    /* the caller's T * read and written as bytes: no aliasing through a
     * void ** that does not point at a void * */
    void *old, *p;
    memcpy(&old, pptr, sizeof old);
    if (!(p = realloc(old, c * elem)))
        return RWY_ENOMEM;
    memcpy(pptr, &p, sizeof p);
    *cap = c;
    return RWY_OK;
}
