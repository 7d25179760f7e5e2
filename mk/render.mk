# mk/render.mk: the scene renderer (issue 3) and what it is built from:
#   build/liblux_obj.a      OBJ/MTL meshes through tinyobjloader (extra/obj, the only C++)
#   build/liblux_scene.a    the scene script: parse, check, replay (extra/scene)
#   build/liblux_threads.a  a pthreads lux_jobs runner (extra/threads, include/lux/threads.h)
#   build/bin/lux-render    tools/lux-render.c
#   make test-render        cmocka tests of obj, scene, threads and the tool, the assimp models,
#                           every examples/scenes file, and `make install` + pkg-config lux
# Programs using liblux_obj.a also link -ltinyobjloader and the C++ runtime (RENDER_OBJ_LIBS).

RENDER_OBJ_LIB     := $(BUILD)/liblux_obj.a
RENDER_SCENE_LIB   := $(BUILD)/liblux_scene.a
RENDER_THREADS_LIB := $(BUILD)/liblux_threads.a
RENDER_BIN         := $(BUILD)/bin/lux-render

RENDER_OBJ_LIBS := $(shell pkg-config --libs tinyobjloader 2>/dev/null || echo -ltinyobjloader) -lstdc++
RENDER_PNG_LIBS := $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng)
RENDER_CMOCKA_CFLAGS := $(shell pkg-config --cflags cmocka 2>/dev/null)
RENDER_CMOCKA_LIBS   := $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)
RENDER_CXXFLAGS := -Wall -Wextra $(if $(filter 1,$(WERROR)),-Werror) -Iinclude -Iextra $(CXXFLAGS) -fPIC

# Everything lux-render links, in link order.
RENDER_LIBS := $(RENDER_SCENE_LIB) $(RENDER_OBJ_LIB) $(BUILD)/liblux_shapes.a $(RENDER_THREADS_LIB) \
        $(BUILD)/liblux_png.a $(LIB)
RENDER_SYSLIBS = $(RENDER_OBJ_LIBS) $(RENDER_PNG_LIBS) -pthread $(LIBM)

TOOLS += $(RENDER_BIN)
TESTS += test-render

$(BUILD)/extra/obj/lux_obj.o: extra/obj/lux_obj.cc extra/obj/lux_obj.h include/lux/lux.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CXX     $<")
	$(Q)$(CXX) $(RENDER_CXXFLAGS) -c $< -o $@

$(BUILD)/extra/scene/lux_scene.o: extra/scene/lux_scene.c extra/scene/lux_scene.h \
		extra/obj/lux_obj.h extra/shapes/lux_shapes.h include/lux/lux.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) -c $< -o $@

$(BUILD)/extra/threads/lux_threads.o: extra/threads/lux_threads.c include/lux/threads.h include/lux/lux.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) -fPIC -c $< -o $@

$(BUILD)/tools/lux-render.o: tools/lux-render.c extra/scene/lux_scene.h include/lux/threads.h \
		include/lux/png.h include/lux/lux.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(TOOL_CFLAGS) -c $< -o $@

$(RENDER_OBJ_LIB): $(BUILD)/extra/obj/lux_obj.o
$(RENDER_SCENE_LIB): $(BUILD)/extra/scene/lux_scene.o
$(RENDER_THREADS_LIB): $(BUILD)/extra/threads/lux_threads.o
$(RENDER_OBJ_LIB) $(RENDER_SCENE_LIB) $(RENDER_THREADS_LIB):
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(RENDER_BIN): $(BUILD)/tools/lux-render.o $(RENDER_LIBS)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) -o $@ $^ $(RENDER_SYSLIBS)

# ---- tests ---------------------------------------------------------------------------------------
RENDER_TEST_TMP := $(BUILD)/tests/render-tmp
RENDER_TEST_CFLAGS = $(TOOL_CFLAGS) -Itests/render $(RENDER_CMOCKA_CFLAGS)
RENDER_TEST_BIN := $(BUILD)/tests/render/test_obj $(BUILD)/tests/render/test_scene \
        $(BUILD)/tests/render/test_threads $(BUILD)/tests/render/test_dual_core

$(BUILD)/tests/render/test_obj: tests/render/test_obj.c $(RENDER_OBJ_LIB) $(LIB) extra/obj/lux_obj.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(RENDER_TEST_CFLAGS) -o $@ $< $(RENDER_OBJ_LIB) $(LIB) $(RENDER_CMOCKA_LIBS) \
		$(RENDER_OBJ_LIBS) $(LIBM) -Wl,--wrap=stat

$(BUILD)/tests/render/test_scene: tests/render/test_scene.c $(RENDER_LIBS) extra/scene/lux_scene.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(RENDER_TEST_CFLAGS) -o $@ $< $(RENDER_LIBS) $(RENDER_CMOCKA_LIBS) $(RENDER_SYSLIBS)

$(BUILD)/tests/render/test_threads: tests/render/test_threads.c $(RENDER_THREADS_LIB) include/lux/threads.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(RENDER_TEST_CFLAGS) -o $@ $< $(RENDER_THREADS_LIB) $(RENDER_CMOCKA_LIBS) -pthread \
	    -Wl,--wrap=pthread_mutex_init -Wl,--wrap=pthread_cond_init

# The pool's tests again under ThreadSanitizer (its claims and counts are lock-free atomics): the
# pool built into the test itself with -fsanitize=thread, every report fatal.
RENDER_TSAN_BIN := $(BUILD)/tests/render/test_threads_tsan
$(RENDER_TSAN_BIN): tests/render/test_threads.c extra/threads/lux_threads.c include/lux/threads.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@ (tsan)")
	$(Q)$(CC) $(RENDER_TEST_CFLAGS) -O1 -fsanitize=thread -o $@ $< extra/threads/lux_threads.c \
	    $(RENDER_CMOCKA_LIBS) -pthread -Wl,--wrap=pthread_mutex_init -Wl,--wrap=pthread_cond_init

test-threads-tsan: $(RENDER_TSAN_BIN)
	$(Q)TSAN_OPTIONS="halt_on_error=1 exitcode=66" $(RENDER_TSAN_BIN) > $(BUILD)/tests/render/tsan.log 2>&1 || \
	  { cat $(BUILD)/tests/render/tsan.log >&2; echo "test-threads-tsan: FAILED" >&2; exit 1; }
	@echo "test-threads-tsan: the thread pool's tests pass under ThreadSanitizer, no report"

TESTS += test-threads-tsan
.PHONY: test-threads-tsan

# The microcontroller two-core runner, with a thread as core 1
$(BUILD)/tests/render/test_dual_core: tests/render/test_dual_core.c embedded/dual_core.c embedded/dual_core.h $(LIB)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(RENDER_TEST_CFLAGS) -Iembedded -o $@ $< embedded/dual_core.c $(LIB) $(RENDER_CMOCKA_LIBS) $(LIBM) -pthread

# Unit tests, then the command line (tests/render/test_cli.sh: options, errors, every example
# scene, every assimp model), then make install into a temporary PREFIX and a pkg-config build
# (RENDER_SKIP_INSTALL=1 leaves that out: the sanitized rebuild of test-sanitize, whose library a
# plain pkg-config build could not link).
test-render: $(RENDER_TEST_BIN) $(RENDER_BIN)
	@rm -rf $(RENDER_TEST_TMP) && mkdir -p $(RENDER_TEST_TMP)
	$(Q)failed=""; for t in $(RENDER_TEST_BIN); do \
	  LUX_TEST_TMPDIR=$(RENDER_TEST_TMP) $$t || failed="$$failed $$(basename $$t)"; \
	done; \
	LUX_RENDER=$(RENDER_BIN) LUX_TEST_TMPDIR=$(RENDER_TEST_TMP) sh tests/render/test_cli.sh \
	  || failed="$$failed test_cli.sh"; \
	if [ "$(RENDER_SKIP_INSTALL)" != 1 ]; then \
	  MAKE="$(MAKE)" LUX_TEST_TMPDIR=$(RENDER_TEST_TMP) CC="$(CC)" sh tests/render/test_install.sh \
	    || failed="$$failed test_install.sh"; \
	fi; \
	if [ -n "$$failed" ]; then echo "test-render: FAILED:$$failed" >&2; exit 1; fi; \
	echo "test-render: all render tests passed"
