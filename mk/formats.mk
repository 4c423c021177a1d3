# The panel pixel formats (RGB565_SWAP, GRAY4, MONO1; fxl_display.h):
#   build/test_formats   packing and dither against doubles, band sizes,
#                        whole frames in each format (cmocka)
$(BUILD)/test_formats: tests/unit/test_formats.c tests/unit/test_view.h $(HOST_HDR) $(HOST_LIB) $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_formats.c $(HOST_LIB) $(LIB) -lcmocka -lm -o $@
TESTS += $(BUILD)/test_formats tests/cli/test_formats.sh
