/*
 * scene_fxl.h - a parsed scene (doubles) to the library's fxl_state (Q16.16).
 */
#ifndef HOST_SCENE_FXL_H
#define HOST_SCENE_FXL_H

#include "fixlight/fixlight.h"
#include "scene/scene.h"

/* A double to Q16.16, rounded to nearest (ties away from zero). The caller
 * has checked |x| < 32768 (the parser does); beyond it the result saturates. */
fxl_fixed scene_fixed(double x);

/* The scene's lighting state through the library's setters. Returns FXL_OK
 * or the first setter's error (a parsed scene never gives one). */
fxl_status scene_to_fxl(const scene *sc, fxl_state *st);

/* A sample's position, normal and vertex colour as Q16.16 (scene_fixed). */
void scene_sample_fxl(const scene_sample *s, fxl_vec3 *pos, fxl_vec3 *normal,
                      fxl_color *vcolor);

#endif
