/* fig_validation.c: the appendix's validation: closed-form throughput
 * contours (solid) against those of an ideal sweep (dashed). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/tables.h"
#include "../src/theory.h"
#include "figure.h"
#include "text.h"

int rwy_fig_validation(rwy_canvas *cv, const rwy_fig_opts *o, char *err,
                       size_t errlen)
{
    rwy_cells c;
    double tsep;
    bool ideal;
    int rc = rwy_fig_cells(o, false, &c, &tsep, &ideal, err, errlen);
    if (rc != 0)
        return rc;
    /* the closed form holds without delays at P_A = 1: only an ideal
     * sweep, or the table `analyze --validation` made of one, compares */
    rwy_table_kind kind;
    bool table_ok = false;
    if (rwy_table_kind_of(o->input, &kind, err, errlen) == 0 && kind == RWY_TABLE_CELLS) {
        FILE *fp = fopen(o->input, "r");
        char first[256] = "";
        if (fp) {
            if (!fgets(first, sizeof first, fp))
                first[0] = '\0';
            fclose(fp);
        }
        table_ok = strstr(first, "# rwycap analyze validation") != NULL;
    }
    if (!ideal && !table_ok) {
        snprintf(err, errlen, "%s: not an --ideal sweep nor a table of analyze "
                 "--validation; the closed form holds without delays at P_A = 1",
                 o->input);
        rwy_cells_free(&c);
        return RWY_EINPUT;
    }
    /* the ideal cells are datalink at P_A 1 */
    rwy_grid g;
    int grc = rwy_fig_grid(&c, RWY_MODE_DATALINK, 1.0, RWY_METRIC_THROUGHPUT, o->smooth,
                           &g, err, errlen);
    if (grc != 0) {
        rwy_cells_free(&c);
        return grc;
    }
    if (g.cells == 0) {
        snprintf(err, errlen, "%s: no datalink cells at P_A 1; validation draws an "
                 "--ideal sweep", o->input);
        rwy_grid_free(&g);
        rwy_cells_free(&c);
        return RWY_EINPUT;
    }
    double top = 3600.0 / tsep;
    enum { N = 225 };
    static double tx[N], ty[N], tz[N * N];
    for (int i = 0; i < N; i++)
        tx[i] = ty[i] = top * (i + 0.5) / N;
    /* a fleet's or occupancy's closed form: the sweep's pairs, tabulated */
    rwy_theory_curve curve = { .plain = true };
    curve.p.tsep = tsep;
    if (c.pairs && (!c.params.tsep || rwy_theory_curve_init(&curve, &c.params) != 0)) {
        snprintf(err, errlen, "%s: %s", o->input, !c.params.tsep
                 ? "a table of a sweep with a fleet, occupancy or wind; draw its validation from "
                   "the sweep, whose header gives them"
                 : "its wake table lacks the triangle inequality: no closed form");
        rwy_grid_free(&g);
        rwy_cells_free(&c);
        return RWY_EINPUT;
    }
    /* beta_SI across (the paper's), or up with --swap-axes */
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
            tz[j * N + i] = o->swap_axes ? rwy_theory_curve_throughput(&curve, ty[j], tx[i])
                                         : rwy_theory_curve_throughput(&curve, tx[i], ty[j]);
    rwy_theory_curve_free(&curve);
    if (!o->swap_axes && (grc = rwy_grid_transpose(&g, err, errlen)) != 0) {
        rwy_grid_free(&g);
        rwy_cells_free(&c);
        return grc;
    }
    rwy_field theory = { N, N, tx, ty, tz };
    double lv[64];
    size_t nl;
    if (o->levels_given) {
        nl = rwy_fig_levels(o, 0, top, lv, 64);
    } else {
        nl = 0;
        for (double v = 5; v < top && nl < 64; v += 5)
            lv[nl++] = v;
    }
    /* rms and max over cells whose samples all were ideal ones */
    rwy_cells ideal_cells = { .v = c.v, .n = 0 };
    for (size_t i = 0; i < c.n; i++)
        if (c.v[i].mode == RWY_MODE_DATALINK && c.v[i].pa == 1 && c.v[i].thr.n >= 5)
            c.v[ideal_cells.n++] = c.v[i];
    double rms, max;
    rwy_analyze_validation(&ideal_cells, &rms, &max);
    if (ideal_cells.n == 0) {
        snprintf(err, errlen, "%s: no datalink cell at P_A 1 holds 5 samples; validation "
                 "needs a larger sweep or a wider --bin", o->input);
        rwy_grid_free(&g);
        rwy_cells_free(&c);
        return RWY_EINPUT;
    }
    cairo_t *cr = cv->cr;
    double f = o->font;
    char title[200];
    snprintf(title, sizeof title, "Throughput [aircraft/h], no delays, P<sub>A</sub> = 1: "
             "rms %.2f, max %.2f over %zu cells", rms, max, ideal_cells.n);
    rwy_style th = { .color = rwy_palette(3), .width = 1.2 };
    rwy_style sim = { .color = rwy_palette(0), .width = 1.0, .dash = RWY_DASHED };
    rwy_legend_entry le[2] = {
        { c.pairs ? "closed form (the fleet's pairs)" : "closed form (appendix A)", th, false },
        { ideal ? "simulation (ideal sweep)" : "simulation", sim, false },
    };
    const char *tp[1] = { title };
    const char *dw = "β<sub>DW</sub> [aircraft/h]", *si = "β<sub>SI</sub> [aircraft/h]";
    rwy_panel_text pt = { .font = f, .xlabel = o->swap_axes ? dw : si,
                          .ylabel = o->swap_axes ? si : dw, .titles = tp, .ylo = 0,
                          .yhi = top };
    /* the legend below: the lines of both sets run through every corner */
    rwy_axes a;
    rwy_panels_fit(cr, cv->width, cv->height, 1, 1, &pt, &a);
    pt.bottom = rwy_legend_below_height(cr, le, 2, a.w, f * 0.9) + f * 0.5;
    rwy_panels_fit(cr, cv->width, cv->height, 1, 1, &pt, &a);
    a.x0 = 0, a.x1 = top, a.y0 = 0, a.y1 = top;
    /* both sets labelled, the simulation's in its colour, none on another */
    static rwy_placer taken;
    taken.n = 0;
    rwy_style sim_ink = sim;
    if (rwy_contour_draw_lines(cr, &a, &theory, lv, nl, &th, true, RWY_CMAP_NONE, f * 0.8,
                               &taken) != 0 ||
        rwy_contour_draw_lines(cr, &a, &g.f, lv, nl, &sim_ink, true, RWY_CMAP_NONE, f * 0.8,
                               &taken) != 0)
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    rwy_axis_opts ao = { .xlabel = pt.xlabel, .ylabel = pt.ylabel, .title = title,
                         .title_size = pt.title_size, .font = f, .grid = true };
    rwy_axes_draw(cr, &a, &ao);
    rwy_legend_below(cr, a.x, cv->height - pt.bottom, a.w, le, 2, f * 0.9);
    rwy_grid_free(&g);
    rwy_cells_free(&c);
    return rc;
}
