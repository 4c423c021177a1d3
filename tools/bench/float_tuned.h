/*
 * float_tuned.h - the OpenGL 2.1 lighting equation in single-precision float
 * as an engineer who knows the Cortex-M4F writes it: the "tuned" baseline of
 * `make bench` (tools/bench/bench.c), next to float_light.c's plain port
 * ("float, newlib powf").
 *
 * What is tuned, and why (per vertex):
 *  - square roots are __builtin_sqrtf, built with -fno-math-errno so that on
 *    an FPU core it is one VSQRT (no errno call-out); one reciprocal per
 *    normalisation (1 / sqrt, then three multiplies, not three divides);
 *    a positional light with attenuation shares one divide between 1/d and
 *    the attenuation 1/(k0 + k1 d + k2 d^2);
 *  - the half vector of a local viewer or positional light is not built:
 *    n.h = (n.L + n.V) / |L + V| with |L + V|^2 = 2 + 2 L.V (L, V unit);
 *  - x^y is 2^(y log2 x) with minimax polynomials (tools/bench/pow_fit.py):
 *    a few multiply-adds instead of newlib's powf;
 *  - a one-sided path when the scene is one-sided, every sum in a local
 *    (registers, not memory); lights with a zero ambient product skip it.
 * Everything is IEEE single precision with no fused multiply-add
 * (-ffp-contract=off), so the host, the soft-float cores and the FPU cores
 * give the same bits (bench.sh checks this on every core).
 *
 * tnd_setup() folds what is constant per scene like flt_setup() (it uses
 * it), with its own cos(cutoff) so set-up is deterministic too.
 */
#ifndef FLOAT_TUNED_H
#define FLOAT_TUNED_H
#include "float_light.h"

typedef struct {
    flt_scene f;            /* the folded scene (flt_setup) */
    int amb[FXL_MAX_LIGHTS]; /* light i has a non-zero ambient product */
} tnd_scene;

void tnd_setup(tnd_scene *s, const fxl_state *st);
/* as flt_shade: p, n eye space (n any length); colours in [0, 1] */
void tnd_shade(const tnd_scene *s, const float p[3], const float n[3], float front[4], float back[4]);
/* x^y for x > 0, y >= 0 (0 when the result is below 2^-126): the power used
 * above, exposed for bench_accuracy.c */
float tnd_pow(float x, float y);
#endif
