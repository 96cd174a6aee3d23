/* atc_train.c: `rwycap atc train`, learning the planner's cost from
 * demonstrations (maximum-entropy inverse reinforcement learning). */
#include <math.h>
#include <stdio.h>
#include <unistd.h>

#include "../../src/atc/irl.h"
#include "../../src/atc/model.h"
#include "../cli/outfile.h"
#include "../cli/resume.h"
#include "../commands.h"
#include "atc.h"

typedef struct train_opts {
    atc_track_source src;
    atc_train_opts t;
    double unseen, spacing[2];
    double jitter[3], seen[3];   /* copied into t: the model's types differ */
    const char *output;
    bool quiet, progress;
    bool tty, drawn;        /* progress: on a terminal; a line is up */
    double t0, shown;       /* s: training began, progress last shown */
} train_opts;

static const char synopsis[] =
    "Learns the planner's cost from demonstrations of human vectoring:\n"
    "route weights over a grid of position, height and heading, and the\n"
    "spacing thresholds, by maximum-entropy inverse reinforcement learning\n"
    "(Tolstaya et al. 2019).  Each epoch plans every flight with the current\n"
    "cost against the plans of the flights before it, and steps the weights\n"
    "towards the demonstration.  The model written is the mean of the\n"
    "epochs' weights.";

static const rwy_opt train_options[] = {
    RWY_OPT_OUTPUT(train_opts, output, "the model"),
    { .name = "tracks", .kind = RWY_OPT_PATH, RWY_AT(train_opts, src.tracks),
      .arg = "FILE", .io = RWY_IO_IN, .def = "synthetic ones",
      .help = "demonstrations: arrival tracks, OpenSky state vectors or plain "
              "id,time,lat,lon,alt CSV" },
    { .kind = RWY_OPT_GROUP, .group = &atc_source_group, RWY_AT(train_opts, src) },
    { .name = "flights", .kind = RWY_OPT_UINT, RWY_AT(train_opts, src.flights),
      .arg = "N", .min = 1, .max = 100000,
      .help = "synthetic demonstrations when no --tracks" },
    { .name = "epochs", .kind = RWY_OPT_UINT, RWY_AT(train_opts, t.epochs), .arg = "N",
      .min = 1, .max = 1000, .help = "passes over the flights" },
    { .name = "alpha", .kind = RWY_OPT_REAL, RWY_AT(train_opts, t.alpha), .arg = "A",
      .range = { 0, 1e6 }, .help = "route weight step a visit" },
    { .name = "decay", .kind = RWY_OPT_REAL, RWY_AT(train_opts, t.decay), .arg = "D",
      .range = { 0, 2 }, .help = "epoch e steps by alpha e^-D (0: every epoch alike)" },
    { .name = "rate", .kind = RWY_OPT_REAL, RWY_AT(train_opts, t.rate), .arg = "R",
      .range = { 0, 10 }, .help = "spacing threshold step" },
    { .name = "spacing", .kind = RWY_OPT_LIST, RWY_AT(train_opts, spacing),
      .arg = "L_XY,L_Z", .unit = "km",
      .ranges = (const rwy_range[]){ { .lo = 0, .hi = 100 }, { .lo = 0, .hi = 20 } },
      .help = "starting spacing thresholds in km" },
    { .name = "unseen", .kind = RWY_OPT_REAL, RWY_AT(train_opts, unseen), .arg = "J",
      .range = { 0, 1e6 }, .help = "route weight of cells no demonstration comes near" },
    { .name = "init", .kind = RWY_OPT_REAL, RWY_AT(train_opts, t.init), .arg = "J",
      .range = { 0, 1e6 }, .help = "starting route weight of the cells they do" },
    { .name = "seen", .kind = RWY_OPT_LIST, RWY_AT(train_opts, seen), .arg = "XY,Z,PSI",
      .range = { 0, 8 }, .whole = true,
      .help = "cells beside a demonstration that count as seen" },
    { .name = "jitter", .kind = RWY_OPT_LIST, RWY_AT(train_opts, jitter),
      .arg = "XY,Z,PSI",
      .ranges = (const rwy_range[]){ { .lo = 0, .hi = 5 }, { .lo = 0, .hi = 2 },
                                     { .lo = 0, .hi = 1 } },
      .help = "deviations of the Gaussian jitter of visits in km, km, rad" },
    { .kind = RWY_OPT_GROUP, .group = &atc_plan_group, RWY_AT(train_opts, t.plan) },
    { .name = "seed", .kind = RWY_OPT_KEY, RWY_AT(train_opts, t.seed),
      .help = "seed of the jitter and of the synthetic demonstrations" },
    { .name = "progress", .kind = RWY_OPT_FLAG, RWY_AT(train_opts, progress),
      .help = "progress within each epoch on standard error even when it is not a "
              "terminal (a line every 10 s)" },
    { .name = "quiet", .short_name = 'q', .kind = RWY_OPT_FLAG, RWY_AT(train_opts, quiet),
      .help = "no progress on standard error (a line per epoch, and within one on a "
              "terminal or with --progress)" },
};

static void train_init(void *opts, rwy_setup *s)
{
    train_opts *o = opts;
    atc_model m;
    atc_model_init(&m);
    atc_train_default(&o->t);
    atc_source_default(&o->src);
    o->unseen = m.unseen;
    o->spacing[0] = m.l_xy;
    o->spacing[1] = m.l_z;
    o->jitter[0] = o->t.jitter_xy;
    o->jitter[1] = o->t.jitter_z;
    o->jitter[2] = o->t.jitter_psi;
    o->seen[0] = o->t.seen_xy;
    o->seen[1] = o->t.seen_z;
    o->seen[2] = o->t.seen_psi;
}

/* Within an epoch: flights planned, flights a second, the time left of
 * all epochs; redrawn on a terminal at most every 0.2 s, a line every
 * 10 s elsewhere.  The epoch's line replaces it. */
static void on_flight(void *ctx, size_t epoch, size_t done, size_t total)
{
    train_opts *o = ctx;
    double t = rwy_now_s();
    if (t - o->shown < (o->tty ? 0.2 : 10))
        return;
    o->shown = t;
    double flights = (double)((epoch - 1) * total + done), rate = flights / (t - o->t0);
    double left = ((double)(o->t.epochs * total) - flights) / rate;
    fprintf(stderr, "%satc train: epoch %zu/%zu: %zu/%zu flights, %.1f flights/s, %d:%02d "
            "left%s", o->tty ? "\r" : "rwycap ", epoch, o->t.epochs, done, total, rate,
            (int)(left / 60), (int)fmod(left, 60), o->tty ? " " : "\n");
    o->drawn = o->tty;
}

static void on_epoch(void *ctx, const atc_epoch_report *r)
{
    train_opts *o = ctx;
    if (o->quiet)
        return;
    if (o->drawn)
        fputs("\r\033[K", stderr);
    o->drawn = false;
    fprintf(stderr,
            "rwycap atc train: epoch %zu/%zu: %zu/%zu planned, gap %.3f km, L_xy %.3f km, "
            "L_z %.3f km, %zu cells, %.1f s\n",
            r->epoch, o->t.epochs, r->planned, r->flights, r->mean_gap_km, r->l_xy, r->l_z,
            r->cells, r->seconds);
}

static int train_exec(const rwy_call *c)
{
    train_opts *o = c->opts;
    o->t.jitter_xy = o->jitter[0];
    o->t.jitter_z = o->jitter[1];
    o->t.jitter_psi = o->jitter[2];
    o->t.seen_xy = (unsigned)o->seen[0];
    o->t.seen_z = (unsigned)o->seen[1];
    o->t.seen_psi = (unsigned)o->seen[2];
    o->src.seed = o->t.seed;
    rwy_outputs out;
    FILE *f;
    rwy_outputs_init(&out, c->name);
    int status = rwy_outputs_open(&out, "-o", o->output, &f);
    if (status != RWY_EXIT_OK)
        return status;
    char err[RWY_ERRLEN], what[200];
    atc_tracks demos;
    if ((status = atc_source_load(&o->src, c->name, o->quiet, &demos, what, sizeof what)) !=
        RWY_EXIT_OK) {
        rwy_outputs_abort(&out);
        return status;
    }
    atc_model m;
    atc_model_init(&m);
    m.unseen = o->unseen;
    m.l_xy = o->spacing[0];
    m.l_z = o->spacing[1];
    o->tty = isatty(STDERR_FILENO);
    if (!o->quiet && (o->tty || o->progress)) {
        o->t.on_flight = on_flight;
        o->t.flight_ctx = o;
    }
    o->t0 = o->shown = rwy_now_s();
    int rc = atc_train(&m, &demos, &o->t, on_epoch, o, err, sizeof err);
    if (rc == 0) {
        char trained[sizeof m.trained];
        snprintf(trained, sizeof trained, "%s", m.trained);
        snprintf(m.trained, sizeof m.trained, "%.150s: %.240s", what, trained);
        if ((rc = atc_model_write(f, &m)) != 0)
            snprintf(err, sizeof err, "%s: write error", o->output ? o->output : "-");
    }
    atc_model_free(&m);
    atc_tracks_free(&demos);
    return rwy_outputs_end(&out, rc, err);
}

const rwy_cmd rwy_cmd_atc_train_entry = {
    .name = "atc train", .exec = train_exec,
    .summary = "learn the planner's cost from demonstrations (model file)",
    .synopsis = synopsis, RWY_CMD_OPTIONS(train_options, train_opts, train_init),
};
