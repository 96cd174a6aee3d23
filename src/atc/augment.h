/* augment.h: the paper's second case study: a scenario augmented to
 * N_SI straight-in and N_DW downwind aircraft, planned through an
 * unreliable link (doc/autoatc.md, part 2).
 *
 * Scenario.  Copies of one reference trajectory per stream enter over a
 * window [0, W): per stream, N entry times at least `min_gap` apart,
 * drawn as N sorted uniforms on [0, W - (N - 1) min_gap] with k min_gap
 * added to the k-th (the order statistics a shifted Poisson process has
 * given its count).  A copy enters at the reference's first pose and
 * is bound for the reference's last (headings from their chords).
 *
 * Communication.  Each flight gets an advisory, its plan, issued at
 * entry, and with `replan` > 0 another every `replan` seconds after
 * that while it flies (closed loop: each planned from where the
 * aircraft is when it arrives, against every other flight's current
 * track, the track from then on replaced; one that would arrive after
 * landing is not sent).  The link is tested at ticks k * tick (the first at or after
 * the issue): Bernoulli, up with probability P_A at each tick,
 * independently, one shared realisation for all flights (a hash of
 * seed, replication and tick, so every P_A sees the same uniforms);
 * or the on/off Markov chain of the simulation core (link.h), which
 * must then be up for the message time tau_msg as well.  Delivered at
 * the first good tick + tau_msg + latency; an advisory whose link finds
 * no good tick within ATC_AUG_MAX_WAIT of its issue is never delivered
 * (the flight has not landed, as one without a path).  Until then the aircraft
 * holds its entry course at ATC_SPEED; it is planned from that state,
 * at the delivery time, against the tracks of the flights that have
 * one (the planner knows only plans it has sent), advisories taken in
 * delivery order.
 *
 * Measures, per flight as atc_eval (holding from the entry pose):
 * throughput = flights landed / (last landing - first entry) per hour;
 * immediate = downwind flights with holding < immediate_km over all
 * downwind flights; holding = mean over landed downwind flights [km].
 * A flight the search finds no path for within its bounds has not
 * landed.  Landings are sequenced (fleet.h): the first advisory may
 * hold a flight where it reaches it until its landing slot, at least `sep`
 * from every other landing, is free; a later advisory whose slot is taken
 * is not sent.  So no two landings are closer than `sep` (`close` counts
 * them all the same, as a check and for sep 0).  Spacing in the air stays
 * the learned cost; `los` counts the pairs that came within 3 NM and
 * 1,000 ft of each other.
 *
 * Ownership: atc_aug_result owns its flights and tracks;
 * atc_aug_free() releases them.
 */
#ifndef ATC_AUGMENT_H
#define ATC_AUGMENT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "eval.h"
#include "lattice.h"
#include "model.h"
#include "track.h"

/* The longest an advisory waits for the link [s]: three hours, beyond
 * any approach, so that a link that is almost never up (a long message on
 * a poor Markov link) ends the search rather than the memory. */
#define ATC_AUG_MAX_WAIT 10800.0
/* The most latency an advisory may have [s], and the most link periods the
 * Markov chain may hold over one scenario's window and waits. */
#define ATC_AUG_MAX_LATENCY 600.0
#define ATC_AUG_MAX_LINK_PERIODS 1e7

typedef enum atc_link_kind { ATC_LINK_BERNOULLI = 0, ATC_LINK_MARKOV } atc_link_kind;

typedef struct atc_aug_opts {
    size_t n_si, n_dw;
    double window;          /* s: 3600 */
    double min_gap;         /* s between entries of a stream: 64 */
    double pa;              /* (0, 1]: 1 */
    atc_link_kind link;     /* Bernoulli */
    double tick;            /* s: 0.1 */
    double mu_on;           /* Markov: 1 /s */
    double tau_msg;         /* s: 0 (datalink) */
    double latency;         /* s: 0.5 */
    double replan;          /* s between a flight's advisories; 0: one */
    double sep;             /* s between landings, a rule (0: none): 64 */
    atc_eval_opts eval;     /* search bounds, dt, final_km, immediate_km,
                               no_cache */
} atc_aug_opts;

void atc_aug_default(atc_aug_opts *o);

typedef struct atc_aug_flight {
    char id[ATC_ID_LEN];
    atc_stream stream;
    double entry, delivered;    /* s: entry, first advisory delivered */
    double waited;              /* s: the later advisories' waits, summed */
    size_t advisories;          /* plans it was sent */
    bool landed;
    double landing, length, holding;   /* s, km, km (NAN for straight-in) */
    size_t expansions;
} atc_aug_flight;

typedef struct atc_aug_result {
    atc_aug_flight *flight;     /* in entry order, straight-in first at ties */
    size_t n;
    atc_tracks flown;           /* same order: entry course, then the plan */
    size_t landed_si, landed_dw, immediate;
    double throughput;          /* /h; NAN when nothing landed */
    double immediate_fraction;  /* NAN without downwind flights */
    double holding;             /* km; NAN when no downwind flight landed */
    double delay;               /* mean wait of an advisory [s] */
    size_t close;               /* landings less than sep after the one before */
    double min_interval;        /* s between landings; NAN with fewer than 2 */
    size_t los;                 /* pairs that lost separation in the air */
} atc_aug_result;

/* Separation in the air (a terminal area's radar minimum): 3 NM
 * horizontally, 1,000 ft vertically. */
#define ATC_LOS_XY_KM 5.556
#define ATC_LOS_Z_KM 0.3048

/* Entry times: n sorted times in [0, window) at least min_gap apart, from
 * the uniforms u[0..n) (which it sorts).  false when they cannot fit:
 * (n - 1) min_gap >= window. */
bool atc_aug_entries(double *u, size_t n, double window, double min_gap);

/* The Bernoulli link's state at tick k for (seed, rep). */
bool atc_aug_tick_up(uint64_t seed, uint64_t rep, uint64_t k, double pa);

/* When an advisory issued at t is delivered, or INFINITY when the link
 * never passes it (within 1e8 ticks).  link: the Markov chain (its
 * queries only; unused for Bernoulli or P_A = 1).  *rc gets the chain's
 * code (RWY_ENOMEM when it runs out of memory), and is left alone
 * otherwise. */
struct rwy_link;
double atc_aug_deliver(const atc_aug_opts *o, struct rwy_link *link, uint64_t seed,
                       uint64_t rep, double t, int *rc);

/* Runs one scenario: entries from (seed, rep) (the same for every P_A
 * and link), plans on the lattice L against model m.  0, or with a reason
 * in err RWY_EINVAL (a reference missing or shorter than 2 points, entries
 * that do not fit the window, or a failing cost), RWY_ENOMEM or RWY_EGSL.
 * Free with atc_aug_free (also after a failure). */
int atc_aug_run(const atc_lattice *L, const atc_model *m, const atc_track *ref_si,
                const atc_track *ref_dw, const atc_aug_opts *o, uint64_t seed, uint64_t rep,
                atc_aug_result *out, char *err, size_t errlen);
/* atc_aug_run() planning through the caller's cache (fleet.h), kept
 * from scenario to scenario: it must be for m, and is used as is (its
 * `use`; o->eval.no_cache is not looked at).  The same results. */
struct atc_fleet_cache;
int atc_aug_run_cached(struct atc_fleet_cache *cache, const atc_lattice *L,
                       const atc_model *m, const atc_track *ref_si, const atc_track *ref_dw,
                       const atc_aug_opts *o, uint64_t seed, uint64_t rep, atc_aug_result *out,
                       char *err, size_t errlen);
void atc_aug_free(atc_aug_result *r);

#endif
