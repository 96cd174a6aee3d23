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
        if (c.rank == 0)
            rwy_cmd_help(stdout, cmd, opts, s);
        status = RWY_EXIT_OK;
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
        char why[400];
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
        fprintf(f, "\n'rwycap COMMAND --help' describes a command; rwycap(1) all "
                   "of them.\n  --version  print the version\n");
}

/* Runs a group's member, argv[0] the group's name. */
static int run_group(const rwy_cmd *const *t, size_t n, const rwy_cmd *g, int argc,
                     char **argv)
{
    if (argc < 2) {
        usage(stderr, t, n, g);
        return RWY_EXIT_USAGE;
    }
    if (is_help(argv[1])) {
        usage(stdout, t, n, g);
        return RWY_EXIT_OK;
    }
    const rwy_cmd *c = find(t, n, g->name, argv[1]);
    if (!c) {
        rwy_error(g->name, "'%s' is not a command; see 'rwycap %s --help'", argv[1],
                  g->name);
        return RWY_EXIT_USAGE;
    }
    return rwy_cmd_run(c, argc - 1, argv + 1);
}

int rwy_cmd_main(const rwy_cmd *const *t, size_t n, int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr, t, n, NULL);
        return RWY_EXIT_USAGE;
    }
    const char *name = argv[1];
    if (strcmp(name, "--version") == 0) {
        printf("rwycap %s\n", PACKAGE_VERSION);
        return RWY_EXIT_OK;
    }
    if (is_help(name)) {
        usage(stdout, t, n, NULL);
        return RWY_EXIT_OK;
    }
    /* "help CMD [SUB]" is "CMD [SUB] --help" */
    char *av[5];
    if (strcmp(name, "help") == 0) {
        if (argc == 2 || argc > 4) {
            usage(stdout, t, n, NULL);
            return RWY_EXIT_OK;
        }
        av[0] = argv[0];
        av[1] = argv[2];
        av[2] = argc == 4 ? argv[3] : (char *)"--help";
        av[3] = argc == 4 ? (char *)"--help" : NULL;
        av[4] = NULL;
        argv = av;
        name = argv[1];
    }
    const rwy_cmd *c = find(t, n, NULL, name);
    if (!c) {
        fprintf(stderr, "rwycap: '%s' is not a command; see 'rwycap --help'\n", name);
        return RWY_EXIT_USAGE;
    }
    if (!c->exec)
        return run_group(t, n, c, argc - 1, argv + 1);
    return rwy_cmd_run(c, argc - 1, argv + 1);
}

/* ---- the command line as a record -------------------------------------------------- */

static bool takes_arg(const rwy_cmd *cmd, const char *name)
{
    for (size_t i = 0; i < cmd->n_opts; i++)
        if (cmd->opts[i].name && strcmp(cmd->opts[i].name, name) == 0)
            return cmd->opts[i].kind != RWY_OPT_FLAG;
    return false;
}

void rwy_call_write_command(FILE *f, const rwy_call *c, const char *const *skip)
{
    fputs("# command: rwycap", f);
    for (int i = 0; i < c->argc; i++) {
        const char *a = c->argv[i];
        bool skipped = false;
        for (const char *const *s = skip; s && *s && !skipped; s++) {
            size_t l = strlen(*s);
            if (strncmp(a, "--", 2) != 0 || strncmp(a + 2, *s, l) != 0)
                continue;
            if (a[2 + l] == '\0') {
                skipped = true;
                if (takes_arg(c->cmd, *s))
                    i++;
            } else if (a[2 + l] == '=') {
                skipped = true;
            }
        }
        if (skipped)
            continue;
        bool plain = *a != '\0';
        for (const char *p = a; *p; p++)
            plain &= strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                            "0123456789_./,:=+-@%", *p) != NULL;
        if (plain) {
            fprintf(f, " %s", a);
            continue;
        }
        fputs(" '", f);
        for (const char *p = a; *p; p++)
            if (*p == '\'')
                fputs("'\\''", f);
            else
                fputc(*p, f);
        fputc('\'', f);
    }
    fputc('\n', f);
}
