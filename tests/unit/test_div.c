/*
 * test_div.c - the exact divisions of src/raster/fxl_raster_div.h against
 * C's 64-bit `/` and `%`, with the reciprocal digits of cores without a
 * divide (FXLI_DIVLU_RECIP, set here on the host) and, through the
 * library's fxli_divlu, without them:
 *   - fxli_recip31: floor(2^31 / d) or one less for every d in [2^15,
 *     2^16) (never above: fxli_div32_16 corrects only upwards);
 *   - fxli_div32_16: every divisor d in [2^15, 2^16) with numerators at
 *     the ends of the range, next to multiples of d and at random;
 *   - fxli_div32_recip (split into 16-bit products, FXLI_MUL_SPLIT, set
 *     here; the 64-bit product through fxli_project in test_xform):
 *     every divisor in [2^16, 2^17), a stride of [2^17, 2^24] (fxli_project's
 *     2w), random ones up to 2^31 - 1, with numerators at the ends of the
 *     range, next to multiples of d and at random;
 *   - fxli_recip32 without a divide (FXLI_RECIP32_NEWTON, set here):
 *     floor((2^32 - 1) / d) for every d in [2^16, 2^24] (fxli_project's
 *     2w) and, up to 2^31 - 1, every top 16 bits of d with the low bits
 *     0, 1, all ones and random;
 *   - fxli_divlu_body and fxli_divlu: divisors of every bit length,
 *     numerators with the high word 0, just below the divisor and random;
 *   - fxli_recip64: floor((2^64 - 1) / d) - 2^32 for normalised d;
 *   - fxli_div_preinv: random and extreme u1 < d, u0;
 *   - fxli_quot2_q30: min(floor(p / d), 2^30) for both quotients, around
 *     the clamp (p = d 2^30 - 1, d 2^30), d = 1, d near 2^32, p near 2^62;
 *   - fxli_div_small: every n in 2..64 with numerators of both signs at
 *     the ends of the range (|v| = 2^31 - 1), next to multiples of n and
 *     at random;
 *   - fxli_weigh_q30 split into 16-bit pieces (FXLI_MUL_SPLIT, set here)
 *     against the 64-bit product's fxli_rshift_round64: the ends of its
 *     range (l 0 and 2^30, d +-(2^30 - 1)), half-way cases, random;
 *   - the plane's 32-bit sums of products (fxl_raster_plane.c with
 *     FXLI_PLANE_MUL32): fxli_dot2_15 and fxli_dot2_15s against the
 *     64-bit floor((a1 b1 + a2 b2) / 2^15) and its remainder, fxli_lin16
 *     and fxli_lin16s against the 64-bit floor((ox g + oy h + 8) / 16)
 *     modulo 2^32, at the ends of their ranges (a -2^29, 2^29 - 1; b of
 *     the short form -2^15, 2^15 - 1, of the long one +-65535; g, h of
 *     the short form -2^26, 2^26 - 1, of the long one +-(2^31 - 1)), each
 *     fx, fy and at random; and the range tests fxli_short15 and
 *     fxli_short26 exactly at their bounds (in: -2^15, 2^15 - 1, out: one
 *     beyond; likewise 2^26), each argument on its own and in all four.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <cmocka.h>

#define FXLI_DIVLU_RECIP 1
#define FXLI_MUL_SPLIT 1
#define FXLI_RECIP32_NEWTON 1
#include "../../src/raster/fxl_raster_div.h"
#include "test_rng.h"

static uint64_t rng = 0x9e3779b97f4a7c15u;

static uint32_t next32(void)
{
    return (uint32_t)(rng_xs64(&rng) >> 16);
}

static uint64_t next64(void)
{
    return ((uint64_t)next32() << 32) | next32();
}

/* A divisor of random bit length (1..32 bits). */
static uint32_t rand_divisor(void)
{
    int bits = 1 + (int)(next32() % 32);
    uint32_t d = next32() >> (32 - bits);
    return d | (1u << (bits - 1));
}

static int fails;

static void check32_16(uint32_t n, uint32_t d, uint32_t r)
{
    uint32_t rem, q = fxli_div32_16(n, d, r, &rem);
    if (q != n / d || rem != n % d) {
        if (fails++ < 10)
            printf("fxli_div32_16(%u, %u) = %u rem %u, want %u rem %u\n",
                   (unsigned)n, (unsigned)d, (unsigned)q, (unsigned)rem,
                   (unsigned)(n / d), (unsigned)(n % d));
    }
}

static void div32_16(void **state)
{
    uint32_t d;
    int k;

    (void)state;
    fails = 0;
    for (d = 32768u; d < 65536u; d++) {
        uint32_t r = fxli_recip31(d), m;
        check32_16(0, d, r);
        check32_16(d - 1, d, r);
        check32_16(d, d, r);
        check32_16(0xffffffffu, d, r);
        check32_16(0xffffffffu - d, d, r);
        m = (0xffffffffu / d) * d; /* the largest multiple */
        check32_16(m, d, r);
        check32_16(m - 1, d, r);
        for (k = 0; k < 8; k++) {
            uint32_t n = next32();
            check32_16(n, d, r);
            m = (n / d) * d;
            check32_16(m, d, r);
            if (m > 0)
                check32_16(m - 1, d, r);
        }
    }
    assert_int_equal(fails, 0);
}

static void recip31(void **state)
{
    uint32_t d;

    (void)state;
    fails = 0;
    for (d = 32768u; d < 65536u; d++) {
        uint32_t r = fxli_recip31(d), want = 0x80000000u / d;
        if ((r != want && r != want - 1) && fails++ < 10)
            printf("fxli_recip31(%u) = %u, want %u or one less\n",
                   (unsigned)d, (unsigned)r, (unsigned)want);
    }
    assert_int_equal(fails, 0);
}

static void check32_recip(uint32_t a, uint32_t d, uint32_t R)
{
    uint32_t rem, q = fxli_div32_recip(a, d, R, &rem);
    if ((q != a / d || rem != a % d) && fails++ < 10)
        printf("fxli_div32_recip(%u, %u) = %u rem %u, want %u rem %u\n",
               (unsigned)a, (unsigned)d, (unsigned)q, (unsigned)rem,
               (unsigned)(a / d), (unsigned)(a % d));
}

/* The numerators of one divisor: the ends, next to multiples, random. */
static void div32_recip_d(uint32_t d, int nrand)
{
    uint32_t R = fxli_recip32(d), m = (0xffffffffu / d) * d;
    int k;

    check32_recip(0, d, R);
    check32_recip(d - 1, d, R);
    check32_recip(d, d, R);
    check32_recip(0xffffffffu, d, R);
    check32_recip(m, d, R);
    check32_recip(m - 1, d, R);
    for (k = 0; k < nrand; k++) {
        uint32_t a = next32() >> (next32() % 32);
        check32_recip(a, d, R);
        m = (a / d) * d;
        check32_recip(m, d, R);
        if (m > 0)
            check32_recip(m - 1, d, R);
    }
}

static void div32_recip(void **state)
{
    uint32_t d;
    int k;

    (void)state;
    fails = 0;
    for (d = 65536u; d < 131072u; d++)
        div32_recip_d(d, 4);
    for (d = 131072u; d <= 16777216u; d += 61)
        div32_recip_d(d, 1);
    div32_recip_d(16777216u, 1000);
    div32_recip_d(0x7fffffffu, 1000);
    for (k = 0; k < 100000; k++) {
        d = rand_divisor();
        if (d >= 65536u && d < 0x80000000u)
            div32_recip_d(d, 2);
    }
    assert_int_equal(fails, 0);
}

/* fxli_recip32 (FXLI_RECIP32_NEWTON) against the divide: the range its
 * user takes, fxli_project's d = 2w in [2^16, 2^24], whole; beyond, up
 * to 2^31 - 1, d = h 2^s + l for every h in [2^15, 2^16), s = 1..15 and
 * the low bits l at both ends and at random (the estimate depends on h
 * and s only; its distance from R is largest at the ends of l). */
static void check_recip32(uint32_t d)
{
    uint32_t R = fxli_recip32(d);
    if (R != 0xffffffffu / d && fails++ < 10)
        printf("fxli_recip32(%u) = %u, want %u\n", (unsigned)d,
               (unsigned)R, (unsigned)(0xffffffffu / d));
}

static void recip32(void **state)
{
    uint32_t d, h;
    int s;

    (void)state;
    fails = 0;
    for (d = 65536u; d <= 16777216u; d++)
        check_recip32(d);
    for (s = 9; s <= 15; s++)
        for (h = 32768u; h < 65536u; h++) {
            uint32_t lo = h << s, ones = (1u << s) - 1u;
            check_recip32(lo);
            check_recip32(lo + 1u);
            check_recip32(lo + ones);
            check_recip32(lo + (next32() & ones));
        }
    assert_int_equal(fails, 0);
}

static void check_divlu(uint32_t u1, uint32_t u0, uint32_t v)
{
    uint64_t u = ((uint64_t)u1 << 32) | u0;
    uint32_t want = (uint32_t)(u / v), a = fxli_divlu_body(u1, u0, v),
             b = fxli_divlu(u1, u0, v);
    if (a != want || b != want) {
        if (fails++ < 10)
            printf("divlu(%u, %u, %u): recip %u, library %u, want %u\n",
                   (unsigned)u1, (unsigned)u0, (unsigned)v, (unsigned)a,
                   (unsigned)b, (unsigned)want);
    }
}

static void divlu(void **state)
{
    int k;

    (void)state;
    fails = 0;
    for (k = 0; k < 200000; k++) {
        uint32_t v = rand_divisor(), u1, u0 = next32();
        check_divlu(0, u0, v);
        check_divlu(v - 1, u0, v);
        check_divlu(v - 1, 0xffffffffu, v);
        u1 = next32() % v;
        check_divlu(u1, u0, v);
        check_divlu(u1, 0, v);
    }
    /* the extremes */
    check_divlu(0, 0, 1);
    check_divlu(0, 0xffffffffu, 1);
    check_divlu(0xfffffffeu, 0xffffffffu, 0xffffffffu);
    check_divlu(0x7fffffffu, 0xffffffffu, 0x80000000u);
    check_divlu(0x7fffffffu, 0, 0x80000000u);
    check_divlu(0x8000u, 0, 0x8001u);
    assert_int_equal(fails, 0);
}

static void check_recip64(uint32_t d)
{
    uint32_t want = (uint32_t)(UINT64_MAX / d - ((uint64_t)1 << 32));
    uint32_t got = fxli_recip64(d);
    if (got != want && fails++ < 10)
        printf("fxli_recip64(%u) = %u, want %u\n", (unsigned)d,
               (unsigned)got, (unsigned)want);
}

static void recip64(void **state)
{
    uint32_t d;
    int k;

    (void)state;
    fails = 0;
    for (d = 0x80000000u; d < 0x80010000u; d++)
        check_recip64(d);
    for (d = 0xffffffffu; d > 0xfffeffffu; d--)
        check_recip64(d);
    for (k = 0; k < 200000; k++)
        check_recip64(next32() | 0x80000000u);
    assert_int_equal(fails, 0);
}

static void check_preinv(uint32_t u1, uint32_t u0, uint32_t d, uint32_t v)
{
    uint64_t u = ((uint64_t)u1 << 32) | u0;
    uint32_t got = fxli_div_preinv(u1, u0, d, v);
    if (got != (uint32_t)(u / d) && fails++ < 10)
        printf("fxli_div_preinv(%u, %u, %u) = %u, want %u\n", (unsigned)u1,
               (unsigned)u0, (unsigned)d, (unsigned)got,
               (unsigned)(u / d));
}

static void div_preinv(void **state)
{
    int k;

    (void)state;
    fails = 0;
    for (k = 0; k < 100000; k++) {
        uint32_t d = next32() | 0x80000000u, v = fxli_recip64(d);
        uint32_t u1 = next32() % d, u0 = next32();
        uint64_t m;
        check_preinv(u1, u0, d, v);
        check_preinv(0, u0, d, v);
        check_preinv(d - 1, u0, d, v);
        check_preinv(d - 1, 0xffffffffu, d, v);
        check_preinv(u1, 0, d, v);
        /* next to a multiple of d */
        m = ((((uint64_t)u1 << 32) | u0) / d) * d;
        check_preinv((uint32_t)(m >> 32), (uint32_t)m, d, v);
        if (m > 0) {
            m--;
            check_preinv((uint32_t)(m >> 32), (uint32_t)m, d, v);
        }
    }
    check_preinv(0x7fffffffu, 0xffffffffu, 0x80000000u, fxli_recip64(0x80000000u));
    check_preinv(0xfffffffeu, 0xffffffffu, 0xffffffffu, fxli_recip64(0xffffffffu));
    assert_int_equal(fails, 0);
}

static int32_t want_q30(uint64_t p, uint32_t d)
{
    uint64_t q = p / d;
    return q >= ((uint64_t)1 << 30) ? (int32_t)1 << 30 : (int32_t)q;
}

static void check_quot2(uint64_t p1, uint64_t p2, uint32_t d)
{
    int32_t l1, l2;
    fxli_quot2_q30(p1, p2, d, &l1, &l2);
    if ((l1 != want_q30(p1, d) || l2 != want_q30(p2, d)) && fails++ < 10)
        printf("fxli_quot2_q30(%llu, %llu, %u) = %d, %d, want %d, %d\n",
               (unsigned long long)p1, (unsigned long long)p2, (unsigned)d,
               (int)l1, (int)l2, (int)want_q30(p1, d), (int)want_q30(p2, d));
}

static void quot2_q30(void **state)
{
    const uint64_t lim = (uint64_t)1 << 62;
    int k;

    (void)state;
    fails = 0;
    for (k = 0; k < 200000; k++) {
        uint32_t d = rand_divisor();
        uint64_t e = (uint64_t)d << 30; /* the clamp's edge */
        uint64_t p1 = next64() % lim, p2 = next64() % (e < lim ? e : lim);
        check_quot2(p1, p2, d);
        check_quot2(p2, p1, d);
        if (e < lim) {
            /* p >> 30 = d - 1 and d: below the clamp and at it (there
             * the quotient is 2^30 + (p - e) / d, clamped) */
            check_quot2(e - 1, e, d);
            check_quot2(e, e - 1, d);
            check_quot2(e + ((uint64_t)1 << 30) - 1, e - d, d);
        }
        check_quot2(0, p2, d);
        check_quot2(p2 / 2, p2 - p2 / 3, d);
        check_quot2(((p2 / d) * d), ((p2 / d) * d) - (p2 >= d ? 1 : 0), d);
    }
    check_quot2(lim - 1, lim - 1, 1);
    check_quot2(((uint64_t)1 << 31) - 1, ((uint64_t)1 << 30) + 1, 1);
    check_quot2(((uint64_t)1 << 30) - 1, 0, 1);
    check_quot2(lim - 1, lim - 1, 0xffffffffu);
    check_quot2(((uint64_t)0xffffffffu << 30) - 1, 12345, 0xffffffffu);
    assert_int_equal(fails, 0);
}

static void check_small(int32_t v, int n)
{
    int32_t got = fxli_div_small(v, n);
    if (got != v / n && fails++ < 10)
        printf("fxli_div_small(%d, %d) = %d, want %d\n", (int)v, n, (int)got,
               (int)(v / n));
}

static void div_small(void **state)
{
    int n, k, neg;

    (void)state;
    fails = 0;
    for (n = 2; n <= 64; n++)
        for (neg = 0; neg < 2; neg++) {
            int32_t top = 0x7fffffff - 0x7fffffff % n; /* largest multiple */
            check_small(0, n);
            check_small((neg ? -(n - 1) : (n - 1)), n);
            check_small((neg ? -n : n), n);
            check_small((neg ? -0x7fffffff : 0x7fffffff), n);
            check_small((neg ? -top : top), n);
            check_small((neg ? -(top - 1) : (top - 1)), n);
            for (k = 0; k < 20000; k++) {
                int32_t v = (int32_t)(next32() & 0x7fffffffu) >> (next32() % 31);
                int32_t m = v - v % n;
                check_small((neg ? -v : v), n);
                check_small((neg ? -m : m), n);
                if (m > 0)
                    check_small((neg ? -(m - 1) : (m - 1)), n);
            }
        }
    assert_int_equal(fails, 0);
}

static void check_weigh(int32_t l, int32_t d)
{
    int32_t want = (int32_t)fxli_rshift_round64((int64_t)l * d, 30);
    int32_t got = fxli_weigh_q30(l, d);
    if (got != want && fails++ < 10)
        printf("fxli_weigh_q30(%d, %d) = %d, want %d\n", (int)l, (int)d,
               (int)got, (int)want);
}

static void weigh_q30(void **state)
{
    static const int32_t ls[] = {0, 1, 2, 32767, 32768, 32769, (1 << 29) - 1,
                                 1 << 29, (1 << 30) - 1, 1 << 30};
    static const int32_t ds[] = {0, 1, -1, 2, -2, 32767, -32768, 32768,
                                 -32769, (1 << 29), -(1 << 29),
                                 (1 << 30) - 1, -(1 << 30) + 1};
    size_t i, j;
    int k;

    (void)state;
    fails = 0;
    for (i = 0; i < sizeof ls / sizeof ls[0]; i++)
        for (j = 0; j < sizeof ds / sizeof ds[0]; j++)
            check_weigh(ls[i], ds[j]);
    for (k = 0; k < 1000000; k++) {
        int32_t l = (int32_t)(next32() % ((1u << 30) + 1));
        int32_t d = (int32_t)(next32() % ((1u << 31) - 1)) - ((1 << 30) - 1);
        check_weigh(l, d);
        /* l d an odd multiple of 2^29: the rounding's half-way case */
        check_weigh(1 << 29, (d | 1) % ((1 << 30) - 1));
        check_weigh(l, d >> (next32() % 30));
    }
    assert_int_equal(fails, 0);
}

/* a b over a power of two, the reference: floor(x / 2^s) of a 64-bit x */
static int64_t floor_shift(int64_t x, int s)
{
    int64_t d = (int64_t)1 << s;
    int64_t q = x / d;

    return (x % d != 0 && x < 0) ? q - 1 : q;
}

static void check_dot2(int32_t a1, int32_t b1, int32_t a2, int32_t b2,
                       int shortb)
{
    int64_t x = (int64_t)a1 * b1 + (int64_t)a2 * b2;
    int64_t want = floor_shift(x, 15);
    uint32_t wlo = (uint32_t)(x - want * 32768), lo = 0xffffffffu;
    int32_t got = shortb ? fxli_dot2_15s(a1, b1, a2, b2, &lo)
                         : fxli_dot2_15(a1, b1, a2, b2, &lo);

    if ((got != want || lo != wlo) && fails++ < 10)
        printf("fxli_dot2_15%s(%d, %d, %d, %d) = %d (lo %u), want %lld "
               "(lo %u)\n",
               shortb ? "s" : "", (int)a1, (int)b1, (int)a2, (int)b2,
               (int)got, (unsigned)lo, (long long)want, (unsigned)wlo);
}

static void dot2_15(void **state)
{
    /* a in [-2^29, 2^29); b of fxli_dot2_15 |b| < 2^16, of fxli_dot2_15s
     * [-2^15, 2^15) */
    static const int32_t as[] = {0, 1, -1, 32767, 32768, -32768, -32769,
                                 (1 << 29) - 1, -(1 << 29),
                                 (1 << 29) - 32768, -(1 << 29) + 32767};
    static const int32_t bl[] = {0, 1, -1, 32767, -32768, 32768, -32769,
                                 65535, -65535};
    static const int32_t bs[] = {0, 1, -1, 32767, -32768, 16384, -16385};
    size_t i, j, k, l;
    int n;

    (void)state;
    fails = 0;
    for (i = 0; i < sizeof as / sizeof as[0]; i++)
        for (j = 0; j < sizeof as / sizeof as[0]; j++) {
            for (k = 0; k < sizeof bl / sizeof bl[0]; k++)
                for (l = 0; l < sizeof bl / sizeof bl[0]; l++)
                    check_dot2(as[i], bl[k], as[j], bl[l], 0);
            for (k = 0; k < sizeof bs / sizeof bs[0]; k++)
                for (l = 0; l < sizeof bs / sizeof bs[0]; l++)
                    check_dot2(as[i], bs[k], as[j], bs[l], 1);
        }
    for (n = 0; n < 1000000; n++) {
        int32_t a1 = (int32_t)(next32() >> 2) - (1 << 29);
        int32_t a2 = (int32_t)(next32() >> 2) - (1 << 29);
        int32_t b1 = (int32_t)(next32() % 131071u) - 65535;
        int32_t b2 = (int32_t)(next32() % 131071u) - 65535;
        check_dot2(a1, b1, a2, b2, 0);
        check_dot2(a1, (int32_t)(next32() >> 16) - 32768, a2,
                   (int32_t)(next32() >> 16) - 32768, 1);
    }
    assert_int_equal(fails, 0);
}

static void check_lin16(int32_t ox, int32_t oy, int32_t g, int32_t h,
                        int shortg)
{
    uint32_t want = (uint32_t)floor_shift(
        (int64_t)ox * g + (int64_t)oy * h + 8, 4);
    uint32_t got = shortg ? fxli_lin16s(ox, oy, g, h) : fxli_lin16(ox, oy, g, h);

    if (got != want && fails++ < 10)
        printf("fxli_lin16%s(%d, %d, %d, %d) = %u, want %u\n",
               shortg ? "s" : "", (int)ox, (int)oy, (int)g, (int)h,
               (unsigned)got, (unsigned)want);
}

static void lin16(void **state)
{
    /* the plane's ox, oy: below 2^20 in magnitude; here up to 2^24 */
    static const int32_t gl[] = {0, 1, -1, 15, -16, (1 << 26) - 1,
                                 -(1 << 26), 1 << 26, -(1 << 26) - 1,
                                 0x7fffffff, -0x7fffffff};
    static const int32_t gs[] = {0, 1, -1, 15, -16, 17, -17, (1 << 26) - 1,
                                 -(1 << 26), (1 << 26) - 16, -(1 << 26) + 15};
    static const int32_t os[] = {0, 8, -8, (1 << 20) - 1, -(1 << 20) + 1,
                                 (1 << 24) - 1, -(1 << 24)};
    size_t i, j, k, l;
    int f, e, n;

    (void)state;
    fails = 0;
    for (i = 0; i < sizeof os / sizeof os[0]; i++)
        for (j = 0; j < sizeof os / sizeof os[0]; j++)
            for (f = 0; f < 16; f++)
                for (e = 0; e < 16; e += 5) {
                    /* ox with each fraction, oy with some */
                    int32_t ox = (os[i] & ~15) + f, oy = (os[j] & ~15) + e;
                    for (k = 0; k < sizeof gl / sizeof gl[0]; k++)
                        for (l = 0; l < sizeof gl / sizeof gl[0]; l++)
                            check_lin16(ox, oy, gl[k], gl[l], 0);
                    for (k = 0; k < sizeof gs / sizeof gs[0]; k++)
                        for (l = 0; l < sizeof gs / sizeof gs[0]; l++)
                            check_lin16(ox, oy, gs[k], gs[l], 1);
                }
    for (n = 0; n < 1000000; n++) {
        int32_t ox = (int32_t)(next32() >> 11) - (1 << 20);
        int32_t oy = (int32_t)(next32() >> 11) - (1 << 20);
        check_lin16(ox, oy, (int32_t)next32(), (int32_t)next32(), 0);
        check_lin16(ox, oy, (int32_t)(next32() >> 5) - (1 << 26),
                    (int32_t)(next32() >> 5) - (1 << 26), 1);
    }
    assert_int_equal(fails, 0);
}

/* fxli_short15 (fxli_short26: bits 26) against its definition, each
 * argument at and beyond the bounds with the others in range */
static void short_ranges(void **state)
{
    static const int32_t v15[] = {0, 1, -1, 32767, -32768, 32768, -32769,
                                  65535, -65535, 0x7fffffff,
                                  -0x7fffffff - 1};
    static const int32_t v26[] = {0, 1, -1, (1 << 26) - 1, -(1 << 26),
                                  1 << 26, -(1 << 26) - 1, 0x7fffffff,
                                  -0x7fffffff - 1};
    size_t i;
    int p;

    (void)state;
    fails = 0;
    for (p = 0; p < 4; p++) {
        for (i = 0; i < sizeof v15 / sizeof v15[0]; i++) {
            int32_t b[4] = {0, -32768, 32767, 5};
            int want = v15[i] >= -32768 && v15[i] < 32768;
            b[p] = v15[i];
            if (fxli_short15(b[0], b[1], b[2], b[3]) != want && fails++ < 10)
                printf("fxli_short15 with %d in place %d: %d\n",
                       (int)v15[i], p, !want);
        }
        for (i = 0; i < sizeof v26 / sizeof v26[0]; i++) {
            int32_t g[4] = {0, -(1 << 26), (1 << 26) - 1, -7};
            int want = v26[i] >= -(1 << 26) && v26[i] < (1 << 26);
            g[p] = v26[i];
            if (fxli_short26(g[0], g[1], g[2], g[3]) != want && fails++ < 10)
                printf("fxli_short26 with %d in place %d: %d\n",
                       (int)v26[i], p, !want);
        }
    }
    /* each value in all four places (no other argument's bits) */
    for (i = 0; i < sizeof v15 / sizeof v15[0]; i++) {
        int32_t v = v15[i];
        if (fxli_short15(v, v, v, v) != (v >= -32768 && v < 32768) &&
            fails++ < 10)
            printf("fxli_short15 with %d in every place\n", (int)v);
    }
    for (i = 0; i < sizeof v26 / sizeof v26[0]; i++) {
        int32_t v = v26[i];
        if (fxli_short26(v, v, v, v) != (v >= -(1 << 26) && v < (1 << 26)) &&
            fails++ < 10)
            printf("fxli_short26 with %d in every place\n", (int)v);
    }
    assert_int_equal(fails, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(recip31),
        cmocka_unit_test(div32_16),
        cmocka_unit_test(div32_recip),
        cmocka_unit_test(recip32),
        cmocka_unit_test(divlu),
        cmocka_unit_test(recip64),
        cmocka_unit_test(div_preinv),
        cmocka_unit_test(quot2_q30),
        cmocka_unit_test(div_small),
        cmocka_unit_test(weigh_q30),
        cmocka_unit_test(dot2_15),
        cmocka_unit_test(lin16),
        cmocka_unit_test(short_ranges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
