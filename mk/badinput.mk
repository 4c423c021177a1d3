# The bad-input table (docs/bad-input.md): one check per row.
#   build/test_bad_input    the API rows (every public function: NULL,
#                           invalid index / enum / range, the Q16.16 edge)
#   tests/cli/test_bad_input.sh the command-line rows (host_sim: scene and
#                           samples errors, OBJ, files, output paths)
$(BUILD)/test_bad_input: tests/unit/test_bad_input.c $(LIB_HDR) $(LIB) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_bad_input.c $(LIB) $(HOST_LIBS) -o $@
TESTS += $(BUILD)/test_bad_input tests/cli/test_bad_input.sh
