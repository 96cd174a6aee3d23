/* lattice.c: primitive tables by Euler integration. */
#include "lattice.h"

#include <math.h>
#include <stdlib.h>

static const double turns[ATC_NTURN] = { 0, -0.025, 0.025, -0.0025, 0.0025 };
static const double climbs[ATC_NCLIMB] = { 0, -0.006, 0.006 };

double atc_angle_diff(double a, double b)
{
    double d = fmod(a - b, 2 * M_PI);
    if (d <= -M_PI)
        d += 2 * M_PI;
    else if (d > M_PI)
        d -= 2 * M_PI;
    return d;
}

static int psi_bin(double psi)
{
    long b = lround(psi / ATC_PSI_BIN) % ATC_PSI_BINS;
    return (int)(b < 0 ? b + ATC_PSI_BINS : b);
}

atc_cell atc_cell_of(double x, double y, double z, double psi)
{
    return (atc_cell){ .ix = (int32_t)lround(x / ATC_CELL_XY),
                       .iy = (int32_t)lround(y / ATC_CELL_XY),
                       .iz = (int32_t)lround(z / ATC_CELL_Z),
                       .ipsi = psi_bin(psi) };
}

bool atc_cell_key(atc_cell c, uint64_t *key)
{
    int64_t x = (int64_t)c.ix + 32768, y = (int64_t)c.iy + 32768, z = (int64_t)c.iz + 512;
    if (x < 0 || x > 65535 || y < 0 || y > 65535 || z < 0 || z > 1023 || c.ipsi < 0 ||
        c.ipsi >= ATC_PSI_BINS)
        return false;
    *key = (uint64_t)x | (uint64_t)y << 16 | (uint64_t)z << 32 | (uint64_t)c.ipsi << 42;
    return true;
}

void atc_cell_centre(atc_cell c, double *x, double *y, double *z, double *psi)
{
    *x = c.ix * ATC_CELL_XY;
    *y = c.iy * ATC_CELL_XY;
    *z = c.iz * ATC_CELL_Z;
    *psi = c.ipsi * ATC_PSI_BIN;
}

/* Euler steps of a primitive from the origin at heading psi; end[] gets
 * the end point and heading change. */
static void integrate(double psi, double w, double om, double end[4])
{
    double x = 0, y = 0, z = 0, psi0 = psi;
    int steps = (int)lround(ATC_PRIM_S / ATC_EULER_S);
    for (int i = 0; i < steps; i++) {
        x += ATC_SPEED * cos(psi) * ATC_EULER_S;
        y += ATC_SPEED * sin(psi) * ATC_EULER_S;
        z += w * ATC_EULER_S;
        psi += om * ATC_EULER_S;
    }
    end[0] = x;
    end[1] = y;
    end[2] = z;
    end[3] = psi - psi0;
}

/* Points of primitive k from the centre of a cell with heading bin b,
 * every `every` Euler steps and at the end, with the rounding to the end
 * cell spread linearly along (so the last point is the successor's
 * centre).  Returns how many; at most ATC_FLY_MAX. */
static size_t points_along(const atc_lattice *L, int b, int k, int every, int last,
                           atc_offset *out, double *t)
{
    int steps = (int)lround(ATC_PRIM_S / ATC_EULER_S);
    double psi = b * ATC_PSI_BIN, end[4];
    integrate(psi, L->climb[k], L->turn[k], end);
    const atc_prim *p = &L->prim[b][k];
    double e[4] = { p->dx * ATC_CELL_XY - end[0], p->dy * ATC_CELL_XY - end[1],
                    p->dz * ATC_CELL_Z - end[2], p->dpsi * ATC_PSI_BIN - end[3] };
    double x = 0, y = 0, z = 0, ppsi = psi;
    size_t n = 0;
    for (int i = 1; i <= last; i++) {
        x += ATC_SPEED * cos(ppsi) * ATC_EULER_S;
        y += ATC_SPEED * sin(ppsi) * ATC_EULER_S;
        z += L->climb[k] * ATC_EULER_S;
        ppsi += L->turn[k] * ATC_EULER_S;
        if (i % every != 0 && i != last)
            continue;
        double f = (double)i / steps;
        if (i == steps)   /* exactly the successor, not a sum of steps */
            out[n] = (atc_offset){ p->dx * ATC_CELL_XY, p->dy * ATC_CELL_XY, p->dz * ATC_CELL_Z,
                                   p->dpsi * ATC_PSI_BIN };
        else
            out[n] = (atc_offset){ x + f * e[0], y + f * e[1], z + f * e[2],
                                   ppsi - psi + f * e[3] };
        t[n++] = i * ATC_EULER_S;
    }
    return n;
}

void atc_lattice_init(atc_lattice *L)
{
    L->min_length = INFINITY;
    L->rate_xy = L->rate_z = L->rate_psi = 0;
    int steps = (int)lround(ATC_PRIM_S / ATC_EULER_S);
    for (int k = 0; k < ATC_NPRIM; k++) {
        L->turn[k] = turns[k % ATC_NTURN];
        L->climb[k] = climbs[k / ATC_NTURN];
    }
    for (int b = 0; b < ATC_PSI_BINS; b++) {
        for (int k = 0; k < ATC_NPRIM; k++) {
            double end[4], len = ATC_PRIM_S * hypot(ATC_SPEED, L->climb[k]);
            integrate(b * ATC_PSI_BIN, L->climb[k], L->turn[k], end);
            atc_prim *p = &L->prim[b][k];
            p->dx = (int16_t)lround(end[0] / ATC_CELL_XY);
            p->dy = (int16_t)lround(end[1] / ATC_CELL_XY);
            p->dz = (int16_t)lround(end[2] / ATC_CELL_Z);
            p->dpsi = (int16_t)lround(end[3] / ATC_PSI_BIN);
            p->length = len;
            atc_offset pts[ATC_FLY_MAX];
            double t[ATC_FLY_MAX];
            int every = (int)lround(ATC_PRIM_S / ATC_COST_SAMPLES / ATC_EULER_S);
            size_t n = points_along(L, b, k, every, steps, pts, t);
            for (size_t i = 0; i < n && i < ATC_COST_SAMPLES; i++)
                L->sample[b][k][i] = pts[i];
            /* every Euler point, for the bounds */
            n = points_along(L, b, k, 1, steps, pts, t);
            for (size_t i = 0; i < n; i++) {
                double f = t[i] / ATC_PRIM_S;
                L->rate_xy = fmax(L->rate_xy, hypot(pts[i].dx, pts[i].dy) / f);
                L->rate_z = fmax(L->rate_z, fabs(pts[i].dz) / f);
                L->rate_psi = fmax(L->rate_psi, fabs(pts[i].dpsi) / f);
            }
            L->min_length = fmin(L->min_length, len);
        }
    }
}

atc_cell atc_lattice_next(const atc_lattice *L, atc_cell c, int k)
{
    const atc_prim *p = &L->prim[c.ipsi][k];
    int b = (c.ipsi + p->dpsi) % ATC_PSI_BINS;
    return (atc_cell){ .ix = c.ix + p->dx, .iy = c.iy + p->dy, .iz = c.iz + p->dz,
                       .ipsi = b < 0 ? b + ATC_PSI_BINS : b };
}

size_t atc_lattice_fly(const atc_lattice *L, atc_cell c, int k, double t0, double dt,
                       double until, atc_point *out)
{
    int every = (int)lround(dt / ATC_EULER_S);
    int last = (int)lround(until / ATC_EULER_S), steps = (int)lround(ATC_PRIM_S / ATC_EULER_S);
    atc_offset pts[ATC_FLY_MAX];
    double t[ATC_FLY_MAX];
    size_t n = points_along(L, c.ipsi, k, every < 1 ? 1 : every,
                            last < 1 ? 1 : last > steps ? steps : last, pts, t);
    double x, y, z, psi;
    atc_cell_centre(c, &x, &y, &z, &psi);
    for (size_t i = 0; i < n; i++)
        out[i] = (atc_point){ .t = t0 + t[i], .x = x + pts[i].dx, .y = y + pts[i].dy,
                              .z = z + pts[i].dz,
                              .psi = fmod(psi + pts[i].dpsi + 4 * M_PI, 2 * M_PI) };
    return n;
}
