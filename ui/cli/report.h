/* report.h: the reports of `rwycap run` (text, JSON, CSV).  Writers return
 * 0, or -1 when the stream has an error. */
#ifndef RWY_REPORT_H
#define RWY_REPORT_H

#include <stdio.h>

#include "../../src/engine.h"
#include "../../src/replicate.h"
#include "setup.h"

typedef enum rwy_format { RWY_FMT_TEXT, RWY_FMT_JSON, RWY_FMT_CSV } rwy_format;

int rwy_report_write(FILE *f, rwy_format fmt, const rwy_setup *s,
                     const rwy_batch *b);

#endif
