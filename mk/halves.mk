# mk/halves.mk: the Cortex-M0 formulations (LUX__MUL_HALVES: products from 16-bit halves, the
# perspective reciprocal by Newton steps, 32-bit edge functions for small boxes, ...; NATIVE64=0:
# the raster's paths for cores without 64-bit arithmetic, such as the small triangles' scan that
# stops at the end of the covered run; LUX__LAZY_LIGHTING=1: a microcontroller's lighting on
# demand) give the bytes of the host's plain 64-bit arithmetic and eager lighting. test-cross
# compares the firmware's one frame with the host's; this renders every conformance and benchmark
# scene, float and fixed, RGBA8888 and RGB565, with lux-render built as usual and built with those
# (into $(BUILD)/halves), and fails unless every checksum is equal; and runs HALVES_TESTS in that
# build.
HALVES_BUILD := $(BUILD)/halves
# (lux-render named by path: mk/render.mk, which names RENDER_BIN, is read after this file)
# the core tests run in that build too: culling ahead's bound (test_ahead), and the raster, band and
# format tests, whose RGB565 spans there take the 32-bit cores' halfword loop (test_raster's
# test_rgb565_spans compares it with the byte-store loop)
HALVES_TESTS = test_ahead test_raster test_bands test_formats
HALVES_SCENES = $(sort $(wildcard tests/conformance/*.scene)) $(sort $(wildcard bench/scenes/*.scene))

TESTS += test-halves

test-halves: $(BUILD)/bin/lux-render
	$(Q)$(MAKE) --no-print-directory BUILD=$(HALVES_BUILD) CFLAGS="$(CFLAGS) -DLUX__MUL_HALVES=1 -DLUX_NO_SIMD -DNATIVE64=0 -DLUX__LAZY_LIGHTING=1 -DLUX__PART_MIN=256" \
	  $(HALVES_BUILD)/bin/lux-render $(addprefix $(HALVES_BUILD)/tests/core/,$(HALVES_TESTS))
	$(Q)for t in $(HALVES_TESTS); do $(HALVES_BUILD)/tests/core/$$t >$(HALVES_BUILD)/$$t.log 2>&1 || { cat $(HALVES_BUILD)/$$t.log; exit 1; }; done
	$(Q)n=0; for s in $(HALVES_SCENES); do for opt in "" --fixed; do for fmt in rgba8888 rgb565; do \
	  a=$$($(BUILD)/bin/lux-render $$s --bench 1 --threads 1 --format $$fmt $$opt | sed -n 's/^checksum: //p'); \
	  b=$$($(HALVES_BUILD)/bin/lux-render $$s --bench 1 --threads 1 --format $$fmt $$opt | sed -n 's/^checksum: //p'); \
	  if [ -z "$$a" ] || [ "$$a" != "$$b" ]; then \
	    echo "test-halves: FAILED: $$s $$opt --format $$fmt: '$$a' as usual, '$$b' with the halves" >&2; exit 1; fi; \
	  n=$$((n + 1)); done; done; done; \
	echo "test-halves: $$n renders byte-identical with the Cortex-M0 arithmetic on the host"

.PHONY: test-halves
