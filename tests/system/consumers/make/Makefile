# Consumer: a firmware-style Makefile that takes fixlight in through
# fixlight.mk, with a build option (tests/system/test_consumers.sh).
FIXLIGHT_DIR ?= ../../..
OUT ?= out
FXL_MAX_LIGHTS := 2
include $(FIXLIGHT_DIR)/fixlight.mk
CFLAGS := -std=c99 -pedantic -Wall -Wextra -Werror -O2 $(FIXLIGHT_CFLAGS)
OBJS := $(patsubst %.c,$(OUT)/%.o,$(notdir $(FIXLIGHT_CSRCS) consumer.c))
vpath %.c $(sort $(dir $(FIXLIGHT_CSRCS))) ..
$(OUT)/consumer: $(OBJS)
	$(CC) $(CFLAGS) $^ -o $@
$(OUT)/%.o: %.c | $(OUT)
	$(CC) $(CFLAGS) -c $< -o $@
$(OUT):
	mkdir -p $@
