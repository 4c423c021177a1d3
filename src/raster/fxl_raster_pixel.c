/*
 * fxl_raster_pixel.c - colours to pixels: RGB888, RGB565 with rounding or
 * 4x4 ordered dithering, and clearing a band.
 */
#include "fxl_raster_internal.h"

/* 4x4 Bayer matrix: the threshold of pixel (x, y) is (B + 0.5) / 16. */
const uint8_t fxli_bayer4[4][4] = {
    {0, 8, 2, 10},
    {12, 4, 14, 6},
    {3, 11, 1, 9},
    {15, 7, 13, 5},
};

static fxl_fixed clamp01(fxl_fixed c)
{
    return c < 0 ? 0 : c > FXL_ONE ? FXL_ONE : c;
}

uint8_t fxl_channel8(fxl_fixed c)
{
    /* c * 255 <= 2^24: exact; + 1/2 rounds to nearest */
    return (uint8_t)((clamp01(c) * 255 + FXL_HALF) >> 16);
}

/* c in [0, 1] to 0..maxv with threshold thr (Q16.16 in (0, 1)):
 * floor(c * maxv + thr). */
static uint32_t quant(fxl_fixed c, uint32_t maxv, uint32_t thr)
{
    uint32_t v = ((uint32_t)clamp01(c) * maxv + thr) >> 16;
    return v > maxv ? maxv : v;
}

uint16_t fxl_rgb565(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither, int x,
                    int y)
{
    uint32_t thr = FXL_HALF;

    if (dither)
        thr = (uint32_t)fxli_bayer4[y & 3][x & 3] * 4096u + 2048u;
    return (uint16_t)((quant(r, 31, thr) << 11) | (quant(g, 63, thr) << 5) |
                      quant(b, 31, thr));
}

void fxli_put_pixel(const fxl_raster *r, size_t i, int x, int y, fxl_fixed cr,
                   fxl_fixed cg, fxl_fixed cb)
{
    if (r->cfg.format == FXL_PIXEL_RGB565) {
        ((uint16_t *)r->pixels)[i] = fxl_rgb565(cr, cg, cb, r->cfg.dither, x, y);
    } else {
        uint8_t *p = (uint8_t *)r->pixels + 3 * i;
        p[0] = fxl_channel8(cr);
        p[1] = fxl_channel8(cg);
        p[2] = fxl_channel8(cb);
    }
}

void fxli_clear_band(const fxl_raster *r, int y0, int y1)
{
    size_t n = (size_t)(y1 - y0 + 1) * (size_t)r->cfg.width, i;

    for (i = 0; i < n; i++)
        r->depth[i] = 0xffffu;
    if (r->cfg.format == FXL_PIXEL_RGB565) {
        uint16_t *p = (uint16_t *)r->pixels;
        for (i = 0; i < n; i++)
            p[i] = (uint16_t)r->bg565;
    } else {
        uint8_t *p = (uint8_t *)r->pixels;
        for (i = 0; i < n; i++) {
            p[3 * i] = r->bg888[0];
            p[3 * i + 1] = r->bg888[1];
            p[3 * i + 2] = r->bg888[2];
        }
    }
}
