/* cli.h: what every command of rwycap shares: its exit statuses and the
 * one-line error messages it prints.
 *
 * The libraries (src/, render/) return negative RWY_E* codes with a
 * message (src/error.h); a command turns them into these statuses:
 * bad input (RWY_EINVAL, RWY_EINPUT) is RWY_EXIT_USAGE, anything else
 * that fails RWY_EXIT_FAIL.
 */
#ifndef RWY_CLI_H
#define RWY_CLI_H

#include <stdbool.h>

enum {
    RWY_EXIT_OK = 0,
    RWY_EXIT_FAIL = 1,   /* failed while running */
    RWY_EXIT_USAGE = 2,  /* bad input: an option, a file, a combination */
    /* not a process status: the parser found --help, which the caller
     * prints before exiting 0 */
    RWY_EXIT_HELP = 3
};

/* The exit status for a library code (0 for RWY_OK). */
int rwy_exit_of(int code);

/* Prints "rwycap CMD: MESSAGE" to stderr as one line of valid UTF-8 (a
 * control character or invalid byte as \xHH), unless silenced. */
void rwy_error(const char *cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* The same for a whole line ("rwycap: ..."). */
void rwy_message(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Silences rwy_error() (the other ranks of an MPI run). */
void rwy_error_silence(bool quiet);

#endif
