#!/bin/sh
# hot-lines.sh ELF ADDRS [N]: the N source lines (default 40) that executed the most instructions,
# from the per-address counts of embedded/insn-count.c's addrs= option, with the function each is
# in (addr2line's innermost inlined function and line: an inlined helper's lines count apart).
#
#   sh embedded/run-qemu.sh mps2-an385 build/cortex-m0plus/fw-scene.elf \
#       "build/embedded/insn-count.so,begin=0x..,end=0x..,addrs=/tmp/addrs.txt"
#   sh embedded/hot-lines.sh build/cortex-m0plus/fw-scene.elf /tmp/addrs.txt 30
#
# ADDR2LINE picks the tool (default arm-none-eabi-addr2line; riscv64-unknown-elf-addr2line for rv32).
set -eu
elf=$1
addrs=$2
n=${3:-40}
tool=${ADDR2LINE:-arm-none-eabi-addr2line}
[ -s "$addrs" ] || { echo "hot-lines.sh: $addrs is empty or missing" >&2; exit 1; }
total=$(awk '{ s += $2 } END { print s }' "$addrs")
# two lines per address from addr2line -f (function, file:line), joined with the address's count
awk '{ print "0x" $1 }' "$addrs" | "$tool" -e "$elf" -f | paste - - | paste - "$addrs" |
  awk -F '\t' -v total="$total" -v n="$n" '
    { split($3, ac, " "); line = $2; sub(/ \(discriminator [0-9]+\)/, "", line); sub(/^.*\/lib\//, "lib/", line)
      key = line "\t" $1; count[key] += ac[2] }
    END {
      for (k in count) print count[k] "\t" k
    }' | sort -t "$(printf '\t')" -k1,1nr | head -n "$n" |
  awk -F '\t' -v total="$total" '{ printf "%10d %5.2f%%  %-44s %s\n", $1, 100 * $1 / total, $2, $3 }'
