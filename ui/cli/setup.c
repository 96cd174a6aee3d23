/* setup.c: defaults, scenario files (inih) and the scenario keys as
 * options. */
#include "setup.h"

#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "cli.h"
#include "../../src/pairs.h"

/* ---- the keys beyond the model's parameters ---------------------------------- */

/* --fleet: the model's own reading of a fleet (into the shares, the flag
 * beside them says it was given). */
static int parse_fleet(void *field, const char *arg, char *err, size_t n)
{
    rwy_params p;
    rwy_params_default(&p);
    if (rwy_param_key_set(&p, rwy_param_key_find("fleet-si"), arg, err, n) != 0)
        return -1;
    memcpy(field, &p.fleet_si, sizeof p.fleet_si);
    ((rwy_setup *)((char *)field - offsetof(rwy_setup, fleet)))->fleet_given = true;
    return 0;
}

static void format_fleet(const void *field, char *buf, size_t n)
{
    rwy_params p;
    rwy_params_default(&p);
    memcpy(&p.fleet_si, field, sizeof p.fleet_si);
    rwy_param_key_format(&p, rwy_param_key_find("fleet-si"), buf, n);
}

static const rwy_opt extra_keys[] = {
    { .name = "beta-si", .kind = RWY_OPT_REAL, RWY_AT(rwy_setup, beta_si),
      .arg = "RATE", .unit = "/h", .range = { 0, INFINITY, true, true },
      .def = "(from lambda)",
      .help = "straight-in effective rate [/h], instead of --lambda-si" },
    { .name = "beta-dw", .kind = RWY_OPT_REAL, RWY_AT(rwy_setup, beta_dw),
      .arg = "RATE", .unit = "/h", .range = { 0, INFINITY, true, true },
      .def = "(from lambda)",
      .help = "downwind effective rate [/h], instead of --lambda-dw" },
    { .name = "fleet", .kind = RWY_OPT_CUSTOM, RWY_AT(rwy_setup, fleet), .arg = "FLEET",
      .parse = parse_fleet, .format = format_fleet, .def = "none",
      .help = "wake classes of both streams, as --fleet-si" },
    { .name = "tau-delays", .kind = RWY_OPT_FLAG, RWY_AT(rwy_setup, tau_delays),
      .help = "voice clearances take effect after their message: --clearance message" },
    { .name = "readback", .kind = RWY_OPT_FLAG, RWY_AT(rwy_setup, readback),
      .help = "and after the pilot's read-back: --clearance readback" },
    { .name = "drain", .kind = RWY_OPT_FLAG, RWY_AT(rwy_setup, drain),
      .help = "steady state: after the horizon the straight-in stream goes on until "
              "every downwind aircraft that entered has merged" },
    { .name = "ideal", .kind = RWY_OPT_FLAG, RWY_AT(rwy_setup, ideal),
      .help = "the appendix's setting: P_A = 1, no latency, no pilot delay, "
              "no message time" },
    { .name = "seed", .kind = RWY_OPT_UINT, RWY_AT(rwy_setup, seed), .arg = "N",
      .min = 0, .max = UINT64_MAX, .help = "seed of the random streams" },
    { .name = "reps", .kind = RWY_OPT_UINT, RWY_AT(rwy_setup, reps), .arg = "N",
      .min = 1, .max = 1000000,
      .help = "independent replications (a sweep's: per sample or grid node), 1 to 1e6" },
    { .name = "engine", .kind = RWY_OPT_ENUM, RWY_AT(rwy_setup, engine),
      .words = RWY_WORDS("event", "step"), .arg = "step|event",
      .help = "event (skips provably failing evaluations) or step (the "
              "dt-stepped oracle)" },
};
#define N_EXTRA RWY_NOPTS(extra_keys)

_Static_assert(RWY_ENGINE_EVENT == 0 && RWY_ENGINE_STEP == 1,
               "the engine words follow the enum");

size_t rwy_setup_n_keys(void)
{
    return rwy_n_param_keys + N_EXTRA;
}

const rwy_opt *rwy_setup_extra_key(const char *name)
{
    for (size_t i = 0; i < N_EXTRA; i++)
        if (rwy_opt_named(name, extra_keys[i].name))
            return &extra_keys[i];
    return NULL;
}

int rwy_setup_key(const char *name)
{
    int k = rwy_param_key_find(name);
    if (k >= 0)
        return k;
    for (size_t i = 0; i < N_EXTRA; i++)
        if (rwy_opt_named(name, extra_keys[i].name))
            return (int)(rwy_n_param_keys + i);
    return -1;
}

static const char *key_name(size_t k)
{
    return k < rwy_n_param_keys ? rwy_param_keys[k].name
                                : extra_keys[k - rwy_n_param_keys].name;
}

/* A key's argument as help shows it. */
static const char *key_arg(const rwy_param_key *pk)
{
    return pk->kind == RWY_KEY_MODE    ? "MODE"
         : pk->kind == RWY_KEY_FLEET   ? "FLEET"
         : pk->kind == RWY_KEY_ROT     ? "MEAN,SD"
         : pk->kind == RWY_KEY_SPEEDS  ? "SPEEDS"
         : pk->kind == RWY_KEY_WAKE    ? "TABLE"
         : pk->kind == RWY_KEY_ENUM    ? "WORD"
                                       : "X";
}

void rwy_setup_key_opt(size_t k, rwy_opt *o)
{
    if (k >= rwy_n_param_keys) {
        *o = extra_keys[k - rwy_n_param_keys];
        return;
    }
    const rwy_param_key *pk = &rwy_param_keys[k];
    *o = (rwy_opt){
        .name = pk->name, .kind = RWY_OPT_KEY,
        .offset = offsetof(rwy_setup, p) + pk->offset,
        .size = rwy_param_key_size((int)k),
        .arg = key_arg(pk),
    };
}

static bool excluded(const char *const *ex, size_t k)
{
    for (; ex && *ex; ex++)
        if (rwy_setup_key(*ex) == (int)k)
            return true;
    return false;
}

rwy_optset rwy_setup_optset(rwy_setup *s, const char *const *ex, rwy_opt *opts)
{
    size_t n = 0;
    for (size_t k = 0; k < rwy_setup_n_keys() && n < RWY_MAX_KEYS; k++)
        if (!excluded(ex, k))
            rwy_setup_key_opt(k, &opts[n++]);
    return (rwy_optset){ opts, n, s, sizeof *s };
}

void rwy_setup_default(rwy_setup *s)
{
    memset(s, 0, sizeof *s);
    rwy_params_default(&s->p);
    s->seed = 1;
    s->reps = 100;
    s->engine = RWY_ENGINE_EVENT;
    s->beta_si = s->beta_dw = NAN;
    _Static_assert(RWY_MAX_KEYS >= 16 + N_EXTRA, "origin table too small");
}

/* Sets key k from text; 0, or -1 with the reason. */
static int key_set(rwy_setup *s, size_t k, const char *text, char *err, size_t n)
{
    rwy_opt o;
    rwy_setup_key_opt(k, &o);
    return rwy_opt_set(&o, s, text, err, n);
}

/* ---- scenario files --------------------------------------------------------------- */

typedef struct ini_ctx {
    rwy_setup *s;
    const char *cmd;
    const char *path;
    FILE *f;
    int line;          /* lines read so far: the handler's line */
    int err_line;      /* first error, 0 if none */
    char err[RWY_ERRLEN];
    /* a [wake] section's rows, NAME=NM,...;... as the key takes them */
    char wake[1100];
    int wake_line;     /* its first row's line, 0 without */
    int wake_sections; /* [wake] headers read */
    bool in_wake;      /* the line read is in one */
} ini_ctx;

static int ini_fail(ini_ctx *c)
{
    c->err_line = c->line;
    return 0;
}

/* The reader inih calls: one whole line at a time, so that the line
 * numbers are true whatever its buffer; comments, blanks before a line
 * (inih would take an indented line for a continuation of the key
 * before), sections, over-long lines and NUL bytes are dealt with here.
 * At an error it stops reading (NULL). */
static char *ini_read_line(char *str, int num, void *stream)
{
    ini_ctx *c = stream;
    char line[4096];
    size_t len = 0;
    int ch = 0;
    bool nul = false;
    if (c->err_line)
        return NULL;
    /* bounded, so that /dev/zero or a binary file ends at once */
    while (len + 1 < sizeof line && (ch = getc(c->f)) != EOF && ch != '\n') {
        nul |= ch == '\0';
        line[len++] = (char)ch;
    }
    if (ch == EOF && len == 0)
        return NULL;
    c->line++;
    line[len] = '\0';
    if (nul || len + 1 == sizeof line) {
        snprintf(c->err, sizeof c->err, nul ? "a NUL byte; not a scenario file"
                                            : "a line longer than %zu characters",
                 sizeof line - 2);
        ini_fail(c);
        return NULL;
    }
    const char *p = line + strspn(line, " \t");
    char *hash = strpbrk(line, "#;");
    /* a comment: a whole line, or after blank space on a key's line */
    if (hash && (hash == p || hash[-1] == ' ' || hash[-1] == '\t'))
        *hash = '\0';
    if (*p == '[') {
        const char *close = strchr(p, ']');
        if (!close || (strncasecmp(p, "[scenario]", 10) != 0 && strncasecmp(p, "[wake]", 6) != 0) ||
            close[1 + strspn(close + 1, " \t")] != '\0') {
            snprintf(c->err, sizeof c->err, "%.*s: unknown section; allowed "
                     "[scenario], [wake] or none", close ? (int)(close - p + 1) : 40, p);
            ini_fail(c);
            return NULL;
        }
        c->in_wake = strncasecmp(p, "[wake]", 6) == 0;
        if (c->in_wake && ++c->wake_sections > 1) {
            snprintf(c->err, sizeof c->err, "[wake]: a second [wake] section; a scenario has "
                     "one table, its rows in one section");
            ini_fail(c);
            return NULL;
        }
    } else if (c->in_wake && *p && !strchr(p, '=')) {
        /* inih would call it malformed without saying what a row is */
        snprintf(c->err, sizeof c->err, "[wake]: '%.60s' is not a row NAME = NM, NM, ... (a "
                 "leader, a trailer a figure) or reference = NAME", p);
        ini_fail(c);
        return NULL;
    }
    if (strlen(p) + 2 > (size_t)num) {
        snprintf(c->err, sizeof c->err, "a line longer than %d characters", num - 2);
        ini_fail(c);
        return NULL;
    }
    snprintf(str, (size_t)num, "%s\n", p);
    return str;
}

static int scenario_line(void *user, const char *section, const char *name,
                         const char *value)
{
    ini_ctx *c = user;
    if (c->err_line)
        return 1;
    if (strcasecmp(section, "wake") == 0) {
        /* a row of the wake table: its leader and its trailers' nm */
        size_t used = strlen(c->wake);
        if (!name[0] || used + strlen(name) + strlen(value) + 3 >= sizeof c->wake) {
            snprintf(c->err, sizeof c->err, "[wake]: %s", name[0] ? "too long a table"
                     : "a row needs its class: NAME = NM, NM, ...");
            return ini_fail(c);
        }
        snprintf(c->wake + used, sizeof c->wake - used, "%s%s=%s", used ? ";" : "", name,
                 value);
        if (!c->wake_line)
            c->wake_line = c->line;
        return 1;
    }
    if (section[0] && strcasecmp(section, "scenario") != 0) {
        snprintf(c->err, sizeof c->err, "[%s]: unknown section; allowed "
                 "[scenario], [wake] or none", section);
        return ini_fail(c);
    }
    int k = rwy_setup_key(name);
    if (!name[0]) {
        snprintf(c->err, sizeof c->err, "a value with no key before its '='");
        return ini_fail(c);
    }
    if (k < 0) {
        snprintf(c->err, sizeof c->err, "%s: unknown key; see 'rwycap %s "
                 "--help' for the keys", name, c->cmd);
        return ini_fail(c);
    }
    char why[320];
    /* a flag is written "ideal = true" in a file */
    if (key_set(c->s, (size_t)k, value, why, sizeof why) != 0) {
        snprintf(c->err, sizeof c->err, "%s: %s", name, why);
        return ini_fail(c);
    }
    snprintf(c->s->origin[k], RWY_MAX_ORIGIN, "%s:%d: %s", c->path, c->line, name);
    return 1;
}

int rwy_setup_read_ini(rwy_setup *s, const char *cmd, const char *path)
{
    ini_ctx c = { .s = s, .cmd = cmd, .path = path };
    c.f = fopen(path, "r");
    if (!c.f) {
        rwy_error(cmd, "--config %s: %s", path, strerror(errno));
        return RWY_EXIT_USAGE;
    }
    struct stat st;
    if (fstat(fileno(c.f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(c.f);
        rwy_error(cmd, "--config %s: %s", path, strerror(EISDIR));
        return RWY_EXIT_USAGE;
    }
    int rc = ini_parse_stream(ini_read_line, &c, scenario_line, &c);
    int read_error = ferror(c.f);
    fclose(c.f);
    if (read_error) {
        rwy_error(cmd, "--config %s: read error", path);
        return RWY_EXIT_USAGE;
    }
    int wk = rwy_setup_key("wake");
    if (rc == 0 && !c.err_line && c.wake_sections && !c.wake_line) {
        snprintf(c.err, sizeof c.err, "[wake]: a section with no rows; give its rows NAME = "
                 "NM, NM, ... or leave it out");
        c.err_line = c.line;
    }
    if (rc == 0 && !c.err_line && c.wake_line) {
        /* the section is the key written a line a row */
        char why[600];
        if (s->origin[wk][0] && strncmp(s->origin[wk], path, strlen(path)) == 0 &&
            s->origin[wk][strlen(path)] == ':') {
            snprintf(c.err, sizeof c.err, "[wake]: the table is given twice (also %s)",
                     s->origin[wk]);
            c.err_line = c.wake_line;
        } else if (key_set(s, (size_t)wk, c.wake, why, sizeof why) != 0) {
            snprintf(c.err, sizeof c.err, "[wake] (rows from line %d on): %s", c.wake_line,
                     why);
            c.err_line = c.wake_line;
        } else {
            snprintf(s->origin[wk], RWY_MAX_ORIGIN, "%s:%d: [wake]", path, c.wake_line);
        }
    }
    if (c.err_line && (rc == 0 || c.err_line <= rc))
        rwy_error(cmd, "%s:%d: %s", path, c.err_line, c.err);
    else if (rc == 0)
        return RWY_EXIT_OK;
    else
        rwy_error(cmd, "%s:%d: malformed line; expected 'key = value', "
                  "'[scenario]' or a comment", path, rc > 0 ? rc : 0);
    return RWY_EXIT_USAGE;
}

/* The key's value as a scenario file writes it. */
static void key_value(const rwy_setup *s, size_t k, char *buf, size_t n)
{
    if (k < rwy_n_param_keys) {
        rwy_param_key_format(&s->p, (int)k, buf, n);
        return;
    }
    const rwy_opt *o = &extra_keys[k - rwy_n_param_keys];
    if (o->kind == RWY_OPT_FLAG) {
        bool v;
        memcpy(&v, (const char *)s + o->offset, sizeof v);
        snprintf(buf, n, "%s", v ? "true" : "false");
        return;
    }
    rwy_opt plain = *o;
    plain.def = NULL;
    rwy_opt_default(&plain, s, buf, n);
    /* the value without its unit */
    char *sp = strchr(buf, ' ');
    if (sp && o->unit)
        *sp = '\0';
}

int rwy_setup_write_ini(FILE *f, const rwy_setup *s)
{
    char buf[1100];
    fprintf(f, "# rwycap scenario (rwycap run --config FILE)\n[scenario]\n");
    for (size_t k = 0; k < rwy_setup_n_keys(); k++) {
        /* effective rates are written as the lambdas they became */
        if (strncmp(key_name(k), "beta-", 5) == 0)
            continue;
        key_value(s, k, buf, sizeof buf);
        fprintf(f, "%s = %s\n", key_name(k), buf);
    }
    return ferror(f) ? -1 : 0;
}

/* ---- the parse: origins, --ideal, effective rates, checks ------------------------------ */

static int hook_config(void *ctx, const char *path)
{
    rwy_setup_parse *sp = ctx;
    return rwy_setup_read_ini(sp->s, sp->cmd, path);
}

static void hook_on_set(void *ctx, void *base, const char *name)
{
    rwy_setup_parse *sp = ctx;
    int k = base == sp->s ? rwy_setup_key(name) : -1;
    if (k >= 0)
        snprintf(sp->s->origin[k], RWY_MAX_ORIGIN, "--%s", key_name((size_t)k));
}

static const char *origin_or_key(const rwy_setup *s, int k, char *buf, size_t n)
{
    if (s->origin[k][0])
        return s->origin[k];
    snprintf(buf, n, "%s (default)", key_name((size_t)k));
    return buf;
}

/* Whether key k was set on the command line (not by a file, not left at
 * its default). */
static bool on_command_line(const rwy_setup *s, int k)
{
    return strncmp(s->origin[k], "--", 2) == 0;
}

/* Two keys that exclude each other: a conflict when set at the same
 * level; otherwise the command line wins over the file (true: a wins). */
static bool first_wins(const rwy_setup *s, int a, int b)
{
    return on_command_line(s, a) && !on_command_line(s, b);
}

static int finish_ideal(rwy_setup *s, const char *cmd)
{
    static const char *const fixed[] = { "pa", "latency", "pilot-mean" };
    int ki = rwy_setup_key("ideal");
    for (size_t i = 0; i < 3; i++) {
        int k = rwy_setup_key(fixed[i]);
        if (s->origin[k][0] && !first_wins(s, ki, k)) {
            rwy_error(cmd, "%s: conflicts with %s, which sets it "
                      "(P_A = 1, no latency, no pilot delay)", s->origin[k], s->origin[ki]);
            return RWY_EXIT_USAGE;
        }
    }
    int km = rwy_setup_key("mode");
    if (s->origin[km][0] && s->p.mode == RWY_MODE_VOICE && !first_wins(s, ki, km)) {
        rwy_error(cmd, "%s: voice conflicts with %s, which has no "
                  "message time", s->origin[km], s->origin[ki]);
        return RWY_EXIT_USAGE;
    }
    rwy_params_make_ideal(&s->p);
    return RWY_EXIT_OK;
}

/* Effective rates depend on the pairs' separations (pairs.h), known only
 * once everything is read. */
static int finish_rates(rwy_setup *s, const char *cmd)
{
    struct { double beta; const char *bname, *lname; double *lambda; } conv[] = {
        { s->beta_si, "beta-si", "lambda-si", &s->p.lambda_si },
        { s->beta_dw, "beta-dw", "lambda-dw", &s->p.lambda_dw },
    };
    for (size_t i = 0; i < 2; i++) {
        if (isnan(conv[i].beta))
            continue;
        int kb = rwy_setup_key(conv[i].bname), kl = rwy_setup_key(conv[i].lname);
        if (s->origin[kl][0] && first_wins(s, kl, kb))
            continue;   /* the command line's Lambda over the file's beta */
        if (s->origin[kl][0] && !first_wins(s, kb, kl)) {
            rwy_error(cmd, "%s: conflicts with %s; give one of the two",
                      s->origin[kb], s->origin[kl]);
            return RWY_EXIT_USAGE;
        }
        /* the stream's own pairs (pairs.h); a fleet that does not resolve
         * is the check's to refuse */
        double top = rwy_params_beta_top(&s->p, i == 1);
        if (isnan(top))
            continue;
        double l = rwy_params_lambda(&s->p, i == 1, conv[i].beta);
        if (isnan(l) || !(l > 0)) {   /* a rate so small its Lambda underflows */
            char hi[32];
            /* a mean over pairs is rounded: said to 6 digits */
            if (rwy_params_extended(&s->p))
                snprintf(hi, sizeof hi, "%.6g", top);
            else
                rwy_format_double(top, hi, sizeof hi);
            rwy_error(cmd, "%s: %g is out of range; allowed (0, %s) /h (3600 / %s)",
                      s->origin[kb], conv[i].beta, hi,
                      rwy_params_extended(&s->p) ? "the stream's mean separation" : "tsep");
            return RWY_EXIT_USAGE;
        }
        *conv[i].lambda = l;
    }
    return RWY_EXIT_OK;
}

/* --fleet into each stream whose own key was not given. */
static void finish_fleet(rwy_setup *s)
{
    if (!s->fleet_given)
        return;
    int kf = rwy_setup_key("fleet"), ks = rwy_setup_key("fleet-si"), kd = rwy_setup_key("fleet-dw");
    /* a stream so filled blames --fleet (or the file's line) for its fleet */
    if (!s->origin[ks][0]) {
        s->p.fleet_si = s->fleet;
        memcpy(s->origin[ks], s->origin[kf], RWY_MAX_ORIGIN);
    }
    if (!s->origin[kd][0]) {
        s->p.fleet_dw = s->fleet;
        memcpy(s->origin[kd], s->origin[kf], RWY_MAX_ORIGIN);
    }
}

static int hook_finish(void *ctx)
{
    rwy_setup_parse *sp = ctx;
    rwy_setup *s = sp->s;
    int rc;
    finish_fleet(s);
    s->p.drain = s->drain;
    /* the flags name the clearance's words; a given --clearance wins */
    if ((s->tau_delays || s->readback) && !s->origin[rwy_setup_key("clearance")][0])
        s->p.clearance = s->readback ? RWY_CLEAR_READBACK : RWY_CLEAR_MESSAGE;
    if (s->ideal && (rc = finish_ideal(s, sp->cmd)) != RWY_EXIT_OK)
        return rc;
    if ((rc = finish_rates(s, sp->cmd)) != RWY_EXIT_OK)
        return rc;
    char why[RWY_ERRLEN], tmp[RWY_MAX_ORIGIN];
    int bad[2] = { -1, -1 };
    if (rwy_params_check(&s->p, why, sizeof why, bad) != 0) {
        /* blame the key the user set, if the relation has one */
        int k = bad[0];
        if (k >= 0 && !s->origin[k][0] && bad[1] >= 0 && s->origin[bad[1]][0])
            k = bad[1];
        /* why starts with the key's name; the origin replaces it */
        const char *rest = strchr(why, ':');
        rwy_error(sp->cmd, "%s%s", k >= 0 ? origin_or_key(s, k, tmp, sizeof tmp)
                                          : "parameters", rest ? rest : why);
        return RWY_EXIT_USAGE;
    }
    if (!isfinite(s->p.horizon)) {
        rwy_error(sp->cmd, "horizon: must be finite");
        return RWY_EXIT_USAGE;
    }
    return RWY_EXIT_OK;
}

rwy_parse_hooks rwy_setup_hooks(rwy_setup_parse *sp)
{
    return (rwy_parse_hooks){ .config = hook_config, .on_set = hook_on_set,
                              .finish = hook_finish, .ctx = sp };
}

/* ---- help ------------------------------------------------------------------------------- */

void rwy_setup_help(FILE *f, const rwy_setup *s, const char *const *ex)
{
    char opt[96], text[RWY_KEY_TEXT + 600], val[RWY_KEY_TEXT], range[96];
    fprintf(f, "\nModel parameters (scenario keys; default, range):\n");
    for (size_t k = 0; k < rwy_n_param_keys; k++) {
        if (excluded(ex, k))
            continue;
        const rwy_param_key *pk = &rwy_param_keys[k];
        rwy_param_key_format(&s->p, (int)k, val, sizeof val);
        rwy_param_key_range((int)k, range, sizeof range);
        snprintf(opt, sizeof opt, "--%s %s", pk->name, key_arg(pk));
        snprintf(text, sizeof text, "%s [%s%s%s; %s]", pk->help, val,
                 *pk->unit ? " " : "", pk->unit, range);
        rwy_help_item(f, opt, 28, text);
    }
    fprintf(f, "\nScenario (also scenario keys; default):\n");
    for (size_t i = 0; i < N_EXTRA; i++) {
        size_t k = rwy_n_param_keys + i;
        if (excluded(ex, k))
            continue;
        if (extra_keys[i].def)
            snprintf(val, sizeof val, "%s", extra_keys[i].def);
        else
            key_value(s, k, val, sizeof val);
        rwy_opt_usage(&extra_keys[i], opt, sizeof opt);
        snprintf(text, sizeof text, "%s [%s]", extra_keys[i].help, val);
        rwy_help_item(f, opt, 28, text);
    }
}
