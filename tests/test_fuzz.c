/* test_fuzz.c: every fuzz target (tests/fuzz/targets.h) on its corpus
 * seeds and on deterministic mutations of them.
 *
 *  - seeds: the files of tests/fuzz/corpus/TARGET/ (the directory from
 *    FUZZ_CORPUS, else $srcdir/tests/fuzz/corpus), each as it is, then
 *    cases_per_seed mutations of each (FUZZ_CASES=N sets that count for
 *    a local run); a mutation stacks one to three edits drawn from a
 *    xorshift generator seeded by the target and the case's index, so a
 *    case is the same on every run and machine: bits flipped, runs of
 *    bytes deleted, inserted or duplicated, a NUL inserted, a splice with
 *    another seed, a number replaced by an extreme one (1e20, -1, 1e308,
 *    1e-320, nan, 2^64...), a line repeated hundreds of times, a 10 KB
 *    line, a truncation, the lines shuffled;
 *  - a case fails when the target crashes (a signal, a sanitizer
 *    report), leaks (LeakSanitizer in the sanitizer build, at the exit of
 *    the process that ran it), takes more than 5 s, or leaves a file in
 *    its private TMPDIR.  A target refusing the input is no failure, nor
 *    is running out of memory: in the normal build each case runs under
 *    a 1 GB address-space limit (not with AddressSanitizer, which needs
 *    far more), and the sanitizer build makes huge allocations fail
 *    instead of aborting, so a parser's RWY_ENOMEM path is taken;
 *  - cases run in a child process per target; when the child dies, the
 *    case it was running is reported and the rest go on in a new child;
 *    a leak found at the end is narrowed down by halves to one case;
 *  - the inputs of tests/fuzz/regress/ (TARGET-NAME, each against TARGET)
 *    run on every run, as they are: each once failed, and is kept so
 *    that its defect stays fixed;
 *  - an input named *endless* (in regress/, crashes/, or given) is fed to
 *    the file reader through a pipe, its bytes repeated without end, as
 *    /dev/zero would be: reading 64 MB of it at one go fails the case;
 *  - FUZZ_CRASHES=1 also runs the inputs of tests/fuzz/crashes/
 *    (TARGET-NAME, each against TARGET), the defects found and not yet
 *    fixed, so it fails until they are; FUZZ_SAVE=DIR writes each failing
 *    input there;
 *  - `test_fuzz TARGET [FILE...]` runs one target, on FILEs alone when
 *    given (to reproduce a failure).
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "fuzz/targets.h"
#include "testlib.h"

#if defined(__SANITIZE_ADDRESS__)
#define FUZZ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FUZZ_ASAN 1
#endif
#endif
#ifndef FUZZ_ASAN
#define FUZZ_ASAN 0
#endif


/* Mutations per seed, tuned so that the whole test takes about a minute
 * in the sanitizer build on two cores (figures are slow to draw). */
static const struct {
    const char *name;
    size_t cases_per_seed;
} tuning[] = {
    { "ini", 300 },        { "sweep_csv", 250 }, { "cells", 250 },
    { "slopes", 250 },     { "trace", 250 },     { "tracks", 250 },
    { "model", 250 },      { "figure_input", 40 }, { "options", 300 },
    { "resume", 150 },
};

#define CASE_SECONDS 5
#define CASE_MAX (256 * 1024)        /* bytes of a mutated input */
#define AS_LIMIT (1024UL << 20)      /* bytes of address space, normal build */
#define ENDLESS_BUDGET (64UL << 20)  /* bytes of an endless input read at one go */

/* ---- buffers and inputs ---------------------------------------------------- */

typedef struct buf {
    uint8_t *p;
    size_t n, cap;
} buf;

static void buf_reserve(buf *b, size_t n)
{
    if (n <= b->cap)
        return;
    size_t cap = b->cap ? b->cap : 256;
    while (cap < n)
        cap *= 2;
    uint8_t *p = realloc(b->p, cap);
    if (!p) {
        perror("test_fuzz");
        exit(99);
    }
    b->p = p;
    b->cap = cap;
}

/* Replaces len bytes at pos by the n bytes of src (src may not point into b). */
static void buf_splice(buf *b, size_t pos, size_t len, const uint8_t *src, size_t n)
{
    if (pos > b->n)
        pos = b->n;
    if (len > b->n - pos)
        len = b->n - pos;
    if (b->n - len + n > CASE_MAX)
        return;
    buf_reserve(b, b->n - len + n + 1);
    memmove(b->p + pos + n, b->p + pos + len, b->n - pos - len);
    if (n)
        memcpy(b->p + pos, src, n);
    b->n = b->n - len + n;
}

typedef struct input {
    char name[256];
    uint8_t *p;
    size_t n;
} input;

typedef struct inputs {
    input *v;
    size_t n;
} inputs;

static int read_file(const char *path, input *in)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    buf b = { 0 };
    uint8_t chunk[4096];
    size_t got;
    while ((got = fread(chunk, 1, sizeof chunk, f)) > 0) {
        buf_reserve(&b, b.n + got);
        memcpy(b.p + b.n, chunk, got);
        b.n += got;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(b.p);
        return -1;
    }
    in->p = b.p ? b.p : malloc(1);
    in->n = b.n;
    return 0;
}

static int cmp_input(const void *a, const void *b)
{
    return strcmp(((const input *)a)->name, ((const input *)b)->name);
}

static void add_file(inputs *s, const char *path, const char *name)
{
    input in = { 0 };
    if (read_file(path, &in) != 0) {
        fprintf(stderr, "test_fuzz: %s: %s\n", path, strerror(errno));
        CHECK(0, "%s: unreadable", path);
        return;
    }
    snprintf(in.name, sizeof in.name, "%s", name);
    input *v = realloc(s->v, (s->n + 1) * sizeof *v);
    if (!v) {
        free(in.p);
        return;
    }
    s->v = v;
    s->v[s->n++] = in;
}

/* The regular files of dir whose names start with prefix (all when ""),
 * sorted by name, so that case numbers are the same everywhere. */
static void read_dir(inputs *s, const char *dir, const char *prefix)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    char path[4096];
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.' || strncmp(e->d_name, prefix, strlen(prefix)) != 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        struct stat st;
        if (stat(path, &st) == 0 && S_ISREG(st.st_mode))
            add_file(s, path, e->d_name);
    }
    closedir(d);
    if (s->n)
        qsort(s->v, s->n, sizeof *s->v, cmp_input);
}

static void inputs_free(inputs *s)
{
    for (size_t i = 0; i < s->n; i++)
        free(s->v[i].p);
    free(s->v);
    *s = (inputs){ 0 };
}

/* ---- mutations ---------------------------------------------------------------- */

typedef struct rng {
    uint64_t s;
} rng;

static uint64_t next(rng *r)
{
    /* xorshift64* */
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return r->s * 0x2545f4914f6cdd1dULL;
}

static size_t below(rng *r, size_t n)
{
    return n ? (size_t)(next(r) % n) : 0;
}

static uint64_t mix(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

static uint64_t hash_name(const char *s)
{
    uint64_t h = 1469598103934665603ULL;   /* FNV-1a */
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ULL;
    return h;
}

static const char *const extremes[] = {
    "1e20", "-1", "0", "1e308", "1e-320", "nan", "inf", "-inf",
    "18446744073709551616", "18446744073709551615", "9223372036854775808",
    "-9223372036854775809", "4294967296", "2147483648", "1e309", "-0", "0x10",
    "1.7976931348623157e308", "4.9e-324", "", "-1e20", "1e15", "65536", "1e-300",
    "99999999999999999999999999999", "0.5", "1", "3e9", "-1e308", "NaN",
};
#define N_EXTREMES (sizeof extremes / sizeof extremes[0])

static bool is_num_start(const uint8_t *p, size_t i, size_t n)
{
    return i < n && ((p[i] >= '0' && p[i] <= '9') ||
                     ((p[i] == '-' || p[i] == '.') && i + 1 < n && p[i + 1] >= '0' &&
                      p[i + 1] <= '9'));
}

/* The extent of the number starting at i. */
static size_t num_end(const uint8_t *p, size_t i, size_t n)
{
    if (i < n && (p[i] == '-' || p[i] == '+'))
        i++;
    while (i < n && ((p[i] >= '0' && p[i] <= '9') || p[i] == '.'))
        i++;
    if (i < n && (p[i] == 'e' || p[i] == 'E')) {
        size_t j = i + 1;
        if (j < n && (p[j] == '-' || p[j] == '+'))
            j++;
        if (j < n && p[j] >= '0' && p[j] <= '9') {
            while (j < n && p[j] >= '0' && p[j] <= '9')
                j++;
            i = j;
        }
    }
    return i;
}

/* A number token (one starting a field) replaced by an extreme value. */
static bool mut_number(buf *b, rng *r)
{
    size_t count = 0;
    for (size_t i = 0; i < b->n; i++)
        if (is_num_start(b->p, i, b->n) && (i == 0 || strchr(",=: \t\n", b->p[i - 1])))
            count++;
    if (!count)
        return false;
    size_t want = below(r, count);
    for (size_t i = 0; i < b->n; i++) {
        if (!(is_num_start(b->p, i, b->n) && (i == 0 || strchr(",=: \t\n", b->p[i - 1]))))
            continue;
        if (want-- > 0)
            continue;
        const char *x = extremes[below(r, N_EXTREMES)];
        buf_splice(b, i, num_end(b->p, i, b->n) - i, (const uint8_t *)x, strlen(x));
        return true;
    }
    return false;
}

/* The start of each line, and the end. */
static size_t line_starts(const buf *b, size_t **out)
{
    size_t n = 1;
    for (size_t i = 0; i < b->n; i++)
        n += b->p[i] == '\n' && i + 1 < b->n;
    size_t *v = malloc((n + 1) * sizeof *v);
    if (!v)
        return 0;
    size_t k = 0;
    v[k++] = 0;
    for (size_t i = 0; i < b->n; i++)
        if (b->p[i] == '\n' && i + 1 < b->n)
            v[k++] = i + 1;
    v[k] = b->n;
    *out = v;
    return k;
}

static void mut_shuffle_lines(buf *b, rng *r)
{
    size_t *st, n = line_starts(b, &st);
    if (n < 2) {
        if (n)
            free(st);
        return;
    }
    size_t *order = malloc(n * sizeof *order);
    buf out = { 0 };
    if (order) {
        for (size_t i = 0; i < n; i++)
            order[i] = i;
        for (size_t i = n - 1; i > 0; i--) {
            size_t j = below(r, i + 1), t = order[i];
            order[i] = order[j];
            order[j] = t;
        }
        buf_reserve(&out, b->n + n + 1);
        for (size_t i = 0; i < n; i++) {
            size_t a = st[order[i]], z = st[order[i] + 1];
            memcpy(out.p + out.n, b->p + a, z - a);
            out.n += z - a;
            if (z - a && out.p[out.n - 1] != '\n')
                out.p[out.n++] = '\n';
        }
        free(b->p);
        *b = out;
    }
    free(order);
    free(st);
}

/* One line (or a run of bytes) repeated many times. */
static void mut_repeat(buf *b, rng *r)
{
    size_t *st, n = line_starts(b, &st);
    size_t a = 0, z = b->n;
    if (n > 0) {
        size_t k = below(r, n);
        a = st[k];
        z = st[k + 1];
        free(st);
    }
    if (z <= a)
        return;
    size_t len = z - a;
    static const size_t times[] = { 100, 500, 2000, 20000 };
    size_t t = times[below(r, 4)];
    if (len * t > CASE_MAX / 2)
        t = CASE_MAX / 2 / len;
    buf rep = { 0 };
    buf_reserve(&rep, len * t + 1);
    for (size_t i = 0; i < t; i++)
        memcpy(rep.p + i * len, b->p + a, len);
    rep.n = len * t;
    buf_splice(b, z, 0, rep.p, rep.n);
    free(rep.p);
}

static void mut_long_line(buf *b, rng *r)
{
    static const char fill[] = "9a,.-e #\t";
    size_t len = 10240 + below(r, 64);
    uint8_t *run = malloc(len);
    if (!run)
        return;
    char c = fill[below(r, sizeof fill - 1)];
    memset(run, c, len);
    if (below(r, 2))   /* a long number, or a long field of a row */
        for (size_t i = 0; i < len; i++)
            run[i] = (uint8_t)('0' + below(r, 10));
    buf_splice(b, below(r, b->n + 1), 0, run, len);
    free(run);
}

/* Bytes a CSV or an INI file is made of, and some it is not. */
static uint8_t some_byte(rng *r)
{
    static const char alphabet[] = "0123456789,.-+eE\n#=[] \tinfa;:x\r";
    return below(r, 4) == 0 ? (uint8_t)next(r) : (uint8_t)alphabet[below(r, sizeof alphabet - 1)];
}

static const char *mutate_once(buf *b, rng *r, const inputs *seeds)
{
    size_t pos = below(r, b->n + 1);
    switch (below(r, 12)) {
    case 0: {
        size_t k = 1 + below(r, 8);
        for (size_t i = 0; i < k && b->n; i++)
            b->p[below(r, b->n)] ^= (uint8_t)(1u << below(r, 8));
        return "flip";
    }
    case 1:
        buf_splice(b, pos, 1 + below(r, 64), NULL, 0);
        return "delete";
    case 2: {
        uint8_t run[32];
        size_t k = 1 + below(r, sizeof run);
        for (size_t i = 0; i < k; i++)
            run[i] = some_byte(r);
        buf_splice(b, pos, 0, run, k);
        return "insert";
    }
    case 3: {
        if (!b->n)
            return "dup";
        size_t a = below(r, b->n), len = 1 + below(r, 256);
        if (len > b->n - a)
            len = b->n - a;
        uint8_t *copy = malloc(len);
        if (copy) {
            memcpy(copy, b->p + a, len);
            buf_splice(b, pos, 0, copy, len);
            free(copy);
        }
        return "dup";
    }
    case 4:
        buf_splice(b, pos, 0, (const uint8_t *)"", 1);
        return "nul";
    case 5: {
        const input *o = &seeds->v[below(r, seeds->n)];
        size_t from = below(r, o->n + 1);
        buf_splice(b, pos, b->n - pos, o->p + from, o->n - from);
        return "splice";
    }
    case 6:
    case 7:
        return mut_number(b, r) ? "number" : "number-none";
    case 8:
        mut_repeat(b, r);
        return "repeat";
    case 9:
        mut_long_line(b, r);
        return "long-line";
    case 10:
        b->n = pos;
        return "truncate";
    default:
        mut_shuffle_lines(b, r);
        return "shuffle";
    }
}
/* ---- cases -------------------------------------------------------------------- */

/* What one target runs: its inputs, each as it is and then per_seed
 * mutations of it.  Case i is mutation i % (per_seed + 1) of input
 * i / (per_seed + 1), 0 meaning the input itself; it is named
 * "INPUT#MUTATION", and depends only on the target, the input's name and
 * contents, the mutation's number and (for splices) the other inputs. */
typedef struct plan {
    const fuzz_target *t;
    const inputs *seeds;
    size_t per_seed;
    bool skip_known;       /* leave out the known defects' cases */
} plan;

static size_t plan_cases(const plan *p)
{
    return p->seeds->n * (p->per_seed + 1);
}

static void make_case(const plan *p, size_t i, buf *b, char *how, size_t hown)
{
    const input *s = &p->seeds->v[i / (p->per_seed + 1)];
    size_t m = i % (p->per_seed + 1);
    b->n = 0;
    buf_reserve(b, s->n + 1);
    memcpy(b->p, s->p, s->n);
    b->n = s->n;
    int w = snprintf(how, hown, "%s#%zu", s->name, m);
    if (m == 0)
        return;
    rng r = { mix(hash_name(p->t->name) ^ mix(hash_name(s->name)) ^ mix(m)) | 1 };
    size_t ops = 1 + below(&r, 3);
    for (size_t k = 0; k < ops; k++) {
        const char *what = mutate_once(b, &r, p->seeds);
        if (w >= 0 && (size_t)w < hown)
            w += snprintf(how + w, hown - (size_t)w, "%s%s", k ? "+" : ": ", what);
    }
}

/* ---- known defects ---------------------------------------------------------------
 * Defects the fuzzing found that are not fixed yet, each with its input
 * in tests/fuzz/crashes/.  The default run leaves out the cases of the
 * corpus run that hit them (a case named here is skipped; a known leak is
 * suppressed), so that make check passes; FUZZ_CRASHES=1 runs them all,
 * and the crash files, and fails until they are fixed.  Remove an entry
 * once its defect is fixed. */

/* Cases "INPUT#MUTATION" of the corpus run that crash or hang. */
static const struct {
    const char *target, *name;
} known_cases[] = {
    { NULL, NULL },
};

#if FUZZ_ASAN
/* Leaks, as LeakSanitizer suppressions (a function of the leak's stack;
 * only the sanitizer build sees leaks). */
static const char known_leaks[] = "";   /* none now */
#endif

static bool is_known(const plan *p, const char *how)
{
    if (!p->skip_known)
        return false;
    size_t len = strcspn(how, ":");
    for (size_t k = 0; k < sizeof known_cases / sizeof known_cases[0]; k++)
        if (known_cases[k].target && strcmp(known_cases[k].target, p->t->name) == 0 &&
            strlen(known_cases[k].name) == len && strncmp(known_cases[k].name, how, len) == 0)
            return true;
    return false;
}

static bool crashes_wanted(void)
{
    const char *e = getenv("FUZZ_CRASHES");
    return e && *e && strcmp(e, "0") != 0;
}

#if FUZZ_ASAN
/* Allocations beyond 1 GB fail as they would under the normal build's
 * limit; the environment's ASAN_OPTIONS still win. */
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
    return "allocator_may_return_null=1:max_allocation_size_mb=1024";
}

/* The caches of the font and drawing libraries (as tests/lsan.supp, so
 * that a run outside make check agrees with it), and the known leaks
 * unless FUZZ_CRASHES is set. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    static char supp[4096];
    snprintf(supp, sizeof supp, "%s%s",
             "leak:libfontconfig.so\nleak:libpango-1.0.so\nleak:libpangocairo-1.0.so\n"
             "leak:libpangoft2-1.0.so\nleak:libharfbuzz.so\nleak:libglib-2.0.so\n"
             "leak:libgobject-2.0.so\nleak:libcairo.so\nleak:libfreetype.so\n",
             crashes_wanted() ? "" : known_leaks);
    return supp;
}
#endif

/* ---- running cases ---------------------------------------------------------------- */

typedef struct shared {
    volatile size_t current;   /* the case the child is running */
    volatile int done;         /* the child finished its cases */
    volatile int endless;      /* a reader read ENDLESS_BUDGET bytes at one go */
    volatile size_t skipped;   /* known cases left out */
    volatile double slowest;   /* seconds of the slowest case */
    volatile size_t slowest_case;
} shared;

static shared *shm;
static char tmpdir[4096];
static char alarm_msg[512];

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void on_alarm(int sig)
{
    (void)sig;
    ssize_t w = write(STDERR_FILENO, alarm_msg, strlen(alarm_msg));
    (void)w;
    abort();
}

/* Names of files left in the private TMPDIR, or "" */
static void leftovers(char *names, size_t n)
{
    names[0] = '\0';
    DIR *d = opendir(tmpdir);
    if (!d)
        return;
    struct dirent *e;
    size_t used = 0;
    while ((e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && used < n) {
            int w = snprintf(names + used, n - used, "%s%s", used ? " " : "", e->d_name);
            used += w > 0 ? (size_t)w : 0;
        }
    closedir(d);
}

static void clean_tmpdir(void)
{
    DIR *d = opendir(tmpdir);
    if (!d)
        return;
    struct dirent *e;
    char path[8192];
    while ((e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            snprintf(path, sizeof path, "%s/%s", tmpdir, e->d_name);
            unlink(path);
        }
    closedir(d);
}

/* An endless input: its bytes repeated without end, through a named pipe
 * that a writer process serves (again for each open) until the reader
 * closes it or has read ENDLESS_BUDGET bytes; then the pipe ends, and
 * the case fails: a reader must give up on /dev/zero at once. */
static bool is_endless(const plan *p, const char *how)
{
    return p->t->file_fn && strstr(how, "endless") && strstr(how, "endless") < strchr(how, '#');
}

static void endless_writer(const char *fifo, const buf *in)
{
    prctl(PR_SET_PDEATHSIG, SIGKILL);   /* no writer outlives its reader */
    signal(SIGPIPE, SIG_IGN);
    uint8_t chunk[65536];
    size_t n = 0;
    while (in->n && n + in->n <= sizeof chunk) {
        memcpy(chunk + n, in->p, in->n);
        n += in->n;
    }
    if (in->n && n == 0) {   /* a long input: its first 64 KB */
        memcpy(chunk, in->p, sizeof chunk);
        n = sizeof chunk;
    }
    for (;;) {
        int fd = open(fifo, O_WRONLY);
        if (fd < 0)
            _exit(0);
        size_t fed = 0;
        while (n && fed < ENDLESS_BUDGET) {
            ssize_t w = write(fd, chunk, n);
            if (w <= 0)
                break;
            fed += (size_t)w;
        }
        close(fd);
        /* past the budget, or for an empty input, every later open gets
         * end-of-file at once (a reader may open the file again) */
        if (fed >= ENDLESS_BUDGET)
            shm->endless = 1;
        if (fed >= ENDLESS_BUDGET || !n)
            break;
    }
    for (;;) {
        int fd = open(fifo, O_WRONLY);
        if (fd < 0)
            _exit(0);
        close(fd);
        usleep(1000);
    }
}

/* Runs t's file reader on the endless input; false when it read on. */
static bool run_endless(const plan *p, const buf *in)
{
    char fifo[sizeof tmpdir + 16];
    snprintf(fifo, sizeof fifo, "%s/endless", tmpdir);
    if (mkfifo(fifo, 0600) != 0) {
        perror("test_fuzz: mkfifo");
        exit(99);
    }
    shm->endless = 0;
    pid_t w = fork();
    if (w < 0) {
        perror("test_fuzz: fork");
        exit(99);
    }
    if (w == 0)
        endless_writer(fifo, in);
    p->t->file_fn(fifo);
    kill(w, SIGKILL);
    waitpid(w, NULL, 0);
    unlink(fifo);
    return !shm->endless;
}

/* The child: runs cases [a, b); exits 0 when every case returned and
 * left no file (the sanitizers' reports make it exit otherwise). */
static void child(const plan *p, size_t a, size_t b)
{
    if (!FUZZ_ASAN) {
        struct rlimit rl = { AS_LIMIT, AS_LIMIT };
        setrlimit(RLIMIT_AS, &rl);
    }
    signal(SIGALRM, on_alarm);
    buf in = { 0 };
    char how[512], left[1024];
    for (size_t i = a; i < b; i++) {
        shm->current = i;
        make_case(p, i, &in, how, sizeof how);
        if (is_known(p, how)) {
            shm->skipped++;
            continue;
        }
        snprintf(alarm_msg, sizeof alarm_msg, "test_fuzz: %s case %zu (%.300s): still "
                 "running after %d s\n", p->t->name, i, how, CASE_SECONDS);
        double t0 = now();
        alarm(CASE_SECONDS);
        bool ended = true;
        if (is_endless(p, how))
            ended = run_endless(p, &in);
        else
            p->t->fn(in.p, in.n);
        alarm(0);
        if (!ended) {
            fprintf(stderr, "test_fuzz: %s case %zu (%s): read %lu MB of an endless "
                    "input at one go and wanted more\n", p->t->name, i, how,
                    ENDLESS_BUDGET >> 20);
            abort();
        }
        double dt = now() - t0;
        if (dt > shm->slowest) {
            shm->slowest = dt;
            shm->slowest_case = i;
        }
        leftovers(left, sizeof left);
        if (left[0]) {
            fprintf(stderr, "test_fuzz: %s case %zu (%s): left %s in %s\n", p->t->name, i,
                    how, left, tmpdir);
            abort();
        }
    }
    free(in.p);
    shm->done = 1;
    exit(0);
}

typedef enum outcome { RUN_OK, RUN_CRASH, RUN_AT_EXIT } outcome;

/* Runs [a, b) in a child; on a crash *at is the case it was running. */
static outcome run_child(const plan *p, size_t a, size_t b, size_t *at, int *status)
{
    shm->current = a;
    shm->done = 0;
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    if (pid < 0) {
        perror("test_fuzz: fork");
        exit(99);
    }
    if (pid == 0)
        child(p, a, b);
    while (waitpid(pid, status, 0) < 0)
        if (errno != EINTR) {
            perror("test_fuzz: waitpid");
            exit(99);
        }
    clean_tmpdir();
    *at = shm->current;
    if (WIFEXITED(*status) && WEXITSTATUS(*status) == 0 && shm->done)
        return RUN_OK;
    return shm->done ? RUN_AT_EXIT : RUN_CRASH;
}

typedef struct tally {
    size_t failed;
    const char *save;          /* FUZZ_SAVE */
} tally;

static void status_text(int status, char *out, size_t n)
{
    if (WIFSIGNALED(status))
        snprintf(out, n, "killed by %s", strsignal(WTERMSIG(status)));
    else if (WIFEXITED(status))
        snprintf(out, n, "exit status %d", WEXITSTATUS(status));
    else
        snprintf(out, n, "status %d", status);
}

static void report(const plan *p, size_t i, const char *what, int status, tally *ty)
{
    buf in = { 0 };
    char how[512], st[128];
    make_case(p, i, &in, how, sizeof how);
    status_text(status, st, sizeof st);
    fprintf(stderr, "FAIL %s case %zu (%s, %zu bytes): %s (%s)\n", p->t->name, i, how,
            in.n, what, st);
    if (ty->save) {
        char path[4096];
        size_t len = strcspn(how, ":");
        snprintf(path, sizeof path, "%s/%s-%.*s", ty->save, p->t->name, (int)len, how);
        FILE *f = fopen(path, "wb");
        if (f) {
            fwrite(in.p, 1, in.n, f);
            fclose(f);
            fprintf(stderr, "  input saved as %s\n", path);
        }
    }
    free(in.p);
    ty->failed++;
}

/* Runs cases [a, b), finding every failing one. */
static void check_range(const plan *p, size_t a, size_t b, tally *ty)
{
    if (a >= b)
        return;
    size_t at;
    int status;
    outcome o = run_child(p, a, b, &at, &status);
    if (o == RUN_OK)
        return;
    if (o == RUN_CRASH) {
        size_t bad = at;
        int alone;
        if (at > a && run_child(p, at, at + 1, &at, &alone) == RUN_OK) {
            /* fine alone: an earlier case broke the process's memory (the
             * normal build sees such a write only later); the last start
             * from which case `bad` still fails names it */
            size_t lo = a, hi = bad, x;
            while (hi - lo > 1) {
                size_t mid = lo + (hi - lo) / 2;
                if (run_child(p, mid, bad + 1, &x, &alone) == RUN_CRASH)
                    lo = mid;
                else
                    hi = mid;
            }
            char what[160];
            snprintf(what, sizeof what, "broke memory that case %zu then crashed on", bad);
            report(p, lo, what, status, ty);
            bad = lo;
        } else {
            report(p, bad, "crashed or hung", status, ty);
        }
        /* the cases before it were not checked for leaks */
        check_range(p, a, bad, ty);
        check_range(p, bad + 1, b, ty);
        return;
    }
    if (b - a == 1) {
        report(p, a, "failed at exit: a leak", status, ty);
        return;
    }
    size_t mid = a + (b - a) / 2;
    check_range(p, a, mid, ty);
    check_range(p, mid, b, ty);
}

/* Runs every case of p; returns the failures. */
static size_t run_plan(const plan *p, const char *label, const char *save)
{
    tally ty = { .save = save };
    size_t n = plan_cases(p);
    shm->skipped = 0;
    shm->slowest = 0;
    shm->slowest_case = 0;
    double t0 = now();
    check_range(p, 0, n, &ty);
    char how[512] = "";
    buf in = { 0 };
    if (n)
        make_case(p, shm->slowest_case, &in, how, sizeof how);
    free(in.p);
    printf("%-12s %-7s %2zu inputs %6zu cases %3zu failed %2zu known-skipped "
           "%6.1f s (slowest %.2f s: %.60s)\n", p->t->name, label, p->seeds->n, n,
           ty.failed, (size_t)shm->skipped, now() - t0, shm->slowest, how);
    fflush(stdout);
    return ty.failed;
}

static size_t cases_per_seed(const char *name)
{
    const char *env = getenv("FUZZ_CASES");
    if (env && *env)
        return (size_t)strtoull(env, NULL, 10);
    for (size_t i = 0; i < sizeof tuning / sizeof tuning[0]; i++)
        if (strcmp(tuning[i].name, name) == 0)
            return tuning[i].cases_per_seed;
    return 100;
}

/* 0, or -1 when a name is too long. */
static int corpus_dirs(char *corpus, char *regress, char *crashes, size_t n)
{
    const char *c = getenv("FUZZ_CORPUS"), *src = getenv("srcdir");
    int w = c && *c ? snprintf(corpus, n, "%s", c)
                    : snprintf(corpus, n, "%s/tests/fuzz/corpus", src && *src ? src : ".");
    /* the regressions and the crashes live beside the corpus */
    int w2 = snprintf(regress, n, "%s/../regress", corpus);
    int w3 = snprintf(crashes, n, "%s/../crashes", corpus);
    return w < 0 || (size_t)w >= n || w2 < 0 || (size_t)w2 >= n || w3 < 0 ||
                   (size_t)w3 >= n ? -1 : 0;
}

/* Runs the files of dir named TARGET-* against t, as they are. */
static size_t run_named(const fuzz_target *t, const char *dir, const char *label,
                        const char *save)
{
    char prefix[64];
    snprintf(prefix, sizeof prefix, "%s-", t->name);
    inputs found = { 0 };
    read_dir(&found, dir, prefix);
    plan q = { t, &found, 0, false };
    size_t failed = found.n ? run_plan(&q, label, save) : 0;
    inputs_free(&found);
    return failed;
}

static void make_tmpdir(void)
{
    const char *base = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/rwycap-fuzz-XXXXXX", base && *base ? base : "/tmp");
    if (!mkdtemp(tmpdir)) {
        perror("test_fuzz: mkdtemp");
        exit(99);
    }
    setenv("TMPDIR", tmpdir, 1);
}

int main(int argc, char **argv)
{
    shm = mmap(NULL, sizeof *shm, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (shm == MAP_FAILED) {
        perror("test_fuzz: mmap");
        return 99;
    }
    char corpus[4096], regress[4096], crashes[4096];
    if (corpus_dirs(corpus, regress, crashes, sizeof corpus) != 0) {
        fprintf(stderr, "test_fuzz: the corpus's name is too long\n");
        return 99;
    }
    const fuzz_target *only = NULL;
    if (argc > 1 && !(only = fuzz_target_find(argv[1]))) {
        fprintf(stderr, "usage: test_fuzz [TARGET [FILE...]]; targets:");
        for (size_t i = 0; i < fuzz_n_targets; i++)
            fprintf(stderr, " %s", fuzz_targets[i].name);
        fputc('\n', stderr);
        return 2;
    }
    const char *save = getenv("FUZZ_SAVE");
    bool all = crashes_wanted();
    make_tmpdir();
    printf("corpus %s, %s build, %d s per case%s\n", corpus,
           FUZZ_ASAN ? "sanitizer" : "normal", CASE_SECONDS,
           all ? ", known defects and crash files included" : "");
    size_t total = 0;
    double t0 = now();
    if (argc > 2) {
        inputs files = { 0 };
        for (int i = 2; i < argc; i++)
            add_file(&files, argv[i], argv[i]);
        plan p = { only, &files, 0, false };
        if (files.n)
            total += run_plan(&p, "files", save);
        inputs_free(&files);
    }
    for (size_t k = 0; argc <= 2 && k < fuzz_n_targets; k++) {
        const fuzz_target *t = &fuzz_targets[k];
        if (only && t != only)
            continue;
        char dir[8192];
        snprintf(dir, sizeof dir, "%s/%s", corpus, t->name);
        inputs seeds = { 0 };
        read_dir(&seeds, dir, "");
        CHECK(seeds.n > 0, "%s: no seeds in %s", t->name, dir);
        plan p = { t, &seeds, cases_per_seed(t->name), !all };
        if (seeds.n)
            total += run_plan(&p, "corpus", save);
        inputs_free(&seeds);
        total += run_named(t, regress, "regress", save);
        if (all)
            total += run_named(t, crashes, "crashes", save);
    }
    printf("all targets: %.1f s\n", now() - t0);
    CHECK(total == 0, "%zu failing cases (see the FAIL lines above)", total);
    rmdir(tmpdir);
    return tl_done();
}
