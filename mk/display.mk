# examples/display_bands: the bunny at 320x240 RGB565 in 12-row bands into a simulated display
# (issue 6); its test checks the assembled display equals the full-frame render and the PNG exists.
DISPLAY_BIN := $(BUILD)/examples/display_bands
DISPLAY_LIBS := $(BUILD)/liblux_obj.a $(BUILD)/liblux_png.a $(LIB)
DISPLAY_SYSLIBS = $(shell pkg-config --libs tinyobjloader 2>/dev/null || echo -ltinyobjloader) -lstdc++ \
                  $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng) $(LIBM)

$(DISPLAY_BIN): examples/display_bands.c $(DISPLAY_LIBS)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) $< -o $@ $(DISPLAY_LIBS) $(DISPLAY_SYSLIBS)

TESTS += test-display-bands
test-display-bands: $(DISPLAY_BIN)
	$(Q)$(DISPLAY_BIN) -o $(BUILD)/display_bands.png > $(BUILD)/display_bands.log
	$(Q)grep -q "identical to the full-frame render: yes" $(BUILD)/display_bands.log
	$(Q)test -s $(BUILD)/display_bands.png
	$(Q)echo "test-display-bands: $$(grep memory: $(BUILD)/display_bands.log)"
