# Per-pixel shading's spans (src/raster/fxl_raster_span.c), the batch store
# of their lit pixels, and the renderer's exact divisions
# (src/raster/fxl_raster_div.h).
#   build/test_div   the divisions against C's 64-bit `/`, with the
#                    reciprocal digits of cores without a divide too
#   build/test_put_n each format's batch store of lit pixels against its
#                    put on each pixel

$(BUILD)/test_div: tests/unit/test_div.c tests/unit/test_rng.h $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_div.c $(LIB) -lcmocka -lm -o $@

TESTS += $(BUILD)/test_div

$(BUILD)/test_put_n: tests/unit/test_put_n.c tests/unit/test_rng.h $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_put_n.c $(LIB) -lcmocka -lm -o $@

TESTS += $(BUILD)/test_put_n

# build/test_lit: per-pixel shading's spans against those they replaced
# (tests/unit/lit_ref_span.c, and lit_ref_rows.c for the set-up's per-pixel
# rows) in a copy of the library built with them, its external symbols
# renamed litref_* (mk/libcopy.mk, as mk/render.mk's test_plane copy), so
# one binary draws both ways (tests/unit/tri_draw.c compiled for each);
# the library's fxli_shade_batch_checked and the copy's fxl_shade_batch
# are wrapped (the link's --wrap) to see what each pixel is lit with.
include mk/libcopy.mk
LITREF := $(BUILD)/litref
$(eval $(call libcopy_rules,$(LITREF),litref_,,$(filter-out src/raster/fxl_raster_span.c,$(LIB_SRC)),$(LITREF)/lit_ref_span.o $(LITREF)/lit_ref_rows.o))
$(LITREF)/lit_ref_span.o: tests/unit/lit_ref_span.c $(LITREF)/rename.h $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -Isrc/raster -include $(LITREF)/rename.h -c $< -o $@
$(LITREF)/lit_ref_rows.o: tests/unit/lit_ref_rows.c $(LITREF)/rename.h $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -Isrc/raster -include $(LITREF)/rename.h -c $< -o $@
$(BUILD)/test_lit: tests/unit/test_lit.c tests/unit/test_rng.h $(BUILD)/tri_draw_lib.o $(LITREF)/tri_draw_copy.o \
                   $(LIB) $(LITREF)/libfixlight.a $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_lit.c $(BUILD)/tri_draw_lib.o $(LITREF)/tri_draw_copy.o $(LIB) \
	    $(LITREF)/libfixlight.a -Wl,--wrap=fxli_shade_batch_checked,--wrap=litref_fxl_shade_batch -lcmocka -lm -o $@

TESTS += $(BUILD)/test_lit
