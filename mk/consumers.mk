# The ways a firmware project takes fixlight in, each built out of tree and
# run: CMake (add_subdirectory, FetchContent, find_package, a Cortex-M cross
# build), make install + pkg-config, fixlight.mk, a C++ translation unit
# (tests/system/test_consumers.sh, about 30 s).
# (not in make sanitize's runs: the consumers build with their own flags)
ifeq ($(MCU),)
ifeq ($(findstring -fsanitize,$(CFLAGS)),)
TESTS += tests/system/test_consumers.sh
endif
endif

# The library's symbols: public fxl_ API or internal fxli_, nothing else.
ifeq ($(MCU),)
tests/system/test_symbols.sh: $(LIB)
TESTS += tests/system/test_symbols.sh
endif
