# The band renderer (src/fxl_raster*.c) and `host_sim render`.
#   build/test_raster        unit tests of the renderer (cmocka)
#   tests/test_render.sh     the render CLI: every scene deterministic at
#                            band heights 1, 7, 16 and full, --frames,
#                            errors with FILE:LINE, OBJ files
#   tests/test_obj.sh        OBJ loading: normals, polygons, paths, errors
#   make render-examples     scenes/*.scene -> build/scenes/*.ppm
#   sh tools/render_bench.sh render times and memory (docs/render.md)

RASTER_TEST_SRC := tests/test_raster.c host_sim/mesh.c host_sim/obj_load.c \
	host_sim/render_setup.c host_sim/scene_fxl.c host_sim/scene.c \
	host_sim/scene_parse.c
$(BUILD)/test_raster: $(RASTER_TEST_SRC) $(HOST_HDR) $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) $(RASTER_TEST_SRC) $(LIB) -lcmocka -lm -o $@

TESTS += $(BUILD)/test_raster tests/test_render.sh tests/test_obj.sh

SCENES := $(wildcard scenes/*.scene)
.PHONY: render-examples
render-examples: $(patsubst scenes/%.scene,$(BUILD)/scenes/%.ppm,$(SCENES))
$(BUILD)/scenes/%.ppm: scenes/%.scene $(BUILD)/host_sim
	@mkdir -p $(BUILD)/scenes
	$(BUILD)/host_sim render $< -o $@
