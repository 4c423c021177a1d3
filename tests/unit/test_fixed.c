/*
 * test_fixed.c - unit tests of the fixed-point primitives against exact
 * (double-precision) values: leading zeros, Q2.30 multiply and dot product,
 * reciprocal and reciprocal square root, normalisation (with the length),
 * powers over the whole exponent range, cos of a cutoff.
 */
#include <math.h>
#include <stdlib.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "../../src/common/fxl_internal.h"
#include "test_rng.h"

#define Q30 1073741824.0
#define Q31 2147483648.0

static uint64_t rng = 88172645463325252ull;
static uint64_t next(void) { return rng_xs64(&rng); }
static double uniform(void) { return (double)(next() >> 11) / 9007199254740992.0; }

static void test_clz(void **state)
{
    int i;
    (void)state;
    for (i = 0; i < 32; i++)
        assert_int_equal(fxli_clz32(1u << i), 31 - i);
    for (i = 0; i < 64; i++)
        assert_int_equal(fxli_clz64((uint64_t)1 << i), 63 - i);
    assert_int_equal(fxli_clz32(0xffffffffu), 0);
    assert_int_equal(fxli_clz64(3), 62);
    /* fxli_clz32_soft (armv6-m's): every bit length, at both ends of its
     * range and in between, against a plain count */
    for (i = 0; i < 32; i++) {
        uint32_t lo = 1u << i, span = lo - 1u; /* [2^i, 2^(i+1)) */
        int k;
        for (k = 0; k < 200; k++) {
            uint32_t x = k == 0 ? lo : k == 1 ? lo + span : lo + (uint32_t)(next() & span);
            int want = 0;
            while (!(x & (0x80000000u >> want)))
                want++;
            if (fxli_clz32_soft(x) != want)
                fail_msg("fxli_clz32_soft(0x%08lx) = %d, want %d", (unsigned long)x,
                         fxli_clz32_soft(x), want);
        }
    }
}

/* fxli_lo16 (UXTH on armv6-m, a mask elsewhere: the Cortex-M0+ code is
 * checked bit for bit by tests/system/test_mcu.sh) and the high-word
 * products built from it: the low half at both ends and in between, and
 * fxli_mulhi / fxli_umulhi within their documented 2 below the exact
 * floor (exactly the floor with FXL_MUL64) on a sweep of signs and sizes */
static void test_lo16_mulhi(void **state)
{
    int i;
    (void)state;
    assert_int_equal(fxli_lo16(0), 0);
    assert_int_equal(fxli_lo16(0xffffffffu), 0xffffu);
    assert_int_equal(fxli_lo16(0x12340000u), 0);
    assert_int_equal(fxli_lo16(0x0001ffffu), 0xffffu);
    for (i = 0; i < 200000; i++) {
        uint32_t ua = (uint32_t)next(), ub = (uint32_t)next();
        int32_t a, b;
        int64_t want, got;
        if (i & 1) { /* small values too: one or both halves zero */
            ua >>= next() % 32;
            ub >>= next() % 32;
        }
        a = (int32_t)ua;
        b = (int32_t)ub;
        if (fxli_lo16(ua) != (ua & 0xffffu))
            fail_msg("fxli_lo16(0x%08lx) = 0x%lx", (unsigned long)ua,
                     (unsigned long)fxli_lo16(ua));
        want = ((int64_t)a * b) >> 32;
        got = fxli_mulhi(a, b);
        if (got > want || got < want - (FXL_MUL64 ? 0 : 2))
            fail_msg("fxli_mulhi(%ld, %ld) = %ld, exact floor %ld", (long)a, (long)b,
                     (long)got, (long)want);
        want = (int64_t)(((uint64_t)ua * ub) >> 32);
        got = fxli_umulhi(ua, ub);
        if (got > want || got < want - (FXL_MUL64 ? 0 : 2))
            fail_msg("fxli_umulhi(%lu, %lu) = %ld, exact floor %ld", (unsigned long)ua,
                     (unsigned long)ub, (long)got, (long)want);
    }
}

static void test_mul_dot(void **state)
{
    int32_t a[3] = {1 << 30, 0, 0}, b[3] = {-(1 << 29), 7, 9};
    int32_t big[3] = {1 << 30, 1 << 30, 1 << 30}; /* |v|^2 = 3 */
    (void)state;
    assert_int_equal(fxli_mul_q30(1 << 30, 1 << 30), 1 << 30);
    assert_int_equal(fxli_mul_q30(-(1 << 30), 1 << 29), -(1 << 29));
#if FXL_MUL64 && FXL_ROUND
    assert_int_equal(fxli_mul_q30(3, 1 << 29), 2); /* 1.5 rounds to 2 */
#else
    assert_true(fxli_mul_q30(3, 1 << 29) <= 2); /* composed: floor, within 2^-28 */
#endif
    assert_int_equal(fxli_dot_q30(a, b), -(1 << 29));
    /* saturates instead of wrapping */
    assert_int_equal(fxli_dot_q30(big, big), INT32_MAX);
}

static void test_rsqrt(void **state)
{
    double worst = 0;
    uint64_t t;
    (void)state;
    for (t = (uint64_t)1 << 30; t < ((uint64_t)1 << 32); t += 99991) {
        double r = fxli_rsqrt_norm((uint32_t)t) / Q31;
        double e = fabs(r * sqrt(t / Q30) - 1);
        if (e > worst) worst = e;
    }
    printf("rsqrt max relative error %.3g\n", worst);
    assert_true(worst < (FXL_RSQRT_STEPS == 1 ? 1e-7 : 5e-9));
}

static void test_recip(void **state)
{
    double worst = 0;
    uint64_t m;
    (void)state;
    for (m = (uint64_t)1 << 31; m < ((uint64_t)1 << 32); m += 77773) {
        double r = fxli_recip_norm((uint32_t)m) / Q31;
        double e = fabs(r * (m / Q31) - 1);
        if (e > worst) worst = e;
    }
    printf("recip max relative error %.3g\n", worst);
    assert_true(worst < 5e-8);
}

static void test_normalize(void **state)
{
    double worst = 0, worst_len = 0;
    int i, k;
    int64_t zero[3] = {0, 0, 0}, tiny[3] = {0, 0, -1}, huge[3] = {(int64_t)1 << 61, -((int64_t)1 << 61), 5};
    int32_t out[3];
    fxl_ufloat len;
    (void)state;
    assert_int_equal(fxli_normalize3(zero, out, &len), 0);
    assert_int_equal(out[0] | out[1] | out[2], 0);
    assert_int_equal(fxli_normalize3(tiny, out, &len), 1);
    /* one Newton step leaves ~5e-8: about 50 Q2.30 steps */
    assert_true(abs(out[2] + (1 << 30)) <= (FXL_RSQRT_STEPS == 1 ? 64 : 2));
    assert_int_equal(out[0] | out[1], 0);
    assert_true(fabs(len.m * ldexp(1, len.e) - 1) < 1e-7);
    assert_int_equal(fxli_normalize3(huge, out, &len), 1);
    assert_true(fabs(out[0] / Q30 - sqrt(0.5)) < 1e-7);
    assert_true(fabs(len.m * ldexp(1, len.e) / (sqrt(2) * ldexp(1, 61)) - 1) < 1e-7);
    for (i = 0; i < 200000; i++) {
        int64_t v[3];
        double d[3], l = 0;
        int scale = (int)(next() % 50);
        for (k = 0; k < 3; k++) {
            d[k] = floor((uniform() - 0.5) * ldexp(1, scale));
            v[k] = (int64_t)d[k];
            l += d[k] * d[k];
        }
        if (l == 0)
            continue;
        l = sqrt(l);
        fxli_normalize3(v, out, &len);
        for (k = 0; k < 3; k++) {
            double e = fabs(out[k] / Q30 - d[k] / l);
            if (e > worst) worst = e;
        }
        if (fabs(len.m * ldexp(1, len.e) / l - 1) > worst_len)
            worst_len = fabs(len.m * ldexp(1, len.e) / l - 1);
    }
    printf("normalize max component error %.3g, length relative error %.3g\n", worst, worst_len);
    assert_true(worst < 1e-7);
    assert_true(worst_len < 1e-7);
}

/* x^s over all of [0,1] and s in [0,128]: error in 1/255 units. */
static void test_pow(void **state)
{
    static const double fixed_s[] = {0.15, 0.5, 1, 2, 3.5, 5, 10, 32, 64, 100, 127.9, 128};
    double worst = 0, worst_x = 0, worst_s = 0;
    int si, i;
    (void)state;
    /* exact corner values */
    assert_int_equal(fxli_pow_q30(0, 0), 1 << 30);        /* 0^0 = 1 */
    assert_int_equal(fxli_pow_q30(12345, 0), 1 << 30);
    assert_int_equal(fxli_pow_q30(0, FXL_INT(128)), 0);
    assert_int_equal(fxli_pow_q30(0, FXL_C(0.5)), 0);
    assert_int_equal(fxli_pow_q30(1 << 30, FXL_INT(128)), 1 << 30);
    assert_int_equal(fxli_pow_q30(-5, FXL_INT(2)), 0);      /* clamped */
    /* balanced tables are not exact at their nodes: about 2e-5 relative
     * per unit of exponent with the default log table */
    assert_true(abs(fxli_pow_q30(1 << 29, FXL_INT(1)) - (1 << 29)) < (1 << 29) / 20000);
    assert_true(abs(fxli_pow_q30(1 << 29, FXL_INT(2)) - (1 << 28)) < (1 << 28) / 10000);
    for (si = 0; si < 12 + 100; si++) {
        double sd = si < 12 ? fixed_s[si] : uniform() * 128;
        fxl_fixed s = (fxl_fixed)lround(sd * 65536);
        sd = s / 65536.0;
        for (i = 0; i <= 20000; i++) {
            int32_t x = (int32_t)((int64_t)i * (1 << 30) / 20000);
            int32_t xs[3];
            int j;
            xs[0] = x;
            xs[1] = (1 << 30) - i;          /* dense near 1 */
            xs[2] = i * 3 + 1;              /* dense near 0 */
            for (j = 0; j < 3; j++) {
                double e = fabs(fxli_pow_q30(xs[j], s) / Q30 - pow(xs[j] / Q30, sd)) * 255;
                if (e > worst) {
                    worst = e;
                    worst_x = xs[j] / Q30;
                    worst_s = sd;
                }
            }
        }
    }
    printf("pow max error %.4f/255 (x = %.9f, s = %.4f)\n", worst, worst_x, worst_s);
    assert_true(worst < 0.02);
}

static void test_cos(void **state)
{
    double worst = 0;
    int32_t d;
    (void)state;
    assert_int_equal(fxli_cos_deg_q30(0), 1 << 30);
    assert_int_equal(fxli_cos_deg_q30(FXL_INT(90)), 0);
    assert_true(abs(fxli_cos_deg_q30(FXL_INT(60)) - (1 << 29)) <= 2);
    for (d = 0; d <= FXL_INT(90); d += 331) {
        double e = fabs(fxli_cos_deg_q30(d) / Q30 - cos(d / 65536.0 * M_PI / 180));
        if (e > worst) worst = e;
    }
    printf("cos max error %.3g\n", worst);
    assert_true(worst < 4e-9);
}

/* fxli_unit_round_q30: every component the integer nearest to
 * v_i 2^30 / |v| (long double: a 64-bit mantissa, so t is good to about
 * 2^-33 here), on random vectors of every magnitude up to 2^31, the
 * zero vector, axes, and issue 15's light (0, -5.278, 0) and half vector. */
static void test_unit_round(void **state)
{
    static const int64_t axis[3] = {0, -345899, 0}; /* -5.278 in Q16.16 */
    int64_t v[3];
    int32_t o[3];
    long double worst = 0;
    int n, i;

    (void)state;
    srand(7);
    v[0] = v[1] = v[2] = 0;
    assert_int_equal(fxli_unit_round_q30(v, o), 0);
    assert_true(o[0] == 0 && o[1] == 0 && o[2] == 0);
    assert_int_equal(fxli_unit_round_q30(axis, o), 1);
    assert_true(o[0] == 0 && o[1] == -(1 << 30) && o[2] == 0);
    /* its half vector with the infinite viewer: (0, -1, 1) / sqrt 2, both
     * components the same magnitude, so n.h of (-1, -1, -1) is exactly 0 */
    v[0] = o[0];
    v[1] = o[1];
    v[2] = (int64_t)o[2] + (1 << 30);
    assert_int_equal(fxli_unit_round_q30(v, o), 1);
    assert_int_equal(o[0], 0);
    assert_int_equal(o[1], -o[2]);
    assert_int_equal(o[2], 759250125); /* round(2^30 / sqrt 2) */
    for (n = 0; n < 200000; n++) {
        long double S = 0, r;
        int bits = 1 + rand() % 32;
        for (i = 0; i < 3; i++) {
            int64_t m = ((int64_t)rand() << 16 ^ rand()) & (((int64_t)1 << bits) - 1);
            if (bits == 32 && m > ((int64_t)1 << 31))
                m = (int64_t)1 << 31;
            v[i] = rand() & 1 ? -m : m;
            if (rand() % 8 == 0)
                v[i] = 0;
            S += (long double)v[i] * (long double)v[i];
        }
        if (S == 0)
            continue;
        assert_int_equal(fxli_unit_round_q30(v, o), 1);
        r = sqrtl(S);
        for (i = 0; i < 3; i++) {
            long double t = (long double)v[i] * 1073741824.0L / r;
            long double e = fabsl((long double)o[i] - t);
            if (e > worst)
                worst = e;
            if (e > 0.5L + 1e-6L)
                fail_msg("v = (%lld, %lld, %lld): component %d is %ld, exact %.9Lf",
                         (long long)v[0], (long long)v[1], (long long)v[2], i,
                         (long)o[i], t);
        }
    }
    assert_true(worst <= 0.5L + 1e-6L);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_clz),     cmocka_unit_test(test_lo16_mulhi),
        cmocka_unit_test(test_mul_dot),
        cmocka_unit_test(test_rsqrt),   cmocka_unit_test(test_recip),
        cmocka_unit_test(test_normalize), cmocka_unit_test(test_pow),
        cmocka_unit_test(test_unit_round),
        cmocka_unit_test(test_cos),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
