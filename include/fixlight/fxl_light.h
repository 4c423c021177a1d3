/*
 * fxl_light.h - the OpenGL 2.1 fixed-function lighting equation in Q16.16.
 *
 * Use in three steps:
 *   1. fxl_state: set it up with fxl_state_init() (OpenGL's defaults) and the
 *      setters below, which mirror glLight, glMaterial, glLightModel and
 *      glColorMaterial. Every setter validates its arguments: on an error it
 *      returns a negative fxl_status and changes nothing.
 *   2. fxl_compile(): turns a state into a fxl_program that holds only the
 *      work the scene needs (folded colour products, unit vectors, cosines,
 *      the path each light takes). Do it once per scene change.
 *   3. fxl_shade() / fxl_shade_batch(): light vertices with the program.
 *
 * All positions and directions are in eye space (after the modelview
 * transform; the eye is at the origin looking down -z). Nothing here
 * allocates memory or keeps global state: a state and a program are plain
 * structs the caller owns (static, stack or pool), and two programs can be
 * used from two threads at once.
 */
#ifndef FXL_LIGHT_H
#define FXL_LIGHT_H

#include <stddef.h>
#include <stdint.h>
#include "fxl_config.h"
#include "fxl_fixed.h"

/* ---- return codes ----------------------------------------------------- */
typedef enum {
    FXL_OK = 0,
    FXL_ERR_NULL = -1,  /* a pointer argument is NULL */
    FXL_ERR_INDEX = -2, /* light index >= FXL_MAX_LIGHTS */
    FXL_ERR_ENUM = -3,  /* unknown face, parameter name or mode */
    FXL_ERR_RANGE = -4  /* a value outside its GL range (see each setter) */
} fxl_status;

/* ---- values ------------------------------------------------------------ */
typedef struct { fxl_fixed r, g, b, a; } fxl_color;
typedef struct { fxl_fixed x, y, z; } fxl_vec3;
typedef struct { fxl_fixed x, y, z, w; } fxl_vec4;

/* ---- parameter names (the GL enum each stands for in comments) --------- */
typedef enum {
    FXL_FRONT = 1,         /* GL_FRONT */
    FXL_BACK = 2,          /* GL_BACK */
    FXL_FRONT_AND_BACK = 3 /* GL_FRONT_AND_BACK */
} fxl_face;

typedef enum {
    FXL_NONE = 0,                 /* fxl_color_material(): disable */
    FXL_AMBIENT = 1,              /* light, material, colour material */
    FXL_DIFFUSE = 2,              /* light, material, colour material */
    FXL_SPECULAR = 3,             /* light, material, colour material */
    FXL_EMISSION = 4,             /* material, colour material */
    FXL_AMBIENT_AND_DIFFUSE = 5,  /* material, colour material */
    FXL_SHININESS = 6,            /* material: 0..128 */
    FXL_POSITION = 7,             /* light: x y z w, eye space */
    FXL_SPOT_DIRECTION = 8,       /* light: x y z, eye space, any length */
    FXL_SPOT_EXPONENT = 9,        /* light: 0..128 */
    FXL_SPOT_CUTOFF = 10,         /* light: degrees, 0..90 or 180 */
    FXL_CONSTANT_ATTENUATION = 11,
    FXL_LINEAR_ATTENUATION = 12,
    FXL_QUADRATIC_ATTENUATION = 13,
    FXL_LIGHT_MODEL_AMBIENT = 14,       /* r g b a */
    FXL_LIGHT_MODEL_LOCAL_VIEWER = 15,  /* 0 or 1 */
    FXL_LIGHT_MODEL_TWO_SIDE = 16,      /* 0 or 1 */
    FXL_LIGHT_MODEL_COLOR_CONTROL = 17  /* FXL_SINGLE_COLOR / FXL_SEPARATE_SPECULAR_COLOR */
} fxl_pname;

#define FXL_SINGLE_COLOR 0
#define FXL_SEPARATE_SPECULAR_COLOR 1

/* ---- the lighting state ------------------------------------------------ */
/* Fields may be read directly; write them only through the setters, which
 * keep them valid. Every fxl_fixed is Q16.16. */
typedef struct {
    fxl_color ambient, diffuse, specular, emission; /* any value */
    fxl_fixed shininess;                            /* 0..128 */
} fxl_material;

typedef struct {
    uint8_t enabled;
    fxl_color ambient, diffuse, specular; /* any value */
    fxl_vec4 position;                    /* w = 0: directional, from (x,y,z) */
    fxl_vec3 spot_direction;
    fxl_fixed spot_exponent;              /* 0..128 */
    fxl_fixed spot_cutoff;                /* 0..90, or 180 = not a spot */
    fxl_fixed attenuation[3];             /* k0 k1 k2 >= 0, not all 0 */
} fxl_light;

typedef struct {
    fxl_color model_ambient;   /* a_cs */
    uint8_t local_viewer;      /* v_bs */
    uint8_t two_side;
    uint8_t separate_specular;
    uint8_t color_material;    /* FXL_NONE or the material colour it replaces */
    uint8_t color_material_face; /* fxl_face the vertex colour applies to */
    uint8_t normalize;         /* 1: normals are normalised (GL_NORMALIZE) */
    fxl_material material[2];  /* [0] front, [1] back */
    fxl_light light[FXL_MAX_LIGHTS];
} fxl_state;

/* Sets OpenGL's defaults: model ambient 0.2, infinite viewer, one-sided,
 * single colour, no colour material; materials ambient 0.2, diffuse 0.8,
 * specular 0, emission 0, shininess 0; all lights disabled, light 0 diffuse
 * and specular 1, others 0; position (0,0,1,0), spot direction (0,0,-1),
 * exponent 0, cutoff 180, attenuation (1,0,0). */
fxl_status fxl_state_init(fxl_state *st);

/* Enable (on != 0) or disable light `light`. glEnable(GL_LIGHTi). */
fxl_status fxl_light_enable(fxl_state *st, unsigned light, int on);

/* glLightfv: FXL_AMBIENT, FXL_DIFFUSE, FXL_SPECULAR (4 values),
 * FXL_POSITION (4), FXL_SPOT_DIRECTION (3), and every scalar name (1).
 * Errors: FXL_ERR_INDEX, FXL_ERR_ENUM, FXL_ERR_RANGE for an exponent outside
 * 0..128, a cutoff outside 0..90 and not 180, a negative attenuation
 * factor, or one that would leave all three factors zero. */
fxl_status fxl_lightv(fxl_state *st, unsigned light, fxl_pname pname,
                      const fxl_fixed *values);
/* glLightf for the scalar names (exponent, cutoff, attenuation factors). */
fxl_status fxl_lightf(fxl_state *st, unsigned light, fxl_pname pname,
                      fxl_fixed value);
/* All three attenuation factors at once (avoids the all-zero check failing
 * on an intermediate state when changing, say, (1,0,0) to (0,0,1)). */
fxl_status fxl_light_attenuation(fxl_state *st, unsigned light, fxl_fixed k0,
                                 fxl_fixed k1, fxl_fixed k2);

/* glMaterialfv: FXL_AMBIENT, FXL_DIFFUSE, FXL_SPECULAR, FXL_EMISSION,
 * FXL_AMBIENT_AND_DIFFUSE (4 values) or FXL_SHININESS (1, 0..128). */
fxl_status fxl_materialv(fxl_state *st, fxl_face face, fxl_pname pname,
                         const fxl_fixed *values);
fxl_status fxl_materialf(fxl_state *st, fxl_face face, fxl_pname pname,
                         fxl_fixed value);

/* glLightModelfv(GL_LIGHT_MODEL_AMBIENT) with 4 values. */
fxl_status fxl_light_modelv(fxl_state *st, fxl_pname pname,
                            const fxl_fixed *values);
/* glLightModeli: FXL_LIGHT_MODEL_LOCAL_VIEWER and FXL_LIGHT_MODEL_TWO_SIDE
 * take 0 or 1; FXL_LIGHT_MODEL_COLOR_CONTROL takes FXL_SINGLE_COLOR or
 * FXL_SEPARATE_SPECULAR_COLOR. Other values: FXL_ERR_RANGE. */
fxl_status fxl_light_modeli(fxl_state *st, fxl_pname pname, int value);

/* glEnable/glDisable(GL_NORMALIZE). On (fxl_state_init's default, unlike
 * GL's) every normal is normalised, so any length works. Off: normals must
 * already be unit length and are used as given, saving the normalisation
 * (about a quarter of a one-light vertex); their Q16.16 rounding then costs
 * up to ~0.25/255 at shininess 128. `on` other than 0 or 1: FXL_ERR_RANGE. */
fxl_status fxl_normalize_enable(fxl_state *st, int on);

/* glColorMaterial(face, mode) + glEnable(GL_COLOR_MATERIAL): the vertex
 * colour passed to fxl_shade() stands in for that material colour of that
 * face. mode FXL_NONE disables colour material (glDisable). */
fxl_status fxl_color_material(fxl_state *st, fxl_face face, fxl_pname mode);

/* ---- the compiled program ---------------------------------------------- */
/* Internal layout, subject to change: read nothing from it. Its size is
 * sizeof(fxl_program); README ("Memory") gives it per target. */
typedef struct {
    uint16_t flags;        /* path bits: which terms and steps this light needs */
    int32_t dir[3];        /* unit direction to a directional light, Q2.30 */
    int64_t pos[3];        /* position of a positional light, Q32.32 */
    int32_t half[3];       /* constant unit half vector, Q2.30 */
    int32_t spot_dir[3];   /* unit spot direction, Q2.30 */
    int32_t spot_cos;      /* cos(cutoff), Q2.30 */
    fxl_fixed spot_exp;    /* Q16.16 */
    fxl_fixed att[3];      /* k0 k1 k2, Q16.16 */
    int32_t col[2][3][3];  /* [face][ambient,diffuse,specular][r,g,b]:
                              colour products in the program's mantissa
                              scale (2^-mant_bits), |col| < 2^28 */
} fxl_program_light;

typedef struct {
    uint16_t flags;          /* scene-wide path bits */
    uint8_t nlights;
    uint8_t ngroups;         /* accumulator groups a vertex needs (1..4) */
    int8_t acc_frac;         /* fraction bits of the 64-bit accumulators */
    int8_t mant_bits;        /* fraction bits of the colour mantissas */
    uint8_t route[2][3];     /* per face and term: which accumulator */
    fxl_fixed shininess[2];  /* Q16.16 per face */
    fxl_fixed alpha[2];      /* lit alpha per face, Q16.16 in [0, 1] */
    int64_t base[2][3];      /* e_cm + a_cm*a_cs per face, accumulator scale */
    int32_t base32[3];       /* the front one at 2^(mant_bits - 2), for the
                                32-bit accumulators of one-sided scenes */
    int64_t cm_base[2][3];   /* a_cs when the vertex colour is the ambient */
    fxl_program_light light[FXL_MAX_LIGHTS];
} fxl_program;

/* Compiles a state. Errors: FXL_ERR_NULL. Never fails otherwise: every
 * valid state compiles. Colour products beyond +-32767 saturate. */
fxl_status fxl_compile(const fxl_state *st, fxl_program *prog);

/* Nonzero when fxl_shade() reads the vertex position (a positional light,
 * or a local viewer); otherwise `position` may be NULL. */
int fxl_program_needs_position(const fxl_program *prog);

/* Lights one vertex.
 *   position  eye-space vertex position, Q16.16 (NULL allowed when
 *             fxl_program_needs_position() is 0)
 *   normal    eye-space normal, Q16.16, any length (normalised inside, as
 *             with GL_NORMALIZE); a zero normal gives no diffuse and no
 *             specular light
 *   vcolor    vertex colour for colour material (NULL: 1,1,1,1); ignored
 *             without colour material
 *   front     lit front colour, Q16.16, each channel in [0, 1]
 *   back      lit back colour (two-sided lighting); may be NULL. Without
 *             two-sided lighting it gets the front colour.
 * With separate specular the colours are clamp(clamp(primary) +
 * clamp(secondary)), what an untextured fragment shows.
 * Errors: FXL_ERR_NULL (prog, normal or front NULL, or position NULL when
 * needed). */
fxl_status fxl_shade(const fxl_program *prog, const fxl_vec3 *position,
                     const fxl_vec3 *normal, const fxl_color *vcolor,
                     fxl_color *front, fxl_color *back);

/* Lights `count` vertices: arrays as in fxl_shade(), element i of each. */
fxl_status fxl_shade_batch(const fxl_program *prog, size_t count,
                           const fxl_vec3 *positions, const fxl_vec3 *normals,
                           const fxl_color *vcolors, fxl_color *front,
                           fxl_color *back);

#endif /* FXL_LIGHT_H */
