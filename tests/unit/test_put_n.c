/*
 * test_put_n.c - each pixel format's batch store (fxli_format.put_n,
 * src/raster/fxl_format.h: per-pixel shading's lit pixels) against the
 * format's put on each pixel: the same band bytes, every byte of the band
 * compared (the pixels not stored too), with and without dither, for
 * colours at and beyond the ends of [0, 1] and at random, batches of 1 to
 * 8 pixels at random pixels of the band (a batch crosses lines: each has
 * its own line's dither row). A format without put_n
 * (0: the span calls put) is skipped; RGB888, RGB565 and RGB565_SWAP must
 * have one (the per-pixel frame's formats with a packing inline). Fails on
 * a wrong dither column or row (x + 1, y + 1), RGB565_SWAP's bytes in
 * native order, RGB888's channels or element (3 i) swapped, a pixel of the
 * batch skipped.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "../../src/raster/fxl_format.h"
#include "test_rng.h"

#define W 37 /* odd: both 4-byte alignments of RGB565's elements */
#define H 5
#define MAXB 8

static uint32_t rng = 12345u;

static uint32_t next32(void)
{
    return rng_xs32(&rng);
}

/* A channel: the ends of [0, 1] and just beyond, far beyond, or inside. */
static fxl_fixed channel(void)
{
    static const fxl_fixed ends[] = {0,     1,     -1,    65535, 65536,
                                     65537, 32768, 32767, INT32_MIN,
                                     INT32_MAX};
    uint32_t k = next32() % 4;

    if (k == 0)
        return ends[next32() % (sizeof ends / sizeof ends[0])];
    if (k == 1)
        return (fxl_fixed)next32();
    return (fxl_fixed)(next32() % 65537u);
}

static void put_n_as_put(void **state)
{
    static uint8_t band_n[W * H * 4], band_1[W * H * 4];
    int f, tested = 0;

    (void)state;
    for (f = 0; f < FXLI_FORMAT_COUNT; f++) {
        const fxli_format *fmt = fxli_format_of((fxl_pixel_format)f);
        int dither, trial;

        if (fmt->put_n == 0)
            continue;
        tested++;
        for (dither = 0; dither < 2; dither++)
            for (trial = 0; trial < 20000; trial++) {
                fxl_raster r;
                fxl_color c[MAXB];
                size_t e[MAXB];
                int x[MAXB], y[MAXB], used[W * H] = {0};
                int n = 1 + (int)(next32() % MAXB), y0 = (int)(next32() % 64),
                    j, i;

                memset(&r, 0, sizeof r);
                r.cfg.width = W;
                r.cfg.format = (fxl_pixel_format)f;
                r.cfg.dither = dither;
                for (i = 0; i < (int)sizeof band_n; i++)
                    band_n[i] = band_1[i] = (uint8_t)next32();
                for (j = 0; j < n; j++) {
                    do
                        e[j] = next32() % (W * H);
                    while (used[e[j]]);
                    used[e[j]] = 1;
                    x[j] = (int)(e[j] % W);
                    y[j] = y0 + (int)(e[j] / W);
                    c[j].r = channel();
                    c[j].g = channel();
                    c[j].b = channel();
                    c[j].a = channel();
                }
                r.pixels = band_n;
                fmt->put_n(&r, n, e, x, y, c);
                r.pixels = band_1;
                for (j = 0; j < n; j++)
                    fmt->put(&r, e[j], x[j], y[j], c[j].r, c[j].g, c[j].b);
                if (memcmp(band_n, band_1, sizeof band_n) != 0)
                    fail_msg("format %d dither %d: put_n's band differs "
                             "from put's (trial %d, %d pixels)",
                             f, dither, trial, n);
            }
    }
    assert_true(tested >= 3);
    assert_non_null(fxli_format_of(FXL_PIXEL_RGB888)->put_n);
    assert_non_null(fxli_format_of(FXL_PIXEL_RGB565)->put_n);
    assert_non_null(fxli_format_of(FXL_PIXEL_RGB565_SWAP)->put_n);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(put_n_as_put),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
