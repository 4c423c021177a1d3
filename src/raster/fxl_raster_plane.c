/*
 * fxl_raster_plane.c - the affine colour plane of a Gouraud triangle
 * (FXL_RASTER_AFFINE): when it may replace the perspective-correct colours,
 * and its per-pixel steps.
 *
 * The perspective-correct colour at a pixel with screen weights b_k (sum 1)
 * is c_p = sum(l_k c_k), l_k = b_k r_k / sum(b_j r_j), r_k = 1 / w_k (clip
 * w). The plane's is c_a = sum(b_k c_k). As sum(l_k) = sum(b_k) = 1,
 * c_p - c_a = sum((l_k - b_k)(c_k - m)) for the mid-range m of the c_k, so
 * |c_p - c_a| <= D / 2 sum|l_k - b_k|, D = max c_k - min c_k. With rbar =
 * sum(b_j r_j), sum|l_k - b_k| = sum(b_k |r_k - rbar|) / rbar: the mean
 * absolute deviation of the r_k (weights b_k) is at most half their range
 * 1 / wmin - 1 / wmax, and rbar >= 1 / wmax, so the sum is at most
 * (wmax - wmin) / (2 wmin) and
 *
 *     |c_p - c_a| <= D (wmax - wmin) / (4 wmin).
 *
 * (Tight to first order: two vertices with colours 0 and D, w 1 and 1 + e,
 * differ by D e / 4 + O(e^2) at their midpoint.)
 *
 * The condition, for N = FXL_RASTER_AFFINE (1..4: the bound in quarters
 * of an 8-bit step): D (wmax - wmin) <= 4 (64 N - 8) wmin (224 wmin for
 * N = 1), with D the largest range of a channel over the three vertices
 * (Q16.16 units, below 2^16) and w the clip w (Q16.16, >= FXL_W_MIN): the
 * product is below 2^47, exact in 64 bits. Then |c_p - c_a| <= 64 N - 8
 * units (2^-16). The plane as stepped differs from c_a by less than 7 units
 * (below), so the colour a pixel gets is within 64 N - 1 units of the
 * perspective-correct one: below N/4 of an 8-bit step (65536 / 255 / 4 =
 * 64.25 units). (The perspective-correct spans themselves interpolate
 * linearly between points FXL_RASTER_SEG apart and take Q15 weights; the
 * two paths differ by that error besides.)
 *
 * The plane as computed, in units of 2^-F (F = FXLI_PLANE_F = 10) of a
 * Q16.16 unit:
 *   - a span's start (fxli_plane_start): the screen weights there, q =
 *     e 2^30 / A floor or one less (fxli_weight_g32), cut to Q15 (m = q >>
 *     15, at most 1 + 2^-14 below m's exact value), times the vertex
 *     differences |d| < 2^16: below 2.0001 units of error each, 4.01 for
 *     both, plus the floor of / 2^5 (2^-10);
 *   - the step a pixel pgx = round((db1 d1 + db2 d2) / 2^20): the weight
 *     steps db (Q2.30, |db| < 2^32: fxli_depth_safe) are truncated by less
 *     than 1 (2^-30) each, so the product's error is below 2^17 (2^-30 Q16
 *     units), 2^-3 after the shift, plus 1 of the shift's (floor, without
 *     FXL_ROUND): below 1.125 units of 2^-10. A span is at most 2048 pixels
 *     (a g32 triangle's box is below 2^15 sixteenths a side), so 2047
 *     steps drift by less than 2.25 units;
 *   - 4.01 + 0.001 + 2.25 < 7 Q16.16 units in all.
 * Ranges: the plane at a pixel centre inside the triangle (the spans'
 * pixels) is a convex combination of the vertex colours, in [0, 65535], so
 * the stepped value c is in (-7, 65542) units: c 2^10 times 31 or 63 plus
 * a dither threshold (2048 .. 63488, or 32768) times 2^10 stays in [0,
 * 2^32) (63 x 65542 + 63488 < 2^22), and its top bits are floor((31 c +
 * th) / 2^16) in 0..31 (0..63): the pixel of c clamped to [0, 1]
 * (fxl_format_rgb565.c steps the channels so, modulo 2^32: the sums wrap
 * back where a step is negative; fxl_format_rgb888.c keeps them biased by
 * 2^27 and takes 255 floor(c 2^8) + 2^23 below 2^32 the same way). |pgx| <= (2^32 2^16 2) / 2^20 = 2^29.
 * Integer only: the divides that remain are the set-up's weight steps
 * (fxl_raster_setup.c), none a span.
 */
#include "fxl_format.h"

#if FXL_RASTER_AFFINE
/* 4 (64 N - 8), N = FXL_RASTER_AFFINE (1..4) */
#define PLANE_K (256 * FXL_RASTER_AFFINE - 32)

/* max c_k - min c_k of channel k over the three vertices */
static uint32_t channel_range(const fxl_tri *t, int k)
{
    int32_t a = 0, b = t->gd1[k], c = t->gd2[k];
    int32_t mn = a < b ? a : b, mx = a > b ? a : b;

    mn = mn < c ? mn : c;
    mx = mx > c ? mx : c;
    return (uint32_t)(mx - mn); /* colours in 0..65535 (g16) */
}

void fxli_plane_setup(fxl_tri *t)
{
    fxl_fixed w0 = t->v[0]->w, w1 = t->v[1]->w, w2 = t->v[2]->w;
    fxl_fixed wmin = w0 < w1 ? w0 : w1, wmax = w0 > w1 ? w0 : w1;
    uint32_t d = channel_range(t, 0), dk;
    int k;

    t->plane = 0;
    wmin = wmin < w2 ? wmin : w2;
    wmax = wmax > w2 ? wmax : w2;
    if (wmin <= 0 || !fxli_depth_safe(t))
        return;
    for (k = 1; k < 3; k++) {
        dk = channel_range(t, k);
        d = dk > d ? dk : d;
    }
    /* D (wmax - wmin) <= 4 (64 N - 8) wmin: |c_p - c_a| <= 64 N - 8 */
    if (fxli_umul_wide(d, (uint32_t)(wmax - wmin)) >
        (uint64_t)PLANE_K * (uint32_t)wmin)
        return;
    for (k = 0; k < 3; k++) {
        /* |db| < 2^32, |d| < 2^16: each product below 2^48 (on armv6-m
         * a 64-bit multiply call: measured cheaper than composing it from
         * 16-bit products with its signs, 6 a triangle) */
        int64_t s = t->db[0] * t->gd1[k] + t->db[1] * t->gd2[k];
        t->pgx[k] = (int32_t)fxli_rshift_round64(s, 30 - FXLI_PLANE_F);
        /* gc0 2^10 - 2^26, modulo 2^32 (gc0 < 2^16) */
        t->pb[k] = ((uint32_t)t->gc0[k] << FXLI_PLANE_F) - 0x4000000u;
    }
    t->plane = 1;
}
#else
void fxli_plane_setup(fxl_tri *t)
{
    t->plane = 0;
}
#endif
