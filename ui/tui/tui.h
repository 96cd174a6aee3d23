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
#include "../../src/replicate.h"
#include "../../src/stats.h"
#include "../cli/setup.h"

/* ---- the command's options ------------------------------------------------ */

typedef struct tui_size {
    int cols, rows;
} tui_size;

typedef struct tui_opts {
    double speed;            /* simulated seconds per real second */
    bool paused;
    bool no_estimate;        /* no background replications */
    long est_per_frame;      /* headless: estimate replications a frame takes
                                (waiting for them); 0: as they come */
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
    int part;            /* of a MEAN,SD key: the element */
    /* of a fleet: the class whose share it turns (the others keep their
     * proportions; with none of them, the rest goes to the table's second
     * class, large in the paper's) */
    const char *cls;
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

/* The live estimate: independent one-hour replications of the current
 * settings (as `rwycap run` with the view's seed and engine makes them),
 * run on a background worker and summarised as they come. */
#define TUI_EST_MAX_REPS 100000
/* The curve against beta_DW at the current beta_SI: points at beta_DW =
 * k/10 of 3600/T_sep, k = 1..9, TUI_CURVE_REPS replications each, run on
 * the same worker once the estimate has TUI_EST_FIRST. */
#define TUI_CURVE_PTS 9
#define TUI_CURVE_REPS 40
#define TUI_EST_FIRST 200

typedef struct tui_estimate {
    rwy_rep_stream *stream;  /* NULL when stopped or failed */
    rwy_params p;            /* what it estimates (horizon 3600 s) */
    rwy_acc thr, imm, hold;
    uint64_t reps;
    int point;               /* -1: the stream is the estimate's; else the
                                curve point it runs */
    bool curve_done;
    double curve_bdw[TUI_CURVE_PTS];
    rwy_acc curve_thr[TUI_CURVE_PTS], curve_hold[TUI_CURVE_PTS];
    double started;          /* real time */
    double since;            /* the simulated time it (re)started at */
    bool failed;
    bool off;                /* --no-estimate */
} tui_estimate;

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
    /* redraw */
    bool dirty;
    int frames;              /* drawn so far */
    bool behind;             /* the simulation could not keep up */
    size_t next_dw;          /* downwind aircraft not yet announced */
    double link_seen;        /* link history logged up to here */
    bool rates_beta;         /* the rate knobs take beta, not Lambda */
    /* beta_max and the demand at theory_for (draw.c's cache) */
    rwy_params theory_for;
    bool theory_valid;
    double theory_bmax, theory_demand;
    /* each stream's last fleet with classes besides the share knobs' own:
     * a share turned to 1 and back restores their proportions */
    rwy_fleet fleet_memo[2];
    /* knob changes, for the trend charts' marks [simulated s] */
    double changes[64];
    size_t n_changes;
    double trend_span;       /* the trend charts' span [simulated s] */
    tui_estimate est;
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

/* The knob's label as the screen shows it ("Λ_SI", or "β_SI" while the
 * rate knobs take beta; ASCII outside UTF-8). */
const char *tui_knob_label(const tui *t, size_t k);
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

/* ---- estimate.c ------------------------------------------------------------ */

/* (Re)starts the estimate at the engine's current parameters and seed. */
void tui_estimate_restart(tui *t);
/* Takes the replications finished since the last call, never waiting;
 * or, with exactly > 0 (a headless run), exactly that many, waiting for
 * them, so that its frames do not depend on the machine's speed.  True
 * when there were any. */
bool tui_estimate_pump(tui *t, size_t exactly);
void tui_estimate_stop(tui *t);
/* Its three summaries so far (n, mean, 95% half-width). */
void tui_estimate_stats(const tui *t, rwy_stat *thr, rwy_stat *imm, rwy_stat *hold);

/* ---- draw.c ---------------------------------------------------------------- */

enum { TUI_C_FINAL = 1, TUI_C_HOLD, TUI_C_TURN, TUI_C_LANDED, TUI_C_ENTER,
       TUI_C_UP, TUI_C_DOWN, TUI_C_OK, TUI_C_BAD, TUI_C_SEL, TUI_C_TITLE,
       TUI_C_DIM };

void tui_colors_init(tui *t);
/* hh:mm:ss of a simulated time. */
void tui_clock_text(double s, char *buf, size_t n);
/* Draws the whole screen into stdscr (the caller refreshes). */
void tui_draw(tui *t);

#endif
