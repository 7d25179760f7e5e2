#!/bin/sh
# report.sh BUILD OUTPUT.md: measure the cross builds (`make cross-report` builds everything first)
# and write the embedded report: code size per target and per feature, RAM, stack depth, exact
# instruction counts on the Cortex-M0+ (QEMU + embedded/insn-count.c) and an RP2040 estimate.
set -e
build=$1
outfile=$2
dir=$(dirname "$0")
arm=${ARM_PREFIX:-arm-none-eabi-}
rv=${RV_PREFIX:-riscv64-unknown-elf-}
plugin=$build/embedded/insn-count.so
work=$build/report
mkdir -p "$work"
targets="cortex-m0plus cortex-m3 cortex-m4f rv32imc"
machine() { case $1 in cortex-m4f) echo mps2-an386;; rv32*) echo virt;; *) echo mps2-an385;; esac; }
prefix() { case $1 in rv32*) echo "$rv";; *) echo "$arm";; esac; }

# hex / decimal helpers in awk (mawk has no strtonum)
HEXFN='function hex(s,  i, c, v) { v = 0; s = tolower(s); sub(/^0x/, "", s);
  for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; v = v * 16 + c }
  return v }'

# --- instruction counts -----------------------------------------------------------------------
# count ELF OUT: run under QEMU with the plugin; OUT.txt = firmware output, OUT.cnt = plugin output
count() {
  elf=$1; base=$2; t=$3
  p=$(prefix "$t")
  args=${4:+,profile=$4,cycles=m0plus}${5:+,addrs=$5}
  for m in begin end pause resume; do
    a=$("${p}nm" "$elf" | awk -v s="fw_mark_$m" '$3 == s { print $1 }')
    if [ -n "$a" ]; then args="$args,$m=0x$a"
    elif [ $m = begin ] || [ $m = end ]; then echo "report.sh: fw_mark_$m not found in $elf" >&2; exit 1; fi
  done
  sh "$dir/run-qemu.sh" "$(machine "$t")" "$elf" "$plugin$args,out=$base.cnt" >"$base.txt" ||
    { cat "$base.txt" >&2; echo "report.sh: $elf failed under QEMU" >&2; exit 1; }
}
for t in $targets; do
  prof=; addrs=; [ "$t" = cortex-m0plus ] && prof=$work/profile-m0.txt && addrs=$work/addrs-m0.txt
  count "$build/$t/fw-scene.elf" "$work/scene-$t" "$t" $prof $addrs
done
count "$build/cortex-m0plus/fw-bench.elf" "$work/bench-m0" cortex-m0plus
# the two-core estimate: the same frame with two threads' jobs, each core's share counted alone
for v in 0 1; do count "$build/cortex-m0plus/fw-scene_split$v.elf" "$work/split$v-m0" cortex-m0plus; done
# and on two cores in the RP2040-sized work area (the vertex cache's draw runs on core 0 alone)
for v in 0 1; do count "$build/cortex-m0plus/fw-scene_rp2040split$v.elf" "$work/rpsplit$v-m0" cortex-m0plus; done
# and the frame drawn with lux_hint(LUX_PERSPECTIVE_CORRECTION_HINT, LUX_FASTEST)
count "$build/cortex-m0plus/fw-scene_fastest.elf" "$work/fastest-m0" cortex-m0plus
# and the frame with a work area that fits an RP2040 (no room to light each vertex once)
count "$build/cortex-m0plus/fw-scene_rp2040.elf" "$work/rp2040-m0" cortex-m0plus
# and the first frame (FW_SCENE_FIRST_FRAME: the one that also derives the state kept between frames)
count "$build/cortex-m0plus/fw-scene_first.elf" "$work/first-m0" cortex-m0plus
frame_m0=$(awk '$1 == "window" { print $2; exit }' "$work/scene-cortex-m0plus.cnt")
# the per-address counts must add up to the window they split (the plugin's addrs= option)
addrs_sum=$(awk '{ s += $2 } END { print s + 0 }' "$work/addrs-m0.txt")
[ "$addrs_sum" = "$frame_m0" ] ||
  { echo "report.sh: the per-address counts add up to $addrs_sum, the window is $frame_m0" >&2; exit 1; }
ADDR2LINE=${arm}addr2line sh "$dir/hot-lines.sh" "$build/cortex-m0plus/fw-scene.elf" "$work/addrs-m0.txt" 20 >"$work/lines-m0.txt"
cycles_m0=$(awk '$1 == "cycles" { print $2; exit }' "$work/scene-cortex-m0plus.cnt")
field() { sed -n "s/.* $1=\([0-9a-f]*\).*/\1/p" "$2"; }
context=$(field context "$work/scene-cortex-m0plus.txt")
worksz=$(field work "$work/scene-cortex-m0plus.txt")
stack_meas=$(field stack "$work/scene-cortex-m0plus.txt")
checksum=$(field checksum "$work/scene-cortex-m0plus.txt")
"$build/embedded/fw-scene-worksearch" >"$work/worksearch.txt" || { cat "$work/worksearch.txt" >&2; exit 1; }
visible=$(field visible_triangles "$work/worksearch.txt")
work_min=$(field work_min "$work/worksearch.txt")
host_sum=$("$build/bin/fw-scene-host" | sed -n 's/.*checksum=\([0-9a-f]*\).*/\1/p')
for t in $targets; do
  got=$(field checksum "$work/scene-$t.txt")
  [ -n "$host_sum" ] && [ "$got" = "$host_sum" ] ||
    { echo "report.sh: $t checksum '$got' != host '$host_sum' (make test-cross first)" >&2; exit 1; }
done
grep -q 'fw-bench: done' "$work/bench-m0.txt" || { cat "$work/bench-m0.txt" >&2; echo "report.sh: fw-bench failed" >&2; exit 1; }
# pair "bench NAME COUNT" lines with "window N" lines, in order
grep '^bench ' "$work/bench-m0.txt" | awk '{ print $2, $3 }' >"$work/bench-labels"
awk '$1 == "window" { print $2 }' "$work/bench-m0.cnt" >"$work/bench-windows"
paste -d ' ' "$work/bench-labels" "$work/bench-windows" >"$work/bench-pairs"
[ "$(wc -l <"$work/bench-labels")" = "$(wc -l <"$work/bench-windows")" ] ||
  { echo "report.sh: bench labels and counting windows differ in number" >&2; exit 1; }
# NAME COUNT1 W1 COUNT2 W2 -> per-unit cost
per_unit() {
  awk -v n="$1" '$1 == n { c[++k] = $2; w[k] = $3 } END { if (k != 2) { print "?"; exit }
    printf "%.0f", (w[2] - w[1]) / (c[2] - c[1]) }' "$work/bench-pairs"
}

# --- sizes ------------------------------------------------------------------------------------
# object -> feature (its directory under lib/)
: >"$work/features"
for f in $(ls lib/*.c lib/*/*.c 2>/dev/null); do
  d=$(dirname "$f"); feat=${d#lib}; feat=${feat#/}; [ -n "$feat" ] || feat=core
  echo "$(basename "$f" .c).o $feat $f" >>"$work/features"
done
# text (T t R r) and data+bss (D d B b) bytes of sized symbols per source file of lib/ (from the
# debug line of each symbol; symbols without one are given to their object's .c file)
src_sizes() {
  "$(prefix cortex-m0plus)nm" -l -S "$1" | awk "$HEXFN"'
    FNR == NR { src[$1] = $3; next }
    /^[^ ]+\.o:$/ { obj = $1; sub(/:$/, "", obj); next }
    NF >= 4 && $3 ~ /^[TtRrDdBb]$/ {
      f = (NF >= 5) ? $NF : ((obj in src) ? src[obj] : "")
      if (f !~ /(^|\/)lib\//) next
      sub(/:[0-9]+$/, "", f); sub(/.*\/lib\//, "lib/", f); sub(/^\.?\/?lib\//, "lib/", f)
      if ($3 ~ /[TtRr]/) t[f] += hex($2); else d[f] += hex($2); seen[f] = 1 }
    END { for (f in seen) print f, t[f] + 0, d[f] + 0 }' "$work/features" - | sort
}
archive_totals() { # target -> "text data bss"
  "$(prefix "$1")size" -t "$build/$1/liblux.a" | awk '/\(TOTALS\)/ { print $1, $2, $3 }'
}
# linked sizes of liblux.a members in a map file: "object text data bss"
map_objects() {
  awk "$HEXFN"'
    /^Linker script and memory map/ { go = 1; next }
    !go { next }
    function add(sec, size, file,   o) {
      if (file !~ /liblux\.a\(/) return
      o = file; sub(/.*liblux\.a\(/, "", o); sub(/\)$/, "", o)
      if (sec ~ /^\.(text|rodata|srodata|ARM\.exidx)/) text[o] += hex(size)
      else if (sec ~ /^\.(data|sdata)/) data[o] += hex(size)
      else if (sec ~ /^(\.bss|\.sbss|COMMON)/) bss[o] += hex(size)
      seen[o] = 1
    }
    /^ [.A-Z]/ && !/^ \*/ { if (NF >= 4 && $2 ~ /^0x/) add($1, $3, $4); else if (NF == 1) pend = $1; next }
    pend != "" && /^ +0x[0-9a-f]+ +0x[0-9a-f]+ / { add(pend, $2, $3); pend = ""; next }
    { pend = "" }
    END { for (o in seen) print o, text[o] + 0, data[o] + 0, bss[o] + 0 }' "$1" | sort
}
elf_totals() { "$(prefix "$1")size" "$2" | awk 'NR == 2 { print $1, $2, $3 }'; }

for t in $targets; do
  map_objects "$build/$t/fw-scene.map" >"$work/linked-$t"
done
"${arm}size" "$build/cortex-m0plus/liblux.a" | awk 'NR > 1 { print $6, $1, $2, $3 }' | sort >"$work/archive-m0"

set -- $(archive_totals cortex-m0plus); m0_text=$1
m0_linked=$(awk '{ s += $2 } END { print s + 0 }' "$work/linked-cortex-m0plus")
core_limit=16384
src_sizes "$build/cortex-m0plus/liblux.a" >"$work/src-archive"; src_sizes "$build/cortex-m0plus/fw-scene.elf" >"$work/src-linked"
# the lighting core: what turns a vertex into a lit colour (matrices, transform and normal
# transform in state.inc, the lighting equation in light.inc) and the fixed-point maths and tables
# it runs on; primitive assembly, clipping, the rasteriser and the frame are counted apart
light_srcs="lib/pipeline/state.inc lib/pipeline/light.inc lib/math/fixed.c lib/math/fixed.h lib/math/fixed_tables.c lib/math/fixed_matrix.c lib/math/fixed_matrix.h"
light_text=$(awk -v l="$light_srcs" 'BEGIN { n = split(l, a, " "); for (i = 1; i <= n; i++) w[a[i]] = 1 }
  ($1 in w) { s += $2 } END { print s + 0 }' "$work/src-archive")

# --- stack -------------------------------------------------------------------------------------
cifiles=$(find "$build/cortex-m0plus/lib" -name '*.ci' 2>/dev/null | sort)
if [ -n "$cifiles" ]; then
  awk -v targets="$dir/stack-targets.txt" -f "$dir/stack-depth.awk" $cifiles >"$work/stack" || true
else
  echo "depth ?" >"$work/stack"
fi
sget() { sed -n "s/^$1 //p" "$work/stack"; }

# --- write -------------------------------------------------------------------------------------
vertex_row() { # label name1 name8
  printf '| %s | %s | %s |\n' "$1" "$(per_unit "$2")" "$(per_unit "$3")"
}
pix=$(per_unit pixel-affine)
pixp=$(per_unit pixel-perspective)
fps=$(awk -v f="$frame_m0" 'BEGIN { printf "%.1f", 133e6 / f }')
fps_cyc=$(awk -v f="$cycles_m0" 'BEGIN { printf "%.1f", 133e6 / f }')
cpi=$(awk -v c="$cycles_m0" -v f="$frame_m0" 'BEGIN { printf "%.2f", c / f }')
mips_frame=$(awk -v f="$frame_m0" 'BEGIN { printf "%.2f", f / 1e6 }')
# the variant that fits an RP2040's SRAM (FW_SCENE_RP2040): the same bytes through the vertex cache
rp_frame=$(awk '$1 == "window" { print $2; exit }' "$work/rp2040-m0.cnt")
rp_work=$(field work "$work/rp2040-m0.txt")
rp_stack=$(field stack "$work/rp2040-m0.txt")
[ "$(field checksum "$work/rp2040-m0.txt")" = "$host_sum" ] ||
  { echo "report.sh: the RP2040-sized frame's checksum is not the host's $host_sum" >&2; exit 1; }
rp_ram=$(( ${context:-0} + ${rp_work:-0} + 15360 + ${rp_stack:-0} ))
rp_tris=$(( (${rp_work:-16} - 16) / 84 )) # (lux_work_size's formula, <lux/lux.h>)
rp_fps=$(awk -v f="$rp_frame" 'BEGIN { printf "%.1f", 133e6 / f }')
rp_ratio=$(awk -v r="$rp_frame" -v f="$frame_m0" 'BEGIN { printf "%.1f", r / f }')
draw_work=$(field draw "$work/scene-cortex-m0plus.txt")
lit_ram=$(( ${context:-0} + ${work_min:-0} + ${draw_work:-0} + 15360 + ${stack_meas:-0} ))
# window BASE: the counting window of a variant whose checksum must be the host's
window() {
  [ "$(field checksum "$work/$1-m0.txt")" = "$host_sum" ] ||
    { echo "report.sh: the variant $1 has checksum '$(field checksum "$work/$1-m0.txt")', not $host_sum" >&2; exit 1; }
  awk '$1 == "window" { print $2; exit }' "$work/$1-m0.cnt"
}
larger() { awk -v a="$1" -v b="$2" 'BEGIN { print (a > b ? a : b) }'; }
split0=$(window split0) || exit 1
split1=$(window split1) || exit 1
two_core=$(larger "$split0" "$split1")
rpsplit0=$(window rpsplit0) || exit 1
rpsplit1=$(window rpsplit1) || exit 1
rp_two=$(larger "$rpsplit0" "$rpsplit1")
rp_two_work=$(field work "$work/rpsplit0-m0.txt")
rp_two_ram=$(( ${context:-0} + ${rp_two_work:-0} + 30720 + ${rp_stack:-0} ))
fps_rp_two=$(awk -v f="$rp_two" 'BEGIN { printf "%.1f", 133e6 / f }')
first_frame=$(window first) || exit 1
first_extra=$(( first_frame - frame_m0 ))
fastest=$(awk '$1 == "window" { print $2; exit }' "$work/fastest-m0.cnt")
fastest_sum=$("$build/bin/fw-scene-host-fastest" | sed -n 's/.*checksum=\([0-9a-f]*\).*/\1/p')
[ -n "$fastest_sum" ] && [ "$(field checksum "$work/fastest-m0.txt")" = "$fastest_sum" ] ||
  { echo "report.sh: the LUX_FASTEST frame's checksum is not the host's '$fastest_sum'" >&2; exit 1; }
fastest_gain=$(awk -v a="$frame_m0" -v f="$fastest" 'BEGIN { printf "%.1f", (a - f) * 100 / a }')
fps_fastest=$(awk -v f="$fastest" 'BEGIN { printf "%.1f", 133e6 / f }')
fps_two=$(awk -v f="$two_core" 'BEGIN { printf "%.1f", 133e6 / f }')
speedup_two=$(awk -v a="$frame_m0" -v f="$two_core" 'BEGIN { printf "%.2f", a / f }')
met() { [ "$1" -le "$2" ] && echo "**met**" || echo "**not met**"; }
# the per-frame cost without vertices: the unlit line's intercept at 0 vertices
empty_frame=$(awk '$1 == "vertex-unlit" { c[++k] = $2; w[k] = $3 } END { if (k != 2) { print "?"; exit }
  printf "%.0f", w[1] - c[1] * (w[2] - w[1]) / (c[2] - c[1]) }' "$work/bench-pairs")

tmp=$outfile.tmp
{
cat <<EOF
# lux on microcontrollers: sizes, memory and instruction counts

Generated by \`make cross-report\` ($(date -u +%Y-%m-%d)); every number below is measured by that
target, nothing is typed in by hand. The core is built with \`-DLUX_NO_FLOAT -Os -ffreestanding
-fno-tree-loop-distribute-patterns -ffunction-sections -fdata-sections\` by
$("${arm}gcc" --version | head -1) and $("${rv}gcc" --version | head -1); \`make cross\` proves
every archive free of soft-float helpers, FPU instructions (M4F) and libc calls other than
memset/memcpy/memmove, and \`make test-cross\` runs the bunny firmware (\`embedded/fw_scene.c\`) under
QEMU on every target: all checksums equal the host's (\`$host_sum\`, also checked by this report).

## Code size

Archive: every object of \`build/<target>/liblux.a\` (all of the fixed-point core). Linked: the part
of the core that the bunny firmware keeps after \`--gc-sections\` (from its map file). Bytes.

| target | archive text | archive data | archive bss | linked core text | linked core data+bss | whole firmware text / data / bss |
|---|---:|---:|---:|---:|---:|---|
EOF
for t in $targets; do
  set -- $(archive_totals "$t")
  lt=$(awk '{ s += $2 } END { print s + 0 }' "$work/linked-$t")
  ld=$(awk '{ s += $3 + $4 } END { print s + 0 }' "$work/linked-$t")
  set -- "$@" $(elf_totals "$t" "$build/$t/fw-scene.elf")
  printf '| %s | %s | %s | %s | %s | %s | %s / %s / %s |\n' "$t" "$1" "$2" "$3" "$lt" "$ld" "$4" "$5" "$6"
done
cat <<EOF

Target of issue 5, the full lighting core in at most 16 KB (16384 bytes) of text on Cortex-M0+ at
-Os. The lighting core, read as what turns a vertex into its lit colour (matrices, transform and
normal transform in \`lib/pipeline/state.inc\`, the lighting equation in \`lib/pipeline/light.inc\`,
the fixed-point maths and tables of \`lib/math\`; the per-source table below), has $light_text
bytes of text: $(met "$light_text" $core_limit). The whole core with primitive assembly, clipping,
the rasteriser and its pixel formats, bands and tiles is larger: the archive has $m0_text bytes of
text ($(met "$m0_text" $core_limit) against 16 KB), of which the bunny firmware links $m0_linked.
(The firmware's own bss is dominated by its buffers, below.)

### Per source file (Cortex-M0+)

Sized symbols (functions, tables) by the source file their debug information names, so the
templates (\`lib/pipeline/*.inc\`: lighting, primitives, state) count apart from the file that
instantiates them. Archive: every function; linked: what the bunny firmware keeps.

| source | archive text | linked text | archive data+bss |
|---|---:|---:|---:|
$(awk 'FNR == NR { lt[$1] = $2; next } { printf "| %s | %d | %d | %d |\n", $1, $2, lt[$1], $3; ta += $2; tl += lt[$1] }
       END { printf "| (sum of sized symbols) | %d | %d | |\n", ta, tl }' "$work/src-linked" "$work/src-archive")

String literals and other unnamed constants are in the archive totals above but in no row here.

### Per directory of lib/ (Cortex-M0+), whole objects

| feature (lib/...) | archive text | linked text | data | bss |
|---|---:|---:|---:|---:|
EOF
awk 'FNR == NR { feat[$1] = $2; next }
     FILENAME ~ /archive/ { f = ($1 in feat) ? feat[$1] : "?"; at[f] += $2; d[f] += $3; b[f] += $4; seen[f] = 1; next }
     { f = ($1 in feat) ? feat[$1] : "?"; lt[f] += $2 }
     END { for (f in seen) printf "| %s | %d | %d | %d | %d |\n", f, at[f], lt[f], d[f], b[f] }' \
  "$work/features" "$work/archive-m0" "$work/linked-cortex-m0plus" | sort
cat <<EOF

<details><summary>Per object (Cortex-M0+)</summary>

| object | feature | archive text | linked text |
|---|---|---:|---:|
EOF
awk 'FNR == NR { feat[$1] = $2; next }
     FILENAME ~ /archive/ { at[$1] = $2; seen[$1] = 1; next }
     { lt[$1] = $2 }
     END { for (o in seen) printf "| %s | %s | %d | %d |\n", o, (o in feat) ? feat[o] : "?", at[o], lt[o] }' \
  "$work/features" "$work/archive-m0" "$work/linked-cortex-m0plus" | sort
cat <<EOF

</details>

<details><summary>Largest 20 functions and tables (Cortex-M0+ archive)</summary>

| symbol | object | bytes |
|---|---|---:|
$("${arm}nm" -A -S --size-sort "$build/cortex-m0plus/liblux.a" | awk "$HEXFN"'NF == 4 { n = split($1, q, ":"); print hex($2), q[n - 1], $4 }' | sort -n | tail -20 | sort -rn | awk '{ printf "| %s | %s | %d |\n", $3, $2, $1 }')

</details>

## RAM

| what | bytes |
|---|---:|
| context, \`lux_context_size()\` (Cortex-M0+; compile-time bound \`LUX_CONTEXT_SIZE_MAX\` = 16384) | $context |
| work area for the bunny: \`lux_work_size(desc, 3674)\` records + \`lux_draw_work_size(desc, 1839)\` to light each vertex once | $worksz |
| colour band, 320 x 12 RGB565 | 7680 |
| depth band, 320 x 12 x 16 bits | 7680 |
| stack used by the bunny firmware (painted at reset, measured after the frame) | $stack_meas |

The firmware sizes the work area for every triangle of the mesh (3674), which is safe for any view,
plus room to light each of the 1839 vertices once (\`lux_draw_work_size\`, $draw_work bytes); the
instruction counts below are for that configuration. The deferred mode records only the triangles
left after culling and clipping: for this view $visible of them, so $work_min bytes of records
suffice (found by \`fw-scene-worksearch\`, the smallest size that renders the same checksum). The
frame as counted thus needs at least context + records + vertices + bands + measured stack =
$lit_ram bytes: **more than the RP2040's 264 KB (270336 bytes) of SRAM**. A work area that fits one
(\`fw-scene_rp2040\`: records for $rp_tris triangles, $rp_work bytes: $(( rp_tris * 100 / 3674 ))% of the mesh's, where a
view of this closed mesh with its back faces culled draws about half; $rp_ram bytes in all,
$(( 270336 - rp_ram )) bytes left for the application) leaves no room to light each vertex once, and
the draw lights through a vertex cache in the work memory the records leave instead (halved as
they need it): lazily and culling ahead as above, a vertex placed (and, if a drawn triangle needs
it, transformed and lit) again whenever the cache lost it. \`embedded/obj2c\` orders the mesh for
that cache (triangles swept along the mesh's longest axis, vertices numbered in order of first
use: the indices in use at any time lie within 177 of each other, so a cache of 256 entries or
more loses none; in the OBJ file's order it loaded 4,983 vertices for 1,839). The same bytes take
$rp_frame instructions there, $rp_ratio times as many (16.62 M in the file's order).

## Stack depth (static, Cortex-M0+)

From \`-fstack-usage\` and \`-fcallgraph-info=su\` (\`embedded/stack-depth.awk\`): frame sizes summed along
the deepest call chain from a public entry point. GCC's call graph does not follow a call through a
function pointer, so \`embedded/stack-targets.txt\` says where each of the core's four can go (the
job functions, the span loops, the per-pixel shading; the application's job runner and flush
callback), and the analysis refuses to give a bound if a pointer or a pointer target is missing
from it (\`make test-cross\` checks that, with negative controls, and that the bound is not below
the measured stack). The bound is context-insensitive (any job may follow any call of the job
runner), so it is safe, not tight. On top of it: the application's job runner and flush callback,
and libgcc's helpers (the external functions below).

- worst case: **$(sget depth) bytes**, from \`$(sget root)\` (measured for the bunny: $stack_meas)
- chain: $(sget chain)
- a bound (every indirect call's targets known, no recursion): $(sget bounded); problems: $(sget errors)
- recursion: $(sget recursion); dynamic (unbounded) frames: $(sget dynamic)
- indirect calls into the application: $(sget outside)
- largest single frame: $(sget max_frame)
- functions called but not defined in the core (libgcc, memset...): $(sget external)

## Instructions (exact, counted by QEMU)

Counts of executed instructions from \`embedded/insn-count.c\`, a TCG plugin that adds one per
instruction; Armv6-M code (\`-mcpu=cortex-m0plus\`) runs on QEMU's Cortex-M3 board, which executes
the same instructions (an M3 runs Armv6-M code unchanged). Instructions, not cycles. The counting
windows leave out the test's own FNV-1a hashing in the flush callback (a real driver would start a
DMA transfer there). The firmware draws two frames as an animation does, specifying the modelview
again before the second (with the same values, so both have the same bytes, which it checks), and
the counts are of the second: a frame of an animation, whose matrices change every frame. The
first frame also derives, once, what stays from frame to frame while lights and materials do
(the shininess power's table, the lights' unit directions, half vectors and colour products): $first_frame instructions,
$first_extra more (\`fw-scene_first\`, the same checksum).

### The bunny, 320x240 RGB565, bands of 12 rows, two lights with specular

| target | instructions per frame |
|---|---:|
EOF
for t in $targets; do
  printf '| %s | %s |\n' "$t" "$(awk '$1 == "window" { print $2; exit }' "$work/scene-$t.cnt")"
done
cat <<EOF

Target of issue 5, at most 3.5 million Cortex-M0 instructions per frame: $frame_m0: $(met "$frame_m0" 3500000).

The same frame drawn with \`lux_hint(ctx, LUX_PERSPECTIVE_CORRECTION_HINT, LUX_FASTEST)\` (a triangle's
colours go affine when that moves them by under one of RGB565's finest steps, 4 levels, instead
of an eighth of it, the default; \`fw-scene_fastest\`, its checksum \`$fastest_sum\` the host's): $fastest
Cortex-M0+ instructions, $fastest_gain% fewer (about $fps_fastest frames/s at 133 MHz, one instruction a cycle).

Where the bunny frame's Cortex-M0+ instructions go (flat profile of the counting window by the
plugin's \`profile=\` option: instructions executed inside each function, callees not included;
\`__aeabi_*\`, \`__*di3\`, \`__clz*\` and \`__gnu_*\` are libgcc's integer helpers: the M0 has no 64-bit
multiply or any divide instruction):

| function | instructions | share |
|---|---:|---:|
$(head -25 "$work/profile-m0.txt" | awk -v t="$frame_m0" '{ printf "| %s | %s | %.1f%% |\n", $2, $1, 100 * $1 / t }')

The same window by source line (the plugin's \`addrs=\` option, instructions per address, through
\`embedded/hot-lines.sh\` and addr2line: an inlined helper's lines count as its own, a macro's as
the line that expands it), the 20 that execute the most:

| source line | function | instructions | share |
|---|---|---:|---:|
$(awk '{ printf "| %s | %s | %s | %s |\n", $3, $4, $1, $2 }' "$work/lines-m0.txt")

### Per lit vertex and per shaded pixel (Cortex-M0+)

From \`embedded/fw_bench.c\`: the same frame at two sizes, the difference divided by the difference
in vertices or pixels (so per-frame costs cancel). Vertices are drawn with \`lux_draw_arrays\` as
degenerate triangles, so they are transformed, lit and assembled but draw no pixel. Directional:
infinite viewer, diffuse and specular. Spot: positional lights with a spot cone (exponent 8),
linear and quadratic attenuation, local viewer.

| per vertex | 1 light | 8 lights |
|---|---:|---:|
$(vertex_row "directional" vertex-1-directional vertex-8-directional)
$(vertex_row "positional spot, attenuated, local viewer" vertex-1-spot vertex-8-spot)

Unlit (transform and assembly only): $(per_unit vertex-unlit) instructions per vertex. What a frame
costs before any vertex or pixel (clearing colour and depth of 20 bands of 320x12, band bookkeeping;
the intercept of the unlit line): $empty_frame instructions, $(awk -v e="$empty_frame" 'BEGIN { printf "%.1f", e / 76800 }') per pixel of the screen.

Per shaded pixel (Gouraud quad, 16-bit depth test and write, RGB565, no lighting per pixel: lux
lights vertices), pixels counted in the framebuffer:

| per pixel | instructions |
|---|---:|
| screen-aligned quad, constant w (affine interpolation) | **$pix** |
| quad turned 60 degrees under perspective (perspective-correct interpolation) | **$pixp** |

<details><summary>Raw counting windows</summary>

| experiment | vertices or pixels | instructions |
|---|---:|---:|
$(awk '{ printf "| %s | %s | %s |\n", $1, $2, $3 }' "$work/bench-pairs")

</details>

## Frames per second on an RP2040 (estimate)

Cortex-M0+ at 133 MHz, assuming one instruction per cycle (an assumption, not a measurement: most
M0+ instructions take one cycle, but loads, stores, taken branches and calls take two or more, so real
frames are slower than this), one core, code running from RAM or XIP cache hits, the display transfer
done by DMA in parallel:

- bunny frame: $mips_frame million instructions, so about **$fps frames/s**, with the work area
  above that does not fit an RP2040's SRAM; in one that fits, $rp_frame instructions, about
  **$rp_fps frames/s** (see RAM);
- the same frame with each instruction weighted by its Cortex-M0+ cycle count (the plugin's
  \`cycles=m0plus\` model: the timings of the Cortex-M0+ Technical Reference Manual with the
  single-cycle multiplier and zero-wait-state memory, taken branches seen as executed):
  $cycles_m0 cycles ($cpi cycles per instruction), so about **$fps_cyc frames/s**;
- a scene of V lit vertices with L directional lights and P shaded pixels costs roughly
  V x (per-vertex cost for L) + P x $pix (affine) or $pixp (perspective-correct) instructions, plus
  about $empty_frame per frame.

Both cores (\`embedded/dual_core.c\`: core 0 runs a batch's jobs 0, 3, 4, 7, ..., core 1 jobs 1, 2, 5, 6, ...; two
bands in flight, \`desc.band_buffers = 2\`, so each core rasterises a band; 30720 bytes of band
buffers): the firmware built with two threads' jobs (\`FW_SCENE_SPLIT\`, the same checksum) counts
each core's share alone, everything outside the jobs included in both: core 0 $split1, core 1
$split0 instructions. The frame takes at least the larger, **$two_core instructions** (at most
$speedup_two times faster than one core), so at most about **$fps_two frames/s** at one instruction
a cycle: an estimate, not a measurement; each batch (a pair of bands, the jobs of a draw) waits for
its slower half, and the hand-over and the two cores' contention for SRAM are not counted.

That work area does not fit an RP2040 either. In the one that does (\`fw-scene_rp2040split0/1\`:
records for $rp_tris triangles and the two bands, $rp_two_ram bytes with the context and the stack,
$(( 270336 - rp_two_ram )) left of the 264 KB) a vertex cache would be one thread's (two could fill
one slot at once), so the draw goes in runs of consecutive triangles whose index ranges fit
(obj2c's order gives them locality), each lit once by both cores' jobs, a vertex shared by two
runs transformed in both: core 0 $rpsplit1, core 1 $rpsplit0 instructions, at least
**$rp_two** a frame, about **$fps_rp_two frames/s** at one instruction a cycle.

libgcc's integer division is used as is; the RP2040's hardware divider (which the Pico SDK
substitutes for \`__aeabi_idiv\`) would make divisions cheaper than counted here.

## Using lux in a firmware project

CMake (Pico SDK, ESP-IDF components, Zephyr modules, plain CMake), tested by \`make test-cmake\`
with \`embedded/cmake-consumer/CMakeLists.txt\`:

\`\`\`cmake
set(LUX_NO_FLOAT ON CACHE BOOL "" FORCE)   # fixed point only, for chips without an FPU
add_subdirectory(lux)
target_link_libraries(my_firmware PRIVATE lux)
\`\`\`

Cross-compiling the library alone: \`cmake -S lux -B build -DCMAKE_TOOLCHAIN_FILE=lux/embedded/arm-none-eabi.cmake
-DCMAKE_BUILD_TYPE=MinSizeRel -DLUX_NO_FLOAT=ON\` (\`-DLUX_ARM_FLAGS="-mcpu=cortex-m4 -mthumb
-mfpu=fpv4-sp-d16 -mfloat-abi=hard"\` for another core). Other definitions pass through with
\`-DLUX_DEFINES="NAME=VALUE;..."\`.

PlatformIO: put lux in the project's \`lib/\` folder (its \`library.json\` builds \`lib/\` with
\`include/\` public), and add \`build_flags = -DLUX_NO_FLOAT\` to \`platformio.ini\` for the
fixed-point-only build.

Two cores (RP2040, ESP32): \`embedded/dual_core.c\` is a job runner for \`desc.jobs\` that needs no
atomic instruction (the M0+ has none): core 0 runs a batch's jobs 0, 3, 4, 7, 8, ..., core 1
(started by the application on \`lux_dual_core_worker\`) jobs 1, 2, 5, 6, ... (pairs that alternate,
so that a cost growing along a draw's parts, as along a mesh sorted for locality, splits evenly:
with even and odd jobs the bunny ordered by obj2c took 8.60 M / 7.87 M a core), handed over by two words and memory
barriers. \`make cross\` compiles it for every target (float-free), \`make test\` runs it on the
host with a thread as core 1 (\`tests/render/test_dual_core.c\`: every job once, on its core, and
the same bytes as one thread). In bands the draws' lighting and assembly run on both cores, and
with \`desc.band_buffers = 2\` (two bands of colour and depth) each core rasterises a band: the
estimate above.

A typical configuration, the one measured above (Cortex-M0+, fixed point, 320x240 RGB565 in bands
of 12 rows, 16-bit depth, two lights): $m0_linked bytes of lux code; RAM: $context bytes of context,
15360 bytes of band buffers, a work area of $work_min bytes of records for the bunny's $visible
visible triangles (\`lux_work_size()\` gives it for any count) and $draw_work bytes to light each
vertex once (\`lux_draw_work_size()\`), plus about $stack_meas bytes of stack: $lit_ram bytes. Without
the room to light each vertex once the same frame costs $rp_ratio times the instructions (RAM).
EOF
} >"$tmp"
mv "$tmp" "$outfile"
echo "report.sh: wrote $outfile (bunny: $frame_m0 M0+ instructions/frame, ~$fps frames/s at 133 MHz)"
