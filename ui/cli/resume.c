/* resume.c: files of rows continued in place; stop signals. */
#include "resume.h"

#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include "../../src/error.h"
#include "cli.h"

volatile sig_atomic_t rwy_stop_signal;

double rwy_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static volatile sig_atomic_t stop_tty;

static void on_stop(int sig)
{
    if (rwy_stop_signal) {
        /* a second one stops at once, as SIGKILL would: the rows in place
         * stay a valid file for --resume */
        signal(sig, SIG_DFL);
        raise(sig);
        return;
    }
    rwy_stop_signal = sig;
    if (stop_tty) {
        /* the work under way may take a while: say why nothing happens */
        static const char msg[] = "\nrwycap: stopping once the work under way is done "
                                  "(again: at once; --resume continues)\n";
        ssize_t w = write(STDERR_FILENO, msg, sizeof msg - 1);
        (void)w;
    }
}

void rwy_stop_install(void)
{
    stop_tty = isatty(STDERR_FILENO);
    struct sigaction sa = { .sa_handler = on_stop, .sa_flags = SA_RESTART };
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int rwy_rows_open(const char *cmd, const char *path, bool resume, FILE **f)
{
    struct stat st;
    bool exists = stat(path, &st) == 0;
    /* worded as the other outputs' (outfile.c) */
    if ((exists && S_ISDIR(st.st_mode)) || !*path || path[strlen(path) - 1] == '/') {
        rwy_error(cmd, "-o %s: is a directory", path);
        return RWY_EXIT_USAGE;
    }
    if (resume && exists && !S_ISREG(st.st_mode)) {
        rwy_error(cmd, "--resume %s: not a regular file; a sweep continues only in a file",
                  path);
        return RWY_EXIT_USAGE;
    }
    /* a+ creates a missing file for --resume without truncating */
    *f = fopen(path, resume ? "a+" : "w");
    if (*f && resume)
        *f = freopen(path, "r+", *f);
    if (!*f) {
        rwy_error(cmd, "-o %s: %s", path, strerror(errno));
        return RWY_EXIT_USAGE;
    }
    return RWY_EXIT_OK;
}

int rwy_rows_resume(const char *cmd, const char *path, FILE *f, const char *want,
                    uint64_t total, rwy_row_verify verify, void *ctx, uint64_t *rows)
{
    char err[RWY_ERRLEN];
    long long keep;
    if (rwy_resume_scan(f, path, want, total, verify, ctx, rows, &keep, err, sizeof err) != 0) {
        rwy_error(cmd, "--resume %s", err);
        return RWY_EXIT_USAGE;
    }
    if (fflush(f) != 0 || ftruncate(fileno(f), (off_t)keep) != 0 ||
        fseeko(f, (off_t)keep, SEEK_SET) != 0) {
        rwy_error(cmd, "--resume %s: %s", path, strerror(errno));
        return RWY_EXIT_FAIL;
    }
    return RWY_EXIT_OK;
}
