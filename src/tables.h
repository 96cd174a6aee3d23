/* tables.h: the CSV tables of `rwycap analyze`, written by it and read by
 * the renderer, and the recognition of what kind of CSV a file is.
 *
 * Cells tables (surfaces, curves, validation) and slope tables have one
 * header line of column names after optional "#" comment lines; empty
 * fields are undefined values.  Readers find columns by name.
 *
 * Return values (error.h): 0, or RWY_EINPUT (the file is missing,
 * unreadable or malformed) or RWY_ENOMEM, with "PATH:LINE: what" in err.
 */
#ifndef RWY_TABLES_H
#define RWY_TABLES_H

#include <stdbool.h>
#include <stdio.h>

#include "analyze.h"

#define RWY_CELLS_COLUMNS                                                   \
    "mode,pa,beta_si_lo,beta_si_hi,beta_dw_lo,beta_dw_hi,beta_si_mean,"     \
    "beta_dw_mean,throughput_n,throughput_mean,throughput_sd,"              \
    "throughput_ci95,immediate_n,immediate_mean,immediate_sd,"              \
    "immediate_ci95,hold_n,hold_mean,hold_sd,hold_ci95,theory_throughput"
/* after those in a steady-state table (rwy_cells.steady) */
#define RWY_CELLS_STEADY_COLUMNS                                            \
    "p95_n,p95_mean,p95_sd,p95_ci95,growth_n,growth_mean,growth_sd,growth_ci95,stable"
#define RWY_SLOPES_COLUMNS                                                  \
    "mode,pa,beta_si_lo,beta_si_hi,points,a_s,rate_per_ac_h,rate_se,r2,method"

typedef enum rwy_table_kind {
    RWY_TABLE_SWEEP,   /* rows of `rwycap sweep` */
    RWY_TABLE_CELLS,   /* surfaces, curves or validation of `analyze` */
    RWY_TABLE_SLOPES,  /* slope table of `analyze` */
    RWY_TABLE_THEORY   /* the closed forms of `rwycap theory` */
} rwy_table_kind;

/* What the file holds, from its header line. */
int rwy_table_kind_of(const char *path, rwy_table_kind *kind, char *err,
                      size_t errlen);

void rwy_cells_write(FILE *f, const rwy_cells *c);
void rwy_slopes_write(FILE *f, const rwy_slopes *s);
int rwy_cells_read(const char *path, rwy_cells *c, char *err, size_t errlen);
int rwy_slopes_read(const char *path, rwy_slopes *s, char *err, size_t errlen);

/* The grid of `rwycap theory`: its distinct beta_SI and beta_DW values,
 * ascending, and the closed forms at each node, [j * nsi + i] at (si[i],
 * dw[j]); tsep from its "# rwycap theory: tsep=..." line, else 64, and
 * pairs when that line gives a fleet or occupancy.  The
 * rows must make a full grid, every node once. */
typedef struct rwy_theory_table {
    size_t nsi, ndw;
    double *si, *dw;
    double *thr, *imm;
    double tsep;
    bool pairs;     /* the header names a fleet or occupancy */
} rwy_theory_table;

#define RWY_THEORY_MAX_POINTS 1000000

int rwy_theory_read(const char *path, rwy_theory_table *t, char *err, size_t errlen);
void rwy_theory_free(rwy_theory_table *t);

#endif
