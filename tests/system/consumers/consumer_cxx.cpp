// consumer_cxx.cpp - a C++ translation unit that includes every public
// fixlight header and calls into the library: it links only if the headers
// give their declarations C linkage (extern "C") and compiles only if they
// are valid C++ (tests/system/test_consumers.sh builds it with -Wall -Wextra
// -Werror -pedantic).
#include "fixlight/fixlight.h"
#include "fixlight/fxl_config.h"
#include "fixlight/fxl_display.h"
#include "fixlight/fxl_fixed.h"
#include "fixlight/fxl_light.h"
#include "fixlight/fxl_raster.h"

#include <cstdio>

int main()
{
    static fxl_state st;
    static fxl_program prog;
    fxl_vec3 p = {0, 0, FXL_INT(-5)}, n = {0, 0, FXL_ONE};
    fxl_color c;
    fxl_mat4 m;

    fxl_state_init(&st);
    if (fxl_light_enable(&st, 0, 1) != FXL_OK || fxl_compile(&st, &prog) != FXL_OK)
        return 1;
    if (fxl_shade(&prog, &p, &n, nullptr, &c, nullptr) != FXL_OK)
        return 1;
    fxl_mat4_identity(&m);
    std::printf("c++ shade %ld, rgb565 white %u\n", (long)c.r,
                (unsigned)fxl_rgb565(FXL_ONE, FXL_ONE, FXL_ONE, 0, 0, 0));
    return c.r >= 55049 && c.r <= 55051 && m.m[0][0] == FXL_ONE ? 0 : 1;
}
