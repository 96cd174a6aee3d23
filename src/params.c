/* params.c: defaults, the key table and checks of the model's parameters. */
#include "params.h"

#include "rng.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define FIELD(f) offsetof(rwy_params, f)

static const char *const clearance_words[] = { "paper", "message", "readback", NULL };

/* Order is the order of help text and reports: traffic, geometry,
 * communication, human, simulation; then the extensions beyond the paper
 * (at the end, so that the reports' columns of the paper's keys keep their
 * places). */
const rwy_param_key rwy_param_keys[] = {
    { .name = "lambda-si", .kind = RWY_KEY_REAL, .offset = FIELD(lambda_si),
      .lo = 0, .hi = INFINITY, .lo_open = true, .hi_open = true,
      .unit = "/h", .symbol = "Lambda_SI",
      .help = "straight-in rate of the exponential part of inter-arrival times" },
    { .name = "lambda-dw", .kind = RWY_KEY_REAL, .offset = FIELD(lambda_dw),
      .lo = 0, .hi = INFINITY, .lo_open = true, .hi_open = true,
      .unit = "/h", .symbol = "Lambda_DW",
      .help = "downwind rate of the exponential part of inter-arrival times" },
    { .name = "tsep", .kind = RWY_KEY_REAL, .offset = FIELD(tsep),
      .lo = 0, .hi = INFINITY, .lo_open = true, .hi_open = true,
      .unit = "s", .symbol = "T_sep",
      .help = "minimum separation between slots, max(T_mu, T_nu)" },
    { .name = "tbase", .kind = RWY_KEY_REAL, .offset = FIELD(tbase),
      .lo = 0, .hi = INFINITY, .lo_open = false, .hi_open = true,
      .unit = "s", .symbol = "T_base",
      .help = "duration of the 180 degree turn onto final" },
    { .name = "mode", .kind = RWY_KEY_MODE, .offset = FIELD(mode),
      .unit = "", .symbol = "mode",
      .help = "voice (tau_msg truncated normal) or datalink (tau_msg = 0)" },
    { .name = "pa", .kind = RWY_KEY_REAL, .offset = FIELD(pa),
      .lo = 0, .hi = 1, .lo_open = true, .hi_open = false,
      .unit = "", .symbol = "P_A",
      .help = "link availability (stationary up fraction)" },
    { .name = "mu-on", .kind = RWY_KEY_REAL, .offset = FIELD(mu_on),
      .lo = 0, .hi = INFINITY, .lo_open = true, .hi_open = true,
      .unit = "/s", .symbol = "mu_on",
      .help = "rate at which a down link comes back (mean outage 1/mu_on)" },
    { .name = "latency", .kind = RWY_KEY_REAL, .offset = FIELD(latency),
      .lo = 0, .hi = INFINITY, .lo_open = false, .hi_open = true,
      .unit = "s", .symbol = "eps",
      .help = "one-way link latency (constant)" },
    { .name = "tau-mean", .kind = RWY_KEY_REAL, .offset = FIELD(tau_mean),
      .lo = 0, .hi = INFINITY, .lo_open = false, .hi_open = true,
      .unit = "s", .symbol = "tau_msg mean",
      .help = "voice message time: mean of the untruncated normal" },
    { .name = "tau-sd", .kind = RWY_KEY_REAL, .offset = FIELD(tau_sd),
      .lo = 0, .hi = INFINITY, .lo_open = false, .hi_open = true,
      .unit = "s", .symbol = "tau_msg sd",
      .help = "voice message time: standard deviation (0: constant tau-mean)" },
    { .name = "tau-min", .kind = RWY_KEY_REAL, .offset = FIELD(tau_min),
      .lo = 0, .hi = INFINITY, .lo_open = false, .hi_open = true,
      .unit = "s", .symbol = "tau_msg a",
      .help = "voice message time: lower truncation bound" },
    { .name = "tau-max", .kind = RWY_KEY_REAL, .offset = FIELD(tau_max),
      .lo = 0, .hi = INFINITY, .lo_open = false, .hi_open = true,
      .unit = "s", .symbol = "tau_msg b",
      .help = "voice message time: upper truncation bound (>= tau-min)" },
    { .name = "pilot-mean", .kind = RWY_KEY_REAL, .offset = FIELD(pilot_mean),
      .lo = 0, .hi = INFINITY, .lo_open = false, .hi_open = true,
      .unit = "s", .symbol = "E[eta]",
      .help = "mean pilot response delay eta (Gamma; 0: none)" },
    { .name = "pilot-shape", .kind = RWY_KEY_REAL, .offset = FIELD(pilot_shape),
      .lo = 0, .hi = INFINITY, .lo_open = true, .hi_open = true,
      .unit = "", .symbol = "k_eta",
      .help = "Gamma shape of the pilot response delay" },
    { .name = "dt", .kind = RWY_KEY_REAL, .offset = FIELD(dt),
      .lo = 0, .hi = INFINITY, .lo_open = true, .hi_open = true,
      .unit = "s", .symbol = "dt",
      .help = "evaluation step of a holding aircraft" },
    { .name = "horizon", .kind = RWY_KEY_REAL, .offset = FIELD(horizon),
      .lo = 0, .hi = INFINITY, .lo_open = true, .hi_open = true,
      .unit = "s", .symbol = "T",
      .help = "simulated time of one replication" },
    { .name = "fleet-si", .kind = RWY_KEY_FLEET, .offset = FIELD(fleet_si),
      .unit = "", .symbol = "fleet_SI",
      .help = "straight-in wake classes: CLASS=SHARE,... of the wake table's classes "
              "(small, large, b757, heavy in the paper's) summing to 1 (none: one class, "
              "tsep apart)" },
    { .name = "fleet-dw", .kind = RWY_KEY_FLEET, .offset = FIELD(fleet_dw),
      .unit = "", .symbol = "fleet_DW",
      .help = "downwind wake classes, as fleet-si" },
    { .name = "vref", .kind = RWY_KEY_REAL, .offset = FIELD(vref),
      .lo = 0, .hi = 1000, .lo_open = true, .hi_open = false,
      .unit = "kt", .symbol = "V_ref",
      .help = "approach speed at the threshold, converting the wake table's nm to s" },
    { .name = "clearance", .kind = RWY_KEY_ENUM, .offset = FIELD(clearance),
      .unit = "", .symbol = "clearance", .words = clearance_words,
      .help = "when a clearance takes effect: paper (tau_msg only gates the link "
              "check), message (the turn waits for it) or readback (and for a "
              "read-back of its own tau_msg)" },
    { .name = "warmup", .kind = RWY_KEY_REAL, .offset = FIELD(warmup),
      .lo = 0, .hi = INFINITY, .lo_open = false, .hi_open = true,
      .unit = "s", .symbol = "T_warmup",
      .help = "steady state: the metrics count only what happens, and the downwind "
              "aircraft that enter, after it (below the horizon)" },
    { .name = "rot", .kind = RWY_KEY_PAIR, .offset = FIELD(rot),
      .lo = 0, .hi = 600, .lo_open = false, .hi_open = false,
      .unit = "s", .symbol = "T_nu",
      .help = "runway occupancy MEAN,SD of each landing: a normal truncated to MEAN "
              "+- 4 SD, not below 0 (0,0: none)" },
    { .name = "wake", .kind = RWY_KEY_WAKE, .offset = FIELD(wake),
      .unit = "", .symbol = "wake",
      .help = "the wake table a fleet's pairs are apart by: paper (its table 1: small, "
              "large, b757, heavy), or NAME=NM,...;... a row a leader, one figure in nm "
              "a trailer in the rows' order, up to 6 classes (or a scenario file's wake "
              "section, a line a row)" },
};
const size_t rwy_n_param_keys = sizeof rwy_param_keys / sizeof rwy_param_keys[0];

void rwy_params_default(rwy_params *p)
{
    *p = (rwy_params){
        .horizon = 3600.0,
        .dt = 0.1,
        .tsep = 64.0,
        .tbase = 60.0,
        /* [choice] a busy operating point below saturation:
         * beta_SI = 29.0 /h, beta_DW = 11.8 /h, beta_max = 44.3 /h */
        .lambda_si = 60.0,
        .lambda_dw = 15.0,
        .pa = 1.0,
        .mu_on = 1.0,
        .mode = RWY_MODE_VOICE,
        .latency = 0.5,
        .pilot_mean = 5.0,
        .pilot_shape = 4.0,
        .tau_mean = 4.0,
        .tau_sd = 1.0,
        .tau_min = 2.0,
        .tau_max = 7.0,
        .vref = 140.0,
        .ideal = false,
    };
    p->wake = rwy_wake_paper;
}

/* The paper's table 1 (IFR arrival-arrival separation on final, nm), as
 * [leader][trailer]: the paper prints trailers down and leaders across. */
const rwy_wake rwy_wake_paper = {
    .n = 4,
    .names = { "small", "large", "b757", "heavy" },
    .nm = {
        /* trailer: small large b757 heavy */
        { 2.5, 2.5, 2.5, 2.5 },   /* leader small */
        { 4.0, 2.5, 2.5, 2.5 },   /* leader large */
        { 5.0, 4.0, 4.0, 4.0 },   /* leader b757 */
        { 6.0, 5.0, 5.0, 4.0 },   /* leader heavy */
    },
};

bool rwy_params_has_fleet(const rwy_fleet *f)
{
    return f->n > 0;
}

bool rwy_params_any_fleet(const rwy_params *p)
{
    return p->fleet_si.n > 0 || p->fleet_dw.n > 0;
}

bool rwy_params_pairs(const rwy_params *p)
{
    return rwy_params_any_fleet(p) || p->rot[0] > 0;
}

int rwy_wake_find(const rwy_wake *w, const char *name)
{
    for (int i = 0; i < w->n; i++)
        if (strcmp(w->names[i], name) == 0)
            return i;
    return -1;
}

void rwy_wake_names(const rwy_wake *w, char *buf, size_t n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int c = 0; c < w->n && used < n; c++)
        used += (size_t)snprintf(buf + used, n - used, "%s%s", c ? ", " : "", w->names[c]);
}

int rwy_params_shares(const rwy_params *p, const rwy_fleet *f, double out[RWY_NCLASS])
{
    for (int i = 0; i < RWY_NCLASS; i++)
        out[i] = 0;
    if (f->n == 0) {
        out[0] = 1;
        return 0;
    }
    for (int i = 0; i < f->n; i++) {
        int c = rwy_wake_find(&p->wake, f->names[i]);
        if (c < 0)
            return -1;
        out[c] = f->share[i];
    }
    return 0;
}

double rwy_fleet_share(const rwy_fleet *f, const char *name)
{
    for (int i = 0; i < f->n; i++)
        if (strcmp(f->names[i], name) == 0)
            return f->share[i];
    return 0;
}

void rwy_params_mu(const rwy_params *p, double mu[RWY_NCLASS][RWY_NCLASS])
{
    bool fleet = rwy_params_any_fleet(p);
    for (int a = 0; a < RWY_NCLASS; a++)
        for (int b = 0; b < RWY_NCLASS; b++)
            mu[a][b] = !fleet                          ? p->tsep
                       : a < p->wake.n && b < p->wake.n ? p->wake.nm[a][b] / p->vref * 3600.0
                                                        : 0;
}

void rwy_params_make_ideal(rwy_params *p)
{
    p->pa = 1.0;
    p->latency = 0.0;
    p->pilot_mean = 0.0;
    p->mode = RWY_MODE_DATALINK;
    p->ideal = true;
}

double rwy_beta_from_lambda(double lambda_per_h, double tsep)
{
    return 3600.0 / (tsep + 3600.0 / lambda_per_h);
}

double rwy_lambda_from_beta(double beta_per_h, double tsep)
{
    if (!(beta_per_h > 0) || !(beta_per_h < 3600.0 / tsep))
        return NAN;
    return 3600.0 / (3600.0 / beta_per_h - tsep);
}

const char *rwy_mode_name(rwy_mode m)
{
    return m == RWY_MODE_DATALINK ? "datalink" : "voice";
}

/* E[max(c, X)] for X the occupancy normal N(m, sd^2) truncated to
 * [max(0, m - 4 sd), m + 4 sd] (the engine's draw). */
static double mean_max_rot(double c, double m, double sd)
{
    if (!(m > 0))
        return c;
    if (!(sd > 0))
        return fmax(c, m);
    double a = fmax(0, m - 4 * sd), b = m + 4 * sd;
    if (c >= b)
        return c;
    double lo = fmax(a, c);
    double za = (a - m) / sd, zb = (b - m) / sd, zl = (lo - m) / sd;
    double mass = gsl_cdf_ugaussian_P(zb) - gsl_cdf_ugaussian_P(za);
    /* E[X; X > lo] over the truncated law, and c's share below lo */
    double above = m * (gsl_cdf_ugaussian_P(zb) - gsl_cdf_ugaussian_P(zl)) +
                   sd * (gsl_ran_ugaussian_pdf(zl) - gsl_ran_ugaussian_pdf(zb));
    double below = c * (gsl_cdf_ugaussian_P(zl) - gsl_cdf_ugaussian_P(za));
    return (above + below) / mass;
}

double rwy_params_sep_mean_stream(const rwy_params *p, bool dw)
{
    double mu[RWY_NCLASS][RWY_NCLASS], w[RWY_NCLASS];
    rwy_params_mu(p, mu);
    if (rwy_params_shares(p, dw ? &p->fleet_dw : &p->fleet_si, w) != 0)
        return NAN;
    double e = 0;
    for (int a = 0; a < RWY_NCLASS; a++)
        for (int b = 0; b < RWY_NCLASS; b++)
            if (w[a] > 0 && w[b] > 0)
                e += w[a] * w[b] * mean_max_rot(mu[a][b], p->rot[0], p->rot[1]);
    return e;
}

double rwy_params_sep_mean(const rwy_params *p)
{
    return rwy_params_sep_mean_stream(p, false);
}

size_t rwy_param_key_size(int key)
{
    switch (rwy_param_keys[key].kind) {
    case RWY_KEY_MODE: return sizeof(rwy_mode);
    case RWY_KEY_ENUM: return sizeof(int);
    case RWY_KEY_FLEET: return sizeof(rwy_fleet);
    case RWY_KEY_WAKE: return sizeof(rwy_wake);
    case RWY_KEY_PAIR: return 2 * sizeof(double);
    default: return sizeof(double);
    }
}

static double *field(rwy_params *p, int key)
{
    return (double *)((char *)p + rwy_param_keys[key].offset);
}

static double field_get(const rwy_params *p, int key)
{
    return *(const double *)((const char *)p + rwy_param_keys[key].offset);
}

int rwy_param_key_find(const char *name)
{
    for (size_t i = 0; i < rwy_n_param_keys; i++) {
        const char *a = rwy_param_keys[i].name, *b = name;
        while (*a && (*a == *b || (*a == '-' && *b == '_'))) {
            a++;
            b++;
        }
        if (*a == '\0' && *b == '\0')
            return (int)i;
    }
    return -1;
}

/* Plain decimal notation only, [+-]D[.D][e[+-]D]: strtod would also take
 * leading blanks, hexadecimal and the locale's decimal point, none of
 * which any file or option of rwycap means. */
static bool decimal_syntax(const char *s)
{
    size_t digits = 0;
    s += *s == '+' || *s == '-';
    for (; *s >= '0' && *s <= '9'; s++)
        digits++;
    if (*s == '.')
        for (s++; *s >= '0' && *s <= '9'; s++)
            digits++;
    if (digits == 0)
        return false;
    if (*s == 'e' || *s == 'E') {
        s++;
        s += *s == '+' || *s == '-';
        if (!(*s >= '0' && *s <= '9'))
            return false;
        while (*s >= '0' && *s <= '9')
            s++;
    }
    return *s == '\0';
}

int rwy_parse_double(const char *text, double *out)
{
    char *end;
    if (!decimal_syntax(text))
        return RWY_EINVAL;
    errno = 0;
    double v = strtod(text, &end);
    /* an underflow is the tiny (or zero) number it gives, for the ranges to
     * judge; an overflow is no number */
    if (end == text || *end != '\0' || !isfinite(v) || (errno == ERANGE && fabs(v) > 1))
        return RWY_EINVAL;
    *out = v;
    return 0;
}

void rwy_param_key_range(int key, char *buf, size_t n)
{
    const rwy_param_key *k = &rwy_param_keys[key];
    if (k->kind == RWY_KEY_MODE) {
        snprintf(buf, n, "voice|datalink");
        return;
    }
    if (k->kind == RWY_KEY_FLEET) {
        snprintf(buf, n, "CLASS=SHARE,... summing to 1, or none");
        return;
    }
    if (k->kind == RWY_KEY_WAKE) {
        snprintf(buf, n, "paper, or NAME=NM,...;... (up to %d classes, NM in (0, 50])",
                 RWY_NCLASS);
        return;
    }
    if (k->kind == RWY_KEY_ENUM) {
        size_t used = 0;
        buf[0] = '\0';
        for (int i = 0; k->words[i]; i++)
            used += (size_t)snprintf(buf + used, used < n ? n - used : 0, "%s%s",
                                     i ? "|" : "", k->words[i]);
        return;
    }
    char lo[32], hi[32];
    rwy_format_double(k->lo, lo, sizeof lo);
    rwy_format_double(k->hi, hi, sizeof hi);
    snprintf(buf, n, "%s%c%s, %s%c", k->kind == RWY_KEY_PAIR ? "MEAN,SD each in " : "",
             k->lo_open ? '(' : '[', lo, hi, k->hi_open ? ')' : ']');
}

/* The fleet in text: 'none', or CLASS=SHARE,... separated by ',' or ';'
 * (reports write ';', which a CSV field keeps). */
/* A class name: 1 to 15 of [a-z0-9_-], not "none" or "paper". */
static bool class_name_ok(const char *t, size_t len)
{
    if (len == 0 || len >= RWY_CLASS_NAME)
        return false;
    for (size_t i = 0; i < len; i++)
        if (!((t[i] >= 'a' && t[i] <= 'z') || (t[i] >= '0' && t[i] <= '9') || t[i] == '_' ||
              t[i] == '-'))
            return false;
    return !(len == 4 && memcmp(t, "none", 4) == 0) && !(len == 5 && memcmp(t, "paper", 5) == 0);
}

static int fleet_parse(const char *text, rwy_fleet *out, char *err, size_t errlen)
{
    rwy_fleet v = { 0 };
    if (strcasecmp(text, "none") == 0) {
        *out = v;
        return 0;
    }
    char buf[256];
    if (strlen(text) >= sizeof buf) {
        snprintf(err, errlen, "'%.40s...' is too long for a fleet", text);
        return RWY_EINVAL;
    }
    snprintf(buf, sizeof buf, "%s", text);
    double sum = 0;
    char *save = NULL;
    for (char *tok = strtok_r(buf, ",;", &save); tok; tok = strtok_r(NULL, ",;", &save)) {
        char *eq = strchr(tok, '=');
        double x;
        if (!eq || !class_name_ok(tok, (size_t)(eq - tok)) ||
            rwy_parse_double(eq + 1, &x) != 0 || !(x >= 0 && x <= 1)) {
            snprintf(err, errlen, "'%s' is not a fleet; allowed CLASS=SHARE,... with "
                     "CLASS a class of the wake table (small, large, b757 or heavy in the "
                     "paper's) and SHARE in [0, 1], or none", text);
            return RWY_EINVAL;
        }
        *eq = '\0';
        for (int i = 0; i < v.n; i++)
            if (strcmp(v.names[i], tok) == 0) {
                snprintf(err, errlen, "'%s': %s twice", text, tok);
                return RWY_EINVAL;
            }
        if (v.n == RWY_NCLASS) {
            snprintf(err, errlen, "'%s': more than %d classes", text, RWY_NCLASS);
            return RWY_EINVAL;
        }
        if (x == 0)
            continue;   /* a class of no share is none of the fleet */
        snprintf(v.names[v.n], RWY_CLASS_NAME, "%s", tok);
        v.share[v.n++] = x;
        sum += x;
    }
    /* shares typed to 7 digits (thirds) are the fleet meant: scaled to 1 */
    if (!(fabs(sum - 1) <= 1e-6)) {
        snprintf(err, errlen, "'%s': the shares sum to %.10g; they must sum to 1 (within "
                 "1e-6)", text, sum);
        return RWY_EINVAL;
    }
    for (int i = 0; i < v.n; i++)
        v.share[i] /= sum;
    *out = v;
    return 0;
}

static void fleet_format(const rwy_fleet *v, char *buf, size_t n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < v->n; i++) {
        char x[32];
        rwy_format_double(v->share[i], x, sizeof x);
        used += (size_t)snprintf(buf + used, used < n ? n - used : 0, "%s%s=%s",
                                 used ? ";" : "", v->names[i], x);
    }
    if (used == 0)
        snprintf(buf, n, "none");
}

/* The wake table in text: "paper", or a row a leader, NAME=NM,NM,... with
 * one figure a trailer in the rows' order, rows apart by ';' (a scenario
 * file's [wake] section writes the same, a line a row). */
static int wake_parse(const char *text, rwy_wake *out, char *err, size_t errlen)
{
    if (strcasecmp(text, "paper") == 0) {
        *out = rwy_wake_paper;
        return 0;
    }
    char buf[1024];
    if (strlen(text) >= sizeof buf) {
        snprintf(err, errlen, "'%.40s...' is too long for a wake table", text);
        return RWY_EINVAL;
    }
    snprintf(buf, sizeof buf, "%s", text);
    rwy_wake w = { 0 };
    char *rows[RWY_NCLASS + 1], *save = NULL;
    int nr = 0;
    for (char *r = strtok_r(buf, ";", &save); r; r = strtok_r(NULL, ";", &save))
        if (nr <= RWY_NCLASS)
            rows[nr++] = r;
    if (nr == 0 || nr > RWY_NCLASS) {
        snprintf(err, errlen, "'%.60s': a wake table has 1 to %d rows NAME=NM,... apart by "
                 "';', or is paper", text, RWY_NCLASS);
        return RWY_EINVAL;
    }
    for (int i = 0; i < nr; i++) {
        char *r = rows[i];
        while (*r == ' ')
            r++;
        char *eq = strchr(r, '=');
        size_t len = eq ? (size_t)(eq - r) : 0;
        while (len > 0 && r[len - 1] == ' ')
            len--;
        if (!eq || !class_name_ok(r, len)) {
            snprintf(err, errlen, "'%.60s': row %d is not NAME=NM,... with NAME 1 to %d of "
                     "a-z, 0-9, _ and -", text, i + 1, RWY_CLASS_NAME - 1);
            return RWY_EINVAL;
        }
        memcpy(w.names[i], r, len);
        w.names[i][len] = '\0';
        for (int j = 0; j < i; j++)
            if (strcmp(w.names[j], w.names[i]) == 0) {
                snprintf(err, errlen, "'%.60s': class %s twice", text, w.names[i]);
                return RWY_EINVAL;
            }
        int nv = 0;
        char *vs = NULL;
        for (char *t = strtok_r(eq + 1, ",", &vs); t; t = strtok_r(NULL, ",", &vs)) {
            while (*t == ' ')
                t++;
            size_t tl = strlen(t);
            while (tl > 0 && t[tl - 1] == ' ')
                t[--tl] = '\0';
            double x;
            if (nv >= nr || rwy_parse_double(t, &x) != 0 || !(x > 0 && x <= 50)) {
                snprintf(err, errlen, "'%.60s': row %s needs %d separations in nm, each in "
                         "(0, 50], one a trailer in the rows' order", text, w.names[i], nr);
                return RWY_EINVAL;
            }
            w.nm[i][nv++] = x;
        }
        if (nv != nr) {
            snprintf(err, errlen, "'%.60s': row %s has %d separations; %d classes need %d",
                     text, w.names[i], nv, nr, nr);
            return RWY_EINVAL;
        }
    }
    w.n = nr;
    *out = w;
    return 0;
}

static void wake_format(const rwy_wake *w, char *buf, size_t n)
{
    if (memcmp(w, &rwy_wake_paper, sizeof *w) == 0) {
        snprintf(buf, n, "paper");
        return;
    }
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < w->n; i++) {
        used += (size_t)snprintf(buf + used, used < n ? n - used : 0, "%s%s=", i ? ";" : "",
                                 w->names[i]);
        for (int j = 0; j < w->n; j++) {
            char x[32];
            rwy_format_double(w->nm[i][j], x, sizeof x);
            used += (size_t)snprintf(buf + used, used < n ? n - used : 0, "%s%s", j ? "," : "",
                                     x);
        }
    }
}

static bool in_range(const rwy_param_key *k, double v)
{
    if (k->lo_open ? !(v > k->lo) : !(v >= k->lo))
        return false;
    if (k->hi_open ? !(v < k->hi) : !(v <= k->hi))
        return false;
    return true;
}

int rwy_param_key_set(rwy_params *p, int key, const char *text, char *err,
                      size_t errlen)
{
    if (key < 0 || (size_t)key >= rwy_n_param_keys) {
        snprintf(err, errlen, "no such scenario key");
        return RWY_EINVAL;
    }
    const rwy_param_key *k = &rwy_param_keys[key];
    char range[64];
    rwy_param_key_range(key, range, sizeof range);
    if (k->kind == RWY_KEY_MODE) {
        if (strcasecmp(text, "voice") == 0)
            p->mode = RWY_MODE_VOICE;
        else if (strcasecmp(text, "datalink") == 0)
            p->mode = RWY_MODE_DATALINK;
        else {
            snprintf(err, errlen, "'%s' is not a mode; allowed %s", text, range);
            return RWY_EINVAL;
        }
        return 0;
    }
    if (k->kind == RWY_KEY_FLEET)
        return fleet_parse(text, (rwy_fleet *)(void *)((char *)p + k->offset), err, errlen);
    if (k->kind == RWY_KEY_WAKE)
        return wake_parse(text, &p->wake, err, errlen);
    if (k->kind == RWY_KEY_ENUM) {
        for (int i = 0; k->words[i]; i++)
            if (strcasecmp(text, k->words[i]) == 0) {
                *(int *)(void *)((char *)p + k->offset) = i;
                return 0;
            }
        snprintf(err, errlen, "'%s' is not one of %s", text, range);
        return RWY_EINVAL;
    }
    if (k->kind == RWY_KEY_PAIR) {
        char a[64], b[64];
        size_t cut = strcspn(text, ",;");
        double x, y;
        if (text[cut] == '\0' || cut >= sizeof a || strlen(text + cut + 1) >= sizeof b) {
            snprintf(err, errlen, "'%s' is not MEAN,SD; allowed %s%s%s", text, range,
                     *k->unit ? " " : "", k->unit);
            return RWY_EINVAL;
        }
        memcpy(a, text, cut);
        a[cut] = '\0';
        snprintf(b, sizeof b, "%s", text + cut + 1);
        if (rwy_parse_double(a, &x) != 0 || rwy_parse_double(b, &y) != 0 || !in_range(k, x) ||
            !in_range(k, y)) {
            snprintf(err, errlen, "'%s' is not MEAN,SD in range; allowed %s%s%s", text,
                     range, *k->unit ? " " : "", k->unit);
            return RWY_EINVAL;
        }
        field(p, key)[0] = x;
        field(p, key)[1] = y;
        return 0;
    }
    double v;
    if (rwy_parse_double(text, &v) != 0) {
        snprintf(err, errlen, "'%s' is not a finite decimal number; allowed %s%s%s",
                 text, range, *k->unit ? " " : "", k->unit);
        return RWY_EINVAL;
    }
    if (!in_range(k, v)) {
        snprintf(err, errlen, "%s is out of range; allowed %s%s%s", text, range,
                 *k->unit ? " " : "", k->unit);
        return RWY_EINVAL;
    }
    *field(p, key) = v;
    return 0;
}

void rwy_param_key_format(const rwy_params *p, int key, char *buf, size_t n)
{
    const double *f = (const double *)((const char *)p + rwy_param_keys[key].offset);
    if (rwy_param_keys[key].kind == RWY_KEY_MODE) {
        snprintf(buf, n, "%s", rwy_mode_name(p->mode));
    } else if (rwy_param_keys[key].kind == RWY_KEY_ENUM) {
        int v = *(const int *)(const void *)((const char *)p + rwy_param_keys[key].offset);
        int nw = 0;
        while (rwy_param_keys[key].words[nw])
            nw++;
        snprintf(buf, n, "%s", v >= 0 && v < nw ? rwy_param_keys[key].words[v] : "?");
    } else if (rwy_param_keys[key].kind == RWY_KEY_FLEET) {
        fleet_format((const rwy_fleet *)(const void *)f, buf, n);
    } else if (rwy_param_keys[key].kind == RWY_KEY_WAKE) {
        wake_format(&p->wake, buf, n);
    } else if (rwy_param_keys[key].kind == RWY_KEY_PAIR) {
        char a[32], b[32];
        rwy_format_double(f[0], a, sizeof a);
        rwy_format_double(f[1], b, sizeof b);
        snprintf(buf, n, "%s;%s", a, b);
    } else {
        rwy_format_double(field_get(p, key), buf, n);
    }
}

static int blame(int *bad, const char *name, const char *other)
{
    if (bad) {
        bad[0] = rwy_param_key_find(name);
        bad[1] = other ? rwy_param_key_find(other) : -1;
    }
    return RWY_EINVAL;
}

double rwy_params_expected_aircraft(const rwy_params *p)
{
    double span = p->horizon + p->tbase + 2 * p->tsep;
    return span / (p->tsep + 3600.0 / p->lambda_si) +
           p->horizon / (p->tsep + 3600.0 / p->lambda_dw);
}

/* The work bounds of params.h; the key named first is the one to change. */
static int check_work(const rwy_params *p, char *err, size_t errlen, int bad[2])
{
    double mu[RWY_NCLASS][RWY_NCLASS], least = INFINITY;
    rwy_params_mu(p, mu);
    int ncls = rwy_params_any_fleet(p) ? p->wake.n : 1;
    for (int a = 0; a < ncls; a++)
        for (int b = 0; b < ncls; b++)
            least = fmin(least, mu[a][b]);
    if (least < p->tsep && p->dt * RWY_DT_PER_TSEP > least) {
        snprintf(err, errlen, "vref: %g kt makes the closest pair %g s apart; need dt "
                 "%g s <= that / %d", p->vref, least, p->dt, RWY_DT_PER_TSEP);
        return blame(bad, "vref", "dt");
    }
    if (p->dt * RWY_DT_PER_TSEP > p->tsep) {
        snprintf(err, errlen, "dt: %g s is not well below tsep %g s; need dt <= "
                 "tsep / %d (evaluations dt apart step over the schedule's open "
                 "windows, which can be narrower than dt)", p->dt, p->tsep, RWY_DT_PER_TSEP);
        return blame(bad, "dt", "tsep");
    }
    if (3600.0 / p->dt > RWY_MAX_EVALS_PER_HOUR) {
        snprintf(err, errlen, "dt: %g s means more than %g evaluations an hour of a "
                 "holding aircraft; need dt >= %g s", p->dt, RWY_MAX_EVALS_PER_HOUR,
                 3600.0 / RWY_MAX_EVALS_PER_HOUR);
        return blame(bad, "dt", NULL);
    }
    double link_rate = 2 * p->mu_on * (1 - p->pa);       /* periods a second */
    if (link_rate * 3600 > RWY_MAX_LINK_PERIODS) {
        snprintf(err, errlen, "mu-on: %g /s at P_A %g makes %.3g link periods an "
                 "hour; at most %g (at this P_A, mean outages of at least %.3g s)",
                 p->mu_on, p->pa, link_rate * 3600, RWY_MAX_LINK_PERIODS,
                 2 * 3600 * (1 - p->pa) / RWY_MAX_LINK_PERIODS);
        return blame(bad, "mu-on", "pa");
    }
    double open = p->tbase + 2 * p->tsep;                 /* slots past the horizon */
    if (!isfinite(open)) {
        snprintf(err, errlen, "tsep: tbase + 2 tsep = %g + 2 x %g s overflows", p->tbase,
                 p->tsep);
        return blame(bad, p->tbase > p->tsep ? "tbase" : "tsep", NULL);
    }
    if (!isfinite(p->horizon))
        return 0;                       /* the live view: per hour only */
    double span = p->horizon + open, n = rwy_params_expected_aircraft(p);
    if (!isfinite(span) || n > RWY_MAX_AIRCRAFT) {
        const char *who = p->tbase > p->horizon ? "tbase" : "horizon";
        snprintf(err, errlen, "%s: a replication of %g s (+ %g s of straight-in slots "
                 "past it) at these rates holds %.3g aircraft; at most %g", who,
                 p->horizon, open, n, RWY_MAX_AIRCRAFT);
        return blame(bad, who, NULL);
    }
    if (p->horizon / p->dt > RWY_MAX_EVALS) {
        snprintf(err, errlen, "horizon: %g s in steps of dt %g s is more than %g "
                 "evaluations; need horizon / dt <= %g", p->horizon, p->dt, RWY_MAX_EVALS,
                 RWY_MAX_EVALS);
        return blame(bad, "horizon", "dt");
    }
    if (link_rate * p->horizon > RWY_MAX_LINK_PERIODS) {
        /* an hour passed above: the horizon is what is long */
        snprintf(err, errlen, "horizon: %g s with mu-on %g /s at P_A %g makes %.3g link "
                 "periods; at most %g", p->horizon, p->mu_on, p->pa,
                 link_rate * p->horizon, RWY_MAX_LINK_PERIODS);
        return blame(bad, "horizon", "mu-on");
    }
    return 0;
}

int rwy_params_check(const rwy_params *p, char *err, size_t errlen, int bad[2])
{
    char range[64], val[32];
    for (size_t i = 0; i < rwy_n_param_keys; i++) {
        const rwy_param_key *k = &rwy_param_keys[i];
        if (k->kind == RWY_KEY_MODE) {
            if (p->mode != RWY_MODE_VOICE && p->mode != RWY_MODE_DATALINK) {
                snprintf(err, errlen, "mode: not voice or datalink");
                return blame(bad, k->name, NULL);
            }
            continue;
        }
        if (k->kind == RWY_KEY_FLEET) {
            const rwy_fleet *f = (const rwy_fleet *)(const void *)((const char *)p + k->offset);
            double sum = 0, shares[RWY_NCLASS];
            bool ok = f->n >= 0 && f->n <= RWY_NCLASS;
            for (int c = 0; ok && c < f->n; c++) {
                ok = f->share[c] > 0 && f->share[c] <= 1;
                sum += f->share[c];
            }
            if (!ok || (f->n > 0 && !(fabs(sum - 1) <= 1e-9))) {
                snprintf(err, errlen, "%s: shares in (0, 1] summing to 1, or none", k->name);
                return blame(bad, k->name, NULL);
            }
            if (rwy_params_shares(p, f, shares) != 0) {
                char names[RWY_NCLASS * RWY_CLASS_NAME + 16];
                rwy_wake_names(&p->wake, names, sizeof names);
                int miss = 0;
                while (miss < f->n && rwy_wake_find(&p->wake, f->names[miss]) >= 0)
                    miss++;
                snprintf(err, errlen, "%s: class '%s' is not in the wake table (%s)", k->name,
                         miss < f->n ? f->names[miss] : "?", names);
                return blame(bad, k->name, "wake");
            }
            continue;
        }
        if (k->kind == RWY_KEY_WAKE) {
            /* what the parser allows; a table from code is checked alike */
            const rwy_wake *w = &p->wake;
            bool ok = w->n >= 1 && w->n <= RWY_NCLASS;
            for (int a = 0; ok && a < w->n; a++) {
                ok = class_name_ok(w->names[a], strnlen(w->names[a], RWY_CLASS_NAME));
                for (int b = 0; ok && b < w->n; b++)
                    ok = w->nm[a][b] > 0 && w->nm[a][b] <= 50;
            }
            if (!ok) {
                snprintf(err, errlen, "wake: 1 to %d named classes, separations in (0, 50] nm",
                         RWY_NCLASS);
                return blame(bad, k->name, NULL);
            }
            continue;
        }
        if (k->kind == RWY_KEY_ENUM) {
            int v = *(const int *)(const void *)((const char *)p + k->offset), nw = 0;
            while (k->words[nw])
                nw++;
            if (v < 0 || v >= nw) {
                snprintf(err, errlen, "%s: not one of its words", k->name);
                return blame(bad, k->name, NULL);
            }
            continue;
        }
        if (k->kind == RWY_KEY_PAIR) {
            const double *f = (const double *)((const char *)p + k->offset);
            if (!in_range(k, f[0]) || !in_range(k, f[1])) {
                rwy_param_key_range((int)i, range, sizeof range);
                snprintf(err, errlen, "%s: out of range; allowed %s %s", k->name, range,
                         k->unit);
                return blame(bad, k->name, NULL);
            }
            /* MEAN 0 is none: an SD beside it would be silently dropped */
            if (f[0] == 0 && f[1] != 0) {
                snprintf(err, errlen, "%s: MEAN 0 means no occupancy, yet SD is %g; give "
                         "0,0 for none or a MEAN above 0", k->name, f[1]);
                return blame(bad, k->name, NULL);
            }
            continue;
        }
        double v = field_get(p, (int)i);
        /* An open horizon is the live view's; every batch caller checks a
         * finite one itself. */
        if (strcmp(k->name, "horizon") == 0 && isinf(v) && v > 0)
            continue;
        if (!in_range(k, v)) {
            rwy_param_key_range((int)i, range, sizeof range);
            rwy_format_double(v, val, sizeof val);
            snprintf(err, errlen, "%s: %s is out of range; allowed %s%s%s",
                     k->name, val, range, *k->unit ? " " : "", k->unit);
            return blame(bad, k->name, NULL);
        }
    }
    if (p->tau_max < p->tau_min) {
        snprintf(err, errlen,
                 "tau-max: tau-max %g is below tau-min %g; need tau-min <= "
                 "tau-max",
                 p->tau_max, p->tau_min);
        return blame(bad, "tau-max", "tau-min");
    }
    if (p->mode == RWY_MODE_VOICE && p->tau_sd == 0 &&
        (p->tau_mean < p->tau_min || p->tau_mean > p->tau_max)) {
        snprintf(err, errlen,
                 "tau-mean: tau-mean %g with tau-sd 0 lies outside [tau-min, "
                 "tau-max] = [%g, %g] s", p->tau_mean, p->tau_min, p->tau_max);
        return blame(bad, "tau-mean", "tau-min");
    }
    rwy_truncnorm tn;
    if (p->mode == RWY_MODE_VOICE &&
        rwy_truncnorm_init(&tn, p->tau_mean, p->tau_sd, p->tau_min,
                           p->tau_max) != 0) {
        snprintf(err, errlen,
                 "tau-min: [tau-min, tau-max] = [%g, %g] s holds no "
                 "probability of N(%g, %g^2); move it towards tau-mean", p->tau_min, p->tau_max,
                 p->tau_mean, p->tau_sd);
        return blame(bad, "tau-min", "tau-max");
    }
    if (p->warmup > 0 && !(p->warmup < p->horizon)) {
        snprintf(err, errlen, "warmup: %g s is not below the horizon %g s", p->warmup,
                 p->horizon);
        return blame(bad, "warmup", "horizon");
    }
    if (p->dt > p->horizon) {
        snprintf(err, errlen, "dt: dt %g is longer than the horizon %g; need "
                 "dt <= horizon", p->dt, p->horizon);
        return blame(bad, "dt", "horizon");
    }
    return check_work(p, err, errlen, bad);
}
