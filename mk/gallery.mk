# mk/gallery.mk: the course's lessons as example programs and the picture gallery (issue 8):
#   build/lessons/NAME   one program per lesson, examples/lessons/NAME.c (+ lesson.c, shared)
#   make gallery         builds them and renders docs/gallery/NAME.png (docs/gallery.md shows them)
#   make test-gallery    renders every lesson into build/gallery-test/ and measures, on the pixels,
#                        the property each picture shows (tests/test_gallery.c); then the same
#                        with every lesson rendered through the fixed-point pipeline (--fixed,
#                        into build/gallery-test/fixed/)
# Lesson programs link liblux_shapes, liblux_color and liblux_png before liblux.

GALLERY_LESSONS := filters additive subtractive hsv_ramp cvd materials phong_blinn flat_gouraud \
        normals light_types negative_light emission ambient fixed_float relative
GALLERY_BIN     := $(patsubst %,$(BUILD)/lessons/%,$(GALLERY_LESSONS))
GALLERY_COMMON  := $(BUILD)/examples/lessons/lesson.o
GALLERY_HDR     := examples/lessons/lesson.h include/lux/lux.h include/lux/color.h \
        include/lux/png.h extra/shapes/lux_shapes.h
GALLERY_LIBS    := $(BUILD)/liblux_shapes.a $(BUILD)/liblux_color.a $(BUILD)/liblux_png.a $(LIB)
GALLERY_SYSLIBS  = $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng) $(LIBM)
GALLERY_CMOCKA_CFLAGS = $(shell pkg-config --cflags cmocka 2>/dev/null)
GALLERY_CMOCKA_LIBS   = $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)
GALLERY_TEST_DIR := $(BUILD)/gallery-test

$(BUILD)/examples/lessons/%.o: examples/lessons/%.c $(GALLERY_HDR)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) -c $< -o $@

$(GALLERY_BIN): $(BUILD)/lessons/%: $(BUILD)/examples/lessons/%.o $(GALLERY_COMMON) $(GALLERY_LIBS)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(GALLERY_SYSLIBS)

# Render every picture of the gallery into docs/gallery/.
gallery: $(GALLERY_BIN)
	@mkdir -p docs/gallery
	$(Q)for n in $(GALLERY_LESSONS); do $(BUILD)/lessons/$$n -o docs/gallery/$$n.png || exit 1; done

$(BUILD)/tests/test_gallery: tests/test_gallery.c examples/lessons/lesson.h $(BUILD)/liblux_png.a \
		$(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) -Iexamples/lessons $(GALLERY_CMOCKA_CFLAGS) $(LDFLAGS) -o $@ $< \
		$(BUILD)/liblux_png.a $(LIB) $(GALLERY_CMOCKA_LIBS) $(GALLERY_SYSLIBS)

# Every lesson must run and write its picture (and refuse a bad argument); then the pictures'
# properties are measured, in float and in fixed point.
test-gallery: $(GALLERY_BIN) $(BUILD)/tests/test_gallery
	$(Q)rm -rf $(GALLERY_TEST_DIR) && mkdir -p $(GALLERY_TEST_DIR)
	$(Q)for n in $(GALLERY_LESSONS); do \
		$(BUILD)/lessons/$$n -o $(GALLERY_TEST_DIR)/$$n.png >/dev/null || exit 1; \
		if $(BUILD)/lessons/$$n -x 2>/dev/null; then echo "$$n accepted -x"; exit 1; fi; \
	done
	$(Q)LUX_GALLERY_DIR=$(GALLERY_TEST_DIR) $(BUILD)/tests/test_gallery
	$(Q)mkdir -p $(GALLERY_TEST_DIR)/fixed
	$(Q)for n in $(GALLERY_LESSONS); do \
		$(BUILD)/lessons/$$n --fixed -o $(GALLERY_TEST_DIR)/fixed/$$n.png >/dev/null || exit 1; \
	done
	$(Q)LUX_GALLERY_DIR=$(GALLERY_TEST_DIR)/fixed $(BUILD)/tests/test_gallery

TESTS += test-gallery
.PHONY: gallery
