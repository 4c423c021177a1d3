# Accuracy budget: the library against the double reference over random
# scenes per category (tests/accuracy.c), and the reference's own unit test.

ACC_SRC := tests/accuracy.c tests/ref_lighting.c tests/scene_gen.c \
           tests/fxl_scene.c host_sim/scene_fxl.c host_sim/scene.c
ACC_HDR := tests/ref_lighting.h tests/scene_gen.h tests/fxl_scene.h host_sim/scene.h \
           host_sim/scene_fxl.h $(LIB_HDR)

$(BUILD)/test_accuracy: $(ACC_SRC) $(ACC_HDR) $(LIB) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) $(ACC_SRC) $(LIB) $(HOST_LIBS) -o $@

REF_TEST_SRC := tests/test_ref.c tests/ref_lighting.c host_sim/scene.c

$(BUILD)/test_ref: $(REF_TEST_SRC) tests/ref_lighting.h host_sim/scene.h | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) $(REF_TEST_SRC) -lcmocka $(HOST_LIBS) -o $@

.PHONY: accuracy
accuracy: $(BUILD)/test_accuracy
	$(BUILD)/test_accuracy

TESTS += $(BUILD)/test_ref $(BUILD)/test_accuracy
