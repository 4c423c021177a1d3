/*
 * test_formats.c - the pixel formats added for panels (fxl_display.h):
 * RGB565_SWAP, GRAY4 and MONO1.
 *   - packing: fxl_gray4 / fxl_mono1 against a double computation of the
 *     documented luma and quantisation, rounding and 4x4 ordered dither
 *     (tile averages), and the luma against BT.601's real weights;
 *   - band sizes (FXL_RASTER_BAND_BYTES exact, nothing written past it),
 *     fxl_raster_init's MONO1 band-height rule;
 *   - whole frames: a torus drawn in GRAY4 and MONO1 at several band
 *     heights decodes to the same picture, agrees with the RGB888 frame's
 *     luma, MONO1 = (GRAY4 level >= 8) pixel for pixel, and RGB565_SWAP is
 *     RGB565 with each pixel high byte first, in every shading mode.
 * The decoders here are the test's own (layouts as fxl_display.h states).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"
#include "mesh/mesh.h"
#include "scene/render_setup.h"
#include "test_view.h" /* perspective */

/* ---- packing against doubles ----------------------------------------- */

/* The documented luma, in double: (77 r + 150 g + 29 b) / 256 of the
 * Q16.16 inputs, rounded to 1/65536. */
static double luma_q16(fxl_fixed r, fxl_fixed g, fxl_fixed b)
{
    return floor((77.0 * r + 150.0 * g + 29.0 * b) / 256.0 + 0.5) / 65536.0;
}

/* Bayer 4x4 (the matrix, not the library's table) and its thresholds. */
static const int bayer[4][4] = {
    {0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

static double threshold(int dither, int x, int y)
{
    return dither ? (bayer[y & 3][x & 3] + 0.5) / 16.0 : 0.5;
}

static void gray4_against_double(void **state)
{
    fxl_fixed v[] = {0, 1, 2, 100, 2184, 2185, 4369, 4370, 32767, 32768,
                     32769, 39321, 61166, 65535, FXL_ONE};
    size_t nv = sizeof v / sizeof v[0], i, j, k;
    int x, y, d;
    double worst = 0;

    (void)state;
    for (i = 0; i < nv; i++)
        for (j = 0; j < nv; j++)
            for (k = 0; k < nv; k++)
                for (d = 0; d < 2; d++)
                    for (y = 0; y < 4; y++)
                        for (x = 0; x < 4; x++) {
                            double Y = luma_q16(v[i], v[j], v[k]);
                            int want = (int)floor(Y * 15.0 + threshold(d, x, y));
                            int lit = (int)floor(Y + threshold(d, x, y));

                            assert_int_equal(fxl_gray4(v[i], v[j], v[k], d, x, y), want);
                            assert_int_equal(fxl_mono1(v[i], v[j], v[k], d, x, y), lit);
                        }
    /* saturation: beyond [0, 1] clamps */
    assert_int_equal(fxl_gray4(FXL_INT(3), FXL_INT(3), FXL_INT(3), 1, 0, 0), 15);
    assert_int_equal(fxl_gray4(-FXL_ONE, -5, 0, 1, 3, 3), 0);
    assert_int_equal(fxl_mono1(FXL_INT(2), FXL_INT(2), FXL_INT(2), 1, 0, 0), 1);
    assert_int_equal(fxl_mono1(-FXL_ONE, 0, 0, 1, 3, 3), 0);
    /* the luma against BT.601's 0.299 0.587 0.114: within 0.0018 + 1/2^17
     * (the weights in 1/256ths: 0.30078, 0.58594, 0.11328) */
    for (i = 0; i < nv; i++)
        for (j = 0; j < nv; j++)
            for (k = 0; k < nv; k++) {
                double e = fabs(luma_q16(v[i], v[j], v[k]) -
                                (0.299 * v[i] + 0.587 * v[j] + 0.114 * v[k]) / 65536.0);
                worst = e > worst ? e : worst;
            }
    assert_true(worst <= 0.0018 + 1.0 / 131072.0);
    assert_true(worst > 0.0015); /* red alone: 77/256 - 0.299 */
}

/* Dither: a 4x4 tile of one colour averages to 15 Y within 1/32 of a grey
 * step (MONO1: lights 16 Y pixels to within one), at any screen offset. */
static void dither_tile_average(void **state)
{
    fxl_fixed c;

    (void)state;
    for (c = 0; c <= FXL_ONE; c += 97) {
        double Y = luma_q16(c, c, c), sum = 0;
        int lit = 0, x, y, lo = 15, hi = 0;

        for (y = 0; y < 4; y++)
            for (x = 0; x < 4; x++) {
                int g = fxl_gray4(c, c, c, 1, x + 8, y + 12);

                assert_int_equal(g, fxl_gray4(c, c, c, 1, x, y)); /* screen-periodic */
                sum += g;
                lo = g < lo ? g : lo;
                hi = g > hi ? g : hi;
                lit += fxl_mono1(c, c, c, 1, x + 4, y);
            }
        assert_true(fabs(sum / 16.0 - 15.0 * Y) <= 1.0 / 32.0 + 1e-9);
        assert_true(hi - lo <= 1); /* two neighbouring levels only */
        assert_true(fabs(lit - 16.0 * Y) <= 1.0);
    }
}

/* ---- band sizes and the MONO1 band rule ------------------------------ */

typedef char band_bytes_are_constant[FXL_RASTER_BAND_BYTES(5, 3, FXL_PIXEL_GRAY4) == 9 ? 1 : -1];

static void band_sizes(void **state)
{
    (void)state;
    assert_int_equal(FXL_RASTER_BAND_BYTES(128, 8, FXL_PIXEL_GRAY4), 512);
    assert_int_equal(FXL_RASTER_BAND_BYTES(5, 3, FXL_PIXEL_GRAY4), 9);
    assert_int_equal(FXL_RASTER_BAND_BYTES(96, 16, FXL_PIXEL_MONO1), 192);
    assert_int_equal(FXL_RASTER_BAND_BYTES(96, 8, FXL_PIXEL_MONO1), 96);
    assert_int_equal(FXL_RASTER_BAND_BYTES(96, 5, FXL_PIXEL_MONO1), 96);
    assert_int_equal(FXL_RASTER_BAND_BYTES(96, 20, FXL_PIXEL_MONO1), 288);
    assert_int_equal(FXL_RASTER_BAND_BYTES(240, 16, FXL_PIXEL_RGB565_SWAP), 7680);
    assert_int_equal(FXL_RASTER_BAND_BYTES(240, 16, FXL_PIXEL_RGB565), 7680);
    assert_int_equal(FXL_RASTER_BAND_BYTES(240, 16, FXL_PIXEL_RGB888), 11520);
    assert_int_equal(FXL_RASTER_BAND_BYTES(240, 16, (fxl_pixel_format)7), 0);
    assert_int_equal(FXL_PIXEL_BITS(FXL_PIXEL_GRAY4), 4);
    assert_int_equal(FXL_PIXEL_BITS(FXL_PIXEL_MONO1), 1);
    assert_int_equal(FXL_PIXEL_BITS(FXL_PIXEL_RGB565_SWAP), 16);
    assert_int_equal(FXL_PIXEL_BYTES(FXL_PIXEL_GRAY4), 0);
    assert_int_equal(FXL_PIXEL_BYTES(FXL_PIXEL_RGB565_SWAP), 2);
}

static void mono1_band_height_rule(void **state)
{
    static uint8_t band[4096];
    static uint16_t depth[4096];
    fxl_raster r, before;
    fxl_raster_config c;
    static const struct { int h, bh, want; } cases[] = {
        {64, 12, FXL_ERR_RANGE}, {64, 4, FXL_ERR_RANGE}, {64, 1, FXL_ERR_RANGE},
        {64, 63, FXL_ERR_RANGE}, {64, 8, FXL_OK}, {64, 16, FXL_OK},
        {64, 24, FXL_OK}, {64, 64, FXL_OK}, {20, 20, FXL_OK}, {20, 8, FXL_OK},
        {20, 12, FXL_ERR_RANGE}, {5, 5, FXL_OK}};
    size_t k;

    (void)state;
    for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        memset(&c, 0, sizeof c);
        c.width = 16;
        c.height = cases[k].h;
        c.band_height = cases[k].bh;
        c.format = FXL_PIXEL_MONO1;
        c.shading = FXL_SHADE_GOURAUD;
        fxl_mat4_identity(&c.projection);
        memset(&r, 0x5A, sizeof r);
        before = r;
        assert_int_equal(fxl_raster_init(&r, &c, band, depth), cases[k].want);
        if (cases[k].want != FXL_OK)
            assert_memory_equal(&r, &before, sizeof r); /* unchanged */
        /* GRAY4 takes any band height */
        c.format = FXL_PIXEL_GRAY4;
        assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_OK);
    }
}

/* ---- whole frames ------------------------------------------------------ */

#define FW 61 /* odd: GRAY4's last byte of a row has a padding nibble */
#define FH 37 /* not a multiple of 8: MONO1's last band is short */
#define GUARD 64

typedef struct {
    fxl_pixel_format fmt;
    int next_y, bad;
    uint8_t *frame; /* the flushed bands one after the other */
    size_t len;
} raw_frame;

static int collect_raw(void *user, int x0, int y0, int x1, int y1,
                       const void *px)
{
    raw_frame *f = user;
    size_t n = FXL_RASTER_BAND_BYTES(x1 - x0 + 1, y1 - y0 + 1, f->fmt);

    if (x0 != 0 || x1 != FW - 1 || y0 != f->next_y)
        f->bad = 1;
    f->next_y = y1 + 1;
    memcpy(f->frame + f->len, px, n);
    f->len += n;
    return 0;
}

typedef struct {
    fxl_program pg;
    host_mesh hm;
    fxl_mesh fm;
    fxl_raster_object o;
} scene_t;

static void scene_setup(scene_t *s)
{
    fxl_state st;
    fxl_fixed pos[4] = {FXL_C(0.3), FXL_C(0.5), FXL_ONE, 0};
    fxl_fixed spec[4] = {FXL_C(0.8), FXL_C(0.8), FXL_C(0.8), FXL_ONE};
    scene_render sr;
    double mv[16];

    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(fxl_lightv(&st, 0, FXL_POSITION, pos), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT, FXL_SPECULAR, spec), FXL_OK);
    assert_int_equal(fxl_materialf(&st, FXL_FRONT, FXL_SHININESS, FXL_INT(30)), FXL_OK);
    assert_int_equal(fxl_compile(&st, &s->pg), FXL_OK);
    memset(&s->hm, 0, sizeof s->hm);
    assert_int_equal(mesh_torus(&s->hm, 1.0, 0.4, 24, 12), 0);
    s->fm = mesh_fxl(&s->hm);
    memset(&s->o, 0, sizeof s->o); /* program 0: the draw call's */
    s->o.mesh = &s->fm;
    s->o.work = malloc(s->hm.nv * sizeof *s->o.work);
    assert_non_null(s->o.work);
    memset(&sr, 0, sizeof sr);
    sr.eye[1] = 1.5;
    sr.eye[2] = 3.0;
    sr.up[1] = 1.0;
    sr.model[0] = sr.model[5] = sr.model[10] = sr.model[15] = 1.0;
    render_modelview_matrix(&sr, 0, 1, mv);
    render_mat_fxl(mv, &s->o.modelview);
}

/* The frame in `fmt` at band height bh (flushed bands concatenated: the
 * frame's own layout); the band buffer's guard bytes must stay. */
static void draw(scene_t *s, fxl_pixel_format fmt, int bh, fxl_shading sh,
                 int dither, raw_frame *f)
{
    size_t bytes = FXL_RASTER_BAND_BYTES(FW, bh, fmt), i;
    uint8_t *band = malloc(bytes + GUARD);
    uint16_t *depth = malloc(FXL_RASTER_DEPTH_BYTES(FW, bh));
    fxl_raster r;
    fxl_raster_config c;

    assert_non_null(band);
    assert_non_null(depth);
    memset(band, 0xA5, bytes + GUARD);
    memset(&c, 0, sizeof c);
    c.width = FW;
    c.height = FH;
    c.band_height = bh;
    c.format = fmt;
    c.shading = sh;
    c.dither = dither;
    c.cull = 1;
    c.background.r = FXL_C(0.2);
    c.background.g = FXL_C(0.25);
    c.background.b = FXL_C(0.3);
    perspective(&c.projection, FW, FH, 40, 0.5, 50);
    memset(f, 0, sizeof *f);
    f->fmt = fmt;
    f->frame = calloc(FXL_RASTER_BAND_BYTES(FW, FH + 8, fmt) + 16, 1);
    assert_non_null(f->frame);
    assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_OK);
    assert_int_equal(fxl_raster_draw(&r, &s->pg, &s->o, 1, collect_raw, f), 0);
    assert_int_equal(f->bad, 0);
    assert_int_equal(f->next_y, FH);
    for (i = bytes; i < bytes + GUARD; i++)
        assert_int_equal(band[i], 0xA5);
    free(band);
    free(depth);
}

/* the test's own decoders of the frame layouts */
static int gray_at(const raw_frame *f, int x, int y)
{
    uint8_t b = f->frame[(size_t)y * ((FW + 1) / 2) + (size_t)x / 2];
    return x & 1 ? b & 15 : b >> 4;
}

static int mono_at(const raw_frame *f, int x, int y)
{
    return (f->frame[(size_t)(y / 8) * FW + (size_t)x] >> (y & 7)) & 1;
}

static void gray4_and_mono1_frames(void **state)
{
    static const fxl_shading modes[3] = {FXL_SHADE_FLAT, FXL_SHADE_GOURAUD, FXL_SHADE_PIXEL};
    static const int gbh[] = {1, 5, 8, FH};
    static const int mbh[] = {8, 16, FH};
    scene_t s;
    int m, k, x, y;

    (void)state;
    scene_setup(&s);
    for (m = 0; m < 3; m++) {
        raw_frame rgb, g0, g, m0, mo;
        int near = 0, lit = 0, bg = fxl_gray4(FXL_C(0.2), FXL_C(0.25), FXL_C(0.3), 0, 0, 0);

        draw(&s, FXL_PIXEL_RGB888, FH, modes[m], 0, &rgb);
        draw(&s, FXL_PIXEL_GRAY4, FH, modes[m], 0, &g0);
        draw(&s, FXL_PIXEL_MONO1, FH, modes[m], 0, &m0);
        assert_int_equal(g0.len, (size_t)((FW + 1) / 2) * FH);
        assert_int_equal(m0.len, (size_t)FW * ((FH + 7) / 8));
        for (y = 0; y < FH; y++) {
            /* the padding nibble holds the background (the band fill) */
            assert_int_equal(g0.frame[(size_t)y * ((FW + 1) / 2) + FW / 2] & 15, bg);
            for (x = 0; x < FW; x++) {
                const uint8_t *p = &rgb.frame[3 * ((size_t)y * FW + x)];
                double Y = (77.0 * p[0] + 150.0 * p[1] + 29.0 * p[2]) / 256.0 / 255.0;
                int want = (int)floor(Y * 15.0 + 0.5), got = gray_at(&g0, x, y);

                /* the RGB888 frame's 8-bit rounding moves a level only at
                 * a tie: never by more than one, rarely at all */
                assert_true(abs(got - want) <= 1);
                near += got == want;
                /* MONO1 rounds the same luma at 1/2: lit iff level >= 8 */
                assert_int_equal(mono_at(&m0, x, y), got >= 8);
                lit += got >= 8;
            }
        }
        assert_true(near >= FW * FH * 97 / 100);
        assert_true(lit > 20 && lit < FW * FH / 2); /* a picture, not a blank */
        /* bands do not change the picture */
        for (k = 0; k < 4; k++) {
            draw(&s, FXL_PIXEL_GRAY4, gbh[k], modes[m], 1, &g);
            if (k == 0)
                memcpy(g0.frame, g.frame, g.len);
            else
                assert_memory_equal(g.frame, g0.frame, g.len);
            free(g.frame);
        }
        for (k = 0; k < 3; k++) {
            draw(&s, FXL_PIXEL_MONO1, mbh[k], modes[m], 1, &mo);
            if (k == 0)
                memcpy(m0.frame, mo.frame, mo.len);
            else
                assert_memory_equal(mo.frame, m0.frame, mo.len);
            free(mo.frame);
        }
        free(rgb.frame);
        free(g0.frame);
        free(m0.frame);
    }
    free(s.o.work);
    mesh_free(&s.hm);
}

/* RGB565_SWAP: the RGB565 frame (native uint16_t) with every pixel's high
 * byte first, whatever the host's byte order; dithered or not, every
 * shading mode (RGB565's own Gouraud span vs the generic span). */
static void rgb565_swap_frames(void **state)
{
    static const fxl_shading modes[3] = {FXL_SHADE_FLAT, FXL_SHADE_GOURAUD, FXL_SHADE_PIXEL};
    scene_t s;
    int m, d;
    size_t i;

    (void)state;
    scene_setup(&s);
    for (m = 0; m < 3; m++)
        for (d = 0; d < 2; d++) {
            raw_frame a, b;
            size_t differ = 0;

            draw(&s, FXL_PIXEL_RGB565, 7, modes[m], d, &a);
            draw(&s, FXL_PIXEL_RGB565_SWAP, 7, modes[m], d, &b);
            assert_int_equal(a.len, b.len);
            for (i = 0; i < a.len / 2; i++) {
                uint16_t v;

                memcpy(&v, a.frame + 2 * i, 2);
                assert_int_equal(b.frame[2 * i], v >> 8);
                assert_int_equal(b.frame[2 * i + 1], v & 0xFF);
                differ += (v >> 8) != (v & 0xFF);
            }
            assert_true(differ > 100); /* the swap is visible */
            free(a.frame);
            free(b.frame);
        }
    free(s.o.work);
    mesh_free(&s.hm);
}

/* A frame of background only: every GRAY4 byte is the background level in
 * both nibbles, every MONO1 byte 0x00 or 0xFF by the luma's side of 1/2. */
static void background_fill(void **state)
{
    static uint8_t band[FXL_RASTER_BAND_BYTES(FW, 16, FXL_PIXEL_GRAY4)];
    static uint16_t depth[FW * 16];
    fxl_raster r;
    fxl_raster_config c;
    fxl_program pg;
    fxl_state st;
    raw_frame f;
    size_t i;
    int k, m;

    (void)state;
    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg), FXL_OK);
    for (k = 0; k < 3; k++) {
        fxl_fixed v = k == 0 ? FXL_C(0.4) : k == 1 ? FXL_C(0.6) : FXL_ONE;
        /* GRAY4: the level (0.4 -> 6, 0.6 -> 9, 1 -> 15) in both nibbles;
         * MONO1: the luma's side of 1/2 */
        const fxl_pixel_format fmt[2] = {FXL_PIXEL_GRAY4, FXL_PIXEL_MONO1};
        const unsigned want[2] = {(k == 0 ? 6u : k == 1 ? 9u : 15u) * 0x11u,
                                  k == 0 ? 0x00u : 0xFFu};

        memset(&c, 0, sizeof c);
        c.width = FW;
        c.height = FH;
        c.band_height = 16;
        c.shading = FXL_SHADE_GOURAUD;
        c.background.r = c.background.g = c.background.b = v;
        fxl_mat4_identity(&c.projection);
        for (m = 0; m < 2; m++) {
            c.format = fmt[m];
            memset(&f, 0, sizeof f);
            f.fmt = c.format;
            f.frame = malloc(FXL_RASTER_BAND_BYTES(FW, FH, c.format));
            assert_int_equal(fxl_raster_init(&r, &c, band, depth), FXL_OK);
            assert_int_equal(fxl_raster_draw(&r, &pg, NULL, 0, collect_raw, &f), 0);
            assert_int_equal(f.len, FXL_RASTER_BAND_BYTES(FW, FH, c.format));
            for (i = 0; i < f.len; i++)
                assert_int_equal(f.frame[i], want[m]);
            free(f.frame);
        }
    }
}

/* Counts the flushes (the fill test reads the buffers themselves). */
static int count_flush(void *user, int x0, int y0, int x1, int y1,
                       const void *px)
{
    (void)x0;
    (void)y0;
    (void)x1;
    (void)y1;
    (void)px;
    ++*(int *)user;
    return 0;
}

/* The band clear (fxli_rgb565_fill, two pixels a 32-bit store, and the
 * depth band's through it) at both 2-byte alignments of the colour and
 * depth bands and every length parity: each of the band's w * h words is
 * the background (depth 0xFFFF), and the words either side are untouched. */
static void rgb565_fill_alignment(void **state)
{
    enum { FG = 4, MAXN = 9 * 3 };
    static uint32_t pix_mem[(2 * FG + MAXN + 2) / 2 + 1];
    static uint32_t dep_mem[(2 * FG + MAXN + 2) / 2 + 1];
    uint16_t *pbase = (uint16_t *)(void *)pix_mem,
             *dbase = (uint16_t *)(void *)dep_mem;
    fxl_state st;
    fxl_program pg;
    fxl_raster r;
    fxl_raster_config c;
    int w, h, po, dof, k, flushes;

    (void)state;
    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(fxl_compile(&st, &pg), FXL_OK);
    memset(&c, 0, sizeof c);
    c.shading = FXL_SHADE_GOURAUD;
    c.format = FXL_PIXEL_RGB565;
    c.background.r = FXL_C(0.8);
    c.background.g = FXL_C(0.3);
    c.background.b = FXL_C(0.6);
    fxl_mat4_identity(&c.projection);
    for (w = 1; w <= 9; w++)
        for (h = 1; h <= 3; h++)
            for (po = 0; po < 2; po++)
                for (dof = 0; dof < 2; dof++) {
                    uint16_t *p = pbase + FG + po, *d = dbase + FG + dof;
                    uint16_t bg = fxl_rgb565(c.background.r, c.background.g,
                                             c.background.b, 0, 0, 0);
                    int n = w * h;

                    for (k = 0; k < 2 * FG + MAXN + 2; k++)
                        pbase[k] = dbase[k] = 0xA55Au;
                    c.width = w;
                    c.height = h;
                    c.band_height = h;
                    flushes = 0;
                    assert_int_equal(fxl_raster_init(&r, &c, p, d), FXL_OK);
                    assert_int_equal(fxl_raster_draw(&r, &pg, NULL, 0,
                                                     count_flush, &flushes),
                                     0);
                    assert_int_equal(flushes, 1);
                    for (k = -FG - po; k < n + FG; k++) {
                        int in = k >= 0 && k < n;
                        assert_int_equal(p[k], in ? bg : 0xA55Au);
                    }
                    for (k = -FG - dof; k < n + FG; k++) {
                        int in = k >= 0 && k < n;
                        assert_int_equal(d[k], in ? 0xFFFFu : 0xA55Au);
                    }
                }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(gray4_against_double),
        cmocka_unit_test(dither_tile_average),
        cmocka_unit_test(band_sizes),
        cmocka_unit_test(mono1_band_height_rule),
        cmocka_unit_test(gray4_and_mono1_frames),
        cmocka_unit_test(rgb565_swap_frames),
        cmocka_unit_test(background_fill),
        cmocka_unit_test(rgb565_fill_alignment),
    };

    return cmocka_run_group_tests(tests, NULL, NULL);
}
