/* outfile.h: output files that appear whole or not at all.
 *
 * rwy_outfile_open() creates a temporary file beside the target (or takes
 * standard output for "-" or NULL); rwy_outfile_commit() flushes, closes and
 * renames it into place; rwy_outfile_abort() removes it.  Temporary files
 * are also removed if SIGINT, SIGTERM or SIGHUP ends the program.  A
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
/* 0, or -1 with "PATH: reason" in err (the temporary is removed). */
int rwy_outfile_commit(rwy_outfile *o, char *err, size_t errlen);
void rwy_outfile_abort(rwy_outfile *o);

#endif
