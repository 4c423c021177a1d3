/*
 * mesh.c - generated meshes (sphere, hemisphere, torus, cube, plane, wave),
 * per-vertex colours, and writing a mesh as C data.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mesh/mesh.h"
#include "util/grow.h"
#include "scene/scene_fxl.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

long mesh_add_vertex(host_mesh *m, const double p[3], const double n[3],
                     const double *col)
{
    size_t cv = m->cap_v;
    uint32_t i = m->nv;
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);

    if (m->nv >= MESH_MAX_VERTICES)
        return -1;
    if (grow_array((void **)&m->pos, &cv, m->nv + 1, sizeof *m->pos) < 0)
        return -1;
    cv = m->cap_v;
    if (grow_array((void **)&m->nrm, &cv, m->nv + 1, sizeof *m->nrm) < 0)
        return -1;
    if (col != NULL || m->col != NULL) {
        cv = m->cap_v;
        if (grow_array((void **)&m->col, &cv, m->nv + 1, sizeof *m->col) < 0)
            return -1;
    }
    m->cap_v = cv;
    m->pos[i].x = scene_fixed(p[0]);
    m->pos[i].y = scene_fixed(p[1]);
    m->pos[i].z = scene_fixed(p[2]);
    if (len > 0.0) {
        m->nrm[i].x = scene_fixed(n[0] / len);
        m->nrm[i].y = scene_fixed(n[1] / len);
        m->nrm[i].z = scene_fixed(n[2] / len);
    } else {
        m->nrm[i].x = m->nrm[i].y = m->nrm[i].z = 0;
    }
    if (m->col != NULL) {
        m->col[i].r = scene_fixed(col ? col[0] : 1.0);
        m->col[i].g = scene_fixed(col ? col[1] : 1.0);
        m->col[i].b = scene_fixed(col ? col[2] : 1.0);
        m->col[i].a = scene_fixed(col ? col[3] : 1.0);
    }
    m->nv++;
    return (long)i;
}

static void vec_of(const fxl_vec3 *v, double out[3])
{
    out[0] = v->x / 65536.0;
    out[1] = v->y / 65536.0;
    out[2] = v->z / 65536.0;
}

int mesh_add_triangle(host_mesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    double pa[3], pb[3], pc[3], e1[3], e2[3], cr[3], ns[3] = {0, 0, 0}, d[3];
    uint32_t idx[3] = {a, b, c};
    size_t cap = m->cap_t;
    int k;

    vec_of(&m->pos[a], pa);
    vec_of(&m->pos[b], pb);
    vec_of(&m->pos[c], pc);
    for (k = 0; k < 3; k++) {
        e1[k] = pb[k] - pa[k];
        e2[k] = pc[k] - pa[k];
    }
    cr[0] = e1[1] * e2[2] - e1[2] * e2[1];
    cr[1] = e1[2] * e2[0] - e1[0] * e2[2];
    cr[2] = e1[0] * e2[1] - e1[1] * e2[0];
    if (cr[0] == 0.0 && cr[1] == 0.0 && cr[2] == 0.0)
        return 0; /* degenerate */
    for (k = 0; k < 3; k++) {
        vec_of(&m->nrm[idx[k]], d);
        ns[0] += d[0];
        ns[1] += d[1];
        ns[2] += d[2];
    }
    if (cr[0] * ns[0] + cr[1] * ns[1] + cr[2] * ns[2] < 0.0) {
        idx[1] = c;
        idx[2] = b;
    }
    if (grow_array((void **)&m->idx, &cap, 3 * (m->nt + 1), sizeof *m->idx) < 0)
        return -1;
    m->cap_t = cap;
    for (k = 0; k < 3; k++)
        m->idx[3 * m->nt + (uint32_t)k] = (uint16_t)idx[k];
    m->nt++;
    return 0;
}

int mesh_add_triangle_as_is(host_mesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    size_t cap = m->cap_t;

    if (grow_array((void **)&m->idx, &cap, 3 * (m->nt + 1), sizeof *m->idx) < 0)
        return -1;
    m->cap_t = cap;
    m->idx[3 * m->nt] = (uint16_t)a;
    m->idx[3 * m->nt + 1] = (uint16_t)b;
    m->idx[3 * m->nt + 2] = (uint16_t)c;
    m->nt++;
    return 0;
}

/* A (nu+1) x (nv+1) grid of vertices from f(u, v) as quads; `skip_u0` /
 * `skip_u1` leave out the degenerate triangle of the first / last row. */
typedef void (*grid_fn)(const double *prm, double u, double v, double p[3],
                        double n[3]);

static int grid(host_mesh *m, const double *prm, grid_fn f, int nu, int nv,
                int poles)
{
    uint32_t base = m->nv;
    int i, j;

    if ((uint64_t)(nu + 1) * (uint64_t)(nv + 1) + m->nv > MESH_MAX_VERTICES)
        return -1;
    for (j = 0; j <= nv; j++)
        for (i = 0; i <= nu; i++) {
            double p[3], n[3];
            f(prm, (double)i / nu, (double)j / nv, p, n);
            if (mesh_add_vertex(m, p, n, NULL) < 0)
                return -1;
        }
    for (j = 0; j < nv; j++)
        for (i = 0; i < nu; i++) {
            uint32_t a = base + (uint32_t)(j * (nu + 1) + i);
            uint32_t b = a + 1, c = a + (uint32_t)(nu + 1), d = c + 1;
            /* at a pole row one triangle of the quad has no area */
            if (!(poles && j == 0) && mesh_add_triangle(m, a, b, d) < 0)
                return -1;
            if (!(poles == 1 && j == nv - 1) && mesh_add_triangle(m, a, d, c) < 0)
                return -1;
        }
    return 0;
}

/* prm: radius, theta range (pi: sphere, pi/2: upper half) */
static void sphere_at(const double *prm, double u, double v, double p[3],
                      double n[3])
{
    double phi = 2.0 * M_PI * u, th = prm[1] * v;

    n[0] = sin(th) * sin(phi);
    n[1] = cos(th);
    n[2] = sin(th) * cos(phi);
    p[0] = prm[0] * n[0];
    p[1] = prm[0] * n[1];
    p[2] = prm[0] * n[2];
}

int mesh_sphere(host_mesh *m, double radius, int slices, int stacks,
                int hemisphere)
{
    double prm[2] = {radius, hemisphere ? M_PI / 2.0 : M_PI};
    /* the sphere has two poles; the hemisphere one (its rim is open) */
    return grid(m, prm, sphere_at, slices, stacks, hemisphere ? 2 : 1);
}

static void torus_at(const double *prm, double u, double v, double p[3],
                     double n[3])
{
    double a = 2.0 * M_PI * u, b = 2.0 * M_PI * v;

    n[0] = cos(b) * cos(a);
    n[1] = sin(b);
    n[2] = -cos(b) * sin(a);
    p[0] = (prm[0] + prm[1] * cos(b)) * cos(a);
    p[1] = prm[1] * sin(b);
    p[2] = -(prm[0] + prm[1] * cos(b)) * sin(a);
}

int mesh_torus(host_mesh *m, double major, double minor, int nmaj, int nmin)
{
    double prm[2] = {major, minor};
    return grid(m, prm, torus_at, nmaj, nmin, 0);
}

/* prm: size, amplitude, waves; y = A sin(2 pi k x / S) cos(2 pi k z / S) */
static void wave_at(const double *prm, double u, double v, double p[3],
                    double n[3])
{
    double s = prm[0], a = prm[1], k = 2.0 * M_PI * prm[2] / s;

    p[0] = (u - 0.5) * s;
    p[2] = (v - 0.5) * s;
    p[1] = a * sin(k * p[0]) * cos(k * p[2]);
    n[0] = -a * k * cos(k * p[0]) * cos(k * p[2]);
    n[1] = 1.0;
    n[2] = a * k * sin(k * p[0]) * sin(k * p[2]);
}

int mesh_plane(host_mesh *m, double size, int divs, double amplitude,
               double waves)
{
    double prm[3] = {size, amplitude, waves};
    return grid(m, prm, wave_at, divs, divs, 0);
}

int mesh_cube(host_mesh *m, double edge)
{
    static const int axis[6][3] = {
        /* normal axis, sign, (u, v axes follow) */
        {0, 1, 0}, {0, -1, 0}, {1, 1, 0}, {1, -1, 0}, {2, 1, 0}, {2, -1, 0}};
    double h = edge / 2.0;
    int f, k;

    for (f = 0; f < 6; f++) {
        int ax = axis[f][0], ua = (ax + 1) % 3, va = (ax + 2) % 3;
        double n[3] = {0, 0, 0};
        uint32_t base = m->nv;
        n[ax] = axis[f][1];
        for (k = 0; k < 4; k++) {
            double p[3];
            p[ax] = h * axis[f][1];
            p[ua] = (k == 1 || k == 2) ? h : -h;
            p[va] = (k >= 2) ? h : -h;
            if (mesh_add_vertex(m, p, n, NULL) < 0)
                return -1;
        }
        if (mesh_add_triangle(m, base, base + 1, base + 2) < 0 ||
            mesh_add_triangle(m, base, base + 2, base + 3) < 0)
            return -1;
    }
    return 0;
}

int mesh_set_colors(host_mesh *m, const scene_render *r)
{
    double lo = 0.0, hi = 0.0;
    uint32_t i;

    if (r->colors == SCENE_COLORS_NONE)
        return 0;
    if (m->col == NULL) {
        m->col = malloc((size_t)(m->nv ? m->nv : 1) * sizeof *m->col);
        if (m->col == NULL)
            return -1;
        /* later vertices (none are added after this) would grow it */
        m->cap_v = m->nv;
    }
    for (i = 0; i < m->nv; i++) {
        const fxl_fixed *p = &m->pos[i].x;
        double v = p[r->color_axis] / 65536.0;
        if (i == 0 || v < lo)
            lo = v;
        if (i == 0 || v > hi)
            hi = v;
    }
    for (i = 0; i < m->nv; i++) {
        double c[4];
        int k;
        if (r->colors == SCENE_COLORS_NORMAL) {
            c[0] = 0.5 + 0.5 * m->nrm[i].x / 65536.0;
            c[1] = 0.5 + 0.5 * m->nrm[i].y / 65536.0;
            c[2] = 0.5 + 0.5 * m->nrm[i].z / 65536.0;
            c[3] = 1.0;
        } else {
            const fxl_fixed *p = &m->pos[i].x;
            double t = hi > lo ? (p[r->color_axis] / 65536.0 - lo) / (hi - lo)
                               : 0.0;
            for (k = 0; k < 4; k++)
                c[k] = r->color_a[k] + t * (r->color_b[k] - r->color_a[k]);
        }
        m->col[i].r = scene_fixed(c[0]);
        m->col[i].g = scene_fixed(c[1]);
        m->col[i].b = scene_fixed(c[2]);
        m->col[i].a = scene_fixed(c[3]);
    }
    return 0;
}

int mesh_from_scene(const scene *sc, host_mesh *m, char *err, size_t errlen)
{
    const scene_render *r = &sc->render;
    const double *p = r->mesh_param;
    int rc;

    memset(m, 0, sizeof *m);
    switch (r->mesh) {
    case SCENE_MESH_SPHERE:
    case SCENE_MESH_HEMISPHERE:
        rc = mesh_sphere(m, p[0], (int)p[1], (int)p[2],
                         r->mesh == SCENE_MESH_HEMISPHERE);
        break;
    case SCENE_MESH_TORUS:
        rc = mesh_torus(m, p[0], p[1], (int)p[2], (int)p[3]);
        break;
    case SCENE_MESH_CUBE:
        rc = mesh_cube(m, p[0]);
        break;
    case SCENE_MESH_PLANE:
        rc = mesh_plane(m, p[0], (int)p[1], 0.0, 0.0);
        break;
    case SCENE_MESH_WAVE:
        rc = mesh_plane(m, p[0], (int)p[1], p[2], p[3]);
        break;
    default: {
        /* opened once here, so a file that cannot be opened or read as a
         * whole is reported at the scene's mesh line; problems inside it
         * at the OBJ file's own line */
        FILE *f = fopen(r->obj_path, "r");
        struct stat sb;
        if (f == NULL) {
            snprintf(err, errlen, "%s: cannot open OBJ file '%s': %s",
                     r->mesh_where, r->obj_path, strerror(errno));
            return -1;
        }
        /* fopen() opens a directory; only the first read fails (EISDIR) */
        if (fstat(fileno(f), &sb) == 0 && S_ISDIR(sb.st_mode)) {
            snprintf(err, errlen, "%s: cannot read OBJ file '%s': %s",
                     r->mesh_where, r->obj_path, strerror(EISDIR));
            fclose(f);
            return -1;
        }
        rc = mesh_read_obj(f, r->obj_path, m, err, errlen);
        fclose(f);
        if (rc < 0)
            return -1; /* m is freed */
        break;
    }
    }
    if (rc == 0 && mesh_set_colors(m, r) < 0)
        rc = -1;
    if (rc < 0) {
        snprintf(err, errlen, "%s: cannot build the mesh (out of memory)",
                 r->mesh_where[0] ? r->mesh_where : "mesh");
        mesh_free(m);
        return -1;
    }
    return 0;
}

fxl_mesh mesh_fxl(const host_mesh *m)
{
    fxl_mesh f;

    f.positions = m->pos;
    f.normals = m->nrm;
    f.colors = m->col;
    f.indices = m->idx;
    f.vertex_count = m->nv;
    f.triangle_count = m->nt;
    return f;
}

static int write_vec3s(FILE *out, const char *name, const char *what,
                       const fxl_vec3 *v, uint32_t n)
{
    uint32_t i;

    fprintf(out, "static const fxl_vec3 %s_%s[%lu] = {\n", name, what,
            (unsigned long)n);
    for (i = 0; i < n; i++)
        fprintf(out, "    {%ld, %ld, %ld},\n", (long)v[i].x, (long)v[i].y,
                (long)v[i].z);
    return fprintf(out, "};\n") < 0 ? -1 : 0;
}

int mesh_write_c(const host_mesh *m, const char *name, FILE *out)
{
    uint32_t i;

    fprintf(out, "/* generated by host_sim mesh: %lu vertices, %lu triangles, "
                 "Q16.16 */\n#include \"fixlight/fxl_raster.h\"\n\n",
            (unsigned long)m->nv, (unsigned long)m->nt);
    write_vec3s(out, name, "positions", m->pos, m->nv);
    write_vec3s(out, name, "normals", m->nrm, m->nv);
    if (m->col != NULL) {
        fprintf(out, "static const fxl_color %s_colors[%lu] = {\n", name,
                (unsigned long)m->nv);
        for (i = 0; i < m->nv; i++)
            fprintf(out, "    {%ld, %ld, %ld, %ld},\n", (long)m->col[i].r,
                    (long)m->col[i].g, (long)m->col[i].b, (long)m->col[i].a);
        fprintf(out, "};\n");
    }
    fprintf(out, "static const uint16_t %s_indices[%lu] = {\n", name,
            (unsigned long)(3 * m->nt));
    for (i = 0; i < m->nt; i++)
        fprintf(out, "    %u, %u, %u,\n", m->idx[3 * i], m->idx[3 * i + 1],
                m->idx[3 * i + 2]);
    fprintf(out, "};\n");
    /* declared first, so that the file builds with clang's
     * -Wmissing-variable-declarations (firmware code declares it too) */
    fprintf(out, "extern const fxl_mesh %s_mesh;\n", name);
    fprintf(out,
            "const fxl_mesh %s_mesh = {%s_positions, %s_normals, %s%s, "
            "%s_indices, %lu, %lu};\n",
            name, name, name, m->col ? name : "0", m->col ? "_colors" : "",
            name, (unsigned long)m->nv, (unsigned long)m->nt);
    return ferror(out) ? -1 : 0;
}

void mesh_free(host_mesh *m)
{
    free(m->pos);
    free(m->nrm);
    free(m->col);
    free(m->idx);
    memset(m, 0, sizeof *m);
}
