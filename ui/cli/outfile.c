/* outfile.c: write to a temporary name, rename when complete. */
#include "outfile.h"

#include "../../src/error.h"
#include "cli.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Temporary names to remove on a fatal signal.  Written before the signal
 * handler can see them, read only by it. */
#define MAX_TMP 8
static char *volatile tmp_table[MAX_TMP];
static volatile sig_atomic_t handlers_installed;

static void on_fatal_signal(int sig)
{
    for (int i = 0; i < MAX_TMP; i++)
        if (tmp_table[i])
            unlink(tmp_table[i]);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void install_handlers(void)
{
    if (handlers_installed)
        return;
    static const int sigs[] = { SIGINT, SIGTERM, SIGHUP, SIGPIPE };
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction sa = { .sa_handler = on_fatal_signal };
        sigemptyset(&sa.sa_mask);
        struct sigaction old;
        /* Leave a signal alone if the program handles it itself. */
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_DFL)
            sigaction(sigs[i], &sa, NULL);
    }
    handlers_installed = 1;
}

static int table_add(char *tmp)
{
    for (int i = 0; i < MAX_TMP; i++)
        if (!tmp_table[i]) {
            tmp_table[i] = tmp;
            return i;
        }
    return -1;
}

static void table_remove(int slot)
{
    if (slot >= 0)
        tmp_table[slot] = NULL;
}

int rwy_outfile_open(rwy_outfile *o, const char *path, char *err, size_t errlen)
{
    *o = (rwy_outfile){ .slot = -1 };
    if (!path || strcmp(path, "-") == 0) {
        o->f = stdout;
        return 0;
    }
    install_handlers();
    const char *slash = strrchr(path, '/');
    size_t dirlen = slash ? (size_t)(slash - path + 1) : 0;
    const char *base = path + dirlen;
    struct stat st;
    bool exists = stat(path, &st) == 0;
    /* refused now, not when the finished file cannot be renamed over it */
    if (!*base || (exists && S_ISDIR(st.st_mode))) {
        snprintf(err, errlen, "%s: is a directory", path);
        return -1;
    }
    /* a device or a pipe (/dev/null, a FIFO) is written as it is: a
     * rename would replace it with a file */
    if (exists && !S_ISREG(st.st_mode)) {
        if (!(o->path = strdup(path)) || !(o->f = fopen(path, "w"))) {
            snprintf(err, errlen, "%s: %s", path, o->path ? strerror(errno) : "out of memory");
            free(o->path);
            *o = (rwy_outfile){ .slot = -1 };
            return -1;
        }
        return 0;
    }
    o->path = strdup(path);
    o->tmp = malloc(strlen(path) + 16);
    if (!o->path || !o->tmp) {
        snprintf(err, errlen, "%s: out of memory", path);
        goto fail;
    }
    sprintf(o->tmp, "%.*s.%s.XXXXXX", (int)dirlen, path, base);
    int fd = mkstemp(o->tmp);
    if (fd < 0) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        goto fail;
    }
    o->slot = table_add(o->tmp);
    /* mkstemp makes 0600; a finished file gets the usual umask mode. */
    mode_t um = umask(0);
    umask(um);
    if (fchmod(fd, 0666 & ~um) != 0 || !(o->f = fdopen(fd, "w"))) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        close(fd);
        unlink(o->tmp);
        table_remove(o->slot);
        goto fail;
    }
    return 0;
fail:
    free(o->path);
    free(o->tmp);
    *o = (rwy_outfile){ .slot = -1 };
    return -1;
}

/* After a stream error, flush again to learn why (the first failed write's
 * errno is long gone); true when the stream is fine. */
static bool stream_ok(FILE *f)
{
    errno = 0;
    if (ferror(f)) {
        clearerr(f);
        return fflush(f) == 0 && (errno = EIO, false);
    }
    return fflush(f) == 0;
}

int rwy_outfile_finish(rwy_outfile *o, char *err, size_t errlen)
{
    if (!o->path) {
        if (!stream_ok(stdout)) {
            snprintf(err, errlen, "standard output: %s", strerror(errno ? errno : EIO));
            return -1;
        }
        return 0;
    }
    if (!o->f)
        return 0;
    int rc = 0;
    errno = 0;
    /* a device or pipe written in place has nothing to sync */
    if (!stream_ok(o->f) || (o->tmp && fsync(fileno(o->f)) != 0)) {
        snprintf(err, errlen, "%s: %s", o->path, strerror(errno ? errno : EIO));
        rc = -1;
    }
    if (fclose(o->f) != 0 && rc == 0) {
        snprintf(err, errlen, "%s: %s", o->path, strerror(errno ? errno : EIO));
        rc = -1;
    }
    o->f = NULL;
    return rc;
}

int rwy_outfile_place(rwy_outfile *o, char *err, size_t errlen)
{
    int rc = 0;
    if (o->tmp && rename(o->tmp, o->path) != 0) {
        snprintf(err, errlen, "%s: %s", o->path, strerror(errno));
        unlink(o->tmp);
        rc = -1;
    }
    table_remove(o->slot);
    free(o->path);
    free(o->tmp);
    *o = (rwy_outfile){ .slot = -1 };
    return rc;
}

int rwy_outfile_commit(rwy_outfile *o, char *err, size_t errlen)
{
    if (rwy_outfile_finish(o, err, errlen) != 0) {
        rwy_outfile_abort(o);
        return -1;
    }
    return rwy_outfile_place(o, err, errlen);
}

void rwy_outfile_abort(rwy_outfile *o)
{
    if (o->path) {
        if (o->f)
            fclose(o->f);
        if (o->tmp) {
            unlink(o->tmp);
            table_remove(o->slot);
        }
        free(o->path);
        free(o->tmp);
    }
    *o = (rwy_outfile){ .slot = -1 };
}

/* ---- a command's outputs -------------------------------------------------------- */

void rwy_outputs_init(rwy_outputs *o, const char *cmd)
{
    *o = (rwy_outputs){ .cmd = cmd };
    for (size_t i = 0; i < RWY_MAX_OUTPUTS; i++)
        o->f[i] = (rwy_outfile){ .slot = -1 };
}

int rwy_outputs_open(rwy_outputs *o, const char *opt, const char *path, FILE **f)
{
    char err[RWY_ERRLEN];
    if (o->n == RWY_MAX_OUTPUTS) {
        rwy_error(o->cmd, "%s: more than %d outputs (a bug)", opt, RWY_MAX_OUTPUTS);
        return RWY_EXIT_FAIL;
    }
    if (rwy_outfile_open(&o->f[o->n], path, err, sizeof err) != 0) {
        rwy_error(o->cmd, "%s %s", opt, err);
        return RWY_EXIT_USAGE;
    }
    o->opt[o->n] = opt;
    *f = o->f[o->n++].f;
    return RWY_EXIT_OK;
}

int rwy_outputs_open_all(rwy_outputs *o, const rwy_output_req *req, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        *req[i].f = NULL;
        if (!req[i].path && !req[i].stdio_default)
            continue;
        int status = rwy_outputs_open(o, req[i].opt, req[i].path, req[i].f);
        if (status != RWY_EXIT_OK) {
            rwy_outputs_abort(o);
            return status;
        }
    }
    return RWY_EXIT_OK;
}

int rwy_outputs_commit(rwy_outputs *o)
{
    char err[RWY_ERRLEN];
    for (size_t i = 0; i < o->n; i++)
        if (rwy_outfile_finish(&o->f[i], err, sizeof err) != 0) {
            rwy_error(o->cmd, "%s %s", o->opt[i], err);
            rwy_outputs_abort(o);
            return RWY_EXIT_FAIL;
        }
    int status = RWY_EXIT_OK;
    for (size_t i = 0; i < o->n; i++)
        if (rwy_outfile_place(&o->f[i], err, sizeof err) != 0 && status == RWY_EXIT_OK) {
            rwy_error(o->cmd, "%s %s", o->opt[i], err);
            status = RWY_EXIT_FAIL;
        }
    o->n = 0;
    return status;
}

void rwy_outputs_abort(rwy_outputs *o)
{
    for (size_t i = 0; i < o->n; i++)
        rwy_outfile_abort(&o->f[i]);
    o->n = 0;
}

/* The first output whose stream failed, and why ("No space left on
 * device"): the error indicator keeps no errno, so the buffer is written
 * once more to learn it.  -1 when no stream failed. */
static int failed_output(rwy_outputs *o, const char **why)
{
    for (size_t i = 0; i < o->n; i++) {
        FILE *f = o->f[i].path ? o->f[i].f : stdout;
        if (!f || !ferror(f))
            continue;
        clearerr(f);
        errno = 0;
        *why = fflush(f) != 0 && errno ? strerror(errno) : strerror(EIO);
        return (int)i;
    }
    return -1;
}

int rwy_outputs_end(rwy_outputs *o, int rc, const char *err)
{
    if (rc == 0)
        return rwy_outputs_commit(o);
    const char *why;
    int k = rc == RWY_EIO ? failed_output(o, &why) : -1;
    if (k >= 0)
        rwy_error(o->cmd, "%s %s: %s", o->opt[k], o->f[k].path ? o->f[k].path
                  : "standard output", why);
    else
        rwy_error(o->cmd, "%s", err && err[0] ? err : rwy_strerror(rc));
    rwy_outputs_abort(o);
    return RWY_EXIT_FAIL;
}

int rwy_output_write(const char *cmd, const char *opt, const char *path,
                     int (*fill)(FILE *f, void *ctx, char *err, size_t errlen),
                     void *ctx)
{
    rwy_outputs o;
    FILE *f;
    rwy_outputs_init(&o, cmd);
    int status = rwy_outputs_open(&o, opt, path, &f);
    if (status != RWY_EXIT_OK)
        return status;
    char err[RWY_ERRLEN] = "";
    int rc = fill(f, ctx, err, sizeof err);
    if (rc == RWY_EIO)
        return rwy_outputs_end(&o, rc, err);   /* names the file and the reason */
    if (rc != 0) {
        rwy_error(cmd, "%s", err[0] ? err : rwy_strerror(rc));
        rwy_outputs_abort(&o);
        return rwy_exit_of(rc);
    }
    return rwy_outputs_commit(&o);
}
