# fixlight as a CMake project: the library target `fixlight` (alias
# fixlight::fixlight), usable through add_subdirectory(), FetchContent, or
# find_package(fixlight) after `cmake --install`. The build-time options of
# include/fixlight/fxl_config.h are cache variables; a value other than
# "default" becomes a PUBLIC -D, so every target linking fixlight sees the
# same program layout as the library (a mismatch would change
# sizeof(fxl_program)). Cross builds: -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake.
#
# ESP-IDF builds components with CMake too: inside an ESP-IDF project this
# file registers the component and stops (the dual-use pattern); pico-sdk
# projects use add_subdirectory() and link `fixlight`. Of these, the host
# build, a Cortex-M cross build, add_subdirectory, FetchContent and
# find_package are tested (tests/system/test_consumers.sh); ESP-IDF and pico-sdk
# are not (neither SDK is packaged for Debian).
cmake_minimum_required(VERSION 3.13)

file(GLOB_RECURSE FIXLIGHT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/src/*.c")
set(FIXLIGHT_OPTIONS FXL_MAX_LIGHTS FXL_POW_LOG_BITS FXL_POW_EXP_BITS
    FXL_RSQRT_STEPS FXL_ROUND FXL_RASTER_SEG FXL_MUL64 FXL_ASM)

if(ESP_PLATFORM)
    idf_component_register(SRCS ${FIXLIGHT_SOURCES} INCLUDE_DIRS include)
    return()
endif()

project(fixlight VERSION 0.2.0 LANGUAGES C)

# "default" leaves the option to fxl_config.h (FXL_MUL64 then follows the
# core: 0 on armv6-m, 1 elsewhere); fxl_config.h range-checks every value.
set(FXL_MAX_LIGHTS   default CACHE STRING "light slots per state and program, 1..8 (fxl_config.h default 8)")
set(FXL_POW_LOG_BITS default CACHE STRING "log2 table intervals of x^s, 3..10 (default 5)")
set(FXL_POW_EXP_BITS default CACHE STRING "exp2 table intervals of x^s, 3..10 (default 6)")
set(FXL_RSQRT_STEPS  default CACHE STRING "Newton steps of the reciprocal square root, 1..2 (default 1)")
set(FXL_ROUND        default CACHE STRING "round (1) or truncate (0) fixed-point products (default 1)")
set(FXL_RASTER_SEG   default CACHE STRING "pixels between perspective-correct points (default 8)")
set(FXL_MUL64        default CACHE STRING "64-bit products (1) or 16-bit partial products (0); default by core")
set(FXL_ASM          default CACHE STRING "inline assembly of the RGB565 pixel loop on GCC -O2 armv6-m/armv7e-m (1, default) or none (0)")

add_library(fixlight STATIC ${FIXLIGHT_SOURCES})
add_library(fixlight::fixlight ALIAS fixlight)
target_include_directories(fixlight PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_compile_features(fixlight PUBLIC c_std_99)
set_target_properties(fixlight PROPERTIES C_EXTENSIONS OFF)
foreach(opt ${FIXLIGHT_OPTIONS})
    if(NOT "${${opt}}" STREQUAL "default")
        target_compile_definitions(fixlight PUBLIC ${opt}=${${opt}})
    endif()
endforeach()
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(fixlight PRIVATE -pedantic -Wall -Wextra)
endif()

# install: the library, the public headers, fixlightConfig.cmake for
# find_package(fixlight) and fixlight.pc for pkg-config
include(CMakePackageConfigHelpers)
# (lib, not CMAKE_INSTALL_LIBDIR: fixlight.pc finds the prefix as ../..)
install(TARGETS fixlight EXPORT fixlightTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/fixlight DESTINATION include
    FILES_MATCHING PATTERN "*.h")
install(EXPORT fixlightTargets NAMESPACE fixlight::
    DESTINATION lib/cmake/fixlight)
configure_package_config_file(cmake/fixlightConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/fixlightConfig.cmake
    INSTALL_DESTINATION lib/cmake/fixlight)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fixlightConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fixlightConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/fixlightConfigVersion.cmake
    DESTINATION lib/cmake/fixlight)
set(FIXLIGHT_PC_CFLAGS "")
foreach(opt ${FIXLIGHT_OPTIONS})
    if(NOT "${${opt}}" STREQUAL "default")
        string(APPEND FIXLIGHT_PC_CFLAGS " -D${opt}=${${opt}}")
    endif()
endforeach()
configure_file(cmake/fixlight.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fixlight.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fixlight.pc
    DESTINATION lib/pkgconfig)
