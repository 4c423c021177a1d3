/*
 * fxl_pow_inline.h - the body of fxli_pow_q30 (fxl_pow.c) as an inline
 * function for s > 0, so that a shading kernel whose exponent is the same
 * for every vertex tests it once per batch and pays no call per vertex.
 * One code for both: the kernels' powers are fxli_pow_q30's bits.
 */
#ifndef FXL_POW_INLINE_H
#define FXL_POW_INLINE_H

#include "fxl_internal.h"

#define FXLI_POW_LOG_FB (30 - FXL_POW_LOG_BITS) /* fraction bits below a log index */
#define FXLI_POW_EXP_DS (15 - FXL_POW_EXP_BITS) /* shift of an exp table difference */

/* x^s for s > 0 (Q16.16, up to 128), x Q2.30 (clamped to [0, 1]): Q2.30 */
static inline int32_t fxli_pow_pos_inline(int32_t x, fxl_fixed s)
{
    uint32_t m, d, h, i, f, g;
    int32_t nlog;
    int64_t p;
    int k;

    if (x <= 0)
        return 0;
    if (x >= FXL_Q30_ONE)
        return FXL_Q30_ONE;

    /* x = m/2^31 * 2^-k with m in [2^30, 2^31), k in 0..29. x >= 2^29
     * (x >= 1/2) is the usual case: every power the kernels take above
     * fxli_pow_zero_cut for an exponent of 24 or more (cut-off 0.506 and
     * up), and the steep end of the others; there clz is 2, without the
     * count where it is fxli_clz32_soft (armv6-m, RV32 without Zbb: a
     * dozen instructions and branches; M0+ frame 8,054,308 -> 8,047,133
     * instructions; with CLZ the test only adds). The same k. */
    k = FXLI_CLZ_SOFT && x >= (1 << 29) ? 1 : fxli_clz32((uint32_t)x) - 1;
    m = (uint32_t)x << k;
    k--;
    d = (1u << 31) - m; /* 1 - m in Q1.31, (0, 2^30] */
    i = d >> FXLI_POW_LOG_FB;
    f = d & ((1u << FXLI_POW_LOG_FB) - 1);
    /* H by linear interpolation (signed 32x32 products throughout: one SMULL
     * each on Cortex-M) */
#if FXL_MUL64
    {
        int32_t fs = (int32_t)f;
        FXL_OPAQUE(fs); /* one SMULL (fxli_interp_q31: GCC widens f unsigned) */
        h = fxli_log_table[i] +
            (uint32_t)(int32_t)(((int64_t)(int32_t)(fxli_log_table[i + 1] - fxli_log_table[i]) *
                                 fs) >> FXLI_POW_LOG_FB);
    }
    /* -log2 x = k + d * H in Q5.26 (k <= 29: below 2^31) */
    nlog = (int32_t)((uint32_t)k << 26) + (int32_t)(((uint64_t)d * h) >> 35);
    /* -s log2 x in Q22.42 (s <= 2^23 in Q16.16: the product stays below 2^54) */
    p = (int64_t)nlog * s;
    k = (int)(p >> 42);
    if (k >= 31)
        return 0; /* below 2^-31 */
    g = (uint32_t)(p >> 10); /* the fraction, Q0.32 */
#else
    /* The same from 32-bit high words: the table step is below 2^27 and f
     * below 2^FXLI_POW_LOG_FB, so step*16 and f << (31 - FXLI_POW_LOG_FB) fit 31 bits for
     * every table size (f * 64 wrapped for FXL_POW_LOG_BITS < 5, and the
     * shift went negative above 8). */
    h = fxli_log_table[i] +
        (uint32_t)(fxli_mulhi((int32_t)(fxli_log_table[i + 1] - fxli_log_table[i]) * 16,
                             (int32_t)(f << (31 - FXLI_POW_LOG_FB))) >> 3);
    nlog = (int32_t)((uint32_t)k << 26) + (int32_t)(fxli_umulhi(d, h) >> 3);
    /* -s log2 x = nlog (Q5.26) * s*2^8 (Q8.24) >> 28, as Q10.22, from
     * 16-bit pieces (both factors are non-negative and below 2^31); the
     * fraction keeps 22 bits, 2^-16 of an exp-table step. */
    {
        uint32_t a = (uint32_t)nlog, b = (uint32_t)s << 8;
        uint32_t ah = a >> 16, al = a & 0xffffu, bh = b >> 16, bl = b & 0xffffu;
        uint32_t hi = ah * bh, mid = ah * bl + al * bh, lo = al * bl, q;
        (void)p;
        if (hi >= (31u << 18))
            return 0; /* -s log2 x >= 31: below 2^-31 */
        q = (hi << 4) + (mid >> 12) + (lo >> 28);
        k = (int)(q >> 22);
        if (k >= 31)
            return 0;
        g = q << 10; /* the fraction, Q0.32 */
    }
#endif
    i = g >> (32 - FXL_POW_EXP_BITS);
    f = (g >> (16 - FXL_POW_EXP_BITS)) & 0xffffu; /* 16 bits of position */
    /* neighbouring entries differ by less than 2^(31 - EXP_BITS): shifted
     * down to 16 bits, the difference times the 16-bit position fits a
     * 32-bit product (and keeps 2^-16 of the step) */
    h = fxli_exp_table[i] -
        ((((fxli_exp_table[i] - fxli_exp_table[i + 1]) >> FXLI_POW_EXP_DS) * f) >> (16 - FXLI_POW_EXP_DS));
    /* 2^-k * h in Q2.30, rounded */
    return (int32_t)((h + (1u << k)) >> (k + 1));
}

#endif
