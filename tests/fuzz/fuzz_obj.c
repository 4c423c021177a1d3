/*
 * fuzz_obj.c - libFuzzer target 3: the Wavefront OBJ loader
 * (host_sim/mesh/obj_load.c, mesh_read_obj()) on arbitrary bytes.
 *
 * Input: an OBJ file, read through fmemopen() under the name "<fuzz-obj>".
 * The error buffer is sometimes tiny (1..40 bytes) or NULL, to exercise
 * message truncation. Checked (abort() = finding):
 *   - the return value is 0 or -1;
 *   - on success: 1..65536 vertices, pos and nrm arrays present, at least
 *     one triangle, every index < the vertex count, every vertex used by a
 *     triangle (vertices are made only for face corners), every normal
 *     either exactly zero or of length 1 within the Q16.16 rounding
 *     (|len - 1| <= 1e-4), and the triangle count equal to the sum of
 *     (corners - 2) over the `f` lines, counted here by a separate word
 *     splitter (a polygon of any size becomes a fan);
 *   - on error: the mesh is left empty (all pointers NULL, counts 0), and
 *     the message is NUL-terminated within the buffer, one line, and starts
 *     with "<fuzz-obj>:LINE: " with LINE >= 1.
 * The sanitizers catch out-of-bounds accesses (as the loader once did: a
 * corner without a normal index in a file with `vn` lines read a smooth
 * normal array that was never made), leaks, overflows.
 */
#define _GNU_SOURCE 1
#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh/mesh.h"
#include "scene/scene_parse.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FAIL(...)                                                              \
    do {                                                                       \
        fprintf(stderr, "fuzz_obj: " __VA_ARGS__);                             \
        fprintf(stderr, "\n");                                                 \
        abort();                                                               \
    } while (0)

static const char OBJ_NAME[] = "<fuzz-obj>";
static unsigned long stat_ok, stat_err, stat_vertices, stat_triangles;

static void check_message(const char *err, size_t errlen)
{
    size_t len, nl = strlen(OBJ_NAME);
    const char *p;

    if (err == NULL || errlen == 0)
        return;
    len = strnlen(err, errlen);
    if (len >= errlen)
        FAIL("error message not NUL-terminated within its %zu bytes", errlen);
    if (errlen < SCENE_ERR_LEN)
        return; /* cut: only the termination is checked */
    if (len == 0)
        FAIL("error without a message");
    if (strchr(err, '\n'))
        FAIL("error message has a newline: '%s'", err);
    if (strncmp(err, OBJ_NAME, nl) != 0 || err[nl] != ':')
        FAIL("error message does not start with '%s:': '%s'", OBJ_NAME, err);
    p = err + nl + 1;
    if (!(*p >= '1' && *p <= '9'))
        FAIL("error message has no line number >= 1: '%s'", err);
    while (*p >= '0' && *p <= '9')
        p++;
    if (p[0] != ':' || p[1] != ' ' || p[2] == '\0')
        FAIL("error message has no 'LINE: message': '%s'", err);
}

/* Triangles an accepted file must give: sum of (corners - 2) over its `f`
 * lines, with the file's rules for words (whitespace-separated, `#` starts
 * a comment, a UTF-8 byte-order mark before the first line is skipped). */
static unsigned long expected_triangles(const uint8_t *data, size_t size)
{
    unsigned long total = 0;
    size_t i = 0;

    if (size >= 3 && memcmp(data, "\xef\xbb\xbf", 3) == 0)
        i = 3;
    while (i < size) {
        size_t words = 0, end = i;
        int first_is_f = 0, in_word = 0, comment = 0;
        while (end < size && data[end] != '\n')
            end++;
        for (; i < end; i++) {
            int c = data[i];
            if (c == '#')
                comment = 1;
            if (comment || isspace(c)) {
                in_word = 0;
                continue;
            }
            if (!in_word) {
                words++;
                in_word = 1;
                /* the statement word is exactly "f" */
                if (words == 1)
                    first_is_f = c == 'f' && (i + 1 >= end ||
                                              isspace(data[i + 1]) ||
                                              data[i + 1] == '#');
            }
        }
        if (first_is_f && words >= 4)
            total += (unsigned long)(words - 3);
        i = end + 1;
    }
    return total;
}

static void check_mesh(const host_mesh *m, const uint8_t *data, size_t size)
{
    unsigned char *used;
    unsigned long want;
    uint32_t i;

    if (m->nv == 0 || m->nv > MESH_MAX_VERTICES)
        FAIL("accepted a mesh of %lu vertices", (unsigned long)m->nv);
    if (m->pos == NULL || m->nrm == NULL || m->idx == NULL)
        FAIL("accepted a mesh without its arrays");
    if (m->nt == 0)
        FAIL("accepted a mesh without triangles");
    want = expected_triangles(data, size);
    if (m->nt != want)
        FAIL("%lu triangles, the f lines give %lu", (unsigned long)m->nt, want);
    used = calloc(m->nv, 1);
    if (used == NULL)
        return;
    for (i = 0; i < 3 * m->nt; i++) {
        if (m->idx[i] >= m->nv)
            FAIL("index %u of %lu vertices", (unsigned)m->idx[i],
                 (unsigned long)m->nv);
        used[m->idx[i]] = 1;
    }
    for (i = 0; i < m->nv; i++) {
        double x = m->nrm[i].x / 65536.0, y = m->nrm[i].y / 65536.0,
               z = m->nrm[i].z / 65536.0;
        double len = sqrt(x * x + y * y + z * z);
        if (!used[i])
            FAIL("vertex %lu is used by no triangle", (unsigned long)i);
        if (len != 0.0 && !(fabs(len - 1.0) <= 1e-4))
            FAIL("vertex %lu: normal (%.6f %.6f %.6f) of length %.6f",
                 (unsigned long)i, x, y, z, len);
    }
    free(used);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t errlen;
    char *err = NULL;
    host_mesh m;
    FILE *f;
    int rc;

    /* the error buffer: usually full size, sometimes tiny or NULL */
    errlen = size % 7 == 3 ? 1 + size % 40 : SCENE_ERR_LEN;
    if (size % 11 != 5) {
        err = malloc(errlen);
        if (err == NULL)
            return 0;
        memset(err, 'x', errlen);
    }
    memset(&m, 0xa5, sizeof m); /* the loader must set every field */
    f = size ? fmemopen((void *)data, size, "r") : fopen("/dev/null", "r");
    if (f == NULL)
        FAIL("fmemopen failed");
    rc = mesh_read_obj(f, OBJ_NAME, &m, err, err ? errlen : 0);
    fclose(f);
    if (rc == 0) {
        stat_ok++;
        stat_vertices += m.nv;
        stat_triangles += m.nt;
        check_mesh(&m, data, size);
        mesh_free(&m);
    } else if (rc == -1) {
        stat_err++;
        if (m.pos || m.nrm || m.col || m.idx || m.nv || m.nt || m.cap_v ||
            m.cap_t)
            FAIL("an error left a partly made mesh");
        check_message(err, errlen);
    } else {
        FAIL("mesh_read_obj returned %d", rc);
    }
    free(err);
    return 0;
}

void fuzz_target_summary(FILE *o);
void fuzz_target_summary(FILE *o)
{
    fprintf(o, "fuzz_obj: %lu files accepted (%lu vertices, %lu triangles), "
               "%lu refused\n", stat_ok, stat_vertices, stat_triangles,
            stat_err);
}
