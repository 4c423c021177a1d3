/*
 * scene_fxl.c - a parsed scene to the library's state, through the public
 * setters only (so the library's own validation sees every value).
 */
#include <math.h>

#include "scene/scene_fxl.h"
#include "scene/scene_params.h"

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

/* Each setter is given every parameter of the table, in the table's
 * order: n values per name through the v setter, a scalar through the f
 * one. */
static fxl_status set_material(fxl_state *st, fxl_face face,
                               const scene_material *m)
{
    const scene_param_table *t = &scene_material_params;
    fxl_fixed v[4];
    size_t j;

    for (j = 0; j < t->n; j++) {
        const scene_param *p = &t->row[j];
        fixv(v, scene_param_cdoubles(m, p), scene_param_count(p));
        if (p->n == 1)
            TRY(fxl_materialf(st, face, (fxl_pname)p->pname, v[0]));
        else
            TRY(fxl_materialv(st, face, (fxl_pname)p->pname, v));
    }
    return FXL_OK;
}

static fxl_status set_light(fxl_state *st, unsigned i, const scene_light *l)
{
    const scene_param_table *t = &scene_light_params;
    fxl_fixed v[4];
    size_t j;

    for (j = 0; j < t->n; j++) {
        const scene_param *p = &t->row[j];
        fixv(v, scene_param_cdoubles(l, p), scene_param_count(p));
        if (p->names > 1) /* the attenuation factors: all three at once,
                             so that no step in between is all zero */
            TRY(fxl_light_attenuation(st, i, v[0], v[1], v[2]));
        else if (p->n == 1)
            TRY(fxl_lightf(st, i, (fxl_pname)p->pname, v[0]));
        else
            TRY(fxl_lightv(st, i, (fxl_pname)p->pname, v));
    }
    TRY(fxl_light_enable(st, i, l->enabled));
    return FXL_OK;
}

/* the model: fixed-point rows through fxl_light_modelv, the int rows
 * (0 or 1 in a scene: FXL_SINGLE_COLOR / FXL_SEPARATE_SPECULAR_COLOR for
 * color_control) through fxl_light_modeli */
static fxl_status set_model(fxl_state *st, const scene *sc)
{
    const scene_param_table *t = &scene_model_params;
    fxl_fixed v[4];
    size_t j;

    for (j = 0; j < t->n; j++) {
        const scene_param *p = &t->row[j];
        const double *d = scene_param_cdoubles(sc, p);
        if (d == NULL) {
            TRY(fxl_light_modeli(st, (fxl_pname)p->pname, *scene_param_cint(sc, p) ? 1 : 0));
            continue;
        }
        fixv(v, d, scene_param_count(p));
        TRY(fxl_light_modelv(st, (fxl_pname)p->pname, v));
    }
    return FXL_OK;
}

fxl_status scene_to_fxl(const scene *sc, fxl_state *st)
{
    unsigned i;

    TRY(fxl_state_init(st));
    TRY(set_model(st, sc));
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
