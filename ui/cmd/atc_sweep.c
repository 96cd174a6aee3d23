/* atc_sweep.c: `rwycap atc sweep`, the paper's second case study: the
 * planner over aircraft counts and P_A (src/atc/study.h), written as a
 * sweep CSV, the same for any thread count.  The rows go to the file in
 * place, one at a time and flushed, so that an interrupted sweep
 * leaves a valid file that --resume completes to exactly the file an
 * uninterrupted run writes (as rwycap sweep's); the side files are
 * written whole or not at all.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../../src/atc/lattice.h"
#include "../../src/atc/study.h"
#include "../../src/replicate.h"
#include "../../src/sweep.h"
#include "../../src/sweep_csv.h"
#include "../cli/outfile.h"
#include "../cli/resume.h"
#include "../commands.h"
#include "atc.h"

#define MAX_COUNTS 256

typedef struct count_list {
    size_t n;
    size_t v[MAX_COUNTS];
} count_list;

typedef struct sweep_opts {
    atc_track_source src;
    atc_aug_opts a;
    const char *model, *output, *ref_si, *ref_dw, *per_flight, *flown;
    count_list si, dw;
    double pa[RWY_SWEEP_MAX_PA];
    size_t n_pa;
    uint64_t reps, seed;
    unsigned threads;
    bool quiet, progress, resume;
} sweep_opts;

/* ---- options ------------------------------------------------------------------ */

/* A list "4,8,16" taken as it is, or a grid LO:HI:STEP of whole counts. */
static int parse_counts(void *field, const char *a, char *err, size_t len)
{
    count_list *c = field, got = { 0 };
    if (strchr(a, ':')) {
        double lo, hi, step;
        char tail;
        if (sscanf(a, "%lf:%lf:%lf%c", &lo, &hi, &step, &tail) != 3 || !(lo >= 0) ||
            !(hi >= lo) || !(step >= 1) || hi > ATC_MAX_COUNT || lo != floor(lo) ||
            step != floor(step)) {
            snprintf(err, len, "'%s' is not a grid LO:HI:STEP of whole counts (0 <= LO "
                     "<= HI <= %d, STEP >= 1)", a, ATC_MAX_COUNT);
            return -1;
        }
        for (double x = lo; x <= hi + 1e-9 && got.n < MAX_COUNTS; x += step)
            got.v[got.n++] = (size_t)llround(x);
        *c = got;
        return 0;
    }
    double g[MAX_COUNTS];
    if (rwy_parse_list(a, g, MAX_COUNTS, &got.n, err, len) != 0)
        return -1;
    for (size_t i = 0; i < got.n; i++) {
        if (!(g[i] >= 0 && g[i] <= ATC_MAX_COUNT && g[i] == floor(g[i]))) {
            snprintf(err, len, "'%s': counts are whole numbers 0 to %d", a, ATC_MAX_COUNT);
            return -1;
        }
        got.v[i] = (size_t)g[i];
    }
    *c = got;
    return 0;
}

/* As a grid LO:HI:STEP when the counts are evenly spaced, else a list. */
static void format_counts(const void *field, char *buf, size_t n)
{
    const count_list *c = field;
    bool grid = c->n >= 3 && c->v[1] > c->v[0];
    for (size_t i = 2; grid && i < c->n; i++)
        grid = c->v[i] - c->v[i - 1] == c->v[1] - c->v[0];
    if (grid) {
        snprintf(buf, n, "%zu:%zu:%zu", c->v[0], c->v[c->n - 1], c->v[1] - c->v[0]);
        return;
    }
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < c->n && used < n; i++)
        used += (size_t)snprintf(buf + used, n - used, "%s%zu", i ? "," : "", c->v[i]);
}

/* 0 (one advisory a flight), or an advisory every 5 to 3600 s. */
static int parse_replan(void *field, const char *a, char *err, size_t n)
{
    double v;
    if (rwy_parse_double(a, &v) != 0 || !(v == 0 || (v >= 5 && v <= 3600))) {
        snprintf(err, n, "'%s' is out of range; allowed 0 (one advisory) or 5 to 3600 s", a);
        return -1;
    }
    *(double *)field = v;
    return 0;
}

static void format_seconds(const void *field, char *buf, size_t n)
{
    rwy_format_double(*(const double *)field, buf, n);
}

_Static_assert(ATC_LINK_BERNOULLI == 0 && ATC_LINK_MARKOV == 1,
               "the link words follow the enum");

static const char synopsis[] =
    "The paper's second case study: copies of one straight-in and one downwind\n"
    "reference trajectory enter over a window, N_SI and N_DW of them, and are\n"
    "planned one advisory each through a link up with probability P_A.  Writes\n"
    "a sweep CSV over (N_SI, N_DW, P_A) that rwycap analyze and rwycap render\n"
    "contours read: throughput, immediate-turn fraction and mean downwind\n"
    "holding distance [km].";

static const rwy_opt sweep_options[] = {
    { .name = "model", .short_name = 'm', .kind = RWY_OPT_PATH, RWY_AT(sweep_opts, model),
      .arg = "FILE", .io = RWY_IO_IN | RWY_IO_FILE_ONLY,
      .help = "the learned cost, from atc train (required)" },
    RWY_OPT_OUTPUT(sweep_opts, output, "the CSV"),
    { .name = "per-flight", .kind = RWY_OPT_PATH, RWY_AT(sweep_opts, per_flight),
      .arg = "FILE", .io = RWY_IO_OUT, .help = "also write one CSV row per flight of every row" },
    { .name = "flown", .kind = RWY_OPT_PATH, RWY_AT(sweep_opts, flown), .arg = "FILE",
      .io = RWY_IO_OUT,
      .help = "also write the flown tracks (plain track form) of a sweep of one row: "
              "one --si, --dw and --pa, --reps 1" },
    { .name = "si", .kind = RWY_OPT_CUSTOM, RWY_AT(sweep_opts, si), .arg = "LIST",
      .parse = parse_counts, .format = format_counts,
      .help = "straight-in aircraft counts, a list or LO:HI:STEP" },
    { .name = "dw", .kind = RWY_OPT_CUSTOM, RWY_AT(sweep_opts, dw), .arg = "LIST",
      .parse = parse_counts, .format = format_counts,
      .help = "downwind aircraft counts, a list or LO:HI:STEP" },
    { .name = "pa", .kind = RWY_OPT_LIST, RWY_LIST_AT(sweep_opts, pa, n_pa), .arg = "LIST",
      .key = "pa", .distinct = true, .help = "link availabilities, each in (0, 1]" },
    { .name = "reps", .kind = RWY_OPT_KEY, RWY_AT(sweep_opts, reps),
      .help = "replications per count pair" },
    { .name = "seed", .kind = RWY_OPT_KEY, RWY_AT(sweep_opts, seed),
      .help = "seed of the entries and the link" },
    { .name = "threads", .kind = RWY_OPT_UINT, RWY_AT(sweep_opts, threads), .arg = "N",
      .min = 1, .max = 1024, .def = "the online processors",
      .help = "worker threads; the file does not depend on it" },
    { .name = "window", .kind = RWY_OPT_REAL, RWY_AT(sweep_opts, a.window), .arg = "S",
      .range = { 60, 86400 }, .unit = "s", .help = "the entries' window" },
    { .name = "min-gap", .kind = RWY_OPT_REAL, RWY_AT(sweep_opts, a.min_gap), .arg = "S",
      .range = { 0, 3600 }, .unit = "s", .help = "least time between entries of one stream" },
    { .name = "link", .kind = RWY_OPT_ENUM, RWY_AT(sweep_opts, a.link),
      .words = RWY_WORDS("bernoulli", "markov"),
      .help = "bernoulli (up with P_A at each tick, the paper's) or markov (the "
              "on/off chain of rwycap run)" },
    { .name = "tick", .kind = RWY_OPT_REAL, RWY_AT(sweep_opts, a.tick), .arg = "S",
      .range = { 0.001, 600 }, .unit = "s", .help = "how often the link is tried" },
    { .name = "mu-on", .kind = RWY_OPT_KEY, RWY_AT(sweep_opts, a.mu_on), .arg = "R",
      .help = "markov link: the rate at which a down link comes back" },
    { .name = "latency", .kind = RWY_OPT_KEY, RWY_AT(sweep_opts, a.latency), .arg = "S",
      .help = "one-way latency eps of an advisory" },
    { .name = "replan", .kind = RWY_OPT_CUSTOM, RWY_AT(sweep_opts, a.replan), .arg = "S",
      .parse = parse_replan, .format = format_seconds,
      .help = "a new advisory every S seconds while a flight flies (closed loop), "
              "0 for one at entry" },
    { .name = "sep", .kind = RWY_OPT_REAL, RWY_AT(sweep_opts, a.sep), .arg = "S",
      .range = { 0, 3600 }, .unit = "s",
      .help = "landing separation, a rule: a flight lands at least S seconds from every "
              "other, holding where its first advisory reaches it until its slot is free "
              "(0: none; closer landings are counted in n_close)" },
    { .name = "tau-msg", .kind = RWY_OPT_REAL, RWY_AT(sweep_opts, a.tau_msg), .arg = "S",
      .range = { 0, 600 }, .unit = "s",
      .help = "message time the link must stay up for, markov link only; rows say "
              "voice when above 0 (0: datalink)" },
    { .name = "ref-si", .kind = RWY_OPT_STRING, RWY_AT(sweep_opts, ref_si), .arg = "ID",
      .def = "the medoid of the straight-in flights",
      .help = "the straight-in reference trajectory" },
    { .name = "ref-dw", .kind = RWY_OPT_STRING, RWY_AT(sweep_opts, ref_dw), .arg = "ID",
      .def = "the medoid of the downwind flights",
      .help = "the downwind reference trajectory" },
    { .name = "tracks", .kind = RWY_OPT_PATH, RWY_AT(sweep_opts, src.tracks),
      .arg = "FILE", .io = RWY_IO_IN, .def = "40 synthetic demonstrations, seed 1",
      .help = "where the references come from, as for atc train" },
    { .kind = RWY_OPT_GROUP, .group = &atc_source_group, RWY_AT(sweep_opts, src) },
    { .kind = RWY_OPT_GROUP, .group = &atc_measure_group, RWY_AT(sweep_opts, a.eval) },
    { .kind = RWY_OPT_GROUP, .group = &atc_plan_group, RWY_AT(sweep_opts, a.eval.plan) },
    { .name = "resume", .kind = RWY_OPT_FLAG, RWY_AT(sweep_opts, resume),
      .help = "continue the -o file an interrupted sweep of the same settings left "
              "(rows are written in place as they are done)" },
    { .name = "progress", .kind = RWY_OPT_FLAG, RWY_AT(sweep_opts, progress),
      .help = "progress on standard error even when it is not a terminal (a line "
              "every 10 s)" },
    { .name = "quiet", .short_name = 'q', .kind = RWY_OPT_FLAG, RWY_AT(sweep_opts, quiet),
      .help = "no progress (there is some when standard error is a terminal, or "
              "with --progress)" },
};

static void sweep_init(void *opts, rwy_setup *s)
{
    sweep_opts *o = opts;
    *o = (sweep_opts){ .n_pa = 3, .pa = { 1, 0.8, 0.6 }, .reps = 2, .seed = 1,
                       .threads = rwy_online_cpus() };
    atc_aug_default(&o->a);
    atc_source_default(&o->src);
    char err[1];
    parse_counts(&o->si, "4:24:4", err, 0);
    parse_counts(&o->dw, "4:24:4", err, 0);
}

/* ---- the work ----------------------------------------------------------------- */

/* Where the rows' text goes, in row order. */
typedef struct sink {
    FILE *rows, *flights;   /* flights: NULL without --per-flight */
    atc_tracks *flown;      /* --flown: the one row's tracks */
    uint64_t written, total, start;
    size_t n_flights, unmerged;
    bool show, tty, failed;
    double t0, last;
} sink;

/* Rows done, flights a second and the time left: redrawn on a terminal
 * at most every 0.2 s, a line every 10 s elsewhere. */
static void progress(sink *k, bool final)
{
    if (!k->show)
        return;
    double t = rwy_now_s();
    if (!final && t - k->last < (k->tty ? 0.2 : 10))
        return;
    k->last = t;
    uint64_t done = k->written - k->start, left_rows = k->total - k->written;
    double rate = t > k->t0 ? (double)k->n_flights / (t - k->t0) : 0;
    double per_row = done ? (t - k->t0) / (double)done : 0, left = per_row * (double)left_rows;
    fprintf(stderr, "%satc sweep: %llu/%llu rows, %.1f flights/s, %d:%02d left%s",
            k->tty ? "\r" : "rwycap ", (unsigned long long)k->written,
            (unsigned long long)k->total, rate, (int)(left / 60), (int)fmod(left, 60),
            k->tty && !final ? " " : "\n");
}

static int sink_row(void *ctx, uint64_t row, atc_study_unit *r)
{
    sink *k = ctx;
    fputs(r->rows, k->rows);
    if (k->flights)
        fputs(r->flights, k->flights);
    if (k->flown) {
        *k->flown = r->flown;       /* one row: nothing to replace */
        r->flown = (atc_tracks){ 0 };
    }
    /* whole rows on disk, so an interrupted file is a valid one */
    if (fflush(k->rows) != 0 || ferror(k->rows)) {
        k->failed = true;
        return 1;
    }
    k->written++;
    k->n_flights += r->n_flights;
    k->unmerged += r->unmerged;
    progress(k, false);
    return 0;
}

/* The reference of a stream: by id, or its medoid. */
static const atc_track *pick_ref(const atc_tracks *t, const char *id, atc_stream s,
                                 const char *cmd, const char *opt)
{
    const atc_track *best = NULL;
    for (size_t i = 0; id && i < t->n && !best; i++)
        if (strcmp(t->v[i].id, id) == 0)
            best = &t->v[i];
    if (!id)
        best = atc_eval_medoid(t, s);
    if (!best && id)
        rwy_error(cmd, "%s %s: no track has that id", opt, id);
    else if (!best)
        rwy_error(cmd, "%s: no %s flight among the tracks", opt,
                  s == ATC_SI ? "straight-in" : "downwind");
    else if (best->n < 2) {
        rwy_error(cmd, "%s %s: the track has fewer than 2 points", opt, best->id);
        best = NULL;
    }
    return best;
}

static size_t most_of(const count_list *c)
{
    size_t m = 0;
    for (size_t i = 0; i < c->n; i++)
        m = c->v[i] > m ? c->v[i] : m;
    return m;
}

/* What options together must allow; RWY_EXIT_USAGE after the error. */
static int check_combination(const char *cmd, const sweep_opts *o)
{
    if (o->a.tau_msg > 0 && o->a.link != ATC_LINK_MARKOV) {
        rwy_error(cmd, "--tau-msg: needs --link markov (a message that must find %g s of "
                  "independent ticks up would almost never pass)", o->a.tau_msg);
        return RWY_EXIT_USAGE;
    }
    if (o->a.latency > ATC_AUG_MAX_LATENCY) {
        rwy_error(cmd, "--latency: %g s; at most %g s (the flight holds its entry course "
                  "until the advisory arrives)", o->a.latency, ATC_AUG_MAX_LATENCY);
        return RWY_EXIT_USAGE;
    }
    /* the Markov chain is drawn over the window, the flights and their waits */
    double span = o->a.window + 3600 + ATC_AUG_MAX_WAIT;
    for (size_t i = 0; o->a.link == ATC_LINK_MARKOV && i < o->n_pa; i++) {
        double periods = 2 * o->a.mu_on * (1 - o->pa[i]) * span;
        if (periods > ATC_AUG_MAX_LINK_PERIODS) {
            rwy_error(cmd, "--mu-on: %g /s at P_A %g makes %.3g link periods over %g s of "
                      "window and waits; at most %g", o->a.mu_on, o->pa[i], periods, span,
                      ATC_AUG_MAX_LINK_PERIODS);
            return RWY_EXIT_USAGE;
        }
    }
    size_t most_si = most_of(&o->si), most_dw = most_of(&o->dw);
    size_t most = most_si > most_dw ? most_si : most_dw;
    if (most > 1 && (double)(most - 1) * o->a.min_gap >= o->a.window) {
        rwy_error(cmd, "--window: %zu aircraft of a stream %g s apart need more than "
                  "%g s; allowed (N - 1) x min-gap < window", most, o->a.min_gap,
                  o->a.window);
        return RWY_EXIT_USAGE;
    }
    if (o->resume && (!o->output || strcmp(o->output, "-") == 0)) {
        rwy_error(cmd, "--resume: needs -o FILE");
        return RWY_EXIT_USAGE;
    }
    if (o->resume && (o->per_flight || o->flown)) {
        rwy_error(cmd, "--resume: not with %s, which is written whole at the end",
                  o->per_flight ? "--per-flight" : "--flown");
        return RWY_EXIT_USAGE;
    }
    if (o->flown && (o->si.n != 1 || o->dw.n != 1 || o->n_pa != 1 || o->reps != 1)) {
        rwy_error(cmd, "--flown: writes the tracks of a sweep of one row; give one --si, "
                  "one --dw, one --pa and --reps 1");
        return RWY_EXIT_USAGE;
    }
    return RWY_EXIT_OK;
}

/* The rows file: standard output, or -o written in place (new, or with
 * --resume continued after its rows, which it checks); *first the rows
 * already there.  RWY_EXIT_* after any error, the file untouched when it
 * is refused. */
static int open_rows(const rwy_call *c, const atc_study *st, const char *what, FILE **f,
                     uint64_t *first)
{
    const sweep_opts *o = c->opts;
    *first = 0;
    *f = NULL;
    char *head = NULL;
    size_t len = 0;
    FILE *h = open_memstream(&head, &len);
    if (h)
        atc_study_write_head(h, st, o->model, what);
    if (!h || fclose(h) != 0) {
        free(head);
        rwy_error(c->name, "out of memory");
        return RWY_EXIT_FAIL;
    }
    int status = RWY_EXIT_OK;
    if (!o->output || strcmp(o->output, "-") == 0)
        *f = stdout;
    else
        status = rwy_rows_open(c->name, o->output, o->resume, f);
    if (status == RWY_EXIT_OK && o->resume)
        status = rwy_rows_resume(c->name, o->output, *f, head,
                                 atc_study_units(&st->o) * st->o.n_pa, atc_study_row_verify,
                                 (void *)st, first);
    if (status == RWY_EXIT_OK && ftello(*f) <= 0 && (fputs(head, *f) < 0 || fflush(*f) != 0)) {
        rwy_error(c->name, "-o %s: %s", o->output ? o->output : "-", strerror(errno));
        status = RWY_EXIT_FAIL;
    }
    free(head);
    if (status != RWY_EXIT_OK && *f && *f != stdout) {
        fclose(*f);
        *f = NULL;
    }
    return status;
}

/* The study's rows into the open outputs; RWY_EXIT_* after any error,
 * 128 + the signal when stopped by one. */
static int run_study(const rwy_call *c, const atc_study *st, FILE *flights, FILE *flown_f,
                     const char *what)
{
    const sweep_opts *o = c->opts;
    char err[RWY_ERRLEN];
    FILE *rows = NULL;
    uint64_t first = 0;
    int status = open_rows(c, st, what, &rows, &first);
    if (status != RWY_EXIT_OK)
        return status;
    atc_tracks flown = { 0 };
    if (flights)
        fputs(ATC_STUDY_FLIGHT_COLUMNS "\n", flights);
    uint64_t total = atc_study_units(&st->o) * st->o.n_pa;
    bool tty = isatty(STDERR_FILENO);
    sink k = { .rows = rows, .flights = flights, .flown = flown_f ? &flown : NULL,
               .total = total, .written = first, .start = first, .tty = tty,
               .show = !o->quiet && (tty || o->progress), .t0 = rwy_now_s() };
    k.last = k.t0;
    int rc = 0;
    if (first == total) {
        if (!o->quiet)
            rwy_error(c->name, "%s is complete (%llu rows)", o->output,
                      (unsigned long long)first);
    } else {
        rwy_stop_install();
        rc = atc_study_run(st, first, o->threads, &rwy_stop_signal, sink_row, &k, err,
                           sizeof err);
        progress(&k, true);
    }
    if (rc == 0 && k.unmerged > 0)
        rwy_error(c->name, "warning: %zu of %zu flights found no path and did not land "
                  "(n_unmerged): a reference may be unflyable (--ref-si, --ref-dw) or the "
                  "search bound too low (--expansions %zu)", k.unmerged, k.n_flights,
                  o->a.eval.plan.max_expansions);
    if (rc == 0 && flown_f && (rc = atc_study_write_flown(flown_f, st, &flown,
                                                          &o->src.runways.v[0])) != 0)
        snprintf(err, sizeof err, "--flown %s: %s", o->flown, rwy_strerror(rc));
    atc_tracks_free(&flown);
    if (rc == RWY_ESTOP) {
        fprintf(stderr, "rwycap %s: interrupted after %llu of %llu rows; continue with "
                "--resume\n", c->name, (unsigned long long)k.written,
                (unsigned long long)total);
        status = 128 + (int)rwy_stop_signal;
    } else if (k.failed) {
        rwy_error(c->name, "-o %s: %s", o->output ? o->output : "-",
                  strerror(errno ? errno : EIO));
        status = RWY_EXIT_FAIL;
    } else if (rc != 0) {
        rwy_error(c->name, "%s", err);
        status = RWY_EXIT_FAIL;
    }
    if (rows != stdout && fclose(rows) != 0 && status == RWY_EXIT_OK) {
        rwy_error(c->name, "-o %s: %s", o->output, strerror(errno));
        status = RWY_EXIT_FAIL;
    } else if (rows == stdout && fflush(stdout) != 0 && status == RWY_EXIT_OK) {
        status = RWY_EXIT_FAIL;
    }
    return status;
}

static int sweep_exec(const rwy_call *c)
{
    const sweep_opts *o = c->opts;
    int status = check_combination(c->name, o);
    if (status != RWY_EXIT_OK)
        return status;
    /* the rows are written in place once everything is checked (open_rows);
     * the side files whole, or not at all */
    rwy_outputs out;
    FILE *flights, *flown;
    const rwy_output_req req[] = {
        { "--per-flight", o->per_flight, &flights, false },
        { "--flown", o->flown, &flown, false },
    };
    rwy_outputs_init(&out, c->name);
    atc_model m;
    status = rwy_outputs_open_all(&out, req, 2);
    if (status == RWY_EXIT_OK && (status = atc_model_load(c->name, o->model, &m)) != 0)
        rwy_outputs_abort(&out);
    if (status != RWY_EXIT_OK)
        return status;
    atc_tracks tracks = { 0 };
    atc_lattice *L = malloc(sizeof *L);
    atc_study st = {
        .o = { .si = o->si.v, .dw = o->dw.v, .n_si = o->si.n, .n_dw = o->dw.n,
               .pa = o->pa, .n_pa = o->n_pa, .reps = o->reps, .seed = o->seed,
               .aug = o->a, .voice = o->a.tau_msg > 0, .flights = flights != NULL,
               .flown = flown != NULL },
        .L = L, .m = &m,
    };
    char what[200];
    if (!L) {
        rwy_error(c->name, "out of memory");
        status = RWY_EXIT_FAIL;
    } else {
        atc_lattice_init(L);
        /* the references only: what was derived is in the header, through what */
        status = atc_source_load(&o->src, c->name, true, &tracks, what, sizeof what);
    }
    if (status == RWY_EXIT_OK &&
        ((most_of(&o->si) && !(st.ref_si = pick_ref(&tracks, o->ref_si, ATC_SI, c->name,
                                                    "--ref-si"))) ||
         (most_of(&o->dw) && !(st.ref_dw = pick_ref(&tracks, o->ref_dw, ATC_DW, c->name,
                                                    "--ref-dw")))))
        status = RWY_EXIT_USAGE;
    if (status == RWY_EXIT_OK)
        status = run_study(c, &st, flights, flown, what);
    status = status == RWY_EXIT_OK ? rwy_outputs_commit(&out)
                                   : (rwy_outputs_abort(&out), status);
    free(L);
    atc_tracks_free(&tracks);
    atc_model_free(&m);
    return status;
}

const rwy_cmd rwy_cmd_atc_sweep_entry = {
    .name = "atc sweep", .exec = sweep_exec,
    .summary = "the case study: augmented traffic over counts and P_A (sweep CSV)",
    .synopsis = synopsis, RWY_CMD_OPTIONS(sweep_options, sweep_opts, sweep_init),
};
