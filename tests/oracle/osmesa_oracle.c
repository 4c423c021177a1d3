/*
 * osmesa_oracle.c - see osmesa_oracle.h.
 */
#include "oracle/osmesa_oracle.h"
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

static void fv4(float out[4], const double in[4])
{
    int k;
    for (k = 0; k < 4; k++) out[k] = (float)in[k];
}

static void set_material(GLenum face, const scene_material *m)
{
    float v[4];
    fv4(v, m->ambient);  glMaterialfv(face, GL_AMBIENT, v);
    fv4(v, m->diffuse);  glMaterialfv(face, GL_DIFFUSE, v);
    fv4(v, m->specular); glMaterialfv(face, GL_SPECULAR, v);
    fv4(v, m->emission); glMaterialfv(face, GL_EMISSION, v);
    glMaterialf(face, GL_SHININESS, (float)m->shininess);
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
    float v[4];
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

    fv4(v, sc->model_ambient);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, sc->local_viewer ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, sc->two_side ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  sc->separate_specular ? GL_SEPARATE_SPECULAR_COLOR
                                        : GL_SINGLE_COLOR);

    set_material(GL_FRONT, &sc->material[0]);
    set_material(GL_BACK, &sc->material[1]);

    for (i = 0; i < 8; i++) {
        const scene_light *l = &sc->light[i];
        GLenum li = (GLenum)(GL_LIGHT0 + i);
        if (!l->enabled) {
            glDisable(li);
            continue;
        }
        fv4(v, l->ambient);  glLightfv(li, GL_AMBIENT, v);
        fv4(v, l->diffuse);  glLightfv(li, GL_DIFFUSE, v);
        fv4(v, l->specular); glLightfv(li, GL_SPECULAR, v);
        /* modelview is identity: the position is taken as eye space */
        fv4(v, l->position); glLightfv(li, GL_POSITION, v);
        v[0] = (float)l->spot_direction[0];
        v[1] = (float)l->spot_direction[1];
        v[2] = (float)l->spot_direction[2];
        v[3] = 0;
        glLightfv(li, GL_SPOT_DIRECTION, v);
        glLightf(li, GL_SPOT_EXPONENT, (float)l->spot_exponent);
        glLightf(li, GL_SPOT_CUTOFF, (float)l->spot_cutoff);
        glLightf(li, GL_CONSTANT_ATTENUATION, (float)l->attenuation[0]);
        glLightf(li, GL_LINEAR_ATTENUATION, (float)l->attenuation[1]);
        glLightf(li, GL_QUADRATIC_ATTENUATION, (float)l->attenuation[2]);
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
