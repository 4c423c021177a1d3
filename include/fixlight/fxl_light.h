/**
 * @file fxl_light.h
 * @brief The OpenGL 2.1 fixed-function lighting equation in Q16.16: state,
 * setters, compile, shade.
 *
 * Use in three steps:
 *   1. fxl_state: set it up with fxl_state_init() (OpenGL's defaults) and the
 *      setters below, which mirror glLight, glMaterial, glLightModel and
 *      glColorMaterial. Every setter validates its arguments: on an error it
 *      returns a negative fxl_status and changes nothing. Every boolean
 *      argument (fxl_light_enable, fxl_normalize_enable, the local viewer
 *      and two-side of fxl_light_modeli) is 0 or 1 exactly; any other int
 *      is FXL_ERR_RANGE.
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

#ifdef __cplusplus
extern "C" {
#endif

/* ---- return codes ----------------------------------------------------- */
/** Result of every function that can fail: #FXL_OK (0) or a negative error.
 * A setter that fails has changed nothing. The lighting setters check in
 * the order NULL, index, enum, range and return the first failure. */
typedef enum {
    FXL_OK = 0,         /**< success */
    FXL_ERR_NULL = -1,  /**< a pointer argument is NULL */
    FXL_ERR_INDEX = -2, /**< light index >= FXL_MAX_LIGHTS */
    FXL_ERR_ENUM = -3,  /**< unknown face, parameter name or mode */
    FXL_ERR_RANGE = -4, /**< a value outside its GL range (see each setter) */
    FXL_ERR_PROGRAM = -5 /**< a fxl_program not made by this build's
                              fxl_compile(): zeroed or garbage memory, or
                              compiled by a library built with other
                              options (FXL_MAX_LIGHTS, FXL_MUL64, ...) */
} fxl_status;

/* ---- values ------------------------------------------------------------ */
/** An RGBA colour, Q16.16 per channel. As input (material, light, model
 * ambient, vertex colour) any value is allowed, negative or above 1, as in
 * GL; a lit colour has every channel in [0, 1]. */
typedef struct { /** Red, green, blue and alpha, Q16.16. */ /**@{*/ fxl_fixed r, g, b, a; /**@}*/ } fxl_color;
/** A 3-vector, Q16.16 per component: an eye-space position, normal or
 * direction. */
typedef struct { /** Components, Q16.16. */ /**@{*/ fxl_fixed x, y, z; /**@}*/ } fxl_vec3;
/** A homogeneous 4-vector, Q16.16 per component (a light position: w = 0
 * directional, w != 0 positional at (x/w, y/w, z/w)). */
typedef struct { /** Components, Q16.16. */ /**@{*/ fxl_fixed x, y, z, w; /**@}*/ } fxl_vec4;

/* ---- parameter names (the GL enum each stands for in comments) --------- */
/** Which material a setter changes (glMaterial's face). A bit set: bit 0
 * front, bit 1 back. */
typedef enum {
    FXL_FRONT = 1,         /**< GL_FRONT: the material of front faces */
    FXL_BACK = 2,          /**< GL_BACK: the material of back faces (used
                                with two-sided lighting) */
    FXL_FRONT_AND_BACK = 3 /**< GL_FRONT_AND_BACK: both */
} fxl_face;

/** Parameter names of the setters, each standing for the GL enum of the
 * same name without `FXL_` (GL_AMBIENT, ...). The comment of each says which
 * setters take it and its values. */
typedef enum {
    FXL_NONE = 0,                 /**< fxl_color_material(): disable */
    FXL_AMBIENT = 1,              /**< light a_cli, material a_cm, colour material (4 values) */
    FXL_DIFFUSE = 2,              /**< light d_cli, material d_cm, colour material (4 values) */
    FXL_SPECULAR = 3,             /**< light s_cli, material s_cm, colour material (4 values) */
    FXL_EMISSION = 4,             /**< material e_cm, colour material (4 values) */
    FXL_AMBIENT_AND_DIFFUSE = 5,  /**< material a_cm and d_cm at once, colour material */
    FXL_SHININESS = 6,            /**< material s_rm: 0..128 */
    FXL_POSITION = 7,             /**< light P_pli: x y z w, eye space */
    FXL_SPOT_DIRECTION = 8,       /**< light s_dli: x y z, eye space, any length */
    FXL_SPOT_EXPONENT = 9,        /**< light s_rli: 0..128 */
    FXL_SPOT_CUTOFF = 10,         /**< light c_rli: degrees, 0..90 or 180 */
    FXL_CONSTANT_ATTENUATION = 11, /**< light k_0i: >= 0 (default 1) */
    FXL_LINEAR_ATTENUATION = 12,   /**< light k_1i: >= 0 (default 0) */
    FXL_QUADRATIC_ATTENUATION = 13, /**< light k_2i: >= 0 (default 0) */
    FXL_LIGHT_MODEL_AMBIENT = 14,       /**< a_cs: r g b a */
    FXL_LIGHT_MODEL_LOCAL_VIEWER = 15,  /**< v_bs: 0 or 1 */
    FXL_LIGHT_MODEL_TWO_SIDE = 16,      /**< 0 or 1 */
    FXL_LIGHT_MODEL_COLOR_CONTROL = 17  /**< FXL_SINGLE_COLOR / FXL_SEPARATE_SPECULAR_COLOR */
} fxl_pname;

/** FXL_LIGHT_MODEL_COLOR_CONTROL value (GL_SINGLE_COLOR, the default): the
 * specular terms are part of the one lit colour. */
#define FXL_SINGLE_COLOR 0
/** FXL_LIGHT_MODEL_COLOR_CONTROL value (GL_SEPARATE_SPECULAR_COLOR): the
 * specular terms form a secondary colour, clamped on its own and added to
 * the clamped primary. */
#define FXL_SEPARATE_SPECULAR_COLOR 1

/* ---- the lighting state ------------------------------------------------ */
/* Fields may be read directly; write them only through the setters, which
 * keep them valid. Every fxl_fixed is Q16.16. */
/** One face's material (glMaterial). Defaults: ambient 0.2 0.2 0.2 1,
 * diffuse 0.8 0.8 0.8 1, specular 0 0 0 1, emission 0 0 0 1, shininess 0. */
typedef struct {
    /** Ambient a_cm, diffuse d_cm (its alpha is the lit alpha), specular
     * s_cm and emission e_cm colours, Q16.16, any value. */
    /**@{*/
    fxl_color ambient, diffuse, specular, emission; /* any value */
    /**@}*/
    fxl_fixed shininess;                            /**< s_rm, Q16.16, 0..128 */
} fxl_material;

/** One light (glLight). Defaults: disabled; ambient 0 0 0 1; diffuse and
 * specular 1 1 1 1 for light 0, 0 0 0 1 for the others; position 0 0 1 0;
 * spot direction 0 0 -1; exponent 0; cutoff 180; attenuation 1 0 0. */
typedef struct {
    uint8_t enabled;                      /**< 1: lit with (glEnable(GL_LIGHTi)), 0: ignored */
    /** Ambient a_cli, diffuse d_cli and specular s_cli colours, Q16.16,
     * any value. */
    /**@{*/
    fxl_color ambient, diffuse, specular; /* any value */
    /**@}*/
    fxl_vec4 position;                    /**< P_pli, eye space, Q16.16. w = 0: directional, from (x,y,z) */
    fxl_vec3 spot_direction;              /**< s_dli, eye space, Q16.16, any length (normalised at compile) */
    fxl_fixed spot_exponent;              /**< s_rli, Q16.16, 0..128 */
    fxl_fixed spot_cutoff;                /**< c_rli, Q16.16 degrees, 0..90, or 180 = not a spot */
    fxl_fixed attenuation[3];             /**< k0 k1 k2, Q16.16, >= 0, not all 0 */
} fxl_light;

/** The whole lighting state of a scene, set up with fxl_state_init() and the
 * setters, then compiled with fxl_compile(). About 1 KiB; needed only while
 * setting up. */
typedef struct {
    fxl_color model_ambient;   /**< a_cs (GL_LIGHT_MODEL_AMBIENT), Q16.16, default 0.2 0.2 0.2 1 */
    uint8_t local_viewer;      /**< v_bs (GL_LIGHT_MODEL_LOCAL_VIEWER): 0 infinite viewer (default), 1 local */
    uint8_t two_side;          /**< GL_LIGHT_MODEL_TWO_SIDE: 0 (default) or 1 */
    uint8_t separate_specular; /**< GL_LIGHT_MODEL_COLOR_CONTROL: FXL_SINGLE_COLOR (default) or FXL_SEPARATE_SPECULAR_COLOR */
    uint8_t color_material;    /**< FXL_NONE or the material colour it replaces */
    uint8_t color_material_face; /**< fxl_face the vertex colour applies to */
    uint8_t normalize;         /**< 1: normals are normalised (GL_NORMALIZE) */
    fxl_material material[2];  /**< [0] front, [1] back */
    fxl_light light[FXL_MAX_LIGHTS]; /**< the light slots, index 0..FXL_MAX_LIGHTS-1 */
} fxl_state;

/** Sets OpenGL's defaults: model ambient 0.2, infinite viewer, one-sided,
 * single colour, no colour material; materials ambient 0.2, diffuse 0.8,
 * specular 0, emission 0, shininess 0; all lights disabled, light 0 diffuse
 * and specular 1, others 0; position (0,0,1,0), spot direction (0,0,-1),
 * exponent 0, cutoff 180, attenuation (1,0,0). Alphas are 1. Normalisation
 * is on (unlike GL's default, see fxl_normalize_enable()).
 * @param st the state to initialise (any previous content is overwritten)
 * @return #FXL_OK, or #FXL_ERR_NULL if st is NULL */
fxl_status fxl_state_init(fxl_state *st);

/** Enable (on = 1) or disable (on = 0) light `light`. glEnable(GL_LIGHTi) /
 * glDisable(GL_LIGHTi). A disabled light keeps its parameters. `on` other
 * than 0 or 1: FXL_ERR_RANGE, as for every boolean setter.
 * @param st    the state
 * @param light light index, 0..FXL_MAX_LIGHTS-1
 * @param on    1: enable; 0: disable
 * @return #FXL_OK, #FXL_ERR_NULL, #FXL_ERR_INDEX, #FXL_ERR_RANGE */
fxl_status fxl_light_enable(fxl_state *st, unsigned light, int on);

/** glLightfv: FXL_AMBIENT, FXL_DIFFUSE, FXL_SPECULAR (4 values),
 * FXL_POSITION (4), FXL_SPOT_DIRECTION (3), and every scalar name (1).
 * Errors: FXL_ERR_INDEX, FXL_ERR_ENUM, FXL_ERR_RANGE for an exponent outside
 * 0..128, a cutoff outside 0..90 and not 180, a negative attenuation
 * factor, or one that would leave all three factors zero.
 *
 * Colours, positions and directions are not range-checked (any Q16.16
 * value). At fxl_compile() a positional light's x/w, y/w, z/w are taken in
 * Q32.32 and saturate to +-32768 (only a tiny w can get there); a zero spot
 * direction makes the cone test see a cosine of 0.
 * @param st     the state
 * @param light  light index, 0..FXL_MAX_LIGHTS-1
 * @param pname  FXL_AMBIENT, FXL_DIFFUSE, FXL_SPECULAR, FXL_POSITION,
 *               FXL_SPOT_DIRECTION, FXL_SPOT_EXPONENT, FXL_SPOT_CUTOFF,
 *               FXL_CONSTANT_ATTENUATION, FXL_LINEAR_ATTENUATION or
 *               FXL_QUADRATIC_ATTENUATION
 * @param values 4, 3 or 1 Q16.16 values as pname needs (colours r g b a;
 *               position x y z w, eye space; direction x y z; exponent
 *               0..128; cutoff degrees 0..90 or 180; factor >= 0)
 * @return #FXL_OK, #FXL_ERR_NULL (st or values), #FXL_ERR_INDEX,
 *         #FXL_ERR_ENUM (a name that is not a light parameter),
 *         #FXL_ERR_RANGE */
fxl_status fxl_lightv(fxl_state *st, unsigned light, fxl_pname pname,
                      const fxl_fixed *values);
/** glLightf for the scalar names (exponent, cutoff, attenuation factors).
 * @param st    the state
 * @param light light index, 0..FXL_MAX_LIGHTS-1
 * @param pname FXL_SPOT_EXPONENT, FXL_SPOT_CUTOFF, FXL_CONSTANT_ATTENUATION,
 *              FXL_LINEAR_ATTENUATION or FXL_QUADRATIC_ATTENUATION
 * @param value Q16.16: exponent 0..128, cutoff in degrees 0..90 or 180,
 *              attenuation factor >= 0 (the three not all 0)
 * @return #FXL_OK, #FXL_ERR_NULL, #FXL_ERR_INDEX, #FXL_ERR_ENUM (any other
 *         name, the colour and vector names included), #FXL_ERR_RANGE */
fxl_status fxl_lightf(fxl_state *st, unsigned light, fxl_pname pname,
                      fxl_fixed value);
/** All three attenuation factors at once (avoids the all-zero check failing
 * on an intermediate state when changing, say, (1,0,0) to (0,0,1)).
 * att = 1 / (k0 + k1 d + k2 d^2) for a positional light at distance d;
 * directional lights are never attenuated.
 * @param st    the state
 * @param light light index, 0..FXL_MAX_LIGHTS-1
 * @param k0    constant factor, Q16.16, >= 0 (GL_CONSTANT_ATTENUATION)
 * @param k1    linear factor, Q16.16, >= 0 (GL_LINEAR_ATTENUATION)
 * @param k2    quadratic factor, Q16.16, >= 0 (GL_QUADRATIC_ATTENUATION)
 * @return #FXL_OK, #FXL_ERR_NULL, #FXL_ERR_INDEX, #FXL_ERR_RANGE (a negative
 *         factor, or all three 0) */
fxl_status fxl_light_attenuation(fxl_state *st, unsigned light, fxl_fixed k0,
                                 fxl_fixed k1, fxl_fixed k2);

/** glMaterialfv: FXL_AMBIENT, FXL_DIFFUSE, FXL_SPECULAR, FXL_EMISSION,
 * FXL_AMBIENT_AND_DIFFUSE (4 values) or FXL_SHININESS (1, 0..128).
 * Colours are not range-checked; the diffuse alpha is the lit alpha
 * (clamped to [0, 1]).
 * @param st     the state
 * @param face   FXL_FRONT, FXL_BACK or FXL_FRONT_AND_BACK
 * @param pname  FXL_AMBIENT, FXL_DIFFUSE, FXL_SPECULAR, FXL_EMISSION,
 *               FXL_AMBIENT_AND_DIFFUSE or FXL_SHININESS
 * @param values 4 Q16.16 values r g b a, or 1 (shininess 0..128)
 * @return #FXL_OK, #FXL_ERR_NULL (st or values), #FXL_ERR_ENUM (face or
 *         name), #FXL_ERR_RANGE (shininess) */
fxl_status fxl_materialv(fxl_state *st, fxl_face face, fxl_pname pname,
                         const fxl_fixed *values);
/** glMaterialf: the shininess s_rm.
 * @param st    the state
 * @param face  FXL_FRONT, FXL_BACK or FXL_FRONT_AND_BACK
 * @param pname FXL_SHININESS (any other name: #FXL_ERR_ENUM)
 * @param value shininess, Q16.16, 0..128, need not be an integer
 * @return #FXL_OK, #FXL_ERR_NULL, #FXL_ERR_ENUM, #FXL_ERR_RANGE */
fxl_status fxl_materialf(fxl_state *st, fxl_face face, fxl_pname pname,
                         fxl_fixed value);

/** glLightModelfv(GL_LIGHT_MODEL_AMBIENT) with 4 values: the global ambient
 * colour a_cs, which adds a_cm * a_cs to every vertex.
 * @param st     the state
 * @param pname  FXL_LIGHT_MODEL_AMBIENT (any other: #FXL_ERR_ENUM; use
 *               fxl_light_modeli() for the integer ones)
 * @param values r g b a, Q16.16, any value
 * @return #FXL_OK, #FXL_ERR_NULL (st or values), #FXL_ERR_ENUM */
fxl_status fxl_light_modelv(fxl_state *st, fxl_pname pname,
                            const fxl_fixed *values);
/** glLightModeli: FXL_LIGHT_MODEL_LOCAL_VIEWER and FXL_LIGHT_MODEL_TWO_SIDE
 * take 0 or 1 (not any nonzero value, unlike GL's glLightModeli);
 * FXL_LIGHT_MODEL_COLOR_CONTROL takes FXL_SINGLE_COLOR or
 * FXL_SEPARATE_SPECULAR_COLOR. Other values: FXL_ERR_RANGE.
 * @param st    the state
 * @param pname FXL_LIGHT_MODEL_LOCAL_VIEWER, FXL_LIGHT_MODEL_TWO_SIDE or
 *              FXL_LIGHT_MODEL_COLOR_CONTROL
 * @param value 0 or 1 (a plain int, not Q16.16)
 * @return #FXL_OK, #FXL_ERR_NULL, #FXL_ERR_ENUM, #FXL_ERR_RANGE */
fxl_status fxl_light_modeli(fxl_state *st, fxl_pname pname, int value);

/** glEnable/glDisable(GL_NORMALIZE). On (fxl_state_init's default, unlike
 * GL's) every normal is normalised, so any length works. Off: normals must
 * already be unit length and are used as given, saving the normalisation
 * (about a quarter of a one-light vertex); their Q16.16 rounding then costs
 * up to ~0.25/255 at shininess 128. `on` other than 0 or 1: FXL_ERR_RANGE.
 * With normalisation off, each normal component is saturated to [-1, 1].
 * @param st the state
 * @param on 1: normalise (default), 0: normals are unit already
 * @return #FXL_OK, #FXL_ERR_NULL, #FXL_ERR_RANGE */
fxl_status fxl_normalize_enable(fxl_state *st, int on);

/** glColorMaterial(face, mode) + glEnable(GL_COLOR_MATERIAL): the vertex
 * colour passed to fxl_shade() stands in for that material colour of that
 * face. mode FXL_NONE disables colour material (glDisable).
 * @param st   the state
 * @param face FXL_FRONT, FXL_BACK or FXL_FRONT_AND_BACK
 * @param mode FXL_NONE, FXL_AMBIENT, FXL_DIFFUSE, FXL_SPECULAR,
 *             FXL_EMISSION or FXL_AMBIENT_AND_DIFFUSE (GL's default mode)
 * @return #FXL_OK, #FXL_ERR_NULL, #FXL_ERR_ENUM (face or mode) */
fxl_status fxl_color_material(fxl_state *st, fxl_face face, fxl_pname mode);

/* ---- the compiled program ---------------------------------------------- */
/* The layout of fxl_program (what fxl_compile() writes and fxl_shade()
 * reads) is private: it is in fxl_light_private.h, included here only so
 * that a firmware can allocate a program statically (sizeof(fxl_program)),
 * copy it, or keep `host_sim compile`'s output in flash. Read nothing from
 * it; it changes between versions. */
#include "fxl_light_private.h"

/** Compiles a state. Errors: FXL_ERR_NULL. Never fails otherwise: every
 * valid state compiles. Colour products beyond +-32767 saturate.
 *
 * Folded here, once: every material x light colour product (exact 64-bit
 * products, then one mantissa scale shared by the whole program), e_cm +
 * a_cm * a_cs, a constant attenuation 1/k0, unit light and spot directions
 * (Q2.30), constant half vectors, cos(cutoff); a directional spot's factor
 * is constant too. Lights that cannot contribute (disabled, all colour
 * products zero, a directional spot pointing away) are dropped. Also
 * saturated: a positional light's x/w (to +-32768). The state is not
 * changed and is no longer needed afterwards.
 * @param st   a state, as fxl_state_init() and the setters leave it
 * @param prog the program to write (overwritten entirely)
 * @return #FXL_OK, or #FXL_ERR_NULL (st or prog NULL) */
fxl_status fxl_compile(const fxl_state *st, fxl_program *prog);

/** Nonzero when fxl_shade() reads the vertex position (a positional light,
 * or a local viewer); otherwise `position` may be NULL.
 * @param prog a compiled program (NULL, or one fxl_shade() refuses with
 *             #FXL_ERR_PROGRAM, gives 0)
 * @return 1 if positions are needed, else 0 */
int fxl_program_needs_position(const fxl_program *prog);

/** Lights one vertex.
 * @param prog      a program made by fxl_compile() of this build (checked:
 *                  its mark and its light count, #FXL_ERR_PROGRAM)
 * @param position  eye-space vertex position, Q16.16 (NULL allowed when
 *                  fxl_program_needs_position() is 0)
 * @param normal    eye-space normal, Q16.16, any length (normalised inside,
 *                  as with GL_NORMALIZE, unless fxl_normalize_enable(st, 0)
 *                  was set: then unit length, components saturated to
 *                  [-1, 1]); a zero normal gives no diffuse and no
 *                  specular light
 * @param vcolor    vertex colour for colour material, Q16.16, any value
 *                  (NULL: 1,1,1,1); ignored without colour material
 * @param front     out: lit front colour, Q16.16, each channel in [0, 1]
 * @param back      out: lit back colour (two-sided lighting); may be NULL.
 *                  Without two-sided lighting it gets the front colour.
 *
 * With separate specular the colours are clamp(clamp(primary) +
 * clamp(secondary)), what an untextured fragment shows. Nothing wraps: the
 * per-light sums saturate far above 1 (a light with attenuation above 1
 * near it, or infinite attenuation at d = 0 with k0 = 0) and every channel
 * is then clamped to [0, 1], as GL clamps. Alpha is the diffuse material's
 * (or vertex colour's, with colour material on the diffuse) alpha,
 * clamped to [0, 1].
 * @return #FXL_OK; #FXL_ERR_NULL (prog, normal or front NULL);
 *         #FXL_ERR_PROGRAM (prog not made by this build's fxl_compile());
 *         #FXL_ERR_NULL (position NULL when needed), checked in that
 *         order; nothing is written on an error. */
fxl_status fxl_shade(const fxl_program *prog, const fxl_vec3 *position,
                     const fxl_vec3 *normal, const fxl_color *vcolor,
                     fxl_color *front, fxl_color *back);

/** Lights `count` vertices: arrays as in fxl_shade(), element i of each.
 * Gives the same bits as count calls of fxl_shade(). The program is
 * checked once per call, not per vertex.
 * @param prog      a program made by fxl_compile() of this build
 * @param count     number of vertices (0 is allowed: nothing is done)
 * @param positions count eye-space positions, Q16.16 (NULL allowed when
 *                  fxl_program_needs_position() is 0)
 * @param normals   count eye-space normals, Q16.16
 * @param vcolors   count vertex colours for colour material, or NULL
 * @param front     out: count lit front colours, Q16.16 in [0, 1]
 * @param back      out: count lit back colours, or NULL
 * @return #FXL_OK, or the first error as in fxl_shade(): #FXL_ERR_NULL
 *         (prog, normals or front NULL), #FXL_ERR_PROGRAM, #FXL_ERR_NULL
 *         (positions NULL when needed); nothing is written on an error,
 *         also with count 0 */
fxl_status fxl_shade_batch(const fxl_program *prog, size_t count,
                           const fxl_vec3 *positions, const fxl_vec3 *normals,
                           const fxl_color *vcolors, fxl_color *front,
                           fxl_color *back);

/* ---- paying only for the kernels a firmware uses ------------------------ */
/* fxl_compile() picks, from what the scene has, one of five shading
 * kernels and records it in the program; fxl_shade_batch() dispatches to
 * it, so it (and fxl_shade()) links all five. A firmware whose programs are
 * all const data from `host_sim compile` can link only the kernels they
 * name instead: `host_sim compile` writes, next to NAME_program,
 *
 *     const fxl_shade_batch_fn NAME_shade_batch = fxl_shade_batch_<kernel>;
 *
 * and the firmware calls NAME_shade_batch(&NAME_program, ...) where it
 * would call fxl_shade_batch(&NAME_program, ...). Built with
 * -ffunction-sections -fdata-sections and linked with -Wl,--gc-sections,
 * the image then holds that kernel and what it calls, not the others (nor
 * fxl_compile or the state setters, if it calls neither). Each entry takes
 * fxl_shade_batch()'s arguments, makes its checks, and gives its bits; it
 * also refuses (#FXL_ERR_PROGRAM) a program that names another kernel,
 * except fxl_shade_batch_general(), which lights any program (the general
 * kernel computes what every specialised one does, only slower). The
 * kernels:
 *   general   any scene (two-sided, colour material, separate specular, ...)
 *   dir       one-sided, directional lights, infinite viewer, no specular
 *   dir_spec  ... with specular
 *   point     one-sided, no light with attenuation or a spot cone
 *   att_spot  one-sided, some light with attenuation or a spot cone
 * (one-sided also means colour products below 64, no colour material and
 * no separate specular; other scenes get the general kernel.) att_spot
 * also links the general kernel's per-vertex path, for vertices where a
 * light's attenuation exceeds 1 (k0 < 1 near the light); the renderer
 * (fxl_raster_draw) calls fxl_shade, hence all five. `make size` lists the
 * fixlight flash of a firmware per scene kind. */

/** The type of fxl_shade_batch() and of each kernel's entry. */
typedef fxl_status (*fxl_shade_batch_fn)(const fxl_program *prog, size_t count,
                                         const fxl_vec3 *positions,
                                         const fxl_vec3 *normals,
                                         const fxl_color *vcolors, fxl_color *front,
                                         fxl_color *back);

/** fxl_shade_batch() through the general kernel only: any program.
 * @param prog      the program (see fxl_shade_batch())
 * @param count     number of vertices
 * @param positions count eye-space positions, Q16.16 (as fxl_shade_batch())
 * @param normals   count eye-space normals, Q16.16
 * @param vcolors   count vertex colours for colour material, or NULL
 * @param front     out: count lit front colours
 * @param back      out: count lit back colours, or NULL
 * @return as fxl_shade_batch(), and #FXL_ERR_PROGRAM for a program that is not one */
fxl_status fxl_shade_batch_general(const fxl_program *prog, size_t count,
                                   const fxl_vec3 *positions, const fxl_vec3 *normals,
                                   const fxl_color *vcolors, fxl_color *front,
                                   fxl_color *back);
/** fxl_shade_batch() for a program whose kernel is `dir` (else #FXL_ERR_PROGRAM).
 * @param prog      the program (see fxl_shade_batch())
 * @param count     number of vertices
 * @param positions count eye-space positions, Q16.16 (as fxl_shade_batch())
 * @param normals   count eye-space normals, Q16.16
 * @param vcolors   count vertex colours for colour material, or NULL
 * @param front     out: count lit front colours
 * @param back      out: count lit back colours, or NULL
 * @return as fxl_shade_batch(), and #FXL_ERR_PROGRAM for one of another kernel */
fxl_status fxl_shade_batch_dir(const fxl_program *prog, size_t count,
                               const fxl_vec3 *positions, const fxl_vec3 *normals,
                               const fxl_color *vcolors, fxl_color *front, fxl_color *back);
/** fxl_shade_batch() for a program whose kernel is `dir_spec` (else #FXL_ERR_PROGRAM).
 * @param prog      the program (see fxl_shade_batch())
 * @param count     number of vertices
 * @param positions count eye-space positions, Q16.16 (as fxl_shade_batch())
 * @param normals   count eye-space normals, Q16.16
 * @param vcolors   count vertex colours for colour material, or NULL
 * @param front     out: count lit front colours
 * @param back      out: count lit back colours, or NULL
 * @return as fxl_shade_batch(), and #FXL_ERR_PROGRAM for one of another kernel */
fxl_status fxl_shade_batch_dir_spec(const fxl_program *prog, size_t count,
                                    const fxl_vec3 *positions, const fxl_vec3 *normals,
                                    const fxl_color *vcolors, fxl_color *front,
                                    fxl_color *back);
/** fxl_shade_batch() for a program whose kernel is `point` (else #FXL_ERR_PROGRAM).
 * @param prog      the program (see fxl_shade_batch())
 * @param count     number of vertices
 * @param positions count eye-space positions, Q16.16 (as fxl_shade_batch())
 * @param normals   count eye-space normals, Q16.16
 * @param vcolors   count vertex colours for colour material, or NULL
 * @param front     out: count lit front colours
 * @param back      out: count lit back colours, or NULL
 * @return as fxl_shade_batch(), and #FXL_ERR_PROGRAM for one of another kernel */
fxl_status fxl_shade_batch_point(const fxl_program *prog, size_t count,
                                 const fxl_vec3 *positions, const fxl_vec3 *normals,
                                 const fxl_color *vcolors, fxl_color *front, fxl_color *back);
/** fxl_shade_batch() for a program whose kernel is `att_spot` (else #FXL_ERR_PROGRAM).
 * @param prog      the program (see fxl_shade_batch())
 * @param count     number of vertices
 * @param positions count eye-space positions, Q16.16 (as fxl_shade_batch())
 * @param normals   count eye-space normals, Q16.16
 * @param vcolors   count vertex colours for colour material, or NULL
 * @param front     out: count lit front colours
 * @param back      out: count lit back colours, or NULL
 * @return as fxl_shade_batch(), and #FXL_ERR_PROGRAM for one of another kernel */
fxl_status fxl_shade_batch_att_spot(const fxl_program *prog, size_t count,
                                    const fxl_vec3 *positions, const fxl_vec3 *normals,
                                    const fxl_color *vcolors, fxl_color *front,
                                    fxl_color *back);

/** The name of the kernel fxl_compile() recorded in prog ("general",
 * "dir", "dir_spec", "point", "att_spot": fxl_shade_batch_<name> lights
 * it), or NULL (prog NULL, or naming no kernel of this version). The mark
 * is not checked (a program of another build configuration is named too).
 * For `host_sim compile` and tools; a firmware that does not call it does
 * not link it.
 * @param prog a compiled program, or NULL
 * @return the kernel's name (a string constant), or NULL */
const char *fxl_program_kernel_name(const fxl_program *prog);

#ifdef __cplusplus
}
#endif

#endif /* FXL_LIGHT_H */
