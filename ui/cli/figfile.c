/* figfile.c: canvas, figure and output file in one step. */
#include "figfile.h"

#include <stdio.h>

#include "../../src/error.h"
#include "outfile.h"

int rwy_figfile_write(const rwy_figfile *ff, const rwy_figure *fig,
                      const rwy_fig_opts *o, char *err, size_t errlen)
{
    rwy_outfile out;
    rwy_canvas cv;
    char why[RWY_ERRLEN];
    const char *opt = ff->opt ? ff->opt : "", *sp = ff->opt ? " " : "";
    if (rwy_outfile_open(&out, ff->path, why, sizeof why) != 0) {
        snprintf(err, errlen, "%s%s%s", opt, sp, why);
        return RWY_EINVAL;
    }
    int rc = rwy_canvas_open(&cv, ff->format, ff->width, ff->height, ff->dpi, out.f,
                             err, errlen);
    if (rc != 0) {
        rwy_outfile_abort(&out);
        return rc;
    }
    if ((rc = fig->draw(&cv, o, err, errlen)) != 0) {
        rwy_canvas_discard(&cv);
        rwy_outfile_abort(&out);
        return rc;
    }
    if (rwy_canvas_close(&cv, why, sizeof why) != 0) {
        snprintf(err, errlen, "%s%s%s: %s", opt, sp, ff->path ? ff->path : "standard output",
                 why);
        rwy_outfile_abort(&out);
        return RWY_EIO;
    }
    if (rwy_outfile_commit(&out, why, sizeof why) != 0) {
        snprintf(err, errlen, "%s%s%s", opt, sp, why);
        return RWY_EIO;
    }
    return 0;
}
