# The band renderer (src/raster/) and `host_sim render`.
#   build/test_raster        unit tests of the renderer (cmocka)
#   tests/cli/test_render.sh     the render CLI: every scene deterministic at
#                            band heights 1, 7, 16 and full, --frames,
#                            errors with FILE:LINE, OBJ files
#   tests/cli/test_obj.sh        OBJ loading: normals, polygons, paths, errors
#   tests/cli/test_objects.sh    several objects (`object`) in one draw = the
#                            objects drawn alone, composed; their errors
#   make render-examples     scenes/*.scene -> build/scenes/*.ppm
#   sh tools/render_bench.sh render times and memory (docs/render.md)

$(BUILD)/test_raster: tests/unit/test_raster.c tests/unit/test_rng.h tests/unit/test_tri.h tests/unit/test_view.h $(HOST_HDR) $(HOST_LIB) $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_raster.c $(HOST_LIB) $(LIB) -lcmocka -lm -o $@

# build/test_plane: the affine colour plane (FXL_RASTER_AFFINE) against a
# copy of the library built with FXL_RASTER_AFFINE=0 (the host's other
# options), its external symbols renamed affine0_* (mk/libcopy.mk), so one
# binary draws both ways (tests/unit/tri_draw.c compiled for each).
include mk/libcopy.mk
PLANE0 := $(BUILD)/affine0
$(eval $(call libcopy_rules,$(PLANE0),affine0_,-UFXL_RASTER_AFFINE -DFXL_RASTER_AFFINE=0,$(LIB_SRC),))
$(BUILD)/test_plane: tests/unit/test_plane.c tests/unit/test_rng.h tests/unit/test_tri.h $(BUILD)/tri_draw_lib.o \
                     $(PLANE0)/tri_draw_copy.o $(LIB) $(PLANE0)/libfixlight.a $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_plane.c $(BUILD)/tri_draw_lib.o $(PLANE0)/tri_draw_copy.o $(LIB) \
	    $(PLANE0)/libfixlight.a -lcmocka -lm -o $@

TESTS += $(BUILD)/test_plane
TESTS += $(BUILD)/test_raster tests/cli/test_render.sh tests/cli/test_obj.sh tests/cli/test_objects.sh

SCENES := $(wildcard scenes/*.scene)
.PHONY: render-examples
render-examples: $(patsubst scenes/%.scene,$(BUILD)/scenes/%.ppm,$(SCENES))
$(BUILD)/scenes/%.ppm: scenes/%.scene $(BUILD)/host_sim
	@mkdir -p $(BUILD)/scenes
	$(BUILD)/host_sim render $< -o $@

# the two-buffer flush (fxl_raster_set_second_buffer): a late-completing
# fake DMA (cmocka)
$(BUILD)/test_flush2: tests/unit/test_flush2.c tests/unit/test_view.h $(HOST_HDR) $(HOST_LIB) $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_flush2.c $(HOST_LIB) $(LIB) -lcmocka -lm -o $@
TESTS += $(BUILD)/test_flush2
