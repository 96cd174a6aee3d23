/* layout.c: the record of a figure's text boxes. */
#include "layout.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const cairo_user_data_key_t layout_key;

const char *rwy_text_kind_name(rwy_text_kind k)
{
    static const char *const names[RWY_N_TEXT_KINDS] = {
        [RWY_TEXT_TITLE] = "title",
        [RWY_TEXT_LABEL] = "label",
        [RWY_TEXT_TICK] = "tick",
        [RWY_TEXT_LEGEND] = "legend",
        [RWY_TEXT_CONTOUR_LABEL] = "contour-label",
        [RWY_TEXT_ANNOTATION] = "annotation",
        [RWY_TEXT_COLORBAR] = "colorbar",
    };
    return k < RWY_N_TEXT_KINDS ? names[k] : "text";
}

void rwy_layout_init(rwy_layout *l, double px_per_device)
{
    *l = (rwy_layout){ .px_per_device = px_per_device > 0 ? px_per_device : 1 };
}

void rwy_layout_free(rwy_layout *l)
{
    for (size_t i = 0; i < l->n; i++)
        free(l->v[i].text);
    free(l->v);
    *l = (rwy_layout){ 0 };
}

int rwy_layout_attach(cairo_t *cr, rwy_layout *l)
{
    return cairo_set_user_data(cr, &layout_key, l, NULL) == CAIRO_STATUS_SUCCESS ? 0 : -1;
}

rwy_layout *rwy_layout_of(cairo_t *cr)
{
    return cairo_get_user_data(cr, &layout_key);
}

void rwy_layout_add(rwy_layout *l, rwy_text_kind kind, const char *text,
                    const double box[4])
{
    if (l->failed)
        return;
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 64;
        rwy_layout_item *v = realloc(l->v, cap * sizeof *v);
        if (!v) {
            l->failed = true;
            return;
        }
        l->v = v;
        l->cap = cap;
    }
    char *t = strdup(text);
    if (!t) {
        l->failed = true;
        return;
    }
    rwy_layout_item *it = &l->v[l->n++];
    it->kind = kind;
    it->text = t;
    for (int k = 0; k < 4; k++)
        it->box[k] = box[k] * l->px_per_device;
}

/* s as a JSON string. */
static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\')
            fprintf(f, "\\%c", *p);
        else if (*p < 0x20)
            fprintf(f, "\\u%04x", *p);
        else
            fputc(*p, f);
    }
    fputc('"', f);
}

int rwy_layout_write_json(const rwy_layout *l, int width_px, int height_px, FILE *f)
{
    fprintf(f, "{\"width\": %d, \"height\": %d, \"items\": [", width_px, height_px);
    for (size_t i = 0; i < l->n; i++) {
        const rwy_layout_item *it = &l->v[i];
        fprintf(f, "%s\n  {\"kind\": \"%s\", \"text\": ", i ? "," : "",
                rwy_text_kind_name(it->kind));
        json_string(f, it->text);
        fprintf(f, ", \"box\": [%.1f, %.1f, %.1f, %.1f]}", it->box[0], it->box[1],
                it->box[2], it->box[3]);
    }
    fputs(l->n ? "\n]}\n" : "]}\n", f);
    return ferror(f) ? -1 : 0;
}

bool rwy_boxes_overlap(const double a[4], const double b[4], double slack)
{
    return fmin(a[2], b[2]) - fmax(a[0], b[0]) > slack &&
           fmin(a[3], b[3]) - fmax(a[1], b[1]) > slack;
}
