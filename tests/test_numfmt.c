/* test_numfmt.c: the CSV number formatter against glibc.
 *
 * rwy_format_double() must print exactly what the reference does: the
 * fewest of 15, 16, 17 digits in %g form that strtod reads back (snprintf
 * and strtod, the slow way).  Compared as strings over 1.8 million doubles:
 * uniform bit patterns of every exponent the tables use and beyond, ratios
 * k/n and sums over n as metrics are, integers, powers of two (the lower
 * half gap), short decimals and their neighbours, and the boundaries of
 * the fast range; the seed is fixed (xoshiro256** keyed by 1).  Every
 * string must also read back as its double.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../src/numfmt.h"
#include "../src/params.h"
#include "../src/rng.h"
#include "testlib.h"

static long compared, differ;

static void check_one(double x)
{
    char a[64], b[64];
    rwy_format_double(x, a, sizeof a);
    rwy_format_double_slow(x, b, sizeof b);
    compared++;
    if (strcmp(a, b) != 0 || (isfinite(x) && strtod(a, NULL) != x)) {
        if (differ++ < 10)
            CHECK(0, "%.17g (%a): '%s', reference '%s'", x, x, a, b);
    }
}

int main(void)
{
    rwy_lib_init();
    gsl_rng *r = rwy_rng_new();
    rwy_rng_key(r, 1, 0, 0);
    /* bit patterns over exponents 2^-40 .. 2^60, signs both */
    for (int i = 0; i < 400000; i++) {
        uint64_t hi = gsl_rng_get(r), lo = gsl_rng_get(r);
        uint64_t mant = (hi << 32 | lo) & ((1ULL << 52) - 1);
        uint64_t ex = (uint64_t)(1023 - 40 + (int)gsl_rng_uniform_int(r, 101));
        uint64_t bits = (uint64_t)(i & 1) << 63 | ex << 52 | mant;
        double x;
        memcpy(&x, &bits, sizeof x);
        check_one(x);
    }
    /* metrics: fractions k/n, means sum/n, rates n 3600 / T */
    for (int i = 0; i < 300000; i++) {
        double n = 1 + (double)gsl_rng_uniform_int(r, 5000);
        double k = (double)gsl_rng_uniform_int(r, (unsigned long)n + 1);
        check_one(k / n);
        check_one(gsl_rng_uniform(r) * 3000 * n / n);
        check_one(k * 3600 / (n * 36));
    }
    /* integers, powers of two, short decimals and their neighbours */
    for (int i = 0; i < 100000; i++) {
        double v = (double)gsl_rng_uniform_int(r, 4000000000UL);
        check_one(v);
        check_one(nextafter(v, INFINITY));
        double d = (double)gsl_rng_uniform_int(r, 100000) / 1000.0;
        check_one(d);
        check_one(nextafter(d, 0));
        check_one(nextafter(d, INFINITY));
    }
    for (int e = -1074; e <= 1023; e++) {
        double p = ldexp(1, e);
        check_one(p);
        check_one(nextafter(p, 0));
        check_one(nextafter(p, INFINITY));
    }
    for (int e = -20; e <= 20; e++) {
        double p = pow(10, e);
        check_one(p);
        check_one(nextafter(p, 0));
        check_one(nextafter(p, INFINITY));
        check_one(-p);
    }
    const double special[] = { 0.0, -0.0, NAN, INFINITY, -INFINITY, 1e-6, 9.99999e-7, 1e14,
                               99999999999999.98, 0.1, 0.2, 0.3, 1.0 / 3, 2.0 / 3, 5e-324,
                               2.2250738585072014e-308, 1.7976931348623157e308, 0.5, 64,
                               38.00366000000027, 416.68967202527455 };
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++)
        check_one(special[i]);
    CHECK(differ == 0, "%ld of %ld doubles printed differently", differ, compared);
    printf("%ld doubles, %ld differ\n", compared, differ);
    gsl_rng_free(r);
    return tl_done();
}
