/* opt.c: reading, checking and describing options from their tables. */
#include "opt.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "../../src/params.h"
#include "cli.h"
#include "setup.h"

/* ---- values ----------------------------------------------------------------- */

int rwy_parse_uint(const char *text, uint64_t lo, uint64_t hi, uint64_t *out,
                   char *err, size_t errlen)
{
    char *end;
    errno = 0;
    /* digits only: strtoull would skip blanks and wrap a minus sign */
    unsigned long long v = strtoull(text, &end, 10);
    if (!(text[0] >= '0' && text[0] <= '9') || *end != '\0' || errno == ERANGE ||
        v < lo || v > hi) {
        snprintf(err, errlen, "'%s' is not an integer in [%llu, %llu]", text,
                 (unsigned long long)lo, (unsigned long long)hi);
        return -1;
    }
    *out = v;
    return 0;
}

int rwy_parse_list(const char *text, double *v, size_t max, size_t *n,
                   char *err, size_t errlen)
{
    char buf[512];
    if (strlen(text) >= sizeof buf) {
        snprintf(err, errlen, "'%.40s...' is longer than %zu characters", text,
                 sizeof buf - 1);
        return -1;
    }
    snprintf(buf, sizeof buf, "%s", text);
    *n = 0;
    if (!buf[0]) {
        snprintf(err, errlen, "'' is an empty list");
        return -1;
    }
    for (char *tok = buf, *next; tok; tok = next) {
        next = strchr(tok, ',');
        if (next)
            *next++ = '\0';
        if (!*tok) {
            snprintf(err, errlen, "'%s' has an empty value", text);
            return -1;
        }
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

bool rwy_range_holds(const rwy_range *r, double v)
{
    if (r->lo_open ? !(v > r->lo) : !(v >= r->lo))
        return false;
    return r->hi_open ? v < r->hi : v <= r->hi;
}

void rwy_range_text(const rwy_range *r, char *buf, size_t n)
{
    snprintf(buf, n, "%c%g, %g%c", r->lo_open ? '(' : '[', r->lo, r->hi,
             r->hi_open ? ')' : ']');
}

/* A range that excludes nothing: no bounds were declared. */
static bool range_unset(const rwy_range *r)
{
    return r->lo == 0 && r->hi == 0 && !r->lo_open && !r->hi_open;
}

static const char *unit_sep(const rwy_opt *o)
{
    return o->unit && *o->unit ? " " : "";
}

static const char *unit_of(const rwy_opt *o)
{
    return o->unit ? o->unit : "";
}

/* ---- fields --------------------------------------------------------------------- */

static void *field(const rwy_opt *o, void *base)
{
    return (char *)base + o->offset;
}

static const void *cfield(const rwy_opt *o, const void *base)
{
    return (const char *)base + o->offset;
}

static void store_uint(void *dst, size_t size, uint64_t v)
{
    switch (size) {
    case sizeof(uint8_t): { uint8_t x = (uint8_t)v; memcpy(dst, &x, size); break; }
    case sizeof(uint16_t): { uint16_t x = (uint16_t)v; memcpy(dst, &x, size); break; }
    case sizeof(uint32_t): { uint32_t x = (uint32_t)v; memcpy(dst, &x, size); break; }
    default: memcpy(dst, &v, sizeof v); break;
    }
}

static uint64_t load_uint(const void *src, size_t size)
{
    switch (size) {
    case sizeof(uint8_t): { uint8_t x; memcpy(&x, src, size); return x; }
    case sizeof(uint16_t): { uint16_t x; memcpy(&x, src, size); return x; }
    case sizeof(uint32_t): { uint32_t x; memcpy(&x, src, size); return x; }
    default: { uint64_t x; memcpy(&x, src, sizeof x); return x; }
    }
}

static size_t list_capacity(const rwy_opt *o)
{
    return o->size / sizeof(double);
}

/* "an engine", "a format": the noun of an enum's errors, from its name */
static const char *article(const char *noun)
{
    return strchr("aeiou", noun[0]) ? "an" : "a";
}

static void words_text(const char *const *w, char *buf, size_t n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; w[i] && used < n; i++)
        used += (size_t)snprintf(buf + used, n - used, "%s%s", i ? "|" : "", w[i]);
}

static int set_flag(bool *dst, const char *arg, char *err, size_t errlen)
{
    static const char *const yes[] = { "1", "true", "yes", "on" };
    static const char *const no[] = { "0", "false", "no", "off" };
    if (!arg) {
        *dst = true;
        return 0;
    }
    for (size_t i = 0; i < 4; i++) {
        if (strcasecmp(arg, yes[i]) == 0)
            return *dst = true, 0;
        if (strcasecmp(arg, no[i]) == 0)
            return *dst = false, 0;
    }
    snprintf(err, errlen, "'%s' is not a truth value; allowed true|false", arg);
    return -1;
}

static int set_real(const rwy_opt *o, double *dst, const char *arg, char *err,
                    size_t errlen)
{
    double v;
    char r[80];
    rwy_range_text(&o->range, r, sizeof r);
    if (rwy_parse_double(arg, &v) != 0) {
        snprintf(err, errlen, "'%s' is not a number; allowed %s%s%s", arg, r,
                 unit_sep(o), unit_of(o));
        return -1;
    }
    if (!range_unset(&o->range) && !rwy_range_holds(&o->range, v)) {
        snprintf(err, errlen, "'%s' is out of range; allowed %s%s%s", arg, r,
                 unit_sep(o), unit_of(o));
        return -1;
    }
    *dst = v;
    return 0;
}

static int set_enum(const rwy_opt *o, void *dst, const char *arg, char *err,
                    size_t errlen)
{
    for (int i = 0; o->words[i]; i++)
        if (strcasecmp(arg, o->words[i]) == 0) {
            memcpy(dst, &i, sizeof i);
            return 0;
        }
    char w[160];
    words_text(o->words, w, sizeof w);
    snprintf(err, errlen, "'%s' is not %s %s; allowed %s", arg, article(o->name),
             o->name, o->arg ? o->arg : w);
    return -1;
}

/* A model parameter's value, checked by the model's key table: the same
 * range and message for every command that takes it. */
static int set_model_key(int key, void *dst, size_t size, const char *arg,
                         char *err, size_t errlen)
{
    rwy_params p;
    rwy_params_default(&p);
    if (rwy_param_key_set(&p, key, arg, err, errlen) != 0)
        return -1;
    memcpy(dst, (const char *)&p + rwy_param_keys[key].offset, size);
    return 0;
}

static const char *const small_numbers[] = { "no", "one", "two", "three", "four" };

static void list_count_error(const rwy_opt *o, const char *arg, char *err,
                             size_t errlen, size_t want)
{
    if (o->what)
        snprintf(err, errlen, "'%s': need at least %s %s", arg,
                 want < 5 ? small_numbers[want] : "more", o->what);
    else
        snprintf(err, errlen, "'%s': need at least %zu values", arg, want);
}

/* A tuple's message: "'25,3' is not RADIUS,CEILING,SECONDS (3 values:
 * (0, 500], (0, 20], [60, 86400])". */
static void tuple_error(const rwy_opt *o, const char *arg, char *err, size_t errlen)
{
    size_t cap = list_capacity(o);
    size_t used = (size_t)snprintf(err, errlen, "'%s' is not %s (%zu %svalues", arg,
                                   o->what ? o->what : o->arg, cap,
                                   o->whole ? "whole " : "");
    char r[80];
    if (o->ranges) {
        for (size_t i = 0; i < cap && used < errlen; i++) {
            rwy_range_text(&o->ranges[i], r, sizeof r);
            used += (size_t)snprintf(err + used, errlen - used, "%s%s", i ? ", " : ": ", r);
        }
    } else if (!range_unset(&o->range) && used < errlen) {
        rwy_range_text(&o->range, r, sizeof r);
        used += (size_t)snprintf(err + used, errlen - used, " in %s", r);
    }
    if (used < errlen)
        snprintf(err + used, errlen - used, ")");
}

static int set_list(const rwy_opt *o, void *base, const char *arg, char *err,
                    size_t errlen)
{
    size_t cap = list_capacity(o), n;
    double v[256];
    if (cap > sizeof v / sizeof v[0])
        cap = sizeof v / sizeof v[0];
    if (rwy_parse_list(arg, v, cap, &n, err, errlen) != 0) {
        if (!o->counted && n == cap)
            tuple_error(o, arg, err, errlen);   /* too many for a tuple */
        return -1;
    }
    if (!o->counted && n != cap) {
        tuple_error(o, arg, err, errlen);
        return -1;
    }
    size_t least = o->min_n ? o->min_n : 1;
    if (o->counted && n < least) {
        list_count_error(o, arg, err, errlen, least);
        return -1;
    }
    int key = o->key ? rwy_param_key_find(o->key) : -1;
    for (size_t i = 0; i < n; i++) {
        char text[40];
        rwy_format_double(v[i], text, sizeof text);   /* exactly the value stored */
        for (size_t j = 0; o->distinct && j < i; j++)
            if (v[j] == v[i]) {
                snprintf(err, errlen, "'%s' names %s twice", arg, text);
                return -1;
            }
        if (key >= 0) {
            /* the key's own message: "0 is out of range; allowed (0, 1]" */
            double x;
            if (set_model_key(key, &x, sizeof x, text, err, errlen) != 0)
                return -1;
            continue;
        }
        const rwy_range *rg = o->ranges ? &o->ranges[i] : &o->range;
        bool bad = (!range_unset(rg) && !rwy_range_holds(rg, v[i])) ||
                   (o->whole && v[i] != floor(v[i]));
        if (bad && !o->counted) {
            tuple_error(o, arg, err, errlen);
            return -1;
        }
        if (bad) {
            char r[80];
            rwy_range_text(rg, r, sizeof r);
            snprintf(err, errlen, "%s is out of range; allowed %s%s%s%s", text, r,
                     unit_sep(o), unit_of(o), o->whole ? ", whole numbers" : "");
            return -1;
        }
        if (o->ascending && i > 0 && !(v[i] > v[i - 1])) {
            snprintf(err, errlen, "'%s': %s must be ascending", arg,
                     o->what ? o->what : "values");
            return -1;
        }
    }
    memcpy(field(o, base), v, n * sizeof v[0]);
    if (o->counted)
        memcpy((char *)base + o->count_offset, &n, sizeof n);
    return 0;
}

const rwy_opt *rwy_opt_resolve(const rwy_opt *o, rwy_opt *tmp)
{
    if (o->kind != RWY_OPT_KEY)
        return o;
    const char *name = o->key ? o->key : o->name;
    if (rwy_param_key_find(name) >= 0)
        return o;
    const rwy_opt *k = rwy_setup_extra_key(name);
    if (!k)
        return o;
    *tmp = *k;
    tmp->name = o->name;
    tmp->short_name = o->short_name;
    tmp->offset = o->offset;
    tmp->size = o->size;
    if (o->help)
        tmp->help = o->help;
    if (o->arg)
        tmp->arg = o->arg;
    if (o->def)
        tmp->def = o->def;
    return tmp;
}

int rwy_opt_set(const rwy_opt *o, void *base, const char *arg, char *err,
                size_t errlen)
{
    rwy_opt tmp;
    o = rwy_opt_resolve(o, &tmp);
    void *dst = field(o, base);
    switch (o->kind) {
    case RWY_OPT_FLAG:
        return set_flag(dst, arg, err, errlen);
    case RWY_OPT_UINT: {
        uint64_t v;
        if (rwy_parse_uint(arg, o->min, o->max, &v, err, errlen) != 0)
            return -1;
        store_uint(dst, o->size, v);
        return 0;
    }
    case RWY_OPT_REAL:
        return set_real(o, dst, arg, err, errlen);
    case RWY_OPT_ENUM:
        return set_enum(o, dst, arg, err, errlen);
    case RWY_OPT_LIST:
        return set_list(o, base, arg, err, errlen);
    case RWY_OPT_PATH:
        if (!*arg) {
            snprintf(err, errlen, "'': an empty file name");
            return -1;
        }
        if ((o->io & RWY_IO_FILE_ONLY) && strcmp(arg, "-") == 0) {
            snprintf(err, errlen, "'-': needs a file, not standard %s",
                     o->io & RWY_IO_OUT ? "output" : "input");
            return -1;
        }
        memcpy(dst, &arg, sizeof arg);
        return 0;
    case RWY_OPT_STRING:
        memcpy(dst, &arg, sizeof arg);
        return 0;
    case RWY_OPT_KEY: {
        int key = rwy_param_key_find(o->key ? o->key : o->name);
        if (key < 0) {
            snprintf(err, errlen, "no scenario key '%s' (a bug)", o->key ? o->key : o->name);
            return -1;
        }
        return set_model_key(key, dst, o->size, arg, err, errlen);
    }
    case RWY_OPT_CUSTOM:
        return o->parse(dst, arg, err, errlen);
    case RWY_OPT_GROUP:
        break;
    }
    snprintf(err, errlen, "an option group takes no value (a bug)");
    return -1;
}

void rwy_opt_default(const rwy_opt *o, const void *base, char *buf, size_t n)
{
    rwy_opt tmp;
    o = rwy_opt_resolve(o, &tmp);
    buf[0] = '\0';
    if (o->def) {
        snprintf(buf, n, "%s", o->def);
        return;
    }
    const void *src = cfield(o, base);
    char v[RWY_KEY_TEXT];
    switch (o->kind) {
    case RWY_OPT_UINT:
        snprintf(buf, n, "%llu%s%s", (unsigned long long)load_uint(src, o->size),
                 unit_sep(o), unit_of(o));
        break;
    case RWY_OPT_REAL: {
        double x;
        memcpy(&x, src, sizeof x);
        rwy_format_double(x, v, sizeof v);
        snprintf(buf, n, "%s%s%s", v, unit_sep(o), unit_of(o));
        break;
    }
    case RWY_OPT_KEY: {
        int key = rwy_param_key_find(o->key ? o->key : o->name);
        if (key < 0)
            break;
        rwy_params p;
        rwy_params_default(&p);
        memcpy((char *)&p + rwy_param_keys[key].offset, src, o->size);
        rwy_param_key_format(&p, key, v, sizeof v);
        const char *u = o->unit ? o->unit : rwy_param_keys[key].unit;
        if (strcmp(v, "none") == 0)
            u = "";   /* no speeds, no fleet: no unit */
        snprintf(buf, n, "%s%s%s", v, *u ? " " : "", u);
        break;
    }
    case RWY_OPT_ENUM: {
        int i;
        memcpy(&i, src, sizeof i);
        for (int k = 0; o->words[k]; k++)
            if (k == i)
                snprintf(buf, n, "%s", o->words[k]);
        break;
    }
    case RWY_OPT_LIST: {
        size_t cnt = list_capacity(o), used = 0;
        if (o->counted)
            memcpy(&cnt, (const char *)base + o->count_offset, sizeof cnt);
        const double *d = src;
        for (size_t i = 0; i < cnt && used < n; i++) {
            double x;
            memcpy(&x, d + i, sizeof x);
            rwy_format_double(x, v, sizeof v);
            used += (size_t)snprintf(buf + used, n - used, "%s%s", i ? "," : "", v);
        }
        break;
    }
    case RWY_OPT_PATH:
    case RWY_OPT_STRING: {
        const char *s;
        memcpy(&s, src, sizeof s);
        if (s)
            snprintf(buf, n, "%s", s);
        else if (o->io & RWY_IO_STDIO_DEFAULT)
            snprintf(buf, n, "standard %s", o->io & RWY_IO_OUT ? "output" : "input");
        break;
    }
    case RWY_OPT_CUSTOM:
        if (o->format)
            o->format(src, buf, n);
        break;
    case RWY_OPT_FLAG:
    case RWY_OPT_GROUP:
        break;
    }
}

static const char *arg_name(const rwy_opt *o, char *buf, size_t n)
{
    if (o->arg)
        return o->arg;
    if (o->kind == RWY_OPT_ENUM) {
        words_text(o->words, buf, n);
        return buf;
    }
    return o->kind == RWY_OPT_FLAG ? NULL : "X";
}

void rwy_opt_usage(const rwy_opt *o, char *buf, size_t n)
{
    char w[160];
    rwy_opt tmp;
    o = rwy_opt_resolve(o, &tmp);
    const char *a = arg_name(o, w, sizeof w);
    if (o->short_name)
        snprintf(buf, n, "-%c, --%s%s%s", o->short_name, o->name, a ? " " : "",
                 a ? a : "");
    else
        snprintf(buf, n, "--%s%s%s", o->name, a ? " " : "", a ? a : "");
}

bool rwy_opt_named(const char *want, const char *name)
{
    for (; *want && *name; want++, name++)
        if (*want != *name && !(*want == '_' && *name == '-') &&
            !(*want == '-' && *name == '_'))
            return false;
    return !*want && !*name;
}

/* ---- flattening --------------------------------------------------------------------
 * Groups are expanded in place, their offsets added to the group's, so the
 * parser and the help see one list of plain entries. */

typedef struct flat {
    rwy_opt o;
    void *base;
    size_t base_size;
    char typed[48];         /* as the command line spelled it last, or "" */
} flat;

typedef struct flat_list {
    flat v[RWY_MAX_OPTS];
    size_t n;
} flat_list;

static int flatten(flat_list *fl, const rwy_opt *opts, size_t n, void *base,
                   size_t base_size, size_t offset)
{
    for (size_t i = 0; i < n; i++) {
        if (opts[i].kind == RWY_OPT_GROUP) {
            if (flatten(fl, opts[i].group->opts, opts[i].group->n, base, base_size,
                        offset + opts[i].offset) != 0)
                return -1;
            continue;
        }
        if (fl->n == RWY_MAX_OPTS)
            return -1;
        flat *f = &fl->v[fl->n++];
        rwy_opt tmp;
        f->o = *rwy_opt_resolve(&opts[i], &tmp);
        f->o.offset += offset;
        if (f->o.counted)
            f->o.count_offset += offset;
        f->base = base;
        f->base_size = base_size;
        f->typed[0] = '\0';
    }
    return 0;
}

static int flatten_sets(flat_list *fl, const rwy_optset *sets, size_t n_sets)
{
    fl->n = 0;
    for (size_t s = 0; s < n_sets; s++)
        if (flatten(fl, sets[s].opts, sets[s].n, sets[s].base, sets[s].size, 0) != 0)
            return -1;
    return 0;
}

/* ---- parsing -------------------------------------------------------------------------- */

/* getopt_long values: options from 1000 by flat index. */
enum { VAL_OPT = 1000, VAL_CONFIG = 900, VAL_HELP = 901 };

static void report_getopt(const char *cmd, int c, const char *bad, const flat_list *fl)
{
    if (c == ':') {
        rwy_error(cmd, "%s: needs an argument", bad);
        return;
    }
    if (optopt >= VAL_OPT && (size_t)(optopt - VAL_OPT) < fl->n) {
        rwy_error(cmd, "--%s: takes no value", fl->v[optopt - VAL_OPT].o.name);
        return;
    }
    if (optopt && optopt < VAL_CONFIG) {
        rwy_error(cmd, "-%c: unknown option; see 'rwycap %s --help'", optopt, cmd);
        return;
    }
    /* an abbreviation that fits several options */
    char which[400] = "";
    size_t len = strcspn(bad + 2, "="), used = 0, hits = 0;
    for (size_t i = 0; strncmp(bad, "--", 2) == 0 && len > 0 && i < fl->n; i++)
        if (strncmp(fl->v[i].o.name, bad + 2, len) == 0 && used < sizeof which) {
            used += (size_t)snprintf(which + used, sizeof which - used, "%s--%s",
                                     hits ? ", " : "", fl->v[i].o.name);
            hits++;
        }
    if (hits > 1)
        rwy_error(cmd, "%.*s: ambiguous; could be %s", (int)(len + 2), bad, which);
    else
        rwy_error(cmd, "%s: unknown option; see 'rwycap %s --help'", bad, cmd);
}

/* The option getopt just returned as the command line spells it: "--pa",
 * an abbreviation "--thr", or "-o". */
static void typed_name(char **argv, int c, char *buf, size_t n)
{
    bool separate = optarg && optind >= 2 && argv[optind - 1] == optarg;
    const char *tok = argv[optind - 1 - separate];
    if (strncmp(tok, "--", 2) == 0)
        snprintf(buf, n, "%.*s", (int)strcspn(tok, "="), tok);
    else if (c > 0 && c < 128)
        snprintf(buf, n, "-%c", c);
    else
        snprintf(buf, n, "%.40s", tok);
}

static void collect_paths(const flat_list *fl, rwy_parsed *out)
{
    out->n_paths = 0;
    for (size_t i = 0; i < fl->n && out->n_paths < RWY_MAX_PATHS; i++) {
        const flat *f = &fl->v[i];
        if (f->o.kind != RWY_OPT_PATH || !(f->o.io & (RWY_IO_IN | RWY_IO_OUT)))
            continue;
        const char *p;
        memcpy(&p, cfield(&f->o, f->base), sizeof p);
        if (!p && (f->o.io & RWY_IO_STDIO_DEFAULT))
            p = "-";
        if (!p)
            continue;
        rwy_path_use *u = &out->path[out->n_paths++];
        *u = (rwy_path_use){ .path = p, .io = f->o.io };
        if (f->typed[0])
            snprintf(u->opt, sizeof u->opt, "%s", f->typed);
        else
            snprintf(u->opt, sizeof u->opt, "--%s", f->o.name);
    }
}

int rwy_opt_parse(int argc, char **argv, const rwy_optset *sets, size_t n_sets,
                  const rwy_parse_hooks *hooks, rwy_parsed *out)
{
    const char *cmd = argv[0];
    flat_list *fl = malloc(sizeof *fl);
    struct option *lo = calloc(RWY_MAX_OPTS + 3, sizeof *lo);
    int rc = RWY_EXIT_USAGE;
    *out = (rwy_parsed){ 0 };
    if (!fl || !lo) {
        rwy_error(cmd, "out of memory");
        rc = RWY_EXIT_FAIL;
        goto out;
    }
    if (flatten_sets(fl, sets, n_sets) != 0) {
        rwy_error(cmd, "more than %d options (a bug)", RWY_MAX_OPTS);
        rc = RWY_EXIT_FAIL;
        goto out;
    }
    char shorts[2 * RWY_MAX_OPTS + 4] = ":";  /* ':' reports a missing argument */
    size_t ns = 1, nl = 0;
    for (size_t i = 0; i < fl->n; i++) {
        const rwy_opt *o = &fl->v[i].o;
        bool flag = o->kind == RWY_OPT_FLAG;
        lo[nl++] = (struct option){ o->name, flag ? no_argument : required_argument,
                                    NULL, VAL_OPT + (int)i };
        if (o->short_name) {
            shorts[ns++] = (char)o->short_name;
            if (!flag)
                shorts[ns++] = ':';
        }
    }
    if (hooks && hooks->config)
        lo[nl++] = (struct option){ "config", required_argument, NULL, VAL_CONFIG };
    lo[nl++] = (struct option){ "help", no_argument, NULL, VAL_HELP };
    shorts[ns++] = 'h';
    shorts[ns] = '\0';

    /* Pass 1: help, and the scenario file the other options override. */
    opterr = 0;
    optind = 1;
    int c;
    const char *config = NULL;
    while ((c = getopt_long(argc, argv, shorts, lo, NULL)) != -1) {
        if (c == VAL_HELP || c == 'h') {
            rc = RWY_EXIT_HELP;
            goto out;
        }
        if (c == VAL_CONFIG && (rc = hooks->config(hooks->ctx, optarg)) != RWY_EXIT_OK)
            goto out;
        if (c == VAL_CONFIG)
            config = optarg;
    }
    /* Pass 2: every other option, in order. */
    optind = 1;
    rc = RWY_EXIT_USAGE;
    while ((c = getopt_long(argc, argv, shorts, lo, NULL)) != -1) {
        const char *bad = argv[optind - 1];
        if (c == '?' || c == ':') {
            report_getopt(cmd, c, bad, fl);
            goto out;
        }
        if (c == VAL_CONFIG)
            continue;
        size_t i = (size_t)(c - VAL_OPT);
        if (c < VAL_OPT)
            for (i = 0; i < fl->n && fl->v[i].o.short_name != c; i++)
                ;
        if (i >= fl->n) {
            rwy_error(cmd, "%s: unknown option; see 'rwycap %s --help'", bad, cmd);
            goto out;
        }
        flat *f = &fl->v[i];
        char why[RWY_ERRLEN];
        typed_name(argv, c, f->typed, sizeof f->typed);
        if (rwy_opt_set(&f->o, f->base, f->o.kind == RWY_OPT_FLAG ? NULL : optarg,
                        why, sizeof why) != 0) {
            rwy_error(cmd, "%s: %s", f->typed, why);
            goto out;
        }
        if (!rwy_parsed_given(out, f->o.name))   /* at most one per option */
            out->given[out->n_given++] = f->o.name;
        if (hooks && hooks->on_set)
            hooks->on_set(hooks->ctx, f->base, f->o.name);
    }
    out->first_operand = optind;
    collect_paths(fl, out);
    if (config && out->n_paths < RWY_MAX_PATHS)
        out->path[out->n_paths++] = (rwy_path_use){ "--config", config, RWY_IO_IN };
    rc = hooks && hooks->finish ? hooks->finish(hooks->ctx) : RWY_EXIT_OK;
out:
    free(lo);
    free(fl);
    return rc;
}

bool rwy_parsed_given(const rwy_parsed *p, const char *name)
{
    for (size_t i = 0; i < p->n_given; i++)
        if (strcmp(p->given[i], name) == 0)
            return true;
    return false;
}

/* Whether two files named by a and b (of the io kinds given) are one:
 * standard output twice; the same existing regular file (devices such as
 * /dev/null take any number of writers); or the same name in the same
 * folder for files not made yet. */
static bool same_file(const char *a, unsigned ia, const char *b, unsigned ib)
{
    if (strcmp(a, "-") == 0 || strcmp(b, "-") == 0)
        return strcmp(a, b) == 0 && (ia & RWY_IO_OUT) && (ib & RWY_IO_OUT);
    struct stat sa, sb;
    bool ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
    if (ea && eb)
        return S_ISREG(sa.st_mode) && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    if (ea != eb)
        return false;
    const char *ba = strrchr(a, '/'), *bb = strrchr(b, '/');
    ba = ba ? ba + 1 : a;
    bb = bb ? bb + 1 : b;
    if (strcmp(ba, bb) != 0)
        return false;
    char da[4096], db[4096];
    snprintf(da, sizeof da, "%.*s", ba == a ? 1 : (int)(ba - a), ba == a ? "." : a);
    snprintf(db, sizeof db, "%.*s", bb == b ? 1 : (int)(bb - b), bb == b ? "." : b);
    if (stat(da, &sa) == 0 && stat(db, &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    return strcmp(da, db) == 0;
}

bool rwy_same_file(const char *out, const char *in)
{
    return same_file(out, RWY_IO_OUT, in, RWY_IO_IN);
}

int rwy_parsed_check_paths(const rwy_parsed *p, const char *cmd, int argc,
                           char **argv)
{
    for (size_t i = 0; i < p->n_paths; i++) {
        const rwy_path_use *a = &p->path[i];
        if (!(a->io & RWY_IO_OUT))
            continue;
        for (size_t j = 0; j < p->n_paths; j++) {
            const rwy_path_use *b = &p->path[j];
            if (j == i || (j < i && (b->io & RWY_IO_OUT)) ||
                !same_file(a->path, a->io, b->path, b->io))
                continue;
            rwy_error(cmd, "%s %s: also given to %s; %s", a->opt, a->path, b->opt,
                      b->io & RWY_IO_OUT ? "give each output a file of its own"
                                         : "an output must not replace an input");
            return RWY_EXIT_USAGE;
        }
        for (int k = p->first_operand; k < argc; k++)
            if (same_file(a->path, a->io, argv[k], RWY_IO_IN)) {
                rwy_error(cmd, "%s %s: the same file as the input %s; an output "
                          "must not replace an input", a->opt, a->path, argv[k]);
                return RWY_EXIT_USAGE;
            }
    }
    return RWY_EXIT_OK;
}

/* The help of an entry: its own, or a model key's. */
static const char *help_text(const rwy_opt *o)
{
    if (o->help)
        return o->help;
    if (o->kind == RWY_OPT_KEY) {
        int key = rwy_param_key_find(o->key ? o->key : o->name);
        if (key >= 0)
            return rwy_param_keys[key].help;
    }
    return "";
}

/* ---- checking the tables ---------------------------------------------------------------- */

static int check_entry(const rwy_opt *o, char *err, size_t n)
{
    const char *why = NULL;
    switch (o->kind) {
    case RWY_OPT_FLAG: why = o->size == sizeof(bool) ? NULL : "a flag's field is not a bool"; break;
    case RWY_OPT_UINT:
        why = (o->size == 1 || o->size == 2 || o->size == 4 || o->size == 8) && o->min <= o->max
                  ? NULL : "an integer's field width or bounds";
        break;
    case RWY_OPT_REAL: why = o->size == sizeof(double) ? NULL : "a real's field is not a double"; break;
    case RWY_OPT_ENUM:
        why = o->size == sizeof(int) && o->words && o->words[0] ? NULL : "an enum without words";
        break;
    case RWY_OPT_LIST:
        why = o->size % sizeof(double) == 0 && o->size > 0 ? NULL : "a list's field is not doubles";
        if (!why && o->key && rwy_param_key_find(o->key) < 0)
            why = "a list checked by an unknown key";
        break;
    case RWY_OPT_STRING:
    case RWY_OPT_PATH: why = o->size == sizeof(char *) ? NULL : "a text's field is not a pointer"; break;
    case RWY_OPT_KEY: {
        int k = rwy_param_key_find(o->key ? o->key : o->name);
        size_t want = k >= 0 ? rwy_param_key_size(k) : 0;
        why = k < 0 ? "an unknown scenario key" : o->size != want ? "a key's field size" : NULL;
        break;
    }
    case RWY_OPT_CUSTOM: why = o->parse ? NULL : "a custom option without a parser"; break;
    case RWY_OPT_GROUP: why = "a group left after flattening"; break;
    }
    if (!why && !o->name)
        why = "no name";
    if (!why && !*help_text(o))
        why = "no help";
    if (why)
        snprintf(err, n, "--%s: %s", o->name ? o->name : "?", why);
    return why ? -1 : 0;
}

/* The default shown in help, read back by the option, gives the field's
 * value again (where the default is the value, not a description). */
static int check_default(const flat *f, char *err, size_t n)
{
    const rwy_opt *o = &f->o;
    if (o->def || o->kind == RWY_OPT_FLAG || o->kind == RWY_OPT_STRING ||
        o->kind == RWY_OPT_PATH || (o->kind == RWY_OPT_CUSTOM && !o->format) ||
        !f->base_size)
        return 0;
    char text[256], why[320];
    rwy_opt plain = *o;
    plain.unit = NULL;
    rwy_opt_default(&plain, f->base, text, sizeof text);
    char *sp = o->kind == RWY_OPT_KEY ? strchr(text, ' ') : NULL;
    if (sp)
        *sp = '\0';   /* the key's unit */
    if (!text[0])
        return 0;
    unsigned char *copy = malloc(f->base_size);
    if (!copy)
        return 0;
    memcpy(copy, f->base, f->base_size);
    size_t bytes = o->size;
    if (o->counted) {
        size_t cnt;
        memcpy(&cnt, (const char *)f->base + o->count_offset, sizeof cnt);
        bytes = cnt * sizeof(double);
    }
    int rc = 0;
    if (rwy_opt_set(&plain, copy, text, why, sizeof why) != 0) {
        snprintf(err, n, "--%s: its default '%s' is refused: %s", o->name, text, why);
        rc = -1;
    } else if (memcmp(copy + o->offset, (const char *)f->base + o->offset, bytes) != 0 ||
               (o->counted && memcmp(copy + o->count_offset,
                                     (const char *)f->base + o->count_offset,
                                     sizeof(size_t)) != 0)) {
        snprintf(err, n, "--%s: its default '%s' reads back as another value", o->name, text);
        rc = -1;
    }
    free(copy);
    return rc;
}

int rwy_opt_check(const rwy_optset *sets, size_t n_sets, char *err, size_t errlen)
{
    flat_list *fl = malloc(sizeof *fl);
    if (!fl || flatten_sets(fl, sets, n_sets) != 0) {
        free(fl);
        snprintf(err, errlen, "more than %d options", RWY_MAX_OPTS);
        return -1;
    }
    int rc = 0;
    for (size_t i = 0; i < fl->n && rc == 0; i++) {
        const rwy_opt *o = &fl->v[i].o;
        if (check_entry(o, err, errlen) != 0 || check_default(&fl->v[i], err, errlen) != 0)
            rc = -1;
        for (size_t j = 0; j < i && rc == 0; j++) {
            const rwy_opt *p = &fl->v[j].o;
            if (strcmp(o->name, p->name) == 0 || strcmp(o->name, "help") == 0 ||
                strcmp(o->name, "config") == 0 ||
                (o->short_name && (o->short_name == p->short_name || o->short_name == 'h'))) {
                snprintf(err, errlen, "--%s: its name is taken", o->name);
                rc = -1;
            }
        }
    }
    free(fl);
    return rc;
}

/* ---- help ------------------------------------------------------------------------------ */

void rwy_help_item(FILE *f, const char *item, int col, const char *text)
{
    enum { WIDTH = 79 };
    int used = fprintf(f, "  %s", item);
    if (used > col - 2) {
        fputc('\n', f);
        used = 0;
    }
    fprintf(f, "%*s", col - used, "");
    const char *p = text;
    while (*p) {
        size_t room = (size_t)(WIDTH - col), n = strlen(p);
        if (n > room) {
            /* the last blank that fits, not inside a short bracket such
             * as "[1; (0, 1]]", which stays on one line */
            size_t cut = 0, keep_to = 0;
            for (size_t i = 0; i <= room; i++) {
                if ((p[i] == '[' || p[i] == '(') && i >= keep_to) {
                    size_t close = i, depth = 0;
                    for (; p[close]; close++) {
                        depth += (p[close] == '[' || p[close] == '(');
                        depth -= (p[close] == ']' || p[close] == ')');
                        if (depth == 0)
                            break;
                    }
                    if (close - i <= 24)
                        keep_to = close;
                }
                if (p[i] == ' ' && i >= keep_to)
                    cut = i;
            }
            n = cut ? cut : strcspn(p, " ");
        }
        fprintf(f, "%.*s\n", (int)n, p);
        p += n;
        while (*p == ' ')
            p++;
        if (*p)
            fprintf(f, "%*s", col, "");
    }
    if (!*text)
        fputc('\n', f);
}

void rwy_opt_help(FILE *f, const rwy_optset *set)
{
    flat_list *fl = malloc(sizeof *fl);
    if (!fl || flatten_sets(fl, set, 1) != 0) {
        free(fl);
        return;
    }
    for (size_t i = 0; i < fl->n; i++) {
        const flat *x = &fl->v[i];
        char usage[128], def[256], text[768];
        rwy_opt_usage(&x->o, usage, sizeof usage);
        rwy_opt_default(&x->o, x->base, def, sizeof def);
        if (def[0])
            snprintf(text, sizeof text, "%s (default: %s)", help_text(&x->o), def);
        else
            snprintf(text, sizeof text, "%s", help_text(&x->o));
        rwy_help_item(f, usage, 28, text);
    }
    free(fl);
}
