/*
 * fxl_state.c - the GL-like lighting state: defaults and validated setters.
 * Every setter checks all its arguments before writing anything, so an
 * error leaves the state exactly as it was.
 *
 * The facts of each parameter (which name sets which field, how many
 * values, their range, GL's default) come from the table in
 * fixlight/fxl_params.h; this file only walks it.
 */
#include <stddef.h>

#include "../common/fxl_internal.h"
#include "fixlight/fxl_params.h"

/* A row of fxl_params.h as the setters need it: 8 bytes, all uint8_t
 * (const data in flash, one per row, walked by the one routine set_param
 * below; the setters themselves are thin). `off` is the field's offset in
 * its struct; every field the table names in fxl_light and fxl_material,
 * and model_ambient, is made of fxl_fixed only (a colour, a vector, an
 * array or a scalar), so it is read as an array of them. The limits are
 * whole numbers 0..255 in the value's unit (FXL_INT(lo) is exact); the
 * BOOL and CHOICE rows' limits are their ints' range (0..1). A row that
 * does not fit stops the build (fits_u8 below). */
typedef struct {
    uint8_t pname, n, names, range, off, lo, hi, also;
} param;

/* A SPAN row's `also` is made its `lo`, so that set_param checks SPAN and
 * SPAN_OR alike (in lo..hi, or equal to also). */
#define LO(lo, hi, also) lo
#define HI(lo, hi, also) hi
#define ALSO(lo, hi, also) also
#define LIMITS(R, LIM) LO LIM, HI LIM, (R) == FXL_PR_SPAN ? LO LIM : ALSO LIM
#define LIGHT_ROW(P, GL, W, F, N, K, R, LIM, D, D0) {P, N, K, R, offsetof(fxl_light, F), LIMITS(R, LIM)},
#define MATERIAL_ROW(P, GL, W, F, N, K, R, LIM, D) {P, N, K, R, offsetof(fxl_material, F), LIMITS(R, LIM)},
#define MODEL_ROW(P, GL, W, F, N, K, R, LIM, D) {P, N, K, R, offsetof(fxl_state, F), LIMITS(R, LIM)},

/* each table ends with a row of NAMES 0 (matches no name) */
static const param light_params[] = {FXL_LIGHT_PARAMS(LIGHT_ROW){0}};
static const param material_params[] = {FXL_MATERIAL_PARAMS(MATERIAL_ROW){0}};
static const param model_params[] = {FXL_MODEL_PARAMS(MODEL_ROW){0}};

/* Build-time checks of every row: its offset and limits fit a uint8_t,
 * its field holds at most 4 values (set_param's scratch copy). */
#define FITS_U8(x) ((x) >= 0 && (x) <= 255)
#define LIMITS_FIT(lo, hi, also) FITS_U8(lo) && FITS_U8(hi) && FITS_U8(also)
#define ROW_FITS(T, F, N, K, LIM) && FITS_U8(offsetof(T, F)) && (N) * (K) <= 4 && LIMITS_FIT LIM
#define LIGHT_FITS(P, GL, W, F, N, K, R, LIM, D, D0) ROW_FITS(fxl_light, F, N, K, LIM)
#define MATERIAL_FITS(P, GL, W, F, N, K, R, LIM, D) ROW_FITS(fxl_material, F, N, K, LIM)
#define MODEL_FITS(P, GL, W, F, N, K, R, LIM, D) ROW_FITS(fxl_state, F, N, K, LIM)
typedef char fxl_assert_params_fit_u8[1 FXL_LIGHT_PARAMS(LIGHT_FITS) FXL_MATERIAL_PARAMS(MATERIAL_FITS)
                                          FXL_MODEL_PARAMS(MODEL_FITS) ? 1 : -1];

/* The defaults as whole structs (fxl_state_init copies them): a field's
 * initialiser by its shape, N values per name x NAMES names. A new shape
 * stops the build here. Decimal defaults, rounded by FXL_C at compile
 * time. */
#define INIT_4_1(a, b, c, d) {FXL_C(a), FXL_C(b), FXL_C(c), FXL_C(d)}
#define INIT_3_1(a, b, c, d) {FXL_C(a), FXL_C(b), FXL_C(c)}
#define INIT_1_3(a, b, c, d) {FXL_C(a), FXL_C(b), FXL_C(c)}
#define INIT_1_1(a, b, c, d) FXL_C(a)
#define LIGHT_DEFAULT(P, GL, W, F, N, K, R, LIM, D, D0) .F = INIT_##N##_##K D,
#define LIGHT0_DEFAULT(P, GL, W, F, N, K, R, LIM, D, D0) .F = INIT_##N##_##K D0,
#define MATERIAL_DEFAULT(P, GL, W, F, N, K, R, LIM, D) .F = INIT_##N##_##K D,
static const fxl_light light_default = {FXL_LIGHT_PARAMS(LIGHT_DEFAULT)}; /* disabled */
static const fxl_light light0_default = {FXL_LIGHT_PARAMS(LIGHT0_DEFAULT)};
static const fxl_material material_default = {FXL_MATERIAL_PARAMS(MATERIAL_DEFAULT)};

#define NPARAMS(t) (sizeof(t) / sizeof((t)[0]))

/* Rows with NAMES > 1 are set by consecutive names (fxl_params.h). */
typedef char fxl_assert_attenuation_names[FXL_LINEAR_ATTENUATION == FXL_CONSTANT_ATTENUATION + 1 &&
                                                  FXL_QUADRATIC_ATTENUATION == FXL_CONSTANT_ATTENUATION + 2
                                              ? 1 : -1];

/* The row of table t that pname sets, and in *elem which of the field's
 * values its first one goes to; NULL for a name the table lacks. */
static const param *find(const param *t, unsigned pname, unsigned *elem)
{
    for (; t->names; t++)
        if (pname - t->pname < t->names) { /* unsigned: pname >= t->pname too */
            *elem = (pname - t->pname) * t->n;
            return t;
        }
    return NULL;
}

static int is_int(const param *p)
{
    return p->range == FXL_PR_BOOL || p->range == FXL_PR_CHOICE;
}

/* Every boolean (fxl_light_enable, fxl_normalize_enable, the model's local
 * viewer and two-side) is exactly 0 or 1: unlike GL, which takes any
 * nonzero value as true, another int is refused as the caller's bug (a
 * mask, a count, -1) it usually is. The model's booleans get it from their
 * rows' limits 0..1. */
static int bool_ok(int v)
{
    return v == 0 || v == 1;
}

/* How set_param takes the values (bits). */
#define SET_SCALAR 1u /* the f setters: the name must take one value */
#define SET_WHOLE 2u  /* all N * NAMES values of the field (attenuation) */
#define SET_WRITE 4u  /* write them if valid (without: check only) */

/* The one setter: the values v of name pname (a fixed-point row of table
 * t) into the struct at base, if the field stays valid. FXL_ERR_ENUM for a
 * name t lacks (or an int row, or a vector name with SET_SCALAR),
 * FXL_ERR_RANGE for a value outside the row's range; nothing is written
 * then (or ever without SET_WRITE). */
static fxl_status set_param(void *base, const param *t, unsigned pname,
                            const fxl_fixed *v, unsigned how)
{
    fxl_fixed *dst, next[4];
    unsigned i, elem, total, nonzero = 0;
    const param *p = find(t, pname, &elem);
    if (!p || is_int(p) || ((how & SET_SCALAR) && p->n != 1))
        return FXL_ERR_ENUM;
    dst = (fxl_fixed *)(void *)((unsigned char *)base + p->off);
    total = (unsigned)p->n * p->names;
    if (how & SET_WHOLE)
        elem = 0;
    /* the field as it would be: GL's range is on the field (attenuation:
     * not all three zero), so the values not set count too */
    for (i = 0; i < total; i++) { /* i - elem wraps (unsigned) for i < elem */
        fxl_fixed x = i - elem < ((how & SET_WHOLE) ? total : p->n) ? v[i - elem] : dst[i];
        next[i] = x;
        nonzero |= x != 0;
        if (p->range == FXL_PR_FACTORS ? x < 0
                                       : p->range != FXL_PR_ANY &&
                                             !((x >= FXL_INT(p->lo) && x <= FXL_INT(p->hi)) ||
                                               x == FXL_INT(p->also)))
            return FXL_ERR_RANGE;
    }
    if (p->range == FXL_PR_FACTORS && !nonzero)
        return FXL_ERR_RANGE;
    if (how & SET_WRITE)
        for (i = 0; i < total; i++)
            dst[i] = next[i];
    return FXL_OK;
}

fxl_status fxl_state_init(fxl_state *st)
{
    static const fxl_color model_ambient = {FXL_C(0.2), FXL_C(0.2), FXL_C(0.2), FXL_ONE};
    unsigned i;
    if (!st)
        return FXL_ERR_NULL;
    /* The model's defaults are written here, as GL documents them (the
     * table's DEFAULT column for these rows says the same); the lights' and
     * materials' come from the table. tests/unit/test_state.c checks every
     * light and material field against the table, and the table and the
     * model against GL's documented defaults. */
    st->model_ambient = model_ambient;
    st->local_viewer = 0;
    st->two_side = 0;
    st->separate_specular = FXL_SINGLE_COLOR;
    st->color_material = FXL_NONE;
    st->color_material_face = FXL_FRONT_AND_BACK;
    st->normalize = 1;
    st->material[0] = material_default;
    st->material[1] = material_default;
    for (i = 0; i < FXL_MAX_LIGHTS; i++)
        st->light[i] = i == 0 ? light0_default : light_default;
    return FXL_OK;
}

fxl_status fxl_light_enable(fxl_state *st, unsigned light, int on)
{
    if (!st)
        return FXL_ERR_NULL;
    if (light >= FXL_MAX_LIGHTS)
        return FXL_ERR_INDEX;
    if (!bool_ok(on))
        return FXL_ERR_RANGE;
    st->light[light].enabled = (uint8_t)on;
    return FXL_OK;
}

/* fxl_lightv, fxl_lightf, fxl_light_attenuation: the checks in the order
 * fxl_light.h promises (NULL, then the index, then the name and range).
 * Not inlined: three copies of it cost flash (Cortex-M0+ -Os inlines it). */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
static fxl_status light_param(fxl_state *st, unsigned light, unsigned pname,
                              const fxl_fixed *v, unsigned how)
{
    if (!st || !v)
        return FXL_ERR_NULL;
    if (light >= FXL_MAX_LIGHTS)
        return FXL_ERR_INDEX;
    return set_param(&st->light[light], light_params, pname, v, how | SET_WRITE);
}

fxl_status fxl_light_attenuation(fxl_state *st, unsigned light, fxl_fixed k0,
                                 fxl_fixed k1, fxl_fixed k2)
{
    fxl_fixed k[3];
    k[0] = k0;
    k[1] = k1;
    k[2] = k2;
    return light_param(st, light, FXL_CONSTANT_ATTENUATION, k, SET_WHOLE);
}

fxl_status fxl_lightv(fxl_state *st, unsigned light, fxl_pname pname,
                      const fxl_fixed *v)
{
    return light_param(st, light, pname, v, 0);
}

fxl_status fxl_lightf(fxl_state *st, unsigned light, fxl_pname pname, fxl_fixed value)
{
    return light_param(st, light, pname, &value, SET_SCALAR);
}

static int face_ok(fxl_face face)
{
    return face == FXL_FRONT || face == FXL_BACK || face == FXL_FRONT_AND_BACK;
}

/* fxl_materialv, fxl_materialf: every face and name is checked before
 * any is written (a first pass without SET_WRITE), so an error leaves both
 * faces as they were. FXL_AMBIENT_AND_DIFFUSE is the two names at once. */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
static fxl_status material_param(fxl_state *st, fxl_face face, unsigned pname,
                                 const fxl_fixed *v, unsigned how)
{
    unsigned name[2], pass, f, k;
    if (!st || !v)
        return FXL_ERR_NULL;
    if (!face_ok(face))
        return FXL_ERR_ENUM;
    name[0] = name[1] = pname;
    if (pname == FXL_AMBIENT_AND_DIFFUSE) {
        name[0] = FXL_AMBIENT;
        name[1] = FXL_DIFFUSE;
    }
    for (pass = 0; pass <= SET_WRITE; pass += SET_WRITE)
        for (f = 0; f < 2; f++)
            for (k = 0; k < 2 && (face & (1u << f)); k++) {
                fxl_status s = set_param(&st->material[f], material_params, name[k], v,
                                         how | pass);
                if (s != FXL_OK)
                    return s;
            }
    return FXL_OK;
}

fxl_status fxl_materialv(fxl_state *st, fxl_face face, fxl_pname pname,
                         const fxl_fixed *v)
{
    return material_param(st, face, pname, v, 0);
}

fxl_status fxl_materialf(fxl_state *st, fxl_face face, fxl_pname pname, fxl_fixed value)
{
    return material_param(st, face, pname, &value, SET_SCALAR);
}

fxl_status fxl_light_modelv(fxl_state *st, fxl_pname pname, const fxl_fixed *v)
{
    if (!st || !v)
        return FXL_ERR_NULL;
    /* set_param refuses the int rows: they are fxl_light_modeli's */
    return set_param(st, model_params, pname, v, SET_WRITE);
}

fxl_status fxl_light_modeli(fxl_state *st, fxl_pname pname, int value)
{
    const param *p;
    unsigned elem;
    if (!st)
        return FXL_ERR_NULL;
    p = find(model_params, pname, &elem);
    if (!p || !is_int(p))
        return FXL_ERR_ENUM;
    if (value < p->lo || value > p->hi)
        return FXL_ERR_RANGE;
    /* the model's int fields are uint8_t */
    *((unsigned char *)st + p->off) = (uint8_t)value;
    return FXL_OK;
}

fxl_status fxl_normalize_enable(fxl_state *st, int on)
{
    if (!st)
        return FXL_ERR_NULL;
    if (!bool_ok(on))
        return FXL_ERR_RANGE;
    st->normalize = (uint8_t)on;
    return FXL_OK;
}

fxl_status fxl_color_material(fxl_state *st, fxl_face face, fxl_pname mode)
{
    if (!st)
        return FXL_ERR_NULL;
    if (!face_ok(face))
        return FXL_ERR_ENUM;
    switch (mode) {
    case FXL_NONE:
    case FXL_AMBIENT:
    case FXL_DIFFUSE:
    case FXL_SPECULAR:
    case FXL_EMISSION:
    case FXL_AMBIENT_AND_DIFFUSE:
        st->color_material = (uint8_t)mode;
        st->color_material_face = (uint8_t)face;
        return FXL_OK;
    default:
        return FXL_ERR_ENUM;
    }
}
