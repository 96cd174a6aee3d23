/* run.c: `rwycap run`, replications at one operating point. */
#include <stdlib.h>

#include "../../src/replicate.h"
#include "../../src/trace.h"
#include "../cli/outfile.h"
#include "../cli/report.h"
#include "../commands.h"

/* What one run may simulate (a minute or two on 2 cores at the worst). */
#define RWY_RUN_MAX_AIRCRAFT 1e8

typedef struct run_opts {
    const char *output;
    const char *trace;
    rwy_format format;
    unsigned threads;
} run_opts;

_Static_assert(RWY_FMT_TEXT == 0 && RWY_FMT_JSON == 1 && RWY_FMT_CSV == 2,
               "the format words follow the enum");

static const char synopsis[] =
    "Runs independent replications of the merging model at one operating\n"
    "point and reports throughput, immediate-turn fraction and mean holding\n"
    "time: mean, standard deviation and 95% confidence half-width.";

static const rwy_opt run_options[] = {
    RWY_OPT_OUTPUT(run_opts, output, "the report"),
    { .name = "format", .kind = RWY_OPT_ENUM, RWY_AT(run_opts, format),
      .words = RWY_WORDS("text", "json", "csv"), .help = "report format" },
    { .name = "trace", .kind = RWY_OPT_PATH, RWY_AT(run_opts, trace), .arg = "FILE",
      .io = RWY_IO_OUT | RWY_IO_FILE_ONLY,
      .help = "write one CSV row per aircraft of replication 0 to FILE" },
    { .name = "threads", .kind = RWY_OPT_UINT, RWY_AT(run_opts, threads), .arg = "N",
      .min = 1, .max = 1024, .def = "the online processors",
      .help = "worker threads; results do not depend on it" },
};

static void run_init(void *opts, rwy_setup *s)
{
    run_opts *o = opts;
    o->format = RWY_FMT_TEXT;
    o->threads = rwy_online_cpus();
}

/* Replication 0 again, kept to write its trace (replications are
 * reproducible, so this is the one the report includes). */
static int write_trace(const rwy_setup *s, FILE *f, char *err, size_t n)
{
    rwy_engine *e = rwy_engine_new(&s->p, s->engine, s->seed, 0, err, n);
    if (!e)
        return RWY_EINVAL;
    int rc = rwy_engine_advance(e, s->p.horizon);
    if (rc != RWY_OK)
        snprintf(err, n, "%s", rwy_strerror(rc));
    else if ((rc = rwy_trace_write(f, e)) != 0)
        snprintf(err, n, "--trace: write error");
    rwy_engine_free(e);
    return rc;
}

static int summarise(void *ctx, uint64_t i, const rwy_metrics *m)
{
    (void)i;
    rwy_batch_acc_add(ctx, m);
    return 0;
}

static int run_exec(const rwy_call *c)
{
    const run_opts *o = c->opts;
    const rwy_setup *s = c->s;
    rwy_outputs out;
    FILE *report, *trace;
    const rwy_output_req req[] = {
        { "-o", o->output, &report, true },
        { "--trace", o->trace, &trace, false },
    };
    rwy_outputs_init(&out, c->name);
    int status = rwy_outputs_open_all(&out, req, 2);
    if (status != RWY_EXIT_OK)
        return status;
    char err[RWY_ERRLEN];
    /* the work before it starts: minutes at most */
    double aircraft = (double)s->reps * rwy_params_expected_aircraft(&s->p);
    if (aircraft > RWY_RUN_MAX_AIRCRAFT) {
        rwy_outputs_abort(&out);
        rwy_error(c->name, "--reps: %llu replications of %.3g aircraft each are %.3g "
                  "aircraft to simulate; at most %g", (unsigned long long)s->reps,
                  rwy_params_expected_aircraft(&s->p), aircraft, RWY_RUN_MAX_AIRCRAFT);
        return RWY_EXIT_USAGE;
    }
    rwy_batch b;
    /* summarised as they finish: memory does not grow with --reps */
    rwy_batch_acc acc;
    rwy_batch_acc_init(&acc);
    int rc = rwy_replicate_each(&s->p, s->engine, s->seed, 0, s->reps, o->threads, summarise,
                                &acc, err, sizeof err);
    if (rc == RWY_OK && (rc = rwy_batch_acc_finish(&acc, &b)) != RWY_OK)
        snprintf(err, sizeof err, "GSL failed on the t quantile");
    if (rc == RWY_OK && trace)
        rc = write_trace(s, trace, err, sizeof err);
    if (rc == RWY_OK && (rc = rwy_report_write(report, o->format, s, &b)) != RWY_OK)
        snprintf(err, sizeof err, "%s: write error",
                 o->output ? o->output : "standard output");
    return rwy_outputs_end(&out, rc, err);
}

const rwy_cmd rwy_cmd_run_entry = {
    .name = "run", .exec = run_exec,
    .summary = "replications at one point: throughput, immediate turns, holding",
    .synopsis = synopsis, RWY_CMD_OPTIONS(run_options, run_opts, run_init),
    .scenario = true,
};
