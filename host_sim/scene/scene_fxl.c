/*
 * scene_fxl.c - a parsed scene to the library's state, through the public
 * setters only (so the library's own validation sees every value).
 */
#include <math.h>

#include "scene/scene_fxl.h"

fxl_fixed scene_fixed(double x)
{
    double v = x * 65536.0;

    if (v != v)
        return 0;
    if (v >= 2147483647.5)
        return FXL_FIXED_MAX;
    if (v <= -2147483648.5)
        return FXL_FIXED_MIN;
    return (fxl_fixed)round(v); /* round() is ties away from zero */
}

static void fixv(fxl_fixed *dst, const double *src, int n)
{
    int i;

    for (i = 0; i < n; i++)
        dst[i] = scene_fixed(src[i]);
}

#define TRY(expr)                  \
    do {                           \
        fxl_status s_ = (expr);    \
        if (s_ != FXL_OK)          \
            return s_;             \
    } while (0)

static fxl_status set_material(fxl_state *st, fxl_face face,
                               const scene_material *m)
{
    fxl_fixed v[4];

    fixv(v, m->ambient, 4);
    TRY(fxl_materialv(st, face, FXL_AMBIENT, v));
    fixv(v, m->diffuse, 4);
    TRY(fxl_materialv(st, face, FXL_DIFFUSE, v));
    fixv(v, m->specular, 4);
    TRY(fxl_materialv(st, face, FXL_SPECULAR, v));
    fixv(v, m->emission, 4);
    TRY(fxl_materialv(st, face, FXL_EMISSION, v));
    TRY(fxl_materialf(st, face, FXL_SHININESS, scene_fixed(m->shininess)));
    return FXL_OK;
}

static fxl_status set_light(fxl_state *st, unsigned i, const scene_light *l)
{
    fxl_fixed v[4];

    fixv(v, l->ambient, 4);
    TRY(fxl_lightv(st, i, FXL_AMBIENT, v));
    fixv(v, l->diffuse, 4);
    TRY(fxl_lightv(st, i, FXL_DIFFUSE, v));
    fixv(v, l->specular, 4);
    TRY(fxl_lightv(st, i, FXL_SPECULAR, v));
    fixv(v, l->position, 4);
    TRY(fxl_lightv(st, i, FXL_POSITION, v));
    fixv(v, l->spot_direction, 3);
    TRY(fxl_lightv(st, i, FXL_SPOT_DIRECTION, v));
    TRY(fxl_lightf(st, i, FXL_SPOT_EXPONENT, scene_fixed(l->spot_exponent)));
    TRY(fxl_lightf(st, i, FXL_SPOT_CUTOFF, scene_fixed(l->spot_cutoff)));
    fixv(v, l->attenuation, 3);
    TRY(fxl_light_attenuation(st, i, v[0], v[1], v[2]));
    TRY(fxl_light_enable(st, i, l->enabled));
    return FXL_OK;
}

fxl_status scene_to_fxl(const scene *sc, fxl_state *st)
{
    fxl_fixed v[4];
    unsigned i;

    TRY(fxl_state_init(st));

    fixv(v, sc->model_ambient, 4);
    TRY(fxl_light_modelv(st, FXL_LIGHT_MODEL_AMBIENT, v));
    TRY(fxl_light_modeli(st, FXL_LIGHT_MODEL_LOCAL_VIEWER,
                         sc->local_viewer ? 1 : 0));
    TRY(fxl_light_modeli(st, FXL_LIGHT_MODEL_TWO_SIDE, sc->two_side ? 1 : 0));
    TRY(fxl_light_modeli(st, FXL_LIGHT_MODEL_COLOR_CONTROL,
                         sc->separate_specular ? FXL_SEPARATE_SPECULAR_COLOR
                                               : FXL_SINGLE_COLOR));

    TRY(set_material(st, FXL_FRONT, &sc->material[0]));
    TRY(set_material(st, FXL_BACK, &sc->material[1]));

    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        if (i >= FXL_MAX_LIGHTS) {
            /* the library was built with fewer light slots */
            if (sc->light[i].enabled)
                return FXL_ERR_INDEX;
            continue;
        }
        TRY(set_light(st, i, &sc->light[i]));
    }

    if (sc->color_material != SCENE_CM_NONE)
        TRY(fxl_color_material(st, (fxl_face)sc->color_material_face,
                               (fxl_pname)sc->color_material));
    else
        TRY(fxl_color_material(st, FXL_FRONT_AND_BACK, FXL_NONE));
    return FXL_OK;
}

void scene_sample_fxl(const scene_sample *s, fxl_vec3 *pos, fxl_vec3 *normal,
                      fxl_color *vcolor)
{
    pos->x = scene_fixed(s->pos[0]);
    pos->y = scene_fixed(s->pos[1]);
    pos->z = scene_fixed(s->pos[2]);
    normal->x = scene_fixed(s->normal[0]);
    normal->y = scene_fixed(s->normal[1]);
    normal->z = scene_fixed(s->normal[2]);
    vcolor->r = scene_fixed(s->color[0]);
    vcolor->g = scene_fixed(s->color[1]);
    vcolor->b = scene_fixed(s->color[2]);
    vcolor->a = scene_fixed(s->color[3]);
}
