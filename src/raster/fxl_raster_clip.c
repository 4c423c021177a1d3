/*
 * fxl_raster_clip.c - clipping in clip space and the viewport transform.
 *
 * A triangle that crosses the near plane is cut there (Sutherland-Hodgman)
 * into a polygon of up to 4 vertices, which the caller draws as a fan: it
 * is never dropped, and no vertex with w <= 0 is ever divided by (which
 * would wrap it to the other side of the screen). The far plane, w >= 2^-10
 * and a guard band of FXL_GUARD times the viewport on each side are clipped
 * the same way; the guard band only bounds the integer ranges of the edge
 * functions, it is invisible (it lies outside the screen).
 */
#include "fxl_raster_internal.h"
#include "fxl_raster_div.h" /* fxli_recip32, fxli_div32_recip */
#include "fxl_raster_xform.h" /* FXLI_XF_INLINE */
#include "../common/fxl_vec.h"

/* Signed distance of clip position c to plane `bit` (>= 0: inside). */
static int64_t plane_dist(const fxl_fixed c[4], unsigned bit)
{
    int64_t x = c[0], y = c[1], z = c[2], w = c[3];

    switch (bit) {
    case FXL_CLIP_NEAR:
        return z + w;
    case FXL_CLIP_FAR:
        return w - z;
    case FXL_CLIP_W:
        return w - FXL_W_MIN;
    case FXL_CLIP_LEFT:
        return x + FXL_GUARD * w;
    case FXL_CLIP_RIGHT:
        return FXL_GUARD * w - x;
    case FXL_CLIP_BOTTOM:
        return y + FXL_GUARD * w;
    default: /* FXL_CLIP_TOP */
        return FXL_GUARD * w - y;
    }
}

/* plane_dist(c, bit) < 0 for each plane, written out: every vertex of a
 * frame takes it, and the loop over plane_dist's switch cost about three
 * times the instructions (Cortex-M4: 110 a vertex). The same tests: sums
 * of two Q16.16 values times at most FXL_GUARD, exact in 64 bits (for a
 * large |w|; fxli_outcode32 does the rest in 32 bits). */
static unsigned outcode64(const fxl_fixed c[4])
{
    int64_t x = c[0], y = c[1], z = c[2], w = c[3], gw = FXL_GUARD * w;
    unsigned out = 0;

    if (z + w < 0)
        out |= FXL_CLIP_NEAR;
    if (w - z < 0)
        out |= FXL_CLIP_FAR;
    if (w < FXL_W_MIN)
        out |= FXL_CLIP_W;
    if (x + gw < 0)
        out |= FXL_CLIP_LEFT;
    if (gw - x < 0)
        out |= FXL_CLIP_RIGHT;
    if (y + gw < 0)
        out |= FXL_CLIP_BOTTOM;
    if (gw - y < 0)
        out |= FXL_CLIP_TOP;
    return out;
}

unsigned fxli_clip_outcode(const fxl_fixed c[4])
{
    unsigned o;

    /* |w| < INT32_MAX / FXL_GUARD (nearly every vertex): fxli_outcode32 */
    if (fxli_outcode32(c, &o))
        return o;
    return outcode64(c);
}

/* The point where the edge from `in` (d_in >= 0) to `out` (d_out < 0)
 * crosses the plane: t = d_in / (d_in - d_out) in Q2.30, then every
 * coordinate and varying moves by t of its difference (< 2^33, so the
 * product stays below 2^63). */
static void intersect(const fxl_cvert *in, const fxl_cvert *out, int64_t d_in,
                      int64_t d_out, int nv, fxl_cvert *res)
{
    int64_t den = d_in - d_out, t;
    int k;

    while (den >= ((int64_t)1 << 32)) {
        den >>= 1;
        d_in >>= 1;
    }
    if (den <= 0)
        den = 1;
    t = (d_in * ((int64_t)1 << 30)) / den;
    for (k = 0; k < 4; k++)
        res->clip[k] = fxli_sat32(
            in->clip[k] +
            fxli_rshift_round64(((int64_t)out->clip[k] - in->clip[k]) * t, 30));
    for (k = 0; k < nv; k++)
        res->v[k] = fxli_sat32(
            in->v[k] +
            fxli_rshift_round64(((int64_t)out->v[k] - in->v[k]) * t, 30));
}

int fxli_clip_polygon(fxl_cvert *poly, int n, unsigned planes, int nv,
                     fxl_cvert *tmp)
{
    unsigned bit;

    for (bit = 1; bit < (1u << FXL_CLIP_PLANES) && n > 0; bit <<= 1) {
        int i, m = 0;

        if (!(planes & bit))
            continue;
        for (i = 0; i < n; i++) {
            const fxl_cvert *cur = &poly[i], *nxt = &poly[(i + 1) % n];
            int64_t dc = plane_dist(cur->clip, bit);
            int64_t dn = plane_dist(nxt->clip, bit);

            if (dc >= 0)
                tmp[m++] = *cur;
            if ((dc >= 0) != (dn >= 0)) {
                if (dc >= 0)
                    intersect(cur, nxt, dc, dn, nv, &tmp[m++]);
                else
                    intersect(nxt, cur, dn, dc, nv, &tmp[m++]);
            }
        }
        for (i = 0; i < m; i++)
            poly[i] = tmp[i];
        n = m;
    }
    return n;
}

/* floor(a / b), b > 0, exactly: with 32-bit divides when b and the
 * quotient fit 32 bits, else fxli_floor_div. */
static int64_t floor_div_q(int64_t a, int64_t b)
{
    uint64_t u = a < 0 ? (uint64_t)0 - (uint64_t)a : (uint64_t)a;
    uint32_t q, b32 = (uint32_t)b;

    if (b > (int64_t)0xffffffff || (u >> 32) >= (uint64_t)b)
        return fxli_floor_div(a, b);
    q = (u >> 32) == 0 ? (uint32_t)u / b32
                       : fxli_divlu((uint32_t)(u >> 32), (uint32_t)u, b32);
    if (a >= 0)
        return q;
    /* floor(-u / b) = -ceil(u / b) */
    return -(int64_t)q - (u - (uint64_t)q * b32 != 0 ? 1 : 0);
}

/* a b exactly for any int32 a and 0 <= b <= 2^16 (the viewport's 2 hw,
 * 2 hh). Without FXL_MUL64, two 32-bit multiplies instead of
 * fxli_smul_wide's four and its sign fix-up: with a = 2^16 ah + al (ah =
 * a >> 16 in [-2^15, 2^15), al = a & 0xffff), ah b is within [-2^31, 2^31)
 * and al b below 2^32. */
static FXLI_ALWAYS_INLINE int64_t smul_u16(int32_t a, int32_t b)
{
#if FXL_MUL64
    return fxli_smul_wide(a, b);
#else
    int32_t hi = (a >> 16) * b;
    uint32_t lo = ((uint32_t)a & 0xffffu) * (uint32_t)b;

    return (int64_t)hi * 65536 + (int64_t)lo;
#endif
}

/* The viewport transform's quotients for w in [0.5, 128.0] (d = 2w in
 * [2^16, 2^24]: nearly every vertex) come from one reciprocal of 2w a
 * vertex and a multiply a quotient, corrected by the remainder: the same
 * values as the divisions (test_xform, test_xform_mul32 compare with plain
 * ones), cheaper on every core measured. Cortex-M0+ has no divide (a call
 * of about 80 instructions, and the depth's 48-bit numerator took
 * fxli_divlu's two); on Cortex-M4 a divide takes 2 to 12 cycles, four a
 * vertex with fxli_divlu's (the M4 frame: about 60 k fewer cycles of the
 * cycle model); RV32IMAC: 244 k fewer. Other w take the divisions. */

/* floor(a / d) for d in [2, 2^32) when |a| < 2^32 (the viewport's
 * numerators nearly always fit: a vertex's x, y and w of a few units in
 * Q16.16) by the 32-bit divide, else floor_div_q. */
static FXLI_ALWAYS_INLINE int64_t floor_div_d(int64_t a, uint32_t d)
{
    uint32_t u, q;

    if (a >= 0 && a <= (int64_t)0xffffffff)
        return (uint32_t)a / d;
    if (a < 0 && a >= -(int64_t)0xffffffff) {
        /* floor(-u / d) = -ceil(u / d) */
        u = (uint32_t)(-a);
        q = u / d;
        return -(int64_t)q - (u - q * d != 0 ? 1 : 0);
    }
    return floor_div_q(a, d);
}

/* floor(N / d) into *q for N = a H + w (H = 2 hw or 2 hh <= 2^16), given
 * R = fxli_recip32(d), d = 2w in [2^16, 2^24], when |N| < 2^32 (the
 * viewport's numerators nearly always: a vertex's x, y of a few units in
 * Q16.16); 0 where the caller takes floor_div_q of the 64-bit N. The
 * quotient's magnitude is below 2^32 / 2^16 = 2^16: it and the caller's
 * sum with the viewport's half size (<= 2^15) stay in 32 bits.
 *
 * Without FXL_MUL64 (Cortex-M0+: each 64-bit addition, test and negation
 * of N cost a few instructions and spilled registers) N is never formed:
 * a H = 2^16 g + f exactly with g = (a >> 16) H + (lo >> 16), f = lo mod
 * 2^16, lo = (a mod 2^16) H (smul_u16's two products; g <= (2^15 - 1)
 * 2^16 + 2^16 - 1 < 2^31, no overflow), so N = 2^16 g + s with s = f + w
 * in [0, 2^16 + 2^23). For g in [0, 2^16 - 2^8), N in [0, 2^32): u = N in
 * 32 bits. For g in (-2^16, 0), N in (-2^32, 2^24): N mod 2^32 in 32 bits,
 * and N < 0 exactly when s < -g 2^16 (below 2^32), then |N| = -(N mod
 * 2^32) mod 2^32. Every other g: 0 (the 64-bit N, where |N| may still be
 * below 2^32; floor_div_q is exact for it too). tests/unit/test_xform.c
 * (test_project_edges) takes every g boundary and N = +-(2^32 - 1),
 * +-2^32 and their neighbours. */
static FXLI_ALWAYS_INLINE int vp_floor32(int32_t a, int32_t H, int32_t w,
                                         uint32_t d, uint32_t R, int32_t *q)
{
    uint32_t m, e;
#if FXL_MUL64
    int64_t N = fxli_smul_wide(a, H) + w;

    if (N >= 0 && N <= (int64_t)0xffffffff) {
        *q = (int32_t)fxli_div32_recip((uint32_t)N, d, R, &m);
        return 1;
    }
    if (N < 0 && N >= -(int64_t)0xffffffff) {
        /* floor(-u / d) = -ceil(u / d) */
        e = fxli_div32_recip((uint32_t)(-N), d, R, &m);
        *q = -(int32_t)e - (m != 0 ? 1 : 0);
        return 1;
    }
    return 0;
#else
    uint32_t lo = ((uint32_t)a & 0xffffu) * (uint32_t)H, s, u;
    int32_t g = (a >> 16) * H + (int32_t)(lo >> 16);

    s = (lo & 0xffffu) + (uint32_t)w;
    if ((uint32_t)g < 0xff00u) {
        *q = (int32_t)fxli_div32_recip(((uint32_t)g << 16) + s, d, R, &m);
        return 1;
    }
    if (g < 0 && g > -65536) {
        u = ((uint32_t)g << 16) + s; /* N mod 2^32 */
        if (s >= (uint32_t)(-g) << 16) { /* N >= 0 */
            *q = (int32_t)fxli_div32_recip(u, d, R, &m);
            return 1;
        }
        /* floor(-u / d) = -ceil(u / d) */
        e = fxli_div32_recip(0u - u, d, R, &m);
        *q = -(int32_t)e - (m != 0 ? 1 : 0);
        return 1;
    }
    return 0;
#endif
}

/* fxli_project for w in [2^15, 2^23] (d = 2w in [2^16, 2^24]), inlined
 * into it; project_div is a call: inlined too, the two shared one
 * prologue that set up both paths' 64-bit values before the range test
 * (Cortex-M0+ frame: 358 k instructions in fxli_project, 317 k apart). */
static FXLI_ALWAYS_INLINE void project_recip(const fxl_raster *r,
                                        const fxl_fixed c[4], int32_t *x,
                                        int32_t *y, int32_t *z)
{
    int32_t w = c[3], zc = c[2], q;
    uint32_t d = 2u * (uint32_t)w, R = fxli_recip32(d), q1, q2, m, n;
    int32_t hw = r->cfg.width * 8, hh = r->cfg.height * 8, s;
    int64_t N;

    *x = vp_floor32(c[0], 2 * hw, w, d, R, &q)
             ? hw + q
             : (int32_t)(hw + floor_div_q(smul_u16(c[0], 2 * hw) + w, d));
    *y = vp_floor32(c[1], 2 * hh, w, d, R, &q)
             ? hh - q
             : (int32_t)(hh - floor_div_q(smul_u16(c[1], 2 * hh) + w, d));
    /* the depth floor((65535 n + w) / d), n = z + w: for 0 <= n < d
     * (-w <= z < w, so z + w does not overflow: w <= 2^23),
     * floor(2^16 n / d) = 2^8 q1 + q2 by two steps of long division in
     * base 2^8 (n 2^8 < d 2^8 <= 2^32, and so the remainder's), leaving
     * the remainder m; then 65535 n + w = (2^8 q1 + q2) d + s with
     * s = m + w - n in (-d, 2d) (0 <= m < d, -w <= w - n <= w): one step
     * either way. n = d: 65535 + floor(w / 2w) = 65535 */
    if (zc >= -w && zc < w) {
        n = (uint32_t)(zc + w);
        q1 = fxli_div32_recip(n << 8, d, R, &m);
        q2 = fxli_div32_recip(m << 8, d, R, &m);
        s = (int32_t)m + w - (int32_t)n;
        *z = (int32_t)(q1 * 256u + q2) + (s < 0 ? -1 : s >= (int32_t)d ? 1 : 0);
        return;
    }
    if (zc == w) {
        *z = 65535;
        return;
    }
    /* outside the near and far planes (a clipped polygon's vertex never
     * is): as project_div */
    N = floor_div_q(((int64_t)zc + w) * 65535 + w, 2 * (int64_t)w);
    *z = (int32_t)(N < 0 ? 0 : N > 65535 ? 65535 : N);
}

/* fxli_project for every other w (w <= 0 taken as 1): the divisions */
static FXLI_NOINLINE void project_div(const fxl_raster *r, const fxl_fixed c[4],
                                      int32_t *x, int32_t *y, int32_t *z)
{
    int32_t w = c[3] > 0 ? c[3] : 1;
    /* 2 w < 2^32; width, height <= 2^12: 2 hw, 2 hh <= 2^16 */
    uint32_t d = 2u * (uint32_t)w;
    int32_t hw = r->cfg.width * 8, hh = r->cfg.height * 8;
    int64_t n = (int64_t)c[2] + w, q;

    /* x/w in [-G, G] after clipping: |result| < 2^19 */
    *x = (int32_t)(hw + floor_div_d(smul_u16(c[0], 2 * hw) + w, d));
    *y = (int32_t)(hh - floor_div_d(smul_u16(c[1], 2 * hh) + w, d));
    /* window depth (z/w + 1) / 2 in 0..65535: between the near and far
     * planes (0 <= z + w <= 2 w, every vertex drawn unclipped)
     * floor((65535 n + w) / 2w) is in 0..65535 and n < 2^32, so the
     * numerator is below 2^48 and its high word below d: one divlu (or
     * the 32-bit divide), no clamp; else the exact 64-bit floor, clamped */
    if (n >= 0 && n <= (int64_t)d) {
        uint64_t u = fxli_umul_wide((uint32_t)n, 65535u) + (uint32_t)w;
        *z = (int32_t)((u >> 32) == 0
                           ? (uint32_t)u / d
                           : fxli_divlu((uint32_t)(u >> 32), (uint32_t)u, d));
        return;
    }
    q = floor_div_q(n * 65535 + w, 2 * (int64_t)w);
    *z = (int32_t)(q < 0 ? 0 : q > 65535 ? 65535 : q);
}

void fxli_project(const fxl_raster *r, const fxl_fixed c[4], int32_t *x,
                 int32_t *y, int32_t *z)
{
    if (c[3] >= ((int32_t)1 << 15) && c[3] <= ((int32_t)1 << 23))
        project_recip(r, c, x, y, z);
    else
        project_div(r, c, x, y, z);
}
