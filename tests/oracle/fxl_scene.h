/*
 * fxl_scene.h - the reverse of host_sim/scene/scene_fxl.h: a library fxl_state
 * (Q16.16) as a host `scene` (doubles), so a state built through the public
 * API (e.g. by the fuzzer) can be lit by the double reference
 * (tests/oracle/ref_lighting.h). Host code only.
 *
 * Every Q16.16 value v becomes v / 65536.0 exactly (doubles hold every
 * Q16.16 value), so scene_to_fxl(fxl_state_to_scene(st)) gives back st
 * (except color_material_face while colour material is off, which
 * scene_to_fxl normalises to FXL_FRONT_AND_BACK).
 */
#ifndef TESTS_FXL_SCENE_H
#define TESTS_FXL_SCENE_H

#include <stdio.h>

#include "fixlight/fixlight.h"
#include "scene/scene.h"

/* Lights FXL_MAX_LIGHTS..SCENE_MAX_LIGHTS-1 (a build with fewer slots) get
 * scene_defaults()' values and are disabled. */
void fxl_state_to_scene(const fxl_state *st, scene *sc);

/* 1 when two states hold the same lighting state field by field (padding
 * ignored; color_material_face ignored while colour material is off). */
int fxl_state_equal(const fxl_state *a, const fxl_state *b);

/* sc in scene-file syntax (scene-format.md), every number exact (%.17g):
 * a fuzz finding becomes a scene file host_sim can eval. */
void scene_print(FILE *o, const scene *sc);

#endif
