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

/* What a command takes besides the scenario keys. */
typedef struct rwy_cmd_spec {
    const char *synopsis;       /* heads the help text */
    const rwy_opt *opts;        /* the command's own options */
    size_t n_opts;
    const char *const *excluded; /* scenario keys that are not options of
                                    this command (a scenario file may still
                                    set them), NULL-terminated; or NULL */
    const char *operands;       /* "FILE..." when it takes operands, else NULL */
} rwy_cmd_spec;

/* Parses argv (argv[0] is the command's name).  With s, the scenario keys
 * and --config are options too, and s ends complete and checked; without,
 * only the command's own options.  *first_operand (when the spec takes
 * operands) gets the index of the first operand.  Returns RWY_EXIT_OK,
 * RWY_EXIT_USAGE after printing one line to stderr, or -1 after printing
 * help to stdout (the caller exits 0). */
int rwy_cmd_parse(int argc, char **argv, const rwy_cmd_spec *spec, void *ctx,
                  rwy_setup *s, int *first_operand);

/* The help text; s gives the defaults shown, NULL for a command without
 * scenario keys. */
void rwy_cmd_help(FILE *f, const char *cmd, const rwy_cmd_spec *spec,
                  const rwy_setup *s);

/* The scenario key index of a name, or -1 (for origin[]). */
int rwy_setup_key(const char *name);

/* Silences rwy_error() (the other ranks of an MPI run). */
void rwy_error_silence(bool quiet);

/* Writes s as a scenario file that --config reads back exactly. */
int rwy_setup_write_ini(FILE *f, const rwy_setup *s);

/* Parses an unsigned integer in [lo, hi]; 0 or -1 with err. */
int rwy_parse_uint(const char *text, uint64_t lo, uint64_t hi, uint64_t *out,
                   char *err, size_t errlen);

/* Parses a number in [lo, hi]; 0, or -1 with "'TEXT' is out of range;
 * allowed [LO, HI]" in err. */
int rwy_parse_range(const char *text, double lo, double hi, double *out, char *err,
                    size_t errlen);

/* Parses "a,b,c" into at most max finite numbers; 0, or -1 with err. */
int rwy_parse_list(const char *text, double *v, size_t max, size_t *n,
                   char *err, size_t errlen);

/* Parses a grid "LO,HI,STEP" with 0 < LO <= HI and STEP > 0 (per hour). */
int rwy_parse_grid(const char *text, double g[3], char *err, size_t errlen);

/* Prints "rwycap CMD: MESSAGE" to stderr. */
void rwy_error(const char *cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

#endif
