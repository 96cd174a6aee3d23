/* error.c: names of the error codes. */
#include "error.h"

#include <stdarg.h>
#include <stdio.h>

const char *rwy_strerror(int code)
{
    switch (code) {
    case RWY_OK: return "success";
    case RWY_ENOMEM: return "out of memory";
    case RWY_EINVAL: return "invalid parameters or call";
    case RWY_ESCRIPT: return "the script has no pilot delay left";
    case RWY_EGSL: return "a GSL routine failed";
    case RWY_EINPUT: return "bad input file";
    case RWY_EIO: return "write error";
    case RWY_ESTOP: return "stopped";
    case RWY_EFAIL: return "could not complete";
    default: return "unknown error";
    }
}

bool rwy_error_is_input(int code)
{
    return code == RWY_EINVAL || code == RWY_EINPUT;
}

int rwy_fail(char *err, size_t errlen, int code, const char *fmt, ...)
{
    if (err && errlen > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, errlen, fmt, ap);
        va_end(ap);
    }
    return code;
}
