/* theory.c: `rwycap theory`, the appendix's closed forms over a grid. */
#include "../../src/csv.h"
#include "../../src/pairs.h"
#include "../../src/params.h"
#include "../../src/theory.h"
#include "../cli/outfile.h"
#include "../commands.h"
#include "common.h"

#include <math.h>
#include <string.h>

typedef struct theory_opts {
    rwy_beta_grid grid;
    double tsep;
    rwy_fleet fleet_si, fleet_dw, fleet;
    rwy_wake wake;
    double vref;
    rwy_rot rot;
    double mrs, approach_path, headwind;
    rwy_speeds vapp;
    int separation;
    const char *output;
} theory_opts;

static const char synopsis[] =
    "Writes the appendix's closed forms over a (beta_SI, beta_DW) grid as CSV:\n"
    "beta_max = beta_SI / (1 - exp(-T_sep / (1/beta_SI - T_sep))), the\n"
    "throughput min(beta_max, beta_SI + beta_DW), and the immediate-turn\n"
    "fraction for sparse downwind traffic exp(-L T_sep) / (1 + L T_sep),\n"
    "L = Lambda_SI.  No delays, P_A = 1.  With a mixed fleet or runway\n"
    "occupancy (--fleet-si, --fleet-dw, --fleet, --rot) the same quantities\n"
    "with the pairs' separations: a Markov chain over the straight-in gaps\n"
    "(doc/model.md, \"A mixed fleet and runway occupancy\"), each stream's\n"
    "beta its own 1 / (E[its pair separation] + 1/Lambda), as the other\n"
    "commands read it; per-class speeds over a common path, wind and\n"
    "time-based separation as pairs.h, \"Separation physics\", has them.";

static const rwy_opt theory_options[] = {
    { .kind = RWY_OPT_GROUP, .group = &rwy_beta_grid_group, RWY_AT(theory_opts, grid) },
    { .name = "tsep", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, tsep), .arg = "X",
      .help = "minimum separation T_sep" },
    { .name = "fleet-si", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, fleet_si), .arg = "FLEET",
      .help = "the straight-in stream's wake classes, CLASS=SHARE,..." },
    { .name = "fleet-dw", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, fleet_dw), .arg = "FLEET",
      .help = "the downwind stream's wake classes" },
    { .name = "fleet", .key = "fleet-si", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, fleet),
      .arg = "FLEET", .help = "both streams' classes, where --fleet-si or --fleet-dw gives none" },
    { .name = "vref", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, vref), .arg = "KT",
      .help = "approach speed turning the wake table's nm into seconds" },
    { .name = "rot", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, rot), .arg = "MEAN,SD",
      .help = "runway occupancy, a truncated normal [s], or CLASS=MEAN:SD,..." },
    { .name = "wake", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, wake), .arg = "TABLE",
      .help = "the wake table: paper, icao, recat-eu, or NAME=NM,...;... a row a leader" },
    { .name = "mrs", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, mrs), .arg = "NM",
      .help = "minimum radar separation where the table has no wake minimum" },
    { .name = "vapp", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, vapp), .arg = "SPEEDS",
      .help = "approach airspeeds CLASS=KT,..." },
    { .name = "approach-path", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, approach_path),
      .arg = "NM", .help = "the common approach path" },
    { .name = "headwind", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, headwind), .arg = "KT",
      .help = "headwind on the common path" },
    { .name = "separation", .kind = RWY_OPT_KEY, RWY_AT(theory_opts, separation),
      .arg = "distance|time", .help = "distance- or time-based separation" },
    RWY_OPT_OUTPUT(theory_opts, output, "the CSV"),
};

static void theory_init(void *opts, rwy_setup *s)
{
    rwy_params p;
    rwy_params_default(&p);
    *(theory_opts *)opts = (theory_opts){ .grid = { { 2, 56, 2 }, { 2, 56, 2 } },
                                          .tsep = p.tsep, .vref = p.vref,
                                          .wake = p.wake, .mrs = p.mrs,
                                          .approach_path = p.approach_path };
}

/* The model's parameters the closed forms read. */
static rwy_params theory_params(const theory_opts *o)
{
    rwy_params p;
    rwy_params_default(&p);
    rwy_params_make_ideal(&p);
    p.tsep = o->tsep;
    p.vref = o->vref;
    p.rot = o->rot;
    p.fleet_si = rwy_params_has_fleet(&o->fleet_si) ? o->fleet_si : o->fleet;
    p.fleet_dw = rwy_params_has_fleet(&o->fleet_dw) ? o->fleet_dw : o->fleet;
    p.wake = o->wake;
    p.mrs = o->mrs;
    p.vapp = o->vapp;
    p.approach_path = o->approach_path;
    p.headwind = o->headwind;
    p.separation = (rwy_sepmode)o->separation;
    return p;
}

static int fill(FILE *f, void *ctx, char *err, size_t n)
{
    const theory_opts *o = ctx;
    rwy_params p = theory_params(o);
    fprintf(f, "# rwycap theory: tsep=%g, no delays, P_A = 1", o->tsep);
    static const char *const keys[] = { "fleet-si", "fleet-dw", "vref", "rot", "wake", "mrs",
                                        "vapp", "approach-path", "headwind", "separation" };
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
        int key = rwy_param_key_find(keys[k]);
        /* the paper's keys with a fleet or occupancy, the others when set */
        if (!(rwy_param_keys[key].extension ? rwy_param_key_listed(&p, key)
                                            : rwy_params_pairs(&p)))
            continue;
        char v[RWY_KEY_TEXT];
        rwy_param_key_format(&p, key, v, sizeof v);
        fprintf(f, ", %s=%s", keys[k], v);
    }
    fputs("\nbeta_si,beta_dw,lambda_si,lambda_dw,beta_max,throughput,immediate_sparse\n", f);
    /* counted like the sweep's grid, so the two line up */
    long nsi = (long)((o->grid.si[1] - o->grid.si[0]) / o->grid.si[2] + 1e-9) + 1;
    long ndw = (long)((o->grid.dw[1] - o->grid.dw[0]) / o->grid.dw[2] + 1e-9) + 1;
    /* bm: the appendix's own forms without a fleet, bit for bit */
    bool plain = !rwy_params_pairs(&p);
    double tsep = rwy_params_tsep_eff(&p);
    for (long i = 0; i < nsi; i++) {
        double bsi = o->grid.si[0] + (double)i * o->grid.si[2];
        double lsi = rwy_params_lambda(&p, false, bsi);
        p.lambda_si = lsi;
        /* the pairs' forms depend on Lambda_SI alone: once a row of the grid */
        double bmax = plain ? rwy_theory_beta_max(bsi, tsep) : rwy_theory_beta_max_params(&p);
        double imm = rwy_theory_immediate_sparse_params(&p);
        if (isnan(bmax)) {
            snprintf(err, n, "the pairs' closed forms need a wake table with the "
                             "triangle inequality");
            return -1;
        }
        for (long j = 0; j < ndw; j++) {
            double bdw = o->grid.dw[0] + (double)j * o->grid.dw[2];
            p.lambda_dw = rwy_params_lambda(&p, true, bdw);
            double bound = plain ? rwy_theory_throughput(bsi, bdw, tsep) : fmin(bmax, bsi + bdw);
            const double v[] = { bsi, bdw, lsi, p.lambda_dw, bmax, bound, imm };
            for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
                rwy_csv_num(f, v[k], 0);
                fputc(k + 1 < sizeof v / sizeof v[0] ? ',' : '\n', f);
            }
        }
    }
    return 0;
}

static int theory_exec(const rwy_call *c)
{
    theory_opts fit = *(const theory_opts *)c->opts, *o = &fit;
    rwy_params p = theory_params(o);
    char why[RWY_ERRLEN];
    if (rwy_params_check_forms(&p, why, sizeof why, NULL) != 0) {
        rwy_error(c->name, "--%s", why);
        return RWY_EXIT_USAGE;
    }
    char tri[160];
    if (rwy_params_pairs(&p) && !rwy_theory_pairs_ok(&p, tri, sizeof tri)) {
        rwy_error(c->name, "--%s: these pairs break the triangle inequality the closed forms "
                  "need (%s); rwycap run simulates them", p.vapp.n ? "vapp" : "wake", tri);
        return RWY_EXIT_USAGE;
    }
    rwy_beta_grid_fit(&o->grid, c->parsed, &p);
    double top_si = rwy_params_beta_top(&p, false), top_dw = rwy_params_beta_top(&p, true);
    bool plain = !rwy_params_extended(&p);
    /* a mean over pairs is rounded: clear of it by more than rounding */
    double clear = plain ? 1 : 1 - 1e-9;
    if (o->grid.si[1] >= top_si * clear || o->grid.dw[1] >= top_dw * clear) {
        bool si = o->grid.si[1] >= top_si * clear;
        rwy_error(c->name, "%s: rates must stay below 3600 / %s = %.6g /h",
                  si ? "--grid-si" : "--grid-dw",
                  plain ? "tsep" : si ? "E[straight-in separation]" : "E[downwind separation]",
                  si ? top_si : top_dw);
        return RWY_EXIT_USAGE;
    }
    return rwy_output_write(c->name, "-o", o->output, fill, o);
}

const rwy_cmd rwy_cmd_theory_entry = {
    .name = "theory", .exec = theory_exec,
    .summary = "the appendix's closed forms over a (beta_SI, beta_DW) grid",
    .synopsis = synopsis, RWY_CMD_OPTIONS(theory_options, theory_opts, theory_init),
};
