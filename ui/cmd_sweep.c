/* cmd_sweep.c: `rwycap sweep`, Monte Carlo sweeps to CSV.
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
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include "../src/replicate.h"
#include "../src/sweep.h"
#include "../src/sweep_csv.h"
#include "commands.h"
#include "config.h"
#include "mpi.h"
#include "options.h"

typedef struct sweep_opts {
    rwy_design d;
    bool pa_given, modes_given;
    const char *output;
    bool resume, quiet;
    unsigned threads;
} sweep_opts;

/* ---- options --------------------------------------------------------------- */

static int set_design(void *ctx, const char *a, char *err, size_t n)
{
    sweep_opts *o = ctx;
    if (strcmp(a, "loguniform") == 0)
        o->d.kind = RWY_DESIGN_LOGUNIFORM;
    else if (strcmp(a, "grid") == 0)
        o->d.kind = RWY_DESIGN_GRID;
    else {
        snprintf(err, n, "'%s' is not a design; allowed loguniform|grid", a);
        return -1;
    }
    return 0;
}

static int set_samples(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_uint(a, 1, 100000000, &((sweep_opts *)ctx)->d.samples,
                          err, n);
}

static int set_lambda_range(void *ctx, const char *a, char *err, size_t n)
{
    sweep_opts *o = ctx;
    double v[2];
    size_t k;
    if (rwy_parse_list(a, v, 2, &k, err, n) != 0 || k != 2 || !(v[0] > 0) ||
        !(v[1] >= v[0])) {
        snprintf(err, n, "'%s' is not a range LO,HI with 0 < LO <= HI (per hour)", a);
        return -1;
    }
    o->d.lambda_lo = v[0];
    o->d.lambda_hi = v[1];
    return 0;
}

static int set_grid(double *lo, double *hi, double *step, const char *a,
                    char *err, size_t n)
{
    double g[3];
    if (rwy_parse_grid(a, g, err, n) != 0)
        return -1;
    *lo = g[0];
    *hi = g[1];
    *step = g[2];
    return 0;
}

static int set_grid_si(void *ctx, const char *a, char *err, size_t n)
{
    sweep_opts *o = ctx;
    return set_grid(&o->d.si_lo, &o->d.si_hi, &o->d.si_step, a, err, n);
}

static int set_grid_dw(void *ctx, const char *a, char *err, size_t n)
{
    sweep_opts *o = ctx;
    return set_grid(&o->d.dw_lo, &o->d.dw_hi, &o->d.dw_step, a, err, n);
}

static int set_pa(void *ctx, const char *a, char *err, size_t n)
{
    sweep_opts *o = ctx;
    if (rwy_parse_list(a, o->d.pa, RWY_SWEEP_MAX_PA, &o->d.n_pa, err, n) != 0)
        return -1;
    for (size_t i = 0; i < o->d.n_pa; i++)
        if (!(o->d.pa[i] > 0 && o->d.pa[i] <= 1)) {
            snprintf(err, n, "%g is out of range; allowed (0, 1]", o->d.pa[i]);
            return -1;
        }
    o->pa_given = true;
    return 0;
}

static int set_modes(void *ctx, const char *a, char *err, size_t n)
{
    sweep_opts *o = ctx;
    char buf[64];
    snprintf(buf, sizeof buf, "%s", a);
    o->d.n_modes = 0;
    for (char *save, *tok = strtok_r(buf, ",", &save); tok;
         tok = strtok_r(NULL, ",", &save)) {
        rwy_mode m;
        if (strcmp(tok, "voice") == 0)
            m = RWY_MODE_VOICE;
        else if (strcmp(tok, "datalink") == 0)
            m = RWY_MODE_DATALINK;
        else {
            snprintf(err, n, "'%s' is not a mode; allowed voice, datalink or both", tok);
            return -1;
        }
        if (o->d.n_modes == 2 || (o->d.n_modes == 1 && o->d.modes[0] == m)) {
            snprintf(err, n, "'%s' names a mode twice", a);
            return -1;
        }
        o->d.modes[o->d.n_modes++] = m;
    }
    if (o->d.n_modes == 0) {
        snprintf(err, n, "'%s' names no mode", a);
        return -1;
    }
    o->modes_given = true;
    return 0;
}

static int set_output(void *ctx, const char *a, char *err, size_t n)
{
    ((sweep_opts *)ctx)->output = a;
    return 0;
}

static int set_resume(void *ctx, const char *a, char *err, size_t n)
{
    ((sweep_opts *)ctx)->resume = true;
    return 0;
}

static int set_quiet(void *ctx, const char *a, char *err, size_t n)
{
    ((sweep_opts *)ctx)->quiet = true;
    return 0;
}

static int set_threads(void *ctx, const char *a, char *err, size_t n)
{
    uint64_t v;
    if (rwy_parse_uint(a, 1, 1024, &v, err, n) != 0)
        return -1;
    ((sweep_opts *)ctx)->threads = (unsigned)v;
    return 0;
}

static const rwy_opt sweep_options[] = {
    { .name = "design", .arg = "loguniform|grid", .set = set_design,
      .help = "the paper's log-uniform samples of (Lambda_SI, Lambda_DW), or a "
              "regular grid in (beta_SI, beta_DW) (default: loguniform)" },
    { .name = "samples", .arg = "N", .set = set_samples,
      .help = "log-uniform: number of samples (default: 20000)" },
    { .name = "lambda-range", .arg = "LO,HI", .set = set_lambda_range,
      .help = "log-uniform: range of both Lambdas per hour (default: 1,3000)" },
    { .name = "grid-si", .arg = "LO,HI,STEP", .set = set_grid_si,
      .help = "grid: beta_SI values per hour (default: 2,56,2)" },
    { .name = "grid-dw", .arg = "LO,HI,STEP", .set = set_grid_dw,
      .help = "grid: beta_DW values per hour (default: 2,56,2)" },
    { .name = "pa", .arg = "LIST", .set = set_pa,
      .help = "link availabilities, each in (0, 1] (default: "
              "1,0.9,0.8,0.7,0.6,0.5)" },
    { .name = "modes", .arg = "LIST", .set = set_modes,
      .help = "voice, datalink or both (default: voice,datalink)" },
    { .name = "output", .short_name = 'o', .arg = "FILE", .set = set_output,
      .help = "write the CSV to FILE (default: standard output)" },
    { .name = "resume", .set = set_resume,
      .help = "continue the partial FILE of an interrupted sweep with the same "
              "settings" },
    { .name = "threads", .arg = "N", .set = set_threads,
      .help = "worker threads per process (default: the online processors); "
              "output does not depend on it" },
    { .name = "quiet", .set = set_quiet,
      .help = "no progress bar (there is none unless standard error is a "
              "terminal)" },
};

/* The design sets these; a scenario file may still carry them (for run). */
static const char *const sweep_excluded[] = {
    "lambda-si", "lambda-dw", "beta-si", "beta-dw", "pa", "mode", NULL,
};

static const char synopsis[] =
    "Runs the merging model over many operating points: every sample (or grid\n"
    "node) and replication under every mode and P_A, with common random\n"
    "numbers, one CSV row each.  A commented header records the settings.";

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
    char a[64], b[64], c[64], list[512];
    size_t cap = 4096;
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
    n += (size_t)snprintf(t + n, cap - n, "# pa: %s\n# engine: %s\n# seed: %llu\n",
                          list, rwy_engine_kind_name(sw->engine),
                          (unsigned long long)sw->seed);
    n += (size_t)snprintf(t + n, cap - n, "# params:");
    for (size_t k = 0; k < rwy_n_param_keys; k++) {
        const char *name = rwy_param_keys[k].name;
        bool per_row = false;
        for (const char *const *e = sweep_excluded; *e; e++)
            per_row |= strcmp(*e, name) == 0;
        if (per_row)
            continue;
        rwy_param_key_format(&s->p, (int)k, a, sizeof a);
        n += (size_t)snprintf(t + n, cap - n, " %s=%s", name, a);
    }
    snprintf(t + n, cap - n, " ideal=%s\n%s\n", s->p.ideal ? "true" : "false",
             RWY_SWEEP_COLUMNS);
    return t;
}

/* "# command: ..." with arguments quoted where a shell would need it.
 * --threads, --quiet and --resume are left out: they do not change the
 * file, which is the same byte for byte however it was run. */
static void write_command(FILE *f, int argc, char **argv)
{
    fputs("# command: rwycap", f);
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--quiet") == 0 || strcmp(a, "--resume") == 0 ||
            strncmp(a, "--threads=", 10) == 0)
            continue;
        if (strcmp(a, "--threads") == 0) {
            i++;
            continue;
        }
        bool plain = *a != '\0';
        for (const char *p = a; *p; p++)
            plain &= strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                            "0123456789_./,:=+-@%", *p) != NULL;
        if (plain) {
            fprintf(f, " %s", a);
            continue;
        }
        fputs(" '", f);
        for (const char *p = a; *p; p++)
            if (*p == '\'')
                fputs("'\\''", f);
            else
                fputc(*p, f);
        fputc('\'', f);
    }
    fputc('\n', f);
}

/* ---- resuming ------------------------------------------------------------------ */

/* Reads a partial sweep: checks its settings against want, truncates a
 * partial last line, and counts complete rows.  0 with *rows, or
 * RWY_EXIT_USAGE after printing why. */
static int resume_scan(const char *cmd, const char *path, FILE *f,
                       const char *want, const rwy_sweep *sw, uint64_t *rows)
{
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    off_t good = 0;          /* end of the last complete line */
    uint64_t lineno = 0, data = 0;
    size_t want_pos = 0, want_len = strlen(want);
    bool in_header = true;
    char last[1024] = "";
    int rc = RWY_EXIT_OK;
    while ((len = getline(&line, &cap, f)) > 0) {
        lineno++;
        if (line[len - 1] != '\n')
            break;           /* cut mid-line: dropped below */
        if (in_header && strncmp(line, "# command:", 10) == 0) {
            good += len;
            continue;
        }
        if (in_header) {
            size_t l = (size_t)len;
            if (want_pos + l > want_len || memcmp(want + want_pos, line, l) != 0) {
                const char *w = want + want_pos;
                rwy_error(cmd, "--resume %s:%llu: written with other settings "
                          "('%.*s' here, '%.*s' now)", path,
                          (unsigned long long)lineno, (int)strcspn(line, "\n"),
                          line, (int)strcspn(w, "\n"), w);
                rc = RWY_EXIT_USAGE;
                goto out;
            }
            want_pos += l;
            good += len;
            in_header = want_pos < want_len;
            continue;
        }
        data++;
        good += len;
        snprintf(last, sizeof last, "%s", line);
    }
    if (in_header && want_pos > 0) {
        /* the header itself was cut: nothing to keep */
        rwy_error(cmd, "--resume %s: the header is incomplete; remove the file "
                  "to start afresh", path);
        rc = RWY_EXIT_USAGE;
        goto out;
    }
    if (data > sw->n_units * sw->rows_per_unit) {
        rwy_error(cmd, "--resume %s: %llu rows, more than the sweep's %llu", path,
                  (unsigned long long)data,
                  (unsigned long long)(sw->n_units * sw->rows_per_unit));
        rc = RWY_EXIT_USAGE;
        goto out;
    }
    if (data > 0 && !rwy_sweep_row_check(sw, data - 1, last)) {
        rwy_error(cmd, "--resume %s:%llu: the last row is not row %llu of this "
                  "sweep", path, (unsigned long long)(lineno - (len > 0)),
                  (unsigned long long)data);
        rc = RWY_EXIT_USAGE;
        goto out;
    }
    if (fflush(f) != 0 || ftruncate(fileno(f), good) != 0 ||
        fseeko(f, good, SEEK_SET) != 0) {
        rwy_error(cmd, "--resume %s: %s", path, strerror(errno));
        rc = RWY_EXIT_FAIL;
        goto out;
    }
    *rows = data;
out:
    free(line);
    return rc;
}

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

static double mono(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void progress(writer *w, bool final)
{
    if (!w->show)
        return;
    double t = mono();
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

/* Rank 0's output: a new file with its header, or a partial one to
 * continue.  RWY_EXIT_OK with *f and *first_row, else after an error. */
static int open_output(const char *cmd, const sweep_opts *o, const char *settings,
                       const rwy_sweep *sw, int argc, char **argv, FILE **f,
                       uint64_t *first_row)
{
    *first_row = 0;
    if (!o->output || strcmp(o->output, "-") == 0) {
        *f = stdout;
    } else {
        /* a+ creates a missing file for --resume without truncating */
        *f = fopen(o->output, o->resume ? "a+" : "w");
        if (*f && o->resume)
            *f = freopen(o->output, "r+", *f);
        if (!*f) {
            rwy_error(cmd, "-o %s: %s", o->output, strerror(errno));
            return RWY_EXIT_USAGE;
        }
    }
    if (o->resume) {
        int rc = resume_scan(cmd, o->output, *f, settings, sw, first_row);
        if (rc != RWY_EXIT_OK)
            return rc;
        if (ftello(*f) > 0)
            return RWY_EXIT_OK;
    }
    /* the banner, the command line, then the settings --resume checks */
    const char *nl = strchr(settings, '\n');
    fprintf(*f, "%.*s", (int)(nl - settings + 1), settings);
    write_command(*f, argc, argv);
    fputs(nl + 1, *f);
    if (fflush(*f) != 0) {
        rwy_error(cmd, "-o %s: %s", o->output ? o->output : "-", strerror(errno));
        return RWY_EXIT_FAIL;
    }
    return RWY_EXIT_OK;
}

static volatile sig_atomic_t stop_signal;

static void on_stop(int sig)
{
    stop_signal = sig;
}

static void install_stop_handlers(void)
{
    struct sigaction sa = { .sa_handler = on_stop, .sa_flags = SA_RESTART };
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

/* ---- the command ------------------------------------------------------------------ */

/* The design from options and scenario; RWY_EXIT_USAGE after an error. */
static int resolve(const char *cmd, sweep_opts *o, rwy_setup *s)
{
    static const char *const ignored[] = { "lambda-si", "lambda-dw", "beta-si",
                                           "beta-dw" };
    for (size_t i = 0; i < 4; i++) {
        int k = rwy_setup_key(ignored[i]);
        if (s->origin[k][0])
            fprintf(stderr, "rwycap %s: %s: set by the sweep design; ignored\n",
                    cmd, s->origin[k]);
    }
    int kpa = rwy_setup_key("pa"), kmode = rwy_setup_key("mode");
    if (!o->pa_given && s->origin[kpa][0]) {
        o->d.pa[0] = s->p.pa;
        o->d.n_pa = 1;
    }
    if (!o->modes_given && s->origin[kmode][0]) {
        o->d.modes[0] = s->p.mode;
        o->d.n_modes = 1;
    }
    if (s->ideal) {
        bool pa_ok = true;
        for (size_t i = 0; i < o->d.n_pa; i++)
            pa_ok &= o->d.pa[i] == 1;
        if (o->pa_given && !pa_ok) {
            rwy_error(cmd, "--pa: conflicts with --ideal, which sets P_A = 1");
            return RWY_EXIT_USAGE;
        }
        if (o->modes_given && (o->d.n_modes > 1 || o->d.modes[0] != RWY_MODE_DATALINK)) {
            rwy_error(cmd, "--modes: conflicts with --ideal, which has no "
                      "message time (datalink only)");
            return RWY_EXIT_USAGE;
        }
        o->d.n_pa = 1;
        o->d.pa[0] = 1;
        o->d.n_modes = 1;
        o->d.modes[0] = RWY_MODE_DATALINK;
    }
    o->d.reps = s->reps;
    return RWY_EXIT_OK;
}

int cmd_sweep(int argc, char **argv)
{
    const char *cmd = argv[0];
    int rank = 0, size = 1;
    bool mpi = false;
    if (rwy_mpi_launched()) {
        if (!rwy_mpi_available()) {
            rwy_error(cmd, "started by mpirun, but this rwycap was built "
                      "without MPI (configure --with-mpi)");
            return RWY_EXIT_USAGE;
        }
        if (rwy_mpi_init(&argc, &argv, &rank, &size) != 0) {
            rwy_error(cmd, "MPI_Init failed");
            return RWY_EXIT_FAIL;
        }
        mpi = true;
        rwy_error_silence(rank != 0);
    }

    rwy_setup s;
    rwy_setup_default(&s);
    s.reps = 1;
    sweep_opts o = { .threads = rwy_online_cpus() };
    rwy_design_default(&o.d);
    static const rwy_cmd_spec spec = {
        .synopsis = synopsis, .opts = sweep_options,
        .n_opts = sizeof sweep_options / sizeof sweep_options[0],
        .excluded = sweep_excluded,
    };
    int status = rwy_cmd_parse(argc, argv, &spec, &o, &s, NULL);
    if (status == RWY_EXIT_OK)
        status = resolve(cmd, &o, &s);
    if (status < 0) {
        status = RWY_EXIT_OK;     /* help printed */
        goto finish_mpi;
    }
    if (status != RWY_EXIT_OK)
        goto finish_mpi;
    bool to_stdout = !o.output || strcmp(o.output, "-") == 0;
    if (o.resume && to_stdout) {
        rwy_error(cmd, "--resume: needs -o FILE");
        status = RWY_EXIT_USAGE;
        goto finish_mpi;
    }

    rwy_sweep sw;
    char err[512];
    if (rwy_sweep_init(&sw, &o.d, &s.p, s.engine, s.seed, err, sizeof err) != RWY_OK) {
        rwy_error(cmd, "%s", err);
        status = RWY_EXIT_USAGE;
        goto finish_mpi;
    }
    char *settings = settings_text(&sw, &s);
    writer w = { .sw = &sw, .total = sw.n_units * sw.rows_per_unit, .size = size };
    uint64_t first_row = 0;
    if (!settings) {
        rwy_error(cmd, "out of memory");
        status = RWY_EXIT_FAIL;
    } else if (rank == 0) {
        status = open_output(cmd, &o, settings, &sw, argc, argv, &w.f, &first_row);
    }
    if (mpi) {
        /* every rank learns where to start, or that rank 0 failed */
        uint64_t v[2] = { first_row, (uint64_t)status };
        if (rwy_mpi_bcast_u64(v, 2) != 0)
            v[1] = RWY_EXIT_FAIL;
        first_row = v[0];
        status = (int)v[1];
    }
    if (status != RWY_EXIT_OK)
        goto done;
    status = RWY_EXIT_FAIL;
    uint64_t first_unit = first_row / sw.rows_per_unit;
    w.skip = first_row % sw.rows_per_unit;
    w.done = w.start_done = first_row;
    w.first = w.next = first_unit;
    w.show = rank == 0 && !o.quiet && isatty(STDERR_FILENO);
    w.t0 = w.last = mono();
    if (first_row == w.total) {
        if (rank == 0 && !o.quiet)
            fprintf(stderr, "rwycap %s: %s is complete (%llu rows)\n", cmd,
                    o.output, (unsigned long long)w.total);
        status = RWY_EXIT_OK;
        goto done;
    }
    if (mpi && rank == 0) {
        w.buf = malloc(sw.rows_per_unit * sizeof *w.buf);
        if (!w.buf)
            goto done;
    }
    install_stop_handlers();
    rwy_sweep_exec x = {
        .s = &sw, .first = first_unit, .stride = (uint64_t)size,
        .offset = (uint64_t)rank, .threads = o.threads, .stop = &stop_signal,
        .emit = !mpi ? emit_local : rank == 0 ? emit_root : emit_send,
        .ctx = &w,
    };
    int rc = rwy_sweep_execute(&x, err, sizeof err);
    /* rank 0: the units of others after its own last one */
    if (rc == 0 && mpi && rank == 0)
        rc = root_receive(&w, sw.n_units);
    progress(&w, true);
    if (rc < 0)
        rwy_error(cmd, "%s", err);
    else if (rc == EMIT_FAILED)
        rwy_error(cmd, "%s: %s", to_stdout ? "standard output" : o.output,
                  mpi ? "write or MPI error" : strerror(errno ? errno : EIO));
    if (rc == 1) {
        if (rank == 0)
            fprintf(stderr, "rwycap %s: interrupted after %llu of %llu rows; "
                    "continue with --resume\n", cmd, (unsigned long long)w.done,
                    (unsigned long long)w.total);
        status = 128 + (int)stop_signal;
    } else {
        status = rc == 0 ? RWY_EXIT_OK : RWY_EXIT_FAIL;
    }
done:
    if (w.f && w.f != stdout) {
        if (fclose(w.f) != 0 && status == RWY_EXIT_OK) {
            rwy_error(cmd, "-o %s: %s", o.output, strerror(errno));
            status = RWY_EXIT_FAIL;
        }
    } else if (w.f == stdout && fflush(stdout) != 0 && status == RWY_EXIT_OK) {
        status = RWY_EXIT_FAIL;
    }
    free(w.buf);
    free(settings);
    rwy_sweep_free(&sw);
finish_mpi:
    if (mpi) {
        if (status != RWY_EXIT_OK && size > 1)
            rwy_mpi_abort(status);
        rwy_mpi_finalize();
    }
    return status;
}
