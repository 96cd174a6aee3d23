/* cmd_theory.c: `rwycap theory`, the appendix's closed forms over a grid. */
#include <string.h>

#include "../src/params.h"
#include "../src/theory.h"
#include "commands.h"
#include "options.h"
#include "outfile.h"

typedef struct theory_opts {
    double si[3], dw[3];
    double tsep;
    const char *output;
} theory_opts;

static int set_grid_si(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_grid(a, ((theory_opts *)ctx)->si, err, n);
}

static int set_grid_dw(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_grid(a, ((theory_opts *)ctx)->dw, err, n);
}

static int set_tsep(void *ctx, const char *a, char *err, size_t n)
{
    double v;
    if (rwy_parse_double(a, &v) != 0 || !(v > 0)) {
        snprintf(err, n, "'%s' is not a positive number of seconds", a);
        return -1;
    }
    ((theory_opts *)ctx)->tsep = v;
    return 0;
}

static int set_output(void *ctx, const char *a, char *err, size_t n)
{
    ((theory_opts *)ctx)->output = a;
    return 0;
}

static const rwy_opt theory_options[] = {
    { .name = "grid-si", .arg = "LO,HI,STEP", .set = set_grid_si,
      .help = "beta_SI values per hour (default: 2,56,2)" },
    { .name = "grid-dw", .arg = "LO,HI,STEP", .set = set_grid_dw,
      .help = "beta_DW values per hour (default: 2,56,2)" },
    { .name = "tsep", .arg = "X", .set = set_tsep,
      .help = "minimum separation T_sep in seconds (default: 64)" },
    { .name = "output", .short_name = 'o', .arg = "FILE", .set = set_output,
      .help = "write the CSV to FILE (default: standard output)" },
};

static const char synopsis[] =
    "Writes the appendix's closed forms over a (beta_SI, beta_DW) grid as CSV:\n"
    "beta_max = beta_SI / (1 - exp(-T_sep / (1/beta_SI - T_sep))), the\n"
    "throughput min(beta_max, beta_SI + beta_DW), and the immediate-turn\n"
    "fraction for sparse downwind traffic exp(-L T_sep) / (1 + L T_sep),\n"
    "L = Lambda_SI.  No delays, P_A = 1.";

static void put(FILE *f, double x, char sep)
{
    char buf[40];
    rwy_format_double(x, buf, sizeof buf);
    fprintf(f, "%s%c", buf, sep);
}

int cmd_theory(int argc, char **argv)
{
    theory_opts o = { .si = { 2, 56, 2 }, .dw = { 2, 56, 2 }, .tsep = 64 };
    static const rwy_cmd_spec spec = {
        .synopsis = synopsis, .opts = theory_options,
        .n_opts = sizeof theory_options / sizeof theory_options[0],
    };
    int rc = rwy_cmd_parse(argc, argv, &spec, &o, NULL, NULL);
    if (rc < 0)
        return RWY_EXIT_OK;
    if (rc != RWY_EXIT_OK)
        return rc;
    double top = 3600.0 / o.tsep;
    if (o.si[1] >= top || o.dw[1] >= top) {
        rwy_error(argv[0], "%s: rates must stay below 3600 / tsep = %g /h",
                  o.si[1] >= top ? "--grid-si" : "--grid-dw", top);
        return RWY_EXIT_USAGE;
    }
    rwy_outfile out;
    char err[512];
    if (rwy_outfile_open(&out, o.output, err, sizeof err) != 0) {
        rwy_error(argv[0], "-o %s", err);
        return RWY_EXIT_USAGE;
    }
    FILE *f = out.f;
    fprintf(f, "# rwycap theory: tsep=%g, no delays, P_A = 1\n"
               "beta_si,beta_dw,lambda_si,lambda_dw,beta_max,throughput,"
               "immediate_sparse\n", o.tsep);
    /* counted like the sweep's grid, so the two line up */
    long nsi = (long)((o.si[1] - o.si[0]) / o.si[2] + 1e-9) + 1;
    long ndw = (long)((o.dw[1] - o.dw[0]) / o.dw[2] + 1e-9) + 1;
    for (long i = 0; i < nsi; i++)
        for (long j = 0; j < ndw; j++) {
            double bsi = o.si[0] + (double)i * o.si[2];
            double bdw = o.dw[0] + (double)j * o.dw[2];
            double lsi = rwy_lambda_from_beta(bsi, o.tsep);
            put(f, bsi, ',');
            put(f, bdw, ',');
            put(f, lsi, ',');
            put(f, rwy_lambda_from_beta(bdw, o.tsep), ',');
            put(f, rwy_theory_beta_max(bsi, o.tsep), ',');
            put(f, rwy_theory_throughput(bsi, bdw, o.tsep), ',');
            put(f, rwy_theory_immediate_sparse(lsi, o.tsep), '\n');
        }
    if (ferror(f) || rwy_outfile_commit(&out, err, sizeof err) != 0) {
        rwy_error(argv[0], "-o %s", ferror(f) ? "write error" : err);
        rwy_outfile_abort(&out);
        return RWY_EXIT_FAIL;
    }
    return RWY_EXIT_OK;
}
