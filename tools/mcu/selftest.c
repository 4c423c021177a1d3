/*
 * selftest.c - lights every case of selftest_cases[] and prints one hash a
 * case; built for the host (with the host library) and for each core (with
 * build/<core>/libfixlight.a). tests/system/test_mcu.sh requires the target's lines
 * to equal the host's: the library gives bit-identical results everywhere.
 *
 * Per case: fxl_compile() of the state on this machine, then every sample is
 * lit (front and back, fxl_shade and fxl_shade_batch) and the int32 results
 * hashed (FNV-1a over little-endian bytes, so the hash does not depend on
 * the machine's byte order). When the case has a const program (`host_sim
 * compile` output, made on the host) it is lit too and must give the same
 * hash as the program compiled here. Exit 0 when every case ran cleanly.
 */
#include "selftest.h"
#include "mcu_io.h"

#define NGEN 48 /* generated samples per scene-file case */
#define BATCH 8

static uint32_t fnv(uint32_t h, int32_t v)
{
    uint32_t u = (uint32_t)v;
    int i;
    for (i = 0; i < 4; i++) {
        h ^= (u >> (8 * i)) & 0xffu;
        h *= 16777619u;
    }
    return h;
}

static uint32_t fnv_color(uint32_t h, const fxl_color *c)
{
    return fnv(fnv(fnv(fnv(h, c->r), c->g), c->b), c->a);
}

/* xorshift32: the generated samples are the same on every machine */
static uint32_t rnd_state;
static uint32_t rnd(void)
{
    rnd_state ^= rnd_state << 13;
    rnd_state ^= rnd_state >> 17;
    rnd_state ^= rnd_state << 5;
    return rnd_state;
}
/* uniform in [-r, r) Q16.16, r in whole units (<= 32767) */
static fxl_fixed rnd_q(int32_t r)
{
    return (fxl_fixed)((int64_t)(rnd() % ((uint32_t)r * 131072u)) - (int64_t)r * 65536);
}

static void gen_sample(unsigned i, selftest_sample *s)
{
    /* around the scenes' usual objects (z = -5), normals of many lengths;
       a few special ones: zero normal, axis normals, huge and tiny normals */
    s->pos.x = rnd_q(3);
    s->pos.y = rnd_q(3);
    s->pos.z = -5 * 65536 + rnd_q(2);
    s->nrm.x = rnd_q(1);
    s->nrm.y = rnd_q(1);
    s->nrm.z = rnd_q(1);
    switch (i % 16) {
    case 1: s->nrm.x = s->nrm.y = s->nrm.z = 0; break;
    case 3: s->nrm.x = 0; s->nrm.y = 0; s->nrm.z = 65536; break;
    case 5: s->nrm.x *= 1000; s->nrm.y *= 1000; s->nrm.z *= 1000; break;
    case 7: s->nrm.x >>= 12; s->nrm.y >>= 12; s->nrm.z >>= 12; break;
    case 9: s->pos.x = rnd_q(30000); s->pos.y = rnd_q(30000); s->pos.z = rnd_q(30000); break;
    default: break;
    }
    s->vc.r = (fxl_fixed)(rnd() % 65537u);
    s->vc.g = (fxl_fixed)(rnd() % 65537u);
    s->vc.b = (fxl_fixed)(rnd() % 65537u);
    s->vc.a = (fxl_fixed)(rnd() % 65537u);
}

static int bad;

static uint32_t light_case(const fxl_program *pg, const selftest_case *c)
{
    uint32_t h = 2166136261u;
    unsigned i, j, n = c->samples ? c->nsamples : NGEN;
    fxl_vec3 p[BATCH], nr[BATCH];
    fxl_color vc[BATCH], f[BATCH], b[BATCH];

    rnd_state = 0x9e3779b9u;
    for (i = 0; i < n; i += BATCH) {
        unsigned m = n - i < BATCH ? n - i : BATCH;
        for (j = 0; j < m; j++) {
            selftest_sample s;
            if (c->samples)
                s = c->samples[i + j];
            else
                gen_sample(i + j, &s);
            p[j] = s.pos; nr[j] = s.nrm; vc[j] = s.vc;
        }
        /* one at a time, and as a batch: both must agree */
        for (j = 0; j < m; j++) {
            fxl_color fr, bk;
            if (fxl_shade(pg, &p[j], &nr[j], &vc[j], &fr, &bk) != FXL_OK) {
                io_puts("  fxl_shade failed\n");
                bad++;
            }
            h = fnv_color(fnv_color(h, &fr), &bk);
            f[j] = fr; b[j] = bk;
        }
        {
            fxl_color f2[BATCH], b2[BATCH];
            if (fxl_shade_batch(pg, m, p, nr, vc, f2, b2) != FXL_OK) {
                io_puts("  fxl_shade_batch failed\n");
                bad++;
            }
            for (j = 0; j < m; j++)
                if (f2[j].r != f[j].r || f2[j].g != f[j].g || f2[j].b != f[j].b || f2[j].a != f[j].a ||
                    b2[j].r != b[j].r || b2[j].g != b[j].g || b2[j].b != b[j].b || b2[j].a != b[j].a) {
                    io_puts("  fxl_shade_batch differs from fxl_shade\n");
                    bad++;
                    break;
                }
        }
    }
    return h;
}

int main(void)
{
    unsigned k;
    /* the build options results depend on: the host reference must match */
    io_puts("config FXL_MUL64=");
    io_putu(FXL_MUL64);
    io_puts(" FXL_ROUND=");
    io_putu(FXL_ROUND);
    io_puts(" FXL_RSQRT_STEPS=");
    io_putu(FXL_RSQRT_STEPS);
    io_puts(" FXL_POW_BITS=");
    io_putu(FXL_POW_LOG_BITS);
    io_puts("/");
    io_putu(FXL_POW_EXP_BITS);
    io_puts(" sizeof(fxl_program)=");
    io_putu((uint32_t)sizeof(fxl_program));
    io_puts("\n");
    for (k = 0; k < selftest_ncases; k++) {
        const selftest_case *c = &selftest_cases[k];
        static fxl_program pg; /* static: 1.4 KiB is a lot of M0+ stack */
        uint32_t h;
        if (fxl_compile(c->state, &pg) != FXL_OK) {
            io_puts("  fxl_compile failed\n");
            bad++;
        }
        h = light_case(&pg, c);
        io_puts("case ");
        io_puts(c->name);
        io_puts(" ");
        io_puthex(h);
        io_puts("\n");
        if (c->program) {
            uint32_t h2 = light_case(c->program, c);
            if (h2 != h) {
                io_puts("  MISMATCH: the const program (host_sim compile) lights differently from fxl_compile here: ");
                io_puthex(h2);
                io_puts("\n");
                bad++;
            }
        }
    }
    io_puts(bad ? "SELFTEST FAIL\n" : "SELFTEST PASS\n");
    return bad ? 1 : 0;
}
