/* hypot.h: the planner's horizontal distance, inline.
 *
 * atc_hypot(x, y) is hypot(x, y) to the bit as glibc (2.35 on) computes
 * it: Borges (2019), "An improved algorithm for hypot(a, b)", the rounded
 * square root corrected by one Newton step from the squares' residual,
 * without fma, in glibc's order of operations.  Where a square could
 * over- or underflow (a leg beyond 2^511, or below 2^-459 and not
 * negligible), and for infinities and NaN, it is the library's.  The
 * planner asks for a distance some 10^8 times a case study; without the
 * call and its range checks that is a sixth of its time less, and every
 * C library gives the same plans.  tests/test_cache.c checks it against
 * hypot() bit for bit.
 */
#ifndef ATC_HYPOT_H
#define ATC_HYPOT_H

#include <math.h>

static inline double atc_hypot(double x, double y)
{
    double ax = fabs(x), ay = fabs(y);
    if (ax < ay) {
        double t = ax;
        ax = ay;
        ay = t;
    }
    if (!(ax <= 0x1p511))
        return hypot(x, y);
    if (ay < 0x1p-459) {
        /* a leg of 0: points in line are common */
        if (ax >= ay * 0x1p54)
            return ax + ay;
        return hypot(x, y);
    }
    if (ay <= ax * 0x1p-54)
        return ax + ay;
    double h = sqrt(ax * ax + ay * ay), t1, t2;
    if (h <= 2.0 * ay) {
        double d = h - ay;
        t1 = ax * (2.0 * d - ax);
        t2 = (d - 2.0 * (ax - ay)) * d;
    } else {
        double d = h - ax;
        t1 = 2.0 * d * (ax - 2.0 * ay);
        t2 = (4.0 * d - ay) * ay + d * d;
    }
    return h - (t1 + t2) / (2.0 * h);
}

#endif
