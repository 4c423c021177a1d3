# A copy of the library for a test to link beside the library as built,
# so that one test binary runs both (tests/unit/tri_draw.h): the copy is
# built with other options or sources, and every external symbol renamed
# by a forced-include header (fxli_raster_triangle ->
# <prefix>fxli_raster_triangle). The names come from nm of the host
# library, so a new library function needs no change here.
#   $(call libcopy_rules,DIR,PREFIX,CFLAGS,SOURCES,EXTRA_OBJECTS)
# makes DIR/rename.h, DIR/libfixlight.a (SOURCES, src/*.c, compiled with
# LIB_CFLAGS CFLAGS, and EXTRA_OBJECTS) and DIR/tri_draw_copy.o
# (tests/unit/tri_draw.c as tri_draw_copy, with the same CFLAGS and
# renaming); use it with $(eval). $(BUILD)/tri_draw_lib.o is tri_draw.c
# for the library as built.
ifndef LIBCOPY_MK
LIBCOPY_MK := 1

define libcopy_rules
$(1)/rename.h: $(LIB)
	@mkdir -p $$(@D)
	nm -g --defined-only $(LIB) | awk 'NF == 3 && $$$$3 ~ /^fxli?_[A-Za-z0-9_]*$$$$/ { print "#define " $$$$3 " $(2)" $$$$3 }' | sort -u >$$@.tmp
	mv $$@.tmp $$@
$(1)/%.o: src/%.c $(1)/rename.h $(LIB_HDR)
	@mkdir -p $$(@D)
	$(CC) $(LIB_CFLAGS) $(3) -include $(1)/rename.h -c $$< -o $$@
$(1)/libfixlight.a: $(patsubst src/%.c,$(1)/%.o,$(4)) $(5)
	rm -f $$@
	$(AR) rcs $$@ $$^
$(1)/tri_draw_copy.o: tests/unit/tri_draw.c tests/unit/tri_draw.h $(1)/rename.h $(LIB_HDR)
	$(CC) $(HOST_CFLAGS) $(3) -include $(1)/rename.h -DTRI_DRAW_NAME=tri_draw_copy -c $$< -o $$@
endef

$(BUILD)/tri_draw_lib.o: tests/unit/tri_draw.c tests/unit/tri_draw.h $(LIB_HDR) | $(BUILD)/lib
	$(CC) $(HOST_CFLAGS) -DTRI_DRAW_NAME=tri_draw_lib -c $< -o $@

endif
