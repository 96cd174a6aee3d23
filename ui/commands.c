/* commands.c: the one table of rwycap's commands, in the order the list
 * of commands shows them; a group ("atc") comes before its members. */
#include "commands.h"

const rwy_cmd *const rwy_commands[] = {
    &rwy_cmd_run_entry,
    &rwy_cmd_sweep_entry,
    &rwy_cmd_theory_entry,
    &rwy_cmd_capacity_entry,
    &rwy_cmd_analyze_entry,
    &rwy_cmd_render_entry,
    &rwy_cmd_tui_entry,
    &rwy_cmd_atc_entry,
    &rwy_cmd_atc_demo_entry,
    &rwy_cmd_atc_train_entry,
    &rwy_cmd_atc_eval_entry,
    &rwy_cmd_atc_sweep_entry,
};
const size_t rwy_n_commands = sizeof rwy_commands / sizeof rwy_commands[0];
