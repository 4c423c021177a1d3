# Cross builds of the library for a microcontroller core:
#   make CROSS_COMPILE=arm-none-eabi- MCU=cortex-m0plus   -> build/cortex-m0plus/libfixlight.a
#   MCU = cortex-m0plus | cortex-m4 (no FPU) | cortex-m4f | cortex-m7 | rv32imac
#   (rv32imac with CROSS_COMPILE=riscv64-unknown-elf-; CROSS_COMPILE defaults
#   to the right one). OPT=-Os etc. and BUILD=dir work as for the host build.
# Included by the top Makefile BEFORE its variables (BUILD, CC, AR and
# LIB_CFLAGS need their per-MCU values before LIB is defined), and again by
# `include mk/*.mk`: the guard makes the second time a no-op.
# The harness that runs the cores (size, check-nofloat, test-mcu, bench) is
# mk/mcu.mk; MCU_ARCH_<core> below is shared with it.
ifndef FXL_CROSS_MK
FXL_CROSS_MK := 1

MCU_LIST := cortex-m0plus cortex-m4 cortex-m4f cortex-m7 rv32imac
# -mfloat-abi / -mfpu as a firmware for that core is built (the float
# baselines use them); the library adds MCU_LIBONLY_<core>.
MCU_ARCH_cortex-m0plus := -mcpu=cortex-m0plus -mthumb -mfloat-abi=soft
MCU_ARCH_cortex-m4     := -mcpu=cortex-m4 -mthumb -mfloat-abi=soft
MCU_ARCH_cortex-m4f    := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
MCU_ARCH_cortex-m7     := -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16
MCU_ARCH_rv32imac      := -march=rv32imac -mabi=ilp32 --specs=picolibc.specs
# Hard-float cores: GCC would otherwise move 64-bit integers through VFP
# registers; the no-FPU proof (tools/check_nofloat.sh) needs none.
MCU_LIBONLY_cortex-m4f := -mgeneral-regs-only
MCU_LIBONLY_cortex-m7  := -mgeneral-regs-only
MCU_PREFIX_rv32imac    := riscv64-unknown-elf-
MCU_PREFIX_DEFAULT     := arm-none-eabi-

ifneq ($(MCU),)
ifeq ($(filter $(MCU),$(MCU_LIST)),)
$(error MCU=$(MCU) unknown; have: $(MCU_LIST))
endif
CROSS_COMPILE ?= $(or $(MCU_PREFIX_$(MCU)),$(MCU_PREFIX_DEFAULT))
BUILD ?= build/$(MCU)
# override: a CC=/AR= given to the top-level make (and passed down) is the host's
override CC := $(CROSS_COMPILE)gcc
override AR := $(CROSS_COMPILE)ar
MCU_CFLAGS := $(MCU_ARCH_$(MCU)) $(MCU_LIBONLY_$(MCU)) -ffunction-sections -fdata-sections
# a cross build has no host_sim: `make MCU=...` builds the library only
.DEFAULT_GOAL := lib
endif

endif
