/* report.c: run reports and traces. */
#include "report.h"

#include <math.h>
#include <string.h>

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

static double beta_of(double lambda, double tsep)
{
    return rwy_beta_from_lambda(lambda, tsep);
}

/* ---- JSON ---------------------------------------------------------------- */

static void json_stat(FILE *f, const char *name, const rwy_stat *st)
{
    fprintf(f, "  \"%s\": {\"mean\": ", name);
    num(f, st->mean, "null");
    fputs(", \"sd\": ", f);
    num(f, st->sd, "null");
    fputs(", \"ci95\": ", f);
    num(f, st->ci95, "null");
    fprintf(f, ", \"n\": %llu},\n", (unsigned long long)st->n);
}

static void json_write(FILE *f, const rwy_setup *s, const rwy_batch *b)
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
    num(f, beta_of(p->lambda_si, p->tsep), "null");
    fputs(", \"beta_dw\": ", f);
    num(f, beta_of(p->lambda_dw, p->tsep), "null");
    fprintf(f, ", \"ideal\": %s, \"seed\": %llu, \"engine\": \"%s\"},\n",
            p->ideal ? "true" : "false", (unsigned long long)s->seed,
            rwy_engine_kind_name(s->engine));
    fprintf(f, "  \"reps\": %llu,\n", (unsigned long long)b->reps);
    json_stat(f, "throughput", &b->throughput);
    json_stat(f, "immediate_fraction", &b->immediate);
    json_stat(f, "mean_hold_s", &b->hold);
    fprintf(f, "  \"n_straight_in\": %llu,\n  \"n_downwind\": %llu,\n"
               "  \"n_merged\": %llu,\n  \"n_unmerged\": %llu,\n"
               "  \"n_immediate\": %llu,\n",
            (unsigned long long)b->n_si, (unsigned long long)b->n_downwind,
            (unsigned long long)b->n_merged,
            (unsigned long long)b->n_open,
            (unsigned long long)b->n_immediate);
    fputs("  \"theory\": {\"beta_max\": ", f);
    num(f, rwy_theory_beta_max_params(p), "null");
    fputs(", \"throughput_bound\": ", f);
    num(f, rwy_theory_throughput_params(p), "null");
    fputs(", \"si_saturated\": ", f);
    num(f, rwy_theory_si_saturated(p), "null");
    fputs(", \"sep_mean_s\": ", f);
    num(f, rwy_params_sep_mean(p), "null");
    fputs("}", f);
    if (b->steady) {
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
    fputs("\n}\n", f);
}

/* ---- CSV ----------------------------------------------------------------- */

static const char *const stat_names[] = { "throughput", "immediate_fraction",
                                          "mean_hold_s" };

static void csv_write(FILE *f, const rwy_setup *s, const rwy_batch *b)
{
    const rwy_params *p = &s->p;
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
        fprintf(f, ",%s_mean,%s_sd,%s_ci95,%s_n", stat_names[i], stat_names[i],
                stat_names[i], stat_names[i]);
    fputs(",n_straight_in,n_downwind,n_merged,n_unmerged,n_immediate\n", f);

    for (size_t k = 0; k < rwy_n_param_keys; k++) {
        if (!rwy_param_key_listed(p, (int)k))
            continue;
        rwy_param_key_format(p, (int)k, val, sizeof val);
        fprintf(f, "%s,", val);
    }
    num(f, beta_of(p->lambda_si, p->tsep), "");
    fputc(',', f);
    num(f, beta_of(p->lambda_dw, p->tsep), "");
    fprintf(f, ",%d,%llu,%s,%llu", p->ideal ? 1 : 0, (unsigned long long)s->seed,
            rwy_engine_kind_name(s->engine), (unsigned long long)b->reps);
    const rwy_stat *st[] = { &b->throughput, &b->immediate, &b->hold };
    for (size_t i = 0; i < 3; i++) {
        fputc(',', f);
        num(f, st[i]->mean, "");
        fputc(',', f);
        num(f, st[i]->sd, "");
        fputc(',', f);
        num(f, st[i]->ci95, "");
        fprintf(f, ",%llu", (unsigned long long)st[i]->n);
    }
    fprintf(f, ",%llu,%llu,%llu,%llu,%llu\n", (unsigned long long)b->n_si,
            (unsigned long long)b->n_downwind, (unsigned long long)b->n_merged,
            (unsigned long long)b->n_open,
            (unsigned long long)b->n_immediate);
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

static void text_write(FILE *f, const rwy_setup *s, const rwy_batch *b)
{
    const rwy_params *p = &s->p;
    double bsi = beta_of(p->lambda_si, p->tsep), bdw = beta_of(p->lambda_dw, p->tsep);
    fprintf(f, "rwycap run: %llu replication%s of %g s, %s engine, seed %llu\n",
            (unsigned long long)b->reps, b->reps == 1 ? "" : "s", p->horizon,
            rwy_engine_kind_name(s->engine), (unsigned long long)s->seed);
    fprintf(f, "  traffic   Lambda_SI %g /h (beta_SI %.2f /h), Lambda_DW %g /h "
               "(beta_DW %.2f /h), T_sep %g s, T_base %g s\n",
            p->lambda_si, bsi, p->lambda_dw, bdw, p->tsep, p->tbase);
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
    if (rwy_params_pairs(p)) {
        /* beyond the paper: who lands, and how far apart */
        char si[RWY_KEY_TEXT], dw[RWY_KEY_TEXT], cls[RWY_NCLASS * RWY_CLASS_NAME + 16];
        rwy_param_key_format(p, rwy_param_key_find("fleet-si"), si, sizeof si);
        rwy_param_key_format(p, rwy_param_key_find("fleet-dw"), dw, sizeof dw);
        rwy_wake_names(&p->wake, cls, sizeof cls);
        bool own = memcmp(&p->wake, &rwy_wake_paper, sizeof p->wake) != 0;
        fprintf(f, "  fleet     SI %s, DW %s; wake table %s (%s) at %g kt", si, dw,
                own ? "of the scenario" : "of the paper", cls, p->vref);
        if (p->rot.mean > 0)
            fprintf(f, "; ROT N(%g, %g) s", p->rot.mean, p->rot.sd);
        fputc('\n', f);
    }
    fprintf(f, "\n  %-26s %10s %10s %10s\n", "metric", "mean", "sd", "ci95");
    text_stat(f, "throughput [ac/h]", &b->throughput, 2);
    text_stat(f, "immediate-turn fraction", &b->immediate, 4);
    text_stat(f, "mean holding [s]", &b->hold, 1);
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
    fprintf(f, "  closed form (no delays, P_A = 1): beta_max %.2f /h, "
               "min(beta_max, beta_SI + beta_DW) %.2f /h\n",
            rwy_theory_beta_max_params(p), rwy_theory_throughput_params(p));
    if (rwy_params_pairs(p))
        fprintf(f, "  mixed fleet / occupancy: E[separation] %.2f s; saturated straight-in "
                   "3600 / (E + 1/Lambda_SI) = %.2f /h\n",
                rwy_params_sep_mean(p), rwy_theory_si_saturated(p));
    if (b->steady) {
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
