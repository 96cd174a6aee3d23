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

/* Writes line to f as one line of valid UTF-8: a control character or a
 * byte that is not UTF-8 (a file's contents, a mistyped argument) as \xHH,
 * so that the message cannot break the terminal or span lines. */
static void write_escaped(FILE *f, const char *line)
{
    const unsigned char *p = (const unsigned char *)line;
    while (*p) {
        int len = *p < 0x80 ? 1 : (*p & 0xe0) == 0xc0 ? 2 : (*p & 0xf0) == 0xe0 ? 3
                : (*p & 0xf8) == 0xf0 ? 4 : 0;
        bool ok = len > 0 && !(len == 1 && (*p < 0x20 || *p == 0x7f));
        /* continuation bytes, and no overlong two-byte form */
        for (int i = 1; ok && i < len; i++)
            ok = (p[i] & 0xc0) == 0x80;
        if (ok && len == 2)
            ok = *p >= 0xc2;
        if (ok && len == 3)
            ok = !(*p == 0xe0 && p[1] < 0xa0) && !(*p == 0xed && p[1] >= 0xa0);
        if (ok && len == 4)
            ok = *p <= 0xf4 && !(*p == 0xf0 && p[1] < 0x90) && !(*p == 0xf4 && p[1] >= 0x90);
        if (ok) {
            fwrite(p, 1, (size_t)len, f);
            p += len;
        } else {
            fprintf(f, "\\x%02x", *p);
            p++;
        }
    }
    fputc('\n', f);
}

void rwy_message(const char *fmt, ...)
{
    if (errors_silenced)
        return;
    char line[2 * RWY_ERRLEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    write_escaped(stderr, line);
}

void rwy_error(const char *cmd, const char *fmt, ...)
{
    if (errors_silenced)
        return;
    char msg[2 * RWY_ERRLEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    rwy_message("rwycap %s: %s", cmd, msg);
}

int rwy_exit_of(int code)
{
    if (code == 0)
        return RWY_EXIT_OK;
    return rwy_error_is_input(code) ? RWY_EXIT_USAGE : RWY_EXIT_FAIL;
}
