/*
 * fxl_raster_div.h - the renderer's divisions by reciprocals, each kind
 * once, with its range and why it is exact. Every one gives exactly C's
 * quotient (and remainder where it returns one); they differ from `/`
 * and from each other only in range and cost:
 *
 *   quotient           reciprocal, made by        steps     users
 *   v / n, n 2..64,    ceil(2^16 / n), table      1 down    fxli_seg_div: a
 *   |v| < 2^16 + 2^9                                        format row's
 *                                                           colour steps
 *   v / n, n 2..64,    ceil(2^(31+e) / n), table  none      fxli_div_small:
 *   |v| < 2^31                                              the span's steps
 *   n / d, n < 2^32,   fxli_recip31: a seed and   up to 6   fxli_div32_16:
 *   d in [2^15, 2^16)  a Newton step, no divide   up        fxli_vary_g,
 *                                                           fxli_divlu_body
 *   a / d, a < 2^32,   fxli_recip32: one 32-bit   1 up      fxli_div32_recip:
 *   d in [2^16, 2^31)  divide a divisor (no                 fxli_project
 *                      divide: recip31, up to 3)
 *   u / v, 64 / 32     -                          -         fxli_divlu_body:
 *                                                           long division
 *   u / d, 64 / 32,    fxli_recip64: one          2         fxli_div_preinv:
 *   d normalised       fxli_divlu a divisor                 fxli_quot2_q30
 *
 * Why the pairs are kept apart: fxli_seg_div's one 32-bit multiply is
 * the cheapest where its range suffices (a format row's colour steps, on
 * every core), fxli_div_small's 64-bit product (four multiplies on
 * Cortex-M0+) covers the generic span's 32-bit differences. fxli_recip31
 * costs no divide at all (the point of it on cores without one, where it
 * is taken a pixel) but holds only 16-bit divisors and leaves up to 6
 * correction steps; fxli_recip32 costs one divide (a call on Cortex-M0+),
 * worth it where one divisor serves several quotients (fxli_project: four
 * a vertex), and takes divisors up to 2^31 with one step.
 *
 * The switches per core: FXLI_VARY_RECIP (no divide instruction),
 * FXLI_DIVLU_RECIP (fxli_divlu's digits by fxli_div32_16), FXLI_MUL_SPLIT
 * (no 32 x 32 -> 64-bit multiply). tests/unit/test_div.c checks every
 * function here against C's 64-bit `/` and `%`, with the reciprocal
 * digits and the split products set on the host; fxli_seg_div is checked
 * by tests/unit/test_raster.c, fxli_div32_recip through fxli_project by
 * tests/unit/test_xform.c too. The tables (fxli_seg_recip, fxli_seg_magic,
 * fxli_seg_shift, fxli_recip_seed) and fxli_divlu are in
 * fxl_raster_span.c.
 */
#ifndef FXL_RASTER_DIV_H
#define FXL_RASTER_DIV_H

#include "fxl_raster_internal.h"

/* Where the core has no divide instruction (Cortex-M0+: a divide is a
 * call of about 85 instructions), the renderer's frequent quotients come
 * from the reciprocals below: fxli_vary_g's two a pixel, fxli_divlu's
 * digits (FXLI_DIVLU_RECIP), the span's segment steps (fxli_div_small),
 * the plane walk's small quotients (FXLI_DIV_SMALLQ, fxl_raster_tri.h);
 * the same values either way. */
#if defined(__arm__) && !defined(__ARM_FEATURE_IDIV)
#define FXLI_VARY_RECIP 1
#else
#define FXLI_VARY_RECIP 0
#endif

/* fxli_divlu's two 32-bit divides by a reciprocal where the core has no
 * divide instruction (FXLI_VARY_RECIP: Cortex-M0+, where each was a call
 * of about 100 instructions); tests/unit/test_div.c sets it on the host. */
#ifndef FXLI_DIVLU_RECIP
#define FXLI_DIVLU_RECIP FXLI_VARY_RECIP
#endif

/* 16-bit pieces instead of a 32 x 32 -> 64-bit product (fxli_weigh_q30,
 * fxli_div32_recip) where the core has no such multiply (FXL_MUL64 0:
 * Cortex-M0+, where the 64-bit product is a call or fxli_smul_wide's four
 * products with their signs fixed up); tests/unit/test_div.c sets it on
 * the host. */
#ifndef FXLI_MUL_SPLIT
#define FXLI_MUL_SPLIT (!FXL_MUL64)
#endif

/* ---- v / n for small n (2..64): a segment's steps ---------------------- */

/* ceil(2^16 / n) for n = 0..64 (entries 0 and 1 unused), the reciprocals
 * of fxli_seg_div. */
extern const uint16_t fxli_seg_recip[65];

/* v / n truncated toward zero (C's division) for |v| < 2^16 + 2^9 and n
 * in 2..64, without a divide (a segment's colour step in a format's rows,
 * fxl_format_rgb565.c, fxl_format_rgb888.c: FXL_RASTER_SEG <= 64,
 * differences of colours within a few units of 0..2^16). q = (|v|
 * ceil(2^16 / n)) >> 16 (|v| 2^15 < 2^32: no overflow) is floor(|v| / n)
 * or one more: the excess |v| (n ceil(2^16 / n) - 2^16) / (n 2^16) is
 * below 1 for |v| < 66,846 (its least bound, at n = 51); the remainder's
 * test takes the one off. One 32-bit multiply. */
static inline int32_t fxli_seg_div(int32_t v, int n)
{
    uint32_t a = (uint32_t)(v < 0 ? -v : v);
    uint32_t q = (a * fxli_seg_recip[n]) >> 16;

    q -= q * (uint32_t)n > a;
    return v < 0 ? -(int32_t)q : (int32_t)q;
}

/* For n = 0..64 (entries 0 and 1 unused): m_n = ceil(2^(31 + e) / n)
 * with e = ceil(log2 n), so that floor(u / n) = (u m_n) >> (31 + e) for
 * every u < 2^31 (Granlund and Montgomery, "Division by invariant
 * integers using multiplication", PLDI 1994, theorem 4.2: m_n n -
 * 2^(31 + e) < n <= 2^e); m_n < 2^32 (2^31 for a power of two), so u m_n
 * < 2^63. fxli_seg_shift[n] = e - 1 (the shift beyond the high word; -1
 * for n = 1, unused). */
extern const uint32_t fxli_seg_magic[65];
extern const int8_t fxli_seg_shift[65];

/* v / n truncated toward zero (C's division) for |v| < 2^31 and n in
 * 2..64 (the generic span's segment steps where the core has no divide:
 * fxl_raster_span.c's seg_step): one 32 x 32 -> 64-bit product instead of
 * a divide (12 cycles on Cortex-M4, a call of about 60 instructions on
 * M0+), no correction. fxli_seg_div's range is too narrow for the span's
 * 32-bit differences; this one's product too dear for a format's rows. */
static FXLI_ALWAYS_INLINE int32_t fxli_div_small(int32_t v, int n)
{
    uint32_t u = v < 0 ? 0u - (uint32_t)v : (uint32_t)v;
    uint32_t q = (uint32_t)(fxli_umul_wide(u, fxli_seg_magic[n]) >> 32) >>
                 fxli_seg_shift[n];

    return v < 0 ? -(int32_t)q : (int32_t)q;
}

/* ---- n / d for a 16-bit d: no divide at all ---------------------------- */

/* round(2^31 / m) for m = 2^8 i + 2^15 + 2^7, i = 0..127: the seeds of
 * fxli_recip31. */
extern const uint16_t fxli_recip_seed[128];

/* About 2^31 / d for d in [2^15, 2^16), no divide: the seed of d's top 8
 * bits (relative error below 2^-8, so |e| = |2^31 - d r0| < 2^23 and the
 * product below stays under 2^30) and one Newton step, r0 (1 + e / 2^31).
 * floor(2^31 / d) or one less (tests/unit/test_div.c checks every d): at
 * most 2 below 2^31 / d and never above it. Its users: fxli_div32_16 and
 * the set-up's reciprocal of a triangle's area (fxl_raster_setup.c's
 * inva_g32, the seed of its own Newton steps). */
static inline uint32_t fxli_recip31(uint32_t d)
{
    int32_t r0 = fxli_recip_seed[(d >> 8) - 128];
    uint32_t p = d * (uint32_t)r0; /* < 2^31 + 2^23 */
    int32_t e = p <= 0x80000000u ? (int32_t)(0x80000000u - p)
                                 : -(int32_t)(p - 0x80000000u);

    return (uint32_t)(r0 + ((r0 * (e >> 9)) >> 22));
}

/* floor(n / d) and its remainder, for any n < 2^32 and d in [2^15, 2^16),
 * given r = fxli_recip31(d). The estimate q = ((n >> 16) r) >> 15 ((n >>
 * 16) r < 2^16 2^16: no overflow) is never above n / d, since (n >> 16) r
 * <= n 2^15 / d, and less than 7 below (the cut of n costs below r / 2^15
 * <= 2, the reciprocal's 2 units below n 2 / 2^31 < 4, the floors below
 * 1): q d <= n, and the steps up give the exact quotient (at most 6 seen
 * over every d). The users: fxli_vary_g's two quotients a pixel and
 * fxli_divlu_body's two digits, where the core has no divide. */
static FXLI_ALWAYS_INLINE uint32_t fxli_div32_16(uint32_t n, uint32_t d,
                                                uint32_t r, uint32_t *rem)
{
    uint32_t q = ((n >> 16) * r) >> 15, m = n - q * d;

    while (m >= d) {
        m -= d;
        q++;
    }
    *rem = m;
    return q;
}

/* ---- a / d for a wider d: one divide for several quotients ------------- */

/* fxli_recip32 without a divide where the core has none (FXLI_VARY_RECIP:
 * on Cortex-M0+ the divide is a call of __udivsi3, about 96 instructions
 * for fxli_project's d); tests/unit/test_div.c sets it on the host. */
#ifndef FXLI_RECIP32_NEWTON
#define FXLI_RECIP32_NEWTON FXLI_VARY_RECIP
#endif

/* fxli_div32_recip's reciprocal of d in [2^16, 2^31): R = floor((2^32 -
 * 1) / d), below 2^16: one 32-bit divide, or with FXLI_RECIP32_NEWTON
 * (exactly the same R) from fxli_recip31 of d's top 16 bits, h = d >> s
 * in [2^15, 2^16) (s = 1..15), and steps up. r = fxli_recip31(h) is in
 * [2^31 / h - 2, 2^31 / h], so e = floor(r / 2^(s - 1)) against x =
 * 2^32 / d (R = ceil(x) - 1): with h 2^s <= d <= h 2^s + 2^s - 1, e <=
 * 2^32 / (h 2^s) <= x + 2^32 (2^s - 1) / (h 2^s d) < x + 1 (h >= 2^15,
 * d >= 2^(15 + s): below 2^(2 - s) for s >= 2, 1 for s = 1), so e - 1 <=
 * R; and e > 2^32 / (h 2^s) - 2^(2 - s) - 1 >= x - 3, so e - 1 >= R - 3.
 * From R0 = max(e - 1, 0) <= R, R0 d <= 2^32 - 1 (no overflow) and the
 * remainder 2^32 - 1 - R0 d takes at most 3 steps of d.
 * test_div checks every d in [2^16, 2^24] (fxli_project's 2w) and d at
 * every top 16 bits up to 2^31 against the divide. */
static FXLI_ALWAYS_INLINE uint32_t fxli_recip32(uint32_t d)
{
#if FXLI_RECIP32_NEWTON
    int s = 16 - fxli_clz32(d); /* d >= 2^16: s in 1..15 */
    uint32_t e = fxli_recip31(d >> s) >> (s - 1);
    uint32_t R = e > 1u ? e - 1u : 0u, m = 0xffffffffu - R * d;

    while (m >= d) {
        m -= d;
        R++;
    }
    return R;
#else
    return 0xffffffffu / d;
#endif
}

/* floor(a / d) and its remainder (*rem) for any a < 2^32, d in [2^16,
 * 2^31) and R = fxli_recip32(d). The estimate e = floor(a R / 2^32) is at
 * most the quotient q (R < 2^32 / d) and at least q - 1: 2^32 / d - R =
 * ((2^32 - 1) mod d + 1) / d <= 1, so a / d - a R / 2^32 <= a / 2^32 < 1.
 * The remainder a - e d is then in [0, 2d), below 2^32, exact in 32 bits;
 * one step corrects it. With FXLI_MUL_SPLIT e comes from a = 2^16 ah + al
 * as floor((ah R + floor(al R / 2^16)) / 2^16) (nested floors: the same
 * e; ah R + al R / 2^16 < 2^32 as R < 2^16); else from one 32 x 32 ->
 * 64-bit product. No divide. The user: fxli_project (fxl_raster_clip.c),
 * one reciprocal of 2w for a vertex's four quotients. */
static FXLI_ALWAYS_INLINE uint32_t fxli_div32_recip(uint32_t a, uint32_t d,
                                                   uint32_t R, uint32_t *rem)
{
#if FXLI_MUL_SPLIT
    uint32_t e = ((a >> 16) * R + (((a & 0xffffu) * R) >> 16)) >> 16;
#else
    uint32_t e = (uint32_t)(fxli_umul_wide(a, R) >> 32); /* one UMULL */
#endif
    uint32_t m = a - e * d;

    if (m >= d) {
        m -= d;
        e++;
    }
    *rem = m;
    return e;
}

/* ---- 64 / 32 ------------------------------------------------------------ */

/* (u1 2^32 + u0) / v for u1 < v (the quotient fits 32 bits): two 32-bit
 * divides by the normalised divisor's high half with correction (Knuth's
 * algorithm D, base 2^16; Hacker's Delight divlu). Exact. With
 * FXLI_DIVLU_RECIP the divides are fxli_div32_16 by one reciprocal of that
 * half (the same quotients and remainders). The body of fxli_divlu
 * (fxl_raster_span.c). */
static FXLI_ALWAYS_INLINE uint32_t fxli_divlu_body(uint32_t u1, uint32_t u0,
                                                  uint32_t v)
{
    const uint32_t b = 65536u;
    uint32_t vn1, vn0, un32, un21, un10, un1, un0, q1, q0, rhat;
    int s = fxli_clz32(v);
#if FXLI_DIVLU_RECIP
    uint32_t rv;
#endif
    v <<= s;
    vn1 = v >> 16;
    vn0 = v & 0xffffu;
    un32 = s ? (u1 << s) | (u0 >> (32 - s)) : u1;
    un10 = u0 << s;
    un1 = un10 >> 16;
    un0 = un10 & 0xffffu;
#if FXLI_DIVLU_RECIP
    rv = fxli_recip31(vn1); /* vn1 in [2^15, 2^16): v is normalised */
    q1 = fxli_div32_16(un32, vn1, rv, &rhat);
#else
    q1 = un32 / vn1;
    rhat = un32 - q1 * vn1;
#endif
    while (q1 >= b || q1 * vn0 > b * rhat + un1) {
        q1--;
        rhat += vn1;
        if (rhat >= b)
            break;
    }
    un21 = un32 * b + un1 - q1 * v;
#if FXLI_DIVLU_RECIP
    q0 = fxli_div32_16(un21, vn1, rv, &rhat);
#else
    q0 = un21 / vn1;
    rhat = un21 - q0 * vn1;
#endif
    while (q0 >= b || q0 * vn0 > b * rhat + un0) {
        q0--;
        rhat += vn1;
        if (rhat >= b)
            break;
    }
    return q1 * b + q0;
}

/* The reciprocal of a normalised d (d >= 2^31) for fxli_div_preinv:
 * floor((2^64 - 1) / d) - 2^32, in [0, 2^32) ((2^32 - 1 - d) 2^32 +
 * 2^32 - 1 over d: its high word ~d is below d). One fxli_divlu. */
static FXLI_ALWAYS_INLINE uint32_t fxli_recip64(uint32_t d)
{
    return fxli_divlu(~d, 0xffffffffu, d);
}

/* floor((u1 2^32 + u0) / d) for a normalised d (d >= 2^31), u1 < d, and
 * v = fxli_recip64(d): Moller and Granlund, "Improved division by
 * invariant integers" (IEEE Trans. Computers 60, 2011), algorithm 4 (the
 * quotient estimate from one product with the reciprocal, at most two
 * corrections: their theorem 2). Exact; all in arithmetic modulo 2^32 and
 * 2^64 as the algorithm states. Cheaper than fxli_divlu once a divisor
 * serves two quotients (fxli_quot2_q30). */
static FXLI_ALWAYS_INLINE uint32_t fxli_div_preinv(uint32_t u1, uint32_t u0,
                                                  uint32_t d, uint32_t v)
{
    uint64_t q = fxli_umul_wide(v, u1) + ((uint64_t)(u1 + 1u) << 32) + u0;
    uint32_t q1 = (uint32_t)(q >> 32), q0 = (uint32_t)q;
    uint32_t r = u0 - q1 * d;

    if (r > q0) {
        q1--;
        r += d;
    }
    if (r >= d)
        q1++;
    return q1;
}

/* min(floor(p1 / d), 2^30) and min(floor(p2 / d), 2^30) for p_k < 2^62
 * and d >= 1 (the perspective weights of a per-pixel point, Q2.30): a
 * quotient of 2^30 or more is seen as p >> 30 >= d (p >> 30 < 2^32);
 * below, p < d 2^30, so with d normalised to dn = d 2^s (dn >= 2^31) the
 * numerator p 2^s < dn 2^30 has a high word below dn / 4, as
 * fxli_div_preinv needs. One reciprocal (fxli_recip64) for both. */
static FXLI_ALWAYS_INLINE void fxli_quot2_q30(uint64_t p1, uint64_t p2,
                                              uint32_t d, int32_t *l1,
                                              int32_t *l2)
{
    const int32_t one = (int32_t)1 << 30;
    int c1 = (uint32_t)(p1 >> 30) >= d, c2 = (uint32_t)(p2 >> 30) >= d;
    int s;
    uint32_t dn, v;

    if (c1 && c2) {
        *l1 = *l2 = one;
        return;
    }
    s = fxli_clz32(d);
    dn = d << s;
    v = fxli_recip64(dn);
    p1 <<= s;
    p2 <<= s;
    *l1 = c1 ? one
             : (int32_t)fxli_div_preinv((uint32_t)(p1 >> 32), (uint32_t)p1,
                                        dn, v);
    *l2 = c2 ? one
             : (int32_t)fxli_div_preinv((uint32_t)(p2 >> 32), (uint32_t)p2,
                                        dn, v);
}

/* ---- and the spans' one product ---------------------------------------- */

/* fxli_rshift_round64(l d, 30) (round half up, or floor without
 * FXL_ROUND) for l in [0, 2^30] and |d| < 2^30: the Q2.30 weight l of a
 * varying's difference d (fxl_raster_span.c's vary_mix, the narrow
 * products), exactly. Split (FXLI_MUL_SPLIT): with l = 2^15 lh + ll, d =
 * 2^15 dh + dl (dh = d >> 15, ll, dl in [0, 2^15)), l d = 2^30 lh dh +
 * 2^15 m + ll dl with m = lh dl + ll dh; with m = 2^15 mh + ml (ml in [0,
 * 2^15)) the result is lh dh + mh + (2^15 ml + ll dl + R) >> 30 (R the
 * rounding's 2^29). Every product is below 2^30 in magnitude (lh <= 2^15,
 * |dh| <= 2^15, and lh = 2^15 only with ll = 0), m in (-2^30, 2^31), the
 * last sum in [0, 2^31 + 2^29): four 32-bit multiplies, no overflow. */
static FXLI_ALWAYS_INLINE int32_t fxli_weigh_q30(int32_t l, int32_t d)
{
#if FXLI_MUL_SPLIT
    const uint32_t r = FXL_ROUND ? 0x20000000u : 0u;
    int32_t lh = l >> 15, ll = (int32_t)((uint32_t)l & 0x7fffu);
    int32_t dh = d >> 15, dl = (int32_t)((uint32_t)d & 0x7fffu);
    int32_t m = lh * dl + ll * dh;
    uint32_t lo = (((uint32_t)m & 0x7fffu) << 15) + (uint32_t)(ll * dl) + r;

    return lh * dh + (m >> 15) + (int32_t)(lo >> 30);
#else
    return (int32_t)fxli_rshift_round64((int64_t)l * d, 30);
#endif
}

/* ---- sums of products over a power of two in 32-bit words -------------- */

/* The plane's set-up where a 64-bit product is a call or a composition
 * (FXLI_PLANE_MUL32, fxl_raster_plane.c: FXL_MUL64 0, armv6-m): the weight
 * steps times the vertex differences, and the bases, from 32-bit products
 * only; exactly the 64-bit values. */

/* floor((a1 b1 + a2 b2) / 2^15), and the sum modulo 2^15 (*lo), for |a| <
 * 2^29 and |b| < 2^16: with a = h 2^15 + l (h = a >> 15 in [-2^14, 2^14),
 * l in [0, 2^15)), floor(a b / 2^15) = h b + floor(l b / 2^15), both
 * exact in int32 (|h b| <= 2^30 - 2^14, |l b| < 2^31), and the two
 * floors' fractions carry at most one. Each term's floor is below 2^30 in
 * magnitude, the result below 2^31 - 2^15 (|sum| < 2 2^29 2^16 = 2^46). */
static FXLI_ALWAYS_INLINE int32_t fxli_dot2_15(int32_t a1, int32_t b1,
                                               int32_t a2, int32_t b2,
                                               uint32_t *lo)
{
    int32_t p1 = (int32_t)((uint32_t)a1 & 0x7fffu) * b1;
    int32_t p2 = (int32_t)((uint32_t)a2 & 0x7fffu) * b2;
    uint32_t f = ((uint32_t)p1 & 0x7fffu) + ((uint32_t)p2 & 0x7fffu);

    *lo = f & 0x7fffu;
    return ((a1 >> 15) * b1 + (p1 >> 15)) + ((a2 >> 15) * b2 + (p2 >> 15)) +
           (int32_t)(f >> 15);
}

/* The same for |a| < 2^29 and b in [-2^15, 2^15) (fxli_short15: a vertex
 * difference below half the range, nearly every triangle's), in fewer
 * operations: l b is then below 2^30 in magnitude, so the two low sums
 * add in int32 (|l1 b1 + l2 b2| < 2^31) and the sum's floor by 2^15 is
 * h1 b1 + h2 b2 + ((l1 b1 + l2 b2) >> 15) (|h b| <= 2^29: no overflow);
 * 2^15 (h1 b1 + h2 b2) leaves the sum's low 15 bits those of the low sum. */
static FXLI_ALWAYS_INLINE int32_t fxli_dot2_15s(int32_t a1, int32_t b1,
                                                int32_t a2, int32_t b2,
                                                uint32_t *lo)
{
    int32_t l = (int32_t)((uint32_t)a1 & 0x7fffu) * b1 +
                (int32_t)((uint32_t)a2 & 0x7fffu) * b2;

    *lo = (uint32_t)l & 0x7fffu;
    return (a1 >> 15) * b1 + (a2 >> 15) * b2 + (l >> 15);
}

/* Whether each of b1..b4 is in [-2^15, 2^15) (fxli_dot2_15s's range). */
static FXLI_ALWAYS_INLINE int fxli_short15(int32_t b1, int32_t b2,
                                           int32_t b3, int32_t b4)
{
    return (((uint32_t)b1 + 0x8000u) | ((uint32_t)b2 + 0x8000u) |
            ((uint32_t)b3 + 0x8000u) | ((uint32_t)b4 + 0x8000u)) < 0x10000u;
}

/* floor((ox g + oy h + 8) / 16) modulo 2^32 (the plane's bases) for |ox|,
 * |oy| < 2^31 and any g, h: with ox = 16 x0 + fx and g = 16 ga + gb (fx,
 * gb in 0..15: arithmetic shifts), ox g / 16 = x0 g + fx ga + fx gb / 16,
 * the first two exact modulo 2^32, the fractions' sum below 2 x 15 x 15 +
 * 8 before the shift. */
static FXLI_ALWAYS_INLINE uint32_t fxli_lin16(int32_t ox, int32_t oy,
                                              int32_t g, int32_t h)
{
    uint32_t x0 = (uint32_t)(ox >> 4), fx = (uint32_t)ox & 15u,
             y0 = (uint32_t)(oy >> 4), fy = (uint32_t)oy & 15u;
    uint32_t ga = (uint32_t)(g >> 4), gb = (uint32_t)g & 15u,
             ha = (uint32_t)(h >> 4), hb = (uint32_t)h & 15u;

    return x0 * (uint32_t)g + y0 * (uint32_t)h + fx * ga + fy * ha +
           ((fx * gb + fy * hb + 8u) >> 4);
}

/* The same for g, h in [-2^26, 2^26) (fxli_short26: a colour changing by
 * less than its range a pixel, a depth by less than 1024 units: nearly
 * every triangle's), in fewer products: fx g + fy h + 8 is then below
 * 2 x 15 x 2^26 + 8 < 2^31 in magnitude, one int32 sum, and its floor by
 * 16 (an arithmetic shift) is fx ga + fy ha + floor((fx gb + fy hb + 8) /
 * 16). */
static FXLI_ALWAYS_INLINE uint32_t fxli_lin16s(int32_t ox, int32_t oy,
                                               int32_t g, int32_t h)
{
    int32_t fx = (int32_t)((uint32_t)ox & 15u),
            fy = (int32_t)((uint32_t)oy & 15u);

    return (uint32_t)(ox >> 4) * (uint32_t)g +
           (uint32_t)(oy >> 4) * (uint32_t)h +
           (uint32_t)((fx * g + fy * h + 8) >> 4);
}

/* Whether each of g1..g4 is in [-2^26, 2^26) (fxli_lin16s's range). */
static FXLI_ALWAYS_INLINE int fxli_short26(int32_t g1, int32_t g2,
                                           int32_t g3, int32_t g4)
{
    return (((uint32_t)g1 + (1u << 26)) | ((uint32_t)g2 + (1u << 26)) |
            ((uint32_t)g3 + (1u << 26)) | ((uint32_t)g4 + (1u << 26))) <
           (1u << 27);
}

#endif
