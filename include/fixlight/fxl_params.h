/**
 * @file fxl_params.h
 * @brief The lighting parameters in one table: for each, its fxl_pname, the
 * GL enum it stands for, its word in a scene file, its field in fxl_state,
 * how many values it takes, its valid range and GL's default.
 *
 * The table is an X-macro: a user defines X(...) and expands
 * FXL_LIGHT_PARAMS(X), FXL_MATERIAL_PARAMS(X) or FXL_MODEL_PARAMS(X) to one
 * X(...) per parameter, in the order of the fields of fxl_light,
 * fxl_material and fxl_state. Its users: the setters' range checks and
 * fxl_state_init()'s defaults (src/light/fxl_state.c); host_sim's scene
 * parser (statement words, number counts, ranges and their messages), its
 * scene-to-state conversion and the `host_sim compile` emitter; the tests'
 * state-to-scene conversion, quantiser and OSMesa oracle. Adding a
 * parameter is a row here, its name in fxl_pname and its field in
 * fxl_light.h (and host_sim/scene/scene.h), what it does (fxl_compile,
 * fxl_shade, the double reference), its documentation, and the checks that
 * write GL's facts out by hand on purpose (tests/unit/test_state.c's
 * defaults, tests/fuzz/fuzz_light.c's model, the messages in tests/cli).
 *
 * Only what the setters' documentation in fxl_light.h already promises is
 * here; a firmware needs this header only to walk the table (a binding, a
 * console). The pname values themselves are fixed by fxl_light.h.
 *
 * Row: X(PNAME, GL, WORD, FIELD, N, NAMES, RANGE, LIMITS, DEFAULT[, DEFAULT0])
 *   PNAME    the fxl_pname (FXL_DIFFUSE ...)
 *   GL       the GL enum, as a token (GL_DIFFUSE): only code that includes
 *            GL's headers uses it
 *   WORD     the scene-file word (docs/scene-format.md), a string
 *   FIELD    the field, the same name in fxl_light / fxl_material /
 *            fxl_state and in host_sim's scene structs
 *   N        values per name (4 colour or position, 3 direction, 1 scalar)
 *   NAMES    1, or k: the field holds k scalars set by the k consecutive
 *            names PNAME, PNAME + 1, ... (GL's three attenuation factors;
 *            GL's enums for them are consecutive too). The field holds
 *            N * NAMES values.
 *   RANGE    one of FXL_PR_* below
 *   LIMITS   (lo, hi, also): integers 0..255, in the value's unit (degrees
 *            ...; the setters keep them in a byte, and a row that does not
 *            fit stops the library's build). BOOL and CHOICE rows give
 *            their ints' range; also is used by SPAN_OR only.
 *   DEFAULT  (d0, d1, d2, d3): GL's default, decimal; the first N * NAMES
 *            are used
 *   DEFAULT0 light table only: light 0's default (GL gives light 0 a white
 *            diffuse and specular colour, the others black)
 */
#ifndef FXL_PARAMS_H
#define FXL_PARAMS_H

/* What a value may be (RANGE). Every value is also within Q16.16. */
#define FXL_PR_ANY 0     /**< any value (colours, positions, directions) */
#define FXL_PR_SPAN 1    /**< lo <= v <= hi */
#define FXL_PR_SPAN_OR 2 /**< lo <= v <= hi, or v == also */
#define FXL_PR_FACTORS 3 /**< each value >= 0, not all of them 0 */
#define FXL_PR_BOOL 4    /**< 0 or 1 (an int) */
#define FXL_PR_CHOICE 5  /**< an int lo..hi naming a mode (scene words) */

/** glLight: light i's parameters (fxl_lightv, fxl_lightf,
 * fxl_light_attenuation; scene statements `light N WORD ...`). */
#define FXL_LIGHT_PARAMS(X)                                                              \
    X(FXL_AMBIENT, GL_AMBIENT, "ambient", ambient, 4, 1, FXL_PR_ANY, (0, 0, 0),            \
      (0, 0, 0, 1), (0, 0, 0, 1))                                                          \
    X(FXL_DIFFUSE, GL_DIFFUSE, "diffuse", diffuse, 4, 1, FXL_PR_ANY, (0, 0, 0),            \
      (0, 0, 0, 1), (1, 1, 1, 1))                                                          \
    X(FXL_SPECULAR, GL_SPECULAR, "specular", specular, 4, 1, FXL_PR_ANY, (0, 0, 0),        \
      (0, 0, 0, 1), (1, 1, 1, 1))                                                          \
    X(FXL_POSITION, GL_POSITION, "position", position, 4, 1, FXL_PR_ANY, (0, 0, 0),        \
      (0, 0, 1, 0), (0, 0, 1, 0))                                                          \
    X(FXL_SPOT_DIRECTION, GL_SPOT_DIRECTION, "spot_direction", spot_direction, 3, 1,      \
      FXL_PR_ANY, (0, 0, 0), (0, 0, -1, 0), (0, 0, -1, 0))                                 \
    X(FXL_SPOT_EXPONENT, GL_SPOT_EXPONENT, "spot_exponent", spot_exponent, 1, 1,          \
      FXL_PR_SPAN, (0, 128, 0), (0, 0, 0, 0), (0, 0, 0, 0))                                \
    X(FXL_SPOT_CUTOFF, GL_SPOT_CUTOFF, "spot_cutoff", spot_cutoff, 1, 1, FXL_PR_SPAN_OR,  \
      (0, 90, 180), (180, 0, 0, 0), (180, 0, 0, 0))                                        \
    X(FXL_CONSTANT_ATTENUATION, GL_CONSTANT_ATTENUATION, "attenuation", attenuation, 1,   \
      3, FXL_PR_FACTORS, (0, 0, 0), (1, 0, 0, 0), (1, 0, 0, 0))

/** glMaterial: a face's material (fxl_materialv, fxl_materialf; scene
 * statements `material [SIDE] WORD ...`). FXL_AMBIENT_AND_DIFFUSE is not a
 * row: it sets the ambient and diffuse rows at once. The colours and the
 * other rows are also apart (FXL_MATERIAL_COLOR_PARAMS,
 * FXL_MATERIAL_OTHER_PARAMS): the scene format lists the name
 * ambient_and_diffuse after the colours, before the others. */
#define FXL_MATERIAL_PARAMS(X) FXL_MATERIAL_COLOR_PARAMS(X) FXL_MATERIAL_OTHER_PARAMS(X)

/** The material's colours: the rows colour material can stand for. */
#define FXL_MATERIAL_COLOR_PARAMS(X)                                                     \
    X(FXL_AMBIENT, GL_AMBIENT, "ambient", ambient, 4, 1, FXL_PR_ANY, (0, 0, 0),            \
      (0.2, 0.2, 0.2, 1))                                                                  \
    X(FXL_DIFFUSE, GL_DIFFUSE, "diffuse", diffuse, 4, 1, FXL_PR_ANY, (0, 0, 0),            \
      (0.8, 0.8, 0.8, 1))                                                                  \
    X(FXL_SPECULAR, GL_SPECULAR, "specular", specular, 4, 1, FXL_PR_ANY, (0, 0, 0),        \
      (0, 0, 0, 1))                                                                        \
    X(FXL_EMISSION, GL_EMISSION, "emission", emission, 4, 1, FXL_PR_ANY, (0, 0, 0),        \
      (0, 0, 0, 1))

/** The material's rows after its colours. */
#define FXL_MATERIAL_OTHER_PARAMS(X)                                                     \
    X(FXL_SHININESS, GL_SHININESS, "shininess", shininess, 1, 1, FXL_PR_SPAN,             \
      (0, 128, 0), (0, 0, 0, 0))

/** glLightModel: the scene-wide parameters (fxl_light_modelv for the
 * colour, fxl_light_modeli for the others, whose fields are uint8_t;
 * scene statements `model WORD ...`). COLOR_CONTROL's values are
 * FXL_SINGLE_COLOR (0, scene word `single`) and FXL_SEPARATE_SPECULAR_COLOR
 * (1, `separate`). */
#define FXL_MODEL_PARAMS(X)                                                              \
    X(FXL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_AMBIENT, "ambient", model_ambient, 4, 1,    \
      FXL_PR_ANY, (0, 0, 0), (0.2, 0.2, 0.2, 1))                                           \
    X(FXL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_LOCAL_VIEWER, "local_viewer",          \
      local_viewer, 1, 1, FXL_PR_BOOL, (0, 1, 0), (0, 0, 0, 0))                            \
    X(FXL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_TWO_SIDE, "two_side", two_side, 1, 1,      \
      FXL_PR_BOOL, (0, 1, 0), (0, 0, 0, 0))                                                \
    X(FXL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_COLOR_CONTROL, "color_control",       \
      separate_specular, 1, 1, FXL_PR_CHOICE, (0, 1, 0), (0, 0, 0, 0))

#endif /* FXL_PARAMS_H */
