/*
 * osmesa_render.c - `osmesa_render SCENE -o OUT.ppm`: the frame that
 * `host_sim render SCENE -o OUT.ppm` draws, drawn by OSMesa's
 * fixed-function pipeline instead: the same mesh (host_sim/mesh/mesh.c, the
 * very Q16.16 arrays fixlight gets), camera and model matrices
 * (host_sim/scene/render_setup.c), lights and materials (osm_set_state, lights in
 * eye space), image size and background, per-vertex (Gouraud) shading,
 * a depth test, back-face culling as the scene says, RGB888 out (P6).
 *
 * Used by the whole-image comparison (tests/oracle/test_osmesa_image.sh,
 * tests/oracle/osmesa_image.c) and `make gallery`. Flat and per-pixel shading
 * scenes are drawn Gouraud too (OSMesa's fixed function has no per-pixel
 * lighting; the comparison gives both renderers a Gouraud copy of such a
 * scene); RGB565 scenes are drawn in RGB888.
 *
 *   osmesa_render SCENE -o OUT.ppm [--driver] [--perturb-swap-rb]
 *                 [--no-current-color]
 *   --driver           print "OSMesa driver: RENDERER; GL VERSION" on stdout
 *   --perturb-swap-rb  read the frame back as BGRA: red and blue swapped
 *                      (a deliberately broken OSMesa side, to prove the
 *                      comparison fails on a swapped channel)
 *   --no-current-color a mesh without colours is drawn without glColor
 *                      (instead of glColor4d(1, 1, 1, 1) per vertex): shows
 *                      departure D8, colour material then lights with the
 *                      material's own colour, not the current colour
 * Exit status: 0 ok, 2 bad input, 3 OSMesa failure.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>
#include <GL/gl.h>

#include "io/ppm.h"
#include "mesh/mesh.h"
#include "oracle/osmesa_oracle.h"
#include "scene/render_setup.h"
#include "scene/scene_parse.h"

/* row-major m[4 * row + col] -> glLoadMatrixd's column-major array */
static void load_matrix(const double m[16])
{
    double t[16];
    int r, c;
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++)
            t[4 * c + r] = m[4 * r + c];
    glLoadMatrixd(t);
}

int main(int argc, char **argv)
{
    static const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
        OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0
    };
    char err[SCENE_ERR_LEN];
    const char *out = NULL;
    scene sc;
    host_mesh hm;
    OSMesaContext ctx;
    unsigned char *buf;
    double proj[16], mv[16];
    int w, h, y, i;
    uint32_t t;
    FILE *f;
    const char *scene_path = NULL;
    int show_driver = 0, swap_rb = 0, no_current = 0, bad = 0;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            out = argv[++i];
        else if (strcmp(argv[i], "--driver") == 0)
            show_driver = 1;
        else if (strcmp(argv[i], "--perturb-swap-rb") == 0)
            swap_rb = 1;
        else if (strcmp(argv[i], "--no-current-color") == 0)
            no_current = 1;
        else if (argv[i][0] != '-' && scene_path == NULL)
            scene_path = argv[i];
        else
            bad = 1;
    }
    if (bad || scene_path == NULL || out == NULL) {
        fprintf(stderr, "usage: %s SCENE -o OUT.ppm [--driver] "
                "[--perturb-swap-rb] [--no-current-color]\n", argv[0]);
        return 2;
    }
    memset(&hm, 0, sizeof hm);
    if (scene_load(scene_path, &sc, err, sizeof err) != 0 ||
        mesh_from_scene(&sc, &hm, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    w = sc.render.width;
    h = sc.render.height;
    ctx = OSMesaCreateContextAttribs(attribs, NULL);
    buf = malloc((size_t)w * (size_t)h * 4);
    if (!ctx || !buf ||
        !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "%s: cannot create an OSMesa context (apt-get "
                "install libosmesa6-dev)\n", argv[0]);
        return 3;
    }
    if (show_driver) {
        const char *rn = (const char *)glGetString(GL_RENDERER);
        const char *vs = (const char *)glGetString(GL_VERSION);
        printf("OSMesa driver: %s; GL %s\n", rn ? rn : "?", vs ? vs : "?");
    }
    osm_set_state(&sc); /* lights with an identity modelview: eye space */
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (sc.render.cull) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    }
    glViewport(0, 0, w, h);
    glClearColor((float)sc.render.background[0],
                 (float)sc.render.background[1],
                 (float)sc.render.background[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    render_projection_matrix(&sc.render, proj);
    glMatrixMode(GL_PROJECTION);
    load_matrix(proj);
    render_modelview_matrix(&sc.render, 0, 1, mv);
    glMatrixMode(GL_MODELVIEW);
    load_matrix(mv);
    glBegin(GL_TRIANGLES);
    for (t = 0; t < 3 * hm.nt; t++) {
        uint16_t v = hm.idx[t];
        if (hm.col)
            glColor4d(hm.col[v].r / 65536.0, hm.col[v].g / 65536.0,
                      hm.col[v].b / 65536.0, hm.col[v].a / 65536.0);
        else if (!no_current)
            /* The current colour is (1, 1, 1, 1) by default and with colour
             * material the material tracks it (GL 2.1 section 2.14.3), as
             * fixlight's vertex colour NULL means (1, 1, 1, 1). Mesa 22.3
             * instead lights with the material's own colour unless colours
             * come with the vertices (departure D8,
             * docs/osmesa-differences.md): give them. */
            glColor4d(1.0, 1.0, 1.0, 1.0);
        glNormal3d(hm.nrm[v].x / 65536.0, hm.nrm[v].y / 65536.0,
                   hm.nrm[v].z / 65536.0);
        glVertex3d(hm.pos[v].x / 65536.0, hm.pos[v].y / 65536.0,
                   hm.pos[v].z / 65536.0);
    }
    glEnd();
    glFinish();
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "%s: OpenGL error while drawing\n", argv[0]);
        return 3;
    }
    f = fopen(out, "wb");
    if (!f) {
        perror(out);
        return 3;
    }
    ppm_write_header(f, w, h);
    /* OSMesa's row 0 is the bottom (y up by default) */
    for (y = h - 1; y >= 0; y--)
        for (i = 0; i < w; i++) {
            const unsigned char *q = buf + 4 * ((size_t)y * (size_t)w + (size_t)i);
            unsigned char px[3] = { q[0], q[1], q[2] };
            if (swap_rb) {
                px[0] = q[2];
                px[2] = q[0];
            }
            fwrite(px, 1, 3, f);
        }
    if (fclose(f) != 0) {
        perror(out);
        return 3;
    }
    mesh_free(&hm);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
