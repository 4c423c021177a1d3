/*
 * fxl_raster_mat.c - Q16.16 4x4 matrices: product, applying to a vector,
 * and the normal matrix.
 *
 * A product of two Q16.16 entries is Q32.32 and below 2^62 in magnitude;
 * it is rounded to Q16.16 at once, so four of them sum without overflow in
 * 64 bits (each < 2^46), and the sum saturates to the Q16.16 range.
 */
#include "fxl_raster_internal.h"
#include "fxl_raster_xform.h"

void fxl_mat4_identity(fxl_mat4 *out)
{
    int i, j;

    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            out->m[i][j] = i == j ? FXL_ONE : 0;
}

void fxl_mat4_mul(fxl_mat4 *out, const fxl_mat4 *a, const fxl_mat4 *b)
{
    fxl_mat4 t;
    int i, j, k;

    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            int64_t s = 0;
            for (k = 0; k < 4; k++)
                s += fxli_qmul_round(a->m[i][k], b->m[k][j]);
            t.m[i][j] = fxli_sat32_fast(s);
        }
    *out = t;
}

void fxl_mat4_apply(const fxl_mat4 *m, const fxl_vec4 *v, fxl_vec4 *out)
{
    fxl_fixed x = v->x, y = v->y, z = v->z, w = v->w, res[4];
    int i;

    for (i = 0; i < 4; i++)
        res[i] = fxli_sat32_fast(fxli_qmul_round(m->m[i][0], x) +
                                 fxli_qmul_round(m->m[i][1], y) +
                                 fxli_qmul_round(m->m[i][2], z) +
                                 fxli_qmul_round(m->m[i][3], w));
    out->x = res[0];
    out->y = res[1];
    out->z = res[2];
    out->w = res[3];
}

void fxl_mat4_apply_point(const fxl_mat4 *m, const fxl_vec3 *p,
                          fxl_vec3 *out)
{
    fxl_fixed x = p->x, y = p->y, z = p->z, res[3];
    int i;

    for (i = 0; i < 3; i++)
        res[i] = fxli_row_point(m->m[i], x, y, z); /* fxl_raster_xform.h */
    out->x = res[0];
    out->y = res[1];
    out->z = res[2];
}

void fxl_mat4_normal_matrix(const fxl_mat4 *m, fxl_mat4 *out)
{
    int64_t a[3][3], c[3][3], maxv = 0, det, rowmax = 0;
    int i, j, sh = 0;

    /* Entries below 2^24 so that the 2x2 minors fit easily in 64 bits;
     * only matrices with an entry beyond 256.0 lose low bits here. */
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            if (fxli_abs64(m->m[i][j]) > maxv)
                maxv = fxli_abs64(m->m[i][j]);
    while ((maxv >> sh) >= ((int64_t)1 << 24))
        sh++;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            a[i][j] = (int64_t)m->m[i][j] >> sh;

    /* cofactors: C[i][j] = (-1)^(i+j) minor(i, j); below 2^49 */
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            int r0 = i == 0 ? 1 : 0, r1 = i == 2 ? 1 : 2;
            int c0 = j == 0 ? 1 : 0, c1 = j == 2 ? 1 : 2;
            c[i][j] = a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0];
            if ((i + j) & 1)
                c[i][j] = -c[i][j];
        }
    /* Scale the cofactors below 2^30 (the direction is all that counts),
     * then take det's sign from them: det = sum a[0][j] C[0][j]. */
    maxv = 0;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            if (fxli_abs64(c[i][j]) > maxv)
                maxv = fxli_abs64(c[i][j]);
    fxl_mat4_identity(out);
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            out->m[i][j] = 0;
    if (maxv == 0)
        return;
    sh = 0;
    while ((maxv >> sh) >= ((int64_t)1 << 30))
        sh++;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            c[i][j] >>= sh;
    det = a[0][0] * c[0][0] + a[0][1] * c[0][1] + a[0][2] * c[0][2];
    if (det == 0)
        return;
    /* Each row's absolute sum at most 1.0 (65536) by a power of two; C is
     * cofactor = det * inverse, so transposing gives det * inverse
     * transpose: out[i][j] = C[i][j] is already the transposed inverse
     * (the adjugate is C^T, the inverse transpose is C / det). */
    for (i = 0; i < 3; i++) {
        int64_t s = fxli_abs64(c[i][0]) + fxli_abs64(c[i][1]) + fxli_abs64(c[i][2]);
        if (s > rowmax)
            rowmax = s;
    }
    sh = 0;
    while ((rowmax >> sh) > 65536)
        sh++;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            int64_t v = c[i][j] >> sh;
            if (sh == 0) {
                /* small cofactors (a tiny scale): grow them, still with
                 * row sums <= 1.0 */
                int64_t s = rowmax;
                v = c[i][j];
                while (s <= 32768 && s > 0) {
                    s *= 2;
                    v *= 2;
                }
            }
            out->m[i][j] = (fxl_fixed)(det < 0 ? -v : v);
        }
}
