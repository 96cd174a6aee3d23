/* trace.h: the per-aircraft trace of one replication (`rwycap run
 * --trace`), written from an engine and read back (the schematic draws
 * it).  Columns: id,stream,entry,turn,merge,hold,immediate,attempts,status;
 * times in seconds, empty where undefined; status is landed or
 * after-horizon (straight-in), merged, turning-at-horizon or unmerged
 * (downwind).
 *
 * Ownership: rwy_trace owns its array; rwy_trace_free() releases it.
 */
#ifndef RWY_TRACE_H
#define RWY_TRACE_H

#include <stdio.h>

#include "engine.h"

#define RWY_TRACE_COLUMNS "id,stream,entry,turn,merge,hold,immediate,attempts,status"

/* One row per aircraft known to e, in entry order; 0, or RWY_EIO on a
 * stream error. */
int rwy_trace_write(FILE *f, const rwy_engine *e);

typedef struct rwy_trace {
    rwy_aircraft *v;   /* ids are the trace's own, per stream from 1 */
    size_t n;
} rwy_trace;

/* 0, or RWY_EINPUT (missing, unreadable or malformed) or RWY_ENOMEM with
 * "PATH:LINE: what" in err. */
int rwy_trace_read(const char *path, rwy_trace *t, char *err, size_t errlen);
void rwy_trace_free(rwy_trace *t);

#endif
