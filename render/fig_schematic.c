/* fig_schematic.c: the merging scenario of the paper's first figure, drawn
 * from the model's geometry with the aircraft of a run at one instant.
 *
 * Geometry (nautical miles, the final approach along x to the threshold at
 * 0): every aircraft flies V = 140 kt; the merge point is 4 nm out; the
 * downwind leg runs the other way 2 r above final, r = V T_base / pi, so
 * the constant-bank 180 degree turn of T_base starting abeam the merge
 * point ends on it; holding aircraft orbit a racetrack on the downwind leg
 * short of the abeam point.  Straight-in aircraft are V (slot - t) out from
 * the merge point.  The aircraft come from a trace (--trace) or from a run
 * of the model with the given parameters and seed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/pairs.h"
#include "../src/trace.h"
#include "figure.h"
#include "text.h"

#define V_NM_S (140.0 / 3600.0)   /* 140 kt in nm per second */
#define X_MERGE 4.0               /* merge point from the threshold [nm] */
#define RUNWAY 1.6                /* runway length drawn [nm] */

typedef struct scene {
    rwy_axes a;         /* nm on both axes, equal scale */
    double r;           /* turn radius [nm] */
    double t;
    double tbase, tsep;
} scene;

static const rwy_rgb INK = { 0.15, 0.15, 0.15 };

static void to_page(const scene *s, double x, double y, double *px, double *py)
{
    *px = rwy_px(&s->a, x);
    *py = rwy_py(&s->a, y);
}

/* A small aircraft pointing along heading (radians, 0 = +x) with its label. */
/* A wake class's colour (viridis, light to heavy). */
static rwy_rgb class_color(int c, int n)
{
    return rwy_viridis(n > 1 ? 0.1 + 0.81 * c / (n - 1) : 0.5);
}

/* The colour an aircraft is drawn in: its class's with a fleet, else its
 * phase's. */
static rwy_rgb pick(bool by_class, int nclass, const rwy_aircraft *a, rwy_rgb phase)
{
    return by_class ? class_color(a->cls, nclass) : phase;
}

static void aircraft(cairo_t *cr, const scene *s, double x, double y, double hdg,
                     rwy_rgb c, const char *label, double font, rwy_placer *pl)
{
    double px, py;
    to_page(s, x, y, &px, &py);
    double L = 5.5;
    cairo_save(cr);
    cairo_translate(cr, px, py);
    cairo_rotate(cr, -hdg);
    cairo_move_to(cr, L, 0);
    cairo_line_to(cr, -L * 0.7, L * 0.55);
    cairo_line_to(cr, -L * 0.35, 0);
    cairo_line_to(cr, -L * 0.7, -L * 0.55);
    cairo_close_path(cr);
    rwy_set_color(cr, c, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
    cairo_restore(cr);
    rwy_set_color(cr, INK, 1);
    /* beside the aircraft where the other labels leave room, else none */
    rwy_place_text(cr, pl, RWY_TEXT_ANNOTATION, label, font, px, py, 6, &s->a);
}

/* The racetrack: straights at y0 and y0 + 2 rr from x0 to x1, turns of
 * radius rr at both ends; position at fraction u of its length. */
static void racetrack_at(double x0, double x1, double y0, double rr, double u,
                         double *x, double *y, double *hdg)
{
    double straight = x1 - x0, arc = M_PI * rr, len = 2 * straight + 2 * arc;
    double d = fmod(u, 1) * len;
    if (d < straight) {                 /* eastbound along the downwind leg */
        *x = x0 + d, *y = y0, *hdg = 0;
    } else if ((d -= straight) < arc) { /* turning north at the east end */
        double phi = d / rr;
        *x = x1 + rr * sin(phi), *y = y0 + rr - rr * cos(phi), *hdg = phi;
    } else if ((d -= arc) < straight) { /* westbound */
        *x = x1 - d, *y = y0 + 2 * rr, *hdg = M_PI;
    } else {                            /* turning south at the west end */
        double phi = (d - straight) / rr;
        *x = x0 - rr * sin(phi), *y = y0 + rr + rr * cos(phi), *hdg = M_PI + phi;
    }
}

static void path_line(cairo_t *cr, const scene *s, double x0, double y0, double x1,
                      double y1)
{
    double a, b;
    to_page(s, x0, y0, &a, &b);
    cairo_move_to(cr, a, b);
    to_page(s, x1, y1, &a, &b);
    cairo_line_to(cr, a, b);
}

/* A label at a fixed place, kept clear by the aircraft labels after it. */
static void fixed_label(cairo_t *cr, rwy_placer *pl, const char *markup, double size,
                        double px, double py, double ha, double va)
{
    /* its place, else a line above or below it, else aside; and smaller
     * on a small page that crowds them all */
    static const double shift[][2] = { { 0, 0 }, { 0, 1 }, { 0, -1 }, { 0.6, 0 }, { -0.6, 0 },
                                       { 0.6, 1 }, { -0.6, 1 }, { 0, 2 }, { 0, -2 } };
    static const double scale[] = { 1, 0.85, 0.72 };
    size_t ns = sizeof scale / sizeof scale[0], nk = sizeof shift / sizeof shift[0];
    for (size_t q = 0; q < ns; q++) {
        double w, h, sz = size * scale[q];
        rwy_text_extent(cr, markup, sz, &w, &h);
        for (size_t k = 0; k < nk; k++) {
            double x = px + shift[k][0] * w, y = py + shift[k][1] * h;
            double box[4] = { x - ha * w, y - va * h, x - ha * w + w, y - va * h + h };
            bool free_here = true;
            for (size_t i = 0; free_here && i < pl->n; i++)
                free_here = !rwy_boxes_overlap(box, pl->box[i], 0);
            /* the last resort: the smallest size at its own place */
            if (!free_here && !(q + 1 == ns && k + 1 == nk))
                continue;
            if (!free_here) {
                x = px;
                y = py;
                box[0] = x - ha * w, box[1] = y - va * h, box[2] = box[0] + w, box[3] = box[1] + h;
            }
            rwy_placer_block(pl, box[0], box[1], box[2], box[3]);
            rwy_text(cr, RWY_TEXT_ANNOTATION, markup, sz, x, y, ha, va, 0);
            return;
        }
    }
}

static void dimension(cairo_t *cr, const scene *s, double x0, double x1, double y,
                      const char *label, double font, bool above, rwy_placer *pl)
{
    double a0, b0, a1 = rwy_px(&s->a, x1);
    to_page(s, x0, y, &a0, &b0);
    cairo_save(cr);
    rwy_set_color(cr, INK, 1);
    cairo_set_line_width(cr, 0.6);
    rwy_path_dimension(cr, a0, a1, b0, 3);
    cairo_stroke(cr);
    cairo_restore(cr);
    /* the bar first, so that neither its own label, when crowded out of
     * its place, nor an aircraft's is set on it (the label's place, just
     * below or above, only touches it) */
    rwy_placer_block(pl, fmin(a0, a1), b0 - 3, fmax(a0, a1), b0 + 3);
    rwy_set_color(cr, INK, 1);
    fixed_label(cr, pl, label, font, (a0 + a1) / 2, above ? b0 - 3 : b0 + 3, 0.5, above);
}

/* Aircraft from a trace, or from a run of the model to o->at. */
static int load_aircraft(const rwy_fig_opts *o, rwy_trace *tr, char *err,
                         size_t errlen)
{
    if (o->trace)
        return rwy_fig_trace(o, tr, err, errlen);
    tr->wake = o->p.wake;
    if (o->aircraft) {
        tr->v = malloc((o->n_aircraft + 1) * sizeof *tr->v);
        if (!tr->v)
            return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        memcpy(tr->v, o->aircraft, o->n_aircraft * sizeof *tr->v);
        tr->n = o->n_aircraft;
        return 0;
    }
    rwy_params p = o->p;
    p.horizon = INFINITY;   /* the state at `at`, not a cut-off hour */
    int rc = rwy_fig_run(&p, o->engine, o->seed, o->at, tr, err, errlen);
    tr->wake = o->p.wake;
    return rc;
}

/* How many aircraft are in each phase at s->t, as the scene draws them. */
static void count_phases(const rwy_trace *tr, const scene *s, double x_far, int *on_final,
                         int *holding, int *turning, int *landed)
{
    double t = s->t;
    for (size_t i = 0; i < tr->n; i++) {
        const rwy_aircraft *ac = &tr->v[i];
        if (ac->stream == RWY_SI) {
            double x = X_MERGE + V_NM_S * (ac->t_merge - t);
            if (x <= 0)
                (*landed)++;
            else if (x <= x_far)
                (*on_final)++;
        } else if (t < ac->t_entry) {
            continue;
        } else if (!ac->merged || t < ac->t_turn) {
            (*holding)++;
        } else if (t < ac->t_merge) {
            (*turning)++;
        } else if (X_MERGE - V_NM_S * (t - ac->t_merge) > 0) {
            (*on_final)++;
        } else {
            (*landed)++;
        }
    }
}

/* The scene's names and dimensions, before any aircraft's label. */
static void scene_labels(cairo_t *cr, const scene *s, rwy_placer *pl, double f,
                         double hold_x0, double x_far, double hold_lx, double hold_ly,
                         const rwy_params *p, const rwy_wake *w, bool fleet,
                         const bool present[RWY_NCLASS])
{
    double px, py;
    to_page(s, -RUNWAY / 2, -0.12, &px, &py);
    fixed_label(cr, pl, "runway", f * 0.85, px, py, 0.5, 0);
    to_page(s, X_MERGE, -0.1, &px, &py);
    fixed_label(cr, pl, "merge point", f * 0.85, px, py, 0.5, 0);
    /* along final, clear of the turn's label */
    char tb[96];
    snprintf(tb, sizeof tb, "180° turn, T<sub>base</sub> = %g s", s->tbase);
    to_page(s, X_MERGE + s->r + 0.12, s->r, &px, &py);
    fixed_label(cr, pl, tb, f * 0.85, px, py, 0, 0.5);
    double fx, fy;
    to_page(s, x_far - 0.1, 0.12, &fx, &fy);
    fixed_label(cr, pl, "final approach: straight-in stream", f * 0.85, fx, fy, 1, 1);
    to_page(s, hold_x0 - 0.2, 2 * s->r - 0.12, &px, &py);
    fixed_label(cr, pl, "downwind leg →", f * 0.85, px, py, 1, 0);
    fixed_label(cr, pl, "holding", f * 0.85, hold_lx, hold_ly, 1, 0.5);
    char ts[96];
    double span = V_NM_S * s->tsep;
    if (fleet) {
        /* a mixed fleet: the table's closest pair drawn, the range said */
        /* the table of the aircraft drawn: a trace's own, or the run's */
        double lo = INFINITY, hi = 0, mu[RWY_NCLASS][RWY_NCLASS];
        /* the pair rule's (pairs.h); the parameters were checked */
        (void)rwy_pairs_table(p, w, mu);
        /* of the classes the run lands (the table's, with no aircraft yet) */
        bool any = false;
        for (int c = 0; c < w->n; c++)
            any = any || present[c];
        for (int a = 0; a < w->n; a++)
            for (int b = 0; b < w->n; b++)
                if (!any || (present[a] && present[b])) {
                    lo = fmin(lo, mu[a][b]);
                    hi = fmax(hi, mu[a][b]);
                }
        if (p->vapp.n == 0 && p->headwind == 0)
            snprintf(ts, sizeof ts, "T<sub>μ</sub> %.0f–%.0f s by wake pair (%g kt)", lo, hi,
                     p->vref);
        else
            snprintf(ts, sizeof ts, "T<sub>μ</sub> %.0f–%.0f s by wake pair (approach "
                     "speeds, wind)", lo, hi);
        span = V_NM_S * lo;
    } else {
        snprintf(ts, sizeof ts, "T<sub>sep</sub> = %g s (%.1f nm)", s->tsep, span);
    }
    dimension(cr, s, X_MERGE, X_MERGE + span, -0.62, ts, f * 0.8, false, pl);
    /* the scale's label above its bar: below it is the legend */
    dimension(cr, s, s->a.x1 - 1.3, s->a.x1 - 0.3, s->a.y0 + 0.25, "1 nm", f * 0.75, true, pl);
}

/* The path on to scene point (x, y), or from it (first). */
static void path_to(cairo_t *cr, const scene *s, double x, double y, bool first)
{
    double px, py;
    to_page(s, x, y, &px, &py);
    if (first)
        cairo_move_to(cr, px, py);
    else
        cairo_line_to(cr, px, py);
}

/* Runway, final, downwind leg, the turn, the racetrack (its west end at
 * hold_x0, radius hold_r) and the merge point. */
static void scene_paths(cairo_t *cr, const scene *s, double x_lo, double x_far, double hold_x0,
                        double hold_r, rwy_rgb c_turn, rwy_rgb c_hold)
{
    double px, py, qx, qy;
    to_page(s, -RUNWAY, 0.07, &px, &py);
    to_page(s, 0, -0.07, &qx, &qy);
    cairo_rectangle(cr, px, py, qx - px, qy - py);
    cairo_set_source_rgb(cr, 0.35, 0.35, 0.38);
    cairo_fill(cr);
    cairo_save(cr);
    rwy_set_color(cr, INK, 0.55);
    cairo_set_line_width(cr, 0.9);
    static const double dash[] = { 4, 3 };
    path_line(cr, s, 0, 0, x_far, 0);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 2, 0);
    path_line(cr, s, x_lo + 0.2, 2 * s->r, X_MERGE, 2 * s->r);
    cairo_stroke(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    /* the turn: centre (x_m, r), from the top (abeam) round the east side */
    for (int i = 0; i <= 64; i++) {
        double phi = M_PI * i / 64;
        path_to(cr, s, X_MERGE + s->r * sin(phi), s->r + s->r * cos(phi), i == 0);
    }
    rwy_set_color(cr, c_turn, 0.9);
    cairo_set_line_width(cr, 1.3);
    cairo_stroke(cr);
    for (int i = 0; i <= 128; i++) {
        double x, y, hdg;
        racetrack_at(hold_x0, X_MERGE, 2 * s->r, hold_r, i / 128.0, &x, &y, &hdg);
        path_to(cr, s, x, y, i == 0);
    }
    rwy_set_color(cr, c_hold, 0.7);
    cairo_set_line_width(cr, 0.9);
    cairo_stroke(cr);
    cairo_restore(cr);
    /* merge point */
    to_page(s, X_MERGE, 0, &px, &py);
    cairo_new_sub_path(cr);
    cairo_arc(cr, px, py, 3.2, 0, 2 * M_PI);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    rwy_set_color(cr, INK, 1);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
}

int rwy_fig_schematic(rwy_canvas *cv, const rwy_fig_opts *o, char *err,
                      size_t errlen)
{
    rwy_trace tr = { 0 };
    int rc = load_aircraft(o, &tr, err, errlen);
    if (rc != 0)
        return rc;
    cairo_t *cr = cv->cr;
    double f = o->font;
    scene s = { .t = o->at, .tbase = o->p.tbase, .tsep = rwy_params_tsep_eff(&o->p) };
    s.r = V_NM_S * s.tbase / M_PI;
    double x_far = X_MERGE + V_NM_S * (s.tbase + 2 * s.tsep) + 0.6;
    double x_lo = -RUNWAY - 0.4, x_hi = x_far + 0.3;
    double y_lo = -1.25, y_hi = 2 * s.r + 1.5;
    rwy_rgb c_final = rwy_palette(0), c_hold = rwy_palette(1),
            c_turn = rwy_palette(2), c_landing = rwy_palette(7),
            c_enter = rwy_palette(4);
    /* the counts first: the title says them */
    int on_final = 0, holding = 0, turning = 0, landed = 0;
    count_phases(&tr, &s, x_far, &on_final, &holding, &turning, &landed);
    char title[256];
    snprintf(title, sizeof title, "Merging on final at t = %.0f s (%s): %d on final, "
             "%d holding, %d turning, %d landed; V\u00a0=\u00a0140\u00a0kt", s.t,
             o->trace ? "trace" : o->aircraft ? "live view" : "model run", on_final, holding,
             turning, landed);
    rwy_legend_entry le[5] = {
        { "straight-in, on final", { .color = c_final, .marker = RWY_TRIANGLE,
                                     .marker_size = 6 }, false },
        { "entering downwind", { .color = c_enter, .marker = RWY_TRIANGLE,
                                 .marker_size = 6 }, false },
        { "holding", { .color = c_hold, .marker = RWY_TRIANGLE, .marker_size = 6 }, false },
        { "turning", { .color = c_turn, .marker = RWY_TRIANGLE, .marker_size = 6 }, false },
        { "past the merge point", { .color = c_landing, .marker = RWY_TRIANGLE,
                                    .marker_size = 6 }, false },
    };
    /* a mixed fleet: aircraft coloured by wake class (their phase shows by
     * where they are), the key the classes present */
    bool by_class = rwy_params_any_fleet(&o->p);
    bool present[RWY_NCLASS] = { false };
    for (size_t i = 0; i < tr.n; i++) {
        if (tr.v[i].cls < RWY_NCLASS)
            present[tr.v[i].cls] = true;
        by_class = by_class || tr.v[i].cls != 0;
    }
    int ncls = tr.wake.n;
    /* the paper's own spelling of its classes; a scenario's as given */
    static char class_labels[RWY_NCLASS][RWY_CLASS_NAME];
    for (int c = 0; c < ncls; c++)
        snprintf(class_labels[c], sizeof class_labels[c], "%s",
                 strcmp(tr.wake.names[c], "b757") == 0 ? "B757" : tr.wake.names[c]);
    rwy_legend_entry cle[RWY_NCLASS];
    size_t nle = 5;
    if (by_class) {
        nle = 0;
        for (int c = 0; c < ncls; c++)
            if (present[c])
                cle[nle++] = (rwy_legend_entry){ class_labels[c],
                                                 { .color = class_color(c, ncls),
                                                   .marker = RWY_TRIANGLE, .marker_size = 6 },
                                                 false };
    }
    /* title above, the key below, the scene at equal scale between */
    double pad = f * 0.6, tw, th;
    double title_size = rwy_text_fit_size(cr, title, f * 1.05, f * 0.8, cv->width - 2 * pad);
    rwy_text_fit_extent(cr, title, title_size, title_size, cv->width - 2 * pad, &tw, &th);
    const rwy_legend_entry *key = by_class ? cle : le;
    double key_h = rwy_legend_below_height(cr, key, nle, cv->width - 2 * pad, f * 0.8);
    double top_y = pad + th + pad, bot = key_h + pad * 1.5;
    double bw = cv->width - 2 * pad, bh = cv->height - top_y - bot;
    double scale = fmin(bw / (x_hi - x_lo), bh / (y_hi - y_lo));
    double w = scale * (x_hi - x_lo), h = scale * (y_hi - y_lo);
    s.a = (rwy_axes){ (cv->width - w) / 2, top_y + (bh - h) / 2, w, h, x_lo, x_hi,
                      y_lo, y_hi };
    rwy_set_color(cr, INK, 1);
    rwy_text_fit(cr, RWY_TEXT_TITLE, title, title_size, title_size, cv->width / 2, pad, 0.5,
                 0, cv->width - 2 * pad);
    rwy_legend_below(cr, pad, cv->height - bot + pad * 0.5, cv->width - 2 * pad, key, nle,
                     f * 0.8);
    rwy_placer placer = { .n = 0 };
    /* the title and the key are taken */
    rwy_placer_block(&placer, 0, 0, cv->width, top_y - pad * 0.5);
    rwy_placer_block(&placer, 0, cv->height - bot, cv->width, cv->height);

    double hold_x0 = X_MERGE - 2.2, hold_r = 0.28;
    scene_paths(cr, &s, x_lo, x_far, hold_x0, hold_r, c_turn, c_hold);

    /* the scene's own labels first, then the aircraft's where room is left */
    rwy_set_color(cr, INK, 1);
    double hold_lx, hold_ly;
    to_page(&s, hold_x0 - hold_r - 0.12, 2 * s.r + hold_r, &hold_lx, &hold_ly);
    rwy_params pp = rwy_fig_trace_params(o, &tr);
    scene_labels(cr, &s, &placer, f, hold_x0, x_far, hold_lx, hold_ly, &pp, &tr.wake, by_class,
                 present);
    double t = s.t;
    char lab[32];
    size_t queue = 0;
    for (size_t i = 0; i < tr.n; i++) {
        const rwy_aircraft *ac = &tr.v[i];
        if (ac->stream == RWY_SI) {
            double x = X_MERGE + V_NM_S * (ac->t_merge - t);
            if (x <= 0)
                continue;
            if (x > x_far)
                continue;
            snprintf(lab, sizeof lab, "S%u", ac->id);
            aircraft(cr, &s, x, 0, M_PI, pick(by_class, ncls, ac, ac->t_merge > t ? c_final : c_landing),
                     lab, f * 0.7, &placer);
            continue;
        }
        snprintf(lab, sizeof lab, "D%u", ac->id);
        if (t < ac->t_entry) {
            double x = X_MERGE - 2.4 - V_NM_S * (ac->t_entry - t);
            if (x > x_lo + 0.3)
                aircraft(cr, &s, x, 2 * s.r, 0, pick(by_class, ncls, ac, c_enter), lab, f * 0.7,
                         &placer);
            continue;
        }
        if (!ac->merged || t < ac->t_turn) {
            /* holding aircraft spread round the racetrack in queue order */
            double x, y, hdg;
            racetrack_at(hold_x0, X_MERGE, 2 * s.r, hold_r,
                         0.98 - 0.11 * (double)queue, &x, &y, &hdg);
            if (queue < 9)
                aircraft(cr, &s, x, y, hdg, pick(by_class, ncls, ac, c_hold), lab, f * 0.7, &placer);
            queue++;
            continue;
        }
        if (t < ac->t_merge) {
            double phi = M_PI * (t - ac->t_turn) / s.tbase;
            aircraft(cr, &s, X_MERGE + s.r * sin(phi), s.r + s.r * cos(phi), -phi,
                     pick(by_class, ncls, ac, c_turn), lab, f * 0.7, &placer);
            continue;
        }
        double x = X_MERGE - V_NM_S * (t - ac->t_merge);
        if (x > 0)
            aircraft(cr, &s, x, 0, M_PI, pick(by_class, ncls, ac, c_landing), lab, f * 0.7, &placer);
    }
    if (queue > 9) {
        char more[48];
        snprintf(more, sizeof more, "+%zu more", queue - 9);
        cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
        rwy_place_text(cr, &placer, RWY_TEXT_ANNOTATION, more, f * 0.75, hold_lx,
                       hold_ly - f * 1.2, 2, &s.a);
    }
    rwy_trace_free(&tr);
    return 0;
}
