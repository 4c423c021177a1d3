/*
 * test_state.c - the GL-like state: defaults, validation (every error code,
 * and that a rejected call changes nothing), compile and shade argument
 * checks, and lit values at the documented corner cases.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "fixlight/fixlight.h"
#include "fixlight/fxl_params.h"
#include "fixlight/fxl_raster.h"
#include "light/fxl_program.h" /* FXL_PROGRAM_MAGIC (tests are built with -Isrc) */
#include "test_rng.h"

static fxl_state st, before;

static int setup(void **state)
{
    (void)state;
    fxl_state_init(&st);
    return 0;
}

/* a call that must fail with `code` and leave the state untouched */
#define REJECTS(call, code)                                                    \
    do {                                                                       \
        memcpy(&before, &st, sizeof st);                                       \
        assert_int_equal((call), (code));                                      \
        assert_memory_equal(&before, &st, sizeof st);                          \
    } while (0)

static void test_defaults(void **state)
{
    (void)state;
    assert_int_equal(st.model_ambient.r, FXL_C(0.2));
    assert_int_equal(st.material[0].diffuse.g, FXL_C(0.8));
    assert_int_equal(st.material[1].ambient.b, FXL_C(0.2));
    assert_int_equal(st.light[0].diffuse.r, FXL_ONE);
    /* the last slot (light 3 in the default build; any FXL_MAX_LIGHTS) */
#define LAST (FXL_MAX_LIGHTS > 3 ? 3 : FXL_MAX_LIGHTS - 1)
#if FXL_MAX_LIGHTS > 1
    assert_int_equal(st.light[1].diffuse.r, 0);
    assert_int_equal(st.light[1].diffuse.a, FXL_ONE);
#endif
    assert_int_equal(st.light[LAST].spot_cutoff, FXL_INT(180));
    assert_int_equal(st.light[LAST].spot_direction.z, -FXL_ONE);
    assert_int_equal(st.light[LAST].position.z, FXL_ONE);
    assert_int_equal(st.light[LAST].attenuation[0], FXL_ONE);
    assert_int_equal(st.light[0].enabled, 0);
    assert_int_equal(fxl_state_init(NULL), FXL_ERR_NULL);
}

/* ---- every default against the table, and the table against GL ---------
 * fxl_state_init takes the light and material defaults from
 * fixlight/fxl_params.h: after it, every field the table names holds the
 * table's default (light 0 its DEFAULT0) in every light slot and both
 * faces. The fields are compared as the arrays of fxl_fixed they are. */
typedef struct {
    const char *word;
    size_t off;
    int count;     /* N * NAMES values */
    double d[4];   /* the table's default */
    double d0[4];  /* light 0's (lights only) */
} default_row;
#define D4(a, b, c, e) {a, b, c, e}
#define LIGHT_DEF(P, GL, W, F, N, K, R, LIM, D, D0) {W, offsetof(fxl_light, F), (N) * (K), D4 D, D4 D0},
#define MATERIAL_DEF(P, GL, W, F, N, K, R, LIM, D) {W, offsetof(fxl_material, F), (N) * (K), D4 D, D4 D},
static const default_row light_defs[] = {FXL_LIGHT_PARAMS(LIGHT_DEF)};
static const default_row material_defs[] = {FXL_MATERIAL_PARAMS(MATERIAL_DEF)};
#define NROWS(t) (sizeof(t) / sizeof((t)[0]))

static fxl_fixed q16(double x) /* FXL_C's rounding, at run time */
{
    return (fxl_fixed)(x >= 0 ? x * 65536.0 + 0.5 : x * 65536.0 - 0.5);
}

static void check_fields(const void *base, const default_row *t, size_t nt, int use_d0,
                         const char *what, unsigned index)
{
    size_t i;
    int k;
    for (i = 0; i < nt; i++) {
        const fxl_fixed *f = (const fxl_fixed *)(const void *)((const unsigned char *)base + t[i].off);
        for (k = 0; k < t[i].count; k++) {
            fxl_fixed want = q16(use_d0 ? t[i].d0[k] : t[i].d[k]);
            if (f[k] != want)
                fail_msg("%s %u %s[%d] = %ld after fxl_state_init, the table says %ld", what,
                         index, t[i].word, k, (long)f[k], (long)want);
        }
    }
}

static void test_defaults_table(void **state)
{
    unsigned i;
    (void)state;
    memset(&st, 0x5a, sizeof st); /* no field may keep what was there */
    assert_int_equal(fxl_state_init(&st), FXL_OK);
    for (i = 0; i < FXL_MAX_LIGHTS; i++) {
        check_fields(&st.light[i], light_defs, NROWS(light_defs), i == 0, "light", i);
        assert_int_equal(st.light[i].enabled, 0);
    }
    for (i = 0; i < 2; i++)
        check_fields(&st.material[i], material_defs, NROWS(material_defs), 0, "material", i);
}

/* The defaults GL documents (OpenGL 2.1 tables 6.9-6.11; the defaults
 * column of docs/scene-format.md), written out here by hand, not taken from
 * the table: the model's defaults in the state, and the table's light and
 * material defaults themselves. */
static void test_defaults_gl(void **state)
{
    static const struct {
        const char *word;
        double d[4], d0[4];
    } gl_light[] = {
        {"ambient", {0, 0, 0, 1}, {0, 0, 0, 1}},
        {"diffuse", {0, 0, 0, 1}, {1, 1, 1, 1}},
        {"specular", {0, 0, 0, 1}, {1, 1, 1, 1}},
        {"position", {0, 0, 1, 0}, {0, 0, 1, 0}},
        {"spot_direction", {0, 0, -1}, {0, 0, -1}},
        {"spot_exponent", {0}, {0}},
        {"spot_cutoff", {180}, {180}},
        {"attenuation", {1, 0, 0}, {1, 0, 0}},
    };
    static const struct {
        const char *word;
        double d[4];
    } gl_material[] = {
        {"ambient", {0.2, 0.2, 0.2, 1}}, {"diffuse", {0.8, 0.8, 0.8, 1}},
        {"specular", {0, 0, 0, 1}},      {"emission", {0, 0, 0, 1}},
        {"shininess", {0}},
    };
    size_t i;
    int k;
    (void)state;
    assert_int_equal(NROWS(light_defs), NROWS(gl_light));
    for (i = 0; i < NROWS(gl_light); i++) {
        assert_string_equal(light_defs[i].word, gl_light[i].word);
        for (k = 0; k < light_defs[i].count; k++) {
            assert_true(light_defs[i].d[k] == gl_light[i].d[k]);
            assert_true(light_defs[i].d0[k] == gl_light[i].d0[k]);
        }
    }
    assert_int_equal(NROWS(material_defs), NROWS(gl_material));
    for (i = 0; i < NROWS(gl_material); i++) {
        assert_string_equal(material_defs[i].word, gl_material[i].word);
        for (k = 0; k < material_defs[i].count; k++)
            assert_true(material_defs[i].d[k] == gl_material[i].d[k]);
    }
    /* the model: a_cs 0.2 0.2 0.2 1, infinite viewer, one-sided, single
     * colour; no colour material (GL's glColorMaterial defaults, front and
     * back, ambient and diffuse, apply once it is enabled); normalisation
     * on (fixlight's choice, unlike GL's default: fxl_light.h) */
    memset(&st, 0x5a, sizeof st);
    assert_int_equal(fxl_state_init(&st), FXL_OK);
    assert_int_equal(st.model_ambient.r, q16(0.2));
    assert_int_equal(st.model_ambient.g, q16(0.2));
    assert_int_equal(st.model_ambient.b, q16(0.2));
    assert_int_equal(st.model_ambient.a, FXL_ONE);
    assert_int_equal(st.local_viewer, 0);
    assert_int_equal(st.two_side, 0);
    assert_int_equal(st.separate_specular, FXL_SINGLE_COLOR);
    assert_int_equal(st.color_material, FXL_NONE);
    assert_int_equal(st.color_material_face, FXL_FRONT_AND_BACK);
    assert_int_equal(st.normalize, 1);
}

static void test_validation(void **state)
{
    fxl_fixed v4[4] = {FXL_ONE, 0, 0, FXL_ONE};
    (void)state;
    REJECTS(fxl_light_enable(&st, FXL_MAX_LIGHTS, 1), FXL_ERR_INDEX);
    REJECTS(fxl_lightv(&st, 8, FXL_DIFFUSE, v4), FXL_ERR_INDEX);
    REJECTS(fxl_lightv(&st, 0, FXL_SHININESS, v4), FXL_ERR_ENUM);
    REJECTS(fxl_lightv(NULL, 0, FXL_DIFFUSE, v4), FXL_ERR_NULL);
    REJECTS(fxl_lightv(&st, 0, FXL_DIFFUSE, NULL), FXL_ERR_NULL);
    REJECTS(fxl_lightf(&st, 0, FXL_SPOT_EXPONENT, FXL_INT(128) + 1), FXL_ERR_RANGE);
    REJECTS(fxl_lightf(&st, 0, FXL_SPOT_EXPONENT, -1), FXL_ERR_RANGE);
    REJECTS(fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, FXL_INT(90) + 1), FXL_ERR_RANGE);
    REJECTS(fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, FXL_INT(179)), FXL_ERR_RANGE);
    REJECTS(fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, -FXL_ONE), FXL_ERR_RANGE);
    REJECTS(fxl_lightf(&st, 0, FXL_DIFFUSE, 0), FXL_ERR_ENUM);
    REJECTS(fxl_lightf(&st, 0, FXL_LINEAR_ATTENUATION, -1), FXL_ERR_RANGE);
    /* (1,0,0) -> (0,0,0) would leave all factors zero */
    REJECTS(fxl_lightf(&st, 0, FXL_CONSTANT_ATTENUATION, 0), FXL_ERR_RANGE);
    REJECTS(fxl_light_attenuation(&st, 0, 0, 0, 0), FXL_ERR_RANGE);
    REJECTS(fxl_light_attenuation(&st, 0, FXL_ONE, -1, 0), FXL_ERR_RANGE);
    REJECTS(fxl_materialf(&st, FXL_FRONT, FXL_SHININESS, FXL_INT(129)), FXL_ERR_RANGE);
    REJECTS(fxl_materialf(&st, FXL_FRONT, FXL_SHININESS, -1), FXL_ERR_RANGE);
    REJECTS(fxl_materialf(&st, (fxl_face)7, FXL_SHININESS, 0), FXL_ERR_ENUM);
    REJECTS(fxl_materialv(&st, FXL_FRONT, FXL_POSITION, v4), FXL_ERR_ENUM);
    REJECTS(fxl_light_modelv(&st, FXL_LIGHT_MODEL_TWO_SIDE, v4), FXL_ERR_ENUM);
    REJECTS(fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, 2), FXL_ERR_RANGE);
    /* every boolean setter: exactly 0 or 1, the same contract (a mask or
     * -1 is refused, not taken as "on") */
    REJECTS(fxl_light_enable(&st, 0, 2), FXL_ERR_RANGE);
    REJECTS(fxl_light_enable(&st, 0, -1), FXL_ERR_RANGE);
    REJECTS(fxl_light_enable(&st, 0, 0x100), FXL_ERR_RANGE);
    REJECTS(fxl_light_enable(NULL, 0, 2), FXL_ERR_NULL);
    REJECTS(fxl_light_enable(&st, FXL_MAX_LIGHTS, 2), FXL_ERR_INDEX);
    REJECTS(fxl_normalize_enable(&st, 2), FXL_ERR_RANGE);
    REJECTS(fxl_normalize_enable(&st, -1), FXL_ERR_RANGE);
    REJECTS(fxl_light_modeli(&st, FXL_LIGHT_MODEL_LOCAL_VIEWER, -1), FXL_ERR_RANGE);
    REJECTS(fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, 0x10001), FXL_ERR_RANGE);
    REJECTS(fxl_light_modeli(&st, FXL_LIGHT_MODEL_COLOR_CONTROL, 5), FXL_ERR_RANGE);
    REJECTS(fxl_light_modeli(&st, FXL_LIGHT_MODEL_AMBIENT, 0), FXL_ERR_ENUM);
    REJECTS(fxl_color_material(&st, FXL_FRONT, FXL_SHININESS), FXL_ERR_ENUM);
    REJECTS(fxl_color_material(&st, (fxl_face)0, FXL_DIFFUSE), FXL_ERR_ENUM);

    /* accepted edge values */
    assert_int_equal(fxl_light_enable(&st, 0, 1), FXL_OK);
    assert_int_equal(st.light[0].enabled, 1);
    assert_int_equal(fxl_light_enable(&st, 0, 0), FXL_OK);
    assert_int_equal(st.light[0].enabled, 0);
    assert_int_equal(fxl_normalize_enable(&st, 0), FXL_OK);
    assert_int_equal(st.normalize, 0);
    assert_int_equal(fxl_normalize_enable(&st, 1), FXL_OK);
    assert_int_equal(st.normalize, 1);
    assert_int_equal(fxl_light_modeli(&st, FXL_LIGHT_MODEL_LOCAL_VIEWER, 1), FXL_OK);
    assert_int_equal(st.local_viewer, 1);
    assert_int_equal(fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, FXL_INT(90)), FXL_OK);
    assert_int_equal(fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, 0), FXL_OK);
    assert_int_equal(fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, FXL_INT(180)), FXL_OK);
    assert_int_equal(fxl_lightf(&st, 0, FXL_SPOT_EXPONENT, FXL_INT(128)), FXL_OK);
    assert_int_equal(fxl_materialf(&st, FXL_BACK, FXL_SHININESS, FXL_INT(128)), FXL_OK);
    assert_int_equal(st.material[1].shininess, FXL_INT(128));
    assert_int_equal(st.material[0].shininess, 0);
    assert_int_equal(fxl_light_attenuation(&st, 0, 0, 0, FXL_ONE), FXL_OK);
    assert_int_equal(fxl_materialv(&st, FXL_FRONT_AND_BACK, FXL_AMBIENT_AND_DIFFUSE, v4), FXL_OK);
    assert_int_equal(st.material[1].ambient.r, FXL_ONE);
    assert_int_equal(st.material[0].diffuse.g, 0);
}

static void test_shade_args(void **state)
{
    fxl_program p;
    fxl_vec3 n = {0, 0, FXL_ONE}, v = {0, 0, 0};
    fxl_color c;
    (void)state;
    assert_int_equal(fxl_compile(NULL, &p), FXL_ERR_NULL);
    assert_int_equal(fxl_compile(&st, NULL), FXL_ERR_NULL);
    assert_int_equal(fxl_compile(&st, &p), FXL_OK);
    assert_int_equal(fxl_shade(NULL, &v, &n, NULL, &c, NULL), FXL_ERR_NULL);
    assert_int_equal(fxl_shade(&p, &v, NULL, NULL, &c, NULL), FXL_ERR_NULL);
    assert_int_equal(fxl_shade(&p, &v, &n, NULL, NULL, NULL), FXL_ERR_NULL);
    /* no positional light, no local viewer: the position is not needed */
    assert_int_equal(fxl_program_needs_position(&p), 0);
    assert_int_equal(fxl_shade(&p, NULL, &n, NULL, &c, NULL), FXL_OK);
    fxl_light_modeli(&st, FXL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    fxl_compile(&st, &p);
    assert_int_equal(fxl_program_needs_position(&p), 1);
    assert_int_equal(fxl_shade(&p, NULL, &n, NULL, &c, NULL), FXL_ERR_NULL);
    assert_int_equal(fxl_shade_batch(&p, 1, NULL, &n, NULL, &c, NULL), FXL_ERR_NULL);
}

/* |got - want| in Q16.16 steps */
#define NEAR(got, want, tol) assert_true(((got) > (want) ? (got) - (want) : (want) - (got)) <= (tol))

/* Programs not made by fxl_compile (a program in flash may be any bytes):
 * zeroed, erased-flash 0xff,
 * random garbage, and a compiled one whose counts were changed, are all
 * refused with FXL_ERR_PROGRAM by fxl_shade, fxl_shade_batch (once per
 * call: count 0 too) and fxl_raster_draw, with nothing written; a compiled
 * program still lights. Before the mark a zeroed program gave FXL_OK and
 * black, and garbage read past light[]. */
static int flush_count;
static int count_flush(void *user, int x0, int y0, int x1, int y1, const void *px)
{
    (void)user; (void)x0; (void)y0; (void)x1; (void)y1; (void)px;
    flush_count++;
    return 0;
}

/* every entry point refuses p and writes nothing */
static void refused(const fxl_program *p)
{
    fxl_vec3 n[3] = {{0, 0, FXL_ONE}, {FXL_ONE, 0, 0}, {0, FXL_ONE, 0}};
    fxl_vec3 v[3] = {{0, 0, FXL_INT(-2)}, {FXL_ONE, 0, FXL_INT(-2)}, {0, FXL_ONE, FXL_INT(-2)}};
    fxl_color f[3], b[3], f0[3], b0[3];
    memset(f, 0x5a, sizeof f);
    memset(b, 0xa5, sizeof b);
    memcpy(f0, f, sizeof f);
    memcpy(b0, b, sizeof b);
    assert_int_equal(fxl_shade(p, &v[0], &n[0], NULL, &f[0], &b[0]), FXL_ERR_PROGRAM);
    assert_int_equal(fxl_shade(p, NULL, &n[0], NULL, &f[0], NULL), FXL_ERR_PROGRAM);
    assert_int_equal(fxl_shade_batch(p, 3, v, n, NULL, f, b), FXL_ERR_PROGRAM);
    assert_int_equal(fxl_shade_batch(p, 0, v, n, NULL, f, b), FXL_ERR_PROGRAM);
    assert_memory_equal(f, f0, sizeof f);
    assert_memory_equal(b, b0, sizeof b);
    /* a NULL pointer is still FXL_ERR_NULL first */
    assert_int_equal(fxl_shade(p, &v[0], NULL, NULL, &f[0], NULL), FXL_ERR_NULL);
    assert_int_equal(fxl_program_needs_position(p), 0);
    {
        static const uint16_t idx[3] = {0, 1, 2};
        static uint8_t pixels[8 * 8 * 3];
        static uint16_t depth[8 * 8];
        fxl_raster_config cfg;
        fxl_raster r;
        fxl_mesh m;
        fxl_raster_object o = {0};
        fxl_raster_vertex work[3];
        unsigned shading;
        memset(&cfg, 0, sizeof cfg);
        cfg.width = cfg.height = cfg.band_height = 8;
        cfg.format = FXL_PIXEL_RGB888;
        fxl_mat4_identity(&cfg.projection);
        memset(&m, 0, sizeof m);
        m.positions = v;
        m.normals = n;
        m.indices = idx;
        m.vertex_count = 3;
        m.triangle_count = 1;
        o.mesh = &m;
        fxl_mat4_identity(&o.modelview);
        o.work = work;
        for (shading = 0; shading < 3; shading++) {
            cfg.shading = (fxl_shading)shading;
            assert_int_equal(fxl_raster_init(&r, &cfg, pixels, depth), FXL_OK);
            flush_count = 0;
            assert_int_equal(fxl_raster_draw(&r, p, &o, 1, count_flush, NULL), FXL_ERR_PROGRAM);
            assert_int_equal(flush_count, 0);
        }
    }
}

static void test_program_mark(void **state)
{
    static fxl_program p, good;
    fxl_vec3 n = {0, 0, FXL_ONE}, v = {0, 0, 0};
    fxl_color c;
    uint32_t seed = 0x2545f491u;
    unsigned i, j;
    (void)state;

    /* zeroed or erased memory is never marked */
    assert_true(FXL_PROGRAM_MAGIC != 0 && FXL_PROGRAM_MAGIC != 0xffffffffu);
    memset(&p, 0, sizeof p);
    refused(&p);
    memset(&p, 0xff, sizeof p);
    refused(&p);
    for (i = 0; i < 200; i++) {
        unsigned char *b = (unsigned char *)&p;
        for (j = 0; j < sizeof p; j++)
            b[j] = (unsigned char)rng_xs32(&seed);
        refused(&p);
    }

    /* a compiled program lights: 0.04 + 0.8 */
    fxl_light_enable(&st, 0, 1);
    assert_int_equal(fxl_compile(&st, &good), FXL_OK);
    assert_int_equal(good.magic, FXL_PROGRAM_MAGIC);
    assert_int_equal(fxl_shade(&good, &v, &n, NULL, &c, NULL), FXL_OK);
    NEAR(c.r, FXL_C(0.84), 2);
    assert_int_equal(fxl_shade_batch(&good, 1, &v, &n, NULL, &c, NULL), FXL_OK);
    NEAR(c.r, FXL_C(0.84), 2);
    /* a copy is as good as the original (programs may be memcpy'd or
     * emitted as const data) */
    memcpy(&p, &good, sizeof p);
    assert_int_equal(fxl_shade(&p, &v, &n, NULL, &c, NULL), FXL_OK);

    /* the mark of another build (any other word: a library built with
     * other options writes another one), one bit off */
    p.magic ^= 1u << 17;
    refused(&p);
    /* marked, but counts that would index past the arrays */
    for (i = FXL_MAX_LIGHTS + 1; i < 256; i += 50) {
        memcpy(&p, &good, sizeof p);
        p.nlights = (uint8_t)i;
        refused(&p);
    }
    memcpy(&p, &good, sizeof p);
    p.nlights = FXL_MAX_LIGHTS; /* in range: accepted (the slots are zeroed) */
    for (j = 0; j < FXL_MAX_LIGHTS; j++)
        memset(&p.light[j], 0, sizeof p.light[j]);
    assert_int_equal(fxl_shade(&p, &v, &n, NULL, &c, NULL), FXL_OK);
    memcpy(&p, &good, sizeof p);
    p.ngroups = 0;
    refused(&p);
    p.ngroups = 5;
    refused(&p);
}


static void light0_at(fxl_fixed x, fxl_fixed y, fxl_fixed z, fxl_fixed w)
{
    fxl_fixed p[4];
    p[0] = x; p[1] = y; p[2] = z; p[3] = w;
    fxl_light_enable(&st, 0, 1);
    fxl_lightv(&st, 0, FXL_POSITION, p);
}

static fxl_color shade(const fxl_vec3 *v, const fxl_vec3 *n)
{
    fxl_program p;
    fxl_color c;
    assert_int_equal(fxl_compile(&st, &p), FXL_OK);
    assert_int_equal(fxl_shade(&p, v, n, NULL, &c, NULL), FXL_OK);
    return c;
}

/* Corner cases with exact expected values from the equation. */
static void test_corners(void **state)
{
    fxl_vec3 v0 = {0, 0, 0}, up = {0, 0, FXL_ONE}, zero = {0, 0, 0};
    fxl_vec3 far = {FXL_INT(-30000), FXL_INT(30000), FXL_INT(-32767)};
    fxl_fixed white[4] = {FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE};
    fxl_color c;
    (void)state;

    /* no light: e + a_cm a_cs = 0.04, alpha 0.8 */
    c = shade(&v0, &up);
    NEAR(c.r, FXL_C(0.04), 1);
    assert_int_equal(c.a, FXL_ONE); /* d_cm alpha */

    /* zero normal: no diffuse, no specular, even with shininess 0 */
    light0_at(0, 0, FXL_ONE, 0);
    fxl_materialv(&st, FXL_FRONT, FXL_SPECULAR, white);
    c = shade(&v0, &zero);
    NEAR(c.r, FXL_C(0.04), 1);

    /* directional light along n: 0.04 + 0.8 + 1 * 1^0 = clamps to 1 */
    c = shade(&v0, &up);
    assert_int_equal(c.r, FXL_ONE);

    /* vertex on top of a positional light with attenuation (0,0,1): the
     * direction is zero (no diffuse, no specular), att is infinite: the
     * light's ambient (0 by default) times infinity stays 0 */
    {
        fxl_fixed amb[4] = {FXL_C(0.1), 0, FXL_C(-0.1), FXL_ONE};
        fxl_vec3 at = {FXL_INT(3), FXL_INT(4), FXL_INT(5)};
        light0_at(FXL_INT(3), FXL_INT(4), FXL_INT(5), FXL_ONE);
        fxl_light_attenuation(&st, 0, 0, 0, FXL_ONE);
        c = shade(&at, &up);
        NEAR(c.g, FXL_C(0.04), 1);
        fxl_lightv(&st, 0, FXL_AMBIENT, amb);
        c = shade(&at, &up);
        assert_int_equal(c.r, FXL_ONE); /* +0.02 * inf */
        NEAR(c.g, FXL_C(0.04), 1);      /* 0 * inf = 0 */
        assert_int_equal(c.b, 0);       /* -0.02 * inf */
    }

    /* bright far light: colour 1000, quadratic attenuation, distance 30:
     * diffuse 0.8 * 1000 / 900 = 0.8889 plus 0.04 */
    {
        fxl_fixed bright[4] = {FXL_INT(1000), FXL_INT(1000), FXL_INT(1000), FXL_ONE};
        fxl_fixed none[4] = {0, 0, 0, FXL_ONE};
        fxl_state_init(&st);
        light0_at(0, 0, FXL_INT(30), FXL_ONE);
        fxl_lightv(&st, 0, FXL_DIFFUSE, bright);
        fxl_lightv(&st, 0, FXL_SPECULAR, none);
        fxl_light_attenuation(&st, 0, 0, 0, FXL_ONE);
        c = shade(&v0, &up);
        NEAR(c.r, FXL_C(0.04 + 800.0 / 900.0), 2);
        /* huge coordinates: light at (-30000, 30000, -32737), vertex at
         * `far`, distance 30 along +z */
        light0_at(FXL_INT(-30000), FXL_INT(30000), FXL_INT(-32737), FXL_ONE);
        c = shade(&far, &up);
        NEAR(c.r, FXL_C(0.04 + 800.0 / 900.0), 2);
        /* vertex and light at opposite corners: distance ~110,000, beyond
         * what Q16.16 holds; k1 = 0.001 rounds to 66/65536; colour 100 */
        {
            fxl_fixed c100[4] = {FXL_INT(100), FXL_INT(100), FXL_INT(100), FXL_ONE};
            double dx = 62767, dy = 62767, dz = 65534;
            double d = __builtin_sqrt(dx * dx + dy * dy + dz * dz);
            double want = 0.04 + 0.8 * 100 / (66.0 / 65536 * d) * (dz / d);
            light0_at(FXL_INT(32767), FXL_INT(-32767), FXL_INT(32767), FXL_ONE);
            fxl_lightv(&st, 0, FXL_DIFFUSE, c100);
            fxl_light_attenuation(&st, 0, 0, FXL_C(0.001), 0);
            c = shade(&far, &up);
            assert_true(want > 0.3 && want < 0.9);
            NEAR(c.r, (fxl_fixed)(want * 65536 + 0.5), 2);
        }
    }

    /* zero-length half vector: a directional light along -z with the
     * infinite viewer (+z) gives h = L + (0,0,1) = 0. A normal along -z
     * faces the light (n.L = 1: diffuse 0.8); the documented convention is
     * that h stays the zero vector, so (n.h)^s = 0^s: no highlight for
     * s > 0, the full specular product for s = 0 (0^0 = 1). */
    {
        fxl_fixed white4[4] = {FXL_ONE, FXL_ONE, FXL_ONE, FXL_ONE};
        fxl_vec3 down = {0, 0, -FXL_ONE};
        fxl_state_init(&st);
        light0_at(0, 0, -FXL_ONE, 0);
        fxl_materialv(&st, FXL_FRONT, FXL_SPECULAR, white4);
        fxl_materialf(&st, FXL_FRONT, FXL_SHININESS, FXL_INT(10));
        c = shade(&v0, &down);
        NEAR(c.r, FXL_C(0.84), 2);
        fxl_materialf(&st, FXL_FRONT, FXL_SHININESS, 0);
        c = shade(&v0, &down);
        assert_int_equal(c.r, FXL_ONE); /* 0.84 + 1 * 0^0, clamped */
        /* the same through the general path (two-sided, back colour) */
        fxl_light_modeli(&st, FXL_LIGHT_MODEL_TWO_SIDE, 1);
        fxl_materialf(&st, FXL_FRONT, FXL_SHININESS, FXL_INT(10));
        c = shade(&v0, &down);
        NEAR(c.r, FXL_C(0.84), 2);
    }

    /* spot cone edge at 90 degrees: a vertex in the spot's plane has
     * cos = 0 >= cos(90) = 0: lit with 0^0 = 1 for exponent 0 */
    {
        fxl_fixed dir[3] = {0, 0, -FXL_ONE};
        fxl_vec3 side = {FXL_INT(5), 0, 0};
        fxl_vec3 toward = {-FXL_ONE, 0, 0};
        fxl_state_init(&st);
        light0_at(0, 0, 0, FXL_ONE);
        fxl_lightv(&st, 0, FXL_SPOT_DIRECTION, dir);
        fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, FXL_INT(90));
        c = shade(&side, &toward);
        NEAR(c.r, FXL_C(0.84), 2);
        fxl_lightf(&st, 0, FXL_SPOT_EXPONENT, FXL_INT(2));
        c = shade(&side, &toward);
        NEAR(c.r, FXL_C(0.04), 1);
    }
    /* ... but the half-space behind the plane stays dark (the cone test on
     * the plain dot product, docs/lighting.md section 5; GL's clamped one
     * gave 0.84 at cutoff 90). The case: light (10, 0, -5), spot
     * +x, exponent 0, the vertex (0, 0, -5) 10 behind, facing the light;
     * cutoff 90 and 89.99 alike. A directional spot is the same test, at
     * compile time: light from +x (travelling -x), spot +x. */
    {
        static const fxl_fixed cutoffs[2] = {FXL_INT(90), FXL_C(89.99)};
        fxl_fixed dir[3] = {FXL_ONE, 0, 0};
        fxl_vec3 behind = {0, 0, FXL_INT(-5)}, ahead = {FXL_INT(20), 0, FXL_INT(-5)};
        fxl_vec3 px = {FXL_ONE, 0, 0}, nx = {-FXL_ONE, 0, 0};
        unsigned i;
        for (i = 0; i < 2; i++) {
            fxl_state_init(&st);
            light0_at(FXL_INT(10), 0, FXL_INT(-5), FXL_ONE);
            fxl_lightv(&st, 0, FXL_SPOT_DIRECTION, dir);
            fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, cutoffs[i]);
            c = shade(&behind, &px);
            NEAR(c.r, FXL_C(0.04), 1);
            c = shade(&ahead, &nx);
            NEAR(c.r, FXL_C(0.84), 2);
            light0_at(FXL_ONE, 0, 0, 0);
            c = shade(&v0, &px);
            NEAR(c.r, FXL_C(0.04), 1);
        }
    }
    {
        fxl_fixed dir[3] = {0, 0, -FXL_ONE};
        fxl_state_init(&st);
        light0_at(0, 0, 0, FXL_ONE);
        fxl_lightv(&st, 0, FXL_SPOT_DIRECTION, dir);
        fxl_lightf(&st, 0, FXL_SPOT_EXPONENT, FXL_INT(2));
        /* exactly on a 60-degree cone (cos = 0.5) with exponent 2: inside,
         * spot = 0.25; the vertex at (sqrt(3), 0, -1)... use 30/60/90 with
         * integer sides: direction (-1,0,-1)/sqrt2 at 45 degrees */
        fxl_lightf(&st, 0, FXL_SPOT_CUTOFF, FXL_INT(45));
        {
            fxl_vec3 edge = {FXL_INT(4), 0, FXL_INT(-4)};
            fxl_vec3 back_to_light = {-FXL_ONE, 0, FXL_ONE};
            /* n.L = 1, spot = cos(45)^2 = 0.5: 0.04 + 0.5 * 0.8 */
            c = shade(&edge, &back_to_light);
            NEAR(c.r, FXL_C(0.44), 2);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_defaults, setup),
        cmocka_unit_test_setup(test_defaults_table, setup),
        cmocka_unit_test_setup(test_defaults_gl, setup),
        cmocka_unit_test_setup(test_validation, setup),
        cmocka_unit_test_setup(test_shade_args, setup),
        cmocka_unit_test_setup(test_corners, setup),
        cmocka_unit_test_setup(test_program_mark, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
