# Accuracy budget: the library against the double reference over random
# scenes per category (tests/oracle/accuracy.c), and the reference's own unit test.

ACC_SRC := tests/oracle/accuracy.c tests/oracle/ref_lighting.c tests/oracle/scene_gen.c \
           tests/oracle/fxl_scene.c
ACC_HDR := tests/oracle/ref_lighting.h tests/oracle/scene_gen.h tests/oracle/fxl_scene.h $(HOST_HDR) $(LIB_HDR)

$(BUILD)/test_accuracy: $(ACC_SRC) $(ACC_HDR) $(HOST_LIB) $(LIB) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) $(ACC_SRC) $(HOST_LIB) $(LIB) $(HOST_LIBS) -o $@

REF_TEST_SRC := tests/oracle/test_ref.c tests/oracle/ref_lighting.c

$(BUILD)/test_ref: $(REF_TEST_SRC) tests/oracle/ref_lighting.h $(HOST_LIB) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) $(REF_TEST_SRC) $(HOST_LIB) -lcmocka $(HOST_LIBS) -o $@

.PHONY: accuracy
accuracy: $(BUILD)/test_accuracy
	$(BUILD)/test_accuracy

TESTS += $(BUILD)/test_ref $(BUILD)/test_accuracy
