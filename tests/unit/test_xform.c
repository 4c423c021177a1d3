/*
 * test_xform.c - the vertex pass's matrix rows (src/raster/fxl_raster_xform.h)
 * give fxl_mat4_apply()'s bits: each Q16.16 product rounded on its own
 * ((a b + 2^15) >> 16, FXL_ROUND 1), the rounded products summed exactly,
 * the sum saturated to 32 bits. The reference is that arithmetic written
 * out here in plain 64-bit C (the host's 64-bit product), so the FXL_MUL64=0
 * build checks the 16-bit-piece products against it, and every build the
 * w = 1 and frustum shortcuts and the two-word saturation test. Random
 * values of every magnitude, the extremes (INT32_MIN, INT32_MAX, 0, +-1.0)
 * and sums that saturate either way. The fast rows of a limited range (the
 * 32-bit words, their quick test, the prescaled words of FXL_MUL64) in one
 * table-driven test (test_ranges): at the edges of each range the
 * reference's bits, and each range's tests refuse one step beyond it. And
 * fxli_project (the viewport
 * transform's three floor divisions: 32-bit divides when the numerators
 * fit, one divlu for a depth between the planes, else the 64-bit floor)
 * against the divisions done plainly here (and its reciprocal for w in
 * [0.5, 128.0], with every edge of its 32-bit quotients: test_project_edges).
 * And fxli_front, the facing test the bins and the cull use
 * (the FXL_MUL64=0 build: its 32-bit products and fxli_front_wide beyond
 * them), against the doubled area in plain 64-bit C.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "raster/fxl_raster_xform.h"
#include "test_rng.h"

#define N 200000

static uint64_t rng = 0x2545f4914f6cdd1dull;
static uint64_t next(void) { return rng_xs64(&rng); }

/* a 32-bit value: one in eight an extreme, else random sign and bit length */
static int32_t any32(void)
{
    static const int32_t edge[8] = {INT32_MIN, INT32_MAX, 0, 1, -1, 65536, -65536, 32768};
    int bits;
    int64_t v;

    if ((next() & 7) == 0)
        return edge[next() & 7];
    bits = 1 + (int)(next() % 31);
    v = (int64_t)(next() & (((uint64_t)1 << bits) - 1));
    return (int32_t)((next() & 1) ? -v : v);
}

static int64_t ref_qmul(int32_t a, int32_t b)
{
    int64_t p = (int64_t)a * b;
#if FXL_ROUND
    p += 32768;
#endif
    return p >> 16; /* arithmetic: FXL_ASSERT_ARITH_SHIFT */
}

static int32_t ref_sat(int64_t s)
{
    return s > INT32_MAX ? INT32_MAX : s < INT32_MIN ? INT32_MIN : (int32_t)s;
}

/* out = m (v, w), the reference */
static void ref_apply(const fxl_mat4 *m, const int32_t v[4], int32_t out[4])
{
    int i, j;

    for (i = 0; i < 4; i++) {
        int64_t s = 0;
        for (j = 0; j < 4; j++)
            s += ref_qmul(m->m[i][j], v[j]);
        out[i] = ref_sat(s);
    }
}

static void random_matrix(fxl_mat4 *m, int frustum)
{
    int i, j;

    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            m->m[i][j] = any32();
    if (frustum)
        m->m[0][1] = m->m[1][0] = m->m[2][0] = m->m[2][1] = m->m[3][0] = m->m[3][1] = 0;
}

static void test_qmul_sat(void **state)
{
    long i;

    (void)state;
    for (i = 0; i < N; i++) {
        int32_t a = any32(), b = any32();
        int64_t s = (int64_t)any32() * (int64_t)(next() % 5) + ref_qmul(a, b);
        if (fxli_qmul_round(a, b) != ref_qmul(a, b))
            fail_msg("fxli_qmul_round(%ld, %ld) = %lld, want %lld", (long)a, (long)b,
                     (long long)fxli_qmul_round(a, b), (long long)ref_qmul(a, b));
        if (fxli_sat32_fast(s) != ref_sat(s))
            fail_msg("fxli_sat32_fast(%lld) = %ld, want %ld", (long long)s,
                     (long)fxli_sat32_fast(s), (long)ref_sat(s));
    }
}

/* fxli_apply_point, fxli_clip_any (w = 1) and fxl_mat4_apply_point,
 * fxl_mat4_apply (the library's, any w) against the reference */
static void test_rows(void **state)
{
    long i;
    int k;

    (void)state;
    for (i = 0; i < N / 4; i++) {
        fxl_mat4 m;
        fxl_vec3 p, o3, l3;
        fxl_vec4 v4, o4;
        int32_t v[4], want[4], clip[4];
        random_matrix(&m, 0);
        v[0] = p.x = v4.x = any32();
        v[1] = p.y = v4.y = any32();
        v[2] = p.z = v4.z = any32();
        v[3] = FXL_ONE;
        ref_apply(&m, v, want);
        fxli_apply_point(&m, &p, &o3);
        fxl_mat4_apply_point(&m, &p, &l3);
        fxli_clip_any(&m, &p, clip);
        for (k = 0; k < 4; k++)
            if (clip[k] != want[k])
                fail_msg("fxli_clip_any row %d: %ld, want %ld", k, (long)clip[k], (long)want[k]);
        if (o3.x != want[0] || o3.y != want[1] || o3.z != want[2] || l3.x != want[0] ||
            l3.y != want[1] || l3.z != want[2])
            fail_msg("apply_point: (%ld %ld %ld) / (%ld %ld %ld), want (%ld %ld %ld)",
                     (long)o3.x, (long)o3.y, (long)o3.z, (long)l3.x, (long)l3.y, (long)l3.z,
                     (long)want[0], (long)want[1], (long)want[2]);
        v[3] = v4.w = any32();
        ref_apply(&m, v, want);
        fxl_mat4_apply(&m, &v4, &o4);
        if (o4.x != want[0] || o4.y != want[1] || o4.z != want[2] || o4.w != want[3])
            fail_msg("fxl_mat4_apply: (%ld %ld %ld %ld), want (%ld %ld %ld %ld)", (long)o4.x,
                     (long)o4.y, (long)o4.z, (long)o4.w, (long)want[0], (long)want[1],
                     (long)want[2], (long)want[3]);
    }
}

/* fxli_is_frustum and fxli_clip_frustum: the projection's six products */
static void test_frustum(void **state)
{
    static const int zero[6][2] = {{0, 1}, {1, 0}, {2, 0}, {2, 1}, {3, 0}, {3, 1}};
    long i;
    int k;

    (void)state;
    for (i = 0; i < N / 4; i++) {
        fxl_mat4 m;
        fxl_vec3 e;
        int32_t v[4], want[4], clip[4];
        random_matrix(&m, 1);
        assert_true(fxli_is_frustum(&m));
        v[0] = e.x = any32();
        v[1] = e.y = any32();
        v[2] = e.z = any32();
        v[3] = FXL_ONE;
        ref_apply(&m, v, want);
        fxli_clip_frustum(&m, &e, clip);
        for (k = 0; k < 4; k++)
            if (clip[k] != want[k])
                fail_msg("fxli_clip_frustum row %d: %ld, want %ld", k, (long)clip[k],
                         (long)want[k]);
        /* any one of the six entries nonzero: not a frustum */
        k = (int)(next() % 6);
        m.m[zero[k][0]][zero[k][1]] = 1 + (int32_t)(next() & 0xffff);
        assert_false(fxli_is_frustum(&m));
    }
}

/* a value within +-2^30, often at the bounds */
static int32_t small30(void)
{
    int32_t v = any32();

    if ((next() & 7) == 0)
        return (next() & 1) ? (int32_t)1 << 30 : -((int32_t)1 << 30);
    return v / 2; /* |v| <= 2^30 */
}

/* The rows of small entries (all within +-2^30): fxli_apply_point_small and
 * fxli_clip_frustum_small against the reference; fxli_small3x3 and
 * fxli_small_frustum accept them and refuse one entry beyond. */
static void test_small(void **state)
{
    static const int fr[6][2] = {{0, 0}, {0, 2}, {1, 1}, {1, 2}, {2, 2}, {3, 2}};
    long i;
    int k, j;

    (void)state;
    for (i = 0; i < N / 4; i++) {
        fxl_mat4 m;
        fxl_vec3 p, o3;
        int32_t v[4], want[4], clip[4];
        random_matrix(&m, 1);
        for (k = 0; k < 3; k++)
            for (j = 0; j < 3; j++)
                m.m[k][j] = small30();
        m.m[3][2] = small30();
        m.m[0][1] = m.m[1][0] = m.m[2][0] = m.m[2][1] = 0; /* a frustum again */
        assert_true(fxli_is_frustum(&m));
        assert_true(fxli_small3x3(&m));
        assert_true(fxli_small_frustum(&m));
        v[0] = p.x = any32();
        v[1] = p.y = any32();
        v[2] = p.z = any32();
        v[3] = FXL_ONE;
        ref_apply(&m, v, want);
        fxli_clip_frustum_small(&m, &p, clip);
        for (k = 0; k < 4; k++)
            if (clip[k] != want[k])
                fail_msg("fxli_clip_frustum_small row %d: %ld, want %ld", k, (long)clip[k],
                         (long)want[k]);
        for (k = 0; k < 3; k++)
            for (j = 0; j < 3; j++)
                m.m[k][j] = small30();
        ref_apply(&m, v, want);
        fxli_apply_point_small(&m, &p, &o3);
        if (o3.x != want[0] || o3.y != want[1] || o3.z != want[2])
            fail_msg("fxli_apply_point_small: (%ld %ld %ld), want (%ld %ld %ld)", (long)o3.x,
                     (long)o3.y, (long)o3.z, (long)want[0], (long)want[1], (long)want[2]);
        /* one entry just beyond */
        k = (int)(next() % 6);
        j = (next() & 1) ? ((int32_t)1 << 30) + 1 + (int32_t)(next() % 1000)
                         : -((int32_t)1 << 30) - 1 - (int32_t)(next() % 1000);
        m.m[fr[k][0]][fr[k][1]] = j;
        assert_false(fxli_small_frustum(&m));
        if (fr[k][0] < 3)
            assert_false(fxli_small3x3(&m));
    }
}

/* an entry of a row of the 32-bit words: |e >> 16| = h, the low half any */
static int32_t narrow_entry(int32_t h, int neg)
{
    int32_t lo = (int32_t)(next() & 0xffffu);

    /* (-h 2^16 + lo) >> 16 = -h: lo adds within one step */
    if (neg && h > 0)
        return (-h) * 65536 + lo;
    return h * 65536 + lo;
}

/* the three |e >> 16| of a row, summing to at most 60 (often exactly) */
static void narrow_budget(int32_t h[3], int n)
{
    int32_t left = (next() & 1) ? 60 : (int32_t)(next() % 61);
    int k;

    for (k = 0; k < n; k++) {
        h[k] = k == n - 1 ? left : (int32_t)(next() % (uint64_t)(left + 1));
        left -= h[k];
    }
}

/* a value within [lo, hi], often an end */
static int32_t pick(int32_t lo, int32_t hi)
{
    switch (next() & 7) {
    case 0: return lo;
    case 1: return hi;
    default: return (int32_t)(lo + (int64_t)(next() % (uint64_t)((int64_t)hi - lo + 1)));
    }
}

/* an input within [-2^24, 2^24), often an end */
static int32_t narrow_in(void)
{
    return pick(-((int32_t)1 << 24), ((int32_t)1 << 24) - 1);
}

/* a constant within (-2^30, 2^30), often an end */
static int32_t narrow_const(void)
{
    return pick(-((int32_t)1 << 30) + 1, ((int32_t)1 << 30) - 1);
}

/* floor(a / b), b > 0, plain C */
static int64_t ref_floor_div(int64_t a, int64_t b)
{
    int64_t q = a / b;

    return (a % b != 0 && a < 0) ? q - 1 : q;
}

/* w of every size: tiny, around powers of two (where the numerators
 * cross 32 bits), typical, the largest */
static int32_t any_w(void)
{
    switch (next() & 3) {
    case 0:
        return 1 + (int32_t)(next() % 300);
    case 1: {
        int k = (int)(next() % 31);
        int32_t v = (int32_t)((uint32_t)1 << k) + (int32_t)(next() % 5) - 2;
        return v < 1 ? 1 : v;
    }
    case 2:
        return 1 + (int32_t)(next() % 0x7fffffffu);
    default:
        return any32();
    }
}

static void test_project(void **state)
{
    static const int dims[][2] = {{240, 240}, {1, 1}, {4096, 4096}, {320, 17}};
    long i;

    (void)state;
    for (i = 0; i < N; i++) {
        fxl_raster r;
        fxl_fixed c[4];
        int32_t x, y, z, wx, wy, wz;
        int64_t w, hw, hh, d;
        int k = (int)(next() % 4);
        memset(&r, 0, sizeof r);
        r.cfg.width = dims[k][0];
        r.cfg.height = dims[k][1];
        c[3] = any_w();
        w = c[3] > 0 ? c[3] : 1;
        /* mostly inside the guard band (|x|, |y| <= 8 w, |z| <= w), else any */
        if (next() & 1) {
            c[0] = (fxl_fixed)((int64_t)(next() % (uint64_t)(16 * w + 1)) - 8 * w);
            c[1] = (fxl_fixed)((int64_t)(next() % (uint64_t)(16 * w + 1)) - 8 * w);
            c[2] = (fxl_fixed)((int64_t)(next() % (uint64_t)(2 * w + 1)) - w);
        } else {
            c[0] = any32();
            c[1] = any32();
            c[2] = any32();
        }
        hw = (int64_t)r.cfg.width * 8;
        hh = (int64_t)r.cfg.height * 8;
        wx = (int32_t)(hw + ref_floor_div(2 * (int64_t)c[0] * hw + w, 2 * w));
        wy = (int32_t)(hh - ref_floor_div(2 * (int64_t)c[1] * hh + w, 2 * w));
        d = ref_floor_div(((int64_t)c[2] + w) * 65535 + w, 2 * w);
        wz = (int32_t)(d < 0 ? 0 : d > 65535 ? 65535 : d);
        fxli_project(&r, c, &x, &y, &z);
        if (x != wx || y != wy || z != wz)
            fail_msg("fxli_project(%ld %ld %ld %ld) on %dx%d = (%ld %ld %ld), want (%ld %ld %ld)",
                     (long)c[0], (long)c[1], (long)c[2], (long)c[3], r.cfg.width, r.cfg.height,
                     (long)x, (long)y, (long)z, (long)wx, (long)wy, (long)wz);
    }
}

/* The range fxli_project takes from one reciprocal without FXL_MUL64
 * (fxl_raster_clip.c: w in [2^15, 2^23]): w there and just outside, x
 * and y across the guard band and beyond (numerators past 32 bits), z at
 * the near and far planes and one step inside them. */
static void test_project_recip(void **state)
{
    static const int dims[][2] = {{240, 240}, {1, 1}, {4096, 4096}, {320, 17}};
    long i;

    (void)state;
    for (i = 0; i < N; i++) {
        fxl_raster r;
        fxl_fixed c[4];
        int32_t x, y, z, wx, wy, wz;
        int64_t w, hw, hh, d;
        int k = (int)(next() % 4), j;
        memset(&r, 0, sizeof r);
        r.cfg.width = dims[k][0];
        r.cfg.height = dims[k][1];
        switch (next() % 4) {
        case 0: /* the ends of the range */
            c[3] = (next() & 1 ? (int32_t)1 << 15 : (int32_t)1 << 23) +
                   (int32_t)(next() % 9) - 4;
            break;
        case 1: /* powers of two and their neighbours inside it */
            c[3] = ((int32_t)1 << (15 + next() % 9)) + (int32_t)(next() % 5) - 2;
            break;
        default:
            c[3] = ((int32_t)1 << 15) + (int32_t)(next() % (((uint32_t)1 << 23) - ((uint32_t)1 << 15) + 1));
            break;
        }
        w = c[3];
        for (j = 0; j < 2; j++) {
            switch (next() % 4) {
            case 0: /* the guard band's edges */
                c[j] = (fxl_fixed)((next() & 1 ? 8 : -8) * w + (int64_t)(next() % 5) - 2);
                break;
            case 1:
                c[j] = any32();
                break;
            default:
                c[j] = (fxl_fixed)((int64_t)(next() % (uint64_t)(16 * w + 1)) - 8 * w);
                break;
            }
        }
        switch (next() % 4) {
        case 0: /* z + w in {0, 1, 2w - 1, 2w} and just outside */
            c[2] = (fxl_fixed)((next() & 1 ? -w : w) + (int64_t)(next() % 5) - 2);
            break;
        case 1:
            c[2] = any32();
            break;
        default:
            c[2] = (fxl_fixed)((int64_t)(next() % (uint64_t)(2 * w + 1)) - w);
            break;
        }
        hw = (int64_t)r.cfg.width * 8;
        hh = (int64_t)r.cfg.height * 8;
        wx = (int32_t)(hw + ref_floor_div(2 * (int64_t)c[0] * hw + w, 2 * w));
        wy = (int32_t)(hh - ref_floor_div(2 * (int64_t)c[1] * hh + w, 2 * w));
        d = ref_floor_div(((int64_t)c[2] + w) * 65535 + w, 2 * w);
        wz = (int32_t)(d < 0 ? 0 : d > 65535 ? 65535 : d);
        fxli_project(&r, c, &x, &y, &z);
        if (x != wx || y != wy || z != wz)
            fail_msg("fxli_project(%ld %ld %ld %ld) on %dx%d = (%ld %ld %ld), want (%ld %ld %ld)",
                     (long)c[0], (long)c[1], (long)c[2], (long)c[3], r.cfg.width, r.cfg.height,
                     (long)x, (long)y, (long)z, (long)wx, (long)wy, (long)wz);
    }
}


/* fxli_project's 32-bit quotients of the reciprocal path at their edges,
 * every one, not by chance: x's and y's numerator N = 2 hw x + w at
 * +-(2^32 - 1) (the last taken in 32 bits), +-2^32 (the first that is
 * not) and 0, and the values about them, for w of every residue modulo
 * 2 hw = 16 (so that each N is met exactly) at both ends of the
 * reciprocal's range and one step outside it (the dispatch); the product
 * 2 hw x = 2^16 g + f about the FXL_MUL64=0 split's g boundaries (g =
 * 2^16 - 2^8, 0, -(2^16 - 1), -2^16: vp_floor32); z + w at 0 and 2w and
 * one step either side, at w = 2^23 too (where n = 2w would wrap n 2^8). */
static void test_project_edges(void **state)
{
    static const int32_t w0[] = {((int32_t)1 << 15) - 16, (int32_t)1 << 15,
                                 ((int32_t)1 << 23) - 15, ((int32_t)1 << 23) - 31,
                                 ((int32_t)1 << 23) + 1, 3 << 20};
    /* N's edges (its sign taken both ways), then the product's */
    static const int64_t edge[] = {((int64_t)1 << 32) - 1, (int64_t)1 << 32, 0,
                                   (int64_t)0xff00 << 16, 0,
                                   -((int64_t)0xffff << 16), -((int64_t)1 << 32)};
    unsigned a, e, sgn;
    int32_t dw, k;
    long checked = 0;

    (void)state;
    for (a = 0; a < sizeof w0 / sizeof w0[0]; a++)
        for (dw = 0; dw < 16; dw++)
            for (e = 0; e < sizeof edge / sizeof edge[0]; e++)
                for (sgn = 0; sgn < 2; sgn++)
                    for (k = -3; k <= 3; k++) {
                        fxl_raster r;
                        fxl_fixed c[4];
                        int32_t x, y, z, wx, wy, wz;
                        int64_t w = w0[a] + dw, t, d;

                        memset(&r, 0, sizeof r);
                        r.cfg.width = 1; /* 2 hw = 16 */
                        r.cfg.height = 1;
                        t = sgn ? -edge[e] : edge[e];
                        c[3] = (fxl_fixed)w;
                        /* e < 3: 16 c0 + w = t + 16 k + residue in [0, 16);
                         * else 16 c0 = t + 16 k */
                        c[0] = (fxl_fixed)(ref_floor_div(t - (e < 3 ? w : 0), 16) + k);
                        c[1] = (fxl_fixed)(ref_floor_div(-t - (e < 3 ? w : 0), 16) - k);
                        c[2] = (fxl_fixed)((k & 1 ? -w : w) + k / 2);
                        wx = (int32_t)(8 + ref_floor_div(16 * (int64_t)c[0] + w, 2 * w));
                        wy = (int32_t)(8 - ref_floor_div(16 * (int64_t)c[1] + w, 2 * w));
                        d = ref_floor_div(((int64_t)c[2] + w) * 65535 + w, 2 * w);
                        wz = (int32_t)(d < 0 ? 0 : d > 65535 ? 65535 : d);
                        fxli_project(&r, c, &x, &y, &z);
                        if (x != wx || y != wy || z != wz)
                            fail_msg("fxli_project(%ld %ld %ld %ld) on 1x1 = (%ld %ld %ld), want (%ld %ld %ld)",
                                     (long)c[0], (long)c[1], (long)c[2], (long)c[3], (long)x,
                                     (long)y, (long)z, (long)wx, (long)wy, (long)wz);
                        checked++;
                    }
    assert_true(checked > 0);
}

/* A coordinate difference: below 2^14 (fxli_front's 32-bit products)
 * mostly, at the edges of that range, or any up to 2^19 */
static int32_t any_diff(void)
{
    switch (next() % 4) {
    case 0:
        return (int32_t)(next() % 32768u) - 16384;
    case 1:
        return (next() & 1 ? 16384 : -16384) + (int32_t)(next() % 3) - 1;
    case 2:
        return (int32_t)(next() % ((uint32_t)1 << 20)) - ((int32_t)1 << 19);
    default:
        return (int32_t)(next() % 64u) - 32;
    }
}

static void test_front(void **state)
{
    long i;

    (void)state;
    for (i = 0; i < N; i++) {
        fxl_raster_vertex v[3];
        int64_t p, q, r, s;
        int want;
        memset(v, 0, sizeof v);
        v[0].sx = (int32_t)(next() % 4096u) - 2048;
        v[0].sy = (int32_t)(next() % 4096u) - 2048;
        v[1].sx = v[0].sx + any_diff();
        v[1].sy = v[0].sy + any_diff();
        if (next() % 8 == 0) { /* degenerate: zero area, not front */
            v[2].sx = v[0].sx + 2 * (v[1].sx - v[0].sx);
            v[2].sy = v[0].sy + 2 * (v[1].sy - v[0].sy);
        } else {
            v[2].sx = v[0].sx + any_diff();
            v[2].sy = v[0].sy + any_diff();
        }
        p = (int64_t)v[1].sx - v[0].sx;
        q = (int64_t)v[2].sy - v[0].sy;
        r = (int64_t)v[1].sy - v[0].sy;
        s = (int64_t)v[2].sx - v[0].sx;
        want = p * q - r * s < 0;
        if (fxli_front(&v[0], &v[1], &v[2]) != want)
            fail_msg("fxli_front (%ld %ld) (%ld %ld) (%ld %ld) = %d, want %d", (long)v[0].sx,
                     (long)v[0].sy, (long)v[1].sx, (long)v[1].sy, (long)v[2].sx, (long)v[2].sy,
                     !want, want);
    }
}

/* The perspective shortcut (fxli_is_persp, fxli_clip_persp_split): three
 * products and w = -z against the reference, for frustums of
 * gluPerspective's shape at the edges of the 32-bit words' range; and
 * fxli_is_persp refuses a matrix one entry away from that shape. */
static void test_persp(void **state)
{
    long i;
    int k;

    (void)state;
    for (i = 0; i < N / 2; i++) {
        fxl_mat4 m;
        fxli_split_frustum s;
        fxl_vec3 p;
        int32_t v[4], want[4], clip[4], h[3];
        random_matrix(&m, 1);
        for (k = 0; k < 3; k++) {
            narrow_budget(h, 1);
            m.m[k][k] = narrow_entry(h[0], (int)(next() & 1));
            m.m[k][3] = narrow_const();
        }
        m.m[0][2] = m.m[1][2] = m.m[3][3] = 0;
        m.m[3][2] = -FXL_ONE;
        assert_true(fxli_is_persp(&m));
        assert_true(fxli_narrow_frustum(&m));
        v[0] = p.x = narrow_in();
        v[1] = p.y = narrow_in();
        v[2] = p.z = narrow_in();
        v[3] = FXL_ONE;
        ref_apply(&m, v, want);
        fxli_split_frustum_of(&m, &s);
        fxli_clip_persp_split(&s, &p, clip);
        for (k = 0; k < 4; k++)
            if (clip[k] != want[k])
                fail_msg("fxli_clip_persp_split row %d: %ld, want %ld", k, (long)clip[k],
                         (long)want[k]);
        switch (next() % 5) {
        case 0: m.m[0][2] = any32() | 1; break;
        case 1: m.m[1][2] = any32() | 1; break;
        case 2: m.m[3][3] = any32() | 1; break;
        case 3: m.m[3][2] = -FXL_ONE + 1; break;
        default: m.m[2][0] = any32() | 1; break;
        }
        assert_false(fxli_is_persp(&m));
    }
}

/* ---- the fast rows' ranges ------------------------------------------------
 * Each fast form of the matrix rows (the 32-bit words without FXL_MUL64,
 * the prescaled words with it, and the band-style vertices' quick test of
 * the 32-bit words) holds within a range: rows of entries within a budget,
 * constants and inputs within bounds. One test for all of them, a row of
 * the table each: matrices and inputs at the edges of the range (rows at
 * their budget, constants and inputs at their ends) give the reference's
 * bits through the form's rows (the frustum's, gluPerspective's shape's
 * and the 3x3's), its tests accept them, and refuse one step beyond (an
 * entry a step further from 0: refused exactly when the budget, written
 * plainly here, says so; a constant or an input one past its end; an entry
 * beyond the budget alone). */
typedef struct {
    const char *name;
    long trials;
    /* n entries of one row within the budget, often at it */
    void (*entries)(int32_t *e, int n);
    /* the budget, plainly: whether the n entries e[] are within it */
    int (*fits)(const int32_t *e, int n);
    /* an entry's step further from 0 */
    int32_t (*step)(void);
    /* an entry beyond the budget alone */
    int32_t (*beyond)(void);
    int32_t c_lo, c_hi;   /* column 3 within [c_lo, c_hi] */
    int32_t in_lo, in_hi; /* each input within [in_lo, in_hi] */
    /* the tests: the frustum's (0: no frustum rows), rows 0..2's, a test
     * that rows 0..2's implies (or 0), the inputs' */
    int (*frustum_ok)(const fxl_mat4 *m);
    int (*ok3x3)(const fxl_mat4 *m);
    int (*implies)(const fxl_mat4 *m);
    int (*vec_ok)(const fxl_vec3 *p);
    /* the rows: fxli_clip_frustum's, the perspective shape's (fxli_is_persp)
     * and fxli_apply_point's */
    void (*clip)(const fxl_mat4 *m, const fxl_vec3 *p, fxl_fixed clip[4]);
    void (*persp)(const fxl_mat4 *m, const fxl_vec3 *p, fxl_fixed clip[4]);
    void (*apply)(const fxl_mat4 *m, const fxl_vec3 *p, fxl_vec3 *out);
} row_range;

/* The 32-bit words (armv6-m's vertex pass): rows with sum |e >> 16| <= 60,
 * constants within (-2^30, 2^30), inputs within [-2^24, 2^24). */
static void narrow_entries(int32_t *e, int n)
{
    int32_t h[3];
    int k;

    narrow_budget(h, n);
    for (k = 0; k < n; k++)
        e[k] = narrow_entry(h[k], (int)(next() & 1));
}

static int narrow_fits(const int32_t *e, int n)
{
    int32_t s = 0;
    int k;

    for (k = 0; k < n; k++)
        s += e[k] >> 16 < 0 ? -(e[k] >> 16) : e[k] >> 16;
    return s <= 60;
}

static int32_t narrow_step(void) { return 65536; } /* |e >> 16| one more */

static int32_t narrow_beyond(void)
{
    switch (next() % 3) {
    case 0: return INT32_MIN; /* e >> 16 = -32768 */
    case 1: return narrow_entry(61, 0);
    default: return narrow_entry(61, 1);
    }
}

static void narrow_persp(const fxl_mat4 *m, const fxl_vec3 *p, fxl_fixed clip[4])
{
    fxli_split_frustum s;

    fxli_split_frustum_of(m, &s);
    fxli_clip_persp_split(&s, p, clip);
}

/* fxli_narrow3x3_quick's range (the band-style vertices' test a vector):
 * entries within [-2^20, 2^20), constants within [-2^29, 2^29) */
static void quick_entries(int32_t *e, int n)
{
    static const int32_t ends[4] = {-((int32_t)1 << 20), ((int32_t)1 << 20) - 1, 0, -1};
    int k;

    for (k = 0; k < n; k++)
        e[k] = (next() & 3) == 0 ? ends[next() & 3] : (int32_t)(next() % (1u << 21)) - (1 << 20);
}

static int quick_fits(const int32_t *e, int n)
{
    int k;

    for (k = 0; k < n; k++)
        if (e[k] < -((int32_t)1 << 20) || e[k] >= (int32_t)1 << 20)
            return 0;
    return 1;
}

static int32_t small_step(void) { return 1 + (int32_t)(next() % 1000); }

static int32_t quick_beyond(void)
{
    return (next() & 1) ? -(1 << 20) - 1 - (int32_t)(next() % 1000)
                        : (1 << 20) + (int32_t)(next() % 1000);
}

#if FXL_MUL64
/* The prescaled words (FXL_MUL64's vertex pass): rows with sum |e| <= 2^22,
 * constants within (-2^30, 2^30), inputs within [-2^23, 2^23). n entries
 * whose magnitudes sum to at most 2^22 (often exactly), signs random. */
static void pre_entries(int32_t *e, int n)
{
    int32_t left = (next() & 1) ? (int32_t)1 << 22 : (int32_t)(next() % ((1u << 22) + 1));
    int k;

    for (k = 0; k < n; k++) {
        int32_t a = k == n - 1 ? left : (int32_t)(next() % (uint64_t)(left + 1));
        left -= a;
        e[k] = (next() & 1) ? -a : a;
    }
}

static int pre_fits(const int32_t *e, int n)
{
    int64_t s = 0;
    int k;

    for (k = 0; k < n; k++)
        s += e[k] < 0 ? -(int64_t)e[k] : e[k];
    return s <= (int64_t)1 << 22;
}

/* (INT32_MIN: where a sum of magnitudes in 32 bits would wrap) */
static int32_t pre_beyond(void)
{
    return (next() & 1) ? INT32_MIN : ((int32_t)1 << 22) + 1 + (int32_t)(next() % 1000);
}

static void pre_clip(const fxl_mat4 *m, const fxl_vec3 *p, fxl_fixed clip[4])
{
    fxli_pre_frustum s;

    fxli_pre_frustum_of(m, &s);
    fxli_clip_frustum_pre(&s, p, clip);
}

static void pre_persp(const fxl_mat4 *m, const fxl_vec3 *p, fxl_fixed clip[4])
{
    fxli_pre_frustum s;

    fxli_pre_frustum_of(m, &s);
    fxli_clip_persp_pre(&s, p, clip);
}

static void pre_apply(const fxl_mat4 *m, const fxl_vec3 *p, fxl_vec3 *out)
{
    fxli_pre3x3 s;

    fxli_pre_3x3_of(m, &s);
    fxli_apply_point_pre(&s, p, out);
}
#endif

static const row_range ranges[] = {
    {"32-bit words", N / 2, narrow_entries, narrow_fits, narrow_step, narrow_beyond,
     -((int32_t)1 << 30) + 1, ((int32_t)1 << 30) - 1, -((int32_t)1 << 24),
     ((int32_t)1 << 24) - 1, fxli_narrow_frustum, fxli_narrow3x3, 0, fxli_narrow_vec,
     fxli_clip_frustum_narrow, narrow_persp, fxli_apply_point_narrow},
    {"32-bit words, quick test", N / 4, quick_entries, quick_fits, small_step, quick_beyond,
     -((int32_t)1 << 29), ((int32_t)1 << 29) - 1, -((int32_t)1 << 24), ((int32_t)1 << 24) - 1, 0,
     fxli_narrow3x3_quick, fxli_narrow3x3, fxli_narrow_vec, 0, 0, fxli_apply_point_narrow},
#if FXL_MUL64
    {"prescaled words", N / 2, pre_entries, pre_fits, small_step, pre_beyond,
     -((int32_t)1 << 30) + 1, ((int32_t)1 << 30) - 1, -((int32_t)1 << 23),
     ((int32_t)1 << 23) - 1, fxli_pre_frustum_ok, fxli_pre3x3_ok, 0, fxli_pre_vec, pre_clip,
     pre_persp, pre_apply},
#endif
};

/* What one range's checks counted */
typedef struct {
    long rows, accepted, refused;
} range_count;

/* clip against the reference's rows of m (v, 1) */
static void check_clip(const row_range *g, const char *what, const fxl_mat4 *m, const int32_t v[4],
                       const fxl_fixed clip[4], range_count *n)
{
    int32_t want[4];
    int k;

    ref_apply(m, v, want);
    for (k = 0; k < 4; k++)
        if (clip[k] != want[k])
            fail_msg("%s, %s row %d: %ld, want %ld", g->name, what, k, (long)clip[k],
                     (long)want[k]);
    n->rows += 4;
}

/* One step beyond the range of g in a matrix m of it and an input p of it */
static void check_beyond(const row_range *g, const fxl_mat4 *in, const fxl_vec3 *pin,
                         range_count *n)
{
    fxl_mat4 m = *in;
    fxl_vec3 p = *pin;
    int k = (int)(next() % 3), j = (int)(next() % 3);

    switch (next() % 3) {
    case 0: { /* an entry a step further from 0: refused where the budget says */
        int32_t s = g->step();
        int fits;
        m.m[k][j] = m.m[k][j] < 0 ? m.m[k][j] - s : m.m[k][j] + s;
        fits = g->fits(&m.m[k][0], 3);
        if (g->ok3x3(&m) != fits)
            fail_msg("%s: row %d (%ld %ld %ld) %s", g->name, k, (long)m.m[k][0],
                     (long)m.m[k][1], (long)m.m[k][2], fits ? "refused" : "accepted");
        n->refused += !fits;
        n->accepted += fits;
        break;
    }
    case 1: /* a constant one past an end */
        m.m[k][3] = (next() & 1) ? g->c_hi + 1 : g->c_lo - 1;
        assert_false(g->ok3x3(&m));
        n->refused++;
        break;
    default: /* an input one past an end, or more */
        if (next() & 1)
            p.y = g->in_hi + 1;
        else
            p.z = g->in_lo - 1 - (int32_t)(next() % 1000);
        assert_false(g->vec_ok(&p));
        n->refused++;
        break;
    }
    /* an entry beyond the budget alone */
    m = *in;
    m.m[k][j] = g->beyond();
    assert_false(g->ok3x3(&m));
    /* two at INT32_MIN: magnitudes that sum to 2^32, 0 in 32 bits */
    m.m[k][j] = m.m[k][(j + 1) % 3] = INT32_MIN;
    assert_false(g->ok3x3(&m));
    n->refused += 2;
}

/* One of the frustum's four rows beyond: its constant one past an end,
 * or an entry it multiplies (fr) beyond the budget alone */
static void check_frustum_beyond(const row_range *g, const fxl_mat4 *in, const int fr[4][2],
                                 range_count *n)
{
    fxl_mat4 m = *in;
    int k = (int)(next() % 4);

    if (next() & 1)
        m.m[k][3] = (next() & 1) ? g->c_hi + 1 : g->c_lo - 1;
    else
        m.m[k][fr[k][next() % (k < 2 ? 2u : 1u)]] = g->beyond();
    assert_false(g->frustum_ok(&m));
    n->refused++;
}

static void test_ranges(void **state)
{
    static const int fr[4][2] = {{0, 2}, {1, 2}, {2, -1}, {2, -1}};
    size_t r;

    (void)state;
    for (r = 0; r < sizeof ranges / sizeof ranges[0]; r++) {
        const row_range *g = &ranges[r];
        range_count n = {0, 0, 0};
        long i;

        for (i = 0; i < g->trials; i++) {
            fxl_mat4 m;
            fxl_vec3 p, o3;
            int32_t v[4], want[4], clip[4], e[3];
            int k, j;
            random_matrix(&m, 1);
            v[0] = p.x = pick(g->in_lo, g->in_hi);
            v[1] = p.y = pick(g->in_lo, g->in_hi);
            v[2] = p.z = pick(g->in_lo, g->in_hi);
            v[3] = FXL_ONE;
            assert_true(g->vec_ok(&p));
            if (g->frustum_ok) {
                /* the frustum's rows: the entries fxli_clip_frustum
                 * multiplies (fr), then gluPerspective's shape */
                for (k = 0; k < 4; k++) {
                    int nk = k < 2 ? 2 : 1;
                    g->entries(e, nk);
                    for (j = 0; j < nk; j++)
                        m.m[k][fr[k][j]] = e[j];
                    m.m[k][3] = pick(g->c_lo, g->c_hi);
                }
                assert_true(fxli_is_frustum(&m));
                assert_true(g->frustum_ok(&m));
                g->clip(&m, &p, clip);
                check_clip(g, "frustum", &m, v, clip, &n);
                m.m[0][2] = m.m[1][2] = m.m[3][3] = 0;
                m.m[3][2] = -FXL_ONE;
                assert_true(fxli_is_persp(&m) && g->frustum_ok(&m));
                g->persp(&m, &p, clip);
                check_clip(g, "perspective", &m, v, clip, &n);
                check_frustum_beyond(g, &m, fr, &n);
            }
            for (k = 0; k < 3; k++) {
                g->entries(e, 3);
                for (j = 0; j < 3; j++)
                    m.m[k][j] = e[j];
                m.m[k][3] = pick(g->c_lo, g->c_hi);
            }
            assert_true(g->ok3x3(&m));
            if (g->implies)
                assert_true(g->implies(&m));
            ref_apply(&m, v, want);
            g->apply(&m, &p, &o3);
            if (o3.x != want[0] || o3.y != want[1] || o3.z != want[2])
                fail_msg("%s, 3x3: (%ld %ld %ld), want (%ld %ld %ld)", g->name, (long)o3.x,
                         (long)o3.y, (long)o3.z, (long)want[0], (long)want[1], (long)want[2]);
            n.rows += 3;
            check_beyond(g, &m, &p, &n);
        }
        printf("test_ranges: %s: %ld matrices, %ld rows as the reference's, one step beyond "
               "%ld refused, %ld accepted (within the budget)\n",
               g->name, g->trials, n.rows, n.refused, n.accepted);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_qmul_sat),
        cmocka_unit_test(test_rows),
        cmocka_unit_test(test_frustum),
        cmocka_unit_test(test_small),
        cmocka_unit_test(test_project),
        cmocka_unit_test(test_project_recip),
        cmocka_unit_test(test_project_edges),
        cmocka_unit_test(test_front),
        cmocka_unit_test(test_persp),
        cmocka_unit_test(test_ranges),
    };
    printf("test_xform: FXL_MUL64 %d, FXL_ROUND %d\n", FXL_MUL64, FXL_ROUND);
    return cmocka_run_group_tests(tests, 0, 0);
}
