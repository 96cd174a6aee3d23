/* test_render.c: the renderer's parts against known answers.
 *
 *  - contours on analytic fields: a plane's level line lies on the plane's
 *    line (1e-12); a cone's is a circle of the right radius (within the
 *    interpolation error bound h^2 / (8 r) + 1e-12, h the grid step); the
 *    filled region and the lines come from the same polygons (region area
 *    + area inside the line = grid area, to 1e-9); a saddle is split by
 *    its centre value, lines and fills alike (areas by hand: 0.25, 3.75);
 *    missing data end lines;
 *  - nice ticks and tick labels; viridis' ends and rising lightness;
 *  - every output decodes: PNG read back with libpng at the asked size and
 *    resolution, PDF with its header, trailer and one page, SVG with
 *    balanced tags;
 *  - reference images (tests/data/ref_*.png, pinned fonts) within a
 *    tolerance: mean absolute difference < 1.5 / 255 and fewer than 0.5%
 *    of pixels off by more than 64; on failure a difference image is
 *    written next to the test.  RWYCAP_UPDATE_REFS=1 rewrites them.
 */
#define _GNU_SOURCE
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../render/colormap.h"
#include "../render/contour.h"
#include "../render/figure.h"
#include "../src/rng.h"
#include "testlib.h"

/* ---- contours ------------------------------------------------------------ */

typedef struct field_buf {
    double x[201], y[201], *z;
    rwy_field f;
} field_buf;

static void make_field(field_buf *b, size_t n, double lo, double hi,
                       double (*fn)(double, double))
{
    b->z = malloc(n * n * sizeof *b->z);
    for (size_t i = 0; i < n; i++)
        b->x[i] = b->y[i] = lo + (hi - lo) * (double)i / (double)(n - 1);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            b->z[j * n + i] = fn(b->x[i], b->y[j]);
    b->f = (rwy_field){ n, n, b->x, b->y, b->z };
}

static double plane(double x, double y) { return 2 * x + 3 * y - 1; }
static double cone(double x, double y) { return sqrt(x * x + y * y); }

static double shoelace(const rwy_polyline *p)
{
    double a = 0;
    for (size_t k = 0; k < p->n; k++) {
        size_t m = (k + 1) % p->n;
        a += 0.5 * (p->xy[2 * k] * p->xy[2 * m + 1] - p->xy[2 * m] * p->xy[2 * k + 1]);
    }
    return a;
}

static void test_plane(void)
{
    field_buf b;
    make_field(&b, 21, 0, 1, plane);
    rwy_contour c;
    CHECK(rwy_contour_lines(&b.f, 1.0, &c) == 0, "contour of a plane");
    CHECK(c.n == 1 && !c.v[0].closed, "plane: %zu lines, want one open line", c.n);
    double worst = 0;
    for (size_t k = 0; c.n && k < c.v[0].n; k++)
        worst = fmax(worst, fabs(plane(c.v[0].xy[2 * k], c.v[0].xy[2 * k + 1]) - 1));
    CHECK(worst < 1e-12, "plane: points off the line by %g", worst);
    /* {2x + 3y - 1 >= 1} in the unit square: the trapezoid above y = (2 - 2x)/3 */
    double want = 1 - (2.0 / 3 + 0) / 2;   /* area below the line: (2/3 + 0)/2 */
    double area = rwy_contour_region_area(&b.f, 1.0);
    CHECK(fabs(area - want) < 1e-12, "plane: region area %.15g, want %.15g", area, want);
    rwy_contour_free(&c);
    free(b.z);
}

static void test_cone(void)
{
    field_buf b;
    size_t n = 81;
    double h = 2.0 / (double)(n - 1), r = 0.6;
    make_field(&b, n, -1, 1, cone);
    rwy_contour c;
    CHECK(rwy_contour_lines(&b.f, r, &c) == 0, "contour of a cone");
    CHECK(c.n == 1 && c.v[0].closed, "cone: %zu lines, want one closed loop", c.n);
    double worst = 0;
    for (size_t k = 0; c.n && k < c.v[0].n; k++)
        worst = fmax(worst, fabs(hypot(c.v[0].xy[2 * k], c.v[0].xy[2 * k + 1]) - r));
    double bound = h * h / (8 * r) + 1e-12;
    CHECK(worst < bound, "cone: radius off by %g, bound %g", worst, bound);
    /* the line runs with the high side (outside) on its left: clockwise */
    double inside = c.n ? -shoelace(&c.v[0]) : 0;
    CHECK(fabs(inside - M_PI * r * r) < 2 * M_PI * r * bound,
          "cone: area inside %g, pi r^2 %g", inside, M_PI * r * r);
    double region = rwy_contour_region_area(&b.f, r);
    CHECK(fabs(region + inside - 4) < 1e-9, "fills and lines disagree: %.12g + %.12g",
          region, inside);
    rwy_contour_free(&c);
    /* a hole of missing data cuts the loop into an open line */
    b.z[(n / 2) * n + (size_t)(n / 2 + r / h)] = NAN;
    CHECK(rwy_contour_lines(&b.f, r, &c) == 0 && c.n == 1 && !c.v[0].closed,
          "cone with a hole: %zu lines, closed %d", c.n, c.n ? c.v[0].closed : -1);
    rwy_contour_free(&c);
    free(b.z);
}

static void test_saddle(void)
{
    /* z = x y on the corners of [-1, 1]^2: one cell, centre value 0 */
    static const double x[2] = { -1, 1 }, y[2] = { -1, 1 }, z[4] = { 1, -1, -1, 1 };
    rwy_field f = { 2, 2, x, y, z };
    rwy_contour c;
    /* above the centre: the high corners (+,+) and (-,-) are apart */
    rwy_contour_lines(&f, 0.5, &c);
    bool apart = c.n == 2;
    for (size_t i = 0; apart && i < c.n; i++) {
        double sx = c.v[i].xy[0] + c.v[i].xy[2], sy = c.v[i].xy[1] + c.v[i].xy[3];
        apart = sx * sy > 0;   /* each line in quadrant I or III */
    }
    CHECK(apart, "saddle at 0.5: lines should cut off the corners (+,+), (-,-)");
    CHECK(fabs(rwy_contour_region_area(&f, 0.5) - 0.25) < 1e-12,
          "saddle at 0.5: region %g, want two triangles of 0.125",
          rwy_contour_region_area(&f, 0.5));
    rwy_contour_free(&c);
    /* below the centre: the high corners are joined through it */
    rwy_contour_lines(&f, -0.5, &c);
    bool joined = c.n == 2;
    for (size_t i = 0; joined && i < c.n; i++) {
        double sx = c.v[i].xy[0] + c.v[i].xy[2], sy = c.v[i].xy[1] + c.v[i].xy[3];
        joined = sx * sy < 0;  /* each line in quadrant II or IV */
    }
    CHECK(joined, "saddle at -0.5: lines should cut off the corners (+,-), (-,+)");
    CHECK(fabs(rwy_contour_region_area(&f, -0.5) - 3.75) < 1e-12,
          "saddle at -0.5: region %g, want 4 - 0.25", rwy_contour_region_area(&f, -0.5));
    rwy_contour_free(&c);
}

/* ---- ticks and colours ------------------------------------------------------ */

static void expect_ticks(double lo, double hi, int target, double first,
                         double step, int count)
{
    double t[32], s;
    int n = rwy_nice_ticks(lo, hi, target, t, 32, &s);
    CHECK(n == count && fabs(t[0] - first) < 1e-12 && fabs(s - step) < 1e-12,
          "ticks of [%g, %g]: %d from %g by %g; want %d from %g by %g", lo, hi, n,
          n ? t[0] : NAN, s, count, first, step);
}

static void test_ticks(void)
{
    expect_ticks(0, 56.25, 6, 0, 10, 6);
    expect_ticks(0, 1, 6, 0, 0.2, 6);
    expect_ticks(3.7, 8.1, 5, 4, 1, 5);
    expect_ticks(0, 2400, 12, 0, 200, 13);
    expect_ticks(-1.3, 2.2, 6, -1, 0.5, 7);
    char b[32];
    rwy_tick_label(0.25, 0.05, b, sizeof b);
    CHECK(strcmp(b, "0.25") == 0, "label '%s'", b);
    rwy_tick_label(40, 10, b, sizeof b);
    CHECK(strcmp(b, "40") == 0, "label '%s'", b);
    rwy_tick_label(-1, 0.5, b, sizeof b);
    CHECK(strcmp(b, "\xe2\x88\x92" "1.0") == 0, "minus sign: '%s'", b);
}

static void test_viridis(void)
{
    rwy_rgb a = rwy_viridis(0), z = rwy_viridis(1);
    CHECK(fabs(a.r - 0.267004) < 1e-9 && fabs(a.b - 0.329415) < 1e-9, "viridis(0)");
    CHECK(fabs(z.r - 0.993248) < 1e-9 && fabs(z.g - 0.906157) < 1e-9, "viridis(1)");
    double prev = -1;
    bool rising = true;
    for (int i = 0; i <= 200; i++) {
        rwy_rgb c = rwy_viridis(i / 200.0);
        double lum = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
        rising &= lum > prev;
        prev = lum;
    }
    CHECK(rising, "viridis lightness does not rise steadily");
}

/* ---- outputs -------------------------------------------------------------- */

static int render_to(const char *fig, rwy_out_format fmt, int w, int h, double dpi,
                     const char *path, const rwy_fig_opts *o)
{
    FILE *f = fopen(path, "wb");
    rwy_canvas cv;
    char err[256];
    if (!f || rwy_canvas_open(&cv, fmt, w, h, dpi, f, err, sizeof err) != 0) {
        if (f)
            fclose(f);
        return -1;
    }
    int rc = rwy_figure_find(fig)->draw(&cv, o, err, sizeof err);
    if (rc != 0) {
        fprintf(stderr, "%s: %s\n", fig, err);
        rwy_canvas_discard(&cv);
    } else {
        rc = rwy_canvas_close(&cv, err, sizeof err);
    }
    fclose(f);
    return rc;
}

typedef struct image {
    png_uint_32 w, h;
    unsigned char *rgb;
    png_uint_32 ppm;
} image;

static int read_png(const char *path, image *im)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return -1;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    im->w = png_get_image_width(png, info);
    im->h = png_get_image_height(png, info);
    png_uint_32 rx = 0, ry = 0;
    int unit = 0;
    png_get_pHYs(png, info, &rx, &ry, &unit);
    im->ppm = unit == PNG_RESOLUTION_METER ? rx : 0;
    png_set_strip_alpha(png);
    png_set_expand(png);
    png_read_update_info(png, info);
    im->rgb = malloc((size_t)im->w * im->h * 3);
    for (png_uint_32 y = 0; y < im->h; y++)
        png_read_row(png, im->rgb + (size_t)y * im->w * 3, NULL);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
    return 0;
}

static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)len + 1);
    *n = fread(b, 1, (size_t)len, f);
    b[*n] = '\0';
    fclose(f);
    return b;
}

/* Balanced tags: every <name ...> closed by </name> in order. */
static bool xml_balanced(const char *s)
{
    char stack[64][32];
    int depth = 0;
    for (const char *p = strchr(s, '<'); p; p = strchr(p + 1, '<')) {
        if (p[1] == '?' || p[1] == '!')
            continue;
        const char *end = strchr(p, '>');
        if (!end)
            return false;
        bool closing = p[1] == '/', self = end[-1] == '/';
        const char *name = p + 1 + closing;
        size_t len = strcspn(name, " \t\r\n/>");
        if (len == 0 || len >= 32)
            return false;
        if (closing) {
            if (depth == 0 || strncmp(stack[depth - 1], name, len) != 0 ||
                stack[depth - 1][len] != '\0')
                return false;
            depth--;
        } else if (!self) {
            if (depth == 64)
                return false;
            memcpy(stack[depth], name, len);
            stack[depth++][len] = '\0';
        }
    }
    return depth == 0;
}

static void test_outputs(void)
{
    rwy_fig_opts o;
    rwy_fig_opts_default(&o);
    image im = { 0 };
    CHECK(render_to("uncertainty", RWY_OUT_PNG, 640, 300, 120, "test_render_u.png",
                    &o) == 0, "render PNG");
    CHECK(read_png("test_render_u.png", &im) == 0 && im.w == 640 && im.h == 300,
          "PNG decodes at %ux%u, want 640x300", im.w, im.h);
    CHECK(im.ppm == (png_uint_32)(120 / 0.0254 + 0.5), "PNG resolution %u ppm", im.ppm);
    free(im.rgb);
    size_t n;
    CHECK(render_to("link", RWY_OUT_PDF, 640, 300, 120, "test_render_l.pdf", &o) == 0,
          "render PDF");
    char *pdf = slurp("test_render_l.pdf", &n);
    /* count "/Type /Page" but not "/Type /Pages" in the raw bytes */
    int pages = 0;
    for (const char *p = pdf, *end = pdf ? pdf + n : NULL;
         p && (p = memmem(p, (size_t)(end - p), "/Type /Page", 11)) != NULL; p++)
        pages += p + 11 < end && p[11] != 's';
    CHECK(pdf && strncmp(pdf, "%PDF-1.", 7) == 0, "PDF header");
    CHECK(pdf && n > 6 && strstr(pdf + n - 7, "%%EOF"), "PDF trailer");
    CHECK(pages == 1, "PDF has %d pages, want 1", pages);
    free(pdf);
    CHECK(render_to("uncertainty", RWY_OUT_SVG, 640, 300, 120, "test_render_u.svg",
                    &o) == 0, "render SVG");
    char *svg = slurp("test_render_u.svg", &n);
    CHECK(svg && strncmp(svg, "<?xml", 5) == 0 && strstr(svg, "<svg") &&
              strstr(svg, "width=\"384pt\"") && xml_balanced(svg),
          "SVG is not well-formed or not 384 pt wide");
    free(svg);
    /* the same figure twice: the same bytes */
    render_to("link", RWY_OUT_PDF, 640, 300, 120, "test_render_l2.pdf", &o);
    size_t n2;
    char *a = slurp("test_render_l.pdf", &n), *b = slurp("test_render_l2.pdf", &n2);
    CHECK(a && b && n == n2 && memcmp(a, b, n) == 0, "PDF output is not reproducible");
    free(a);
    free(b);
    remove("test_render_u.png");
    remove("test_render_l.pdf");
    remove("test_render_l2.pdf");
    remove("test_render_u.svg");
}

/* ---- reference images ---------------------------------------------------------- */

/* A cells table of an analytic surface, for a reference contour figure. */
static void write_cells_table(const char *path)
{
    FILE *f = fopen(path, "w");
    fputs("mode,pa,beta_si_lo,beta_si_hi,beta_dw_lo,beta_dw_hi,beta_si_mean,"
          "beta_dw_mean,throughput_n,throughput_mean,throughput_sd,throughput_ci95,"
          "immediate_n,immediate_mean,immediate_sd,immediate_ci95,hold_n,hold_mean,"
          "hold_sd,hold_ci95,theory_throughput\n", f);
    for (int m = 0; m < 2; m++)
        for (int i = 0; i < 28; i++)
            for (int j = 0; j < 28; j++) {
                double si = 2 * i + 1, dw = 2 * j + 1;
                double thr = fmin(48, si + dw * (m ? 0.9 : 0.7));
                fprintf(f, "%s,1,%d,%d,%d,%d,%g,%g,10,%g,1,0.5,10,0.5,0.1,0.05,10,"
                        "100,10,5,%g\n", m ? "datalink" : "voice", 2 * i, 2 * i + 2,
                        2 * j, 2 * j + 2, si, dw, thr, thr);
            }
    fclose(f);
}

/* The grid of a cells table by hand-worked values: node (i, j) holds the
 * bin's mean, the outer nodes the nearest bin's, and transposing puts
 * beta_SI across (the paper's orientation) with the same values. */
static void test_grid_orientation(void)
{
    write_cells_table("test_render_cells.csv");
    rwy_fig_opts o;
    rwy_fig_opts_default(&o);
    o.input = "test_render_cells.csv";
    rwy_cells c;
    double tsep;
    bool ideal;
    char err[512];
    CHECK(rwy_fig_cells(&o, false, &c, &tsep, &ideal, err, sizeof err) == 0, "cells: %s", err);
    rwy_grid g;
    CHECK(rwy_fig_grid(&c, RWY_MODE_VOICE, 1, RWY_METRIC_THROUGHPUT, 0, &g, err, sizeof err)
          == 0, "grid: %s", err);
    /* 28 x 28 bins of 2, plus the outer edges: x = beta_DW 0, 1, 3, ..., 55, 56 */
    CHECK(g.f.nx == 30 && g.f.ny == 30 && g.x[0] == 0 && g.x[1] == 1 && g.x[29] == 56,
          "grid: %zu x %zu nodes, x %g %g .. %g", g.f.nx, g.f.ny, g.x[0], g.x[1], g.x[29]);
    /* the bin si [4, 6), dw [10, 12): throughput min(48, 5 + 11 x 0.7) = 12.7 */
    double v = g.z[3 * g.f.nx + 6];
    CHECK(fabs(v - 12.7) < 1e-12, "grid (dw 11, si 5) = %g, want 12.7", v);
    CHECK(fabs(g.z[0] - fmin(48, 1 + 0.7)) < 1e-12, "outer corner takes its bin: %g", g.z[0]);
    CHECK(rwy_grid_transpose(&g, err, sizeof err) == 0, "transpose");
    v = g.z[6 * g.f.nx + 3];
    CHECK(fabs(v - 12.7) < 1e-12 && g.x[3] == 5 && g.y[6] == 11,
          "transposed: (si %g, dw %g) = %g, want (5, 11) = 12.7", g.x[3], g.y[6], v);
    rwy_grid_free(&g);
    rwy_cells_free(&c);
    remove("test_render_cells.csv");
}

/* Renders fig and compares it with tests/data/ref_NAME.png; expect says
 * whether they should match (false: a negative control that must be told
 * apart). */
static void compare_reference(const char *name, const char *fig, const rwy_fig_opts *o,
                              int w, int h, bool expect)
{
    const char *srcdir = getenv("srcdir") ? getenv("srcdir") : ".";
    char out[256], ref[512], diff[256];
    snprintf(out, sizeof out, "test_render_%s.png", name);
    snprintf(ref, sizeof ref, "%s/tests/data/ref_%s.png", srcdir, name);
    snprintf(diff, sizeof diff, "test_render_%s.diff.png", name);
    CHECK(render_to(fig, RWY_OUT_PNG, w, h, 100, out, o) == 0, "render %s", name);
    if (getenv("RWYCAP_UPDATE_REFS") && expect) {
        rename(out, ref);
        printf("wrote %s\n", ref);
        return;
    }
    image a = { 0 }, b = { 0 };
    if (read_png(out, &a) != 0 || read_png(ref, &b) != 0) {
        CHECK(0, "%s: cannot read %s or its reference %s (RWYCAP_UPDATE_REFS=1 "
              "writes references)", name, out, ref);
        free(a.rgb);
        free(b.rgb);
        return;
    }
    if (a.w != b.w || a.h != b.h) {
        CHECK(0, "%s: %ux%u against a %ux%u reference", name, a.w, a.h, b.w, b.h);
        free(a.rgb);
        free(b.rgb);
        return;
    }
    size_t np = (size_t)a.w * a.h, far = 0;
    double sum = 0;
    unsigned char *d = malloc(np * 3);
    for (size_t i = 0; i < np; i++) {
        int m = 0;
        for (int k = 0; k < 3; k++) {
            int e = abs(a.rgb[3 * i + k] - b.rgb[3 * i + k]);
            sum += e;
            m = e > m ? e : m;
        }
        far += m > 64;
        /* the difference image: red where they differ, grey reference elsewhere */
        unsigned char g = (unsigned char)(b.rgb[3 * i + 1] / 3 + 170);
        d[3 * i] = m > 16 ? 255 : g;
        d[3 * i + 1] = m > 16 ? 0 : g;
        d[3 * i + 2] = m > 16 ? 0 : g;
    }
    double mean = sum / (double)(np * 3);
    bool ok = mean < 1.5 && (double)far < 0.005 * (double)np;
    printf("reference %s%s: mean difference %.3f / 255, %zu pixels off by > 64\n",
           name, expect ? "" : " (negative control)", mean, far);
    if (!expect) {
        CHECK(!ok, "%s: a different figure passed for its reference", name);
        remove(out);
        free(d);
        free(a.rgb);
        free(b.rgb);
        return;
    }
    if (!ok) {
        FILE *f = fopen(diff, "wb");
        png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
        png_infop info = png_create_info_struct(png);
        if (f && !setjmp(png_jmpbuf(png))) {
            png_init_io(png, f);
            png_set_IHDR(png, info, a.w, a.h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                         PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
            png_write_info(png, info);
            for (png_uint_32 y = 0; y < a.h; y++)
                png_write_row(png, d + (size_t)y * a.w * 3);
            png_write_end(png, info);
        }
        png_destroy_write_struct(&png, &info);
        if (f)
            fclose(f);
    }
    CHECK(ok, "%s differs from its reference (mean %.3f, %zu pixels far); see %s",
          name, mean, far, diff);
    if (ok)
        remove(out);
    free(d);
    free(a.rgb);
    free(b.rgb);
}

static void test_references(void)
{
    rwy_fig_opts o;
    rwy_fig_opts_default(&o);
    compare_reference("uncertainty", "uncertainty", &o, 800, 330, true);
    o.p.pa = 0.8;
    compare_reference("link", "link", &o, 800, 350, true);
    /* another link realisation must not pass for this one */
    o.seed = 2;
    compare_reference("link", "link", &o, 800, 350, false);
    o.seed = 1;
    rwy_fig_opts_default(&o);
    write_cells_table("test_render_cells.csv");
    o.input = "test_render_cells.csv";
    o.pa[0] = 1;
    o.n_pa = 1;
    compare_reference("contours", "contours", &o, 760, 420, true);
    remove("test_render_cells.csv");
}

int main(void)
{
    rwy_lib_init();
    test_plane();
    test_cone();
    test_saddle();
    test_ticks();
    test_viridis();
    test_outputs();
    test_grid_orientation();
    test_references();
    return tl_done();
}
