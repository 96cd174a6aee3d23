/* fleet.c: groups by overlapping windows; one flight's plan as a track. */
#include "fleet.h"

#include "field.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct start_of {
    double t;
    const char *id;
    size_t i;
} start_of;

static int by_start(const void *a, const void *b)
{
    const start_of *x = a, *y = b;
    if (x->t != y->t)
        return x->t < y->t ? -1 : 1;
    return strcmp(x->id, y->id);
}

int atc_fleet_groups(const atc_tracks *t, size_t *order, size_t *group, size_t *ngroups)
{
    start_of *s = malloc((t->n ? t->n : 1) * sizeof *s);
    if (!s)
        return RWY_ENOMEM;
    for (size_t i = 0; i < t->n; i++)
        s[i] = (start_of){ t->v[i].n ? t->v[i].p[0].t : 0, t->v[i].id, i };
    if (t->n > 1)
        qsort(s, t->n, sizeof *s, by_start);
    double end = -INFINITY;
    size_t g = 0;
    for (size_t i = 0; i < t->n; i++) {
        order[i] = s[i].i;
        const atc_track *tr = &t->v[order[i]];
        if (i > 0 && (tr->n == 0 || tr->p[0].t > end))
            g++;
        group[i] = g;
        if (tr->n && tr->p[tr->n - 1].t > end)
            end = tr->p[tr->n - 1].t;
    }
    free(s);
    *ngroups = t->n ? g + 1 : 0;
    return 0;
}

/* The heading of the chord over the first (or last) ATC_CHORD_KM of a
 * track, or of the whole track when shorter. */
static double chord_heading(const atc_track *t, bool first)
{
    size_t end = first ? 0 : t->n - 1, i = end;
    double len = 0;
    while (len < ATC_CHORD_KM && (first ? i + 1 < t->n : i > 0)) {
        size_t j = first ? i + 1 : i - 1;
        len += hypot(t->p[j].x - t->p[i].x, t->p[j].y - t->p[i].y);
        i = j;
    }
    const atc_point *a = &t->p[first ? end : i], *b = &t->p[first ? i : end];
    if (a == b)
        return t->p[end].psi;
    double psi = atan2(b->y - a->y, b->x - a->x);
    return psi < 0 ? psi + 2 * M_PI : psi;
}

int atc_fleet_plan(const atc_lattice *L, const atc_model *m, const atc_point *a,
                   const atc_point *b, const atc_track *const *others, size_t n,
                   const atc_plan_opts *o, double dt, atc_track *out, atc_plan *info)
{
    atc_field field;
    int rc = atc_field_build(&field, m, a, b, o, ATC_FIELD_MARGIN);
    if (rc != RWY_OK) {
        if (info)
            *info = (atc_plan){ 0 };
        return rc;
    }
    atc_cost_ctx ctx = { .m = m, .others = others, .n_others = n, .field = &field };
    atc_cost cost = { .j = atc_model_cost, .guide = atc_model_guide, .ctx = &ctx };
    atc_plan p;
    rc = atc_plan_find(L, a, b, o, &cost, &p);
    atc_field_free(&field);
    atc_stream stream = out->stream;
    char id[sizeof out->id];
    memcpy(id, out->id, sizeof id);
    if (rc == RWY_OK)
        rc = atc_plan_track(L, &p, dt, id, out);
    out->stream = stream;
    if (info) {
        *info = p;
        info->cell = NULL;
        info->prim = NULL;
    }
    atc_plan_free(&p);
    return rc;
}

int atc_fleet_fly(const atc_lattice *L, const atc_model *m, const atc_track *track,
                  const atc_track *const *others, size_t n, const atc_plan_opts *o,
                  double dt, atc_track *out, atc_plan *info)
{
    *out = (atc_track){ .stream = track->stream };
    snprintf(out->id, sizeof out->id, "%s", track->id);
    if (track->n == 0) {
        if (info)
            *info = (atc_plan){ 0 };
        return RWY_EFAIL;
    }
    atc_point a, b;
    atc_fleet_ends(track, &a, &b);
    return atc_fleet_plan(L, m, &a, &b, others, n, o, dt, out, info);
}

void atc_fleet_ends(const atc_track *track, atc_point *a, atc_point *b)
{
    /* headings from the first and last kilometre: a single point's
     * heading carries the track's noise */
    *a = track->p[0];
    *b = track->p[track->n - 1];
    a->psi = chord_heading(track, true);
    b->psi = chord_heading(track, false);
}
