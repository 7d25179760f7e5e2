#!/bin/sh
# run-qemu.sh MACHINE ELF [PLUGIN_ARGS]: run a firmware ELF under QEMU with semihosting on stdio,
# no display, no serial; exit with the firmware's exit code (SYS_EXIT_EXTENDED). A run is killed
# after 60 s (QEMU_TIMEOUT) so a hung firmware fails instead of stalling CI.
machine=$1
elf=$2
plugin=$3
case $machine in
  virt) qemu=${QEMU_RV32:-qemu-system-riscv32}; extra="-bios none";;
  *) qemu=${QEMU_ARM:-qemu-system-arm}; extra=;;
esac
command -v "$qemu" >/dev/null 2>&1 || { echo "run-qemu.sh: $qemu not found (make deps)" >&2; exit 127; }
[ -n "$plugin" ] && extra="$extra -plugin $plugin"
exec timeout "${QEMU_TIMEOUT:-60}" "$qemu" -M "$machine" $extra -display none -monitor none \
  -serial none -chardev stdio,id=shc -semihosting-config enable=on,target=native,chardev=shc \
  -kernel "$elf"
