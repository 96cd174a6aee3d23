/* theory.c: `rwycap theory`, the appendix's closed forms over a grid. */
#include "../../src/csv.h"
#include "../../src/params.h"
#include "../../src/theory.h"
#include "../cli/outfile.h"
#include "../commands.h"
#include "common.h"

typedef struct theory_opts {
    rwy_beta_grid grid;
    double tsep;
    const char *output;
} theory_opts;

static const char synopsis[] =
    "Writes the appendix's closed forms over a (beta_SI, beta_DW) grid as CSV:\n"
    "beta_max = beta_SI / (1 - exp(-T_sep / (1/beta_SI - T_sep))), the\n"
    "throughput min(beta_max, beta_SI + beta_DW), and the immediate-turn\n"
    "fraction for sparse downwind traffic exp(-L T_sep) / (1 + L T_sep),\n"
    "L = Lambda_SI.  No delays, P_A = 1.";

static const rwy_opt theory_options[] = {
    { .kind = RWY_OPT_GROUP, .group = &rwy_beta_grid_group, RWY_AT(theory_opts, grid) },
    { .name = "tsep", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, tsep), .arg = "X",
      .help = "minimum separation T_sep" },
    RWY_OPT_OUTPUT(theory_opts, output, "the CSV"),
};

static void theory_init(void *opts, rwy_setup *s)
{
    rwy_params p;
    rwy_params_default(&p);
    *(theory_opts *)opts = (theory_opts){ .grid = { { 2, 56, 2 }, { 2, 56, 2 } },
                                          .tsep = p.tsep };
}

static int fill(FILE *f, void *ctx, char *err, size_t n)
{
    const theory_opts *o = ctx;
    fprintf(f, "# rwycap theory: tsep=%g, no delays, P_A = 1\n"
               "beta_si,beta_dw,lambda_si,lambda_dw,beta_max,throughput,"
               "immediate_sparse\n", o->tsep);
    /* counted like the sweep's grid, so the two line up */
    long nsi = (long)((o->grid.si[1] - o->grid.si[0]) / o->grid.si[2] + 1e-9) + 1;
    long ndw = (long)((o->grid.dw[1] - o->grid.dw[0]) / o->grid.dw[2] + 1e-9) + 1;
    for (long i = 0; i < nsi; i++)
        for (long j = 0; j < ndw; j++) {
            double bsi = o->grid.si[0] + (double)i * o->grid.si[2];
            double bdw = o->grid.dw[0] + (double)j * o->grid.dw[2];
            double lsi = rwy_lambda_from_beta(bsi, o->tsep);
            const double v[] = { bsi, bdw, lsi, rwy_lambda_from_beta(bdw, o->tsep),
                                 rwy_theory_beta_max(bsi, o->tsep),
                                 rwy_theory_throughput(bsi, bdw, o->tsep),
                                 rwy_theory_immediate_sparse(lsi, o->tsep) };
            for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
                rwy_csv_num(f, v[k], 0);
                fputc(k + 1 < sizeof v / sizeof v[0] ? ',' : '\n', f);
            }
        }
    return 0;
}

static int theory_exec(const rwy_call *c)
{
    const theory_opts *o = c->opts;
    double top = 3600.0 / o->tsep;
    if (o->grid.si[1] >= top || o->grid.dw[1] >= top) {
        rwy_error(c->name, "%s: rates must stay below 3600 / tsep = %g /h",
                  o->grid.si[1] >= top ? "--grid-si" : "--grid-dw", top);
        return RWY_EXIT_USAGE;
    }
    return rwy_output_write(c->name, "-o", o->output, fill, (void *)o);
}

const rwy_cmd rwy_cmd_theory_entry = {
    .name = "theory", .exec = theory_exec,
    .summary = "the appendix's closed forms over a (beta_SI, beta_DW) grid",
    .synopsis = synopsis, RWY_CMD_OPTIONS(theory_options, theory_opts, theory_init),
};
