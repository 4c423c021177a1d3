/*
 * scene_params.c - see scene_params.h: fixlight/fxl_params.h expanded once
 * for host code.
 */
#include <string.h>

#include "fixlight/fxl_params.h"
#include "scene/scene_params.h"

#define D4(a, b, c, d) {a, b, c, d}
#define LIM3(lo, hi, also) lo, hi, also
#define LIGHT_ROW(P, GL, W, F, N, K, R, LIM, D, D0)                                      \
    {W, P, N, K, R, LIM3 LIM, offsetof(fxl_light, F), offsetof(scene_light, F), D4 D, D4 D0},
#define MATERIAL_ROW(P, GL, W, F, N, K, R, LIM, D)                                       \
    {W, P, N, K, R, LIM3 LIM, offsetof(fxl_material, F), offsetof(scene_material, F), D4 D, D4 D},
#define MODEL_ROW(P, GL, W, F, N, K, R, LIM, D)                                          \
    {W, P, N, K, R, LIM3 LIM, offsetof(fxl_state, F), offsetof(scene, F), D4 D, D4 D},

static const scene_param light_rows[] = {FXL_LIGHT_PARAMS(LIGHT_ROW)};
static const scene_param material_rows[] = {FXL_MATERIAL_PARAMS(MATERIAL_ROW)};
static const scene_param model_rows[] = {FXL_MODEL_PARAMS(MODEL_ROW)};

#define NROWS(t) (sizeof(t) / sizeof((t)[0]))
const scene_param_table scene_light_params = {light_rows, NROWS(light_rows)};
const scene_param_table scene_material_params = {material_rows, NROWS(material_rows)};
const scene_param_table scene_model_params = {model_rows, NROWS(model_rows)};

const scene_param *scene_param_find(const scene_param_table *t, const char *word)
{
    size_t j;

    for (j = 0; j < t->n; j++)
        if (strcmp(t->row[j].word, word) == 0)
            return &t->row[j];
    return NULL;
}

int scene_param_count(const scene_param *p)
{
    return p->n * p->names;
}

int scene_param_is_int(const scene_param *p)
{
    return p->range == FXL_PR_BOOL || p->range == FXL_PR_CHOICE;
}

double *scene_param_doubles(void *scene_struct, const scene_param *p)
{
    return scene_param_is_int(p) ? NULL
                                 : (double *)(void *)((unsigned char *)scene_struct + p->scene_off);
}

const double *scene_param_cdoubles(const void *scene_struct, const scene_param *p)
{
    return scene_param_is_int(p)
               ? NULL
               : (const double *)(const void *)((const unsigned char *)scene_struct + p->scene_off);
}

fxl_fixed *scene_param_fixed(void *fxl_struct, const scene_param *p)
{
    return scene_param_is_int(p) ? NULL
                                 : (fxl_fixed *)(void *)((unsigned char *)fxl_struct + p->fxl_off);
}

const fxl_fixed *scene_param_cfixed(const void *fxl_struct, const scene_param *p)
{
    return scene_param_is_int(p)
               ? NULL
               : (const fxl_fixed *)(const void *)((const unsigned char *)fxl_struct + p->fxl_off);
}

int *scene_param_int(void *scene_struct, const scene_param *p)
{
    return scene_param_is_int(p) ? (int *)(void *)((unsigned char *)scene_struct + p->scene_off)
                                 : NULL;
}

const int *scene_param_cint(const void *scene_struct, const scene_param *p)
{
    return scene_param_is_int(p)
               ? (const int *)(const void *)((const unsigned char *)scene_struct + p->scene_off)
               : NULL;
}

const uint8_t *scene_param_cbyte(const void *fxl_struct, const scene_param *p)
{
    return scene_param_is_int(p) ? (const uint8_t *)fxl_struct + p->fxl_off : NULL;
}
