/*
 * bench.c - the `make bench` ladder: for each scene, BENCH_NV vertices lit by
 * fxl_shade_batch() and by the float baseline (float_light.c), each between
 * two bench_mark() calls. Built for the host (callgrind --dump-before=
 * bench_mark) and for every core (QEMU + tools/mcu/plugin/insncount.so).
 * Prints, in mark order, one line per region:
 *     R <scene> <fxl|float> <vertices>
 * tools/bench/bench.sh pairs them with the marks. Also prints
 *     D <scene> <max |fxl - float| in Q16.16 units>
 * a sanity check that both compute the same equation.
 * The scenes are the ladder files (tools/bench/scenes/, as `host_sim
 * compile --state` output) plus variants made here with the public setters:
 * the same scene with a disabled light, a zero specular product, an
 * explicit 180-degree cutoff - each must cost what the plain scene costs.
 */
#include "fixlight/fixlight.h"
#include "float_light.h"
#include "mcu_io.h"
#include "bench_verts.h"

extern const fxl_state b_dir_diffuse_state, b_dir_specular_state, b_pos_att_local_state,
    b_spot_state, b_mixed8_state, b_two_sided_state;

#define Q(x) ((fxl_fixed)((x) * 65536.0 + ((x) < 0 ? -0.5 : 0.5)))

/* -DBENCH_NORMALIZE=0 (make chart): every scene with normalisation off
 * (fxl_normalize_enable(st, 0); the bench normals are unit length). */
#ifndef BENCH_NORMALIZE
#define BENCH_NORMALIZE 1
#endif

static void none(fxl_state *st) { (void)st; }

/* diffuse-only scene with a shiny material but a black light specular */
static void zero_spec(fxl_state *st)
{
    const fxl_fixed spec[4] = {Q(0.9), Q(0.9), Q(0.9), Q(1)}, black[4] = {0, 0, 0, Q(1)};
    fxl_materialv(st, FXL_FRONT_AND_BACK, FXL_SPECULAR, spec);
    fxl_materialf(st, FXL_FRONT_AND_BACK, FXL_SHININESS, Q(32));
    fxl_lightv(st, 0, FXL_SPECULAR, black);
}

/* a second light, a full positional spot, set up and then disabled */
static void disabled_light(fxl_state *st)
{
    const fxl_fixed pos[4] = {Q(0), Q(3), Q(0), Q(1)}, dir[3] = {Q(0), Q(-3), Q(-5)};
    const fxl_fixed white[4] = {Q(1), Q(1), Q(1), Q(1)};
    fxl_lightv(st, 1, FXL_POSITION, pos);
    fxl_lightv(st, 1, FXL_SPOT_DIRECTION, dir);
    fxl_lightv(st, 1, FXL_DIFFUSE, white);
    fxl_lightv(st, 1, FXL_SPECULAR, white);
    fxl_lightf(st, 1, FXL_SPOT_CUTOFF, Q(45));
    fxl_lightf(st, 1, FXL_SPOT_EXPONENT, Q(8));
    fxl_light_attenuation(st, 1, Q(1), Q(0.05), Q(0.01));
    fxl_light_enable(st, 1, 1);
    fxl_light_enable(st, 1, 0);
}

/* a spot direction and exponent with the cutoff left at (set to) 180 */
static void cutoff180(fxl_state *st)
{
    const fxl_fixed dir[3] = {Q(-1), Q(-1), Q(-2)};
    fxl_lightv(st, 0, FXL_SPOT_DIRECTION, dir);
    fxl_lightf(st, 0, FXL_SPOT_EXPONENT, Q(20));
    fxl_lightf(st, 0, FXL_SPOT_CUTOFF, Q(180));
}

static const struct {
    const char *name;
    const fxl_state *st;
    void (*variant)(fxl_state *);
} ladder[] = {
    {"dir_diffuse", &b_dir_diffuse_state, none},
    {"dir_specular", &b_dir_specular_state, none},
    {"pos_att_local", &b_pos_att_local_state, none},
    {"spot", &b_spot_state, none},
    {"mixed8", &b_mixed8_state, none},
    {"two_sided", &b_two_sided_state, none},
    {"dir_diffuse+zero_spec_product", &b_dir_diffuse_state, zero_spec},
    {"dir_specular+disabled_light", &b_dir_specular_state, disabled_light},
    {"pos_att_local+cutoff180", &b_pos_att_local_state, cutoff180},
};

static fxl_vec3 pos[BENCH_NV], nrm[BENCH_NV];
static fxl_color front[BENCH_NV], back[BENCH_NV];
static float fpos[BENCH_NV][3], fnrm[BENCH_NV][3], ffront[BENCH_NV][4], fback[BENCH_NV][4];
static fxl_program pg;
static fxl_state st;
static flt_scene fs;

__attribute__((noinline)) static void run_float(int n)
{
    int i;
    for (i = 0; i < n; i++)
        flt_shade(&fs, fpos[i], fnrm[i], ffront[i], fback[i]);
}

static int32_t absdiff(fxl_fixed a, float b)
{
    float d = (float)a - b * 65536.0f;
    return (int32_t)(d < 0 ? -d : d);
}

int main(void)
{
    unsigned k;
    int i, bad = 0;
    for (i = 0; i < BENCH_NV; i++) {
        pos[i].x = bench_verts[i][0]; pos[i].y = bench_verts[i][1]; pos[i].z = bench_verts[i][2];
        nrm[i].x = bench_verts[i][3]; nrm[i].y = bench_verts[i][4]; nrm[i].z = bench_verts[i][5];
        fpos[i][0] = pos[i].x / 65536.0f; fpos[i][1] = pos[i].y / 65536.0f; fpos[i][2] = pos[i].z / 65536.0f;
        fnrm[i][0] = nrm[i].x / 65536.0f; fnrm[i][1] = nrm[i].y / 65536.0f; fnrm[i][2] = nrm[i].z / 65536.0f;
    }
    /* warm-up outside any region (on the host: lazy binding of powf/sqrtf) */
    st = b_mixed8_state;
    fxl_compile(&st, &pg);
    flt_setup(&fs, &st);
    fxl_shade_batch(&pg, BENCH_NV, pos, nrm, NULL, front, NULL);
    run_float(BENCH_NV);
    /* calibration: an empty region (the marks' own cost) */
    io_puts("R empty - 1\n");
    bench_mark();
    bench_mark();
    for (k = 0; k < sizeof ladder / sizeof ladder[0]; k++) {
        int32_t dmax = 0;
        st = *ladder[k].st;
        ladder[k].variant(&st);
        if (!BENCH_NORMALIZE)
            fxl_normalize_enable(&st, 0);
        if (fxl_compile(&st, &pg) != FXL_OK)
            bad++;
        flt_setup(&fs, &st);
        io_puts("R "); io_puts(ladder[k].name); io_puts(" fxl "); io_putu(BENCH_NV); io_puts("\n");
        bench_mark();
        if (fxl_shade_batch(&pg, BENCH_NV, pos, nrm, NULL, front, st.two_side ? back : NULL) != FXL_OK)
            bad++;
        bench_mark();
        io_puts("R "); io_puts(ladder[k].name); io_puts(" float "); io_putu(BENCH_NV); io_puts("\n");
        bench_mark();
        run_float(BENCH_NV);
        bench_mark();
        for (i = 0; i < BENCH_NV; i++) {
            const fxl_fixed *a = &front[i].r, *b = &back[i].r;
            int c;
            for (c = 0; c < 4; c++) {
                int32_t d = absdiff(a[c], ffront[i][c]);
                if (d > dmax) dmax = d;
                if (st.two_side) {
                    d = absdiff(b[c], fback[i][c]);
                    if (d > dmax) dmax = d;
                }
            }
        }
        io_puts("D "); io_puts(ladder[k].name); io_puts(" "); io_puti(dmax); io_puts("\n");
    }
    io_puts(bad ? "BENCH FAIL\n" : "BENCH DONE\n");
    return bad;
}
