/* command.c: running a command from its table entry, and the dispatch
 * from the program's table of commands. */
#include "command.h"

#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "mpi.h"

/* ---- help ------------------------------------------------------------------- */

void rwy_cmd_help(FILE *f, const rwy_cmd *cmd, const void *opts, const rwy_setup *s)
{
    fprintf(f, "usage: rwycap %s [OPTION]...%s%s\n%s\n", cmd->name,
            cmd->operands ? " " : "", cmd->operands ? cmd->operands : "",
            cmd->synopsis);
    if (cmd->synopsis_more)
        cmd->synopsis_more(f);
    fprintf(f, "\nOptions:\n");
    rwy_optset own = { cmd->opts, cmd->n_opts, (void *)opts, cmd->opts_size };
    rwy_opt_help(f, &own);
    if (cmd->scenario)
        rwy_help_item(f, "--config FILE", 28, "read scenario keys from an INI file; "
                      "options override it");
    rwy_help_item(f, "-h, --help", 28, "show this help");
    if (cmd->scenario)
        rwy_setup_help(f, s, cmd->excluded);
    fprintf(f, "\nExit status: 0 success, 1 failure while running, 2 bad "
               "input.\nSee rwycap(1).\n");
}

/* Help written to standard output: RWY_EXIT_OK, or RWY_EXIT_FAIL when it
 * could not be (a full disk, a closed pipe). */
static int stdout_status(const char *who)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        rwy_message("rwycap%s%s: standard output: write error", who ? " " : "",
                    who ? who : "");
        return RWY_EXIT_FAIL;
    }
    return RWY_EXIT_OK;
}

/* ---- one command -------------------------------------------------------------- */

static int check_operands(const rwy_cmd *cmd, int n, char **ops)
{
    if (!cmd->operands && n > 0) {
        rwy_error(cmd->name, "'%s': unexpected argument; see 'rwycap %s --help'",
                  ops[0], cmd->name);
        return RWY_EXIT_USAGE;
    }
    if (n < cmd->min_operands) {
        rwy_error(cmd->name, "no %s given; see 'rwycap %s --help'",
                  cmd->operands_noun ? cmd->operands_noun : "operand", cmd->name);
        return RWY_EXIT_USAGE;
    }
    if (cmd->max_operands >= 0 && n > cmd->max_operands) {
        rwy_error(cmd->name, "'%s': one %s at a time", ops[cmd->max_operands],
                  cmd->operands_noun ? cmd->operands_noun : "operand");
        return RWY_EXIT_USAGE;
    }
    return RWY_EXIT_OK;
}

/* mpirun (Open MPI, MPICH, Slurm's PMI) marks the processes it starts. */
static bool mpi_launched(void)
{
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") || getenv("PMIX_RANK");
}

/* MPI comes first, so that a rank other than 0 stays silent from the
 * first message on. */
static int mpi_begin(rwy_call *c, int *argc, char ***argv)
{
    if (!c->cmd->mpi || !mpi_launched())
        return RWY_EXIT_OK;
    if (!rwy_mpi_available()) {
        rwy_error(c->name, "started by mpirun, but this rwycap was built "
                  "without MPI (configure --with-mpi)");
        return RWY_EXIT_USAGE;
    }
    if (rwy_mpi_init(argc, argv, &c->rank, &c->size) != 0) {
        rwy_error(c->name, "MPI_Init failed");
        return RWY_EXIT_FAIL;
    }
    c->mpi = true;
    rwy_error_silence(c->rank != 0);
    return RWY_EXIT_OK;
}

static int mpi_end(const rwy_call *c, int status)
{
    if (c->mpi) {
        /* one rank failing must not leave the others waiting for it */
        if (status != RWY_EXIT_OK && c->size > 1)
            rwy_mpi_abort(status);
        rwy_mpi_finalize();
    }
    return status;
}

int rwy_cmd_run(const rwy_cmd *cmd, int argc, char **argv)
{
    rwy_call c = { .cmd = cmd, .name = cmd->name, .rank = 0, .size = 1 };
    int status = mpi_begin(&c, &argc, &argv);
    if (status != RWY_EXIT_OK)
        return status;
    c.argc = argc;
    c.argv = argv;
    void *opts = calloc(1, cmd->opts_size ? cmd->opts_size : 1);
    rwy_setup *s = cmd->scenario ? malloc(sizeof *s) : NULL;
    rwy_parsed *parsed = malloc(sizeof *parsed);
    rwy_opt *keys = cmd->scenario ? calloc(RWY_MAX_KEYS, sizeof *keys) : NULL;
    if (!opts || !parsed || (cmd->scenario && (!s || !keys))) {
        rwy_error(cmd->name, "out of memory");
        status = RWY_EXIT_FAIL;
        goto out;
    }
    if (s)
        rwy_setup_default(s);
    if (cmd->init)
        cmd->init(opts, s);
    rwy_optset sets[2] = { { cmd->opts, cmd->n_opts, opts, cmd->opts_size } };
    size_t n_sets = 1;
    rwy_setup_parse sp = { .s = s, .cmd = cmd->name };
    rwy_parse_hooks hooks = { 0 };
    if (s) {
        sets[n_sets++] = rwy_setup_optset(s, cmd->excluded, keys);
        hooks = rwy_setup_hooks(&sp);
    }
    /* messages name the command as the person typed it */
    char *argv0 = argv[0];
    argv[0] = (char *)cmd->name;
    status = rwy_opt_parse(argc, argv, sets, n_sets, &hooks, parsed);
    argv[0] = argv0;
    if (status == RWY_EXIT_HELP) {
        status = RWY_EXIT_OK;
        if (c.rank == 0) {
            rwy_cmd_help(stdout, cmd, opts, s);
            status = stdout_status(cmd->name);
        }
        goto out;
    }
    if (status != RWY_EXIT_OK)
        goto out;
    c.n_operands = argc - parsed->first_operand;
    c.operands = argv + parsed->first_operand;
    if ((status = check_operands(cmd, c.n_operands, c.operands)) != RWY_EXIT_OK ||
        (status = rwy_parsed_check_paths(parsed, cmd->name, argc, argv)) != RWY_EXIT_OK)
        goto out;
    c.opts = opts;
    c.s = s;
    c.parsed = parsed;
    status = cmd->exec(&c);
out:
    free(keys);
    free(parsed);
    free(s);
    free(opts);
    return mpi_end(&c, status);
}

int rwy_cmd_check(const rwy_cmd *cmd, char *err, size_t errlen)
{
    if (!cmd->name || !cmd->summary || !cmd->synopsis) {
        snprintf(err, errlen, "%s: an entry without name, summary or synopsis",
                 cmd->name ? cmd->name : "?");
        return -1;
    }
    if (!cmd->exec)
        return 0;   /* a group */
    void *opts = calloc(1, cmd->opts_size ? cmd->opts_size : 1);
    rwy_setup *s = malloc(sizeof *s);
    rwy_opt *keys = calloc(RWY_MAX_KEYS, sizeof *keys);
    int rc = -1;
    if (opts && s && keys) {
        rwy_setup_default(s);
        if (cmd->init)
            cmd->init(opts, s);
        rwy_optset sets[2] = { { cmd->opts, cmd->n_opts, opts, cmd->opts_size } };
        size_t n = 1;
        if (cmd->scenario)
            sets[n++] = rwy_setup_optset(s, cmd->excluded, keys);
        char why[RWY_ERRLEN];
        rc = rwy_opt_check(sets, n, why, sizeof why);
        if (rc != 0)
            snprintf(err, errlen, "%s: %s", cmd->name, why);
    } else {
        snprintf(err, errlen, "out of memory");
    }
    free(keys);
    free(s);
    free(opts);
    return rc;
}

/* ---- the table ----------------------------------------------------------------- */

static bool is_help(const char *a)
{
    return strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0;
}

/* The entry of that name among the members of group (NULL: the top). */
static const rwy_cmd *find(const rwy_cmd *const *t, size_t n, const char *group,
                           const char *name)
{
    size_t gl = group ? strlen(group) : 0;
    for (size_t i = 0; i < n; i++) {
        const char *e = t[i]->name;
        if (group && (strncmp(e, group, gl) != 0 || e[gl] != ' '))
            continue;
        if (!group && strchr(e, ' '))
            continue;
        if (strcmp(group ? e + gl + 1 : e, name) == 0)
            return t[i];
    }
    return NULL;
}

/* The list of commands (of one group, or the top). */
static void usage(FILE *f, const rwy_cmd *const *t, size_t n, const rwy_cmd *group)
{
    size_t gl = group ? strlen(group->name) : 0;
    if (group)
        fprintf(f, "usage: rwycap %s COMMAND [OPTION]...\n%s\n\nCommands:\n",
                group->name, group->synopsis);
    else
        fprintf(f, "usage: rwycap COMMAND [OPTION]...\n"
                   "Runway capacity of two merging arrival streams under "
                   "communication\nand human uncertainty.\n\nCommands:\n");
    for (size_t i = 0; i < n; i++) {
        const char *e = t[i]->name;
        if (group ? strncmp(e, group->name, gl) == 0 && e[gl] == ' ' : !strchr(e, ' '))
            fprintf(f, "  %-*s %s\n", group ? 8 : 10, group ? e + gl + 1 : e,
                    t[i]->summary);
    }
    if (!group)
        fprintf(f, "\n'rwycap COMMAND --help' (or 'rwycap help COMMAND') describes a "
                   "command;\nrwycap(1) all of them.  On a terminal, rwycap alone opens "
                   "the live view.\n  --version  print the version\n");
}

/* Runs a group's member, argv[0] the group's name. */
static int run_group(const rwy_cmd *const *t, size_t n, const rwy_cmd *g, int argc,
                     char **argv)
{
    if (argc < 2) {
        rwy_error(g->name, "a command is needed; see 'rwycap %s --help'", g->name);
        return RWY_EXIT_USAGE;
    }
    if (is_help(argv[1])) {
        usage(stdout, t, n, g);
        return stdout_status(g->name);
    }
    const rwy_cmd *c = find(t, n, g->name, argv[1]);
    if (!c) {
        rwy_error(g->name, "'%s' is not a command; see 'rwycap %s --help'", argv[1],
                  g->name);
        return RWY_EXIT_USAGE;
    }
    return rwy_cmd_run(c, argc - 1, argv + 1);
}

/* "rwycap help [CMD [SUB]]": CMD's (or SUB's) help, else the list. */
static int help_of(const rwy_cmd *const *t, size_t n, int argc, char **argv)
{
    const rwy_cmd *c = argc > 2 ? find(t, n, NULL, argv[2]) : NULL;
    if (argc > 2 && !c && strcmp(argv[2], "help") != 0) {
        rwy_message("rwycap: '%s' is not a command; see 'rwycap --help'", argv[2]);
        return RWY_EXIT_USAGE;
    }
    int extra = c && !c->exec ? 4 : 3;   /* a group names a member */
    if (argc > extra) {
        rwy_message("rwycap: help '%s': unexpected argument", argv[extra]);
        return RWY_EXIT_USAGE;
    }
    if (!c) {
        usage(stdout, t, n, NULL);
        return stdout_status(NULL);
    }
    char *av[] = { argv[2], argc > 3 ? argv[3] : (char *)"--help",
                   argc > 3 ? (char *)"--help" : NULL, NULL };
    return c->exec ? rwy_cmd_run(c, 2, av) : run_group(t, n, c, argc > 3 ? 3 : 2, av);
}

int rwy_cmd_main(const rwy_cmd *const *t, size_t n, int argc, char **argv)
{
    if (argc < 2) {
        rwy_message("rwycap: a command is needed; see 'rwycap --help'");
        return RWY_EXIT_USAGE;
    }
    const char *name = argv[1];
    bool version = strcmp(name, "--version") == 0;
    if ((version || is_help(name)) && argc > 2) {
        rwy_message("rwycap: %s: takes nothing after it", name);
        return RWY_EXIT_USAGE;
    }
    if (version) {
        printf("rwycap %s\n", PACKAGE_VERSION);
        return stdout_status(NULL);
    }
    if (is_help(name)) {
        usage(stdout, t, n, NULL);
        return stdout_status(NULL);
    }
    if (strcmp(name, "help") == 0)
        return help_of(t, n, argc, argv);
    const rwy_cmd *c = find(t, n, NULL, name);
    if (!c) {
        rwy_message("rwycap: '%s' is not a command; see 'rwycap --help'", name);
        return RWY_EXIT_USAGE;
    }
    if (!c->exec)
        return run_group(t, n, c, argc - 1, argv + 1);
    return rwy_cmd_run(c, argc - 1, argv + 1);
}

/* ---- the command line as a record -------------------------------------------------- */

/* The command's own option called exactly name, or NULL. */
static const rwy_opt *own_option(const rwy_cmd *cmd, const char *name, size_t len)
{
    for (size_t i = 0; i < cmd->n_opts; i++)
        if (cmd->opts[i].name && strlen(cmd->opts[i].name) == len &&
            strncmp(cmd->opts[i].name, name, len) == 0)
            return &cmd->opts[i];
    return NULL;
}

/* Whether a (an argument "--name" or "--name=...", getopt's abbreviations
 * included) is an option in skip; *with_arg says its value follows. */
static bool skipped_option(const rwy_cmd *cmd, const char *a, const char *const *skip,
                           bool *with_arg)
{
    if (strncmp(a, "--", 2) != 0 || !a[2])
        return false;
    const char *name = a + 2;
    size_t len = strcspn(name, "=");
    for (const char *const *s = skip; s && *s; s++) {
        /* an abbreviation, unless it is another option's whole name */
        if (strncmp(*s, name, len) != 0 || (strlen(*s) != len && own_option(cmd, name, len)))
            continue;
        const rwy_opt *o = own_option(cmd, *s, strlen(*s));
        *with_arg = name[len] != '=' && o && o->kind != RWY_OPT_FLAG;
        return true;
    }
    return false;
}

/* a as a shell word: as it is, in single quotes, or as $'...' when it
 * holds control characters (a newline would break the comment line). */
static void write_word(FILE *f, const char *a)
{
    bool plain = *a != '\0', control = false;
    for (const unsigned char *p = (const unsigned char *)a; *p; p++) {
        plain &= strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                        "0123456789_./,:=+-@%", *p) != NULL;
        control |= *p < 0x20 || *p == 0x7f;
    }
    if (plain) {
        fprintf(f, " %s", a);
        return;
    }
    fputs(control ? " $'" : " '", f);
    for (const unsigned char *p = (const unsigned char *)a; *p; p++)
        if (*p == '\'')
            fputs(control ? "\\'" : "'\\''", f);
        else if (control && *p == '\\')
            fputs("\\\\", f);
        else if (control && (*p < 0x20 || *p == 0x7f))
            fprintf(f, "\\x%02x", *p);
        else
            fputc(*p, f);
    fputc('\'', f);
}

void rwy_call_write_command(FILE *f, const rwy_call *c, const char *const *skip)
{
    fputs("# command: rwycap", f);
    for (int i = 0; i < c->argc; i++) {
        bool with_arg = false;
        if (skipped_option(c->cmd, c->argv[i], skip, &with_arg)) {
            i += with_arg;
            continue;
        }
        write_word(f, c->argv[i]);
    }
    fputc('\n', f);
}
