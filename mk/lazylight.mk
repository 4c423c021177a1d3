# build/test_lazy_light: FXL_VERTICES_FRAME lights only the vertices of the
# triangles a band can draw (the work records' lit marks and colours against
# fxl_shade, the pixels against FXL_VERTICES_BAND's; cmocka).
$(BUILD)/test_lazy_light: tests/unit/test_lazy_light.c tests/unit/test_view.h $(HOST_HDR) $(HOST_LIB) $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_lazy_light.c $(HOST_LIB) $(LIB) -lcmocka -lm -o $@

TESTS += $(BUILD)/test_lazy_light
