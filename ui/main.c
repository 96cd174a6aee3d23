/* main.c: rwycap's entry point: the table of commands does the rest. */
#include <unistd.h>

#include "../src/rng.h"
#include "commands.h"

int main(int argc, char **argv)
{
    rwy_lib_init();
    /* on a terminal, no command is the live view */
    if (argc < 2 && isatty(STDIN_FILENO) && isatty(STDOUT_FILENO)) {
        char *av[] = { (char *)"tui", NULL };
        return rwy_cmd_run(&rwy_cmd_tui_entry, 1, av);
    }
    return rwy_cmd_main(rwy_commands, rwy_n_commands, argc, argv);
}
