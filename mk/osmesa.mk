# OSMesa (Mesa's software GL) as a second oracle: tests/oracle/osmesa_oracle.[ch].
#   build/osmesa_eval SCENE [SAMPLES]   `host_sim eval` lit by OSMesa
#   build/test_osmesa                   OSMesa vs hand-computed values, and
#                                       the documented Mesa departures
#                                       (docs/osmesa-differences.md)
#   build/test_osmesa_compare           fixlight vs OSMesa vs reference,
#                                       budget in every category
#   tests/oracle/test_osmesa_perturb.sh        the comparison fails on a wrong
#                                       light colour (proof it can fail)
#   tests/oracle/test_osmesa_dep.sh            OSMesa present and loadable
#   build/osmesa_render SCENE -o OUT.ppm  `host_sim render`'s frame by OSMesa
#   build/osmesa_image SCENE A.ppm B.ppm  per-pixel comparison, edge mask
#   tests/oracle/test_osmesa_image.sh          every example scene and tests/data/image/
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
OSMESA_DEPS := tests/oracle/osmesa_oracle.c tests/oracle/osmesa_oracle.h $(HOST_HDR) $(HOST_LIB) $(LIB)

ifeq ($(OSMESA_HAVE),1)

$(BUILD)/osmesa_eval: tests/oracle/osmesa_eval.c $(OSMESA_DEPS) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/oracle/osmesa_eval.c tests/oracle/osmesa_oracle.c $(HOST_LIB) $(LIB) $(OSMESA_LIBS) -o $@

$(BUILD)/test_osmesa: tests/oracle/test_osmesa.c $(OSMESA_DEPS) tests/oracle/ref_lighting.c tests/oracle/ref_lighting.h | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/oracle/test_osmesa.c tests/oracle/osmesa_oracle.c tests/oracle/ref_lighting.c $(HOST_LIB) $(LIB) $(OSMESA_LIBS) -o $@

OSMESA_CMP_SRC := tests/oracle/osmesa_compare.c tests/oracle/osmesa_oracle.c tests/oracle/ref_lighting.c \
	tests/oracle/scene_gen.c
$(BUILD)/test_osmesa_compare: $(OSMESA_CMP_SRC) $(OSMESA_DEPS) tests/oracle/scene_gen.h tests/oracle/ref_lighting.h
	$(CC) $(HOST_CFLAGS) $(OSMESA_CMP_SRC) $(HOST_LIB) $(LIB) $(OSMESA_LIBS) -o $@

all: $(BUILD)/osmesa_eval $(BUILD)/osmesa_render $(BUILD)/osmesa_image

# Whole-image comparison: `host_sim render`'s frame drawn
# by OSMesa (osmesa_render), compared outside an edge mask (osmesa_image).
OSMESA_RENDER_SRC := tests/oracle/osmesa_render.c tests/oracle/osmesa_oracle.c
$(BUILD)/osmesa_render: $(OSMESA_RENDER_SRC) $(OSMESA_DEPS)
	$(CC) $(HOST_CFLAGS) $(OSMESA_RENDER_SRC) $(HOST_LIB) $(LIB) $(OSMESA_LIBS) -o $@

$(BUILD)/osmesa_image: tests/oracle/osmesa_image.c $(HOST_HDR) $(HOST_LIB) $(LIB)
	$(CC) $(HOST_CFLAGS) tests/oracle/osmesa_image.c $(HOST_LIB) $(LIB) -lm -o $@

else

$(BUILD)/test_osmesa: tests/oracle/test_osmesa.c | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) -DOSM_MISSING tests/oracle/test_osmesa.c -o $@
$(BUILD)/test_osmesa_compare: tests/oracle/osmesa_compare.c | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) -DOSM_MISSING tests/oracle/osmesa_compare.c -o $@
$(BUILD)/osmesa_render $(BUILD)/osmesa_image:
	@echo "$@ needs OSMesa: apt-get install libosmesa6-dev"; exit 1

endif

TESTS += tests/oracle/test_osmesa_dep.sh $(BUILD)/test_osmesa \
	$(BUILD)/test_osmesa_compare tests/oracle/test_osmesa_perturb.sh \
	tests/oracle/test_osmesa_image.sh

.PHONY: gallery
gallery: $(BUILD)/host_sim $(BUILD)/osmesa_render $(BUILD)/osmesa_image
	sh tests/oracle/osmesa_gallery.sh docs/gallery
