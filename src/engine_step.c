/* engine_step.c: the dt-stepped search of doc/model.md, literally: the oracle
 * the event engine is tested against.  Every evaluation draws its message
 * time, checks the link over [t, t + tau], then the proposal's gap. */
#include "engine_impl.h"

int rwy_search_step(rwy_engine *e, double limit)
{
    for (;;) {
        double t = rwy_grid_time(e, e->n);
        if (t > limit)
            return 0;
        double tau = rwy_engine_draw_tau(e);
        bool ok;
        int rc = rwy_link_pass(&e->link, t, tau, &ok);
        if (rc != RWY_OK)
            return rc;
        rwy_engine_emit(e, (rwy_event){ .kind = RWY_EV_MESSAGE, .t = t, .tau = tau,
                                        .ok = ok });
        if (ok) {
            /* [choice] the controller proposes with nominal delays. */
            double x = t + e->c_nom_cls[e->dw.ac.v[e->cur].cls];
            if ((rc = rwy_engine_si_ensure(e, x)) != RWY_OK)
                return rc;
            ok = rwy_sched_open_as(&e->sched, x, rwy_lander_of(&e->dw.ac.v[e->cur]));
        }
        if (!ok) {
            e->n++;
            continue;
        }
        if ((rc = rwy_engine_clear(e, t, tau)) != 0)
            return rc;
    }
}
