/* Context creation, defaults (as the OpenGL 1.5 specification's state tables 6.9-6.12 give them),
 * the GL error state (a bad call sets the error and changes nothing), the matrix stacks and the
 * matrix operations (the formulas of GL 1.5 section 2.11.2 and GLU's gluPerspective / gluLookAt,
 * evaluated here in double). Run on a float and on a fixed-point context. */
#include "util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* Matrix tolerance: float contexts keep single precision (1e-5 on entries of order 1..10); the
 * fixed-point context keeps S15.16 entries (LSB 1.5e-5) from fixed-point sine and cosine, for which
 * 5e-4 is a generous bound that still catches any wrong formula. */
static double mtol(void)
{
    return tu_numeric == LUX_FIXED ? 5e-4 : 1e-5;
}

static lux_context *open8(void)
{
    return tu_open(&tu_fb0, 8, 8);
}

/* ---- matrices in double, column-major as GL ------------------------------------------------- */

typedef struct m4 {
    double m[16];
} m4;

static m4 m_identity(void)
{
    m4 r;
    int i;
    for (i = 0; i < 16; i++)
        r.m[i] = (i % 5 == 0) ? 1 : 0;
    return r;
}

static m4 m_mul(m4 a, m4 b)
{
    m4 r;
    int c, rr, k;
    for (c = 0; c < 4; c++)
        for (rr = 0; rr < 4; rr++) {
            double s = 0;
            for (k = 0; k < 4; k++)
                s += a.m[k * 4 + rr] * b.m[c * 4 + k];
            r.m[c * 4 + rr] = s;
        }
    return r;
}

#define M(r, row, col) ((r).m[(col) * 4 + (row)])

static m4 m_translate(double x, double y, double z)
{
    m4 r = m_identity();
    M(r, 0, 3) = x;
    M(r, 1, 3) = y;
    M(r, 2, 3) = z;
    return r;
}

static m4 m_scale(double x, double y, double z)
{
    m4 r = m_identity();
    M(r, 0, 0) = x;
    M(r, 1, 1) = y;
    M(r, 2, 2) = z;
    return r;
}

/* GL 1.5 (2.11.2): R = u u^T + cos(t) (I - u u^T) + sin(t) S, u the unit axis. */
static m4 m_rotate(double deg, double x, double y, double z)
{
    m4 r = m_identity();
    double l = sqrt(x * x + y * y + z * z), t = deg * PI / 180, c = cos(t), s = sin(t);
    double u[3], S[3][3];
    int i, j;
    u[0] = x / l;
    u[1] = y / l;
    u[2] = z / l;
    S[0][0] = 0;
    S[0][1] = -u[2];
    S[0][2] = u[1];
    S[1][0] = u[2];
    S[1][1] = 0;
    S[1][2] = -u[0];
    S[2][0] = -u[1];
    S[2][1] = u[0];
    S[2][2] = 0;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            M(r, i, j) = u[i] * u[j] + c * ((i == j) - u[i] * u[j]) + s * S[i][j];
    return r;
}

static m4 m_frustum(double l, double r_, double b, double t, double n, double f)
{
    m4 r;
    memset(&r, 0, sizeof r);
    M(r, 0, 0) = 2 * n / (r_ - l);
    M(r, 0, 2) = (r_ + l) / (r_ - l);
    M(r, 1, 1) = 2 * n / (t - b);
    M(r, 1, 2) = (t + b) / (t - b);
    M(r, 2, 2) = -(f + n) / (f - n);
    M(r, 2, 3) = -2 * f * n / (f - n);
    M(r, 3, 2) = -1;
    return r;
}

static m4 m_ortho(double l, double r_, double b, double t, double n, double f)
{
    m4 r = m_identity();
    M(r, 0, 0) = 2 / (r_ - l);
    M(r, 0, 3) = -(r_ + l) / (r_ - l);
    M(r, 1, 1) = 2 / (t - b);
    M(r, 1, 3) = -(t + b) / (t - b);
    M(r, 2, 2) = -2 / (f - n);
    M(r, 2, 3) = -(f + n) / (f - n);
    return r;
}

/* gluPerspective: f = cot(fovy/2). */
static m4 m_perspective(double fovy, double aspect, double zn, double zf)
{
    m4 r;
    double f = 1 / tan(fovy * PI / 360);
    memset(&r, 0, sizeof r);
    M(r, 0, 0) = f / aspect;
    M(r, 1, 1) = f;
    M(r, 2, 2) = (zf + zn) / (zn - zf);
    M(r, 2, 3) = 2 * zf * zn / (zn - zf);
    M(r, 3, 2) = -1;
    return r;
}

static void cross(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

static void unit(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= l;
    v[1] /= l;
    v[2] /= l;
}

/* gluLookAt: f = unit(centre - eye), s = unit(f x up), u = s x f; rows s, u, -f; then
 * translate(-eye). */
static m4 m_look_at(const double e[3], const double c[3], const double up[3])
{
    m4 r = m_identity();
    double f[3], s[3], u[3];
    int i;
    for (i = 0; i < 3; i++)
        f[i] = c[i] - e[i];
    unit(f);
    cross(f, up, s);
    unit(s);
    cross(s, f, u);
    for (i = 0; i < 3; i++) {
        M(r, 0, i) = s[i];
        M(r, 1, i) = u[i];
        M(r, 2, i) = -f[i];
    }
    return m_mul(r, m_translate(-e[0], -e[1], -e[2]));
}

static void check_matrix(lux_context *ctx, lux_enum which, m4 expect, const char *what)
{
    float got[16];
    int i, bad = -1;
    for (i = 0; i < 16; i++)
        got[i] = -999.0f;
    lux_get_matrixf(ctx, which, got);
    for (i = 0; i < 16; i++)
        if (!(fabs((double)got[i] - expect.m[i]) <= mtol() * (1 + fabs(expect.m[i]))))
            bad = i;
    if (bad >= 0) {
        int r;
        print_message("%s [%s]: expected (rows) vs got\n", what, tu_numeric_label());
        for (r = 0; r < 4; r++)
            print_message("  %10.6f %10.6f %10.6f %10.6f   |  %10.6f %10.6f %10.6f %10.6f\n", M(expect, r, 0),
                          M(expect, r, 1), M(expect, r, 2), M(expect, r, 3), (double)got[r],
                          (double)got[4 + r], (double)got[8 + r], (double)got[12 + r]);
        fail_msg("%s [%s]: matrix element %d (row %d, column %d) = %.6f, expected %.6f", what, tu_numeric_label(),
                 bad, bad % 4, bad / 4, (double)got[bad], expect.m[bad]);
    }
}

/* ---- context creation ----------------------------------------------------------------------- */

static union {
    uint64_t align;
    unsigned char b[LUX_CONTEXT_SIZE_MAX + 16];
} big;
static uint32_t cbuf[16 * 16], dbuf[16 * 16];

static lux_desc small_desc(void)
{
    lux_desc d;
    memset(&d, 0, sizeof d);
    d.width = 16;
    d.height = 16;
    d.numeric = tu_numeric;
    d.color = cbuf;
    d.depth = dbuf;
    return d;
}

static void expect_init(lux_status want, lux_status got, const char *what)
{
    if (got != want)
        fail_msg("lux_init with %s [%s]: %d (%s), expected %d (%s)", what, tu_numeric_label(), (int)got,
                 lux_status_string(got), (int)want, lux_status_string(want));
}

static void test_init(void **state)
{
    lux_context *ctx = NULL;
    lux_desc d = small_desc();
    size_t need = lux_context_size();
    (void)state;
    assert_true(need > 0);
    assert_true(need <= LUX_CONTEXT_SIZE_MAX);
    expect_init(LUX_OK, lux_init(&ctx, big.b, need, &d), "exactly lux_context_size() bytes");
    assert_non_null(ctx);
    assert_non_null(lux_status_string(LUX_OK));
    expect_init(LUX_ERR_STORAGE, lux_init(&ctx, big.b, need - 1, &d), "one byte too few");
    expect_init(LUX_ERR_STORAGE, lux_init(&ctx, big.b + 4, need + 8, &d), "storage misaligned by 4");
    expect_init(LUX_ERR_ARGUMENT, lux_init(NULL, big.b, sizeof big.b, &d), "a null context pointer");
    expect_init(LUX_ERR_ARGUMENT, lux_init(&ctx, big.b, sizeof big.b, NULL), "a null desc");
    {
        lux_status st = lux_init(&ctx, NULL, sizeof big.b, &d);
        if (st != LUX_ERR_ARGUMENT && st != LUX_ERR_STORAGE)
            fail_msg("lux_init with null storage: %d, expected LUX_ERR_ARGUMENT or LUX_ERR_STORAGE", (int)st);
    }
    d = small_desc();
    d.width = 0;
    expect_init(LUX_ERR_ARGUMENT, lux_init(&ctx, big.b, sizeof big.b, &d), "width 0");
    d = small_desc();
    d.height = -3;
    expect_init(LUX_ERR_ARGUMENT, lux_init(&ctx, big.b, sizeof big.b, &d), "height -3");
    d = small_desc();
    d.width = LUX_MAX_SIZE + 1;
    expect_init(LUX_ERR_ARGUMENT, lux_init(&ctx, big.b, sizeof big.b, &d), "width LUX_MAX_SIZE + 1");
    d = small_desc();
    d.color = NULL;
    expect_init(LUX_ERR_ARGUMENT, lux_init(&ctx, big.b, sizeof big.b, &d), "no colour buffer");
    d = small_desc();
    d.depth = NULL;
    expect_init(LUX_ERR_ARGUMENT, lux_init(&ctx, big.b, sizeof big.b, &d), "no depth buffer (DEPTH32)");
    d.depth_format = LUX_DEPTH_NONE;
    expect_init(LUX_OK, lux_init(&ctx, big.b, sizeof big.b, &d), "no depth buffer, LUX_DEPTH_NONE");
    d = small_desc();
    d.format = LUX_FORMAT_COUNT;
    expect_init(LUX_ERR_ARGUMENT, lux_init(&ctx, big.b, sizeof big.b, &d), "an unknown format");
    d = small_desc();
    d.numeric = (lux_numeric)7;
    expect_init(LUX_ERR_ARGUMENT, lux_init(&ctx, big.b, sizeof big.b, &d), "an unknown numeric");
    d = small_desc();
    d.depth_format = (lux_depth_format)9;
    expect_init(LUX_ERR_ARGUMENT, lux_init(&ctx, big.b, sizeof big.b, &d), "an unknown depth format");
    d = small_desc();
    d.band_rows = 8;
    expect_init(LUX_ERR_WORK, lux_init(&ctx, big.b, sizeof big.b, &d), "bands without desc.work");
}

static void test_desc_defaults(void **state)
{
    lux_context *ctx = NULL;
    lux_desc d = small_desc();
    const lux_desc *g;
    (void)state;
    expect_init(LUX_OK, lux_init(&ctx, big.b, sizeof big.b, &d), "a minimal desc");
    g = lux_get_desc(ctx);
    assert_non_null(g);
    assert_int_equal(g->width, 16);
    assert_int_equal(g->height, 16);
    assert_int_equal(g->numeric, tu_numeric);
    assert_int_equal(g->format, LUX_RGBA8888);
    assert_int_equal(g->color_stride, 16 * 4);
    assert_int_equal(g->depth_format, LUX_DEPTH32);
    assert_int_equal(g->depth_stride, 16 * 4);
    assert_int_equal(g->band_rows, 0);
    assert_string_equal(lux_numeric_name(ctx), tu_numeric == LUX_FIXED ? "fixed" : "float");
    assert_int_equal(lux_color_buffer_size(&d), 16 * 16 * 4);
    assert_int_equal(lux_depth_buffer_size(&d), 16 * 16 * 4);
    d.depth_format = LUX_DEPTH16;
    assert_int_equal(lux_depth_buffer_size(&d), 16 * 16 * 2);
    d.numeric = LUX_NUMERIC_DEFAULT;
    d.depth_format = LUX_DEPTH_DEFAULT;
    expect_init(LUX_OK, lux_init(&ctx, big.b, sizeof big.b, &d), "numeric default");
    assert_int_equal(lux_get_desc(ctx)->numeric, LUX_FLOAT);
    assert_string_equal(lux_numeric_name(ctx), "float");
}

/* ---- defaults ----------------------------------------------------------------------------------- */

/* Read-back tolerance: exact up to the float conversion; S15.16 holds 0.2 as 13107/65536. */
static void check4(const char *what, const float *got, double a, double b, double c, double d)
{
    tu_check_rgba(what, got, a, b, c, d, tu_numeric == LUX_FIXED ? 1.0 / 65536 : 1e-6);
}

static void test_default_state(void **state)
{
    static const lux_enum caps[] = {LUX_LIGHTING, LUX_DEPTH_TEST, LUX_CULL_FACE, LUX_NORMALIZE,
                                    LUX_RESCALE_NORMAL, LUX_COLOR_MATERIAL, LUX_DITHER,
                                    LUX_PHONG_SPECULAR, LUX_AFFINE};
    lux_context *ctx = open8();
    float v[4];
    char what[80];
    size_t i;
    int l;
    (void)state;
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    for (i = 0; i < sizeof caps / sizeof caps[0]; i++)
        if (lux_is_enabled(ctx, caps[i]))
            fail_msg("capability 0x%x is enabled by default", caps[i]);
    for (l = 0; l < LUX_MAX_LIGHTS; l++) {
        lux_enum L = (lux_enum)(LUX_LIGHT0 + l);
        double c = l == 0 ? 1 : 0;
        if (lux_is_enabled(ctx, L))
            fail_msg("light %d enabled by default", l);
#define GETL(p) (v[0] = v[1] = v[2] = v[3] = -99.0f, lux_get_lightfv(ctx, L, (p), v), v)
        snprintf(what, sizeof what, "light %d ambient", l);
        check4(what, GETL(LUX_AMBIENT), 0, 0, 0, 1);
        snprintf(what, sizeof what, "light %d diffuse", l);
        check4(what, GETL(LUX_DIFFUSE), c, c, c, 1);
        snprintf(what, sizeof what, "light %d specular", l);
        check4(what, GETL(LUX_SPECULAR), c, c, c, 1);
        snprintf(what, sizeof what, "light %d position", l);
        check4(what, GETL(LUX_POSITION), 0, 0, 1, 0);
        snprintf(what, sizeof what, "light %d spot direction", l);
        check4(what, GETL(LUX_SPOT_DIRECTION), 0, 0, -1, -99);
        snprintf(what, sizeof what, "light %d spot exponent, cutoff", l);
        check4(what, GETL(LUX_SPOT_EXPONENT), 0, -99, -99, -99);
        check4(what, GETL(LUX_SPOT_CUTOFF), 180, -99, -99, -99);
        snprintf(what, sizeof what, "light %d attenuation", l);
        check4(what, GETL(LUX_CONSTANT_ATTENUATION), 1, -99, -99, -99);
        check4(what, GETL(LUX_LINEAR_ATTENUATION), 0, -99, -99, -99);
        check4(what, GETL(LUX_QUADRATIC_ATTENUATION), 0, -99, -99, -99);
#undef GETL
    }
    for (l = 0; l < 2; l++) {
        lux_enum face = l ? LUX_BACK : LUX_FRONT;
        const char *fn = l ? "back" : "front";
#define GETM(p) (v[0] = v[1] = v[2] = v[3] = -99.0f, lux_get_materialfv(ctx, face, (p), v), v)
        snprintf(what, sizeof what, "%s material ambient", fn);
        check4(what, GETM(LUX_AMBIENT), 0.2, 0.2, 0.2, 1);
        snprintf(what, sizeof what, "%s material diffuse", fn);
        check4(what, GETM(LUX_DIFFUSE), 0.8, 0.8, 0.8, 1);
        snprintf(what, sizeof what, "%s material specular", fn);
        check4(what, GETM(LUX_SPECULAR), 0, 0, 0, 1);
        snprintf(what, sizeof what, "%s material emission", fn);
        check4(what, GETM(LUX_EMISSION), 0, 0, 0, 1);
        snprintf(what, sizeof what, "%s material shininess", fn);
        check4(what, GETM(LUX_SHININESS), 0, -99, -99, -99);
#undef GETM
    }
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_identity(), "default modelview");
    check_matrix(ctx, LUX_PROJECTION_MATRIX, m_identity(), "default projection");
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

/* ---- errors ------------------------------------------------------------------------------------- */

/* A snapshot of the state the error tests can read back. */
typedef struct snap {
    float light[LUX_MAX_LIGHTS][10][4];
    float mat[2][5][4];
    float mv[16], pr[16];
    int caps[8 + LUX_MAX_LIGHTS];
} snap;

static const lux_enum light_pnames[10] = {LUX_AMBIENT, LUX_DIFFUSE, LUX_SPECULAR, LUX_POSITION,
                                          LUX_SPOT_DIRECTION, LUX_SPOT_EXPONENT, LUX_SPOT_CUTOFF,
                                          LUX_CONSTANT_ATTENUATION, LUX_LINEAR_ATTENUATION,
                                          LUX_QUADRATIC_ATTENUATION};
static const lux_enum mat_pnames[5] = {LUX_AMBIENT, LUX_DIFFUSE, LUX_SPECULAR, LUX_EMISSION, LUX_SHININESS};
static const lux_enum snap_caps[8] = {LUX_LIGHTING, LUX_DEPTH_TEST, LUX_CULL_FACE, LUX_NORMALIZE,
                                      LUX_RESCALE_NORMAL, LUX_COLOR_MATERIAL, LUX_DITHER, LUX_PHONG_SPECULAR};

static void take(lux_context *ctx, snap *s)
{
    int l, p;
    memset(s, 0, sizeof *s);
    for (l = 0; l < LUX_MAX_LIGHTS; l++)
        for (p = 0; p < 10; p++)
            lux_get_lightfv(ctx, (lux_enum)(LUX_LIGHT0 + l), light_pnames[p], s->light[l][p]);
    for (l = 0; l < 2; l++)
        for (p = 0; p < 5; p++)
            lux_get_materialfv(ctx, l ? LUX_BACK : LUX_FRONT, mat_pnames[p], s->mat[l][p]);
    lux_get_matrixf(ctx, LUX_MODELVIEW_MATRIX, s->mv);
    lux_get_matrixf(ctx, LUX_PROJECTION_MATRIX, s->pr);
    for (p = 0; p < 8; p++)
        s->caps[p] = lux_is_enabled(ctx, snap_caps[p]);
    for (l = 0; l < LUX_MAX_LIGHTS; l++)
        s->caps[8 + l] = lux_is_enabled(ctx, (lux_enum)(LUX_LIGHT0 + l));
}

/* Fail if the state differs from the snapshot. */
static void unchanged(lux_context *ctx, const snap *before, const char *call)
{
    snap now;
    int l, p;
    take(ctx, &now);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR); /* the getters themselves are valid */
    for (l = 0; l < LUX_MAX_LIGHTS; l++)
        for (p = 0; p < 10; p++)
            if (memcmp(now.light[l][p], before->light[l][p], sizeof now.light[l][p]))
                fail_msg("%s [%s] changed light %d parameter 0x%x: (%g %g %g %g) -> (%g %g %g %g)", call,
                         tu_numeric_label(), l, light_pnames[p], (double)before->light[l][p][0],
                         (double)before->light[l][p][1], (double)before->light[l][p][2],
                         (double)before->light[l][p][3], (double)now.light[l][p][0],
                         (double)now.light[l][p][1], (double)now.light[l][p][2], (double)now.light[l][p][3]);
    for (l = 0; l < 2; l++)
        for (p = 0; p < 5; p++)
            if (memcmp(now.mat[l][p], before->mat[l][p], sizeof now.mat[l][p]))
                fail_msg("%s [%s] changed the %s material parameter 0x%x", call, tu_numeric_label(),
                         l ? "back" : "front", mat_pnames[p]);
    if (memcmp(now.mv, before->mv, sizeof now.mv))
        fail_msg("%s [%s] changed the modelview matrix", call, tu_numeric_label());
    if (memcmp(now.pr, before->pr, sizeof now.pr))
        fail_msg("%s [%s] changed the projection matrix", call, tu_numeric_label());
    for (p = 0; p < 8 + LUX_MAX_LIGHTS; p++)
        if (now.caps[p] != before->caps[p])
            fail_msg("%s [%s] changed an enable (index %d)", call, tu_numeric_label(), p);
}

/* A context with non-default values everywhere, so a partial write shows. */
static lux_context *busy(void)
{
    lux_context *ctx = open8();
    const float c[4] = {0.1f, 0.2f, 0.3f, 0.4f}, p[4] = {1, 2, 3, 1};
    lux_lightfv(ctx, LUX_LIGHT0, LUX_DIFFUSE, c);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, p);
    lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_CUTOFF, 45);
    lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_EXPONENT, 3);
    lux_lightf(ctx, LUX_LIGHT0, LUX_LINEAR_ATTENUATION, 0.5f);
    lux_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, c);
    lux_materialf(ctx, LUX_BACK, LUX_SHININESS, 7);
    lux_translatef(ctx, 1, 2, 3);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    return ctx;
}

#define BAD(err, call)                                   \
    do {                                                 \
        take(ctx, &s);                                   \
        call;                                            \
        tu_expect_error(ctx, (err), #call);              \
        unchanged(ctx, &s, #call);                       \
    } while (0)

static void test_invalid_enum(void **state)
{
    lux_context *ctx = busy();
    const float c[4] = {1, 1, 1, 1};
    float out[16];
    uint8_t idx[3] = {0, 1, 2};
    snap s;
    (void)state;
    BAD(LUX_INVALID_ENUM, lux_enable(ctx, 0x1234));
    BAD(LUX_INVALID_ENUM, lux_disable(ctx, 0x1234));
    BAD(LUX_INVALID_ENUM, lux_enable(ctx, LUX_LIGHT0 + LUX_MAX_LIGHTS));
    BAD(LUX_INVALID_ENUM, lux_is_enabled(ctx, 0x1234));
    BAD(LUX_INVALID_ENUM, lux_matrix_mode(ctx, LUX_MODELVIEW_MATRIX));
    BAD(LUX_INVALID_ENUM, lux_begin(ctx, 0x000A));
    BAD(LUX_INVALID_ENUM, lux_shade_model(ctx, LUX_FRONT));
    BAD(LUX_INVALID_ENUM, lux_front_face(ctx, LUX_FRONT));
    BAD(LUX_INVALID_ENUM, lux_cull_face(ctx, LUX_CCW));
    BAD(LUX_INVALID_ENUM, lux_depth_func(ctx, 0x0208));
    BAD(LUX_INVALID_ENUM, lux_lightfv(ctx, LUX_LIGHT0 + LUX_MAX_LIGHTS, LUX_DIFFUSE, c));
    BAD(LUX_INVALID_ENUM, lux_lightfv(ctx, LUX_LIGHT0, LUX_SHININESS, c));
    BAD(LUX_INVALID_ENUM, lux_lightf(ctx, LUX_LIGHT0, LUX_POSITION, 1)); /* a vector parameter */
    BAD(LUX_INVALID_ENUM, lux_lightf(ctx, LUX_LIGHT0, LUX_DIFFUSE, 1));
    BAD(LUX_INVALID_ENUM, lux_materialfv(ctx, LUX_CCW, LUX_DIFFUSE, c));
    BAD(LUX_INVALID_ENUM, lux_materialfv(ctx, LUX_FRONT, LUX_POSITION, c));
    BAD(LUX_INVALID_ENUM, lux_materialf(ctx, LUX_FRONT, LUX_DIFFUSE, 1));
    BAD(LUX_INVALID_ENUM, lux_light_modelf(ctx, LUX_LIGHT_MODEL_AMBIENT, 1)); /* a vector parameter */
    BAD(LUX_INVALID_ENUM, lux_light_modelfv(ctx, LUX_AMBIENT, c));
    BAD(LUX_INVALID_ENUM, lux_color_material(ctx, LUX_CCW, LUX_DIFFUSE));
    BAD(LUX_INVALID_ENUM, lux_color_material(ctx, LUX_FRONT, LUX_SHININESS));
    BAD(LUX_INVALID_ENUM, lux_get_lightfv(ctx, LUX_LIGHT0 + LUX_MAX_LIGHTS, LUX_DIFFUSE, out));
    BAD(LUX_INVALID_ENUM, lux_get_lightfv(ctx, LUX_LIGHT0, LUX_EMISSION, out));
    BAD(LUX_INVALID_ENUM, lux_get_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, out));
    BAD(LUX_INVALID_ENUM, lux_get_materialfv(ctx, LUX_FRONT, LUX_POSITION, out));
    BAD(LUX_INVALID_ENUM, lux_get_matrixf(ctx, LUX_MODELVIEW, out));
    BAD(LUX_INVALID_ENUM, lux_enable_client_state(ctx, LUX_LIGHTING));
    BAD(LUX_INVALID_ENUM, lux_vertex_pointer(ctx, 3, LUX_UNSIGNED_BYTE, 0, c));
    BAD(LUX_INVALID_ENUM, lux_normal_pointer(ctx, LUX_UNSIGNED_INT, 0, c));
    BAD(LUX_INVALID_ENUM, lux_color_pointer(ctx, 4, LUX_UNSIGNED_SHORT, 0, c));
    BAD(LUX_INVALID_ENUM, lux_draw_arrays(ctx, 0x000A, 0, 3));
    BAD(LUX_INVALID_ENUM, lux_draw_elements(ctx, LUX_TRIANGLES, 3, LUX_FLOAT_TYPE, idx));
    BAD(LUX_INVALID_ENUM, lux_draw_elements(ctx, 0x000A, 3, LUX_UNSIGNED_BYTE, idx));
    assert_string_equal(lux_error_string(LUX_INVALID_ENUM), "invalid enum");
    assert_non_null(lux_error_string(LUX_NO_ERROR));
    assert_non_null(lux_error_string(LUX_STACK_OVERFLOW));
}

static void test_invalid_value(void **state)
{
    lux_context *ctx = busy();
    const float c[4] = {1, 1, 1, 1}, neg[4] = {-1, 0, 0, 0};
    snap s;
    (void)state;
    BAD(LUX_INVALID_VALUE, lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_EXPONENT, -1));
    BAD(LUX_INVALID_VALUE, lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_EXPONENT, 128.5f));
    BAD(LUX_INVALID_VALUE, lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_CUTOFF, -1));
    BAD(LUX_INVALID_VALUE, lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_CUTOFF, 90.5f));
    BAD(LUX_INVALID_VALUE, lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_CUTOFF, 179));
    BAD(LUX_INVALID_VALUE, lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_CUTOFF, 181));
    BAD(LUX_INVALID_VALUE, lux_lightf(ctx, LUX_LIGHT0, LUX_CONSTANT_ATTENUATION, -0.5f));
    BAD(LUX_INVALID_VALUE, lux_lightf(ctx, LUX_LIGHT0, LUX_LINEAR_ATTENUATION, -0.5f));
    BAD(LUX_INVALID_VALUE, lux_lightfv(ctx, LUX_LIGHT0, LUX_QUADRATIC_ATTENUATION, neg));
    BAD(LUX_INVALID_VALUE, lux_lightx(ctx, LUX_LIGHT0, LUX_SPOT_CUTOFF, LUX_FX(95)));
    BAD(LUX_INVALID_VALUE, lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, -1));
    BAD(LUX_INVALID_VALUE, lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, 129));
    BAD(LUX_INVALID_VALUE, lux_materialx(ctx, LUX_BACK, LUX_SHININESS, LUX_FX(200)));
    BAD(LUX_INVALID_VALUE, lux_viewport(ctx, 0, 0, -1, 8));
    BAD(LUX_INVALID_VALUE, lux_viewport(ctx, 0, 0, 8, -1));
    BAD(LUX_INVALID_VALUE, lux_frustumf(ctx, -1, 1, -1, 1, 0, 10));   /* near 0 */
    BAD(LUX_INVALID_VALUE, lux_frustumf(ctx, -1, 1, -1, 1, 2, 2));    /* near = far */
    BAD(LUX_INVALID_VALUE, lux_frustumf(ctx, 1, 1, -1, 1, 1, 10));    /* left = right */
    BAD(LUX_INVALID_VALUE, lux_orthof(ctx, -1, 1, 2, 2, -1, 1));      /* bottom = top */
    BAD(LUX_INVALID_VALUE, lux_clear(ctx, 0x00000001));
    BAD(LUX_INVALID_VALUE, lux_draw_arrays(ctx, LUX_TRIANGLES, 0, -3));
    BAD(LUX_INVALID_VALUE, lux_vertex_pointer(ctx, 1, LUX_FLOAT_TYPE, 0, c));
    BAD(LUX_INVALID_VALUE, lux_vertex_pointer(ctx, 5, LUX_FLOAT_TYPE, 0, c));
    BAD(LUX_INVALID_VALUE, lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, -4, c));
    BAD(LUX_INVALID_VALUE, lux_color_pointer(ctx, 2, LUX_FLOAT_TYPE, 0, c));
    /* The valid ends of the ranges are accepted. */
    lux_lightf(ctx, LUX_LIGHT0 + 1, LUX_SPOT_EXPONENT, 128);
    lux_lightf(ctx, LUX_LIGHT0 + 1, LUX_SPOT_CUTOFF, 90);
    lux_lightf(ctx, LUX_LIGHT0 + 1, LUX_SPOT_CUTOFF, 0);
    lux_lightf(ctx, LUX_LIGHT0 + 1, LUX_SPOT_CUTOFF, 180);
    lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, 128);
    lux_lightf(ctx, LUX_LIGHT0 + 1, LUX_QUADRATIC_ATTENUATION, 0);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

static void test_invalid_operation(void **state)
{
    lux_context *ctx = busy();
    const float c[4] = {1, 0, 0, 1};
    snap s;
    (void)state;
    BAD(LUX_INVALID_OPERATION, lux_end(ctx)); /* end without begin */
    take(ctx, &s);
    lux_begin(ctx, LUX_TRIANGLES);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    /* Between begin and end only vertex data calls are allowed (GL 1.5 section 2.6.3). */
    lux_begin(ctx, LUX_TRIANGLES);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_begin inside begin/end");
    lux_load_identity(ctx);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_load_identity inside begin/end");
    lux_translatef(ctx, 5, 5, 5);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_translatef inside begin/end");
    lux_push_matrix(ctx);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_push_matrix inside begin/end");
    lux_matrix_mode(ctx, LUX_PROJECTION);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_matrix_mode inside begin/end");
    lux_enable(ctx, LUX_CULL_FACE);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_enable inside begin/end");
    lux_lightfv(ctx, LUX_LIGHT0, LUX_SPECULAR, c);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_lightfv inside begin/end");
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_clear inside begin/end");
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 3);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_draw_arrays inside begin/end");
    /* vertex data is fine */
    lux_color4f(ctx, 1, 0, 0, 1);
    lux_normal3f(ctx, 0, 0, 1);
    lux_vertex3f(ctx, 0, 0, 0);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    lux_end(ctx);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    unchanged(ctx, &s, "calls refused inside begin/end");
    /* the modelview is still the busy one: translate(1,2,3) */
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_translate(1, 2, 3), "modelview after refused calls");
}

static void test_first_error_sticks(void **state)
{
    lux_context *ctx = open8();
    (void)state;
    lux_enable(ctx, 0x1234);                              /* INVALID_ENUM */
    lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_CUTOFF, 100);    /* INVALID_VALUE */
    lux_end(ctx);                                         /* INVALID_OPERATION */
    tu_expect_error(ctx, LUX_INVALID_ENUM, "three errors: the first is kept");
    lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_CUTOFF, 100);
    lux_enable(ctx, 0x1234);
    tu_expect_error(ctx, LUX_INVALID_VALUE, "two errors: the first is kept");
}

static void test_modelview_stack(void **state)
{
    lux_context *ctx = open8();
    int i;
    snap s;
    (void)state;
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    /* depth 32: the bottom matrix plus 31 pushes */
    for (i = 1; i < LUX_MAX_MODELVIEW_STACK_DEPTH; i++) {
        lux_push_matrix(ctx);
        lux_translatef(ctx, 1, 0, 0);
        if (lux_get_error(ctx) != LUX_NO_ERROR)
            fail_msg("push %d of %d failed [%s]", i, LUX_MAX_MODELVIEW_STACK_DEPTH - 1, tu_numeric_label());
    }
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_translate(31, 0, 0), "modelview after 31 pushes");
    BAD(LUX_STACK_OVERFLOW, lux_push_matrix(ctx));
    /* the overflow did not push: 31 pops each restore one translation, the 32nd underflows */
    for (i = LUX_MAX_MODELVIEW_STACK_DEPTH - 2; i >= 0; i--) {
        lux_pop_matrix(ctx);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_translate(i, 0, 0), "modelview after a pop");
    }
    BAD(LUX_STACK_UNDERFLOW, lux_pop_matrix(ctx));
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_identity(), "modelview after the underflow");
}

static void test_projection_stack(void **state)
{
    lux_context *ctx = open8();
    snap s;
    (void)state;
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_scalef(ctx, 2, 2, 2);
    lux_push_matrix(ctx);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    lux_scalef(ctx, 3, 3, 3);
    BAD(LUX_STACK_OVERFLOW, lux_push_matrix(ctx)); /* depth 2 */
    check_matrix(ctx, LUX_PROJECTION_MATRIX, m_scale(6, 6, 6), "projection after the overflow");
    lux_pop_matrix(ctx);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    check_matrix(ctx, LUX_PROJECTION_MATRIX, m_scale(2, 2, 2), "projection after the pop");
    BAD(LUX_STACK_UNDERFLOW, lux_pop_matrix(ctx));
    /* the modelview stack is separate: a push there still works */
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_identity(), "modelview untouched by projection calls");
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_push_matrix(ctx);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

/* ---- matrix operations -------------------------------------------------------------------------- */

static void test_matrix_operations(void **state)
{
    lux_context *ctx = open8();
    const double e[3] = {1, 2, 3}, c[3] = {0, 0.5, -1}, up[3] = {0, 1, 0};
    float a[16], b[16];
    m4 A, B;
    int i;
    (void)state;
    lux_translatef(ctx, 1, -2, 3.5f);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_translate(1, -2, 3.5), "translate");
    lux_load_identity(ctx);
    lux_rotatef(ctx, 30, 1, 2, 3);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_rotate(30, 1, 2, 3), "rotate 30 about (1,2,3)");
    lux_load_identity(ctx);
    lux_rotatef(ctx, -135, 0, 0, 5);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_rotate(-135, 0, 0, 1), "rotate -135 about z");
    lux_load_identity(ctx);
    lux_scalef(ctx, 2, -3, 0.25f);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_scale(2, -3, 0.25), "scale");
    /* post-multiplication: M = T R S */
    lux_load_identity(ctx);
    lux_translatef(ctx, 1, 2, 3);
    lux_rotatef(ctx, 90, 0, 0, 1);
    lux_scalef(ctx, 2, 3, 4);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX,
                 m_mul(m_mul(m_translate(1, 2, 3), m_rotate(90, 0, 0, 1)), m_scale(2, 3, 4)), "T R S");
    /* load and multiply, column-major */
    for (i = 0; i < 16; i++) {
        a[i] = (float)(i % 7) * 0.5f - 1.0f;
        b[i] = (float)((i * 5) % 11) * 0.25f - 1.0f;
        A.m[i] = (double)a[i];
        B.m[i] = (double)b[i];
    }
    lux_load_matrixf(ctx, a);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, A, "load_matrixf");
    lux_mult_matrixf(ctx, b);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_mul(A, B), "mult_matrixf");
    lux_load_identity(ctx);
    lux_look_atf(ctx, 1, 2, 3, 0, 0.5f, -1, 0, 1, 0);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_look_at(e, c, up), "look_at");
    /* projection */
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_frustumf(ctx, -1, 2, -0.5f, 1.5f, 1, 10);
    check_matrix(ctx, LUX_PROJECTION_MATRIX, m_frustum(-1, 2, -0.5, 1.5, 1, 10), "frustum");
    lux_load_identity(ctx);
    lux_orthof(ctx, -2, 6, -1, 3, -4, 12);
    check_matrix(ctx, LUX_PROJECTION_MATRIX, m_ortho(-2, 6, -1, 3, -4, 12), "ortho");
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 45, 4.0f / 3.0f, 0.5f, 100);
    check_matrix(ctx, LUX_PROJECTION_MATRIX, m_perspective(45, (double)(4.0f / 3.0f), 0.5, 100),
                 "perspective");
    lux_translatef(ctx, 0, 0, -1);
    check_matrix(ctx, LUX_PROJECTION_MATRIX,
                 m_mul(m_perspective(45, (double)(4.0f / 3.0f), 0.5, 100), m_translate(0, 0, -1)),
                 "perspective * translate (matrix mode applies)");
    /* the modelview did not change */
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_look_at(e, c, up), "modelview after projection calls");
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

static void test_fixed_entry_points(void **state)
{
    lux_context *ctx = open8();
    lux_fixed m[16], got[16], v[4];
    m4 E;
    int i;
    (void)state;
    lux_translatex(ctx, LUX_FX(1.5), LUX_FX(-2), LUX_FX(0.25));
    lux_rotatex(ctx, LUX_FX(60), 0, LUX_FX(1), 0);
    lux_scalex(ctx, LUX_FX(2), LUX_FX(2), LUX_FX(0.5));
    check_matrix(ctx, LUX_MODELVIEW_MATRIX,
                 m_mul(m_mul(m_translate(1.5, -2, 0.25), m_rotate(60, 0, 1, 0)), m_scale(2, 2, 0.5)),
                 "translatex rotatex scalex");
    for (i = 0; i < 16; i++) {
        m[i] = LUX_FIXED_ONE * (i % 5) / 4 - LUX_FIXED_ONE / 2;
        E.m[i] = m[i] / 65536.0;
    }
    lux_load_matrixx(ctx, m);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, E, "load_matrixx");
    lux_get_matrixx(ctx, LUX_MODELVIEW_MATRIX, got);
    for (i = 0; i < 16; i++)
        if (abs(got[i] - m[i]) > 1)
            fail_msg("get_matrixx element %d = 0x%x, expected 0x%x [%s]", i, got[i], m[i], tu_numeric_label());
    lux_mult_matrixx(ctx, m);
    check_matrix(ctx, LUX_MODELVIEW_MATRIX, m_mul(E, E), "mult_matrixx");
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_frustumx(ctx, LUX_FX(-1), LUX_FX(1), LUX_FX(-1), LUX_FX(1), LUX_FX(2), LUX_FX(20));
    check_matrix(ctx, LUX_PROJECTION_MATRIX, m_frustum(-1, 1, -1, 1, 2, 20), "frustumx");
    lux_load_identity(ctx);
    lux_orthox(ctx, 0, LUX_FX(32), 0, LUX_FX(16), LUX_FX(-1), LUX_FX(1));
    check_matrix(ctx, LUX_PROJECTION_MATRIX, m_ortho(0, 32, 0, 16, -1, 1), "orthox");
    /* lights and materials: x in, x and f out */
    v[0] = LUX_FX(0.25);
    v[1] = LUX_FX(0.5);
    v[2] = LUX_FX(0.75);
    v[3] = LUX_FX(1);
    lux_lightxv(ctx, LUX_LIGHT0 + 3, LUX_DIFFUSE, v);
    lux_materialxv(ctx, LUX_BACK, LUX_EMISSION, v);
    lux_lightx(ctx, LUX_LIGHT0 + 3, LUX_SPOT_CUTOFF, LUX_FX(22.5));
    lux_materialx(ctx, LUX_FRONT, LUX_SHININESS, LUX_FX(12.5));
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    {
        float f[4];
        lux_fixed x[4];
        lux_get_lightfv(ctx, LUX_LIGHT0 + 3, LUX_DIFFUSE, f);
        tu_check_rgba("lightxv diffuse read back with get_lightfv", f, 0.25, 0.5, 0.75, 1, 1e-6);
        lux_get_lightxv(ctx, LUX_LIGHT0 + 3, LUX_DIFFUSE, x);
        for (i = 0; i < 4; i++)
            assert_int_equal(x[i], v[i]);
        lux_get_materialfv(ctx, LUX_BACK, LUX_EMISSION, f);
        tu_check_rgba("materialxv emission read back", f, 0.25, 0.5, 0.75, 1, 1e-6);
        lux_get_materialxv(ctx, LUX_BACK, LUX_EMISSION, x);
        for (i = 0; i < 4; i++)
            assert_int_equal(x[i], v[i]);
        lux_get_materialfv(ctx, LUX_FRONT, LUX_EMISSION, f);
        tu_check_rgba("front emission unchanged", f, 0, 0, 0, 1, 1e-6);
        lux_get_lightxv(ctx, LUX_LIGHT0 + 3, LUX_SPOT_CUTOFF, x);
        assert_int_equal(x[0], LUX_FX(22.5));
        lux_get_materialxv(ctx, LUX_FRONT, LUX_SHININESS, x);
        assert_int_equal(x[0], LUX_FX(12.5));
    }
    assert_int_equal(LUX_FX(1.5), 0x18000);
    assert_int_equal(LUX_FX(-0.5), -0x8000);
}

static void test_enable_disable(void **state)
{
    static const lux_enum caps[] = {LUX_LIGHTING, LUX_DEPTH_TEST, LUX_CULL_FACE, LUX_NORMALIZE,
                                    LUX_RESCALE_NORMAL, LUX_COLOR_MATERIAL, LUX_DITHER,
                                    LUX_PHONG_SPECULAR, LUX_AFFINE, LUX_LIGHT0 + 7};
    lux_context *ctx = open8();
    size_t i;
    (void)state;
    for (i = 0; i < sizeof caps / sizeof caps[0]; i++) {
        lux_enable(ctx, caps[i]);
        if (!lux_is_enabled(ctx, caps[i]))
            fail_msg("0x%x not enabled after lux_enable [%s]", caps[i], tu_numeric_label());
        lux_disable(ctx, caps[i]);
        if (lux_is_enabled(ctx, caps[i]))
            fail_msg("0x%x still enabled after lux_disable [%s]", caps[i], tu_numeric_label());
    }
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

#define T(f) cmocka_unit_test(f)
static const struct CMUnitTest tests[] = {
    T(test_init),
    T(test_desc_defaults),
    T(test_default_state),
    T(test_invalid_enum),
    T(test_invalid_value),
    T(test_invalid_operation),
    T(test_first_error_sticks),
    T(test_modelview_stack),
    T(test_projection_stack),
    T(test_matrix_operations),
    T(test_fixed_entry_points),
    T(test_enable_disable),
};

int main(void)
{
    int failed = 0;
    tu_set_numeric(LUX_FLOAT);
    failed += cmocka_run_group_tests_name("state (float context)", tests, NULL, NULL);
    tu_set_numeric(LUX_FIXED);
    failed += cmocka_run_group_tests_name("state (fixed context)", tests, NULL, NULL);
    return failed ? 1 : 0;
}
