/*
 * ref_lighting.h - a double-precision reference of the lighting equation.
 *
 * A plain, direct transcription of docs/lighting.md (OpenGL 2.1 section
 * 2.14.1), written from the specification alone, used as the yardstick of
 * the accuracy budget (tests/oracle/accuracy.c). Host code only: double and libm.
 *
 * Conventions for degenerate inputs (the library follows the same ones):
 *   - The normal is normalised before use. A zero normal makes every n.(...)
 *     term 0: no diffuse light, and f_i = 0 so no specular light either.
 *   - Normalising a zero vector gives the zero vector (vertex exactly on a
 *     positional light; h = 0; vertex at the eye with a local viewer; a zero
 *     spot direction; a directional light with x = y = z = 0).
 *   - x^0 = 1 for every x >= 0, including 0^0 (shininess and spot exponent).
 *   - Spot cone test on the plain (not clamped) dot product, fixlight's one
 *     departure from the letter of GL (docs/lighting.md, section 5):
 *       c = -L . s_hat; spot = c^e if c >= cos(cutoff), else 0;
 *     at cutoff 90 a vertex on the spot's plane is inside (c = 0, 0^0 = 1),
 *     one behind it outside.
 *     cutoff 180 -> spot = 1. cos(cutoff) is computed so that cos(90) is
 *     exactly 0 and cos(0) exactly 1. The spot applies to directional lights
 *     too (L is then the light's normalised direction), as the equation
 *     writes it.
 *   - Directional light (w = 0): att = 1. Positional: P = (x/w, y/w, z/w),
 *     d = |P - V|, att = 1 / (k0 + k1 d + k2 d^2). When that denominator is
 *     0 (only at d = 0 with k0 = 0) att = +infinity, and the light's term
 *     att * spot * (colour) becomes +inf, -inf or 0 per channel by the sign
 *     of spot * (colour): the final clamp then gives 1, 0 or whatever the
 *     other terms give.
 *   - Alpha is the diffuse material alpha of the face (the vertex alpha when
 *     colour material covers that face's diffuse colour), clamped to [0, 1].
 *     The secondary colour's alpha is 0.
 *   - Colour material: scene.color_material (SCENE_CM_*) names the material
 *     colour the vertex colour replaces (all four channels; AMBIENT_AND_DIFFUSE
 *     replaces both), for the faces in scene.color_material_face (1 front,
 *     2 back, 3 both). SCENE_CM_NONE: vertex colour ignored.
 */
#ifndef TESTS_REF_LIGHTING_H
#define TESTS_REF_LIGHTING_H

#include "scene/scene.h"

/* Unclamped colours of one face (0 front: n and material[0]; 1 back: -n
 * and material[1]); `normal` is the vertex normal as given (face 1 negates
 * it). With single colour, primary holds the whole equation and secondary
 * is 0 0 0 0; with separate specular, primary holds everything but the
 * specular terms and secondary the specular terms alone (alpha 0). The RGB
 * channels may be +-infinity (see att above); alpha is already clamped.
 * vcolor may be NULL (1 1 1 1). */
void ref_light_face(const scene *sc, int face, const double pos[3],
                    const double normal[3], const double vcolor[4],
                    double primary[4], double secondary[4]);

/* The displayed colours, each channel in [0, 1]: clamp(primary) with single
 * colour, clamp(clamp(primary) + clamp(secondary)) with separate specular.
 * back is lit with -n and the back material when sc->two_side, else it is a
 * copy of front. back may be NULL. vcolor may be NULL (1 1 1 1). */
void ref_shade(const scene *sc, const double pos[3], const double normal[3],
               const double vcolor[4], double front[4], double back[4]);

/* cos(deg degrees), exact at 0, 90 and 180 degrees. */
double ref_cos_deg(double deg);

#endif
