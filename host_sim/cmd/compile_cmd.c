/*
 * compile_cmd.c - `host_sim compile SCENE [-o OUT.c|-] [--name NAME]
 * [--state|--state-only] [--mul64 0|1 | --mcu CORE]`: the command line,
 * the target, and the output file (the emitter is compile.c).
 *
 * The program depends on the library's FXL_MUL64 setting (fxl_config.h: 0
 * by default on armv6-m and armv8-m.base, 1 elsewhere). Without a target
 * option the program is the host library's (FXL_MUL64 as host_sim was
 * built, normally 1); --mul64 N or --mcu CORE compiles it as a target of
 * that setting does (compile_target.c), so one host_sim serves every core.
 * The file says which setting it was made for and stops a firmware build
 * of the other one with #error.
 */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "emit/compile.h"
#include "io/output.h"
#include "scene/scene_fxl.h"
#include "scene/scene_parse.h"

/* The cores and their FXL_MUL64 default (fxl_config.h): armv6-m and
 * armv8-m.base have no 32x32->64 multiply instruction. */
static const struct {
    const char *name;
    int mul64;
} mcus[] = {
    {"cortex-m0", 0},  {"cortex-m0plus", 0}, {"cortex-m1", 0},
    {"cortex-m23", 0}, {"cortex-m3", 1},     {"cortex-m4", 1},
    {"cortex-m4f", 1}, {"cortex-m7", 1},     {"cortex-m33", 1},
    {"cortex-m55", 1}, {"rv32imac", 1},      {"rv32im", 1},
};

/* base name of path without extension, as a C identifier */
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
    if (!*s || isdigit((unsigned char)*s))
        return 0;
    for (; *s; s++)
        if (!isalnum((unsigned char)*s) && *s != '_')
            return 0;
    return 1;
}

static int usage(const char *prog)
{
    fprintf(stderr, "usage: %s compile SCENE_FILE [-o OUT.c|-] [--name NAME] [--state|--state-only] "
                    "[--mul64 0|1 | --mcu CORE]\n", prog);
    return 2;
}

/* -1 when name is not a known core (message printed) */
static int mcu_mul64(const char *who, const char *name)
{
    size_t i;

    for (i = 0; i < sizeof mcus / sizeof mcus[0]; i++)
        if (strcmp(name, mcus[i].name) == 0)
            return mcus[i].mul64;
    fprintf(stderr, "%s: unknown --mcu '%s' (known:", who, name);
    for (i = 0; i < sizeof mcus / sizeof mcus[0]; i++)
        fprintf(stderr, " %s", mcus[i].name);
    fprintf(stderr, "; or give --mul64 0|1)\n");
    return -1;
}

int compile_main(const char *prog, int argc, char **argv)
{
    const char *in = NULL, *out = "-", *name = NULL;
    const char *target_opt = NULL, *target = NULL;
    char err[SCENE_ERR_LEN], nbuf[64], who[256];
    int with_state = 0, mul64 = -1, i;
    scene sc;
    fxl_state st;
    fxl_program pg;
    fxl_status rc;
    out_file of;
    FILE *o;

    snprintf(who, sizeof who, "%s compile", prog);
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--state") == 0) {
            with_state = 1;
        } else if (strcmp(a, "--state-only") == 0) {
            with_state = 2;
        } else if (strcmp(a, "-o") == 0 || strcmp(a, "--name") == 0 ||
                   strcmp(a, "--mul64") == 0 || strcmp(a, "--mcu") == 0) {
            const char *v = i + 1 < argc ? argv[++i] : NULL;
            int m;
            if (v == NULL) {
                fprintf(stderr, "%s: %s needs a value\n", who, a);
                return 2;
            }
            if (strcmp(a, "-o") == 0)
                out = v;
            else if (strcmp(a, "--name") == 0)
                name = v;
            else if (strcmp(a, "--mul64") == 0) {
                if (strcmp(v, "0") != 0 && strcmp(v, "1") != 0) {
                    fprintf(stderr, "%s: --mul64 must be 0 or 1, got '%s'\n", who, v);
                    return 2;
                }
                m = v[0] - '0';
                if (mul64 >= 0 && m != mul64) {
                    fprintf(stderr, "%s: %s %s contradicts the target given before\n", who, a, v);
                    return 2;
                }
                mul64 = m;
            } else {
                m = mcu_mul64(who, v);
                if (m < 0)
                    return 2;
                if (mul64 >= 0 && m != mul64) {
                    fprintf(stderr, "%s: --mcu %s (FXL_MUL64=%d) contradicts the target given before\n", who, v, m);
                    return 2;
                }
                mul64 = m;
            }
            if (strcmp(a, "--mul64") == 0 || strcmp(a, "--mcu") == 0) {
                target_opt = a; /* the last one, for the file's first line */
                target = v;
            }
        } else if (a[0] == '-') {
            fprintf(stderr, "%s: unknown option '%s'\n", who, a);
            return usage(prog);
        } else if (in == NULL) {
            in = a;
        } else {
            return usage(prog);
        }
    }
    if (in == NULL)
        return usage(prog);
    if (!name) {
        default_name(in, nbuf, sizeof nbuf);
        name = nbuf;
    }
    if (!valid_name(name)) {
        fprintf(stderr, "%s: --name %s is not a C identifier\n", prog, name);
        return 2;
    }
    if (compile_check_layout() < 0)
        return 1;
    if (scene_load(in, &sc, err, sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    for (i = FXL_MAX_LIGHTS; i < SCENE_MAX_LIGHTS; i++)
        if (sc.light[i].enabled) {
            fprintf(stderr, "%s: light %d is used, but the library was built with FXL_MAX_LIGHTS=%d\n",
                    in, i, FXL_MAX_LIGHTS);
            return 2;
        }
    memset(&st, 0, sizeof st);
    memset(&pg, 0, sizeof pg);
    rc = scene_to_fxl(&sc, &st);
    if (rc == FXL_OK)
        rc = mul64 < 0 ? fxl_compile(&st, &pg) : compile_for_mul64(mul64, &st, &pg);
    if (rc != FXL_OK) {
        fprintf(stderr, "%s: %s: the library refused the scene (status %d)\n", prog, in, (int)rc);
        return 1;
    }
    if (mul64 < 0)
        mul64 = FXL_MUL64;
    /* without -o the file goes to standard output, as with -o - */
    if (out_open(&of, who, out) < 0)
        return 1;
    o = of.f;
    fprintf(o, "/* Generated by `host_sim compile %s%s%s%s%s`: do not edit, regenerate.\n"
               " * The lighting of this scene compiled by fxl_compile() for\n"
               " * fxl_shade(&%s_program, ...): const, so it lives in flash and needs no\n"
               " * set-up at run time (%u light%s compiled). */\n",
            in, target ? " " : "", target ? target_opt : "", target ? " " : "",
            target ? target : "", name, (unsigned)pg.nlights, pg.nlights == 1 ? "" : "s");
    fputs("#include <stdint.h>\n#include \"fixlight/fixlight.h\"\n\n", o);
    if (with_state != 2) {
        /* The program depends on the library's build options (FXL_MUL64 sets
         * the accumulator scale, and is 0 by default on armv6-m) and layout:
         * refuse to build against a library that differs from this one. */
        fprintf(o, "/* Made for a library built with these options (FXL_MUL64=%d: the default\n"
                   " * on %s). For the other setting regenerate with\n"
                   " * `host_sim compile --mcu CORE` or `--mul64 0|1`; the other options must\n"
                   " * match the host_sim build (CFLAGS=-DFXL_...=N). */\n"
                   "#if FXL_MAX_LIGHTS != %d || FXL_MUL64 != %d || FXL_ROUND != %d || FXL_RSQRT_STEPS != %d || \\\n"
                   "    FXL_POW_LOG_BITS != %d || FXL_POW_EXP_BITS != %d\n"
                   "#error \"%s: generated for other fixlight build options: regenerate (host_sim compile --mcu CORE or --mul64 0|1)\"\n"
                   "#endif\n"
                   "typedef char %s_layout_check[sizeof(fxl_program) == %lu ? 1 : -1];\n\n",
                mul64, mul64 ? "Cortex-M3/M4/M7/M33, RV32IM" : "Cortex-M0/M0+/M1/M23",
                FXL_MAX_LIGHTS, mul64, FXL_ROUND, FXL_RSQRT_STEPS, FXL_POW_LOG_BITS, FXL_POW_EXP_BITS,
                name, name, (unsigned long)sizeof(fxl_program));
        compile_emit_program(o, name, &pg);
    }
    if (with_state) {
        if (with_state != 2)
            fputc('\n', o);
        compile_emit_state(o, name, &st);
    }
    return out_commit(&of) < 0 ? 1 : 0;
}
