/* resume.h: files of rows written in place, so that an interrupted run
 * leaves a valid file that a run with --resume completes to exactly the
 * file an uninterrupted one writes; the signals that interrupt one; and
 * the clock their progress reads.
 *
 * Returns are RWY_EXIT_* statuses, after the error is reported in one
 * line naming the command and the file.
 */
#ifndef RWY_CLI_RESUME_H
#define RWY_CLI_RESUME_H

#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "../../src/sweep_csv.h"

/* Seconds on the monotonic clock, for progress and its rates. */
double rwy_now_s(void);

/* The signal that asked a run to stop (SIGINT or SIGTERM), 0 until then:
 * the runs finish the units under way, write them and stop. */
extern volatile sig_atomic_t rwy_stop_signal;
void rwy_stop_install(void);

/* Opens path for rows: truncated, or with resume as it is (created when
 * missing; a device or FIFO is refused: it cannot be read back).  The
 * caller closes *f. */
int rwy_rows_open(const char *cmd, const char *path, bool resume, FILE **f);

/* With f opened for resume: checks it against the header `want` and the
 * rows verify accepts (rwy_resume_scan), drops a torn last line, and
 * leaves f at its end with *rows complete rows (0 and an empty file for a
 * new one: the caller writes the header).  The file is untouched when it
 * is refused (RWY_EXIT_USAGE). */
int rwy_rows_resume(const char *cmd, const char *path, FILE *f, const char *want,
                    uint64_t total, rwy_row_verify verify, void *ctx, uint64_t *rows);

#endif
