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
static inline uint32_t fxl_interp_q31(const uint32_t *tab, uint32_t i, uint32_t f, int fb)
{
    /* adjacent entries differ by less than 2^31; f < 2^fb <= 2^26 */
    int32_t d = (int32_t)(tab[i + 1] - tab[i]);
    return tab[i] + (uint32_t)(int32_t)(((int64_t)d * (int32_t)f) >> fb);
}

static inline uint32_t fxl_rsqrt_inline(uint32_t t)
{
    /* t / 2^30 in [1, 4): the table has steps of 1/16, i.e. 2^26 in t. */
    uint32_t r = fxl_interp_q31(fxl_rsqrt_table, (t >> 26) - 16, t & 0x3ffffffu, 26);
    int step;
    /* Newton for 1/sqrt: r' = r * (3 - t r^2) / 2; relative error e becomes
     * about 1.5 e^2 (table: 1.9e-4, one step: 5e-8, two: 1e-9 limited by the
     * Q1.31 rounding). */
    for (step = 0; step < FXL_RSQRT_STEPS; step++) {
        uint32_t r2 = (uint32_t)(((uint64_t)r * r) >> 32);            /* Q2.30 */
        uint32_t tr2 = (uint32_t)(((uint64_t)t * r2) >> 30);          /* Q2.30 ~ 1 */
        uint32_t y = (3u << 30) - tr2;                                /* Q2.30 */
        r = (uint32_t)(((uint64_t)r * y) >> 31);
    }
    return r;
}

/* Dot product of two unit vectors (Q2.30): |a.b| <= 1 up to the vectors'
 * own rounding, so the result needs no saturation. */
static inline int32_t fxl_dot_unit(const int32_t a[3], const int32_t b[3])
{
    int64_t s = (int64_t)a[0] * b[0] + (int64_t)a[1] * b[1] + (int64_t)a[2] * b[2];
    return (int32_t)(s >> 30);
}

static inline int fxl_normalize_inline(int32_t x, int32_t y, int32_t z, int32_t out[3])
{
    uint64_t s = (uint64_t)((int64_t)x * x) + (uint64_t)((int64_t)y * y) +
                 (uint64_t)((int64_t)z * z);
    uint32_t t, r;
    int e, j;
    if (s == 0) {
        out[0] = out[1] = out[2] = 0;
        return 0;
    }
    /* s = t * 2^e, t in [2^30, 2^32), e even (negative for tiny vectors) */
    e = 32 - fxl_clz64(s);
    if (e & 1)
        e++;
    t = e >= 0 ? (uint32_t)(s >> e) : (uint32_t)s << -e;
    r = fxl_rsqrt_inline(t);
    if (r > 0x7fffffffu)
        r = 0x7fffffffu; /* 1.0 exactly: keep it a signed 32-bit factor */
    FXL_OPAQUE(r);
    /* Scale the vector by 2^j = 2^(14 - e/2) so that |v| 2^j lies in
     * [2^29, 2^30): then unit = v 2^j * r / 2^30 is always the same shift,
     * and the scaled components fit 32 bits. */
    j = 14 - e / 2;
    if (j >= 0) {
        x *= (int32_t)1 << j;
        y *= (int32_t)1 << j;
        z *= (int32_t)1 << j;
    } else {
        x >>= -j;
        y >>= -j;
        z >>= -j;
    }
    out[0] = (int32_t)(((int64_t)x * (int32_t)r) >> 30);
    out[1] = (int32_t)(((int64_t)y * (int32_t)r) >> 30);
    out[2] = (int32_t)(((int64_t)z * (int32_t)r) >> 30);
    return 1;
}

#endif
