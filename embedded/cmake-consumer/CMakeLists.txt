# A firmware project as a CMake user writes it (the test of `make test-cmake`): lux added with
# add_subdirectory and linked as `lux`; the firmware is embedded/fw_bench.c for the Cortex-M0+ on
# QEMU's MPS2 board, with the startup code, semihosting and linker script of embedded/.
cmake_minimum_required(VERSION 3.13)
project(lux_cmake_consumer C)

set(LUX_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../.." CACHE PATH "The lux source tree")
get_filename_component(EMB "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
add_subdirectory("${LUX_SOURCE_DIR}" lux)

add_executable(fw-bench.elf
  ${EMB}/fw_bench.c ${EMB}/fw_common.c ${EMB}/semihost.c ${EMB}/fw_libc.c ${EMB}/startup_arm.c)
target_compile_options(fw-bench.elf PRIVATE -std=c99 -ffreestanding -fno-tree-loop-distribute-patterns
  -ffunction-sections -fdata-sections)
target_link_libraries(fw-bench.elf PRIVATE lux)
target_link_options(fw-bench.elf PRIVATE -nostdlib -nostartfiles -T${EMB}/mps2.ld -Wl,--gc-sections)
target_link_libraries(fw-bench.elf PRIVATE gcc)
