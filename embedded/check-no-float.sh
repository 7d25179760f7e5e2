#!/bin/sh
# check-no-float.sh: prove that archives or linked ELF files contain no floating point.
#
#   check-no-float.sh [--prefix arm-none-eabi-] [--fpu] [--libc] [--quiet] FILE...
#
# Always: every symbol (defined or undefined, `nm -A -P`) is matched against the soft-float and
#   float-conversion helper names of libgcc and the Arm run-time ABI (the expressions are those of
#   ../shared/embedded-notes.md); any match fails, naming the object and the symbol.
# --fpu: also disassemble (`objdump -d`) and fail on any FPU instruction (mnemonics v..., as the
#   Cortex-M4F's FPv4-SP instructions all are), naming the object, function and instruction.
# --libc: archives only: the symbols the archive needs from outside itself may only be
#   memset/memcpy/memmove and libgcc's integer helpers (listed below); anything else fails.
# Exit status 0 when every file is clean, 1 otherwise.
prefix=
fpu=0
libc=0
quiet=0
while [ $# -gt 0 ]; do
  case $1 in
    --prefix) prefix=$2; shift 2;;
    --fpu) fpu=1; shift;;
    --libc) libc=1; shift;;
    --quiet) quiet=1; shift;;
    --) shift; break;;
    -*) echo "check-no-float.sh: unknown option $1" >&2; exit 2;;
    *) break;;
  esac
done
[ $# -gt 0 ] || { echo "usage: check-no-float.sh [--prefix P] [--fpu] [--libc] [--quiet] FILE..." >&2; exit 2; }

FLOAT_RE='^__aeabi_(f|d|cf|cd|h2f|f2h|d2h|[iu]?i2[fd]|u?l2[fd]|ui2[fd])|^__gnu_(f2h|h2f|d2h)_|^__[a-z]*(sf|df|tf|xf|hf|bf)[0-9]*$|^__(fix|fixuns)(sf|df|tf|xf|hf|bf)(si|di|ti)$|^__(mul|div)(sc|dc|tc|xc)3$'
# libgcc's integer helpers: 64-bit and 32-bit multiply, divide, shift, compare and bit counting (Arm
# run-time ABI names and generic libgcc names), Thumb-1 switch tables.
INT_RE='^(__aeabi_(lmul|ldivmod|uldivmod|idiv|uidiv|idivmod|uidivmod|llsl|llsr|lasr|lcmp|ulcmp)|__(u?(div|mod)[sd]i3|udivmod[sd]i4|divmod[sd]i4|muldi3|mulsi3|clz[sd]i2|ctz[sd]i2|ffs[sd]i2|popcount[sd]i2|parity[sd]i2|ash[lr]di3|lshrdi3|bswap[sd]i2|cmpdi2|ucmpdi2|negdi2)|__gnu_thumb1_case_(sqi|uqi|shi|uhi|si))$'
LIBC_OK_RE='^(memset|memcpy|memmove)$'

status=0
say() { [ $quiet = 1 ] || echo "$@" >&2; }

for f in "$@"; do
  [ -f "$f" ] || { echo "check-no-float.sh: $f: no such file" >&2; status=1; continue; }
  syms=$("${prefix}nm" -A -P "$f" 2>/dev/null) || { echo "check-no-float.sh: ${prefix}nm failed on $f" >&2; status=1; continue; }
  bad=$(printf '%s\n' "$syms" | awk -v re="$FLOAT_RE" '{ name = $2; if (name ~ re) print "  " $1 " " name " (" ($3 == "U" ? "referenced" : "defined") ")" }') ||
    { echo "check-no-float.sh: awk failed on $f" >&2; status=1; continue; }
  if [ -n "$bad" ]; then
    say "check-no-float.sh: $f: soft-float or float-conversion helpers:"
    say "$bad"
    status=1
  fi
  if [ $fpu = 1 ]; then
    bad=$("${prefix}objdump" -d "$f" | awk '
      /^In archive/ { next }
      /file format/ { obj = $1; sub(/:$/, "", obj); next }
      /^[0-9a-f]+ <.*>:$/ { fn = $2; next }
      /^ *[0-9a-f]+:\t/ { n = split($0, p, "\t"); if (n >= 3) { m = p[3]; sub(/[ .].*/, "", m);
          if (m ~ /^v[a-z]/ && hits++ < 20) print "  " obj " " fn ": " p[3] (n >= 4 ? " " p[4] : "") } }') ||
      { echo "check-no-float.sh: objdump or awk failed on $f" >&2; status=1; continue; }
    if [ -n "$bad" ]; then
      say "check-no-float.sh: $f: FPU instructions (first 20):"
      say "$bad"
      status=1
    fi
  fi
  if [ $libc = 1 ]; then
    bad=$(printf '%s\n' "$syms" | awk -v ok="$LIBC_OK_RE" -v intre="$INT_RE" '
      $3 == "U" { need[$2] = $1 }
      $3 ~ /^[TDRBCVWtdrb]$/ { have[$2] = 1 }
      END { for (s in need) if (!(s in have) && s !~ ok && s !~ intre) print "  " need[s] " " s }') ||
      { echo "check-no-float.sh: awk failed on $f" >&2; status=1; continue; }
    if [ -n "$bad" ]; then
      say "check-no-float.sh: $f: needs symbols beyond memset/memcpy/memmove and integer helpers:"
      say "$bad"
      status=1
    fi
  fi
done
exit $status
