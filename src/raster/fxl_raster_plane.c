/*
 * fxl_raster_plane.c - the affine colour plane of a Gouraud triangle
 * (FXL_RASTER_AFFINE): when it may replace the perspective-correct colours,
 * and its values: the plane's colours and depth as integer linear
 * functions of the pixel.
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
 * The plane as computed (fxli_plane_setup, once a triangle), in units of
 * 2^-F (F = FXLI_PLANE_F = 10) of a Q16.16 unit: P(x, y) = p0 + x gx + y
 * gy modulo 2^32 at the centre of pixel (x, y), so that a span's start is
 * two multiply-adds a channel and each pixel after it one add:
 *   - the steps a pixel gx = round((db1 d1 + db2 d2) / 2^20) and a line gy
 *     the same of the weights' steps a line (dby = 16 dx 2^30 / A
 *     truncated, exact: the area's reciprocal and its remainder, no
 *     divide; both steps below 2^31, else no plane: a sliver whose weight
 *     changes by 2 a pixel or a line): the weight steps are truncated
 *     by less than 1 (2^-30) each, times the vertex differences |d| <
 *     2^16, so below 2^17 (2^-30 Q16 units), 2^-3 after the shift, plus
 *     the shift's 1/2 (1 with FXL_ROUND 0, a floor): below 1.125 units;
 *   - p0 = c0 2^10 - round((ox gx + oy gy) / 16), (ox, oy) vertex 0's
 *     place from pixel (0, 0)'s centre (1/16 pixel), so that P(x, y) =
 *     c0 2^10 + ((X - x0) gx + (Y - y0) gy) / 16 (X, Y the pixel centre,
 *     x0, y0 vertex 0) within 1/2 unit: the steps' errors count only by
 *     the distance from vertex 0, below 2^15 sixteenths (2048 pixels) each
 *     way for a pixel inside (the g32 box), so below 2 x 2048 x 1.125 +
 *     1/2 units = 4.51 Q16.16 units in all, inside the 7 units below;
 *   - gx, gy are below (2^31 2^16 2) / 2^20 = 2^28;
 *   - the sums of two products, below 2^48, are 64-bit (one SMULL and
 *     SMLAL each with FXL_MUL64), or without FXL_MUL64 (armv6-m: a
 *     64-bit product is a composition or a call) in 32-bit words when
 *     every step is below 2^29 (the sums below 2^46: fxli_dot2_15,
 *     fxl_raster_div.h), which all but slivers are, in fewer of them
 *     (fxli_dot2_15s) when besides every vertex difference of a colour
 *     and of the depth is in [-2^15, 2^15) (all but triangles across
 *     half a range; the colour steps then below 2^25 + 1); the bases the
 *     same (fxli_lin16, fewer products by fxli_lin16s where the steps
 *     are in [-2^26, 2^26)); the same values every way.
 * The depth the same in Q16 (fxl_format_rgb565.c's and rgb888.c's spans):
 * zx = round((db1 dz1 + db2 dz2) / 2^14) (the Q30 step dzq of the other
 * spans, fxl_raster_setup.c, which a plane triangle does not set; its
 * weight steps truncated, below |dz1| + |dz2| < 2^17 of 2^30 off: 8.5 Q16
 * units, 9 with the floor), zy likewise from dby, z0 as p0: below 2 x 2048
 * x 9 / 2^16 + 2^-17 < 0.57 of a depth unit from the exact depth at a
 * pixel inside, which fxli_depth_safe's triangles (every plane triangle)
 * have in [1, 65534]: the Q16 value stays in (0, 65535 2^16), no clamp,
 * no wrap. The exact spans' depth (fxl_format_rgb565.c's span_fast) is
 * within 0.26 of it (its start within 2^-12, 2047 steps of 2^-13), so
 * the two differ by at most one unit. zx and zy must be below 2^31 (else
 * no plane: steps of 32768 depth units a pixel).
 * Ranges: the plane at a pixel centre inside the triangle (the spans'
 * pixels) is a convex combination of the vertex colours, in [0, 65535], so
 * the computed value c is in (-7, 65542) units: c 2^10 times 31 or 63 plus
 * a dither threshold (2048 .. 63488, or 32768) times 2^10 stays in [0,
 * 2^32) (63 x 65542 + 63488 < 2^22), and its top bits are floor((31 c +
 * th) / 2^16) in 0..31 (0..63): the pixel of c clamped to [0, 1]
 * (fxl_format_rgb565.c takes the channels so, modulo 2^32: the sums wrap
 * back where a step is negative; fxl_format_rgb888.c keeps them biased by
 * 2^27 and takes 255 floor(c 2^8) + 2^23 below 2^32 the same way).
 * Integer only, and no divide: a plane triangle is g32, whose area's
 * reciprocal (fxli_inva_g32, fxl_raster_setup.c) is a seed and Newton
 * steps, and every quotient of the set-up (the weights' steps, a pixel
 * and a line) comes from that reciprocal and its remainder. (The walk's
 * edges, fxli_pedge_init in fxl_raster_tri.h, divide at their first
 * line; no pixel divides.)
 */
#include "fxl_format.h"

#if FXL_RASTER_AFFINE
/* 4 (64 N - 8), N = FXL_RASTER_AFFINE (1..4) */
#define PLANE_K (256 * FXL_RASTER_AFFINE - 32)

/* Where a 64-bit product is a call or a composition (FXL_MUL64 0,
 * armv6-m): the plane's eight sums of two products in 32-bit words when
 * every weight step is below 2^29 (dot2_15 below), its bases (plane_base)
 * and mostly its condition too; the same values as the 64-bit forms.
 * tests/unit/test_setup.c and test_plane.c set it on the host (copies of
 * this file against the library's 64-bit forms). */
#ifndef FXLI_PLANE_MUL32
#define FXLI_PLANE_MUL32 (!FXL_MUL64)
#endif

/* FXLI_PLANE_MUL32's shorter products (fxli_dot2_15s, fxli_lin16s) where
 * the vertex differences and steps allow: each is a second copy of the
 * step or base code, about 2 KB of flash on armv6-m, so not at -Os (the
 * same values either way) */
#if FXLI_PLANE_MUL32 && !defined(__OPTIMIZE_SIZE__)
#define FXLI_PLANE_SHORT 1
#else
#define FXLI_PLANE_SHORT 0
#endif

/* max c_k - min c_k of channel k over the three vertices */
static uint32_t channel_range(const fxl_tri *t, int k)
{
    int32_t a = 0, b = t->gd1[k], c = t->gd2[k];
    int32_t mn = a < b ? a : b, mx = a > b ? a : b;

    mn = mn < c ? mn : c;
    mx = mx > c ? mx : c;
    return (uint32_t)(mx - mn); /* colours in 0..65535 (g16) */
}

/* The weight's step a line of edge e, 16 dx 2^30 / A truncated, as
 * fxl_raster_setup.c's weight_step takes the step a pixel (16 |dx| < 2^19:
 * the area's reciprocal inva gives the quotient q at most 3 below, the
 * remainder corrects it, no divide; the remainder 16 |dx| 2^30 - q A is
 * below 4 A < 2^32, so its low word is all of it); 0 with *ok cleared when
 * it is 2^31 or more (16 |dx| >= 2 A: a weight changing by 2 a line). */
static FXLI_ALWAYS_INLINE int32_t line_step(const fxl_tri *t, uint32_t A,
                                            const fxl_edge *e, int *ok)
{
    int32_t n = 16 * (int32_t)e->dx;
    uint32_t m = (uint32_t)(n < 0 ? -n : n), q, r;

    if ((m >> 1) >= A) {
        *ok = 0;
        return 0;
    }
    /* m < 2 A and A 2^es < 2^30: m 2^es < 2^31, and the product's floor
     * by 2^31 is (m inva) >> (31 - es) without a variable 64-bit shift */
    q = (uint32_t)(fxli_umul_wide(m << t->es, t->inva) >> 31);
    r = ((m & 3u) << 30) - q * A;
    while (r >= A) {
        r -= A;
        q++;
    }
    return n < 0 ? -(int32_t)q : (int32_t)q; /* q < 2^31 */
}

/* Where a shorter product is taken, its operands' range (a no-op;
 * tests/unit/test_plane.c counts the cases outside it: the host's
 * compiler may widen an overflowing int32 sum, hiding the wrong value
 * the Cortex-M0+ would compute). */
#ifndef FXLI_PLANE_RANGE
#define FXLI_PLANE_RANGE(in_range) ((void)0)
#endif

/* v0 - round((ox g + oy h) / 16) modulo 2^32 (half up). In 64 bits (one
 * SMULL and one SMLAL), or with FXLI_PLANE_MUL32 in 32-bit words
 * (fxli_lin16, fxl_raster_div.h; fxli_lin16s with fewer products when
 * s26: g and h in [-2^26, 2^26)). */
static FXLI_ALWAYS_INLINE uint32_t plane_base(uint32_t v0, int32_t ox,
                                              int32_t oy, int32_t g,
                                              int32_t h, const int s26)
{
#if !FXLI_PLANE_MUL32
    /* |ox|, |oy| < 2^20, |g|, |h| < 2^31: the sum below 2^52; its floor
     * by 16 modulo 2^32 */
    int64_t s = (int64_t)ox * g + (int64_t)oy * h + 8;

    (void)s26;
    return v0 - (uint32_t)(s >> 4);
#else
    if (s26)
        FXLI_PLANE_RANGE(fxli_short26(g, h, g, h));
    return v0 - (s26 ? fxli_lin16s(ox, oy, g, h) : fxli_lin16(ox, oy, g, h));
#endif
}

/* The plane's bases (t->pz0, t->pb) from its steps: vertex 0's depth and
 * colours, its place from pixel (0, 0)'s centre; with FXLI_PLANE_MUL32 the
 * shorter products for the depth when sz (zx, zy in [-2^26, 2^26)), for
 * the colours when sc (each gx, gy in it). */
static FXLI_ALWAYS_INLINE void plane_bases_with(fxl_tri *t, const int sz,
                                                const int sc)
{
    const fxl_svert *v0 = t->v[0];
    int32_t ox = v0->x - 8, oy = v0->y - 8;
    int k;

    /* z0 < 2^16: z0 2^16 fits 32 bits; gc0 < 2^16: gc0 2^10 fits */
    t->pz0 = plane_base((uint32_t)v0->z << 16, ox, oy, t->pzx, t->pzy, sz);
    for (k = 0; k < 3; k++)
        t->pb[k] = plane_base((uint32_t)t->gc0[k] << FXLI_PLANE_F, ox, oy,
                              t->pgx[k], t->pgy[k], sc);
}

/* plane_bases_with from the steps the caller has in registers (zx, zy,
 * gx, gy: before or after storing them), testing which are in [-2^26,
 * 2^26) (fxli_short26, fxl_raster_div.h); the colours' are known to be
 * when cs (fxli_dot2_15s's triangles: below 2^25 + 1, plane_steps) */
static FXLI_ALWAYS_INLINE void plane_bases(fxl_tri *t, int32_t zx,
                                           int32_t zy, const int32_t *gx,
                                           const int32_t *gy, const int cs)
{
#if FXLI_PLANE_SHORT
    int sz = fxli_short26(zx, zy, zx, zy);

    if (cs || (fxli_short26(gx[0], gy[0], gx[1], gy[1]) &&
               fxli_short26(gx[2], gy[2], gx[2], gy[2]))) {
        if (sz)
            plane_bases_with(t, 1, 1);
        else
            plane_bases_with(t, 0, 1);
        return;
    }
    if (sz) {
        plane_bases_with(t, 1, 0);
        return;
    }
#else
    (void)zx;
    (void)zy;
    (void)gx;
    (void)gy;
    (void)cs;
#endif
    plane_bases_with(t, 0, 0);
}

/* a b exactly for |a| < 2^31, |b| < 2^16: one SMULL with FXL_MUL64, else
 * (armv6-m: no 64-bit product) from two 32-bit products, a's high half
 * times b (|a >> 16| <= 2^15: below 2^31) and its low half (below 2^16)
 * times |b| (below 2^32, unsigned), cheaper than the 32 x 32 composition */
static FXLI_ALWAYS_INLINE int64_t mul_32x16(int32_t a, int32_t b)
{
#if FXL_MUL64
    return (int64_t)a * b;
#else
    uint32_t ub = b < 0 ? 0u - (uint32_t)b : (uint32_t)b;
    uint32_t lo = ((uint32_t)a & 0xffffu) * ub;
    int64_t hi = (int64_t)((a >> 16) * b) * 65536;

    return b < 0 ? hi - (int64_t)lo : hi + (int64_t)lo;
#endif
}

/* round((a1 b1 + a2 b2) / 2^s), |a| < 2^31, |b| < 2^16 (products below
 * 2^47) */
static inline int64_t dot2(int32_t a1, int32_t b1, int32_t a2, int32_t b2,
                           int s)
{
    return fxli_rshift_round64(mul_32x16(a1, b1) + mul_32x16(a2, b2), s);
}

#if FXLI_PLANE_MUL32
/* floor((a1 b1 + a2 b2) / 2^15) and the sum modulo 2^15 (*lo) for |a| <
 * 2^29, |b| < 2^16 (fxl_raster_div.h): fxli_dot2_15s when sh (each b in
 * [-2^15, 2^15)), else fxli_dot2_15 */
static FXLI_ALWAYS_INLINE int32_t dot2_15(int32_t a1, int32_t b1,
                                          int32_t a2, int32_t b2,
                                          uint32_t *lo, const int sh)
{
    if (sh)
        FXLI_PLANE_RANGE(fxli_short15(b1, b2, b1, b2));
    return sh ? fxli_dot2_15s(a1, b1, a2, b2, lo)
              : fxli_dot2_15(a1, b1, a2, b2, lo);
}

/* round(x / 2^20) for x = a1 b1 + a2 b2 (a colour's step) from dot2_15:
 * floor((x + 2^19) / 2^20) = floor((floor(x / 2^15) + 2^4) / 2^5) */
static FXLI_ALWAYS_INLINE int32_t colour_step15(int32_t a1, int32_t b1,
                                                int32_t a2, int32_t b2,
                                                const int sh)
{
    uint32_t lo;
    int32_t f = dot2_15(a1, b1, a2, b2, &lo, sh);

    return (f + (FXL_ROUND ? 16 : 0)) >> (30 - FXLI_PLANE_F - 15);
}

/* round(x / 2^14) (a depth step): floor((x + 2^13) / 2^14) = 2 floor(x /
 * 2^15) + floor((lo + 2^13) / 2^14) (0..2), in 64 bits: it may reach
 * 2^31 (the caller's test) */
static FXLI_ALWAYS_INLINE int64_t depth_step15(int32_t a1, int32_t b1,
                                               int32_t a2, int32_t b2,
                                               const int sh)
{
    uint32_t lo;
    int32_t f = dot2_15(a1, b1, a2, b2, &lo, sh);

    return (int64_t)f * 2 + (int32_t)((lo + (FXL_ROUND ? 8192u : 0u)) >> 14);
}

/* |a| < 2^29 for each of the four steps */
static FXLI_ALWAYS_INLINE int steps_below_2p29(int32_t a, int32_t b,
                                               int32_t c, int32_t d)
{
    return (((uint32_t)a + (1u << 29)) | ((uint32_t)b + (1u << 29)) |
            ((uint32_t)c + (1u << 29)) | ((uint32_t)d + (1u << 29))) <
           (1u << 30);
}
#endif

/* The depth's and the colours' steps (t->pzx, t->pzy, t->pgx, t->pgy)
 * from the weights' steps a pixel (bx0, bx1) and a line (by0, by1), below
 * 2^31, and the depth differences dz1, dz2 (below 2^16); mode 0: the
 * 64-bit sums (dot2), 1: the 32-bit words (dot2_15: every step below
 * 2^29), 2: the shorter 32-bit words (besides, every vertex difference
 * in [-2^15, 2^15)); the same values each way. Then the bases
 * (plane_bases). Returns 0 (nothing set) when a depth step is 2^31 or
 * more. */
static FXLI_ALWAYS_INLINE int plane_steps(fxl_tri *t, int32_t bx0,
                                          int32_t bx1, int32_t by0,
                                          int32_t by1, int32_t dz1,
                                          int32_t dz2, const int mode)
{
    int64_t zx, zy;
    int32_t gx[3], gy[3];
    int k;

    (void)mode; /* always 0 without FXLI_PLANE_MUL32 */
    /* the depth's steps, Q16: round((db1 dz1 + db2 dz2) / 2^14), zx the
     * same value as round(dzq / 2^14) of fxl_raster_setup.c's Q30 step
     * (dzq = db1 dz1 + db2 dz2 exactly; the plane needs no dzq of its
     * own); |db| < 2^31, |dz| < 2^16: below 2^33, the test below */
#if FXLI_PLANE_MUL32
    if (mode != 0) {
        zx = depth_step15(bx0, dz1, bx1, dz2, mode == 2);
        zy = depth_step15(by0, dz1, by1, dz2, mode == 2);
    } else
#endif
    {
        zx = dot2(bx0, dz1, bx1, dz2, 14);
        zy = dot2(by0, dz1, by1, dz2, 14);
    }
    if (zx >= ((int64_t)1 << 31) || zx < -((int64_t)1 << 31) ||
        zy >= ((int64_t)1 << 31) || zy < -((int64_t)1 << 31))
        return 0;
#if FXLI_PLANE_MUL32
    for (k = 0; k < 3; k++) {
        /* |db|, |dby| < 2^31, |d| < 2^16: |gx|, |gy| < 2^28 */
        if (mode != 0) {
            gx[k] = colour_step15(bx0, t->gd1[k], bx1, t->gd2[k], mode == 2);
            gy[k] = colour_step15(by0, t->gd1[k], by1, t->gd2[k], mode == 2);
        } else {
            gx[k] = (int32_t)dot2(bx0, t->gd1[k], bx1, t->gd2[k],
                                  30 - FXLI_PLANE_F);
            gy[k] = (int32_t)dot2(by0, t->gd1[k], by1, t->gd2[k],
                                  30 - FXLI_PLANE_F);
        }
        t->pgx[k] = gx[k];
        t->pgy[k] = gy[k];
    }
    t->pzx = (int32_t)zx;
    t->pzy = (int32_t)zy;
    plane_bases(t, (int32_t)zx, (int32_t)zy, gx, gy, mode == 2);
#else
    /* each channel's base after its steps (in registers: the Cortex-M4
     * frame measured 24 k instructions fewer than after all of them) */
    {
        const fxl_svert *v0 = t->v[0];
        int32_t ox = v0->x - 8, oy = v0->y - 8;

        (void)gx;
        (void)gy;
        t->pzx = (int32_t)zx;
        t->pzy = (int32_t)zy;
        t->pz0 = plane_base((uint32_t)v0->z << 16, ox, oy, t->pzx, t->pzy,
                            0);
        for (k = 0; k < 3; k++) {
            /* |db|, |dby| < 2^31, |d| < 2^16: |gx|, |gy| < 2^28 */
            t->pgx[k] = (int32_t)dot2(bx0, t->gd1[k], bx1, t->gd2[k],
                                      30 - FXLI_PLANE_F);
            t->pgy[k] = (int32_t)dot2(by0, t->gd1[k], by1, t->gd2[k],
                                      30 - FXLI_PLANE_F);
            t->pb[k] = plane_base((uint32_t)t->gc0[k] << FXLI_PLANE_F, ox,
                                  oy, t->pgx[k], t->pgy[k], 0);
        }
    }
#endif
    return 1;
}

int fxli_plane_setup(fxl_tri *t, uint32_t A, int32_t dbx0, int32_t dbx1)
{
    const fxl_svert *v0 = t->v[0];
    fxl_fixed w0 = v0->w, w1 = t->v[1]->w, w2 = t->v[2]->w;
    fxl_fixed wmin = w0 < w1 ? w0 : w1, wmax = w0 > w1 ? w0 : w1;
    uint32_t d = channel_range(t, 0), dk;
    int32_t dz1 = t->v[1]->z - v0->z, dz2 = t->v[2]->z - v0->z;
    int32_t dby0, dby1;
    int32_t zmin = v0->z, zmax = v0->z;
    int k, ok = 1;

    t->plane = 0;
    wmin = wmin < w2 ? wmin : w2;
    wmax = wmax > w2 ? wmax : w2;
    for (k = 1; k < 3; k++) {
        zmin = t->v[k]->z < zmin ? t->v[k]->z : zmin;
        zmax = t->v[k]->z > zmax ? t->v[k]->z : zmax;
    }
    /* fxli_depth_safe (fxl_format.c): depths in [1, 65534] (so |dz| <
     * 2^16), the weight steps a pixel below 2^32 (taken below: below
     * 2^31) */
    if (wmin <= 0 || zmin < 1 || zmax > 65534)
        return 0;
    for (k = 1; k < 3; k++) {
        dk = channel_range(t, k);
        d = dk > d ? dk : d;
    }
    /* D (wmax - wmin) <= 4 (64 N - 8) wmin: |c_p - c_a| <= 64 N - 8.
     * FXLI_PLANE_MUL32: in 32 bits when wmax - wmin < 2^15 and wmin <
     * 2^22 (nearly always: the w of a triangle's vertices differ by far
     * less than 2^15 / 2^16 = 1/2): D < 2^16, so the product is below
     * 2^31, and PLANE_K wmin (PLANE_K < 2^10) below 2^32 */
#if FXLI_PLANE_MUL32
    if ((uint32_t)(wmax - wmin) < (1u << 15) && (uint32_t)wmin < (1u << 22)) {
        if (d * (uint32_t)(wmax - wmin) > (uint32_t)PLANE_K * (uint32_t)wmin)
            return 0;
    } else
#endif
    if (fxli_umul_wide(d, (uint32_t)(wmax - wmin)) >
        (uint64_t)PLANE_K * (uint32_t)wmin)
        return 0;
    /* the weights' steps a pixel below 2^31 (the caller's test), and a
     * line (else no plane: a weight changing by 2 a pixel or a line, a
     * sliver) */
    /* opaque: GCC knew them int64 values cut to int32 once (three
     * multiplies a product instead of one SMULL); kept so */
    FXL_OPAQUE(dbx0);
    FXL_OPAQUE(dbx1);
    dby0 = line_step(t, A, &t->e[1], &ok);
    dby1 = line_step(t, A, &t->e[2], &ok);
    if (!ok)
        return 0;
    /* every step below 2^29 (all but slivers: a weight changing by 1/2 a
     * pixel or a line): the 32-bit sums where they pay, the shorter ones
     * where besides each vertex difference is in [-2^15, 2^15) (all but
     * triangles across half the range of a colour or of the depth) */
#if FXLI_PLANE_MUL32
    if (steps_below_2p29(dbx0, dbx1, dby0, dby1)) {
        if (FXLI_PLANE_SHORT &&
            fxli_short15(dz1, dz2, t->gd1[0], t->gd2[0]) &&
            fxli_short15(t->gd1[1], t->gd2[1], t->gd1[2], t->gd2[2]))
            ok = plane_steps(t, dbx0, dbx1, dby0, dby1, dz1, dz2, 2);
        else
            ok = plane_steps(t, dbx0, dbx1, dby0, dby1, dz1, dz2, 1);
    } else
#endif
        ok = plane_steps(t, dbx0, dbx1, dby0, dby1, dz1, dz2, 0);
    t->plane = ok;
    return ok;
}

void fxli_plane_restore(fxl_tri *t, const uint16_t *h)
{
    int32_t gx[3], gy[3], zx, zy;
    int k;

    for (k = 0; k < 3; k++) {
        gx[k] = fxli_pack16(h[2 * k], h[2 * k + 1]);
        gy[k] = fxli_pack16(h[6 + 2 * k], h[7 + 2 * k]);
        t->pgx[k] = gx[k];
        t->pgy[k] = gy[k];
    }
    zx = fxli_pack16(h[12], h[13]);
    zy = fxli_pack16(h[14], h[15]);
    t->pzx = zx;
    t->pzy = zy;
    plane_bases(t, zx, zy, gx, gy, 0);
    t->plane = 1;
}
#else
int fxli_plane_setup(fxl_tri *t, uint32_t A, int32_t dbx0, int32_t dbx1)
{
    (void)A;
    (void)dbx0;
    (void)dbx1;
    t->plane = 0;
    return 0;
}

void fxli_plane_restore(fxl_tri *t, const uint16_t *h)
{
    (void)h;
    t->plane = 0; /* never called: no plane triangle to carry */
}
#endif
