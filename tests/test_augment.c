/* test_augment.c: the case study's scenarios (augment.h).
 *
 *  - entries: every draw sorted, at least min_gap apart, inside the
 *    window; the first of n entries over the free span (W - (n-1) gap)
 *    is Beta(1, n), by KS over 20000 draws (seed 1); too many to fit is
 *    refused;
 *  - Bernoulli link: over 10^6 ticks the fraction up is P_A within 5
 *    standard errors, pairs of neighbouring ticks are up together P_A^2
 *    of the time (independence), and a tick up at P_A 0.6 is up at 0.8
 *    (one shared realisation);
 *  - delivery, Bernoulli: from an issue on a tick, the wait is latency
 *    plus K ticks with K geometric (P(K = k) = (1 - P_A)^k P_A): chi-square
 *    over K = 0..4, >= 5 on 20000 issues, and its mean (1 - P_A) / P_A
 *    within 5 standard errors;
 *  - delivery, Markov, message time tau: the share delivered at the first
 *    tick is P_A exp(-lambda_off tau) (stationary up, then continuity),
 *    within 5 standard errors over 20000 issues 100 s apart;
 *  - one scenario by hand (2 + 2 flights, P_A 1): deliveries at the next
 *    tick plus latency, every flown track starting at the reference's
 *    entry pose at its entry time and holding the entry course until
 *    delivery, throughput = landed / (last landing - first entry), the
 *    immediate fraction and mean holding from the flights, landings
 *    closer than the separation counted; the same numbers again from the
 *    same seed; closed loop (an advisory a minute): every flight gets two
 *    or more, tracks stay continuous, the first flight flies its first
 *    plan until its second advisory;
 *  - spacing: two downwind flights 40 s apart on one route, on a zero
 *    route cost: without spacing (u = 0) the second flies the first's
 *    path 4 km behind and lands 40 s after it; with the spacing on
 *    (L_xy 7.5 km) it lands at least L_xy / v = 75 s after (measured
 *    135 s, by a 9.8 km extension) and its spacing cost is under half
 *    of the path planned without (measured 42 against 228).
 */
#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/atc/augment.h"
#include "../src/atc/demo.h"
#include "../src/atc/lattice.h"
#include "../src/atc/model.h"
#include "../src/atc/study.h"
#include "../src/link.h"
#include "../src/rng.h"
#include "testlib.h"

static double beta_cdf(double x, const void *ctx)
{
    return gsl_cdf_beta_P(x, 1, *(const double *)ctx);
}

static void test_entries(void)
{
    gsl_rng *r = rwy_rng_new();
    gsl_rng_set(r, 1);
    enum { N = 5, DRAWS = 20000 };
    double W = 3600, g = 64, span = W - (N - 1) * g, first[DRAWS];
    bool ok = true;
    for (size_t d = 0; d < DRAWS; d++) {
        double t[N];
        for (int k = 0; k < N; k++)
            t[k] = gsl_rng_uniform(r);
        ok &= atc_aug_entries(t, N, W, g);
        for (int k = 0; k < N; k++)
            ok &= t[k] >= 0 && t[k] < W && (k == 0 || t[k] - t[k - 1] >= g - 1e-9);
        first[d] = t[0] / span;
    }
    CHECK(ok, "entries sorted, %g s apart, inside the window", g);
    double n = N, dks, p = tl_ks1(first, DRAWS, beta_cdf, &n, &dks);
    CHECK(p > 1e-3, "first entry Beta(1, %d): KS D %.4f, p %.3g", N, dks, p);
    double t[58] = { 0 };
    bool fits = atc_aug_entries(t, 58, 3600, 64);
    CHECK(!fits, "58 entries 64 s apart do not fit in an hour");
    gsl_rng_free(r);
}

static void test_ticks(void)
{
    const uint64_t K = 1000000;
    size_t up = 0, both = 0;
    bool coupled = true;
    bool prev = false;
    for (uint64_t k = 0; k < K; k++) {
        bool u = atc_aug_tick_up(7, 3, k, 0.7);
        up += u;
        both += u && prev && k > 0;
        prev = u;
        if (atc_aug_tick_up(7, 3, k, 0.6) && !atc_aug_tick_up(7, 3, k, 0.8))
            coupled = false;
    }
    double f = (double)up / (double)K, se = sqrt(0.7 * 0.3 / (double)K);
    CHECK(fabs(f - 0.7) < 5 * se, "ticks up %.5f of the time at P_A 0.7 (se %.5f)", f, se);
    double f2 = (double)both / (double)(K - 1), se2 = sqrt(0.49 * 0.51 / (double)K);
    CHECK(fabs(f2 - 0.49) < 5 * se2, "neighbours up together %.5f (P_A^2 = 0.49)", f2);
    CHECK(coupled, "up at P_A 0.6 implies up at 0.8");
}

typedef struct geo_ctx {
    double p;
} geo_ctx;

static void test_deliver_bernoulli(void)
{
    atc_aug_opts o;
    atc_aug_default(&o);
    o.pa = 0.4;
    o.tick = 0.1;
    o.latency = 0.5;
    enum { ISSUES = 20000, BINS = 6 };
    double obs[BINS] = { 0 }, sum = 0;
    bool whole = true;
    for (size_t i = 0; i < ISSUES; i++) {
        double t = 100.0 * (double)i;   /* on a tick */
        int rc = 0;
        double d = atc_aug_deliver(&o, NULL, 11, 0, t, &rc);
        double k = (d - t - o.latency) / o.tick;
        whole &= rc == 0 && fabs(k - round(k)) < 1e-6 && k > -1e-6;
        size_t b = (size_t)llround(k);
        obs[b < BINS - 1 ? b : BINS - 1]++;
        sum += round(k);
    }
    CHECK(whole, "waits are latency plus whole ticks");
    double chi = 0, p = o.pa;
    for (int b = 0; b < BINS; b++) {
        double e = ISSUES * (b < BINS - 1 ? pow(1 - p, b) * p : pow(1 - p, BINS - 1));
        chi += (obs[b] - e) * (obs[b] - e) / e;
    }
    double pv = gsl_cdf_chisq_Q(chi, BINS - 1);
    CHECK(pv > 1e-3, "ticks waited geometric at P_A %.1f: chi2 %.2f, p %.3g", p, chi, pv);
    double mean = sum / ISSUES, want = (1 - p) / p, se = sqrt((1 - p) / (p * p) / ISSUES);
    CHECK(fabs(mean - want) < 5 * se, "mean ticks waited %.4f, (1-P_A)/P_A = %.4f", mean, want);
}

static void test_deliver_markov(void)
{
    atc_aug_opts o;
    atc_aug_default(&o);
    o.link = ATC_LINK_MARKOV;
    o.pa = 0.8;
    o.mu_on = 1;
    o.tau_msg = 2;
    o.latency = 0.5;
    gsl_rng *r = rwy_rng_new();
    gsl_rng_set(r, 5);
    rwy_link link = { 0 };
    int rc = rwy_link_init(&link, o.pa, o.mu_on, r);
    CHECK(rc == 0, "link");
    enum { ISSUES = 20000 };
    size_t first = 0;
    bool ok = true;
    for (size_t i = 0; i < ISSUES; i++) {
        double t = 100.0 * (double)i;
        int lrc = 0;
        double d = atc_aug_deliver(&o, &link, 0, 0, t, &lrc);
        ok &= lrc == 0 && d >= t + o.tau_msg + o.latency - 1e-9;
        first += fabs(d - (t + o.tau_msg + o.latency)) < 1e-6;
    }
    double lam = rwy_link_lambda_off(o.pa, o.mu_on), want = o.pa * exp(-lam * o.tau_msg);
    double f = (double)first / ISSUES, se = sqrt(want * (1 - want) / ISSUES);
    CHECK(ok && fabs(f - want) < 5 * se,
          "first-tick delivery %.4f, P_A exp(-lambda_off tau) = %.4f (se %.4f)", f, want, se);
    rwy_link_free(&link);
    gsl_rng_free(r);
}

/* The first straight-in and downwind demonstrations, noise-free. */
static void references(atc_tracks *demos, const atc_track **si, const atc_track **dw)
{
    atc_demo_opts d;
    atc_demo_default(&d);
    d.flights = 4;
    d.noise_km = 0;
    d.turn_km = 6;
    int rc = atc_demo_generate(&d, demos, NULL);
    CHECK(rc == 0, "demos");
    *si = *dw = NULL;
    for (size_t i = 0; i < demos->n; i++) {
        if (demos->v[i].stream == ATC_SI && !*si)
            *si = &demos->v[i];
        if (demos->v[i].stream == ATC_DW && !*dw)
            *dw = &demos->v[i];
    }
}

/* A model without route cost: lengths and spacing only. */
static void zero_route(atc_model *m)
{
    atc_model_init(m);
    m->unseen = 0;
}

static void test_scenario(atc_lattice *L)
{
    atc_tracks demos;
    const atc_track *si, *dw;
    references(&demos, &si, &dw);
    atc_model m;
    zero_route(&m);
    atc_aug_opts o;
    atc_aug_default(&o);
    o.n_si = o.n_dw = 2;
    o.window = 900;
    o.min_gap = 120;
    o.eval.plan.max_expansions = 20000;
    atc_aug_result r, again;
    char err[256];
    int rc = atc_aug_run(L, &m, si, dw, &o, 3, 0, &r, err, sizeof err);
    CHECK(rc == 0 && r.n == 4, "scenario: %s", rc ? err : "");
    if (rc != 0)
        return;
    double first = INFINITY, last = -INFINITY, hold = 0;
    size_t landed = 0, ndw = 0, imm = 0;
    bool delivered = true, course = true;
    for (size_t i = 0; i < r.n; i++) {
        const atc_aug_flight *f = &r.flight[i];
        const atc_track *tr = &r.flown.v[i];
        double want = ceil(f->entry / o.tick - 1e-9) * o.tick + o.latency;
        delivered &= fabs(f->delivered - want) < 1e-9;
        const atc_track *ref = f->stream == ATC_SI ? si : dw;
        /* entry pose and time, then straight on until delivery */
        course &= f->landed && tr->n > 2 && fabs(tr->p[0].t - f->entry) < 1e-9 &&
                  hypot(tr->p[0].x - ref->p[0].x, tr->p[0].y - ref->p[0].y) < 1e-9;
        double dx = tr->p[1].x - tr->p[0].x, dy = tr->p[1].y - tr->p[0].y;
        course &= tr->p[1].t < f->delivered - 1e-9 ? fabs(hypot(dx, dy) - ATC_SPEED * o.eval.dt) < 1e-9
                                             : true;
        first = fmin(first, f->entry);
        if (f->landed) {
            landed++;
            last = fmax(last, f->landing);
        }
        if (f->stream == ATC_DW) {
            ndw++;
            hold += f->holding;
            imm += f->holding < o.eval.immediate_km;
        }
    }
    CHECK(delivered, "each advisory delivered at the next tick plus the latency");
    CHECK(course, "each flown track starts at its entry and holds the entry course");
    double thr = 3600.0 * (double)landed / (last - first);
    CHECK(landed == 4 && fabs(r.throughput - thr) < 1e-9 &&
              fabs(r.immediate_fraction - (double)imm / (double)ndw) < 1e-12 &&
              fabs(r.holding - hold / (double)ndw) < 1e-9,
          "measures from the flights: throughput %.3f (%.3f), immediate %.2f, holding %.3f km",
          r.throughput, thr, r.immediate_fraction, r.holding);
    /* landings closer than the separation, by hand */
    double land[4];
    size_t nl = 0, close = 0;
    for (size_t i = 0; i < r.n; i++)
        land[nl++] = r.flight[i].landing;
    for (size_t a = 1; a < nl; a++)
        for (size_t b = a; b > 0 && land[b] < land[b - 1]; b--) {
            double x = land[b];
            land[b] = land[b - 1];
            land[b - 1] = x;
        }
    double least = INFINITY;
    for (size_t i = 1; i < nl; i++) {
        close += land[i] - land[i - 1] < o.sep;
        least = fmin(least, land[i] - land[i - 1]);
    }
    CHECK(r.close == close && r.min_interval == least,
          "landings under %g s apart: %zu (%zu by hand), least interval %.1f s (%.1f)", o.sep,
          r.close, close, r.min_interval, least);
    rc = atc_aug_run(L, &m, si, dw, &o, 3, 0, &again, err, sizeof err);
    bool same = rc == 0 && again.n == r.n;
    for (size_t i = 0; same && i < r.n; i++)
        same = again.flown.v[i].n == r.flown.v[i].n &&
               memcmp(again.flown.v[i].p, r.flown.v[i].p, r.flown.v[i].n * sizeof(atc_point)) == 0;
    CHECK(same, "the same flights from the same seed");
    atc_aug_free(&again);
    /* closed loop: an advisory a minute, each flight's track continuous,
     * the first flight's first plan what one advisory gives it */
    atc_aug_opts c = o;
    c.replan = 60;
    atc_aug_result cl;
    rc = atc_aug_run(L, &m, si, dw, &c, 3, 0, &cl, err, sizeof err);
    CHECK(rc == 0 && cl.n == 4, "closed loop: %s", rc ? err : "");
    if (rc == 0) {
        bool cont = true, several = true;
        for (size_t i = 0; i < cl.n; i++) {
            const atc_track *tr = &cl.flown.v[i];
            several &= cl.flight[i].landed && cl.flight[i].advisories >= 2;
            for (size_t k = 1; k < tr->n; k++) {
                double dt = tr->p[k].t - tr->p[k - 1].t;
                double ds = hypot(tr->p[k].x - tr->p[k - 1].x, tr->p[k].y - tr->p[k - 1].y);
                /* a new plan starts at its cell's centre: a jump of up to
                 * half a cell's diagonal */
                cont &= dt > 0 && ds <= ATC_SPEED * dt + 0.09 + 1e-9;
            }
        }
        CHECK(several, "closed loop: every flight landed, after two or more advisories");
        CHECK(cont, "closed loop: tracks continuous (steps within v dt + 0.09 km)");
        const atc_track *a = &cl.flown.v[0], *b = &r.flown.v[0];
        double second = cl.flight[0].entry + c.replan;
        size_t k = 0;
        while (k < a->n && k < b->n && a->p[k].t < second &&
               memcmp(&a->p[k], &b->p[k], sizeof a->p[k]) == 0)
            k++;
        CHECK(k < a->n && a->p[k].t >= second, "closed loop: the first flight flies its first "
              "plan until its second advisory (%zu points agree, up to t = %.1f s)", k,
              k ? a->p[k - 1].t : NAN);
        atc_aug_free(&cl);
    }
    atc_aug_free(&r);
    atc_model_free(&m);
    atc_tracks_free(&demos);
}

/* ---- the study: units in order, the same for any thread count ---------- */

/* Lines of a text. */
static size_t lines(const char *t)
{
    size_t n = 0;
    for (; *t; t++)
        n += *t == '\n';
    return n;
}

typedef struct collected {
    char *rows, *flights;
    size_t rlen, flen;
    FILE *r, *f;
    uint64_t next;
    bool in_order;
    volatile sig_atomic_t *stop;
} collected;

static int collect_unit(void *ctx, uint64_t unit, atc_study_unit *u)
{
    collected *c = ctx;
    c->in_order &= unit == c->next++;
    fputs(u->rows, c->r);
    fputs(u->flights, c->f);
    if (c->stop && c->next == 3)
        *c->stop = 1;
    return 0;
}

static int study_text(const atc_study *s, unsigned threads, volatile sig_atomic_t *stop,
                      collected *c, char *err, size_t errlen)
{
    *c = (collected){ .in_order = true, .stop = stop };
    c->r = open_memstream(&c->rows, &c->rlen);
    c->f = open_memstream(&c->flights, &c->flen);
    int rc = atc_study_run(s, 0, threads, stop, collect_unit, c, err, errlen);
    fclose(c->r);
    fclose(c->f);
    return rc;
}

static void test_study(atc_lattice *L)
{
    static const size_t nsi[2] = { 1, 2 }, ndw[2] = { 0, 1 };
    static const double pa[2] = { 1, 0.5 };
    atc_tracks demos;
    const atc_track *si, *dw;
    references(&demos, &si, &dw);
    atc_model m;
    zero_route(&m);
    atc_study s = { .o = { .si = nsi, .dw = ndw, .n_si = 2, .n_dw = 2, .pa = pa, .n_pa = 2,
                           .reps = 2, .seed = 5, .flights = true },
                    .L = L, .m = &m, .ref_si = si, .ref_dw = dw };
    atc_aug_default(&s.o.aug);
    s.o.aug.window = 900;
    s.o.aug.min_gap = 120;
    s.o.aug.eval.plan.max_expansions = 5000;
    char err[256] = "";
    collected one, three;
    int rc1 = study_text(&s, 1, NULL, &one, err, sizeof err);
    int rc3 = study_text(&s, 3, NULL, &three, err, sizeof err);
    /* 8 units of 2 rows (one per P_A), handed out a row at a time */
    uint64_t units = atc_study_units(&s.o);
    CHECK(units == 8 && rc1 == 0 && rc3 == 0 && one.in_order && three.in_order &&
              one.next == units * 2 && lines(one.rows) == units * 2,
          "study: rc %d %d '%s', %llu rows", rc1, rc3, err, (unsigned long long)one.next);
    CHECK(strcmp(one.rows, three.rows) == 0 && strcmp(one.flights, three.flights) == 0,
          "study: 3 threads give other text than 1");
    /* a unit alone gives its part of the whole */
    atc_study_unit u;
    rc1 = atc_study_unit_run(&s, 3, &u, err, sizeof err);
    const char *at = one.rows;
    for (int k = 0; k < 3 * 2; k++)
        at = strchr(at, '\n') + 1;
    CHECK(rc1 == 0 && strncmp(at, u.rows, strlen(u.rows)) == 0 && lines(u.rows) == 2 &&
              strncmp(u.rows, "1,1,1,1,", 8) == 0 && u.flown.n == 0,
          "unit 3 alone: '%s'", rc1 ? err : u.rows);
    atc_study_unit_free(&u);
    free(three.rows);
    free(three.flights);
    /* stopped after 3 rows (inline: the 16 fit one window of 3 threads) */
    volatile sig_atomic_t stop = 0;
    rc3 = study_text(&s, 1, &stop, &three, err, sizeof err);
    CHECK(rc3 == RWY_ESTOP && three.next == 3 &&
              strncmp(one.rows, three.rows, strlen(three.rows)) == 0,
          "study stopped: rc %d after %llu", rc3, (unsigned long long)three.next);
    free(three.rows);
    free(three.flights);
    /* no downwind reference: pair (1, 1), units 2 and 3 (rows 4 to 7),
     * cannot run */
    s.ref_dw = NULL;
    rc3 = study_text(&s, 3, NULL, &three, err, sizeof err);
    CHECK(rc3 == RWY_EINVAL && three.next == 4 && strstr(err, "reference trajectory") &&
              strncmp(one.rows, three.rows, strlen(three.rows)) == 0,
          "study failing at row 4: rc %d '%s' after %llu", rc3, err,
          (unsigned long long)three.next);
    free(three.rows);
    free(three.flights);
    free(one.rows);
    free(one.flights);
    atc_model_free(&m);
    atc_tracks_free(&demos);
}

/* Smallest horizontal distance between two tracks while both fly. */
static double closest(const atc_track *a, const atc_track *b)
{
    double best = INFINITY;
    for (size_t i = 0; i < a->n; i++) {
        double x, y, z;
        if (atc_track_at(b, a->p[i].t, &x, &y, &z))
            best = fmin(best, hypot(a->p[i].x - x, a->p[i].y - y));
    }
    return best;
}

/* The spacing cost along a track against others: sum of J_space x step. */
static double spacing_cost(const atc_model *m, const atc_track *const *others, size_t n,
                           const atc_track *t)
{
    double c = 0;
    for (size_t i = 1; i < t->n; i++) {
        const atc_point *p = &t->p[i];
        double d = hypot(p->x - t->p[i - 1].x, p->y - t->p[i - 1].y);
        c += d * atc_model_space(m, others, n, p->x, p->y, p->z, p->t, NULL);
    }
    return c;
}

static void test_spacing(atc_lattice *L)
{
    atc_tracks demos;
    const atc_track *si, *dw;
    references(&demos, &si, &dw);
    atc_aug_opts o;
    atc_aug_default(&o);
    o.n_si = 0;
    o.n_dw = 2;
    o.min_gap = 40;
    o.window = 41;          /* entries 40 to 41 s apart */
    o.eval.plan.max_expansions = 100000;
    o.sep = 0;              /* the cost alone, not the landing rule */
    double sep[2], cost[2];
    atc_aug_result r[2];
    char err[256];
    for (int k = 0; k < 2; k++) {
        atc_model m;
        zero_route(&m);
        m.u = k;            /* 0: no spacing; 1: the learned thresholds on */
        int rc = atc_aug_run(L, &m, NULL, dw, &o, 1, 0, &r[k], err, sizeof err);
        CHECK(rc == 0 && r[k].landed_dw == 2, "spacing %d: %s", k, rc ? err : "planned");
        if (rc != 0)
            return;
        sep[k] = closest(&r[k].flown.v[1], &r[k].flown.v[0]);
        atc_model_free(&m);
    }
    /* both paths priced with spacing on */
    atc_model m;
    zero_route(&m);
    for (int k = 0; k < 2; k++) {
        const atc_track *other = &r[1].flown.v[0];
        cost[k] = spacing_cost(&m, &other, 1, &r[k].flown.v[1]);
    }
    double gap[2];
    for (int k = 0; k < 2; k++)
        gap[k] = r[k].flight[1].landing - r[k].flight[0].landing;
    /* the same path 40 s behind: 4 km along it, 3.8 km across the turn's chord */
    CHECK(sep[0] > 3.7 && sep[0] < 4.15, "without spacing the second flies 4 km behind: %.3f km",
          sep[0]);
    CHECK(gap[0] > 39 && gap[0] < 42, "without spacing they land %.1f s apart", gap[0]);
    /* the entries fix the closest approach (4 km at entry); the spacing
     * shows at the merge: the second lands at least L_xy behind */
    CHECK(sep[1] >= sep[0] - 1e-9 && gap[1] >= m.l_xy / ATC_SPEED && cost[1] < 0.5 * cost[0],
          "with spacing: they land %.1f s apart (L_xy / v = %.0f s), spacing cost %.1f (was "
          "%.1f), closest %.3f km", gap[1], m.l_xy / ATC_SPEED, cost[1], cost[0], sep[1]);
    atc_model_free(&m);
    /* the landing rule: without spacing the two land 40 s apart (above);
     * with --sep 64 the second holds at its entry until its landing is
     * 64 s after the first's, and flies the same path (nothing else costs
     * it anything), so it lands exactly 64 s behind */
    atc_aug_result q;
    zero_route(&m);
    m.u = 0;
    o.sep = 64;
    int rc = atc_aug_run(L, &m, NULL, dw, &o, 1, 0, &q, err, sizeof err);
    double held = rc == 0 ? q.flown.v[1].held[1] - q.flown.v[1].held[0] : NAN;
    double g = rc == 0 ? q.flight[1].landing - q.flight[0].landing : NAN;
    CHECK(rc == 0 && q.close == 0 && fabs(g - 64) < 1e-9 && fabs(held - (64 - gap[0])) < 1.5 &&
              fabs(atc_track_length(&q.flown.v[1]) - atc_track_length(&r[0].flown.v[1])) < 0.2,
          "the rule: they land %.3f s apart (the second held %.1f s), n_close %zu", g, held,
          rc == 0 ? q.close : 0);
    atc_aug_free(&q);
    atc_model_free(&m);
    atc_aug_free(&r[0]);
    atc_aug_free(&r[1]);
    atc_tracks_free(&demos);
}

int main(void)
{
    rwy_lib_init();
    test_entries();
    test_ticks();
    test_deliver_bernoulli();
    test_deliver_markov();
    atc_lattice *L = malloc(sizeof *L);
    atc_lattice_init(L);
    test_scenario(L);
    test_spacing(L);
    test_study(L);
    free(L);
    return tl_done();
}
