/* common.c: option values several commands share. */
#include "common.h"

#include <stdio.h>
#include <string.h>

#include "../../src/params.h"
#include "../cli/opt.h"

int rwy_opt_parse_grid(void *field, const char *arg, char *err, size_t errlen)
{
    double g[3];
    size_t k;
    if (rwy_parse_list(arg, g, 3, &k, err, errlen) != 0 || k != 3 || !(g[0] > 0) ||
        !(g[1] >= g[0]) || !(g[2] > 0)) {
        snprintf(err, errlen, "'%s' is not a grid LO,HI,STEP with 0 < LO <= HI "
                 "and STEP > 0 (per hour)", arg);
        return -1;
    }
    memcpy(field, g, sizeof g);
    return 0;
}

void rwy_opt_format_grid(const void *field, char *buf, size_t n)
{
    double g[3];
    char a[3][32];
    memcpy(g, field, sizeof g);
    for (int i = 0; i < 3; i++)
        rwy_format_double(g[i], a[i], sizeof a[i]);
    snprintf(buf, n, "%s,%s,%s", a[0], a[1], a[2]);
}
