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

    zq = span_start(g, py, lo, &e1, &e2);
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
 * where PLANE_RUN4. test_plane.c checks the dithered pixels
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
 * code on Cortex-M4): there the rotating word. */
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
