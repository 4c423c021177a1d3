/*
 * fxl_state.c - the GL-like lighting state: defaults and validated setters.
 * Every setter checks all its arguments before writing anything, so an
 * error leaves the state exactly as it was.
 */
#include "../common/fxl_internal.h"

static void set_color(fxl_color *c, fxl_fixed r, fxl_fixed g, fxl_fixed b, fxl_fixed a)
{
    c->r = r;
    c->g = g;
    c->b = b;
    c->a = a;
}

static void copy_color(fxl_color *c, const fxl_fixed *v)
{
    set_color(c, v[0], v[1], v[2], v[3]);
}

fxl_status fxl_state_init(fxl_state *st)
{
    unsigned i, f;
    if (!st)
        return FXL_ERR_NULL;
    set_color(&st->model_ambient, FXL_C(0.2), FXL_C(0.2), FXL_C(0.2), FXL_ONE);
    st->local_viewer = 0;
    st->two_side = 0;
    st->separate_specular = 0;
    st->color_material = FXL_NONE;
    st->color_material_face = FXL_FRONT_AND_BACK;
    st->normalize = 1;
    for (f = 0; f < 2; f++) {
        fxl_material *m = &st->material[f];
        set_color(&m->ambient, FXL_C(0.2), FXL_C(0.2), FXL_C(0.2), FXL_ONE);
        set_color(&m->diffuse, FXL_C(0.8), FXL_C(0.8), FXL_C(0.8), FXL_ONE);
        set_color(&m->specular, 0, 0, 0, FXL_ONE);
        set_color(&m->emission, 0, 0, 0, FXL_ONE);
        m->shininess = 0;
    }
    for (i = 0; i < FXL_MAX_LIGHTS; i++) {
        fxl_light *l = &st->light[i];
        fxl_fixed on = i == 0 ? FXL_ONE : 0;
        l->enabled = 0;
        set_color(&l->ambient, 0, 0, 0, FXL_ONE);
        set_color(&l->diffuse, on, on, on, FXL_ONE);
        set_color(&l->specular, on, on, on, FXL_ONE);
        l->position.x = 0;
        l->position.y = 0;
        l->position.z = FXL_ONE;
        l->position.w = 0;
        l->spot_direction.x = 0;
        l->spot_direction.y = 0;
        l->spot_direction.z = -FXL_ONE;
        l->spot_exponent = 0;
        l->spot_cutoff = FXL_INT(180);
        l->attenuation[0] = FXL_ONE;
        l->attenuation[1] = 0;
        l->attenuation[2] = 0;
    }
    return FXL_OK;
}

/* Every boolean setter (fxl_light_enable, fxl_normalize_enable, the
 * model's local viewer and two-side) takes exactly 0 or 1, as
 * glLightModeli does for its booleans: any other int is a caller's bug
 * (a mask, a count, -1) that would otherwise pass silently. */
static int bool_ok(int v)
{
    return v == 0 || v == 1;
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

static int exponent_ok(fxl_fixed v)
{
    return v >= 0 && v <= FXL_INT(128);
}

static int cutoff_ok(fxl_fixed v)
{
    return (v >= 0 && v <= FXL_INT(90)) || v == FXL_INT(180);
}

fxl_status fxl_light_attenuation(fxl_state *st, unsigned light, fxl_fixed k0,
                                 fxl_fixed k1, fxl_fixed k2)
{
    fxl_light *l;
    if (!st)
        return FXL_ERR_NULL;
    if (light >= FXL_MAX_LIGHTS)
        return FXL_ERR_INDEX;
    if (k0 < 0 || k1 < 0 || k2 < 0 || (k0 == 0 && k1 == 0 && k2 == 0))
        return FXL_ERR_RANGE;
    l = &st->light[light];
    l->attenuation[0] = k0;
    l->attenuation[1] = k1;
    l->attenuation[2] = k2;
    return FXL_OK;
}

fxl_status fxl_lightv(fxl_state *st, unsigned light, fxl_pname pname,
                      const fxl_fixed *v)
{
    fxl_light *l;
    if (!st || !v)
        return FXL_ERR_NULL;
    if (light >= FXL_MAX_LIGHTS)
        return FXL_ERR_INDEX;
    l = &st->light[light];
    switch (pname) {
    case FXL_AMBIENT:
        copy_color(&l->ambient, v);
        return FXL_OK;
    case FXL_DIFFUSE:
        copy_color(&l->diffuse, v);
        return FXL_OK;
    case FXL_SPECULAR:
        copy_color(&l->specular, v);
        return FXL_OK;
    case FXL_POSITION:
        l->position.x = v[0];
        l->position.y = v[1];
        l->position.z = v[2];
        l->position.w = v[3];
        return FXL_OK;
    case FXL_SPOT_DIRECTION:
        l->spot_direction.x = v[0];
        l->spot_direction.y = v[1];
        l->spot_direction.z = v[2];
        return FXL_OK;
    case FXL_SPOT_EXPONENT:
        if (!exponent_ok(v[0]))
            return FXL_ERR_RANGE;
        l->spot_exponent = v[0];
        return FXL_OK;
    case FXL_SPOT_CUTOFF:
        if (!cutoff_ok(v[0]))
            return FXL_ERR_RANGE;
        l->spot_cutoff = v[0];
        return FXL_OK;
    case FXL_CONSTANT_ATTENUATION:
        return fxl_light_attenuation(st, light, v[0], l->attenuation[1], l->attenuation[2]);
    case FXL_LINEAR_ATTENUATION:
        return fxl_light_attenuation(st, light, l->attenuation[0], v[0], l->attenuation[2]);
    case FXL_QUADRATIC_ATTENUATION:
        return fxl_light_attenuation(st, light, l->attenuation[0], l->attenuation[1], v[0]);
    default:
        return FXL_ERR_ENUM;
    }
}

fxl_status fxl_lightf(fxl_state *st, unsigned light, fxl_pname pname, fxl_fixed value)
{
    switch (pname) {
    case FXL_SPOT_EXPONENT:
    case FXL_SPOT_CUTOFF:
    case FXL_CONSTANT_ATTENUATION:
    case FXL_LINEAR_ATTENUATION:
    case FXL_QUADRATIC_ATTENUATION:
        return fxl_lightv(st, light, pname, &value);
    default:
        if (!st)
            return FXL_ERR_NULL;
        return light >= FXL_MAX_LIGHTS ? FXL_ERR_INDEX : FXL_ERR_ENUM;
    }
}

static int face_ok(fxl_face face)
{
    return face == FXL_FRONT || face == FXL_BACK || face == FXL_FRONT_AND_BACK;
}

fxl_status fxl_materialv(fxl_state *st, fxl_face face, fxl_pname pname,
                         const fxl_fixed *v)
{
    unsigned f;
    if (!st || !v)
        return FXL_ERR_NULL;
    if (!face_ok(face))
        return FXL_ERR_ENUM;
    switch (pname) {
    case FXL_AMBIENT:
    case FXL_DIFFUSE:
    case FXL_SPECULAR:
    case FXL_EMISSION:
    case FXL_AMBIENT_AND_DIFFUSE:
        break;
    case FXL_SHININESS:
        if (!exponent_ok(v[0]))
            return FXL_ERR_RANGE;
        break;
    default:
        return FXL_ERR_ENUM;
    }
    for (f = 0; f < 2; f++) {
        fxl_material *m = &st->material[f];
        if (!(face & (1u << f)))
            continue;
        if (pname == FXL_AMBIENT || pname == FXL_AMBIENT_AND_DIFFUSE)
            copy_color(&m->ambient, v);
        if (pname == FXL_DIFFUSE || pname == FXL_AMBIENT_AND_DIFFUSE)
            copy_color(&m->diffuse, v);
        if (pname == FXL_SPECULAR)
            copy_color(&m->specular, v);
        if (pname == FXL_EMISSION)
            copy_color(&m->emission, v);
        if (pname == FXL_SHININESS)
            m->shininess = v[0];
    }
    return FXL_OK;
}

fxl_status fxl_materialf(fxl_state *st, fxl_face face, fxl_pname pname, fxl_fixed value)
{
    if (pname != FXL_SHININESS)
        return st ? FXL_ERR_ENUM : FXL_ERR_NULL;
    return fxl_materialv(st, face, pname, &value);
}

fxl_status fxl_light_modelv(fxl_state *st, fxl_pname pname, const fxl_fixed *v)
{
    if (!st || !v)
        return FXL_ERR_NULL;
    if (pname != FXL_LIGHT_MODEL_AMBIENT)
        return FXL_ERR_ENUM;
    copy_color(&st->model_ambient, v);
    return FXL_OK;
}

fxl_status fxl_light_modeli(fxl_state *st, fxl_pname pname, int value)
{
    if (!st)
        return FXL_ERR_NULL;
    switch (pname) {
    case FXL_LIGHT_MODEL_LOCAL_VIEWER:
    case FXL_LIGHT_MODEL_TWO_SIDE:
        if (!bool_ok(value))
            return FXL_ERR_RANGE;
        if (pname == FXL_LIGHT_MODEL_LOCAL_VIEWER)
            st->local_viewer = (uint8_t)value;
        else
            st->two_side = (uint8_t)value;
        return FXL_OK;
    case FXL_LIGHT_MODEL_COLOR_CONTROL:
        if (value != FXL_SINGLE_COLOR && value != FXL_SEPARATE_SPECULAR_COLOR)
            return FXL_ERR_RANGE;
        st->separate_specular = (uint8_t)value;
        return FXL_OK;
    default:
        return FXL_ERR_ENUM;
    }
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
