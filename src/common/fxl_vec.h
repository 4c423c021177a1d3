/*
 * fxl_vec.h - the per-vertex vector primitives as inline functions, so the
 * shading loop pays no call for them (fxl_math.c exports the same code as
 * functions for the compile step and the tests).
 */
#ifndef FXL_VEC_H
#define FXL_VEC_H

#include "fxl_internal.h"

/* Linear interpolation in a Q1.31 table of 2^k intervals over [0, 2^fb)
 * fractions: i = index, f = fraction in fb bits. */
static inline uint32_t fxli_interp_q31(const uint32_t *tab, uint32_t i, uint32_t f, int fb)
{
    /* adjacent entries differ by less than 2^26 (the tables are smooth);
     * f < 2^fb <= 2^26 */
    int32_t d = (int32_t)(tab[i + 1] - tab[i]);
#if FXL_MUL64
    int32_t fs = (int32_t)f;
    /* GCC, knowing f >= 0, would widen it as unsigned and multiply with
     * three instructions (UMULL, MLA and the sign word) instead of SMULL */
    FXL_OPAQUE(fs);
    return tab[i] + (uint32_t)(int32_t)(((int64_t)d * fs) >> fb);
#else
    /* d*32 and f*32 fit 31 bits (fb <= 26): the product's high word is
     * d*f >> 22 */
    return tab[i] + (uint32_t)(fxli_mulhi(d * 32, (int32_t)(f * 32)) >> (fb - 22));
#endif
}

static inline uint32_t fxli_rsqrt_inline(uint32_t t)
{
    /* t / 2^30 in [1, 4): the table has steps of 1/16, i.e. 2^26 in t. */
    uint32_t r = fxli_interp_q31(fxli_rsqrt_table, (t >> 26) - 16, t & 0x3ffffffu, 26);
    int step;
    /* Newton for 1/sqrt: r' = r * (3 - t r^2) / 2; relative error e becomes
     * about 1.5 e^2 (table: 1.9e-4, one step: 5e-8, two: 1e-9 limited by the
     * Q1.31 rounding). */
    for (step = 0; step < FXL_RSQRT_STEPS; step++) {
        uint32_t r2 = fxli_umulhi(r, r);                 /* Q2.30 */
        uint32_t tr2 = fxli_umulhi(t, r2) << 2;          /* Q2.30 ~ 1 */
        uint32_t y = (3u << 30) - tr2;                  /* Q2.30 */
        r = fxli_umulhi(r, y) << 1;
    }
    return r;
}

/* Dot product of two unit vectors (Q2.30): |a.b| <= 1 up to the vectors'
 * own rounding, so the result needs no saturation. */
static inline int32_t fxli_dot_unit(const int32_t a[3], const int32_t b[3])
{
#if FXL_MUL64
    int32_t a0 = a[0], a1 = a[1], a2 = a[2], b0 = b[0], b1 = b[1], b2 = b[2];
    int64_t s;
    /* plain 32-bit values: where a vector comes straight from a
     * normalisation (a phi of its zero case and its 64-bit products), GCC
     * keeps sign words and multiplies 64 x 64 (five instructions a product
     * instead of one SMLAL) */
    FXL_OPAQUE(a0);
    FXL_OPAQUE(a1);
    FXL_OPAQUE(a2);
    FXL_OPAQUE(b0);
    FXL_OPAQUE(b1);
    FXL_OPAQUE(b2);
    s = (int64_t)a0 * b0 + (int64_t)a1 * b1 + (int64_t)a2 * b2;
    return (int32_t)(s >> 30);
#else
    /* three Q2.28 high words, below 2^28 sqrt(3) together */
    return (fxli_mulhi(a[0], b[0]) + fxli_mulhi(a[1], b[1]) + fxli_mulhi(a[2], b[2])) * 4;
#endif
}

/* (x, y, z) * 2^j: a left shift (as a product: no shift of a negative
 * value) for j >= 0, an arithmetic right shift for j < 0. The callers pick
 * j so that the scaled components fit 32 bits. */
static FXLI_ALWAYS_INLINE void fxli_scale3(int32_t *x, int32_t *y, int32_t *z, int j)
{
    if (j >= 0) {
        *x *= (int32_t)1 << j;
        *y *= (int32_t)1 << j;
        *z *= (int32_t)1 << j;
    } else {
        *x >>= -j;
        *y >>= -j;
        *z >>= -j;
    }
}

/* 1 / (m / 2^31) for m in [2^31, 2^32), as Q1.31 in (2^30, 2^31]
 * (fxli_recip_norm; inline for the shading kernels' attenuation). */
static inline uint32_t fxli_recip_inline(uint32_t m)
{
    /* m / 2^31 in [1, 2): steps of 1/32 = 2^26 in m. */
    uint32_t y = fxli_interp_q31(fxli_recip_table, (m >> 26) - 32, m & 0x3ffffffu, 26);
    /* One Newton step y' = y (2 - m y): error 1.2e-4 -> 1.5e-8. m y / 2^31
     * lies in (2^30, 2^32) (m >= 2^31, y > 2^30), so 2 - m y fits 32 bits
     * and both products are 32x32 -> 64 (exact, fxli_umul_wide). */
    uint64_t my = fxli_umul_wide(m, y) >> 31;       /* Q1.31 ~ 1 */
    uint64_t two_minus = ((uint64_t)2 << 31) - my;  /* Q1.31 ~ 1 */
    uint64_t r = fxli_umul_wide(y, (uint32_t)two_minus) >> 31;
    return r > 0x80000000u ? 0x80000000u : (uint32_t)r;
}

/* fxli_normalize_body(x, y, z, out, len): the unit vector in Q2.30, and,
 * when len is not NULL, |(x, y, z)| = len->m * 2^len->e (len->m in
 * [2^30, 2^31)) in the components' own units. */
#if FXL_MUL64
static FXLI_ALWAYS_INLINE int fxli_normalize_body(int32_t x, int32_t y, int32_t z,
                                                int32_t out[3], fxl_ufloat *len)
{
    uint64_t s = (uint64_t)((int64_t)x * x) + (uint64_t)((int64_t)y * y) +
                 (uint64_t)((int64_t)z * z);
    uint32_t t, r, hi = (uint32_t)(s >> 32), lo = (uint32_t)s;
    int eh, j, k;
    /* s = t * 2^e, t in [2^30, 2^32), e even (negative for tiny vectors):
     * e = 32 - clz64(s) rounded up to even. From the two words, not a
     * 64-bit shift by a variable e (GCC's general one, both directions):
     * hi != 0: k = clz(hi) & ~1 (0..30), e = 32 - k and t = s >> e =
     * hi << k | lo >> (32 - k) (lo >> 1 >> (31 - k): no shift by 32);
     * hi == 0: k = clz(lo) & ~1, e = -k and t = lo << k. Kept as
     * eh = e / 2 (k even: 16 - k / 2, or -k / 2), the only use of e.
     * s == 0 (the zero vector) is tested in the hi == 0 branch only: hi
     * is nonzero for most vectors the shading normalises (every one of
     * length 2^16 or more in its units), one test fewer for them. */
    if (FXLI_LIKELY(hi)) {
        k = fxli_clz32(hi) & ~1;
        eh = 16 - (k >> 1);
        t = (hi << k) | ((lo >> 1) >> (31 - k));
    } else {
        if (lo == 0) {
            out[0] = out[1] = out[2] = 0;
            if (len) { len->m = 0; len->e = 0; }
            return 0;
        }
        k = fxli_clz32(lo) & ~1;
        eh = -(k >> 1);
        t = lo << k;
    }
    r = fxli_rsqrt_inline(t);
    if (r > 0x7fffffffu)
        r = 0x7fffffffu; /* 1.0 exactly: keep it a signed 32-bit factor */
    if (len) {
        /* sqrt(s) = sqrt(t/2^30) 2^(15 + e/2) and sqrt(t/2^30) = t r 2^-61 */
        uint32_t lm = (uint32_t)(((uint64_t)t * r) >> 31);
        len->m = lm < (1u << 30) ? 1u << 30 : lm;
        len->e = eh - 15;
    }
    FXL_OPAQUE(r);
    /* Scale the vector by 2^j = 2^(14 - e/2) so that |v| 2^j lies in
     * [2^29, 2^30): then unit = v 2^j * r / 2^30 is always the same shift,
     * and the scaled components fit 32 bits. */
    j = 14 - eh;
    fxli_scale3(&x, &y, &z, j);
    {
        int32_t ux = (int32_t)(((int64_t)x * (int32_t)r) >> 30);
        int32_t uy = (int32_t)(((int64_t)y * (int32_t)r) >> 30);
        int32_t uz = (int32_t)(((int64_t)z * (int32_t)r) >> 30);
        FXL_OPAQUE(ux); /* plain 32-bit values for the dot products after */
        FXL_OPAQUE(uy);
        FXL_OPAQUE(uz);
        out[0] = ux;
        out[1] = uy;
        out[2] = uz;
    }
    return 1;
}
#else
static inline uint32_t fxli_abs32(int32_t v)
{
    return v < 0 ? (uint32_t)0 - (uint32_t)v : (uint32_t)v;
}

/* Without 64-bit products: scale the vector so its largest component lies
 * in [2^29, 2^30), take the squares' high words (relative error 2^-25),
 * and the unit vector as high words of v * r (Q2.28, times 4). */
static FXLI_ALWAYS_INLINE int fxli_normalize_body(int32_t x, int32_t y, int32_t z,
                                                int32_t out[3], fxl_ufloat *len)
{
    uint32_t ax = fxli_abs32(x), ay = fxli_abs32(y), az = fxli_abs32(z), m = ax | ay | az;
    uint32_t s, t, r;
    int j, sh;
    if (m == 0) {
        out[0] = out[1] = out[2] = 0;
        if (len) { len->m = 0; len->e = 0; }
        return 0;
    }
    j = fxli_clz32(m) - 2; /* -2 .. 29 */
    fxli_scale3(&x, &y, &z, j);
    if (j >= 0) {
        /* |v 2^j| = |v| 2^j (below 2^30): no second absolute value */
        ax <<= j;
        ay <<= j;
        az <<= j;
    } else {
        ax = fxli_abs32(x); /* the shift rounded down, not |v| >> -j */
        ay = fxli_abs32(y);
        az = fxli_abs32(z);
    }
    /* the largest component is in [2^29, 2^30): s = |v|^2 / 2^32 is in
     * [2^26, 3 * 2^28) */
    s = fxli_umulhi(ax, ax) + fxli_umulhi(ay, ay) + fxli_umulhi(az, az);
    sh = s < (1u << 28) ? 4 : 2; /* t = s * 2^sh in [2^30, 2^32) */
    t = s << sh;
    r = fxli_rsqrt_inline(t);
    if (r > 0x7fffffffu)
        r = 0x7fffffffu;
    if (len) {
        /* |v| 2^j = sqrt(s) 2^16 = sqrt(t/2^30) 2^(31 - sh/2), and
         * sqrt(t/2^30) = t r 2^-61 = (umulhi(t, r) * 2) 2^-30 */
        uint32_t lm = fxli_umulhi(t, r) << 1;
        len->m = lm < (1u << 30) ? 1u << 30 : lm;
        len->e = 1 - sh / 2 - j;
    }
    /* |v| = sqrt(t/2^30) 2^(31 - sh/2): unit = v * r 2^(sh/2 - 62), in Q2.30
     * the high word of v * r times 2^(sh/2) */
    out[0] = fxli_mulhi(x, (int32_t)r) * (1 << (sh / 2));
    out[1] = fxli_mulhi(y, (int32_t)r) * (1 << (sh / 2));
    out[2] = fxli_mulhi(z, (int32_t)r) * (1 << (sh / 2));
    return 1;
}
#endif

/* fxli_normalize_body as a function of fxl_math.c: the one copy that
 * -Os builds call (FXLI_NORMALIZE_HOME: the file that defines it). */
int fxli_normalize_len(int32_t x, int32_t y, int32_t z, int32_t out[3], fxl_ufloat *len);

/* The same, left to the compiler to inline or not (the usual choice:
 * fxli_normalize_body where a hot loop must not pay a call); at -Os a call
 * of fxl_math.c's copy, so that an image holds one. */
static inline int fxli_normalize_inline(int32_t x, int32_t y, int32_t z, int32_t out[3],
                                       fxl_ufloat *len)
{
#if defined(__OPTIMIZE_SIZE__) && !defined(FXLI_NORMALIZE_HOME)
    return fxli_normalize_len(x, y, z, out, len);
#else
    return fxli_normalize_body(x, y, z, out, len);
#endif
}

#endif
