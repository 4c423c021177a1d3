#!/bin/sh
# The ways a firmware project takes fixlight in, each built out of tree and
# run (tests/system/consumers/): CMake add_subdirectory, FetchContent (from this
# repository's git, the commit checked out now), find_package after
# `cmake --install` (a C and a C++ program), `make install` + pkg-config
# (C and C++), fixlight.mk in a firmware-style Makefile, and a Cortex-M0+ /
# Cortex-M4 cross build with cmake/arm-none-eabi.cmake (built and linked
# with newlib's nosys stubs; not run). Each program lights a vertex and
# draws a frame and exits 0 only on the exact expected result.
set -u
# a consumer brings its own flags: none of the calling make's (a sanitized
# `make test` exports CFLAGS, which would reach cmake and the Makefile)
unset CFLAGS CXXFLAGS LDFLAGS CPPFLAGS MAKEFLAGS MFLAGS MAKELEVEL
ROOT=$(pwd)
O=${FXL_BUILD:-build}/consumers
case $O in /*) ;; *) O=$ROOT/$O ;; esac
rm -rf "$O"; mkdir -p "$O"
pass=0; fail=0
ok()   { echo "ok   $1"; pass=$((pass + 1)); }
bad()  { echo "FAIL $1 (log: $2)"; tail -n 15 "$2"; fail=$((fail + 1)); }
# run NAME LOG CMD...: a step that must succeed
step() { n=$1; l=$2; shift 2; "$@" >> "$l" 2>&1 || { bad "$n: $*" "$l"; return 1; }; }
C=tests/system/consumers

# 1. add_subdirectory
l=$O/subdir.log
step subdir "$l" cmake -S $C/cmake_subdir -B "$O/subdir" -DFIXLIGHT_SOURCE="$ROOT" &&
step subdir "$l" cmake --build "$O/subdir" -j2 &&
step subdir "$l" "$O/subdir/consumer" && ok "CMake add_subdirectory: $(tail -n 1 "$l")"

# 2. FetchContent from git (the commit checked out; uncommitted changes are not in it)
l=$O/fetch.log
if git rev-parse HEAD >/dev/null 2>&1; then
    step fetch "$l" cmake -S $C/cmake_fetch -B "$O/fetch" -DFIXLIGHT_GIT="$ROOT" -DFIXLIGHT_TAG="$(git rev-parse HEAD)" &&
    step fetch "$l" cmake --build "$O/fetch" -j2 &&
    step fetch "$l" "$O/fetch/consumer" && ok "CMake FetchContent (git $(git rev-parse --short HEAD)): $(tail -n 1 "$l")"
else
    bad "FetchContent: not a git checkout" /dev/null
fi

# 3. cmake --install, then find_package (C and C++), with a build option
l=$O/find.log
step find "$l" cmake -S . -B "$O/lib" -DFXL_MAX_LIGHTS=4 &&
step find "$l" cmake --build "$O/lib" -j2 &&
step find "$l" cmake --install "$O/lib" --prefix "$O/prefix" &&
step find "$l" cmake -S $C/cmake_find -B "$O/find" -DCMAKE_PREFIX_PATH="$O/prefix" &&
step find "$l" cmake --build "$O/find" -j2 &&
step find "$l" "$O/find/consumer" && step find "$l" "$O/find/consumer_cxx" &&
grep -q 'FXL_MAX_LIGHTS=4' "$O/prefix/lib/cmake/fixlight/fixlightTargets.cmake" &&
ok "CMake install + find_package, C and C++ (FXL_MAX_LIGHTS=4 exported): $(tail -n 1 "$l")" ||
{ [ -s "$l" ] && grep -q 'c++ shade' "$l" && bad "find_package: FXL_MAX_LIGHTS=4 not in the exported target" "$l"; }

# 4. make install PREFIX DESTDIR + pkg-config
l=$O/pkgconfig.log
step pkgconfig "$l" make --no-print-directory -s install BUILD="$O/make-lib" CFLAGS=-DFXL_MAX_LIGHTS=4 PREFIX=/opt/fixlight DESTDIR="$O/dest" &&
PC="$O/dest/opt/fixlight/lib/pkgconfig" &&
step pkgconfig "$l" sh -c "cc -std=c99 -Wall -Wextra -Werror $C/consumer.c \$(PKG_CONFIG_PATH=$PC pkg-config --cflags --libs fixlight) -o $O/pc_consumer" &&
step pkgconfig "$l" sh -c "c++ -std=c++11 -Wall -Wextra -Werror -pedantic $C/consumer_cxx.cpp \$(PKG_CONFIG_PATH=$PC pkg-config --cflags --libs fixlight) -o $O/pc_consumer_cxx" &&
step pkgconfig "$l" "$O/pc_consumer" && step pkgconfig "$l" "$O/pc_consumer_cxx" &&
PKG_CONFIG_PATH=$PC pkg-config --cflags fixlight | grep -q -- '-DFXL_MAX_LIGHTS=4' &&
ok "make install + pkg-config, C and C++ ($(PKG_CONFIG_PATH=$PC pkg-config --modversion fixlight), Cflags carry -DFXL_MAX_LIGHTS=4)" ||
{ grep -q 'c++ shade' "$l" && bad "pkg-config: Cflags lack the build option" "$l"; }

# 5. fixlight.mk
l=$O/makefile.log
step makefile "$l" make --no-print-directory -C $C/make FIXLIGHT_DIR="$ROOT" OUT="$O/mk" &&
step makefile "$l" "$O/mk/consumer" && ok "fixlight.mk in a firmware Makefile (FXL_MAX_LIGHTS=2): $(tail -n 1 "$l")"

# 6. cross builds with the toolchain file
for cpu in cortex-m0plus cortex-m4; do
    l=$O/cross-$cpu.log
    step "cross $cpu" "$l" cmake -S $C/cmake_subdir -B "$O/cross-$cpu" -DFIXLIGHT_SOURCE="$ROOT" \
        -DCMAKE_TOOLCHAIN_FILE="$ROOT/cmake/arm-none-eabi.cmake" -DFXL_CPU=$cpu \
        -DCMAKE_EXE_LINKER_FLAGS=--specs=nosys.specs &&
    step "cross $cpu" "$l" cmake --build "$O/cross-$cpu" -j2 &&
    case $cpu in cortex-m0plus) arch=v6S-M ;; *) arch=v7E-M ;; esac &&
    arm-none-eabi-readelf -A "$O/cross-$cpu/consumer" | grep -q "Tag_CPU_arch: $arch\$" &&
    ok "CMake cross build for $cpu (cmake/arm-none-eabi.cmake): consumer linked, $(arm-none-eabi-size "$O/cross-$cpu/consumer" | awk 'NR == 2 {print $1}') B text" ||
    { [ -f "$O/cross-$cpu/consumer" ] && bad "cross $cpu: not built for $cpu" "$l"; }
done

echo "consumers: $pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -eq 7 ]
