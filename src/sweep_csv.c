/* sweep_csv.c: writing and reading sweep rows. */
#include "sweep_csv.h"

#include "csv.h"
#include "grow.h"
#include "pairs.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

bool rwy_sweep_steady(const rwy_params *p)
{
    return p->warmup > 0 || p->drain;
}

void rwy_sweep_row_write(FILE *f, const rwy_sweep *sw, const rwy_sweep_row *r)
{
    fprintf(f, "%llu,%llu,", (unsigned long long)r->point,
            (unsigned long long)r->rep);
    rwy_csv_num(f, r->lambda_si, 0);
    fputc(',', f);
    rwy_csv_num(f, r->lambda_dw, 0);
    fputc(',', f);
    rwy_csv_num(f, r->beta_si, 0);
    fputc(',', f);
    rwy_csv_num(f, r->beta_dw, 0);
    fprintf(f, ",%s,", rwy_mode_name(r->mode));
    rwy_csv_num(f, r->pa, 0);
    fputc(',', f);
    rwy_csv_num(f, r->m.throughput, 0);
    fputc(',', f);
    rwy_csv_num(f, r->m.immediate_fraction, 0);
    fputc(',', f);
    rwy_csv_num(f, r->m.mean_hold, 0);
    fprintf(f, ",%llu,%llu,%llu,%llu,%llu", (unsigned long long)r->m.n_si,
            (unsigned long long)r->m.n_downwind, (unsigned long long)r->m.n_merged,
            (unsigned long long)r->m.n_open,
            (unsigned long long)r->m.n_immediate);
    if (rwy_sweep_steady(&sw->base)) {
        const double v[] = { r->m.ss_hold, r->m.ss_p50, r->m.ss_p90, r->m.ss_p95,
                             r->m.ss_max, r->m.ss_second - r->m.ss_first };
        fprintf(f, ",%llu", (unsigned long long)r->m.ss_n);
        for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
            fputc(',', f);
            rwy_csv_num(f, v[k], 0);
        }
        fprintf(f, ",%llu", (unsigned long long)r->m.ss_stuck);
    }
    fputc('\n', f);
}

/* Field k of row `index` as the writer writes it, when it follows from the
 * sweep alone (sample, rep, rates, mode, P_A); "" for a metric. */
static void expected_field(const rwy_sweep *sw, uint64_t index, int k, char *buf, size_t n)
{
    uint64_t unit = index / sw->rows_per_unit, point = unit / sw->d.reps;
    rwy_params p;
    rwy_sweep_row_params(sw, unit, index % sw->rows_per_unit, &p);
    const double v[] = { [2] = sw->lambda_si[point], [3] = sw->lambda_dw[point],
                         [4] = sw->beta_si[point], [5] = sw->beta_dw[point], [7] = p.pa };
    buf[0] = '\0';
    if (k == 0 || k == 1)
        snprintf(buf, n, "%llu", (unsigned long long)(k == 0 ? point : unit % sw->d.reps));
    else if (k == 6)
        snprintf(buf, n, "%s", rwy_mode_name(p.mode));
    else if (k < 8 && isfinite(v[k]))
        rwy_format_double(v[k], buf, n);
}

int rwy_resume_scan(FILE *f, const char *path, const char *want, uint64_t total,
                    rwy_row_verify verify, void *ctx, uint64_t *rows, long long *keep,
                    char *err, size_t errlen)
{
    char *line = NULL;
    size_t cap = 0, want_pos = 0, want_len = strlen(want);
    long len;
    long long good = 0;      /* end of the last complete, verified line */
    uint64_t lineno = 0, data = 0;
    int rc = 0;
    char why[300];
    while (rc == 0 && (len = rwy_csv_getline(f, &line, &cap, why, sizeof why)) > 0) {
        lineno++;
        bool whole = line[len - 1] == '\n';
        bool header = want_pos < want_len;
        const char *w = want + want_pos;
        size_t wl = strcspn(w, "\n") + (w[strcspn(w, "\n")] == '\n');
        /* want's "# command:" line stands for any (its words may differ:
         * --threads, --resume); a file without one is not this sweep's */
        if (header && whole && wl == 11 && memcmp(w, "# command:\n", 11) == 0 &&
            strncmp(line, "# command:", 10) == 0) {
            want_pos += wl;
            good += len;
            continue;
        }
        if (!whole && (!header || strncmp(line, w, (size_t)len) == 0))
            break;               /* a torn last line: left out */
        if (header) {
            if (((size_t)len != wl || memcmp(line, w, wl) != 0) &&
                strncmp(w, "# generator:", 12) == 0) {
                if (strncmp(line, "# generator:", 12) != 0)
                    rc = rwy_fail(err, errlen, RWY_EINPUT, "%s:%llu: no '# generator:' line: "
                                  "written by an older rwycap, whose random streams "
                                  "(MT19937) differ; its rows cannot be continued, start a "
                                  "new file", path, (unsigned long long)lineno);
                else
                    rc = rwy_fail(err, errlen, RWY_EINPUT, "%s:%llu: drawn from other random "
                                  "streams ('%.*s' here, '%.*s' now); its rows cannot be "
                                  "continued, start a new file", path,
                                  (unsigned long long)lineno, (int)strcspn(line + 13, "\n"),
                                  line + 13, (int)strcspn(w + 13, "\n"), w + 13);
                break;
            }
            if ((size_t)len != wl || memcmp(line, w, wl) != 0) {
                rc = rwy_fail(err, errlen, RWY_EINPUT, "%s:%llu: written with other "
                              "settings, or not a sweep ('%.*s' here, '%.*s' now)", path,
                              (unsigned long long)lineno, (int)strcspn(line, "\n"), line,
                              (int)strcspn(w, "\n"), w);
                break;
            }
            want_pos += wl;
            good += len;
            continue;
        }
        if (data == total)
            rc = rwy_fail(err, errlen, RWY_EINPUT, "%s:%llu: more rows than the sweep's "
                          "%llu", path, (unsigned long long)lineno,
                          (unsigned long long)total);
        else if (verify(ctx, data, line, why, sizeof why) != 0)
            rc = rwy_fail(err, errlen, RWY_EINPUT, "%s:%llu: not row %llu of this sweep: "
                          "%s", path, (unsigned long long)lineno,
                          (unsigned long long)data, why);
        data++;
        good += len;
    }
    if (rc == 0 && len < 0)
        rc = rwy_fail(err, errlen, (int)len, "%s:%llu: %s", path,
                      (unsigned long long)lineno + 1, why);
    if (rc == 0 && want_pos > 0 && want_pos < want_len)
        rc = rwy_fail(err, errlen, RWY_EINPUT, "%s: the header is incomplete; remove the "
                      "file to start afresh", path);
    free(line);
    if (rc == 0) {
        *rows = data;
        *keep = good;
    }
    return rc;
}

/* A count field: a whole number. */
static bool count_field(const char *t, uint64_t *out)
{
    double v;
    if (rwy_parse_double(t, &v) != 0 || v < 0 || v > 1e15 || v != floor(v))
        return false;
    *out = (uint64_t)v;
    return true;
}

int rwy_sweep_row_verify(const rwy_sweep *sw, uint64_t index, const char *line, char *why,
                         size_t n)
{
    char buf[1024], *f[25], want[40];
    if (strlen(line) >= sizeof buf)
        return rwy_fail(why, n, RWY_EINPUT, "a row of more than %zu characters",
                        sizeof buf - 1);
    snprintf(buf, sizeof buf, "%s", line);
    buf[strcspn(buf, "\r\n")] = '\0';
    bool steady = rwy_sweep_steady(&sw->base);
    size_t nf = rwy_csv_split(buf, f, 25), want_nf = steady ? 24 : 16;
    if (nf != want_nf)
        return rwy_fail(why, n, RWY_EINPUT, "%zu fields, a%s sweep row has %zu", nf,
                        steady ? " steady-state" : "", want_nf);
    static const char *const names[] = { "sample", "rep", "lambda_si", "lambda_dw",
                                         "beta_si", "beta_dw", "mode", "pa" };
    for (int k = 0; k < 8; k++) {
        expected_field(sw, index, k, want, sizeof want);
        if (strcmp(f[k], want) != 0)
            return rwy_fail(why, n, RWY_EINPUT, "%s '%s', row %llu of this sweep has '%s'",
                            names[k], f[k], (unsigned long long)index, want);
    }
    double thr, imm = 0, hold = 0;
    uint64_t c[5];
    bool ok = rwy_parse_double(f[8], &thr) == 0 && thr >= 0 && thr <= 1e9 &&
              (!*f[9] || (rwy_parse_double(f[9], &imm) == 0 && imm >= 0 && imm <= 1)) &&
              (!*f[10] || (rwy_parse_double(f[10], &hold) == 0 && hold >= 0));
    for (int k = 0; ok && k < 5; k++)
        ok = count_field(f[11 + k], &c[k]);
    /* n_merged + n_unmerged = n_downwind >= n_immediate (an immediate turn
     * late in the horizon merges after it); after a warmup the merges also
     * count aircraft that entered before it */
    bool adds = sw->base.warmup > 0 ? c[2] + c[3] >= c[1] && c[3] <= c[1]
                                    : c[2] + c[3] == c[1];
    /* the mean holding: of the merges, or in a steady-state sweep the
     * steady state's (its ss_hold_s, checked below) */
    if (!ok || !adds || c[4] > c[1] || (!*f[9]) != (c[1] == 0) ||
        (!steady && (!*f[10]) != (c[2] == 0)))
        return rwy_fail(why, n, RWY_EINPUT, "its metrics are not a sweep's (a number out "
                        "of range, or counts that do not add up)");
    if (steady) {
        /* ss_n of the merged; every holding figure defined with it, in range */
        uint64_t ssn;
        ok = count_field(f[16], &ssn) && ssn <= c[1];
        for (int k = 17; ok && k < 23; k++) {
            /* empty with no aircraft; the growth also when a half has none */
            bool growth = k == 22, empty = !*f[k];
            double v;
            if (empty)
                ok = ssn == 0 || growth;
            else
                ok = ssn > 0 && rwy_parse_double(f[k], &v) == 0 && fabs(v) <= 1e12 &&
                     (growth || v >= 0);
        }
        /* quantiles in order, the mean within them, the stuck among entries */
        double q[5];
        uint64_t stuck;
        for (int k = 0; ok && ssn > 0 && k < 5; k++)
            ok = rwy_parse_double(f[17 + k], &q[k]) == 0;
        if (ok && ssn > 0)
            ok = q[1] <= q[2] && q[2] <= q[3] && q[3] <= q[4] && q[0] <= q[4];
        ok = ok && count_field(f[23], &stuck) && stuck <= c[1] && strcmp(f[10], f[17]) == 0;
        if (!ok)
            return rwy_fail(why, n, RWY_EINPUT, "its steady-state columns are not a sweep's "
                            "(a number out of range, quantiles out of order, or figures "
                            "without aircraft)");
    }
    return 0;
}

/* ---- reading ------------------------------------------------------------- */

enum { C_BSI, C_BDW, C_MODE, C_PA, C_THR, C_IMM, C_HOLD, N_REQUIRED };
static const char *const rate_columns[N_REQUIRED] = {
    [C_BSI] = "beta_si", [C_BDW] = "beta_dw", [C_MODE] = "mode", [C_PA] = "pa",
    [C_THR] = "throughput", [C_IMM] = "immediate_fraction",
    [C_HOLD] = "mean_hold_s",
};
/* atc sweep files: aircraft counts on the axes, holding in km */
static const char *const count_columns[N_REQUIRED] = {
    [C_BSI] = "count_si", [C_BDW] = "count_dw", [C_MODE] = "mode", [C_PA] = "pa",
    [C_THR] = "throughput", [C_IMM] = "immediate_fraction",
    [C_HOLD] = "mean_hold_km",
};

/* A number field; empty means undefined where allowed. */
static int num_field(const char *text, bool empty_ok, double *out)
{
    if (!*text) {
        *out = NAN;
        return empty_ok ? 0 : -1;
    }
    return rwy_parse_double(text, out);
}

/* "# params: ... tsep=64 ... warmup=0 ... ideal=true drain=true" */
typedef struct header_info {
    double tsep, warmup;
    bool ideal, drain;
    rwy_params params;         /* the keys the closed forms need */
    char bad[300];             /* one of them not readable */
} header_info;

static void read_params_line(void *ctx, const char *line)
{
    header_info *h = ctx;
    if (strncmp(line, "# params:", 9) != 0)
        return;
    const char *t = strstr(line, " tsep=");
    if (t) {
        char *end;
        double v = strtod(t + 6, &end);
        if (end != t + 6 && v > 0)
            h->tsep = v;
    }
    const char *i = strstr(line, " ideal=");
    if (i)
        h->ideal = strncmp(i + 7, "true", 4) == 0;
    const char *w = strstr(line, " warmup=");
    if (w) {
        double v;
        char num[32];
        size_t n = strcspn(w + 8, " \t\r\n");
        if (n < sizeof num) {
            memcpy(num, w + 8, n);
            num[n] = '\0';
            if (rwy_parse_double(num, &v) == 0 && v >= 0)
                h->warmup = v;
        }
    }
    const char *d = strstr(line, " drain=");
    if (d)
        h->drain = strncmp(d + 7, "true", 4) == 0;
    static const char *const pair_keys[] = { "fleet-si", "fleet-dw", "rot", "vref", "wake",
                                             "tsep", "mrs", "vapp", "approach-path",
                                             "headwind", "separation" };
    for (size_t k = 0; k < sizeof pair_keys / sizeof pair_keys[0] && !h->bad[0]; k++) {
        char pat[32], val[RWY_KEY_TEXT];
        snprintf(pat, sizeof pat, " %s=", pair_keys[k]);
        const char *at = strstr(line, pat);
        if (!at)
            continue;
        at += strlen(pat);
        size_t n = strcspn(at, " \t\r\n");
        if (n >= sizeof val) {
            snprintf(h->bad, sizeof h->bad, "its %s is too long", pair_keys[k]);
            break;
        }
        memcpy(val, at, n);
        val[n] = '\0';
        char why[240];
        if (rwy_param_key_set(&h->params, rwy_param_key_find(pair_keys[k]), val, why,
                              sizeof why) != 0)
            snprintf(h->bad, sizeof h->bad, "its %s: %s", pair_keys[k], why);
    }
}

/* Whether two files' closed forms are the same: fleets, occupancy, table,
 * speeds, wind and their rule. */
static bool pairs_alike(const rwy_params *a, const rwy_params *b)
{
    return memcmp(&a->fleet_si, &b->fleet_si, sizeof a->fleet_si) == 0 &&
           memcmp(&a->fleet_dw, &b->fleet_dw, sizeof a->fleet_dw) == 0 &&
           memcmp(&a->rot, &b->rot, sizeof a->rot) == 0 && a->vref == b->vref &&
           memcmp(&a->wake, &b->wake, sizeof a->wake) == 0 &&
           memcmp(&a->vapp, &b->vapp, sizeof a->vapp) == 0 && a->mrs == b->mrs &&
           a->approach_path == b->approach_path && a->headwind == b->headwind &&
           a->separation == b->separation;
}

/* The steady-state columns a reader takes, when a file has them all. */
enum { S_HOLD, S_P95, S_GROWTH, N_STEADY };
static const char *const steady_columns[N_STEADY] = {
    [S_HOLD] = "ss_hold_s", [S_P95] = "hold_p95_s", [S_GROWTH] = "hold_growth_s",
};

/* Where a file's columns are and what its header allows of them. */
typedef struct row_layout {
    int col[N_REQUIRED], scol[N_STEADY];
    int c_ssn, c_stuck, c_ndw;   /* -1: not there */
    bool counts, steady, drain;
    double top;                  /* the largest rate or count */
    const char *const *required;
} row_layout;

/* One row of r into *out; RWY_EINPUT with the line and column in err. */
static int samples_row(const char *path, const rwy_csv *r, const row_layout *L, rwy_sample *out,
                       char *err, size_t errlen)
{
    char *const *fld = r->fld;
    rwy_sample x;
    int bad = -1;
    /* a count may be 0 (no aircraft of that stream), a rate may not */
    if (num_field(fld[L->col[C_BSI]], false, &x.beta_si) != 0 ||
        !(L->counts ? x.beta_si >= 0 : x.beta_si > 0) || !(x.beta_si <= L->top))
        bad = C_BSI;
    else if (num_field(fld[L->col[C_BDW]], false, &x.beta_dw) != 0 ||
             !(L->counts ? x.beta_dw >= 0 : x.beta_dw > 0) || !(x.beta_dw <= L->top))
        bad = C_BDW;
    else if (num_field(fld[L->col[C_PA]], false, &x.pa) != 0 || !(x.pa > 0) ||
             x.pa > 1)
        bad = C_PA;
    else if (num_field(fld[L->col[C_THR]], false, &x.throughput) != 0 ||
             x.throughput < 0 || x.throughput > 1e9)
        bad = C_THR;
    else if (num_field(fld[L->col[C_IMM]], true, &x.immediate) != 0 ||
             x.immediate < 0 || x.immediate > 1)
        bad = C_IMM;
    else if (num_field(fld[L->col[C_HOLD]], true, &x.hold) != 0 || x.hold < 0 ||
             x.hold > 1e12)
        bad = C_HOLD;
    if (bad >= 0) {
        char allowed[80];
        switch (bad) {
        case C_BSI: case C_BDW:
            snprintf(allowed, sizeof allowed, "a number %s 0 up to %g",
                     L->counts ? "from" : "above", L->top);
            break;
        case C_PA: snprintf(allowed, sizeof allowed, "a number in (0, 1]"); break;
        case C_THR: snprintf(allowed, sizeof allowed, "a number from 0 to 1e9"); break;
        case C_IMM:
            snprintf(allowed, sizeof allowed, "a number from 0 to 1, or empty");
            break;
        default:
            snprintf(allowed, sizeof allowed, "a number from 0 to 1e12, or empty");
            break;
        }
        snprintf(err, errlen, "%s:%ld: column '%s': '%s' is not a valid value; "
                 "allowed %s", path, r->lineno, L->required[bad], fld[L->col[bad]], allowed);
        return RWY_EINPUT;
    }
    x.ss_hold = x.ss_p95 = x.ss_growth = NAN;
    for (int c = 0; L->steady && c < N_STEADY; c++) {
        double *dst = c == S_HOLD ? &x.ss_hold : c == S_P95 ? &x.ss_p95 : &x.ss_growth;
        if (num_field(fld[L->scol[c]], true, dst) != 0 || fabs(*dst) > 1e12 ||
            (c != S_GROWTH && *dst < 0)) {
            snprintf(err, errlen, "%s:%ld: column '%s': '%s' is not a valid value; "
                     "allowed a number from %s to 1e12, or empty", path, r->lineno,
                     steady_columns[c], fld[L->scol[c]], c == S_GROWTH ? "-1e12" : "0");
            return RWY_EINPUT;
        }
    }
    /* a steady-state sweep's holding is that of the aircraft entering
     * after the warmup (none censored when drained): what every table
     * and figure of it shows */
    if (L->steady)
        x.hold = x.ss_hold;
    x.undrained = false;
    if (L->steady && L->drain && L->c_ssn >= 0 && L->c_ndw >= 0) {
        double ssn, ndw;
        if (num_field(fld[L->c_ssn], false, &ssn) != 0 ||
            num_field(fld[L->c_ndw], false, &ndw) != 0 ||
            !(ssn >= 0 && ndw >= 0 && ssn <= 1e15 && ndw <= 1e15)) {
            snprintf(err, errlen, "%s:%ld: columns 'ss_n' and 'n_downwind': '%s' and '%s' "
                     "are not counts", path, r->lineno, fld[L->c_ssn], fld[L->c_ndw]);
            return RWY_EINPUT;
        }
        x.undrained = ssn < ndw;
    }
    if (L->steady && L->c_stuck >= 0) {
        double st;
        if (num_field(fld[L->c_stuck], false, &st) != 0 || !(st >= 0 && st <= 1e15)) {
            snprintf(err, errlen, "%s:%ld: column 'ss_stuck': '%s' is not a count", path,
                     r->lineno, fld[L->c_stuck]);
            return RWY_EINPUT;
        }
        /* one of the first half still holding at T: a growing queue */
        x.undrained = x.undrained || st > 0;
    }
    const char *m = fld[L->col[C_MODE]];
    if (strcmp(m, "voice") == 0)
        x.mode = RWY_MODE_VOICE;
    else if (strcmp(m, "datalink") == 0)
        x.mode = RWY_MODE_DATALINK;
    else {
        snprintf(err, errlen, "%s:%ld: column 'mode': '%s' is not voice or "
                 "datalink", path, r->lineno, m);
        return RWY_EINPUT;
    }
    *out = x;
    return 0;
}

int rwy_samples_read(rwy_samples *s, const char *path, char *err, size_t errlen)
{
    rwy_csv r;
    int rc = rwy_csv_open(&r, path, err, errlen);
    if (rc != RWY_OK)
        return rc;
    size_t keep = s->n;
    header_info h = { .tsep = 64 };
    rwy_params_default(&h.params);
    row_layout L = { .c_ssn = -1 };
    int *col = L.col, *scol = L.scol;
    if ((rc = rwy_csv_header(&r, read_params_line, &h, err, errlen)) != RWY_OK &&
        strstr(err, "no header"))
        snprintf(err, errlen, "%s: no header line; not a sweep CSV", path);
    if (rc == 0 && h.bad[0]) {
        snprintf(err, errlen, "%s: its '# params:' line: %s", path, h.bad);
        rc = RWY_EINPUT;
    }
    if (rc == 0 && (!(h.params.vref > 0) ||
                    rwy_params_check(&h.params, err, errlen, NULL) != 0)) {
        char why[RWY_ERRLEN];
        snprintf(why, sizeof why, "%s", err);
        snprintf(err, errlen, "%s: its '# params:' line: %s", path, why);
        rc = RWY_EINPUT;
    }
    if (rc == 0 && s->files > 0 && !pairs_alike(&h.params, &s->params)) {
        snprintf(err, errlen, "%s: its fleets, occupancy, wake table, speeds, wind or "
                 "separation rule differ from the other files'; analyse them apart", path);
        rc = RWY_EINPUT;
    }
    bool counts = L.counts = rc == 0 && rwy_csv_column(&r, "count_si") >= 0;
    bool steady = rc == 0 && !counts;
    for (int c = 0; steady && c < N_STEADY; c++)
        steady = (scol[c] = rwy_csv_column(&r, steady_columns[c])) >= 0;
    L.steady = steady;
    L.drain = h.drain;
    if (rc == 0 && !counts && !steady && (h.warmup > 0 || h.drain)) {
        snprintf(err, errlen, "%s:%ld: its header says warmup=%g%s, yet the steady-state "
                 "columns (" RWY_SWEEP_STEADY_COLUMNS ") are not all there", path, r.lineno,
                 h.warmup, h.drain ? " drain=true" : "");
        rc = RWY_EINPUT;
    }
    /* a drained row whose queue did not empty: ss_n below n_downwind */
    L.c_ssn = steady ? rwy_csv_column(&r, "ss_n") : -1;
    L.c_stuck = steady ? rwy_csv_column(&r, "ss_stuck") : -1;
    L.c_ndw = steady ? rwy_csv_column(&r, "n_downwind") : -1;
    const char *const *required = L.required = counts ? count_columns : rate_columns;
    for (int c = 0; rc == 0 && c < N_REQUIRED; c++)
        if ((col[c] = rwy_csv_column(&r, required[c])) < 0) {
            snprintf(err, errlen, "%s:%ld: no column '%s'; a sweep CSV has %s",
                     path, r.lineno, required[c],
                     counts ? ATC_SWEEP_COLUMNS : RWY_SWEEP_COLUMNS);
            rc = RWY_EINPUT;
        }
    if (rc == 0 && s->files > 0 && steady != s->steady) {
        snprintf(err, errlen, "%s: %s, the other files %s; analyse them apart", path,
                 steady ? "a steady-state sweep (warmup or drain)" : "a sweep of one horizon",
                 s->steady ? "steady-state ones" : "not");
        rc = RWY_EINPUT;
    }
    if (rc == 0 && s->files > 0 && counts != s->counts) {
        snprintf(err, errlen, "%s: %s, the other files %s; analyse them apart", path,
                 counts ? "aircraft counts (atc sweep)" : "arrival rates (sweep)",
                 s->counts ? "counts" : "rates");
        rc = RWY_EINPUT;
    }
    /* a rate stays below 1/T_sep (rounding aside); a count is an atc sweep's,
     * at most 1000 a stream */
    /* the rates' ceiling: 3600 / E[separation] of either stream */
    h.params.tsep = h.tsep;
    double ceiling = fmax(rwy_params_beta_top(&h.params, false),
                          rwy_params_beta_top(&h.params, true));
    double top = L.top = counts ? ATC_MAX_COUNT : ceiling * (1 + 1e-9);
    if (rc == 0 && !(h.tsep > 0 && isfinite(top))) {
        snprintf(err, errlen, "%s: tsep %g in its header is not a separation", path, h.tsep);
        rc = RWY_EINPUT;
    }
    while (rc == 0 && rwy_csv_row(&r, true, &rc, err, errlen)) {
        rwy_sample x;
        if ((rc = samples_row(path, &r, &L, &x, err, errlen)) != 0)
            break;
        if (RWY_GROW(s->v, s->n + 1, s->cap) != 0) {
            snprintf(err, errlen, "%s: out of memory", path);
            rc = RWY_ENOMEM;
            break;
        }
        s->v[s->n++] = x;
    }
    rwy_csv_close(&r);
    if (rc == 0 && s->files > 0 && h.tsep != s->tsep) {
        snprintf(err, errlen, "%s: tsep %g differs from the other files' %g",
                 path, h.tsep, s->tsep);
        rc = RWY_EINPUT;
    }
    if (rc != RWY_OK) {
        s->n = keep;
        return rc;
    }
    s->ideal = !counts && (s->files == 0 ? h.ideal : s->ideal && h.ideal);
    s->steady = s->files == 0 ? steady : s->steady && steady;
    s->params = h.params;
    /* a headwind alone stretches T_sep: the closed forms are the file's */
    s->pairs = !counts && rwy_params_extended(&h.params);
    s->warmup = s->files == 0 ? h.warmup : fmax(s->warmup, h.warmup);
    s->drain = s->files == 0 ? h.drain : s->drain && h.drain;
    s->counts = counts;
    s->tsep = h.tsep;
    s->top = ceiling;
    s->files++;
    return 0;
}

void rwy_samples_free(rwy_samples *s)
{
    free(s->v);
    *s = (rwy_samples){ 0 };
}
