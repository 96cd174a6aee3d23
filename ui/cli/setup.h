/* setup.h: the scenario of a model-running command: the model's
 * parameters and a few keys of the run (effective rates, ideal, seed,
 * replications, engine), from defaults, a scenario file (--config, INI
 * read by inih) and the command line, in that order of precedence, with
 * where each came from for error messages.
 *
 * Every scenario key is an option (opt.h) over rwy_setup: the model's
 * from its key table (src/params.h), the others from this module's
 * table.  A command's own options may take any of them as RWY_OPT_KEY
 * entries, with the same range and check.
 *
 * Return values: functions returning int give RWY_EXIT_OK, or the exit
 * status after printing one line (rwy_error).
 */
#ifndef RWY_SETUP_H
#define RWY_SETUP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "../../src/engine.h"
#include "../../src/params.h"
#include "opt.h"

#define RWY_MAX_ORIGIN 160
#define RWY_MAX_KEYS 48

typedef struct rwy_setup {
    rwy_params p;
    uint64_t seed;
    uint64_t reps;
    rwy_engine_kind engine;
    bool ideal;
    double beta_si, beta_dw;   /* requested effective rates [1/h], or NAN */
    rwy_fleet fleet;           /* --fleet: both streams' classes; fleet_given */
    bool fleet_given;
    bool tau_delays, readback; /* --tau-delays, --readback: clearance words */
    bool drain;                /* --drain: rwy_params.drain */
    /* where each scenario key was last set: "--pa", "file.ini:3: pa", or
     * "" for its default; indexed by rwy_setup_key() */
    char origin[RWY_MAX_KEYS][RWY_MAX_ORIGIN];
} rwy_setup;

void rwy_setup_default(rwy_setup *s);

/* The scenario keys: the model's first, then the setup's own. */
size_t rwy_setup_n_keys(void);
/* The key's index by name ('-' and '_' alike), or -1. */
int rwy_setup_key(const char *name);
/* Key k as an option over rwy_setup. */
void rwy_setup_key_opt(size_t k, rwy_opt *o);
/* The option entry of one of the setup's own keys (seed, reps, engine,
 * ideal, beta-si, beta-dw), or NULL. */
const rwy_opt *rwy_setup_extra_key(const char *name);

/* The scenario keys a command takes: every key but the excluded ones
 * (NULL-terminated names, or NULL), as one option set over s, in opts
 * (room for RWY_MAX_KEYS). */
rwy_optset rwy_setup_optset(rwy_setup *s, const char *const *excluded,
                            rwy_opt *opts);

/* The parse of a command with scenario keys: --config reads a file into
 * s; options given record their origin; finish applies --ideal and the
 * effective rates, then checks the whole set. */
typedef struct rwy_setup_parse {
    rwy_setup *s;
    const char *cmd;
} rwy_setup_parse;
rwy_parse_hooks rwy_setup_hooks(rwy_setup_parse *sp);

/* Reads a scenario file into s. */
int rwy_setup_read_ini(rwy_setup *s, const char *cmd, const char *path);

/* Help sections "Model parameters" and "Scenario" of the keys taken. */
void rwy_setup_help(FILE *f, const rwy_setup *s, const char *const *excluded);

/* Writes s as a scenario file that --config reads back exactly; 0, or
 * -1 on a stream error. */
int rwy_setup_write_ini(FILE *f, const rwy_setup *s);

#endif
