/* atc_eval.c: `rwycap atc eval`, the planner against the demonstrations,
 * group by group. */
#include <math.h>

#include "../../src/atc/eval.h"
#include "../../src/csv.h"
#include "../cli/outfile.h"
#include "../commands.h"
#include "atc.h"

typedef enum eval_format { EVAL_TEXT, EVAL_CSV } eval_format;

typedef struct eval_opts {
    atc_track_source src;
    atc_eval_opts e;
    const char *model, *output, *plans, *per_flight;
    eval_format format;
} eval_opts;

static const char synopsis[] =
    "Plans every demonstrated flight with a learned cost, group by group of\n"
    "overlapping flights as training does, and reports planner against\n"
    "demonstration: throughput, immediate-turn fraction and holding distance\n"
    "of the downwind flights, and the gap between the paths.";

static const rwy_opt eval_options[] = {
    { .name = "model", .short_name = 'm', .kind = RWY_OPT_PATH, RWY_AT(eval_opts, model),
      .arg = "FILE", .io = RWY_IO_IN | RWY_IO_FILE_ONLY,
      .help = "the learned cost, from atc train (required)" },
    RWY_OPT_OUTPUT(eval_opts, output, "the report"),
    { .name = "format", .kind = RWY_OPT_ENUM, RWY_AT(eval_opts, format),
      .words = RWY_WORDS("text", "csv"), .help = "the report's form" },
    { .name = "plans", .kind = RWY_OPT_PATH, RWY_AT(eval_opts, plans), .arg = "FILE",
      .io = RWY_IO_OUT, .help = "also write the planned tracks, in the plain track form" },
    { .name = "per-flight", .kind = RWY_OPT_PATH, RWY_AT(eval_opts, per_flight),
      .arg = "FILE", .io = RWY_IO_OUT, .help = "also write one CSV row per flight" },
    { .name = "tracks", .kind = RWY_OPT_PATH, RWY_AT(eval_opts, src.tracks),
      .arg = "FILE", .io = RWY_IO_IN, .def = "synthetic ones",
      .help = "the demonstrations, as for atc train" },
    { .kind = RWY_OPT_GROUP, .group = &atc_source_group, RWY_AT(eval_opts, src) },
    { .name = "flights", .kind = RWY_OPT_UINT, RWY_AT(eval_opts, src.flights),
      .arg = "N", .min = 1, .max = 100000,
      .help = "synthetic demonstrations when no --tracks" },
    { .name = "seed", .kind = RWY_OPT_KEY, RWY_AT(eval_opts, src.seed),
      .help = "seed of the synthetic demonstrations" },
    { .name = "sep", .kind = RWY_OPT_REAL, RWY_AT(eval_opts, e.sep), .arg = "S",
      .range = { 0, 3600 }, .unit = "s",
      .help = "landing separation, a rule: a plan lands at least S seconds from the "
              "group's earlier flights, holding at its start until its slot is free "
              "(0: none)" },
    { .kind = RWY_OPT_GROUP, .group = &atc_measure_group, RWY_AT(eval_opts, e) },
    { .kind = RWY_OPT_GROUP, .group = &atc_plan_group, RWY_AT(eval_opts, e.plan) },
};

static void eval_init(void *opts, rwy_setup *s)
{
    eval_opts *o = opts;
    atc_eval_default(&o->e);
    atc_source_default(&o->src);
}

#define GROUP_COLUMNS                                                                  \
    "group,flights,planned,downwind,throughput_demo,throughput_plan,immediate_demo,"    \
    "immediate_plan,holding_demo,holding_plan,gap,closest_demo,closest_plan,n_close_demo,"  \
    "n_close_plan"
#define FLIGHT_COLUMNS                                                                 \
    "id,stream,group,planned,entry,landing_demo,landing_plan,length_demo,length_plan,"  \
    "holding_demo,holding_plan,gap,held,expansions"

/* ",v,v,v" each as the shortest text that reads back exactly (times of
 * real tracks are Unix seconds, 1.5e9: six digits would lose minutes),
 * empty for NAN */
static void csv_nums(FILE *f, const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        fputc(',', f);
        rwy_csv_num(f, v[i], 0);
    }
}

/* A text column of that width and precision, "-" for NAN. */
static void text_num(FILE *f, int width, int prec, double v, const char *after)
{
    if (isnan(v))
        fprintf(f, "%*s%s", width, "-", after);
    else
        fprintf(f, "%*.*f%s", width, prec, v, after);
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
        const double v[] = { r->throughput[0], r->throughput[1], r->immediate[0],
                             r->immediate[1], r->holding[0], r->holding[1], r->gap,
                             r->closest[0],   r->closest[1] };
        csv_nums(f, v, sizeof v / sizeof v[0]);
        fprintf(f, ",%zu,%zu\n", r->close[0], r->close[1]);
    }
}

static void write_text(FILE *f, const atc_eval *e, const atc_eval_opts *o, const char *model,
                       const char *what)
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
        text_num(f, 7, 1, r->throughput[0], " ");
        text_num(f, 7, 1, r->throughput[1], "  ");
        text_num(f, 6, 2, r->immediate[0], " ");
        text_num(f, 6, 2, r->immediate[1], "  ");
        text_num(f, 7, 2, r->holding[0], " ");
        text_num(f, 7, 2, r->holding[1], "  ");
        text_num(f, 6, 3, r->gap, "\n");
    }
    const atc_eval_group *all = &e->group[e->ngroups];
    size_t held = 0;
    double wait = 0;
    for (size_t i = 0; i < e->n; i++)
        if (e->flight[i].held > 0) {
            held++;
            wait += e->flight[i].held;
        }
    if (o->sep > 0)
        fprintf(f, "\nlandings %g s apart at least (--sep): closest ", o->sep);
    else
        fputs("\nlandings, no separation rule (--sep 0): closest ", f);
    text_num(f, 0, 1, all->closest[1], " s planned, ");
    text_num(f, 0, 1, all->closest[0], " s demonstrated");
    if (o->sep > 0)
        fprintf(f, "; under %g s: %zu planned, %zu demonstrated", o->sep, all->close[1],
                all->close[0]);
    fputc('\n', f);
    fprintf(f, "held for a landing slot: %zu of %zu planned flights", held, all->planned);
    if (held > 0)
        fprintf(f, ", %.1f s on average", wait / (double)held);
    fputc('\n', f);
}

static void write_flights(FILE *f, const atc_eval *e)
{
    fputs(FLIGHT_COLUMNS "\n", f);
    for (size_t i = 0; i < e->n; i++) {
        const atc_eval_flight *r = &e->flight[i];
        fprintf(f, "%s,%s,%zu,%d", r->id, r->stream == ATC_DW ? "DW" : "SI", r->group + 1,
                r->planned);
        const double v[] = { r->entry,      r->landing[0], r->landing[1], r->length[0],
                             r->length[1],  r->holding[0], r->holding[1], r->gap, r->held };
        csv_nums(f, v, sizeof v / sizeof v[0]);
        fprintf(f, ",%zu\n", r->expansions);
    }
}

static int eval_exec(const rwy_call *c)
{
    const eval_opts *o = c->opts;
    rwy_outputs out;
    FILE *report, *flights, *plans;
    const rwy_output_req req[] = {
        { "-o", o->output, &report, true },
        { "--per-flight", o->per_flight, &flights, false },
        { "--plans", o->plans, &plans, false },
    };
    rwy_outputs_init(&out, c->name);
    atc_model m;
    int status = rwy_outputs_open_all(&out, req, 3);
    if (status == RWY_EXIT_OK && (status = atc_model_load(c->name, o->model, &m)) != 0)
        rwy_outputs_abort(&out);
    if (status != RWY_EXIT_OK)
        return status;
    char err[RWY_ERRLEN], what[200];
    atc_tracks demos;
    atc_eval e;
    status = atc_source_load(&o->src, c->name, false, &demos, what, sizeof what);
    if (status == RWY_EXIT_OK) {
        int rc = atc_eval_run(&m, &demos, &o->e, &e, err, sizeof err);
        if (rc != 0) {
            rwy_error(c->name, "%s", err);
            status = RWY_EXIT_FAIL;
        }
        atc_tracks_free(&demos);
    }
    atc_model_free(&m);
    if (status != RWY_EXIT_OK) {
        rwy_outputs_abort(&out);
        return status;
    }
    if (o->format == EVAL_CSV)
        write_csv(report, &e);
    else
        write_text(report, &e, &o->e, o->model, what);
    if (flights)
        write_flights(flights, &e);
    int rc = 0;
    if (plans) {
        fprintf(plans, "# rwycap atc eval: plans of %s with %s\n", what, o->model);
        /* each on its runway; unplanned: no rows */
        rc = atc_tracks_write_runways(plans, &e.plans, o->src.runways.v, o->src.runways.n);
        snprintf(err, sizeof err, "--plans %s: %s", o->plans, rwy_strerror(rc));
    }
    atc_eval_free(&e);
    return rwy_outputs_end(&out, rc, err);
}

const rwy_cmd rwy_cmd_atc_eval_entry = {
    .name = "atc eval", .exec = eval_exec,
    .summary = "the planner against the demonstrations, group by group",
    .synopsis = synopsis, RWY_CMD_OPTIONS(eval_options, eval_opts, eval_init),
};
