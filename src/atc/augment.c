/* augment.c: augmented scenarios planned through the link. */
#include "augment.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../link.h"
#include "../rng.h"
#include "fleet.h"

/* A Bernoulli link that never comes up within this many ticks leaves
 * the advisory undelivered (P_A of 1e-6 would take 1e6 on average). */
#define MAX_TICKS 100000000ULL

void atc_aug_default(atc_aug_opts *o)
{
    *o = (atc_aug_opts){ .n_si = 8, .n_dw = 8, .window = 3600, .min_gap = 64, .pa = 1,
                         .link = ATC_LINK_BERNOULLI, .tick = 0.1, .mu_on = 1,
                         .tau_msg = 0, .latency = 0.5, .replan = 0, .sep = 64 };
    atc_eval_default(&o->eval);
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

bool atc_aug_entries(double *u, size_t n, double window, double min_gap)
{
    double free_span = window - (n > 0 ? (double)(n - 1) : 0) * min_gap;
    if (!(free_span > 0))
        return false;
    if (n > 1)
        qsort(u, n, sizeof *u, by_value);
    for (size_t k = 0; k < n; k++)
        u[k] = u[k] * free_span + (double)k * min_gap;
    return true;
}

bool atc_aug_tick_up(uint64_t seed, uint64_t rep, uint64_t k, double pa)
{
    uint64_t h = rwy_splitmix64(seed ^ rwy_splitmix64(rep + 0x9e3779b97f4a7c15ULL));
    double u = (double)(rwy_splitmix64(h + k) >> 11) * 0x1p-53;
    return u < pa;
}

void atc_aug_free(atc_aug_result *r)
{
    free(r->flight);
    atc_tracks_free(&r->flown);
    *r = (atc_aug_result){ 0 };
}

double atc_aug_deliver(const atc_aug_opts *o, struct rwy_link *link, uint64_t seed,
                       uint64_t rep, double t, int *rc)
{
    uint64_t k = (uint64_t)ceil(t / o->tick - 1e-9);
    uint64_t most = (uint64_t)ceil(ATC_AUG_MAX_WAIT / o->tick);
    int lrc;
    for (uint64_t tries = 0; tries < most && tries < MAX_TICKS; tries++, k++) {
        double at = (double)k * o->tick;
        bool up;
        if (o->pa >= 1)
            up = true;
        else if (o->link == ATC_LINK_BERNOULLI)
            up = atc_aug_tick_up(seed, rep, k, o->pa);
        else if ((lrc = rwy_link_pass(link, at, o->tau_msg, &up)) != RWY_OK) {
            *rc = lrc;
            return INFINITY;
        }
        if (up)
            return at + o->tau_msg + o->latency;
    }
    return INFINITY;
}

typedef struct pending {
    double delivered, entry;
    size_t i;
} pending;

/* The entry course from t_e up to (not including) t_d, every dt, then
 * the plan's points: one track. */
static int join_course(const atc_point *entry, double t_d, double dt, atc_track *plan)
{
    size_t k = 0;
    while (entry->t + (double)k * dt < t_d - 1e-9)
        k++;
    if (k == 0)
        return 0;
    atc_point *p = realloc(plan->p, (plan->n + k) * sizeof *p);
    if (!p)
        return RWY_ENOMEM;
    memmove(p + k, p, plan->n * sizeof *p);
    for (size_t j = 0; j < k; j++) {
        double s = (double)j * dt * ATC_SPEED;
        p[j] = (atc_point){ entry->t + (double)j * dt, entry->x + s * cos(entry->psi),
                            entry->y + s * sin(entry->psi), entry->z, entry->psi };
    }
    plan->p = p;
    plan->n += k;
    return 0;
}

static int draw_entries(uint64_t seed, uint64_t rep, rwy_rng_source src, size_t n,
                        const atc_aug_opts *o, double *t, char *err, size_t errlen)
{
    gsl_rng *r = rwy_rng_new_mt();
    if (!r)
        return rwy_fail(err, errlen, RWY_EGSL,
                        "GSL could not allocate a random number generator");
    gsl_rng_set(r, rwy_rng_seed32(seed, rep, src));
    for (size_t k = 0; k < n; k++)
        t[k] = gsl_rng_uniform(r);
    gsl_rng_free(r);
    if (!atc_aug_entries(t, n, o->window, o->min_gap))
        return rwy_fail(err, errlen, RWY_EINVAL, "%zu aircraft %g s apart do not fit "
                        "in a %g s window", n, o->min_gap, o->window);
    return 0;
}

/* Landings closer than o->sep to the one before, and the least interval. */
static int landing_intervals(atc_aug_result *out, const atc_aug_opts *o)
{
    double *t = malloc((out->n ? out->n : 1) * sizeof *t);
    if (!t)
        return RWY_ENOMEM;
    size_t n = 0;
    for (size_t i = 0; i < out->n; i++)
        if (out->flight[i].landed)
            t[n++] = out->flight[i].landing;
    if (n > 1)
        qsort(t, n, sizeof *t, by_value);
    out->min_interval = NAN;
    for (size_t i = 1; i < n; i++) {
        double d = t[i] - t[i - 1];
        /* as the sequencer rounds it (fleet.h) */
        out->close += t[i] < t[i - 1] + o->sep;
        out->min_interval = i == 1 ? d : fmin(out->min_interval, d);
    }
    free(t);
    return 0;
}

/* Losses of separation: pairs of aircraft both in the airspace (entry to
 * landing, out of their holds) that come within ATC_LOS_XY_KM
 * horizontally and ATC_LOS_Z_KM vertically at once, looked at every second
 * of the time they share. */
static size_t losses(const atc_tracks *flown)
{
    size_t n = 0;
    for (size_t i = 0; i < flown->n; i++)
        for (size_t j = i + 1; j < flown->n; j++) {
            const atc_track *a = &flown->v[i], *b = &flown->v[j];
            if (a->n == 0 || b->n == 0)
                continue;
            double t0 = fmax(a->p[0].t, b->p[0].t), t1 = fmin(a->p[a->n - 1].t, b->p[b->n - 1].t);
            for (double t = ceil(t0); t <= t1; t += 1) {
                double xa, ya, za, xb, yb, zb;
                if (atc_track_at(a, t, &xa, &ya, &za) && atc_track_at(b, t, &xb, &yb, &zb) &&
                    hypot(xa - xb, ya - yb) < ATC_LOS_XY_KM && fabs(za - zb) < ATC_LOS_Z_KM) {
                    n++;
                    break;
                }
            }
        }
    return n;
}

static void summarise(atc_aug_result *out, const atc_aug_opts *o)
{
    double first = INFINITY, last = -INFINITY, hold = 0, delay = 0;
    size_t advisories = 0;
    size_t dw = 0;
    for (size_t i = 0; i < out->n; i++) {
        const atc_aug_flight *f = &out->flight[i];
        first = fmin(first, f->entry);
        delay += f->delivered - f->entry + f->waited;
        advisories += f->advisories;
        if (f->stream == ATC_DW)
            dw++;
        if (!f->landed)
            continue;
        last = fmax(last, f->landing);
        if (f->stream == ATC_SI) {
            out->landed_si++;
            continue;
        }
        out->landed_dw++;
        hold += f->holding;
        out->immediate += f->holding < o->eval.immediate_km;
    }
    size_t landed = out->landed_si + out->landed_dw;
    out->throughput = landed > 0 && last > first ? 3600.0 * (double)landed / (last - first)
                                                 : NAN;
    out->immediate_fraction = dw > 0 ? (double)out->immediate / (double)dw : NAN;
    out->holding = out->landed_dw > 0 ? hold / (double)out->landed_dw : NAN;
    out->delay = advisories > 0 ? delay / (double)advisories : NAN;
}

/* The pose on a track at time t (heading from the segment there). */
static atc_point pose_at(const atc_track *t, double time)
{
    size_t i = 0;
    while (i + 2 < t->n && t->p[i + 1].t <= time)
        i++;
    const atc_point *a = &t->p[i], *b = &t->p[i + 1 < t->n ? i + 1 : i];
    double u = b->t > a->t ? (time - a->t) / (b->t - a->t) : 0;
    double psi = b != a ? atan2(b->y - a->y, b->x - a->x) : a->psi;
    return (atc_point){ time, a->x + u * (b->x - a->x), a->y + u * (b->y - a->y),
                        a->z + u * (b->z - a->z), psi < 0 ? psi + 2 * M_PI : psi };
}

/* One advisory delivered to flight f at `at`: planned from where the
 * aircraft is then (on its entry course before the first, on its track
 * after) to the reference's goal against the others' tracks; the track
 * from `at` on becomes the plan.  0 (also when no path is found: the
 * flight keeps what it had), or a code of atc_fleet_plan() with err. */
static int advise(atc_fleet_cache *cache, const atc_lattice *L, const atc_model *m,
                  const atc_track *ref, const atc_aug_opts *o, atc_aug_flight *f,
                  atc_track *tr, double at, const atc_track *const *others, size_t n,
                  char *err, size_t errlen)
{
    atc_point entry, goal, start;
    atc_fleet_ends(ref, &entry, &goal);
    entry.t = f->entry;
    if (tr->n == 0) {
        double held = (at - f->entry) * ATC_SPEED;
        start = (atc_point){ at, entry.x + held * cos(entry.psi), entry.y + held * sin(entry.psi),
                             entry.z, entry.psi };
    } else {
        start = pose_at(tr, at);
    }
    atc_track plan = { .stream = tr->stream };
    memcpy(plan.id, tr->id, sizeof plan.id);
    atc_plan info;
    /* landings sequenced: the first advisory may hold the flight where it
     * reaches it; a later one whose slot is taken is not sent */
    int r = atc_fleet_plan(cache, L, m, &start, &goal, others, n, &o->eval.plan, o->sep,
                           tr->n == 0, o->eval.dt, &plan, &info);
    f->expansions += info.expansions;
    f->advisories++;
    if (r != RWY_OK && r != RWY_EFAIL) {
        free(plan.p);
        return rwy_fail(err, errlen, r, "%s: %s", f->id,
                        r == RWY_ENOMEM ? "out of memory" : "the cost failed");
    }
    if (r != RWY_OK || plan.n == 0) {
        free(plan.p);
        return 0;
    }
    /* keep what was flown before `at`: the entry course, or the track */
    int rc;
    if (tr->n == 0) {
        rc = join_course(&entry, at, o->eval.dt, &plan);
    } else {
        size_t keep = 0;
        while (keep < tr->n && tr->p[keep].t < at - 1e-9)
            keep++;
        atc_point *p = realloc(plan.p, (plan.n + keep) * sizeof *p);
        rc = p ? 0 : RWY_ENOMEM;
        if (p) {
            memmove(p + keep, p, plan.n * sizeof *p);
            memcpy(p, tr->p, keep * sizeof *p);
            plan.p = p;
            plan.n += keep;
            /* a hold left early ends at `at` */
            plan.held[0] = tr->held[0];
            plan.held[1] = fmin(tr->held[1], at);
        }
    }
    if (rc != 0) {
        free(plan.p);
        return rwy_fail(err, errlen, rc, "out of memory");
    }
    free(tr->p);
    *tr = plan;
    return 0;
}

int atc_aug_run(const atc_lattice *L, const atc_model *m, const atc_track *ref_si,
                const atc_track *ref_dw, const atc_aug_opts *o, uint64_t seed, uint64_t rep,
                atc_aug_result *out, char *err, size_t errlen)
{
    /* this run's own, so one a thread: the model does not change here */
    atc_fleet_cache cache;
    int rc = atc_fleet_cache_init(&cache, m, o->eval.no_cache ? 0 : ATC_CACHE_ALL);
    if (rc != 0) {
        *out = (atc_aug_result){ 0 };
        atc_fleet_cache_free(&cache);
        return rwy_fail(err, errlen, rc, "out of memory");
    }
    rc = atc_aug_run_cached(&cache, L, m, ref_si, ref_dw, o, seed, rep, out, err, errlen);
    atc_fleet_cache_free(&cache);
    return rc;
}

int atc_aug_run_cached(atc_fleet_cache *cache, const atc_lattice *L, const atc_model *m,
                       const atc_track *ref_si, const atc_track *ref_dw, const atc_aug_opts *o,
                       uint64_t seed, uint64_t rep, atc_aug_result *out, char *err,
                       size_t errlen)
{
    *out = (atc_aug_result){ 0 };
    size_t n = o->n_si + o->n_dw;
    if ((o->n_si && (!ref_si || ref_si->n < 2)) || (o->n_dw && (!ref_dw || ref_dw->n < 2)))
        return rwy_fail(err, errlen, RWY_EINVAL,
                        "a reference trajectory is missing or has fewer than 2 points");
    double *t = malloc((n ? n : 1) * sizeof *t);
    pending *q = malloc((n ? n : 1) * sizeof *q);
    const atc_track **prev = malloc((n ? n : 1) * sizeof *prev);
    out->flight = calloc(n ? n : 1, sizeof *out->flight);
    out->flown.v = calloc(n ? n : 1, sizeof(atc_track));
    gsl_rng *lr = NULL;
    rwy_link link = { 0 };
    bool have_link = false;
    int rc = 0;
    if (!t || !q || !prev || !out->flight || !out->flown.v) {
        rc = RWY_ENOMEM;
        snprintf(err, errlen, "out of memory");
        goto done;
    }
    if ((rc = draw_entries(seed, rep, RWY_RNG_SI, o->n_si, o, t, err, errlen)) != 0 ||
        (rc = draw_entries(seed, rep, RWY_RNG_DW, o->n_dw, o, t + o->n_si, err, errlen)) != 0)
        goto done;
    if (o->link == ATC_LINK_MARKOV && o->pa < 1) {
        if (!(lr = rwy_rng_new_mt())) {
            rc = rwy_fail(err, errlen, RWY_EGSL,
                          "GSL could not allocate a random number generator");
            goto done;
        }
        gsl_rng_set(lr, rwy_rng_seed32(seed, rep, RWY_RNG_LINK));
        if ((rc = rwy_link_init(&link, o->pa, o->mu_on, lr)) != 0) {
            snprintf(err, errlen, "out of memory");
            goto done;
        }
        have_link = true;
    }
    /* flights in entry order (straight-in first at a tie), then their
     * advisories in delivery order */
    for (size_t i = 0; i < n; i++)
        q[i] = (pending){ .entry = t[i], .i = i };
    for (size_t a = 1; a < n; a++)
        for (size_t b = a; b > 0 && q[b].entry < q[b - 1].entry; b--) {
            pending s = q[b];
            q[b] = q[b - 1];
            q[b - 1] = s;
        }
    for (size_t k = 0; k < n; k++) {
        size_t src = q[k].i;
        atc_aug_flight *f = &out->flight[k];
        f->stream = src < o->n_si ? ATC_SI : ATC_DW;
        snprintf(f->id, sizeof f->id, "%s-%03zu", f->stream == ATC_SI ? "SI" : "DW",
                 src < o->n_si ? src + 1 : src - o->n_si + 1);
        f->entry = q[k].entry;
        f->holding = NAN;
        f->landing = f->length = NAN;
        f->delivered = atc_aug_deliver(o, &link, seed, rep, f->entry, &rc);
        if (rc != 0) {
            snprintf(err, errlen, "out of memory");
            goto done;
        }
        q[k] = (pending){ .delivered = f->delivered, .entry = f->entry, .i = k };
    }
    out->n = out->flown.n = n;
    for (size_t k = 0; k < n; k++) {
        atc_track *tr = &out->flown.v[k];
        *tr = (atc_track){ .stream = out->flight[k].stream };
        snprintf(tr->id, sizeof tr->id, "%s", out->flight[k].id);
        q[k] = (pending){ .delivered = out->flight[k].delivered, .entry = out->flight[k].entry,
                          .i = k };
    }
    /* advisories in delivery order (entry order at a tie); q[k] is flight
     * k's next one, .entry its issue time, INFINITY when none is left */
    for (;;) {
        size_t k = n;
        for (size_t j = 0; j < n; j++)
            if (isfinite(q[j].delivered) && (k == n || q[j].delivered < q[k].delivered))
                k = j;
        if (k == n)
            break;
        atc_aug_flight *f = &out->flight[k];
        atc_track *tr = &out->flown.v[k];
        double at = q[k].delivered;
        q[k].delivered = INFINITY;
        size_t np = 0;
        for (size_t j = 0; j < n; j++)
            if (j != k && out->flown.v[j].n > 0)
                prev[np++] = &out->flown.v[j];
        rc = advise(cache, L, m, f->stream == ATC_SI ? ref_si : ref_dw, o, f, tr, at, prev,
                    np, err, errlen);
        if (rc != 0)
            goto done;
        double issue = q[k].entry + o->replan;
        if (o->replan > 0 && tr->n > 0 && issue < tr->p[tr->n - 1].t) {
            q[k].entry = issue;
            q[k].delivered = atc_aug_deliver(o, &link, seed, rep, issue, &rc);
            if (rc != 0) {
                snprintf(err, errlen, "out of memory");
                goto done;
            }
            /* an advisory that would arrive after landing is not sent */
            if (q[k].delivered >= tr->p[tr->n - 1].t)
                q[k].delivered = INFINITY;
            else
                f->waited += q[k].delivered - issue;
        }
    }
    for (size_t k = 0; k < n; k++) {
        atc_aug_flight *f = &out->flight[k];
        const atc_track *tr = &out->flown.v[k];
        if (!(f->landed = tr->n > 0))
            continue;
        f->landing = tr->p[tr->n - 1].t;
        /* a hold in a stack flies its time at the planner's speed */
        f->length = atc_track_length(tr) + (tr->held[1] - tr->held[0]) * ATC_SPEED;
        if (f->stream == ATC_DW)
            f->holding = fmax(0, f->length - atc_eval_shortest(tr, o->eval.final_km));
    }
    summarise(out, o);
    out->los = losses(&out->flown);
    if ((rc = landing_intervals(out, o)) != 0)
        snprintf(err, errlen, "out of memory");
done:
    if (have_link)
        rwy_link_free(&link);
    if (lr)
        gsl_rng_free(lr);
    free(t);
    free(q);
    free(prev);
    if (rc != 0)
        atc_aug_free(out);
    return rc;
}
