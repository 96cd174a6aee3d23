/* targets.c: the fuzz targets (targets.h): each parser fed arbitrary
 * bytes the way the program feeds it a file or an option's value. */
#include "targets.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../../render/canvas.h"
#include "../../render/figure.h"
#include "../../src/analyze.h"
#include "../../src/atc/model.h"
#include "../../src/atc/track.h"
#include "../../src/rng.h"
#include "../../src/sweep_csv.h"
#include "../../src/tables.h"
#include "../../src/trace.h"
#include "../../ui/cli/cli.h"
#include "../../ui/cli/command.h"
#include "../../ui/cli/opt.h"
#include "../../ui/cli/setup.h"
#include "../../ui/cmd/atc.h"
#include "../../ui/commands.h"

/* ---- shared ---------------------------------------------------------------- */

/* What main() does before any command, and no messages: once. */
static void setup_once(void)
{
    static bool done;
    if (done)
        return;
    rwy_lib_init();
    rwy_error_silence(true);
    done = true;
}

/* A private file holding the bytes; the caller removes it with
 * tmp_remove(). */
typedef struct tmp_file {
    char path[4096];
} tmp_file;

/* 0 with the file written, or -1 (no file is left then). */
static int tmp_write(tmp_file *t, const uint8_t *data, size_t size)
{
    const char *dir = getenv("TMPDIR");
    if (!dir || !*dir)
        dir = "/tmp";
    if ((size_t)snprintf(t->path, sizeof t->path, "%s/rwycap-fuzz-XXXXXX", dir) >=
        sizeof t->path)
        return -1;
    int fd = mkstemp(t->path);
    if (fd < 0)
        return -1;
    size_t done = 0;
    while (done < size) {
        ssize_t w = write(fd, data + done, size - done);
        if (w <= 0)
            break;
        done += (size_t)w;
    }
    if (close(fd) != 0 || done < size) {
        unlink(t->path);
        return -1;
    }
    return 0;
}

static void tmp_remove(tmp_file *t)
{
    unlink(t->path);
}

/* The bytes as a temporary file, given to fn. */
static int with_file(const uint8_t *data, size_t size, int (*fn)(const char *path))
{
    tmp_file t;
    if (tmp_write(&t, data, size) != 0)
        return 0;
    fn(t.path);
    tmp_remove(&t);
    return 0;
}

#define BYTES_TARGET(name)                                                   \
    int fuzz_##name(const uint8_t *data, size_t size)                        \
    {                                                                        \
        return with_file(data, size, fuzz_file_##name);                      \
    }

/* ---- the file readers ------------------------------------------------------ */

int fuzz_file_ini(const char *path)
{
    setup_once();
    rwy_setup *s = malloc(sizeof *s);
    if (!s)
        return 0;
    rwy_setup_default(s);
    /* as --config does, then the checks of a whole scenario */
    if (rwy_setup_read_ini(s, "fuzz", path) == RWY_EXIT_OK) {
        rwy_setup_parse sp = { .s = s, .cmd = "fuzz" };
        rwy_parse_hooks h = rwy_setup_hooks(&sp);
        h.finish(h.ctx);
    }
    free(s);
    return 0;
}

/* What ui/cmd/analyze.c computes from the rows: the surfaces' edges and
 * cells, the curves' cells in the default bands, the slopes, the
 * validation. */
static void analyze_samples(const rwy_samples *s)
{
    static const double bands[] = { 0, 10, 20, 30, 40, 50, 56.25 };
    char err[512];
    double bin = s->counts ? 1 : 2;   /* analyze's default for counts */
    double *edges = NULL;
    size_t ne;
    rwy_cells surf = { 0 }, curves = { 0 };
    rwy_slopes slopes = { 0 };
    if (rwy_analyze_edges(s, bin, &edges, &ne) != 0)
        return;
    if (rwy_analyze_cells(s, edges, ne, bin, 1, &surf, err, sizeof err) == 0 &&
        rwy_analyze_cells(s, bands, sizeof bands / sizeof bands[0], bin, 1, &curves,
                          err, sizeof err) == 0 &&
        rwy_analyze_slopes(&curves, &slopes, err, sizeof err) == 0) {
        double rms, max;
        rwy_analyze_validation(&surf, &rms, &max);
    }
    free(edges);
    rwy_cells_free(&surf);
    rwy_cells_free(&curves);
    rwy_slopes_free(&slopes);
}

int fuzz_file_sweep_csv(const char *path)
{
    setup_once();
    rwy_samples s = { .tsep = 64 };
    char err[512] = "";
    if (rwy_samples_read(&s, path, err, sizeof err) == 0 && s.n > 0)
        analyze_samples(&s);
    rwy_samples_free(&s);
    return 0;
}

int fuzz_file_cells(const char *path)
{
    setup_once();
    rwy_cells c = { 0 };
    char err[512] = "";
    if (rwy_cells_read(path, &c, err, sizeof err) == 0)
        rwy_cells_free(&c);
    return 0;
}

int fuzz_file_slopes(const char *path)
{
    setup_once();
    rwy_slopes s = { 0 };
    char err[512] = "";
    if (rwy_slopes_read(path, &s, err, sizeof err) == 0)
        rwy_slopes_free(&s);
    return 0;
}

int fuzz_file_trace(const char *path)
{
    setup_once();
    rwy_trace tr = { 0 };
    char err[512] = "";
    if (rwy_trace_read(path, &tr, err, sizeof err) == 0)
        rwy_trace_free(&tr);
    return 0;
}

int fuzz_file_tracks(const char *path)
{
    setup_once();
    /* as atc_source_load() (ui/cmd/atc.c) with the default --cut (derived),
     * the default runway and one whose course is inferred */
    atc_track_source src;
    atc_source_default(&src);
    atc_prep_opts po;
    atc_prep_default(&po);
    for (int strict = 0; strict <= 1; strict++) {
        atc_tracks tr;
        atc_read_report rep;
        char err[512] = "";
        if (atc_tracks_read(path, src.runways.v[0].thr, strict, &tr, &rep, err, sizeof err) != 0)
            continue;
        atc_prep_report prep;
        atc_runway rw = src.runways.v[0];
        if (strict)
            rw.course = NAN;
        atc_tracks_prepare(&tr, &rw, 1, &po, &prep, err, sizeof err);
        atc_tracks_free(&tr);
    }
    return 0;
}

int fuzz_file_model(const char *path)
{
    setup_once();
    atc_model m;
    char err[512] = "";
    if (atc_model_read(path, &m, err, sizeof err) == 0)
        atc_model_free(&m);
    return 0;
}

/* ---- the figures ------------------------------------------------------------- */

/* Draws fig with o on a 64x48 PNG written to out, as rwy_figfile_write()
 * (ui/cli/figfile.c) does; the result does not matter. */
static void draw_tiny(const rwy_figure *fig, const rwy_fig_opts *o, FILE *out)
{
    rwy_canvas cv;
    char err[512] = "";
    if (rwy_canvas_open(&cv, RWY_OUT_PNG, 64, 48, 96, out, err, sizeof err) != 0)
        return;
    if (rwy_figure_draw(fig, &cv, o, err, sizeof err) != 0) {
        rwy_canvas_discard(&cv);
        return;
    }
    rwy_canvas_close(&cv, err, sizeof err);
}

int fuzz_file_figure_input(const char *path)
{
    setup_once();
    FILE *out = fopen("/dev/null", "w");
    if (!out)
        return 0;
    for (size_t i = 0; i < rwy_n_figures; i++) {
        const rwy_figure *fig = &rwy_figures[i];
        rwy_fig_opts o;
        rwy_fig_opts_default(&o);
        if (fig->needs_input) {
            o.input = path;
            draw_tiny(fig, &o, out);
            /* the atc figures read --tracks with the same reader, and
             * draw both sets */
            if (strncmp(fig->name, "atc-", 4) == 0) {
                o.tracks = path;
                draw_tiny(fig, &o, out);
            }
        } else if (strcmp(fig->name, "schematic") == 0) {
            /* the one model figure that reads a file: --trace */
            o.trace = path;
            draw_tiny(fig, &o, out);
        }
    }
    fclose(out);
    return 0;
}

/* ---- resume ---------------------------------------------------------------- */

/* `rwycap sweep --resume` on the file, with the settings the corpus's
 * files were written with (tests/fuzz/corpus/resume/); a file that passes
 * is completed, a refused one left alone. */
static int resume_file(const char *path)
{
    char out[4200];
    snprintf(out, sizeof out, "%s", path);
    char *argv[] = { (char *)"rwycap", (char *)"sweep", (char *)"--samples", (char *)"2",
                     (char *)"--horizon", (char *)"600", (char *)"--pa", (char *)"1,0.5",
                     (char *)"--threads", (char *)"1", (char *)"--quiet", (char *)"-o", out,
                     (char *)"--resume", NULL };
    rwy_cmd_main(rwy_commands, rwy_n_commands, (int)(sizeof argv / sizeof argv[0]) - 1,
                 argv);
    return 0;
}

int fuzz_resume(const uint8_t *data, size_t size)
{
    setup_once();
    return with_file(data, size, resume_file);
}

BYTES_TARGET(ini)
BYTES_TARGET(sweep_csv)
BYTES_TARGET(cells)
BYTES_TARGET(slopes)
BYTES_TARGET(trace)
BYTES_TARGET(tracks)
BYTES_TARGET(model)
BYTES_TARGET(figure_input)

/* ---- option values ------------------------------------------------------------- */

/* Gives value to every option of opts (groups flattened: their options'
 * fields at the group's offset), each over base. */
static void set_all(const rwy_opt *opts, size_t n, size_t offset, void *base,
                    const char *value)
{
    for (size_t i = 0; i < n; i++) {
        if (opts[i].kind == RWY_OPT_GROUP) {
            set_all(opts[i].group->opts, opts[i].group->n, offset + opts[i].offset,
                    base, value);
            continue;
        }
        rwy_opt o = opts[i];
        o.offset += offset;
        if (o.counted)
            o.count_offset += offset;
        char err[512];
        rwy_opt_set(&o, base, value, err, sizeof err);
    }
}

/* The bytes as a C string: up to the first NUL, at most 4096 bytes. */
static char *value_of(const uint8_t *data, size_t size)
{
    size_t n = size < 4096 ? size : 4096;
    char *v = malloc(n + 1);
    if (!v)
        return NULL;
    memcpy(v, data, n);
    v[n] = '\0';
    return v;
}

int fuzz_options(const uint8_t *data, size_t size)
{
    setup_once();
    char *value = value_of(data, size);
    rwy_setup *s = malloc(sizeof *s);
    rwy_opt *keys = calloc(RWY_MAX_KEYS, sizeof *keys);
    if (!value || !s || !keys)
        goto out;
    /* each command's options struct as rwy_cmd_run() makes it */
    for (size_t c = 0; c < rwy_n_commands; c++) {
        const rwy_cmd *cmd = rwy_commands[c];
        if (!cmd->exec)
            continue;   /* a group: no options of its own */
        void *opts = calloc(1, cmd->opts_size ? cmd->opts_size : 1);
        if (!opts)
            break;
        rwy_setup_default(s);
        if (cmd->init)
            cmd->init(opts, s);
        set_all(cmd->opts, cmd->n_opts, 0, opts, value);
        free(opts);
    }
    /* every scenario key over a setup */
    rwy_setup_default(s);
    rwy_optset set = rwy_setup_optset(s, NULL, keys);
    set_all(set.opts, set.n, 0, set.base, value);
out:
    free(keys);
    free(s);
    free(value);
    return 0;
}

/* ---- the table ------------------------------------------------------------------- */

#define FILE_TARGET(name) { #name, fuzz_##name, fuzz_file_##name }
const fuzz_target fuzz_targets[] = {
    FILE_TARGET(ini),
    FILE_TARGET(sweep_csv),
    FILE_TARGET(cells),
    FILE_TARGET(slopes),
    FILE_TARGET(trace),
    FILE_TARGET(tracks),
    FILE_TARGET(model),
    FILE_TARGET(figure_input),
    { "options", fuzz_options, NULL },
    /* not a reader of any file: it writes the file it reads */
    { "resume", fuzz_resume, NULL },
};
const size_t fuzz_n_targets = sizeof fuzz_targets / sizeof fuzz_targets[0];

const fuzz_target *fuzz_target_find(const char *name)
{
    for (size_t i = 0; i < fuzz_n_targets; i++)
        if (strcmp(fuzz_targets[i].name, name) == 0)
            return &fuzz_targets[i];
    return NULL;
}
