/* figfile.h: a figure drawn into a file whole (or not at all), for the
 * render command and the live view alike. */
#ifndef RWY_FIGFILE_H
#define RWY_FIGFILE_H

#include <stddef.h>

#include "../../render/figure.h"

typedef struct rwy_figfile {
    const char *path;        /* "-": standard output */
    const char *opt;         /* the option naming path, for messages, or NULL */
    rwy_out_format format;
    int width, height;       /* pixels at dpi */
    double dpi;
    const char *layout_path; /* also the layout report (render/layout.h), or NULL */
    const char *layout_opt;  /* the option naming it */
} rwy_figfile;

/* Draws fig with o into the file, and its layout report when asked (both
 * appear, or neither).  0, or an RWY_E* code with the reason
 * in err: RWY_EINVAL for a path that cannot be written ("OPT PATH:
 * reason"), the canvas's or the figure's own code (RWY_EINPUT for bad
 * input), RWY_EIO when writing failed. */
int rwy_figfile_write(const rwy_figfile *ff, const rwy_figure *fig,
                      const rwy_fig_opts *o, char *err, size_t errlen);

#endif
