/* draw.c: the panels of the live view.
 *
 *   title bar       mode, P_A, simulated time, speed, running or paused
 *   approach        runway, final, merge point, the 180 degree turn, the
 *                   downwind leg and its holding racetrack, every aircraft
 *                   near the field coloured by phase, scaled to the width
 *   link            the last minutes of up and down time, and each second
 *                   with a message attempt (through or cut)
 *   parameters      every knob, its value and unit, the selected one
 *                   highlighted; arrival rates as Lambda and beta
 *   metrics         throughput since the start and over the last hour with
 *                   beta_max beside it, immediate turns, holding, the
 *                   queue, and a sparkline of throughput per interval
 *   events          merges, failed checks, holds, outages, changes
 *   status line     messages, the value being typed, key hints
 *
 * Colour where the terminal has it; attributes (bold, reverse, dim) carry
 * the same distinctions in monochrome.  ASCII stands in for the symbols
 * when the terminal does not take UTF-8.
 */
#include <curses.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../src/theory.h"
#include "tui.h"

#define MIN_COLS 80
#define MIN_ROWS 24
#define V_NM_S (140.0 / 3600.0)
#define X_MERGE 4.0

void tui_colors_init(tui *t)
{
    t->color = has_colors();
    if (!t->color)
        return;
    start_color();
    use_default_colors();
    init_pair(TUI_C_FINAL, COLOR_BLUE, -1);
    init_pair(TUI_C_HOLD, COLOR_YELLOW, -1);
    init_pair(TUI_C_TURN, COLOR_GREEN, -1);
    init_pair(TUI_C_LANDED, COLOR_WHITE, -1);
    init_pair(TUI_C_ENTER, COLOR_MAGENTA, -1);
    init_pair(TUI_C_UP, COLOR_GREEN, -1);
    init_pair(TUI_C_DOWN, COLOR_RED, -1);
    init_pair(TUI_C_OK, COLOR_GREEN, -1);
    init_pair(TUI_C_BAD, COLOR_RED, -1);
    init_pair(TUI_C_SEL, COLOR_BLACK, COLOR_CYAN);
    init_pair(TUI_C_TITLE, COLOR_CYAN, -1);
    init_pair(TUI_C_DIM, COLOR_WHITE, -1);
}

/* The attribute for a colour pair, or its monochrome stand-in. */
static attr_t attr_of(const tui *t, int c)
{
    if (c == 0)
        return A_NORMAL;
    if (t->color)
        return (attr_t)COLOR_PAIR(c) | (c == TUI_C_SEL ? A_BOLD : 0);
    switch (c) {
    case TUI_C_HOLD: case TUI_C_BAD: case TUI_C_TITLE: return A_BOLD;
    case TUI_C_TURN: return A_UNDERLINE;
    case TUI_C_LANDED: case TUI_C_DIM: return A_DIM;
    case TUI_C_SEL: case TUI_C_DOWN: return A_REVERSE;
    default: return A_NORMAL;
    }
}

/* Writes UTF-8 text at (y, x), clipped to w columns (one per character:
 * every symbol used here is one column wide). */
static void put(int y, int x, int w, attr_t a, const char *s)
{
    if (w <= 0 || y < 0 || y >= LINES || x >= COLS)
        return;
    wchar_t ws[512];
    size_t n = mbstowcs(ws, s, 511);
    if (n == (size_t)-1) {
        /* not valid in this locale: show it byte for byte */
        attron(a);
        mvaddnstr(y, x, s, w);
        attroff(a);
        return;
    }
    if ((int)n > w)
        n = (size_t)w;
    if (x + (int)n > COLS)
        n = (size_t)(COLS - x);
    attron(a);
    mvaddnwstr(y, x, ws, (int)n);
    attroff(a);
}

static void putf(int y, int x, int w, attr_t a, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static void putf(int y, int x, int w, attr_t a, const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    put(y, x, w, a, buf);
}

static const char *sym(const tui *t, const char *utf8, const char *ascii)
{
    return t->utf8 ? utf8 : ascii;
}

static void clock_text(double s, char *buf, size_t n)
{
    long v = (long)floor(s);
    int h = (int)(v / 3600 % 100000), m = (int)(v / 60 % 60), sec = (int)(v % 60);
    snprintf(buf, n, "%02d:%02d:%02d", h, m, sec);
}

/* A horizontal rule with a title. */
static void rule(const tui *t, int y, int x, int w, const char *title)
{
    for (int i = 0; i < w; i++)
        put(y, x + i, 1, attr_of(t, TUI_C_DIM), sym(t, "─", "-"));
    putf(y, x + 1, w - 2, attr_of(t, TUI_C_TITLE) | A_BOLD, " %s ", title);
}

/* ---- the approach -------------------------------------------------------- */

typedef struct scene {
    int top, left, w, h;      /* the panel */
    int row_final, row_dw;
    double x_lo, x_hi;
} scene;

static int col_of(const scene *s, double x)
{
    return s->left + (int)lround((x - s->x_lo) / (s->x_hi - s->x_lo) * (s->w - 1));
}

static void glyph(const tui *t, const scene *s, int y, double x, const char *g,
                  int color, const char *label, int label_dy)
{
    int c = col_of(s, x);
    if (c < s->left || c >= s->left + s->w || y < s->top || y >= s->top + s->h)
        return;
    put(y, c, 1, attr_of(t, color) | A_BOLD, g);
    if (label && y + label_dy >= s->top && y + label_dy < s->top + s->h) {
        int lw = (int)strlen(label);
        int lc = c - lw / 2;
        if (lc < s->left)
            lc = s->left;
        put(y + label_dy, lc, lw, attr_of(t, color), label);
    }
}

static void draw_approach(tui *t, int top, int h)
{
    const rwy_params *p = rwy_engine_params(t->e);
    double now = rwy_engine_now(t->e);
    scene s = { .top = top, .left = 1, .w = COLS - 2, .h = h };
    double vis = p->tbase + 2 * p->tsep;
    s.x_lo = -1.9;
    s.x_hi = X_MERGE + V_NM_S * vis + 0.4;
    s.row_final = top + h - 3;
    s.row_dw = top + 2;
    if (s.row_final - s.row_dw < 2)
        s.row_dw = s.row_final - 2;
    double r = V_NM_S * p->tbase / M_PI;
    int cm = col_of(&s, X_MERGE);
    attr_t dim = attr_of(t, TUI_C_DIM);
    /* final and runway */
    for (int c = col_of(&s, 0); c < s.left + s.w; c++)
        put(s.row_final, c, 1, dim, sym(t, "─", "-"));
    for (int c = col_of(&s, -1.6); c < col_of(&s, 0); c++)
        put(s.row_final, c, 1, A_BOLD, sym(t, "█", "="));
    put(s.row_final + 1, col_of(&s, -1.6), 8, dim, "runway");
    put(s.row_final, cm, 1, A_BOLD, sym(t, "◉", "O"));
    put(s.row_final + 1, cm - 2, 12, dim, "merge");
    putf(s.row_final + 1, col_of(&s, X_MERGE + 1.0), 40, dim, "final %s straight-in",
         sym(t, "◀", "<"));
    /* downwind leg, racetrack, turn */
    double hold_x0 = X_MERGE - 2.2;
    for (int c = s.left; c < cm; c++)
        put(s.row_dw, c, 1, dim, sym(t, "─", "-"));
    putf(s.row_dw + 1, s.left, 24, dim, "downwind %s", sym(t, "▶", ">"));
    int c0 = col_of(&s, hold_x0);
    for (int c = c0; c < cm; c++)
        put(s.row_dw - 2, c, 1, attr_of(t, TUI_C_HOLD), sym(t, "─", "-"));
    put(s.row_dw - 2, c0 - 1, 1, attr_of(t, TUI_C_HOLD), sym(t, "╭", "("));
    put(s.row_dw - 1, c0 - 1, 1, attr_of(t, TUI_C_HOLD), sym(t, "│", "("));
    put(s.row_dw - 2, cm, 1, attr_of(t, TUI_C_HOLD), sym(t, "╮", ")"));
    put(s.row_dw - 1, cm, 1, attr_of(t, TUI_C_HOLD), sym(t, "│", ")"));
    put(s.row_dw - 1, c0 + 1, 10, attr_of(t, TUI_C_HOLD), "holding");
    double rc = r / (s.x_hi - s.x_lo) * (s.w - 1);   /* radius in columns */
    for (int k = 0; k <= 24; k++) {
        double phi = M_PI * k / 24;
        int y = s.row_dw + (int)lround((s.row_final - s.row_dw) * (1 - cos(phi)) / 2);
        int x = cm + (int)lround(rc * 1.6 * sin(phi));
        if (y != s.row_dw && y != s.row_final)
            put(y, x, 1, attr_of(t, TUI_C_TURN), sym(t, "·", "."));
    }
    putf((s.row_dw + s.row_final) / 2, cm + (int)lround(rc * 1.6) + 2, 30,
         attr_of(t, TUI_C_TURN), "180%s turn, T_base %g s", sym(t, "°", " deg"),
         p->tbase);

    /* aircraft */
    char lab[16];
    size_t nsi = rwy_engine_count(t->e, RWY_SI), ndw = rwy_engine_count(t->e, RWY_DW);
    for (size_t i = nsi; i-- > 0;) {
        const rwy_aircraft *a = rwy_engine_aircraft(t->e, RWY_SI, i);
        double x = X_MERGE + V_NM_S * (a->t_merge - now);
        if (x < 0)
            break;
        snprintf(lab, sizeof lab, "S%u", a->id);
        glyph(t, &s, s.row_final, x, sym(t, "◀", "<"),
              a->t_merge > now ? TUI_C_FINAL : TUI_C_LANDED, lab, -1);
    }
    int queue = 0;
    size_t first = ndw > 200 ? ndw - 200 : 0;
    for (size_t i = first; i < ndw; i++) {
        const rwy_aircraft *a = rwy_engine_aircraft(t->e, RWY_DW, i);
        snprintf(lab, sizeof lab, "D%u", a->id);
        if (now < a->t_entry) {
            double x = hold_x0 - 0.4 - V_NM_S * (a->t_entry - now);
            glyph(t, &s, s.row_dw, x, sym(t, "▶", ">"), TUI_C_ENTER, lab, -1);
        } else if (!a->merged || now < a->t_turn) {
            /* holding: along the racetrack's top, then its bottom */
            int slots = cm - c0 - 2;
            int k = queue++;
            if (k < slots / 4) {
                double x = X_MERGE - 0.15 - (double)k * 4 / (cm - c0) * (X_MERGE - hold_x0);
                glyph(t, &s, s.row_dw - 2, x, sym(t, "◀", "<"), TUI_C_HOLD, lab, -1);
            }
        } else if (now < a->t_merge) {
            double phi = M_PI * (now - a->t_turn) / p->tbase;
            int y = s.row_dw + (int)lround((s.row_final - s.row_dw) * (1 - cos(phi)) / 2);
            int x = cm + (int)lround(rc * 1.6 * sin(phi));
            put(y, x, 1, attr_of(t, TUI_C_TURN) | A_BOLD, sym(t, "●", "@"));
            put(y, x + 2, 6, attr_of(t, TUI_C_TURN), lab);
        } else {
            double x = X_MERGE - V_NM_S * (now - a->t_merge);
            if (x > 0)
                glyph(t, &s, s.row_final, x, sym(t, "◀", "<"), TUI_C_LANDED, lab, -1);
        }
    }
    if (queue > 0)
        putf(s.row_dw - 1, c0 + 9, 20, attr_of(t, TUI_C_HOLD) | A_BOLD, "(%d)", queue);
}

/* ---- the link strip --------------------------------------------------------- */

static void draw_link(tui *t, int y)
{
    double now = rwy_engine_now(t->e);
    int x0 = 7, w = COLS - x0 - 1;
    rule(t, y, 0, COLS, "link and messages, one column a second");
    put(y + 1, 1, 5, A_NORMAL, "link");
    put(y + 2, 1, 5, A_NORMAL, "msgs");
    for (int i = 0; i < w; i++) {
        double ts = now - (w - 1 - i) - 0.5;
        if (ts < 0)
            continue;
        int up = rwy_engine_link_up(t->e, ts);
        if (up >= 0)
            put(y + 1, x0 + i, 1, attr_of(t, up ? TUI_C_UP : TUI_C_DOWN),
                up ? sym(t, "█", "#") : sym(t, "▁", "_"));
        long sec = (long)floor(ts);
        if (sec > t->attempts_sec - TUI_LINK_SECONDS && sec <= t->attempts_sec) {
            unsigned char m = t->attempts[sec % TUI_LINK_SECONDS];
            if (m & 2)
                put(y + 2, x0 + i, 1, attr_of(t, TUI_C_OK), sym(t, "✓", "v"));
            else if (m & 1)
                put(y + 2, x0 + i, 1, attr_of(t, TUI_C_BAD), sym(t, "·", "."));
        }
    }
}

/* ---- parameters, metrics, events ------------------------------------------------ */

static void draw_params(tui *t, int y, int x, int w, int h)
{
    const rwy_params *p = rwy_engine_params(t->e);
    rule(t, y, x, w, "parameters");
    char val[96];
    for (size_t k = 0; k < tui_n_knobs && (int)k + 1 < h - 1; k++) {
        bool sel = k == t->knob;
        tui_knob_value(t, k, val, sizeof val);
        attr_t a = sel ? attr_of(t, TUI_C_SEL) : A_NORMAL;
        char line[160];
        snprintf(line, sizeof line, "%s %-9s %s", sel ? sym(t, "▸", ">") : " ",
                 t->utf8 ? tui_knobs[k].label : tui_knobs[k].ascii, val);
        if (sel && t->typing)
            snprintf(line, sizeof line, "%s %-9s = %s_", sym(t, "▸", ">"),
                     t->utf8 ? tui_knobs[k].label : tui_knobs[k].ascii, t->input);
        putf(y + 1 + (int)k, x + 1, w - 2, a, "%-*s", w - 2, line);
    }
    int r = y + 1 + (int)tui_n_knobs;
    if (r < y + h)
        putf(r, x + 1, w - 2, A_BOLD, "  mode      %s  (v)", rwy_mode_name(p->mode));
    if (r + 1 < y + h)
        putf(r + 1, x + 1, w - 2, attr_of(t, TUI_C_DIM), "  seed %llu, %s engine",
             (unsigned long long)t->seed, rwy_engine_kind_name(rwy_engine_kind_of(t->e)));
}

/* A metric with `dec` decimals, or "-" when undefined. */
static void fmt_metric(double v, int dec, char *buf, size_t n)
{
    if (isnan(v))
        snprintf(buf, n, "-");
    else
        snprintf(buf, n, "%.*f", dec, v);
}

static void draw_metrics(tui *t, int y, int x, int w, int h)
{
    const rwy_params *p = rwy_engine_params(t->e);
    double now = rwy_engine_now(t->e);
    rule(t, y, x, w, "metrics");
    rwy_metrics all, hour;
    rwy_engine_metrics(t->e, 0, fmax(now, 1e-9), &all);
    rwy_engine_metrics(t->e, fmax(0, now - 3600), fmax(now, 1e-9), &hour);
    double bsi = rwy_beta_from_lambda(p->lambda_si, p->tsep);
    double bdw = rwy_beta_from_lambda(p->lambda_dw, p->tsep);
    char a[32], b[32];
    putf(y + 1, x + 1, w - 2, A_NORMAL, "%-15s %8s %8s", "", "so far", "last h");
    fmt_metric(now > 0 ? all.throughput : NAN, 1, a, sizeof a);
    fmt_metric(now > 0 ? hour.throughput : NAN, 1, b, sizeof b);
    putf(y + 2, x + 1, w - 2, A_BOLD, "%-15s %8s %8s /h", "throughput", a, b);
    putf(y + 3, x + 1, w - 2, attr_of(t, TUI_C_DIM), "  %s_max %.1f /h, demand %.1f /h",
         sym(t, "β", "beta"), rwy_theory_beta_max_lambda(p->lambda_si, p->tsep), bsi + bdw);
    fmt_metric(all.immediate_fraction, 3, a, sizeof a);
    fmt_metric(hour.immediate_fraction, 3, b, sizeof b);
    putf(y + 4, x + 1, w - 2, A_NORMAL, "%-15s %8s %8s", "immediate turns", a, b);
    fmt_metric(all.mean_hold, 0, a, sizeof a);
    fmt_metric(hour.mean_hold, 0, b, sizeof b);
    putf(y + 5, x + 1, w - 2, A_NORMAL, "%-15s %8s %8s s", "mean holding", a, b);
    int queue = 0;
    size_t ndw = rwy_engine_count(t->e, RWY_DW);
    for (size_t i = ndw; i-- > 0;) {
        const rwy_aircraft *d = rwy_engine_aircraft(t->e, RWY_DW, i);
        if (d->merged && d->t_turn <= now)
            break;
        queue += d->t_entry <= now;
    }
    putf(y + 6, x + 1, w - 2, attr_of(t, TUI_C_HOLD), "%-15s %8d", "holding now", queue);
    putf(y + 7, x + 1, w - 2, A_NORMAL, "%-15s %8llu", "landed",
         (unsigned long long)(all.n_si + all.n_merged));
    /* sparkline: throughput per interval, newest on the right */
    if (h > 9) {
        static const char *const bars[8] = { "▁", "▂", "▃", "▄", "▅", "▆", "▇", "█" };
        static const char *const abar[8] = { "_", ".", ":", "-", "=", "+", "*", "#" };
        int n = w - 4;
        double iv = t->spark_interval;
        putf(y + 8, x + 1, w - 2, attr_of(t, TUI_C_DIM), "per %g min, up to 56 /h:",
             iv / 60);
        for (int i = 0; i < n; i++) {
            double hi = floor(now / iv) * iv - (double)(n - 1 - i) * iv;
            if (hi <= 0)
                continue;
            rwy_metrics m;
            rwy_engine_metrics(t->e, hi - iv, hi, &m);
            int lv = (int)floor(m.throughput / (3600.0 / p->tsep) * 8);
            lv = lv < 0 ? 0 : lv > 7 ? 7 : lv;
            put(y + 9, x + 2 + i, 1, attr_of(t, TUI_C_FINAL), t->utf8 ? bars[lv] : abar[lv]);
        }
    }
}

static void draw_events(tui *t, int y, int x, int w, int h)
{
    rule(t, y, x, w, "events");
    int rows = h - 1;
    size_t shown = t->log_n < (size_t)rows ? t->log_n : (size_t)rows;
    for (size_t i = 0; i < shown; i++) {
        size_t idx = (t->log_head + TUI_LOG - shown + i) % TUI_LOG;
        const tui_log_line *l = &t->log[idx];
        char clk[32];
        clock_text(l->t, clk, sizeof clk);
        putf(y + 1 + (int)i, x + 1, w - 2, attr_of(t, l->color), "%s %s", clk, l->text);
    }
}

/* ---- the frame ------------------------------------------------------------------ */

static void draw_help(tui *t)
{
    int n = 0;
    for (size_t i = 0; i < tui_n_keys; i++)
        n += tui_keys[i].help != NULL;
    int h = n + 4, w = 60;
    int y0 = (LINES - h) / 2, x0 = (COLS - w) / 2;
    for (int r = 0; r < h; r++)
        putf(y0 + r, x0, w, A_REVERSE, "%*s", w, "");
    putf(y0 + 1, x0 + 2, w - 4, A_REVERSE | A_BOLD, "rwycap live view: keys");
    int r = y0 + 2;
    for (size_t i = 0; i < tui_n_keys; i++)
        if (tui_keys[i].help)
            putf(++r, x0 + 2, w - 4, A_REVERSE, "%-10s %s", tui_keys[i].name,
                 tui_keys[i].help);
}

void tui_draw(tui *t)
{
    erase();
    if (COLS < MIN_COLS || LINES < MIN_ROWS) {
        putf(LINES / 2, 0, COLS, A_BOLD, "terminal too small: %dx%d, need %dx%d",
             COLS, LINES, MIN_COLS, MIN_ROWS);
        putf(LINES / 2 + 1, 0, COLS, A_NORMAL, "enlarge it, or q to quit");
        return;
    }
    const rwy_params *p = rwy_engine_params(t->e);
    double now = rwy_engine_now(t->e);
    char clk[32];
    clock_text(now, clk, sizeof clk);
    putf(0, 0, COLS, A_REVERSE | A_BOLD,
         " rwycap live %s %s %s P_A %g %s t %s %s %gx %s %s%-*s", sym(t, "·", "|"),
         rwy_mode_name(p->mode), sym(t, "·", "|"), p->pa, sym(t, "·", "|"), clk,
         sym(t, "·", "|"), t->speed, sym(t, "·", "|"),
         t->paused ? "paused" : t->behind ? "running (behind)" : "running", COLS, "");
    int approach_h = (LINES - 2) * 2 / 5;
    if (approach_h < 8)
        approach_h = 8;
    draw_approach(t, 1, approach_h);
    int link_y = 1 + approach_h;
    draw_link(t, link_y);
    int py = link_y + 3, ph = LINES - 1 - py;
    int pw = 38, mw = 36;
    draw_params(t, py, 0, pw, ph);
    draw_metrics(t, py, pw, mw, ph);
    draw_events(t, py, pw + mw, COLS - pw - mw, ph);
    /* status line */
    double real = tui_real_now();
    if (t->typing)
        putf(LINES - 1, 0, COLS, A_BOLD, " type a value, Enter applies, Esc cancels: %s_",
             t->input);
    else if (real < t->status_until)
        putf(LINES - 1, 0, COLS, A_BOLD, " %s", t->status);
    else
        putf(LINES - 1, 0, COLS, attr_of(t, TUI_C_DIM),
             " ? help  %s%s select  +/- change  Enter type  Space pause  < > speed  "
             "v voice/datalink  q quit", sym(t, "↑", "^"), sym(t, "↓", "v"));
    if (t->help)
        draw_help(t);
}
