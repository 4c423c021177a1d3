/*
 * compile_target.c - fxl_compile() as a target of either FXL_MUL64 setting
 * computes it. The program's accumulator scale and the last bits of its
 * unit vectors depend on FXL_MUL64, so each setting has its own copy of the
 * library, built by mk/compile_targets.mk with every symbol renamed
 * (fxl_compile -> mul64_0_fxl_compile, mul64_1_fxl_compile).
 */
#include "emit/compile.h"

fxl_status mul64_0_fxl_compile(const fxl_state *st, fxl_program *prog);
fxl_status mul64_1_fxl_compile(const fxl_state *st, fxl_program *prog);

fxl_status compile_for_mul64(int mul64, const fxl_state *st, fxl_program *pg)
{
    return mul64 ? mul64_1_fxl_compile(st, pg) : mul64_0_fxl_compile(st, pg);
}
