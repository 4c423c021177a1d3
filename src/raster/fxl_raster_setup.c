/*
 * fxl_raster_setup.c - one projected triangle into the band: facing and
 * culling, the rows it covers, exact edge functions with the top-left
 * rule, the weights' and the depth's per-pixel steps, the varyings' set-up,
 * and one span per line, filled by the span loop chosen for the triangle.
 *
 * After orienting the triangle so that its doubled area A = E_ab(c) is
 * positive, a pixel centre is inside when each E >= 0, with E == 0 only on
 * top or left edges: adjacent triangles evaluate the same integers for
 * their shared edge with opposite signs, so each pixel centre belongs to
 * exactly one of them. A line's span is solved from the three inequalities
 * (fxli_line_span, fxl_raster_tri.h), stepped line to line by fxli_walk.
 */
#include "fxl_format.h"

#define Q30 FXL_Q30

static void edge_setup(fxl_edge *e, const fxl_svert *a, const fxl_svert *b)
{
    e->dx = b->x - a->x; /* |x| < 2^19: no overflow */
    e->dy = b->y - a->y;
    e->ax = a->x;
    e->ay = a->y;
    /* inside is E >= 0: a left edge goes up (dy < 0), a top edge is
     * horizontal going right (dy == 0, dx > 0) */
    e->bias = (e->dy < 0 || (e->dy == 0 && e->dx > 0)) ? 0 : 1;
}

/* Orders a b cc so that the area is positive (t->v; the area and whether
 * the triangle is drawn with its back colours in *area, *back: stored
 * into t only where the spans read them, past the 124 bytes a Cortex-M0+
 * load reaches, fxl_raster_tri.h); returns 0 for a degenerate or culled
 * triangle. */
static FXLI_ALWAYS_INLINE int orient(const fxl_tri_ctx *c, fxl_tri *t,
                                     const fxl_svert *a, const fxl_svert *b,
                                     const fxl_svert *cc, int64_t *area,
                                     int *back)
{
    /* |coordinates| < 2^19 (fxl_raster_clip.c): the differences fit
     * int32, so fxli_area2 (no 64-bit multiply call on armv6-m) */
    int64_t A = fxli_area2(b->x - a->x, cc->y - a->y, b->y - a->y,
                           cc->x - a->x);
    int bk;

    if (A == 0)
        return 0; /* degenerate: no pixel centre is strictly inside */
    /* y grows downwards on screen, so GL's counter-clockwise front face
     * has a negative area here */
    bk = A > 0;
    if (bk && c->r->cfg.cull)
        return 0;
    t->v[0] = a;
    t->v[1] = bk ? b : cc;
    t->v[2] = bk ? cc : b;
    *area = bk ? A : -A;
    *back = bk;
    return 1;
}

/* The band rows *py0..*py1 whose pixel centres lie in ymin..ymax (1/16
 * pixel; none: *py0 > *py1); returns FXLI_CARRY_FROM when the rows begin
 * above the band, with FXLI_CARRY_ON when they go on below it. */
static FXLI_ALWAYS_INLINE int band_rows(const fxl_tri_ctx *c, int32_t ymin,
                                        int32_t ymax, int *py0, int *py1)
{
    int more = 0;

    /* ceil((ymin - 8) / 16), floor((ymax - 8) / 16) (arithmetic shifts) */
    *py0 = (int)((ymin - 8 + 15) >> 4);
    *py1 = (int)((ymax - 8) >> 4);
    if (*py0 < c->y0) {
        *py0 = c->y0;
        more = FXLI_CARRY_FROM;
    }
    if (*py1 > c->y1) {
        *py1 = c->y1;
        more |= FXLI_CARRY_ON;
    }
    return more;
}

/* The band rows *py0..*py1 whose pixel centres the triangle's box covers,
 * and whether it is g32 (*g32); returns band_rows's bits. In 32 bits:
 * |coordinates| < 2^19 (fxl_raster_clip.c), so the box's sides are below
 * 2^20. */
static FXLI_ALWAYS_INLINE int cover_rows(const fxl_tri_ctx *c,
                                         const fxl_tri *t, int *py0,
                                         int *py1, int *g32)
{
    int32_t x0 = t->v[0]->x, x1 = t->v[1]->x, x2 = t->v[2]->x;
    int32_t y0 = t->v[0]->y, y1 = t->v[1]->y, y2 = t->v[2]->y;
    int32_t xmin = x0 < x1 ? x0 : x1, xmax = x0 < x1 ? x1 : x0;
    int32_t ymin = y0 < y1 ? y0 : y1, ymax = y0 < y1 ? y1 : y0;

    xmin = x2 < xmin ? x2 : xmin;
    xmax = x2 > xmax ? x2 : xmax;
    ymin = y2 < ymin ? y2 : ymin;
    ymax = y2 > ymax ? y2 : ymax;
    *g32 = xmax - xmin < 32768 && ymax - ymin < 32768;
    return band_rows(c, ymin, ymax, py0, py1);
}

/* fxli_inva_g32 (fxl_raster_internal.h). With V = A 2^es in [2^29, 2^30)
 * and N = 2^61 - 1, X = floor(N / V) is in (2^31, 2^32). It replaces
 * fxli_divlu's two 32-bit divides (calls on Cortex-M0+, 12 cycles each on
 * the M4's model) by the span's 16-bit reciprocal and two Newton steps:
 *   - r = fxli_recip31(V >> 14) (2^31 / h for h = V >> 14 in [2^15,
 *     2^16), at most 2 below; kept below 2^16), x0 = r 2^16: within a
 *     relative 2^-14 of N / V, so e0 = N - x0 V is below 2^47 in
 *     magnitude;
 *   - x1 = x0 + e0 r / 2^45 (r / 2^45 is 1 / V within a relative 2^-14;
 *     |e0| cut to 2^17 units, below 2^31): the error squared, within a
 *     few tens of X; e1 = N - x1 V below 2^36 in magnitude;
 *   - x2 = x1 + e1 r / 2^45 (|e1| cut to 2^13 units): within 2 of X;
 *   - the remainder N - x2 V moves it to X: over every V in [2^29,
 *     2^30) (an exhaustive run of this code on the host) at most 2 steps
 *     down and 1 up, |e0| >> 17 below 2^30 and |e1| >> 13 below 2^19;
 *     tests/unit/test_raster.c checks V on a stride and at the ends.
 * Each x is capped at 2^32 - 1 (X is below it; the cap only comes nearer),
 * so each product x V is below 2^62: exact in 64 bits, fxli_umul_wide.
 * In 32-bit words where the ranges allow (no 64-bit product on armv6-m):
 * each step's |e| r / 2^45 from |e| >> cut (below 2^30) times r (below
 * 2^16) in two 16 x 16-bit halves, and the last remainder, in [-2V, 2V)
 * (x2 is X - 1 .. X + 2), below 2^31 in magnitude: the low word of N - x2
 * V, a 32-bit product. (The same values as the 64-bit steps, for every
 * V: checked exhaustively on the host.) */
#define INVA_N ((((int64_t)1) << 61) - 1)

/* x + e r / 2^45 (truncated toward 0) from |e| >> cut, capped to 32 bits:
 * with m = |e| >> cut < 2^30, m r >> (45 - cut) = (mh r + ((ml r) >>
 * 16)) >> (29 - cut) (m = mh 2^16 + ml: nested floors; mh r < 2^30) */
static uint32_t inva_step(uint32_t x, int64_t e, uint32_t r, int cut)
{
    uint32_t m = (uint32_t)((uint64_t)(e < 0 ? -e : e) >> cut);
    uint32_t t = ((m >> 16) * r + (((m & 0xffffu) * r) >> 16)) >> (29 - cut);
    uint32_t y = e < 0 ? x - t : x + t;

    /* x - t never wraps (x >= 2^31 > t); x + t may pass 2^32 - 1 */
    return e < 0 ? (t > x ? 0xffffffffu : y) : (y < x ? 0xffffffffu : y);
}

/* fxli_inva_g32, inlined into the set-up (no call a triangle) */
static FXLI_ALWAYS_INLINE uint32_t inva_g32(uint32_t A, int *es)
{
    uint32_t V, r, x, el;
    int64_t e;
    int32_t e2;
    /* A in [1, 2^30): clz in 2..31, so s in 0..29 and V in [2^29, 2^30)
     * (fxli_clz32: the inline fxli_clz32_soft on armv6-m and RV32 without
     * Zbb, no call) */
    int s = fxli_clz32(A) - 2;

    V = A << s;
    *es = s;
    r = fxli_recip31(V >> 14);
    if (r > 0xffffu)
        r = 0xffffu;
    x = r << 16;
    e = INVA_N - (int64_t)fxli_umul_wide(x, V);
    x = inva_step(x, e, r, 17);
    e = INVA_N - (int64_t)fxli_umul_wide(x, V);
    x = inva_step(x, e, r, 13);
    /* N - x V in [-2V, 2V): from its low word, (2^32 - 1) - x V modulo
     * 2^32, as a signed value (no implementation-defined conversion) */
    el = 0xffffffffu - x * V;
    e2 = el < 0x80000000u ? (int32_t)el : -(int32_t)(~el) - 1;
    while (e2 < 0) {
        e2 += (int32_t)V;
        x--;
    }
    while (e2 >= (int32_t)V) {
        e2 -= (int32_t)V;
        x++;
    }
    return x;
}

uint32_t fxli_inva_g32(uint32_t A, int *es)
{
    return inva_g32(A, es);
}

/* The per-pixel step of the weight of an edge: -16 dy / A (Q2.30,
 * truncated), fxli_step_g32 for a g32 triangle (fxl_raster_internal.h).
 * A step beyond 2^32 (a needle) means no two pixels of a line are inside,
 * so it is never applied; it is capped to keep products in range. */
static int64_t weight_step(const fxl_tri *t, const fxl_edge *e)
{
    int64_t d;

    if (t->area <= (int64_t)0xffffffff) {
        /* |16 dy| 2^30 / A by one divlu, or capped when the quotient is
         * 2^32 or more (the same values as fxli_div64 and the cap) */
        int64_t n = -16 * e->dy;
        uint64_t u = (uint64_t)(n < 0 ? -n : n) << 30;
        uint32_t A = (uint32_t)t->area;
        d = (u >> 32) >= A ? ((int64_t)1 << 32)
                           : (int64_t)fxli_divlu((uint32_t)(u >> 32),
                                                 (uint32_t)u, A);
        if (n < 0)
            d = -d;
    } else {
        d = fxli_div64(-16 * e->dy * Q30, t->area);
    }
    return d > ((int64_t)1 << 32)    ? ((int64_t)1 << 32)
           : d < -((int64_t)1 << 32) ? -((int64_t)1 << 32)
                                     : d;
}

/* A weight step (|db| <= 2^32) times a depth difference (|dz| < 2^17).
 * With FXL_MUL64 one SMULL when the step fits int32 (all but the capped
 * ones) instead of a 64 x 64-bit product; without it the 64-bit multiply
 * call measured cheaper than fxli_smul_wide's sign handling. */
static int64_t step_times(int64_t db, int32_t dz)
{
#if FXL_MUL64
    if (db >= -(int64_t)0x7fffffff && db <= (int64_t)0x7fffffff)
        return (int64_t)(int32_t)db * dz;
#endif
    return db * dz;
}

/* The edges. */
static FXLI_ALWAYS_INLINE void edges_setup(fxl_tri *t)
{
    edge_setup(&t->e[0], t->v[1], t->v[2]);
    edge_setup(&t->e[1], t->v[2], t->v[0]);
    edge_setup(&t->e[2], t->v[0], t->v[1]);
}

/* A g32 triangle's area reciprocal (t->inva, t->es) and its weights'
 * steps a pixel (db[0], db[1]); area < 2^30 (the doubled area is at most
 * the box's, below 2^15 each way). */
static FXLI_ALWAYS_INLINE void weights_g32(fxl_tri *t, uint32_t A,
                                           int64_t db[2])
{
    t->inva = inva_g32(A, &t->es);
    db[0] = fxli_step_g32(A, t->inva, t->es, t->e[1].dy);
    db[1] = fxli_step_g32(A, t->inva, t->es, t->e[2].dy);
}

/* The area's scalings and the weights' steps of a triangle beyond g32
 * (t->area set). */
static void weights_wide(fxl_tri *t)
{
    int k;

    t->inva = 0;
    t->es = 0;
    t->rs = fxli_bitlen64((uint64_t)t->area) - 32;
    if (t->rs < 0)
        t->rs = 0;
    t->area_s = t->area >> t->rs;
    for (k = 0; k < 2; k++)
        t->db[k] = weight_step(t, &t->e[k + 1]);
}

/* The depth's step a pixel, Q30 (the spans but the plane's: a plane
 * triangle takes its own steps from db, fxl_raster_plane.c) */
static void depth_step(fxl_tri *t)
{
    int32_t za = t->v[0]->z;

    t->dzq = step_times(t->db[0], t->v[1]->z - za) +
             step_times(t->db[1], t->v[2]->z - za);
}

/* Which varyings the spans interpolate (*off, *n), whether they are
 * small (*small), and whether fxli_vary_g can take them (returned: g16,
 * with t->gc0, gd1, gd2 set); back: the triangle's face, g32 its box. */
static FXLI_ALWAYS_INLINE int varyings_setup(const fxl_tri_ctx *c,
                                             fxl_tri *t, int back, int g32,
                                             int *off, int *n, int *small)
{
    int nonneg = 1, sm = 1, k, j;
    const int32_t *v0, *v1, *v2;

    *off = 0;
    *n = c->nv;
    *small = 0;
    if (c->r->cfg.shading != FXL_SHADE_GOURAUD)
        return 0;
    /* the face's colour, or with separate specular the face's primary and
     * secondary colours (fxl_raster_prim.c chose the face) */
    *off = c->separate ? 0 : back ? 3 : 0;
    *n = c->separate ? 6 : 3;
    v0 = t->v[0]->v + *off;
    v1 = t->v[1]->v + *off;
    v2 = t->v[2]->v + *off;
    if (!c->separate) {
        /* three colours (the common case, written out): nearly always
         * each one 0..65535 (the work array's), one test of their bits */
        int32_t a0 = v0[0], a1 = v0[1], a2 = v0[2];
        int32_t b0 = v1[0], b1 = v1[1], b2 = v1[2];
        int32_t c0 = v2[0], c1 = v2[1], c2 = v2[2];

        if ((((uint32_t)a0 | (uint32_t)a1 | (uint32_t)a2 | (uint32_t)b0 |
              (uint32_t)b1 | (uint32_t)b2 | (uint32_t)c0 | (uint32_t)c1 |
              (uint32_t)c2) >> 16) != 0) {
            for (j = 0; j < 3; j++) {
                int32_t p = v0[j], q = v1[j], r = v2[j];
                sm = sm && p > -65536 && p < 65536 && q > -65536 &&
                     q < 65536 && r > -65536 && r < 65536;
                nonneg = nonneg && p >= 0 && q >= 0 && r >= 0;
            }
        }
        *small = sm;
        /* fxli_vary_g: colours in 0..65535 (differences below 2^16) */
        if (!(sm && g32 && nonneg))
            return 0;
        t->gc0[0] = a0;
        t->gc0[1] = a1;
        t->gc0[2] = a2;
        t->gd1[0] = b0 - a0;
        t->gd1[1] = b1 - a1;
        t->gd1[2] = b2 - a2;
        t->gd2[0] = c0 - a0;
        t->gd2[1] = c1 - a1;
        t->gd2[2] = c2 - a2;
        return 1;
    }
    /* separate specular: six, small when each is below 2^16 in
     * magnitude; never g16 */
    for (k = 0; k < 3; k++)
        for (j = 0; j < 6; j++) {
            int32_t q = t->v[k]->v[j];
            sm = sm && q > -65536 && q < 65536;
        }
    *small = sm;
    return 0;
}

/* The perspective weights rw (t->affine: all 1). */
static void perspective_setup(fxl_tri *t)
{
    int64_t wmin = t->v[0]->w;
    int k;

    if (t->g16) {
        /* fxli_vary_g only needs rw_k proportional to 1 / w_k: the
         * products of the other two w (below 2^62), cut to at most 2^30
         * together, no divide */
        uint64_t w0 = (uint64_t)(t->v[0]->w > 0 ? t->v[0]->w : 1),
                 w1 = (uint64_t)(t->v[1]->w > 0 ? t->v[1]->w : 1),
                 w2 = (uint64_t)(t->v[2]->w > 0 ? t->v[2]->w : 1);
        /* w < 2^31 */
        uint64_t p0 = fxli_umul_wide((uint32_t)w1, (uint32_t)w2),
                 p1 = fxli_umul_wide((uint32_t)w0, (uint32_t)w2),
                 p2 = fxli_umul_wide((uint32_t)w0, (uint32_t)w1),
                 mx = p0 > p1 ? p0 : p1;
        int sh;

        mx = mx > p2 ? mx : p2;
        sh = fxli_bitlen64(mx) - 30;
        if (sh < 0)
            sh = 0;
        t->rw[0] = (int32_t)(p0 >> sh); /* below 2^30 */
        t->rw[1] = (int32_t)(p1 >> sh);
        t->rw[2] = (int32_t)(p2 >> sh);
    } else {
        for (k = 1; k < 3; k++)
            if (t->v[k]->w < wmin)
                wmin = t->v[k]->w;
        for (k = 0; k < 3; k++)
            /* wmin / w_k <= 1 (w >= FXL_W_MIN > 0: clipped) */
            t->rw[k] = t->v[k]->w == wmin && wmin > 0
                           ? (int32_t)Q30
                           : (int32_t)fxli_div64(wmin * Q30,
                                                 t->v[k]->w > 0 ? t->v[k]->w
                                                                : 1);
    }
    t->affine = t->rw[0] == Q30 && t->rw[1] == Q30 && t->rw[2] == Q30;
}

/* The generic span on each line py0..py1 of the triangle. */
static void draw_rows(const fxl_tri_ctx *c, const fxl_tri *t, int py0,
                      int py1)
{
    fxli_walk w;
    int py, lo, hi;

    fxli_walk_init(&w, t, py0, c->r->cfg.width);
    for (py = py0; py <= py1; py++)
        if (fxli_walk_line(&w, &lo, &hi))
            fxli_draw_span(c, t, py, lo, hi);
}

/* varyings_setup for an unclipped Gouraud triangle without separate
 * specular (fxli_raster_work): the face's colours straight from its work
 * records wv (orient's a, b, cc are s[0..2], wv's positions), each
 * 0..65535 (uint16_t): small, and g16 when g32, without a test. One
 * beyond g32 goes to the generic span, which reads the colours from the
 * vertices: both faces' into s (v[0..5], as draw_unclipped copies them
 * for fxli_raster_triangle). */
static FXLI_ALWAYS_INLINE int varyings_work(fxl_tri *t, int back, int g32,
                                            int *off, int *n, int *small,
                                            const fxl_raster_vertex *const wv[3],
                                            fxl_svert *s)
{
    /* orient: v[1] = b (s[1]) and v[2] = cc (s[2]) when back, else
     * swapped */
    const uint16_t *c0 = wv[0]->col[back],
                   *c1 = (back ? wv[1] : wv[2])->col[back],
                   *c2 = (back ? wv[2] : wv[1])->col[back];
    int k, j;

    *off = back ? 3 : 0;
    *n = 3;
    *small = 1;
    if (!g32) {
        for (k = 0; k < 3; k++)
            for (j = 0; j < 3; j++) {
                s[k].v[j] = wv[k]->col[0][j];
                s[k].v[3 + j] = wv[k]->col[1][j];
            }
        return 0;
    }
    for (j = 0; j < 3; j++) {
        int32_t a0 = c0[j];
        t->gc0[j] = a0;
        t->gd1[j] = (int32_t)c1[j] - a0;
        t->gd2[j] = (int32_t)c2[j] - a0;
    }
    return 1;
}

/* What the spans but a plane triangle's read besides the edges, the
 * colours and the area's reciprocal (a plane triangle's rows read its
 * edges and plane only): the area, the face, the kind, the varyings, the
 * area's scalings and the weights' steps (db: a g32 triangle's). Stored
 * only for a triangle that does not take the plane: past the first 124
 * bytes of fxl_tri (fxl_raster_tri.h) a Cortex-M0+ store through GCC's
 * address of the local record is four instructions (the M0+ bench frame
 * measured 72 k instructions fewer). For the Cortex-M4 too: stored for
 * every triangle as soon as known, its frame measured 4,082,924
 * instructions against 4,053,007. */
static FXLI_ALWAYS_INLINE void rest_setup(fxl_tri *t, int64_t area,
                                          int back, int g32, int g16,
                                          int off, int n, int small,
                                          const int64_t db[2])
{
    t->area = area;
    t->back = back;
    t->g32 = g32;
    t->g16 = g16;
    t->off = off;
    t->n = n;
    t->small = small;
    t->plane = 0;
    if (g32) {
        t->rs = 0;
        t->area_s = area;
        t->db[0] = db[0];
        t->db[1] = db[1];
    } else {
        weights_wide(t);
    }
}

/* fxli_raster_triangle, or with wv (s[0..2] = a, b, cc) fxli_raster_work */
static int raster_tri(const fxl_tri_ctx *c, const fxl_svert *a,
                      const fxl_svert *b, const fxl_svert *cc, fxl_svert *s,
                      const fxl_raster_vertex *const *wv)
{
    fxl_tri t;
    int64_t area, db[2] = {0, 0};
    int py0, py1, more, k, back, g32, g16, off, n, small, plane = 0;
    fxli_rows_fn rows = 0;

    if (!orient(c, &t, a, b, cc, &area, &back))
        return 0;
    more = cover_rows(c, &t, &py0, &py1, &g32);
    if (py0 > py1)
        return 0;
    edges_setup(&t);
    if (g32)
        weights_g32(&t, (uint32_t)area, db);
    g16 = wv ? varyings_work(&t, back, g32, &off, &n, &small, wv, s)
             : varyings_setup(c, &t, back, g32, &off, &n, &small);
    if (!g16)
        rest_setup(&t, area, back, g32, g16, off, n, small, db);
    /* the format's own Gouraud loop where it has one, else the generic
     * (called directly: `make stack` sees the deepest path, through
     * fxl_shade; the format's loops through the table are shallower) */
    if (g16) {
        const fxli_format *f = fxli_format_of(c->r->cfg.format);
#if FXL_RASTER_AFFINE
        /* the colour plane where the format has its rows and the
         * triangle's perspective allows (fxl_raster_plane.c): no
         * perspective weights needed */
        if (f->rows_plane && fxli_plane_steps_fit(db[0], db[1]))
            plane = fxli_plane_setup(&t, (uint32_t)area, (int32_t)db[0],
                                     (int32_t)db[1]);
#endif
        rows = plane ? f->rows_plane : f->rows_gouraud;
    }
    if (!plane) {
        if (g16)
            rest_setup(&t, area, back, g32, g16, off, n, small, db);
        more = 0; /* only plane triangles are carried */
        depth_step(&t);
        perspective_setup(&t);
    } else if ((more & FXLI_CARRY_ON) && c->carry_count < c->carry_cap) {
        /* kept for the next band in the ring's free slot after the live
         * ones (fxl_raster_prim.c counts it): the steps, the costly part;
         * the bases are found again */
        uint32_t tail = c->carry_head + c->carry_count;
        uint16_t *h = c->carry + FXLI_CARRY_HALVES *
                                     (tail >= c->carry_cap ? tail - c->carry_cap : tail);
        *h++ = (uint16_t)c->g;
        for (k = 0; k < 3; k++) {
            fxli_unpack16(t.pgx[k], &h[2 * k], &h[2 * k + 1]);
            fxli_unpack16(t.pgy[k], &h[6 + 2 * k], &h[6 + 2 * k + 1]);
        }
        fxli_unpack16(t.pzx, &h[12], &h[13]);
        fxli_unpack16(t.pzy, &h[14], &h[15]);
        more |= FXLI_CARRY_KEPT;
    }
    if (rows)
        rows(c, &t, py0, py1);
    else if (c->r->cfg.shading == FXL_SHADE_PIXEL)
        fxli_lit_rows(c, &t, py0, py1);
    else
        draw_rows(c, &t, py0, py1);
    return more;
}

int fxli_raster_triangle(const fxl_tri_ctx *c, const fxl_svert *a,
                         const fxl_svert *b, const fxl_svert *cc)
{
    return raster_tri(c, a, b, cc, 0, 0);
}

int fxli_raster_work(const fxl_tri_ctx *c, fxl_svert s[3],
                     const fxl_raster_vertex *const wv[3])
{
    return raster_tri(c, &s[0], &s[1], &s[2], s, wv);
}

int fxli_raster_carried(const fxl_tri_ctx *c,
                        const fxl_raster_vertex *const wv[3],
                        const uint16_t *slot)
{
    fxl_svert s[3];
    fxl_tri t;
    int64_t area;
    int32_t ymin, ymax;
    int py0, py1, more, k, back;

    /* what the spans of a plane triangle read: positions, depth, w */
    for (k = 0; k < 3; k++) {
        s[k].x = wv[k]->sx;
        s[k].y = wv[k]->sy;
        s[k].z = wv[k]->sz;
        s[k].w = wv[k]->w;
    }
    /* the band before oriented it (nonzero area, not culled): the same
     * order again (the test never fails) */
    if (!orient(c, &t, &s[0], &s[1], &s[2], &area, &back))
        return FXLI_CARRY_FROM;
    /* its rows (the band before found it g32) */
    ymin = s[0].y < s[1].y ? s[0].y : s[1].y;
    ymax = s[0].y < s[1].y ? s[1].y : s[0].y;
    ymin = s[2].y < ymin ? s[2].y : ymin;
    ymax = s[2].y > ymax ? s[2].y : ymax;
    more = band_rows(c, ymin, ymax, &py0, &py1) | FXLI_CARRY_FROM;
    if (py0 > py1)
        return more;
    edges_setup(&t);
    /* its set-up found it g32 (cover_rows again) and g16; a plane
     * triangle's rows read its edges and its plane only (fxli_raster_
     * triangle sets no more): the plane's bases from the face's colours
     * of v[0] (varyings_setup: back 3.., front 0.., the work record's
     * col[1] and col[0]) */
    for (k = 0; k < 3; k++)
        t.gc0[k] = wv[0]->col[back][k];
    fxli_plane_restore(&t, slot + 1);
    fxli_format_of(c->r->cfg.format)->rows_plane(c, &t, py0, py1);
    return more;
}
