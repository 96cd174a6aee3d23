/* sweep_csv.h: the sweep CSV format, written by `rwycap sweep` and read by
 * `rwycap analyze` and the renderer.
 *
 * A file is comment lines ("# ..."; the sweep writes its settings there,
 * among them "# params: ... tsep=64 ... ideal=false"), one header line of
 * column names, then one row per sample x replication x mode x P_A.
 * Undefined metrics are empty fields.  Readers find columns by name, so
 * extra columns are allowed.
 *
 * Ownership: a rwy_samples owns its array; rwy_samples_free() releases it.
 */
#ifndef RWY_SWEEP_CSV_H
#define RWY_SWEEP_CSV_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "sweep.h"

#define RWY_SWEEP_COLUMNS                                                    \
    "sample,rep,lambda_si,lambda_dw,beta_si,beta_dw,mode,pa,throughput,"     \
    "immediate_fraction,mean_hold_s,n_straight_in,n_downwind,n_merged,"      \
    "n_unmerged,n_immediate"

/* A steady-state sweep's (a warmup or --drain; doc/model.md, "Steady
 * state") columns after those: of the downwind aircraft entering in
 * (warmup, T] that merged, their count, mean holding, p50, p90, p95 and
 * maximum, the growth (the second half's mean less the first's), and of
 * those entering in the first half the number still holding at T. */
#define RWY_SWEEP_STEADY_COLUMNS                                             \
    "ss_n,ss_hold_s,hold_p50_s,hold_p90_s,hold_p95_s,hold_max_s,hold_growth_s,ss_stuck"
/* Whether a sweep of these parameters writes them. */
bool rwy_sweep_steady(const rwy_params *p);

/* The rows of `rwycap atc sweep` (the planner's case study): the axes
 * are aircraft counts, not rates, and holding is a distance.  beta_si
 * and beta_dw are the counts over the window, per hour; mean_delivery_s
 * is the mean wait of an advisory, n_close the landings less than the
 * separation after the one before, min_interval_s the least interval, n_los
 * the pairs that came within 3 NM and 1,000 ft in the air.  A reader that finds count_si takes
 * the file as counts (rwy_samples.counts). */
/* The most aircraft of one stream an atc sweep holds. */
#define ATC_MAX_COUNT 1000

#define ATC_SWEEP_COLUMNS                                                    \
    "sample,rep,count_si,count_dw,beta_si,beta_dw,mode,pa,throughput,"       \
    "immediate_fraction,mean_hold_km,n_straight_in,n_downwind,n_merged,"     \
    "n_unmerged,n_immediate,mean_delivery_s,n_close,min_interval_s,n_los"
#define ATC_SWEEP_NCOLUMNS 20

/* Writes one row (with its newline). */
void rwy_sweep_row_write(FILE *f, const rwy_sweep *sw, const rwy_sweep_row *r);

/* Whether a written line is row `index` of sw: its sample, replication,
 * rates, mode and P_A exactly as written, its metrics numbers in range
 * and its counts consistent.  0, or RWY_EINPUT with what is wrong in why. */
int rwy_sweep_row_verify(const rwy_sweep *sw, uint64_t index, const char *line, char *why,
                         size_t n);

/* Reads the file of an interrupted sweep (or atc sweep) from its start,
 * to continue it: its header must be want (the settings text the sweep
 * writes; a line "# command:" there stands for one command line of any
 * words, and the file may hold no other), every row the next row of the sweep
 * (verify: 0, or RWY_EINPUT with why; rwy_sweep_row_verify for a sweep),
 * at most total rows, and only a last line without its newline, a torn
 * write, is left out (in the header, only one that begins the expected
 * line).  Leaves the file as it is.  0 with *rows complete rows and *keep
 * the bytes to keep, or RWY_EINPUT with "PATH:LINE: what" in err (not a
 * sweep of these settings, a corrupt row). */
typedef int (*rwy_row_verify)(void *ctx, uint64_t index, const char *line, char *why,
                              size_t n);
int rwy_resume_scan(FILE *f, const char *path, const char *want, uint64_t total,
                    rwy_row_verify verify, void *ctx, uint64_t *rows, long long *keep,
                    char *err, size_t errlen);

/* ---- reading ------------------------------------------------------------- */

typedef struct rwy_sample {
    double beta_si, beta_dw;   /* [1/h]; in a counts file, N_SI and N_DW */
    rwy_mode mode;
    double pa;
    double throughput;         /* [1/h] */
    double immediate;          /* NAN when undefined */
    double hold;               /* [s], in a counts file [km]; NAN when undefined */
    /* a steady-state file's (rwy_samples.steady): the mean holding of the
     * downwind aircraft entering after the warmup, its p95 and growth
     * [s]; NAN when undefined or not a steady-state file */
    double ss_hold, ss_p95, ss_growth;
    bool undrained;            /* drained yet some still holding at the end
                                  (ss_n < n_downwind), or one entering in the
                                  first half still holding at T (ss_stuck):
                                  no steady state */
} rwy_sample;

typedef struct rwy_samples {
    rwy_sample *v;
    size_t n, cap;
    double tsep;               /* from "# params:", else 64 */
    double top;                /* the largest rate a stream may have: 3600 /
                                  its least mean separation (3600 / T_sep
                                  in the paper's model) */
    bool ideal;                /* "# params: ... ideal=true" in every file */
    bool counts;               /* atc sweep files (ATC_SWEEP_COLUMNS); all
                                  files of one set must agree */
    /* "# params:"'s fleets, occupancy, wake table, speeds, wind (defaults
     * where it says none), and whether any of them is set (rwy_params_extended):
     * the closed forms then take the pairs (theory.h); all files of a set
     * must agree */
    rwy_params params;
    bool pairs;
    bool steady;               /* every file has the steady-state columns;
                                  then each sample's hold is its ss_hold */
    double warmup;             /* from "# params: ... warmup=" (0 without) */
    bool drain;                /* "# params: ... drain=true" */
    int files;
} rwy_samples;

/* Appends the rows of one file.  0, or RWY_EINPUT (the file is missing,
 * malformed or does not fit the others) or RWY_ENOMEM, with "PATH:LINE:
 * what" in err; nothing of that file is kept then. */
int rwy_samples_read(rwy_samples *s, const char *path, char *err, size_t errlen);
void rwy_samples_free(rwy_samples *s);

#endif
