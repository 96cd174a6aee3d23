/* model.c: the sparse route map, the spacing term and the model file. */
#include "model.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../csv.h"
#include "../grow.h"
#include "../rng.h"
#include "../params.h"
#include "field.h"
#include "hypot.h"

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

/* lround(v) without the call: v - (long)v is exact below 2^52, and a
 * half rounds away from zero as lround's does. */
static inline long round_away(double v)
{
    if (!(fabs(v) < 0x1p52))
        return lround(v);
    long i = (long)v;
    double f = v - (double)i;
    /* no branch on the fraction: it is a coin toss */
    return i + (f >= 0.5) - (f <= -0.5);
}

/* The grid indices of a point, as atc_model_cell() packs them (within
 * the range checked here, pack() always succeeds); false outside it. */
static inline bool indices(double x, double y, double z, double psi, long v[4])
{
    if (!(fabs(x) < 8000 && fabs(y) < 8000 && fabs(z) < 63))
        return false;
    long b = round_away(psi / PSI_BIN) % ATC_GRID_PSI_BINS;
    v[0] = round_away(x / ATC_GRID_XY);
    v[1] = round_away(y / ATC_GRID_XY);
    v[2] = round_away(z / ATC_GRID_Z);
    v[3] = b < 0 ? b + ATC_GRID_PSI_BINS : b;
    return true;
}

bool atc_model_cell(double x, double y, double z, double psi, uint64_t *cell)
{
    long v[4];
    return indices(x, y, z, psi, v) && pack(v[0], v[1], v[2], v[3], cell);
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
        double a = m->l_xy - atc_hypot(x - ox, y - oy), b = m->l_z - fabs(z - oz);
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

/* ---- the route index ------------------------------------------------------ */

/* Beyond these the dense layout would cost more memory than it saves. */
#define MAX_COLUMNS ((size_t)1 << 22)
#define MAX_ENTRIES ((size_t)1 << 26)

void atc_route_index_free(atc_route_index *r)
{
    free(r->col);
    free(r->idx);
    free(r->w);
    *r = (atc_route_index){ 0 };
}

/* The shortest circular run of heading bins holding every bit of mask:
 * it starts after the longest run of clear bits. */
static void heading_run(uint64_t mask, uint8_t *first, uint8_t *n)
{
    int gap = -1, start = 0;
    for (int b = 0; b < ATC_GRID_PSI_BINS; b++) {
        if (!(mask >> b & 1))
            continue;
        int g = 0;
        while (g < ATC_GRID_PSI_BINS - 1 && !(mask >> ((b + 1 + g) % ATC_GRID_PSI_BINS) & 1))
            g++;
        if (g > gap) {
            gap = g;
            start = (b + 1 + g) % ATC_GRID_PSI_BINS;
        }
    }
    *first = (uint8_t)start;
    *n = (uint8_t)(ATC_GRID_PSI_BINS - gap);
}

static uint64_t bits_of(double v)
{
    uint64_t b;
    memcpy(&b, &v, sizeof b);
    return b;
}

/* By bit pattern: the index must give back each weight's own bits. */
static int cmp_bits(const void *a, const void *b)
{
    uint64_t x = bits_of(*(const double *)a), y = bits_of(*(const double *)b);
    return x < y ? -1 : x > y;
}

static uint16_t palette_find(const double *w, size_t n, double v)
{
    uint64_t key = bits_of(v);
    size_t lo = 0, hi = n;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (bits_of(w[mid]) <= key)
            lo = mid;
        else
            hi = mid;
    }
    return (uint16_t)lo;
}

/* The distinct weights of the map and unseen, sorted by their bits. */
static int palette_build(atc_route_index *r, const atc_model *m, size_t *nw)
{
    r->w = malloc((m->n + 1) * sizeof *r->w);
    if (!r->w)
        return RWY_ENOMEM;
    size_t k = 0;
    r->w[k++] = m->unseen;
    for (size_t i = 0; i < m->cap; i++)
        if (m->key[i])
            r->w[k++] = m->w[i];
    qsort(r->w, k, sizeof *r->w, cmp_bits);
    size_t u = 1;
    for (size_t i = 1; i < k; i++)
        if (bits_of(r->w[i]) != bits_of(r->w[u - 1]))
            r->w[u++] = r->w[i];
    if (u > UINT16_MAX)
        return RWY_EFAIL;
    *nw = u;
    r->unseen_idx = palette_find(r->w, u, m->unseen);
    return 0;
}

/* Each column's heights and headings; the entries they need in *total. */
static int columns_size(atc_route_index *r, const atc_model *m, size_t *total)
{
    size_t nc = r->nx * r->ny;
    uint64_t *mask = calloc(nc ? nc : 1, sizeof *mask);
    int16_t *ztop = malloc((nc ? nc : 1) * sizeof *ztop);
    r->col = calloc(nc ? nc : 1, sizeof *r->col);
    int rc = RWY_ENOMEM;
    if (!mask || !ztop || !r->col)
        goto done;
    for (size_t s = 0; s < m->cap; s++) {
        if (!m->key[s])
            continue;
        long v[4];
        unpack(m->key[s] - 1, v);
        size_t c = (size_t)(v[1] - r->iy0) * r->nx + (size_t)(v[0] - r->ix0);
        if (!mask[c] || v[2] < r->col[c].iz0)
            r->col[c].iz0 = (int16_t)v[2];
        if (!mask[c] || v[2] > ztop[c])
            ztop[c] = (int16_t)v[2];
        mask[c] |= (uint64_t)1 << v[3];
    }
    *total = 0;
    rc = RWY_EFAIL;
    for (size_t c = 0; c < nc; c++) {
        if (!mask[c])
            continue;
        atc_route_col *col = &r->col[c];
        heading_run(mask[c], &col->ipsi0, &col->npsi);
        col->nz = (uint16_t)(ztop[c] - col->iz0 + 1);
        col->off = (uint32_t)*total;
        *total += (size_t)col->nz * col->npsi;
        if (*total > MAX_ENTRIES)
            goto done;
    }
    rc = 0;
done:
    free(mask);
    free(ztop);
    return rc;
}

int atc_route_index_build(atc_route_index *r, const atc_model *m)
{
    *r = (atc_route_index){ .unseen = m->unseen };
    long lo[2] = { 0, 0 }, hi[2] = { -1, -1 };
    bool any = false;
    for (size_t s = 0; s < m->cap; s++) {
        if (!m->key[s])
            continue;
        long v[4];
        unpack(m->key[s] - 1, v);
        for (int a = 0; a < 2; a++) {
            lo[a] = !any || v[a] < lo[a] ? v[a] : lo[a];
            hi[a] = !any || v[a] > hi[a] ? v[a] : hi[a];
        }
        any = true;
    }
    r->ix0 = lo[0];
    r->iy0 = lo[1];
    r->nx = (size_t)(hi[0] - lo[0] + 1);
    r->ny = (size_t)(hi[1] - lo[1] + 1);
    size_t nw = 0, total = 0;
    int rc = RWY_EFAIL;
    if (r->nx > MAX_COLUMNS / (r->ny ? r->ny : 1))
        goto fail;
    if ((rc = palette_build(r, m, &nw)) != 0 || (rc = columns_size(r, m, &total)) != 0)
        goto fail;
    rc = RWY_ENOMEM;
    if (!(r->idx = malloc((total ? total : 1) * sizeof *r->idx)))
        goto fail;
    for (size_t e = 0; e < total; e++)
        r->idx[e] = r->unseen_idx;
    for (size_t s = 0; s < m->cap; s++) {
        if (!m->key[s])
            continue;
        long v[4];
        unpack(m->key[s] - 1, v);
        const atc_route_col *c = &r->col[(size_t)(v[1] - r->iy0) * r->nx + (size_t)(v[0] - r->ix0)];
        long p = v[3] - c->ipsi0;
        if (p < 0)
            p += ATC_GRID_PSI_BINS;
        r->idx[c->off + (size_t)(v[2] - c->iz0) * c->npsi + (size_t)p] =
            palette_find(r->w, nw, m->w[s]);
    }
    return 0;
fail:
    atc_route_index_free(r);
    return rc;
}


uint16_t atc_route_index_idx(const atc_route_index *r, double x, double y, double z,
                             double psi)
{
    long v[4];
    if (!indices(x, y, z, psi, v))
        return r->unseen_idx;
    size_t i = (size_t)(v[0] - r->ix0), j = (size_t)(v[1] - r->iy0);
    if (i >= r->nx || j >= r->ny)
        return r->unseen_idx;
    const atc_route_col *c = &r->col[j * r->nx + i];
    size_t kz = (size_t)(v[2] - c->iz0);
    long p = v[3] - c->ipsi0;
    if (p < 0)
        p += ATC_GRID_PSI_BINS;
    if (kz >= c->nz || p >= c->npsi)
        return r->unseen_idx;
    return r->idx[c->off + kz * c->npsi + (size_t)p];
}

double atc_route_index_at(const atc_route_index *r, double x, double y, double z, double psi)
{
    /* unseen is w[unseen_idx] */
    return r->w[atc_route_index_idx(r, x, y, z, psi)];
}

/* ---- J_route per lattice cell --------------------------------------------- */

int atc_route_memo_init(atc_route_memo *m, const atc_route_index *r, const atc_lattice *L,
                        size_t cap)
{
    size_t c = 1;
    while (c < cap)
        c *= 2;
    /* calloc: the pages of slots never used are never touched */
    *m = (atc_route_memo){ .r = r, .L = L, .cap = c, .key = calloc(c, sizeof *m->key),
                           .idx = calloc(c, sizeof *m->idx) };
    if (!m->key || !m->idx) {
        atc_route_memo_free(m);
        return RWY_ENOMEM;
    }
    return 0;
}

void atc_route_memo_free(atc_route_memo *m)
{
    free(m->key);
    free(m->idx);
    *m = (atc_route_memo){ 0 };
}

static void route_samples(const atc_route_memo *m, atc_cell c, uint16_t *v)
{
    double x, y, z, psi;
    atc_cell_centre(c, &x, &y, &z, &psi);
    for (int k = 0; k < ATC_NPRIM; k++)
        for (int i = 0; i < ATC_COST_SAMPLES; i++) {
            /* the point atc_plan_edge asks J at */
            const atc_offset *d = &m->L->sample[c.ipsi][k][i];
            v[k * ATC_COST_SAMPLES + i] =
                atc_route_index_idx(m->r, x + d->dx, y + d->dy, z + d->dz, psi + d->dpsi);
        }
}

void atc_route_memo_fill(atc_route_memo *m, atc_cell c,
                         double r[ATC_NPRIM][ATC_COST_SAMPLES])
{
    uint64_t key;
    uint16_t own[ATC_ROUTE_MEMO_SAMPLES], *v = own;
    if (atc_cell_key(c, &key)) {
        size_t h = rwy_splitmix64(key) & (m->cap - 1);
        v = m->idx[h];
        if (m->key[h] != key + 1) {
            route_samples(m, c, v);
            m->key[h] = key + 1;
        }
    } else {
        route_samples(m, c, v);
    }
    const double *w = m->r->w;
    for (int k = 0; k < ATC_NPRIM; k++)
        for (int i = 0; i < ATC_COST_SAMPLES; i++)
            r[k][i] = w[v[k * ATC_COST_SAMPLES + i]];
}

/* ---- the others' positions by time ------------------------------------------ */

void atc_space_memo_init(atc_space_memo *s)
{
    *s = (atc_space_memo){ 0 };
}

void atc_space_memo_reset(atc_space_memo *s)
{
    if (s->slot)
        memset(s->slot, 0, s->cap * sizeof *s->slot);
    s->used = 0;
    s->npos = 0;
    s->focused = false;
    s->n_near_t = 0;
    s->nnear = 0;
}

void atc_space_memo_free(atc_space_memo *s)
{
    free(s->slot);
    free(s->pos);
    free(s->near);
    atc_space_memo_init(s);
}

/* Fibonacci hashing: the times differ in their high mantissa bits, which
 * the multiply carries to the top. */
static size_t time_home(const atc_space_memo *s, double t)
{
    return (size_t)((bits_of(t) * 0x9e3779b97f4a7c15ULL) >> s->shift);
}

static int memo_grow(atc_space_memo *s)
{
    size_t cap = s->cap ? 2 * s->cap : 1024;
    atc_space_slot *v = calloc(cap, sizeof *v);
    if (!v)
        return RWY_ENOMEM;
    atc_space_memo old = *s;
    s->slot = v;
    s->cap = cap;
    s->shift = 64;
    for (size_t c = cap; c > 1; c >>= 1)
        s->shift--;
    for (size_t i = 0; i < old.cap; i++)
        if (old.slot[i].used) {
            size_t h = time_home(s, old.slot[i].t);
            while (v[h].used)
                h = (h + 1) & (cap - 1);
            v[h] = old.slot[i];
        }
    free(old.slot);
    return 0;
}

/* Time t's slot, filled on a miss (the same test atc_model_space makes
 * of each other); NULL when out of memory. */
static const atc_space_slot *memo_slot(atc_space_memo *s, const atc_track *const *others,
                                       size_t n, double t)
{
    if (2 * (s->used + 1) > s->cap && memo_grow(s) != 0)
        return NULL;
    size_t h = time_home(s, t);
    for (; s->slot[h].used; h = (h + 1) & (s->cap - 1))
        if (bits_of(s->slot[h].t) == bits_of(t))
            return &s->slot[h];
    if (s->npos / 3 + n > UINT32_MAX ||
        RWY_GROW(s->pos, s->npos + 3 * n, s->pcap) != 0)
        return NULL;
    atc_space_slot *v = &s->slot[h];
    *v = (atc_space_slot){ .t = t, .off = (uint32_t)(s->npos / 3), .used = true };
    for (size_t i = 0; i < n; i++) {
        double *p = s->pos + s->npos;
        if (atc_track_at(others[i], t, &p[0], &p[1], &p[2])) {
            s->npos += 3;
            v->n++;
        }
    }
    s->used++;
    return v;
}

/* J_space at (x, y, z) against the positions p[0 .. 3n), as
 * atc_model_space() sums it: the others it skips give no term there. */
static inline double space_sum(const atc_model *m, const double *p, uint32_t n, double x,
                               double y, double z)
{
    /* beyond this square distance hypot is above L_xy, whatever the
     * rounding of either */
    double far2 = m->l_xy * m->l_xy * (1 + 0x1p-40);
    double j = 0;
    for (uint32_t i = 0; i < n; i++, p += 3) {
        double b = m->l_z - fabs(z - p[2]);
        double dx = x - p[0], dy = y - p[1];
        /* hypot is no less than either leg (to within its ulp), so a leg
         * of L_xy or more makes a <= 0 without it */
        if (b <= 0 || fabs(dx) >= m->l_xy || fabs(dy) >= m->l_xy || dx * dx + dy * dy > far2)
            continue;
        double a = m->l_xy - atc_hypot(dx, dy);
        if (a <= 0)
            continue;
        j += m->u * a * b;
    }
    return j;
}

void atc_space_memo_focus(atc_space_memo *s, double x, double y, double z, double rxy,
                          double rz)
{
    s->focused = true;
    s->cx = x;
    s->cy = y;
    s->cz = z;
    s->rxy = rxy;
    s->rz = rz;
    s->n_near_t = 0;
    s->nnear = 0;
}

/* The others at t that can touch a point within the focus: those the
 * memo holds at t less than L_xy + rxy from the centre along both axes
 * and L_z + rz in height (a point within the focus is then more than L
 * from the rest along some axis).  NULL when memory runs out or the
 * focus has seen its ATC_SPACE_NEAR_TIMES times. */
static const atc_space_near *near_slot(const atc_model *m, atc_space_memo *s,
                                       const atc_track *const *others, size_t n, double t)
{
    for (size_t k = 0; k < s->n_near_t; k++)
        if (bits_of(s->near_t[k].t) == bits_of(t))
            return &s->near_t[k];
    if (s->n_near_t == ATC_SPACE_NEAR_TIMES)
        return NULL;
    const atc_space_slot *v = memo_slot(s, others, n, t);
    if (!v || RWY_GROW(s->near, s->nnear + 3 * (size_t)v->n, s->ncap) != 0)
        return NULL;
    const double margin = 1e-6;
    double rx = m->l_xy + s->rxy + margin, rz = m->l_z + s->rz + margin;
    atc_space_near *w = &s->near_t[s->n_near_t++];
    *w = (atc_space_near){ .t = t, .off = (uint32_t)(s->nnear / 3) };
    const double *p = s->pos + 3 * (size_t)v->off;
    for (uint32_t i = 0; i < v->n; i++, p += 3)
        if (fabs(p[0] - s->cx) < rx && fabs(p[1] - s->cy) < rx && fabs(p[2] - s->cz) < rz) {
            memcpy(s->near + s->nnear, p, 3 * sizeof *p);
            s->nnear += 3;
            w->n++;
        }
    return w;
}

double atc_model_space_memo(const atc_model *m, atc_space_memo *s,
                            const atc_track *const *others, size_t n, double x, double y,
                            double z, double t)
{
    if (s->focused && fabs(x - s->cx) <= s->rxy && fabs(y - s->cy) <= s->rxy &&
        fabs(z - s->cz) <= s->rz) {
        const atc_space_near *w = near_slot(m, s, others, n, t);
        if (w)
            return space_sum(m, s->near + 3 * (size_t)w->off, w->n, x, y, z);
    }
    const atc_space_slot *v = memo_slot(s, others, n, t);
    if (!v)
        return atc_model_space(m, others, n, x, y, z, t, NULL);
    return space_sum(m, s->pos + 3 * (size_t)v->off, v->n, x, y, z);
}

/* ---- what a search asked ------------------------------------------------ */

void atc_space_rec_start(atc_space_rec *r, double t0, double step)
{
    r->t0 = t0;
    r->step = step;
    r->touched = false;
    r->n = 0;
}

void atc_space_rec_free(atc_space_rec *r)
{
    free(r->box);
    *r = (atc_space_rec){ 0 };
}

void atc_space_rec_add(atc_space_rec *r, double x, double y, double z, double t, double s)
{
    if (r->touched)
        return;
    double k = nearbyint((t - r->t0) / r->step);
    /* a point at the start or before it is none of a search's samples */
    if (s != 0 || !(k >= 1 && k <= 1e6)) {
        r->touched = true;
        return;
    }
    size_t i = (size_t)k - 1;
    if (i >= r->n) {
        if (RWY_GROW(r->box, i + 1, r->cap) != 0) {
            r->touched = true;
            return;
        }
        for (; r->n <= i; r->n++)
            r->box[r->n] = (atc_space_box){ { INFINITY, INFINITY, INFINITY },
                                            { -INFINITY, -INFINITY, -INFINITY } };
    }
    atc_space_box *b = &r->box[i];
    const double v[3] = { x, y, z };
    for (int d = 0; d < 3; d++) {
        b->lo[d] = fmin(b->lo[d], v[d]);
        b->hi[d] = fmax(b->hi[d], v[d]);
    }
}

bool atc_space_box_clear(const atc_model *m, const atc_space_box *b, double x, double y,
                         double z)
{
    /* beyond L along x or y the memo skips the other (and hypot is no
     * less than a leg); beyond L_z in height both do */
    const double margin = 1e-6;
    double rx = m->l_xy + margin, rz = m->l_z + margin;
    return !(b->lo[0] <= b->hi[0]) || x <= b->lo[0] - rx || x >= b->hi[0] + rx ||
           y <= b->lo[1] - rx || y >= b->hi[1] + rx || z <= b->lo[2] - rz || z >= b->hi[2] + rz;
}

double atc_model_cost(void *ctx, double x, double y, double z, double psi, double t)
{
    const atc_cost_ctx *c = ctx;
    double r = c->route ? atc_route_index_at(c->route, x, y, z, psi)
                        : atc_model_route(c->m, x, y, z, psi);
    return r + atc_model_space_at(ctx, x, y, z, t);
}

double atc_model_space_at(void *ctx, double x, double y, double z, double t)
{
    const atc_cost_ctx *c = ctx;
    double s = c->space ? atc_model_space_memo(c->m, c->space, c->others, c->n_others, x, y, z, t)
                        : atc_model_space(c->m, c->others, c->n_others, x, y, z, t, NULL);
    if (c->rec)
        atc_space_rec_add(c->rec, x, y, z, t, s);
    return s;
}

bool atc_model_route_at(void *ctx, atc_cell c, double r[ATC_NPRIM][ATC_COST_SAMPLES])
{
    const atc_cost_ctx *x = ctx;
    if (!x->route_memo)
        return false;
    atc_route_memo_fill(x->route_memo, c, r);
    return true;
}

void atc_model_focus(void *ctx, double x, double y, double z, double rxy, double rz)
{
    const atc_cost_ctx *c = ctx;
    if (c->space)
        atc_space_memo_focus(c->space, x, y, z, rxy, rz);
}

double atc_model_guide(void *ctx, double x, double y)
{
    const atc_cost_ctx *c = ctx;
    return c->field ? atc_field_at(c->field, x, y) : NAN;
}

uint64_t atc_model_digest(const atc_model *m)
{
    /* a sum of the cells' hashes: the same whatever the hash's order */
    uint64_t h = 0;
    for (size_t i = 0; i < m->cap; i++)
        if (m->key[i])
            h += rwy_splitmix64(rwy_splitmix64(m->key[i]) ^ bits_of(m->w[i]));
    const double p[4] = { m->unseen, m->l_xy, m->l_z, m->u };
    for (int k = 0; k < 4; k++)
        h = rwy_splitmix64(h ^ bits_of(p[k]));
    return rwy_splitmix64(h ^ m->n);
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
