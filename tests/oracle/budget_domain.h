/*
 * budget_domain.h - the budget domain of the accuracy checks: the inputs
 * (a scene and one vertex) on which fixlight must stay within 1/255 of the
 * double reference (tests/oracle/ref_lighting.c). Documented in
 * docs/fuzzing.md (fuzz_light); used by tests/fuzz/fuzz_light.c and the
 * worst-case search tests/oracle/worst_search.c. Host code only.
 */
#ifndef TESTS_BUDGET_DOMAIN_H
#define TESTS_BUDGET_DOMAIN_H

#include "scene/scene.h"

/* as tests/oracle/scene_gen.c's EDGE_MARGIN: distance (in cosine, or in
 * the half vector's length) kept from the equation's discontinuities */
#define BUDGET_EDGE_MARGIN 1e-6
/* the error of a Q2.30 unit vector's dot product with another, and of a
 * light direction, as the library computes them per vertex (a few steps
 * of 2^-30; taken generously) */
#define BUDGET_UNIT_ERR (1.0 / 134217728.0) /* 2^-27 */
/* the share of a display step that the power's input error alone may move
 * a term by (half the 1/255 budget) */
#define BUDGET_SWING 0.5
/* max sum of |terms| per face and channel */
#define BUDGET_MAGNITUDE 64.0

/* 1 when the double reference is a fair yardstick for this vertex, i.e.
 * every condition below holds (else 0 and *why says which failed):
 *   - no positional light's x/w, y/w, z/w reaches the Q16.16 range (the
 *     library documents that it saturates them);
 *   - conditioning: per face, |e_cm| + |a_cm a_cs| + sum over lights of
 *     att (|a_cm a_cl| + |d_cm d_cl| + |s_cm s_cl|) <= BUDGET_MAGNITUDE (the
 *     largest |channel| of each colour; the vertex colour where colour
 *     material replaces a material colour). Beyond it the cancellation
 *     of large terms makes the comparison meaningless;
 *   - every colour product the compile step folds (material x light
 *     colour, divided by a constant k0) below 32767: beyond it the library
 *     saturates it, as documented (README, number formats);
 *     att must be finite (k0 = 0 at distance 0 is infinite);
 *   - the discontinuities of the equation, as tests/oracle/scene_gen.c keeps its
 *     samples away from them: for every enabled light, with a nonzero
 *     normal, |n.L| >= 1e-6 (f_i), and for a spot |cos to the axis -
 *     cos(cutoff)| >= 1e-6 (the cone edge);
 *   - and one singularity scene_gen never meets by chance but the fuzzer
 *     does: h_i = L + eye of length < 1e-6 (the light exactly behind the
 *     vertex seen from the eye) leaves the half vector's direction
 *     undefined, so (n.h)^s jumps there;
 *   - conditioning of the powers: the specular term's (n.h)^s, and a
 *     spot's cos^e times its light's terms, must not move by more than
 *     BUDGET_SWING/255 when n.h (or the cosine) moves by the rounding of
 *     Q2.30 unit vectors (BUDGET_UNIT_ERR; for n.h divided by |L + eye|,
 *     the half vector's cancellation). This excludes a small neighbourhood
 *     of n.h = 0 for a power below 1 (docs/error-bound.md H2) and, for any
 *     power, light and eye nearly opposite (H1's regime, far narrower than
 *     H1's 1/2). */
int in_budget_domain(const scene *sc, const double pos[3],
                     const double nrm[3], const double vc[4],
                     const char **why);

#endif
