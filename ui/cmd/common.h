/* common.h: options several commands share, as groups (the atc
 * commands' are in atc.h). */
#ifndef RWY_CMD_COMMON_H
#define RWY_CMD_COMMON_H

#include <stddef.h>

#include "../cli/opt.h"

/* A grid in (beta_SI, beta_DW), per hour, as LO, HI, STEP each:
 * --grid-si and --grid-dw (rwy_beta_grid_group), each "LO,HI,STEP" with
 * 0 < LO <= HI and STEP > 0. */
typedef struct rwy_beta_grid {
    double si[3], dw[3];
} rwy_beta_grid;

extern const rwy_opt_group rwy_beta_grid_group;

/* Values of one axis of such a grid at most (a sweep or theory file of
 * a few hundred MB at the most). */
#define RWY_GRID_MAX_VALUES 1000

#endif
