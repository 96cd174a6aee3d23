/* geo.h: WGS-84 geodetic coordinates and a local east-north-up frame.
 * Geodetic: latitude and longitude in degrees, height in metres above the
 * ellipsoid; ENU: kilometres east, north and up from a reference point. */
#ifndef ATC_GEO_H
#define ATC_GEO_H

typedef struct atc_geodetic {
    double lat, lon, h;    /* deg, deg, m */
} atc_geodetic;

typedef struct atc_enu {
    double e, n, u;        /* km */
} atc_enu;

/* Earth-centred, Earth-fixed coordinates [m]. */
void atc_geodetic_to_ecef(atc_geodetic g, double xyz[3]);
atc_geodetic atc_ecef_to_geodetic(const double xyz[3]);

/* The point g seen from the reference point ref, and back. */
atc_enu atc_to_enu(atc_geodetic ref, atc_geodetic g);
atc_geodetic atc_from_enu(atc_geodetic ref, atc_enu p);

#endif
