/*
 * osmesa_oracle.h - OSMesa (Mesa's software OpenGL) as a second oracle of
 * the lighting equation: each sample is lit by Mesa's real fixed-function
 * vertex pipeline (the "ffvertex_prog" shader Mesa generates for GL 1.x/2.1
 * state) and read back from a floating-point colour buffer.
 *
 * Host code only; link with -lOSMesa (pkg-config --libs osmesa).
 * Where Mesa departs from docs/lighting.md: docs/osmesa-differences.md.
 *
 * How a sample is drawn: modelview = identity, so the vertex position is
 * the eye-space lighting input as given. Each sample is a small flat-shaded
 * triangle whose LAST (provoking) vertex is the sample itself; a per-sample
 * projection with a scale of one pixel per eye unit and a translation puts
 * that triangle over pixel (i % W, i / W) and over no other pixel centre.
 * Flat shading makes the pixel show exactly the colour lit at the sample
 * (the other two vertices' colours are discarded). The front pass draws
 * the triangles counter-clockwise (front-facing); with two-sided lighting a
 * second pass draws them with glFrontFace(GL_CW), so they are back-facing
 * and GL selects the back colour. Vertex colours are clamped to [0, 1]
 * (GL_CLAMP_VERTEX_COLOR default) and fragment colours too (OSMesaColorClamp
 * = glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_TRUE)), so a float buffer
 * shows what an 8-bit one would before quantisation, including
 * clamp(clamp(primary) + clamp(secondary)) for separate specular.
 */
#ifndef TESTS_OSMESA_ORACLE_H
#define TESTS_OSMESA_ORACLE_H

#include <stddef.h>

#include "scene/scene.h"

/* Viewport of one frame: this many samples are lit per glReadPixels. */
#define OSM_W 256
#define OSM_H 256

/* Creates the (single, process-wide) OSMesa context with an RGBA colour
 * buffer of GL_FLOAT if Mesa accepts one, else GL_UNSIGNED_BYTE. Writes a
 * description to `driver` ("llvmpipe (LLVM 15.0.6, 256 bits); GL 4.5 ...;
 * buffer GL_FLOAT"). Returns 0, or -1 with a message in err (mentioning
 * `apt-get install libosmesa6-dev`). Calling it again is harmless. */
int osm_init(char *driver, size_t len, char *err, size_t errlen);

/* 1 when the colour buffer is GL_FLOAT (exact readback), 0 when it is
 * 8-bit (readback quantised to 1/255). Valid after osm_init. */
int osm_float_buffer(void);

/* Lights samples s[0..n) with scene sc through OSMesa. front[i] gets the
 * displayed front colour (each channel in [0, 1]); back[i] (may be NULL)
 * gets the back colour when sc->two_side, else a copy of the front one.
 * Returns 0, or -1 if the context is missing or GL reported an error. */
int osm_shade(const scene *sc, const scene_sample *s, size_t n,
              double (*front)[4], double (*back)[4]);

/* Sets the whole GL lighting state of sc in the current context
 * (modelview left identity, lights in eye space as given, GL_LIGHTING and
 * GL_NORMALIZE on, flat shading, no depth test, no culling). For other
 * programs with their own context (tests/oracle/osmesa_render.c). */
void osm_set_state(const scene *sc);

/* Releases the context (optional). */
void osm_shutdown(void);

#endif
