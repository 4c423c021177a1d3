/*
 * lit_ref_span.c - tests/unit/test_lit.c's reference: src/raster/
 * fxl_raster_span.c as it was before per-pixel shading had spans of its
 * own (main aee06cb), unchanged below this comment. It is compiled into
 * a copy of the library whose symbols are renamed (mk/lit.mk), so that
 * test_lit draws the same triangles with today's spans and with these
 * and compares the varyings each pixel is lit with, bit for bit.
 */
/*
 * fxl_raster_span.c - the generic span: depth test, perspective-correct
 * interpolation and each pixel's colour for any shading mode and pixel
 * format (a format's own span loops are in fxl_format_*.c), and the exact
 * divides the renderer shares.
 *
 * Interpolation. Screen-space weights b = E / A are Q2.30, computed at the
 * span start and stepped per pixel. Depth (window z) is affine in screen
 * space and is stepped exactly in a Q30-scaled 64-bit accumulator.
 * Varyings are perspective-correct: l_k = b_k r_k / sum(b_j r_j) with
 * r_k = w_min / w_k (Q2.30), evaluated at the span start and every
 * FXL_RASTER_SEG pixels, and stepped linearly between those points. The
 * 64-bit divides of these (quotients of at most 32 bits) are done exactly
 * with two 32-bit hardware divides (fxli_div64); when the three w are
 * equal the perspective weights are the screen weights and no divide is
 * needed. In a small bounding box (g32) the span start's weights come from
 * the edge values times a per-triangle reciprocal of the area (floor or
 * one less of the exact quotient), and Gouraud there (fxli_vary_g) weighs
 * the vertices by edge value times w_j w_k (proportional to 1 / w_i) with
 * Q15 weights from two 32-bit divides.
 */
#include "fxl_format.h"

#define Q30 FXL_Q30

static int64_t clamp_q30(int64_t v)
{
    return v < 0 ? 0 : v > Q30 ? Q30 : v;
}

/* (u1 2^32 + u0) / v for u1 < v (the quotient fits 32 bits): two 32-bit
 * divides by the normalised divisor's high half with correction (Knuth's
 * algorithm D, base 2^16; Hacker's Delight divlu). Exact. */
uint32_t fxli_divlu(uint32_t u1, uint32_t u0, uint32_t v)
{
    const uint32_t b = 65536u;
    uint32_t vn1, vn0, un32, un21, un10, un1, un0, q1, q0, rhat;
    int s = fxli_clz32(v);
    v <<= s;
    vn1 = v >> 16;
    vn0 = v & 0xffffu;
    un32 = s ? (u1 << s) | (u0 >> (32 - s)) : u1;
    un10 = u0 << s;
    un1 = un10 >> 16;
    un0 = un10 & 0xffffu;
    q1 = un32 / vn1;
    rhat = un32 - q1 * vn1;
    while (q1 >= b || q1 * vn0 > b * rhat + un1) {
        q1--;
        rhat += vn1;
        if (rhat >= b)
            break;
    }
    un21 = un32 * b + un1 - q1 * v;
    q0 = un21 / vn1;
    rhat = un21 - q0 * vn1;
    while (q0 >= b || q0 * vn0 > b * rhat + un0) {
        q0--;
        rhat += vn1;
        if (rhat >= b)
            break;
    }
    return q1 * b + q0;
}

int64_t fxli_div64(int64_t a, int64_t b)
{
    uint64_t u = a < 0 ? (uint64_t)0 - (uint64_t)a : (uint64_t)a;
    uint32_t q;

    if (b > (int64_t)0xffffffff || (u >> 32) >= (uint64_t)b)
        return a / b;
    if ((u >> 32) == 0)
        q = (uint32_t)u / (uint32_t)b;
    else
        q = fxli_divlu((uint32_t)(u >> 32), (uint32_t)u, (uint32_t)b);
    return a < 0 ? -(int64_t)q : (int64_t)q;
}

#define R_(n) ((65535u / (n)) + 1u)
#define R4_(n) R_(n), R_(n + 1), R_(n + 2), R_(n + 3)
const uint16_t fxli_seg_recip[65] = {
    0, 0, R_(2), R_(3), R4_(4), R4_(8), R4_(12), R4_(16), R4_(20),
    R4_(24), R4_(28), R4_(32), R4_(36), R4_(40), R4_(44), R4_(48), R4_(52),
    R4_(56), R4_(60), R_(64)};
#undef R4_
#undef R_

#define S_(i) ((uint16_t)((2147483648u + (256u * (i) + 32896u) / 2u) / \
                         (256u * (i) + 32896u)))
#define S8_(i) S_(i), S_(i + 1), S_(i + 2), S_(i + 3), S_(i + 4), S_(i + 5), \
               S_(i + 6), S_(i + 7)
const uint16_t fxli_recip_seed[128] = {
    S8_(0),  S8_(8),  S8_(16), S8_(24), S8_(32),  S8_(40),  S8_(48),  S8_(56),
    S8_(64), S8_(72), S8_(80), S8_(88), S8_(96), S8_(104), S8_(112), S8_(120)};
#undef S8_
#undef S_

/* d / n for n in 2..FXL_RASTER_SEG (a shift for a full segment); |d| <
 * 2^32, so the quotient fits int32. */
static int32_t seg_step(int64_t d, int n)
{
    if (d >= -(int64_t)0x7fffffff && d <= (int64_t)0x7fffffff) {
        int32_t d32 = (int32_t)d;
        return n == FXL_RASTER_SEG ? d32 / FXL_RASTER_SEG : d32 / n;
    }
    return (int32_t)(n == FXL_RASTER_SEG ? d / FXL_RASTER_SEG : d / n);
}

/* p / d clamped to [0, 2^30] (Q2.30), p >= 0, d >= 1: exact (a quotient
 * of 2^32 or more is clamped without dividing). */
static int64_t quot_q30(uint64_t p, uint32_t d)
{
    uint32_t q;

    if ((p >> 32) >= d)
        return Q30;
    q = (p >> 32) == 0 ? (uint32_t)p / d
                       : fxli_divlu((uint32_t)(p >> 32), (uint32_t)p, d);
    return q > (uint32_t)Q30 ? Q30 : (int64_t)q;
}

/* Varyings at span pixel i (perspective-correct); bs: the weights of v[1],
 * v[2] at the span start. */
static void vary_at(const fxl_tri *t, const int64_t bs[2], int i, int32_t *out)
{
    int64_t b1 = clamp_q30(bs[0] + (int64_t)i * t->db[0]);
    int64_t b2 = clamp_q30(bs[1] + (int64_t)i * t->db[1]);
    int64_t b0 = Q30 - b1 - b2;
    int64_t l1, l2;
    int k;

    if (b0 >= 0 && t->affine) {
        /* p_k = b_k 2^30, d = 2^30: the quotients are b1, b2 */
        l1 = b1;
        l2 = b2;
    } else {
        uint64_t p0, p1, p2, d;

        if (b0 < 0)
            b0 = 0;
        /* b_k <= 2^31, rw_k <= 2^30: unsigned 32 x 32 products; the sum
         * is below 2^62, so d < 2^32 */
        p0 = (uint64_t)(uint32_t)b0 * (uint32_t)t->rw[0];
        p1 = (uint64_t)(uint32_t)b1 * (uint32_t)t->rw[1];
        p2 = (uint64_t)(uint32_t)b2 * (uint32_t)t->rw[2];
        d = (p0 + p1 + p2) >> 30;
        if (d < 1)
            d = 1;
        l1 = quot_q30(p1, (uint32_t)d);
        l2 = quot_q30(p2, (uint32_t)d);
    }
    if (t->small) {
        /* varyings below 2^16 in magnitude: 32-bit differences, 32 x 32
         * products */
        const int32_t *v0 = t->v[0]->v, *v1 = t->v[1]->v, *v2 = t->v[2]->v;
        int32_t m1 = (int32_t)l1, m2 = (int32_t)l2;

        for (k = t->off; k < t->off + t->n; k++) {
            int32_t a0 = v0[k];
            int64_t v = a0 + fxli_rshift_round64((int64_t)m1 * (v1[k] - a0), 30) +
                        fxli_rshift_round64((int64_t)m2 * (v2[k] - a0), 30);
            out[k - t->off] = (int32_t)v;
        }
        return;
    }
    for (k = t->off; k < t->off + t->n; k++) {
        int64_t a0 = t->v[0]->v[k];
        int64_t v = a0 + fxli_rshift_round64(l1 * (t->v[1]->v[k] - a0), 30) +
                    fxli_rshift_round64(l2 * (t->v[2]->v[k] - a0), 30);
        out[k - t->off] = fxli_sat32(v);
    }
}

void fxli_vary_g(const fxl_tri *t, int32_t e1, int32_t e2, int32_t *out)
{
    fxli_vary_g_inline(t, e1, e2, out);
}

/* The colour of a pixel whose interpolated varyings are val (flat and
 * Gouraud; per-pixel shading: span_pixels_lit). */
static void shade_pixel(const fxl_tri_ctx *c, int back, const int32_t *val,
                        fxl_color *col)
{
    if (c->r->cfg.shading == FXL_SHADE_FLAT) {
        *col = c->flat[back];
    } else if (c->separate) {
        /* GL's colour sum: the interpolated primary and secondary
         * colours, each in [0, 1], added and clamped per pixel */
        int k;
        fxl_fixed *o = &col->r;
        for (k = 0; k < 3; k++) {
            fxl_fixed s = fxli_clamp01(val[k]) + fxli_clamp01(val[3 + k]);
            o[k] = s > FXL_ONE ? FXL_ONE : s;
        }
    } else {
        col->r = val[0];
        col->g = val[1];
        col->b = val[2];
    }
}

/* Where a span starts: the weights of v[1] (edge v2->v0) and v[2] (edge
 * v0->v1) at its first pixel, the depth there (Q30) and, for fxli_vary_g,
 * the edge values and their per-pixel steps. */
typedef struct {
    int64_t bs[2], zq;
    int32_t ge1, ge2, gs1, gs2;
} span_start;

static void start_span(const fxl_tri *t, int py, int lo, span_start *s)
{
    int64_t za = t->v[0]->z;
    int64_t dz1 = t->v[1]->z - za, dz2 = t->v[2]->z - za;

    s->ge1 = s->ge2 = s->gs1 = s->gs2 = 0;
    if (t->g32) {
        /* |products| < 2^30; the pixel is inside, so 0 <= e <= area < 2^31
         * (rs = 0) and the quotients are at most 2^30 */
        int32_t q1, q2;
        fxli_edges_g32(t, lo, py, &s->ge1, &s->ge2);
        q1 = fxli_weight_g32(t, s->ge1);
        q2 = fxli_weight_g32(t, s->ge2);
        s->gs1 = -16 * (int32_t)t->e[1].dy;
        s->gs2 = -16 * (int32_t)t->e[2].dy;
        s->bs[0] = q1;
        s->bs[1] = q2;
        s->zq = za * Q30 + (int64_t)q1 * (int32_t)dz1 +
                (int64_t)q2 * (int32_t)dz2;
    } else {
        int64_t X = 16 * (int64_t)lo + 8, Y = 16 * (int64_t)py + 8;
        const fxl_edge *ea = &t->e[1], *eb = &t->e[2];
        int64_t e1 = ea->dx * (Y - ea->ay) - ea->dy * (X - ea->ax);
        int64_t e2 = eb->dx * (Y - eb->ay) - eb->dy * (X - eb->ax);
        s->bs[0] = fxli_div64((e1 >> t->rs) * Q30, t->area_s);
        s->bs[1] = fxli_div64((e2 >> t->rs) * Q30, t->area_s);
        s->zq = za * Q30 + s->bs[0] * dz1 + s->bs[1] * dz2;
    }
}

/* The varyings i pixels into the span. */
static void vary_span(const fxl_tri *t, const span_start *s, int i,
                      int32_t *out)
{
    if (t->g16)
        fxli_vary_g(t, s->ge1 + i * s->gs1, s->ge2 + i * s->gs2, out);
    else
        vary_at(t, s->bs, i, out);
}

/* Per-pixel shading lights the visible pixels of a span together, up to
 * PIXEL_BATCH at a time, by fxl_shade_batch (the program's kernel: the
 * same bits as fxl_shade a pixel, the program checked once a batch; the
 * depth test does not depend on the colours, so lighting after it changes
 * nothing). A batch of 4 positions, normals, vertex colours and two colours
 * takes 304 bytes of stack; 8 took 288 bytes more for 1.4 % fewer
 * instructions in the per-pixel bench frame (Cortex-M4: 55.6 M, not 56.4 M). */
#define PIXEL_BATCH 4

typedef struct {
    fxl_vec3 p[PIXEL_BATCH], n[PIXEL_BATCH];
    fxl_color vc[PIXEL_BATCH], f[PIXEL_BATCH], b[PIXEL_BATCH];
    int x[PIXEL_BATCH];
    int count;
} pixel_batch;

/* Lights the batch's pixels and stores them (screen line py, band row
 * element `row`). */
FXLI_NOINLINE static void batch_flush(const fxl_tri_ctx *c, const fxl_tri *t, int py,
                        size_t row, pixel_batch *pb)
{
    const fxl_raster *r = c->r;
    const fxli_format *f = fxli_format_of(r->cfg.format);
    const fxl_color *col = t->back ? pb->b : pb->f;
    int j;

    if (pb->count == 0)
        return;
    (void)fxl_shade_batch(c->prog, (size_t)pb->count, pb->p, pb->n,
                          c->has_vcolor ? pb->vc : 0, pb->f,
                          t->back ? pb->b : 0);
    for (j = 0; j < pb->count; j++)
        f->put(r, row + (size_t)pb->x[j], pb->x[j], py, col[j].r, col[j].g,
               col[j].b);
    pb->count = 0;
}

/* Per-pixel shading's span_pixels: the depth test and update as there, the
 * visible pixels' varyings gathered into the batch. A visible pixel j of
 * the segment takes cur + j step, what j steps give (the sums stay in
 * int32: between the segment's two points), so hidden pixels cost no
 * varying work; cur itself is left as it was (the span replaces it by the
 * next point). */
static void span_pixels_lit(const fxl_tri_ctx *c, const fxl_tri *t, int py,
                            size_t row, int x, int cnt, int64_t *zq,
                            const int32_t *cur, const int32_t *step,
                            pixel_batch *pb)
{
    const fxl_raster *r = c->r;
    int64_t zl = *zq;
    int j;

    for (j = 0; j < cnt; j++, x++) {
        size_t i = row + (size_t)x;
        int64_t zz = zl >> 30;
        uint16_t z = (uint16_t)(zz < 0 ? 0 : zz > 65535 ? 65535 : zz);

        if (z < r->depth[i]) {
            int q = pb->count++;
            int32_t v[FXL_RV_MAX];
            int k;
            for (k = 0; k < FXL_RV_MAX; k++)
                v[k] = (int32_t)((int64_t)cur[k] + (int64_t)j * step[k]);
            r->depth[i] = z;
            pb->x[q] = x;
            pb->p[q].x = v[0];
            pb->p[q].y = v[1];
            pb->p[q].z = v[2];
            pb->n[q].x = v[3];
            pb->n[q].y = v[4];
            pb->n[q].z = v[5];
            pb->vc[q].r = v[6];
            pb->vc[q].g = v[7];
            pb->vc[q].b = v[8];
            pb->vc[q].a = FXL_ONE;
            if (pb->count == PIXEL_BATCH)
                batch_flush(c, t, py, row, pb);
        }
        zl += t->dzq;
    }
    *zq = zl;
}

/* cnt pixels from x of band element row + x on: depth test against and
 * update of *zq, colour from cur stepped by step (nv varyings). */
static void span_pixels(const fxl_tri_ctx *c, const fxl_tri *t, int py,
                        size_t row, int x, int cnt, int64_t *zq,
                        int32_t *cur, const int32_t *step)
{
    const fxl_raster *r = c->r;
    const fxli_format *f = fxli_format_of(r->cfg.format);
    int64_t zl = *zq; /* a local: put may not change it */
    int j, k;

    for (j = 0; j < cnt; j++, x++) {
        size_t i = row + (size_t)x;
        int64_t zz = zl >> 30;
        uint16_t z = (uint16_t)(zz < 0 ? 0 : zz > 65535 ? 65535 : zz);

        if (z < r->depth[i]) {
            fxl_color col;
            r->depth[i] = z;
            shade_pixel(c, t->back, cur, &col);
            f->put(r, i, x, py, col.r, col.g, col.b);
        }
        zl += t->dzq;
        for (k = 0; k < t->n; k++)
            cur[k] += step[k];
    }
    *zq = zl;
}

void fxli_draw_span(const fxl_tri_ctx *c, const fxl_tri *t, int py, int lo,
                    int hi)
{
    size_t row = (size_t)(py - c->y0) * (size_t)c->r->cfg.width;
    int32_t cur[FXL_RV_MAX], end[FXL_RV_MAX], step[FXL_RV_MAX];
    span_start s;
    pixel_batch pb;
    int x = lo, k, nv = t->n;

    pb.count = 0;
    start_span(t, py, lo, &s);
    if (nv > 0)
        vary_span(t, &s, 0, cur);
    for (;;) {
        int n = hi - x < FXL_RASTER_SEG ? hi - x : FXL_RASTER_SEG;

        if (n > 0 && nv > 0)
            vary_span(t, &s, x + n - lo, end);
        /* Invariant of the per-pixel step: cur and end are int32 (vary_at
         * saturates every perspective point), and a step is only taken
         * between two points, n >= 2 pixels apart: |step| = |end - cur| / n
         * <= (2^32 - 1) / 2 < 2^31, and cur + j step for j = 0..n lies
         * between cur and end, so `cur += step` never leaves int32. With
         * n <= 1 no step is needed (one pixel at cur, then cur = end, or
         * the span's last pixel): step 0. (Stepping past the last point
         * with the previous segment's step overflowed on saturated eye
         * coordinates.) */
        for (k = 0; k < nv; k++)
            step[k] = n >= 2 ? seg_step((int64_t)end[k] - cur[k], n) : 0;
        if (c->r->cfg.shading == FXL_SHADE_PIXEL)
            span_pixels_lit(c, t, py, row, x, n > 0 ? n : 1, &s.zq, cur,
                            step, &pb);
        else
            span_pixels(c, t, py, row, x, n > 0 ? n : 1, &s.zq, cur, step);
        if (n == 0)
            break;
        x += n;
        for (k = 0; k < nv; k++)
            cur[k] = end[k];
    }
    if (c->r->cfg.shading == FXL_SHADE_PIXEL)
        batch_flush(c, t, py, row, &pb);
}
