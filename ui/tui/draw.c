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

#include "../../src/pairs.h"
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

void tui_clock_text(double s, char *buf, size_t n)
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

/* ---- the layout ------------------------------------------------------------ */

typedef struct region {
    int y, x, h, w;
} region;

/* Where each panel goes: the knobs, the mode and the key line always (the
 * parameters column, 13 rows, fits 80x24); then the approach and the link
 * strip; the metrics and the estimate beside the knobs; what is left to
 * the trend charts (below them) and the event log (at the right).  A
 * panel that gets no room is not drawn. */
typedef struct layout {
    region approach, link, params, metrics, estimate, trends, curve, events;
    bool legend;             /* the approach has a legend row */
    bool link_msgs;          /* the link strip shows message attempts */
    bool seed_line;          /* the parameters end with the seed and engine */
} layout;

#define PARAMS_W 36
#define COL2_W 44
#define PARAMS_H ((int)tui_n_knobs + 2)   /* rule, knobs, mode */
/* the least the knob block takes: it scrolls to the selected knob when the
 * screen has fewer rows (80x24 shows 11 of them) */
#define PARAMS_MIN_H 13
#define METRICS_H 8
#define ESTIMATE_H 5
#define EVENTS_MIN_W 24

static void layout_make(layout *L)
{
    *L = (layout){ 0 };
    int H = LINES - 2;              /* between the title and the key line */
    int low = PARAMS_MIN_H;         /* the knob block, at the least */
    if (METRICS_H + ESTIMATE_H > low)
        low = METRICS_H + ESTIMATE_H;
    /* the approach and the link take ~45% of a tall screen, never less
     * than 9 rows (7 for the picture, 2 for the link), at most 18 */
    int mid = H * 40 / 100;
    if (mid < 9)
        mid = 9;
    if (mid > 18)
        mid = 18;   /* a taller picture shows nothing more */
    if (mid > H - low)
        mid = H - low;
    int link_h = mid >= 12 ? 3 : 2;
    L->link_msgs = link_h == 3;
    L->approach = (region){ 1, 0, mid - link_h, COLS };
    L->legend = L->approach.h >= 8;
    L->link = (region){ 1 + mid - link_h, 0, link_h, COLS };
    int y = 1 + mid, B = H - mid;
    L->seed_line = B > PARAMS_H;
    L->params = (region){ y, 0, L->seed_line ? PARAMS_H + 1 : B < PARAMS_H ? B : PARAMS_H,
                          PARAMS_W };
    L->metrics = (region){ y, PARAMS_W, METRICS_H, COL2_W };
    L->estimate = (region){ y + METRICS_H, PARAMS_W, ESTIMATE_H, COL2_W };
    int used = L->params.h > METRICS_H + ESTIMATE_H ? L->params.h : METRICS_H + ESTIMATE_H;
    if (B - used >= 6)
        L->trends = (region){ y + used, 0, B - used, PARAMS_W + COL2_W };
    int ew = COLS - PARAMS_W - COL2_W;
    /* a wide terminal: the estimate's curve against beta_DW above the log */
    int ch = TUI_CURVE_PTS + 2;
    if (ew >= 60 && B >= ch + 8) {
        L->curve = (region){ y, PARAMS_W + COL2_W, ch, ew };
        y += ch;
        B -= ch;
    }
    if (ew >= EVENTS_MIN_W)
        L->events = (region){ y, PARAMS_W + COL2_W, B, ew };
}

/* ---- the approach -------------------------------------------------------- */

/* One geometry for the picture: the final approach along a row, the merge
 * point on it, the downwind leg a row above the turn's top, and the 180
 * degree turn as the path from the downwind leg's end (at the merge
 * point's column) right to the turn's far column, down it, and back along
 * the final row to the merge point, so that its ends meet both.  Positions
 * in nautical miles map to columns; the turn's rows are the panel's. */
typedef struct scene {
    int top, left, w, h;      /* the panel */
    int row_final, row_dw;
    int col_merge, col_far;   /* the turn spans these columns */
    double x_lo, x_hi;
} scene;

static int col_of(const scene *s, double x)
{
    return s->left + (int)lround((x - s->x_lo) / (s->x_hi - s->x_lo) * (s->w - 1));
}

static bool in_panel(const scene *s, int y, int c)
{
    return c >= s->left && c < s->left + s->w && y >= s->top && y < s->top + s->h;
}

static void glyph(const tui *t, const scene *s, int y, double x, const char *g,
                  int color, const char *label, int label_dy)
{
    int c = col_of(s, x);
    if (!in_panel(s, y, c))
        return;
    put(y, c, 1, attr_of(t, color) | A_BOLD, g);
    if (label && y + label_dy >= s->top && y + label_dy < s->top + s->h) {
        int ly = y + label_dy, lw = (int)strlen(label);
        int lc = c - lw / 2;
        if (lc < s->left)
            lc = s->left;
        /* not over the turn's side: beside it, on the side of the aircraft */
        if (ly > s->row_dw && ly < s->row_final && lc <= s->col_far && lc + lw > s->col_far)
            lc = c < s->col_far ? s->col_far - lw : s->col_far + 1;
        put(ly, lc, lw, attr_of(t, color), label);
    }
}

/* The cell of the turn's path at fraction f of it (0 at the downwind
 * leg's end, 1 at the merge point). */
static void turn_cell(const scene *s, double f, int *y, int *c)
{
    int r = s->col_far - s->col_merge, v = s->row_final - s->row_dw;
    double len = 2.0 * r + v, d = fmin(fmax(f, 0), 1) * len;
    if (d <= r) {
        *y = s->row_dw;
        *c = s->col_merge + (int)lround(d);
    } else if (d <= r + v) {
        *y = s->row_dw + (int)lround(d - r);
        *c = s->col_far;
    } else {
        *y = s->row_final;
        *c = s->col_far - (int)lround(d - r - v);
    }
}

static void draw_turn(const tui *t, const scene *s)
{
    attr_t a = attr_of(t, TUI_C_TURN);
    for (int c = s->col_merge + 1; c < s->col_far; c++) {
        put(s->row_dw, c, 1, a, sym(t, "─", "-"));
        put(s->row_final, c, 1, a, sym(t, "─", "-"));
    }
    put(s->row_dw, s->col_far, 1, a, sym(t, "╮", "+"));
    for (int y = s->row_dw + 1; y < s->row_final; y++)
        put(y, s->col_far, 1, a, sym(t, "│", "|"));
    put(s->row_final, s->col_far, 1, a, sym(t, "╯", "+"));
}

static void draw_legend(const tui *t, int y, int x, int w)
{
    static const struct { int color; const char *utf8, *ascii, *what; } items[] = {
        { TUI_C_FINAL, "◀", "<", "on final" },   { TUI_C_ENTER, "▶", ">", "entering" },
        { TUI_C_HOLD, "◀", "<", "holding" },     { TUI_C_TURN, "●", "@", "turning" },
        { TUI_C_LANDED, "◀", "<", "past the merge" },
    };
    int c = x;
    for (size_t i = 0; i < sizeof items / sizeof items[0]; i++) {
        int len = (int)strlen(items[i].what) + 4;
        if (c + len > x + w)
            break;
        put(y, c, 1, attr_of(t, items[i].color) | A_BOLD,
            t->utf8 ? items[i].utf8 : items[i].ascii);
        put(y, c + 2, len - 2, attr_of(t, TUI_C_DIM), items[i].what);
        c += len;
    }
}

static void draw_approach(tui *t, const layout *L)
{
    const rwy_params *p = rwy_engine_params(t->e);
    double now = rwy_engine_now(t->e);
    const region *b = &L->approach;
    int rows = b->h - (L->legend ? 1 : 0);
    scene s = { .top = b->y, .left = 1, .w = b->w - 2, .h = rows };
    /* the part of final the engine keeps fixed: T_base and the widest
     * pair twice (pairs.h; T_sep in the paper's model) */
    rwy_pairs q;
    (void)rwy_pairs_init(&q, p);
    double vis = p->tbase + 2 * rwy_pairs_widest(&q);
    s.x_lo = -1.9;
    s.x_hi = X_MERGE + V_NM_S * vis + 0.4;
    /* rows: holding labels, the racetrack, its caption, the downwind leg,
     * the turn's rows, final, final's captions */
    s.row_dw = b->y + 3;
    s.row_final = b->y + rows - 2;
    if (s.row_final - s.row_dw < 2)
        s.row_final = s.row_dw + 2;
    s.col_merge = col_of(&s, X_MERGE);
    double r = V_NM_S * p->tbase / M_PI;
    int rc = (int)lround(r / (s.x_hi - s.x_lo) * (s.w - 1));
    /* narrow, so that its foot on final sits by the merge marker (the
     * turn's width in the model, 2r across, is the rows between) */
    s.col_far = s.col_merge + (rc < 2 ? rc < 1 ? 1 : rc : 2);
    attr_t dim = attr_of(t, TUI_C_DIM);
    /* final and runway */
    for (int c = col_of(&s, 0); c < s.left + s.w; c++)
        put(s.row_final, c, 1, dim, sym(t, "─", "-"));
    for (int c = col_of(&s, -1.6); c < col_of(&s, 0); c++)
        put(s.row_final, c, 1, A_BOLD, sym(t, "█", "="));
    put(s.row_final + 1, col_of(&s, -1.6), 8, dim, "runway");
    putf(s.row_final + 1, s.col_far + 2, 40, dim, "final %s straight-in", sym(t, "◀", "<"));
    /* downwind leg and racetrack, the turn joining them to the merge */
    double hold_x0 = X_MERGE - 2.2;
    for (int c = s.left; c < s.col_merge; c++)
        put(s.row_dw, c, 1, dim, sym(t, "─", "-"));
    putf(s.row_dw + 1, s.left, 24, dim, "downwind %s", sym(t, "▶", ">"));
    int c0 = col_of(&s, hold_x0), cm = s.col_merge;
    attr_t hold = attr_of(t, TUI_C_HOLD);
    for (int c = c0; c < cm; c++)
        put(s.row_dw - 2, c, 1, hold, sym(t, "─", "-"));
    put(s.row_dw - 2, c0 - 1, 1, hold, sym(t, "╭", "("));
    put(s.row_dw - 1, c0 - 1, 1, hold, sym(t, "│", "("));
    put(s.row_dw - 2, cm, 1, hold, sym(t, "╮", ")"));
    put(s.row_dw - 1, cm, 1, hold, sym(t, "│", ")"));
    draw_turn(t, &s);
    put(s.row_dw, cm, 1, attr_of(t, TUI_C_TURN), sym(t, "─", "-"));
    put(s.row_final, cm, 1, A_BOLD, sym(t, "◉", "O"));
    put(s.row_final + 1, cm - 2, 6, dim, "merge");
    putf(s.row_dw, s.col_far + 2, 30, attr_of(t, TUI_C_TURN), "180%s turn, T_base %g s",
         sym(t, "°", " deg"), p->tbase);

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
    /* holding aircraft along the racetrack, first in line nearest the
     * turn, each labelled above while labels keep apart */
    int queue = 0, slots = (cm - c0 - 1) / 4, last_label = cm + 8;
    /* from a little before the first still holding (they turn in entry
     * order): however long the queue, its head is drawn nearest the turn
     * and the count is the whole of it */
    size_t q0 = ndw;
    while (q0 > 0) {
        const rwy_aircraft *a = rwy_engine_aircraft(t->e, RWY_DW, q0 - 1);
        if (a->merged && a->t_turn <= now)
            break;
        q0--;
    }
    size_t first = q0 > 40 ? q0 - 40 : 0;
    for (size_t i = first; i < ndw; i++) {
        const rwy_aircraft *a = rwy_engine_aircraft(t->e, RWY_DW, i);
        snprintf(lab, sizeof lab, "D%u", a->id);
        if (now < a->t_entry) {
            double x = hold_x0 - 0.4 - V_NM_S * (a->t_entry - now);
            glyph(t, &s, s.row_dw, x, sym(t, "▶", ">"), TUI_C_ENTER, lab, -1);
        } else if (!a->merged || now < a->t_turn) {
            int k = queue++;
            if (k < slots) {
                int c = cm - 1 - 4 * k;
                put(s.row_dw - 2, c, 1, hold | A_BOLD, sym(t, "◀", "<"));
                int lc = c - (int)strlen(lab) / 2;
                if (s.row_dw - 3 >= s.top && lc + (int)strlen(lab) < last_label) {
                    put(s.row_dw - 3, lc, (int)strlen(lab), hold, lab);
                    last_label = lc - 1;
                }
            }
        } else if (now < a->t_merge) {
            int y, c;
            turn_cell(&s, (now - a->t_turn) / p->tbase, &y, &c);
            put(y, c, 1, attr_of(t, TUI_C_TURN) | A_BOLD, sym(t, "●", "@"));
            if (c + 2 + (int)strlen(lab) < s.left + s.w && y != s.row_final)
                put(y, c + 2, 6, attr_of(t, TUI_C_TURN), lab);
        } else {
            double x = X_MERGE - V_NM_S * (now - a->t_merge);
            if (x > 0)
                glyph(t, &s, s.row_final, x, sym(t, "◀", "<"), TUI_C_LANDED, lab, -1);
        }
    }
    /* the ones beyond the drawn, where the racetrack has room to say so */
    char qt[48];
    snprintf(qt, sizeof qt, "holding %d (+%d)", queue, queue - slots);
    if (queue <= slots || (int)strlen(qt) > cm - c0 - 1)
        snprintf(qt, sizeof qt, "holding %d", queue);
    putf(s.row_dw - 1, c0 + 1, cm - c0 - 1, hold, "%s", qt);
    if (L->legend)
        draw_legend(t, b->y + b->h - 1, 2, b->w - 3);
}

/* ---- the link strip --------------------------------------------------------- */

static void draw_link(tui *t, const layout *L)
{
    double now = rwy_engine_now(t->e);
    int y = L->link.y, x0 = 7, w = COLS - x0 - 1;
    /* without an event log, its newest line heads the strip */
    char title[160] = "link and messages, one column a second";
    if (L->events.w == 0 && t->log_n > 0) {
        const tui_log_line *l = &t->log[(t->log_head + TUI_LOG - 1) % TUI_LOG];
        char clk[32];
        tui_clock_text(l->t, clk, sizeof clk);
        snprintf(title, sizeof title, "link %s last event %s %s", sym(t, "·", "|"), clk,
                 l->text);
    }
    rule(t, y, 0, COLS, title);
    put(y + 1, 1, 5, A_NORMAL, "link");
    if (L->link_msgs)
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
        if (L->link_msgs && sec > t->attempts_sec - TUI_LINK_SECONDS && sec <= t->attempts_sec) {
            unsigned char m = t->attempts[sec % TUI_LINK_SECONDS];
            if (m & 2)
                put(y + 2, x0 + i, 1, attr_of(t, TUI_C_OK), sym(t, "✓", "v"));
            else if (m & 1)
                put(y + 2, x0 + i, 1, attr_of(t, TUI_C_BAD), sym(t, "·", "."));
        }
    }
}

/* ---- parameters, metrics, estimate, trends, events ----------------------------- */

/* Whether knob k does nothing in the current mode (tau in datalink). */
static bool knob_idle(const rwy_params *p, size_t k)
{
    return p->mode == RWY_MODE_DATALINK && strncmp(tui_knobs[k].key, "tau-", 4) == 0;
}

static void draw_params(tui *t, const layout *L)
{
    const rwy_params *p = rwy_engine_params(t->e);
    const region *b = &L->params;
    int y = b->y, x = b->x, w = b->w;
    rule(t, y, x, w, t->rates_beta ? "parameters (rates as β: b)" : "parameters");
    char val[96];
    /* the knobs that fit, a window that keeps the selected one in it */
    int rows = b->h - 2 - (L->seed_line ? 1 : 0), n = (int)tui_n_knobs;
    if (rows > n)
        rows = n;
    int first = (int)t->knob - rows / 2;
    if (first > n - rows)
        first = n - rows;
    if (first < 0)
        first = 0;
    for (int i = 0; i < rows; i++) {
        size_t k = (size_t)(first + i);
        bool sel = k == t->knob;
        tui_knob_value(t, k, val, sizeof val);
        attr_t a = sel ? attr_of(t, TUI_C_SEL) : knob_idle(p, k) ? attr_of(t, TUI_C_DIM) | A_DIM
                                                                 : A_NORMAL;
        const char *label = tui_knob_label(t, k);
        char line[160];
        /* padded to 9 columns, not bytes: "Λ_SI" is 5 bytes wide 4 */
        int pad = 9;
        for (const char *c = label; *c; c++)
            pad += ((unsigned char)*c & 0xC0) == 0x80;
        if (sel && t->typing)
            snprintf(line, sizeof line, "%s %-*s = %s_", sym(t, "▸", ">"), pad, label, t->input);
        else
            snprintf(line, sizeof line, "%s %-*s %s", sel ? sym(t, "▸", ">") : " ", pad, label,
                     val);
        putf(y + 1 + i, x + 1, w - 2, a, "%-*s", w - 2, line);
        /* more above or below */
        if ((i == 0 && first > 0) || (i == rows - 1 && first + rows < n))
            put(y + 1 + i, x + w - 2, 1, attr_of(t, TUI_C_DIM),
                i == 0 && first > 0 ? sym(t, "↑", "^") : sym(t, "↓", "v"));
    }
    int r = y + 1 + rows;
    putf(r, x + 1, w - 2, A_BOLD, "  mode      %s  (v)", rwy_mode_name(p->mode));
    if (L->seed_line)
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

/* Downwind aircraft holding at now. */
static int holding_now(const tui *t, double now)
{
    int queue = 0;
    size_t ndw = rwy_engine_count(t->e, RWY_DW);
    for (size_t i = ndw; i-- > 0;) {
        const rwy_aircraft *d = rwy_engine_aircraft(t->e, RWY_DW, i);
        if (d->merged && d->t_turn <= now)
            break;
        queue += d->t_entry <= now;
    }
    return queue;
}

static void draw_metrics(tui *t, const layout *L)
{
    const rwy_params *p = rwy_engine_params(t->e);
    double now = rwy_engine_now(t->e);
    const region *bx = &L->metrics;
    int y = bx->y, x = bx->x, w = bx->w;
    rule(t, y, x, w, "metrics of this run");
    rwy_metrics all, hour;
    rwy_engine_metrics(t->e, 0, fmax(now, 1e-9), &all);
    rwy_engine_metrics(t->e, fmax(0, now - 3600), fmax(now, 1e-9), &hour);
    /* the closed forms with the fleet's pairs take a few ms: once a change */
    if (!t->theory_valid || memcmp(&t->theory_for, p, sizeof *p) != 0) {
        t->theory_for = *p;
        t->theory_valid = true;
        t->theory_bmax = rwy_theory_beta_max_params(p);
        t->theory_demand = rwy_theory_demand_params(p);
    }
    char a[32], b[32];
    putf(y + 1, x + 1, w - 2, A_NORMAL, "%-16s %8s %8s", "", "so far", "last h");
    fmt_metric(now > 0 ? all.throughput : NAN, 1, a, sizeof a);
    fmt_metric(now > 0 ? hour.throughput : NAN, 1, b, sizeof b);
    putf(y + 2, x + 1, w - 2, A_BOLD, "%-16s %8s %8s /h", "throughput", a, b);
    if (isfinite(t->theory_bmax))
        putf(y + 3, x + 1, w - 2, attr_of(t, TUI_C_DIM), "  %s_max %.1f /h, demand %.1f /h",
             sym(t, "β", "beta"), t->theory_bmax, t->theory_demand);
    else   /* pairs without the triangle inequality: no closed form */
        putf(y + 3, x + 1, w - 2, attr_of(t, TUI_C_DIM), "  %s_max n/a, demand %.1f /h",
             sym(t, "β", "beta"), t->theory_demand);
    fmt_metric(all.immediate_fraction, 3, a, sizeof a);
    fmt_metric(hour.immediate_fraction, 3, b, sizeof b);
    putf(y + 4, x + 1, w - 2, A_NORMAL, "%-16s %8s %8s", "immediate turns", a, b);
    fmt_metric(all.mean_hold, 0, a, sizeof a);
    fmt_metric(hour.mean_hold, 0, b, sizeof b);
    putf(y + 5, x + 1, w - 2, A_NORMAL, "%-16s %8s %8s s", "mean holding", a, b);
    putf(y + 6, x + 1, w - 2, attr_of(t, TUI_C_HOLD), "%-16s %8d aircraft", "holding now",
         holding_now(t, now));
    putf(y + 7, x + 1, w - 2, A_NORMAL, "%-16s %8llu aircraft", "landed",
         (unsigned long long)(all.n_si + all.n_merged));
}

/* "41.2 ± 0.8" with the half-width's decimals, or "-" */
static void fmt_pm(const tui *t, const rwy_stat *s, int dec, char *buf, size_t n)
{
    if (s->n == 0 || isnan(s->mean))
        snprintf(buf, n, "-");
    else if (isnan(s->ci95))
        snprintf(buf, n, "%.*f %s ?", dec, s->mean, sym(t, "±", "+-"));
    else {
        /* enough decimals that the half-width shows (to 4) */
        while (dec < 4 && s->ci95 < 0.5 * pow(10, -dec))
            dec++;
        snprintf(buf, n, "%.*f %s %.*f", dec, s->mean, sym(t, "±", "+-"), dec, s->ci95);
    }
}

static void draw_estimate(tui *t, const layout *L)
{
    const region *b = &L->estimate;
    int y = b->y, x = b->x, w = b->w;
    rule(t, y, x, w, "estimate at these knobs, 1 h runs");
    const tui_estimate *e = &t->est;
    if (e->off) {
        put(y + 1, x + 2, w - 3, attr_of(t, TUI_C_DIM), "off (--no-estimate)");
        return;
    }
    rwy_stat thr, imm, hold;
    tui_estimate_stats(t, &thr, &imm, &hold);
    char v[64];
    char clk[32], state[32] = "";
    tui_clock_text(e->since, clk, sizeof clk);
    if (e->failed)
        snprintf(state, sizeof state, " (failed)");
    else if (e->stream && e->point >= 0)
        snprintf(state, sizeof state, " (curve %d/%d)", e->point + 1, TUI_CURVE_PTS);
    else if (!e->stream)
        snprintf(state, sizeof state, " (done)");
    putf(y + 1, x + 1, w - 2, attr_of(t, TUI_C_DIM), "%llu one-hour runs since t %s%s",
         (unsigned long long)e->reps, clk, state);
    fmt_pm(t, &thr, 1, v, sizeof v);
    putf(y + 2, x + 1, w - 2, A_BOLD, "%-16s %16s /h", "throughput", v);
    fmt_pm(t, &imm, 3, v, sizeof v);
    putf(y + 3, x + 1, w - 2, A_NORMAL, "%-16s %16s", "immediate turns", v);
    fmt_pm(t, &hold, 0, v, sizeof v);
    putf(y + 4, x + 1, w - 2, A_NORMAL, "%-16s %16s s", "mean holding", v);
}

/* A horizontal bar of v / top over w cells, in eighths. */
static void hbar(const tui *t, int y, int x, int w, double v, double top, int color)
{
    static const char *const part[8] = { "", "▏", "▎", "▍", "▌", "▋", "▊", "▉" };
    if (!(v > 0) || !(top > 0))
        return;
    double e = fmin(v / top, 1) * w * 8;
    int full = (int)(e / 8), rest = (int)e % 8;
    for (int i = 0; i < full; i++)
        put(y, x + i, 1, attr_of(t, color), sym(t, "█", "#"));
    if (rest && full < w)
        put(y, x + full, 1, attr_of(t, color), t->utf8 ? part[rest] : "");
}

/* The estimate's curve: throughput and mean holding against beta_DW at the
 * current beta_SI, a row per point, the nearest to the current beta_DW
 * marked. */
static void draw_curve(tui *t, const layout *L)
{
    const region *b = &L->curve;
    const tui_estimate *e = &t->est;
    const rwy_params *p = &e->p;
    char ttl[96];
    snprintf(ttl, sizeof ttl, "estimate against %s_DW at %s_SI %.1f /h (%d runs a point)",
             sym(t, "β", "beta"), sym(t, "β", "beta"), rwy_params_beta(p, false, p->lambda_si),
             TUI_CURVE_REPS);
    rule(t, b->y, b->x, b->w, ttl);
    int bw = (b->w - 34) / 2;
    putf(b->y + 1, b->x + 1, b->w - 2, attr_of(t, TUI_C_DIM), "%8s %*s  %*s",
         sym(t, "β_DW /h", "beta_DW"), bw + 11, "throughput /h", bw + 11, "holding s");
    double cur = rwy_params_beta(p, true, p->lambda_dw), top_h = 60;
    int near = 0;
    for (int k = 0; k < TUI_CURVE_PTS; k++) {
        if (fabs(e->curve_bdw[k] - cur) < fabs(e->curve_bdw[near] - cur))
            near = k;
        if (e->curve_hold[k].n > 0)
            top_h = fmax(top_h, e->curve_hold[k].mean);
    }
    for (int k = 0; k < TUI_CURVE_PTS && k + 2 < b->h; k++) {
        int y = b->y + 2 + k, x = b->x + 1;
        putf(y, x, 10, k == near ? A_BOLD : A_NORMAL, "%s%6.1f", k == near ? sym(t, "▸", ">") : " ",
             e->curve_bdw[k]);
        if (e->curve_thr[k].n == 0) {
            put(y, x + 10, 8, attr_of(t, TUI_C_DIM), "...");
            continue;
        }
        putf(y, x + 10, 6, A_NORMAL, "%5.1f", e->curve_thr[k].mean);
        hbar(t, y, x + 16, bw, e->curve_thr[k].mean, rwy_params_beta_top(p, false), TUI_C_FINAL);
        char hv[16];
        fmt_metric(e->curve_hold[k].n > 0 ? e->curve_hold[k].mean : NAN, 0, hv, sizeof hv);
        putf(y, x + 18 + bw, 6, A_NORMAL, "%5s", hv);
        if (e->curve_hold[k].n > 0)
            hbar(t, y, x + 24 + bw, bw, e->curve_hold[k].mean, top_h, TUI_C_HOLD);
    }
}

/* Throughput and mean holding per bin of the last `span` simulated
 * seconds, bins ending at now, as a replication counts an interval
 * (slots and merges in it; holding of those merged in it).  Both streams
 * land in order (slots and merges rise with the index), so the walk from
 * the newest stops at the first one before the span. */
static void trend_bins(const tui *t, double span, int n, double *thr, double *hold)
{
    double now = rwy_engine_now(t->e), iv = span / n, start = now - span;
    double cnt[512] = { 0 }, sum[512] = { 0 }, merged[512] = { 0 };
    for (int s = 0; s < 2; s++) {
        rwy_stream st = s ? RWY_DW : RWY_SI;
        for (size_t i = rwy_engine_count(t->e, st); i-- > 0;) {
            const rwy_aircraft *a = rwy_engine_aircraft(t->e, st, i);
            if (!a->merged || !(a->t_merge <= now))
                continue;
            if (a->t_merge <= start)
                break;
            int k = (int)floor((a->t_merge - start) / iv);
            k = k < 0 ? 0 : k >= n ? n - 1 : k;
            cnt[k]++;
            if (st == RWY_DW) {
                merged[k]++;
                sum[k] += a->t_hold;
            }
        }
    }
    /* each column over the trailing 10 minutes (or its own bin, if
     * longer): a landing a column would make the chart a comb */
    int win = (int)ceil(600 / iv - 1e-9);
    if (win < 1)
        win = 1;
    for (int k = 0; k < n; k++) {
        double c = 0, m = 0, h = 0;
        int from = k - win + 1 < 0 ? 0 : k - win + 1;
        for (int j = from; j <= k; j++) {
            c += cnt[j];
            m += merged[j];
            h += sum[j];
        }
        /* not before the run began */
        double covered = fmin((double)(k - from + 1) * iv, start + (k + 1) * iv);
        thr[k] = covered > 0 ? c * 3600.0 / covered : NAN;
        hold[k] = covered > 0 && m > 0 ? h / m : NAN;
    }
}

/* A bar chart of v[0..n) (NaN: nothing) in region b under a rule with title:
 * a y axis of 0 and top, a time axis, marks where a knob changed. */
static void draw_chart(const tui *t, const region *b, const char *title, const char *unit,
                       const double *v, int n, double top, double span)
{
    static const char *const bars[8] = { "▁", "▂", "▃", "▄", "▅", "▆", "▇", "█" };
    static const char *const abar[8] = { "_", ".", ":", "-", "=", "+", "*", "#" };
    rule(t, b->y, b->x, b->w, title);
    int ax = 7, rows = b->h - 2, x0 = b->x + ax;
    if (rows < 1)
        return;
    putf(b->y + 1, b->x + 1, ax - 1, attr_of(t, TUI_C_DIM), "%5.0f", top);
    putf(b->y + rows, b->x + 1, ax - 1, attr_of(t, TUI_C_DIM), "%5d", 0);
    putf(b->y + 1 + (rows > 2 ? 1 : 0), b->x + 1, ax - 1, attr_of(t, TUI_C_DIM), "%5s",
         rows > 2 ? unit : "");
    double now = rwy_engine_now(t->e);
    for (int i = 0; i < n; i++) {
        if (isnan(v[i]))
            continue;
        double h = top > 0 ? fmin(v[i] / top, 1) * rows * 8 : 0;   /* eighths of a row */
        for (int r = 0; r < rows; r++) {
            double fill = h - r * 8;
            if (fill <= 0)
                break;
            int lv = fill >= 8 ? 7 : (int)fill;
            put(b->y + rows - r, x0 + i, 1, attr_of(t, TUI_C_FINAL),
                t->utf8 ? bars[lv] : abar[lv]);
        }
    }
    /* knob changes within the span, at the top */
    for (size_t k = 0; k < t->n_changes; k++) {
        double dt = now - t->changes[k];
        if (dt < 0 || dt >= span)
            continue;
        int i = n - 1 - (int)floor(dt / (span / n));
        put(b->y + 1, x0 + i, 1, attr_of(t, TUI_C_TITLE) | A_BOLD, sym(t, "▾", "v"));
    }
    /* the time axis: minutes (or hours) before now */
    int ay = b->y + b->h - 1;
    bool hours = span > 3 * 3600;
    for (int q = 0; q <= 4; q++) {
        int i = (n - 1) * q / 4;
        double ago = span * (1 - (double)q / 4) / (hours ? 3600 : 60);
        char lab[16];
        if (q == 4)
            snprintf(lab, sizeof lab, "now");
        else
            snprintf(lab, sizeof lab, "-%.0f%s", ago, hours ? "h" : "m");
        int lc = x0 + i - (q == 4 ? 2 : 0);
        put(ay, lc, (int)strlen(lab), attr_of(t, TUI_C_DIM), lab);
    }
}

static void draw_trends(tui *t, const layout *L)
{
    const region *b = &L->trends;
    /* side by side, or one above the other on a tall region */
    bool stacked = b->h >= 16;
    int half = stacked ? b->w : b->w / 2, hh = stacked ? b->h / 2 : b->h;
    region tb = { b->y, b->x, hh, half };
    region hb = stacked ? (region){ b->y + hh, b->x, b->h - hh, b->w }
                        : (region){ b->y, b->x + half, b->h, b->w - half };
    int n = half - 9;
    if (n < 8)
        return;
    if (n > 512)
        n = 512;
    double thr[512], hold[512], top_h = 60;
    trend_bins(t, t->trend_span, n, thr, hold);
    for (int i = 0; i < n; i++)
        if (!isnan(hold[i]))
            top_h = fmax(top_h, hold[i]);
    top_h = ceil(top_h / 60) * 60;
    const rwy_params *p = rwy_engine_params(t->e);
    char ttl[96];
    snprintf(ttl, sizeof ttl, "throughput over 10 min, last %g %s (t)", t->trend_span / 3600 >= 1
             ? t->trend_span / 3600 : t->trend_span / 60, t->trend_span >= 3600 ? "h" : "min");
    draw_chart(t, &tb, ttl, "/h", thr, n, ceil(rwy_params_beta_top(p, false) / 10) * 10,
               t->trend_span);
    draw_chart(t, &hb, "mean holding of the merges in 10 min", "s", hold, n, top_h, t->trend_span);
}

static void draw_events(tui *t, const layout *L)
{
    const region *b = &L->events;
    rule(t, b->y, b->x, b->w, "events");
    int rows = b->h - 1;
    size_t shown = t->log_n < (size_t)rows ? t->log_n : (size_t)rows;
    for (size_t i = 0; i < shown; i++) {
        size_t idx = (t->log_head + TUI_LOG - shown + i) % TUI_LOG;
        const tui_log_line *l = &t->log[idx];
        char clk[32];
        tui_clock_text(l->t, clk, sizeof clk);
        putf(b->y + 1 + (int)i, b->x + 1, b->w - 2, attr_of(t, l->color), "%s %s", clk,
             l->text);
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
    if (y0 < 0)
        y0 = 0;
    for (int r = 0; r < h; r++)
        putf(y0 + r, x0, w, A_REVERSE, "%*s", w, "");
    /* a frame, so that the view behind does not seem to run into it */
    for (int c = 1; c < w - 1; c++) {
        put(y0, x0 + c, 1, A_REVERSE, sym(t, "─", "-"));
        put(y0 + h - 1, x0 + c, 1, A_REVERSE, sym(t, "─", "-"));
    }
    for (int r = 1; r < h - 1; r++) {
        put(y0 + r, x0, 1, A_REVERSE, sym(t, "│", "|"));
        put(y0 + r, x0 + w - 1, 1, A_REVERSE, sym(t, "│", "|"));
    }
    put(y0, x0, 1, A_REVERSE, sym(t, "┌", "+"));
    put(y0, x0 + w - 1, 1, A_REVERSE, sym(t, "┐", "+"));
    put(y0 + h - 1, x0, 1, A_REVERSE, sym(t, "└", "+"));
    put(y0 + h - 1, x0 + w - 1, 1, A_REVERSE, sym(t, "┘", "+"));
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
    tui_clock_text(now, clk, sizeof clk);
    putf(0, 0, COLS, A_REVERSE | A_BOLD,
         " rwycap live %s %s %s P_A %g %s t %s %s %gx %s %s%-*s", sym(t, "·", "|"),
         rwy_mode_name(p->mode), sym(t, "·", "|"), p->pa, sym(t, "·", "|"), clk,
         sym(t, "·", "|"), t->speed, sym(t, "·", "|"),
         t->paused ? "paused" : t->behind ? "running (behind)" : "running", COLS, "");
    layout L;
    layout_make(&L);
    draw_approach(t, &L);
    draw_link(t, &L);
    draw_params(t, &L);
    draw_metrics(t, &L);
    draw_estimate(t, &L);
    if (L.trends.h > 0)
        draw_trends(t, &L);
    if (L.curve.w > 0)
        draw_curve(t, &L);
    if (L.events.w > 0)
        draw_events(t, &L);
    /* status line */
    double real = tui_real_now();
    if (t->typing)
        putf(LINES - 1, 0, COLS, A_BOLD, " type a value, Enter applies, Esc cancels: %s_",
             t->input);
    else if (real < t->status_until)
        putf(LINES - 1, 0, COLS, A_BOLD, " %s", t->status);
    else
        putf(LINES - 1, 0, COLS, attr_of(t, TUI_C_DIM),
             " ? help  %s%s select  +- change  Enter type  Space pause  <> speed  "
             "v mode  q quit", sym(t, "↑", "^"), sym(t, "↓", "v"));
    if (t->help)
        draw_help(t);
}
