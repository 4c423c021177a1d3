# The panel pixel formats (RGB565_SWAP, GRAY4, MONO1; fxl_display.h):
#   build/test_formats   packing and dither against doubles, band sizes,
#                        whole frames in each format (cmocka)
$(BUILD)/test_formats: tests/unit/test_formats.c tests/unit/test_view.h $(HOST_HDR) $(HOST_LIB) $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_formats.c $(HOST_LIB) $(LIB) -lcmocka -lm -o $@
TESTS += $(BUILD)/test_formats tests/cli/test_formats.sh
# build/test_span_start: the RGB565 Gouraud span's start for a depth that
# needs no clamp against the general one, in the FXL_MUL64=0 arithmetic
# (fxl_format_rgb565.c included; build/host-mul32's library for the rest)
$(BUILD)/test_span_start: tests/unit/test_span_start.c tests/unit/test_rng.h src/raster/fxl_format_rgb565.c $(BUILD)/host-mul32/libfixlight.a $(LIB_HDR)
	$(CC) $(HOST_CFLAGS) -DFXL_MUL64=0 -Isrc $< $(BUILD)/host-mul32/libfixlight.a -lcmocka -lm -o $@
TESTS += $(BUILD)/test_span_start
