/*
 * fxl_scene.c - fxl_state (Q16.16) to scene (double); see fxl_scene.h.
 */
#include <string.h>

#include "oracle/fxl_scene.h"

static double d(fxl_fixed v)
{
    return (double)v / 65536.0;
}

static void color4(double dst[4], const fxl_color *c)
{
    dst[0] = d(c->r);
    dst[1] = d(c->g);
    dst[2] = d(c->b);
    dst[3] = d(c->a);
}

void fxl_state_to_scene(const fxl_state *st, scene *sc)
{
    unsigned i, f;

    scene_defaults(sc);
    color4(sc->model_ambient, &st->model_ambient);
    sc->local_viewer = st->local_viewer != 0;
    sc->two_side = st->two_side != 0;
    sc->separate_specular = st->separate_specular != 0;
    sc->color_material = st->color_material;
    sc->color_material_face = st->color_material_face;
    for (f = 0; f < 2; f++) {
        const fxl_material *m = &st->material[f];
        scene_material *o = &sc->material[f];
        color4(o->ambient, &m->ambient);
        color4(o->diffuse, &m->diffuse);
        color4(o->specular, &m->specular);
        color4(o->emission, &m->emission);
        o->shininess = d(m->shininess);
    }
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const fxl_light *l;
        scene_light *o = &sc->light[i];
        if (i >= FXL_MAX_LIGHTS) {
            o->enabled = 0;
            continue;
        }
        l = &st->light[i];
        o->enabled = l->enabled != 0;
        color4(o->ambient, &l->ambient);
        color4(o->diffuse, &l->diffuse);
        color4(o->specular, &l->specular);
        o->position[0] = d(l->position.x);
        o->position[1] = d(l->position.y);
        o->position[2] = d(l->position.z);
        o->position[3] = d(l->position.w);
        o->spot_direction[0] = d(l->spot_direction.x);
        o->spot_direction[1] = d(l->spot_direction.y);
        o->spot_direction[2] = d(l->spot_direction.z);
        o->spot_exponent = d(l->spot_exponent);
        o->spot_cutoff = d(l->spot_cutoff);
        o->attenuation[0] = d(l->attenuation[0]);
        o->attenuation[1] = d(l->attenuation[1]);
        o->attenuation[2] = d(l->attenuation[2]);
    }
}

static int color_eq(const fxl_color *a, const fxl_color *b)
{
    return a->r == b->r && a->g == b->g && a->b == b->b && a->a == b->a;
}

int fxl_state_equal(const fxl_state *a, const fxl_state *b)
{
    unsigned i, f;

    if (!color_eq(&a->model_ambient, &b->model_ambient) ||
        a->local_viewer != b->local_viewer || a->two_side != b->two_side ||
        a->separate_specular != b->separate_specular ||
        a->normalize != b->normalize ||
        a->color_material != b->color_material)
        return 0;
    if (a->color_material != FXL_NONE &&
        a->color_material_face != b->color_material_face)
        return 0;
    for (f = 0; f < 2; f++) {
        const fxl_material *x = &a->material[f], *y = &b->material[f];
        if (!color_eq(&x->ambient, &y->ambient) ||
            !color_eq(&x->diffuse, &y->diffuse) ||
            !color_eq(&x->specular, &y->specular) ||
            !color_eq(&x->emission, &y->emission) ||
            x->shininess != y->shininess)
            return 0;
    }
    for (i = 0; i < FXL_MAX_LIGHTS; i++) {
        const fxl_light *x = &a->light[i], *y = &b->light[i];
        if (x->enabled != y->enabled ||
            !color_eq(&x->ambient, &y->ambient) ||
            !color_eq(&x->diffuse, &y->diffuse) ||
            !color_eq(&x->specular, &y->specular) ||
            memcmp(&x->position, &y->position, sizeof x->position) != 0 ||
            memcmp(&x->spot_direction, &y->spot_direction,
                   sizeof x->spot_direction) != 0 ||
            x->spot_exponent != y->spot_exponent ||
            x->spot_cutoff != y->spot_cutoff ||
            memcmp(x->attenuation, y->attenuation, sizeof x->attenuation) != 0)
            return 0;
    }
    return 1;
}

static void p4(FILE *o, const char *what, const double v[4])
{
    fprintf(o, "%s %.17g %.17g %.17g %.17g\n", what, v[0], v[1], v[2], v[3]);
}

void scene_print(FILE *o, const scene *sc)
{
    static const char *const cm[] = { "none", "ambient", "diffuse", "specular",
                                      "emission", "ambient_and_diffuse" };
    static const char *const face[] = { "both", "front", "back", "both" };
    static const char *const side[2] = { "front", "back" };
    char buf[64];
    int i;

    p4(o, "model ambient", sc->model_ambient);
    fprintf(o, "model local_viewer %d\nmodel two_side %d\nmodel color_control %s\n",
            sc->local_viewer, sc->two_side,
            sc->separate_specular ? "separate" : "single");
    if (sc->color_material > 0 && sc->color_material <= 5)
        fprintf(o, "color_material %s %s\n", face[sc->color_material_face & 3],
                cm[sc->color_material]);
    for (i = 0; i < 2; i++) {
        const scene_material *m = &sc->material[i];
        snprintf(buf, sizeof buf, "material %s ambient", side[i]);
        p4(o, buf, m->ambient);
        snprintf(buf, sizeof buf, "material %s diffuse", side[i]);
        p4(o, buf, m->diffuse);
        snprintf(buf, sizeof buf, "material %s specular", side[i]);
        p4(o, buf, m->specular);
        snprintf(buf, sizeof buf, "material %s emission", side[i]);
        p4(o, buf, m->emission);
        fprintf(o, "material %s shininess %.17g\n", side[i], m->shininess);
    }
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        if (!l->enabled)
            continue;
        snprintf(buf, sizeof buf, "light %d ambient", i);
        p4(o, buf, l->ambient);
        snprintf(buf, sizeof buf, "light %d diffuse", i);
        p4(o, buf, l->diffuse);
        snprintf(buf, sizeof buf, "light %d specular", i);
        p4(o, buf, l->specular);
        snprintf(buf, sizeof buf, "light %d position", i);
        p4(o, buf, l->position);
        fprintf(o, "light %d spot_direction %.17g %.17g %.17g\n", i,
                l->spot_direction[0], l->spot_direction[1], l->spot_direction[2]);
        fprintf(o, "light %d spot_exponent %.17g\nlight %d spot_cutoff %.17g\n",
                i, l->spot_exponent, i, l->spot_cutoff);
        fprintf(o, "light %d attenuation %.17g %.17g %.17g\n", i,
                l->attenuation[0], l->attenuation[1], l->attenuation[2]);
    }
}
