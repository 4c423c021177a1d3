/*
 * plane_draw.h - test_plane's drawing helper (plane_draw.c), compiled twice:
 * plane_draw_on with the library as built (FXL_RASTER_AFFINE as
 * fxl_config.h sets it) and plane_draw_off with a copy of the library
 * built with FXL_RASTER_AFFINE=0 and its symbols renamed (mk/render.mk), so
 * that one test binary draws the same triangles both ways.
 */
#ifndef PLANE_DRAW_H
#define PLANE_DRAW_H

#include <stdint.h>

#include "fixlight/fxl_raster.h"

#define PD_W 96
#define PD_H 64

/* A projected vertex as the rasteriser takes it (fxl_svert): x, y in 1/16
 * pixel, z 0..65535, clip w Q16.16 (> 0), colour Q16.16 in 0..65535. */
typedef struct {
    int32_t x, y, z, w;
    int32_t c[3];
} pd_vert;

/* Draws triangles t[0..n-1] (3 vertices each) into a cleared PD_W x PD_H
 * frame (one band, black, Gouraud, no culling) of format fmt (RGB888,
 * RGB565 or RGB565_SWAP), dithered or not: pix gets the band's bytes
 * (FXL_PIXEL_BYTES(fmt) a pixel), dep its depth. */
void plane_draw_on(const pd_vert (*t)[3], int n, fxl_pixel_format fmt,
                   int dither, uint8_t *pix, uint16_t *dep);
void plane_draw_off(const pd_vert (*t)[3], int n, fxl_pixel_format fmt,
                    int dither, uint8_t *pix, uint16_t *dep);

#endif
