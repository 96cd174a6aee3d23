/* atc_eval.c: `rwycap atc eval`, the planner against the demonstrations,
 * group by group. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../src/atc/eval.h"
#include "../src/csv.h"
#include "atc.h"
#include "options.h"
#include "outfile.h"

typedef struct eval_opts {
    atc_track_source src;   /* first: the shared setters take it */
    atc_eval_opts e;
    const char *model, *output, *plans, *per_flight;
    bool csv;
} eval_opts;

#define E(ctx) (&((eval_opts *)(ctx))->e)
ATC_EVAL_SETTERS(E)

static int set_model(void *ctx, const char *a, char *err, size_t n)
{
    (void)err, (void)n;
    ((eval_opts *)ctx)->model = a;
    return 0;
}

static int set_output(void *ctx, const char *a, char *err, size_t n)
{
    (void)err, (void)n;
    ((eval_opts *)ctx)->output = a;
    return 0;
}

static int set_plans(void *ctx, const char *a, char *err, size_t n)
{
    (void)err, (void)n;
    ((eval_opts *)ctx)->plans = a;
    return 0;
}

static int set_per_flight(void *ctx, const char *a, char *err, size_t n)
{
    (void)err, (void)n;
    ((eval_opts *)ctx)->per_flight = a;
    return 0;
}

static int set_format(void *ctx, const char *a, char *err, size_t n)
{
    if (strcmp(a, "text") != 0 && strcmp(a, "csv") != 0) {
        snprintf(err, n, "'%s' is not a format; allowed text|csv", a);
        return -1;
    }
    ((eval_opts *)ctx)->csv = strcmp(a, "csv") == 0;
    return 0;
}

static int set_seed(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_uint(a, 0, UINT64_MAX, &((eval_opts *)ctx)->src.seed, err, n);
}


static const rwy_opt eval_options[] = {
    { .name = "model", .short_name = 'm', .arg = "FILE", .set = set_model,
      .help = "the learned cost, from atc train (required)" },
    { .name = "output", .short_name = 'o', .arg = "FILE", .set = set_output,
      .help = "write the report to FILE (default: standard output)" },
    { .name = "format", .arg = "FMT", .set = set_format,
      .help = "text or csv (default: text)" },
    { .name = "plans", .arg = "FILE", .set = set_plans,
      .help = "also write the planned tracks, in the plain track form" },
    { .name = "per-flight", .arg = "FILE", .set = set_per_flight,
      .help = "also write one CSV row per flight" },
    { .name = "tracks", .arg = "FILE", .set = atc_source_set_tracks,
      .help = "the demonstrations, as for atc train (default: synthetic ones)" },
    ATC_SOURCE_OPTIONS,
    { .name = "flights", .arg = "N", .set = atc_source_set_flights,
      .help = "synthetic demonstrations when no --tracks (default: 40)" },
    { .name = "seed", .arg = "N", .set = set_seed,
      .help = "seed of the synthetic demonstrations (default: 1)" },
    ATC_EVAL_OPTIONS("wall-clock bound on a plan's search, 0 for none (default: 0)"),
};

static const char synopsis[] =
    "Plans every demonstrated flight with a learned cost, group by group of\n"
    "overlapping flights as training does, and reports planner against\n"
    "demonstration: throughput, immediate-turn fraction and holding distance\n"
    "of the downwind flights, and the gap between the paths.";

#define GROUP_COLUMNS                                                                  \
    "group,flights,planned,downwind,throughput_demo,throughput_plan,immediate_demo,"    \
    "immediate_plan,holding_demo,holding_plan,gap"
#define FLIGHT_COLUMNS                                                                 \
    "id,stream,group,planned,entry,landing_demo,landing_plan,length_demo,length_plan,"  \
    "holding_demo,holding_plan,gap,expansions"

/* A CSV number, empty for NAN. */
static void csv_num(FILE *f, double v)
{
    rwy_csv_num(f, v, 6);
}

/* A text column of that width and precision, "-" for NAN. */
static void text_num(FILE *f, int width, int prec, double v)
{
    if (isnan(v))
        fprintf(f, "%*s", width, "-");
    else
        fprintf(f, "%*.*f", width, prec, v);
}

static void write_csv(FILE *f, const atc_eval *e)
{
    fputs(GROUP_COLUMNS "\n", f);
    for (size_t g = 0; g <= e->ngroups; g++) {
        const atc_eval_group *r = &e->group[g];
        if (g < e->ngroups)
            fprintf(f, "%zu,", g + 1);
        else
            fputs("all,", f);
        fprintf(f, "%zu,%zu,%zu", r->flights, r->planned, r->downwind);
        const double v[] = { r->throughput[0], r->throughput[1], r->immediate[0], r->immediate[1],
                             r->holding[0], r->holding[1], r->gap };
        for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
            fputc(',', f);
            csv_num(f, v[i]);
        }
        fputc('\n', f);
    }
}

static void write_text(FILE *f, const atc_eval *e, const char *model, const char *what)
{
    fprintf(f, "planner (%s) against %s\n\n", model, what);
    fprintf(f, "%6s %7s %7s   %-15s  %-13s  %-15s  %6s\n", "group", "flights", "planned",
            "throughput /h", "immediate", "holding km", "gap");
    fprintf(f, "%6s %7s %7s   %7s %7s  %6s %6s  %7s %7s  %6s\n", "", "", "", "demo", "plan",
            "demo", "plan", "demo", "plan", "km");
    for (size_t g = 0; g <= e->ngroups; g++) {
        const atc_eval_group *r = &e->group[g];
        if (g < e->ngroups)
            fprintf(f, "%6zu", g + 1);
        else
            fprintf(f, "%6s", "all");
        fprintf(f, " %7zu %7zu   ", r->flights, r->planned);
        text_num(f, 7, 1, r->throughput[0]);
        fputc(' ', f);
        text_num(f, 7, 1, r->throughput[1]);
        fputs("  ", f);
        text_num(f, 6, 2, r->immediate[0]);
        fputc(' ', f);
        text_num(f, 6, 2, r->immediate[1]);
        fputs("  ", f);
        text_num(f, 7, 2, r->holding[0]);
        fputc(' ', f);
        text_num(f, 7, 2, r->holding[1]);
        fputs("  ", f);
        text_num(f, 6, 3, r->gap);
        fputc('\n', f);
    }
}

static void write_flights(FILE *f, const atc_eval *e)
{
    fputs(FLIGHT_COLUMNS "\n", f);
    for (size_t i = 0; i < e->n; i++) {
        const atc_eval_flight *r = &e->flight[i];
        fprintf(f, "%s,%s,%zu,%d", r->id, r->stream == ATC_DW ? "DW" : "SI", r->group + 1,
                r->planned);
        const double v[] = { r->entry,     r->landing[0], r->landing[1], r->length[0], r->length[1],
                             r->holding[0], r->holding[1], r->gap };
        for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
            fputc(',', f);
            csv_num(f, v[k]);
        }
        fprintf(f, ",%zu\n", r->expansions);
    }
}

/* Writes one file whole: 0, or an exit status after the message. */
static int write_file(const char *cmd, const char *opt, const char *path,
                      void (*fill)(FILE *, const void *), const void *ctx)
{
    rwy_outfile out;
    char err[512];
    if (rwy_outfile_open(&out, path, err, sizeof err) != 0) {
        rwy_error(cmd, "%s %s", opt, err);
        return RWY_EXIT_USAGE;
    }
    fill(out.f, ctx);
    err[0] = '\0';
    if (ferror(out.f) || rwy_outfile_commit(&out, err, sizeof err) != 0) {
        rwy_error(cmd, "%s %s", opt, err[0] ? err : "write error");
        rwy_outfile_abort(&out);
        return RWY_EXIT_FAIL;
    }
    return RWY_EXIT_OK;
}

typedef struct report {
    const atc_eval *e;
    const eval_opts *o;
    const char *what;
    atc_geodetic airport;
} report;

static void fill_report(FILE *f, const void *ctx)
{
    const report *r = ctx;
    if (r->o->csv)
        write_csv(f, r->e);
    else
        write_text(f, r->e, r->o->model, r->what);
}

static void fill_flights(FILE *f, const void *ctx)
{
    write_flights(f, ((const report *)ctx)->e);
}

static void fill_plans(FILE *f, const void *ctx)
{
    const report *r = ctx;
    fprintf(f, "# rwycap atc eval: plans of %s with %s\n", r->what, r->o->model);
    /* flights without a plan are left out */
    atc_tracks found = { malloc((r->e->plans.n ? r->e->plans.n : 1) * sizeof(atc_track)), 0 };
    if (!found.v) {
        fputs("# out of memory\n", f);
        return;
    }
    for (size_t i = 0; i < r->e->plans.n; i++)
        if (r->e->plans.v[i].n)
            found.v[found.n++] = r->e->plans.v[i];
    atc_tracks_write(f, &found, r->airport);
    free(found.v);
}

int atc_cmd_eval(int argc, char **argv)
{
    eval_opts o = { 0 };
    atc_eval_default(&o.e);
    atc_source_default(&o.src);
    static const rwy_cmd_spec spec = {
        .synopsis = synopsis, .opts = eval_options,
        .n_opts = sizeof eval_options / sizeof eval_options[0],
    };
    int rc = rwy_cmd_parse(argc, argv, &spec, &o, NULL, NULL);
    if (rc < 0)
        return RWY_EXIT_OK;
    if (rc != RWY_EXIT_OK)
        return rc;
    char err[512], what[200];
    atc_model m;
    if ((rc = atc_model_load(argv[0], o.model, &m)) != RWY_EXIT_OK)
        return rc;
    atc_tracks demos;
    rc = atc_source_load(&o.src, argv[0], &demos, what, sizeof what);
    if (rc != RWY_EXIT_OK) {
        atc_model_free(&m);
        return rc;
    }
    atc_eval e;
    if (atc_eval_run(&m, &demos, &o.e, &e, err, sizeof err) != 0) {
        rwy_error(argv[0], "%s", err);
        atc_model_free(&m);
        atc_tracks_free(&demos);
        return RWY_EXIT_FAIL;
    }
    report r = { .e = &e, .o = &o, .what = what, .airport = o.src.airport };
    rc = write_file(argv[0], "-o", o.output, fill_report, &r);
    if (rc == RWY_EXIT_OK && o.per_flight)
        rc = write_file(argv[0], "--per-flight", o.per_flight, fill_flights, &r);
    if (rc == RWY_EXIT_OK && o.plans)
        rc = write_file(argv[0], "--plans", o.plans, fill_plans, &r);
    atc_eval_free(&e);
    atc_model_free(&m);
    atc_tracks_free(&demos);
    return rc;
}
