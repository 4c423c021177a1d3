/*
 * test_flush2.c - the two-buffer flush (fxl_raster_set_second_buffer,
 * fxl_raster_flush_done): a fake DMA that ends each transfer late (only
 * when the renderer waits, or only when the test says so) must see, when
 * the transfer ends, exactly the bytes the band had when flush started it,
 * and the frame it assembles must equal the one-buffer frame. Also: flush
 * is never called while a transfer is in flight, the two buffers
 * alternate, a frame may start while the previous frame's last band is
 * still in transfer, an early completion (inside flush) never waits, a
 * refused band starts no transfer, and the set-up's errors leave the
 * renderer unchanged.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"
#include "mesh/mesh.h"
#include "scene/render_setup.h"
#include "test_view.h" /* perspective */

#define W 64
#define H 48
#define BH 8
#define BAND_BYTES FXL_RASTER_BAND_BYTES(W, BH, FXL_PIXEL_RGB565)

/* When the fake DMA ends a transfer. */
typedef enum {
    END_WHEN_WAITED, /* only from the renderer's wait hook */
    END_IN_FLUSH,    /* at once, inside flush (a very fast transfer) */
    END_BY_TEST      /* only when the test calls end_transfer() */
} end_mode;

typedef struct {
    fxl_raster *r;
    end_mode mode;
    /* the transfer in flight */
    int busy;
    const void *buf;
    int y0, y1;
    uint8_t snap[BAND_BYTES]; /* the band's bytes when flush started it */
    /* what the "panel" received, assembled at each transfer's end */
    uint8_t frame[(size_t)W * H * 2];
    const void *last_buf;
    int flushes, waits, overlaps, torn, same_buf, refuse_at;
} fake_dma;

static void end_transfer(fake_dma *d)
{
    size_t n;

    assert_true(d->busy);
    n = (size_t)(d->y1 - d->y0 + 1) * W * 2;
    /* the renderer must not have touched the buffer during the transfer */
    if (memcmp(d->snap, d->buf, n) != 0)
        d->torn++;
    memcpy(d->frame + (size_t)d->y0 * W * 2, d->buf, n);
    d->busy = 0;
    fxl_raster_flush_done(d->r);
}

static int dma_flush(void *user, int x0, int y0, int x1, int y1,
                     const void *px)
{
    fake_dma *d = user;

    assert_int_equal(x0, 0);
    assert_int_equal(x1, W - 1);
    if (d->busy)
        d->overlaps++; /* flush called while a transfer was in flight */
    if (d->flushes++ == d->refuse_at)
        return 7; /* refused: no transfer started */
    if (px == d->last_buf)
        d->same_buf++;
    d->last_buf = px;
    d->busy = 1;
    d->buf = px;
    d->y0 = y0;
    d->y1 = y1;
    memcpy(d->snap, px, (size_t)(y1 - y0 + 1) * W * 2);
    if (d->mode == END_IN_FLUSH)
        end_transfer(d);
    return 0;
}

static void dma_wait(void *user)
{
    fake_dma *d = user;

    d->waits++;
    if (d->mode != END_BY_TEST && d->busy)
        end_transfer(d);
    else if (d->mode == END_BY_TEST)
        fail_msg("the renderer waited though no transfer was due to end");
}

/* One-buffer mode's frame, for comparison. */
static int sync_flush(void *user, int x0, int y0, int x1, int y1,
                      const void *px)
{
    (void)x0;
    (void)x1;
    memcpy((uint8_t *)user + (size_t)y0 * W * 2, px,
           (size_t)(y1 - y0 + 1) * W * 2);
    return 0;
}

typedef struct {
    host_mesh hm;
    fxl_mesh fm;
    fxl_raster_object obj;
    fxl_program pg;
    fxl_raster_config cfg;
    uint16_t band[2][BAND_BYTES / 2], depth[W * BH];
    uint8_t ref[(size_t)W * H * 2];
} scene_t;

static void scene_setup(scene_t *s)
{
    fxl_state st;
    scene_render sr;
    double m[16];
    fxl_raster r;

    memset(s, 0, sizeof *s);
    assert_int_equal(mesh_torus(&s->hm, 1.0, 0.4, 24, 12), 0);
    s->fm = mesh_fxl(&s->hm);
    s->obj.mesh = &s->fm;
    s->obj.work = malloc(s->hm.nv * sizeof *s->obj.work);
    assert_non_null(s->obj.work);
    /* the eye at (0, 1.5, 3) looking at the origin: sr zeroed first (the
     * view reads target and every eye and up component; they were left
     * unset, indeterminate, before) */
    memset(&sr, 0, sizeof sr);
    sr.eye[1] = 1.5;
    sr.eye[2] = 3.0;
    sr.up[1] = 1.0;
    memcpy(sr.model, (double[16]){1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1},
           sizeof sr.model);
    render_modelview_matrix(&sr, 0, 1, m);
    render_mat_fxl(m, &s->obj.modelview);
    perspective(&s->cfg.projection, W, H, 45, 0.5, 20);
    s->cfg.width = W;
    s->cfg.height = H;
    s->cfg.band_height = BH;
    s->cfg.format = FXL_PIXEL_RGB565;
    s->cfg.shading = FXL_SHADE_GOURAUD;
    s->cfg.dither = 1;
    s->cfg.cull = 1;
    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_compile(&st, &s->pg), FXL_OK);
    /* the reference: one-buffer mode */
    assert_int_equal(fxl_raster_init(&r, &s->cfg, s->band[0], s->depth), FXL_OK);
    assert_int_equal(fxl_raster_draw(&r, &s->pg, &s->obj, 1, sync_flush, s->ref), 0);
}

static void scene_free(scene_t *s)
{
    free(s->obj.work);
    mesh_free(&s->hm);
}

static void dma_setup(fake_dma *d, fxl_raster *r, end_mode mode)
{
    memset(d, 0, sizeof *d);
    d->r = r;
    d->mode = mode;
    d->refuse_at = -1;
}

static void test_late_completion(void **state)
{
    scene_t *s = malloc(sizeof *s);
    fake_dma *d = malloc(sizeof *d);
    fxl_raster r;
    int frame;

    (void)state;
    assert_non_null(s);
    assert_non_null(d);
    scene_setup(s);
    assert_int_equal(fxl_raster_init(&r, &s->cfg, s->band[0], s->depth), FXL_OK);
    dma_setup(d, &r, END_WHEN_WAITED);
    assert_int_equal(fxl_raster_set_second_buffer(&r, s->band[1], dma_wait, d), FXL_OK);
    for (frame = 0; frame < 3; frame++) {
        d->flushes = d->waits = 0;
        assert_int_equal(fxl_raster_draw(&r, &s->pg, &s->obj, 1, dma_flush, d), 0);
        assert_int_equal(d->flushes, H / BH);
        /* every band after the first found the previous one in transfer;
         * from the second frame on, the first found the previous frame's
         * last band still in transfer too */
        assert_int_equal(d->waits, frame == 0 ? H / BH - 1 : H / BH);
        /* draw returns with the last band in transfer */
        assert_true(d->busy);
        assert_int_equal(fxl_raster_flush_busy(&r), 1);
    }
    fxl_raster_flush_wait(&r);
    assert_int_equal(fxl_raster_flush_busy(&r), 0);
    assert_false(d->busy);
    assert_int_equal(d->overlaps, 0);
    assert_int_equal(d->torn, 0);
    assert_int_equal(d->same_buf, 0); /* the buffers alternate */
    assert_memory_equal(d->frame, s->ref, sizeof s->ref);
    scene_free(s);
    free(s);
    free(d);
}

static void test_early_completion_never_waits(void **state)
{
    scene_t *s = malloc(sizeof *s);
    fake_dma *d = malloc(sizeof *d);
    fxl_raster r;

    (void)state;
    assert_non_null(s);
    assert_non_null(d);
    scene_setup(s);
    assert_int_equal(fxl_raster_init(&r, &s->cfg, s->band[0], s->depth), FXL_OK);
    dma_setup(d, &r, END_IN_FLUSH);
    assert_int_equal(fxl_raster_set_second_buffer(&r, s->band[1], dma_wait, d), FXL_OK);
    assert_int_equal(fxl_raster_draw(&r, &s->pg, &s->obj, 1, dma_flush, d), 0);
    assert_int_equal(d->waits, 0);
    assert_int_equal(fxl_raster_flush_busy(&r), 0);
    assert_int_equal(d->torn, 0);
    assert_memory_equal(d->frame, s->ref, sizeof s->ref);
    scene_free(s);
    free(s);
    free(d);
}

static void test_refused_band_and_errors(void **state)
{
    scene_t *s = malloc(sizeof *s);
    fake_dma *d = malloc(sizeof *d);
    fxl_raster r, before;

    (void)state;
    assert_non_null(s);
    assert_non_null(d);
    scene_setup(s);
    assert_int_equal(fxl_raster_init(&r, &s->cfg, s->band[0], s->depth), FXL_OK);
    /* set-up errors leave the renderer unchanged */
    before = r;
    assert_int_equal(fxl_raster_set_second_buffer(0, s->band[1], 0, 0), FXL_ERR_NULL);
    assert_int_equal(fxl_raster_set_second_buffer(&r, 0, 0, 0), FXL_ERR_NULL);
    assert_int_equal(fxl_raster_set_second_buffer(&r, s->band[0], 0, 0), FXL_ERR_RANGE);
    assert_memory_equal(&r, &before, sizeof r);
    /* a spurious flush_done (nothing in flight) is ignored */
    fxl_raster_flush_done(&r);
    assert_int_equal(fxl_raster_flush_busy(&r), 0);

    dma_setup(d, &r, END_WHEN_WAITED);
    assert_int_equal(fxl_raster_set_second_buffer(&r, s->band[1], dma_wait, d), FXL_OK);
    d->refuse_at = 0; /* the first band refused: no transfer, the code returned */
    assert_int_equal(fxl_raster_draw(&r, &s->pg, &s->obj, 1, dma_flush, d), 7);
    assert_int_equal(fxl_raster_flush_busy(&r), 0);
    /* the second band refused: the renderer waited for the first's
     * transfer, then no transfer is in flight */
    d->flushes = 0;
    d->refuse_at = 1;
    assert_int_equal(fxl_raster_draw(&r, &s->pg, &s->obj, 1, dma_flush, d), 7);
    assert_int_equal(d->waits, 1);
    assert_int_equal(fxl_raster_flush_busy(&r), 0);
    assert_false(d->busy);
    /* a whole frame: it returns with its last band in transfer, and no
     * second buffer may be set then */
    d->flushes = d->waits = 0;
    d->refuse_at = -1;
    assert_int_equal(fxl_raster_draw(&r, &s->pg, &s->obj, 1, dma_flush, d), 0);
    assert_int_equal(fxl_raster_flush_busy(&r), 1);
    before = r;
    assert_int_equal(fxl_raster_set_second_buffer(&r, s->band[0], 0, 0), FXL_ERR_RANGE);
    assert_memory_equal(&r, &before, sizeof r);
    end_transfer(d);
    assert_int_equal(fxl_raster_flush_busy(&r), 0);
    /* a spurious flush_done must not end the next transfer early: the next
     * frame still waits before each band after its first */
    fxl_raster_flush_done(&r);
    d->flushes = d->waits = 0;
    assert_int_equal(fxl_raster_draw(&r, &s->pg, &s->obj, 1, dma_flush, d), 0);
    assert_int_equal(d->waits, H / BH - 1);
    fxl_raster_flush_wait(&r);
    assert_int_equal(d->overlaps, 0);
    assert_memory_equal(d->frame, s->ref, sizeof s->ref);
    assert_int_equal(d->torn, 0);
    scene_free(s);
    free(s);
    free(d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_late_completion),
        cmocka_unit_test(test_early_completion_never_waits),
        cmocka_unit_test(test_refused_band_and_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
