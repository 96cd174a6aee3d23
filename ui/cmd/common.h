/* common.h: option values that several commands read alike and that
 * plain data cannot describe (RWY_OPT_CUSTOM parsers and their default
 * formatters), and the atc commands' shared pieces (atc.c). */
#ifndef RWY_CMD_COMMON_H
#define RWY_CMD_COMMON_H

#include <stddef.h>

/* A grid "LO,HI,STEP" with 0 < LO <= HI and STEP > 0, into double[3]. */
int rwy_opt_parse_grid(void *field, const char *arg, char *err, size_t errlen);
void rwy_opt_format_grid(const void *field, char *buf, size_t n);

#endif
