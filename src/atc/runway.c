/* runway.c: the runway frame; arrivals assigned, cut at their threshold
 * crossing and labelled by stream. */
#include "runway.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG (M_PI / 180)

/* counter-clockwise turn taking the course onto -y */
static double turn_of(const atc_runway *r)
{
    return (r->course - 180) * DEG;
}

atc_enu atc_runway_to_frame(const atc_runway *r, atc_geodetic g)
{
    atc_enu e = atc_to_enu(r->thr, g);
    double f = turn_of(r), c = cos(f), s = sin(f);
    return (atc_enu){ e.e * c - e.n * s, e.e * s + e.n * c, e.u };
}

atc_geodetic atc_runway_from_frame(const atc_runway *r, atc_enu p)
{
    double f = turn_of(r), c = cos(f), s = sin(f);
    return atc_from_enu(r->thr, (atc_enu){ p.e * c + p.n * s, -p.e * s + p.n * c, p.u });
}

/* The track's points (in rw0's ENU) in runway r's frame, into q: turned
 * only, on rw0's own threshold (so KSEA's identity frame keeps every bit:
 * the learned cost is sensitive to micrometres), else through geodetic
 * coordinates. */
static void to_frame(const atc_track *t, const atc_runway *rw0, const atc_runway *r, atc_point *q)
{
    bool same = rw0->thr.lat == r->thr.lat && rw0->thr.lon == r->thr.lon &&
                rw0->thr.h == r->thr.h;
    double f = turn_of(r), c = cos(f), s = sin(f);
    for (size_t i = 0; i < t->n; i++) {
        const atc_point *p = &t->p[i];
        atc_enu e = { p->x, p->y, p->z };
        if (!same)
            e = atc_to_enu(r->thr, atc_from_enu(rw0->thr, e));
        q[i] = (atc_point){ p->t, e.e * c - e.n * s, e.e * s + e.n * c, e.u, 0 };
    }
}

/* A threshold crossing: segment i to i+1 from y > 0 to y <= 0. */
typedef struct crossing {
    size_t i;
    double u, x, z, t;
    bool aligned;
} crossing;

static bool crossing_at(const atc_point *q, size_t i, crossing *c)
{
    const atc_point *a = &q[i], *b = &q[i + 1];
    if (!(a->y > 0 && b->y <= 0))
        return false;
    double u = a->y / (a->y - b->y);
    /* off the course: the direction of travel against -y */
    double off = atan2(b->x - a->x, -(b->y - a->y));
    *c = (crossing){ i, u, a->x + u * (b->x - a->x), a->z + u * (b->z - a->z),
                     a->t + u * (b->t - a->t), fabs(off) < ATC_ALIGN_DEG * DEG };
    return true;
}

typedef enum verdict { LANDED, GO_AROUND, NOT_ARRIVAL } verdict;

/* Where a track (in a runway's frame) lands: its first landing crossing,
 * or its last point when it ends low on final short of the threshold. */
static verdict landing_of(const atc_point *q, size_t n, crossing *land)
{
    bool low_pass = false;
    for (size_t i = 0; i + 1 < n; i++) {
        crossing c;
        if (!crossing_at(q, i, &c) || !c.aligned || fabs(c.x) > ATC_LAND_X_KM)
            continue;
        /* landed unless it climbs away within two minutes: a go-around
         * can cross as low as a landing (5 s points, a late decision);
         * three points up, since a real track's last point can be a
         * spike (Heathrow's BAW18 ends 0.53 km up after its roll-out) */
        int up = 0;
        for (size_t j = i + 1; j < n && q[j].t - c.t < 120 && up < 3; j++)
            up += q[j].z > c.z + ATC_CLIMB_KM;
        if (c.z < ATC_LAND_Z_KM && up < 3) {
            *land = c;
            return low_pass ? GO_AROUND : LANDED;
        }
        low_pass |= c.z < 0.6;
    }
    if (n >= 2) {
        const atc_point *a = &q[n - 2], *b = &q[n - 1];
        double off = atan2(b->x - a->x, -(b->y - a->y));
        if (fabs(b->x) < ATC_LAND_X_KM && b->y > 0 && b->y < 3 && b->z < ATC_LAND_Z_KM &&
            fabs(off) < ATC_ALIGN_DEG * DEG) {
            *land = (crossing){ n - 2, 1, b->x, b->z, b->t, true };
            return low_pass ? GO_AROUND : LANDED;
        }
    }
    return low_pass ? GO_AROUND : NOT_ARRIVAL;
}

/* A downwind leg: within ATC_CLASS_KM, 3 km or more flown within 45
 * degrees of +y (the reciprocal of the course) before the landing. */
static bool flew_downwind(const atc_point *q, size_t end)
{
    double leg = 0;
    for (size_t i = 0; i + 1 <= end; i++) {
        const atc_point *a = &q[i], *b = &q[i + 1];
        if (hypot(a->x, a->y) > ATC_CLASS_KM)
            continue;
        double dx = b->x - a->x, dy = b->y - a->y, d = hypot(dx, dy);
        if (d > 0 && dy > d * cos(45 * DEG))
            leg += d;
    }
    return leg >= 3;
}

/* The course the tracks fly their last 4 km before coming within 2 km of
 * the threshold below 300 m, as a circular mean; NAN when none does. */
static double infer_course(const atc_tracks *t, const atc_runway *rw0, const atc_runway *r)
{
    double se = 0, sn = 0;
    size_t used = 0;
    for (size_t k = 0; k < t->n; k++) {
        const atc_track *tr = &t->v[k];
        size_t best = tr->n;
        double bd = 2;
        for (size_t i = 0; i < tr->n; i++) {
            atc_enu e = atc_to_enu(r->thr, atc_from_enu(rw0->thr, (atc_enu){ tr->p[i].x, tr->p[i].y,
                                                                            tr->p[i].z }));
            double d = hypot(e.e, e.n);
            if (e.u < 0.3 && d < bd) {
                bd = d;
                best = i;
            }
        }
        if (best == tr->n || best == 0)
            continue;
        size_t j = best;
        double len = 0;
        while (j > 0 && len < 4) {
            len += hypot(tr->p[j].x - tr->p[j - 1].x, tr->p[j].y - tr->p[j - 1].y);
            j--;
        }
        double de = tr->p[best].x - tr->p[j].x, dn = tr->p[best].y - tr->p[j].y, d = hypot(de, dn);
        if (d < 1)
            continue;
        se += de / d;
        sn += dn / d;
        used++;
    }
    if (used == 0)
        return NAN;
    double c = atan2(se, sn) / DEG;
    return c < 0 ? c + 360 : c;
}

/* The last run of points within radius and below ceiling, at most last_s
 * long: where it starts. */
static size_t cut_start(const atc_point *q, size_t n, double radius, double ceiling, double last_s)
{
    size_t start = n;
    while (start > 0 && hypot(q[start - 1].x, q[start - 1].y) <= radius && q[start - 1].z <= ceiling)
        start--;
    while (start < n && q[n - 1].t - q[start].t > last_s)
        start++;
    return start;
}

/* How far out a track (in its frame, ending at the threshold) joined its
 * final: the along-course distance of the first point of its last run
 * within ATC_FINAL_X_KM of the centre line and ATC_FINAL_DEG of the
 * course. */
static double join_distance(const atc_point *q, size_t n)
{
    size_t i = n - 1;
    while (i > 0) {
        const atc_point *a = &q[i - 1], *b = &q[i];
        double off = atan2(b->x - a->x, -(b->y - a->y));
        if (fabs(a->x) > ATC_FINAL_X_KM || fabs(off) > ATC_FINAL_DEG * DEG)
            break;
        i--;
    }
    return q[i].y;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void atc_prep_default(atc_prep_opts *o)
{
    *o = (atc_prep_opts){ .radius = NAN, .ceiling = 3, .last_s = 1500,
                          .landed = { -INFINITY, INFINITY } };
}

int atc_tracks_prepare(atc_tracks *t, const atc_runway *rw_in, size_t nrw,
                       const atc_prep_opts *o, atc_prep_report *rep, char *err, size_t errlen)
{
    *rep = (atc_prep_report){ .tracks = t->n, .radius = o->radius, .join_km = NAN };
    atc_runway rw[ATC_MAX_RUNWAYS];
    if (nrw == 0 || nrw > ATC_MAX_RUNWAYS)
        return rwy_fail(err, errlen, RWY_EINVAL, "from 1 to %d runways", ATC_MAX_RUNWAYS);
    for (size_t k = 0; k < nrw; k++) {
        rw[k] = rw_in[k];
        if (isnan(rw[k].course)) {
            rw[k].course = infer_course(t, &rw_in[0], &rw[k]);
            rep->inferred[k] = true;
            if (isnan(rw[k].course))
                return rwy_fail(err, errlen, RWY_EINPUT,
                                "no track comes within 2 km of the threshold at %.4f,%.4f below "
                                "300 m, so its course cannot be inferred: give --runway "
                                "LAT,LON,ELEV,COURSE",
                                rw[k].thr.lat, rw[k].thr.lon);
        }
        rep->course[k] = rw[k].course;
    }
    size_t cap = 0;
    for (size_t i = 0; i < t->n; i++)
        cap = t->v[i].n > cap ? t->v[i].n : cap;
    atc_point *q[2] = { malloc((cap + 1) * sizeof(atc_point)),
                        malloc((cap + 1) * sizeof(atc_point)) };
    double *join = malloc((t->n ? t->n : 1) * sizeof *join);
    if (!q[0] || !q[1] || !join) {
        free(q[0]);
        free(q[1]);
        free(join);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    /* each arrival into its runway's frame, ended at its threshold */
    size_t kept = 0;
    for (size_t i = 0; i < t->n; i++) {
        atc_track *tr = &t->v[i];
        /* the runway whose centre line it lands nearest; q[0] holds the
         * best so far */
        int best = -1;
        bool go_around = false;
        crossing land = { 0 }, c;
        for (size_t k = 0; k < nrw; k++) {
            atc_point *into = best < 0 ? q[0] : q[1];
            to_frame(tr, &rw_in[0], &rw[k], into);
            verdict v = landing_of(into, tr->n, &c);
            go_around |= v == GO_AROUND;
            if (v == LANDED && (best < 0 || fabs(c.x) < fabs(land.x))) {
                land = c;
                if (best >= 0) {
                    atc_point *s = q[0];
                    q[0] = q[1];
                    q[1] = s;
                }
                best = (int)k;
            }
        }
        if (best < 0 || go_around) {
            if (go_around)
                rep->go_around++;
            else
                rep->not_arrival++;
            free(tr->p);
            continue;
        }
        if (!(land.t >= o->landed[0] && land.t < o->landed[1])) {
            rep->outside++;
            free(tr->p);
            continue;
        }
        /* ends on the threshold line: the approach, not the roll-out */
        size_t n = land.i + 1;
        const atc_point *a = &q[0][land.i], *b = &q[0][land.i + 1];
        q[0][n++] = (atc_point){ land.t, land.x, a->y + land.u * (b->y - a->y), land.z, 0 };
        if (tr->stream == ATC_UNKNOWN)
            tr->stream = flew_downwind(q[0], n - 1) ? ATC_DW : ATC_SI;
        memcpy(tr->p, q[0], n * sizeof *tr->p);
        tr->n = n;
        tr->runway = (unsigned)best;
        join[kept] = join_distance(tr->p, n);
        t->v[kept++] = *tr;
    }
    t->n = kept;
    /* the terminal area: given, or reaching ATC_CUT_BEYOND_KM past where
     * the median arrival joins its final */
    if (isnan(rep->radius) && kept > 0) {
        qsort(join, kept, sizeof *join, by_value);
        double med = kept % 2 ? join[kept / 2] : (join[kept / 2 - 1] + join[kept / 2]) / 2;
        rep->radius = fmax(ATC_CUT_MIN_KM, med + ATC_CUT_BEYOND_KM);
        rep->join_km = med;
    }
    kept = 0;
    for (size_t i = 0; i < t->n; i++) {
        atc_track *tr = &t->v[i];
        size_t start = cut_start(tr->p, tr->n, rep->radius, o->ceiling, o->last_s);
        if (tr->n - start < 3) {
            rep->too_short++;
            free(tr->p);
            continue;
        }
        memmove(tr->p, tr->p + start, (tr->n - start) * sizeof *tr->p);
        tr->n -= start;
        atc_track_headings(tr);
        rep->landed[tr->runway]++;
        rep->downwind += tr->stream == ATC_DW;
        t->v[kept++] = *tr;
    }
    t->n = kept;
    free(q[0]);
    free(q[1]);
    free(join);
    return 0;
}

double atc_runway_infer_course(const atc_tracks *t, const atc_runway *r)
{
    return infer_course(t, r, r);
}

void atc_tracks_turn(atc_tracks *t, const atc_runway *r)
{
    double f = turn_of(r), c = cos(f), s = sin(f);
    for (size_t i = 0; i < t->n; i++) {
        atc_track *tr = &t->v[i];
        for (size_t k = 0; k < tr->n; k++) {
            atc_point *p = &tr->p[k];
            double x = p->x * c - p->y * s, y = p->x * s + p->y * c;
            p->x = x;
            p->y = y;
        }
        atc_track_headings(tr);
    }
}

int atc_tracks_write_runways(FILE *f, const atc_tracks *t, const atc_runway *rw, size_t nrw)
{
    fputs("id,time,lat,lon,alt\n", f);
    for (size_t i = 0; i < t->n; i++) {
        const atc_runway *r = &rw[t->v[i].runway < nrw ? t->v[i].runway : 0];
        for (size_t k = 0; k < t->v[i].n; k++) {
            const atc_point *p = &t->v[i].p[k];
            atc_geodetic g = atc_runway_from_frame(r, (atc_enu){ p->x, p->y, p->z });
            fprintf(f, "%s,%.1f,%.7f,%.7f,%.1f\n", t->v[i].id, p->t, g.lat, g.lon, g.h);
        }
    }
    return ferror(f) ? RWY_EIO : 0;
}
