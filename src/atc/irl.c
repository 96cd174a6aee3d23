/* irl.c: the training loop. */
#include "irl.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../grow.h"
#include "../rng.h"
#include "fleet.h"
#include "lattice.h"

void atc_train_default(atc_train_opts *o)
{
    *o = (atc_train_opts){ .epochs = 5, .alpha = 10, .jitter_xy = 0.2, .jitter_z = 0.1,
                           .jitter_psi = 0.1, .rate = 0.01, .clip = 100, .dt = 1, .decay = 0,
                           .seen_xy = 4, .seen_z = 2, .seen_psi = 2,
                           .init = 0, .seed = 1 };
    atc_plan_default(&o->plan);
    o->plan.time_budget_s = 0;
    o->plan.max_expansions = 50000;
}

/* A cell visit: +1 by the plan, -1 by the demonstration. */
typedef struct visit {
    uint64_t cell;
    int sign;
} visit;

typedef struct visits {
    visit *v;
    size_t n, cap;
} visits;

static int visits_add(visits *vs, uint64_t cell, int sign)
{
    if (RWY_GROW(vs->v, vs->n + 1, vs->cap) != 0)
        return RWY_ENOMEM;
    vs->v[vs->n++] = (visit){ cell, sign };
    return 0;
}

static int by_cell(const void *a, const void *b)
{
    uint64_t x = ((const visit *)a)->cell, y = ((const visit *)b)->cell;
    return x < y ? -1 : x > y;
}

/* The demonstration's points, jittered (the same draws for the seeding
 * and every epoch's step would overfit the noise: each use draws anew). */
static int add_track(visits *vs, const atc_track *t, int sign, gsl_rng *r,
                     const atc_train_opts *o)
{
    for (size_t i = 0; i < t->n; i++) {
        const atc_point *p = &t->p[i];
        double x = p->x, y = p->y, z = p->z, psi = p->psi;
        if (r) {
            x += gsl_ran_gaussian_ziggurat(r, o->jitter_xy);
            y += gsl_ran_gaussian_ziggurat(r, o->jitter_xy);
            z += gsl_ran_gaussian_ziggurat(r, o->jitter_z);
            psi += gsl_ran_gaussian_ziggurat(r, o->jitter_psi);
        }
        uint64_t c;
        if (atc_model_cell(x, y, z, psi, &c) && visits_add(vs, c, sign) != 0)
            return RWY_ENOMEM;
    }
    return 0;
}

/* J(c) += alpha (net visits), clamped at 0; vs is consumed. */
static int visits_apply(atc_model *m, visits *vs, double alpha)
{
    if (vs->n > 1)
        qsort(vs->v, vs->n, sizeof *vs->v, by_cell);
    for (size_t i = 0; i < vs->n;) {
        size_t j = i;
        long net = 0;
        while (j < vs->n && vs->v[j].cell == vs->v[i].cell)
            net += vs->v[j++].sign;
        if (net != 0) {
            double w = atc_model_weight(m, vs->v[i].cell) + alpha * (double)net;
            if (atc_model_set(m, vs->v[i].cell, w > 0 ? w : 0) != 0)
                return RWY_ENOMEM;
        }
        i = j;
    }
    vs->n = 0;
    return 0;
}

void atc_irl_space_grad(const atc_model *m, const atc_track *t,
                        const atc_track *const *others, size_t n, double g[2])
{
    g[0] = g[1] = 0;
    for (size_t i = 1; i < t->n; i++) {
        const atc_point *a = &t->p[i - 1], *b = &t->p[i];
        double ds = sqrt((b->x - a->x) * (b->x - a->x) + (b->y - a->y) * (b->y - a->y) +
                         (b->z - a->z) * (b->z - a->z));
        double d[2];
        atc_model_space(m, others, n, b->x, b->y, b->z, b->t, d);
        g[0] += ds * d[0];
        g[1] += ds * d[1];
    }
}

int atc_irl_route_step(atc_model *m, const atc_track *plan, const atc_track *demo,
                       double alpha, const atc_train_opts *o, gsl_rng *r)
{
    visits vs = { 0 };
    int rc = add_track(&vs, plan, 1, r, o);
    if (rc == RWY_OK)
        rc = add_track(&vs, demo, -1, r, o);
    if (rc == RWY_OK)
        rc = visits_apply(m, &vs, alpha);
    free(vs.v);
    return rc;
}

static double clip(double v, double c)
{
    return v > c ? c : v < -c ? -c : v;
}

typedef struct trainer {
    atc_model *m;
    const atc_train_opts *o;
    atc_lattice L;
    atc_tracks expert;            /* densified */
    size_t *order, *group, ngroups;
    atc_track *plan;              /* per expert index */
    const atc_track **prev_plan, **prev_expert;
    gsl_rng *r;
    double step;                  /* this epoch's alpha */
    /* the model changes between flights: only what lasts one plan */
    atc_fleet_cache cache;
} trainer;

static void trainer_free(trainer *t)
{
    if (t->plan)
        for (size_t i = 0; i < t->expert.n; i++)
            free(t->plan[i].p);
    atc_tracks_free(&t->expert);
    free(t->plan);
    free(t->order);
    free(t->group);
    free(t->prev_plan);
    free(t->prev_expert);
    if (t->r)
        gsl_rng_free(t->r);
    atc_fleet_cache_free(&t->cache);
}

static int trainer_setup(trainer *t, const atc_tracks *demos, char *err, size_t errlen)
{
    size_t n = demos->n;
    int rc = RWY_ENOMEM;
    t->expert.v = calloc(n ? n : 1, sizeof *t->expert.v);
    t->order = malloc((n ? n : 1) * sizeof *t->order);
    t->group = malloc((n ? n : 1) * sizeof *t->group);
    t->plan = calloc(n ? n : 1, sizeof *t->plan);
    t->prev_plan = malloc((n ? n : 1) * sizeof *t->prev_plan);
    t->prev_expert = malloc((n ? n : 1) * sizeof *t->prev_expert);
    t->r = rwy_rng_new_mt();
    if (!t->expert.v || !t->order || !t->group || !t->plan || !t->prev_plan ||
        !t->prev_expert || !t->r)
        goto oom;
    for (size_t i = 0; i < n; i++) {
        if ((rc = atc_track_densify(&demos->v[i], t->o->dt, &t->expert.v[i])) != 0)
            goto oom;
        t->expert.n++;
    }
    if ((rc = atc_fleet_groups(&t->expert, t->order, t->group, &t->ngroups)) != 0)
        goto oom;
    rc = RWY_ENOMEM;
    atc_lattice_init(&t->L);
    if ((rc = atc_fleet_cache_init(&t->cache, t->m,
                                    ATC_CACHE_SPACE | ATC_CACHE_DUBINS)) != 0)
        goto oom;
    rc = RWY_ENOMEM;
    gsl_rng_set(t->r, rwy_rng_seed32(t->o->seed, 0, RWY_RNG_SI));
    /* where traffic flies: the cells of the demonstrations and their
     * neighbours, since the lattice cannot fly a track cell for cell */
    int rx = (int)t->o->seen_xy, rz = (int)t->o->seen_z, rp = (int)t->o->seen_psi;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < t->expert.v[i].n; j++) {
            const atc_point *p = &t->expert.v[i].p[j];
            for (int dx = -rx; dx <= rx; dx++)
                for (int dy = -rx; dy <= rx; dy++)
                    for (int dz = -rz; dz <= rz; dz++)
                        for (int dp = -rp; dp <= rp; dp++) {
                            uint64_t c;
                            if (atc_model_cell(p->x + dx * ATC_GRID_XY, p->y + dy * ATC_GRID_XY,
                                               p->z + dz * ATC_GRID_Z,
                                               p->psi + dp * 2 * M_PI / ATC_GRID_PSI_BINS,
                                               &c) &&
                                atc_model_weight(t->m, c) != t->o->init &&
                                atc_model_set(t->m, c, t->o->init) != 0)
                                goto oom;
                        }
        }
    return 0;
oom:
    return rwy_fail(err, errlen, rc, "out of memory");
}

/* One flight: plan, step, keep the plan for the group's later flights.
 * k indexes order[]; first is the group's first position in order[]. */
static int train_flight(trainer *t, size_t k, size_t first, atc_epoch_report *rep,
                        char *err, size_t errlen)
{
    size_t i = t->order[k];
    const atc_track *ex = &t->expert.v[i];
    size_t n = 0;
    for (size_t j = first; j < k; j++) {
        size_t e = t->order[j];
        t->prev_plan[n] = t->plan[e].n ? &t->plan[e] : &t->expert.v[e];
        t->prev_expert[n++] = &t->expert.v[e];
    }
    free(t->plan[i].p);
    t->plan[i] = (atc_track){ 0 };
    atc_plan info;
    /* learned as the demonstrations flew: their landings are not re-sequenced */
    int rc = atc_fleet_fly(&t->cache, &t->L, t->m, ex, t->prev_plan, n, &t->o->plan, 0,
                           t->o->dt, &t->plan[i], &info);
    rep->expansions += info.expansions;
    if (rc != RWY_OK && rc != RWY_EFAIL)
        return rwy_fail(err, errlen, rc, "%s: %s", ex->id,
                        rc == RWY_ENOMEM ? "out of memory" : "the cost failed");
    if (rc != RWY_OK)
        return 0;
    rep->planned++;
    rep->mean_gap_km += atc_track_gap(&t->plan[i], ex);
    double gp[2], ge[2];
    atc_irl_space_grad(t->m, &t->plan[i], t->prev_plan, n, gp);
    atc_irl_space_grad(t->m, ex, t->prev_expert, n, ge);
    if ((rc = atc_irl_route_step(t->m, &t->plan[i], ex, t->step, t->o, t->r)) != 0)
        return rwy_fail(err, errlen, rc, "out of memory");
    /* held at the separation minima: at 0 the spacing cost and its gradient
     * both vanish and it never comes back (Heathrow's L_z fell from 3 km to
     * 0 in the first epoch) */
    t->m->l_xy = fmax(ATC_SPACING_MIN_XY,
                      t->m->l_xy + t->o->rate * clip(gp[0] - ge[0], t->o->clip));
    t->m->l_z = fmax(ATC_SPACING_MIN_Z,
                     t->m->l_z + t->o->rate * clip(gp[1] - ge[1], t->o->clip));
    return 0;
}

/* Polyak averaging: with hard (shortest-path) planning the weights of two
 * routes that different flights prefer see-saw from epoch to epoch, and
 * the model is the mean of the epochs' weights instead.  sum holds each
 * cell's sum since `first` (the epoch it appeared; before, it weighed
 * `unseen`). */
typedef struct average {
    atc_model sum, first;
    double l_xy, l_z;
} average;

static int average_add(average *a, const atc_model *m, size_t epoch)
{
    for (size_t i = 0; i < m->cap; i++) {
        if (!m->key[i])
            continue;
        uint64_t c = m->key[i] - 1;
        double f = atc_model_weight(&a->first, c);
        bool fresh = f == a->first.unseen;
        if (atc_model_set(&a->sum, c, (fresh ? 0 : atc_model_weight(&a->sum, c)) + m->w[i]) != 0 ||
            (fresh && atc_model_set(&a->first, c, (double)epoch) != 0))
            return RWY_ENOMEM;
    }
    a->l_xy += m->l_xy;
    a->l_z += m->l_z;
    return 0;
}

/* The mean after `epochs` epochs into out (which holds the current
 * cells, all of them in the sums). */
static int average_take(const average *a, size_t epochs, atc_model *out)
{
    for (size_t i = 0; i < out->cap; i++) {
        if (!out->key[i])
            continue;
        uint64_t c = out->key[i] - 1;
        double first = atc_model_weight(&a->first, c);
        out->w[i] = (atc_model_weight(&a->sum, c) + out->unseen * (first - 1)) / (double)epochs;
    }
    out->l_xy = a->l_xy / (double)epochs;
    out->l_z = a->l_z / (double)epochs;
    return 0;
}

static int model_copy(atc_model *dst, const atc_model *src)
{
    atc_model_free(dst);
    *dst = *src;
    dst->key = malloc(src->cap * sizeof *dst->key);
    dst->w = malloc(src->cap * sizeof *dst->w);
    if (src->cap && (!dst->key || !dst->w)) {
        free(dst->key);
        free(dst->w);
        atc_model_init(dst);
        return RWY_ENOMEM;
    }
    if (src->cap) {
        memcpy(dst->key, src->key, src->cap * sizeof *dst->key);
        memcpy(dst->w, src->w, src->cap * sizeof *dst->w);
    }
    return 0;
}

int atc_train(atc_model *m, const atc_tracks *demos, const atc_train_opts *o,
              void (*on_epoch)(void *ctx, const atc_epoch_report *r), void *ctx, char *err,
              size_t errlen)
{
    trainer t = { .m = m, .o = o };
    int rc;
    size_t *gstart = NULL, *gorder = NULL;
    average avg = { 0 };
    atc_model mean;
    atc_model_init(&avg.sum);
    atc_model_init(&avg.first);
    atc_model_init(&mean);
    avg.first.unseen = 0;     /* 0: not yet summed */
    if ((rc = trainer_setup(&t, demos, err, errlen)) != 0)
        goto done;
    gstart = malloc((t.ngroups + 1) * sizeof *gstart);
    gorder = malloc((t.ngroups ? t.ngroups : 1) * sizeof *gorder);
    if (!gstart || !gorder) {
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        goto done;
    }
    for (size_t g = 0, k = 0; g < t.ngroups; g++) {
        while (k < t.expert.n && t.group[k] < g)
            k++;
        gstart[g] = k;
        gorder[g] = g;
    }
    gstart[t.ngroups] = t.expert.n;
    for (size_t e = 1; e <= o->epochs; e++) {
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        atc_epoch_report rep = { .epoch = e, .flights = t.expert.n };
        t.step = o->alpha * pow((double)e, -o->decay);
        gsl_ran_shuffle(t.r, gorder, t.ngroups, sizeof *gorder);
        size_t done_flights = 0;
        for (size_t g = 0; g < t.ngroups; g++) {
            size_t a = gstart[gorder[g]], b = gstart[gorder[g] + 1];
            for (size_t k = a; k < b; k++) {
                if ((rc = train_flight(&t, k, a, &rep, err, errlen)) != 0)
                    goto done;
                if (o->on_flight)
                    o->on_flight(o->flight_ctx, e, ++done_flights, t.expert.n);
            }
        }
        if (average_add(&avg, m, e) != 0 || model_copy(&mean, m) != 0 ||
            average_take(&avg, e, &mean) != 0) {
            rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
            goto done;
        }
        clock_gettime(CLOCK_MONOTONIC, &t1);
        rep.mean_gap_km = rep.planned ? rep.mean_gap_km / (double)rep.planned : NAN;
        rep.l_xy = mean.l_xy;
        rep.l_z = mean.l_z;
        rep.cells = m->n;
        rep.model = &mean;
        rep.current = m;
        rep.seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
        if (on_epoch)
            on_epoch(ctx, &rep);
    }
    if (o->epochs > 0 && model_copy(m, &mean) != 0) {
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        goto done;
    }
    snprintf(m->trained, sizeof m->trained,
             "%zu flights, %zu epochs, alpha %g, seed %llu, %zu expansions a plan", t.expert.n,
             o->epochs, o->alpha, (unsigned long long)o->seed, o->plan.max_expansions);
    rc = 0;
done:
    free(gstart);
    free(gorder);
    atc_model_free(&avg.sum);
    atc_model_free(&avg.first);
    atc_model_free(&mean);
    trainer_free(&t);
    return rc;
}
