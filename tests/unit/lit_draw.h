/*
 * lit_draw.h - test_lit's drawing helper (lit_draw.c), compiled twice:
 * lit_draw_on with the library as built and lit_draw_off with a copy of
 * the library whose spans are tests/unit/lit_ref_span.c (the spans before
 * per-pixel shading had its own) and whose symbols are renamed (mk/lit.mk).
 */
#ifndef LIT_DRAW_H
#define LIT_DRAW_H

#include <stdint.h>

#include "fixlight/fixlight.h"

#define LD_W 80
#define LD_H 48

/* A projected vertex as the rasteriser takes it (fxl_svert): x, y in 1/16
 * pixel, z 0..65535, clip w Q16.16 (> 0), per-pixel shading's varyings
 * (eye position, normal, vertex colour). */
typedef struct {
    int32_t x, y, z, w;
    int32_t v[9];
} ld_vert;

/* Draws triangles t[0..n-1] lit per pixel by prog (vertex colours read
 * when vcolor) into a cleared LD_W x LD_H RGB888 frame of one band (no
 * culling): pix gets its bytes, dep its depth. */
void lit_draw_on(const ld_vert (*t)[3], int n, int vcolor,
                 const fxl_program *prog, uint8_t *pix, uint16_t *dep);
void lit_draw_off(const ld_vert (*t)[3], int n, int vcolor,
                  const fxl_program *prog, uint8_t *pix, uint16_t *dep);

#endif
