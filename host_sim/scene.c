/*
 * scene.c - GL's default lighting state for a scene (scene-format.md's
 * table of defaults; OpenGL 2.1 tables 6.9-6.11).
 */
#include <string.h>

#include "scene.h"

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
}
