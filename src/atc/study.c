/* study.c: the case study's units, their CSV text, and their run in
 * order on the parallel map. */
#include "study.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../csv.h"
#include "../parallel.h"
#include "../sweep_csv.h"
#include "fleet.h"

uint64_t atc_study_units(const atc_study_opts *o)
{
    return (uint64_t)o->n_si * o->n_dw * o->reps;
}

void atc_study_write_head(FILE *f, const atc_study *s, const char *model,
                          const char *source)
{
    const atc_study_opts *o = &s->o;
    const atc_aug_opts *a = &o->aug;
    fprintf(f, "# rwycap atc sweep: %zu count pairs x %llu reps x %zu P_A, model %s, "
            "references %s and %s of %s\n", o->n_si * o->n_dw, (unsigned long long)o->reps,
            o->n_pa, model, s->ref_si ? s->ref_si->id : "-", s->ref_dw ? s->ref_dw->id : "-",
            source);
    /* what the model is, not only its name: --resume refuses another */
    fprintf(f, "# model: %016llx\n", (unsigned long long)atc_model_digest(s->m));
    fprintf(f, "# params: seed=%llu window=%g min_gap=%g link=%s tick=%g mu_on=%g "
            "latency=%g tau_msg=%g replan=%g sep=%g final=%g immediate=%g expansions=%zu "
            "plan_seconds=%g\n",
            (unsigned long long)o->seed, a->window, a->min_gap,
            a->link == ATC_LINK_MARKOV ? "markov" : "bernoulli", a->tick, a->mu_on,
            a->latency, a->tau_msg, a->replan, a->sep, a->eval.final_km, a->eval.immediate_km,
            a->eval.plan.max_expansions, a->eval.plan.time_budget_s);
    /* every count and P_A, so that --resume sees a sweep of other ones */
    fputs("# units:", f);
    const char *what[3] = { " si=", " dw=", " pa=" };
    for (int k = 0; k < 3; k++) {
        size_t n = k == 0 ? o->n_si : k == 1 ? o->n_dw : o->n_pa;
        fputs(what[k], f);
        for (size_t i = 0; i < n; i++) {
            if (k < 2)
                fprintf(f, "%s%zu", i ? "," : "", k == 0 ? o->si[i] : o->dw[i]);
            else
                fprintf(f, "%s%.17g", i ? "," : "", o->pa[i]);
        }
    }
    fputc('\n', f);
    fputs(ATC_SWEEP_COLUMNS "\n", f);
}

/* A number field after its comma; %.10g keeps the files as they were. */
static void put(FILE *f, double v)
{
    fputc(',', f);
    rwy_csv_num(f, v, 10);
}

static void flight_rows(FILE *f, size_t point, size_t rep, double pa,
                        const atc_aug_result *r)
{
    for (size_t i = 0; i < r->n; i++) {
        const atc_aug_flight *x = &r->flight[i];
        fprintf(f, "%zu,%zu,%g,%s,%s", point, rep, pa, x->id, x->stream == ATC_SI ? "SI" : "DW");
        put(f, x->entry);
        put(f, x->delivered);
        fprintf(f, ",%d", x->landed);
        put(f, x->landing);
        put(f, x->length);
        put(f, x->holding);
        fprintf(f, ",%zu,%zu\n", x->advisories, x->expansions);
    }
}

/* What names a row: sample,rep,count_si,count_dw,beta_si,beta_dw,mode,pa. */
static void row_key(FILE *f, const atc_study_opts *o, size_t point, size_t rep, size_t nsi,
                    size_t ndw, double pa)
{
    fprintf(f, "%zu,%zu,%zu,%zu", point, rep, nsi, ndw);
    put(f, 3600.0 * (double)nsi / o->aug.window);
    put(f, 3600.0 * (double)ndw / o->aug.window);
    fprintf(f, ",%s,%g", o->voice ? "voice" : "datalink", pa);
}

static void row(FILE *f, const atc_study_opts *o, size_t point, size_t rep, size_t nsi,
                size_t ndw, const atc_aug_opts *a, const atc_aug_result *r)
{
    row_key(f, o, point, rep, nsi, ndw, a->pa);
    put(f, r->throughput);
    put(f, r->immediate_fraction);
    put(f, r->holding);
    fprintf(f, ",%zu,%zu,%zu,%zu,%zu", r->landed_si, ndw, r->landed_dw, ndw - r->landed_dw,
            r->immediate);
    put(f, r->delay);
    fprintf(f, ",%zu", r->close);
    put(f, r->min_interval);
    fprintf(f, ",%zu\n", r->los);
}

int atc_study_row_verify(void *ctx, uint64_t index, const char *line, char *why, size_t n)
{
    const atc_study_opts *o = &((const atc_study *)ctx)->o;
    uint64_t u = index / o->n_pa;
    size_t point = (size_t)(u / o->reps), rep = (size_t)(u % o->reps);
    char key[256];
    FILE *f = fmemopen(key, sizeof key, "w");
    if (!f)
        return rwy_fail(why, n, RWY_ENOMEM, "out of memory");
    row_key(f, o, point, rep, o->si[point / o->n_dw], o->dw[point % o->n_dw],
            o->pa[index % o->n_pa]);
    fputc(',', f);
    bool bad = fclose(f) != 0;
    size_t klen = strlen(key), fields = 1;
    for (const char *c = line; *c && *c != '\n'; c++)
        fields += *c == ',';
    if (bad || strncmp(line, key, klen) != 0)
        return rwy_fail(why, n, RWY_EINPUT, "'%.*s', where this sweep's row %llu begins '%.*s'",
                        (int)strcspn(line, "\n"), line, (unsigned long long)index,
                        (int)klen - 1, key);
    if (fields != ATC_SWEEP_NCOLUMNS)
        return rwy_fail(why, n, RWY_EINPUT, "%zu fields, an atc sweep row has %d", fields,
                        ATC_SWEEP_NCOLUMNS);
    /* the measures: numbers (empty where undefined) as this program
     * writes them, the counts whole and not negative (columns 12-16, 18
     * and 20, from 1) */
    const char *c = line + klen;
    double val[ATC_SWEEP_NCOLUMNS + 1];
    for (int col = 9; col <= ATC_SWEEP_NCOLUMNS; col++) {
        size_t len = strcspn(c, ",\n");
        char v[64], again[64] = "";
        double x = NAN;
        bool count = (col >= 12 && col <= 16) || col == 18 || col == 20;
        snprintf(v, sizeof v, "%.*s", (int)(len < sizeof v ? len : sizeof v - 1), c);
        if (len >= sizeof v || (len == 0 && count) ||
            (len > 0 && (rwy_parse_double(v, &x) != 0 || !isfinite(x) ||
                         (count && (x < 0 || x > 1e15 || x != floor(x))))))
            return rwy_fail(why, n, RWY_EINPUT, "column %d: '%s' is not %s", col, v,
                            count ? "a count" : "a number");
        if (len > 0) {
            FILE *g = fmemopen(again, sizeof again - 1, "w");
            if (!g)
                return rwy_fail(why, n, RWY_ENOMEM, "out of memory");
            if (count)
                fprintf(g, "%.0f", x);
            else
                rwy_csv_num(g, x, 10);
            fclose(g);
            if (strcmp(again, v) != 0)
                return rwy_fail(why, n, RWY_EINPUT, "column %d: '%s', where this program "
                                "writes '%s' (an edited row)", col, v, again);
        }
        val[col] = x;
        c += len + (c[len] == ',');
    }
    /* the counts as the row's pair makes them: straight-in landed of
     * count_si, downwind of count_dw, merged and unmerged making the
     * downwind ones, the immediate among the merged */
    size_t nsi = o->si[point / o->n_dw], ndw = o->dw[point % o->n_dw];
    if (val[12] > (double)nsi || val[13] != (double)ndw || val[14] + val[15] != val[13] ||
        val[16] > val[14])
        return rwy_fail(why, n, RWY_EINPUT, "its counts do not add up (%.0f of %zu "
                        "straight-in landed; %.0f downwind of %zu, %.0f merged + %.0f "
                        "unmerged, %.0f immediate)", val[12], nsi, val[13], ndw, val[14],
                        val[15], val[16]);
    return 0;
}

void atc_study_unit_free(atc_study_unit *r)
{
    free(r->rows);
    free(r->flights);
    atc_tracks_free(&r->flown);
    *r = (atc_study_unit){ 0 };
}

/* Rows k0 .. k1 - 1 (P_A indices) of unit u, planned through cache
 * (NULL: each row its own). */
static int unit_run(const atc_study *s, atc_fleet_cache *cache, uint64_t u, size_t k0,
                    size_t k1, atc_study_unit *out, char *err, size_t errlen)
{
    const atc_study_opts *o = &s->o;
    *out = (atc_study_unit){ 0 };
    size_t point = u / o->reps, rep = u % o->reps;
    size_t nsi = o->si[point / o->n_dw], ndw = o->dw[point % o->n_dw];
    size_t len = 0, flen = 0;
    FILE *f = open_memstream(&out->rows, &len);
    FILE *ff = o->flights ? open_memstream(&out->flights, &flen) : NULL;
    int rc = f && (ff || !o->flights) ? RWY_OK
                                      : rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    for (size_t k = k0; rc == RWY_OK && k < k1; k++) {
        atc_aug_opts a = o->aug;
        a.n_si = nsi;
        a.n_dw = ndw;
        a.pa = o->pa[k];
        atc_aug_result r;
        rc = cache ? atc_aug_run_cached(cache, s->L, s->m, s->ref_si, s->ref_dw, &a, o->seed,
                                        point * o->reps + rep, &r, err, errlen)
                   : atc_aug_run(s->L, s->m, s->ref_si, s->ref_dw, &a, o->seed,
                                 point * o->reps + rep, &r, err, errlen);
        if (rc != RWY_OK)
            break;
        if (ff)
            flight_rows(ff, point, rep, a.pa, &r);
        if (o->flown) {
            atc_tracks_free(&out->flown);
            out->flown = r.flown;
            r.flown = (atc_tracks){ 0 };
        }
        row(f, o, point, rep, nsi, ndw, &a, &r);
        out->n_flights += r.n;
        out->unmerged += r.n - r.landed_si - r.landed_dw;
        atc_aug_free(&r);
    }
    /* the texts are complete only once their streams are closed */
    bool bad = (f && fclose(f) != 0) | (ff && fclose(ff) != 0);
    if (rc == RWY_OK && bad)
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    if (rc != RWY_OK)
        atc_study_unit_free(out);
    return rc;
}

int atc_study_unit_run(const atc_study *s, uint64_t u, atc_study_unit *out, char *err,
                       size_t errlen)
{
    return unit_run(s, NULL, u, 0, s->o.n_pa, out, err, errlen);
}

/* ---- every unit, in order -------------------------------------------------- */

typedef struct study_job {
    const atc_study *s;
    uint64_t first;
    atc_study_emit emit;
    void *ctx;
} study_job;

/* Each worker plans through its own caches, kept over its units: a
 * stream's first flights search alike in every row. */
static int job_state_new(void *ctx, void **state, char *err, size_t errlen)
{
    const study_job *j = ctx;
    atc_fleet_cache *c = malloc(sizeof *c);
    if (!c)
        return rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
    int rc = atc_fleet_cache_init(c, j->s->m, j->s->o.aug.eval.no_cache ? 0 : ATC_CACHE_ALL);
    if (rc != 0) {
        atc_fleet_cache_free(c);
        free(c);
        return rwy_fail(err, errlen, rc, "out of memory");
    }
    *state = c;
    return 0;
}

static void job_state_free(void *ctx, void *state)
{
    atc_fleet_cache_free(state);
    free(state);
}

static int job_run(void *ctx, void *state, uint64_t u, void *result, char *err,
                   size_t errlen)
{
    /* a row at a time: a unit's P_A rows of a dense pair on one thread
     * would leave the other idle at a sweep's end */
    const study_job *j = ctx;
    uint64_t row = j->first + u;
    size_t k = (size_t)(row % j->s->o.n_pa);
    return unit_run(j->s, state, row / j->s->o.n_pa, k, k + 1, result, err, errlen);
}

static void job_discard(void *ctx, void *result)
{
    atc_study_unit_free(result);
}

static int job_emit(void *ctx, uint64_t u, const void *result)
{
    const study_job *j = ctx;
    /* delivered, the unit is ours (parallel.h): lent to emit, then freed */
    atc_study_unit *r = (atc_study_unit *)result;
    int rc = j->emit(j->ctx, j->first + u, r);
    atc_study_unit_free(r);
    return rc;
}

int atc_study_run(const atc_study *s, uint64_t first, unsigned threads,
                  volatile sig_atomic_t *stop, atc_study_emit emit, void *ctx, char *err,
                  size_t errlen)
{
    study_job j = { .s = s, .first = first, .emit = emit, .ctx = ctx };
    uint64_t n = atc_study_units(&s->o) * s->o.n_pa;
    rwy_par_spec spec = { .n = first < n ? n - first : 0, .threads = threads,
                          .result_size = sizeof(atc_study_unit), .ctx = &j,
                          .run = job_run, .state_new = job_state_new,
                          .state_free = job_state_free, .discard = job_discard, .stop = stop };
    return rwy_par_map(&spec, job_emit, &j, err, errlen);
}

int atc_study_write_flown(FILE *f, const atc_study *s, const atc_tracks *flown,
                          const atc_runway *runway)
{
    /* a flight without a plan has no points, so no rows */
    fprintf(f, "# rwycap atc sweep: the flown tracks of %zu straight-in and %zu "
            "downwind aircraft at P_A %g, seed %llu\n", s->o.si[0], s->o.dw[0], s->o.pa[0],
            (unsigned long long)s->o.seed);
    return atc_tracks_write_runways(f, flown, runway, 1);
}
