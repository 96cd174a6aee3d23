/* options.h: the settings of a model-running command, from defaults, a
 * scenario file (--config) and the command line, in that order of
 * precedence (later wins), with where each came from for error messages.
 *
 * Scenario keys are the model's parameters (rwy_param_keys) and the keys of
 * this module: beta-si, beta-dw, ideal, seed, reps, engine.  A command adds
 * options of its own through a table of rwy_opt.
 */
#ifndef RWY_OPTIONS_H
#define RWY_OPTIONS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "../src/engine.h"
#include "../src/params.h"

/* Exit statuses of every command. */
enum { RWY_EXIT_OK = 0, RWY_EXIT_FAIL = 1, RWY_EXIT_USAGE = 2 };

/* A command's own option.  set() gets the argument (NULL for a flag) and
 * returns 0, or -1 with "what is wrong; what is allowed" in err. */
typedef struct rwy_opt {
    const char *name;   /* long name, without dashes */
    int short_name;     /* or 0 */
    const char *arg;    /* argument's name in help ("FILE"), NULL: a flag */
    const char *help;
    int (*set)(void *ctx, const char *arg, char *err, size_t errlen);
} rwy_opt;

#define RWY_MAX_ORIGIN 160

typedef struct rwy_setup {
    rwy_params p;
    uint64_t seed;
    uint64_t reps;
    rwy_engine_kind engine;
    bool ideal;
    double beta_si, beta_dw;   /* requested effective rates [1/h], or NAN */
    /* where each scenario key was last set: "--pa", "file.ini:3: pa", or
     * "" for its default; indexed by rwy_setup_key_index() */
    char origin[32][RWY_MAX_ORIGIN];
} rwy_setup;

void rwy_setup_default(rwy_setup *s);

/* Parses argv (argv[0] is the command's name).  Returns RWY_EXIT_OK with s
 * complete and checked, RWY_EXIT_USAGE after printing one line to stderr,
 * or -1 after printing help to stdout (the caller exits 0).  `synopsis`
 * heads the help text. */
int rwy_setup_parse(rwy_setup *s, int argc, char **argv, const char *synopsis,
                    const rwy_opt *extra, size_t n_extra, void *ctx);

/* The help text: synopsis, the command's options, the scenario keys with
 * their defaults, units and ranges. */
void rwy_setup_help(FILE *f, const char *cmd, const char *synopsis,
                    const rwy_opt *extra, size_t n_extra);

/* Writes s as a scenario file that --config reads back exactly. */
int rwy_setup_write_ini(FILE *f, const rwy_setup *s);

/* Parses an unsigned integer in [lo, hi]; 0 or -1 with err. */
int rwy_parse_uint(const char *text, uint64_t lo, uint64_t hi, uint64_t *out,
                   char *err, size_t errlen);

/* Prints "rwycap CMD: MESSAGE" to stderr. */
void rwy_error(const char *cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

#endif
