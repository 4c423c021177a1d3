/*
 * scene.c - GL's default lighting state for a scene (scene-format.md's
 * table of defaults; OpenGL 2.1 tables 6.9-6.11), taken from the library's
 * table of parameters (fixlight/fxl_params.h, through scene_params.h), and
 * the render defaults (docs/render-scene.md).
 */
#include <string.h>

#include "scene/scene.h"
#include "scene/scene_params.h"

static void set4(double *d, double a, double b, double c, double e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

/* Row p's default (light 0's when first) into the struct at base. */
static void put_default(void *base, const scene_param *p, int first)
{
    double *d = scene_param_doubles(base, p);
    int k;

    if (d == NULL) {
        *scene_param_int(base, p) = (int)p->def[0];
        return;
    }
    for (k = 0; k < scene_param_count(p); k++)
        d[k] = first ? p->def0[k] : p->def[k];
}

static void put_defaults(void *base, const scene_param_table *t, int first)
{
    size_t j;

    for (j = 0; j < t->n; j++)
        put_default(base, &t->row[j], first);
}

void scene_defaults(scene *sc)
{
    int i;

    memset(sc, 0, sizeof *sc);
    /* the lighting defaults: fixlight/fxl_params.h's table */
    put_defaults(sc, &scene_model_params, 0);
    /* glColorMaterial's defaults (front and back, ambient and diffuse),
     * but disabled until a `color_material` statement enables it. */
    sc->color_material = SCENE_CM_NONE;
    sc->color_material_face = 3;
    for (i = 0; i < 2; i++)
        put_defaults(&sc->material[i], &scene_material_params, 0);
    /* a light is disabled until a statement names it */
    for (i = 0; i < SCENE_MAX_LIGHTS; i++)
        put_defaults(&sc->light[i], &scene_light_params, i == 0);

    {
        scene_render *r = &sc->render;
        r->mesh = SCENE_MESH_SPHERE;
        scene_mesh_defaults(r->mesh, r->mesh_param);
        r->colors = SCENE_COLORS_NONE;
        r->color_axis = 1;
        set4(r->color_a, 1.0, 1.0, 1.0, 1.0);
        set4(r->color_b, 1.0, 1.0, 1.0, 1.0);
        for (i = 0; i < 16; i++)
            r->model[i] = i % 5 == 0 ? 1.0 : 0.0;
        r->eye[2] = 5.0;
        r->up[1] = 1.0;
        r->fovy = 40.0;
        r->znear = 0.5;
        r->zfar = 100.0;
        r->width = 240;
        r->height = 240;
        r->shading = SCENE_SHADE_GOURAUD;
        r->pixel_format = SCENE_PIXEL_RGB888;
        r->dither = 0;
        r->band_height = 16;
        r->cull = 1;
        r->vertices = SCENE_VERTICES_FRAME;
        r->vertex_cache = 0;
    }
    sc->object_count = 1;
    scene_object_get(sc, &sc->object[0]);
}

void scene_object_get(const scene *sc, scene_object *o)
{
    const scene_render *r = &sc->render;

    o->mesh = r->mesh;
    memcpy(o->mesh_param, r->mesh_param, sizeof o->mesh_param);
    memcpy(o->obj_path, r->obj_path, sizeof o->obj_path);
    memcpy(o->mesh_where, r->mesh_where, sizeof o->mesh_where);
    o->colors = r->colors;
    o->color_axis = r->color_axis;
    memcpy(o->color_a, r->color_a, sizeof o->color_a);
    memcpy(o->color_b, r->color_b, sizeof o->color_b);
    memcpy(o->model, r->model, sizeof o->model);
    memcpy(o->material, sc->material, sizeof o->material);
    o->color_material = sc->color_material;
    o->color_material_face = sc->color_material_face;
}

void scene_object_put(scene *sc, const scene_object *o)
{
    scene_render *r = &sc->render;

    r->mesh = o->mesh;
    memcpy(r->mesh_param, o->mesh_param, sizeof o->mesh_param);
    memcpy(r->obj_path, o->obj_path, sizeof o->obj_path);
    memcpy(r->mesh_where, o->mesh_where, sizeof o->mesh_where);
    r->colors = o->colors;
    r->color_axis = o->color_axis;
    memcpy(r->color_a, o->color_a, sizeof o->color_a);
    memcpy(r->color_b, o->color_b, sizeof o->color_b);
    memcpy(r->model, o->model, sizeof o->model);
    memcpy(sc->material, o->material, sizeof o->material);
    sc->color_material = o->color_material;
    sc->color_material_face = o->color_material_face;
}

void scene_object_scene(const scene *sc, int k, scene *out)
{
    *out = *sc;
    scene_object_put(out, &sc->object[k]);
}

void scene_mesh_defaults(int kind, double param[SCENE_MESH_PARAMS])
{
    static const double def[][SCENE_MESH_PARAMS] = {
        [SCENE_MESH_SPHERE] = {1.0, 32, 16, 0},     /* radius slices stacks */
        [SCENE_MESH_HEMISPHERE] = {1.0, 32, 8, 0},  /* radius slices stacks */
        [SCENE_MESH_TORUS] = {1.0, 0.4, 48, 24},    /* R r major minor */
        [SCENE_MESH_CUBE] = {2.0, 0, 0, 0},         /* edge */
        [SCENE_MESH_PLANE] = {4.0, 16, 0, 0},       /* size divisions */
        [SCENE_MESH_WAVE] = {4.0, 32, 0.25, 2},     /* size divs amplitude waves */
        [SCENE_MESH_OBJ] = {0, 0, 0, 0},
    };
    int i;

    for (i = 0; i < SCENE_MESH_PARAMS; i++)
        param[i] = kind >= 0 && kind <= SCENE_MESH_OBJ ? def[kind][i] : 0.0;
}
