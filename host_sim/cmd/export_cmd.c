/*
 * export_cmd.c - `host_sim export SCENE [-o OUT.c|-] [--name NAME]
 * [--mul64 0|1 | --mcu CORE]`: everything a firmware needs to draw frame 0
 * of a scene exactly as `host_sim render` draws it, as one C99 file:
 *
 *   - each object's mesh (mesh_write_c, as `host_sim mesh`), its lighting
 *     program compiled for the target's FXL_MUL64 setting (the emitter of
 *     `host_sim compile`, with its #error build check) and its modelview
 *     matrix (made in double as host_sim does, written in Q16.16);
 *   - the raster configuration NAME_cfg (projection included);
 *   - the band, depth band, per-vertex work and renderer state as static
 *     arrays, sized for this frame;
 *   - int NAME_draw(fxl_flush_fn flush, void *user): fxl_raster_init and one
 *     fxl_raster_draw of every object; returns fxl_raster_draw's value (0,
 *     a negative fxl_status, or flush's nonzero return).
 *
 * Only integers reach the file: the target needs no libm and no float.
 */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd/cli.h"
#include "cmd/export_cmd.h"
#include "emit/compile.h"
#include "emit/frame_emit.h"
#include "io/output.h"
#include "mesh/mesh.h"
#include "scene/render_setup.h"
#include "scene/scene_fxl.h"
#include "scene/scene_parse.h"

typedef struct {
    const char *in, *out, *name, *target_opt, *target;
    int mul64; /* -1: the host library's setting */
    char nbuf[64];
} export_opts;

typedef struct {
    scene sc;
    int n;
    host_mesh hm[SCENE_MAX_OBJECTS];
    fxl_program pg[SCENE_MAX_OBJECTS];
    fxl_mat4 mv[SCENE_MAX_OBJECTS];
    fxl_raster_config cfg;
} export_frame;

static int usage(const char *prog)
{
    fprintf(stderr, "usage: %s export SCENE_FILE [-o OUT.c|-] [--name NAME] "
                    "[--mul64 0|1 | --mcu CORE]\n", prog);
    return 2;
}

/* the scene file's base name as a C identifier */
static void default_name(const char *path, char *out, size_t len)
{
    const char *b = strrchr(path, '/');
    size_t i = 0;

    b = b ? b + 1 : path;
    if (isdigit((unsigned char)*b) && i + 1 < len)
        out[i++] = '_';
    for (; *b && *b != '.' && i + 1 < len; b++)
        out[i++] = isalnum((unsigned char)*b) ? *b : '_';
    if (i == 0)
        out[i++] = 's';
    out[i] = 0;
}

static int valid_name(const char *s)
{
    size_t n = strlen(s);

    if (n == 0 || n > 40 || isdigit((unsigned char)*s))
        return 0;
    for (; *s; s++)
        if (!isalnum((unsigned char)*s) && *s != '_')
            return 0;
    return 1;
}

static int export_options(const char *prog, const char *who, int argc,
                          char **argv, export_opts *eo)
{
    int i;

    memset(eo, 0, sizeof *eo);
    eo->out = "-";
    eo->mul64 = -1;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "-o") == 0 || strcmp(a, "--name") == 0 ||
            strcmp(a, "--mul64") == 0 || strcmp(a, "--mcu") == 0) {
            const char *v = i + 1 < argc ? argv[++i] : NULL;
            int m;
            if (v == NULL) {
                fprintf(stderr, "%s: %s needs a value\n", who, a);
                return 2;
            }
            if (strcmp(a, "-o") == 0) {
                eo->out = v;
                continue;
            }
            if (strcmp(a, "--name") == 0) {
                eo->name = v;
                continue;
            }
            if (strcmp(a, "--mul64") == 0) {
                if (strcmp(v, "0") != 0 && strcmp(v, "1") != 0) {
                    fprintf(stderr, "%s: --mul64 must be 0 or 1, got '%s'\n", who, v);
                    return 2;
                }
                m = v[0] - '0';
            } else if ((m = compile_mcu_mul64(who, v)) < 0) {
                return 2;
            }
            if (eo->mul64 >= 0 && m != eo->mul64) {
                fprintf(stderr, "%s: %s %s contradicts the target given before\n", who, a, v);
                return 2;
            }
            eo->mul64 = m;
            eo->target_opt = a;
            eo->target = v;
        } else if (a[0] == '-') {
            fprintf(stderr, "%s: unknown option '%s'\n", who, a);
            return usage(prog);
        } else if (eo->in == NULL) {
            eo->in = a;
        } else {
            return usage(prog);
        }
    }
    if (eo->in == NULL)
        return usage(prog);
    if (!eo->name) {
        default_name(eo->in, eo->nbuf, sizeof eo->nbuf);
        eo->name = eo->nbuf;
    }
    if (!valid_name(eo->name)) {
        fprintf(stderr, "%s: --name %s is not a C identifier (at most 40 characters)\n", who, eo->name);
        return 2;
    }
    return 0;
}

/* The scene, and per object its mesh, program and frame-0 modelview, as
 * `host_sim render` makes them. Returns 0 or the exit status. */
static int export_load(const char *prog, export_opts *eo, export_frame *f)
{
    char err[SCENE_ERR_LEN + SCENE_PATH_LEN];
    scene *view = malloc(sizeof *view);
    fxl_state st;
    int k, rc = 0;

    if (view == NULL) {
        fprintf(stderr, "%s export: out of memory\n", prog);
        return 1;
    }
    if (scene_load(eo->in, &f->sc, err, sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        free(view);
        return 2;
    }
    if (cli_lights_fit(eo->in, &f->sc) < 0) {
        free(view);
        return 2;
    }
    render_config(&f->sc, &f->cfg);
    for (k = 0; k < f->sc.object_count && rc == 0; k++) {
        double mvd[16];
        fxl_status s;

        scene_object_scene(&f->sc, k, view);
        if (mesh_from_scene(view, &f->hm[k], err, sizeof err) < 0) {
            fprintf(stderr, "%s\n", err);
            rc = 2;
            break;
        }
        f->n = k + 1;
        s = scene_to_fxl(view, &st);
        if (s == FXL_OK)
            s = eo->mul64 < 0 ? fxl_compile(&st, &f->pg[k])
                              : compile_for_mul64(eo->mul64, &st, &f->pg[k]);
        if (s != FXL_OK) {
            fprintf(stderr, "%s: %s: the library refused the scene (status %d)\n", prog, eo->in, (int)s);
            rc = 1;
            break;
        }
        render_modelview_matrix(&view->render, 0, 1, mvd);
        render_mat_fxl(mvd, &f->mv[k]);
    }
    if (eo->mul64 < 0)
        eo->mul64 = FXL_MUL64;
    free(view);
    return rc;
}

static void export_write(FILE *o, const export_opts *eo, const export_frame *f)
{
    const char *nm = eo->name, *t = eo->target;
    const fxl_raster_config *cfg = &f->cfg;
    unsigned long band = (unsigned long)FXL_RASTER_BAND_BYTES(cfg->width, cfg->band_height, cfg->format);
    unsigned long depth = (unsigned long)FXL_RASTER_DEPTH_BYTES(cfg->width, cfg->band_height);
    unsigned long nv = 0, nt = 0;
    unsigned long vce = cfg->vertices == FXL_VERTICES_BAND ? (unsigned long)f->sc.render.vertex_cache : 0ul;
    char on[64];
    int k;

    for (k = 0; k < f->n; k++) {
        nv += (unsigned long)f->hm[k].nv;
        nt += (unsigned long)f->hm[k].nt;
    }
    fprintf(o, "/* Generated by `host_sim export %s%s%s%s%s`: do not edit, regenerate.\n"
               " * Frame 0 of the scene as `host_sim render` draws it: %dx%d %s, %s\n"
               " * shading, bands of %d lines; %d object%s, %lu vertices, %lu triangles.\n"
               " *\n"
               " *     int %s_draw(fxl_flush_fn flush, void *user);\n"
               " *\n"
               " * draws it, handing each band to flush (fxl_display.h), and returns\n"
               " * fxl_raster_draw's value. RAM (static, below): colour band %lu +\n"
               " * depth band %lu + vertex work %lu + renderer %lu bytes (sizeof on\n"
               " * the host build that wrote this). %s_cfg has the frame's size and\n"
               " * pixel format. */\n",
            eo->in, t ? " " : "", t ? eo->target_opt : "", t ? " " : "", t ? t : "",
            cfg->width, cfg->height, cfg->format == FXL_PIXEL_RGB565 ? "RGB565" : "RGB888",
            cfg->shading == FXL_SHADE_FLAT ? "flat" : cfg->shading == FXL_SHADE_PIXEL ? "per-pixel" : "Gouraud",
            cfg->band_height, f->n, f->n == 1 ? "" : "s", nv, nt, nm, band, depth,
            cfg->vertices == FXL_VERTICES_BAND ? 0ul : nv * (unsigned long)sizeof(fxl_raster_vertex),
            (unsigned long)sizeof(fxl_raster), nm);
    fputs("#include <stdint.h>\n#include \"fixlight/fixlight.h\"\n#include \"fixlight/fxl_raster.h\"\n\n", o);
    compile_emit_build_check(o, nm, eo->mul64);
    for (k = 0; k < f->n; k++) {
        snprintf(on, sizeof on, "%s_%d", nm, k);
        fprintf(o, "/* ---- object %d: mesh and lighting program ---- */\n", k);
        mesh_write_c(&f->hm[k], on, o);
        compile_emit_program(o, on, &f->pg[k]);
        fputc('\n', o);
    }
    fprintf(o, "/* ---- the frame ---- */\n");
    frame_emit_config(o, (snprintf(on, sizeof on, "%s_cfg", nm), on), cfg);
    fprintf(o, "static uint16_t %s_band[%lu];\n", nm, (band + 1) / 2);
    fprintf(o, "static uint16_t %s_depth[%lu];\n", nm, depth / 2);
    /* FXL_VERTICES_BAND (`vertices band`): no work arrays */
    for (k = 0; k < f->n && cfg->vertices != FXL_VERTICES_BAND; k++)
        fprintf(o, "static fxl_raster_vertex %s_%d_work[%lu];\n", nm, k, (unsigned long)f->hm[k].nv);
    /* `vertex_cache N` with `vertices band`: the vertex cache */
    if (vce > 0)
        fprintf(o, "/* the vertex cache (vertex_cache %lu): %lu bytes */\nstatic fxl_raster_vcache_entry %s_vcache[%lu];\n",
                vce, (unsigned long)FXL_RASTER_VCACHE_BYTES(vce), nm, vce);
    fprintf(o, "static fxl_raster %s_raster;\n", nm);
    fprintf(o, "static const fxl_raster_object %s_objects[%d] = {\n", nm, f->n);
    for (k = 0; k < f->n; k++) {
        fprintf(o, "    {&%s_%d_mesh, ", nm, k);
        frame_emit_mat(o, &f->mv[k]);
        if (cfg->vertices == FXL_VERTICES_BAND)
            fprintf(o, ", 0, &%s_%d_program},\n", nm, k);
        else
            fprintf(o, ", %s_%d_work, &%s_%d_program},\n", nm, k, nm, k);
    }
    fprintf(o, "};\n\n");
    fprintf(o, "int %s_draw(fxl_flush_fn flush, void *user);\n", nm);
    fprintf(o, "int %s_draw(fxl_flush_fn flush, void *user)\n{\n", nm);
    fprintf(o, "    fxl_status st = fxl_raster_init(&%s_raster, &%s_cfg, %s_band, %s_depth);\n\n", nm, nm, nm, nm);
    if (vce > 0)
        fprintf(o, "    if (st == FXL_OK)\n        st = fxl_raster_set_vertex_cache(&%s_raster, %s_vcache, sizeof %s_vcache);\n",
                nm, nm, nm);
    fprintf(o, "    if (st != FXL_OK)\n        return (int)st;\n");
    fprintf(o, "    return fxl_raster_draw(&%s_raster, &%s_0_program, %s_objects, %d, flush, user);\n}\n",
            nm, nm, nm, f->n);
}

int export_main(const char *prog, int argc, char **argv)
{
    char who[256];
    export_opts eo;
    export_frame *f;
    out_file of;
    int rc, k;

    snprintf(who, sizeof who, "%s export", prog);
    rc = export_options(prog, who, argc, argv, &eo);
    if (rc != 0)
        return rc;
    if (compile_check_layout() < 0)
        return 1;
    f = calloc(1, sizeof *f);
    if (f == NULL) {
        fprintf(stderr, "%s: out of memory\n", who);
        return 1;
    }
    rc = export_load(prog, &eo, f);
    if (rc == 0 && out_open(&of, who, eo.out) < 0)
        rc = 1;
    if (rc == 0) {
        export_write(of.f, &eo, f);
        /* out_commit reports a failed write and removes the temporary file */
        rc = out_commit(&of) < 0 ? 1 : 0;
    }
    for (k = 0; k < f->n; k++)
        mesh_free(&f->hm[k]);
    free(f);
    return rc;
}
