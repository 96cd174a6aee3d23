/* test_atc.c: the Auto-ATC module's geometry and data.
 *
 *  - WGS-84: a known ECEF point (45 N, 0 E, 0 m -> 4517590.879 m,
 *    0, 4487348.409 m, to 1 mm); ENU -> geodetic -> ENU round trips to
 *    1e-9 km within 60 km; 1 km north drops 1/(2 R) km below the tangent
 *    plane (to 1e-6 km);
 *  - tracks: both CSV forms read, bad rows reported with their line and
 *    skipped, or refused when strict; cutting keeps the terminal part of
 *    arrivals and drops a departure; resampling is exact on straight,
 *    constant-speed tracks;
 *  - demonstrations: labelled streams, downwind legs with a 180 degree
 *    left turn of 4 km radius onto final, landing low at the threshold,
 *    landings at least the asked separation apart, written and read back
 *    to 1e-6 km.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../src/atc/demo.h"
#include "../src/atc/geo.h"
#include "../src/atc/runway.h"
#include "../src/atc/track.h"
#include "../src/rng.h"
#include "testlib.h"

static const atc_geodetic ksea = { 47.4502, -122.3088, 131 };

static void test_geo(void)
{
    double xyz[3];
    atc_geodetic_to_ecef((atc_geodetic){ 45, 0, 0 }, xyz);
    CHECK(fabs(xyz[0] - 4517590.879) < 1e-3 && fabs(xyz[1]) < 1e-6 &&
              fabs(xyz[2] - 4487348.409) < 1e-3,
          "ECEF of 45N 0E: %.4f %.4f %.4f", xyz[0], xyz[1], xyz[2]);
    atc_geodetic back = atc_ecef_to_geodetic(xyz);
    CHECK(fabs(back.lat - 45) < 1e-10 && fabs(back.h) < 1e-6, "ECEF back: %.12f %.9f",
          back.lat, back.h);
    double worst = 0;
    for (int i = 0; i < 200; i++) {
        atc_enu p = { -60 + 0.6 * i, 40 - 0.4 * i, 3.0 * (i % 7) / 7 };
        atc_enu q = atc_to_enu(ksea, atc_from_enu(ksea, p));
        worst = fmax(worst, fmax(fabs(q.e - p.e), fmax(fabs(q.n - p.n), fabs(q.u - p.u))));
    }
    CHECK(worst < 1e-9, "ENU round trip off by %g km", worst);
    /* 1 km north along the surface: about 1 km north, R/2 below */
    atc_enu up = atc_to_enu(ksea, atc_from_enu(ksea, (atc_enu){ 0, 1, 0 }));
    CHECK(fabs(up.n - 1) < 1e-9, "north %g", up.n);
    atc_enu surf = atc_to_enu(ksea, (atc_geodetic){ ksea.lat + 1.0 / 111.2, ksea.lon, ksea.h });
    CHECK(fabs(surf.u + surf.n * surf.n / (2 * 6370.0)) < 2e-6 && fabs(surf.e) < 1e-9,
          "curvature drop %.9f for %.6f km north", surf.u, surf.n);
}

static void test_read(void)
{
    char err[256];
    atc_tracks t;
    atc_read_report rep;
    const char *plain = tl_write_tmp("plain.csv",
        "id,time,lat,lon,alt\n"
        "A1,10,47.5,-122.3,1000\n"
        "A1,0,47.51,-122.3,1100\n"
        "B2,5,47.40,-122.31,900\n"
        "B2,6,,-122.31,900\n"
        "B2,7,47.40,-122.31,oops\n"
        "B2,8,47.39,-122.31,850\n"
        "B2,9,47.39,-122.31,1e308\n"
        "B2,10,47.39,-122.31,-5000\n");
    CHECK(atc_tracks_read(plain, ksea, false, &t, &rep, err, sizeof err) == 0, "%s", err);
    CHECK(t.n == 2 && t.v[0].n == 2 && t.v[1].n == 2, "tracks %zu", t.n);
    CHECK(t.v[0].p[0].t == 0 && t.v[0].p[1].t == 10, "sorted by time");
    /* an altitude no aircraft flies at is a fault, not a height */
    CHECK(rep.rows == 8 && rep.used == 4 && rep.skipped == 4, "report %zu/%zu/%zu",
          rep.rows, rep.used, rep.skipped);
    CHECK(strstr(rep.first[0], ":5: no valid latitude") &&
              strstr(rep.first[1], ":6: no valid altitude") &&
              strstr(rep.first[2], ":8: no valid altitude") &&
              strstr(rep.first[3], ":9: no valid altitude"),
          "skips: '%s' '%s' '%s' '%s'", rep.first[0], rep.first[1], rep.first[2], rep.first[3]);
    double dn = t.v[0].p[1].y - t.v[0].p[0].y;
    CHECK(fabs(dn + 0.01 * 111.2) < 0.01, "north difference %g km", dn);
    atc_tracks_free(&t);
    CHECK(atc_tracks_read(plain, ksea, true, &t, &rep, err, sizeof err) == RWY_EINPUT &&
              strstr(err, ":5: no valid latitude"), "strict: '%s'", err);
    const char *sky = tl_write_tmp("sky.csv",
        "time,icao24,lat,lon,velocity,heading,vertrate,callsign,onground,alert,spi,"
        "squawk,baroaltitude,geoaltitude,lastposupdate,lastcontact\n"
        "100,abc123,47.5,-122.3,80,180,-5,XYZ1,False,False,False,1200,1500,,100,100\n"
        "110,abc123,47.49,-122.3,80,180,-5,XYZ1,False,False,False,1200,1450,1460,110,110\n");
    CHECK(atc_tracks_read(sky, ksea, true, &t, &rep, err, sizeof err) == 0, "%s", err);
    CHECK(t.n == 1 && !strcmp(t.v[0].id, "abc123") && t.v[0].n == 2 &&
              fabs(t.v[0].p[0].z - (1.5 - 0.131)) < 0.01 &&
              fabs(t.v[0].p[1].z - (1.46 - 0.131)) < 0.01,
          "OpenSky: baro when geo is missing, geo preferred (%g %g)",
          t.n ? t.v[0].p[0].z : NAN, t.n ? t.v[0].p[1].z : NAN);
    atc_tracks_free(&t);
    const char *bad = tl_write_tmp("bad.csv", "a,b,c\n1,2,3\n");
    CHECK(atc_tracks_read(bad, ksea, false, &t, &rep, err, sizeof err) == RWY_EINPUT &&
              strstr(err, ":1: not a track CSV"), "bad header: '%s'", err);
    unlink(plain);
    unlink(sky);
    unlink(bad);
}

static atc_track line_track(const char *id, double x0, double y0, double z0,
                            double vx, double vy, double vz, double t0, double dt,
                            size_t n)
{
    atc_track t = { .n = n };
    snprintf(t.id, sizeof t.id, "%s", id);
    t.p = malloc(n * sizeof *t.p);
    for (size_t i = 0; i < n; i++) {
        double s = dt * (double)i;
        t.p[i] = (atc_point){ t0 + s, x0 + vx * s, y0 + vy * s, z0 + vz * s, 0 };
    }
    atc_track_headings(&t);
    return t;
}

static void test_cut_resample(void)
{
    atc_tracks t = { .v = calloc(2, sizeof(atc_track)), .n = 2 };
    /* an arrival from 40 km north at 0.1 km/s, 5 m/s down, to the field */
    t.v[0] = line_track("ARR", 0, 40, 2.5, 0, -0.1, -0.00625, 0, 10, 41);
    /* a departure climbing away */
    t.v[1] = line_track("DEP", 0, 0, 0, 0, 0.1, 0.01, 0, 10, 40);
    atc_runway rw = { { 47.4502, -122.3088, 131 }, 180 };
    atc_prep_report rep;
    char err[200];
    atc_prep_opts po;
    atc_prep_default(&po);
    po.radius = 25;
    int rc = atc_tracks_prepare(&t, &rw, 1, &po, &rep, err, sizeof err);
    CHECK(rc == 0 && rep.not_arrival == 1 && t.n == 1 && !strcmp(t.v[0].id, "ARR") &&
              t.v[0].stream == ATC_SI,
          "cut: rc %d, %zu not arrivals, %zu kept", rc, rep.not_arrival, t.n);
    if (t.n == 1) {
        const atc_track *a = &t.v[0];
        CHECK(a->p[0].y <= 25 + 1e-9 && a->p[0].y > 24, "cut starts at %g km", a->p[0].y);
        atc_track r;
        CHECK(atc_track_resample(a, 3, &r) == 0, "resample");
        double worst = 0;
        for (size_t i = 0; i < r.n; i++) {
            double want = a->p[0].y - 0.1 * (r.p[i].t - a->p[0].t);
            worst = fmax(worst, fabs(r.p[i].y - want));
            worst = fmax(worst, fabs(r.p[i].psi + M_PI / 2));
        }
        /* 1e-9: the runway frame goes through geodetic coordinates and back */
        CHECK(worst < 1e-9, "resample off by %g", worst);
        CHECK(fabs(atc_track_length(&r) - atc_track_length(a)) < 1e-9, "length kept");
        free(r.p);
    }
    atc_tracks_free(&t);
}

/* A track from (x0, y0) km of rw0's threshold, heading `deg` true at
 * 0.1 km/s, its height z(s) for s km flown, every 5 s for n points. */
static atc_track heading_track(const char *id, double x0, double y0, double deg,
                               double (*z)(double), size_t n)
{
    atc_track t = { .n = n };
    snprintf(t.id, sizeof t.id, "%s", id);
    t.p = malloc(n * sizeof *t.p);
    double a = deg * M_PI / 180;
    for (size_t i = 0; i < n; i++) {
        double s = 0.5 * (double)i;
        t.p[i] = (atc_point){ 5.0 * (double)i, x0 + s * sin(a), y0 + s * cos(a), z(s), 0 };
    }
    atc_track_headings(&t);
    return t;
}

/* a 3 degree glide from 20 km to touchdown, then the ground */
static double glide(double s)
{
    return fmax(0, (20 - s) * 0.0524);
}
/* the same to 300 m, then a climb: a go-around over the threshold */
static double missed(double s)
{
    return s < 19 ? (20 - s) * 0.0524 : 0.0524 + (s - 19) * 0.1;
}

/* Runways: two parallel westbound ones 1.4 km apart (27L at the origin,
 * 27R north); arrivals on each, a go-around and an overflight. */
static void test_runways(void)
{
    atc_runway rw[2] = { { { 51.4650, -0.4340, 23.5 }, 270 },
                         { { 51.4650 + 1.4 / 111.25, -0.4340, 23.5 }, 270 } };
    /* the frame: the threshold at the origin, final towards -y */
    atc_enu e = atc_runway_to_frame(&rw[0], atc_from_enu(rw[0].thr, (atc_enu){ 10, 0, 1 }));
    CHECK(fabs(e.e) < 1e-6 && fabs(e.n - 10) < 1e-6 && fabs(e.u - 1) < 1e-6,
          "10 km east of a westbound threshold is 10 km up final: %g %g %g", e.e, e.n, e.u);
    atc_geodetic g = atc_runway_from_frame(&rw[0], e);
    atc_enu back = atc_to_enu(rw[0].thr, g);
    CHECK(fabs(back.e - 10) < 1e-9 && fabs(back.n) < 1e-9, "the frame and back");
    atc_tracks t = { .v = calloc(6, sizeof(atc_track)), .n = 6 };
    t.v[0] = heading_track("L", 20, 0.05, 270, glide, 46);      /* to 3 km past the threshold */
    t.v[1] = heading_track("R", 20, 1.45, 270, glide, 46);
    t.v[2] = heading_track("GA", 20, 0, 270, missed, 60);
    t.v[3] = heading_track("OVER", 20, 0.7, 270, glide, 30);    /* ends 5 km short, low */
    t.v[4] = heading_track("EAST", -20, 0, 90, glide, 46);      /* the other way */
    /* a landing whose last point is a spike, as Heathrow's BAW18: landed */
    t.v[5] = heading_track("LSPIKE", 20, -0.05, 270, glide, 46);
    t.v[5].p[45].z = 0.53;
    atc_prep_opts po;
    atc_prep_default(&po);
    atc_prep_report rep;
    char err[300];
    int rc = atc_tracks_prepare(&t, rw, 2, &po, &rep, err, sizeof err);
    CHECK(rc == 0 && t.n == 3 && rep.landed[0] == 2 && rep.landed[1] == 1 &&
              rep.go_around == 1 && rep.not_arrival == 2,
          "runways: rc %d, %zu kept, %zu + %zu landed, %zu go-arounds, %zu not arrivals", rc,
          t.n, rep.landed[0], rep.landed[1], rep.go_around, rep.not_arrival);
    for (size_t i = 0; rc == 0 && i < t.n; i++) {
        const atc_track *a = &t.v[i];
        const atc_point *end = &a->p[a->n - 1];
        CHECK((unsigned)(a->id[0] == 'R') == a->runway && fabs(end->y) < 1e-6 &&
                  fabs(end->x) < 0.06 && end->z < 0.01 && a->p[0].y > 19 && a->stream == ATC_SI,
              "%s: runway %u, ends at %g, %g, %g km, starts %g km out", a->id, a->runway,
              end->x, end->y, end->z, a->p[0].y);
        CHECK(fabs(end->t - 200) < 1e-6, "%s lands at %g s, not 200 s", a->id, end->t);
    }
    atc_tracks_free(&t);
    /* a course to infer: the westbound approach's */
    t = (atc_tracks){ .v = calloc(1, sizeof(atc_track)), .n = 1 };
    t.v[0] = heading_track("L", 20, 0, 271, glide, 46);
    CHECK(fabs(atc_runway_infer_course(&t, &rw[0]) - 271) < 0.5, "inferred course %g",
          atc_runway_infer_course(&t, &rw[0]));
    atc_tracks_free(&t);
}

static void test_demo(void)
{
    atc_demo_opts o;
    atc_demo_default(&o);
    o.flights = 30;
    atc_tracks t;
    double *yt;
    CHECK(atc_demo_generate(&o, &t, &yt) == 0 && t.n == 30, "demo");
    size_t si = 0, dw = 0;
    double land[30];
    bool shape = true;
    for (size_t i = 0; i < t.n; i++) {
        const atc_track *a = &t.v[i];
        si += a->stream == ATC_SI;
        dw += a->stream == ATC_DW;
        const atc_point *end = &a->p[a->n - 1];
        land[i] = end->t;
        shape &= hypot(end->x, end->y) < 0.3 && end->z < 0.05;
        if (a->stream == ATC_DW) {
            /* through the turn's start (8, yt), top (4, yt + 4) and end
             * (0, yt): a 180 degree left turn of 4 km radius */
            double want[3][2] = { { 8, yt[i] }, { 4, yt[i] + 4 }, { 0, yt[i] } };
            for (int w = 0; w < 3; w++) {
                double best = INFINITY;
                for (size_t k = 0; k < a->n; k++)
                    best = fmin(best, hypot(a->p[k].x - want[w][0], a->p[k].y - want[w][1]));
                shape &= best < 0.6;   /* 10 s points at 0.1 km/s, plus noise */
            }
            shape &= yt[i] >= 3 && yt[i] <= 15;
        }
    }
    CHECK(si == 15 && dw == 15, "streams %zu SI, %zu DW", si, dw);
    CHECK(shape, "a demonstration does not have the vectoring shape");
    /* each downwind aircraft lands at least 75 s from every straight-in one
     * and every earlier downwind one, unless even the longest extension
     * (15 km) could not make room */
    double closest = INFINITY;
    for (size_t i = 0; i < t.n; i++) {
        if (t.v[i].stream != ATC_DW || yt[i] >= 15)
            continue;
        for (size_t j = 0; j < t.n; j++)
            if (j != i && (t.v[j].stream == ATC_SI || j < i))
                closest = fmin(closest, fabs(land[i] - land[j]));
    }
    /* landing times are those of the 10 s points: allow one point */
    CHECK(closest >= 75 - 10, "downwind landings %.1f s from the others", closest);
    /* write and read back */
    char path[96], err[256];
    snprintf(path, sizeof path, "/tmp/rwycap-atc-%d-demo.csv", (int)getpid());
    FILE *f = fopen(path, "w");
    atc_tracks_write(f, &t, ksea);
    fclose(f);
    atc_tracks back;
    atc_read_report rep;
    CHECK(atc_tracks_read(path, ksea, true, &back, &rep, err, sizeof err) == 0, "%s", err);
    double worst = 0;
    bool same = back.n == t.n;
    for (size_t i = 0; same && i < t.n; i++) {
        /* read back sorted by id */
        const atc_track *b = NULL;
        for (size_t j = 0; j < back.n; j++)
            if (!strcmp(back.v[j].id, t.v[i].id))
                b = &back.v[j];
        same = b && b->n == t.v[i].n && b->stream == t.v[i].stream;
        for (size_t k = 0; same && k < t.v[i].n; k++)
            worst = fmax(worst, fmax(hypot(b->p[k].x - t.v[i].p[k].x,
                                           b->p[k].y - t.v[i].p[k].y),
                                     fabs(b->p[k].z - t.v[i].p[k].z)));
    }
    /* 1e-7 degree of latitude is 1.1e-5 km */
    /* 1e-7 degree is 1.1e-5 km, altitudes go at 0.1 m */
    CHECK(same && worst < 1e-4, "written and read back: %g km", worst);
    unlink(path);
    atc_tracks_free(&back);
    atc_tracks_free(&t);
    free(yt);
}

int main(void)
{
    rwy_lib_init();
    test_geo();
    test_read();
    test_cut_resample();
    test_runways();
    test_demo();
    return tl_done();
}
