/* Tests of the image comparator (tools/imgdiff_lib.c) and of lux-imgdiff and lux-contact: the
 * comparator must see a difference when there is one, count it in the right bucket, and the tools
 * must exit 0 / 1 / 2 as documented. */
#define _POSIX_C_SOURCE 200809L /* WEXITSTATUS */

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "imgdiff_lib.h"
#include "lux/png.h"
#include "png_testutil.h"

#define W 4
#define H 4
#define NPIX (W * H)

/* A 4x4 RGBA image of distinct, covered (non-black) pixels. */
static void make_image(uint8_t img[NPIX * 4])
{
    for (int i = 0; i < NPIX; i++) {
        img[4 * i + 0] = (uint8_t)(20 + 13 * i);
        img[4 * i + 1] = (uint8_t)(100 + 7 * i);
        img[4 * i + 2] = (uint8_t)(240 - 11 * i);
        img[4 * i + 3] = 255;
    }
}

static lux_imgdiff_result compare(const uint8_t *a, const uint8_t *b, int w, int h)
{
    lux_imgdiff_result r;
    memset(&r, 0xAB, sizeof r);
    assert_int_equal(lux_imgdiff_compare(a, b, w, h, NULL, NULL, &r), 0);
    return r;
}

static void test_identical(void **state)
{
    (void)state;
    uint8_t a[NPIX * 4], b[NPIX * 4];
    make_image(a);
    memcpy(b, a, sizeof a);
    lux_imgdiff_result r = compare(a, b, W, H);
    assert_int_equal(r.pixels, NPIX);
    assert_int_equal(r.identical, NPIX);
    assert_int_equal(r.within1, NPIX);
    assert_int_equal(r.within4, NPIX);
    assert_int_equal(r.max_diff, 0);
    assert_int_equal(r.coverage_mismatch, 0);
    assert_true(isinf(r.psnr) && r.psnr > 0);
    assert_int_equal(lux_imgdiff_ppm_down(r.identical, r.pixels), 1000000);
}

static void test_one_pixel_off_by_3(void **state)
{
    (void)state;
    uint8_t a[NPIX * 4], b[NPIX * 4];
    make_image(a);
    for (int channel = 0; channel < 4; channel++)
        for (int sign = -1; sign <= 1; sign += 2) {
            memcpy(b, a, sizeof a);
            int i = 4 * 6 + channel; /* pixel (2, 1) */
            b[i] = (uint8_t)(b[i] + (channel == 3 ? -3 : 3 * sign)); /* alpha is 255: only down */
            lux_imgdiff_result r = compare(a, b, W, H);
            assert_int_equal(r.identical, NPIX - 1);
            assert_int_equal(r.within1, NPIX - 1);
            assert_int_equal(r.within2, NPIX - 1);
            assert_int_equal(r.within4, NPIX);
            assert_int_equal(r.max_diff, 3);
            assert_true(lux_imgdiff_ppm_down(r.within1, r.pixels) < 1000000);
            assert_int_equal(lux_imgdiff_ppm_down(r.within4, r.pixels), 1000000);
            if (channel == 3) /* PSNR is over RGB only */
                assert_true(isinf(r.psnr));
            else
                assert_true(isfinite(r.psnr));
        }

    /* each bucket edge: differences of 1, 2, 4, 5 */
    static const struct { int d; uint64_t w1, w2, w4; } edges[] = {
        {1, 16, 16, 16}, {2, 15, 16, 16}, {4, 15, 15, 16}, {5, 15, 15, 15}};
    for (size_t k = 0; k < sizeof edges / sizeof edges[0]; k++) {
        memcpy(b, a, sizeof a);
        b[0] = (uint8_t)(b[0] + edges[k].d);
        lux_imgdiff_result r = compare(a, b, W, H);
        assert_int_equal(r.within1, edges[k].w1);
        assert_int_equal(r.within2, edges[k].w2);
        assert_int_equal(r.within4, edges[k].w4);
        assert_int_equal(r.max_diff, edges[k].d);
    }

    /* the comparison is symmetric, and the largest difference wins */
    b[0] = 0;
    b[5] = (uint8_t)(a[5] + 40);
    lux_imgdiff_result ab = compare(a, b, W, H), ba = compare(b, a, W, H);
    assert_int_equal(ab.max_diff, 40);
    assert_int_equal(ba.max_diff, ab.max_diff);
    assert_int_equal(ba.within4, ab.within4);
}

static void test_psnr_known_values(void **state)
{
    (void)state;
    /* one pixel, R off by 255: MSE = 255^2 / 3, PSNR = 10 log10(3) */
    uint8_t a1[4] = {0, 9, 9, 255}, b1[4] = {255, 9, 9, 255};
    lux_imgdiff_result r = compare(a1, b1, 1, 1);
    assert_float_equal(r.psnr, 4.771212547196624, 1e-9);

    /* every channel off by 1: MSE = 1, PSNR = 20 log10(255) */
    uint8_t a[NPIX * 4], b[NPIX * 4];
    make_image(a);
    for (int i = 0; i < NPIX * 4; i++)
        b[i] = (uint8_t)(a[i] - 1);
    r = compare(a, b, W, H);
    assert_float_equal(r.psnr, 48.1308036086791, 1e-9);
    assert_int_equal(r.within1, NPIX);
    assert_int_equal(r.identical, 0);

    /* 16 pixels, one channel off by 3: MSE = 9 / 48 */
    memcpy(b, a, sizeof a);
    b[9] = (uint8_t)(b[9] + 3);
    r = compare(a, b, W, H);
    assert_float_equal(r.psnr, 55.400790888041726, 1e-9);
}

static void test_coverage_mismatch(void **state)
{
    (void)state;
    uint8_t a[NPIX * 4], b[NPIX * 4];
    make_image(a);
    memcpy(b, a, sizeof a);
    /* pixel 0: background in A, covered (barely) in B */
    memcpy(a, "\0\0\0\xff", 4);
    memcpy(b, "\0\0\x01\xff", 4);
    /* pixel 1: background in both, alpha differs: not a coverage mismatch */
    memcpy(a + 4, "\0\0\0\xff", 4);
    memcpy(b + 4, "\0\0\0\x00", 4);
    /* pixel 2: covered in both, very different: not a coverage mismatch */
    memcpy(a + 8, "\x10\x20\x30\xff", 4);
    memcpy(b + 8, "\xf0\xe0\xd0\xff", 4);
    /* pixel 3: covered in A, background in B */
    memcpy(b + 12, "\0\0\0\xff", 4);
    lux_imgdiff_result r = compare(a, b, W, H);
    assert_int_equal(r.coverage_mismatch, 2);
    assert_int_equal(lux_imgdiff_ppm_up(r.coverage_mismatch, r.pixels), 125000); /* 12.5% */
    r = compare(b, a, W, H);
    assert_int_equal(r.coverage_mismatch, 2);

    /* any one of R, G, B off the background makes a pixel covered, in either image */
    for (int c = 0; c < 3; c++) {
        uint8_t bg_px[4] = {0, 0, 0, 255}, px[4] = {0, 0, 0, 255};
        px[c] = 1;
        r = compare(bg_px, px, 1, 1);
        assert_int_equal(r.coverage_mismatch, 1);
        r = compare(px, bg_px, 1, 1);
        assert_int_equal(r.coverage_mismatch, 1);
    }

    /* another background colour changes what counts as covered */
    uint8_t c[8] = {10, 20, 30, 255, 10, 20, 30, 255}, d[8] = {10, 20, 31, 255, 10, 20, 30, 255};
    const uint8_t bg[3] = {10, 20, 30};
    assert_int_equal(lux_imgdiff_compare(c, d, 2, 1, NULL, NULL, &r), 0);
    assert_int_equal(r.coverage_mismatch, 0); /* black background: both covered */
    assert_int_equal(lux_imgdiff_compare(c, d, 2, 1, bg, NULL, &r), 0);
    assert_int_equal(r.coverage_mismatch, 1);
}

static void test_heatmap(void **state)
{
    (void)state;
    uint8_t rgb[3], prev[3] = {0, 0, 0};
    lux_imgdiff_heat_color(0, 0, rgb);
    assert_memory_equal(rgb, "\0\0\0", 3);
    lux_imgdiff_heat_color(0, 1, rgb);
    assert_memory_equal(rgb, "\xff\0\xff", 3);
    lux_imgdiff_heat_color(1, 0, rgb);
    assert_memory_equal(rgb, "\0\x40\xff", 3);
    lux_imgdiff_heat_color(255, 0, rgb);
    assert_memory_equal(rgb, "\xff\0\0", 3);
    for (int d = 1; d <= 255; d++) {
        lux_imgdiff_heat_color(d, 0, rgb);
        if (!memcmp(rgb, "\0\0\0", 3) || !memcmp(rgb, "\xff\0\xff", 3))
            fail_msg("heat colour of %d is black or magenta", d);
        if (d <= 8 && !memcmp(rgb, prev, 3))
            fail_msg("differences %d and %d look the same", d - 1, d);
        memcpy(prev, rgb, 3);
    }

    uint8_t a[NPIX * 4], b[NPIX * 4], heat[NPIX * 4];
    make_image(a);
    memcpy(b, a, sizeof a);
    b[4 * 5 + 1] = (uint8_t)(b[4 * 5 + 1] + 3);
    memcpy(b + 4 * 9, "\0\0\0\xff", 4);
    lux_imgdiff_result r;
    assert_int_equal(lux_imgdiff_compare(a, b, W, H, NULL, heat, &r), 0);
    for (int i = 0; i < NPIX; i++) {
        uint8_t want[4] = {0, 0, 0, 255};
        lux_imgdiff_heat_color(i == 5 ? 3 : 0, i == 9, want);
        if (memcmp(heat + 4 * i, want, 4) != 0)
            fail_msg("heatmap pixel %d: %d,%d,%d,%d", i, heat[4 * i], heat[4 * i + 1],
                     heat[4 * i + 2], heat[4 * i + 3]);
    }
}

/* The printed report, key for key: what scripts parse. */
static void expect_printed(const lux_imgdiff_result *r, int json, const char *want)
{
    FILE *f = tmpfile();
    assert_non_null(f);
    lux_imgdiff_print(f, r, json);
    long n = ftell(f);
    assert_true(n > 0);
    char *got = calloc(1, (size_t)n + 1);
    assert_non_null(got);
    rewind(f);
    assert_int_equal(fread(got, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    if (strcmp(got, want) != 0)
        fail_msg("printed:\n%s\nwanted:\n%s", got, want);
    free(got);
}

static void test_print_format(void **state)
{
    (void)state;
    uint8_t a[NPIX * 4], b[NPIX * 4];
    make_image(a);
    memcpy(b, a, sizeof a);
    b[9] = (uint8_t)(b[9] + 3);
    lux_imgdiff_result r = compare(a, b, W, H);
    /* the test image's channels are steep gradients: a 3-level change sits inside the range of the
     * pixels around it, so it counts as an edge difference, not an interior one */
    expect_printed(&r, 0,
                   "pixels: 16\nidentical: 93.7500\nwithin1: 93.7500\nwithin2: 93.7500\n"
                   "within4: 100.0000\nmax_diff: 3\nmax_diff_interior: 0\nbeyond4_at_edges: 0\npsnr: 55.40\ncoverage_mismatch: 0\n"
                   "coverage_mismatch_pct: 0.0000\n");
    expect_printed(&r, 1,
                   "{\n  \"pixels\": 16,\n  \"identical\": 93.7500,\n  \"within1\": 93.7500,\n"
                   "  \"within2\": 93.7500,\n  \"within4\": 100.0000,\n  \"max_diff\": 3,\n"
                   "  \"max_diff_interior\": 0,\n  \"beyond4_at_edges\": 0,\n"
                   "  \"psnr\": 55.40,\n  \"coverage_mismatch\": 0,\n"
                   "  \"coverage_mismatch_pct\": 0.0000\n}\n");
    r = compare(a, a, W, H);
    expect_printed(&r, 0,
                   "pixels: 16\nidentical: 100.0000\nwithin1: 100.0000\nwithin2: 100.0000\n"
                   "within4: 100.0000\nmax_diff: 0\nmax_diff_interior: 0\nbeyond4_at_edges: 0\npsnr: inf\ncoverage_mismatch: 0\n"
                   "coverage_mismatch_pct: 0.0000\n");
    expect_printed(&r, 1,
                   "{\n  \"pixels\": 16,\n  \"identical\": 100.0000,\n  \"within1\": 100.0000,\n"
                   "  \"within2\": 100.0000,\n  \"within4\": 100.0000,\n  \"max_diff\": 0,\n"
                   "  \"max_diff_interior\": 0,\n  \"beyond4_at_edges\": 0,\n"
                   "  \"psnr\": null,\n  \"coverage_mismatch\": 0,\n"
                   "  \"coverage_mismatch_pct\": 0.0000\n}\n");

    /* one pixel in ten million never prints as 100% identical, nor as 0% mismatched */
    assert_int_equal(lux_imgdiff_ppm_down(9999999, 10000000), 999999);
    assert_int_equal(lux_imgdiff_ppm_up(1, 10000000), 1);
    assert_int_equal(lux_imgdiff_ppm_up(0, 10000000), 0);
    assert_int_equal(lux_imgdiff_ppm_down(3, 4), 750000);
}

/* max_diff_interior: an edge moved by one pixel (what a sub-pixel shift of a triangle edge does)
 * is excused, a wrong colour inside a flat or smooth area is not. */
static void test_edges_and_interior(void **state)
{
    (void)state;
    enum { EW = 12, EH = 8 };
    static uint8_t a[EW * EH * 4], b[EW * EH * 4];
    for (int y = 0; y < EH; y++)
        for (int x = 0; x < EW; x++) {
            uint8_t *p = a + 4 * (y * EW + x), *q = b + 4 * (y * EW + x);
            /* a: a dark area left of column 6, a bright one right of it; b: the edge at column 7 */
            uint8_t va = x < 6 ? 20 : 200, vb = x < 7 ? 20 : 200;
            p[0] = p[1] = p[2] = va; q[0] = q[1] = q[2] = vb;
            p[3] = q[3] = 255;
        }
    lux_imgdiff_result r = compare(a, b, EW, EH);
    assert_int_equal(r.max_diff, 180);
    assert_int_equal(r.max_diff_interior, 0);
    assert_int_equal(r.beyond4_at_edges, EH);
    /* a wrong pixel in the middle of the bright area: not explained by any neighbour */
    b[4 * (3 * EW + 10) + 1] = 190;
    r = compare(a, b, EW, EH);
    assert_int_equal(r.max_diff_interior, 10);
    /* the same error next to the edge but outside the colours around it is not excused either */
    b[4 * (3 * EW + 10) + 1] = 200;
    /* on the edge (column 6, where a is bright and b dark), red 100: between 20 and 200 in both
     * images' neighbourhoods, so explained */
    b[4 * (4 * EW + 6)] = 100;
    r = compare(a, b, EW, EH);
    assert_int_equal(r.max_diff_interior, 0);
    /* one pixel further (column 7) a is bright all around: b's red 100 there is a wrong colour
     * beside the edge, which a's neighbourhood does not explain */
    b[4 * (4 * EW + 6)] = 20;
    b[4 * (4 * EW + 7)] = 100;
    r = compare(a, b, EW, EH);
    assert_int_equal(r.max_diff_interior, 100);
    b[4 * (4 * EW + 7)] = 200;
    r = compare(a, b, EW, EH);
    assert_int_equal(r.max_diff_interior, 0);
    b[4 * (6 * EW + 10) + 2] = 240; /* inside the bright area, brighter than anything near it */
    r = compare(a, b, EW, EH);
    assert_int_equal(r.max_diff_interior, 40);
}

/* A wrong line or stripe one or two pixels wide inside a flat area is not an edge: the wrong
 * image's own pixels make its neighbourhood look "steep", so an excuse that asks only whether
 * either image's pixel lies within the other's neighbourhood range excused it whole (every pixel
 * of a 2-pixel stripe has a correct neighbour). Both pixels must be explained by the other image's
 * neighbourhood; a real edge moved by a pixel still is (test_edges_and_interior). */
static void test_thin_error_in_flat_area(void **state)
{
    (void)state;
    enum { EW = 12, EH = 8 };
    static uint8_t a[EW * EH * 4], b[EW * EH * 4];
    for (int w = 1; w <= 2; w++) {
        for (int i = 0; i < EW * EH; i++) {
            a[4 * i] = a[4 * i + 1] = a[4 * i + 2] = 100;
            b[4 * i] = b[4 * i + 1] = b[4 * i + 2] = 100;
            a[4 * i + 3] = b[4 * i + 3] = 255;
        }
        /* a: a vertical stripe w pixels wide, 50 levels too bright, in the middle of the flat area */
        for (int y = 0; y < EH; y++)
            for (int x = 5; x < 5 + w; x++)
                a[4 * (y * EW + x)] = a[4 * (y * EW + x) + 1] = a[4 * (y * EW + x) + 2] = 150;
        lux_imgdiff_result r = compare(a, b, EW, EH);
        assert_int_equal(r.max_diff, 50);
        assert_int_equal(r.max_diff_interior, 50);
        assert_int_equal(r.beyond4_at_edges, 0);
        r = compare(b, a, EW, EH); /* and with the images swapped */
        assert_int_equal(r.max_diff_interior, 50);
        assert_int_equal(r.beyond4_at_edges, 0);
    }
    /* a 2x2 block 30 levels off: not an edge either */
    for (int i = 0; i < EW * EH; i++)
        a[4 * i] = a[4 * i + 1] = a[4 * i + 2] = 100;
    for (int y = 3; y < 5; y++)
        for (int x = 5; x < 7; x++)
            a[4 * (y * EW + x) + 1] = 70;
    lux_imgdiff_result r = compare(a, b, EW, EH);
    assert_int_equal(r.max_diff_interior, 30);
    assert_int_equal(r.beyond4_at_edges, 0);
}

static void test_parse_rgb(void **state)
{
    (void)state;
    uint8_t rgb[3] = {9, 9, 9};
    assert_int_equal(lux_imgdiff_parse_rgb("1,22,255", rgb), 0);
    assert_memory_equal(rgb, "\x01\x16\xff", 3);
    static const char *const bad[] = {"", "1,2", "1,2,3,", "1,2,3,4", "256,0,0", "a,b,c",
                                      "-1,0,0", "1,,3", " 1,2,3", "1,2,3 "};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        if (lux_imgdiff_parse_rgb(bad[i], rgb) == 0)
            fail_msg("'%s' accepted as a colour", bad[i]);
    assert_int_equal(lux_imgdiff_parse_rgb(NULL, rgb), -1);
}

static void test_bad_arguments(void **state)
{
    (void)state;
    uint8_t a[4] = {0};
    lux_imgdiff_result r;
    assert_int_equal(lux_imgdiff_compare(NULL, a, 1, 1, NULL, NULL, &r), -1);
    assert_int_equal(lux_imgdiff_compare(a, NULL, 1, 1, NULL, NULL, &r), -1);
    assert_int_equal(lux_imgdiff_compare(a, a, 0, 1, NULL, NULL, &r), -1);
    assert_int_equal(lux_imgdiff_compare(a, a, 1, -1, NULL, NULL, &r), -1);
    assert_int_equal(lux_imgdiff_compare(a, a, 1, 1, NULL, NULL, NULL), -1);
}

/* ---------------------------------------------------------------------------------------------
 * Files and the command-line tools
 * ------------------------------------------------------------------------------------------- */

static int setup_dir(void **state)
{
    char *dir = tu_make_dir("test_imgdiff");
    if (!dir)
        return -1;
    *state = dir;
    return 0;
}

static int teardown_dir(void **state)
{
    tu_remove_dir(*state);
    free(*state);
    return 0;
}

/* a.png, b.png (a with one pixel off by 3), cov.png (a with one pixel black), small.png (3x4),
 * short.png (4x3) */
static void write_fixtures(const char *dir)
{
    uint8_t a[NPIX * 4], b[NPIX * 4], cov[NPIX * 4];
    make_image(a);
    memcpy(b, a, sizeof a);
    b[4 * 5 + 2] = (uint8_t)(b[4 * 5 + 2] - 3);
    memcpy(cov, a, sizeof a);
    memcpy(cov + 4 * 7, "\0\0\0\xff", 4);
    char path[4096], err[256];
    tu_join(path, sizeof path, dir, "a.png");
    assert_int_equal(lux_png_write_rgba8(path, a, W, H, 0, err, sizeof err), 0);
    tu_join(path, sizeof path, dir, "b.png");
    assert_int_equal(lux_png_write_rgba8(path, b, W, H, 0, err, sizeof err), 0);
    tu_join(path, sizeof path, dir, "cov.png");
    assert_int_equal(lux_png_write_rgba8(path, cov, W, H, 0, err, sizeof err), 0);
    tu_join(path, sizeof path, dir, "small.png");
    assert_int_equal(lux_png_write_rgba8(path, a, W - 1, H, W * 4, err, sizeof err), 0);
    tu_join(path, sizeof path, dir, "short.png");
    assert_int_equal(lux_png_write_rgba8(path, a, W, H - 1, 0, err, sizeof err), 0);
    /* a flat grey and the same with one interior pixel 9 levels off: no edge excuses that */
    uint8_t flat[NPIX * 4];
    for (int i = 0; i < NPIX; i++) memcpy(flat + 4 * i, "\x60\x60\x60\xff", 4);
    tu_join(path, sizeof path, dir, "flat.png");
    assert_int_equal(lux_png_write_rgba8(path, flat, W, H, 0, err, sizeof err), 0);
    flat[4 * (W + 1) + 1] = 0x69;
    tu_join(path, sizeof path, dir, "flat9.png");
    assert_int_equal(lux_png_write_rgba8(path, flat, W, H, 0, err, sizeof err), 0);
}

static void test_compare_files(void **state)
{
    const char *dir = *state;
    write_fixtures(dir);
    char a[4096], b[4096], small[4096], missing[4096], err[512];
    tu_join(a, sizeof a, dir, "a.png");
    tu_join(b, sizeof b, dir, "b.png");
    tu_join(small, sizeof small, dir, "small.png");
    tu_join(missing, sizeof missing, dir, "missing.png");

    lux_imgdiff_result r;
    uint8_t *heat = NULL;
    assert_int_equal(lux_imgdiff_compare_files(a, b, NULL, &heat, &r, err, sizeof err), 0);
    assert_int_equal(r.width, W);
    assert_int_equal(r.height, H);
    assert_int_equal(r.max_diff, 3);
    assert_int_equal(r.within1, NPIX - 1);
    assert_non_null(heat);
    uint8_t want[4] = {0, 0, 0, 255};
    lux_imgdiff_heat_color(3, 0, want);
    assert_memory_equal(heat + 4 * 5, want, 4);
    free(heat);

    assert_int_equal(lux_imgdiff_compare_files(a, small, NULL, &heat, &r, err, sizeof err), -1);
    assert_null(heat);
    if (!strstr(err, "different sizes") || !strstr(err, "4x4") || !strstr(err, "3x4"))
        fail_msg("size mismatch message: '%s'", err);
    char shorter[4096];
    tu_join(shorter, sizeof shorter, dir, "short.png");
    assert_int_equal(lux_imgdiff_compare_files(a, shorter, NULL, NULL, &r, err, sizeof err), -1);
    assert_non_null(strstr(err, "different sizes"));
    assert_int_equal(lux_imgdiff_compare_files(shorter, a, NULL, NULL, &r, err, sizeof err), -1);
    assert_int_equal(lux_imgdiff_compare_files(missing, a, NULL, NULL, &r, err, sizeof err), -1);
    assert_non_null(strstr(err, missing));
    assert_int_equal(lux_imgdiff_compare_files(a, missing, NULL, NULL, &r, err, sizeof err), -1);
    assert_non_null(strstr(err, missing));
}

/* Run a shell command, stdout and stderr to files in dir; its exit status. */
static int run(const char *dir, const char *cmd, char *out, size_t out_size)
{
    char full[16384], log[4096];
    tu_join(log, sizeof log, dir, "out.txt");
    snprintf(full, sizeof full, "%s >'%s' 2>&1", cmd, log);
    int status = system(full);
    assert_true(status != -1 && WIFEXITED(status));
    uint8_t *data;
    size_t size;
    assert_int_equal(tu_read_file(log, &data, &size), 0);
    snprintf(out, out_size, "%.*s", (int)size, (const char *)data);
    free(data);
    return WEXITSTATUS(status);
}

static void expect_run(const char *dir, int want_status, const char *want_text, const char *fmt,
                       ...)
{
    char cmd[8192], out[8192];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    int status = run(dir, cmd, out, sizeof out);
    if (status != want_status || (want_text && !strstr(out, want_text)))
        fail_msg("%s\nexit %d (want %d), output:\n%s\n(want it to contain '%s')", cmd, status,
                 want_status, out, want_text ? want_text : "");
}

static void test_imgdiff_tool(void **state)
{
    const char *tool = getenv("LUX_IMGDIFF");
    if (!tool) {
        print_message("LUX_IMGDIFF not set: `make test-imgdiff` sets it\n");
        skip();
    }
    const char *d = *state;
    write_fixtures(d);
    expect_run(d, 0, "identical: 100.0000\n", "%s %s/a.png %s/a.png", tool, d, d);
    expect_run(d, 0, "psnr: inf\n", "%s %s/a.png %s/a.png", tool, d, d);
    expect_run(d, 0, "max_diff: 3\n", "%s %s/a.png %s/b.png", tool, d, d);
    expect_run(d, 0, "within1: 93.7500\n", "%s %s/a.png %s/b.png", tool, d, d);
    expect_run(d, 0, "\"max_diff\": 3,", "%s %s/a.png %s/b.png --json", tool, d, d);
    expect_run(d, 0, "coverage_mismatch: 1\n", "%s %s/a.png %s/cov.png", tool, d, d);
    expect_run(d, 0, "coverage_mismatch: 0\n", "%s %s/a.png %s/cov.png --background 1,2,3",
               tool, d, d);

    /* thresholds: exit 1 when missed, 0 when met */
    expect_run(d, 1, "max_diff 3 is over", "%s %s/a.png %s/b.png --max-diff 2", tool, d, d);
    expect_run(d, 0, NULL, "%s %s/a.png %s/b.png --max-diff 3", tool, d, d);
    expect_run(d, 1, "within1", "%s %s/a.png %s/b.png --min-within1 100", tool, d, d);
    expect_run(d, 0, NULL, "%s %s/a.png %s/b.png --min-within1 93.75", tool, d, d);
    expect_run(d, 1, "coverage", "%s %s/a.png %s/cov.png --max-coverage-pct 6", tool, d, d);
    expect_run(d, 0, NULL, "%s %s/a.png %s/cov.png --max-coverage-pct 6.25", tool, d, d);
    /* the fixed pipeline's threshold: a 3-level change inside steep gradients is an edge
     * difference (met with 0), a 9-level one in a flat area is not */
    expect_run(d, 0, NULL, "%s %s/a.png %s/b.png --max-diff-interior 0", tool, d, d);
    expect_run(d, 0, "max_diff_interior: 9\n", "%s %s/flat.png %s/flat9.png", tool, d, d);
    expect_run(d, 1, "max_diff_interior 9 is over", "%s %s/flat.png %s/flat9.png --max-diff-interior 4", tool, d, d);
    expect_run(d, 0, NULL, "%s %s/flat.png %s/flat9.png --max-diff-interior 9", tool, d, d);

    /* errors: exit 2 with one clear line */
    expect_run(d, 2, "different sizes", "%s %s/a.png %s/small.png", tool, d, d);
    expect_run(d, 2, "No such file", "%s %s/a.png %s/missing.png", tool, d, d);
    expect_run(d, 2, "unknown option", "%s %s/a.png %s/b.png --bogus 1", tool, d, d);
    expect_run(d, 2, "--background", "%s %s/a.png %s/b.png --background 1,2", tool, d, d);
    expect_run(d, 2, "--max-diff", "%s %s/a.png %s/b.png --max-diff", tool, d, d);
    expect_run(d, 2, "usage", "%s %s/a.png", tool, d);
    expect_run(d, 2, "cannot create", "%s %s/a.png %s/b.png --heatmap %s/no/dir/h.png", tool, d,
               d, d);

    /* the heatmap shows the difference and the coverage mismatch */
    expect_run(d, 0, NULL, "%s %s/a.png %s/cov.png --heatmap %s/heat.png", tool, d, d, d);
    char path[4096], err[256];
    tu_join(path, sizeof path, d, "heat.png");
    uint8_t *heat;
    int w, h;
    assert_int_equal(lux_png_read_rgba8(path, &heat, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, W);
    assert_int_equal(h, H);
    for (int i = 0; i < NPIX; i++)
        if (memcmp(heat + 4 * i, i == 7 ? "\xff\0\xff\xff" : "\0\0\0\xff", 4) != 0)
            fail_msg("heatmap pixel %d: %d,%d,%d,%d", i, heat[4 * i], heat[4 * i + 1],
                     heat[4 * i + 2], heat[4 * i + 3]);
    free(heat);
}

static void test_contact_tool(void **state)
{
    const char *tool = getenv("LUX_CONTACT"), *imgdiff = getenv("LUX_IMGDIFF");
    if (!tool || !imgdiff) {
        print_message("LUX_CONTACT or LUX_IMGDIFF not set: `make test-imgdiff` sets them\n");
        skip();
    }
    const char *d = *state;
    write_fixtures(d);
    expect_run(d, 0, NULL, "%s %s/a.png %s/b.png --heatmap %s/h.png", imgdiff, d, d, d);
    expect_run(d, 0, NULL, "%s %s/sheet.png --label 'Scene 1: a vs b' %s/a.png %s/b.png %s/h.png "
               "--label 'two' %s/a.png %s/cov.png", tool, d, d, d, d, d, d);

    char path[4096], err[256];
    tu_join(path, sizeof path, d, "sheet.png");
    uint8_t *sheet;
    int w, h;
    assert_int_equal(lux_png_read_rgba8(path, &sheet, &w, &h, err, sizeof err), 0);
    assert_true(w >= 3 * W + 4 * 8);
    assert_true(h >= 2 * H + 3 * 8 + 2 * 7);

    /* image a appears, whole, in the left column of both rows; the label is drawn in light grey
       above the first; the second row got a computed heatmap with a magenta pixel */
    uint8_t a[NPIX * 4];
    make_image(a);
    int found_a = 0, label_px = 0, magenta = 0;
    for (int y = 0; y + H <= h; y++) {
        int match = 1;
        for (int r = 0; r < H && match; r++)
            match = !memcmp(sheet + ((size_t)(y + r) * (size_t)w + 8) * 4, a + r * W * 4, W * 4);
        found_a += match;
    }
    for (int i = 0; i < w * h; i++) {
        label_px += !memcmp(sheet + 4 * i, "\xf0\xf0\xf0\xff", 4);
        magenta += !memcmp(sheet + 4 * i, "\xff\0\xff\xff", 4);
    }
    free(sheet);
    assert_int_equal(found_a, 2);
    assert_true(label_px > 50);
    assert_int_equal(magenta, 1);

    /* errors: exit 2, no sheet written */
    expect_run(d, 2, "no images", "%s %s/bad.png --label x", tool, d);
    expect_run(d, 2, "missing.png", "%s %s/bad.png --label x %s/missing.png", tool, d, d);
    expect_run(d, 2, "before the first --label", "%s %s/bad.png %s/a.png", tool, d, d);
    expect_run(d, 2, "usage", "%s", tool);
    tu_join(path, sizeof path, d, "bad.png");
    assert_int_equal(access(path, F_OK), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_identical),
        cmocka_unit_test(test_one_pixel_off_by_3),
        cmocka_unit_test(test_psnr_known_values),
        cmocka_unit_test(test_coverage_mismatch),
        cmocka_unit_test(test_heatmap),
        cmocka_unit_test(test_print_format),
        cmocka_unit_test(test_edges_and_interior),
        cmocka_unit_test(test_thin_error_in_flat_area),
        cmocka_unit_test(test_parse_rgb),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test_setup_teardown(test_compare_files, setup_dir, teardown_dir),
        cmocka_unit_test_setup_teardown(test_imgdiff_tool, setup_dir, teardown_dir),
        cmocka_unit_test_setup_teardown(test_contact_tool, setup_dir, teardown_dir),
    };
    return cmocka_run_group_tests_name("imgdiff", tests, NULL, NULL);
}
