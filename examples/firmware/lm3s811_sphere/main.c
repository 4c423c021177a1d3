/*
 * main.c - lm3s811_sphere: a lit sphere turning on the LM3S811 evaluation
 * board's 96 x 16 SSD0303 OLED in 1-bit mono (FXL_PIXEL_MONO1, ordered
 * dither), within the part's 8 KiB of RAM: the mesh, the compiled lighting
 * program and each frame's set-up are const (flash); RAM holds the
 * renderer's state, one 8-line band (96 bytes of pixels, 1,536 of depth),
 * a 16-entry vertex cache and the stack: the scene draws with `vertices
 * band` (FXL_VERTICES_BAND), so there is no per-vertex work array; each
 * triangle's vertices are transformed and lit where they are needed, the
 * cache keeping those the next triangles share. Each band fxl_raster_draw
 * finishes goes through the flush callback to the controller over I2C0
 * (i2c0_panel_io.c, drivers/ssd1306). Only fixlight's public headers, the
 * library built for Cortex-M3 and the drivers.
 *
 * Frame k's data (fw_frames.h) is generated from frames/sphere.scene.in
 * with the angle of frame k substituted, so `host_sim render` of that
 * scene is what the panel must show (tests/system/test_oled_fw.sh).
 * After frame k is on the panel the firmware prints "FRAME k ..." on UART0
 * and waits for a byte there before drawing the next (fw_board.h).
 *
 * FW_DROP_BAND=n (a test build only): band n of every frame is not sent,
 * the dropped-band failure the test must catch.
 */
#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"
#include "ssd1306/ssd1306.h"

#include "fw_board.h"
#include "fw_frames.h"
#include "i2c0_panel_io.h"

extern const fxl_mesh sphere_mesh;
extern const fxl_program sphere_program;

typedef struct {
    const panel_io *io;
    int band_height;
} flush_ctx;

static int flush_band(void *user, int x0, int y0, int x1, int y1, const void *pixels)
{
    const flush_ctx *f = user;
#ifdef FW_DROP_BAND
    if (y0 / f->band_height == FW_DROP_BAND)
        return 0;
#endif
    (void)f->band_height;
    return ssd1306_flush(f->io, &ssd1306_ssd0303_96x16, x0, y0, x1, y1, pixels);
}

static fxl_raster ras;
static fxl_raster_object obj;

int main(void)
{
    panel_io io;
    flush_ctx f;
    unsigned k;
    int rc, pll;

    pll = fw_clock_50mhz(FW_XTAL_6MHZ);
    uart0_init();
    if (pll != 0) {
        uart0_puts("FAIL the PLL did not lock\n");
        return 1;
    }
    i2c0_panel_io_init(&io);
    if (ssd1306_init(&io, &ssd1306_ssd0303_96x16) != 0) {
        uart0_puts("FAIL ssd1306_init\n");
        return 1;
    }
    uart0_puts("FW lm3s811_sphere frames ");
    uart0_putu(fw_frame_count);
    uart0_puts("\n");
    f.io = &io;
    for (k = 0; k < fw_frame_count; k++) {
        if (fxl_raster_init(&ras, fw_frame_cfg[k], fw_band, fw_depth) != FXL_OK ||
            fxl_raster_set_vertex_cache(&ras, *fw_vcache_bytes ? fw_vcache : 0,
                                        *fw_vcache_bytes) != FXL_OK) {
            uart0_puts("FAIL fxl_raster_init\n");
            return 1;
        }
        f.band_height = fw_frame_cfg[k]->band_height;
        obj.mesh = &sphere_mesh;
        obj.modelview = *fw_frame_modelview[k];
        /* FXL_VERTICES_BAND: no work array */
        obj.work = fw_frame_cfg[k]->vertices == FXL_VERTICES_BAND ? 0 : fw_work;
        bench_mark();
        rc = fxl_raster_draw(&ras, &sphere_program, &obj, 1, flush_band, &f);
        bench_mark();
        if (rc != 0) {
            uart0_puts("FAIL fxl_raster_draw ");
            uart0_putu((unsigned long)(rc < 0 ? -rc : rc));
            uart0_puts("\n");
            return 1;
        }
        uart0_puts("FRAME ");
        uart0_putu(k);
        uart0_puts(" stack ");
        uart0_putu(fw_stack_used());
        uart0_puts("\n");
        (void)uart0_getc();
    }
    uart0_puts("DONE\n");
    return 0;
}
