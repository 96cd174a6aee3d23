/* capacity.c: `rwycap capacity`, the saturation and the practical capacity
 * (src/capacity.h) at the scenario's knobs, or a table of them over modes
 * and P_A. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../../src/capacity.h"
#include "../../src/csv.h"
#include "../../src/theory.h"
#include "../../src/replicate.h"
#include "../cli/outfile.h"
#include "../cli/report.h"
#include "../commands.h"
#include "common.h"

typedef struct capacity_opts {
    const char *output;
    rwy_format format;
    unsigned threads;
    double delay, mix;
    unsigned batches;
    double pa[16];
    size_t n_pa;
    rwy_mode_list modes;
} capacity_opts;

static const char synopsis[] =
    "The runway's capacities at the scenario's knobs and straight-in rate:\n"
    "the saturation capacity (throughput with the downwind stream saturated)\n"
    "and the practical capacity (the throughput at which the mean delay per\n"
    "arrival reaches --delay as the downwind demand grows), each with its\n"
    "95% half-width.";

static const rwy_opt capacity_options[] = {
    RWY_OPT_OUTPUT(capacity_opts, output, "the report"),
    { .name = "format", .kind = RWY_OPT_ENUM, RWY_AT(capacity_opts, format),
      .words = RWY_WORDS("text", "json", "csv"), .help = "report format" },
    { .name = "delay", .kind = RWY_OPT_REAL, RWY_AT(capacity_opts, delay), .arg = "S",
      .range = { 0, 36000, true, false }, .unit = "s",
      .help = "the practical capacity's mean delay per arrival (straight-in ones with "
              "zero delay)" },
    { .name = "mix", .kind = RWY_OPT_REAL, RWY_AT(capacity_opts, mix), .arg = "R",
      .range = { 0, 100, true, false }, .def = "none: beta_SI stays",
      .help = "search along beta_DW = R beta_SI instead of at the scenario's beta_SI" },
    { .name = "batches", .kind = RWY_OPT_UINT, RWY_AT(capacity_opts, batches), .arg = "K",
      .min = 2, .max = 64,
      .help = "independent searches, each on reps / K replications, for the practical "
              "capacity's interval" },
    { .name = "sweep-pa", .kind = RWY_OPT_LIST, RWY_LIST_AT(capacity_opts, pa, n_pa),
      .arg = "LIST", .key = "pa", .distinct = true, .def = "the scenario's P_A",
      .help = "a row per P_A" },
    { .name = "modes", .kind = RWY_OPT_CUSTOM, RWY_AT(capacity_opts, modes), .arg = "LIST",
      .parse = rwy_modes_parse, .format = rwy_modes_format, .def = "the scenario's mode",
      .help = "a row per mode: voice, datalink or both" },
    { .name = "threads", .kind = RWY_OPT_UINT, RWY_AT(capacity_opts, threads), .arg = "N",
      .min = 1, .max = 1024, .def = "the online processors",
      .help = "worker threads; results do not depend on it" },
};

static void capacity_init(void *opts, rwy_setup *s)
{
    capacity_opts *o = opts;
    o->format = RWY_FMT_TEXT;
    o->threads = rwy_online_cpus();
    o->delay = 240;
    o->batches = 5;
}

typedef struct row {
    rwy_mode mode;
    double pa;
    rwy_capacity c;
} row;

static void json_row(FILE *f, const row *r, const capacity_opts *o, double bmax)
{
    fprintf(f, "{\"mode\": \"%s\", \"pa\": %.10g, \"delay_s\": %.10g, ", rwy_mode_name(r->mode),
            r->pa, o->delay);
    fprintf(f, "\"saturation\": {\"mean\": %.10g, \"ci95\": %.10g, \"reps\": %llu}, ",
            r->c.saturation.mean, isfinite(r->c.saturation.ci95) ? r->c.saturation.ci95 : 0,
            (unsigned long long)r->c.saturation.n);
    fprintf(f, "\"practical\": {\"mean\": %.10g, \"ci95\": %.10g, \"reached\": %s}, ",
            r->c.practical, isfinite(r->c.practical_ci95) ? r->c.practical_ci95 : 0,
            r->c.reached ? "true" : "false");
    /* the downwind-only delay is undefined when no downwind aircraft came */
    fprintf(f, "\"at\": {\"beta_si\": %.10g, \"beta_dw\": %.10g, \"delay_all_s\": %.10g, "
               "\"delay_downwind_s\": ", r->c.beta_si, r->c.beta_dw, r->c.delay_all);
    if (isfinite(r->c.delay_dw))
        fprintf(f, "%.10g}, ", r->c.delay_dw);
    else
        fputs("null}, ", f);
    fputs("\"beta_max_ideal\": ", f);
    if (isfinite(bmax))
        fprintf(f, "%.10g}", bmax);
    else
        fputs("null}", f);
}

static int write_rows(FILE *f, const row *v, size_t n, const capacity_opts *o,
                      const rwy_setup *s)
{
    /* the saturation capacity's closed form in the appendix's setting
     * (no delays, P_A = 1), with the scenario's fleet and occupancy */
    double bmax = rwy_theory_beta_max_params(&s->p);
    if (o->format == RWY_FMT_JSON) {
        /* one object for one row, an array for a table */
        if (n > 1)
            fputs("[\n", f);
        for (size_t i = 0; i < n; i++) {
            json_row(f, &v[i], o, bmax);
            fputs(i + 1 < n ? ",\n" : "\n", f);
        }
        if (n > 1)
            fputs("]\n", f);
    } else if (o->format == RWY_FMT_CSV) {
        fputs("mode,pa,delay_s,saturation_mean,saturation_ci95,practical_mean,practical_ci95,"
              "reached,beta_si,beta_dw,delay_all_s,delay_downwind_s,beta_max_ideal\n", f);
        for (size_t i = 0; i < n; i++) {
            fprintf(f, "%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%.10g,%.10g,%.10g,",
                    rwy_mode_name(v[i].mode), v[i].pa, o->delay, v[i].c.saturation.mean,
                    v[i].c.saturation.ci95, v[i].c.practical, v[i].c.practical_ci95,
                    v[i].c.reached, v[i].c.beta_si, v[i].c.beta_dw, v[i].c.delay_all);
            rwy_csv_num(f, v[i].c.delay_dw, 0);   /* empty when undefined */
            fputc(',', f);
            rwy_csv_num(f, bmax, 0);
            fputc('\n', f);
        }
    } else {
        fprintf(f, "rwycap capacity: %llu replications of %g s a point, %u batches, seed %llu; "
                   "practical at %g s mean delay per arrival%s\n\n",
                (unsigned long long)s->reps, s->p.horizon, o->batches,
                (unsigned long long)s->seed, o->delay,
                o->mix > 0 ? " along beta_DW = mix beta_SI" : " at the scenario's beta_SI");
        fprintf(f, "  %-8s %5s  %18s  %18s  %s\n", "mode", "P_A", "saturation [ac/h]",
                "practical [ac/h]", "at beta_SI, beta_DW; downwind delay");
        for (size_t i = 0; i < n; i++) {
            char dd[32];
            if (isfinite(v[i].c.delay_dw))
                snprintf(dd, sizeof dd, "%.0f s", v[i].c.delay_dw);
            else
                snprintf(dd, sizeof dd, "- (no downwind merge)");
            fprintf(f, "  %-8s %5g  %9.2f +- %5.2f  %9.2f +- %5.2f  %.1f, %.1f /h; %s%s\n",
                    rwy_mode_name(v[i].mode), v[i].pa, v[i].c.saturation.mean,
                    v[i].c.saturation.ci95, v[i].c.practical, v[i].c.practical_ci95,
                    v[i].c.beta_si, v[i].c.beta_dw, dd,
                    v[i].c.reached ? "" : " (target not reached: at the largest demand)");
        }
        char why[160] = "";
        if (isfinite(bmax))
            fprintf(f, "\n  closed form (no delays, P_A = 1): beta_max %.2f /h\n", bmax);
        else if (!rwy_theory_pairs_ok(&s->p, why, sizeof why))
            fprintf(f, "\n  closed form (no delays, P_A = 1): beta_max n/a: these pairs break "
                       "the triangle inequality its argument needs (%s)\n", why);
    }
    return ferror(f) ? RWY_EIO : 0;
}

static int capacity_exec(const rwy_call *c)
{
    const capacity_opts *o = c->opts;
    const rwy_setup *s = c->s;
    rwy_mode_list modes = o->modes;
    if (!rwy_parsed_given(c->parsed, "modes"))
        modes = (rwy_mode_list){ 1, { s->p.mode } };
    double pa[16];
    size_t npa = o->n_pa;
    if (rwy_parsed_given(c->parsed, "sweep-pa"))
        memcpy(pa, o->pa, sizeof pa);
    else
        pa[0] = s->p.pa, npa = 1;
    if (s->reps < o->batches) {
        rwy_error(c->name, "--reps: %llu, fewer than --batches %u; each batch needs a "
                  "replication at least", (unsigned long long)s->reps, o->batches);
        return RWY_EXIT_USAGE;
    }
    if (!isfinite(s->p.horizon)) {
        rwy_error(c->name, "--horizon: replications need a finite horizon");
        return RWY_EXIT_USAGE;
    }
    rwy_outputs out;
    FILE *report;
    const rwy_output_req req[] = { { "-o", o->output, &report, true } };
    rwy_outputs_init(&out, c->name);
    int status = rwy_outputs_open_all(&out, req, 1);
    if (status != RWY_EXIT_OK)
        return status;
    row v[32];
    size_t n = 0;
    char err[RWY_ERRLEN] = "";
    int rc = 0;
    for (size_t m = 0; rc == 0 && m < modes.n; m++)
        for (size_t k = 0; rc == 0 && k < npa; k++) {
            rwy_capacity_spec spec = { .p = s->p, .engine = s->engine, .seed = s->seed,
                                       .reps = s->reps, .threads = o->threads,
                                       .delay = o->delay, .mix = o->mix,
                                       .batches = o->batches };
            spec.p.mode = modes.v[m];
            spec.p.pa = pa[k];
            v[n] = (row){ .mode = modes.v[m], .pa = pa[k] };
            rc = rwy_capacity_compute(&spec, &v[n].c, err, sizeof err);
            n++;
        }
    if (rc == 0 && (rc = write_rows(report, v, n, o, s)) != 0)
        snprintf(err, sizeof err, "%s: write error", o->output ? o->output : "standard output");
    return rwy_outputs_end(&out, rc, err);
}

const rwy_cmd rwy_cmd_capacity_entry = {
    .name = "capacity", .exec = capacity_exec,
    .summary = "saturation and practical capacity (FAA, mean delay per arrival) with intervals",
    .synopsis = synopsis, RWY_CMD_OPTIONS(capacity_options, capacity_opts, capacity_init),
    .scenario = true,
};
