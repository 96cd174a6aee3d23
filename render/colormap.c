/* colormap.c: viridis and a categorical palette. */
#include "colormap.h"

#include <math.h>

static const double viridis[256][3] = {
#include "viridis.inc"
};

rwy_rgb rwy_viridis(double t)
{
    if (!(t > 0))
        t = 0;
    if (t > 1)
        t = 1;
    double x = t * 255;
    int i = (int)floor(x);
    if (i >= 255)
        return (rwy_rgb){ viridis[255][0], viridis[255][1], viridis[255][2] };
    double f = x - i;
    return (rwy_rgb){
        viridis[i][0] + f * (viridis[i + 1][0] - viridis[i][0]),
        viridis[i][1] + f * (viridis[i + 1][1] - viridis[i][1]),
        viridis[i][2] + f * (viridis[i + 1][2] - viridis[i][2]),
    };
}

rwy_rgb rwy_diverging(double t)
{
    /* ColorBrewer 2.0 RdBu, 11 classes (Cynthia Brewer, Apache 2.0),
     * reversed, interpolated in sRGB */
    static const unsigned rdbu_r[11] = {
        0x053061, 0x2166ac, 0x4393c3, 0x92c5de, 0xd1e5f0, 0xf7f7f7,
        0xfddbc7, 0xf4a582, 0xd6604d, 0xb2182b, 0x67001f,
    };
    if (!(t > 0))
        t = 0;
    if (t > 1)
        t = 1;
    double x = t * 10;
    int i = (int)floor(x);
    if (i >= 10)
        return rwy_rgb_hex(rdbu_r[10]);
    rwy_rgb a = rwy_rgb_hex(rdbu_r[i]), b = rwy_rgb_hex(rdbu_r[i + 1]);
    double f = x - i;
    return (rwy_rgb){ a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b) };
}

rwy_rgb rwy_rgb_hex(unsigned hex)
{
    return (rwy_rgb){ ((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0,
                      (hex & 0xff) / 255.0 };
}

rwy_rgb rwy_palette(int i)
{
    /* matplotlib's "tab10" */
    static const unsigned tab10[10] = {
        0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
        0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf,
    };
    return rwy_rgb_hex(tab10[((i % 10) + 10) % 10]);
}

void rwy_set_color(cairo_t *cr, rwy_rgb c, double alpha)
{
    cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}
