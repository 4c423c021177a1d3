/*
 * scene.h - a scene file as the host reads it: the GL lighting state in
 * double precision, exactly as written in the file (with GL's defaults for
 * what the file leaves out). Host code only; the library never sees this.
 *
 * Contract: docs/scene-format.md (the scene format is a contract: a file
 * that parses today parses the same way tomorrow).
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

/* ---- render statements (docs/render-scene.md); `eval` ignores them ---- */

enum { /* scene_render.mesh */
    SCENE_MESH_SPHERE = 0,
    SCENE_MESH_HEMISPHERE = 1, /* open half sphere, y >= 0 */
    SCENE_MESH_TORUS = 2,
    SCENE_MESH_CUBE = 3,
    SCENE_MESH_PLANE = 4,
    SCENE_MESH_WAVE = 5,       /* open wavy sheet */
    SCENE_MESH_OBJ = 6
};

enum { /* scene_render.colors: per-vertex colours (used by color_material) */
    SCENE_COLORS_NONE = 0,     /* the OBJ file's vertex colours, if any */
    SCENE_COLORS_NORMAL = 1,   /* 0.5 + 0.5 * object-space normal */
    SCENE_COLORS_GRADIENT = 2  /* colour_a .. colour_b along an axis */
};

enum { SCENE_SHADE_FLAT = 0, SCENE_SHADE_GOURAUD = 1, SCENE_SHADE_PIXEL = 2 };
/* `vertices frame|band`: fxl_raster_config.vertices */
enum { SCENE_VERTICES_FRAME = 0, SCENE_VERTICES_BAND = 1 };
enum { /* scene_render.pixel_format: the fxl_pixel_format values */
    SCENE_PIXEL_RGB888 = 0, SCENE_PIXEL_RGB565 = 1, SCENE_PIXEL_RGB565_SWAP = 2,
    SCENE_PIXEL_GRAY4 = 3, SCENE_PIXEL_MONO1 = 4
};

#define SCENE_PATH_LEN 1024
#define SCENE_MESH_PARAMS 4

typedef struct {
    int mesh;                          /* SCENE_MESH_*; default sphere */
    double mesh_param[SCENE_MESH_PARAMS]; /* per kind, defaults filled in */
    char obj_path[SCENE_PATH_LEN];     /* OBJ: as resolved against the
                                          scene file's directory */
    char mesh_where[SCENE_PATH_LEN + 32]; /* "FILE:LINE" of the mesh
                                             statement, for OBJ messages */
    int colors;                        /* SCENE_COLORS_* */
    int color_axis;                    /* gradient: 0 x, 1 y, 2 z */
    double color_a[4], color_b[4];
    double model[16];                  /* object -> world, row-major
                                          m[4 * row + col] */
    double eye[3], target[3], up[3];   /* look-at camera */
    double fovy, znear, zfar;          /* perspective: degrees, distances */
    int width, height;                 /* image size */
    double background[3];
    int shading;                       /* SCENE_SHADE_* */
    int pixel_format;                  /* SCENE_PIXEL_* */
    int dither;
    int band_height;                   /* lines; clamped to the height */
    int cull;
    int vertices;                      /* SCENE_VERTICES_* */
    int vertex_cache;                  /* entries, 0..65536 (0: none) */
} scene_render;

/* ---- several objects (docs/render-scene.md: `object`) ---------------- */

#define SCENE_MAX_OBJECTS 16

/* The statements one object has of its own (mesh, mesh_colors, model_*,
 * material, color_material): the fields of scene_render and scene that an
 * `object` statement starts anew. */
typedef struct {
    int mesh;
    double mesh_param[SCENE_MESH_PARAMS];
    char obj_path[SCENE_PATH_LEN];
    char mesh_where[SCENE_PATH_LEN + 32];
    int colors, color_axis;
    double color_a[4], color_b[4];
    double model[16];
    scene_material material[2];
    int color_material, color_material_face;
} scene_object;

typedef struct {
    double model_ambient[4];
    int local_viewer;
    int two_side;
    int separate_specular;
    int color_material;      /* SCENE_CM_* */
    int color_material_face; /* 1 front, 2 back, 3 both (fxl_face values) */
    scene_material material[2]; /* [0] front, [1] back */
    scene_light light[SCENE_MAX_LIGHTS];
    scene_render render;
    /* The objects, 1..SCENE_MAX_OBJECTS (a file without `object` has one).
     * The fields above (render.mesh..., material, color_material) hold
     * object[0] too, so a program that draws one object (eval, mesh,
     * compile, the OSMesa oracle) sees the first. scene_object_scene()
     * gives the scene as object k sees it. */
    int object_count;
    scene_object object[SCENE_MAX_OBJECTS];
} scene;

/* One line of a samples file: X Y Z NX NY NZ [R G B A]. The colour is the
 * vertex colour for colour material; when absent it is 1 1 1 1 (GL's
 * default current colour). */
typedef struct {
    double pos[3];
    double normal[3];
    double color[4];
} scene_sample;

/* GL's defaults (scene-format.md's table), and the render defaults
 * (docs/render-scene.md). */
void scene_defaults(scene *sc);

/* The object fields of sc (render.mesh..., material...) into *o. */
void scene_object_get(const scene *sc, scene_object *o);

/* *o into the object fields of sc. */
void scene_object_put(scene *sc, const scene_object *o);

/* *out = sc with object k's fields in place of the first object's: what a
 * one-object consumer (mesh_from_scene, scene_to_fxl, render_model_matrix)
 * takes for object k. k < sc->object_count. */
void scene_object_scene(const scene *sc, int k, scene *out);

/* The default parameters of mesh kind `kind` (SCENE_MESH_*). */
void scene_mesh_defaults(int kind, double param[SCENE_MESH_PARAMS]);

#endif
