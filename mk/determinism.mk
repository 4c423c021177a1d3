# Determinism: the same inputs give the same bits with gcc and clang at -O0,
# -O2 and -Os. build/corpus_hash (tests/oracle/corpus_hash.c) hashes the Q16.16
# bits of every output channel over the accuracy corpus, per category; it is
# built and run in each configuration (build/det-CC-OPT[-mul32]/) and every
# hash file must be identical, for the default build and for FXL_MUL64=0
# (the Cortex-M0+ arithmetic; its hashes differ from the 64-bit ones by
# design). The firmware harness can compare build/corpus_hash's output
# with the same program on emulated cores.
#   make determinism

CORPUS_HASH_SRC := tests/oracle/corpus_hash.c tests/oracle/scene_gen.c
$(BUILD)/corpus_hash: $(CORPUS_HASH_SRC) tests/oracle/scene_gen.h $(LIB_HDR) $(HOST_LIB) $(LIB) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) $(CORPUS_HASH_SRC) $(HOST_LIB) $(LIB) $(HOST_LIBS) -o $@

DET_CONFIGS := gcc:-O0 gcc:-O2 gcc:-Os clang:-O0 clang:-O2 clang:-Os
DET_MUL32   := 0

.PHONY: determinism
determinism:
	@set -e; for m in 1 0; do \
	    ref=""; \
	    for cfg in $(DET_CONFIGS); do \
	        cc=$${cfg%%:*}; opt=$${cfg#*:}; \
	        d=build/det-$$cc$$opt; [ $$m = 1 ] || d=$$d-mul32; \
	        $(MAKE) -s CC=$$cc OPT=$$opt BUILD=$$d CFLAGS="-DFXL_MUL64=$$m" $$d/corpus_hash; \
	        $$d/corpus_hash > $$d/corpus_hash.txt; \
	        if [ -z "$$ref" ]; then ref=$$d; echo "== FXL_MUL64=$$m: $$d"; cat $$d/corpus_hash.txt; \
	        elif cmp -s $$ref/corpus_hash.txt $$d/corpus_hash.txt; then echo "same bits: $$d"; \
	        else echo "DIFFERENT: $$d vs $$ref"; diff $$ref/corpus_hash.txt $$d/corpus_hash.txt; exit 1; fi; \
	    done; \
	done; echo "determinism: identical output bits for every compiler and -O level"
