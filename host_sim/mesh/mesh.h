/*
 * mesh.h - meshes for the renderer, generated or read from Wavefront OBJ
 * files, as Q16.16 arrays in the library's fxl_mesh layout (host only).
 *
 * Generation is deterministic (the same doubles on every run, rounded to
 * Q16.16 once), so a render is byte-identical across runs, and the arrays
 * can be written out as C data for a firmware build (mesh_write_c). Every
 * triangle is wound counter-clockwise seen from the side its vertex normals
 * point to (mesh_add_triangle turns it if needed); triangles that are
 * degenerate at generation (sphere poles) are left out.
 */
#ifndef HOST_MESH_H
#define HOST_MESH_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"
#include "scene/scene.h"

#define MESH_MAX_VERTICES 65536u

typedef struct {
    fxl_vec3 *pos;   /* Q16.16 */
    fxl_vec3 *nrm;   /* Q16.16, unit length */
    fxl_color *col;  /* per-vertex colours, or NULL */
    uint16_t *idx;   /* 3 per triangle */
    uint32_t nv, nt;
    size_t cap_v, cap_t; /* allocated vertices, indices (util/grow.h) */
} host_mesh;

/* The mesh a scene asks for (`mesh`, `mesh_colors`). Generated kinds
 * cannot fail except out of memory; an OBJ file's problems are reported as
 * "OBJFILE:LINE: message", and a file that cannot be opened or read as
 * "SCENE:LINE: cannot open OBJ file 'PATH': reason" or "SCENE:LINE: cannot
 * read OBJ file 'PATH': Is a directory" (the mesh statement's place).
 * Returns 0, or -1 with the message in err. */
int mesh_from_scene(const scene *sc, host_mesh *m, char *err, size_t errlen);

/* Generators (params as in scene_mesh_defaults()). Return 0 or -1 (out of
 * memory or too many vertices). */
int mesh_sphere(host_mesh *m, double radius, int slices, int stacks,
                int hemisphere);
int mesh_torus(host_mesh *m, double major, double minor, int nmaj, int nmin);
int mesh_cube(host_mesh *m, double edge);
int mesh_plane(host_mesh *m, double size, int divs, double amplitude,
               double waves);

/* Reads a Wavefront OBJ file: v X Y Z [R G B], vn, f with v, v/t, v//n or
 * v/t/n references (negative = relative), polygons of any size as fans; vt,
 * vp, o, g, s, usemtl, mtllib, l, p are ignored. A corner without a normal
 * index gets its position's smooth normal, made from the faces around it
 * (its face's normal where those cancel); normals are unit length, or zero
 * for a zero `vn` or a corner of a face without area. Returns 0 or -1 with
 * "PATH:LINE: message" (a file that cannot be opened or is a directory:
 * "PATH: cannot open: reason" / "PATH: cannot read: Is a directory"). */
int mesh_load_obj(const char *path, host_mesh *m, char *err, size_t errlen);

/* The same from an open stream, its messages naming `path`. */
int mesh_read_obj(FILE *f, const char *path, host_mesh *m, char *err,
                  size_t errlen);

/* Appends a vertex (doubles in object space; the normal is normalised;
 * col may be NULL). Returns its index or -1. */
long mesh_add_vertex(host_mesh *m, const double p[3], const double n[3],
                     const double *col);
/* Appends a triangle, wound counter-clockwise about its vertex normals;
 * skipped when degenerate. Returns 0 or -1 (out of memory). */
int mesh_add_triangle(host_mesh *m, uint32_t a, uint32_t b, uint32_t c);

/* Appends a triangle as given (even a degenerate one). */
int mesh_add_triangle_as_is(host_mesh *m, uint32_t a, uint32_t b, uint32_t c);

/* Per-vertex colours from the normals or a gradient (SCENE_COLORS_*). */
int mesh_set_colors(host_mesh *m, const scene_render *r);

/* The library's view of it. */
fxl_mesh mesh_fxl(const host_mesh *m);

/* Writes the mesh as C99 data (`NAME_positions` ... and `NAME_mesh`). */
int mesh_write_c(const host_mesh *m, const char *name, FILE *out);

void mesh_free(host_mesh *m);

#endif
