/* rng.h: random streams and the model's distributions, on top of GSL.
 *
 * Each replication draws from its own streams, one per source of randomness
 * (straight-in arrivals, downwind arrivals, link, message time, pilot delay),
 * seeded from (seed, replication, source).  Results therefore never depend on
 * the order replications run in, on threads, or on how one source is
 * consumed: the two engines consume message times differently, yet see the
 * same arrivals and link, and a sweep sees the same ones for every mode and
 * P_A (common random numbers).
 *
 * The generator is GSL's MT19937, whose seed is 32 bits.  rwy_rng_seed32()
 * maps (seed, replication, source) to distinct 32-bit seeds for the first
 * 2^32 / RWY_RNG_NSTREAMS replications of a seed, so no two streams of one
 * run coincide.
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

/* Turns GSL's abort-on-error handler off; every caller checks statuses.
 * Call once at start (the program and every test do). */
void rwy_lib_init(void);

unsigned long rwy_rng_seed32(uint64_t seed, uint64_t rep, rwy_rng_source src);

/* The sources a model extension adds (wake classes of each stream, runway
 * occupancy), seeded apart from the five above so that a run without the
 * extension draws exactly as before: a hash of (seed, replication, k). */
enum { RWY_RNG_X_CLASS_SI, RWY_RNG_X_CLASS_DW, RWY_RNG_X_ROT, RWY_RNG_X_N };
unsigned long rwy_rng_seed32_extra(uint64_t seed, uint64_t rep, int k);

/* The seed of a sweep's design stream (its log-uniform samples): distinct
 * from every replication stream of the first 2^32 / RWY_RNG_NSTREAMS - 1
 * replications of the same seed. */
unsigned long rwy_rng_seed32_design(uint64_t seed);

/* SplitMix64's finaliser: a well-mixed 64-bit hash of x (seeds, and the
 * hash tables of the planner and the route map). */
uint64_t rwy_splitmix64(uint64_t x);

/* Allocates one MT19937 generator; NULL when out of memory. */
gsl_rng *rwy_rng_new(void);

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
