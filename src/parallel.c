/* parallel.c: workers filling a window of result slots, delivered in
 * order by the caller.
 *
 * Unit k lives in slot k % window.  Workers take units in increasing
 * order under the lock, compute them unlocked and mark them done; a
 * worker waits while the unit it would take is a whole window ahead of
 * the next one to deliver.  Units are taken in order, so when unit k is
 * taken every unit before it is too: stopping (no new unit taken) leaves
 * a prefix, and the first failure in unit order is the one reported. */
#include "parallel.h"

#include <math.h>
#include <pthread.h>
#include <stdalign.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define ERRLEN 512
/* the longest wait without looking at the stop flag */
#define STOP_POLL_NS (50 * 1000 * 1000L)

enum { SLOT_FREE, SLOT_BUSY, SLOT_DONE };

typedef struct slot {
    int state;
    int rc;
    uint64_t unit;
    char err[ERRLEN];
} slot;

struct rwy_par {
    rwy_par_spec s;
    size_t window, stride;       /* stride: result_size, aligned */
    slot *slots;
    unsigned char *results;
    pthread_t *tid;
    unsigned started;            /* 0: inline on the caller's thread */
    pthread_mutex_t mu;
    pthread_cond_t cv_work;      /* a unit may be taken, or quit */
    pthread_cond_t cv_done;      /* a unit is done, or a worker left */
    uint64_t next_take, next_emit;
    bool held;                   /* unit next_emit is out with the caller */
    bool cancelled, failed, quit;
    int end;                     /* 0 while running, else what polls return */
    char end_err[ERRLEN];
    void *state;                 /* inline: the caller's worker state */
    bool state_made;
};

static slot *slot_of(rwy_par *p, uint64_t k)
{
    return &p->slots[k % p->window];
}

static void *result_of(rwy_par *p, uint64_t k)
{
    return p->results + (k % p->window) * p->stride;
}

/* Stopped or cancelled: no unit is to start. */
static bool requested(const rwy_par *p)
{
    return p->cancelled || (p->s.stop && *p->s.stop);
}

/* One unit on a worker's state, made first if need be. */
static int compute(rwy_par *p, void **state, bool *made, uint64_t k, void *result,
                   char *err)
{
    err[0] = '\0';
    if (!*made && p->s.state_new) {
        int rc = p->s.state_new(p->s.ctx, state, err, ERRLEN);
        if (rc != RWY_OK)
            return rc;
    }
    *made = true;
    memset(result, 0, p->s.result_size);
    int rc = p->s.run(p->s.ctx, *state, k, result, err, ERRLEN);
    /* a positive return would read as a poll's RWY_PAR_* answer */
    return rc > 0 ? RWY_EFAIL : rc;
}

static void state_end(rwy_par *p, void *state, bool made)
{
    if (made && p->s.state_new && p->s.state_free)
        p->s.state_free(p->s.ctx, state);
}

static void *worker(void *arg)
{
    rwy_par *p = arg;
    void *state = NULL;
    bool made = false;
    pthread_mutex_lock(&p->mu);
    for (;;) {
        while (!p->quit && !p->failed && !requested(p) && p->next_take < p->s.n &&
               p->next_take >= p->next_emit + p->window)
            pthread_cond_wait(&p->cv_work, &p->mu);
        if (p->quit || p->failed || requested(p) || p->next_take >= p->s.n)
            break;
        uint64_t k = p->next_take++;
        slot *sl = slot_of(p, k);
        sl->state = SLOT_BUSY;
        sl->unit = k;
        pthread_mutex_unlock(&p->mu);
        int rc = compute(p, &state, &made, k, result_of(p, k), sl->err);
        pthread_mutex_lock(&p->mu);
        sl->rc = rc;
        sl->state = SLOT_DONE;
        if (rc != RWY_OK) {
            p->failed = true;
            pthread_cond_broadcast(&p->cv_work);
        }
        pthread_cond_broadcast(&p->cv_done);
    }
    /* the caller may be waiting for a unit nobody will take now */
    pthread_cond_broadcast(&p->cv_done);
    pthread_mutex_unlock(&p->mu);
    state_end(p, state, made);
    return NULL;
}

static void timespec_add_ns(struct timespec *t, long long ns)
{
    t->tv_sec += (time_t)(ns / 1000000000LL);
    t->tv_nsec += (long)(ns % 1000000000LL);
    if (t->tv_nsec >= 1000000000L) {
        t->tv_sec++;
        t->tv_nsec -= 1000000000L;
    }
}

static bool before(const struct timespec *a, const struct timespec *b)
{
    return a->tv_sec < b->tv_sec || (a->tv_sec == b->tv_sec && a->tv_nsec < b->tv_nsec);
}

static int par_start(const rwy_par_spec *s, rwy_par **out, char *err, size_t errlen)
{
    *out = NULL;
    if (!s->run)
        return rwy_fail(err, errlen, RWY_EINVAL, "parallel: the spec has no run function");
    rwy_par *p = calloc(1, sizeof *p);
    if (!p)
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    p->s = *s;
    unsigned threads = s->threads;
    if (threads > s->n)
        threads = (unsigned)s->n;
    if (threads < 2 && !(threads == 1 && s->background))
        threads = 0;
    p->window = threads == 0 ? 1 : s->window ? s->window : 4 * (size_t)threads + 8;
    const size_t a = alignof(max_align_t);
    p->stride = (s->result_size + a - 1) / a * a;
    p->slots = calloc(p->window, sizeof *p->slots);
    p->results = calloc(p->window, p->stride ? p->stride : 1);
    p->tid = calloc(threads ? threads : 1, sizeof *p->tid);
    pthread_condattr_t ca;
    bool attr = pthread_condattr_init(&ca) == 0;
    /* timed waits on the monotonic clock: a clock step cannot stall them */
    bool mono = attr && pthread_condattr_setclock(&ca, CLOCK_MONOTONIC) == 0;
    if (!p->slots || !p->results || !p->tid || !mono) {
        if (attr)
            pthread_condattr_destroy(&ca);
        free(p->slots);
        free(p->results);
        free(p->tid);
        free(p);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    pthread_mutex_init(&p->mu, NULL);
    pthread_cond_init(&p->cv_work, NULL);
    pthread_cond_init(&p->cv_done, &ca);
    pthread_condattr_destroy(&ca);
    /* threads are best effort: with none, the caller computes inline */
    while (p->started < threads &&
           pthread_create(&p->tid[p->started], NULL, worker, p) == 0)
        p->started++;
    if (p->started == 0)
        p->window = 1;
    *out = p;
    return RWY_OK;
}

rwy_par *rwy_par_start(const rwy_par_spec *s, char *err, size_t errlen)
{
    rwy_par *p;
    par_start(s, &p, err, errlen);
    return p;
}

/* The end of the map: what this and every later poll returns. */
static int end_with(rwy_par *p, int code, const char *msg, char *err, size_t errlen)
{
    if (!p->end) {
        p->end = code;
        snprintf(p->end_err, sizeof p->end_err, "%s", msg);
        p->quit = true;
    }
    if (p->end < 0)
        snprintf(err, errlen, "%s", p->end_err);
    return p->end;
}

/* The held result's slot goes back to the workers. */
static void release(rwy_par *p)
{
    if (!p->held)
        return;
    slot_of(p, p->next_emit)->state = SLOT_FREE;
    p->next_emit++;
    p->held = false;
    pthread_cond_broadcast(&p->cv_work);
}

/* The next unit, computed here. */
static int poll_inline(rwy_par *p, uint64_t *unit, void **result, char *err, size_t errlen)
{
    release(p);
    uint64_t k = p->next_emit;
    if (k >= p->s.n)
        return end_with(p, RWY_PAR_DONE, "", err, errlen);
    pthread_mutex_lock(&p->mu);     /* rwy_par_cancel() may come from elsewhere */
    bool stop = requested(p);
    pthread_mutex_unlock(&p->mu);
    if (stop)
        return end_with(p, RWY_ESTOP, rwy_strerror(RWY_ESTOP), err, errlen);
    slot *sl = slot_of(p, k);
    sl->unit = k;
    sl->rc = compute(p, &p->state, &p->state_made, k, result_of(p, k), sl->err);
    if (sl->rc != RWY_OK)
        return end_with(p, sl->rc, sl->err, err, errlen);
    sl->state = SLOT_DONE;
    p->held = true;
    *unit = k;
    *result = result_of(p, k);
    return RWY_PAR_READY;
}

int rwy_par_poll(rwy_par *p, double timeout_s, uint64_t *unit, void **result, char *err,
                 size_t errlen)
{
    if (p->started == 0)
        return p->end ? end_with(p, p->end, "", err, errlen)
                      : poll_inline(p, unit, result, err, errlen);
    struct timespec now, until;
    clock_gettime(CLOCK_MONOTONIC, &now);
    until = now;
    if (timeout_s > 0)   /* at most a day; a longer wait is a wait for ever */
        timespec_add_ns(&until, (long long)(fmin(timeout_s, 86400) * 1e9));
    pthread_mutex_lock(&p->mu);
    int rc;
    if (p->end) {
        rc = end_with(p, p->end, "", err, errlen);
        goto out;
    }
    release(p);
    for (;;) {
        uint64_t k = p->next_emit;
        if (k >= p->s.n) {
            rc = end_with(p, RWY_PAR_DONE, "", err, errlen);
            break;
        }
        slot *sl = slot_of(p, k);
        if (sl->state == SLOT_DONE && sl->unit == k) {
            if (sl->rc != RWY_OK) {
                rc = end_with(p, sl->rc, sl->err, err, errlen);
                break;
            }
            p->held = true;
            *unit = k;
            *result = result_of(p, k);
            rc = RWY_PAR_READY;
            break;
        }
        /* stopped, and nobody has taken unit k: the flush is complete */
        if (requested(p) && k >= p->next_take) {
            rc = end_with(p, RWY_ESTOP, rwy_strerror(RWY_ESTOP), err, errlen);
            break;
        }
        clock_gettime(CLOCK_MONOTONIC, &now);
        bool timed = timeout_s >= 0;
        if (timed && !before(&now, &until)) {
            rc = RWY_PAR_WAIT;
            break;
        }
        /* a stop set by a signal handler signals nobody: look again soon */
        struct timespec wake = now;
        timespec_add_ns(&wake, STOP_POLL_NS);
        if (timed && before(&until, &wake))
            wake = until;
        pthread_cond_timedwait(&p->cv_done, &p->mu, &wake);
    }
    if (p->end)
        pthread_cond_broadcast(&p->cv_work);
out:
    pthread_mutex_unlock(&p->mu);
    return rc;
}

void rwy_par_cancel(rwy_par *p)
{
    pthread_mutex_lock(&p->mu);
    p->cancelled = true;
    pthread_cond_broadcast(&p->cv_work);
    pthread_cond_broadcast(&p->cv_done);
    pthread_mutex_unlock(&p->mu);
}

void rwy_par_finish(rwy_par *p)
{
    if (!p)
        return;
    pthread_mutex_lock(&p->mu);
    p->quit = true;
    pthread_cond_broadcast(&p->cv_work);
    pthread_mutex_unlock(&p->mu);
    for (unsigned i = 0; i < p->started; i++)
        pthread_join(p->tid[i], NULL);
    /* alone now: the held result is the caller's, the other done ones not */
    release(p);
    for (size_t i = 0; i < p->window && p->s.discard; i++)
        if (p->slots[i].state == SLOT_DONE && p->slots[i].rc == RWY_OK)
            p->s.discard(p->s.ctx, p->results + i * p->stride);
    state_end(p, p->state, p->state_made);
    pthread_cond_destroy(&p->cv_work);
    pthread_cond_destroy(&p->cv_done);
    pthread_mutex_destroy(&p->mu);
    free(p->slots);
    free(p->results);
    free(p->tid);
    free(p);
}

int rwy_par_map(const rwy_par_spec *s, rwy_par_emit emit, void *emit_ctx, char *err,
                size_t errlen)
{
    rwy_par *p;
    int rc = par_start(s, &p, err, errlen);
    if (rc != RWY_OK)
        return rc;
    uint64_t unit;
    void *result;
    while ((rc = rwy_par_poll(p, -1, &unit, &result, err, errlen)) == RWY_PAR_READY)
        if ((rc = emit(emit_ctx, unit, result)) != 0)
            break;
    rwy_par_finish(p);
    return rc == RWY_PAR_DONE ? RWY_OK : rc;
}
