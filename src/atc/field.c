/* field.c: per-column minima of the route map, then Dijkstra. */
#include "field.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../grow.h"

void atc_field_free(atc_field *f)
{
    free(f->h);
    *f = (atc_field){ 0 };
}

double atc_field_at(const atc_field *f, double x, double y)
{
    long i = lround((x - f->x0) / ATC_GRID_XY), j = lround((y - f->y0) / ATC_GRID_XY);
    if (!f->h || i < 0 || j < 0 || (size_t)i >= f->nx || (size_t)j >= f->ny)
        return NAN;
    return f->h[(size_t)j * f->nx + (size_t)i];
}

typedef struct item {
    float d;
    uint32_t cell;
} item;

typedef struct pq {
    item *v;
    size_t n, cap;
} pq;

static int pq_push(pq *q, item it)
{
    if (RWY_GROW(q->v, q->n + 1, q->cap) != 0)
        return RWY_ENOMEM;
    size_t i = q->n++;
    while (i > 0 && q->v[(i - 1) / 2].d > it.d) {
        q->v[i] = q->v[(i - 1) / 2];
        i = (i - 1) / 2;
    }
    q->v[i] = it;
    return 0;
}

static item pq_pop(pq *q)
{
    item top = q->v[0], last = q->v[--q->n];
    size_t i = 0;
    for (;;) {
        size_t c = 2 * i + 1;
        if (c >= q->n)
            break;
        if (c + 1 < q->n && q->v[c + 1].d < q->v[c].d)
            c++;
        if (q->v[c].d >= last.d)
            break;
        q->v[i] = q->v[c];
        i = c;
    }
    if (q->n > 0)
        q->v[i] = last;
    return top;
}

/* The grid over start and goal widened by margin_km, and the goal box. */
static void field_box(atc_field *f, const atc_point *start, const atc_point *goal,
                      const atc_plan_opts *o, double margin_km)
{
    double r = ATC_GRID_XY;
    double xlo = fmin(start->x, goal->x) - margin_km, xhi = fmax(start->x, goal->x) + margin_km;
    double ylo = fmin(start->y, goal->y) - margin_km, yhi = fmax(start->y, goal->y) + margin_km;
    f->x0 = round(xlo / r) * r;
    f->y0 = round(ylo / r) * r;
    f->nx = (size_t)ceil((xhi - f->x0) / r) + 1;
    f->ny = (size_t)ceil((yhi - f->y0) / r) + 1;
    f->gx = goal->x;
    f->gy = goal->y;
    f->tol_x = o->tol_x;
    f->tol_y = o->tol_y;
}

static bool same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

bool atc_field_fits(const atc_field *f, const atc_point *start, const atc_point *goal,
                    const atc_plan_opts *o, double margin_km)
{
    atc_field b = { 0 };
    field_box(&b, start, goal, o, margin_km);
    return f->h && same_bits(b.x0, f->x0) && same_bits(b.y0, f->y0) && b.nx == f->nx &&
           b.ny == f->ny && same_bits(b.gx, f->gx) && same_bits(b.gy, f->gy) &&
           same_bits(b.tol_x, f->tol_x) && same_bits(b.tol_y, f->tol_y);
}

int atc_field_build(atc_field *f, const atc_model *m, const atc_point *start,
                    const atc_point *goal, const atc_plan_opts *o, double margin_km)
{
    *f = (atc_field){ 0 };
    double r = ATC_GRID_XY;
    field_box(f, start, goal, o, margin_km);
    size_t n = f->nx * f->ny;
    float *w = malloc(n * sizeof *w);
    f->h = malloc(n * sizeof *f->h);
    pq q = { 0 };
    if (!w || !f->h)
        goto oom;
    for (size_t i = 0; i < n; i++) {
        w[i] = (float)(1 + m->unseen);
        f->h[i] = INFINITY;
    }
    /* the least weight of each column the map holds */
    for (size_t s = 0; s < m->cap; s++) {
        if (!m->key[s])
            continue;
        uint64_t c = m->key[s] - 1;
        double x = ((double)(c & 0xffff) - 32768) * r, y = ((double)(c >> 16 & 0xffff) - 32768) * r;
        long i = lround((x - f->x0) / r), j = lround((y - f->y0) / r);
        if (i < 0 || j < 0 || (size_t)i >= f->nx || (size_t)j >= f->ny)
            continue;
        float v = (float)(1 + m->w[s]);
        if (v < w[(size_t)j * f->nx + (size_t)i])
            w[(size_t)j * f->nx + (size_t)i] = v;
    }
    for (size_t j = 0; j < f->ny; j++)
        for (size_t i = 0; i < f->nx; i++) {
            double x = f->x0 + (double)i * r, y = f->y0 + (double)j * r;
            if (fabs(x - goal->x) <= o->tol_x + r / 2 && fabs(y - goal->y) <= o->tol_y + r / 2) {
                f->h[j * f->nx + i] = 0;
                if (pq_push(&q, (item){ 0, (uint32_t)(j * f->nx + i) }) != 0)
                    goto oom;
            }
        }
    static const int di[8] = { 1, -1, 0, 0, 1, 1, -1, -1 }, dj[8] = { 0, 0, 1, -1, 1, -1, 1, -1 };
    while (q.n > 0) {
        item it = pq_pop(&q);
        if (it.d > f->h[it.cell])
            continue;
        size_t i = it.cell % f->nx, j = it.cell / f->nx;
        for (int k = 0; k < 8; k++) {
            long a = (long)i + di[k], b = (long)j + dj[k];
            if (a < 0 || b < 0 || (size_t)a >= f->nx || (size_t)b >= f->ny)
                continue;
            size_t nb = (size_t)b * f->nx + (size_t)a;
            float d = it.d + (float)(r * (k < 4 ? 1 : M_SQRT2)) * (w[it.cell] + w[nb]) / 2;
            if (d < f->h[nb]) {
                f->h[nb] = d;
                if (pq_push(&q, (item){ d, (uint32_t)nb }) != 0)
                    goto oom;
            }
        }
    }
    free(w);
    free(q.v);
    return 0;
oom:
    free(w);
    free(q.v);
    atc_field_free(f);
    return RWY_ENOMEM;
}
