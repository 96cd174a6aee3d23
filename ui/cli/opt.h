/* opt.h: command-line options as data.
 *
 * An option is an entry in a table: its names, its kind, where it stores
 * (an offset into the command's options struct, RWY_AT), its bounds and
 * its help.  From such tables the parser reads argv, checks every value
 * and says in one line what is wrong and what is allowed; the help text is
 * written from them too, each default read from the struct the command
 * filled before parsing, so help cannot disagree with what runs.  A
 * callback (RWY_OPT_CUSTOM) remains for the few values data cannot
 * describe.  Tables are static; nothing here allocates what outlives a
 * call.
 *
 * Values the model knows (P_A, latency, seed, ...) are RWY_OPT_KEY
 * entries: they take the range, the check and the help of the scenario
 * key of that name (setup.h), whichever command declares them.
 *
 * Return values: functions returning int give 0, or -1 with "what is
 * wrong; what is allowed" in err (the caller adds the option's name).
 */
#ifndef RWY_OPT_H
#define RWY_OPT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef enum rwy_opt_kind {
    RWY_OPT_FLAG,   /* bool, set by the bare option (true|false in a file) */
    RWY_OPT_UINT,   /* an unsigned integer field of any width, in [min, max] */
    RWY_OPT_REAL,   /* double in range */
    RWY_OPT_ENUM,   /* an enum field: the index of one of words */
    RWY_OPT_LIST,   /* doubles "a,b,c": counted (RWY_LIST_AT) or a tuple */
    RWY_OPT_STRING, /* const char *: any text */
    RWY_OPT_PATH,   /* const char *: a file; see io */
    RWY_OPT_KEY,    /* the scenario key `key` (default: name), stored here */
    RWY_OPT_CUSTOM, /* parse() reads it into the field */
    RWY_OPT_GROUP   /* the options of group, their fields at this offset */
} rwy_opt_kind;

/* PATH options: an output must not be another output or an input of the
 * same call; FILE_ONLY refuses "-" (standard input or output);
 * STDIO_DEFAULT: unset (NULL) means standard output or input. */
enum {
    RWY_IO_IN = 1,
    RWY_IO_OUT = 2,
    RWY_IO_FILE_ONLY = 4,
    RWY_IO_STDIO_DEFAULT = 8
};

typedef struct rwy_range {
    double lo, hi;
    bool lo_open, hi_open;
} rwy_range;

typedef struct rwy_opt rwy_opt;

typedef struct rwy_opt_group {
    const rwy_opt *opts;
    size_t n;
} rwy_opt_group;

struct rwy_opt {
    const char *name;       /* long name, without dashes */
    int short_name;         /* or 0 */
    rwy_opt_kind kind;
    size_t offset, size;    /* of the field: RWY_AT */
    size_t count_offset;    /* of a counted list's size_t count: RWY_LIST_AT */
    bool counted;
    const char *arg;        /* the argument's name in help; ENUM: the words */
    const char *help;       /* KEY: the key's own when NULL */
    const char *def;        /* the default as help says it; NULL: the value */
    const char *unit;       /* appended to values in help and range errors */
    uint64_t min, max;      /* UINT */
    rwy_range range;        /* REAL; LIST elements */
    const rwy_range *ranges;/* LIST tuple: one range per element */
    const char *const *words; /* ENUM, NULL-terminated: RWY_WORDS */
    const char *key;        /* KEY; LIST: elements checked by this key */
    const char *what;       /* LIST: what the values are, in errors */
    size_t min_n;           /* counted LIST: fewest values (0 means 1) */
    bool ascending;         /* LIST: strictly ascending */
    bool distinct;          /* LIST: no value twice */
    bool whole;             /* LIST: whole numbers */
    unsigned io;            /* PATH: RWY_IO_* */
    /* CUSTOM: reads arg into the field; 0 or -1 with err */
    int (*parse)(void *field, const char *arg, char *err, size_t errlen);
    /* CUSTOM: the field as help shows its default (else def) */
    void (*format)(const void *field, char *buf, size_t n);
    const rwy_opt_group *group; /* GROUP */
};

#define RWY_AT(T, f) .offset = offsetof(T, f), .size = sizeof(((T *)0)->f)
#define RWY_LIST_AT(T, f, n)                                                  \
    RWY_AT(T, f), .count_offset = offsetof(T, n), .counted = true
#define RWY_WORDS(...) ((const char *const[]){ __VA_ARGS__, NULL })
#define RWY_GROUP_OF(table)                                                   \
    (&(const rwy_opt_group){ (table), sizeof(table) / sizeof((table)[0]) })
#define RWY_NOPTS(table) (sizeof(table) / sizeof((table)[0]))

/* The usual -o, --output FILE, standard output by default; what is "the
 * report", "the CSV"... */
#define RWY_OPT_OUTPUT(T, f, what)                                            \
    { .name = "output", .short_name = 'o', .kind = RWY_OPT_PATH, RWY_AT(T, f), \
      .arg = "FILE", .io = RWY_IO_OUT | RWY_IO_STDIO_DEFAULT,                 \
      .help = "write " what " to FILE" }

/* One table of options and the struct its offsets point into (size: of
 * that struct, for rwy_opt_check; 0 when unknown). */
typedef struct rwy_optset {
    const rwy_opt *opts;
    size_t n;
    void *base;
    size_t size;
} rwy_optset;

/* ---- one option --------------------------------------------------------- */

/* Reads arg (NULL for a flag given bare) into the option's field of base. */
int rwy_opt_set(const rwy_opt *o, void *base, const char *arg, char *err,
                size_t errlen);

/* The field's value as its default text ("" when there is none to show:
 * a flag, an unset path without def). */
void rwy_opt_default(const rwy_opt *o, const void *base, char *buf, size_t n);

/* The option as help names it: "-o, --output FILE". */
void rwy_opt_usage(const rwy_opt *o, char *buf, size_t n);

/* An option entry standing for o with groups and keys resolved: KEY
 * entries of the setup's own keys become that key's entry stored at o's
 * field.  Returns o itself or tmp. */
const rwy_opt *rwy_opt_resolve(const rwy_opt *o, rwy_opt *tmp);

/* Whether name (with '-' or '_' alike) is the option's. */
bool rwy_opt_named(const char *want, const char *name);

/* ---- parsing -------------------------------------------------------------- */

#define RWY_MAX_OPTS 160
#define RWY_MAX_PATHS 16

/* A file an option names (for the check that outputs stay apart). */
typedef struct rwy_path_use {
    char opt[48];           /* the option as typed ("-o"), or "--output" */
    const char *path;       /* "-" for standard input or output */
    unsigned io;
} rwy_path_use;

/* What a parse found besides the values: the long names of the options
 * given (each once), the files the PATH options and --config name (given
 * or default), and where the operands start. */
typedef struct rwy_parsed {
    const char *given[RWY_MAX_OPTS];
    size_t n_given;
    rwy_path_use path[RWY_MAX_PATHS];
    size_t n_paths;
    int first_operand;
} rwy_parsed;

/* Hooks of a parse, each optional: the scenario file option (--config,
 * offered only with config set); on_set after an option of the set at
 * base was read from the command line; finish once every option is
 * read.  config and finish return RWY_EXIT_OK, or the exit status after
 * printing the error. */
typedef struct rwy_parse_hooks {
    int (*config)(void *ctx, const char *path);
    void (*on_set)(void *ctx, void *base, const char *name);
    int (*finish)(void *ctx);
    void *ctx;
} rwy_parse_hooks;

/* Parses argv (argv[0] the command's name, which prefixes messages) over
 * the option sets, in two passes: --help and --config first, then every
 * other option in order (so options override the file wherever they
 * stand).  Operands may stand between options; how many are allowed is
 * the caller's to check (first_operand in out).  Returns RWY_EXIT_OK,
 * RWY_EXIT_HELP when --help was asked for (the caller prints help), or
 * RWY_EXIT_USAGE after printing one line to stderr. */
int rwy_opt_parse(int argc, char **argv, const rwy_optset *sets, size_t n_sets,
                  const rwy_parse_hooks *hooks, rwy_parsed *out);

/* Whether the option of that long name was given on the command line. */
bool rwy_parsed_given(const rwy_parsed *p, const char *name);

/* Refuses one file named by two outputs, or by an output and an input
 * (operands are inputs): RWY_EXIT_OK, or RWY_EXIT_USAGE after the error. */
int rwy_parsed_check_paths(const rwy_parsed *p, const char *cmd, int argc,
                           char **argv);

/* Checks the tables' entries against themselves, for the tests: kinds
 * that fit their fields' sizes, words, keys and callbacks present, long
 * and short names unique across the sets, and every default shown in help
 * read back by its own option into the same value.  0, or -1 with the
 * first fault in err. */
int rwy_opt_check(const rwy_optset *sets, size_t n_sets, char *err, size_t errlen);

/* Whether an output named out would replace the file named in (the same
 * existing regular file, or the same name in the same folder). */
bool rwy_same_file(const char *out, const char *in);

/* ---- help ----------------------------------------------------------------- */

/* "  OPTION    help text" wrapped at 79 columns, the text at column col
 * (the option on a line of its own when it is too long). */
void rwy_help_item(FILE *f, const char *item, int col, const char *text);

/* The help lines of the options of a set, with "(default: X)" appended
 * where the field holds one. */
void rwy_opt_help(FILE *f, const rwy_optset *set);

/* ---- values --------------------------------------------------------------- */

/* Parses an unsigned integer in [lo, hi]; 0, or -1 with "'TEXT' is not an
 * integer in [LO, HI]". */
int rwy_parse_uint(const char *text, uint64_t lo, uint64_t hi, uint64_t *out,
                   char *err, size_t errlen);

/* Splits "a,b,c" into at most max finite numbers; 0, or -1 with "'x' is
 * not a number", "'TEXT' has more than N values" or "... is an empty
 * list". */
int rwy_parse_list(const char *text, double *v, size_t max, size_t *n,
                   char *err, size_t errlen);

/* "[lo, hi]", "(0, inf)"... with %g numbers. */
void rwy_range_text(const rwy_range *r, char *buf, size_t n);
bool rwy_range_holds(const rwy_range *r, double v);

#endif
