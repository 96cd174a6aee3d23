/* test_sched.c: the gap rule and the window search.
 *
 * Hand-built schedule S = {100, 300, 428, 500}, T_sep = 64: open windows are
 * (-inf, 36], [164, 236], [364, 364] (a gap of exactly 2 T_sep) and
 * [564, inf); the gap 428..500 has none.  Then random schedules against an
 * oracle that checks x against every slot, not just its neighbours.
 */
#include <gsl/gsl_rng.h>
#include <math.h>

#include "../src/rng.h"
#include "../src/sched.h"
#include "testlib.h"

static void expect_open(rwy_sched *s, double x, bool want)
{
    CHECK(rwy_sched_open(s, x) == want, "open(%g) should be %d", x, want);
}

static void test_hand_built(void)
{
    rwy_sched s;
    rwy_sched_init(&s, 64);
    /* empty: everything open */
    expect_open(&s, -5, true);
    expect_open(&s, 1e9, true);
    CHECK(rwy_sched_next_open(&s, 3) == 3, "next_open on empty S");
    static const double slots[] = { 428, 100, 500, 300 };  /* any order */
    for (int i = 0; i < 4; i++)
        rwy_sched_insert(&s, slots[i]);
    CHECK(s.s.n == 4 && s.s.v[0] == 100 && s.s.v[3] == 500, "insert keeps order");

    /* before the first slot */
    expect_open(&s, -1000, true);
    expect_open(&s, 36, true);        /* exactly S_0 - T_sep */
    expect_open(&s, 36.001, false);
    /* between 100 and 300 */
    expect_open(&s, 163.999, false);
    expect_open(&s, 164, true);       /* exactly S_k + T_sep */
    expect_open(&s, 200, true);
    expect_open(&s, 236, true);       /* exactly S_{k+1} - T_sep */
    expect_open(&s, 236.001, false);
    expect_open(&s, 300, false);      /* on a slot */
    /* 300..428: a single instant */
    expect_open(&s, 363.999, false);
    expect_open(&s, 364, true);
    expect_open(&s, 364.001, false);
    /* 428..500: no room */
    for (double x = 428; x <= 500; x += 0.5)
        expect_open(&s, x, false);
    /* after the last slot */
    expect_open(&s, 563.999, false);
    expect_open(&s, 564, true);
    expect_open(&s, 1e12, true);

    /* the window search */
    CHECK(rwy_sched_next_open(&s, 40) == 164, "next_open(40) = %g",
          rwy_sched_next_open(&s, 40));
    CHECK(rwy_sched_next_open(&s, 200) == 200, "open x is its own next");
    CHECK(rwy_sched_next_open(&s, 237) == 364, "next_open(237) = %g",
          rwy_sched_next_open(&s, 237));
    CHECK(rwy_sched_next_open(&s, 364.5) == 564, "next_open(364.5) = %g",
          rwy_sched_next_open(&s, 364.5));
    CHECK(rwy_sched_next_open(&s, 600) == 600, "open tail");
    CHECK(rwy_sched_count_le(&s, 300) == 2 && rwy_sched_count_le(&s, 99) == 0,
          "count_le");
    rwy_sched_free(&s);
}

/* Every slot at or before x is T_sep behind it, every later one T_sep
 * ahead: written per slot, as doc/model.md writes it per neighbour. */
static bool oracle_open(const rwy_sched *s, double x)
{
    for (size_t i = 0; i < s->s.n; i++) {
        double v = s->s.v[i];
        if (v <= x ? !(v + s->mu[0][0] <= x) : !(x <= v - s->mu[0][0]))
            return false;
    }
    return true;
}

static void test_random(void)
{
    /* 200 schedules of 40 slots with gaps Tsep + Exp(mean 70): seed 9 */
    gsl_rng *r = rwy_rng_new();
    gsl_rng_set(r, 9);
    int bad_open = 0, bad_next = 0, checked = 0;
    for (int k = 0; k < 200; k++) {
        rwy_sched s;
        rwy_sched_init(&s, 64);
        double t = 0;
        for (int i = 0; i < 40; i++) {
            t = rwy_rand_shifted_exp(r, t + 64, 1.0 / 70);
            rwy_sched_insert(&s, t);
        }
        for (int j = 0; j < 200; j++) {
            double x = gsl_rng_uniform(r) * (t + 200) - 100;
            bool o = rwy_sched_open(&s, x);
            bad_open += o != oracle_open(&s, x);
            checked++;
            if (o)
                continue;
            double w = rwy_sched_next_open(&s, x);
            /* w is open, and nothing between x and w is (500 probes) */
            bool ok = w > x && oracle_open(&s, w);
            for (int q = 0; ok && q < 500; q++) {
                double y = x + (w - x) * gsl_rng_uniform(r);
                ok = y >= w || !oracle_open(&s, y);
            }
            bad_next += !ok;
        }
        rwy_sched_free(&s);
    }
    CHECK(bad_open == 0, "gap rule disagrees with the oracle %d times of %d",
          bad_open, checked);
    CHECK(bad_next == 0, "window search wrong %d times", bad_next);
    gsl_rng_free(r);
}

int main(void)
{
    rwy_lib_init();
    test_hand_built();
    test_random();
    return tl_done();
}
