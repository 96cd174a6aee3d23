/* plan.c: ARA* over the lattice.
 *
 * States live in one growing pool, found by an open-addressing hash of
 * their packed (cell, depth) key; OPEN is a binary heap of pool indices
 * with each state's heap position kept in the state, so an improved g is a
 * sift-up.  Goal states are terminal: a path through one costs more than
 * stopping there. */
#include "plan.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../grow.h"
#include "../rng.h"
#include "dubins.h"
#include "hypot.h"

void atc_plan_default(atc_plan_opts *o)
{
    *o = (atc_plan_opts){ .tol_x = 0.5, .tol_y = 0.5, .tol_z = 0.25, .tol_psi = 0.125,
                          .eps0 = 4.0, .eps_factor = 0.8, .time_budget_s = 30,
                          .max_expansions = 200000, .deadline = INFINITY, .z_floor = NAN,
                          .guide = ATC_GUIDE_DUBINS };
}

enum { CLOSED = 1, INCONS = 2 };

typedef struct node {
    atc_cell c;
    uint32_t depth, parent, heap; /* heap: position + 1, 0 when not in OPEN */
    double g, hb, hg;
    int8_t prim;
    uint8_t flags;
} node;

typedef struct search {
    const atc_lattice *L;
    const atc_plan_opts *o;
    const atc_point *goal;
    const atc_cost *cost;
    double t0;
    int32_t iz_floor;
    node *pool;
    size_t n, cap;
    atc_plan_slot *table;         /* a slot is empty unless of this gen */
    size_t tcap;
    uint32_t gen;
    uint32_t *heap;
    double *key;
    size_t hn, hcap, kcap;
    uint32_t *incons;
    size_t in, icap;
    double eps;
    bool use_guide;
    /* the best path found: its last whole state + 1 (0 none), the
     * primitive from there and the cost samples flown of it */
    uint32_t best;
    int best_prim, best_upto;
    double best_g;
    double z_floor;
    size_t expansions;
    struct timespec began;
} search;

/* ---- keys and the hash table ------------------------------------------ */

static bool pack(atc_cell c, uint32_t depth, uint64_t *k)
{
    if (depth > 32767 || !atc_cell_key(c, k))
        return false;
    *k |= (uint64_t)depth << 49;
    return true;
}

static uint64_t node_key(const node *n)
{
    uint64_t k = 0;
    pack(n->c, n->depth, &k);
    return k;
}

static int table_grow(search *s)
{
    size_t cap = s->tcap ? 2 * s->tcap : 1 << 16;
    /* calloc'd slots are of gen 0, never a search's */
    atc_plan_slot *t = calloc(cap, sizeof *t);
    if (!t)
        return RWY_ENOMEM;
    for (size_t i = 0; i < s->n; i++) {
        uint64_t k = node_key(&s->pool[i]);
        size_t h = rwy_splitmix64(k) & (cap - 1);
        while (t[h].gen == s->gen)
            h = (h + 1) & (cap - 1);
        t[h] = (atc_plan_slot){ .key = k, .id = (uint32_t)i, .gen = s->gen };
    }
    free(s->table);
    s->table = t;
    s->tcap = cap;
    return 0;
}

/* The state's pool index, inserting a fresh one (g = inf) when new;
 * *fresh tells which.  -1 when out of memory.  The key k (pack()) is
 * the state's whole identity, so a probe reads only the table. */
static long state_get(search *s, atc_cell c, uint32_t depth, uint64_t k, bool *fresh)
{
    if (2 * (s->n + 1) > s->tcap && table_grow(s) != 0)
        return -1;
    size_t h = rwy_splitmix64(k) & (s->tcap - 1);
    for (; s->table[h].gen == s->gen; h = (h + 1) & (s->tcap - 1))
        if (s->table[h].key == k) {
            *fresh = false;
            return (long)s->table[h].id;
        }
    if (s->n + 1 >= UINT32_MAX || RWY_GROW(s->pool, s->n + 1, s->cap) != 0)
        return -1;
    s->pool[s->n] = (node){ .c = c, .depth = depth, .g = INFINITY, .prim = -1 };
    s->table[h] = (atc_plan_slot){ .key = k, .id = (uint32_t)s->n, .gen = s->gen };
    *fresh = true;
    return (long)s->n++;
}

/* ---- the heap ---------------------------------------------------------- */

static void heap_set(search *s, size_t i, uint32_t id, double k)
{
    s->heap[i] = id;
    s->key[i] = k;
    s->pool[id].heap = (uint32_t)i + 1;
}

static void heap_up(search *s, size_t i)
{
    uint32_t id = s->heap[i];
    double k = s->key[i];
    while (i > 0) {
        size_t p = (i - 1) / 2;
        if (s->key[p] <= k)
            break;
        heap_set(s, i, s->heap[p], s->key[p]);
        i = p;
    }
    heap_set(s, i, id, k);
}

static void heap_down(search *s, size_t i)
{
    uint32_t id = s->heap[i];
    double k = s->key[i];
    for (;;) {
        size_t c = 2 * i + 1;
        if (c >= s->hn)
            break;
        if (c + 1 < s->hn && s->key[c + 1] < s->key[c])
            c++;
        if (s->key[c] >= k)
            break;
        heap_set(s, i, s->heap[c], s->key[c]);
        i = c;
    }
    heap_set(s, i, id, k);
}

static double priority(const search *s, const node *n)
{
    return n->g + s->eps * (s->use_guide ? n->hg : n->hb);
}

static int heap_push(search *s, uint32_t id)
{
    node *n = &s->pool[id];
    if (n->heap) {
        s->key[n->heap - 1] = priority(s, n);
        heap_up(s, n->heap - 1);
        return 0;
    }
    if (RWY_GROW(s->heap, s->hn + 1, s->hcap) != 0 ||
        RWY_GROW(s->key, s->hn + 1, s->kcap) != 0)
        return RWY_ENOMEM;
    s->heap[s->hn] = id;
    s->key[s->hn] = priority(s, n);
    n->heap = (uint32_t)++s->hn;
    heap_up(s, s->hn - 1);
    return 0;
}

static uint32_t heap_pop(search *s)
{
    uint32_t top = s->heap[0];
    s->pool[top].heap = 0;
    if (--s->hn > 0) {
        heap_set(s, 0, s->heap[s->hn], s->key[s->hn]);
        heap_down(s, 0);
    }
    return top;
}

/* ---- heuristics -------------------------------------------------------- */

static double excess(double d, double tol)
{
    return fmax(fabs(d) - tol, 0);
}

/* The least length still to fly: what the distance to the box, the
 * height and the heading still to change take at the lattice's fastest
 * rates (any part of a primitive moves at most a fraction of them) times
 * the shortest primitive.  J >= 0 makes a path cost at least its length. */
static double bound_length(const atc_lattice *L, atc_cell c, const atc_point *g,
                           const atc_plan_opts *o)
{
    double x, y, z, psi;
    atc_cell_centre(c, &x, &y, &z, &psi);
    double e = atc_hypot(excess(x - g->x, o->tol_x), excess(y - g->y, o->tol_y)) / L->rate_xy;
    double ez = excess(z - g->z, o->tol_z) / L->rate_z;
    double epsi = excess(atc_angle_diff(psi, g->psi), o->tol_psi) / L->rate_psi;
    return L->min_length * fmax(e, fmax(ez, epsi));
}

double atc_plan_h_bound(const atc_lattice *L, atc_cell c, double t, const atc_point *goal,
                        const atc_plan_opts *o)
{
    double h = bound_length(L, c, goal, o);
    if (t + h / L->min_length * ATC_PRIM_S > o->deadline + 1e-9)
        return INFINITY;
    return h;
}

/* ---- the Dubins memo ------------------------------------------------------ */

/* Beyond this many lengths a memo keeps no more (64 MB). */
#define MEMO_MAX ((size_t)1 << 21)

void atc_dubins_memo_init(atc_dubins_memo *m)
{
    *m = (atc_dubins_memo){ .gx = NAN };
}

void atc_dubins_memo_free(atc_dubins_memo *m)
{
    free(m->slot);
    atc_dubins_memo_init(m);
}

static bool same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

bool atc_dubins_memo_for(const atc_dubins_memo *m, const atc_point *goal)
{
    return same_bits(m->gx, goal->x) && same_bits(m->gy, goal->y) &&
           same_bits(m->gpsi, goal->psi);
}

/* Empty, for lengths to goal. */
static void memo_retarget(atc_dubins_memo *m, const atc_point *goal)
{
    if (m->slot)
        memset(m->slot, 0, m->cap * sizeof *m->slot);
    m->n = 0;
    m->gx = goal->x;
    m->gy = goal->y;
    m->gpsi = goal->psi;
}

static size_t memo_home(const atc_dubins_memo *m, uint64_t key)
{
    return rwy_splitmix64(key) & (m->cap - 1);
}

static int memo_grow(atc_dubins_memo *m)
{
    size_t cap = m->cap ? 2 * m->cap : 4096;
    atc_dubins_slot *v = calloc(cap, sizeof *v);
    if (!v)
        return RWY_ENOMEM;
    atc_dubins_memo old = *m;
    m->slot = v;
    m->cap = cap;
    for (size_t i = 0; i < old.cap; i++)
        if (old.slot[i].key) {
            size_t h = memo_home(m, old.slot[i].key);
            while (v[h].key)
                h = (h + 1) & (cap - 1);
            v[h] = old.slot[i];
        }
    free(old.slot);
    return 0;
}

/* The Dubins length from c's centre (q0) to the goal (q1), as computed
 * the first time; a full memo, one out of memory, or a cell too far out
 * to pack computes it again. */
static double memo_length(atc_dubins_memo *m, atc_cell c, const double q0[3],
                          const double q1[3])
{
    if (c.ix <= -(1 << 24) || c.ix >= 1 << 24 || c.iy <= -(1 << 24) || c.iy >= 1 << 24 ||
        m->n >= MEMO_MAX || (2 * (m->n + 1) > m->cap && memo_grow(m) != 0))
        return atc_dubins_length(q0, q1, ATC_TURN_RADIUS);
    uint64_t key = (uint64_t)(c.ix + (1 << 24)) << 39 | (uint64_t)(c.iy + (1 << 24)) << 14 |
                   (uint64_t)c.ipsi << 1 | 1;
    size_t h = memo_home(m, key);
    for (; m->slot[h].key; h = (h + 1) & (m->cap - 1))
        if (m->slot[h].key == key)
            return m->slot[h].d;
    double d = atc_dubins_length(q0, q1, ATC_TURN_RADIUS);
    m->slot[h] = (atc_dubins_slot){ key, d };
    m->n++;
    return d;
}

/* atc_plan_h_dubins given the bound hb there. */
static double h_dubins(const atc_lattice *L, atc_cell c, double hb, const atc_point *goal,
                       const atc_cost *cost)
{
    if (isinf(hb))
        return hb;
    double x, y, z, psi;
    atc_cell_centre(c, &x, &y, &z, &psi);
    double q0[3] = { x, y, psi }, q1[3] = { goal->x, goal->y, goal->psi };
    double climb = fabs(z - goal->z) * ATC_SPEED / 0.006;
    double gd = cost && cost->guide ? cost->guide(cost->ctx, x, y) : NAN;
    /* a guide above any Dubins length here wins without one: the same h */
    if (gd > fmax(hb, fmax(atc_dubins_bound(q0, q1, ATC_TURN_RADIUS), climb)))
        return gd;
    double d;
    if (cost && cost->dubins) {
        if (!atc_dubins_memo_for(cost->dubins, goal))
            memo_retarget(cost->dubins, goal);
        d = memo_length(cost->dubins, c, q0, q1);
    } else {
        d = atc_dubins_length(q0, q1, ATC_TURN_RADIUS);
    }
    double h = fmax(hb, fmax(d, climb));
    if (gd > h)
        h = gd;
    return h;
}

double atc_plan_h_dubins(const atc_lattice *L, atc_cell c, double t, const atc_point *goal,
                         const atc_plan_opts *o, const atc_cost *cost)
{
    return h_dubins(L, c, atc_plan_h_bound(L, c, t, goal, o), goal, cost);
}

bool atc_plan_in_goal_at(double x, double y, double z, double psi, const atc_point *g,
                         const atc_plan_opts *o)
{
    return fabs(x - g->x) <= o->tol_x && fabs(y - g->y) <= o->tol_y &&
           fabs(z - g->z) <= o->tol_z && fabs(atc_angle_diff(psi, g->psi)) <= o->tol_psi;
}

bool atc_plan_in_goal(atc_cell c, const atc_point *g, const atc_plan_opts *o)
{
    double x, y, z, psi;
    atc_cell_centre(c, &x, &y, &z, &psi);
    return atc_plan_in_goal_at(x, y, z, psi, g, o);
}

int atc_plan_goal_sample(const atc_lattice *L, atc_cell c, int k, double t,
                         const atc_point *g, const atc_plan_opts *o, double z_floor)
{
    double x, y, z, psi;
    atc_cell_centre(c, &x, &y, &z, &psi);
    for (int i = 0; i < ATC_COST_SAMPLES; i++) {
        const atc_offset *d = &L->sample[c.ipsi][k][i];
        if (t + ATC_PRIM_S * (i + 1) / ATC_COST_SAMPLES > o->deadline + 1e-9)
            return -1;
        if (z + d->dz >= z_floor - 1e-9 &&
            atc_plan_in_goal_at(x + d->dx, y + d->dy, z + d->dz, psi + d->dpsi, g, o))
            return i;
    }
    return -1;
}

/* ---- the search -------------------------------------------------------- */

static double seconds_since(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

/* A pass ends PASS_DONE, PASS_LIMIT (a bound is spent), or with a
 * negative RWY_* code. */
enum { PASS_DONE = 0, PASS_LIMIT = 1 };

static bool limits_hit(search *s)
{
    if (s->o->max_expansions && s->expansions >= s->o->max_expansions)
        return true;
    return s->o->time_budget_s > 0 && (s->expansions & 1023) == 0 &&
           seconds_since(&s->began) > s->o->time_budget_s;
}

static int incons_add(search *s, uint32_t ci)
{
    if (RWY_GROW(s->incons, s->in + 1, s->icap) != 0)
        return RWY_ENOMEM;
    s->incons[s->in++] = ci;
    s->pool[ci].flags |= INCONS;
    return 0;
}

/* Whether a primitive from c could have a cost sample in the goal box:
 * none moves further than the lattice's rates (plus a margin far above
 * the rounding), so from further out atc_plan_goal_sample is -1. */
static bool goal_near(const search *s, atc_cell c)
{
    double x, y, z, psi;
    atc_cell_centre(c, &x, &y, &z, &psi);
    double r = s->L->rate_xy + 1e-6, rz = s->L->rate_z + 1e-6;
    return fabs(x - s->goal->x) <= s->o->tol_x + r && fabs(y - s->goal->y) <= s->o->tol_y + r &&
           fabs(z - s->goal->z) <= s->o->tol_z + rz;
}

/* The length part of atc_plan_edge, the least an edge costs. */
static inline double edge_length(const atc_lattice *L, atc_cell c, int k, int upto)
{
    return L->prim[c.ipsi][k].length * upto / ATC_COST_SAMPLES;
}

/* atc_plan_edge, with J's route part given at each sample (route, from
 * cost->route) or, route NULL, J asked whole (cost->j). */
static int edge_cost(const atc_lattice *L, const atc_cost *cost, atc_cell c, int k, double t,
                     int upto, const double *route, double *g)
{
    double len = edge_length(L, c, k, upto);
    if (!route && (!cost || !cost->j)) {
        *g = len;
        return 0;
    }
    double x, y, z, psi, sum = 0;
    atc_cell_centre(c, &x, &y, &z, &psi);
    for (int i = 0; i < upto; i++) {
        const atc_offset *d = &L->sample[c.ipsi][k][i];
        double px = x + d->dx, py = y + d->dy, pz = z + d->dz;
        double tt = t + ATC_PRIM_S * (i + 1) / ATC_COST_SAMPLES;
        double j = route ? route[i] + cost->space(cost->ctx, px, py, pz, tt)
                         : cost->j(cost->ctx, px, py, pz, psi + d->dpsi, tt);
        if (!(j >= 0))
            return RWY_EINVAL;
        sum += j;
    }
    *g = len * (1 + sum / upto);
    return 0;
}

/* edge_cost's cost with J_space 0: no more than the edge's. */
static double edge_route(const atc_lattice *L, atc_cell c, int k, const double *route)
{
    double sum = 0;
    for (int i = 0; i < ATC_COST_SAMPLES; i++)
        sum += route[i];
    return edge_length(L, c, k, ATC_COST_SAMPLES) * (1 + sum / ATC_COST_SAMPLES);
}

static int expand(search *s, uint32_t id)
{
    double route[ATC_NPRIM][ATC_COST_SAMPLES];
    const atc_cost *cost = s->cost;
    bool split = cost && cost->route && cost->space &&
                 cost->route(cost->ctx, s->pool[id].c, route);
    /* the successors' table slots fetched ahead: the route costs and
     * the other successors hide the misses */
    uint64_t home[ATC_NPRIM];
    for (int k = 0; k < ATC_NPRIM; k++) {
        uint64_t key = 0;
        pack(atc_lattice_next(s->L, s->pool[id].c, k), s->pool[id].depth + 1, &key);
        home[k] = rwy_splitmix64(key);
        __builtin_prefetch(&s->table[home[k] & (s->tcap - 1)]);
    }
    bool near = goal_near(s, s->pool[id].c);
    if (s->cost && s->cost->focus) {
        double x, y, z, psi;
        atc_cell_centre(s->pool[id].c, &x, &y, &z, &psi);
        s->cost->focus(s->cost->ctx, x, y, z, s->L->rate_xy + 1e-6, s->L->rate_z + 1e-6);
    }
    for (int k = 0; k < ATC_NPRIM; k++) {
        const node *p = &s->pool[id];
        double t0 = s->t0 + p->depth * ATC_PRIM_S;
        /* reaching the goal on the way ends the path there */
        int hit = near ? atc_plan_goal_sample(s->L, p->c, k, t0, s->goal, s->o, s->z_floor) : -1;
        if (hit >= 0) {
            double g;
            int rc = edge_cost(s->L, s->cost, p->c, k, t0, hit + 1, split ? route[k] : NULL, &g);
            if (rc != RWY_OK)
                return rc;
            g += p->g;
            if (!s->best || g < s->best_g) {
                s->best = id + 1;
                s->best_prim = k;
                s->best_upto = hit + 1;
                s->best_g = g;
            }
            continue;
        }
        atc_cell c = atc_lattice_next(s->L, p->c, k);
        uint32_t depth = p->depth + 1;
        double t = t0 + ATC_PRIM_S;
        uint64_t key;
        if (c.iz < s->iz_floor || t > s->o->deadline + 1e-9 || !pack(c, depth, &key))
            continue;
        bool fresh;
        long ci = state_get(s, c, depth, key, &fresh);
        if (ci < 0)
            return RWY_ENOMEM;
        node *n = &s->pool[ci];
        p = &s->pool[id];   /* the pool may have moved */
        if (fresh) {
            n->hb = atc_plan_h_bound(s->L, c, t, s->goal, s->o);
            n->hg = s->o->guide == ATC_GUIDE_DUBINS ? h_dubins(s->L, c, n->hb, s->goal, s->cost)
                                                    : n->hb;
        }
        /* J >= 0, so the edge costs at least its length (as rounded too):
         * a child that cannot improve is left without asking J */
        if (isinf(n->hb) || !(p->g + edge_length(s->L, p->c, k, ATC_COST_SAMPLES) < n->g))
            continue;
        /* with J's route part known, the edge costs at least what that
         * part alone sums to (each sum J_route + J_space >= J_route, and
         * rounding keeps the order): J_space is not asked either */
        if (split && isfinite(n->g) &&
            !(p->g + edge_route(s->L, p->c, k, route[k]) < n->g))
            continue;
        double edge;
        int rc = edge_cost(s->L, s->cost, p->c, k, t0, ATC_COST_SAMPLES,
                           split ? route[k] : NULL, &edge);
        if (rc != RWY_OK)
            return rc;
        double g = p->g + edge;
        if (!(g < n->g))
            continue;
        n->g = g;
        n->parent = id;
        n->prim = (int8_t)k;
        if (!(n->flags & CLOSED)) {
            if (heap_push(s, (uint32_t)ci) != 0)
                return RWY_ENOMEM;
        } else if (!(n->flags & INCONS) && incons_add(s, (uint32_t)ci) != 0) {
            return RWY_ENOMEM;
        }
    }
    return PASS_DONE;
}

static int improve(search *s)
{
    while (s->hn > 0) {
        double best = s->best ? s->best_g : INFINITY;
        if (best <= s->key[0])
            return PASS_DONE;
        if (limits_hit(s))
            return PASS_LIMIT;
        uint32_t id = heap_pop(s);
        s->pool[id].flags |= CLOSED;
        s->expansions++;
        int r = expand(s, id);
        if (r != PASS_DONE)
            return r;
    }
    return PASS_DONE;
}

/* OPEN := OPEN + INCONS with the new inflation; CLOSED := {}. */
static int reopen(search *s)
{
    for (size_t i = 0; i < s->in; i++) {
        node *n = &s->pool[s->incons[i]];
        n->flags &= (uint8_t)~INCONS;
        if (!n->heap && heap_push(s, s->incons[i]) != 0)
            return RWY_ENOMEM;
    }
    s->in = 0;
    for (size_t i = 0; i < s->n; i++)
        s->pool[i].flags &= (uint8_t)~CLOSED;
    for (size_t i = 0; i < s->hn; i++)
        s->key[i] = priority(s, &s->pool[s->heap[i]]);
    for (size_t i = s->hn / 2; i-- > 0;)
        heap_down(s, i);
    return 0;
}

static int path_take(search *s, const atc_point *start, atc_plan *out)
{
    bool at_start = s->best_prim < 0;
    const node *last = &s->pool[s->best - 1];
    size_t n = last->depth + 1 + !at_start;
    out->cell = malloc(n * sizeof *out->cell);
    out->prim = malloc(n * sizeof *out->prim);
    if (!out->cell || !out->prim)
        return RWY_ENOMEM;
    uint32_t id = s->best - 1;
    for (size_t i = last->depth + 1; i-- > 0;) {
        const node *v = &s->pool[id];
        out->cell[i] = v->c;
        out->prim[i] = v->prim;
        id = v->parent;
    }
    out->prim[0] = -1;
    out->frac = 1;
    if (!at_start) {
        /* the cell where the path meets the goal */
        double x, y, z, psi;
        atc_cell_centre(last->c, &x, &y, &z, &psi);
        const atc_offset *d = &s->L->sample[last->c.ipsi][s->best_prim][s->best_upto - 1];
        out->cell[n - 1] = atc_cell_of(x + d->dx, y + d->dy, z + d->dz, psi + d->dpsi);
        out->prim[n - 1] = s->best_prim;
        out->frac = (double)s->best_upto / ATC_COST_SAMPLES;
    }
    out->n = n;
    out->cost = s->best_g;
    out->dur = ATC_PRIM_S * ((double)last->depth + (at_start ? 0 : out->frac));
    out->t1 = start->t + out->dur;
    return 0;
}

int atc_plan_edge(const atc_lattice *L, const atc_cost *cost, atc_cell c, int k, double t,
                  int upto, double *g)
{
    return edge_cost(L, cost, c, k, t, upto, NULL, g);
}

int atc_plan_find(const atc_lattice *L, const atc_point *start, const atc_point *goal,
                  const atc_plan_opts *o, const atc_cost *cost, atc_plan *out)
{
    *out = (atc_plan){ .t0 = start->t };
    search s = { .L = L, .o = o, .goal = goal, .cost = cost, .t0 = start->t, .gen = 1 };
    atc_plan_work *w = cost ? cost->work : NULL;
    if (w) {
        /* the kept memory, its table emptied (a state's index is its
         * order of insertion, so the memory changes nothing else) */
        s.pool = w->pool;
        s.cap = w->cap;
        s.table = w->table;
        s.tcap = w->tcap;
        s.heap = w->heap;
        s.key = w->key;
        s.hcap = w->hcap;
        s.kcap = w->kcap;
        s.incons = w->incons;
        s.icap = w->icap;
        /* the kept table emptied by a new generation (zeroed when they
         * run out: gen 0 marks a calloc'd slot) */
        s.gen = w->gen + 1;
        if (s.gen == 0) {
            if (s.table)
                memset(s.table, 0, s.tcap * sizeof *s.table);
            s.gen = 1;
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &s.began);
    double floor_km = isnan(o->z_floor) ? fmin(0, goal->z - o->tol_z) : o->z_floor;
    s.iz_floor = (int32_t)ceil(floor_km / ATC_CELL_Z - 1e-9);
    s.z_floor = floor_km;
    atc_cell c0 = atc_cell_of(start->x, start->y, start->z, start->psi);
    uint64_t key;
    int rc = RWY_EFAIL;
    bool fresh;
    if (!pack(c0, 0, &key))
        goto done;
    long id = state_get(&s, c0, 0, key, &fresh);
    if (id < 0) {
        rc = RWY_ENOMEM;
        goto done;
    }
    node *n0 = &s.pool[id];
    n0->g = 0;
    n0->hb = atc_plan_h_bound(L, c0, start->t, goal, o);
    n0->hg = o->guide == ATC_GUIDE_DUBINS ? atc_plan_h_dubins(L, c0, start->t, goal, o, cost)
                                          : n0->hb;
    if (atc_plan_in_goal(c0, goal, o)) {
        s.best = 1;
        s.best_prim = -1;
        s.best_g = 0;
        out->optimal = true;
        out->eps = 1;
    } else if (!isinf(n0->hb)) {
        s.eps = o->eps0 > 1 ? o->eps0 : 1;
        s.use_guide = s.eps > 1;
        if (heap_push(&s, 0) != 0) {
            rc = RWY_ENOMEM;
            goto done;
        }
        for (;;) {
            int r = improve(&s);
            out->passes++;
            if (r < 0) {
                rc = r;
                goto done;
            }
            if (r == PASS_LIMIT || !s.best)
                break;           /* spent, or nothing reachable */
            out->eps = s.eps;
            if (s.eps <= 1) {
                out->optimal = true;
                break;
            }
            s.eps = fmax(1, s.eps * o->eps_factor);
            s.use_guide = s.eps > 1 && o->guide == ATC_GUIDE_DUBINS;
            if (reopen(&s) != 0) {
                rc = RWY_ENOMEM;
                goto done;
            }
        }
    }
    if (s.best)
        rc = path_take(&s, start, out);
done:
    out->expansions = s.expansions;
    out->states = s.n;
    if (w) {
        *w = (atc_plan_work){ .pool = s.pool, .cap = s.cap, .table = s.table, .tcap = s.tcap,
                              .gen = s.gen,
                              .heap = s.heap, .key = s.key, .hcap = s.hcap, .kcap = s.kcap,
                              .incons = s.incons, .icap = s.icap };
        return rc;
    }
    free(s.pool);
    free(s.table);
    free(s.heap);
    free(s.key);
    free(s.incons);
    return rc;
}

void atc_plan_work_free(atc_plan_work *w)
{
    free(w->pool);
    free(w->table);
    free(w->heap);
    free(w->key);
    free(w->incons);
    *w = (atc_plan_work){ 0 };
}

void atc_plan_free(atc_plan *p)
{
    free(p->cell);
    free(p->prim);
    *p = (atc_plan){ 0 };
}

int atc_plan_track(const atc_lattice *L, const atc_plan *p, double dt, const char *id,
                   atc_track *out)
{
    *out = (atc_track){ .stream = ATC_UNKNOWN };
    snprintf(out->id, sizeof out->id, "%s", id);
    size_t cap = 1 + (p->n > 0 ? p->n - 1 : 0) * ATC_FLY_MAX;
    out->p = malloc(cap * sizeof *out->p);
    if (!out->p)
        return RWY_ENOMEM;
    if (p->n == 0)
        return 0;
    double x, y, z, psi;
    atc_cell_centre(p->cell[0], &x, &y, &z, &psi);
    out->p[out->n++] = (atc_point){ .t = p->t0, .x = x, .y = y, .z = z, .psi = psi };
    for (size_t i = 1; i < p->n; i++) {
        double until = i + 1 == p->n ? p->frac * ATC_PRIM_S : ATC_PRIM_S;
        out->n += atc_lattice_fly(L, p->cell[i - 1], p->prim[i],
                                  p->t0 + (double)(i - 1) * ATC_PRIM_S, dt, until, out->p + out->n);
    }
    return 0;
}
