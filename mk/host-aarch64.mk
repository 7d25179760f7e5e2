# mk/host-aarch64.mk: the core on a second 64-bit host architecture, AArch64 (a Raspberry Pi class
# board): built with Debian's aarch64-linux-gnu cross compiler as the host library is (-O2, the
# same warnings as errors, static), run under qemu-aarch64. Its vector spans are the 4-lane GNU
# vector code that x86-64 never runs (NEON), and its float lanes are what gcc vectorises there.
#   make test-aarch64   every core unit test (tests/core, against tests/aarch64/cmocka.h: Debian
#                       has no arm64 libcmocka for the cross toolchain), and the bunny frame
#                       (embedded/fw_scene.c) in fixed point and in float, whose checksums must
#                       equal the x86-64 host's (float too: IEEE operations, no contraction)
A64_CC     ?= aarch64-linux-gnu-gcc
A64_QEMU   ?= qemu-aarch64
A64_BUILD  := $(BUILD)/aarch64
A64_CFLAGS := $(WARN) -Werror -Iinclude -Ilib $(OPT) -static
A64_OBJ    := $(patsubst %.c,$(A64_BUILD)/%.o,$(CORE_SRC))
# (read after coretests.mk and cross.mk: their lists of tests and firmware sources)
A64_TESTS  := $(patsubst tests/core/%.c,$(A64_BUILD)/tests/%,$(CORETEST_SRC))

$(A64_BUILD)/lib/%.o: lib/%.c $(wildcard lib/*.h lib/*/*.h lib/*/*.inc include/lux/*.h)
	@mkdir -p $(dir $@)
	$(Q)$(A64_CC) $(A64_CFLAGS) -c $< -o $@
$(A64_BUILD)/lib/pipe_float.o: A64_CFLAGS += $(LUX_FP_FLAGS)
$(A64_BUILD)/liblux.a: $(A64_OBJ)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(A64_BUILD)/tests/%: tests/core/%.c $(CORETEST_UTIL) tests/core/util.h tests/core/splitmix.h tests/aarch64/cmocka.h $(A64_BUILD)/liblux.a
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@ (aarch64)")
	$(Q)$(A64_CC) $(A64_CFLAGS) -Itests/aarch64 -Itests/core -o $@ $< $(CORETEST_UTIL) $(A64_BUILD)/liblux.a -lm

# the bunny frame in fixed point, and in float (its x calls converted on entry)
$(A64_BUILD)/fw-scene-float: A64_FW_DEFS := -DFW_SCENE_NUMERIC=LUX_FLOAT
$(A64_BUILD)/fw-scene $(A64_BUILD)/fw-scene-float: embedded/fw_scene.c $(FW_HOST_SRC) embedded/fw.h embedded/fw_mesh.h \
		$(A64_BUILD)/liblux.a
	@mkdir -p $(dir $@)
	$(Q)$(A64_CC) $(A64_CFLAGS) $(A64_FW_DEFS) -Iembedded -I$(BUILD)/embedded embedded/fw_scene.c $(FW_HOST_SRC) \
	    $(A64_BUILD)/liblux.a -o $@ -lm
$(A64_BUILD)/fw-scene-float-host: embedded/fw_scene.c $(FW_HOST_SRC) embedded/fw.h embedded/fw_mesh.h $(LIB)
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(TOOL_CFLAGS) -DFW_SCENE_NUMERIC=LUX_FLOAT -Iembedded -I$(BUILD)/embedded embedded/fw_scene.c \
	    $(FW_HOST_SRC) $(LIB) -o $@ $(LIBM)

test-aarch64: $(A64_TESTS) $(A64_BUILD)/fw-scene $(BUILD)/bin/fw-scene-host $(A64_BUILD)/fw-scene-float \
		$(A64_BUILD)/fw-scene-float-host
	$(Q)failed=""; for t in $(A64_TESTS); do \
	  $(A64_QEMU) $$t > $$t.log 2>&1 || { cat $$t.log; failed="$$failed $$(basename $$t)"; }; \
	done; \
	[ -z "$$failed" ] || { echo "test-aarch64: FAILED:$$failed" >&2; exit 1; }
	$(Q)a=$$($(A64_QEMU) $(A64_BUILD)/fw-scene | sed -n 's/.*checksum=\([0-9a-f]*\).*/\1/p'); \
	  h=$$($(BUILD)/bin/fw-scene-host | sed -n 's/.*checksum=\([0-9a-f]*\).*/\1/p'); \
	  if [ -z "$$a" ] || [ "$$a" != "$$h" ]; then \
	    echo "test-aarch64: FAILED: the bunny frame's checksum '$$a' on AArch64, '$$h' on this host" >&2; exit 1; fi; \
	  fa=$$($(A64_QEMU) $(A64_BUILD)/fw-scene-float | sed -n 's/.*checksum=\([0-9a-f]*\).*/\1/p'); \
	  fh=$$($(A64_BUILD)/fw-scene-float-host | sed -n 's/.*checksum=\([0-9a-f]*\).*/\1/p'); \
	  if [ -z "$$fa" ] || [ "$$fa" != "$$fh" ] || [ "$$fa" = "$$a" ]; then \
	    echo "test-aarch64: FAILED: the float bunny frame's checksum '$$fa' on AArch64, '$$fh' on this host (fixed: $$a)" >&2; exit 1; fi; \
	  echo "test-aarch64: $(words $(A64_TESTS)) core test programs pass on AArch64 (qemu-aarch64); the bunny frame's checksums equal this host's, fixed $$a and float $$fa"

TESTS += test-aarch64
.PHONY: test-aarch64
