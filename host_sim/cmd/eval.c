/*
 * eval.c - `host_sim eval SCENE [SAMPLES]`.
 *
 * Everything is read and checked before anything is printed: on an error
 * standard output stays empty and the exit status is 2.
 */
#include <stdio.h>
#include <stdlib.h>

#include "cmd/eval.h"
#include "scene/scene_fxl.h"
#include "scene/scene_parse.h"

static void print_color(const fxl_color *c, int first)
{
    printf("%s%.6f %.6f %.6f %.6f", first ? "" : " ", c->r / 65536.0,
           c->g / 65536.0, c->b / 65536.0, c->a / 65536.0);
}

int eval_main(const char *prog, int argc, char **argv)
{
    char err[SCENE_ERR_LEN];
    scene sc;
    scene_sample *s = NULL;
    size_t n = 0, i;
    fxl_state st;
    fxl_program pg;
    fxl_color *out;
    fxl_status rc;

    if (argc < 1 || argc > 2) {
        fprintf(stderr, "usage: %s eval SCENE_FILE [SAMPLES_FILE|-]\n",
                prog);
        return 2;
    }
    if (scene_load(argv[0], &sc, err, sizeof err) < 0 ||
        samples_load(argc > 1 ? argv[1] : NULL, &sc, &s, &n, err,
                     sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    for (i = FXL_MAX_LIGHTS; i < SCENE_MAX_LIGHTS; i++) {
        if (sc.light[i].enabled) {
            fprintf(stderr,
                    "%s: light %lu is used, but the library was built with "
                    "FXL_MAX_LIGHTS=%d\n",
                    argv[0], (unsigned long)i, FXL_MAX_LIGHTS);
            free(s);
            return 2;
        }
    }
    rc = scene_to_fxl(&sc, &st);
    if (rc == FXL_OK)
        rc = fxl_compile(&st, &pg);
    if (rc != FXL_OK) {
        fprintf(stderr, "%s: %s: the library refused the scene (status %d)\n",
                prog, argv[0], (int)rc);
        free(s);
        return 1;
    }

    /* Shade everything first, print afterwards. */
    out = malloc((n ? n : 1) * 2 * sizeof *out);
    if (out == NULL) {
        fprintf(stderr, "%s: out of memory\n", prog);
        free(s);
        return 1;
    }
    for (i = 0; i < n; i++) {
        fxl_vec3 p, nrm;
        fxl_color vc;

        scene_sample_fxl(&s[i], &p, &nrm, &vc);
        rc = fxl_shade(&pg, &p, &nrm, &vc, &out[2 * i], &out[2 * i + 1]);
        if (rc != FXL_OK) {
            fprintf(stderr, "%s: fxl_shade failed (status %d)\n", prog,
                    (int)rc);
            free(out);
            free(s);
            return 1;
        }
    }
    for (i = 0; i < n; i++) {
        print_color(&out[2 * i], 1);
        if (sc.two_side)
            print_color(&out[2 * i + 1], 0);
        putchar('\n');
    }
    free(out);
    free(s);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "%s: error writing the output\n", prog);
        return 1;
    }
    return 0;
}
