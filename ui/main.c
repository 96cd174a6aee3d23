/* main.c: rwycap's entry point: dispatches to a subcommand. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "../src/rng.h"
#include "commands.h"
#include "config.h"
#include "options.h"

static const rwy_command commands[] = {
    { .name = "run", .run = cmd_run,
      .summary = "replications at one operating point: throughput, "
                 "immediate turns, holding" },
    { .name = "sweep", .run = cmd_sweep,
      .summary = "Monte Carlo sweep over arrival rates, modes and P_A, to CSV" },
    { .name = "theory", .run = cmd_theory,
      .summary = "the appendix's closed forms over a (beta_SI, beta_DW) grid" },
    { .name = "analyze", .run = cmd_analyze,
      .summary = "tables from sweeps: surfaces, curves, slopes, validation" },
    { .name = "render", .run = cmd_render,
      .summary = "the paper's figures as PNG, PDF or SVG (Cairo, Pango)" },
    { .name = "tui", .run = cmd_tui,
      .summary = "the live view: turn the knobs while the simulation runs" },
    { .name = "atc", .run = cmd_atc,
      .summary = "the automated vectoring planner of the second case study" },
};
#define N_COMMANDS (sizeof commands / sizeof commands[0])

static void usage(FILE *f)
{
    fprintf(f, "usage: rwycap COMMAND [OPTION]...\n"
               "Runway capacity of two merging arrival streams under "
               "communication\nand human uncertainty.\n\nCommands:\n");
    for (size_t i = 0; i < N_COMMANDS; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
    fprintf(f, "\n'rwycap COMMAND --help' describes a command; rwycap(1) all "
               "of them.\n  --version  print the version\n");
}

int main(int argc, char **argv)
{
    rwy_lib_init();
    if (argc < 2) {
        /* on a terminal, the live view; elsewhere, how to call it */
        if (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO)) {
            char *av[] = { (char *)"tui", NULL };
            return cmd_tui(1, av);
        }
        usage(stderr);
        return RWY_EXIT_USAGE;
    }
    const char *name = argv[1];
    if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0 ||
        strcmp(name, "help") == 0) {
        if (argc > 2 && strcmp(name, "help") == 0) {
            for (size_t i = 0; i < N_COMMANDS; i++)
                if (strcmp(argv[2], commands[i].name) == 0) {
                    char *av[] = { argv[2], (char *)"--help", NULL };
                    return commands[i].run(2, av);
                }
            fprintf(stderr, "rwycap: '%s' is not a command; see 'rwycap --help'\n",
                    argv[2]);
            return RWY_EXIT_USAGE;
        }
        usage(stdout);
        return RWY_EXIT_OK;
    }
    if (strcmp(name, "--version") == 0) {
        printf("rwycap %s\n", PACKAGE_VERSION);
        return RWY_EXIT_OK;
    }
    for (size_t i = 0; i < N_COMMANDS; i++)
        if (strcmp(name, commands[i].name) == 0)
            return commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "rwycap: '%s' is not a command; see 'rwycap --help'\n", name);
    return RWY_EXIT_USAGE;
}
