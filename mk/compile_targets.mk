# `host_sim compile --mul64 0|1` / `--mcu CORE`: one host_sim for every core.
# A const program depends on the library's FXL_MUL64 setting: it sets the
# accumulator scale (acc_frac, base) and the last bits of every unit vector
# fxl_compile makes. So host_sim links two more copies of the library, one
# built with FXL_MUL64=0 (the Cortex-M0/M0+ default), one with FXL_MUL64=1,
# each with the host's other options (CFLAGS) and every external symbol
# renamed by a forced-include header (fxl_compile -> mul64_0_fxl_compile),
# and compiles the scene with the copy of the chosen target
# (host_sim/emit/compile_target.c). The copies are mk/libcopy.mk's.
include mk/libcopy.mk
ifeq ($(MCU),)

CT_VARIANTS := 0 1
CT_LIBS := $(foreach m,$(CT_VARIANTS),$(BUILD)/mul64-$(m)/libfixlight.a)

$(foreach m,$(CT_VARIANTS),$(eval $(call libcopy_rules,$(BUILD)/mul64-$(m),mul64_$(m)_,-UFXL_MUL64 -DFXL_MUL64=$(m),$(LIB_SRC),)))

$(BUILD)/host_sim: $(CT_LIBS)
$(BUILD)/host_sim: HOST_LIBS += $(CT_LIBS)

endif

# the test compares with build/host-mul32/host_sim (mk/mcu.mk builds it)
ifeq ($(MCU),)
tests/cli/test_compile.sh: $(BUILD)/host_sim $(BUILD)/host-mul32/host_sim
TESTS += tests/cli/test_compile.sh
endif
