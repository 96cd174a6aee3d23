/* test_engine.c: the merge procedure on hand-worked schedules, and the
 * engine's guarantees.
 *
 * Hand-worked cases use scripted arrivals, T_sep 64 s, T_base 60 s, dt 1 s
 * so every time is exact; each is run through both engines.  Then:
 *  - with no random message time (datalink; voice with tau-sd 0) the two
 *    engines agree draw for draw, aircraft by aircraft;
 *  - advancing in chunks equals advancing at once (finite and open horizon);
 *  - a parameter changed mid-run leaves what happened before alone and
 *    governs what is drawn after;
 *  - same seed, same run; results do not depend on thread count.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/engine.h"
#include "../src/pairs.h"
#include "../src/replicate.h"
#include "../src/rng.h"
#include "../src/sched.h"
#include "../src/theory.h"
#include "../src/trace.h"
#include "testlib.h"

static const rwy_engine_kind kinds[] = { RWY_ENGINE_STEP, RWY_ENGINE_EVENT };


typedef struct expect {
    double turn, merge, hold;
    int immediate;
    unsigned attempts;
} expect;

static void run_case(const char *name, const rwy_params *p, const rwy_script *sc,
                     const expect *want, size_t n)
{
    for (int k = 0; k < 2; k++) {
        char err[200];
        rwy_engine *e = rwy_engine_new_script(p, kinds[k], sc, err, sizeof err);
        CHECK(e != NULL, "%s: %s", name, err);
        if (!e)
            continue;
        CHECK(rwy_engine_advance(e, p->horizon) == RWY_OK, "%s: advance", name);
        CHECK(rwy_engine_count(e, RWY_DW) == n, "%s/%s: %zu downwind, want %zu",
              name, rwy_engine_kind_name(kinds[k]), rwy_engine_count(e, RWY_DW), n);
        for (size_t i = 0; i < n && i < rwy_engine_count(e, RWY_DW); i++) {
            const rwy_aircraft *a = rwy_engine_aircraft(e, RWY_DW, i);
            const expect *w = &want[i];
            bool same = isnan(w->turn)
                            ? !a->merged
                            : a->merged && a->t_turn == w->turn &&
                                  a->t_merge == w->merge && a->t_hold == w->hold;
            CHECK(same && a->immediate == w->immediate &&
                      a->attempts == w->attempts,
                  "%s/%s aircraft %zu: turn %g merge %g hold %g imm %d att %u; "
                  "want %g %g %g %d %u", name, rwy_engine_kind_name(kinds[k]),
                  i + 1, a->t_turn, a->t_merge, a->t_hold, a->immediate,
                  a->attempts, w->turn, w->merge, w->hold, w->immediate,
                  w->attempts);
        }
        rwy_engine_free(e);
    }
}

/* When the clearance waits for its message (and read-back), by hand:
 * voice with tau_msg 4 s exactly, latency 0.5 s, no pilot delay, dt 1 s.
 * DW at 50 alone: the turn at 50 + 0.5 (paper), + 4 (message), + 8
 * (read-back).  With a slot at 180 and the read-back: the proposal
 * t + 68.5 must reach 180 + 64 = 244, so t = 176 on the grid: turn 184.5,
 * merge 244.5, hold 134.5. */
static void test_clearance(void)
{
    rwy_params p = tl_hand_params();
    p.mode = RWY_MODE_VOICE;
    p.tau_mean = 4;
    p.tau_sd = 0;
    p.latency = 0.5;
    static const double dw[] = { 50 }, si[] = { 180 };
    rwy_script alone = { .dw = dw, .n_dw = 1 }, blocked = { .si = si, .n_si = 1, .dw = dw,
                                                             .n_dw = 1 };
    expect paper[] = { { 50.5, 110.5, 0.5, 1, 1 } }, message[] = { { 54.5, 114.5, 4.5, 1, 1 } };
    expect readback[] = { { 58.5, 118.5, 8.5, 1, 1 } }, late[] = { { 184.5, 244.5, 134.5, 0, 1 } };
    p.clearance = RWY_CLEAR_PAPER;
    run_case("clearance paper", &p, &alone, paper, 1);
    p.clearance = RWY_CLEAR_MESSAGE;
    run_case("clearance message", &p, &alone, message, 1);
    p.clearance = RWY_CLEAR_READBACK;
    run_case("clearance readback", &p, &alone, readback, 1);
    run_case("clearance readback, a slot at 180", &p, &blocked, late, 1);
}

static void test_hand_worked(void)
{
    rwy_params p = tl_hand_params();

    /* 1. SI {200, 400}; DW {50, 100, 150, 390}.
     * DW1 at 50: proposal 110 <= 200 - 64 = 136: immediate, hold 0.
     * DW2 at 100: 160 is within 64 of 110; 110..200 is 90 < 128, no room;
     *   window [264, 336] after 200: turn 204, hold 104.
     * DW3 waits for DW2's turn at 204: first look 264 is on DW2; 328 <= 336:
     *   turn 268, hold 118, not immediate (its predecessor had not turned).
     * DW4 at 390: 450 < 464: tail window [464, inf): turn 404, hold 14. */
    static const double si1[] = { 200, 400 }, dw1[] = { 50, 100, 150, 390 };
    rwy_script s1 = { .si = si1, .n_si = 2, .dw = dw1, .n_dw = 4 };
    expect e1[] = { { 50, 110, 0, 1, 1 }, { 204, 264, 104, 0, 1 },
                    { 268, 328, 118, 0, 1 }, { 404, 464, 14, 0, 1 } };
    run_case("gaps", &p, &s1, e1, 4);

    /* 2. Exactly T_sep: SI {200}; DW at 76 proposes 136 = 200 - 64: open,
     * immediate.  DW at 205 proposes 265, 65 s after the slot at 200 and
     * far from the merge at 136: open, immediate. */
    static const double si2[] = { 200 }, dw2[] = { 76, 205 };
    rwy_script s2 = { .si = si2, .n_si = 1, .dw = dw2, .n_dw = 2 };
    expect e2[] = { { 76, 136, 0, 1, 1 }, { 205, 265, 0, 1, 1 } };
    run_case("exactly T_sep", &p, &s2, e2, 2);
    /* one second later and the first misses: 137 > 136, next window 264 */
    static const double dw2b[] = { 77 };
    rwy_script s2b = { .si = si2, .n_si = 1, .dw = dw2b, .n_dw = 1 };
    expect e2b[] = { { 204, 264, 127, 0, 1 } };
    run_case("T_sep + 1", &p, &s2b, e2b, 1);

    /* 3. A failed final check.  Nominal E[eta] = 5, scripted eta 30 then 5;
     * latency 0.  DW at 50: proposal 50 + 5 + 60 = 115 <= 136: cleared; eta
     * 30 turns at 80, merges at 140 > 136: fails, evaluation restarts at 80.
     * From 80, proposals need >= 264: t = 199; eta 5: turn 204, merge 264. */
    rwy_params p3 = p;
    p3.pilot_mean = 5;
    p3.pilot_shape = 4;
    static const double eta3[] = { 30, 5 };
    rwy_script s3 = { .si = si2, .n_si = 1, .dw = (const double[]){ 50 },
                      .n_dw = 1, .eta = eta3, .n_eta = 2 };
    expect e3[] = { { 204, 264, 154, 0, 2 } };
    run_case("failed final check", &p3, &s3, e3, 1);

    /* 4. Voice with a constant 4 s message through scripted outages:
     * up [0,100), down [100,103), up [103,104), down [104,110), up after.
     * DW at 98: 98+4 and 99+4 reach 100 (cut); down till 103; 103+4 > 104
     * (cut); down till 110; passes at 110.  No straight-in traffic. */
    rwy_params p4 = p;
    p4.mode = RWY_MODE_VOICE;
    p4.tau_mean = 4;
    p4.tau_sd = 0;
    p4.pa = 0.5;
    static const double sw4[] = { 100, 103, 104, 110 };
    rwy_script s4 = { .dw = (const double[]){ 98 }, .n_dw = 1,
                      .link_scripted = true, .link_up0 = true, .link_sw = sw4,
                      .n_link_sw = 4 };
    expect e4[] = { { 110, 170, 12, 0, 1 } };
    run_case("outages", &p4, &s4, e4, 1);
    /* the message fits exactly before the outage: sent at 95, ends 99 < 100 */
    rwy_script s4b = s4;
    s4b.dw = (const double[]){ 95 };
    expect e4b[] = { { 95, 155, 0, 1, 1 } };
    run_case("message just fits", &p4, &s4b, e4b, 1);

    /* 5. The horizon.  Horizon 300; SI every 64 s from 100 to 420 leaves
     * only (-inf, 36] and [484, inf).  DW1 at 10 would turn at 424 > 300:
     * unmerged; DW2 never gets its turn: unmerged. */
    rwy_params p5 = p;
    p5.horizon = 300;
    static const double si5[] = { 100, 164, 228, 292, 356, 420 };
    rwy_script s5 = { .si = si5, .n_si = 6, .dw = (const double[]){ 10, 20 },
                      .n_dw = 2 };
    expect e5[] = { { NAN, 0, 0, 0, 0 }, { NAN, 0, 0, 0, 0 } };
    run_case("horizon", &p5, &s5, e5, 2);
    for (int k = 0; k < 2; k++) {
        char err[200];
        rwy_engine *e = rwy_engine_new_script(&p5, kinds[k], &s5, err, sizeof err);
        rwy_engine_advance(e, 300);
        rwy_metrics m;
        rwy_engine_metrics(e, 0, 300, &m);
        CHECK(m.n_si == 4 && m.n_downwind == 2 && m.n_merged == 0 &&
                  m.throughput == 48 && m.immediate_fraction == 0 &&
                  isnan(m.mean_hold),
              "horizon metrics: si %llu dw %llu merged %llu thr %g imm %g hold %g",
              (unsigned long long)m.n_si, (unsigned long long)m.n_downwind,
              (unsigned long long)m.n_merged, m.throughput, m.immediate_fraction,
              m.mean_hold);
        rwy_engine_free(e);
    }

    /* 6. Cleared before the horizon, merging after it: immediate, but
     * neither a merge nor a holding time within (0, T]. */
    rwy_script s6 = { .dw = (const double[]){ 250 }, .n_dw = 1 };
    rwy_engine *e = rwy_engine_new_script(&p5, RWY_ENGINE_EVENT, &s6, NULL, 0);
    rwy_engine_advance(e, 300);
    rwy_metrics m;
    rwy_engine_metrics(e, 0, 300, &m);
    CHECK(m.n_downwind == 1 && m.n_immediate == 1 && m.n_merged == 0 &&
              m.immediate_fraction == 1 && isnan(m.mean_hold) && m.throughput == 0,
          "merge after the horizon counted wrongly");
    CHECK(rwy_aircraft_phase(rwy_engine_aircraft(e, RWY_DW, 0), 300) ==
              RWY_PH_TURNING, "phase at 300 should be turning");
    rwy_engine_free(e);
}

/* ---- the two engines, draw for draw -------------------------------------- */

static bool same_records(rwy_engine *a, rwy_engine *b, const char *what)
{
    for (int s = 0; s < 2; s++) {
        size_t n = rwy_engine_count(a, (rwy_stream)s);
        if (n != rwy_engine_count(b, (rwy_stream)s)) {
            CHECK(0, "%s: %zu vs %zu aircraft in stream %d", what, n,
                  rwy_engine_count(b, (rwy_stream)s), s);
            return false;
        }
        for (size_t i = 0; i < n; i++) {
            const rwy_aircraft *x = rwy_engine_aircraft(a, (rwy_stream)s, i);
            const rwy_aircraft *y = rwy_engine_aircraft(b, (rwy_stream)s, i);
            bool eq = x->t_entry == y->t_entry && x->merged == y->merged &&
                      x->immediate == y->immediate && x->attempts == y->attempts &&
                      (!x->merged || x->t_merge == y->t_merge) &&
                      (s == RWY_SI || !x->merged || x->t_turn == y->t_turn);
            if (!eq) {
                CHECK(0, "%s: stream %d aircraft %zu differs: entry %.6f/%.6f "
                      "turn %.6f/%.6f att %u/%u", what, s, i + 1, x->t_entry,
                      y->t_entry, x->t_turn, y->t_turn, x->attempts, y->attempts);
                return false;
            }
        }
    }
    return true;
}

/* One replication in both engines: whether their records are the same. */
static bool engines_alike(const rwy_params *p, uint64_t seed, uint64_t rep, const char *what)
{
    rwy_engine *a = rwy_engine_new(p, RWY_ENGINE_STEP, seed, rep, NULL, 0);
    rwy_engine *b = rwy_engine_new(p, RWY_ENGINE_EVENT, seed, rep, NULL, 0);
    /* the oracle's link, switch for switch (a lazy one has the same law
     * but other draws) */
    CHECK(rwy_engine_set_link_history(b, true) == RWY_OK, "link history");
    rwy_engine_advance(a, p->horizon);
    rwy_engine_advance(b, p->horizon);
    bool same = same_records(a, b, what);
    rwy_engine_free(a);
    rwy_engine_free(b);
    return same;
}

static void test_draw_for_draw(void)
{
    struct { rwy_mode mode; double pa, lsi, ldw, tau_sd, mu; } pts[] = {
        { RWY_MODE_DATALINK, 0.5, 60, 30, 1, 1 },
        { RWY_MODE_DATALINK, 0.8, 200, 100, 1, 0.2 },
        { RWY_MODE_DATALINK, 1.0, 30, 3000, 1, 1 },
        { RWY_MODE_VOICE, 0.6, 60, 30, 0, 1 },
        { RWY_MODE_VOICE, 0.9, 20, 200, 0, 0.5 },
    };
    int equal = 0, total = 0;
    for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++) {
        rwy_params p;
        rwy_params_default(&p);
        p.mode = pts[k].mode;
        p.pa = pts[k].pa;
        p.lambda_si = pts[k].lsi;
        p.lambda_dw = pts[k].ldw;
        p.tau_sd = pts[k].tau_sd;
        p.mu_on = pts[k].mu;
        for (uint64_t rep = 0; rep < 40; rep++) {
            char what[96];
            snprintf(what, sizeof what, "point %zu rep %llu", k,
                     (unsigned long long)rep);
            equal += engines_alike(&p, 77, rep, what);
            total++;
        }
    }
    printf("draw for draw: %d of %d replications identical\n", equal, total);
}

/* ---- a mixed fleet and runway occupancy ------------------------------------------ */

/* Saturated straight-in throughput against 3600 / (E[sep] + 1/Lambda_SI),
 * 20 ten-hour replications (a 1.5% bound; the first slot's offset costs
 * about 1/40 of an hour's count, 0.25% of ten hours). */
static void test_fleet_closed_form(void)
{
    static const struct { const char *fleet; double rot_m, rot_sd, want_sep; } cases[] = {
        { "large=0.5,heavy=0.5", 0, 0, 90.0 },       /* (2.5 + 2.5 + 5 + 4) / 4 nm */
        { "none", 90, 10, NAN },
        { "small=0.3,large=0.4,heavy=0.3", 48, 11, NAN },
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        rwy_params p;
        rwy_params_default(&p);
        rwy_params_make_ideal(&p);
        p.lambda_si = 3000;
        p.lambda_dw = 0.01;
        p.horizon = 36000;
        char err[256];
        int kf = rwy_param_key_find("fleet-si");
        CHECK(rwy_param_key_set(&p, kf, cases[c].fleet, err, sizeof err) == 0, "%s", err);
        p.fleet_dw = p.fleet_si;
        p.rot.mean = cases[c].rot_m;
        p.rot.sd = cases[c].rot_sd;
        rwy_metrics m[20];
        CHECK(rwy_replicate(&p, RWY_ENGINE_EVENT, 3, 0, 20, 1, m, err, sizeof err) == 0, "%s",
              err);
        double sum = 0;
        for (int i = 0; i < 20; i++)
            sum += m[i].throughput;
        double got = sum / 20, want = rwy_theory_si_saturated(&p);
        if (!isnan(cases[c].want_sep))
            CHECK(fabs(rwy_params_sep_mean(&p) - cases[c].want_sep) < 1e-9,
                  "E[sep] %.6f s, want %.1f", rwy_params_sep_mean(&p), cases[c].want_sep);
        CHECK(fabs(got / want - 1) < 0.015, "%s, rot %g,%g: saturated straight-in %.3f /h, "
              "closed form %.3f /h", cases[c].fleet, cases[c].rot_m, cases[c].rot_sd, got, want);
        printf("fleet %s, rot %g,%g: E[sep] %.2f s, saturated %.3f /h vs %.3f /h (%+.2f%%)\n",
               cases[c].fleet, cases[c].rot_m, cases[c].rot_sd, rwy_params_sep_mean(&p), got,
               want, 100 * (got / want - 1));
    }
}

static int by_time(const void *a, const void *b)
{
    double x = ((const rwy_aircraft *)a)->t_merge, y = ((const rwy_aircraft *)b)->t_merge;
    return (x > y) - (x < y);
}

/* Every landing, straight-in or merged, at least its pair's separation
 * behind the one before (max of the wake table's T_mu at vref and the
 * leader's occupancy), over long busy runs of both engines; and the two
 * engines draw for draw alike with a fleet (datalink). */
/* A six-class table of the RECAT kind (test_theory's too). */
#define SIX_WAKE "a=3,4,5,5,6,8;b=3,3,4,4,5,7;c=3,3,3,3,4,6;d=3,3,3,3,3,5;e=3,3,3,3,3,4;" \
                 "f=3,3,3,3,3,3"

static void fleet_separation(const char *wake, const char *fsi, const char *fdw)
{
    rwy_params p;
    rwy_params_default(&p);
    p.lambda_si = 40;
    p.lambda_dw = 40;
    p.horizon = 72000;
    p.pa = 0.8;
    char err[256];
    CHECK(rwy_param_key_set(&p, rwy_param_key_find("wake"), wake, err, sizeof err) == 0, "%s",
          err);
    CHECK(rwy_param_key_set(&p, rwy_param_key_find("fleet-si"), fsi, err, sizeof err) == 0,
          "%s", err);
    CHECK(rwy_param_key_set(&p, rwy_param_key_find("fleet-dw"), fdw, err, sizeof err) == 0,
          "%s", err);
    CHECK(rwy_params_check(&p, err, sizeof err, NULL) == 0, "%s", err);
    double want_dw[RWY_NCLASS];
    CHECK(rwy_params_shares(&p, true, want_dw) == 0, "downwind shares");
    p.rot.mean = 48;
    p.rot.sd = 11;
    double mu[RWY_NCLASS][RWY_NCLASS];
    rwy_params_mu(&p, mu);
    rwy_sched sep;
    rwy_sched_init(&sep, p.tsep);
    rwy_sched_set_mu(&sep, mu);
    for (int kind = 0; kind < 2; kind++) {
        rwy_engine *e = rwy_engine_new(&p, kind ? RWY_ENGINE_STEP : RWY_ENGINE_EVENT, 11, 0, err,
                                       sizeof err);
        CHECK(e != NULL, "engine: %s", err);
        if (!e)
            continue;
        rwy_engine_advance(e, p.horizon);
        size_t nsi = rwy_engine_count(e, RWY_SI), ndw = rwy_engine_count(e, RWY_DW), n = 0;
        rwy_aircraft *v = malloc((nsi + ndw) * sizeof *v);
        int classes[RWY_NCLASS] = { 0 };
        for (size_t i = 0; v && i < nsi; i++)
            v[n++] = *rwy_engine_aircraft(e, RWY_SI, i);
        for (size_t i = 0; v && i < ndw; i++) {
            const rwy_aircraft *a = rwy_engine_aircraft(e, RWY_DW, i);
            classes[a->cls]++;
            if (a->merged)
                v[n++] = *a;
        }
        qsort(v, n, sizeof *v, by_time);
        size_t close = 0, merged = 0;
        double worst = INFINITY;
        for (size_t i = 1; i < n; i++) {
            double need = rwy_sched_sep(&sep, (rwy_lander){ v[i - 1].cls, v[i - 1].rot },
                                        (rwy_lander){ v[i].cls, v[i].rot });
            double gap = v[i].t_merge - v[i - 1].t_merge;
            worst = fmin(worst, gap - need);
            close += gap < need - 1e-9;
            merged += v[i].stream == RWY_DW;
        }
        CHECK(close == 0 && merged > 100, "%s engine: %zu of %zu landings closer than their "
              "pair separation (least margin %.3f s), %zu merges", kind ? "step" : "event",
              close, n, worst, merged);
        bool own = true;
        for (int c = 0; c < RWY_NCLASS; c++)
            own = own && (classes[c] > 0) == (want_dw[c] > 0);
        CHECK(own, "%s: downwind classes drawn from its own fleet: %d %d %d %d %d %d", wake,
              classes[0], classes[1], classes[2], classes[3], classes[4], classes[5]);
        printf("fleet separation (%.20s...), %s engine: %zu landings, %zu merges, least margin "
               "%.3f s\n", wake, kind ? "step" : "event", n, merged, worst);
        free(v);
        rwy_engine_free(e);
    }
    rwy_sched_free(&sep);
    /* the engines alike, draw for draw */
    p.mode = RWY_MODE_DATALINK;
    p.horizon = 3600;
    int equal = 0;
    for (uint64_t rep = 0; rep < 20; rep++) {
        char what[64];
        snprintf(what, sizeof what, "fleet rep %llu", (unsigned long long)rep);
        equal += engines_alike(&p, 5, rep, what);
    }
    CHECK(equal == 20, "with a fleet, %d of 20 replications alike in both engines", equal);
}

static void test_fleet_separation(void)
{
    fleet_separation("paper", "small=0.2,large=0.5,b757=0.1,heavy=0.2", "large=0.7,heavy=0.3");
    fleet_separation(SIX_WAKE, "a=0.1,b=0.2,c=0.2,d=0.3,e=0.1,f=0.1", "b=0.5,f=0.5");
}

/* A wake table of the scenario's own that is the paper's, written out: the
 * same draws and numbers as the built-in one (classes by name, in order). */
static void test_wake_written_out(void)
{
    rwy_params a, b;
    rwy_params_default(&a);
    char err[256];
    CHECK(rwy_param_key_set(&a, rwy_param_key_find("fleet-si"), "large=0.6,heavy=0.4", err,
                            sizeof err) == 0, "%s", err);
    a.fleet_dw = a.fleet_si;
    a.rot.mean = 48;
    a.rot.sd = 11;
    b = a;
    /* set the table last: the fleet names it before it exists */
    CHECK(rwy_param_key_set(&b, rwy_param_key_find("wake"), "small=2.5,2.5,2.5,2.5;"
                            "large=4,2.5,2.5,2.5;b757=5,4,4,4;heavy=6,5,5,4;reference=large", err,
                            sizeof err) == 0, "%s", err);
    char text[RWY_KEY_TEXT];
    rwy_param_key_format(&b, rwy_param_key_find("wake"), text, sizeof text);
    CHECK(strcmp(text, "paper") == 0, "the paper's table written out reads back as '%s'", text);
    rwy_metrics ma[4], mb[4];
    CHECK(rwy_replicate(&a, RWY_ENGINE_EVENT, 9, 0, 4, 1, ma, err, sizeof err) == 0, "%s", err);
    CHECK(rwy_replicate(&b, RWY_ENGINE_EVENT, 9, 0, 4, 1, mb, err, sizeof err) == 0, "%s", err);
    bool same = true;
    for (int i = 0; i < 4; i++)
        same = same && ma[i].n_si == mb[i].n_si && ma[i].n_merged == mb[i].n_merged &&
               ma[i].sum_hold == mb[i].sum_hold;
    CHECK(same, "the paper's table written out: the same numbers");
    /* a fleet naming a class the table lacks is refused, naming both */
    CHECK(rwy_param_key_set(&b, rwy_param_key_find("wake"), SIX_WAKE, err, sizeof err) == 0,
          "%s", err);
    int bad[2];
    CHECK(rwy_params_check(&b, err, sizeof err, bad) != 0 && strstr(err, "'large'") &&
              strstr(err, "(a, b, c, d, e, f;"),
          "a fleet of classes the table lacks: '%s'", err);
    static const char *const refused[] = {
        "a=3,4;b=3", "a=3;a=3", "A!=3", "a=0", "a=51", "mrs=3", "reference=3",
        "a=3;reference=b", "a=3;reference=a;reference=a", "icao=3", "a=3,4;b=3,4;c", "none=3",
        "a=3;b=3,3", "a=3,3;b=3,x", "a=1,1,1,1,1,1,1;b=1;c=1;d=1;e=1;f=1;g=1",
    };
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++)
        CHECK(rwy_param_key_set(&b, rwy_param_key_find("wake"), refused[i], err,
                                sizeof err) != 0,
              "wake '%s' accepted", refused[i]);
}

/* ---- chunked advances ------------------------------------------------------- */

static void test_chunks(void)
{
    rwy_params p;
    rwy_params_default(&p);
    p.pa = 0.7;
    p.lambda_dw = 40;
    for (int open = 0; open < 2; open++) {
        rwy_params q = p;
        if (open)
            q.horizon = INFINITY;
        double end = open ? 7200 : p.horizon;
        for (int k = 0; k < 2; k++) {
            rwy_engine *a = rwy_engine_new(&q, kinds[k], 5, 3, NULL, 0);
            rwy_engine *b = rwy_engine_new(&q, kinds[k], 5, 3, NULL, 0);
            /* a lazy link draws where it is asked, and a chunk's end moves
             * where that is (same law, other draws): chunks leave the
             * realisation alone with the full history, as the live view's */
            rwy_engine_set_link_history(a, true);
            rwy_engine_set_link_history(b, true);
            rwy_engine_advance(a, end);
            /* uneven chunks, some shorter than dt */
            double t = 0;
            for (int i = 0; t < end; i++) {
                t = fmin(end, t + (i % 7 == 0 ? 0.03 : 0.7 + (i % 13)));
                rwy_engine_advance(b, t);
            }
            char what[64];
            snprintf(what, sizeof what, "chunks %s %s", open ? "open" : "finite",
                     rwy_engine_kind_name(kinds[k]));
            same_records(a, b, what);
            rwy_metrics ma, mb;
            rwy_engine_metrics(a, 0, end, &ma);
            rwy_engine_metrics(b, 0, end, &mb);
            CHECK(ma.n_merged == mb.n_merged && ma.n_merged > 0,
                  "%s: merged %llu vs %llu", what,
                  (unsigned long long)ma.n_merged, (unsigned long long)mb.n_merged);
            rwy_engine_free(a);
            rwy_engine_free(b);
        }
    }
    /* an open horizon runs past an hour and keeps merging */
    rwy_params q = p;
    q.horizon = INFINITY;
    rwy_engine *e = rwy_engine_new(&q, RWY_ENGINE_EVENT, 5, 0, NULL, 0);
    rwy_engine_advance(e, 10 * 3600.0);
    rwy_metrics m;
    rwy_engine_metrics(e, 9 * 3600.0, 10 * 3600.0, &m);
    CHECK(m.n_merged > 0 && m.n_si > 10, "open horizon: hour 10 has %llu merges",
          (unsigned long long)m.n_merged);
    CHECK(rwy_engine_advance(e, 5.0) == RWY_EINVAL, "advancing backwards accepted");
    rwy_engine_free(e);
}

/* ---- parameters changed mid-run ------------------------------------------- */

static void test_param_change(void)
{
    rwy_params p;
    rwy_params_default(&p);
    p.horizon = 7200;
    const double t0 = 3600;
    const int reps = 200;
    double n_after = 0, eta_sum = 0, up_sum = 0;
    long eta_n = 0, up_n = 0;
    int past_kept = 0, si_kept = 0;
    for (int r = 0; r < reps; r++) {
        rwy_engine *a = rwy_engine_new(&p, RWY_ENGINE_EVENT, 9, (uint64_t)r, NULL, 0);
        rwy_engine *b = rwy_engine_new(&p, RWY_ENGINE_EVENT, 9, (uint64_t)r, NULL, 0);
        /* b's link is looked at ahead of its evaluations, as the live view
         * does: both keep the full history, so they draw alike */
        rwy_engine_set_link_history(a, true);
        rwy_engine_set_link_history(b, true);
        rwy_engine_advance(a, p.horizon);
        rwy_engine_advance(b, t0);
        rwy_params q = p;
        q.lambda_dw = 120;   /* beta_DW 11.8 -> 38.3 /h */
        q.pa = 0.5;
        char err[200];
        CHECK(rwy_engine_set_params(b, &q, err, sizeof err) == RWY_OK, "%s", err);
        for (double t = t0 + 0.5; t < p.horizon; t += 9.7) {
            up_sum += rwy_engine_link_up(b, t);
            up_n++;
        }
        rwy_engine_advance(b, p.horizon);
        /* before t0: every entry and every clearance before t0 unchanged */
        bool kept = true;
        for (size_t i = 0; i < rwy_engine_count(b, RWY_DW); i++) {
            const rwy_aircraft *y = rwy_engine_aircraft(b, RWY_DW, i);
            if (y->t_entry > t0)
                break;
            const rwy_aircraft *x = rwy_engine_aircraft(a, RWY_DW, i);
            kept &= x->t_entry == y->t_entry;
            if (x->merged && x->t_clear <= t0)
                kept &= y->merged && y->t_turn == x->t_turn;
        }
        past_kept += kept;
        /* straight-in traffic has its own stream: untouched */
        bool si = rwy_engine_count(a, RWY_SI) == rwy_engine_count(b, RWY_SI);
        for (size_t i = 0; si && i < rwy_engine_count(a, RWY_SI); i++)
            si = rwy_engine_aircraft(a, RWY_SI, i)->t_entry ==
                 rwy_engine_aircraft(b, RWY_SI, i)->t_entry;
        si_kept += si;
        rwy_metrics m;
        rwy_engine_metrics(b, t0, p.horizon, &m);
        n_after += (double)m.n_downwind;
        rwy_engine_free(a);
        rwy_engine_free(b);

        /* Pilot delays drawn after a change follow it.  Sparse traffic, so
         * hardly a final check fails and the clearances that merged show
         * the law of eta unselected. */
        rwy_params s = p;
        s.lambda_si = 2;
        s.lambda_dw = 10;
        rwy_engine *c = rwy_engine_new(&s, RWY_ENGINE_EVENT, 10, (uint64_t)r, NULL, 0);
        rwy_engine_advance(c, t0);
        s.pilot_mean = 12;
        rwy_engine_set_params(c, &s, NULL, 0);
        rwy_engine_advance(c, s.horizon);
        for (size_t i = 0; i < rwy_engine_count(c, RWY_DW); i++) {
            const rwy_aircraft *y = rwy_engine_aircraft(c, RWY_DW, i);
            if (y->merged && y->t_clear > t0) {
                eta_sum += y->t_turn - y->t_clear - s.latency;
                eta_n++;
            }
        }
        rwy_engine_free(c);
    }
    CHECK(past_kept == reps, "a change rewrote the past in %d of %d runs",
          reps - past_kept, reps);
    CHECK(si_kept == reps, "a downwind change moved straight-in slots (%d of %d)",
          reps - si_kept, reps);
    /* Entries after t0 follow the new rate: renewal count over 3600 s with
     * beta = 38.3 /h, about one arrival lost at the change. */
    double beta = rwy_beta_from_lambda(120, p.tsep);
    double mean_after = n_after / reps;
    CHECK(fabs(mean_after - beta) < 1.5, "entries after the change: %.2f per hour, "
          "new beta %.2f", mean_after, beta);
    /* pilot delays after t0: Gamma(mean 12, shape 4), sd 6 */
    double eta_mean = eta_sum / (double)eta_n;
    CHECK(fabs(eta_mean - 12) < 5 * 6 / sqrt((double)eta_n),
          "pilot delay after the change %.3f (n %ld), want 12", eta_mean, eta_n);
    /* up fraction of P_A 0.5 at instants 9.7 s apart: close to binomial */
    double up = up_sum / (double)up_n;
    printf("after a change at %g s: downwind %.2f per hour (beta %.2f), pilot "
           "delay %.3f s (n %ld, want 12), link up %.4f (want 0.5)\n", t0,
           mean_after, beta, eta_mean, eta_n, up);
    CHECK(fabs(up - 0.5) < 5 * sqrt(0.25 / (double)up_n),
          "link up fraction after the change %.4f (n %ld)", up, up_n);

    /* straight-in rate change: the visible part of final stays */
    rwy_engine *a = rwy_engine_new(&p, RWY_ENGINE_EVENT, 4, 0, NULL, 0);
    rwy_engine *b = rwy_engine_new(&p, RWY_ENGINE_EVENT, 4, 0, NULL, 0);
    rwy_engine_advance(a, p.horizon);
    rwy_engine_advance(b, t0);
    rwy_params q = p;
    q.lambda_si = 600;
    rwy_engine_set_params(b, &q, NULL, 0);
    rwy_engine_advance(b, p.horizon);
    double vis = p.tbase + 2 * p.tsep;
    bool kept = true;
    size_t i = 0;
    for (; i < rwy_engine_count(a, RWY_SI); i++) {
        const rwy_aircraft *x = rwy_engine_aircraft(a, RWY_SI, i);
        if (x->t_entry > t0 + vis)
            break;
        kept &= x->t_entry == rwy_engine_aircraft(b, RWY_SI, i)->t_entry;
    }
    CHECK(kept, "straight-in slots within T_base + 2 T_sep of the change moved");
    rwy_metrics ma, mb;
    rwy_engine_metrics(a, t0 + vis, p.horizon, &ma);
    rwy_engine_metrics(b, t0 + vis, p.horizon, &mb);
    CHECK(mb.n_si > ma.n_si + 10, "straight-in rate change had no effect (%llu vs %llu)",
          (unsigned long long)mb.n_si, (unsigned long long)ma.n_si);
    /* structural parameters are refused */
    q.tsep = 70;
    char err[200] = "";
    CHECK(rwy_engine_set_params(b, &q, err, sizeof err) == RWY_EINVAL &&
              strstr(err, "tsep"), "changing tsep mid-run: '%s'", err);
    q = p;
    q.pa = 2;
    CHECK(rwy_engine_set_params(b, &q, err, sizeof err) == RWY_EINVAL,
          "P_A 2 accepted mid-run");
    rwy_engine_free(a);
    rwy_engine_free(b);
}

/* ---- reproducibility ----------------------------------------------------------- */

static void test_reproducible(void)
{
    rwy_params p;
    rwy_params_default(&p);
    p.pa = 0.6;
    rwy_engine *a = rwy_engine_new(&p, RWY_ENGINE_EVENT, 123, 7, NULL, 0);
    rwy_engine *b = rwy_engine_new(&p, RWY_ENGINE_EVENT, 99, 0, NULL, 0);
    rwy_engine_advance(a, p.horizon);
    rwy_engine_advance(b, 1000);
    rwy_engine_reset(b, 123, 7);  /* reuse after another run */
    rwy_engine_advance(b, p.horizon);
    CHECK(same_records(a, b, "reset"), "reset does not reproduce the run");
    rwy_engine_free(a);
    rwy_engine_free(b);

    /* threads: replication r is the same whoever runs it */
    enum { R = 64 };
    rwy_metrics m1[R], m2[R], m3[R - 10];
    CHECK(rwy_replicate(&p, RWY_ENGINE_EVENT, 8, 0, R, 1, m1, NULL, 0) == 0, "1 thread");
    CHECK(rwy_replicate(&p, RWY_ENGINE_EVENT, 8, 0, R, 3, m2, NULL, 0) == 0, "3 threads");
    CHECK(rwy_replicate(&p, RWY_ENGINE_EVENT, 8, 10, R - 10, 2, m3, NULL, 0) == 0,
          "offset");
    CHECK(memcmp(m1, m2, sizeof m1) == 0, "results depend on the thread count");
    CHECK(memcmp(m1 + 10, m3, sizeof m3) == 0, "replication 10 depends on its neighbours");
    rwy_metrics m4[R];
    rwy_replicate(&p, RWY_ENGINE_EVENT, 9, 0, R, 2, m4, NULL, 0);
    CHECK(memcmp(m1, m4, sizeof m1) != 0, "the seed does not matter");
}

/* The codes of error.h: distinct, named, and the user's mistakes apart. */
static void test_error_codes(void)
{
    const int codes[] = { RWY_ENOMEM, RWY_EINVAL, RWY_ESCRIPT, RWY_EGSL,
                          RWY_EINPUT, RWY_EIO,    RWY_ESTOP,   RWY_EFAIL };
    size_t n = sizeof codes / sizeof codes[0];
    bool ok = true;
    for (size_t i = 0; i < n; i++) {
        ok &= codes[i] < 0 && strcmp(rwy_strerror(codes[i]), "unknown error") != 0;
        for (size_t j = 0; j < i; j++)
            ok &= codes[i] != codes[j] &&
                  strcmp(rwy_strerror(codes[i]), rwy_strerror(codes[j])) != 0;
        ok &= rwy_error_is_input(codes[i]) ==
              (codes[i] == RWY_EINVAL || codes[i] == RWY_EINPUT);
    }
    CHECK(ok && RWY_OK == 0 && !rwy_error_is_input(RWY_OK), "error codes");
    char err[16] = "";
    CHECK(rwy_fail(err, sizeof err, RWY_EINPUT, "%s:%d", "file.csv", 12) == RWY_EINPUT &&
              strcmp(err, "file.csv:12") == 0 && rwy_fail(NULL, 0, RWY_EIO, "x") == RWY_EIO,
          "rwy_fail: '%s'", err);
}

/* ---- the timeline's windows ------------------------------------------------ */

/* Windows of a run partition (0, T]: their counts add up to the run's
 * metrics, and hand-placed aircraft fall in the window of each event. */
static void test_windows(void)
{
    rwy_params p;
    rwy_params_default(&p);
    p.horizon = 7200;
    p.lambda_dw = 30;
    char err[256];
    rwy_engine *e = rwy_engine_new(&p, RWY_ENGINE_EVENT, 7, 0, err, sizeof err);
    CHECK(e != NULL, "engine: %s", err);
    if (!e)
        return;
    rwy_engine_advance(e, p.horizon);
    size_t nsi = rwy_engine_count(e, RWY_SI), ndw = rwy_engine_count(e, RWY_DW);
    rwy_aircraft *v = malloc((nsi + ndw) * sizeof *v);
    for (size_t i = 0; v && i < nsi; i++)
        v[i] = *rwy_engine_aircraft(e, RWY_SI, i);
    for (size_t i = 0; v && i < ndw; i++)
        v[nsi + i] = *rwy_engine_aircraft(e, RWY_DW, i);
    rwy_metrics all, *w = NULL;
    rwy_engine_metrics(e, 0, p.horizon, &all);
    size_t nw = 0;
    /* 7 windows of 1000 s and a last one of 200 s */
    CHECK(v && rwy_trace_windows(v, nsi + ndw, p.horizon, 1000, &w, &nw) == 0 && nw == 8,
          "windows: %zu, want 8", nw);
    uint64_t si = 0, dw = 0, merged = 0, imm = 0;
    double hold = 0;
    for (size_t k = 0; k < nw; k++) {
        si += w[k].n_si;
        dw += w[k].n_downwind;
        merged += w[k].n_merged;
        imm += w[k].n_immediate;
        hold += w[k].sum_hold;
    }
    CHECK(nw == 8 && w[7].t_from == 7000 && w[7].t_to == 7200 &&
              w[7].throughput == (double)(w[7].n_si + w[7].n_merged) * 18,
          "the last window is (7000, 7200], its rate per hour of 200 s");
    CHECK(si == all.n_si && dw == all.n_downwind && merged == all.n_merged &&
              imm == all.n_immediate && fabs(hold - all.sum_hold) < 1e-6 * (1 + all.sum_hold),
          "windows add up to the run: si %llu/%llu dw %llu/%llu merged %llu/%llu",
          (unsigned long long)si, (unsigned long long)all.n_si, (unsigned long long)dw,
          (unsigned long long)all.n_downwind, (unsigned long long)merged,
          (unsigned long long)all.n_merged);
    free(w);
    free(v);
    rwy_engine_free(e);

    /* by hand: a slot on a window's edge belongs to the window it closes;
     * a downwind aircraft entering in one window and merging in the next
     * counts in each for its own event */
    rwy_aircraft h[3] = {
        { .stream = RWY_SI, .t_entry = 600, .t_merge = 600, .merged = true },
        { .stream = RWY_DW, .t_entry = 500, .t_turn = 650, .t_merge = 710, .t_hold = 150,
          .merged = true },
        { .stream = RWY_DW, .t_entry = 1150, .t_merge = NAN, .t_hold = NAN },
    };
    CHECK(rwy_trace_windows(h, 3, 1200, 600, &w, &nw) == 0 && nw == 2, "two windows");
    CHECK(nw == 2 && w[0].n_si == 1 && w[0].n_downwind == 1 && w[0].n_merged == 0 &&
              w[1].n_si == 0 && w[1].n_downwind == 1 && w[1].n_merged == 1 &&
              w[1].sum_hold == 150 && w[1].mean_hold == 150 && w[0].throughput == 6,
          "hand-placed events in their windows");
    free(w);
    CHECK(rwy_trace_windows(h, 3, 1200, 0, &w, &nw) == RWY_EINVAL, "a zero window refused");
    CHECK(rwy_trace_windows(h, 3, 1e9, 1, &w, &nw) == RWY_EINVAL, "1e9 windows refused");
}

int main(void)
{
    rwy_lib_init();
    test_windows();
    test_clearance();
    test_fleet_closed_form();
    test_fleet_separation();
    test_wake_written_out();
    test_error_codes();
    test_hand_worked();
    test_draw_for_draw();
    test_chunks();
    test_param_change();
    test_reproducible();
    return tl_done();
}
