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

#define FXL_Q30 ((int64_t)1 << 30)

typedef struct {
    int64_t dx, dy; /* b - a */
    int64_t ax, ay;
    int64_t bias;   /* 0 on a top or left edge, else 1 */
} fxl_edge;

typedef struct fxl_tri fxl_tri;

/* Fills the triangle's spans on band rows py0..py1. */
typedef void (*fxli_rows_fn)(const fxl_tri_ctx *c, const fxl_tri *t, int py0,
                             int py1);

struct fxl_tri {
    const fxl_svert *v[3];
    fxl_edge e[3];        /* v1->v2, v2->v0, v0->v1 */
    int64_t area, area_s; /* doubled area; area >> rs */
    int rs;
    int back;             /* drawn with the back colours */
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
    int g16;              /* Gouraud with small varyings (fxli_vary_g) */
    int32_t gc0[3], gd1[3], gd2[3]; /* g16: colour of v[0], v[k] - v[0] */
};

/* a / b (truncated like C's), b > 0, exactly; 32-bit divides when b and
 * the quotient fit 32 bits, else the 64-bit divide (fxl_raster_span.c). */
int64_t fxli_div64(int64_t a, int64_t b);

/* g16: the Gouraud colours (0..65535) at the pixel whose edge values (the
 * weights of v[1], v[2] times the area) are e1, e2 (fxl_raster_span.c). */
void fxli_vary_g(const fxl_tri *t, int32_t e1, int32_t e2, int32_t *out);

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
    return (int32_t)(((uint64_t)((uint32_t)e << t->es) * t->inva) >> 31);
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

/* The generic span: any shading, any format (fxl_raster_span.c). */
void fxli_draw_span(const fxl_tri_ctx *c, const fxl_tri *t, int py, int lo,
                    int hi);

#endif
