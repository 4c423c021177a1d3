/*
 * tri_draw.h - draws triangles through fxli_raster_triangle with one build
 * of the library, so that a test can draw the same triangles with the
 * library as built and with a copy of it built another way, in one binary.
 * tri_draw.c is compiled twice (mk/libcopy.mk): tri_draw_lib with the
 * library as built, tri_draw_copy with the forced-include renaming header
 * (and the options) of the library copy it is linked with, so its
 * fxl_raster_init, fxli_clear_band and fxli_raster_triangle are the
 * copy's. Users: test_plane (a copy with FXL_RASTER_AFFINE=0, mk/render.mk)
 * and test_lit (a copy with the spans of tests/unit/lit_ref_span.c,
 * mk/lit.mk).
 */
#ifndef TRI_DRAW_H
#define TRI_DRAW_H

#include <stdint.h>

#include "fixlight/fixlight.h"
#include "../../src/raster/fxl_raster_internal.h" /* fxl_svert */

/* The frame: one band of width x height pixels, cleared (black, depth
 * 0xffff) before the triangles are drawn, no culling. */
typedef struct {
    int width, height;
    fxl_pixel_format format;
    fxl_shading shading;
    int dither;
    const fxl_program *prog; /* FXL_SHADE_PIXEL's; else NULL */
    int nv;                  /* varyings a vertex (fxl_tri_ctx.nv) */
    int has_vcolor;          /* per-pixel: v[6..8] is a vertex colour */
} tri_frame;

/* Draws triangles t[0..n-1] (3 projected vertices each: x, y in 1/16
 * pixel, z 0..65535, clip w Q16.16 > 0, f->nv varyings) into frame f:
 * pix gets the band's bytes (FXL_PIXEL_BYTES(f->format) a pixel), dep its
 * depth. Nothing is drawn if fxl_raster_init refuses f. */
typedef void tri_draw_fn(const tri_frame *f, const fxl_svert (*t)[3], int n,
                         uint8_t *pix, uint16_t *dep);

tri_draw_fn tri_draw_lib;  /* the library as built */
tri_draw_fn tri_draw_copy; /* the renamed copy the test links */

#endif
