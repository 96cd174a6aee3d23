/* loop.c: the live view's terminal and main loop, and the actions
 * that reach outside the view (reset, save, render).
 *
 * The loop: advance the engine by speed x the real time elapsed, in chunks
 * of at most 5 simulated seconds and 25 ms of work per frame (so input is
 * never kept waiting; if the work cannot keep up the view says "behind");
 * redraw when something changed, at most 20 times a second; then wait for
 * a key until the next frame is due, or indefinitely while paused (an idle
 * CPU).  Every exit path, signals included, ends curses first.
 *
 * Headless (--frames N): the same view on a virtual terminal of --size,
 * N frames of 1/20 s of real time each, keys from --keys, each frame
 * taking exactly --estimate-per-frame of the estimate's replications, the last
 * screen written to --dump: the same screen on any machine; for tests,
 * the README and the sanitizer build.
 */
#include <curses.h>
#include <errno.h>
#include <langinfo.h>
#include <locale.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "../../render/figure.h"
#include "../cli/cli.h"
#include "../cli/figfile.h"
#include "../cli/outfile.h"
#include "tui.h"

#define FPS 20
#define CHUNK_SIM 5.0       /* simulated seconds per advance */
#define BUDGET 0.025        /* real seconds of work per frame */
#define MAX_FRAME 0.25      /* real seconds a frame may account for at most */

/* ---- the state's helpers ----------------------------------------------------------- */

static volatile sig_atomic_t quit_signal;
static bool curses_on;

double tui_real_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void tui_say(tui *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(t->status, sizeof t->status, fmt, ap);
    va_end(ap);
    t->status_until = tui_real_now() + 4;
    t->dirty = true;
}

static void log_v(tui *t, double when, int color, const char *fmt, va_list ap)
    __attribute__((format(printf, 4, 0)));
static void log_v(tui *t, double when, int color, const char *fmt, va_list ap)
{
    /* in time order: an outage is known only when it ends, after events
     * it preceded were logged; it moves back past the later ones (equal
     * times keep their order) */
    size_t pos = t->log_n < TUI_LOG ? t->log_n : TUI_LOG;
    size_t at = (t->log_head + TUI_LOG - pos) % TUI_LOG;   /* the oldest */
    tui_log_line nl = { .t = when, .color = color };
    vsnprintf(nl.text, sizeof nl.text, fmt, ap);
    size_t k = t->log_head;
    t->log_head = (t->log_head + 1) % TUI_LOG;
    if (t->log_n < TUI_LOG)
        t->log_n++;
    else
        at = (at + 1) % TUI_LOG;   /* the oldest was overwritten */
    while (k != at) {
        size_t prev = (k + TUI_LOG - 1) % TUI_LOG;
        if (!(t->log[prev].t > when))
            break;
        t->log[k] = t->log[prev];
        k = prev;
    }
    t->log[k] = nl;
}

void tui_log(tui *t, int color, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    log_v(t, rwy_engine_now(t->e), color, fmt, ap);
    va_end(ap);
    t->dirty = true;
}

/* Log at a simulated time other than now (events inside an advance). */
static void log_at(tui *t, double when, int color, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void log_at(tui *t, double when, int color, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    log_v(t, when, color, fmt, ap);
    va_end(ap);
}

/* Entries up to `until`, announced in order (reads records only). */
static void announce_entries(tui *t, double until)
{
    size_t ndw = rwy_engine_count(t->e, RWY_DW);
    for (; t->next_dw < ndw; t->next_dw++) {
        const rwy_aircraft *a = rwy_engine_aircraft(t->e, RWY_DW, t->next_dw);
        if (a->t_entry > until)
            break;
        log_at(t, a->t_entry, TUI_C_ENTER, "D%u enters downwind", a->id);
    }
}

static void observe(void *ctx, const rwy_event *ev)
{
    tui *t = ctx;
    switch (ev->kind) {
    case RWY_EV_MESSAGE: {
        long sec = (long)floor(ev->t);
        while (t->attempts_sec < sec) {
            t->attempts_sec++;
            t->attempts[t->attempts_sec % TUI_LINK_SECONDS] = 0;
        }
        if (sec > t->attempts_sec - TUI_LINK_SECONDS)
            t->attempts[sec % TUI_LINK_SECONDS] |= ev->ok ? 2 : 1;
        break;
    }
    case RWY_EV_CLEARED:
        announce_entries(t, ev->t);
        log_at(t, ev->t, 0, "D%u cleared to turn at %+.1f s", ev->dw_id,
               ev->t_turn - ev->t);
        break;
    case RWY_EV_FINAL_FAIL:
        log_at(t, ev->t, TUI_C_BAD, "D%u final check failed: holds on", ev->dw_id);
        break;
    case RWY_EV_MERGED:
        {
            char clk[32];
            tui_clock_text(ev->t_merge, clk, sizeof clk);
            log_at(t, ev->t, TUI_C_TURN, "D%u turns, merges at %s", ev->dw_id, clk);
        }
        break;
    }
}

/* After an advance: the entries left, and outages of 3 s or more when they
 * end (shorter ones show in the strip). */
static void watch_since(tui *t)
{
    double now = rwy_engine_now(t->e);
    announce_entries(t, now);
    double s = fmax(t->link_seen, now - 550);
    while (s < now) {
        bool up;
        double end;
        if (rwy_engine_link_period(t->e, s, &up, &end) != 0)
            break;
        if (end > now)
            break;
        if (!up && end - s >= 3)
            log_at(t, end, TUI_C_DOWN, "link was down %.1f s", end - s);
        s = end;
    }
    t->link_seen = s;
}

static int advance(tui *t, double sim_seconds, double budget)
{
    double start = tui_real_now(), now = rwy_engine_now(t->e);
    double target = now + sim_seconds;
    t->behind = false;
    while (now < target) {
        double next = fmin(target, now + CHUNK_SIM);
        int rc = rwy_engine_advance(t->e, next);
        if (rc != RWY_OK)
            return rc;
        now = next;
        if (tui_real_now() - start > budget && now < target) {
            t->behind = true;
            break;
        }
    }
    watch_since(t);
    t->dirty = true;
    return RWY_OK;
}

void tui_reset(tui *t)
{
    t->seed++;
    if (rwy_engine_reset(t->e, t->seed, 0) != RWY_OK) {
        tui_say(t, "reset failed");
        return;
    }
    t->log_n = t->log_head = 0;
    memset(t->attempts, 0, sizeof t->attempts);
    t->attempts_sec = 0;
    t->next_dw = 0;
    t->link_seen = 0;
    t->n_changes = 0;
    tui_log(t, TUI_C_TITLE, "reset with seed %llu", (unsigned long long)t->seed);
    tui_estimate_restart(t);
}

/* "NAME.EXT" or "NAME-2.EXT"... that does not exist yet. */
static void fresh_name(const char *base, const char *ext, char *buf, size_t n)
{
    struct stat st;
    snprintf(buf, n, "%s.%s", base, ext);
    for (int i = 2; stat(buf, &st) == 0 && i < 1000; i++)
        snprintf(buf, n, "%s-%d.%s", base, i, ext);
}

void tui_save(tui *t)
{
    char path[256], err[300];
    fresh_name("rwycap-scenario", "ini", path, sizeof path);
    rwy_setup s = t->setup;
    s.p = *rwy_engine_params(t->e);
    s.p.horizon = 3600;      /* a scenario for run: one hour */
    s.seed = t->seed;
    /* the engine does not change the distribution: a scenario runs fast */
    s.engine = RWY_ENGINE_EVENT;
    rwy_outfile o;
    if (rwy_outfile_open(&o, path, err, sizeof err) != 0 ||
        rwy_setup_write_ini(o.f, &s) != 0 || rwy_outfile_commit(&o, err, sizeof err) != 0) {
        tui_say(t, "cannot write: %s", err);
        return;
    }
    tui_log(t, TUI_C_TITLE, "wrote %s (rwycap run --config %s)", path, path);
    tui_say(t, "wrote %s (rwycap run --config %s)", path, path);
}

void tui_render(tui *t)
{
    char path[256], err[300];
    fresh_name("rwycap-approach", "png", path, sizeof path);
    size_t nsi = rwy_engine_count(t->e, RWY_SI), ndw = rwy_engine_count(t->e, RWY_DW);
    rwy_aircraft *ac = malloc((nsi + ndw + 1) * sizeof *ac);
    if (!ac) {
        tui_say(t, "out of memory");
        return;
    }
    for (size_t i = 0; i < nsi; i++)
        ac[i] = *rwy_engine_aircraft(t->e, RWY_SI, i);
    for (size_t i = 0; i < ndw; i++)
        ac[nsi + i] = *rwy_engine_aircraft(t->e, RWY_DW, i);
    rwy_fig_opts fo;
    rwy_fig_opts_default(&fo);
    fo.p = *rwy_engine_params(t->e);
    fo.aircraft = ac;
    fo.n_aircraft = nsi + ndw;
    fo.at = rwy_engine_now(t->e);
    const rwy_figure *fig = rwy_figure_find("schematic");
    rwy_figfile ff = { .path = path, .format = RWY_OUT_PNG, .width = fig->width,
                       .height = fig->height, .dpi = 200 };
    int rc = rwy_figfile_write(&ff, fig, &fo, err, sizeof err);
    free(ac);
    if (rc != 0)
        tui_say(t, "cannot render: %s", err);
    else {
        tui_log(t, TUI_C_TITLE, "rendered %s", path);
        tui_say(t, "rendered %s", path);
    }
}

/* ---- the terminal --------------------------------------------------------------------- */

static void curses_end(void)
{
    if (curses_on) {
        endwin();
        curses_on = false;
    }
}

static void on_quit_signal(int sig)
{
    quit_signal = sig;
}

static void on_fatal_signal(int sig)
{
    /* not async-signal-safe, but leaving the terminal raw is worse */
    if (curses_on)
        endwin();
    signal(sig, SIG_DFL);
    raise(sig);
}

static void install_signals(void)
{
    struct sigaction sa = { .sa_handler = on_quit_signal };   /* no SA_RESTART: */
    sigemptyset(&sa.sa_mask);                                  /* wake getch */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    static const int fatal[] = { SIGSEGV, SIGBUS, SIGFPE, SIGABRT, SIGILL };
    for (size_t i = 0; i < sizeof fatal / sizeof fatal[0]; i++)
        signal(fatal[i], on_fatal_signal);
}

/* The keys --keys may name. */
static const struct { const char *name; int key; } named_keys[] = {
    { "{up}", KEY_UP }, { "{down}", KEY_DOWN }, { "{left}", KEY_LEFT },
    { "{right}", KEY_RIGHT }, { "{enter}", '\n' }, { "{esc}", 27 },
    { "{resize}", KEY_RESIZE }, { "{space}", ' ' },
};
#define N_NAMED (sizeof named_keys / sizeof named_keys[0])

/* The next key of --keys: a character or a {name}; ERR at the end, and
 * for a '{' that starts no name (which tui_keys_parse refuses). */
static int next_scripted_key(const char **p)
{
    if (!**p)
        return ERR;
    for (size_t i = 0; i < N_NAMED; i++) {
        size_t l = strlen(named_keys[i].name);
        if (strncmp(*p, named_keys[i].name, l) == 0) {
            *p += l;
            return named_keys[i].key;
        }
    }
    return **p == '{' ? ERR : (unsigned char)*(*p)++;
}

int tui_keys_parse(void *field, const char *arg, char *err, size_t n)
{
    for (const char *p = arg; *p;) {
        if (next_scripted_key(&p) != ERR)
            continue;
        size_t used = (size_t)snprintf(err, n, "'%.*s' names no key; allowed",
                                       (int)strcspn(p, "}") + (p[strcspn(p, "}")] == '}'), p);
        for (size_t i = 0; i < N_NAMED && used < n; i++)
            used += (size_t)snprintf(err + used, n - used, " %s", named_keys[i].name);
        if (used < n)
            snprintf(err + used, n - used, " and single characters");
        return -1;
    }
    *(const char **)field = arg;
    return 0;
}

/* The screen's text into path: RWY_EXIT_OK, RWY_EXIT_USAGE when path
 * cannot be written, RWY_EXIT_FAIL when writing fails. */
static int dump_screen(const char *path, char *err, size_t errlen)
{
    rwy_outfile o;
    if (rwy_outfile_open(&o, path, err, errlen) != 0)
        return RWY_EXIT_USAGE;
    wchar_t ws[1024];
    char mb[4096];
    for (int y = 0; y < LINES; y++) {
        int n = mvinnwstr(y, 0, ws, COLS < 1023 ? COLS : 1023);
        if (n < 0)
            n = 0;
        ws[n] = L'\0';
        size_t len = wcstombs(mb, ws, sizeof mb - 1);
        if (len == (size_t)-1)
            len = 0;
        while (len > 0 && mb[len - 1] == ' ')
            len--;
        mb[len] = '\0';
        fprintf(o.f, "%s\n", mb);
    }
    return rwy_outfile_commit(&o, err, errlen) == 0 ? RWY_EXIT_OK : RWY_EXIT_FAIL;
}

int tui_main(const char *cmd, const tui_opts *opts, const rwy_setup *setup)
{
    const tui_opts o = *opts;
    const rwy_setup s = *setup;
    bool headless = o.frames > 0;
    rwy_params p = s.p;
    p.horizon = INFINITY;
    char err[RWY_ERRLEN];
    rwy_engine *e = rwy_engine_new(&p, s.engine, s.seed, 0, err, sizeof err);
    if (!e) {
        rwy_error(cmd, "%s", err);
        return RWY_EXIT_USAGE;
    }
    /* the strip draws the link's past: its full history, not a lazy one */
    if (rwy_engine_set_link_history(e, true) != RWY_OK) {
        rwy_engine_free(e);
        rwy_error(cmd, "could not draw the link");
        return RWY_EXIT_USAGE;
    }
    static tui t;
    memset(&t, 0, sizeof t);
    t.e = e;
    t.setup = s;
    t.seed = s.seed;
    t.speed = o.speed;
    t.paused = o.paused;
    t.trend_span = 3600;
    t.dirty = true;
    rwy_engine_set_observer(e, observe, &t);

    setlocale(LC_ALL, "");
    /* the user's locale for characters only: numbers written to scenario
     * files and figures, and read back, keep the decimal point */
    setlocale(LC_NUMERIC, "C");
    t.utf8 = strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
    SCREEN *scr = NULL;
    FILE *devnull_out = NULL, *devnull_in = NULL;
    if (headless) {
        devnull_out = fopen("/dev/null", "w");
        devnull_in = fopen("/dev/null", "r");
        char lines[16], cols[16];
        snprintf(lines, sizeof lines, "%d", o.size.rows);
        snprintf(cols, sizeof cols, "%d", o.size.cols);
        setenv("LINES", lines, 1);
        setenv("COLUMNS", cols, 1);
        scr = devnull_out && devnull_in
                  ? newterm("xterm-256color", devnull_out, devnull_in) : NULL;
        if (!scr) {
            rwy_error(cmd, "headless: no terminal description for xterm-256color");
            rwy_engine_free(e);
            return RWY_EXIT_FAIL;
        }
        set_term(scr);
    } else if (!initscr()) {
        rwy_error(cmd, "cannot start curses");
        rwy_engine_free(e);
        return RWY_EXIT_FAIL;
    }
    curses_on = true;
    atexit(curses_end);
    install_signals();
    cbreak();
    noecho();
    keypad(stdscr, TRUE);
    curs_set(0);
    tui_colors_init(&t);
    tui_log(&t, TUI_C_TITLE, "started: seed %llu, %s", (unsigned long long)t.seed,
            rwy_mode_name(p.mode));

    t.est.off = o.no_estimate;
    tui_estimate_restart(&t);
    const char *script = o.keys ? o.keys : "";
    double last_real = tui_real_now(), last_draw = 0;
    int status = RWY_EXIT_OK;
    for (long frame = 0; !t.quit && !quit_signal; frame++) {
        if (headless && frame >= o.frames)
            break;
        /* the clock runs only while running: a pause, the wait for a key
         * while paused and a slow frame add nothing; what a frame could not
         * do is dropped, never replayed */
        double real = tui_real_now();
        double elapsed = headless ? 1.0 / FPS : fmin(real - last_real, MAX_FRAME);
        last_real = real;
        if (!t.paused && advance(&t, elapsed * t.speed,
                                 headless ? INFINITY : BUDGET) != RWY_OK) {
            status = RWY_EXIT_FAIL;
            break;
        }
        if (tui_estimate_pump(&t, headless ? (size_t)o.est_per_frame : 0))
            t.dirty = true;
        if (t.dirty && (headless || real - last_draw >= 1.0 / FPS)) {
            tui_draw(&t);
            refresh();
            t.dirty = false;
            t.frames++;
            last_draw = real;
        }
        int key;
        if (headless) {
            key = next_scripted_key(&script);
            if (key == KEY_RESIZE)
                resizeterm(o.size.rows, o.size.cols);
        } else {
            double wait = (last_draw + 1.0 / FPS - tui_real_now()) * 1000;
            /* paused, the wait is for a key, or for the estimate's next
             * results while it runs */
            bool idle = t.paused && !t.dirty && !t.est.stream;
            timeout(idle ? -1 : t.paused && !t.dirty ? 250 : wait > 1 ? (int)wait : 1);
            key = getch();
        }
        bool was_paused = t.paused;
        while (key != ERR && !t.quit) {
            tui_key_press(&t, key);
            if (headless)
                break;
            timeout(0);
            key = getch();
        }
        /* the time spent paused (or waiting while paused) is not run */
        if (was_paused || t.paused)
            last_real = tui_real_now();
    }
    if (headless && o.dump) {
        tui_draw(&t);
        refresh();
        int rc = dump_screen(o.dump, err, sizeof err);
        if (rc != RWY_EXIT_OK) {
            curses_end();
            rwy_error(cmd, "--dump %s", err);
            status = rc;
        }
    }
    tui_estimate_stop(&t);
    curses_end();
    if (scr)
        delscreen(scr);
    if (devnull_out)
        fclose(devnull_out);
    if (devnull_in)
        fclose(devnull_in);
    rwy_engine_free(e);
    if (quit_signal)
        status = 128 + (int)quit_signal;
    return status;
}
