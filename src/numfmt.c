/* numfmt.c: shortest round-trip %g text, by integer arithmetic. */
#include "numfmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "params.h"

typedef unsigned __int128 u128;

void rwy_format_double_slow(double x, char *buf, size_t n)
{
    if (isnan(x)) {
        snprintf(buf, n, "nan");
        return;
    }
    if (isinf(x)) {
        snprintf(buf, n, x > 0 ? "inf" : "-inf");
        return;
    }
    /* Most values read back at 15 digits; 17 always do. */
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, n, "%.*g", prec, x);
        if (strtod(buf, NULL) == x)
            return;
    }
}

/* 10^0 .. 10^23 */
static const u128 p10_table[24] = {
    (u128)1ULL,
    (u128)10ULL,
    (u128)100ULL,
    (u128)1000ULL,
    (u128)10000ULL,
    (u128)100000ULL,
    (u128)1000000ULL,
    (u128)10000000ULL,
    (u128)100000000ULL,
    (u128)1000000000ULL,
    (u128)10000000000ULL,
    (u128)100000000000ULL,
    (u128)1000000000000ULL,
    (u128)10000000000000ULL,
    (u128)100000000000000ULL,
    (u128)1000000000000000ULL,
    (u128)10000000000000000ULL,
    (u128)100000000000000000ULL,
    (u128)1000000000000000000ULL,
    (u128)10000000000000000000ULL,
    (u128)10000000000000000000ULL * 10ULL,
    (u128)10000000000000000000ULL * 100ULL,
    (u128)10000000000000000000ULL * 1000ULL,
    (u128)10000000000000000000ULL * 10000ULL,
};

/* Whether m 2^-s >= 10^k, exactly (0 <= s <= 70, -22 <= k <= 16). */
static int at_least_pow10(uint64_t m, int s, int k)
{
    if (k >= 0)
        return ((u128)m) >= (p10_table[k] << s);
    return (u128)m * p10_table[-k] >= ((u128)1 << s);
}

/* D (prec digits, no leading zero) times 10^(X - prec + 1) as %.{prec}g
 * prints it: trailing zeros dropped, exponent form when X < -4 or X >=
 * prec. */
static void emit(char *out, size_t n, int neg, uint64_t d, int prec, int x)
{
    char dig[24];
    for (int i = prec - 1; i >= 0; i--) {
        dig[i] = (char)('0' + d % 10);
        d /= 10;
    }
    int nd = prec;
    while (nd > 1 && dig[nd - 1] == '0')
        nd--;
    char b[48];
    size_t k = 0;
    if (neg)
        b[k++] = '-';
    if (x < -4 || x >= prec) {
        b[k++] = dig[0];
        if (nd > 1) {
            b[k++] = '.';
            memcpy(b + k, dig + 1, (size_t)nd - 1);
            k += (size_t)nd - 1;
        }
        b[k++] = 'e';
        b[k++] = x < 0 ? '-' : '+';
        int ax = abs(x);
        if (ax >= 100)
            b[k++] = (char)('0' + ax / 100);
        b[k++] = (char)('0' + ax / 10 % 10);
        b[k++] = (char)('0' + ax % 10);
    } else if (x < 0) {
        b[k++] = '0';
        b[k++] = '.';
        for (int i = 0; i < -x - 1; i++)
            b[k++] = '0';
        memcpy(b + k, dig, (size_t)nd);
        k += (size_t)nd;
    } else {
        int ni = x + 1;   /* digits before the point */
        for (int i = 0; i < ni; i++)
            b[k++] = i < nd ? dig[i] : '0';
        if (nd > ni) {
            b[k++] = '.';
            memcpy(b + k, dig + ni, (size_t)(nd - ni));
            k += (size_t)(nd - ni);
        }
    }
    if (n == 0)
        return;
    k = k < n - 1 ? k : n - 1;
    memcpy(out, b, k);
    out[k] = '\0';
}

/* The fast way, for normal |x| = m 2^-s with 1 <= s <= 70 and decimal
 * exponent -6 <= E <= 13; 0 when x is outside it. */
static int format_fast(double x, char *out, size_t n)
{
    int neg = signbit(x) != 0;
    double ax = fabs(x);
    uint64_t bits;
    memcpy(&bits, &ax, sizeof bits);
    int be = (int)(bits >> 52);
    if (be == 0 || be == 0x7ff)
        return 0;            /* zero, subnormal, inf, nan */
    uint64_t m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
    int s = 1075 - be;       /* ax = m 2^-s */
    if (s < 1 || s > 70)
        return 0;
    /* the decimal exponent from the binary one (log10 2 = 0.30103 ...),
     * then settled exactly: it may be one too small */
    int e = (int)floor((double)(52 - s) * 0.30102999566398120);
    if (e < -8 || e > 14)
        return 0;
    if (at_least_pow10(m, s, e + 1))
        e++;
    if (at_least_pow10(m, s, e + 1) || !at_least_pow10(m, s, e))
        return 0;
    if (e < -6 || e > 13)
        return 0;
    /* the rounding interval: half the gap to each neighbour, the lower one
     * half as wide at a power of two; its ends read back as x when m is
     * even (ties to even) */
    bool pow2 = m == (1ULL << 52);
    for (int prec = 15; prec <= 17; prec++) {
        int j = prec - 1 - e;              /* 0 <= j <= 22 */
        u128 p10 = p10_table[j];
        u128 num = (u128)m * p10;          /* x 10^j 2^s, < 2^127 */
        uint64_t d = (uint64_t)(num >> s);
        u128 rem = num & (((u128)1 << s) - 1), half = (u128)1 << (s - 1);
        if (rem > half || (rem == half && (d & 1)))
            d++;
        /* |d 10^-j - x| against the half gap, times 2^(s+1) 10^j */
        u128 a = (u128)d << (s + 1), b = num << 1;
        bool below = a < b;
        u128 diff = below ? b - a : a - b;
        bool ok;
        if (diff > p10)
            ok = false;
        else if (below && pow2)
            ok = 2 * diff < p10 || (2 * diff == p10 && !(m & 1));
        else
            ok = diff < p10 || (diff == p10 && !(m & 1));
        if (!ok)
            continue;
        int xe = e;
        uint64_t top = (uint64_t)p10_table[prec];
        if (d == top) {          /* rounded up to the next power of ten */
            d = top / 10;
            xe++;
        }
        emit(out, n, neg, d, prec, xe);
        return 1;
    }
    return 0;
}

void rwy_format_double(double x, char *buf, size_t n)
{
    if (!format_fast(x, buf, n))
        rwy_format_double_slow(x, buf, n);
}
