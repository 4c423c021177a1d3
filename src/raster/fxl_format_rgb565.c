/*
 * fxl_format_rgb565.c - the RGB565 pixel format: one uint16_t a pixel,
 * native byte order, R in bits 15..11, G 10..5, B 4..0; each channel
 * rounded to nearest or, with dither, by a 4x4 ordered (Bayer) threshold
 * in screen coordinates. Its Gouraud span loop (the common firmware case)
 * packs inline.
 */
#include "fxl_format.h"

/* The threshold row of screen line y. */
static const uint32_t *thr_row(int dither, int y)
{
    /* the thresholds all formats share (fxl_format.c) */
    return fxli_dither_thr[dither ? 1 + (y & 3) : 0];
}

/* The pixel of channels r g b in [0, 2^16] (Q16.16 in [0, 1]) with
 * threshold th < 2^16: floor(c maxv + th) each, at most maxv. The one
 * definition of the RGB565 packing. */
static inline uint16_t pack565(uint32_t r, uint32_t g, uint32_t b,
                               uint32_t th)
{
    return (uint16_t)((((r * 31u + th) >> 16) << 11) |
                      (((g * 63u + th) >> 16) << 5) | ((b * 31u + th) >> 16));
}

uint16_t fxl_rgb565(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither, int x,
                    int y)
{
    return pack565((uint32_t)fxli_clamp01(r), (uint32_t)fxli_clamp01(g),
                   (uint32_t)fxli_clamp01(b), thr_row(dither, y)[x & 3]);
}

void fxli_rgb565_pack(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither,
                      int x, int y, uint8_t px[4])
{
    uint16_t v = fxl_rgb565(r, g, b, dither, x, y);
    const unsigned char *s = (const unsigned char *)&v;

    /* the native byte order the band holds */
    px[0] = s[0];
    px[1] = s[1];
    px[2] = px[3] = 0;
}

/* A uint32_t that may alias the band's uint16_t pixels (GCC, clang: the
 * fill below stores two pixels a word). */
#if defined(__GNUC__) || defined(__clang__)
typedef uint32_t __attribute__((may_alias)) fill_word;
#define FILL_WORDS 1
#else
#define FILL_WORDS 0
#endif

/* FILL_STM (armv6-m, GCC optimising; FXL_ASM): the fill's words by STM of
 * four low registers (r3-r6: not r7, the Thumb frame pointer under
 * -fno-omit-frame-pointer; no high register, so FXL_ASM 0's guarantee
 * holds either way). Not on armv7-m, where a STR takes 1 cycle and an STM
 * of four 5. */
#if FILL_WORDS && FXL_ASM && defined(__ARM_ARCH_6M__) && defined(__GNUC__) && \
    !defined(__clang__) && defined(__OPTIMIZE__)
#define FILL_STM 1
#else
#define FILL_STM 0
#endif

/* n 16-bit words of the value px[0], px[1] (native byte order), from
 * pixels (2-byte aligned): the RGB565 band's background, and the depth
 * band's far value (fxli_clear_band). Two words a 32-bit store where the
 * compiler lets a word alias them, eight a loop trip: the clear of a
 * 240 x 16 band was three instructions a pixel in 16-bit stores. */
void fxli_rgb565_fill(void *pixels, size_t n, const uint8_t px[4])
{
    uint16_t *p = (uint16_t *)pixels, v;
    unsigned char *d = (unsigned char *)&v;
    size_t i = 0;

    d[0] = px[0];
    d[1] = px[1];
#if FILL_WORDS
    if (n >= 2 && ((uintptr_t)p & 2u) != 0) {
        p[0] = v; /* to a 4-byte boundary */
        p++;
        n--;
    }
    if (n >= 2 && ((uintptr_t)p & 2u) == 0) {
        /* both halves v: the same two pixels in either byte order */
        fill_word w = (uint32_t)v * 0x10001u, *q = (fill_word *)(void *)p;
        size_t m = n / 2; /* words */

#if FILL_STM
        fill_word *qe = q + m, *q8 = q + (m & ~(size_t)15);

        /* four STMs of four words a trip: 5 cycles for four words on
         * Cortex-M0+, where a STR takes 2 (a 240 x 16 band's colour and
         * depth: 240 trips of 23 cycles, not 480 of 20; M0+ frame:
         * fxli_rgb565_fill 80,130 -> 23,400 instructions) */
        if (q < q8) {
            __asm__ volatile(".syntax unified\n\t"
                             "movs r3, %[w]\n\t"
                             "movs r4, %[w]\n\t"
                             "movs r5, %[w]\n\t"
                             "movs r6, %[w]\n"
                             "1:\n\t"
                             "stm %[q]!, {r3, r4, r5, r6}\n\t"
                             "stm %[q]!, {r3, r4, r5, r6}\n\t"
                             "stm %[q]!, {r3, r4, r5, r6}\n\t"
                             "stm %[q]!, {r3, r4, r5, r6}\n\t"
                             "cmp %[q], %[e]\n\t"
                             "bne 1b"
                             : [q] "+l"(q)
                             : [w] "l"(w), [e] "l"(q8)
                             : "r3", "r4", "r5", "r6", "cc", "memory");
        }
#else
        fill_word *qe = q + m, *q8 = q + (m & ~(size_t)7);

        /* FXL_OPAQUE between the stores keeps them single STRs (GCC
         * pairs neighbours into STRD, 3 cycles for two words on
         * Cortex-M4 against 1 a STR) */
        while (q < q8) {
            q[0] = w;
            FXL_OPAQUE(q);
            q[1] = w;
            FXL_OPAQUE(q);
            q[2] = w;
            FXL_OPAQUE(q);
            q[3] = w;
            FXL_OPAQUE(q);
            q[4] = w;
            FXL_OPAQUE(q);
            q[5] = w;
            FXL_OPAQUE(q);
            q[6] = w;
            FXL_OPAQUE(q);
            q[7] = w;
            q += 8;
        }
#endif
        while (q < qe)
            *q++ = w;
        i = 2 * m;
    }
#endif
    for (; i < n; i++)
        p[i] = v;
}

void fxli_rgb565_put(const fxl_raster *r, size_t i, int x, int y,
                     fxl_fixed cr, fxl_fixed cg, fxl_fixed cb)
{
    ((uint16_t *)r->pixels)[i] = fxl_rgb565(cr, cg, cb, r->cfg.dither, x, y);
}

/* fxli_rgb565_put on each of n pixels: the packing inline (the per-pixel
 * frame's lit pixels: a call a pixel took about as many instructions as
 * the packing). */
void fxli_rgb565_put_n(const fxl_raster *r, int n, const size_t *i,
                       const int *x, const int *y, const fxl_color *c)
{
    uint16_t *p = (uint16_t *)r->pixels;
    /* thr_row's rows: line y's is tab[y & m] */
    const uint32_t(*tab)[4] = &fxli_dither_thr[r->cfg.dither ? 1 : 0];
    int m = r->cfg.dither ? 3 : 0, j;

    for (j = 0; j < n; j++)
        p[i[j]] = pack565((uint32_t)fxli_clamp01(c[j].r),
                          (uint32_t)fxli_clamp01(c[j].g),
                          (uint32_t)fxli_clamp01(c[j].b),
                          tab[y[j] & m][x[j] & 3]);
}

/* A perspective point's colour clamped to [0, 1] (what the packing
 * needs): the linear steps between two clamped points stay inside. */
static void clamp3(int32_t *c)
{
    int k;

    for (k = 0; k < 3; k++)
        c[k] = fxli_clamp01(c[k]);
}

/* What a g16 triangle's Gouraud spans share, set once a triangle. */
typedef struct {
    const fxl_tri *t;
    uint16_t *pix, *dep;  /* the band's first element */
    size_t width;
    int y0, dither;
    int zsafe;            /* fxli_depth_safe */
    int32_t s1, s2;       /* edge values' per-pixel steps */
    int32_t za, dz1, dz2; /* depth of v[0], v[k] - v[0] */
    uint64_t dzq;         /* depth step, Q32 */
} g565;

/* The start of a Gouraud span of a g16 triangle: the edge values at its
 * first pixel and the depth accumulator there, Q32 (the generic span's Q30
 * accumulator times 4, so that its high word is the depth). */
static FXLI_ALWAYS_INLINE uint64_t span_start_q(const g565 *g, int py, int lo,
                                                int32_t *e1, int32_t *e2,
                                                int32_t *q1, int32_t *q2)
{
    fxli_edges_g32(g->t, lo, py, e1, e2);
    *q1 = fxli_weight_g32(g->t, *e1);
    *q2 = fxli_weight_g32(g->t, *e2);
    /* 0 <= zq < 2^46 (a convex combination: q1 + q2 <= 2^30) */
    return ((uint64_t)((int64_t)g->za * FXL_Q30 + fxli_mul_us64(*q1, g->dz1) +
                       fxli_mul_us64(*q2, g->dz2)))
           << 2;
}

static FXLI_ALWAYS_INLINE uint64_t span_start(const g565 *g, int py, int lo,
                                              int32_t *e1, int32_t *e2)
{
    int32_t q1, q2;

    return span_start_q(g, py, lo, e1, e2, &q1, &q2);
}

/* span_start for a triangle whose depth needs no clamp (g->zsafe), the
 * same value. Without FXL_MUL64 (armv6-m: no 32 x 32 -> 64-bit multiply)
 * the two products q_k dz_k are taken from 32-bit ones, not from
 * fxli_mul_us64's four 16 x 16-bit products with the signs fixed up:
 * the depths are in [1, 65534] (fxli_depth_safe), so |dz_k| <= 65533, and
 * with q_k = 2^15 h_k + l_k (0 <= l_k < 2^15) each of h_k dz_k, l_k dz_k
 * is below 2^15 65533 < 2^31 in magnitude, as is h_1 dz_1 + h_2 dz_2
 * (h_1 + h_2 <= (q_1 + q_2) / 2^15 <= 2^15); the l_k products are summed
 * in 64 bits (up to 2^32). Cortex-M0+: about 60 instructions a span
 * fewer. */
static FXLI_ALWAYS_INLINE uint64_t span_start_safe(const g565 *g, int py,
                                                   int lo, int32_t *e1,
                                                   int32_t *e2)
{
#if FXL_MUL64
    return span_start(g, py, lo, e1, e2);
#else
    uint32_t q1, q2;
    int32_t h, dz1 = g->dz1, dz2 = g->dz2;
    int64_t l;

    fxli_edges_g32(g->t, lo, py, e1, e2);
    /* 0 <= q_k, q_1 + q_2 <= 2^30 (span_start_q) */
    q1 = (uint32_t)fxli_weight_g32(g->t, *e1);
    q2 = (uint32_t)fxli_weight_g32(g->t, *e2);
    h = (int32_t)(q1 >> 15) * dz1 + (int32_t)(q2 >> 15) * dz2;
    l = (int64_t)((int32_t)(q1 & 0x7fffu) * dz1) +
        (int32_t)(q2 & 0x7fffu) * dz2;
    /* 0 <= the sum < 2^46, as span_start_q's */
    return ((uint64_t)((int64_t)g->za * FXL_Q30 + (int64_t)h * 32768 + l))
           << 2;
#endif
}

/* The colour steps of a segment n pixels long between two perspective
 * points (the generic span's seg_step: truncated; n == 1 needs none). */
static FXLI_ALWAYS_INLINE void seg_steps(const int32_t *cur,
                                         const int32_t *end, int n,
                                         int32_t *d)
{
    if (n == FXL_RASTER_SEG) {
        d[0] = (end[0] - cur[0]) / FXL_RASTER_SEG;
        d[1] = (end[1] - cur[1]) / FXL_RASTER_SEG;
        d[2] = (end[2] - cur[2]) / FXL_RASTER_SEG;
    } else if (n >= 2) {
        d[0] = fxli_seg_div(end[0] - cur[0], n);
        d[1] = fxli_seg_div(end[1] - cur[1], n);
        d[2] = fxli_seg_div(end[2] - cur[2], n);
    } else {
        d[0] = d[1] = d[2] = 0;
    }
}

/* The pixels x .. x + n - 1 (n >= 1) of a segment of a span whose depth
 * needs no clamp: depth test and update from zq (Q32, the high word the
 * depth), colours c stepped by d (in [0, 2^16] at every pixel), packed
 * with the row's thresholds. The channels are stepped pre-multiplied by
 * 31, 63, 31 (exact: below 2^22; the unsigned sums wrap back where a step
 * is negative). The index runs from -n up to 0 from the segment's end, so
 * that it is the loop's only counter. Returns zq after the pixels. */
static FXLI_ALWAYS_INLINE uint64_t run565(uint16_t *pix, uint16_t *dep, int x,
                                          int n, uint64_t zq, uint64_t dzq,
                                          const int32_t *c, const int32_t *d,
                                          const uint32_t *thr,
                                          const int dither)
{
    uint32_t R = (uint32_t)c[0] * 31u, G = (uint32_t)c[1] * 63u,
             B = (uint32_t)c[2] * 31u;
    uint32_t dR = (uint32_t)d[0] * 31u, dG = (uint32_t)d[1] * 63u,
             dB = (uint32_t)d[2] * 31u;
    uint16_t *q = dep + x, *qe = q + n;

    for (; q < qe; q++, x++) {
        uint32_t z = (uint32_t)(zq >> 32);
        if (z < *q) {
            uint32_t th = dither ? thr[x & 3] : 32768u;
            *q = (uint16_t)z;
            pix[x] = (uint16_t)((((R + th) >> 16) << 11) |
                                (((G + th) >> 16) << 5) | ((B + th) >> 16));
        }
        zq += dzq;
        /* hides the trip count, so that zq stays the loop's sum: GCC
         * would otherwise compute its value after the loop as zq + n dzq,
         * a 64-bit product (a call on Cortex-M0+) */
        FXL_OPAQUE(q);
        R += dR;
        G += dG;
        B += dB;
    }
    return zq;
}

/* fxli_vary_g in the span's own code (its loads, stores and the call
 * saved), except on armv6-m, where the span's 8 low registers then spill
 * more than the call costs (Cortex-M0+: 0.5 M cycles more a frame). */
#if defined(__ARM_ARCH_6M__)
#define VARY_G fxli_vary_g
#else
#define VARY_G fxli_vary_g_inline
#endif

/* The Gouraud span of a g16 triangle whose depth needs no clamp
 * (fxli_depth_safe: nearly all): the pixels of fxli_draw_span, bit for
 * bit. Colours from fxli_vary_g at the start, every FXL_RASTER_SEG pixels
 * and the last pixel, clamped to [0, 1] there, and stepped linearly between
 * (the steps truncated, as the generic span's seg_step: the pixels between
 * two points stay between them, inside [0, 1]); the last pixel takes its
 * point's colours. Spans are short in a typical mesh (a few pixels), so
 * what a span costs besides its pixels matters as much as the pixels.
 * dither: the Bayer threshold (1) or rounding (0, a constant). */
static FXLI_ALWAYS_INLINE void span_fast(const g565 *g, int py, int lo,
                                         int hi, const int dither)
{
    const fxl_tri *t = g->t;
    size_t row = (size_t)(py - g->y0) * g->width;
    uint16_t *pix = g->pix + row, *dep = g->dep + row;
    int32_t e1, e2, c[2][3], *cur = c[0], *end = c[1];
    uint64_t zq, dzq = g->dzq;
    const uint32_t *thr = thr_row(dither, py);
    int x = lo;
    uint32_t z;

    zq = span_start_safe(g, py, lo, &e1, &e2);
    VARY_G(t, e1, e2, cur);
    clamp3(cur);
    if (hi - lo <= FXL_RASTER_SEG) {
        /* one segment (most spans): straight code, so that the
         * triangle's values are loaded where used, not kept for a loop */
        if (x < hi) {
            int n = hi - x;
            int32_t d[3], *sw;

            VARY_G(t, e1 + n * g->s1, e2 + n * g->s2, end);
            clamp3(end);
            seg_steps(cur, end, n, d);
            zq = run565(pix, dep, x, n, zq, dzq, cur, d, thr, dither);
            x = hi;
            sw = cur;
            cur = end;
            end = sw;
        }
    } else {
        while (x < hi) {
            int n = hi - x < FXL_RASTER_SEG ? hi - x : FXL_RASTER_SEG;
            int32_t d[3], *sw;

            e1 += n * g->s1;
            e2 += n * g->s2;
            fxli_vary_g(t, e1, e2, end);
            clamp3(end);
            seg_steps(cur, end, n, d);
            zq = run565(pix, dep, x, n, zq, dzq, cur, d, thr, dither);
            x += n;
            sw = cur;
            cur = end;
            end = sw;
        }
    }
    /* the last pixel (x == hi): its point's colours */
    z = (uint32_t)(zq >> 32);
    if (z < dep[x]) {
        dep[x] = (uint16_t)z;
        pix[x] = pack565((uint32_t)cur[0], (uint32_t)cur[1],
                         (uint32_t)cur[2], dither ? thr[x & 3] : 32768u);
    }
}

/* The Gouraud span of a g16 triangle whose depth may need the clamp
 * (rare): one pass, colours from fxli_vary_g at the start and every
 * FXL_RASTER_SEG pixels as in span_fast, each pixel's depth clamped as
 * in the generic span, the renderer's dither setting from the table. */
FXLI_NOINLINE static void span_clamp(const g565 *g, int py, int lo, int hi)
{
    const fxl_tri *t = g->t;
    size_t row = (size_t)(py - g->y0) * g->width;
    uint16_t *pix = g->pix + row, *dep = g->dep + row;
    int32_t e1, e2, cur[3], end[3];
    uint64_t zq, dzq = g->dzq;
    /* row 0 of the table rounds */
    const uint32_t *thr = thr_row(g->dither, py);
    int x = lo;

    zq = span_start(g, py, lo, &e1, &e2);
    fxli_vary_g(t, e1, e2, cur);
    clamp3(cur);
    for (;;) {
        int n = hi - x < FXL_RASTER_SEG ? hi - x : FXL_RASTER_SEG, stop;
        int32_t d[3] = {0, 0, 0};
        int32_t cr = cur[0], cg = cur[1], cb = cur[2];

        if (n > 0) {
            e1 += n * g->s1;
            e2 += n * g->s2;
            fxli_vary_g(t, e1, e2, end);
            clamp3(end);
            seg_steps(cur, end, n, d);
        }
        stop = x + (n > 0 ? n : 1);
        for (; x < stop; x++) {
            /* the high word: floor(zq / 2^32) (two's complement), clamped
             * as in the generic span */
            uint32_t zh = (uint32_t)(zq >> 32);
            uint32_t z = zh <= 65535u ? zh : zh >= 0x80000000u ? 0u : 65535u;

            if (z < dep[x]) {
                /* cr, cg, cb in [0, 2^16] */
                dep[x] = (uint16_t)z;
                pix[x] = pack565((uint32_t)cr, (uint32_t)cg, (uint32_t)cb,
                                 thr[x & 3]);
            }
            zq += dzq;
            cr += d[0];
            cg += d[1];
            cb += d[2];
        }
        if (n == 0)
            break;
        cur[0] = end[0];
        cur[1] = end[1];
        cur[2] = end[2];
    }
}

FXLI_NOINLINE static void span_safe_dither(const g565 *g, int py, int lo,
                                           int hi)
{
    span_fast(g, py, lo, hi, 1);
}

FXLI_NOINLINE static void span_safe_round(const g565 *g, int py, int lo,
                                          int hi)
{
    span_fast(g, py, lo, hi, 0);
}

/* What a triangle's rows share (both span kinds). */
static void g565_init(g565 *g, const fxl_tri_ctx *c, const fxl_tri *t)
{
    const fxl_raster *r = c->r;

    g->t = t;
    g->pix = (uint16_t *)r->pixels;
    g->dep = r->depth;
    g->width = (size_t)r->cfg.width;
    g->y0 = c->y0;
    g->dither = r->cfg.dither != 0;
    g->za = t->v[0]->z;
    g->dz1 = t->v[1]->z - g->za;
    g->dz2 = t->v[2]->z - g->za;
    g->dzq = (uint64_t)t->dzq << 2;
}

void fxli_rgb565_rows_gouraud(const fxl_tri_ctx *c, const fxl_tri *t,
                              int py0, int py1)
{
    const fxl_raster *r = c->r;
    fxli_walk w;
    g565 g;
    int py, lo, hi, kind;

    g565_init(&g, c, t);
    g.zsafe = fxli_depth_safe(t);
    g.s1 = -16 * (int32_t)t->e[1].dy;
    g.s2 = -16 * (int32_t)t->e[2].dy;
    kind = !g.zsafe ? 2 : g.dither ? 0 : 1;
    if (t->g32) {
        /* the plane rows' walk (every g16 triangle is g32): the bounds of
         * fxli_walk, fxli_line_span's, from two edges a line, not three,
         * and from fewer divides at the start (fxli_floor_div32_small):
         * Cortex-M0+ frame 9.84 -> 9.75 M instructions, M4 5.04 -> 4.99 M */
        int32_t l32, h32, wm1 = (int32_t)r->cfg.width - 1;
        fxli_pwalk pw;

        fxli_pwalk_init(&pw, t, &py0, &py1);
        for (py = py0; py <= py1; py++) {
            if (!fxli_pwalk_line(&pw, py, wm1, &l32, &h32))
                continue;
            if (kind == 0)
                span_safe_dither(&g, py, (int)l32, (int)h32);
            else if (kind == 1)
                span_safe_round(&g, py, (int)l32, (int)h32);
            else
                span_clamp(&g, py, (int)l32, (int)h32);
        }
        return;
    }
    fxli_walk_init(&w, t, py0, r->cfg.width);
    for (py = py0; py <= py1; py++) {
        if (!fxli_walk_line(&w, &lo, &hi))
            continue;
        /* direct calls: `make stack` follows them */
        if (kind == 0)
            span_safe_dither(&g, py, lo, hi);
        else if (kind == 1)
            span_safe_round(&g, py, lo, hi);
        else
            span_clamp(&g, py, lo, hi);
    }
}

#if FXL_RASTER_AFFINE
/* The rows py0..py1 of a plane triangle (t->plane: fxl_raster_plane.c) in
 * one loop: each line's span from fxli_pwalk (fxli_line_span's bounds,
 * two edge DDAs a line), its pixels the colours of the triangle's
 * screen-space plane, P(x, y) = P0 + x gx + y gy at the span's start (two
 * multiply-adds a channel) and stepped by gx; no perspective point, no
 * divide, no weight. The channels are kept times 31, 63, 31 in units of
 * 2^-FXLI_PLANE_F of Q16.16, modulo 2^32: the value at each pixel is
 * within 7 units (Q16.16) of the plane, which is inside the vertex colours
 * there, so adding the threshold (times 2^10) neither wraps nor leaves
 * 0..31 (0..63): the pixel of that colour clamped to [0, 1]. The depth
 * likewise in Q16 (32 bits), within 0.57 of the exact depth in [1, 65534]
 * (fxl_raster_plane.c): no clamp, no wrap; at most one from span_fast's.
 * swap: the pixel high byte first (FXL_PIXEL_RGB565_SWAP), else native. */
/* fxli_dither_thr (fxl_format.c) for the plane's pixels, from the same
 * FXLI_DITHER_ROWS: a row's four thresholds q 2^11 as q (1..31) in the
 * bytes of one word, byte j that of x & 3 = j, so that th 2^FXLI_PLANE_F
 * is the byte times 2^(11 + F); row 0 the rounding, 32768 = 16 2^11. A
 * pixel takes its byte and rotates the word by one (no table load, no x);
 * the dithered native-order rows take the bytes as constants instead
 * where PLANE_RUN4, and from plane_thq_all where PLANE_M0 (armv6-m).
 * test_plane.c checks the dithered pixels
 * against its own Bayer matrix. */
#define PLANE_W(a, b, c, d) ((a) | (b) << 8 | (c) << 16 | (d) << 24)
static const uint32_t plane_thr[5] = {FXLI_DITHER_ROWS(PLANE_W)};
#undef PLANE_W

/* PLANE_RUN4: the dithered native-order spans of rows_plane with the
 * thresholds as constants. One switch on the line's row (py & 3) and the
 * span's first column (lo & 3) enters one of four loops, one a row, each
 * four copies of the pixel, one a column x & 3, at the first pixel's
 * copy: each copy adds its threshold (the byte q of plane_thr, times
 * 2^(11 + F)) as an immediate operand (Thumb-2: q 2^21 is an 8-bit value
 * shifted; RV32: one lui). No threshold word to rotate or keep: a
 * register fewer and two instructions a pixel (Cortex-M4 frame: 7.65 ->
 * 7.45 M cycles). Not on armv6-m, whose 8 low registers and 8-bit
 * immediates made the Cortex-M0+ frame 0.29 M instructions slower with
 * it, nor at -Os (its sixteen copies of the pixel: about 1.3 KB more
 * code on Cortex-M4): there the rotating word, or on armv6-m with GCC at
 * -O2 PLANE_M0's assembly (below). */
#if defined(__ARM_ARCH_6M__) || defined(__OPTIMIZE_SIZE__)
#define PLANE_RUN4 0
#else
#define PLANE_RUN4 1
#endif

/* One pixel of a PLANE_RUN4 loop (rows_plane's values and pixel), the
 * threshold byte q = (TW >> 8 J) & 255 a constant; then the next pixel,
 * or the span's end (dq reaches de). */
#define PLANE_PIX(TW, J)                                                     \
    do {                                                                     \
        uint32_t z_ = zq >> 16;                                              \
        if (z_ < *dq) {                                                      \
            uint32_t th_ = (((TW) >> (8 * (J))) & 0xffu)                     \
                           << (11 + FXLI_PLANE_F);                           \
            *dq = (uint16_t)z_;                                              \
            *pq = (uint16_t)((((R + th_) >> (16 + FXLI_PLANE_F)) << 11) |  \
                             (((G + th_) >> (16 + FXLI_PLANE_F)) << 5) |   \
                             ((B + th_) >> (16 + FXLI_PLANE_F)));          \
        }                                                                    \
        pq++;                                                                \
        if (++dq == de)                                                      \
            goto span_done;                                                  \
        zq += dz;                                                            \
        R += dR;                                                             \
        G += dG;                                                             \
        B += dB;                                                             \
    } while (0)

/* Row K's loop (thresholds TW): the cases 4 K + (x & 3) of the switch. */
#define PLANE_ROW(K, TW)                                                     \
    case 4 * (K):                                                            \
        for (;;) {                                                           \
            PLANE_PIX(TW, 0);                                                \
            /* fall through */                                               \
    case 4 * (K) + 1:                                                        \
            PLANE_PIX(TW, 1);                                                \
            /* fall through */                                               \
    case 4 * (K) + 2:                                                        \
            PLANE_PIX(TW, 2);                                                \
            /* fall through */                                               \
    case 4 * (K) + 3:                                                        \
            PLANE_PIX(TW, 3);                                                \
        }

/* PLANE_M0 (armv6-m, GCC optimising for speed): the dithered
 * native-order rows of rows_plane in assembly, the lines of the walk and
 * their pixels, the values and the pixels of the C loop below bit for bit
 * (the M0+ frames against host_sim: tests/system/test_mcu.sh). GCC's
 * armv6-m code for the C keeps a few of its values in the 8 low registers
 * and reloads the rest every pixel and every line (the Cortex-M0+ frame's
 * biggest item: 18 instructions of step a pixel where 6 do, about 130 a
 * line for spans of 4 pixels on average). Here the pixel loop has every
 * value in a register for the span: the byte index i (from -2 n up to 0,
 * both rows addressed from their ends, the loop's only count), the two row
 * ends, zq, R, G, B and their steps, and two temporaries. It is four
 * copies of the pixel; copy k takes the threshold of pixel lo + k (mod 4)
 * from the stack, where the span's start pushes four words of its row of
 * plane_thq (a row's four thresholds times 2^(11 + F), then its first three
 * again, so that any four in a row start at column lo & 3): no threshold
 * word to rotate, two loads where the pixel is written (the four taken
 * by one LDM and one PUSH). The depth test is z < d with z = zq >> 16
 * shifted before the load of d, the value then stored (one instruction a
 * written pixel fewer than d 2^16 > zq, which shifted both). The pixel row
 * is addressed from the depth row's end by their distance (one per band),
 * so that a line steps one row address, not two (M0+ frame: 8,054,308 ->
 * 7,989,796 instructions, 10,846,548 -> 10,764,904 cycles, the three
 * together). A line takes zq, R, G, B at lo as v[k] + lo vx[k]
 * (MULS: one cycle) from their values at column 0, v[0..3], stepped a line
 * by v[4..7]; the pixel steps vx stay in r10-r12, lr for all the lines of
 * the block. The line's step takes the depth row, the stride, py and
 * pyend by one LDM and stores the first three by one STM (m0rows puts
 * them together; 2 instructions a line fewer than their loads and
 * stores one by one). The block pushes at most 5 words (the rows' state and the
 * thresholds): fewer than the frame of fxli_pwalk_init, which its
 * function calls outside the block, so the deepest stack path (make
 * stack) is unchanged; sp stays 4-byte aligned (nothing is called inside;
 * an exception entry aligns its own frame on armv6-m), and an interrupt
 * stacks below sp, under the words the block keeps there.
 * The block does not use r7: it is GCC's Thumb frame pointer under
 * -fno-omit-frame-pointer (a common firmware setting for debugging and
 * profiling; GCC defines no macro for it, so the block cannot be left out
 * there), where a clobber of r7 is refused ("r7 cannot be used in asm
 * here") and a saved and restored r7 would leave a profiler's frame walk
 * a wrong pointer while the block runs. Without r7 a written pixel loads
 * its threshold twice (M0+ frame: 9,747,822 -> 9,746,496 instructions,
 * 12,864,510 -> 12,891,363 cycles, against the block with r7). `make test`
 * builds the M0+ library that way and draws the M0+ frames with it
 * (tests/system/test_mcu.sh, cortex-m0plus-fp). r8-r12 and lr are its
 * too: not in position-independent code (__PIC__), where -msingle-pic-base
 * keeps GCC's PIC base in r9 (GCC refuses the clobber; no macro tells that
 * option apart, so every PIC build takes the C). A firmware that reserves
 * one of them by -ffixed-<reg> (r9 as a platform register) must build
 * with FXL_ASM 0 (fxl_config.h): GCC defines no macro for it and does not
 * refuse the clobber (tests/system/test_asm_off.sh checks that FXL_ASM 0
 * leaves no use of r8-r12 in this file's code). */
#if FXL_ASM && defined(__ARM_ARCH_6M__) && defined(__GNUC__) &&              \
    !defined(__clang__) && defined(__OPTIMIZE__) &&                          \
    !defined(__OPTIMIZE_SIZE__) && !defined(__PIC__)
#define PLANE_M0 1
#include <stddef.h>
#define PLANE_Q(a, b, c, d)                                                  \
    {(a) << (11 + FXLI_PLANE_F), (b) << (11 + FXLI_PLANE_F),                 \
     (c) << (11 + FXLI_PLANE_F), (d) << (11 + FXLI_PLANE_F),                 \
     (a) << (11 + FXLI_PLANE_F), (b) << (11 + FXLI_PLANE_F),                 \
     (c) << (11 + FXLI_PLANE_F), 0u}
/* rows of 8 words (the last unused): row y & 3 at 32 (y & 3) bytes */
static const uint32_t plane_thq_all[5][8] = {FXLI_DITHER_ROWS(PLANE_Q)};
#undef PLANE_Q

/* What the assembly reads and steps, at the offsets it names (checked
 * below): the walk (its two edges' b, r, s, sr, e at 0 and 20), v, the
 * depth row of line py (bytes) and the pixel row's distance from it (the
 * same for every line), the rows' stride in bytes, the
 * last column, the line and the segment's last line, the thresholds. */
typedef struct {
    fxli_pwalk w;          /* 0 */
    uint32_t v[8];         /* 48: zq, R, G, B at column 0 of line py,
                              their steps a line */
    uint8_t *drow;         /* 80 */
    int32_t stride;        /* 84 */
    int32_t py, pyend;     /* 88, 92 */
    uint32_t vx[4];        /* 96: zq, R, G, B's steps a pixel */
    uint32_t pdist;        /* 112: pixel row - depth row, bytes mod 2^32 */
    int32_t wm1;           /* 116 */
    const uint32_t *thq;   /* 120: plane_thq_all[1] */
} m0rows;

#define M0_AT(f, off) (offsetof(m0rows, f) == (off))
typedef char m0rows_layout[M0_AT(w.l, 0) && M0_AT(w.r, 20) &&
                                   M0_AT(v, 48) && M0_AT(drow, 80) &&
                                   M0_AT(stride, 84) && M0_AT(py, 88) &&
                                   M0_AT(pyend, 92) && M0_AT(vx, 96) &&
                                   M0_AT(pdist, 112) && M0_AT(wm1, 116) &&
                                   M0_AT(thq, 120) &&
                                   sizeof(fxli_pedge) == 20
                               ? 1
                               : -1];
#undef M0_AT

/* One pixel of the loop: the depth test, the pixel with the threshold at
 * [sp, #OFF], the steps; then the next copy or, at i == 0, the end. Two
 * temporaries (r5, r6; r7 is not the block's, see above): the pixel is
 * built as ((R5 << 6 | G6) << 5) | B5, the threshold consumed by G's sum
 * (G in a high register: ADD's two-operand form) and loaded again for
 * B's. zq in a low register stores its depth in one shift. */
#define PLANE_M0_PIX(OFF, NEXT)                                              \
    "lsrs r5, r4, #16\n\t"  /* z = zq >> 16 */                               \
    "ldrh r6, [r1, r0]\n\t" /* d, the depth there */                         \
    "cmp r5, r6\n\t"                                                         \
    "bhs 2f\n\t"            /* z >= d: not nearer */                         \
    "strh r5, [r1, r0]\n\t"                                                  \
    "ldr r5, [sp, #" OFF "]\n\t" /* th */                                    \
    "adds r6, r5, r3\n\t"                                                    \
    "lsrs r6, r6, #26\n\t"                                                   \
    "lsls r6, r6, #6\n\t"   /* (R + th) >> (16 + F) << 6 */                  \
    "add r5, r8\n\t"                                                         \
    "lsrs r5, r5, #26\n\t"  /* (G + th) >> (16 + F) */                       \
    "orrs r6, r5\n\t"                                                        \
    "lsls r6, r6, #5\n\t"                                                    \
    "ldr r5, [sp, #" OFF "]\n\t" /* th again */                              \
    "add r5, r9\n\t"                                                         \
    "lsrs r5, r5, #26\n\t"  /* (B + th) >> (16 + F) */                       \
    "orrs r6, r5\n\t"                                                        \
    "strh r6, [r2, r0]\n"                                                    \
    "2:\n\t"                                                                 \
    "add r4, r10\n\t"                                                        \
    "add r3, r11\n\t"                                                        \
    "add r8, r12\n\t"                                                        \
    "add r9, lr\n\t"                                                         \
    "adds r0, #2\n\t" NEXT "\n\t"

/* The lines L->py .. L->pyend (at least one; no switch of the walk's
 * edges among them): each line's span as fxli_pwalk_line (the bounds
 * clamped to 0..wm1, then both edges stepped), its pixels, then v[0..3],
 * the rows and py stepped to the next line. Registers: r0-r6 and r8-r12,
 * lr, never r7. The span's code is placed after the line step, so that a
 * line without a pixel takes two branches (both within a conditional
 * branch's 256 bytes) and a line with pixels three. */
static FXLI_ALWAYS_INLINE void plane_rows_m0(m0rows *L)
{
    register m0rows *r0 __asm__("r0") = L;

    __asm__ volatile(
        /* GCC (12) passes armv6-m inline assembly in divided syntax and
         * switches back to unified after it */
        ".syntax unified\n\t"
        "push {r0}\n\t"            /* L, at [sp, #16] in the pixel loop */
        "ldr r1, [r0, #96]\n\t"
        "mov r10, r1\n\t"          /* dz */
        "ldr r1, [r0, #100]\n\t"
        "mov r11, r1\n\t"          /* dR */
        "ldr r1, [r0, #104]\n\t"
        "mov r12, r1\n\t"          /* dG */
        "ldr r1, [r0, #108]\n\t"
        "mov lr, r1\n"             /* dB: the four for all the lines */
        "ldr r6, [sp]\n"           /* L */
        "6:\n\t"                   /* line py, r6 = L */
        "movs r5, r6\n\t"
        "ldm r5!, {r0, r1, r2, r3, r4}\n\t" /* left edge: b, r, s, sr, e */
        "adds r1, r3\n\t"
        "movs r3, r0\n\t"
        "bpl 2f\n\t"
        "movs r3, #0\n"            /* lo = max(b, 0) */
        "2:\n\t"
        "adds r0, r2\n\t"
        "cmp r1, r4\n\t"
        "blt 2f\n\t"
        "subs r1, r4\n\t"
        "subs r0, #1\n"            /* the carry: one off a left bound */
        "2:\n\t"
        "str r0, [r6, #0]\n\t"
        "str r1, [r6, #4]\n\t"
        /* the base in the list: no write-back, r5 = e */
        "ldm r5, {r0, r1, r2, r4, r5}\n\t" /* right edge: b, r, s, sr, e */
        "adds r1, r4\n\t"
        "ldr r4, [r6, #116]\n\t"   /* wm1 */
        "cmp r0, r4\n\t"
        "bge 2f\n\t"
        "movs r4, r0\n"            /* hi = min(b, wm1) */
        "2:\n\t"
        "adds r0, r2\n\t"
        "cmp r1, r5\n\t"
        "blt 2f\n\t"
        "subs r1, r5\n\t"
        "adds r0, #1\n"            /* one onto a right bound */
        "2:\n\t"
        "str r0, [r6, #20]\n\t"
        "str r1, [r6, #24]\n\t"
        "cmp r3, r4\n\t"
        "ble 7f\n"                 /* lo <= hi: the span, after the step */
        "8:\n\t"                   /* the next line */
        "ldr r6, [sp]\n\t"
        "adds r6, #48\n\t"
        "ldm r6!, {r0, r1, r2, r3}\n\t" /* v[0..3] */
        "ldm r6!, {r4, r5}\n\t"
        "adds r0, r4\n\t"
        "adds r1, r5\n\t"
        "ldm r6!, {r4, r5}\n\t"
        "adds r2, r4\n\t"
        "adds r3, r5\n\t"          /* + v[4..7] */
        "subs r6, #32\n\t"
        "stm r6!, {r0, r1, r2, r3}\n\t" /* r6: L + 64 */
        "adds r6, #16\n\t"
        "ldm r6!, {r0, r1, r2, r3}\n\t" /* drow, stride, py, pyend */
        "adds r0, r1\n\t"
        "adds r2, #1\n\t"
        "subs r6, #16\n\t"
        "stm r6!, {r0, r1, r2}\n\t" /* drow + stride, stride, py + 1 */
        "subs r6, #92\n\t"         /* L, for line py */
        "cmp r2, r3\n\t"
        "ble 6b\n\t"
        "b 9f\n"
        "7:\n\t"                   /* the span lo..hi (r3, r4) of line py */
        "ldr r5, [r6, #88]\n\t"
        "lsls r5, r5, #30\n\t"
        "lsrs r5, r5, #25\n\t"     /* 32 (py & 3) */
        "lsls r0, r3, #30\n\t"
        "lsrs r0, r0, #28\n\t"     /* 4 (lo & 3) */
        "adds r5, r0\n\t"
        "ldr r0, [r6, #120]\n\t"
        "adds r5, r0\n\t"          /* the thresholds of lo, lo + 1, ... */
        /* the base in the list: no write-back */
        "ldm r5, {r0, r1, r2, r5}\n\t"
        "push {r0, r1, r2, r5}\n\t" /* lo .. lo + 3 at [sp, #0, 4, 8, 12] */
        "adds r4, #1\n\t"          /* hi + 1 */
        "subs r0, r3, r4\n\t"
        "lsls r0, r0, #1\n\t"      /* i = 2 (lo - hi - 1) */
        "lsls r4, r4, #1\n\t"
        "ldr r1, [r6, #80]\n\t"
        "adds r1, r4\n\t"          /* de: the depth row past hi */
        "ldr r2, [r6, #112]\n\t"
        "adds r2, r1\n\t"          /* pe: the pixel row past hi */
        "mov r5, lr\n\t"
        "muls r5, r3\n\t"
        "ldr r4, [r6, #60]\n\t"
        "adds r5, r4\n\t"
        "mov r9, r5\n\t"           /* B */
        "mov r5, r12\n\t"
        "muls r5, r3\n\t"
        "ldr r4, [r6, #56]\n\t"
        "adds r5, r4\n\t"
        "mov r8, r5\n\t"           /* G */
        "mov r5, r10\n\t"
        "muls r5, r3\n\t"
        "ldr r4, [r6, #48]\n\t"
        "adds r4, r5\n\t"          /* zq */
        "mov r5, r11\n\t"
        "muls r3, r5\n\t"
        "ldr r5, [r6, #52]\n\t"
        "adds r3, r5\n"            /* R */
        "1:\n\t"
        PLANE_M0_PIX("0", "beq 3f")
        PLANE_M0_PIX("4", "beq 3f")
        PLANE_M0_PIX("8", "beq 3f")
        PLANE_M0_PIX("12", "bne 1b")
        "3:\n\t"
        "add sp, #16\n\t"
        "b 8b\n"
        "9:\n\t"
        "add sp, #4"
        : "+l"(r0)
        :
        : "r1", "r2", "r3", "r4", "r5", "r6", "r8", "r9", "r10", "r11",
          "r12", "lr", "cc", "memory");
}
#undef PLANE_M0_PIX

/* rows_plane's dithered native-order rows by plane_rows_m0: the walk's
 * lines up to its switch (fxli_pwalk_switch, in C), then the rest. */
static FXLI_ALWAYS_INLINE void rows_plane_m0(const fxl_tri_ctx *c,
                                             const fxl_tri *t, int py0,
                                             int py1)
{
    const fxl_raster *r = c->r;
    size_t width = (size_t)r->cfg.width;
    m0rows L;
    uint32_t uy;
    size_t row;

    fxli_pwalk_init(&L.w, t, &py0, &py1);
    if (py0 > py1)
        return;
    uy = (uint32_t)py0;
    row = (size_t)(py0 - c->y0) * width;
    /* the plane times 31, 63, 31 modulo 2^32 (rows_plane) */
    L.vx[0] = (uint32_t)t->pzx;
    L.vx[1] = (uint32_t)t->pgx[0] * 31u;
    L.vx[2] = (uint32_t)t->pgx[1] * 63u;
    L.vx[3] = (uint32_t)t->pgx[2] * 31u;
    L.v[4] = (uint32_t)t->pzy;
    L.v[5] = (uint32_t)t->pgy[0] * 31u;
    L.v[6] = (uint32_t)t->pgy[1] * 63u;
    L.v[7] = (uint32_t)t->pgy[2] * 31u;
    L.v[0] = t->pz0 + uy * L.v[4];
    L.v[1] = t->pb[0] * 31u + uy * L.v[5];
    L.v[2] = t->pb[1] * 63u + uy * L.v[6];
    L.v[3] = t->pb[2] * 31u + uy * L.v[7];
    L.drow = (uint8_t *)(r->depth + row);
    /* the same row and column of both bands: a fixed distance apart
     * (as integers: no pointer difference between two objects) */
    L.pdist = (uint32_t)((uintptr_t)r->pixels - (uintptr_t)r->depth);
    L.stride = (int32_t)(2 * width);
    L.wm1 = (int32_t)width - 1;
    L.py = py0;
    L.thq = plane_thq_all[1];
    /* w.ps > py0: the lines above the switch first (one copy of the
     * block) */
    L.pyend = L.w.ps <= py1 ? L.w.ps - 1 : py1;
    for (;;) {
        plane_rows_m0(&L);
        if (L.py > py1)
            break;
        fxli_pwalk_switch(&L.w, L.py);
        L.pyend = py1;
    }
}
#else
#define PLANE_M0 0
#endif

/* PLANE_M4 (armv7e-m: Cortex-M4, M7; GCC optimising for speed, not
 * position-independent): the dithered native-order rows of rows_plane in
 * assembly, the lines of the walk and their pixels, as PLANE_M0 does on
 * armv6-m: the values and the pixels of the C loop below bit for bit (the
 * M4 and M7 frames against host_sim: tests/system/test_mcu.sh). The
 * frame's spans are short (Cortex-M4 frame: 30,833 pixels on 7,571 spans
 * of 8,566 lines of 1,432 triangle rows, 4 pixels a span), so what a line
 * costs besides its pixels matters as much as they do: with only the
 * span's pixels in assembly, GCC's C for the walk and the span's start
 * kept the walk, the rows and the line on the stack and read the
 * triangle's plane every line: 68 instructions from a line's start to
 * the span's TBH and 17 at its end, a third of them loads.
 *
 * Here a line is one LDM of py, pyend, wm1 and the left edge (b, r, s, sr,
 * e: m4rows puts the three just before the walk for that), its bound (BIC)
 * and step, one LDM of the right edge, its step (the carry into the bound by
 * ADC) and bound (a branch to a MOV out of line where b > wm1, rare: not an
 * IT block and a MOV every line), and the stores of both edges' b and r and
 * of py + 1: 27 instructions (a line without a pixel ends there: 995 of the
 * 8,566). A line with pixels then takes zq, R, G, B at (lo, py) as W + py GY
 * + lo GX, one LDRD (W, GY), MUL and UMAAL a channel (UMAAL adds both 32-bit
 * addends to the product: its low word is the C's sum modulo 2^32; MLA is 2
 * cycles on Cortex-M4, UMAAL 1), the rows' addresses from py stride (both
 * rows addressed from pixel hi as [row, i, lsl #1], i from lo - hi up to 0,
 * the loop's only count) and a TBH on k = 4 (lo & 3) + (py & 3) (py with
 * bits 2, 3 from lo by BFI, then AND: one instruction fewer than 4 (py & 3)
 * + (lo & 3)) into one of the four rows' loops (four copies of the pixel
 * each, the thresholds immediates as in PLANE_RUN4) at the copy of column lo
 * & 3: 49 instructions a line in all (Cortex-M4 frame: 5,662,947 ->
 * 5,646,810 cycles, against 51); 9 a rejected pixel, 20 a written one. The
 * pixel steps GX stay in r8-r11 for all the lines of the block; everything
 * else a line needs is loaded again after each span (the pixel loop has
 * every one of r0-r6, r8-r12 and lr) from m4rows, whose address the block
 * keeps at [sp] (one word pushed: fewer than the frame of fxli_pwalk_init,
 * which the function calls outside the block; sp stays 4-byte aligned,
 * nothing is called inside, and an exception entry aligns its own frame).
 * m4rows makes rows_plane_dither's frame 152 bytes on Cortex-M4 (128 with
 * the C walk), not on the deepest path (make stack: fxl_raster_draw's 4,008
 * bytes, through the per-pixel rows, unchanged). Cortex-M4 frame: 4,581,408
 * -> 4,410,395 instructions, 6,386,400 -> 6,135,323 cycles
 * (rows_plane_dither 1,329,428 -> 1,158,415 instructions); Cortex-M7:
 * 4,585,632 -> 4,402,264 instructions. No r7 (GCC's Thumb frame pointer
 * under -fno-omit-frame-pointer: see PLANE_M0; `make test` draws the M4
 * frames built that way too); r9 is one of its registers, hence not under
 * __PIC__ (-msingle-pic-base's PIC base); a firmware that reserves a
 * register by -ffixed-<reg> builds with FXL_ASM 0 (see PLANE_M0). */
#if FXL_ASM && defined(__ARM_ARCH_7EM__) && defined(__thumb2__) &&          \
    defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) &&     \
    !defined(__OPTIMIZE_SIZE__) && !defined(__PIC__)
#define PLANE_M4 1
#include <stddef.h>

/* What the assembly reads and steps, at the offsets it names (checked
 * below; the block addresses it from L + 32, the right edge, after the
 * first LDM): py, pyend and wm1 just before the walk's left edge, so that
 * one LDM takes all eight; then per channel (zq, R, G, B) its value at
 * (0, 0) and its step a line, the plane times 1, 31, 63, 31 modulo 2^32,
 * in pairs for an LDRD; the rows' stride in bytes; the depth and pixel
 * rows of line 0 (the addresses modulo 2^32: line py's pixel hi is at
 * base + py stride + 2 hi). */
typedef struct {
    int32_t py, pyend, wm1; /* 0, 4, 8: this line, the block's last */
    fxli_pwalk w;           /* 12: l at 12, r at 32 */
    uint32_t wg[8];         /* 60: W, GY of zq, R, G, B */
    uint32_t stride;        /* 92 */
    uint32_t dbase, pbase;  /* 96, 100 */
} m4rows;

#define M4_AT(f, off) (offsetof(m4rows, f) == (off))
typedef char m4rows_layout[M4_AT(py, 0) && M4_AT(pyend, 4) &&
                                   M4_AT(wm1, 8) && M4_AT(w.l, 12) &&
                                   M4_AT(w.r, 32) && M4_AT(wg, 60) &&
                                   M4_AT(stride, 92) && M4_AT(dbase, 96) &&
                                   M4_AT(pbase, 100) &&
                                   sizeof(fxli_pedge) == 20 &&
                                   sizeof(void *) == 4
                               ? 1
                               : -1];
#undef M4_AT

/* One pixel with the threshold of row operand N's byte J (its immediate:
 * the assembler takes the byte from the packed row), then the count: at
 * i > 0 the end of the span (the next line), else the steps. Registers:
 * i r1, the rows at hi r3 (depth), r12 (pixels), zq r4, R G B r5 r6 r2,
 * their steps r8-r11, temporaries lr and r0. The channel's shift 26 is
 * 16 + FXLI_PLANE_F (checked below). */
#define M4_TH(N, J) "#(((%c" N " >> (8 * " J ")) & 255) << 21)"
#define M4_PIX(N, J)                                                         \
    "ldrh lr, [r3, r1, lsl #1]\n\t" /* d */                                  \
    "cmp lr, r4, lsr #16\n\t"                                                \
    "bls 2f\n\t"                    /* d <= z: not nearer */                 \
    "lsr lr, r4, #16\n\t"                                                    \
    "strh lr, [r3, r1, lsl #1]\n\t"                                          \
    "add lr, r6, " M4_TH(N, J) "\n\t"                                        \
    "lsr lr, lr, #26\n\t"                                                    \
    "add r0, r5, " M4_TH(N, J) "\n\t"                                        \
    "lsl lr, lr, #5\n\t"                                                     \
    "lsr r0, r0, #26\n\t"                                                    \
    "orr lr, lr, r0, lsl #11\n\t"                                            \
    "add r0, r2, " M4_TH(N, J) "\n\t"                                        \
    "orr lr, lr, r0, lsr #26\n\t"                                            \
    "strh lr, [r12, r1, lsl #1]\n"                                           \
    "2:\n\t"                                                                 \
    "adds r1, #1\n\t"                                                        \
    "bgt .Lm4e%=\n\t"                                                        \
    "add r4, r8\n\t"                                                         \
    "add r5, r9\n\t"                                                         \
    "add r6, r10\n\t"                                                        \
    "add r2, r11\n\t"

/* Row K's loop (its thresholds: operand N): its four copies. */
#define M4_ROW(K, N)                                                         \
    ".Lm4_" K "0%=:\n\t" M4_PIX(N, "0") ".Lm4_" K "1%=:\n\t"               \
    M4_PIX(N, "1") ".Lm4_" K "2%=:\n\t" M4_PIX(N, "2")                     \
    ".Lm4_" K "3%=:\n\t" M4_PIX(N, "3") "b .Lm4_" K "0%=\n\t"

/* The table's entries 4 c .. 4 c + 3: column c (lo & 3) of rows 0..3 */
#define M4_TAB(C)                                                            \
    ".hword (.Lm4_0" C "%= - .Lm4t%=) / 2\n\t"                               \
    ".hword (.Lm4_1" C "%= - .Lm4t%=) / 2\n\t"                               \
    ".hword (.Lm4_2" C "%= - .Lm4t%=) / 2\n\t"                               \
    ".hword (.Lm4_3" C "%= - .Lm4t%=) / 2\n\t"

/* a row's four thresholds q (1..31) packed in one immediate operand, byte
 * j that of x & 3 = j (as plane_thr); q 2^(11 + F) = q 2^21 */
#define M4_Q(a, b, c, d) "i"((a) | (b) << 8 | (c) << 16 | (d) << 24)
typedef char m4_plane_f[FXLI_PLANE_F == 10 ? 1 : -1];

/* The lines L->py .. L->pyend (no switch of the walk's edges among them;
 * none when py > pyend): each line's span as fxli_pwalk_line (the bounds
 * clamped to 0..wm1, then both edges stepped), its pixels; the pixel
 * steps GX (dz, dR, dG, dB) in r8-r11 throughout. Leaves L->py at
 * pyend + 1. Registers: r0-r6, r8-r12, lr, never r7. */
static FXLI_ALWAYS_INLINE void plane_rows_m4(m4rows *L, uint32_t dz,
                                             uint32_t dR, uint32_t dG,
                                             uint32_t dB)
{
    register m4rows *r0 __asm__("r0") = L;
    register uint32_t r8 __asm__("r8") = dz;
    register uint32_t r9 __asm__("r9") = dR;
    register uint32_t r10 __asm__("r10") = dG;
    register uint32_t r11 __asm__("r11") = dB;

    __asm__ volatile(
        ".syntax unified\n\t"
        "push {r0}\n"                 /* L, at [sp] */
        ".Lm4e%=:\n\t"                /* a line's end */
        "ldr lr, [sp]\n"
        ".Lline%=:\n\t"               /* line py, lr = L */
        /* py, pyend, wm1 (r0-r2), the left edge: b r s sr e (r3-r6,
         * r12); lr = L + 32, the right edge, from here on */
        "ldmia lr!, {r0, r1, r2, r3, r4, r5, r6, r12}\n\t"
        "cmp r0, r1\n\t"
        "bgt .Ldone%=\n\t"
        "adds r1, r0, #1\n\t"
        "str r1, [lr, #-32]\n\t"      /* py + 1 */
        "bic r1, r3, r3, asr #31\n\t" /* lo = max(b, 0) */
        "add r3, r5\n\t"
        "add r4, r6\n\t"
        "cmp r4, r12\n\t"
        "itt ge\n\t"
        "subge r4, r4, r12\n\t"
        "subge r3, r3, #1\n\t"        /* the carry: one off a left bound */
        "str r3, [lr, #-20]\n\t"
        "str r4, [lr, #-16]\n\t"
        "ldm lr, {r3, r4, r5, r6, r12}\n\t" /* right edge: b r s sr e */
        "add r4, r6\n\t"
        "cmp r4, r12\n\t"             /* C: r >= e (both in [0, 2^31)) */
        "it cs\n\t"
        "subcs r4, r4, r12\n\t"       /* (no flags in an IT block) */
        "adc r5, r3, r5\n\t"          /* b + s + the carry */
        "str r5, [lr]\n\t"
        "str r4, [lr, #4]\n\t"
        "cmp r3, r2\n\t"
        "bgt .Lclamp%=\n"             /* b > wm1: hi = wm1, out of line */
        ".Lhi%=:\n\t"                 /* hi = min(b, wm1) in r3 */
        "cmp r1, r3\n\t"
        "bgt .Lm4e%=\n\t"             /* lo > hi: no pixel */
        /* the span lo..hi (r1, r3) of line py (r0): zq, R, G, B (r4, r5,
         * r6, r2) = W + py GY + lo GX modulo 2^32 */
        "ldrd r4, r12, [lr, #28]\n\t"
        "mul r12, r0, r12\n\t"
        "umaal r4, r12, r1, r8\n\t"
        "ldrd r5, r12, [lr, #36]\n\t"
        "mul r12, r0, r12\n\t"
        "umaal r5, r12, r1, r9\n\t"
        "ldrd r6, r12, [lr, #44]\n\t"
        "mul r12, r0, r12\n\t"
        "umaal r6, r12, r1, r10\n\t"
        "ldrd r2, r12, [lr, #52]\n\t"
        "mul r12, r0, r12\n\t"
        "umaal r2, r12, r1, r11\n\t"
        "ldr r12, [lr, #60]\n\t"
        "mul r12, r0, r12\n\t"        /* py stride */
        "bfi r0, r1, #2, #2\n\t"
        "and r0, r0, #15\n\t"         /* k = 4 (lo & 3) + (py & 3) */
        "sub r1, r1, r3\n\t"          /* i = lo - hi */
        "add r12, r12, r3, lsl #1\n\t"
        "ldrd r3, lr, [lr, #64]\n\t"  /* dbase, pbase */
        "add r3, r3, r12\n\t"         /* the depth row at hi */
        "add r12, r12, lr\n\t"        /* the pixel row at hi */
        "tbh [pc, r0, lsl #1]\n"
        ".Lm4t%=:\n\t"
        M4_TAB("0") M4_TAB("1") M4_TAB("2") M4_TAB("3")
        M4_ROW("0", "6") M4_ROW("1", "7") M4_ROW("2", "8")
        M4_ROW("3", "9")
        ".Lclamp%=:\n\t"
        "mov r3, r2\n\t"
        "b .Lhi%=\n"
        ".Ldone%=:\n\t"
        "add sp, #4"
        : "+r"(r0)
        : "r"(r8), "r"(r9), "r"(r10), "r"(r11), FXLI_DITHER_ROWS(M4_Q)
        : "r1", "r2", "r3", "r4", "r5", "r6", "r12", "lr", "cc", "memory");
}
#undef M4_TH
#undef M4_PIX
#undef M4_ROW
#undef M4_TAB
#undef M4_Q

/* rows_plane's dithered native-order rows by plane_rows_m4: the walk's
 * lines up to its switch (fxli_pwalk_switch, in C), then the rest. */
static FXLI_ALWAYS_INLINE void rows_plane_m4(const fxl_tri_ctx *c,
                                             const fxl_tri *t, int py0,
                                             int py1)
{
    const fxl_raster *r;
    uint32_t width, y0;
    m4rows L;

    /* c as a value, not only its fields: GCC (12) otherwise passes r and
     * y0 instead of c to rows_plane_dither (IPA-SRA), and the caller's
     * shuffle of the arguments cost the M4 frame 11 k instructions */
    FXL_OPAQUE(c);
    r = c->r;
    width = (uint32_t)r->cfg.width;
    y0 = (uint32_t)c->y0;

    fxli_pwalk_init(&L.w, t, &py0, &py1);
    if (py0 > py1)
        return;
    /* the plane times 1, 31, 63, 31 modulo 2^32 (rows_plane) */
    L.wg[0] = t->pz0;
    L.wg[1] = (uint32_t)t->pzy;
    L.wg[2] = t->pb[0] * 31u;
    L.wg[3] = (uint32_t)t->pgy[0] * 31u;
    L.wg[4] = t->pb[1] * 63u;
    L.wg[5] = (uint32_t)t->pgy[1] * 63u;
    L.wg[6] = t->pb[2] * 31u;
    L.wg[7] = (uint32_t)t->pgy[2] * 31u;
    L.stride = 2u * width;
    /* line py's pixel hi at base + py stride + 2 hi (line y0 the band's
     * first) */
    L.dbase = (uint32_t)(uintptr_t)r->depth - y0 * L.stride;
    L.pbase = (uint32_t)(uintptr_t)r->pixels - y0 * L.stride;
    L.wm1 = (int32_t)width - 1;
    L.py = py0;
    /* w.ps > py0: the lines above the switch first (one copy of the
     * block) */
    L.pyend = L.w.ps <= py1 ? L.w.ps - 1 : py1;
    for (;;) {
        plane_rows_m4(&L, (uint32_t)t->pzx, (uint32_t)t->pgx[0] * 31u,
                      (uint32_t)t->pgx[1] * 63u, (uint32_t)t->pgx[2] * 31u);
        if (L.py > py1)
            break;
        fxli_pwalk_switch(&L.w, L.py);
        L.pyend = py1;
    }
}
#else
#define PLANE_M4 0
#endif

static FXLI_ALWAYS_INLINE void rows_plane(const fxl_tri_ctx *c,
                                          const fxl_tri *t, int py0,
                                          int py1, const int dither,
                                          const int swap)
{
    const fxl_raster *r = c->r;
    size_t width = (size_t)r->cfg.width;
    int32_t wm1 = (int32_t)width - 1;
    /* the plane times 31, 63, 31 modulo 2^32 */
    uint32_t dR = (uint32_t)t->pgx[0] * 31u, dG = (uint32_t)t->pgx[1] * 63u,
             dB = (uint32_t)t->pgx[2] * 31u, dz = (uint32_t)t->pzx;
    uint16_t *prow, *drow;
    fxli_pwalk w;
    int py;

#if PLANE_M0
    if (dither && !swap) {
        rows_plane_m0(c, t, py0, py1);
        return;
    }
#endif
#if PLANE_M4
    if (dither && !swap) {
        rows_plane_m4(c, t, py0, py1);
        return;
    }
#endif
    fxli_pwalk_init(&w, t, &py0, &py1);
    if (py0 > py1)
        return;
    prow = (uint16_t *)r->pixels + (size_t)(py0 - c->y0) * width;
    drow = r->depth + (size_t)(py0 - c->y0) * width;
    for (py = py0; py <= py1; py++, prow += width, drow += width) {
        int32_t lo, hi;
        uint32_t ux, uy = (uint32_t)py, zq, R, G, B;
        uint32_t tw, s;
        uint16_t *dq, *pq;
        int32_t i;

        if (!fxli_pwalk_line(&w, py, wm1, &lo, &hi))
            continue;
        ux = (uint32_t)lo;
        /* modulo 2^32: the values at the pixel are in range */
        zq = t->pz0 + ux * dz + uy * (uint32_t)t->pzy;
        R = t->pb[0] * 31u + ux * dR + uy * ((uint32_t)t->pgy[0] * 31u);
        G = t->pb[1] * 63u + ux * dG + uy * ((uint32_t)t->pgy[1] * 63u);
        B = t->pb[2] * 31u + ux * dB + uy * ((uint32_t)t->pgy[2] * 31u);
        if (PLANE_RUN4 && dither && !swap) {
            /* the row's thresholds as constants (PLANE_RUN4) */
            const uint16_t *de = drow + hi + 1;

            dq = drow + lo;
            pq = prow + lo;
            switch (((uint32_t)py & 3u) << 2 | ((uint32_t)lo & 3u)) {
                PLANE_ROW(0, plane_thr[1])
                PLANE_ROW(1, plane_thr[2])
                PLANE_ROW(2, plane_thr[3])
            default:
                PLANE_ROW(3, plane_thr[4])
            }
        span_done:
            continue;
        }

        /* byte j of tw: the threshold of pixel lo + j (its x & 3) */
        tw = plane_thr[dither ? 1 + (py & 3) : 0];
        s = 8u * ((uint32_t)lo & 3u);
        tw = (tw >> s) | (tw << ((32u - s) & 31u));
        /* i from lo - hi - 1 up to -1: the pixel hi + 1 + i, one count
         * for both rows (fewer live values: one register less) */
        dq = drow + hi + 1;
        pq = prow + hi + 1;
        for (i = lo - hi - 1; i != 0; i++) {
            uint32_t z = zq >> 16;
            if (z < dq[i]) {
                /* the low byte times 2^(11 + F), as two shifts (no
                 * mask: armv6-m builds one from two instructions) */
                uint32_t th = dither ? (tw << 24) >> (13 - FXLI_PLANE_F)
                                     : 1u << (15 + FXLI_PLANE_F);
                uint32_t v = (((R + th) >> (16 + FXLI_PLANE_F)) << 11) |
                             (((G + th) >> (16 + FXLI_PLANE_F)) << 5) |
                             ((B + th) >> (16 + FXLI_PLANE_F));
                dq[i] = (uint16_t)z;
                if (swap) {
                    uint8_t *pb = (uint8_t *)pq;
                    pb[2 * i] = (uint8_t)(v >> 8);
                    pb[2 * i + 1] = (uint8_t)v;
                } else {
                    pq[i] = (uint16_t)v;
                }
            }
            if (dither)
                tw = (tw >> 8) | (tw << 24);
            zq += dz;
            R += dR;
            G += dG;
            B += dB;
        }
    }
}

#undef PLANE_ROW
#undef PLANE_PIX

FXLI_NOINLINE static void rows_plane_dither(const fxl_tri_ctx *c,
                                            const fxl_tri *t, int py0,
                                            int py1)
{
    rows_plane(c, t, py0, py1, 1, 0);
}

FXLI_NOINLINE static void rows_plane_round(const fxl_tri_ctx *c,
                                           const fxl_tri *t, int py0,
                                           int py1)
{
    rows_plane(c, t, py0, py1, 0, 0);
}

void fxli_rgb565_rows_plane(const fxl_tri_ctx *c, const fxl_tri *t, int py0,
                            int py1)
{
    /* direct calls: `make stack` follows them */
    if (c->r->cfg.dither)
        rows_plane_dither(c, t, py0, py1);
    else
        rows_plane_round(c, t, py0, py1);
}

/* The swapped format's: one loop, the dither a variable. */
void fxli_rgb565_swap_rows_plane(const fxl_tri_ctx *c, const fxl_tri *t,
                                 int py0, int py1)
{
    if (c->r->cfg.dither)
        rows_plane(c, t, py0, py1, 1, 1);
    else
        rows_plane(c, t, py0, py1, 0, 1);
}
#endif
