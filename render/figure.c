/* figure.c: the table of figures. */
#include <string.h>

#include "figure.h"

#include <math.h>

const rwy_figure rwy_figures[] = {
    { .name = "schematic", .draw = rwy_fig_schematic, .width = 1800, .height = 820,
      .summary = "the merging scenario: runway, final, merge point, downwind "
                 "leg and holding, the 180 degree turn, aircraft of a run" },
    { .name = "link", .draw = rwy_fig_link, .width = 1600, .height = 700,
      .summary = "an on/off realisation of the link with message windows "
                 "tau_msg and latency eps" },
    { .name = "uncertainty", .draw = rwy_fig_uncertainty, .width = 1600,
      .height = 650,
      .summary = "the pilot-response Gamma density and the message-time "
                 "truncated normal, with histograms of draws" },
    { .name = "contours", .draw = rwy_fig_contours, .needs_input = true,
      .width = 1500, .height = 1900,
      .summary = "a metric over (beta_DW, beta_SI), voice and datalink, one "
                 "row per P_A, filled and labelled contours" },
    { .name = "curves", .draw = rwy_fig_curves, .needs_input = true,
      .width = 1500, .height = 1900,
      .summary = "a metric against beta_DW, one curve per beta_SI band, with "
                 "95% confidence bands" },
    { .name = "slope", .draw = rwy_fig_slope, .needs_input = true, .width = 1700,
      .height = 1300,
      .summary = "exponential fits of mean holding time against beta_DW per "
                 "beta_SI band: curves, rates and R-squared" },
    { .name = "validation", .draw = rwy_fig_validation, .needs_input = true,
      .width = 1300, .height = 1150,
      .summary = "closed-form throughput contours (solid) against an ideal "
                 "sweep's (dashed)" },
    { .name = "delta", .draw = rwy_fig_delta, .needs_input = true,
      .width = 1500, .height = 1900,
      .summary = "the capacity the link costs: a metric at each P_A against P_A = 1, "
                 "or datalink against voice (--against), on a diverging scale" },
    { .name = "capacity-delay", .draw = rwy_fig_capacity_delay, .needs_input = true,
      .input = "a sweep CSV",
      .width = 1500, .height = 1050,
      .summary = "throughput against mean holding as demand grows along one traffic "
                 "mix (--mix), a curve per mode and P_A" },
    { .name = "timeline", .draw = rwy_fig_timeline,
      .width = 1600, .height = 1200,
      .summary = "throughput and holding over the time of one run (--trace, or a run "
                 "of the model with these parameters)" },
    { .name = "atc-tracks", .draw = rwy_fig_atc_tracks, .needs_input = true,
      .input = "planned tracks: atc eval --plans or atc sweep --flown",
      .width = 1500, .height = 1500,
      .summary = "planned tracks (solid) against demonstrated ones (--tracks, "
                 "dashed) over the airport frame, a panel per --instants" },
    { .name = "atc-entry", .draw = rwy_fig_atc_entry, .needs_input = true,
      .input = "augmented tracks: atc sweep --flown",
      .width = 1500, .height = 1100,
      .summary = "entry times by stream: the original tracks (--tracks) and the "
                 "augmented ones (atc sweep --flown)" },
    { .name = "atc-groups", .draw = rwy_fig_atc_groups, .needs_input = true,
      .input = "the CSV of atc eval --format csv",
      .width = 1500, .height = 1500,
      .summary = "planner against demonstration per group, by number of arrivals: "
                 "throughput, immediate turns, holding; red better, blue worse" },
};
const size_t rwy_n_figures = sizeof rwy_figures / sizeof rwy_figures[0];

const rwy_figure *rwy_figure_find(const char *name)
{
    for (size_t i = 0; i < rwy_n_figures; i++)
        if (strcmp(rwy_figures[i].name, name) == 0)
            return &rwy_figures[i];
    return NULL;
}

void rwy_figure_defaults(const rwy_figure *fig, rwy_fig_opts *o,
                         bool (*given)(void *ctx, const char *opt), void *ctx)
{
#define GIVEN(name) (given && given(ctx, name))
    if (strcmp(fig->name, "link") == 0)
        o->p.pa = GIVEN("pa") ? o->pa[0] : 0.8;
    if (strcmp(fig->name, "timeline") == 0 && !GIVEN("window"))
        o->window = 600;
    /* a demand bin takes samples from a band of the plane, not a cell */
    if (strcmp(fig->name, "capacity-delay") == 0 && !GIVEN("bin"))
        o->bin = 4;
    /* against P_A = 1, a row at P_A 1 would be zero throughout */
    if (strcmp(fig->name, "delta") == 0 && !GIVEN("pa")) {
        static const double rows[] = { 0.9, 0.7, 0.5 };
        memcpy(o->pa, rows, sizeof rows);
        o->n_pa = 3;
    }
#undef GIVEN
}

int rwy_figure_draw(const rwy_figure *fig, rwy_canvas *cv, const rwy_fig_opts *o,
                    char *err, size_t errlen)
{
    /* a page narrower than the figure's own keeps more of its room for
     * data: the text shrinks with the square root of the width, to 75% */
    rwy_fig_opts scaled = *o;
    double ratio = (double)cv->width_px / (double)fig->width;
    if (ratio < 1)
        scaled.font = o->font * fmax(0.75, sqrt(ratio));
    return fig->draw(cv, &scaled, err, errlen);
}
