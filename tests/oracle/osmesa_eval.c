/*
 * osmesa_eval.c - `osmesa_eval SCENE [SAMPLES]`: the `eval` contract of
 * docs/scene-format.md, lit by OSMesa instead of fixlight, so its output
 * can be diffed with `host_sim eval SCENE SAMPLES` line by line.
 * Exit status: 0 ok, 2 bad input (FILE:LINE: message), 3 OSMesa failure.
 */
#include <stdio.h>
#include <stdlib.h>

#include "oracle/osmesa_oracle.h"
#include "scene/scene_parse.h"

int main(int argc, char **argv)
{
    char err[SCENE_ERR_LEN], drv[256];
    scene sc;
    scene_sample *s = NULL;
    size_t n = 0, i;
    double (*front)[4], (*back)[4];

    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: %s SCENE [SAMPLES|-]\n", argv[0]);
        return 2;
    }
    if (scene_load(argv[1], &sc, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (samples_load(argc > 2 ? argv[2] : NULL, &sc, &s, &n, err,
                     sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (osm_init(drv, sizeof drv, err, sizeof err) != 0) {
        fprintf(stderr, "osmesa_eval: %s\n", err);
        return 3;
    }
    front = malloc(sizeof *front * (n ? n : 1));
    back = malloc(sizeof *back * (n ? n : 1));
    if (!front || !back) {
        fprintf(stderr, "osmesa_eval: out of memory\n");
        return 3;
    }
    if (osm_shade(&sc, s, n, front, back) != 0) {
        fprintf(stderr, "osmesa_eval: OpenGL error while lighting\n");
        return 3;
    }
    for (i = 0; i < n; i++) {
        printf("%.6f %.6f %.6f %.6f", front[i][0], front[i][1], front[i][2],
               front[i][3]);
        if (sc.two_side)
            printf(" %.6f %.6f %.6f %.6f", back[i][0], back[i][1],
                   back[i][2], back[i][3]);
        putchar('\n');
    }
    free(front);
    free(back);
    free(s);
    osm_shutdown();
    return fflush(stdout) == 0 ? 0 : 3;
}
