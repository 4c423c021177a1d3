/*
 * obj_load.c - Wavefront OBJ files into a host_mesh (mesh.h).
 *
 * Each distinct (position, normal) pair a face uses becomes one render
 * vertex (a hash table finds pairs already made). Faces with more than
 * three corners (any number) are split into a fan. A corner without a
 * normal index (every corner of a file without vn statements, and `f 1 2 3`
 * or `f 1//1 2 3` in a file with them) gets its position's smooth normal:
 * the sum of the area-weighted normals of every face that uses the
 * position (a face's normal is the sum over its fan, so it does not depend
 * on the corner the fan starts at). Where those cancel (the two sides of a sheet sharing its
 * positions) the corner gets its own face's normal instead; a corner of a
 * face without area and without a usable smooth normal gets a zero normal
 * (the library then lights it with the ambient and emission terms only).
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mesh/mesh.h"
#include "util/grow.h"
#include "scene/scene_parse.h"

typedef struct {
    double *v;     /* positions, 3 each */
    double *vc;    /* vertex colours, 3 each (1 1 1 when absent) */
    double *vn;    /* normals, 3 each */
    size_t nv, nvn, capv, capvn;
    int any_color;
    /* faces as corner lists: (position, normal) pairs, -1 = no normal */
    long *corner;  /* 2 per corner */
    size_t ncorner, capc;
    size_t *face;  /* first corner of each face, then its count */
    size_t nface, capf;
    unsigned long *face_line;
} obj;

static int oerr(char *err, size_t errlen, const char *path, unsigned long line,
                const char *fmt, ...)
{
    va_list ap;
    int k = snprintf(err, errlen, "%s:%lu: ", path, line);

    va_start(ap, fmt);
    if (k >= 0 && (size_t)k < errlen)
        vsnprintf(err + k, errlen - (size_t)k, fmt, ap);
    va_end(ap);
    return -1;
}

/* "a", "a/b", "a//c", "a/b/c" with 1-based or negative (relative) indices */
static int parse_ref(const char *w, size_t nv, size_t nvn, long *vi, long *ni,
                     char *msg, size_t msglen)
{
    const char *part[3] = {w, NULL, NULL};
    const char *s;
    long val[3] = {0, 0, 0};
    int np = 1, k;

    for (s = w; *s; s++)
        if (*s == '/') {
            if (np == 3) {
                snprintf(msg, msglen, "bad vertex reference '%s'", w);
                return -1;
            }
            part[np++] = s + 1;
        }
    for (k = 0; k < np; k++) {
        char *end;
        const char *p = part[k];
        if (*p == '/' || *p == '\0') {
            if (k == 0) {
                snprintf(msg, msglen, "bad vertex reference '%s'", w);
                return -1;
            }
            continue; /* empty texture (or normal) part */
        }
        errno = 0;
        val[k] = strtol(p, &end, 10);
        if (end == p || (*end != '/' && *end != '\0') || errno != 0 ||
            val[k] == 0) {
            snprintf(msg, msglen, "bad vertex reference '%s'", w);
            return -1;
        }
    }
    /* position */
    if (val[0] < 0)
        val[0] += (long)nv + 1;
    if (val[0] < 1 || (size_t)val[0] > nv) {
        snprintf(msg, msglen,
                 "vertex index in '%s' is out of range (%lu vertices so far)",
                 w, (unsigned long)nv);
        return -1;
    }
    *vi = val[0] - 1;
    *ni = -1;
    if (np == 3 && *part[2] != '\0') {
        if (val[2] < 0)
            val[2] += (long)nvn + 1;
        if (val[2] < 1 || (size_t)val[2] > nvn) {
            snprintf(msg, msglen,
                     "normal index in '%s' is out of range (%lu normals so far)",
                     w, (unsigned long)nvn);
            return -1;
        }
        *ni = val[2] - 1;
    }
    return 0;
}

/* Grows a realloc'd array that is kept as long as another one (the colours
 * beside the positions, the face lines beside the faces); *p is unchanged
 * on failure, so it is still freed. */
static int resize(void **p, size_t n, size_t elem)
{
    void *np = realloc(*p, (n ? n : 1) * elem);

    if (np == NULL)
        return -1;
    *p = np;
    return 0;
}

/* Splits a line (comment already cut) into words at white space, in place;
 * no limit on the words: a polygon may have any number of corners.
 * Returns the number of words, or -1 when out of memory. */
static long split_words(char *p, char ***wd, size_t *wcap)
{
    size_t nw = 0;

    while (*p) {
        while (*p && isspace((unsigned char)*p))
            p++;
        if (!*p)
            break;
        if (grow_array((void **)wd, wcap, nw + 1, sizeof **wd) < 0)
            return -1;
        (*wd)[nw++] = p;
        while (*p && !isspace((unsigned char)*p))
            p++;
        if (*p)
            *p++ = '\0';
    }
    return (long)nw;
}

/* Where a statement is read: for its messages ("PATH:LINE: ..."). */
typedef struct {
    const char *path;
    unsigned long line;
    char *err;
    size_t errlen;
} obj_at;

/* "v X Y Z [R G B]" (or "v X Y Z W", the weight ignored), "vn X Y Z".
 * Returns 0, or -1 with the message in at->err. */
static int read_vertex(obj *o, char **wd, size_t nw, const obj_at *at)
{
    int isv = wd[0][1] == '\0';
    double x[6] = {0, 0, 0, 1, 1, 1};
    size_t want = isv ? (nw == 7 ? 6 : 3) : 3, i;

    if (!(nw - 1 == want || (isv && nw == 5)))
        return oerr(at->err, at->errlen, at->path, at->line,
                    "'%s' needs %s numbers, got %lu", wd[0],
                    isv ? "3 (X Y Z) or 6 (X Y Z R G B)" : "3",
                    (unsigned long)(nw - 1));
    for (i = 0; i < want; i++) {
        char msg[SCENE_ERR_LEN];
        if (scene_parse_number(wd[1 + i], &x[i], msg, sizeof msg) < 0)
            return oerr(at->err, at->errlen, at->path, at->line, "%s", msg);
    }
    if (!isv) {
        if (grow_array((void **)&o->vn, &o->capvn, 3 * (o->nvn + 1), sizeof *o->vn) < 0)
            return oerr(at->err, at->errlen, at->path, at->line, "out of memory");
        memcpy(&o->vn[3 * o->nvn], x, 3 * sizeof *x);
        o->nvn++;
        return 0;
    }
    /* the colour array is kept as long as the position one */
    if (grow_array((void **)&o->v, &o->capv, 3 * (o->nv + 1), sizeof *o->v) < 0 ||
        resize((void **)&o->vc, o->capv, sizeof *o->vc) < 0)
        return oerr(at->err, at->errlen, at->path, at->line, "out of memory");
    memcpy(&o->v[3 * o->nv], x, 3 * sizeof *x);
    memcpy(&o->vc[3 * o->nv], x + 3, 3 * sizeof *x);
    if (want == 6)
        o->any_color = 1;
    o->nv++;
    return 0;
}

/* "f A B C ..." with three or more corners. Returns 0, or -1 with the
 * message in at->err. */
static int read_face(obj *o, char **wd, size_t nw, const obj_at *at)
{
    size_t i;

    if (nw < 4)
        return oerr(at->err, at->errlen, at->path, at->line,
                    "a face needs at least 3 vertices, got %lu",
                    (unsigned long)(nw - 1));
    if (grow_array((void **)&o->corner, &o->capc, 2 * (o->ncorner + nw), sizeof *o->corner) < 0 ||
        grow_array((void **)&o->face, &o->capf, 2 * (o->nface + 1), sizeof *o->face) < 0 ||
        resize((void **)&o->face_line, o->capf, sizeof *o->face_line) < 0)
        return oerr(at->err, at->errlen, at->path, at->line, "out of memory");
    o->face[2 * o->nface] = o->ncorner;
    o->face[2 * o->nface + 1] = nw - 1;
    o->face_line[o->nface] = at->line;
    for (i = 1; i < nw; i++) {
        char msg[SCENE_ERR_LEN];
        long vi, ni;
        if (parse_ref(wd[i], o->nv, o->nvn, &vi, &ni, msg, sizeof msg) < 0)
            return oerr(at->err, at->errlen, at->path, at->line, "%s", msg);
        o->corner[2 * o->ncorner] = vi;
        o->corner[2 * o->ncorner + 1] = ni;
        o->ncorner++;
    }
    o->nface++;
    return 0;
}

/* Statements that carry nothing a lit, untextured mesh uses. */
static int is_ignored_statement(const char *w)
{
    static const char *const ignored[] = {"vt", "vp", "o", "g", "s",
                                          "usemtl", "mtllib", "l", "p"};
    size_t k;

    for (k = 0; k < sizeof ignored / sizeof ignored[0]; k++)
        if (strcmp(w, ignored[k]) == 0)
            return 1;
    return 0;
}

/* One line of the file (len bytes, read by getline). Returns 0, or -1 with
 * the message in at->err. */
static int read_line(obj *o, char *buf, ssize_t len, char ***wd, size_t *wcap,
                     const obj_at *at)
{
    char *p = buf, *hash;
    long nw;

    /* a NUL byte would hide the rest of the line: refused, not skipped */
    if (memchr(buf, '\0', (size_t)len) != NULL)
        return oerr(at->err, at->errlen, at->path, at->line, "NUL byte in the line");
    /* a UTF-8 byte-order mark (Windows editors) starts the first line */
    if (at->line == 1 && len >= 3 && memcmp(buf, "\xef\xbb\xbf", 3) == 0)
        p += 3;
    hash = strchr(p, '#');
    if (hash)
        *hash = '\0';
    nw = split_words(p, wd, wcap);
    if (nw < 0)
        return oerr(at->err, at->errlen, at->path, at->line, "out of memory");
    if (nw == 0 || is_ignored_statement((*wd)[0]))
        return 0;
    if (strcmp((*wd)[0], "v") == 0 || strcmp((*wd)[0], "vn") == 0)
        return read_vertex(o, *wd, (size_t)nw, at);
    if (strcmp((*wd)[0], "f") == 0)
        return read_face(o, *wd, (size_t)nw, at);
    return oerr(at->err, at->errlen, at->path, at->line,
                "unknown OBJ statement '%s'", (*wd)[0]);
}

static int read_obj(FILE *f, const char *path, obj *o, char *err,
                    size_t errlen)
{
    char *buf = NULL, **wd = NULL;
    size_t cap = 0, wcap = 0;
    obj_at at;
    ssize_t len;
    int rc = 0;

    at.path = path;
    at.line = 0;
    at.err = err;
    at.errlen = errlen;
    errno = 0;
    while ((len = getline(&buf, &cap, f)) >= 0) {
        at.line++;
        rc = read_line(o, buf, len, &wd, &wcap, &at);
        if (rc < 0)
            break;
    }
    if (rc == 0 && ferror(f))
        /* the line that could not be read */
        rc = oerr(err, errlen, path, at.line + 1, "read error: %s",
                  strerror(errno ? errno : EIO));
    else if (rc == 0 && o->nface == 0)
        /* an empty file is reported at its (empty) first line */
        rc = oerr(err, errlen, path, at.line ? at.line : 1, "no faces in the file");
    free(buf);
    free(wd);
    return rc;
}

/* (position, normal) -> render vertex, open addressing */
typedef struct {
    long vi, ni;
    uint32_t out;
} slot;

static uint32_t hash2(long a, long b)
{
    uint64_t h = (uint64_t)(a + 1) * 0x9E3779B97F4A7C15ull ^
                 (uint64_t)(b + 2) * 0xC2B2AE3D27D4EB4Full;
    return (uint32_t)(h >> 32);
}

/* |v| without overflow or underflow of the squares (v may be tiny). */
static double vlen(const double v[3])
{
    double m = fabs(v[0]), x, y, z;

    if (fabs(v[1]) > m)
        m = fabs(v[1]);
    if (fabs(v[2]) > m)
        m = fabs(v[2]);
    if (m == 0.0)
        return 0.0;
    x = v[0] / m;
    y = v[1] / m;
    z = v[2] / m;
    return m * sqrt(x * x + y * y + z * z);
}

/* The normal handed to mesh_add_vertex() (which divides by the length):
 * n itself when its squared length is an ordinary number, so files that
 * loaded before load to the same bits, else n scaled to unit length first
 * (a tiny `vn 1e-200 0 0` is still the direction +x). */
static const double *usable_normal(const double n[3], double out[3])
{
    double sq = n[0] * n[0] + n[1] * n[1] + n[2] * n[2], len;

    if (sq > 1e-200 && sq < 1e200)
        return n;
    len = vlen(n);
    if (len == 0.0) {
        out[0] = out[1] = out[2] = 0.0;
    } else {
        out[0] = n[0] / len;
        out[1] = n[1] / len;
        out[2] = n[2] / len;
    }
    return out;
}

/* Smooth normals for the corners without a normal index. A face's own
 * normal is the sum of its fan triangles' cross products (twice its area
 * times its unit normal when it is flat, whichever corner the fan starts
 * at); a position's smooth normal is the sum of the normals of the faces
 * that use it, and *weight the sum of their lengths, to tell a sum that
 * cancelled (the two sides of a sheet) from a real one. */
static int smooth_normals(const obj *o, double **smooth, double **weight,
                          double **facen)
{
    size_t i, k, j;

    *smooth = calloc(3 * o->nv + 1, sizeof **smooth);
    *weight = calloc(o->nv + 1, sizeof **weight);
    *facen = calloc(3 * o->nface + 1, sizeof **facen);
    if (*smooth == NULL || *weight == NULL || *facen == NULL)
        return -1;
    for (i = 0; i < o->nface; i++) {
        size_t c0 = o->face[2 * i], n = o->face[2 * i + 1];
        double *fn = &(*facen)[3 * i], w;
        const double *a = &o->v[3 * o->corner[2 * c0]];
        for (k = 1; k + 1 < n; k++) {
            const double *b = &o->v[3 * o->corner[2 * (c0 + k)]];
            const double *c = &o->v[3 * o->corner[2 * (c0 + k + 1)]];
            double e1[3], e2[3];
            for (j = 0; j < 3; j++) {
                e1[j] = b[j] - a[j];
                e2[j] = c[j] - a[j];
            }
            fn[0] += e1[1] * e2[2] - e1[2] * e2[1];
            fn[1] += e1[2] * e2[0] - e1[0] * e2[2];
            fn[2] += e1[0] * e2[1] - e1[1] * e2[0];
        }
        w = vlen(fn);
        for (k = 0; k < n; k++) {
            long vi = o->corner[2 * (c0 + k)];
            for (j = 0; j < 3; j++)
                (*smooth)[3 * vi + j] += fn[j];
            (*weight)[vi] += w;
        }
    }
    return 0;
}

/* The render vertices being made from an obj: the table that finds a
 * (position, normal) pair already made, and the smooth normals (NULL when
 * every corner has a normal index). */
typedef struct {
    const obj *o;
    host_mesh *m;
    slot *tab;
    size_t tabn;               /* a power of two, over twice the corners */
    double *smooth, *weight, *facen;
} obj_builder;

static void builder_free(obj_builder *b)
{
    free(b->tab);
    free(b->smooth);
    free(b->weight);
    free(b->facen);
}

/* The table, the smooth normals if a corner needs them, the colour array.
 * Returns 0 or -1 (out of memory). */
static int builder_init(obj_builder *b, const obj *o, host_mesh *m)
{
    size_t i;

    memset(b, 0, sizeof *b);
    b->o = o;
    b->m = m;
    for (i = 0; i < o->ncorner; i++)
        if (o->corner[2 * i + 1] < 0)
            break;
    if (i < o->ncorner && smooth_normals(o, &b->smooth, &b->weight, &b->facen) < 0)
        return -1;
    b->tabn = 1;
    while (b->tabn < 2 * o->ncorner + 16)
        b->tabn *= 2;
    b->tab = malloc(b->tabn * sizeof *b->tab);
    if (b->tab == NULL)
        return -1;
    for (i = 0; i < b->tabn; i++)
        b->tab[i].vi = -2;
    if (o->any_color) {
        m->col = malloc(sizeof *m->col); /* grown with the vertices */
        if (m->col == NULL)
            return -1;
    }
    return 0;
}

/* The render vertex of corner c of face `face`: the one made before for
 * the same (position, normal) pair, or a new one. Returns its index, or -1
 * with the message in at->err. */
static long corner_vertex(obj_builder *b, size_t face, size_t c, const obj_at *at)
{
    const obj *o = b->o;
    long vi = o->corner[2 * c], ni = o->corner[2 * c + 1];
    const double *nrm;
    double col[4], unit[3];
    size_t h;
    long got;

    if (ni >= 0) {
        nrm = &o->vn[3 * ni];
    } else if (vlen(&b->smooth[3 * vi]) > 1e-9 * b->weight[vi]) {
        nrm = &b->smooth[3 * vi]; /* key (vi, -1): shared by all faces */
    } else {
        /* the faces around the position cancel (or have no area):
         * this face's own normal, a render vertex of this face only */
        nrm = &b->facen[3 * face];
        ni = -2 - (long)face;
    }
    h = hash2(vi, ni) & (b->tabn - 1);
    while (b->tab[h].vi != -2 && !(b->tab[h].vi == vi && b->tab[h].ni == ni))
        h = (h + 1) & (b->tabn - 1);
    if (b->tab[h].vi != -2)
        return (long)b->tab[h].out;
    if (b->m->nv >= MESH_MAX_VERTICES)
        return oerr(at->err, at->errlen, at->path, at->line,
                    "more than %u distinct vertices (uint16 indices)",
                    MESH_MAX_VERTICES);
    col[0] = o->vc[3 * vi];
    col[1] = o->vc[3 * vi + 1];
    col[2] = o->vc[3 * vi + 2];
    col[3] = 1.0;
    got = mesh_add_vertex(b->m, &o->v[3 * vi], usable_normal(nrm, unit),
                          o->any_color ? col : NULL);
    if (got < 0)
        return oerr(at->err, at->errlen, at->path, at->line, "out of memory");
    b->tab[h].vi = vi;
    b->tab[h].ni = ni;
    b->tab[h].out = (uint32_t)got;
    return got;
}

/* Face `face` as a fan of triangles, in the file's winding (OBJ:
 * counter-clockwise). Returns 0, or -1 with the message in at->err. */
static int add_face(obj_builder *b, size_t face, const obj_at *at)
{
    size_t c0 = b->o->face[2 * face], n = b->o->face[2 * face + 1], k;
    uint32_t idx[3] = {0, 0, 0};

    for (k = 0; k < n; k++) {
        long out = corner_vertex(b, face, c0 + k, at);
        if (out < 0)
            return -1;
        if (k < 2) {
            idx[k] = (uint32_t)out;
            continue;
        }
        idx[2] = (uint32_t)out;
        if (mesh_add_triangle_as_is(b->m, idx[0], idx[1], idx[2]) < 0)
            return oerr(at->err, at->errlen, at->path, at->line, "out of memory");
        idx[1] = (uint32_t)out;
    }
    return 0;
}

static void obj_free(obj *o)
{
    free(o->v);
    free(o->vc);
    free(o->vn);
    free(o->corner);
    free(o->face);
    free(o->face_line);
}

int mesh_read_obj(FILE *f, const char *path, host_mesh *m, char *err,
                  size_t errlen)
{
    obj o;
    obj_builder b;
    obj_at at;
    size_t i;
    int rc;

    memset(m, 0, sizeof *m);
    memset(&o, 0, sizeof o);
    memset(&b, 0, sizeof b);
    at.path = path;
    at.line = 1; /* out of memory before the first face: line 1 */
    at.err = err;
    at.errlen = errlen;
    rc = read_obj(f, path, &o, err, errlen);
    if (rc == 0 && builder_init(&b, &o, m) < 0)
        rc = oerr(err, errlen, path, at.line, "out of memory");
    for (i = 0; rc == 0 && i < o.nface; i++) {
        at.line = o.face_line[i];
        rc = add_face(&b, i, &at);
    }
    builder_free(&b);
    obj_free(&o);
    if (rc < 0)
        mesh_free(m);
    return rc;
}

int mesh_load_obj(const char *path, host_mesh *m, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    struct stat sb;
    int rc;

    memset(m, 0, sizeof *m);
    if (f == NULL) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    /* fopen() opens a directory for reading; reading it fails (EISDIR) */
    if (fstat(fileno(f), &sb) == 0 && S_ISDIR(sb.st_mode)) {
        snprintf(err, errlen, "%s: cannot read: %s", path, strerror(EISDIR));
        fclose(f);
        return -1;
    }
    rc = mesh_read_obj(f, path, m, err, errlen);
    fclose(f);
    return rc;
}
