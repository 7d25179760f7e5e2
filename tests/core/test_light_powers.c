/* The specular and spot powers x^s as the lighting loop evaluates them (chosen once per state
 * change: x, repeated squaring for an integer exponent, the fixed-point shininess table, or S_POW),
 * against pow() in double on the inputs the context sees (S15.16-quantised on the fixed context):
 * a sweep of shininess and spot exponents, integer and not, over the angles where x^s matters. GL
 * 1.5, section 2.14.1: specular (n.h)^s, spot (-L.d)^e. Tolerances as test_lighting_edges.c. */
#include "util.h"

#include <math.h>
#include <stdio.h>

#define PI 3.14159265358979323846

static const double exponents[] = {0, 0.5, 1, 1.5, 2, 2.5, 3, 5, 7.3, 10, 16, 20.25, 32, 50.5, 64, 88.2, 100, 127, 128};
#define N_EXPONENTS ((int)(sizeof exponents / sizeof exponents[0]))

static double q(double v)
{
    return tu_numeric == LUX_FIXED ? tu_q16(v) : (double)(float)v;
}

static double tol_for(double s)
{
    return tu_numeric == LUX_FIXED ? TU_TOL_FIXED : TU_TOL_FLOAT * (s > 16 ? s / 16 : 1);
}

static void norm3(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= l; v[1] /= l; v[2] /= l;
}

/* x^s with the half angle where x^s falls from 1 to about 1e-4, 40 angles */
static double angle_for(double s, int i)
{
    double xmin = s > 0 ? pow(1e-4, 1 / s) : 0;
    return acos(1 - (1 - xmin) * i / 39.0);
}

/* Directional light at 2a (< 90 degrees) from the normal, infinite viewer: n.h = cos a; specular
 * only. */
static void test_shininess_sweep(void **state)
{
    double worst = 0;
    int bad = 0;
    (void)state;
    for (int e = 0; e < N_EXPONENTS; e++) {
        double s = exponents[e];
        lux_context *ctx = tu_open(&tu_fb0, 8, 8);
        tu_dark(ctx);
        lux_enable(ctx, LUX_LIGHT0);
        tu_light4(ctx, 0, LUX_SPECULAR, 1, 1, 1, 1);
        tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, 1, 1, 1, 1);
        lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, (float)s);
        for (int i = 0; i < 40; i++) {
            double a = angle_for(s, i), p[3] = {sin(2 * a), 0, cos(2 * a)}, h[3];
            float f[4], b[4];
            if (a > 44 * PI / 180) continue; /* n.L > 0: the specular term is there */
            tu_light4(ctx, 0, LUX_POSITION, p[0], p[1], p[2], 0);
            tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
            for (int k = 0; k < 3; k++) h[k] = q(p[k]);
            norm3(h);
            h[2] += 1;
            norm3(h);
            double expect = s == 0 ? 1 : pow(h[2], q(s)), d = fabs(f[0] - expect);
            if (d > worst) worst = d;
            if (!(d <= tol_for(s))) {
                if (bad++ < 10)
                    print_message("  FAIL shininess %g at n.h = %.6f: expected %.6f, got %.6f\n", s, h[2], expect, f[0]);
            }
        }
    }
    print_message("[ %s ] shininess sweep: largest difference %.3g (%.3f/255)\n", tu_numeric_label(), worst,
                  worst * 255);
    assert_int_equal(bad, 0);
}

/* Spot light above the vertex pointing down, the vertex seen at angle a off the axis: -L.d =
 * cos a; diffuse on the normal towards the light, so the colour is the spot factor times n.L. */
static void test_spot_sweep(void **state)
{
    double worst = 0;
    int bad = 0;
    (void)state;
    for (int e = 0; e < N_EXPONENTS; e++) {
        double s = exponents[e];
        lux_context *ctx = tu_open(&tu_fb0, 8, 8);
        tu_dark(ctx);
        lux_enable(ctx, LUX_LIGHT0);
        tu_light4(ctx, 0, LUX_DIFFUSE, 1, 1, 1, 1);
        tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 1, 1, 1, 1);
        tu_light4(ctx, 0, LUX_POSITION, 0, 0, 4, 1);
        tu_light4(ctx, 0, LUX_SPOT_DIRECTION, 0, 0, -1, 0);
        tu_light1(ctx, 0, LUX_SPOT_CUTOFF, 89);
        tu_light1(ctx, 0, LUX_SPOT_EXPONENT, s);
        for (int i = 0; i < 40; i++) {
            double a = angle_for(s, i);
            if (a > 88 * PI / 180) continue;
            double v[3] = {4 * tan(a), 0, 0}, L[3];
            float f[4], b[4];
            for (int k = 0; k < 3; k++) L[k] = -q(v[k]);
            L[2] += 4;
            norm3(L);
            /* the normal along L: n.L = 1, only the spot factor remains */
            tu_lit(ctx, v[0], v[1], v[2], L[0], L[1], L[2], f, b);
            double c = L[2], expect = s == 0 ? 1 : pow(c, q(s)), d = fabs(f[0] - expect);
            if (d > worst) worst = d;
            if (!(d <= tol_for(s))) {
                if (bad++ < 10)
                    print_message("  FAIL spot exponent %g at cos %.6f: expected %.6f, got %.6f\n", s, c, expect, f[0]);
            }
        }
    }
    print_message("[ %s ] spot exponent sweep: largest difference %.3g (%.3f/255)\n", tu_numeric_label(), worst,
                  worst * 255);
    assert_int_equal(bad, 0);
}

/* Front and back shininess differ, then change: each face keeps its own power (the back face
 * shares the front's table only while both shininesses are equal). */
static void test_two_sided_shininess(void **state)
{
    static const double shin[][2] = {{16, 16}, {16, 64}, {100, 64}, {100, 100}, {7.5, 100}};
    (void)state;
    lux_context *ctx = tu_open(&tu_fb0, 8, 8);
    tu_dark(ctx);
    lux_enable(ctx, LUX_LIGHT0);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 1);
    tu_light4(ctx, 0, LUX_SPECULAR, 1, 1, 1, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, 1, 1, 1, 1);
    double a = 0.1, p[3] = {sin(2 * a), 0, cos(2 * a)}, h[3];
    tu_light4(ctx, 0, LUX_POSITION, p[0], p[1], p[2], 0);
    for (int k = 0; k < 3; k++) h[k] = q(p[k]);
    norm3(h);
    h[2] += 1;
    norm3(h);
    for (int t = 0; t < (int)(sizeof shin / sizeof shin[0]); t++) {
        float f[4], b[4];
        char what[64];
        lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, (float)shin[t][0]);
        lux_materialf(ctx, LUX_BACK, LUX_SHININESS, (float)shin[t][1]);
        /* front: normal towards the light; back: the same vertex with the normal turned away */
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        double ef = pow(h[2], q(shin[t][0])), eb = pow(h[2], q(shin[t][1]));
        snprintf(what, sizeof what, "front, shininess %g / %g", shin[t][0], shin[t][1]);
        tu_check_rgba(what, f, ef, ef, ef, -1, tol_for(shin[t][0]));
        tu_lit(ctx, 0, 0, 0, 0, 0, -1, f, b);
        snprintf(what, sizeof what, "back, shininess %g / %g", shin[t][0], shin[t][1]);
        tu_check_rgba(what, b, eb, eb, eb, -1, tol_for(shin[t][1]));
    }
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_shininess_sweep),
    cmocka_unit_test(test_spot_sweep),
    cmocka_unit_test(test_two_sided_shininess),
};

int main(void)
{
    int failed = 0;
    tu_set_numeric(LUX_FLOAT);
    failed += cmocka_run_group_tests_name("light powers (float context)", tests, NULL, NULL);
    tu_set_numeric(LUX_FIXED);
    failed += cmocka_run_group_tests_name("light powers (fixed context)", tests, NULL, NULL);
    return failed ? 1 : 0;
}
