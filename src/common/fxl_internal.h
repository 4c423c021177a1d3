/*
 * fxl_internal.h - fixed-point primitives shared by the library's files.
 *
 * Internal number formats (all two's complement, held in int32/int64):
 *   Q16.16  API values: colours, positions, exponents          (fxl_fixed)
 *   Q2.30   unit vectors, dot products, powers, spot factors   (1.0 = 2^30)
 *   Q1.31   table values and reciprocal mantissas, unsigned    (1.0 = 2^31)
 *   Q32.32  colour accumulators (int64), 1.0 = 2^32
 * Right shifts of negative values are implementation-defined in C99 (not
 * undefined); fixlight requires them to be arithmetic, which every
 * supported compiler does and FXL_ASSERT_ARITH_SHIFT checks at build time.
 * Left shifts are only applied to non-negative values.
 */
#ifndef FXL_INTERNAL_H
#define FXL_INTERNAL_H

#include <stdint.h>
#include "fixlight/fixlight.h"

#define FXL_Q30_ONE ((int32_t)1 << 30)

/* Spot cone test tolerance (Q2.30): a vertex whose cosine is within 2^-20
 * of the cutoff's counts as inside, so a vertex exactly on the cone's edge is
 * lit as the exact equation says despite rounding in the unit vectors
 * (each good to ~5e-8). */
#define FXL_SPOT_EDGE_TOL 1024

typedef char fxl_assert_arith_shift[((-1) >> 1) == -1 ? 1 : -1];

/* A positive number m * 2^e (m != 0 unless the value is 0). */
typedef struct {
    uint32_t m;
    int e;
} fxl_ufloat;

extern const uint32_t fxli_log_table[(1 << FXL_POW_LOG_BITS) + 2];
extern const uint32_t fxli_exp_table[(1 << FXL_POW_EXP_BITS) + 1];
extern const uint32_t fxli_rsqrt_table[49];
extern const uint32_t fxli_recip_table[33];

/* Leading zero bits of x != 0 without a count-leading-zeros instruction:
 * two halving steps and the last eight bits' count from a byte table
 * (fxli_clz8_table, fxl_math.c: entry v = clz of the 8-bit value v,
 * v = 1..255; after the steps x >= 2^24, so v != 0). Against three steps
 * and a 4-bit count from a 32-bit constant (two bits an entry), one step
 * and its branch fewer for 256 bytes of flash: Cortex-M0+ frame
 * 8,047,133 -> 7,993,312 instructions, 10,836,489 -> 10,783,823 cycles
 * (the normalisations, the attenuation's sum, the rasteriser's divides). */
extern const uint8_t fxli_clz8_table[256];
static inline int fxli_clz32_soft(uint32_t x)
{
    int n = 0;
    if ((x >> 16) == 0) { n = 16; x <<= 16; }
    if ((x >> 24) == 0) { n += 8; x <<= 8; }
    return n + fxli_clz8_table[x >> 24];
}

/* Leading zero bits; x != 0. On armv6-m (Cortex-M0/M0+, no CLZ) and
 * RISC-V without Zbb __builtin_clz is a call of libgcc's __clzsi2 (about
 * 17 instructions, and the argument registers lost to the call): there
 * fxli_clz32_soft, inline. */
#if (defined(__GNUC__) || defined(__clang__)) && \
    (defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__) || \
     (defined(__riscv) && !defined(__riscv_zbb)))
#define FXLI_CLZ_SOFT 1 /* fxli_clz32 is fxli_clz32_soft: worth a test to skip */
#else
#define FXLI_CLZ_SOFT 0 /* one instruction (CLZ), or the portable loop */
#endif
static inline int fxli_clz32(uint32_t x)
{
#if FXLI_CLZ_SOFT
    return fxli_clz32_soft(x);
#elif defined(__GNUC__) || defined(__clang__)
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

static inline int fxli_clz64(uint64_t x)
{
    uint32_t hi = (uint32_t)(x >> 32);
    return hi ? fxli_clz32(hi) : 32 + fxli_clz32((uint32_t)x);
}

/* Bits needed for v: 0 for 0, else 64 - clz64(v). */
static inline int fxli_bitlen64(uint64_t v)
{
    return v ? 64 - fxli_clz64(v) : 0;
}

/* |v| for v > INT64_MIN. */
static inline int64_t fxli_abs64(int64_t v)
{
    return v < 0 ? -v : v;
}

/* A Q16.16 value clamped to [0, 1]. */
static inline fxl_fixed fxli_clamp01(fxl_fixed v)
{
    return v < 0 ? 0 : v > FXL_ONE ? FXL_ONE : v;
}

/* Rounded arithmetic right shift by s (0..63) of a signed 64-bit value. */
static inline int64_t fxli_rshift_round64(int64_t v, int s)
{
#if FXL_ROUND
    if (s > 0)
        v += (int64_t)1 << (s - 1);
#endif
    return v >> s;
}

/* Inlining that the build's -O level must not undo: FXLI_ALWAYS_INLINE
 * for small helpers whose pointer arguments must stay registers,
 * FXLI_NOINLINE for a function that must stay its own (its own section
 * with -ffunction-sections, or its own registers). */
#if defined(__GNUC__) || defined(__clang__)
#define FXLI_ALWAYS_INLINE inline __attribute__((always_inline))
#define FXLI_NOINLINE __attribute__((noinline))
#else
#define FXLI_ALWAYS_INLINE inline
#define FXLI_NOINLINE
#endif

/* FXLI_LIKELY(c): c != 0, with the hint that it is usually 1 (FXLI_UNLIKELY:
 * usually 0), so that the compiler lays the usual case out as the
 * fall-through (a taken branch costs 2 to 3 cycles on Cortex-M, a branch
 * not taken 1). Measure before adding one: a hint also moves GCC's
 * register choices (in the att_spot kernel, hints on the normalisation,
 * the attenuation's usual case and the spot tests each cost cycles). */
#if defined(__GNUC__) || defined(__clang__)
#define FXLI_LIKELY(c) __builtin_expect((c) != 0, 1)
#define FXLI_UNLIKELY(c) __builtin_expect((c) != 0, 0)
#else
#define FXLI_LIKELY(c) ((c) != 0)
#define FXLI_UNLIKELY(c) ((c) != 0)
#endif

/* Hides what the compiler knows of a value's range. GCC, knowing a factor
 * is non-negative, widens it as unsigned and then turns a signed 32x32->64
 * product (one SMULL) into three multiplies; this keeps it one. No effect
 * on the result. */
#if defined(__GNUC__) || defined(__clang__)
#define FXL_OPAQUE(x) __asm__("" : "+r"(x))
#else
#define FXL_OPAQUE(x) ((void)0)
#endif

/* The low 16 bits of x (the 16x16-bit pieces of the products below). On
 * armv6-m GCC (12) makes x & 0xffff two shifts (LSLS, LSRS); UXTH is one
 * instruction and leaves x intact. The same value. */
static inline uint32_t fxli_lo16(uint32_t x)
{
#if defined(__GNUC__) && !defined(__clang__) && \
    (defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__))
    uint32_t r;
    __asm__("uxth %0, %1" : "=l"(r) : "l"(x));
    return r;
#else
    return x & 0xffffu;
#endif
}

/* (a * b) >> 32 for two signed 32-bit values: the high word of the product
 * (one SMMUL on Cortex-M4/M7, MULH on RV32M). Without FXL_MUL64 it is
 * composed of 16x16-bit products, dropping the low halves' product: at most
 * 2 below the exact floor. */
static inline int32_t fxli_mulhi(int32_t a, int32_t b)
{
#if FXL_MUL64
    return (int32_t)(((int64_t)a * b) >> 32);
#else
    int32_t ah = a >> 16, bh = b >> 16;
    int32_t al = (int32_t)fxli_lo16((uint32_t)a), bl = (int32_t)fxli_lo16((uint32_t)b);
    return ah * bh + ((ah * bl) >> 16) + ((al * bh) >> 16);
#endif
}

/* The same for unsigned values. */
static inline uint32_t fxli_umulhi(uint32_t a, uint32_t b)
{
#if FXL_MUL64
    return (uint32_t)(((uint64_t)a * b) >> 32);
#else
    uint32_t ah = a >> 16, bh = b >> 16, al = fxli_lo16(a), bl = fxli_lo16(b);
    return ah * bh + ((ah * bl) >> 16) + ((al * bh) >> 16);
#endif
}

/* The exact 64-bit product of two unsigned 32-bit values. Without
 * FXL_MUL64 it is composed of four 16x16-bit products (no __aeabi_lmul
 * call on armv6-m, which has no 32x32->64 multiply), summed in 32-bit
 * words with their carries: GCC composes 64-bit sums and shifts of the
 * same products from about three times the instructions. The same bits. */
static inline uint64_t fxli_umul_wide(uint32_t a, uint32_t b)
{
#if FXL_MUL64
    return (uint64_t)a * b;
#else
    uint32_t al = a & 0xffffu, ah = a >> 16, bl = b & 0xffffu, bh = b >> 16;
    uint32_t lo = al * bl, hi = ah * bh, m1 = ah * bl, m = m1 + al * bh, t;

    if (m < m1)
        hi += 0x10000u; /* the middle sum's carry, 2^32 at 2^16 */
    hi += m >> 16;
    t = m << 16;
    lo += t;
    if (lo < t)
        hi++;
    return ((uint64_t)hi << 32) | lo;
#endif
}

/* a * b for two Q2.30 values, Q2.30 result (|a|,|b| <= 2^31). */
static inline int32_t fxli_mul_q30(int32_t a, int32_t b)
{
#if FXL_MUL64
    /* FXL_OPAQUE: a factor GCC knows is non-negative (a power, the
     * callers' second factor) would make the product three multiplies
     * instead of one SMULL */
    FXL_OPAQUE(b);
    return (int32_t)fxli_rshift_round64((int64_t)a * b, 30);
#else
    return fxli_mulhi(a, b) * 4; /* |a b| <= 2^60: the high word fits 29 bits */
#endif
}

/* Dot product of two Q2.30 3-vectors, Q2.30 (|result| <= 2^31 - 1 for unit
 * vectors; saturated otherwise). */
int32_t fxli_dot_q30(const int32_t a[3], const int32_t b[3]);

/* 1/sqrt(t / 2^30) for t in [2^30, 2^32), as Q1.31 (in (2^30, 2^31]). */
uint32_t fxli_rsqrt_norm(uint32_t t);

/* 2^31 / (m / 2^31) for m in [2^31, 2^32): 1/x as Q1.31 in (2^30, 2^31]. */
uint32_t fxli_recip_norm(uint32_t m);

/* (x, y, z) / |(x, y, z)| as Q2.30 into out, for any 32-bit components
 * (Q16.16 normals, half sums of two unit vectors): the 64-bit sum of squares
 * cannot overflow unsigned. The zero vector gives the zero vector (returns 0).
 * Error ~5e-8 per component with FXL_RSQRT_STEPS 1. */
int fxli_normalize_q16(int32_t x, int32_t y, int32_t z, int32_t out[3]);

/* v / |v| as Q2.30 into out. |v| must be < 2^62 per component. Returns 0 and
 * writes the zero vector if v is zero; else 1. When len is not NULL it gets
 * |v| in v's own units as len->m * 2^len->e with len->m in [2^30, 2^31). */
int fxli_normalize3(const int64_t v[3], int32_t out[3], fxl_ufloat *len);

/* v / |v| as Q2.30 with each component correctly rounded (the nearest
 * integer to v_i 2^30 / |v|, ties away from zero), for |v_i| <= 2^31: the
 * directions fxl_compile computes once (fxl_unit_round.c). Returns 0 and
 * the zero vector for v = 0, else 1. */
int fxli_unit_round_q30(const int64_t v[3], int32_t out[3]);

/* x^s for x in Q2.30 (clamped to [0, 1]) and s in Q16.16 (0..128), Q2.30.
 * 0^0 = 1. Exponent-independent log2/exp2 tables: no set-up, no RAM. */
int32_t fxli_pow_q30(int32_t x, fxl_fixed s);

/* A cut-off for x^s: fxli_pow_q30(x, s) (and fxli_pow_pos_inline) is 0 for
 * every x <= fxli_pow_zero_cut(s), so that a kernel can skip a power and
 * its products there. INT32_MIN for s <= 0 (x^0 = 1), else at least 0
 * (x <= 0 gives 0). Why: the power is 0 once its -s log2 x reaches 31
 * (2^-31), which its tables (relative error far below 1/32) reach when
 * the exact -s log2 x >= 32, i.e. -s ln x >= 22.18; and as
 * -ln x >= 2 (1 - x) / (1 + x) on (0, 1] (equal at 1, and the
 * difference's derivative -(1 - x)^2 / (x (1 + x)^2) <= 0), that holds
 * for x <= X0(si) = (2 si - 23) / (2 si + 23), si <= s (2 si (1 - x) /
 * (1 + x) >= 23 > 22.18). The cut-off is X0 of si = 8 floor(s / 8)
 * (s >= 128: 128), rounded down: for s = 40, 0.553 (x^40 < 2^-31 below
 * 0.584). */
int32_t fxli_pow_zero_cut(fxl_fixed s);

/* cos(deg) for deg in Q16.16 degrees, 0..90, as Q2.30 (rounded; deg <= 0
 * gives 1, deg >= 90 gives 0). */
int32_t fxli_cos_deg_q30(fxl_fixed deg);

/* sin and cos of deg_q17 / 2^17 degrees (any value: reduced exactly), each
 * in Q1.62 (1.0 = 2^62) within 2^-56 of the exact value (fxl_trig.c). */
void fxli_sincos_deg_q62(int64_t deg_q17, int64_t *s, int64_t *c);

/* fxl_shade_batch for a program with separate specular (the renderer's
 * Gouraud vertex pass, src/light/fxl_shade.c): each vertex's primary colour
 * (front, back) and secondary colour (front_sec, back_sec, alpha 0) apart,
 * each clamped to [0, 1], as GL interpolates them before adding them per
 * fragment; min(1, primary + secondary) is fxl_shade's colour. back and
 * back_sec are both given or both NULL. FXL_ERR_ENUM for a program without
 * separate specular; otherwise fxl_shade_batch's statuses. */
fxl_status fxli_shade_batch_separate(const fxl_program *prog, size_t count,
                                    const fxl_vec3 *positions, const fxl_vec3 *normals,
                                    const fxl_color *vcolors, fxl_color *front,
                                    fxl_color *front_sec, fxl_color *back,
                                    fxl_color *back_sec);

/* fxl_shade_batch without its checks, for a caller that has made them
 * (the per-pixel renderer: fxl_raster_draw checked the program once a
 * draw, and its batches' arrays are its own): prog passes
 * fxli_program_ok, normals and front are not NULL, positions not NULL
 * when the program needs them. The program's kernel, as fxl_shade_batch
 * dispatches it: the same bits. */
void fxli_shade_batch_checked(const fxl_program *prog, size_t count,
                              const fxl_vec3 *positions, const fxl_vec3 *normals,
                              const fxl_color *vcolors, fxl_color *front, fxl_color *back);

#endif
