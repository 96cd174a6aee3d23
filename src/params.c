/* params.c: defaults, the key table and checks of the model's parameters. */
#include "params.h"

#include "pairs.h"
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
static const char *const separation_words[] = { "distance", "time", NULL };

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
      .lo = 30, .hi = 400, .lo_open = false, .hi_open = false,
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
    { .name = "rot", .kind = RWY_KEY_ROT, .offset = FIELD(rot),
      .lo = 0, .hi = 600, .lo_open = false, .hi_open = false,
      .unit = "s", .symbol = "T_nu",
      .help = "runway occupancy MEAN,SD of each landing: a normal truncated to MEAN "
              "+- 4 SD, not below 0 (0,0: none); or CLASS=MEAN:SD,... a law per class "
              "(a class not named has none)" },
    { .name = "wake", .kind = RWY_KEY_WAKE, .offset = FIELD(wake),
      .unit = "", .symbol = "wake",
      .help = "the wake table a fleet's pairs are apart by: paper (its table 1: small, "
              "large, b757, heavy), icao (Doc 4444: J, H, M, L), recat-eu (A to F), or "
              "NAME=NM,...;... a row a leader, one figure in nm (or mrs) a trailer in the "
              "rows' order, up to 6 classes, and reference=NAME for the class of a stream "
              "given no fleet (or a scenario file's wake section, a line a row)" },
    /* separation physics beyond the paper (pairs.h): the defaults change
     * nothing */
    { .name = "mrs", .kind = RWY_KEY_REAL, .offset = FIELD(mrs),
      .lo = 0, .hi = 50, .lo_open = true, .hi_open = false, .extension = true,
      .unit = "nm", .symbol = "MRS",
      .help = "minimum radar separation, for the pairs a wake table gives no wake "
              "minimum (ICAO's and RECAT-EU's)" },
    { .name = "vapp", .kind = RWY_KEY_SPEEDS, .offset = FIELD(vapp),
      .lo = 30, .hi = 400, .lo_open = false, .hi_open = false, .extension = true,
      .unit = "kt", .symbol = "v_app",
      .help = "approach airspeeds CLASS=KT,... of the wake table's classes (none: every "
              "class at vref; a class not named flies vref)" },
    { .name = "approach-path", .kind = RWY_KEY_REAL, .offset = FIELD(approach_path),
      .lo = 0, .hi = 50, .lo_open = true, .hi_open = false, .extension = true,
      .unit = "nm", .symbol = "gamma",
      .help = "common approach path from the merge point to the threshold, over which a "
              "faster leader opens the gap" },
    { .name = "headwind", .kind = RWY_KEY_REAL, .offset = FIELD(headwind),
      .lo = -50, .hi = 150, .lo_open = false, .hi_open = false, .extension = true,
      .unit = "kt", .symbol = "w",
      .help = "headwind on the common path (negative: a tailwind), leaving every "
              "class of the wake table at least 10 kt over the ground (ground speed = "
              "airspeed - headwind)" },
    { .name = "separation", .kind = RWY_KEY_ENUM, .offset = FIELD(separation),
      .unit = "", .symbol = "separation", .words = separation_words, .extension = true,
      .help = "distance (the minima are distances, flown at ground speed) or time (each "
              "wake minimum keeps its zero-wind time, as time-based separation does; the "
              "radar minimum mrs stays a distance)" },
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
        /* [choice] doc/model.md: 2.5 nm, the paper's own minimum on final;
         * 6 nm, where a 3 degree path from 2000 ft meets the final */
        .mrs = 2.5,
        .approach_path = 6.0,
    };
    p->wake = rwy_wake_paper;
}

/* The paper's table 1 (IFR arrival-arrival separation on final, nm), as
 * [leader][trailer]: the paper prints trailers down and leaders across.
 * Its reference class is large, the paper's T_sep (2.5 nm behind large). */
const rwy_wake rwy_wake_paper = {
    .n = 4,
    .ref = 1,
    .names = { "small", "large", "b757", "heavy" },
    .nm = {
        /* trailer: small large b757 heavy */
        { 2.5, 2.5, 2.5, 2.5 },   /* leader small */
        { 4.0, 2.5, 2.5, 2.5 },   /* leader large */
        { 5.0, 4.0, 4.0, 4.0 },   /* leader b757 */
        { 6.0, 5.0, 5.0, 4.0 },   /* leader heavy */
    },
};

/* ICAO Doc 4444 (PANS-ATM) 8.7.3.4, distance-based wake turbulence
 * minima on approach, with SUPER (J, the A380) leading: leaders J, H, M, L
 * as rows, trailers in the same order; 0 where there is none (the minimum
 * radar separation). */
const rwy_wake rwy_wake_icao = {
    .n = 4, .ref = 2, .names = { "J", "H", "M", "L" },
    .nm = { { 0, 6, 7, 8 }, { 0, 4, 5, 6 }, { 0, 0, 0, 5 }, { 0, 0, 0, 0 } },
};

/* EUROCONTROL RECAT-EU (edition 1.1, 2015), distance-based minima on
 * approach: A super heavy, B upper heavy, C lower heavy, D upper medium,
 * E lower medium, F light, leaders as rows; 0 where the minimum radar
 * separation applies. */
const rwy_wake rwy_wake_recat_eu = {
    .n = 6, .ref = 3, .names = { "A", "B", "C", "D", "E", "F" },
    .nm = { { 3, 4, 5, 5, 6, 8 }, { 0, 3, 4, 4, 5, 7 }, { 0, 0, 3, 3, 4, 6 },
            { 0, 0, 0, 0, 0, 5 }, { 0, 0, 0, 0, 0, 4 }, { 0, 0, 0, 0, 0, 3 } },
};

static const struct {
    const char *name;
    const rwy_wake *w;
} wake_presets[] = {
    { "paper", &rwy_wake_paper },
    { "icao", &rwy_wake_icao },
    { "recat-eu", &rwy_wake_recat_eu },
};
#define N_PRESETS (sizeof wake_presets / sizeof wake_presets[0])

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
    return rwy_params_any_fleet(p) || p->rot.mean > 0 || p->rot.n > 0;
}

bool rwy_params_extended(const rwy_params *p)
{
    if (rwy_params_pairs(p))
        return true;
    for (size_t k = 0; k < rwy_n_param_keys; k++)
        if (rwy_param_keys[k].extension && rwy_param_key_listed(p, (int)k))
            return true;
    return false;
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

double rwy_fleet_share(const rwy_fleet *f, const char *name)
{
    for (int i = 0; i < f->n; i++)
        if (strcmp(f->names[i], name) == 0)
            return f->share[i];
    return 0;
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

size_t rwy_param_key_size(int key)
{
    switch (rwy_param_keys[key].kind) {
    case RWY_KEY_MODE: return sizeof(rwy_mode);
    case RWY_KEY_ENUM: return sizeof(int);
    case RWY_KEY_FLEET: return sizeof(rwy_fleet);
    case RWY_KEY_WAKE: return sizeof(rwy_wake);
    case RWY_KEY_ROT: return sizeof(rwy_rot);
    case RWY_KEY_SPEEDS: return sizeof(rwy_speeds);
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

/* A real key's interval: "(0, 1]". */
static void interval(const rwy_param_key *k, char *buf, size_t n)
{
    char lo[32], hi[32];
    rwy_format_double(k->lo, lo, sizeof lo);
    rwy_format_double(k->hi, hi, sizeof hi);
    snprintf(buf, n, "%c%s, %s%c", k->lo_open ? '(' : '[', lo, hi, k->hi_open ? ')' : ']');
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
        snprintf(buf, n, "paper|icao|recat-eu, or NAME=NM,...;... (up to %d classes, NM "
                 "in (0, 50] or mrs)", RWY_NCLASS);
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
    char iv[80];
    interval(k, iv, sizeof iv);
    snprintf(buf, n, "%s%s%s",
             k->kind == RWY_KEY_ROT      ? "MEAN,SD (or CLASS=MEAN:SD,...) each in "
             : k->kind == RWY_KEY_SPEEDS ? "CLASS=KT,... each in "
                                         : "",
             iv, k->kind == RWY_KEY_SPEEDS ? ", or none" : "");
}

/* Words that name a table or a row, never a class. */
static const char *const reserved_names[] = { "none", "paper", "icao", "recat-eu", "reference",
                                              "mrs", NULL };

/* A class name: 1 to 15 of [A-Za-z0-9_-], none of the reserved words. */
static bool class_name_ok(const char *t, size_t len)
{
    if (len == 0 || len >= RWY_CLASS_NAME)
        return false;
    for (size_t i = 0; i < len; i++)
        if (!((t[i] >= 'a' && t[i] <= 'z') || (t[i] >= 'A' && t[i] <= 'Z') ||
              (t[i] >= '0' && t[i] <= '9') || t[i] == '_' || t[i] == '-'))
            return false;
    for (const char *const *r = reserved_names; *r; r++)
        if (strlen(*r) == len && strncasecmp(t, *r, len) == 0)
            return false;
    return true;
}

/* Classes by name, each with one value or two (V or V:W, W 0 when left
 * out), the items apart by ',' or ';' (reports write ';', which a CSV
 * field keeps): the syntax, the names and the numbers; ranges are the
 * caller's.  0; CL_SYNTAX (bad names the item), CL_TWICE (a class twice,
 * bad names it), CL_MANY (more than RWY_NCLASS), CL_LONG. */
typedef struct classlist {
    int n;
    char names[RWY_NCLASS][RWY_CLASS_NAME];
    double v[RWY_NCLASS], w[RWY_NCLASS];
} classlist;
enum { CL_SYNTAX = 1, CL_TWICE, CL_MANY, CL_LONG };

static int classlist_parse(const char *text, bool two, classlist *out, char *bad, size_t badlen)
{
    *out = (classlist){ 0 };
    char buf[256];
    if (strlen(text) >= sizeof buf)
        return CL_LONG;
    snprintf(buf, sizeof buf, "%s", text);
    /* strsep, not strtok: an empty item ("a=1,,b=2") is a mistake, not
     * nothing */
    for (char *rest = buf, *tok; (tok = strsep(&rest, ",;")) != NULL;) {
        snprintf(bad, badlen, "%s", tok);
        char *eq = strchr(tok, '=');
        if (!eq || !class_name_ok(tok, (size_t)(eq - tok)))
            return CL_SYNTAX;
        *eq = '\0';
        char *colon = two ? strchr(eq + 1, ':') : NULL;
        if (colon)
            *colon = '\0';
        double v, w = 0;
        if (rwy_parse_double(eq + 1, &v) != 0 || (colon && rwy_parse_double(colon + 1, &w) != 0))
            return CL_SYNTAX;
        for (int i = 0; i < out->n; i++)
            if (strcmp(out->names[i], tok) == 0) {
                snprintf(bad, badlen, "%s", tok);
                return CL_TWICE;
            }
        if (out->n == RWY_NCLASS)
            return CL_MANY;
        snprintf(out->names[out->n], RWY_CLASS_NAME, "%s", tok);
        out->v[out->n] = v == 0 ? 0 : v;   /* -0 is 0 */
        out->w[out->n++] = w == 0 ? 0 : w;
    }
    return 0;
}

/* The error of classlist_parse's rc for a value of what kind ("a fleet"),
 * whose form is `form`. */
static int classlist_fail(int rc, const char *text, const char *bad, const char *what,
                          const char *form, char *err, size_t errlen)
{
    if (rc == CL_LONG)
        snprintf(err, errlen, "'%.40s...' is too long for %s", text, what);
    else if (rc == CL_TWICE)
        snprintf(err, errlen, "'%s': %s twice", text, bad);
    else if (rc == CL_MANY)
        snprintf(err, errlen, "'%s': more than %d classes", text, RWY_NCLASS);
    else
        snprintf(err, errlen, "'%s' is not %s; allowed %s", text, what, form);
    return RWY_EINVAL;
}

static const char fleet_form[] =
    "CLASS=SHARE,... with CLASS a class of the wake table (small, large, b757 or heavy in "
    "the paper's; a name 1 to 15 of A-Z, a-z, 0-9, _ and -) and SHARE in [0, 1], or none";

/* The fleet in text: 'none', or CLASS=SHARE,... */
static int fleet_parse(const char *text, rwy_fleet *out, char *err, size_t errlen)
{
    rwy_fleet v = { 0 };
    if (strcasecmp(text, "none") == 0) {
        *out = v;
        return 0;
    }
    classlist l;
    char bad[64];
    int rc = classlist_parse(text, false, &l, bad, sizeof bad);
    for (int i = 0; rc == 0 && i < l.n; i++)
        if (!(l.v[i] >= 0 && l.v[i] <= 1))
            rc = CL_SYNTAX;
    if (rc != 0)
        return classlist_fail(rc, text, bad, "a fleet", fleet_form, err, errlen);
    double sum = 0;
    for (int i = 0; i < l.n; i++) {
        if (l.v[i] == 0)
            continue;   /* a class of no share is none of the fleet */
        snprintf(v.names[v.n], RWY_CLASS_NAME, "%s", l.names[i]);
        v.share[v.n++] = l.v[i];
        sum += l.v[i];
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

/* NAME=X[:Y] items apart by ';' into buf, X, Y their shortest forms. */
static void classes_format(int n, const char names[][RWY_CLASS_NAME], const double *v,
                           const double *w, char *buf, size_t len)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < n; i++) {
        char x[32], y[32] = "";
        rwy_format_double(v[i], x, sizeof x);
        if (w)
            rwy_format_double(w[i], y, sizeof y);
        used += (size_t)snprintf(buf + used, used < len ? len - used : 0, "%s%s=%s%s%s",
                                 i ? ";" : "", names[i], x, w ? ":" : "", y);
    }
    if (used == 0)
        snprintf(buf, len, "none");
}

static void fleet_format(const rwy_fleet *v, char *buf, size_t n)
{
    classes_format(v->n, v->names, v->share, NULL, buf, n);
}

static bool in_range(const rwy_param_key *k, double v)
{
    if (k->lo_open ? !(v > k->lo) : !(v >= k->lo))
        return false;
    if (k->hi_open ? !(v < k->hi) : !(v <= k->hi))
        return false;
    return true;
}

/* Approach speeds: 'none', or CLASS=KT,... */
static int speeds_parse(const rwy_param_key *k, const char *text, rwy_speeds *out, char *err,
                        size_t errlen)
{
    rwy_speeds v = { 0 };
    if (strcasecmp(text, "none") == 0) {
        *out = v;
        return 0;
    }
    classlist l;
    char bad[64], range[96];
    int rc = classlist_parse(text, false, &l, bad, sizeof bad);
    for (int i = 0; rc == 0 && i < l.n; i++)
        if (!in_range(k, l.v[i]))
            rc = CL_SYNTAX;
    rwy_param_key_range((int)(k - rwy_param_keys), range, sizeof range);
    if (rc != 0) {
        char form[160];
        snprintf(form, sizeof form, "%s kt, CLASS a class of the wake table", range);
        return classlist_fail(rc, text, bad, "approach speeds", form, err, errlen);
    }
    v.n = l.n;
    memcpy(v.names, l.names, sizeof v.names);
    memcpy(v.kt, l.v, sizeof v.kt);
    *out = v;
    return 0;
}

/* Occupancy: MEAN,SD for every landing, or CLASS=MEAN:SD,... a law per
 * class (MEAN 0 none; an SD beside it would be silently dropped). */
static int rot_parse(const rwy_param_key *k, const char *text, rwy_rot *out, char *err,
                     size_t errlen)
{
    char range[96], unit[8], iv[80];
    rwy_param_key_range((int)(k - rwy_param_keys), range, sizeof range);
    interval(k, iv, sizeof iv);
    snprintf(unit, sizeof unit, " %s", k->unit);
    rwy_rot v = { 0 };
    if (strchr(text, '=')) {
        classlist l;
        char bad[64];
        int rc = classlist_parse(text, true, &l, bad, sizeof bad);
        for (int i = 0; rc == 0 && i < l.n; i++)
            if (!in_range(k, l.v[i]) || !in_range(k, l.w[i]) || (l.v[i] == 0 && l.w[i] != 0))
                rc = CL_SYNTAX;
        if (rc != 0) {
            char form[200];
            snprintf(form, sizeof form, "CLASS=MEAN:SD,... with MEAN and SD in %s s (MEAN 0 "
                     "none, with SD 0)", iv);
            return classlist_fail(rc, text, bad, "occupancy by class", form, err, errlen);
        }
        v.n = l.n;
        memcpy(v.names, l.names, sizeof v.names);
        memcpy(v.cmean, l.v, sizeof v.cmean);
        memcpy(v.csd, l.w, sizeof v.csd);
        *out = v;
        return 0;
    }
    char a[64], b[64];
    size_t cut = strcspn(text, ",;");
    if (text[cut] == '\0' || cut >= sizeof a || strlen(text + cut + 1) >= sizeof b) {
        snprintf(err, errlen, "'%s' is not MEAN,SD; allowed %s%s", text, range, unit);
        return RWY_EINVAL;
    }
    memcpy(a, text, cut);
    a[cut] = '\0';
    snprintf(b, sizeof b, "%s", text + cut + 1);
    if (rwy_parse_double(a, &v.mean) != 0 || rwy_parse_double(b, &v.sd) != 0 ||
        !in_range(k, v.mean) || !in_range(k, v.sd)) {
        snprintf(err, errlen, "'%s' is not MEAN,SD in range; allowed %s%s", text, range, unit);
        return RWY_EINVAL;
    }
    v.mean = v.mean == 0 ? 0 : v.mean;   /* -0 is 0 */
    v.sd = v.sd == 0 ? 0 : v.sd;
    *out = v;
    return 0;
}

static void rot_format(const rwy_rot *r, char *buf, size_t n)
{
    if (r->n > 0) {
        classes_format(r->n, r->names, r->cmean, r->csd, buf, n);
        return;
    }
    char a[32], b[32];
    rwy_format_double(r->mean, a, sizeof a);
    rwy_format_double(r->sd, b, sizeof b);
    snprintf(buf, n, "%s;%s", a, b);
}

/* One row of a wake table's text: NAME=NM,... into w's row i (nr the rows
 * of the table), or reference=NAME into *ref.  0, or RWY_EINVAL. */
static int wake_row(const char *text, char *r, int i, int nr, rwy_wake *w, char *ref,
                    char *err, size_t errlen)
{
    while (*r == ' ')
        r++;
    char *eq = strchr(r, '=');
    size_t len = eq ? (size_t)(eq - r) : 0;
    while (len > 0 && r[len - 1] == ' ')
        len--;
    if (eq && len == 9 && strncasecmp(r, "reference", 9) == 0) {
        char *name = eq + 1;
        name += strspn(name, " ");
        size_t nl = strlen(name);
        while (nl > 0 && name[nl - 1] == ' ')
            name[--nl] = '\0';
        if (!class_name_ok(name, nl)) {
            snprintf(err, errlen, "'%.60s': reference=%s is not a class name", text, name);
            return RWY_EINVAL;
        }
        snprintf(ref, RWY_CLASS_NAME, "%s", name);
        return 0;
    }
    if (!eq || !class_name_ok(r, len)) {
        snprintf(err, errlen, "'%.60s': row %d is not NAME=NM,... with NAME 1 to %d of "
                 "A-Z, a-z, 0-9, _ and -, not none, paper, icao, recat-eu, reference or mrs "
                 "(or reference=NAME)", text, i + 1, RWY_CLASS_NAME - 1);
        return RWY_EINVAL;
    }
    memcpy(w->names[i], r, len);
    w->names[i][len] = '\0';
    for (int j = 0; j < i; j++)
        if (strcmp(w->names[j], w->names[i]) == 0) {
            snprintf(err, errlen, "'%.60s': class %s twice", text, w->names[i]);
            return RWY_EINVAL;
        }
    int nv = 0;
    /* every cell, an empty one too (refused: it would shift the others) */
    for (char *rest = eq + 1, *t; (t = strsep(&rest, ",")) != NULL;) {
        while (*t == ' ')
            t++;
        size_t tl = strlen(t);
        while (tl > 0 && t[tl - 1] == ' ')
            t[--tl] = '\0';
        double x;
        bool mrs = strcasecmp(t, "mrs") == 0;
        if (nv >= nr || (!mrs && (rwy_parse_double(t, &x) != 0 || !(x > 0 && x <= 50)))) {
            snprintf(err, errlen, "'%.60s': row %s needs %d separations in nm, each in "
                     "(0, 50] or mrs, one a trailer in the rows' order", text, w->names[i], nr);
            return RWY_EINVAL;
        }
        w->nm[i][nv++] = mrs ? 0 : x;
    }
    if (nv != nr) {
        snprintf(err, errlen, "'%.60s': row %s has %d separations; %d classes need %d",
                 text, w->names[i], nv, nr, nr);
        return RWY_EINVAL;
    }
    return 0;
}

/* The wake table in text: a preset's name, or a row a leader, NAME=NM,...
 * with one figure a trailer in the rows' order (mrs: the minimum radar
 * separation), rows apart by ';', and a reference=NAME row (a scenario
 * file's [wake] section writes the same, a line a row). */
static int wake_parse(const char *text, rwy_wake *out, char *err, size_t errlen)
{
    for (size_t i = 0; i < N_PRESETS; i++)
        if (strcasecmp(text, wake_presets[i].name) == 0) {
            *out = *wake_presets[i].w;
            return 0;
        }
    char buf[1024];
    if (strlen(text) >= sizeof buf) {
        snprintf(err, errlen, "'%.40s...' is too long for a wake table", text);
        return RWY_EINVAL;
    }
    snprintf(buf, sizeof buf, "%s", text);
    rwy_wake w = { .ref = -1 };
    char *rows[RWY_NCLASS + 2], ref[RWY_CLASS_NAME] = "";
    int nr = 0, nref = 0;
    for (char *rest = buf, *r; (r = strsep(&rest, ";")) != NULL;) {
        const char *t = r + strspn(r, " ");
        if (!*t) {
            snprintf(err, errlen, "'%.60s': an empty row (two ';' together, or one at an end)",
                     text);
            return RWY_EINVAL;
        }
        bool is_ref = strncasecmp(t, "reference", 9) == 0 && t[9 + strspn(t + 9, " ")] == '=';
        nref += is_ref;
        if (nr <= RWY_NCLASS + 1)
            rows[nr++] = r;
    }
    if (nr - nref == 0 || nr - nref > RWY_NCLASS || nref > 1) {
        snprintf(err, errlen, nref > 1 ? "'%.60s': more than one reference row"
                                       : "'%.60s': a wake table has 1 to %d rows NAME=NM,... "
                                         "apart by ';', or is paper, icao or recat-eu",
                 text, RWY_NCLASS);
        return RWY_EINVAL;
    }
    for (int i = 0, row = 0; i < nr; i++) {
        if (wake_row(text, rows[i], row, nr - nref, &w, ref, err, errlen) != 0)
            return RWY_EINVAL;
        const char *t = rows[i] + strspn(rows[i], " ");
        row += !(strncasecmp(t, "reference", 9) == 0 && t[9 + strspn(t + 9, " ")] == '=');
    }
    w.n = nr - nref;
    if (ref[0] && (w.ref = rwy_wake_find(&w, ref)) < 0) {
        char names[RWY_NCLASS * RWY_CLASS_NAME + 16];
        rwy_wake_names(&w, names, sizeof names);
        snprintf(err, errlen, "'%.60s': reference=%s is not one of its classes (%s)", text, ref,
                 names);
        return RWY_EINVAL;
    }
    *out = w;
    return 0;
}

static void wake_format(const rwy_wake *w, char *buf, size_t n)
{
    for (size_t i = 0; i < N_PRESETS; i++)
        if (memcmp(w, wake_presets[i].w, sizeof *w) == 0) {
            snprintf(buf, n, "%s", wake_presets[i].name);
            return;
        }
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < w->n; i++) {
        used += (size_t)snprintf(buf + used, used < n ? n - used : 0, "%s%s=", i ? ";" : "",
                                 w->names[i]);
        for (int j = 0; j < w->n; j++) {
            char x[32];
            if (w->nm[i][j] > 0)
                rwy_format_double(w->nm[i][j], x, sizeof x);
            else
                snprintf(x, sizeof x, "mrs");
            used += (size_t)snprintf(buf + used, used < n ? n - used : 0, "%s%s", j ? "," : "",
                                     x);
        }
    }
    if (w->ref >= 0 && w->ref < w->n)
        snprintf(buf + used, used < n ? n - used : 0, ";reference=%s", w->names[w->ref]);
}

int rwy_param_key_set(rwy_params *p, int key, const char *text, char *err,
                      size_t errlen)
{
    if (key < 0 || (size_t)key >= rwy_n_param_keys) {
        snprintf(err, errlen, "no such scenario key");
        return RWY_EINVAL;
    }
    const rwy_param_key *k = &rwy_param_keys[key];
    void *f = (char *)p + k->offset;
    char range[96];
    rwy_param_key_range(key, range, sizeof range);
    switch (k->kind) {
    case RWY_KEY_MODE:
        if (strcasecmp(text, "voice") == 0)
            p->mode = RWY_MODE_VOICE;
        else if (strcasecmp(text, "datalink") == 0)
            p->mode = RWY_MODE_DATALINK;
        else {
            snprintf(err, errlen, "'%s' is not a mode; allowed %s", text, range);
            return RWY_EINVAL;
        }
        return 0;
    case RWY_KEY_FLEET: return fleet_parse(text, f, err, errlen);
    case RWY_KEY_WAKE: return wake_parse(text, f, err, errlen);
    case RWY_KEY_ROT: return rot_parse(k, text, f, err, errlen);
    case RWY_KEY_SPEEDS: return speeds_parse(k, text, f, err, errlen);
    case RWY_KEY_ENUM:
        for (int i = 0; k->words[i]; i++)
            if (strcasecmp(text, k->words[i]) == 0) {
                *(int *)f = i;
                return 0;
            }
        snprintf(err, errlen, "'%s' is not one of %s", text, range);
        return RWY_EINVAL;
    case RWY_KEY_REAL:
        break;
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
    *field(p, key) = v == 0 ? 0 : v;   /* -0 is 0, in every listing too */
    return 0;
}

void rwy_param_key_format(const rwy_params *p, int key, char *buf, size_t n)
{
    const rwy_param_key *k = &rwy_param_keys[key];
    const void *f = (const char *)p + k->offset;
    switch (k->kind) {
    case RWY_KEY_MODE: snprintf(buf, n, "%s", rwy_mode_name(p->mode)); break;
    case RWY_KEY_ENUM: {
        int v = *(const int *)f, nw = 0;
        while (k->words[nw])
            nw++;
        snprintf(buf, n, "%s", v >= 0 && v < nw ? k->words[v] : "?");
        break;
    }
    case RWY_KEY_FLEET: fleet_format(f, buf, n); break;
    case RWY_KEY_WAKE: wake_format(f, buf, n); break;
    case RWY_KEY_ROT: rot_format(f, buf, n); break;
    case RWY_KEY_SPEEDS: {
        const rwy_speeds *v = f;
        classes_format(v->n, v->names, v->kt, NULL, buf, n);
        break;
    }
    case RWY_KEY_REAL: rwy_format_double(field_get(p, key), buf, n); break;
    }
}

bool rwy_param_key_is_default(const rwy_params *p, int key)
{
    rwy_params d;
    rwy_params_default(&d);
    char a[RWY_KEY_TEXT], b[RWY_KEY_TEXT];
    rwy_param_key_format(p, key, a, sizeof a);
    rwy_param_key_format(&d, key, b, sizeof b);
    return strcmp(a, b) == 0;
}

bool rwy_param_key_listed(const rwy_params *p, int key)
{
    return !rwy_param_keys[key].extension || !rwy_param_key_is_default(p, key);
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
    /* straight-in slots run as far past the horizon as the engine draws
     * them: T_base + 2 T_sep, or with the pairs their widest and the
     * latest a downwind slot lies after its merge */
    double span = p->horizon + p->tbase + 2 * p->tsep;
    if (rwy_params_pairs(p) || rwy_params_extended(p)) {
        rwy_pairs q;
        if (rwy_pairs_init(&q, p) == 0)
            span = p->horizon + p->tbase + 2 * rwy_pairs_widest(&q) + rwy_pairs_lead(&q);
    }
    return span / (rwy_params_sep_mean_stream(p, false) + 3600.0 / p->lambda_si) +
           p->horizon / (rwy_params_sep_mean_stream(p, true) + 3600.0 / p->lambda_dw);
}

/* The work bounds of params.h; the key named first is the one to change. */
static int check_work(const rwy_params *p, char *err, size_t errlen, int bad[2])
{
    rwy_pairs q;
    (void)rwy_pairs_init(&q, p);   /* the relations were checked */
    double least = rwy_pairs_least(&q);
    if (least < p->tsep && p->dt * RWY_DT_PER_TSEP > least) {
        snprintf(err, errlen, "dt: %g s is not well below the closest pair's %g s (of the "
                 "wake table at the approach speeds); need dt <= that / %d", p->dt, least,
                 RWY_DT_PER_TSEP);
        return blame(bad, "dt", rwy_params_any_fleet(p) ? "vref" : "headwind");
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

/* Classes named by a key (what) must be in the table, and then only with
 * a fleet to fly them; 0, or -1 with why. */
static int check_names(const rwy_params *p, const char *what, int n,
                       const char names[][RWY_CLASS_NAME], char *err, size_t errlen)
{
    char list[RWY_NCLASS * RWY_CLASS_NAME + 16];
    rwy_wake_names(&p->wake, list, sizeof list);
    for (int i = 0; i < n; i++)
        if (rwy_wake_find(&p->wake, names[i]) < 0) {
            snprintf(err, errlen, "%s: class '%s' is not in the wake table (%s; names are "
                     "case-sensitive)", what, names[i], list);
            return -1;
        }
    if (n > 0 && !rwy_params_any_fleet(p) && strncmp(what, "fleet", 5) != 0) {
        snprintf(err, errlen, "%s: names classes, which land only with a fleet (--fleet, "
                 "--fleet-si or --fleet-dw)", what);
        return -1;
    }
    return 0;
}

/* The occupancy key: ranges, and MEAN 0 is none (an SD beside it would be
 * silently dropped). */
static int check_rot(const rwy_params *p, const rwy_param_key *k, char *err, size_t errlen)
{
    const rwy_rot *r = &p->rot;
    char range[96];
    rwy_param_key_range((int)(k - rwy_param_keys), range, sizeof range);
    bool ok = in_range(k, r->mean) && in_range(k, r->sd) && r->n >= 0 && r->n <= RWY_NCLASS &&
              !(r->n > 0 && (r->mean != 0 || r->sd != 0));
    for (int c = 0; ok && c < r->n; c++)
        ok = in_range(k, r->cmean[c]) && in_range(k, r->csd[c]) &&
             !(r->cmean[c] == 0 && r->csd[c] != 0);
    if (!ok) {
        snprintf(err, errlen, "%s: out of range; allowed %s %s", k->name, range, k->unit);
        return -1;
    }
    if (r->mean == 0 && r->sd != 0) {
        snprintf(err, errlen, "%s: MEAN 0 means no occupancy, yet SD is %g; give "
                 "0,0 for none or a MEAN above 0", k->name, r->sd);
        return -1;
    }
    return check_names(p, k->name, r->n, r->names, err, errlen);
}

/* Relations of the separation physics: ground speeds above 0, and a
 * reference class for a stream without a fleet beside one that has. */
static int check_pairs(const rwy_params *p, char *err, size_t errlen, int bad[2])
{
    bool fleet = rwy_params_any_fleet(p);
    for (int c = 0; c < (fleet ? p->wake.n : 1); c++) {
        double v = p->vref;
        bool own = false;
        for (int i = 0; fleet && i < p->vapp.n; i++)
            if (strcmp(p->vapp.names[i], p->wake.names[c]) == 0) {
                v = p->vapp.kt[i];
                own = true;
            }
        if (!(v - p->headwind >= RWY_MIN_GROUND_SPEED)) {
            char who[64];
            if (fleet)
                snprintf(who, sizeof who, "%s (%g kt%s)", p->wake.names[c], v, own ? "" : ", vref");
            else
                snprintf(who, sizeof who, "vref (%g kt)", v);
            snprintf(err, errlen, "headwind: %g kt leaves %s %g kt over the ground; every class "
                     "of the wake table needs at least %g kt (ground speed = airspeed - "
                     "headwind)", p->headwind, who, v - p->headwind, RWY_MIN_GROUND_SPEED);
            return blame(bad, "headwind", fleet && own ? "vapp" : "vref");
        }
    }
    bool si = p->fleet_si.n > 0, dw = p->fleet_dw.n > 0;
    if (si != dw && p->wake.ref < 0) {
        snprintf(err, errlen, "%s: the wake table names no reference class for the %s "
                 "stream, which has no fleet; give %s too, or a reference=CLASS row in the "
                 "table", si ? "fleet-si" : "fleet-dw", si ? "downwind" : "straight-in",
                 si ? "--fleet-dw" : "--fleet-si");
        return blame(bad, si ? "fleet-si" : "fleet-dw", "wake");
    }
    return 0;
}

static int check_fields(const rwy_params *p, char *err, size_t errlen, int bad[2])
{
    char range[96], val[32];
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
            double sum = 0;
            bool ok = f->n >= 0 && f->n <= RWY_NCLASS;
            for (int c = 0; ok && c < f->n; c++) {
                ok = f->share[c] > 0 && f->share[c] <= 1;
                sum += f->share[c];
            }
            if (!ok || (f->n > 0 && !(fabs(sum - 1) <= 1e-9))) {
                snprintf(err, errlen, "%s: shares in (0, 1] summing to 1, or none", k->name);
                return blame(bad, k->name, NULL);
            }
            if (check_names(p, k->name, f->n, f->names, err, errlen) != 0)
                return blame(bad, k->name, "wake");
            continue;
        }
        if (k->kind == RWY_KEY_WAKE) {
            /* what the parser allows; a table from code is checked alike */
            const rwy_wake *w = &p->wake;
            bool ok = w->n >= 1 && w->n <= RWY_NCLASS && w->ref >= -1 && w->ref < w->n;
            for (int a = 0; ok && a < w->n; a++) {
                ok = class_name_ok(w->names[a], strnlen(w->names[a], RWY_CLASS_NAME));
                for (int b = 0; ok && b < w->n; b++)
                    ok = w->nm[a][b] >= 0 && w->nm[a][b] <= 50;
            }
            if (!ok) {
                snprintf(err, errlen, "wake: 1 to %d named classes, separations in (0, 50] nm "
                         "or mrs, a reference among them", RWY_NCLASS);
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
        if (k->kind == RWY_KEY_ROT) {
            if (check_rot(p, k, err, errlen) != 0)
                return blame(bad, k->name, "wake");
            continue;
        }
        if (k->kind == RWY_KEY_SPEEDS) {
            const rwy_speeds *v = &p->vapp;
            bool ok = v->n >= 0 && v->n <= RWY_NCLASS;
            for (int c = 0; ok && c < v->n; c++)
                ok = in_range(k, v->kt[c]);
            if (!ok) {
                rwy_param_key_range((int)i, range, sizeof range);
                snprintf(err, errlen, "%s: out of range; allowed %s %s", k->name, range,
                         k->unit);
                return blame(bad, k->name, NULL);
            }
            if (check_names(p, k->name, v->n, v->names, err, errlen) != 0)
                return blame(bad, k->name, "wake");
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
    return check_pairs(p, err, errlen, bad) != 0 ? RWY_EINVAL : 0;
}

int rwy_params_check_forms(const rwy_params *p, char *err, size_t errlen, int bad[2])
{
    return check_fields(p, err, errlen, bad);
}

int rwy_params_check(const rwy_params *p, char *err, size_t errlen, int bad[2])
{
    if (check_fields(p, err, errlen, bad) != 0)
        return RWY_EINVAL;
    return check_work(p, err, errlen, bad);
}
