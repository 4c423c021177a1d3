/*
 * float_light.h - the OpenGL 2.1 lighting equation in plain single-precision
 * float, with newlib's sqrtf/powf: what a firmware engineer would otherwise
 * write. The baseline of `make bench` (tools/bench/bench.c), built with the
 * same compiler and flags as the library's bench (soft float on cores
 * without an FPU, hard float on M4F/M7, -ffreestanding so sqrtf and powf
 * stay calls into the C library).
 *
 * Like fxl_compile(), flt_setup() folds what is constant per scene (colour
 * products, unit light and spot directions, the constant half vector of a
 * directional light with an infinite viewer, cos(cutoff), drops lights that
 * add nothing) so both sides do the same per-vertex work. No colour material.
 */
#ifndef FLOAT_LIGHT_H
#define FLOAT_LIGHT_H
#include "fixlight/fixlight.h"

typedef struct {
    int positional, att, spot, spot_pow, spec;
    float pos[3];      /* positional: position; directional: unit L */
    float half[3];     /* directional + infinite viewer: unit half vector */
    float spot_dir[3]; /* unit */
    float spot_cos, spot_exp;
    float k[3], inv_k0;
    float amb[2][3], dif[2][3], spe[2][3]; /* colour products per face */
} flt_light;

typedef struct {
    int nlights, two_side, local_viewer, separate;
    float base[2][3]; /* e_cm + a_cm * a_cs */
    float alpha[2], shin[2];
    flt_light l[FXL_MAX_LIGHTS];
} flt_scene;

void flt_setup(flt_scene *s, const fxl_state *st);
/* p, n: eye space (n any length, normalised here); colours in [0, 1] */
void flt_shade(const flt_scene *s, const float p[3], const float n[3], float front[4], float back[4]);
#endif
