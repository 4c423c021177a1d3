/*
 * tri_draw.c - see tri_draw.h. TRI_DRAW_NAME is the function's name
 * (tri_draw_lib or tri_draw_copy): the copy's is compiled with the
 * renaming header and options of the library copy it links
 * (mk/libcopy.mk), so every library function it calls is that copy's.
 */
#include <string.h>

#include "tri_draw.h"

void TRI_DRAW_NAME(const tri_frame *f, const fxl_svert (*t)[3], int n,
                   uint8_t *pix, uint16_t *dep)
{
    fxl_raster_config cfg;
    fxl_raster r;
    fxl_tri_ctx c;
    int i;

    memset(&cfg, 0, sizeof cfg);
    cfg.width = f->width;
    cfg.height = f->height;
    cfg.band_height = f->height;
    cfg.format = f->format;
    cfg.shading = f->shading;
    cfg.dither = f->dither;
    cfg.cull = 0;
    if (fxl_raster_init(&r, &cfg, pix, dep) != FXL_OK)
        return;
    fxli_clear_band(&r, 0, f->height - 1);
    memset(&c, 0, sizeof c);
    c.r = &r;
    c.prog = f->prog;
    c.y0 = 0;
    c.y1 = f->height - 1;
    c.nv = f->nv;
    c.has_vcolor = f->has_vcolor;
    for (i = 0; i < n; i++)
        fxli_raster_triangle(&c, &t[i][0], &t[i][1], &t[i][2]);
}
