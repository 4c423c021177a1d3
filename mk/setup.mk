# The triangle set-up (src/raster/fxl_raster_setup.c, fxl_raster_plane.c).
#   build/test_setup   the plane's set-up (which triangles take it, its
#                      values) against a reference from its definitions,
#                      the library's and a copy with FXLI_PLANE_MUL32=1
#                      (armv6-m's 32-bit sums) compiled into the test

$(BUILD)/test_setup: tests/unit/test_setup.c tests/unit/test_rng.h tests/unit/test_tri.h src/raster/fxl_raster_plane.c $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_setup.c $(LIB) -lcmocka -lm -o $@

TESTS += $(BUILD)/test_setup
