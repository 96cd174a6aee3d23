/* csv.c: reading the program's CSV files. */
#include "csv.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "params.h"

int rwy_csv_open(rwy_csv *r, const char *path, char *err, size_t errlen)
{
    *r = (rwy_csv){ .path = path };
    r->f = fopen(path, "r");
    struct stat st;
    /* a directory opens, and reading it fails with nothing clearer */
    int why = !r->f ? errno : fstat(fileno(r->f), &st) == 0 && S_ISDIR(st.st_mode) ? EISDIR : 0;
    if (why) {
        if (r->f)
            fclose(r->f);
        r->f = NULL;
        snprintf(err, errlen, "%s: %s", path, strerror(why));
        return RWY_EINPUT;
    }
    return 0;
}

void rwy_csv_open_stream(rwy_csv *r, FILE *f, const char *name)
{
    *r = (rwy_csv){ .path = name, .f = f };
}

void rwy_csv_close(rwy_csv *r)
{
    if (r->f)
        fclose(r->f);
    free(r->line);
    free(r->header_line);
    *r = (rwy_csv){ 0 };
}

size_t rwy_csv_split(char *line, char **fld, size_t max)
{
    size_t n = 0;
    for (char *p = line;;) {
        if (n < max)
            fld[n] = p;
        n++;
        char *c = strchr(p, ',');
        if (!c)
            break;
        *c = '\0';
        p = c + 1;
    }
    return n;
}

long rwy_csv_getline(FILE *f, char **line, size_t *cap, char *why, size_t whylen)
{
    size_t n = 0;
    int c = 0;
    flockfile(f);
    while (n < (size_t)RWY_CSV_LINE_MAX && (c = getc_unlocked(f)) != EOF) {
        if (c == '\0')
            break;
        if (n + 2 > *cap) {
            size_t want = *cap ? 2 * *cap : 256;
            char *p = realloc(*line, want);
            if (!p) {
                funlockfile(f);
                snprintf(why, whylen, "out of memory");
                return RWY_ENOMEM;
            }
            *line = p;
            *cap = want;
        }
        (*line)[n++] = (char)c;
        if (c == '\n')
            break;
    }
    bool failed = ferror(f);
    funlockfile(f);
    if (c == '\0' && n < (size_t)RWY_CSV_LINE_MAX) {
        snprintf(why, whylen, "a NUL byte; not a text file");
        return RWY_EINPUT;
    }
    if (n == (size_t)RWY_CSV_LINE_MAX && (*line)[n - 1] != '\n') {
        snprintf(why, whylen, "a line longer than %ld bytes; not a file of this program",
                 RWY_CSV_LINE_MAX);
        return RWY_EINPUT;
    }
    if (failed) {
        snprintf(why, whylen, "read error");
        return RWY_EINPUT;
    }
    if (n)
        (*line)[n] = '\0';
    return (long)n;
}

int rwy_csv_next(rwy_csv *r)
{
    long len;
    while ((len = rwy_csv_getline(r->f, &r->line, &r->cap, r->why, sizeof r->why)) > 0) {
        r->lineno++;
        /* a UTF-8 byte-order mark (spreadsheets write one) is no text */
        if (r->lineno == 1 && strncmp(r->line, "\xef\xbb\xbf", 3) == 0)
            memmove(r->line, r->line + 3, (size_t)len - 2);
        r->line[strcspn(r->line, "\r\n")] = '\0';
        if (r->line[0] == '#')
            return RWY_CSV_COMMENT;
        if (r->line[strspn(r->line, " \t")] == '\0')
            continue;
        r->n = rwy_csv_split(r->line, r->fld, RWY_CSV_MAX_FIELDS);
        return RWY_CSV_ROW;
    }
    if (len < 0)
        r->lineno++;   /* the line that failed */
    return (int)len;
}

bool rwy_csv_row(rwy_csv *r, bool check_width, int *rc, char *err, size_t errlen)
{
    int got;
    while ((got = rwy_csv_next(r)) == RWY_CSV_COMMENT)
        ;
    *rc = 0;
    if (got < 0) {
        snprintf(err, errlen, "%s:%ld: %s", r->path, r->lineno, r->why);
        *rc = got;
    } else if (got == RWY_CSV_ROW && check_width) {
        *rc = rwy_csv_check_width(r, err, errlen);
    }
    return got == RWY_CSV_ROW && *rc == 0;
}

int rwy_csv_header(rwy_csv *r, void (*on_comment)(void *, const char *),
                   void *ctx, char *err, size_t errlen)
{
    int rc;
    while ((rc = rwy_csv_next(r)) == RWY_CSV_COMMENT)
        if (on_comment)
            on_comment(ctx, r->line);
    if (rc < 0) {
        snprintf(err, errlen, "%s:%ld: %s", r->path, r->lineno, r->why);
        return rc;
    }
    if (rc != RWY_CSV_ROW) {
        snprintf(err, errlen, "%s: no header line", r->path);
        return RWY_EINPUT;
    }
    if (r->n > RWY_CSV_MAX_FIELDS) {
        snprintf(err, errlen, "%s:%ld: more than %d columns", r->path, r->lineno,
                 RWY_CSV_MAX_FIELDS);
        return RWY_EINPUT;
    }
    /* a column named twice: which one a reader took would be a guess */
    for (size_t i = 0; i < r->n; i++)
        for (size_t j = 0; j < i; j++)
            if (strcmp(r->fld[i], r->fld[j]) == 0) {
                snprintf(err, errlen, "%s:%ld: column '%s' appears twice", r->path,
                         r->lineno, r->fld[i]);
                return RWY_EINPUT;
            }
    /* keep the names: the line buffer is reused by the next row */
    size_t total = 0;
    for (size_t i = 0; i < r->n; i++)
        total += strlen(r->fld[i]) + 1;
    r->header_line = malloc(total ? total : 1);
    if (!r->header_line) {
        snprintf(err, errlen, "%s: out of memory", r->path);
        return RWY_ENOMEM;
    }
    char *p = r->header_line;
    for (size_t i = 0; i < r->n; i++) {
        size_t l = strlen(r->fld[i]) + 1;
        memcpy(p, r->fld[i], l);
        r->header[i] = p;
        p += l;
    }
    r->header_n = r->n;
    return 0;
}

int rwy_csv_column(const rwy_csv *r, const char *name)
{
    for (size_t i = 0; i < r->header_n; i++)
        if (strcmp(r->header[i], name) == 0)
            return (int)i;
    return -1;
}

int rwy_csv_check_width(const rwy_csv *r, char *err, size_t errlen)
{
    if (r->n == r->header_n)
        return 0;
    snprintf(err, errlen, "%s:%ld: %zu fields, the header has %zu", r->path,
             r->lineno, r->n, r->header_n);
    return RWY_EINPUT;
}

void rwy_csv_num(FILE *f, double x, int digits)
{
    if (isnan(x) || (digits <= 0 && !isfinite(x)))
        return;
    if (digits > 0) {
        fprintf(f, "%.*g", digits, x);
        return;
    }
    char buf[40];
    rwy_format_double(x, buf, sizeof buf);
    fputs(buf, f);
}

void rwy_csv_text(FILE *f, const char *text)
{
    if (strpbrk(text, ",\"\r\n") == NULL) {
        fputs(text, f);
        return;
    }
    fputc('"', f);
    for (const char *c = text; *c; c++) {
        if (*c == '"')
            fputc('"', f);
        fputc(*c, f);
    }
    fputc('"', f);
}
