/* cmd_run.c: `rwycap run`, replications at one operating point. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../src/replicate.h"
#include "../src/trace.h"
#include "commands.h"
#include "options.h"
#include "outfile.h"
#include "report.h"

typedef struct run_opts {
    const char *output;  /* NULL: standard output */
    const char *trace;
    rwy_format format;
    unsigned threads;
} run_opts;

static int set_output(void *ctx, const char *arg, char *err, size_t n)
{
    ((run_opts *)ctx)->output = arg;
    return 0;
}

static int set_trace(void *ctx, const char *arg, char *err, size_t n)
{
    if (strcmp(arg, "-") == 0) {
        snprintf(err, n, "'-': the trace needs a file (the report uses "
                 "standard output)");
        return -1;
    }
    ((run_opts *)ctx)->trace = arg;
    return 0;
}

static int set_format(void *ctx, const char *arg, char *err, size_t n)
{
    static const struct { const char *name; rwy_format f; } fmts[] = {
        { "text", RWY_FMT_TEXT }, { "json", RWY_FMT_JSON }, { "csv", RWY_FMT_CSV },
    };
    for (size_t i = 0; i < sizeof fmts / sizeof fmts[0]; i++)
        if (strcmp(arg, fmts[i].name) == 0) {
            ((run_opts *)ctx)->format = fmts[i].f;
            return 0;
        }
    snprintf(err, n, "'%s' is not a format; allowed text|json|csv", arg);
    return -1;
}

static int set_threads(void *ctx, const char *arg, char *err, size_t n)
{
    uint64_t v;
    if (rwy_parse_uint(arg, 1, 1024, &v, err, n) != 0)
        return -1;
    ((run_opts *)ctx)->threads = (unsigned)v;
    return 0;
}

static const rwy_opt run_options[] = {
    { .name = "output", .short_name = 'o', .arg = "FILE", .set = set_output,
      .help = "write the report to FILE (default: standard output)" },
    { .name = "format", .arg = "text|json|csv", .set = set_format,
      .help = "report format (default: text)" },
    { .name = "trace", .arg = "FILE", .set = set_trace,
      .help = "write one CSV row per aircraft of replication 0 to FILE" },
    { .name = "threads", .arg = "N", .set = set_threads,
      .help = "worker threads (default: the online processors); results do "
              "not depend on it" },
};

static const char synopsis[] =
    "Runs independent replications of the merging model at one operating\n"
    "point and reports throughput, immediate-turn fraction and mean holding\n"
    "time: mean, standard deviation and 95% confidence half-width.";

/* Replication 0 again, kept to write its trace (replications are
 * reproducible, so this is the one the report includes). */
static int write_trace(const rwy_setup *s, rwy_outfile *o, char *err, size_t n)
{
    rwy_engine *e = rwy_engine_new(&s->p, s->engine, s->seed, 0, err, n);
    if (!e)
        return -1;
    int rc = rwy_engine_advance(e, s->p.horizon);
    if (rc != RWY_OK) {
        snprintf(err, n, "%s", rwy_strerror(rc));
        rwy_engine_free(e);
        return -1;
    }
    rc = rwy_trace_write(o->f, e);
    rwy_engine_free(e);
    if (rc != 0)
        snprintf(err, n, "--trace: write error");
    return rc;
}

int cmd_run(int argc, char **argv)
{
    rwy_setup s;
    rwy_setup_default(&s);
    run_opts o = { .format = RWY_FMT_TEXT, .threads = rwy_online_cpus() };
    static const rwy_cmd_spec spec = {
        .synopsis = synopsis, .opts = run_options,
        .n_opts = sizeof run_options / sizeof run_options[0],
    };
    int rc = rwy_cmd_parse(argc, argv, &spec, &o, &s, NULL);
    if (rc < 0)
        return RWY_EXIT_OK;
    if (rc != RWY_EXIT_OK)
        return rc;

    char err[512];
    rwy_outfile out = { .slot = -1 }, tr = { .slot = -1 };
    if (rwy_outfile_open(&out, o.output, err, sizeof err) != 0) {
        rwy_error(argv[0], "-o %s", err);
        return RWY_EXIT_USAGE;
    }
    if (o.trace && rwy_outfile_open(&tr, o.trace, err, sizeof err) != 0) {
        rwy_error(argv[0], "--trace %s", err);
        rwy_outfile_abort(&out);
        return RWY_EXIT_USAGE;
    }

    rwy_metrics *m = calloc(s.reps, sizeof *m);
    rwy_batch b;
    int status = RWY_EXIT_FAIL;
    if (!m) {
        rwy_error(argv[0], "out of memory for %llu replications",
                  (unsigned long long)s.reps);
        goto done;
    }
    rc = rwy_replicate(&s.p, s.engine, s.seed, 0, s.reps, o.threads, m, err,
                       sizeof err);
    if (rc != RWY_OK) {
        rwy_error(argv[0], "%s", err);
        goto done;
    }
    if (rwy_batch_summarise(m, s.reps, &b) != 0) {
        rwy_error(argv[0], "GSL failed on the t quantile");
        goto done;
    }
    if (o.trace && write_trace(&s, &tr, err, sizeof err) != 0) {
        rwy_error(argv[0], "%s", err);
        goto done;
    }
    if (rwy_report_write(out.f, o.format, &s, &b) != 0) {
        rwy_error(argv[0], "%s: write error", o.output ? o.output : "standard output");
        goto done;
    }
    if (o.trace && rwy_outfile_commit(&tr, err, sizeof err) != 0) {
        rwy_error(argv[0], "--trace %s", err);
        goto done;
    }
    if (rwy_outfile_commit(&out, err, sizeof err) != 0) {
        rwy_error(argv[0], "-o %s", err);
        goto done;
    }
    status = RWY_EXIT_OK;
done:
    free(m);
    rwy_outfile_abort(&tr);
    rwy_outfile_abort(&out);
    return status;
}
