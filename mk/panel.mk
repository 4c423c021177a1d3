# SPI panel: the ST7789/ILI9341 driver (drivers/st77xx/, portable C99) and
# host_sim's Linux backend (host_sim/panel/, spidev + libgpiod; docs/panel.md).
#   build/test_panel      command stream through a byte recorder (cmocka)
#   make gpio-vm          build the test VM's kernel modules (cached in
#                         build/gpio-vm; packages: tools/gpio-vm/install.sh,
#                         run by tools/install-deps.sh)
#   tests/system/test_panel_vm.sh   host_sim panel-test on real kernel GPIO lines
#                         and spidev in a QEMU VM (tools/gpio-vm/)

# host_sim links libgpiod (Debian 12: libgpiod-dev, the 1.6 API). Without
# its header the panel backend is built as a stub that says so.
GPIOD_HAVE := $(shell printf '\043include <gpiod.h>\n' | $(CC) -E -x c - >/dev/null 2>&1 && echo 1)
ifeq ($(GPIOD_HAVE),1)
$(BUILD)/host_sim: HOST_LIBS += -lgpiod
else
$(BUILD)/host/host_sim/panel/panel_linux.o: HOST_CFLAGS += -DPANEL_NO_GPIOD
endif

PANEL_SRC := drivers/st77xx/panel_st77xx.c
$(BUILD)/test_panel: tests/unit/test_panel.c $(PANEL_SRC) drivers/st77xx/panel_st77xx.h | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_panel.c $(PANEL_SRC) -lcmocka -o $@
# drivers/ must build as the library does (C99, pedantic, for any core)
$(BUILD)/drivers-c99.o: $(PANEL_SRC) drivers/st77xx/panel_st77xx.h | $(BUILD)/lib
	$(CC) $(WARN) $(OPT) -c $(PANEL_SRC) -o $@
$(BUILD)/test_panel: $(BUILD)/drivers-c99.o
TESTS += $(BUILD)/test_panel

# The VM: Debian's 6.1 kernel + out-of-tree gpio-sim/spi-gpio modules.
GPIO_VM_CACHE ?= /var/cache/fixlight-gpio-vm
GPIO_VM := $(BUILD)/gpio-vm
.PHONY: gpio-vm
gpio-vm: $(GPIO_VM)/ok
$(GPIO_VM)/ok: tools/gpio-vm/build.sh tools/gpio-vm/kmod-src/spi_gpio_sim_board.c \
		$(wildcard $(GPIO_VM_CACHE)/KVER)
	OUT=$(GPIO_VM) GPIO_VM_CACHE=$(GPIO_VM_CACHE) sh tools/gpio-vm/build.sh

# `make test` builds the VM first (about 20 s once, then cached) and runs
# the VM test; without the packages build.sh fails naming what is missing.
test: $(GPIO_VM)/ok
TESTS += tests/system/test_panel_vm.sh
