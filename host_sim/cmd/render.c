/*
 * render.c - `host_sim render`: a scene through the library's band
 * renderer to binary PPM files and/or an SPI panel; `host_sim mesh`.
 *
 * Each band goes straight from the flush callback to its destinations: the
 * PPM rows to the output (output.h: a temporary file beside a regular file,
 * renamed into place when the frame is complete, so an output file is
 * either whole or absent; a device, a FIFO or standard output written
 * through), and the panel gets the band as it is (RGB565).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh/mesh.h"
#include "io/output.h"
#include "panel/panel.h"
#include "cmd/render.h"
#include "scene/render_setup.h"
#include "scene/scene_fxl.h"
#include "scene/scene_parse.h"

typedef struct {
    FILE *ppm;               /* temporary file of the frame, or NULL */
    panel *pn;               /* or NULL */
    fxl_pixel_format format;
    int width;
    unsigned char *row;      /* one RGB888 line */
    int failed;              /* a write error */
} sink;

static int sink_flush(void *user, int x0, int y0, int x1, int y1,
                      const void *pixels)
{
    sink *s = user;
    int w = x1 - x0 + 1, y, x;

    if (s->ppm != NULL) {
        for (y = y0; y <= y1; y++) {
            const unsigned char *src;
            if (s->format == FXL_PIXEL_RGB888) {
                src = (const unsigned char *)pixels + (size_t)(y - y0) * (size_t)w * 3;
            } else {
                const uint16_t *p = (const uint16_t *)pixels + (size_t)(y - y0) * (size_t)w;
                for (x = 0; x < w; x++) {
                    unsigned r5 = p[x] >> 11, g6 = (p[x] >> 5) & 63, b5 = p[x] & 31;
                    /* bit replication: 31 -> 255, 0 -> 0 */
                    s->row[3 * x] = (unsigned char)(r5 << 3 | r5 >> 2);
                    s->row[3 * x + 1] = (unsigned char)(g6 << 2 | g6 >> 4);
                    s->row[3 * x + 2] = (unsigned char)(b5 << 3 | b5 >> 2);
                }
                src = s->row;
            }
            if (fwrite(src, 3, (size_t)w, s->ppm) != (size_t)w) {
                s->failed = 1;
                return 1;
            }
        }
    }
    if (s->pn != NULL && panel_flush(s->pn, x0, y0, x1, y1, pixels) != 0) {
        s->failed = 2;
        return 1;
    }
    return 0;
}

typedef struct {
    const char *scene, *out, *panel, *spi, *chip;
    int frames, frames_given, band_height, dc, reset, backlight, stats;
} options;

static int usage(const char *prog)
{
    fprintf(stderr,
            "usage: %s render SCENE [-o OUT.ppm|-] [--frames N] "
            "[--band-height N] [--stats]\n"
            "           [--panel st7789|ili9341 --spi DEV --gpiochip CHIP "
            "--dc N [--reset N] [--backlight N]]\n",
            prog);
    return 2;
}

static int int_arg(const char *prog, const char *opt, const char *v, int lo,
                   int hi, int *out)
{
    char *end;
    long n;

    errno = 0;
    n = v ? strtol(v, &end, 10) : 0;
    if (v == NULL || *v == '\0' || *end != '\0' || errno || n < lo || n > hi) {
        fprintf(stderr, "%s render: %s needs an integer %d..%d, got '%s'\n",
                prog, opt, lo, hi, v ? v : "");
        return -1;
    }
    *out = (int)n;
    return 0;
}

/* the options that take a value (every other word starting with '-' is
 * unknown: said so before asking for a value) */
static const char *const value_opts[] = {
    "-o", "--frames", "--band-height", "--panel", "--spi", "--gpiochip",
    "--dc", "--reset", "--backlight"};

static int parse_options(const char *prog, int argc, char **argv, options *o)
{
    int i;

    memset(o, 0, sizeof *o);
    o->frames = 1;
    o->band_height = 0;
    o->dc = o->reset = o->backlight = -1;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        size_t k;
        if (strcmp(a, "--stats") == 0) {
            o->stats = 1;
            continue;
        }
        if (a[0] != '-') {
            if (o->scene != NULL)
                return usage(prog);
            o->scene = a;
            continue;
        }
        for (k = 0; k < sizeof value_opts / sizeof value_opts[0]; k++)
            if (strcmp(a, value_opts[k]) == 0)
                break;
        if (k == sizeof value_opts / sizeof value_opts[0]) {
            fprintf(stderr, "%s render: unknown option '%s'\n", prog, a);
            return usage(prog);
        }
        if (v == NULL) {
            fprintf(stderr, "%s render: %s needs a value\n", prog, a);
            return 2;
        }
        i++;
        if (strcmp(a, "-o") == 0)
            o->out = v;
        else if (strcmp(a, "--frames") == 0) {
            if (int_arg(prog, a, v, 1, 100000, &o->frames) < 0)
                return 2;
            o->frames_given = 1;
        } else if (strcmp(a, "--band-height") == 0) {
            if (int_arg(prog, a, v, 1, 4096, &o->band_height) < 0)
                return 2;
        } else if (strcmp(a, "--panel") == 0) {
            if (strcmp(v, "st7789") != 0 && strcmp(v, "ili9341") != 0) {
                fprintf(stderr, "%s render: --panel must be st7789 or ili9341, got '%s'\n", prog, v);
                return 2;
            }
            o->panel = v;
        } else if (strcmp(a, "--spi") == 0)
            o->spi = v;
        else if (strcmp(a, "--gpiochip") == 0)
            o->chip = v;
        else if (strcmp(a, "--dc") == 0) {
            if (int_arg(prog, a, v, 0, 65535, &o->dc) < 0)
                return 2;
        } else if (strcmp(a, "--reset") == 0) {
            if (int_arg(prog, a, v, -1, 65535, &o->reset) < 0)
                return 2;
        } else if (strcmp(a, "--backlight") == 0) {
            if (int_arg(prog, a, v, -1, 65535, &o->backlight) < 0)
                return 2;
        }
    }
    if (o->scene == NULL)
        return usage(prog);
    if (o->panel == NULL && (o->spi || o->chip || o->dc >= 0)) {
        fprintf(stderr, "%s render: --spi, --gpiochip and --dc need --panel\n", prog);
        return 2;
    }
    if (o->panel != NULL && (o->spi == NULL || o->chip == NULL || o->dc < 0)) {
        fprintf(stderr, "%s render: --panel needs --spi DEV, --gpiochip CHIP and --dc N\n", prog);
        return 2;
    }
    if (o->out == NULL && o->panel == NULL) {
        fprintf(stderr, "%s render: give -o OUT.ppm or --panel\n", prog);
        return usage(prog);
    }
    return 0;
}

/* OUT.ppm -> OUT_0007.ppm for frame 7 of `--frames N` (numbered whenever
 * --frames is given, also for N = 1, so a script gets the same names for
 * every N). The digits are sized from the count, at least 4, so the names
 * sort in frame order: 12000 frames are OUT_00000 ... OUT_11999. Returns 0,
 * or -1 when the name does not fit. */
static int frame_name(const char *out, int frame, int frames, char *buf,
                      size_t len)
{
    const char *dot = strrchr(out, '.'), *slash = strrchr(out, '/');
    int digits = 4, last = frames - 1, k;

    for (; last >= 10000; last /= 10)
        digits++;
    if (dot != NULL && (slash == NULL || dot > slash))
        k = snprintf(buf, len, "%.*s_%0*d%s", (int)(dot - out), out, digits,
                     frame, dot);
    else
        k = snprintf(buf, len, "%s_%0*d", out, digits, frame);
    return k < 0 || (size_t)k >= len ? -1 : 0;
}

int render_main(const char *prog, int argc, char **argv)
{
    char err[SCENE_ERR_LEN + SCENE_PATH_LEN];
    options o;
    scene sc;
    host_mesh hm;
    fxl_mesh fm;
    fxl_state st;
    fxl_program pg;
    fxl_raster_config cfg;
    fxl_raster r;
    fxl_raster_object obj;
    void *band = NULL;
    uint16_t *depth = NULL;
    sink s;
    out_file of;
    char who[256];
    int rc, frame, stream, status = 0;
    size_t i;

    memset(&of, 0, sizeof of);
    snprintf(who, sizeof who, "%s render", prog);
    rc = parse_options(prog, argc, argv, &o);
    if (rc != 0)
        return rc;
    if (scene_load(o.scene, &sc, err, sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    for (i = FXL_MAX_LIGHTS; i < SCENE_MAX_LIGHTS; i++)
        if (sc.light[i].enabled) {
            fprintf(stderr, "%s: light %lu is used, but the library was built "
                            "with FXL_MAX_LIGHTS=%d\n",
                    o.scene, (unsigned long)i, FXL_MAX_LIGHTS);
            return 2;
        }
    if (o.band_height > 0)
        sc.render.band_height = o.band_height;
    if (o.panel != NULL)
        sc.render.pixel_format = SCENE_PIXEL_RGB565;
    if (mesh_from_scene(&sc, &hm, err, sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (scene_to_fxl(&sc, &st) != FXL_OK || fxl_compile(&st, &pg) != FXL_OK) {
        fprintf(stderr, "%s: %s: the library refused the scene\n", prog, o.scene);
        mesh_free(&hm);
        return 1;
    }

    memset(&s, 0, sizeof s);
    if (o.panel != NULL) {
        panel_opts po;
        memset(&po, 0, sizeof po);
        po.panel = o.panel;
        po.spi_dev = o.spi;
        po.gpiochip = o.chip;
        po.dc = o.dc;
        po.reset = o.reset;
        po.backlight = o.backlight;
        s.pn = panel_open(&po, err, sizeof err);
        if (s.pn == NULL) {
            fprintf(stderr, "%s render: %s\n", prog, err);
            mesh_free(&hm);
            return 2;
        }
        /* the frame fills the panel */
        sc.render.width = panel_width(s.pn);
        sc.render.height = panel_height(s.pn);
    }

    render_config(&sc, &cfg);
    band = malloc(FXL_RASTER_BAND_BYTES(cfg.width, cfg.band_height, cfg.format));
    depth = malloc(FXL_RASTER_DEPTH_BYTES(cfg.width, cfg.band_height));
    obj.work = malloc((size_t)hm.nv * sizeof *obj.work);
    s.row = malloc((size_t)cfg.width * 3);
    if (band == NULL || depth == NULL || obj.work == NULL || s.row == NULL) {
        fprintf(stderr, "%s render: out of memory\n", prog);
        status = 1;
        goto done;
    }
    if (fxl_raster_init(&r, &cfg, band, depth) != FXL_OK) {
        fprintf(stderr, "%s render: the renderer refused the configuration\n", prog);
        status = 1;
        goto done;
    }
    if (o.stats)
        fprintf(stderr,
                "%s: %dx%d, band %d lines, %lu vertices, %lu triangles; "
                "library RAM: state %lu + colour band %lu + depth band %lu + "
                "vertex work %lu = %lu bytes\n",
                o.scene, cfg.width, cfg.height, cfg.band_height,
                (unsigned long)hm.nv, (unsigned long)hm.nt,
                (unsigned long)sizeof r,
                (unsigned long)FXL_RASTER_BAND_BYTES(cfg.width, cfg.band_height, cfg.format),
                (unsigned long)FXL_RASTER_DEPTH_BYTES(cfg.width, cfg.band_height),
                (unsigned long)(hm.nv * sizeof *obj.work),
                (unsigned long)(sizeof r +
                                FXL_RASTER_BAND_BYTES(cfg.width, cfg.band_height, cfg.format) +
                                FXL_RASTER_DEPTH_BYTES(cfg.width, cfg.band_height) +
                                hm.nv * sizeof *obj.work));
    fm = mesh_fxl(&hm);
    obj.mesh = &fm;
    s.format = cfg.format;
    s.width = cfg.width;

    /* A stream (standard output, a device, a FIFO) gets every frame, one
     * PPM after the other (a netpbm multi-image stream); a regular file
     * name gets one file a frame when --frames is given. */
    stream = o.out != NULL && out_is_stream(o.out);
    if (stream && out_open(&of, who, o.out) < 0) {
        status = 1;
        goto done;
    }
    for (frame = 0; frame < o.frames; frame++) {
        char name[OUT_PATH_LEN + 16];
        double mv[16];

        render_modelview_matrix(&sc.render, frame, o.frames, mv);
        render_mat_fxl(mv, &obj.modelview);
        if (o.out != NULL && !stream) {
            if (!o.frames_given)
                snprintf(name, sizeof name, "%s", o.out);
            else if (frame_name(o.out, frame, o.frames, name, sizeof name) < 0) {
                fprintf(stderr, "%s: cannot create frame names from '%s': too long\n", who, o.out);
                status = 1;
                goto done;
            }
            if (out_open(&of, who, name) < 0) {
                status = 1;
                goto done;
            }
        }
        s.ppm = of.f;
        if (s.ppm != NULL)
            fprintf(s.ppm, "P6\n%d %d\n255\n", cfg.width, cfg.height);
        s.failed = 0;
        rc = fxl_raster_draw(&r, &pg, &obj, 1, sink_flush, &s);
        if (rc != 0 && s.failed != 1) {
            /* the renderer or the panel failed: the file is not committed */
            if (s.failed == 2)
                fprintf(stderr, "%s: panel: %s\n", who, panel_error(s.pn));
            else
                fprintf(stderr, "%s: renderer error %d\n", who, rc);
            status = 1;
            goto done;
        }
        /* a failed write (s.failed == 1) is reported by out_commit, which
         * removes the temporary file */
        if (of.f != NULL && (!stream || frame == o.frames - 1) && out_commit(&of) < 0) {
            status = 1;
            goto done;
        }
        if (stream && rc != 0) { /* a write to the stream failed: stop */
            out_commit(&of);
            status = 1;
            goto done;
        }
    }
done:
    out_abort(&of); /* after a commit: nothing left to do */
    free(band);
    free(depth);
    free(obj.work);
    free(s.row);
    panel_close(s.pn);
    mesh_free(&hm);
    return status;
}

int mesh_main(const char *prog, int argc, char **argv)
{
    char err[SCENE_ERR_LEN + SCENE_PATH_LEN], name[64], who[256];
    const char *scene_path = NULL, *out = "-", *nm = NULL;
    scene sc;
    host_mesh hm;
    out_file of;
    int i, rc;
    size_t k, j = 0;

    snprintf(who, sizeof who, "%s mesh", prog);
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "-o") == 0 || strcmp(a, "--name") == 0) {
            if (i + 1 >= argc) {
                fprintf(stderr, "%s: %s needs a value\n", who, a);
                return 2;
            }
            if (a[1] == 'o')
                out = argv[++i];
            else
                nm = argv[++i];
        } else if (a[0] == '-') {
            fprintf(stderr, "%s: unknown option '%s'\n", who, a);
            fprintf(stderr, "usage: %s mesh SCENE [-o OUT.c|-] [--name NAME]\n", prog);
            return 2;
        } else if (scene_path == NULL) {
            scene_path = a;
        } else {
            fprintf(stderr, "usage: %s mesh SCENE [-o OUT.c|-] [--name NAME]\n", prog);
            return 2;
        }
    }
    if (scene_path == NULL) {
        fprintf(stderr, "usage: %s mesh SCENE [-o OUT.c|-] [--name NAME]\n", prog);
        return 2;
    }
    if (scene_load(scene_path, &sc, err, sizeof err) < 0 ||
        mesh_from_scene(&sc, &hm, err, sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    /* NAME: the scene's base name as an identifier */
    if (nm == NULL) {
        const char *b = strrchr(scene_path, '/');
        nm = b ? b + 1 : scene_path;
    }
    for (k = 0; nm[k] && nm[k] != '.' && j + 1 < sizeof name; k++) {
        char ch = nm[k];
        int ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                 (ch >= '0' && ch <= '9' && j > 0);
        name[j++] = ok ? ch : '_';
    }
    name[j] = '\0';
    /* without -o the mesh goes to standard output, as with -o - */
    if (out_open(&of, who, out) < 0) {
        mesh_free(&hm);
        return 1;
    }
    rc = mesh_write_c(&hm, name[0] ? name : "mesh", of.f);
    /* out_commit reports a failed write (the error flag stays set) */
    rc = out_commit(&of) < 0 ? -1 : rc;
    mesh_free(&hm);
    return rc < 0 ? 1 : 0;
}
