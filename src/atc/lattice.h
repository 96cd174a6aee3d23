/* lattice.h: the planner's state lattice and motion primitives
 * (doc/autoatc.md).
 *
 * A search state is an integer cell (ix, iy, iz, ipsi) at 0.125 km,
 * 0.125 km, 0.05 km and 2 pi / 128 rad (about 0.05 rad), plus time; a
 * state stands for its cell's centre.  128 bins, not the 126 that
 * 0.05 rad would give, so that the four axis headings are bins: with
 * 126, due south falls between two bins whose straight primitives round
 * to a 0.125 km sideways step each, and the turns (2 and 15 bins) cannot
 * alternate them, so a straight final along an axis could not be flown.  Aircraft fly at 0.1 km/s; a
 * primitive lasts 30 s, integrated in 0.5 s Euler steps from the centre
 * of its start cell, at one of 3 climb rates {0, -6, +6} m/s and one of
 * 5 turn rates {0, -0.025, +0.025, -0.0025, +0.0025} rad/s (the fast turn
 * is a 4 km radius): 15 successors a state.  The table holds, per start
 * heading bin and primitive, the cell offsets and end heading bin, so an
 * expansion is a look-up; since a primitive starts from a cell centre,
 * its end rounds to the same offsets wherever it starts.
 *
 * The lattice is a value type: atc_lattice_init() fills one, nothing to
 * free.  Functions here do not fail.
 */
#ifndef ATC_LATTICE_H
#define ATC_LATTICE_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "track.h"

#define ATC_CELL_XY 0.125          /* km */
#define ATC_CELL_Z 0.05            /* km */
#define ATC_PSI_BINS 128
#define ATC_PSI_BIN (2 * M_PI / ATC_PSI_BINS)
#define ATC_SPEED 0.1              /* km/s */
#define ATC_PRIM_S 30.0            /* s */
#define ATC_EULER_S 0.5            /* s */
#define ATC_TURN_MAX 0.025         /* rad/s */
#define ATC_TURN_RADIUS (ATC_SPEED / ATC_TURN_MAX)
#define ATC_NTURN 5
#define ATC_NCLIMB 3
#define ATC_NPRIM (ATC_NTURN * ATC_NCLIMB)
#define ATC_COST_SAMPLES 6         /* J sampled every 5 s of a primitive */

typedef struct atc_cell {
    int32_t ix, iy, iz, ipsi;  /* ipsi in [0, ATC_PSI_BINS) */
} atc_cell;

typedef struct atc_prim {
    int16_t dx, dy, dz, dpsi;  /* cell and heading-bin offsets */
    double length;             /* km flown (3-D) */
} atc_prim;

/* A point along a primitive relative to its start cell's centre. */
typedef struct atc_offset {
    double dx, dy, dz, dpsi;   /* km, rad */
} atc_offset;

typedef struct atc_lattice {
    atc_prim prim[ATC_PSI_BINS][ATC_NPRIM];
    /* where the cost is sampled: 5, 10, ... 30 s along, the last one the
     * successor's centre */
    atc_offset sample[ATC_PSI_BINS][ATC_NPRIM][ATC_COST_SAMPLES];
    double turn[ATC_NPRIM], climb[ATC_NPRIM];  /* rad/s, km/s of each */
    /* bounds over the table, for the planner's consistent heuristic: the
     * shortest primitive, and the most any part f of a primitive moves a
     * cell centre, divided by f (horizontally, in height, in heading) */
    double min_length;         /* km */
    double rate_xy, rate_z, rate_psi;  /* km, km, rad a primitive */
} atc_lattice;

void atc_lattice_init(atc_lattice *L);

/* The cell holding a point, and a cell's centre (t and the heading are
 * copied/derived; psi of the centre is the bin's centre). */
atc_cell atc_cell_of(double x, double y, double z, double psi);
/* A cell packed into the low 49 bits of *key (x, y 16 bits each, z 10,
 * the heading 7): the planner's range; false outside it. */
bool atc_cell_key(atc_cell c, uint64_t *key);
void atc_cell_centre(atc_cell c, double *x, double *y, double *z, double *psi);

/* The successor of c by primitive k. */
atc_cell atc_lattice_next(const atc_lattice *L, atc_cell c, int k);

/* Points of primitive k flown from c's centre at time t0, every dt
 * seconds (rounded to whole 0.5 s Euler steps) after t0 and at t0 +
 * until (0 < until <= 30 s); the whole primitive ends exactly at the
 * successor's centre: the rounding to the end cell is spread linearly
 * along it, so consecutive primitives join.  Writes at most ATC_FLY_MAX
 * points to out; returns how many. */
#define ATC_FLY_MAX 60
size_t atc_lattice_fly(const atc_lattice *L, atc_cell c, int k, double t0, double dt,
                       double until, atc_point *out);

/* Heading difference a - b wrapped to (-pi, pi]. */
double atc_angle_diff(double a, double b);

#endif
