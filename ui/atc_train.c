/* atc_train.c: `rwycap atc train`, learning the planner's cost from
 * demonstrations (maximum-entropy inverse reinforcement learning). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../src/atc/demo.h"
#include "../src/atc/irl.h"
#include "../src/atc/model.h"
#include "../src/atc/track.h"
#include "atc.h"
#include "options.h"
#include "outfile.h"

typedef struct train_opts {
    atc_track_source src;   /* first: the shared setters take it */
    atc_train_opts t;
    double unseen, l_xy, l_z;
    const char *output;
    bool quiet;
} train_opts;

#define T(ctx) (&((train_opts *)(ctx))->t)

static int set_output(void *ctx, const char *a, char *err, size_t n)
{
    (void)err, (void)n;
    ((train_opts *)ctx)->output = a;
    return 0;
}

static int set_epochs(void *ctx, const char *a, char *err, size_t n)
{
    uint64_t v;
    if (rwy_parse_uint(a, 1, 1000, &v, err, n) != 0)
        return -1;
    T(ctx)->epochs = (size_t)v;
    return 0;
}

static int set_alpha(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 1e6, &T(ctx)->alpha, err, n);
}

static int set_decay(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 2, &T(ctx)->decay, err, n);
}

static int set_rate(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 10, &T(ctx)->rate, err, n);
}

static int set_unseen(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 1e6, &((train_opts *)ctx)->unseen, err, n);
}

static int set_init(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 1e6, &T(ctx)->init, err, n);
}

static int set_spacing(void *ctx, const char *a, char *err, size_t n)
{
    double v[2];
    size_t k;
    if (rwy_parse_list(a, v, 2, &k, err, n) != 0 || k != 2 || !(v[0] >= 0 && v[0] <= 100) ||
        !(v[1] >= 0 && v[1] <= 20)) {
        snprintf(err, n, "'%s' is not L_XY,L_Z (km, 0 to 100 and 0 to 20)", a);
        return -1;
    }
    ((train_opts *)ctx)->l_xy = v[0];
    ((train_opts *)ctx)->l_z = v[1];
    return 0;
}

static int set_jitter(void *ctx, const char *a, char *err, size_t n)
{
    double v[3];
    size_t k;
    if (rwy_parse_list(a, v, 3, &k, err, n) != 0 || k != 3 || !(v[0] >= 0 && v[0] <= 5) ||
        !(v[1] >= 0 && v[1] <= 2) || !(v[2] >= 0 && v[2] <= 1)) {
        snprintf(err, n, "'%s' is not XY,Z,PSI (km 0 to 5, km 0 to 2, rad 0 to 1)", a);
        return -1;
    }
    T(ctx)->jitter_xy = v[0];
    T(ctx)->jitter_z = v[1];
    T(ctx)->jitter_psi = v[2];
    return 0;
}

static int set_seen(void *ctx, const char *a, char *err, size_t n)
{
    double v[3];
    size_t k;
    if (rwy_parse_list(a, v, 3, &k, err, n) != 0 || k != 3) {
        snprintf(err, n, "'%s' is not XY,Z,PSI (whole cells, 0 to 8)", a);
        return -1;
    }
    for (int i = 0; i < 3; i++)
        if (!(v[i] >= 0 && v[i] <= 8 && v[i] == floor(v[i]))) {
            snprintf(err, n, "'%s' is not XY,Z,PSI (whole cells, 0 to 8)", a);
            return -1;
        }
    T(ctx)->seen_xy = (unsigned)v[0];
    T(ctx)->seen_z = (unsigned)v[1];
    T(ctx)->seen_psi = (unsigned)v[2];
    return 0;
}

static int set_expansions(void *ctx, const char *a, char *err, size_t n)
{
    return atc_plan_option(&T(ctx)->plan, "expansions", a, err, n);
}

static int set_plan_seconds(void *ctx, const char *a, char *err, size_t n)
{
    return atc_plan_option(&T(ctx)->plan, "plan-seconds", a, err, n);
}

static int set_seed(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_uint(a, 0, UINT64_MAX, &T(ctx)->seed, err, n);
}

static int set_quiet(void *ctx, const char *a, char *err, size_t n)
{
    (void)a, (void)err, (void)n;
    ((train_opts *)ctx)->quiet = true;
    return 0;
}

static const rwy_opt train_options[] = {
    { .name = "output", .short_name = 'o', .arg = "FILE", .set = set_output,
      .help = "write the model to FILE (default: standard output)" },
    { .name = "tracks", .arg = "FILE", .set = atc_source_set_tracks,
      .help = "demonstrations: arrival tracks, OpenSky state vectors or plain "
              "id,time,lat,lon,alt CSV (default: synthetic ones, see atc demo)" },
    { .name = "airport", .arg = "LAT,LON,ELEV", .set = atc_source_set_airport,
      .help = "the runway threshold the tracks are seen from (default: KSEA "
              "47.4502,-122.3088,131)" },
    { .name = "cut", .arg = "KM,KM,S", .set = atc_source_set_cut,
      .help = "keep each arrival's last S seconds within KM of the airport and "
              "below KM high (default: 25,3,1500, the reference's)" },
    { .name = "strict", .set = atc_source_set_strict,
      .help = "refuse a track file with a bad row (default: report and skip it)" },
    { .name = "flights", .arg = "N", .set = atc_source_set_flights,
      .help = "synthetic demonstrations when no --tracks (default: 40)" },
    { .name = "epochs", .arg = "N", .set = set_epochs, .help = "passes over the flights (default: 5)" },
    { .name = "alpha", .arg = "A", .set = set_alpha,
      .help = "route weight step a visit (default: 10)" },
    { .name = "decay", .arg = "D", .set = set_decay,
      .help = "epoch e steps by alpha e^-D (default: 0, every epoch alike)" },
    { .name = "rate", .arg = "R", .set = set_rate,
      .help = "spacing threshold step (default: 0.01)" },
    { .name = "spacing", .arg = "L_XY,L_Z", .set = set_spacing,
      .help = "starting spacing thresholds in km (default: 7.5,3)" },
    { .name = "unseen", .arg = "J", .set = set_unseen,
      .help = "route weight of cells no demonstration comes near (default: 100)" },
    { .name = "init", .arg = "J", .set = set_init,
      .help = "starting route weight of the cells they do (default: 0)" },
    { .name = "seen", .arg = "XY,Z,PSI", .set = set_seen,
      .help = "cells beside a demonstration that count as seen (default: 4,2,2)" },
    { .name = "jitter", .arg = "XY,Z,PSI", .set = set_jitter,
      .help = "deviations of the Gaussian jitter of visits in km, km, rad "
              "(default: 0.2,0.1,0.1)" },
    { .name = "expansions", .arg = "N", .set = set_expansions,
      .help = "bound on a plan's search (default: 50000)" },
    { .name = "plan-seconds", .arg = "S", .set = set_plan_seconds,
      .help = "wall-clock bound on a plan's search, 0 for none; a bound makes "
              "training depend on the machine (default: 0)" },
    { .name = "seed", .arg = "N", .set = set_seed, .help = "seed (default: 1)" },
    { .name = "quiet", .short_name = 'q', .set = set_quiet,
      .help = "no progress line per epoch on standard error" },
};

static const char synopsis[] =
    "Learns the planner's cost from demonstrations of human vectoring:\n"
    "route weights over a grid of position, height and heading, and the\n"
    "spacing thresholds, by maximum-entropy inverse reinforcement learning\n"
    "(Tolstaya et al. 2019).  Each epoch plans every flight with the current\n"
    "cost against the plans of the flights before it, and steps the weights\n"
    "towards the demonstration.  The model written is the mean of the\n"
    "epochs' weights.";

static void on_epoch(void *ctx, const atc_epoch_report *r)
{
    const train_opts *o = ctx;
    if (o->quiet)
        return;
    fprintf(stderr,
            "rwycap atc train: epoch %zu/%zu: %zu/%zu planned, gap %.3f km, L_xy %.3f km, "
            "L_z %.3f km, %zu cells, %.1f s\n",
            r->epoch, o->t.epochs, r->planned, r->flights, r->mean_gap_km, r->l_xy, r->l_z,
            r->cells, r->seconds);
}

int atc_cmd_train(int argc, char **argv)
{
    train_opts o = { .unseen = NAN, .l_xy = NAN, .l_z = NAN };
    atc_train_default(&o.t);
    atc_source_default(&o.src);
    static const rwy_cmd_spec spec = {
        .synopsis = synopsis, .opts = train_options,
        .n_opts = sizeof train_options / sizeof train_options[0],
    };
    int rc = rwy_cmd_parse(argc, argv, &spec, &o, NULL, NULL);
    if (rc < 0)
        return RWY_EXIT_OK;
    if (rc != RWY_EXIT_OK)
        return rc;
    char err[512], what[200];
    atc_tracks demos;
    o.src.seed = o.t.seed;
    rc = atc_source_load(&o.src, argv[0], &demos, what, sizeof what);
    if (rc != RWY_EXIT_OK)
        return rc;
    atc_model m;
    atc_model_init(&m);
    if (!isnan(o.unseen))
        m.unseen = o.unseen;
    if (!isnan(o.l_xy)) {
        m.l_xy = o.l_xy;
        m.l_z = o.l_z;
    }
    rwy_outfile out;
    if (rwy_outfile_open(&out, o.output, err, sizeof err) != 0) {
        rwy_error(argv[0], "-o %s", err);
        atc_tracks_free(&demos);
        return RWY_EXIT_USAGE;
    }
    if (atc_train(&m, &demos, &o.t, on_epoch, &o, err, sizeof err) != 0) {
        rwy_error(argv[0], "%s", err);
        rc = RWY_EXIT_FAIL;
        goto fail;
    }
    char trained[sizeof m.trained];
    snprintf(trained, sizeof trained, "%s", m.trained);
    snprintf(m.trained, sizeof m.trained, "%.150s: %.240s", what, trained);
    err[0] = '\0';
    if (atc_model_write(out.f, &m) != 0 || rwy_outfile_commit(&out, err, sizeof err) != 0) {
        rwy_error(argv[0], "%s", err[0] ? err : "write error");
        rc = RWY_EXIT_FAIL;
        goto fail;
    }
    atc_model_free(&m);
    atc_tracks_free(&demos);
    return RWY_EXIT_OK;
fail:
    rwy_outfile_abort(&out);
    atc_model_free(&m);
    atc_tracks_free(&demos);
    return rc;
}
