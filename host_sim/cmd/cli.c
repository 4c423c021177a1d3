/*
 * cli.c - option values and scene limits checked the same way by every
 * host_sim command (cli.h).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

#include "fixlight/fixlight.h"
#include "cmd/cli.h"

int cli_int(const char *who, const char *opt, const char *v, long lo, long hi,
            long *out)
{
    char *end;
    long n;

    errno = 0;
    n = v ? strtol(v, &end, 10) : 0;
    /* errno: ERANGE beyond long, which would otherwise read as LONG_MAX */
    if (v == NULL || *v == '\0' || *end != '\0' || errno || n < lo || n > hi) {
        fprintf(stderr, "%s: %s needs an integer %ld..%ld, got '%s'\n", who,
                opt, lo, hi, v ? v : "");
        return -1;
    }
    *out = n;
    return 0;
}

int cli_lights_fit(const char *path, const scene *sc)
{
    int i;

    for (i = FXL_MAX_LIGHTS; i < SCENE_MAX_LIGHTS; i++)
        if (sc->light[i].enabled) {
            fprintf(stderr, "%s: light %d is used, but the library was built "
                            "with FXL_MAX_LIGHTS=%d\n",
                    path, i, FXL_MAX_LIGHTS);
            return -1;
        }
    return 0;
}
