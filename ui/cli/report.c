/* report.c: run reports and traces. */
#include "report.h"

#include <math.h>
#include <string.h>

#include "../../src/csv.h"
#include "../../src/pairs.h"
#include "../../src/theory.h"

/* A scenario key as a JSON/CSV name: lambda-si -> lambda_si. */
static void key_ident(const char *name, char *buf, size_t n)
{
    snprintf(buf, n, "%s", name);
    for (char *c = buf; *c; c++)
        if (*c == '-')
            *c = '_';
}

static void num(FILE *f, double x, const char *nan_text)
{
    char buf[40];
    if (!isfinite(x)) {
        fputs(nan_text, f);
        return;
    }
    rwy_format_double(x, buf, sizeof buf);
    fputs(buf, f);
}

/* ---- who lands -------------------------------------------------------------- */

/* Each stream's pairs as the reports give them: its rate and mean
 * separation, and what it lands (its fleet, its reference class, or the
 * paper's one class). */
typedef struct streams {
    rwy_pairs q;
    bool fleet;                  /* either stream has one: classes apply */
    double beta[2], sep[2];
    char what[2][RWY_KEY_TEXT];  /* "large=0.7;heavy=0.3", "large", "none" */
    bool reference[2];           /* all of the table's reference class */
} streams;

static void streams_of(const rwy_params *p, streams *st)
{
    memset(st, 0, sizeof *st);
    (void)rwy_pairs_init(&st->q, p);   /* the parameters were checked */
    st->fleet = rwy_params_any_fleet(p);
    const double lambda[2] = { p->lambda_si, p->lambda_dw };
    static const char *const keys[2] = { "fleet-si", "fleet-dw" };
    for (int k = 0; k < 2; k++) {
        st->sep[k] = rwy_params_sep_mean_stream(p, k == 1);
        st->beta[k] = rwy_beta_from_lambda(lambda[k], st->sep[k]);
        st->reference[k] = st->fleet && !st->q.drawn[k];
        if (st->reference[k])
            snprintf(st->what[k], sizeof st->what[k], "%s", p->wake.names[st->q.only[k]]);
        else
            rwy_param_key_format(p, rwy_param_key_find(keys[k]), st->what[k],
                                 sizeof st->what[k]);
    }
}

/* The table's name as a report says it. */
static const char *table_name(const rwy_wake *w)
{
    return memcmp(w, &rwy_wake_paper, sizeof *w) == 0       ? "of the paper"
           : memcmp(w, &rwy_wake_icao, sizeof *w) == 0      ? "ICAO Doc 4444"
           : memcmp(w, &rwy_wake_recat_eu, sizeof *w) == 0  ? "RECAT-EU"
                                                            : "of the scenario";
}

/* beta_max and the throughput bound, the pairs' chain solved once */
static void closed_forms(const rwy_params *p, double *bmax, double *bound)
{
    *bmax = rwy_theory_beta_max_params(p);
    if (!rwy_params_pairs(p))
        *bound = rwy_theory_throughput_params(p);
    else
        *bound = isnan(*bmax) ? NAN : fmin(*bmax, rwy_theory_demand_params(p));
}

/* ---- JSON ---------------------------------------------------------------- */

/* A stat's four figures: as a JSON object, or as CSV fields after a
 * comma each; undefined ones null, or empty. */
static void stat_fields(FILE *f, const rwy_stat *st, bool json)
{
    static const char *const lead[2][4] = {
        { ",", ",", ",", "," },
        { "{\"mean\": ", ", \"sd\": ", ", \"ci95\": ", ", \"n\": " },
    };
    const double v[3] = { st->mean, st->sd, st->ci95 };
    for (int i = 0; i < 3; i++) {
        fputs(lead[json][i], f);
        num(f, v[i], json ? "null" : "");
    }
    fprintf(f, "%s%llu%s", lead[json][3], (unsigned long long)st->n, json ? "}" : "");
}

static void json_stat_value(FILE *f, const rwy_stat *st)
{
    stat_fields(f, st, true);
}

static void json_stat(FILE *f, const char *name, const rwy_stat *st)
{
    fprintf(f, "  \"%s\": ", name);
    json_stat_value(f, st);
    fputs(",\n", f);
}

static void json_params(FILE *f, const rwy_setup *s, const streams *st)
{
    const rwy_params *p = &s->p;
    char id[48], val[RWY_KEY_TEXT];
    fputs("{\n  \"params\": {", f);
    for (size_t k = 0; k < rwy_n_param_keys; k++) {
        key_ident(rwy_param_keys[k].name, id, sizeof id);
        rwy_param_key_format(p, (int)k, val, sizeof val);
        if (rwy_param_keys[k].kind != RWY_KEY_REAL)
            fprintf(f, "\"%s\": \"%s\", ", id, val);
        else
            fprintf(f, "\"%s\": %s, ", id, val);
    }
    fputs("\"beta_si\": ", f);
    num(f, st->beta[0], "null");
    fputs(", \"beta_dw\": ", f);
    num(f, st->beta[1], "null");
    fprintf(f, ", \"ideal\": %s, \"seed\": %llu, \"engine\": \"%s\"},\n",
            p->ideal ? "true" : "false", (unsigned long long)s->seed,
            rwy_engine_kind_name(s->engine));
}

/* "streams": each one's fleet, rate and mean separation, its throughput and
 * delay per landing; the downwind one's immediate turns and holding. */
static void json_streams(FILE *f, const streams *st, const rwy_batch *b)
{
    static const char *const names[2] = { "straight_in", "downwind" };
    fputs("  \"streams\": {", f);
    for (int k = 0; k < 2; k++) {
        fprintf(f, "%s\n    \"%s\": {\"fleet\": \"%s\", \"reference_class\": %s, \"beta\": ",
                k ? "," : "", names[k], st->what[k], st->reference[k] ? "true" : "false");
        num(f, st->beta[k], "null");
        fputs(", \"sep_mean_s\": ", f);
        num(f, st->sep[k], "null");
        fputs(", \"throughput\": ", f);
        json_stat_value(f, &b->s_thr[k]);
        if (k == 1) {
            fputs(", \"immediate_fraction\": ", f);
            json_stat_value(f, &b->immediate);
            fputs(", \"mean_hold_s\": ", f);
            json_stat_value(f, &b->hold);
        }
        fputs(", \"delay_s\": ", f);
        json_stat_value(f, &b->s_delay[k]);
        fputs("}", f);
    }
    fputs("\n  },\n", f);
}

/* "classes": with a fleet, each class that lands. */
static void json_classes(FILE *f, const rwy_params *p, const streams *st, const rwy_batch *b)
{
    fputs("  \"classes\": {", f);
    bool first = true;
    for (int c = 0; c < st->q.n; c++) {
        if (!rwy_pairs_used(&st->q, c))
            continue;
        fprintf(f, "%s\n    \"%s\": {\"approach_kt\": ", first ? "" : ",", p->wake.names[c]);
        num(f, st->q.kt[c], "null");
        fprintf(f, ", \"n_straight_in\": %llu, \"n_merged\": %llu, \"n_downwind\": %llu, "
                   "\"throughput\": ",
                (unsigned long long)b->c_si[c], (unsigned long long)b->c_merged[c],
                (unsigned long long)b->c_dw[c]);
        json_stat_value(f, &b->c_thr[c]);
        fputs(", \"immediate_fraction\": ", f);
        json_stat_value(f, &b->c_imm[c]);
        fputs(", \"mean_hold_s\": ", f);
        json_stat_value(f, &b->c_hold[c]);
        fputs(", \"delay_s\": ", f);
        json_stat_value(f, &b->c_delay[c]);
        fputs("}", f);
        first = false;
    }
    fputs("\n  },\n", f);
}

static void json_steady(FILE *f, const rwy_params *p, const rwy_batch *b)
{
    /* steady state: the verdict at the top, the figures beside it */
    fprintf(f, ",\n  \"stable\": %s,\n  \"steady\": {\"warmup_s\": %.10g, \"drain\": %s,\n",
            b->stable ? "true" : "false", p->warmup, p->drain ? "true" : "false");
    const struct { const char *name; const rwy_stat *st; } ss[] = {
        { "mean_hold_s", &b->ss_hold }, { "hold_p50_s", &b->ss_p50 },
        { "hold_p90_s", &b->ss_p90 }, { "hold_p95_s", &b->ss_p95 },
        { "hold_max_s", &b->ss_max }, { "hold_growth_s", &b->ss_growth },
    };
    for (size_t i = 0; i < sizeof ss / sizeof ss[0]; i++) {
        fputs("  ", f);
        json_stat(f, ss[i].name, ss[i].st);
    }
    fputs("    \"first_half_hold_s\": ", f);
    num(f, b->ss_first, "null");
    fprintf(f, ", \"undrained\": %llu, \"stuck\": %llu, \"intervals\": \"%s\"",
            (unsigned long long)b->ss_undrained, (unsigned long long)b->ss_stuck,
            b->ss_batched ? "batch means" : "replications");
    fputs("}", f);
}

static void json_write(FILE *f, const rwy_setup *s, const rwy_batch *b)
{
    const rwy_params *p = &s->p;
    streams st;
    streams_of(p, &st);
    json_params(f, s, &st);
    fprintf(f, "  \"reps\": %llu,\n", (unsigned long long)b->reps);
    json_stat(f, "throughput", &b->throughput);
    json_stat(f, "immediate_fraction", &b->immediate);
    json_stat(f, "mean_hold_s", &b->hold);
    json_stat(f, "delay_s", &b->delay);
    json_streams(f, &st, b);
    if (st.fleet)
        json_classes(f, p, &st, b);
    fprintf(f, "  \"n_straight_in\": %llu,\n  \"n_downwind\": %llu,\n"
               "  \"n_merged\": %llu,\n  \"n_unmerged\": %llu,\n"
               "  \"n_immediate\": %llu,\n",
            (unsigned long long)b->n_si, (unsigned long long)b->n_downwind,
            (unsigned long long)b->n_merged,
            (unsigned long long)b->n_open,
            (unsigned long long)b->n_immediate);
    double bmax, bound;
    closed_forms(p, &bmax, &bound);
    fputs("  \"theory\": {\"beta_max\": ", f);
    num(f, bmax, "null");
    fputs(", \"throughput_bound\": ", f);
    num(f, bound, "null");
    fputs(", \"si_saturated\": ", f);
    num(f, rwy_theory_si_saturated(p), "null");
    fputs(", \"sep_mean_s\": ", f);
    num(f, rwy_params_sep_mean(p), "null");
    fputs("}", f);
    if (b->steady)
        json_steady(f, p, b);
    fputs("\n}\n", f);
}

/* ---- CSV ----------------------------------------------------------------- */

static void csv_stat_head(FILE *f, const char *prefix, const char *name)
{
    fprintf(f, ",%s%s_mean,%s%s_sd,%s%s_ci95,%s%s_n", prefix, name, prefix, name, prefix, name,
            prefix, name);
}

static void csv_stat(FILE *f, const rwy_stat *st)
{
    stat_fields(f, st, false);
}

static const char *const stat_names[] = { "throughput", "immediate_fraction",
                                          "mean_hold_s" };

/* Beyond the paper's model, after its columns: the streams' and (with a
 * fleet) the classes' figures, header (head) or values. */
static void csv_parts(FILE *f, const rwy_params *p, const streams *st, const rwy_batch *b,
                      bool head)
{
    static const char *const pre[2] = { "si_", "dw_" };
    if (head)
        csv_stat_head(f, "", "delay_s");
    else
        csv_stat(f, &b->delay);
    for (int k = 0; k < 2; k++) {
        if (head) {
            csv_stat_head(f, pre[k], "throughput");
            csv_stat_head(f, pre[k], "delay_s");
        } else {
            csv_stat(f, &b->s_thr[k]);
            csv_stat(f, &b->s_delay[k]);
        }
    }
    for (int c = 0; st->fleet && c < st->q.n; c++) {
        if (!rwy_pairs_used(&st->q, c))
            continue;
        char pfx[RWY_CLASS_NAME + 8];
        snprintf(pfx, sizeof pfx, "class_%s_", p->wake.names[c]);
        const rwy_stat *v[4] = { &b->c_thr[c], &b->c_imm[c], &b->c_hold[c], &b->c_delay[c] };
        static const char *const what[4] = { "throughput", "immediate_fraction", "mean_hold_s",
                                             "delay_s" };
        for (int i = 0; i < 4; i++) {
            if (head)
                csv_stat_head(f, pfx, what[i]);
            else
                csv_stat(f, v[i]);
        }
    }
}

static void csv_write(FILE *f, const rwy_setup *s, const rwy_batch *b)
{
    const rwy_params *p = &s->p;
    streams st;
    streams_of(p, &st);
    bool parts = rwy_params_extended(p);
    char id[48], val[RWY_KEY_TEXT];
    /* an extension's key only when set: the paper's columns as they were */
    for (size_t k = 0; k < rwy_n_param_keys; k++) {
        if (!rwy_param_key_listed(p, (int)k))
            continue;
        key_ident(rwy_param_keys[k].name, id, sizeof id);
        fprintf(f, "%s,", id);
    }
    fputs("beta_si,beta_dw,ideal,seed,engine,reps", f);
    for (size_t i = 0; i < 3; i++)
        csv_stat_head(f, "", stat_names[i]);
    fputs(",n_straight_in,n_downwind,n_merged,n_unmerged,n_immediate", f);
    if (parts)
        csv_parts(f, p, &st, b, true);
    fputc('\n', f);

    for (size_t k = 0; k < rwy_n_param_keys; k++) {
        if (!rwy_param_key_listed(p, (int)k))
            continue;
        rwy_param_key_format(p, (int)k, val, sizeof val);
        rwy_csv_text(f, val);
        fputc(',', f);
    }
    num(f, st.beta[0], "");
    fputc(',', f);
    num(f, st.beta[1], "");
    fprintf(f, ",%d,%llu,%s,%llu", p->ideal ? 1 : 0, (unsigned long long)s->seed,
            rwy_engine_kind_name(s->engine), (unsigned long long)b->reps);
    const rwy_stat *v[] = { &b->throughput, &b->immediate, &b->hold };
    for (size_t i = 0; i < 3; i++)
        csv_stat(f, v[i]);
    fprintf(f, ",%llu,%llu,%llu,%llu,%llu", (unsigned long long)b->n_si,
            (unsigned long long)b->n_downwind, (unsigned long long)b->n_merged,
            (unsigned long long)b->n_open,
            (unsigned long long)b->n_immediate);
    if (parts)
        csv_parts(f, p, &st, b, false);
    fputc('\n', f);
}

/* ---- text ---------------------------------------------------------------- */

static void text_stat(FILE *f, const char *label, const rwy_stat *st, int prec)
{
    fprintf(f, "  %-26s", label);
    if (isnan(st->mean)) {
        fprintf(f, " %10s %10s %10s  (undefined in every replication)\n", "-",
                "-", "-");
        return;
    }
    fprintf(f, " %10.*f", prec, st->mean);
    if (isnan(st->sd))
        fprintf(f, " %10s %10s", "-", "-");
    else
        fprintf(f, " %10.*f %10.*f", prec, st->sd, prec, st->ci95);
    fprintf(f, "  n=%llu\n", (unsigned long long)st->n);
}

/* The run's setting: traffic, link, pilot and, beyond the paper, who lands
 * how far apart. */
static void text_head(FILE *f, const rwy_setup *s, const rwy_batch *b, const streams *st)
{
    const rwy_params *p = &s->p;
    bool ext = rwy_params_extended(p);
    fprintf(f, "rwycap run: %llu replication%s of %g s, %s engine, seed %llu\n",
            (unsigned long long)b->reps, b->reps == 1 ? "" : "s", p->horizon,
            rwy_engine_kind_name(s->engine), (unsigned long long)s->seed);
    if (ext)
        /* each stream its own rate and mean separation */
        fprintf(f, "  traffic   SI Lambda %g /h, beta %.2f /h, E[T_sep] %.2f s\n"
                   "            DW Lambda %g /h, beta %.2f /h, E[T_sep] %.2f s; T_base %g s\n",
                p->lambda_si, st->beta[0], st->sep[0], p->lambda_dw, st->beta[1], st->sep[1],
                p->tbase);
    else
        fprintf(f, "  traffic   Lambda_SI %g /h (beta_SI %.2f /h), Lambda_DW %g /h (beta_DW "
                   "%.2f /h), T_sep %g s, T_base %g s\n",
                p->lambda_si, st->beta[0], p->lambda_dw, st->beta[1], p->tsep, p->tbase);
    if (p->mode == RWY_MODE_VOICE)
        fprintf(f, "  link      voice, P_A %g, mu_on %g /s, latency %g s, "
                   "tau_msg TN(%g, %g; [%g, %g]) s\n",
                p->pa, p->mu_on, p->latency, p->tau_mean, p->tau_sd, p->tau_min,
                p->tau_max);
    else
        fprintf(f, "  link      datalink, P_A %g, mu_on %g /s, latency %g s, "
                   "tau_msg 0\n", p->pa, p->mu_on, p->latency);
    fprintf(f, "  pilot     eta Gamma(mean %g s, shape %g), dt %g s%s\n",
            p->pilot_mean, p->pilot_shape, p->dt,
            p->ideal ? "  [ideal: the appendix's setting]" : "");
    if (!ext)
        return;
    char v[RWY_KEY_TEXT], cls[RWY_NCLASS * RWY_CLASS_NAME + 16];
    if (st->fleet) {
        rwy_wake_names(&p->wake, cls, sizeof cls);
        for (int k = 0; k < 2; k++)
            fprintf(f, "  %-9s %s%s\n", k ? "fleet DW" : "fleet SI", st->what[k],
                    st->reference[k] ? " (the table's reference class)" : "");
        fprintf(f, "  wake      table %s (%s)", table_name(&p->wake), cls);
    } else {
        fprintf(f, "  pairs     one class, T_sep %g s at vref %g kt", p->tsep, p->vref);
    }
    rwy_param_key_format(p, rwy_param_key_find("rot"), v, sizeof v);
    if (p->rot.n > 0)
        fprintf(f, "; ROT by class %s s", v);
    else if (p->rot.mean > 0)
        fprintf(f, "; ROT N(%g, %g) s", p->rot.mean, p->rot.sd);
    fputc('\n', f);
    rwy_param_key_format(p, rwy_param_key_find("vapp"), v, sizeof v);
    fprintf(f, "  approach  vref %g kt%s%s; common path %g nm\n", p->vref,
            p->vapp.n ? ", vapp " : "", p->vapp.n ? v : "", p->approach_path);
    fprintf(f, "  wind      headwind %g kt, %s separation", p->headwind,
            p->separation == RWY_SEP_TIME ? "time" : "distance");
    if (st->fleet)
        fprintf(f, "; MRS %g nm", p->mrs);
    fputc('\n', f);
}

/* A cell of the streams' and classes' table: mean +- half-width. */
static void cell(char *buf, size_t n, const rwy_stat *st, int prec)
{
    if (isnan(st->mean))
        snprintf(buf, n, "-");
    else if (isnan(st->ci95))
        snprintf(buf, n, "%.*f", prec, st->mean);
    else
        snprintf(buf, n, "%.*f +- %.*f", prec, st->mean, prec, st->ci95);
}

/* A row of the streams' and classes' table: its label and four cells. */
typedef struct part_row {
    const char *label;
    char cell[4][48];
} part_row;

static void part_fill(part_row *r, const char *label, const rwy_stat *thr, const rwy_stat *imm,
                      const rwy_stat *hold, const rwy_stat *delay)
{
    r->label = label;
    cell(r->cell[0], sizeof r->cell[0], thr, 2);
    cell(r->cell[1], sizeof r->cell[1], imm, 3);
    cell(r->cell[2], sizeof r->cell[2], hold, 1);
    cell(r->cell[3], sizeof r->cell[3], delay, 1);
}

/* Rows under a heading, every column as wide as its widest entry: a
 * column apart by a blank at least, whatever the numbers. */
static void part_table(FILE *f, const char *title, const part_row *r, int n, const int w[5])
{
    static const char *const head[4] = { "throughput [/h]", "immediate", "holding [s]",
                                         "delay [s]" };
    fprintf(f, "\n  %-*s  %-*s  %-*s  %-*s  %s\n", w[0], title, w[1], head[0], w[2], head[1],
            w[3], head[2], head[3]);
    for (int i = 0; i < n; i++)
        fprintf(f, "  %-*s  %-*s  %-*s  %-*s  %s\n", w[0], r[i].label, w[1], r[i].cell[0], w[2],
                r[i].cell[1], w[3], r[i].cell[2], r[i].cell[3]);
}

static void part_widths(const part_row *r, int n, int w[5])
{
    for (int i = 0; i < n; i++) {
        w[0] = (int)fmax(w[0], (double)strlen(r[i].label));
        for (int k = 0; k < 4; k++)
            w[k + 1] = (int)fmax(w[k + 1], (double)strlen(r[i].cell[k]));
    }
}

/* By stream and (with a fleet) by class, each with its 95% half-width. */
static void text_parts(FILE *f, const rwy_params *p, const streams *st, const rwy_batch *b)
{
    rwy_stat none = { .mean = NAN };
    part_row s[3], c[RWY_NCLASS];
    int nc = 0, w[5] = { 11, 15, 9, 11, 9 };   /* the headings' widths */
    part_fill(&s[0], "straight-in", &b->s_thr[0], &none, &none, &b->s_delay[0]);
    part_fill(&s[1], "downwind", &b->s_thr[1], &b->immediate, &b->hold, &b->s_delay[1]);
    part_fill(&s[2], "all", &b->throughput, &b->immediate, &b->hold, &b->delay);
    for (int k = 0; st->fleet && k < st->q.n; k++)
        if (rwy_pairs_used(&st->q, k))
            part_fill(&c[nc++], p->wake.names[k], &b->c_thr[k], &b->c_imm[k], &b->c_hold[k],
                      &b->c_delay[k]);
    part_widths(s, 3, w);
    part_widths(c, nc, w);
    part_table(f, "by stream", s, 3, w);
    if (nc > 0)
        part_table(f, "by class", c, nc, w);
    fprintf(f, "  (immediate and holding: of the downwind aircraft; delay: their holding\n"
               "   per landing, straight-in landings at 0)\n");
}

static void text_closed(FILE *f, const rwy_params *p)
{
    double bmax, bound;
    closed_forms(p, &bmax, &bound);
    if (isfinite(bmax))
        fprintf(f, "  closed form (no delays, P_A = 1): beta_max %.2f /h, "
                   "min(beta_max, beta_SI + beta_DW) %.2f /h\n", bmax, bound);
    else {
        char why[160] = "";
        (void)rwy_theory_pairs_ok(p, why, sizeof why);
        fprintf(f, "  closed form (no delays, P_A = 1): beta_max n/a: these pairs break the "
                   "triangle inequality its argument needs (%s)\n", why);
    }
    if (rwy_params_pairs(p))
        fprintf(f, "  mixed fleet / occupancy: E[separation] %.2f s; saturated straight-in "
                   "3600 / (E + 1/Lambda_SI) = %.2f /h\n",
                rwy_params_sep_mean(p), rwy_theory_si_saturated(p));
}

static void text_steady(FILE *f, const rwy_params *p, const rwy_batch *b)
{
    fprintf(f, "\n  steady state: warmup %g s%s; downwind aircraft entering after it%s\n",
            p->warmup, p->drain ? ", drained (no holding censored)" : "",
            b->ss_batched ? "\n  (one replication: holding and growth intervals from its "
                            "10 batch means by entry time)" : "");
    text_stat(f, "holding [s]", &b->ss_hold, 1);
    text_stat(f, "  p50 [s]", &b->ss_p50, 1);
    text_stat(f, "  p90 [s]", &b->ss_p90, 1);
    text_stat(f, "  p95 [s]", &b->ss_p95, 1);
    text_stat(f, "  max [s]", &b->ss_max, 1);
    text_stat(f, "growth, 2nd - 1st half [s]", &b->ss_growth, 1);
    if (b->ss_stuck > 0 && b->ss_undrained == 0)
        fprintf(f, "  not stable: %llu downwind aircraft of the first half still holding "
                   "at the horizon (each waited over half of it): the queue grows\n",
                (unsigned long long)b->ss_stuck);
    else if (b->ss_undrained > 0)
        fprintf(f, "  not stable: %llu downwind aircraft still holding after the "
                   "drain's %d horizons (left out above): the queue does not empty\n",
                (unsigned long long)b->ss_undrained, RWY_DRAIN_HORIZONS);
    else
        fprintf(f, "  %s: %s\n", b->stable ? "stable" : "not stable",
                b->stable ? "holding does not grow over the horizon"
                          : "holding grows over the horizon (significantly, by more than "
                            "10% of the first half's): the queue does not settle");
}

static void text_write(FILE *f, const rwy_setup *s, const rwy_batch *b)
{
    const rwy_params *p = &s->p;
    streams st;
    streams_of(p, &st);
    text_head(f, s, b, &st);
    fprintf(f, "\n  %-26s %10s %10s %10s\n", "metric", "mean", "sd", "ci95");
    text_stat(f, "throughput [ac/h]", &b->throughput, 2);
    text_stat(f, "immediate-turn fraction", &b->immediate, 4);
    text_stat(f, "mean holding [s]", &b->hold, 1);
    if (rwy_params_extended(p))
        text_parts(f, p, &st, b);
    if (p->warmup > 0 || p->drain)
        /* the counts of (warmup, T]: merges there include earlier entrants,
         * and a drain merges the rest after T (the steady section's) */
        fprintf(f, "\n  in (%g, %g] s: downwind entries %llu, of them still holding at %g s "
                   "%llu, immediate %llu; merges %llu, straight-in %llu (summed)\n",
                p->warmup, p->horizon, (unsigned long long)b->n_downwind, p->horizon,
                (unsigned long long)b->n_open, (unsigned long long)b->n_immediate,
                (unsigned long long)b->n_merged, (unsigned long long)b->n_si);
    else
        fprintf(f, "\n  downwind aircraft %llu: merged %llu, not merged %llu, "
                   "immediate %llu; straight-in %llu (summed)\n",
                (unsigned long long)b->n_downwind, (unsigned long long)b->n_merged,
                (unsigned long long)b->n_open,
                (unsigned long long)b->n_immediate, (unsigned long long)b->n_si);
    text_closed(f, p);
    if (b->steady)
        text_steady(f, p, b);
}

int rwy_report_write(FILE *f, rwy_format fmt, const rwy_setup *s,
                     const rwy_batch *b)
{
    switch (fmt) {
    case RWY_FMT_JSON: json_write(f, s, b); break;
    case RWY_FMT_CSV: csv_write(f, s, b); break;
    default: text_write(f, s, b); break;
    }
    return ferror(f) ? -1 : 0;
}
