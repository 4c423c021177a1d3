# Display drivers (drivers/, portable C99 over drivers/panel_io.h): ST7789/
# ILI9341 (st77xx/), SSD0323 grey (ssd0323/), SSD0303/SSD1306 mono
# (ssd1306/); host_sim's Linux SPI backend (host_sim/panel/, spidev +
# libgpiod; docs/panel.md).
#   build/test_panel      ST77xx command stream through a byte recorder (cmocka)
#   build/test_oled       SSD0323 / SSD1306 streams, recorder + QEMU models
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
# Every display driver (drivers/*/*.c over drivers/panel_io.h): SSD0323
# 4-bit grey, SSD0303/SSD1306 page-mode mono, ST7789/ILI9341 RGB565.
DRIVERS_SRC := $(wildcard drivers/*/*.c)
DRIVERS_HDR := drivers/panel_io.h $(wildcard drivers/*/*.h)
$(HOST_LIB_OBJ): drivers/panel_io.h
# test_panel links the library too: RGB565_SWAP frames on the wire
$(BUILD)/test_panel: tests/unit/test_panel.c tests/unit/test_rec.h $(PANEL_SRC) $(DRIVERS_HDR) $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_panel.c $(PANEL_SRC) $(LIB) -lcmocka -o $@
$(BUILD)/test_oled: tests/unit/test_oled.c tests/unit/test_rec.h drivers/ssd0323/ssd0323.c drivers/ssd1306/ssd1306.c $(DRIVERS_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_oled.c drivers/ssd0323/ssd0323.c drivers/ssd1306/ssd1306.c -lcmocka -o $@
# drivers/ must build as the library does (C99, pedantic, -Werror), for the
# host and for the Cortex-M cores a firmware would use (compile only: the
# drivers need nothing but <string.h>). One stamp for all of them.
DRIVERS_CORES := cortex-m0plus cortex-m3 cortex-m4
$(BUILD)/drivers-c99.o: $(DRIVERS_SRC) $(DRIVERS_HDR) | $(BUILD)/lib
	@mkdir -p $(BUILD)/drivers-c99
	for f in $(DRIVERS_SRC); do \
	  $(CC) $(WARN) $(OPT) -c $$f -o $(BUILD)/drivers-c99/host-$$(basename $$f .c).o || exit 1; \
	  for c in $(DRIVERS_CORES); do \
	    arm-none-eabi-gcc $(WARN) -Os -mcpu=$$c -mthumb -ffunction-sections -c $$f \
	      -o $(BUILD)/drivers-c99/$$c-$$(basename $$f .c).o || exit 1; \
	  done; \
	done
	touch $@
$(BUILD)/test_panel $(BUILD)/test_oled: $(BUILD)/drivers-c99.o
TESTS += $(BUILD)/test_oled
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
