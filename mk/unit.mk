# Unit tests of the library (cmocka).
UNIT_TESTS := $(BUILD)/test_fixed $(BUILD)/test_state $(BUILD)/test_mat
$(UNIT_TESTS): $(BUILD)/test_%: tests/unit/test_%.c tests/unit/test_rng.h $(LIB) $(LIB_HDR)
	$(CC) $(HOST_CFLAGS) -Isrc $< $(LIB) -lcmocka -lm -o $@
TESTS += $(UNIT_TESTS)
TESTS += tests/cli/test_readme.sh
TESTS += tests/cli/test_examples.sh
