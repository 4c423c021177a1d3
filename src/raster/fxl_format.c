/*
 * fxl_format.c - the table of pixel formats (fxl_format.h) and what uses
 * it for every format alike: clearing a band.
 */
#include "fxl_format.h"

/* the plane rows only where FXL_RASTER_AFFINE takes them (0: not linked) */
#if FXL_RASTER_AFFINE
#define PLANE(f) f
#else
#define PLANE(f) 0
#endif

static const fxli_format formats[FXLI_FORMAT_COUNT] = {
    /* indexed by fxl_pixel_format */
    {FXL_PIXEL_BYTES(FXL_PIXEL_RGB888), fxli_rgb888_pack, fxli_rgb888_fill,
     fxli_rgb888_put, fxli_rgb888_put_n, fxli_rgb888_rows_gouraud,
     PLANE(fxli_rgb888_rows_plane)},
    {FXL_PIXEL_BYTES(FXL_PIXEL_RGB565), fxli_rgb565_pack, fxli_rgb565_fill,
     fxli_rgb565_put, fxli_rgb565_put_n, fxli_rgb565_rows_gouraud,
     PLANE(fxli_rgb565_rows_plane)},
    /* the sub-byte formats and the swapped RGB565: the generic span (the
     * swapped RGB565 RGB565's plane rows, so that the two stay the same
     * pixels; and a batch store of its own) */
    {FXL_PIXEL_BYTES(FXL_PIXEL_RGB565_SWAP), fxli_rgb565_swap_pack,
     fxli_rgb565_swap_fill, fxli_rgb565_swap_put, fxli_rgb565_swap_put_n, 0,
     PLANE(fxli_rgb565_swap_rows_plane)},
    {FXL_PIXEL_BYTES(FXL_PIXEL_GRAY4), fxli_gray4_pack, fxli_bytes_fill,
     fxli_gray4_put, 0, 0, 0},
    {FXL_PIXEL_BYTES(FXL_PIXEL_MONO1), fxli_mono1_pack, fxli_bytes_fill,
     fxli_mono1_put, 0, 0, 0},
};

/* q 2^11 (q <= 31: below 2^16) */
#define T_(a, b, c, d) {(a) << 11, (b) << 11, (c) << 11, (d) << 11}
const uint32_t fxli_dither_thr[5][4] = {FXLI_DITHER_ROWS(T_)};
#undef T_

/* The table's rows are in the enum's order. */
typedef char fxl_assert_format_order[FXL_PIXEL_RGB888 == 0 &&
                                             FXL_PIXEL_RGB565 == 1 &&
                                             FXL_PIXEL_RGB565_SWAP == 2 &&
                                             FXL_PIXEL_GRAY4 == 3 &&
                                             FXL_PIXEL_MONO1 == 4
                                         ? 1
                                         : -1];

const fxli_format *fxli_format_of(fxl_pixel_format f)
{
    /* the enum's type may be signed or unsigned: compare as int */
    int i = (int)f;

    return i >= 0 && i < FXLI_FORMAT_COUNT ? &formats[i] : 0;
}

void fxli_bytes_fill(void *pixels, size_t n, const uint8_t px[4])
{
    uint8_t *p = (uint8_t *)pixels;
    size_t i;

    for (i = 0; i < n; i++)
        p[i] = px[0];
}

void fxli_clear_band(const fxl_raster *r, int y0, int y1)
{
    static const uint8_t far[4] = {0xffu, 0xffu, 0, 0};
    size_t n = (size_t)(y1 - y0 + 1) * (size_t)r->cfg.width;
    const fxli_format *f = &formats[r->cfg.format];

    /* the far depth 0xffff: 16-bit words as RGB565's pixels, the same
     * (word-store) fill */
    fxli_rgb565_fill(r->depth, n, far);
    /* sub-byte formats: the band's bytes (padding nibbles and the last
     * page's lines past y1 included) */
    f->fill(r->pixels,
            f->bytes != 0 ? n
                          : FXL_RASTER_BAND_BYTES(r->cfg.width, y1 - y0 + 1,
                                                  r->cfg.format),
            r->bg);
}

/* Whether the depth accumulator zq (Q32, two's complement in 64 bits)
 * stays inside [0, 2^48) for the n + 1 pixels zq, zq + dzq, ..., zq + n
 * dzq: then each pixel's depth is the high word, no clamp needed (the
 * values are linear in the pixel, so the two ends bound them). Steps of
 * 2^40 or more (needles) are not checked: the clamping loop takes them. */
int fxli_depth_inside(uint64_t zq, uint64_t dzq, int n)
{
    int64_t z0, dz, z1;

    if (zq >= ((uint64_t)1 << 48))
        return 0;
    z0 = (int64_t)zq;
    dz = dzq >= ((uint64_t)1 << 63) ? -(int64_t)(~dzq) - 1 : (int64_t)dzq;
    if (dz >= ((int64_t)1 << 40) || dz <= -((int64_t)1 << 40))
        return 0;
    z1 = z0 + (int64_t)n * dz; /* |n dz| < 2^53 */
    return z1 >= 0 && z1 < ((int64_t)1 << 48);
}

/* The depth at a pixel centre inside the triangle is a convex combination
 * of the vertices' z, in [zmin, zmax]. The accumulator differs from it by
 * less than one unit: its start uses weights floor or one less of the exact
 * ones (below 2 (|dz1| + |dz2|) < 2^18 of 2^30 a unit) and its step the
 * weight steps db truncated (below |dz1| + |dz2| < 2^17 a pixel, 2^29 over
 * 4,096 pixels) unless a step was capped (|db| = 2^32: a needle, whose
 * lines have one pixel, taken without a step). So with zmin >= 1 and zmax
 * <= 65534 no span pixel needs the clamp. */
int fxli_depth_safe(const fxl_tri *t)
{
    int32_t z0 = t->v[0]->z, z1 = t->v[1]->z, z2 = t->v[2]->z;
    int32_t mn = z0 < z1 ? z0 : z1, mx = z0 > z1 ? z0 : z1;

    mn = mn < z2 ? mn : z2;
    mx = mx > z2 ? mx : z2;
    return mn >= 1 && mx <= 65534 && t->db[0] < ((int64_t)1 << 32) &&
           t->db[0] > -((int64_t)1 << 32) && t->db[1] < ((int64_t)1 << 32) &&
           t->db[1] > -((int64_t)1 << 32);
}
