/*
 * fxl_raster_xform.h - the rows of fxl_mat4_apply_point() and
 * fxl_mat4_apply() as inline functions, for fxl_raster_mat.c and the vertex
 * pass (fxl_raster_vertex.c), which applies three matrices to every vertex
 * and must not pay a call, a stack copy and a loop for each.
 *
 * The arithmetic is fxl_raster_mat.c's, bit for bit: each product of two
 * Q16.16 values is rounded to Q16.16 on its own (+2^15, arithmetic shift by
 * 16: |result| <= 2^46), the rounded products and the constant are summed
 * exactly in 64 bits (no overflow: four terms below 2^47), and the sum
 * saturates to 32 bits.
 */
#ifndef FXL_RASTER_XFORM_H
#define FXL_RASTER_XFORM_H

#include "fxl_raster_internal.h"

/* Inline where speed counts; at -Os left to the compiler (which keeps one
 * copy where inlining would grow the image). */
#ifdef __OPTIMIZE_SIZE__
#define FXLI_XF_INLINE inline
#else
#define FXLI_XF_INLINE FXLI_ALWAYS_INLINE
#endif

/* Half of a Q16.16 step when the narrowing shifts round (FXL_ROUND, as
 * fxli_rshift_round64), else 0 (they truncate). */
#define FXLI_QROUND ((uint32_t)FXL_ROUND << 15)

/* round(a b / 2^16) = (a b + 2^15) >> 16, exact (FXL_ROUND 0: a b >> 16,
 * as fxli_rshift_round64); |result| <= 2^46. The product is
 * fxli_smul_wide's: no 64-bit multiply call on armv6-m. */
static FXLI_XF_INLINE int64_t fxli_qmul_round(fxl_fixed a, fxl_fixed b)
{
    return (fxli_smul_wide(a, b) + (int64_t)FXLI_QROUND) >> 16;
}

/* fxli_sat32 with the test as two 32-bit words (the high word must be the
 * low word's sign): two instructions on Cortex-M4 instead of two 64-bit
 * compares. The same result. */
static FXLI_XF_INLINE int32_t fxli_sat32_fast(int64_t s)
{
    int32_t lo = (int32_t)(uint32_t)s, hi = (int32_t)(s >> 32);

    if (hi != (lo >> 31))
        return hi < 0 ? INT32_MIN : INT32_MAX;
    return lo;
}

/* One row of fxl_mat4_apply_point(): sat(round(m0 x) + round(m1 y) +
 * round(m2 z) + m3). (w = 1 makes fxl_mat4_apply()'s fourth product
 * round(m3 2^16) = m3 exactly, so this is also a row of fxl_mat4_apply()
 * for w = FXL_ONE.) */
static FXLI_XF_INLINE fxl_fixed fxli_row_point(const fxl_fixed m[4], fxl_fixed x,
                                                   fxl_fixed y, fxl_fixed z)
{
    return fxli_sat32_fast(fxli_qmul_round(m[0], x) + fxli_qmul_round(m[1], y) +
                           fxli_qmul_round(m[2], z) + m[3]);
}

/* fxl_mat4_apply_point(), inline. */
static FXLI_XF_INLINE void fxli_apply_point(const fxl_mat4 *m, const fxl_vec3 *p,
                                                fxl_vec3 *out)
{
    fxl_fixed x = p->x, y = p->y, z = p->z;

    out->x = fxli_row_point(m->m[0], x, y, z);
    out->y = fxli_row_point(m->m[1], x, y, z);
    out->z = fxli_row_point(m->m[2], x, y, z);
}

/* A projection whose x and y columns touch only rows 0 and 1 (m[0][1],
 * m[1][0], and m[2][0], m[2][1], m[3][0], m[3][1] zero): every matrix of
 * glFrustum, gluPerspective and glOrtho. Products with a zero entry are
 * round(0) = 0, so for it fxli_clip_frustum() gives fxl_mat4_apply()'s
 * bits with six products instead of sixteen. */
static inline int fxli_is_frustum(const fxl_mat4 *p)
{
    return (p->m[0][1] | p->m[1][0] | p->m[2][0] | p->m[2][1] | p->m[3][0] |
            p->m[3][1]) == 0;
}

/* fxl_mat4_apply(p, (e, 1)) for a matrix of fxli_is_frustum(). */
static FXLI_XF_INLINE void fxli_clip_frustum(const fxl_mat4 *p, const fxl_vec3 *e,
                                                 fxl_fixed clip[4])
{
    fxl_fixed x = e->x, y = e->y, z = e->z;
    int64_t rz0, rz1;

    /* plain 32-bit values: GCC, having just saturated them, would reuse
     * the sums' high words as their sign words and multiply 64 x 32 */
    FXL_OPAQUE(x);
    FXL_OPAQUE(y);
    FXL_OPAQUE(z);
    rz0 = fxli_qmul_round(p->m[0][2], z);
    rz1 = fxli_qmul_round(p->m[1][2], z);
    clip[0] = fxli_sat32_fast(fxli_qmul_round(p->m[0][0], x) + rz0 + p->m[0][3]);
    clip[1] = fxli_sat32_fast(fxli_qmul_round(p->m[1][1], y) + rz1 + p->m[1][3]);
    clip[2] = fxli_sat32_fast(fxli_qmul_round(p->m[2][2], z) + p->m[2][3]);
    clip[3] = fxli_sat32_fast(fxli_qmul_round(p->m[3][2], z) + p->m[3][3]);
}

/* A frustum (fxli_is_frustum) with m[0][2] = m[1][2] = 0, m[3][2] = -1.0
 * and m[3][3] = 0: gluPerspective and every symmetric glFrustum. Its
 * products with m[0][2] and m[1][2] are round(0) = 0 and the w row is
 * round(-2^16 z / 2^16) + 0 = -z exactly (either FXL_ROUND: the 2^15 is
 * below one step), so three products give fxl_mat4_apply()'s bits. */
static inline int fxli_is_persp(const fxl_mat4 *p)
{
    return fxli_is_frustum(p) && (p->m[0][2] | p->m[1][2] | p->m[3][3]) == 0 &&
           p->m[3][2] == -FXL_ONE;
}

/* fxl_mat4_apply(p, (e, 1)) for any p: four rows of fxli_row_point()
 * (left to the compiler to inline: projections are frustums). */
static inline void fxli_clip_any(const fxl_mat4 *p, const fxl_vec3 *e,
                                             fxl_fixed clip[4])
{
    fxl_fixed x = e->x, y = e->y, z = e->z;

    FXL_OPAQUE(x); /* as in fxli_clip_frustum */
    FXL_OPAQUE(y);
    FXL_OPAQUE(z);
    clip[0] = fxli_row_point(p->m[0], x, y, z);
    clip[1] = fxli_row_point(p->m[1], x, y, z);
    clip[2] = fxli_row_point(p->m[2], x, y, z);
    clip[3] = fxli_row_point(p->m[3], x, y, z);
}

/* ---- rows of small entries (the vertex pass) ------------------------------
 * With every entry a row multiplies within +-2^30 (+-16384.0), a row's
 * three products sum below 3 2^61 < 2^63: then the sum of the rounded
 * products is taken from one 64-bit sum of the exact ones (SMLAL on
 * Cortex-M4) and the products' low halves (32-bit products). For p =
 * 2^16 Q + R (R the low 16 bits, 0 <= R < 2^16), (p + 2^15) >> 16 is Q when
 * R < 2^15 and Q + 1 otherwise: in both cases (p - R') / 2^16 with R' = R
 * taken as a signed 16-bit value (R - 2^16 when R >= 2^15). So
 * sum((p_i + 2^15) >> 16) = (sum p_i - sum R'_i) / 2^16, an exact
 * division (FXL_ROUND 0: R' = R, the floor). The same bits as
 * fxli_row_point; three instructions a product instead of seven. Without
 * FXL_MUL64 (no cheap 64-bit multiply-accumulate) these are
 * fxli_row_point. */

/* Whether rows 0..2, columns 0..2 of m are all within +-2^30. */
static inline int fxli_small3x3(const fxl_mat4 *m)
{
    int i, j;

    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            if ((uint32_t)m->m[i][j] + ((uint32_t)1 << 30) > ((uint32_t)1 << 31))
                return 0;
    return 1;
}

/* Whether the six entries fxli_clip_frustum multiplies are within +-2^30. */
static inline int fxli_small_frustum(const fxl_mat4 *p)
{
    static const unsigned char at[6][2] = {{0, 0}, {0, 2}, {1, 1}, {1, 2}, {2, 2}, {3, 2}};
    int k;

    for (k = 0; k < 6; k++)
        if ((uint32_t)p->m[at[k][0]][at[k][1]] + ((uint32_t)1 << 30) > ((uint32_t)1 << 31))
            return 0;
    return 1;
}

#if FXL_MUL64
/* R' of the product a b: its low 16 bits, signed when the shifts round */
static FXLI_XF_INLINE int32_t fxli_low16(fxl_fixed a, fxl_fixed b)
{
    uint32_t lo = (uint32_t)a * (uint32_t)b;
#if FXL_ROUND
    return (int32_t)(lo << 16) >> 16;
#else
    return (int32_t)(lo & 0xffffu);
#endif
}

/* sat((sum - low) / 2^16) with sum = c 2^16 + the exact products (below
 * 2^63 in magnitude) and low the sum of their R' */
static FXLI_XF_INLINE fxl_fixed fxli_row_finish(int64_t sum, int32_t low)
{
    return fxli_sat32_fast((sum - low) >> 16);
}
#endif

/* fxli_row_point for |m0|, |m1|, |m2| <= 2^30 */
static FXLI_XF_INLINE fxl_fixed fxli_row_small(const fxl_fixed m[4], fxl_fixed x,
                                                   fxl_fixed y, fxl_fixed z)
{
#if FXL_MUL64
    int64_t sum = (int64_t)m[3] * 65536 + (int64_t)m[0] * x + (int64_t)m[1] * y +
                  (int64_t)m[2] * z;
    int32_t low = fxli_low16(m[0], x) + fxli_low16(m[1], y) + fxli_low16(m[2], z);

    return fxli_row_finish(sum, low);
#else
    return fxli_row_point(m, x, y, z);
#endif
}

/* fxli_apply_point for a matrix of fxli_small3x3 */
static FXLI_XF_INLINE void fxli_apply_point_small(const fxl_mat4 *m, const fxl_vec3 *p,
                                                      fxl_vec3 *out)
{
    fxl_fixed x = p->x, y = p->y, z = p->z;

    out->x = fxli_row_small(m->m[0], x, y, z);
    out->y = fxli_row_small(m->m[1], x, y, z);
    out->z = fxli_row_small(m->m[2], x, y, z);
}

/* fxli_clip_frustum for a matrix of fxli_small_frustum */
static FXLI_XF_INLINE void fxli_clip_frustum_small(const fxl_mat4 *p, const fxl_vec3 *e,
                                                       fxl_fixed clip[4])
{
#if FXL_MUL64
    fxl_fixed x = e->x, y = e->y, z = e->z;

    FXL_OPAQUE(x); /* as in fxli_clip_frustum */
    FXL_OPAQUE(y);
    FXL_OPAQUE(z);
    clip[0] = fxli_row_finish((int64_t)p->m[0][3] * 65536 + (int64_t)p->m[0][0] * x +
                                  (int64_t)p->m[0][2] * z,
                              fxli_low16(p->m[0][0], x) + fxli_low16(p->m[0][2], z));
    clip[1] = fxli_row_finish((int64_t)p->m[1][3] * 65536 + (int64_t)p->m[1][1] * y +
                                  (int64_t)p->m[1][2] * z,
                              fxli_low16(p->m[1][1], y) + fxli_low16(p->m[1][2], z));
    clip[2] = fxli_row_finish((int64_t)p->m[2][3] * 65536 + (int64_t)p->m[2][2] * z,
                              fxli_low16(p->m[2][2], z));
    clip[3] = fxli_row_finish((int64_t)p->m[3][3] * 65536 + (int64_t)p->m[3][2] * z,
                              fxli_low16(p->m[3][2], z));
#else
    fxli_clip_frustum(p, e, clip);
#endif
}

/* ---- rows of prescaled words (FXL_MUL64) ---------------------------------
 * With a 64-bit multiply-accumulate (SMLAL on Cortex-M3/M4/M7, MUL and MULH
 * on RV32) a rounded product needs no low-half fix-up when both factors
 * carry 8 more bits: with M = 2^8 m and X = 2^8 x, M X = 2^16 m x, so
 *   (M X + 2^31) >> 32 = floor((2^16 m x + 2^31) / 2^32)
 *                      = floor((m x + 2^15) / 2^16) = round(m x / 2^16)
 * exactly (FXL_ROUND 0: no 2^31, the floor, as fxli_qmul_round). A row
 * keeps its running sum in the high word of one 64-bit accumulator and sets
 * the low word to 2^31 (or 0) before each product: each product's bits
 * below 2^32 are its own, and what carries into the high word is its
 * rounded value. Two instructions a product (a move, an SMLAL) instead of
 * the seven of fxli_row_small.
 * In range: entries within +-2^22 (m ~ 64.0) so that M < 2^30, each row with
 * sum |m| <= 2^22 and |c| < 2^30 (the constant), inputs within [-2^23, 2^23)
 * (+-128.0) so that |X| <= 2^31. Then |round(m x / 2^16)| <= |m| 2^7 + 1,
 * every partial sum of a row is below 2^22 2^7 + 3 + 2^30 < 2^31 in
 * magnitude (the 64-bit accumulator below 2^63: 2^31 2^32 + 2^30 2^31), no
 * int32 overflow, and the saturation of fxli_row_point changes nothing.
 * The same bits as fxli_row_point / fxli_clip_frustum. */
#if FXL_MUL64
/* 2^31 when the products round (FXL_ROUND), else 0 */
#define FXLI_PRE_ROUND ((uint32_t)FXL_ROUND << 31)

/* A matrix's rows 0..2 prescaled once a frame (the vertex pass) */
typedef struct {
    int32_t m[3][3]; /* 2^8 entry */
    int32_t c[3];    /* column 3, as it is */
} fxli_pre3x3;

/* The prescaled entries fxli_clip_frustum multiplies ([0][0], [0][2],
 * [1][1], [1][2], [2][2], [3][2]) and column 3 */
typedef struct {
    int32_t m[6];
    int32_t c[4];
} fxli_pre_frustum;

/* Whether the n entries e[] sum to at most 2^22 in magnitude and c is
 * within (-2^30, 2^30): a row of prescaled words */
static inline int fxli_pre_row_ok(const fxl_fixed *const e[3], int n, fxl_fixed c)
{
    uint32_t s = 0;
    int k;

    for (k = 0; k < n; k++) {
        uint32_t a = *e[k] < 0 ? 0u - (uint32_t)*e[k] : (uint32_t)*e[k];
        if (a > ((uint32_t)1 << 22))
            return 0; /* (and the sum below 2^32) */
        s += a;
    }
    return s <= ((uint32_t)1 << 22) && c > -((int32_t)1 << 30) && c < ((int32_t)1 << 30);
}

/* Whether rows 0..2 of m are rows of prescaled words */
static inline int fxli_pre3x3_ok(const fxl_mat4 *m)
{
    int i;

    for (i = 0; i < 3; i++) {
        const fxl_fixed *const e[3] = {&m->m[i][0], &m->m[i][1], &m->m[i][2]};
        if (!fxli_pre_row_ok(e, 3, m->m[i][3]))
            return 0;
    }
    return 1;
}

/* Whether the four rows of a frustum p (fxli_is_frustum) are */
static inline int fxli_pre_frustum_ok(const fxl_mat4 *p)
{
    const fxl_fixed *const r0[3] = {&p->m[0][0], &p->m[0][2], 0};
    const fxl_fixed *const r1[3] = {&p->m[1][1], &p->m[1][2], 0};
    const fxl_fixed *const r2[3] = {&p->m[2][2], 0, 0};
    const fxl_fixed *const r3[3] = {&p->m[3][2], 0, 0};

    return fxli_pre_row_ok(r0, 2, p->m[0][3]) && fxli_pre_row_ok(r1, 2, p->m[1][3]) &&
           fxli_pre_row_ok(r2, 1, p->m[2][3]) && fxli_pre_row_ok(r3, 1, p->m[3][3]);
}

/* 2^8 v for |v| <= 2^22 (a multiply: no left shift of a negative value) */
static inline int32_t fxli_pre_scale(fxl_fixed v)
{
    return v * 256;
}

static inline void fxli_pre_3x3_of(const fxl_mat4 *m, fxli_pre3x3 *s)
{
    int i, j;

    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++)
            s->m[i][j] = fxli_pre_scale(m->m[i][j]);
        s->c[i] = m->m[i][3];
    }
}

static inline void fxli_pre_frustum_of(const fxl_mat4 *p, fxli_pre_frustum *s)
{
    static const unsigned char at[6][2] = {{0, 0}, {0, 2}, {1, 1}, {1, 2}, {2, 2}, {3, 2}};
    int k;

    for (k = 0; k < 6; k++)
        s->m[k] = fxli_pre_scale(p->m[at[k][0]][at[k][1]]);
    for (k = 0; k < 4; k++)
        s->c[k] = p->m[k][3];
}

/* Whether x, y and z are all within [-2^23, 2^23): inputs of the
 * prescaled words */
static FXLI_XF_INLINE int fxli_pre_vec(const fxl_vec3 *p)
{
    return (((uint32_t)p->x + ((uint32_t)1 << 23)) | ((uint32_t)p->y + ((uint32_t)1 << 23)) |
            ((uint32_t)p->z + ((uint32_t)1 << 23))) < ((uint32_t)1 << 24);
}

/* The accumulator with c in its high word, the low word set to round */
static FXLI_XF_INLINE int64_t fxli_pre_start(int32_t c)
{
    return (int64_t)c * 4294967296 + (int64_t)FXLI_PRE_ROUND;
}

/* The accumulator s plus round(m x / 2^16) in its high word (M = 2^8 m,
 * X = 2^8 x), its low word set to round again */
static FXLI_XF_INLINE int64_t fxli_pre_add(int64_t s, int32_t M, int32_t X)
{
    s += (int64_t)M * X;
    /* s less its low word (s's high word times 2^32, no conversion of an
     * out-of-range unsigned value), plus round */
    return s - (int64_t)(uint32_t)s + (int64_t)FXLI_PRE_ROUND;
}

/* The high word: the row's sum */
static FXLI_XF_INLINE int32_t fxli_pre_end(int64_t s)
{
    return (int32_t)(s >> 32);
}

/* c + round(m0 x) + round(m1 y) + round(m2 z) for a row of prescaled
 * words (X, Y, Z = 2^8 x, y, z) */
static FXLI_XF_INLINE int32_t fxli_row_pre(const int32_t M[3], int32_t c, int32_t X,
                                           int32_t Y, int32_t Z)
{
    int64_t s = fxli_pre_start(c);

    s = fxli_pre_add(s, M[0], X);
    s = fxli_pre_add(s, M[1], Y);
    s += (int64_t)M[2] * Z;
    return fxli_pre_end(s);
}

/* fxli_apply_point for m of fxli_pre3x3_ok (prescaled by fxli_pre_3x3_of)
 * and p of fxli_pre_vec */
static FXLI_XF_INLINE void fxli_apply_point_pre(const fxli_pre3x3 *s, const fxl_vec3 *p,
                                                fxl_vec3 *out)
{
    int32_t X = fxli_pre_scale(p->x), Y = fxli_pre_scale(p->y), Z = fxli_pre_scale(p->z);

    out->x = fxli_row_pre(s->m[0], s->c[0], X, Y, Z);
    out->y = fxli_row_pre(s->m[1], s->c[1], X, Y, Z);
    out->z = fxli_row_pre(s->m[2], s->c[2], X, Y, Z);
}

/* One product row of a frustum: c + round(m x / 2^16) */
static FXLI_XF_INLINE int32_t fxli_row1_pre(int32_t M, int32_t c, int32_t X)
{
    return fxli_pre_end(fxli_pre_start(c) + (int64_t)M * X);
}

/* fxli_clip_frustum for p of fxli_pre_frustum_ok (fxli_pre_frustum_of)
 * and e of fxli_pre_vec */
static FXLI_XF_INLINE void fxli_clip_frustum_pre(const fxli_pre_frustum *s, const fxl_vec3 *e,
                                                 fxl_fixed clip[4])
{
    int32_t X = fxli_pre_scale(e->x), Y = fxli_pre_scale(e->y), Z = fxli_pre_scale(e->z);

    clip[0] = fxli_pre_end(fxli_pre_add(fxli_pre_start(s->c[0]), s->m[0], X) +
                           (int64_t)s->m[1] * Z);
    clip[1] = fxli_pre_end(fxli_pre_add(fxli_pre_start(s->c[1]), s->m[2], Y) +
                           (int64_t)s->m[3] * Z);
    clip[2] = fxli_row1_pre(s->m[4], s->c[2], Z);
    clip[3] = fxli_row1_pre(s->m[5], s->c[3], Z);
}

/* fxli_clip_frustum_pre for p of fxli_is_persp too (w = -z: |z| < 2^23) */
static FXLI_XF_INLINE void fxli_clip_persp_pre(const fxli_pre_frustum *s, const fxl_vec3 *e,
                                               fxl_fixed clip[4])
{
    clip[0] = fxli_row1_pre(s->m[0], s->c[0], fxli_pre_scale(e->x));
    clip[1] = fxli_row1_pre(s->m[2], s->c[1], fxli_pre_scale(e->y));
    clip[2] = fxli_row1_pre(s->m[4], s->c[2], fxli_pre_scale(e->z));
    clip[3] = -e->z;
}
#endif

/* ---- rows in 32-bit words (armv6-m) --------------------------------------
 * Without FXL_MUL64 a 64-bit product is four 16x16-bit products and a sign
 * fix-up (fxli_smul_wide), ~50 instructions on Cortex-M0+. For entries and
 * inputs of the vertex pass's usual size a row needs no 64-bit value: with
 * m = 2^16 mh + ml and x = 2^16 xh + xl (mh = m >> 16 and xh = x >> 16
 * signed, ml and xl the low 16 bits, 0..65535),
 *   m x = 2^16 (mh x + ml xh) + ml xl,
 * so round(m x / 2^16) = (m x + 2^15) >> 16 = mh x + ml xh +
 * ((ml xl + 2^15) >> 16) exactly (FXL_ROUND 0: no 2^15 -- the floor, as
 * fxli_qmul_round), where ml xl + 2^15 <= (2^16 - 1)^2 + 2^15 < 2^32 is
 * one unsigned 32-bit product. Three 32-bit multiplies a product.
 * In range: each input within [-2^24, 2^24) (+-256.0: |xh| <= 2^8,
 * |ml xh| < 2^24, |mh x| <= 2^24 |mh|) and each row with sum |mh| <= 60
 * (entries within about +-60.0 together) and |m3| < 2^30 (the constant).
 * Then every partial sum of a row is below 2^24 (sum |mh| + 3) + 3 2^16 +
 * |m3| < 2^30 + 2^30 = 2^31 in magnitude: no int32 overflow, and the
 * exact sum is in range, so the saturation of fxli_row_point changes
 * nothing. The same bits as fxli_row_point / fxli_clip_frustum. */

/* round(m x / 2^16) for |x| <= 2^24 and |m >> 16| <= 60 (above), from
 * m's halves mh = m >> 16, ml = m & 0xffff and x's, xh = x >> 16,
 * xl = x & 0xffff */
static FXLI_XF_INLINE int32_t fxli_qmul_halves(int32_t mh, int32_t ml, int32_t x, int32_t xh,
                                               uint32_t xl)
{
    return mh * x + ml * xh + (int32_t)(((uint32_t)ml * xl + FXLI_QROUND) >> 16);
}

/* A matrix's entries split once a frame (the vertex pass): on armv6-m, with
 * eight low registers, splitting every entry for every vertex cost three
 * instructions a product and the spills of the halves. The constants
 * first: on armv6-m GCC reaches a local more than about 128 bytes into
 * the frame with an address computed (three instructions more a load),
 * and the constants, one load each a row, sat last (Cortex-M0+ frame: 7 k
 * instructions). */
typedef struct {
    int32_t c[3];             /* column 3 */
    int32_t h[3][3], l[3][3]; /* rows 0..2, columns 0..2: m >> 16, m & 0xffff */
} fxli_split3x3;

typedef struct {
    int32_t c[4]; /* column 3 */
    /* the six entries fxli_clip_frustum multiplies: [0][0], [0][2],
     * [1][1], [1][2], [2][2], [3][2] */
    int32_t h[6], l[6];
} fxli_split_frustum;

static inline void fxli_split_entry(fxl_fixed m, int32_t *h, int32_t *l)
{
    *h = m >> 16;
    *l = (int32_t)((uint32_t)m & 0xffffu);
}

static inline void fxli_split_3x3(const fxl_mat4 *m, fxli_split3x3 *s)
{
    int i, j;

    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++)
            fxli_split_entry(m->m[i][j], &s->h[i][j], &s->l[i][j]);
        s->c[i] = m->m[i][3];
    }
}

static inline void fxli_split_frustum_of(const fxl_mat4 *p, fxli_split_frustum *s)
{
    static const unsigned char at[6][2] = {{0, 0}, {0, 2}, {1, 1}, {1, 2}, {2, 2}, {3, 2}};
    int k;

    for (k = 0; k < 6; k++)
        fxli_split_entry(p->m[at[k][0]][at[k][1]], &s->h[k], &s->l[k]);
    for (k = 0; k < 4; k++)
        s->c[k] = p->m[k][3];
}

/* Whether the entries e[0..n-1] have sum |e >> 16| <= 60 and c is within
 * (-2^30, 2^30): a row of the 32-bit words. */
static inline int fxli_narrow_row(const fxl_fixed *const e[3], int n, fxl_fixed c)
{
    int32_t s = 0;
    int k;

    for (k = 0; k < n; k++) {
        int32_t h = *e[k] >> 16; /* -32768..32767 */
        s += h < 0 ? -h : h;
    }
    return s <= 60 && c > -((int32_t)1 << 30) && c < ((int32_t)1 << 30);
}

/* Whether rows 0..2 of m are rows of the 32-bit words (fxli_apply_point_narrow). */
static inline int fxli_narrow3x3(const fxl_mat4 *m)
{
    int i;

    for (i = 0; i < 3; i++) {
        const fxl_fixed *const e[3] = {&m->m[i][0], &m->m[i][1], &m->m[i][2]};
        if (!fxli_narrow_row(e, 3, m->m[i][3]))
            return 0;
    }
    return 1;
}

/* A test of fewer instructions that implies fxli_narrow3x3 (for a test
 * per vector): rows 0..2, columns 0..2 of m within [-2^20, 2^20) (+-16.0:
 * sum |e >> 16| <= 3 16 <= 60) and column 3 within [-2^29, 2^29). */
static inline int fxli_narrow3x3_quick(const fxl_mat4 *m)
{
    uint32_t e = 0, c = 0;
    int i, j;

    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++)
            e |= (uint32_t)m->m[i][j] + ((uint32_t)1 << 20);
        c |= (uint32_t)m->m[i][3] + ((uint32_t)1 << 29);
    }
    return e < ((uint32_t)1 << 21) && c < ((uint32_t)1 << 30);
}

/* Whether the four rows of a frustum p (fxli_is_frustum) are rows of the
 * 32-bit words (fxli_clip_frustum_narrow). */
static inline int fxli_narrow_frustum(const fxl_mat4 *p)
{
    const fxl_fixed *const r0[3] = {&p->m[0][0], &p->m[0][2], 0};
    const fxl_fixed *const r1[3] = {&p->m[1][1], &p->m[1][2], 0};
    const fxl_fixed *const r2[3] = {&p->m[2][2], 0, 0};
    const fxl_fixed *const r3[3] = {&p->m[3][2], 0, 0};

    return fxli_narrow_row(r0, 2, p->m[0][3]) && fxli_narrow_row(r1, 2, p->m[1][3]) &&
           fxli_narrow_row(r2, 1, p->m[2][3]) && fxli_narrow_row(r3, 1, p->m[3][3]);
}

/* Whether x, y and z are all within [-2^24, 2^24): inputs of the 32-bit
 * words (a test a vertex, three adds and an OR). */
static FXLI_XF_INLINE int fxli_narrow_vec(const fxl_vec3 *p)
{
    return (((uint32_t)p->x + ((uint32_t)1 << 24)) | ((uint32_t)p->y + ((uint32_t)1 << 24)) |
            ((uint32_t)p->z + ((uint32_t)1 << 24))) < ((uint32_t)1 << 25);
}

/* fxli_apply_point for m of fxli_narrow3x3 (split by fxli_split_3x3) and
 * p of fxli_narrow_vec */
static FXLI_XF_INLINE void fxli_apply_point_split(const fxli_split3x3 *s, const fxl_vec3 *p,
                                                      fxl_vec3 *out)
{
    int32_t o0 = s->c[0], o1 = s->c[1], o2 = s->c[2], v, vh;
    uint32_t vl;

    /* a column at a time: on armv6-m (eight low registers) the three sums
     * and one input's three words are live, not all nine words */
    v = p->x;
    vh = v >> 16;
    vl = (uint32_t)v & 0xffffu;
    o0 += fxli_qmul_halves(s->h[0][0], s->l[0][0], v, vh, vl);
    o1 += fxli_qmul_halves(s->h[1][0], s->l[1][0], v, vh, vl);
    o2 += fxli_qmul_halves(s->h[2][0], s->l[2][0], v, vh, vl);
    v = p->y;
    vh = v >> 16;
    vl = (uint32_t)v & 0xffffu;
    o0 += fxli_qmul_halves(s->h[0][1], s->l[0][1], v, vh, vl);
    o1 += fxli_qmul_halves(s->h[1][1], s->l[1][1], v, vh, vl);
    o2 += fxli_qmul_halves(s->h[2][1], s->l[2][1], v, vh, vl);
    v = p->z;
    vh = v >> 16;
    vl = (uint32_t)v & 0xffffu;
    o0 += fxli_qmul_halves(s->h[0][2], s->l[0][2], v, vh, vl);
    o1 += fxli_qmul_halves(s->h[1][2], s->l[1][2], v, vh, vl);
    o2 += fxli_qmul_halves(s->h[2][2], s->l[2][2], v, vh, vl);
    out->x = o0;
    out->y = o1;
    out->z = o2;
}

/* fxli_clip_frustum for p of fxli_narrow_frustum (split by
 * fxli_split_frustum_of) and e of fxli_narrow_vec */
static FXLI_XF_INLINE void fxli_clip_frustum_split(const fxli_split_frustum *s,
                                                       const fxl_vec3 *e, fxl_fixed clip[4])
{
    int32_t x = e->x, y = e->y, z = e->z;
    int32_t xh = x >> 16, yh = y >> 16, zh = z >> 16;
    uint32_t xl = (uint32_t)x & 0xffffu, yl = (uint32_t)y & 0xffffu, zl = (uint32_t)z & 0xffffu;

    clip[0] = s->c[0] + fxli_qmul_halves(s->h[0], s->l[0], x, xh, xl) +
              fxli_qmul_halves(s->h[1], s->l[1], z, zh, zl);
    clip[1] = s->c[1] + fxli_qmul_halves(s->h[2], s->l[2], y, yh, yl) +
              fxli_qmul_halves(s->h[3], s->l[3], z, zh, zl);
    clip[2] = s->c[2] + fxli_qmul_halves(s->h[4], s->l[4], z, zh, zl);
    clip[3] = s->c[3] + fxli_qmul_halves(s->h[5], s->l[5], z, zh, zl);
}

/* fxli_clip_frustum_split for p of fxli_is_persp too (three products,
 * w = -z: |z| <= 2^24 here) */
static FXLI_XF_INLINE void fxli_clip_persp_split(const fxli_split_frustum *s,
                                                 const fxl_vec3 *e, fxl_fixed clip[4])
{
    int32_t x = e->x, y = e->y, z = e->z;

    clip[0] = s->c[0] + fxli_qmul_halves(s->h[0], s->l[0], x, x >> 16, (uint32_t)x & 0xffffu);
    clip[1] = s->c[1] + fxli_qmul_halves(s->h[2], s->l[2], y, y >> 16, (uint32_t)y & 0xffffu);
    clip[2] = s->c[2] + fxli_qmul_halves(s->h[4], s->l[4], z, z >> 16, (uint32_t)z & 0xffffu);
    clip[3] = -z;
}

/* The two above from the matrices themselves (split here) */
static inline void fxli_apply_point_narrow(const fxl_mat4 *m, const fxl_vec3 *p, fxl_vec3 *out)
{
    fxli_split3x3 s;

    fxli_split_3x3(m, &s);
    fxli_apply_point_split(&s, p, out);
}

static inline void fxli_clip_frustum_narrow(const fxl_mat4 *p, const fxl_vec3 *e,
                                            fxl_fixed clip[4])
{
    fxli_split_frustum s;

    fxli_split_frustum_of(p, &s);
    fxli_clip_frustum_split(&s, e, clip);
}

#endif
