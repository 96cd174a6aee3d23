/* model.c: the sparse route map, the spacing term and the model file. */
#include "model.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../csv.h"
#include "../rng.h"
#include "../params.h"
#include "field.h"

void atc_model_init(atc_model *m)
{
    *m = (atc_model){ .unseen = 100, .l_xy = 7.5, .l_z = 3, .u = 1 };
}

void atc_model_free(atc_model *m)
{
    free(m->key);
    free(m->w);
    atc_model_init(m);
}

#define PSI_BIN (2 * M_PI / ATC_GRID_PSI_BINS)

static bool pack(long ix, long iy, long iz, long ipsi, uint64_t *cell)
{
    ix += 32768;
    iy += 32768;
    iz += 512;
    if (ix < 0 || ix > 65535 || iy < 0 || iy > 65535 || iz < 0 || iz > 1023 || ipsi < 0 ||
        ipsi >= ATC_GRID_PSI_BINS)
        return false;
    *cell = (uint64_t)ix | (uint64_t)iy << 16 | (uint64_t)iz << 32 | (uint64_t)ipsi << 42;
    return true;
}

static void unpack(uint64_t c, long v[4])
{
    v[0] = (long)(c & 0xffff) - 32768;
    v[1] = (long)(c >> 16 & 0xffff) - 32768;
    v[2] = (long)(c >> 32 & 0x3ff) - 512;
    v[3] = (long)(c >> 42 & 0x3f);
}

bool atc_model_cell(double x, double y, double z, double psi, uint64_t *cell)
{
    if (!(fabs(x) < 8000 && fabs(y) < 8000 && fabs(z) < 63))
        return false;
    long b = lround(psi / PSI_BIN) % ATC_GRID_PSI_BINS;
    return pack(lround(x / ATC_GRID_XY), lround(y / ATC_GRID_XY), lround(z / ATC_GRID_Z),
                b < 0 ? b + ATC_GRID_PSI_BINS : b, cell);
}

/* The slot of a cell: where it is, or the empty one it would go to. */
static size_t slot(const atc_model *m, uint64_t cell)
{
    size_t h = rwy_splitmix64(cell) & (m->cap - 1);
    while (m->key[h] && m->key[h] != cell + 1)
        h = (h + 1) & (m->cap - 1);
    return h;
}

double atc_model_weight(const atc_model *m, uint64_t cell)
{
    if (m->cap == 0)
        return m->unseen;
    size_t h = slot(m, cell);
    return m->key[h] ? m->w[h] : m->unseen;
}

static int grow(atc_model *m)
{
    size_t cap = m->cap ? 2 * m->cap : 1024;
    uint64_t *k = calloc(cap, sizeof *k);
    double *w = malloc(cap * sizeof *w);
    if (!k || !w) {
        free(k);
        free(w);
        return RWY_ENOMEM;
    }
    atc_model old = *m;
    m->key = k;
    m->w = w;
    m->cap = cap;
    for (size_t i = 0; i < old.cap; i++)
        if (old.key[i]) {
            size_t h = slot(m, old.key[i] - 1);
            m->key[h] = old.key[i];
            m->w[h] = old.w[i];
        }
    free(old.key);
    free(old.w);
    return 0;
}

int atc_model_set(atc_model *m, uint64_t cell, double w)
{
    if (2 * (m->n + 1) > m->cap && grow(m) != 0)
        return RWY_ENOMEM;
    size_t h = slot(m, cell);
    if (!m->key[h]) {
        m->key[h] = cell + 1;
        m->n++;
    }
    m->w[h] = w;
    return 0;
}

double atc_model_route(const atc_model *m, double x, double y, double z, double psi)
{
    uint64_t c;
    return atc_model_cell(x, y, z, psi, &c) ? atc_model_weight(m, c) : m->unseen;
}

double atc_model_space(const atc_model *m, const atc_track *const *others, size_t n,
                       double x, double y, double z, double t, double grad[2])
{
    double j = 0;
    if (grad)
        grad[0] = grad[1] = 0;
    for (size_t i = 0; i < n; i++) {
        double ox, oy, oz;
        if (!atc_track_at(others[i], t, &ox, &oy, &oz))
            continue;
        double a = m->l_xy - hypot(x - ox, y - oy), b = m->l_z - fabs(z - oz);
        if (a <= 0 || b <= 0)
            continue;
        j += m->u * a * b;
        if (grad) {
            grad[0] += m->u * b;
            grad[1] += m->u * a;
        }
    }
    return j;
}

double atc_model_cost(void *ctx, double x, double y, double z, double psi, double t)
{
    const atc_cost_ctx *c = ctx;
    return atc_model_route(c->m, x, y, z, psi) +
           atc_model_space(c->m, c->others, c->n_others, x, y, z, t, NULL);
}

double atc_model_guide(void *ctx, double x, double y)
{
    const atc_cost_ctx *c = ctx;
    return c->field ? atc_field_at(c->field, x, y) : NAN;
}

/* ---- the file ----------------------------------------------------------- */

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

int atc_model_write(FILE *f, const atc_model *m)
{
    uint64_t *cells = malloc((m->n ? m->n : 1) * sizeof *cells);
    if (!cells)
        return RWY_ENOMEM;
    size_t k = 0;
    for (size_t i = 0; i < m->cap; i++)
        if (m->key[i])
            cells[k++] = m->key[i] - 1;
    if (k > 1)
        qsort(cells, k, sizeof *cells, cmp_u64);
    fprintf(f, "# rwycap atc model %d\n# grid %g %g %g %d\n# unseen %.17g\n"
               "# spacing %.17g %.17g %.17g\n",
            ATC_MODEL_VERSION, ATC_GRID_XY, ATC_GRID_XY, ATC_GRID_Z, ATC_GRID_PSI_BINS,
            m->unseen, m->l_xy, m->l_z, m->u);
    if (m->trained[0])
        fprintf(f, "# trained %s\n", m->trained);
    fputs("ix,iy,iz,ipsi,weight\n", f);
    for (size_t i = 0; i < k; i++) {
        long v[4];
        unpack(cells[i], v);
        fprintf(f, "%ld,%ld,%ld,%ld,%.17g\n", v[0], v[1], v[2], v[3],
                atc_model_weight(m, cells[i]));
    }
    free(cells);
    return ferror(f) ? RWY_EIO : 0;
}

typedef struct preamble {
    rwy_csv *r;
    atc_model *m;
    int line;                 /* comment lines seen */
    bool grid, unseen, spacing;
    char err[256];
} preamble;

static bool numbers(const char *s, double *v, int n)
{
    char *end;
    for (int i = 0; i < n; i++) {
        errno = 0;
        v[i] = strtod(s, &end);
        if (end == s || errno || !isfinite(v[i]))
            return false;
        s = end;
    }
    while (*s == ' ' || *s == '\t' || *s == '\r')
        s++;
    return *s == '\0';
}

static void on_comment(void *ctx, const char *line)
{
    preamble *p = ctx;
    if (p->err[0])
        return;
    const char *path = p->r->path;
    long ln = p->r->lineno;
    const char *s = line + 1;
    while (*s == ' ')
        s++;
    if (p->line++ == 0) {
        int version;
        if (sscanf(s, "rwycap atc model %d", &version) != 1)
            snprintf(p->err, sizeof p->err,
                     "%s:%ld: not an rwycap atc model (no '# rwycap atc model 1' line)", path,
                     ln);
        else if (version != ATC_MODEL_VERSION)
            snprintf(p->err, sizeof p->err,
                     "%s:%ld: model version %d; this rwycap reads version %d", path, ln,
                     version, ATC_MODEL_VERSION);
        return;
    }
    double v[4] = { 0 };
    if (strncmp(s, "grid ", 5) == 0) {
        if (!numbers(s + 5, v, 4) || v[0] != ATC_GRID_XY || v[1] != ATC_GRID_XY ||
            v[2] != ATC_GRID_Z || v[3] != ATC_GRID_PSI_BINS)
            snprintf(p->err, sizeof p->err, "%s:%ld: grid '%s'; this rwycap uses %g %g %g %d",
                     path, ln, s + 5, ATC_GRID_XY, ATC_GRID_XY, ATC_GRID_Z, ATC_GRID_PSI_BINS);
        p->grid = true;
    } else if (strncmp(s, "unseen ", 7) == 0) {
        if (!numbers(s + 7, v, 1) || v[0] < 0)
            snprintf(p->err, sizeof p->err, "%s:%ld: unseen '%s' is not a number >= 0", path,
                     ln, s + 7);
        p->m->unseen = v[0];
        p->unseen = true;
    } else if (strncmp(s, "spacing ", 8) == 0) {
        if (!numbers(s + 8, v, 3) || v[0] < 0 || v[1] < 0 || v[2] < 0)
            snprintf(p->err, sizeof p->err,
                     "%s:%ld: spacing '%s' is not L_XY L_Z U (numbers >= 0)", path, ln, s + 8);
        p->m->l_xy = v[0];
        p->m->l_z = v[1];
        p->m->u = v[2];
        p->spacing = true;
    } else if (strncmp(s, "trained ", 8) == 0) {
        snprintf(p->m->trained, sizeof p->m->trained, "%s", s + 8);
    }
}

int atc_model_read(const char *path, atc_model *m, char *err, size_t errlen)
{
    atc_model_init(m);
    rwy_csv r;
    int rc = rwy_csv_open(&r, path, err, errlen);
    if (rc != RWY_OK)
        return rc;
    preamble p = { .r = &r, .m = m };
    if ((rc = rwy_csv_header(&r, on_comment, &p, err, errlen)) != RWY_OK) {
        if (p.err[0]) {
            snprintf(err, errlen, "%s", p.err);
            rc = RWY_EINPUT;
        }
        goto done;
    }
    rc = RWY_EINPUT;
    if (p.err[0]) {
        snprintf(err, errlen, "%s", p.err);
        goto done;
    }
    if (p.line == 0) {
        snprintf(err, errlen, "%s:1: not an rwycap atc model (no '# rwycap atc model 1' line)",
                 path);
        goto done;
    }
    if (!p.grid || !p.unseen || !p.spacing) {
        snprintf(err, errlen, "%s: the preamble lacks its %s line", path,
                 !p.grid ? "grid" : !p.unseen ? "unseen" : "spacing");
        goto done;
    }
    static const char *cols[] = { "ix", "iy", "iz", "ipsi", "weight" };
    if (r.header_n != 5)
        goto bad_header;
    for (int i = 0; i < 5; i++)
        if (rwy_csv_column(&r, cols[i]) != i)
            goto bad_header;
    int k = 0;
    while (rwy_csv_row(&r, true, &k, err, errlen)) {
        double v[5];
        for (int i = 0; i < 5; i++)
            if (rwy_parse_double(r.fld[i], &v[i]) != 0 || (i < 4 && v[i] != floor(v[i]))) {
                snprintf(err, errlen, "%s:%ld: %s '%s' is not %s", path, r.lineno, cols[i],
                         r.fld[i], i < 4 ? "an integer" : "a number");
                goto done;
            }
        uint64_t c;
        /* the grid's indices are far inside a long: a bigger one is outside */
        bool inside = true;
        for (int i = 0; i < 4; i++)
            inside = inside && fabs(v[i]) <= 1e9;
        if (v[4] < 0 || !inside ||
            !pack((long)v[0], (long)v[1], (long)v[2], (long)v[3], &c)) {
            if (v[4] < 0)
                snprintf(err, errlen, "%s:%ld: weight below 0", path, r.lineno);
            else
                snprintf(err, errlen, "%s:%ld: cell outside the grid (ix and iy from -32768 "
                         "to 32767, iz from -512 to 511, ipsi from 0 to %d)", path, r.lineno,
                         ATC_GRID_PSI_BINS - 1);
            goto done;
        }
        if (m->cap && m->key[slot(m, c)]) {
            snprintf(err, errlen, "%s:%ld: cell %s,%s,%s,%s given twice", path, r.lineno,
                     r.fld[0], r.fld[1], r.fld[2], r.fld[3]);
            goto done;
        }
        if (atc_model_set(m, c, v[4]) != 0) {
            snprintf(err, errlen, "%s: out of memory", path);
            rc = RWY_ENOMEM;
            goto done;
        }
    }
    if (k < 0)
        goto done;
    rc = 0;
    goto done;
bad_header:
    snprintf(err, errlen, "%s:%ld: the header must be ix,iy,iz,ipsi,weight", path, r.lineno);
done:
    rwy_csv_close(&r);
    if (rc != 0)
        atc_model_free(m);
    return rc;
}
