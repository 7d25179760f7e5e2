# mk/simd.mk: the vectorised spans (lib/raster/span_simd.c, issue 7) give the bytes of the scalar
# loop. tests/core/test_span_simd.c checks the span function against a model; this renders every
# conformance and benchmark scene, float and fixed, 1 and 2 threads, with lux-render built as usual
# and built with -DLUX_NO_SIMD (into $(BUILD)/nosimd), and fails unless every checksum is equal.
SIMD_OFF_BUILD := $(BUILD)/nosimd
SIMD_SCENES = $(sort $(wildcard tests/conformance/*.scene)) $(sort $(wildcard bench/scenes/*.scene))

TESTS += test-simd

test-simd: $(RENDER_BIN)
	$(Q)$(MAKE) --no-print-directory BUILD=$(SIMD_OFF_BUILD) CFLAGS="$(CFLAGS) -DLUX_NO_SIMD" \
	  $(SIMD_OFF_BUILD)/bin/lux-render
	$(Q)n=0; for s in $(SIMD_SCENES); do for opt in "" --fixed; do for t in 1 2; do \
	  a=$$($(RENDER_BIN) $$s --bench 1 --threads $$t $$opt | sed -n 's/^checksum: //p'); \
	  b=$$($(SIMD_OFF_BUILD)/bin/lux-render $$s --bench 1 --threads $$t $$opt | sed -n 's/^checksum: //p'); \
	  if [ -z "$$a" ] || [ "$$a" != "$$b" ]; then \
	    echo "test-simd: FAILED: $$s $$opt --threads $$t: '$$a' with SIMD, '$$b' without" >&2; exit 1; fi; \
	  n=$$((n + 1)); done; done; done; \
	echo "test-simd: $$n renders byte-identical with and without the vectorised spans"

.PHONY: test-simd
