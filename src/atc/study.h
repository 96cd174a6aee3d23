/* study.h: the paper's second case study (`rwycap atc sweep`): the planner
 * over aircraft counts, replications and P_A, written as a sweep CSV.
 *
 * A study crosses count pairs (N_SI from si[], N_DW from dw[]; N_SI the
 * slower index) with `reps` replications.  Unit u is pair u / reps,
 * replication u % reps: one augmented scenario (augment.h) per P_A, in the
 * order given, all on the entries and link uniforms of replication
 * pair * reps + rep (common random numbers: P_A changes nothing else).
 * A unit's rows (ATC_SWEEP_COLUMNS of sweep_csv.h) are one per P_A, row
 * u n_pa + k for P_A k; its flights' rows (ATC_STUDY_FLIGHT_COLUMNS) one
 * per flight of each of them.  atc_study_run() computes the rows, one at a
 * time, on the parallel map (parallel.h), each worker through its own
 * caches, and hands them out in row order, so a file written from it is
 * the same for any number of threads.
 *
 * Ownership: the options' arrays, the lattice, the model and the
 * references belong to the caller and must outlive the study.  An
 * atc_study_unit owns its texts and tracks; atc_study_unit_free() releases
 * them.  Return values are codes of ../error.h, given with each function.
 */
#ifndef ATC_STUDY_H
#define ATC_STUDY_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "augment.h"
#include "runway.h"

#define ATC_STUDY_FLIGHT_COLUMNS                                                       \
    "sample,rep,pa,id,stream,entry,delivered,landed,landing,length_km,holding_km,"      \
    "advisories,expansions"

typedef struct atc_study_opts {
    const size_t *si, *dw;      /* aircraft counts of each stream */
    size_t n_si, n_dw;
    const double *pa;           /* link availabilities, in row order */
    size_t n_pa;
    uint64_t reps, seed;
    atc_aug_opts aug;           /* all but n_si, n_dw and pa (set per row) */
    bool voice;                 /* the rows' mode: voice, else datalink */
    bool flights;               /* also the flights' rows */
    bool flown;                 /* also keep the flown tracks (of each unit's
                                   last row: meant for a study of one row) */
} atc_study_opts;

typedef struct atc_study {
    atc_study_opts o;
    const atc_lattice *L;
    const atc_model *m;
    const atc_track *ref_si, *ref_dw;   /* NULL when no count of that
                                           stream is above 0 */
} atc_study;

typedef struct atc_study_unit {
    char *rows;                 /* CSV text, a line per P_A */
    char *flights;              /* CSV text, a line per flight; NULL
                                   unless o.flights */
    atc_tracks flown;           /* empty unless o.flown */
    size_t n_flights, unmerged; /* over its rows; unmerged: no path found */
} atc_study_unit;

/* Units of a study: n_si x n_dw x reps. */
uint64_t atc_study_units(const atc_study_opts *o);

/* The file's head: "# rwycap atc sweep: ..." naming the model file and
 * where the references come from (source), "# model: DIGEST"
 * (atc_model_digest), "# params: ...", "# units:
 * si=... dw=... pa=..." (every count and P_A), and the column line.  Errors show in ferror(f). */
void atc_study_write_head(FILE *f, const atc_study *s, const char *model,
                          const char *source);

/* Computes unit u.  0, or with a reason in err RWY_ENOMEM or a code of
 * atc_aug_run() (out is then empty). */
int atc_study_unit_run(const atc_study *s, uint64_t u, atc_study_unit *out, char *err,
                       size_t errlen);
void atc_study_unit_free(atc_study_unit *r);

/* Receives the rows in order on the calling thread, each as a unit of
 * one row (its text, its flights' and, with o.flown, its tracks); it may
 * take what r owns (set it to NULL or empty), the rest is freed after it
 * returns.  A non-zero return stops the study. */
typedef int (*atc_study_emit)(void *ctx, uint64_t row, atc_study_unit *r);

/* Runs the rows from `first` on (of atc_study_units() x n_pa), on up to
 * `threads` threads (0 or 1: the calling thread), stopping early when
 * *stop is set (stop may be NULL).
 * Returns as rwy_par_map(): 0, RWY_ESTOP, emit's non-zero return, or the
 * first failing unit's code with its message in err. */
int atc_study_run(const atc_study *s, uint64_t first, unsigned threads,
                  volatile sig_atomic_t *stop, atc_study_emit emit, void *ctx, char *err,
                  size_t errlen);

/* Whether line is row `index` of the study's CSV as far as a row names
 * itself (its first eight fields) and has all its fields: 0, or
 * RWY_EINPUT (RWY_ENOMEM) with why.  ctx: the atc_study.  For --resume
 * (rwy_resume_scan). */
int atc_study_row_verify(void *ctx, uint64_t index, const char *line, char *why, size_t n);

/* The flown tracks of a one-row study in the plain track form under a
 * comment line (a flight without a plan has no points, so no rows).  0,
 * or RWY_EIO. */
int atc_study_write_flown(FILE *f, const atc_study *s, const atc_tracks *flown,
                          const atc_runway *runway);

#endif
