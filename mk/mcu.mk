# Microcontroller harness: the library on Cortex-M0+/M4/M4F/M7 and
# RV32IMAC, run under QEMU. Everything it needs is in tools/mcu/ (startup
# code, linker scripts, semihosting, the instruction-count plugin) and
# tools/bench/; the cores and their flags are in mk/cross.mk.
#   make test-mcu      self-test image per core: results bit-identical to the
#                      host's, const programs (host_sim compile) = fxl_compile
#                      (also run by `make test`: tests/system/test_mcu.sh)
#   make size          flash / RAM of the library per core, -Os and -O2, and
#                      sizeof(fxl_program)
#   make bench         instructions per lit vertex, fixlight vs float, every
#                      core + host callgrind; writes docs/bench.md
#   make check-nofloat no float anywhere in the library, every core (+ a
#                      self-test that the check catches float code)
# Each core's library is build/<core>/libfixlight.a (-O2) and
# build/<core>-Os/libfixlight.a, made by a sub-make of the cross build: the
# harness always rebuilds and measures whatever src/ is.
ifeq ($(MCU),)

MCU_OUT := $(BUILD)/mcu
MCU_GEN := $(MCU_OUT)/gen
MCU_DIR := tools/mcu
PLUGIN  := $(MCU_OUT)/insncount.so

.PHONY: FORCE test-mcu mcu-images size bench bench-measure
FORCE:

# ---- the library per core (sub-make; a no-op when up to date) -------------
MCU_LIBS    := $(foreach c,$(MCU_LIST),$(BUILD)/$(c)/libfixlight.a)
MCU_LIBS_OS := $(foreach c,$(MCU_LIST),$(BUILD)/$(c)-Os/libfixlight.a)
# MCU_OPTS: build options (-DFXL_...=N) for the cores' library and images
# (make chart builds each method this way); the host's CFLAGS never reach them.
MCU_OPTS ?=
$(MCU_LIBS): $(BUILD)/%/libfixlight.a: FORCE
	@$(MAKE) --no-print-directory MCU=$* BUILD=$(BUILD)/$* OPT=-O2 CFLAGS="$(MCU_OPTS)" lib
$(MCU_LIBS_OS): $(BUILD)/%-Os/libfixlight.a: FORCE
	@$(MAKE) --no-print-directory MCU=$* BUILD=$(BUILD)/$*-Os OPT=-Os CFLAGS="$(MCU_OPTS)" lib

# ---- images: flags, startup, link ----------------------------------------
IMG_OPT    := -O2
IMG_CFLAGS  = $(MCU_ARCH_$(1)) $(IMG_OPT) $(MCU_OPTS) -std=c99 -Wall -Werror -ffunction-sections -fdata-sections \
              -Iinclude -I$(MCU_DIR) -I$(MCU_DIR)/common -Itools/bench -I$(MCU_GEN)
ARM_LD     := -nostartfiles -T $(MCU_DIR)/arm/m.ld -Wl,--gc-sections
IMG_LDFLAGS_cortex-m0plus := $(ARM_LD) -Wl,--defsym=__ram_len=16K
IMG_LDFLAGS_cortex-m4     := $(ARM_LD) -Wl,--defsym=__ram_len=64K
IMG_LDFLAGS_cortex-m4f    := $(ARM_LD) -Wl,--defsym=__ram_len=64K
IMG_LDFLAGS_cortex-m7     := $(ARM_LD) -Wl,--defsym=__ram_len=64K
IMG_LDFLAGS_rv32imac      := -nostartfiles -T $(MCU_DIR)/riscv/rv.ld -Wl,--gc-sections
IMG_START_ARM := $(MCU_DIR)/arm/startup.c
IMG_START_RV  := $(MCU_DIR)/riscv/start.S $(MCU_DIR)/riscv/exit.c
IMG_START  = $(if $(filter rv32imac,$(1)),$(IMG_START_RV),$(IMG_START_ARM))
IMG_CC     = $(or $(MCU_PREFIX_$(1)),$(MCU_PREFIX_DEFAULT))gcc
IMG_DEPS   := $(wildcard $(MCU_DIR)/*.h $(MCU_DIR)/common/*.[ch] $(MCU_DIR)/arm/* $(MCU_DIR)/riscv/* tools/bench/*.[ch]) $(LIB_HDR)

# ---- host references ------------------------------------------------------
# Results depend on the build option FXL_MUL64 (fxl_config.h: 0 by default on
# armv6-m, 1 elsewhere), so each core is compared with a host build of its
# setting: variant mul64 = the normal host build, mul32 = build/host-mul32
# (also the host_sim that makes const programs for a Cortex-M0+ firmware).
# The self-test prints its options first, so a wrong pairing fails loudly.
MCU_VARIANT_cortex-m0plus := mul32
MCU_VARIANTS := mul64 mul32
HOSTREF_LIB_mul64 := $(LIB)
HOSTREF_SIM_mul64 := $(BUILD)/host_sim
HOSTREF_LIB_mul32 := $(BUILD)/host-mul32/libfixlight.a
HOSTREF_SIM_mul32 := $(BUILD)/host-mul32/host_sim
# One recipe makes both files; host_sim waits for it (two targets of one
# rule would each run the recipe, and under -j two sub-makes would build
# in the same directory at once).
$(BUILD)/host-mul32/host_sim: $(BUILD)/host-mul32/libfixlight.a
$(BUILD)/host-mul32/libfixlight.a: FORCE
	@$(MAKE) --no-print-directory BUILD=$(BUILD)/host-mul32 CFLAGS="$(CFLAGS) -DFXL_MUL64=0" \
	    $(BUILD)/host-mul32/libfixlight.a $(BUILD)/host-mul32/host_sim
variant = $(or $(MCU_VARIANT_$(1)),mul64)

# ---- generated C: scenes as const data (host_sim compile) ----------------
MCU_SCENES   := $(wildcard tests/data/eval/*.scene scenes/*.scene)
MCU_SC_NAMES := $(foreach s,$(MCU_SCENES),sc_$(basename $(notdir $(s))))
MCU_SC_SRC    = $(patsubst %,$(MCU_GEN)/$(1)/%.c,$(MCU_SC_NAMES))
BENCH_SCENES := $(wildcard tools/bench/scenes/*.scene)
BENCH_SRC    := $(patsubst tools/bench/scenes/%.scene,$(MCU_GEN)/b_%.c,$(BENCH_SCENES))

# one host_sim makes both settings' programs (compile --mul64 N), so the
# cores of either FXL_MUL64 setting need no second host build
SC_MUL64_mul64 := 1
SC_MUL64_mul32 := 0
define sc_rule
$(MCU_GEN)/$(2)/sc_$(basename $(notdir $(1))).c: $(1) $(BUILD)/host_sim
	@mkdir -p $$(@D)
	$(BUILD)/host_sim compile $(1) --state --mul64 $(SC_MUL64_$(2)) --name sc_$(basename $(notdir $(1))) -o $$@
endef
$(foreach v,$(MCU_VARIANTS),$(foreach s,$(MCU_SCENES),$(eval $(call sc_rule,$(s),$(v)))))
$(MCU_GEN)/b_%.c: tools/bench/scenes/%.scene $(BUILD)/host_sim
	@mkdir -p $(MCU_GEN)
	$(BUILD)/host_sim compile $< --state-only --name b_$* -o $@

GEN_CASES_SRC := $(MCU_DIR)/gen_cases.c tests/oracle/scene_gen.c
$(MCU_OUT)/gen_cases: $(GEN_CASES_SRC) $(HOST_HDR) tests/oracle/scene_gen.h $(HOST_LIB) $(LIB)
	@mkdir -p $(MCU_OUT)
	$(CC) $(HOST_CFLAGS) $(GEN_CASES_SRC) $(HOST_LIB) $(LIB) $(HOST_LIBS) -o $@
$(MCU_GEN)/cases.c: $(MCU_OUT)/gen_cases $(MCU_SCENES)
	@mkdir -p $(MCU_GEN)
	$(MCU_OUT)/gen_cases $@ $(MCU_SC_NAMES)

SELFTEST_SRC    = $(MCU_DIR)/selftest.c $(MCU_GEN)/cases.c $(call MCU_SC_SRC,$(1))
BENCH_PROG_SRC := tools/bench/bench.c $(BENCH_SRC)

# ---- host builds of the same programs -------------------------------------
define host_rules
$(MCU_OUT)/host-$(1)/selftest: $(call SELFTEST_SRC,$(1)) $(MCU_DIR)/common/io_host.c $(IMG_DEPS) $(HOSTREF_LIB_$(1))
	@mkdir -p $$(@D)
	$(CC) $(HOST_CFLAGS) $(if $(filter mul32,$(1)),-DFXL_MUL64=0) -I$(MCU_DIR) -I$(MCU_DIR)/common \
	    $(call SELFTEST_SRC,$(1)) $(MCU_DIR)/common/io_host.c $(HOSTREF_LIB_$(1)) $(HOST_LIBS) -o $$@
endef
$(foreach v,$(MCU_VARIANTS),$(eval $(call host_rules,$(v))))
# float baseline on the host: -ffreestanding as on the cores (calls glibc's sqrtf/powf);
# the tuned float (float_tuned.c): -fno-math-errno (sqrt = one instruction) and
# no fused multiply-add, on the host and on every core, so all give the same bits
TUNED_CFLAGS := -fno-math-errno -ffp-contract=off
$(MCU_OUT)/host/bench: $(BENCH_PROG_SRC) tools/bench/float_light.c tools/bench/float_tuned.c $(MCU_DIR)/common/io_host.c $(IMG_DEPS) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(OPT) -std=c99 -ffreestanding -Iinclude -c tools/bench/float_light.c -o $(@D)/float_light.o
	$(CC) $(OPT) -std=c99 $(TUNED_CFLAGS) -Iinclude -c tools/bench/float_tuned.c -o $(@D)/float_tuned.o
	$(CC) $(HOST_CFLAGS) -I$(MCU_DIR) -I$(MCU_DIR)/common -Itools/bench $(BENCH_PROG_SRC) $(@D)/float_light.o \
	      $(@D)/float_tuned.o $(MCU_DIR)/common/io_host.c $(LIB) $(HOST_LIBS) -o $@
# accuracy of fixlight and both float baselines against the double reference, on
# the bench scenes (tools/bench/bench_accuracy.c); host-mul32: FXL_MUL64=0 as on M0+
BENCH_ACC_SRC := tools/bench/bench_accuracy.c tests/oracle/ref_lighting.c tests/oracle/fxl_scene.c $(BENCH_SRC)
$(MCU_OUT)/host/bench_accuracy $(MCU_OUT)/host-mul32/bench_accuracy: $(MCU_OUT)/%/bench_accuracy: $(BENCH_ACC_SRC) \
	    tools/bench/float_light.c tools/bench/float_tuned.c $(IMG_DEPS) $(HOST_LIB) $(LIB) $(HOSTREF_LIB_mul32)
	@mkdir -p $(@D)
	$(CC) $(OPT) -std=c99 -ffreestanding -Iinclude -c tools/bench/float_light.c -o $(@D)/acc_float_light.o
	$(CC) $(OPT) -std=c99 $(TUNED_CFLAGS) -Iinclude -c tools/bench/float_tuned.c -o $(@D)/acc_float_tuned.o
	$(CC) $(HOST_CFLAGS) $(if $(filter host-mul32,$*),-DFXL_MUL64=0) -Itools/bench $(BENCH_ACC_SRC) \
	      $(@D)/acc_float_light.o $(@D)/acc_float_tuned.o $(HOST_LIB) \
	      $(if $(filter host-mul32,$*),$(HOSTREF_LIB_mul32),$(LIB)) $(HOST_LIBS) -o $@

# ---- core images ------------------------------------------------------------
# Each image of a core writes the core's variant (its FXL_MUL64 build) by a
# rename, never truncating the file in place: under -j another image's rule
# may rewrite it while tools/bench/bench.sh reads it (an empty read made
# bench.sh compare against build/mcu/host-/).
define core_rules
$(MCU_OUT)/$(1)/selftest.elf: $(call SELFTEST_SRC,$(call variant,$(1))) $(IMG_DEPS) $(BUILD)/$(1)/libfixlight.a
	@mkdir -p $$(@D)
	$(call IMG_CC,$(1)) $(call IMG_CFLAGS,$(1)) $(call SELFTEST_SRC,$(call variant,$(1))) $(MCU_DIR)/common/semihost.c \
	    $(call IMG_START,$(1)) $(IMG_LDFLAGS_$(1)) $(BUILD)/$(1)/libfixlight.a -lc -lgcc -Wl,-Map=$$@.map -o $$@
	@echo $(call variant,$(1)) > $$@.variant && mv -f $$@.variant $$(@D)/variant
$(MCU_OUT)/$(1)/bench.elf: $(BENCH_PROG_SRC) tools/bench/float_light.c tools/bench/float_tuned.c $(IMG_DEPS) $(BUILD)/$(1)/libfixlight.a
	@mkdir -p $$(@D)
	$(call IMG_CC,$(1)) $(call IMG_CFLAGS,$(1)) -ffreestanding -c tools/bench/float_light.c -o $$(@D)/float_light.o
	$(call IMG_CC,$(1)) $(call IMG_CFLAGS,$(1)) $(TUNED_CFLAGS) -c tools/bench/float_tuned.c -o $$(@D)/float_tuned.o
	$(call IMG_CC,$(1)) $(call IMG_CFLAGS,$(1)) $(BENCH_PROG_SRC) $$(@D)/float_light.o $$(@D)/float_tuned.o $(MCU_DIR)/common/semihost.c \
	    $(call IMG_START,$(1)) $(IMG_LDFLAGS_$(1)) $(BUILD)/$(1)/libfixlight.a -lm -lc -lgcc -Wl,-Map=$$@.map -o $$@
endef
$(foreach c,$(MCU_LIST),$(eval $(call core_rules,$(c))))

$(PLUGIN): $(MCU_DIR)/plugin/insncount.c
	@mkdir -p $(@D)
	$(CC) -O2 -shared -fPIC -o $@ $<

MCU_SELFTEST_ELFS := $(foreach c,$(MCU_LIST),$(MCU_OUT)/$(c)/selftest.elf)
MCU_BENCH_ELFS    := $(foreach c,$(MCU_LIST),$(MCU_OUT)/$(c)/bench.elf)

mcu-images: $(foreach v,$(MCU_VARIANTS),$(MCU_OUT)/host-$(v)/selftest) $(MCU_SELFTEST_ELFS)

test-mcu: mcu-images
	sh tests/system/test_mcu.sh

# `make test` runs the self-test too (tests/system/test_mcu.sh after the images)
tests/system/test_mcu.sh: mcu-images
TESTS += tests/system/test_mcu.sh

# ---- whole frames: the renderer on the cores -------------------------------
# Each frame scene becomes C data on the host (mesh: host_sim mesh; state:
# host_sim compile --state-only; set-up and buffers: tools/mcu/gen_frame) and
# is drawn by tools/mcu/frame.c on a core, which writes the PPM through
# semihosting to build/mcu/<core>/frame-<scene>.ppm. Self-test frames
# (tools/mcu/frames/, every core) must equal `host_sim render` of the same
# scene (the host build of the core's FXL_MUL64 setting) byte for byte;
# the bench frames (tools/bench/frame240*.scene: Gouraud and per pixel) are
# counted by `make bench`.
FRAME_TEST_SCENES := $(wildcard $(MCU_DIR)/frames/*.scene)
FRAME_BENCH_SCENES := tools/bench/frame240.scene tools/bench/frame240_pixel.scene tools/bench/frame240_band.scene tools/bench/frame240_band0.scene
FRAME_TEST_NAMES  := $(basename $(notdir $(FRAME_TEST_SCENES)))
FRAME_BENCH_NAMES := $(basename $(notdir $(FRAME_BENCH_SCENES)))
# cortex-m0plus: the frames need more than the microbit's 16 KiB, so the
# ARMv6-M image runs on mps2-an385 (a Cortex-M3 machine with 4 MiB of RAM,
# M0_MACHINE for tools/mcu/run.sh): the same instruction stream an M0+
# executes (ARMv6-M is a subset of ARMv7-M), counted with M0+ timings
FRAME_BENCH_CORES := cortex-m0plus cortex-m4 cortex-m4f cortex-m7 rv32imac
FRAME_SRC_GEN = $(MCU_GEN)/frame-$(1)/mesh.c $(MCU_GEN)/frame-$(1)/state.c $(MCU_GEN)/frame-$(1)/setup.c
FRAME_LD_cortex-m0plus := $(ARM_LD) -Wl,--defsym=__ram_len=16K
FRAME_LD_cortex-m4     := $(ARM_LD) -Wl,--defsym=__ram_len=1M
FRAME_LD_cortex-m4f    := $(ARM_LD) -Wl,--defsym=__ram_len=1M
FRAME_LD_cortex-m7     := $(ARM_LD) -Wl,--defsym=__ram_len=1M
FRAME_LD_rv32imac      := -nostartfiles -T $(MCU_DIR)/riscv/rv.ld -Wl,--gc-sections -Wl,--defsym=__ram_len=1M
FRAME_BENCH_LD_cortex-m0plus := $(ARM_LD) -Wl,--defsym=__ram_len=1M

$(MCU_OUT)/gen_frame: $(MCU_DIR)/gen_frame.c $(HOST_HDR) $(HOST_LIB) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $(MCU_DIR)/gen_frame.c $(HOST_LIB) $(LIB) $(HOST_LIBS) -o $@

define frame_gen_rules
$(MCU_GEN)/frame-$(1)/mesh.c: $(2) $(BUILD)/host_sim
	@mkdir -p $$(@D)
	$(BUILD)/host_sim mesh $(2) --name frame -o $$@
$(MCU_GEN)/frame-$(1)/state.c: $(2) $(BUILD)/host_sim
	@mkdir -p $$(@D)
	$(BUILD)/host_sim compile $(2) --state-only --name frame -o $$@
# the bins sized by what the frame needs (host_sim render --stats)
$(MCU_GEN)/frame-$(1)/setup.c: $(2) $(MCU_OUT)/gen_frame $(BUILD)/host_sim
	@mkdir -p $$(@D)
	$(MCU_OUT)/gen_frame $(2) $$@ $$$$($(BUILD)/host_sim render $(2) --stats -o /dev/null 2>&1 | \
	    sed -n 's/.* needed \([0-9]*\) bytes of bins.*/\1/p')
# the host build of the same firmware program (callgrind in make bench)
$(MCU_OUT)/host/frame-$(1): $(MCU_DIR)/frame.c $(MCU_DIR)/fake_dma.c $(MCU_DIR)/fake_dma.h $(MCU_DIR)/common/ppm_out.c host_sim/io/rgb565.h $(call FRAME_SRC_GEN,$(1)) $(MCU_DIR)/common/io_host.c $(IMG_DEPS) $(LIB)
	@mkdir -p $$(@D)
	$(CC) $(HOST_CFLAGS) -I$(MCU_DIR)/common -DFRAME_OUT='"$(MCU_OUT)/host/frame-$(1).ppm"' \
	    $(MCU_DIR)/frame.c $(MCU_DIR)/fake_dma.c $(call FRAME_SRC_GEN,$(1)) $(MCU_DIR)/common/ppm_out.c $(MCU_DIR)/common/io_host.c $(LIB) $(HOST_LIBS) -o $$@
endef
$(foreach s,$(FRAME_TEST_SCENES) $(FRAME_BENCH_SCENES),$(eval $(call frame_gen_rules,$(basename $(notdir $(s))),$(s))))

define frame_core_rules
$(MCU_OUT)/$(1)/frame-$(2).elf: $(MCU_DIR)/frame.c $(MCU_DIR)/fake_dma.c $(MCU_DIR)/fake_dma.h $(MCU_DIR)/common/ppm_out.c host_sim/io/rgb565.h $(call FRAME_SRC_GEN,$(2)) $(IMG_DEPS) $(BUILD)/$(1)/libfixlight.a
	@mkdir -p $$(@D)
	$(call IMG_CC,$(1)) $(call IMG_CFLAGS,$(1)) -Ihost_sim -DFRAME_OUT='"$(MCU_OUT)/$(1)/frame-$(2).ppm"' \
	    $(MCU_DIR)/frame.c $(MCU_DIR)/fake_dma.c $(call FRAME_SRC_GEN,$(2)) $(MCU_DIR)/common/ppm_out.c $(MCU_DIR)/common/semihost.c \
	    $(call IMG_START,$(1)) $(3) $(BUILD)/$(1)/libfixlight.a -lc -lgcc -Wl,-Map=$$@.map -o $$@
	@echo $(call variant,$(1)) > $$@.variant && mv -f $$@.variant $$(@D)/variant
endef
$(foreach c,$(MCU_LIST),$(foreach n,$(FRAME_TEST_NAMES),$(eval $(call frame_core_rules,$(c),$(n),$(FRAME_LD_$(c))))))
$(foreach c,$(FRAME_BENCH_CORES),$(foreach n,$(FRAME_BENCH_NAMES),$(eval $(call frame_core_rules,$(c),$(n),$(or $(FRAME_BENCH_LD_$(c)),$(FRAME_LD_$(c)))))))

# host_sim render of each self-test frame, per FXL_MUL64 setting
define frame_ref_rules
$(MCU_OUT)/host-$(1)/frame-$(2).ppm: $(3) $(HOSTREF_SIM_$(1))
	@mkdir -p $$(@D)
	$(HOSTREF_SIM_$(1)) render $(3) -o $$@
endef
$(foreach v,$(MCU_VARIANTS),$(foreach s,$(FRAME_TEST_SCENES) $(FRAME_BENCH_SCENES),$(eval $(call frame_ref_rules,$(v),$(basename $(notdir $(s))),$(s)))))

# cortex-m0plus-fp, cortex-m4-fp: the self-test frames on the M0+ and M4
# library and images built with -fno-omit-frame-pointer (a common firmware
# setting for debugging and profiling, where GCC keeps the Thumb frame
# pointer in r7): the library's assembly for armv6-m and armv7e-m must
# build there and draw the same pixels (fxl_format_rgb565.c, PLANE_M0,
# PLANE_M4); tests/system/test_mcu.sh runs them as cortex-m0plus and
# cortex-m4.
FP_CORES := cortex-m0plus-fp cortex-m4-fp
MCU_ARCH_cortex-m0plus-fp = $(MCU_ARCH_cortex-m0plus) -fno-omit-frame-pointer
MCU_ARCH_cortex-m4-fp = $(MCU_ARCH_cortex-m4) -fno-omit-frame-pointer
MCU_VARIANT_cortex-m0plus-fp := mul32
$(foreach c,$(FP_CORES),$(BUILD)/$(c)/libfixlight.a): $(BUILD)/%-fp/libfixlight.a: FORCE
	@$(MAKE) --no-print-directory MCU=$* BUILD=$(BUILD)/$*-fp OPT="-O2 -fno-omit-frame-pointer" CFLAGS="$(MCU_OPTS)" lib
$(foreach c,$(FP_CORES),$(foreach n,$(FRAME_TEST_NAMES),$(eval $(call frame_core_rules,$(c),$(n),$(FRAME_LD_$(c:-fp=))))))

MCU_FRAME_ELFS := $(foreach c,$(MCU_LIST) $(FP_CORES),$(foreach n,$(FRAME_TEST_NAMES),$(MCU_OUT)/$(c)/frame-$(n).elf))
MCU_FRAME_REFS := $(foreach v,$(MCU_VARIANTS),$(foreach n,$(FRAME_TEST_NAMES),$(MCU_OUT)/host-$(v)/frame-$(n).ppm))
BENCH_FRAME_ELFS := $(foreach n,$(FRAME_BENCH_NAMES),$(foreach c,$(FRAME_BENCH_CORES),$(MCU_OUT)/$(c)/frame-$(n).elf) \
                    $(MCU_OUT)/host/frame-$(n) $(foreach v,$(MCU_VARIANTS),$(MCU_OUT)/host-$(v)/frame-$(n).ppm))
mcu-images: $(MCU_FRAME_ELFS) $(MCU_FRAME_REFS)

# ---- chart and stability (separate targets: they take minutes) ------------
#   make chart      accuracy against speed for every method: docs/chart.{md,svg,png}
#   make stability  each method driven to its breaking points: docs/stability.{md,svg,png}
.PHONY: chart stability
chart: $(BUILD)/host_sim
	BUILD=$(BUILD) sh tools/chart/chart.sh
stability:
	BUILD=$(BUILD) sh tools/chart/stability.sh

# ---- size ------------------------------------------------------------------
size: $(MCU_LIBS) $(MCU_LIBS_OS) $(BUILD)/host_sim
	@sh $(MCU_DIR)/size.sh $(BUILD) $(MCU_LIST)

# ---- bench -----------------------------------------------------------------
BENCH_DEPS := $(MCU_BENCH_ELFS) $(MCU_OUT)/host/bench $(MCU_OUT)/host/bench_accuracy \
              $(MCU_OUT)/host-mul32/bench_accuracy $(BENCH_FRAME_ELFS) $(PLUGIN)
bench: $(BENCH_DEPS)
	sh tools/bench/bench.sh $(BUILD) $(MCU_LIST)
# the cores' measurement without rewriting docs/bench.md (mk/figures.mk)
bench-measure: $(BENCH_DEPS)
	@BENCH_DOC=0 BENCH_HOST=0 sh tools/bench/bench.sh $(BUILD) $(MCU_LIST) > $(MCU_OUT)/bench-measure.log 2>&1 || \
	    { cat $(MCU_OUT)/bench-measure.log; exit 1; }

endif

# `make check-nofloat` also proves the check can fail (float code must FAIL)
ifeq ($(MCU),)
.PHONY: check-nofloat-selftest
check-nofloat: check-nofloat-selftest
check-nofloat-selftest:
	sh tools/check_nofloat.sh --selftest
endif

# The no-float proof runs with the tests too (a few seconds).
TESTS += tests/system/test_nofloat.sh

# FXL_ASM 0 leaves no inline assembly (tests/system/test_asm_off.sh)
TESTS += tests/system/test_asm_off.sh

# One bench frame on one core, counted (tools/mcu/frame_count.sh): `make
# frame-count CORE=cortex-m4 FRAME=frame240 TOP=16` prints the draw's
# instructions, its estimated cycles and the TOP functions (TOP=0: none).
CORE ?= cortex-m4
FRAME ?= frame240
TOP ?= 0
frame-count: $(MCU_OUT)/$(CORE)/frame-$(FRAME).elf $(PLUGIN)
	@sh tools/mcu/frame_count.sh $(BUILD) $(CORE) $(FRAME) $(TOP)
.PHONY: frame-count
