/*
 * lit_ref_rows.c - tests/unit/test_lit.c's reference (mk/lit.mk), with
 * lit_ref_span.c: fxli_lit_rows as the set-up drew a per-pixel triangle
 * before it had rows of its own (main 8743e61's draw_rows in
 * src/raster/fxl_raster_setup.c): the walk's lines, each by the reference's
 * fxli_draw_span, which set up the triangle's part again for every span.
 */
#include "fxl_raster_tri.h"

void fxli_lit_rows(const fxl_tri_ctx *c, const fxl_tri *t, int py0, int py1)
{
    fxli_walk w;
    int py, lo, hi;

    fxli_walk_init(&w, t, py0, c->r->cfg.width);
    for (py = py0; py <= py1; py++)
        if (fxli_walk_line(&w, &lo, &hi))
            fxli_draw_span(c, t, py, lo, hi);
}
