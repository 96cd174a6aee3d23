/* replicate.c: replications over threads. */
#include "replicate.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

typedef struct job {
    const rwy_params *p;
    rwy_engine_kind kind;
    uint64_t seed, first, reps;
    rwy_metrics *out;
    atomic_uint_fast64_t next;
    atomic_int failed;        /* first error code, 0 while none */
    pthread_mutex_t lock;
    char *err;
    size_t errlen;
} job;

static void job_fail(job *j, int rc, const char *msg)
{
    pthread_mutex_lock(&j->lock);
    if (atomic_load(&j->failed) == 0) {
        atomic_store(&j->failed, rc);
        snprintf(j->err, j->errlen, "%s", msg);
    }
    pthread_mutex_unlock(&j->lock);
}

static void *worker(void *arg)
{
    job *j = arg;
    char err[256];
    rwy_engine *e = rwy_engine_new(j->p, j->kind, j->seed, j->first, err,
                                   sizeof err);
    if (!e) {
        job_fail(j, RWY_EINVAL, err);
        return NULL;
    }
    for (;;) {
        uint64_t i = atomic_fetch_add(&j->next, 1);
        if (i >= j->reps || atomic_load(&j->failed) != 0)
            break;
        int rc = rwy_engine_reset(e, j->seed, j->first + i);
        if (rc == RWY_OK)
            rc = rwy_engine_advance(e, j->p->horizon);
        if (rc != RWY_OK) {
            job_fail(j, rc, rwy_strerror(rc));
            break;
        }
        rwy_engine_metrics(e, 0, j->p->horizon, &j->out[i]);
    }
    rwy_engine_free(e);
    return NULL;
}

int rwy_replicate(const rwy_params *p, rwy_engine_kind kind, uint64_t seed,
                  uint64_t first, uint64_t reps, unsigned threads,
                  rwy_metrics *out, char *err, size_t errlen)
{
    if (!isfinite(p->horizon)) {
        snprintf(err, errlen, "horizon: replications need a finite horizon");
        return RWY_EINVAL;
    }
    job j = { .p = p, .kind = kind, .seed = seed, .first = first,
              .reps = reps, .out = out, .err = err, .errlen = errlen };
    atomic_init(&j.next, 0);
    atomic_init(&j.failed, 0);
    pthread_mutex_init(&j.lock, NULL);
    if (threads < 1)
        threads = 1;
    if (threads > reps)
        threads = reps > 0 ? (unsigned)reps : 1;
    pthread_t *tid = calloc(threads, sizeof *tid);
    if (!tid) {
        pthread_mutex_destroy(&j.lock);
        snprintf(err, errlen, "%s", rwy_strerror(RWY_ENOMEM));
        return RWY_ENOMEM;
    }
    unsigned started = 0;
    /* The calling thread is a worker too; extra threads are best effort. */
    for (unsigned i = 1; i < threads; i++, started++)
        if (pthread_create(&tid[i], NULL, worker, &j) != 0)
            break;
    worker(&j);
    for (unsigned i = 1; i <= started; i++)
        pthread_join(tid[i], NULL);
    free(tid);
    pthread_mutex_destroy(&j.lock);
    return atomic_load(&j.failed);
}

int rwy_batch_summarise(const rwy_metrics *m, uint64_t reps, rwy_batch *b)
{
    *b = (rwy_batch){ .reps = reps };
    double *v = malloc((reps ? reps : 1) * 3 * sizeof *v);
    if (!v)
        return RWY_ENOMEM;
    double *thr = v, *imm = v + reps, *hold = v + 2 * reps;
    for (uint64_t i = 0; i < reps; i++) {
        b->n_si += m[i].n_si;
        b->n_downwind += m[i].n_downwind;
        b->n_merged += m[i].n_merged;
        b->n_immediate += m[i].n_immediate;
        thr[i] = m[i].throughput;
        imm[i] = m[i].immediate_fraction;
        hold[i] = m[i].mean_hold;
    }
    /* all three, even when one fails */
    int rc[3] = { rwy_stat_compute(thr, reps, &b->throughput),
                  rwy_stat_compute(imm, reps, &b->immediate),
                  rwy_stat_compute(hold, reps, &b->hold) };
    free(v);
    return rc[0] ? rc[0] : rc[1] ? rc[1] : rc[2];
}

unsigned rwy_online_cpus(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (unsigned)n : 1;
}
