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

void atc_cell_centre(atc_cell c, double *x, double *y, double *z, double *psi)
{
    *x = c.ix * ATC_CELL_XY;
    *y = c.iy * ATC_CELL_XY;
    *z = c.iz * ATC_CELL_Z;
    *psi = c.ipsi * ATC_PSI_BIN;
}

/* The primitive from the origin at heading psi: end point and length. */
static void integrate(double psi, double w, double om, double end[4], double *len)
{
    double x = 0, y = 0, z = 0;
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
    end[3] = psi;
    *len = ATC_PRIM_S * hypot(ATC_SPEED, w);
}

void atc_lattice_init(atc_lattice *L)
{
    L->min_length = INFINITY;
    L->max_step_xy = 0;
    L->max_dz = 0;
    L->max_dpsi = 0;
    for (int k = 0; k < ATC_NPRIM; k++) {
        L->turn[k] = turns[k % ATC_NTURN];
        L->climb[k] = climbs[k / ATC_NTURN];
    }
    for (int b = 0; b < ATC_PSI_BINS; b++) {
        for (int k = 0; k < ATC_NPRIM; k++) {
            double end[4], len;
            integrate(b * ATC_PSI_BIN, L->climb[k], L->turn[k], end, &len);
            atc_prim *p = &L->prim[b][k];
            p->dx = (int16_t)lround(end[0] / ATC_CELL_XY);
            p->dy = (int16_t)lround(end[1] / ATC_CELL_XY);
            p->dz = (int16_t)lround(end[2] / ATC_CELL_Z);
            p->dpsi = (int16_t)lround((end[3] - b * ATC_PSI_BIN) / ATC_PSI_BIN);
            p->length = len;
            L->min_length = fmin(L->min_length, len);
            L->max_step_xy = fmax(L->max_step_xy, hypot(p->dx, p->dy) * ATC_CELL_XY);
            if (abs(p->dz) > L->max_dz)
                L->max_dz = abs(p->dz);
            if (abs(p->dpsi) > L->max_dpsi)
                L->max_dpsi = abs(p->dpsi);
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
                       atc_point *out)
{
    int steps = (int)lround(ATC_PRIM_S / ATC_EULER_S);
    int every = (int)lround(dt / ATC_EULER_S);
    if (every < 1)
        every = 1;
    double x, y, z, psi;
    atc_cell_centre(c, &x, &y, &z, &psi);
    double end[4], len;
    integrate(psi, L->climb[k], L->turn[k], end, &len);
    const atc_prim *p = &L->prim[c.ipsi][k];
    /* the rounding to the end cell, spread along the primitive */
    double ex = p->dx * ATC_CELL_XY - end[0], ey = p->dy * ATC_CELL_XY - end[1];
    double ez = p->dz * ATC_CELL_Z - end[2], epsi = p->dpsi * ATC_PSI_BIN - (end[3] - psi);
    double px = 0, py = 0, pz = 0, ppsi = psi;
    size_t n = 0;
    for (int i = 1; i <= steps; i++) {
        px += ATC_SPEED * cos(ppsi) * ATC_EULER_S;
        py += ATC_SPEED * sin(ppsi) * ATC_EULER_S;
        pz += L->climb[k] * ATC_EULER_S;
        ppsi += L->turn[k] * ATC_EULER_S;
        if (i % every != 0 && i != steps)
            continue;
        double f = (double)i / steps;
        out[n++] = (atc_point){ .t = t0 + i * ATC_EULER_S,
                                .x = x + px + f * ex,
                                .y = y + py + f * ey,
                                .z = z + pz + f * ez,
                                .psi = fmod(ppsi + f * epsi + 4 * M_PI, 2 * M_PI) };
    }
    return n;
}
