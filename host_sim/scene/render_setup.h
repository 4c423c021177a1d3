/*
 * render_setup.h - a parsed scene to the renderer's set-up (host only):
 * the camera and model matrices in double (row-major m[4 * row + col], the
 * transpose of glLoadMatrixd's array) and their Q16.16 form, and the
 * fxl_raster_config. Shared by `host_sim render` and the OSMesa comparison,
 * so both draw the same frame.
 */
#ifndef HOST_RENDER_SETUP_H
#define HOST_RENDER_SETUP_H

#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"
#include "scene/scene.h"

/* gluLookAt(eye, target, up) */
void render_view_matrix(const scene_render *r, double out[16]);

/* gluPerspective(fovy, width / height, near, far) */
void render_projection_matrix(const scene_render *r, double out[16]);

/* The model matrix of frame `frame` of `frames` (frames <= 1: the scene's
 * model matrix): the model turned by 360 * frame / frames degrees about the
 * camera's up axis through the target, after the scene's model_*
 * statements. */
void render_model_matrix(const scene_render *r, int frame, int frames,
                         double out[16]);

/* view * model */
void render_modelview_matrix(const scene_render *r, int frame, int frames,
                             double out[16]);


/* To Q16.16, rounded (entries beyond the range saturate). */
void render_mat_fxl(const double m[16], fxl_mat4 *out);

/* The scene's renderer configuration (band_height clamped to the image
 * height). */
void render_config(const scene *sc, fxl_raster_config *cfg);

#endif
