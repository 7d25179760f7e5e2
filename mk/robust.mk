# mk/robust.mk: robustness (issue 9): hostile input, sanitizers, valgrind, fuzzing.
#   make test-robust        cmocka tests of extreme geometry, API misuse and threads (tests/robust/)
#   make test-robust-files  every assimp OBJ model and malformed scene scripts through lux-render
#   make test-fuzz-replay   the fuzzers' regression inputs and seed corpora replayed by a plain build
#                           (any compiler: no libFuzzer needed)
#   make test-sanitize      the core rebuilt with clang -fsanitize=address,undefined into
#                           $(BUILD)/san, then test-robust, test-core, test-robust-files and the
#                           fuzz replays under it (any report fails)
#   make test-valgrind      lux-render under valgrind memcheck on example and conformance scenes
#   make test-fuzz          the libFuzzer targets (clang) on their regressions, then each for
#                           FUZZ_CI_SECONDS (20 s each, 60 s in all); then fuzz_raster and
#                           fuzz_scene so again in the Cortex-M0 build (FUZZ_M0=1, 40 s)
#   make fuzz FUZZ_SECONDS=600   a longer run of each fuzzer (corpus kept in $(BUILD)/fuzz/corpus);
#                           FUZZ_RECOVER=1 lists every undefined-behaviour site instead of stopping
#   make sanitize-survey    every distinct undefined-behaviour site the tests and regressions reach
# A crash found by a fuzzer is left in $(BUILD)/fuzz/artifacts/TARGET/; copy it to
# tests/fuzz/regressions/TARGET/ (a file named after what it found) and fix the bug.

ROBUST_CC_CLANG ?= clang
ROBUST_CXX_CLANG ?= clang++
ROBUST_CMOCKA_CFLAGS := $(shell pkg-config --cflags cmocka 2>/dev/null)
ROBUST_CMOCKA_LIBS   := $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)
ROBUST_OBJ_LIBS      := $(shell pkg-config --libs tinyobjloader 2>/dev/null || echo -ltinyobjloader)
ROBUST_CFLAGS = $(TOOL_CFLAGS) -Itests/robust $(ROBUST_CMOCKA_CFLAGS)

ROBUST_SRC := $(sort $(wildcard tests/robust/test_*.c))
ROBUST_BIN := $(patsubst tests/robust/%.c,$(BUILD)/tests/robust/%,$(ROBUST_SRC))
ROBUST_TMP := $(BUILD)/tests/robust-tmp

TESTS += test-robust test-robust-files test-fuzz-replay
CHECKS += test-sanitize test-valgrind test-fuzz

$(BUILD)/tests/robust/%: tests/robust/%.c tests/robust/rb.c tests/robust/rb.h include/lux/lux.h $(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(ROBUST_CFLAGS) -o $@ $< tests/robust/rb.c $(LIB) $(ROBUST_CMOCKA_LIBS) -pthread $(LIBM)

# Large frames (tests/robust/test_large.c) also run on extra/threads' pthreads pool.
$(BUILD)/tests/robust/test_large: tests/robust/test_large.c tests/robust/rb.c tests/robust/rb.h include/lux/lux.h \
		include/lux/threads.h $(RENDER_THREADS_LIB) $(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(ROBUST_CFLAGS) -o $@ $< tests/robust/rb.c $(RENDER_THREADS_LIB) $(LIB) $(ROBUST_CMOCKA_LIBS) -pthread $(LIBM)

# Run every binary even after a failure, then fail if any failed.
test-robust: $(ROBUST_BIN)
	$(Q)failed=""; for t in $(ROBUST_BIN); do \
	  ./$$t || failed="$$failed $$(basename $$t)"; \
	done; \
	if [ -n "$$failed" ]; then echo "test-robust: FAILED:$$failed" >&2; exit 1; fi; \
	echo "test-robust: all robustness tests passed"

# The renderer on hostile files (tests/robust/test_files.sh). LUX_RENDER may name another build.
LUX_RENDER_BIN ?= $(BUILD)/bin/lux-render
test-robust-files: $(LUX_RENDER_BIN)
	@rm -rf $(ROBUST_TMP) && mkdir -p $(ROBUST_TMP)
	$(Q)LUX_RENDER=$(LUX_RENDER_BIN) LUX_TEST_TMPDIR=$(ROBUST_TMP) sh tests/robust/test_files.sh

# ---- fuzz targets: one source each, built two ways ----------------------------------------------
#   $(BUILD)/tests/fuzz/NAME-replay   plain build (CC, CFLAGS) with tests/fuzz/replay_main.c: runs
#                                     the target on each file named (or each file of each folder)
#   $(BUILD)/tests/fuzz/NAME-fuzzer   libFuzzer build, made by the inner make of test-fuzz
FUZZ_TARGETS := fuzz_raster fuzz_scene fuzz_obj
FUZZ_DIR := tests/fuzz
FUZZ_EXTRA_LIBS := $(BUILD)/liblux_scene.a $(BUILD)/liblux_obj.a $(BUILD)/liblux_shapes.a
ROBUST_RB_OBJ := $(BUILD)/tests/robust/rb.o
FUZZ_DEPS_fuzz_raster := $(ROBUST_RB_OBJ) $(LIB)
FUZZ_DEPS_fuzz_scene := $(ROBUST_RB_OBJ) $(FUZZ_EXTRA_LIBS) $(LIB)
FUZZ_DEPS_fuzz_obj := $(ROBUST_RB_OBJ) $(BUILD)/liblux_obj.a $(LIB)
FUZZ_SYS_fuzz_raster := $(LIBM)
FUZZ_SYS_fuzz_scene := $(ROBUST_OBJ_LIBS) -lstdc++ $(LIBM)
FUZZ_SYS_fuzz_obj := $(ROBUST_OBJ_LIBS) -lstdc++ $(LIBM)
# the C++ OBJ loader inside: link with the C++ driver (its sanitizer runtime)
FUZZ_LD_fuzz_raster = $(CC)
FUZZ_LD_fuzz_scene = $(CXX)
FUZZ_LD_fuzz_obj = $(CXX)
FUZZ_CFLAGS = $(TOOL_CFLAGS) -Itests/robust

$(ROBUST_RB_OBJ): tests/robust/rb.c tests/robust/rb.h include/lux/lux.h
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(ROBUST_CFLAGS) -c $< -o $@

define FUZZ_template
$(BUILD)/tests/fuzz/$(1)-replay: $(FUZZ_DIR)/$(1).c $(FUZZ_DIR)/replay_main.c $(FUZZ_DIR)/fuzz.h $$(FUZZ_DEPS_$(1))
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC      $$@")
	$$(Q)$$(CC) $$(FUZZ_CFLAGS) -c $(FUZZ_DIR)/$(1).c -o $$@.o
	$$(Q)$$(CC) $$(FUZZ_CFLAGS) -c $(FUZZ_DIR)/replay_main.c -o $$@-main.o
	$$(Q)$$(FUZZ_LD_$(1)) $$(CFLAGS) -o $$@ $$@.o $$@-main.o $$(filter %.o %.a,$$(FUZZ_DEPS_$(1))) $$(FUZZ_SYS_$(1))

$(BUILD)/tests/fuzz/$(1)-fuzzer: $(FUZZ_DIR)/$(1).c $(FUZZ_DIR)/fuzz.h $$(FUZZ_DEPS_$(1))
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC      $$@")
	$$(Q)$$(CC) $$(FUZZ_CFLAGS) -c $(FUZZ_DIR)/$(1).c -o $$@.o
	$$(Q)$$(FUZZ_LD_$(1)) $$(CFLAGS) -fsanitize=fuzzer -o $$@ $$@.o $$(filter %.o %.a,$$(FUZZ_DEPS_$(1))) $$(FUZZ_SYS_$(1))
endef
$(foreach t,$(FUZZ_TARGETS),$(eval $(call FUZZ_template,$(t))))

FUZZ_REPLAY_BIN := $(foreach t,$(FUZZ_TARGETS),$(BUILD)/tests/fuzz/$(t)-replay)

# Each target on its regression inputs and its seed corpus.
test-fuzz-replay: $(FUZZ_REPLAY_BIN)
	$(Q)failed=""; for t in $(FUZZ_TARGETS); do \
	  $(BUILD)/tests/fuzz/$$t-replay $(FUZZ_DIR)/regressions/$$t $(FUZZ_DIR)/corpus/$$t \
	    || failed="$$failed $$t"; \
	done; \
	if [ -n "$$failed" ]; then echo "test-fuzz-replay: FAILED:$$failed" >&2; exit 1; fi; \
	echo "test-fuzz-replay: every regression input and seed replayed cleanly"

# ---- sanitizers ---------------------------------------------------------------------------------
SAN_BUILD := $(BUILD)/san
SAN_FLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
# C++ (the OBJ loader) is linked into C programs by the C driver here, which does not bring UBSan's
# C++ runtime: leave out the one check that needs it (vptr; the loader has no virtual classes)
SAN_CXXFLAGS := $(SAN_FLAGS) -fno-sanitize=vptr
SAN_ENV := ASAN_OPTIONS=detect_leaks=1:exitcode=86:strict_string_checks=1:detect_stack_use_after_return=1 \
        UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=86
# test-core only if the core tests' fragment is there
SAN_TESTS := test-robust test-robust-files test-fuzz-replay $(if $(wildcard mk/coretests.mk),test-core) \
        $(if $(wildcard mk/render.mk),test-render) $(if $(wildcard mk/png.mk),test-png test-imgdiff) \
        $(if $(wildcard mk/extra.mk),test-shapes test-shapes-lux test-color test-glheader) \
        $(if $(wildcard mk/gallery.mk),test-gallery) $(if $(wildcard mk/display.mk),test-display-bands)

# The sub-make builds everything (core included) again into $(SAN_BUILD); CFLAGS reaches every
# compile and link line of the fragments used, so no separate LDFLAGS is needed.
test-sanitize:
	$(Q)$(SAN_ENV) $(MAKE) -k --no-print-directory BUILD=$(SAN_BUILD) CC=$(ROBUST_CC_CLANG) \
	  CXX=$(ROBUST_CXX_CLANG) CFLAGS='$(SAN_FLAGS)' CXXFLAGS='$(SAN_CXXFLAGS)' RENDER_SKIP_INSTALL=1 $(SAN_TESTS)
	@echo "test-sanitize: $(SAN_TESTS) clean under ASan and UBSan"

# The same with UndefinedBehaviorSanitizer reporting and going on: one run lists every distinct
# undefined-behaviour site the tests and the regression inputs reach, with its function
# ($(BUILD)/survey/ub-sites.txt), instead of stopping at the first. For fixing, not for CI.
SURVEY_BUILD := $(BUILD)/survey
SURVEY_FLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fsanitize-recover=undefined
sanitize-survey:
	$(Q)$(MAKE) -k --no-print-directory BUILD=$(SURVEY_BUILD) CC=$(ROBUST_CC_CLANG) CXX=$(ROBUST_CXX_CLANG) \
	  CFLAGS='$(SURVEY_FLAGS)' CXXFLAGS='$(SURVEY_FLAGS) -fno-sanitize=vptr' \
	  $(patsubst $(BUILD)/%,$(SURVEY_BUILD)/%,$(ROBUST_BIN) $(FUZZ_REPLAY_BIN)) \
	  $(if $(wildcard mk/coretests.mk),$(patsubst $(BUILD)/%,$(SURVEY_BUILD)/%,$(CORETEST_BIN)))
	$(Q)log=$(SURVEY_BUILD)/ub.log; : >$$log; \
	for t in $(patsubst $(BUILD)/%,$(SURVEY_BUILD)/%,$(ROBUST_BIN)) \
	    $(if $(wildcard mk/coretests.mk),$(patsubst $(BUILD)/%,$(SURVEY_BUILD)/%,$(CORETEST_BIN))); do \
	  UBSAN_OPTIONS=print_stacktrace=1 ASAN_OPTIONS=detect_leaks=0 ./$$t >>$$log 2>&1; \
	done; \
	for t in $(FUZZ_TARGETS); do \
	  for f in $(FUZZ_DIR)/regressions/$$t/* $(FUZZ_DIR)/corpus/$$t/*; do \
	    [ -f "$$f" ] || continue; \
	    UBSAN_OPTIONS=print_stacktrace=1 ASAN_OPTIONS=detect_leaks=0 LUX_FUZZ_LENIENT=1 \
	      $(SURVEY_BUILD)/tests/fuzz/$$t-replay "$$f" >>$$log 2>&1; \
	  done; \
	done; \
	awk '/runtime error:/ { site = $$1; msg = $$0; sub(/^[^ ]* runtime error: /, "", msg); getline; \
	  fn = $$4; if (!(site in seen)) { seen[site] = 1; printf "%s\t%s\t%s\n", site, fn, msg } }' $$log \
	  | sort -t: -k1,1 -k2,2n >$(SURVEY_BUILD)/ub-sites.txt; \
	grep -h 'ERROR: AddressSanitizer' $$log | sort | uniq -c >$(SURVEY_BUILD)/asan.txt; \
	echo "sanitize-survey: $$(wc -l <$(SURVEY_BUILD)/ub-sites.txt) undefined-behaviour sites in $(SURVEY_BUILD)/ub-sites.txt," \
	  "$$(wc -l <$(SURVEY_BUILD)/asan.txt) AddressSanitizer reports in $(SURVEY_BUILD)/asan.txt"

# ---- valgrind -----------------------------------------------------------------------------------
VALGRIND ?= valgrind
VALGRIND_FLAGS := --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect \
        --show-leak-kinds=definite,indirect --track-origins=yes --quiet
VALGRIND_SCENES = $(wildcard examples/scenes/*.scene) \
        $(wildcard tests/conformance/03-*.scene tests/conformance/08-*.scene \
        tests/conformance/15-*.scene tests/conformance/35-*.scene tests/conformance/39-*.scene)
VALGRIND_TMP := $(BUILD)/tests/valgrind-tmp

# Each scene at a small size, float then fixed in bands on two threads; then an error path.
test-valgrind: $(LUX_RENDER_BIN)
	@rm -rf $(VALGRIND_TMP) && mkdir -p $(VALGRIND_TMP)
	$(Q)failed=""; for s in $(VALGRIND_SCENES); do \
	  n=$$(basename $$s .scene); \
	  for opts in "--threads 1" "--fixed --band 7 --threads 2 --format rgb565"; do \
	    $(VALGRIND) $(VALGRIND_FLAGS) $(LUX_RENDER_BIN) $$s -o $(VALGRIND_TMP)/$$n.png --size 48x36 $$opts \
	      >$(VALGRIND_TMP)/$$n.log 2>&1 || { cat $(VALGRIND_TMP)/$$n.log; failed="$$failed $$n($$opts)"; }; \
	  done; \
	done; \
	printf 'size 8 8\nbegin triangles\nvertex 0 0 0\nbogus\n' >$(VALGRIND_TMP)/bad.scene; \
	$(VALGRIND) $(VALGRIND_FLAGS) $(LUX_RENDER_BIN) $(VALGRIND_TMP)/bad.scene -o $(VALGRIND_TMP)/bad.png \
	  >$(VALGRIND_TMP)/bad.log 2>&1; rc=$$?; \
	if [ $$rc -ne 1 ] || [ -e $(VALGRIND_TMP)/bad.png ]; then cat $(VALGRIND_TMP)/bad.log; failed="$$failed bad.scene(rc=$$rc)"; fi; \
	if [ -n "$$failed" ]; then echo "test-valgrind: FAILED:$$failed" >&2; exit 1; fi; \
	echo "test-valgrind: $(words $(VALGRIND_SCENES)) scenes x 2 modes and an error path clean under memcheck"

# ---- libFuzzer ----------------------------------------------------------------------------------
# FUZZ_RECOVER=1: a separate build where UndefinedBehaviorSanitizer reports and goes on (each source
# location once), so that one run lists every undefined-behaviour site it reaches
# ($(BUILD)/fuzz-recover/TARGET-ub.txt) instead of stopping at the first.
# FUZZ_M0=1: the core built with the Cortex-M0 formulations, as test-halves builds it (the raster's
# 32-bit paths, products from halves, lazy lighting and culling ahead, the borrowed vertex cache's
# lazy path), which a host build never takes; test-fuzz runs fuzz_raster and fuzz_scene so too.
FUZZ_M0_DEFS := -DLUX__MUL_HALVES=1 -DNATIVE64=0 -DLUX__LAZY_LIGHTING=1 -DLUX_NO_SIMD
FUZZ_BUILD := $(BUILD)/fuzz$(if $(FUZZ_RECOVER),-recover)$(if $(FUZZ_M0),-m0)
FUZZ_FLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined \
        $(if $(FUZZ_RECOVER),-fsanitize-recover=undefined,-fno-sanitize-recover=all) $(if $(FUZZ_M0),$(FUZZ_M0_DEFS))
FUZZ_CI_SECONDS ?= 20
FUZZ_SECONDS ?= 600
FUZZ_JOBS ?= 1
FUZZ_OPTS := -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
FUZZ_BIN := $(foreach t,$(FUZZ_TARGETS),$(FUZZ_BUILD)/tests/fuzz/$(t)-fuzzer)

fuzz-build:
	$(Q)$(MAKE) --no-print-directory BUILD=$(FUZZ_BUILD) CC=$(ROBUST_CC_CLANG) CXX=$(ROBUST_CXX_CLANG) \
	  CFLAGS='$(FUZZ_FLAGS)' CXXFLAGS='$(FUZZ_FLAGS)' $(FUZZ_BIN)

# $(1) = seconds per target. Regressions first (libFuzzer runs the files it is given), then a
# fresh run from a copy of the seed corpus plus what earlier runs found.
define FUZZ_RUN
	$(Q)failed=""; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t $(FUZZ_BUILD)/artifacts/$$t; \
	  cp $(FUZZ_DIR)/corpus/$$t/* $(FUZZ_BUILD)/corpus/$$t/ 2>/dev/null; \
	  regs=$$(ls $(FUZZ_DIR)/regressions/$$t/* 2>/dev/null); \
	  if [ -n "$$regs" ]; then \
	    $(FUZZ_BUILD)/tests/fuzz/$$t-fuzzer $(FUZZ_OPTS) $$regs >$(FUZZ_BUILD)/$$t-regressions.log 2>&1 \
	      || { tail -50 $(FUZZ_BUILD)/$$t-regressions.log; failed="$$failed $$t(regressions)"; continue; }; \
	  fi; \
	  echo "  FUZZ    $$t for $(1) s"; \
	  $(FUZZ_BUILD)/tests/fuzz/$$t-fuzzer $(FUZZ_OPTS) -max_total_time=$(1) \
	    -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$t/ $(FUZZ_BUILD)/corpus/$$t \
	    >$(FUZZ_BUILD)/$$t.log 2>&1 || { tail -60 $(FUZZ_BUILD)/$$t.log; failed="$$failed $$t"; continue; }; \
	  grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb)|^#[0-9]+ *DONE' $(FUZZ_BUILD)/$$t.log | tr '\n' ' '; echo; \
	  $(if $(FUZZ_RECOVER),grep 'runtime error' $(FUZZ_BUILD)/$$t.log | sort -u >$(FUZZ_BUILD)/$$t-ub.txt; \
	    echo "  $$(wc -l <$(FUZZ_BUILD)/$$t-ub.txt) undefined-behaviour sites: $(FUZZ_BUILD)/$$t-ub.txt";) \
	done; \
	if [ -n "$$failed" ]; then echo "fuzz: FAILED:$$failed (inputs in $(FUZZ_BUILD)/artifacts/)" >&2; exit 1; fi
endef

test-fuzz: fuzz-build
	$(call FUZZ_RUN,$(FUZZ_CI_SECONDS))
	@echo "test-fuzz: $(FUZZ_TARGETS) ran $(FUZZ_CI_SECONDS) s each without a crash"
	$(Q)$(if $(FUZZ_M0),,$(MAKE) --no-print-directory FUZZ_M0=1 FUZZ_TARGETS="fuzz_raster fuzz_scene" test-fuzz)

fuzz: fuzz-build
	$(call FUZZ_RUN,$(FUZZ_SECONDS))

.PHONY: fuzz fuzz-build test-robust-files test-fuzz-replay sanitize-survey
