/* tables.c: analysis tables as CSV. */
#include "tables.h"

#include "csv.h"
#include "grow.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static void stat_cols(FILE *f, const rwy_stat *s)
{
    fprintf(f, ",%llu,", (unsigned long long)s->n);
    rwy_csv_num(f, s->mean, 0);
    fputc(',', f);
    rwy_csv_num(f, s->sd, 0);
    fputc(',', f);
    rwy_csv_num(f, s->ci95, 0);
}

void rwy_cells_write(FILE *f, const rwy_cells *c)
{
    fputs(c->steady ? RWY_CELLS_COLUMNS "," RWY_CELLS_STEADY_COLUMNS "\n"
                    : RWY_CELLS_COLUMNS "\n", f);
    for (size_t i = 0; i < c->n; i++) {
        const rwy_cell *x = &c->v[i];
        double v[] = { x->pa, x->si_lo, x->si_hi, x->dw_lo, x->dw_hi, x->si_mean,
                       x->dw_mean };
        fputs(rwy_mode_name(x->mode), f);
        for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
            fputc(',', f);
            rwy_csv_num(f, v[k], 0);
        }
        stat_cols(f, &x->thr);
        stat_cols(f, &x->imm);
        stat_cols(f, &x->hold);
        fputc(',', f);
        rwy_csv_num(f, x->theory, 0);
        if (c->steady) {
            stat_cols(f, &x->p95);
            stat_cols(f, &x->growth);
            fprintf(f, ",%d", x->stable ? 1 : 0);
        }
        fputc('\n', f);
    }
}

void rwy_slopes_write(FILE *f, const rwy_slopes *s)
{
    fputs(RWY_SLOPES_COLUMNS "\n", f);
    for (size_t i = 0; i < s->n; i++) {
        const rwy_slope *x = &s->v[i];
        fprintf(f, "%s,", rwy_mode_name(x->mode));
        rwy_csv_num(f, x->pa, 0);
        fputc(',', f);
        rwy_csv_num(f, x->si_lo, 0);
        fputc(',', f);
        rwy_csv_num(f, x->si_hi, 0);
        fprintf(f, ",%zu,", x->fit.points);
        rwy_csv_num(f, x->fit.a, 0);
        fputc(',', f);
        rwy_csv_num(f, x->fit.rate, 0);
        fputc(',', f);
        rwy_csv_num(f, x->fit.rate_se, 0);
        fputc(',', f);
        rwy_csv_num(f, x->fit.r2, 0);
        fprintf(f, ",%s\n", x->fit.method);
    }
}

/* ---- reading ------------------------------------------------------------------ */

int rwy_table_kind_of(const char *path, rwy_table_kind *kind, char *err,
                      size_t errlen)
{
    rwy_csv r;
    int rc = rwy_csv_open(&r, path, err, errlen);
    if (rc != RWY_OK)
        return rc;
    if ((rc = rwy_csv_header(&r, NULL, NULL, err, errlen)) == RWY_OK) {
        if (rwy_csv_column(&r, "beta_max") >= 0 && rwy_csv_column(&r, "throughput") >= 0)
            *kind = RWY_TABLE_THEORY;
        else if (rwy_csv_column(&r, "throughput_mean") >= 0)
            *kind = RWY_TABLE_CELLS;
        else if (rwy_csv_column(&r, "rate_per_ac_h") >= 0)
            *kind = RWY_TABLE_SLOPES;
        else if (rwy_csv_column(&r, "throughput") >= 0 &&
                 (rwy_csv_column(&r, "mean_hold_s") >= 0 ||
                  rwy_csv_column(&r, "mean_hold_km") >= 0))
            *kind = RWY_TABLE_SWEEP;
        else {
            snprintf(err, errlen, "%s:%ld: not a sweep CSV, a table of rwycap "
                     "analyze nor of rwycap theory (no throughput, throughput_mean, "
                     "rate_per_ac_h or beta_max column)", path, r.lineno);
            rc = RWY_EINPUT;
        }
    } else if (strstr(err, "no header")) {
        snprintf(err, errlen, "%s: empty file", path);
    }
    rwy_csv_close(&r);
    return rc;
}

/* A column read into a row's values: numbers (empty allowed or not) within
 * [lo, hi] (whole numbers for counts), or the mode column, whose text goes
 * to the row callback.  A number beyond its range is refused where it is
 * read, so no later size or cast can overflow. */
typedef struct colspec {
    const char *name;
    bool text;
    bool allow_empty;
    double lo, hi;
    bool whole;
    bool optional;      /* a file without it reads NAN there */
} colspec;

/* the ranges of the columns: P_A, bin edges (rates per hour, or counts
 * centred half a bin below), sample counts, metrics */
#define PA_RANGE 0, 1
#define EDGE_RANGE -1, 1e5
#define COUNT_RANGE 0, 1e12, true
#define VALUE_RANGE -1e15, 1e15

/* analyze's provenance line says "axes=counts" for an atc sweep's */
static void note_counts(void *ctx, const char *line)
{
    if (strstr(line, " axes=counts"))
        *(bool *)ctx = true;
}

/* and " hold=steady" for a steady-state sweep's */
static void note_cells(void *ctx, const char *line)
{
    rwy_cells *c = ctx;
    note_counts(&c->counts, line);
    if (strstr(line, " hold=steady"))
        c->steady = true;
    if (strstr(line, " pairs=fleet"))
        c->pairs = true;   /* its params are not in the table */
    const char *t = strstr(line, " ceiling=");
    char num[40];
    double v;
    size_t n = t ? strcspn(t + 9, " \t\r\n") : 0;
    if (n > 0 && n < sizeof num) {
        memcpy(num, t + 9, n);
        num[n] = '\0';
        if (rwy_parse_double(num, &v) == 0 && v > 0 && v <= 1e5)
            c->top = v;
    }
}

static int read_table(const char *path, const colspec *cols, size_t ncols,
                      int (*row)(void *ctx, const double *v, const char *mode),
                      void *ctx, void (*on_comment)(void *, const char *), void *cctx,
                      char *err, size_t errlen)
{
    rwy_csv r;
    int rc = rwy_csv_open(&r, path, err, errlen);
    if (rc != RWY_OK)
        return rc;
    int idx[32];
    rc = rwy_csv_header(&r, on_comment, cctx, err, errlen);
    for (size_t c = 0; rc == 0 && c < ncols; c++)
        if ((idx[c] = rwy_csv_column(&r, cols[c].name)) < 0 && !cols[c].optional) {
            snprintf(err, errlen, "%s:%ld: no column '%s'", path, r.lineno,
                     cols[c].name);
            rc = RWY_EINPUT;
        }
    double v[32];
    while (rc == 0 && rwy_csv_row(&r, true, &rc, err, errlen)) {
        const char *mode = NULL;
        for (size_t c = 0; c < ncols && rc == 0; c++) {
            v[c] = NAN;
            if (idx[c] < 0)
                continue;
            const char *t = r.fld[idx[c]];
            if (cols[c].text) {
                mode = t;
                if (strcmp(t, "voice") != 0 && strcmp(t, "datalink") != 0) {
                    snprintf(err, errlen, "%s:%ld: column '%s': '%s' is not voice "
                             "or datalink", path, r.lineno, cols[c].name, t);
                    rc = RWY_EINPUT;
                }
            } else if ((*t || !cols[c].allow_empty) && rwy_parse_double(t, &v[c]) != 0) {
                snprintf(err, errlen, "%s:%ld: column '%s': '%s' is not a number",
                         path, r.lineno, cols[c].name, t);
                rc = RWY_EINPUT;
            } else if (*t && (!(v[c] >= cols[c].lo && v[c] <= cols[c].hi) ||
                              (cols[c].whole && v[c] != floor(v[c])))) {
                snprintf(err, errlen, "%s:%ld: column '%s': %s is out of range; allowed "
                         "[%g, %g]%s", path, r.lineno, cols[c].name, t, cols[c].lo,
                         cols[c].hi, cols[c].whole ? ", whole numbers" : "");
                rc = RWY_EINPUT;
            }
        }
        int why = rc == 0 ? row(ctx, v, mode) : 0;
        if (why == RWY_EINPUT) {
            snprintf(err, errlen, "%s:%ld: a bin whose low edge is not below its high "
                     "one", path, r.lineno);
            rc = why;
        } else if (why != 0) {
            snprintf(err, errlen, "%s: out of memory", path);
            rc = RWY_ENOMEM;
        }
    }
    rwy_csv_close(&r);
    return rc;
}

static const colspec cell_cols[] = {
    { "mode", true, false, 0, 0, false, false },
    { "pa", false, false, PA_RANGE, false, false },
    { "beta_si_lo", false, false, EDGE_RANGE, false, false },
    { "beta_si_hi", false, false, EDGE_RANGE, false, false },
    { "beta_dw_lo", false, false, EDGE_RANGE, false, false },
    { "beta_dw_hi", false, false, EDGE_RANGE, false, false },
    { "beta_si_mean", false, false, EDGE_RANGE, false, false },
    { "beta_dw_mean", false, false, EDGE_RANGE, false, false },
    { "throughput_n", false, false, COUNT_RANGE, false },
    { "throughput_mean", false, true, VALUE_RANGE, false, false },
    { "throughput_sd", false, true, VALUE_RANGE, false, false },
    { "throughput_ci95", false, true, VALUE_RANGE, false, false },
    { "immediate_n", false, false, COUNT_RANGE, false },
    { "immediate_mean", false, true, VALUE_RANGE, false, false },
    { "immediate_sd", false, true, VALUE_RANGE, false, false },
    { "immediate_ci95", false, true, VALUE_RANGE, false, false },
    { "hold_n", false, false, COUNT_RANGE, false },
    { "hold_mean", false, true, VALUE_RANGE, false, false },
    { "hold_sd", false, true, VALUE_RANGE, false, false },
    { "hold_ci95", false, true, VALUE_RANGE, false, false },
    { "theory_throughput", false, true, VALUE_RANGE, false, false },
    /* a steady-state table's */
    { "p95_n", false, true, COUNT_RANGE, true },
    { "p95_mean", false, true, VALUE_RANGE, false, true },
    { "p95_sd", false, true, VALUE_RANGE, false, true },
    { "p95_ci95", false, true, VALUE_RANGE, false, true },
    { "growth_n", false, true, COUNT_RANGE, true },
    { "growth_mean", false, true, VALUE_RANGE, false, true },
    { "growth_sd", false, true, VALUE_RANGE, false, true },
    { "growth_ci95", false, true, VALUE_RANGE, false, true },
    { "stable", false, true, 0, 1, true, true },
};

typedef struct cells_ctx {
    rwy_cells *c;
    size_t cap;
} cells_ctx;

static rwy_stat stat_of(const double *v)
{
    return (rwy_stat){ .n = (uint64_t)v[0], .mean = v[1], .sd = v[2], .ci95 = v[3] };
}

static int cell_row(void *ctx, const double *v, const char *mode)
{
    cells_ctx *k = ctx;
    if (!(v[2] < v[3]) || !(v[4] < v[5]))
        return RWY_EINPUT;
    if (RWY_GROW(k->c->v, k->c->n + 1, k->cap) != 0)
        return RWY_ENOMEM;
    k->c->v[k->c->n++] = (rwy_cell){
        .mode = strcmp(mode, "voice") == 0 ? RWY_MODE_VOICE : RWY_MODE_DATALINK,
        .pa = v[1], .si_lo = v[2], .si_hi = v[3], .dw_lo = v[4], .dw_hi = v[5],
        .si_mean = v[6], .dw_mean = v[7], .thr = stat_of(v + 8),
        .imm = stat_of(v + 12), .hold = stat_of(v + 16), .theory = v[20],
        .p95 = isnan(v[21]) ? (rwy_stat){ .mean = NAN } : stat_of(v + 21),
        .growth = isnan(v[25]) ? (rwy_stat){ .mean = NAN } : stat_of(v + 25),
        .stable = !(v[29] == 0),
    };
    return 0;
}

int rwy_cells_read(const char *path, rwy_cells *c, char *err, size_t errlen)
{
    *c = (rwy_cells){ 0 };
    cells_ctx k = { c, 0 };
    int rc = read_table(path, cell_cols, sizeof cell_cols / sizeof cell_cols[0],
                        cell_row, &k, note_cells, c, err, errlen);
    if (rc != RWY_OK)
        rwy_cells_free(c);
    return rc;
}

static const colspec slope_cols[] = {
    { "mode", true, false, 0, 0, false, false },
    { "pa", false, false, PA_RANGE, false, false },
    { "beta_si_lo", false, false, EDGE_RANGE, false, false },
    { "beta_si_hi", false, false, EDGE_RANGE, false, false },
    { "points", false, false, COUNT_RANGE, false },
    { "a_s", false, true, VALUE_RANGE, false, false },
    { "rate_per_ac_h", false, true, VALUE_RANGE, false, false },
    { "rate_se", false, true, VALUE_RANGE, false, false },
    { "r2", false, true, VALUE_RANGE, false, false },
};

typedef struct slopes_ctx {
    rwy_slopes *s;
    size_t cap;
} slopes_ctx;

static int slope_row(void *ctx, const double *v, const char *mode)
{
    slopes_ctx *k = ctx;
    if (RWY_GROW(k->s->v, k->s->n + 1, k->cap) != 0)
        return RWY_ENOMEM;
    k->s->v[k->s->n++] = (rwy_slope){
        .mode = strcmp(mode, "voice") == 0 ? RWY_MODE_VOICE : RWY_MODE_DATALINK,
        .pa = v[1], .si_lo = v[2], .si_hi = v[3],
        .fit = { .points = (size_t)v[4], .a = v[5], .rate = v[6], .rate_se = v[7],
                 .r2 = v[8], .method = "read" },
    };
    return 0;
}

int rwy_slopes_read(const char *path, rwy_slopes *s, char *err, size_t errlen)
{
    *s = (rwy_slopes){ 0 };
    slopes_ctx k = { s, 0 };
    int rc = read_table(path, slope_cols, sizeof slope_cols / sizeof slope_cols[0],
                        slope_row, &k, NULL, NULL, err, errlen);
    if (rc != RWY_OK)
        rwy_slopes_free(s);
    return rc;
}

/* ---- theory ---------------------------------------------------------------- */

static const colspec theory_cols[] = {
    { "beta_si", false, false, 0, 1e5, false, false },
    { "beta_dw", false, false, 0, 1e5, false, false },
    { "throughput", false, false, 0, 1e5, false, false },
    { "immediate_sparse", false, false, 0, 1, false, false },
};

typedef struct theory_ctx {
    double *v;           /* rows x 4 */
    size_t n, cap;
} theory_ctx;

static int theory_row(void *ctx, const double *v, const char *mode)
{
    theory_ctx *k = ctx;
    if (k->n >= RWY_THEORY_MAX_POINTS)
        return RWY_EINVAL;
    if (RWY_GROW(k->v, 4 * (k->n + 1), k->cap) != 0)
        return RWY_ENOMEM;
    memcpy(k->v + 4 * k->n++, v, 4 * sizeof *v);
    return 0;
}

/* "# rwycap theory: tsep=64, ..." */
static void note_tsep(void *ctx, const char *line)
{
    rwy_theory_table *tt = ctx;
    /* written by rwycap theory with a fleet or occupancy */
    if (strstr(line, "fleet-si=") || strstr(line, "rot="))
        tt->pairs = true;
    const char *p = strstr(line, "tsep=");
    double t;
    char num[32];
    if (!p)
        return;
    size_t n = strcspn(p + 5, ", \t\r\n");
    if (n == 0 || n >= sizeof num)
        return;
    memcpy(num, p + 5, n);
    num[n] = '\0';
    if (rwy_parse_double(num, &t) == 0 && t > 0 && t <= 1e5)
        tt->tsep = t;
}

static int dcmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The distinct values of column c of the rows, sorted: their count. */
static size_t distinct(const double *rows, size_t n, int c, double *out)
{
    for (size_t i = 0; i < n; i++)
        out[i] = rows[4 * i + c];
    qsort(out, n, sizeof *out, dcmp);
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        if (m == 0 || out[i] != out[m - 1])
            out[m++] = out[i];
    return m;
}

static long find(const double *v, size_t n, double x)
{
    const double *p = bsearch(&x, v, n, sizeof *v, dcmp);
    return p ? (long)(p - v) : -1;
}

int rwy_theory_read(const char *path, rwy_theory_table *t, char *err, size_t errlen)
{
    *t = (rwy_theory_table){ .tsep = 64 };
    theory_ctx k = { 0 };
    int rc = read_table(path, theory_cols, sizeof theory_cols / sizeof theory_cols[0],
                        theory_row, &k, note_tsep, t, err, errlen);
    if (rc != RWY_OK && k.n >= RWY_THEORY_MAX_POINTS)
        rc = rwy_fail(err, errlen, RWY_EINPUT, "%s: more than %d points; a theory grid "
                      "has at most 1000 x 1000", path, RWY_THEORY_MAX_POINTS);
    if (rc == RWY_OK && k.n == 0) {
        snprintf(err, errlen, "%s: no rows", path);
        rc = RWY_EINPUT;
    }
    if (rc == RWY_OK) {
        t->si = malloc(k.n * sizeof *t->si);
        t->dw = malloc(k.n * sizeof *t->dw);
        if (!t->si || !t->dw)
            rc = rwy_fail(err, errlen, RWY_ENOMEM, "%s: out of memory", path);
    }
    if (rc == RWY_OK) {
        t->nsi = distinct(k.v, k.n, 0, t->si);
        t->ndw = distinct(k.v, k.n, 1, t->dw);
        /* a full grid, every node once: what a contour needs */
        if (t->nsi * t->ndw != k.n || t->nsi < 2 || t->ndw < 2) {
            snprintf(err, errlen, "%s: %zu points are not a grid of %zu beta_SI x %zu "
                     "beta_DW values, each node once (at least 2 x 2)", path, k.n, t->nsi,
                     t->ndw);
            rc = RWY_EINPUT;
        }
    }
    if (rc == RWY_OK) {
        t->thr = malloc(k.n * sizeof *t->thr);
        t->imm = malloc(k.n * sizeof *t->imm);
        bool *seen = calloc(k.n, sizeof *seen);
        if (!t->thr || !t->imm || !seen)
            rc = rwy_fail(err, errlen, RWY_ENOMEM, "%s: out of memory", path);
        for (size_t i = 0; rc == RWY_OK && i < k.n; i++) {
            size_t q = (size_t)find(t->dw, t->ndw, k.v[4 * i + 1]) * t->nsi +
                       (size_t)find(t->si, t->nsi, k.v[4 * i]);
            if (seen[q]) {
                snprintf(err, errlen, "%s: the node (%g, %g) twice", path, k.v[4 * i],
                         k.v[4 * i + 1]);
                rc = RWY_EINPUT;
            }
            seen[q] = true;
            t->thr[q] = k.v[4 * i + 2];
            t->imm[q] = k.v[4 * i + 3];
        }
        free(seen);
    }
    free(k.v);
    if (rc != RWY_OK)
        rwy_theory_free(t);
    return rc;
}

void rwy_theory_free(rwy_theory_table *t)
{
    free(t->si);
    free(t->dw);
    free(t->thr);
    free(t->imm);
    *t = (rwy_theory_table){ 0 };
}
