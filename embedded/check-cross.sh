#!/bin/sh
# check-cross.sh BUILD "TARGETS": the checks of `make cross`, for each target's build/<t>/liblux.a:
#   1. no soft-float or float-conversion helper (and, on the Cortex-M4F, no FPU instruction);
#   2. nothing needed from outside but memset/memcpy/memmove and libgcc's integer helpers;
#   3. the negative controls, compiled like the core, are flagged, by the check meant to catch them:
#      negative/stray_float.c (a double literal) by the symbol check and negative/stray_libc.c (a
#      strlen call) by the libc check on every target, and on the M4F negative/stray_fpu.c (float
#      code, which calls no helper there) by the disassembly check.
build=$1
targets=$2
dir=$(dirname "$0")
fail=0
for t in $targets; do
  case $t in rv32*) p=${RV_PREFIX:-riscv64-unknown-elf-};; *) p=${ARM_PREFIX:-arm-none-eabi-};; esac
  fpu=; [ "$t" = cortex-m4f ] && fpu=--fpu
  if ! sh "$dir/check-no-float.sh" --prefix "$p" $fpu --libc "$build/$t/liblux.a"; then
    echo "cross: FAILED: $build/$t/liblux.a is not float-free and libc-free (above)" >&2
    fail=1
    continue
  fi
  neg=$build/$t/negative
  if sh "$dir/check-no-float.sh" --prefix "$p" $fpu "$neg/libstray_float.a" 2>"$neg/check.txt" ||
     ! grep -q 'soft-float or float-conversion helpers' "$neg/check.txt"; then
    cat "$neg/check.txt" >&2
    echo "cross: FAILED: the negative control $neg/libstray_float.a was not flagged by the symbol check" >&2
    fail=1
    continue
  fi
  what="negative control flagged ($(grep -c '(referenced)' "$neg/check.txt") helper references)"
  if sh "$dir/check-no-float.sh" --prefix "$p" --libc "$neg/libstray_libc.a" 2>"$neg/check_libc.txt" ||
     ! grep -q 'strlen' "$neg/check_libc.txt"; then
    cat "$neg/check_libc.txt" >&2
    echo "cross: FAILED: the negative control $neg/libstray_libc.a was not flagged by the libc check" >&2
    fail=1
    continue
  fi
  what="$what; libc negative control flagged (strlen)"
  if [ -n "$fpu" ]; then
    if sh "$dir/check-no-float.sh" --prefix "$p" --fpu "$neg/libstray_fpu.a" 2>"$neg/check_fpu.txt" ||
       ! grep -q 'FPU instructions' "$neg/check_fpu.txt"; then
      cat "$neg/check_fpu.txt" >&2
      echo "cross: FAILED: the negative control $neg/libstray_fpu.a was not flagged by the FPU check" >&2
      fail=1
      continue
    fi
    what="$what; FPU negative control flagged ($(grep -c ': v' "$neg/check_fpu.txt") FPU instructions)"
  fi
  echo "cross: $t: $build/$t/liblux.a float-free, libc-free; $what"
done
exit $fail
