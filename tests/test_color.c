/* Tests of lux_color: colour models, mixing, the notes' filter examples, presets, CVD. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "lux/color.h"

/* Float results are exact up to float rounding. */
#define EPS_F 1e-5
/* Fixed results against float ones: a few LSBs of S15.16 (the header promises 2^-14). */
#define EPS_X (1.0 / 16384.0)
/* Hue in degrees carries 360 times the error of a 0..1 quotient. */
#define EPS_HUE_X (360.0 / 16384.0)

static double fx2d(lux_fixed x)
{
    return (double)x / 65536.0;
}

static void assert_near3(const float got[3], double r, double g, double b, double eps)
{
    if (fabs(got[0] - r) > eps || fabs(got[1] - g) > eps || fabs(got[2] - b) > eps)
        fail_msg("got (%.6f %.6f %.6f), expected (%.6f %.6f %.6f)", got[0], got[1], got[2], r, g, b);
}

static void assert_near3x(const lux_fixed got[3], double r, double g, double b, double eps)
{
    if (fabs(fx2d(got[0]) - r) > eps || fabs(fx2d(got[1]) - g) > eps || fabs(fx2d(got[2]) - b) > eps)
        fail_msg("got (%.6f %.6f %.6f), expected (%.6f %.6f %.6f)", fx2d(got[0]), fx2d(got[1]),
                 fx2d(got[2]), r, g, b);
}

static void to_x(const float in[], lux_fixed out[], int n)
{
    int i;
    for (i = 0; i < n; i++)
        out[i] = (lux_fixed)lrint(in[i] * 65536.0);
}

/* The named colours of the notes. */
static const float RED[3] = {1, 0, 0}, GREEN[3] = {0, 1, 0}, BLUE[3] = {0, 0, 1};
static const float YELLOW[3] = {1, 1, 0}, CYAN[3] = {0, 1, 1}, MAGENTA[3] = {1, 0, 1};
static const float WHITE[3] = {1, 1, 1}, BLACK[3] = {0, 0, 0};

/* ---------------------------------------------------------------------------------------------
 * CMY and CMYK
 * ------------------------------------------------------------------------------------------- */
static void test_cmy(void **state)
{
    float out[3], back[3];
    lux_fixed x[3], xo[3];
    int r, g, b;
    (void)state;
    lux_color_rgb_to_cmyf(RED, out);
    assert_near3(out, 0, 1, 1, 0);
    lux_color_rgb_to_cmyf(WHITE, out);
    assert_near3(out, 0, 0, 0, 0);       /* no ink = white */
    lux_color_cmy_to_rgbf(YELLOW, out);  /* yellow ink alone: (0, 0, 1) as CMY is yellow light */
    assert_near3(out, 0, 0, 1, 0);
    to_x(RED, x, 3);
    lux_color_rgb_to_cmyx(x, xo);
    assert_near3x(xo, 0, 1, 1, 0);
    for (r = 0; r <= 4; r++)
        for (g = 0; g <= 4; g++)
            for (b = 0; b <= 4; b++) {
                float c[3] = {(float)r / 4, (float)g / 4, (float)b / 4};
                lux_color_rgb_to_cmyf(c, out);
                lux_color_cmy_to_rgbf(out, back);
                assert_near3(back, c[0], c[1], c[2], EPS_F);
            }
    /* clamping: out-of-range and NaN inputs */
    {
        float odd[3] = {-1.0f, 2.0f, NAN};
        lux_color_rgb_to_cmyf(odd, out);
        assert_near3(out, 1, 0, 1, 0);
    }
}

static void test_cmyk(void **state)
{
    static const struct { float rgb[3], cmyk[4]; } known[] = {
        {{1, 0, 0}, {0, 1, 1, 0}},
        {{0, 1, 0}, {1, 0, 1, 0}},
        {{0, 0, 1}, {1, 1, 0, 0}},
        {{1, 1, 1}, {0, 0, 0, 0}},
        {{0, 0, 0}, {0, 0, 0, 1}},           /* true black: K only */
        {{0.5f, 0.5f, 0.5f}, {0, 0, 0, 0.5f}}, /* greys are K only */
        {{0.2f, 0.4f, 0.8f}, {0.75f, 0.5f, 0, 0.2f}},
    };
    size_t i;
    int r, g, b;
    (void)state;
    for (i = 0; i < sizeof known / sizeof known[0]; i++) {
        float cmyk[4], rgb[3];
        lux_fixed x[3], xc[4], xr[3];
        lux_color_rgb_to_cmykf(known[i].rgb, cmyk);
        assert_near3(cmyk, known[i].cmyk[0], known[i].cmyk[1], known[i].cmyk[2], EPS_F);
        assert_true(fabsf(cmyk[3] - known[i].cmyk[3]) < EPS_F);
        lux_color_cmyk_to_rgbf(known[i].cmyk, rgb);
        assert_near3(rgb, known[i].rgb[0], known[i].rgb[1], known[i].rgb[2], EPS_F);
        to_x(known[i].rgb, x, 3);
        lux_color_rgb_to_cmykx(x, xc);
        assert_near3x(xc, known[i].cmyk[0], known[i].cmyk[1], known[i].cmyk[2], EPS_X);
        assert_true(fabs(fx2d(xc[3]) - known[i].cmyk[3]) < EPS_X);
        lux_color_cmyk_to_rgbx(xc, xr);
        assert_near3x(xr, known[i].rgb[0], known[i].rgb[1], known[i].rgb[2], EPS_X);
    }
    for (r = 0; r <= 5; r++)
        for (g = 0; g <= 5; g++)
            for (b = 0; b <= 5; b++) {
                float c[3] = {(float)r / 5, (float)g / 5, (float)b / 5}, k[4], back[3];
                lux_fixed x[3], xk[4], xb[3];
                lux_color_rgb_to_cmykf(c, k);
                assert_true(k[0] >= 0 && k[0] <= 1 && k[3] >= 0 && k[3] <= 1);
                /* black extraction: one of C, M, Y is 0 unless the colour is black */
                assert_true(k[0] == 0 || k[1] == 0 || k[2] == 0);
                lux_color_cmyk_to_rgbf(k, back);
                assert_near3(back, c[0], c[1], c[2], EPS_F);
                to_x(c, x, 3);
                lux_color_rgb_to_cmykx(x, xk);
                lux_color_cmyk_to_rgbx(xk, xb);
                assert_near3x(xb, c[0], c[1], c[2], EPS_X);
            }
}

/* ---------------------------------------------------------------------------------------------
 * HSV
 * ------------------------------------------------------------------------------------------- */
static void test_hsv_known(void **state)
{
    static const struct { float rgb[3], hsv[3]; } known[] = {
        {{1, 0, 0}, {0, 1, 1}},     {{1, 1, 0}, {60, 1, 1}},   {{0, 1, 0}, {120, 1, 1}},
        {{0, 1, 1}, {180, 1, 1}},   {{0, 0, 1}, {240, 1, 1}},  {{1, 0, 1}, {300, 1, 1}},
        {{0, 0, 0}, {0, 0, 0}},     {{1, 1, 1}, {0, 0, 1}},    {{0.5f, 0.5f, 0.5f}, {0, 0, 0.5f}},
        {{0.5f, 0.25f, 0.25f}, {0, 0.5f, 0.5f}}, {{1, 0.5f, 0}, {30, 1, 1}},
        {{0.25f, 0.5f, 1}, {220, 0.75f, 1}},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof known / sizeof known[0]; i++) {
        float hsv[3], rgb[3];
        lux_fixed x[3], xh[3], xr[3];
        lux_color_rgb_to_hsvf(known[i].rgb, hsv);
        assert_true(fabsf(hsv[0] - known[i].hsv[0]) < 1e-3f);
        assert_true(fabsf(hsv[1] - known[i].hsv[1]) < EPS_F);
        assert_true(fabsf(hsv[2] - known[i].hsv[2]) < EPS_F);
        lux_color_hsv_to_rgbf(known[i].hsv, rgb);
        assert_near3(rgb, known[i].rgb[0], known[i].rgb[1], known[i].rgb[2], EPS_F);
        to_x(known[i].rgb, x, 3);
        lux_color_rgb_to_hsvx(x, xh);
        assert_true(fabs(fx2d(xh[0]) - known[i].hsv[0]) < EPS_HUE_X);
        assert_true(fabs(fx2d(xh[1]) - known[i].hsv[1]) < EPS_X);
        assert_true(fabs(fx2d(xh[2]) - known[i].hsv[2]) < EPS_X);
        to_x(known[i].hsv, x, 3);
        lux_color_hsv_to_rgbx(x, xr);
        assert_near3x(xr, known[i].rgb[0], known[i].rgb[1], known[i].rgb[2], EPS_X);
    }
}

static void test_hsv_round_trip_and_wrap(void **state)
{
    int r, g, b;
    float out[3];
    lux_fixed x[3], xo[3];
    (void)state;
    for (r = 0; r <= 6; r++)
        for (g = 0; g <= 6; g++)
            for (b = 0; b <= 6; b++) {
                float c[3] = {(float)r / 6, (float)g / 6, (float)b / 6}, hsv[3], back[3];
                lux_fixed xc[3], xh[3], xb[3];
                lux_color_rgb_to_hsvf(c, hsv);
                assert_true(hsv[0] >= 0 && hsv[0] < 360);
                lux_color_hsv_to_rgbf(hsv, back);
                assert_near3(back, c[0], c[1], c[2], EPS_F);
                to_x(c, xc, 3);
                lux_color_rgb_to_hsvx(xc, xh);
                assert_true(xh[0] >= 0 && xh[0] < 360 * LUX_FIXED_ONE);
                /* fixed agrees with float */
                assert_true(fabs(fx2d(xh[0]) - hsv[0]) < EPS_HUE_X);
                assert_true(fabs(fx2d(xh[1]) - hsv[1]) < EPS_X);
                lux_color_hsv_to_rgbx(xh, xb);
                assert_near3x(xb, c[0], c[1], c[2], 2 * EPS_X);
            }
    /* any hue, modulo 360 */
    {
        float h1[3] = {420, 1, 1}, h2[3] = {-60, 1, 1}, h3[3] = {720, 1, 1};
        lux_color_hsv_to_rgbf(h1, out);
        assert_near3(out, 1, 1, 0, EPS_F);
        lux_color_hsv_to_rgbf(h2, out);
        assert_near3(out, 1, 0, 1, EPS_F);
        lux_color_hsv_to_rgbf(h3, out);
        assert_near3(out, 1, 0, 0, EPS_F);
        to_x(h2, x, 3);
        lux_color_hsv_to_rgbx(x, xo);
        assert_near3x(xo, 1, 0, 1, EPS_X);
        x[0] = INT32_MIN; /* extreme fixed hues do not overflow */
        lux_color_hsv_to_rgbx(x, xo);
        assert_true(xo[0] >= 0 && xo[0] <= LUX_FIXED_ONE);
    }
}

static void test_hsv_ramp(void **state)
{
    float out[3];
    lux_fixed xo[3];
    (void)state;
    lux_color_hsv_rampf(10, 10, 20, 240, 0, out);
    assert_near3(out, 0, 0, 1, EPS_F);           /* lo: blue */
    lux_color_hsv_rampf(15, 10, 20, 240, 0, out);
    assert_near3(out, 0, 1, 0, EPS_F);           /* middle: hue 120, green */
    lux_color_hsv_rampf(20, 10, 20, 240, 0, out);
    assert_near3(out, 1, 0, 0, EPS_F);           /* hi: red */
    lux_color_hsv_rampf(12.5f, 10, 20, 240, 0, out);
    assert_near3(out, 0, 1, 1, EPS_F);           /* a quarter: cyan */
    lux_color_hsv_rampf(-1e30f, 10, 20, 240, 0, out);
    assert_near3(out, 0, 0, 1, EPS_F);           /* clamped */
    lux_color_hsv_rampf(1e30f, 10, 20, 240, 0, out);
    assert_near3(out, 1, 0, 0, EPS_F);
    lux_color_hsv_rampf(NAN, 10, 20, 240, 0, out);
    assert_near3(out, 0, 0, 1, EPS_F);
    lux_color_hsv_rampf(5, 5, 5, 60, 0, out);    /* lo == hi */
    assert_near3(out, 1, 1, 0, EPS_F);
    lux_color_hsv_rampf(15, 20, 10, 240, 0, out); /* backwards */
    assert_near3(out, 0, 1, 0, EPS_F);
    lux_color_hsv_rampx(LUX_FX(15), LUX_FX(10), LUX_FX(20), LUX_FX(240), 0, xo);
    assert_near3x(xo, 0, 1, 0, EPS_X);
    lux_color_hsv_rampx(INT32_MAX, INT32_MIN, INT32_MAX, LUX_FX(240), 0, xo);
    assert_near3x(xo, 1, 0, 0, EPS_X);
    lux_color_hsv_rampx(INT32_MIN, INT32_MIN, INT32_MAX, LUX_FX(240), 0, xo);
    assert_near3x(xo, 0, 0, 1, EPS_X);
}

/* ---------------------------------------------------------------------------------------------
 * The notes' mixing rules
 * ------------------------------------------------------------------------------------------- */
static void test_additive(void **state)
{
    float out[3];
    lux_fixed a[3], b[3], xo[3];
    (void)state;
    lux_color_add_lightf(RED, GREEN, out);
    assert_near3(out, 1, 1, 0, 0);               /* red + green = yellow */
    lux_color_add_lightf(GREEN, BLUE, out);
    assert_near3(out, 0, 1, 1, 0);               /* green + blue = cyan */
    lux_color_add_lightf(RED, BLUE, out);
    assert_near3(out, 1, 0, 1, 0);               /* red + blue = magenta */
    lux_color_add_lightf(out, GREEN, out);
    assert_near3(out, 1, 1, 1, 0);               /* red + green + blue = white */
    lux_color_add_lightf(BLACK, BLACK, out);
    assert_near3(out, 0, 0, 0, 0);               /* no emission = black */
    lux_color_add_lightf(WHITE, WHITE, out);
    assert_near3(out, 1, 1, 1, 0);               /* saturates */
    to_x(RED, a, 3);
    to_x(GREEN, b, 3);
    lux_color_add_lightx(a, b, xo);
    assert_near3x(xo, 1, 1, 0, 0);
}

static void test_subtractive(void **state)
{
    float out[3];
    lux_fixed a[3], b[3], xo[3];
    (void)state;
    lux_color_mix_inksf(YELLOW, MAGENTA, out);
    assert_near3(out, 1, 0, 0, 0);               /* yellow + magenta = red */
    lux_color_mix_inksf(YELLOW, CYAN, out);
    assert_near3(out, 0, 1, 0, 0);               /* yellow + cyan = green */
    lux_color_mix_inksf(CYAN, MAGENTA, out);
    assert_near3(out, 0, 0, 1, 0);               /* cyan + magenta = blue */
    lux_color_mix_inksf(out, YELLOW, out);
    assert_near3(out, 0, 0, 0, 0);               /* cyan + magenta + yellow = black */
    lux_color_mix_inksf(WHITE, WHITE, out);
    assert_near3(out, 1, 1, 1, 0);               /* no ink = white */
    to_x(YELLOW, a, 3);
    to_x(MAGENTA, b, 3);
    lux_color_mix_inksx(a, b, xo);
    assert_near3x(xo, 1, 0, 0, 0);
    /* half-strength inks: CMY amounts add */
    {
        float pale_cyan[3] = {0.5f, 1, 1}, pale_magenta[3] = {1, 0.5f, 1};
        lux_color_mix_inksf(pale_cyan, pale_magenta, out);
        assert_near3(out, 0.5, 0.5, 1, EPS_F);
    }
}

/* The notes' five colour examples, each stage a filter (glass transmits, paper reflects). */
static void test_filter_examples(void **state)
{
    const float *red_glass = RED, *green_glass = GREEN, *white_paper = WHITE, *green_paper = GREEN;
    float a[3], b[3];
    lux_fixed xw[3], xr[3], xg[3], x1[3], x2[3];
    (void)state;
    /* white source -> red glass -> white paper = red */
    lux_color_filterf(WHITE, red_glass, a);
    lux_color_filterf(a, white_paper, b);
    assert_near3(b, 1, 0, 0, 0);
    /* white source -> white paper -> red glass = red */
    lux_color_filterf(WHITE, white_paper, a);
    lux_color_filterf(a, red_glass, b);
    assert_near3(b, 1, 0, 0, 0);
    /* red source -> white paper = red */
    lux_color_filterf(RED, white_paper, a);
    assert_near3(a, 1, 0, 0, 0);
    /* white source -> red glass -> green paper = dark */
    lux_color_filterf(WHITE, red_glass, a);
    lux_color_filterf(a, green_paper, b);
    assert_near3(b, 0, 0, 0, 0);
    /* red source -> green glass = dark */
    lux_color_filterf(RED, green_glass, a);
    assert_near3(a, 0, 0, 0, 0);
    /* the same in fixed point */
    to_x(WHITE, xw, 3);
    to_x(RED, xr, 3);
    to_x(GREEN, xg, 3);
    lux_color_filterx(xw, xr, x1);
    lux_color_filterx(x1, xw, x2);
    assert_near3x(x2, 1, 0, 0, 0);
    lux_color_filterx(x1, xg, x2);
    assert_near3x(x2, 0, 0, 0, 0);
    lux_color_filterx(xr, xg, x1);
    assert_near3x(x1, 0, 0, 0, 0);
    /* partial transmission scales; lights are not clamped, transmissions are */
    {
        float light[3] = {2.0f, -0.5f, 1.0f}, glass[3] = {0.5f, 0.5f, 3.0f};
        lux_color_filterf(light, glass, a);
        assert_near3(a, 1.0, -0.25, 1.0, EPS_F);
    }
}

/* ---------------------------------------------------------------------------------------------
 * Material presets
 * ------------------------------------------------------------------------------------------- */
static void test_presets(void **state)
{
    const float base[3] = {0.8f, 0.6f, 0.1f};
    lux_material_presetf m, untouched;
    lux_material_presetx mx;
    lux_fixed bx[3];
    int i;
    (void)state;
    assert_int_equal(lux_color_presetf(LUX_PRESET_MATTE, base, &m), 0);
    for (i = 0; i < 3; i++) {
        assert_true(m.diffuse[i] == base[i] && m.ambient[i] == base[i]);
        assert_true(m.specular[i] <= 0.1f);       /* low specular */
        assert_true(m.emission[i] == 0);
    }
    assert_true(m.diffuse[3] == 1 && m.specular[3] == 1 && m.emission[3] == 1);
    assert_int_equal(lux_color_presetf(LUX_PRESET_PLASTIC, base, &m), 0);
    for (i = 0; i < 3; i++) {
        assert_true(m.diffuse[i] == base[i]);
        assert_true(m.specular[i] == m.specular[0] && m.specular[i] >= 0.5f); /* white specular */
    }
    assert_int_equal(lux_color_presetf(LUX_PRESET_METAL, base, &m), 0);
    for (i = 0; i < 3; i++) {
        assert_true(m.diffuse[i] < 0.5f * base[i] + 1e-6f);   /* low diffuse */
        assert_true(fabsf(m.specular[i] - base[i]) < 1e-6f); /* coloured specular */
    }
    assert_true(m.shininess > 32 && m.shininess <= 128);
    memset(&untouched, 0x5a, sizeof untouched);
    m = untouched;
    assert_int_equal(lux_color_presetf((lux_preset)0, base, &m), -1);
    assert_int_equal(lux_color_presetf((lux_preset)99, base, &m), -1);
    assert_int_equal(lux_color_presetf(LUX_PRESET_METAL, NULL, &m), -1);
    assert_int_equal(lux_color_presetf(LUX_PRESET_METAL, base, NULL), -1);
    assert_memory_equal(&m, &untouched, sizeof m);
    to_x(base, bx, 3);
    assert_int_equal(lux_color_presetx(LUX_PRESET_METAL, bx, &mx), 0);
    assert_near3x(mx.diffuse, 0.35 * base[0], 0.35 * base[1], 0.35 * base[2], EPS_X);
    assert_near3x(mx.specular, base[0], base[1], base[2], EPS_X);
    assert_int_equal(mx.shininess, LUX_FX(64));
    assert_int_equal(lux_color_presetx((lux_preset)0, bx, &mx), -1);
}

/* ---------------------------------------------------------------------------------------------
 * Colour vision deficiency
 * ------------------------------------------------------------------------------------------- */
static void test_srgb(void **state)
{
    int i;
    (void)state;
    assert_true(fabsf(lux_color_srgb_to_linearf(0.5f) - 0.2140411f) < 1e-6f);
    assert_true(lux_color_srgb_to_linearf(0) == 0 && lux_color_srgb_to_linearf(1) == 1.0f);
    assert_true(fabsf(lux_color_linear_to_srgbf(0.2140411f) - 0.5f) < 1e-6f);
    for (i = 0; i < 256; i++) {
        float c = (float)i / 255.0f;
        int back = (int)(lux_color_linear_to_srgbf(lux_color_srgb_to_linearf(c)) * 255.0f + 0.5f);
        assert_int_equal(back, i);
    }
}

static void test_cvd_matrices(void **state)
{
    float m[9];
    int t, row;
    (void)state;
    for (t = LUX_CVD_PROTANOPIA; t <= LUX_CVD_TRITANOPIA; t++) {
        assert_int_equal(lux_color_cvd_matrixf((lux_cvd)t, 1.0f, m), 0);
        for (row = 0; row < 3; row++) /* rows sum to 1: greys stay grey */
            assert_true(fabsf(m[3 * row] + m[3 * row + 1] + m[3 * row + 2] - 1.0f) < 1e-5f);
        assert_int_equal(lux_color_cvd_matrixf((lux_cvd)t, 0.0f, m), 0);
        for (row = 0; row < 9; row++)
            assert_true(m[row] == (row % 4 == 0 ? 1.0f : 0.0f));
    }
    assert_int_equal(lux_color_cvd_matrixf(LUX_CVD_DEUTERANOPIA, 1.0f, m), 0);
    assert_true(m[0] == 0.367322f && m[8] == 0.968881f); /* the paper's table */
    assert_int_equal(lux_color_cvd_matrixf(LUX_CVD_DEUTERANOPIA, 0.5f, m), 0);
    assert_true(fabsf(m[0] - (0.5f + 0.5f * 0.367322f)) < 1e-6f);
    assert_int_equal(lux_color_cvd_matrixf((lux_cvd)0, 1.0f, m), -1);
    assert_int_equal(lux_color_cvd_matrixf((lux_cvd)4, 1.0f, m), -1);
    assert_int_equal(lux_color_cvd_matrixf(LUX_CVD_PROTANOPIA, 1.01f, m), -1);
    assert_int_equal(lux_color_cvd_matrixf(LUX_CVD_PROTANOPIA, -0.01f, m), -1);
    assert_int_equal(lux_color_cvd_matrixf(LUX_CVD_PROTANOPIA, NAN, m), -1);
    assert_int_equal(lux_color_cvd_matrixf(LUX_CVD_PROTANOPIA, 1.0f, NULL), -1);
}

static void test_cvd_greys_unchanged(void **state)
{
    uint8_t img[256 * 4], out[256 * 4];
    const float sev[] = {0.0f, 0.3f, 1.0f};
    int i, t;
    size_t s;
    (void)state;
    for (i = 0; i < 256; i++) {
        img[4 * i] = img[4 * i + 1] = img[4 * i + 2] = (uint8_t)i;
        img[4 * i + 3] = (uint8_t)(255 - i);
    }
    for (t = LUX_CVD_PROTANOPIA; t <= LUX_CVD_TRITANOPIA; t++)
        for (s = 0; s < sizeof sev / sizeof sev[0]; s++) {
            memset(out, 0, sizeof out);
            assert_int_equal(lux_color_cvd_rgba8((lux_cvd)t, sev[s], img, 0, out, 0, 256, 1), 0);
            assert_memory_equal(out, img, sizeof img);
        }
}

static double dist(const uint8_t *a, const uint8_t *b)
{
    double d = 0;
    int i;
    for (i = 0; i < 3; i++)
        d += ((double)a[i] - b[i]) * ((double)a[i] - b[i]);
    return sqrt(d);
}

static void test_cvd_red_green(void **state)
{
    /* a 2x2 image with a stride of 3 pixels: red, green / blue, yellow */
    uint8_t img[2 * 12] = {255, 0, 0, 255, 0, 255, 0, 128, 9, 9, 9, 9,
                           0, 0, 255, 255, 255, 255, 0, 255, 9, 9, 9, 9};
    uint8_t out[2 * 12], copy[2 * 12];
    double rg_before = dist(img, img + 4), by_before = dist(img + 12, img + 16);
    (void)state;
    memset(out, 7, sizeof out);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_DEUTERANOPIA, 1.0f, img, 12, out, 12, 2, 2), 0);
    /* red and green come much closer; blue and yellow stay apart */
    assert_true(dist(out, out + 4) < 0.4 * rg_before);
    assert_true(dist(out + 12, out + 16) > 0.7 * by_before);
    assert_int_equal(out[7], 128);               /* alpha copied */
    assert_int_equal(out[8], 7);                 /* padding untouched */
    /* half severity lies between */
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_DEUTERANOPIA, 0.5f, img, 12, copy, 12, 2, 2), 0);
    assert_true(dist(copy, copy + 4) < rg_before && dist(copy, copy + 4) > dist(out, out + 4));
    /* protanopia darkens red and turns red and green into yellows of one hue (no blue, R close
     * to G); tritanopia leaves red nearly red */
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, 1.0f, img, 12, copy, 12, 2, 2), 0);
    assert_true(copy[0] < 128 && copy[2] < 8 && copy[6] < 8);
    assert_true(abs(copy[0] - copy[1]) < 32 && abs(copy[4] - copy[5]) < 32);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_TRITANOPIA, 1.0f, img, 12, copy, 12, 2, 2), 0);
    assert_true(copy[0] > 240 && copy[1] < 40);
    /* in place gives the same bytes */
    memcpy(copy, img, sizeof img);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_DEUTERANOPIA, 1.0f, copy, 12, copy, 12, 2, 2), 0);
    assert_memory_equal(copy, out, 8);
    assert_memory_equal(copy + 12, out + 12, 8);
}

static void test_cvd_bad_arguments(void **state)
{
    uint8_t img[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}, out[16], ref[16];
    (void)state;
    memset(out, 0xee, sizeof out);
    memcpy(ref, out, sizeof out);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, 1.0f, NULL, 0, out, 0, 2, 2), -1);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, 1.0f, img, 0, NULL, 0, 2, 2), -1);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, 1.0f, img, 0, out, 0, 0, 2), -1);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, 1.0f, img, 0, out, 0, 2, -1), -1);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, 1.0f, img, 7, out, 0, 2, 2), -1);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, 1.0f, img, 0, out, -8, 2, 2), -1);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, 2.0f, img, 0, out, 0, 2, 2), -1);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, NAN, img, 0, out, 0, 2, 2), -1);
    assert_int_equal(lux_color_cvd_rgba8((lux_cvd)0, 1.0f, img, 0, out, 0, 2, 2), -1);
    assert_memory_equal(out, ref, sizeof out);
    assert_int_equal(lux_color_cvd_rgba8(LUX_CVD_PROTANOPIA, 0.0f, img, 0, out, 0, 2, 2), 0);
    assert_memory_equal(out, img, sizeof out);   /* severity 0 is the identity */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cmy),
        cmocka_unit_test(test_cmyk),
        cmocka_unit_test(test_hsv_known),
        cmocka_unit_test(test_hsv_round_trip_and_wrap),
        cmocka_unit_test(test_hsv_ramp),
        cmocka_unit_test(test_additive),
        cmocka_unit_test(test_subtractive),
        cmocka_unit_test(test_filter_examples),
        cmocka_unit_test(test_presets),
        cmocka_unit_test(test_srgb),
        cmocka_unit_test(test_cvd_matrices),
        cmocka_unit_test(test_cvd_greys_unchanged),
        cmocka_unit_test(test_cvd_red_green),
        cmocka_unit_test(test_cvd_bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
