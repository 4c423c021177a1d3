/*
 * fxl_format_rgb888.c - the RGB888 pixel format: 3 bytes a pixel, R, G, B,
 * each channel rounded to nearest (no dither: 8 bits leave no visible
 * banding). No span loop of its own: the generic span stores its pixels.
 */
#include "fxl_format.h"

uint8_t fxl_channel8(fxl_fixed c)
{
    /* c * 255 <= 2^24: exact; + 1/2 rounds to nearest */
    return (uint8_t)((fxli_clamp01(c) * 255 + FXL_HALF) >> 16);
}

void fxli_rgb888_pack(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither,
                      int x, int y, uint8_t px[4])
{
    (void)dither;
    (void)x;
    (void)y;
    px[0] = fxl_channel8(r);
    px[1] = fxl_channel8(g);
    px[2] = fxl_channel8(b);
    px[3] = 0;
}

void fxli_rgb888_fill(void *pixels, size_t n, const uint8_t px[4])
{
    uint8_t *p = (uint8_t *)pixels;
    size_t i;

    for (i = 0; i < n; i++) {
        p[3 * i] = px[0];
        p[3 * i + 1] = px[1];
        p[3 * i + 2] = px[2];
    }
}

void fxli_rgb888_put(const fxl_raster *r, size_t i, int x, int y,
                     fxl_fixed cr, fxl_fixed cg, fxl_fixed cb)
{
    uint8_t *p = (uint8_t *)r->pixels + 3 * i;

    (void)x;
    (void)y;
    p[0] = fxl_channel8(cr);
    p[1] = fxl_channel8(cg);
    p[2] = fxl_channel8(cb);
}
