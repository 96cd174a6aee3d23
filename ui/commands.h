/* commands.h: the subcommands of rwycap, one file each, listed in the
 * table of main.c.  A command gets argv with its own name in argv[0] and
 * returns the program's exit status (RWY_EXIT_* of options.h). */
#ifndef RWY_COMMANDS_H
#define RWY_COMMANDS_H

typedef struct rwy_command {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
} rwy_command;

int cmd_run(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_theory(int argc, char **argv);
int cmd_analyze(int argc, char **argv);
int cmd_render(int argc, char **argv);
int cmd_tui(int argc, char **argv);
int cmd_atc(int argc, char **argv);

#endif
