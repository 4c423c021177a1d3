/*
 * fxl_raster_span.c - one projected triangle into the band: facing and
 * culling, exact edge functions with the top-left rule, one span per line,
 * depth test, interpolation and the pixel's colour.
 *
 * Edge functions. Screen coordinates are integers in 1/16 pixel (|x| <
 * 2^19, fxl_raster_clip.c), so E(p) = dx (py - ay) - dy (px - ax) of an
 * edge a->b is exact in 64 bits (< 2^41). After orienting the triangle so
 * that its doubled area A = E_ab(c) is positive, a pixel centre is inside
 * when each E >= 0, with E == 0 only on top or left edges: adjacent
 * triangles evaluate the same integers for their shared edge with opposite
 * signs, so each pixel centre belongs to exactly one of them. A line's span
 * is solved from the three inequalities by exact floor/ceil division (three
 * divides per line, none per pixel; 32-bit when the operands fit, which is
 * nearly always: the Cortex-M3/M4/M7 and RV32IM divide in hardware).
 *
 * Interpolation. Screen-space weights b = E / A are Q2.30, computed at the
 * span start and stepped per pixel. Depth (window z) is affine in screen
 * space and is stepped exactly in a Q30-scaled 64-bit accumulator.
 * Varyings are perspective-correct: l_k = b_k r_k / sum(b_j r_j) with
 * r_k = w_min / w_k (Q2.30), evaluated at the span start and every
 * FXL_RASTER_SEG pixels, and stepped linearly between those points. The
 * 64-bit divides of these (quotients of at most 32 bits) are done exactly
 * with two 32-bit hardware divides (div64); when the three w are equal the
 * perspective weights are the screen weights and no divide is needed.
 * In a small bounding box (g32) the span start's weights come from the
 * edge values times a per-triangle reciprocal of the area (floor or one
 * less of the exact quotient), and Gouraud there (vary_g) weighs the
 * vertices by edge value times w_j w_k (proportional to 1 / w_i) with Q15
 * weights from two 32-bit divides. Gouraud RGB565 (the common firmware
 * case) has its own span loop (span_g565).
 */
#include "fxl_raster_internal.h"

#define Q30 ((int64_t)1 << 30)

typedef struct {
    int64_t dx, dy; /* b - a */
    int64_t ax, ay;
    int64_t bias;   /* 0 on a top or left edge, else 1 */
} edge;

static void edge_setup(edge *e, const fxl_svert *a, const fxl_svert *b)
{
    e->dx = (int64_t)b->x - a->x;
    e->dy = (int64_t)b->y - a->y;
    e->ax = a->x;
    e->ay = a->y;
    /* inside is E >= 0: a left edge goes up (dy < 0), a top edge is
     * horizontal going right (dy == 0, dx > 0) */
    e->bias = (e->dy < 0 || (e->dy == 0 && e->dx > 0)) ? 0 : 1;
}

static int64_t edge_eval(const edge *e, int64_t x, int64_t y)
{
    return e->dx * (y - e->ay) - e->dy * (x - e->ax);
}

static int64_t clamp_q30(int64_t v)
{
    return v < 0 ? 0 : v > Q30 ? Q30 : v;
}

/* Leading zero bits of v != 0. */
static int nlz32(uint32_t v)
{
#if defined(__GNUC__)
    return __builtin_clz(v);
#else
    int n = 0;

    if (v <= 0x0000ffffu) {
        n += 16;
        v <<= 16;
    }
    if (v <= 0x00ffffffu) {
        n += 8;
        v <<= 8;
    }
    if (v <= 0x0fffffffu) {
        n += 4;
        v <<= 4;
    }
    if (v <= 0x3fffffffu) {
        n += 2;
        v <<= 2;
    }
    if (v <= 0x7fffffffu)
        n += 1;
    return n;
#endif
}

#define divlu fxli_divlu

static int bitlen64(uint64_t v)
{
    uint32_t hi = (uint32_t)(v >> 32), lo = (uint32_t)v;

    return hi ? 64 - nlz32(hi) : lo ? 32 - nlz32(lo) : 0;
}

/* (u1 2^32 + u0) / v for u1 < v (the quotient fits 32 bits): two 32-bit
 * divides by the normalised divisor's high half with correction (Knuth's
 * algorithm D, base 2^16; Hacker's Delight divlu). Exact. */
uint32_t fxli_divlu(uint32_t u1, uint32_t u0, uint32_t v)
{
    const uint32_t b = 65536u;
    uint32_t vn1, vn0, un32, un21, un10, un1, un0, q1, q0, rhat;
    int s = nlz32(v);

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

/* a / b (truncated like C's), b > 0, exactly; 32-bit divides when b and
 * the quotient fit 32 bits, else the 64-bit divide. */
static int64_t div64(int64_t a, int64_t b)
{
    uint64_t u = a < 0 ? (uint64_t)0 - (uint64_t)a : (uint64_t)a;
    uint32_t q;

    if (b > (int64_t)0xffffffff || (u >> 32) >= (uint64_t)b)
        return a / b;
    if ((u >> 32) == 0)
        q = (uint32_t)u / (uint32_t)b;
    else
        q = divlu((uint32_t)(u >> 32), (uint32_t)u, (uint32_t)b);
    return a < 0 ? -(int64_t)q : (int64_t)q;
}

/* floor(a / b) and ceil(a / b) for 0 < b < 2^31: 32-bit when a fits. */
static int64_t floor_div_e(int64_t a, int64_t b)
{
    if (a >= -(int64_t)0x7fffffff && a <= (int64_t)0x7fffffff) {
        int32_t a32 = (int32_t)a, b32 = (int32_t)b, q = a32 / b32;
        return (a32 % b32 != 0 && a32 < 0) ? (int64_t)q - 1 : q;
    }
    return fxli_floor_div(a, b);
}

static int64_t ceil_div_e(int64_t a, int64_t b)
{
    return -floor_div_e(-a, b);
}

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

typedef struct {
    const fxl_svert *v[3];
    edge e[3];            /* v1->v2, v2->v0, v0->v1 */
    int64_t area, area_s; /* doubled area; area >> rs */
    int rs;
    int64_t db[2];        /* per-pixel steps of the weights of v[1], v[2] */
    int64_t rw[3];        /* perspective weights, Q2.30 */
    int affine;           /* all rw are 1: perspective weights = weights */
    int small;            /* every varying's magnitude is below 2^16 */
    int g32;              /* bounding box below 2^15 (1/16 pixel) each way:
                             edge functions inside it fit 32 bits */
    int64_t dzq;          /* per-pixel step of the depth, Q30 */
    int off, n;           /* varyings interpolated: v[off .. off + n - 1] */
    /* g32: edge values e (0 <= e <= area < 2^30) are scaled by 2^es so
     * that the area is in [2^29, 2^30); e 2^30 / area is then
     * (e 2^es) inva >> 31 or one less, inva = floor((2^61 - 1) / (area 2^es)) */
    uint32_t inva;
    int es;
    int g16;              /* Gouraud with small varyings (vary_g) */
    int32_t gc0[3], gd1[3], gd2[3]; /* g16: colour of v[0], v[k] - v[0] */
} tri;

/* p / d clamped to [0, 2^30] (Q2.30), p >= 0, d >= 1: exact (a quotient
 * of 2^32 or more is clamped without dividing). */
static int64_t quot_q30(uint64_t p, uint32_t d)
{
    uint32_t q;

    if ((p >> 32) >= d)
        return Q30;
    q = (p >> 32) == 0 ? (uint32_t)p / d
                       : divlu((uint32_t)(p >> 32), (uint32_t)p, d);
    return q > (uint32_t)Q30 ? Q30 : (int64_t)q;
}

/* Varyings at span pixel i (perspective-correct); bs: the weights of v[1],
 * v[2] at the span start. */
static void vary_at(const tri *t, const int64_t bs[2], int i, int32_t *out)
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

/* Gouraud colours (0..65535) at the pixel whose edge values
 * (the weights of v[1], v[2] times the area) are e1, e2: perspective-correct
 * like vary_at, l_k = e_k rw_k / sum(e_j rw_j), but in Q15 from two 32-bit
 * divides by the denominator cut to 16 bits (an error of a few 1/65536 of
 * the colour range) and 32-bit products. */
static inline void vary_g(const tri *t, int32_t e1, int32_t e2,
                          int32_t *out)
{
    uint32_t s0 = (uint32_t)((int32_t)t->area - e1 - e2) << t->es;
    uint32_t s1 = (uint32_t)e1 << t->es, s2 = (uint32_t)e2 << t->es;
    /* s_k < 2^30, rw_k <= 2^30, sum(s_k) >= 2^29 */
    uint64_t p1 = (uint64_t)s1 * (uint32_t)t->rw[1];
    uint64_t p2 = (uint64_t)s2 * (uint32_t)t->rw[2];
    uint64_t sum = (uint64_t)s0 * (uint32_t)t->rw[0] + p1 + p2;
    uint32_t d = (uint32_t)(sum >> 30), t1 = (uint32_t)(p1 >> 30),
             t2 = (uint32_t)(p2 >> 30);
    int32_t m1, m2;

    if (d >= 65536u) {
        int sh = 16 - nlz32(d); /* d >> sh in [2^15, 2^16), t_k <= d */
        d >>= sh;
        t1 >>= sh;
        t2 >>= sh;
    } else {
        /* w ratio beyond 2^14: keep 16 bits of the 64-bit values */
        int sh = bitlen64(sum) - 16;
        if (sh < 0)
            sh = 0;
        d = (uint32_t)(sum >> sh);
        t1 = (uint32_t)(p1 >> sh);
        t2 = (uint32_t)(p2 >> sh);
        if (d < 1)
            d = 1;
    }
    /* t_k <= d < 2^16: t_k 2^15 + d / 2 < 2^32 */
    m1 = (int32_t)(((t1 << 15) + (d >> 1)) / d);
    m2 = (int32_t)(((t2 << 15) + (d >> 1)) / d);
    /* m_k <= 2^15, |v_k - v_0| < 2^16: the products fit 32 bits */
    out[0] = t->gc0[0] + ((m1 * t->gd1[0] + 16384) >> 15) +
             ((m2 * t->gd2[0] + 16384) >> 15);
    out[1] = t->gc0[1] + ((m1 * t->gd1[1] + 16384) >> 15) +
             ((m2 * t->gd2[1] + 16384) >> 15);
    out[2] = t->gc0[2] + ((m1 * t->gd1[2] + 16384) >> 15) +
             ((m2 * t->gd2[2] + 16384) >> 15);
}

static void shade_pixel(const fxl_tri_ctx *c, int back, const int32_t *val,
                        fxl_color *col)
{
    const fxl_raster *r = c->r;

    if (r->cfg.shading == FXL_SHADE_FLAT) {
        *col = c->flat[back];
    } else if (r->cfg.shading == FXL_SHADE_GOURAUD) {
        if (c->separate) {
            /* GL's colour sum: the interpolated primary and secondary
             * colours, each in [0, 1], added and clamped per pixel */
            int k;
            fxl_fixed *o = &col->r;
            for (k = 0; k < 3; k++) {
                fxl_fixed p = val[k] < 0 ? 0 : val[k] > FXL_ONE ? FXL_ONE : val[k];
                fxl_fixed q = val[3 + k] < 0 ? 0
                              : val[3 + k] > FXL_ONE ? FXL_ONE
                                                     : val[3 + k];
                o[k] = p + q > FXL_ONE ? FXL_ONE : p + q;
            }
        } else {
            col->r = val[0];
            col->g = val[1];
            col->b = val[2];
        }
    } else {
        fxl_vec3 p, n;
        fxl_color vc, f, b;

        p.x = val[0];
        p.y = val[1];
        p.z = val[2];
        n.x = val[3];
        n.y = val[4];
        n.z = val[5];
        vc.r = val[6];
        vc.g = val[7];
        vc.b = val[8];
        vc.a = FXL_ONE;
        fxl_shade(c->prog, &p, &n, c->has_vcolor ? &vc : 0, &f, &b);
        *col = back ? b : f;
    }
}

/* fxl_rgb565's quantisation of one channel: c clamped to [0, 1],
 * floor(c maxv + thr) (<= maxv for thr < 1). */
static uint32_t q565(int32_t c, uint32_t maxv, uint32_t thr)
{
    uint32_t u = c < 0 ? 0u : c > FXL_ONE ? (uint32_t)FXL_ONE : (uint32_t)c;

    return (u * maxv + thr) >> 16;
}

/* The RGB565 thresholds (fxl_rgb565): rounding, then the 4x4 Bayer
 * matrix's (fxli_bayer4) rows, (m + 0.5) / 16 in Q16. */
#define T_(m) ((uint32_t)(m) * 4096u + 2048u)
static const uint32_t thr565[5][4] = {
    {32768u, 32768u, 32768u, 32768u},
    {T_(0), T_(8), T_(2), T_(10)},
    {T_(12), T_(4), T_(14), T_(6)},
    {T_(3), T_(11), T_(1), T_(9)},
    {T_(15), T_(7), T_(13), T_(5)},
};
#undef T_

/* A perspective point's colour clamped to [0, 1] (what q565 clamps to):
 * the linear steps between two clamped points stay inside. */
static void clamp3(int32_t *c)
{
    int k;

    for (k = 0; k < 3; k++)
        c[k] = c[k] < 0 ? 0 : c[k] > FXL_ONE ? FXL_ONE : c[k];
}

/* draw_span for Gouraud RGB565 with g16 (the common firmware case). Depth
 * is the same Q30 accumulator, kept as Q32 so that its high word is the
 * depth. */
static void span_g565(const fxl_tri_ctx *c, const tri *t, int py, int lo,
                      int hi)
{
    const fxl_raster *r = c->r;
    size_t row = (size_t)(py - c->y0) * (size_t)r->cfg.width;
    uint16_t *pix = (uint16_t *)r->pixels + row, *dep = r->depth + row;
    const edge *ea = &t->e[1], *eb = &t->e[2];
    int32_t X = 16 * lo + 8, Y = 16 * py + 8;
    /* edge values at the start (inside: 0 <= e <= area < 2^30) and their
     * per-pixel steps */
    int32_t e1 = (int32_t)ea->dx * (Y - (int32_t)ea->ay) -
                 (int32_t)ea->dy * (X - (int32_t)ea->ax);
    int32_t e2 = (int32_t)eb->dx * (Y - (int32_t)eb->ay) -
                 (int32_t)eb->dy * (X - (int32_t)eb->ax);
    int32_t s1 = -16 * (int32_t)ea->dy, s2 = -16 * (int32_t)eb->dy;
    int32_t q1 = (int32_t)(((uint64_t)((uint32_t)e1 << t->es) * t->inva) >> 31);
    int32_t q2 = (int32_t)(((uint64_t)((uint32_t)e2 << t->es) * t->inva) >> 31);
    int32_t za = t->v[0]->z;
    /* 0 <= zq < 2^46 (a convex combination: q1 + q2 <= 2^30) */
    uint64_t zq = ((uint64_t)((int64_t)za * Q30 + (int64_t)q1 * (t->v[1]->z - za) +
                              (int64_t)q2 * (t->v[2]->z - za)))
                  << 2;
    uint64_t dzq = (uint64_t)t->dzq << 2;
    int32_t cur[3], end[3];
    const uint32_t *thr = thr565[r->cfg.dither ? 1 + (py & 3) : 0];
    int x = lo;

    vary_g(t, e1, e2, cur);
    clamp3(cur);
    for (;;) {
        int n = hi - x < FXL_RASTER_SEG ? hi - x : FXL_RASTER_SEG, stop;
        int32_t d0 = 0, d1 = 0, d2 = 0;
        int32_t cr = cur[0], cg = cur[1], cb = cur[2];

        if (n > 0) {
            e1 += n * s1;
            e2 += n * s2;
            vary_g(t, e1, e2, end);
            clamp3(end);
            if (n == FXL_RASTER_SEG) {
                d0 = (end[0] - cr) / FXL_RASTER_SEG;
                d1 = (end[1] - cg) / FXL_RASTER_SEG;
                d2 = (end[2] - cb) / FXL_RASTER_SEG;
            } else {
                d0 = (end[0] - cr) / n;
                d1 = (end[1] - cg) / n;
                d2 = (end[2] - cb) / n;
            }
        }
        stop = x + (n > 0 ? n : 1);
        for (; x < stop; x++) {
            /* the high word: floor(zq / 2^32) (two's complement), clamped
             * as in draw_span */
            uint32_t zh = (uint32_t)(zq >> 32);
            uint32_t z = zh <= 65535u ? zh : zh >= 0x80000000u ? 0u : 65535u;

            if (z < dep[x]) {
                /* cr, cg, cb in [0, 2^16] */
                uint32_t th = thr[x & 3];
                dep[x] = (uint16_t)z;
                pix[x] = (uint16_t)(((((uint32_t)cr * 31u + th) >> 16) << 11) |
                                    ((((uint32_t)cg * 63u + th) >> 16) << 5) |
                                    (((uint32_t)cb * 31u + th) >> 16));
            }
            zq += dzq;
            cr += d0;
            cg += d1;
            cb += d2;
        }
        if (n == 0)
            break;
        cur[0] = end[0];
        cur[1] = end[1];
        cur[2] = end[2];
    }
}

static void draw_span(const fxl_tri_ctx *c, const tri *t, int back, int py,
                      int lo, int hi)
{
    const fxl_raster *r = c->r;
    size_t row = (size_t)(py - c->y0) * (size_t)r->cfg.width;
    int64_t X = 16 * (int64_t)lo + 8, Y = 16 * (int64_t)py + 8;
    int64_t e1, e2, zq, dzq, za = t->v[0]->z, bs[2];
    int64_t dz1 = t->v[1]->z - za, dz2 = t->v[2]->z - za;
    int32_t cur[FXL_RV_MAX], end[FXL_RV_MAX], step[FXL_RV_MAX];
    int x, k, nv = t->n;
    int fast565 = r->cfg.shading == FXL_SHADE_GOURAUD &&
                  r->cfg.format == FXL_PIXEL_RGB565 && !c->separate;
    const uint8_t *bay = fxli_bayer4[py & 3];
    int dither = r->cfg.dither;
    int32_t ge1 = 0, ge2 = 0, gs1 = 0, gs2 = 0; /* g16: edge values, steps */

    /* weights of v[1] (edge v2->v0) and v[2] (edge v0->v1) at the start */
    if (t->g32) {
        /* |products| < 2^30; the pixel is inside, so 0 <= e <= area < 2^31
         * (rs = 0) and the quotients are at most 2^30 */
        const edge *ea = &t->e[1], *eb = &t->e[2];
        int32_t X32 = 16 * lo + 8, Y32 = 16 * py + 8;
        uint32_t u1 = (uint32_t)((int32_t)ea->dx * (Y32 - (int32_t)ea->ay) -
                                 (int32_t)ea->dy * (X32 - (int32_t)ea->ax));
        uint32_t u2 = (uint32_t)((int32_t)eb->dx * (Y32 - (int32_t)eb->ay) -
                                 (int32_t)eb->dy * (X32 - (int32_t)eb->ax));
        /* floor(u 2^30 / A) or one less (the reciprocal's truncation
         * costs below (u 2^es) 2 / 2^31 < 1) */
        int32_t q1 = (int32_t)(((uint64_t)(u1 << t->es) * t->inva) >> 31);
        int32_t q2 = (int32_t)(((uint64_t)(u2 << t->es) * t->inva) >> 31);

        ge1 = (int32_t)u1;
        ge2 = (int32_t)u2;
        gs1 = -16 * (int32_t)ea->dy;
        gs2 = -16 * (int32_t)eb->dy;
        bs[0] = q1;
        bs[1] = q2;
        zq = za * Q30 + (int64_t)q1 * (int32_t)dz1 + (int64_t)q2 * (int32_t)dz2;
    } else {
        e1 = edge_eval(&t->e[1], X, Y);
        e2 = edge_eval(&t->e[2], X, Y);
        bs[0] = div64((e1 >> t->rs) * Q30, t->area_s);
        bs[1] = div64((e2 >> t->rs) * Q30, t->area_s);
        zq = za * Q30 + bs[0] * dz1 + bs[1] * dz2;
    }
    dzq = t->dzq;

    if (nv > 0) {
        if (t->g16)
            vary_g(t, ge1, ge2, cur);
        else
            vary_at(t, bs, 0, cur);
    }
    x = lo;
    for (;;) {
        int n = hi - x < FXL_RASTER_SEG ? hi - x : FXL_RASTER_SEG, j, cnt;

        if (n > 0 && nv > 0) {
            if (t->g16)
                vary_g(t, ge1 + (x + n - lo) * gs1, ge2 + (x + n - lo) * gs2,
                       end);
            else
                vary_at(t, bs, x + n - lo, end);
        }
        /* Invariant of the per-pixel step: cur and end are int32 (vary_at
         * saturates every perspective point), and a step is only taken
         * between two points, n >= 2 pixels apart: |step| = |end - cur| / n
         * <= (2^32 - 1) / 2 < 2^31, and cur + j step for j = 0..n lies
         * between cur and end, so `cur += step` never leaves int32. With
         * n <= 1 no step is needed (one pixel at cur, then cur = end, or
         * the span's last pixel): step 0. Stepping past the last point
         * with the previous segment's step overflowed on saturated eye
         * coordinates (issue 16, item 3). */
        for (k = 0; k < nv; k++)
            step[k] = n >= 2 ? seg_step((int64_t)end[k] - cur[k], n) : 0;
        cnt = n > 0 ? n : 1;
        if (fast565) {
            uint16_t *pix = (uint16_t *)r->pixels;
            uint16_t *dep = r->depth;
            int32_t cr = cur[0], cg = cur[1], cb = cur[2];

            for (j = 0; j < cnt; j++, x++) {
                size_t i = row + (size_t)x;
                int64_t zz = zq >> 30;
                uint16_t z = (uint16_t)(zz < 0 ? 0 : zz > 65535 ? 65535 : zz);

                if (z < dep[i]) {
                    uint32_t thr = dither ? (uint32_t)bay[x & 3] * 4096u + 2048u
                                          : (uint32_t)FXL_HALF;
                    dep[i] = z;
                    pix[i] = (uint16_t)((q565(cr, 31, thr) << 11) |
                                        (q565(cg, 63, thr) << 5) |
                                        q565(cb, 31, thr));
                }
                zq += dzq;
                cr += step[0];
                cg += step[1];
                cb += step[2];
            }
        } else {
            for (j = 0; j < cnt; j++, x++) {
                size_t i = row + (size_t)x;
                int64_t zz = zq >> 30;
                uint16_t z = (uint16_t)(zz < 0 ? 0 : zz > 65535 ? 65535 : zz);

                if (z < r->depth[i]) {
                    fxl_color col;
                    r->depth[i] = z;
                    shade_pixel(c, back, cur, &col);
                    fxli_put_pixel(r, i, x, py, col.r, col.g, col.b);
                }
                zq += dzq;
                for (k = 0; k < nv; k++)
                    cur[k] += step[k];
            }
        }
        if (n == 0)
            break;
        for (k = 0; k < nv; k++)
            cur[k] = end[k];
    }
}

void fxli_raster_triangle(const fxl_tri_ctx *c, const fxl_svert *a,
                         const fxl_svert *b, const fxl_svert *cc)
{
    const fxl_raster *r = c->r;
    const edge *e;
    tri t;
    int back, py, py0, py1, k;
    int64_t ymin, ymax, wmin;
    int nonneg = 1;

    t.area = ((int64_t)b->x - a->x) * ((int64_t)cc->y - a->y) -
             ((int64_t)b->y - a->y) * ((int64_t)cc->x - a->x);
    if (t.area == 0)
        return; /* degenerate: no pixel centre is strictly inside */
    /* y grows downwards on screen, so GL's counter-clockwise front face
     * has a negative area here */
    back = t.area > 0;
    if (back && r->cfg.cull)
        return;
    t.v[0] = a;
    if (back) {
        t.v[1] = b;
        t.v[2] = cc;
    } else {
        t.v[1] = cc;
        t.v[2] = b;
        t.area = -t.area;
    }

    ymin = ymax = t.v[0]->y;
    for (k = 1; k < 3; k++) {
        if (t.v[k]->y < ymin)
            ymin = t.v[k]->y;
        if (t.v[k]->y > ymax)
            ymax = t.v[k]->y;
    }
    /* ceil((ymin - 8) / 16), floor((ymax - 8) / 16) (arithmetic shifts) */
    py0 = (int)((ymin - 8 + 15) >> 4);
    py1 = (int)((ymax - 8) >> 4);
    if (py0 < c->y0)
        py0 = c->y0;
    if (py1 > c->y1)
        py1 = c->y1;
    if (py0 > py1)
        return;

    {
        int64_t xmin = t.v[0]->x, xmax = xmin;
        for (k = 1; k < 3; k++) {
            if (t.v[k]->x < xmin)
                xmin = t.v[k]->x;
            if (t.v[k]->x > xmax)
                xmax = t.v[k]->x;
        }
        t.g32 = xmax - xmin < 32768 && ymax - ymin < 32768;
    }
    e = t.e;
    edge_setup(&t.e[0], t.v[1], t.v[2]);
    edge_setup(&t.e[1], t.v[2], t.v[0]);
    edge_setup(&t.e[2], t.v[0], t.v[1]);

    t.rs = bitlen64((uint64_t)t.area) - 32;
    if (t.rs < 0)
        t.rs = 0;
    t.area_s = t.area >> t.rs;
    t.inva = 0;
    t.es = 0;
    if (t.g32) {
        /* area < 2^30 (the box is below 2^15 each way) */
        t.es = nlz32((uint32_t)t.area) - 2;
        t.inva = divlu(0x1fffffffu, 0xffffffffu, (uint32_t)t.area << t.es);
    }
    /* per-pixel steps of the weights: -16 dy / A, |16 dy| < 2^24. A step
     * beyond 2^32 (a needle) means no two pixels of a line are inside, so
     * it is never applied; it is capped to keep products in range. */
    for (k = 0; k < 2; k++) {
        int64_t d;
        if (t.area <= (int64_t)0xffffffff) {
            /* |16 dy| 2^30 / A by one divlu, or capped when the quotient
             * is 2^32 or more (the same values as div64 and the cap) */
            int64_t n = -16 * e[k + 1].dy;
            uint64_t u = (uint64_t)(n < 0 ? -n : n) << 30;
            uint32_t A = (uint32_t)t.area;
            d = (u >> 32) >= A ? ((int64_t)1 << 32)
                               : (int64_t)divlu((uint32_t)(u >> 32),
                                                (uint32_t)u, A);
            if (n < 0)
                d = -d;
        } else {
            d = div64(-16 * e[k + 1].dy * Q30, t.area);
        }
        t.db[k] = d > ((int64_t)1 << 32)    ? ((int64_t)1 << 32)
                  : d < -((int64_t)1 << 32) ? -((int64_t)1 << 32)
                                            : d;
    }
    wmin = t.v[0]->w;
    for (k = 1; k < 3; k++)
        if (t.v[k]->w < wmin)
            wmin = t.v[k]->w;
    {
        int64_t za = t.v[0]->z;
        t.dzq = t.db[0] * (t.v[1]->z - za) + t.db[1] * (t.v[2]->z - za);
    }
    t.off = 0;
    t.n = c->nv;
    t.small = 0;
    if (r->cfg.shading == FXL_SHADE_GOURAUD) {
        /* the face's colour, or with separate specular the face's primary
         * and secondary colours (fxl_raster.c chose the face) */
        t.off = c->separate ? 0 : back ? 3 : 0;
        t.n = c->separate ? 6 : 3;
        t.small = 1;
        for (k = 0; k < 3; k++) {
            int j;
            for (j = 0; j < t.n; j++) {
                int32_t q = t.v[k]->v[t.off + j];
                if (q <= -65536 || q >= 65536)
                    t.small = 0;
                if (q < 0)
                    nonneg = 0;
            }
        }
    }

    /* vary_g: colours in 0..65535 (differences below 2^16) */
    t.g16 = t.small && t.g32 && nonneg &&
            r->cfg.shading == FXL_SHADE_GOURAUD && !c->separate;
    if (t.g16) {
        /* vary_g only needs rw_k proportional to 1 / w_k: the products of
         * the other two w (below 2^62), cut to at most 2^30 together, no
         * divide */
        uint64_t w0 = (uint64_t)(t.v[0]->w > 0 ? t.v[0]->w : 1),
                 w1 = (uint64_t)(t.v[1]->w > 0 ? t.v[1]->w : 1),
                 w2 = (uint64_t)(t.v[2]->w > 0 ? t.v[2]->w : 1);
        uint64_t p0 = w1 * w2, p1 = w0 * w2, p2 = w0 * w1,
                 mx = p0 > p1 ? p0 : p1;
        int sh;

        mx = mx > p2 ? mx : p2;
        sh = bitlen64(mx) - 30;
        if (sh < 0)
            sh = 0;
        t.rw[0] = (int64_t)(p0 >> sh);
        t.rw[1] = (int64_t)(p1 >> sh);
        t.rw[2] = (int64_t)(p2 >> sh);
    } else {
        for (k = 0; k < 3; k++)
            t.rw[k] = t.v[k]->w == wmin && wmin > 0
                          ? Q30
                          : div64(wmin * Q30, t.v[k]->w > 0 ? t.v[k]->w : 1);
    }
    t.affine = t.rw[0] == Q30 && t.rw[1] == Q30 && t.rw[2] == Q30;
    if (t.g32) {
        /* |dx (Y - ay)| < 2^30 for rows inside the bounding box */
        if (t.g16) {
            for (k = 0; k < 3; k++) {
                int32_t a0 = t.v[0]->v[t.off + k];
                t.gc0[k] = a0;
                t.gd1[k] = t.v[1]->v[t.off + k] - a0;
                t.gd2[k] = t.v[2]->v[t.off + k] - a0;
            }
        }
        int32_t dx[3], dy[3], ax[3], R[3];
        int g565 = t.g16 && r->cfg.format == FXL_PIXEL_RGB565;

        for (k = 0; k < 3; k++) {
            dx[k] = (int32_t)e[k].dx;
            dy[k] = (int32_t)e[k].dy;
            ax[k] = (int32_t)e[k].ax;
        }
        for (py = py0; py <= py1; py++) {
            int32_t Y = 16 * py + 8, lo = 0, hi = r->cfg.width - 1;

            for (k = 0; k < 3; k++)
                R[k] = (int32_t)e[k].bias - dx[k] * (Y - (int32_t)e[k].ay);
            for (k = 0; k < 3 && lo <= hi; k++) {
                int32_t d = dy[k], rr = R[k], q;
                if (d < 0) {
                    /* xs = ax + ceil(R / -dy) */
                    int32_t D = -d;
                    q = rr / D;
                    if (rr % D != 0 && rr > 0)
                        q++;
                    q = ax[k] + q;
                    q = (q - 8 + 15) >> 4; /* ceil((xs - 8) / 16) */
                    if (q > lo)
                        lo = q;
                } else if (d > 0) {
                    /* xs = ax + floor(-R / dy) */
                    int32_t na = -rr;
                    q = na / d;
                    if (na % d != 0 && na < 0)
                        q--;
                    q = ax[k] + q;
                    q = (q - 8) >> 4; /* floor((xs - 8) / 16) */
                    if (q < hi)
                        hi = q;
                } else if (rr > 0) {
                    hi = lo - 1; /* above or below a horizontal edge */
                }
            }
            if (lo <= hi) {
                if (g565)
                    span_g565(c, &t, py, (int)lo, (int)hi);
                else
                    draw_span(c, &t, back, py, (int)lo, (int)hi);
            }
        }
        return;
    }
    for (py = py0; py <= py1; py++) {
        int64_t Y = 16 * (int64_t)py + 8, lo = 0, hi = r->cfg.width - 1;

        for (k = 0; k < 3 && lo <= hi; k++) {
            int64_t R = e[k].bias - e[k].dx * (Y - e[k].ay);
            if (e[k].dy < 0) {
                int64_t xs = e[k].ax + ceil_div_e(R, -e[k].dy);
                int64_t p = (xs - 8 + 15) >> 4; /* ceil((xs - 8) / 16) */
                if (p > lo)
                    lo = p;
            } else if (e[k].dy > 0) {
                int64_t xs = e[k].ax + floor_div_e(-R, e[k].dy);
                int64_t p = (xs - 8) >> 4; /* floor((xs - 8) / 16) */
                if (p < hi)
                    hi = p;
            } else if (R > 0) {
                hi = lo - 1; /* above or below a horizontal edge */
            }
        }
        if (lo <= hi)
            draw_span(c, &t, back, py, (int)lo, (int)hi);
    }
}
