# mk/cross.mk: the embedded proof (issue 5, "Embedded proof in CI"; issue 6, "Integration").
#
#   make cross          fixed-point core (LUX_NO_FLOAT, -Os) for Cortex-M0+, M3, M4F and rv32imc as
#                       build/<target>/liblux.a, checked float-free and libc-free (with a negative
#                       control that the check must flag)
#   make test-cross     the bunny firmware (embedded/fw_scene.c) under QEMU on every target; each
#                       checksum must equal the host build's (build/bin/fw-scene-host)
#   make cross-report   measures sizes, stack, instruction counts and writes docs/embedded.md
#   make test-cmake     the library built through CMake with embedded/arm-none-eabi.cmake
#
# Tools: arm-none-eabi-gcc, riscv64-unknown-elf-gcc, qemu-system-arm, qemu-system-riscv32, cmake
# (all in tools/install-deps; `make deps`).

CROSS_TARGETS := cortex-m0plus cortex-m3 cortex-m4f rv32imc
CROSS_SRC ?= $(CORE_SRC)
BUNNY_OBJ ?= examples/scenes/bunny.obj

ARM_PREFIX ?= arm-none-eabi-
RV_PREFIX ?= riscv64-unknown-elf-
QEMU_ARM ?= qemu-system-arm
QEMU_RV32 ?= qemu-system-riscv32
CMAKE ?= cmake
QEMU_ENV = QEMU_ARM=$(QEMU_ARM) QEMU_RV32=$(QEMU_RV32)

CROSS_PREFIX_cortex-m0plus := $(ARM_PREFIX)
CROSS_PREFIX_cortex-m3     := $(ARM_PREFIX)
CROSS_PREFIX_cortex-m4f    := $(ARM_PREFIX)
CROSS_PREFIX_rv32imc       := $(RV_PREFIX)
CROSS_ARCH_cortex-m0plus := -mcpu=cortex-m0plus -mthumb
CROSS_ARCH_cortex-m3     := -mcpu=cortex-m3 -mthumb
CROSS_ARCH_cortex-m4f    := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
# The library's own extra flags: at -Os GCC spills integer registers into the FPU's (vstr d8 ...)
# when it has one; the core never needs floating point, so on an M4F it stays out of the FPU.
# (Not for the negative controls, which must be able to hold float code.)
CROSS_LIBARCH_cortex-m4f := -mgeneral-regs-only
CROSS_ARCH_rv32imc       := -march=rv32imc -mabi=ilp32
# QEMU board per target (ARMv6-M code runs on the Cortex-M3 board: exact M0 instruction counts).
CROSS_MACHINE_cortex-m0plus := mps2-an385
CROSS_MACHINE_cortex-m3     := mps2-an385
CROSS_MACHINE_cortex-m4f    := mps2-an386
CROSS_MACHINE_rv32imc       := virt

# Library flags of issue 5, plus sections for --gc-sections and the stack and call-graph reports.
CROSS_OPT := -Os
CROSS_CFLAGS := $(WARN) -DLUX_NO_FLOAT $(CROSS_OPT) -ffreestanding -fno-tree-loop-distribute-patterns \
        -ffunction-sections -fdata-sections -fstack-usage -fcallgraph-info=su -g
CROSS_LIB_INC := -Iinclude -Ilib
CROSS_FW_INC := -Iinclude -Iembedded -I$(BUILD)/embedded
CROSS_HDRS := $(wildcard lib/*.h lib/*/*.h lib/*/*.inc include/lux/*.h)

FW_COMMON := fw_common semihost fw_libc
FW_START_arm := startup_arm
FW_START_rv32imc := startup_rv32
FW_LDSCRIPT_arm := embedded/mps2.ld
FW_LDSCRIPT_rv32imc := embedded/rv32-virt.ld
FW_LDFLAGS_rv32imc := -Wl,--no-relax -Wl,--no-warn-rwx-segments
# csrw (the trap vector) is Zicsr under GCC 12's default ISA spec; only the startup file needs it.
FW_START_ARCH_rv32imc := -march=rv32imc_zicsr -mabi=ilp32

# $(1) = target
define CROSS_template
CROSS_OBJ_$(1) := $$(patsubst %.c,$(BUILD)/$(1)/%.o,$$(CROSS_SRC))
CROSS_FAMILY_$(1) := $(if $(filter rv32%,$(1)),rv32imc,arm)

$(BUILD)/$(1)/lib/%.o: lib/%.c $(CROSS_HDRS)
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC      $$@")
	$$(Q)$$(CROSS_PREFIX_$(1))gcc $$(CROSS_ARCH_$(1)) $$(CROSS_LIBARCH_$(1)) $$(CROSS_CFLAGS) $$(CROSS_LIB_INC) -c $$< -o $$@

$(BUILD)/$(1)/embedded/%.o: embedded/%.c embedded/fw.h embedded/fw_mesh.h include/lux/lux.h
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC      $$@")
	$$(Q)$$(CROSS_PREFIX_$(1))gcc $$(CROSS_ARCH_$(1)) $$(CROSS_LIBARCH_$(1)) $$(CROSS_CFLAGS) $$(CROSS_FW_INC) -c $$< -o $$@

$(BUILD)/$(1)/embedded/bunny_mesh.o: $(BUILD)/embedded/bunny_mesh.c embedded/fw_mesh.h
	@mkdir -p $$(dir $$@)
	$$(Q)$$(CROSS_PREFIX_$(1))gcc $$(CROSS_ARCH_$(1)) $$(CROSS_CFLAGS) $$(CROSS_FW_INC) -c $$< -o $$@

$(BUILD)/$(1)/liblux.a: $$(CROSS_OBJ_$(1))
	@$$(if $$(Q),echo "  AR      $$@")
	$$(Q)rm -f $$@ && $$(CROSS_PREFIX_$(1))ar rcs $$@ $$^

$(BUILD)/$(1)/negative/libstray_%.a: embedded/negative/stray_%.c
	@mkdir -p $$(dir $$@)
	$$(Q)$$(CROSS_PREFIX_$(1))gcc $$(CROSS_ARCH_$(1)) $$(CROSS_CFLAGS) $$(CROSS_LIB_INC) -c $$< -o $$(@D)/stray_$$*.o
	$$(Q)rm -f $$@ && $$(CROSS_PREFIX_$(1))ar rcs $$@ $$(@D)/stray_$$*.o

$(BUILD)/$(1)/fw-%.elf: $(BUILD)/$(1)/embedded/fw_%.o $$(patsubst %,$(BUILD)/$(1)/embedded/%.o,$$(FW_COMMON) $$(FW_START_$$(CROSS_FAMILY_$(1))) bunny_mesh) $(BUILD)/$(1)/liblux.a $$(FW_LDSCRIPT_$$(CROSS_FAMILY_$(1)))
	@$$(if $$(Q),echo "  LD      $$@")
	$$(Q)$$(CROSS_PREFIX_$(1))gcc $$(CROSS_ARCH_$(1)) -nostdlib -nostartfiles -T $$(FW_LDSCRIPT_$$(CROSS_FAMILY_$(1))) \
		-Wl,--gc-sections -Wl,-Map=$$(@:.elf=.map) $$(FW_LDFLAGS_$$(CROSS_FAMILY_$(1))) \
		$$(filter %.o,$$^) $(BUILD)/$(1)/liblux.a -lgcc -o $$@
endef
$(foreach t,$(CROSS_TARGETS),$(eval $(call CROSS_template,$(t))))

# The two-core estimate's variants of the bunny firmware (fw_scene.c, FW_SCENE_SPLIT): Cortex-M0+
$(BUILD)/cortex-m0plus/embedded/fw_scene_split%.o: embedded/fw_scene.c embedded/fw.h embedded/fw_mesh.h embedded/dual_core.h include/lux/lux.h
	@mkdir -p $(dir $@)
	$(Q)$(CROSS_PREFIX_cortex-m0plus)gcc $(CROSS_ARCH_cortex-m0plus) $(CROSS_CFLAGS) $(CROSS_FW_INC) -DFW_SCENE_SPLIT=$* -c $< -o $@
FW_SPLIT_ELFS := $(BUILD)/cortex-m0plus/fw-scene_split0.elf $(BUILD)/cortex-m0plus/fw-scene_split1.elf
# and the variant drawn with lux_hint(LUX_PERSPECTIVE_CORRECTION_HINT, LUX_FASTEST) (FW_SCENE_HINT)
$(BUILD)/cortex-m0plus/embedded/fw_scene_fastest.o: embedded/fw_scene.c embedded/fw.h embedded/fw_mesh.h include/lux/lux.h
	@mkdir -p $(dir $@)
	$(Q)$(CROSS_PREFIX_cortex-m0plus)gcc $(CROSS_ARCH_cortex-m0plus) $(CROSS_CFLAGS) $(CROSS_FW_INC) -DFW_SCENE_HINT=LUX_FASTEST -c $< -o $@
FW_SPLIT_ELFS += $(BUILD)/cortex-m0plus/fw-scene_fastest.elf
# and the variant whose RAM fits an RP2040 (FW_SCENE_RP2040: records for 2600 triangles, 218 KB,
# the rest of its 264 KB but some 23 KB; no room to light each vertex once)
$(BUILD)/cortex-m0plus/embedded/fw_scene_rp2040.o: embedded/fw_scene.c embedded/fw.h embedded/fw_mesh.h include/lux/lux.h
	@mkdir -p $(dir $@)
	$(Q)$(CROSS_PREFIX_cortex-m0plus)gcc $(CROSS_ARCH_cortex-m0plus) $(CROSS_CFLAGS) $(CROSS_FW_INC) -DFW_SCENE_RP2040=2600 -c $< -o $@
FW_SPLIT_ELFS += $(BUILD)/cortex-m0plus/fw-scene_rp2040.elf
# and the two-core variants in that work area (FW_SCENE_RP2040 and FW_SCENE_SPLIT)
$(BUILD)/cortex-m0plus/embedded/fw_scene_rp2040split%.o: embedded/fw_scene.c embedded/fw.h embedded/fw_mesh.h embedded/dual_core.h include/lux/lux.h
	@mkdir -p $(dir $@)
	$(Q)$(CROSS_PREFIX_cortex-m0plus)gcc $(CROSS_ARCH_cortex-m0plus) $(CROSS_CFLAGS) $(CROSS_FW_INC) -DFW_SCENE_RP2040=2600 -DFW_SCENE_SPLIT=$* -c $< -o $@
FW_SPLIT_ELFS += $(BUILD)/cortex-m0plus/fw-scene_rp2040split0.elf $(BUILD)/cortex-m0plus/fw-scene_rp2040split1.elf
# and the variant that counts the first frame instead of the second (FW_SCENE_FIRST_FRAME)
$(BUILD)/cortex-m0plus/embedded/fw_scene_first.o: embedded/fw_scene.c embedded/fw.h embedded/fw_mesh.h include/lux/lux.h
	@mkdir -p $(dir $@)
	$(Q)$(CROSS_PREFIX_cortex-m0plus)gcc $(CROSS_ARCH_cortex-m0plus) $(CROSS_CFLAGS) $(CROSS_FW_INC) -DFW_SCENE_FIRST_FRAME -c $< -o $@
FW_SPLIT_ELFS += $(BUILD)/cortex-m0plus/fw-scene_first.elf

# The RISC-V startup file needs Zicsr (see above).
$(BUILD)/rv32imc/embedded/startup_rv32.o: CROSS_ARCH_rv32imc := $(FW_START_ARCH_rv32imc)

CROSS_LIBS := $(foreach t,$(CROSS_TARGETS),$(BUILD)/$(t)/liblux.a)
CROSS_NEG := $(foreach t,$(CROSS_TARGETS),$(BUILD)/$(t)/negative/libstray_float.a \
        $(BUILD)/$(t)/negative/libstray_libc.a) $(BUILD)/cortex-m4f/negative/libstray_fpu.a
CROSS_ELFS := $(foreach t,$(CROSS_TARGETS),$(BUILD)/$(t)/fw-scene.elf)
# the span loops against the host's bytes (embedded/fw_spans.c), and the fixed-point kernels with
# Armv6-M assembly against a reference and the host's sums (embedded/fw_math.c: internal headers)
CROSS_ELFS += $(foreach t,$(CROSS_TARGETS),$(BUILD)/$(t)/fw-spans.elf $(BUILD)/$(t)/fw-math.elf)
FW_MATH_OBJ := $(foreach t,$(CROSS_TARGETS),$(BUILD)/$(t)/embedded/fw_math.o)
$(FW_MATH_OBJ): CROSS_FW_INC += -Ilib
$(FW_MATH_OBJ): $(CROSS_HDRS)
# Firmware objects are made by pattern rules; keep them (make would delete them as intermediates).
.SECONDARY: $(foreach t,$(CROSS_TARGETS),$(patsubst %,$(BUILD)/$(t)/embedded/%.o,$(FW_COMMON) \
        fw_scene fw_bench fw_spans fw_math bunny_mesh $(FW_START_$(CROSS_FAMILY_$(t)))))

# The two-core job runner (embedded/dual_core.c, for an RP2040's or ESP32's second core) is
# compiled for every target too and must be as float-free as the core.
CROSS_DUAL := $(foreach t,$(CROSS_TARGETS),$(BUILD)/$(t)/embedded/dual_core.o)
$(CROSS_DUAL): embedded/dual_core.h

cross: deps $(CROSS_LIBS) $(CROSS_NEG) $(CROSS_DUAL)
	$(Q)$(if $(strip $(CROSS_SRC)),,echo "cross: no core sources (lib/*.c)" >&2; exit 1;)
	$(Q)ARM_PREFIX=$(ARM_PREFIX) RV_PREFIX=$(RV_PREFIX) sh embedded/check-cross.sh $(BUILD) "$(CROSS_TARGETS)"
	$(Q)for t in $(CROSS_TARGETS); do \
	  case $$t in rv32*) p=$(RV_PREFIX);; *) p=$(ARM_PREFIX);; esac; \
	  fpu=; [ $$t = cortex-m4f ] && fpu=--fpu; \
	  sh embedded/check-no-float.sh --prefix $$p $$fpu $(BUILD)/$$t/embedded/dual_core.o || exit 1; \
	done

# The host tools of the embedded proof.
$(BUILD)/embedded/obj2c: embedded/obj2c.c
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(TOOL_CFLAGS) $< -o $@ $(LIBM)

$(BUILD)/embedded/bunny_mesh.c: $(BUNNY_OBJ) $(BUILD)/embedded/obj2c
	$(Q)$(if $(BUNNY_OBJ),,echo "bunny.obj not found (set BUNNY_OBJ=path)" >&2; exit 1;)
	$(Q)$(BUILD)/embedded/obj2c $(BUNNY_OBJ) $@

# obj2c run as a program: its vertex-locality order keeps the bunny's triangles and windings, a
# 256-entry direct-mapped cache loads each vertex once, and broken files fail cleanly
$(BUILD)/tests/embedded/test_obj2c: tests/embedded/test_obj2c.c
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(TOOL_CFLAGS) $(RENDER_CMOCKA_CFLAGS) $< -o $@ $(RENDER_CMOCKA_LIBS)
test-obj2c: $(BUILD)/tests/embedded/test_obj2c $(BUILD)/embedded/obj2c
	@mkdir -p $(BUILD)/tests/embedded/obj2c-work
	$(Q)$(if $(BUNNY_OBJ),,echo "bunny.obj not found (set BUNNY_OBJ=path)" >&2; exit 1;)
	$(Q)$(BUILD)/tests/embedded/test_obj2c $(BUILD)/embedded/obj2c $(BUNNY_OBJ) $(BUILD)/tests/embedded/obj2c-work

$(BUILD)/embedded/insn-count.so: embedded/insn-count.c
	@mkdir -p $(dir $@)
	$(Q)$(CC) -std=c99 -Wall -Wextra -O2 -fPIC -shared -fvisibility=hidden $< -o $@

# Host builds of the firmware programs: against the normal library, and against a host
# LUX_NO_FLOAT build of the core (the same configuration as the targets').
FW_HOST_LIB ?= $(LIB)
FW_HOST_SRC := embedded/fw_common.c embedded/fw_host.c $(BUILD)/embedded/bunny_mesh.c
HOSTNF_OBJ := $(patsubst %.c,$(BUILD)/host-nofloat/%.o,$(CROSS_SRC))

$(BUILD)/host-nofloat/lib/%.o: lib/%.c $(CROSS_HDRS)
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(LUX_CFLAGS) -DLUX_NO_FLOAT -c $< -o $@
$(BUILD)/host-nofloat/liblux.a: $(HOSTNF_OBJ)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/bin/fw-scene-host: embedded/fw_scene.c $(FW_HOST_SRC) $(FW_HOST_LIB) embedded/fw.h embedded/fw_mesh.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) -Iembedded -I$(BUILD)/embedded embedded/fw_scene.c $(FW_HOST_SRC) $(FW_HOST_LIB) -o $@ $(LIBM)
$(BUILD)/bin/fw-spans-host: embedded/fw_spans.c $(FW_HOST_SRC) $(FW_HOST_LIB) embedded/fw.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) -Iembedded -I$(BUILD)/embedded embedded/fw_spans.c $(FW_HOST_SRC) $(FW_HOST_LIB) -o $@ $(LIBM)
$(BUILD)/bin/fw-math-host: embedded/fw_math.c $(FW_HOST_SRC) $(FW_HOST_LIB) embedded/fw.h $(CROSS_HDRS)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) -Iembedded -Ilib -I$(BUILD)/embedded embedded/fw_math.c $(FW_HOST_SRC) $(FW_HOST_LIB) -o $@ $(LIBM)
$(BUILD)/bin/fw-scene-host-fastest: embedded/fw_scene.c $(FW_HOST_SRC) $(FW_HOST_LIB) embedded/fw.h embedded/fw_mesh.h
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(TOOL_CFLAGS) -DFW_SCENE_HINT=LUX_FASTEST -Iembedded -I$(BUILD)/embedded embedded/fw_scene.c $(FW_HOST_SRC) $(FW_HOST_LIB) -o $@ $(LIBM)
$(BUILD)/host-nofloat/fw-scene: embedded/fw_scene.c $(FW_HOST_SRC) $(BUILD)/host-nofloat/liblux.a embedded/fw.h embedded/fw_mesh.h
	$(Q)$(CC) $(TOOL_CFLAGS) -DLUX_NO_FLOAT -Iembedded -I$(BUILD)/embedded embedded/fw_scene.c $(FW_HOST_SRC) $(BUILD)/host-nofloat/liblux.a -o $@

# The report's variant: also finds the smallest work area for the bunny's view.
$(BUILD)/embedded/fw-scene-worksearch: embedded/fw_scene.c $(FW_HOST_SRC) $(FW_HOST_LIB) embedded/fw.h embedded/fw_mesh.h
	$(Q)$(CC) $(TOOL_CFLAGS) -DFW_SCENE_WORK_SEARCH -Iembedded -I$(BUILD)/embedded embedded/fw_scene.c $(FW_HOST_SRC) $(FW_HOST_LIB) -o $@ $(LIBM)

# Firmware checksums under QEMU must equal the host's.
test-cross: cross $(CROSS_ELFS) $(FW_SPLIT_ELFS) $(BUILD)/bin/fw-spans-host $(BUILD)/bin/fw-math-host $(BUILD)/bin/fw-scene-host $(BUILD)/bin/fw-scene-host-fastest $(BUILD)/host-nofloat/fw-scene $(BUILD)/embedded/insn-count.so
	$(Q)for t in $(CROSS_TARGETS); do \
	  case $$t in rv32*) p=$(RV_PREFIX);; *) p=$(ARM_PREFIX);; esac; \
	  fpu=; [ $$t = cortex-m4f ] && fpu=--fpu; \
	  sh embedded/check-no-float.sh --prefix $$p $$fpu $(BUILD)/$$t/fw-scene.elf || exit 1; \
	done
	$(Q)$(QEMU_ENV) sh embedded/test-cross.sh $(BUILD) "$(CROSS_TARGETS)" \
	  "cortex-m0plus=$(CROSS_MACHINE_cortex-m0plus) cortex-m3=$(CROSS_MACHINE_cortex-m3) cortex-m4f=$(CROSS_MACHINE_cortex-m4f) rv32imc=$(CROSS_MACHINE_rv32imc)"

cross-report: cross $(CROSS_ELFS) $(FW_SPLIT_ELFS) $(BUILD)/cortex-m0plus/fw-bench.elf \
		$(BUILD)/bin/fw-scene-host $(BUILD)/bin/fw-scene-host-fastest $(BUILD)/embedded/fw-scene-worksearch $(BUILD)/embedded/insn-count.so
	$(Q)$(QEMU_ENV) ARM_PREFIX=$(ARM_PREFIX) RV_PREFIX=$(RV_PREFIX) sh embedded/report.sh $(BUILD) docs/embedded.md

# CMake and PlatformIO (issue 6): the library through CMake with the arm-none-eabi toolchain file.
# The consumer project (embedded/cmake-consumer) adds lux with add_subdirectory, links `lux` into
# the fw-bench firmware, which then runs under QEMU; LUX_DEFINES must reach lux's compiles.
CMAKE_SRC ?= $(CURDIR)
test-cmake: deps
	$(Q)rm -rf $(BUILD)/cmake-arm && mkdir -p $(BUILD)/cmake-arm
	$(Q)$(CMAKE) -S embedded/cmake-consumer -B $(BUILD)/cmake-arm -DLUX_SOURCE_DIR=$(CMAKE_SRC) \
	  -DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/embedded/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=MinSizeRel \
	  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DLUX_NO_FLOAT=ON -DLUX_DEFINES=LUX_CMAKE_PASSTHROUGH=1 \
	  >$(BUILD)/cmake-arm/test.log 2>&1 || { cat $(BUILD)/cmake-arm/test.log; exit 1; }
	$(Q)$(CMAKE) --build $(BUILD)/cmake-arm >>$(BUILD)/cmake-arm/test.log 2>&1 || { cat $(BUILD)/cmake-arm/test.log; exit 1; }
	$(Q)test -f $(BUILD)/cmake-arm/lux/liblux.a || { echo "test-cmake: FAILED: $(BUILD)/cmake-arm/lux/liblux.a missing" >&2; exit 1; }
	$(Q)grep -q -- '-DLUX_CMAKE_PASSTHROUGH=1' $(BUILD)/cmake-arm/compile_commands.json && \
	  grep -q -- '-DLUX_NO_FLOAT' $(BUILD)/cmake-arm/compile_commands.json || \
	  { echo "test-cmake: FAILED: LUX_NO_FLOAT or LUX_DEFINES did not reach the compiles" >&2; exit 1; }
	$(Q)sh embedded/check-no-float.sh --prefix $(ARM_PREFIX) --libc $(BUILD)/cmake-arm/lux/liblux.a
	$(Q)sh embedded/check-no-float.sh --prefix $(ARM_PREFIX) $(BUILD)/cmake-arm/fw-bench.elf
	$(Q)$(QEMU_ENV) sh embedded/run-qemu.sh mps2-an385 $(BUILD)/cmake-arm/fw-bench.elf >$(BUILD)/cmake-arm/run.txt 2>&1 && \
	  grep -q 'fw-bench: done' $(BUILD)/cmake-arm/run.txt || \
	  { cat $(BUILD)/cmake-arm/run.txt; echo "test-cmake: FAILED: the CMake-built firmware did not run" >&2; exit 1; }
	$(Q)v=$$(sed -n 's/^ *"version": *"\([^"]*\)".*/\1/p' library.json); \
	  [ "$$v" = "$(VERSION)" ] || { echo "test-cmake: FAILED: library.json version '$$v' != lux.h '$(VERSION)'" >&2; exit 1; }
	@echo "test-cmake: add_subdirectory + lux built by CMake for Cortex-M0+, float-free, runs under QEMU; library.json $(VERSION)"

# The Armv6-M assembly (lib/raster/raster.c, lib/math/fixed.c and fixed_matrix.c,
# lib/pipeline/project_armv6m.c) at other optimisation levels than the cross builds' -Os: with -O0
# and with a frame pointer r7 is not free, and the assembly must still build and give the host's
# bytes; and without it (LUX_NO_ASM), the C that the other targets run, on the M0+ too (fw_spans.c,
# fw_math.c and the bunny of fw_scene.c on the M0+ under QEMU)
ASM_OPT_LEVELS := O0 Os-fp Os-noasm
ASM_OPT_FLAGS_O0 := -O0
ASM_OPT_FLAGS_Os-fp := -Os -fno-omit-frame-pointer
ASM_OPT_FLAGS_Os-noasm := -Os -DLUX_NO_ASM
test-cross-opt: $(BUILD)/bin/fw-spans-host $(BUILD)/bin/fw-math-host $(BUILD)/bin/fw-scene-host
	$(Q)for p in fw-spans fw-math fw-scene; do \
	  ref=$$($(BUILD)/bin/$$p-host | sed -n 's/.*checksum=//p'); \
	  for l in $(ASM_OPT_LEVELS); do \
	    case $$l in O0) f="$(ASM_OPT_FLAGS_O0)";; Os-fp) f="$(ASM_OPT_FLAGS_Os-fp)";; *) f="$(ASM_OPT_FLAGS_Os-noasm)";; esac; \
	    $(MAKE) --no-print-directory BUILD=$(BUILD)/opt-$$l CROSS_OPT="$$f" $(BUILD)/opt-$$l/cortex-m0plus/$$p.elf >/dev/null || exit 1; \
	    got=$$($(QEMU_ENV) sh embedded/run-qemu.sh $(CROSS_MACHINE_cortex-m0plus) $(BUILD)/opt-$$l/cortex-m0plus/$$p.elf | sed -n 's/.*checksum=//p'); \
	    [ -n "$$ref" ] && [ "$$got" = "$$ref" ] || { echo "test-cross-opt: FAILED: $$p at $$f gave '$$got', the host $$ref" >&2; exit 1; }; \
	    echo "test-cross-opt: Cortex-M0+ $$p built with $$f: checksum $$ref (host's)"; \
	  done; \
	done

TESTS += test-cross test-cmake test-obj2c test-cross-opt
.PHONY: cross cross-report test-obj2c test-cross-opt
