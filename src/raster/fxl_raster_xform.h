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

/* Half of a Q16.16 step when the narrowing shifts round (FXL_ROUND, as
 * fxli_rshift_round64), else 0 (they truncate). */
#define FXLI_QROUND ((uint32_t)FXL_ROUND << 15)

/* round(a b / 2^16) = (a b + 2^15) >> 16, exact (FXL_ROUND 0: a b >> 16,
 * as fxli_rshift_round64); |result| <= 2^46. The product is
 * fxli_smul_wide's: no 64-bit multiply call on armv6-m. */
static FXLI_ALWAYS_INLINE int64_t fxli_qmul_round(fxl_fixed a, fxl_fixed b)
{
    return (fxli_smul_wide(a, b) + (int64_t)FXLI_QROUND) >> 16;
}

/* fxli_sat32 with the test as two 32-bit words (the high word must be the
 * low word's sign): two instructions on Cortex-M4 instead of two 64-bit
 * compares. The same result. */
static FXLI_ALWAYS_INLINE int32_t fxli_sat32_fast(int64_t s)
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
static FXLI_ALWAYS_INLINE fxl_fixed fxli_row_point(const fxl_fixed m[4], fxl_fixed x,
                                                   fxl_fixed y, fxl_fixed z)
{
    return fxli_sat32_fast(fxli_qmul_round(m[0], x) + fxli_qmul_round(m[1], y) +
                           fxli_qmul_round(m[2], z) + m[3]);
}

/* fxl_mat4_apply_point(), inline. */
static FXLI_ALWAYS_INLINE void fxli_apply_point(const fxl_mat4 *m, const fxl_vec3 *p,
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
static FXLI_ALWAYS_INLINE void fxli_clip_frustum(const fxl_mat4 *p, const fxl_vec3 *e,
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

/* fxl_mat4_apply(p, (e, 1)) for any p: four rows of fxli_row_point(). */
static FXLI_ALWAYS_INLINE void fxli_clip_any(const fxl_mat4 *p, const fxl_vec3 *e,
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

#endif
