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
 * (fxl_raster_div.h): a point's two weights share one reciprocal of their
 * denominator (Moller and Granlund's division by a precomputed inverse),
 * and fxli_divlu's two 32-bit divides are the core's, or reciprocal
 * digits where it has none (FXLI_DIVLU_RECIP); when the three w are
 * equal the perspective weights are the screen weights and no divide is
 * needed. Per-pixel shading has rows (fxli_lit_rows) and a span loop of
 * its own (lit_span): the generic span's points and steps, so the same
 * varyings at every pixel
 * (tests/unit/test_lit.c checks them against the spans of before), with
 * the vertex colours only when the mesh has them, 32-bit products when
 * every varying is below 2^29, and each visible pixel's varyings formed
 * in its batch entry. In a small bounding box (g32) the span start's weights come from
 * the edge values times a per-triangle reciprocal of the area (floor or
 * one less of the exact quotient), and Gouraud there (fxli_vary_g) weighs
 * the vertices by edge value times w_j w_k (proportional to 1 / w_i) with
 * Q15 weights from two 32-bit divides.
 */
#include "fxl_format.h"
#include "fxl_raster_div.h"

#define Q30 FXL_Q30

/* Complete unrolling of the loops over a per-pixel span's varyings (their
 * count a constant in vary_mix's callers), where the compiler has
 * the pragma and does not optimise for size. */
#if (defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 8)) && \
    !defined(__OPTIMIZE_SIZE__)
#define UNROLL_NV _Pragma("GCC unroll 9")
#else
#define UNROLL_NV
#endif

static int64_t clamp_q30(int64_t v)
{
    return v < 0 ? 0 : v > Q30 ? Q30 : v;
}

/* fxl_raster_div.h's fxli_divlu_body (with FXLI_DIVLU_RECIP its divides
 * by a reciprocal). */
uint32_t fxli_divlu(uint32_t u1, uint32_t u0, uint32_t v)
{
    return fxli_divlu_body(u1, u0, v);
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

/* fxl_raster_div.h's fxli_seg_recip: ceil(2^16 / n) = floor(65535 / n) + 1
 * (n >= 2). */
#define R_(n) ((65535u / (n)) + 1u)
#define R4_(n) R_(n), R_(n + 1), R_(n + 2), R_(n + 3)
const uint16_t fxli_seg_recip[65] = {
    0, 0, R_(2), R_(3), R4_(4), R4_(8), R4_(12), R4_(16), R4_(20),
    R4_(24), R4_(28), R4_(32), R4_(36), R4_(40), R4_(44), R4_(48), R4_(52),
    R4_(56), R4_(60), R_(64)};
#undef R4_
#undef R_

/* fxl_raster_div.h's fxli_recip_seed: round(2^31 / m), m = 2^8 i + 2^15 +
 * 2^7 (the middle of the i-th 2^8 of [2^15, 2^16)). */
#define S_(i) ((uint16_t)((2147483648u + (256u * (i) + 32896u) / 2u) / \
                         (256u * (i) + 32896u)))
#define S8_(i) S_(i), S_(i + 1), S_(i + 2), S_(i + 3), S_(i + 4), S_(i + 5), \
               S_(i + 6), S_(i + 7)
const uint16_t fxli_recip_seed[128] = {
    S8_(0),  S8_(8),  S8_(16), S8_(24), S8_(32),  S8_(40),  S8_(48),  S8_(56),
    S8_(64), S8_(72), S8_(80), S8_(88), S8_(96), S8_(104), S8_(112), S8_(120)};
#undef S8_
#undef S_

/* fxl_raster_div.h's fxli_seg_magic and fxli_seg_shift: e = ceil(log2 n)
 * (n >= 2), m_n = ceil(2^(31 + e) / n). */
#define E_(n) ((n) <= 2 ? 1 : (n) <= 4 ? 2 : (n) <= 8 ? 3 : (n) <= 16 ? 4 : \
               (n) <= 32 ? 5 : 6)
#define M_(n) ((uint32_t)((((uint64_t)1 << (31 + E_(n))) + (n) - 1) / (n)))
#define M4_(n) M_(n), M_(n + 1), M_(n + 2), M_(n + 3)
#define H4_(n) E_(n) - 1, E_(n + 1) - 1, E_(n + 2) - 1, E_(n + 3) - 1
const uint32_t fxli_seg_magic[65] = {
    0, 0, M_(2), M_(3), M4_(4), M4_(8), M4_(12), M4_(16), M4_(20),
    M4_(24), M4_(28), M4_(32), M4_(36), M4_(40), M4_(44), M4_(48), M4_(52),
    M4_(56), M4_(60), M_(64)};
const int8_t fxli_seg_shift[65] = {
    0, -1, E_(2) - 1, E_(3) - 1, H4_(4), H4_(8), H4_(12), H4_(16), H4_(20),
    H4_(24), H4_(28), H4_(32), H4_(36), H4_(40), H4_(44), H4_(48), H4_(52),
    H4_(56), H4_(60), E_(64) - 1};
#undef H4_
#undef M4_
#undef M_
#undef E_

/* d / n for n in 2..FXL_RASTER_SEG (a shift for a full segment; where
 * the core has no divide, FXLI_VARY_RECIP, fxli_div_small: on Cortex-M4
 * its product measured no cheaper than the divide); |d| < 2^32, so the
 * quotient fits int32. */
static FXLI_ALWAYS_INLINE int32_t seg_step32(int32_t d32, int n)
{
    /* |d32| <= 2^31 - 1 */
#if FXLI_VARY_RECIP
    return n == FXL_RASTER_SEG ? d32 / FXL_RASTER_SEG : fxli_div_small(d32, n);
#else
    return n == FXL_RASTER_SEG ? d32 / FXL_RASTER_SEG : d32 / n;
#endif
}

static FXLI_ALWAYS_INLINE int32_t seg_step(int64_t d, int n)
{
    if (d >= -(int64_t)0x7fffffff && d <= (int64_t)0x7fffffff)
        return seg_step32((int32_t)d, n);
    return (int32_t)(n == FXL_RASTER_SEG ? d / FXL_RASTER_SEG : d / n);
}

/* seg_step(e - c, n) for two int32 points e, c: where the compiler has
 * __builtin_sub_overflow the difference and seg_step's range test are
 * one SUBS and its flags (the difference fits int32 and is not -2^31:
 * seg_step's 32-bit case), the 64-bit difference only for the rare
 * wide pair. The same quotient either way. */
static FXLI_ALWAYS_INLINE int32_t seg_step_of(int32_t e, int32_t c, int n)
{
#if defined(__GNUC__) && __GNUC__ >= 5 || defined(__clang__)
    int32_t d;
    if (!__builtin_sub_overflow(e, c, &d) && d != INT32_MIN)
        return seg_step32(d, n);
#endif
    return seg_step((int64_t)e - c, n);
}

/* i db for a span offset 0 <= i < 2^13 (FXL_RASTER_MAX_DIM) and a weight
 * step |db| <= 2^32 (fxl_raster_setup.c caps it): |i db| < 2^45. Without
 * FXL_MUL64 (no 32 x 32 -> 64-bit multiply: the 64-bit product is a
 * call) fxli_smul_wide when the step fits int32 (all but the capped
 * ones). The same value either way. */
static FXLI_ALWAYS_INLINE int64_t step_by(int64_t db, int i)
{
#if !FXL_MUL64
    if (db >= -(int64_t)0x7fffffff && db <= (int64_t)0x7fffffff)
        return fxli_smul_wide((int32_t)db, i);
#endif
    return (int64_t)i * db;
}

/* The perspective-correct weights l1, l2 of v[1], v[2] (Q2.30, each in
 * [0, 2^30]) at span pixel i; bs: their screen weights at the span
 * start. */
static FXLI_ALWAYS_INLINE void persp_at(const fxl_tri *t, const int64_t bs[2],
                                        int i, int32_t *l1, int32_t *l2)
{
    int64_t b1 = clamp_q30(bs[0] + step_by(t->db[0], i));
    int64_t b2 = clamp_q30(bs[1] + step_by(t->db[1], i));
    int64_t b0 = Q30 - b1 - b2;
    uint64_t p0, p1, p2, d;

    if (b0 >= 0 && t->affine) {
        /* p_k = b_k 2^30, d = 2^30: the quotients are b1, b2 */
        *l1 = (int32_t)b1;
        *l2 = (int32_t)b2;
        return;
    }
    if (b0 < 0)
        b0 = 0;
    /* b_k <= 2^30, rw_k <= 2^30: unsigned 32 x 32 products; the sum is
     * below 2^62, so d < 2^32 */
    p0 = fxli_umul_wide((uint32_t)b0, (uint32_t)t->rw[0]);
    p1 = fxli_umul_wide((uint32_t)b1, (uint32_t)t->rw[1]);
    p2 = fxli_umul_wide((uint32_t)b2, (uint32_t)t->rw[2]);
    d = (p0 + p1 + p2) >> 30;
    if (d < 1)
        d = 1;
    fxli_quot2_q30(p1, p2, (uint32_t)d, l1, l2);
}

/* l d exactly for l in [0, 2^30] and |d| < 2^32 (a difference of two
 * int32): |l d| < 2^62. Without FXL_MUL64 as l |d| by fxli_umul_wide (|d|
 * fits uint32), no 64-bit multiply call. */
static FXLI_ALWAYS_INLINE int64_t mul_l(int32_t l, int64_t d)
{
#if FXL_MUL64
    return (int64_t)l * d;
#else
    uint64_t p = fxli_umul_wide((uint32_t)l,
                                (uint32_t)(d < 0 ? -d : d));
    return d < 0 ? -(int64_t)p : (int64_t)p;
#endif
}

/* Varyings v[off .. off + n - 1] at perspective weights l1, l2 (Q2.30 in
 * [0, 2^30]): v0 + round(l1 (v1 - v0) / 2^30) + round(l2 (v2 - v0) / 2^30),
 * saturated to int32.
 * narrow: every one of them is below 2^29 in magnitude at the three
 * vertices. Then the differences fit int32 (32 x 32-bit products) and
 * the sum needs no saturation: with lambda_k = l_k / 2^30 in [0, 1] it is
 * (1 - lambda1 - lambda2) v0 + lambda1 v1 + lambda2 v2 within 1 (the two
 * roundings), at most 3 (2^29 - 1) + 1 < 2^31 in magnitude (lambda1 +
 * lambda2 may exceed 1: the quotients are clamped apart, and both are 1
 * when the denominator is clamped to 1). The same values either way. */
static FXLI_ALWAYS_INLINE void vary_mix(const fxl_tri *t, int32_t l1,
                                        int32_t l2, int off, int n,
                                        int narrow, int32_t *out)
{
    const int32_t *v0 = t->v[0]->v + off, *v1 = t->v[1]->v + off,
                  *v2 = t->v[2]->v + off;
    int k;

    if (narrow) {
        /* FXL_OPAQUE: GCC, knowing l1, l2 >= 0, would make each product
         * three multiplies instead of one SMULL */
        FXL_OPAQUE(l1);
        FXL_OPAQUE(l2);
        UNROLL_NV
        for (k = 0; k < n; k++) {
            int32_t a0 = v0[k];
            int64_t v = (int64_t)a0 + fxli_weigh_q30(l1, v1[k] - a0) +
                        fxli_weigh_q30(l2, v2[k] - a0);
            out[k] = (int32_t)v;
        }
        return;
    }
    for (k = 0; k < n; k++) {
        int64_t a0 = v0[k];
        int64_t v = a0 + fxli_rshift_round64(mul_l(l1, v1[k] - a0), 30) +
                    fxli_rshift_round64(mul_l(l2, v2[k] - a0), 30);
        out[k] = fxli_sat32(v);
    }
}

/* Varyings at span pixel i (perspective-correct); bs: the weights of v[1],
 * v[2] at the span start. t->small: below 2^16 (vary_mix's narrow). */
static void vary_at(const fxl_tri *t, const int64_t bs[2], int i, int32_t *out)
{
    int32_t l1, l2;

    persp_at(t, bs, i, &l1, &l2);
    vary_mix(t, l1, l2, t->off, t->n, t->small, out);
}

void fxli_vary_g(const fxl_tri *t, int32_t e1, int32_t e2, int32_t *out)
{
    fxli_vary_g_inline(t, e1, e2, out);
}

/* The colour of a pixel whose interpolated varyings are val (flat and
 * Gouraud; per-pixel shading: batch_flush). */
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
 * PIXEL_BATCH at a time, by fxli_shade_batch_checked (fxl_shade_batch's
 * kernel: the same bits as fxl_shade a pixel; the program checked once a
 * draw, by fxl_raster_draw, not again each batch; the
 * depth test does not depend on the colours, so lighting after it changes
 * nothing). A batch of 4 positions, normals, vertex colours and two colours
 * takes 304 bytes of stack; 8 took 288 bytes more for 1.4 % fewer
 * instructions in the per-pixel bench frame (Cortex-M4: 55.6 M, not 56.4 M;
 * measured before lit_span). A batch crosses the spans of a triangle
 * (fxli_lit_rows flushes it at the triangle's end): in that frame spans
 * are short (34,026 pixels in 8,410), and a batch a span held 2.8 pixels
 * on average. Each entry keeps its band element and screen pixel. */
#define PIXEL_BATCH 4

typedef struct {
    fxl_vec3 p[PIXEL_BATCH], n[PIXEL_BATCH];
    fxl_color vc[PIXEL_BATCH], f[PIXEL_BATCH], b[PIXEL_BATCH];
    size_t i[PIXEL_BATCH]; /* band element */
    int x[PIXEL_BATCH], y[PIXEL_BATCH];
    int count;
} pixel_batch;

/* What a per-pixel triangle's spans and their batches share: the
 * triangle's (set once, lit_begin) and the line's (lit_line_at). */
typedef struct {
    const fxl_tri_ctx *c;
    const fxl_tri *t;
    const fxli_format *f;
    int narrow;    /* lit_narrow */
    size_t row;    /* band element of the span line's column 0 */
    uint16_t *dep; /* its depth */
    int py;        /* screen line */
} lit_line;

/* Lights the batch's pixels and stores them. */
FXLI_NOINLINE static void batch_flush(const lit_line *ls, pixel_batch *pb)
{
    const fxl_tri_ctx *c = ls->c;
    const fxl_raster *r = c->r;
    int back = ls->t->back;
    const fxl_color *col = back ? pb->b : pb->f;
    void (*put)(const fxl_raster *, size_t, int, int, fxl_fixed, fxl_fixed,
                fxl_fixed) = ls->f->put;
    int j;

    /* the program checked by fxl_raster_draw, the arrays the batch's */
    fxli_shade_batch_checked(c->prog, (size_t)pb->count, pb->p, pb->n,
                             c->has_vcolor ? pb->vc : 0, pb->f, back ? pb->b : 0);
    if (ls->f->put_n)
        ls->f->put_n(r, pb->count, pb->i, pb->x, pb->y, col);
    else
        for (j = 0; j < pb->count; j++)
            put(r, pb->i[j], pb->x[j], pb->y[j], col[j].r, col[j].g,
                col[j].b);
    pb->count = 0;
}

/* Per-pixel shading's pixels x .. x + cnt - 1 of the span: the depth test
 * and update as span_pixels, each visible pixel's NV varyings (6, or 9
 * with vertex colours) in the batch. The varyings of pixel j are pt + j
 * step (pt: the segment's first point; step given when cnt >= 2): between
 * the segment's two points, so int32 throughout (see fxli_draw_span).
 * They are formed in the batch's next free entry, each pixel's from the
 * one before it (the entry just filled, or the same entry when the pixel
 * was hidden; the last entry of a batch just lit, which fxl_shade_batch
 * leaves as it was): no copy of a visible pixel's values. */
static FXLI_ALWAYS_INLINE void lit_pixels(const lit_line *ls, int x, int cnt,
                                          int64_t *zq, const int32_t *pt,
                                          const int32_t *step, const int NV,
                                          pixel_batch *pb)
{
    uint16_t *dep = ls->dep;
    int64_t zl = *zq, dzq = ls->t->dzq;
    int j = 0, q = pb->count, sq;

    pb->p[q].x = pt[0];
    pb->p[q].y = pt[1];
    pb->p[q].z = pt[2];
    pb->n[q].x = pt[3];
    pb->n[q].y = pt[4];
    pb->n[q].z = pt[5];
    if (NV > 6) {
        pb->vc[q].r = pt[6];
        pb->vc[q].g = pt[7];
        pb->vc[q].b = pt[8];
    }
    for (;;) {
        int64_t zz = zl >> 30;
        uint16_t z = (uint16_t)(zz < 0 ? 0 : zz > 65535 ? 65535 : zz);

        sq = q;
        if (z < dep[x]) {
            dep[x] = z;
            pb->i[q] = ls->row + (size_t)x;
            pb->x[q] = x;
            pb->y[q] = ls->py;
            if (++q == PIXEL_BATCH) {
                pb->count = q;
                batch_flush(ls, pb);
                q = 0;
            }
        }
        zl += dzq;
        x++;
        if (++j == cnt)
            break;
        pb->p[q].x = pb->p[sq].x + step[0];
        pb->p[q].y = pb->p[sq].y + step[1];
        pb->p[q].z = pb->p[sq].z + step[2];
        pb->n[q].x = pb->n[sq].x + step[3];
        pb->n[q].y = pb->n[sq].y + step[4];
        pb->n[q].z = pb->n[sq].z + step[5];
        if (NV > 6) {
            pb->vc[q].r = pb->vc[sq].r + step[6];
            pb->vc[q].g = pb->vc[sq].g + step[7];
            pb->vc[q].b = pb->vc[sq].b + step[8];
        }
    }
    pb->count = q;
    *zq = zl;
}

/* Whether the NV varyings of t's vertices are all below 2^29 in
 * magnitude (vary_mix's narrow): v + 2^29 in [0, 2^30) as uint32. */
static FXLI_ALWAYS_INLINE int lit_narrow(const fxl_tri *t, const int NV)
{
    const int32_t *a = t->v[0]->v, *b = t->v[1]->v, *c = t->v[2]->v;
    const uint32_t h = 0x20000000u;
    uint32_t m = 0;
    int k;

    UNROLL_NV
    for (k = 0; k < NV; k++)
        m |= ((uint32_t)a[k] + h) | ((uint32_t)b[k] + h) | ((uint32_t)c[k] + h);
    return (m >> 30) == 0;
}

/* The NV varyings at span pixel i (vary_at's values). A function of its
 * own: inlined into the span loop it cost more (register spills). */
FXLI_NOINLINE static void lit_point(const fxl_tri *t, const int64_t bs[2],
                                    int i, int narrow, const int NV,
                                    int32_t *out)
{
    int32_t l1, l2;

    persp_at(t, bs, i, &l1, &l2);
    vary_mix(t, l1, l2, 0, NV, narrow, out);
}

/* The span of per-pixel shading with NV varyings: fxli_draw_span's
 * perspective points and steps (the same varyings at every pixel), the
 * vertex colours only when the mesh has them (NV 9; without, they are 0
 * and not read: NV 6), the products in 32 bits when lit_narrow allows. */
static FXLI_ALWAYS_INLINE void lit_span(const lit_line *ls, int lo, int hi,
                                        const int NV, pixel_batch *pb)
{
    const fxl_tri *t = ls->t;
    int32_t va[FXL_RV_MAX], vb[FXL_RV_MAX], step[FXL_RV_MAX];
    int32_t *cur = va, *end = vb; /* the segment's points */
    int narrow = ls->narrow, x = lo, k;
    span_start s;

    step[6] = step[7] = step[8] = 0; /* NV 6: not used */
    start_span(t, ls->py, lo, &s);
    lit_point(t, s.bs, 0, narrow, NV, cur);
    for (;;) {
        int n = hi - x < FXL_RASTER_SEG ? hi - x : FXL_RASTER_SEG;
        int32_t *tmp;

        if (n == 0)
            break;
        lit_point(t, s.bs, x + n - lo, narrow, NV, end);
        /* the step of fxli_draw_span's invariant (n = 1: not used) */
        UNROLL_NV
        for (k = 0; k < NV; k++)
            step[k] = n >= 2 ? seg_step_of(end[k], cur[k], n) : 0;
        lit_pixels(ls, x, n, &s.zq, cur, step, NV, pb);
        x += n;
        tmp = cur;
        cur = end;
        end = tmp;
    }
    /* the span's last pixel: at its point */
    lit_pixels(ls, x, 1, &s.zq, cur, 0, NV, pb);
}

/* One copy for 6 and 9 varyings: two measured 0.5 % faster on Cortex-M4
 * (the per-pixel bench frame: 63.12 M cycles, not 63.46 M) for 5 KB more
 * code. nv is lit_nv's at every call, so that the compiler knows it is 6
 * or 9 (loaded from lit_line it did not: lit_point's unrolled loops took
 * 0.37 M more instructions on Cortex-M4). */
FXLI_NOINLINE static void lit_span_n(const lit_line *ls, int lo, int hi,
                                     int nv, pixel_batch *pb)
{
    lit_span(ls, lo, hi, nv, pb);
}

/* The varyings per-pixel shading interpolates: the eye position and
 * normal, and the vertex colour when the mesh has one. */
static FXLI_ALWAYS_INLINE int lit_nv(const fxl_tri_ctx *c)
{
    return c->has_vcolor ? 9 : 6;
}

/* The triangle's part of a per-pixel span's lit_line, and its empty
 * batch: once a triangle (fxli_lit_rows), not once a span. Not inlined:
 * inlined, it cost fxli_lit_rows' line loop registers (the per-pixel
 * frame: 89 k more instructions on Cortex-M0+). */
FXLI_NOINLINE static void lit_begin(const fxl_tri_ctx *c, const fxl_tri *t, lit_line *ls,
                      pixel_batch *pb)
{
    int k;

    ls->c = c;
    ls->t = t;
    ls->f = fxli_format_of(c->r->cfg.format);
    ls->narrow = c->has_vcolor ? lit_narrow(t, 9) : lit_narrow(t, 6);
    pb->count = 0;
    for (k = 0; k < PIXEL_BATCH; k++)
        pb->vc[k].a = FXL_ONE; /* vertex colours (nv 9): opaque */
}

/* The line's part: band line py. */
static FXLI_ALWAYS_INLINE void lit_line_at(const fxl_tri_ctx *c,
                                           lit_line *ls, int py)
{
    ls->row = (size_t)(py - c->y0) * (size_t)c->r->cfg.width;
    ls->dep = c->r->depth + ls->row;
    ls->py = py;
}

void fxli_lit_rows(const fxl_tri_ctx *c, const fxl_tri *t, int py0, int py1)
{
    fxli_walk w;
    lit_line ls;
    pixel_batch pb;
    int py, lo, hi;

    lit_begin(c, t, &ls, &pb);
    fxli_walk_init(&w, t, py0, c->r->cfg.width);
    for (py = py0; py <= py1; py++)
        if (fxli_walk_line(&w, &lo, &hi)) {
            lit_line_at(c, &ls, py);
            lit_span_n(&ls, lo, hi, lit_nv(c), &pb);
        }
    if (pb.count > 0)
        batch_flush(&ls, &pb);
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
    int x = lo, k, nv = t->n;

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
            step[k] = n >= 2 ? seg_step_of(end[k], cur[k], n) : 0;
        span_pixels(c, t, py, row, x, n > 0 ? n : 1, &s.zq, cur, step);
        if (n == 0)
            break;
        x += n;
        for (k = 0; k < nv; k++)
            cur[k] = end[k];
    }
}
