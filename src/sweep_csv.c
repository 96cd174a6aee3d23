/* sweep_csv.c: writing and reading sweep rows. */
#include "sweep_csv.h"

#include "csv.h"
#include "grow.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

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
    fprintf(f, ",%llu,%llu,%llu,%llu,%llu\n", (unsigned long long)r->m.n_si,
            (unsigned long long)r->m.n_downwind, (unsigned long long)r->m.n_merged,
            (unsigned long long)(r->m.n_downwind - r->m.n_merged),
            (unsigned long long)r->m.n_immediate);
}

bool rwy_sweep_row_check(const rwy_sweep *sw, uint64_t index, const char *line)
{
    char buf[1024], *f[16];
    snprintf(buf, sizeof buf, "%s", line);
    buf[strcspn(buf, "\r\n")] = '\0';
    if (rwy_csv_split(buf, f, 16) != 16)
        return false;
    uint64_t unit = index / sw->rows_per_unit;
    size_t r = index % sw->rows_per_unit;
    rwy_params p;
    rwy_sweep_row_params(sw, unit, r, &p);
    char want[40];
    snprintf(want, sizeof want, "%llu", (unsigned long long)(unit / sw->d.reps));
    if (strcmp(f[0], want) != 0)
        return false;
    snprintf(want, sizeof want, "%llu", (unsigned long long)(unit % sw->d.reps));
    if (strcmp(f[1], want) != 0 || strcmp(f[6], rwy_mode_name(p.mode)) != 0)
        return false;
    rwy_format_double(p.pa, want, sizeof want);
    return strcmp(f[7], want) == 0;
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

/* "# params: ... tsep=64 ... ideal=true" */
typedef struct header_info {
    double tsep;
    bool ideal;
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
}

int rwy_samples_read(rwy_samples *s, const char *path, char *err, size_t errlen)
{
    rwy_csv r;
    int rc = rwy_csv_open(&r, path, err, errlen);
    if (rc != RWY_OK)
        return rc;
    size_t keep = s->n;
    header_info h = { .tsep = 64 };
    int col[N_REQUIRED];
    if ((rc = rwy_csv_header(&r, read_params_line, &h, err, errlen)) != RWY_OK &&
        strstr(err, "no header"))
        snprintf(err, errlen, "%s: no header line; not a sweep CSV", path);
    bool counts = rc == 0 && rwy_csv_column(&r, "count_si") >= 0;
    const char *const *required = counts ? count_columns : rate_columns;
    for (int c = 0; rc == 0 && c < N_REQUIRED; c++)
        if ((col[c] = rwy_csv_column(&r, required[c])) < 0) {
            snprintf(err, errlen, "%s:%ld: no column '%s'; a sweep CSV has %s",
                     path, r.lineno, required[c],
                     counts ? ATC_SWEEP_COLUMNS : RWY_SWEEP_COLUMNS);
            rc = RWY_EINPUT;
        }
    if (rc == 0 && s->files > 0 && counts != s->counts) {
        snprintf(err, errlen, "%s: %s, the other files %s; analyse them apart", path,
                 counts ? "aircraft counts (atc sweep)" : "arrival rates (sweep)",
                 s->counts ? "counts" : "rates");
        rc = RWY_EINPUT;
    }
    while (rc == 0 && rwy_csv_row(&r, true, &rc, err, errlen)) {
        char **fld = r.fld;
        rwy_sample x;
        int bad = -1;
        /* a count may be 0 (no aircraft of that stream), a rate may not */
        if (num_field(fld[col[C_BSI]], false, &x.beta_si) != 0 ||
            !(counts ? x.beta_si >= 0 : x.beta_si > 0))
            bad = C_BSI;
        else if (num_field(fld[col[C_BDW]], false, &x.beta_dw) != 0 ||
                 !(counts ? x.beta_dw >= 0 : x.beta_dw > 0))
            bad = C_BDW;
        else if (num_field(fld[col[C_PA]], false, &x.pa) != 0 || !(x.pa > 0) ||
                 x.pa > 1)
            bad = C_PA;
        else if (num_field(fld[col[C_THR]], false, &x.throughput) != 0 ||
                 x.throughput < 0)
            bad = C_THR;
        else if (num_field(fld[col[C_IMM]], true, &x.immediate) != 0 ||
                 x.immediate < 0 || x.immediate > 1)
            bad = C_IMM;
        else if (num_field(fld[col[C_HOLD]], true, &x.hold) != 0 || x.hold < 0)
            bad = C_HOLD;
        if (bad >= 0) {
            snprintf(err, errlen, "%s:%ld: column '%s': '%s' is not a valid value",
                     path, r.lineno, required[bad], fld[col[bad]]);
            rc = RWY_EINPUT;
            break;
        }
        const char *m = fld[col[C_MODE]];
        if (strcmp(m, "voice") == 0)
            x.mode = RWY_MODE_VOICE;
        else if (strcmp(m, "datalink") == 0)
            x.mode = RWY_MODE_DATALINK;
        else {
            snprintf(err, errlen, "%s:%ld: column 'mode': '%s' is not voice or "
                     "datalink", path, r.lineno, m);
            rc = RWY_EINPUT;
            break;
        }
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
    s->counts = counts;
    s->tsep = h.tsep;
    s->files++;
    return 0;
}

void rwy_samples_free(rwy_samples *s)
{
    free(s->v);
    *s = (rwy_samples){ 0 };
}
