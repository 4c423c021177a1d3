/*
 * fxl_format.h - the pixel formats of the colour band, one description
 * each (fxl_format.c's table), each format's code in its own file
 * (fxl_format_rgb888.c, fxl_format_rgb565.c, fxl_format_rgb565_swap.c,
 * fxl_format_gray4.c, fxl_format_mono1.c).
 *
 * A format says how many bytes a pixel takes (FXL_PIXEL_BYTES), how a
 * colour becomes a pixel (pack: the background, once per frame), how a
 * band is filled with one pixel (fill), how the generic span stores a
 * pixel (put), and may store a batch of them (put_n: per-pixel shading's
 * lit pixels), and may give Gouraud rows of its own (rows_gouraud,
 * chosen once per triangle, so that its inner loop packs inline: no call
 * per pixel; optional: 0 means the generic span with put). They must give
 * the generic span's pixels bit for bit. A format may also give plane rows
 * (rows_plane, FXL_RASTER_AFFINE): the colours of the triangle's plane
 * within the bound fxl_raster_plane.c states, not the generic span's
 * (RGB888, RGB565 and RGB565_SWAP; the last two share theirs). Adding a format: a value in
 * fxl_pixel_format, its bits in FXL_PIXEL_BITS and bytes in FXL_PIXEL_BYTES
 * (0 below a byte, and then its band size in FXL_RASTER_BAND_BYTES), a file
 * fxl_format_<name>.c and a row in the table (and its functions in
 * tools/mcu/stack_indirect.txt).
 */
#ifndef FXL_FORMAT_H
#define FXL_FORMAT_H

#include "fxl_raster_tri.h"

/* The fxl_pixel_format values are 0 .. FXLI_FORMAT_COUNT - 1. */
#define FXLI_FORMAT_COUNT 5

typedef struct {
    unsigned bytes; /* FXL_PIXEL_BYTES(format) */
    /* A Q16.16 colour (channels clamped to [0, 1]) as the bytes of one
     * pixel as it lies in the band (the rest of px zero); dither != 0: the
     * format's ordered dither at screen pixel (x, y), else rounding. */
    void (*pack)(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither, int x,
                 int y, uint8_t px[4]);
    /* n pixels from the band's start set to the packed pixel px; for the
     * sub-byte formats (bytes == 0: GRAY4, MONO1) n is the band's bytes
     * and px[0] a byte of background pixels. */
    void (*fill)(void *pixels, size_t n, const uint8_t px[4]);
    /* Stores a Q16.16 colour at element i of r's band, which is screen
     * pixel (x, y) (for the dither pattern). */
    void (*put)(const fxl_raster *r, size_t i, int x, int y, fxl_fixed cr,
                fxl_fixed cg, fxl_fixed cb);
    /* Stores n Q16.16 colours c[j] at elements i[j] of r's band, screen
     * pixels (x[j], y[j]): the pixels of put on each, one call for a batch
     * of per-pixel shading's lit pixels (fxl_raster_span.c); or 0 (put on
     * each). */
    void (*put_n)(const fxl_raster *r, int n, const size_t *i, const int *x,
                  const int *y, const fxl_color *c);
    /* Gouraud (not separate specular) rows of a g16 triangle, or 0 (the
     * generic fxli_draw_span on each line). */
    fxli_rows_fn rows_gouraud;
    /* Gouraud rows of a g16 triangle whose colours are its plane
     * (t->plane: fxli_plane_setup, FXL_RASTER_AFFINE), or 0 (the format
     * draws every triangle by rows_gouraud or the generic span). */
    fxli_rows_fn rows_plane;
} fxli_format;

/* Whether a Gouraud span's depth accumulator zq (Q32, two's complement
 * in 64 bits) stays in [0, 2^48) for zq, zq + dzq, ..., zq + n dzq: then
 * each pixel's depth is the high word with no clamp (fxl_format.c). */
int fxli_depth_inside(uint64_t zq, uint64_t dzq, int n);

/* Whether every span pixel of g32 triangle t has the accumulator's depth
 * inside 0..65535 (no clamp needed: fxl_format.c says why). */
int fxli_depth_safe(const fxl_tri *t);

/* The description of format f, or 0 when f is not a format. */
const fxli_format *fxli_format_of(fxl_pixel_format f);

/* Each format's operations (fxl_format_<name>.c). */
void fxli_rgb888_pack(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither,
                      int x, int y, uint8_t px[4]);
void fxli_rgb888_fill(void *pixels, size_t n, const uint8_t px[4]);
void fxli_rgb888_put(const fxl_raster *r, size_t i, int x, int y,
                     fxl_fixed cr, fxl_fixed cg, fxl_fixed cb);
void fxli_rgb888_put_n(const fxl_raster *r, int n, const size_t *i,
                       const int *x, const int *y, const fxl_color *c);

void fxli_rgb888_rows_gouraud(const fxl_tri_ctx *c, const fxl_tri *t,
                              int py0, int py1);
void fxli_rgb888_rows_plane(const fxl_tri_ctx *c, const fxl_tri *t,
                            int py0, int py1);

void fxli_rgb565_pack(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither,
                      int x, int y, uint8_t px[4]);
void fxli_rgb565_fill(void *pixels, size_t n, const uint8_t px[4]);
void fxli_rgb565_put(const fxl_raster *r, size_t i, int x, int y,
                     fxl_fixed cr, fxl_fixed cg, fxl_fixed cb);
void fxli_rgb565_put_n(const fxl_raster *r, int n, const size_t *i,
                       const int *x, const int *y, const fxl_color *c);
void fxli_rgb565_rows_gouraud(const fxl_tri_ctx *c, const fxl_tri *t,
                              int py0, int py1);
void fxli_rgb565_rows_plane(const fxl_tri_ctx *c, const fxl_tri *t,
                            int py0, int py1);
void fxli_rgb565_swap_rows_plane(const fxl_tri_ctx *c, const fxl_tri *t,
                                 int py0, int py1);

/* The ordered dither's thresholds in units of 2^11 (a threshold in Q16 is
 * q 2^11): row 0 rounds (q = 16: 1/2), rows 1..4 are the 4x4 Bayer matrix
 * B of screen line y & 3, q = 2 B + 1 ((B + 0.5) / 16). ROW(q0, q1, q2,
 * q3) for each of the five rows, q_j that of x & 3 = j: the one definition
 * of fxli_dither_thr (fxl_format.c) and of the RGB565 plane rows' packed
 * words (fxl_format_rgb565.c), so that the two cannot disagree. */
#define FXLI_DITHER_Q(b) (2u * (b) + 1u)
#define FXLI_DITHER_ROWS(ROW)                                                \
    ROW(16u, 16u, 16u, 16u),                                                 \
        ROW(FXLI_DITHER_Q(0), FXLI_DITHER_Q(8), FXLI_DITHER_Q(2),            \
            FXLI_DITHER_Q(10)),                                              \
        ROW(FXLI_DITHER_Q(12), FXLI_DITHER_Q(4), FXLI_DITHER_Q(14),          \
            FXLI_DITHER_Q(6)),                                               \
        ROW(FXLI_DITHER_Q(3), FXLI_DITHER_Q(11), FXLI_DITHER_Q(1),           \
            FXLI_DITHER_Q(9)),                                               \
        ROW(FXLI_DITHER_Q(15), FXLI_DITHER_Q(7), FXLI_DITHER_Q(13),          \
            FXLI_DITHER_Q(5))

/* Every format's ordered dither (fxl_format.c): thresholds in Q16 from
 * FXLI_DITHER_ROWS, row 0 rounding (1/2), rows 1..4 the 4x4 Bayer matrix
 * for screen line y & 3, so all formats share one pattern. */
extern const uint32_t fxli_dither_thr[5][4];

static inline uint32_t fxli_dither_at(int dither, int x, int y)
{
    return fxli_dither_thr[dither ? 1 + (y & 3) : 0][x & 3];
}

/* The luma of a colour, Q16 in [0, 2^16]: (77 r + 150 g + 29 b) / 256
 * (BT.601's 0.299, 0.587, 0.114 to 1/256; the weights sum to 256 so white
 * is exactly 2^16), rounded; r, g, b Q16.16 clamped to [0, 1]. At most
 * 256 * 2^16 = 2^24 before the shift. (fxl_format_gray4.c) */
uint32_t fxli_luma(fxl_fixed r, fxl_fixed g, fxl_fixed b);

/* The band row of element i at column x of a sub-byte format's band
 * (element i = row * width + x, as the generic span counts): a division,
 * the price of the generic path for these formats. */
static inline size_t fxli_band_row(const fxl_raster *r, size_t i, int x)
{
    return (i - (size_t)x) / (size_t)r->cfg.width;
}

void fxli_rgb565_swap_pack(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither,
                           int x, int y, uint8_t px[4]);
void fxli_rgb565_swap_fill(void *pixels, size_t n, const uint8_t px[4]);
void fxli_rgb565_swap_put(const fxl_raster *r, size_t i, int x, int y,
                          fxl_fixed cr, fxl_fixed cg, fxl_fixed cb);
void fxli_rgb565_swap_put_n(const fxl_raster *r, int n, const size_t *i,
                            const int *x, const int *y, const fxl_color *c);

void fxli_gray4_pack(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither,
                     int x, int y, uint8_t px[4]);
void fxli_gray4_put(const fxl_raster *r, size_t i, int x, int y,
                    fxl_fixed cr, fxl_fixed cg, fxl_fixed cb);

void fxli_mono1_pack(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither,
                     int x, int y, uint8_t px[4]);
void fxli_mono1_put(const fxl_raster *r, size_t i, int x, int y,
                    fxl_fixed cr, fxl_fixed cg, fxl_fixed cb);

/* GRAY4 and MONO1 fill the band byte by byte (fxl_format.c). */
void fxli_bytes_fill(void *pixels, size_t n, const uint8_t px[4]);

#endif
