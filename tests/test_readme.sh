#!/bin/sh
# The C example in README.md must compile as C99 with -Werror and run:
# extract it, add a main that lights one vertex, check the colour.
set -eu
out=${BUILD:-build}/readme
mkdir -p "$out"
awk '/^```c/{f=1;next} /^```/{f=0} f' README.md > "$out/example.c"
cat > "$out/main.c" <<'C'
#include <stdio.h>
#include "fixlight/fixlight.h"
void scene_setup(void);
void light_mesh(size_t n, const fxl_vec3 *pos, const fxl_vec3 *nrm, fxl_color *out);
int main(void)
{
    fxl_vec3 p = {0, 0, FXL_INT(-5)}, n = {FXL_INT(1), FXL_INT(1), FXL_INT(2)};
    fxl_color c;
    scene_setup();
    light_mesh(1, &p, &n, &c);
    /* n along the light: ambient 0.2*0.2 + diffuse 0.8 + specular 1 -> R clamps to 1;
       G = 0.04 + 0.1 + 1 -> 1 as well; alpha = 1 */
    printf("%d %d %d %d\n", c.r, c.g, c.b, c.a);
    return !(c.r == FXL_ONE && c.a == FXL_ONE);
}
C
${CC:-cc} -std=c99 -pedantic -Wall -Wextra -Werror -Iinclude "$out/example.c" "$out/main.c" "${BUILD:-build}/libfixlight.a" -o "$out/example"
"$out/example"
echo "README example compiles and lights as expected"
