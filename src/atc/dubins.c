/* dubins.c: the six words from turning circles and their tangents.
 *
 * Built geometrically rather than from the normalised closed forms: the
 * centre of the turning circle on the left of a pose is p + rho (-sin psi,
 * cos psi), on the right p + rho (sin psi, -cos psi); the tangent between
 * two circles gives the straight segment's heading, and the arcs are the
 * heading changes.  Every length is then checked by the tests by driving
 * the path. */
#include "dubins.h"
#include "hypot.h"

#include <math.h>

static double mod2pi(double a)
{
    double r = fmod(a, 2 * M_PI);
    return r < 0 ? r + 2 * M_PI : r;
}

static void centre(const double q[3], double rho, int left, double c[2])
{
    double s = left ? 1 : -1;
    c[0] = q[0] - s * rho * sin(q[2]);
    c[1] = q[1] + s * rho * cos(q[2]);
}

const char *atc_dubins_name(atc_dubins_word w)
{
    static const char *names[] = { "LSL", "RSR", "LSR", "RSL", "RLR", "LRL" };
    return w < ATC_DUBINS_WORDS ? names[w] : "?";
}

/* Arc from heading a to heading b turning left (ccw) or right. */
static double arc(double a, double b, int left)
{
    return left ? mod2pi(b - a) : mod2pi(a - b);
}

static bool csc(const double q0[3], const double q1[3], double rho, int l0, int l1,
                double seg[3])
{
    double c0[2], c1[2];
    centre(q0, rho, l0, c0);
    centre(q1, rho, l1, c1);
    double dx = c1[0] - c0[0], dy = c1[1] - c0[1];
    double d = atc_hypot(dx, dy), th = atan2(dy, dx);
    double phi, len;
    if (l0 == l1) {
        phi = th;     /* outer tangent runs parallel to the centres' line */
        len = d;
    } else {
        if (d < 2 * rho)
            return false;
        len = sqrt(fmax(d * d - 4 * rho * rho, 0));
        /* inner tangent: c1 - c0 = rotate((len, -+2 rho), phi) */
        phi = l0 ? th + atan2(2 * rho, len) : th - atan2(2 * rho, len);
    }
    seg[0] = rho * arc(q0[2], phi, l0);
    seg[1] = len;
    seg[2] = rho * arc(phi, q1[2], l1);
    return true;
}

/* Left-right-left (outer = 1) or right-left-right: a middle circle
 * touching both end circles. */
static bool ccc(const double q0[3], const double q1[3], double rho, int outer_left,
                double seg[3])
{
    double c0[2], c1[2];
    centre(q0, rho, outer_left, c0);
    centre(q1, rho, outer_left, c1);
    double dx = c1[0] - c0[0], dy = c1[1] - c0[1];
    double d = atc_hypot(dx, dy);
    if (d > 4 * rho)
        return false;
    double h = sqrt(fmax(4 * rho * rho - d * d / 4, 0));
    double ux = d > 0 ? dx / d : 1, uy = d > 0 ? dy / d : 0;
    bool found = false;
    for (int side = -1; side <= 1; side += 2) {
        double cm[2] = { (c0[0] + c1[0]) / 2 - side * h * uy,
                         (c0[1] + c1[1]) / 2 + side * h * ux };
        /* heading where the end circle touches the middle one: the
         * contact point is midway, the centre of a left circle lies at
         * rho (-sin, cos) from it, of a right one at rho (sin, -cos) */
        double s = outer_left ? 1 : -1;
        double ax = (cm[0] - c0[0]) / (2 * rho), ay = (cm[1] - c0[1]) / (2 * rho);
        double psi1 = atan2(s * ax, -s * ay);
        double bx = (c1[0] - cm[0]) / (2 * rho), by = (c1[1] - cm[1]) / (2 * rho);
        double psi2 = atan2(-s * bx, s * by);
        double t[3] = { rho * arc(q0[2], psi1, outer_left),
                        rho * arc(psi1, psi2, !outer_left),
                        rho * arc(psi2, q1[2], outer_left) };
        if (!found || t[0] + t[1] + t[2] < seg[0] + seg[1] + seg[2]) {
            seg[0] = t[0];
            seg[1] = t[1];
            seg[2] = t[2];
            found = true;
        }
    }
    return found;
}

bool atc_dubins_word_path(const double q0[3], const double q1[3], double rho,
                          atc_dubins_word w, atc_dubins_path *p)
{
    p->q0[0] = q0[0];
    p->q0[1] = q0[1];
    p->q0[2] = q0[2];
    p->rho = rho;
    p->word = w;
    switch (w) {
    case ATC_LSL: return csc(q0, q1, rho, 1, 1, p->seg);
    case ATC_RSR: return csc(q0, q1, rho, 0, 0, p->seg);
    case ATC_LSR: return csc(q0, q1, rho, 1, 0, p->seg);
    case ATC_RSL: return csc(q0, q1, rho, 0, 1, p->seg);
    case ATC_LRL: return ccc(q0, q1, rho, 1, p->seg);
    case ATC_RLR: return ccc(q0, q1, rho, 0, p->seg);
    default: return false;
    }
}

double atc_dubins_path_length(const atc_dubins_path *p)
{
    return p->seg[0] + p->seg[1] + p->seg[2];
}

int atc_dubins_shortest(const double q0[3], const double q1[3], double rho,
                        atc_dubins_path *p)
{
    if (!(rho > 0))
        return RWY_EINVAL;
    bool found = false;
    for (int w = 0; w < ATC_DUBINS_WORDS; w++) {
        atc_dubins_path c;
        if (atc_dubins_word_path(q0, q1, rho, (atc_dubins_word)w, &c) &&
            (!found || atc_dubins_path_length(&c) < atc_dubins_path_length(p))) {
            *p = c;
            found = true;
        }
    }
    /* LSL and RSR always exist, so found is true here */
    return 0;
}

double atc_dubins_length(const double q0[3], const double q1[3], double rho)
{
    atc_dubins_path p;
    if (atc_dubins_shortest(q0, q1, rho, &p) != 0)
        return NAN;
    return atc_dubins_path_length(&p);
}

double atc_dubins_bound(const double q0[3], const double q1[3], double rho)
{
    double d = atc_hypot(q1[0] - q0[0], q1[1] - q0[1]);
    return (d + 2 * rho + 4 * M_PI * rho) * (1 + 1e-9) + 1e-6 * rho;
}

/* Segment kinds of each word: +1 left, -1 right, 0 straight. */
static const int kinds[ATC_DUBINS_WORDS][3] = {
    [ATC_LSL] = { 1, 0, 1 },  [ATC_RSR] = { -1, 0, -1 }, [ATC_LSR] = { 1, 0, -1 },
    [ATC_RSL] = { -1, 0, 1 }, [ATC_RLR] = { -1, 1, -1 }, [ATC_LRL] = { 1, -1, 1 },
};

static void drive(double q[3], int kind, double len, double rho)
{
    if (kind == 0) {
        q[0] += len * cos(q[2]);
        q[1] += len * sin(q[2]);
        return;
    }
    double dpsi = kind * len / rho;
    /* exact arc: the chord from the turning centre */
    q[0] += kind * rho * (sin(q[2] + dpsi) - sin(q[2]));
    q[1] -= kind * rho * (cos(q[2] + dpsi) - cos(q[2]));
    q[2] += dpsi;
}

void atc_dubins_sample(const atc_dubins_path *p, double s, double q[3])
{
    q[0] = p->q0[0];
    q[1] = p->q0[1];
    q[2] = p->q0[2];
    if (s < 0)
        s = 0;
    for (int i = 0; i < 3; i++) {
        double len = fmin(s, p->seg[i]);
        drive(q, kinds[p->word][i], len, p->rho);
        s -= len;
        if (s <= 0)
            break;
    }
    q[2] = mod2pi(q[2]);
}
