/* tui.h: the live terminal view (`rwycap tui`, ui/cmd/tui.c), shared by
 * its files: loop.c (terminal, main loop), knobs.c (the parameters a
 * person turns), keys.c (the key table, help and actions), draw.c (the
 * panels).
 *
 * The view owns one engine with an open horizon and drives it in bounded
 * chunks between reads of the keyboard; everything it shows is read back
 * from the engine (its parameters, aircraft, link, metrics) or from the
 * engine's observer events, so the screen shows the model, not a copy.
 */
#ifndef RWY_TUI_H
#define RWY_TUI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <wchar.h>

#include "../../src/engine.h"
#include "../cli/setup.h"

/* ---- the command's options ------------------------------------------------ */

typedef struct tui_size {
    int cols, rows;
} tui_size;

typedef struct tui_opts {
    double speed;            /* simulated seconds per real second */
    bool paused;
    long frames;             /* > 0: headless, that many frames */
    const char *keys;        /* headless: keys to press */
    tui_size size;           /* headless: the virtual terminal */
    const char *dump;        /* headless: the last screen's text */
} tui_opts;

/* Checks and keeps a --keys script (RWY_OPT_CUSTOM). */
int tui_keys_parse(void *field, const char *arg, char *err, size_t n);

/* Runs the view until the person quits (or the frames are drawn);
 * returns the exit status (128 + the signal that ended it). */
int tui_main(const char *cmd, const tui_opts *o, const rwy_setup *s);

/* ---- knobs ----------------------------------------------------------------- */

typedef struct tui_knob {
    const char *key;     /* the scenario key it edits ("pa") */
    const char *label;   /* UTF-8 label ("P_A" in Greek where it can) */
    const char *ascii;   /* the same in ASCII */
    double step;         /* additive step, or the factor when mult */
    bool mult;
} tui_knob;

extern const tui_knob tui_knobs[];
extern const size_t tui_n_knobs;

/* ---- state ------------------------------------------------------------------ */

#define TUI_LOG 200         /* events kept */
#define TUI_LINK_SECONDS 600 /* message attempts kept per second of history */

typedef struct tui_log_line {
    double t;
    char text[96];
    int color;               /* a tui color pair, 0 for plain */
} tui_log_line;

typedef struct tui {
    rwy_engine *e;
    rwy_setup setup;         /* start values and the scenario for saving */
    uint64_t seed;
    double speed;            /* simulated seconds per real second */
    bool paused;
    bool quit;
    bool help;
    bool utf8;               /* the terminal takes UTF-8 */
    bool color;
    size_t knob;             /* selected */
    /* typing a value */
    bool typing;
    char input[64];
    size_t input_len;
    /* messages */
    char status[160];
    double status_until;     /* real time */
    tui_log_line log[TUI_LOG];
    size_t log_n, log_head;
    /* message attempts per simulated second: bit 0 failed, bit 1 passed */
    unsigned char attempts[TUI_LINK_SECONDS];
    long attempts_sec;       /* the newest second recorded */
    /* sparkline: throughput per interval */
    double spark_interval;   /* [s] */
    /* redraw */
    bool dirty;
    int frames;              /* drawn so far */
    bool behind;             /* the simulation could not keep up */
    size_t next_dw;          /* downwind aircraft not yet announced */
    double link_seen;        /* link history logged up to here */
} tui;

/* ---- keys.c ------------------------------------------------------------- */

typedef struct tui_key {
    int key;                 /* a character or a KEY_* code */
    const char *name;        /* as the help shows it */
    const char *help;        /* NULL: not listed (an alias shown elsewhere) */
    void (*fn)(tui *t);
} tui_key;

extern const tui_key tui_keys[];
extern const size_t tui_n_keys;

/* Handles one key; typing mode takes keys first. */
void tui_key_press(tui *t, int key);
/* Writes the key table as help lines ("  KEY   what it does"). */
void tui_keys_help(FILE *f);

/* ---- knobs.c ------------------------------------------------------------- */

/* The knob's current value as text ("0.9", "60 /h (β 29.0)"). */
void tui_knob_value(const tui *t, size_t k, char *buf, size_t n);
/* Moves the knob by steps (negative: down).  Applies it to the engine at
 * once; on a refused value leaves the engine as it was and says why. */
void tui_knob_step(tui *t, size_t k, int steps);
/* Sets the knob from typed text. */
void tui_knob_set(tui *t, size_t k, const char *text);
/* Applies parameters to the running engine and logs what changed. */
int tui_apply(tui *t, const rwy_params *p, const char *what);

/* ---- loop.c --------------------------------------------------------------- */

void tui_say(tui *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void tui_log(tui *t, int color, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
double tui_real_now(void);
/* Restarts the engine with a new seed, keeping the parameters. */
void tui_reset(tui *t);
/* Writes the current parameters as a scenario file; renders the picture. */
void tui_save(tui *t);
void tui_render(tui *t);

/* ---- draw.c ---------------------------------------------------------------- */

enum { TUI_C_FINAL = 1, TUI_C_HOLD, TUI_C_TURN, TUI_C_LANDED, TUI_C_ENTER,
       TUI_C_UP, TUI_C_DOWN, TUI_C_OK, TUI_C_BAD, TUI_C_SEL, TUI_C_TITLE,
       TUI_C_DIM };

void tui_colors_init(tui *t);
/* Draws the whole screen into stdscr (the caller refreshes). */
void tui_draw(tui *t);

#endif
