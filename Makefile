# fixlight - top-level build.
#   make            build/libfixlight.a and build/host_sim
#   make check      the inner loop: unit tests, eval contract, accuracy budget (< 30 s)
#   make test       every test (unit, eval contract, accuracy budget, OSMesa,
#                   cores under QEMU, the panel VM, consumers, figures)
#   make check-nofloat   prove the library has no floating point (every core)
#   make firmware   example firmware for emulated boards; make oled-demo: their
#                   frames as PNG (mk/firmware.mk, docs/firmware.md)
# Per-area rules live in mk/*.mk; each adds its test runners to TESTS.

# Cross builds (make CROSS_COMPILE=arm-none-eabi- MCU=cortex-m4): mk/cross.mk
# sets BUILD, CC, AR and MCU_CFLAGS first; without MCU it changes nothing.
include mk/cross.mk

CC      ?= cc
BUILD   ?= build
OPT     ?= -O2
WARN    := -std=c99 -pedantic -Wall -Wextra -Werror -Wundef -Wshadow
CFLAGS  ?=
LIB_CFLAGS  = $(WARN) $(OPT) -Iinclude $(MCU_CFLAGS) $(CFLAGS)
HOST_CFLAGS = -std=c11 -Wall -Wextra -Werror $(OPT) -g -Iinclude -Ihost_sim -Idrivers -Itests -D_POSIX_C_SOURCE=200809L $(CFLAGS)
HOST_LIBS   = -lm

# The library: src/common (fixed-point arithmetic, tables, trig), src/light
# (state, compile, shade), src/raster (the band renderer).
LIB_SRC := $(wildcard src/*/*.c)
LIB_OBJ := $(patsubst src/%.c,$(BUILD)/lib/%.o,$(LIB_SRC))
LIB     := $(BUILD)/libfixlight.a
LIB_HDR := $(wildcard include/fixlight/*.h) $(wildcard src/*/*.h)

# host_sim: every source but the command-line entry point goes into one host
# library (build/libhostsim.a) that host_sim, the tests and the tools link;
# drivers/ (display drivers firmware can use) are in it too.
HOST_SRC := $(wildcard host_sim/*/*.c) $(wildcard drivers/*/*.c)
HOST_HDR := $(wildcard host_sim/*/*.h) $(wildcard drivers/*/*.h)
HOST_MAIN := host_sim/cmd/main.c
HOST_LIB_OBJ := $(patsubst %.c,$(BUILD)/host/%.o,$(filter-out $(HOST_MAIN),$(HOST_SRC)))
HOST_LIB := $(BUILD)/libhostsim.a

TESTS :=

.PHONY: all lib test clean check-nofloat
all: $(LIB) $(BUILD)/host_sim

lib: $(LIB)

$(BUILD)/lib/%.o: src/%.c $(LIB_HDR) | $(BUILD)/lib
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -c $< -o $@

$(LIB): $(LIB_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

$(BUILD)/lib:
	mkdir -p $@

$(BUILD)/host/%.o: %.c $(HOST_HDR) $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) -c $< -o $@

$(HOST_LIB): $(HOST_LIB_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

$(BUILD)/host_sim: $(HOST_MAIN) $(HOST_LIB) $(LIB)
	$(CC) $(HOST_CFLAGS) $(HOST_MAIN) $(HOST_LIB) $(LIB) $(HOST_LIBS) -o $@

include $(wildcard mk/*.mk)

# Sanitized runs (make sanitize: CFLAGS has -fsanitize) instrument host code
# only; these runners test cross-built firmware and images on QEMU (the
# library for each core, the example firmware, the exported frame, the
# no-float check of the core objects), which a sanitized host build
# cannot instrument, so the plain `make test` alone runs them (rebuilding
# every core's images once per sanitizer took most of `.ci/run`'s time).
ifneq ($(findstring -fsanitize,$(CFLAGS)),)
TESTS := $(filter-out tests/system/test_mcu.sh tests/system/test_nofloat.sh \
                      tests/system/test_export.sh tests/system/test_oled_fw.sh,$(TESTS))
endif

test: all $(TESTS)
	@sh tests/run_all.sh $(TESTS)

# The inner loop (under 30 s on 2 cores): the library's unit tests, the eval
# contract, the accuracy budget, the bad-input table and the fuzz replays;
# no cross builds, QEMU, OSMesa or VM.
CHECK_TESTS = $(filter $(BUILD)/test_fixed $(BUILD)/test_state $(BUILD)/test_mat $(BUILD)/test_raster $(BUILD)/test_plane $(BUILD)/test_setup $(BUILD)/test_flush2 \
                $(BUILD)/test_ref $(BUILD)/test_accuracy $(BUILD)/test_bad_input \
                tests/cli/test_bad_input.sh tests/cli/test_eval.sh tests/system/test_symbols.sh $(BUILD)/test_worst \
                $(BUILD)/test_fuzz_%,$(TESTS))
.PHONY: check
check: all $(CHECK_TESTS)
	@sh tests/run_all.sh $(CHECK_TESTS)

# No float/double helper, libm symbol or FPU instruction in the library
# built for Cortex-M0+ at -Os.
check-nofloat:
	sh tools/check_nofloat.sh

clean:
	rm -rf $(BUILD)
