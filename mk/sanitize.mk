# Sanitized runs: the library, host_sim and every test built with
# AddressSanitizer + UndefinedBehaviorSanitizer, with gcc and with clang
# (build/asan-gcc, build/asan-clang), then the whole `make test` suite.
#   make sanitize            both compilers
#   make sanitize-gcc / sanitize-clang
# Any report is fatal (-fno-sanitize-recover=all). Checks named explicitly
# on top of `undefined`: shift (left shift of a negative value, shift by >=
# width; right shifts of negative values are implementation-defined, not
# UB, and not reported), signed-integer-overflow, bounds (array index out
# of bounds where the size is known; ASan covers the rest, including the
# constant tables), float-cast-overflow (not in gcc's `undefined`).
# tests/unit/sanitize_canary.c proves each of these traps in each build.
#
# The runners of cross-built code (QEMU images, the example firmware, the
# exported frame, the no-float check) are left to the plain `make test`
# (Makefile: a sanitizer instruments host code only); the OSMesa tests run sanitized too (Mesa's own
# libraries are not instrumented; tests/lsan.supp suppresses the leak
# reports of allocations Mesa itself keeps until exit, nothing else).

SAN_FLAGS := -g -fno-omit-frame-pointer -fsanitize=address,undefined \
             -fsanitize=shift,signed-integer-overflow,bounds,float-cast-overflow \
             -fno-sanitize-recover=all
SAN_ENV   := ASAN_OPTIONS=abort_on_error=0:detect_leaks=1:strict_string_checks=1:check_initialization_order=1 \
             LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
             UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

# test_eval.sh (and other scripts) find the program under test here, so a
# run with BUILD=... tests that build's host_sim.
export HOST_SIM := $(BUILD)/host_sim
export FXL_BUILD := $(BUILD)

$(BUILD)/sanitize_canary: tests/unit/sanitize_canary.c $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) -Isrc tests/unit/sanitize_canary.c $(LIB) -o $@

$(BUILD)/sanitize_canary: $(LIB)

.PHONY: sanitize sanitize-gcc sanitize-clang sanitize-canary
sanitize: sanitize-gcc sanitize-clang

sanitize-gcc sanitize-clang: sanitize-%:
	$(MAKE) CC=$* BUILD=build/asan-$* OPT=-O1 CFLAGS='$(SAN_FLAGS)' sanitize-canary
	$(SAN_ENV) $(MAKE) CC=$* BUILD=build/asan-$* OPT=-O1 CFLAGS='$(SAN_FLAGS)' test

sanitize-canary: $(BUILD)/sanitize_canary
	sh tests/check_sanitizers.sh $(BUILD)/sanitize_canary
