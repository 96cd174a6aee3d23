/* cmd_render.c: `rwycap render FIGURE`, the paper's figures as PNG, PDF or
 * SVG. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../render/figure.h"
#include "atc.h"
#include "commands.h"
#include "options.h"
#include "outfile.h"

typedef struct render_opts {
    rwy_fig_opts f;
    const char *output;
    bool format_given, pa_given;
    rwy_out_format format;
    int width, height;
    double dpi;
} render_opts;

static int set_output(void *ctx, const char *a, char *err, size_t n)
{
    ((render_opts *)ctx)->output = a;
    return 0;
}

static int set_format(void *ctx, const char *a, char *err, size_t n)
{
    render_opts *o = ctx;
    if (strchr(a, '.') || rwy_out_format_parse(a, &o->format) != 0) {
        snprintf(err, n, "'%s' is not a format; allowed png|pdf|svg", a);
        return -1;
    }
    o->format_given = true;
    return 0;
}

static int set_px(int *dst, const char *a, char *err, size_t n)
{
    uint64_t v;
    if (rwy_parse_uint(a, 16, 20000, &v, err, n) != 0)
        return -1;
    *dst = (int)v;
    return 0;
}

static int set_width(void *ctx, const char *a, char *err, size_t n)
{
    return set_px(&((render_opts *)ctx)->width, a, err, n);
}

static int set_height(void *ctx, const char *a, char *err, size_t n)
{
    return set_px(&((render_opts *)ctx)->height, a, err, n);
}

static int set_dpi(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 10, 2400, &((render_opts *)ctx)->dpi, err, n);
}

static int set_input(void *ctx, const char *a, char *err, size_t n)
{
    ((render_opts *)ctx)->f.input = a;
    return 0;
}

static int set_trace(void *ctx, const char *a, char *err, size_t n)
{
    ((render_opts *)ctx)->f.trace = a;
    return 0;
}

static int set_tracks(void *ctx, const char *a, char *err, size_t n)
{
    ((render_opts *)ctx)->f.tracks = a;
    return 0;
}

static int set_airport(void *ctx, const char *a, char *err, size_t n)
{
    return atc_parse_airport(a, &((render_opts *)ctx)->f.airport, err, n);
}

static int set_instants(void *ctx, const char *a, char *err, size_t n)
{
    rwy_fig_opts *f = &((render_opts *)ctx)->f;
    if (rwy_parse_list(a, f->instants, 16, &f->n_instants, err, n) != 0)
        return -1;
    for (size_t i = 0; i < f->n_instants; i++)
        if (!(f->instants[i] >= 0 && f->instants[i] <= 1e7)) {
            snprintf(err, n, "%g is out of range; allowed 0 to 1e7 s", f->instants[i]);
            return -1;
        }
    return 0;
}

static int set_at(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 1e9, &((render_opts *)ctx)->f.at, err, n);
}

static int set_window(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 5, 3600, &((render_opts *)ctx)->f.window, err, n);
}

static int set_metric(void *ctx, const char *a, char *err, size_t n)
{
    render_opts *o = ctx;
    for (int m = 0; m < 3; m++)
        if (strcmp(a, rwy_metric_name((rwy_metric)m)) == 0) {
            o->f.metric = (rwy_metric)m;
            return 0;
        }
    snprintf(err, n, "'%s' is not a metric; allowed throughput|immediate|holding", a);
    return -1;
}

static int set_pa(void *ctx, const char *a, char *err, size_t n)
{
    render_opts *o = ctx;
    if (rwy_parse_list(a, o->f.pa, 16, &o->f.n_pa, err, n) != 0)
        return -1;
    for (size_t i = 0; i < o->f.n_pa; i++)
        if (!(o->f.pa[i] > 0 && o->f.pa[i] <= 1)) {
            snprintf(err, n, "%g is out of range; allowed (0, 1]", o->f.pa[i]);
            return -1;
        }
    o->pa_given = true;
    return 0;
}

static int set_bin(void *ctx, const char *a, char *err, size_t n)
{
    ((render_opts *)ctx)->f.bin_given = true;
    return rwy_parse_range(a, 0.25, 28, &((render_opts *)ctx)->f.bin, err, n);
}

static int set_bands(void *ctx, const char *a, char *err, size_t n)
{
    render_opts *o = ctx;
    if (rwy_parse_list(a, o->f.bands, 32, &o->f.n_bands, err, n) != 0)
        return -1;
    for (size_t i = 1; i < o->f.n_bands; i++)
        if (!(o->f.bands[i] > o->f.bands[i - 1])) {
            snprintf(err, n, "'%s': edges must be ascending", a);
            return -1;
        }
    if (o->f.n_bands < 2) {
        snprintf(err, n, "'%s': need at least two band edges", a);
        return -1;
    }
    return 0;
}

static int set_smooth(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 0, 20, &((render_opts *)ctx)->f.smooth, err, n);
}

static int set_levels(void *ctx, const char *a, char *err, size_t n)
{
    render_opts *o = ctx;
    size_t k;
    double *v = o->f.levels;
    if (rwy_parse_list(a, v, 3, &k, err, n) != 0 || k != 3 || !(v[1] > v[0]) ||
        !(v[2] > 0) || (v[1] - v[0]) / v[2] > 60) {
        snprintf(err, n, "'%s' is not LO,HI,STEP with LO < HI, STEP > 0 and at "
                 "most 60 levels", a);
        return -1;
    }
    o->f.levels_given = true;
    return 0;
}

static int set_font(void *ctx, const char *a, char *err, size_t n)
{
    return rwy_parse_range(a, 4, 30, &((render_opts *)ctx)->f.font, err, n);
}

static const rwy_opt render_options[] = {
    { .name = "output", .short_name = 'o', .arg = "FILE", .set = set_output,
      .help = "write the figure to FILE, '-' for standard output (default: "
              "FIGURE.png, or the --format's extension)" },
    { .name = "format", .arg = "png|pdf|svg", .set = set_format,
      .help = "output format (default: from FILE's extension, else png)" },
    { .name = "width", .arg = "PX", .set = set_width,
      .help = "width in pixels at --dpi (default: the figure's own)" },
    { .name = "height", .arg = "PX", .set = set_height,
      .help = "height in pixels (default: the figure's own, scaled with --width)" },
    { .name = "dpi", .arg = "N", .set = set_dpi,
      .help = "pixels per inch: fixes the page size of PDF and SVG (default: 200)" },
    { .name = "input", .arg = "FILE", .set = set_input,
      .help = "data figures: a sweep CSV, or a table of rwycap analyze" },
    { .name = "metric", .arg = "throughput|immediate|holding", .set = set_metric,
      .help = "contours and curves: the metric (default: throughput)" },
    { .name = "pa", .arg = "LIST", .set = set_pa,
      .help = "data figures: P_A of the panels' rows (default: 1,0.8,0.6); "
              "link: its first value (default: 0.8)" },
    { .name = "bin", .arg = "W", .set = set_bin,
      .help = "bin width in beta when analysing a sweep, per hour, or in aircraft for "
              "an atc sweep (default: 2 /h, 1 aircraft)" },
    { .name = "bands", .arg = "LIST", .set = set_bands,
      .help = "curves and slope: beta_SI band edges (default: "
              "0,10,20,30,40,50,56.25)" },
    { .name = "smooth", .arg = "S", .set = set_smooth,
      .help = "contours: Gaussian kernel width in beta, per hour, 0 for none "
              "(default: 2)" },
    { .name = "levels", .arg = "LO,HI,STEP", .set = set_levels,
      .help = "contours: the levels (default: nice steps over the data)" },
    { .name = "trace", .arg = "FILE", .set = set_trace,
      .help = "schematic: aircraft from a trace of rwycap run (default: a run "
              "of the model with these parameters)" },
    { .name = "at", .arg = "T", .set = set_at,
      .help = "schematic: the instant shown, seconds (default: 1800)" },
    { .name = "window", .arg = "S", .set = set_window,
      .help = "link: seconds shown (default: 90)" },
    { .name = "tracks", .arg = "FILE", .set = set_tracks,
      .help = "atc-tracks: the demonstrations; atc-entry: the original tracks" },
    { .name = "airport", .arg = "LAT,LON,ELEV", .set = set_airport,
      .help = "atc figures: the tracks' frame (default: KSEA 47.4502,-122.3088,131)" },
    { .name = "instants", .arg = "LIST", .set = set_instants,
      .help = "atc-tracks: a panel per instant, seconds, up to 16 (default: one "
              "panel, whole tracks)" },
    { .name = "font", .arg = "PT", .set = set_font,
      .help = "base font size in points (default: 8.5)" },
};

static const char *const render_excluded[] = { "pa", "reps", NULL };

int cmd_render(int argc, char **argv)
{
    const char *cmd = argv[0];
    static char synopsis[2048];
    size_t used = (size_t)snprintf(synopsis, sizeof synopsis,
        "Draws a figure of the paper with Cairo and Pango: PNG, PDF or SVG.\n"
        "Figures:\n");
    /* the table of figures, its summaries wrapped at 79 columns */
    for (size_t i = 0; i < rwy_n_figures && used < sizeof synopsis; i++) {
        const char *p = rwy_figures[i].summary;
        used += (size_t)snprintf(synopsis + used, sizeof synopsis - used, "  %-12s ",
                                 rwy_figures[i].name);
        while (*p && used < sizeof synopsis) {
            size_t room = 79 - 15, len = strlen(p);
            if (len > room) {
                len = room;
                while (len > 0 && p[len] != ' ')
                    len--;
            }
            used += (size_t)snprintf(synopsis + used, sizeof synopsis - used, "%.*s\n",
                                     (int)len, p);
            p += len;
            while (*p == ' ')
                p++;
            if (*p && used < sizeof synopsis)
                used += (size_t)snprintf(synopsis + used, sizeof synopsis - used,
                                         "%15s", "");
        }
    }
    if (used > 0 && used < sizeof synopsis)
        synopsis[used - 1] = '\0';
    render_opts o = { .dpi = 200 };
    rwy_fig_opts_default(&o.f);
    rwy_setup s;
    rwy_setup_default(&s);
    static const rwy_cmd_spec base = {
        .opts = render_options,
        .n_opts = sizeof render_options / sizeof render_options[0],
        .excluded = render_excluded, .operands = "FIGURE",
    };
    rwy_cmd_spec spec = base;
    spec.synopsis = synopsis;
    int first = 0;
    int rc = rwy_cmd_parse(argc, argv, &spec, &o, &s, &first);
    if (rc < 0)
        return RWY_EXIT_OK;
    if (rc != RWY_EXIT_OK)
        return rc;
    if (first >= argc) {
        rwy_error(cmd, "no figure given; see 'rwycap %s --help'", cmd);
        return RWY_EXIT_USAGE;
    }
    if (argc - first > 1) {
        rwy_error(cmd, "'%s': one figure at a time", argv[first + 1]);
        return RWY_EXIT_USAGE;
    }
    const rwy_figure *fig = rwy_figure_find(argv[first]);
    if (!fig) {
        rwy_error(cmd, "'%s' is not a figure; see 'rwycap %s --help'", argv[first],
                  cmd);
        return RWY_EXIT_USAGE;
    }
    o.f.p = s.p;
    o.f.seed = s.seed;
    o.f.engine = s.engine;
    if (strcmp(fig->name, "link") == 0)
        o.f.p.pa = o.pa_given ? o.f.pa[0] : 0.8;

    /* format: --format, else the file's extension, else png */
    char defname[64];
    if (!o.format_given && o.output && strcmp(o.output, "-") != 0 &&
        rwy_out_format_parse(o.output, &o.format) != 0) {
        rwy_error(cmd, "-o %s: no .png, .pdf or .svg extension; give --format",
                  o.output);
        return RWY_EXIT_USAGE;
    }
    rwy_out_format ext;
    if (o.format_given && o.output && strcmp(o.output, "-") != 0 &&
        rwy_out_format_parse(o.output, &ext) == 0 && ext != o.format) {
        rwy_error(cmd, "--format %s: -o %s says %s; give one or make them agree",
                  rwy_out_format_name(o.format), o.output, rwy_out_format_name(ext));
        return RWY_EXIT_USAGE;
    }
    if (!o.format_given && !o.output)
        o.format = RWY_OUT_PNG;
    if (!o.output) {
        snprintf(defname, sizeof defname, "%s.%s", fig->name,
                 rwy_out_format_name(o.format));
        o.output = defname;
    }
    int w = o.width ? o.width : fig->width, h = o.height;
    if (!h)
        h = o.width ? (int)lround((double)fig->height * o.width / fig->width)
                    : fig->height;
    if (fig->needs_input && !o.f.input) {
        rwy_error(cmd, "%s: needs --input FILE (%s)", fig->name,
                  fig->input ? fig->input : "a sweep CSV or a table of rwycap analyze");
        return RWY_EXIT_USAGE;
    }

    rwy_outfile out;
    char err[512];
    if (rwy_outfile_open(&out, o.output, err, sizeof err) != 0) {
        rwy_error(cmd, "-o %s", err);
        return RWY_EXIT_USAGE;
    }
    rwy_canvas cv;
    if (rwy_canvas_open(&cv, o.format, w, h, o.dpi, out.f, err, sizeof err) != 0) {
        rwy_error(cmd, "%s", err);
        rwy_outfile_abort(&out);
        return RWY_EXIT_USAGE;
    }
    rc = fig->draw(&cv, &o.f, err, sizeof err);
    if (rc != 0) {
        rwy_error(cmd, "%s", err);
        rwy_canvas_discard(&cv);
        rwy_outfile_abort(&out);
        return rwy_error_is_input(rc) ? RWY_EXIT_USAGE : RWY_EXIT_FAIL;
    }
    if (rwy_canvas_close(&cv, err, sizeof err) != 0) {
        rwy_error(cmd, "%s: %s", o.output, err);
        rwy_outfile_abort(&out);
        return RWY_EXIT_FAIL;
    }
    if (rwy_outfile_commit(&out, err, sizeof err) != 0) {
        rwy_error(cmd, "-o %s", err);
        return RWY_EXIT_FAIL;
    }
    return RWY_EXIT_OK;
}
