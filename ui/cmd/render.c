/* render.c: `rwycap render FIGURE`, the paper's figures as PNG, PDF or
 * SVG. */
#include <math.h>
#include <string.h>

#include "../../render/figure.h"
#include "../cli/figfile.h"
#include "../commands.h"
#include "atc.h"

/* --runway and --airport: render draws in one runway's frame, so a
 * second one is refused, not quietly taken instead of the first.  The
 * option's field is r alone (RUNWAY_AT), so its default reads back. */
typedef struct render_runway {
    atc_runway r;          /* first: the option's bytes */
    unsigned given;
} render_runway;
#define RUNWAY_AT .offset = offsetof(render_opts, runway), .size = sizeof(atc_runway)

typedef struct render_opts {
    rwy_fig_opts f;
    render_runway runway;
    const char *output;
    const char *layout;     /* --layout FILE: the text boxes as JSON */
    rwy_out_format format;
    unsigned width, height;
    double dpi;
} render_opts;

_Static_assert(RWY_OUT_PNG == 0 && RWY_OUT_PDF == 1 && RWY_OUT_SVG == 2,
               "the format words follow the enum");
_Static_assert(RWY_METRIC_THROUGHPUT == 0 && RWY_METRIC_IMMEDIATE == 1 &&
               RWY_METRIC_HOLDING == 2, "the metric words follow the enum");

static int parse_levels(void *field, const char *a, char *err, size_t n)
{
    double v[3];
    size_t k;
    if (rwy_parse_list(a, v, 3, &k, err, n) != 0 || k != 3 || !(v[1] > v[0]) ||
        !(v[2] > 0) || (v[1] - v[0]) / v[2] > 60) {
        snprintf(err, n, "'%s' is not LO,HI,STEP with LO < HI, STEP > 0 and at "
                 "most 60 levels", a);
        return -1;
    }
    memcpy(field, v, sizeof v);
    return 0;
}

static const char synopsis[] =
    "Draws a figure of the paper with Cairo and Pango: PNG, PDF or SVG.";

static int runway_take(render_runway *r, int rc, const atc_runway *w, char *err,
                       size_t errlen)
{
    if (rc != 0)
        return rc;
    if (r->given++) {
        snprintf(err, errlen, "one runway only (a figure is drawn in one runway's frame); "
                 "--runway or --airport was given already");
        return -1;
    }
    r->r = *w;
    return 0;
}

static int parse_runway(void *field, const char *arg, char *err, size_t errlen)
{
    atc_runway w;
    return runway_take(field, atc_opt_parse_runway(&w, arg, err, errlen), &w, err, errlen);
}

static int parse_airport(void *field, const char *arg, char *err, size_t errlen)
{
    atc_runway w;
    return runway_take(field, atc_opt_parse_airport_runway(&w, arg, err, errlen), &w, err,
                       errlen);
}

static void format_runway(const void *field, char *buf, size_t n)
{
    atc_opt_format_runway(&((const render_runway *)field)->r, buf, n);
}

static const rwy_opt render_options[] = {
    { .name = "output", .short_name = 'o', .kind = RWY_OPT_PATH,
      RWY_AT(render_opts, output), .arg = "FILE", .io = RWY_IO_OUT,
      .def = "FIGURE.png, or the --format's extension",
      .help = "write the figure to FILE, '-' for standard output" },
    { .name = "layout", .kind = RWY_OPT_PATH, RWY_AT(render_opts, layout), .arg = "FILE",
      .io = RWY_IO_OUT,
      .help = "also write where every text went, as JSON: {\"width\", \"height\", "
              "\"items\": [{\"kind\", \"text\", \"box\": [x0, y0, x1, y1]}]} in "
              "pixels of the PNG" },
    { .name = "format", .kind = RWY_OPT_ENUM, RWY_AT(render_opts, format),
      .words = RWY_WORDS("png", "pdf", "svg"),
      .def = "from FILE's extension, else png", .help = "output format" },
    { .name = "width", .kind = RWY_OPT_UINT, RWY_AT(render_opts, width), .arg = "PX",
      .min = 16, .max = 20000, .def = "the figure's own",
      .help = "width in pixels at --dpi" },
    { .name = "height", .kind = RWY_OPT_UINT, RWY_AT(render_opts, height), .arg = "PX",
      .min = 16, .max = 20000, .def = "the figure's own, scaled with --width",
      .help = "height in pixels" },
    { .name = "dpi", .kind = RWY_OPT_REAL, RWY_AT(render_opts, dpi), .arg = "N",
      .range = { 10, 2400 }, .help = "pixels per inch: fixes the page size of PDF and SVG" },
    { .name = "input", .kind = RWY_OPT_PATH, RWY_AT(render_opts, f.input), .arg = "FILE",
      .io = RWY_IO_IN | RWY_IO_FILE_ONLY,
      .help = "data figures: a sweep CSV, or a table of rwycap analyze" },
    { .name = "metric", .kind = RWY_OPT_ENUM, RWY_AT(render_opts, f.metric),
      .words = RWY_WORDS("throughput", "immediate", "holding"),
      .help = "contours and curves: the metric" },
    { .name = "pa", .kind = RWY_OPT_LIST, RWY_LIST_AT(render_opts, f.pa, f.n_pa),
      .arg = "LIST", .key = "pa", .distinct = true, .def = "1,0.8,0.6 (link: 0.8)",
      .help = "data figures: P_A of the panels' rows; link: its first value" },
    { .name = "bin", .kind = RWY_OPT_REAL, RWY_AT(render_opts, f.bin), .arg = "W",
      .range = { 0.25, 28 }, .def = "2 /h, 1 aircraft; capacity-delay 4 /h",
      .help = "bin width in beta when analysing a sweep, per hour, or in aircraft "
              "for an atc sweep; capacity-delay: of demand" },
    { .name = "bands", .kind = RWY_OPT_LIST, RWY_LIST_AT(render_opts, f.bands, f.n_bands),
      .arg = "LIST", .min_n = 2, .ascending = true, .what = "band edges",
      .help = "curves and slope: beta_SI band edges" },
    { .name = "swap-axes", .kind = RWY_OPT_FLAG, RWY_AT(render_opts, f.swap_axes),
      .help = "contours and validation: beta_DW across and beta_SI up (the paper, and "
              "the default, has beta_SI across)" },
    { .name = "smooth", .kind = RWY_OPT_REAL, RWY_AT(render_opts, f.smooth), .arg = "S",
      .range = { 0, 20 },
      .help = "contours and validation: Gaussian kernel width in beta, per hour, 0 "
              "for none" },
    { .name = "levels", .kind = RWY_OPT_CUSTOM, RWY_AT(render_opts, f.levels),
      .arg = "LO,HI,STEP", .parse = parse_levels, .def = "nice steps over the data",
      .help = "contours: the levels" },
    { .name = "ci-mask", .kind = RWY_OPT_REAL, RWY_AT(render_opts, f.ci_mask), .arg = "SHARE",
      .range = { 0, 1 }, .def = "0, none",
      .help = "contours and delta: hatch the bins whose mean's 95% confidence half-width "
              "exceeds SHARE of the colour scale (0.05: 5%), and those of one sample" },
    { .name = "against", .kind = RWY_OPT_ENUM, RWY_AT(render_opts, f.against),
      .words = RWY_WORDS("pa1", "voice"),
      .help = "delta: each panel against the same mode at P_A = 1 (pa1), or datalink "
              "against voice at the same P_A (voice)" },
    { .name = "mix", .kind = RWY_OPT_REAL, RWY_AT(render_opts, f.mix), .arg = "SHARE",
      .range = { 0, 1 },
      .help = "capacity-delay: the downwind share of demand, beta_DW / (beta_SI + "
              "beta_DW), that the curves follow" },
    { .name = "mix-width", .kind = RWY_OPT_REAL, RWY_AT(render_opts, f.mix_tol), .arg = "W",
      .range = { 0.001, 0.5 },
      .help = "capacity-delay: samples within +-W of --mix make the curves" },
    { .name = "trace", .kind = RWY_OPT_PATH, RWY_AT(render_opts, f.trace), .arg = "FILE",
      .io = RWY_IO_IN | RWY_IO_FILE_ONLY, .def = "a run of the model with these parameters",
      .help = "schematic and timeline: aircraft from a trace of rwycap run" },
    { .name = "at", .kind = RWY_OPT_REAL, RWY_AT(render_opts, f.at), .arg = "T",
      .range = { 0, 1e9 }, .unit = "s", .help = "schematic: the instant shown" },
    { .name = "window", .kind = RWY_OPT_REAL, RWY_AT(render_opts, f.window), .arg = "S",
      .range = { 5, 3600 }, .unit = "s", .def = "link 90 s, timeline 600 s",
      .help = "link: seconds shown; timeline: the width of a throughput bin" },
    { .name = "tracks", .kind = RWY_OPT_PATH, RWY_AT(render_opts, f.tracks), .arg = "FILE",
      .io = RWY_IO_IN | RWY_IO_FILE_ONLY,
      .help = "atc-tracks: the demonstrations; atc-entry: the original tracks" },
    { .name = "runway", .kind = RWY_OPT_CUSTOM, RUNWAY_AT,
      .arg = "LAT,LON,ELEV,COURSE", .parse = parse_runway, .format = format_runway,
      .help = "atc figures: the runway whose frame the tracks are drawn in (final "
              "downwards), as for atc train" },
    { .name = "airport", .kind = RWY_OPT_CUSTOM, RUNWAY_AT,
      .arg = "LAT,LON,ELEV", .parse = parse_airport, .def = "none",
      .help = "atc figures: a runway threshold whose course is inferred from the tracks" },
    { .name = "instants", .kind = RWY_OPT_LIST,
      RWY_LIST_AT(render_opts, f.instants, f.n_instants), .arg = "LIST",
      .range = { 0, 1e10 }, .unit = "s", .def = "one panel of whole tracks",
      .help = "atc-tracks: a panel per instant, seconds, up to 16" },
    { .name = "font", .kind = RWY_OPT_REAL, RWY_AT(render_opts, f.font), .arg = "PT",
      .range = { 4, 30 }, .unit = "pt", .help = "base font size" },
};

static const char *const render_excluded[] = { "pa", "reps", NULL };

static void render_init(void *opts, rwy_setup *s)
{
    render_opts *o = opts;
    rwy_fig_opts_default(&o->f);
    o->runway = (render_runway){ .r = o->f.runway };
    o->dpi = 200;
}

/* The table of figures after the synopsis. */
static void list_figures(FILE *f)
{
    fprintf(f, "\nFigures:\n");
    for (size_t i = 0; i < rwy_n_figures; i++)
        rwy_help_item(f, rwy_figures[i].name, 15, rwy_figures[i].summary);
}

/* The output's format: --format, else the file's extension, else png. */
static int pick_format(const rwy_call *c, render_opts *o, const rwy_figure *fig,
                       char *defname, size_t n)
{
    bool given = rwy_parsed_given(c->parsed, "format");
    bool named = o->output && strcmp(o->output, "-") != 0;
    rwy_out_format ext;
    bool has_ext = named && rwy_out_format_parse(o->output, &ext) == 0;
    if (!given && named && !has_ext) {
        rwy_error(c->name, "-o %s: no .png, .pdf or .svg extension; give --format",
                  o->output);
        return RWY_EXIT_USAGE;
    }
    if (given && has_ext && ext != o->format) {
        rwy_error(c->name, "--format %s: -o %s says %s; give one or make them agree",
                  rwy_out_format_name(o->format), o->output, rwy_out_format_name(ext));
        return RWY_EXIT_USAGE;
    }
    if (!given)
        o->format = has_ext ? ext : RWY_OUT_PNG;
    if (!o->output) {
        snprintf(defname, n, "%s.%s", fig->name, rwy_out_format_name(o->format));
        o->output = defname;
    }
    return RWY_EXIT_OK;
}

/* What goes before err so that it names what the user gave: "--input "
 * when err begins with the file of --input (the readers name the file,
 * not the option; the atc figures name both), likewise --tracks and
 * --trace; "--input FILE: " for a refusal of what the input holds that
 * names neither; else "".  buf holds the latter. */
static const char *input_option(const rwy_fig_opts *f, int rc, const char *err, char *buf,
                                size_t n)
{
    const struct { const char *path, *opt; } files[] = {
        { f->input, "--input " }, { f->tracks, "--tracks " }, { f->trace, "--trace " },
    };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        size_t len = files[i].path ? strlen(files[i].path) : 0;
        if (len && strncmp(err, files[i].path, len) == 0 && err[len] == ':')
            return files[i].opt;
    }
    if (rc == RWY_EINPUT && f->input && err[0] != '-') {
        snprintf(buf, n, "--input %s: ", f->input);
        return buf;
    }
    return "";
}

static bool option_given(void *parsed, const char *name)
{
    return rwy_parsed_given((const rwy_parsed *)parsed, name);
}

static int render_exec(const rwy_call *c)
{
    render_opts *o = c->opts;
    o->f.runway = o->runway.r;
    const rwy_figure *fig = rwy_figure_find(c->operands[0]);
    if (!fig) {
        rwy_error(c->name, "'%s' is not a figure; see 'rwycap %s --help'", c->operands[0],
                  c->name);
        return RWY_EXIT_USAGE;
    }
    o->f.p = c->s->p;
    o->f.seed = c->s->seed;
    o->f.engine = c->s->engine;
    o->f.bin_given = rwy_parsed_given(c->parsed, "bin");
    o->f.levels_given = rwy_parsed_given(c->parsed, "levels");
    o->f.horizon_given = rwy_parsed_given(c->parsed, "horizon");
    rwy_figure_defaults(fig, &o->f, option_given, (void *)c->parsed);
    char defname[64];
    int status = pick_format(c, o, fig, defname, sizeof defname);
    if (status != RWY_EXIT_OK)
        return status;
    if (fig->needs_input && !o->f.input) {
        rwy_error(c->name, "%s: needs --input FILE (%s)", fig->name,
                  fig->input ? fig->input : "a sweep CSV or a table of rwycap analyze");
        return RWY_EXIT_USAGE;
    }
    rwy_figfile ff = { .path = o->output, .opt = "-o", .format = o->format,
                       .layout_path = o->layout, .layout_opt = "--layout",
                       .dpi = o->dpi };
    ff.width = o->width ? (int)o->width : fig->width;
    ff.height = o->height ? (int)o->height
              : o->width  ? (int)lround((double)fig->height * o->width / fig->width)
                          : fig->height;
    char err[RWY_ERRLEN];
    int rc = rwy_figfile_write(&ff, fig, &o->f, err, sizeof err);
    if (rc != 0) {
        char pre[RWY_ERRLEN];
        rwy_error(c->name, "%s%s", input_option(&o->f, rc, err, pre, sizeof pre), err);
        return rwy_exit_of(rc);
    }
    return RWY_EXIT_OK;
}

const rwy_cmd rwy_cmd_render_entry = {
    .name = "render", .exec = render_exec,
    .summary = "the paper's figures as PNG, PDF or SVG (Cairo, Pango)",
    .synopsis = synopsis, RWY_CMD_OPTIONS(render_options, render_opts, render_init),
    .synopsis_more = list_figures, .operands = "FIGURE", .operands_noun = "figure",
    .min_operands = 1, .max_operands = 1, .scenario = true,
    .excluded = render_excluded,
};
