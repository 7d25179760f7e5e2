# Core unit tests (cmocka): tests/core/test_*.c, each linked with tests/core/util.c and the core
# library. `make test-core` builds and runs every one; it fails if any test of any binary fails.
CORETEST_SRC  := $(sort $(wildcard tests/core/test_*.c))
CORETEST_BIN  := $(patsubst tests/core/%.c,$(BUILD)/tests/core/%,$(CORETEST_SRC))
CORETEST_UTIL := tests/core/util.c
CORETEST_LIBS := $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka) $(LIBM)
CORETEST_CFLAGS := $(WARN) -Iinclude -Ilib -Itests/core $(shell pkg-config --cflags cmocka 2>/dev/null) $(CFLAGS)

TESTS += test-core

$(BUILD)/tests/core/%: tests/core/%.c $(CORETEST_UTIL) tests/core/util.h include/lux/lux.h $(LIB)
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
