/* dubins.h: shortest paths of a car that only drives forward and turns no
 * tighter than radius rho (Dubins, 1957), between poses (x, y, psi) with
 * psi counter-clockwise from the x axis.  The shortest path is one of six
 * words of at most three segments, L(eft)/R(ight) arcs and S(traight).
 *
 * The planner's heuristic uses the length; the tests and the figures use
 * the path itself (atc_dubins_sample).  No allocation anywhere.
 */
#ifndef ATC_DUBINS_H
#define ATC_DUBINS_H

#include <stdbool.h>

#include "../error.h"

typedef enum atc_dubins_word {
    ATC_LSL, ATC_RSR, ATC_LSR, ATC_RSL, ATC_RLR, ATC_LRL,
    ATC_DUBINS_WORDS
} atc_dubins_word;

typedef struct atc_dubins_path {
    double q0[3];          /* start pose */
    double rho;
    atc_dubins_word word;
    double seg[3];         /* segment lengths, same unit as rho */
} atc_dubins_path;

/* The word's three letters, "LSL" ... */
const char *atc_dubins_name(atc_dubins_word w);

/* The path of one word from q0 to q1: true when that word can join them
 * (CSC words always can when the circles allow a tangent; CCC words need
 * the circles' centres within 4 rho).  Of the two CCC solutions, the
 * shorter. */
bool atc_dubins_word_path(const double q0[3], const double q1[3], double rho,
                          atc_dubins_word w, atc_dubins_path *p);

/* The shortest of the six: 0, or RWY_EINVAL unless rho > 0. */
int atc_dubins_shortest(const double q0[3], const double q1[3], double rho,
                        atc_dubins_path *p);

/* Shortest length only. */
double atc_dubins_length(const double q0[3], const double q1[3], double rho);

/* A cheap upper bound on atc_dubins_length() as computed (rounding
 * included), for rho > 0: LSL is never longer than its two arcs of at
 * most 2 pi rho and the distance of its circles' centres, at most the
 * poses' distance + 2 rho; plus a margin far above the rounding. */
double atc_dubins_bound(const double q0[3], const double q1[3], double rho);

double atc_dubins_path_length(const atc_dubins_path *p);

/* The pose at arc length s along the path (s clamped to [0, length]). */
void atc_dubins_sample(const atc_dubins_path *p, double s, double q[3]);

#endif
