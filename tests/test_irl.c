/* test_irl.c: the learned cost, its file, the guide, and training.
 *
 *  - spline densification: a 4 km circle sampled every 30 s comes back
 *    through its knots, within 0.03 km of the circle and 0.02 rad of its
 *    tangent five knots in from either end, where the natural ends' error
 *    has faded (linear interpolation strays by the 0.28 km sagitta); position lookup and the path gap are exact on lines;
 *  - J_space: u (L_xy - d)(L_z - |dz|) by hand at one separation, 0 beyond
 *    either threshold, derivatives equal to central differences (1e-6);
 *    the path gradient training uses equals the difference quotient of
 *    the path's spacing cost (1e-6 relative);
 *  - the route step, by hand: J += alpha (plan visits - demo visits),
 *    clamped at 0, unseen cells starting from `unseen`;
 *  - the model file: written and read back exactly; a file without the
 *    preamble, another version, another grid, a duplicate or negative or
 *    fractional cell each refused with its line;
 *  - the guide: with every weight 0, between the distance to the goal box
 *    and 8.3% more (plus a cell), 0 in the box, NAN off the grid;
 *  - training on 12 demonstrations, 3 epochs: every flight planned in
 *    every epoch, mean gap under 0.5 km, the same model byte for byte
 *    from the same seed, and a model read back plans the same path, a
 *    straight-in flight's within 0.5 km of its demonstration;
 *  - learning a known cost (seed 1): eight flights planned on a cost that
 *    makes a 4 km disc 21 times dearer are the demonstrations; the mean
 *    excess known cost of the learner's plans falls from the untrained
 *    model's to under half of it after 8 epochs, and is lower over epochs
 *    5-8 than over 1-4 (measured 110.2 km untrained, 18.7 after 8; seeds
 *    2-4, RWY_TEST_SEED=N, end at 40.0, 7.8, 34.4): with 20 a km inside
 *    the disc, where no demonstration flies, that is 5.5 km of each plan
 *    inside it before and 0.9 km after;
 *  - evaluation: on noise-free demonstrations a downwind flight turning
 *    y km north holds 2 (y - 3) km beyond the shortest path to a 3 km
 *    final (0.05 km); streams told by geometry match the labels; the
 *    groups' figures add up to the all-flights row.
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../src/atc/demo.h"
#include "../src/atc/eval.h"
#include "../src/atc/field.h"
#include "../src/atc/fleet.h"
#include "../src/atc/irl.h"
#include "../src/atc/lattice.h"
#include "../src/atc/model.h"
#include "../src/rng.h"
#include "testlib.h"

static atc_track line_track(double x0, double y0, double x1, double y1, size_t n, double t0)
{
    atc_track t = { .n = n };
    t.p = malloc(n * sizeof *t.p);
    for (size_t i = 0; i < n; i++) {
        double u = (double)i / (double)(n - 1);
        t.p[i] = (atc_point){ t0 + 10.0 * (double)i, x0 + u * (x1 - x0), y0 + u * (y1 - y0), 1, 0 };
    }
    atc_track_headings(&t);
    return t;
}

static void test_tracks(void)
{
    /* 4 km circle at 0.1 km/s: 0.75 rad between 30 s samples */
    atc_track c = { .n = 21 };
    c.p = malloc(c.n * sizeof *c.p);
    for (size_t i = 0; i < c.n; i++) {
        double th = 0.025 * 30.0 * (double)i;
        c.p[i] = (atc_point){ 30.0 * (double)i, 4 * cos(th), 4 * sin(th), 0.5, 0 };
    }
    atc_track d, lin;
    int rc = atc_track_densify(&c, 1, &d);
    CHECK(rc == 0 && d.n == 601, "densified to %zu", d.n);
    rc = atc_track_resample(&c, 1, &lin);
    CHECK(rc == 0, "resampled");
    double worst = 0, worst_psi = 0, worst_lin = 0;
    for (size_t i = 150; i + 150 < d.n; i++) {
        double th = 0.025 * d.p[i].t;
        worst = fmax(worst, fabs(hypot(d.p[i].x, d.p[i].y) - 4));
        worst_psi = fmax(worst_psi, fabs(atc_angle_diff(d.p[i].psi, th + M_PI / 2)));
        worst_lin = fmax(worst_lin, fabs(hypot(lin.p[i].x, lin.p[i].y) - 4));
    }
    CHECK(worst < 0.03 && worst_psi < 0.02 && worst_lin > 0.2,
          "spline off the circle by %.4f km, %.4f rad (linear %.3f km)", worst, worst_psi,
          worst_lin);
    CHECK(fabs(d.p[30].x - c.p[1].x) < 1e-12 && fabs(d.p[30].y - c.p[1].y) < 1e-12,
          "through the knots");
    free(c.p);
    free(d.p);
    free(lin.p);

    atc_track a = line_track(0, 0, 10, 0, 11, 0), b = line_track(0, 1, 10, 1, 6, 0);
    double x, y, z;
    CHECK(atc_track_at(&a, 25, &x, &y, &z) && fabs(x - 2.5) < 1e-12 && !atc_track_at(&a, 101, &x, &y, &z) &&
              !atc_track_at(&a, -1, &x, &y, &z),
          "position at a time");
    CHECK(fabs(atc_track_gap(&a, &b) - 1) < 1e-12 && atc_track_gap(&a, &a) == 0, "gap %g",
          atc_track_gap(&a, &b));
    free(a.p);
    free(b.p);
}

static double path_space_cost(const atc_model *m, const atc_track *t,
                              const atc_track *const *o, size_t n)
{
    double c = 0;
    for (size_t i = 1; i < t->n; i++) {
        const atc_point *a = &t->p[i - 1], *b = &t->p[i];
        double ds = sqrt((b->x - a->x) * (b->x - a->x) + (b->y - a->y) * (b->y - a->y) +
                         (b->z - a->z) * (b->z - a->z));
        c += ds * atc_model_space(m, o, n, b->x, b->y, b->z, b->t, NULL);
    }
    return c;
}

static void test_space(void)
{
    atc_model m;
    atc_model_init(&m);
    atc_track other = line_track(0, 0, 10, 0, 11, 0);
    const atc_track *o[1] = { &other };
    double g[2];
    double j = atc_model_space(&m, o, 1, 5, 2.5, 2, 50, g);   /* d 2.5, dz 1 */
    CHECK(fabs(j - 5 * 2) < 1e-12 && fabs(g[0] - 2) < 1e-12 && fabs(g[1] - 5) < 1e-12,
          "J_space %g, grad %g %g", j, g[0], g[1]);
    CHECK(atc_model_space(&m, o, 1, 5, 7.6, 1, 50, NULL) == 0 &&
              atc_model_space(&m, o, 1, 5, 1, 4.1, 50, NULL) == 0 &&
              atc_model_space(&m, o, 1, 5, 1, 1, 150, NULL) == 0,
          "zero beyond the thresholds and outside the other's time");
    double h = 1e-6, worst = 0;
    for (int k = 0; k < 2; k++) {
        double *l = k ? &m.l_z : &m.l_xy, keep = *l;
        atc_model_space(&m, o, 1, 4, 3, 2.2, 40, g);
        *l = keep + h;
        double up = atc_model_space(&m, o, 1, 4, 3, 2.2, 40, NULL);
        *l = keep - h;
        double dn = atc_model_space(&m, o, 1, 4, 3, 2.2, 40, NULL);
        *l = keep;
        worst = fmax(worst, fabs((up - dn) / (2 * h) - g[k]));
    }
    CHECK(worst < 1e-6, "dJ/dL off by %g", worst);
    /* a crossing path's gradient */
    atc_track p = line_track(5, -6, 5, 6, 25, 0);
    for (size_t i = 0; i < p.n; i++)
        p.p[i].z = 1 + 0.05 * (double)i;
    atc_irl_space_grad(&m, &p, o, 1, g);
    double worst_rel = 0;
    for (int k = 0; k < 2; k++) {
        double *l = k ? &m.l_z : &m.l_xy, keep = *l;
        *l = keep + h;
        double up = path_space_cost(&m, &p, o, 1);
        *l = keep - h;
        double dn = path_space_cost(&m, &p, o, 1);
        *l = keep;
        worst_rel = fmax(worst_rel, fabs((up - dn) / (2 * h) - g[k]) / fabs(g[k]));
    }
    CHECK(g[0] > 0 && g[1] > 0 && worst_rel < 1e-6, "path gradient %g %g, off by %g", g[0],
          g[1], worst_rel);
    free(p.p);
    free(other.p);
    atc_model_free(&m);
}

static uint64_t cell_at(double x, double y, double z, double psi)
{
    uint64_t c = 0;
    atc_model_cell(x, y, z, psi, &c);
    return c;
}

static void test_route_step(void)
{
    atc_model m;
    atc_model_init(&m);
    /* cells A (0,0), B (1,0), C (2,0), D (3,0) at z 1, heading 0 */
    uint64_t A = cell_at(0, 0, 1, 0), B = cell_at(1, 0, 1, 0), C = cell_at(2, 0, 1, 0),
             D = cell_at(3, 0, 1, 0);
    atc_model_set(&m, A, 0);
    atc_model_set(&m, B, 5);
    atc_model_set(&m, C, 0);
    atc_point pp[] = { { 0, 0, 0, 1, 0 }, { 1, 0.05, 0, 1, 0 }, { 2, -0.05, 0.05, 1, 0 },
                       { 3, 1, 0, 1, 0 }, { 4, 3, 0, 1, 0 } };
    atc_point dp[] = { { 0, 1, 0, 1, 0 }, { 1, 1.1, 0, 1, 0 }, { 2, 2, 0, 1, 0 },
                       { 3, 2, 0.1, 1, 0 } };
    atc_track plan = { .p = pp, .n = 5 }, demo = { .p = dp, .n = 4 };
    atc_train_opts o;
    atc_train_default(&o);
    CHECK(atc_irl_route_step(&m, &plan, &demo, 10, &o, NULL) == 0, "step");
    double a = atc_model_weight(&m, A), b = atc_model_weight(&m, B), c = atc_model_weight(&m, C),
           d = atc_model_weight(&m, D);
    CHECK(a == 30 && b == 0 && c == 0 && d == 110, "A %g (30) B %g (0) C %g (0) D %g (110)", a, b,
          c, d);
    CHECK(m.n == 4 && atc_model_route(&m, 0.1, 0.1, 1.05, 0.05) == 30 &&
              atc_model_route(&m, 50, 50, 1, 0) == 100,
          "nearest cell; unseen elsewhere");
    atc_model_free(&m);
}

static void test_file(void)
{
    atc_model m, back;
    atc_model_init(&m);
    m.l_xy = 6.25;
    m.l_z = 1.0 / 3;
    m.unseen = 80;
    snprintf(m.trained, sizeof m.trained, "a test");
    for (int i = 0; i < 500; i++)
        atc_model_set(&m, cell_at(0.25 * (i % 37) - 3, 0.25 * (i / 37), 0.125 * (i % 5),
                                  0.3 * (i % 11)),
                      M_PI * i / 7);
    char path[96], err[256];
    snprintf(path, sizeof path, "/tmp/rwycap-irl-%d-model.csv", (int)getpid());
    FILE *f = fopen(path, "w");
    CHECK(atc_model_write(f, &m) == 0, "written");
    fclose(f);
    CHECK(atc_model_read(path, &back, err, sizeof err) == 0, "read: %s", err);
    int diff = back.n != m.n || back.l_xy != m.l_xy || back.l_z != m.l_z ||
               back.unseen != m.unseen || strcmp(back.trained, m.trained) != 0;
    for (size_t i = 0; i < m.cap; i++)
        if (m.key[i])
            diff += atc_model_weight(&back, m.key[i] - 1) != m.w[i];
    CHECK(diff == 0, "%d differences after the round trip", diff);
    atc_model_free(&back);
    atc_model_free(&m);
    unlink(path);

    static const struct {
        const char *name, *text, *want;
    } bad[] = {
        { "plain", "ix,iy,iz,ipsi,weight\n1,2,3,4,5\n", ":1: not an rwycap atc model" },
        { "version", "# rwycap atc model 2\n# grid 0.25 0.25 0.125 50\n", ":1: model version 2" },
        { "grid", "# rwycap atc model 1\n# grid 0.5 0.5 0.125 50\n# unseen 100\n",
          ":2: grid '0.5 0.5 0.125 50'" },
        { "lacks", "# rwycap atc model 1\n# grid 0.25 0.25 0.125 50\nix,iy,iz,ipsi,weight\n",
          "lacks its unseen line" },
        { "twice",
          "# rwycap atc model 1\n# grid 0.25 0.25 0.125 50\n# unseen 100\n# spacing 7.5 3 1\n"
          "ix,iy,iz,ipsi,weight\n1,2,3,4,5\n1,2,3,4,6\n",
          ":7: cell 1,2,3,4 given twice" },
        { "negative",
          "# rwycap atc model 1\n# grid 0.25 0.25 0.125 50\n# unseen 100\n# spacing 7.5 3 1\n"
          "ix,iy,iz,ipsi,weight\n1,2,3,4,-5\n",
          ":6: weight below 0" },
        { "fraction",
          "# rwycap atc model 1\n# grid 0.25 0.25 0.125 50\n# unseen 100\n# spacing 7.5 3 1\n"
          "ix,iy,iz,ipsi,weight\n1.5,2,3,4,5\n",
          ":6: ix '1.5' is not an integer" },
        { "header",
          "# rwycap atc model 1\n# grid 0.25 0.25 0.125 50\n# unseen 100\n# spacing 7.5 3 1\n"
          "x,y,z,psi,w\n",
          ":5: the header must be ix,iy,iz,ipsi,weight" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        const char *p = tl_write_tmp(bad[i].name, bad[i].text);
        int rc = atc_model_read(p, &back, err, sizeof err);
        CHECK(rc == RWY_EINPUT && strstr(err, bad[i].want) && strstr(err, p) && back.n == 0,
              "%s: rc %d '%s'", bad[i].name, rc, err);
        unlink(p);
    }
}

static void test_field(void)
{
    atc_model m;
    atc_model_init(&m);
    m.unseen = 0;
    atc_plan_opts o;
    atc_plan_default(&o);
    atc_point s = { .x = 10, .y = -5 }, g = { .x = 0, .y = 0 };
    atc_field f;
    int rc = atc_field_build(&f, &m, &s, &g, &o, 5);
    CHECK(rc == 0, "built");
    int bad = 0;
    for (int i = 0; i < 400; i++) {
        double x = -4 + 0.037 * i, y = -9 + 0.031 * i;
        double e = hypot(fmax(fabs(x) - 0.5, 0), fmax(fabs(y) - 0.5, 0));
        double h = atc_field_at(&f, x, y);
        bad += !(h >= e - ATC_GRID_XY && h <= 1.083 * e + ATC_GRID_XY);
    }
    CHECK(bad == 0, "%d guides off the distance", bad);
    CHECK(atc_field_at(&f, 0.2, -0.3) == 0 && isnan(atc_field_at(&f, 40, 0)), "box and outside");
    atc_field_free(&f);
    atc_model_free(&m);
}

/* ---- landing slots ------------------------------------------------------------ */

/* Hand-worked: busy landings 100, 150 and 400 s, 64 s apart. */
static void test_slot_rule(void)
{
    const double busy[] = { 100, 150, 400 };
    const double t[] = { 90, 300, 350, 36, 164, 463.9 }, want[] = { 214, 300, 464, 36, 214, 464 };
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        double got = atc_fleet_slot(busy, 3, 64, t[i]);
        CHECK(got == want[i], "slot for %g s: %g, not %g", t[i], got, want[i]);
    }
    CHECK(atc_fleet_slot(busy, 3, 0, 100) == 100, "sep 0 moved a landing");
    /* where (b + 64) - b rounds to 63.999999999999986 (and 4050 + 2^-41 +
     * 64 to 4114), a landing moved past b is free, at least 64 s after it
     * as computed, and the search ends (it looped for ever) */
    const double b[] = { 101.7834439738432, 4050.0 + 0x1p-41 };
    for (int k = 0; k < 2; k++) {
        double got = atc_fleet_slot(&b[k], 1, 64, b[k] + 10);
        CHECK(got - b[k] >= 64 && got - b[k] < 64 + 1e-9 && !(got < b[k] + 64) &&
                  atc_fleet_slot(&b[k], 1, 64, got) == got,
              "slot after %.17g: %.17g", b[k], got);
    }
}

/* A flight alone lands at `alone`'s time; with that slot taken by a flight
 * 1000 km away (no spacing cost), it must hold exactly sep at its start
 * and then fly the same path, sep later; a flight already flying is
 * refused the slot instead. */
static void test_slots(const atc_lattice *L, const atc_model *m, const atc_plan_opts *po,
                       const atc_track *ex, const atc_track *alone)
{
    double land = alone->p[alone->n - 1].t;
    atc_point far[2] = { { land - 100, 1000, 1000, 1, 0 }, { land, 1000.1, 1000, 0, 0 } };
    atc_track other = { .id = "far", .p = far, .n = 2 };
    const atc_track *others[] = { &other };
    atc_plan_opts o = *po;
    atc_track held;
    atc_plan info;
    int rc = atc_fleet_fly(NULL, L, m, ex, others, 1, &o, 60, 1, &held, &info);
    CHECK(rc == 0 && held.n == alone->n + 1, "held plan: rc %d, %zu points (alone %zu)", rc,
          held.n, alone->n);
    if (rc == 0 && held.n == alone->n + 1) {
        CHECK(held.p[held.n - 1].t == land + 60, "lands at %.9g s, not %.9g",
              held.p[held.n - 1].t, land + 60);
        CHECK(fabs(held.held[0] - ex->p[0].t) < 1e-9 && fabs(held.held[1] - held.held[0] - 60) < 1e-9,
              "hold from %g to %g s", held.held[0], held.held[1]);
        CHECK(held.p[0].t == ex->p[0].t && held.p[0].x == ex->p[0].x && held.p[0].y == ex->p[0].y,
              "the hold is not at the start");
        double worst = 0;
        for (size_t i = 0; i < alone->n; i++)
            worst = fmax(worst, fabs(held.p[i + 1].t - alone->p[i].t - 60) +
                                    hypot(held.p[i + 1].x - alone->p[i].x,
                                          held.p[i + 1].y - alone->p[i].y));
        CHECK(worst < 1e-6, "the held path is not the path alone, 60 s later: %g", worst);
        double x, y, z;
        CHECK(!atc_track_at(&held, held.held[0] + 30, &x, &y, &z) &&
                  atc_track_at(&held, held.held[0], &x, &y, &z),
              "a holding aircraft is in the airspace");
    }
    free(held.p);
    /* a slot 60 s away is free: nothing changes */
    far[1].t = land + 60;
    rc = atc_fleet_fly(NULL, L, m, ex, others, 1, &o, 60, 1, &held, &info);
    CHECK(rc == 0 && held.n == alone->n && held.p[held.n - 1].t == land &&
              held.held[1] == held.held[0],
          "a free slot moved the landing: rc %d, %g s", rc, rc == 0 ? held.p[held.n - 1].t : NAN);
    free(held.p);
    far[1].t = land;
    atc_point a, b;
    atc_fleet_ends(ex, &a, &b);
    held = (atc_track){ .id = "x" };
    rc = atc_fleet_plan(NULL, L, m, &a, &b, others, 1, &o, 60, false, 1, &held, &info);
    CHECK(rc == RWY_EFAIL && held.n == 0, "a flight on its way took a taken slot: rc %d", rc);
    free(held.p);
}

static void on_epoch(void *ctx, const atc_epoch_report *r)
{
    int *ok = ctx;
    *ok &= r->planned == r->flights && r->mean_gap_km < 0.5 && r->l_xy >= 0 && r->l_z >= 0;
    printf("# epoch %zu: %zu/%zu planned, gap %.3f km, L_xy %.3f L_z %.3f, %zu expansions, "
           "%.2f s\n",
           r->epoch, r->planned, r->flights, r->mean_gap_km, r->l_xy, r->l_z, r->expansions,
           r->seconds);
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *s = calloc((size_t)n + 1, 1);
    if (fread(s, 1, (size_t)n, f) != (size_t)n)
        s[0] = 0;
    fclose(f);
    return s;
}

static void test_train(void)
{
    atc_demo_opts d;
    atc_demo_default(&d);
    d.flights = 12;
    atc_tracks demos;
    CHECK(atc_demo_generate(&d, &demos, NULL) == 0, "demos");
    atc_train_opts o;
    atc_train_default(&o);
    o.epochs = 3;
    o.plan.max_expansions = 20000;
    char path[2][96], err[256];
    for (int run = 0; run < 2; run++) {
        atc_model m;
        atc_model_init(&m);
        int ok = 1;
        CHECK(atc_train(&m, &demos, &o, on_epoch, &ok, err, sizeof err) == 0, "%s", err);
        CHECK(ok, "run %d: an epoch left flights unplanned or the gap over 0.5 km", run);
        snprintf(path[run], sizeof path[run], "/tmp/rwycap-irl-%d-trained%d.csv", (int)getpid(),
                 run);
        FILE *f = fopen(path[run], "w");
        atc_model_write(f, &m);
        fclose(f);
        atc_model_free(&m);
    }
    char *a = slurp(path[0]), *b = slurp(path[1]);
    CHECK(a && b && strcmp(a, b) == 0, "the same seed trains the same model");
    free(a);
    free(b);
    /* a model read back plans what the trained one did */
    atc_model m;
    CHECK(atc_model_read(path[0], &m, err, sizeof err) == 0, "%s", err);
    atc_lattice *L = malloc(sizeof *L);
    atc_lattice_init(L);
    atc_track ex, p1, p2;
    /* a straight-in flight: alone, a downwind one may turn sooner than
     * its demonstration, which extended for traffic */
    size_t si = 0;
    while (si + 1 < demos.n && demos.v[si].stream != ATC_SI)
        si++;
    atc_track_densify(&demos.v[si], 1, &ex);
    atc_plan i1, i2;
    int r1 = atc_fleet_fly(NULL, L, &m, &ex, NULL, 0, &o.plan, 0, 1, &p1, &i1);
    int r2 = atc_fleet_fly(NULL, L, &m, &ex, NULL, 0, &o.plan, 0, 1, &p2, &i2);
    CHECK(r1 == 0 && r2 == 0 && i1.cost == i2.cost && p1.n == p2.n &&
              atc_track_gap(&p1, &ex) < 0.5,
          "plans from the read model: %d %d, cost %g %g, gap %g", r1, r2, i1.cost, i2.cost,
          r1 == 0 ? atc_track_gap(&p1, &ex) : NAN);
    test_slots(L, &m, &o.plan, &ex, &p1);
    free(p1.p);
    free(p2.p);
    free(ex.p);
    free(L);
    atc_model_free(&m);
    atc_tracks_free(&demos);
    unlink(path[0]);
    unlink(path[1]);
}

/* ---- learning a known cost ------------------------------------------------- */

/* The truth: a 4 km disc centred 15 km along the way costs 20 a km. */
static double known(void *ctx, double x, double y, double z, double psi, double t)
{
    (void)ctx, (void)z, (void)psi, (void)t;
    return hypot(x - 15, y) < 4 ? 20 : 0;
}

static double cost_known(const atc_track *t)
{
    double c = 0;
    for (size_t i = 1; i < t->n; i++)
        c += hypot(t->p[i].x - t->p[i - 1].x, t->p[i].y - t->p[i - 1].y) *
             (1 + known(NULL, t->p[i].x, t->p[i].y, t->p[i].z, t->p[i].psi, t->p[i].t));
    return c;
}

typedef struct learning {
    const atc_lattice *L;
    const atc_tracks *demos;
    const atc_train_opts *o;
    double gap[16];            /* per epoch: mean known-cost gap, plan - demo */
    int failed;
} learning;

static double known_gap(learning *k, const atc_model *m)
{
    double sum = 0;
    for (size_t i = 0; i < k->demos->n; i++) {
        atc_track ex, out;
        atc_plan info;
        atc_track_densify(&k->demos->v[i], 1, &ex);
        if (atc_fleet_fly(NULL, k->L, m, &ex, NULL, 0, &k->o->plan, 0, 1, &out, &info) == RWY_OK)
            sum += cost_known(&out) - cost_known(&ex);
        else
            k->failed++;
        free(ex.p);
        free(out.p);
    }
    return sum / (double)k->demos->n;
}

static void on_learning(void *ctx, const atc_epoch_report *r)
{
    learning *k = ctx;
    if (r->epoch < 16)
        k->gap[r->epoch] = known_gap(k, r->model);
}

static void test_known_cost(void)
{
    atc_lattice *L = malloc(sizeof *L);
    atc_lattice_init(L);
    atc_plan_opts po;
    atc_plan_default(&po);
    po.time_budget_s = 0;
    po.max_expansions = 200000;
    atc_cost truth = { .j = known };
    /* eight demonstrations from y = -2 .. 2 eastwards, planned on the
     * truth, in separate time windows */
    atc_tracks demos = { calloc(8, sizeof(atc_track)), 0 };
    int made = 0;
    for (int i = 0; i < 8; i++) {
        double y = -2 + 4.0 * i / 7;
        atc_point s = { .t = 1000.0 * i, .x = 0, .y = y, .z = 1, .psi = 0 };
        atc_point g = { .x = 30, .y = y, .z = 1, .psi = 0 };
        atc_plan p;
        char id[16];
        snprintf(id, sizeof id, "X-%d", i);
        made += atc_plan_find(L, &s, &g, &po, &truth, &p) == RWY_OK &&
                atc_plan_track(L, &p, 1, id, &demos.v[demos.n++]) == 0;
        atc_plan_free(&p);
    }
    CHECK(made == 8, "%d of 8 demonstrations planned on the known cost", made);
    atc_train_opts o;
    atc_train_default(&o);
    o.rate = 0;               /* no traffic: the route weights alone */
    o.epochs = 8;
    if (getenv("RWY_TEST_SEED"))   /* other seeds, to measure by hand */
        o.seed = strtoull(getenv("RWY_TEST_SEED"), NULL, 10);
    o.plan.max_expansions = 30000;
    learning k = { .L = L, .demos = &demos, .o = &o };
    atc_model m;
    char err[256];
    /* the seeded, untrained model */
    atc_train_opts o0 = o;
    o0.epochs = 0;
    atc_model_init(&m);
    atc_train(&m, &demos, &o0, NULL, NULL, err, sizeof err);
    k.gap[0] = known_gap(&k, &m);
    atc_model_free(&m);
    atc_model_init(&m);
    CHECK(atc_train(&m, &demos, &o, on_learning, &k, err, sizeof err) == 0, "%s", err);
    double early = (k.gap[1] + k.gap[2] + k.gap[3] + k.gap[4]) / 4;
    double late = (k.gap[5] + k.gap[6] + k.gap[7] + k.gap[8]) / 4;
    printf("# known cost: gap untrained %.2f, epochs 1-8:", k.gap[0]);
    for (int e = 1; e <= 8; e++)
        printf(" %.2f", k.gap[e]);
    printf(" (means %.2f, %.2f)\n", early, late);
    CHECK(k.failed == 0, "%d plans failed", k.failed);
    CHECK(k.gap[0] > 20 && k.gap[8] < 0.5 * k.gap[0] && late < early,
          "learning lowers the known-cost gap: %.2f untrained, %.2f after 8 epochs, "
          "epochs 1-4 %.2f, 5-8 %.2f",
          k.gap[0], k.gap[8], early, late);
    atc_model_free(&m);
    atc_tracks_free(&demos);
    free(L);
}

/* ---- evaluation ------------------------------------------------------------ */

static void test_eval(void)
{
    /* noise-free demonstrations: a downwind flight turning at y flies
     * 2 (y - 3) km beyond the shortest path that joins a 3 km final */
    atc_demo_opts d;
    atc_demo_default(&d);
    d.flights = 12;
    d.noise_km = 0;
    d.dt = 5;
    atc_tracks demos;
    double *yt = NULL;
    int rc = atc_demo_generate(&d, &demos, &yt);
    CHECK(rc == 0, "demos");
    double worst = 0;
    int dw = 0, streams = 0;
    for (size_t i = 0; i < demos.n; i++) {
        atc_track t = demos.v[i];
        t.stream = ATC_UNKNOWN;        /* by geometry, not by the label */
        streams += atc_eval_stream(&t) == demos.v[i].stream;
        if (demos.v[i].stream != ATC_DW)
            continue;
        dw++;
        double hold = atc_track_length(&demos.v[i]) - atc_eval_shortest(&demos.v[i], 3);
        worst = fmax(worst, fabs(hold - 2 * (yt[i] - 3)));
    }
    CHECK(dw == 6 && worst < 0.05, "holding off 2 (y_turn - 3) by %.4f km over %d flights",
          worst, dw);
    CHECK(streams == 12, "%d of 12 streams told by geometry", streams);
    /* the pipeline, against a model trained on them */
    atc_train_opts o;
    atc_train_default(&o);
    o.epochs = 1;
    o.plan.max_expansions = 20000;
    atc_model m;
    atc_model_init(&m);
    char err[256];
    rc = atc_train(&m, &demos, &o, NULL, NULL, err, sizeof err);
    CHECK(rc == 0, "%s", err);
    atc_eval_opts eo;
    atc_eval_default(&eo);
    eo.plan.max_expansions = 20000;
    atc_eval e;
    rc = atc_eval_run(&m, &demos, &eo, &e, err, sizeof err);
    CHECK(rc == 0 && e.n == 12 && e.ngroups >= 1, "eval: %s", rc ? err : "");
    if (rc == 0) {
        const atc_eval_group *all = &e.group[e.ngroups];
        size_t flights = 0, imm = 0, ndw = 0;
        double hold = 0;
        for (size_t g = 0; g < e.ngroups; g++)
            flights += e.group[g].flights;
        for (size_t i = 0; i < e.n; i++)
            if (e.flight[i].stream == ATC_DW) {
                ndw++;
                hold += e.flight[i].holding[0];
                imm += e.flight[i].holding[0] < 1;
            }
        CHECK(flights == 12 && all->flights == 12 && all->planned == 12 && all->downwind == ndw &&
                  fabs(all->holding[0] - hold / (double)ndw) < 1e-9 &&
                  fabs(all->immediate[0] - (double)imm / (double)ndw) < 1e-12 &&
                  all->gap < 0.5 && all->throughput[0] > 10 && all->throughput[1] > 10,
              "groups add up: %zu flights, %zu planned, holding %.3f, immediate %.3f, gap %.3f, "
              "throughput %.1f / %.1f",
              all->flights, all->planned, all->holding[0], all->immediate[0], all->gap,
              all->throughput[0], all->throughput[1]);
        atc_eval_free(&e);
    }
    atc_model_free(&m);
    atc_tracks_free(&demos);
    free(yt);
}

int main(void)
{
    test_slot_rule();
    rwy_lib_init();
    test_tracks();
    test_space();
    test_route_step();
    test_file();
    test_field();
    test_train();
    test_known_cost();
    test_eval();
    return tl_done();
}
