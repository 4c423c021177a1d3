# Fuzzing (libFuzzer, clang) and the replay of its findings in `make test`.
#   make fuzz [FUZZ_SECONDS=60]   build build/fuzz/fuzz_TARGET with
#                                 -fsanitize=fuzzer,address,undefined and run
#                                 each for FUZZ_SECONDS (fails on any finding)
#   build/test_fuzz_TARGET        (in TESTS) replay
#                                 tests/fuzz/regressions/TARGET and
#                                 tests/fuzz/corpus/TARGET without libFuzzer
# Targets: tests/fuzz/fuzz_parse.c (scene + samples parser) and
# tests/fuzz/fuzz_light.c (states through the public API, shading, the
# accuracy budget), tests/fuzz/fuzz_obj.c (the OBJ loader),
# tests/fuzz/fuzz_raster.c (the renderer through its public API).
# docs/fuzzing.md explains the checks and how a finding
# becomes a regression input.
# Needs clang's runtime (Debian: libclang-rt-14-dev, in tools/install-deps.sh).

FUZZ_TARGETS := parse light obj raster
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
# FUZZ_RUNS=N: a fixed number of inputs per target from a fixed seed
# (FUZZ_SEED, default 1) instead of FUZZ_SECONDS from a random one: the same
# commit gets the same verdict every time (what .ci/run does). Long
# campaigns use FUZZ_SECONDS (a new seed each run).
FUZZ_RUNS    ?=
FUZZ_SEED    ?= 1
# Same verdict needs the same inputs: no corpus reloads during the run, and
# address-space randomisation off (setarch -R), since the sanitizers'
# addresses otherwise reach the coverage and the mutations differ.
FUZZ_LIMIT    = $(if $(FUZZ_RUNS),-runs=$(FUZZ_RUNS) -seed=$(FUZZ_SEED) -reload=0,-max_total_time=$(FUZZ_SECONDS))
FUZZ_RUNNER   = $(if $(FUZZ_RUNS),setarch $(shell uname -m) -R)
FUZZ_BUILD   ?= build/fuzz
FUZZ_SAN_ONLY := -fsanitize=address,undefined -fsanitize=shift,signed-integer-overflow,bounds,float-cast-overflow -fno-sanitize-recover=all
FUZZ_SAN     := -fsanitize=fuzzer $(FUZZ_SAN_ONLY)
FUZZ_CFLAGS_BASE := -std=c11 -g -O1 -Wall -Wextra -Werror -Iinclude -Ihost_sim -Idrivers -Itests -D_POSIX_C_SOURCE=200809L
FUZZ_CFLAGS  := $(FUZZ_CFLAGS_BASE) $(FUZZ_SAN)
# The oracle's own code (the double reference, the budget domain, the
# state-to-scene conversion, host_sim's scene helpers: FUZZ_NOCOV_TARGET)
# is built with the sanitizers but without libFuzzer's coverage
# instrumentation: its compares are not the library's, and tracing them
# (with the features they add to every run) was a third of fuzz_light's
# time. Coverage ("cov:") is then the library's and the harness's own.
FUZZ_CFLAGS_NOCOV := $(FUZZ_CFLAGS_BASE) $(FUZZ_SAN_ONLY)
# fuzz_raster without libFuzzer's comparison tracing (-fsanitize=fuzzer's
# trace-cmp): the renderer's per-pixel depth tests and span bounds are
# compares of geometry, not magic values to solve, and tracing them was over
# half of the target's time (perf: __sanitizer_cov_trace_*cmp*). Edge
# coverage stays; 20,000 runs from seed 1 took 9 s instead of 22 s.
FUZZ_COV_raster := -fno-sanitize-coverage=trace-cmp
FUZZ_OPTS    ?= -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1

FUZZ_COMMON := $(LIB_SRC) host_sim/scene/scene.c host_sim/scene/scene_fxl.c host_sim/scene/scene_params.c \
               $(wildcard host_sim/util/*.c)
FUZZ_SRC_parse := tests/fuzz/fuzz_parse.c host_sim/scene/scene_parse.c
FUZZ_SRC_light := tests/fuzz/fuzz_light.c
FUZZ_NOCOV_light := tests/oracle/fxl_scene.c tests/oracle/ref_lighting.c tests/oracle/budget_domain.c \
                    host_sim/scene/scene.c host_sim/scene/scene_fxl.c host_sim/scene/scene_params.c \
                    $(wildcard host_sim/util/*.c)
FUZZ_SRC_obj := tests/fuzz/fuzz_obj.c host_sim/mesh/obj_load.c host_sim/mesh/mesh.c host_sim/scene/scene_parse.c
FUZZ_SRC_raster := tests/fuzz/fuzz_raster.c
FUZZ_HDR := $(LIB_HDR) $(HOST_HDR) tests/oracle/fxl_scene.h tests/oracle/ref_lighting.h \
            tests/oracle/budget_domain.h

# Each target is built from its own FUZZ_SRC_TARGET (its harness first),
# FUZZ_COMMON, and FUZZ_NOCOV_TARGET without coverage (objects in
# $(FUZZ_BUILD)/nocov-TARGET/); $$(FUZZ_SRC_$$*) is expanded a second time,
# once the stem is known, so a target depends on its own sources only.
.SECONDEXPANSION:
$(FUZZ_BUILD)/fuzz_%: $$(FUZZ_SRC_$$*) $$(FUZZ_NOCOV_$$*) $(FUZZ_COMMON) $(FUZZ_HDR)
	@mkdir -p $(FUZZ_BUILD)/nocov-$*
	@rm -f $(FUZZ_BUILD)/nocov-$*/*.o
	@set -e; for f in $(FUZZ_NOCOV_$*); do \
	    echo "$(FUZZ_CC) (no coverage) -c $$f"; \
	    $(FUZZ_CC) $(FUZZ_CFLAGS_NOCOV) -c $$f -o $(FUZZ_BUILD)/nocov-$*/$$(basename $$f .c).o; \
	done
	$(FUZZ_CC) $(FUZZ_CFLAGS) $(FUZZ_COV_$*) $(FUZZ_SRC_$*) $(filter-out $(FUZZ_NOCOV_$*),$(FUZZ_COMMON)) \
	    $(patsubst %.c,$(FUZZ_BUILD)/nocov-$*/%.o,$(notdir $(FUZZ_NOCOV_$*))) -lm -o $@

# The replay programs: the harness + tests/fuzz/replay.c, built like every
# other test (so `make sanitize` replays the corpus under ASan/UBSan).
# They link the host library (build/libhostsim.a) for host_sim's parts; the
# libFuzzer builds above compile them, instrumented, from source.
$(BUILD)/test_fuzz_%: tests/fuzz/replay.c $$(FUZZ_SRC_$$*) $$(FUZZ_NOCOV_$$*) $(FUZZ_HDR) $(HOST_LIB) $(LIB) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) -DREPLAY_DIRS='"tests/fuzz/regressions/$*:tests/fuzz/corpus/$*"' \
	    tests/fuzz/replay.c $(filter-out host_sim/%,$(FUZZ_SRC_$*) $(FUZZ_NOCOV_$*)) $(HOST_LIB) $(LIB) $(HOST_LIBS) -o $@

TESTS += $(BUILD)/test_fuzz_parse $(BUILD)/test_fuzz_light $(BUILD)/test_fuzz_obj $(BUILD)/test_fuzz_raster

.PHONY: fuzz fuzz-build fuzz-long
fuzz-build: $(addprefix $(FUZZ_BUILD)/fuzz_,$(FUZZ_TARGETS))

# Each target runs on a working copy of its seed corpus and regressions
# (build/fuzz/corpus-TARGET; tests/ is never written); crashes land in
# build/fuzz/findings-TARGET/. The executions of each run are printed.
fuzz: fuzz-build
	@set -e; for t in $(FUZZ_TARGETS); do \
	    mkdir -p $(FUZZ_BUILD)/corpus-$$t $(FUZZ_BUILD)/findings-$$t; \
	    cp tests/fuzz/corpus/$$t/* $(FUZZ_BUILD)/corpus-$$t/; \
	    for f in tests/fuzz/regressions/$$t/*; do \
	        case $$f in */README*|*'*') ;; *) cp "$$f" $(FUZZ_BUILD)/corpus-$$t/ ;; esac; \
	    done; \
	    echo "=== fuzz_$$t: $(FUZZ_LIMIT)"; \
	    if ! $(FUZZ_RUNNER) $(FUZZ_BUILD)/fuzz_$$t $(FUZZ_OPTS) $(FUZZ_LIMIT) \
	        -artifact_prefix=$(FUZZ_BUILD)/findings-$$t/ \
	        $(FUZZ_BUILD)/corpus-$$t >$(FUZZ_BUILD)/fuzz_$$t.log 2>&1; then \
	        tail -n 60 $(FUZZ_BUILD)/fuzz_$$t.log; \
	        echo "fuzz_$$t: FINDING (input in $(FUZZ_BUILD)/findings-$$t/; copy it to tests/fuzz/regressions/$$t/ once fixed)"; \
	        exit 1; \
	    fi; \
	    grep -E '^stat::number_of_executed_units|^Done ' $(FUZZ_BUILD)/fuzz_$$t.log || true; \
	done

# make fuzz-long [FUZZ_SECONDS=N] [FUZZ_TARGETS="light parse"]: a campaign
# outside CI (hours: FUZZ_SECONDS per target). Each target runs in fork mode
# (-fork=1 -ignore_crashes=1 ...) so a finding does not end it, on a corpus
# kept between campaigns ($(FUZZ_BUILD)/long-corpus-TARGET, seeded from the
# seed corpus and the regressions), from a new seed each time. Reported per
# target in $(FUZZ_BUILD)/fuzz-long.log (appended: date, the commit the
# campaign started from (+changes: with uncommitted ones), seconds,
# executions, libFuzzer's cov: and ft:, findings, the command) with the
# full output in $(FUZZ_BUILD)/fuzz-long-TARGET.log. Each finding is copied
# to tests/fuzz/regressions/TARGET/long-NAME: build/test_fuzz_TARGET (make
# test) replays it, and fails until the library or the harness is fixed;
# commit it then (docs/fuzzing.md).
# FUZZ_FORK=N: N fuzzing processes at once (libFuzzer's -fork=N; one a
# core). The log's seconds= is the time the run really took (a campaign
# stopped early, with kill, records what it did), and planned= the limit.
FUZZ_FORK     ?= 1
FUZZ_LONG_LOG := $(FUZZ_BUILD)/fuzz-long.log
.PHONY: fuzz-long
fuzz-long: fuzz-build
	@set -e; rev=$$(git rev-parse --short HEAD 2>/dev/null || echo ?); \
	git diff --quiet HEAD -- src include host_sim tests 2>/dev/null || rev="$$rev+changes"; \
	for t in $(FUZZ_TARGETS); do \
	    c=$(FUZZ_BUILD)/long-corpus-$$t; a=$(FUZZ_BUILD)/long-findings-$$t; \
	    mkdir -p $$c $$a; \
	    cp tests/fuzz/corpus/$$t/* $$c/; \
	    for f in tests/fuzz/regressions/$$t/*; do \
	        case $$f in */README*|*'*') ;; *) cp "$$f" $$c/ ;; esac; \
	    done; \
	    ls $$a > $(FUZZ_BUILD)/long-before-$$t; \
	    cmd="$(FUZZ_BUILD)/fuzz_$$t $(FUZZ_OPTS) -max_total_time=$(FUZZ_SECONDS) -fork=$(FUZZ_FORK) -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -artifact_prefix=$$a/ $$c"; \
	    echo "=== fuzz_$$t: $$cmd"; \
	    t0=$$(date +%s); \
	    $$cmd > $(FUZZ_BUILD)/fuzz-long-$$t.log 2>&1 || true; \
	    secs=$$(( $$(date +%s) - t0 )); \
	    last=$$(grep -E '^#[0-9]+: cov: ' $(FUZZ_BUILD)/fuzz-long-$$t.log | tail -n 1); \
	    execs=$$(echo "$$last" | sed -n 's/^#\([0-9]*\):.*/\1/p'); \
	    cov=$$(echo "$$last" | sed -n 's/.* cov: \([0-9]*\).*/\1/p'); \
	    ft=$$(echo "$$last" | sed -n 's/.* ft: \([0-9]*\).*/\1/p'); \
	    new=$$(ls $$a | grep -v -x -F -f $(FUZZ_BUILD)/long-before-$$t || true); \
	    n=0; for f in $$new; do \
	        n=$$((n + 1)); cp "$$a/$$f" tests/fuzz/regressions/$$t/long-$$f; \
	        echo "fuzz_$$t: FINDING $$a/$$f -> tests/fuzz/regressions/$$t/long-$$f"; \
	    done; \
	    line="$$(date -u +%Y-%m-%dT%H:%MZ) $$rev fuzz_$$t seconds=$$secs planned=$(FUZZ_SECONDS) executions=$${execs:-?} cov=$${cov:-?} ft=$${ft:-?} findings=$$n command: $$cmd"; \
	    echo "$$line" | tee -a $(FUZZ_LONG_LOG); \
	done
