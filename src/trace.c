/* trace.c: writing and reading per-aircraft traces. */
#include "trace.h"

#include "csv.h"
#include "pairs.h"
#include "grow.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The keys of the pair rule a "# pairs:" line gives (vref besides). */
static const char *const pair_keys[] = { "mrs", "vapp", "approach-path", "headwind",
                                         "separation" };
#define PAIR_KEYS (sizeof pair_keys / sizeof pair_keys[0])

static void trace_row(FILE *f, unsigned long id, const rwy_aircraft *a,
                      double horizon, bool who, const rwy_wake *w)
{
    fprintf(f, "%lu,%s,%.6f,", id, a->stream == RWY_SI ? "SI" : "DW", a->t_entry);
    const char *status;
    if (a->stream == RWY_SI) {
        fprintf(f, ",%.6f,,,0,", a->t_merge);
        status = a->t_merge <= horizon ? "landed" : "after-horizon";
    } else if (a->merged) {
        fprintf(f, "%.6f,%.6f,%.6f,%d,%u,", a->t_turn, a->t_merge, a->t_hold,
                a->immediate ? 1 : 0, a->attempts);
        status = a->t_merge <= horizon ? "merged" : "turning-at-horizon";
    } else {
        fprintf(f, ",,,0,%u,", a->attempts);
        status = "unmerged";
    }
    if (who)
        fprintf(f, "%s,%s,%.6f\n", status, a->cls < w->n ? w->names[a->cls] : "?", a->rot);
    else
        fprintf(f, "%s\n", status);
}

int rwy_trace_write(FILE *f, const rwy_engine *e)
{
    const rwy_params *p = rwy_engine_params(e);
    double horizon = p->horizon;
    size_t nsi = rwy_engine_count(e, RWY_SI), ndw = rwy_engine_count(e, RWY_DW);
    /* the class and occupancy only where a fleet or occupancy is set: a
     * trace of the paper's model stays as it was */
    bool who = rwy_params_pairs(p);
    /* a table of the scenario's own: its classes, so a reader knows them */
    if (who && memcmp(&p->wake, &rwy_wake_paper, sizeof p->wake) != 0) {
        char w[RWY_KEY_TEXT];
        rwy_param_key_format(p, rwy_param_key_find("wake"), w, sizeof w);
        fprintf(f, "# wake: %s\n", w);
    }
    /* the separation keys set, and vref beside them: a trace of the
     * paper's model stays as it was */
    bool any = who && !rwy_param_key_is_default(p, rwy_param_key_find("vref"));
    for (size_t k = 0; k < PAIR_KEYS; k++)
        any = any || rwy_param_key_listed(p, rwy_param_key_find(pair_keys[k]));
    for (size_t k = 0; any && k <= PAIR_KEYS; k++) {
        const char *name = k < PAIR_KEYS ? pair_keys[k] : "vref";
        char v[RWY_KEY_TEXT];
        rwy_param_key_format(p, rwy_param_key_find(name), v, sizeof v);
        fprintf(f, "%s %s=%s%s", k ? "" : "# pairs:", name, v, k == PAIR_KEYS ? "\n" : "");
    }
    fputs(who ? RWY_TRACE_COLUMNS ",class,rot\n" : RWY_TRACE_COLUMNS "\n", f);
    size_t i = 0, j = 0;
    unsigned long id = 1;
    while (i < nsi || j < ndw) {
        const rwy_aircraft *s = i < nsi ? rwy_engine_aircraft(e, RWY_SI, i) : NULL;
        const rwy_aircraft *d = j < ndw ? rwy_engine_aircraft(e, RWY_DW, j) : NULL;
        if (s && (!d || s->t_entry <= d->t_entry)) {
            trace_row(f, id++, s, horizon, who, &p->wake);
            i++;
        } else {
            trace_row(f, id++, d, horizon, who, &p->wake);
            j++;
        }
    }
    return ferror(f) ? RWY_EIO : 0;
}

/* ---- reading ---------------------------------------------------------------- */

static int time_field(const char *s, double *v)
{
    if (!*s) {
        *v = NAN;
        return 0;
    }
    return rwy_parse_double(s, v);
}

/* "# wake: TABLE", the classes of a trace of a scenario's own table, and
 * "# pairs: KEY=VALUE ...", its separation keys: each once */
typedef struct wake_note {
    rwy_trace *t;
    int wakes, pairs;
    char bad[300];
} wake_note;

static void note_pairs(wake_note *k, char *text)
{
    char *save = NULL;
    for (char *tok = strtok_r(text, " ", &save); tok && !k->bad[0];
         tok = strtok_r(NULL, " ", &save)) {
        char *eq = strchr(tok, '=');
        int key = eq ? (*eq = '\0', rwy_param_key_find(tok)) : -1;
        bool known = key >= 0 && strcmp(tok, "vref") == 0;
        for (size_t i = 0; key >= 0 && i < PAIR_KEYS; i++)
            known = known || strcmp(tok, pair_keys[i]) == 0;
        char why[240];
        if (!known)
            snprintf(k->bad, sizeof k->bad, "its '# pairs:' line takes %s, vref; not '%.40s'",
                     "mrs, vapp, approach-path, headwind, separation", tok);
        else if (rwy_param_key_set(&k->t->pairs, key, eq + 1, why, sizeof why) != 0)
            snprintf(k->bad, sizeof k->bad, "its '# pairs:' line: %s: %s", tok, why);
    }
}

static void note_wake(void *ctx, const char *line)
{
    wake_note *k = ctx;
    bool wake = strncmp(line, "# wake: ", 8) == 0, pairs = strncmp(line, "# pairs: ", 9) == 0;
    if ((!wake && !pairs) || k->bad[0])
        return;
    if ((wake && k->wakes++) || (pairs && k->pairs++)) {
        snprintf(k->bad, sizeof k->bad, "a second '# %s:' line; a trace has one",
                 wake ? "wake" : "pairs");
        return;
    }
    char text[1100];
    snprintf(text, sizeof text, "%s", line + (wake ? 8 : 9));
    text[strcspn(text, "\r\n")] = '\0';
    if (pairs) {
        note_pairs(k, text);
        return;
    }
    rwy_params p;
    rwy_params_default(&p);
    char why[260];
    if (rwy_param_key_set(&p, rwy_param_key_find("wake"), text, why, sizeof why) == 0) {
        k->t->wake = p.wake;
        k->t->own_wake = true;
    } else {
        snprintf(k->bad, sizeof k->bad, "its '# wake:' line: %s", why);
    }
}

/* Its speeds name its table's classes and leave each a ground speed. */
static int trace_check_pairs(const char *path, const rwy_trace *t, char *err, size_t errlen)
{
    double mu[RWY_NCLASS][RWY_NCLASS];
    for (int i = 0; i < t->pairs.vapp.n; i++)
        if (rwy_wake_find(&t->wake, t->pairs.vapp.names[i]) < 0) {
            snprintf(err, errlen, "%s: its '# pairs:' line gives a speed to %s, no class of "
                     "its table", path, t->pairs.vapp.names[i]);
            return RWY_EINPUT;
        }
    if (rwy_pairs_table(&t->pairs, &t->wake, mu) != 0) {
        /* the class it leaves too slow over the ground */
        int slow = 0;
        double v[RWY_NCLASS];
        for (int c = 0; c < t->wake.n; c++) {
            v[c] = t->pairs.vref;
            for (int i = 0; i < t->pairs.vapp.n; i++)
                if (strcmp(t->pairs.vapp.names[i], t->wake.names[c]) == 0)
                    v[c] = t->pairs.vapp.kt[i];
            slow = v[c] < v[slow] ? c : slow;
        }
        snprintf(err, errlen, "%s: its '# pairs:' line leaves %s (%g kt) %g kt over the "
                 "ground in its headwind; at least %g kt", path, t->wake.names[slow], v[slow],
                 v[slow] - t->pairs.headwind, RWY_MIN_GROUND_SPEED);
        return RWY_EINPUT;
    }
    return 0;
}

/* One row r into *out (its stream, times, status, class and occupancy);
 * the horizon its status bounds into t. */
static int trace_row_read(const char *path, const rwy_csv *r, const int col[8], int col_cls,
                          int col_rot, rwy_trace *t, rwy_aircraft *out, char *err, size_t errlen)
{
    char *const *f = r->fld;
    rwy_aircraft a = { .t_clear = NAN };
    const char *st = f[col[0]];
    if (strcmp(st, "SI") == 0)
        a.stream = RWY_SI;
    else if (strcmp(st, "DW") == 0)
        a.stream = RWY_DW;
    else {
        snprintf(err, errlen, "%s:%ld: stream '%s' is not SI or DW", path,
                 r->lineno, st);
        return RWY_EINPUT;
    }
    double att = 0;
    if (time_field(f[col[1]], &a.t_entry) != 0 || isnan(a.t_entry) ||
        time_field(f[col[2]], &a.t_turn) != 0 ||
        time_field(f[col[3]], &a.t_merge) != 0 ||
        time_field(f[col[4]], &a.t_hold) != 0 ||
        rwy_parse_double(f[col[6]], &att) != 0) {
        snprintf(err, errlen, "%s:%ld: a time or count is not a number", path,
                 r->lineno);
        return RWY_EINPUT;
    }
    if (!(att >= 0 && att <= 1e9 && att == floor(att))) {
        snprintf(err, errlen, "%s:%ld: attempts '%s' is not a whole number from 0 "
                 "to 1e9", path, r->lineno, f[col[6]]);
        return RWY_EINPUT;
    }
    if (!(a.t_entry >= 0) || (!isnan(a.t_merge) && !(a.t_merge >= a.t_entry))) {
        snprintf(err, errlen, "%s:%ld: entry %s, merge %s: an entry at or after 0 and a "
                 "merge not before it", path, r->lineno, f[col[1]], f[col[3]]);
        return RWY_EINPUT;
    }
    /* the status, its stream's, and what it says of the horizon */
    static const char *const statuses[2][3] = {
        { "landed", "after-horizon", NULL },
        { "merged", "turning-at-horizon", "unmerged" },
    };
    const char *stat = f[col[7]];
    int which = -1;
    for (int k = 0; k < 3; k++)
        if (statuses[a.stream][k] && strcmp(stat, statuses[a.stream][k]) == 0)
            which = k;
    bool has_merge = !isnan(a.t_merge);
    if (which < 0 || has_merge != (which < 2)) {
        snprintf(err, errlen, "%s:%ld: status '%s' is not %s", path, r->lineno, stat,
                 a.stream == RWY_SI ? "landed or after-horizon with a merge time"
                                    : "merged or turning-at-horizon with a merge time, "
                                      "or unmerged without");
        return RWY_EINPUT;
    }
    if (which == 0)
        t->horizon_lo = fmax(t->horizon_lo, a.t_merge);
    else if (which == 1)
        t->horizon_hi = fmin(t->horizon_hi, a.t_merge);
    if (col_cls >= 0) {
        int c = rwy_wake_find(&t->wake, f[col_cls]);
        if (c < 0) {
            char names[RWY_NCLASS * RWY_CLASS_NAME + 16];
            rwy_wake_names(&t->wake, names, sizeof names);
            snprintf(err, errlen, "%s:%ld: class '%s' is not one of the wake table's "
                     "(%s)", path, r->lineno, f[col_cls], names);
            return RWY_EINPUT;
        }
        a.cls = (uint8_t)c;
    }
    if (col_rot >= 0 && (rwy_parse_double(f[col_rot], &a.rot) != 0 ||
                         !(a.rot >= 0 && a.rot <= 1e4))) {
        snprintf(err, errlen, "%s:%ld: rot '%s' is not a time from 0 to 1e4 s", path,
                 r->lineno, f[col_rot]);
        return RWY_EINPUT;
    }
    a.immediate = strcmp(f[col[5]], "1") == 0;
    a.attempts = (uint32_t)att;
    a.merged = a.stream == RWY_SI || !isnan(a.t_merge);
    *out = a;
    return 0;
}

int rwy_trace_read(const char *path, rwy_trace *t, char *err, size_t errlen)
{
    *t = (rwy_trace){ .wake = rwy_wake_paper };
    rwy_params_default(&t->pairs);
    wake_note wn = { .t = t };
    rwy_csv r;
    int rc = rwy_csv_open(&r, path, err, errlen);
    if (rc != RWY_OK)
        return rc;
    static const char *const want[] = { "stream", "entry", "turn", "merge", "hold",
                                        "immediate", "attempts", "status" };
    int col[8];
    if ((rc = rwy_csv_header(&r, note_wake, &wn, err, errlen)) == RWY_EINPUT && !r.why[0])
        snprintf(err, errlen, "%s: empty; not a trace", path);
    if (rc == 0 && wn.bad[0]) {
        snprintf(err, errlen, "%s: %s", path, wn.bad);
        rc = RWY_EINPUT;
    }
    if (rc == 0)
        rc = trace_check_pairs(path, t, err, errlen);
    for (int k = 0; rc == 0 && k < 8; k++)
        if ((col[k] = rwy_csv_column(&r, want[k])) < 0) {
            snprintf(err, errlen, "%s:%ld: no column '%s'; a trace has "
                     RWY_TRACE_COLUMNS, path, r.lineno, want[k]);
            rc = RWY_EINPUT;
        }
    /* optional: a fleet's class and the occupancy */
    int col_cls = rc == 0 ? rwy_csv_column(&r, "class") : -1;
    t->classes = col_cls >= 0;
    int col_rot = rc == 0 ? rwy_csv_column(&r, "rot") : -1;
    size_t alloc = 0;
    uint32_t next_id[2] = { 1, 1 };
    t->horizon_lo = 0;
    t->horizon_hi = INFINITY;
    while (rc == 0 && rwy_csv_row(&r, true, &rc, err, errlen)) {
        rwy_aircraft a;
        if ((rc = trace_row_read(path, &r, col, col_cls, col_rot, t, &a, err, errlen)) != 0)
            break;
        a.id = next_id[a.stream]++;
        if (RWY_GROW(t->v, t->n + 1, alloc) != 0) {
            rc = rwy_fail(err, errlen, RWY_ENOMEM, "%s: out of memory", path);
            break;
        }
        t->v[t->n++] = a;
    }
    rwy_csv_close(&r);
    if (rc == 0 && !(t->horizon_lo < t->horizon_hi)) {
        snprintf(err, errlen, "%s: its statuses contradict: a landing or merge at %g s "
                 "and one after the horizon at %g s", path, t->horizon_lo, t->horizon_hi);
        rc = RWY_EINPUT;
    }
    if (rc)
        rwy_trace_free(t);
    return rc;
}

void rwy_trace_free(rwy_trace *t)
{
    free(t->v);
    *t = (rwy_trace){ 0 };
}

int rwy_trace_windows(const rwy_aircraft *v, size_t n, double horizon, double w,
                      rwy_metrics **out, size_t *n_out)
{
    *out = NULL;
    *n_out = 0;
    if (!(w > 0) || !(horizon > 0) || !(horizon / w <= RWY_TRACE_MAX_WINDOWS))
        return RWY_EINVAL;
    size_t nw = (size_t)ceil(horizon / w - 1e-9);
    if (nw == 0)
        nw = 1;
    rwy_metrics *m = calloc(nw, sizeof *m);
    if (!m)
        return RWY_ENOMEM;
    for (size_t k = 0; k < nw; k++) {
        m[k].t_from = (double)k * w;
        m[k].t_to = k + 1 == nw ? horizon : (double)(k + 1) * w;
    }
    /* each aircraft's events fall in at most two windows: those of its
     * entry and of its merge */
    for (size_t i = 0; i < n; i++) {
        const double t[2] = { v[i].t_entry, v[i].t_merge };
        size_t seen = nw;
        for (int j = 0; j < 2; j++) {
            if (!(t[j] > 0 && t[j] <= horizon))
                continue;
            size_t k = (size_t)ceil(t[j] / w) - 1;
            if (k >= nw)
                k = nw - 1;
            /* (k w, (k + 1) w]: rounding may put t on the next edge */
            while (k > 0 && t[j] <= m[k].t_from)
                k--;
            while (k + 1 < nw && t[j] > m[k].t_to)
                k++;
            if (k != seen)
                rwy_metrics_count(&m[k], &v[i]);
            seen = k;
        }
    }
    for (size_t k = 0; k < nw; k++)
        rwy_metrics_finish(&m[k]);
    *out = m;
    *n_out = nw;
    return 0;
}
