# No shared state: two threads light and render different scenes at once
# under ThreadSanitizer, with the one-thread results (tests/system/test_threads.sh).
# Checked to fail: a static counter written by fxl_compile is reported as a race.
ifeq ($(MCU),)
ifeq ($(findstring -fsanitize,$(CFLAGS)),)
tests/system/test_threads.sh: $(LIB)
TESTS += tests/system/test_threads.sh
endif
endif
