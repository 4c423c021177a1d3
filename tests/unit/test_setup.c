/*
 * test_setup.c - the plane's set-up (fxli_plane_setup,
 * src/raster/fxl_raster_plane.c) against a reference written here from
 * its definitions: which g16 triangles take the plane, and the plane's
 * values pb, pgx, pgy, pz0, pzx, pzy, bit for bit.
 *
 * The reference takes every quotient by a 64-bit divide (the library: the
 * area's reciprocal and remainders, no divide) and every sum of products
 * in 64 bits (the library: 32-bit words on armv6-m, dot2_15). Two builds
 * of the set-up are checked: the library as built (on the host its
 * 64-bit sums) and a copy of fxl_raster_plane.c compiled here with
 * FXLI_PLANE_MUL32=1 (the 32-bit words of cores without a 64-bit
 * product), so the host runs the path the Cortex-M0+ takes.
 *
 * The triangles are g32 (fxli_plane_setup's only ones) and oriented as
 * fxli_raster_triangle orients them; their weight steps come from the
 * library's fxli_inva_g32 and fxli_step_g32, which the reference does not
 * use. Random ones of every size up to the g32 box (2047 pixels a side),
 * slivers (the weight steps near and beyond 2^29 and 2^31, the 32-bit
 * path's limit and the plane's), small right triangles (the steps
 * about 2^29, the colours 0 and 65535), tiny ones, ones on the plane
 * condition's edge (D (wmax - wmin) = K wmin and one unit beyond), depths
 * at the plane's limits (1, 65534 in; 0, 65535 out), equal colours.
 * Each kind of outcome must occur: taken by the 32-bit path, taken by
 * the 64-bit one only (a step of 2^29 or more), refused for each reason.
 *
 * And fxli_raster_work (the colours read from the work records) against
 * fxli_raster_triangle (the colours copied into the vertices): the same
 * pixels and depths for random Gouraud triangles, small and beyond the
 * g32 box, both facings, cull on and off.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fixlight/fixlight.h"
#include "../../src/raster/fxl_raster_tri.h"
#include "test_rng.h"
#include "test_tri.h" /* test_tri_orient, test_tri_range */

/* fxl_raster_plane.c again, its 32-bit sums forced on (its external
 * symbols renamed: the library's are linked too) */
#undef FXLI_PLANE_MUL32
#define FXLI_PLANE_MUL32 1
#define fxli_plane_setup plane_setup_mul32
#define fxli_plane_restore plane_restore_mul32
#include "../../src/raster/fxl_raster_plane.c"
#undef fxli_plane_setup
#undef fxli_plane_restore
int plane_setup_mul32(fxl_tri *t, uint32_t A, int32_t dbx0, int32_t dbx1);

#define NRAND 200000

static uint32_t rng = 20261217u;

static uint32_t next(void) { return rng_lcg(&rng) >> 8; /* 24 bits */ }

/* 0 .. n - 1 */
static int32_t below(int32_t n)
{
    uint64_t hi = next(), lo = next();

    return (int32_t)((hi << 24 | lo) % (uint64_t)n);
}

static int32_t colour(void)
{
    int32_t k = below(4);
    return k == 0 ? 0 : k == 1 ? 65535 : below(65536);
}

/* floor(a / 2^s) without relying on >> of a negative value */
static int64_t floor_shift(int64_t a, int s)
{
    int64_t d = (int64_t)1 << s, q = a / d;
    return (a % d != 0 && a < 0) ? q - 1 : q;
}

/* what the reference found */
typedef struct {
    int plane, narrow;
    int why; /* refused: 1 depth, 2 condition, 3 pixel step, 4 line
                step, 5 depth step */
    uint32_t pb[3], pz0;
    int32_t pgx[3], pgy[3], pzx, pzy;
} ref_out;

/* trunc(n 2^30 / A) */
static int64_t q30(int64_t n, int64_t A)
{
    return n * ((int64_t)1 << 30) / A;
}

/* v0 - floor((ox g + oy h + 8) / 16) modulo 2^32 */
static uint32_t base_of(uint32_t v0, int32_t ox, int32_t oy, int64_t g,
                        int64_t h)
{
    int64_t s = floor_shift((int64_t)ox * g + (int64_t)oy * h + 8, 4);
    return v0 - (uint32_t)((uint64_t)s & 0xffffffffu);
}

static int fits31(int64_t v)
{
    return v >= -((int64_t)1 << 31) && v < ((int64_t)1 << 31);
}

/* The plane of oriented triangle t from its vertices and colours alone
 * (fxl_raster_plane.c's statement of the condition and the values). */
static void reference(const fxl_tri *t, ref_out *o)
{
    const fxl_svert *a = t->v[0], *b = t->v[1], *c = t->v[2];
    int64_t A = (int64_t)(b->x - a->x) * (c->y - a->y) -
                (int64_t)(b->y - a->y) * (c->x - a->x);
    int64_t w[3], wmin, wmax, D = 0, K = 256 * FXL_RASTER_AFFINE - 32;
    int64_t dbx0, dbx1, dby0, dby1, zx, zy, dz1, dz2;
    int64_t r19 = FXL_ROUND ? (1 << 19) : 0, r13 = FXL_ROUND ? (1 << 13) : 0;
    int32_t z[3], ox = a->x - 8, oy = a->y - 8;
    int j, k;

    memset(o, 0, sizeof *o);
    assert_true(A > 0);
    w[0] = a->w;
    w[1] = b->w;
    w[2] = c->w;
    z[0] = a->z;
    z[1] = b->z;
    z[2] = c->z;
    wmin = wmax = w[0];
    for (k = 1; k < 3; k++) {
        wmin = w[k] < wmin ? w[k] : wmin;
        wmax = w[k] > wmax ? w[k] : wmax;
    }
    assert_true(wmin > 0); /* clip w >= FXL_W_MIN */
    for (k = 0; k < 3; k++)
        if (z[k] < 1 || z[k] > 65534) {
            o->why = 1;
            return;
        }
    D = test_tri_range(a, b, c);
    if (D * (wmax - wmin) > K * wmin) {
        o->why = 2;
        return;
    }
    /* the weights of v1 and v2: edges v2 -> v0 and v0 -> v1 */
    dbx0 = q30(-16 * (int64_t)(a->y - c->y), A);
    dbx1 = q30(-16 * (int64_t)(b->y - a->y), A);
    dby0 = q30(16 * (int64_t)(a->x - c->x), A);
    dby1 = q30(16 * (int64_t)(b->x - a->x), A);
    if (!fits31(dbx0) || !fits31(dbx1)) {
        o->why = 3;
        return;
    }
    /* the line steps' magnitudes below 2^31 (-2^31 too is refused, as
     * fxl_raster_plane.c states: 16 |dx| >= 2 A) */
    if (!fits31(dby0) || !fits31(dby1) || dby0 == -((int64_t)1 << 31) ||
        dby1 == -((int64_t)1 << 31)) {
        o->why = 4;
        return;
    }
    dz1 = z[1] - z[0];
    dz2 = z[2] - z[0];
    zx = floor_shift(dbx0 * dz1 + dbx1 * dz2 + r13, 14);
    zy = floor_shift(dby0 * dz1 + dby1 * dz2 + r13, 14);
    if (!fits31(zx) || !fits31(zy)) {
        o->why = 5;
        return;
    }
    o->plane = 1;
    o->narrow = dbx0 > -(1 << 29) && dbx0 < (1 << 29) && dbx1 > -(1 << 29) &&
                dbx1 < (1 << 29) && dby0 > -(1 << 29) && dby0 < (1 << 29) &&
                dby1 > -(1 << 29) && dby1 < (1 << 29);
    o->pzx = (int32_t)zx;
    o->pzy = (int32_t)zy;
    o->pz0 = base_of((uint32_t)z[0] << 16, ox, oy, zx, zy);
    for (j = 0; j < 3; j++) {
        int64_t d1 = b->v[j] - a->v[j], d2 = c->v[j] - a->v[j];
        int64_t gx = floor_shift(dbx0 * d1 + dbx1 * d2 + r19, 20);
        int64_t gy = floor_shift(dby0 * d1 + dby1 * d2 + r19, 20);
        assert_true(gx > -(1 << 28) && gx < (1 << 28));
        assert_true(gy > -(1 << 28) && gy < (1 << 28));
        o->pgx[j] = (int32_t)gx;
        o->pgy[j] = (int32_t)gy;
        o->pb[j] = base_of((uint32_t)a->v[j] << FXLI_PLANE_F, ox, oy, gx, gy);
    }
}

/* the outcome counts (each must occur) */
static long n_narrow, n_wide, n_why[6];
static long n_fail;

static void check_one(const fxl_svert *s)
{
    fxl_tri t, u;
    ref_out r;
    int j, pass, pt, pu;

    if (!test_tri_plane_set_up(&t, s))
        return;
    reference(&t, &r);
    u = t;
    pt = test_tri_plane(fxli_plane_setup, &t);
    pu = test_tri_plane(plane_setup_mul32, &u);
    if (r.plane)
        r.narrow ? n_narrow++ : n_wide++;
    else
        n_why[r.why]++;
    pass = t.plane == r.plane && u.plane == r.plane && pt == t.plane &&
           pu == u.plane;
    if (pass && r.plane) {
        pass = t.pzx == r.pzx && t.pzy == r.pzy && t.pz0 == r.pz0 &&
               u.pzx == r.pzx && u.pzy == r.pzy && u.pz0 == r.pz0;
        for (j = 0; j < 3; j++)
            pass = pass && t.pgx[j] == r.pgx[j] && t.pgy[j] == r.pgy[j] &&
                   t.pb[j] == r.pb[j] && u.pgx[j] == r.pgx[j] &&
                   u.pgy[j] == r.pgy[j] && u.pb[j] == r.pb[j];
    }
    if (!pass && n_fail++ < 5) {
        fprintf(stderr,
                "mismatch: (%d,%d,%d,%d) (%d,%d,%d,%d) (%d,%d,%d,%d): "
                "plane ref %d lib %d mul32 %d (why %d); pzx %d %d %d, "
                "pgx0 %d %d %d, pb0 %u %u %u\n",
                (int)s[0].x, (int)s[0].y, (int)s[0].z, (int)s[0].w,
                (int)s[1].x, (int)s[1].y, (int)s[1].z, (int)s[1].w,
                (int)s[2].x, (int)s[2].y, (int)s[2].z, (int)s[2].w, r.plane,
                t.plane, u.plane, r.why, (int)r.pzx, (int)t.pzx, (int)u.pzx,
                (int)r.pgx[0], (int)t.pgx[0], (int)u.pgx[0], (unsigned)r.pb[0],
                (unsigned)t.pb[0], (unsigned)u.pb[0]);
    }
}

/* a vertex at (x, y) with a random depth and colours, w = w */
static void vert(fxl_svert *v, int32_t x, int32_t y, fxl_fixed w)
{
    int32_t k = below(16);

    memset(v, 0, sizeof *v);
    v->x = x;
    v->y = y;
    /* mostly inside the plane's depths, sometimes on and beyond its ends */
    v->z = k == 0 ? 1 : k == 1 ? 65534 : k == 2 ? 0 : k == 3 ? 65535
                                                  : 1 + below(65534);
    v->w = w;
    v->v[0] = colour();
    v->v[1] = colour();
    v->v[2] = colour();
}

/* w of the three vertices: the plane condition at D (wmax - wmin) = K
 * wmin + edge (edge -1, 0: in; 1: out) for the triangle's colour range D,
 * or random near 1 */
static void set_w(fxl_svert *s, int edge_case, int32_t edge)
{
    int64_t D, K = 256 * FXL_RASTER_AFFINE - 32, wmin;
    int j;

    D = test_tri_range(&s[0], &s[1], &s[2]);
    /* mostly w below 8, sometimes about 2^22 (the 32-bit condition's
     * limit on wmin, fxl_raster_plane.c) or far beyond */
    j = below(8);
    wmin = j == 0   ? (1 << 22) - 64 + below(128)
           : j == 1 ? (1 << 21) + below(1 << 28)
                    : FXL_W_MIN + below(8 << 16);
    if (edge_case && D > 0 && edge == 0 && below(2) == 0)
        wmin = D * (wmin / D > 0 ? wmin / D : 1); /* D (wmax - wmin) = K wmin */
    s[0].w = (fxl_fixed)wmin;
    if (edge_case && D > 0) {
        /* the largest wmax - wmin with D (wmax - wmin) <= K wmin + edge */
        int64_t lim = K * wmin + edge;
        int64_t dw = lim >= 0 ? lim / D : -((-lim + D - 1) / D);
        /* w below 2^31 */
        dw = dw > INT32_MAX - 1 - wmin ? INT32_MAX - 1 - wmin : dw;
        s[1].w = (fxl_fixed)(wmin + (dw > 0 ? dw : 0));
        if (edge > 0 && D * (s[1].w - wmin) <= K * wmin)
            s[1].w++; /* one past the limit */
        s[2].w = (fxl_fixed)(wmin + below((int32_t)(s[1].w - wmin) + 1));
    } else {
        s[1].w = (fxl_fixed)(wmin + below((int32_t)(wmin >> 8) + 1));
        s[2].w = (fxl_fixed)(wmin + below((int32_t)(wmin >> 8) + 1));
    }
}

static void random_triangles(void **state)
{
    fxl_svert s[3];
    long i;

    (void)state;
    for (i = 0; i < NRAND; i++) {
        int kind = (int)(i % 6);
        /* the box: log-uniform size 1 .. 2^15 - 1 sixteenths */
        int32_t size = 1 + below((int32_t)1 << (1 + below(15)));
        int32_t bx = below((1 << 19) - 32768) - ((1 << 18) - 16384);
        int32_t by = below((1 << 19) - 32768) - ((1 << 18) - 16384);
        int k;

        size = size > 32767 ? 32767 : size;
        if (kind == 2) {
            /* a sliver: the third vertex near the line of the other two
             * (a few sixteenths off it) */
            int32_t x0 = bx + below(size), y0 = by + below(size);
            int32_t x1 = bx + below(size), y1 = by + below(size);
            int32_t f = below(1025), off = below(9) - 4;
            int32_t x2 = x0 + (int32_t)((int64_t)(x1 - x0) * f / 1024);
            int32_t y2 = y0 + (int32_t)((int64_t)(y1 - y0) * f / 1024);
            int32_t adx = x1 - x0 < 0 ? x0 - x1 : x1 - x0;
            int32_t ady = y1 - y0 < 0 ? y0 - y1 : y1 - y0;

            if (adx > ady)
                y2 += off;
            else
                x2 += off;
            vert(&s[0], x0, y0, 65536);
            vert(&s[1], x1, y1, 65536);
            vert(&s[2], x2, y2, 65536);
        } else if (kind == 5) {
            /* a right triangle with legs p, q of 24..48 sixteenths: the
             * steps 2^34 / p, 2^34 / q about 2^29 (the 32-bit sums' limit),
             * colours at the ends of their range (the sums' largest) */
            int32_t p = (24 + below(25)) * (below(2) ? 1 : -1);
            int32_t q = (24 + below(25)) * (below(2) ? 1 : -1);
            vert(&s[0], bx, by, 65536);
            vert(&s[1], bx + p, by, 65536);
            vert(&s[2], bx, by + q, 65536);
            for (k = 0; k < 3; k++) {
                s[k].v[0] = below(2) ? 65535 : 0;
                s[k].v[1] = below(2) ? 65535 : 0;
            }
        } else if (kind == 3) {
            /* tiny: within a few pixels */
            int32_t m = 1 + below(64);
            for (k = 0; k < 3; k++)
                vert(&s[k], bx + below(m), by + below(m), 65536);
        } else {
            for (k = 0; k < 3; k++)
                vert(&s[k], bx + below(size + 1), by + below(size + 1), 65536);
        }
        if (below(8) == 0) {
            /* equal colours in a channel, or in all */
            for (k = 1; k < 3; k++)
                s[k].v[0] = s[0].v[0];
            if (below(2) == 0)
                for (k = 1; k < 3; k++) {
                    s[k].v[1] = s[0].v[1];
                    s[k].v[2] = s[0].v[2];
                }
        }
        if (kind == 4)
            set_w(s, 1, below(3) - 1);
        else
            set_w(s, 0, 0);
        check_one(s);
    }
    fprintf(stderr,
            "plane: %ld by 32-bit sums, %ld by 64-bit only; refused: depth "
            "%ld, condition %ld, pixel step %ld, line step %ld, depth step "
            "%ld\n",
            n_narrow, n_wide, n_why[1], n_why[2], n_why[3], n_why[4],
            n_why[5]);
    assert_int_equal(n_fail, 0);
#if FXL_RASTER_AFFINE
    /* every outcome occurred (depth step: rare, not required) */
    assert_true(n_narrow > 1000);
    assert_true(n_wide > 10);
    assert_true(n_why[1] > 100 && n_why[2] > 100 && n_why[3] > 100 &&
                n_why[4] > 100);
#endif
}

/* ---- fxli_raster_work against fxli_raster_triangle -------------------- */

#define WW 64 /* the frame, one band */
#define WH 40

/* Draws work-record triangle wv into pix, dep (cleared first), cull as
 * given: by fxli_raster_work (its vertices' colours poisoned: the
 * records' must be the ones read) or by fxli_raster_triangle (the
 * vertices with both faces' colours, as draw_unclipped copied them). */
static void draw_work(const fxl_raster_vertex *const wv[3], int cull,
                      fxl_pixel_format format, int work, uint8_t *pix,
                      uint16_t *dep)
{
    fxl_raster_config cfg;
    fxl_raster r;
    fxl_tri_ctx c;
    fxl_svert s[3];
    int k, j;

    memset(&cfg, 0, sizeof cfg);
    cfg.width = WW;
    cfg.height = WH;
    cfg.band_height = WH;
    cfg.format = format;
    cfg.shading = FXL_SHADE_GOURAUD;
    cfg.cull = cull;
    assert_int_equal(fxl_raster_init(&r, &cfg, pix, dep), FXL_OK);
    fxli_clear_band(&r, 0, WH - 1);
    memset(&c, 0, sizeof c);
    c.r = &r;
    c.y0 = 0;
    c.y1 = WH - 1;
    c.nv = 6;
    c.carry_next = 0xffffffffu;
    for (k = 0; k < 3; k++) {
        s[k].x = wv[k]->sx;
        s[k].y = wv[k]->sy;
        s[k].z = wv[k]->sz;
        s[k].w = wv[k]->w;
        for (j = 0; j < FXL_RV_MAX; j++)
            s[k].v[j] = work ? 0x5a5a5a + 977 * (3 * k + j)
                             : j < 6 ? wv[k]->col[j / 3][j % 3] : 0;
    }
    if (work)
        fxli_raster_work(&c, s, wv);
    else
        fxli_raster_triangle(&c, &s[0], &s[1], &s[2]);
}

/* Random triangles over the frame, small ones (the plane, or the
 * format's Gouraud rows: g16) and ones beyond the g32 box (2^15
 * sixteenths of a pixel each way: the generic span, which reads the
 * vertices' colours), both facings, cull on and off, colours at 0 and
 * 65535 too: fxli_raster_work draws what fxli_raster_triangle draws, bit
 * for bit. */
static void work_records(void **state)
{
    static uint8_t pa[WW * WH * 3], pb[WW * WH * 3];
    static uint16_t da[WW * WH], db[WW * WH];
    fxl_raster_vertex rec[3];
    const fxl_raster_vertex *wv[3] = {&rec[0], &rec[1], &rec[2]};
    long n_wide = 0, n_drawn = 0;
    int i, k, j;

    (void)state;
    for (i = 0; i < 4000; i++) {
        int wide = i % 3 == 0, cull = (i >> 1) & 1;
        fxl_pixel_format format = i % 5 == 0 ? FXL_PIXEL_RGB888
                                             : FXL_PIXEL_RGB565;
        int32_t span = wide ? 200000 : 16 * 48;
        int32_t cx = below(16 * WW), cy = below(16 * WH);

        memset(rec, 0, sizeof rec);
        for (k = 0; k < 3; k++) {
            rec[k].sx = cx + below(2 * span + 1) - span;
            rec[k].sy = cy + below(2 * span + 1) - span;
            rec[k].sz = (uint16_t)(i % 7 == 0 ? below(65536)
                                              : 20000 + below(2000));
            rec[k].w = 65536 + (i % 4 == 0 ? below(1 << 20) : below(2000));
            for (j = 0; j < 3; j++) {
                rec[k].col[0][j] = (uint16_t)colour();
                rec[k].col[1][j] = (uint16_t)colour();
            }
        }
        {
            int32_t xmin = rec[0].sx, xmax = rec[0].sx;
            for (k = 1; k < 3; k++) {
                xmin = rec[k].sx < xmin ? rec[k].sx : xmin;
                xmax = rec[k].sx > xmax ? rec[k].sx : xmax;
            }
            n_wide += xmax - xmin >= 32768;
        }
        draw_work(wv, cull, format, 0, pa, da);
        draw_work(wv, cull, format, 1, pb, db);
        assert_memory_equal(pa, pb, sizeof pa);
        assert_memory_equal(da, db, sizeof da);
        for (k = 0; k < WW * WH; k++)
            if (da[k] != 0xffff) {
                n_drawn++;
                break;
            }
    }
    /* both kinds drawn */
    assert_true(n_wide > 500);
    assert_true(n_drawn > 1000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_triangles),
        cmocka_unit_test(work_records),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
