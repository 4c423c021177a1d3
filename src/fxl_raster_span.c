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
 * 64-bit divides per line, none per pixel).
 *
 * Interpolation. Screen-space weights b = E / A are Q2.30, computed at the
 * span start and stepped per pixel. Depth (window z) is affine in screen
 * space and is stepped exactly in a Q30-scaled 64-bit accumulator.
 * Varyings are perspective-correct: l_k = b_k r_k / sum(b_j r_j) with
 * r_k = w_min / w_k (Q2.30), evaluated at the span start and every
 * FXL_RASTER_SEG pixels, and stepped linearly between those points.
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

static int bitlen64(uint64_t v)
{
    int n = 0;

    while (v) {
        v >>= 1;
        n++;
    }
    return n;
}

static int64_t clamp_q30(int64_t v)
{
    return v < 0 ? 0 : v > Q30 ? Q30 : v;
}

typedef struct {
    const fxl_svert *v[3];
    int64_t area, area_s; /* doubled area; area >> rs */
    int rs;
    int64_t b0[2], db[2]; /* weights of v[1], v[2] at the span start; step */
    int64_t rw[3];        /* perspective weights, Q2.30 */
    int off, n;           /* varyings interpolated: v[off .. off + n - 1] */
} tri;

/* Varyings at span pixel i (perspective-correct). */
static void vary_at(const tri *t, int64_t i, int32_t *out)
{
    int64_t b1 = clamp_q30(t->b0[0] + i * t->db[0]);
    int64_t b2 = clamp_q30(t->b0[1] + i * t->db[1]);
    int64_t b0 = Q30 - b1 - b2;
    int64_t p0, p1, p2, d, l1, l2;
    int k;

    if (b0 < 0)
        b0 = 0;
    p0 = b0 * t->rw[0];
    p1 = b1 * t->rw[1];
    p2 = b2 * t->rw[2];
    d = (p0 + p1 + p2) >> 30;
    if (d < 1)
        d = 1;
    l1 = clamp_q30(p1 / d);
    l2 = clamp_q30(p2 / d);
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

static void draw_span(const fxl_tri_ctx *c, const tri *t, int back, int py,
                      int lo, int hi)
{
    const fxl_raster *r = c->r;
    size_t row = (size_t)(py - c->y0) * (size_t)r->cfg.width;
    int64_t X = 16 * (int64_t)lo + 8, Y = 16 * (int64_t)py + 8;
    int64_t e1, e2, zq, dzq, za = t->v[0]->z;
    int64_t dz1 = t->v[1]->z - za, dz2 = t->v[2]->z - za;
    int32_t cur[FXL_RV_MAX], end[FXL_RV_MAX], step[FXL_RV_MAX];
    tri s = *t;
    int x, k;

    /* weights of v[1] (edge v2->v0) and v[2] (edge v0->v1) at the start */
    {
        edge ea, eb;
        edge_setup(&ea, t->v[2], t->v[0]);
        edge_setup(&eb, t->v[0], t->v[1]);
        e1 = edge_eval(&ea, X, Y);
        e2 = edge_eval(&eb, X, Y);
    }
    s.b0[0] = ((e1 >> t->rs) * Q30) / t->area_s;
    s.b0[1] = ((e2 >> t->rs) * Q30) / t->area_s;
    zq = za * Q30 + s.b0[0] * dz1 + s.b0[1] * dz2;
    dzq = s.db[0] * dz1 + s.db[1] * dz2;

    if (s.n > 0)
        vary_at(&s, 0, cur);
    x = lo;
    for (;;) {
        int n = hi - x < FXL_RASTER_SEG ? hi - x : FXL_RASTER_SEG, j;

        if (n > 0 && s.n > 0) {
            vary_at(&s, x + n - lo, end);
            for (k = 0; k < s.n; k++) {
                int64_t d = (int64_t)end[k] - cur[k];
                /* full segments divide by the constant FXL_RASTER_SEG
                 * (a shift for the compiler); only a span's last, shorter
                 * segment divides by a variable */
                step[k] = (int32_t)(n == FXL_RASTER_SEG ? d / FXL_RASTER_SEG
                                                        : d / n);
            }
        }
        for (j = 0; j < (n > 0 ? n : 1); j++, x++) {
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
            for (k = 0; k < s.n; k++)
                cur[k] += step[k];
        }
        if (n == 0)
            break;
        for (k = 0; k < s.n; k++)
            cur[k] = end[k];
    }
}

void fxl_raster_triangle(const fxl_tri_ctx *c, const fxl_svert *a,
                         const fxl_svert *b, const fxl_svert *cc)
{
    const fxl_raster *r = c->r;
    edge e[3];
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

    edge_setup(&e[0], t.v[1], t.v[2]);
    edge_setup(&e[1], t.v[2], t.v[0]);
    edge_setup(&e[2], t.v[0], t.v[1]);

    t.rs = bitlen64((uint64_t)t.area) - 32;
    if (t.rs < 0)
        t.rs = 0;
    t.area_s = t.area >> t.rs;
    /* per-pixel steps of the weights: -16 dy / A, |16 dy| < 2^24. A step
     * beyond 2^32 (a needle) means no two pixels of a line are inside, so
     * it is never applied; it is capped to keep products in range. */
    for (k = 0; k < 2; k++) {
        int64_t d = (-16 * e[k + 1].dy * Q30) / t.area;
        t.db[k] = d > ((int64_t)1 << 32)    ? ((int64_t)1 << 32)
                  : d < -((int64_t)1 << 32) ? -((int64_t)1 << 32)
                                            : d;
    }
    wmin = t.v[0]->w;
    for (k = 1; k < 3; k++)
        if (t.v[k]->w < wmin)
            wmin = t.v[k]->w;
    for (k = 0; k < 3; k++)
        t.rw[k] = (wmin * Q30) / (t.v[k]->w > 0 ? t.v[k]->w : 1);
    t.off = 0;
    t.n = c->nv;
    if (r->cfg.shading == FXL_SHADE_GOURAUD) {
        t.off = back ? 3 : 0;
        t.n = 3;
    }

    for (py = py0; py <= py1; py++) {
        int64_t Y = 16 * (int64_t)py + 8, lo = 0, hi = r->cfg.width - 1;

        for (k = 0; k < 3 && lo <= hi; k++) {
            int64_t R = e[k].bias - e[k].dx * (Y - e[k].ay);
            if (e[k].dy < 0) {
                int64_t xs = e[k].ax + fxl_ceil_div(R, -e[k].dy);
                int64_t p = fxl_ceil_div(xs - 8, 16);
                if (p > lo)
                    lo = p;
            } else if (e[k].dy > 0) {
                int64_t xs = e[k].ax + fxl_floor_div(-R, e[k].dy);
                int64_t p = fxl_floor_div(xs - 8, 16);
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
