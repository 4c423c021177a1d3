# `host_sim export` (a whole frame as C, host_sim/cmd/export_cmd.c) built as
# firmware and run: tools/mcu/export/two_objects.scene is exported for each
# core (--mcu CORE: its FXL_MUL64 setting), two_objects_band.scene (the same
# with `vertices band` and a vertex cache) for the host and Cortex-M0+, compiled with -std=c99 -pedantic
# -Wextra -Werror, linked with tools/mcu/export_main.c and run under QEMU;
# the PPM it writes through semihosting must equal `host_sim render` of the
# scene (the host build of the core's setting) byte for byte
# (tests/system/test_export.sh). The host build of the same firmware is
# checked too. Included after mcu.mk (its variables).
ifeq ($(MCU),)
# two exports: the frame as is (host, Cortex-M0+, Cortex-M4) and the same
# frame with `vertices band` and a vertex cache (two_objects_band.scene:
# no work arrays; host and Cortex-M0+), each `--name ex`
EXPORT_SCENE_export      := $(MCU_DIR)/export/two_objects.scene
EXPORT_SCENE_export_band := $(MCU_DIR)/export/two_objects_band.scene
EXPORT_CORES_export      := cortex-m0plus cortex-m4
EXPORT_CORES_export_band := cortex-m0plus
EXPORT_WARN  := -std=c99 -pedantic -Wall -Wextra -Werror

# $(1) export name (export, export_band)
define export_rules
$(MCU_GEN)/$(1)-host/ex.c: $$(EXPORT_SCENE_$(1)) $(BUILD)/host_sim
	@mkdir -p $$(@D)
	$(BUILD)/host_sim export $$< --name ex -o $$@
$(MCU_GEN)/$(1)-%/ex.c: $$(EXPORT_SCENE_$(1)) $(BUILD)/host_sim
	@mkdir -p $$(@D)
	$(BUILD)/host_sim export $$< --mcu $$* --name ex -o $$@

$(MCU_OUT)/host/$(1): $(MCU_DIR)/export_main.c $(MCU_GEN)/$(1)-host/ex.c $(IMG_DEPS) $(LIB)
	@mkdir -p $$(@D)
	$(CC) $(EXPORT_WARN) $(OPT) -Iinclude -c $(MCU_GEN)/$(1)-host/ex.c -o $(MCU_OUT)/host/$(1)_ex.o
	$(CC) $(HOST_CFLAGS) -I$(MCU_DIR)/common -DFRAME_OUT='"$(MCU_OUT)/host/$(1).ppm"' \
	    $(MCU_DIR)/export_main.c $(MCU_OUT)/host/$(1)_ex.o $(MCU_DIR)/common/ppm_out.c $(MCU_DIR)/common/io_host.c $(LIB) $(HOST_LIBS) -o $$@

# the references: host_sim render of the scene, per FXL_MUL64 setting
$(MCU_OUT)/host-mul64/$(1).ppm: $$(EXPORT_SCENE_$(1)) $(HOSTREF_SIM_mul64)
	@mkdir -p $$(@D)
	$(HOSTREF_SIM_mul64) render $$< -o $$@
$(MCU_OUT)/host-mul32/$(1).ppm: $$(EXPORT_SCENE_$(1)) $(HOSTREF_SIM_mul32)
	@mkdir -p $$(@D)
	$(HOSTREF_SIM_mul32) render $$< -o $$@
endef

# $(1) export name, $(2) core
define export_core_rules
$(MCU_OUT)/$(2)/$(1).elf: $(MCU_DIR)/export_main.c $(MCU_GEN)/$(1)-$(2)/ex.c $(IMG_DEPS) $(BUILD)/$(2)/libfixlight.a
	@mkdir -p $$(@D)
	$(call IMG_CC,$(2)) $(call IMG_CFLAGS,$(2)) $(EXPORT_WARN) -c $(MCU_GEN)/$(1)-$(2)/ex.c -o $(MCU_OUT)/$(2)/$(1)_ex.o
	$(call IMG_CC,$(2)) $(call IMG_CFLAGS,$(2)) -Ihost_sim -DFRAME_OUT='"$(MCU_OUT)/$(2)/$(1).ppm"' \
	    $(MCU_DIR)/export_main.c $(MCU_OUT)/$(2)/$(1)_ex.o $(MCU_DIR)/common/ppm_out.c $(MCU_DIR)/common/semihost.c \
	    $(call IMG_START,$(2)) $(FRAME_LD_$(2)) $(BUILD)/$(2)/libfixlight.a -lc -lgcc -Wl,-Map=$$@.map -o $$@
endef
EXPORT_NAMES := export export_band
$(foreach n,$(EXPORT_NAMES),$(eval $(call export_rules,$(n))))
$(foreach n,$(EXPORT_NAMES),$(foreach c,$(EXPORT_CORES_$(n)),$(eval $(call export_core_rules,$(n),$(c)))))

EXPORT_IMAGES := $(foreach n,$(EXPORT_NAMES),$(MCU_OUT)/host/$(n) $(foreach c,$(EXPORT_CORES_$(n)),$(MCU_OUT)/$(c)/$(n).elf) \
                 $(MCU_OUT)/host-mul64/$(n).ppm $(MCU_OUT)/host-mul32/$(n).ppm)
.PHONY: test-export
test-export: $(EXPORT_IMAGES)
	@sh tests/system/test_export.sh
tests/system/test_export.sh: $(EXPORT_IMAGES)
TESTS += tests/system/test_export.sh
endif
