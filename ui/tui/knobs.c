/* knobs.c: the parameters a person turns in the live view.  Each knob
 * edits one scenario key of the running engine through
 * rwy_engine_set_params(), so the model's own checks decide what is
 * allowed, and the change holds from the current instant on. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "../../src/pairs.h"
#include "../../src/sched.h"

#include "tui.h"

const tui_knob tui_knobs[] = {
    { .key = "lambda-si", .label = "Λ_SI", .ascii = "Lambda_SI", .step = 1.25, .mult = true },
    { .key = "lambda-dw", .label = "Λ_DW", .ascii = "Lambda_DW", .step = 1.25, .mult = true },
    { .key = "pa", .label = "P_A", .ascii = "P_A", .step = 0.05 },
    { .key = "mu-on", .label = "μ_on", .ascii = "mu_on", .step = 1.25, .mult = true },
    { .key = "latency", .label = "ε", .ascii = "eps", .step = 0.1 },
    { .key = "tau-mean", .label = "τ mean", .ascii = "tau mean", .step = 0.25 },
    { .key = "tau-sd", .label = "τ sd", .ascii = "tau sd", .step = 0.25 },
    { .key = "tau-min", .label = "τ min", .ascii = "tau min", .step = 0.25 },
    { .key = "tau-max", .label = "τ max", .ascii = "tau max", .step = 0.25 },
    { .key = "pilot-mean", .label = "η mean", .ascii = "eta mean", .step = 0.5 },
    { .key = "pilot-shape", .label = "η shape", .ascii = "eta shape", .step = 0.5 },
    /* beyond the paper (doc/model.md): the wind and how separation holds
     * in it, runway occupancy and the heavy share */
    { .key = "headwind", .label = "headwind", .ascii = "headwind", .step = 5 },
    { .key = "separation", .label = "separation", .ascii = "separation", .step = 1 },
    { .key = "rot", .label = "ROT mean", .ascii = "ROT mean", .step = 2, .part = 0 },
    { .key = "rot", .label = "ROT sd", .ascii = "ROT sd", .step = 1, .part = 1 },
    { .key = "fleet-si", .label = "SI heavy", .ascii = "SI heavy", .step = 0.05, .cls = "heavy" },
    { .key = "fleet-dw", .label = "DW heavy", .ascii = "DW heavy", .step = 0.05, .cls = "heavy" },
};
const size_t tui_n_knobs = sizeof tui_knobs / sizeof tui_knobs[0];

/* A fleet knob's stream: 0 straight-in, 1 downwind. */
static int knob_stream(size_t k)
{
    return strcmp(tui_knobs[k].key, "fleet-dw") == 0;
}

static rwy_key_kind knob_kind(size_t k)
{
    return rwy_param_keys[rwy_param_key_find(tui_knobs[k].key)].kind;
}

/* The class a share knob turns in p's table: its own name ("heavy" in the
 * paper's table and any of one's own), ICAO's H or RECAT-EU's B (upper
 * heavy) in theirs; NULL when the table has no such class. */
static const char *knob_class(const rwy_params *p, size_t k)
{
    const char *cls = memcmp(&p->wake, &rwy_wake_icao, sizeof p->wake) == 0        ? "H"
                      : memcmp(&p->wake, &rwy_wake_recat_eu, sizeof p->wake) == 0 ? "B"
                                                                                 : tui_knobs[k].cls;
    return rwy_wake_find(&p->wake, cls) >= 0 ? cls : NULL;
}

/* A rate knob's stream: the downwind one's. */
static bool rate_dw(size_t k)
{
    return strcmp(tui_knobs[k].key, "lambda-dw") == 0;
}

static double knob_get(const rwy_params *p, size_t k)
{
    int key = rwy_param_key_find(tui_knobs[k].key);
    const void *f = (const char *)p + rwy_param_keys[key].offset;
    if (knob_kind(k) == RWY_KEY_ROT) {
        const rwy_rot *r = f;
        return r->n > 0 ? NAN : tui_knobs[k].part == 0 ? r->mean : r->sd;
    }
    if (knob_kind(k) == RWY_KEY_FLEET)
        return knob_class(p, k) ? rwy_fleet_share(f, knob_class(p, k)) : NAN;
    if (knob_kind(k) == RWY_KEY_ENUM)
        return *(const int *)f;
    char buf[48];
    double v = NAN;
    rwy_param_key_format(p, key, buf, sizeof buf);
    rwy_parse_double(buf, &v);
    return v;
}

/* The key's text with knob k's part at v (the whole key goes through the
 * model's parser, so its checks decide): a pair with one element
 * replaced; a fleet with one share set, the others scaled to the rest. */
static void knob_text(const tui *t, const rwy_params *p, size_t k, double v, char *buf,
                      size_t n)
{
    int key = rwy_param_key_find(tui_knobs[k].key), part = tui_knobs[k].part;
    const void *fp = (const char *)p + rwy_param_keys[key].offset;
    if (knob_kind(k) == RWY_KEY_ROT) {
        const rwy_rot *r = fp;
        snprintf(buf, n, "%.10g,%.10g", part == 0 ? v : r->mean, part == 1 ? v : r->sd);
        return;
    }
    if (knob_kind(k) == RWY_KEY_ENUM) {
        /* a word: the step's, round the list */
        const char *const *w = rwy_param_keys[key].words;
        int nw = 0;
        while (w[nw])
            nw++;
        snprintf(buf, n, "%s", w[(((int)v % nw) + nw) % nw]);
        return;
    }
    if (knob_kind(k) != RWY_KEY_FLEET) {
        snprintf(buf, n, "%.10g", v);
        return;
    }
    const rwy_fleet *f = fp;
    const char *cls = knob_class(p, k);
    if (!cls) {
        snprintf(buf, n, "none");
        return;
    }
    double rest = 0;
    for (int c = 0; c < f->n; c++)
        rest += strcmp(f->names[c], cls) == 0 ? 0 : f->share[c];
    /* all of one class now: the others as they were before */
    const rwy_fleet *memo = &t->fleet_memo[knob_stream(k)];
    if (!(rest > 0) && memo->n > 0) {
        f = memo;
        for (int c = 0; c < f->n; c++)
            rest += strcmp(f->names[c], cls) == 0 ? 0 : f->share[c];
    }
    /* the rest: the others in their proportions, or the table's reference
     * class (else its first other class after the first) */
    const char *fill = p->wake.ref >= 0 && strcmp(p->wake.names[p->wake.ref], cls) != 0
                           ? p->wake.names[p->wake.ref]
                           : NULL;
    for (int c = 0; c < p->wake.n && !fill; c++)
        if (strcmp(p->wake.names[c], cls) != 0 && (c > 0 || p->wake.n < 2))
            fill = p->wake.names[c];
    size_t used = 0;
    if (v > 0)
        used += (size_t)snprintf(buf, n, "%s=%.10g", cls, v);
    for (int c = 0; c < f->n && rest > 0 && used < n; c++)
        if (strcmp(f->names[c], cls) != 0)
            used += (size_t)snprintf(buf + used, n - used, "%s%s=%.10g", used ? "," : "",
                                     f->names[c], f->share[c] / rest * (1 - v));
    if (!(rest > 0) && v < 1 && fill && used < n)
        used += (size_t)snprintf(buf + used, n - used, "%s%s=%.10g", used ? "," : "", fill,
                                 1 - v);
    if (used == 0)
        snprintf(buf, n, "none");
}

/* Whether knob k is an arrival rate (Lambda, or beta when the view says). */
static bool is_rate(size_t k)
{
    return strncmp(tui_knobs[k].key, "lambda-", 7) == 0;
}

const char *tui_knob_label(const tui *t, size_t k)
{
    if (is_rate(k) && t->rates_beta) {
        bool si = strcmp(tui_knobs[k].key, "lambda-si") == 0;
        return t->utf8 ? (si ? "β_SI" : "β_DW") : (si ? "beta_SI" : "beta_DW");
    }
    return t->utf8 ? tui_knobs[k].label : tui_knobs[k].ascii;
}

void tui_knob_value(const tui *t, size_t k, char *buf, size_t n)
{
    const rwy_params *p = rwy_engine_params(t->e);
    int key = rwy_param_key_find(tui_knobs[k].key);
    const char *unit = rwy_param_keys[key].unit;
    double v = knob_get(p, k);
    if (is_rate(k) && t->rates_beta)
        snprintf(buf, n, "%.1f /h  (%s %.4g)", rwy_params_beta(p, rate_dw(k), v),
                 t->utf8 ? "Λ" : "Lambda", v);
    else if (is_rate(k))
        snprintf(buf, n, "%.4g /h  (%s %.1f /h)", v, t->utf8 ? "β" : "beta",
                 rwy_params_beta(p, rate_dw(k), v));
    else if (knob_kind(k) == RWY_KEY_ENUM)
        rwy_param_key_format(p, key, buf, n);
    else if (knob_kind(k) == RWY_KEY_FLEET && !rwy_params_has_fleet(knob_stream(k) ? &p->fleet_dw
                                                                                  : &p->fleet_si) &&
             rwy_params_any_fleet(p) && p->wake.ref >= 0)
        /* the other stream's fleet makes this one all of the reference class */
    {
        char share[16] = "-";
        if (knob_class(p, k))
            snprintf(share, sizeof share, "%.2f", v);
        snprintf(buf, n, "%s (all %s)", share, p->wake.names[p->wake.ref]);
    }
    else if (knob_kind(k) == RWY_KEY_FLEET && !knob_class(p, k))
        snprintf(buf, n, "- (no heavy class)");
    else if (knob_kind(k) == RWY_KEY_FLEET && rwy_params_has_fleet(knob_stream(k) ? &p->fleet_dw
                                                                                 : &p->fleet_si))
        snprintf(buf, n, "%.2f", v);   /* a share of the stream's fleet */
    else if (knob_kind(k) == RWY_KEY_FLEET)
        snprintf(buf, n, "%.2f (no fleet)", v);
    else if (knob_kind(k) == RWY_KEY_ROT && isnan(v))
        snprintf(buf, n, "by class");
    else if (knob_kind(k) == RWY_KEY_ROT && tui_knobs[k].part == 0 && v == 0)
        snprintf(buf, n, "0 s (off)");
    else
        snprintf(buf, n, "%.6g%s%s", v, *unit ? " " : "", unit);
}

int tui_apply(tui *t, const rwy_params *p, const char *what)
{
    char err[256];
    if (rwy_engine_set_params(t->e, p, err, sizeof err) != RWY_OK) {
        tui_say(t, "refused: %s", err);
        return -1;
    }
    tui_log(t, TUI_C_TITLE, "%s (from now on)", what);
    /* on the key line too (a refusal shown there before is gone) */
    tui_say(t, "%s (from now on)", what);
    if (t->n_changes == sizeof t->changes / sizeof t->changes[0]) {
        memmove(t->changes, t->changes + 1, sizeof t->changes - sizeof t->changes[0]);
        t->n_changes--;
    }
    t->changes[t->n_changes++] = rwy_engine_now(t->e);
    tui_estimate_restart(t);
    t->dirty = true;
    return 0;
}

/* A typed beta as the Lambda it means: 0, or -1 with why in err (a beta
 * at or beyond the stream's ceiling 3600 / E[its separation] has no
 * Lambda). */
static int beta_text(const rwy_params *p, bool dw, const char *text, char *lambda, size_t n,
                     char *err, size_t errlen)
{
    double b, top = rwy_params_beta_top(p, dw);
    if (rwy_parse_double(text, &b) != 0) {
        snprintf(err, errlen, "'%s' is not a finite decimal number; allowed (0, %g) /h", text,
                 top);
        return -1;
    }
    if (!(b > 0 && b < top)) {
        snprintf(err, errlen, "'%s' is out of range; allowed (0, %g) /h (below 3600 / %s)",
                 text, top, rwy_params_extended(p) ? "E[separation]" : "T_sep");
        return -1;
    }
    snprintf(lambda, n, "%.10g", rwy_params_lambda(p, dw, b));
    return 0;
}

/* Sets key k's whole text (value) and says what changed from old. */
/* Knob k's value in p as the log writes it: beta or a part to 4 digits,
 * else the key's own text. */
static void knob_log_value(const tui *t, const rwy_params *p, size_t k, char *buf, size_t n)
{
    if (is_rate(k) && t->rates_beta)
        snprintf(buf, n, "%.1f", rwy_params_beta(p, rate_dw(k), knob_get(p, k)));
    else if (knob_kind(k) == RWY_KEY_ROT || knob_kind(k) == RWY_KEY_FLEET)
        snprintf(buf, n, "%.4g", knob_get(p, k));
    else
        rwy_param_key_format(p, rwy_param_key_find(tui_knobs[k].key), buf, n);
}

/* Whether a fleet has a class other than share knob k's own. */
static bool has_others(const rwy_params *p, const rwy_fleet *f, size_t k)
{
    const char *cls = knob_class(p, k);
    for (int c = 0; c < f->n; c++)
        if (!cls || strcmp(f->names[c], cls) != 0)
            return true;
    return false;
}

/* Sets key k's whole text (value) and logs what changed; typed: as the
 * person typed it (a whole fleet is logged as the fleet). */
static void set_whole(tui *t, size_t k, const char *value, bool typed)
{
    const rwy_params *before = rwy_engine_params(t->e);
    rwy_params p = *before;
    int key = rwy_param_key_find(tui_knobs[k].key);
    const char *label = tui_knob_label(t, k);
    char err[200], what[200], old[48], now[48];
    /* refusals name the knob as the screen shows it */
    if (rwy_param_key_set(&p, key, value, err, sizeof err) != 0) {
        tui_say(t, "%s: %s", label, err);
        return;
    }
    /* the new value as the old one is written, not as typed */
    knob_log_value(t, before, k, old, sizeof old);
    knob_log_value(t, &p, k, now, sizeof now);
    snprintf(what, sizeof what, "%s %s -> %s", label, old, now);
    /* fleet keys only: other fields are not fleets */
    bool fleet = knob_kind(k) == RWY_KEY_FLEET;
    const rwy_fleet *was = fleet ? (const void *)((const char *)before +
                                                   rwy_param_keys[key].offset) : NULL;
    const rwy_fleet *is = fleet ? (const void *)((const char *)&p + rwy_param_keys[key].offset)
                                : NULL;
    /* a whole fleet typed: the fleet, not just the knob's share, changed */
    if (typed && fleet && (strchr(value, '=') || strcasecmp(value, "none") == 0)) {
        char a[RWY_KEY_TEXT], b[RWY_KEY_TEXT];
        rwy_param_key_format(before, key, a, sizeof a);
        rwy_param_key_format(&p, key, b, sizeof b);
        snprintf(what, sizeof what, "%s fleet %.80s -> %.80s", knob_stream(k) ? "DW" : "SI",
                 a, b);
    }
    /* the fleet after or before, whichever has other classes: the memo */
    bool remember = fleet && (has_others(&p, is, k) || has_others(before, was, k));
    rwy_fleet keep = { 0 };
    if (remember)
        keep = has_others(&p, is, k) ? *is : *was;
    if (tui_apply(t, &p, what) == 0 && remember)
        t->fleet_memo[knob_stream(k)] = keep;
}

/* Typed text: a beta as its Lambda, a part (one occupancy figure, one
 * share) within its key's whole text; anything else as it is. */
static void set_text(tui *t, size_t k, const char *text)
{
    const rwy_params *p = rwy_engine_params(t->e);
    const char *label = tui_knob_label(t, k);
    char err[200], whole[160];
    const char *value = text;
    if (is_rate(k) && t->rates_beta) {
        if (beta_text(p, rate_dw(k), text, whole, sizeof whole, err, sizeof err) != 0) {
            tui_say(t, "%s: %s", label, err);
            return;
        }
        value = whole;
    } else if ((knob_kind(k) == RWY_KEY_ROT || knob_kind(k) == RWY_KEY_FLEET) &&
               !strchr(text, '=') && strcasecmp(text, "none") != 0) {
        /* a whole fleet, CLASS=SHARE,..., or none goes as it is */
        double v;
        if (rwy_parse_double(text, &v) != 0) {
            tui_say(t, "%s: '%s' is not a finite decimal number", label, text);
            return;
        }
        if (knob_kind(k) == RWY_KEY_FLEET && !(v >= 0 && v <= 1)) {
            tui_say(t, "%s: '%s' is out of range; allowed a share in [0, 1], or a fleet "
                    "CLASS=SHARE,...", label, text);
            return;
        }
        knob_text(t, p, k, v, whole, sizeof whole);
        value = whole;
    }
    set_whole(t, k, value, value == text);
}

void tui_knob_step(tui *t, size_t k, int steps)
{
    const tui_knob *kn = &tui_knobs[k];
    const rwy_params *p = rwy_engine_params(t->e);
    if (is_rate(k) && t->rates_beta) {
        /* beta in steps of 1 /h, kept below the stream's ceiling */
        double b = rwy_params_beta(p, rate_dw(k), knob_get(p, k));
        double nb = round(b) + steps, top = rwy_params_beta_top(p, rate_dw(k));
        if (nb <= 0 || nb >= top) {
            tui_say(t, "%s: already at its %s step", tui_knob_label(t, k),
                    nb <= 0 ? "smallest" : "largest");
            return;
        }
        char text[48];
        snprintf(text, sizeof text, "%.10g", nb);
        set_text(t, k, text);
        return;
    }
    double v = knob_get(p, k), nv;
    if (knob_kind(k) == RWY_KEY_ENUM) {
        char text[48];
        knob_text(t, p, k, v + steps, text, sizeof text);
        set_whole(t, k, text, false);
        return;
    }
    if (isnan(v) && knob_kind(k) == RWY_KEY_FLEET) {
        tui_say(t, "%s: the wake table has no class called heavy (H in ICAO's, B in "
                "RECAT-EU's); type a whole fleet, CLASS=SHARE,...", tui_knob_label(t, k));
        return;
    }
    if (isnan(v)) {
        tui_say(t, "%s: occupancy is given by class; type a MEAN,SD for all (':' then "
                "the value)", tui_knob_label(t, k));
        return;
    }
    if (kn->mult) {
        nv = v * pow(kn->step, steps);
        /* three significant digits, so repeated steps stay readable */
        double mag = pow(10, floor(log10(nv)) - 2);
        nv = round(nv / mag) * mag;
    } else {
        nv = round((v + kn->step * steps) / kn->step) * kn->step;
    }
    /* stop at the edge of the allowed range rather than refuse */
    const rwy_param_key *pk = &rwy_param_keys[rwy_param_key_find(kn->key)];
    double hi = knob_kind(k) == RWY_KEY_FLEET ? 1 : pk->hi;
    double lo = knob_kind(k) == RWY_KEY_FLEET ? 0 : pk->lo;
    bool lo_open = knob_kind(k) != RWY_KEY_FLEET && pk->lo_open;
    if (nv > hi) {
        if (v >= hi) {
            tui_say(t, "%s: already at its largest step", tui_knob_label(t, k));
            return;
        }
        nv = hi;
    }
    if (nv < lo || (lo_open && nv <= lo)) {
        tui_say(t, "%s: already at its smallest step", tui_knob_label(t, k));
        return;
    }
    if (knob_kind(k) == RWY_KEY_ROT || knob_kind(k) == RWY_KEY_FLEET) {
        char text[160];
        knob_text(t, p, k, nv, text, sizeof text);
        set_whole(t, k, text, false);
        return;
    }
    /* ten digits: 0.3, not 0.30000000000000004 */
    char text[48];
    snprintf(text, sizeof text, "%.10g", nv);
    set_text(t, k, text);
}

void tui_knob_set(tui *t, size_t k, const char *text)
{
    set_text(t, k, text);
}
