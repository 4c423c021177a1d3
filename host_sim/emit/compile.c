/*
 * compile.c - the emitter of `host_sim compile` (the command itself:
 * compile_cmd.c): an fxl_program or fxl_state as C data.
 *
 * The command parses SCENE, builds its fxl_state through the public
 * setters, runs fxl_compile() and prints the fxl_program field by field as
 * a C99 designated initialiser:
 *
 *     #include "fixlight/fixlight.h"
 *     const fxl_program NAME_program = { .flags = ..., ... };
 *
 * The firmware then calls fxl_shade(&NAME_program, ...) with no set-up. The
 * struct uses only fixed-width types, so its layout is the same on the host
 * and on the 32-bit targets; the file carries a size check that stops the
 * build if a target lays it out differently (or if the library changed
 * fxl_program since the file was generated: regenerate it then).
 * --state-only writes just the state (which depends on no build option).
 * --state also writes `const fxl_state NAME_state` (the state it was compiled
 * from; the MCU self-test compiles it on the target and checks both light
 * identically). NAME defaults to the scene file's base name, made an
 * identifier.
 */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "emit/compile.h"
#include "fixlight/fxl_params.h"

/* The emitter walks a table of each struct's fields (name, offset, element
 * kind, array dimensions), so the output reads like the struct. When the
 * library changes fxl_program, change the rows below: a row whose size does
 * not match its field, or a field with no row (a gap in the struct), stops
 * `host_sim compile` with a message instead of writing wrong data. */
enum kind { K_HEX16, K_HEX32, K_U8, K_I8, K_I32, K_Q16, K_Q30, K_I64, K_STRUCT };
typedef struct field field;
struct field {
    const char *name;
    size_t off, size;  /* offsetof, sizeof the whole field */
    enum kind kind;
    int dim[3];        /* array dimensions, 0 = none */
    const field *sub;  /* K_STRUCT: the element's table */
    size_t sub_size;   /* K_STRUCT: sizeof an element */
};
#define FLD(T, f, k, d0, d1, d2) {#f, offsetof(T, f), sizeof(((T *)0)->f), k, {d0, d1, d2}, NULL, 0}
#define SUB(T, f, ST, tab, d0) {#f, offsetof(T, f), sizeof(((T *)0)->f), K_STRUCT, {d0, 0, 0}, tab, sizeof(ST)}
#define END {NULL, 0, 0, K_U8, {0, 0, 0}, NULL, 0}

static const field light_prog_fields[] = {
    FLD(fxl_program_light, flags, K_HEX16, 0, 0, 0),
    FLD(fxl_program_light, dir, K_Q30, 3, 0, 0),
    FLD(fxl_program_light, pos, K_I64, 3, 0, 0),
    FLD(fxl_program_light, half, K_Q30, 3, 0, 0),
    FLD(fxl_program_light, spot_dir, K_Q30, 3, 0, 0),
    FLD(fxl_program_light, spot_cos, K_Q30, 0, 0, 0),
    FLD(fxl_program_light, spot_exp, K_Q16, 0, 0, 0),
    FLD(fxl_program_light, att_m, K_I32, 3, 0, 0),
    FLD(fxl_program_light, att_e, K_I8, 3, 0, 0),
    FLD(fxl_program_light, col, K_I32, 2, 3, 3),
    END};
static const field prog_fields[] = {
    FLD(fxl_program, magic, K_HEX32, 0, 0, 0),
    FLD(fxl_program, flags, K_HEX16, 0, 0, 0),
    FLD(fxl_program, nlights, K_U8, 0, 0, 0),
    FLD(fxl_program, ngroups, K_U8, 0, 0, 0),
    FLD(fxl_program, acc_frac, K_I8, 0, 0, 0),
    FLD(fxl_program, mant_bits, K_I8, 0, 0, 0),
    FLD(fxl_program, route, K_U8, 2, 3, 0),
    FLD(fxl_program, shininess, K_Q16, 2, 0, 0),
    FLD(fxl_program, alpha, K_Q16, 2, 0, 0),
    FLD(fxl_program, base, K_I64, 2, 3, 0),
    FLD(fxl_program, base32, K_I32, 3, 0, 0),
    FLD(fxl_program, pow_cut, K_I32, 0, 0, 0),
    FLD(fxl_program, cm_base, K_I64, 2, 3, 0),
    SUB(fxl_program, light, fxl_program_light, light_prog_fields, FXL_MAX_LIGHTS),
    END};
/* The state's lighting fields from the library's table
 * (fixlight/fxl_params.h), in its order (the fields' order): Q16.16 values,
 * an array of N * NAMES of them unless there is one; the model's int rows
 * are uint8_t. */
#define DIM(N, K) ((N) * (K) == 1 ? 0 : (N) * (K))
#define KIND_OF(R) ((R) == FXL_PR_BOOL || (R) == FXL_PR_CHOICE ? K_U8 : K_Q16)
#define LIGHT_FLD(P, GL, W, F, N, K, R, LIM, D, D0) FLD(fxl_light, F, KIND_OF(R), DIM(N, K), 0, 0),
#define MATERIAL_FLD(P, GL, W, F, N, K, R, LIM, D) FLD(fxl_material, F, KIND_OF(R), DIM(N, K), 0, 0),
#define MODEL_FLD(P, GL, W, F, N, K, R, LIM, D) FLD(fxl_state, F, KIND_OF(R), DIM(N, K), 0, 0),
static const field material_fields[] = {
    FXL_MATERIAL_PARAMS(MATERIAL_FLD)
    END};
static const field light_fields[] = {
    FLD(fxl_light, enabled, K_U8, 0, 0, 0),
    FXL_LIGHT_PARAMS(LIGHT_FLD)
    END};
static const field state_fields[] = {
    FXL_MODEL_PARAMS(MODEL_FLD)
    FLD(fxl_state, color_material, K_U8, 0, 0, 0),
    FLD(fxl_state, color_material_face, K_U8, 0, 0, 0),
    FLD(fxl_state, normalize, K_U8, 0, 0, 0),
    SUB(fxl_state, material, fxl_material, material_fields, 2),
    SUB(fxl_state, light, fxl_light, light_fields, FXL_MAX_LIGHTS),
    END};

static size_t kind_size(enum kind k)
{
    switch (k) {
    case K_U8: case K_I8: return 1;
    case K_HEX16: return 2;
    case K_I64: return 8;
    default: return 4;
    }
}

/* Checks a table against its struct: sizes match, no field left out. */
static int check_table(const char *sname, const field *t, size_t ssize)
{
    size_t at = 0, i;
    for (i = 0; t[i].name; i++) {
        size_t n = 1, k;
        for (k = 0; k < 3 && t[i].dim[k]; k++)
            n *= (size_t)t[i].dim[k];
        n *= t[i].kind == K_STRUCT ? t[i].sub_size : kind_size(t[i].kind);
        if (n != t[i].size) {
            fprintf(stderr, "host_sim compile: %s.%s has changed size in the library: update host_sim/emit/compile.c\n", sname, t[i].name);
            return -1;
        }
        /* padding before a field is shorter than its alignment */
        if (t[i].off < at || t[i].off - at >= (t[i].kind == K_STRUCT ? 8 : kind_size(t[i].kind))) {
            fprintf(stderr, "host_sim compile: %s has a field before %s that host_sim/emit/compile.c does not know: update it\n", sname, t[i].name);
            return -1;
        }
        if (t[i].kind == K_STRUCT && check_table(t[i].name, t[i].sub, t[i].sub_size) < 0)
            return -1;
        at = t[i].off + t[i].size;
    }
    if (ssize - at >= 8) {
        fprintf(stderr, "host_sim compile: %s ends with a field host_sim/emit/compile.c does not know: update it\n", sname);
        return -1;
    }
    return 0;
}

static void ind(FILE *o, int d)
{
    while (d-- > 0)
        fputs("    ", o);
}

static void put_scalar(FILE *o, enum kind k, const unsigned char *p)
{
    uint8_t u8; int8_t i8; uint16_t u16; uint32_t u32; int32_t i32; int64_t i64;
    switch (k) {
    case K_U8: memcpy(&u8, p, 1); fprintf(o, "%u", u8); break;
    case K_I8: memcpy(&i8, p, 1); fprintf(o, "%d", i8); break;
    case K_HEX16: memcpy(&u16, p, 2); fprintf(o, "0x%04x", u16); break;
    case K_HEX32: memcpy(&u32, p, 4); fprintf(o, "0x%08lxu", (unsigned long)u32); break;
    case K_I32:
        memcpy(&i32, p, 4);
        /* INT32_MIN (pow_cut of shininess 0) without a literal 2^31 */
        if (i32 == INT32_MIN)
            fputs("(-2147483647 - 1)", o);
        else
            fprintf(o, "%ld", (long)i32);
        break;
    case K_Q16: memcpy(&i32, p, 4); fprintf(o, "%ld /* %.6f */", (long)i32, i32 / 65536.0); break;
    case K_Q30: memcpy(&i32, p, 4); fprintf(o, "%ld /* %.9f */", (long)i32, i32 / 1073741824.0); break;
    case K_I64: memcpy(&i64, p, 8); fprintf(o, "INT64_C(%lld)", (long long)i64); break;
    default: break;
    }
}

/* dims d[0..] of elements of kind k at p, as nested braces */
static const unsigned char *put_array(FILE *o, enum kind k, const int *d, int nd, const unsigned char *p)
{
    int i;
    if (nd == 0 || d[0] == 0) {
        put_scalar(o, k, p);
        return p + kind_size(k);
    }
    fputc('{', o);
    for (i = 0; i < d[0]; i++) {
        if (i)
            fputs(", ", o);
        p = put_array(o, k, d + 1, nd - 1, p);
    }
    fputc('}', o);
    return p;
}

/* limit: how many elements of a struct array to write (the rest stay 0) */
static void emit_fields(FILE *o, const field *t, const void *base, int depth, size_t limit)
{
    size_t i, j;
    for (i = 0; t[i].name; i++) {
        const unsigned char *p = (const unsigned char *)base + t[i].off;
        ind(o, depth);
        if (t[i].kind == K_STRUCT) {
            size_t n = (size_t)t[i].dim[0] < limit ? (size_t)t[i].dim[0] : limit;
            fprintf(o, ".%s = {\n", t[i].name);
            for (j = 0; j < n; j++) {
                ind(o, depth + 1);
                fprintf(o, "[%lu] = {\n", (unsigned long)j);
                emit_fields(o, t[i].sub, p + j * t[i].sub_size, depth + 2, (size_t)-1);
                ind(o, depth + 1);
                fputs("},\n", o);
            }
            ind(o, depth);
            fputs("},\n", o);
            continue;
        }
        fprintf(o, ".%s = ", t[i].name);
        put_array(o, t[i].kind, t[i].dim, 3, p);
        fputs(",\n", o);
    }
}

int compile_check_layout(void)
{
    if (check_table("fxl_program", prog_fields, sizeof(fxl_program)) < 0 ||
        check_table("fxl_state", state_fields, sizeof(fxl_state)) < 0)
        return -1;
    return 0;
}

/* NAME_shade_batch: the entry of the program's kernel (fxl_light.h), so
 * that a firmware calling it links only that kernel */
static void emit_kernel_entry(FILE *o, const char *name, const fxl_program *p)
{
    const char *k = fxl_program_kernel_name(p);
    if (!k)
        return;
    fprintf(o, "/* %s_shade_batch(&%s_program, ...) is fxl_shade_batch(&%s_program, ...)\n"
               " * linking only this program's kernel, %s (-Wl,--gc-sections) */\n",
            name, name, name, k);
    fprintf(o, "extern const fxl_shade_batch_fn %s_shade_batch;\n", name);
    fprintf(o, "const fxl_shade_batch_fn %s_shade_batch = fxl_shade_batch_%s;\n", name, k);
}

void compile_emit_program(FILE *o, const char *name, const fxl_program *p)
{
    fprintf(o, "extern const fxl_program %s_program;\n", name);
    fprintf(o, "const fxl_program %s_program = {\n", name);
    emit_fields(o, prog_fields, p, 1, p->nlights); /* unused light slots: 0 */
    fputs("};\n", o);
    emit_kernel_entry(o, name, p);
}

void compile_emit_state(FILE *o, const char *name, const fxl_state *s)
{
    fprintf(o, "extern const fxl_state %s_state;\n", name);
    fprintf(o, "const fxl_state %s_state = {\n", name);
    emit_fields(o, state_fields, s, 1, (size_t)-1);
    fputs("};\n", o);
}

/* The program depends on the library's build options (FXL_MUL64 sets the
 * accumulator scale, and is 0 by default on armv6-m) and layout: the file
 * refuses to build against a library that differs from this one. */
void compile_emit_build_check(FILE *o, const char *name, int mul64)
{
    fprintf(o, "/* Made for a library built with these options (FXL_MUL64=%d: the default\n"
               " * on %s). For the other setting regenerate with\n"
               " * `host_sim compile --mcu CORE` or `--mul64 0|1`; the other options must\n"
               " * match the host_sim build (CFLAGS=-DFXL_...=N). */\n"
               "#if FXL_MAX_LIGHTS != %d || FXL_MUL64 != %d || FXL_ROUND != %d || FXL_RSQRT_STEPS != %d || \\\n"
               "    FXL_POW_LOG_BITS != %d || FXL_POW_EXP_BITS != %d\n"
               "#error \"%s: generated for other fixlight build options: regenerate (host_sim compile --mcu CORE or --mul64 0|1)\"\n"
               "#endif\n"
               "typedef char %s_layout_check[sizeof(fxl_program) == %lu ? 1 : -1];\n\n",
            mul64, mul64 ? "Cortex-M3/M4/M7/M33, RV32IM" : "Cortex-M0/M0+/M1/M23",
            FXL_MAX_LIGHTS, mul64, FXL_ROUND, FXL_RSQRT_STEPS, FXL_POW_LOG_BITS, FXL_POW_EXP_BITS,
            name, name, (unsigned long)sizeof(fxl_program));
}
