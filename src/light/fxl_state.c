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

/* A row of fxl_params.h as the setters need it (12 bytes). `off` is the
 * field's offset in its struct; every field the table names in fxl_light
 * and fxl_material, and model_ambient, is made of fxl_fixed only (a
 * colour, a vector, an array or a scalar), so it is read as an array of
 * them. */
typedef struct {
    uint8_t pname, n, names, range;
    int16_t lo, hi, also;
    uint16_t off;
} param;

#define LIMITS(lo, hi, also) lo, hi, also
#define LIGHT_ROW(P, GL, W, F, N, K, R, LIM, D, D0) {P, N, K, R, LIMITS LIM, offsetof(fxl_light, F)},
#define MATERIAL_ROW(P, GL, W, F, N, K, R, LIM, D) {P, N, K, R, LIMITS LIM, offsetof(fxl_material, F)},
#define MODEL_ROW(P, GL, W, F, N, K, R, LIM, D) {P, N, K, R, LIMITS LIM, offsetof(fxl_state, F)},

static const param light_params[] = {FXL_LIGHT_PARAMS(LIGHT_ROW)};
static const param material_params[] = {FXL_MATERIAL_PARAMS(MATERIAL_ROW)};
static const param model_params[] = {FXL_MODEL_PARAMS(MODEL_ROW)};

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
static const param *find(const param *t, size_t nt, fxl_pname pname, unsigned *elem)
{
    size_t i;
    for (i = 0; i < nt; i++)
        if ((int)pname >= t[i].pname && (int)pname < t[i].pname + t[i].names) {
            *elem = (unsigned)((int)pname - t[i].pname) * t[i].n;
            return &t[i];
        }
    return NULL;
}

static fxl_fixed *field_of(void *base, const param *p)
{
    return (fxl_fixed *)(void *)((unsigned char *)base + p->off);
}

/* FXL_PR_FACTORS: each >= 0 and not all zero (attenuation k0 k1 k2). */
static int factors_ok(const fxl_fixed *k, unsigned n)
{
    unsigned i, nonzero = 0;
    for (i = 0; i < n; i++) {
        if (k[i] < 0)
            return 0;
        nonzero |= k[i] != 0;
    }
    return nonzero != 0;
}

/* Is v a valid value of row p? FXL_PR_FACTORS is checked on the whole
 * field instead (factors_ok), FXL_PR_BOOL / FXL_PR_CHOICE on ints
 * (int_ok). Limits are whole numbers in the value's unit, so Q16.16
 * FXL_INT(lo) is exact. */
static int value_ok(const param *p, fxl_fixed v)
{
    switch (p->range) {
    case FXL_PR_SPAN:
        return v >= FXL_INT(p->lo) && v <= FXL_INT(p->hi);
    case FXL_PR_SPAN_OR:
        return (v >= FXL_INT(p->lo) && v <= FXL_INT(p->hi)) || v == FXL_INT(p->also);
    default:
        return 1;
    }
}

/* Every boolean (fxl_light_enable, fxl_normalize_enable, the model's local
 * viewer and two-side) is exactly 0 or 1: unlike GL, which takes any
 * nonzero value as true, another int is refused as the caller's bug (a
 * mask, a count, -1) it usually is. */
static int bool_ok(int v)
{
    return v == 0 || v == 1;
}

static int int_ok(const param *p, int v)
{
    return p->range == FXL_PR_BOOL ? bool_ok(v) : v >= p->lo && v <= p->hi;
}

/* Writes the count values of v into field p of base from value elem on,
 * if the field stays valid; else FXL_ERR_RANGE and nothing written. */
static fxl_status set_values(void *base, const param *p, unsigned elem, unsigned count,
                             const fxl_fixed *v)
{
    fxl_fixed *dst = field_of(base, p), next[4];
    unsigned i, total = (unsigned)p->n * p->names;
    for (i = 0; i < total; i++)
        next[i] = i >= elem && i < elem + count ? v[i - elem] : dst[i];
    for (i = 0; i < total; i++)
        if (!value_ok(p, next[i]))
            return FXL_ERR_RANGE;
    if (p->range == FXL_PR_FACTORS && !factors_ok(next, total))
        return FXL_ERR_RANGE;
    for (i = 0; i < total; i++)
        dst[i] = next[i];
    return FXL_OK;
}

static int is_int(const param *p)
{
    return p->range == FXL_PR_BOOL || p->range == FXL_PR_CHOICE;
}

fxl_status fxl_state_init(fxl_state *st)
{
    static const fxl_color model_ambient = {FXL_C(0.2), FXL_C(0.2), FXL_C(0.2), FXL_ONE};
    unsigned i;
    if (!st)
        return FXL_ERR_NULL;
    /* the model's defaults of fxl_params.h (tests/unit/test_state.c
     * checks every default against the table) */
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

fxl_status fxl_light_attenuation(fxl_state *st, unsigned light, fxl_fixed k0,
                                 fxl_fixed k1, fxl_fixed k2)
{
    fxl_fixed k[3];
    unsigned elem;
    if (!st)
        return FXL_ERR_NULL;
    if (light >= FXL_MAX_LIGHTS)
        return FXL_ERR_INDEX;
    k[0] = k0;
    k[1] = k1;
    k[2] = k2;
    return set_values(&st->light[light],
                      find(light_params, NPARAMS(light_params), FXL_CONSTANT_ATTENUATION, &elem),
                      0, 3, k);
}

fxl_status fxl_lightv(fxl_state *st, unsigned light, fxl_pname pname,
                      const fxl_fixed *v)
{
    const param *p;
    unsigned elem;
    if (!st || !v)
        return FXL_ERR_NULL;
    if (light >= FXL_MAX_LIGHTS)
        return FXL_ERR_INDEX;
    p = find(light_params, NPARAMS(light_params), pname, &elem);
    if (!p)
        return FXL_ERR_ENUM;
    return set_values(&st->light[light], p, elem, p->n, v);
}

fxl_status fxl_lightf(fxl_state *st, unsigned light, fxl_pname pname, fxl_fixed value)
{
    unsigned elem;
    const param *p = find(light_params, NPARAMS(light_params), pname, &elem);
    if (p && p->n == 1)
        return fxl_lightv(st, light, pname, &value);
    if (!st)
        return FXL_ERR_NULL;
    return light >= FXL_MAX_LIGHTS ? FXL_ERR_INDEX : FXL_ERR_ENUM;
}

static int face_ok(fxl_face face)
{
    return face == FXL_FRONT || face == FXL_BACK || face == FXL_FRONT_AND_BACK;
}

fxl_status fxl_materialv(fxl_state *st, fxl_face face, fxl_pname pname,
                         const fxl_fixed *v)
{
    const param *p, *also = NULL;
    unsigned f, elem;
    if (!st || !v)
        return FXL_ERR_NULL;
    if (!face_ok(face))
        return FXL_ERR_ENUM;
    if (pname == FXL_AMBIENT_AND_DIFFUSE) {
        p = find(material_params, NPARAMS(material_params), FXL_AMBIENT, &elem);
        also = find(material_params, NPARAMS(material_params), FXL_DIFFUSE, &elem);
    } else {
        p = find(material_params, NPARAMS(material_params), pname, &elem);
    }
    if (!p)
        return FXL_ERR_ENUM;
    /* the range is the same for both faces: check before writing either */
    for (f = 0; f < p->n; f++)
        if (!value_ok(p, v[f]))
            return FXL_ERR_RANGE;
    for (f = 0; f < 2; f++) {
        if (!(face & (1u << f)))
            continue;
        (void)set_values(&st->material[f], p, 0, p->n, v);
        if (also)
            (void)set_values(&st->material[f], also, 0, also->n, v);
    }
    return FXL_OK;
}

fxl_status fxl_materialf(fxl_state *st, fxl_face face, fxl_pname pname, fxl_fixed value)
{
    unsigned elem;
    const param *p = find(material_params, NPARAMS(material_params), pname, &elem);
    if (!p || p->n != 1)
        return st ? FXL_ERR_ENUM : FXL_ERR_NULL;
    return fxl_materialv(st, face, pname, &value);
}

fxl_status fxl_light_modelv(fxl_state *st, fxl_pname pname, const fxl_fixed *v)
{
    const param *p;
    unsigned elem;
    if (!st || !v)
        return FXL_ERR_NULL;
    p = find(model_params, NPARAMS(model_params), pname, &elem);
    if (!p || is_int(p))
        return FXL_ERR_ENUM; /* the ints: fxl_light_modeli */
    return set_values(st, p, elem, p->n, v);
}

fxl_status fxl_light_modeli(fxl_state *st, fxl_pname pname, int value)
{
    const param *p;
    unsigned elem;
    if (!st)
        return FXL_ERR_NULL;
    p = find(model_params, NPARAMS(model_params), pname, &elem);
    if (!p || !is_int(p))
        return FXL_ERR_ENUM;
    if (!int_ok(p, value))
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
