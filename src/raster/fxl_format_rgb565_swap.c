/*
 * fxl_format_rgb565_swap.c - the byte-swapped RGB565 pixel format: the
 * RGB565 value of fxl_rgb565 (same rounding and dither) stored high byte
 * first (R4..R0 G5..G3, then G2..G0 B4..B0) on every CPU, which is the
 * byte order ST7789/ILI9341 controllers take over SPI, so the band can go
 * to the wire (or a DMA) as it is. Byte stores: no alignment needed. No
 * Gouraud span loop of its own: the generic span stores its pixels (and
 * RGB565's plane rows draw its plane triangles); per-pixel shading's lit
 * pixels go through put_n.
 */
#include "fxl_format.h"

void fxli_rgb565_swap_pack(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither,
                           int x, int y, uint8_t px[4])
{
    uint16_t v = fxl_rgb565(r, g, b, dither, x, y);

    px[0] = (uint8_t)(v >> 8);
    px[1] = (uint8_t)v;
    px[2] = px[3] = 0;
}

void fxli_rgb565_swap_fill(void *pixels, size_t n, const uint8_t px[4])
{
    uint8_t *p = (uint8_t *)pixels;
    size_t i;

    for (i = 0; i < n; i++) {
        p[2 * i] = px[0];
        p[2 * i + 1] = px[1];
    }
}

void fxli_rgb565_swap_put(const fxl_raster *r, size_t i, int x, int y,
                          fxl_fixed cr, fxl_fixed cg, fxl_fixed cb)
{
    uint8_t *p = (uint8_t *)r->pixels + 2 * i;
    uint16_t v = fxl_rgb565(cr, cg, cb, r->cfg.dither, x, y);

    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
}

/* fxli_rgb565_swap_put on each of n pixels, the packing inline (the
 * per-pixel frame's lit pixels: a call a pixel to fxl_rgb565 cost about
 * as much as the packing). The packing is fxl_format_rgb565.c's pack565
 * (fxl_rgb565: floor(c maxv + th) a channel, c clamped to [0, 2^16], th
 * the dither threshold below 2^16), written here again as that file keeps
 * it static; test_put_n holds put_n to put's bytes (put calls
 * fxl_rgb565). */
void fxli_rgb565_swap_put_n(const fxl_raster *r, int n, const size_t *i,
                            const int *x, const int *y, const fxl_color *c)
{
    uint8_t *pix = (uint8_t *)r->pixels;
    /* line y's threshold row is tab[y & m] (fxli_dither_at) */
    const uint32_t(*tab)[4] = &fxli_dither_thr[r->cfg.dither ? 1 : 0];
    int m = r->cfg.dither ? 3 : 0, j;

    for (j = 0; j < n; j++) {
        uint32_t th = tab[y[j] & m][x[j] & 3];
        uint32_t v = ((((uint32_t)fxli_clamp01(c[j].r) * 31u + th) >> 16) << 11) |
                     ((((uint32_t)fxli_clamp01(c[j].g) * 63u + th) >> 16) << 5) |
                     (((uint32_t)fxli_clamp01(c[j].b) * 31u + th) >> 16);
        uint8_t *p = pix + 2 * i[j];

        p[0] = (uint8_t)(v >> 8); /* high byte first */
        p[1] = (uint8_t)v;
    }
}
