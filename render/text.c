/* text.c: Pango layouts with pinned fonts. */
#include "text.h"

#include <math.h>
#include <pango/pangocairo.h>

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
    pango_layout_set_markup(l, markup, -1);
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

void rwy_text(cairo_t *cr, const char *markup, double size, double x, double y,
              double halign, double valign, double angle)
{
    PangoLayout *l = layout_for(cr, markup, size);
    int pw, ph;
    pango_layout_get_size(l, &pw, &ph);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -angle * M_PI / 180);
    cairo_move_to(cr, -halign * pw / PANGO_SCALE, -valign * ph / PANGO_SCALE);
    pango_cairo_show_layout(cr, l);
    cairo_restore(cr);
    g_object_unref(l);
}
