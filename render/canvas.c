/* canvas.c: Cairo surfaces for PNG (through libpng), PDF and SVG. */
#include "canvas.h"

#include <cairo-pdf.h>
#include <errno.h>
#include <cairo-svg.h>
#include <png.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

int rwy_out_format_parse(const char *name, rwy_out_format *f)
{
    static const struct { const char *ext; rwy_out_format f; } t[] = {
        { "png", RWY_OUT_PNG }, { "pdf", RWY_OUT_PDF }, { "svg", RWY_OUT_SVG },
    };
    const char *dot = strrchr(name, '.');
    const char *ext = dot ? dot + 1 : name;
    for (size_t i = 0; i < 3; i++)
        if (strcasecmp(ext, t[i].ext) == 0) {
            *f = t[i].f;
            return 0;
        }
    return RWY_EINVAL;
}

const char *rwy_out_format_name(rwy_out_format f)
{
    return f == RWY_OUT_PDF ? "pdf" : f == RWY_OUT_SVG ? "svg" : "png";
}

static cairo_status_t write_stream(void *closure, const unsigned char *data,
                                   unsigned int length)
{
    rwy_canvas *c = closure;
    errno = 0;
    if (fwrite(data, 1, length, c->out) != length) {
        c->write_error = errno ? errno : EIO;
        return CAIRO_STATUS_WRITE_ERROR;
    }
    return CAIRO_STATUS_SUCCESS;
}

int rwy_canvas_open(rwy_canvas *c, rwy_out_format fmt, int width_px,
                    int height_px, double dpi, FILE *out, char *err,
                    size_t errlen)
{
    *c = (rwy_canvas){ .fmt = fmt, .width_px = width_px, .height_px = height_px,
                       .dpi = dpi, .out = out };
    if (width_px < 16 || height_px < 16 || width_px > 20000 || height_px > 20000)
        return rwy_fail(err, errlen, RWY_EINVAL, "--width/--height: %dx%d pixels; each "
                        "side 16 to 20000", width_px, height_px);
    if (!(dpi >= 10 && dpi <= 2400))
        return rwy_fail(err, errlen, RWY_EINVAL, "--dpi: %g; allowed 10 to 2400", dpi);
    if (fmt == RWY_OUT_PNG && (double)width_px * height_px > RWY_CANVAS_MAX_PIXELS)
        return rwy_fail(err, errlen, RWY_EINVAL, "--width/--height: %dx%d pixels; a PNG "
                        "has at most %g (4 bytes each in memory), PDF and SVG any",
                        width_px, height_px, RWY_CANVAS_MAX_PIXELS);
    c->width = 72.0 * width_px / dpi;
    c->height = 72.0 * height_px / dpi;
    switch (fmt) {
    case RWY_OUT_PNG:
        c->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px,
                                                height_px);
        break;
    case RWY_OUT_PDF:
        c->surface = cairo_pdf_surface_create_for_stream(write_stream, c, c->width,
                                                         c->height);
        if (cairo_surface_status(c->surface) == CAIRO_STATUS_SUCCESS) {
            /* fixed metadata: the same figure gives the same bytes */
            cairo_pdf_surface_set_metadata(c->surface, CAIRO_PDF_METADATA_CREATOR,
                                           "rwycap");
            cairo_pdf_surface_set_metadata(c->surface,
                                           CAIRO_PDF_METADATA_CREATE_DATE,
                                           "2026-01-01T00:00:00Z");
        }
        break;
    case RWY_OUT_SVG:
        c->surface = cairo_svg_surface_create_for_stream(write_stream, c, c->width,
                                                         c->height);
        if (cairo_surface_status(c->surface) == CAIRO_STATUS_SUCCESS)
            cairo_svg_surface_restrict_to_version(c->surface, CAIRO_SVG_VERSION_1_1);
        break;
    }
    cairo_status_t st = cairo_surface_status(c->surface);
    if (st != CAIRO_STATUS_SUCCESS) {
        snprintf(err, errlen, "cairo: %s", cairo_status_to_string(st));
        rwy_canvas_discard(c);
        return RWY_EFAIL;
    }
    c->cr = cairo_create(c->surface);
    if ((st = cairo_status(c->cr)) != CAIRO_STATUS_SUCCESS) {
        snprintf(err, errlen, "cairo: %s", cairo_status_to_string(st));
        rwy_canvas_discard(c);
        return RWY_EFAIL;
    }
    if (fmt == RWY_OUT_PNG)
        cairo_scale(c->cr, dpi / 72.0, dpi / 72.0);
    /* white paper */
    cairo_set_source_rgb(c->cr, 1, 1, 1);
    cairo_paint(c->cr);
    return 0;
}

int rwy_canvas_check(rwy_canvas *c, char *err, size_t errlen)
{
    cairo_status_t st = cairo_status(c->cr);
    if (st == CAIRO_STATUS_SUCCESS)
        st = cairo_surface_status(c->surface);
    if (st != CAIRO_STATUS_SUCCESS)
        return rwy_fail(err, errlen, RWY_EFAIL, "cairo: %s", cairo_status_to_string(st));
    return 0;
}

void rwy_canvas_discard(rwy_canvas *c)
{
    if (c->cr)
        cairo_destroy(c->cr);
    if (c->surface)
        cairo_surface_destroy(c->surface);
    c->cr = NULL;
    c->surface = NULL;
}

/* ---- PNG through libpng ------------------------------------------------- */

typedef struct png_err {
    jmp_buf jb;
    char msg[200];
} png_err;

static void png_fail(png_structp png, png_const_charp msg)
{
    png_err *e = png_get_error_ptr(png);
    snprintf(e->msg, sizeof e->msg, "%s", msg);
    longjmp(e->jb, 1);
}

/* libpng's writer, through the canvas so that a failed write keeps its
 * errno (libpng's own says only "Write Error"). */
static void png_write_data(png_structp png, png_bytep data, size_t length)
{
    rwy_canvas *c = png_get_io_ptr(png);
    errno = 0;
    if (fwrite(data, 1, length, c->out) != length) {
        c->write_error = errno ? errno : EIO;
        png_error(png, "write error");
    }
}

static void png_flush_data(png_structp png)
{
    rwy_canvas *c = png_get_io_ptr(png);
    errno = 0;
    if (fflush(c->out) != 0) {
        c->write_error = errno ? errno : EIO;
        png_error(png, "write error");
    }
}

static void png_warn(png_structp png, png_const_charp msg)
{
}

static int write_png(rwy_canvas *c, char *err, size_t errlen)
{
    cairo_surface_flush(c->surface);
    const unsigned char *data = cairo_image_surface_get_data(c->surface);
    int stride = cairo_image_surface_get_stride(c->surface);
    int w = c->width_px, h = c->height_px;
    unsigned char *row = malloc((size_t)w * 3);
    if (!row || !data) {
        free(row);
        return rwy_fail(err, errlen, RWY_ENOMEM, "png: out of memory");
    }
    static png_err e;   /* static: setjmp must not see it clobbered */
    e.msg[0] = '\0';
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &e,
                                              png_fail, png_warn);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        png_destroy_write_struct(&png, &info);
        free(row);
        return rwy_fail(err, errlen, RWY_ENOMEM, "png: out of memory");
    }
    if (setjmp(e.jb)) {
        png_destroy_write_struct(&png, &info);
        free(row);
        snprintf(err, errlen, "%s", c->write_error ? strerror(c->write_error) : e.msg);
        return c->write_error ? RWY_EIO : RWY_EFAIL;
    }
    png_set_write_fn(png, c, png_write_data, png_flush_data);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_uint_32 ppm = (png_uint_32)(c->dpi / 0.0254 + 0.5);
    png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
    png_write_info(png, info);
    for (int y = 0; y < h; y++) {
        /* RGB24 is a native-endian 32-bit word per pixel: 0x00RRGGBB */
        const uint32_t *src = (const uint32_t *)(const void *)(data + (size_t)y * stride);
        for (int x = 0; x < w; x++) {
            uint32_t p = src[x];
            row[3 * x] = (unsigned char)(p >> 16);
            row[3 * x + 1] = (unsigned char)(p >> 8);
            row[3 * x + 2] = (unsigned char)p;
        }
        png_write_row(png, row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    free(row);
    if (ferror(c->out))
        return rwy_fail(err, errlen, RWY_EIO, "%s", strerror(errno ? errno : EIO));
    return 0;
}

int rwy_canvas_close(rwy_canvas *c, char *err, size_t errlen)
{
    int rc = rwy_canvas_check(c, err, errlen);
    if (rc == 0 && c->fmt == RWY_OUT_PNG)
        rc = write_png(c, err, errlen);
    if (c->cr) {
        cairo_destroy(c->cr);
        c->cr = NULL;
    }
    if (c->surface) {
        /* vector surfaces write their last bytes here */
        cairo_surface_finish(c->surface);
        cairo_status_t st = cairo_surface_status(c->surface);
        if (rc == 0 && (st != CAIRO_STATUS_SUCCESS || c->write_error)) {
            snprintf(err, errlen, "%s", c->write_error ? strerror(c->write_error)
                                                       : cairo_status_to_string(st));
            rc = c->write_error ? RWY_EIO : RWY_EFAIL;
        }
        cairo_surface_destroy(c->surface);
        c->surface = NULL;
    }
    if (rc == 0 && fflush(c->out) != 0)
        rc = rwy_fail(err, errlen, RWY_EIO, "%s", strerror(errno ? errno : EIO));
    return rc;
}
