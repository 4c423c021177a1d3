/*
 * render_setup.c - camera, projection and model matrices (double, then
 * Q16.16) and the renderer configuration of a scene.
 */
#include <math.h>
#include <string.h>

#include "scene/render_setup.h"
#include "util/mat4d.h"
#include "scene/scene_fxl.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void normalize(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);

    if (l > 0.0) {
        v[0] /= l;
        v[1] /= l;
        v[2] /= l;
    }
}

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

void render_view_matrix(const scene_render *r, double out[16])
{
    double f[3], s[3], u[3];
    int i;

    for (i = 0; i < 3; i++)
        f[i] = r->target[i] - r->eye[i];
    normalize(f);
    cross(f, r->up, s);
    normalize(s);
    cross(s, f, u);
    mat4d_identity(out);
    for (i = 0; i < 3; i++) {
        out[i] = s[i];
        out[4 + i] = u[i];
        out[8 + i] = -f[i];
    }
    out[3] = -(s[0] * r->eye[0] + s[1] * r->eye[1] + s[2] * r->eye[2]);
    out[7] = -(u[0] * r->eye[0] + u[1] * r->eye[1] + u[2] * r->eye[2]);
    out[11] = f[0] * r->eye[0] + f[1] * r->eye[1] + f[2] * r->eye[2];
}

void render_projection_matrix(const scene_render *r, double out[16])
{
    double f = 1.0 / tan(r->fovy * M_PI / 360.0);
    double aspect = (double)r->width / (double)r->height;
    double n = r->znear, fa = r->zfar;

    memset(out, 0, 16 * sizeof *out);
    out[0] = f / aspect;
    out[5] = f;
    out[10] = (fa + n) / (n - fa);
    out[11] = 2.0 * fa * n / (n - fa);
    out[14] = -1.0;
}

void render_model_matrix(const scene_render *r, int frame, int frames,
                         double out[16])
{
    double rot[16], t[16], a;
    double ax[3];

    memcpy(out, r->model, 16 * sizeof *out);
    if (frames <= 1 || frame % frames == 0)
        return;
    memcpy(ax, r->up, sizeof ax);
    normalize(ax);
    a = 2.0 * M_PI * (double)frame / (double)frames;
    mat4d_rotation(rot, cos(a), sin(a), ax[0], ax[1], ax[2]);
    /* about the target: T(target) R T(-target) M */
    mat4d_identity(t);
    t[3] = -r->target[0];
    t[7] = -r->target[1];
    t[11] = -r->target[2];
    mat4d_mul(t, out, out);
    mat4d_mul(rot, out, out);
    t[3] = r->target[0];
    t[7] = r->target[1];
    t[11] = r->target[2];
    mat4d_mul(t, out, out);
}

void render_modelview_matrix(const scene_render *r, int frame, int frames,
                             double out[16])
{
    double v[16], m[16];

    render_view_matrix(r, v);
    render_model_matrix(r, frame, frames, m);
    mat4d_mul(v, m, out);
}

void render_mat_fxl(const double m[16], fxl_mat4 *out)
{
    int i, j;

    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            out->m[i][j] = scene_fixed(m[4 * i + j]);
}

void render_config(const scene *sc, fxl_raster_config *cfg)
{
    const scene_render *r = &sc->render;
    double p[16];

    memset(cfg, 0, sizeof *cfg);
    cfg->width = r->width;
    cfg->height = r->height;
    cfg->band_height = r->band_height < r->height ? r->band_height : r->height;
    cfg->format = r->pixel_format == SCENE_PIXEL_RGB565 ? FXL_PIXEL_RGB565
                  : r->pixel_format == SCENE_PIXEL_RGB565_SWAP ? FXL_PIXEL_RGB565_SWAP
                  : r->pixel_format == SCENE_PIXEL_GRAY4 ? FXL_PIXEL_GRAY4
                  : r->pixel_format == SCENE_PIXEL_MONO1 ? FXL_PIXEL_MONO1
                                                         : FXL_PIXEL_RGB888;
    cfg->shading = r->shading == SCENE_SHADE_FLAT      ? FXL_SHADE_FLAT
                   : r->shading == SCENE_SHADE_PIXEL ? FXL_SHADE_PIXEL
                                                     : FXL_SHADE_GOURAUD;
    cfg->dither = r->dither;
    cfg->cull = r->cull;
    cfg->vertices = r->vertices == SCENE_VERTICES_BAND ? FXL_VERTICES_BAND
                                                       : FXL_VERTICES_FRAME;
    cfg->background.r = scene_fixed(r->background[0]);
    cfg->background.g = scene_fixed(r->background[1]);
    cfg->background.b = scene_fixed(r->background[2]);
    cfg->background.a = FXL_ONE;
    render_projection_matrix(r, p);
    render_mat_fxl(p, &cfg->projection);
}
