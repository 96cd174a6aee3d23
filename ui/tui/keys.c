/* keys.c: the live view's keys, one table that both binds them and
 * writes the help (the help screen, `rwycap tui --help` and the man page's
 * list come from it). */
#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui.h"

static const double speeds[] = { 1, 2, 5, 10, 30, 60, 120, 300, 600, 1200, 3000,
                                 6000, 10000 };
#define N_SPEEDS (sizeof speeds / sizeof speeds[0])

static void act_prev(tui *t)
{
    t->knob = (t->knob + tui_n_knobs - 1) % tui_n_knobs;
    t->dirty = true;
}

static void act_next(tui *t)
{
    t->knob = (t->knob + 1) % tui_n_knobs;
    t->dirty = true;
}

static void act_inc(tui *t)
{
    tui_knob_step(t, t->knob, 1);
}

static void act_dec(tui *t)
{
    tui_knob_step(t, t->knob, -1);
}

static void act_type(tui *t)
{
    t->typing = true;
    t->input_len = 0;
    t->input[0] = '\0';
    t->dirty = true;
}

static void act_pause(tui *t)
{
    t->paused = !t->paused;
    tui_say(t, "%s", t->paused ? "paused" : "running");
}

static void act_step(tui *t)
{
    if (!t->paused) {
        t->paused = true;
        tui_say(t, "paused; s steps one simulated second");
        return;
    }
    double now = rwy_engine_now(t->e);
    if (rwy_engine_advance(t->e, now + 1) != RWY_OK)
        tui_say(t, "step failed");
    t->dirty = true;
}

static void set_speed(tui *t, int dir)
{
    size_t i = 0;
    while (i + 1 < N_SPEEDS && speeds[i] < t->speed)
        i++;
    if (dir > 0 && speeds[i] <= t->speed && i + 1 < N_SPEEDS)
        i++;
    else if (dir < 0 && i > 0)
        i--;
    t->speed = dir == 0 ? 1 : speeds[i];
    tui_say(t, "speed %gx real time", t->speed);
}

static void act_faster(tui *t)
{
    set_speed(t, 1);
}

static void act_slower(tui *t)
{
    set_speed(t, -1);
}

static void act_realtime(tui *t)
{
    set_speed(t, 0);
}

static void act_mode(tui *t)
{
    rwy_params p = *rwy_engine_params(t->e);
    p.mode = p.mode == RWY_MODE_VOICE ? RWY_MODE_DATALINK : RWY_MODE_VOICE;
    char what[64];
    snprintf(what, sizeof what, "mode -> %s", rwy_mode_name(p.mode));
    tui_apply(t, &p, what);
}

static void act_rates(tui *t)
{
    t->rates_beta = !t->rates_beta;
    tui_say(t, "the rate knobs take %s", t->rates_beta ? "beta, the effective rate"
                                                     : "Lambda, the exponential part's rate");
}

static void act_span(tui *t)
{
    static const double spans[] = { 3600, 3 * 3600, 6 * 3600, 600 };
    size_t i = 0;
    while (i < 4 && spans[i] != t->trend_span)
        i++;
    t->trend_span = spans[(i + 1) % 4];
    tui_say(t, "trends over the last %g min", t->trend_span / 60);
}

static void act_help(tui *t)
{
    t->help = !t->help;
    t->dirty = true;
}

static void act_quit(tui *t)
{
    t->quit = true;
}

static void act_resize(tui *t)
{
    t->dirty = true;
}

const tui_key tui_keys[] = {
    { .key = KEY_UP, .name = "Up, k", .help = "select the previous parameter", .fn = act_prev },
    { .key = 'k', .fn = act_prev },
    { .key = KEY_DOWN, .name = "Down, j", .help = "select the next parameter", .fn = act_next },
    { .key = 'j', .fn = act_next },
    { .key = '+', .name = "+, Right", .help = "increase the selected parameter", .fn = act_inc },
    { .key = '=', .fn = act_inc },
    { .key = KEY_RIGHT, .fn = act_inc },
    { .key = '-', .name = "-, Left", .help = "decrease the selected parameter", .fn = act_dec },
    { .key = KEY_LEFT, .fn = act_dec },
    { .key = '\n', .name = "Enter", .help = "type a value for the selected parameter", .fn = act_type },
    { .key = KEY_ENTER, .fn = act_type },
    { .key = ' ', .name = "Space", .help = "pause or run", .fn = act_pause },
    { .key = 's', .name = "s", .help = "pause, then step one simulated second", .fn = act_step },
    { .key = '>', .name = ">", .help = "faster (up to 10000x real time)", .fn = act_faster },
    { .key = '<', .name = "<", .help = "slower", .fn = act_slower },
    { .key = '1', .name = "1", .help = "real time", .fn = act_realtime },
    { .key = 'v', .name = "v", .help = "switch voice and datalink", .fn = act_mode },
    { .key = 'b', .name = "b", .help = "rate knobs as beta (effective) or Lambda", .fn = act_rates },
    { .key = 't', .name = "t", .help = "trend charts over 1 h, 3 h, 6 h or 10 min", .fn = act_span },
    { .key = 'r', .name = "r", .help = "reset: start again with a new seed", .fn = tui_reset },
    { .key = 'w', .name = "w", .help = "write the parameters as a scenario file", .fn = tui_save },
    { .key = 'p', .name = "p", .help = "render the approach picture to PNG", .fn = tui_render },
    { .key = '?', .name = "?", .help = "show or hide this help", .fn = act_help },
    { .key = 'h', .fn = act_help },
    { .key = 'q', .name = "q", .help = "quit (the terminal is restored)", .fn = act_quit },
    { .key = KEY_RESIZE, .fn = act_resize },
};
const size_t tui_n_keys = sizeof tui_keys / sizeof tui_keys[0];

void tui_keys_help(FILE *f)
{
    for (size_t i = 0; i < tui_n_keys; i++)
        if (tui_keys[i].help)
            fprintf(f, "  %-10s %s\n", tui_keys[i].name, tui_keys[i].help);
}

/* Typing a value: digits and the like collect, Enter applies, Escape
 * drops it. */
static void typing_key(tui *t, int key)
{
    if (key == 27) {
        t->typing = false;
        tui_say(t, "cancelled");
    } else if (key == '\n' || key == KEY_ENTER) {
        t->typing = false;
        if (t->input_len > 0)
            tui_knob_set(t, t->knob, t->input);
        else
            tui_say(t, "nothing typed: unchanged");
    } else if (key == KEY_BACKSPACE || key == 127 || key == 8) {
        if (t->input_len > 0)
            t->input[--t->input_len] = '\0';
    } else if (key >= ' ' && key < 127 && t->input_len + 1 < sizeof t->input) {
        t->input[t->input_len++] = (char)key;
        t->input[t->input_len] = '\0';
    }
    t->dirty = true;
}

void tui_key_press(tui *t, int key)
{
    if (t->typing) {
        typing_key(t, key);
        return;
    }
    if (t->help && key != '?' && key != 'h' && key != 'q' && key != KEY_RESIZE) {
        t->help = false;     /* any key closes the help */
        t->dirty = true;
        return;
    }
    for (size_t i = 0; i < tui_n_keys; i++)
        if (tui_keys[i].key == key) {
            tui_keys[i].fn(t);
            return;
        }
}
