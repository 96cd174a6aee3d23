/* track.c: reading, cutting and resampling tracks. */
#include "track.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_spline.h>

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "../csv.h"
#include "../grow.h"
#include "../params.h"

typedef struct row {
    const char *id;    /* shared by a run of rows of one aircraft */
    double t;
    atc_geodetic g;
    bool ground;       /* OpenSky's onground */
} row;

static void report_skip(atc_read_report *rep, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void report_skip(atc_read_report *rep, const char *fmt, ...)
{
    if (rep->skipped < 5) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(rep->first[rep->skipped], sizeof rep->first[0], fmt, ap);
        va_end(ap);
    }
    rep->skipped++;
}

static int cmp_row(const void *a, const void *b)
{
    const row *x = a, *y = b;
    int c = strcmp(x->id, y->id);
    return c ? c : (x->t > y->t) - (x->t < y->t);
}

void atc_tracks_free(atc_tracks *t)
{
    for (size_t i = 0; i < t->n; i++)
        free(t->v[i].p);
    free(t->v);
    *t = (atc_tracks){ 0 };
}

static atc_stream stream_of(const char *id)
{
    return strncmp(id, "SI", 2) == 0 ? ATC_SI : strncmp(id, "DW", 2) == 0 ? ATC_DW
                                                                          : ATC_UNKNOWN;
}

void atc_track_headings(atc_track *t)
{
    for (size_t i = 0; i < t->n; i++) {
        size_t a = i > 0 ? i - 1 : 0, b = i + 1 < t->n ? i + 1 : i;
        if (a == b)
            continue;
        t->p[i].psi = atan2(t->p[b].y - t->p[a].y, t->p[b].x - t->p[a].x);
    }
}

/* Groups sorted rows into tracks. */
static int group(row *rows, size_t n, atc_geodetic airport, atc_tracks *out)
{
    if (n > 1)
        qsort(rows, n, sizeof *rows, cmp_row);
    size_t ntracks = 0;
    for (size_t i = 0; i < n; i++)
        ntracks += i == 0 || strcmp(rows[i].id, rows[i - 1].id) != 0;
    out->v = calloc(ntracks ? ntracks : 1, sizeof *out->v);
    if (!out->v)
        return RWY_ENOMEM;
    for (size_t i = 0; i < n;) {
        size_t j = i;
        while (j < n && strcmp(rows[j].id, rows[i].id) == 0)
            j++;
        atc_track *tr = &out->v[out->n++];
        snprintf(tr->id, sizeof tr->id, "%s", rows[i].id);
        tr->stream = stream_of(tr->id);
        tr->p = malloc((j - i) * sizeof *tr->p);
        if (!tr->p)
            return RWY_ENOMEM;
        for (size_t k = i; k < j; k++) {
            /* a repeated time adds nothing */
            if (tr->n > 0 && rows[k].t == tr->p[tr->n - 1].t)
                continue;
            atc_enu e = atc_to_enu(airport, rows[k].g);
            tr->p[tr->n++] = (atc_point){ rows[k].t, e.e, e.n, e.u, 0 };
        }
        /* on the ground after its last point in the air: landed there,
         * the roll-out and taxi are not the approach */
        size_t air = j;
        while (air > i && rows[air - 1].ground)
            air--;
        if (air > i && air < j) {
            size_t keep = 0;
            for (size_t k = i; k <= air && keep < tr->n; k++)
                keep += k == i || rows[k].t != rows[k - 1].t;
            tr->n = keep;
        }
        atc_track_headings(tr);
        i = j;
    }
    return 0;
}

static int read_csv(rwy_csv *r, const char *path, atc_geodetic airport, bool strict,
                    atc_tracks *out, atc_read_report *rep, char *err, size_t errlen);

int atc_tracks_read(const char *path, atc_geodetic airport, bool strict,
                    atc_tracks *out, atc_read_report *rep, char *err,
                    size_t errlen)
{
    *out = (atc_tracks){ 0 };
    *rep = (atc_read_report){ 0 };
    rwy_csv r;
    int rc = rwy_csv_open(&r, path, err, errlen);
    if (rc != RWY_OK)
        return rc;
    return read_csv(&r, path, airport, strict, out, rep, err, errlen);
}

int atc_tracks_read_stream(FILE *f, const char *name, atc_geodetic airport, bool strict,
                           atc_tracks *out, atc_read_report *rep, char *err, size_t errlen)
{
    *out = (atc_tracks){ 0 };
    *rep = (atc_read_report){ 0 };
    rwy_csv r;
    rwy_csv_open_stream(&r, f, name);
    return read_csv(&r, name, airport, strict, out, rep, err, errlen);
}

/* Column c's altitude, when it is a number of metres an aircraft can be
 * at: 1e308 or -5000 is a fault, not a height. */
static bool altitude(const rwy_csv *r, int c, double *h)
{
    double v;
    if (c < 0 || rwy_parse_double(r->fld[c], &v) != 0 || !(v >= -1000 && v <= 30000))
        return false;
    *h = v;
    return true;
}

static int read_csv(rwy_csv *rp, const char *path, atc_geodetic airport, bool strict,
                    atc_tracks *out, atc_read_report *rep, char *err, size_t errlen)
{
    rwy_csv r = *rp;
    int rc;
    if ((rc = rwy_csv_header(&r, NULL, NULL, err, errlen)) != RWY_OK) {
        rwy_csv_close(&r);
        return rc;
    }
    /* the OpenSky form, or the plain one */
    int c_id = rwy_csv_column(&r, "icao24"), c_t = rwy_csv_column(&r, "time");
    int c_lat = rwy_csv_column(&r, "lat"), c_lon = rwy_csv_column(&r, "lon");
    int c_alt = rwy_csv_column(&r, "geoaltitude"), c_alt2 = rwy_csv_column(&r, "baroaltitude");
    bool opensky = c_id >= 0;
    int c_gnd = rwy_csv_column(&r, "onground");
    if (!opensky) {
        c_id = rwy_csv_column(&r, "id");
        c_alt = rwy_csv_column(&r, "alt");
        c_alt2 = -1;
    }
    if (c_id < 0 || c_t < 0 || c_lat < 0 || c_lon < 0 || (c_alt < 0 && c_alt2 < 0)) {
        snprintf(err, errlen, "%s:%ld: not a track CSV: need id,time,lat,lon,alt or "
                 "OpenSky's time,icao24,lat,lon,...,baroaltitude,geoaltitude", path,
                 r.lineno);
        rwy_csv_close(&r);
        return RWY_EINPUT;
    }
    size_t cap = 0, n = 0, nids = 0, idcap = 0;
    row *rows = NULL;
    char **ids = NULL;    /* the ids' copies, which rows point into */
    rc = RWY_GROW(rows, 4096, cap);   /* up front: group() sorts it even when empty */
    while (rc == 0 && rwy_csv_row(&r, false, &rc, err, errlen)) {
        rep->rows++;
        const char *why = NULL;
        row x = { 0 };
        if (rwy_csv_check_width(&r, err, errlen) != 0)
            why = "wrong number of fields";
        else if (!*r.fld[c_id])
            why = "no aircraft id";
        else if (strlen(r.fld[c_id]) >= ATC_ID_LEN)
            why = "an aircraft id longer than 127 characters";   /* cut, two could be one */
        else if (rwy_parse_double(r.fld[c_t], &x.t) != 0 || fabs(x.t) > 1e12)
            why = "time is not a number of seconds up to 1e12";
        else if (rwy_parse_double(r.fld[c_lat], &x.g.lat) != 0 ||
                 fabs(x.g.lat) > 90)
            why = "no valid latitude";
        else if (rwy_parse_double(r.fld[c_lon], &x.g.lon) != 0 ||
                 fabs(x.g.lon) > 180)
            why = "no valid longitude";
        else if (!altitude(&r, c_alt, &x.g.h) && !altitude(&r, c_alt2, &x.g.h))
            why = "no valid altitude (metres in [-1000, 30000])";
        if (why) {
            if (strict) {
                snprintf(err, errlen, "%s:%ld: %s", path, r.lineno, why);
                rc = RWY_EINPUT;
                break;
            }
            report_skip(rep, "%s:%ld: %s", path, r.lineno, why);
            continue;
        }
        /* one copy of an id for each run of its rows */
        if (n > 0 && strcmp(rows[n - 1].id, r.fld[c_id]) == 0) {
            x.id = rows[n - 1].id;
        } else {
            char *id = strdup(r.fld[c_id]);
            if (!id || (rc = RWY_GROW(ids, nids + 1, idcap)) != RWY_OK) {
                free(id);
                rc = RWY_ENOMEM;
                break;
            }
            x.id = ids[nids++] = id;
        }
        if (c_gnd >= 0)
            x.ground = !strcmp(r.fld[c_gnd], "true") || !strcmp(r.fld[c_gnd], "True") ||
                       !strcmp(r.fld[c_gnd], "1");
        if ((rc = RWY_GROW(rows, n + 1, cap)) != RWY_OK)
            break;
        rows[n++] = x;
        rep->used++;
    }
    rwy_csv_close(&r);
    if (rc == 0 && n == 0 && rep->skipped > 0) {
        /* nothing usable: a refusal, with the first reason (the columns
         * swapped, say), not a list of skips */
        rc = rwy_fail(err, errlen, RWY_EINPUT, "%s: none of its %zu rows is usable; the first: %s",
                      path, rep->skipped, rep->first[0]);
    }
    if (rc == 0 && group(rows, n, airport, out) != 0) {
        snprintf(err, errlen, "%s: out of memory", path);
        rc = RWY_ENOMEM;
    }
    free(rows);
    for (size_t i = 0; i < nids; i++)
        free(ids[i]);
    free(ids);
    if (rc != 0) {
        if (!err[0])
            snprintf(err, errlen, "%s: out of memory", path);
        atc_tracks_free(out);
    }
    return rc;
}

int atc_tracks_write(FILE *f, const atc_tracks *t, atc_geodetic airport)
{
    fputs("id,time,lat,lon,alt\n", f);
    for (size_t i = 0; i < t->n; i++)
        for (size_t k = 0; k < t->v[i].n; k++) {
            const atc_point *p = &t->v[i].p[k];
            atc_geodetic g = atc_from_enu(airport, (atc_enu){ p->x, p->y, p->z });
            fprintf(f, "%s,%.1f,%.7f,%.7f,%.1f\n", t->v[i].id, p->t, g.lat, g.lon, g.h);
        }
    return ferror(f) ? RWY_EIO : 0;
}

int atc_track_resample(const atc_track *in, double dt, atc_track *out)
{
    *out = *in;
    out->p = NULL;
    out->n = 0;
    if (in->n == 0)
        return 0;
    double t0 = in->p[0].t, t1 = in->p[in->n - 1].t;
    size_t n = (size_t)floor((t1 - t0) / dt + 1e-9) + 1;
    /* and the last point, when the steps do not land on it */
    bool tail = t0 + (double)(n - 1) * dt < t1 - 1e-9;
    out->p = malloc((n + tail) * sizeof *out->p);
    if (!out->p)
        return RWY_ENOMEM;
    n += tail;
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        double t = i + 1 == n && tail ? t1 : t0 + (double)i * dt;
        while (k + 2 < in->n && in->p[k + 1].t < t)
            k++;
        const atc_point *a = &in->p[k], *b = &in->p[k + 1 < in->n ? k + 1 : k];
        double u = b->t > a->t ? (t - a->t) / (b->t - a->t) : 0;
        u = u < 0 ? 0 : u > 1 ? 1 : u;
        out->p[i] = (atc_point){ t, a->x + u * (b->x - a->x), a->y + u * (b->y - a->y),
                                 a->z + u * (b->z - a->z), 0 };
    }
    out->n = n;
    atc_track_headings(out);
    return 0;
}

double atc_track_length(const atc_track *t)
{
    double l = 0;
    for (size_t i = 1; i < t->n; i++)
        l += hypot(t->p[i].x - t->p[i - 1].x, t->p[i].y - t->p[i - 1].y);
    return l;
}

int atc_track_densify(const atc_track *in, double dt, atc_track *out)
{
    if (in->n < 3)
        return atc_track_resample(in, dt, out);
    *out = *in;
    out->p = NULL;
    out->n = 0;
    size_t m = in->n;
    double *t = malloc(m * sizeof *t), *c = malloc(m * sizeof *c);
    gsl_spline *sp[3] = { gsl_spline_alloc(gsl_interp_cspline, m),
                          gsl_spline_alloc(gsl_interp_cspline, m),
                          gsl_spline_alloc(gsl_interp_cspline, m) };
    gsl_interp_accel *acc = gsl_interp_accel_alloc();
    int rc = RWY_ENOMEM;
    if (!t || !c || !sp[0] || !sp[1] || !sp[2] || !acc)
        goto done;
    for (size_t i = 0; i < m; i++)
        t[i] = in->p[i].t;
    for (int k = 0; k < 3; k++) {
        for (size_t i = 0; i < m; i++)
            c[i] = k == 0 ? in->p[i].x : k == 1 ? in->p[i].y : in->p[i].z;
        if (gsl_spline_init(sp[k], t, c, m) != GSL_SUCCESS) {
            rc = RWY_EGSL;
            goto done;
        }
    }
    double t0 = t[0], t1 = t[m - 1];
    size_t n = (size_t)floor((t1 - t0) / dt + 1e-9) + 1;
    bool tail = t0 + (double)(n - 1) * dt < t1 - 1e-9;
    n += tail;
    out->p = malloc(n * sizeof *out->p);
    if (!out->p)
        goto done;
    for (size_t i = 0; i < n; i++) {
        double ti = i + 1 == n && tail ? t1 : fmin(t0 + (double)i * dt, t1);
        double v[3], d[3];
        for (int k = 0; k < 3; k++)
            if (gsl_spline_eval_e(sp[k], ti, acc, &v[k]) != GSL_SUCCESS ||
                gsl_spline_eval_deriv_e(sp[k], ti, acc, &d[k]) != GSL_SUCCESS) {
                rc = RWY_EGSL;
                goto done;
            }
        double psi = atan2(d[1], d[0]);
        out->p[i] = (atc_point){ ti, v[0], v[1], v[2], psi < 0 ? psi + 2 * M_PI : psi };
    }
    out->n = n;
    rc = 0;
done:
    if (rc != 0) {
        free(out->p);
        out->p = NULL;
        out->n = 0;
    }
    for (int k = 0; k < 3; k++)
        if (sp[k])
            gsl_spline_free(sp[k]);
    if (acc)
        gsl_interp_accel_free(acc);
    free(t);
    free(c);
    return rc;
}

bool atc_track_at(const atc_track *t, double time, double *x, double *y, double *z)
{
    if (t->n == 0 || time < t->p[0].t || time > t->p[t->n - 1].t ||
        (time > t->held[0] && time < t->held[1]))
        return false;
    size_t lo = 0, hi = t->n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (t->p[mid].t <= time)
            lo = mid;
        else
            hi = mid;
    }
    const atc_point *a = &t->p[lo], *b = &t->p[hi];
    double u = b->t > a->t ? (time - a->t) / (b->t - a->t) : 0;
    *x = a->x + u * (b->x - a->x);
    *y = a->y + u * (b->y - a->y);
    *z = a->z + u * (b->z - a->z);
    return true;
}

static double point_segment(double px, double py, const atc_point *a, const atc_point *b)
{
    double dx = b->x - a->x, dy = b->y - a->y, l2 = dx * dx + dy * dy;
    double u = l2 > 0 ? ((px - a->x) * dx + (py - a->y) * dy) / l2 : 0;
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    return hypot(px - (a->x + u * dx), py - (a->y + u * dy));
}

static double mean_to_polyline(const atc_track *a, const atc_track *b)
{
    double sum = 0;
    for (size_t i = 0; i < a->n; i++) {
        double best = INFINITY;
        if (b->n == 1)
            best = hypot(a->p[i].x - b->p[0].x, a->p[i].y - b->p[0].y);
        for (size_t j = 1; j < b->n; j++)
            best = fmin(best, point_segment(a->p[i].x, a->p[i].y, &b->p[j - 1], &b->p[j]));
        sum += best;
    }
    return sum / (double)a->n;
}

double atc_track_gap(const atc_track *a, const atc_track *b)
{
    if (a->n == 0 || b->n == 0)
        return NAN;
    return (mean_to_polyline(a, b) + mean_to_polyline(b, a)) / 2;
}
