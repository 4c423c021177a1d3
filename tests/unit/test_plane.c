/*
 * test_plane.c - the affine colour plane of Gouraud triangles
 * (FXL_RASTER_AFFINE, src/raster/fxl_raster_plane.c), RGB888, RGB565 and
 * RGB565_SWAP, dithered and not. Each triangle is drawn by the library as
 * built (tri_draw_lib) and by a copy built with FXL_RASTER_AFFINE=0
 * (tri_draw_copy: the perspective-correct spans of before the option;
 * tests/unit/tri_draw.h, mk/render.mk):
 *   - triangles inside the condition (D (wmax - wmin) at most 0.9 of its
 *     limit): every pixel's level in each channel is that of a colour
 *     within the stated bound (64 N - 1 units of 2^-16, N =
 *     FXL_RASTER_AFFINE) of the perspective-correct colour, computed here
 *     in double from the same vertices; the two builds cover the same
 *     pixels, differ by at most one level, and do differ somewhere (the
 *     plane is taken); depth at most one unit apart; RGB565_SWAP is
 *     RGB565's pixels high byte first;
 *   - triangles outside it (at least 1.1 of the limit): the same bytes,
 *     pixels and depth, as the build without the option, one at a time
 *     and overlapping in one frame;
 *   - the plane rows' walk (fxli_pwalk) gives fxli_line_span's spans on
 *     every line from any first line on (a band's), for random g32
 *     triangles with vertices on pixel centres' lines, horizontal and
 *     vertical edges, through the rows' own line step (fxli_pwalk_line);
 *   - the plane's set-up in 32-bit words (a copy of fxl_raster_plane.c
 *     with FXLI_PLANE_MUL32, the Cortex-M0+'s) against the library's (the
 *     host's 64-bit products; with FXL_MUL64 0 the same 32-bit code),
 *     set-up and restore, field for field, on triangles at the bounds of
 *     its shorter products: vertex differences of a colour and of the
 *     depth exactly -2^15 and 2^15 - 1 (fxli_dot2_15s) and one beyond,
 *     depth and colour steps on both sides of 2^26 (fxli_lin16s), vertex
 *     0 at every fraction of a pixel; and that no shorter product is
 *     taken outside its range (FXLI_PLANE_RANGE: the host may widen an
 *     int32 sum that would wrap on the core);
 *   - fxli_bitlen_hi (fxli_vary_g's shift) and the soft count-leading-
 *     zeros it takes on cores without one against a bit count.
 * Vertex colours include 0 and 65535 (the plane's range argument).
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
#include "test_rng.h"
#include "tri_draw.h"
/* the walk's divide shortcut of cores without a divide, here too (the
 * walk below and small_quotient) */
#define FXLI_DIV_SMALLQ 1
#include "../../src/raster/fxl_raster_tri.h" /* fxli_pwalk, fxli_line_span */
#include "test_tri.h" /* walk_tri, box_lines, test_tri_range */

/* fxl_raster_plane.c again, its 32-bit sums forced on (the Cortex-M0+'s
 * set-up; its external symbols renamed: the library's are linked too),
 * for plane_short_paths */
#undef FXLI_PLANE_MUL32
#define FXLI_PLANE_MUL32 1
/* each shorter product taken outside its range, counted */
static long n_range;
#define FXLI_PLANE_RANGE(in_range) ((void)(n_range += !(in_range)))
#define fxli_plane_setup plane_setup_m32
#define fxli_plane_restore plane_restore_m32
#include "../../src/raster/fxl_raster_plane.c"
#undef fxli_plane_setup
#undef fxli_plane_restore
int plane_setup_m32(fxl_tri *t, uint32_t A, int32_t dbx0, int32_t dbx1);
void plane_restore_m32(fxl_tri *t, const uint16_t *h);

#define PD_W 96
#define PD_H 64
#define NPIX (PD_W * PD_H)
#define NTRI 400

/* the condition's limit, D (wmax - wmin) <= K wmin */
#define K_LIMIT (256.0 * FXL_RASTER_AFFINE - 32.0)
/* the limit triangles are made against: with FXL_RASTER_AFFINE 0 (no
 * triangle takes the plane, K_LIMIT < 0) that of N = 1, so that the
 * triangles outside it still exist to be compared with the exact copy */
#define K_GEN (FXL_RASTER_AFFINE > 0 ? K_LIMIT : 224.0)
/* the stated bound, in units of 2^-16 (a little for the double's own) */
#define BOUND (64.0 * FXL_RASTER_AFFINE - 1.0 + 0.01)

static uint32_t rng = 12345u;

static uint32_t next(void) { return rng_lcg(&rng) >> 8; /* 24 bits */ }

static double uniform(void)
{
    return next() / 16777216.0;
}

static int32_t colour(void)
{
    uint32_t k = next() % 3;
    return k == 0 ? 0 : k == 1 ? 65535 : (int32_t)(next() % 65536);
}

/* Draws triangles t[0..n-1] with `draw` (the library or its copy) into a
 * cleared PD_W x PD_H frame (one band, black, Gouraud: the colours v[0..2],
 * the back face's v[3..5] the same) of format fmt (RGB888, RGB565 or
 * RGB565_SWAP), dithered or not: pix gets the band's bytes, dep its
 * depth. */
static void plane_draw(tri_draw_fn *draw, const fxl_svert (*t)[3], int n,
                       fxl_pixel_format fmt, int dither, uint8_t *pix,
                       uint16_t *dep)
{
    const tri_frame f = {PD_W, PD_H, fmt, FXL_SHADE_GOURAUD, dither, NULL, 6, 0};

    draw(&f, t, n, pix, dep);
}

static double area2(const fxl_svert *t)
{
    return (double)(t[1].x - t[0].x) * (t[2].y - t[0].y) -
           (double)(t[1].y - t[0].y) * (t[2].x - t[0].x);
}

/* A random triangle over the frame (a little beyond its edges) whose
 * D (wmax - wmin) / (K wmin) is `ratio`, not a sliver: every weight step
 * is below 2^31 (fxli_depth_safe's condition for the plane). Colours in
 * v[0..2], the same in v[3..5] (either facing), the other varyings 0. */
static void make_tri(fxl_svert *t, double ratio)
{
    memset(t, 0, 3 * sizeof *t);
    for (;;) {
        double w0 = 0.5 + 7.5 * uniform(), d, rel;
        int k, j, ok = 1;

        for (k = 0; k < 3; k++) {
            t[k].x = (int32_t)(next() % (16 * (PD_W + 8))) - 64;
            t[k].y = (int32_t)(next() % (16 * (PD_H + 8))) - 64;
            t[k].z = 1000 + (int32_t)(next() % 60000);
            for (j = 0; j < 3; j++)
                t[k].v[j] = t[k].v[3 + j] = colour();
        }
        d = (double)test_tri_range(&t[0], &t[1], &t[2]);
        if (d < 256)
            continue;
        /* wmax / wmin - 1 = ratio K / D: vertex 0 the nearest, one of the
         * others the farthest */
        rel = ratio * K_GEN / d;
        t[0].w = (int32_t)(w0 * 65536);
        t[1].w = (int32_t)(w0 * (1 + rel) * 65536);
        t[2].w = (int32_t)(w0 * (1 + rel * uniform()) * 65536);
        {
            double a = fabs(area2(t));
            for (k = 0; k < 3; k++) {
                double dy = fabs((double)t[(k + 1) % 3].y - t[k].y);
                ok = ok && a > 16 * dy;
            }
            if (!ok || a < 16 * 16 * 20)
                continue;
        }
        /* the integers' own ratio, as the library tests it */
        {
            double wmin = t[0].w, wmax = t[0].w;
            for (k = 1; k < 3; k++) {
                wmin = t[k].w < wmin ? t[k].w : wmin;
                wmax = t[k].w > wmax ? t[k].w : wmax;
            }
            rel = d * (wmax - wmin) / (K_GEN * wmin);
            if (ratio < 1 ? rel <= 0.9 : rel >= 1.1)
                return;
        }
    }
}

static const int bayer[4][4] = {
    {0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

/* The level of colour c (units of 2^-16, clamped to [0, 1]) in a channel of
 * maxv levels at pixel (x, y): floor(c maxv + th), fxl_rgb565's rule. */
static int level(double c, int maxv, int dither, int x, int y)
{
    double th = dither ? bayer[y & 3][x & 3] * 4096 + 2048 : 32768;

    c = c < 0 ? 0 : c > 65536 ? 65536 : c;
    return (int)floor((c * maxv + th) / 65536);
}

/* pixel i of a band: its RGB565 value, or RGB888's as 0xRRGGBB */
static unsigned px565(const uint8_t *p, size_t i, fxl_pixel_format fmt)
{
    uint16_t v;

    if (fmt == FXL_PIXEL_RGB888)
        return (unsigned)p[3 * i] << 16 | (unsigned)p[3 * i + 1] << 8 |
               p[3 * i + 2];
    if (fmt == FXL_PIXEL_RGB565_SWAP)
        return (unsigned)p[2 * i] << 8 | p[2 * i + 1];
    memcpy(&v, p + 2 * i, 2);
    return v;
}

/* The perspective-correct colour (channel j) at pixel (x, y), double. */
static double persp(const fxl_svert *t, int x, int y, int j)
{
    double X = 16.0 * x + 8, Y = 16.0 * y + 8, b[3], s = 0, c = 0;
    int k;

    for (k = 0; k < 3; k++) {
        const fxl_svert *p = &t[(k + 1) % 3], *q = &t[(k + 2) % 3];
        /* the edge opposite vertex k, over the doubled area */
        b[k] = ((double)(q->x - p->x) * (Y - p->y) -
                (double)(q->y - p->y) * (X - p->x)) /
               ((double)(q->x - p->x) * (t[k].y - p->y) -
                (double)(q->y - p->y) * (t[k].x - p->x));
    }
    for (k = 0; k < 3; k++) {
        s += b[k] / t[k].w;
        c += b[k] / t[k].w * t[k].v[j];
    }
    return c / s;
}

static void inside_condition(void **state)
{
    static const fxl_pixel_format fmts[2] = {FXL_PIXEL_RGB565,
                                             FXL_PIXEL_RGB565_SWAP};
    static const int maxv[2][3] = {{31, 63, 31}, {255, 255, 255}},
                     shift[2][3] = {{11, 5, 0}, {16, 8, 0}};
    static const fxl_pixel_format own[2] = {FXL_PIXEL_RGB565,
                                            FXL_PIXEL_RGB888};
    uint8_t *on = malloc(3 * NPIX), *off = malloc(3 * NPIX),
            *sw = malloc(3 * NPIX);
    uint16_t *don = malloc(2 * NPIX), *doff = malloc(2 * NPIX),
             *dsw = malloc(2 * NPIX);
    long pixels = 0, differ = 0, bad = 0, deep = 0;
    int n, d, f, o;

    (void)state;
    assert_non_null(on);
    assert_non_null(off);
    assert_non_null(sw);
    assert_non_null(don);
    assert_non_null(doff);
    assert_non_null(dsw);
    if (FXL_RASTER_AFFINE == 0)
        skip(); /* nothing takes the plane */
    rng = 12345u;
    for (n = 0; n < NTRI; n++) {
        fxl_svert t[1][3];

        make_tri(t[0], 0.9 * uniform());
        for (o = 0; o < 2; o++)
        for (d = 0; d < 2; d++) {
            /* RGB888 has no dither: rounding either way */
            int dd = o == 1 ? 0 : d;
            size_t i;

            plane_draw(tri_draw_lib, t, 1, own[o], d, on, don);
            plane_draw(tri_draw_copy, t, 1, own[o], d, off, doff);
            for (i = 0; i < NPIX; i++) {
                int x = (int)(i % PD_W), y = (int)(i / PD_W), j;
                unsigned a = px565(on, i, own[o]), b = px565(off, i, own[o]);

                /* the same pixels covered */
                assert_int_equal(don[i] == 0xffff, doff[i] == 0xffff);
                if (don[i] == 0xffff)
                    continue;
                pixels++;
                deep += abs((int)don[i] - (int)doff[i]) > 1;
                differ += a != b;
                for (j = 0; j < 3; j++) {
                    int m = maxv[o][j];
                    int la = (int)(a >> shift[o][j]) & m,
                        lb = (int)(b >> shift[o][j]) & m;
                    double c = persp(t[0], x, y, j);
                    if (la < level(c - BOUND, m, dd, x, y) ||
                        la > level(c + BOUND, m, dd, x, y) ||
                        abs(la - lb) > 1) {
                        if (bad < 5)
                            printf("format %d triangle %d pixel %d,%d "
                                   "channel %d: level %d (exact spans %d), "
                                   "perspective-correct %.2f\n",
                                   (int)own[o], n, x, y, j, la, lb, c);
                        bad++;
                    }
                }
            }
            /* the swapped format: the same pixels, high byte first */
            for (f = 1; f < 2 && o == 0; f++) {
                plane_draw(tri_draw_lib, t, 1, fmts[f], d, sw, dsw);
                for (i = 0; i < NPIX; i++)
                    assert_int_equal(px565(sw, i, fmts[f]),
                                     px565(on, i, FXL_PIXEL_RGB565));
                assert_memory_equal(dsw, don, 2 * NPIX);
            }
        }
    }
    printf("plane: %ld pixels, %ld differ from the exact spans, %ld off "
           "the bound\n", pixels, differ, bad);
    assert_true(pixels > 100000);
    assert_int_equal(bad, 0);
    assert_int_equal(deep, 0);
    assert_true(differ > 0); /* the plane was taken */
    free(on);
    free(off);
    free(sw);
    free(don);
    free(doff);
    free(dsw);
}

static void outside_condition(void **state)
{
    static const fxl_pixel_format fmts[3] = {
        FXL_PIXEL_RGB565, FXL_PIXEL_RGB565_SWAP, FXL_PIXEL_RGB888};
    static fxl_svert t[NTRI][3];
    uint8_t *on = malloc(3 * NPIX), *off = malloc(3 * NPIX);
    uint16_t *don = malloc(2 * NPIX), *doff = malloc(2 * NPIX);
    long pixels = 0;
    int n, d, f;
    size_t i;

    (void)state;
    assert_non_null(on);
    assert_non_null(off);
    assert_non_null(don);
    assert_non_null(doff);
    rng = 777u;
    for (n = 0; n < NTRI; n++)
        make_tri(t[n], 1.1 + 20 * uniform() * uniform());
    for (f = 0; f < 3; f++)
        for (d = 0; d < 2; d++) {
            for (n = 0; n < NTRI; n++) {
                plane_draw(tri_draw_lib, &t[n], 1, fmts[f], d, on, don);
                plane_draw(tri_draw_copy, &t[n], 1, fmts[f], d, off, doff);
                assert_memory_equal(on, off,
                                    FXL_PIXEL_BYTES(fmts[f]) * NPIX);
                assert_memory_equal(don, doff, 2 * NPIX);
                for (i = 0; i < NPIX; i++)
                    pixels += don[i] != 0xffff;
            }
            /* all in one frame: the depth tests between them alike */
            plane_draw(tri_draw_lib, t, NTRI, fmts[f], d, on, don);
            plane_draw(tri_draw_copy, t, NTRI, fmts[f], d, off, doff);
            assert_memory_equal(on, off, FXL_PIXEL_BYTES(fmts[f]) * NPIX);
            assert_memory_equal(don, doff, 2 * NPIX);
        }
    printf("outside the condition: %ld pixels the same\n", pixels);
    assert_true(pixels > 100000);
    free(on);
    free(off);
    free(don);
    free(doff);
}

/* A coordinate in 1/16 pixel within +-span / 2, on a pixel centre's line
 * (8 mod 16) one time in three, so that vertices (the middle one too) and
 * horizontal edges lie on the lines the walk steps. */
static int32_t walk_coord(int32_t span)
{
    int32_t v = (int32_t)(next() % (uint32_t)span) - span / 2;

    return next() % 3 == 0 ? (v & ~15) + 8 : v;
}

/* fxli_pwalk against fxli_line_span: the same lo, hi (or none) on every
 * line of random g32 triangles (edges oriented as fxl_raster_setup.c
 * does), walked from the box's first line or a later one, in frames 1 to
 * 400 wide (spans cut at 0 and width - 1). */
static void plane_walk(void **state)
{
    long lines = 0, spans = 0, switched = 0;
    int n;

    (void)state;
    rng = 4242u;
    for (n = 0; n < 20000; n++) {
        static const int32_t spans16[4] = {16 * 2000, 16 * 300, 16 * 20,
                                           16 * 3};
        int32_t span = spans16[n % 4], x[3], y[3];
        fxl_svert sv[3];
        fxl_tri t;
        fxli_pwalk w;
        int k, py, py0, py1, a0, a1, b0, width, lo, hi;

        for (k = 0; k < 3; k++) {
            x[k] = walk_coord(span);
            y[k] = walk_coord(span);
        }
        if (n % 5 == 0)
            y[1] = y[n % 2 == 0 ? 0 : 2]; /* a horizontal edge */
        if (n % 7 == 0)
            x[2] = x[0]; /* a vertical one */
        /* g32: the box is below 2^15 each way (spans16, walk_coord) */
        if (!walk_tri(&t, sv, x, y))
            continue;
        box_lines(y, &a0, &a1);
        if (a0 > a1)
            continue;
        /* a band's lines: from the box's first or a later one */
        b0 = a0 + (n % 3 == 0 ? (int)(next() % (uint32_t)(a1 - a0 + 1)) : 0);
        py0 = b0;
        py1 = a1;
        width = 1 + (int)(next() % 400u);
        fxli_pwalk_init(&w, &t, &py0, &py1);
        switched += w.next != 0;
        for (py = b0; py <= a1; py++) {
            int in = fxli_line_span(&t, py, width, &lo, &hi);
            int32_t l, h;

            if (py < py0 || py > py1) {
                /* cut off by a horizontal edge: no pixel there */
                assert_false(in);
                continue;
            }
            /* the rows' own line step */
            assert_int_equal(in, fxli_pwalk_line(&w, py, width - 1, &l, &h));
            if (in) {
                assert_int_equal(lo, l);
                assert_int_equal(hi, h);
                spans++;
            }
            lines++;
        }
    }
    printf("plane walk: %ld lines, %ld spans, %ld walks switched edges\n",
           lines, spans, switched);
    assert_true(lines > 1000000 && spans > 500000 && switched > 5000);
}

/* fxli_floor_div32_small (the walk's divides with FXLI_DIV_SMALLQ: its
 * quotients 0 and -1 first, -16..15 by four steps, without a divide;
 * small_quotient_steps below checks the steps' range whole) against floor(a / b) in double
 * (exact: |a|, b < 2^31), around the shortcut's ends -b and b and
 * beyond, for divisors of the walk's edges (16 |dy|, up to 2^21). */
static void small_quotient(void **state)
{
    long n, fast = 0;

    (void)state;
    for (n = 0; n < 400000; n++) {
        int32_t b = (int32_t)(1 + next() % (n & 1 ? 64u : (1u << 21)));
        int32_t a, q, r;
        double fq;

        switch (n % 4) {
        case 0: /* -3b .. 3b */
            a = (int32_t)((int64_t)(next() % (6u * (uint32_t)b + 1u)) -
                          3 * (int64_t)b);
            break;
        case 1: /* the ends of the shortcut: -b - 1 .. -b + 1, b - 1 .. b + 1 */
            a = (int32_t)(next() & 1 ? -b : b) + (int32_t)(next() % 3u) - 1;
            break;
        default: /* anything below 2^30 in magnitude */
            a = (int32_t)(next() % (1u << 24)) * 64 - (1 << 29);
            break;
        }
        q = fxli_floor_div32_small(a, b, &r);
        fq = floor((double)a / (double)b);
        if ((double)q != fq || r != (int32_t)((int64_t)a - (int64_t)fq * b))
            fail_msg("floor(%ld / %ld): %ld rem %ld", (long)a, (long)b,
                     (long)q, (long)r);
        fast += a >= -b && a < b;
    }
    printf("small quotients: %ld of 400000 in the shortcut's range\n", fast);
    assert_true(fast > 60000);
}

/* fxli_floor_div32_small's four-step shortcut (FXLI_DIV_SMALLQ, quotients
 * -16..15 without a divide) against C's `/` and `%` in 64 bits, over the
 * range its callers use: b = 16 |dy| in [16, 2^19] (a g32 triangle's
 * edges, fxli_pedge_init) and any |a| < 2^31. Every a in [-17 b, 17 b]
 * for b = 1..160 (the shortcut's ends -16 b and 16 b, each step's b 2^k
 * and beyond); for b at random up to 2^19 and at 2^19, a next to every
 * multiple k b, k = -17..17, and at random. */
static int32_t floor_ref(int32_t a, int32_t b, int32_t *r)
{
    int64_t q = (int64_t)a / b, m = (int64_t)a % b;

    if (m < 0) {
        q--;
        m += b;
    }
    *r = (int32_t)m;
    return (int32_t)q;
}

static long small_q_fails;

static void check_small_q(int32_t a, int32_t b)
{
    int32_t r, rr, q = fxli_floor_div32_small(a, b, &r),
                   qq = floor_ref(a, b, &rr);
    if ((q != qq || r != rr) && small_q_fails++ < 10)
        printf("fxli_floor_div32_small(%ld, %ld) = %ld rem %ld, want %ld "
               "rem %ld\n", (long)a, (long)b, (long)q, (long)r, (long)qq,
               (long)rr);
}

static void small_quotient_steps(void **state)
{
    int32_t a, b, k, d;
    long n;

    (void)state;
    small_q_fails = 0;
    for (b = 1; b <= 160; b++)
        for (a = -17 * b; a <= 17 * b; a++)
            check_small_q(a, b);
    for (n = 0; n < 20000; n++) {
        b = n == 0 ? 1 << 19 : (int32_t)(16 + next() % (1u << 19));
        for (k = -17; k <= 17; k++)
            for (d = -2; d <= 2; d++)
                check_small_q(k * b + d, b);
        a = (int32_t)(((uint32_t)next() << 7 ^ next()) & 0x7fffffffu);
        check_small_q(a, b);
        check_small_q(-a, b);
        check_small_q((int32_t)0x7fffffff, b);
        check_small_q(-(int32_t)0x7fffffff - 1, b);
    }
    assert_int_equal(small_q_fails, 0);
}

/* fxli_bitlen_hi (fxl_vary_g's shift) against a bit count, for every
 * power of two from 2^16 up and its neighbours and random d >= 2^16;
 * and the soft count-leading-zeros it takes on armv6-m and RV32 without
 * Zbb (fxli_clz32_soft, here on the host), so that both paths are
 * checked. */
static int bits_ref(uint32_t d)
{
    int n = 0;

    while (d != 0) {
        d >>= 1;
        n++;
    }
    return n;
}

static void bitlen_hi(void **state)
{
    long n;
    int k;

    (void)state;
    for (k = 16; k < 32; k++) {
        uint32_t p = (uint32_t)1 << k;
        uint32_t v[3] = {p, p + 1u, p + (p - 1u)};
        int j;
        for (j = 0; j < 3; j++) {
            assert_int_equal(fxli_bitlen_hi(v[j]), bits_ref(v[j]));
            assert_int_equal(32 - fxli_clz32_soft(v[j]), bits_ref(v[j]));
        }
        if (k > 16) {
            assert_int_equal(fxli_bitlen_hi(p - 1u), k);
            assert_int_equal(32 - fxli_clz32_soft(p - 1u), k);
        }
    }
    for (n = 0; n < 200000; n++) {
        uint32_t d = (next() << 16) | (next() & 0xffffu);
        d >>= next() % 16u;
        if (d < 65536u)
            d += 65536u;
        assert_int_equal(fxli_bitlen_hi(d), bits_ref(d));
        assert_int_equal(32 - fxli_clz32_soft(d), bits_ref(d));
    }
}

/* The fields a plane triangle's rows read, and whether it took the plane */
static int plane_differs(const fxl_tri *a, const fxl_tri *b)
{
    int k, d = a->plane != b->plane;

    if (a->plane && b->plane) {
        d = d || a->pz0 != b->pz0 || a->pzx != b->pzx || a->pzy != b->pzy;
        for (k = 0; k < 3; k++)
            d = d || a->pb[k] != b->pb[k] || a->pgx[k] != b->pgx[k] ||
                a->pgy[k] != b->pgy[k];
    }
    return d;
}

/* counts of the bounds' two sides (each must occur) */
static long n_dshort, n_dlong, n_zin, n_zout, n_zfar, n_cin, n_cout,
    n_pdiff;

static void check_short(const fxl_svert *s)
{
    fxl_tri t, u;
    uint16_t h[16];
    int k, j, dmax = 0, pt, pu;
    int32_t zx;

    if (!test_tri_plane_set_up(&t, s))
        return;
    u = t;
    pt = test_tri_plane(fxli_plane_setup, &t);
    pu = test_tri_plane(plane_setup_m32, &u);
    if ((plane_differs(&t, &u) || pt != pu || pt < 0) && n_pdiff++ < 10)
        printf("plane set-up differs: (%d %d %d) (%d %d %d) (%d %d %d)\n",
               (int)s[0].x, (int)s[0].y, (int)s[0].z, (int)s[1].x,
               (int)s[1].y, (int)s[1].z, (int)s[2].x, (int)s[2].y,
               (int)s[2].z);
    if (!t.plane)
        return;
    /* which side of each bound it was on */
    for (j = 0; j < 3; j++) {
        int32_t a = t.gd1[j] < 0 ? -t.gd1[j] - 1 : t.gd1[j],
                b = t.gd2[j] < 0 ? -t.gd2[j] - 1 : t.gd2[j];
        dmax = a > dmax ? a : dmax;
        dmax = b > dmax ? b : dmax;
    }
    if (dmax == 32767)
        n_dshort++;
    else if (dmax == 32768)
        n_dlong++;
    zx = t.pzx < 0 ? -t.pzx - 1 : t.pzx;
    if (zx < (1 << 26) && zx >= (1 << 26) - (1 << 23))
        n_zin++;
    else if (zx >= (1 << 26) && zx < (1 << 26) + (1 << 24))
        n_zout++;
    /* where the short products would overflow (fx zx + fy zy beyond 2^31) */
    if (zx >= (1 << 28))
        n_zfar++;
    for (k = 0; k < 3; k++) {
        int32_t g = t.pgx[k] < 0 ? -t.pgx[k] - 1 : t.pgx[k];
        if (g < (1 << 26) && g >= (1 << 26) - (1 << 23))
            n_cin++;
        else if (g >= (1 << 26) && g < (1 << 26) + (1 << 24))
            n_cout++;
    }
    /* the next band's restore from the steps (as fxl_raster_setup.c keeps
     * them) */
    for (k = 0; k < 3; k++) {
        fxli_unpack16(t.pgx[k], &h[2 * k], &h[2 * k + 1]);
        fxli_unpack16(t.pgy[k], &h[6 + 2 * k], &h[7 + 2 * k]);
    }
    fxli_unpack16(t.pzx, &h[12], &h[13]);
    fxli_unpack16(t.pzy, &h[14], &h[15]);
    memset(t.pb, 0, sizeof t.pb);
    t.pz0 = 0;
    u = t;
    fxli_plane_restore(&t, h);
    plane_restore_m32(&u, h);
    if (plane_differs(&t, &u) && n_pdiff++ < 10)
        printf("plane restore differs: (%d %d) (%d %d) (%d %d)\n",
               (int)s[0].x, (int)s[0].y, (int)s[1].x, (int)s[1].y,
               (int)s[2].x, (int)s[2].y);
}

static void plane_short_paths(void **state)
{
    /* vertex 1's offsets from vertex 0 that make a colour (and the depth)
     * differ by exactly 2^15 - 1 or -2^15 (in), 2^15 or -2^15 - 1 (out) */
    static const int32_t c0s[] = {32768, 32767, 32768, 0, 65535};
    static const int32_t c1s[] = {0, 65535, 65535, 32768, 32767};
    fxl_svert s[3];
    int n, i;

    (void)state;
    n_dshort = n_dlong = n_zin = n_zout = n_zfar = n_cin = n_cout = 0;
    n_pdiff = n_range = 0;
    if (FXL_RASTER_AFFINE == 0) {
        /* no triangle takes the plane: nothing to compare */
        skip();
        return;
    }
    for (n = 0; n < 400000; n++) {
        /* sizes from 1 to 64 pixels, vertex 0 at any fraction; depth
         * ranges up to the whole; nearly equal w (the plane's condition) */
        int32_t size = 16 + (int32_t)(next() % (64 * 16));
        int32_t zr = (int32_t)(next() % 65000u) >> (next() % 12);
        int k, j;

        memset(s, 0, sizeof s);
        for (k = 0; k < 3; k++) {
            s[k].x = 4000 + (int32_t)(next() % (uint32_t)size);
            s[k].y = 4000 + (int32_t)(next() % (uint32_t)size);
            s[k].w = 65536 * 4 + (int32_t)(next() % 16);
            s[k].z = 1 + (int32_t)(next() % (uint32_t)(zr + 1));
            for (j = 0; j < 3; j++)
                s[k].v[j] = (int32_t)(next() % 65536u) >>
                            (next() % 4 == 0 ? 0 : 3);
        }
        if (n % 4 == 0) {
            /* a colour and the depth at the bounds of fxli_dot2_15s */
            i = (int)(next() % 5);
            s[0].v[n % 3] = c0s[i];
            s[1].v[n % 3] = c1s[i];
            s[0].z = 1 + c0s[i] / 2 * 2 - (c0s[i] > 32767);
            s[1].z = s[0].z + (c1s[i] - c0s[i]);
            if (s[1].z < 1 || s[1].z > 65534)
                s[1].z = s[0].z;
            s[2].z = s[0].z;
        }
        check_short(s);
    }
    printf("plane 32-bit against 64-bit: vertex differences 2^15 - 1 %ld, "
           "2^15 %ld; depth steps below 2^26 %ld, above %ld; colour steps "
           "below %ld, above %ld; depth steps of 2^28 or more %ld\n",
           n_dshort, n_dlong, n_zin, n_zout, n_cin, n_cout, n_zfar);
    assert_int_equal(n_pdiff, 0);
    assert_int_equal(n_range, 0);
    assert_true(n_dshort > 0 && n_dlong > 0);
    assert_true(n_zin > 0 && n_zout > 0 && n_zfar > 0);
    assert_true(n_cin > 0 && n_cout > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(inside_condition),
        cmocka_unit_test(outside_condition),
        cmocka_unit_test(plane_walk),
        cmocka_unit_test(small_quotient),
        cmocka_unit_test(small_quotient_steps),
        cmocka_unit_test(bitlen_hi),
        cmocka_unit_test(plane_short_paths),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
