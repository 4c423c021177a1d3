/*
 * test_mat.c - fxl_mat.h's angles and matrix builders against the same
 * formulas in double over many inputs: every entry must stay within the
 * bound fxl_mat.h states (the test prints the largest error it met), and
 * degenerate input must give FXL_ERR_RANGE with the output unchanged.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "fixlight/fixlight.h"
#include "test_rng.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define LSB 65536.0
#define N 20000 /* random cases per builder */

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static uint64_t next(void) { return rng_xs64(&rng); }

/* a Q16.16 value of random sign and magnitude 2^-16 .. 2^(maxbits-16) */
static fxl_fixed any_q16(int maxbits)
{
    int bits = 1 + (int)(next() % (uint64_t)maxbits);
    int64_t v = (int64_t)(next() & (((uint64_t)1 << bits) - 1));
    return (fxl_fixed)((next() & 1) ? -v : v);
}

static double q(fxl_fixed v) { return v / LSB; }

/* sin and cos of d degrees in double: d reduced exactly first (fmod of a
 * double that holds the Q16.16 value exactly), as the library does */
static double dsin(double d) { return sin(fmod(d, 360.0) * M_PI / 180.0); }
static double dcos(double d) { return cos(fmod(d, 360.0) * M_PI / 180.0); }

/* |got - exact| in LSB, exact saturated to Q16.16 as the builders do */
static double err_lsb(fxl_fixed got, double exact)
{
    double e = exact * LSB;
    if (e > 2147483647.0)
        e = 2147483647.0;
    if (e < -2147483648.0)
        e = -2147483648.0;
    return fabs(got - e);
}

/* checks each entry of m against ref (row-major, double) within
 * bound + rel * |entry| LSB, returns the largest error */
static double check(const fxl_mat4 *m, const double ref[16], double bound,
                    double rel, const char *what)
{
    double worst = 0;
    int i;
    for (i = 0; i < 16; i++) {
        double e = err_lsb(m->m[i / 4][i % 4], ref[i]);
        double lim = bound + rel * fabs(ref[i] * LSB);
        if (e > lim) {
            fprintf(stderr, "%s: entry [%d][%d] = %d, exact %.6f LSB: error %.4f > %.4f\n",
                    what, i / 4, i % 4, m->m[i / 4][i % 4], ref[i] * LSB, e, lim);
            fail();
        }
        if (e > worst)
            worst = e;
    }
    return worst;
}

static void test_sin_cos(void **state)
{
    double worst = 0;
    int64_t d;
    int i;
    (void)state;
    /* exact points */
    for (i = -8; i <= 8; i++) {
        assert_int_equal(fxl_sin_deg(FXL_INT(90 * i)), (i & 1) ? ((i & 3) == 1 ? FXL_ONE : -FXL_ONE) : 0);
        assert_int_equal(fxl_cos_deg(FXL_INT(90 * i)), (i & 1) ? 0 : ((i & 3) == 0 ? FXL_ONE : -FXL_ONE));
    }
    assert_int_equal(fxl_sin_deg(FXL_INT(30)), FXL_ONE / 2);
    assert_int_equal(fxl_sin_deg(FXL_INT(360 * 90 + 30)), FXL_ONE / 2);
    assert_int_equal(fxl_cos_deg(FXL_INT(-60)), FXL_ONE / 2);
    /* the whole int32 range in steps, every value near 0, 45, 90 and the
     * extremes */
    for (d = INT32_MIN; d <= INT32_MAX; d += 7919) {
        double es = err_lsb(fxl_sin_deg((fxl_fixed)d), dsin(d / LSB));
        double ec = err_lsb(fxl_cos_deg((fxl_fixed)d), dcos(d / LSB));
        if (es > worst) worst = es;
        if (ec > worst) worst = ec;
    }
    for (i = -20000; i <= 20000; i++) {
        int64_t c[5] = {0, FXL_INT(45), FXL_INT(90), (int64_t)INT32_MAX - 20000, (int64_t)INT32_MIN + 20000};
        int k;
        for (k = 0; k < 5; k++) {
            fxl_fixed a = (fxl_fixed)(c[k] + i);
            double es = err_lsb(fxl_sin_deg(a), dsin(a / LSB));
            double ec = err_lsb(fxl_cos_deg(a), dcos(a / LSB));
            if (es > worst) worst = es;
            if (ec > worst) worst = ec;
        }
    }
    printf("fxl_sin_deg / fxl_cos_deg: max error %.6f LSB\n", worst);
    assert_true(worst <= 0.5 + 1e-6); /* fxl_mat.h: 0.5 LSB + 2^-40 */
}

static void ident(double r[16])
{
    int i;
    for (i = 0; i < 16; i++)
        r[i] = i % 5 == 0 ? 1.0 : 0.0;
}

static void test_translate_scale(void **state)
{
    fxl_mat4 m;
    double r[16];
    int i;
    (void)state;
    for (i = 0; i < N; i++) {
        fxl_fixed x = any_q16(32), y = any_q16(32), z = any_q16(32);
        assert_int_equal(fxl_mat4_translate(&m, x, y, z), FXL_OK);
        ident(r);
        r[3] = q(x), r[7] = q(y), r[11] = q(z);
        check(&m, r, 0, 0, "translate");
        assert_int_equal(fxl_mat4_scale(&m, x, y, z), FXL_OK);
        ident(r);
        r[0] = q(x), r[5] = q(y), r[10] = q(z);
        check(&m, r, 0, 0, "scale");
    }
    assert_int_equal(fxl_mat4_translate(NULL, 0, 0, 0), FXL_ERR_NULL);
    assert_int_equal(fxl_mat4_scale(NULL, 0, 0, 0), FXL_ERR_NULL);
}

/* glRotate's matrix in double */
static void drotate(double r[16], double deg, double x, double y, double z)
{
    double l = sqrt(x * x + y * y + z * z), c = dcos(deg), s = dsin(deg), k = 1 - c;
    x /= l, y /= l, z /= l;
    ident(r);
    r[0] = x * x * k + c, r[1] = x * y * k - z * s, r[2] = x * z * k + y * s;
    r[4] = y * x * k + z * s, r[5] = y * y * k + c, r[6] = y * z * k - x * s;
    r[8] = z * x * k - y * s, r[9] = z * y * k + x * s, r[10] = z * z * k + c;
}

static const fxl_mat4 sentinel = {{{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}}};

/* the builder call must give FXL_ERR_RANGE and leave m as it was */
#define ASSERT_REFUSED(call)                                          \
    do {                                                              \
        m = sentinel;                                                 \
        assert_int_equal((call), FXL_ERR_RANGE);                      \
        assert_memory_equal(&m, &sentinel, sizeof m);                 \
    } while (0)

static void test_rotate(void **state)
{
    fxl_mat4 m;
    double r[16], worst = 0, e;
    int i;
    (void)state;
    for (i = 0; i < N; i++) {
        fxl_fixed a = i < N / 2 ? any_q16(32) : any_q16(26);
        fxl_fixed x = any_q16(32), y = any_q16(32), z = any_q16(32);
        if (i % 7 == 0)
            y = z = 0; /* axis-aligned */
        if (x == 0 && y == 0 && z == 0)
            continue;
        assert_int_equal(fxl_mat4_rotate(&m, a, x, y, z), FXL_OK);
        drotate(r, q(a), q(x), q(y), q(z));
        e = check(&m, r, 1.0, 0, "rotate");
        if (e > worst) worst = e;
    }
    printf("fxl_mat4_rotate: max error %.4f LSB\n", worst);
    ASSERT_REFUSED(fxl_mat4_rotate(&m, FXL_INT(30), 0, 0, 0));
    assert_int_equal(fxl_mat4_rotate(NULL, 0, 1, 0, 0), FXL_ERR_NULL);
}

static void dfrustum(double r[16], double l, double rt, double b, double t, double n, double f)
{
    int i;
    for (i = 0; i < 16; i++)
        r[i] = 0;
    r[0] = 2 * n / (rt - l), r[2] = (rt + l) / (rt - l);
    r[5] = 2 * n / (t - b), r[6] = (t + b) / (t - b);
    r[10] = -(f + n) / (f - n), r[11] = -2 * f * n / (f - n), r[14] = -1;
}

static fxl_fixed positive(int maxbits)
{
    fxl_fixed v = any_q16(maxbits);
    v = v < 0 ? -v : v;
    return v == 0 ? 1 : v;
}

static void test_frustum_ortho(void **state)
{
    fxl_mat4 m;
    double r[16], worst_f = 0, worst_o = 0, e;
    int i;
    (void)state;
    for (i = 0; i < N; i++) {
        fxl_fixed l = any_q16(i & 1 ? 20 : 32), rt = any_q16(i & 1 ? 20 : 32);
        fxl_fixed b = any_q16(i & 1 ? 20 : 32), t = any_q16(i & 1 ? 20 : 32);
        fxl_fixed n = positive(i & 1 ? 20 : 31), f = positive(i & 1 ? 24 : 31);
        if (l == rt || b == t || n == f)
            continue;
        assert_int_equal(fxl_mat4_frustum(&m, l, rt, b, t, n, f), FXL_OK);
        dfrustum(r, q(l), q(rt), q(b), q(t), q(n), q(f));
        e = check(&m, r, 0.5 + 1e-6, 0, "frustum");
        if (e > worst_f) worst_f = e;
        n = any_q16(i & 1 ? 20 : 32); /* ortho takes planes of any sign */
        if (n == f)
            continue;
        assert_int_equal(fxl_mat4_ortho(&m, l, rt, b, t, n, f), FXL_OK);
        ident(r);
        r[0] = 2 / (q(rt) - q(l)), r[3] = -(q(rt) + q(l)) / (q(rt) - q(l));
        r[5] = 2 / (q(t) - q(b)), r[7] = -(q(t) + q(b)) / (q(t) - q(b));
        r[10] = -2 / (q(f) - q(n)), r[11] = -(q(f) + q(n)) / (q(f) - q(n));
        e = check(&m, r, 0.5 + 1e-6, 0, "ortho");
        if (e > worst_o) worst_o = e;
    }
    printf("fxl_mat4_frustum: max error %.4f LSB; fxl_mat4_ortho: %.4f LSB\n", worst_f, worst_o);
    ASSERT_REFUSED(fxl_mat4_frustum(&m, FXL_ONE, FXL_ONE, -FXL_ONE, FXL_ONE, FXL_ONE, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_frustum(&m, -FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_frustum(&m, -FXL_ONE, FXL_ONE, -FXL_ONE, FXL_ONE, FXL_INT(10), FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_frustum(&m, -FXL_ONE, FXL_ONE, -FXL_ONE, FXL_ONE, 0, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_frustum(&m, -FXL_ONE, FXL_ONE, -FXL_ONE, FXL_ONE, -FXL_ONE, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_frustum(&m, -FXL_ONE, FXL_ONE, -FXL_ONE, FXL_ONE, FXL_ONE, 0));
    ASSERT_REFUSED(fxl_mat4_ortho(&m, FXL_ONE, FXL_ONE, -FXL_ONE, FXL_ONE, 0, FXL_ONE));
    ASSERT_REFUSED(fxl_mat4_ortho(&m, -FXL_ONE, FXL_ONE, 3, 3, 0, FXL_ONE));
    ASSERT_REFUSED(fxl_mat4_ortho(&m, -FXL_ONE, FXL_ONE, -FXL_ONE, FXL_ONE, -5, -5));
    assert_int_equal(fxl_mat4_frustum(NULL, -1, 1, -1, 1, 1, 2), FXL_ERR_NULL);
    assert_int_equal(fxl_mat4_ortho(NULL, -1, 1, -1, 1, 1, 2), FXL_ERR_NULL);
}

static void test_perspective(void **state)
{
    fxl_mat4 m;
    double r[16], worst = 0, e;
    int i, j;
    (void)state;
    for (i = 0; i < N; i++) {
        fxl_fixed fovy = (fxl_fixed)(1 + next() % (uint64_t)(FXL_INT(180) - 1));
        fxl_fixed aspect = positive(i & 1 ? 18 : 31);
        fxl_fixed n = positive(i & 1 ? 18 : 31), f = positive(i & 1 ? 24 : 31);
        double c, ff;
        if (i % 3 == 0)
            fovy = (fxl_fixed)(1 + next() % (uint64_t)FXL_INT(2)); /* tiny fields */
        if (n == f)
            continue;
        assert_int_equal(fxl_mat4_perspective(&m, fovy, aspect, n, f), FXL_OK);
        c = q(fovy) / 2 * M_PI / 180;
        ff = cos(c) / sin(c);
        for (j = 0; j < 16; j++)
            r[j] = 0;
        r[0] = ff / q(aspect), r[5] = ff;
        r[10] = (q(f) + q(n)) / (q(n) - q(f)), r[11] = 2 * q(f) * q(n) / (q(n) - q(f));
        r[14] = -1;
        e = check(&m, r, 1.0, 1.0 / (1 << 28), "perspective");
        if (e > worst) worst = e;
    }
    printf("fxl_mat4_perspective: max error %.4f LSB\n", worst);
    ASSERT_REFUSED(fxl_mat4_perspective(&m, 0, FXL_ONE, FXL_ONE, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_perspective(&m, FXL_INT(180), FXL_ONE, FXL_ONE, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_perspective(&m, -FXL_INT(60), FXL_ONE, FXL_ONE, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_perspective(&m, FXL_INT(60), 0, FXL_ONE, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_perspective(&m, FXL_INT(60), -FXL_ONE, FXL_ONE, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_perspective(&m, FXL_INT(60), FXL_ONE, 0, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_perspective(&m, FXL_INT(60), FXL_ONE, -FXL_ONE, FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_perspective(&m, FXL_INT(60), FXL_ONE, FXL_INT(10), FXL_INT(10)));
    ASSERT_REFUSED(fxl_mat4_perspective(&m, FXL_INT(60), FXL_ONE, FXL_ONE, 0));
    assert_int_equal(fxl_mat4_perspective(NULL, FXL_INT(60), FXL_ONE, FXL_ONE, FXL_INT(10)), FXL_ERR_NULL);
}

/* gluLookAt in double */
static void dlookat(double r[16], const double e[3], const double c[3], const double u[3])
{
    double f[3], s[3], v[3], l;
    int i;
    for (i = 0; i < 3; i++)
        f[i] = c[i] - e[i];
    l = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (i = 0; i < 3; i++)
        f[i] /= l;
    s[0] = f[1] * u[2] - f[2] * u[1], s[1] = f[2] * u[0] - f[0] * u[2], s[2] = f[0] * u[1] - f[1] * u[0];
    l = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (i = 0; i < 3; i++)
        s[i] /= l;
    v[0] = s[1] * f[2] - s[2] * f[1], v[1] = s[2] * f[0] - s[0] * f[2], v[2] = s[0] * f[1] - s[1] * f[0];
    ident(r);
    for (i = 0; i < 3; i++) {
        r[i] = s[i], r[4 + i] = v[i], r[8 + i] = -f[i];
    }
    r[3] = -(s[0] * e[0] + s[1] * e[1] + s[2] * e[2]);
    r[7] = -(v[0] * e[0] + v[1] * e[1] + v[2] * e[2]);
    r[11] = f[0] * e[0] + f[1] * e[1] + f[2] * e[2];
}

static void test_look_at(void **state)
{
    fxl_mat4 m;
    double r[16], worst_r = 0, worst_t = 0;
    int i, j;
    (void)state;
    for (i = 0; i < N; i++) {
        fxl_vec3 e = {any_q16(31), any_q16(31), any_q16(31)};
        fxl_vec3 c = {any_q16(31), any_q16(31), any_q16(31)};
        fxl_vec3 u = {any_q16(32), any_q16(32), any_q16(32)};
        double de[3], dc[3], du[3], elen, f[3], cr[3], fl, ul, sina;
        if (i % 5 == 0)
            u.x = u.z = 0, u.y = FXL_ONE; /* y up */
        if (i % 5 == 1) {
            /* up close to the view direction: centre - eye plus a little */
            int sh = 1 + (int)(next() % 18);
            e.x /= 2, e.y /= 2, e.z /= 2, c.x /= 2, c.y /= 2, c.z /= 2;
            u.x = c.x - e.x + (any_q16(31) >> (12 + sh));
            u.y = c.y - e.y + (any_q16(31) >> (12 + sh));
            u.z = c.z - e.z + (any_q16(31) >> (12 + sh));
        }
        de[0] = q(e.x), de[1] = q(e.y), de[2] = q(e.z);
        dc[0] = q(c.x), dc[1] = q(c.y), dc[2] = q(c.z);
        du[0] = q(u.x), du[1] = q(u.y), du[2] = q(u.z);
        for (j = 0; j < 3; j++)
            f[j] = dc[j] - de[j];
        fl = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
        ul = sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]);
        if (fl == 0 || ul == 0)
            continue;
        cr[0] = f[1] * du[2] - f[2] * du[1], cr[1] = f[2] * du[0] - f[0] * du[2], cr[2] = f[0] * du[1] - f[1] * du[0];
        sina = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]) / (fl * ul);
        if (sina < 4e-6) /* the library refuses about 2^-20 (1e-6) */
            continue;
        assert_int_equal(fxl_mat4_look_at(&m, &e, &c, &u), FXL_OK);
        dlookat(r, de, dc, du);
        elen = sqrt(de[0] * de[0] + de[1] * de[1] + de[2] * de[2]) * LSB;
        for (j = 0; j < 16; j++) {
            double err = err_lsb(m.m[j / 4][j % 4], r[j]);
            int trans = j % 4 == 3 && j < 12;
            /* fxl_mat.h's bounds */
            double lim = trans ? 1.0 + elen * (1.0 / (1 << 22) + 1.0 / (1 << 29) / sina)
                               : 1.0 + 1.0 / (1 << 13) / sina;
            if (err > lim) {
                fprintf(stderr, "look_at [%d][%d] = %d, exact %.4f LSB, error %.4f > %.4f (sin %.3g)\n",
                        j / 4, j % 4, m.m[j / 4][j % 4], r[j] * LSB, err, lim, sina);
                fail();
            }
            /* the largest error as a share of the bound's second term */
            if (trans && err > 1 && (err - 1) / (lim - 1) > worst_t)
                worst_t = (err - 1) / (lim - 1);
            if (!trans && err > 1 && (err - 1) / (lim - 1) > worst_r)
                worst_r = (err - 1) / (lim - 1);
        }
    }
    printf("fxl_mat4_look_at: errors above 1 LSB reach %.3f of the stated rotation term, %.3f of the translation term\n",
           worst_r, worst_t);
    {
        fxl_vec3 e = {FXL_INT(3), FXL_INT(2), FXL_INT(5)}, up = {0, FXL_ONE, 0}, zero = {0, 0, 0};
        fxl_vec3 c = {FXL_INT(3), FXL_INT(7), FXL_INT(5)}; /* straight up: view parallel to up */
        fxl_vec3 c2 = {FXL_INT(3), -FXL_INT(7), FXL_INT(5)}; /* straight down */
        fxl_vec3 c3 = {FXL_INT(3) + 1, FXL_INT(30000), FXL_INT(5)}; /* 2^-16 / 29998: 5e-10 rad */
        ASSERT_REFUSED(fxl_mat4_look_at(&m, &e, &e, &up));
        ASSERT_REFUSED(fxl_mat4_look_at(&m, &e, &c, &up));
        ASSERT_REFUSED(fxl_mat4_look_at(&m, &e, &c2, &up));
        ASSERT_REFUSED(fxl_mat4_look_at(&m, &e, &c3, &up));
        ASSERT_REFUSED(fxl_mat4_look_at(&m, &e, &zero, &zero));
        assert_int_equal(fxl_mat4_look_at(NULL, &e, &zero, &up), FXL_ERR_NULL);
        assert_int_equal(fxl_mat4_look_at(&m, NULL, &zero, &up), FXL_ERR_NULL);
        /* the identity view: eye at the origin looking down -z, y up */
        {
            fxl_vec3 o = {0, 0, 0}, mz = {0, 0, -FXL_ONE};
            fxl_mat4 id;
            fxl_mat4_identity(&id);
            assert_int_equal(fxl_mat4_look_at(&m, &o, &mz, &up), FXL_OK);
            assert_memory_equal(&m, &id, sizeof m);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sin_cos),    cmocka_unit_test(test_translate_scale),
        cmocka_unit_test(test_rotate),     cmocka_unit_test(test_frustum_ortho),
        cmocka_unit_test(test_perspective), cmocka_unit_test(test_look_at),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
