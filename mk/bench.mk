# mk/bench.mk: the benchmark suite of issue 7 (bench/). Benchmarks are not tests: none of this runs
# in `make test` except test-bench-scenes, which only renders each bench scene once, small.
#   make bench             bench/run.py: bench/scenes/s1..s4 (and S5) with lux float/fixed on 1 and
#                          2 threads and Mesa llvmpipe (LP_NUM_THREADS=1, 2) and softpipe, back to
#                          back in one run, plus lux-bench-micro; writes bench/results.md,
#                          bench/results.json, bench/results.png and appends bench/history.jsonl.
#                          BENCH_ARGS="--reps 7 --seconds 1" etc. are passed on (run.py --help);
#                          BENCH_NOTE="what changed" labels the run in the history table.
#   make bench-callgrind   instructions per frame (valgrind --tool=callgrind) of S1 and S2, float
#                          and fixed, 1 thread: bench/callgrind.md (deterministic, for commits)
#   make bench-commits COMMITS="c1 c2 ..."  each commit against its parent, callgrind instructions
#                          per frame of S1 (float, fixed), S2 (2 threads) and S3: rows kept in
#                          build/cgc/, table in bench/optimisations.md (the end of results.md)
#   make bench-wallclock COMMITS="c1 c2 ..."  each commit against its parent, median frames/s of
#                          alternating runs on 2 threads (S1, S2, S4 float, S2 fixed): the changes
#                          callgrind cannot see; table in bench/wallclock.md (after optimisations.md)
#   make test-bench-scenes every bench scene renders at 64x48 (float, fixed, 2 threads, rgb565)
#   build/bin/lux-bench-micro  ns per lit vertex (1, 2, 8 lights) and per shaded pixel (C API)
#   build/bin/lux-bench-plot   the bar chart (PNG through liblux_png.a)
#   build/bin/lux-bench-handover  ns for the first two CPUs to hand a cache line back and forth
#                          (run.py prints it per repetition: a VM's vCPUs change placement)

BENCH_MICRO := $(BUILD)/bin/lux-bench-micro
BENCH_PLOT  := $(BUILD)/bin/lux-bench-plot
BENCH_HANDOVER := $(BUILD)/bin/lux-bench-handover
BENCH_PNG_LIBS := $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng)
BENCH_PYTHON ?= python3
BENCH_ARGS ?=
BENCH_NOTE ?=
BENCH_TMP := $(BUILD)/bench
# Mesa is compared when OSMesa is installed (libosmesa6-dev); otherwise run.py leaves it out.
BENCH_MESA := $(if $(shell pkg-config --exists osmesa 2>/dev/null && echo y),$(BUILD)/bin/lux-mesa-render)

TESTS += test-bench-scenes

$(BENCH_MICRO): bench/micro.c $(LIB) include/lux/lux.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) -o $@ $< $(LIB) $(LIBM)

$(BENCH_HANDOVER): bench/handover.c
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) -pthread -o $@ $<

$(BENCH_PLOT): bench/plot.c $(BUILD)/liblux_png.a $(LIB) include/lux/png.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $@")
	$(Q)$(CC) $(TOOL_CFLAGS) -o $@ $< $(BUILD)/liblux_png.a $(LIB) $(BENCH_PNG_LIBS) $(LIBM)

bench: $(BUILD)/bin/lux-render $(BENCH_MESA) $(BENCH_MICRO) $(BENCH_PLOT) $(BENCH_HANDOVER)
	$(Q)BUILD=$(BUILD) $(BENCH_PYTHON) bench/run.py $(BENCH_ARGS) $(if $(BENCH_NOTE),--note "$(BENCH_NOTE)")

bench-callgrind: $(BUILD)/bin/lux-render
	$(Q)BUILD=$(BUILD) $(BENCH_PYTHON) bench/run.py --callgrind $(BENCH_ARGS)

COMMITS ?=
bench-commits:
	$(Q)BUILD=$(BUILD) sh bench/callgrind-commits.sh $(COMMITS)

bench-wallclock:
	$(Q)BUILD=$(BUILD) sh bench/wallclock-commits.sh $(COMMITS)

# Each scene once at 64x48 with lux-render: float and fixed, 1 and 2 threads, and S5's options.
# (the micro-benchmark and the plot tool are built here too, so that make test compiles them)
test-bench-scenes: $(BUILD)/bin/lux-render $(BENCH_MICRO) $(BENCH_PLOT) $(BENCH_HANDOVER)
	@mkdir -p $(BENCH_TMP)
	$(Q)out=$$($(BENCH_HANDOVER) --rounds 2000 --samples 3) && echo "$$out" | grep -Eq '^handover round trip ns: [1-9][0-9]*$$' || \
	  { echo "test-bench-scenes: lux-bench-handover printed '$$out'" >&2; exit 1; }
	$(Q)! $(BENCH_HANDOVER) --rounds 0 2>/dev/null || { echo "test-bench-scenes: lux-bench-handover took --rounds 0" >&2; exit 1; }
	$(Q)tmp=$$(mktemp -d $(BENCH_TMP)/smoke.XXXXXX) || exit 1; failed=""; n=0; \
	for s in bench/scenes/*.scene; do \
	  b=$$(basename $$s .scene); \
	  for opt in "--threads 1" "--threads 2" "--fixed --threads 1" "--fixed --threads 2" \
	             "--fixed --threads 1 --format rgb565"; do \
	    n=$$((n + 1)); out=$$tmp/$$b-$$n.png; \
	    if ! $(BUILD)/bin/lux-render $$s --size 64x48 $$opt -o $$out >/dev/null || [ ! -s $$out ]; then \
	      echo "test-bench-scenes: $$s $$opt: FAILED" >&2; failed="$$failed $$b($$opt)"; fi; \
	  done; \
	done; \
	rm -rf $$tmp; \
	if [ -n "$$failed" ]; then echo "test-bench-scenes: FAILED:$$failed" >&2; exit 1; fi; \
	echo "test-bench-scenes: $$n renders of $$(ls bench/scenes/*.scene | wc -l) scenes passed"

.PHONY: bench bench-callgrind bench-commits bench-wallclock test-bench-scenes
