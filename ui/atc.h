/* atc.h: the `rwycap atc` subcommands (one file each, listed in the
 * table of cmd_atc.c) and what they share. */
#ifndef RWY_ATC_H
#define RWY_ATC_H

#include "../src/atc/geo.h"

int atc_cmd_demo(int argc, char **argv);

/* Parses "LAT,LON,ELEV" (degrees, degrees, metres). */
int atc_parse_airport(const char *text, atc_geodetic *g, char *err, size_t errlen);

/* The default airport of the demonstrations: Seattle-Tacoma (KSEA), the
 * reference's. */
#define ATC_DEFAULT_AIRPORT ((atc_geodetic){ 47.4502, -122.3088, 131 })

#endif
