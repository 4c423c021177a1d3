/*
 * osmesa_render.c - `osmesa_render SCENE -o OUT.ppm`: the frame that
 * `host_sim render SCENE -o OUT.ppm` draws, drawn by OSMesa's
 * fixed-function pipeline instead: the same mesh (host_sim/mesh.c, the
 * very Q16.16 arrays fixlight gets), camera and model matrices
 * (host_sim/render_setup.c), lights and materials (osm_set_state, lights in
 * eye space), image size and background, per-vertex (Gouraud) shading,
 * a depth test, back-face culling as the scene says, RGB888 out (P6).
 *
 * WORK IN PROGRESS (issue 3, item 3): the image comparison with an edge
 * mask and `make gallery` are still to be built on it. Flat and per-pixel
 * shading scenes are drawn Gouraud too (OSMesa's fixed function has no
 * per-pixel lighting); RGB565 scenes are drawn in RGB888.
 * Exit status: 0 ok, 2 bad input, 3 OSMesa failure.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>
#include <GL/gl.h>

#include "mesh.h"
#include "osmesa_oracle.h"
#include "render_setup.h"
#include "scene_parse.h"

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

    if (argc != 4 || strcmp(argv[2], "-o") != 0) {
        fprintf(stderr, "usage: %s SCENE -o OUT.ppm\n", argv[0]);
        return 2;
    }
    out = argv[3];
    memset(&hm, 0, sizeof hm);
    if (scene_load(argv[1], &sc, err, sizeof err) != 0 ||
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
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    /* OSMesa's row 0 is the bottom (y up by default) */
    for (y = h - 1; y >= 0; y--)
        for (i = 0; i < w; i++)
            fwrite(buf + 4 * ((size_t)y * (size_t)w + (size_t)i), 1, 3, f);
    if (fclose(f) != 0) {
        perror(out);
        return 3;
    }
    mesh_free(&hm);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
