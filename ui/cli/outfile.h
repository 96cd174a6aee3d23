/* outfile.h: output files that appear whole or not at all.
 *
 * rwy_outfile_open() creates a temporary file beside the target (or takes
 * standard output for "-" or NULL); rwy_outfile_commit() flushes, closes and
 * renames it into place; rwy_outfile_abort() removes it.  Temporary files
 * are also removed if SIGINT, SIGTERM, SIGHUP or SIGPIPE ends the program.  A
 * target that exists and is not a regular file (/dev/null, a FIFO) is
 * written in place: renaming over it would replace the device.
 */
#ifndef RWY_OUTFILE_H
#define RWY_OUTFILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef struct rwy_outfile {
    FILE *f;          /* write here */
    char *path;       /* target; NULL for standard output */
    char *tmp;        /* temporary name; NULL when written in place */
    int slot;         /* in the signal cleanup table, or -1 */
} rwy_outfile;

/* 0, or -1 with "PATH: reason" in err. */
int rwy_outfile_open(rwy_outfile *o, const char *path, char *err, size_t errlen);
/* Flushes, syncs and closes the temporary (standard output: flushes);
 * 0, or -1 with "PATH: reason" in err.  The file is not in place yet. */
int rwy_outfile_finish(rwy_outfile *o, char *err, size_t errlen);
/* Renames a finished temporary into place; 0, or -1 with err. */
int rwy_outfile_place(rwy_outfile *o, char *err, size_t errlen);
/* finish, then place; 0, or -1 with "PATH: reason" in err (the
 * temporary is removed). */
int rwy_outfile_commit(rwy_outfile *o, char *err, size_t errlen);
/* Removes the temporary; for an outfile never opened or already
 * committed, nothing. */
void rwy_outfile_abort(rwy_outfile *o);

/* ---- a command's outputs ------------------------------------------------
 * Opened before the work (a bad path is refused before any time is
 * spent), committed together after it: every file is finished first and
 * only then renamed, so a failure leaves none of them.  The functions
 * print their errors, naming the option ("-o PATH: reason"), and return
 * RWY_EXIT_* statuses. */

#define RWY_MAX_OUTPUTS 6

typedef struct rwy_outputs {
    const char *cmd;
    size_t n;
    rwy_outfile f[RWY_MAX_OUTPUTS];
    const char *opt[RWY_MAX_OUTPUTS];
} rwy_outputs;

void rwy_outputs_init(rwy_outputs *o, const char *cmd);
/* Opens path (NULL or "-": standard output) for option opt; *f gets the
 * stream.  RWY_EXIT_OK, or RWY_EXIT_USAGE. */
int rwy_outputs_open(rwy_outputs *o, const char *opt, const char *path, FILE **f);
/* Several at once: each entry's path (NULL: the output is not asked for,
 * unless stdio_default says it is standard output).  RWY_EXIT_OK, or the
 * first failure's status with every one opened before it aborted. */
typedef struct rwy_output_req {
    const char *opt;
    const char *path;
    FILE **f;                /* NULL when not opened */
    bool stdio_default;
} rwy_output_req;
int rwy_outputs_open_all(rwy_outputs *o, const rwy_output_req *req, size_t n);
/* RWY_EXIT_OK, or RWY_EXIT_FAIL with every file removed. */
int rwy_outputs_commit(rwy_outputs *o);
void rwy_outputs_abort(rwy_outputs *o);
/* The end of a command's work: commits when rc is 0; otherwise prints
 * err (or what rc names), removes every file and returns RWY_EXIT_FAIL. */
int rwy_outputs_end(rwy_outputs *o, int rc, const char *err);

/* One file written whole: opens it, fill() writes it (0, or an RWY_E*
 * code with err), commits it.  RWY_EXIT_* as above. */
int rwy_output_write(const char *cmd, const char *opt, const char *path,
                     int (*fill)(FILE *f, void *ctx, char *err, size_t errlen),
                     void *ctx);

#endif
