# Toolchain file for a Cortex-M build of fixlight (the library alone; no
# host tools): cmake -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake
#   -DFXL_CPU=cortex-m0plus   (default cortex-m4; any -mcpu GCC knows)
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
if(NOT FXL_CPU)
    set(FXL_CPU cortex-m4)
endif()
set(CMAKE_C_FLAGS_INIT "-mcpu=${FXL_CPU} -mthumb -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "-mcpu=${FXL_CPU} -mthumb -ffunction-sections -fdata-sections")
