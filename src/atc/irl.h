/* irl.h: learning the cost from demonstrations (maximum-entropy inverse
 * reinforcement learning, as in Tolstaya et al., IROS 2019; doc/autoatc.md).
 *
 * Before the first epoch every cell the demonstrations visit (their
 * tracks densified to dt along a cubic spline) and its neighbours up to
 * seen_xy cells away in x and y and seen_z, seen_psi in height and
 * heading are set to `init`; other cells stay `unseen`.  The lattice
 * cannot fly a track cell for cell (its 180 degree turn strays 0.4 km
 * and 0.15 km in height from the demonstrations' near the top), so cells
 * just beside the traffic count as seen.  An
 * epoch visits the groups of overlapping flights in shuffled order and,
 * within a group, the flights in start order.  For each flight: plan
 * from its first to its last state with the current cost against the
 * plans of the group's earlier flights, fly the plan at dt, and step:
 *   J_route(c) += alpha (visits of c by the plan - jittered visits by the
 *                 demonstration), then clamp at 0;
 *   L_xy, L_z  += rate clip(dJ_space/dL along the plan - along the
 *                 demonstration, +-clip), held at ATC_SPACING_MIN_XY and
 *                 ATC_SPACING_MIN_Z,
 * the demonstration's gradient taken against the group's earlier
 * demonstrations, the plan's against the earlier plans (a flight that
 * found no plan stands in by its demonstration).
 *
 * The model returned is the mean of the weights (and thresholds) at the
 * end of each epoch: planning picks one route or another outright, so
 * the weights of routes that different flights prefer see-saw from epoch
 * to epoch, and their mean settles where a single epoch's do not.  Each
 * epoch's step is alpha e^-decay.
 *
 * Training is deterministic for a seed when the plan options' time
 * budget is 0 (the expansion bound ends each search).
 */
#ifndef ATC_IRL_H
#define ATC_IRL_H

/* The least spacing thresholds training keeps [km].  The cost is
 * u max(L_xy - d_xy, 0) max(L_z - |dz|, 0): at L = 0 it and its gradient
 * vanish, so a threshold that reaches 0 never recovers.  Horizontally the
 * radar separation minimum, 3 NM; vertically twice the 1,000 ft minimum,
 * so that an aircraft at the minimum still costs half the term's peak
 * (at L_z = 1,000 ft it would cost nothing). */
#define ATC_SPACING_MIN_XY 5.556
#define ATC_SPACING_MIN_Z 0.6096

#include <gsl/gsl_rng.h>
#include <stdint.h>

#include "model.h"
#include "plan.h"
#include "track.h"

typedef struct atc_train_opts {
    size_t epochs;              /* 5 */
    double alpha;               /* 10 */
    double decay;               /* epoch e steps by alpha e^-decay: 0 */
    double jitter_xy, jitter_z, jitter_psi; /* 0.1 km, 0.05 km, 0.05 rad */
    double rate, clip;          /* 0.01, 100 */
    double dt;                  /* 1 s */
    double init;                /* 0 */
    unsigned seen_xy, seen_z, seen_psi; /* 4, 2, 2 cells */
    uint64_t seed;              /* 1 */
    atc_plan_opts plan;         /* defaults, time budget 0, 50000 expansions */
    /* Optional: hears after each flight planned (epoch from 1, flights
     * done in it, of total), for progress. */
    void (*on_flight)(void *ctx, size_t epoch, size_t done, size_t total);
    void *flight_ctx;
} atc_train_opts;

void atc_train_default(atc_train_opts *o);

typedef struct atc_epoch_report {
    size_t epoch;               /* from 1 */
    size_t flights, planned;
    double mean_gap_km;         /* plan vs demonstration (atc_track_gap) */
    double l_xy, l_z;           /* after the epoch */
    size_t cells;               /* route cells held */
    size_t expansions;
    double seconds;
    const atc_model *model;     /* the mean of the epochs so far (valid
                                   during the call) */
    const atc_model *current;   /* this epoch's own weights */
} atc_epoch_report;

/* Trains m (which holds the starting thresholds and unseen weight) on
 * the demonstrations; on_epoch (may be NULL) hears after each epoch.
 * 0, or RWY_ENOMEM, RWY_EGSL (densifying a track) or RWY_EINVAL (a failing
 * cost) with a reason in err.  A flight without a plan is not an error. */
int atc_train(atc_model *m, const atc_tracks *demos, const atc_train_opts *o,
              void (*on_epoch)(void *ctx, const atc_epoch_report *r), void *ctx, char *err,
              size_t errlen);

/* One flight's route step: J(c) += alpha (visits of c by plan's points -
 * by demo's), clamped at 0, each point jittered by o's deviations when r
 * is given.  0 or RWY_ENOMEM. */
int atc_irl_route_step(atc_model *m, const atc_track *plan, const atc_track *demo,
                       double alpha, const atc_train_opts *o, gsl_rng *r);

/* The derivative of a path's spacing cost, sum over its segments of
 * length x dJ_space/dL at the segment's end, by (L_xy, L_z), against
 * others[0..n). */
void atc_irl_space_grad(const atc_model *m, const atc_track *t,
                        const atc_track *const *others, size_t n, double g[2]);

#endif
