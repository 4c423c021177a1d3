/*
 * frame.c - a whole frame of the band renderer on a core, for its
 * instruction count and its image. Built with the data of one scene file: frame_mesh (`host_sim
 * mesh --name frame`), frame_state (`host_sim compile --state-only --name
 * frame`) and frame_cfg / frame_modelview / the band and work buffers
 * (tools/mcu/gen_frame). No libm, no float: only the library.
 *
 *   1. an empty region between two bench_mark() calls (the marks' cost);
 *   2. fxl_raster_draw of the frame with a flush that does nothing (what a
 *      firmware pays before its display DMA): instructions per frame, and
 *      with the plugin's prof=on, per function;
 *   3. the same frame drawn again, each band written as PPM rows (RGB565
 *      widened by bit replication, as `host_sim render` does) to FRAME_OUT
 *      through semihosting (stdio on the host build);
 *   4. two-buffer mode (fxl_raster_set_second_buffer) with a transfer that
 *      ends late (tools/mcu/fake_dma.c): ended only when the renderer
 *      waits, and on Cortex-M in the SysTick interrupt after a long and
 *      after a short transfer; the bands' bytes as each transfer ends must
 *      hash to the bands of pass 3, untouched during the transfer, and flush
 *      is never called while a transfer is in flight ("FRAME TWO-BUFFER ..."
 *      lines).
 * Every pass with the bins of tools/mcu/gen_frame (fxl_raster_set_bins).
 * Prints "FRAME <w>x<h> <format> vertices <n> triangles <n> hash 0x...",
 * the hash being FNV-1a of the PPM file's bytes, then "FRAME DONE".
 */
#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"
#include "fake_dma.h"
#include "mcu_io.h"
#include "ppm_out.h"

#ifndef FRAME_OUT
#define FRAME_OUT "frame.ppm"
#endif

extern const fxl_mesh frame_mesh;
extern const fxl_state frame_state;
extern const fxl_raster_config frame_cfg;
extern const fxl_mat4 frame_modelview;
extern const char frame_format[];
extern const unsigned long frame_band_bytes, frame_depth_bytes;
extern uint16_t frame_band[], frame_band2[], frame_depth[], frame_bins[];
extern const unsigned long frame_bin_bytes;
extern fxl_raster_vertex frame_work[];
extern fxl_raster_vcache_entry frame_vcache[];
extern const unsigned long frame_vcache_bytes;
extern unsigned char frame_row[]; /* 3 * width bytes */

static fxl_state st;
static fxl_program pg;
static fxl_raster ras;
static fxl_raster_object obj;
static fake_dma dma;
static uint32_t raw_hash; /* FNV-1a of pass 3's bands' bytes as flushed */

static int null_flush(void *user, int x0, int y0, int x1, int y1, const void *px)
{
    (void)user; (void)x0; (void)y0; (void)x1; (void)y1; (void)px;
    return 0;
}

/* Pass 3's flush: the bands' bytes hashed as they are, then the PPM. */
static int raw_ppm_flush(void *user, int x0, int y0, int x1, int y1, const void *pixels)
{
    raw_hash = fake_dma_fnv(raw_hash, pixels, (size_t)(x1 - x0 + 1) * (size_t)(y1 - y0 + 1) *
                                                  FXL_PIXEL_BYTES(frame_cfg.format));
    return ppm_out_flush(user, x0, y0, x1, y1, pixels);
}

/* Pass 4: the frame in two-buffer mode, each transfer ending late; raw is
 * pass 3's hash of the bands. Returns 0 when every check holds. */
static int two_buffer(uint32_t raw)
{
    uint32_t bands = ((uint32_t)frame_cfg.height + (uint32_t)frame_cfg.band_height - 1u) /
                     (uint32_t)frame_cfg.band_height;
    int irq, rc;

    if (fxl_raster_set_second_buffer(&ras, frame_band2, fake_dma_wait, &dma) != FXL_OK) {
        io_puts("FRAME FAIL two-buffer set-up\n");
        return 1;
    }
#if defined(__arm__)
    for (irq = 0; irq < 3; irq++) {
#else
    for (irq = 0; irq < 1; irq++) {
#endif
        fake_dma_init(&dma, &ras, FXL_PIXEL_BYTES(frame_cfg.format), irq);
        rc = fxl_raster_draw(&ras, &pg, &obj, 1, fake_dma_flush, &dma);
        fxl_raster_flush_wait(&ras);
        io_puts("FRAME TWO-BUFFER end ");
        io_puts(irq == 0 ? "waited" : irq == 1 ? "irq-long" : "irq-short");
        io_puts(" flushes "); io_putu(dma.flushes);
        io_puts(" waits "); io_putu(dma.waits);
        io_puts(" torn "); io_putu(dma.torn);
        io_puts(" overlaps "); io_putu(dma.overlaps);
        io_puts(" hash "); io_puthex(dma.hash); io_puts("\n");
        /* ended only when waited: every band after the first waits, and
         * fxl_raster_flush_wait once for the last */
        if (rc != 0 || dma.hash != raw || dma.torn != 0 || dma.overlaps != 0 ||
            dma.flushes != bands || dma.busy || (!irq && dma.waits != bands)) {
            io_puts("FRAME FAIL two-buffer: not the frame of pass 3\n");
            return 1;
        }
    }
    return 0;
}

int main(void)
{
    ppm_out s;
    int rc;

    st = frame_state;
    if (fxl_compile(&st, &pg) != FXL_OK ||
        fxl_raster_init(&ras, &frame_cfg, frame_band, frame_depth) != FXL_OK ||
        fxl_raster_set_bins(&ras, frame_bins, frame_bin_bytes) != FXL_OK ||
        fxl_raster_set_vertex_cache(&ras, frame_vcache_bytes ? frame_vcache : 0,
                                    frame_vcache_bytes) != FXL_OK) {
        io_puts("FRAME FAIL set-up\n");
        return 1;
    }
    obj.mesh = &frame_mesh;
    obj.modelview = frame_modelview;
    /* FXL_VERTICES_BAND: no work array at all */
    obj.work = frame_cfg.vertices == FXL_VERTICES_BAND ? 0 : frame_work;

    bench_mark();
    bench_mark();
    bench_mark();
    rc = fxl_raster_draw(&ras, &pg, &obj, 1, null_flush, 0);
    bench_mark();
    if (rc != 0) {
        io_puts("FRAME FAIL draw "); io_puti(rc); io_puts("\n");
        return 1;
    }
    /* the frame counted is the binned one (gen_frame sized the bins) */
    if (fxl_raster_bins_needed(&ras) > frame_bin_bytes) {
        io_puts("FRAME FAIL bins: the frame needs "); io_putu((uint32_t)fxl_raster_bins_needed(&ras));
        io_puts(" bytes\n");
        return 1;
    }

    if (ppm_out_open(&s, FRAME_OUT, frame_cfg.width, frame_cfg.height, frame_cfg.format, frame_row) != 0) {
        io_puts("FRAME FAIL cannot open " FRAME_OUT "\n");
        return 1;
    }
    raw_hash = 2166136261u;
    rc = fxl_raster_draw(&ras, &pg, &obj, 1, raw_ppm_flush, &s);
    if (ppm_out_close(&s) != 0 || rc != 0) {
        io_puts("FRAME FAIL writing " FRAME_OUT "\n");
        return 1;
    }
    if (two_buffer(raw_hash) != 0)
        return 1;
    io_puts("FRAME "); io_putu((uint32_t)frame_cfg.width); io_puts("x"); io_putu((uint32_t)frame_cfg.height);
    io_puts(" "); io_puts(frame_format);
    io_puts(" band "); io_putu((uint32_t)frame_cfg.band_height);
    io_puts(" vertices "); io_putu(frame_mesh.vertex_count);
    io_puts(" triangles "); io_putu(frame_mesh.triangle_count);
    io_puts(" hash "); io_puthex(s.hash); io_puts("\n");
    /* the renderer's RAM on this core: its state, the colour band (twice
     * in two-buffer mode), the depth band, the vertex work, the bins and
     * the vertex cache */
    io_puts("FRAME RAM state "); io_putu((uint32_t)sizeof(fxl_raster));
    io_puts(" band "); io_putu((uint32_t)frame_band_bytes);
    io_puts(" depth "); io_putu((uint32_t)frame_depth_bytes);
    io_puts(" work "); io_putu(frame_cfg.vertices == FXL_VERTICES_BAND ? 0u :
                               (uint32_t)(frame_mesh.vertex_count * sizeof(fxl_raster_vertex)));
    io_puts(" bins "); io_putu((uint32_t)frame_bin_bytes);
    io_puts(" vcache "); io_putu((uint32_t)frame_vcache_bytes);
    io_puts("\n");
    io_puts("FRAME DONE\n");
    return 0;
}
