/*
 * fxl_math.c - integer primitives: leading zeros, reciprocal square root,
 * reciprocal, normalisation, dot product.
 */
#include "fxl_internal.h"
#define FXLI_NORMALIZE_HOME /* fxli_normalize_len is defined here */
#include "fxl_vec.h"

/* clz of the byte v (v = 1..255; 8 for 0, never read): fxli_clz32_soft */
#define CLZ8_2(n) n, n
#define CLZ8_4(n) CLZ8_2(n), CLZ8_2(n)
#define CLZ8_8(n) CLZ8_4(n), CLZ8_4(n)
#define CLZ8_16(n) CLZ8_8(n), CLZ8_8(n)
#define CLZ8_32(n) CLZ8_16(n), CLZ8_16(n)
#define CLZ8_64(n) CLZ8_32(n), CLZ8_32(n)
#define CLZ8_128(n) CLZ8_64(n), CLZ8_64(n)
const uint8_t fxli_clz8_table[256] = {8, 7, CLZ8_2(6), CLZ8_4(5), CLZ8_8(4), CLZ8_16(3),
                                      CLZ8_32(2), CLZ8_64(1), CLZ8_128(0)};

uint32_t fxli_rsqrt_norm(uint32_t t)
{
    return fxli_rsqrt_inline(t);
}

uint32_t fxli_recip_norm(uint32_t m)
{
    return fxli_recip_inline(m);
}

int32_t fxli_dot_q30(const int32_t a[3], const int32_t b[3])
{
    int64_t s = (int64_t)a[0] * b[0] + (int64_t)a[1] * b[1] + (int64_t)a[2] * b[2];
    s = fxli_rshift_round64(s, 30);
    if (s > INT32_MAX)
        return INT32_MAX;
    if (s < INT32_MIN)
        return INT32_MIN;
    return (int32_t)s;
}

static uint64_t mag64(int64_t v)
{
    return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
}

int fxli_normalize_len(int32_t x, int32_t y, int32_t z, int32_t out[3], fxl_ufloat *len)
{
    return fxli_normalize_body(x, y, z, out, len);
}

/* the callers below: the body inline, or at -Os the one copy above */
#ifdef __OPTIMIZE_SIZE__
#define NORMALIZE fxli_normalize_len
#else
#define NORMALIZE fxli_normalize_body
#endif

int fxli_normalize_q16(int32_t x, int32_t y, int32_t z, int32_t out[3])
{
    return NORMALIZE(x, y, z, out, 0);
}

int fxli_normalize3(const int64_t v[3], int32_t out[3], fxl_ufloat *len)
{
    uint64_t m = mag64(v[0]) | mag64(v[1]) | mag64(v[2]);
    int32_t w[3];
    int i, sh;

    if (m == 0) {
        out[0] = out[1] = out[2] = 0;
        if (len) { len->m = 0; len->e = 0; }
        return 0;
    }
    /* Scale so that the largest component lies in [2^28, 2^30): 32-bit
     * components with at least 28 significant bits. */
    sh = fxli_clz64(m) - 34;
    for (i = 0; i < 3; i++)
        w[i] = (int32_t)(sh >= 0 ? v[i] * ((int64_t)1 << sh) : v[i] >> -sh);
    NORMALIZE(w[0], w[1], w[2], out, len);
    if (len)
        len->e -= sh; /* |v| = |w| 2^-sh */
    return 1;
}

/* X0(8 i) = (16 i - 23) / (16 i + 23) in Q2.30 rounded down (0 where that
 * is not positive), i = 0..16: fxli_pow_zero_cut's cut-offs, for the
 * exponents s in [8 i, 8 i + 8) (X0 grows with s: the bucket's lowest
 * exponent gives the smallest, valid for all of it). */
static const int32_t pow_zero_cut[17] = {
    0,         0,         175703207, 378078107, 506016261, 594206640,
    658681959, 707874239, 746641665, 777980603, 803839507, 825540196,
    844011015, 859923105, 873773711, 885939071, 896709121,
};

int32_t fxli_pow_zero_cut(fxl_fixed s)
{
    int32_t i;
    if (s <= 0)
        return INT32_MIN; /* x^0 = 1: no x gives 0 */
    i = (s >> 16) >> 3;
    return pow_zero_cut[i < 16 ? i : 16];
}
