#!/bin/sh
# test-cross.sh BUILD "TARGETS" "TARGET=MACHINE ...": the bunny firmware's framebuffer checksum on
# every emulated target must equal the host build's (and the host LUX_NO_FLOAT build's).
build=$1
targets=$2
machines=$3
dir=$(dirname "$0")

checksum() { sed -n 's/.*checksum=\([0-9a-f]\{16\}\).*/\1/p' "$1"; }

out=$build/test-cross
mkdir -p "$out"
"$build/bin/fw-scene-host" >"$out/host.txt" || { cat "$out/host.txt"; echo "test-cross: FAILED: fw-scene-host" >&2; exit 1; }
ref=$(checksum "$out/host.txt")
[ -n "$ref" ] || { cat "$out/host.txt"; echo "test-cross: FAILED: no checksum from fw-scene-host" >&2; exit 1; }
echo "test-cross: host          $(cat "$out/host.txt")"
"$build/host-nofloat/fw-scene" >"$out/host-nofloat.txt" || { cat "$out/host-nofloat.txt"; echo "test-cross: FAILED: host LUX_NO_FLOAT build" >&2; exit 1; }
fail=0
if [ "$(checksum "$out/host-nofloat.txt")" != "$ref" ]; then
  echo "test-cross: FAILED: host LUX_NO_FLOAT checksum $(checksum "$out/host-nofloat.txt") != $ref" >&2
  fail=1
fi
for t in $targets; do
  m=$(printf '%s\n' $machines | sed -n "s/^$t=//p")
  if sh "$dir/run-qemu.sh" "$m" "$build/$t/fw-scene.elf" >"$out/$t.txt" 2>"$out/$t.err"; then
    got=$(checksum "$out/$t.txt")
    printf 'test-cross: %-13s %s (qemu -M %s)\n' "$t" "$(cat "$out/$t.txt")" "$m"
    if [ "$got" != "$ref" ]; then
      echo "test-cross: FAILED: $t checksum '$got' != host $ref" >&2
      fail=1
    fi
  else
    rc=$?
    cat "$out/$t.txt" "$out/$t.err" >&2
    echo "test-cross: FAILED: $t firmware exited with $rc under qemu -M $m" >&2
    fail=1
  fi
done
# same_bytes ELF NAME WHAT: a Cortex-M0+ variant of the bunny firmware (if built) must give the
# host's bytes
same_bytes() {
  [ -f "$1" ] || return 0
  if sh "$dir/run-qemu.sh" mps2-an385 "$1" >"$out/$2.txt" 2>"$out/$2.err" && [ "$(checksum "$out/$2.txt")" = "$ref" ]; then
    echo "test-cross: cortex-m0plus, $3: checksum $ref"
  else
    cat "$out/$2.txt" "$out/$2.err" >&2
    echo "test-cross: FAILED: $3 ($(basename "$1")) is not the host's $ref" >&2
    fail=1
  fi
}
# the frame with two threads' jobs (the two-core estimate's firmware), also in an RP2040-sized
# work area (drawn in runs); the work area that fits an RP2040 on one thread (the vertex cache's
# path); the variant that counts the first of its two frames
for v in 0 1; do
  same_bytes "$build/cortex-m0plus/fw-scene_split$v.elf" "split$v" "jobs for two threads (split $v)"
  same_bytes "$build/cortex-m0plus/fw-scene_rp2040split$v.elf" "rpsplit$v" "two threads in an RP2040-sized work area (split $v)"
done
same_bytes "$build/cortex-m0plus/fw-scene_rp2040.elf" rp2040 "work area that fits an RP2040 (vertex cache)"
same_bytes "$build/cortex-m0plus/fw-scene_first.elf" first "the first frame counted"
# programs whose checksum on every target must be the host's: the span loops and the whole small
# triangles (on the Cortex-M0+ in assembly) on random small triangles, LESS and LEQUAL, in a
# viewport inside the frame and in bands; the fixed-point kernels with Armv6-M assembly (sums,
# divisions, dot and reciprocal products, the projection) on random operands, each result also
# checked against a reference in the program
host_bytes() { # program what
  "$build/bin/$1-host" >"$out/$1-host.txt" || { cat "$out/$1-host.txt"; echo "test-cross: FAILED: $1-host" >&2; exit 1; }
  ref_prog=$(checksum "$out/$1-host.txt")
  for t in $targets; do
    m=$(printf '%s\n' $machines | sed -n "s/^$t=//p")
    if [ -n "$ref_prog" ] && sh "$dir/run-qemu.sh" "$m" "$build/$t/$1.elf" >"$out/$1-$t.txt" 2>"$out/$1-$t.err" &&
       [ "$(checksum "$out/$1-$t.txt")" = "$ref_prog" ]; then
      echo "test-cross: $t $2: checksum $ref_prog (host's)"
    else
      cat "$out/$1-host.txt" "$out/$1-$t.txt" "$out/$1-$t.err" >&2 2>/dev/null
      echo "test-cross: FAILED: $t $1 is not the host's '$ref_prog'" >&2
      fail=1
    fi
  done
}
host_bytes fw-spans "span and small-triangle loops, LESS, LEQUAL, an inner viewport and bands"
host_bytes fw-math "fixed-point kernels (sums, divisions, dot and reciprocal products, projections), each the reference's"
# the frame drawn with lux_hint(LUX_PERSPECTIVE_CORRECTION_HINT, LUX_FASTEST): the host's bytes too,
# and not the default's (the hint reaches the firmware's frame)
elf=$build/cortex-m0plus/fw-scene_fastest.elf
"$build/bin/fw-scene-host-fastest" >"$out/host-fastest.txt" || { cat "$out/host-fastest.txt"; echo "test-cross: FAILED: fw-scene-host-fastest" >&2; exit 1; }
ref_fast=$(checksum "$out/host-fastest.txt")
if [ -n "$ref_fast" ] && [ "$ref_fast" != "$ref" ] && sh "$dir/run-qemu.sh" mps2-an385 "$elf" >"$out/fastest.txt" 2>"$out/fastest.err" &&
   [ "$(checksum "$out/fastest.txt")" = "$ref_fast" ]; then
  echo "test-cross: cortex-m0plus, LUX_FASTEST perspective hint: checksum $ref_fast (host's; the default's is $ref)"
else
  cat "$out/host-fastest.txt" "$out/fastest.txt" "$out/fastest.err" >&2 2>/dev/null
  echo "test-cross: FAILED: the LUX_FASTEST frame (fw-scene_fastest) is not the host's '$ref_fast', or equals the default's" >&2
  fail=1
fi
# the static stack bound (Cortex-M0+): every indirect call's targets known (embedded/stack-targets.txt),
# no recursion, and not below what the bunny firmware measured (painted stack); the analysis must
# also refuse a table that forgets a pointer (negative controls)
ci=$(find "$build/cortex-m0plus/lib" -name '*.ci' | sort)
table=$dir/stack-targets.txt
if awk -v targets="$table" -f "$dir/stack-depth.awk" $ci >"$out/stack.txt"; then
  bound=$(sed -n 's/^depth //p' "$out/stack.txt")
  meas=$(sed -n 's/.* stack=\([0-9]*\).*/\1/p' "$out/cortex-m0plus.txt")
  if [ -n "$meas" ] && [ "$meas" -le "$bound" ]; then
    echo "test-cross: static stack bound $bound bytes (Cortex-M0+ core), measured $meas"
  else
    echo "test-cross: FAILED: static stack bound '$bound' below the measured '$meas'" >&2
    fail=1
  fi
else
  cat "$out/stack.txt" >&2
  echo "test-cross: FAILED: no static stack bound" >&2
  fail=1
fi
for drop in 'lib/raster/raster.c:span_phong ' 'lux__run_jobs ' 'root '; do
  grep -v "^$drop" "$table" >"$out/stack-neg.txt"
  if awk -v targets="$out/stack-neg.txt" -f "$dir/stack-depth.awk" $ci >"$out/stack-neg.out" ||
     ! grep -q '^errors .*[a-z]' "$out/stack-neg.out" || grep -q '^errors none' "$out/stack-neg.out"; then
    echo "test-cross: FAILED: the stack analysis accepted a table without '$drop'" >&2
    fail=1
  fi
done
[ $fail = 0 ] && echo "test-cross: every target's checksum equals the host's ($ref)"
exit $fail
