/* common.c: options several commands share. */
#include "common.h"

#include <stdio.h>
#include <string.h>

#include "../../src/params.h"
#include "../cli/opt.h"

static int parse_grid(void *field, const char *arg, char *err, size_t errlen)
{
    double g[3];
    size_t k;
    if (rwy_parse_list(arg, g, 3, &k, err, errlen) != 0 || k != 3 || !(g[0] > 0) ||
        !(g[1] >= g[0]) || !(g[2] > 0)) {
        snprintf(err, errlen, "'%s' is not a grid LO,HI,STEP with 0 < LO <= HI "
                 "and STEP > 0 (per hour)", arg);
        return -1;
    }
    if ((g[1] - g[0]) / g[2] >= RWY_GRID_MAX_VALUES) {
        snprintf(err, errlen, "'%s' has more than %d values; allowed (HI - LO) / STEP "
                 "< %d", arg, RWY_GRID_MAX_VALUES, RWY_GRID_MAX_VALUES);
        return -1;
    }
    memcpy(field, g, sizeof g);
    return 0;
}

static void format_grid(const void *field, char *buf, size_t n)
{
    double g[3];
    char a[3][32];
    memcpy(g, field, sizeof g);
    for (int i = 0; i < 3; i++)
        rwy_format_double(g[i], a[i], sizeof a[i]);
    snprintf(buf, n, "%s,%s,%s", a[0], a[1], a[2]);
}

static const rwy_opt grid_opts[] = {
    { .name = "grid-si", .kind = RWY_OPT_CUSTOM, RWY_AT(rwy_beta_grid, si),
      .arg = "LO,HI,STEP", .parse = parse_grid, .format = format_grid,
      .help = "the grid's beta_SI values per hour" },
    { .name = "grid-dw", .kind = RWY_OPT_CUSTOM, RWY_AT(rwy_beta_grid, dw),
      .arg = "LO,HI,STEP", .parse = parse_grid, .format = format_grid,
      .help = "the grid's beta_DW values per hour" },
};
const rwy_opt_group rwy_beta_grid_group = { grid_opts, RWY_NOPTS(grid_opts) };
