/* dvec.h: a growable array of doubles, private to the model library.
 * The owner of a dvec owns its buffer; dvec_free() releases it.  The
 * functions that grow it return 0 or RWY_ENOMEM (error.h), leaving the
 * vector unchanged then. */
#ifndef RWY_DVEC_H
#define RWY_DVEC_H

#include <stddef.h>

#include "error.h"

typedef struct dvec {
    double *v;
    size_t n, cap;
} dvec;

/* Room for at least cap elements. */
int dvec_reserve(dvec *d, size_t cap);
int dvec_push(dvec *d, double x);
/* Inserts x keeping an ascending vector ascending; equal values go after
 * existing ones.  Scans from the end: insertions here land near the end. */
int dvec_insert_sorted(dvec *d, double x);
/* Number of elements <= x in an ascending vector. */
size_t dvec_count_le(const dvec *d, double x);
void dvec_free(dvec *d);

#endif
