/*
 * scene_parse.h - reading scene files and samples files (host only).
 *
 * Contract: docs/scene-format.md. Every
 * error is reported in `err` as "FILE:LINE: message" (no trailing newline),
 * or "FILE: message" when the file cannot be opened or read. `err` may be
 * NULL or errlen 0 to discard the message; SCENE_ERR_LEN is always enough.
 *
 * Numbers are decimal only (strtod syntax without hex, inf or nan) and must
 * be finite. Out-of-range values are REJECTED, never saturated: every
 * number must satisfy |x| < 32768, the Q16.16 range of the library, else
 * the statement is an error ("value 40000 is beyond the Q16.16 range
 * (|x| < 32768)"). So a parsed scene converts to fxl_fixed without
 * saturation (scene_fixed() rounds to nearest). The one quantity the
 * parser does not check is a light position's x/w etc. for a tiny w: that
 * is the library's business (it saturates).
 *
 * Adding statements (mesh, camera, image size, shading mode, ...): add a
 * handler and a row to the `statements` table in scene_parse.c, and the
 * fields to `scene` in scene.h. A program that does not use a statement
 * the parser knows simply ignores its field.
 */
#ifndef HOST_SCENE_PARSE_H
#define HOST_SCENE_PARSE_H

#include <stddef.h>
#include <stdio.h>

#include "scene/scene.h"

/* A buffer this long holds any message (longer words are cut). */
#define SCENE_ERR_LEN 512

/* Reads scene file `path` into *sc (GL defaults first, then each
 * statement in order; a later statement overrides an earlier one).
 * Returns 0, or -1 with the message in err ("FILE:LINE: message";
 * "FILE: cannot open: <strerror>" when the file cannot be opened). */
int scene_load(const char *path, scene *sc, char *err, size_t errlen);

/* The same from an open stream; `name` is used in messages. */
int scene_read(FILE *f, const char *name, scene *sc, char *err,
               size_t errlen);

/* Reads a samples file: one sample a line, "X Y Z NX NY NZ"; when the
 * scene has colour material (sc->color_material != SCENE_CM_NONE) an
 * optional vertex colour "R G B A" may follow (10 numbers). The colour is
 * 1 1 1 1 when absent. Blank lines and `#` comments are skipped. path NULL
 * or "-" reads standard input, named "<stdin>" in messages. sc may be NULL
 * (no colour material). On success *out is a malloc'ed array of *count
 * samples (NULL when 0) that the caller frees with free(); returns 0. On
 * error returns -1, *out = NULL, *count = 0. */
int samples_load(const char *path, const scene *sc, scene_sample **out,
                 size_t *count, char *err, size_t errlen);

/* One number word as the scene format allows it: decimal, finite and
 * |x| < 32768. Returns 0 and sets *out, or -1 with a message (without
 * FILE:LINE) in msg, e.g. "'abc' is not a number". For other host readers
 * of the same kind of text (mesh files, ...). */
int scene_parse_number(const char *word, double *out, char *msg,
                       size_t msglen);

#endif
