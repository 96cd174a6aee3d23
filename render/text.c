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
