# tests/unit/test_kernels.c: every specialised shading kernel gives the
# general kernel's bits, built against each FXL_MUL64 setting (the host
# library, and build/host-mul32's FXL_MUL64=0 one that the Cortex-M0+ is
# compared with).
$(BUILD)/test_kernels: tests/unit/test_kernels.c tests/unit/test_rng.h $(LIB) $(LIB_HDR)
	$(CC) $(HOST_CFLAGS) -Isrc $< $(LIB) -lcmocka -lm -o $@
$(BUILD)/test_kernels_mul32: tests/unit/test_kernels.c tests/unit/test_rng.h $(BUILD)/host-mul32/libfixlight.a $(LIB_HDR)
	$(CC) $(HOST_CFLAGS) -DFXL_MUL64=0 -Isrc $< $(BUILD)/host-mul32/libfixlight.a -lcmocka -lm -o $@
TESTS += $(BUILD)/test_kernels $(BUILD)/test_kernels_mul32
