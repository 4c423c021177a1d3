/*
 * fxl_format.c - the table of pixel formats (fxl_format.h) and what uses
 * it for every format alike: clearing a band.
 */
#include "fxl_format.h"

static const fxli_format formats[FXLI_FORMAT_COUNT] = {
    /* indexed by fxl_pixel_format */
    {FXL_PIXEL_BYTES(FXL_PIXEL_RGB888), fxli_rgb888_pack, fxli_rgb888_fill,
     fxli_rgb888_put, 0},
    {FXL_PIXEL_BYTES(FXL_PIXEL_RGB565), fxli_rgb565_pack, fxli_rgb565_fill,
     fxli_rgb565_put, fxli_rgb565_rows_gouraud},
};

/* The table's rows are in the enum's order. */
typedef char fxl_assert_format_order[FXL_PIXEL_RGB888 == 0 &&
                                             FXL_PIXEL_RGB565 == 1
                                         ? 1
                                         : -1];

const fxli_format *fxli_format_of(fxl_pixel_format f)
{
    /* the enum's type may be signed or unsigned: compare as int */
    int i = (int)f;

    return i >= 0 && i < FXLI_FORMAT_COUNT ? &formats[i] : 0;
}

void fxli_clear_band(const fxl_raster *r, int y0, int y1)
{
    size_t n = (size_t)(y1 - y0 + 1) * (size_t)r->cfg.width, i;

    for (i = 0; i < n; i++)
        r->depth[i] = 0xffffu;
    formats[r->cfg.format].fill(r->pixels, n, r->bg);
}
