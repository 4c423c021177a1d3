/*
 * scene_gen.h - deterministic random scenes and samples, by accuracy category.
 *
 * Used by the accuracy budget (tests/oracle/accuracy.c) and the OSMesa comparison.
 * Host code only (double, libm).
 *
 * Every generated number (scene fields, sample positions, normals, vertex
 * colours) lies on the Q16.16 grid (round(x * 65536) / 65536, |x| < 32768),
 * so converting it with scene_fixed() is exact and the library and a double
 * reference light exactly the same inputs: differences measure computation
 * error only. Every scene is valid by scene-format.md (ranges, attenuation
 * not all zero) and has at least one light enabled. No sample sits exactly
 * on a positional light whose attenuation has k0 = 0, and every sample
 * keeps at least 1e-6 (in cosine, computed in double from the rounded
 * inputs) from the equation's two discontinuities, for every light: the
 * spot cone edge (cos to the spot axis == cos(cutoff)) and the lit/unlit
 * edge of the highlight factor f_i (n.L == 0, for a nonzero normal). The
 * edges themselves belong to unit tests.
 *
 * The output depends only on (category, seed, scale): its own PRNG
 * (splitmix64), no global state, no libc rand().
 *
 * Usage:
 *     static void each(const scene *sc, const scene_sample *s, size_t n,
 *                      void *ctx) { ... light s[0..n-1] with *sc ... }
 *     for (int c = 0; c < gen_category_count(); c++)
 *         gen_category(c, 0, 1.0, each, ctx);
 */
#ifndef TESTS_SCENE_GEN_H
#define TESTS_SCENE_GEN_H

#include <stddef.h>
#include <stdint.h>

#include "scene/scene.h"

/* Called once per generated scene with its samples (n >= 1). The pointers
 * are valid only during the call. */
typedef void (*gen_scene_fn)(const scene *sc, const scene_sample *samples,
                             size_t n, void *ctx);

/* Number of categories; they are numbered 0 .. count-1. */
int gen_category_count(void);

/* Short identifier (e.g. "typical", "spot_edge") and a one-line description
 * of category c; NULL when c is out of range. */
const char *gen_category_name(int c);
const char *gen_category_description(int c);

/* The category named `name`, or -1. */
int gen_category_find(const char *name);

/* Generates category c: calls fn once per scene. seed 0 uses the category's
 * fixed default seed (what the accuracy budget runs); any other seed gives
 * another, equally deterministic, set. scale multiplies the number of scenes
 * (1.0: the full set, 20k-50k samples; 0.05: a quick subset; at least one
 * scene is always generated). Returns the number of samples generated, 0
 * when c is out of range. */
size_t gen_category(int c, uint64_t seed, double scale, gen_scene_fn fn,
                    void *ctx);

/* x rounded to the Q16.16 grid (nearest, ties away from zero, like
 * scene_fixed()), saturated to [-32768, 32767.9999847]. */
double gen_q16(double x);

/* Rounds every number of a scene / a sample to the Q16.16 grid. */
void gen_quantise_scene(scene *sc);
void gen_quantise_sample(scene_sample *s);

#endif
