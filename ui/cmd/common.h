/* common.h: options several commands share, as groups (the atc
 * commands' are in atc.h). */
#ifndef RWY_CMD_COMMON_H
#define RWY_CMD_COMMON_H

#include <stddef.h>

#include "../../src/params.h"
#include "../cli/opt.h"

/* A grid in (beta_SI, beta_DW), per hour, as LO, HI, STEP each:
 * --grid-si and --grid-dw (rwy_beta_grid_group), each "LO,HI,STEP" with
 * 0 < LO <= HI and STEP > 0. */
typedef struct rwy_beta_grid {
    double si[3], dw[3];
} rwy_beta_grid;

extern const rwy_opt_group rwy_beta_grid_group;

/* An axis left at its default stops below its stream's ceiling, 3600 /
 * E[its pair separation] (pairs.h; a fleet's can be far below 3600 /
 * T_sep); one given is the user's to keep in range. */
void rwy_beta_grid_fit(rwy_beta_grid *g, const rwy_parsed *parsed, const rwy_params *p);

/* Values of one axis of such a grid at most (a sweep or theory file of
 * a few hundred MB at the most). */
#define RWY_GRID_MAX_VALUES 1000

/* A list of modes, voice and datalink, one or both (--modes). */
typedef struct rwy_mode_list {
    size_t n;
    rwy_mode v[2];
} rwy_mode_list;
/* "voice,datalink" into a rwy_mode_list (RWY_OPT_CUSTOM). */
int rwy_modes_parse(void *field, const char *a, char *err, size_t n);
void rwy_modes_format(const void *field, char *buf, size_t n);

#endif
