/* error.h: the one error convention of the model and render libraries.
 *
 * A function that can fail returns int: 0 (RWY_OK) on success or one of
 * the negative RWY_E* codes below; rwy_strerror() names a code.  When it
 * takes `char *err, size_t errlen`, a failure also leaves one line there
 * (what failed, why, and what is allowed; no newline); err may be NULL
 * when errlen is 0.  A function returning a pointer returns NULL on
 * failure, with the same line in err.  Predicates return bool, never a
 * code; a function returning an index returns -1 for "none", which is
 * not an error.
 *
 * The program exits 2 for the user's mistakes (rwy_error_is_input()) and
 * 1 for every other failure.
 */
#ifndef RWY_ERROR_H
#define RWY_ERROR_H

#include <stdbool.h>
#include <stddef.h>

enum {
    RWY_OK = 0,
    RWY_ENOMEM = -1,  /* out of memory */
    RWY_EINVAL = -2,  /* bad parameters, options or call: the user's or
                         the caller's mistake */
    RWY_ESCRIPT = -3, /* a script ran out of pilot delays */
    RWY_EGSL = -4,    /* a GSL routine failed */
    RWY_EINPUT = -5,  /* a file is missing, unreadable or malformed */
    RWY_EIO = -6,     /* a write failed */
    RWY_ESTOP = -7,   /* stopped on request (cancellation) */
    RWY_EFAIL = -8    /* a computation could not complete (no path found,
                         no data to draw) */
};

/* Room for any one error line: a file name the system takes (PATH_MAX,
 * 4096 bytes) and what is wrong with it. */
#define RWY_ERRLEN 5120

/* A short text for code ("out of memory"); "unknown error" for others. */
const char *rwy_strerror(int code);

/* Whether code is the user's mistake: RWY_EINVAL or RWY_EINPUT. */
bool rwy_error_is_input(int code);

/* Writes the formatted line to err (when errlen > 0) and returns code, so
 * that a failure is one statement: return rwy_fail(err, n, RWY_EINPUT, ...). */
int rwy_fail(char *err, size_t errlen, int code, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
