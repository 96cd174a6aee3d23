/* options.c: defaults, scenario files (inih) and command-line options. */
#include "options.h"

#include <errno.h>
#include <getopt.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static bool errors_silenced;

void rwy_error_silence(bool quiet)
{
    errors_silenced = quiet;
}

void rwy_error(const char *cmd, const char *fmt, ...)
{
    if (errors_silenced)
        return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "rwycap %s: ", cmd);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

int rwy_parse_uint(const char *text, uint64_t lo, uint64_t hi, uint64_t *out,
                   char *err, size_t errlen)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(text, &end, 10);
    if (end == text || *end != '\0' || errno == ERANGE || text[0] == '-' ||
        text[0] == '+' || v < lo || v > hi) {
        snprintf(err, errlen, "'%s' is not an integer in [%llu, %llu]", text,
                 (unsigned long long)lo, (unsigned long long)hi);
        return -1;
    }
    *out = v;
    return 0;
}

int rwy_parse_range(const char *text, double lo, double hi, double *out, char *err,
                    size_t errlen)
{
    double v;
    if (rwy_parse_double(text, &v) != 0 || v < lo || v > hi) {
        snprintf(err, errlen, "'%s' is out of range; allowed [%g, %g]", text, lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

int rwy_parse_list(const char *text, double *v, size_t max, size_t *n,
                   char *err, size_t errlen)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", text);
    *n = 0;
    for (char *save, *tok = strtok_r(buf, ",", &save); tok;
         tok = strtok_r(NULL, ",", &save)) {
        if (*n == max) {
            snprintf(err, errlen, "'%s' has more than %zu values", text, max);
            return -1;
        }
        if (rwy_parse_double(tok, &v[*n]) != 0) {
            snprintf(err, errlen, "'%s' is not a number", tok);
            return -1;
        }
        (*n)++;
    }
    if (*n == 0) {
        snprintf(err, errlen, "'%s' is an empty list", text);
        return -1;
    }
    return 0;
}

int rwy_parse_grid(const char *text, double g[3], char *err, size_t errlen)
{
    size_t k;
    if (rwy_parse_list(text, g, 3, &k, err, errlen) != 0 || k != 3 ||
        !(g[0] > 0) || !(g[1] >= g[0]) || !(g[2] > 0)) {
        snprintf(err, errlen, "'%s' is not a grid LO,HI,STEP with 0 < LO <= HI "
                 "and STEP > 0 (per hour)", text);
        return -1;
    }
    return 0;
}

/* ---- the scenario keys beyond the model's parameters --------------------- */

typedef struct extra_key {
    const char *name;
    const char *arg;     /* NULL: a flag */
    const char *help;
    int (*set)(rwy_setup *s, const char *arg, char *err, size_t errlen);
    void (*format)(const rwy_setup *s, char *buf, size_t n);
} extra_key;

static int set_beta(double *dst, const char *arg, char *err, size_t errlen)
{
    double v;
    if (rwy_parse_double(arg, &v) != 0 || !(v > 0)) {
        snprintf(err, errlen, "'%s' is not a positive number; allowed "
                 "(0, 3600/tsep) /h", arg);
        return -1;
    }
    *dst = v;
    return 0;
}

static int set_beta_si(rwy_setup *s, const char *a, char *e, size_t n)
{
    return set_beta(&s->beta_si, a, e, n);
}

static int set_beta_dw(rwy_setup *s, const char *a, char *e, size_t n)
{
    return set_beta(&s->beta_dw, a, e, n);
}

static int parse_bool(const char *a, bool *out)
{
    static const char *const yes[] = { "1", "true", "yes", "on" };
    static const char *const no[] = { "0", "false", "no", "off" };
    for (size_t i = 0; i < 4; i++) {
        if (strcasecmp(a, yes[i]) == 0)
            return *out = true, 0;
        if (strcasecmp(a, no[i]) == 0)
            return *out = false, 0;
    }
    return -1;
}

static int set_ideal(rwy_setup *s, const char *a, char *e, size_t n)
{
    if (!a) {
        s->ideal = true;
        return 0;
    }
    if (parse_bool(a, &s->ideal) != 0) {
        snprintf(e, n, "'%s' is not a truth value; allowed true|false", a);
        return -1;
    }
    return 0;
}

static int set_seed(rwy_setup *s, const char *a, char *e, size_t n)
{
    return rwy_parse_uint(a, 0, UINT64_MAX, &s->seed, e, n);
}

static int set_reps(rwy_setup *s, const char *a, char *e, size_t n)
{
    return rwy_parse_uint(a, 1, 1000000000, &s->reps, e, n);
}

static int set_engine(rwy_setup *s, const char *a, char *e, size_t n)
{
    if (strcmp(a, "event") == 0)
        s->engine = RWY_ENGINE_EVENT;
    else if (strcmp(a, "step") == 0)
        s->engine = RWY_ENGINE_STEP;
    else {
        snprintf(e, n, "'%s' is not an engine; allowed step|event", a);
        return -1;
    }
    return 0;
}

static void fmt_real(double v, char *buf, size_t n)
{
    if (isnan(v))
        snprintf(buf, n, "(from lambda)");
    else
        rwy_format_double(v, buf, n);
}

static void fmt_beta_si(const rwy_setup *s, char *b, size_t n)
{
    fmt_real(s->beta_si, b, n);
}

static void fmt_beta_dw(const rwy_setup *s, char *b, size_t n)
{
    fmt_real(s->beta_dw, b, n);
}

static void fmt_ideal(const rwy_setup *s, char *b, size_t n)
{
    snprintf(b, n, "%s", s->ideal ? "true" : "false");
}

static void fmt_seed(const rwy_setup *s, char *b, size_t n)
{
    snprintf(b, n, "%llu", (unsigned long long)s->seed);
}

static void fmt_reps(const rwy_setup *s, char *b, size_t n)
{
    snprintf(b, n, "%llu", (unsigned long long)s->reps);
}

static void fmt_engine(const rwy_setup *s, char *b, size_t n)
{
    snprintf(b, n, "%s", rwy_engine_kind_name(s->engine));
}

static const extra_key extra_keys[] = {
    { .name = "beta-si", .arg = "RATE", .set = set_beta_si, .format = fmt_beta_si,
      .help = "straight-in effective rate [/h], instead of --lambda-si" },
    { .name = "beta-dw", .arg = "RATE", .set = set_beta_dw, .format = fmt_beta_dw,
      .help = "downwind effective rate [/h], instead of --lambda-dw" },
    { .name = "ideal", .arg = NULL, .set = set_ideal, .format = fmt_ideal,
      .help = "the appendix's setting: P_A = 1, no latency, no pilot delay, "
              "no message time" },
    { .name = "seed", .arg = "N", .set = set_seed, .format = fmt_seed,
      .help = "seed of the random streams" },
    { .name = "reps", .arg = "N", .set = set_reps, .format = fmt_reps,
      .help = "independent replications, 1 to 1e9" },
    { .name = "engine", .arg = "step|event", .set = set_engine,
      .format = fmt_engine,
      .help = "event (skips provably failing evaluations) or step (the "
              "dt-stepped oracle)" },
};
#define N_EXTRA (sizeof extra_keys / sizeof extra_keys[0])

/* Scenario keys are numbered: the model's first, then the extra ones. */
static size_t n_keys(void)
{
    return rwy_n_param_keys + N_EXTRA;
}

static const char *key_name(size_t k)
{
    return k < rwy_n_param_keys ? rwy_param_keys[k].name
                                : extra_keys[k - rwy_n_param_keys].name;
}

static int key_find(const char *name)
{
    int k = rwy_param_key_find(name);
    if (k >= 0)
        return k;
    for (size_t i = 0; i < N_EXTRA; i++) {
        const char *a = extra_keys[i].name, *b = name;
        while (*a && (*a == *b || (*a == '-' && *b == '_')))
            a++, b++;
        if (!*a && !*b)
            return (int)(rwy_n_param_keys + i);
    }
    return -1;
}

int rwy_setup_key(const char *name)
{
    return key_find(name);
}

static int key_set(rwy_setup *s, size_t k, const char *arg, char *err,
                   size_t errlen)
{
    if (k < rwy_n_param_keys)
        return rwy_param_key_set(&s->p, (int)k, arg, err, errlen);
    return extra_keys[k - rwy_n_param_keys].set(s, arg, err, errlen);
}

static void key_format(const rwy_setup *s, size_t k, char *buf, size_t n)
{
    if (k < rwy_n_param_keys)
        rwy_param_key_format(&s->p, (int)k, buf, n);
    else
        extra_keys[k - rwy_n_param_keys].format(s, buf, n);
}

void rwy_setup_default(rwy_setup *s)
{
    memset(s, 0, sizeof *s);
    rwy_params_default(&s->p);
    s->seed = 1;
    s->reps = 100;
    s->engine = RWY_ENGINE_EVENT;
    s->beta_si = s->beta_dw = NAN;
    _Static_assert(sizeof s->origin / sizeof s->origin[0] >= 16 + N_EXTRA,
                   "origin table too small");
}

/* ---- scenario files ------------------------------------------------------- */

typedef struct ini_ctx {
    rwy_setup *s;
    const char *cmd;
    const char *path;
    FILE *f;
    int line;          /* lines read so far: the handler's line */
    int err_line;      /* first handler error, 0 if none */
    char err[320];
} ini_ctx;

static char *ini_reader_counting(char *str, int num, void *stream)
{
    ini_ctx *c = stream;
    char *r = fgets(str, num, c->f);
    if (r)
        c->line++;
    return r;
}

static int scenario_line(void *user, const char *section, const char *name,
                       const char *value)
{
    ini_ctx *c = user;
    if (c->err_line)
        return 1;
    char why[256];
    if (section[0] && strcasecmp(section, "scenario") != 0) {
        snprintf(c->err, sizeof c->err, "[%s]: unknown section; allowed "
                 "[scenario] or none", section);
        c->err_line = c->line;
        return 0;
    }
    int k = key_find(name);
    if (k < 0) {
        snprintf(c->err, sizeof c->err, "%s: unknown key; see 'rwycap %s "
                 "--help' for the keys", name, c->cmd);
        c->err_line = c->line;
        return 0;
    }
    if (key_set(c->s, (size_t)k, value, why, sizeof why) != 0) {
        snprintf(c->err, sizeof c->err, "%s: %s", name, why);
        c->err_line = c->line;
        return 0;
    }
    snprintf(c->s->origin[k], RWY_MAX_ORIGIN, "%s:%d: %s", c->path, c->line,
             name);
    return 1;
}

/* Reads a scenario file into s; prints the error and returns
 * RWY_EXIT_USAGE on failure. */
static int read_ini(rwy_setup *s, const char *cmd, const char *path)
{
    ini_ctx c = { .s = s, .cmd = cmd, .path = path };
    c.f = fopen(path, "r");
    if (!c.f) {
        rwy_error(cmd, "--config %s: %s", path, strerror(errno));
        return RWY_EXIT_USAGE;
    }
    int rc = ini_parse_stream(ini_reader_counting, &c, scenario_line, &c);
    int read_error = ferror(c.f);
    fclose(c.f);
    if (read_error) {
        rwy_error(cmd, "--config %s: read error", path);
        return RWY_EXIT_USAGE;
    }
    if (rc == 0)
        return RWY_EXIT_OK;
    if (c.err_line && c.err_line <= rc) {
        rwy_error(cmd, "%s:%d: %s", path, c.err_line, c.err);
    } else {
        rwy_error(cmd, "%s:%d: malformed line; expected 'key = value', "
                  "'[scenario]' or a comment", path, rc > 0 ? rc : 0);
    }
    return RWY_EXIT_USAGE;
}

int rwy_setup_write_ini(FILE *f, const rwy_setup *s)
{
    char buf[64];
    fprintf(f, "# rwycap scenario (rwycap run --config FILE)\n[scenario]\n");
    for (size_t k = 0; k < n_keys(); k++) {
        /* Effective rates are written as the lambdas they became. */
        if (k >= rwy_n_param_keys &&
            extra_keys[k - rwy_n_param_keys].set == set_beta_si)
            continue;
        if (k >= rwy_n_param_keys &&
            extra_keys[k - rwy_n_param_keys].set == set_beta_dw)
            continue;
        key_format(s, k, buf, sizeof buf);
        fprintf(f, "%s = %s\n", key_name(k), buf);
    }
    return ferror(f) ? -1 : 0;
}

/* ---- finishing: ideal, effective rates, checks ----------------------------- */

static const char *origin_or_key(const rwy_setup *s, int k, char *buf, size_t n)
{
    if (s->origin[k][0])
        return s->origin[k];
    snprintf(buf, n, "%s (default)", key_name((size_t)k));
    return buf;
}

static int finish(rwy_setup *s, const char *cmd)
{
    char tmp[RWY_MAX_ORIGIN];
    if (s->ideal) {
        static const char *const fixed[] = { "pa", "latency", "pilot-mean" };
        for (size_t i = 0; i < 3; i++) {
            int k = key_find(fixed[i]);
            if (s->origin[k][0]) {
                rwy_error(cmd, "%s: conflicts with --ideal, which sets it "
                          "(P_A = 1, no latency, no pilot delay)", s->origin[k]);
                return RWY_EXIT_USAGE;
            }
        }
        int km = key_find("mode");
        if (s->origin[km][0] && s->p.mode == RWY_MODE_VOICE) {
            rwy_error(cmd, "%s: voice conflicts with --ideal, which has no "
                      "message time", s->origin[km]);
            return RWY_EXIT_USAGE;
        }
        rwy_params_make_ideal(&s->p);
    }
    /* Effective rates depend on T_sep, known only now. */
    struct { double beta; const char *bname, *lname; double *lambda; } conv[] = {
        { s->beta_si, "beta-si", "lambda-si", &s->p.lambda_si },
        { s->beta_dw, "beta-dw", "lambda-dw", &s->p.lambda_dw },
    };
    for (size_t i = 0; i < 2; i++) {
        if (isnan(conv[i].beta))
            continue;
        int kb = key_find(conv[i].bname), kl = key_find(conv[i].lname);
        if (s->origin[kl][0]) {
            rwy_error(cmd, "%s: conflicts with %s; give one of the two",
                      s->origin[kb], s->origin[kl]);
            return RWY_EXIT_USAGE;
        }
        double l = rwy_lambda_from_beta(conv[i].beta, s->p.tsep);
        if (isnan(l)) {
            char hi[32];
            rwy_format_double(3600.0 / s->p.tsep, hi, sizeof hi);
            rwy_error(cmd, "%s: %g is out of range; allowed (0, %s) /h "
                      "(3600 / tsep)", s->origin[kb], conv[i].beta, hi);
            return RWY_EXIT_USAGE;
        }
        *conv[i].lambda = l;
    }
    char why[256];
    int bad[2] = { -1, -1 };
    if (rwy_params_check(&s->p, why, sizeof why, bad) != 0) {
        /* Blame the key the user set, if the relation has one. */
        int k = bad[0];
        if (k >= 0 && !s->origin[k][0] && bad[1] >= 0 && s->origin[bad[1]][0])
            k = bad[1];
        /* why starts with the key's name; replace it by the origin. */
        const char *rest = strchr(why, ':');
        rwy_error(cmd, "%s%s", k >= 0 ? origin_or_key(s, k, tmp, sizeof tmp)
                                      : "parameters",
                  rest ? rest : why);
        return RWY_EXIT_USAGE;
    }
    if (!isfinite(s->p.horizon)) {
        rwy_error(cmd, "horizon: must be finite");
        return RWY_EXIT_USAGE;
    }
    return RWY_EXIT_OK;
}

/* ---- the command line ------------------------------------------------------- */

/* getopt_long values: scenario keys from 1000, the command's from 2000. */
enum { VAL_KEY = 1000, VAL_EXTRA = 2000, VAL_CONFIG = 3000, VAL_HELP = 3001 };

static bool excluded(const rwy_cmd_spec *spec, size_t k)
{
    if (!spec->excluded)
        return false;
    for (const char *const *e = spec->excluded; *e; e++)
        if (key_find(*e) == (int)k)
            return true;
    return false;
}

int rwy_cmd_parse(int argc, char **argv, const rwy_cmd_spec *spec, void *ctx,
                  rwy_setup *s, int *first_operand)
{
    const char *cmd = argv[0];
    size_t nk = s ? n_keys() : 0;
    struct option *lo = calloc(nk + spec->n_opts + 3, sizeof *lo);
    char shorts[64] = ":";    /* operands may come between options */
    if (!lo) {
        rwy_error(cmd, "out of memory");
        return RWY_EXIT_FAIL;
    }
    size_t i = 0;
    for (size_t k = 0; k < nk; k++) {
        if (excluded(spec, k))
            continue;
        bool flag = k >= rwy_n_param_keys && !extra_keys[k - rwy_n_param_keys].arg;
        lo[i++] = (struct option){ key_name(k), flag ? no_argument : required_argument,
                                   NULL, VAL_KEY + (int)k };
    }
    for (size_t k = 0; k < spec->n_opts; k++) {
        const rwy_opt *o = &spec->opts[k];
        lo[i++] = (struct option){ o->name, o->arg ? required_argument : no_argument,
                                   NULL, VAL_EXTRA + (int)k };
        if (o->short_name && strlen(shorts) + 3 < sizeof shorts) {
            size_t l = strlen(shorts);
            shorts[l] = (char)o->short_name;
            shorts[l + 1] = o->arg ? ':' : '\0';
            shorts[l + 2] = '\0';
        }
    }
    if (s)
        lo[i++] = (struct option){ "config", required_argument, NULL, VAL_CONFIG };
    lo[i++] = (struct option){ "help", no_argument, NULL, VAL_HELP };
    lo[i] = (struct option){ 0 };
    strcat(shorts, "h");

    int rc = RWY_EXIT_OK;
    /* Pass 1: help and the scenario file, which the other options override
     * wherever they stand. */
    opterr = 0;
    optind = 1;
    int c;
    while ((c = getopt_long(argc, argv, shorts, lo, NULL)) != -1) {
        if (c == VAL_HELP || c == 'h') {
            rwy_cmd_help(stdout, cmd, spec, s);
            free(lo);
            return -1;
        }
        if (c == VAL_CONFIG && (rc = read_ini(s, cmd, optarg)) != RWY_EXIT_OK)
            goto out;
    }
    /* Pass 2: everything else, in order. */
    optind = 1;
    while ((c = getopt_long(argc, argv, shorts, lo, NULL)) != -1) {
        char why[256];
        const char *bad = argv[optind - 1];
        if (c == '?' || c == ':') {
            if (c == ':')
                rwy_error(cmd, "%s: needs an argument", bad);
            else if (optopt)
                rwy_error(cmd, "-%c: unknown option; see 'rwycap %s --help'",
                          optopt, cmd);
            else
                rwy_error(cmd, "%s: unknown option; see 'rwycap %s --help'",
                          bad, cmd);
            rc = RWY_EXIT_USAGE;
            goto out;
        }
        if (c == VAL_CONFIG)
            continue;
        if (c >= VAL_KEY && c < VAL_EXTRA) {
            size_t k = (size_t)(c - VAL_KEY);
            if (key_set(s, k, optarg, why, sizeof why) != 0) {
                rwy_error(cmd, "--%s: %s", key_name(k), why);
                rc = RWY_EXIT_USAGE;
                goto out;
            }
            snprintf(s->origin[k], RWY_MAX_ORIGIN, "--%s", key_name(k));
            continue;
        }
        const rwy_opt *o = NULL;
        if (c >= VAL_EXTRA && c < VAL_CONFIG)
            o = &spec->opts[c - VAL_EXTRA];
        for (size_t k = 0; !o && k < spec->n_opts; k++)
            if (spec->opts[k].short_name == c)
                o = &spec->opts[k];
        if (!o) {
            rwy_error(cmd, "%s: unknown option; see 'rwycap %s --help'", bad, cmd);
            rc = RWY_EXIT_USAGE;
            goto out;
        }
        if (o->set(ctx, o->arg ? optarg : NULL, why, sizeof why) != 0) {
            rwy_error(cmd, "--%s: %s", o->name, why);
            rc = RWY_EXIT_USAGE;
            goto out;
        }
    }
    if (spec->operands) {
        if (first_operand)
            *first_operand = optind;
    } else if (optind < argc) {
        rwy_error(cmd, "'%s': unexpected argument; see 'rwycap %s --help'",
                  argv[optind], cmd);
        rc = RWY_EXIT_USAGE;
        goto out;
    }
    if (s)
        rc = finish(s, cmd);
out:
    free(lo);
    return rc;
}

/* ---- help ------------------------------------------------------------------- */

/* "  OPTION    help text" with the text wrapped at 79 columns under
 * itself. */
static void help_line(FILE *f, const char *opt, const char *help)
{
    enum { COL = 28, WIDTH = 79 };
    int used = fprintf(f, "  %s", opt);
    if (used > COL - 2) {
        fputc('\n', f);
        used = 0;
    }
    fprintf(f, "%*s", COL - used, "");
    const char *p = help;
    while (*p) {
        size_t room = WIDTH - COL, n = strlen(p);
        if (n > room) {
            n = room;
            while (n > 0 && p[n] != ' ')
                n--;
            if (n == 0)
                n = strcspn(p, " ");
        }
        fprintf(f, "%.*s\n", (int)n, p);
        p += n;
        while (*p == ' ')
            p++;
        if (*p)
            fprintf(f, "%*s", COL, "");
    }
}

void rwy_cmd_help(FILE *f, const char *cmd, const rwy_cmd_spec *spec,
                  const rwy_setup *s)
{
    char opt[96], text[320], val[48], range[64];
    fprintf(f, "usage: rwycap %s [OPTION]...%s%s\n%s\n", cmd,
            spec->operands ? " " : "", spec->operands ? spec->operands : "",
            spec->synopsis);
    fprintf(f, "\nOptions:\n");
    for (size_t k = 0; k < spec->n_opts; k++) {
        const rwy_opt *o = &spec->opts[k];
        if (o->short_name)
            snprintf(opt, sizeof opt, "-%c, --%s%s%s", o->short_name, o->name,
                     o->arg ? " " : "", o->arg ? o->arg : "");
        else
            snprintf(opt, sizeof opt, "--%s%s%s", o->name, o->arg ? " " : "",
                     o->arg ? o->arg : "");
        help_line(f, opt, o->help);
    }
    if (s)
        help_line(f, "--config FILE", "read scenario keys from an INI file; "
                  "options override it");
    help_line(f, "-h, --help", "show this help");
    if (s) {
        fprintf(f, "\nModel parameters (scenario keys; default, range):\n");
        for (size_t k = 0; k < rwy_n_param_keys; k++) {
            if (excluded(spec, k))
                continue;
            const rwy_param_key *pk = &rwy_param_keys[k];
            rwy_param_key_format(&s->p, (int)k, val, sizeof val);
            rwy_param_key_range((int)k, range, sizeof range);
            snprintf(opt, sizeof opt, "--%s %s", pk->name,
                     pk->kind == RWY_KEY_MODE ? "MODE" : "X");
            snprintf(text, sizeof text, "%s [%s%s%s; %s]", pk->help, val,
                     *pk->unit ? " " : "", pk->unit, range);
            help_line(f, opt, text);
        }
        fprintf(f, "\nScenario (also scenario keys; default):\n");
        for (size_t k = 0; k < N_EXTRA; k++) {
            if (excluded(spec, rwy_n_param_keys + k))
                continue;
            extra_keys[k].format(s, val, sizeof val);
            snprintf(opt, sizeof opt, "--%s%s%s", extra_keys[k].name,
                     extra_keys[k].arg ? " " : "",
                     extra_keys[k].arg ? extra_keys[k].arg : "");
            snprintf(text, sizeof text, "%s [%s]", extra_keys[k].help, val);
            help_line(f, opt, text);
        }
    }
    fprintf(f, "\nExit status: 0 success, 1 failure while running, 2 bad "
               "input.\nSee rwycap(1).\n");
}
