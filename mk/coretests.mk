# Core unit tests (cmocka): tests/core/test_*.c, each linked with tests/core/util.c and the core
# library. `make test-core` builds and runs every one; it fails if any test of any binary fails.
CORETEST_SRC  := $(sort $(wildcard tests/core/test_*.c))
CORETEST_BIN  := $(patsubst tests/core/%.c,$(BUILD)/tests/core/%,$(CORETEST_SRC))
CORETEST_UTIL := tests/core/util.c
CORETEST_LIBS := $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka) $(LIBM)
CORETEST_CFLAGS := $(WARN) -Iinclude -Ilib -Itests/core $(shell pkg-config --cflags cmocka 2>/dev/null) $(CFLAGS)

TESTS += test-core

$(BUILD)/tests/core/%: tests/core/%.c $(CORETEST_UTIL) tests/core/util.h tests/core/splitmix.h include/lux/lux.h $(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(CORETEST_CFLAGS) -o $@ $< $(CORETEST_UTIL) $(LIB) $(CORETEST_LIBS)

# Run every binary even after a failure, then fail if any failed.
test-core: $(CORETEST_BIN)
	$(Q)failed=""; for t in $(CORETEST_BIN); do \
	  $$t || failed="$$failed $$(basename $$t)"; \
	done; \
	if [ -n "$$failed" ]; then echo "test-core: FAILED:$$failed" >&2; exit 1; fi; \
	echo "test-core: all core tests passed"

# The core built with one pixel format (LUX_FORMATS=0x08, RGB565: <lux/lux.h>), as a firmware for
# one display builds it: lux_init refuses the others (tests/subset/test_formats_subset.c).
SUBSET_OBJ := $(patsubst %.c,$(BUILD)/host-rgb565/%.o,$(CORE_SRC))
$(BUILD)/host-rgb565/lib/%.o: lib/%.c $(wildcard lib/*.h lib/*/*.h lib/*/*.inc include/lux/*.h)
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(LUX_CFLAGS) -DLUX_FORMATS=0x08 -c $< -o $@
$(BUILD)/host-rgb565/liblux.a: $(SUBSET_OBJ)
	$(Q)rm -f $@ && $(AR) rcs $@ $^
$(BUILD)/tests/test_formats_subset: tests/subset/test_formats_subset.c $(BUILD)/host-rgb565/liblux.a
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(CORETEST_CFLAGS) -DLUX_FORMATS=0x08 -o $@ $< $(BUILD)/host-rgb565/liblux.a $(CORETEST_LIBS)
test-formats-subset: $(BUILD)/tests/test_formats_subset
	$(Q)$< && echo "test-formats-subset: a core built with LUX_FORMATS=0x08 refuses every other format"
TESTS += test-formats-subset
