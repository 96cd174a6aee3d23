/* common.c: options several commands share. */
#include "common.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../../src/pairs.h"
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

void rwy_beta_grid_fit(rwy_beta_grid *g, const rwy_parsed *parsed, const rwy_params *p)
{
    static const char *const names[2] = { "grid-si", "grid-dw" };
    double *axis[2] = { g->si, g->dw };
    for (int k = 0; k < 2; k++) {
        /* clear of the ceiling by more than rounding: a value at it has an
         * unbounded Lambda */
        double top = rwy_params_beta_top(p, k == 1) * (1 - 1e-9), *a = axis[k];
        if (rwy_parsed_given(parsed, names[k]) || !(a[1] >= top) || !(a[0] < top))
            continue;
        /* the last value lo + i step below the ceiling */
        double i = floor((top - a[0]) / a[2] + 1e-9);
        while (i > 0 && a[0] + i * a[2] >= top)
            i--;
        a[1] = a[0] + i * a[2];
    }
}

int rwy_modes_parse(void *field, const char *a, char *err, size_t n)
{
    rwy_mode_list *m = field, got = { 0 };
    char buf[64];
    snprintf(buf, sizeof buf, "%s", a);
    for (char *tok = buf, *next; tok; tok = next) {
        if ((next = strchr(tok, ',')))
            *next++ = '\0';
        rwy_mode mode;
        if (strcmp(tok, "voice") == 0)
            mode = RWY_MODE_VOICE;
        else if (strcmp(tok, "datalink") == 0)
            mode = RWY_MODE_DATALINK;
        else {
            snprintf(err, n, "'%s' is not a mode; allowed voice and datalink, one or both, "
                     "comma-separated", tok);
            return -1;
        }
        if (got.n == 2 || (got.n == 1 && got.v[0] == mode)) {
            snprintf(err, n, "'%s' names a mode twice", a);
            return -1;
        }
        got.v[got.n++] = mode;
    }
    if (got.n == 0) {
        snprintf(err, n, "'%s' names no mode", a);
        return -1;
    }
    *m = got;
    return 0;
}

void rwy_modes_format(const void *field, char *buf, size_t n)
{
    const rwy_mode_list *m = field;
    snprintf(buf, n, "%s%s%s", rwy_mode_name(m->v[0]), m->n > 1 ? "," : "",
             m->n > 1 ? rwy_mode_name(m->v[1]) : "");
}
