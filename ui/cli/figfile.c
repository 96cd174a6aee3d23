/* figfile.c: canvas, figure and output file in one step. */
#include "figfile.h"

#include <stdio.h>

#include "../../render/layout.h"
#include "../../src/error.h"
#include "outfile.h"

/* "OPT PATH: why" into err. */
static int fail_on(const char *opt, const char *why, int code, char *err, size_t errlen)
{
    return rwy_fail(err, errlen, code, "%s%s%s", opt ? opt : "", opt ? " " : "", why);
}

int rwy_figfile_write(const rwy_figfile *ff, const rwy_figure *fig,
                      const rwy_fig_opts *o, char *err, size_t errlen)
{
    rwy_outfile out = { .slot = -1 }, lay_out = { .slot = -1 };
    rwy_canvas cv;
    rwy_layout lay;
    char why[RWY_ERRLEN];
    int rc;
    rwy_layout_init(&lay, ff->format == RWY_OUT_PNG ? 1 : ff->dpi / 72.0);
    /* the layout report only with a figure drawn whole: both files or none */
    if (rwy_outfile_open(&out, ff->path, why, sizeof why) != 0)
        return fail_on(ff->opt, why, RWY_EINVAL, err, errlen);
    if (ff->layout_path && rwy_outfile_open(&lay_out, ff->layout_path, why, sizeof why) != 0) {
        rwy_outfile_abort(&out);
        return fail_on(ff->layout_opt, why, RWY_EINVAL, err, errlen);
    }
    if ((rc = rwy_canvas_open(&cv, ff->format, ff->width, ff->height, ff->dpi, out.f,
                              err, errlen)) != 0)
        goto fail;
    if (ff->layout_path && rwy_layout_attach(cv.cr, &lay) != 0) {
        rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
        rwy_canvas_discard(&cv);
        goto fail;
    }
    if ((rc = rwy_figure_draw(fig, &cv, o, err, errlen)) != 0) {
        rwy_canvas_discard(&cv);
        goto fail;
    }
    /* the canvas goes before its context's layout */
    if (ff->layout_path)
        rwy_layout_attach(cv.cr, NULL);
    if (rwy_canvas_close(&cv, why, sizeof why) != 0) {
        rc = rwy_fail(err, errlen, RWY_EIO, "%s%s%s: %s", ff->opt ? ff->opt : "",
                      ff->opt ? " " : "", ff->path ? ff->path : "standard output", why);
        goto fail;
    }
    if (ff->layout_path) {
        if (lay.failed) {
            rc = rwy_fail(err, errlen, RWY_ENOMEM, "out of memory");
            goto fail;
        }
        if (rwy_layout_write_json(&lay, ff->width, ff->height, lay_out.f) != 0) {
            rc = rwy_fail(err, errlen, RWY_EIO, "%s %s: write error", ff->layout_opt,
                          ff->layout_path);
            goto fail;
        }
    }
    if (rwy_outfile_finish(&out, why, sizeof why) != 0) {
        rc = fail_on(ff->opt, why, RWY_EIO, err, errlen);
        goto fail;
    }
    if (ff->layout_path && rwy_outfile_finish(&lay_out, why, sizeof why) != 0) {
        rc = fail_on(ff->layout_opt, why, RWY_EIO, err, errlen);
        goto fail;
    }
    if (rwy_outfile_place(&out, why, sizeof why) != 0) {
        rc = fail_on(ff->opt, why, RWY_EIO, err, errlen);
        goto fail;
    }
    if (ff->layout_path && rwy_outfile_place(&lay_out, why, sizeof why) != 0) {
        rc = fail_on(ff->layout_opt, why, RWY_EIO, err, errlen);
        goto fail;
    }
    rwy_layout_free(&lay);
    return 0;
fail:
    rwy_layout_free(&lay);
    rwy_outfile_abort(&out);
    if (ff->layout_path)
        rwy_outfile_abort(&lay_out);
    return rc;
}
