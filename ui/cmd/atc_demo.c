/* atc_demo.c: `rwycap atc demo`, synthetic demonstrations to CSV. */
#include "../../src/atc/demo.h"
#include "../../src/error.h"
#include "../cli/outfile.h"
#include "../commands.h"
#include "atc.h"

typedef struct demo_opts {
    atc_demo_opts d;
    atc_geodetic airport;
    const char *output;
} demo_opts;

static const char synopsis[] =
    "Writes labelled synthetic arrival tracks that imitate human vectoring\n"
    "onto one southbound runway: a straight-in stream and a downwind stream\n"
    "whose downwind legs the controller extends to fit the traffic.  The\n"
    "form is the plain id,time,lat,lon,alt CSV; ids start SI or DW.";

static const rwy_opt demo_options[] = {
    RWY_OPT_OUTPUT(demo_opts, output, "the tracks"),
    { .name = "flights", .kind = RWY_OPT_UINT, RWY_AT(demo_opts, d.flights), .arg = "N",
      .min = 1, .max = 100000, .help = "flights, alternately downwind and straight-in" },
    { .name = "seed", .kind = RWY_OPT_KEY, RWY_AT(demo_opts, d.seed),
      .help = "seed of the synthetic traffic" },
    { .name = "dt", .kind = RWY_OPT_REAL, RWY_AT(demo_opts, d.dt), .arg = "S",
      .range = { 0.5, 120 }, .unit = "s", .help = "time between track points" },
    { .name = "noise", .kind = RWY_OPT_REAL, RWY_AT(demo_opts, d.noise_km), .arg = "KM",
      .range = { 0, 1 }, .unit = "km",
      .help = "standard deviation of the lateral noise" },
    { .name = "sep", .kind = RWY_OPT_REAL, RWY_AT(demo_opts, d.sep_s), .arg = "S",
      .range = { 0, 600 }, .unit = "s",
      .help = "landing separation the synthetic controller keeps" },
    { .name = "turn", .kind = RWY_OPT_REAL, RWY_AT(demo_opts, d.turn_km), .arg = "KM",
      .range = { 3, 15 }, .unit = "km",
      .def = "the controller extends each flight to keep the separation",
      .help = "every downwind flight turns KM north of the threshold, whatever "
              "the traffic" },
    { .name = "airport", .kind = RWY_OPT_CUSTOM, RWY_AT(demo_opts, airport),
      .arg = "LAT,LON,ELEV", .parse = atc_opt_parse_airport,
      .format = atc_opt_format_airport,
      .help = "where the runway's threshold is" },
};

static void demo_init(void *opts, rwy_setup *s)
{
    demo_opts *o = opts;
    atc_demo_default(&o->d);
    o->airport = ATC_DEFAULT_AIRPORT;
}

static int fill(FILE *f, void *ctx, char *err, size_t n)
{
    const demo_opts *o = ctx;
    atc_tracks t;
    int rc = atc_demo_generate(&o->d, &t, NULL);
    if (rc != 0) {
        snprintf(err, n, "out of memory");
        return rc;
    }
    fprintf(f, "# rwycap atc demo: %zu synthetic flights, seed %llu, airport "
            "%.4f,%.4f,%.0f\n", o->d.flights, (unsigned long long)o->d.seed,
            o->airport.lat, o->airport.lon, o->airport.h);
    rc = atc_tracks_write(f, &t, o->airport);
    atc_tracks_free(&t);
    return rc;
}

static int demo_exec(const rwy_call *c)
{
    const demo_opts *o = c->opts;
    return rwy_output_write(c->name, "-o", o->output, fill, (void *)o);
}

const rwy_cmd rwy_cmd_atc_demo_entry = {
    .name = "atc demo", .exec = demo_exec,
    .summary = "labelled synthetic arrival tracks of human vectoring (CSV)",
    .synopsis = synopsis, RWY_CMD_OPTIONS(demo_options, demo_opts, demo_init),
};
