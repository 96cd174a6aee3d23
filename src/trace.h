/* trace.h: the per-aircraft trace of one replication (`rwycap run
 * --trace`), written from an engine and read back (the schematic draws
 * it).  Columns: id,stream,entry,turn,merge,hold,immediate,attempts,status;
 * times in seconds, empty where undefined; status is landed or
 * after-horizon (straight-in), merged, turning-at-horizon or unmerged
 * (downwind).  With a fleet or runway occupancy, two columns more: class
 * (the wake table's, small, large, b757, heavy in the paper's) and rot [s];
 * before the header, a "# wake: TABLE" line for a table not the paper's,
 * and a "# pairs: KEY=VALUE ..." line of the separation keys set (vref,
 * mrs, vapp, approach-path, headwind, separation), so that a figure drawn
 * from the trace takes the run's pair rule.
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
    /* what the statuses say of the run's horizon T: at or after every
     * landing and merge (lo, 0 without any), before every slot or merge
     * after it (hi, INFINITY without any) */
    double horizon_lo, horizon_hi;
    /* the classes: a "# wake: TABLE" line's, else the paper's */
    rwy_wake wake;
    bool own_wake;     /* the trace gave its table */
    bool classes;      /* it has the class column (a run with a fleet or
                          occupancy) */
    /* the pair rule's keys from its "# pairs:" line over the defaults
     * (fleets and occupancy aside: the rows give each aircraft's) */
    rwy_params pairs;
} rwy_trace;

/* 0, or RWY_EINPUT (missing, unreadable or malformed: a status that is
 * not its stream's, or that its times contradict) or RWY_ENOMEM with
 * "PATH:LINE: what" in err. */
int rwy_trace_read(const char *path, rwy_trace *t, char *err, size_t errlen);
void rwy_trace_free(rwy_trace *t);

/* The most windows rwy_trace_windows() makes. */
#define RWY_TRACE_MAX_WINDOWS 100000

/* The metrics of successive windows (k w, (k + 1) w] of (0, horizon], the
 * last cut at the horizon, each as rwy_engine_metrics() takes an interval:
 * their counts add up to the whole run's.  *out is malloc'd.  0, or
 * RWY_EINVAL (w or horizon not above 0, more than RWY_TRACE_MAX_WINDOWS)
 * or RWY_ENOMEM. */
int rwy_trace_windows(const rwy_aircraft *v, size_t n, double horizon, double w,
                      rwy_metrics **out, size_t *n_out);

#endif
