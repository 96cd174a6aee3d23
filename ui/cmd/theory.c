/* theory.c: `rwycap theory`, the appendix's closed forms over a grid. */
#include "../../src/csv.h"
#include "../../src/params.h"
#include "../../src/theory.h"
#include "../cli/outfile.h"
#include "../commands.h"
#include "common.h"

typedef struct theory_opts {
    double si[3], dw[3];
    double tsep;
    const char *output;
} theory_opts;

static const rwy_opt theory_options[] = {
    { .name = "grid-si", .kind = RWY_OPT_CUSTOM, RWY_AT(theory_opts, si),
      .arg = "LO,HI,STEP", .parse = rwy_opt_parse_grid, .format = rwy_opt_format_grid,
      .help = "beta_SI values per hour" },
    { .name = "grid-dw", .kind = RWY_OPT_CUSTOM, RWY_AT(theory_opts, dw),
      .arg = "LO,HI,STEP", .parse = rwy_opt_parse_grid, .format = rwy_opt_format_grid,
      .help = "beta_DW values per hour" },
    { .name = "tsep", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, tsep), .arg = "X",
      .help = "minimum separation T_sep" },
    { .name = "output", .short_name = 'o', .kind = RWY_OPT_PATH,
      RWY_AT(theory_opts, output), .arg = "FILE", .io = RWY_IO_OUT | RWY_IO_STDIO_DEFAULT,
      .help = "write the CSV to FILE" },
};

static void theory_init(void *opts, rwy_setup *s)
{
    rwy_params p;
    rwy_params_default(&p);
    *(theory_opts *)opts = (theory_opts){ .si = { 2, 56, 2 }, .dw = { 2, 56, 2 },
                                          .tsep = p.tsep };
}

static int fill(FILE *f, void *ctx, char *err, size_t n)
{
    const theory_opts *o = ctx;
    fprintf(f, "# rwycap theory: tsep=%g, no delays, P_A = 1\n"
               "beta_si,beta_dw,lambda_si,lambda_dw,beta_max,throughput,"
               "immediate_sparse\n", o->tsep);
    /* counted like the sweep's grid, so the two line up */
    long nsi = (long)((o->si[1] - o->si[0]) / o->si[2] + 1e-9) + 1;
    long ndw = (long)((o->dw[1] - o->dw[0]) / o->dw[2] + 1e-9) + 1;
    for (long i = 0; i < nsi; i++)
        for (long j = 0; j < ndw; j++) {
            double bsi = o->si[0] + (double)i * o->si[2];
            double bdw = o->dw[0] + (double)j * o->dw[2];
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
    if (o->si[1] >= top || o->dw[1] >= top) {
        rwy_error(c->name, "%s: rates must stay below 3600 / tsep = %g /h",
                  o->si[1] >= top ? "--grid-si" : "--grid-dw", top);
        return RWY_EXIT_USAGE;
    }
    return rwy_output_write(c->name, "-o", o->output, fill, (void *)o);
}

const rwy_cmd rwy_cmd_theory_entry = {
    .name = "theory",
    .summary = "the appendix's closed forms over a (beta_SI, beta_DW) grid",
    .synopsis =
        "Writes the appendix's closed forms over a (beta_SI, beta_DW) grid as CSV:\n"
        "beta_max = beta_SI / (1 - exp(-T_sep / (1/beta_SI - T_sep))), the\n"
        "throughput min(beta_max, beta_SI + beta_DW), and the immediate-turn\n"
        "fraction for sparse downwind traffic exp(-L T_sep) / (1 + L T_sep),\n"
        "L = Lambda_SI.  No delays, P_A = 1.",
    .opts = theory_options, .n_opts = RWY_NOPTS(theory_options),
    .opts_size = sizeof(theory_opts), .init = theory_init,
    .exec = theory_exec,
};
