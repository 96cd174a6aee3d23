/* rng.h: random streams and the model's distributions, on top of GSL.
 *
 * Each replication draws from its own streams, one per source of randomness
 * (straight-in arrivals, downwind arrivals, link, message time, pilot delay),
 * seeded from (seed, replication, source).  Results therefore never depend on
 * the order replications run in, on threads, or on how one source is
 * consumed: the two engines consume message times (and, the event engine's
 * link being lazy, link draws) differently, yet see the same arrivals, and
 * a sweep sees the same ones for every mode and P_A (common random
 * numbers).
 *
 * The generator is xoshiro256** (Blackman and Vigna), wrapped as a GSL
 * generator type so that GSL's samplers draw from it.  A stream is keyed:
 * rwy_rng_key() hashes (seed, replication, source) to a 64-bit SplitMix64
 * state, bijectively in (replication, source) for one seed, and fills the
 * 256-bit state from it.  Starting a stream costs a few nanoseconds (MT19937
 * took ~4 us, a 624-word refill, per stream), any replication can be computed
 * alone, and the streams of one seed start at distinct states of a 2^256 - 1
 * period.
 */
#ifndef RWY_RNG_H
#define RWY_RNG_H

#include <gsl/gsl_rng.h>
#include <stdint.h>

#include "error.h"

typedef enum rwy_rng_source {
    RWY_RNG_SI = 0,  /* straight-in inter-arrival times */
    RWY_RNG_DW,      /* downwind inter-arrival times */
    RWY_RNG_LINK,    /* link state at 0 and up/down durations */
    RWY_RNG_TAU,     /* message transaction times */
    RWY_RNG_ETA,     /* pilot response delays */
    RWY_RNG_NSTREAMS
} rwy_rng_source;

/* The generator type. */
extern const gsl_rng_type *rwy_rng_xoshiro;

/* Turns GSL's abort-on-error handler off (every caller checks statuses)
 * and builds the samplers' tables.  Call once at start, before any thread
 * (the program and every test do). */
void rwy_lib_init(void);

/* The sources a model extension adds (wake classes of each stream, runway
 * occupancy), keyed apart from the five above (source RWY_RNG_NSTREAMS + k)
 * so that a run without the extension draws exactly as before. */
enum { RWY_RNG_X_CLASS_SI, RWY_RNG_X_CLASS_DW, RWY_RNG_X_ROT, RWY_RNG_X_N };

/* The source of a sweep's design stream (its log-uniform samples), apart
 * from every replication's. */
enum { RWY_RNG_DESIGN = 15 };

/* Sources are below this: the key stays a bijection for replications
 * below 2^60. */
#define RWY_RNG_MAX_SOURCE 16

/* The generator's name (GSL's), and the streams as sweep headers record
 * them: another generator or sampler draws other numbers, so a file of
 * one cannot be continued by the other. */
#define RWY_RNG_NAME "xoshiro256**"
#define RWY_RNG_STREAMS RWY_RNG_NAME " keyed by (seed, replication, source), Exp(1) by ziggurat"

/* Sets r (made by rwy_rng_new()) to the stream of (seed, rep, src), src <
 * RWY_RNG_MAX_SOURCE.  gsl_rng_set(r, s) keys it by s alone. */
void rwy_rng_key(gsl_rng *r, uint64_t seed, uint64_t rep, unsigned src);


/* SplitMix64's finaliser: a well-mixed 64-bit hash of x (seeds, and the
 * hash tables of the planner and the route map). */
uint64_t rwy_splitmix64(uint64_t x);

/* The Auto-ATC planner's streams (demonstrations, training, the case
 * study's scenarios) stay GSL's MT19937, seeded by rwy_rng_seed32(), as
 * they were: the planner's tests and published case study are tuned to
 * them, and its rework (real tracks) will move them once.  32-bit seeds,
 * distinct for the first 2^32 / 16 replications of a seed. */
gsl_rng *rwy_rng_new_mt(void);
unsigned long rwy_rng_seed32(uint64_t seed, uint64_t rep, rwy_rng_source src);

/* Allocates one generator, keyed by 0; NULL when out of memory. */
gsl_rng *rwy_rng_new(void);

/* Exp(1), by the ziggurat (by inversion for another generator type, or
 * before rwy_lib_init()).  Inline: the arrivals and the link draw one at
 * every step. */
typedef struct rwy_xoshiro {
    uint64_t s[4];
} rwy_xoshiro;

static inline uint64_t rwy_xoshiro_next(rwy_xoshiro *x)
{
    uint64_t *s = x->s;
    const uint64_t r1 = s[1] * 5, out = ((r1 << 7) | (r1 >> 57)) * 9;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = (s[3] << 45) | (s[3] >> 19);
    return out;
}

/* The ziggurat's layers (rng.c): accept at once when the abscissa j is
 * below k[i]; x = j w[i]. */
extern struct rwy_zig {
    uint64_t k[256];
    double w[256];
    double f[256];
    int ready;
} rwy_zig;

/* The ziggurat's rare cases (the wedge, the tail), from the word u drawn,
 * and the draw for another generator type. */
double rwy_rand_exp1_rest(const gsl_rng *r, uint64_t u);

static inline double rwy_rand_exp1(const gsl_rng *r)
{
    if (r->type != rwy_rng_xoshiro || !rwy_zig.ready)
        return rwy_rand_exp1_rest(r, 0);
    uint64_t u = rwy_xoshiro_next((rwy_xoshiro *)r->state);
    unsigned i = (unsigned)(u & 0xff);
    uint64_t j = u >> 11;
    if (j < rwy_zig.k[i])
        return (double)j * rwy_zig.w[i];
    return rwy_rand_exp1_rest(r, u);
}

/* H = shift + Exp(rate): the shifted exponential inter-arrival time. */
double rwy_rand_shifted_exp(const gsl_rng *r, double shift, double rate);

/* Gamma with the given mean and shape; 0 when mean is 0. */
double rwy_rand_gamma_mean(const gsl_rng *r, double mean, double shape);

/* A normal N(mu, sigma^2) truncated to [a, b]. */
typedef struct rwy_truncnorm {
    double mu, sigma, a, b;
    double za, zb;      /* standardised bounds */
    double pa, pb;      /* Phi(za), Phi(zb), or Q() of both when in the upper tail */
    int upper;          /* 1: pa, pb are upper-tail probabilities */
    int reject;         /* 1: draw by rejection from the normal */
    int constant;       /* sigma == 0 or a == b: always returns the value */
    double value;
} rwy_truncnorm;

/* 0, or RWY_EINVAL when [a, b] carries no probability mass in double
 * precision. */
int rwy_truncnorm_init(rwy_truncnorm *t, double mu, double sigma, double a,
                       double b);
double rwy_truncnorm_draw(const rwy_truncnorm *t, const gsl_rng *r);
double rwy_truncnorm_cdf(const rwy_truncnorm *t, double x);
double rwy_truncnorm_mean(const rwy_truncnorm *t);

#endif
