# lux: the top-level build. `make` builds the library and tools, `make test` runs every test.
# Each part outside the core adds its own rules in mk/*.mk (one file per part, so parts never edit
# each other's rules). Conventions for those fragments:
#   TOOLS += build/bin/NAME     built by `make`
#   TESTS += test-NAME          phony targets run by `make test` (each must fail on a failure)
#   CHECKS += check-NAME        extra slow checks run by `make test` (with TESTS: in parallel under -j)
# Overridable: CC, CXX, CFLAGS, CXXFLAGS, PREFIX, DESTDIR, V=1 for verbose commands.

VERSION := $(shell sed -n 's/^\#define LUX_VERSION "\(.*\)"/\1/p' include/lux/lux.h)
PREFIX  ?= /usr/local
DESTDIR ?=
CC      ?= cc
CXX     ?= c++
AR      ?= ar
BUILD   ?= build
OPT     ?= -O2

# The documented warning set: every one of these is clean under gcc and clang.
WARN := -std=c99 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wstrict-prototypes -Wundef \
        -Wcast-align -Wmissing-prototypes
CFLAGS   ?= $(OPT) -g
CXXFLAGS ?= $(OPT) -g
ifeq ($(WERROR),1)
WARN += -Werror
endif
# The float pipeline neither reads errno nor traps on floating-point exceptions: saying so lets
# the compiler vectorise its lanes (sqrtf, and selects over values it computes anyway), which
# changes no result (IEEE operations either way; no reassociation, no contraction). Only there:
# the rasteriser measured slower with them.
LUX_FP_FLAGS := -fno-math-errno -fno-trapping-math
LUX_CFLAGS := $(WARN) -Iinclude -Ilib $(CFLAGS) -fPIC
TOOL_CFLAGS := $(WARN) -Iinclude -Iextra $(CFLAGS)

ifeq ($(V),1)
Q :=
else
Q := @
endif

CORE_SRC := $(sort $(wildcard lib/*.c lib/*/*.c))
CORE_OBJ := $(patsubst %.c,$(BUILD)/%.o,$(CORE_SRC))
LIB      := $(BUILD)/liblux.a
SHLIB    := $(BUILD)/liblux.so
LIBM     := -lm

TOOLS :=
TESTS :=
CHECKS :=

all: $(LIB) $(SHLIB) tools

$(BUILD)/lib/%.o: lib/%.c $(wildcard lib/*.h lib/*/*.h lib/*/*.inc include/lux/*.h)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(LUX_CFLAGS) -c $< -o $@
$(BUILD)/lib/pipe_float.o: LUX_CFLAGS += $(LUX_FP_FLAGS)
# (the fixed pipeline's float input: lrintf inline, not a call into libm)
$(BUILD)/lib/pipe_fixed.o $(BUILD)/lib/api/entry.o: LUX_CFLAGS += $(LUX_FP_FLAGS)

$(LIB): $(CORE_OBJ)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

# The shared library's soname names its major version (0 while the API may still change):
# installed as liblux.so.VERSION with the links liblux.so.0 and liblux.so.
SONAME := liblux.so.$(firstword $(subst ., ,$(VERSION)))
$(SHLIB): $(CORE_OBJ)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) -shared -Wl,-soname,$(SONAME) -o $@ $^ $(LIBM)

$(BUILD)/lux.pc: FORCE
	@mkdir -p $(dir $@)
	$(Q)printf 'prefix=%s\nlibdir=$${prefix}/lib\nincludedir=$${prefix}/include\n\nName: lux\nDescription: OpenGL 1.x fixed-function lighting pipeline in float and fixed point\nVersion: %s\nLibs: -L$${libdir} -llux -lm\nCflags: -I$${includedir}\n' '$(PREFIX)' '$(VERSION)' > $@

# Debian packages every part needs; installed when run as root, else the exact command is printed.
deps:
	$(Q)sh tools/install-deps

include $(sort $(wildcard mk/*.mk))

tools: $(TOOLS)

# `make test` first installs the Debian packages (as root), then builds and runs every test in a
# second make, so nothing is compiled before its headers are installed.
test:
	$(Q)sh tools/install-deps
	$(Q)$(MAKE) --no-print-directory test-all
test-all: $(LIB) $(TESTS) $(CHECKS)
	@echo "make test: all tests passed"

# The companion libraries of the installed headers (include/lux/NAME.h -> liblux_NAME.a, built by
# mk/*.mk, and lux-NAME.pc, which requires lux.pc): what each needs besides liblux.
COMPANIONS := gl color png threads
PC_DESC_gl := classic OpenGL 1.x names over a current lux context
PC_DESC_color := colour models and colour-vision simulation for lux
PC_DESC_png := PNG output of lux frames (libpng)
PC_REQ_png := , libpng
PC_DESC_threads := a pthreads job runner for lux
PC_LIBS_threads := -pthread
COMPANION_LIBS := $(foreach c,$(COMPANIONS),$(BUILD)/liblux_$(c).a)
COMPANION_PCS := $(foreach c,$(COMPANIONS),$(BUILD)/lux-$(c).pc)

$(COMPANION_PCS): $(BUILD)/lux-%.pc: FORCE
	@mkdir -p $(dir $@)
	$(Q)printf 'prefix=%s\nlibdir=$${prefix}/lib\nincludedir=$${prefix}/include\n\nName: lux-%s\nDescription: %s\nVersion: %s\nRequires: lux = %s\nLibs: -L$${libdir} -llux_%s %s\nCflags: -I$${includedir}\n' \
	  '$(PREFIX)' '$*' '$(PC_DESC_$*)' '$(VERSION)' '$(VERSION)$(PC_REQ_$*)' '$*' '$(PC_LIBS_$*)' > $@

install: $(LIB) $(SHLIB) $(BUILD)/lux.pc $(COMPANION_LIBS) $(COMPANION_PCS) $(TOOLS)
	install -d $(DESTDIR)$(PREFIX)/include/lux $(DESTDIR)$(PREFIX)/lib/pkgconfig $(DESTDIR)$(PREFIX)/bin
	install -m 644 include/lux/*.h $(DESTDIR)$(PREFIX)/include/lux/
	install -m 644 $(LIB) $(COMPANION_LIBS) $(DESTDIR)$(PREFIX)/lib/
	install -m 755 $(SHLIB) $(DESTDIR)$(PREFIX)/lib/liblux.so.$(VERSION)
	ln -sf liblux.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(PREFIX)/lib/liblux.so
	install -m 644 $(BUILD)/lux.pc $(COMPANION_PCS) $(DESTDIR)$(PREFIX)/lib/pkgconfig/
	$(if $(TOOLS),install -m 755 $(TOOLS) $(DESTDIR)$(PREFIX)/bin/)

clean:
	rm -rf $(BUILD)

.PHONY: all tools test test-all install clean deps FORCE $(TESTS) $(CHECKS)
FORCE:
.DELETE_ON_ERROR:
