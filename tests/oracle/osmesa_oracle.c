/*
 * osmesa_oracle.c - see osmesa_oracle.h.
 */
#include "fixlight/fxl_params.h"
#include "oracle/osmesa_oracle.h"
#include "scene/scene_params.h"
#include "util/clamp.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>
#include <GL/gl.h>

static OSMesaContext osm_ctx;
static void *osm_buf;      /* the colour buffer OSMesa renders into */
static int osm_is_float;
static float *osm_pixels;  /* glReadPixels target, OSM_W * OSM_H RGBA */

int osm_float_buffer(void) { return osm_is_float; }

int osm_init(char *driver, size_t len, char *err, size_t errlen)
{
    static const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA,
        OSMESA_DEPTH_BITS, 0,
        OSMESA_STENCIL_BITS, 0,
        OSMESA_ACCUM_BITS, 0,
        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
        0
    };
    const char *renderer, *version;

    if (err && errlen) err[0] = '\0';
    if (!osm_ctx) {
        osm_ctx = OSMesaCreateContextAttribs(attribs, NULL);
        if (!osm_ctx)
            osm_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
        if (!osm_ctx) {
            snprintf(err, errlen, "OSMesaCreateContext failed (is OSMesa "
                     "installed? apt-get install libosmesa6-dev)");
            return -1;
        }
        osm_pixels = malloc(sizeof(float) * 4 * OSM_W * OSM_H);
        /* Prefer a float colour buffer: the type is chosen at
         * OSMesaMakeCurrent (OSMesaCreateContextAttribs takes no type). */
        osm_buf = malloc(sizeof(float) * 4 * OSM_W * OSM_H);
        if (!osm_pixels || !osm_buf) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        osm_is_float = 1;
        if (!OSMesaMakeCurrent(osm_ctx, osm_buf, GL_FLOAT, OSM_W, OSM_H)) {
            osm_is_float = 0;
            if (!OSMesaMakeCurrent(osm_ctx, osm_buf, GL_UNSIGNED_BYTE,
                                   OSM_W, OSM_H)) {
                snprintf(err, errlen, "OSMesaMakeCurrent failed for GL_FLOAT "
                         "and GL_UNSIGNED_BYTE (apt-get install "
                         "libosmesa6-dev)");
                OSMesaDestroyContext(osm_ctx);
                osm_ctx = NULL;
                return -1;
            }
        }
        /* Clamp fragment colours (GL_CLAMP_FRAGMENT_COLOR = TRUE), as an
         * 8-bit buffer would; without it a float buffer keeps
         * clamp(primary) + clamp(secondary) unclamped, up to 2. */
        OSMesaColorClamp(GL_TRUE);
    }
    renderer = (const char *)glGetString(GL_RENDERER);
    version = (const char *)glGetString(GL_VERSION);
    if (driver && len)
        snprintf(driver, len, "%s; GL %s; colour buffer %s",
                 renderer ? renderer : "?", version ? version : "?",
                 osm_is_float ? "GL_FLOAT" : "GL_UNSIGNED_BYTE");
    return 0;
}

void osm_shutdown(void)
{
    if (osm_ctx) OSMesaDestroyContext(osm_ctx);
    osm_ctx = NULL;
    free(osm_buf);
    free(osm_pixels);
    osm_buf = NULL;
    osm_pixels = NULL;
}

/* The GL enum of each row of the library's table (fixlight/fxl_params.h),
 * in the table's order, so light_gl[j] is that of scene_light_params.row[j]
 * (both are expansions of the same table). scene_params.h has the rest of
 * each row; the GL enums are only here, where GL's headers are. */
#define GL_OF(P, GL, ...) GL,
static const GLenum light_gl[] = {FXL_LIGHT_PARAMS(GL_OF)};
static const GLenum material_gl[] = {FXL_MATERIAL_PARAMS(GL_OF)};
static const GLenum model_gl[] = {FXL_MODEL_PARAMS(GL_OF)};

/* A row with NAMES > 1 (attenuation) is set by its consecutive GL enums,
 * one value each (fxl_params.h: GL's enums for them are consecutive). */
typedef char osm_assert_attenuation_enums[GL_LINEAR_ATTENUATION == GL_CONSTANT_ATTENUATION + 1 &&
                                                  GL_QUADRATIC_ATTENUATION == GL_CONSTANT_ATTENUATION + 2
                                              ? 1 : -1];

/* Row p's values (double, as the scene has them) as GL's floats, the rest
 * of v 0 (a spot direction: x y z 0). */
static void row_floats(const scene_param *p, const void *base, float v[4])
{
    const double *d = scene_param_cdoubles(base, p);
    int k;
    for (k = 0; k < 4; k++)
        v[k] = k < scene_param_count(p) ? (float)d[k] : 0.0f;
}

/* glMaterialfv / glLightfv and glMaterialf / glLightf */
typedef void(GLAPIENTRY *set_fv)(GLenum target, GLenum pname, const GLfloat *v);
typedef void(GLAPIENTRY *set_f)(GLenum target, GLenum pname, GLfloat v);

/* Every row of table t (GL enums gl) of the scene struct at base, for
 * target (a face, a light): a vector through fv, a scalar through f (one
 * call per name: enum + k gets v[k]). */
static void set_rows(const scene_param_table *t, const GLenum *gl, GLenum target,
                     const void *base, set_fv fv, set_f f)
{
    float v[4];
    size_t j;
    int k;
    for (j = 0; j < t->n; j++) {
        row_floats(&t->row[j], base, v);
        if (t->row[j].n > 1)
            fv(target, gl[j], v);
        else
            for (k = 0; k < t->row[j].names; k++)
                f(target, gl[j] + (GLenum)k, v[k]);
    }
}

/* The model: the colour through glLightModelfv, the booleans as 0 or 1,
 * the colour control's FXL_SINGLE_COLOR / FXL_SEPARATE_SPECULAR_COLOR
 * (0 / 1, the one CHOICE row) as GL's enums. */
static void set_model(const scene *sc)
{
    const scene_param_table *t = &scene_model_params;
    float v[4];
    size_t j;
    for (j = 0; j < t->n; j++) {
        const scene_param *p = &t->row[j];
        const int *i = scene_param_cint(sc, p);
        if (i == NULL) {
            row_floats(p, sc, v);
            glLightModelfv(model_gl[j], v);
        } else if (p->range == FXL_PR_CHOICE) {
            glLightModeli(model_gl[j], *i ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        } else {
            glLightModeli(model_gl[j], *i ? 1 : 0);
        }
    }
}

/* The whole lighting state of sc (every value, defaults included, so no
 * state of an earlier call survives). */
void osm_set_state(const scene *sc)
{
    static const GLenum cm_mode[] = {
        0, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION,
        GL_AMBIENT_AND_DIFFUSE
    };
    static const GLenum cm_face[] = {
        GL_FRONT_AND_BACK, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK
    };
    int i;

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_DITHER);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_FOG);
    glShadeModel(GL_FLAT);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    set_model(sc);
    set_rows(&scene_material_params, material_gl, GL_FRONT, &sc->material[0], glMaterialfv,
             glMaterialf);
    set_rows(&scene_material_params, material_gl, GL_BACK, &sc->material[1], glMaterialfv,
             glMaterialf);

    for (i = 0; i < 8; i++) {
        const scene_light *l = &sc->light[i];
        GLenum li = (GLenum)(GL_LIGHT0 + i);
        if (!l->enabled) {
            glDisable(li);
            continue;
        }
        /* modelview is identity: the position is taken as eye space */
        set_rows(&scene_light_params, light_gl, li, l, glLightfv, glLightf);
        glEnable(li);
    }

    if (sc->color_material > SCENE_CM_NONE &&
        sc->color_material <= SCENE_CM_AMBIENT_AND_DIFFUSE) {
        int f = sc->color_material_face;
        if (f < 1 || f > 3) f = 3;
        glColorMaterial(cm_face[f], cm_mode[sc->color_material]);
        glEnable(GL_COLOR_MATERIAL);
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
}

/* Draws samples s[0..n) (n <= OSM_W * OSM_H), sample j over pixel
 * (j % OSM_W, j / OSM_W), and reads the frame back into osm_pixels. */
static void draw_batch(const scene_sample *s, size_t n)
{
    const double sx = 2.0 / OSM_W, sy = 2.0 / OSM_H;
    size_t j;

    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    for (j = 0; j < n; j++) {
        const double *V = s[j].pos;
        /* window position of the provoking vertex V: pixel corner + 0.1;
         * the other two vertices are one pixel to the right / above, so
         * the triangle covers the pixel centre (+0.4, +0.4 from V). */
        double wx = (double)(j % OSM_W) + 0.1, wy = (double)(j / OSM_W) + 0.1;
        double m[16];
        memset(m, 0, sizeof m);
        /* column-major: x_clip = sx * (X - Vx) + ndc(wx) */
        m[0] = sx;
        m[5] = sy;
        m[12] = (wx * sx - 1.0) - sx * V[0];
        m[13] = (wy * sy - 1.0) - sy * V[1];
        m[15] = 1.0;
        glLoadMatrixd(m);
        glBegin(GL_TRIANGLES);
        glColor4d(s[j].color[0], s[j].color[1], s[j].color[2],
                  s[j].color[3]);
        glNormal3d(s[j].normal[0], s[j].normal[1], s[j].normal[2]);
        glVertex3d(V[0] + 1.0, V[1], V[2]);
        glVertex3d(V[0], V[1] + 1.0, V[2]);
        glVertex3d(V[0], V[1], V[2]); /* last = provoking vertex */
        glEnd();
    }
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    /* only the rows used */
    glReadPixels(0, 0, OSM_W, (GLsizei)((n + OSM_W - 1) / OSM_W), GL_RGBA,
                 GL_FLOAT, osm_pixels);
}

int osm_shade(const scene *sc, const scene_sample *s, size_t n,
              double (*front)[4], double (*back)[4])
{
    const size_t per = (size_t)OSM_W * OSM_H;
    size_t base, j;
    int k, pass;

    if (!osm_ctx) return -1;
    while (glGetError() != GL_NO_ERROR) {}
    osm_set_state(sc);
    for (base = 0; base < n; base += per) {
        size_t cnt = n - base < per ? n - base : per;
        for (pass = 0; pass < 2; pass++) {
            double (*out)[4] = pass ? back : front;
            if (!out) continue;
            if (pass == 1 && !sc->two_side) {
                for (j = 0; j < cnt; j++)
                    for (k = 0; k < 4; k++)
                        out[base + j][k] = front[base + j][k];
                continue;
            }
            /* pass 1: the same counter-clockwise triangles become
             * back-facing, so GL shows the back colour */
            glFrontFace(pass ? GL_CW : GL_CCW);
            draw_batch(s + base, cnt);
            for (j = 0; j < cnt; j++)
                for (k = 0; k < 4; k++)
                    out[base + j][k] = clamp01(osm_pixels[4 * j + k]);
        }
    }
    glFrontFace(GL_CCW);
    return glGetError() == GL_NO_ERROR ? 0 : -1;
}
