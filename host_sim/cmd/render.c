/*
 * render.c - `host_sim render`: a scene through the library's band
 * renderer to binary PPM files and/or an SPI panel; `host_sim mesh`.
 *
 * Each band goes straight from the flush callback to its destinations: the
 * PPM rows to the output (output.h: a temporary file beside a regular file,
 * renamed into place when the frame is complete, so an output file is
 * either whole or absent; a device, a FIFO or standard output written
 * through), and the panel gets the band as it is (RGB565). The PPM shows
 * what the panel would (io/band_rgb.h: GRAY4 as grey 17 g, MONO1 as 0 or
 * 255); --raw FILE gets the band bytes themselves, band after band: the
 * frame's framebuffer in the pixel format's layout.
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd/cli.h"
#include "mesh/mesh.h"
#include "io/output.h"
#include "io/ppm.h"
#include "io/band_rgb.h"
#include "panel/panel.h"
#include "cmd/render.h"
#include "cmd/stop_signal.h"
#include "scene/render_setup.h"
#include "scene/scene_fxl.h"
#include "scene/scene_parse.h"

typedef struct {
    FILE *ppm;               /* temporary file of the frame, or NULL */
    FILE *raw;               /* --raw: the frame's band bytes, or NULL */
    panel *pn;               /* or NULL */
    fxl_pixel_format format;
    int width;
    unsigned char *row;      /* one RGB888 line */
    int failed;              /* 1 a write error, 2 the panel, 3 a signal */
    int stop_line;           /* failed == 3: the first line not drawn */
} sink;

static int sink_flush(void *user, int x0, int y0, int x1, int y1,
                      const void *pixels)
{
    sink *s = user;
    int w = x1 - x0 + 1, y;

    /* between bands: a SIGINT/SIGTERM stops the frame here, before any of
     * this band goes anywhere */
    if (stop_signal_pending()) {
        s->failed = 3;
        s->stop_line = y0;
        return 1;
    }
    if (s->ppm != NULL) {
        for (y = y0; y <= y1; y++) {
            if (band_line_rgb888(s->format, pixels, w, y - y0, s->row) != 0 ||
                fwrite(s->row, 3, (size_t)w, s->ppm) != (size_t)w) {
                s->failed = 1;
                return 1;
            }
        }
    }
    if (s->raw != NULL) {
        size_t n = FXL_RASTER_BAND_BYTES(w, y1 - y0 + 1, s->format);

        if (fwrite(pixels, 1, n, s->raw) != n) {
            s->failed = 1;
            return 1;
        }
    }
    if (s->pn != NULL && panel_flush(s->pn, x0, y0, x1, y1, pixels) != 0) {
        s->failed = 2;
        return 1;
    }
    return 0;
}

typedef struct {
    const char *scene, *out, *raw, *panel, *spi, *chip;
    int frames, frames_given, band_height, dc, reset, backlight, stats;
    int vertices;            /* --vertices: SCENE_VERTICES_* + 1, 0 = the scene's */
    int panel_w, panel_h;    /* --panel-size, 0 = the controller's default */
} options;

static int usage(const char *prog)
{
    fprintf(stderr,
            "usage: %s render SCENE [-o OUT.ppm|-] [--raw OUT.bin|-] [--frames N] "
            "[--band-height N] [--vertices frame|band] [--stats]\n"
            "           [--panel st7789|ili9341 --spi DEV --gpiochip CHIP "
            "--dc N [--reset N] [--backlight N] [--panel-size WxH]]\n",
            prog);
    return 2;
}

/* cli_int into an int option (lo..hi within int) */
static int int_option(const char *who, const char *opt, const char *v, int lo,
                      int hi, int *out)
{
    long n;

    if (cli_int(who, opt, v, lo, hi, &n) < 0)
        return -1;
    *out = (int)n;
    return 0;
}

/* the options that take a value (every other word starting with '-' is
 * unknown: said so before asking for a value) */
static const char *const value_opts[] = {
    "-o", "--raw", "--frames", "--band-height", "--vertices", "--panel", "--spi", "--gpiochip",
    "--dc", "--reset", "--backlight", "--panel-size"};

/* --panel-size WxH, each 1..4096 (the renderer's image limit) */
static int size_option(const char *who, const char *v, int *w, int *h)
{
    char *end;
    long a, b;

    a = strtol(v, &end, 10);
    if (end != v && (*end == 'x' || *end == 'X')) {
        const char *hv = end + 1;

        b = strtol(hv, &end, 10);
        if (end != hv && *end == '\0' && a >= 1 && a <= 4096 && b >= 1 && b <= 4096) {
            *w = (int)a;
            *h = (int)b;
            return 0;
        }
    }
    fprintf(stderr, "%s: --panel-size needs WxH with W and H 1..4096, got '%s'\n", who, v);
    return -1;
}

static int parse_options(const char *prog, const char *who, int argc,
                         char **argv, options *o)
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
        else if (strcmp(a, "--raw") == 0)
            o->raw = v;
        else if (strcmp(a, "--frames") == 0) {
            if (int_option(who, a, v, 1, 100000, &o->frames) < 0)
                return 2;
            o->frames_given = 1;
        } else if (strcmp(a, "--band-height") == 0) {
            if (int_option(who, a, v, 1, 4096, &o->band_height) < 0)
                return 2;
        } else if (strcmp(a, "--vertices") == 0) {
            if (strcmp(v, "frame") != 0 && strcmp(v, "band") != 0) {
                fprintf(stderr, "%s render: --vertices must be frame or band, got '%s'\n", prog, v);
                return 2;
            }
            o->vertices = 1 + (strcmp(v, "band") == 0 ? SCENE_VERTICES_BAND
                                                      : SCENE_VERTICES_FRAME);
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
            if (int_option(who, a, v, 0, 65535, &o->dc) < 0)
                return 2;
        } else if (strcmp(a, "--reset") == 0) {
            if (int_option(who, a, v, -1, 65535, &o->reset) < 0)
                return 2;
        } else if (strcmp(a, "--backlight") == 0) {
            if (int_option(who, a, v, -1, 65535, &o->backlight) < 0)
                return 2;
        } else if (strcmp(a, "--panel-size") == 0) {
            if (size_option(who, v, &o->panel_w, &o->panel_h) < 0)
                return 2;
        }
    }
    if (o->scene == NULL)
        return usage(prog);
    if (o->panel == NULL && (o->spi || o->chip || o->dc >= 0 || o->panel_w > 0)) {
        fprintf(stderr, "%s render: --spi, --gpiochip, --dc and --panel-size need --panel\n",
                prog);
        return 2;
    }
    if (o->panel != NULL && (o->spi == NULL || o->chip == NULL || o->dc < 0)) {
        fprintf(stderr, "%s render: --panel needs --spi DEV, --gpiochip CHIP and --dc N\n", prog);
        return 2;
    }
    if (o->out == NULL && o->raw == NULL && o->panel == NULL) {
        fprintf(stderr, "%s render: give -o OUT.ppm, --raw OUT.bin or --panel\n", prog);
        return usage(prog);
    }
    if (o->out != NULL && o->raw != NULL && strcmp(o->out, o->raw) == 0) {
        fprintf(stderr, "%s render: -o and --raw name the same file '%s'\n", prog, o->out);
        return 2;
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

/* Everything one `host_sim render` run holds, zeroed first so that
 * render_release can free whatever the steps got to. */
typedef struct {
    const char *prog;
    char who[256];           /* "PROG render", the prefix of output messages */
    options o;
    scene sc;
    int nobj;                /* objects loaded (sc.object_count when done) */
    host_mesh hm[SCENE_MAX_OBJECTS];
    fxl_mesh fm[SCENE_MAX_OBJECTS];
    fxl_state st;
    fxl_program pg[SCENE_MAX_OBJECTS]; /* each object's own program */
    fxl_raster_config cfg;
    fxl_raster r;
    fxl_raster_object obj[SCENE_MAX_OBJECTS];
    void *band;
    uint16_t *depth;
    uint16_t *bins; /* fxl_raster_set_bins: room for every (triangle, band) pair */
    void *vcache;   /* fxl_raster_set_vertex_cache: the scene's vertex_cache */
    sink s;
    out_file of, rf;         /* the PPM, the --raw file */
    char frame_path[OUT_PATH_LEN + 16]; /* of.path while a frame's file is open */
    char raw_path[OUT_PATH_LEN + 16];   /* rf.path likewise */
} render_job;

/* Object k's mesh and compiled program (its own material). Returns 0, or
 * the exit status (message printed). */
static int render_load_object(render_job *j, int k)
{
    char err[SCENE_ERR_LEN + SCENE_PATH_LEN];
    scene *view = malloc(sizeof *view);
    int rc = 0;

    if (view == NULL) {
        fprintf(stderr, "%s render: out of memory\n", j->prog);
        return 1;
    }
    scene_object_scene(&j->sc, k, view);
    if (mesh_from_scene(view, &j->hm[k], err, sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        rc = 2;
    } else if (scene_to_fxl(view, &j->st) != FXL_OK ||
               fxl_compile(&j->st, &j->pg[k]) != FXL_OK) {
        fprintf(stderr, "%s: %s: the library refused the scene\n", j->prog, j->o.scene);
        mesh_free(&j->hm[k]);
        rc = 1;
    }
    free(view);
    return rc;
}

/* The scene file, its meshes and their compiled programs. Returns 0, or
 * the exit status (message printed, nothing left to free). */
static int render_load(render_job *j)
{
    char err[SCENE_ERR_LEN + SCENE_PATH_LEN];
    int k, rc;

    if (scene_load(j->o.scene, &j->sc, err, sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (cli_lights_fit(j->o.scene, &j->sc) < 0)
        return 2;
    if (j->o.band_height > 0)
        j->sc.render.band_height = j->o.band_height;
    if (j->o.vertices > 0)
        j->sc.render.vertices = j->o.vertices - 1;
    if (j->o.panel != NULL)
        j->sc.render.pixel_format = SCENE_PIXEL_RGB565;
    for (k = 0; k < j->sc.object_count; k++) {
        rc = render_load_object(j, k);
        if (rc != 0) {
            while (k-- > 0)
                mesh_free(&j->hm[k]);
            return rc;
        }
    }
    j->nobj = j->sc.object_count;
    return 0;
}

/* --panel: opens it, and the frame takes the panel's size. Returns 0 or 2. */
static int render_open_panel(render_job *j)
{
    char err[SCENE_ERR_LEN + SCENE_PATH_LEN];
    panel_opts po;

    memset(&po, 0, sizeof po);
    po.panel = j->o.panel;
    po.spi_dev = j->o.spi;
    po.gpiochip = j->o.chip;
    po.dc = j->o.dc;
    po.reset = j->o.reset;
    po.backlight = j->o.backlight;
    po.width = j->o.panel_w;
    po.height = j->o.panel_h;
    j->s.pn = panel_open(&po, err, sizeof err);
    if (j->s.pn == NULL) {
        fprintf(stderr, "%s render: %s\n", j->prog, err);
        return 2;
    }
    j->sc.render.width = panel_width(j->s.pn);
    j->sc.render.height = panel_height(j->s.pn);
    return 0;
}

/* The band, depth band, vertex work and PPM row buffers, and the renderer
 * set up on them. Returns 0, 1, or 2 (a band height mono1 cannot use). */
static int render_set_up(render_job *j)
{
    fxl_raster_config *cfg = &j->cfg;
    int k;

    render_config(&j->sc, cfg);
    if (cfg->format == FXL_PIXEL_MONO1 && cfg->band_height % 8 != 0 &&
        cfg->band_height != cfg->height) {
        fprintf(stderr,
                "%s: pixel_format mono1 needs a band height that is a multiple of 8 "
                "(or the image height %d), got %d\n",
                j->o.scene, cfg->height, cfg->band_height);
        return 2;
    }
    j->band = malloc(FXL_RASTER_BAND_BYTES(cfg->width, cfg->band_height, cfg->format));
    j->depth = malloc(FXL_RASTER_DEPTH_BYTES(cfg->width, cfg->band_height));
    j->s.row = malloc((size_t)cfg->width * 3);
    if (j->band == NULL || j->depth == NULL || j->s.row == NULL) {
        fprintf(stderr, "%s render: out of memory\n", j->prog);
        return 1;
    }
    /* FXL_VERTICES_BAND: no work array (the library must not need one) */
    for (k = 0; k < j->nobj && cfg->vertices != FXL_VERTICES_BAND; k++) {
        j->obj[k].work = malloc((size_t)j->hm[k].nv * sizeof *j->obj[k].work);
        if (j->obj[k].work == NULL) {
            fprintf(stderr, "%s render: out of memory\n", j->prog);
            return 1;
        }
    }
    if (fxl_raster_init(&j->r, cfg, j->band, j->depth) != FXL_OK) {
        fprintf(stderr, "%s render: the renderer refused the configuration\n", j->prog);
        return 1;
    }
    {
        /* bins for every pair (at most the 65,535 the library uses): the
         * frame is always drawn from its bins */
        size_t bands = FXL_RASTER_BANDS(cfg->height, cfg->band_height);
        size_t pairs = 0, bytes;
        for (k = 0; k < j->nobj; k++)
            pairs += (size_t)j->hm[k].nt * bands;
        bytes = FXL_RASTER_BIN_BYTES(pairs < 65535u ? pairs : 65535u, bands);
        /* and a carry slot for every triangle (the most a frame can need,
         * to 65,535), so that --stats reports what the frame needs */
        bytes += FXL_RASTER_CARRY_BYTES(pairs / bands < 65535u ? pairs / bands : 65535u);
        size_t vbytes = FXL_RASTER_VCACHE_BYTES(j->sc.render.vertex_cache);
        if (vbytes > 0 && cfg->vertices == FXL_VERTICES_BAND) {
            j->vcache = malloc(vbytes);
            if (j->vcache == NULL ||
                fxl_raster_set_vertex_cache(&j->r, j->vcache, vbytes) != FXL_OK) {
                fprintf(stderr, "%s render: out of memory\n", j->prog);
                return 1;
            }
        }
        j->bins = malloc(bytes);
        if (j->bins == NULL || fxl_raster_set_bins(&j->r, j->bins, bytes) != FXL_OK) {
            fprintf(stderr, "%s render: out of memory\n", j->prog);
            return 1;
        }
    }
    for (k = 0; k < j->nobj; k++) {
        j->fm[k] = mesh_fxl(&j->hm[k]);
        j->obj[k].mesh = &j->fm[k];
        j->obj[k].program = &j->pg[k];
    }
    j->s.format = cfg->format;
    j->s.width = cfg->width;
    return 0;
}

/* --stats: the frame's size and the RAM the library uses for it. */
static void render_print_stats(const render_job *j)
{
    const fxl_raster_config *cfg = &j->cfg;
    size_t band = FXL_RASTER_BAND_BYTES(cfg->width, cfg->band_height, cfg->format);
    size_t depth = FXL_RASTER_DEPTH_BYTES(cfg->width, cfg->band_height);
    size_t work = 0, nv = 0, nt = 0;
    int k;

    for (k = 0; k < j->nobj; k++) {
        nv += j->hm[k].nv;
        nt += j->hm[k].nt;
    }
    if (cfg->vertices != FXL_VERTICES_BAND)
        work = nv * sizeof *j->obj[0].work;

    fprintf(stderr,
            "%s: %dx%d, band %d lines, %lu vertices, %lu triangles; "
            "library RAM: state %lu + colour band %lu + depth band %lu + "
            "vertex work %lu = %lu bytes\n",
            j->o.scene, cfg->width, cfg->height, cfg->band_height,
            (unsigned long)nv, (unsigned long)nt,
            (unsigned long)sizeof j->r, (unsigned long)band,
            (unsigned long)depth, (unsigned long)work,
            (unsigned long)(sizeof j->r + band + depth + work));
}

/* Opens frame `frame`'s own file: the -o name as it is, or numbered when
 * --frames is given. Returns 0 or -1 (message printed). */
static int open_frame_file(render_job *j, out_file *f, const char *name,
                           char *path, size_t len, int frame)
{
    if (!j->o.frames_given)
        snprintf(path, len, "%s", name);
    else if (frame_name(name, frame, j->o.frames, path, len) < 0) {
        fprintf(stderr, "%s: cannot create frame names from '%s': too long\n",
                j->who, name);
        return -1;
    }
    return out_open(f, j->who, path);
}

static int render_open_frame_file(render_job *j, int frame)
{
    return open_frame_file(j, &j->of, j->o.out, j->frame_path,
                           sizeof j->frame_path, frame);
}

/* The exit status of a run stopped by signal `sig`, the shell's 128 + N. */
static int signal_status(int sig)
{
    return 128 + sig;
}

static const char *signal_name(int sig)
{
    return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
}

/* A run that ends early with a panel open: the panel may hold half a frame,
 * so it is left in the defined state (panel_shutdown: backlight off,
 * DISPOFF, SLPIN) as far as the bus still works, and says which. */
static void render_shutdown_panel(render_job *j)
{
    if (j->s.pn == NULL)
        return;
    if (panel_shutdown(j->s.pn) == 0)
        fprintf(stderr, "%s: panel: left off (backlight off, DISPOFF, SLPIN sent)\n", j->who);
    else
        fprintf(stderr, "%s: panel: could not be left off (backlight off, DISPOFF, SLPIN): %s\n",
                j->who, panel_shutdown_error(j->s.pn));
}

/* Draws frame `frame` to its destinations: its modelview, its files
 * (unless an output is one stream, opened by render_frames), the PPM
 * header, the bands, and the commits. Returns 0, 1 (message printed), or
 * 128 + N after signal N (message printed). Nothing is committed for a
 * frame that did not complete. */
static int render_frame(render_job *j, int frame, int stream, int rstream)
{
    double mv[16];
    int rc, k, last = frame == j->o.frames - 1;

    for (k = 0; k < j->nobj; k++) {
        /* object k's model matrix with the scene's camera */
        scene_render rr = j->sc.render;
        memcpy(rr.model, j->sc.object[k].model, sizeof rr.model);
        render_modelview_matrix(&rr, frame, j->o.frames, mv);
        render_mat_fxl(mv, &j->obj[k].modelview);
    }
    if (j->o.out != NULL && !stream && render_open_frame_file(j, frame) < 0)
        return 1;
    if (j->o.raw != NULL && !rstream &&
        open_frame_file(j, &j->rf, j->o.raw, j->raw_path, sizeof j->raw_path,
                        frame) < 0)
        return 1;
    j->s.ppm = j->of.f;
    j->s.raw = j->rf.f;
    if (j->s.ppm != NULL)
        ppm_write_header(j->s.ppm, j->cfg.width, j->cfg.height);
    j->s.failed = 0;
    rc = fxl_raster_draw(&j->r, &j->pg[0], j->obj, (size_t)j->nobj, sink_flush, &j->s);
    if (rc != 0 && j->s.failed != 1) {
        /* the renderer or the panel failed, or a signal came: no file is
         * committed (render_release removes the temporary files) */
        if (j->s.failed == 3) {
            int sig = stop_signal_pending();

            fprintf(stderr, "%s: interrupted by %s in frame %d of 0..%d, before the band at "
                    "line %d: stopped, no output file for this frame\n", j->who,
                    signal_name(sig), frame, j->o.frames - 1, j->s.stop_line);
            return signal_status(sig);
        }
        if (j->s.failed == 2)
            fprintf(stderr, "%s: panel: %s (frame %d of 0..%d)\n", j->who,
                    panel_error(j->s.pn), frame, j->o.frames - 1);
        else
            fprintf(stderr, "%s: renderer error %d\n", j->who, rc);
        return 1;
    }
    if (rc != 0) {
        /* a write failed: out_commit of that file says why (and removes a
         * temporary file); the other output is incomplete: given up */
        if (j->of.f != NULL && ferror(j->of.f)) {
            out_commit(&j->of);
            out_abort(&j->rf);
        } else {
            out_commit(&j->rf);
            out_abort(&j->of);
        }
        return 1;
    }
    if (j->of.f != NULL && (!stream || last) && out_commit(&j->of) < 0)
        return 1;
    if (j->rf.f != NULL && (!rstream || last) && out_commit(&j->rf) < 0)
        return 1;
    return 0;
}

/* Every frame. A stream (standard output, a device, a FIFO) gets every
 * frame, one PPM (or raw frame) after the other (a netpbm multi-image
 * stream); a regular file name gets one file a frame when --frames is
 * given. Returns 0 or 1. */
static int render_frames(render_job *j)
{
    int frame, rc, stream = j->o.out != NULL && out_is_stream(j->o.out),
               rstream = j->o.raw != NULL && out_is_stream(j->o.raw);

    if (stream && out_open(&j->of, j->who, j->o.out) < 0)
        return 1;
    if (rstream && out_open(&j->rf, j->who, j->o.raw) < 0)
        return 1;
    for (frame = 0; frame < j->o.frames; frame++) {
        if (stop_signal_pending()) { /* between frames */
            fprintf(stderr, "%s: interrupted by %s before frame %d of 0..%d: stopped\n",
                    j->who, signal_name(stop_signal_pending()), frame, j->o.frames - 1);
            return signal_status(stop_signal_pending());
        }
        rc = render_frame(j, frame, stream, rstream);
        if (rc != 0)
            return rc;
    }
    return 0;
}

static void render_release(render_job *j)
{
    int k;

    out_abort(&j->of); /* after a commit: nothing left to do */
    out_abort(&j->rf);
    free(j->band);
    free(j->depth);
    free(j->bins);
    free(j->vcache);
    for (k = 0; k < j->nobj; k++) {
        free(j->obj[k].work);
        mesh_free(&j->hm[k]);
    }
    free(j->s.row);
    panel_close(j->s.pn);
}

int render_main(const char *prog, int argc, char **argv)
{
    render_job j;
    int rc;

    memset(&j, 0, sizeof j);
    j.prog = prog;
    snprintf(j.who, sizeof j.who, "%s render", prog);
    rc = parse_options(prog, j.who, argc, argv, &j.o);
    if (rc == 0 && stop_signal_install() != 0) {
        fprintf(stderr, "%s: cannot install the SIGINT/SIGTERM handler\n", j.who);
        rc = 1;
    }
    if (rc == 0)
        rc = render_load(&j);
    if (rc != 0)
        return rc; /* nothing allocated yet */
    if (j.o.panel != NULL)
        rc = render_open_panel(&j);
    if (rc == 0)
        rc = render_set_up(&j);
    if (rc == 0 && j.o.stats)
        render_print_stats(&j);
    if (rc == 0) {
        rc = render_frames(&j);
        if (rc != 0)
            render_shutdown_panel(&j);
    }
    if (rc == 0 && j.o.stats)
        /* measured by the library while drawing: the bins a firmware
         * drawing the same frame must give (fxl_raster_bins_needed) */
        fprintf(stderr, "%s: the last frame needed %lu bytes of bins "
                        "(fxl_raster_bins_needed); vertex cache %lu bytes\n",
                j.o.scene, (unsigned long)fxl_raster_bins_needed(&j.r),
                (unsigned long)(j.vcache ? FXL_RASTER_VCACHE_BYTES(j.sc.render.vertex_cache) : 0));
    render_release(&j);
    return rc;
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
