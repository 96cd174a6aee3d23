/* cmd_atc.c: `rwycap atc`, the automated vectoring planner of the paper's
 * second case study: its subcommands in one table. */
#include <stdio.h>
#include <string.h>

#include "atc.h"
#include "commands.h"
#include "options.h"

typedef struct atc_command {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
} atc_command;

static const atc_command atc_commands[] = {
    { .name = "demo", .run = atc_cmd_demo,
      .summary = "labelled synthetic arrival tracks of human vectoring (CSV)" },
    { .name = "train", .run = atc_cmd_train,
      .summary = "learn the planner's cost from demonstrations (model file)" },
    { .name = "eval", .run = atc_cmd_eval,
      .summary = "the planner against the demonstrations, group by group" },
    { .name = "sweep", .run = atc_cmd_sweep,
      .summary = "the case study: augmented traffic over counts and P_A (sweep CSV)" },
};
#define N_ATC (sizeof atc_commands / sizeof atc_commands[0])

int atc_parse_airport(const char *text, atc_geodetic *g, char *err, size_t errlen)
{
    double v[3];
    size_t n;
    if (rwy_parse_list(text, v, 3, &n, err, errlen) != 0 || n != 3 ||
        !(v[0] >= -90 && v[0] <= 90) || !(v[1] >= -180 && v[1] <= 180)) {
        snprintf(err, errlen, "'%s' is not LAT,LON,ELEV (degrees, degrees, metres)",
                 text);
        return -1;
    }
    *g = (atc_geodetic){ v[0], v[1], v[2] };
    return 0;
}

static void atc_usage(FILE *f)
{
    fprintf(f, "usage: rwycap atc COMMAND [OPTION]...\n"
               "The automated vectoring planner (inverse optimal planning) and the\n"
               "paper's second case study.\n\nCommands:\n");
    for (size_t i = 0; i < N_ATC; i++)
        fprintf(f, "  %-8s %s\n", atc_commands[i].name, atc_commands[i].summary);
}

int cmd_atc(int argc, char **argv)
{
    if (argc < 2) {
        atc_usage(stderr);
        return RWY_EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        atc_usage(stdout);
        return RWY_EXIT_OK;
    }
    for (size_t i = 0; i < N_ATC; i++)
        if (strcmp(argv[1], atc_commands[i].name) == 0) {
            /* the subcommand sees itself as "atc NAME" in messages */
            static char name[32];
            snprintf(name, sizeof name, "atc %s", atc_commands[i].name);
            argv[1] = name;
            return atc_commands[i].run(argc - 1, argv + 1);
        }
    rwy_error("atc", "'%s' is not a command; see 'rwycap atc --help'", argv[1]);
    return RWY_EXIT_USAGE;
}
