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
 * Gouraud RGB565 (the common firmware case) has its own pixel loop.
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

static int bitlen64(uint64_t v)
{
    uint32_t hi = (uint32_t)(v >> 32), lo = (uint32_t)v;

    return hi ? 64 - nlz32(hi) : lo ? 32 - nlz32(lo) : 0;
}

/* (u1 2^32 + u0) / v for u1 < v (the quotient fits 32 bits): two 32-bit
 * divides by the normalised divisor's high half with correction (Knuth's
 * algorithm D, base 2^16; Hacker's Delight divlu). Exact. */
static uint32_t divlu(uint32_t u1, uint32_t u0, uint32_t v)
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
    return fxl_floor_div(a, b);
}

static int64_t ceil_div_e(int64_t a, int64_t b)
{
    return -floor_div_e(-a, b);
}

/* d / n for n in 1..FXL_RASTER_SEG (a shift for a full segment). */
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
            int64_t v = a0 + fxl_rshift_round64((int64_t)m1 * (v1[k] - a0), 30) +
                        fxl_rshift_round64((int64_t)m2 * (v2[k] - a0), 30);
            out[k - t->off] = (int32_t)v;
        }
        return;
    }
    for (k = t->off; k < t->off + t->n; k++) {
        int64_t a0 = t->v[0]->v[k];
        int64_t v = a0 + fxl_rshift_round64(l1 * (t->v[1]->v[k] - a0), 30) +
                    fxl_rshift_round64(l2 * (t->v[2]->v[k] - a0), 30);
        out[k - t->off] = fxl_sat32(v);
    }
}

static void shade_pixel(const fxl_tri_ctx *c, int back, const int32_t *val,
                        fxl_color *col)
{
    const fxl_raster *r = c->r;

    if (r->cfg.shading == FXL_SHADE_FLAT) {
        *col = c->flat[back];
    } else if (r->cfg.shading == FXL_SHADE_GOURAUD) {
        col->r = val[0];
        col->g = val[1];
        col->b = val[2];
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
                  r->cfg.format == FXL_PIXEL_RGB565;
    const uint8_t *bay = fxl_bayer4[py & 3];
    int dither = r->cfg.dither;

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
        uint32_t A = (uint32_t)t->area;
        int32_t q1 = (int32_t)divlu(u1 >> 2, u1 << 30, A);
        int32_t q2 = (int32_t)divlu(u2 >> 2, u2 << 30, A);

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

    if (nv > 0)
        vary_at(t, bs, 0, cur);
    x = lo;
    for (;;) {
        int n = hi - x < FXL_RASTER_SEG ? hi - x : FXL_RASTER_SEG, j, cnt;

        if (n > 0 && nv > 0) {
            vary_at(t, bs, x + n - lo, end);
            for (k = 0; k < nv; k++)
                step[k] = seg_step((int64_t)end[k] - cur[k], n);
        }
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
                    fxl_put_pixel(r, i, x, py, col.r, col.g, col.b);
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

void fxl_raster_triangle(const fxl_tri_ctx *c, const fxl_svert *a,
                         const fxl_svert *b, const fxl_svert *cc)
{
    const fxl_raster *r = c->r;
    const edge *e;
    tri t;
    int back, py, py0, py1, k;
    int64_t ymin, ymax, wmin;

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
    py0 = (int)fxl_ceil_div(ymin - 8, 16);
    py1 = (int)fxl_floor_div(ymax - 8, 16);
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
    /* per-pixel steps of the weights: -16 dy / A, |16 dy| < 2^24. A step
     * beyond 2^32 (a needle) means no two pixels of a line are inside, so
     * it is never applied; it is capped to keep products in range. */
    for (k = 0; k < 2; k++) {
        int64_t d = div64(-16 * e[k + 1].dy * Q30, t.area);
        t.db[k] = d > ((int64_t)1 << 32)    ? ((int64_t)1 << 32)
                  : d < -((int64_t)1 << 32) ? -((int64_t)1 << 32)
                                            : d;
    }
    wmin = t.v[0]->w;
    for (k = 1; k < 3; k++)
        if (t.v[k]->w < wmin)
            wmin = t.v[k]->w;
    for (k = 0; k < 3; k++)
        t.rw[k] = div64(wmin * Q30, t.v[k]->w > 0 ? t.v[k]->w : 1);
    {
        int64_t za = t.v[0]->z;
        t.dzq = t.db[0] * (t.v[1]->z - za) + t.db[1] * (t.v[2]->z - za);
    }
    t.affine = t.rw[0] == Q30 && t.rw[1] == Q30 && t.rw[2] == Q30;
    t.off = 0;
    t.n = c->nv;
    t.small = 0;
    if (r->cfg.shading == FXL_SHADE_GOURAUD) {
        t.off = back ? 3 : 0;
        t.n = 3;
        t.small = 1;
        for (k = 0; k < 3; k++) {
            int j;
            for (j = 0; j < 3; j++) {
                int32_t q = t.v[k]->v[t.off + j];
                if (q <= -65536 || q >= 65536)
                    t.small = 0;
            }
        }
    }

    if (t.g32) {
        /* |dx (Y - ay)| < 2^30 for rows inside the bounding box */
        int32_t dx[3], dy[3], ax[3], R[3];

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
            if (lo <= hi)
                draw_span(c, &t, back, py, (int)lo, (int)hi);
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
