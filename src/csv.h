/* csv.h: the line reader behind every CSV the program reads (sweeps,
 * analysis tables, traces): comment lines starting with '#', blank lines
 * skipped, fields split at commas (the files never quote), columns found
 * by name in the header line; and the one number formatter its writers
 * use.
 *
 * Ownership: a rwy_csv owns its line buffer; the fields point into it and
 * stay valid until the next rwy_csv_next().  Return values are below
 * (codes of error.h): RWY_EINPUT for a file that is missing, unreadable or
 * malformed, RWY_ENOMEM.
 */
#ifndef RWY_CSV_H
#define RWY_CSV_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "error.h"

#define RWY_CSV_MAX_FIELDS 64
/* The longest line a reader takes, newline included: far beyond any line
 * the program writes (a few hundred bytes), so that an endless input
 * (/dev/zero, a file without newlines) is refused, not read into memory. */
#define RWY_CSV_LINE_MAX (1L << 20)

typedef struct rwy_csv {
    FILE *f;
    const char *path;
    char *line;
    size_t cap;
    long lineno;
    char *fld[RWY_CSV_MAX_FIELDS];
    size_t n;                  /* fields of the current row (may exceed the max) */
    size_t header_n;           /* fields of the header, once read */
    char *header[RWY_CSV_MAX_FIELDS];
    char *header_line;         /* owned copy the header fields point into */
    char why[80];              /* what the last failed rwy_csv_next() met */
} rwy_csv;

/* One line of f into *line (grown as needed, newline kept, NUL-ended), as
 * getline() does but bounded.  Returns its length (> 0), 0 at the end, or
 * RWY_EINPUT with the reason in why (whylen bytes; no file name): a line
 * longer than RWY_CSV_LINE_MAX, a NUL byte (no text file holds one), a
 * read error; or RWY_ENOMEM. */
long rwy_csv_getline(FILE *f, char **line, size_t *cap, char *why, size_t whylen);

/* Splits line at commas in place into up to max fields; returns how many
 * fields there are (which may exceed max). */
size_t rwy_csv_split(char *line, char **fld, size_t max);

/* 0, or RWY_EINPUT with "PATH: reason" in err. */
int rwy_csv_open(rwy_csv *r, const char *path, char *err, size_t errlen);
/* Reads the open stream f, called name in messages; rwy_csv_close()
 * closes f. */
void rwy_csv_open_stream(rwy_csv *r, FILE *f, const char *name);
void rwy_csv_close(rwy_csv *r);

/* The next line: RWY_CSV_ROW (fields in fld), RWY_CSV_COMMENT (the line,
 * newline stripped, in line), 0 at the end, or a failure of
 * rwy_csv_getline() (its reason in why, lineno the line's number). */
enum { RWY_CSV_ROW = 1, RWY_CSV_COMMENT = 2 };
int rwy_csv_next(rwy_csv *r);

/* Reads up to the header line and keeps it; comment lines before it go to
 * on_comment when given.  0, or RWY_EINPUT (no header, a line refused by
 * rwy_csv_getline()) or RWY_ENOMEM with "PATH[:LINE]: ..." in err. */
int rwy_csv_header(rwy_csv *r, void (*on_comment)(void *, const char *),
                   void *ctx, char *err, size_t errlen);

/* The header's column of that name, or -1. */
int rwy_csv_column(const rwy_csv *r, const char *name);

/* 0 when the current row has as many fields as the header, else
 * RWY_EINPUT with "PATH:LINE: N fields, the header has M" in err. */
int rwy_csv_check_width(const rwy_csv *r, char *err, size_t errlen);

/* The next data row, comment lines skipped: true with its fields in fld;
 * false at the end (*rc 0) or on a failure (*rc RWY_EINPUT or RWY_ENOMEM,
 * with "PATH:LINE: reason" in err for a line rwy_csv_getline() refused,
 * or with check_width a row of another width than the header, as
 * rwy_csv_check_width()).  So a reader's loop is
 * while (rc == 0 && rwy_csv_row(&r, true, &rc, err, n)) { ... }. */
bool rwy_csv_row(rwy_csv *r, bool check_width, int *rc, char *err, size_t errlen);

/* ---- writing -------------------------------------------------------------- */

/* Writes x as one field, without separator.  NaN (undefined) is an empty
 * field.  digits 0: the shortest text that reads back exactly, and an
 * infinity empty too (the readers take finite numbers only); digits > 0:
 * printf's %.<digits>g, an infinity as inf or -inf (an advisory never
 * delivered, say). */
void rwy_csv_num(FILE *f, double x, int digits);

/* Writes text as one field, without separator: as it is unless it holds a
 * comma, a double quote or a line break, then quoted as RFC 4180 says (a
 * scenario's own wake table has commas). */
void rwy_csv_text(FILE *f, const char *text);

#endif
