/* engine.c: arrivals, records, the clearance and the advance loop. */
#include "engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "pairs.h"

/* Link history kept behind the evaluations, for the live view's strip. */
#define LINK_RETAIN 600.0

const char *rwy_engine_kind_name(rwy_engine_kind k)
{
    return k == RWY_ENGINE_STEP ? "step" : "event";
}

const char *rwy_phase_name(rwy_phase ph)
{
    static const char *const names[] = {
        [RWY_PH_ENTERING] = "entering", [RWY_PH_HOLDING] = "holding",
        [RWY_PH_TURNING] = "turning",   [RWY_PH_FINAL] = "final",
        [RWY_PH_LANDED] = "landed",
    };
    return ph <= RWY_PH_LANDED ? names[ph] : "?";
}

rwy_phase rwy_aircraft_phase(const rwy_aircraft *a, double t)
{
    if (a->stream == RWY_SI)
        return t < a->t_merge ? RWY_PH_FINAL : RWY_PH_LANDED;
    if (t < a->t_entry)
        return RWY_PH_ENTERING;
    if (!a->merged || t < a->t_turn)
        return RWY_PH_HOLDING;
    return t < a->t_merge ? RWY_PH_TURNING : RWY_PH_LANDED;
}

/* ---- arrivals ------------------------------------------------------------ */

/* Who the next arrival of a stream is: its class from the fleet's shares
 * and its occupancy, each from its own stream (none drawn without them). */
static rwy_lander draw_lander(rwy_engine *e, arrivals *a, rwy_stream s)
{
    rwy_lander who = { a->only, 0 };
    if (a->fleet) {
        double u = gsl_rng_uniform(e->rng_x[s == RWY_SI ? RWY_RNG_X_CLASS_SI
                                                        : RWY_RNG_X_CLASS_DW]);
        who.cls = 0;
        while (who.cls + 1 < a->ncls && !(u < a->cum[who.cls]))
            who.cls++;
    }
    if (e->rot_on && !e->rot_each)
        who.rot = rwy_truncnorm_draw(&e->rot, e->rng_x[RWY_RNG_X_ROT]);
    else if (e->rot_on && e->rot_has[who.cls])
        who.rot = rwy_truncnorm_draw(&e->rot_cls[who.cls], e->rng_x[RWY_RNG_X_ROT]);
    return who;
}

/* Draws the next arrival of a stream: H = sep(previous, next) + Exp, the
 * pair's separation behind the previous arrival (T_sep without a fleet or
 * occupancy).  1 stored, 0 none (past the cap or the script's end: the
 * stream is done), negative on error. */
static int arrivals_next(rwy_engine *e, arrivals *a, const gsl_rng *r, rwy_stream s)
{
    double t;
    rwy_lander who = a->scripted ? (rwy_lander){ a->only, 0 } : draw_lander(e, a, s);
    if (a->scripted) {
        if (a->script_pos >= a->nscript) {
            a->done = true;
            return 0;
        }
        t = a->script[a->script_pos++];
    } else {
        /* the first arrival behind a leader of its own kind */
        rwy_lander prev = a->ac.n ? a->last_who : (rwy_lander){ who.cls, 0 };
        /* a comparison, not fmax(): the floor is -INF or a time, never NaN,
         * and this is the hottest line of a replication */
        double behind = a->last + rwy_sched_sep(&e->sched, prev, who);
        t = rwy_rand_shifted_exp(r, behind > a->floor ? behind : a->floor, a->rate);
    }
    if (t > a->cap) {
        a->done = true;
        return 0;
    }
    /* built in place: a struct assembled on the stack and copied stalled
     * on store forwarding, a fifth of a replication's time */
    if (RWY_GROW(a->ac.v, a->ac.n + 1, a->ac.cap) != 0)
        return RWY_ENOMEM;
    rwy_aircraft *ac = &a->ac.v[a->ac.n++];
    memset(ac, 0, sizeof *ac);
    ac->id = (uint32_t)a->ac.n;
    ac->stream = s;
    ac->t_entry = t;
    ac->t_clear = ac->t_turn = ac->t_hold = NAN;
    ac->t_merge = s == RWY_SI ? t : NAN;
    ac->merged = s == RWY_SI;
    ac->cls = who.cls;
    ac->rot = who.rot;
    a->last = t;
    a->last_who = who;
    return 1;
}

int rwy_engine_si_ensure(rwy_engine *e, double x)
{
    while (!e->si.done && e->si.last <= x) {
        int rc = arrivals_next(e, &e->si, e->rng[RWY_RNG_SI], RWY_SI);
        if (rc < 0)
            return rc;
        if (rc == 1 && rwy_sched_insert_as(&e->sched, e->si.last, e->si.last_who) != 0)
            return RWY_ENOMEM;
    }
    return RWY_OK;
}

/* Downwind entries up to t, and the first one after it. */
static int dw_ensure(rwy_engine *e, double t)
{
    while (!e->dw.done && e->dw.last <= t) {
        int rc = arrivals_next(e, &e->dw, e->rng[RWY_RNG_DW], RWY_DW);
        if (rc < 0)
            return rc;
    }
    return RWY_OK;
}

/* ---- derived quantities -------------------------------------------------- */

static void derive(rwy_engine *e)
{
    const rwy_params *p = &e->p;
    if (p->mode == RWY_MODE_DATALINK) {
        e->tau = (rwy_truncnorm){ .constant = 1, .value = 0 };
        e->tau_lo = e->tau_hi = 0;
    } else {
        /* rwy_params_check() has made sure the interval has mass. */
        (void)rwy_truncnorm_init(&e->tau, p->tau_mean, p->tau_sd, p->tau_min,
                                 p->tau_max);
        e->tau_lo = e->tau.constant ? e->tau.value : p->tau_min;
        e->tau_hi = e->tau.constant ? e->tau.value : p->tau_max;
    }
    e->c_nom = p->latency + p->pilot_mean + p->tbase;
    e->inv_dt = 1 / p->dt;
    /* [choice] the controller's proposal counts the expected message time(s)
     * the clearance waits for */
    if (p->clearance != RWY_CLEAR_PAPER)
        e->c_nom += (p->clearance == RWY_CLEAR_READBACK ? 2 : 1) * rwy_truncnorm_mean(&e->tau);
    /* the pairs' separations, and the largest one a slot can impose */
    rwy_pairs q;
    (void)rwy_pairs_init(&q, p);   /* rwy_params_check() has matched every class */
    rwy_sched_set_mu(&e->sched, q.mu);
    double widest = rwy_pairs_widest(&q), lead = rwy_pairs_lead(&q);
    e->rot_on = q.rot_on;
    e->rot_each = q.rot_each;
    /* rwy_params_check() has made the intervals valid */
    if (e->rot_on && !e->rot_each)
        (void)rwy_truncnorm_init(&e->rot, p->rot.mean, p->rot.sd, fmax(0, p->rot.mean - 4 * p->rot.sd),
                                 p->rot.mean + 4 * p->rot.sd);
    for (int c = 0; c < RWY_NCLASS; c++) {
        double m = c < q.n ? q.rot_mean[c] : 0, sd = c < q.n ? q.rot_sd[c] : 0;
        e->rot_has[c] = e->rot_each && m > 0;
        if (e->rot_has[c])
            (void)rwy_truncnorm_init(&e->rot_cls[c], m, sd, fmax(0, m - 4 * sd), m + 4 * sd);
        /* a class at vref adds nothing: the paper's sums to the last bit */
        e->c_nom_cls[c] = q.off[c] == 0 ? e->c_nom : e->c_nom + q.off[c];
        e->tbase_cls[c] = q.off[c] == 0 ? p->tbase : p->tbase + q.off[c];
    }
    arrivals *streams[2] = { &e->si, &e->dw };
    for (int k = 0; k < 2; k++) {
        arrivals *a = streams[k];
        a->fleet = q.drawn[k];
        a->only = (uint8_t)q.only[k];
        a->ncls = p->wake.n;
        double c = 0;
        for (int i = 0; i < RWY_NCLASS; i++)
            a->cum[i] = c += q.share[k][i];
    }
    /* one class without occupancy: widest is T_sep, as the paper's */
    e->vis = p->tbase + 2 * widest + lead;
    e->si.rate = p->lambda_si / 3600.0;
    e->dw.rate = p->lambda_dw / 3600.0;
    /* [choice] straight-in slots run T_base + 2 T_sep past the horizon so
     * the gaps near its end are real. */
    /* with a drain the straight-in stream goes on until the queue is gone */
    e->si.cap = e->si.scripted || p->drain ? INFINITY : p->horizon + e->vis;
    e->dw.cap = p->horizon;
}

double rwy_engine_draw_tau(rwy_engine *e)
{
    return rwy_truncnorm_draw(&e->tau, e->rng[RWY_RNG_TAU]);
}

/* ---- life cycle ----------------------------------------------------------- */

static int check_params(const rwy_params *p, char *err, size_t errlen)
{
    if (rwy_params_check(p, err, errlen, NULL) != 0)
        return RWY_EINVAL;
    return RWY_OK;
}

static rwy_engine *engine_alloc(const rwy_params *p, rwy_engine_kind kind,
                                const rwy_script *script, char *err,
                                size_t errlen)
{
    if (check_params(p, err, errlen) != RWY_OK)
        return NULL;
    if (kind != RWY_ENGINE_STEP && kind != RWY_ENGINE_EVENT) {
        snprintf(err, errlen, "engine: unknown kind");
        return NULL;
    }
    rwy_engine *e = calloc(1, sizeof *e);
    if (!e) {
        snprintf(err, errlen, "%s", rwy_strerror(RWY_ENOMEM));
        return NULL;
    }
    e->p = *p;
    e->kind = kind;
    e->script = script;
    e->link_full = kind == RWY_ENGINE_STEP;
    for (int i = 0; i < RWY_RNG_X_N; i++)
        if (!(e->rng_x[i] = rwy_rng_new())) {
            snprintf(err, errlen, "GSL could not allocate a random number generator");
            rwy_engine_free(e);
            return NULL;
        }
    for (int i = 0; i < RWY_RNG_NSTREAMS; i++) {
        e->rng[i] = rwy_rng_new();
        if (!e->rng[i]) {
            snprintf(err, errlen, "GSL could not allocate a random number generator");
            rwy_engine_free(e);
            return NULL;
        }
    }
    if (script) {
        e->si.scripted = e->dw.scripted = true;
        e->si.script = script->si;
        e->si.nscript = script->n_si;
        e->dw.script = script->dw;
        e->dw.nscript = script->n_dw;
    }
    rwy_sched_init(&e->sched, p->tsep);
    return e;
}

rwy_engine *rwy_engine_new(const rwy_params *p, rwy_engine_kind kind,
                           uint64_t seed, uint64_t rep, char *err,
                           size_t errlen)
{
    rwy_engine *e = engine_alloc(p, kind, NULL, err, errlen);
    if (e) {
        int rc = rwy_engine_reset(e, seed, rep);
        if (rc != RWY_OK) {
            snprintf(err, errlen, "%s", rwy_strerror(rc));
            rwy_engine_free(e);
            return NULL;
        }
    }
    return e;
}

rwy_engine *rwy_engine_new_script(const rwy_params *p, rwy_engine_kind kind,
                                  const rwy_script *script, char *err,
                                  size_t errlen)
{
    rwy_engine *e = engine_alloc(p, kind, script, err, errlen);
    if (e) {
        int rc = rwy_engine_reset(e, 1, 0);
        if (rc != RWY_OK) {
            snprintf(err, errlen, "%s", rwy_strerror(rc));
            rwy_engine_free(e);
            return NULL;
        }
    }
    return e;
}

void rwy_engine_free(rwy_engine *e)
{
    if (!e)
        return;
    for (int i = 0; i < RWY_RNG_NSTREAMS; i++)
        if (e->rng[i])
            gsl_rng_free(e->rng[i]);
    for (int i = 0; i < RWY_RNG_X_N; i++)
        if (e->rng_x[i])
            gsl_rng_free(e->rng_x[i]);
    free(e->si.ac.v);
    free(e->dw.ac.v);
    rwy_sched_free(&e->sched);
    rwy_link_free(&e->link);
    free(e);
}

static void arrivals_restart(arrivals *a)
{
    a->ac.n = 0;
    a->last = 0;
    a->floor = -INFINITY;
    a->done = false;
    a->script_pos = 0;
}

static int link_init(rwy_engine *e)
{
    if (e->script && e->script->link_scripted)
        return rwy_link_init_script(&e->link, e->script->link_up0, e->script->link_sw,
                                    e->script->n_link_sw);
    gsl_rng *r = e->rng[RWY_RNG_LINK];
    return e->link_full ? rwy_link_init(&e->link, e->p.pa, e->p.mu_on, r)
                        : rwy_link_init_lazy(&e->link, e->p.pa, e->p.mu_on, r);
}

int rwy_engine_set_link_history(rwy_engine *e, bool full)
{
    if (e->now > 0)
        return RWY_EINVAL;
    e->link_full = full;
    rwy_rng_key(e->rng[RWY_RNG_LINK], e->seed, e->rep, RWY_RNG_LINK);
    return link_init(e);
}

int rwy_engine_reset(rwy_engine *e, uint64_t seed, uint64_t rep)
{
    for (int i = 0; i < RWY_RNG_NSTREAMS; i++)
        rwy_rng_key(e->rng[i], seed, rep, (unsigned)i);
    for (int i = 0; i < RWY_RNG_X_N; i++)
        rwy_rng_key(e->rng_x[i], seed, rep, RWY_RNG_NSTREAMS + (unsigned)i);
    arrivals_restart(&e->si);
    arrivals_restart(&e->dw);
    /* what follows from the parameters alone, once for them (the pairs'
     * table is a thousand instructions, a replication a few thousand) */
    if (!e->derived) {
        derive(e);
        e->derived = true;
    }
    rwy_sched_clear(&e->sched);
    e->now = 0;
    e->cur = 0;
    e->cur_started = false;
    e->prev_turn = -INFINITY;
    e->eta_pos = 0;
    e->seed = seed;
    e->rep = rep;
    int rc = link_init(e);
    if (rc != RWY_OK)
        return rc;
    if ((rc = dw_ensure(e, 0)) != RWY_OK)
        return rc;
    return rwy_engine_si_ensure(e, e->vis);
}

int rwy_engine_reset_params(rwy_engine *e, const rwy_params *p, uint64_t seed,
                            uint64_t rep, char *err, size_t errlen)
{
    if (check_params(p, err, errlen) != RWY_OK)
        return RWY_EINVAL;
    e->p = *p;
    e->derived = false;
    return rwy_engine_reset(e, seed, rep);
}

/* ---- steps 3 and 4 -------------------------------------------------------- */

static int draw_eta(rwy_engine *e, double *eta)
{
    if (e->script && e->script->eta) {
        if (e->eta_pos >= e->script->n_eta)
            return RWY_ESCRIPT;
        *eta = e->script->eta[e->eta_pos++];
        return RWY_OK;
    }
    *eta = rwy_rand_gamma_mean(e->rng[RWY_RNG_ETA], e->p.pilot_mean,
                               e->p.pilot_shape);
    return RWY_OK;
}

int rwy_engine_clear(rwy_engine *e, double t, double tau)
{
    rwy_aircraft *a = &e->dw.ac.v[e->cur];
    /* the clearance waits for its message, and for a read-back of its own */
    double wait = 0;
    if (e->p.clearance != RWY_CLEAR_PAPER) {
        wait = isnan(tau) ? rwy_engine_draw_tau(e) : tau;
        if (e->p.clearance == RWY_CLEAR_READBACK)
            wait += rwy_engine_draw_tau(e);
    }
    double eta;
    int rc = draw_eta(e, &eta);
    if (rc != RWY_OK)
        return rc;
    /* [choice] the latency is constant: its draw is its value. */
    double turn = t + wait + e->p.latency + eta;
    double merge = turn + e->tbase_cls[a->cls];
    a->attempts++;
    if ((rc = rwy_engine_si_ensure(e, merge)) != RWY_OK)
        return rc;
    rwy_engine_emit(e, (rwy_event){ .kind = RWY_EV_CLEARED, .t = t, .t_turn = turn,
                                    .t_merge = merge });
    if (!rwy_sched_open_as(&e->sched, merge, rwy_lander_of(a))) {
        rwy_engine_emit(e, (rwy_event){ .kind = RWY_EV_FINAL_FAIL, .t = t,
                                        .t_turn = turn, .t_merge = merge });
        e->base = turn;
        e->n = 0;
        return 0;
    }
    if (rwy_sched_insert_as(&e->sched, merge, rwy_lander_of(a)) != 0)
        return RWY_ENOMEM;
    a->t_clear = t;
    a->t_turn = turn;
    a->t_merge = merge;
    a->t_hold = turn - a->t_entry;
    a->merged = true;
    a->immediate = e->cur_at_entry && e->n == 0 && a->attempts == 1;
    rwy_engine_emit(e, (rwy_event){ .kind = RWY_EV_MERGED, .t = t, .t_turn = turn,
                                    .t_merge = merge });
    return 1;
}

void rwy_engine_set_observer(rwy_engine *e, rwy_observer fn, void *ctx)
{
    e->observer = fn;
    e->observer_ctx = ctx;
}

/* ---- the advance loop ----------------------------------------------------- */

int rwy_engine_advance(rwy_engine *e, double t)
{
    if (!isfinite(t) || t < e->now)
        return RWY_EINVAL;
    /* evaluations end at the horizon, or go on through a drain */
    double limit = e->p.drain ? t : fmin(t, e->p.horizon);
    /* Straight-in slots are drawn as the evaluations reach them, so a merge
     * lands near the end of S; drawing them all first would make every
     * insertion move most of S (quadratic in the horizon). */
    int rc;
    if ((rc = dw_ensure(e, t)) != RWY_OK)
        return rc;
    while (e->cur < e->dw.ac.n) {
        rwy_aircraft *a = &e->dw.ac.v[e->cur];
        if (!e->cur_started) {
            /* [choice] first come, first served: wait for the one ahead. */
            double start = fmax(a->t_entry, e->prev_turn);
            if (start > limit)
                break;
            e->base = start;
            e->n = 0;
            e->cur_at_entry = start == a->t_entry;
            e->cur_started = true;
        }
        rc = e->kind == RWY_ENGINE_STEP ? rwy_search_step(e, limit)
                                        : rwy_search_event(e, limit);
        if (rc < 0)
            return rc;
        if (rc == 0)
            break;
        e->prev_turn = a->t_turn;
        e->cur++;
        e->cur_started = false;
        rwy_link_forget(&e->link, e->prev_turn - LINK_RETAIN);
        /* the next aircraft is evaluated from its predecessor's turn on */
        rwy_sched_forget(&e->sched, e->prev_turn);
    }
    /* Evaluations resume at the current grid point, never before it. */
    double next_eval = e->cur_started ? rwy_grid_time(e, e->n) : t;
    rwy_link_forget(&e->link, fmin(t, next_eval) - LINK_RETAIN);
    rwy_sched_forget(&e->sched, fmin(t, next_eval));
    e->now = t;
    /* what is on the visible part of final by now */
    return rwy_engine_si_ensure(e, t + e->vis);
}

double rwy_engine_now(const rwy_engine *e)
{
    return e->now;
}

/* ---- parameter changes ---------------------------------------------------- */

/* S again from the records: straight-in slots and downwind merges, both
 * ascending (merges are, because aircraft turn in order). */
static int sched_rebuild(rwy_engine *e)
{
    rwy_sched_clear(&e->sched);
    const acvec *si = &e->si.ac, *dw = &e->dw.ac;
    size_t i = 0, j = 0;
    while (j < dw->n && dw->v[j].merged)
        j++;
    size_t nm = j;
    j = 0;
    /* in time order, each at the end: no insertion moves anything */
    while (i < si->n || j < nm) {
        const rwy_aircraft *a;
        if (j == nm || (i < si->n && si->v[i].t_merge <= dw->v[j].t_merge))
            a = &si->v[i++];
        else
            a = &dw->v[j++];
        if (rwy_sched_insert_as(&e->sched, a->t_merge, rwy_lander_of(a)) != 0)
            return RWY_ENOMEM;
    }
    return RWY_OK;
}

static bool same(double a, double b)
{
    return a == b || (isnan(a) && isnan(b));
}

/* Whether any key of the pair rule (pairs.h) but the fleets differs: the
 * occupancy, the table and the speeds, wind and its rule. */
static bool pairs_differ(const rwy_params *a, const rwy_params *b)
{
    return memcmp(&a->rot, &b->rot, sizeof a->rot) != 0 ||
           memcmp(&a->wake, &b->wake, sizeof a->wake) != 0 ||
           memcmp(&a->vapp, &b->vapp, sizeof a->vapp) != 0 || a->vref != b->vref ||
           a->mrs != b->mrs || a->approach_path != b->approach_path ||
           a->headwind != b->headwind || a->separation != b->separation;
}

int rwy_engine_set_params(rwy_engine *e, const rwy_params *np, char *err,
                          size_t errlen)
{
    if (check_params(np, err, errlen) != RWY_OK)
        return RWY_EINVAL;
    static const struct { const char *name; size_t off; } fixed[] = {
        { "horizon", offsetof(rwy_params, horizon) },
        { "dt", offsetof(rwy_params, dt) },
        { "tsep", offsetof(rwy_params, tsep) },
        { "tbase", offsetof(rwy_params, tbase) },
    };
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++) {
        double a = *(const double *)((const char *)&e->p + fixed[i].off);
        double b = *(const double *)((const char *)np + fixed[i].off);
        if (!same(a, b)) {
            snprintf(err, errlen, "%s cannot change during a run; reset instead",
                     fixed[i].name);
            return RWY_EINVAL;
        }
    }
    int rc;
    /* a new fleet or occupancy redraws the arrivals not yet fixed, as a
     * new rate does, so that it holds from now on rather than later */
    bool pairs_change = pairs_differ(np, &e->p);
    bool si_change = (np->lambda_si != e->p.lambda_si || pairs_change ||
                      memcmp(&np->fleet_si, &e->p.fleet_si, sizeof np->fleet_si) != 0) &&
                     !e->si.scripted;
    bool dw_change = (np->lambda_dw != e->p.lambda_dw || pairs_change ||
                      memcmp(&np->fleet_dw, &e->p.fleet_dw, sizeof np->fleet_dw) != 0) &&
                     !e->dw.scripted;
    bool link_change = (np->pa != e->p.pa || np->mu_on != e->p.mu_on) &&
                       !(e->script && e->script->link_scripted);
    double fixed_until = e->now + e->vis;
    if (si_change) {
        /* Straight-in aircraft already on the visible part of final keep
         * their slots; the rest are redrawn at the new rate. */
        if ((rc = rwy_engine_si_ensure(e, fixed_until)) != RWY_OK)
            return rc;
        acvec *v = &e->si.ac;
        while (v->n > 0 && v->v[v->n - 1].t_entry > fixed_until)
            v->n--;
        e->si.last = v->n ? v->v[v->n - 1].t_entry : 0;
        /* the next one is drawn behind the last kept, not a dropped one */
        if (v->n)
            e->si.last_who = (rwy_lander){ v->v[v->n - 1].cls, v->v[v->n - 1].rot };
        e->si.floor = fixed_until;
        e->si.done = false;
    }
    if (dw_change) {
        acvec *v = &e->dw.ac;
        while (v->n > 0 && v->v[v->n - 1].t_entry > e->now)
            v->n--;
        if (e->cur >= v->n)
            e->cur_started = false;
        e->dw.last = v->n ? v->v[v->n - 1].t_entry : 0;
        if (v->n)
            e->dw.last_who = (rwy_lander){ v->v[v->n - 1].cls, v->v[v->n - 1].rot };
        e->dw.floor = e->now;
        e->dw.done = false;
    }
    e->p = *np;
    derive(e);
    if (si_change && ((rc = sched_rebuild(e)) != RWY_OK ||
                      (rc = rwy_engine_si_ensure(e, fixed_until)) != RWY_OK))
        return rc;
    if (dw_change && (rc = dw_ensure(e, e->now)) != RWY_OK)
        return rc;
    if (link_change)
        return rwy_link_set_rates(&e->link, e->now, np->pa, np->mu_on);
    return RWY_OK;
}

const rwy_params *rwy_engine_params(const rwy_engine *e)
{
    return &e->p;
}

rwy_engine_kind rwy_engine_kind_of(const rwy_engine *e)
{
    return e->kind;
}

/* ---- reading ---------------------------------------------------------------- */

size_t rwy_engine_count(const rwy_engine *e, rwy_stream s)
{
    return s == RWY_SI ? e->si.ac.n : e->dw.ac.n;
}

const rwy_aircraft *rwy_engine_aircraft(const rwy_engine *e, rwy_stream s,
                                        size_t i)
{
    const acvec *v = s == RWY_SI ? &e->si.ac : &e->dw.ac;
    return i < v->n ? &v->v[i] : NULL;
}

int rwy_engine_link_period(rwy_engine *e, double t, bool *up, double *end)
{
    return rwy_link_period(&e->link, t, up, end);
}

int rwy_engine_link_up(rwy_engine *e, double t)
{
    bool up;
    double end;
    int rc = rwy_link_period(&e->link, t, &up, &end);
    return rc != RWY_OK ? rc : up ? 1 : 0;
}

static bool in(double x, double lo, double hi)
{
    return x > lo && x <= hi;
}

void rwy_metrics_count(rwy_metrics *m, const rwy_aircraft *a)
{
    int c = a->cls < RWY_NCLASS ? a->cls : 0;
    if (a->stream == RWY_SI) {
        bool landed = in(a->t_merge, m->t_from, m->t_to);
        m->n_si += landed;
        m->c_si[c] += landed;
        return;
    }
    if (in(a->t_entry, m->t_from, m->t_to)) {
        m->n_downwind++;
        m->n_immediate += a->immediate;
        m->c_dw[c]++;
        m->c_imm[c] += a->immediate;
        /* still holding at the end: what it has held so far (its turn, if
         * it was cleared to merge after the end, bounds it) */
        if (!a->merged || a->t_merge > m->t_to) {
            m->n_open++;
            m->sum_open += fmin(m->t_to, a->merged ? a->t_turn : m->t_to) - a->t_entry;
        }
    }
    if (a->merged && in(a->t_merge, m->t_from, m->t_to)) {
        m->n_merged++;
        m->sum_hold += a->t_hold;
        m->c_merged[c]++;
        m->c_sum[c] += a->t_hold;
        m->c_hn[c]++;
        m->c_hs[c] += a->t_hold;
    }
}

void rwy_metrics_finish(rwy_metrics *m)
{
    m->throughput = (double)(m->n_si + m->n_merged) * 3600.0 / (m->t_to - m->t_from);
    m->immediate_fraction =
        m->n_downwind ? (double)m->n_immediate / (double)m->n_downwind : NAN;
    m->mean_hold = m->n_merged ? m->sum_hold / (double)m->n_merged : NAN;
}

void rwy_engine_metrics(const rwy_engine *e, double t_from, double t_to,
                        rwy_metrics *m)
{
    *m = (rwy_metrics){ .t_from = t_from, .t_to = t_to };
    for (size_t i = 0; i < e->si.ac.n; i++)
        rwy_metrics_count(m, &e->si.ac.v[i]);
    for (size_t i = 0; i < e->dw.ac.n; i++)
        rwy_metrics_count(m, &e->dw.ac.v[i]);
    rwy_metrics_finish(m);
}
