/* Tests of the gallery (examples/lessons/, make test-gallery): each lesson program's picture, read
 * back from $LUX_GALLERY_DIR (build/gallery-test/), must show the property it is there to show,
 * measured on its pixels. The geometry comes from examples/lessons/lesson.h; expected values are
 * worked out from the lighting equation (lux.h) where a picture is made for it.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson.h"
#include "lux/png.h"

#define PI 3.14159265358979

typedef struct image {
    int w, h;
    uint8_t *p;
} image;

typedef struct rgb {
    double r, g, b;
} rgb;

/* ---------------------------------------------------------------------------------------------
 * Helpers
 * ------------------------------------------------------------------------------------------- */
static image load(const char *name, int w, int h)
{
    char path[1024], err[512];
    const char *dir = getenv("LUX_GALLERY_DIR");
    image im = {0, 0, NULL};
    snprintf(path, sizeof path, "%s/%s.png", dir && dir[0] ? dir : "build/gallery-test", name);
    if (lux_png_read_rgba8(path, &im.p, &im.w, &im.h, err, sizeof err) != 0)
        fail_msg("%s", err);
    if (im.w != w || im.h != h) {
        free(im.p);
        fail_msg("%s: %dx%d, expected %dx%d", path, im.w, im.h, w, h);
    }
    return im;
}

static const uint8_t *at(const image *im, int x, int y)
{
    if (x < 0 || y < 0 || x >= im->w || y >= im->h)
        fail_msg("pixel (%d, %d) outside the %dx%d picture", x, y, im->w, im->h);
    return im->p + ((size_t)y * (size_t)im->w + (size_t)x) * 4;
}

static double luma_of(const uint8_t *p)
{
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

static double luma(rgb c)
{
    return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
}

/* Mean colour of the (2 rad + 1)^2 window around (x, y). */
static rgb mean(const image *im, int x, int y, int rad)
{
    rgb m = {0, 0, 0};
    int i, j, n = 0;
    for (j = y - rad; j <= y + rad; j++)
        for (i = x - rad; i <= x + rad; i++) {
            const uint8_t *p = at(im, i, j);
            m.r += p[0], m.g += p[1], m.b += p[2];
            n++;
        }
    m.r /= n, m.g /= n, m.b /= n;
    return m;
}

/* Mean colour of the rectangle [x0, x1) x [y0, y1), and its largest channel range. */
static rgb mean_rect(const image *im, int x0, int y0, int x1, int y1, int *range)
{
    rgb m = {0, 0, 0};
    int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
    int i, j, c, n = 0;
    for (j = y0; j < y1; j++)
        for (i = x0; i < x1; i++) {
            const uint8_t *p = at(im, i, j);
            for (c = 0; c < 3; c++) {
                if (p[c] < lo[c])
                    lo[c] = p[c];
                if (p[c] > hi[c])
                    hi[c] = p[c];
            }
            m.r += p[0], m.g += p[1], m.b += p[2];
            n++;
        }
    m.r /= n, m.g /= n, m.b /= n;
    if (range) {
        *range = 0;
        for (c = 0; c < 3; c++)
            if (hi[c] - lo[c] > *range)
                *range = hi[c] - lo[c];
    }
    return m;
}

static double dist(rgb a, rgb b)
{
    return sqrt((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) + (a.b - b.b) * (a.b - b.b));
}

static int is_bg(const uint8_t *p)
{
    return p[0] == LESSON_BG_R && p[1] == LESSON_BG_G && p[2] == LESSON_BG_B;
}

/* Distinct colours among the non-background pixels of a panel. */
static int distinct_colours(const image *im, int x0, int y0, int w, int h)
{
    uint32_t *seen = calloc(1u << 19, sizeof *seen); /* a bit per 24-bit colour */
    int i, j, n = 0;
    assert_non_null(seen);
    for (j = y0; j < y0 + h; j++)
        for (i = x0; i < x0 + w; i++) {
            const uint8_t *p = at(im, i, j);
            const uint32_t c = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
            if (is_bg(p))
                continue;
            if (!(seen[c >> 5] & (1u << (c & 31)))) {
                seen[c >> 5] |= 1u << (c & 31);
                n++;
            }
        }
    free(seen);
    return n;
}

/* Pixels of the caption colour in the strip [y0, y0 + h) x [x0, x1): drawn text. */
static int text_pixels(const image *im, int x0, int x1, int y0, int h)
{
    int i, j, n = 0;
    for (j = y0; j < y0 + h; j++)
        for (i = x0; i < x1; i++) {
            const uint8_t *p = at(im, i, j);
            n += p[0] == LESSON_TEXT && p[1] == LESSON_TEXT && p[2] == LESSON_TEXT;
        }
    return n;
}

/* Every panel of a row of `panels` has a caption under it. */
static void expect_captions(const image *im, int panels, int panel_w, int panel_h)
{
    int i;
    for (i = 0; i < panels; i++) {
        const int n = text_pixels(im, i * panel_w, (i + 1) * panel_w, panel_h, LESSON_CAPTION_H);
        if (n < 40)
            fail_msg("panel %d has no caption (%d text pixels)", i, n);
    }
}

#define EXPECT(cond, ...)                                                                          \
    do {                                                                                           \
        if (!(cond))                                                                               \
            fail_msg(__VA_ARGS__);                                                                 \
    } while (0)

#define EXPECT_NEAR(got, want, tol, what)                                                          \
    EXPECT(fabs((double)(got) - (double)(want)) <= (tol), "%s: %.2f, expected %.2f +- %.2f", what, \
           (double)(got), (double)(want), (double)(tol))

/* ---------------------------------------------------------------------------------------------
 * filters: red swatches red, dark swatches dark, each the product the lighting equation gives
 * ------------------------------------------------------------------------------------------- */
static void test_filters(void **state)
{
    /* what filters.c lights: light through the glass times the paper, times 255 */
    static const double WANT[5][3] = {
        {0.92 * 0.95, 0.06 * 0.95, 0.05 * 0.95}, {0.92 * 0.95, 0.06 * 0.95, 0.05 * 0.95},
        {0.95, 0, 0},                            {0.92 * 0.10, 0.06 * 0.75, 0.05 * 0.12},
        {0.08 * 0.95, 0, 0},
    };
    image im = load("filters", FILTERS_W, FILTERS_H);
    int i, range;
    (void)state;
    for (i = 0; i < 5; i++) {
        const int y = FILTERS_TOP + i * FILTERS_ROW_H;
        const rgb m = mean_rect(&im, FILTERS_SWATCH_X + 3, y + 3,
                                FILTERS_SWATCH_X + FILTERS_SWATCH_W - 3, y + FILTERS_SWATCH_H - 3,
                                &range);
        EXPECT(range <= 1, "swatch %d is not one flat colour (range %d)", i + 1, range);
        EXPECT_NEAR(m.r, 255 * WANT[i][0], 1.0, "swatch R");
        EXPECT_NEAR(m.g, 255 * WANT[i][1], 1.0, "swatch G");
        EXPECT_NEAR(m.b, 255 * WANT[i][2], 1.0, "swatch B");
        if (i < 3)
            EXPECT(m.r > 200 && m.r > 8 * m.g && m.r > 8 * m.b,
                   "swatch %d should be red: %.0f %.0f %.0f", i + 1, m.r, m.g, m.b);
        else
            EXPECT(luma(m) < 30, "swatch %d should be dark: luma %.1f", i + 1, luma(m));
        EXPECT(text_pixels(&im, FILTERS_SWATCH_X + FILTERS_SWATCH_W, FILTERS_W, y, 30) > 200,
               "swatch %d has no caption", i + 1);
    }
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * additive and subtractive mixing
 * ------------------------------------------------------------------------------------------- */
static rgb mix_at(const image *im, double r, double degrees)
{
    const double x = r * cos(degrees * PI / 180), y = r * sin(degrees * PI / 180);
    return mean(im, (int)floor((x + 2) / 4 * MIX_W), (int)floor((1.5 - y) / 3 * MIX_H), 2);
}

/* hi: every channel in `want` set (1) must be > 200, every one clear (0) < 30 */
static void expect_colour(rgb c, int r, int g, int b, const char *what)
{
    const double v[3] = {c.r, c.g, c.b};
    const int want[3] = {r, g, b};
    int i;
    for (i = 0; i < 3; i++)
        if (want[i] ? v[i] <= 200 : v[i] >= 30)
            fail_msg("%s: got %.0f %.0f %.0f", what, c.r, c.g, c.b);
}

static void test_additive(void **state)
{
    image im = load("additive", MIX_W, MIX_H + MIX_CAPTION_H);
    (void)state;
    expect_colour(mix_at(&im, MIX_SAMPLE_SINGLE, 90), 1, 0, 0, "red alone");
    expect_colour(mix_at(&im, MIX_SAMPLE_SINGLE, 210), 0, 1, 0, "green alone");
    expect_colour(mix_at(&im, MIX_SAMPLE_SINGLE, 330), 0, 0, 1, "blue alone");
    expect_colour(mix_at(&im, MIX_SAMPLE_PAIR, 150), 1, 1, 0, "red + green = yellow");
    expect_colour(mix_at(&im, MIX_SAMPLE_PAIR, 270), 0, 1, 1, "green + blue = cyan");
    expect_colour(mix_at(&im, MIX_SAMPLE_PAIR, 30), 1, 0, 1, "red + blue = magenta");
    expect_colour(mix_at(&im, MIX_SAMPLE_MIDDLE, 270), 1, 1, 1, "red + green + blue = white");
    expect_colour(mean(&im, 12, 12, 2), 0, 0, 0, "no light = black");
    expect_colour(mean(&im, MIX_W - 12, MIX_H - 12, 2), 0, 0, 0, "no light = black");
    expect_captions(&im, 1, MIX_W, MIX_H);
    free(im.p);
}

static void test_subtractive(void **state)
{
    image im = load("subtractive", MIX_W, MIX_H + MIX_CAPTION_H);
    (void)state;
    expect_colour(mix_at(&im, MIX_SAMPLE_SINGLE, 90), 0, 1, 1, "cyan ink");
    expect_colour(mix_at(&im, MIX_SAMPLE_SINGLE, 210), 1, 0, 1, "magenta ink");
    expect_colour(mix_at(&im, MIX_SAMPLE_SINGLE, 330), 1, 1, 0, "yellow ink");
    expect_colour(mix_at(&im, MIX_SAMPLE_PAIR, 150), 0, 0, 1, "cyan + magenta = blue");
    expect_colour(mix_at(&im, MIX_SAMPLE_PAIR, 270), 1, 0, 0, "magenta + yellow = red");
    expect_colour(mix_at(&im, MIX_SAMPLE_PAIR, 30), 0, 1, 0, "yellow + cyan = green");
    expect_colour(mix_at(&im, MIX_SAMPLE_MIDDLE, 270), 0, 0, 0, "cyan + magenta + yellow = black");
    expect_colour(mean(&im, 12, 12, 2), 1, 1, 1, "no ink = white");
    expect_captions(&im, 1, MIX_W, MIX_H);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * hsv_ramp: the bar runs blue, green, red; the n.L sphere is red towards the light, blue away
 * ------------------------------------------------------------------------------------------- */
static void test_hsv_ramp(void **state)
{
    const int W = 2 * HSV_PW, y = HSV_PH + LESSON_CAPTION_H + 6;
    const double unit = HSV_PH / 2.4; /* pixels per unit of the sphere panel */
    const int cx = HSV_PW + HSV_PW / 2, cy = HSV_PH / 2;
    image im = load("hsv_ramp", W, HSV_PH + LESSON_CAPTION_H + HSV_BAR_H);
    int i, j, reds = 0, blues = 0;
    (void)state;
    expect_colour(mean(&im, 42, y, 1), 0, 0, 1, "low end of the bar");
    expect_colour(mean(&im, W / 2, y, 1), 0, 1, 0, "middle of the bar");
    expect_colour(mean(&im, W - 42, y, 1), 1, 0, 0, "high end of the bar");
    expect_colour(mean(&im, cx - (int)(0.5 * unit), cy - (int)(0.5 * unit), 2), 1, 0, 0,
                  "sphere facing the light (n.L near 1)");
    expect_colour(mean(&im, cx + (int)(0.6 * unit), cy + (int)(0.6 * unit), 2), 0, 0, 1,
                  "sphere facing away (n.L <= 0)");
    /* the lit terrain: both ends of the ramp are on it */
    for (j = 0; j < HSV_PH; j++)
        for (i = 0; i < HSV_PW; i++) {
            const uint8_t *p = at(&im, i, j);
            reds += p[0] > 120 && p[0] > 3 * p[1] && p[0] > 3 * p[2];
            blues += p[2] > 120 && p[2] > 3 * p[0] && p[2] > 2 * p[1];
        }
    EXPECT(reds > 30 && blues > 30, "terrain: %d red and %d blue pixels", reds, blues);
    expect_captions(&im, 2, HSV_PW, HSV_PH);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * cvd: red and green far apart with normal vision, close for protanopes and deuteranopes
 * ------------------------------------------------------------------------------------------- */
/* Distance of two colours' rg chromaticities (r, g) / (r + g + b): hue and saturation without
 * brightness. */
static double chroma_dist(rgb a, rgb b)
{
    const double sa = a.r + a.g + a.b + 1e-9, sb = b.r + b.g + b.b + 1e-9;
    const double dr = a.r / sa - b.r / sb, dg = a.g / sa - b.g / sb;
    return sqrt(dr * dr + dg * dg);
}

static void test_cvd(void **state)
{
    image im = load("cvd", 4 * CVD_PANEL, CVD_PANEL + LESSON_CAPTION_H);
    const double unit = CVD_PANEL / 2.2;
    /* sample the spheres a little right of and below their centres, clear of the highlight */
    const int off = (int)lrint(0.5 * unit), d = (int)lrint(0.12 * unit);
    double dd[4], dc[4];
    int i;
    (void)state;
    for (i = 0; i < 4; i++) {
        const int cx = i * CVD_PANEL + CVD_PANEL / 2, cy = CVD_PANEL / 2;
        const rgb red = mean(&im, cx - off + d, cy - off + d, 2);
        const rgb green = mean(&im, cx + off + d, cy - off + d, 2);
        dd[i] = dist(red, green);
        dc[i] = chroma_dist(red, green);
        if (i == 0)
            EXPECT(red.r > 2 * red.g && green.g > 1.5 * green.r,
                   "normal vision: red %.0f %.0f %.0f, green %.0f %.0f %.0f", red.r, red.g,
                   red.b, green.r, green.g, green.b);
    }
    print_message("red-green distance: normal %.1f, protanopia %.1f, deuteranopia %.1f, "
                  "tritanopia %.1f; chromaticity %.3f %.3f %.3f %.3f\n", dd[0], dd[1], dd[2], dd[3],
                  dc[0], dc[1], dc[2], dc[3]);
    EXPECT(dd[0] > 70, "normal vision: red and green only %.1f apart", dd[0]);
    /* deuteranopia (the notes' example): the two become nearly the same colour */
    EXPECT(dd[2] < 0.25 * dd[0], "deuteranopia: red and green %.1f apart (normal %.1f)", dd[2],
           dd[0]);
    EXPECT(dc[2] < 0.2 * dc[0], "deuteranopia: chromaticities %.3f apart (normal %.3f)", dc[2],
           dc[0]);
    /* protanopia: the same hue, the red darker (red cones carry much of the brightness) */
    EXPECT(dc[1] < 0.2 * dc[0], "protanopia: chromaticities %.3f apart (normal %.3f)", dc[1],
           dc[0]);
    /* tritanopia leaves red and green apart */
    EXPECT(dd[3] > 0.5 * dd[0] && dc[3] > 0.5 * dc[0], "tritanopia: red and green too close");
    expect_captions(&im, 4, CVD_PANEL, CVD_PANEL);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * materials: matte no highlight, plastic a white one, metal one of the base colour
 * ------------------------------------------------------------------------------------------- */
static void test_materials(void **state)
{
    image im = load("materials", 3 * MAT_PANEL, MAT_PANEL + LESSON_CAPTION_H);
    int k, i, j;
    double white[3], best[3];
    const uint8_t *brightest[3];
    (void)state;
    for (k = 0; k < 3; k++) {
        white[k] = 0, best[k] = -1, brightest[k] = NULL;
        for (j = 0; j < MAT_PANEL; j++)
            for (i = k * MAT_PANEL; i < (k + 1) * MAT_PANEL; i++) {
                const uint8_t *p = at(&im, i, j);
                const int mn01 = p[0] < p[1] ? p[0] : p[1];
                const int mn = mn01 < p[2] ? mn01 : p[2];
                if (mn > white[k])
                    white[k] = mn;
                if (luma_of(p) > best[k])
                    best[k] = luma_of(p), brightest[k] = p;
            }
    }
    print_message("whitest pixel (min channel): matte %.0f, plastic %.0f, metal %.0f\n", white[0],
                  white[1], white[2]);
    EXPECT(white[0] < 100, "matte: a whitish pixel (min channel %.0f)", white[0]);
    EXPECT(white[1] > 235, "plastic: no white highlight (min channel %.0f)", white[1]);
    EXPECT(brightest[2][0] > 200 && brightest[2][2] < 0.5 * brightest[2][0],
           "metal: the highlight should have the base colour, got %d %d %d", brightest[2][0],
           brightest[2][1], brightest[2][2]);
    EXPECT(white[2] < 0.5 * white[1], "metal: highlight too white (%.0f)", white[2]);
    expect_captions(&im, 3, MAT_PANEL, MAT_PANEL);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * phong_blinn: both have a highlight; Blinn-Phong's is larger and, on the floor, taller
 * ------------------------------------------------------------------------------------------- */
static void highlight(const image *im, int x0, int *count, double *aspect, double *max)
{
    int i, j, n = 0, minx = 1 << 30, maxx = -1, miny = 1 << 30, maxy = -1;
    *max = 0;
    for (j = 0; j < PHONG_PH; j++)
        for (i = x0; i < x0 + PHONG_PW; i++) {
            const double l = luma_of(at(im, i, j));
            if (l > *max)
                *max = l;
            /* the floor's highlight: right of the sphere (which is in the left third) */
            if (l > 200 && i >= x0 + PHONG_PW / 3) {
                n++;
                minx = i < minx ? i : minx, maxx = i > maxx ? i : maxx;
                miny = j < miny ? j : miny, maxy = j > maxy ? j : maxy;
            }
        }
    *count = n;
    *aspect = n ? (double)(maxy - miny + 1) / (double)(maxx - minx + 1) : 0;
}

static void test_phong_blinn(void **state)
{
    image im = load("phong_blinn", 2 * PHONG_PW, PHONG_PH + LESSON_CAPTION_H);
    int np, nb;
    double ap, ab, mp, mb;
    (void)state;
    highlight(&im, 0, &np, &ap, &mp);
    highlight(&im, PHONG_PW, &nb, &ab, &mb);
    print_message("floor highlight: Phong %d pixels, aspect %.2f; Blinn-Phong %d pixels, aspect "
                  "%.2f\n", np, ap, nb, ab);
    EXPECT(mp > 240 && mb > 240, "no highlight: brightest luma %.0f (Phong), %.0f (Blinn)", mp, mb);
    EXPECT(np > 50, "Phong: floor highlight of %d pixels", np);
    EXPECT(nb > 1.5 * np, "Blinn-Phong's highlight (%d pixels) should be wider than Phong's (%d)",
           nb, np);
    EXPECT(ab > 1.3 * ap, "Blinn-Phong's floor highlight (aspect %.2f) should be taller than "
           "Phong's (%.2f)", ab, ap);
    expect_captions(&im, 2, PHONG_PW, PHONG_PH);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * flat_gouraud: few colours (one a facet) against many
 * ------------------------------------------------------------------------------------------- */
/* The highlight of a panel: the brightest luma and how many pixels are brighter than 200. */
static void shading_highlight(const image *im, int x0, double *peak, int *bright)
{
    *peak = 0;
    *bright = 0;
    for (int j = 0; j < FLAT_PANEL; j++)
        for (int i = x0; i < x0 + FLAT_PANEL; i++) {
            double l = luma_of(at(im, i, j));
            if (l > *peak) *peak = l;
            *bright += l > 200;
        }
}

static void test_flat_gouraud(void **state)
{
    image im = load("flat_gouraud", 3 * FLAT_PANEL, FLAT_PANEL + LESSON_CAPTION_H);
    const int flat = distinct_colours(&im, 0, 0, FLAT_PANEL, FLAT_PANEL);
    const int smooth = distinct_colours(&im, FLAT_PANEL, 0, FLAT_PANEL, FLAT_PANEL);
    (void)state;
    print_message("distinct colours: flat %d, Gouraud %d\n", flat, smooth);
    /* 12 x 8 sphere: 168 triangles, about half visible */
    EXPECT(flat > 20 && flat <= 168, "flat: %d colours", flat);
    EXPECT(smooth > 2000, "Gouraud: only %d colours", smooth);
    /* Phong: lit per pixel, the highlight is where the true sphere has it, round and whole; on
     * 12 x 8 facets Gouraud only has it where a vertex happens to be, smeared over the triangles */
    const int phong = distinct_colours(&im, 2 * FLAT_PANEL, 0, FLAT_PANEL, FLAT_PANEL);
    double pk_g, pk_p;
    int br_g, br_p;
    shading_highlight(&im, FLAT_PANEL, &pk_g, &br_g);
    shading_highlight(&im, 2 * FLAT_PANEL, &pk_p, &br_p);
    print_message("Phong: %d colours, highlight peak %.1f over %d pixels (Gouraud %.1f over %d)\n", phong, pk_p,
                  br_p, pk_g, br_g);
    EXPECT(phong > 2000, "Phong: only %d colours", phong);
    EXPECT(pk_p >= pk_g, "Phong's highlight peak %.1f is below Gouraud's %.1f", pk_p, pk_g);
    EXPECT(br_p > 2 * br_g, "Phong's highlight (%d pixels over 200) is not larger than Gouraud's (%d)", br_p, br_g);
    expect_captions(&im, 3, FLAT_PANEL, FLAT_PANEL);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * normals: facet normals give facets, averaged ones do not; one apex normal makes the tip even
 * ------------------------------------------------------------------------------------------- */
/* Left-right luma difference of the cone in the rows 6..14 below its tip. */
static double tip_asymmetry(const image *im, int x0)
{
    int i, j, top = -1, n = 0;
    const int cx = x0 + NORMALS_PANEL / 2;
    double left = 0, right = 0;
    for (j = 0; j < NORMALS_PANEL && top < 0; j++)
        for (i = x0; i < x0 + NORMALS_PANEL; i++)
            if (!is_bg(at(im, i, j))) {
                top = j;
                break;
            }
    EXPECT(top > 0, "no cone in the panel at x %d", x0);
    for (j = top + 6; j <= top + 14; j++)
        for (i = 1; i < 6; i++) {
            const uint8_t *l = at(im, cx - i, j), *r = at(im, cx + i, j);
            if (is_bg(l) || is_bg(r))
                continue;
            left += luma_of(l), right += luma_of(r), n++;
        }
    EXPECT(n > 10, "the cone's tip is too thin to measure (%d pixel pairs)", n);
    return (left - right) / n;
}

static void test_normals(void **state)
{
    image im = load("normals", 4 * NORMALS_PANEL, NORMALS_PANEL + LESSON_CAPTION_H);
    const int facet = distinct_colours(&im, 0, 0, NORMALS_PANEL, NORMALS_PANEL);
    const int averaged = distinct_colours(&im, NORMALS_PANEL, 0, NORMALS_PANEL, NORMALS_PANEL);
    const double one = tip_asymmetry(&im, 2 * NORMALS_PANEL);
    const double per_slice = tip_asymmetry(&im, 3 * NORMALS_PANEL);
    (void)state;
    print_message("distinct colours: facet normals %d, averaged %d; tip asymmetry: one apex normal "
                  "%.1f, per slice %.1f\n", facet, averaged, one, per_slice);
    EXPECT(facet > 20 && facet <= 100, "facet normals: %d colours for 100 triangles", facet);
    EXPECT(averaged > 1500, "averaged normals: only %d colours", averaged);
    EXPECT(per_slice > 40, "apex normal per slice: tip left-right difference %.1f", per_slice);
    EXPECT(fabs(one) < 0.5 * per_slice, "one apex normal: tip left-right difference %.1f (per "
           "slice %.1f)", one, per_slice);
    expect_captions(&im, 4, NORMALS_PANEL, NORMALS_PANEL);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * light_types: even, 1/r^2 (times the cosine), a cone with a cutoff; values from the equation
 * ------------------------------------------------------------------------------------------- */
static double wall(const image *im, int panel, double x, double y)
{
    /* the pixel containing the point */
    const int px = panel * LIGHTS_PW + (int)floor((x + LIGHTS_VX) / (2 * LIGHTS_VX) * LIGHTS_PW);
    const int py = (int)floor((LIGHTS_VY - y) / (2 * LIGHTS_VY) * LIGHTS_PH);
    const rgb c = mean(im, px, py, 1);
    EXPECT(fabs(c.r - c.g) < 1.5 && fabs(c.g - c.b) < 1.5, "the wall is not grey at (%.2f, %.2f)",
           x, y);
    return c.g;
}

static void test_light_types(void **state)
{
    image im = load("light_types", 3 * LIGHTS_PW, LIGHTS_PH + LESSON_CAPTION_H);
    const double amb = 255.0 * LIGHTS_AMBIENT * LIGHTS_WALL;
    const double h = LIGHTS_POINT_H, hs = LIGHTS_SPOT_H;
    const double cut = LIGHTS_SPOT_CUTOFF * PI / 180;
    static const double RHO[4] = {0.0, 0.35, 0.7, 1.2};
    double prev = 1e9, rho, c;
    int i;
    (void)state;
    /* directional: n.L = 1 / |(-0.4, 0.5, 1)| everywhere */
    c = 255.0 * LIGHTS_WALL * (LIGHTS_AMBIENT + 1 / sqrt(0.16 + 0.25 + 1));
    EXPECT_NEAR(wall(&im, 0, -1.5, 1.2), c, 1.0, "directional, upper left");
    EXPECT_NEAR(wall(&im, 0, 0.0, 0.0), c, 1.0, "directional, middle");
    EXPECT_NEAR(wall(&im, 0, 0.6, -1.3), c, 1.0, "directional, bottom");
    EXPECT_NEAR(wall(&im, 0, 1.6, 1.3), c, 1.0, "directional, upper right");
    /* point: (h/d)^3 at distance rho from its foot, d^2 = h^2 + rho^2 */
    for (i = 0; i < 4; i++) {
        const double d = sqrt(h * h + RHO[i] * RHO[i]);
        const double want = amb + 255.0 * LIGHTS_WALL * pow(h / d, 3);
        const double got = wall(&im, 1, -RHO[i], 0.0);
        EXPECT_NEAR(got, want, 2.5 + 0.02 * want, "point light");
        EXPECT(got < prev, "point light: no fall-off at %.2f", RHO[i]);
        prev = got;
        EXPECT_NEAR(wall(&im, 1, 0.0, RHO[i]), got, 1.0, "point light, round");
    }
    /* spot: cos^24 inside the cone, nothing outside */
    for (rho = 0.0; rho <= 1.55; rho += 0.25) {
        const double ang = atan(rho / hs), d = sqrt(hs * hs + rho * rho);
        const double lit = 255.0 * LIGHTS_WALL * pow(cos(ang), 24) * hs / d; /* spot * n.L */
        const double want = amb + (ang < cut ? lit : 0);
        if (fabs(ang - cut) < 0.02)
            continue; /* on the edge: between two vertices */
        EXPECT_NEAR(wall(&im, 2, -rho, 0.0), want, 2.5 + 0.02 * want, "spotlight");
    }
    EXPECT_NEAR(wall(&im, 2, -1.8, 1.4), amb, 1.0, "outside the spotlight's cone");
    expect_captions(&im, 3, LIGHTS_PW, LIGHTS_PH);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * negative_light: only darker, under the sphere, the sphere untouched
 * ------------------------------------------------------------------------------------------- */
static void test_negative_light(void **state)
{
    image im = load("negative_light", 2 * NEG_PW, NEG_PH + LESSON_CAPTION_H);
    int i, j, c, darker = 0, sphere = 0;
    double sx = 0;
    (void)state;
    for (j = 0; j < NEG_PH; j++)
        for (i = 0; i < NEG_PW; i++) {
            const uint8_t *a = at(&im, i, j), *b = at(&im, NEG_PW + i, j);
            for (c = 0; c < 3; c++)
                EXPECT(b[c] <= a[c], "the negative light brightened (%d, %d)", i, j);
            if (a[0] > 2 * a[1] + 10) { /* the red sphere */
                sphere++;
                EXPECT(memcmp(a, b, 3) == 0, "the sphere changed at (%d, %d)", i, j);
            }
            if (luma_of(a) - luma_of(b) > 20)
                darker++, sx += i;
        }
    EXPECT(sphere > 1000, "no sphere (%d pixels)", sphere);
    EXPECT(darker > 800, "only %d pixels darkened", darker);
    EXPECT_NEAR(sx / darker, NEG_PW / 2, 10, "the shadow's centre x");
    expect_captions(&im, 2, NEG_PW, NEG_PH);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * emission: it lights only itself
 * ------------------------------------------------------------------------------------------- */
static void test_emission(void **state)
{
    image im = load("emission", 2 * EMIT_PW, EMIT_PH + LESSON_CAPTION_H);
    int i, j, differ = 0, maxx = -1;
    double glow = 0, neighbour_on = 0, neighbour_off = 0;
    (void)state;
    for (j = 0; j < EMIT_PH; j++)
        for (i = 0; i < EMIT_PW; i++) {
            const uint8_t *on = at(&im, i, j), *off = at(&im, EMIT_PW + i, j);
            if (memcmp(on, off, 3) != 0) {
                differ++;
                glow += luma_of(on);
                maxx = i > maxx ? i : maxx;
            }
            if (i >= EMIT_PW / 2) {
                neighbour_on += luma_of(on);
                neighbour_off += luma_of(off);
            }
        }
    EXPECT(differ > 1500, "the emissive sphere covers only %d pixels", differ);
    EXPECT(glow / differ > 150, "the emissive sphere is not bright (mean luma %.0f)",
           glow / differ);
    EXPECT(maxx < EMIT_PW / 2, "emission changed pixels right of the middle (x %d)", maxx);
    EXPECT(neighbour_on == neighbour_off, "the neighbour's side: luma %.0f with emission, %.0f "
           "without", neighbour_on, neighbour_off);
    expect_captions(&im, 2, EMIT_PW, EMIT_PH);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * ambient: the dark side is a_m * a_s, the lit side adds n.L
 * ------------------------------------------------------------------------------------------- */
static void test_ambient(void **state)
{
    image im = load("ambient", 3 * AMB_PANEL, AMB_PANEL + LESSON_CAPTION_H);
    const double unit = AMB_PANEL / (2.0 * AMB_VIEW);
    const double lx = -1 / 1.5, ly = 1 / 1.5, lz = 0.5 / 1.5; /* (-1, 1, 0.5) normalised */
    const double nx = -0.5, ny = 0.5, nz = sqrt(1 - 0.5); /* a point facing the light */
    const double ndotl = nx * lx + ny * ly + nz * lz;
    int k;
    (void)state;
    for (k = 0; k < 3; k++) {
        const double a = 0.1 * (k + 1);
        const int cx = k * AMB_PANEL + AMB_PANEL / 2, cy = AMB_PANEL / 2;
        const rgb dark = mean(&im, cx + (int)lrint(0.55 * unit), cy + (int)lrint(0.55 * unit), 2);
        const rgb lit = mean(&im, cx + (int)lrint(nx * unit), cy - (int)lrint(ny * unit), 2);
        double lit_want = 255.0 * AMB_MATERIAL * (a + ndotl);
        EXPECT_NEAR(dark.g, 255.0 * AMB_MATERIAL * a, 1.5, "dark side: ambient only");
        EXPECT_NEAR(lit.g, lit_want > 255 ? 255 : lit_want, 4.0, "lit side: ambient + diffuse");
    }
    expect_captions(&im, 3, AMB_PANEL, AMB_PANEL);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * fixed_float: the two pipelines agree
 * ------------------------------------------------------------------------------------------- */
static void test_fixed_float(void **state)
{
    image im = load("fixed_float", 3 * FIXED_PANEL, FIXED_PANEL + LESSON_CAPTION_H);
    const int n = FIXED_PANEL * FIXED_PANEL;
    int i, j, c, lit = 0, same = 0, close = 0, worst = 0;
    double sum = 0;
    (void)state;
    for (j = 0; j < FIXED_PANEL; j++)
        for (i = 0; i < FIXED_PANEL; i++) {
            const uint8_t *f = at(&im, i, j), *x = at(&im, FIXED_PANEL + i, j);
            const uint8_t *d = at(&im, 2 * FIXED_PANEL + i, j);
            int m = 0;
            lit += !is_bg(f);
            for (c = 0; c < 3; c++) {
                const int e = abs((int)f[c] - (int)x[c]);
                sum += e;
                m = e > m ? e : m;
                EXPECT(d[c] == (e * 16 > 255 ? 255 : e * 16), "the difference panel at (%d, %d)",
                       i, j);
            }
            same += m == 0;
            close += m <= 1;
            worst = m > worst ? m : worst;
        }
    print_message("fixed vs float: %d of %d pixels identical, %d within 1 level, largest %d, mean %.4f\n",
                  same, n, close, worst, sum / (3.0 * n));
    EXPECT(lit > 8000, "the scene covers only %d pixels", lit);
    /* the pipelines round differently: a level here and there; they put the vertices at the same
     * place (issue 5), so no silhouette pixel flips */
    EXPECT(same >= 0.99 * n, "only %d of %d pixels identical", same, n);
    EXPECT(close == n, "%d pixels differ by more than 1 level (the largest by %d)", n - close, worst);
    EXPECT(sum / (3.0 * n) < 0.01, "mean difference %.3f levels", sum / (3.0 * n));
    expect_captions(&im, 3, FIXED_PANEL, FIXED_PANEL);
    free(im.p);
}

/* ---------------------------------------------------------------------------------------------
 * relative: the two grey squares are the same pixels
 * ------------------------------------------------------------------------------------------- */
static void test_relative(void **state)
{
    image im = load("relative", 2 * REL_PW, REL_PH + LESSON_CAPTION_H);
    const int half = (int)(0.3 * REL_PH / 2); /* inside the 0.35 half-size square */
    int i, j, range;
    rgb dark, light;
    (void)state;
    for (j = REL_PH / 2 - half; j < REL_PH / 2 + half; j++)
        for (i = REL_PW / 2 - half; i < REL_PW / 2 + half; i++)
            EXPECT(memcmp(at(&im, i, j), at(&im, REL_PW + i, j), 3) == 0,
                   "the squares differ at (%d, %d)", i, j);
    EXPECT_NEAR(mean_rect(&im, REL_PW / 2 - half, REL_PH / 2 - half, REL_PW / 2 + half,
                          REL_PH / 2 + half, &range).g, 127.5, 1.0, "grey 0.5");
    EXPECT(range == 0, "the square is not flat");
    dark = mean(&im, 10, 10, 2);
    light = mean(&im, REL_PW + 10, 10, 2);
    EXPECT(light.g - dark.g > 180, "surrounds %.0f and %.0f", dark.g, light.g);
    expect_captions(&im, 2, REL_PW, REL_PH);
    free(im.p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_filters),        cmocka_unit_test(test_additive),
        cmocka_unit_test(test_subtractive),    cmocka_unit_test(test_hsv_ramp),
        cmocka_unit_test(test_cvd),            cmocka_unit_test(test_materials),
        cmocka_unit_test(test_phong_blinn),    cmocka_unit_test(test_flat_gouraud),
        cmocka_unit_test(test_normals),        cmocka_unit_test(test_light_types),
        cmocka_unit_test(test_negative_light), cmocka_unit_test(test_emission),
        cmocka_unit_test(test_ambient),        cmocka_unit_test(test_fixed_float),
        cmocka_unit_test(test_relative),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
