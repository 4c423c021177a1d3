/*
 * scene.h - a scene file as the host reads it: the GL lighting state in
 * double precision, exactly as written in the file (with GL's defaults for
 * what the file leaves out). Host code only; the library never sees this.
 *
 * Contract: ../shared/spec/scene-format.md (copied to docs/scene-format.md).
 * Every number stored here has already been checked to be finite and within
 * the Q16.16 range (|x| < 32768), so converting it to fxl_fixed cannot fail.
 */
#ifndef HOST_SCENE_H
#define HOST_SCENE_H

#include <stddef.h>

#define SCENE_MAX_LIGHTS 8

/* Values of scene.color_material: the same numbers as fxl_pname's. */
enum {
    SCENE_CM_NONE = 0,
    SCENE_CM_AMBIENT = 1,
    SCENE_CM_DIFFUSE = 2,
    SCENE_CM_SPECULAR = 3,
    SCENE_CM_EMISSION = 4,
    SCENE_CM_AMBIENT_AND_DIFFUSE = 5
};

typedef struct {
    double ambient[4], diffuse[4], specular[4], emission[4];
    double shininess;
} scene_material;

typedef struct {
    int enabled; /* a light is enabled when any `light N` statement names it */
    double ambient[4], diffuse[4], specular[4];
    double position[4];       /* w = 0: directional */
    double spot_direction[3];
    double spot_exponent;
    double spot_cutoff;
    double attenuation[3];    /* k0 k1 k2 */
} scene_light;

typedef struct {
    double model_ambient[4];
    int local_viewer;
    int two_side;
    int separate_specular;
    int color_material;      /* SCENE_CM_* */
    int color_material_face; /* 1 front, 2 back, 3 both (fxl_face values) */
    scene_material material[2]; /* [0] front, [1] back */
    scene_light light[SCENE_MAX_LIGHTS];
} scene;

/* One line of a samples file: X Y Z NX NY NZ [R G B A]. The colour is the
 * vertex colour for colour material; when absent it is 1 1 1 1 (GL's
 * default current colour). */
typedef struct {
    double pos[3];
    double normal[3];
    double color[4];
} scene_sample;

/* GL's defaults (scene-format.md's table). */
void scene_defaults(scene *sc);

#endif
