/* fig_atc.c: the planner's figures: planned against demonstrated tracks
 * over the airport frame at chosen instants (the paper's trajectory
 * panels), entry times, original and augmented (its entry bars), both
 * from tracks in either form atc reads (track.h); and the per-group
 * comparison of atc eval (its group figure), from eval's CSV. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../src/atc/eval.h"
#include "../src/csv.h"
#include "../src/grow.h"
#include "../src/atc/track.h"
#include "figure.h"
#include "text.h"

/* Tableau's ten: neighbours apart, one per flight, cycled. */
static const rwy_rgb flight_colors[10] = {
    { 0.122, 0.467, 0.706 }, { 1.000, 0.498, 0.055 }, { 0.173, 0.627, 0.173 },
    { 0.839, 0.153, 0.157 }, { 0.580, 0.404, 0.741 }, { 0.549, 0.337, 0.294 },
    { 0.890, 0.467, 0.761 }, { 0.498, 0.498, 0.498 }, { 0.737, 0.741, 0.133 },
    { 0.090, 0.745, 0.812 },
};
static const rwy_rgb stream_colors[2] = { { 0.122, 0.467, 0.706 }, { 1.000, 0.498, 0.055 } };

static int load(const char *path, const char *opt, const atc_runway *rw, atc_tracks *t,
                char *err, size_t errlen)
{
    atc_read_report rep;
    char why[RWY_ERRLEN];
    int rc = atc_tracks_read(path, rw->thr, false, t, &rep, why, sizeof why);
    if (rc != RWY_OK)
        return rwy_fail(err, errlen, rc, "%s %s", opt, why);
    if (t->n == 0) {
        snprintf(err, errlen, "%s %s: no tracks", opt, path);
        atc_tracks_free(t);
        return RWY_EINPUT;
    }
    return 0;
}

/* Both sets into the runway's frame, its course inferred (from the
 * recorded tracks, else the planned) when not given: the recorded ones
 * prepared as atc commands take them (to their threshold, within the
 * derived cut, arrivals only), the planned ones only turned. */
static int to_frame(const rwy_fig_opts *o, atc_tracks *planned, atc_tracks *recorded,
                    const char *ropt, char *err, size_t errlen)
{
    atc_runway rw = o->runway;
    if (isnan(rw.course) && recorded->n)
        rw.course = atc_runway_infer_course(recorded, &rw);
    if (isnan(rw.course))
        rw.course = atc_runway_infer_course(planned, &rw);
    if (isnan(rw.course))
        return rwy_fail(err, errlen, RWY_EINPUT,
                        "--airport: no track comes within 2 km of the threshold below 300 m, "
                        "so its course cannot be inferred: give --runway LAT,LON,ELEV,COURSE");
    atc_tracks_turn(planned, &rw);
    if (recorded->n == 0)
        return 0;
    atc_prep_opts po;
    atc_prep_default(&po);
    atc_prep_report rep;
    char why[RWY_ERRLEN];
    int rc = atc_tracks_prepare(recorded, &rw, 1, &po, &rep, why, sizeof why);
    if (rc == 0 && recorded->n == 0)
        rc = rwy_fail(why, sizeof why, RWY_EINPUT, "no track is an arrival on the runway");
    return rc ? rwy_fail(err, errlen, rc, "%s %s: %s", ropt, o->tracks, why) : 0;
}

/* The colour of a flight: by its rank among the ids of `ref` (the
 * plans), so that a plan and its demonstration match. */
static rwy_rgb color_of(const atc_tracks *ref, const char *id)
{
    for (size_t i = 0; i < ref->n; i++)
        if (strcmp(ref->v[i].id, id) == 0)
            return flight_colors[i % 10];
    return flight_colors[7];
}

static bool planned_id(const atc_tracks *plans, const char *id)
{
    for (size_t i = 0; i < plans->n; i++)
        if (strcmp(plans->v[i].id, id) == 0)
            return true;
    return false;
}

/* Whether the legend goes inside panel a, in *corner, covering none of
 * the points drawn up to T (every fourth, with each track's last); else
 * below the panels.  Below too when memory is short. */
static bool legend_inside(cairo_t *cr, const rwy_axes *a, const rwy_legend_entry *e, size_t ne,
                          double font, const atc_tracks *plans, const atc_tracks *demos,
                          size_t matched, double T, int *corner)
{
    size_t n = 0;
    for (size_t i = 0; i < plans->n; i++)
        n += plans->v[i].n / 4 + 2;
    for (size_t i = 0; i < demos->n; i++)
        n += demos->v[i].n / 4 + 2;
    double *px = malloc((2 * n + 1) * sizeof *px);
    if (!px)
        return false;
    double *py = px + n;
    size_t m = 0;
    for (int set = 0; set < 2; set++) {
        const atc_tracks *t = set ? demos : plans;
        for (size_t i = 0; i < t->n; i++) {
            if (set && matched && !planned_id(plans, t->v[i].id))
                continue;
            for (size_t k = 0; k < t->v[i].n && t->v[i].p[k].t <= T; k++)
                if (k % 4 == 0 || k + 1 == t->v[i].n) {
                    px[m] = t->v[i].p[k].x;
                    py[m++] = t->v[i].p[k].y;
                }
        }
    }
    bool inside = rwy_legend_inside(cr, a, e, ne, font, px, py, m, corner);
    free(px);
    return inside;
}

/* Draws the part of t up to `upto` (all when INFINITY); x, y are scratch
 * of t->n points. */
static void draw_track(cairo_t *cr, const rwy_axes *a, const atc_track *t, double upto,
                       const rwy_style *s, double *x, double *y)
{
    size_t n = 0;
    for (size_t i = 0; i < t->n && t->p[i].t <= upto; i++) {
        x[n] = t->p[i].x;
        y[n] = t->p[i].y;
        n++;
    }
    if (n > 1)
        rwy_plot_line(cr, a, x, y, n, s);
}

static void extend_box1(const atc_track *t, double box[4])
{
    for (size_t k = 0; k < t->n; k++) {
        box[0] = fmin(box[0], t->p[k].x);
        box[1] = fmax(box[1], t->p[k].x);
        box[2] = fmin(box[2], t->p[k].y);
        box[3] = fmax(box[3], t->p[k].y);
    }
}

static void extend_box(const atc_tracks *t, double box[4])
{
    for (size_t i = 0; i < t->n; i++)
        extend_box1(&t->v[i], box);
}

/* Equal scales: widens the data range of a to the panel's aspect. */
static void equal_aspect(rwy_axes *a, const double box[4])
{
    double cx = 0.5 * (box[0] + box[1]), cy = 0.5 * (box[2] + box[3]);
    double w = (box[1] - box[0]) * 1.08 + 1, h = (box[3] - box[2]) * 1.08 + 1;
    if (w / h < a->w / a->h)
        w = h * a->w / a->h;
    else
        h = w * a->h / a->w;
    a->x0 = cx - w / 2;
    a->x1 = cx + w / 2;
    a->y0 = cy - h / 2;
    a->y1 = cy + h / 2;
}

int rwy_fig_atc_tracks(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    if (!o->input) {
        snprintf(err, errlen, "--input: give planned tracks (atc eval --plans or atc "
                 "sweep --flown)");
        return RWY_EINPUT;
    }
    atc_tracks plans = { 0 }, demos = { 0 };
    int rc = load(o->input, "--input", &o->runway, &plans, err, errlen);
    if (rc == 0 && o->tracks)
        rc = load(o->tracks, "--tracks", &o->runway, &demos, err, errlen);
    if (rc == 0)
        rc = to_frame(o, &plans, &demos, "--tracks", err, errlen);
    if (rc != 0) {
        atc_tracks_free(&plans);
        atc_tracks_free(&demos);
        return rc;
    }
    size_t most = 0;
    for (size_t i = 0; i < plans.n; i++)
        most = plans.v[i].n > most ? plans.v[i].n : most;
    for (size_t i = 0; i < demos.n; i++)
        most = demos.v[i].n > most ? demos.v[i].n : most;
    double *x = malloc((most ? most : 1) * sizeof *x), *y = malloc((most ? most : 1) * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        atc_tracks_free(&plans);
        atc_tracks_free(&demos);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    double box[4] = { 0, 0, 0, 0 };   /* the threshold is in every panel */
    extend_box(&plans, box);
    size_t np = o->n_instants ? o->n_instants : 1;
    int cols = np > 1 ? 2 : 1, rows = (int)((np + (size_t)cols - 1) / (size_t)cols);
    cairo_t *cr = cv->cr;
    double f = o->font, left = 4.8 * f, right = 1.5 * f, head = 2.6 * f, foot = 4.4 * f;
    rwy_axes ax[16];
    rwy_panel_grid(left, head, cv->width - left - right, cv->height - head - foot, rows, cols,
                   4.2 * f, 6.0 * f, ax);
    /* copies (atc sweep --flown) share no id with the recorded tracks:
     * then the plans take the colours and the recorded ones are context */
    size_t matched = 0;
    for (size_t i = 0; i < plans.n; i++)
        for (size_t j = 0; j < demos.n && matched <= i; j++)
            matched += strcmp(plans.v[i].id, demos.v[j].id) == 0;
    /* a flight's colour is its plan's rank, its demonstration's too */
    const atc_tracks *key = &plans;
    for (size_t i = 0; i < demos.n; i++)
        if (!matched || planned_id(&plans, demos.v[i].id))
            extend_box1(&demos.v[i], box);
    rwy_style thr = { .color = { 0, 0, 0 }, .marker = RWY_TRIANGLE, .marker_size = 6 };
    rwy_legend_entry le[3] = {
        { "planned", { .color = { 0.2, 0.2, 0.2 }, .width = 1.4 }, false },
        { matched ? "demonstrated" : "recorded", { .color = { 0.2, 0.2, 0.2 }, .width = 0.9,
                                                  .alpha = 0.55, .dash = RWY_DASHED }, false },
        { "threshold", thr, false },
    };
    if (!demos.n)
        le[1] = le[2];
    size_t nle = demos.n ? 3 : 2;
    /* in the first panel where it hides no track, else below them all */
    int corner = 1;
    rwy_axes a0 = ax[0];
    equal_aspect(&a0, box);
    bool inside = legend_inside(cr, &a0, le, nle, f * 0.85, &plans, &demos, matched,
                                o->n_instants ? o->instants[0] : INFINITY, &corner);
    double below_w = cv->width - left - right, below_h = 0;
    if (!inside) {
        below_h = rwy_legend_below_height(cr, le, nle, below_w, f * 0.85) + 0.5 * f;
        rwy_panel_grid(left, head, cv->width - left - right,
                       cv->height - head - foot - below_h, rows, cols, 4.2 * f, 6.0 * f, ax);
        rwy_legend_below(cr, left, cv->height - below_h, below_w, le, nle, f * 0.85);
    }
    for (size_t k = 0; k < np; k++) {
        rwy_axes *a = &ax[k];
        equal_aspect(a, box);
        double T = o->n_instants ? o->instants[k] : INFINITY;
        size_t airborne = 0;
        for (size_t i = 0; i < demos.n; i++) {
            /* with plans of some of them, only those: the rest are not compared */
            if (matched && !planned_id(&plans, demos.v[i].id))
                continue;
            rwy_style s = { .color = matched ? color_of(key, demos.v[i].id)
                                             : (rwy_rgb){ 0.55, 0.55, 0.55 },
                            .alpha = 0.55, .width = 0.9, .dash = RWY_DASHED };
            draw_track(cr, a, &demos.v[i], T, &s, x, y);
        }
        for (size_t i = 0; i < plans.n; i++) {
            const atc_track *t = &plans.v[i];
            rwy_style s = { .color = color_of(key, t->id), .width = 1.4 };
            draw_track(cr, a, t, T, &s, x, y);
            double px, py, pz;
            if (isfinite(T) && atc_track_at(t, T, &px, &py, &pz)) {
                rwy_style m = { .color = s.color, .marker = RWY_CIRCLE, .marker_size = 4.5 };
                rwy_plot_markers(cr, a, &px, &py, 1, &m);
                airborne++;
            }
        }
        double zx = 0, zy = 0;
        rwy_plot_markers(cr, a, &zx, &zy, 1, &thr);
        char title[160];
        if (isfinite(T) && T >= 1e8) {
            /* a real track's Unix time, as a clock */
            time_t tt = (time_t)floor(T);
            struct tm tm;
            gmtime_r(&tt, &tm);
            snprintf(title, sizeof title, "%02d:%02d:%02d UTC: %zu airborne", tm.tm_hour,
                     tm.tm_min, tm.tm_sec, airborne);
        } else if (isfinite(T))
            snprintf(title, sizeof title, "t = %g s: %zu airborne", T, airborne);
        else
            snprintf(title, sizeof title, "%zu planned%s", plans.n,
                     demos.n ? " against demonstrated" : "");
        rwy_axis_opts ao = { .xlabel = "x, across the final [km]",
                             .ylabel = "y, along the final (landing down) [km]",
                             .title = title, .font = f, .grid = true };
        rwy_axes_draw(cr, a, &ao);
        if (k == 0 && inside)
            rwy_legend(cr, a, le, nle, corner, f * 0.85);
    }
    free(x);
    free(y);
    atc_tracks_free(&plans);
    atc_tracks_free(&demos);
    return 0;
}

typedef struct entry {
    double t;
    atc_stream s;
} entry;

static int by_time(const void *a, const void *b)
{
    const entry *x = a, *y = b;
    return (x->t > y->t) - (x->t < y->t);
}

/* One panel of entry bars: aircraft by entry, height its entry time
 * [min], coloured by stream, lighter for `light`. */
static int entry_panel(cairo_t *cr, rwy_axes *a, const atc_tracks *t, bool light,
                       const char *title, double f)
{
    entry *e = malloc(t->n * sizeof *e);
    if (!e)
        return RWY_ENOMEM;
    size_t nsi = 0;
    for (size_t i = 0; i < t->n; i++) {
        e[i] = (entry){ t->v[i].n ? t->v[i].p[0].t : 0, atc_eval_stream(&t->v[i]) };
        nsi += e[i].s == ATC_SI;
    }
    if (t->n > 1)
        qsort(e, t->n, sizeof *e, by_time);
    /* from the start of the hour of real (Unix) times, or of the window of
     * a scenario's, so that no bar, the first included, is of no height */
    double origin = e[0].t >= 1e8 ? floor(e[0].t / 3600) * 3600 : fmin(0, e[0].t);
    double top = fmax((e[t->n - 1].t - origin) / 60, 1);
    char ylabel[64] = "entry [min of the window]";
    if (e[0].t >= 1e8) {
        time_t h = (time_t)origin;
        struct tm tm;
        gmtime_r(&h, &tm);
        snprintf(ylabel, sizeof ylabel, "entry [min after %02d:00 UTC]", tm.tm_hour);
    }
    rwy_legend_entry le[2] = {
        { "straight-in", { .color = stream_colors[0], .alpha = light ? 0.45 : 0.95 }, true },
        { "downwind", { .color = stream_colors[1], .alpha = light ? 0.45 : 0.95 }, true },
    };
    /* the bars' outlines, for a legend that covers none of them: the scale
     * gains headroom until a corner is free (real entries fill the upper
     * left from the second bar on) */
    size_t np = 9 * t->n;
    double *px = malloc(2 * np * sizeof *px), *py = px ? px + np : NULL;
    if (!px) {
        free(e);
        return RWY_ENOMEM;
    }
    for (size_t i = 0, m = 0; i < t->n; i++)
        for (int k = 0; k < 9; k++, m++) {
            px[m] = (double)i + 0.6 + 0.4 * (k % 3);
            py[m] = (e[i].t - origin) / 60 * (k / 3) / 2;
        }
    int corner = 1;
    double tk[32], step;
    for (double room = 1; room <= 2.001; room += 0.25) {
        rwy_nice_ticks(0, top * room, 6, tk, 32, &step);
        *a = (rwy_axes){ a->x, a->y, a->w, a->h, 0, (double)t->n + 1, 0,
                         ceil(top * room / step - 1e-9) * step };
        size_t covered;
        corner = rwy_legend_corner(cr, a, le, 2, f * 0.85, px, py, np, &covered);
        if (covered == 0)
            break;
    }
    free(px);
    for (size_t i = 0; i < t->n; i++) {
        double ed[2] = { (double)i + 0.6, (double)i + 1.4 }, h = (e[i].t - origin) / 60;
        rwy_rgb c = stream_colors[e[i].s == ATC_DW];
        rwy_plot_bars(cr, a, ed, &h, 1, c, light ? 0.45 : 0.95, c);
        /* a dot on each bar's top, where bars are thin */
        double mx = (double)i + 1;
        rwy_style dot = { .color = c, .marker = RWY_CIRCLE, .marker_size = 3.2 };
        rwy_plot_markers(cr, a, &mx, &h, 1, &dot);
    }
    char full[200];
    snprintf(full, sizeof full, "%s: %zu straight-in, %zu downwind", title, nsi, t->n - nsi);
    rwy_axis_opts ao = { .xlabel = "aircraft, by entry", .ylabel = ylabel,
                         .title = full, .font = f, .grid = true };
    rwy_axes_draw(cr, a, &ao);
    rwy_legend(cr, a, le, 2, corner, f * 0.85);
    free(e);
    return 0;
}

int rwy_fig_atc_entry(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    if (!o->input) {
        snprintf(err, errlen, "--input: give the augmented tracks (atc sweep --flown)");
        return RWY_EINPUT;
    }
    atc_tracks aug = { 0 }, orig = { 0 };
    int rc = load(o->input, "--input", &o->runway, &aug, err, errlen);
    if (rc == 0 && o->tracks)
        rc = load(o->tracks, "--tracks", &o->runway, &orig, err, errlen);
    if (rc == 0)
        rc = to_frame(o, &aug, &orig, "--tracks", err, errlen);
    if (rc != 0) {
        atc_tracks_free(&aug);
        atc_tracks_free(&orig);
        return rc;
    }
    cairo_t *cr = cv->cr;
    double f = o->font, left = 5.2 * f, right = 1.5 * f, head = 2.6 * f, foot = 4.4 * f;
    rwy_axes ax[2];
    int rows = orig.n ? 2 : 1;
    rwy_panel_grid(left, head, cv->width - left - right, cv->height - head - foot, rows, 1,
                   0, 6.5 * f, ax);
    if ((orig.n && entry_panel(cr, &ax[0], &orig, false, "Original", f) != 0) ||
        entry_panel(cr, &ax[rows - 1], &aug, true, "Augmented", f) != 0)
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    atc_tracks_free(&aug);
    atc_tracks_free(&orig);
    return rc;
}

/* ---- atc-groups: the planner against the demonstrations, group by group */

enum { G_FLIGHTS, G_THR0, G_THR1, G_IMM0, G_IMM1, G_HOLD0, G_HOLD1, G_N };
static const char *const group_cols[G_N] = {
    "flights", "throughput_demo", "throughput_plan", "immediate_demo", "immediate_plan",
    "holding_demo", "holding_plan",
};

typedef struct group_row {
    double v[G_N];   /* NAN where empty */
    char name[16];
} group_row;

static int by_flights(const void *a, const void *b)
{
    const group_row *x = a, *y = b;
    if (x->v[G_FLIGHTS] != y->v[G_FLIGHTS])
        return x->v[G_FLIGHTS] < y->v[G_FLIGHTS] ? -1 : 1;
    return strcmp(x->name, y->name);
}

/* The groups of an `atc eval --format csv` report (its "all" row left
 * out), by number of flights.  0, or RWY_EINPUT or RWY_ENOMEM with
 * "PATH:LINE:". */
static int read_groups(const char *path, group_row **out, size_t *n, char *err, size_t errlen)
{
    *out = NULL;
    *n = 0;
    rwy_csv r;
    int rc = rwy_csv_open(&r, path, err, errlen);
    if (rc != RWY_OK)
        return rc;
    int col[G_N], gcol = -1;
    rc = rwy_csv_header(&r, NULL, NULL, err, errlen);
    if (rc == 0 && (gcol = rwy_csv_column(&r, "group")) < 0) {
        snprintf(err, errlen, "%s:%ld: no column 'group'; give the CSV of atc eval --format "
                 "csv", path, r.lineno);
        rc = RWY_EINPUT;
    }
    for (int c = 0; rc == 0 && c < G_N; c++)
        if ((col[c] = rwy_csv_column(&r, group_cols[c])) < 0) {
            snprintf(err, errlen, "%s:%ld: no column '%s'; give the CSV of atc eval --format "
                     "csv", path, r.lineno, group_cols[c]);
            rc = RWY_EINPUT;
        }
    size_t cap = 0;
    while (rc == 0 && rwy_csv_row(&r, true, &rc, err, errlen)) {
        if (strcmp(r.fld[gcol], "all") == 0)
            continue;
        group_row g = { 0 };
        snprintf(g.name, sizeof g.name, "%s", r.fld[gcol]);
        for (int c = 0; rc == 0 && c < G_N; c++) {
            const char *f = r.fld[col[c]];
            char *end;
            g.v[c] = *f ? strtod(f, &end) : NAN;
            if (*f && (*end || !isfinite(g.v[c]) || g.v[c] < 0)) {
                snprintf(err, errlen, "%s:%ld: column '%s': '%s' is not a valid value", path,
                         r.lineno, group_cols[c], f);
                rc = RWY_EINPUT;
            }
        }
        if (rc != 0)
            break;
        if (RWY_GROW(*out, *n + 1, cap) != 0) {
            rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
            break;
        }
        (*out)[(*n)++] = g;
    }
    rwy_csv_close(&r);
    if (rc == 0 && *n == 0) {
        snprintf(err, errlen, "%s: no groups", path);
        rc = RWY_EINPUT;
    }
    if (rc != 0) {
        free(*out);
        *out = NULL;
        return rc;
    }
    if (*n > 1)
        qsort(*out, *n, sizeof **out, by_flights);
    return 0;
}

int rwy_fig_atc_groups(rwy_canvas *cv, const rwy_fig_opts *o, char *err, size_t errlen)
{
    if (!o->input) {
        snprintf(err, errlen, "--input: give the CSV of atc eval --format csv");
        return RWY_EINPUT;
    }
    group_row *g;
    size_t n;
    int rc = read_groups(o->input, &g, &n, err, errlen);
    if (rc != 0)
        return rc;
    static const struct { int demo; bool higher_better; const char *label; } panels[3] = {
        { G_THR0, true, "Throughput [aircraft/h]" },
        { G_IMM0, true, "Immediate-turn fraction" },
        { G_HOLD0, false, "Mean holding distance [km]" },
    };
    /* red where the plan does better, blue where worse (the paper's) */
    const rwy_rgb better = { 0.84, 0.15, 0.16 }, worse = { 0.12, 0.47, 0.71 };
    const rwy_rgb grey = { 0.25, 0.25, 0.25 };
    cairo_t *cr = cv->cr;
    double f = o->font;
    rwy_axes ax[3];
    char titles[3][160];
    const char *tp[3];
    double most = 1;
    for (int p = 0; p < 3; p++) {
        snprintf(titles[p], sizeof titles[p], "%s: %zu groups by number of arrivals (%g to %g)",
                 panels[p].label, n, g[0].v[G_FLIGHTS], g[n - 1].v[G_FLIGHTS]);
        tp[p] = titles[p];
        for (size_t i = 0; i < n; i++)
            for (int k = 0; k < 2; k++)
                if (isfinite(g[i].v[panels[p].demo + k]))
                    most = fmax(most, g[i].v[panels[p].demo + k]);
    }
    /* groups at their number of arrivals; groups of one count side by side */
    double *gx = malloc((n + 1) * sizeof *gx), xmax = 1;
    if (!gx) {
        free(g);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    for (size_t i = 0; i < n; i++) {
        size_t same = 0, before = 0;
        for (size_t j = 0; j < n; j++)
            if (g[j].v[G_FLIGHTS] == g[i].v[G_FLIGHTS]) {
                same++;
                before += j < i;
            }
        gx[i] = g[i].v[G_FLIGHTS] + (same > 1 ? 0.5 * ((double)before / (double)(same - 1) - 0.5)
                                              : 0);
        xmax = fmax(xmax, g[i].v[G_FLIGHTS]);
    }
    const rwy_rgb plan_c = rwy_palette(2), demo_c = rwy_palette(4);
    rwy_legend_entry le[4] = {
        { "plan", { .color = plan_c, .marker = RWY_CIRCLE, .marker_size = 5 }, false },
        { "demonstration", { .color = demo_c, .marker = RWY_SQUARE, .marker_size = 5 }, false },
        { "plan better", { .color = better, .width = 1.6 }, false },
        { "plan worse", { .color = worse, .width = 1.6 }, false },
    };
    /* each panel's title names its metric and unit (a y label as well
     * would not fit along a short panel); the x axis is the bottom one's;
     * the key below when every corner of the first panel has points */
    rwy_panel_text pt = { .font = f, .xlabel = "Arrivals in the group [aircraft]",
                          .titles = tp, .ylo = 0, .yhi = most * 1.05 };
    rwy_panels_fit(cr, cv->width, cv->height, 3, 1, &pt, ax);
    double *px = malloc((2 * n + 1) * sizeof *px), *py = malloc((2 * n + 1) * sizeof *py);
    if (!px || !py) {
        free(px);
        free(py);
        free(gx);
        free(g);
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    }
    /* each panel's data range */
    double ytop[3];
    for (int p = 0; p < 3; p++) {
        int d = panels[p].demo;
        double top = 0;
        for (size_t i = 0; i < n; i++)
            top = fmax(top, fmax(isfinite(g[i].v[d]) ? g[i].v[d] : 0,
                                 isfinite(g[i].v[d + 1]) ? g[i].v[d + 1] : 0));
        double tk[32], step;
        rwy_nice_ticks(0, top > 0 ? top : 1, 5, tk, 32, &step);
        ytop[p] = d == G_IMM0 ? 1.05 : ceil((top > 0 ? top : 1) / step - 1e-9) * step * 1.05;
    }
    size_t np = 0;
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 2; k++)
            if (isfinite(g[i].v[G_THR0 + k])) {
                px[np] = gx[i];
                py[np++] = g[i].v[G_THR0 + k];
            }
    int corner = 2;
    rwy_axes a0 = { ax[0].x, ax[0].y, ax[0].w, ax[0].h, 0, xmax + 1, 0, ytop[0] };
    bool below = !rwy_legend_inside(cr, &a0, le, 4, f * 0.85, px, py, np, &corner);
    if (below) {
        double lw = cv->width - ax[0].x - f;
        pt.bottom = rwy_legend_below_height(cr, le, 4, lw, f * 0.85) + f * 0.5;
        rwy_panels_fit(cr, cv->width, cv->height, 3, 1, &pt, ax);
        rwy_legend_below(cr, ax[0].x, cv->height - pt.bottom, lw, le, 4, f * 0.85);
    }
    for (int p = 0; p < 3; p++) {
        int d = panels[p].demo;
        rwy_axes *a = &ax[p];
        a->x0 = 0;
        a->x1 = xmax + 1;
        a->y0 = 0;
        a->y1 = ytop[p];
        for (size_t i = 0; i < n; i++) {
            double x[2] = { gx[i], gx[i] }, y[2] = { g[i].v[d], g[i].v[d + 1] };
            if (!isfinite(y[0]) || !isfinite(y[1]))
                continue;
            bool up = y[1] > y[0], same = fabs(y[1] - y[0]) < 1e-12;
            rwy_style seg = { .color = same ? grey : (up == panels[p].higher_better ? better : worse),
                              .width = 1.6 };
            rwy_plot_line(cr, a, x, y, 2, &seg);
        }
        for (int k = 0; k < 2; k++) {
            double xs[1], ys[1];
            rwy_style m = { .color = k ? plan_c : demo_c, .marker = k ? RWY_CIRCLE : RWY_SQUARE,
                            .marker_size = 5, .alpha = 0.9 };
            for (size_t i = 0; i < n; i++) {
                xs[0] = gx[i];
                ys[0] = g[i].v[d + k];
                if (isfinite(ys[0]))
                    rwy_plot_markers(cr, a, xs, ys, 1, &m);
            }
        }
        rwy_axis_opts ao = { .xlabel = p == 2 ? pt.xlabel : NULL,
                             .title = tp[p], .title_size = pt.title_size, .font = f,
                             .grid = true, .hide_xticklabels = p < 2 };
        rwy_axes_draw(cr, a, &ao);
        if (p == 0 && !below)
            rwy_legend(cr, a, le, 4, corner, f * 0.85);
    }
    free(px);
    free(py);
    free(gx);
    free(g);
    return 0;
}
