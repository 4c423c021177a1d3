/*
 * bench_ladder.h - the scenes of `make bench`, shared by tools/bench/bench.c
 * (speed, on every core) and tools/bench/bench_accuracy.c (accuracy, host):
 * the ladder files (tools/bench/scenes/, as `host_sim compile --state-only`
 * output, b_<name>_state) plus variants made here with the public setters:
 * the same scene with a disabled light, a zero specular product, an
 * explicit 180-degree cutoff - each must cost what the plain scene costs.
 */
#ifndef BENCH_LADDER_H
#define BENCH_LADDER_H
#include "fixlight/fixlight.h"

extern const fxl_state b_dir_diffuse_state, b_dir_specular_state, b_pos_att_local_state,
    b_spot_state, b_mixed8_state, b_mixed8_live_state, b_two_sided_state;

#define Q(x) ((fxl_fixed)((x) * 65536.0 + ((x) < 0 ? -0.5 : 0.5)))

/* -DBENCH_NORMALIZE=0 (make chart): every scene with normalisation off
 * (fxl_normalize_enable(st, 0); the bench normals are unit length). */
#ifndef BENCH_NORMALIZE
#define BENCH_NORMALIZE 1
#endif

static void none(fxl_state *st) { (void)st; }

/* diffuse-only scene with a shiny material but a black light specular */
static void zero_spec(fxl_state *st)
{
    const fxl_fixed spec[4] = {Q(0.9), Q(0.9), Q(0.9), Q(1)}, black[4] = {0, 0, 0, Q(1)};
    fxl_materialv(st, FXL_FRONT_AND_BACK, FXL_SPECULAR, spec);
    fxl_materialf(st, FXL_FRONT_AND_BACK, FXL_SHININESS, Q(32));
    fxl_lightv(st, 0, FXL_SPECULAR, black);
}

/* a second light, a full positional spot, set up and then disabled */
static void disabled_light(fxl_state *st)
{
    const fxl_fixed pos[4] = {Q(0), Q(3), Q(0), Q(1)}, dir[3] = {Q(0), Q(-3), Q(-5)};
    const fxl_fixed white[4] = {Q(1), Q(1), Q(1), Q(1)};
    fxl_lightv(st, 1, FXL_POSITION, pos);
    fxl_lightv(st, 1, FXL_SPOT_DIRECTION, dir);
    fxl_lightv(st, 1, FXL_DIFFUSE, white);
    fxl_lightv(st, 1, FXL_SPECULAR, white);
    fxl_lightf(st, 1, FXL_SPOT_CUTOFF, Q(45));
    fxl_lightf(st, 1, FXL_SPOT_EXPONENT, Q(8));
    fxl_light_attenuation(st, 1, Q(1), Q(0.05), Q(0.01));
    fxl_light_enable(st, 1, 1);
    fxl_light_enable(st, 1, 0);
}

/* a spot direction and exponent with the cutoff left at (set to) 180 */
static void cutoff180(fxl_state *st)
{
    const fxl_fixed dir[3] = {Q(-1), Q(-1), Q(-2)};
    fxl_lightv(st, 0, FXL_SPOT_DIRECTION, dir);
    fxl_lightf(st, 0, FXL_SPOT_EXPONENT, Q(20));
    fxl_lightf(st, 0, FXL_SPOT_CUTOFF, Q(180));
}

static const struct {
    const char *name;
    const fxl_state *st;
    void (*variant)(fxl_state *);
} ladder[] = {
    {"dir_diffuse", &b_dir_diffuse_state, none},
    {"dir_specular", &b_dir_specular_state, none},
    {"pos_att_local", &b_pos_att_local_state, none},
    {"spot", &b_spot_state, none},
    {"mixed8", &b_mixed8_state, none},
    {"mixed8_live", &b_mixed8_live_state, none},
    {"two_sided", &b_two_sided_state, none},
    {"dir_diffuse+zero_spec_product", &b_dir_diffuse_state, zero_spec},
    {"dir_specular+disabled_light", &b_dir_specular_state, disabled_light},
    {"pos_att_local+cutoff180", &b_pos_att_local_state, cutoff180},
};

#endif
