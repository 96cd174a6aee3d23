/* eval.c: per-flight measures and their group means. */
#include "eval.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dubins.h"
#include "fleet.h"
#include "lattice.h"

void atc_eval_default(atc_eval_opts *o)
{
    *o = (atc_eval_opts){ .dt = 1, .final_km = 3, .immediate_km = 1 };
    atc_plan_default(&o->plan);
    o->plan.time_budget_s = 0;
    o->plan.max_expansions = 50000;
    o->sep = 64;
}

atc_stream atc_eval_stream(const atc_track *t)
{
    if (t->stream != ATC_UNKNOWN)
        return t->stream;
    double turned = 0;
    for (size_t i = 1; i < t->n; i++)
        turned += atc_angle_diff(t->p[i].psi, t->p[i - 1].psi);
    return fabs(turned) > 0.75 * M_PI ? ATC_DW : ATC_SI;
}

/* The heading of the chord over the last km (or the whole track). */
static double end_heading(const atc_track *t)
{
    size_t i = t->n - 1;
    double len = 0;
    while (i > 0 && len < 1) {
        len += hypot(t->p[i].x - t->p[i - 1].x, t->p[i].y - t->p[i - 1].y);
        i--;
    }
    return atan2(t->p[t->n - 1].y - t->p[i].y, t->p[t->n - 1].x - t->p[i].x);
}

static double start_heading(const atc_track *t)
{
    size_t i = 0;
    double len = 0;
    while (i + 1 < t->n && len < 1) {
        len += hypot(t->p[i + 1].x - t->p[i].x, t->p[i + 1].y - t->p[i].y);
        i++;
    }
    return atan2(t->p[i].y - t->p[0].y, t->p[i].x - t->p[0].x);
}

const atc_track *atc_eval_medoid(const atc_tracks *t, atc_stream s)
{
    const atc_track *best = NULL;
    double best_sum = INFINITY;
    for (size_t i = 0; i < t->n; i++) {
        const atc_track *a = &t->v[i];
        if (a->n < 2 || atc_eval_stream(a) != s)
            continue;
        double sum = 0;
        for (size_t j = 0; j < t->n && sum <= best_sum; j++)
            if (j != i && t->v[j].n >= 2 && atc_eval_stream(&t->v[j]) == s)
                sum += atc_track_gap(a, &t->v[j]);
        if (sum < best_sum || (sum == best_sum && best && a->p[0].t < best->p[0].t)) {
            best = a;
            best_sum = sum;
        }
    }
    return best;
}

double atc_eval_shortest(const atc_track *t, double final_km)
{
    if (t->n < 2)
        return 0;
    double psi1 = end_heading(t);
    const atc_point *a = &t->p[0], *b = &t->p[t->n - 1];
    double q0[3] = { a->x, a->y, start_heading(t) };
    double q1[3] = { b->x - final_km * cos(psi1), b->y - final_km * sin(psi1), psi1 };
    return atc_dubins_length(q0, q1, ATC_TURN_RADIUS) + final_km;
}

void atc_eval_free(atc_eval *e)
{
    free(e->flight);
    free(e->group);
    atc_tracks_free(&e->plans);
    *e = (atc_eval){ 0 };
}

static void measure(const atc_track *t, const atc_eval_opts *o, atc_stream s, double *landing,
                    double *length, double *holding)
{
    *landing = t->p[t->n - 1].t;
    /* a hold in a stack flies its time at the planner's speed */
    *length = atc_track_length(t) + (t->held[1] - t->held[0]) * ATC_SPEED;
    /* a turn a little tighter than 4 km, or a heading read off the noise,
     * can make a flight look shorter than the shortest: that is 0 */
    *holding = s == ATC_DW ? fmax(0, *length - atc_eval_shortest(t, o->final_km)) : NAN;
}

static int by_time(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The least interval between the landings of flights [a, b) (demo or
 * plan), and how many neighbours are under sep; t has room for b - a. */
static void intervals(const atc_eval *e, size_t a, size_t b, int k, double sep, double *t,
                      double *closest, size_t *close)
{
    size_t n = 0;
    for (size_t i = a; i < b; i++)
        if (k == 0 || e->flight[i].planned)
            t[n++] = e->flight[i].landing[k];
    qsort(t, n, sizeof *t, by_time);
    *closest = NAN;
    *close = 0;
    for (size_t i = 1; i < n; i++) {
        double d = t[i] - t[i - 1];
        *closest = i == 1 ? d : fmin(*closest, d);
        *close += t[i] < t[i - 1] + sep;   /* as the sequencer rounds it */
    }
}

static void group_means(atc_eval *e, const atc_eval_opts *o, size_t g, size_t a, size_t b,
                        double *scratch, atc_eval_group *r)
{
    *r = (atc_eval_group){ .group = g, .flights = b - a };
    double entry = INFINITY, last[2] = { -INFINITY, -INFINITY };
    size_t imm[2] = { 0, 0 }, dwp = 0;
    for (size_t i = a; i < b; i++) {
        const atc_eval_flight *f = &e->flight[i];
        entry = fmin(entry, f->entry);
        last[0] = fmax(last[0], f->landing[0]);
        if (f->stream == ATC_DW) {
            r->downwind++;
            r->holding[0] += f->holding[0];
            imm[0] += f->holding[0] < o->immediate_km;
        }
        if (!f->planned)
            continue;
        r->planned++;
        r->gap += f->gap;
        last[1] = fmax(last[1], f->landing[1]);
        if (f->stream == ATC_DW) {
            dwp++;
            r->holding[1] += f->holding[1];
            imm[1] += f->holding[1] < o->immediate_km;
        }
    }
    r->gap = r->planned ? r->gap / (double)r->planned : NAN;
    r->holding[0] = r->downwind ? r->holding[0] / (double)r->downwind : NAN;
    r->immediate[0] = r->downwind ? (double)imm[0] / (double)r->downwind : NAN;
    r->holding[1] = dwp ? r->holding[1] / (double)dwp : NAN;
    r->immediate[1] = dwp ? (double)imm[1] / (double)dwp : NAN;
    r->window[0] = last[0] - entry;
    r->window[1] = r->planned == r->flights ? last[1] - entry : NAN;
    for (int k = 0; k < 2; k++) {
        r->throughput[k] = r->window[k] > 0 ? 3600.0 * (double)r->flights / r->window[k] : NAN;
        intervals(e, a, b, k, o->sep, scratch, &r->closest[k], &r->close[k]);
    }
}

int atc_eval_run(const atc_model *m, const atc_tracks *demos, const atc_eval_opts *o,
                 atc_eval *out, char *err, size_t errlen)
{
    *out = (atc_eval){ 0 };
    size_t n = demos->n;
    atc_lattice *L = malloc(sizeof *L);
    atc_tracks ex = { calloc(n ? n : 1, sizeof(atc_track)), 0 };
    size_t *order = malloc((n ? n : 1) * sizeof *order), *group = malloc((n ? n : 1) * sizeof *group);
    const atc_track **prev = malloc((n ? n : 1) * sizeof *prev);
    double *scratch = malloc((n ? n : 1) * sizeof *scratch);
    out->flight = calloc(n ? n : 1, sizeof *out->flight);
    out->plans.v = calloc(n ? n : 1, sizeof(atc_track));
    /* the model is fixed here, so the caches may hold copies of it */
    atc_fleet_cache cache;
    int rc = atc_fleet_cache_init(&cache, m, o->no_cache ? 0 : ATC_CACHE_ALL);
    if (rc != 0 || !L || !ex.v || !order || !group || !prev || !scratch || !out->flight ||
        !out->plans.v) {
        rc = RWY_ENOMEM;
        goto oom;
    }
    atc_lattice_init(L);
    for (size_t i = 0; i < n; i++) {
        if ((rc = atc_track_densify(&demos->v[i], o->dt, &ex.v[i])) != 0)
            goto oom;
        ex.n++;
    }
    if ((rc = atc_fleet_groups(&ex, order, group, &out->ngroups)) != 0)
        goto oom;
    rc = RWY_ENOMEM;
    out->group = calloc(out->ngroups + 1, sizeof *out->group);
    if (!out->group)
        goto oom;
    size_t first = 0;
    for (size_t k = 0; k < n; k++) {
        if (k > 0 && group[k] != group[k - 1])
            first = k;
        const atc_track *d = &ex.v[order[k]];
        atc_eval_flight *f = &out->flight[k];
        snprintf(f->id, sizeof f->id, "%s", d->id);
        f->stream = atc_eval_stream(&demos->v[order[k]]);
        f->group = group[k];
        f->entry = d->p[0].t;
        measure(d, o, f->stream, &f->landing[0], &f->length[0], &f->holding[0]);
        size_t np = 0;
        for (size_t j = first; j < k; j++)
            prev[np++] = out->plans.v[j].n ? &out->plans.v[j] : &ex.v[order[j]];
        /* and the earlier groups' flights of its runway that holds pushed
         * to land after it starts: their slots are taken as well */
        for (size_t j = 0; o->sep > 0 && j < first; j++) {
            const atc_track *q = out->plans.v[j].n ? &out->plans.v[j] : &ex.v[order[j]];
            if (q->n && q->runway == d->runway && q->p[q->n - 1].t > d->p[0].t - o->sep)
                prev[np++] = q;
        }
        atc_plan info;
        int r = atc_fleet_fly(&cache, L, m, d, prev, np, &o->plan, o->sep, o->dt,
                              &out->plans.v[k], &info);
        out->plans.n++;
        out->plans.v[k].runway = d->runway;
        f->expansions = info.expansions;
        if (r != RWY_OK && r != RWY_EFAIL) {
            rc = rwy_fail(err, errlen, r, "%s: %s", d->id,
                          r == RWY_ENOMEM ? "out of memory" : "the cost failed");
            goto fail;
        }
        f->planned = r == RWY_OK && out->plans.v[k].n > 0;
        f->gap = NAN;
        f->landing[1] = f->length[1] = f->holding[1] = NAN;
        f->held = 0;
        if (f->planned) {
            f->held = out->plans.v[k].held[1] - out->plans.v[k].held[0];
            measure(&out->plans.v[k], o, f->stream, &f->landing[1], &f->length[1],
                    &f->holding[1]);
            f->gap = atc_track_gap(&out->plans.v[k], d);
        }
    }
    out->n = n;
    for (size_t g = 0, a = 0; g < out->ngroups; g++) {
        size_t b = a;
        while (b < n && group[b] == g)
            b++;
        group_means(out, o, g, a, b, scratch, &out->group[g]);
        a = b;
    }
    atc_eval_group *all = &out->group[out->ngroups];
    group_means(out, o, out->ngroups, 0, n, scratch, all);
    /* over all flights: the groups' windows, not the idle time between */
    for (int k = 0; k < 2; k++) {
        all->window[k] = 0;
        for (size_t g = 0; g < out->ngroups; g++)
            all->window[k] += out->group[g].window[k];
        all->throughput[k] = all->window[k] > 0 ? 3600.0 * (double)n / all->window[k] : NAN;
    }
    rc = 0;
    goto done;
oom:
    snprintf(err, errlen, "out of memory");
fail:
    atc_eval_free(out);
done:
    atc_fleet_cache_free(&cache);
    free(L);
    atc_tracks_free(&ex);
    free(order);
    free(group);
    free(prev);
    free(scratch);
    return rc;
}
