/*
 * fxl_format_rgb888.c - the RGB888 pixel format: 3 bytes a pixel, R, G, B,
 * each channel rounded to nearest (no dither: 8 bits leave no visible
 * banding). Its Gouraud rows (rows_gouraud) give the generic span's pixels
 * with the channels pre-multiplied by 255 and stepped.
 */
#include "fxl_format.h"

/* A channel clamped to [0, 1] as 8 bits: c * 255 <= 2^24, exact; + 1/2
 * rounds to nearest. The one definition of the RGB888 packing
 * (fxl_channel8, and put_n's inline). */
static inline uint8_t chan8(fxl_fixed c)
{
    return (uint8_t)((fxli_clamp01(c) * 255 + FXL_HALF) >> 16);
}

uint8_t fxl_channel8(fxl_fixed c)
{
    return chan8(c);
}

void fxli_rgb888_pack(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither,
                      int x, int y, uint8_t px[4])
{
    (void)dither;
    (void)x;
    (void)y;
    px[0] = fxl_channel8(r);
    px[1] = fxl_channel8(g);
    px[2] = fxl_channel8(b);
    px[3] = 0;
}

void fxli_rgb888_fill(void *pixels, size_t n, const uint8_t px[4])
{
    uint8_t *p = (uint8_t *)pixels;
    size_t i;

    for (i = 0; i < n; i++) {
        p[3 * i] = px[0];
        p[3 * i + 1] = px[1];
        p[3 * i + 2] = px[2];
    }
}

void fxli_rgb888_put(const fxl_raster *r, size_t i, int x, int y,
                     fxl_fixed cr, fxl_fixed cg, fxl_fixed cb)
{
    uint8_t *p = (uint8_t *)r->pixels + 3 * i;

    (void)x;
    (void)y;
    p[0] = fxl_channel8(cr);
    p[1] = fxl_channel8(cg);
    p[2] = fxl_channel8(cb);
}

/* fxli_rgb888_put on each of n pixels, the packing inline (the per-pixel
 * frame's lit pixels: no call a pixel). No dither: x and y unread. */
void fxli_rgb888_put_n(const fxl_raster *r, int n, const size_t *i,
                       const int *x, const int *y, const fxl_color *c)
{
    uint8_t *pix = (uint8_t *)r->pixels;
    int j;

    (void)x;
    (void)y;
    for (j = 0; j < n; j++) {
        uint8_t *p = pix + 3 * i[j];
        p[0] = chan8(c[j].r);
        p[1] = chan8(c[j].g);
        p[2] = chan8(c[j].b);
    }
}

/* The pixels x .. stop - 1 of a segment whose two perspective points
 * colours are inside [0, 2^16]: C = c 255 + 1/2 (c in [0, 2^16]: C <
 * 2^24), so that C >> 16 is fxl_channel8(c); no clamp needed (the truncated
 * steps keep the pixels between the points). zq: the depth, Q32, inside
 * 0..65535 (high word). Returns zq after them. */
static FXLI_ALWAYS_INLINE uint64_t run888(uint8_t *pix, uint16_t *dep, int x,
                                     int stop, uint64_t zq, uint64_t dzq,
                                     const int32_t *c, const int32_t *d)
{
    uint32_t R = (uint32_t)c[0] * 255u + 32768u,
             G = (uint32_t)c[1] * 255u + 32768u,
             B = (uint32_t)c[2] * 255u + 32768u;
    /* the unsigned sums wrap back where a step is negative */
    uint32_t dR = (uint32_t)d[0] * 255u, dG = (uint32_t)d[1] * 255u,
             dB = (uint32_t)d[2] * 255u;
    uint8_t *p = pix + 3 * (size_t)x;
    uint16_t *q = dep + x, *e = dep + stop;

    for (; q < e; p += 3, q++) {
        uint32_t z = (uint32_t)(zq >> 32);
        if (z < *q) {
            *q = (uint16_t)z;
            p[0] = (uint8_t)(R >> 16);
            p[1] = (uint8_t)(G >> 16);
            p[2] = (uint8_t)(B >> 16);
        }
        zq += dzq;
        FXL_OPAQUE(zq); /* the loop's sum, not zq + n dzq after it */
        R += dR;
        G += dG;
        B += dB;
    }
    return zq;
}

/* Whether the three colours are in [0, 2^16]. */
static int inside3(const int32_t *v)
{
    return v[0] >= 0 && v[0] <= 65536 && v[1] >= 0 && v[1] <= 65536 &&
           v[2] >= 0 && v[2] <= 65536;
}

/* The generic span's pixels for a g16 Gouraud triangle (fxli_draw_span:
 * fxli_vary_g at the start and every FXL_RASTER_SEG pixels, unclamped,
 * the steps truncated, each pixel clamped and rounded by fxl_channel8; the
 * depth its Q30 accumulator, here Q32 so that the high word is the depth,
 * clamped to 0..65535). A segment whose two points are inside [0, 1] and
 * whose depth needs no clamp goes through run888. */
static void span888(const fxl_tri_ctx *c, const fxl_tri *t, int py, int lo,
                    int hi)
{
    const fxl_raster *r = c->r;
    size_t row = (size_t)(py - c->y0) * (size_t)r->cfg.width;
    uint8_t *pix = (uint8_t *)r->pixels + 3 * row;
    uint16_t *dep = r->depth + row;
    int32_t e1, e2, s1 = -16 * (int32_t)t->e[1].dy,
                    s2 = -16 * (int32_t)t->e[2].dy, q1, q2;
    int32_t za = t->v[0]->z, cur[3], end[3];
    uint64_t zq, dzq = (uint64_t)t->dzq << 2;
    int x = lo, zfast, k;

    fxli_edges_g32(t, lo, py, &e1, &e2);
    q1 = fxli_weight_g32(t, e1);
    q2 = fxli_weight_g32(t, e2);
    zq = ((uint64_t)((int64_t)za * FXL_Q30 + fxli_mul_us64(q1, t->v[1]->z - za) +
                     fxli_mul_us64(q2, t->v[2]->z - za)))
         << 2;
    zfast = fxli_depth_inside(zq, dzq, hi - lo);
    fxli_vary_g(t, e1, e2, cur);
    for (;;) {
        int n = hi - x < FXL_RASTER_SEG ? hi - x : FXL_RASTER_SEG, stop;
        int32_t d[3] = {0, 0, 0};

        if (n > 0) {
            e1 += n * s1;
            e2 += n * s2;
            fxli_vary_g(t, e1, e2, end);
            /* n >= 2: the generic span's seg_step (|end - cur| < 2^16 + 2^9:
             * fxli_vary_g's colours stay within a few units of 0..65535:
             * weights m_k >= 0 summing to at most 2^15 + 1); n == 1: its
             * step is 0, and the one pixel is at cur either way */
            for (k = 0; k < 3; k++)
                d[k] = n == FXL_RASTER_SEG ? (end[k] - cur[k]) / FXL_RASTER_SEG
                       : n >= 2 ? fxli_seg_div(end[k] - cur[k], n)
                                : 0;
        }
        stop = x + (n > 0 ? n : 1);
        if (zfast && inside3(cur) && (n == 0 || inside3(end))) {
            zq = run888(pix, dep, x, stop, zq, dzq, cur, d);
            x = stop;
        }
        for (; x < stop; x++) {
            uint32_t zh = (uint32_t)(zq >> 32);
            uint32_t z = zh <= 65535u ? zh : zh >= 0x80000000u ? 0u : 65535u;

            if (z < dep[x]) {
                uint8_t *p = pix + 3 * (size_t)x;
                dep[x] = (uint16_t)z;
                p[0] = fxl_channel8(cur[0]);
                p[1] = fxl_channel8(cur[1]);
                p[2] = fxl_channel8(cur[2]);
            }
            zq += dzq;
            for (k = 0; k < 3; k++)
                cur[k] += d[k];
        }
        if (n == 0)
            break;
        cur[0] = end[0];
        cur[1] = end[1];
        cur[2] = end[2];
    }
}

void fxli_rgb888_rows_gouraud(const fxl_tri_ctx *c, const fxl_tri *t,
                              int py0, int py1)
{
    fxli_walk w;
    int py, lo, hi;

    fxli_walk_init(&w, t, py0, c->r->cfg.width);
    for (py = py0; py <= py1; py++)
        if (fxli_walk_line(&w, &lo, &hi))
            span888(c, t, py, lo, hi);
}

#if FXL_RASTER_AFFINE
/* 2^23 - 255 2^25 modulo 2^32: the rounding half of the pixel and the
 * bias 2^27 (>> 2, times 255) taken back */
#define PLANE888_ADD (0x800000u - 255u * 0x2000000u)

/* The rows py0..py1 of a plane triangle (fxl_raster_plane.c; as
 * fxl_format_rgb565.c's rows_plane: the walk fxli_pwalk, the plane's
 * values at each span's start): each channel's plane value P (units of
 * 2^-10 of Q16.16, modulo 2^32, p0 + x gx + y gy) is kept biased by 2^27,
 * so that the true value (-7 2^10 < P < 65542 2^10) plus the bias is in
 * (0, 2^28): (P + 2^27) >> 2 is floor(P / 4) + 2^25 exactly, and times 255
 * (modulo 2^32) plus PLANE888_ADD is 255 floor(P / 4) + 2^23, in [0, 2^32)
 * (-7 x 255 x 2^8 + 2^23 > 0, 65542 x 255 x 2^8 + 2^23 < 2^32): its top 8
 * bits are fxl_channel8 of P / 2^10 cut to 2^-8 of a unit and clamped to
 * [0, 1]. The depth as rows_plane's: Q16 in 32 bits. */
void fxli_rgb888_rows_plane(const fxl_tri_ctx *c, const fxl_tri *t, int py0,
                            int py1)
{
    const fxl_raster *r = c->r;
    size_t width = (size_t)r->cfg.width;
    int32_t wm1 = (int32_t)width - 1;
    uint32_t dR = (uint32_t)t->pgx[0], dG = (uint32_t)t->pgx[1],
             dB = (uint32_t)t->pgx[2], dz = (uint32_t)t->pzx;
    uint8_t *prow;
    uint16_t *drow;
    fxli_pwalk w;
    int py;

    fxli_pwalk_init(&w, t, &py0, &py1);
    if (py0 > py1)
        return;
    prow = (uint8_t *)r->pixels + 3 * (size_t)(py0 - c->y0) * width;
    drow = r->depth + (size_t)(py0 - c->y0) * width;
    for (py = py0; py <= py1; py++, prow += 3 * width, drow += width) {
        int32_t lo, hi;
        uint32_t ux, uy = (uint32_t)py, z, R, G, B;
        uint16_t *q, *qe;
        uint8_t *p;

        if (!fxli_pwalk_line(&w, py, wm1, &lo, &hi))
            continue;
        ux = (uint32_t)lo;
        /* modulo 2^32: the values at the pixel are in range */
        z = t->pz0 + ux * dz + uy * (uint32_t)t->pzy;
        R = t->pb[0] + 0x8000000u + ux * dR + uy * (uint32_t)t->pgy[0];
        G = t->pb[1] + 0x8000000u + ux * dG + uy * (uint32_t)t->pgy[1];
        B = t->pb[2] + 0x8000000u + ux * dB + uy * (uint32_t)t->pgy[2];
        p = prow + 3 * (size_t)lo;
        q = drow + lo;
        qe = drow + hi;
        for (; q <= qe; q++, p += 3) {
            uint32_t zz = z >> 16;
            if (zz < *q) {
                *q = (uint16_t)zz;
                p[0] = (uint8_t)(((R >> 2) * 255u + PLANE888_ADD) >> 24);
                p[1] = (uint8_t)(((G >> 2) * 255u + PLANE888_ADD) >> 24);
                p[2] = (uint8_t)(((B >> 2) * 255u + PLANE888_ADD) >> 24);
            }
            z += dz;
            R += dR;
            G += dG;
            B += dB;
        }
    }
}
#endif
