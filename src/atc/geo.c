/* geo.c: WGS-84 to ECEF to ENU and back. */
#include "geo.h"

#include <math.h>

#define WGS84_A 6378137.0
#define WGS84_F (1.0 / 298.257223563)
#define WGS84_E2 (WGS84_F * (2 - WGS84_F))
#define DEG (M_PI / 180)

void atc_geodetic_to_ecef(atc_geodetic g, double xyz[3])
{
    double phi = g.lat * DEG, lam = g.lon * DEG, s = sin(phi);
    double n = WGS84_A / sqrt(1 - WGS84_E2 * s * s);
    xyz[0] = (n + g.h) * cos(phi) * cos(lam);
    xyz[1] = (n + g.h) * cos(phi) * sin(lam);
    xyz[2] = (n * (1 - WGS84_E2) + g.h) * s;
}

atc_geodetic atc_ecef_to_geodetic(const double xyz[3])
{
    /* iterate on latitude; converges to below a micrometre in a few rounds
     * anywhere near the surface */
    double x = xyz[0], y = xyz[1], z = xyz[2], p = hypot(x, y);
    double lam = atan2(y, x), phi = atan2(z, p * (1 - WGS84_E2)), h = 0;
    for (int i = 0; i < 10; i++) {
        double s = sin(phi), n = WGS84_A / sqrt(1 - WGS84_E2 * s * s);
        h = p / cos(phi) - n;
        double next = atan2(z, p * (1 - WGS84_E2 * n / (n + h)));
        if (fabs(next - phi) < 1e-15) {
            phi = next;
            break;
        }
        phi = next;
    }
    double s = sin(phi), n = WGS84_A / sqrt(1 - WGS84_E2 * s * s);
    h = p / cos(phi) - n;
    return (atc_geodetic){ phi / DEG, lam / DEG, h };
}

atc_enu atc_to_enu(atc_geodetic ref, atc_geodetic g)
{
    double a[3], b[3];
    atc_geodetic_to_ecef(ref, a);
    atc_geodetic_to_ecef(g, b);
    double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
    double phi = ref.lat * DEG, lam = ref.lon * DEG;
    double sp = sin(phi), cp = cos(phi), sl = sin(lam), cl = cos(lam);
    return (atc_enu){
        (-sl * dx + cl * dy) / 1000,
        (-sp * cl * dx - sp * sl * dy + cp * dz) / 1000,
        (cp * cl * dx + cp * sl * dy + sp * dz) / 1000,
    };
}

atc_geodetic atc_from_enu(atc_geodetic ref, atc_enu p)
{
    double a[3];
    atc_geodetic_to_ecef(ref, a);
    double phi = ref.lat * DEG, lam = ref.lon * DEG;
    double sp = sin(phi), cp = cos(phi), sl = sin(lam), cl = cos(lam);
    double e = p.e * 1000, n = p.n * 1000, u = p.u * 1000;
    double xyz[3] = {
        a[0] - sl * e - sp * cl * n + cp * cl * u,
        a[1] + cl * e - sp * sl * n + cp * sl * u,
        a[2] + cp * n + sp * u,
    };
    return atc_ecef_to_geodetic(xyz);
}
