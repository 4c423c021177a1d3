/*
 * scene.c - GL's default lighting state for a scene (scene-format.md's
 * table of defaults; OpenGL 2.1 tables 6.9-6.11).
 */
#include <string.h>

#include "scene/scene.h"

static void set4(double *d, double a, double b, double c, double e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

void scene_defaults(scene *sc)
{
    int i;

    memset(sc, 0, sizeof *sc);
    set4(sc->model_ambient, 0.2, 0.2, 0.2, 1.0);
    sc->local_viewer = 0;
    sc->two_side = 0;
    sc->separate_specular = 0;
    /* glColorMaterial's defaults (front and back, ambient and diffuse),
     * but disabled until a `color_material` statement enables it. */
    sc->color_material = SCENE_CM_NONE;
    sc->color_material_face = 3;

    for (i = 0; i < 2; i++) {
        scene_material *m = &sc->material[i];
        set4(m->ambient, 0.2, 0.2, 0.2, 1.0);
        set4(m->diffuse, 0.8, 0.8, 0.8, 1.0);
        set4(m->specular, 0.0, 0.0, 0.0, 1.0);
        set4(m->emission, 0.0, 0.0, 0.0, 1.0);
        m->shininess = 0.0;
    }

    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        scene_light *l = &sc->light[i];
        double c = i == 0 ? 1.0 : 0.0;
        l->enabled = 0;
        set4(l->ambient, 0.0, 0.0, 0.0, 1.0);
        set4(l->diffuse, c, c, c, 1.0);
        set4(l->specular, c, c, c, 1.0);
        set4(l->position, 0.0, 0.0, 1.0, 0.0);
        l->spot_direction[0] = 0.0;
        l->spot_direction[1] = 0.0;
        l->spot_direction[2] = -1.0;
        l->spot_exponent = 0.0;
        l->spot_cutoff = 180.0;
        l->attenuation[0] = 1.0;
        l->attenuation[1] = 0.0;
        l->attenuation[2] = 0.0;
    }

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
    }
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
