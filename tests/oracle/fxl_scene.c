/*
 * fxl_scene.c - fxl_state (Q16.16) to scene (double); see fxl_scene.h.
 */
#include <string.h>

#include "oracle/fxl_scene.h"
#include "scene/scene_params.h"

static double d(fxl_fixed v)
{
    return (double)v / 65536.0;
}

/* every row of table t: the library's values at fxl_base to doubles at
 * scene_base (the model's int rows: 0 or 1) */
static void rows_to_scene(const scene_param_table *t, const void *fxl_base, void *scene_base)
{
    size_t j;
    int k;
    for (j = 0; j < t->n; j++) {
        const scene_param *p = &t->row[j];
        const fxl_fixed *v = scene_param_cfixed(fxl_base, p);
        double *o = scene_param_doubles(scene_base, p);
        if (v == NULL) {
            *scene_param_int(scene_base, p) = *scene_param_cbyte(fxl_base, p) != 0;
            continue;
        }
        for (k = 0; k < scene_param_count(p); k++)
            o[k] = d(v[k]);
    }
}

/* every row of table t equal in a and b */
static int rows_equal(const scene_param_table *t, const void *a, const void *b)
{
    size_t j;
    for (j = 0; j < t->n; j++) {
        const scene_param *p = &t->row[j];
        const fxl_fixed *x = scene_param_cfixed(a, p), *y = scene_param_cfixed(b, p);
        if (x == NULL) {
            if (*scene_param_cbyte(a, p) != *scene_param_cbyte(b, p))
                return 0;
        } else if (memcmp(x, y, sizeof *x * (size_t)scene_param_count(p)) != 0) {
            return 0;
        }
    }
    return 1;
}

void fxl_state_to_scene(const fxl_state *st, scene *sc)
{
    unsigned i, f;

    scene_defaults(sc);
    rows_to_scene(&scene_model_params, st, sc);
    sc->color_material = st->color_material;
    sc->color_material_face = st->color_material_face;
    for (f = 0; f < 2; f++)
        rows_to_scene(&scene_material_params, &st->material[f], &sc->material[f]);
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        scene_light *o = &sc->light[i];
        if (i >= FXL_MAX_LIGHTS) {
            o->enabled = 0;
            continue;
        }
        o->enabled = st->light[i].enabled != 0;
        rows_to_scene(&scene_light_params, &st->light[i], o);
    }
}

int fxl_state_equal(const fxl_state *a, const fxl_state *b)
{
    unsigned i, f;

    if (!rows_equal(&scene_model_params, a, b) || a->normalize != b->normalize ||
        a->color_material != b->color_material)
        return 0;
    if (a->color_material != FXL_NONE &&
        a->color_material_face != b->color_material_face)
        return 0;
    for (f = 0; f < 2; f++)
        if (!rows_equal(&scene_material_params, &a->material[f], &b->material[f]))
            return 0;
    for (i = 0; i < FXL_MAX_LIGHTS; i++)
        if (a->light[i].enabled != b->light[i].enabled ||
            !rows_equal(&scene_light_params, &a->light[i], &b->light[i]))
            return 0;
    return 1;
}

static void p4(FILE *o, const char *what, const double v[4])
{
    fprintf(o, "%s %.17g %.17g %.17g %.17g\n", what, v[0], v[1], v[2], v[3]);
}

/* one statement a row of table t: "WHAT WORD V..." */
static void print_rows(FILE *o, const char *what, const scene_param_table *t, const void *base)
{
    size_t j;
    int k;
    for (j = 0; j < t->n; j++) {
        const double *v = scene_param_cdoubles(base, &t->row[j]);
        fprintf(o, "%s %s", what, t->row[j].word);
        for (k = 0; k < scene_param_count(&t->row[j]); k++)
            fprintf(o, " %.17g", v[k]);
        fputc('\n', o);
    }
}

void scene_print(FILE *o, const scene *sc)
{
    static const char *const cm[] = { "none", "ambient", "diffuse", "specular",
                                      "emission", "ambient_and_diffuse" };
    static const char *const face[] = { "both", "front", "back", "both" };
    static const char *const side[2] = { "front", "back" };
    char buf[64];
    int i;

    p4(o, "model ambient", sc->model_ambient);
    fprintf(o, "model local_viewer %d\nmodel two_side %d\nmodel color_control %s\n",
            sc->local_viewer, sc->two_side,
            sc->separate_specular ? "separate" : "single");
    if (sc->color_material > 0 && sc->color_material <= 5)
        fprintf(o, "color_material %s %s\n", face[sc->color_material_face & 3],
                cm[sc->color_material]);
    for (i = 0; i < 2; i++) {
        snprintf(buf, sizeof buf, "material %s", side[i]);
        print_rows(o, buf, &scene_material_params, &sc->material[i]);
    }
    for (i = 0; i < SCENE_MAX_LIGHTS; i++) {
        if (!sc->light[i].enabled)
            continue;
        snprintf(buf, sizeof buf, "light %d", i);
        print_rows(o, buf, &scene_light_params, &sc->light[i]);
    }
}
