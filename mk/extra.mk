# mk/extra.mk: the parts outside the core library by the "extra" engineer:
#   liblux_shapes.a  procedural shapes with analytic normals       extra/shapes/
#   liblux_color.a   colour models, CVD simulation, presets        extra/color/, include/lux/color.h
#   liblux_gl.a      classic GL 1.x names over a current context   extra/gl/, include/lux/gl.h
#   lux-demo         the built-in lit scene (`make demo` writes demo.png)
#   classic_gl       examples/classic_gl.c (`make classic-gl` writes classic_gl.png)
# Tests: test-shapes (no liblux needed), test-shapes-lux, test-color, test-glheader.

EXTRA_SHAPES_LIB := $(BUILD)/liblux_shapes.a
EXTRA_COLOR_LIB  := $(BUILD)/liblux_color.a
EXTRA_GL_LIB     := $(BUILD)/liblux_gl.a
EXTRA_PNG_LIB    := $(BUILD)/liblux_png.a
EXTRA_PNG_LIBS   = $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng)
EXTRA_CMOCKA     = $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)

EXTRA_SHAPES_OBJ := $(BUILD)/extra/shapes/lux_shapes.o $(BUILD)/extra/shapes/lux_shapes_lux.o
EXTRA_COLOR_OBJ  := $(BUILD)/extra/color/lux_color.o $(BUILD)/extra/color/lux_color_lux.o
EXTRA_GL_OBJ     := $(BUILD)/extra/gl/lux_gl.o
EXTRA_OBJ := $(EXTRA_SHAPES_OBJ) $(EXTRA_COLOR_OBJ) $(EXTRA_GL_OBJ)

$(EXTRA_SHAPES_OBJ): extra/shapes/lux_shapes.h
$(EXTRA_COLOR_OBJ): include/lux/color.h extra/color/lux_color_tmpl.h
$(EXTRA_GL_OBJ): include/lux/gl.h
$(EXTRA_OBJ): $(BUILD)/%.o: %.c include/lux/lux.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) -c $< -o $@

$(EXTRA_SHAPES_LIB): $(EXTRA_SHAPES_OBJ)
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(EXTRA_COLOR_LIB): $(EXTRA_COLOR_OBJ)
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(EXTRA_GL_LIB): $(EXTRA_GL_OBJ)
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

# ---- the demo and the example -------------------------------------------------------------------
# Programs: libraries in dependency order, the PNG writer before liblux (it calls into it).
$(BUILD)/examples/demo.o $(BUILD)/examples/classic_gl.o: $(BUILD)/examples/%.o: examples/%.c \
		include/lux/lux.h include/lux/png.h include/lux/color.h include/lux/gl.h \
		extra/shapes/lux_shapes.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) -c $< -o $@

$(BUILD)/bin/lux-demo: $(BUILD)/examples/demo.o $(EXTRA_SHAPES_LIB) $(EXTRA_COLOR_LIB) \
		$(EXTRA_PNG_LIB) $(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) -o $@ $^ $(EXTRA_PNG_LIBS) $(LIBM)

$(BUILD)/examples/classic_gl: $(BUILD)/examples/classic_gl.o $(EXTRA_GL_LIB) $(EXTRA_PNG_LIB) $(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) -o $@ $^ $(EXTRA_PNG_LIBS) $(LIBM)

TOOLS += $(BUILD)/bin/lux-demo

# `make demo`: install what is missing (as root; only what the demo needs: a C compiler and
# libpng), build, and render demo.png in the top folder.
demo:
	$(Q)sh tools/install-deps --demo
	$(Q)$(MAKE) --no-print-directory $(BUILD)/bin/lux-demo
	$(Q)$(BUILD)/bin/lux-demo -o demo.png

# `make classic-gl`: the GL 1.x example, rendering classic_gl.png in the top folder.
classic-gl: $(BUILD)/examples/classic_gl
	$(Q)$(BUILD)/examples/classic_gl -o classic_gl.png

.PHONY: demo classic-gl

# ---- tests ---------------------------------------------------------------------------------------
$(BUILD)/tests/test_shapes: tests/test_shapes.c $(EXTRA_SHAPES_LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) $< -o $@ $(EXTRA_SHAPES_LIB) $(EXTRA_CMOCKA) $(LIBM)

test-shapes: $(BUILD)/tests/test_shapes
	$(Q)$(BUILD)/tests/test_shapes

# lux_shape_sink_lux against the core (links liblux)
$(BUILD)/tests/test_shapes_lux: tests/test_shapes_lux.c $(EXTRA_SHAPES_LIB) $(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) $< -o $@ $(EXTRA_SHAPES_LIB) $(LIB) $(EXTRA_CMOCKA) $(LIBM)

test-shapes-lux: $(BUILD)/tests/test_shapes_lux
	$(Q)$(BUILD)/tests/test_shapes_lux

$(BUILD)/tests/test_color: tests/test_color.c $(EXTRA_COLOR_LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) $< -o $@ $(EXTRA_COLOR_LIB) $(EXTRA_CMOCKA) $(LIBM)

test-color: $(BUILD)/tests/test_color
	$(Q)$(BUILD)/tests/test_color

$(BUILD)/tests/test_glheader: tests/test_glheader.c $(EXTRA_GL_LIB) $(LIB) include/lux/gl.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) $< -o $@ $(EXTRA_GL_LIB) $(LIB) $(EXTRA_CMOCKA) $(LIBM)

# The unit test, then the example must run and write its PNG, and the demo likewise.
test-glheader: $(BUILD)/tests/test_glheader $(BUILD)/examples/classic_gl $(BUILD)/bin/lux-demo
	$(Q)$(BUILD)/tests/test_glheader
	$(Q)rm -f $(BUILD)/tests/classic_gl.png $(BUILD)/tests/demo.png
	$(Q)$(BUILD)/examples/classic_gl -o $(BUILD)/tests/classic_gl.png >/dev/null
	$(Q)test -s $(BUILD)/tests/classic_gl.png
	$(Q)$(BUILD)/bin/lux-demo -o $(BUILD)/tests/demo.png >/dev/null
	$(Q)test -s $(BUILD)/tests/demo.png
	$(Q)! $(BUILD)/bin/lux-demo -x 2>/dev/null

TESTS += test-shapes test-shapes-lux test-color test-glheader
