/* The fixed-point functions of lib/math/fixed.c against a double-precision reference over tables
 * of ordinary and edge values (libfixmath's way): products, quotients, square roots, lengths,
 * powers (including bases above 1, which unnormalised normals produce) and sin/cos in degrees. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>

#include "math/fixed.h"

static double to_d(lux_fixed x) { return (double)x / 65536.0; }

static void check_close(const char *what, double got, double want, double tol)
{
    if (fabs(got - want) > tol)
        fail_msg("%s: got %.9f, want %.9f (tolerance %.3g)", what, got, want, tol);
}

static void test_mul_div_saturate(void **state)
{
    (void)state;
    assert_int_equal(lux__fx_mul(LUX_FX(1.5), LUX_FX(2.0)), LUX_FX(3.0));
    assert_int_equal(lux__fx_mul(LUX_FX(-1.5), LUX_FX(2.0)), LUX_FX(-3.0));
    assert_int_equal(lux__fx_mul(INT32_MAX, INT32_MAX), INT32_MAX);     /* saturates, no wrap */
    assert_int_equal(lux__fx_mul(INT32_MAX, -INT32_MAX), -INT32_MAX);
    assert_int_equal(lux__fx_div(LUX_FX(3.0), LUX_FX(2.0)), LUX_FX(1.5));
    assert_int_equal(lux__fx_div(LUX_FX(1.0), 0), INT32_MAX);
    assert_int_equal(lux__fx_div(LUX_FX(-1.0), 0), -INT32_MAX);
    assert_int_equal(lux__fx_div(0, 0), 0);
    assert_int_equal(lux__fx_div(LUX_FX(30000.0), LUX_FX(0.001)), INT32_MAX);
    /* rounding to nearest: 1/3 */
    assert_int_equal(lux__fx_div(LUX_FX(1.0), LUX_FX(3.0)), 21845);
    assert_int_equal(lux__fx_muldiv(LUX_FX(100.0), LUX_FX(100.0), LUX_FX(200.0)), LUX_FX(50.0));
    /* every sign combination rounds to nearest (the numerator's sign decides the rounding half):
     * -826761 / -283204 is 191320.07 in S15.16 units */
    assert_int_equal(lux__fx_div(-826761, -283204), 191320);
    assert_int_equal(lux__fx_div(826761, -283204), -191320);
    assert_int_equal(lux__fx_div(-826761, 283204), -191320);
    assert_int_equal(lux__fx_div(826761, 283204), 191320);
    for (int32_t a = -40; a <= 40; a++)
        for (int32_t b = -9; b <= 9; b++) {
            if (b == 0) continue;
            double exact = (double)a * 65536.0 / (double)b;
            assert_true(fabs((double)lux__fx_div(a, b) - exact) <= 0.5);
            assert_true(fabs((double)lux__fx_muldiv(a, 65536 * 3, b) - 3.0 * exact) <= 0.5);
        }
}

static void test_sqrt_rsqrt_length(void **state)
{
    (void)state;
    static const double xs[] = {1.0 / 65536, 0.0001, 0.01, 0.25, 0.5, 1, 2, 3, 10, 1000, 32767};
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
        lux_fixed x = (lux_fixed)lround(xs[i] * 65536.0);
        double xd = to_d(x);
        check_close("sqrt", to_d(lux__fx_sqrt(x)), sqrt(xd), 1.0 / 65536);
        if (xd >= 0.01) check_close("rsqrt", to_d(lux__fx_rsqrt(x)), 1.0 / sqrt(xd), 2e-5 * (1.0 / sqrt(xd) + 1));
    }
    assert_int_equal(lux__fx_sqrt(-5), 0);
    /* lengths without overflow even for the largest components */
    check_close("length", to_d(lux__fx_length3(LUX_FX(3.0), LUX_FX(4.0), LUX_FX(12.0))), 13.0, 1.0 / 65536);
    lux_fixed big = lux__fx_length3(INT32_MAX, INT32_MAX, 0);
    assert_int_equal(big, INT32_MAX); /* sqrt(2) * 32768 saturates, it does not wrap */
    check_close("length", to_d(lux__fx_length3(LUX_FX(20000.0), LUX_FX(-20000.0), 0)), sqrt(8e8), 1.0 / 32768);
    lux_fixed v[3] = {LUX_FX(0.001), LUX_FX(0.002), LUX_FX(-0.002)};
    assert_true(lux__fx_normalize3(v));
    /* against the direction of the rounded input (66, 131, -131) raw units */
    check_close("unit x", to_d(v[0]), 66.0 / sqrt(66.0 * 66 + 131.0 * 131 * 2), 2.0 / 65536);
    check_close("unit z", to_d(v[2]), -131.0 / sqrt(66.0 * 66 + 131.0 * 131 * 2), 2.0 / 65536);
    lux_fixed u[3] = {INT32_MAX, INT32_MAX, -INT32_MAX}; /* the largest vector: no overflow */
    assert_true(lux__fx_normalize3(u));
    check_close("unit big", to_d(u[0]), 1.0 / sqrt(3.0), 2.0 / 65536);
    lux_fixed z[3] = {0, 0, 0};
    assert_false(lux__fx_normalize3(z));
}

/* x^s: absolute error under 1/4 of an 8-bit level where the result is at most 1, relative 1e-3
 * above (bases over 1 come from unnormalised normals; GL lights them as they are). */
static void test_pow(void **state)
{
    (void)state;
    static const double ss[] = {0, 0.5, 1, 2, 5, 10, 25, 32, 64, 100, 128};
    double worst = 0;
    for (size_t k = 0; k < sizeof ss / sizeof ss[0]; k++) {
        lux_fixed s = (lux_fixed)lround(ss[k] * 65536.0);
        for (int i = 0; i <= 2200; i++) {
            lux_fixed x = (lux_fixed)(i * 60); /* 0 .. 2.01 */
            double want = pow(to_d(x), to_d(s)), got = to_d(lux__fx_pow(x, s));
            if (want > 32767) continue;
            double err = want <= 1 ? fabs(got - want) : fabs(got - want) / want;
            if (want <= 1 && err > worst) worst = err;
            if (err > (want <= 1 ? 0.25 / 255 : 1e-3))
                fail_msg("pow(%.6f, %g) = %.9f, want %.9f", to_d(x), ss[k], got, want);
        }
    }
    print_message("largest error of x^s for results in [0, 1]: %.2e (1/255 = %.2e)\n", worst, 1.0 / 255);
    assert_int_equal(lux__fx_pow(0, 0), LUX_FIXED_ONE);           /* GL: 0^0 = 1 */
    assert_int_equal(lux__fx_pow(0, LUX_FX(3.0)), 0);
    assert_int_equal(lux__fx_pow(LUX_FX(2.0), LUX_FX(128.0)), INT32_MAX); /* saturates */
    check_close("2^10", to_d(lux__fx_pow(LUX_FX(2.0), LUX_FX(10.0))), 1024.0, 1.0);
}

static void test_sincos(void **state)
{
    (void)state;
    for (int i = -7200; i <= 7200; i += 7) {
        double deg = i / 10.0;
        lux_fixed s, c;
        lux__fx_sincos_deg((lux_fixed)lround(deg * 65536.0), &s, &c);
        double r = to_d((lux_fixed)lround(deg * 65536.0)) * 3.14159265358979323846 / 180.0;
        check_close("sin", to_d(s), sin(r), 2.0 / 65536);
        check_close("cos", to_d(c), cos(r), 2.0 / 65536);
    }
    lux_fixed s, c;
    lux__fx_sincos_deg(LUX_FX(90.0), &s, &c);
    assert_int_equal(s, LUX_FIXED_ONE);
    assert_int_equal(c, 0); /* exact: a 90-degree spot cutoff keeps the vertices on its edge */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mul_div_saturate),
        cmocka_unit_test(test_sqrt_rsqrt_length),
        cmocka_unit_test(test_pow),
        cmocka_unit_test(test_sincos),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
