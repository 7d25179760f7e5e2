/* Lighting terms of the OpenGL 1.5 lighting equation (specification section 2.14.1), each against a
 * value computed here by hand in double precision, on a float and on a fixed-point context.
 *
 *   c = e_cm + a_cm * a_cs + sum_i att_i spot_i (a_cm a_cli + (n . VP_pli) d_cm d_cli
 *                                                + f_i (n . h_i)^s_rm s_cm s_cli)
 *
 * Most tests start from tu_dark(): lighting on, every light off, global ambient 0, material all 0,
 * so that only the term under test contributes. Light positions are set with the modelview at
 * identity (eye space = object space) unless the test is about that transformation. */
#include "util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

static double rad(double deg)
{
    return deg * PI / 180.0;
}

static void norm3(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= l;
    v[1] /= l;
    v[2] /= l;
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static lux_context *dark(void)
{
    lux_context *ctx = tu_open(&tu_fb0, 8, 8);
    tu_dark(ctx);
    return ctx;
}

/* ---- emission, ambient ------------------------------------------------------------------------ */

static void test_emission_only(void **state)
{
    lux_context *ctx = dark();
    float f[4], b[4];
    (void)state;
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, 0.3, 0.5, 0.7, 1);
    /* A light with black colours adds nothing. */
    lux_enable(ctx, LUX_LIGHT0);
    tu_light4(ctx, 0, LUX_DIFFUSE, 0, 0, 0, 1);
    tu_light4(ctx, 0, LUX_SPECULAR, 0, 0, 0, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("emission (0.3,0.5,0.7)", f, 0.3, 0.5, 0.7, 1.0);
    /* Emission is independent of the normal. */
    tu_lit(ctx, 1, 2, -3, 0, 0, -1, f, b);
    TU_CHECK("emission, normal away", f, 0.3, 0.5, 0.7, 1.0);
}

static void test_global_ambient(void **state)
{
    lux_context *ctx = dark();
    float f[4], b[4];
    (void)state;
    tu_model_ambient(ctx, 0.5, 0.25, 1.0, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, 0.4, 0.8, 0.6, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    /* a_cm * a_cs = (0.4*0.5, 0.8*0.25, 0.6*1.0) */
    TU_CHECK("global ambient", f, 0.2, 0.2, 0.6, 1.0);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, 0.1, 0, 0, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("global ambient + emission", f, 0.3, 0.2, 0.6, 1.0);
    /* a new global ambient after lighting has run: the derived scene colour follows it at once,
     * with nothing else changed in between (it once waited for the next light or material call) */
    tu_model_ambient(ctx, 1.0, 0.5, 0.0, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("global ambient changed after lighting", f, 0.5, 0.4, 0.0, 1.0);
}

static void test_per_light_ambient(void **state)
{
    lux_context *ctx = dark();
    float f[4], b[4];
    (void)state;
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, 0.4, 0.6, 0.8, 1);
    lux_enable(ctx, LUX_LIGHT0);
    tu_light4(ctx, 0, LUX_AMBIENT, 0.5, 1.0, 0.25, 1);
    tu_light4(ctx, 0, LUX_POSITION, 0, 0, 1, 0);
    /* Normal away from the light: n.L = -1, only the light's ambient term is left. */
    tu_lit(ctx, 0, 0, 0, 0, 0, -1, f, b);
    TU_CHECK("light0 ambient", f, 0.2, 0.6, 0.2, 1.0);
    lux_enable(ctx, (lux_enum)(LUX_LIGHT0 + 1));
    tu_light4(ctx, 1, LUX_AMBIENT, 0.25, 0, 0, 1);
    tu_light4(ctx, 1, LUX_DIFFUSE, 0, 0, 0, 1);
    tu_light4(ctx, 1, LUX_SPECULAR, 0, 0, 0, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, -1, f, b);
    TU_CHECK("light0 + light1 ambient", f, 0.2 + 0.1, 0.6, 0.2, 1.0);
    lux_disable(ctx, LUX_LIGHT0);
    tu_lit(ctx, 0, 0, 0, 0, 0, -1, f, b);
    TU_CHECK("light1 ambient only (light0 disabled)", f, 0.1, 0, 0, 1.0);
}

/* ---- diffuse ---------------------------------------------------------------------------------- */

static void test_diffuse_angles(void **state)
{
    static const double angles[] = {0, 30, 45, 60, 75, 89, 90, 120, 180};
    lux_context *ctx = dark();
    float f[4], b[4];
    char what[96];
    size_t i;
    (void)state;
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.8, 0.6, 0.4, 1);
    lux_enable(ctx, LUX_LIGHT0);
    tu_light4(ctx, 0, LUX_DIFFUSE, 1.0, 0.5, 0.25, 1);
    for (i = 0; i < sizeof angles / sizeof angles[0]; i++) {
        double a = rad(angles[i]), c = cos(a) > 0 ? cos(a) : 0;
        tu_light4(ctx, 0, LUX_POSITION, sin(a), 0, cos(a), 0);
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        snprintf(what, sizeof what, "diffuse, directional light at %g degrees", angles[i]);
        TU_CHECK(what, f, 0.8 * c, 0.3 * c, 0.1 * c, 1.0);
    }
    /* A directional light's position need not be unit length: VP_pli is its normalised direction. */
    tu_light4(ctx, 0, LUX_POSITION, 0, 3, 4, 0);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("diffuse, light direction (0,3,4): n.L = 0.8", f, 0.64, 0.24, 0.08, 1.0);
    /* Positional light: L from the vertex (1,0,0) to the light (4,0,4) is (0.6,0,0.8). */
    tu_light4(ctx, 0, LUX_POSITION, 4, 0, 4, 1);
    tu_lit(ctx, 1, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("diffuse, positional light: n.L = 0.8", f, 0.64, 0.24, 0.08, 1.0);
    /* A normal other than +z: n = (0.6,0.8,0), light along +y: n.L = 0.8. */
    tu_light4(ctx, 0, LUX_POSITION, 0, 1, 0, 0);
    tu_lit(ctx, 0, 0, 0, 0.6, 0.8, 0, f, b);
    TU_CHECK("diffuse, normal (0.6,0.8,0)", f, 0.64, 0.24, 0.08, 1.0);
}

/* ---- specular --------------------------------------------------------------------------------- */

/* (n.h)^s for a directional light l, normal n, and the unit vector v to the viewer. */
static double blinn(const double l_in[3], const double n[3], const double v[3], double s)
{
    double l[3], h[3];
    memcpy(l, l_in, sizeof l);
    norm3(l);
    h[0] = l[0] + v[0];
    h[1] = l[1] + v[1];
    h[2] = l[2] + v[2];
    norm3(h);
    return pow(dot3(n, h) > 0 ? dot3(n, h) : 0, s);
}

static double phong(const double l_in[3], const double n[3], const double v[3], double s)
{
    double l[3], r[3], nl, rv;
    memcpy(l, l_in, sizeof l);
    norm3(l);
    nl = dot3(n, l);
    r[0] = 2 * nl * n[0] - l[0];
    r[1] = 2 * nl * n[1] - l[1];
    r[2] = 2 * nl * n[2] - l[2];
    rv = dot3(r, v);
    return pow(rv > 0 ? rv : 0, s);
}

static lux_context *specular_setup(double s)
{
    lux_context *ctx = dark();
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, 1.0, 0.5, 0.25, 1);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, (float)s);
    lux_enable(ctx, LUX_LIGHT0);
    tu_light4(ctx, 0, LUX_DIFFUSE, 0, 0, 0, 1);
    tu_light4(ctx, 0, LUX_SPECULAR, 1, 1, 1, 1);
    return ctx;
}

static void test_specular_blinn_infinite_viewer(void **state)
{
    static const double shin[] = {0, 1, 10, 50, 128};
    const double l[3] = {0, 1, 1}, n[3] = {0, 0, 1}, v[3] = {0, 0, 1};
    float f[4], b[4];
    char what[96];
    size_t i;
    (void)state;
    for (i = 0; i < sizeof shin / sizeof shin[0]; i++) {
        lux_context *ctx = specular_setup(shin[i]);
        /* h = normalise((0,0.7071,0.7071) + (0,0,1)): n.h = cos(22.5 deg) = 0.92388 */
        double sp = blinn(l, n, v, shin[i]);
        tu_light4(ctx, 0, LUX_POSITION, l[0], l[1], l[2], 0);
        tu_lit(ctx, 0, 0, 0, n[0], n[1], n[2], f, b);
        snprintf(what, sizeof what, "Blinn specular, infinite viewer, shininess %g: %.6f", shin[i], sp);
        TU_CHECK(what, f, sp, 0.5 * sp, 0.25 * sp, 1.0);
        /* The infinite viewer does not depend on the vertex position. */
        tu_lit(ctx, 3, -2, -7, n[0], n[1], n[2], f, b);
        TU_CHECK(what, f, sp, 0.5 * sp, 0.25 * sp, 1.0);
    }
}

static void test_specular_blinn_local_viewer(void **state)
{
    const double l[3] = {0, 0, 1}, n[3] = {0, 0, 1};
    double v[3] = {-1, 0, 1}, sp;
    lux_context *ctx = specular_setup(10);
    float f[4], b[4];
    (void)state;
    tu_light4(ctx, 0, LUX_POSITION, 0, 0, 1, 0);
    /* Infinite viewer: h = (0,0,2) normalised, n.h = 1. */
    tu_lit(ctx, 1, 0, -1, n[0], n[1], n[2], f, b);
    TU_CHECK("Blinn specular, infinite viewer, n.h = 1", f, 1.0, 0.5, 0.25, 1.0);
    /* Local viewer: the vertex (1,0,-1) sees the eye along v = (-1,0,1)/sqrt 2: n.h = cos(22.5). */
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
    norm3(v);
    sp = blinn(l, n, v, 10);
    tu_lit(ctx, 1, 0, -1, n[0], n[1], n[2], f, b);
    TU_CHECK("Blinn specular, local viewer at vertex (1,0,-1)", f, sp, 0.5 * sp, 0.25 * sp, 1.0);
    /* Positional light at (0,2,0) and vertex (0,0,-2): L = (0,1,1)/sqrt 2, v = (0,0,1). */
    tu_light4(ctx, 0, LUX_POSITION, 0, 2, 0, 1);
    tu_light4(ctx, 0, LUX_DIFFUSE, 0.5, 0.5, 0.5, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.2, 0.2, 0.2, 1);
    {
        const double lp[3] = {0, 2, 2}, vz[3] = {0, 0, 1};
        double d = 0.1 * sqrt(0.5); /* (n.L) d_cm d_cli = 0.7071 * 0.2 * 0.5 */
        sp = blinn(lp, n, vz, 10);
        tu_lit(ctx, 0, 0, -2, n[0], n[1], n[2], f, b);
        TU_CHECK("positional light, local viewer: diffuse + specular", f, d + sp, d + 0.5 * sp,
                 d + 0.25 * sp, 1.0);
    }
}

static void test_specular_phong_option(void **state)
{
    const double l[3] = {0, 1, 1}, n[3] = {0, 0, 1}, vz[3] = {0, 0, 1};
    double v[3], sp;
    lux_context *ctx = specular_setup(10);
    float f[4], b[4];
    (void)state;
    tu_light4(ctx, 0, LUX_POSITION, l[0], l[1], l[2], 0);
    assert_false(lux_is_enabled(ctx, LUX_PHONG_SPECULAR));
    lux_enable(ctx, LUX_PHONG_SPECULAR);
    assert_true(lux_is_enabled(ctx, LUX_PHONG_SPECULAR));
    /* r = 2(n.L)n - L = (0,-0.7071,0.7071); r.v = 0.7071; 0.7071^10 = 1/32. */
    sp = phong(l, n, vz, 10);
    assert_true(fabs(sp - 1.0 / 32) < 1e-12);
    tu_lit(ctx, 0, 0, 0, n[0], n[1], n[2], f, b);
    TU_CHECK("Phong specular (r.v)^10, infinite viewer = 1/32", f, sp, 0.5 * sp, 0.25 * sp, 1.0);
    /* Local viewer, vertex (0.5,1,-1): v = -p normalised. */
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
    v[0] = -0.5;
    v[1] = -1;
    v[2] = 1;
    norm3(v);
    sp = phong(l, n, v, 10);
    tu_lit(ctx, 0.5, 1, -1, n[0], n[1], n[2], f, b);
    TU_CHECK("Phong specular, local viewer at (0.5,1,-1)", f, sp, 0.5 * sp, 0.25 * sp, 1.0);
    /* Back to Blinn-Phong. */
    lux_disable(ctx, LUX_PHONG_SPECULAR);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, 0.0f);
    sp = blinn(l, n, vz, 10);
    tu_lit(ctx, 0, 0, 0, n[0], n[1], n[2], f, b);
    TU_CHECK("Blinn again after disabling LUX_PHONG_SPECULAR", f, sp, 0.5 * sp, 0.25 * sp, 1.0);
}

static void test_no_specular_when_nl_not_positive(void **state)
{
    /* Shininess 0 makes (n.h)^0 = 1 wherever the term is not cut by f_i, so any leak shows fully. */
    lux_context *ctx = specular_setup(0);
    float f[4], b[4];
    int phong_on;
    (void)state;
    for (phong_on = 0; phong_on < 2; phong_on++) {
        const char *model = phong_on ? "Phong" : "Blinn";
        char what[96];
        if (phong_on)
            lux_enable(ctx, LUX_PHONG_SPECULAR);
        tu_light4(ctx, 0, LUX_POSITION, 0, 1, 1, 0);
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        snprintf(what, sizeof what, "%s, shininess 0, n.L > 0: full specular", model);
        TU_CHECK(what, f, 1.0, 0.5, 0.25, 1.0);
        tu_light4(ctx, 0, LUX_POSITION, 1, 0, 0, 0);
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        snprintf(what, sizeof what, "%s, n.L = 0: f_i = 0, no specular", model);
        TU_CHECK(what, f, 0, 0, 0, 1.0);
        tu_light4(ctx, 0, LUX_POSITION, 0, 1, -0.1, 0);
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        snprintf(what, sizeof what, "%s, n.L < 0 (n.h > 0): no specular", model);
        TU_CHECK(what, f, 0, 0, 0, 1.0);
    }
}

/* ---- attenuation ------------------------------------------------------------------------------ */

static void test_attenuation(void **state)
{
    static const struct {
        double k0, k1, k2, att;
    } cases[] = {
        {1, 0, 0, 1.0},           /* the default */
        {2, 0, 0, 0.5},           /* constant */
        {0, 1, 0, 0.5},           /* linear: 1 / (1 * d), d = 2 */
        {0, 0, 1, 0.25},          /* quadratic: 1 / d^2 */
        {1, 1, 1, 1.0 / 7},       /* 1 / (1 + 2 + 4) */
        {0.5, 0.25, 0.125, 1.0 / 1.5}, /* 1 / (0.5 + 0.5 + 0.5) */
        {0, 0, 0, 1.0},           /* 1 / 0: GL leaves it undefined, lux takes 1 (lux.h) */
    };
    float f[4], b[4];
    char what[128];
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        int w;
        for (w = 0; w < 2; w++) {
            lux_context *ctx = dark();
            /* unattenuated light term: ambient 0.4*0.5 + diffuse 0.5*1 + specular 0.1*1 = 0.8 */
            double att = w ? cases[i].att : 1.0, e = 0.05 + att * 0.8;
            tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, 0.05, 0.05, 0.05, 1);
            tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, 0.4, 0.4, 0.4, 1);
            tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.5, 0.5, 0.5, 1);
            tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, 0.1, 0.1, 0.1, 1);
            lux_enable(ctx, LUX_LIGHT0);
            tu_light4(ctx, 0, LUX_AMBIENT, 0.5, 0.5, 0.5, 1);
            tu_light4(ctx, 0, LUX_POSITION, 0, 0, 2, w ? 1 : 0);
            tu_light1(ctx, 0, LUX_CONSTANT_ATTENUATION, cases[i].k0);
            tu_light1(ctx, 0, LUX_LINEAR_ATTENUATION, cases[i].k1);
            tu_light1(ctx, 0, LUX_QUADRATIC_ATTENUATION, cases[i].k2);
            assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
            tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
            snprintf(what, sizeof what, "attenuation k=(%g,%g,%g), %s light at distance 2: att %.6f",
                     cases[i].k0, cases[i].k1, cases[i].k2, w ? "positional" : "directional (none)", att);
            TU_CHECK(what, f, e, e, e, 1.0);
        }
    }
}

/* ---- spot lights ------------------------------------------------------------------------------ */

/* Light at (0,0,2) pointing down -z; vertex (x,0,0), normal +z: cos(angle) = n.L = 2/sqrt(x^2+4). */
static lux_context *spot_setup(double cutoff, double exponent)
{
    lux_context *ctx = dark();
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, 0.4, 0.4, 0.4, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.5, 0.5, 0.5, 1);
    lux_enable(ctx, LUX_LIGHT0);
    tu_light4(ctx, 0, LUX_AMBIENT, 0.5, 0.5, 0.5, 1);
    tu_light4(ctx, 0, LUX_POSITION, 0, 0, 2, 1);
    tu_light4(ctx, 0, LUX_SPOT_DIRECTION, 0, 0, -1, 0);
    tu_light1(ctx, 0, LUX_SPOT_CUTOFF, cutoff);
    tu_light1(ctx, 0, LUX_SPOT_EXPONENT, exponent);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    return ctx;
}

static void spot_check(lux_context *ctx, double x, double cutoff, double exponent)
{
    double c = 2 / sqrt(x * x + 4), spot = c >= cos(rad(cutoff)) ? pow(c, exponent) : 0;
    double e = spot * (0.2 + 0.5 * c);
    float f[4], b[4];
    char what[128];
    tu_lit(ctx, x, 0, 0, 0, 0, 1, f, b);
    snprintf(what, sizeof what, "spot cutoff %g exponent %g, vertex at %.3f degrees off axis: spot %.6f",
             cutoff, exponent, acos(c) * 180 / PI, spot);
    TU_CHECK(what, f, e, e, e, 1.0);
}

static void test_spot_inside_outside(void **state)
{
    lux_context *ctx = spot_setup(30, 0);
    (void)state;
    spot_check(ctx, 0, 30, 0);                        /* on the axis */
    spot_check(ctx, 0.5, 30, 0);                      /* 14.04 degrees: inside */
    spot_check(ctx, 2 * tan(rad(29.9)), 30, 0);       /* just inside */
    spot_check(ctx, 2 * tan(rad(30.1)), 30, 0);       /* just outside: 0, ambient included */
    spot_check(ctx, 2, 30, 0);                        /* 45 degrees: outside */
    ctx = spot_setup(30, 2);
    spot_check(ctx, 0, 30, 2);
    spot_check(ctx, 0.5, 30, 2);                      /* (2/sqrt 4.25)^2 = 0.941176 */
    spot_check(ctx, 2 * tan(rad(29.9)), 30, 2);
    spot_check(ctx, 2, 30, 2);
    ctx = spot_setup(60, 20);
    spot_check(ctx, 1, 60, 20);
    spot_check(ctx, 3, 60, 20);
    /* spot and attenuation multiply: linear attenuation 0.5 at d = sqrt(0.25 + 4) */
    ctx = spot_setup(30, 2);
    tu_light1(ctx, 0, LUX_LINEAR_ATTENUATION, 0.5);
    {
        float f[4], b[4];
        double c = 2 / sqrt(4.25), att = 1 / (1 + 0.5 * sqrt(4.25)), e = att * c * c * (0.2 + 0.5 * c);
        tu_lit(ctx, 0.5, 0, 0, 0, 0, 1, f, b);
        TU_CHECK("spot exponent 2 times linear attenuation", f, e, e, e, 1.0);
    }
    ctx = spot_setup(180, 50); /* cutoff 180: no spot at all, whatever the exponent */
    {
        float f[4], b[4];
        double c = 2 / sqrt(9 + 4), e = 0.2 + 0.5 * c;
        tu_lit(ctx, 3, 0, 0, 0, 0, 1, f, b);
        TU_CHECK("cutoff 180 ignores the exponent", f, e, e, e, 1.0);
    }
}

static void test_spot_at_cutoff(void **state)
{
    /* Cutoff 90, exponent 0, light at the origin pointing down -z, vertex (1,0,0) with normal
     * (-1,0,0): P_pli V . s_dli = (1,0,0).(0,0,-1) = 0 = cos(90): on the cone, which GL counts as
     * inside (>=), so spot = 0^0 = 1 and the light is fully on: 0.4*0.5 + 0.5*1 = 0.7. Just behind
     * the cone (vertex (1,0,0.01)) the dot is negative: outside, 0. */
    lux_context *ctx = spot_setup(90, 0);
    float f[4], b[4];
    (void)state;
    tu_light4(ctx, 0, LUX_POSITION, 0, 0, 0, 1);
    tu_lit(ctx, 1, 0, 0, -1, 0, 0, f, b);
    TU_CHECK("spot exactly at cutoff 90 (inside, 0^0 = 1)", f, 0.7, 0.7, 0.7, 1.0);
    tu_lit(ctx, 1, 0, 0.01, -1, 0, 0, f, b);
    TU_CHECK("spot just outside cutoff 90", f, 0, 0, 0, 1.0);
}

/* ---- two-sided lighting ----------------------------------------------------------------------- */

static void test_two_sided(void **state)
{
    lux_context *ctx = dark();
    float f[4], b[4];
    (void)state;
    lux_enable(ctx, LUX_LIGHT0);
    tu_light4(ctx, 0, LUX_POSITION, 0, 0, 1, 0);
    tu_mat4(ctx, LUX_FRONT, LUX_DIFFUSE, 0.8, 0, 0, 1);
    tu_mat4(ctx, LUX_BACK, LUX_DIFFUSE, 0, 0.6, 0, 0.5);
    tu_mat4(ctx, LUX_BACK, LUX_EMISSION, 0, 0, 0.3, 1);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 1.0f);
    /* normal (0,0,-1) away from the light: front n.L = -1 -> 0; back uses -n = +z and the back
     * material: (0,0.6,0) diffuse + (0,0,0.3) emission, alpha 0.5 */
    tu_lit(ctx, 0, 0, 0, 0, 0, -1, f, b);
    TU_CHECK("two-sided, front of a face turned away", f, 0, 0, 0, 1.0);
    TU_CHECK("two-sided, back (back material, flipped normal)", b, 0, 0.6, 0.3, 0.5);
    /* normal toward the light: front lit, back dark (only its emission) */
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("two-sided, front of a face toward the light", f, 0.8, 0, 0, 1.0);
    TU_CHECK("two-sided, back of a face toward the light", b, 0, 0, 0.3, 0.5);
    /* Grazing normal at 60 degrees: front n.L = 0.5. */
    tu_lit(ctx, 0, 0, 0, 0, sin(rad(120)), cos(rad(120)), f, b);
    TU_CHECK("two-sided, back at 60 degrees", b, 0, 0.3, 0.3, 0.5);
    /* One-sided: GL computes only the front colour, used for both faces. */
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 0.0f);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("one-sided, front", f, 0.8, 0, 0, 1.0);
    TU_CHECK("one-sided: back = front colour", b, 0.8, 0, 0, 1.0);
}

/* ---- colour material -------------------------------------------------------------------------- */

typedef struct mat {
    double a[3], d[4], s[3], e[3];
} mat;

/* Light0 along +z, normal +z: n.L = n.h = 1, so c = e + a (0.2 + 0.3) + d 0.5 + s 0.25. */
static void cm_expect(const mat *m, double out[4])
{
    int k;
    for (k = 0; k < 3; k++) {
        out[k] = m->e[k] + m->a[k] * (0.2 + 0.3) + m->d[k] * 0.5 + m->s[k] * 0.25;
        out[k] = out[k] > 1 ? 1 : out[k]; /* the sum is clamped */
    }
    out[3] = m->d[3];
}

static lux_context *cm_setup(void)
{
    lux_context *ctx = dark();
    tu_model_ambient(ctx, 0.2, 0.2, 0.2, 1);
    lux_enable(ctx, LUX_LIGHT0);
    tu_light4(ctx, 0, LUX_POSITION, 0, 0, 1, 0);
    tu_light4(ctx, 0, LUX_AMBIENT, 0.3, 0.3, 0.3, 1);
    tu_light4(ctx, 0, LUX_DIFFUSE, 0.5, 0.5, 0.5, 1);
    tu_light4(ctx, 0, LUX_SPECULAR, 0.25, 0.25, 0.25, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, 0.01, 0.02, 0.03, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, 0.1, 0.2, 0.3, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.3, 0.2, 0.1, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, 0.4, 0.2, 0.6, 1);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 1.0f);
    lux_color4f(ctx, 0.25f, 0.5f, 0.75f, 0.625f);
    return ctx;
}

static void cm_base(mat *m)
{
    static const mat base = {{0.1, 0.2, 0.3}, {0.3, 0.2, 0.1, 1}, {0.4, 0.2, 0.6}, {0.01, 0.02, 0.03}};
    *m = base;
}

static void test_color_material_modes(void **state)
{
    static const lux_enum modes[] = {LUX_AMBIENT, LUX_DIFFUSE, LUX_SPECULAR, LUX_EMISSION,
                                     LUX_AMBIENT_AND_DIFFUSE};
    static const char *const names[] = {"AMBIENT", "DIFFUSE", "SPECULAR", "EMISSION", "AMBIENT_AND_DIFFUSE"};
    const double c[4] = {0.25, 0.5, 0.75, 0.625};
    float f[4], b[4];
    double e[4];
    char what[128];
    size_t i;
    mat m;
    (void)state;
    /* Disabled: the current colour is ignored. */
    {
        lux_context *ctx = cm_setup();
        cm_base(&m);
        cm_expect(&m, e);
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        TU_CHECK("colour material disabled", f, e[0], e[1], e[2], e[3]);
    }
    for (i = 0; i < sizeof modes / sizeof modes[0]; i++) {
        int k;
        lux_context *ctx = cm_setup();
        lux_color_material(ctx, LUX_FRONT_AND_BACK, modes[i]);
        lux_enable(ctx, LUX_COLOR_MATERIAL);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        cm_base(&m);
        for (k = 0; k < 3; k++) {
            if (modes[i] == LUX_AMBIENT || modes[i] == LUX_AMBIENT_AND_DIFFUSE)
                m.a[k] = c[k];
            if (modes[i] == LUX_DIFFUSE || modes[i] == LUX_AMBIENT_AND_DIFFUSE)
                m.d[k] = c[k];
            if (modes[i] == LUX_SPECULAR)
                m.s[k] = c[k];
            if (modes[i] == LUX_EMISSION)
                m.e[k] = c[k];
        }
        if (modes[i] == LUX_DIFFUSE || modes[i] == LUX_AMBIENT_AND_DIFFUSE)
            m.d[3] = c[3]; /* alpha comes from the diffuse colour, here the current colour */
        cm_expect(&m, e);
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        snprintf(what, sizeof what, "colour material FRONT_AND_BACK %s, front", names[i]);
        TU_CHECK(what, f, e[0], e[1], e[2], e[3]);
        /* back: normal -z flipped to +z, same material both sides */
        tu_lit(ctx, 0, 0, 0, 0, 0, -1, f, b);
        snprintf(what, sizeof what, "colour material FRONT_AND_BACK %s, back", names[i]);
        TU_CHECK(what, b, e[0], e[1], e[2], e[3]);
        /* The current colour is read when lighting: a new colour changes the result. */
        lux_color4f(ctx, 0, 0, 0, 1);
        for (k = 0; k < 3; k++) {
            if (modes[i] == LUX_AMBIENT || modes[i] == LUX_AMBIENT_AND_DIFFUSE)
                m.a[k] = 0;
            if (modes[i] == LUX_DIFFUSE || modes[i] == LUX_AMBIENT_AND_DIFFUSE)
                m.d[k] = 0;
            if (modes[i] == LUX_SPECULAR)
                m.s[k] = 0;
            if (modes[i] == LUX_EMISSION)
                m.e[k] = 0;
        }
        if (modes[i] == LUX_DIFFUSE || modes[i] == LUX_AMBIENT_AND_DIFFUSE)
            m.d[3] = 1;
        cm_expect(&m, e);
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        snprintf(what, sizeof what, "colour material %s after colour (0,0,0,1)", names[i]);
        TU_CHECK(what, f, e[0], e[1], e[2], e[3]);
    }
}

static void test_color_material_face(void **state)
{
    const double c[4] = {0.25, 0.5, 0.75, 0.625};
    double e_cm[4], e_base[4];
    float f[4], b[4];
    mat m;
    int k;
    (void)state;
    cm_base(&m);
    cm_expect(&m, e_base);
    for (k = 0; k < 4; k++)
        m.d[k] = c[k];
    cm_expect(&m, e_cm);
    {
        lux_context *ctx = cm_setup();
        lux_color_material(ctx, LUX_FRONT, LUX_DIFFUSE);
        lux_enable(ctx, LUX_COLOR_MATERIAL);
        /* Normal +z: the front is lit with the tracking front material. Normal -z: the back face
         * is lit with -n = +z (fully) and its own, unchanged, back material. */
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        TU_CHECK("colour material FRONT DIFFUSE: front tracks", f, e_cm[0], e_cm[1], e_cm[2], e_cm[3]);
        tu_lit(ctx, 0, 0, 0, 0, 0, -1, f, b);
        TU_CHECK("colour material FRONT DIFFUSE: back keeps its material", b, e_base[0], e_base[1],
                 e_base[2], e_base[3]);
    }
    {
        lux_context *ctx = cm_setup();
        lux_color_material(ctx, LUX_BACK, LUX_DIFFUSE);
        lux_enable(ctx, LUX_COLOR_MATERIAL);
        tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
        TU_CHECK("colour material BACK DIFFUSE: front keeps its material", f, e_base[0], e_base[1],
                 e_base[2], e_base[3]);
        tu_lit(ctx, 0, 0, 0, 0, 0, -1, f, b);
        TU_CHECK("colour material BACK DIFFUSE: back tracks", b, e_cm[0], e_cm[1], e_cm[2], e_cm[3]);
    }
}

/* ---- normals: normalize and rescale ----------------------------------------------------------- */

/* Light0 directional along +x, diffuse 0.25, material diffuse 0.8: colour = 0.2 * (n'.x) for the
 * eye-space normal n' (not renormalised unless asked: GL uses it as it is). GL 1.5 section 2.11.3:
 * n' = n M^-1 (upper 3x3); RESCALE_NORMAL multiplies by f = 1/sqrt(m31^2 + m32^2 + m33^2), the
 * third row of M^-1; NORMALIZE divides by |n'|. For M = scale(sx,sy,sz), M^-1 = diag(1/s), so
 * n' = (nx/sx, ny/sy, nz/sz) and f = sz. */
static void normal_case(double sx, double sy, double sz, double nx, double ny, double nz)
{
    static const char *const modes[] = {"none", "RESCALE_NORMAL", "NORMALIZE", "both"};
    double np[3], len, expect[4];
    float f[4], b[4];
    char what[160];
    int mode;
    np[0] = nx / sx;
    np[1] = ny / sy;
    np[2] = nz / sz;
    len = sqrt(dot3(np, np));
    expect[0] = 0.2 * np[0];
    expect[1] = 0.2 * np[0] * sz;
    expect[2] = 0.2 * np[0] / len;
    expect[3] = expect[2]; /* GL: rescale, then normalize: the result is unit length */
    for (mode = 0; mode < 4; mode++) {
        lux_context *ctx = dark();
        double e = expect[mode] > 0 ? expect[mode] : 0;
        lux_enable(ctx, LUX_LIGHT0);
        tu_light4(ctx, 0, LUX_POSITION, 1, 0, 0, 0);
        tu_light4(ctx, 0, LUX_DIFFUSE, 0.25, 0.25, 0.25, 1);
        tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.8, 0.8, 0.8, 1);
        if (mode & 1)
            lux_enable(ctx, LUX_RESCALE_NORMAL);
        if (mode & 2)
            lux_enable(ctx, LUX_NORMALIZE);
        lux_scalef(ctx, (float)sx, (float)sy, (float)sz);
        tu_lit(ctx, 0, 0, 0, nx, ny, nz, f, b);
        snprintf(what, sizeof what, "scale (%g,%g,%g), normal (%.4f,%.4f,%.4f), %s: n'.x %.6f", sx, sy, sz,
                 nx, ny, nz, modes[mode], e / 0.2);
        TU_CHECK(what, f, e, e, e, 1.0);
    }
}

static void test_normalize_rescale(void **state)
{
    double h = sqrt(0.5);
    (void)state;
    normal_case(1, 1, 1, 1, 0, 0);     /* identity: 0.2 everywhere */
    normal_case(2, 2, 2, 1, 0, 0);     /* uniform: none 0.1, rescale 0.2, normalize 0.2 */
    normal_case(0.5, 0.5, 0.5, h, 0, h); /* uniform shrink: none 2*0.1414 = 0.2828 */
    normal_case(2, 1, 1, 1, 0, 0);     /* non-uniform: none 0.1, rescale (f = 1) 0.1, normalize 0.2 */
    normal_case(1, 1, 2, 1, 0, 0);     /* none 0.2, rescale (f = 2) 0.4, normalize 0.2 */
    normal_case(1, 1, 2, h, 0, h);     /* none 0.1414, rescale 0.2828, normalize 0.1789 */
    normal_case(3, 1, 0.5, 0.6, 0.8, 0); /* none 0.04, rescale 0.02, normalize 0.0485 */
    normal_case(1, 1, 1, 2, 0, 0);     /* unnormalised input: none 0.4, normalize 0.2 */
}

/* ---- light position and spot direction: transformed by the modelview current when set ---------- */

static void get_lightv(lux_context *ctx, lux_enum pname, float v[4])
{
    v[0] = v[1] = v[2] = v[3] = -99.0f;
    lux_get_lightfv(ctx, LUX_LIGHT0, pname, v);
}

static void test_light_position_transform(void **state)
{
    lux_context *ctx = dark();
    float f[4], b[4], v[4];
    (void)state;
    lux_enable(ctx, LUX_LIGHT0);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.8, 0.8, 0.8, 1);
    /* rotate 90 about z: (1,0,0) -> (0,1,0) */
    lux_rotatef(ctx, 90, 0, 0, 1);
    tu_light4(ctx, 0, LUX_POSITION, 1, 0, 0, 0);
    get_lightv(ctx, LUX_POSITION, v);
    TU_CHECK("directional position stored in eye space (rotated)", v, 0, 1, 0, 0);
    lux_load_identity(ctx);
    tu_lit(ctx, 0, 0, 0, 0, 1, 0, f, b);
    TU_CHECK("light moved by the modelview at set time: normal +y lit", f, 0.8, 0.8, 0.8, 1);
    tu_lit(ctx, 0, 0, 0, 1, 0, 0, f, b);
    TU_CHECK("light moved by the modelview at set time: normal +x dark", f, 0, 0, 0, 1);
    /* A later modelview change moves vertices and normals, not the light: rotate 90 about y maps
     * the object normal +y to +y, +x to -z... use +z -> +x: n.L = (1,0,0).(0,1,0) = 0. */
    lux_rotatef(ctx, 90, 0, 1, 0);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("normal +z rotated to +x by the modelview", f, 0, 0, 0, 1);
    tu_lit(ctx, 0, 0, 0, 0, 1, 0, f, b);
    TU_CHECK("normal +y unchanged by a rotation about y", f, 0.8, 0.8, 0.8, 1);
    /* Positional: translate(0,0,-5) then position (0,0,5,1) puts the light at the eye. */
    lux_load_identity(ctx);
    lux_translatef(ctx, 0, 0, -5);
    tu_light4(ctx, 0, LUX_POSITION, 0, 0, 5, 1);
    get_lightv(ctx, LUX_POSITION, v);
    TU_CHECK("positional light stored in eye space", v, 0, 0, 0, 1);
    lux_load_identity(ctx);
    /* vertex (3,0,-4), normal +z: L = (-3,0,4)/5, n.L = 0.8 */
    tu_lit(ctx, 3, 0, -4, 0, 0, 1, f, b);
    TU_CHECK("positional light at the eye, vertex (3,0,-4)", f, 0.64, 0.64, 0.64, 1);
    /* The vertex position goes through the modelview: translate(3,0,0) and object (0,0,-4). */
    lux_translatef(ctx, 3, 0, 0);
    tu_lit(ctx, 0, 0, -4, 0, 0, 1, f, b);
    TU_CHECK("vertex position transformed by the modelview", f, 0.64, 0.64, 0.64, 1);
}

static void test_spot_direction_transform(void **state)
{
    lux_context *ctx = dark();
    float f[4], b[4], v[4];
    (void)state;
    lux_enable(ctx, LUX_LIGHT0);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.8, 0.8, 0.8, 1);
    /* Translation does not move a direction. */
    lux_translatef(ctx, 5, 5, 5);
    tu_light4(ctx, 0, LUX_SPOT_DIRECTION, 0, 0, -1, 0);
    get_lightv(ctx, LUX_SPOT_DIRECTION, v);
    TU_CHECK("spot direction ignores translation", v, 0, 0, -1, -1);
    /* rotate 90 about x: (0,0,-1) -> (0, 1, 0) (y' = y cos - z sin = 1, z' = y sin + z cos = 0) */
    lux_load_identity(ctx);
    lux_rotatef(ctx, 90, 1, 0, 0);
    tu_light4(ctx, 0, LUX_SPOT_DIRECTION, 0, 0, -1, 0);
    get_lightv(ctx, LUX_SPOT_DIRECTION, v);
    TU_CHECK("spot direction rotated by the modelview", v, 0, 1, 0, -1);
    lux_load_identity(ctx);
    tu_light4(ctx, 0, LUX_POSITION, 0, 0, 0, 1);
    tu_light1(ctx, 0, LUX_SPOT_CUTOFF, 30);
    /* vertex (0,2,0) normal -y: on the (rotated) axis, lit; vertex (0,0,-2) normal +z: outside */
    tu_lit(ctx, 0, 2, 0, 0, -1, 0, f, b);
    TU_CHECK("vertex on the rotated spot axis", f, 0.8, 0.8, 0.8, 1);
    tu_lit(ctx, 0, 0, -2, 0, 0, 1, f, b);
    TU_CHECK("vertex on the old spot axis is outside", f, 0, 0, 0, 1);
}

/* ---- clamping, negative lights ---------------------------------------------------------------- */

static void test_clamping(void **state)
{
    lux_context *ctx = dark();
    float f[4], b[4];
    (void)state;
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, 2, 0.5, -1, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("clamp each channel to [0,1]: emission (2,0.5,-1)", f, 1, 0.5, 0, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, 0, 0, 0, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.8, 0.4, 0.2, 1);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, (lux_enum)(LUX_LIGHT0 + 1));
    tu_light4(ctx, 1, LUX_DIFFUSE, 1, 1, 1, 1);
    /* two white lights along +z: 2 * (0.8,0.4,0.2) = (1.6, 0.8, 0.4) */
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("two lights, red clamped", f, 1, 0.8, 0.4, 1);
    /* alpha is the diffuse alpha, clamped too */
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.8, 0.4, 0.2, 0.3);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, 0, 0, 0, 0.9);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("alpha from the diffuse material only", f, 1, 0.8, 0.4, 0.3);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.8, 0.4, 0.2, 2);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("alpha clamped to 1", f, 1, 0.8, 0.4, 1);
}

static void test_negative_lights(void **state)
{
    lux_context *ctx = dark();
    float f[4], b[4];
    (void)state;
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, 0.8, 0.8, 0.8, 1);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, (lux_enum)(LUX_LIGHT0 + 1));
    tu_light4(ctx, 1, LUX_DIFFUSE, -0.5, -0.25, -1, 1);
    /* 0.8 * (1 - 0.5, 1 - 0.25, 1 - 1) */
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("white light minus a negative light", f, 0.4, 0.6, 0, 1);
    /* Only the sum is clamped: light0 = 2 alone would give 1.6; with light1 = -1: 1.6 - 0.8. */
    tu_light4(ctx, 0, LUX_DIFFUSE, 2, 2, 2, 1);
    tu_light4(ctx, 1, LUX_DIFFUSE, -1, -1.5, -2.5, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("only the sum is clamped", f, 0.8, 0.4, 0, 1);
    /* A negative light alone darkens the emission: 0.5 - 0.8 * 0.25 */
    lux_disable(ctx, LUX_LIGHT0);
    tu_light4(ctx, 1, LUX_DIFFUSE, -0.25, -0.25, -1, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, 0.5, 0.5, 0.5, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("negative light subtracts from emission", f, 0.3, 0.3, 0, 1);
    /* Negative ambient light too. */
    tu_light4(ctx, 1, LUX_DIFFUSE, 0, 0, 0, 1);
    tu_light4(ctx, 1, LUX_AMBIENT, -1, 0, 0, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, 0.25, 0.25, 0.25, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("negative ambient light", f, 0.25, 0.5, 0.5, 1);
}

/* ---- defaults --------------------------------------------------------------------------------- */

static void test_default_lighting(void **state)
{
    lux_context *ctx = tu_open(&tu_fb0, 8, 8);
    float f[4], b[4];
    int i;
    (void)state;
    /* Lighting off: the lit colour is the current colour, default (1,1,1,1). */
    assert_false(lux_is_enabled(ctx, LUX_LIGHTING));
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("lighting disabled: default current colour", f, 1, 1, 1, 1);
    lux_color4f(ctx, 0.1f, 0.2f, 0.3f, 0.4f);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("lighting disabled: the current colour", f, 0.1, 0.2, 0.3, 0.4);
    lux_enable(ctx, LUX_LIGHTING);
    /* No light on: e (0) + a_cm (0.2) * a_cs (0.2) = 0.04; alpha = diffuse alpha 1 */
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("defaults, no light: 0.2 * 0.2", f, 0.04, 0.04, 0.04, 1);
    /* Light0 defaults: diffuse white, position (0,0,1,0): + 0.8 * 1 */
    lux_enable(ctx, LUX_LIGHT0);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("defaults, light0: 0.04 + 0.8", f, 0.84, 0.84, 0.84, 1);
    /* The other lights are black by default: enabling them changes nothing. */
    for (i = 1; i < LUX_MAX_LIGHTS; i++)
        lux_enable(ctx, (lux_enum)(LUX_LIGHT0 + i));
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("defaults, lights 1..7 are black", f, 0.84, 0.84, 0.84, 1);
    /* Light0 specular is white: material specular 0.1, shininess 0 default: + 0.1 */
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, 0.1, 0.1, 0.1, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("defaults, light0 specular white, shininess 0", f, 0.94, 0.94, 0.94, 1);
    /* Light7 works like light0 once given a colour. */
    tu_light4(ctx, 7, LUX_DIFFUSE, 0, 0, 0.1, 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK("light7 adds its diffuse", f, 0.94, 0.94, 1.0, 1);
}

/* ---- the course notes' colour examples ------------------------------------------------------------ */

/* Glass is a filter multiplied component-wise into the light colour; paper is the diffuse
 * material. One light along the normal, nothing else: colour = filter * source * paper * 1. */
static void course_example(const char *name, const double source[3], const double glass[3],
                           const double paper[3], double er, double eg, double eb)
{
    lux_context *ctx = dark();
    float f[4], b[4];
    lux_enable(ctx, LUX_LIGHT0);
    tu_light4(ctx, 0, LUX_DIFFUSE, source[0] * glass[0], source[1] * glass[1], source[2] * glass[2], 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, paper[0], paper[1], paper[2], 1);
    tu_lit(ctx, 0, 0, 0, 0, 0, 1, f, b);
    TU_CHECK(name, f, er, eg, eb, 1);
}

static void test_course_color_examples(void **state)
{
    const double white[3] = {1, 1, 1}, red[3] = {1, 0, 0}, green[3] = {0, 1, 0};
    (void)state;
    course_example("white source -> red glass -> white paper = red", white, red, white, 1, 0, 0);
    course_example("red source -> white paper = red", red, white, white, 1, 0, 0);
    course_example("white source -> red glass -> green paper = dark", white, red, green, 0, 0, 0);
    course_example("red source -> green glass = dark", red, green, white, 0, 0, 0);
}

#define T(f) cmocka_unit_test(f)
static const struct CMUnitTest tests[] = {
    T(test_emission_only),
    T(test_global_ambient),
    T(test_per_light_ambient),
    T(test_diffuse_angles),
    T(test_specular_blinn_infinite_viewer),
    T(test_specular_blinn_local_viewer),
    T(test_specular_phong_option),
    T(test_no_specular_when_nl_not_positive),
    T(test_attenuation),
    T(test_spot_inside_outside),
    T(test_spot_at_cutoff),
    T(test_two_sided),
    T(test_color_material_modes),
    T(test_color_material_face),
    T(test_normalize_rescale),
    T(test_light_position_transform),
    T(test_spot_direction_transform),
    T(test_clamping),
    T(test_negative_lights),
    T(test_default_lighting),
    T(test_course_color_examples),
};

int main(void)
{
    int failed = 0;
    tu_set_numeric(LUX_FLOAT);
    failed += cmocka_run_group_tests_name("lighting (float context)", tests, NULL, NULL);
    tu_set_numeric(LUX_FIXED);
    failed += cmocka_run_group_tests_name("lighting (fixed context)", tests, NULL, NULL);
    return failed ? 1 : 0;
}
