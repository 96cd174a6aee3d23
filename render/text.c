/* text.c: Pango layouts with pinned fonts. */
#include "text.h"

#include <math.h>
#include <pango/pangocairo.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* <sub> and <sup> as spans of explicit size and rise: Pango's own follow
 * the font's subscript metrics, which vary between versions and fonts. */
static char *expand_scripts(const char *markup, double size)
{
    char sub[96], sup[96];
    int small = (int)lround(0.72 * size * PANGO_SCALE);
    snprintf(sub, sizeof sub, "<span size=\"%d\" rise=\"%d\">", small,
             (int)lround(-0.22 * size * PANGO_SCALE));
    snprintf(sup, sizeof sup, "<span size=\"%d\" rise=\"%d\">", small,
             (int)lround(0.42 * size * PANGO_SCALE));
    size_t cap = strlen(markup) * 8 + 1;
    char *out = malloc(cap);
    if (!out)
        return NULL;
    size_t n = 0;
    for (const char *p = markup; *p;) {
        const char *rep = NULL;
        size_t skip = 0;
        if (strncmp(p, "<sub>", 5) == 0)
            rep = sub, skip = 5;
        else if (strncmp(p, "<sup>", 5) == 0)
            rep = sup, skip = 5;
        else if (strncmp(p, "</sub>", 6) == 0 || strncmp(p, "</sup>", 6) == 0)
            rep = "</span>", skip = 6;
        if (rep) {
            size_t l = strlen(rep);
            if (n + l + 1 > cap)
                break;
            memcpy(out + n, rep, l);
            n += l;
            p += skip;
        } else {
            if (n + 2 > cap)
                break;
            out[n++] = *p++;
        }
    }
    out[n] = '\0';
    return out;
}

static PangoLayout *layout_for(cairo_t *cr, const char *markup, double size)
{
    PangoLayout *l = pango_cairo_create_layout(cr);
    PangoContext *ctx = pango_layout_get_context(l);
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    pango_cairo_context_set_font_options(ctx, fo);
    cairo_font_options_destroy(fo);
    /* Pango's sizes are in points at 96 "dpi" of the context; our unit is
     * the point, so resolution 72 makes 1 pt of text 1 unit. */
    pango_cairo_context_set_resolution(ctx, 72);
    pango_layout_context_changed(l);
    PangoFontDescription *fd = pango_font_description_from_string(RWY_FONT);
    pango_font_description_set_size(fd, (gint)lround(size * PANGO_SCALE));
    pango_layout_set_font_description(l, fd);
    pango_font_description_free(fd);
    char *m = expand_scripts(markup, size);
    pango_layout_set_markup(l, m ? m : markup, -1);
    free(m);
    return l;
}

void rwy_text_extent(cairo_t *cr, const char *markup, double size, double *w,
                     double *h)
{
    PangoLayout *l = layout_for(cr, markup, size);
    int pw, ph;
    pango_layout_get_size(l, &pw, &ph);
    *w = (double)pw / PANGO_SCALE;
    *h = (double)ph / PANGO_SCALE;
    g_object_unref(l);
}

/* The text's box on the page, for a layout attached to cr: the corners
 * of its logical rectangle (ox, oy, w, h in the text's own frame) in
 * device space. */
static void record_box(cairo_t *cr, PangoLayout *l, rwy_text_kind kind, double ox,
                       double oy, double w, double h)
{
    rwy_layout *lay = rwy_layout_of(cr);
    if (!lay)
        return;
    double box[4] = { INFINITY, INFINITY, -INFINITY, -INFINITY };
    for (int k = 0; k < 4; k++) {
        double x = ox + (k & 1 ? w : 0), y = oy + (k & 2 ? h : 0);
        cairo_user_to_device(cr, &x, &y);
        box[0] = fmin(box[0], x);
        box[1] = fmin(box[1], y);
        box[2] = fmax(box[2], x);
        box[3] = fmax(box[3], y);
    }
    rwy_layout_add(lay, kind, pango_layout_get_text(l), box);
}

void rwy_text(cairo_t *cr, rwy_text_kind kind, const char *markup, double size, double x,
              double y, double halign, double valign, double angle)
{
    PangoLayout *l = layout_for(cr, markup, size);
    int pw, ph;
    pango_layout_get_size(l, &pw, &ph);
    double w = (double)pw / PANGO_SCALE, h = (double)ph / PANGO_SCALE;
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -angle * M_PI / 180);
    cairo_move_to(cr, -halign * w, -valign * h);
    pango_cairo_show_layout(cr, l);
    record_box(cr, l, kind, -halign * w, -valign * h, w, h);
    cairo_restore(cr);
    g_object_unref(l);
}

/* A layout of markup no wider than max_w [pt]: at size if it fits, else
 * shrunk towards min_size, else wrapped at min_size.  *used gets the
 * size. */
static PangoLayout *fitted_layout(cairo_t *cr, const char *markup, double size,
                                  double min_size, double max_w, double halign, double *used)
{
    PangoLayout *l = layout_for(cr, markup, size);
    int pw, ph;
    pango_layout_get_size(l, &pw, &ph);
    double w = (double)pw / PANGO_SCALE;
    *used = size;
    if (w <= max_w || max_w <= 0)
        return l;
    g_object_unref(l);
    double s = fmax(min_size, size * max_w / w);
    *used = s;
    l = layout_for(cr, markup, s);
    pango_layout_get_size(l, &pw, &ph);
    if ((double)pw / PANGO_SCALE > max_w) {
        pango_layout_set_width(l, (int)(max_w * PANGO_SCALE));
        pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
        pango_layout_set_alignment(l, halign < 0.25 ? PANGO_ALIGN_LEFT
                                      : halign > 0.75 ? PANGO_ALIGN_RIGHT
                                                      : PANGO_ALIGN_CENTER);
    }
    return l;
}

void rwy_text_fit_extent(cairo_t *cr, const char *markup, double size, double min_size,
                         double max_w, double *w, double *h)
{
    double used;
    PangoLayout *l = fitted_layout(cr, markup, size, min_size, max_w, 0.5, &used);
    PangoRectangle ink, log;
    pango_layout_get_extents(l, &ink, &log);
    *w = (double)log.width / PANGO_SCALE;
    *h = (double)log.height / PANGO_SCALE;
    g_object_unref(l);
}

double rwy_text_fit(cairo_t *cr, rwy_text_kind kind, const char *markup, double size,
                    double min_size, double x, double y, double halign, double valign,
                    double max_w)
{
    double used;
    PangoLayout *l = fitted_layout(cr, markup, size, min_size, max_w, halign, &used);
    PangoRectangle ink, log;
    pango_layout_get_extents(l, &ink, &log);
    double lw = (double)log.width / PANGO_SCALE, lh = (double)log.height / PANGO_SCALE;
    double lx = (double)log.x / PANGO_SCALE;
    /* a wrapped layout is max_w wide, its lines aligned within it */
    double ox = x - halign * lw - lx, oy = y - valign * lh;
    cairo_move_to(cr, ox, oy);
    pango_cairo_show_layout(cr, l);
    rwy_layout *lay = rwy_layout_of(cr);
    if (lay) {
        /* one item a line */
        const char *text = pango_layout_get_text(l);
        PangoLayoutIter *it = pango_layout_get_iter(l);
        do {
            PangoLayoutLine *line = pango_layout_iter_get_line_readonly(it);
            PangoRectangle r;
            pango_layout_iter_get_line_extents(it, NULL, &r);
            double bx[4] = { ox + (double)r.x / PANGO_SCALE, oy + (double)r.y / PANGO_SCALE,
                             ox + (double)(r.x + r.width) / PANGO_SCALE,
                             oy + (double)(r.y + r.height) / PANGO_SCALE };
            double d[4];
            for (int k = 0; k < 2; k++) {
                double px = bx[2 * k], py = bx[2 * k + 1];
                cairo_user_to_device(cr, &px, &py);
                d[2 * k] = px;
                d[2 * k + 1] = py;
            }
            double box[4] = { fmin(d[0], d[2]), fmin(d[1], d[3]), fmax(d[0], d[2]),
                              fmax(d[1], d[3]) };
            char *piece = g_strndup(text + line->start_index, (gsize)line->length);
            g_strstrip(piece);
            if (piece[0])
                rwy_layout_add(lay, kind, piece, box);
            g_free(piece);
        } while (pango_layout_iter_next_line(it));
        pango_layout_iter_free(it);
    }
    g_object_unref(l);
    return lh;
}

double rwy_text_fit_size(cairo_t *cr, const char *markup, double size, double min_size,
                         double max_w)
{
    double used;
    PangoLayout *l = fitted_layout(cr, markup, size, min_size, max_w, 0.5, &used);
    g_object_unref(l);
    return used;
}
