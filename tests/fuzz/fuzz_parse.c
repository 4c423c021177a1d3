/*
 * fuzz_parse.c - libFuzzer target 1: the scene parser and the samples
 * parser (host_sim/scene/scene_parse.c) on arbitrary text.
 *
 * Input: a scene file, optionally followed by a line "%%samples" and a
 * samples file. The scene part goes to scene_read() (through fmemopen),
 * the samples part to samples_load() (through a temporary file, as the
 * function reads a path). The error buffer is sometimes tiny (1..40 bytes)
 * or NULL, to exercise message truncation. Checked (abort() = finding):
 *   - on success, every number of the scene is finite and |x| < 32768, every
 *     value is within its GL range (scene-format.md), and the scene is
 *     accepted by the library (scene_to_fxl() == FXL_OK, or FXL_ERR_INDEX
 *     only for a light the build has no slot for) and compiles;
 *   - on error, the message is NUL-terminated within the buffer, one line,
 *     and starts with "NAME:LINE: " (or "NAME: " for a read error);
 *   - samples: on success every number is finite, |x| < 32768, the colour is
 *     1 1 1 1 unless colour material; each sample lit by the library has
 *     every channel in [0, 1]. On error *out is NULL and *count 0.
 * The sanitizers catch out-of-bounds accesses, leaks, overflows.
 */
#define _GNU_SOURCE 1
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fixlight/fixlight.h"
#include "scene/scene.h"
#include "scene/scene_fxl.h"
#include "scene/scene_parse.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FAIL(...)                                                              \
    do {                                                                       \
        fprintf(stderr, "fuzz_parse: " __VA_ARGS__);                           \
        fprintf(stderr, "\n");                                                 \
        abort();                                                               \
    } while (0)

static const char SCENE_NAME[] = "<fuzz-scene>";
static char samples_path[256];
static unsigned long stat_scenes_ok, stat_samples_ok, stat_samples;

static void remove_tmp(void)
{
    if (samples_path[0])
        unlink(samples_path);
}

static const char *tmp_path(void)
{
    if (!samples_path[0]) {
        const char *dir = getenv("TMPDIR");
        int fd;
        snprintf(samples_path, sizeof samples_path, "%s/fuzz_parse.XXXXXX",
                 dir && *dir ? dir : "/tmp");
        fd = mkstemp(samples_path);
        if (fd < 0)
            FAIL("cannot create a temporary file");
        close(fd);
        atexit(remove_tmp);
    }
    return samples_path;
}

static void check_num(double v, const char *what)
{
    if (!isfinite(v) || !(fabs(v) < 32768.0))
        FAIL("accepted %s = %g: not finite or beyond the Q16.16 range", what, v);
}

static void check_nums(const double *v, int n, const char *what)
{
    int i;
    for (i = 0; i < n; i++)
        check_num(v[i], what);
}

static void check_scene(const scene *sc)
{
    int i, f;
    check_nums(sc->model_ambient, 4, "model ambient");
    if ((sc->local_viewer & ~1) || (sc->two_side & ~1) ||
        (sc->separate_specular & ~1))
        FAIL("accepted a model flag other than 0/1");
    if (sc->color_material < 0 || sc->color_material > 5 ||
        sc->color_material_face < 1 || sc->color_material_face > 3)
        FAIL("accepted color_material %d face %d", sc->color_material,
             sc->color_material_face);
    for (f = 0; f < 2; f++) {
        const scene_material *m = &sc->material[f];
        check_nums(m->ambient, 4, "material ambient");
        check_nums(m->diffuse, 4, "material diffuse");
        check_nums(m->specular, 4, "material specular");
        check_nums(m->emission, 4, "material emission");
        if (!(m->shininess >= 0.0 && m->shininess <= 128.0))
            FAIL("accepted shininess %g", m->shininess);
    }
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        const scene_light *l = &sc->light[i];
        check_nums(l->ambient, 4, "light ambient");
        check_nums(l->diffuse, 4, "light diffuse");
        check_nums(l->specular, 4, "light specular");
        check_nums(l->position, 4, "light position");
        check_nums(l->spot_direction, 3, "spot_direction");
        if (!(l->spot_exponent >= 0.0 && l->spot_exponent <= 128.0))
            FAIL("accepted spot_exponent %g", l->spot_exponent);
        if (!((l->spot_cutoff >= 0.0 && l->spot_cutoff <= 90.0) ||
              l->spot_cutoff == 180.0))
            FAIL("accepted spot_cutoff %g", l->spot_cutoff);
        if (!(l->attenuation[0] >= 0.0 && l->attenuation[1] >= 0.0 &&
              l->attenuation[2] >= 0.0) ||
            (scene_fixed(l->attenuation[0]) == 0 &&
             scene_fixed(l->attenuation[1]) == 0 &&
             scene_fixed(l->attenuation[2]) == 0))
            FAIL("accepted attenuation %g %g %g", l->attenuation[0],
                 l->attenuation[1], l->attenuation[2]);
    }
}

static void check_message(const char *err, size_t errlen, const char *name,
                          int with_line)
{
    size_t len, nl = strlen(name);
    if (err == NULL || errlen == 0)
        return;
    len = strnlen(err, errlen);
    if (len >= errlen)
        FAIL("error message not NUL-terminated within its %zu bytes", errlen);
    if (errlen < SCENE_ERR_LEN)
        return; /* cut: only the termination is checked */
    if (len == 0)
        FAIL("error without a message");
    if (strchr(err, '\n'))
        FAIL("error message has a newline: '%s'", err);
    if (strncmp(err, name, nl) != 0 || err[nl] != ':')
        FAIL("error message does not start with '%s:': '%s'", name, err);
    if (with_line) {
        const char *p = err + nl + 1;
        if (*p >= '1' && *p <= '9') {
            while (*p >= '0' && *p <= '9')
                p++;
            if (p[0] != ':' || p[1] != ' ')
                FAIL("error message has no 'LINE: ': '%s'", err);
        } else if (strncmp(p, " cannot read", 12) != 0) {
            FAIL("error message has no line number: '%s'", err);
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char sep[] = "\n%%samples\n";
    const uint8_t *samp = NULL;
    size_t scene_len = size, samp_len = 0, i, errlen, n = 0;
    char *err = NULL;
    scene sc;
    scene_sample *s = (scene_sample *)1;
    FILE *f;
    int rc, parsed;

    for (i = 0; i + sizeof sep - 1 <= size; i++) {
        if (memcmp(data + i, sep, sizeof sep - 1) == 0) {
            scene_len = i + 1; /* keep the scene's last newline */
            samp = data + i + sizeof sep - 1;
            samp_len = size - (size_t)(samp - data);
            break;
        }
    }
    /* the error buffer: usually full size, sometimes tiny or NULL */
    errlen = size % 7 == 3 ? 1 + size % 40 : SCENE_ERR_LEN;
    if (size % 11 != 5) {
        err = malloc(errlen);
        if (err == NULL)
            return 0;
        memset(err, 'x', errlen);
    }

    f = scene_len ? fmemopen((void *)data, scene_len, "r") : fopen("/dev/null", "r");
    if (f == NULL)
        FAIL("fmemopen failed");
    rc = scene_read(f, SCENE_NAME, &sc, err, err ? errlen : 0);
    fclose(f);
    parsed = rc == 0;
    if (rc != 0 && rc != -1)
        FAIL("scene_read returned %d", rc);
    if (parsed) {
        fxl_state st;
        fxl_program pg;
        fxl_status fs;
        int unfit = 0;
        stat_scenes_ok++;
        check_scene(&sc);
        for (i = FXL_MAX_LIGHTS; i < SCENE_MAX_LIGHTS; i++)
            unfit |= sc.light[i].enabled;
        fs = scene_to_fxl(&sc, &st);
        if (fs != FXL_OK && !(unfit && fs == FXL_ERR_INDEX))
            FAIL("the library refused a parsed scene (status %d)", (int)fs);
        if (fs == FXL_OK && fxl_compile(&st, &pg) != FXL_OK)
            FAIL("fxl_compile refused a parsed scene");
        parsed = fs == FXL_OK;
        if (parsed && samp_len > 0) {
            /* the samples part */
            const char *path = tmp_path();
            FILE *o = fopen(path, "w");
            if (o == NULL || fwrite(samp, 1, samp_len, o) != samp_len ||
                fclose(o) != 0)
                FAIL("cannot write %s", path);
            if (err)
                memset(err, 'x', errlen);
            rc = samples_load(path, &sc, &s, &n, err, err ? errlen : 0);
            if (rc != 0) {
                if (rc != -1 || s != NULL || n != 0)
                    FAIL("samples_load error: rc %d, out %p, count %zu", rc,
                         (void *)s, n);
                check_message(err, errlen, path, 1);
            } else {
                stat_samples_ok++;
                if ((n == 0) != (s == NULL))
                    FAIL("samples_load: count %zu with out %p", n, (void *)s);
                for (i = 0; i < n; i++) {
                    fxl_vec3 p, nn;
                    fxl_color vc, fr, bk;
                    int k;
                    check_nums(s[i].pos, 3, "sample position");
                    check_nums(s[i].normal, 3, "sample normal");
                    check_nums(s[i].color, 4, "sample colour");
                    if (sc.color_material == SCENE_CM_NONE &&
                        (s[i].color[0] != 1.0 || s[i].color[1] != 1.0 ||
                         s[i].color[2] != 1.0 || s[i].color[3] != 1.0))
                        FAIL("a vertex colour without colour material");
                    scene_sample_fxl(&s[i], &p, &nn, &vc);
                    if (fxl_shade(&pg, &p, &nn, &vc, &fr, &bk) != FXL_OK)
                        FAIL("fxl_shade failed on a parsed sample");
                    for (k = 0; k < 8; k++) {
                        const fxl_color *c = k < 4 ? &fr : &bk;
                        fxl_fixed v = (k & 3) == 0 ? c->r : (k & 3) == 1 ? c->g
                                      : (k & 3) == 2 ? c->b : c->a;
                        if (v < 0 || v > FXL_ONE)
                            FAIL("sample %zu channel %d = %ld outside [0, 1]",
                                 i, k, (long)v);
                    }
                }
                stat_samples += n;
                free(s);
            }
        }
    } else {
        check_message(err, errlen, SCENE_NAME, 1);
    }
    free(err);
    return 0;
}

void fuzz_target_summary(FILE *o);
void fuzz_target_summary(FILE *o)
{
    fprintf(o, "fuzz_parse: %lu scenes accepted, %lu samples files accepted "
               "(%lu samples)\n", stat_scenes_ok, stat_samples_ok, stat_samples);
}
