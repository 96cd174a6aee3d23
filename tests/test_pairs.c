/* test_pairs.c: the pair rule (src/pairs.h) against hand-worked numbers and
 * the simulation against its closed forms.
 *
 * 1. Blumstein's worked example (the textbook arrival-capacity model):
 *    classes S/L/H in shares 50/30/20 %, approach speeds 100/140/150 kt, a
 *    common path of 7 nm, minima S: 2.5 2.5 2.5; L: 4 2.5 2.5; H: 6 5 4 nm
 *    (leaders as rows), occupancies 42/48/55 s.  The pair times are 90,
 *    64.29, 60; 216, 64.29, 60; 300, 140.57, 96 s and E[T] = 122.20 s
 *    (to 0.01 s); a saturated straight-in stream lands within 0.5% of
 *    3600 / (E[T] + 1/Lambda_SI) (40 replications of 100 h, seed 26: the
 *    standard error is about 0.2%).  With the small class's occupancy at
 *    65 s the pairs led by a small aircraft are 90, 65, 65 s, E[T] = 122.81.
 * 2. Headwind: heavy behind heavy, 4 nm at 160 kt, is 90 s in still air
 *    and 4 / (160 - 35) h = 115.2 s in a 35 kt headwind under distance
 *    separation, 90 s under time separation; the saturated throughput
 *    within 0.5% of its closed form in both.
 * 3. A downwind aircraft slower than the reference merges behind a faster
 *    leader by hand: the opening term and its slot's offset.
 * 4. The presets, the minimum radar separation and the reference class;
 *    a fleet on one stream leaves the other its reference class, draw for
 *    draw the numbers of naming it.
 * 5. The effective rates with a fleet and occupancy are the saturated
 *    straight-in rate.
 * 6. The headline holding under a warmup counts the downwind aircraft
 *    entering after it (hand-worked schedule), with and without a drain.
 * 7. Streams and classes add up to the totals.
 * 8. With the new keys at their defaults the pairs are the previous
 *    build's expressions to the last bit.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/engine.h"
#include "../src/pairs.h"
#include "../src/params.h"
#include "../src/replicate.h"
#include "../src/rng.h"
#include "../src/theory.h"
#include "testlib.h"

#define BLUMSTEIN_WAKE "S=2.5,2.5,2.5;L=4,2.5,2.5;H=6,5,4"

static void set(rwy_params *p, const char *key, const char *text)
{
    char err[300];
    CHECK(rwy_param_key_set(p, rwy_param_key_find(key), text, err, sizeof err) == 0,
          "%s = %s: %s", key, text, err);
}

static rwy_params blumstein(const char *rot)
{
    rwy_params p;
    rwy_params_default(&p);
    rwy_params_make_ideal(&p);
    set(&p, "wake", BLUMSTEIN_WAKE);
    set(&p, "fleet-si", "S=0.5,L=0.3,H=0.2");
    set(&p, "fleet-dw", "S=0.5,L=0.3,H=0.2");
    set(&p, "vapp", "S=100,L=140,H=150");
    set(&p, "approach-path", "7");
    set(&p, "rot", rot);
    return p;
}

/* The saturated straight-in rate of p over reps replications of `hours`
 * against 3600 / (E + 1/Lambda_SI) within 0.5%. */
static void saturated(const char *name, rwy_params p, double e_want)
{
    p.lambda_si = 1e6;
    p.lambda_dw = 1e-6;   /* no downwind aircraft in practice */
    p.horizon = 100 * 3600.0;
    enum { REPS = 40 };
    rwy_metrics *m = calloc(REPS, sizeof *m);
    char err[300];
    CHECK(m && rwy_replicate(&p, RWY_ENGINE_EVENT, 26, 0, REPS, 2, m, err, sizeof err) == 0,
          "%s: %s", name, err);
    rwy_batch b;
    CHECK(m && rwy_batch_summarise(m, REPS, &b) == 0, "%s: summary", name);
    double want = 3600.0 / (e_want + 3600.0 / p.lambda_si);
    printf("%s: saturated straight-in %.3f +- %.3f /h, closed form %.3f (%+.2f%%)\n", name,
           b.throughput.mean, b.throughput.ci95, want, 100 * (b.throughput.mean / want - 1));
    CHECK(fabs(b.throughput.mean / want - 1) < 0.005, "%s: %.3f /h against %.3f", name,
          b.throughput.mean, want);
    CHECK(fabs(rwy_theory_si_saturated(&p) / want - 1) < 1e-12, "%s: theory's %.6f", name,
          rwy_theory_si_saturated(&p));
    free(m);
}

static void test_blumstein(void)
{
    static const double want[3][3] = { { 90, 64.29, 60 }, { 216, 64.29, 60 },
                                       { 300, 140.57, 96 } };
    rwy_params p = blumstein("S=42,L=48,H=55");
    CHECK(rwy_params_check(&p, NULL, 0, NULL) == 0, "the example is valid");
    rwy_pairs q;
    CHECK(rwy_pairs_init(&q, &p) == 0 && q.n == 3, "its pairs");
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            CHECK(fabs(q.mu[i][j] - want[i][j]) < 0.01, "pair %d -> %d: %.4f s, want %.2f", i,
                  j, q.mu[i][j], want[i][j]);
    double e = rwy_params_sep_mean(&p);
    CHECK(fabs(e - 122.20) < 0.01, "E[T] %.4f s, want 122.20", e);
    CHECK(rwy_params_sep_mean_stream(&p, true) == e, "the downwind stream's is the same");
    saturated("Blumstein", p, e);

    /* the small class's occupancy binds behind a small leader */
    p = blumstein("S=65,L=48,H=55");
    rwy_pairs_init(&q, &p);
    static const double small_row[3] = { 90, 65, 65 };
    for (int j = 0; j < 3; j++)
        CHECK(fabs(rwy_pairs_mean_max(q.mu[0][j], q.rot_mean[0], q.rot_sd[0]) - small_row[j]) <
                  0.01,
              "behind a small leader, to %d: %.4f", j,
              rwy_pairs_mean_max(q.mu[0][j], q.rot_mean[0], q.rot_sd[0]));
    e = rwy_params_sep_mean(&p);
    CHECK(fabs(e - 122.81) < 0.01, "E[T] with S ROT 65 s: %.4f s, want 122.81", e);
    saturated("Blumstein, S ROT 65 s", p, e);
}

static void test_headwind(void)
{
    rwy_params p;
    rwy_params_default(&p);
    rwy_params_make_ideal(&p);
    set(&p, "fleet-si", "heavy=1");
    set(&p, "fleet-dw", "heavy=1");
    set(&p, "vapp", "heavy=160");
    CHECK(fabs(rwy_params_sep_mean(&p) - 90) < 1e-9, "H-H 4 nm at 160 kt: %.6f s",
          rwy_params_sep_mean(&p));
    set(&p, "headwind", "35");
    double d = rwy_params_sep_mean(&p);
    CHECK(fabs(d - 115.2) < 1e-9, "in a 35 kt headwind, distance: %.6f s, want 115.2", d);
    saturated("H-H, 35 kt headwind, distance", p, d);
    set(&p, "separation", "time");
    double t = rwy_params_sep_mean(&p);
    CHECK(fabs(t - 90) < 1e-9, "time-based: %.6f s, want 90", t);
    saturated("H-H, 35 kt headwind, time", p, t);
    /* the radar minimum stays a distance: at 4 nm MRS it binds, 4 nm at 125 kt */
    set(&p, "mrs", "4");
    CHECK(fabs(rwy_params_sep_mean(&p) - 115.2) < 1e-9, "time-based with MRS 4 nm: %.6f s",
          rwy_params_sep_mean(&p));

    /* without a fleet T_sep is 2.5 nm at vref: stretched by vref / (vref - w) */
    rwy_params_default(&p);
    p.headwind = 25;
    CHECK(fabs(rwy_params_tsep_eff(&p) - 64 * 140.0 / 115) < 1e-12, "T_sep in 25 kt: %.6f",
          rwy_params_tsep_eff(&p));
    p.separation = RWY_SEP_TIME;
    CHECK(fabs(rwy_params_tsep_eff(&p) - 64 * 140.0 / 115) < 1e-12,
          "time-based: T_sep, 2.49 nm at 140 kt, is within the 2.5 nm radar minimum, which "
          "stays a distance: as under distance separation, %.6f", rwy_params_tsep_eff(&p));
    p.headwind = 1e-6;
    CHECK(fabs(rwy_params_tsep_eff(&p) - 64) < 1e-6, "and continuous at no wind: %.9f",
          rwy_params_tsep_eff(&p));
    p.headwind = 25;
    p.tsep = 90;   /* 3.5 nm: its time, down to the 2.5 nm MRS at 115 kt (78.26 s) */
    CHECK(rwy_params_tsep_eff(&p) == 90, "a T_sep beyond the MRS keeps its time: %.6f",
          rwy_params_tsep_eff(&p));
    p.mrs = 3.2;   /* 3.2 nm at 115 kt */
    CHECK(fabs(rwy_params_tsep_eff(&p) - 3.2 / 115 * 3600) < 1e-9,
          "and the MRS at ground speed where it binds: %.6f", rwy_params_tsep_eff(&p));
    p.tsep = 64;
    p.mrs = 2.5;
    p.headwind = -10;
    CHECK(rwy_params_tsep_eff(&p) == 64, "and in a tailwind T_sep keeps its time");
    /* a headwind leaving a class under 10 kt over the ground is refused;
     * the ranges are admitted: 60 kt aircraft, 60 kt of wind */
    rwy_params_default(&p);
    set(&p, "fleet-si", "small=0.5,large=0.5");
    set(&p, "vapp", "small=60");
    p.headwind = 50.5;
    char err[300];
    CHECK(rwy_params_check(&p, err, sizeof err, NULL) != 0 && strstr(err, "headwind") &&
              strstr(err, "small"),
          "a headwind leaving small 9.5 kt: '%s'", err);
    p.headwind = 50;
    CHECK(rwy_params_check(&p, err, sizeof err, NULL) == 0, "50 kt, small at 10: %s", err);
    set(&p, "vapp", "small=250,large=90,b757=90,heavy=90");
    p.headwind = 60;
    CHECK(rwy_params_check(&p, err, sizeof err, NULL) == 0, "60 kt of wind, 90 to 250 kt: %s",
          err);
}

/* A downwind aircraft of class S (100 kt, the table's reference, so the
 * stream without a fleet) behind an L leader (140 kt, vref) over 7 nm,
 * every minimum 2.5 nm; ideal, dt 1 s, T_base 60 s.
 *   mu(L, S) = 2.5 / 100 h + 7 (1/100 - 1/140) h = 90 + 72 = 162 s (opening)
 *   mu(S, L) = 2.5 / 140 h = 64.29 s (closing)
 *   the slot of an S merging at m: m + 7 (1/100 - 1/140) h = m + 72 s.
 * SI slots {100, 400} (class L); DW enters at 50: its proposal t + 60 + 72
 * must reach 100 + 162 = 262 and stay below 400 - 64.29: t = 130, slot
 * 262, hold 80.  (Without the opening term it turns at 50; without the
 * offset at 202.) */
static void test_slower_downwind(void)
{
    rwy_params p = tl_hand_params();
    set(&p, "wake", "L=2.5,2.5;S=2.5,2.5;reference=S");
    set(&p, "fleet-si", "L=1");
    set(&p, "vapp", "S=100");
    set(&p, "approach-path", "7");
    static const double si[] = { 100, 400 }, dw[] = { 50 };
    rwy_script sc = { .si = si, .n_si = 2, .dw = dw, .n_dw = 1 };
    static const rwy_engine_kind kinds[] = { RWY_ENGINE_STEP, RWY_ENGINE_EVENT };
    for (int k = 0; k < 2; k++) {
        char err[300];
        rwy_engine *e = rwy_engine_new_script(&p, kinds[k], &sc, err, sizeof err);
        CHECK(e != NULL, "engine: %s", err);
        if (!e)
            continue;
        CHECK(rwy_engine_advance(e, p.horizon) == 0, "advance");
        const rwy_aircraft *a = rwy_engine_aircraft(e, RWY_DW, 0);
        CHECK(a && a->merged && a->cls == 1 && a->t_turn == 130 && fabs(a->t_merge - 262) < 1e-9 &&
                  a->t_hold == 80 && !a->immediate,
              "%s: class %d turn %g slot %.6f hold %g; want S, 130, 262, 80",
              rwy_engine_kind_name(kinds[k]), a ? a->cls : -1, a ? a->t_turn : NAN,
              a ? a->t_merge : NAN, a ? a->t_hold : NAN);
        rwy_engine_free(e);
    }
}

static void test_presets(void)
{
    rwy_params p;
    rwy_params_default(&p);
    char text[RWY_KEY_TEXT], err[300];
    set(&p, "wake", "icao");
    CHECK(p.wake.n == 4 && strcmp(p.wake.names[p.wake.ref], "M") == 0, "icao: reference M");
    rwy_param_key_format(&p, rwy_param_key_find("wake"), text, sizeof text);
    CHECK(strcmp(text, "icao") == 0, "icao formats as '%s'", text);
    set(&p, "fleet-si", "J=0.1,H=0.3,M=0.5,L=0.1");
    rwy_pairs q;
    CHECK(rwy_params_check(&p, err, sizeof err, NULL) == 0 && rwy_pairs_init(&q, &p) == 0,
          "icao with a straight-in fleet alone: %s", err);
    double nm = 3600.0 / 140;
    CHECK(fabs(q.mu[0][3] - 8 * nm) < 1e-9 && fabs(q.mu[1][2] - 5 * nm) < 1e-9 &&
              fabs(q.mu[2][2] - 2.5 * nm) < 1e-9 && fabs(q.mu[3][0] - 2.5 * nm) < 1e-9,
          "icao: L behind J 8 nm, M behind H 5, M behind M and J behind L the MRS 2.5");
    CHECK(q.share[1][2] == 1 && !q.drawn[1], "the downwind stream is all M");
    p.mrs = 3;
    rwy_pairs_init(&q, &p);
    CHECK(fabs(q.mu[2][2] - 3 * nm) < 1e-9 && fabs(q.mu[1][1] - 4 * nm) < 1e-9,
          "mrs 3: M behind M 3 nm, H behind H still 4");
    set(&p, "wake", "recat-eu");
    set(&p, "fleet-si", "A=0.1,B=0.2,C=0.2,D=0.4,E=0.05,F=0.05");
    rwy_pairs_init(&q, &p);
    CHECK(strcmp(p.wake.names[p.wake.ref], "D") == 0 && fabs(q.mu[0][5] - 8 * nm) < 1e-9 &&
              fabs(q.mu[1][4] - 5 * nm) < 1e-9 && fabs(q.mu[2][3] - 3 * nm) < 1e-9 &&
              fabs(q.mu[3][3] - 3 * nm) < 1e-9 && fabs(q.mu[5][5] - 3 * nm) < 1e-9 &&
              fabs(q.mu[3][0] - 3 * nm) < 1e-9,
          "recat-eu: F behind A 8, E behind B 5, D behind C 3, D-D the MRS (3 here), F-F 3");
    /* a table of one's own: mrs cells and a reference row read back */
    set(&p, "wake", "a=3,mrs;b=mrs,4;reference=b");
    rwy_param_key_format(&p, rwy_param_key_find("wake"), text, sizeof text);
    CHECK(strcmp(text, "a=3,mrs;b=mrs,4;reference=b") == 0 && p.wake.ref == 1 &&
              p.wake.nm[0][1] == 0,
          "a table's own: '%s'", text);
    /* without a reference a fleet on one stream is refused, asking for both */
    set(&p, "wake", "a=3,3;b=3,4");
    set(&p, "fleet-si", "a=1");
    CHECK(rwy_params_check(&p, err, sizeof err, NULL) != 0 && strstr(err, "reference") &&
              strstr(err, "--fleet-dw"),
          "no reference: '%s'", err);
    set(&p, "fleet-dw", "b=1");
    CHECK(rwy_params_check(&p, err, sizeof err, NULL) == 0, "both fleets: %s", err);
}

/* One stream's fleet leaves the other the reference class: the same
 * numbers as naming it, replication for replication (its classes come
 * from a stream of their own). */
static void test_reference_stream(void)
{
    rwy_params a, b;
    rwy_params_default(&a);
    set(&a, "fleet-dw", "large=0.6,heavy=0.4");
    b = a;
    set(&b, "fleet-si", "large=1");
    enum { REPS = 50 };
    rwy_metrics ma[REPS], mb[REPS];
    char err[300];
    CHECK(rwy_replicate(&a, RWY_ENGINE_EVENT, 5, 0, REPS, 1, ma, err, sizeof err) == 0, "%s",
          err);
    CHECK(rwy_replicate(&b, RWY_ENGINE_EVENT, 5, 0, REPS, 1, mb, err, sizeof err) == 0, "%s",
          err);
    bool same = true;
    for (int i = 0; i < REPS; i++)
        same = same && ma[i].n_si == mb[i].n_si && ma[i].n_merged == mb[i].n_merged &&
               ma[i].sum_hold == mb[i].sum_hold && ma[i].c_si[1] == ma[i].n_si;
    CHECK(same, "a downwind fleet alone: the straight-in stream is all large, as named");
    CHECK(rwy_theory_beta_max_params(&a) == rwy_theory_beta_max_params(&b),
          "and beta_max the same: %.6f, %.6f", rwy_theory_beta_max_params(&a),
          rwy_theory_beta_max_params(&b));
}

static void test_rates(void)
{
    rwy_params p;
    rwy_params_default(&p);
    set(&p, "fleet-si", "large=0.7,heavy=0.3");
    set(&p, "fleet-dw", "large=0.7,heavy=0.3");
    set(&p, "rot", "48,11");
    double beta = rwy_params_beta(&p, false, p.lambda_si);
    CHECK(fabs(beta - rwy_theory_si_saturated(&p)) < 1e-12 && fabs(beta - 25.44) < 0.005,
          "beta_SI with the pairs %.4f /h, the saturated rate %.4f (the paper's T_sep: 29.03)",
          beta, rwy_theory_si_saturated(&p));
    double l = rwy_params_lambda(&p, false, beta);
    CHECK(fabs(l / p.lambda_si - 1) < 1e-12, "and back: Lambda %.12g", l);
    CHECK(isnan(rwy_params_lambda(&p, false, 3600.0 / rwy_params_sep_mean(&p))),
          "no Lambda at the ceiling");
    rwy_params_default(&p);
    CHECK(rwy_params_beta(&p, false, 60) == rwy_beta_from_lambda(60, 64) &&
              rwy_params_lambda(&p, true, 20) == rwy_lambda_from_beta(20, 64),
          "the paper's model: beta as before, to the bit");
}

/* The headline holding under --warmup W = 100, horizon 1000, ideal, dt 1:
 * SI {120, 1020}; DW {50, 150, 990}.
 *   DW 50 (before W): 110 is short of 120 + 64 = 184; turns 124, merges
 *     184 (after W), hold 74.
 *   DW 150: 210 short of 248; turns 188, merges 248, hold 38.
 *   DW 990: 1050 short of 1020 + 64 = 1084; turns at 1024, after the
 *     horizon: still holding at T (with --drain it merges, hold 34).
 * Entering after W: DW 150 and DW 990.  Headline: 38 s (the merges after W
 * would give (74 + 38) / 2 = 56); drained: (38 + 34) / 2 = 36. */
static void test_warmup(void)
{
    rwy_params p = tl_hand_params();
    p.horizon = 1000;
    p.warmup = 100;
    static const double si[] = { 120, 1020 }, dw[] = { 50, 150, 990 };
    rwy_script sc = { .si = si, .n_si = 2, .dw = dw, .n_dw = 3 };
    for (int drain = 0; drain < 2; drain++) {
        p.drain = drain;
        char err[300];
        rwy_engine *e = rwy_engine_new_script(&p, RWY_ENGINE_EVENT, &sc, err, sizeof err);
        CHECK(e != NULL, "%s", err);
        if (!e)
            continue;
        rwy_metrics m;
        CHECK(rwy_replication_run(e, &p, &m) == 0, "run");
        double want = drain ? 36 : 38;
        CHECK(m.mean_hold == want && m.n_merged == 2 && m.n_downwind == 2 &&
                  m.n_immediate == 0 && m.c_hn[0] == (drain ? 2u : 1u),
              "%s: headline holding %g (want %g), merges %llu, entries %llu",
              drain ? "drained" : "warmup", m.mean_hold, want, (unsigned long long)m.n_merged,
              (unsigned long long)m.n_downwind);
        rwy_engine_free(e);
    }
}

static void test_add_up(void)
{
    rwy_params p;
    rwy_params_default(&p);
    set(&p, "fleet-si", "small=0.2,large=0.5,heavy=0.3");
    set(&p, "fleet-dw", "large=0.6,b757=0.4");
    set(&p, "rot", "heavy=55:8,large=48:11");
    p.pa = 0.8;
    enum { REPS = 60 };
    rwy_metrics m[REPS];
    char err[300];
    CHECK(rwy_replicate(&p, RWY_ENGINE_EVENT, 3, 0, REPS, 2, m, err, sizeof err) == 0, "%s",
          err);
    bool counts = true;
    for (int i = 0; i < REPS; i++) {
        uint64_t si = 0, merged = 0, dw = 0, imm = 0;
        double hold = 0;
        for (int c = 0; c < RWY_NCLASS; c++) {
            si += m[i].c_si[c];
            merged += m[i].c_merged[c];
            dw += m[i].c_dw[c];
            imm += m[i].c_imm[c];
            hold += m[i].c_sum[c];
        }
        counts = counts && si == m[i].n_si && merged == m[i].n_merged && dw == m[i].n_downwind &&
                 imm == m[i].n_immediate && fabs(hold - m[i].sum_hold) < 1e-9 * (1 + hold) &&
                 m[i].c_si[0] + m[i].c_si[1] + m[i].c_si[3] == m[i].n_si && m[i].c_dw[0] == 0;
    }
    CHECK(counts, "each replication's classes add up to its counts, in the fleets' classes");
    rwy_batch b;
    CHECK(rwy_batch_summarise(m, REPS, &b) == 0, "summary");
    double thr = 0, streams = b.s_thr[0].mean + b.s_thr[1].mean;
    for (int c = 0; c < RWY_NCLASS; c++)
        thr += isnan(b.c_thr[c].mean) ? 0 : b.c_thr[c].mean;
    CHECK(fabs(thr - b.throughput.mean) < 1e-9 * b.throughput.mean &&
              fabs(streams - b.throughput.mean) < 1e-9 * b.throughput.mean,
          "throughput by class %.12g and by stream %.12g add up to %.12g", thr, streams,
          b.throughput.mean);
    CHECK(b.s_delay[0].mean == 0 && fabs(b.s_delay[1].mean - b.hold.mean) < 1e-9 * b.hold.mean,
          "delay per landing: straight-in 0, downwind its mean holding");
    /* the downwind classes' holding, weighted by their merges, is the total's per replication */
    bool weighted = true;
    for (int i = 0; i < REPS; i++) {
        double s = 0;
        uint64_t n = 0;
        for (int c = 0; c < RWY_NCLASS; c++) {
            s += m[i].c_hs[c];
            n += m[i].c_hn[c];
        }
        weighted = weighted && n == m[i].n_merged && (n == 0 || fabs(s / (double)n - m[i].mean_hold) < 1e-9 * (1 + s));
    }
    CHECK(weighted, "the classes' holding populations make the headline's");
}

/* New keys at their defaults: the previous build's expressions, to the bit. */
static void test_defaults(void)
{
    rwy_params p;
    rwy_params_default(&p);
    rwy_pairs q;
    CHECK(rwy_pairs_init(&q, &p) == 0 && q.n == 1 && q.mu[0][0] == p.tsep && q.off[0] == 0 &&
              rwy_params_sep_mean(&p) == p.tsep,
          "no fleet: one class at T_sep");
    set(&p, "fleet-si", "small=0.2,large=0.3,b757=0.1,heavy=0.4");
    set(&p, "fleet-dw", "small=0.2,large=0.3,b757=0.1,heavy=0.4");
    rwy_pairs_init(&q, &p);
    bool same = true;
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++)
            same = same && q.mu[a][b] == rwy_wake_paper.nm[a][b] / p.vref * 3600.0;
    for (int c = 0; c < 4; c++)
        same = same && q.off[c] == 0;
    CHECK(same, "a fleet: the table's nm / vref x 3600, no offsets");
    rwy_params_default(&p);
    for (size_t k = 0; k < rwy_n_param_keys; k++)
        CHECK(!rwy_param_keys[k].extension || !rwy_param_key_listed(&p, (int)k),
              "extension key %s unlisted at its default", rwy_param_keys[k].name);
}

int main(void)
{
    rwy_lib_init();
    test_defaults();
    test_presets();
    test_rates();
    test_slower_downwind();
    test_warmup();
    test_reference_stream();
    test_add_up();
    test_headwind();
    test_blumstein();
    return tl_done();
}
