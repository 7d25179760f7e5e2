/* Edge cases of the lighting equation (issue 5): a table of grazing angles, shininess 0, 1 and 128,
 * spots at the cutoff, large attenuations and lights very near and very far, each compared with a
 * double-precision evaluation of the OpenGL 1.5 equation (section 2.14.1) written here:
 *
 *   c = att * spot * (a_m a_l + max(n.L, 0) d_m d_l + f (n.h)^s s_m s_l), clamped to [0, 1]
 *
 * On the fixed-point context the scene goes in through the S15.16 entry points (lux_lightxv,
 * lux_materialxv, lux_lit_colorx) and the reference is evaluated on the same quantised inputs
 * (round(x * 65536) / 65536): the tolerance is 1/255, the target of issue 5. On the float context
 * the float entry points are used and the tolerance is 1e-5, widened to 1e-5 * s / 16 for exponents
 * s > 16 (x^s multiplies the ~1e-7 relative error of a single-precision dot product by s). */
#include "util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef struct ecase {
    char name[96];
    double lpos[4];
    double sdir[3], cutoff, exponent;
    double k[3];
    double lamb, ldif, lspe;        /* grey light colours */
    double mamb, mdif, mspe, shin;  /* grey material colours */
    double v[3], n[3];              /* vertex and normal, eye space (modelview identity) */
    int local_viewer, phong;
} ecase;

static double rad(double deg)
{
    return deg * PI / 180.0;
}

static double as_float(double x)
{
    return (double)(float)x;
}

static ecase base(const char *name)
{
    ecase c;
    memset(&c, 0, sizeof c);
    snprintf(c.name, sizeof c.name, "%s", name);
    c.lpos[2] = 1;
    c.sdir[2] = -1;
    c.cutoff = 180;
    c.k[0] = 1;
    c.ldif = 1;
    c.lspe = 1;
    c.mdif = 0.8;
    c.n[2] = 1;
    return c;
}

/* Directional light at `deg` degrees from +z in the xz plane. */
static void dir_at(ecase *c, double deg)
{
    c->lpos[0] = sin(rad(deg));
    c->lpos[1] = 0;
    c->lpos[2] = cos(rad(deg));
    c->lpos[3] = 0;
}

static void pos_at(ecase *c, double x, double y, double z)
{
    c->lpos[0] = x;
    c->lpos[1] = y;
    c->lpos[2] = z;
    c->lpos[3] = 1;
}

/* The table. */
static int build(ecase *t, int max)
{
    int n = 0;
    ecase c;
#define ADD(x) do { if (n < max) t[n++] = (x); } while (0)
    /* grazing angles: n.L = 0.01, 0.001, 0, -0.001 */
    c = base("grazing n.L = 0.01, shininess 10");
    c.lpos[0] = sqrt(1 - 1e-4); c.lpos[2] = 0.01; c.lpos[3] = 0; c.mspe = 1; c.shin = 10;
    ADD(c);
    c = base("grazing n.L = 0.001, shininess 10");
    c.lpos[0] = sqrt(1 - 1e-6); c.lpos[2] = 0.001; c.lpos[3] = 0; c.mspe = 1; c.shin = 10;
    ADD(c);
    c = base("grazing n.L = 0.001, shininess 0 (full specular)");
    c.lpos[0] = sqrt(1 - 1e-6); c.lpos[2] = 0.001; c.lpos[3] = 0; c.mspe = 0.5; c.shin = 0;
    ADD(c);
    c = base("grazing n.L = 0, shininess 0 (no specular)");
    c.lpos[0] = 1; c.lpos[2] = 0; c.lpos[3] = 0; c.mspe = 0.5; c.shin = 0; c.mamb = 0.25; c.lamb = 0.5;
    ADD(c);
    c = base("grazing n.L = -0.001, shininess 0 (no specular)");
    c.lpos[0] = sqrt(1 - 1e-6); c.lpos[2] = -0.001; c.lpos[3] = 0; c.mspe = 0.5; c.shin = 0;
    ADD(c);
    c = base("grazing 89.9 degrees, positional light");
    pos_at(&c, 10 * sin(rad(89.9)), 0, 10 * cos(rad(89.9)));
    ADD(c);
    /* shininess 0, 1, 128 */
    c = base("shininess 0 at 60 degrees");
    dir_at(&c, 60); c.mdif = 0.3; c.mspe = 0.5; c.shin = 0;
    ADD(c);
    c = base("shininess 1 at 60 degrees (n.h = cos 30)");
    dir_at(&c, 60); c.mdif = 0.3; c.mspe = 0.5; c.shin = 1;
    ADD(c);
    c = base("shininess 128, light on the normal (n.h = 1)");
    c.mdif = 0.1; c.mspe = 0.8; c.shin = 128;
    ADD(c);
    c = base("shininess 128 at 5 degrees (n.h = cos 2.5)");
    dir_at(&c, 5); c.mdif = 0.1; c.mspe = 0.8; c.shin = 128;
    ADD(c);
    c = base("shininess 128 at 16.2 degrees (n.h ~ 0.99)");
    dir_at(&c, 16.2); c.mdif = 0.1; c.mspe = 0.8; c.shin = 128;
    ADD(c);
    c = base("shininess 128 at 30 degrees (n.h^128 ~ 0.012)");
    dir_at(&c, 30); c.mdif = 0; c.mspe = 1; c.shin = 128;
    ADD(c);
    c = base("shininess 128 at 60 degrees (n.h^128 ~ 1e-8)");
    dir_at(&c, 60); c.mdif = 0; c.mspe = 1; c.shin = 128;
    ADD(c);
    c = base("shininess 128, local viewer, vertex (0.05,0,-1)");
    dir_at(&c, 0); c.mdif = 0; c.mspe = 1; c.shin = 128; c.local_viewer = 1; c.v[0] = 0.05; c.v[2] = -1;
    ADD(c);
    c = base("Phong shininess 128 at 2 degrees");
    dir_at(&c, 2); c.mdif = 0; c.mspe = 1; c.shin = 128; c.phong = 1;
    ADD(c);
    c = base("Phong shininess 1 at 40 degrees, local viewer");
    dir_at(&c, 40); c.mdif = 0.2; c.mspe = 0.6; c.shin = 1; c.phong = 1; c.local_viewer = 1;
    c.v[0] = -0.5; c.v[2] = -2;
    ADD(c);
    /* spots at the cutoff: light at (0,0,2) down -z, vertex (2 tan a, 0, 0) */
    c = base("spot cutoff 45 exponent 0, vertex at 44.9 degrees (inside)");
    pos_at(&c, 0, 0, 2); c.cutoff = 45; c.v[0] = 2 * tan(rad(44.9)); c.mamb = 0.5; c.lamb = 0.4;
    ADD(c);
    c = base("spot cutoff 45 exponent 0, vertex at 45.1 degrees (outside)");
    pos_at(&c, 0, 0, 2); c.cutoff = 45; c.v[0] = 2 * tan(rad(45.1)); c.mamb = 0.5; c.lamb = 0.4;
    ADD(c);
    c = base("spot cutoff 45 exponent 1, vertex at 44.9 degrees");
    pos_at(&c, 0, 0, 2); c.cutoff = 45; c.exponent = 1; c.v[0] = 2 * tan(rad(44.9));
    ADD(c);
    c = base("spot cutoff 10 exponent 128, vertex at 5 degrees");
    pos_at(&c, 0, 0, 2); c.cutoff = 10; c.exponent = 128; c.v[0] = 2 * tan(rad(5));
    ADD(c);
    c = base("spot cutoff 10 exponent 128, vertex at 9.9 degrees");
    pos_at(&c, 0, 0, 2); c.cutoff = 10; c.exponent = 128; c.v[0] = 2 * tan(rad(9.9)); c.ldif = 5;
    ADD(c);
    c = base("spot cutoff 90 exponent 2, vertex at 80 degrees");
    pos_at(&c, 0, 0, 2); c.cutoff = 90; c.exponent = 2; c.v[0] = 2 * tan(rad(80)); c.ldif = 20;
    ADD(c);
    c = base("spot cutoff 1 exponent 0, vertex at 0.9 degrees");
    pos_at(&c, 0, 0, 2); c.cutoff = 1; c.v[0] = 2 * tan(rad(0.9));
    ADD(c);
    /* large attenuation */
    c = base("quadratic attenuation 100 at d = 1, light 50");
    pos_at(&c, 0, 0, 1); c.k[0] = 1; c.k[2] = 100; c.ldif = 50;
    ADD(c);
    c = base("constant attenuation 0.01 (x100), light 0.005");
    pos_at(&c, 0, 0, 1); c.k[0] = 0.01; c.ldif = 0.005;
    ADD(c);
    c = base("linear attenuation 1000 at d = 0.5, light 400");
    pos_at(&c, 0, 0, 0.5); c.k[1] = 1000; c.ldif = 400;
    ADD(c);
    c = base("attenuation (1,1,1) at d = 100: 1/10101, light 10000");
    pos_at(&c, 0, 0, 100); c.k[1] = 1; c.k[2] = 1; c.ldif = 10000;
    ADD(c);
    c = base("attenuation 1/(k0 + ...) with ambient and specular, d = 3");
    pos_at(&c, 0, 3, 3 * sqrt(3.0)); c.k[0] = 0.5; c.k[1] = 0.25; c.k[2] = 0.125; c.lamb = 1; c.mamb = 0.3;
    c.mspe = 0.7; c.shin = 20;
    ADD(c);
    /* lights very near */
    c = base("light at d = 0.01 on the normal");
    pos_at(&c, 0, 0, 0.01);
    ADD(c);
    c = base("light at d = 0.0141 at 45 degrees");
    pos_at(&c, 0.01, 0, 0.01);
    ADD(c);
    c = base("light at d = 0.05, quadratic attenuation 1 (x400), light 0.001");
    pos_at(&c, 0, 0, 0.05); c.k[0] = 0; c.k[2] = 1; c.ldif = 0.001;
    ADD(c);
    c = base("light at d = 0.02, specular 64, local viewer");
    pos_at(&c, 0.01, 0, -0.98); c.v[2] = -1; c.mdif = 0.2; c.mspe = 0.7; c.shin = 64; c.local_viewer = 1;
    ADD(c);
    /* lights very far */
    c = base("light at d = 1000 on the normal");
    pos_at(&c, 0, 0, 1000);
    ADD(c);
    c = base("light at (300,0,1000)");
    pos_at(&c, 300, 0, 1000);
    ADD(c);
    c = base("light at d = 1000, linear attenuation 0.001");
    pos_at(&c, 0, 0, 1000); c.k[1] = 0.001;
    ADD(c);
    c = base("light at d = 1000, quadratic attenuation 1e-5, light 10");
    pos_at(&c, 0, 0, 1000); c.k[2] = 1e-5; c.ldif = 10;
    ADD(c);
    c = base("light at d = 10000 on the normal");
    pos_at(&c, 0, 0, 10000);
    ADD(c);
    c = base("light at (5000,0,10000)");
    pos_at(&c, 5000, 0, 10000);
    ADD(c);
    c = base("light at d = 10000, linear attenuation 1e-4, specular 32");
    pos_at(&c, 0, 3000, 10000); c.k[1] = 1e-4; c.mspe = 0.5; c.shin = 32;
    ADD(c);
    c = base("vertex far from the eye (1000,0,-1000), local viewer, specular 16");
    dir_at(&c, 45); c.v[0] = 1000; c.v[2] = -1000; c.mspe = 0.5; c.shin = 16; c.local_viewer = 1;
    ADD(c);
    c = base("vertex far (0,0,-20000), light near it");
    pos_at(&c, 0, 1, -19999); c.v[2] = -20000;
    ADD(c);
#undef ADD
    return n;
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

/* The reference: GL 1.5 equation (2.14.1) for one light, no emission or global ambient, in double,
 * on the inputs as the context sees them (q). */
static double reference(const ecase *c, double (*q)(double))
{
    double P[4], V[3], n[3], L[3], view[3], att = 1, spot = 1, nl, col;
    int i;
    for (i = 0; i < 4; i++)
        P[i] = q(c->lpos[i]);
    for (i = 0; i < 3; i++) {
        V[i] = q(c->v[i]);
        n[i] = q(c->n[i]);
    }
    if (P[3] != 0) {
        double d;
        for (i = 0; i < 3; i++)
            L[i] = P[i] / P[3] - V[i];
        d = sqrt(dot3(L, L));
        norm3(L);
        att = 1 / (q(c->k[0]) + q(c->k[1]) * d + q(c->k[2]) * d * d);
    } else {
        for (i = 0; i < 3; i++)
            L[i] = P[i];
        norm3(L);
    }
    if (q(c->cutoff) != 180) {
        double s[3], dd;
        for (i = 0; i < 3; i++)
            s[i] = q(c->sdir[i]);
        norm3(s);
        dd = -dot3(L, s);
        spot = dd >= cos(rad(q(c->cutoff))) ? pow(dd > 0 ? dd : 0, q(c->exponent)) : 0;
    }
    nl = dot3(n, L);
    col = q(c->mamb) * q(c->lamb) + (nl > 0 ? nl : 0) * q(c->mdif) * q(c->ldif);
    if (nl > 0) {
        double x;
        if (c->local_viewer) {
            for (i = 0; i < 3; i++)
                view[i] = -V[i];
            norm3(view);
        } else {
            view[0] = view[1] = 0;
            view[2] = 1;
        }
        if (c->phong) {
            double r[3];
            for (i = 0; i < 3; i++)
                r[i] = 2 * nl * n[i] - L[i];
            x = dot3(r, view);
        } else {
            double h[3];
            for (i = 0; i < 3; i++)
                h[i] = L[i] + view[i];
            norm3(h);
            x = dot3(n, h);
        }
        col += pow(x > 0 ? x : 0, q(c->shin)) * q(c->mspe) * q(c->lspe);
    }
    col *= att * spot;
    return col < 0 ? 0 : col > 1 ? 1 : col;
}

/* Put the case into a context through the float or the fixed entry points. */
static void load_float(lux_context *ctx, const ecase *c)
{
    const lux_enum L0 = LUX_LIGHT0;
    float v4[4];
    int i;
    tu_dark(ctx);
    lux_enable(ctx, L0);
    for (i = 0; i < 4; i++)
        v4[i] = (float)c->lpos[i];
    lux_lightfv(ctx, L0, LUX_POSITION, v4);
    for (i = 0; i < 3; i++)
        v4[i] = (float)c->sdir[i];
    v4[3] = 0;
    lux_lightfv(ctx, L0, LUX_SPOT_DIRECTION, v4);
    lux_lightf(ctx, L0, LUX_SPOT_CUTOFF, (float)c->cutoff);
    lux_lightf(ctx, L0, LUX_SPOT_EXPONENT, (float)c->exponent);
    lux_lightf(ctx, L0, LUX_CONSTANT_ATTENUATION, (float)c->k[0]);
    lux_lightf(ctx, L0, LUX_LINEAR_ATTENUATION, (float)c->k[1]);
    lux_lightf(ctx, L0, LUX_QUADRATIC_ATTENUATION, (float)c->k[2]);
    tu_light4(ctx, 0, LUX_AMBIENT, c->lamb, c->lamb, c->lamb, 1);
    tu_light4(ctx, 0, LUX_DIFFUSE, c->ldif, c->ldif, c->ldif, 1);
    tu_light4(ctx, 0, LUX_SPECULAR, c->lspe, c->lspe, c->lspe, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, c->mamb, c->mamb, c->mamb, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, c->mdif, c->mdif, c->mdif, 1);
    tu_mat4(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, c->mspe, c->mspe, c->mspe, 1);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, (float)c->shin);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, c->local_viewer ? 1.0f : 0.0f);
    if (c->phong)
        lux_enable(ctx, LUX_PHONG_SPECULAR);
}

static void grey_x(lux_fixed v[4], double g)
{
    v[0] = v[1] = v[2] = tu_fx(g);
    v[3] = LUX_FIXED_ONE;
}

static void load_fixed(lux_context *ctx, const ecase *c)
{
    const lux_enum L0 = LUX_LIGHT0;
    lux_fixed v4[4];
    int i;
    tu_dark(ctx);
    lux_enable(ctx, L0);
    for (i = 0; i < 4; i++)
        v4[i] = tu_fx(c->lpos[i]);
    lux_lightxv(ctx, L0, LUX_POSITION, v4);
    for (i = 0; i < 3; i++)
        v4[i] = tu_fx(c->sdir[i]);
    v4[3] = 0;
    lux_lightxv(ctx, L0, LUX_SPOT_DIRECTION, v4);
    lux_lightx(ctx, L0, LUX_SPOT_CUTOFF, tu_fx(c->cutoff));
    lux_lightx(ctx, L0, LUX_SPOT_EXPONENT, tu_fx(c->exponent));
    lux_lightx(ctx, L0, LUX_CONSTANT_ATTENUATION, tu_fx(c->k[0]));
    lux_lightx(ctx, L0, LUX_LINEAR_ATTENUATION, tu_fx(c->k[1]));
    lux_lightx(ctx, L0, LUX_QUADRATIC_ATTENUATION, tu_fx(c->k[2]));
    grey_x(v4, c->lamb);
    lux_lightxv(ctx, L0, LUX_AMBIENT, v4);
    grey_x(v4, c->ldif);
    lux_lightxv(ctx, L0, LUX_DIFFUSE, v4);
    grey_x(v4, c->lspe);
    lux_lightxv(ctx, L0, LUX_SPECULAR, v4);
    grey_x(v4, c->mamb);
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, v4);
    grey_x(v4, c->mdif);
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, v4);
    grey_x(v4, c->mspe);
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, v4);
    lux_materialx(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, tu_fx(c->shin));
    lux_light_modelx(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, c->local_viewer ? LUX_FIXED_ONE : 0);
    if (c->phong)
        lux_enable(ctx, LUX_PHONG_SPECULAR);
}

static void test_edge_table(void **state)
{
    static ecase table[64];
    int n = build(table, 64), i, bad = 0;
    double worst = 0, worst_ok = 0;
    const char *worst_ok_name = "";
    (void)state;
    assert_true(n > 30 && n < 64);
    print_message("[ %s ] %d edge cases, tolerance %s\n", tu_numeric_label(), n,
                  tu_numeric == LUX_FIXED ? "1/255" : "1e-5 (x s/16 above exponent 16)");
    for (i = 0; i < n; i++) {
        const ecase *c = &table[i];
        lux_context *ctx = tu_open(&tu_fb0, 8, 8);
        double expect, tol, got[4], s = c->shin > c->exponent ? c->shin : c->exponent;
        lux_enum err;
        int k, fail = 0;
        if (tu_numeric == LUX_FIXED) {
            lux_fixed p[4], nn[3], f[4], b[4];
            load_fixed(ctx, c);
            for (k = 0; k < 3; k++) {
                p[k] = tu_fx(c->v[k]);
                nn[k] = tu_fx(c->n[k]);
            }
            p[3] = LUX_FIXED_ONE;
            f[0] = f[1] = f[2] = f[3] = -99 * LUX_FIXED_ONE;
            lux_lit_colorx(ctx, p, nn, f, b);
            for (k = 0; k < 4; k++)
                got[k] = f[k] / 65536.0;
            expect = reference(c, tu_q16);
            tol = TU_TOL_FIXED;
        } else {
            float p[4], nn[3], f[4], b[4];
            load_float(ctx, c);
            for (k = 0; k < 3; k++) {
                p[k] = (float)c->v[k];
                nn[k] = (float)c->n[k];
            }
            p[3] = 1;
            f[0] = f[1] = f[2] = f[3] = -99;
            lux_lit_colorf(ctx, p, nn, f, b);
            for (k = 0; k < 4; k++)
                got[k] = f[k];
            expect = reference(c, as_float);
            tol = TU_TOL_FLOAT * (s > 16 ? s / 16 : 1);
        }
        err = lux_get_error(ctx);
        for (k = 0; k < 3; k++) {
            double d = fabs(got[k] - expect);
            if (d > worst)
                worst = d;
            if (!(d <= tol))
                fail = 1;
        }
        if (!(fabs(got[3] - 1) <= tol))
            fail = 1;
        if (!fail) {
            for (k = 0; k < 3; k++)
                if (fabs(got[k] - expect) > worst_ok) {
                    worst_ok = fabs(got[k] - expect);
                    worst_ok_name = c->name;
                }
        }
        if (fail || err != LUX_NO_ERROR) {
            print_message("  FAIL %-62s expected %.6f, got (%.6f %.6f %.6f %.6f), off by %.2f/255, error 0x%x\n",
                          c->name, expect, got[0], got[1], got[2], got[3], fabs(got[0] - expect) * 255,
                          err);
            bad++;
        }
    }
    print_message("[ %s ] largest difference %.3g (%.3f/255); among the passing cases %.3g (%.3f/255, %s)\n",
                  tu_numeric_label(), worst, worst * 255, worst_ok, worst_ok * 255, worst_ok_name);
    if (bad)
        fail_msg("%d of %d lighting edge cases outside the tolerance [%s]", bad, n, tu_numeric_label());
}

/* The reference itself, on values worked out by hand: a test of the test. */
static void test_reference_self_check(void **state)
{
    ecase c = base("self check");
    (void)state;
    /* default light0 along the normal, diffuse 0.8 */
    assert_true(fabs(reference(&c, as_float) - 0.8) < 1e-6);
    /* spot cutoff 45 at 45.1 degrees: 0 */
    pos_at(&c, 0, 0, 2);
    c.cutoff = 45;
    c.v[0] = 2 * tan(rad(45.1));
    assert_true(reference(&c, as_float) == 0);
    /* quadratic attenuation 100 at d = 1, light 50: 0.8 * 50 / 101 */
    c = base("self check");
    pos_at(&c, 0, 0, 1);
    c.k[2] = 100;
    c.ldif = 50;
    assert_true(fabs(reference(&c, as_float) - 40.0 / 101) < 1e-6);
    /* Blinn: light at 60 degrees, shininess 1, specular 0.5, diffuse 0.3: 0.15 + 0.5 cos 30 */
    c = base("self check");
    dir_at(&c, 60);
    c.mdif = 0.3;
    c.mspe = 0.5;
    c.shin = 1;
    assert_true(fabs(reference(&c, as_float) - (0.15 + 0.5 * sqrt(3) / 2)) < 1e-6);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_reference_self_check),
    cmocka_unit_test(test_edge_table),
};

int main(void)
{
    int failed = 0;
    tu_set_numeric(LUX_FLOAT);
    failed += cmocka_run_group_tests_name("lighting edge cases (float context)", tests, NULL, NULL);
    tu_set_numeric(LUX_FIXED);
    failed += cmocka_run_group_tests_name("lighting edge cases (fixed context)", tests, NULL, NULL);
    return failed ? 1 : 0;
}
