/*
 * lit_draw.c - see lit_draw.h. LD_NAME is the function's name (lit_draw_on
 * or lit_draw_off): the off copy is compiled with the renaming header of
 * the library copy it links (mk/lit.mk), so its fxli_raster_triangle is
 * that copy's.
 */
#include <string.h>

#include "lit_draw.h"
#include "../../src/raster/fxl_raster_tri.h" /* fxli_raster_triangle */

void LD_NAME(const ld_vert (*t)[3], int n, int vcolor,
             const fxl_program *prog, uint8_t *pix, uint16_t *dep)
{
    fxl_raster_config cfg;
    fxl_raster r;
    fxl_tri_ctx c;
    int i, k, j;

    memset(&cfg, 0, sizeof cfg);
    cfg.width = LD_W;
    cfg.height = LD_H;
    cfg.band_height = LD_H;
    cfg.format = FXL_PIXEL_RGB888;
    cfg.shading = FXL_SHADE_PIXEL;
    cfg.cull = 0;
    if (fxl_raster_init(&r, &cfg, pix, dep) != FXL_OK)
        return;
    fxli_clear_band(&r, 0, LD_H - 1);
    memset(&c, 0, sizeof c);
    c.r = &r;
    c.prog = prog;
    c.y0 = 0;
    c.y1 = LD_H - 1;
    c.nv = 9;
    c.has_vcolor = vcolor;
    for (i = 0; i < n; i++) {
        fxl_svert v[3];
        memset(v, 0, sizeof v);
        for (k = 0; k < 3; k++) {
            v[k].x = t[i][k].x;
            v[k].y = t[i][k].y;
            v[k].z = t[i][k].z;
            v[k].w = t[i][k].w;
            for (j = 0; j < 9; j++)
                v[k].v[j] = vcolor || j < 6 ? t[i][k].v[j] : 0;
        }
        fxli_raster_triangle(&c, &v[0], &v[1], &v[2]);
    }
}
