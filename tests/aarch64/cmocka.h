/* The part of cmocka's interface that tests/core uses, for the AArch64 run (mk/host-aarch64.mk): Debian's
 * cross toolchain has no arm64 libcmocka, so the core tests are built against this header there
 * and run under qemu-aarch64. Same meaning as cmocka's: a failed assertion prints where and why
 * and ends that test (a longjmp back to the runner); the runner reports each test and returns the
 * number that failed. Host builds use the real cmocka. */
#ifndef LUX_TEST_CMOCKA_SHIM_H
#define LUX_TEST_CMOCKA_SHIM_H
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

typedef void (*CMUnitTestFunction)(void **state);
typedef int (*CMFixtureFunction)(void **state);
struct CMUnitTest {
    const char *name;
    CMUnitTestFunction test_func;
};
#define cmocka_unit_test(f) { #f, f }

/* one jump buffer for the binary (util.c fails too): weak, so both files' copies are one */
__attribute__((weak)) jmp_buf shim_test_env;

__attribute__((noreturn, format(printf, 3, 4))) static inline void shim_fail(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s:%d: ", file, line);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    longjmp(shim_test_env, 1);
}

#define fail() shim_fail(__FILE__, __LINE__, "fail()")
#define fail_msg(...) shim_fail(__FILE__, __LINE__, __VA_ARGS__)
#define print_message(...) printf(__VA_ARGS__)
#define assert_true(c) do { if (!(c)) shim_fail(__FILE__, __LINE__, "%s is false", #c); } while (0)
#define assert_false(c) do { if (c) shim_fail(__FILE__, __LINE__, "%s is true", #c); } while (0)
#define assert_null(p) do { if ((p) != NULL) shim_fail(__FILE__, __LINE__, "%s is not NULL", #p); } while (0)
#define assert_non_null(p) do { if ((p) == NULL) shim_fail(__FILE__, __LINE__, "%s is NULL", #p); } while (0)
/* as cmocka's: both sides as one unsigned integral type */
#define assert_int_equal(a, b)                                                                   \
    do {                                                                                         \
        unsigned long long shim_a_ = (unsigned long long)(a), shim_b_ = (unsigned long long)(b); \
        if (shim_a_ != shim_b_)                                                                  \
            shim_fail(__FILE__, __LINE__, "%s = %llu (0x%llx) != %s = %llu (0x%llx)", #a, shim_a_, shim_a_, #b, \
                      shim_b_, shim_b_);                                                         \
    } while (0)
#define assert_memory_equal(a, b, n) \
    do { if (memcmp((a), (b), (n)) != 0) shim_fail(__FILE__, __LINE__, "%s and %s differ", #a, #b); } while (0)
#define assert_memory_not_equal(a, b, n) \
    do { if (memcmp((a), (b), (n)) == 0) shim_fail(__FILE__, __LINE__, "%s and %s are equal", #a, #b); } while (0)
#define assert_string_equal(a, b) \
    do { if (strcmp((a), (b)) != 0) shim_fail(__FILE__, __LINE__, "\"%s\" != \"%s\"", (a), (b)); } while (0)
#define assert_string_not_equal(a, b) \
    do { if (strcmp((a), (b)) == 0) shim_fail(__FILE__, __LINE__, "\"%s\" == \"%s\"", (a), (b)); } while (0)

/* 1 when the test passed; a failure jumps back here (nothing this frame holds changes after setjmp) */
static inline int shim_run_one(const struct CMUnitTest *test, void *state)
{
    if (setjmp(shim_test_env) != 0) return 0;
    test->test_func(&state);
    return 1;
}

static inline int shim_run_group(const char *group, const struct CMUnitTest *tests, size_t count,
                                 CMFixtureFunction setup, CMFixtureFunction teardown)
{
    void *state = NULL;
    int failed = 0;
    if (setup && setup(&state) != 0) {
        fprintf(stderr, "[  ERROR   ] %s: group set-up failed\n", group);
        return (int)count;
    }
    for (size_t i = 0; i < count; i++) {
        printf("[ RUN      ] %s\n", tests[i].name);
        fflush(stdout);
        if (shim_run_one(&tests[i], state)) {
            printf("[       OK ] %s\n", tests[i].name);
        } else {
            printf("[  FAILED  ] %s\n", tests[i].name);
            failed++;
        }
    }
    if (teardown) teardown(&state);
    printf("[==========] %s: %zu test(s) run, %d failed.\n", group, count, failed);
    return failed;
}
#define cmocka_run_group_tests_name(name, tests, setup, teardown) \
    shim_run_group(name, tests, sizeof(tests) / sizeof((tests)[0]), setup, teardown)
#define cmocka_run_group_tests(tests, setup, teardown) \
    shim_run_group(#tests, tests, sizeof(tests) / sizeof((tests)[0]), setup, teardown)

#endif
