/* fleet.c: groups by overlapping windows; one flight's plan as a track. */
#include "fleet.h"

#include "field.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct start_of {
    unsigned runway;
    double t;
    const char *id;
    size_t i;
} start_of;

static int by_start(const void *a, const void *b)
{
    const start_of *x = a, *y = b;
    if (x->runway != y->runway)
        return x->runway < y->runway ? -1 : 1;
    if (x->t != y->t)
        return x->t < y->t ? -1 : 1;
    return strcmp(x->id, y->id);
}

int atc_fleet_groups(const atc_tracks *t, size_t *order, size_t *group, size_t *ngroups)
{
    start_of *s = malloc((t->n ? t->n : 1) * sizeof *s);
    if (!s)
        return RWY_ENOMEM;
    for (size_t i = 0; i < t->n; i++)
        s[i] = (start_of){ t->v[i].runway, t->v[i].n ? t->v[i].p[0].t : 0, t->v[i].id, i };
    if (t->n > 1)
        qsort(s, t->n, sizeof *s, by_start);
    double end = -INFINITY;
    size_t g = 0;
    for (size_t i = 0; i < t->n; i++) {
        order[i] = s[i].i;
        const atc_track *tr = &t->v[order[i]];
        /* a runway's traffic is its own: no shared slots, no spacing */
        bool other = i > 0 && tr->runway != t->v[order[i - 1]].runway;
        if (other)
            end = -INFINITY;
        if (i > 0 && (other || tr->n == 0 || tr->p[0].t > end))
            g++;
        group[i] = g;
        if (tr->n && tr->p[tr->n - 1].t > end)
            end = tr->p[tr->n - 1].t;
    }
    free(s);
    *ngroups = t->n ? g + 1 : 0;
    return 0;
}

/* The heading of the chord over the first (or last) ATC_CHORD_KM of a
 * track, or of the whole track when shorter. */
static double chord_heading(const atc_track *t, bool first)
{
    size_t end = first ? 0 : t->n - 1, i = end;
    double len = 0;
    while (len < ATC_CHORD_KM && (first ? i + 1 < t->n : i > 0)) {
        size_t j = first ? i + 1 : i - 1;
        len += hypot(t->p[j].x - t->p[i].x, t->p[j].y - t->p[i].y);
        i = j;
    }
    const atc_point *a = &t->p[first ? end : i], *b = &t->p[first ? i : end];
    if (a == b)
        return t->p[end].psi;
    double psi = atan2(b->y - a->y, b->x - a->x);
    return psi < 0 ? psi + 2 * M_PI : psi;
}

double atc_fleet_slot(const double *busy, size_t n, double sep, double t)
{
    /* taken: strictly inside (busy - sep, busy + sep) as rounded.  busy +
     * sep can round to less than sep after busy (4050 + 2^-41 + 64 is
     * 4114), so a move steps on until the interval, as computed, is sep:
     * then every check of it (n_close, the least interval) agrees.  Each
     * move is past a landing, so this ends within n moves. */
    for (bool moved = true; moved;) {
        moved = false;
        for (size_t k = 0; k < n; k++)
            if (t > busy[k] - sep && t < busy[k] + sep) {
                t = busy[k] + sep;
                while (t - busy[k] < sep)
                    t = nextafter(t, INFINITY);
                moved = true;
            }
    }
    return t;
}

/* The flown plan from its hold: the track starts at the fix at `from`,
 * shifted by `shift`, its landing put at exactly `land` (unless NAN). */
static int fly_held(const atc_lattice *L, const atc_plan *p, const atc_point *fix, double from,
                    double shift, double land, double dt, const char *id, atc_track *out)
{
    int rc = atc_plan_track(L, p, dt, id, out);
    if (rc != 0 || out->n == 0)
        return rc;
    for (size_t i = 0; shift > 0 && i < out->n; i++)
        out->p[i].t += shift;
    /* the slot exactly, not as the flown steps round it */
    if (isfinite(land))
        out->p[out->n - 1].t = land;
    double until = out->p[0].t;
    if (until <= from)
        return 0;
    atc_point *q = realloc(out->p, (out->n + 1) * sizeof *q);
    if (!q)
        return RWY_ENOMEM;
    memmove(q + 1, q, out->n * sizeof *q);
    q[0] = *fix;
    q[0].t = from;
    out->p = q;
    out->n++;
    out->held[0] = from;
    out->held[1] = until;
    return 0;
}

int atc_fleet_cache_init(atc_fleet_cache *c, const atc_model *m, unsigned use)
{
    *c = (atc_fleet_cache){ .use = use, .m = m };
    atc_space_memo_init(&c->space);
    for (size_t i = 0; i < ATC_CACHE_GOALS; i++)
        atc_dubins_memo_init(&c->dubins[i]);
    if (use & ATC_CACHE_ROUTE) {
        int rc = atc_route_index_build(&c->route, m);
        if (rc == RWY_ENOMEM)
            return rc;
        /* a map the index cannot hold is looked up in the model */
        c->have_route = rc == RWY_OK;
    }
    return 0;
}

void atc_fleet_cache_free(atc_fleet_cache *c)
{
    atc_route_index_free(&c->route);
    for (size_t i = 0; i < ATC_CACHE_FIELDS; i++)
        atc_field_free(&c->field[i]);
    atc_space_memo_free(&c->space);
    for (size_t i = 0; i < ATC_CACHE_GOALS; i++)
        atc_dubins_memo_free(&c->dubins[i]);
    for (size_t i = 0; i < ATC_CACHE_PLANS_KEPT; i++) {
        atc_plan_free(&c->kept[i].plan);
        atc_space_rec_free(&c->kept[i].rec);
    }
    atc_space_rec_free(&c->rec);
    atc_plan_work_free(&c->work);
    atc_route_memo_free(&c->cells);
    *c = (atc_fleet_cache){ 0 };
}

/* The Dubins memo for goal b: its own, or the next one, taken over. */
static atc_dubins_memo *dubins_for(atc_fleet_cache *c, const atc_point *b)
{
    if (!c || !(c->use & ATC_CACHE_DUBINS))
        return NULL;
    for (size_t i = 0; i < ATC_CACHE_GOALS; i++)
        if (atc_dubins_memo_for(&c->dubins[i], b))
            return &c->dubins[i];
    atc_dubins_memo *m = &c->dubins[c->next_goal];
    c->next_goal = (c->next_goal + 1) % ATC_CACHE_GOALS;
    return m;   /* the search retargets it */
}

/* The field for a plan from a to b: a kept one that fits, or one built
 * (into the cache's next slot when it keeps fields, else into *own). */
static int field_for(atc_fleet_cache *c, const atc_model *m, const atc_point *a,
                     const atc_point *b, const atc_plan_opts *o, atc_field *own,
                     const atc_field **out)
{
    if (!c || !(c->use & ATC_CACHE_FIELD)) {
        *out = own;
        return atc_field_build(own, m, a, b, o, ATC_FIELD_MARGIN);
    }
    for (size_t i = 0; i < ATC_CACHE_FIELDS; i++)
        if (atc_field_fits(&c->field[i], a, b, o, ATC_FIELD_MARGIN)) {
            *out = &c->field[i];
            return 0;
        }
    atc_field *f = &c->field[c->next_field];
    c->next_field = (c->next_field + 1) % ATC_CACHE_FIELDS;
    atc_field_free(f);
    c->field_builds++;
    *out = f;
    return atc_field_build(f, m, a, b, o, ATC_FIELD_MARGIN);
}

/* ---- plans kept from searches that met nobody ------------------------------ */

static bool same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static void field_box(const atc_field *f, double v[8])
{
    const double w[8] = { f->x0, f->y0, (double)f->nx, (double)f->ny,
                          f->gx, f->gy, f->tol_x, f->tol_y };
    memcpy(v, w, sizeof w);
}

static bool same_opts(const atc_plan_opts *a, const atc_plan_opts *b)
{
    return same_bits(a->tol_x, b->tol_x) && same_bits(a->tol_y, b->tol_y) &&
           same_bits(a->tol_z, b->tol_z) && same_bits(a->tol_psi, b->tol_psi) &&
           same_bits(a->eps0, b->eps0) && same_bits(a->eps_factor, b->eps_factor) &&
           same_bits(a->time_budget_s, b->time_budget_s) &&
           a->max_expansions == b->max_expansions && same_bits(a->deadline, b->deadline) &&
           same_bits(a->z_floor, b->z_floor) && a->guide == b->guide;
}

static bool same_goal(const atc_point *a, const atc_point *b)
{
    return same_bits(a->x, b->x) && same_bits(a->y, b->y) && same_bits(a->z, b->z) &&
           same_bits(a->psi, b->psi);
}

/* The kept search of this key, or NULL. */
static atc_kept_plan *kept_find(atc_fleet_cache *c, atc_cell c0, const atc_point *goal,
                                const atc_plan_opts *o, const atc_field *field)
{
    double box[8];
    field_box(field, box);
    for (size_t i = 0; i < ATC_CACHE_PLANS_KEPT; i++) {
        atc_kept_plan *k = &c->kept[i];
        if (k->used && memcmp(&k->c0, &c0, sizeof c0) == 0 && same_goal(&k->goal, goal) &&
            same_opts(&k->o, o) && memcmp(k->field, box, sizeof box) == 0)
            return k;
    }
    return NULL;
}

/* Whether a search from t0 against the context's others would meet
 * nobody where the kept one sampled, at the times it would sample them. */
static bool kept_clear(const atc_kept_plan *k, const atc_cost_ctx *ctx, double t0)
{
    for (size_t i = 0; i < k->rec.n; i++) {
        const atc_space_box *b = &k->rec.box[i];
        if (!(b->lo[0] <= b->hi[0]))
            continue;
        double t = atc_plan_sample_time(t0, (uint32_t)(i / ATC_COST_SAMPLES),
                                        (int)(i % ATC_COST_SAMPLES));
        for (size_t j = 0; j < ctx->n_others; j++) {
            double x, y, z;
            if (atc_track_at(ctx->others[j], t, &x, &y, &z) &&
                !atc_space_box_clear(ctx->m, b, x, y, z))
                return false;
        }
    }
    return true;
}

/* *dst = *src with its own cells and primitives.  0 or RWY_ENOMEM (dst
 * then empty). */
static int plan_copy(const atc_plan *src, atc_plan *dst)
{
    *dst = *src;
    dst->cell = NULL;
    dst->prim = NULL;
    if (src->n == 0)
        return 0;
    dst->cell = malloc(src->n * sizeof *dst->cell);
    dst->prim = malloc(src->n * sizeof *dst->prim);
    if (!dst->cell || !dst->prim) {
        atc_plan_free(dst);
        return RWY_ENOMEM;
    }
    memcpy(dst->cell, src->cell, src->n * sizeof *dst->cell);
    memcpy(dst->prim, src->prim, src->n * sizeof *dst->prim);
    return 0;
}

/* The kept plan as started at t0: what atc_plan_find would return. */
static int kept_take(const atc_kept_plan *k, double t0, atc_plan *out)
{
    if (plan_copy(&k->plan, out) != 0)
        return RWY_ENOMEM;
    out->t0 = t0;
    out->t1 = t0 + k->plan.dur;
    return k->rc;
}

/* Keeps the search just run (its plan copied, the cache's record taken). */
static void kept_store(atc_fleet_cache *c, atc_cell c0, const atc_point *goal,
                       const atc_plan_opts *o, const atc_field *field, int rc,
                       const atc_plan *p)
{
    atc_kept_plan *k = &c->kept[c->next_kept];
    atc_plan copy;
    if (plan_copy(p, &copy) != 0)
        return;   /* kept nothing: the next search runs */
    c->next_kept = (c->next_kept + 1) % ATC_CACHE_PLANS_KEPT;
    atc_plan_free(&k->plan);
    atc_space_rec old = k->rec;
    *k = (atc_kept_plan){ .used = true, .c0 = c0, .goal = *goal, .o = *o, .rc = rc,
                          .plan = copy, .rec = c->rec };
    field_box(field, k->field);
    /* the record's memory changes hands: the next search fills the old */
    c->rec = old;
}

/* atc_plan_find, or a kept plan that it would give. */
static int fleet_search(atc_fleet_cache *c, const atc_lattice *L, const atc_point *start,
                        const atc_point *goal, const atc_plan_opts *o, const atc_cost *cost,
                        atc_cost_ctx *ctx, atc_plan *out)
{
    if (!c || !(c->use & ATC_CACHE_PLANS) || o->time_budget_s != 0 || !isinf(o->deadline) ||
        !ctx->field)
        return atc_plan_find(L, start, goal, o, cost, out);
    atc_cell c0 = atc_cell_of(start->x, start->y, start->z, start->psi);
    atc_kept_plan *k = kept_find(c, c0, goal, o, ctx->field);
    if (k && kept_clear(k, ctx, start->t)) {
        c->reused++;
        return kept_take(k, start->t, out);
    }
    if (!k) {
        atc_space_rec_start(&c->rec, start->t, ATC_PRIM_S / ATC_COST_SAMPLES);
        ctx->rec = &c->rec;
    }
    int rc = atc_plan_find(L, start, goal, o, cost, out);
    ctx->rec = NULL;
    c->searches++;
    if (!k && !c->rec.touched && (rc == RWY_OK || rc == RWY_EFAIL))
        kept_store(c, c0, goal, o, ctx->field, rc, out);
    return rc;
}

int atc_fleet_plan(atc_fleet_cache *cache, const atc_lattice *L, const atc_model *m,
                   const atc_point *a, const atc_point *b, const atc_track *const *others,
                   size_t n, const atc_plan_opts *o, double sep, bool may_hold, double dt,
                   atc_track *out, atc_plan *info)
{
    if (info)
        *info = (atc_plan){ 0 };
    if (cache && cache->m != m)
        cache = NULL;
    atc_field own = { 0 };
    const atc_field *field;
    int rc = field_for(cache, m, a, b, o, &own, &field);
    if (rc != RWY_OK)
        return rc;
    double *busy = malloc((n ? n : 1) * sizeof *busy);
    if (!busy) {
        atc_field_free(&own);
        return RWY_ENOMEM;
    }
    size_t nb = 0;
    for (size_t i = 0; sep > 0 && i < n; i++)
        if (others[i]->n > 0)
            busy[nb++] = others[i]->p[others[i]->n - 1].t;
    atc_cost_ctx ctx = { .m = m, .others = others, .n_others = n, .field = field };
    if (cache && cache->have_route)
        ctx.route = &cache->route;
    if (cache && (cache->use & ATC_CACHE_SPACE)) {
        /* the others are this call's: the searches below share them */
        atc_space_memo_reset(&cache->space);
        ctx.space = &cache->space;
    }
    if (cache && cache->have_route && (cache->use & ATC_CACHE_CELLS)) {
        if (cache->cells.r && cache->cells.L != L)
            atc_route_memo_free(&cache->cells);
        /* without the memory for it, the plans are the same without it */
        if (!cache->cells.r)
            atc_route_memo_init(&cache->cells, &cache->route, L, ATC_CACHE_CELLS_KEPT);
        if (cache->cells.r)
            ctx.route_memo = &cache->cells;
    }
    atc_cost cost = { .j = atc_model_cost, .guide = atc_model_guide, .ctx = &ctx,
                      .route = atc_model_route_at, .space = atc_model_space_at,
                      .dubins = dubins_for(cache, b), .work = cache ? &cache->work : NULL,
                      .focus = ctx.space ? atc_model_focus : NULL };
    atc_point start = *a;
    atc_plan p = { 0 }, last = { 0 };
    size_t expansions = 0;
    double shift = 0, land = NAN;
    for (int tries = 0;; tries++) {
        rc = fleet_search(cache, L, &start, b, o, &cost, &ctx, &p);
        expansions += p.expansions;
        if (rc == RWY_EFAIL && tries > 0) {
            /* no path from the later start: the one before, flown later */
            atc_plan_free(&p);
            p = last;
            last = (atc_plan){ 0 };
            shift = land - p.t1;
            rc = RWY_OK;
            break;
        }
        if (rc != RWY_OK || nb == 0)
            break;
        land = atc_fleet_slot(busy, nb, sep, p.t1);
        if (land == p.t1)
            break;
        if (!may_hold) {
            rc = RWY_EFAIL;
            break;
        }
        if (tries == ATC_SLOT_REPLANS) {
            shift = land - p.t1;
            break;
        }
        start.t += land - p.t1;
        atc_plan_free(&last);
        last = p;
        p = (atc_plan){ 0 };
    }
    atc_plan_free(&last);
    free(busy);
    atc_field_free(&own);
    atc_stream stream = out->stream;
    char id[sizeof out->id];
    memcpy(id, out->id, sizeof id);
    *out = (atc_track){ .stream = stream };
    memcpy(out->id, id, sizeof id);
    if (rc == RWY_OK)
        rc = fly_held(L, &p, a, a->t, shift, land, dt, id, out);
    if (rc != RWY_OK) {
        free(out->p);
        *out = (atc_track){ .stream = stream };
        memcpy(out->id, id, sizeof id);
    }
    if (info) {
        *info = p;
        info->cell = NULL;
        info->prim = NULL;
        info->expansions = expansions;
    }
    atc_plan_free(&p);
    return rc;
}

int atc_fleet_fly(atc_fleet_cache *cache, const atc_lattice *L, const atc_model *m,
                  const atc_track *track, const atc_track *const *others, size_t n,
                  const atc_plan_opts *o, double sep, double dt, atc_track *out,
                  atc_plan *info)
{
    *out = (atc_track){ .stream = track->stream };
    snprintf(out->id, sizeof out->id, "%s", track->id);
    if (track->n == 0) {
        if (info)
            *info = (atc_plan){ 0 };
        return RWY_EFAIL;
    }
    atc_point a, b;
    atc_fleet_ends(track, &a, &b);
    return atc_fleet_plan(cache, L, m, &a, &b, others, n, o, sep, true, dt, out, info);
}

void atc_fleet_ends(const atc_track *track, atc_point *a, atc_point *b)
{
    /* headings from the first and last kilometre: a single point's
     * heading carries the track's noise */
    *a = track->p[0];
    *b = track->p[track->n - 1];
    a->psi = chord_heading(track, true);
    b->psi = chord_heading(track, false);
}
