/* The libFuzzer entry point every target in tests/fuzz/ defines. Built either with
 * clang -fsanitize=fuzzer (libFuzzer's main) or with tests/fuzz/replay_main.c (any compiler:
 * replays files). A target reports a finding by abort() after printing what was wrong. */
#ifndef LUX_TESTS_FUZZ_H
#define LUX_TESTS_FUZZ_H
#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#endif
