/* targets.h: the in-process fuzz targets, one per reader of the program's
 * input files and option values.
 *
 * Each target takes arbitrary bytes, hands them to one parser the way the
 * program does (as a file: a private temporary file under $TMPDIR, or
 * /tmp, removed before the target returns; or as an option's value), runs
 * what the program runs on what it read, frees everything and returns 0.
 * A parser refusing the input is not a failure: only a crash, a sanitizer
 * report, a leak, a hang or a file left behind is.  The targets print
 * nothing (rwy_error() is silenced) and never spawn the program.
 *
 * Callers: tests/fuzz/libfuzzer.c (one target per binary, chosen with
 * -DFUZZ_TARGET) and tests/test_fuzz.c (every target, seeds and
 * mutations).
 */
#ifndef RWY_FUZZ_TARGETS_H
#define RWY_FUZZ_TARGETS_H

#include <stddef.h>
#include <stdint.h>

/* The scenario file reader (--config) and the checks that follow it. */
int fuzz_ini(const uint8_t *data, size_t size);
/* A sweep CSV, then the analysis `rwycap analyze` runs on its rows. */
int fuzz_sweep_csv(const uint8_t *data, size_t size);
/* A cells table (surfaces, curves, validation) of `rwycap analyze`. */
int fuzz_cells(const uint8_t *data, size_t size);
/* A slope table of `rwycap analyze`. */
int fuzz_slopes(const uint8_t *data, size_t size);
/* A trace of `rwycap run --trace`. */
int fuzz_trace(const uint8_t *data, size_t size);
/* A track CSV (OpenSky or plain), strict and not, then the cut. */
int fuzz_tracks(const uint8_t *data, size_t size);
/* A model file of `rwycap atc train`. */
int fuzz_model(const uint8_t *data, size_t size);
/* Every data figure drawn from the bytes as --input on a tiny PNG. */
int fuzz_figure_input(const uint8_t *data, size_t size);
/* The bytes as the value of every option of every command, and of every
 * scenario key. */
int fuzz_options(const uint8_t *data, size_t size);
/* The bytes as the -o file of `rwycap sweep --resume`. */
int fuzz_resume(const uint8_t *data, size_t size);

/* The file targets' cores: the same on a file that exists (a pipe, say),
 * which is left in place. */
int fuzz_file_ini(const char *path);
int fuzz_file_sweep_csv(const char *path);
int fuzz_file_cells(const char *path);
int fuzz_file_slopes(const char *path);
int fuzz_file_trace(const char *path);
int fuzz_file_tracks(const char *path);
int fuzz_file_model(const char *path);
int fuzz_file_figure_input(const char *path);

typedef struct fuzz_target {
    const char *name;   /* "ini": the corpus is tests/fuzz/corpus/NAME/ */
    int (*fn)(const uint8_t *data, size_t size);
    int (*file_fn)(const char *path);   /* NULL: not a file reader */
} fuzz_target;

extern const fuzz_target fuzz_targets[];
extern const size_t fuzz_n_targets;

/* The target of that name, or NULL. */
const fuzz_target *fuzz_target_find(const char *name);

#endif
