/* tui.c: `rwycap tui`, the live terminal view (ui/tui/). */
#include <stdio.h>
#include <unistd.h>

#include "../commands.h"
#include "../tui/tui.h"

static int parse_size(void *field, const char *a, char *err, size_t n)
{
    tui_size *sz = field;
    int cols, rows;
    char tail;
    if (sscanf(a, "%dx%d%c", &cols, &rows, &tail) != 2 || cols < 40 || rows < 10 ||
        cols > 1000 || rows > 500) {
        snprintf(err, n, "'%s' is not COLSxROWS between 40x10 and 1000x500", a);
        return -1;
    }
    *sz = (tui_size){ cols, rows };
    return 0;
}

static void format_size(const void *field, char *buf, size_t n)
{
    const tui_size *sz = field;
    snprintf(buf, n, "%dx%d", sz->cols, sz->rows);
}

static const char synopsis[] =
    "The live view: the merging simulation runs in front of you while you\n"
    "turn the paper's knobs (arrival rates, P_A, tau_msg, eta, latency) and\n"
    "watch capacity respond.";

static const rwy_opt tui_options[] = {
    { .name = "speed", .kind = RWY_OPT_REAL, RWY_AT(tui_opts, speed), .arg = "X",
      .range = { 0.1, 10000 }, .unit = "x real time",
      .help = "simulated seconds per real second" },
    { .name = "paused", .kind = RWY_OPT_FLAG, RWY_AT(tui_opts, paused),
      .help = "start paused" },
    { .name = "no-estimate", .kind = RWY_OPT_FLAG, RWY_AT(tui_opts, no_estimate),
      .help = "run no background replications for the estimate panel" },
    { .name = "frames", .kind = RWY_OPT_UINT, RWY_AT(tui_opts, frames), .arg = "N",
      .min = 1, .max = 1000000, .def = "",
      .help = "headless: draw N frames (1/20 s each) on a virtual terminal, then exit" },
    { .name = "estimate-per-frame", .kind = RWY_OPT_UINT, RWY_AT(tui_opts, est_per_frame),
      .arg = "N", .min = 0, .max = 1000,
      .help = "headless: each frame takes exactly N of the estimate's replications, "
              "waiting for them, so the screen is the same on any machine; 0: as they "
              "come" },
    { .name = "keys", .kind = RWY_OPT_CUSTOM, RWY_AT(tui_opts, keys), .arg = "KEYS",
      .parse = tui_keys_parse, .def = "",
      .help = "headless: keys to press, one a frame; {up} {down} {left} {right} "
              "{enter} {esc} {space} {resize} name the others" },
    { .name = "size", .kind = RWY_OPT_CUSTOM, RWY_AT(tui_opts, size), .arg = "COLSxROWS",
      .parse = parse_size, .format = format_size,
      .help = "headless: the virtual terminal's size" },
    { .name = "dump", .kind = RWY_OPT_PATH, RWY_AT(tui_opts, dump), .arg = "FILE",
      .io = RWY_IO_OUT | RWY_IO_FILE_ONLY,
      .help = "headless: write the last screen's text to FILE" },
};

/* The view's horizon is open: it runs until the person quits. */
static const char *const tui_excluded[] = { "reps", "horizon", NULL };

static void tui_init(void *opts, rwy_setup *s)
{
    *(tui_opts *)opts = (tui_opts){ .speed = 30, .size = { 120, 40 }, .est_per_frame = 5 };
    /* the event engine: the same distribution as the step engine, far
     * faster (--engine step shows every evaluation's message attempt) */
    s->engine = RWY_ENGINE_EVENT;
}

/* The key table after the synopsis, so --help lists every key. */
static void list_keys(FILE *f)
{
    fprintf(f, "\nKeys:\n");
    tui_keys_help(f);
}

static int tui_exec(const rwy_call *c)
{
    const tui_opts *o = c->opts;
    bool headless = o->frames > 0;
    if (!headless && (o->keys || o->dump)) {
        rwy_error(c->name, "--keys and --dump go with --frames N");
        return RWY_EXIT_USAGE;
    }
    if (!headless && (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))) {
        rwy_error(c->name, "needs a terminal (or --frames N for a headless run)");
        return RWY_EXIT_USAGE;
    }
    return tui_main(c->name, o, c->s);
}

const rwy_cmd rwy_cmd_tui_entry = {
    .name = "tui", .exec = tui_exec,
    .summary = "the live view: turn the knobs while the simulation runs",
    .synopsis = synopsis, RWY_CMD_OPTIONS(tui_options, tui_opts, tui_init),
    .synopsis_more = list_keys, .scenario = true, .excluded = tui_excluded,
};
