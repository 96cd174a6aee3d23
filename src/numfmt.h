/* numfmt.h: numbers as the CSV writers print them.
 *
 * rwy_format_double() (declared in params.h) prints x in %g form with the
 * fewest of 15, 16 or 17 significant digits that strtod reads back as x.
 * This module gives the same text without the snprintf/strtod round trips
 * for the numbers tables hold (about 1e-6 to 1e14): the correctly rounded
 * digits and the round-trip test are exact 128-bit integer arithmetic;
 * other numbers go the slow way.  rwy_format_double_slow() is that way, the
 * reference the tests compare with.
 */
#ifndef RWY_NUMFMT_H
#define RWY_NUMFMT_H

#include <stddef.h>

void rwy_format_double_slow(double x, char *buf, size_t n);

#endif
