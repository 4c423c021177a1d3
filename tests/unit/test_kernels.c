/*
 * test_kernels.c - every specialised shading kernel gives the general
 * kernel's bits. For random scenes of each kernel class (fxl_program.h,
 * FXL_KERNEL_*): fxl_compile must choose that kernel, and fxl_shade_batch
 * with it must write exactly what the same program forced to
 * FXL_KERNEL_GENERAL writes (the per-vertex shade_simple/shade_vertex path
 * of before the kernels), front and back, for random vertices (long,
 * short, zero and non-unit normals; positions near and far). Built against
 * both FXL_MUL64 settings (mk/kernels.mk).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "fixlight/fixlight.h"
#include "light/fxl_program.h" /* FXL_PG_KERNEL (tests are built with -Isrc) */

#define NV 48
#define SCENES 400

static uint32_t rng = 12345u;

static uint32_t next(void)
{
    rng = rng * 1664525u + 1013904223u;
    return rng >> 8; /* 24 bits */
}

/* uniform in [lo, hi] (Q16.16) */
static fxl_fixed rnd(double lo, double hi)
{
    return (fxl_fixed)((lo + (hi - lo) * (double)next() / 16777215.0) * 65536.0);
}

static void colour(fxl_fixed c[4], double hi)
{
    c[0] = rnd(0, hi);
    c[1] = rnd(0, hi);
    c[2] = rnd(0, hi);
    c[3] = FXL_ONE;
}

enum { CL_DIR, CL_DIR_SPEC, CL_POINT };

/* a random scene of class cl, into st */
static void scene(fxl_state *st, int cl)
{
    unsigned i, n = 1 + next() % FXL_MAX_LIGHTS;
    fxl_fixed v[4];
    fxl_state_init(st);
    colour(v, 1);
    fxl_light_modelv(st, FXL_LIGHT_MODEL_AMBIENT, v);
    colour(v, 1);
    fxl_materialv(st, FXL_FRONT_AND_BACK, FXL_DIFFUSE, v);
    colour(v, 1);
    fxl_materialv(st, FXL_FRONT_AND_BACK, FXL_AMBIENT, v);
    colour(v, 0.5);
    fxl_materialv(st, FXL_FRONT_AND_BACK, FXL_EMISSION, v);
    colour(v, 1);
    v[0] += FXL_ONE / 8; /* not all zero */
    if (cl == CL_DIR)
        v[0] = v[1] = v[2] = 0; /* no specular anywhere */
    fxl_materialv(st, FXL_FRONT_AND_BACK, FXL_SPECULAR, v);
    /* shininess 0 now and then: x^0 = 1 */
    fxl_materialf(st, FXL_FRONT_AND_BACK, FXL_SHININESS, next() % 8 ? rnd(0, 128) : 0);
    if (next() % 3 == 0)
        fxl_normalize_enable(st, 0);
    if (cl == CL_POINT && next() % 2)
        fxl_light_modeli(st, FXL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    for (i = 0; i < n; i++) {
        int positional = cl == CL_POINT && (i == 0 || next() % 3);
        v[0] = rnd(-4, 4);
        v[1] = rnd(-4, 4);
        v[2] = rnd(-4, 4);
        v[3] = positional ? (next() % 4 ? FXL_ONE : rnd(0.25, 2)) : 0;
        if (positional && next() % 4 == 0) { /* on the Q16.16 grid */
            v[0] &= ~0xffff;
            v[1] &= ~0xffff;
            v[2] &= ~0xffff;
        }
        fxl_lightv(st, i, FXL_POSITION, v);
        colour(v, 1);
        fxl_lightv(st, i, FXL_DIFFUSE, v);
        colour(v, next() % 3 ? 0 : 0.5);
        fxl_lightv(st, i, FXL_AMBIENT, v);
        colour(v, i == 0 || next() % 4 ? 1 : 0); /* light 0 has a specular term */
        v[0] += i == 0 ? FXL_ONE / 8 : 0;
        fxl_lightv(st, i, FXL_SPECULAR, v);
        if (positional && next() % 3 == 0) /* constant: folded into the colours */
            fxl_light_attenuation(st, i, rnd(0.5, 3), 0, 0);
        fxl_light_enable(st, i, 1);
    }
}

static void vertices(fxl_vec3 *pos, fxl_vec3 *nrm)
{
    unsigned i;
    for (i = 0; i < NV; i++) {
        double r = next() % 4 == 0 ? 200 : 8;
        pos[i].x = rnd(-r, r);
        pos[i].y = rnd(-r, r);
        pos[i].z = rnd(-r, r);
        switch (next() % 6) {
        case 0: /* zero normal */
            nrm[i].x = nrm[i].y = nrm[i].z = 0;
            break;
        case 1: /* long */
            nrm[i].x = rnd(-300, 300);
            nrm[i].y = rnd(-300, 300);
            nrm[i].z = rnd(-300, 300);
            break;
        case 2: /* short */
            nrm[i].x = rnd(-0.01, 0.01);
            nrm[i].y = rnd(-0.01, 0.01);
            nrm[i].z = rnd(-0.01, 0.01);
            break;
        default:
            nrm[i].x = rnd(-1, 1);
            nrm[i].y = rnd(-1, 1);
            nrm[i].z = rnd(-1, 1);
        }
    }
}

static void check_class(int cl, unsigned want)
{
    static fxl_state st;
    static fxl_program prog, gen;
    static fxl_vec3 pos[NV], nrm[NV];
    static fxl_color f1[NV], b1[NV], f2[NV], b2[NV], f3;
    unsigned s, i, chosen = 0;
    for (s = 0; s < SCENES; s++) {
        scene(&st, cl);
        assert_int_equal(fxl_compile(&st, &prog), FXL_OK);
        if (!(prog.flags & FXL_PG_SIMPLE))
            continue; /* colours too large for the 32-bit path: general */
        assert_int_equal(FXL_PG_KERNEL(prog.flags), want);
        chosen++;
        gen = prog;
        gen.flags = (uint16_t)(gen.flags & ~FXL_PG_KERNEL_MASK); /* FXL_KERNEL_GENERAL */
        vertices(pos, nrm);
        memset(f1, 0x55, sizeof f1);
        memset(f2, 0xaa, sizeof f2);
        memset(b1, 0x55, sizeof b1);
        memset(b2, 0xaa, sizeof b2);
        assert_int_equal(fxl_shade_batch(&prog, NV, pos, nrm, NULL, f1, b1), FXL_OK);
        assert_int_equal(fxl_shade_batch(&gen, NV, pos, nrm, NULL, f2, b2), FXL_OK);
        for (i = 0; i < NV; i++) {
            if (memcmp(&f1[i], &f2[i], sizeof f1[i]) || memcmp(&b1[i], &b2[i], sizeof b1[i]))
                fail_msg("class %d scene %u vertex %u: kernel %u gives %d %d %d %d, "
                         "general %d %d %d %d", cl, s, i, want, f1[i].r, f1[i].g, f1[i].b,
                         f1[i].a, f2[i].r, f2[i].g, f2[i].b, f2[i].a);
            /* fxl_shade of one vertex: the same bits */
            assert_int_equal(fxl_shade(&prog, &pos[i], &nrm[i], NULL, &f3, NULL), FXL_OK);
            assert_memory_equal(&f3, &f1[i], sizeof f3);
        }
        /* back NULL: the same fronts */
        memset(f2, 0, sizeof f2);
        assert_int_equal(fxl_shade_batch(&prog, NV, pos, nrm, NULL, f2, NULL), FXL_OK);
        assert_memory_equal(f1, f2, sizeof f1);
    }
    /* most random scenes must reach the kernel, or this tests nothing */
    assert_true(chosen > SCENES / 2);
}

static void test_dir(void **state)
{
    (void)state;
    check_class(CL_DIR, FXL_KERNEL_DIR);
}

static void test_dir_spec(void **state)
{
    (void)state;
    check_class(CL_DIR_SPEC, FXL_KERNEL_DIR_SPEC);
}

static void test_point(void **state)
{
    (void)state;
    check_class(CL_POINT, FXL_KERNEL_POINT);
}

/* scenes the specialised kernels do not cover get the general one */
static void test_general_choice(void **state)
{
    static fxl_state st;
    static fxl_program prog;
    const fxl_fixed pos[4] = {FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE};
    (void)state;
    fxl_state_init(&st);
    fxl_light_enable(&st, 0, 1);
    fxl_lightv(&st, 0, FXL_POSITION, pos);
    fxl_light_attenuation(&st, 0, FXL_ONE, FXL_ONE / 4, 0);
    assert_int_equal(fxl_compile(&st, &prog), FXL_OK);
    assert_int_equal(FXL_PG_KERNEL(prog.flags), FXL_KERNEL_GENERAL);
    fxl_light_attenuation(&st, 0, FXL_ONE, 0, 0);
    fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, FXL_INT(30));
    assert_int_equal(fxl_compile(&st, &prog), FXL_OK);
    assert_int_equal(FXL_PG_KERNEL(prog.flags), FXL_KERNEL_GENERAL);
    fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, FXL_INT(180));
    fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, 1);
    assert_int_equal(fxl_compile(&st, &prog), FXL_OK);
    assert_int_equal(FXL_PG_KERNEL(prog.flags), FXL_KERNEL_GENERAL);
    /* a kernel index this build does not have: refused */
    fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, 0);
    assert_int_equal(fxl_compile(&st, &prog), FXL_OK);
    assert_int_equal(FXL_PG_KERNEL(prog.flags), FXL_KERNEL_POINT);
    prog.flags = (uint16_t)(prog.flags | FXL_PG_KERNEL_MASK);
    {
        fxl_vec3 v = {0, 0, 0}, n = {0, 0, FXL_ONE};
        fxl_color c;
        assert_int_equal(fxl_shade_batch(&prog, 1, &v, &n, NULL, &c, NULL), FXL_ERR_PROGRAM);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dir),
        cmocka_unit_test(test_dir_spec),
        cmocka_unit_test(test_point),
        cmocka_unit_test(test_general_choice),
    };
    printf("FXL_MUL64=%d\n", FXL_MUL64);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
