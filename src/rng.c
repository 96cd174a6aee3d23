/* rng.c: stream seeding and the model's distributions. */
#include "rng.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <math.h>

void rwy_lib_init(void)
{
    gsl_set_error_handler_off();
}

uint64_t rwy_splitmix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

/* MurmurHash3's finaliser: a bijection on 32 bits, so distinct inputs give
 * distinct seeds while neighbouring inputs give unrelated ones. */
static uint32_t fmix32(uint32_t h)
{
    h ^= h >> 16;
    h *= 0x85ebca6bU;
    h ^= h >> 13;
    h *= 0xc2b2ae35U;
    h ^= h >> 16;
    return h;
}

unsigned long rwy_rng_seed32(uint64_t seed, uint64_t rep, rwy_rng_source src)
{
    uint32_t base = (uint32_t)rwy_splitmix64(seed);
    uint32_t k = (uint32_t)(rep * RWY_RNG_NSTREAMS + (uint64_t)src);
    return fmix32(base + k);
}

unsigned long rwy_rng_seed32_extra(uint64_t seed, uint64_t rep, int k)
{
    uint64_t h = rwy_splitmix64(seed ^ rwy_splitmix64(0x5eed0000ULL + (uint64_t)k));
    return fmix32((uint32_t)rwy_splitmix64(h + rep));
}

unsigned long rwy_rng_seed32_design(uint64_t seed)
{
    return fmix32((uint32_t)rwy_splitmix64(seed) + 0xffffffffU);
}

gsl_rng *rwy_rng_new(void)
{
    return gsl_rng_alloc(gsl_rng_mt19937);
}

double rwy_rand_shifted_exp(const gsl_rng *r, double shift, double rate)
{
    return shift + gsl_ran_exponential(r, 1.0 / rate);
}

double rwy_rand_gamma_mean(const gsl_rng *r, double mean, double shape)
{
    if (mean == 0)
        return 0;
    return gsl_ran_gamma(r, shape, mean / shape);
}

int rwy_truncnorm_init(rwy_truncnorm *t, double mu, double sigma, double a,
                       double b)
{
    *t = (rwy_truncnorm){ .mu = mu, .sigma = sigma, .a = a, .b = b };
    if (!(a <= b) || !(sigma >= 0))
        return RWY_EINVAL;
    if (sigma == 0 || a == b) {
        t->constant = 1;
        t->value = sigma == 0 ? mu : a;
        return t->value >= a && t->value <= b ? 0 : RWY_EINVAL;
    }
    t->za = (a - mu) / sigma;
    t->zb = (b - mu) / sigma;
    /* In the upper tail Phi() rounds to 1; work with Q() = 1 - Phi(). */
    t->upper = t->za > 0;
    double mass;
    if (t->upper) {
        t->pa = gsl_cdf_ugaussian_Q(t->za);
        t->pb = gsl_cdf_ugaussian_Q(t->zb);
        mass = t->pa - t->pb;
    } else {
        t->pa = gsl_cdf_ugaussian_P(t->za);
        t->pb = gsl_cdf_ugaussian_P(t->zb);
        mass = t->pb - t->pa;
    }
    if (!(mass > 0) || !isfinite(mass))
        return RWY_EINVAL;
    /* Rejection from the normal is cheapest when most draws land inside
     * (the voice default keeps 97.6%); the inverse CDF serves the rest. */
    t->reject = mass >= 0.3;
    return 0;
}

double rwy_truncnorm_draw(const rwy_truncnorm *t, const gsl_rng *r)
{
    if (t->constant)
        return t->value;
    double x;
    if (t->reject) {
        do
            x = t->mu + gsl_ran_gaussian_ziggurat(r, t->sigma);
        while (x < t->a || x > t->b);
        return x;
    }
    double u = gsl_rng_uniform(r);
    double z;
    if (t->upper)
        z = gsl_cdf_ugaussian_Qinv(t->pa - u * (t->pa - t->pb));
    else
        z = gsl_cdf_ugaussian_Pinv(t->pa + u * (t->pb - t->pa));
    x = t->mu + t->sigma * z;
    /* Rounding in the inverse may step a hair outside the bounds. */
    return x < t->a ? t->a : x > t->b ? t->b : x;
}

double rwy_truncnorm_cdf(const rwy_truncnorm *t, double x)
{
    if (x < t->a)
        return 0;
    if (x >= t->b)
        return 1;
    if (t->constant)
        return x >= t->value ? 1 : 0;
    double z = (x - t->mu) / t->sigma;
    if (t->upper)
        return (t->pa - gsl_cdf_ugaussian_Q(z)) / (t->pa - t->pb);
    return (gsl_cdf_ugaussian_P(z) - t->pa) / (t->pb - t->pa);
}

double rwy_truncnorm_mean(const rwy_truncnorm *t)
{
    if (t->constant)
        return t->value;
    double mass = t->upper ? t->pa - t->pb : t->pb - t->pa;
    return t->mu +
           t->sigma * (gsl_ran_ugaussian_pdf(t->za) - gsl_ran_ugaussian_pdf(t->zb)) /
               mass;
}
