/* The fixed-point pipeline's matrices (issue 5) against double precision: transforms built by the
 * API (rotate, scale, translate, look-at, perspective, a float matrix) must place a vertex within
 * about half an S15.16 unit of the exact result, which S15.16 matrices cannot (their rotation
 * entries alone are 2^-17 off, times coordinates of 100); get_matrix must round; huge values
 * saturate as they always did. The transformed vertex is read back through a light position,
 * which lux_light transforms by the modelview with the same code as a vertex. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util.h"
#include "math/fixed_matrix.h"

#define PI 3.14159265358979323846
/* Half an S15.16 unit (the output's rounding) plus 1/16 of one for the matrices' 30-bit entries
 * times coordinates of a few hundred: S15.16 matrices miss it by tens of units. */
#define TIGHT_ULPS (0.5 + 1.0 / 16)

/* column-major 4x4 in double */
static void d_identity(double m[16]) { for (int i = 0; i < 16; i++) m[i] = (i % 5 == 0) ? 1.0 : 0.0; }
static void d_mult(double m[16], const double b[16])
{
    double t[16];
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0;
            for (int k = 0; k < 4; k++) s += m[4 * k + r] * b[4 * c + k];
            t[4 * c + r] = s;
        }
    memcpy(m, t, sizeof t);
}
static void d_rotate(double m[16], double deg, double x, double y, double z)
{
    double l = sqrt(x * x + y * y + z * z), s = sin(deg * PI / 180), c = cos(deg * PI / 180), b[16];
    x /= l; y /= l; z /= l;
    d_identity(b);
    b[0] = x * x * (1 - c) + c; b[4] = x * y * (1 - c) - z * s; b[8] = x * z * (1 - c) + y * s;
    b[1] = y * x * (1 - c) + z * s; b[5] = y * y * (1 - c) + c; b[9] = y * z * (1 - c) - x * s;
    b[2] = x * z * (1 - c) - y * s; b[6] = y * z * (1 - c) + x * s; b[10] = z * z * (1 - c) + c;
    d_mult(m, b);
}
static void d_scale(double m[16], double x, double y, double z)
{
    double b[16];
    d_identity(b);
    b[0] = x; b[5] = y; b[10] = z;
    d_mult(m, b);
}
static void d_translate(double m[16], double x, double y, double z)
{
    double b[16];
    d_identity(b);
    b[12] = x; b[13] = y; b[14] = z;
    d_mult(m, b);
}
static void d_norm(double v[3]) { double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); v[0] /= l; v[1] /= l; v[2] /= l; }
static void d_look_at(double m[16], const double e[3], const double c[3], const double up_in[3])
{
    double f[3] = {c[0] - e[0], c[1] - e[1], c[2] - e[2]}, up[3] = {up_in[0], up_in[1], up_in[2]}, s[3], u[3], b[16];
    d_norm(f); d_norm(up);
    s[0] = f[1] * up[2] - f[2] * up[1]; s[1] = f[2] * up[0] - f[0] * up[2]; s[2] = f[0] * up[1] - f[1] * up[0];
    d_norm(s);
    u[0] = s[1] * f[2] - s[2] * f[1]; u[1] = s[2] * f[0] - s[0] * f[2]; u[2] = s[0] * f[1] - s[1] * f[0];
    d_identity(b);
    b[0] = s[0]; b[4] = s[1]; b[8] = s[2];
    b[1] = u[0]; b[5] = u[1]; b[9] = u[2];
    b[2] = -f[0]; b[6] = -f[1]; b[10] = -f[2];
    d_mult(m, b);
    d_translate(m, -e[0], -e[1], -e[2]);
}
static void d_apply(const double m[16], const double v[4], double out[4])
{
    for (int r = 0; r < 4; r++) out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

static lux_context *open_fixed(void) { return tu_open_fmt(&tu_fb0, 8, 8, LUX_RGBA8888, LUX_FIXED); }

/* the eye position of object point p under the current modelview, through LIGHT0's position */
static void eye_of(lux_context *ctx, const double p[4], double out[4])
{
    lux_fixed v[4], e[4];
    for (int k = 0; k < 4; k++) v[k] = tu_fx(p[k]);
    lux_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, v);
    lux_get_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, e);
    for (int k = 0; k < 4; k++) out[k] = e[k] / 65536.0;
}

/* largest |got - exact| in S15.16 units over four components, printed */
static double check_point(const char *what, const double got[4], const double exact[4], double tol_ulps)
{
    double worst = 0;
    for (int k = 0; k < 4; k++) {
        double d = fabs(got[k] - exact[k]) * 65536;
        if (d > worst) worst = d;
    }
    print_message("[ fixed ] %s: largest error %.4f S15.16 units (bound %.4f)\n", what, worst, tol_ulps);
    if (worst > tol_ulps)
        fail_msg("%s: (%.6f %.6f %.6f %.6f), exact (%.6f %.6f %.6f %.6f): %.3f units off", what, got[0], got[1], got[2],
                 got[3], exact[0], exact[1], exact[2], exact[3], worst);
    return worst;
}

/* a rotate / scale / translate chain applied to points of magnitude up to 300 */
static void test_chain_vertex(void **state)
{
    (void)state;
    lux_context *ctx = open_fixed();
    double m[16];
    d_identity(m);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_rotatex(ctx, tu_fx(30), tu_fx(1), tu_fx(2), tu_fx(3));      d_rotate(m, 30, 1, 2, 3);
    lux_scalex(ctx, tu_fx(1.5), tu_fx(0.75), tu_fx(2));              d_scale(m, 1.5, 0.75, 2);
    lux_translatex(ctx, tu_fx(10), tu_fx(-20), tu_fx(5));            d_translate(m, 10, -20, 5);
    lux_rotatex(ctx, tu_fx(-47.5), tu_fx(0), tu_fx(1), tu_fx(0.25)); d_rotate(m, -47.5, 0, 1, 0.25);
    static const double pts[][4] = {
        {100, -73.25, 58.5, 1}, {-120.5, 99.75, 12, 1}, {1, 2, 3, 1}, {0.125, -0.5, 140, 1}, {60, 60, -60, 0},
    };
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        double got[4], exact[4];
        eye_of(ctx, pts[i], got);
        d_apply(m, pts[i], exact);
        check_point("rotate-scale-translate-rotate", got, exact, TIGHT_ULPS);
    }
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

/* the spider scene's camera (tests/conformance/38-obj-spider-mtl.scene): an eye 260 away, whose
 * translation the S15.16 look-at put 443 units off */
static void test_look_at_vertex(void **state)
{
    (void)state;
    lux_context *ctx = open_fixed();
    const double e[3] = {0, 140, 220}, c[3] = {-15, 0, 0}, up[3] = {0, 1, 0};
    double m[16];
    d_identity(m);
    d_look_at(m, e, c, up);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_look_atx(ctx, tu_fx(e[0]), tu_fx(e[1]), tu_fx(e[2]), tu_fx(c[0]), tu_fx(c[1]), tu_fx(c[2]), tu_fx(up[0]),
                 tu_fx(up[1]), tu_fx(up[2]));
    static const double pts[][4] = {{0, 0, 0, 1}, {90, 25, -80, 1}, {-100, 40, 100, 1}, {60, -20, 60, 1}};
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        double got[4], exact[4];
        eye_of(ctx, pts[i], got);
        d_apply(m, pts[i], exact);
        check_point("look-at", got, exact, TIGHT_ULPS);
    }
}

/* every entry of get_matrixx is the exact entry rounded (where it is not within 2^-10 unit of a
 * tie, which a 30-bit entry could round either way) */
static void check_rounded(const char *what, lux_context *ctx, lux_enum which, const double exact[16])
{
    lux_fixed got[16];
    lux_get_matrixx(ctx, which, got);
    for (int i = 0; i < 16; i++) {
        double u = exact[i] * 65536, frac = u - floor(u);
        if (fabs(frac - 0.5) < 1.0 / 1024) continue;
        if ((double)got[i] != floor(u + 0.5))
            fail_msg("%s: entry %d is %d, the exact %.6f rounds to %.0f", what, i, got[i], u, floor(u + 0.5));
    }
}

/* Float builders on a fixed context take their arguments as construction values (a float's 24
 * bits), not rounded to S15.16 first: with arguments no S15.16 value equals (a scale of 1.3 is
 * 2^-17 off there, 50 units at a coordinate of 100), points land within TIGHT_ULPS of the double
 * evaluation of the same float arguments, and the projection's entries round as the exact ones. */
static void test_float_builders(void **state)
{
    (void)state;
    lux_context *ctx = open_fixed();
    const float e[3] = {-1.2f, 1.2f, -3.2f}, c[3] = {0.1f, 0.75f, 0.3f}, up[3] = {0.01f, 1, 0.02f};
    const float ax[3] = {0.3f, 0.7f, 0.1f}, sc[3] = {1.3f, 0.7f, 2.1f}, tr[3] = {0.1f, -0.35f, 2.7f};
    double m[16], de[3], dc[3], dup[3];
    for (int k = 0; k < 3; k++) { de[k] = e[k]; dc[k] = c[k]; dup[k] = up[k]; }
    d_identity(m);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_look_atf(ctx, e[0], e[1], e[2], c[0], c[1], c[2], up[0], up[1], up[2]); d_look_at(m, de, dc, dup);
    lux_rotatef(ctx, 20, ax[0], ax[1], ax[2]); d_rotate(m, 20, ax[0], ax[1], ax[2]);
    lux_scalef(ctx, sc[0], sc[1], sc[2]);      d_scale(m, sc[0], sc[1], sc[2]);
    lux_translatef(ctx, tr[0], tr[1], tr[2]);  d_translate(m, tr[0], tr[1], tr[2]);
    static const double pts[][4] = {{100, -73.25, 58.5, 1}, {-120.5, 99.75, 12, 1}, {1, 2, 3, 1}, {0.125, -0.5, 140, 1}};
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        double got[4], exact[4];
        eye_of(ctx, pts[i], got);
        d_apply(m, pts[i], exact);
        check_point("float builders", got, exact, TIGHT_ULPS);
    }
    /* gluPerspective(40, 1.333333, 0.1, 20) and glFrustum of the same float values */
    const float asp = 1.333333f, zn = 0.1f, zf = 20.3f;
    double f = 1 / tan(20 * PI / 180), p[16];
    for (int i = 0; i < 16; i++) p[i] = 0;
    p[0] = f / asp; p[5] = f; p[10] = ((double)zf + zn) / ((double)zn - zf); p[11] = -1;
    p[14] = 2.0 * zf * zn / ((double)zn - zf);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 40, asp, zn, zf);
    check_rounded("perspectivef", ctx, LUX_PROJECTION_MATRIX, p);
    const float l = -0.07f, r = 0.09f, b = -0.05f, t = 0.065f;
    for (int i = 0; i < 16; i++) p[i] = 0;
    p[0] = 2.0 * zn / ((double)r - l); p[5] = 2.0 * zn / ((double)t - b);
    p[8] = ((double)r + l) / ((double)r - l); p[9] = ((double)t + b) / ((double)t - b);
    p[10] = ((double)zf + zn) / ((double)zn - zf); p[11] = -1; p[14] = 2.0 * zf * zn / ((double)zn - zf);
    lux_load_identity(ctx);
    lux_frustumf(ctx, l, r, b, t, zn, zf);
    check_rounded("frustumf", ctx, LUX_PROJECTION_MATRIX, p);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

/* The normal matrix (inverse transpose of the modelview's upper 3x3) is computed from the
 * matrix's 30-bit entries and rounded once: the diffuse term of a directional light along z with
 * white colours is the transformed normal's z, which must be within 1.5 S15.16 units of double.
 * A model scaled down to 0.03..0.07 has entries S15.16 holds to 1 part in 2000 only: cofactors of
 * those missed by tens of units. */
static void test_normal_matrix(void **state)
{
    (void)state;
    lux_context *ctx = open_fixed();
    double m[16], ninv[9];
    d_identity(m);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_rotatex(ctx, tu_fx(37), tu_fx(1), tu_fx(2), tu_fx(0.5)); d_rotate(m, 37, 1, 2, 0.5);
    lux_scalex(ctx, tu_fx(0.05), tu_fx(0.03), tu_fx(0.07));   d_scale(m, 0.05, 0.03, 0.07); /* a small model */
    lux_rotatex(ctx, tu_fx(-21), tu_fx(0.3), tu_fx(1), tu_fx(0)); d_rotate(m, -21, 0.3, 1, 0);
    /* inverse transpose of the upper 3x3, in double */
#define M(r, c) m[(c) * 4 + (r)]
    double cof[9] = {M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1), M(1, 2) * M(2, 0) - M(1, 0) * M(2, 2),
                     M(1, 0) * M(2, 1) - M(1, 1) * M(2, 0), M(0, 2) * M(2, 1) - M(0, 1) * M(2, 2),
                     M(0, 0) * M(2, 2) - M(0, 2) * M(2, 0), M(0, 1) * M(2, 0) - M(0, 0) * M(2, 1),
                     M(0, 1) * M(1, 2) - M(0, 2) * M(1, 1), M(0, 2) * M(1, 0) - M(0, 0) * M(1, 2),
                     M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0)};
    double det = M(0, 0) * cof[0] + M(0, 1) * cof[1] + M(0, 2) * cof[2];
#undef M
    for (int i = 0; i < 9; i++) ninv[i] = cof[i] / det;
    /* lighting: one directional light along +z, white diffuse, nothing else */
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_push_matrix(ctx);
    lux_load_identity(ctx);
    const lux_fixed pos[4] = {0, 0, LUX_FIXED_ONE, 0}, zero[4] = {0, 0, 0, LUX_FIXED_ONE},
                    white[4] = {LUX_FIXED_ONE, LUX_FIXED_ONE, LUX_FIXED_ONE, LUX_FIXED_ONE};
    lux_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, pos);
    lux_pop_matrix(ctx);
    lux_light_modelxv(ctx, LUX_LIGHT_MODEL_AMBIENT, zero);
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, zero);
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, white);
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, zero);
    static const double normals[][3] = {{0.004, 0.006, 0.01}, {-0.006, 0.008, 0.012}, {0.003, 0.005, 0.009}, {0.002, 0.003, 0.013}};
    double worst = 0;
    for (size_t i = 0; i < sizeof normals / sizeof normals[0]; i++) {
        const double *n = normals[i];
        double z = ninv[6] * n[0] + ninv[7] * n[1] + ninv[8] * n[2]; /* row 2 of N (cofactors row-major) */
        if (!(z > 0.05 && z < 0.95)) fail_msg("normal %zu: z %.4f leaves the diffuse term's range", i, z);
        lux_fixed p[4] = {0, 0, 0, LUX_FIXED_ONE}, nx[3] = {tu_fx(n[0]), tu_fx(n[1]), tu_fx(n[2])}, fr[4];
        double zq = ninv[6] * (nx[0] / 65536.0) + ninv[7] * (nx[1] / 65536.0) + ninv[8] * (nx[2] / 65536.0);
        lux_lit_colorx(ctx, p, nx, fr, NULL);
        double err = fabs(fr[0] / 65536.0 - zq) * 65536;
        if (err > worst) worst = err;
    }
    print_message("[ fixed ] normal matrix: largest error of n.L %.3f S15.16 units (bound 1.5)\n", worst);
    if (worst > 1.5) fail_msg("the transformed normal is %.3f S15.16 units off", worst);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

static void test_get_matrix_rounds(void **state)
{
    (void)state;
    lux_context *ctx = open_fixed();
    double m[16];
    /* glu's perspective and look-at */
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_perspectivex(ctx, tu_fx(40), tu_fx(1.5), tu_fx(20), tu_fx(600));
    double f = 1 / tan(20 * PI / 180), p[16] = {0};
    p[0] = f / 1.5; p[5] = f; p[10] = (600.0 + 20) / (20 - 600); p[11] = -1; p[14] = 2 * 600.0 * 20 / (20 - 600);
    check_rounded("perspective", ctx, LUX_PROJECTION_MATRIX, p);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    const double e[3] = {0, 140, 220}, c[3] = {-15, 0, 0}, up[3] = {0, 1, 0};
    lux_look_atx(ctx, tu_fx(e[0]), tu_fx(e[1]), tu_fx(e[2]), tu_fx(c[0]), tu_fx(c[1]), tu_fx(c[2]), tu_fx(up[0]),
                 tu_fx(up[1]), tu_fx(up[2]));
    d_identity(m);
    d_look_at(m, e, c, up);
    check_rounded("look-at", ctx, LUX_MODELVIEW_MATRIX, m);
    /* a float matrix keeps its precision on a fixed context: 0.0001234 is 8.087 S15.16 units, so
     * rounded on entry and scaled by 1000 it would read 8000, not round(8087.1) */
    float small[16] = {0.0001234f, 0, 0, 0, 0, 0.7071068f, 0.0000731f, 0, 0, -0.0000731f, 0.7071068f, 0, 0, 0, 0, 1};
    lux_load_matrixf(ctx, small);
    lux_scalex(ctx, tu_fx(1000), tu_fx(1000), tu_fx(1000));
    for (int i = 0; i < 16; i++) m[i] = (double)small[i] * (i % 4 == 3 || i >= 12 ? 1 : 1000);
    m[15] = 1;
    check_rounded("float matrix times scale 1000", ctx, LUX_MODELVIEW_MATRIX, m);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

/* huge values saturate to +-INT32_MAX (S15.16's range), as before; no error, no overflow */
static void test_huge_values(void **state)
{
    (void)state;
    lux_context *ctx = open_fixed();
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_scalex(ctx, tu_fx(30000), tu_fx(-30000), tu_fx(1));
    lux_scalex(ctx, tu_fx(30000), tu_fx(30000), tu_fx(1));
    lux_translatex(ctx, INT32_MAX, -INT32_MAX, INT32_MAX);
    lux_fixed got[16];
    lux_get_matrixx(ctx, LUX_MODELVIEW_MATRIX, got);
    assert_int_equal(got[0], INT32_MAX);
    assert_int_equal(got[5], -INT32_MAX);
    assert_int_equal(got[10], 65536);
    assert_int_equal(got[12], INT32_MAX);
    assert_int_equal(got[13], INT32_MAX); /* -30000 * 30000 * -32768 */
    lux_fixed p[4] = {INT32_MAX, -INT32_MAX, INT32_MAX, INT32_MAX}, e[4];
    lux_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, p);
    lux_get_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, e);
    assert_int_equal(e[0], INT32_MAX);
    assert_int_equal(e[1], INT32_MAX);
    /* a frustum two S15.16 units wide: 2n / (r - l) = 65536, beyond the range */
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_frustumx(ctx, -1, 1, -1, 1, tu_fx(1), tu_fx(100));
    lux_get_matrixx(ctx, LUX_PROJECTION_MATRIX, got);
    assert_int_equal(got[0], INT32_MAX);
    assert_int_equal(got[5], INT32_MAX);
    assert_int_equal(got[11], -65536);
    lux_load_matrixx(ctx, (const lux_fixed[16]){INT32_MAX, -INT32_MAX, INT32_MIN, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    lux_mult_matrixx(ctx, (const lux_fixed[16]){INT32_MAX, 0, 0, 0, 0, INT32_MAX, 0, 0, 0, 0, INT32_MAX, 0, 0, 0, 0, INT32_MAX});
    lux_get_matrixx(ctx, LUX_PROJECTION_MATRIX, got);
    assert_int_equal(got[0], INT32_MAX);
    assert_int_equal(got[1], -INT32_MAX);
    assert_int_equal(got[2], -INT32_MAX);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

/* lux__wide's 128-bit products and quotients against __int128 */
__extension__ typedef __int128 i128;
static uint64_t rng = 0x0123456789abcdefull;
static int64_t rnd_wide(void)
{
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    uint64_t r = rng ^ (rng >> 29);
    int64_t v = (int64_t)(r >> (r % 40 + 1)); /* every magnitude below 2^62 */
    return (r >> 7) & 1 ? -v : v;
}
static int64_t sat_ref(i128 v) { return v > INT64_MAX ? INT64_MAX : v < -(i128)INT64_MAX ? -INT64_MAX : (int64_t)v; }
static void test_wide_ops(void **state)
{
    (void)state;
    for (int i = 0; i < 200000; i++) {
        int64_t a = rnd_wide(), b = rnd_wide(), c = rnd_wide();
        i128 p = (i128)a * b;
        /* round half up on magnitudes, as lux__wd_* */
        i128 mag = p < 0 ? -p : p;
        i128 m1 = (mag + ((i128)1 << 29)) >> 30;
        assert_true(lux__wd_mul(a, b) == sat_ref(p < 0 ? -m1 : m1));
        if (c == 0) continue;
        i128 d = c < 0 ? -(i128)c : c, q = (mag + d / 2) / d;
        int neg = (p < 0) != (c < 0);
        assert_true(lux__wd_muldiv(a, b, c) == sat_ref(neg ? -q : q));
    }
}

/* Case i of a matrix (mantissas under 2^30 >> i % 3, exponents 16 .. 30) and a vector with vfrac
 * fraction bits, a point (w = 1: the product-free path) for odd i */
static void rnd_case(int i, int vfrac, lux__mat_x *m, lux_fixed v[4])
{
    for (int k = 0; k < 16; k++) m->q[k] = (int32_t)(rnd_wide() >> 32) >> (i % 3);
    for (int c = 0; c < 4; c++) m->e[c] = (int8_t)(16 + (i + 5 * c) % 15);
    for (int k = 0; k < 4; k++) v[k] = (lux_fixed)(rnd_wide() >> 32);
    if (i & 1) v[3] = (lux_fixed)1 << vfrac;
}

/* lux__mx_apply against the formula in __int128: the sum of each
 * entry times the component, exact, rounded once */
static void test_apply_exact(void **state)
{
    (void)state;
    for (int i = 0; i < 20000; i++) {
        lux__mat_x m;
        lux_fixed v[4], out[4];
        rnd_case(i, 16, &m, v);
        lux__mx_apply(&m, v, out, 4);
        for (int r = 0; r < 4; r++) {
            i128 s = 0; /* units 2^-30: each product taken down e - 14 bits, floored, as documented */
            for (int c = 0; c < 4; c++) s += ((i128)m.q[4 * c + r] * v[c]) >> (m.e[c] - 14);
            s = (s + (1 << 13)) >> 14;
            int32_t want = s > INT32_MAX ? INT32_MAX : s < -INT32_MAX ? -INT32_MAX : (int32_t)s;
            if (out[r] != want) fail_msg("apply row %d: %d, want %d", r, out[r], want);
        }
    }
}

/* lux__mx_sums for positions with more fraction bits (a float's, in block form) against the
 * formula in __int128: each product floored at 2^-30, summed exactly */
static void test_sums_exact(void **state)
{
    (void)state;
    for (int i = 0; i < 20000; i++) {
        lux__mat_x m;
        lux_fixed v[4];
        int vfrac = 16 + i % 15;
        rnd_case(i, vfrac, &m, v);
        int64_t s[4];
        lux__mx_sums(&m, v, vfrac, s, 4);
        for (int r = 0; r < 4; r++) {
            i128 want = 0;
            for (int c = 0; c < 4; c++) want += ((i128)m.q[4 * c + r] * v[c]) >> (m.e[c] + vfrac - 30);
            if (s[r] != (int64_t)want) fail_msg("sums row %d, vfrac %d: %lld, want %lld", r, vfrac, (long long)s[r], (long long)want);
        }
    }
}

/* Float positions on a fixed context keep their 24 bits to the window (issue 5: the fixed pipeline
 * against the float one). A mesh of 0.016 units scaled by 5, 0.15 from the eye under a perspective
 * projection, in a 64 x 64 window: a rounding of its positions to S15.16 moves a vertex by tens of
 * the raster's 1/256-pixel units, S15.16 eye or clip positions by up to about half a unit. Reference: the window position in
 * double from the same float values, snapped to 1/256 pixel (round to nearest), and the pixels
 * whose centres lie strictly inside the snapped triangle (exact integer edge functions). Triangles
 * with a vertex within 0.1 unit of a rounding boundary, or a pixel centre on an edge, are skipped:
 * there the reference cannot tell. Both numerics, through lux_vertex3f and a float array. */
#define COV_W 64
static void cov_reference(const double m[16], const float tri[9], int64_t win[3][2], int *ok)
{
    *ok = 1;
    for (int i = 0; i < 3; i++) {
        double p[4] = {tri[3 * i], tri[3 * i + 1], tri[3 * i + 2], 1}, c[4];
        d_apply(m, p, c);
        for (int k = 0; k < 2; k++) {
            double w = (c[k] / c[3] + 1) * COV_W / 2 * 256; /* GL window x or y (up), 1/256 pixel */
            double f = w - floor(w);
            if (fabs(f - 0.5) < 0.1) *ok = 0;
            win[i][k] = (int64_t)floor(w + 0.5);
        }
    }
}
static void test_float_positions_to_window(void **state)
{
    (void)state;
    static const lux_numeric numerics[2] = {LUX_FIXED, LUX_FLOAT};
    uint64_t seed = 0x5eed1234abcdull;
    double m[16];
    d_identity(m);
    double fr[16] = {0};
    const double l = 0.04f, nr = 0.1f, fa = 10, z = 0.15f;
    fr[0] = 2 * nr / (2 * l); fr[5] = fr[0]; /* frustum(-l .. l, -l .. l, nr, fa) */
    fr[10] = -(fa + nr) / (fa - nr); fr[11] = -1; fr[14] = -2 * fa * nr / (fa - nr);
    d_mult(m, fr);
    d_translate(m, 0, 0, -z);
    d_scale(m, 5, 5, 5);
    int tested = 0;
    for (int n = 0; n < 2; n++)
        for (int path = 0; path < 2; path++) {
            lux_context *ctx = tu_open_fmt(&tu_fb0, COV_W, COV_W, LUX_RGBA8888, numerics[n]);
            tu_frustum(ctx, -0.04f, 0.04f, -0.04f, 0.04f, 0.1f, 10.0f);
            lux_translatef(ctx, 0, 0, -0.15f);
            lux_scalef(ctx, 5, 5, 5);
            for (int t = 0; t < 150; t++) {
                float tri[9];
                for (int k = 0; k < 9; k++) {
                    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
                    tri[k] = (float)((double)(seed >> 11) / 9007199254740992.0 * 0.016 - 0.008) + (k % 3 == 0 ? 0.00123f : 0.0f);
                }
                int64_t win[3][2];
                int ok;
                cov_reference(m, tri, win, &ok);
                int64_t area = (win[1][0] - win[0][0]) * (win[2][1] - win[0][1]) - (win[1][1] - win[0][1]) * (win[2][0] - win[0][0]);
                if (!ok || llabs(area) < (int64_t)256 * 256 * 40) continue; /* (and not a sliver) */
                unsigned char want[COV_W * COV_W];
                for (int y = 0; y < COV_W && ok; y++)
                    for (int x = 0; x < COV_W && ok; x++) {
                        int64_t px = (int64_t)x * 256 + 128, py = (int64_t)y * 256 + 128, e[3];
                        for (int i = 0; i < 3; i++) {
                            const int64_t *a = win[i], *b = win[(i + 1) % 3];
                            e[i] = (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
                            if (e[i] == 0) ok = 0;
                        }
                        want[y * COV_W + x] = area > 0 ? (e[0] > 0 && e[1] > 0 && e[2] > 0) : (e[0] < 0 && e[1] < 0 && e[2] < 0);
                    }
                if (!ok) continue;
                lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
                if (path == 0) {
                    lux_begin(ctx, LUX_TRIANGLES);
                    for (int i = 0; i < 3; i++) lux_vertex3f(ctx, tri[3 * i], tri[3 * i + 1], tri[3 * i + 2]);
                    lux_end(ctx);
                } else {
                    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
                    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, tri);
                    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 3);
                    lux_disable_client_state(ctx, LUX_VERTEX_ARRAY);
                }
                assert_int_equal(lux_finish(ctx), LUX_OK);
                int wrong = 0;
                for (int y = 0; y < COV_W; y++)
                    for (int x = 0; x < COV_W; x++) wrong += (tu_px(&tu_fb0, x, y)[0] != 0) != want[y * COV_W + x];
                if (wrong)
                    fail_msg("%s, %s: triangle %d covers %d pixels other than the exact snap", numerics[n] == LUX_FIXED ? "fixed" : "float",
                             path ? "float array" : "lux_vertex3f", t, wrong);
                tested++;
            }
        }
    print_message("[ window ] %d triangles, every pixel as the exact snap\n", tested);
    assert_true(tested > 100);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chain_vertex),
        cmocka_unit_test(test_look_at_vertex),
        cmocka_unit_test(test_get_matrix_rounds),
        cmocka_unit_test(test_float_builders),
        cmocka_unit_test(test_normal_matrix),
        cmocka_unit_test(test_huge_values),
        cmocka_unit_test(test_wide_ops),
        cmocka_unit_test(test_apply_exact),
        cmocka_unit_test(test_sums_exact),
        cmocka_unit_test(test_float_positions_to_window),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
