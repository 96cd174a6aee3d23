/* pairs.h: how far apart two landings must be, the one pair rule that the
 * engine, the closed forms, the effective rates, the reports, the live
 * view and the figures all take from here (doc/model.md, part 2,
 * "Separation physics").
 *
 * For a leader of class i and a trailer of class j (Blumstein 1959):
 *   T_mu(i, j) = d_ij / g_j                              v_i <= v_j, closing
 *              = d_ij / g_j + gamma (1/g_j - 1/g_i)       v_i >  v_j, opening
 * d_ij the wake table's minimum [nm] (the minimum radar separation where
 * the table has none), v the approach airspeeds, g = v - headwind the
 * ground speeds over the common approach path gamma; time-based
 * separation keeps every pair's zero-wind time.  A pair is then
 * max(T_mu(i, j), the leader's runway occupancy) apart.  Without a fleet
 * there is one class whose T_mu is --tsep, a distance flown at --vref: a
 * headwind under distance separation stretches it by vref / (vref -
 * headwind).
 *
 * The merge point is where the common path begins, for both streams.
 * Slot times (the schedule S) are threshold crossings less gamma / g_ref,
 * g_ref = vref - headwind: with every class at vref they are the merge
 * point's times, the paper's.  A downwind aircraft of class c whose turn
 * ends at the merge point at m takes the slot m + off[c].
 *
 * A rwy_pairs is a plain value computed from a rwy_params.
 */
#ifndef RWY_PAIRS_H
#define RWY_PAIRS_H

#include <stdbool.h>

#include "params.h"

typedef struct rwy_pairs {
    int n;                              /* classes: the wake table's with a
                                           fleet, else 1 */
    double mu[RWY_NCLASS][RWY_NCLASS];  /* T_mu [s] by [leader][trailer]; 0
                                           beyond n (T_sep throughout
                                           without a fleet) */
    double kt[RWY_NCLASS];              /* approach airspeeds [kt] */
    double gs[RWY_NCLASS];              /* ground speeds [kt] */
    double off[RWY_NCLASS];             /* a downwind slot less its merge [s] */
    double rot_mean[RWY_NCLASS];        /* each class's occupancy law: */
    double rot_sd[RWY_NCLASS];          /* mean 0 for none */
    bool rot_on;                        /* any class has one */
    bool rot_each;                      /* laws per class, not one for all */
    double share[2][RWY_NCLASS];        /* [0] straight-in, [1] downwind */
    bool drawn[2];                      /* the stream draws its classes */
    int only[2];                        /* else all of this class */
} rwy_pairs;

/* The pairs of p.  0, or -1 where p does not make them (a class no table
 * has, a stream that needs a reference class the table lacks, a ground
 * speed not above 0): rwy_params_check() refuses such p and says why. */
int rwy_pairs_init(rwy_pairs *q, const rwy_params *p);

/* T_mu of every pair of table w [s] at p's speeds, wind and rule (the
 * fleets aside: a trace's table may not be p's).  0, or -1 when a ground
 * speed is not above 0. */
int rwy_pairs_table(const rwy_params *p, const rwy_wake *w,
                    double mu[RWY_NCLASS][RWY_NCLASS]);

/* Whether class c lands in either stream. */
bool rwy_pairs_used(const rwy_pairs *q, int c);

/* E[max(T_mu, ROT of the leader)] over a stream's pairs (dw: the downwind
 * one's) [s], the occupancy's truncated normal integrated exactly. */
double rwy_pairs_mean(const rwy_pairs *q, bool dw);

/* E[max(c, X)] for X the occupancy law N(m, sd^2) truncated to [max(0, m
 * - 4 sd), m + 4 sd] (c itself for m 0). */
double rwy_pairs_mean_max(double c, double m, double sd);

/* The closest pair among the classes that land [s] (dt must stay well
 * below it). */
double rwy_pairs_least(const rwy_pairs *q);

/* The widest room a slot can ask behind it [s]: the largest T_mu of the
 * table and the longest occupancy. */
double rwy_pairs_widest(const rwy_pairs *q);
/* The latest a downwind slot can lie after its merge [s]: the largest
 * offset of a class that lands, 0 at the least. */
double rwy_pairs_lead(const rwy_pairs *q);

/* ---- on rwy_params ------------------------------------------------------------ */

/* T_mu of every pair [s] (rwy_pairs.mu). */
void rwy_params_mu(const rwy_params *p, double mu[RWY_NCLASS][RWY_NCLASS]);
/* A stream's shares by the class index of p's wake table (rwy_pairs.share).
 * 0, or -1 as rwy_pairs_init(). */
int rwy_params_shares(const rwy_params *p, bool dw, double out[RWY_NCLASS]);
/* The expected separation within the straight-in stream (dw false) or the
 * downwind one [s]: T_sep without a fleet, occupancy or headwind. */
double rwy_params_sep_mean_stream(const rwy_params *p, bool dw);
double rwy_params_sep_mean(const rwy_params *p);
/* The one class's T_mu without a fleet: T_sep, under distance separation
 * stretched by a headwind. */
double rwy_params_tsep_eff(const rwy_params *p);

/* A stream's effective rate beta = 3600 / (E[its pair separation] +
 * 3600 / Lambda) [1/h], and back: Lambda for beta, NAN unless 0 < beta <
 * its ceiling 3600 / E (rwy_params_beta_top).  Without a fleet,
 * occupancy or headwind the paper's beta = 1 / (T_sep + 1/Lambda). */
double rwy_params_beta(const rwy_params *p, bool dw, double lambda_per_h);
double rwy_params_lambda(const rwy_params *p, bool dw, double beta_per_h);
double rwy_params_beta_top(const rwy_params *p, bool dw);

#endif
