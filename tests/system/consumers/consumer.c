/*
 * consumer.c - what a firmware does first with fixlight, built by each way
 * of taking the library in (tests/system/test_consumers.sh): light one vertex with
 * OpenGL's default state and draw one small frame. Exit 0 when both give the
 * exact expected result.
 */
#include <stdio.h>

#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"

static int flushed;

static int count_flush(void *user, int x0, int y0, int x1, int y1, const void *px)
{
    (void)user; (void)x0; (void)y0; (void)x1; (void)y1; (void)px;
    flushed++;
    return 0;
}

int main(void)
{
    static fxl_state st;
    static fxl_program prog;
    static uint16_t band[8 * 4], zband[8 * 4];
    fxl_vec3 p = {0, 0, FXL_INT(-5)}, n = {0, 0, FXL_ONE};
    fxl_color c;
    fxl_raster r;
    fxl_raster_config cfg = {0};

    fxl_state_init(&st);
    if (fxl_light_enable(&st, 0, 1) != FXL_OK || fxl_compile(&st, &prog) != FXL_OK)
        return 1;
    if (fxl_shade(&prog, &p, &n, NULL, &c, NULL) != FXL_OK)
        return 1;
    /* GL's defaults, light 0 along the normal: 0.2 * 0.2 (global ambient x
     * material ambient) + 0.8 (diffuse) = 0.84 = 55050.24 in Q16.16 */
    printf("shade %ld %ld %ld %ld\n", (long)c.r, (long)c.g, (long)c.b, (long)c.a);
    if (c.r < 55049 || c.r > 55051 || c.g != c.r || c.b != c.r || c.a != FXL_ONE)
        return 1;

    cfg.width = 8;
    cfg.height = 8;
    cfg.band_height = 4;
    cfg.format = FXL_PIXEL_RGB565;
    cfg.shading = FXL_SHADE_GOURAUD;
    fxl_mat4_identity(&cfg.projection);
    if (fxl_raster_init(&r, &cfg, band, zband) != FXL_OK)
        return 1;
    if (fxl_raster_draw(&r, &prog, NULL, 0, count_flush, NULL) != 0)
        return 1;
    printf("bands %d\n", flushed);
    return flushed == 2 ? 0 : 1;
}
