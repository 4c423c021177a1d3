# OSMesa (Mesa's software GL) as a second oracle: tests/osmesa_oracle.[ch].
#   build/osmesa_eval SCENE [SAMPLES]   `host_sim eval` lit by OSMesa
#   build/test_osmesa                   OSMesa vs hand-computed values, and
#                                       the documented Mesa departures
#                                       (docs/osmesa-differences.md)
#   build/test_osmesa_compare           fixlight vs OSMesa vs reference,
#                                       budget in every category
#   tests/test_osmesa_perturb.sh        the comparison fails on a wrong
#                                       light colour (proof it can fail)
#   tests/test_osmesa_dep.sh            OSMesa present and loadable
#   build/osmesa_render SCENE -o OUT.ppm  `host_sim render`'s frame by OSMesa
#   build/osmesa_image SCENE A.ppm B.ppm  per-pixel comparison, edge mask
#   tests/test_osmesa_image.sh          every example scene and tests/image/
#                                       fixlight vs OSMesa within the image
#                                       budget; each perturbation must fail
#   make gallery                        docs/gallery/: fixlight, OSMesa and
#                                       |difference| x 32 per scene (PNG +
#                                       index.html; needs netpbm)
# Needs libosmesa6-dev (Debian). Without it test_osmesa and
# test_osmesa_compare are built as stubs that FAIL saying what to install,
# and every OSMesa test fails: never a silent pass.

OSMESA_HAVE := $(shell printf '\043include <GL/osmesa.h>\n' | $(CC) -E -x c - >/dev/null 2>&1 && echo 1)
OSMESA_LIBS := $(shell pkg-config --libs osmesa 2>/dev/null || echo -lOSMesa) -lm
OSMESA_PARSE := host_sim/scene.c host_sim/scene_parse.c
OSMESA_DEPS := tests/osmesa_oracle.c tests/osmesa_oracle.h host_sim/scene.h

ifeq ($(OSMESA_HAVE),1)

$(BUILD)/osmesa_eval: tests/osmesa_eval.c $(OSMESA_DEPS) $(OSMESA_PARSE) host_sim/scene_parse.h | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/osmesa_eval.c tests/osmesa_oracle.c $(OSMESA_PARSE) $(OSMESA_LIBS) -o $@

$(BUILD)/test_osmesa: tests/test_osmesa.c $(OSMESA_DEPS) host_sim/scene.c tests/ref_lighting.c tests/ref_lighting.h | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/test_osmesa.c tests/osmesa_oracle.c tests/ref_lighting.c host_sim/scene.c $(OSMESA_LIBS) -o $@

OSMESA_CMP_SRC := tests/osmesa_compare.c tests/osmesa_oracle.c tests/ref_lighting.c \
	tests/scene_gen.c host_sim/scene.c host_sim/scene_fxl.c
$(BUILD)/test_osmesa_compare: $(OSMESA_CMP_SRC) $(OSMESA_DEPS) tests/scene_gen.h tests/ref_lighting.h $(LIB)
	$(CC) $(HOST_CFLAGS) $(OSMESA_CMP_SRC) $(LIB) $(OSMESA_LIBS) -o $@

all: $(BUILD)/osmesa_eval $(BUILD)/osmesa_render $(BUILD)/osmesa_image

# Whole-image comparison (issue 3, item 3): `host_sim render`'s frame drawn
# by OSMesa (osmesa_render), compared outside an edge mask (osmesa_image).
OSMESA_RENDER_SRC := tests/osmesa_render.c tests/osmesa_oracle.c host_sim/mesh.c \
	host_sim/obj_load.c host_sim/render_setup.c host_sim/scene_fxl.c $(OSMESA_PARSE)
$(BUILD)/osmesa_render: $(OSMESA_RENDER_SRC) $(OSMESA_DEPS) $(HOST_HDR) $(LIB)
	$(CC) $(HOST_CFLAGS) $(OSMESA_RENDER_SRC) $(LIB) $(OSMESA_LIBS) -o $@

OSMESA_IMAGE_SRC := tests/osmesa_image.c host_sim/mesh.c host_sim/obj_load.c \
	host_sim/render_setup.c host_sim/scene_fxl.c $(OSMESA_PARSE)
$(BUILD)/osmesa_image: $(OSMESA_IMAGE_SRC) $(HOST_HDR) $(LIB)
	$(CC) $(HOST_CFLAGS) $(OSMESA_IMAGE_SRC) $(LIB) -lm -o $@

else

$(BUILD)/test_osmesa: tests/test_osmesa.c | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) -DOSM_MISSING tests/test_osmesa.c -o $@
$(BUILD)/test_osmesa_compare: tests/osmesa_compare.c | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) -DOSM_MISSING tests/osmesa_compare.c -o $@
$(BUILD)/osmesa_render $(BUILD)/osmesa_image:
	@echo "$@ needs OSMesa: apt-get install libosmesa6-dev"; exit 1

endif

TESTS += tests/test_osmesa_dep.sh $(BUILD)/test_osmesa \
	$(BUILD)/test_osmesa_compare tests/test_osmesa_perturb.sh \
	tests/test_osmesa_image.sh

.PHONY: gallery
gallery: $(BUILD)/host_sim $(BUILD)/osmesa_render $(BUILD)/osmesa_image
	sh tests/osmesa_gallery.sh docs/gallery
