/* test_theory.c: the simulation against the appendix's closed forms.
 *
 * All runs use the ideal setting (P_A 1, no latency, no pilot delay, no
 * message time) and the event engine (equal in law to the oracle, see
 * test_equiv.c).
 *
 * 1. Saturation throughput: downwind traffic at Lambda_DW 1e6 /h keeps the
 *    queue full; over 20 replications of 25 h (500 h) the throughput must be
 *    within 2% of beta_max at beta_SI 10, 20, 30, 40 /h; below saturation it
 *    must be within 2% of beta_SI + beta_DW.
 * 2. Immediate turns at sparse downwind traffic (Lambda_DW 0.05 /h): the
 *    pooled fraction over 1600 replications of 2000 h (about 160,000 downwind
 *    aircraft; at 40,000 the 4-se band at 20 /h was wider than half the
 *    distance to the T_sep 67 s control, so the control held by luck) must be within 4 binomial standard errors plus the bias
 *    bound of the interaction between downwind aircraft,
 *    beta_DW * 2 T_sep * f, of exp(-L T_sep) / (1 + L T_sep).
 * Sensitivity: the same data must fail against the closed forms at
 * T_sep 67 s instead of 64 s, so the tolerances are tight enough to matter.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../src/params.h"
#include "../src/replicate.h"
#include "../src/rng.h"
#include "../src/pairs.h"
#include "../src/theory.h"
#include "testlib.h"

static rwy_params ideal(double beta_si, double lambda_dw, double horizon)
{
    rwy_params p;
    rwy_params_default(&p);
    rwy_params_make_ideal(&p);
    p.lambda_si = rwy_lambda_from_beta(beta_si, p.tsep);
    p.lambda_dw = lambda_dw;
    p.horizon = horizon;
    return p;
}

static void batch(const rwy_params *p, uint64_t seed, uint64_t reps, rwy_batch *b)
{
    rwy_metrics *m = calloc(reps, sizeof *m);
    char err[200];
    CHECK(rwy_replicate(p, RWY_ENGINE_EVENT, seed, 0, reps, 2, m, err, sizeof err)
              == 0, "replicate: %s", err);
    rwy_batch_summarise(m, reps, b);
    free(m);
}

static void test_closed_forms(void)
{
    /* beta_max two ways: the appendix's Lambda form and its beta form */
    for (double beta = 2; beta < 56; beta += 3.7) {
        double L = rwy_lambda_from_beta(beta, 64) / 3600.0;
        double lam_form = 3600.0 / ((1 - exp(-L * 64)) * (64 + 1 / L));
        double got = rwy_theory_beta_max(beta, 64);
        CHECK(fabs(got - lam_form) < 1e-9 * lam_form, "beta_max(%g) %.12g vs %.12g",
              beta, got, lam_form);
        CHECK(got > beta && got < 3600.0 / 64, "beta_max(%g) = %g out of bounds",
              beta, got);
    }
    /* by hand: beta_SI 28 /h, 1/Lambda = 3600/28 - 64 = 64.571 s,
     * 28 / (1 - exp(-64 / 64.571)) = 44.5257 /h */
    CHECK(fabs(rwy_theory_beta_max(28, 64) - 44.5257) < 1e-4, "beta_max(28) = %.4f",
          rwy_theory_beta_max(28, 64));
    CHECK(isnan(rwy_theory_beta_max(56.25, 64)), "beta at 1/T_sep accepted");
    CHECK(fabs(rwy_theory_immediate_sparse(60, 64) - exp(-64.0 / 60) / (1 + 64.0 / 60))
              < 1e-15, "immediate closed form");
    CHECK(fabs(rwy_lambda_from_beta(rwy_beta_from_lambda(123, 64), 64) - 123) < 1e-9,
          "lambda <-> beta");
}

static void test_saturation(void)
{
    static const double betas[] = { 10, 20, 30, 40 };
    for (size_t i = 0; i < 4; i++) {
        rwy_params p = ideal(betas[i], 1e6, 25 * 3600.0);
        rwy_batch b;
        batch(&p, 500 + i, 20, &b);
        double want = rwy_theory_beta_max(betas[i], 64);
        double rel = b.throughput.mean / want - 1;
        printf("saturation beta_SI %4.1f: throughput %.3f /h, beta_max %.3f /h "
               "(%+.2f%%)\n", betas[i], b.throughput.mean, want, 100 * rel);
        CHECK(fabs(rel) < 0.02, "beta_SI %g: throughput %.3f vs beta_max %.3f",
              betas[i], b.throughput.mean, want);
        double wrong = rwy_theory_beta_max(rwy_beta_from_lambda(p.lambda_si, 67), 67);
        CHECK(fabs(b.throughput.mean / wrong - 1) > 0.02,
              "beta_SI %g: T_sep 67 s passes too (%.3f vs %.3f)", betas[i],
              b.throughput.mean, wrong);
    }
    /* unsaturated: throughput is the demand */
    static const double pts[][2] = { { 20, 10 }, { 10, 25 }, { 30, 8 } };
    for (size_t i = 0; i < 3; i++) {
        double bdw = pts[i][1];
        rwy_params p = ideal(pts[i][0], rwy_lambda_from_beta(bdw, 64), 25 * 3600.0);
        rwy_batch b;
        batch(&p, 600 + i, 20, &b);
        double want = rwy_theory_throughput(pts[i][0], bdw, 64);
        CHECK(want < rwy_theory_beta_max(pts[i][0], 64), "point %zu saturated", i);
        double rel = b.throughput.mean / want - 1;
        printf("below saturation %4.1f + %4.1f: throughput %.3f /h (%+.2f%%)\n",
               pts[i][0], bdw, b.throughput.mean, 100 * rel);
        CHECK(fabs(rel) < 0.02, "beta %g + %g: throughput %.3f vs %.3f", pts[i][0],
              bdw, b.throughput.mean, want);
    }
}

static void test_immediate(void)
{
    static const double lsi[] = { 20, 60, 200 };
    const double ldw = 0.05, tsep = 64;
    for (size_t i = 0; i < 3; i++) {
        rwy_params p = ideal(1, ldw, 2000 * 3600.0);
        p.lambda_si = lsi[i];
        rwy_batch b;
        batch(&p, 700 + i, 1600, &b);
        double f = (double)b.n_immediate / (double)b.n_downwind;
        double want = rwy_theory_immediate_sparse(lsi[i], tsep);
        double se = sqrt(want * (1 - want) / (double)b.n_downwind);
        double bias = rwy_beta_from_lambda(ldw, tsep) / 3600.0 * 2 * tsep * want;
        printf("immediate Lambda_SI %5.1f: %.4f of %llu, closed form %.4f "
               "(se %.4f, bias bound %.4f)\n", lsi[i], f,
               (unsigned long long)b.n_downwind, want, se, bias);
        CHECK(fabs(f - want) < 4 * se + bias, "Lambda_SI %g: immediate %.4f vs %.4f",
              lsi[i], f, want);
        double wrong = rwy_theory_immediate_sparse(lsi[i], 67);
        if (i < 2)  /* at 200 /h both are near 0 */
            CHECK(fabs(f - wrong) > 4 * se + bias,
                  "Lambda_SI %g: T_sep 67 s passes too (%.4f vs %.4f)", lsi[i], f,
                  wrong);
    }
}

/* ---- beta_max with a mixed fleet and occupancy ----------------------------------- */

/* A six-class table of the RECAT kind, as test_engine's. */
#define SIX_WAKE "a=3,4,5,5,6,8;b=3,3,4,4,5,7;c=3,3,3,3,4,6;d=3,3,3,3,3,5;e=3,3,3,3,3,4;" \
                 "f=3,3,3,3,3,3"

static void set_fleet(rwy_params *p, const char *key, const char *v)
{
    char err[256];
    CHECK(rwy_param_key_set(p, rwy_param_key_find(key), v, err, sizeof err) == 0, "%s", err);
}

/* 3. The pair-distribution beta_max (theory.h) against worked values and
 *    saturated runs: (a) one class at vref 140.625 kt (2.5 nm = 64 s) is
 *    the appendix's formula at T_sep 64 through the general computation,
 *    to 1e-9; (b) large straight-in, heavy downwind by hand: the first
 *    heavy behind a large needs 2.5 + 5 - 2.5 = 5 nm more gap, each next
 *    one 4 + 5 - 5 = 4 nm, so beta_max = (1 + e^-L a / (1 - e^-L b)) /
 *    (2.5 nm + 1/L); (c) saturated runs (Lambda_DW 1e6 /h, 20 ten-hour
 *    replications) within 1.5%, and within 4 standard errors plus 0.3%
 *    (the horizon's edges); the single-class formula at E[sep] misses
 *    some of them by more than 3%, so the test tells the pairs apart. */
static void test_fleet_beta_max(void)
{
    rwy_params p;
    rwy_params_default(&p);
    rwy_params_make_ideal(&p);
    p.vref = 140.625;
    set_fleet(&p, "fleet-si", "large=1");
    set_fleet(&p, "fleet-dw", "large=1");
    for (double bsi = 5; bsi < 56; bsi += 10) {
        p.lambda_si = rwy_lambda_from_beta(bsi, 64);
        double got = rwy_theory_beta_max_params(&p), want = rwy_theory_beta_max(bsi, 64);
        CHECK(fabs(got / want - 1) < 1e-9, "one class: %.12g vs %.12g", got, want);
    }
    rwy_params_default(&p);
    rwy_params_make_ideal(&p);
    set_fleet(&p, "fleet-si", "large=1");
    set_fleet(&p, "fleet-dw", "heavy=1");
    p.lambda_si = 120;
    {
        double nm = 3600.0 / 140, lam = 120 / 3600.0;
        double want = 3600 * (1 + exp(-lam * 5 * nm) / -expm1(-lam * 4 * nm)) /
                      (2.5 * nm + 1 / lam);
        double got = rwy_theory_beta_max_params(&p);
        CHECK(fabs(got / want - 1) < 1e-9, "large/heavy by hand: %.12g vs %.12g", got, want);
    }
    {
        /* its E[sep] by hand: b-b 3, b-d 4, d-b 3, d-d 3 nm, a quarter each */
        rwy_params_default(&p);
        set_fleet(&p, "wake", SIX_WAKE);
        set_fleet(&p, "fleet-si", "b=0.5,d=0.5");
        set_fleet(&p, "fleet-dw", "b=0.5,d=0.5");
        double want = 3.25 * 3600 / 140;
        CHECK(fabs(rwy_params_sep_mean(&p) - want) < 1e-9, "six classes: E[sep] %.9f, want %.9f",
              rwy_params_sep_mean(&p), want);
    }
    static const struct { const char *si, *dw; double rot_m, rot_sd, lsi; const char *wake; }
        cases[] = {
        { "large=1", "heavy=1", 0, 0, 120, NULL },
        { "large=0.5,heavy=0.5", "large=0.5,heavy=0.5", 0, 0, 30, NULL },
        { "large=0.5,heavy=0.5", "large=0.5,heavy=0.5", 0, 0, 600, NULL },
        { "small=0.3,large=0.4,heavy=0.3", "small=0.3,large=0.4,heavy=0.3", 48, 11, 120, NULL },
        { "none", "none", 90, 10, 600, NULL },
        { "small=0.25,large=0.25,b757=0.25,heavy=0.25",
          "small=0.25,large=0.25,b757=0.25,heavy=0.25", 70, 15, 30, NULL },
        { "heavy=1", "small=1", 0, 0, 60, NULL },
        { "small=0.5,heavy=0.5", "heavy=1", 0, 0, 240, NULL },
        { "large=1", "small=0.5,heavy=0.5", 100, 5, 60, NULL },
        /* a six-class table of the RECAT kind */
        { "b=0.5,d=0.5", "a=0.2,c=0.3,f=0.5", 0, 0, 120, SIX_WAKE },
        { "a=0.1,b=0.2,c=0.2,d=0.3,e=0.1,f=0.1", "a=0.1,b=0.2,c=0.2,d=0.3,e=0.1,f=0.1", 48,
          11, 60, SIX_WAKE },
    };
    int told = 0;
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        rwy_params_default(&p);
        rwy_params_make_ideal(&p);
        if (cases[c].wake)
            set_fleet(&p, "wake", cases[c].wake);
        set_fleet(&p, "fleet-si", cases[c].si);
        set_fleet(&p, "fleet-dw", cases[c].dw);
        p.rot.mean = cases[c].rot_m;
        p.rot.sd = cases[c].rot_sd;
        p.lambda_si = cases[c].lsi;
        p.lambda_dw = 1e6;
        p.horizon = 36000;
        rwy_batch b;
        batch(&p, 41 + c, 20, &b);
        double want = rwy_theory_beta_max_params(&p);
        double naive = rwy_theory_beta_max_lambda(p.lambda_si, rwy_params_sep_mean(&p));
        double se = b.throughput.sd / sqrt(20.0);
        printf("fleet %s / %s, rot %g,%g, Lambda_SI %g: saturated %.3f +- %.3f /h, "
               "beta_max %.3f (%+.2f%%), one class at E[sep] %.3f\n", cases[c].si,
               cases[c].dw, cases[c].rot_m, cases[c].rot_sd, cases[c].lsi,
               b.throughput.mean, 1.96 * se, want, 100 * (b.throughput.mean / want - 1), naive);
        CHECK(fabs(b.throughput.mean / want - 1) < 0.015 &&
                  fabs(b.throughput.mean - want) < 4 * se + 0.003 * want,
              "case %zu: %.3f /h against beta_max %.3f", c, b.throughput.mean, want);
        told += fabs(b.throughput.mean / naive - 1) > 0.03;
    }
    CHECK(told >= 2, "only %d cases tell the pairs from one class at E[sep]", told);
}

/* 4. Immediate turns at sparse downwind traffic with a mixed fleet and
 *    occupancy: as 2, against rwy_theory_immediate_sparse_params; the
 *    bias bound takes the widest pair (5 nm at most here) for T_sep.  The
 *    one-class formula at E[sep] must fail somewhere. */
static void test_fleet_immediate(void)
{
    static const struct { const char *si, *dw; double rot_m, rot_sd, lsi; } cases[] = {
        { "large=0.5,heavy=0.5", "large=0.5,heavy=0.5", 0, 0, 30 },
        { "large=1", "heavy=1", 0, 0, 30 },
        { "small=0.3,large=0.4,heavy=0.3", "small=1", 70, 15, 20 },
    };
    int told = 0;
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        rwy_params p = ideal(1, 0.05, 2000 * 3600.0);
        set_fleet(&p, "fleet-si", cases[c].si);
        set_fleet(&p, "fleet-dw", cases[c].dw);
        p.rot.mean = cases[c].rot_m;
        p.rot.sd = cases[c].rot_sd;
        p.lambda_si = cases[c].lsi;
        rwy_batch b;
        batch(&p, 800 + c, 400, &b);
        double f = (double)b.n_immediate / (double)b.n_downwind;
        double want = rwy_theory_immediate_sparse_params(&p);
        double se = sqrt(want * (1 - want) / (double)b.n_downwind);
        double wide = 5 * 3600.0 / 140;
        double bias = 0.05 / 3600.0 * 2 * wide * want;
        double naive = rwy_theory_immediate_sparse(p.lambda_si, rwy_params_sep_mean(&p));
        printf("immediate, fleet %s / %s, rot %g,%g, Lambda_SI %g: %.4f of %llu, closed "
               "form %.4f (se %.4f), one class at E[sep] %.4f\n", cases[c].si, cases[c].dw,
               cases[c].rot_m, cases[c].rot_sd, cases[c].lsi, f,
               (unsigned long long)b.n_downwind, want, se, naive);
        CHECK(fabs(f - want) < 4 * se + bias, "case %zu: immediate %.4f vs %.4f", c, f, want);
        told += fabs(f - naive) > 4 * se + bias;
    }
    CHECK(told >= 1, "the one-class formula passes every case");
}

int main(void)
{
    rwy_lib_init();
    test_closed_forms();
    test_saturation();
    test_fleet_beta_max();
    test_immediate();
    test_fleet_immediate();
    return tl_done();
}
