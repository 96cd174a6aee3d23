/* atc_demo.c: `rwycap atc demo`, synthetic demonstrations to CSV. */
#include <stdlib.h>
#include <string.h>

#include "../src/atc/demo.h"
#include "atc.h"
#include "options.h"
#include "outfile.h"

typedef struct demo_opts {
    atc_demo_opts d;
    atc_geodetic airport;
    const char *output;
} demo_opts;

static int set_flights(void *ctx, const char *a, char *err, size_t n)
{
    uint64_t v;
    if (rwy_parse_uint(a, 1, 100000, &v, err, n) != 0)
        return -1;
    ((demo_opts *)ctx)->d.flights = (size_t)v;
    return 0;
}

static int set_seed(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_uint(a, 0, UINT64_MAX, &((demo_opts *)ctx)->d.seed, err, n);
}

static int set_dt(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0.5, 120, &((demo_opts *)ctx)->d.dt, err, n);
}

static int set_noise(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 1, &((demo_opts *)ctx)->d.noise_km, err, n);
}

static int set_sep(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 600, &((demo_opts *)ctx)->d.sep_s, err, n);
}

static int set_turn(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 3, 15, &((demo_opts *)ctx)->d.turn_km, err, n);
}

static int set_airport(void *ctx, const char *a, char *err, size_t n)
{
    return atc_parse_airport(a, &((demo_opts *)ctx)->airport, err, n);
}

static int set_output(void *ctx, const char *a, char *err, size_t n)
{
    ((demo_opts *)ctx)->output = a;
    return 0;
}

static const rwy_opt demo_options[] = {
    { .name = "output", .short_name = 'o', .arg = "FILE", .set = set_output,
      .help = "write the tracks to FILE (default: standard output)" },
    { .name = "flights", .arg = "N", .set = set_flights,
      .help = "flights, alternately downwind and straight-in (default: 40)" },
    { .name = "seed", .arg = "N", .set = set_seed, .help = "seed (default: 1)" },
    { .name = "dt", .arg = "S", .set = set_dt,
      .help = "seconds between track points (default: 10)" },
    { .name = "noise", .arg = "KM", .set = set_noise,
      .help = "standard deviation of the lateral noise (default: 0.04 km)" },
    { .name = "sep", .arg = "S", .set = set_sep,
      .help = "landing separation the synthetic controller keeps (default: 75 s)" },
    { .name = "turn", .arg = "KM", .set = set_turn,
      .help = "every downwind flight turns KM north of the threshold (3 to 15), "
              "whatever the traffic (default: the controller extends each to keep "
              "the separation)" },
    { .name = "airport", .arg = "LAT,LON,ELEV", .set = set_airport,
      .help = "where the runway's threshold is (default: KSEA "
              "47.4502,-122.3088,131)" },
};

static const char synopsis[] =
    "Writes labelled synthetic arrival tracks that imitate human vectoring\n"
    "onto one southbound runway: a straight-in stream and a downwind stream\n"
    "whose downwind legs the controller extends to fit the traffic.  The\n"
    "form is the plain id,time,lat,lon,alt CSV; ids start SI or DW.";

int atc_cmd_demo(int argc, char **argv)
{
    demo_opts o = { .airport = ATC_DEFAULT_AIRPORT };
    atc_demo_default(&o.d);
    static const rwy_cmd_spec spec = {
        .synopsis = synopsis, .opts = demo_options,
        .n_opts = sizeof demo_options / sizeof demo_options[0],
    };
    int rc = rwy_cmd_parse(argc, argv, &spec, &o, NULL, NULL);
    if (rc < 0)
        return RWY_EXIT_OK;
    if (rc != RWY_EXIT_OK)
        return rc;
    atc_tracks t;
    if (atc_demo_generate(&o.d, &t, NULL) != 0) {
        rwy_error(argv[0], "out of memory");
        return RWY_EXIT_FAIL;
    }
    rwy_outfile out;
    char err[512];
    if (rwy_outfile_open(&out, o.output, err, sizeof err) != 0) {
        atc_tracks_free(&t);
        rwy_error(argv[0], "-o %s", err);
        return RWY_EXIT_USAGE;
    }
    fprintf(out.f, "# rwycap atc demo: %zu synthetic flights, seed %llu, airport "
            "%.4f,%.4f,%.0f\n", o.d.flights, (unsigned long long)o.d.seed,
            o.airport.lat, o.airport.lon, o.airport.h);
    if (atc_tracks_write(out.f, &t, o.airport) != 0 ||
        rwy_outfile_commit(&out, err, sizeof err) != 0) {
        rwy_error(argv[0], "%s", err[0] ? err : "write error");
        rwy_outfile_abort(&out);
        atc_tracks_free(&t);
        return RWY_EXIT_FAIL;
    }
    atc_tracks_free(&t);
    return RWY_EXIT_OK;
}
