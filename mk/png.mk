# PNG component (extra/png, include/lux/png.h) and the image tools built on it:
#   build/liblux_png.a     lux_png_write, lux_png_write_rgba8, lux_png_read_rgba8 (needs libpng)
#   build/bin/lux-imgdiff  compare two PNGs (tools/imgdiff_lib.c holds the comparison)
#   build/bin/lux-contact  contact sheet: labelled rows of images
#   make test-png test-imgdiff
# Programs using liblux_png.a link it before liblux.a (it calls lux_format_to_rgba8) and add
# $(PNG_LIBS).
PNG_CFLAGS  := $(shell pkg-config --cflags libpng 2>/dev/null)
PNG_LIBS    := $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng)
PNG_CMOCKA_CFLAGS := $(shell pkg-config --cflags cmocka 2>/dev/null)
PNG_CMOCKA_LIBS   := $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)

PNG_LIB      := $(BUILD)/liblux_png.a
PNG_HDR      := include/lux/png.h include/lux/lux.h
PNG_TOOL_OBJ := $(BUILD)/tools/imgdiff_lib.o $(BUILD)/tools/lux-imgdiff.o $(BUILD)/tools/lux-contact.o
PNG_TEST_BIN := $(BUILD)/tests/test_png $(BUILD)/tests/test_imgdiff
# Where the tests put their temporary files (each makes its own directory and removes it).
PNG_TEST_TMP := $(BUILD)/tests/tmp

TOOLS += $(BUILD)/bin/lux-imgdiff $(BUILD)/bin/lux-contact
TESTS += test-png test-imgdiff

$(BUILD)/extra/png/lux_png.o: extra/png/lux_png.c $(PNG_HDR)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) $(PNG_CFLAGS) -c $< -o $@

$(PNG_LIB): $(BUILD)/extra/png/lux_png.o
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(PNG_TOOL_OBJ): $(BUILD)/tools/%.o: tools/%.c tools/imgdiff_lib.h $(PNG_HDR)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) -Itools -c $< -o $@

$(BUILD)/bin/lux-imgdiff $(BUILD)/bin/lux-contact: $(BUILD)/bin/%: $(BUILD)/tools/%.o \
		$(BUILD)/tools/imgdiff_lib.o $(PNG_LIB) $(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(PNG_LIBS) $(LIBM)

$(PNG_TEST_BIN): $(BUILD)/tests/%: tests/%.c tests/png_testutil.c tests/png_testutil.h \
		$(BUILD)/tools/imgdiff_lib.o $(PNG_LIB) $(LIB) tools/imgdiff_lib.h $(PNG_HDR)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) -Itools $(PNG_CFLAGS) $(PNG_CMOCKA_CFLAGS) $(LDFLAGS) -o $@ $< \
		tests/png_testutil.c $(BUILD)/tools/imgdiff_lib.o $(PNG_LIB) $(LIB) \
		$(PNG_CMOCKA_LIBS) $(PNG_LIBS) $(LIBM)

test-png: $(BUILD)/tests/test_png
	@mkdir -p $(PNG_TEST_TMP)
	$(Q)LUX_TEST_TMPDIR=$(PNG_TEST_TMP) $<

# The comparator's unit tests, then the command-line tools' exit codes and outputs.
test-imgdiff: $(BUILD)/tests/test_imgdiff $(BUILD)/bin/lux-imgdiff $(BUILD)/bin/lux-contact
	@mkdir -p $(PNG_TEST_TMP)
	$(Q)LUX_TEST_TMPDIR=$(PNG_TEST_TMP) LUX_IMGDIFF=$(BUILD)/bin/lux-imgdiff \
		LUX_CONTACT=$(BUILD)/bin/lux-contact $<
