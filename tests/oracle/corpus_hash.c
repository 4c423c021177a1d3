/*
 * corpus_hash.c - a hash of the library's outputs over the accuracy corpus
 * (every tests/oracle/scene_gen.c category at its default seed and full scale):
 * the determinism check (make determinism) compares it between compilers
 * and optimisation levels; the firmware harness can compare it with the
 * same corpus lit on emulated cores.
 *
 * For every sample: scene_to_fxl -> fxl_compile -> fxl_shade (position,
 * normal, vertex colour, front and back), and the Q16.16 bits of all eight
 * output channels (front RGBA, back RGBA; back is the library's copy of the
 * front without two-sided lighting) go into a 64-bit FNV-1a hash, each
 * int32 as 4 bytes little-endian (so the hash does not depend on the
 * target's byte order). The inputs as the library sees them (the Q16.16
 * values of the state's setters' arguments and of the vertex) get their
 * own hash, so a mismatch can be told apart: different inputs (the double
 * arithmetic of the generator) or different lighting.
 *
 * Output, one line per category then the total:
 *     CATEGORY SAMPLES in=HEX16 out=HEX16
 *     total SAMPLES in=HEX16 out=HEX16
 * The total hashes are over every category's bytes in order.
 *
 * Usage: corpus_hash [--category NAME]... [--scale X] [--seed N]
 * Lights beyond FXL_MAX_LIGHTS are disabled (builds with fewer slots).
 * The hashing itself (ch_*) is plain C99 integer code, no float, so it can
 * be lifted into firmware.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixlight/fixlight.h"
#include "scene/scene.h"
#include "scene/scene_fxl.h"
#include "oracle/scene_gen.h"

/* ---- FNV-1a 64 over little-endian int32s (integer only) ----------------- */
typedef struct {
    uint64_t h;
} ch_hash;

#define CH_FNV_OFFSET 0xcbf29ce484222325ull
#define CH_FNV_PRIME 0x100000001b3ull

static void ch_init(ch_hash *c)
{
    c->h = CH_FNV_OFFSET;
}

static void ch_i32(ch_hash *c, int32_t v)
{
    uint32_t u = (uint32_t)v;
    int i;
    for (i = 0; i < 4; i++) {
        c->h ^= (u >> (8 * i)) & 0xffu;
        c->h *= CH_FNV_PRIME;
    }
}

static void ch_color(ch_hash *c, const fxl_color *v)
{
    ch_i32(c, v->r);
    ch_i32(c, v->g);
    ch_i32(c, v->b);
    ch_i32(c, v->a);
}

/* ---- the corpus ----------------------------------------------------------- */
typedef struct {
    ch_hash in, out, tin, tout;
    size_t samples, errors;
} ctx;

static void hash_state(ch_hash *c, const fxl_state *st)
{
    unsigned i, f;
    ch_color(c, &st->model_ambient);
    ch_i32(c, st->local_viewer);
    ch_i32(c, st->two_side);
    ch_i32(c, st->separate_specular);
    ch_i32(c, st->color_material);
    ch_i32(c, st->color_material_face);
    for (f = 0; f < 2; f++) {
        const fxl_material *m = &st->material[f];
        ch_color(c, &m->ambient);
        ch_color(c, &m->diffuse);
        ch_color(c, &m->specular);
        ch_color(c, &m->emission);
        ch_i32(c, m->shininess);
    }
    for (i = 0; i < FXL_MAX_LIGHTS; i++) {
        const fxl_light *l = &st->light[i];
        ch_i32(c, l->enabled);
        ch_color(c, &l->ambient);
        ch_color(c, &l->diffuse);
        ch_color(c, &l->specular);
        ch_i32(c, l->position.x);
        ch_i32(c, l->position.y);
        ch_i32(c, l->position.z);
        ch_i32(c, l->position.w);
        ch_i32(c, l->spot_direction.x);
        ch_i32(c, l->spot_direction.y);
        ch_i32(c, l->spot_direction.z);
        ch_i32(c, l->spot_exponent);
        ch_i32(c, l->spot_cutoff);
        ch_i32(c, l->attenuation[0]);
        ch_i32(c, l->attenuation[1]);
        ch_i32(c, l->attenuation[2]);
    }
}

static void both(ctx *x, int which, int32_t v)
{
    ch_i32(which ? &x->out : &x->in, v);
    ch_i32(which ? &x->tout : &x->tin, v);
}

static void each_scene(const scene *sc0, const scene_sample *s, size_t n,
                       void *vctx)
{
    ctx *x = vctx;
    scene sc = *sc0;
    fxl_state st;
    fxl_program pg;
    size_t i;
    int k;

    for (k = FXL_MAX_LIGHTS; k < SCENE_MAX_LIGHTS; k++)
        sc.light[k].enabled = 0;
    if (scene_to_fxl(&sc, &st) != FXL_OK || fxl_compile(&st, &pg) != FXL_OK) {
        x->errors++;
        return;
    }
    hash_state(&x->in, &st);
    hash_state(&x->tin, &st);
    for (i = 0; i < n; i++) {
        fxl_vec3 p, nn;
        fxl_color vc, f, b;
        scene_sample_fxl(&s[i], &p, &nn, &vc);
        both(x, 0, p.x); both(x, 0, p.y); both(x, 0, p.z);
        both(x, 0, nn.x); both(x, 0, nn.y); both(x, 0, nn.z);
        both(x, 0, vc.r); both(x, 0, vc.g); both(x, 0, vc.b); both(x, 0, vc.a);
        if (fxl_shade(&pg, &p, &nn, &vc, &f, &b) != FXL_OK) {
            x->errors++;
            continue;
        }
        both(x, 1, f.r); both(x, 1, f.g); both(x, 1, f.b); both(x, 1, f.a);
        both(x, 1, b.r); both(x, 1, b.g); both(x, 1, b.b); both(x, 1, b.a);
        x->samples++;
    }
}

int main(int argc, char **argv)
{
    int ncat = gen_category_count(), c, i, any = 0;
    int *want = calloc((size_t)ncat, sizeof *want);
    double scale = 1.0;
    uint64_t seed = 0;
    ctx x;
    size_t total = 0;

    if (want == NULL)
        return 2;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--category") == 0 && i + 1 < argc) {
            c = gen_category_find(argv[++i]);
            if (c < 0) {
                fprintf(stderr, "corpus_hash: unknown category '%s'\n", argv[i]);
                return 2;
            }
            want[c] = any = 1;
        } else if (strcmp(argv[i], "--scale") == 0 && i + 1 < argc) {
            scale = atof(argv[++i]);
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            seed = strtoull(argv[++i], NULL, 0);
        } else {
            fprintf(stderr, "usage: corpus_hash [--category NAME]... "
                            "[--scale X] [--seed N]\n");
            return 2;
        }
    }
    memset(&x, 0, sizeof x);
    ch_init(&x.tin);
    ch_init(&x.tout);
    for (c = 0; c < ncat; c++) {
        if (any && !want[c])
            continue;
        ch_init(&x.in);
        ch_init(&x.out);
        x.samples = 0;
        gen_category(c, seed, scale, each_scene, &x);
        printf("%-18s %6lu in=%016llx out=%016llx\n", gen_category_name(c),
               (unsigned long)x.samples, (unsigned long long)x.in.h,
               (unsigned long long)x.out.h);
        total += x.samples;
    }
    printf("%-18s %6lu in=%016llx out=%016llx\n", "total", (unsigned long)total,
           (unsigned long long)x.tin.h, (unsigned long long)x.tout.h);
    free(want);
    if (x.errors) {
        fprintf(stderr, "corpus_hash: %lu library errors\n",
                (unsigned long)x.errors);
        return 1;
    }
    return 0;
}
