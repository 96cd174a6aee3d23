/* test_layout.c: every figure of rwycap render at 600 px (the narrowest
 * page it promises), one journal column (700 px), a slide's width
 * (1600 px) and 3000 px, in PNG, with its layout recorded
 * (render/layout.h), and the options that change a layout (--ci-mask,
 * --swap-axes, delta --against voice) at 700 and 1600 px:
 *  - every text box lies inside the page;
 *  - no two text boxes overlap (by more than half a pixel either way);
 *  - no ink on the outermost pixels (nothing runs off the page).
 * The data come from the program itself (a small sweep, an ideal sweep,
 * a trace, the atc demonstrations, a model, its evaluation and a sweep of
 * it), made through the command table in a private directory.
 * `test_layout FIGURE [WIDTH]` checks one, and prints its items. */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../render/canvas.h"
#include "../render/figure.h"
#include "../render/layout.h"
#include "../src/rng.h"
#include "../ui/cli/cli.h"
#include "../ui/cli/command.h"
#include "../ui/commands.h"
#include "testlib.h"

static char dir[400];

static const char *in_dir(const char *name)
{
    static char buf[8][600];
    static int k;
    k = (k + 1) % 8;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

/* Runs one command line of the program; its exit status. */
static int run(const char *line)
{
    char copy[4200], *argv[64];
    int argc = 0;
    snprintf(copy, sizeof copy, "rwycap %s", line);
    for (char *t = strtok(copy, " "); t && argc < 63; t = strtok(NULL, " "))
        argv[argc++] = t;
    argv[argc] = NULL;
    return rwy_cmd_main(rwy_commands, rwy_n_commands, argc, argv);
}

/* Runs the command line fmt with every %1$s the directory. */
static int run_in(const char *line)
{
    char cmd[4096];
    size_t n = 0;
    for (const char *p = line; *p && n + sizeof dir + 2 < sizeof cmd; p++) {
        if (*p == '@') {
            n += (size_t)snprintf(cmd + n, sizeof cmd - n, "%s", dir);
            continue;
        }
        cmd[n++] = *p;
    }
    cmd[n] = '\0';
    return run(cmd);
}

static int make_inputs(void)
{
    static const char *const steps[] = {
        "sweep --samples 600 --quiet -o @/s.csv",
        "sweep --samples 600 --ideal --quiet -o @/ideal.csv",
        "run --reps 1 --trace @/trace.csv -o /dev/null",
        "atc demo --flights 12 --seed 3 -o @/demo.csv",
        "atc train --tracks @/demo.csv --epochs 1 --expansions 20000 -q -o @/m.csv",
        "atc eval -m @/m.csv --tracks @/demo.csv --format csv --plans @/plans.csv "
        "-o @/eval.csv",
        "atc sweep -m @/m.csv --tracks @/demo.csv --si 6 --dw 6 --pa 1 --reps 1 "
        "--flown @/flown.csv -o @/atc.csv",
    };
    for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++)
        if (run_in(steps[i]) != 0) {
            printf("  failed: %s\n", steps[i]);
            return -1;
        }
    return 0;
}

/* The inputs a figure is drawn from, as `make figures` gives them. */
static void inputs_for(const rwy_figure *fig, rwy_fig_opts *o)
{
    if (strcmp(fig->name, "validation") == 0)
        o->input = in_dir("ideal.csv");
    else if (strcmp(fig->name, "atc-tracks") == 0) {
        o->input = in_dir("plans.csv");
        o->tracks = in_dir("demo.csv");
    } else if (strcmp(fig->name, "atc-entry") == 0) {
        o->input = in_dir("flown.csv");
        o->tracks = in_dir("demo.csv");
    } else if (strcmp(fig->name, "atc-groups") == 0)
        o->input = in_dir("eval.csv");
    else if (strcmp(fig->name, "schematic") == 0 || strcmp(fig->name, "timeline") == 0)
        o->trace = in_dir("trace.csv");
    else if (fig->needs_input)
        o->input = in_dir("s.csv");
}

/* Whether any pixel of the outermost ring is not white. */
static int border_ink(cairo_surface_t *s, int *where_x, int *where_y)
{
    cairo_surface_flush(s);
    const unsigned char *d = cairo_image_surface_get_data(s);
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            if (y != 0 && y != h - 1 && x != 0 && x != w - 1)
                continue;
            uint32_t p = *(const uint32_t *)(const void *)(d + (size_t)y * stride + 4 * x);
            if ((p & 0xffffff) != 0xffffff) {
                *where_x = x;
                *where_y = y;
                return 1;
            }
        }
    return 0;
}

/* Options beyond a figure's defaults that change its layout. */
static void hatched(rwy_fig_opts *o)
{
    o->ci_mask = 0.05;
}
static void against_voice(rwy_fig_opts *o)
{
    o->against = RWY_DELTA_VOICE;
    o->metric = RWY_METRIC_HOLDING;
    o->ci_mask = 0.1;
}
static void swapped(rwy_fig_opts *o)
{
    o->swap_axes = true;
    o->metric = RWY_METRIC_IMMEDIATE;
}
static void fleet(rwy_fig_opts *o)
{
    char err[128];
    rwy_param_key_set(&o->p, rwy_param_key_find("fleet-si"), "small=0.1,large=0.6,heavy=0.3",
                      err, sizeof err);
    o->p.fleet_dw = o->p.fleet_si;
    o->trace = NULL;   /* a run of the model with the fleet */
    o->p.lambda_dw = 40;
    o->at = 2400;
}
static const struct variant {
    const char *figure, *what;
    void (*set)(rwy_fig_opts *o);
} variants[] = {
    { .figure = "contours", .what = "--ci-mask 0.05", .set = hatched },
    { .figure = "contours", .what = "--swap-axes --metric immediate", .set = swapped },
    { .figure = "delta", .what = "--against voice --metric holding --ci-mask 0.1",
      .set = against_voice },
    { .figure = "schematic", .what = "--fleet small=0.1,large=0.6,heavy=0.3", .set = fleet },
};

static void check_figure(const rwy_figure *fig, int width, bool verbose,
                         const struct variant *v)
{
    rwy_fig_opts o;
    rwy_fig_opts_default(&o);
    rwy_figure_defaults(fig, &o, NULL, NULL);
    inputs_for(fig, &o);
    if (v)
        v->set(&o);
    char name[160];
    snprintf(name, sizeof name, "%s%s%s", fig->name, v ? " " : "", v ? v->what : "");
    int height = (int)((double)fig->height * width / fig->width + 0.5);
    FILE *out = fopen("/dev/null", "w");
    rwy_canvas cv;
    rwy_layout lay;
    char err[RWY_ERRLEN] = "";
    rwy_layout_init(&lay, 1);
    int rc = rwy_canvas_open(&cv, RWY_OUT_PNG, width, height, 200, out, err, sizeof err);
    if (rc == 0) {
        rwy_layout_attach(cv.cr, &lay);
        rc = rwy_figure_draw(fig, &cv, &o, err, sizeof err);
    }
    CHECK(rc == 0, "%s at %d px: drawn (%s)", name, width, err);
    if (rc == 0) {
        int bx = 0, by = 0;
        CHECK(!border_ink(cv.surface, &bx, &by), "%s at %d px: no ink on the outermost "
              "pixels (ink at %d,%d)", name, width, bx, by);
        size_t outside = 0, overlaps = 0;
        for (size_t i = 0; i < lay.n; i++) {
            const rwy_layout_item *a = &lay.v[i];
            if (verbose)
                printf("  %-13s [%7.1f %7.1f %7.1f %7.1f] %s\n", rwy_text_kind_name(a->kind),
                       a->box[0], a->box[1], a->box[2], a->box[3], a->text);
            if (a->box[0] < -0.5 || a->box[1] < -0.5 || a->box[2] > width + 0.5 ||
                a->box[3] > height + 0.5) {
                if (outside++ < 3)
                    printf("  %s at %d px: '%s' [%.1f %.1f %.1f %.1f] leaves the page\n",
                           name, width, a->text, a->box[0], a->box[1], a->box[2],
                           a->box[3]);
            }
            for (size_t j = 0; j < i; j++)
                if (rwy_boxes_overlap(a->box, lay.v[j].box, 0.5) && overlaps++ < 5)
                    printf("  %s at %d px: '%s' overlaps '%s'\n", name, width, a->text,
                           lay.v[j].text);
        }
        CHECK(lay.n > 0 && !lay.failed, "%s at %d px: %zu text items recorded", name,
              width, lay.n);
        CHECK(outside == 0, "%s at %d px: every text inside the page (%zu outside)",
              name, width, outside);
        CHECK(overlaps == 0, "%s at %d px: no two texts overlap (%zu pairs do)", name,
              width, overlaps);
        rwy_layout_attach(cv.cr, NULL);
        rwy_canvas_discard(&cv);
    }
    rwy_layout_free(&lay);
    fclose(out);
}

static void remove_dir(void)
{
    static const char *const files[] = { "s.csv", "ideal.csv", "trace.csv", "demo.csv",
                                          "m.csv", "eval.csv", "plans.csv", "atc.csv",
                                          "flown.csv" };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        unlink(in_dir(files[i]));
    rmdir(dir);
}

int main(int argc, char **argv)
{
    rwy_lib_init();
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/rwycap-layout-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir)) {
        perror("test_layout: mkdtemp");
        return 99;
    }
    int made = make_inputs();
    CHECK(made == 0, "the inputs are made (sweeps, trace, atc demo/train/eval/sweep)");
    if (made == 0) {
        for (size_t i = 0; i < rwy_n_figures; i++) {
            const rwy_figure *fig = &rwy_figures[i];
            if (argc > 1 && strcmp(argv[1], fig->name) != 0)
                continue;
            if (argc > 2) {
                check_figure(fig, atoi(argv[2]), true, NULL);
                continue;
            }
            /* the narrowest page the issue names, one journal column, the
             * figures' own size, and the widest */
            static const int widths[] = { 600, 700, 1600, 3000 };
            for (size_t w = 0; w < sizeof widths / sizeof widths[0]; w++)
                check_figure(fig, widths[w], false, NULL);
        }
        for (size_t i = 0; argc == 1 && i < sizeof variants / sizeof variants[0]; i++) {
            const rwy_figure *fig = rwy_figure_find(variants[i].figure);
            check_figure(fig, 700, false, &variants[i]);
            check_figure(fig, 1600, false, &variants[i]);
        }
    }
    remove_dir();
    return tl_done();
}
