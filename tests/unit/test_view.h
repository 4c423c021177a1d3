/*
 * test_view.h - the projection host_sim's `render` sets up
 * (host_sim/scene/render_setup.c), for the renderer tests that draw
 * meshes through fxl_raster_draw (test_raster, test_formats,
 * test_flush2); they link libhostsim.a.
 */
#ifndef TEST_VIEW_H
#define TEST_VIEW_H

#include <string.h>

#include "fixlight/fixlight.h"
#include "scene/render_setup.h"

/* p: the perspective projection of a w x h frame, vertical field of view
 * fovy degrees, near and far planes n and fa, in Q16.16 as a scene's
 * `render` line gives it (render_projection_matrix, render_mat_fxl). */
static inline void perspective(fxl_mat4 *p, int w, int h, double fovy,
                               double n, double fa)
{
    scene_render r;
    double m[16];

    memset(&r, 0, sizeof r);
    r.width = w;
    r.height = h;
    r.fovy = fovy;
    r.znear = n;
    r.zfar = fa;
    render_projection_matrix(&r, m);
    render_mat_fxl(m, p);
}

#endif
