/* cli.c: exit statuses and messages. */
#include "cli.h"

#include <stdarg.h>
#include <stdio.h>

#include "../../src/error.h"

static bool errors_silenced;

void rwy_error_silence(bool quiet)
{
    errors_silenced = quiet;
}

void rwy_error(const char *cmd, const char *fmt, ...)
{
    if (errors_silenced)
        return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "rwycap %s: ", cmd);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

int rwy_exit_of(int code)
{
    if (code == 0)
        return RWY_EXIT_OK;
    return rwy_error_is_input(code) ? RWY_EXIT_USAGE : RWY_EXIT_FAIL;
}
