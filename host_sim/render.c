/*
 * render.c - `host_sim render`: a scene through the library's band
 * renderer to binary PPM files and/or an SPI panel.
 *
 * Each band goes straight from the flush callback to its destinations: the
 * PPM rows are appended to a temporary file next to the output (renamed
 * into place when the frame is complete, so an output file is either whole
 * or absent), and the panel gets the band as it is (RGB565).
 */
#include <errno.h>
#include <stdio.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mesh.h"
#include "panel.h"
#include "render.h"
#include "render_setup.h"
#include "scene_fxl.h"
#include "scene_parse.h"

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
    int frames, band_height, dc, reset, backlight, stats;
} options;

static int usage(const char *prog)
{
    fprintf(stderr,
            "usage: %s render SCENE [-o OUT.ppm] [--frames N] "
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

static int parse_options(const char *prog, int argc, char **argv, options *o)
{
    int i;

    memset(o, 0, sizeof *o);
    o->frames = 1;
    o->band_height = 0;
    o->dc = o->reset = o->backlight = -1;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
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
        } else {
            fprintf(stderr, "%s render: unknown option '%s'\n", prog, a);
            return usage(prog);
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

/* OUT.ppm -> OUT_0007.ppm for frame 7 of a sequence */
static void frame_name(const char *out, int frame, int frames, char *buf,
                       size_t len)
{
    const char *dot = strrchr(out, '.'), *slash = strrchr(out, '/');

    if (frames <= 1)
        snprintf(buf, len, "%s", out);
    else if (dot != NULL && (slash == NULL || dot > slash))
        snprintf(buf, len, "%.*s_%04d%s", (int)(dot - out), out, frame, dot);
    else
        snprintf(buf, len, "%s_%04d", out, frame);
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
    int rc, frame, status = 0;
    size_t i;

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

    for (frame = 0; frame < o.frames; frame++) {
        char name[SCENE_PATH_LEN + 16], tmp[SCENE_PATH_LEN + 32];
        double mv[16];
        int fd = -1;

        render_modelview_matrix(&sc.render, frame, o.frames, mv);
        render_mat_fxl(mv, &obj.modelview);
        if (o.out != NULL) {
            frame_name(o.out, frame, o.frames, name, sizeof name);
            snprintf(tmp, sizeof tmp, "%s.tmpXXXXXX", name);
            fd = mkstemp(tmp);
            if (fd >= 0) {
                /* mkstemp makes the file 0600; give the output the usual
                 * 0666 less the umask, as fopen would */
                mode_t um = umask(0);
                umask(um);
                (void)fchmod(fd, 0666 & ~um);
            }
            if (fd < 0 || (s.ppm = fdopen(fd, "wb")) == NULL) {
                fprintf(stderr, "%s render: cannot create '%s': %s\n", prog,
                        tmp, strerror(errno));
                if (fd >= 0) {
                    close(fd);
                    unlink(tmp);
                }
                status = 1;
                goto done;
            }
            fprintf(s.ppm, "P6\n%d %d\n255\n", cfg.width, cfg.height);
        }
        s.failed = 0;
        rc = fxl_raster_draw(&r, &pg, &obj, 1, sink_flush, &s);
        if (s.ppm != NULL) {
            int bad = rc != 0 || fflush(s.ppm) != 0 || ferror(s.ppm) ||
                      fsync(fileno(s.ppm)) != 0;
            bad |= fclose(s.ppm) != 0;
            s.ppm = NULL;
            if (bad || rename(tmp, name) != 0) {
                if (s.failed == 2)
                    fprintf(stderr, "%s render: panel: %s\n", prog, panel_error(s.pn));
                else if (rc < 0)
                    fprintf(stderr, "%s render: renderer error %d\n", prog, rc);
                else
                    fprintf(stderr, "%s render: cannot write '%s': %s\n", prog,
                            name, strerror(errno ? errno : EIO));
                unlink(tmp);
                status = 1;
                goto done;
            }
        } else if (rc != 0) {
            if (s.failed == 2)
                fprintf(stderr, "%s render: panel: %s\n", prog, panel_error(s.pn));
            else
                fprintf(stderr, "%s render: renderer error %d\n", prog, rc);
            status = 1;
            goto done;
        }
    }
done:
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
    char err[SCENE_ERR_LEN + SCENE_PATH_LEN], name[64];
    const char *scene_path = NULL, *out = NULL, *nm = NULL;
    scene sc;
    host_mesh hm;
    FILE *f = stdout;
    int i, rc;
    size_t k, j = 0;

    for (i = 0; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            out = argv[++i];
        else if (strcmp(argv[i], "--name") == 0 && i + 1 < argc)
            nm = argv[++i];
        else if (argv[i][0] != '-' && scene_path == NULL)
            scene_path = argv[i];
        else {
            fprintf(stderr, "usage: %s mesh SCENE [-o OUT.c] [--name NAME]\n", prog);
            return 2;
        }
    }
    if (scene_path == NULL) {
        fprintf(stderr, "usage: %s mesh SCENE [-o OUT.c] [--name NAME]\n", prog);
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
    if (out != NULL && (f = fopen(out, "w")) == NULL) {
        fprintf(stderr, "%s mesh: cannot create '%s': %s\n", prog, out, strerror(errno));
        mesh_free(&hm);
        return 1;
    }
    rc = mesh_write_c(&hm, name[0] ? name : "mesh", f);
    if ((out != NULL && fclose(f) != 0) || rc < 0) {
        fprintf(stderr, "%s mesh: error writing the output\n", prog);
        rc = -1;
    }
    mesh_free(&hm);
    return rc < 0 ? 1 : 0;
}
