/* engine_event.c: the search that jumps over evaluations that provably fail.
 *
 * An evaluation at t clears iff the link passes a message drawn at t and the
 * proposal t + c is open.  Message times are independent of everything else,
 * so skipping evaluations whose outcome does not depend on their draw keeps
 * the law of the first clearance: it is STEP's in distribution, and STEP's
 * draw for draw when message times are not random.  Skipped, because they
 * fail whatever tau is:
 *   - the link is down at t, or t + tau_min reaches the end of the up
 *     period (every later evaluation of the period is cut too): jump to
 *     the first later period that is up for longer than tau_min from its
 *     start (the periods between fit no message), walked at switch times;
 *   - t + c is not open: jump to the next window of the schedule.
 * A message is drawn only when it may be cut (t + tau_max reaches the end of
 * the up period).  No jump passes limit, so parameters changed between
 * advances apply to every evaluation after the change.
 */
#include "engine_impl.h"

#include <math.h>

/* The first n in [lo, cap] with grid_time(n) + off >= x, or cap.  The
 * estimate is corrected with the grid's own expression, so no evaluation
 * that STEP would make and pass is jumped over. */
static uint64_t first_at_or_after(const rwy_engine *e, double off, double x,
                                  uint64_t lo, uint64_t cap)
{
    double d = ceil((x - off - e->base) * e->inv_dt);
    uint64_t n = !(d > (double)lo) ? lo : d >= (double)cap ? cap : (uint64_t)d;
    while (n > lo && rwy_grid_time(e, n - 1) + off >= x)
        n--;
    while (n < cap && rwy_grid_time(e, n) + off < x)
        n++;
    return n;
}

/* The first n with grid_time(n) > limit. */
static uint64_t first_after_limit(const rwy_engine *e, double limit)
{
    double d = floor((limit - e->base) * e->inv_dt) + 1;
    uint64_t n = d > 0 ? (uint64_t)d : 0;
    while (n > 0 && rwy_grid_time(e, n - 1) > limit)
        n--;
    while (rwy_grid_time(e, n) <= limit)
        n++;
    return n;
}

static void jump(rwy_engine *e, double off, double x, uint64_t cap)
{
    e->n = first_at_or_after(e, off, x, e->n + 1, cap);
}

int rwy_search_event(rwy_engine *e, double limit)
{
    uint64_t cap = first_after_limit(e, limit);
    while (e->n < cap) {
        double t = rwy_grid_time(e, e->n);
        bool up;
        double end;
        int rc = rwy_link_period(&e->link, t, &up, &end);
        if (rc != RWY_OK)
            return rc;
        if (!up || t + e->tau_lo >= end) {
            /* Walk the periods after this one, at their switch times, to the
             * first up period that a message of tau_min may fit at its first
             * evaluation, without grid arithmetic where the answer is sure:
             * a down period, or an up one no longer than tau_min, fits none.
             * Only switches up to limit are looked at. */
            double s;
            if (end > limit)
                s = end;
            else if ((rc = rwy_link_seek_up(&e->link, end, e->tau_lo, limit, &s, &end)) !=
                     RWY_OK)
                return rc;
            jump(e, 0, s, cap);
            continue;
        }
        rwy_lander who = rwy_lander_of(&e->dw.ac.v[e->cur]);
        double c = e->c_nom_cls[who.cls], x = t + c;
        if ((rc = rwy_engine_si_ensure(e, x)) != RWY_OK)
            return rc;
        if (!rwy_sched_open_as(&e->sched, x, who)) {
            jump(e, c, rwy_sched_next_open_as(&e->sched, x, who), cap);
            continue;
        }
        double tau = e->tau_hi, drawn = NAN;
        bool ok = t + tau < end;
        if (!ok) {
            tau = drawn = rwy_engine_draw_tau(e);
            ok = t + tau < end;
        }
        rwy_engine_emit(e, (rwy_event){ .kind = RWY_EV_MESSAGE, .t = t, .tau = tau,
                                        .ok = ok });
        if (!ok) {
            e->n++;
            continue;
        }
        rc = rwy_engine_clear(e, t, drawn);
        if (rc != 0)
            return rc;
        cap = first_after_limit(e, limit);
    }
    return 0;
}
