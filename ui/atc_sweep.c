/* atc_sweep.c: `rwycap atc sweep`, the paper's second case study: the
 * planner over aircraft counts and P_A, written as a sweep CSV.
 *
 * The options, the loading and the files are here; the study itself (its
 * units, their rows in unit order for any thread count) is
 * src/atc/study.h.  The files appear whole or not at all.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../src/atc/lattice.h"
#include "../src/atc/study.h"
#include "../src/replicate.h"
#include "../src/sweep.h"
#include "atc.h"
#include "options.h"
#include "outfile.h"

#define MAX_COUNTS 256

typedef struct sweep_opts {
    atc_track_source src;   /* first: the shared setters take it */
    atc_aug_opts a;
    const char *model, *output, *ref_si, *ref_dw, *per_flight, *flown;
    size_t si[MAX_COUNTS], dw[MAX_COUNTS], n_si, n_dw;
    double pa[RWY_SWEEP_MAX_PA];
    size_t n_pa;
    uint64_t reps, seed;
    unsigned threads;
    bool quiet, voice;
} sweep_opts;

#define A(ctx) (&((sweep_opts *)(ctx))->a)
#define EV(ctx) (&A(ctx)->eval)
ATC_EVAL_SETTERS(EV)

/* ---- options ------------------------------------------------------------------ */

static int set_counts(size_t *v, size_t *n, const char *a, char *err, size_t len)
{
    /* LO:HI:STEP is a grid, a plain list is taken as it is */
    if (strchr(a, ':')) {
        double lo, hi, step;
        char tail;
        if (sscanf(a, "%lf:%lf:%lf%c", &lo, &hi, &step, &tail) != 3 || !(lo >= 0) ||
            !(hi >= lo) || !(step >= 1) || hi > 1000 || lo != floor(lo) ||
            step != floor(step)) {
            snprintf(err, len, "'%s' is not a grid LO:HI:STEP of whole counts (0 <= LO "
                     "<= HI <= 1000, STEP >= 1)", a);
            return -1;
        }
        *n = 0;
        for (double c = lo; c <= hi + 1e-9 && *n < MAX_COUNTS; c += step)
            v[(*n)++] = (size_t)llround(c);
        return 0;
    }
    double g[MAX_COUNTS];
    size_t k;
    if (rwy_parse_list(a, g, MAX_COUNTS, &k, err, len) != 0)
        return -1;
    for (size_t i = 0; i < k; i++)
        if (!(g[i] >= 0 && g[i] <= 1000 && g[i] == floor(g[i]))) {
            snprintf(err, len, "'%s': counts are whole numbers 0 to 1000", a);
            return -1;
        }
    for (size_t i = 0; i < k; i++)
        v[i] = (size_t)g[i];
    *n = k;
    return 0;
}

static int set_si(void *ctx, const char *a, char *err, size_t n)
{
    sweep_opts *o = ctx;
    return set_counts(o->si, &o->n_si, a, err, n);
}

static int set_dw(void *ctx, const char *a, char *err, size_t n)
{
    sweep_opts *o = ctx;
    return set_counts(o->dw, &o->n_dw, a, err, n);
}

static int set_pa(void *ctx, const char *a, char *err, size_t n)
{
    sweep_opts *o = ctx;
    if (rwy_parse_list(a, o->pa, RWY_SWEEP_MAX_PA, &o->n_pa, err, n) != 0)
        return -1;
    for (size_t i = 0; i < o->n_pa; i++)
        if (!(o->pa[i] > 0 && o->pa[i] <= 1)) {
            snprintf(err, n, "%g is out of range; allowed (0, 1]", o->pa[i]);
            return -1;
        }
    return 0;
}

static int set_reps(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_uint(a, 1, 100000, &((sweep_opts *)ctx)->reps, err, n);
}

static int set_seed(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_uint(a, 0, UINT64_MAX, &((sweep_opts *)ctx)->seed, err, n);
}

static int set_threads(void *ctx, const char *a, char *err, size_t n)
{
    uint64_t v;
    if (rwy_parse_uint(a, 1, 256, &v, err, n) != 0)
        return -1;
    ((sweep_opts *)ctx)->threads = (unsigned)v;
    return 0;
}

static int set_string(const char **dst, const char *a)
{
    *dst = a;
    return 0;
}

static int set_model(void *ctx, const char *a, char *err, size_t n)
{
    return set_string(&((sweep_opts *)ctx)->model, a);
}

static int set_output(void *ctx, const char *a, char *err, size_t n)
{
    return set_string(&((sweep_opts *)ctx)->output, a);
}

static int set_ref_si(void *ctx, const char *a, char *err, size_t n)
{
    return set_string(&((sweep_opts *)ctx)->ref_si, a);
}

static int set_ref_dw(void *ctx, const char *a, char *err, size_t n)
{
    return set_string(&((sweep_opts *)ctx)->ref_dw, a);
}

static int set_per_flight(void *ctx, const char *a, char *err, size_t n)
{
    return set_string(&((sweep_opts *)ctx)->per_flight, a);
}

static int set_flown(void *ctx, const char *a, char *err, size_t n)
{
    return set_string(&((sweep_opts *)ctx)->flown, a);
}

static int set_quiet(void *ctx, const char *a, char *err, size_t n)
{
    ((sweep_opts *)ctx)->quiet = true;
    return 0;
}

static int set_window(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 60, 86400, &A(ctx)->window, err, n);
}

static int set_min_gap(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 3600, &A(ctx)->min_gap, err, n);
}

static int set_link(void *ctx, const char *a, char *err, size_t n)
{
    if (strcmp(a, "bernoulli") == 0)
        A(ctx)->link = ATC_LINK_BERNOULLI;
    else if (strcmp(a, "markov") == 0)
        A(ctx)->link = ATC_LINK_MARKOV;
    else {
        snprintf(err, n, "'%s' is not a link; allowed bernoulli|markov", a);
        return -1;
    }
    return 0;
}

static int set_tick(void *ctx, const char *a, char *err, size_t n)
{
    if (rwy_parse_range(a, 0.001, 600, &A(ctx)->tick, err, n) != 0)
        return -1;
    return 0;
}

static int set_mu_on(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 1e-4, 1e4, &A(ctx)->mu_on, err, n);
}

static int set_latency(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 600, &A(ctx)->latency, err, n);
}

static int set_replan(void *ctx, const char *a, char *err, size_t n)
{
    if (rwy_parse_range(a, 0, 3600, &A(ctx)->replan, err, n) != 0)
        return -1;
    if (A(ctx)->replan > 0 && A(ctx)->replan < 5) {
        snprintf(err, n, "'%s' is out of range; allowed 0 (one advisory) or 5 to 3600 s", a);
        return -1;
    }
    return 0;
}

static int set_sep(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 3600, &A(ctx)->sep, err, n);
}

static int set_tau_msg(void *ctx, const char *a, char *err, size_t n)
{
    if (rwy_parse_range(a, 0, 600, &A(ctx)->tau_msg, err, n) != 0)
        return -1;
    ((sweep_opts *)ctx)->voice = A(ctx)->tau_msg > 0;
    return 0;
}


static const rwy_opt sweep_options[] = {
    { .name = "model", .short_name = 'm', .arg = "FILE", .set = set_model,
      .help = "the learned cost, from atc train (required)" },
    { .name = "output", .short_name = 'o', .arg = "FILE", .set = set_output,
      .help = "write the CSV to FILE (default: standard output)" },
    { .name = "per-flight", .arg = "FILE", .set = set_per_flight,
      .help = "also write one CSV row per flight of every row" },
    { .name = "flown", .arg = "FILE", .set = set_flown,
      .help = "also write the flown tracks (plain track form) of a sweep of one "
              "row: one --si, --dw and --pa, --reps 1" },
    { .name = "si", .arg = "LIST", .set = set_si,
      .help = "straight-in aircraft counts, a list or LO:HI:STEP (default: 4:24:4)" },
    { .name = "dw", .arg = "LIST", .set = set_dw,
      .help = "downwind aircraft counts, a list or LO:HI:STEP (default: 4:24:4)" },
    { .name = "pa", .arg = "LIST", .set = set_pa,
      .help = "link availabilities, each in (0, 1] (default: 1,0.8,0.6)" },
    { .name = "reps", .arg = "N", .set = set_reps,
      .help = "replications per count pair (default: 2)" },
    { .name = "seed", .arg = "N", .set = set_seed,
      .help = "seed of the entries and the link (default: 1)" },
    { .name = "threads", .arg = "N", .set = set_threads,
      .help = "worker threads (default: the online processors)" },
    { .name = "window", .arg = "S", .set = set_window,
      .help = "the entries' window, 60 to 86400 s (default: 3600)" },
    { .name = "min-gap", .arg = "S", .set = set_min_gap,
      .help = "least time between entries of one stream (default: 64)" },
    { .name = "link", .arg = "KIND", .set = set_link,
      .help = "bernoulli (up with P_A at each tick, the paper's) or markov (the "
              "on/off chain of rwycap run) (default: bernoulli)" },
    { .name = "tick", .arg = "S", .set = set_tick,
      .help = "how often the link is tried, 0.001 to 600 s (default: 0.1)" },
    { .name = "mu-on", .arg = "R", .set = set_mu_on,
      .help = "markov link: rate a down link comes back, per s (default: 1)" },
    { .name = "latency", .arg = "S", .set = set_latency,
      .help = "one-way latency eps of an advisory (default: 0.5)" },
    { .name = "replan", .arg = "S", .set = set_replan,
      .help = "a new advisory every S seconds while a flight flies (closed loop), "
              "0 for one at entry (default: 0)" },
    { .name = "sep", .arg = "S", .set = set_sep,
      .help = "landings closer than S seconds are counted in n_close (default: 64)" },
    { .name = "tau-msg", .arg = "S", .set = set_tau_msg,
      .help = "message time the link must stay up for, markov link only; "
              "rows say voice when above 0 (default: 0, datalink)" },
    { .name = "ref-si", .arg = "ID", .set = set_ref_si,
      .help = "the straight-in reference trajectory (default: the first "
              "straight-in flight)" },
    { .name = "ref-dw", .arg = "ID", .set = set_ref_dw,
      .help = "the downwind reference trajectory (default: the first downwind "
              "flight)" },
    { .name = "tracks", .arg = "FILE", .set = atc_source_set_tracks,
      .help = "where the references come from, as for atc train (default: "
              "synthetic demonstrations, seed 1)" },
    ATC_SOURCE_OPTIONS,
    ATC_EVAL_OPTIONS("wall-clock bound on a plan's search, 0 for none; not "
              "reproducible (default: 0)"),
    { .name = "quiet", .short_name = 'q', .set = set_quiet,
      .help = "no progress (there is none unless standard error is a terminal)" },
};

static const char synopsis[] =
    "The paper's second case study: copies of one straight-in and one downwind\n"
    "reference trajectory enter over a window, N_SI and N_DW of them, and are\n"
    "planned one advisory each through a link up with probability P_A.  Writes\n"
    "a sweep CSV over (N_SI, N_DW, P_A) that rwycap analyze and rwycap render\n"
    "contours read: throughput, immediate-turn fraction and mean downwind\n"
    "holding distance [km].";

/* ---- the work ----------------------------------------------------------------- */

/* Where the units' text goes, in unit order. */
typedef struct sink {
    FILE *rows, *flights;   /* flights: NULL without --per-flight */
    atc_tracks *flown;      /* --flown: the one unit's tracks */
    uint64_t written, units;
    bool show;
} sink;

static int sink_unit(void *ctx, uint64_t unit, atc_study_unit *r)
{
    sink *k = ctx;
    fputs(r->rows, k->rows);
    if (k->flights)
        fputs(r->flights, k->flights);
    if (k->flown) {
        *k->flown = r->flown;       /* one unit: nothing to replace */
        r->flown = (atc_tracks){ 0 };
    }
    k->written++;
    if (k->show)
        fprintf(stderr, "\ratc sweep: %llu/%llu units", (unsigned long long)k->written,
                (unsigned long long)k->units);
    return 0;
}

/* The reference of a stream: by id, or its earliest flight. */
static const atc_track *pick_ref(const atc_tracks *t, const char *id, atc_stream s,
                                 const char *cmd, const char *opt)
{
    const atc_track *best = NULL;
    for (size_t i = 0; i < t->n && !(id && best); i++) {
        const atc_track *c = &t->v[i];
        if (id ? strcmp(c->id, id) == 0
               : c->n >= 2 && atc_eval_stream(c) == s && (!best || c->p[0].t < best->p[0].t))
            best = c;
    }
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

int atc_cmd_sweep(int argc, char **argv)
{
    const char *cmd = argv[0];
    sweep_opts o = { .n_pa = 3, .pa = { 1, 0.8, 0.6 }, .reps = 2, .seed = 1 };
    atc_aug_default(&o.a);
    atc_source_default(&o.src);
    set_counts(o.si, &o.n_si, "4:24:4", NULL, 0);
    set_counts(o.dw, &o.n_dw, "4:24:4", NULL, 0);
    static const rwy_cmd_spec spec = {
        .synopsis = synopsis, .opts = sweep_options,
        .n_opts = sizeof sweep_options / sizeof sweep_options[0],
    };
    int rc = rwy_cmd_parse(argc, argv, &spec, &o, NULL, NULL);
    if (rc < 0)
        return RWY_EXIT_OK;
    if (rc != RWY_EXIT_OK)
        return rc;
    if (o.a.tau_msg > 0 && o.a.link != ATC_LINK_MARKOV) {
        rwy_error(cmd, "--tau-msg: needs --link markov (a message that must find %g s of "
                  "independent ticks up would almost never pass)", o.a.tau_msg);
        return RWY_EXIT_USAGE;
    }
    size_t most_si = 0, most_dw = 0;
    for (size_t i = 0; i < o.n_si; i++)
        most_si = o.si[i] > most_si ? o.si[i] : most_si;
    for (size_t i = 0; i < o.n_dw; i++)
        most_dw = o.dw[i] > most_dw ? o.dw[i] : most_dw;
    size_t most = most_si > most_dw ? most_si : most_dw;
    if (most > 1 && (double)(most - 1) * o.a.min_gap >= o.a.window) {
        rwy_error(cmd, "--window: %zu aircraft of a stream %g s apart need more than "
                  "%g s; allowed (N - 1) x min-gap < window", most, o.a.min_gap, o.a.window);
        return RWY_EXIT_USAGE;
    }
    if (o.flown && (o.n_si != 1 || o.n_dw != 1 || o.n_pa != 1 || o.reps != 1)) {
        rwy_error(cmd, "--flown: writes the tracks of a sweep of one row; give one --si, "
                  "one --dw, one --pa and --reps 1");
        return RWY_EXIT_USAGE;
    }
    char err[512], what[200];
    atc_model m;
    if ((rc = atc_model_load(cmd, o.model, &m)) != RWY_EXIT_OK)
        return rc;
    atc_tracks tracks = { 0 }, flown = { 0 };
    atc_lattice *L = malloc(sizeof *L);
    atc_study st = {
        .o = { .si = o.si, .dw = o.dw, .n_si = o.n_si, .n_dw = o.n_dw, .pa = o.pa,
               .n_pa = o.n_pa, .reps = o.reps, .seed = o.seed, .aug = o.a,
               .voice = o.voice, .flights = o.per_flight != NULL, .flown = o.flown != NULL },
        .L = L, .m = &m,
    };
    rwy_outfile out = { 0 }, fout = { 0 }, tout = { 0 };
    bool open = false, fopen_ = false, topen = false;
    int status = RWY_EXIT_FAIL;
    if (!L) {
        rwy_error(cmd, "out of memory");
        goto done;
    }
    atc_lattice_init(L);
    if ((status = atc_source_load(&o.src, cmd, &tracks, what, sizeof what)) != RWY_EXIT_OK)
        goto done;
    status = RWY_EXIT_USAGE;
    if ((most_si && !(st.ref_si = pick_ref(&tracks, o.ref_si, ATC_SI, cmd, "--ref-si"))) ||
        (most_dw && !(st.ref_dw = pick_ref(&tracks, o.ref_dw, ATC_DW, cmd, "--ref-dw"))))
        goto done;
    if (rwy_outfile_open(&out, o.output, err, sizeof err) != 0) {
        rwy_error(cmd, "-o %s", err);
        goto done;
    }
    open = true;
    if (o.per_flight) {
        if (rwy_outfile_open(&fout, o.per_flight, err, sizeof err) != 0) {
            rwy_error(cmd, "--per-flight %s", err);
            goto done;
        }
        fopen_ = true;
        fputs(ATC_STUDY_FLIGHT_COLUMNS "\n", fout.f);
    }
    if (o.flown) {
        if (rwy_outfile_open(&tout, o.flown, err, sizeof err) != 0) {
            rwy_error(cmd, "--flown %s", err);
            goto done;
        }
        topen = true;
    }
    status = RWY_EXIT_FAIL;
    atc_study_write_head(out.f, &st, o.model, what);
    sink k = { .rows = out.f, .flights = fopen_ ? fout.f : NULL,
               .flown = o.flown ? &flown : NULL, .units = atc_study_units(&st.o),
               .show = !o.quiet && isatty(STDERR_FILENO) };
    rc = atc_study_run(&st, o.threads ? o.threads : rwy_online_cpus(), NULL, sink_unit, &k,
                       err, sizeof err);
    if (k.show)
        fputc('\n', stderr);
    if (rc != 0) {
        rwy_error(cmd, "%s", err);
        goto done;
    }
    err[0] = '\0';
    if (topen) {
        int wrc = atc_study_write_flown(tout.f, &st, &flown, o.src.airport);
        if (wrc == RWY_ENOMEM) {
            rwy_error(cmd, "out of memory");
            goto done;
        }
        topen = false;
        if (wrc != 0 || ferror(tout.f) || rwy_outfile_commit(&tout, err, sizeof err) != 0) {
            rwy_error(cmd, "--flown %s", err[0] ? err : "write error");
            if (wrc != 0 || err[0] == '\0')
                rwy_outfile_abort(&tout);
            goto done;
        }
    }
    if (fopen_ && (ferror(fout.f) || rwy_outfile_commit(&fout, err, sizeof err) != 0)) {
        rwy_error(cmd, "--per-flight %s", err[0] ? err : "write error");
        fopen_ = false;
        goto done;
    }
    fopen_ = false;
    if (ferror(out.f) || rwy_outfile_commit(&out, err, sizeof err) != 0) {
        rwy_error(cmd, "-o %s", err[0] ? err : "write error");
        open = false;
        goto done;
    }
    open = false;
    status = RWY_EXIT_OK;
done:
    if (open)
        rwy_outfile_abort(&out);
    if (fopen_)
        rwy_outfile_abort(&fout);
    if (topen)
        rwy_outfile_abort(&tout);
    atc_tracks_free(&flown);
    free(L);
    atc_tracks_free(&tracks);
    atc_model_free(&m);
    return status;
}
