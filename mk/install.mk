# make install [PREFIX=/usr/local] [DESTDIR=]: the library, the public
# headers and a pkg-config file (relocatable: it finds its prefix from where
# it lies). The -DFXL_... options the library was built with (CFLAGS) go
# into fixlight.pc's Cflags, so a consumer sees the same program layout.
#   cc app.c $(pkg-config --cflags --libs fixlight)
ifeq ($(MCU),)
PREFIX  ?= /usr/local
DESTDIR ?=
FXL_VERSION := $(shell awk '/^project.fixlight VERSION/ {print $$3}' CMakeLists.txt)
.PHONY: install
install: $(LIB)
	install -d $(DESTDIR)$(PREFIX)/lib/pkgconfig $(DESTDIR)$(PREFIX)/include/fixlight
	install -m 644 $(LIB) $(DESTDIR)$(PREFIX)/lib/libfixlight.a
	install -m 644 include/fixlight/*.h $(DESTDIR)$(PREFIX)/include/fixlight/
	sed -e 's|@PROJECT_VERSION@|$(FXL_VERSION)|' \
	    -e 's|@FIXLIGHT_PC_CFLAGS@|$(if $(filter -DFXL_%,$(CFLAGS)), $(filter -DFXL_%,$(CFLAGS)))|' \
	    cmake/fixlight.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/fixlight.pc
endif
