/*
 * plane_draw.c - see plane_draw.h. PD_NAME is the function's name
 * (plane_draw_on or plane_draw_off): the off copy is compiled with
 * -DFXL_RASTER_AFFINE=0 and the renaming header of the library copy it
 * links (mk/render.mk), so its fxli_raster_triangle is that copy's.
 */
#include <string.h>

#include "plane_draw.h"
#include "../../src/raster/fxl_raster_tri.h" /* fxli_raster_triangle */

void PD_NAME(const pd_vert (*t)[3], int n, fxl_pixel_format fmt, int dither,
             uint8_t *pix, uint16_t *dep)
{
    fxl_raster_config cfg;
    fxl_raster r;
    fxl_tri_ctx c;
    int i, k, j;

    memset(&cfg, 0, sizeof cfg);
    cfg.width = PD_W;
    cfg.height = PD_H;
    cfg.band_height = PD_H;
    cfg.format = fmt;
    cfg.shading = FXL_SHADE_GOURAUD;
    cfg.dither = dither;
    cfg.cull = 0;
    if (fxl_raster_init(&r, &cfg, pix, dep) != FXL_OK)
        return;
    fxli_clear_band(&r, 0, PD_H - 1);
    memset(&c, 0, sizeof c);
    c.r = &r;
    c.y0 = 0;
    c.y1 = PD_H - 1;
    c.nv = 6;
    for (i = 0; i < n; i++) {
        fxl_svert v[3];
        memset(v, 0, sizeof v);
        for (k = 0; k < 3; k++) {
            v[k].x = t[i][k].x;
            v[k].y = t[i][k].y;
            v[k].z = t[i][k].z;
            v[k].w = t[i][k].w;
            /* front and back colours alike: either facing */
            for (j = 0; j < 3; j++)
                v[k].v[j] = v[k].v[3 + j] = t[i][k].c[j];
        }
        fxli_raster_triangle(&c, &v[0], &v[1], &v[2]);
    }
}
