/* rng.c: stream seeding and the model's distributions. */
#include "rng.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <math.h>

static void zig_init(void);

void rwy_lib_init(void)
{
    gsl_set_error_handler_off();
    zig_init();
}

uint64_t rwy_splitmix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

/* ---- xoshiro256**, as a GSL generator -------------------------------------- */

/* The state from a SplitMix64 generator started at z, as the authors
 * advise: never all zero, since SplitMix64's outputs are a bijection of
 * its state and s[0] == 0 forces s[1] != 0. */
static void xoshiro_fill(rwy_xoshiro *x, uint64_t z)
{
    for (int i = 0; i < 4; i++)
        x->s[i] = rwy_splitmix64(z + (uint64_t)i * 0x9e3779b97f4a7c15ULL);
}

static void xoshiro_set(void *state, unsigned long seed)
{
    xoshiro_fill(state, (uint64_t)seed);
}

/* 32 bits: GSL's samplers (the ziggurat among them) take a range of
 * 2^32 as the full word. */
static unsigned long xoshiro_get(void *state)
{
    return (unsigned long)(rwy_xoshiro_next(state) >> 32);
}

/* 53 bits, the whole of a double's mantissa, in [0, 1). */
static double xoshiro_get_double(void *state)
{
    return (double)(rwy_xoshiro_next(state) >> 11) * 0x1.0p-53;
}

static const gsl_rng_type xoshiro_type = {
    .name = RWY_RNG_NAME,
    .max = 0xffffffffUL,
    .min = 0,
    .size = sizeof(rwy_xoshiro),
    .set = xoshiro_set,
    .get = xoshiro_get,
    .get_double = xoshiro_get_double,
};

const gsl_rng_type *rwy_rng_xoshiro = &xoshiro_type;

void rwy_rng_key(gsl_rng *r, uint64_t seed, uint64_t rep, unsigned src)
{
    /* splitmix64 is a bijection, so distinct (rep, src) of one seed get
     * distinct starting states; their streams are then 2^256-periodic
     * runs from unrelated points, which cannot overlap in practice */
    uint64_t base = rwy_splitmix64(seed);
    xoshiro_fill(r->state, rwy_splitmix64(base + rep * RWY_RNG_MAX_SOURCE + src));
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

gsl_rng *rwy_rng_new_mt(void)
{
    return gsl_rng_alloc(gsl_rng_mt19937);
}

gsl_rng *rwy_rng_new(void)
{
    return gsl_rng_alloc(rwy_rng_xoshiro);
}

/* ---- Exp(1) by the ziggurat ---------------------------------------------------
 *
 * Marsaglia and Tsang's 256 layers (J. Stat. Softw. 5(8), 2000), with a
 * 64-bit word split into the layer (low 8 bits) and a 53-bit abscissa (high
 * bits), so the two are independent.  Exact: a point under the layer's
 * rectangle is accepted at once (98.9%), the wedge by a uniform against the
 * density, and the tail beyond R by memorylessness (R + a fresh Exp(1)). */

#define ZIG_R 7.69711747013104972
#define ZIG_V 3.949659822581572e-3   /* each layer's area */

struct rwy_zig rwy_zig;

/* Called once from rwy_lib_init() (before any thread): the tables. */
static void zig_init(void)
{
    const double m = 0x1.0p53;
    double de = ZIG_R, te = ZIG_R;
    double q = ZIG_V / exp(-de);
    rwy_zig.k[0] = (uint64_t)(de / q * m);
    rwy_zig.k[1] = 0;
    rwy_zig.w[0] = q / m;
    rwy_zig.w[255] = de / m;
    rwy_zig.f[0] = 1;
    rwy_zig.f[255] = exp(-de);
    for (int i = 254; i >= 1; i--) {
        de = -log(ZIG_V / de + exp(-de));
        rwy_zig.k[i + 1] = (uint64_t)(de / te * m);
        te = de;
        rwy_zig.f[i] = exp(-de);
        rwy_zig.w[i] = de / m;
    }
    rwy_zig.ready = 1;
}

double rwy_rand_exp1_rest(const gsl_rng *r, uint64_t u)
{
    if (r->type != &xoshiro_type || !rwy_zig.ready)
        return -log1p(-gsl_rng_uniform(r));
    double shift = 0;
    for (;;) {
        unsigned i = (unsigned)(u & 0xff);
        uint64_t j = u >> 11;
        double x = (double)j * rwy_zig.w[i];
        if (j < rwy_zig.k[i])
            return shift + x;
        if (i == 0)
            shift += ZIG_R;   /* the tail: R + a fresh Exp(1) */
        else if (rwy_zig.f[i] + xoshiro_get_double(r->state) * (rwy_zig.f[i - 1] - rwy_zig.f[i]) <
                 exp(-x))
            return shift + x;
        u = rwy_xoshiro_next(r->state);
    }
}

double rwy_rand_shifted_exp(const gsl_rng *r, double shift, double rate)
{
    return shift + rwy_rand_exp1(r) / rate;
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
