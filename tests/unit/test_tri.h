/*
 * test_tri.h - triangles set up as fxli_raster_triangle
 * (src/raster/fxl_raster_setup.c) sets them up, for the tests that drive
 * the set-up's and the walks' functions with triangles of their own
 * (test_setup, test_plane, test_raster). A test that sets
 * FXLI_DIV_SMALLQ includes fxl_raster_tri.h (with it) before this.
 */
#ifndef TEST_TRI_H
#define TEST_TRI_H

#include <stdint.h>
#include <string.h>

#include "../../src/raster/fxl_raster_tri.h"

/* The edge from a to b, its bias by the top-left rule: 0 on a top or left
 * edge (dy < 0, or dy = 0 and dx > 0 in the positive orientation), else
 * 1. Coordinates below 2^19 in magnitude (fxl_edge's 32-bit fields). */
static inline void test_edge(fxl_edge *e, const fxl_svert *a,
                             const fxl_svert *b)
{
    e->dx = b->x - a->x;
    e->dy = b->y - a->y;
    e->ax = a->x;
    e->ay = a->y;
    e->bias = (e->dy < 0 || (e->dy == 0 && e->dx > 0)) ? 0 : 1;
}

/* t zeroed, then its vertices from s[0..2] oriented to a positive area
 * (v[0] = s[0]; v[1], v[2] = s[1], s[2], swapped when s's own area is
 * negative) and its edges e[k] from v[k + 1] to v[k + 2] (indices mod 3).
 * Returns s's doubled signed area (1/256 pixel^2); 0: degenerate, t not
 * touched. Every other field of t is 0: the caller sets what it needs. */
static inline int64_t test_tri_orient(fxl_tri *t, const fxl_svert *s)
{
    int64_t A = ((int64_t)s[1].x - s[0].x) * ((int64_t)s[2].y - s[0].y) -
                ((int64_t)s[1].y - s[0].y) * ((int64_t)s[2].x - s[0].x);
    int k;

    if (A == 0)
        return 0;
    memset(t, 0, sizeof *t);
    t->v[0] = &s[0];
    t->v[1] = A > 0 ? &s[1] : &s[2];
    t->v[2] = A > 0 ? &s[2] : &s[1];
    for (k = 0; k < 3; k++)
        test_edge(&t->e[k], t->v[(k + 1) % 3], t->v[(k + 2) % 3]);
    return A;
}

/* The edges of the triangle (x[k], y[k]) (1/16 pixel, depth, w and
 * varyings 0 in sv) as test_tri_orient sets them, g32 when its box is
 * below 2^15 each way; returns 0 for a degenerate one. */
static inline int walk_tri(fxl_tri *t, fxl_svert sv[3], const int32_t x[3],
                           const int32_t y[3])
{
    int64_t xmin = x[0], xmax = x[0], ymin = y[0], ymax = y[0];
    int k;

    memset(sv, 0, 3 * sizeof *sv);
    for (k = 0; k < 3; k++) {
        sv[k].x = x[k];
        sv[k].y = y[k];
        xmin = x[k] < xmin ? x[k] : xmin;
        xmax = x[k] > xmax ? x[k] : xmax;
        ymin = y[k] < ymin ? y[k] : ymin;
        ymax = y[k] > ymax ? y[k] : ymax;
    }
    if (test_tri_orient(t, sv) == 0)
        return 0;
    t->g32 = xmax - xmin < 32768 && ymax - ymin < 32768;
    return 1;
}

/* The first and last lines whose pixel centres (16 py + 8, 1/16 pixel)
 * lie in the box of y[0..2]: first > last when none does. (>> of a
 * negative value: an arithmetic shift on the hosts the tests run on.) */
static inline void box_lines(const int32_t y[3], int *first, int *last)
{
    int32_t ymin = y[0] < y[1] ? y[0] : y[1];
    int32_t ymax = y[0] > y[1] ? y[0] : y[1];

    ymin = ymin < y[2] ? ymin : y[2];
    ymax = ymax > y[2] ? ymax : y[2];
    *first = (int)((ymin - 8 + 15) >> 4);
    *last = (int)((ymax - 8) >> 4);
}

/* The largest range of a colour channel (varyings 0..2) over a, b, c:
 * D of the plane's condition D (wmax - wmin) <= K wmin. */
static inline int64_t test_tri_range(const fxl_svert *a, const fxl_svert *b,
                                     const fxl_svert *c)
{
    int64_t D = 0;
    int j;

    for (j = 0; j < 3; j++) {
        int64_t p = a->v[j], q = b->v[j], r = c->v[j];
        int64_t mn = p < q ? p : q, mx = p > q ? p : q;
        mn = r < mn ? r : mn;
        mx = r > mx ? r : mx;
        D = mx - mn > D ? mx - mn : D;
    }
    return D;
}

/* fxli_plane_setup's signature (the library's, or a test's copy of
 * fxl_raster_plane.c built with other options). */
typedef int (*test_plane_fn)(fxl_tri *t, uint32_t A, int32_t dbx0,
                             int32_t dbx1);

/* t set up from s[0..2] as fxli_raster_triangle sets up a g16 triangle
 * for fxli_plane_setup (test_tri_orient, the area's reciprocal inva and
 * es, the weights' steps a pixel db, the colours v[0..2] of the oriented
 * vertices as gc0, gd1, gd2; besides, back, area, g32, g16, small, n,
 * area_s as the other spans take them); 0 when degenerate or beyond the
 * g32 box (fxli_raster_triangle's cover_rows). */
static inline int test_tri_plane_set_up(fxl_tri *t, const fxl_svert *s)
{
    int32_t xmin = s[0].x, xmax = s[0].x, ymin = s[0].y, ymax = s[0].y;
    int64_t A;
    int k, j;

    for (k = 1; k < 3; k++) {
        xmin = s[k].x < xmin ? s[k].x : xmin;
        xmax = s[k].x > xmax ? s[k].x : xmax;
        ymin = s[k].y < ymin ? s[k].y : ymin;
        ymax = s[k].y > ymax ? s[k].y : ymax;
    }
    if (xmax - xmin >= 32768 || ymax - ymin >= 32768)
        return 0;
    A = test_tri_orient(t, s);
    if (A == 0)
        return 0;
    t->back = A > 0;
    t->area = A > 0 ? A : -A;
    t->area_s = t->area;
    t->g32 = 1;
    t->g16 = 1;
    t->small = 1;
    t->n = 3;
    t->inva = fxli_inva_g32((uint32_t)t->area, &t->es);
    t->db[0] = fxli_step_g32((uint32_t)t->area, t->inva, t->es, t->e[1].dy);
    t->db[1] = fxli_step_g32((uint32_t)t->area, t->inva, t->es, t->e[2].dy);
    for (j = 0; j < 3; j++) {
        t->gc0[j] = t->v[0]->v[j];
        t->gd1[j] = t->v[1]->v[j] - t->v[0]->v[j];
        t->gd2[j] = t->v[2]->v[j] - t->v[0]->v[j];
    }
    return 1;
}

/* fn (fxli_plane_setup or a copy) on t as fxli_raster_triangle calls it:
 * only when the weights' steps a pixel fit (fxli_plane_steps_fit), the
 * area and the steps from t; else no plane (t->plane 0). Returns
 * t->plane, which must be what fn returned. */
static inline int test_tri_plane(test_plane_fn fn, fxl_tri *t)
{
    int p;

    t->plane = 0;
    if (!fxli_plane_steps_fit(t->db[0], t->db[1]))
        return 0;
    p = fn(t, (uint32_t)t->area, (int32_t)t->db[0], (int32_t)t->db[1]);
    return p == t->plane ? p : -1;
}

#endif
