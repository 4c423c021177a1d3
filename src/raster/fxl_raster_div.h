/*
 * fxl_raster_div.h - exact arithmetic of the spans (fxl_raster_span.c):
 * fxli_divlu's body, two quotients by one divisor from one reciprocal
 * (the perspective points of per-pixel shading), and a Q30 product of
 * 32-bit multiplies for cores without a 64-bit one. Every function here
 * gives the exact result; they differ from plain 64-bit `/` and `*` only
 * in cost. tests/unit/test_div.c checks them against those, with and
 * without the reciprocal digits (FXLI_DIVLU_RECIP) and the split product
 * (FXLI_MUL_SPLIT).
 */
#ifndef FXL_RASTER_DIV_H
#define FXL_RASTER_DIV_H

#include "fxl_raster_tri.h"

/* fxli_divlu's two 32-bit divides by a reciprocal where the core has no
 * divide instruction (FXLI_VARY_RECIP: Cortex-M0+, where each was a call
 * of about 100 instructions); tests/unit/test_div.c sets it on the host. */
#ifndef FXLI_DIVLU_RECIP
#define FXLI_DIVLU_RECIP FXLI_VARY_RECIP
#endif

/* fxli_weigh_q30's 16-bit pieces where the core has no 32 x 32 -> 64-bit
 * multiply (FXL_MUL64 0: Cortex-M0+, where the 64-bit product is a call
 * or fxli_smul_wide's four products with their signs fixed up);
 * tests/unit/test_div.c sets it on the host. */
#ifndef FXLI_MUL_SPLIT
#define FXLI_MUL_SPLIT (!FXL_MUL64)
#endif

/* fxli_rshift_round64(l d, 30) (round half up, or floor without
 * FXL_ROUND) for l in [0, 2^30] and |d| < 2^30: the Q2.30 weight l of a
 * varying's difference d (vary_mix's narrow products), exactly. Split:
 * with l = 2^15 lh + ll, d = 2^15 dh + dl (dh = d >> 15, ll, dl in
 * [0, 2^15)), l d = 2^30 lh dh + 2^15 m + ll dl with m = lh dl + ll dh;
 * with m = 2^15 mh + ml (ml in [0, 2^15)) the result is lh dh + mh +
 * (2^15 ml + ll dl + R) >> 30 (R the rounding's 2^29). Every product is
 * below 2^30 in magnitude (lh <= 2^15, |dh| <= 2^15, and lh = 2^15 only
 * with ll = 0), m in (-2^30, 2^31), the last sum in [0, 2^31 + 2^29):
 * four 32-bit multiplies, no overflow. */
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

/* For n = 0..64 (entries 0 and 1 unused): m_n = ceil(2^(31 + e) / n)
 * with e = ceil(log2 n), so that floor(u / n) = (u m_n) >> (31 + e) for
 * every u < 2^31 (Granlund and Montgomery, "Division by invariant
 * integers using multiplication", PLDI 1994, theorem 4.2: m_n n -
 * 2^(31 + e) < n <= 2^e); m_n < 2^32 (2^31 for a power of two), so u m_n
 * < 2^63. fxli_seg_shift[n] = e - 1 (the shift beyond the high word; -1
 * for n = 1, unused). fxl_raster_span.c. */
extern const uint32_t fxli_seg_magic[65];
extern const int8_t fxli_seg_shift[65];

/* v / n truncated toward zero (C's division) for |v| < 2^31 and n in
 * 2..64: one 32 x 32 -> 64-bit product instead of a divide (12 cycles on
 * Cortex-M4, a call of about 60 instructions on M0+). Exact. */
static FXLI_ALWAYS_INLINE int32_t fxli_div_small(int32_t v, int n)
{
    uint32_t u = v < 0 ? 0u - (uint32_t)v : (uint32_t)v;
    uint32_t q = (uint32_t)(fxli_umul_wide(u, fxli_seg_magic[n]) >> 32) >>
                 fxli_seg_shift[n];

    return v < 0 ? -(int32_t)q : (int32_t)q;
}

/* floor(n / d) and its remainder, for any n and d in [2^15, 2^16), given
 * r = fxli_recip31(d) (r <= 2^31 / d, at most 2 below). The estimate q =
 * ((n >> 16) r) >> 15 ((n >> 16) r < 2^16 2^16: no overflow) is never
 * above n / d, since (n >> 16) r <= n 2^15 / d, and at most 7 below
 * (the cut of n costs below r / 2^15 <= 2, the reciprocal's 2 units below
 * n 2 / 2^31 < 4, the floors below 1): q d <= n, and at most 7 steps up
 * give the exact quotient. */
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

/* (u1 2^32 + u0) / v for u1 < v (the quotient fits 32 bits): two 32-bit
 * divides by the normalised divisor's high half with correction (Knuth's
 * algorithm D, base 2^16; Hacker's Delight divlu). Exact. With
 * FXLI_DIVLU_RECIP the divides are fxli_div32_16 by one reciprocal of that
 * half (the same quotients and remainders). */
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
 * 2^32 - 1 over d: its high word ~d is below d). */
static FXLI_ALWAYS_INLINE uint32_t fxli_recip64(uint32_t d)
{
    return fxli_divlu(~d, 0xffffffffu, d);
}

/* floor((u1 2^32 + u0) / d) for a normalised d (d >= 2^31), u1 < d, and
 * v = fxli_recip64(d): Moller and Granlund, "Improved division by
 * invariant integers" (IEEE Trans. Computers 60, 2011), algorithm 4 (the
 * quotient estimate from one product with the reciprocal, at most two
 * corrections: their theorem 2). Exact; all in arithmetic modulo 2^32 and
 * 2^64 as the algorithm states. */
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
 * fxli_div_preinv needs. One reciprocal (fxli_divlu_body) for both. */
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

#endif
