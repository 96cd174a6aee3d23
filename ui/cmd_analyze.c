/* cmd_analyze.c: `rwycap analyze`, the tables behind the figures. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../src/analyze.h"
#include "../src/sweep_csv.h"
#include "../src/tables.h"
#include "commands.h"
#include "options.h"
#include "outfile.h"

typedef enum table_kind { T_SURFACES, T_CURVES, T_SLOPE } table_kind;
static const char *const table_names[] = { "surfaces", "curves", "slope" };

typedef struct analyze_opts {
    table_kind table;
    bool validation;
    const char *output, *outdir;
    double bin;
    bool bin_given;
    double bands[64];
    size_t n_bands;
    uint64_t min_count;
    bool min_count_given;
} analyze_opts;

static int set_table(void *ctx, const char *a, char *err, size_t n)
{
    for (int i = 0; i < 3; i++)
        if (strcmp(a, table_names[i]) == 0) {
            ((analyze_opts *)ctx)->table = (table_kind)i;
            return 0;
        }
    snprintf(err, n, "'%s' is not a table; allowed surfaces|curves|slope", a);
    return -1;
}

static int set_validation(void *ctx, const char *a, char *err, size_t n)
{
    ((analyze_opts *)ctx)->validation = true;
    return 0;
}

static int set_output(void *ctx, const char *a, char *err, size_t n)
{
    ((analyze_opts *)ctx)->output = a;
    return 0;
}

static int set_outdir(void *ctx, const char *a, char *err, size_t n)
{
    ((analyze_opts *)ctx)->outdir = a;
    return 0;
}

static int set_bin(void *ctx, const char *a, char *err, size_t n)
{
    double v;
    if (rwy_parse_double(a, &v) != 0 || !(v > 0) || v > 1000) {
        snprintf(err, n, "'%s' is out of range; allowed (0, 1000] (per hour, or "
                 "aircraft for an atc sweep)", a);
        return -1;
    }
    ((analyze_opts *)ctx)->bin = v;
    ((analyze_opts *)ctx)->bin_given = true;
    return 0;
}

static int set_bands(void *ctx, const char *a, char *err, size_t n)
{
    analyze_opts *o = ctx;
    if (rwy_parse_list(a, o->bands, 64, &o->n_bands, err, n) != 0)
        return -1;
    if (o->n_bands < 2) {
        snprintf(err, n, "'%s': need at least two band edges", a);
        return -1;
    }
    for (size_t i = 0; i < o->n_bands; i++)
        if (o->bands[i] < 0 || (i > 0 && !(o->bands[i] > o->bands[i - 1]))) {
            snprintf(err, n, "'%s': edges must be ascending and >= 0", a);
            return -1;
        }
    return 0;
}

static int set_min_count(void *ctx, const char *a, char *err, size_t n)
{
    analyze_opts *o = ctx;
    o->min_count_given = true;
    return rwy_parse_uint(a, 1, 1000000000, &o->min_count, err, n);
}

static const rwy_opt analyze_options[] = {
    { .name = "table", .arg = "surfaces|curves|slope", .set = set_table,
      .help = "surfaces: metrics binned in (beta_SI, beta_DW); curves: against "
              "beta_DW in beta_SI bands; slope: exponential fits of holding "
              "against beta_DW per band (default: surfaces)" },
    { .name = "validation", .set = set_validation,
      .help = "compare an --ideal sweep's binned throughput with the closed "
              "form; prints rms= and max= in aircraft per hour" },
    { .name = "output", .short_name = 'o', .arg = "FILE", .set = set_output,
      .help = "write the table to FILE (default: standard output)" },
    { .name = "outdir", .arg = "DIR", .set = set_outdir,
      .help = "write every table into DIR (surfaces.csv, curves.csv, "
              "slope.csv, and validation.csv with --validation)" },
    { .name = "bin", .arg = "W", .set = set_bin,
      .help = "bin width in beta, per hour, or in aircraft for an atc sweep "
              "(default: 2 /h, 1 aircraft)" },
    { .name = "bands", .arg = "LIST", .set = set_bands,
      .help = "beta_SI band edges for curves and slope (default: "
              "0,10,20,30,40,50,56.25)" },
    { .name = "min-count", .arg = "N", .set = set_min_count,
      .help = "leave out cells with fewer samples (default: 1; 5 for "
              "--validation)" },
};

static const char synopsis[] =
    "Reads sweep CSVs (rwycap sweep) and writes the tables the figures are\n"
    "drawn from, as CSV: per mode and P_A, each cell's sample count, mean,\n"
    "standard deviation and 95% confidence half-width of every metric.";

/* ---- writing ------------------------------------------------------------------ */

/* Writes one table to path (or standard output) whole or not at all. */
static int write_table(const char *cmd, const char *path, const char *what,
                       const char *provenance, const rwy_cells *cells,
                       const rwy_slopes *slopes, const char *extra)
{
    rwy_outfile out;
    char err[512];
    if (rwy_outfile_open(&out, path, err, sizeof err) != 0) {
        rwy_error(cmd, "-o %s", err);
        return RWY_EXIT_USAGE;
    }
    fprintf(out.f, "# rwycap analyze %s: %s\n", what, provenance);
    if (extra)
        fprintf(out.f, "# %s\n", extra);
    if (slopes)
        rwy_slopes_write(out.f, slopes);
    else
        rwy_cells_write(out.f, cells);
    if (ferror(out.f) || rwy_outfile_commit(&out, err, sizeof err) != 0) {
        rwy_error(cmd, "%s", ferror(out.f) ? "write error" : err);
        rwy_outfile_abort(&out);
        return RWY_EXIT_FAIL;
    }
    return RWY_EXIT_OK;
}

/* ---- the command ------------------------------------------------------------------ */

static char *join_path(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (p)
        snprintf(p, n, "%s/%s", dir, name);
    return p;
}

int cmd_analyze(int argc, char **argv)
{
    const char *cmd = argv[0];
    analyze_opts o = { .table = T_SURFACES, .bin = 2, .min_count = 1,
                       .bands = { 0, 10, 20, 30, 40, 50, 56.25 }, .n_bands = 7 };
    static const rwy_cmd_spec spec = {
        .synopsis = synopsis, .opts = analyze_options,
        .n_opts = sizeof analyze_options / sizeof analyze_options[0],
        .operands = "SWEEP.csv...",
    };
    int first = 0;
    int rc = rwy_cmd_parse(argc, argv, &spec, &o, NULL, &first);
    if (rc < 0)
        return RWY_EXIT_OK;
    if (rc != RWY_EXIT_OK)
        return rc;
    if (first >= argc) {
        rwy_error(cmd, "no sweep CSV given; see 'rwycap %s --help'", cmd);
        return RWY_EXIT_USAGE;
    }
    if (o.output && o.outdir) {
        rwy_error(cmd, "--outdir: give it or -o, not both");
        return RWY_EXIT_USAGE;
    }
    if (o.validation && !o.min_count_given)
        o.min_count = 5;
    struct stat st;
    if (o.outdir && (stat(o.outdir, &st) != 0 || !S_ISDIR(st.st_mode))) {
        rwy_error(cmd, "--outdir %s: %s", o.outdir,
                  errno ? strerror(errno) : "not a directory");
        return RWY_EXIT_USAGE;
    }

    rwy_samples s = { .tsep = 64 };
    char err[512];
    for (int i = first; i < argc; i++)
        if (rwy_samples_read(&s, argv[i], err, sizeof err) != 0) {
            rwy_error(cmd, "%s", err);
            rwy_samples_free(&s);
            return RWY_EXIT_USAGE;
        }
    if (s.n == 0) {
        rwy_error(cmd, "%s: no rows", argc - first == 1 ? argv[first] : "the files");
        rwy_samples_free(&s);
        return RWY_EXIT_USAGE;
    }
    if (o.validation && !s.ideal) {
        rwy_error(cmd, "--validation: %s is not an --ideal sweep (its header "
                  "lacks ideal=true); the closed form holds without delays at "
                  "P_A = 1", argv[first]);
        rwy_samples_free(&s);
        return RWY_EXIT_USAGE;
    }

    /* regular bins for surfaces; counts by default each its own */
    if (s.counts && !o.bin_given)
        o.bin = 1;
    size_t ne;
    double *edges = NULL;
    rwy_cells surf = { 0 }, curves = { 0 };
    rwy_slopes slopes = { 0 };
    int status = RWY_EXIT_FAIL;
    char prov[256];
    if (rwy_analyze_edges(&s, o.bin, &edges, &ne) != 0)
        goto out;
    if (s.counts)
        snprintf(prov, sizeof prov, "%zu rows from %d file%s, bin %g aircraft, at least "
                 "%llu per cell, axes=counts hold=km", s.n, s.files,
                 s.files == 1 ? "" : "s", o.bin, (unsigned long long)o.min_count);
    else
        snprintf(prov, sizeof prov, "%zu rows from %d file%s, bin %g /h, at least "
                 "%llu per cell, tsep %g", s.n, s.files, s.files == 1 ? "" : "s",
                 o.bin, (unsigned long long)o.min_count, s.tsep);
    bool need_surf = o.outdir || o.validation || o.table == T_SURFACES;
    bool need_curves = o.outdir || o.table != T_SURFACES;
    if ((need_surf && rwy_analyze_cells(&s, edges, ne, o.bin, o.min_count, &surf,
                                        err, sizeof err) != 0) ||
        (need_curves && rwy_analyze_cells(&s, o.bands, o.n_bands, o.bin,
                                          o.min_count, &curves, err,
                                          sizeof err) != 0) ||
        (need_curves && rwy_analyze_slopes(&curves, &slopes, err, sizeof err) != 0)) {
        rwy_error(cmd, "%s", err);
        goto out;
    }

    char summary[256] = "";
    if (o.validation) {
        double rms, max;
        rwy_analyze_validation(&surf, &rms, &max);
        snprintf(summary, sizeof summary, "rms=%.3f max=%.3f (aircraft per hour, "
                 "simulated minus closed form over %zu cells)", rms, max, surf.n);
        printf("%s\n", summary);
        fflush(stdout);
    }
    status = RWY_EXIT_OK;
    if (o.outdir) {
        struct { const char *name; const rwy_cells *c; const rwy_slopes *s; bool on; } t[] = {
            { "surfaces.csv", &surf, NULL, true },
            { "curves.csv", &curves, NULL, true },
            { "slope.csv", NULL, &slopes, true },
            { "validation.csv", &surf, NULL, o.validation },
        };
        for (size_t i = 0; status == RWY_EXIT_OK && i < 4; i++) {
            if (!t[i].on)
                continue;
            char *p = join_path(o.outdir, t[i].name);
            status = p ? write_table(cmd, p, t[i].name, prov, t[i].c, t[i].s,
                                     i == 3 ? summary : NULL)
                       : RWY_EXIT_FAIL;
            free(p);
        }
    } else if (o.validation) {
        if (o.output)
            status = write_table(cmd, o.output, "validation", prov, &surf, NULL,
                                 summary);
    } else {
        const rwy_cells *c = o.table == T_SURFACES ? &surf : &curves;
        status = write_table(cmd, o.output, table_names[o.table], prov, c,
                             o.table == T_SLOPE ? &slopes : NULL, NULL);
    }
out:
    free(edges);
    rwy_cells_free(&surf);
    rwy_cells_free(&curves);
    rwy_slopes_free(&slopes);
    rwy_samples_free(&s);
    return status;
}
