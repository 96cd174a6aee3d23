/* commands.h: the subcommands of rwycap, one file each under ui/cmd/,
 * listed in the one table of ui/main.c (see ui/cli/command.h). */
#ifndef RWY_COMMANDS_H
#define RWY_COMMANDS_H

#include "cli/command.h"

extern const rwy_cmd rwy_cmd_run_entry;
extern const rwy_cmd rwy_cmd_sweep_entry;
extern const rwy_cmd rwy_cmd_theory_entry;
extern const rwy_cmd rwy_cmd_capacity_entry;
extern const rwy_cmd rwy_cmd_analyze_entry;
extern const rwy_cmd rwy_cmd_render_entry;
extern const rwy_cmd rwy_cmd_tui_entry;
extern const rwy_cmd rwy_cmd_atc_entry;
extern const rwy_cmd rwy_cmd_atc_demo_entry;
extern const rwy_cmd rwy_cmd_atc_train_entry;
extern const rwy_cmd rwy_cmd_atc_eval_entry;
extern const rwy_cmd rwy_cmd_atc_sweep_entry;

/* All of them (commands.c). */
extern const rwy_cmd *const rwy_commands[];
extern const size_t rwy_n_commands;

#endif
