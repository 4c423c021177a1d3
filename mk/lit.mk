# Per-pixel shading's spans (src/raster/fxl_raster_span.c), the batch store
# of their lit pixels, and the renderer's exact divisions
# (src/raster/fxl_raster_div.h).
#   build/test_div   the divisions against C's 64-bit `/`, with the
#                    reciprocal digits of cores without a divide too
#   build/test_put_n each format's batch store of lit pixels against its
#                    put on each pixel

$(BUILD)/test_div: tests/unit/test_div.c $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_div.c $(LIB) -lcmocka -lm -o $@

TESTS += $(BUILD)/test_div

$(BUILD)/test_put_n: tests/unit/test_put_n.c $(LIB) $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) tests/unit/test_put_n.c $(LIB) -lcmocka -lm -o $@

TESTS += $(BUILD)/test_put_n

# build/test_lit: per-pixel shading's spans against those they replaced
# (tests/unit/lit_ref_span.c, and lit_ref_rows.c for the set-up's per-pixel
# rows) in a copy of the library built with them, its
# external symbols renamed by a forced-include header (fxli_raster_triangle
# -> litref_fxli_raster_triangle, as mk/render.mk's test_plane copy), so one
# binary draws both ways (tests/unit/lit_draw.c compiled once for each);
# fxl_shade_batch of both is wrapped (the link's --wrap) to see what each
# pixel is lit with.
LITREF := $(BUILD)/litref
LITREF_SRC := $(filter-out src/raster/fxl_raster_span.c,$(LIB_SRC))
$(LITREF)/rename.h: $(LIB)
	@mkdir -p $(@D)
	nm -g --defined-only $(LIB) | awk 'NF == 3 && $$3 ~ /^fxli?_[A-Za-z0-9_]*$$/ { print "#define " $$3 " litref_" $$3 }' | sort -u >$@.tmp
	mv $@.tmp $@
$(LITREF)/%.o: src/%.c $(LITREF)/rename.h $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -include $(LITREF)/rename.h -c $< -o $@
$(LITREF)/lit_ref_span.o: tests/unit/lit_ref_span.c $(LITREF)/rename.h $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -Isrc/raster -include $(LITREF)/rename.h -c $< -o $@
$(LITREF)/lit_ref_rows.o: tests/unit/lit_ref_rows.c $(LITREF)/rename.h $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -Isrc/raster -include $(LITREF)/rename.h -c $< -o $@
$(LITREF)/libfixlight.a: $(patsubst src/%.c,$(LITREF)/%.o,$(LITREF_SRC)) $(LITREF)/lit_ref_span.o $(LITREF)/lit_ref_rows.o
	rm -f $@
	$(AR) rcs $@ $^
$(BUILD)/test_lit: tests/unit/test_lit.c tests/unit/lit_draw.c tests/unit/lit_draw.h $(LIB) $(LITREF)/libfixlight.a $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) -DLD_NAME=lit_draw_on -c tests/unit/lit_draw.c -o $(BUILD)/lit_draw_on.o
	$(CC) $(HOST_CFLAGS) -include $(LITREF)/rename.h -DLD_NAME=lit_draw_off -c tests/unit/lit_draw.c -o $(BUILD)/lit_draw_off.o
	$(CC) $(HOST_CFLAGS) tests/unit/test_lit.c $(BUILD)/lit_draw_on.o $(BUILD)/lit_draw_off.o $(LIB) \
	    $(LITREF)/libfixlight.a -Wl,--wrap=fxl_shade_batch,--wrap=litref_fxl_shade_batch -lcmocka -lm -o $@

TESTS += $(BUILD)/test_lit
