# mk/conformance.mk: conformance against Mesa's fixed-function pipeline (issue 4).
#   build/bin/lux-mesa-render  the reference: a scene script played through OpenGL 1.x into OSMesa
#   build/bin/lux-png-probe    checks pixels against hand-computed values
#   make test-conformance      every tests/conformance/*.scene, lux float and fixed against Mesa
#                              softpipe and llvmpipe, thresholds enforced (part of `make test`),
#                              after tests/conformance/selftest.sh proves the harness can fail
#   make conformance           the same, and writes docs/conformance.md and docs/conformance.png
# Needs libosmesa6-dev and libglu1-mesa-dev (tools/install-deps). The tools are not in TOOLS: they
# are test tools, not installed.

CONF_MESA   := $(BUILD)/bin/lux-mesa-render
CONF_PROBE  := $(BUILD)/bin/lux-png-probe
CONF_GL_CFLAGS := $(shell pkg-config --cflags osmesa glu 2>/dev/null)
CONF_GL_LIBS   := $(shell pkg-config --libs osmesa glu 2>/dev/null || echo -lOSMesa -lGLU)
CONF_PNG_LIBS  := $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng)
CONF_OBJ_LIBS  := $(shell pkg-config --libs tinyobjloader 2>/dev/null || echo -ltinyobjloader)
# Link order: the extras before liblux.a (they call into it).
CONF_MESA_LIBS := $(BUILD)/liblux_obj.a $(BUILD)/liblux_shapes.a $(BUILD)/liblux_png.a $(LIB)

$(BUILD)/tests/conformance/%.o: tests/conformance/%.c include/lux/png.h include/lux/lux.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) -c $< -o $@

$(BUILD)/tests/reference/lux-mesa-render.o: tests/reference/lux-mesa-render.c include/lux/png.h \
		extra/obj/lux_obj.h extra/shapes/lux_shapes.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) $(CONF_GL_CFLAGS) -c $< -o $@

# Linked by the C++ compiler: the OBJ loader inside liblux_obj.a is C++.
$(CONF_MESA): $(BUILD)/tests/reference/lux-mesa-render.o $(CONF_MESA_LIBS)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CXX) $(CXXFLAGS) -o $@ $^ $(CONF_OBJ_LIBS) $(CONF_GL_LIBS) $(CONF_PNG_LIBS) $(LIBM)

$(CONF_PROBE): $(BUILD)/tests/conformance/lux-png-probe.o $(BUILD)/liblux_png.a $(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) -o $@ $^ $(CONF_PNG_LIBS) $(LIBM)

CONF_TOOLS := $(BUILD)/bin/lux-render $(CONF_MESA) $(BUILD)/bin/lux-imgdiff $(CONF_PROBE)

TESTS += test-conformance

# First the harness's own negative controls (it must be able to fail), then the suite.
test-conformance: $(CONF_TOOLS)
	$(Q)BUILD=$(BUILD) sh tests/conformance/selftest.sh
	$(Q)BUILD=$(BUILD) sh tests/conformance/run.sh --check

conformance: $(CONF_TOOLS) $(BUILD)/bin/lux-contact
	$(Q)BUILD=$(BUILD) sh tests/conformance/run.sh --report

.PHONY: conformance
