/* command.h: a subcommand of rwycap as one table entry, in the manner of
 * tmux's cmd_entry: its name, help, option table and the function that
 * runs it.  The program's one table of commands is in ui/main.c; each
 * command is defined in its own file under ui/cmd/.
 *
 * The runner owns the call: it allocates the command's options struct,
 * lets the command fill its defaults, parses argv (the command's own
 * options, and with `scenario` the scenario keys and --config), checks
 * the operands and that no output replaces another file named, prints
 * help for --help, and then calls exec.  So a command's exec starts with
 * every value read and checked.
 */
#ifndef RWY_COMMAND_H
#define RWY_COMMAND_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "cli.h"
#include "opt.h"
#include "setup.h"

typedef struct rwy_cmd rwy_cmd;

/* What exec gets: everything parsed.  The runner owns it all. */
typedef struct rwy_call {
    const rwy_cmd *cmd;
    const char *name;       /* as messages say it: "run", "atc sweep" */
    int argc;               /* the command's argv, its name first */
    char **argv;
    void *opts;             /* the command's options struct */
    rwy_setup *s;           /* the scenario (commands with scenario keys) */
    int n_operands;
    char **operands;
    const rwy_parsed *parsed;
    bool mpi;               /* started by mpirun (commands with .mpi) */
    int rank, size;
} rwy_call;

struct rwy_cmd {
    const char *name;       /* "run"; "atc sweep" for a group's member; a
                               group's own entry has no exec */
    const char *summary;    /* one line, for the list of commands */
    const char *synopsis;   /* heads --help */
    void (*synopsis_more)(FILE *f); /* written after the synopsis: a table */
    const char *operands;   /* "SWEEP.csv...", for help; NULL: none */
    const char *operands_noun; /* "figure": "no figure given" */
    int min_operands, max_operands; /* max -1: any number */
    const rwy_opt *opts;
    size_t n_opts;
    size_t opts_size;       /* sizeof the options struct */
    void (*init)(void *opts, rwy_setup *s); /* defaults, before parsing */
    bool scenario;          /* takes the scenario keys and --config */
    const char *const *excluded; /* scenario keys it does not take */
    bool mpi;               /* may run under mpirun: MPI starts first */
    int (*exec)(const rwy_call *c); /* returns an RWY_EXIT_* status */
};

/* The option fields of an entry: the table and the command's options
 * struct, which init fills with defaults. */
#define RWY_CMD_OPTIONS(table, type, init_fn)                                  \
    .opts = (table), .n_opts = RWY_NOPTS(table), .opts_size = sizeof(type),   \
    .init = (init_fn)

/* Runs the table's command named by argv (argv[0] the program), groups
 * included ("atc sweep"); prints the list of commands for --help or an
 * unknown name.  Returns the process's exit status. */
int rwy_cmd_main(const rwy_cmd *const *table, size_t n, int argc, char **argv);

/* Runs one command; argv[0] is its name. */
int rwy_cmd_run(const rwy_cmd *cmd, int argc, char **argv);

/* Writes a command's help (what --help prints). */
void rwy_cmd_help(FILE *f, const rwy_cmd *cmd, const void *opts,
                  const rwy_setup *s);

/* Checks a command's tables (rwy_opt_check, with its scenario keys and
 * defaults as init leaves them) and its entry; for the tests.  0, or -1
 * with the fault in err. */
int rwy_cmd_check(const rwy_cmd *cmd, char *err, size_t errlen);

/* The option values of c as the sweep header records a command line:
 * argv quoted for a shell where needed, leaving out the options named
 * in skip (NULL-terminated long names) which do not change the output. */
void rwy_call_write_command(FILE *f, const rwy_call *c, const char *const *skip);

#endif
