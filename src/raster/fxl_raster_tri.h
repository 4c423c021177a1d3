/*
 * fxl_raster_tri.h - a triangle set up for its spans: what the set-up and
 * span solving (fxl_raster_setup.c), the generic span (fxl_raster_span.c)
 * and each pixel format's specialised spans (fxl_format_*.c) share.
 *
 * Edge functions. Screen coordinates are integers in 1/16 pixel (|x| <
 * 2^19, fxl_raster_clip.c), so E(p) = dx (py - ay) - dy (px - ax) of an
 * edge a->b is exact in 64 bits (< 2^41). Screen-space weights b = E / A
 * (A the doubled area) are Q2.30; perspective weights rw_k = w_min / w_k
 * (Q2.30).
 */
#ifndef FXL_RASTER_TRI_H
#define FXL_RASTER_TRI_H

#include "fxl_raster_internal.h"
#include "fxl_raster_div.h" /* fxli_recip31, fxli_div32_16, fxli_seg_div */

#define FXL_Q30 ((int64_t)1 << 30)

/* 32-bit fields (|coordinates| < 2^19, differences < 2^20): a triangle's
 * set-up stores and the spans load half the words; the products beyond
 * 32 bits are taken in 64 bits where they are formed. */
typedef struct {
    int32_t dx, dy; /* b - a */
    int32_t ax, ay;
    int32_t bias;   /* 0 on a top or left edge, else 1 */
} fxl_edge;

typedef struct fxl_tri fxl_tri;

/* Fills the triangle's spans on band rows py0..py1. */
typedef void (*fxli_rows_fn)(const fxl_tri_ctx *c, const fxl_tri *t, int py0,
                             int py1);

struct fxl_tri {
    /* In the order of the most frequent loads through a pointer: on
     * Cortex-M0+ an LDR/STR's immediate offset reaches 124 bytes, a field
     * beyond costs an instruction more each time (a MOVS of its offset),
     * so the first 128 bytes hold what the walks (e), fxli_vary_g (rw,
     * es, gc0, gd1, gd2: a call every few pixels of a perspective
     * triangle) and fxli_plane_setup read most. */
    const fxl_svert *v[3];
    fxl_edge e[3];        /* v1->v2, v2->v0, v0->v1 */
    int32_t rw[3];        /* perspective weights, Q2.30, in [0, 2^30] */
    /* g32: edge values e (0 <= e <= area < 2^30) are scaled by 2^es so
     * that the area is in [2^29, 2^30); e 2^30 / area is then
     * (e 2^es) inva >> 31 or one less, inva = floor((2^61 - 1) / (area 2^es)) */
    int es;
    int32_t gc0[3], gd1[3], gd2[3]; /* g16: colour of v[0], v[k] - v[0] */
    uint32_t inva;
    int64_t area;         /* doubled area */
    int64_t db[2];        /* per-pixel steps of the weights of v[1], v[2] */
    int64_t dzq;          /* per-pixel step of the depth, Q30 (not set for a
                             plane triangle: its spans take pzx) */
    int64_t area_s;       /* area >> rs */
    int rs;
    int back;             /* drawn with the back colours */
    int affine;           /* all rw are 1: perspective weights = weights */
    int small;            /* every varying's magnitude is below 2^16 */
    int g32;              /* bounding box below 2^15 (1/16 pixel) each way:
                             edge functions inside it fit 32 bits */
    int off, n;           /* varyings interpolated: v[off .. off + n - 1] */
    int g16;              /* Gouraud with small varyings (fxli_vary_g) */
    /* plane (FXL_RASTER_AFFINE, fxli_plane_setup): the colours and the
     * depth as integer linear functions of the pixel, P(x, y) = p0 + x gx
     * + y gy modulo 2^32 at the centre of screen pixel (x, y): colours in
     * units of 2^-FXLI_PLANE_F of a Q16.16 unit (|pgx|, |pgy| < 2^28),
     * the depth in Q16 (|pzx|, |pzy| < 2^31). Within the bounds
     * fxl_raster_plane.c states at the pixel centres inside the triangle
     * (there the value itself is in range: modulo 2^32 loses nothing). */
    int plane;
    uint32_t pb[3], pz0;
    int32_t pgx[3], pgy[3], pzx, pzy;
};

/* Fraction bits of the plane's colours below a Q16.16 unit: colours in
 * [0, 2^16] are below 2^26, times 63 (RGB565 green) below 2^32. */
#define FXLI_PLANE_F 10

/* Sets t->plane (and pb, pgx, pgy, pz0, pzx, pzy) and returns it when
 * g16 triangle t (v, e, es, inva, gc0, gd1, gd2 set) of area A (< 2^30,
 * g32) whose weights' steps a pixel are dbx0, dbx1 (t->db[0], t->db[1]:
 * the caller takes only triangles where they fit int32) may take the
 * plane: its perspective deviation is within the bound fxl_raster_plane.c
 * states, its depth needs no clamp (fxli_depth_safe) and its weights'
 * steps a pixel and a line are below 2^31 (Q2.30). The area and the steps
 * as arguments: fxl_raster_setup.c stores them into t (past the 124 bytes
 * a Cortex-M0+ load reaches in one instruction) only for the other
 * spans. */
int fxli_plane_setup(fxl_tri *t, uint32_t A, int32_t dbx0, int32_t dbx1);

/* Whether the weights' steps a pixel db0, db1 of a g16 triangle are below
 * 2^31 in magnitude, as fxli_plane_setup takes them (else no plane: a
 * weight changing by 2 a pixel, a sliver). */
static inline int fxli_plane_steps_fit(int64_t db0, int64_t db1)
{
    /* db + 2^31 in [0, 2^32) for both, one test of the high words (|db|
     * <= 2^32: no wrap) */
    return ((((uint64_t)db0 + 0x80000000u) | ((uint64_t)db1 + 0x80000000u)) >>
            32) == 0;
}

/* a / b (truncated like C's), b > 0, exactly; 32-bit divides when b and
 * the quotient fit 32 bits, else the 64-bit divide (fxl_raster_span.c). */
int64_t fxli_div64(int64_t a, int64_t b);

/* g16: the Gouraud colours (0..65535) at the pixel whose edge values (the
 * weights of v[1], v[2] times the area) are e1, e2: fxli_vary_g_inline
 * below, as a function (fxl_raster_span.c) for the generic span. */
void fxli_vary_g(const fxl_tri *t, int32_t e1, int32_t e2, int32_t *out);

/* Where the core has no divide instruction (FXLI_VARY_RECIP,
 * fxl_raster_div.h) fxli_vary_g takes its two quotients from a reciprocal
 * (fxli_recip31: a seed and a Newton step, no divide); where it has no
 * count-leading-zeros (M0+, RV32IMAC: a call) its shift from a binary
 * search; the same values either way. */
#if defined(__arm__) && !defined(__ARM_FEATURE_CLZ)
#define FXLI_VARY_NOCLZ 1
#elif defined(__riscv) && !defined(__riscv_zbb)
#define FXLI_VARY_NOCLZ 1
#else
#define FXLI_VARY_NOCLZ 0
#endif

/* Bits of d >= 2^16 (17..32): fxli_clz32 (fxl_internal.h), which is
 * inline where the core has no count-leading-zeros (FXLI_VARY_NOCLZ). */
static inline int fxli_bitlen_hi(uint32_t d)
{
    return 32 - fxli_clz32(d);
}

/* Gouraud colours (0..65535) at the pixel whose edge values
 * (the weights of v[1], v[2] times the area) are e1, e2: perspective-correct
 * like the generic span's vary_at (fxl_raster_span.c), l_k = e_k rw_k /
 * sum(e_j rw_j), but in Q15 from two 32-bit divides (or one reciprocal:
 * FXLI_VARY_RECIP) by the denominator cut to 16 bits (an error of a few
 * 1/65536 of the colour range) and 32-bit products. */
static FXLI_ALWAYS_INLINE void fxli_vary_g_inline(const fxl_tri *t, int32_t e1,
                                               int32_t e2, int32_t *out)
{
    uint32_t s0 = (uint32_t)((int32_t)t->area - e1 - e2) << t->es;
    uint32_t s1 = (uint32_t)e1 << t->es, s2 = (uint32_t)e2 << t->es;
    /* s_k < 2^30, rw_k <= 2^30, sum(s_k) >= 2^29 */
    uint64_t p1 = fxli_umul_wide(s1, (uint32_t)t->rw[1]);
    uint64_t p2 = fxli_umul_wide(s2, (uint32_t)t->rw[2]);
    uint64_t sum = fxli_umul_wide(s0, (uint32_t)t->rw[0]) + p1 + p2;
    uint32_t d = (uint32_t)(sum >> 30), t1 = (uint32_t)(p1 >> 30),
             t2 = (uint32_t)(p2 >> 30);
    int32_t m1, m2;
    int recip = 0; /* FXLI_VARY_RECIP: m1, m2 taken by the reciprocal */

    if (d >= 65536u) {
        int sh = fxli_bitlen_hi(d) - 16; /* d >> sh in [2^15, 2^16), t_k <= d */
        d >>= sh;
        t1 >>= sh;
        t2 >>= sh;
        recip = FXLI_VARY_RECIP;
    } else {
        /* w ratio beyond 2^14: keep 16 bits of the 64-bit values */
        int sh = fxli_bitlen64(sum) - 16;
        if (sh < 0)
            sh = 0;
        d = (uint32_t)(sum >> sh);
        t1 = (uint32_t)(p1 >> sh);
        t2 = (uint32_t)(p2 >> sh);
        if (d < 1)
            d = 1;
    }
    /* t_k <= d < 2^16: t_k 2^15 + d / 2 < 2^32 */
    if (recip) {
        uint32_t r = fxli_recip31(d), rem;
        m1 = (int32_t)fxli_div32_16((t1 << 15) + (d >> 1), d, r, &rem);
        m2 = (int32_t)fxli_div32_16((t2 << 15) + (d >> 1), d, r, &rem);
    } else {
        m1 = (int32_t)(((t1 << 15) + (d >> 1)) / d);
        m2 = (int32_t)(((t2 << 15) + (d >> 1)) / d);
    }
    /* m_k <= 2^15, |v_k - v_0| < 2^16: the products fit 32 bits */
    out[0] = t->gc0[0] + ((m1 * t->gd1[0] + 16384) >> 15) +
             ((m2 * t->gd2[0] + 16384) >> 15);
    out[1] = t->gc0[1] + ((m1 * t->gd1[1] + 16384) >> 15) +
             ((m2 * t->gd2[1] + 16384) >> 15);
    out[2] = t->gc0[2] + ((m1 * t->gd1[2] + 16384) >> 15) +
             ((m2 * t->gd2[2] + 16384) >> 15);
}

/* The edge values of edges e[1] and e[2] at the centre of pixel (x, py)
 * of a g32 triangle (inside: 0 <= e <= area < 2^30). */
static inline void fxli_edges_g32(const fxl_tri *t, int x, int py,
                                  int32_t *e1, int32_t *e2)
{
    const fxl_edge *ea = &t->e[1], *eb = &t->e[2];
    int32_t X = 16 * x + 8, Y = 16 * py + 8;

    *e1 = (int32_t)ea->dx * (Y - (int32_t)ea->ay) -
          (int32_t)ea->dy * (X - (int32_t)ea->ax);
    *e2 = (int32_t)eb->dx * (Y - (int32_t)eb->ay) -
          (int32_t)eb->dy * (X - (int32_t)eb->ax);
}

/* e 2^30 / area for a g32 edge value e, floor or one less (the
 * reciprocal's truncation costs below (e 2^es) 2 / 2^31 < 1). */
static inline int32_t fxli_weight_g32(const fxl_tri *t, int32_t e)
{
    return (int32_t)(fxli_umul_wide((uint32_t)e << t->es, t->inva) >> 31);
}

/* a b exactly for 0 <= a < 2^31 and any int32 b (fxli_smul_wide). */
static inline int64_t fxli_mul_us64(int32_t a, int32_t b)
{
    return fxli_smul_wide(a, b);
}

/* floor(a / b) and ceil(a / b) for 0 < b < 2^31: 32-bit when a fits. */
static inline int64_t fxli_floor_div_e(int64_t a, int64_t b)
{
    if (a >= -(int64_t)0x7fffffff && a <= (int64_t)0x7fffffff) {
        int32_t a32 = (int32_t)a, b32 = (int32_t)b, q = a32 / b32;
        return (a32 % b32 != 0 && a32 < 0) ? (int64_t)q - 1 : q;
    }
    return fxli_floor_div(a, b);
}

static inline int64_t fxli_ceil_div_e(int64_t a, int64_t b)
{
    return -fxli_floor_div_e(-a, b);
}

/* Narrows *lo..*hi (pixels) to where line Y (1/16 pixel) is inside edge e
 * for the edge's R = bias - dx (Y - ay) (32-bit: a g32 triangle). */
static inline void fxli_edge_span32(const fxl_edge *e, int32_t R, int32_t *lo,
                        int32_t *hi)
{
    int32_t d = (int32_t)e->dy, q;

    if (d < 0) {
        /* xs = ax + ceil(R / -dy) */
        int32_t D = -d;
        q = R / D;
        if (R % D != 0 && R > 0)
            q++;
        q = (int32_t)e->ax + q;
        q = (q - 8 + 15) >> 4; /* ceil((xs - 8) / 16) */
        if (q > *lo)
            *lo = q;
    } else if (d > 0) {
        /* xs = ax + floor(-R / dy) */
        int32_t na = -R;
        q = na / d;
        if (na % d != 0 && na < 0)
            q--;
        q = (int32_t)e->ax + q;
        q = (q - 8) >> 4; /* floor((xs - 8) / 16) */
        if (q < *hi)
            *hi = q;
    } else if (R > 0) {
        *hi = *lo - 1; /* above or below a horizontal edge */
    }
}

/* The same in 64 bits (edge functions below 2^41). */
static inline void fxli_edge_span64(const fxl_edge *e, int64_t Y, int64_t *lo,
                        int64_t *hi)
{
    int64_t R = e->bias - e->dx * (Y - e->ay);

    if (e->dy < 0) {
        int64_t xs = e->ax + fxli_ceil_div_e(R, -e->dy);
        int64_t p = (xs - 8 + 15) >> 4; /* ceil((xs - 8) / 16) */
        if (p > *lo)
            *lo = p;
    } else if (e->dy > 0) {
        int64_t xs = e->ax + fxli_floor_div_e(-R, e->dy);
        int64_t p = (xs - 8) >> 4; /* floor((xs - 8) / 16) */
        if (p < *hi)
            *hi = p;
    } else if (R > 0) {
        *hi = *lo - 1; /* above or below a horizontal edge */
    }
}

/* Line py's span: solved from the three edge inequalities by exact
 * floor/ceil division (three divides per line, none per pixel; 32-bit when
 * the operands fit, which is nearly always: the Cortex-M3/M4/M7 and RV32IM
 * divide in hardware). Inline: the span loops call it once a line.
 * Line py's pixels inside the triangle, *lo..*hi within the frame's
 * width; returns whether there are any. The same exact bounds either way:
 * 32-bit arithmetic for a g32 triangle (|dx (Y - ay)| < 2^30 for its
 * rows), 64-bit otherwise. */
static inline int fxli_line_span(const fxl_tri *t, int py, int width, int *lo, int *hi)
{
    int k;

    if (t->g32) {
        int32_t Y = 16 * py + 8, l = 0, h = width - 1, R[3];
        for (k = 0; k < 3; k++)
            R[k] = (int32_t)t->e[k].bias -
                   (int32_t)t->e[k].dx * (Y - (int32_t)t->e[k].ay);
        for (k = 0; k < 3 && l <= h; k++)
            fxli_edge_span32(&t->e[k], R[k], &l, &h);
        *lo = (int)l;
        *hi = (int)h;
    } else {
        int64_t Y = 16 * (int64_t)py + 8, l = 0, h = width - 1;
        for (k = 0; k < 3 && l <= h; k++)
            fxli_edge_span64(&t->e[k], Y, &l, &h);
        *lo = (int)l;
        *hi = (int)h;
    }
    return *lo <= *hi;
}

/* The spans of a triangle line after line, py0, py0 + 1, ...: the bounds
 * of fxli_line_span, bit for bit, without its divides. For a g32 triangle
 * each sloped edge's bound is an exact integer DDA: with N = -R = dx (Y -
 * ay) - bias and D = |dy|, the bound needs floor(N / D); N grows by 16 dx a
 * line, so the quotient q and the remainder r (0 <= r < D) are stepped by
 * floor(16 dx / D) and its remainder, carrying one when r reaches D: two
 * divides an edge at the first line, none after. A horizontal edge keeps R
 * (empty while R > 0). |N| stays below 2^31: |dx|, |Y - ay| < 2^15 + 16
 * over the box's lines and the one after. Other triangles (edge values
 * beyond 32 bits) solve each line by fxli_line_span. */
typedef struct {
    int32_t x;  /* kind 0: xs (lo = ceil((xs - 8) / 16)); 1: xs (hi =
                   floor((xs - 8) / 16)); 2: R */
    int32_t r, sq, sr, d; /* remainder, step's quotient and remainder, D */
    int kind;
} fxli_wedge;

typedef struct {
    fxli_wedge e[3];
    const fxl_tri *t;
    int py, width, dda; /* dda: t->g32 (else fxli_line_span per line) */
} fxli_walk;

/* floor(a / b), b > 0, and the remainder a - b floor(a / b) in [0, b). */
static inline int32_t fxli_floor_div32(int32_t a, int32_t b, int32_t *rem)
{
    int32_t q = a / b, r = a % b;

    if (r < 0) {
        q--;
        r += b;
    }
    *rem = r;
    return q;
}

/* fxli_floor_div32 for 0 < b < 2^27 where the core has no divide
 * instruction (FXLI_VARY_RECIP, Cortex-M0+: a divide is a call of
 * __divsi3, about 36 instructions for these operands, and the argument
 * registers lost to it): the same quotient and remainder, without the
 * divide when the quotient is in -16..15 (|a| < 16 b). The walk's edges
 * (fxli_pedge_init, b = 16 |dy| < 2^20): a step of a few pixels a line
 * at most, a first bound within a few pixels of k; on the frame240
 * bench 48 % of the quotients are 0 or -1 (taken first, two compares),
 * 99 % in -16..15. The rest: with u = a (a >= 0) or -1 - a (a < 0: no
 * overflow), u < 16 b (16 b < 2^31), the quotient's four bits of u / b
 * by compare and subtract of b 8, b 4, b 2, b (restoring division;
 * the first two only when u >= 4 b: 62 % of the frame's quotients past
 * 0 and -1 are in -4..3),
 * leaving u mod b; then floor(a / b) = -1 - floor(u / b) and the
 * remainder b - 1 - u mod b for a < 0 (a = -1 - u). */
#ifndef FXLI_DIV_SMALLQ /* tests/unit/test_plane.c sets it on the host */
#define FXLI_DIV_SMALLQ FXLI_VARY_RECIP
#endif
static inline int32_t fxli_floor_div32_small(int32_t a, int32_t b,
                                             int32_t *rem)
{
#if FXLI_DIV_SMALLQ
    uint32_t u, bu = (uint32_t)b, q;

    if (a >= 0 && a < b) {
        *rem = a;
        return 0;
    }
    if (a < 0 && a >= -b) {
        *rem = a + b; /* in [0, b) */
        return -1;
    }
    u = a < 0 ? (uint32_t)(-1 - a) : (uint32_t)a;
    if (u < bu << 4) {
        q = 0;
        if (u >= bu << 2) {
            if (u >= bu << 3) {
                u -= bu << 3;
                q = 8;
            }
            if (u >= bu << 2) {
                u -= bu << 2;
                q += 4;
            }
        }
        if (u >= bu << 1) {
            u -= bu << 1;
            q += 2;
        }
        if (u >= bu) {
            u -= bu;
            q += 1;
        }
        if (a < 0) {
            *rem = (int32_t)(bu - 1u - u);
            return -1 - (int32_t)q;
        }
        *rem = (int32_t)u;
        return (int32_t)q;
    }
#endif
    return fxli_floor_div32(a, b, rem);
}

/* The walk of triangle t from line py on, in a frame `width` wide. */
static inline void fxli_walk_init(fxli_walk *w, const fxl_tri *t, int py,
                                  int width)
{
    int k;

    w->t = t;
    w->py = py;
    w->width = width;
    w->dda = t->g32;
    if (!w->dda)
        return;
    for (k = 0; k < 3; k++) {
        const fxl_edge *e = &t->e[k];
        fxli_wedge *we = &w->e[k];
        int32_t dx = (int32_t)e->dx, dy = (int32_t)e->dy;
        int32_t R = (int32_t)e->bias -
                    dx * (16 * (int32_t)py + 8 - (int32_t)e->ay);

        if (dy == 0) {
            we->kind = 2;
            we->x = R;
            we->sq = -16 * dx; /* R's step a line */
            we->r = we->sr = 0;
            we->d = 1;
        } else {
            int32_t D = dy < 0 ? -dy : dy;
            int32_t q = fxli_floor_div32(-R, D, &we->r);
            we->sq = fxli_floor_div32(16 * dx, D, &we->sr);
            we->d = D;
            /* dy < 0: xs = ax + ceil(R / D) = ax - q; dy > 0: ax + q */
            we->kind = dy < 0 ? 0 : 1;
            we->x = dy < 0 ? (int32_t)e->ax - q : (int32_t)e->ax + q;
        }
    }
}

/* The current line's span (*lo..*hi within the width; returns whether it
 * has pixels), then the walk moves to the next line. */
static inline int fxli_walk_line(fxli_walk *w, int *lo, int *hi)
{
    int32_t l = 0, h = w->width - 1;
    int k;

    if (!w->dda)
        return fxli_line_span(w->t, w->py++, w->width, lo, hi);
    for (k = 0; k < 3; k++) {
        fxli_wedge *we = &w->e[k];
        int32_t q;

        if (we->kind == 2) {
            if (we->x > 0)
                h = -1;
            we->x += we->sq;
            continue;
        }
        if (we->kind == 0) {
            q = (we->x - 8 + 15) >> 4;
            l = q > l ? q : l;
        } else {
            q = (we->x - 8) >> 4;
            h = q < h ? q : h;
        }
        /* the next line: q += sq + carry */
        q = we->sq;
        we->r += we->sr;
        if (we->r >= we->d) {
            we->r -= we->d;
            q++;
        }
        we->x = we->kind == 0 ? we->x - q : we->x + q;
    }
    w->py++;
    *lo = (int)l;
    *hi = (int)h;
    return l <= h;
}

/* The plane triangles' walk (fxl_format_rgb565.c, fxl_format_rgb888.c):
 * the bounds of fxli_line_span bit for bit, from two edges a line. A
 * sloped edge's bound is a DDA on the pixel itself: with N = dx (Y - ay) -
 * bias, D = |dy| and ax - 8 = 16 k + f (f in 0..15), a right edge's (dy >
 * 0) hi = floor((ax + floor(N / D) - 8) / 16) = k + floor((N + f D) / (16
 * D)) and a left edge's (dy < 0) lo = ceil((ax - floor(N / D) - 8) / 16)
 * = k - floor((N - f D) / (16 D)) (nested floors: floor(floor(m / D) / 16)
 * = floor(m / (16 D))); N grows by 16 dx a line, so the quotient steps by
 * floor(16 dx / (16 D)) and carries one when its remainder reaches 16 D.
 * |N + f D| < 2^31 (|N| < 2^30 + 2^21 over a g32 box's lines, f D <
 * 2^19). A horizontal edge only cuts lines off: a top one (dx > 0) those
 * above it, Y < ay, a bottom one (dx < 0) those on or below it, Y >= ay.
 * Of the three sloped or two with a horizontal one, each line takes one
 * left and one right edge: where one side has two, the upper one above the
 * middle vertex's line y_m and the lower one from there: on a line Y <
 * y_m the pixel centres inside the left edge and the upper right one (the
 * triangle's cross-section there, closed) have the lower right edge's E >
 * 0, so E >= 1 >= its bias (E is 0 on it only at the middle vertex), and
 * likewise below; on Y = y_m either edge gives the same bound (the two
 * meet there with the same bias: both left or both right). */
typedef struct {
    /* b, r; s, sr: in pairs, as the line step loads and stores them */
    int32_t b;     /* this line's bound: lo (a left edge) or hi (right) */
    int32_t r;     /* the quotient's remainder, in [0, e) */
    int32_t s, sr; /* the bound's step a line; the remainder's, in [0, e) */
    int32_t e;     /* 16 D */
} fxli_pedge;

typedef struct {
    fxli_pedge l, r;      /* this line's left and right edges */
    const fxl_edge *next; /* the lower edge of the side with two, or 0 */
    int ps;               /* the first line it takes (> the first line) */
} fxli_pwalk;

/* Edge e's DDA (dy != 0) from line py. Inline everywhere with
 * FXLI_DIV_SMALLQ (GCC otherwise keeps it a call with the shortcut's
 * steps inside: the M0+ frame measured 34 k instructions, 69 k cycles
 * more); elsewhere GCC's choice, as measured on the Cortex-M4. */
#if FXLI_DIV_SMALLQ
#define FXLI_PEDGE_INLINE FXLI_ALWAYS_INLINE
#else
#define FXLI_PEDGE_INLINE inline
#endif
static FXLI_PEDGE_INLINE void fxli_pedge_init(fxli_pedge *p,
                                              const fxl_edge *e, int py)
{
    int32_t dx = (int32_t)e->dx, dy = (int32_t)e->dy;
    int32_t D = dy < 0 ? -dy : dy, E = 16 * D, a8 = (int32_t)e->ax - 8;
    int32_t k = a8 >> 4, f = a8 - 16 * k; /* f in 0..15 */
    int32_t N = dx * (16 * (int32_t)py + 8 - (int32_t)e->ay) -
                (int32_t)e->bias;
    int32_t sq = fxli_floor_div32_small(16 * dx, E, &p->sr);

    p->e = E;
    if (dy > 0) {
        p->b = k + fxli_floor_div32_small(N + f * D, E, &p->r);
        p->s = sq;
    } else {
        p->b = k - fxli_floor_div32_small(N - f * D, E, &p->r);
        p->s = -sq;
    }
}

/* The edge's bound on the next line: the carry adds one to a right
 * edge's quotient (c = 1), so one to its bound, and one to a left edge's,
 * so one off its bound (c = -1). */
static FXLI_ALWAYS_INLINE void fxli_pedge_step(fxli_pedge *p, const int c)
{
#if defined(__ARM_ARCH_6M__)
    /* armv6-m (8 low registers): in locals, each field loaded once and
     * b, r stored once (M0+ frame: 16 k instructions fewer) */
    int32_t b = p->b + p->s, r = p->r + p->sr, e = p->e;

    if (r >= e) {
        r -= e;
        b += c;
    }
    p->b = b;
    p->r = r;
#else
    /* elsewhere in place: GCC then branches around the carry instead of
     * an IT block, which the Cortex-M4 frame measured faster (7.65 M
     * against 7.68 M cycles) */
    p->b += p->s;
    p->r += p->sr;
    if (p->r >= p->e) {
        p->r -= p->e;
        p->b += c;
    }
#endif
}

/* fxli_pwalk_init's general case (a horizontal edge, or a degenerate
 * triangle): the left and right edges in L, R (L[0], R[0] those of the
 * first line), the lines narrowed by the horizontal edges, the switch. */
static inline void fxli_pwalk_classify(fxli_pwalk *w, const fxl_tri *t,
                                       const fxl_edge **L,
                                       const fxl_edge **R, int *py0,
                                       int *py1)
{
    int nl = 0, nr = 0, k;

    for (k = 0; k < 3; k++) {
        const fxl_edge *e = &t->e[k];
        int32_t ay = (int32_t)e->ay;
        if (e->dy < 0) {
            L[nl++] = e;
        } else if (e->dy > 0) {
            R[nr++] = e;
        } else if (e->dx > 0) {
            /* a top edge: lines Y >= ay, py >= ceil((ay - 8) / 16) */
            if (((ay - 8 + 15) >> 4) > *py0)
                *py0 = (ay - 8 + 15) >> 4;
        } else {
            /* a bottom edge: Y <= ay - 1, py <= floor((ay - 9) / 16) (a
             * point, dx == 0, only in a degenerate triangle: never) */
            if (((ay - 9) >> 4) < *py1)
                *py1 = (ay - 9) >> 4;
        }
    }
    if (nl == 0 || nr == 0) {
        *py1 = *py0 - 1; /* degenerate: no line (never for area > 0) */
        return;
    }
    if (nl + nr == 3) {
        /* the side with two edges: the upper one ends at the top vertex
         * (a right edge starts there, a left one ends there), the lower
         * one at the middle vertex, y_m */
        const fxl_edge **two = nl == 2 ? L : R, *up, *low;
        int ym, ps;

        if (nl == 2) {
            int u = two[0]->ay + two[0]->dy < two[1]->ay + two[1]->dy;
            up = two[u ? 0 : 1];
            low = two[u ? 1 : 0];
            ym = low->ay + low->dy;
        } else {
            int u = two[0]->ay < two[1]->ay;
            up = two[u ? 0 : 1];
            low = two[u ? 1 : 0];
            ym = low->ay;
        }
        ps = (ym - 8 + 15) >> 4; /* the first line with Y >= y_m */
        if (ps <= *py0) {
            two[0] = low; /* below y_m from the start */
        } else {
            two[0] = up;
            if (ps <= *py1) {
                w->next = low;
                w->ps = ps;
            }
        }
    }
}

/* The walk of g32 triangle t from line *py0 on; narrows *py0..*py1 by
 * its horizontal edges (none left: *py0 > *py1). */
static inline void fxli_pwalk_init(fxli_pwalk *w, const fxl_tri *t,
                                   int *py0, int *py1)
{
    const fxl_edge *L[3], *R[3];

    w->next = 0;
    w->ps = *py1 + 1;
    if (t->e[0].dy != 0 && t->e[1].dy != 0 && t->e[2].dy != 0) {
        /* no horizontal edge (nearly every triangle): the lone edge of
         * one side, the two of the other (a before b, as the loop below
         * takes them; the dy sum to 0, so both sides have one), without
         * the loop's lists: the same edges, lines and switch */
        const fxl_edge *a, *b, *lone, *up, *low;
        int32_t ym;
        int ps;

        if ((t->e[0].dy < 0) == (t->e[1].dy < 0)) {
            a = &t->e[0];
            b = &t->e[1];
            lone = &t->e[2];
        } else if ((t->e[0].dy < 0) == (t->e[2].dy < 0)) {
            a = &t->e[0];
            b = &t->e[2];
            lone = &t->e[1];
        } else {
            a = &t->e[1];
            b = &t->e[2];
            lone = &t->e[0];
        }
        if (lone->dy > 0) {
            /* two left edges: the upper one ends (its top, ay + dy) at the
             * top vertex, the lower one at the middle vertex */
            int u = a->ay + a->dy < b->ay + b->dy;
            up = u ? a : b;
            low = u ? b : a;
            ym = low->ay + low->dy;
        } else {
            /* two right edges: the upper one starts at the top vertex */
            int u = a->ay < b->ay;
            up = u ? a : b;
            low = u ? b : a;
            ym = low->ay;
        }
        ps = (ym - 8 + 15) >> 4; /* the first line with Y >= y_m */
        if (ps <= *py0) {
            up = low; /* below y_m from the start */
        } else if (ps <= *py1) {
            w->next = low;
            w->ps = ps;
        }
        L[0] = lone->dy > 0 ? up : lone;
        R[0] = lone->dy > 0 ? lone : up;
    } else {
        fxli_pwalk_classify(w, t, L, R, py0, py1);
    }
    if (*py0 > *py1)
        return;
    /* one copy of each edge's set-up for both (inline on armv6-m) */
    fxli_pedge_init(&w->l, L[0], *py0);
    fxli_pedge_init(&w->r, R[0], *py0);
}

/* At line ps: the side with two edges takes its lower one. */
static inline void fxli_pwalk_switch(fxli_pwalk *w, int py)
{
    fxli_pedge_init(w->next->dy < 0 ? &w->l : &w->r, w->next, py);
}

/* Line py of the walk (the line after the last one taken, from the
 * first line fxli_pwalk_init left in *py0 on): its bounds clamped to the
 * frame's columns 0..wm1 in *lo..*hi, and whether it has pixels (lo <=
 * hi); then both edges step to the next line. At line ps the side with
 * two edges first takes its lower one. The one line step of the plane
 * rows of every format (fxl_format_rgb565.c, fxl_format_rgb888.c) and of
 * the RGB565 Gouraud rows (fxli_rgb565_rows_gouraud). */
static FXLI_ALWAYS_INLINE int fxli_pwalk_line(fxli_pwalk *w, int py,
                                              int32_t wm1, int32_t *lo,
                                              int32_t *hi)
{
    if (py == w->ps)
        fxli_pwalk_switch(w, py);
    *lo = w->l.b > 0 ? w->l.b : 0;
    *hi = w->r.b < wm1 ? w->r.b : wm1;
    fxli_pedge_step(&w->l, -1);
    fxli_pedge_step(&w->r, 1);
    return *lo <= *hi;
}

/* The generic span: flat and Gouraud shading, any format
 * (fxl_raster_span.c); per-pixel shading's spans are fxli_lit_rows'. */
void fxli_draw_span(const fxl_tri_ctx *c, const fxl_tri *t, int py, int lo,
                    int hi);

/* Per-pixel shading's rows (FXL_SHADE_PIXEL, any format): the generic
 * span's pixels, with what its spans share set once a triangle
 * (fxl_raster_span.c). */
void fxli_lit_rows(const fxl_tri_ctx *c, const fxl_tri *t, int py0, int py1);

#endif
