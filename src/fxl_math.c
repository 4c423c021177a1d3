/*
 * fxl_math.c - integer primitives: leading zeros, reciprocal square root,
 * reciprocal, normalisation, dot product.
 */
#include "fxl_internal.h"

int fxl_clz32(uint32_t x)
{
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_clz(x);
#else
    int n = 0;
    if (x <= 0x0000ffffu) { n += 16; x <<= 16; }
    if (x <= 0x00ffffffu) { n += 8; x <<= 8; }
    if (x <= 0x0fffffffu) { n += 4; x <<= 4; }
    if (x <= 0x3fffffffu) { n += 2; x <<= 2; }
    if (x <= 0x7fffffffu) { n += 1; }
    return n;
#endif
}

int fxl_clz64(uint64_t x)
{
    uint32_t hi = (uint32_t)(x >> 32);
    return hi ? fxl_clz32(hi) : 32 + fxl_clz32((uint32_t)x);
}

/* Linear interpolation in a Q1.31 table of 2^k intervals over [0, 2^fb)
 * fractions: i = index, f = fraction in fb bits. */
static uint32_t interp(const uint32_t *tab, uint32_t i, uint32_t f, int fb)
{
    int64_t d = (int64_t)tab[i + 1] - (int64_t)tab[i];
    return (uint32_t)((int64_t)tab[i] + ((d * (int64_t)f) >> fb));
}

uint32_t fxl_rsqrt_norm(uint32_t t)
{
    /* t / 2^30 in [1, 4): the table has steps of 1/16, i.e. 2^26 in t. */
    uint32_t r = interp(fxl_rsqrt_table, (t >> 26) - 16, t & 0x3ffffffu, 26);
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

uint32_t fxl_recip_norm(uint32_t m)
{
    /* m / 2^31 in [1, 2): steps of 1/32 = 2^26 in m. */
    uint32_t y = interp(fxl_recip_table, (m >> 26) - 32, m & 0x3ffffffu, 26);
    /* One Newton step y' = y (2 - m y): error 1.2e-4 -> 1.5e-8. */
    uint64_t my = ((uint64_t)m * y) >> 31;          /* Q1.31 ~ 1 */
    uint64_t two_minus = ((uint64_t)2 << 31) - my;  /* Q1.31 ~ 1 */
    uint64_t r = (y * two_minus) >> 31;
    return r > 0x80000000u ? 0x80000000u : (uint32_t)r;
}

int32_t fxl_dot_q30(const int32_t a[3], const int32_t b[3])
{
    int64_t s = (int64_t)a[0] * b[0] + (int64_t)a[1] * b[1] + (int64_t)a[2] * b[2];
    s = fxl_rshift_round64(s, 30);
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

int fxl_normalize_q16(int64_t x, int64_t y, int64_t z, int32_t out[3])
{
    uint64_t s = (uint64_t)(x * x) + (uint64_t)(y * y) + (uint64_t)(z * z);
    uint32_t t, r;
    int e, sh;
    if (s == 0) {
        out[0] = out[1] = out[2] = 0;
        return 0;
    }
    /* s = t * 2^e, t in [2^30, 2^32), e even (negative for tiny vectors) */
    e = 32 - fxl_clz64(s);
    if (e & 1)
        e++;
    t = e >= 0 ? (uint32_t)(s >> e) : (uint32_t)(s << -e);
    r = fxl_rsqrt_norm(t);
    /* 1/|v| = r * 2^-31 * 2^-(e+30)/2: v*r >> (e/2 + 16) is Q2.30; e >= -30 */
    sh = e / 2 + 16;
    out[0] = (int32_t)fxl_rshift_round64(x * r, sh);
    out[1] = (int32_t)fxl_rshift_round64(y * r, sh);
    out[2] = (int32_t)fxl_rshift_round64(z * r, sh);
    return 1;
}

int fxl_normalize3(const int64_t v[3], int32_t out[3], fxl_ufloat *len)
{
    uint64_t m = mag64(v[0]), s;
    int32_t w[3];
    int i, sh, k, e, outsh;
    uint32_t t, r;

    if (mag64(v[1]) > m) m = mag64(v[1]);
    if (mag64(v[2]) > m) m = mag64(v[2]);
    if (m == 0) {
        out[0] = out[1] = out[2] = 0;
        if (len) { len->m = 0; len->e = 0; }
        return 0;
    }
    /* Scale so that the largest component lies in [2^29, 2^30): the sum of
     * squares then fits 62 bits and keeps at least 58 significant bits. */
    sh = fxl_clz64(m) - 34;
    for (i = 0; i < 3; i++) {
        uint64_t a = mag64(v[i]);
        a = sh >= 0 ? a << sh : a >> -sh;
        w[i] = v[i] < 0 ? -(int32_t)a : (int32_t)a;
    }
    s = (uint64_t)((int64_t)w[0] * w[0]) + (uint64_t)((int64_t)w[1] * w[1]) +
        (uint64_t)((int64_t)w[2] * w[2]);
    /* s = t * 2^e with t in [2^30, 2^32) and e even. */
    k = 64 - fxl_clz64(s);
    e = k - 32;
    if (e & 1)
        e++;
    t = (uint32_t)(s >> e);
    r = fxl_rsqrt_norm(t);
    /* 1/sqrt(s) = r * 2^-31 * 2^-(e+30)/2, so w*r >> (e/2 + 16) is Q2.30. */
    outsh = e / 2 + 16;
    for (i = 0; i < 3; i++)
        out[i] = (int32_t)fxl_rshift_round64((int64_t)w[i] * r, outsh);
    if (len) {
        /* sqrt(t/2^30) = (t/2^30) * r/2^31, Q2.30 in [2^30, 2^31). */
        uint64_t lm = ((uint64_t)t * r) >> 31;
        if (lm < ((uint64_t)1 << 30)) lm = (uint64_t)1 << 30;
        if (lm >= ((uint64_t)1 << 31)) lm = ((uint64_t)1 << 31) - 1;
        len->m = (uint32_t)lm;
        /* |w| = lm * 2^-30 * 2^((e+30)/2), |v| = |w| * 2^-sh */
        len->e = (e + 30) / 2 - 30 - sh;
    }
    return 1;
}
