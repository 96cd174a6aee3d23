/* test_plan.c: the planner's geometry and search against independent truth.
 *
 *  - Dubins paths: a straight 10 and a U-turn of pi at rho = 1 (exact);
 *    over 3000 seeded random pose pairs every feasible word, driven by
 *    exact arcs, ends on the target pose (1e-9), the shortest is the least
 *    of them, at least the straight-line distance, unchanged by moving,
 *    turning or mirroring both poses and by flying it backwards (1e-9),
 *    and CSC whenever the turning circles are more than 4 rho apart;
 *  - primitives: every table entry lies within half a cell (plus the
 *    0.019 km Euler error bound v w T h / 2) of the exact circular arc,
 *    its heading within half a bin; flown points end on the successor's
 *    centre;
 *  - heuristic: consistent, h(c) <= cost(c -> c') + h(c'), and h(c) <=
 *    the cost of a primitive's part that meets the goal, over 20000
 *    random cells and all 15 primitives, so admissible;
 *  - search: a straight 30 km ends on entering the box, 29.5 km at 295 s,
 *    and is found optimal; on 40 small
 *    random instances with a non-uniform J, ARA*'s result (both guides)
 *    equals an exhaustive layer-by-layer Dijkstra written here, to 1e-9;
 *    plans chain by their primitives, end in the goal box, recompute to
 *    their cost; a deadline that cannot be met gives no path; a failing
 *    cost function stops the search; a downwind U-turn is found within
 *    the expansion bound, no shorter than its Dubins length less the goal
 *    box and no more than 15% longer.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/atc/dubins.h"
#include "../src/atc/lattice.h"
#include "../src/atc/plan.h"
#include "../src/rng.h"
#include "testlib.h"

static double wrap(double a)
{
    return fabs(atc_angle_diff(a, 0));
}

static double pose_err(const double a[3], const double b[3])
{
    return fmax(hypot(a[0] - b[0], a[1] - b[1]), wrap(a[2] - b[2]));
}

static void test_dubins(void)
{
    double a[3] = { 0, 0, 0 }, b[3] = { 10, 0, 0 }, u[3] = { 0, 2, M_PI };
    CHECK(fabs(atc_dubins_length(a, b, 1) - 10) < 1e-12, "straight %g",
          atc_dubins_length(a, b, 1));
    CHECK(fabs(atc_dubins_length(a, u, 1) - M_PI) < 1e-12, "U-turn %g",
          atc_dubins_length(a, u, 1));
    CHECK(isnan(atc_dubins_length(a, b, 0)), "rho 0 refused");

    gsl_rng *r = rwy_rng_new();
    gsl_rng_set(r, 7);
    double worst_end = 0, worst_sym = 0;
    int not_least = 0, below_line = 0, far_ccc = 0, far = 0;
    for (int i = 0; i < 3000; i++) {
        double rho = 0.5 + 3 * gsl_rng_uniform(r);
        double q0[3] = { 20 * gsl_rng_uniform(r) - 10, 20 * gsl_rng_uniform(r) - 10,
                         2 * M_PI * gsl_rng_uniform(r) };
        double q1[3] = { 20 * gsl_rng_uniform(r) - 10, 20 * gsl_rng_uniform(r) - 10,
                         2 * M_PI * gsl_rng_uniform(r) };
        double least = INFINITY;
        for (int w = 0; w < ATC_DUBINS_WORDS; w++) {
            atc_dubins_path p;
            if (!atc_dubins_word_path(q0, q1, rho, (atc_dubins_word)w, &p))
                continue;
            double e[3];
            atc_dubins_sample(&p, atc_dubins_path_length(&p), e);
            worst_end = fmax(worst_end, pose_err(e, q1));
            least = fmin(least, atc_dubins_path_length(&p));
        }
        atc_dubins_path best;
        atc_dubins_shortest(q0, q1, rho, &best);
        double d = atc_dubins_path_length(&best);
        not_least += fabs(d - least) > 1e-12;
        below_line += d < hypot(q1[0] - q0[0], q1[1] - q0[1]) - 1e-12;
        /* move and turn both */
        double th = 2 * M_PI * gsl_rng_uniform(r), tx = 5, ty = -3;
        double m0[3] = { cos(th) * q0[0] - sin(th) * q0[1] + tx,
                         sin(th) * q0[0] + cos(th) * q0[1] + ty, q0[2] + th };
        double m1[3] = { cos(th) * q1[0] - sin(th) * q1[1] + tx,
                         sin(th) * q1[0] + cos(th) * q1[1] + ty, q1[2] + th };
        worst_sym = fmax(worst_sym, fabs(atc_dubins_length(m0, m1, rho) - d));
        /* mirror in the x axis: left and right swap */
        double f0[3] = { q0[0], -q0[1], -q0[2] }, f1[3] = { q1[0], -q1[1], -q1[2] };
        worst_sym = fmax(worst_sym, fabs(atc_dubins_length(f0, f1, rho) - d));
        /* backwards: from q1 turned round to q0 turned round */
        double b0[3] = { q1[0], q1[1], q1[2] + M_PI }, b1[3] = { q0[0], q0[1], q0[2] + M_PI };
        worst_sym = fmax(worst_sym, fabs(atc_dubins_length(b0, b1, rho) - d));
        /* the CSC rule needs both pairs of circles far apart */
        double cl = hypot((q1[0] - rho * sin(q1[2])) - (q0[0] - rho * sin(q0[2])),
                          (q1[1] + rho * cos(q1[2])) - (q0[1] + rho * cos(q0[2])));
        double cr = hypot((q1[0] + rho * sin(q1[2])) - (q0[0] + rho * sin(q0[2])),
                          (q1[1] - rho * cos(q1[2])) - (q0[1] - rho * cos(q0[2])));
        if (cl > 4 * rho && cr > 4 * rho) {
            far++;
            far_ccc += best.word == ATC_RLR || best.word == ATC_LRL;
        }
    }
    gsl_rng_free(r);
    CHECK(worst_end < 1e-9, "words end off the target by %g", worst_end);
    CHECK(not_least == 0, "%d shortest not the least word", not_least);
    CHECK(below_line == 0, "%d shorter than the straight line", below_line);
    CHECK(worst_sym < 1e-9, "symmetries off by %g", worst_sym);
    CHECK(far > 100 && far_ccc == 0, "%d of %d far pairs CCC", far_ccc, far);

    /* sampling is 1-Lipschitz in position, 1/rho in heading */
    atc_dubins_path p;
    double q1[3] = { -3, 1, 2.0 };
    atc_dubins_shortest(a, q1, 1.5, &p);
    double prev[3], worst_step = 0;
    atc_dubins_sample(&p, 0, prev);
    double len = atc_dubins_path_length(&p);
    for (int i = 1; i <= 1000; i++) {
        double q[3];
        atc_dubins_sample(&p, len * i / 1000, q);
        double ds = len / 1000;
        worst_step = fmax(worst_step, fmax(hypot(q[0] - prev[0], q[1] - prev[1]) / ds,
                                           wrap(q[2] - prev[2]) * 1.5 / ds));
        memcpy(prev, q, sizeof q);
    }
    CHECK(worst_step <= 1 + 1e-9, "sampled steps up to %g of the arc length", worst_step);
}

static void test_lattice(const atc_lattice *L)
{
    double worst = 0, worst_psi = 0, worst_z = 0;
    double T = ATC_PRIM_S, v = ATC_SPEED;
    for (int b = 0; b < ATC_PSI_BINS; b++) {
        double psi = b * ATC_PSI_BIN;
        for (int k = 0; k < ATC_NPRIM; k++) {
            double om = L->turn[k], dx, dy;
            if (om == 0) {
                dx = v * T * cos(psi);
                dy = v * T * sin(psi);
            } else {
                dx = v / om * (sin(psi + om * T) - sin(psi));
                dy = -v / om * (cos(psi + om * T) - cos(psi));
            }
            const atc_prim *p = &L->prim[b][k];
            worst = fmax(worst, fmax(fabs(p->dx * ATC_CELL_XY - dx), fabs(p->dy * ATC_CELL_XY - dy)));
            worst_psi = fmax(worst_psi, fabs(p->dpsi * ATC_PSI_BIN - om * T));
            worst_z = fmax(worst_z, fabs(p->dz * ATC_CELL_Z - L->climb[k] * T));
        }
    }
    CHECK(worst <= ATC_CELL_XY / 2 + 0.019, "table %.4f km off the exact arcs", worst);
    CHECK(worst_psi <= ATC_PSI_BIN / 2 + 1e-12, "headings %.4f rad off", worst_psi);
    CHECK(worst_z <= ATC_CELL_Z / 2 + 1e-12, "heights %.4f km off", worst_z);
    CHECK(L->prim[0][0].dx == 24 && L->prim[0][0].dy == 0 && L->prim[0][0].dpsi == 0,
          "straight east: %d %d", L->prim[0][0].dx, L->prim[0][0].dy);
    CHECK(L->prim[0][2].dpsi == 15 && L->prim[0][1].dpsi == -15, "fast turns %d %d",
          L->prim[0][2].dpsi, L->prim[0][1].dpsi);

    atc_cell c = { 3, -7, 20, 40 };
    double worst_join = 0, worst_gap = 0;
    for (int k = 0; k < ATC_NPRIM; k++) {
        atc_point pts[ATC_FLY_MAX];
        size_t n = atc_lattice_fly(L, c, k, 100, 1.0, 30, pts);
        atc_cell e = atc_lattice_next(L, c, k);
        double x, y, z, psi;
        atc_cell_centre(e, &x, &y, &z, &psi);
        worst_join = fmax(worst_join, fmax(fmax(fabs(pts[n - 1].x - x), fabs(pts[n - 1].y - y)),
                                           fmax(fabs(pts[n - 1].z - z),
                                                wrap(pts[n - 1].psi - psi))));
        CHECK(n == 30 && fabs(pts[n - 1].t - 130) < 1e-12, "fly: %zu points to t %g", n,
              pts[n - 1].t);
        for (size_t i = 1; i < n; i++)
            worst_gap = fmax(worst_gap, fabs(hypot(pts[i].x - pts[i - 1].x,
                                                   pts[i].y - pts[i - 1].y) - v));
    }
    CHECK(worst_join < 1e-12, "flown primitives end %g off the next centre", worst_join);
    CHECK(worst_gap < 0.01, "1 s steps off 0.1 km by up to %g", worst_gap);
}

static void test_consistency(const atc_lattice *L)
{
    atc_plan_opts o;
    atc_plan_default(&o);
    atc_point goal = { .x = 1.3, .y = -2.2, .z = 0.4, .psi = 4.0 };
    gsl_rng *r = rwy_rng_new();
    gsl_rng_set(r, 11);
    int bad = 0, partial = 0;
    double worst = -INFINITY;
    for (int i = 0; i < 20000; i++) {
        atc_cell c = { (int32_t)gsl_rng_uniform_int(r, 800) - 400,
                       (int32_t)gsl_rng_uniform_int(r, 800) - 400,
                       (int32_t)gsl_rng_uniform_int(r, 100),
                       (int32_t)gsl_rng_uniform_int(r, ATC_PSI_BINS) };
        if (i % 4 == 0) {  /* near the goal too */
            c.ix = (int32_t)lround(goal.x / ATC_CELL_XY) + (int32_t)gsl_rng_uniform_int(r, 60) - 30;
            c.iy = (int32_t)lround(goal.y / ATC_CELL_XY) + (int32_t)gsl_rng_uniform_int(r, 60) - 30;
            c.iz = (int32_t)gsl_rng_uniform_int(r, 20);
        }
        double h = atc_plan_h_bound(L, c, 0, &goal, &o);
        for (int k = 0; k < ATC_NPRIM; k++) {
            /* a path that meets the goal on the way ends there */
            int hit = atc_plan_goal_sample(L, c, k, 0, &goal, &o, -INFINITY);
            double gap;
            if (hit >= 0) {
                double part;
                atc_plan_edge(L, NULL, c, k, 0, hit + 1, &part);
                gap = h - part;
                partial++;
            } else {
                atc_cell n = atc_lattice_next(L, c, k);
                gap = h - (L->prim[c.ipsi][k].length + atc_plan_h_bound(L, n, 30, &goal, &o));
            }
            worst = fmax(worst, gap);
            bad += gap > 1e-9;
        }
    }
    gsl_rng_free(r);
    CHECK(bad == 0, "%d inconsistent edges (worst %g)", bad, worst);
    CHECK(partial > 100, "only %d edges meet the goal on the way", partial);
}

/* ---- exhaustive Dijkstra by layers -------------------------------------- */

typedef struct entry {
    atc_cell c;
    double g;
} entry;

static int entry_cmp(const void *a, const void *b)
{
    const atc_cell *x = &((const entry *)a)->c, *y = &((const entry *)b)->c;
    if (x->ix != y->ix)
        return x->ix < y->ix ? -1 : 1;
    if (x->iy != y->iy)
        return x->iy < y->iy ? -1 : 1;
    if (x->iz != y->iz)
        return x->iz < y->iz ? -1 : 1;
    if (x->ipsi != y->ipsi)
        return x->ipsi < y->ipsi ? -1 : 1;
    double d = ((const entry *)a)->g - ((const entry *)b)->g;
    return d < 0 ? -1 : d > 0;
}

typedef struct field {
    double cx, cy;
} field;

/* A bumpy, non-negative J that differs between neighbouring cells. */
static double bumpy(void *ctx, double x, double y, double z, double psi, double t)
{
    const field *f = ctx;
    (void)t;
    return 0.6 + 0.5 * sin(1.7 * (x - f->cx)) * cos(1.3 * (y - f->cy)) + 0.1 * cos(psi) +
           0.2 * z;
}

static double dp_optimum(const atc_lattice *L, atc_cell start, const atc_point *goal,
                         const atc_plan_opts *o, const atc_cost *cost, int max_depth)
{
    entry *layer = malloc(sizeof *layer);
    size_t n = 1;
    layer[0] = (entry){ start, 0 };
    double best = INFINITY;
    int32_t floor_iz = (int32_t)ceil(fmin(0, goal->z - o->tol_z) / ATC_CELL_Z - 1e-9);
    for (int d = 1; d <= max_depth && n > 0; d++) {
        entry *next = malloc(n * ATC_NPRIM * sizeof *next);
        size_t m = 0;
        double least = INFINITY;
        for (size_t i = 0; i < n; i++)
            for (int k = 0; k < ATC_NPRIM; k++) {
                double t = 30.0 * (d - 1), g;
                int hit = atc_plan_goal_sample(L, layer[i].c, k, t, goal, o,
                                               fmin(0, goal->z - o->tol_z));
                if (hit >= 0) {    /* meeting the goal ends a path */
                    atc_plan_edge(L, cost, layer[i].c, k, t, hit + 1, &g);
                    best = fmin(best, layer[i].g + g);
                    continue;
                }
                atc_cell c = atc_lattice_next(L, layer[i].c, k);
                if (c.iz < floor_iz)
                    continue;
                atc_plan_edge(L, cost, layer[i].c, k, t, ATC_COST_SAMPLES, &g);
                next[m++] = (entry){ c, layer[i].g + g };
                least = fmin(least, layer[i].g + g);
            }
        qsort(next, m, sizeof *next, entry_cmp);
        size_t u = 0;
        /* sorted by g within a cell: keep each cell's first */
        for (size_t i = 0; i < m; i++)
            if (u == 0 || memcmp(&next[u - 1].c, &next[i].c, sizeof next[i].c) != 0)
                next[u++] = next[i];
        free(layer);
        layer = next;
        n = u;
        if (least >= best)
            break;
    }
    free(layer);
    return best;
}

/* The plan chains, ends in the box where it first meets it and
 * recomputes to its cost. */
static bool plan_valid(const atc_lattice *L, const atc_plan *p, const atc_point *goal,
                       const atc_plan_opts *o, const atc_cost *cost, double *recomputed)
{
    double g = 0;
    bool ok = p->n > 0;
    for (size_t i = 1; i < p->n && ok; i++) {
        double t = p->t0 + 30.0 * (double)(i - 1), e;
        int hit = atc_plan_goal_sample(L, p->cell[i - 1], p->prim[i], t, goal, o, -INFINITY);
        if (i + 1 < p->n) {
            atc_cell c = atc_lattice_next(L, p->cell[i - 1], p->prim[i]);
            ok = hit < 0 && memcmp(&c, &p->cell[i], sizeof c) == 0;
            atc_plan_edge(L, cost, p->cell[i - 1], p->prim[i], t, ATC_COST_SAMPLES, &e);
        } else {
            ok = hit >= 0 && fabs(p->frac - (hit + 1.0) / ATC_COST_SAMPLES) < 1e-12;
            atc_plan_edge(L, cost, p->cell[i - 1], p->prim[i], t, hit + 1, &e);
        }
        g += e;
    }
    *recomputed = g;
    return ok;
}

static void test_search(const atc_lattice *L)
{
    atc_plan_opts o;
    atc_plan_default(&o);
    o.time_budget_s = 0;
    o.max_expansions = 2000000;
    atc_point s = { .t = 0, .x = 0, .y = 0, .z = 1, .psi = 0 };
    atc_point g = { .x = 30, .y = 0, .z = 1, .psi = 0 };
    atc_plan p;
    /* nine primitives, then 2.5 km of the tenth into the box at 29.5 km */
    int rc = atc_plan_find(L, &s, &g, &o, NULL, &p);
    CHECK(rc == RWY_OK && p.optimal && fabs(p.cost - 29.5) < 1e-9 && p.n == 11 &&
              fabs(p.frac - 5.0 / 6) < 1e-12 && fabs(p.t1 - 295) < 1e-9,
          "straight 30 km: rc %d cost %.6f n %zu frac %g t1 %g optimal %d", rc, p.cost, p.n,
          p.frac, p.t1, p.optimal);
    atc_plan_free(&p);

    o.deadline = 280;      /* 29.5 km takes 295 s */
    rc = atc_plan_find(L, &s, &g, &o, NULL, &p);
    CHECK(rc == RWY_EFAIL && p.n == 0, "deadline 280 s: rc %d n %zu", rc, p.n);
    atc_plan_free(&p);
    o.deadline = INFINITY;

    /* small instances against the exhaustive search */
    gsl_rng *r = rwy_rng_new();
    gsl_rng_set(r, 5);
    int agree = 0, valid = 0, tried = 0;
    double worst = 0;
    for (int i = 0; i < 40; i++) {
        atc_point st = { .t = 0, .x = 2 * gsl_rng_uniform(r), .y = 2 * gsl_rng_uniform(r),
                         .z = 1.5, .psi = 2 * M_PI * gsl_rng_uniform(r) };
        /* a goal 3 or 4 random primitives away, moved a little */
        atc_cell c = atc_cell_of(st.x, st.y, st.z, st.psi);
        int depth = 3 + (int)gsl_rng_uniform_int(r, 2);
        for (int d = 0; d < depth; d++)
            c = atc_lattice_next(L, c, (int)gsl_rng_uniform_int(r, ATC_NPRIM));
        atc_point gl;
        atc_cell_centre(c, &gl.x, &gl.y, &gl.z, &gl.psi);
        gl.x += 0.6 * gsl_rng_uniform(r) - 0.3;
        gl.y += 0.6 * gsl_rng_uniform(r) - 0.3;
        field f = { gsl_rng_uniform(r), gsl_rng_uniform(r) };
        atc_cost cost = { .j = bumpy, .ctx = &f };
        double truth = dp_optimum(L, atc_cell_of(st.x, st.y, st.z, st.psi), &gl, &o, &cost, 6);
        for (int guide = 0; guide < 2; guide++) {
            o.guide = guide ? ATC_GUIDE_BOUND : ATC_GUIDE_DUBINS;
            tried++;
            rc = atc_plan_find(L, &st, &gl, &o, &cost, &p);
            double re = NAN;
            if (rc == RWY_OK && plan_valid(L, &p, &gl, &o, &cost, &re) &&
                fabs(re - p.cost) < 1e-9)
                valid++;
            if (rc == RWY_OK && p.optimal && fabs(p.cost - truth) < 1e-9)
                agree++;
            else
                worst = fmax(worst, fabs(p.cost - truth));
            atc_plan_free(&p);
        }
    }
    gsl_rng_free(r);
    o.guide = ATC_GUIDE_DUBINS;
    CHECK(agree == tried, "%d of %d plans equal the exhaustive optimum (worst %g)", agree,
          tried, worst);
    CHECK(valid == tried, "%d of %d plans valid", valid, tried);
}

static double failing(void *ctx, double x, double y, double z, double psi, double t)
{
    (void)ctx, (void)x, (void)y, (void)z, (void)psi;
    return t > 100 ? NAN : 0;
}

static void test_uturn(const atc_lattice *L)
{
    atc_plan_opts o;
    atc_plan_default(&o);
    o.time_budget_s = 0;
    atc_point s = { .t = 0, .x = 8, .y = -14, .z = 0.9, .psi = M_PI / 2 };
    atc_point g = { .x = 0, .y = 6, .z = 0.3, .psi = -M_PI / 2 };
    atc_plan p;
    atc_cost fail = { .j = failing };
    int rc = atc_plan_find(L, &s, &g, &o, &fail, &p);
    CHECK(rc == RWY_EINVAL, "failing cost: rc %d", rc);
    atc_plan_free(&p);
    rc = atc_plan_find(L, &s, &g, &o, NULL, &p);
    double q0[3] = { s.x, s.y, s.psi }, q1[3] = { g.x, g.y, g.psi };
    double dub = atc_dubins_length(q0, q1, ATC_TURN_RADIUS), re;
    bool ok = rc == RWY_OK && plan_valid(L, &p, &g, &o, NULL, &re);
    CHECK(ok && p.cost >= dub - 1.0 && p.cost <= 1.15 * dub,
          "U-turn: rc %d cost %.3f (Dubins %.3f), %zu expansions, eps %.3f", rc, p.cost, dub,
          p.expansions, p.eps);
    printf("# U-turn: cost %.3f km, Dubins %.3f km, %zu expansions, %zu states, "
           "%zu passes, eps %.3f%s\n",
           p.cost, dub, p.expansions, p.states, p.passes, p.eps, p.optimal ? " (optimal)" : "");
    atc_track t;
    size_t expect = p.n > 1 ? 1 + 30 * (p.n - 2) + (size_t)lround(p.frac * 30) : 1;
    int trc = atc_plan_track(L, &p, 1.0, "DW-0001", &t);
    CHECK(trc == 0 && t.n == expect && t.n > 0 &&
              atc_plan_in_goal_at(t.p[t.n - 1].x, t.p[t.n - 1].y, t.p[t.n - 1].z,
                                  t.p[t.n - 1].psi, &g, &o) &&
              fabs(t.p[t.n - 1].t - p.t1) < 1e-9,
          "densified to %zu points (%zu expected), ending in the box at %g", t.n, expect,
          t.n ? t.p[t.n - 1].t : NAN);
    free(t.p);
    atc_plan_free(&p);
}

int main(void)
{
    atc_lattice *L = malloc(sizeof *L);
    atc_lattice_init(L);
    test_dubins();
    test_lattice(L);
    test_consistency(L);
    test_search(L);
    test_uturn(L);
    free(L);
    return tl_done();
}
