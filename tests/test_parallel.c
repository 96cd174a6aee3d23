/* test_parallel.c: the ordered parallel map (parallel.h).
 *
 * Results come out in unit order and are the same for 1, 2, 3 and 8
 * threads; no more units are computed ahead than the window allows; a
 * stop (from emit, or from a signal handler nobody hears) gives a prefix;
 * a failing unit gives its code and message after the units before it;
 * worker states are made and freed in pairs; the polling interface hands
 * out every unit in order, and cancelling it ends early with every result
 * freed (the sanitizer build checks the leaks). */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <time.h>

#include "../src/parallel.h"
#include "../src/replicate.h"
#include "../src/rng.h"
#include "testlib.h"

#define N 200

typedef struct result {
    uint64_t value;
    char *text;          /* owned: freed by whoever ends up with it */
} result;

typedef struct job {
    unsigned spin;                 /* work per unit, to shuffle completion */
    long sleep_ns;                 /* or a real wait per unit */
    uint64_t fail_at;              /* the first failing unit (N: none) */
    size_t window;                 /* the bound the spec asks for */
    atomic_ullong started, delivered;
    atomic_ullong worst;           /* most units in flight seen */
    atomic_int states, freed, discarded;
} job;

static uint64_t value_of(uint64_t unit)
{
    return rwy_splitmix64(unit * 2654435761u + 17);
}

static int run(void *ctx, void *state, uint64_t unit, void *out, char *err, size_t errlen)
{
    job *j = ctx;
    unsigned long long s = atomic_fetch_add(&j->started, 1) + 1;
    unsigned long long d = atomic_load(&j->delivered);
    unsigned long long w = atomic_load(&j->worst);
    while (s - d > w && !atomic_compare_exchange_weak(&j->worst, &w, s - d))
        ;
    (*(uint64_t *)state)++;
    /* uneven work: later units often finish before earlier ones */
    volatile uint64_t x = unit;
    for (unsigned i = 0; i < j->spin * (unsigned)(value_of(unit) % 7); i++)
        x = rwy_splitmix64(x);
    if (j->sleep_ns) {
        struct timespec ts = { 0, j->sleep_ns };
        nanosleep(&ts, NULL);
    }
    if (unit >= j->fail_at && unit % 2 == j->fail_at % 2) {
        snprintf(err, errlen, "unit %llu failed", (unsigned long long)unit);
        return RWY_EFAIL;
    }
    result *r = out;
    r->value = value_of(unit);
    r->text = malloc(32);
    if (!r->text)
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    snprintf(r->text, 32, "%llu", (unsigned long long)unit);
    return RWY_OK;
}

static int state_new(void *ctx, void **state, char *err, size_t errlen)
{
    job *j = ctx;
    if (!(*state = calloc(1, sizeof(uint64_t))))
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    atomic_fetch_add(&j->states, 1);
    return RWY_OK;
}

static void state_free(void *ctx, void *state)
{
    job *j = ctx;
    atomic_fetch_add(&j->freed, 1);
    free(state);
}

static void discard(void *ctx, void *res)
{
    job *j = ctx;
    atomic_fetch_add(&j->discarded, 1);
    free(((result *)res)->text);
}

typedef struct sink {
    job *j;
    uint64_t units[N], values[N];
    size_t n;
    bool in_order;
    volatile sig_atomic_t *stop;   /* set after stop_after units */
    size_t stop_after;
    size_t fail_after;             /* emit fails after this many (0: never) */
} sink;

static int emit(void *ctx, uint64_t unit, const void *res)
{
    sink *k = ctx;
    const result *r = res;
    atomic_fetch_add(&k->j->delivered, 1);
    k->in_order &= unit == k->n && r->text && strtoull(r->text, NULL, 10) == unit;
    k->units[k->n] = unit;
    k->values[k->n++] = r->value;
    free(r->text);     /* delivered: ours */
    if (k->stop && k->n == k->stop_after)
        *k->stop = 1;
    return k->fail_after && k->n == k->fail_after ? 42 : 0;
}

static rwy_par_spec spec_of(job *j, unsigned threads, volatile sig_atomic_t *stop)
{
    return (rwy_par_spec){ .n = N, .threads = threads, .window = j->window,
                           .result_size = sizeof(result), .ctx = j, .run = run,
                           .state_new = state_new, .state_free = state_free,
                           .discard = discard, .stop = stop };
}

static job *job_new(unsigned spin, size_t window)
{
    job *j = calloc(1, sizeof *j);
    j->spin = spin;
    j->window = window;
    j->fail_at = N;
    return j;
}

static bool states_paired(job *j, unsigned threads)
{
    int made = atomic_load(&j->states);
    return made >= 1 && made == atomic_load(&j->freed) &&
           made <= (int)(threads > 1 ? threads : 1);
}

static void test_order(void)
{
    static const unsigned counts[] = { 1, 2, 3, 8 };
    uint64_t want[N];
    for (uint64_t u = 0; u < N; u++)
        want[u] = value_of(u);
    for (size_t c = 0; c < 4; c++) {
        unsigned t = counts[c];
        for (size_t window = 0; window <= 5; window += 5) {
            job *j = job_new(2000, window);
            sink *k = calloc(1, sizeof *k);
            k->j = j;
            k->in_order = true;
            rwy_par_spec s = spec_of(j, t, NULL);
            char err[256] = "";
            int rc = rwy_par_map(&s, emit, k, err, sizeof err);
            CHECK(rc == 0 && k->n == N && k->in_order &&
                      memcmp(k->values, want, sizeof want) == 0,
                  "%u threads, window %zu: rc %d '%s', %zu units%s", t, window, rc, err,
                  k->n, k->in_order ? "" : ", out of order");
            size_t bound = t < 2 ? 1 : window ? window : 4 * (size_t)t + 8;
            CHECK(atomic_load(&j->worst) <= bound, "%u threads: %llu units in flight, "
                  "window %zu", t, (unsigned long long)atomic_load(&j->worst), bound);
            CHECK(states_paired(j, t) && atomic_load(&j->discarded) == 0,
                  "%u threads: %d states made, %d freed, %d discarded", t,
                  atomic_load(&j->states), atomic_load(&j->freed),
                  atomic_load(&j->discarded));
            free(k);
            free(j);
        }
    }
    /* nothing to do */
    job *j = job_new(0, 0);
    sink *k = calloc(1, sizeof *k);
    k->j = j;
    rwy_par_spec s = spec_of(j, 4, NULL);
    s.n = 0;
    char err[64];
    CHECK(rwy_par_map(&s, emit, k, err, sizeof err) == 0 && k->n == 0 &&
              atomic_load(&j->states) == 0, "no units");
    s.run = NULL;
    CHECK(rwy_par_map(&s, emit, k, err, sizeof err) == RWY_EINVAL, "a spec without run");
    free(k);
    free(j);
}

/* A prefix of the reference, units 0 .. n-1 in order. */
static bool is_prefix(const sink *k)
{
    bool ok = k->in_order;
    for (size_t i = 0; ok && i < k->n; i++)
        ok = k->units[i] == i && k->values[i] == value_of(i);
    return ok;
}

static void test_stop_and_fail(void)
{
    static const unsigned counts[] = { 1, 3, 8 };
    for (size_t c = 0; c < 3; c++) {
        unsigned t = counts[c];
        /* stop from emit after 7 units */
        volatile sig_atomic_t stop = 0;
        job *j = job_new(500, 0);
        sink *k = calloc(1, sizeof *k);
        *k = (sink){ .j = j, .in_order = true, .stop = &stop, .stop_after = 7 };
        rwy_par_spec s = spec_of(j, t, &stop);
        char err[256] = "";
        int rc = rwy_par_map(&s, emit, k, err, sizeof err);
        CHECK(rc == RWY_ESTOP && k->n >= 7 && k->n < N && is_prefix(k) &&
                  states_paired(j, t),
              "%u threads, stop: rc %d after %zu units", t, rc, k->n);
        free(k);
        free(j);
        /* units 13, 15, ... fail: 0 .. 12 come out, then unit 13's message */
        j = job_new(500, 0);
        j->fail_at = 13;
        k = calloc(1, sizeof *k);
        *k = (sink){ .j = j, .in_order = true };
        s = spec_of(j, t, NULL);
        rc = rwy_par_map(&s, emit, k, err, sizeof err);
        CHECK(rc == RWY_EFAIL && strcmp(err, "unit 13 failed") == 0 && k->n == 13 &&
                  is_prefix(k) && states_paired(j, t),
              "%u threads, failure: rc %d '%s' after %zu units", t, rc, err, k->n);
        free(k);
        free(j);
        /* emit's own failure comes back as it is */
        j = job_new(0, 0);
        k = calloc(1, sizeof *k);
        *k = (sink){ .j = j, .in_order = true, .fail_after = 5 };
        s = spec_of(j, t, NULL);
        rc = rwy_par_map(&s, emit, k, err, sizeof err);
        CHECK(rc == 42 && k->n == 5 && is_prefix(k), "%u threads, emit fails: rc %d, %zu",
              t, rc, k->n);
        free(k);
        free(j);
        /* a stop already set: nothing runs */
        stop = 1;
        j = job_new(0, 0);
        k = calloc(1, sizeof *k);
        *k = (sink){ .j = j, .in_order = true };
        s = spec_of(j, t, &stop);
        rc = rwy_par_map(&s, emit, k, err, sizeof err);
        CHECK(rc == RWY_ESTOP && k->n == 0 && atomic_load(&j->started) == 0,
              "%u threads, stopped before: rc %d, %zu units", t, rc, k->n);
        free(k);
        free(j);
    }
}

static volatile sig_atomic_t alarm_stop;

static void on_alarm(int sig)
{
    int saved = errno;
    alarm_stop = 1;
    errno = saved;
}

static double mono(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A stop set by a signal handler, which wakes nobody, ends the map soon
 * after the units in flight. */
static void test_signal_stop(void)
{
    struct sigaction sa = { .sa_handler = on_alarm };
    sigemptyset(&sa.sa_mask);
    sigaction(SIGALRM, &sa, NULL);
    for (unsigned t = 1; t <= 4; t += 3) {
        alarm_stop = 0;
        job *j = job_new(0, 0);
        j->sleep_ns = 5 * 1000 * 1000;     /* 200 units of 5 ms: 1 s at one thread */
        sink *k = calloc(1, sizeof *k);
        *k = (sink){ .j = j, .in_order = true };
        rwy_par_spec s = spec_of(j, t, &alarm_stop);
        struct itimerval it = { .it_value = { 0, 100 * 1000 } };
        setitimer(ITIMER_REAL, &it, NULL);
        double t0 = mono();
        char err[64];
        int rc = rwy_par_map(&s, emit, k, err, sizeof err);
        double took = mono() - t0;
        CHECK(rc == RWY_ESTOP && k->n > 0 && k->n < N && is_prefix(k) && took < 0.5,
              "%u threads, signal: rc %d after %zu units, %.3f s", t, rc, k->n, took);
        free(k);
        free(j);
    }
    signal(SIGALRM, SIG_DFL);
}

static void test_poll(void)
{
    for (unsigned t = 1; t <= 3; t += 2) {
        /* every unit, in order, whatever the timeouts */
        job *j = job_new(3000, 0);
        char err[256] = "";
        rwy_par_spec s = spec_of(j, t, NULL);
        rwy_par *p = rwy_par_start(&s, err, sizeof err);
        CHECK(p != NULL, "start: %s", err);
        if (!p)
            return;
        uint64_t next = 0, unit;
        void *res;
        bool ok = true;
        int rc;
        size_t waits = 0;
        while ((rc = rwy_par_poll(p, waits % 2 ? 0 : 0.001, &unit, &res, err, sizeof err)) !=
               RWY_PAR_DONE) {
            if (rc == RWY_PAR_WAIT) {
                waits++;
                continue;
            }
            if (rc != RWY_PAR_READY) {
                ok = false;
                break;
            }
            atomic_fetch_add(&j->delivered, 1);
            result *r = res;
            ok &= unit == next && r->value == value_of(unit);
            free(r->text);
            next++;
        }
        CHECK(ok && next == N && rwy_par_poll(p, 0, &unit, &res, err, sizeof err) ==
                                     RWY_PAR_DONE,
              "%u threads, poll: rc %d, %llu units", t, rc, (unsigned long long)next);
        rwy_par_finish(p);
        CHECK(states_paired(j, t) && atomic_load(&j->discarded) == 0 &&
                  atomic_load(&j->worst) <= (t < 2 ? 1 : 4 * (size_t)t + 8),
              "%u threads, poll: states or window", t);
        free(j);
        /* cancel after 10: a few more may come, then RWY_ESTOP; the rest is
         * discarded, the held one is ours */
        j = job_new(3000, 0);
        s = spec_of(j, t, NULL);
        p = rwy_par_start(&s, err, sizeof err);
        next = 0;
        ok = true;
        while ((rc = rwy_par_poll(p, -1, &unit, &res, err, sizeof err)) == RWY_PAR_READY) {
            ok &= unit == next++;
            free(((result *)res)->text);
            if (next == 10)
                rwy_par_cancel(p);
        }
        CHECK(ok && rc == RWY_ESTOP && next >= 10 && next < N &&
                  strcmp(err, rwy_strerror(RWY_ESTOP)) == 0,
              "%u threads, cancel: rc %d after %llu", t, rc, (unsigned long long)next);
        rwy_par_finish(p);
        free(j);
        /* cancel and finish straight away, results still held by the map */
        j = job_new(3000, 0);
        s = spec_of(j, t, NULL);
        p = rwy_par_start(&s, err, sizeof err);
        if (rwy_par_poll(p, -1, &unit, &res, err, sizeof err) == RWY_PAR_READY)
            free(((result *)res)->text);
        rwy_par_cancel(p);
        rwy_par_finish(p);
        CHECK(states_paired(j, t) &&
                  atomic_load(&j->started) == 1 + (unsigned long long)atomic_load(&j->discarded),
              "%u threads, finish: %llu started, %d discarded", t,
              (unsigned long long)atomic_load(&j->started), atomic_load(&j->discarded));
        free(j);
    }
}

/* The live view's estimate: replications taken from a background stream
 * as they finish are those rwy_replicate() gives, in order; the caller
 * never computes one (a background worker even with threads 1); stopping
 * mid-way returns. */
#define REPS 40
static void test_rep_stream(void)
{
    rwy_params p;
    rwy_params_default(&p);
    p.lambda_dw = 30;
    rwy_metrics want[REPS], got[REPS];
    char err[256];
    CHECK(rwy_replicate(&p, RWY_ENGINE_EVENT, 9, 0, REPS, 1, want, err, sizeof err) == 0,
          "replicate: %s", err);
    rwy_rep_stream *s = rwy_rep_stream_start(&p, RWY_ENGINE_EVENT, 9, 0, REPS, 1, err,
                                             sizeof err);
    CHECK(s != NULL, "stream: %s", err);
    size_t n = 0;
    int rc = 0, polls = 0;
    double t0 = mono();
    while (s && n < REPS && rc == 0 && mono() - t0 < 60) {
        size_t k;
        double a = mono();
        rc = rwy_rep_stream_take(s, got + n, REPS - n, &k, err, sizeof err);
        /* a take never computes: it returns at once */
        CHECK(mono() - a < 0.05, "a take waited %.3f s", mono() - a);
        n += k;
        polls++;
        struct timespec ts = { 0, 2000000 };
        nanosleep(&ts, NULL);
    }
    CHECK(n == REPS && (rc == 0 || rc == RWY_PAR_DONE), "took %zu of %d (rc %d: %s)", n, REPS, rc,
          rc ? err : "");
    size_t same = 0;
    for (size_t i = 0; i < n; i++)
        same += memcmp(&got[i], &want[i], sizeof got[i]) == 0;
    CHECK(same == REPS, "the stream's replications are rwy_replicate's: %zu of %d equal", same, REPS);
    rwy_rep_stream_stop(s);
    /* stopped early, it ends */
    s = rwy_rep_stream_start(&p, RWY_ENGINE_EVENT, 9, 0, 1000000, 1, err, sizeof err);
    double a = mono();
    rwy_rep_stream_stop(s);
    CHECK(mono() - a < 5, "stopping took %.2f s", mono() - a);
    p.horizon = INFINITY;
    CHECK(rwy_rep_stream_start(&p, RWY_ENGINE_EVENT, 9, 0, 10, 1, err, sizeof err) == NULL &&
              strstr(err, "finite horizon"), "an open horizon refused: %s", err);
    printf("rep stream: %d replications in %d takes\n", REPS, polls);
}

int main(void)
{
    test_order();
    test_rep_stream();
    test_stop_and_fail();
    test_signal_stop();
    test_poll();
    return tl_done();
}
