/* sweep.c: `rwycap sweep`, Monte Carlo sweeps to CSV.
 *
 * The file is written in place, one unit's rows at a time and flushed, so
 * that an interrupted sweep leaves a valid CSV that --resume completes to
 * exactly the file an uninterrupted run writes.  Under mpirun, rank 0
 * writes and the others send it their units.
 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include "../../src/replicate.h"
#include "../../src/rng.h"
#include "../../src/sweep.h"
#include "../../src/sweep_csv.h"
#include "../cli/mpi.h"
#include "../cli/resume.h"
#include "../commands.h"
#include "common.h"
#include "config.h"


typedef struct sweep_opts {
    rwy_design d;
    double lambda_range[2];
    rwy_beta_grid grid;
    rwy_mode_list modes;
    const char *output;
    bool resume, quiet;
    unsigned threads;
} sweep_opts;

/* ---- options --------------------------------------------------------------- */

static int parse_lambda_range(void *field, const char *a, char *err, size_t n)
{
    double v[2];
    size_t k;
    if (rwy_parse_list(a, v, 2, &k, err, n) != 0 || k != 2 || !(v[0] > 0) ||
        !(v[1] >= v[0])) {
        snprintf(err, n, "'%s' is not a range LO,HI with 0 < LO <= HI (per hour)", a);
        return -1;
    }
    memcpy(field, v, sizeof v);
    return 0;
}

static void format_lambda_range(const void *field, char *buf, size_t n)
{
    double v[2];
    char a[32], b[32];
    memcpy(v, field, sizeof v);
    rwy_format_double(v[0], a, sizeof a);
    rwy_format_double(v[1], b, sizeof b);
    snprintf(buf, n, "%s,%s", a, b);
}


static const char synopsis[] =
    "Runs the merging model over many operating points: every sample (or grid\n"
    "node) and replication under every mode and P_A, with common random\n"
    "numbers, one CSV row each.  A commented header records the settings.";

static const rwy_opt sweep_options[] = {
    { .name = "design", .kind = RWY_OPT_ENUM, RWY_AT(sweep_opts, d.kind),
      .words = RWY_WORDS("loguniform", "grid"),
      .help = "the paper's log-uniform samples of (Lambda_SI, Lambda_DW), or a "
              "regular grid in (beta_SI, beta_DW)" },
    { .name = "samples", .kind = RWY_OPT_UINT, RWY_AT(sweep_opts, d.samples),
      .arg = "N", .min = 1, .max = 100000000, .help = "log-uniform: number of samples" },
    { .name = "lambda-range", .kind = RWY_OPT_CUSTOM, RWY_AT(sweep_opts, lambda_range),
      .arg = "LO,HI", .parse = parse_lambda_range, .format = format_lambda_range,
      .help = "log-uniform: range of both Lambdas per hour" },
    { .kind = RWY_OPT_GROUP, .group = &rwy_beta_grid_group, RWY_AT(sweep_opts, grid) },
    { .name = "pa", .kind = RWY_OPT_LIST, RWY_LIST_AT(sweep_opts, d.pa, d.n_pa),
      .arg = "LIST", .key = "pa", .distinct = true, .help = "link availabilities, each in (0, 1]" },
    { .name = "modes", .kind = RWY_OPT_CUSTOM, RWY_AT(sweep_opts, modes), .arg = "LIST",
      .parse = rwy_modes_parse, .format = rwy_modes_format, .help = "voice, datalink or both" },
    RWY_OPT_OUTPUT(sweep_opts, output, "the CSV"),
    { .name = "resume", .kind = RWY_OPT_FLAG, RWY_AT(sweep_opts, resume),
      .help = "continue the partial FILE of an interrupted sweep with the same "
              "settings" },
    { .name = "threads", .kind = RWY_OPT_UINT, RWY_AT(sweep_opts, threads), .arg = "N",
      .min = 1, .max = 1024, .def = "the online processors",
      .help = "worker threads per process; output does not depend on it" },
    { .name = "quiet", .kind = RWY_OPT_FLAG, RWY_AT(sweep_opts, quiet),
      .help = "no progress bar (there is none unless standard error is a terminal)" },
};

/* The design sets these; a scenario file may still carry them (for run). */
static const char *const sweep_excluded[] = {
    "lambda-si", "lambda-dw", "beta-si", "beta-dw", "pa", "mode", NULL,
};

static void sweep_init(void *opts, rwy_setup *s)
{
    sweep_opts *o = opts;
    rwy_design_default(&o->d);
    o->lambda_range[0] = o->d.lambda_lo;
    o->lambda_range[1] = o->d.lambda_hi;
    o->grid = (rwy_beta_grid){ { o->d.si_lo, o->d.si_hi, o->d.si_step },
                               { o->d.dw_lo, o->d.dw_hi, o->d.dw_step } };
    o->modes.n = o->d.n_modes;
    memcpy(o->modes.v, o->d.modes, sizeof o->modes.v);
    o->threads = rwy_online_cpus();
    s->reps = 1;
}

/* ---- the header --------------------------------------------------------------- */

static void list_doubles(char *buf, size_t n, const double *v, size_t k)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < k && used < n; i++) {
        char x[32];
        rwy_format_double(v[i], x, sizeof x);
        used += (size_t)snprintf(buf + used, n - used, "%s%s", i ? "," : "", x);
    }
}

/* The header but for its command line (written second, after the
 * banner): what --resume compares. */
static char *settings_text(const rwy_sweep *sw, const rwy_setup *s)
{
    const rwy_design *d = &sw->d;
    char a[RWY_KEY_TEXT], b[64], c[64], list[512];
    size_t cap = 8192;
    char *t = malloc(cap);
    if (!t)
        return NULL;
    size_t n = (size_t)snprintf(t, cap, "# rwycap %s sweep\n", PACKAGE_VERSION);
    if (d->kind == RWY_DESIGN_LOGUNIFORM) {
        rwy_format_double(d->lambda_lo, a, sizeof a);
        rwy_format_double(d->lambda_hi, b, sizeof b);
        n += (size_t)snprintf(t + n, cap - n, "# design: loguniform samples=%llu "
                              "lambda-range=%s,%s reps=%llu\n",
                              (unsigned long long)d->samples, a, b,
                              (unsigned long long)d->reps);
    } else {
        double si[3] = { d->si_lo, d->si_hi, d->si_step };
        double dw[3] = { d->dw_lo, d->dw_hi, d->dw_step };
        list_doubles(a, sizeof a, si, 3);
        list_doubles(c, sizeof c, dw, 3);
        n += (size_t)snprintf(t + n, cap - n, "# design: grid grid-si=%s "
                              "grid-dw=%s points=%llu reps=%llu\n", a, c,
                              (unsigned long long)sw->n_points,
                              (unsigned long long)d->reps);
    }
    n += (size_t)snprintf(t + n, cap - n, "# modes: %s%s%s\n",
                          rwy_mode_name(d->modes[0]), d->n_modes > 1 ? "," : "",
                          d->n_modes > 1 ? rwy_mode_name(d->modes[1]) : "");
    list_doubles(list, sizeof list, d->pa, d->n_pa);
    n += (size_t)snprintf(t + n, cap - n, "# pa: %s\n# engine: %s\n# seed: %llu\n"
                          "# generator: %s, link %s\n",
                          list, rwy_engine_kind_name(sw->engine),
                          (unsigned long long)sw->seed, RWY_RNG_STREAMS,
                          sw->engine == RWY_ENGINE_EVENT ? "drawn lazily" : "in full");
    n += (size_t)snprintf(t + n, cap - n, "# params:");
    for (size_t k = 0; k < rwy_n_param_keys; k++) {
        const char *name = rwy_param_keys[k].name;
        bool per_row = false;
        for (const char *const *e = sweep_excluded; *e; e++)
            per_row |= strcmp(*e, name) == 0;
        /* an extension's key only when set: a file of the paper's model
         * stays as it was */
        if (per_row || !rwy_param_key_listed(&s->p, (int)k))
            continue;
        rwy_param_key_format(&s->p, (int)k, a, sizeof a);
        n += (size_t)snprintf(t + n, cap - n, " %s=%s", name, a);
    }
    /* drain is not a scenario key: said only when set, so older headers
     * stay as they were */
    snprintf(t + n, cap - n, " ideal=%s%s\n%s%s\n", s->p.ideal ? "true" : "false",
             s->p.drain ? " drain=true" : "", RWY_SWEEP_COLUMNS,
             rwy_sweep_steady(&s->p) ? "," RWY_SWEEP_STEADY_COLUMNS : "");
    return t;
}

/* --threads, --quiet and --resume are left out of the command line the
 * header records: they do not change the file, which is the same byte
 * for byte however it was run. */
static const char *const not_recorded[] = { "quiet", "resume", "threads", NULL };

/* ---- writing and progress -------------------------------------------------------- */

typedef struct writer {
    FILE *f;
    const rwy_sweep *sw;
    size_t skip;            /* rows of the first unit already in the file */
    uint64_t done, total, start_done;
    bool show;
    double t0, last;
    /* MPI, on rank 0: units come from the others in turn */
    int size;
    uint64_t first, next;   /* next unit to write */
    rwy_sweep_row *buf;
} writer;

static void progress(writer *w, bool final)
{
    if (!w->show)
        return;
    double t = rwy_now_s();
    if (!final && t - w->last < 0.1)
        return;
    w->last = t;
    double frac = w->total ? (double)w->done / (double)w->total : 1;
    double rate = t > w->t0 ? (double)(w->done - w->start_done) / (t - w->t0) : 0;
    double left = rate > 0 ? (double)(w->total - w->done) / rate : 0;
    char bar[31];
    int fill = (int)(frac * 30);
    for (int i = 0; i < 30; i++)
        bar[i] = i < fill ? '#' : '-';
    bar[30] = '\0';
    fprintf(stderr, "\r%3.0f%% [%s] %llu/%llu rows  %.0f rows/s  %d:%02d left ",
            100 * frac, bar, (unsigned long long)w->done,
            (unsigned long long)w->total, rate, (int)(left / 60),
            (int)fmod(left, 60));
    if (final)
        fputc('\n', stderr);
}

/* What the emit callbacks return when writing or MPI fails (1 is taken:
 * rwy_sweep_execute() returns it for a stop). */
#define EMIT_FAILED 2

static int write_unit(writer *w, const rwy_sweep_row *rows)
{
    for (size_t r = w->skip; r < w->sw->rows_per_unit; r++)
        rwy_sweep_row_write(w->f, w->sw, &rows[r]);
    w->done += w->sw->rows_per_unit - w->skip;
    w->skip = 0;
    /* whole rows on disk, so an interrupted file is a valid one */
    if (fflush(w->f) != 0 || ferror(w->f))
        return EMIT_FAILED;
    progress(w, false);
    return 0;
}

static int emit_local(void *ctx, uint64_t unit, const rwy_sweep_row *rows)
{
    return write_unit(ctx, rows);
}

/* Rank 0: writes the other ranks' units before `unit`, in order. */
static int root_receive(writer *w, uint64_t unit)
{
    size_t bytes = w->sw->rows_per_unit * sizeof *w->buf;
    for (; w->next < unit; w->next++) {
        int from = (int)((w->next - w->first) % (uint64_t)w->size);
        if (rwy_mpi_recv(w->buf, bytes, from) != 0 || write_unit(w, w->buf) != 0)
            return EMIT_FAILED;
    }
    return 0;
}

static int emit_root(void *ctx, uint64_t unit, const rwy_sweep_row *rows)
{
    writer *w = ctx;
    if (root_receive(w, unit) != 0)
        return EMIT_FAILED;
    w->next = unit + 1;
    return write_unit(w, rows);
}

static int emit_send(void *ctx, uint64_t unit, const rwy_sweep_row *rows)
{
    writer *w = ctx;
    return rwy_mpi_send(rows, w->sw->rows_per_unit * sizeof *rows, 0) == 0
               ? 0 : EMIT_FAILED;
}

static int verify_row(void *ctx, uint64_t index, const char *line, char *why, size_t n)
{
    return rwy_sweep_row_verify(ctx, index, line, why, n);
}

/* Rank 0's output: a new file with its header, or a partial one to
 * continue.  RWY_EXIT_OK with *f and *first_row, else after an error. */
static int open_output(const rwy_call *c, const char *settings, const rwy_sweep *sw,
                       FILE **f, uint64_t *first_row)
{
    const sweep_opts *o = c->opts;
    *first_row = 0;
    if (!o->output || strcmp(o->output, "-") == 0) {
        *f = stdout;
    } else {
        int rc = rwy_rows_open(c->name, o->output, o->resume, f);
        if (rc != RWY_EXIT_OK)
            return rc;
    }
    /* the banner, the command line (of any words), then the settings */
    const char *nl = strchr(settings, '\n');
    if (o->resume) {
        size_t n = strlen(settings) + 16;
        char *want = malloc(n);
        if (!want) {
            rwy_error(c->name, "out of memory");
            return RWY_EXIT_FAIL;
        }
        snprintf(want, n, "%.*s# command:\n%s", (int)(nl - settings + 1), settings, nl + 1);
        int rc = rwy_rows_resume(c->name, o->output, *f, want,
                                 sw->n_units * sw->rows_per_unit, verify_row, (void *)sw,
                                 first_row);
        free(want);
        if (rc != RWY_EXIT_OK)
            return rc;
        if (ftello(*f) > 0)
            return RWY_EXIT_OK;
    }
    fprintf(*f, "%.*s", (int)(nl - settings + 1), settings);
    rwy_call_write_command(*f, c, not_recorded);
    fputs(nl + 1, *f);
    if (fflush(*f) != 0) {
        rwy_error(c->name, "-o %s: %s", o->output ? o->output : "-", strerror(errno));
        return RWY_EXIT_FAIL;
    }
    return RWY_EXIT_OK;
}

/* ---- the command ------------------------------------------------------------------ */

/* The scenario's rates, which the design replaces, with a warning once
 * everything else is known to be right. */
static void warn_ignored(const rwy_call *c)
{
    static const char *const ignored[] = { "lambda-si", "lambda-dw", "beta-si",
                                           "beta-dw" };
    for (size_t i = 0; i < 4 && c->rank == 0; i++) {
        int k = rwy_setup_key(ignored[i]);
        if (c->s->origin[k][0])
            rwy_error(c->name, "%s: set by the sweep design; ignored", c->s->origin[k]);
    }
}

/* The design from options and scenario; RWY_EXIT_USAGE after an error. */
static int resolve(const rwy_call *c, sweep_opts *o)
{
    const rwy_setup *s = c->s;
    rwy_design *d = &o->d;
    /* options of the other design would be silently ignored */
    static const char *const grid_only[] = { "grid-si", "grid-dw" };
    static const char *const loguniform_only[] = { "samples", "lambda-range" };
    for (size_t i = 0; i < 2; i++) {
        const char *name = d->kind == RWY_DESIGN_GRID ? loguniform_only[i] : grid_only[i];
        if (rwy_parsed_given(c->parsed, name)) {
            rwy_error(c->name, "--%s: goes with --design %s", name,
                      d->kind == RWY_DESIGN_GRID ? "loguniform" : "grid");
            return RWY_EXIT_USAGE;
        }
    }
    d->lambda_lo = o->lambda_range[0];
    d->lambda_hi = o->lambda_range[1];
    if (d->kind == RWY_DESIGN_GRID)
        rwy_beta_grid_fit(&o->grid, c->parsed, &s->p);
    d->si_lo = o->grid.si[0], d->si_hi = o->grid.si[1], d->si_step = o->grid.si[2];
    d->dw_lo = o->grid.dw[0], d->dw_hi = o->grid.dw[1], d->dw_step = o->grid.dw[2];
    d->n_modes = o->modes.n;
    memcpy(d->modes, o->modes.v, sizeof d->modes);
    bool pa_given = rwy_parsed_given(c->parsed, "pa");
    bool modes_given = rwy_parsed_given(c->parsed, "modes");
    if (!pa_given && s->origin[rwy_setup_key("pa")][0]) {
        d->pa[0] = s->p.pa;
        d->n_pa = 1;
    }
    if (!modes_given && s->origin[rwy_setup_key("mode")][0]) {
        d->modes[0] = s->p.mode;
        d->n_modes = 1;
    }
    if (s->ideal) {
        bool pa_ok = true;
        for (size_t i = 0; i < d->n_pa; i++)
            pa_ok &= d->pa[i] == 1;
        if (pa_given && !pa_ok) {
            rwy_error(c->name, "--pa: conflicts with --ideal, which sets P_A = 1");
            return RWY_EXIT_USAGE;
        }
        if (modes_given && (d->n_modes > 1 || d->modes[0] != RWY_MODE_DATALINK)) {
            rwy_error(c->name, "--modes: conflicts with --ideal, which has no "
                      "message time (datalink only)");
            return RWY_EXIT_USAGE;
        }
        d->n_pa = 1;
        d->pa[0] = 1;
        d->n_modes = 1;
        d->modes[0] = RWY_MODE_DATALINK;
    }
    d->reps = s->reps;
    return RWY_EXIT_OK;
}

static int sweep_exec(const rwy_call *c)
{
    sweep_opts *o = c->opts;
    const rwy_setup *s = c->s;
    int status = resolve(c, o);
    if (status != RWY_EXIT_OK)
        return status;
    bool to_stdout = !o->output || strcmp(o->output, "-") == 0;
    if (o->resume && to_stdout) {
        rwy_error(c->name, "--resume: needs -o FILE");
        return RWY_EXIT_USAGE;
    }
    rwy_sweep sw;
    char err[RWY_ERRLEN];
    if (rwy_sweep_init(&sw, &o->d, &s->p, s->engine, s->seed, err, sizeof err) != RWY_OK) {
        rwy_error(c->name, "%s", err);
        return RWY_EXIT_USAGE;
    }
    char *settings = settings_text(&sw, s);
    writer w = { .sw = &sw, .total = sw.n_units * sw.rows_per_unit, .size = c->size };
    uint64_t first_row = 0;
    if (!settings) {
        rwy_error(c->name, "out of memory");
        status = RWY_EXIT_FAIL;
    } else if (c->rank == 0) {
        status = open_output(c, settings, &sw, &w.f, &first_row);
    }
    if (c->mpi) {
        /* every rank learns where to start, or that rank 0 failed */
        uint64_t v[2] = { first_row, (uint64_t)status };
        if (rwy_mpi_bcast_u64(v, 2) != 0)
            v[1] = RWY_EXIT_FAIL;
        first_row = v[0];
        status = (int)v[1];
    }
    if (status != RWY_EXIT_OK)
        goto done;
    warn_ignored(c);
    status = RWY_EXIT_FAIL;
    uint64_t first_unit = first_row / sw.rows_per_unit;
    w.skip = first_row % sw.rows_per_unit;
    w.done = w.start_done = first_row;
    w.first = w.next = first_unit;
    w.show = c->rank == 0 && !o->quiet && isatty(STDERR_FILENO);
    w.t0 = w.last = rwy_now_s();
    if (first_row == w.total) {
        if (c->rank == 0 && !o->quiet)
            rwy_error(c->name, "%s is complete (%llu rows)", o->output,
                      (unsigned long long)w.total);
        status = RWY_EXIT_OK;
        goto done;
    }
    if (c->mpi && c->rank == 0) {
        w.buf = malloc(sw.rows_per_unit * sizeof *w.buf);
        if (!w.buf)
            goto done;
    }
    rwy_stop_install();
    rwy_sweep_exec x = {
        .s = &sw, .first = first_unit, .stride = (uint64_t)c->size,
        .offset = (uint64_t)c->rank, .threads = o->threads, .stop = &rwy_stop_signal,
        .emit = !c->mpi ? emit_local : c->rank == 0 ? emit_root : emit_send,
        .ctx = &w,
    };
    int rc = rwy_sweep_execute(&x, err, sizeof err);
    /* rank 0: the units of others after its own last one */
    if (rc == 0 && c->mpi && c->rank == 0)
        rc = root_receive(&w, sw.n_units);
    progress(&w, true);
    if (rc < 0)
        rwy_error(c->name, "%s", err);
    else if (rc == EMIT_FAILED)
        rwy_error(c->name, "%s: %s", to_stdout ? "standard output" : o->output,
                  c->mpi ? "write or MPI error" : strerror(errno ? errno : EIO));
    if (rc == 1) {
        if (c->rank == 0)
            fprintf(stderr, "rwycap %s: interrupted after %llu of %llu rows; "
                    "continue with --resume\n", c->name, (unsigned long long)w.done,
                    (unsigned long long)w.total);
        status = 128 + (int)rwy_stop_signal;
    } else {
        status = rc == 0 ? RWY_EXIT_OK : RWY_EXIT_FAIL;
    }
done:
    if (w.f && w.f != stdout) {
        if (fclose(w.f) != 0 && status == RWY_EXIT_OK) {
            rwy_error(c->name, "-o %s: %s", o->output, strerror(errno));
            status = RWY_EXIT_FAIL;
        }
    } else if (w.f == stdout && fflush(stdout) != 0 && status == RWY_EXIT_OK) {
        status = RWY_EXIT_FAIL;
    }
    free(w.buf);
    free(settings);
    rwy_sweep_free(&sw);
    return status;
}

const rwy_cmd rwy_cmd_sweep_entry = {
    .name = "sweep", .exec = sweep_exec,
    .summary = "Monte Carlo sweep over arrival rates, modes and P_A, to CSV",
    .synopsis = synopsis, RWY_CMD_OPTIONS(sweep_options, sweep_opts, sweep_init),
    .scenario = true, .excluded = sweep_excluded, .mpi = true,
};
