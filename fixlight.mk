# fixlight.mk - fixlight's sources and flags for a firmware's own Makefile
# (the way LVGL ships lvgl.mk):
#
#   FIXLIGHT_DIR := path/to/fixlight        (default: this file's folder)
#   FXL_MAX_LIGHTS := 4                     (optional: any fxl_config.h option)
#   include $(FIXLIGHT_DIR)/fixlight.mk
#   SRCS   += $(FIXLIGHT_CSRCS)
#   CFLAGS += $(FIXLIGHT_CFLAGS)
#
# FIXLIGHT_CFLAGS holds the include path and a -D for every fxl_config.h
# option set as a make variable; compile every file that includes a
# fixlight header with it, so they all see the library's program layout.
# The library is C99 and needs nothing else (no libm, no malloc).
FIXLIGHT_DIR ?= $(patsubst %/,%,$(dir $(lastword $(MAKEFILE_LIST))))
FIXLIGHT_CSRCS := $(wildcard $(FIXLIGHT_DIR)/src/*.c $(FIXLIGHT_DIR)/src/*/*.c)
FIXLIGHT_OPTIONS := FXL_MAX_LIGHTS FXL_POW_LOG_BITS FXL_POW_EXP_BITS FXL_RSQRT_STEPS \
                    FXL_ROUND FXL_RASTER_SEG FXL_MUL64 FXL_ASM
FIXLIGHT_CFLAGS := -I$(FIXLIGHT_DIR)/include \
                   $(foreach o,$(FIXLIGHT_OPTIONS),$(if $($(o)),-D$(o)=$($(o))))
