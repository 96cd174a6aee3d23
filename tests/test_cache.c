/* test_cache.c: the planner's caches give what they stand for, bit for bit.
 *
 * Every check compares with the uncached computation by memcmp or ==, not
 * within a tolerance: a cache is only a faster way to the same plan.
 *  - cells: atc_model_cell's indices are lround's, at halves and the
 *    doubles either side of them;
 *  - atc_hypot is hypot to the bit over 4 million pairs (case-study
 *    legs, legs of 0, legs of every size, random bits);
 *  - the route index (model.h): atc_route_index_at equals
 *    atc_model_route over 400000 points on and around a model's cells
 *    (heights and headings beyond its ranges, headings wrapped); a
 *    column whose headings run through bin 0 takes the short run; an
 *    empty model gives unseen; 1000 distinct weights the same; 70000
 *    are refused;
 *  - the space memo: atc_model_space_memo equals atc_model_space at
 *    200000 points and times (repeated times, the ends of tracks and
 *    holds among them), against tracks with holds; and focused, at
 *    240000 points inside foci (on their edges too) and outside them;
 *  - the cell memo: J_route at each primitive's samples from a cell
 *    is the index's, through hits, misses and replacements;
 *  - Dubins: atc_dubins_bound is above the length for 100000 random
 *    pose pairs; the heuristic with a memo equals it without, for two
 *    goals in turn through one memo;
 *  - no cost sample moves further than the lattice's rates (the search
 *    tests the goal box only from cells that near);
 *  - the field: atc_field_fits holds exactly when a build would give the
 *    same box, and then the built field is the same bits;
 *  - plans: eight flights, copies of two demonstrations 100 s apart, each
 *    against the ones before (holding for their landing slots), planned with each cache alone and all
 *    together (kept over the flights) are the plans without: return,
 *    cost, arrival, expansions, states, and every flown point; the
 *    field is built once a stream;
 *  - plans kept: copies of one demonstration 2000 s apart take the first
 *    one's plan (counted), one 30 s behind another is searched, and all
 *    are the plans without the cache;
 *  - a case-study scenario (3 + 3 flights, P_A 0.8, an advisory every
 *    2 minutes) and an evaluation of 6 demonstrations with their caches
 *    and without (no_cache): the same flights and tracks.
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/atc/augment.h"
#include "../src/atc/demo.h"
#include "../src/atc/dubins.h"
#include "../src/atc/eval.h"
#include "../src/atc/field.h"
#include "../src/atc/hypot.h"
#include "../src/atc/fleet.h"
#include "../src/atc/lattice.h"
#include "../src/atc/model.h"
#include "../src/atc/plan.h"
#include "../src/rng.h"
#include "testlib.h"

static bool same(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static void demos_make(size_t n, atc_tracks *out)
{
    atc_demo_opts d;
    atc_demo_default(&d);
    d.flights = n;
    int rc = atc_demo_generate(&d, out, NULL);
    CHECK(rc == 0, "demos: %d", rc);
}

/* Cells around the demonstrations, weights from a hash of the cell in
 * halves from 0 to 2 (unseen 100): a map with structure, as training
 * leaves one. */
static void model_make(const atc_tracks *demos, atc_model *m)
{
    atc_model_init(m);
    for (size_t i = 0; i < demos->n; i++)
        for (size_t j = 0; j < demos->v[i].n; j += 2) {
            const atc_point *p = &demos->v[i].p[j];
            for (int dx = -2; dx <= 2; dx++)
                for (int dy = -2; dy <= 2; dy++)
                    for (int dz = -2; dz <= 2; dz++)
                        for (int dp = -2; dp <= 2; dp++) {
                            uint64_t c;
                            if (!atc_model_cell(p->x + dx * ATC_GRID_XY, p->y + dy * ATC_GRID_XY,
                                                p->z + dz * ATC_GRID_Z,
                                                p->psi + dp * 2 * M_PI / ATC_GRID_PSI_BINS, &c))
                                continue;
                            double w = (double)(rwy_splitmix64(c) % 5) * 0.5;
                            if (atc_model_set(m, c, w) != 0)
                                CHECK(0, "out of memory");
                        }
        }
}

static void test_route(const atc_tracks *demos, const atc_model *m)
{
    atc_route_index r;
    int rc = atc_route_index_build(&r, m);
    CHECK(rc == 0, "route index: %d", rc);
    if (rc != 0)
        return;
    gsl_rng *g = rwy_rng_new();
    gsl_rng_set(g, 17);
    size_t bad = 0, held = 0;
    for (int i = 0; i < 400000; i++) {
        const atc_track *t = &demos->v[gsl_rng_uniform_int(g, demos->n)];
        const atc_point *p = &t->p[gsl_rng_uniform_int(g, t->n)];
        double s = i % 4 == 0 ? 3 : 0.3;   /* some far off the cells */
        double x = p->x + s * (2 * gsl_rng_uniform(g) - 1);
        double y = p->y + s * (2 * gsl_rng_uniform(g) - 1);
        double z = p->z + s * (2 * gsl_rng_uniform(g) - 1);
        double psi = p->psi + (2 * gsl_rng_uniform(g) - 1) * (i % 3 == 0 ? 8 : 0.3);
        double a = atc_route_index_at(&r, x, y, z, psi), b = atc_model_route(m, x, y, z, psi);
        bad += !same(a, b);
        held += b != m->unseen;
    }
    CHECK(bad == 0 && held > 10000, "route index: %zu of 400000 differ (%zu on held cells)",
          bad, held);
    bad = 0;
    double far[][4] = { { 9000, 0, 1, 0 }, { 0, -9000, 1, 0 }, { 0, 0, 70, 0 }, { 0, 0, -70, 0 },
                        { NAN, 0, 1, 0 } };
    for (size_t i = 0; i < sizeof far / sizeof far[0]; i++)
        bad += !same(atc_route_index_at(&r, far[i][0], far[i][1], far[i][2], far[i][3]),
                     atc_model_route(m, far[i][0], far[i][1], far[i][2], far[i][3]));
    CHECK(bad == 0, "route index off the grid: %zu differ", bad);
    gsl_rng_free(g);
    atc_route_index_free(&r);

    /* headings 48, 49, 0, 1 in one column: a run of 4 from 48 */
    atc_model w;
    atc_model_init(&w);
    uint64_t c;
    for (int b = -2; b <= 1; b++)
        if (atc_model_cell(1, 1, 1, b * 2 * M_PI / ATC_GRID_PSI_BINS, &c))
            atc_model_set(&w, c, 3 + b);
    rc = atc_route_index_build(&r, &w);
    CHECK(rc == 0 && r.nx == 1 && r.ny == 1 && r.col[0].ipsi0 == 48 && r.col[0].npsi == 4,
          "wrapped headings: rc %d, run from %d of %d", rc, rc ? -1 : r.col[0].ipsi0,
          rc ? -1 : r.col[0].npsi);
    bad = 0;
    for (int b = -5; b <= 5; b++) {
        double psi = b * 2 * M_PI / ATC_GRID_PSI_BINS;
        bad += !same(atc_route_index_at(&r, 1, 1, 1, psi), atc_model_route(&w, 1, 1, 1, psi));
    }
    CHECK(rc == 0 && bad == 0, "wrapped headings: %zu differ", bad);
    atc_route_index_free(&r);
    atc_model_free(&w);

    atc_model_init(&w);
    rc = atc_route_index_build(&r, &w);
    CHECK(rc == 0 && same(atc_route_index_at(&r, 0, 0, 0, 0), w.unseen), "empty model: %d", rc);
    atc_route_index_free(&r);
    for (int i = 0; i < 70000; i++)
        if (atc_model_cell(0.25 * (i % 300), 0.25 * (i / 300), 1, 0, &c))
            atc_model_set(&w, c, i);
    rc = atc_route_index_build(&r, &w);
    CHECK(rc == RWY_EFAIL && !r.col && !r.w, "70000 distinct weights: %d, not RWY_EFAIL", rc);
    atc_model_free(&w);
    /* 1000 distinct weights */
    atc_model_init(&w);
    for (int i = 0; i < 3000; i++)
        if (atc_model_cell(0.25 * (i % 40), 0.25 * (i / 40 % 5), 0.125 * (i / 200),
                           i * 2 * M_PI / 7, &c))
            atc_model_set(&w, c, i % 1000);
    rc = atc_route_index_build(&r, &w);
    bad = 0;
    for (int i = 0; rc == 0 && i < 20000; i++) {
        double x = 0.01 * (i % 1100) - 0.5, y = 0.003 * (i % 500), z = 0.0001 * i;
        double psi = 0.0013 * i;
        bad += !same(atc_route_index_at(&r, x, y, z, psi), atc_model_route(&w, x, y, z, psi));
    }
    CHECK(rc == 0 && bad == 0, "1000 weights: rc %d, %zu of 20000 differ",
          rc, bad);
    atc_route_index_free(&r);
    atc_model_free(&w);
}

/* The grid's x index as lround gives it, at halves and their neighbours
 * (atc_model_cell rounds without the call). */
static void test_rounding(void)
{
    gsl_rng *g = rwy_rng_new();
    gsl_rng_set(g, 3);
    size_t bad = 0;
    for (int i = 0; i < 200000; i++) {
        double k = (double)((long)gsl_rng_uniform_int(g, 64000) - 32000);
        double x = (k + (i % 2 ? 0.5 : gsl_rng_uniform(g))) * ATC_GRID_XY;
        if (i % 3 == 1)
            x = nextafter(x, 0);
        else if (i % 3 == 2)
            x = nextafter(x, x > 0 ? INFINITY : -INFINITY);
        uint64_t c;
        if (!(fabs(x) < 8000))
            continue;
        bool ok = atc_model_cell(x, 0, 0, x, &c);
        long ix = (long)(c & 0xffff) - 32768, want = lround(x / ATC_GRID_XY);
        long ipsi = (long)(c >> 42 & 0x3f), wp = lround(x / (2 * M_PI / ATC_GRID_PSI_BINS)) %
                                                   ATC_GRID_PSI_BINS;
        bad += !ok || ix != want || ipsi != (wp < 0 ? wp + ATC_GRID_PSI_BINS : wp);
    }
    CHECK(bad == 0, "cells rounded as lround does: %zu of 200000 differ", bad);
    gsl_rng_free(g);
}

static void test_space(const atc_tracks *demos, const atc_model *m)
{
    enum { N = 8 };
    atc_track t[N];
    const atc_track *others[N];
    for (size_t i = 0; i < N; i++) {
        t[i] = demos->v[i];
        others[i] = &t[i];
        /* some in a hold: out of the airspace then */
        if (i % 3 == 1 && t[i].n > 100) {
            t[i].held[0] = t[i].p[20].t;
            t[i].held[1] = t[i].p[80].t;
        }
    }
    atc_space_memo s;
    atc_space_memo_init(&s);
    gsl_rng *g = rwy_rng_new();
    gsl_rng_set(g, 5);
    size_t bad = 0, positive = 0;
    for (int i = 0; i < 200000; i++) {
        const atc_track *a = others[gsl_rng_uniform_int(g, N)];
        double t0 = a->p[0].t, t1 = a->p[a->n - 1].t, tt;
        switch (i % 5) {
        case 0: tt = t0; break;
        case 1: tt = i % 2 ? t1 : a->held[0]; break;
        case 2: tt = a->held[1]; break;
        default: tt = t0 - 200 + 5 * (double)gsl_rng_uniform_int(g, (unsigned long)((t1 - t0 + 400) / 5));
        }
        const atc_point *p = &a->p[gsl_rng_uniform_int(g, a->n)];
        double x = p->x + 10 * (2 * gsl_rng_uniform(g) - 1), y = p->y + 10 * (2 * gsl_rng_uniform(g) - 1);
        double z = p->z + 4 * (2 * gsl_rng_uniform(g) - 1);
        double u = atc_model_space_memo(m, &s, others, N, x, y, z, tt);
        double v = atc_model_space(m, others, N, x, y, z, tt, NULL);
        bad += !same(u, v);
        positive += v > 0;
    }
    CHECK(bad == 0 && positive > 20000, "space memo: %zu of 200000 differ (%zu positive)", bad,
          positive);
    CHECK(s.used > 500, "space memo: %zu times kept", s.used);
    /* focused as an expansion focuses it: points inside the focus (on its
     * edge among them) visit only the others near it, points outside all;
     * ten times a focus, more than it keeps */
    bad = positive = 0;
    size_t asked = 0;
    for (int f = 0; f < 4000; f++) {
        const atc_track *a = others[gsl_rng_uniform_int(g, N)];
        const atc_point *c = &a->p[gsl_rng_uniform_int(g, a->n)];
        double rxy = 0.5 + 2.5 * gsl_rng_uniform(g), rz = 0.1 + 0.4 * gsl_rng_uniform(g);
        double cx = c->x + 8 * (2 * gsl_rng_uniform(g) - 1), cy = c->y + 8 * (2 * gsl_rng_uniform(g) - 1);
        atc_space_memo_focus(&s, cx, cy, c->z, rxy, rz);
        for (int q = 0; q < 60; q++) {
            double tt = c->t + 5 * (double)(q % 10);
            double w = q % 6 == 0 ? 1 : q % 6 == 1 ? 1.2 : gsl_rng_uniform(g);
            double x = cx + w * rxy * (q % 2 ? 1 : -1), y = cy + (2 * gsl_rng_uniform(g) - 1) * rxy;
            double z = c->z + (2 * gsl_rng_uniform(g) - 1) * rz;
            double u = atc_model_space_memo(m, &s, others, N, x, y, z, tt);
            double v = atc_model_space(m, others, N, x, y, z, tt, NULL);
            bad += !same(u, v);
            positive += v > 0;
            asked++;
        }
    }
    CHECK(bad == 0 && positive > asked / 10, "space memo, focused: %zu of %zu differ (%zu positive)",
          bad, asked, positive);
    atc_space_memo_reset(&s);
    CHECK(s.used == 0 && s.npos == 0, "reset keeps %zu times", s.used);
    atc_space_memo_free(&s);
    gsl_rng_free(g);
}

/* The cell memo gives atc_route_index_at at every sample of every
 * primitive: 20000 asks of 3000 cells (so hits and misses) through a
 * memo of 64 slots (so replacements), cells beyond the packed range
 * among them. */
static void test_cells(const atc_lattice *L, const atc_tracks *demos, const atc_model *m)
{
    atc_route_index r;
    atc_route_memo memo;
    if (atc_route_index_build(&r, m) != 0 || atc_route_memo_init(&memo, &r, L, 64) != 0) {
        CHECK(false, "cell memo: no index or memo");
        return;
    }
    gsl_rng *g = rwy_rng_new();
    gsl_rng_set(g, 11);
    enum { CELLS = 3000 };
    static atc_cell cell[CELLS];
    for (size_t i = 0; i < CELLS; i++) {
        const atc_track *t = &demos->v[gsl_rng_uniform_int(g, demos->n)];
        const atc_point *p = &t->p[gsl_rng_uniform_int(g, t->n)];
        cell[i] = atc_cell_of(p->x + 2 * gsl_rng_uniform(g) - 1, p->y + 2 * gsl_rng_uniform(g) - 1,
                              p->z, p->psi + gsl_rng_uniform(g) - 0.5);
        if (i % 500 == 0)
            cell[i].ix += 40000;   /* beyond the 16 bits the memo packs */
    }
    size_t bad = 0;
    for (int q = 0; q < 20000; q++) {
        atc_cell c = cell[q % 7 == 0 ? gsl_rng_uniform_int(g, 20) : gsl_rng_uniform_int(g, CELLS)];
        double v[ATC_NPRIM][ATC_COST_SAMPLES], x, y, z, psi;
        atc_route_memo_fill(&memo, c, v);
        atc_cell_centre(c, &x, &y, &z, &psi);
        for (int k = 0; k < ATC_NPRIM; k++)
            for (int i = 0; i < ATC_COST_SAMPLES; i++) {
                const atc_offset *d = &L->sample[c.ipsi][k][i];
                bad += !same(v[k][i], atc_route_index_at(&r, x + d->dx, y + d->dy, z + d->dz,
                                                         psi + d->dpsi));
            }
    }
    CHECK(bad == 0, "cell memo: %zu of %d samples differ from the index", bad,
          20000 * ATC_NPRIM * ATC_COST_SAMPLES);
    gsl_rng_free(g);
    atc_route_memo_free(&memo);
    atc_route_index_free(&r);
}

static void test_dubins(const atc_lattice *L)
{
    gsl_rng *g = rwy_rng_new();
    gsl_rng_set(g, 9);
    size_t above = 0;
    for (int i = 0; i < 100000; i++) {
        double q0[3] = { 60 * gsl_rng_uniform(g) - 30, 60 * gsl_rng_uniform(g) - 30,
                         2 * M_PI * gsl_rng_uniform(g) };
        double q1[3] = { 60 * gsl_rng_uniform(g) - 30, 60 * gsl_rng_uniform(g) - 30,
                         2 * M_PI * gsl_rng_uniform(g) };
        if (i % 10 == 0) {
            q1[0] = q0[0] + gsl_rng_uniform(g);
            q1[1] = q0[1];
        }
        above += atc_dubins_length(q0, q1, ATC_TURN_RADIUS) > atc_dubins_bound(q0, q1, ATC_TURN_RADIUS);
    }
    CHECK(above == 0, "Dubins bound: below the length %zu times", above);

    atc_plan_opts o;
    atc_plan_default(&o);
    atc_point goals[2] = { { .x = 0, .y = 6, .z = 0.3, .psi = -M_PI / 2 },
                           { .x = 2, .y = -3, .z = 0.5, .psi = 1 } };
    atc_dubins_memo memo;
    atc_dubins_memo_init(&memo);
    atc_cost with = { .dubins = &memo }, without = { 0 };
    size_t bad = 0;
    for (int round = 0; round < 4; round++) {
        const atc_point *goal = &goals[round % 2];
        for (int i = 0; i < 20000; i++) {
            /* a small patch, so cells come again */
            atc_cell c = { (int32_t)gsl_rng_uniform_int(g, 60) - 30,
                           (int32_t)gsl_rng_uniform_int(g, 60) - 30,
                           (int32_t)gsl_rng_uniform_int(g, 30),
                           (int32_t)gsl_rng_uniform_int(g, ATC_PSI_BINS) };
            bad += !same(atc_plan_h_dubins(L, c, 0, goal, &o, &with),
                         atc_plan_h_dubins(L, c, 0, goal, &o, &without));
        }
        CHECK(atc_dubins_memo_for(&memo, goal), "the memo is not for its last goal");
    }
    CHECK(bad == 0 && memo.n > 0, "Dubins memo: %zu of 80000 differ", bad);
    atc_dubins_memo_free(&memo);
    gsl_rng_free(g);
}

/* The search skips the goal test from cells further from the goal box
 * than the lattice's rates: no cost sample may move further. */
static void test_reach(const atc_lattice *L)
{
    size_t out = 0;
    for (int b = 0; b < ATC_PSI_BINS; b++)
        for (int k = 0; k < ATC_NPRIM; k++)
            for (int i = 0; i < ATC_COST_SAMPLES; i++) {
                const atc_offset *d = &L->sample[b][k][i];
                out += fabs(d->dx) > L->rate_xy || fabs(d->dy) > L->rate_xy ||
                       fabs(d->dz) > L->rate_z;
            }
    CHECK(out == 0, "cost samples beyond the lattice's rates: %zu", out);
}

static void test_field(const atc_model *m)
{
    atc_plan_opts o;
    atc_plan_default(&o);
    atc_point a = { .x = 8, .y = -14, .z = 0.9, .psi = M_PI / 2 }, b = { .x = 0, .y = 6 };
    atc_field f;
    int rc = atc_field_build(&f, m, &a, &b, &o, 10);
    CHECK(rc == 0 && atc_field_fits(&f, &a, &b, &o, 10), "a field fits its own build");
    size_t fits = 0, misfits = 0, bad = 0;
    for (int i = 1; rc == 0 && i <= 60; i++) {
        atc_point s = a;
        s.x -= 0.01 * i;
        s.y += 0.003 * i;
        atc_field g;
        if (atc_field_build(&g, m, &s, &b, &o, 10) != 0)
            break;
        bool box = g.nx == f.nx && g.ny == f.ny && same(g.x0, f.x0) && same(g.y0, f.y0);
        if (atc_field_fits(&f, &s, &b, &o, 10)) {
            fits++;
            bad += !box || memcmp(g.h, f.h, f.nx * f.ny * sizeof *f.h) != 0;
        } else {
            misfits++;
            bad += box;
        }
        atc_field_free(&g);
    }
    atc_plan_opts o2 = o;
    o2.tol_x += 0.25;
    atc_point b2 = b;
    b2.y += 1e-9;
    CHECK(!atc_field_fits(&f, &a, &b, &o2, 10) && !atc_field_fits(&f, &a, &b2, &o, 10) &&
              !atc_field_fits(&f, &a, &b, &o, 11),
          "a field fits another goal box or margin");
    CHECK(bad == 0 && fits > 0 && misfits > 0, "field fits: %zu wrong (%zu fit, %zu not)", bad,
          fits, misfits);
    atc_field_free(&f);
}

typedef struct planned {
    int rc;
    atc_plan info;
    atc_track out;
} planned;

static bool same_plan(const planned *a, const planned *b)
{
    return a->rc == b->rc && same(a->info.cost, b->info.cost) && same(a->info.t1, b->info.t1) &&
           a->info.n == b->info.n && a->info.expansions == b->info.expansions &&
           a->info.states == b->info.states && a->out.n == b->out.n &&
           same(a->out.held[0], b->out.held[0]) && same(a->out.held[1], b->out.held[1]) &&
           (a->out.n == 0 || memcmp(a->out.p, b->out.p, a->out.n * sizeof *a->out.p) == 0);
}

static void test_plans(const atc_lattice *L, const atc_tracks *demos, const atc_model *m)
{
    enum { N = 8, VARIANTS = 8 };
    static const unsigned use[VARIANTS] = { 0, ATC_CACHE_ROUTE, ATC_CACHE_FIELD,
                                            ATC_CACHE_SPACE, ATC_CACHE_DUBINS, ATC_CACHE_PLANS,
                                            ATC_CACHE_ROUTE | ATC_CACHE_CELLS, ATC_CACHE_ALL };
    static const char *name[VARIANTS] = { "none", "route", "field", "space", "dubins", "plans",
                                          "cells", "all" };
    atc_plan_opts o;
    atc_plan_default(&o);
    o.time_budget_s = 0;
    o.max_expansions = 15000;
    atc_fleet_cache cache[VARIANTS];
    for (int v = 1; v < VARIANTS; v++)
        CHECK(atc_fleet_cache_init(&cache[v], m, use[v]) == 0, "cache %s", name[v]);
    CHECK(cache[1].have_route && cache[7].have_route, "the model fits the route index");
    static planned p[N][VARIANTS];
    const atc_track *others[N];
    size_t differ[VARIANTS] = { 0 }, found = 0, held = 0;
    /* copies of two demonstrations, 100 s apart: a stream's flights share
     * their start and goal, and their landings compete for slots */
    atc_track copy[N];
    for (size_t i = 0; i < N; i++) {
        const atc_track *d = &demos->v[i % 2];
        copy[i] = *d;
        copy[i].p = malloc(d->n * sizeof *d->p);
        if (!copy[i].p)
            return;
        for (size_t k = 0; k < d->n; k++) {
            copy[i].p[k] = d->p[k];
            copy[i].p[k].t += 100.0 * (double)(i / 2) + 50.0 * (double)(i % 2);
        }
    }
    for (size_t i = 0; i < N; i++) {
        const atc_track *ex = &copy[i];
        for (int v = 0; v < VARIANTS; v++) {
            planned *q = &p[i][v];
            q->rc = atc_fleet_fly(v ? &cache[v] : NULL, L, m, ex, others, i, &o, 64, 1, &q->out,
                                  &q->info);
            differ[v] += !same_plan(q, &p[i][0]);
        }
        found += p[i][0].rc == 0;
        held += p[i][0].rc == 0 && p[i][0].out.held[1] > p[i][0].out.held[0];
        /* the next flights plan against this one's plan, or its demonstration */
        others[i] = p[i][0].rc == 0 ? &p[i][0].out : ex;
    }
    CHECK(found >= N - 1, "plans: %zu of %d found", found, N);
    printf("# %zu of %d plans found, %zu held for a slot; %zu fields built for %d plans\n", found,
           N, held, cache[2].field_builds, N);
    for (int v = 1; v < VARIANTS; v++)
        CHECK(differ[v] == 0, "plans with the %s cache: %zu of %d differ", name[v], differ[v], N);
    CHECK(cache[2].field_builds == 2, "fields built for %d plans of 2 streams: %zu", N,
          cache[2].field_builds);
    for (size_t i = 0; i < N; i++) {
        free(copy[i].p);
        for (int v = 0; v < VARIANTS; v++)
            free(p[i][v].out.p);
    }
    for (int v = 1; v < VARIANTS; v++)
        atc_fleet_cache_free(&cache[v]);
}

/* Plans kept (ATC_CACHE_PLANS): copies of one demonstration 2000 s
 * apart meet nobody, so the later ones are the first's, started later;
 * one 30 s behind another meets it and is searched.  Every plan is the
 * uncached one, the kept ones included. */
static void test_kept(const atc_lattice *L, const atc_tracks *demos, const atc_model *m)
{
    enum { N = 5 };
    static const double offset[N] = { 0, 2000, 4000, 4030, 6000 };
    static const size_t reused_after[N] = { 0, 1, 2, 2, 3 };
    atc_plan_opts o;
    atc_plan_default(&o);
    o.time_budget_s = 0;
    o.max_expansions = 15000;
    atc_fleet_cache cache;
    CHECK(atc_fleet_cache_init(&cache, m, ATC_CACHE_PLANS | ATC_CACHE_FIELD) == 0, "cache");
    planned p[N][2];
    atc_track copy[N];
    const atc_track *others[N];
    const atc_track *d = &demos->v[0];
    for (size_t i = 0; i < N; i++) {
        copy[i] = *d;
        copy[i].p = malloc(d->n * sizeof *d->p);
        if (!copy[i].p)
            return;
        for (size_t k = 0; k < d->n; k++) {
            copy[i].p[k] = d->p[k];
            copy[i].p[k].t += offset[i];
        }
    }
    size_t differ = 0;
    for (size_t i = 0; i < N; i++) {
        for (int v = 0; v < 2; v++)
            p[i][v].rc = atc_fleet_fly(v ? &cache : NULL, L, m, &copy[i], others, i, &o, 64, 1,
                                       &p[i][v].out, &p[i][v].info);
        differ += !same_plan(&p[i][0], &p[i][1]);
        CHECK(p[i][0].rc == 0, "kept: flight %zu found no plan", i);
        CHECK(cache.reused == reused_after[i], "kept: after flight %zu (at +%g s), %zu reused, "
              "not %zu", i, offset[i], cache.reused, reused_after[i]);
        others[i] = &p[i][0].out;
    }
    CHECK(differ == 0, "kept: %zu of %d plans differ from the searches'", differ, N);
    CHECK(p[3][0].rc != 0 || p[3][0].out.held[1] > p[3][0].out.held[0] ||
              p[3][0].info.cost != p[2][0].info.cost,
          "kept: the flight 30 s behind flew as if alone");
    for (size_t i = 0; i < N; i++) {
        free(copy[i].p);
        for (int v = 0; v < 2; v++)
            free(p[i][v].out.p);
    }
    atc_fleet_cache_free(&cache);
}

/* atc_hypot (hypot.h) is the library's hypot to the bit: legs of a case
 * study's size, legs of 0 (points in line), legs apart by many binary
 * orders, and random bit patterns (tiny, huge, infinite, NaN).  Where the
 * C library is not glibc 2.35 or later, within an ulp instead. */
static void test_hypot(void)
{
    uint64_t s = 0x9e3779b97f4a7c15ULL;
    size_t differ = 0, n = 4000000;
    for (size_t i = 0; i < n; i++) {
        double x, y;
        uint64_t a = rwy_splitmix64(s + 2 * i), b = rwy_splitmix64(s + 2 * i + 1);
        double u = (double)(a >> 11) * 0x1p-53 - 0.5, v = (double)(b >> 11) * 0x1p-53 - 0.5;
        switch (i % 4) {
        case 0:
            x = 30 * u;
            y = 30 * v;
            break;
        case 1:
            x = 30 * u;
            y = 0;
            break;
        case 2:
            x = ldexp(u, (int)(a % 1200) - 600);
            y = ldexp(v, (int)(b % 1200) - 600);
            break;
        default:
            memcpy(&x, &a, sizeof x);
            memcpy(&y, &b, sizeof y);
        }
        if (i & 1) {
            double t = x;
            x = y;
            y = t;
        }
        double h = hypot(x, y), g = atc_hypot(x, y);
        if (isnan(h) && isnan(g))
            continue;
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35))
        differ += !same(h, g);
#else
        differ += !(fabs(h - g) <= fabs(nextafter(h, INFINITY) - h));
#endif
    }
    CHECK(differ == 0, "atc_hypot: %zu of %zu differ from hypot", differ, n);
}

static void test_scenario(const atc_lattice *L, const atc_tracks *demos, const atc_model *m)
{
    const atc_track *si = NULL, *dw = NULL;
    for (size_t i = 0; i < demos->n; i++) {
        if (!si && demos->v[i].stream == ATC_SI)
            si = &demos->v[i];
        if (!dw && demos->v[i].stream == ATC_DW)
            dw = &demos->v[i];
    }
    atc_aug_opts o;
    atc_aug_default(&o);
    o.n_si = o.n_dw = 3;
    o.window = 1200;
    o.pa = 0.8;
    o.replan = 120;
    o.eval.plan.max_expansions = 10000;
    atc_aug_result r[2];
    char err[256];
    int rc[2];
    for (int k = 0; k < 2; k++) {
        o.eval.no_cache = k == 0;
        rc[k] = atc_aug_run(L, m, si, dw, &o, 2, 0, &r[k], err, sizeof err);
        CHECK(rc[k] == 0, "scenario: %s", rc[k] ? err : "");
    }
    if (rc[0] == 0 && rc[1] == 0) {
        bool eq = r[0].n == r[1].n && same(r[0].throughput, r[1].throughput) &&
                  r[0].los == r[1].los;
        size_t advisories = 0;
        for (size_t i = 0; eq && i < r[0].n; i++) {
            const atc_aug_flight *a = &r[0].flight[i], *b = &r[1].flight[i];
            const atc_track *x = &r[0].flown.v[i], *y = &r[1].flown.v[i];
            advisories += a->advisories;
            eq = a->landed == b->landed && a->advisories == b->advisories &&
                 a->expansions == b->expansions && same(a->landing, b->landing) &&
                 same(a->length, b->length) && same(a->holding, b->holding) &&
                 same(a->delivered, b->delivered) && x->n == y->n &&
                 (x->n == 0 || memcmp(x->p, y->p, x->n * sizeof *x->p) == 0);
        }
        CHECK(eq && advisories > r[0].n, "scenario with caches and without: %s (%zu advisories)",
              eq ? "the same" : "different", advisories);
    }
    for (int k = 0; k < 2; k++)
        atc_aug_free(&r[k]);
}

static void test_eval(const atc_tracks *demos, const atc_model *m)
{
    atc_tracks few = { demos->v, 6 };
    atc_eval_opts o;
    atc_eval_default(&o);
    o.plan.max_expansions = 10000;
    atc_eval e[2];
    char err[256];
    int rc[2];
    for (int k = 0; k < 2; k++) {
        o.no_cache = k == 0;
        rc[k] = atc_eval_run(m, &few, &o, &e[k], err, sizeof err);
        CHECK(rc[k] == 0, "evaluation: %s", rc[k] ? err : "");
    }
    if (rc[0] == 0 && rc[1] == 0) {
        bool eq = e[0].n == e[1].n && e[0].plans.n == e[1].plans.n;
        for (size_t i = 0; eq && i < e[0].plans.n; i++) {
            const atc_track *x = &e[0].plans.v[i], *y = &e[1].plans.v[i];
            eq = x->n == y->n && e[0].flight[i].expansions == e[1].flight[i].expansions &&
                 (x->n == 0 || memcmp(x->p, y->p, x->n * sizeof *x->p) == 0);
        }
        CHECK(eq, "evaluation with caches and without: different plans");
    }
    for (int k = 0; k < 2; k++)
        if (rc[k] == 0)
            atc_eval_free(&e[k]);
}

int main(void)
{
    rwy_lib_init();
    atc_lattice *L = malloc(sizeof *L);
    if (!L)
        return 1;
    atc_lattice_init(L);
    atc_tracks demos;
    demos_make(12, &demos);
    atc_model m;
    model_make(&demos, &m);
    test_rounding();
    test_hypot();
    test_route(&demos, &m);
    test_space(&demos, &m);
    test_cells(L, &demos, &m);
    test_dubins(L);
    test_reach(L);
    test_field(&m);
    test_plans(L, &demos, &m);
    test_kept(L, &demos, &m);
    test_scenario(L, &demos, &m);
    test_eval(&demos, &m);
    atc_model_free(&m);
    atc_tracks_free(&demos);
    free(L);
    return tl_done();
}
