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
#include <math.h>
#include <cmocka.h>

#include "fixlight/fixlight.h"
#include "light/fxl_program.h" /* FXL_PG_KERNEL (tests are built with -Isrc) */
#include "common/fxl_internal.h" /* fxli_pow_zero_cut, fxli_pow_q30 */
#include "test_rng.h"

/* fxl_shade.c again, for its static attenuation steps (test_attenuation):
 * its external functions renamed, as the library's are linked too */
#define fxl_shade tk_shade
#define fxl_shade_batch tk_shade_batch
#define fxli_shade_batch_checked tk_shade_batch_checked
#define fxl_shade_batch_general tk_shade_batch_general
#define fxl_shade_batch_dir tk_shade_batch_dir
#define fxl_shade_batch_dir_spec tk_shade_batch_dir_spec
#define fxl_shade_batch_point tk_shade_batch_point
#define fxl_shade_batch_att_spot tk_shade_batch_att_spot
#define fxli_shade_batch_separate tk_shade_batch_separate
#define fxl_program_kernel_name tk_program_kernel_name
/* (fxl_shade calls it before its definition: the header's prototype is of
 * the library's name) */
fxl_status fxl_shade_batch(const fxl_program *prog, size_t count, const fxl_vec3 *positions,
                           const fxl_vec3 *normals, const fxl_color *vcolors, fxl_color *front,
                           fxl_color *back);
#include "light/fxl_shade.c"
#undef fxl_shade
#undef fxl_shade_batch
#undef fxli_shade_batch_checked
#undef fxl_shade_batch_general
#undef fxl_shade_batch_dir
#undef fxl_shade_batch_dir_spec
#undef fxl_shade_batch_point
#undef fxl_shade_batch_att_spot
#undef fxli_shade_batch_separate
#undef fxl_program_kernel_name

#define NV 48
#define SCENES 400

static uint32_t rng = 12345u;

static uint32_t next(void) { return rng_lcg(&rng) >> 8; /* 24 bits */ }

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

enum { CL_DIR, CL_DIR_SPEC, CL_POINT, CL_ATT_SPOT };

/* light i of an attenuation/spot scene: varying attenuation (k0 below 1
 * now and then: attenuation above 1 near the light, the general path's
 * vertices; k0 = 0: infinite at distance 0), a spot cone, or both; light 0
 * always gets one of them, so that the scene needs the kernel */
static void att_spot(fxl_state *st, unsigned i, int must)
{
    unsigned kind = next() % 4; /* 0 plain (unless must), 1 att, 2 spot, 3 both */
    if (must && kind == 0)
        kind = 1 + next() % 3;
    if (kind & 1) {
        fxl_fixed k0 = next() % 5 == 0 ? rnd(0, 0.9) : rnd(0.5, 3);
        fxl_fixed k1 = next() % 3 ? rnd(0, 0.5) : 0, k2 = next() % 3 ? rnd(0, 0.2) : 0;
        if (next() % 8 == 0)
            k0 = 0;
        if (k1 == 0 && k2 == 0)
            k2 = rnd(0.001, 0.2);
        fxl_light_attenuation(st, i, k0, k1, k2);
    }
    if (kind & 2) {
        fxl_fixed d[3];
        d[0] = rnd(-1, 1);
        d[1] = rnd(-1, 1);
        d[2] = rnd(-1, 1);
        d[0] += d[0] == 0 && d[1] == 0 && d[2] == 0 ? FXL_ONE : 0;
        fxl_lightv(st, i, FXL_SPOT_DIRECTION, d);
        fxl_lightf(st, i, FXL_SPOT_CUTOFF, next() % 6 == 0 ? FXL_INT(90) : rnd(1, 89));
        fxl_lightf(st, i, FXL_SPOT_EXPONENT, next() % 3 == 0 ? 0 : rnd(0, 128));
    }
}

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
    if ((cl == CL_POINT || cl == CL_ATT_SPOT) && next() % 2)
        fxl_light_modeli(st, FXL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    for (i = 0; i < n; i++) {
        int positional = (cl == CL_POINT || cl == CL_ATT_SPOT) && (i == 0 || next() % 3);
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
        if (next() % 6 == 0) /* negative now and then: sums below 0, clamped */
            v[next() % 3] = -rnd(0, 2);
        fxl_lightv(st, i, FXL_DIFFUSE, v);
        colour(v, next() % 3 ? 0 : 0.5);
        fxl_lightv(st, i, FXL_AMBIENT, v);
        colour(v, i == 0 || next() % 4 ? 1 : 0); /* light 0 has a specular term */
        v[0] += i == 0 ? FXL_ONE / 8 : 0;
        fxl_lightv(st, i, FXL_SPECULAR, v);
        if (positional && next() % 3 == 0) /* constant: folded into the colours */
            fxl_light_attenuation(st, i, rnd(0.5, 3), 0, 0);
        if (cl == CL_ATT_SPOT && positional)
            att_spot(st, i, i == 0);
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

/* some vertices at a light (distance 0), just off it (attenuation above
 * 1 when k0 < 1), or more than 32767 away on an axis (the 64-bit P - V) */
static void near_lights(const fxl_state *st, fxl_vec3 *pos)
{
    unsigned i;
    for (i = 0; i < NV; i++) {
        const fxl_light *l = &st->light[next() % FXL_MAX_LIGHTS];
        switch (next() % 10) {
        case 0:
            if (l->position.w == FXL_ONE) { /* exactly at the light */
                pos[i].x = l->position.x;
                pos[i].y = l->position.y;
                pos[i].z = l->position.z;
            }
            break;
        case 1:
            if (l->position.w == FXL_ONE) { /* within 1/16 of it */
                pos[i].x = l->position.x + rnd(-0.0625, 0.0625);
                pos[i].y = l->position.y + rnd(-0.0625, 0.0625);
                pos[i].z = l->position.z + rnd(-0.0625, 0.0625);
            }
            break;
        case 2:
            pos[i].x = next() % 2 ? rnd(32000, 32767) : rnd(-32767, -32000);
            break;
        default:
            break;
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
        if (cl == CL_ATT_SPOT)
            near_lights(&st, pos);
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

static void test_att_spot(void **state)
{
    (void)state;
    check_class(CL_ATT_SPOT, FXL_KERNEL_ATT_SPOT);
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
    assert_int_equal(FXL_PG_KERNEL(prog.flags), FXL_KERNEL_ATT_SPOT);
    fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, 1); /* two-sided: general */
    assert_int_equal(fxl_compile(&st, &prog), FXL_OK);
    assert_int_equal(FXL_PG_KERNEL(prog.flags), FXL_KERNEL_GENERAL);
    fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, 0);
    fxl_light_attenuation(&st, 0, FXL_ONE, 0, 0);
    fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, FXL_INT(30));
    assert_int_equal(fxl_compile(&st, &prog), FXL_OK);
    assert_int_equal(FXL_PG_KERNEL(prog.flags), FXL_KERNEL_ATT_SPOT);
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

/* Each kernel's entry: fxl_shade_batch's bits for a program of its
 * kernel, FXL_ERR_PROGRAM (nothing written) for one of another kernel;
 * fxl_shade_batch_general lights every program; fxl_program_kernel_name
 * names the entry. One scene of each class. */
static void test_entries(void **state)
{
    static const struct {
        int cl;
        fxl_shade_batch_fn fn;
        const char *name;
    } k[] = {
        {CL_DIR, fxl_shade_batch_dir, "dir"},
        {CL_DIR_SPEC, fxl_shade_batch_dir_spec, "dir_spec"},
        {CL_POINT, fxl_shade_batch_point, "point"},
        {CL_ATT_SPOT, fxl_shade_batch_att_spot, "att_spot"},
    };
    static fxl_state st;
    static fxl_program prog[4];
    static fxl_vec3 pos[NV], nrm[NV];
    static fxl_color f1[NV], b1[NV], f2[NV], b2[NV];
    unsigned i, j;
    (void)state;
    for (i = 0; i < 4; i++) {
        do {
            scene(&st, k[i].cl);
            assert_int_equal(fxl_compile(&st, &prog[i]), FXL_OK);
        } while (!(prog[i].flags & FXL_PG_SIMPLE));
        assert_string_equal(fxl_program_kernel_name(&prog[i]), k[i].name);
    }
    vertices(pos, nrm);
    for (i = 0; i < 4; i++) {
        assert_int_equal(fxl_shade_batch(&prog[i], NV, pos, nrm, NULL, f1, b1), FXL_OK);
        memset(f2, 0, sizeof f2);
        memset(b2, 0, sizeof b2);
        assert_int_equal(fxl_shade_batch_general(&prog[i], NV, pos, nrm, NULL, f2, b2), FXL_OK);
        assert_memory_equal(f1, f2, sizeof f1);
        assert_memory_equal(b1, b2, sizeof b1);
        for (j = 0; j < 4; j++) {
            memset(f2, 0x33, sizeof f2);
            if (i == j) {
                assert_int_equal(k[j].fn(&prog[i], NV, pos, nrm, NULL, f2, b2), FXL_OK);
                assert_memory_equal(f1, f2, sizeof f1);
                assert_memory_equal(b1, b2, sizeof b1);
            } else {
                assert_int_equal(k[j].fn(&prog[i], NV, pos, nrm, NULL, f2, b2), FXL_ERR_PROGRAM);
                assert_int_equal(f2[0].r, 0x33333333);
            }
        }
        /* the entries' argument checks are fxl_shade_batch's */
        assert_int_equal(k[i].fn(&prog[i], NV, pos, NULL, NULL, f2, b2), FXL_ERR_NULL);
        assert_int_equal(k[i].fn(NULL, NV, pos, nrm, NULL, f2, b2), FXL_ERR_NULL);
    }
    prog[0].magic ^= 1; /* named all the same; refused by every entry */
    assert_string_equal(fxl_program_kernel_name(&prog[0]), "dir");
    assert_int_equal(fxl_shade_batch_general(&prog[0], NV, pos, nrm, NULL, f2, b2), FXL_ERR_PROGRAM);
    assert_int_equal(fxl_shade_batch_dir(&prog[0], NV, pos, nrm, NULL, f2, b2), FXL_ERR_PROGRAM);
    prog[0].flags = (uint16_t)(prog[0].flags | FXL_PG_KERNEL_MASK); /* no such kernel */
    assert_null(fxl_program_kernel_name(&prog[0]));
    assert_null(fxl_program_kernel_name(NULL));
}

/* The kernels skip a specular term where n.h <= fxli_pow_zero_cut(s): the
 * power must be 0 there for every exponent (a dense sweep of s, and of x
 * up to the cut-off, in this build's arithmetic); and the cut-off is the
 * documented X0 = (2 si - 23) / (2 si + 23) of si = 8 floor(s / 8) (worked
 * out here, not read from the library), close to where x^s reaches 2^-31. */
static void test_pow_zero_cut(void **state)
{
    fxl_fixed s;
    unsigned checked = 0;
    (void)state;
    assert_int_equal(fxli_pow_zero_cut(0), INT32_MIN);
    assert_int_equal(fxli_pow_zero_cut(-FXL_ONE), INT32_MIN);
    for (s = 1; s <= FXL_INT(140); s += s < 64 ? 1 : 4093) {
        int32_t cut = fxli_pow_zero_cut(s), x;
        int32_t si = (s >> 16) < 128 ? ((s >> 16) & ~7) : 128;
        int32_t want = 2 * si - 23 <= 0
                           ? 0
                           : (int32_t)(((int64_t)(2 * si - 23) << 30) / (2 * si + 23));
        int i;
        assert_int_equal(cut, want);
        /* x from the cut-off down: densely near it, then spread to 0 */
        for (i = 0; i < 400; i++) {
            x = i < 200 ? cut - i : (int32_t)((int64_t)cut * (400 - i) / 200);
            if (fxli_pow_q30(x, s) != 0)
                fail_msg("x^s = %d for x = %d <= cut %d, s = %d", fxli_pow_q30(x, s), x,
                         cut, s);
            checked++;
        }
    }
    /* not far below the true bound: x^40 < 2^-31 for x < 0.584 */
    assert_true(fxli_pow_zero_cut(FXL_INT(40)) > (int32_t)(0.55 * 1073741824.0));
    printf("pow zero cut-off: %u powers checked\n", checked);
}

/* The per-batch constants fxl_compile folds into the program
 * (fold_batch_constants): pow_cut is fxli_pow_zero_cut(shininess[0]) (whose
 * formula test_pow_zero_cut checks), and base32 holds the ambient terms of
 * the lights whose att*spot is 1. The second is checked against the 64-bit
 * path, which starts from base and adds every light's ambient term itself:
 * the same program without FXL_PG_SIMPLE (shade_vertex for every vertex)
 * must give the kernels' colours within 2 Q16.16 steps (the two paths'
 * roundings differ), far below a missing or doubled ambient term. */
static void test_batch_constants(void **state)
{
    static fxl_state st;
    static fxl_program prog, wide;
    static fxl_vec3 pos[NV], nrm[NV];
    static fxl_color f1[NV], f2[NV];
    unsigned s, i, c, chosen = 0;
    int32_t worst = 0;
    (void)state;
    for (s = 0; s < SCENES; s++) {
        scene(&st, s % 2 ? CL_POINT : CL_DIR_SPEC);
        assert_int_equal(fxl_compile(&st, &prog), FXL_OK);
        assert_int_equal(prog.pow_cut, fxli_pow_zero_cut(prog.shininess[0]));
        if (!(prog.flags & FXL_PG_SIMPLE))
            continue;
        chosen++;
        wide = prog;
        wide.flags = (uint16_t)(wide.flags & ~(FXL_PG_SIMPLE | FXL_PG_KERNEL_MASK));
        vertices(pos, nrm);
        assert_int_equal(fxl_shade_batch(&prog, NV, pos, nrm, NULL, f1, NULL), FXL_OK);
        assert_int_equal(fxl_shade_batch(&wide, NV, pos, nrm, NULL, f2, NULL), FXL_OK);
        for (i = 0; i < NV; i++)
            for (c = 0; c < 3; c++) {
                int32_t d = (&f1[i].r)[c] - (&f2[i].r)[c];
                d = d < 0 ? -d : d;
                worst = d > worst ? d : worst;
                if (d > 2)
                    fail_msg("scene %u vertex %u channel %u: kernel %d, 64-bit path %d", s, i,
                             c, (&f1[i].r)[c], (&f2[i].r)[c]);
            }
    }
    assert_true(chosen > SCENES / 2);
    printf("batch constants: %u programs, largest difference %d / 65536\n", chosen, worst);
}

/* The att_spot kernel's attenuation (attenuation_unrolled: its fast path
 * for the usual light, k0, k1 and k2 all nonzero, and its general case)
 * against attenuation(), the general kernel's, compared as mantissa and
 * exponent, not through colours: a colour rounds att to 2^-16 or coarser,
 * so a term wrong by a few units of its 26 to 30 bits (2^-27 relative)
 * shows in one colour of thousands, if any. Compared so, a term off by 1
 * changes the sum whenever that term is the largest (unshifted), and the
 * sweep makes every term the largest: for each light (k each 0 now and
 * then, else log-uniform over 2^-16..2^10, or a power of two), every
 * distance exponent from -80 to 0, which walks each term's alignment
 * shift emax - e through 0..31 (kept), 32 and beyond (dropped, the
 * boundary of `d < 32`), at mantissas 2^30, 2^31 - 1 and random ones.
 * Also within 2^-21 of the exact 1 / (k0 + k1 d + k2 d^2) (the terms'
 * truncations and the reciprocal's error are far smaller) while the sum
 * has not lost a nonzero term entirely. */
static double k_value(void)
{
    switch (next() % 8) {
    case 0:
        return 0;
    case 1: /* a power of two, 2^-16..2^10 */
        return ldexp(1.0, (int)(next() % 27) - 16);
    default: /* log-uniform (quantised to Q16.16 by the caller) */
        return ldexp(1.0 + (double)next() / 16777216.0, (int)(next() % 26) - 16);
    }
}

static void test_attenuation(void **state)
{
#ifndef __OPTIMIZE_SIZE__
    static fxl_state st;
    static fxl_program prog;
    const fxl_fixed pos[4] = {FXL_ONE, 0, 0, FXL_ONE};
    unsigned s, i, fast = 0, checked = 0;
    double worst = 0;
    (void)state;
    for (s = 0; s < 3000; s++) {
        fxl_fixed k[3];
        const fxl_program_light *pl;
        int le;
        for (i = 0; i < 3; i++)
            k[i] = (fxl_fixed)(k_value() * 65536.0);
        if (k[1] == 0 && k[2] == 0)
            k[1 + next() % 2] = 1 + (fxl_fixed)(next() % 65536); /* FXL_PL_ATT */
        fxl_state_init(&st);
        fxl_lightv(&st, 0, FXL_POSITION, pos);
        fxl_light_attenuation(&st, 0, k[0], k[1], k[2]);
        fxl_light_enable(&st, 0, 1);
        assert_int_equal(fxl_compile(&st, &prog), FXL_OK);
        pl = &prog.light[0];
        assert_true(prog.nlights == 1 && (pl->flags & FXL_PL_ATT));
        for (le = -80; le <= 0; le++)
            for (i = 0; i < 4; i++) {
                fxl_ufloat len;
                uint32_t m1, m2;
                int e1, e2;
                len.m = i == 0 ? 1u << 30 : i == 1 ? 0x7fffffffu : (1u << 30) | (next() << 6);
                len.e = le;
                attenuation(pl, &len, &m1, &e1);
                attenuation_unrolled(pl, &len, &m2, &e2);
                if (m1 != m2 || e1 != e2)
                    fail_msg("k %d %d %d, d = %u 2^%d: kernel %u 2^%d, general %u 2^%d", k[0],
                             k[1], k[2], len.m, len.e, m2, e2, m1, e1);
                fast += k[0] && k[1] && k[2];
                if (e1 < 100) {
                    double d = ldexp((double)len.m, len.e), kk[3], sum = 0, t, err;
                    int lost = 0;
                    unsigned j;
                    for (j = 0; j < 3; j++)
                        kk[j] = k[j] / 65536.0 * (j == 0 ? 1 : j == 1 ? d : d * d);
                    for (j = 0; j < 3; j++)
                        sum += kk[j];
                    for (j = 0; j < 3; j++)
                        lost |= kk[j] != 0 && kk[j] < sum * ldexp(1.0, -28);
                    t = ldexp((double)m1, e1 - 30) * sum;
                    err = fabs(t - 1);
                    if (!lost) {
                        checked++;
                        worst = err > worst ? err : worst;
                        if (err > ldexp(1.0, -21))
                            fail_msg("k %d %d %d, d = %u 2^%d: att %u 2^%d, %g off", k[0], k[1],
                                     k[2], len.m, len.e, m1, e1, err);
                    }
                }
            }
    }
    assert_true(fast > 100000);
    printf("attenuation: %u fast-path cases, %u checked against the exact value (worst %.2g)\n",
           fast, checked, worst);
#else
    (void)state;
#endif
}

/* The one-sided kernels' final clamp (clamp_simple: one unsigned compare
 * for a value inside) against the plain one, at every shift, at and next
 * to both ends and at the extremes; and the random scenes (negative light
 * colours now and then) reach both ends. */
static void test_clamp(void **state)
{
    int sh, i;
    (void)state;
    for (sh = 0; sh <= 14; sh++) {
        const int32_t edge[] = {0, 1, -1, FXL_ONE, FXL_ONE - 1, FXL_ONE + 1, INT32_MAX >> 14,
                                -(INT32_MAX >> 14)};
        for (i = 0; i < (int)(sizeof edge / sizeof edge[0]) * 3 + 2; i++) {
            int32_t v = i == 0 ? INT32_MAX : i == 1 ? INT32_MIN
                                          : edge[(i - 2) / 3] * (1 << sh) + (i - 2) % 3 - 1;
            int32_t r = v >> sh, want = r < 0 ? 0 : r > FXL_ONE ? FXL_ONE : r;
            if (clamp_simple(v, sh) != want)
                fail_msg("clamp_simple(%d, %d) = %d, want %d", v, sh, clamp_simple(v, sh), want);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dir),
        cmocka_unit_test(test_dir_spec),
        cmocka_unit_test(test_point),
        cmocka_unit_test(test_att_spot),
        cmocka_unit_test(test_attenuation),
        cmocka_unit_test(test_clamp),
        cmocka_unit_test(test_entries),
        cmocka_unit_test(test_general_choice),
        cmocka_unit_test(test_pow_zero_cut),
        cmocka_unit_test(test_batch_constants),
    };
    printf("FXL_MUL64=%d\n", FXL_MUL64);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
