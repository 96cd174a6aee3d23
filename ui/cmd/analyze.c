/* analyze.c: `rwycap analyze`, the tables behind the figures. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../../src/analyze.h"
#include "../../src/sweep_csv.h"
#include "../../src/tables.h"
#include "../../src/theory.h"
#include "../cli/outfile.h"
#include "../commands.h"

typedef enum table_kind { T_SURFACES, T_CURVES, T_SLOPE } table_kind;
static const char *const table_names[] = { "surfaces", "curves", "slope", NULL };

typedef struct analyze_opts {
    table_kind table;
    bool validation;
    const char *output, *outdir;
    double bin;
    double bands[64];
    size_t n_bands;
    uint64_t min_count;
} analyze_opts;

static const char synopsis[] =
    "Reads sweep CSVs (rwycap sweep) and writes the tables the figures are\n"
    "drawn from, as CSV: per mode and P_A, each cell's sample count, mean,\n"
    "standard deviation and 95% confidence half-width of every metric.";

static const rwy_opt analyze_options[] = {
    { .name = "table", .kind = RWY_OPT_ENUM, RWY_AT(analyze_opts, table),
      .words = table_names,
      .help = "surfaces: metrics binned in (beta_SI, beta_DW); curves: against "
              "beta_DW in beta_SI bands; slope: exponential fits of holding "
              "against beta_DW per band" },
    { .name = "validation", .kind = RWY_OPT_FLAG, RWY_AT(analyze_opts, validation),
      .help = "compare an --ideal sweep's binned throughput with the closed "
              "form; prints rms= and max= in aircraft per hour" },
    RWY_OPT_OUTPUT(analyze_opts, output, "the table"),
    { .name = "outdir", .kind = RWY_OPT_PATH, RWY_AT(analyze_opts, outdir),
      .arg = "DIR", .io = RWY_IO_FILE_ONLY,
      .help = "write every table into DIR, made if missing (surfaces.csv, "
              "curves.csv, slope.csv, and validation.csv with --validation)" },
    { .name = "bin", .kind = RWY_OPT_REAL, RWY_AT(analyze_opts, bin), .arg = "W",
      .range = { 0, 1000, true, false }, .def = "2 /h, 1 aircraft",
      .help = "bin width in beta, per hour, or in aircraft for an atc sweep" },
    { .name = "bands", .kind = RWY_OPT_LIST,
      RWY_LIST_AT(analyze_opts, bands, n_bands), .arg = "LIST",
      .range = { 0, INFINITY, false, true }, .min_n = 2, .ascending = true,
      .what = "band edges", .help = "beta_SI band edges for curves and slope" },
    { .name = "min-count", .kind = RWY_OPT_UINT, RWY_AT(analyze_opts, min_count),
      .arg = "N", .min = 1, .max = 1000000000, .def = "1; 5 with --validation",
      .help = "leave out cells with fewer samples" },
};

static void analyze_init(void *opts, rwy_setup *s)
{
    *(analyze_opts *)opts = (analyze_opts){
        .table = T_SURFACES, .bin = 2, .min_count = 1,
        .bands = { 0, 10, 20, 30, 40, 50, 56.25 }, .n_bands = 7 };
}

/* What analyze computed, and what goes into each table's preamble. */
typedef struct tables {
    rwy_cells surf, curves;
    rwy_slopes slopes;
    char prov[400];
    char summary[256];      /* the validation's line, or "" */
} tables;

/* Writes one table into f: its preamble, then cells or slopes. */
static void table_write(FILE *f, const tables *t, const char *what, const rwy_cells *cells,
                        const rwy_slopes *slopes, bool with_summary)
{
    fprintf(f, "# rwycap analyze %s: %s\n", what, t->prov);
    if (with_summary)
        fprintf(f, "# %s\n", t->summary);
    if (slopes)
        rwy_slopes_write(f, slopes);
    else
        rwy_cells_write(f, cells);
}

/* Makes dir and its missing parents (0777 less the umask). */
static int make_dir(const char *dir, char *err, size_t n)
{
    char path[4096];
    if (strlen(dir) >= sizeof path) {
        snprintf(err, n, "%.256s...: the name is too long", dir);
        return -1;
    }
    snprintf(path, sizeof path, "%s", dir);
    for (char *p = path + 1;; p++) {
        if (*p != '/' && *p != '\0')
            continue;
        char c = *p;
        *p = '\0';
        struct stat st;
        if (stat(path, &st) != 0 && mkdir(path, 0777) != 0 && errno != EEXIST) {
            snprintf(err, n, "%.256s: %s", path, strerror(errno));
            return -1;
        }
        if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
            snprintf(err, n, "%.256s: not a directory", path);
            return -1;
        }
        if (c == '\0')
            return 0;
        *p = c;
    }
}

static int write_outdir(const rwy_call *c, const analyze_opts *o, const tables *t)
{
    struct { const char *name; const rwy_cells *c; const rwy_slopes *s; bool on; } w[] = {
        { "surfaces", &t->surf, NULL, true },
        { "curves", &t->curves, NULL, true },
        { "slope", NULL, &t->slopes, true },
        { "validation", &t->surf, NULL, o->validation },
    };
    char err[RWY_ERRLEN], path[4][4096];
    if (make_dir(o->outdir, err, sizeof err) != 0) {
        rwy_error(c->name, "--outdir %s", err);
        return RWY_EXIT_USAGE;
    }
    rwy_outputs out;
    FILE *f[4];
    rwy_outputs_init(&out, c->name);
    for (size_t i = 0; i < 4; i++) {
        snprintf(path[i], sizeof path[i], "%s/%s.csv", o->outdir, w[i].name);
        for (int k = 0; w[i].on && k < c->n_operands; k++)
            if (rwy_same_file(path[i], c->operands[k])) {
                rwy_error(c->name, "--outdir %s: %s is the input %s; an output must "
                          "not replace an input", o->outdir, path[i], c->operands[k]);
                return RWY_EXIT_USAGE;
            }
    }
    for (size_t i = 0; i < 4; i++) {
        if (!w[i].on)
            continue;
        int status = rwy_outputs_open(&out, "--outdir", path[i], &f[i]);
        if (status != RWY_EXIT_OK) {
            rwy_outputs_abort(&out);
            return status;
        }
        table_write(f[i], t, path[i] + strlen(o->outdir) + 1, w[i].c, w[i].s, i == 3);
    }
    return rwy_outputs_commit(&out);
}

static int analyze_exec(const rwy_call *c)
{
    analyze_opts o = *(const analyze_opts *)c->opts;
    if (o.output && o.outdir) {
        rwy_error(c->name, "--outdir: give it or -o, not both");
        return RWY_EXIT_USAGE;
    }
    if (o.validation && !rwy_parsed_given(c->parsed, "min-count"))
        o.min_count = 5;
    rwy_samples s = { .tsep = 64 };
    char err[RWY_ERRLEN];
    for (int i = 0; i < c->n_operands; i++)
        if (rwy_samples_read(&s, c->operands[i], err, sizeof err) != 0) {
            rwy_error(c->name, "%s", err);
            rwy_samples_free(&s);
            return RWY_EXIT_USAGE;
        }
    if (s.n == 0) {
        rwy_error(c->name, "%s: no rows", c->n_operands == 1 ? c->operands[0] : "the files");
        rwy_samples_free(&s);
        return RWY_EXIT_USAGE;
    }
    if (o.validation && !s.ideal) {
        rwy_error(c->name, "--validation: %s is not an --ideal sweep (its header "
                  "lacks ideal=true); the closed form holds without delays at "
                  "P_A = 1", c->operands[0]);
        rwy_samples_free(&s);
        return RWY_EXIT_USAGE;
    }
    char tri[160];
    if (o.validation && !s.counts && rwy_params_pairs(&s.params) &&
        !rwy_theory_pairs_ok(&s.params, tri, sizeof tri)) {
        rwy_error(c->name, "--validation: %s: its pairs break the triangle inequality the "
                  "closed form needs (%s): there is nothing to validate against",
                  c->operands[0], tri);
        rwy_samples_free(&s);
        return RWY_EXIT_USAGE;
    }
    /* regular bins for surfaces; counts by default each its own */
    if (s.counts && !rwy_parsed_given(c->parsed, "bin"))
        o.bin = 1;
    size_t ne;
    double *edges = NULL;
    tables t = { 0 };
    int status = RWY_EXIT_FAIL;
    int erc = rwy_analyze_edges(&s, o.bin, &edges, &ne);
    if (erc != 0) {
        if (erc == RWY_EINVAL)
            rwy_error(c->name, "--bin: %g gives more than %g bins along beta_SI; a wider "
                      "bin", o.bin, RWY_ANALYZE_MAX_BINS);
        else
            rwy_error(c->name, "out of memory");
        status = rwy_exit_of(erc);
        goto out;
    }
    const char *plural = s.files == 1 ? "" : "s";
    if (s.counts)
        snprintf(t.prov, sizeof t.prov, "%zu rows from %d file%s, bin %g aircraft, at "
                 "least %llu per cell, axes=counts hold=km", s.n, s.files, plural, o.bin,
                 (unsigned long long)o.min_count);
    else
        snprintf(t.prov, sizeof t.prov, "%zu rows from %d file%s, bin %g /h, at least "
                 "%llu per cell, tsep %g%s%s", s.n, s.files, plural, o.bin,
                 (unsigned long long)o.min_count, s.tsep,
                 s.steady ? " hold=steady (entering after the warmup; see ss_hold_s)" : "",
                 s.pairs ? " pairs=fleet (theory with the pairs' separations of the sweep's "
                           "header)" : "");
    if (s.pairs && !s.counts) {
        /* the figures' axes: the streams' ceiling */
        size_t used = strlen(t.prov);
        snprintf(t.prov + used, sizeof t.prov - used, " ceiling=%.17g", s.top);
    }
    bool need_surf = o.outdir || o.validation || o.table == T_SURFACES;
    bool need_curves = o.outdir || o.table != T_SURFACES;
    int arc = 0;
    if ((need_surf && (arc = rwy_analyze_cells(&s, edges, ne, o.bin, o.min_count, &t.surf,
                                               err, sizeof err)) != 0) ||
        (need_curves && (arc = rwy_analyze_cells(&s, o.bands, o.n_bands, o.bin, o.min_count,
                                                 &t.curves, err, sizeof err)) != 0) ||
        (need_curves && (arc = rwy_analyze_slopes(&t.curves, &t.slopes, err,
                                                  sizeof err)) != 0)) {
        rwy_error(c->name, "%s", err);
        status = rwy_exit_of(arc);
        goto out;
    }
    if (o.validation && t.surf.n == 0) {
        rwy_error(c->name, "--validation: no cell holds %llu samples; sweep more or "
                  "lower --min-count", (unsigned long long)o.min_count);
        status = RWY_EXIT_USAGE;
        goto out;
    }
    if (o.validation) {
        double rms, max;
        rwy_analyze_validation(&t.surf, &rms, &max);
        snprintf(t.summary, sizeof t.summary, "rms=%.3f max=%.3f (aircraft per hour, "
                 "simulated minus closed form over %zu cells)", rms, max, t.surf.n);
        printf("%s\n", t.summary);
        fflush(stdout);
    }
    if (o.outdir) {
        status = write_outdir(c, &o, &t);
    } else if (!o.validation || o.output) {
        const char *name = o.validation ? "validation" : table_names[o.table];
        rwy_outputs out;
        FILE *f;
        rwy_outputs_init(&out, c->name);
        status = rwy_outputs_open(&out, "-o", o.output, &f);
        if (status == RWY_EXIT_OK) {
            bool slope = !o.validation && o.table == T_SLOPE;
            table_write(f, &t, name, o.table == T_CURVES && !o.validation ? &t.curves
                                                                          : &t.surf,
                        slope ? &t.slopes : NULL, o.validation);
            status = rwy_outputs_commit(&out);
        }
    } else {
        status = RWY_EXIT_OK;
    }
out:
    free(edges);
    rwy_cells_free(&t.surf);
    rwy_cells_free(&t.curves);
    rwy_slopes_free(&t.slopes);
    rwy_samples_free(&s);
    return status;
}

const rwy_cmd rwy_cmd_analyze_entry = {
    .name = "analyze", .exec = analyze_exec,
    .summary = "tables from sweeps: surfaces, curves, slopes, validation",
    .synopsis = synopsis, RWY_CMD_OPTIONS(analyze_options, analyze_opts, analyze_init),
    .operands = "SWEEP.csv...", .operands_noun = "sweep CSV", .min_operands = 1,
    .max_operands = -1,
};
