/*
 * scene_params.h - the lighting parameters of fixlight/fxl_params.h as
 * host code walks them: for each row, its field in the library's struct
 * (fxl_light, fxl_material, fxl_state) and in the scene's (scene_light,
 * scene_material, scene; same names), how many values, and GL's default.
 * Used by the scene parser (scene_parse.c: statement words, ranges), the
 * scene's defaults (scene.c), the scene-to-state conversion (scene_fxl.c)
 * and the tests' state-to-scene conversion, quantiser and OSMesa oracle.
 *
 * A field holds n * names values: fxl_fixed in the library's struct, double
 * in the scene's, except the model's int rows (is_int: local_viewer,
 * two_side, color_control), which are uint8_t in fxl_state and int in
 * scene.
 */
#ifndef HOST_SCENE_PARAMS_H
#define HOST_SCENE_PARAMS_H

#include <stddef.h>

#include "fixlight/fixlight.h"
#include "scene/scene.h"

typedef struct {
    const char *word;   /* the scene-file word */
    int pname;          /* the fxl_pname of its first value */
    int n, names;       /* values per name; names (consecutive pnames) */
    int range;          /* FXL_PR_* */
    int lo, hi, also;   /* the range's limits */
    size_t fxl_off;     /* offsetof in fxl_light / fxl_material / fxl_state */
    size_t scene_off;   /* offsetof in scene_light / scene_material / scene */
    double def[4];      /* GL's default (the first n * names) */
    double def0[4];     /* light 0's default (lights; the others: = def) */
} scene_param;

typedef struct {
    const scene_param *row;
    size_t n;
} scene_param_table;

extern const scene_param_table scene_light_params;    /* FXL_LIGHT_PARAMS */
extern const scene_param_table scene_material_params; /* FXL_MATERIAL_PARAMS */
extern const scene_param_table scene_model_params;    /* FXL_MODEL_PARAMS */

/* The row of table t with scene word `word`, or NULL. */
const scene_param *scene_param_find(const scene_param_table *t, const char *word);
/* n * names */
int scene_param_count(const scene_param *p);
/* the model's int rows (FXL_PR_BOOL, FXL_PR_CHOICE) */
int scene_param_is_int(const scene_param *p);
/* The row's values in a scene struct (double; NULL for an int row) and in
 * a library struct (fxl_fixed; NULL for an int row). */
double *scene_param_doubles(void *scene_struct, const scene_param *p);
const double *scene_param_cdoubles(const void *scene_struct, const scene_param *p);
fxl_fixed *scene_param_fixed(void *fxl_struct, const scene_param *p);
const fxl_fixed *scene_param_cfixed(const void *fxl_struct, const scene_param *p);
/* An int row's field: int in the scene, uint8_t in fxl_state (NULL for a
 * fixed-point row). */
int *scene_param_int(void *scene_struct, const scene_param *p);
const int *scene_param_cint(const void *scene_struct, const scene_param *p);
const uint8_t *scene_param_cbyte(const void *fxl_struct, const scene_param *p);

#endif
