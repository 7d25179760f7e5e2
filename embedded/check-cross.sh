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
  # flagged CONTROL OUT PATTERN CHECK FLAGS...: the check must fail on the control, saying PATTERN
  flagged() {
    c=$1 o=$2 pat=$3 what_check=$4
    shift 4
    if sh "$dir/check-no-float.sh" --prefix "$p" "$@" "$neg/$c" 2>"$neg/$o" || ! grep -q "$pat" "$neg/$o"; then
      cat "$neg/$o" >&2
      echo "cross: FAILED: the negative control $neg/$c was not flagged by the $what_check check" >&2
      return 1
    fi
  }
  flagged libstray_float.a check.txt 'soft-float or float-conversion helpers' symbol $fpu || { fail=1; continue; }
  what="negative control flagged ($(grep -c '(referenced)' "$neg/check.txt") helper references)"
  flagged libstray_libc.a check_libc.txt strlen libc --libc || { fail=1; continue; }
  what="$what; libc negative control flagged (strlen)"
  if [ -n "$fpu" ]; then
    flagged libstray_fpu.a check_fpu.txt 'FPU instructions' FPU --fpu || { fail=1; continue; }
    what="$what; FPU negative control flagged ($(grep -c ': v' "$neg/check_fpu.txt") FPU instructions)"
  fi
  echo "cross: $t: $build/$t/liblux.a float-free, libc-free; $what"
done
exit $fail
