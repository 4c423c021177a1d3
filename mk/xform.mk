# tests/unit/test_xform.c: the vertex pass's inline matrix rows
# (src/raster/fxl_raster_xform.h) against fxl_mat4_apply()'s arithmetic
# written out in the test, and fxli_project against plain divisions, built
# for each FXL_MUL64 setting (FXL_MUL64=0
# composes the 64-bit products of 16-bit pieces, as on the Cortex-M0+).
$(BUILD)/test_xform: tests/unit/test_xform.c tests/unit/test_rng.h src/raster/fxl_raster_xform.h $(LIB) $(LIB_HDR)
	$(CC) $(HOST_CFLAGS) -Isrc $< $(LIB) -lcmocka -lm -o $@
$(BUILD)/test_xform_mul32: tests/unit/test_xform.c tests/unit/test_rng.h src/raster/fxl_raster_xform.h $(BUILD)/host-mul32/libfixlight.a $(LIB_HDR)
	$(CC) $(HOST_CFLAGS) -DFXL_MUL64=0 -Isrc $< $(BUILD)/host-mul32/libfixlight.a -lcmocka -lm -o $@
TESTS += $(BUILD)/test_xform $(BUILD)/test_xform_mul32
