/* Tests of lux_png (include/lux/png.h): round trips that catch flips, transpositions and R/B swaps,
 * every lux_format, reading the PNG types other writers make, bad arguments and bad files, and
 * atomic writing (a failed write leaves the old file and no temporary file). */
#define _POSIX_C_SOURCE 200809L /* setrlimit, umask, stat */

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <png.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "lux/png.h"
#include "png_testutil.h"

/* An image whose every channel tells where it is: R from x, G from y, B and A from both, no two
 * channels alike, W != H. A vertical or horizontal flip, a transposition or a channel swap all
 * change some pixel. */
#define IMG_W 7
#define IMG_H 5
static uint8_t test_channel(int x, int y, int c)
{
    switch (c) {
    case 0: return (uint8_t)(10 + 35 * x);
    case 1: return (uint8_t)(20 + 45 * y);
    case 2: return (uint8_t)(250 - 9 * x - 31 * y);
    default: return (uint8_t)(255 - 3 * x * y - x);
    }
}

static int setup(void **state)
{
    char *dir = tu_make_dir("test_png");
    if (!dir)
        return -1;
    *state = dir;
    return 0;
}

static int teardown(void **state)
{
    const char *dir = *state;
    int leftovers = tu_count_tmp(dir);
    tu_remove_dir(dir);
    free(*state);
    if (leftovers != 0) {
        print_error("%d temporary file(s) left in %s\n", leftovers, dir);
        return -1;
    }
    return 0;
}

/* Width, height, bit depth and colour type from the IHDR chunk of a PNG file. */
static void read_ihdr(const char *path, uint32_t *w, uint32_t *h, int *depth, int *color_type)
{
    uint8_t *data;
    size_t size;
    assert_int_equal(tu_read_file(path, &data, &size), 0);
    assert_true(size > 33);
    assert_memory_equal(data, "\x89PNG\r\n\x1a\n", 8);
    assert_memory_equal(data + 12, "IHDR", 4);
    *w = (uint32_t)data[16] << 24 | (uint32_t)data[17] << 16 | (uint32_t)data[18] << 8 | data[19];
    *h = (uint32_t)data[20] << 24 | (uint32_t)data[21] << 16 | (uint32_t)data[22] << 8 | data[23];
    *depth = data[24];
    *color_type = data[25];
    free(data);
}

static void test_round_trip_rgba8(void **state)
{
    const char *dir = *state;
    char path[4096];
    tu_join(path, sizeof path, dir, "rgba.png");

    enum { STRIDE = IMG_W * 4 + 12 }; /* padded rows: the stride must be honoured */
    uint8_t src[STRIDE * IMG_H];
    memset(src, 0xEE, sizeof src);
    for (int y = 0; y < IMG_H; y++)
        for (int x = 0; x < IMG_W; x++)
            for (int c = 0; c < 4; c++)
                src[y * STRIDE + x * 4 + c] = test_channel(x, y, c);

    char err[256] = "";
    assert_int_equal(lux_png_write_rgba8(path, src, IMG_W, IMG_H, STRIDE, err, sizeof err), 0);
    uint32_t fw, fh;
    int depth, color_type;
    read_ihdr(path, &fw, &fh, &depth, &color_type);
    assert_int_equal(fw, IMG_W);
    assert_int_equal(fh, IMG_H);
    assert_int_equal(depth, 8);
    assert_int_equal(color_type, PNG_COLOR_TYPE_RGBA);

    uint8_t *back = NULL;
    int w = 0, h = 0;
    assert_int_equal(lux_png_read_rgba8(path, &back, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, IMG_W);
    assert_int_equal(h, IMG_H);
    for (int y = 0; y < IMG_H; y++)
        for (int x = 0; x < IMG_W; x++)
            for (int c = 0; c < 4; c++)
                if (back[(y * IMG_W + x) * 4 + c] != test_channel(x, y, c))
                    fail_msg("pixel (%d,%d) channel %d: read %d, wrote %d", x, y, c,
                             back[(y * IMG_W + x) * 4 + c], test_channel(x, y, c));
    free(back);

    /* stride 0 means packed */
    uint8_t packed[IMG_W * 4 * IMG_H];
    for (int y = 0; y < IMG_H; y++)
        memcpy(packed + y * IMG_W * 4, src + y * STRIDE, IMG_W * 4);
    assert_int_equal(lux_png_write_rgba8(path, packed, IMG_W, IMG_H, 0, err, sizeof err), 0);
    assert_int_equal(lux_png_read_rgba8(path, &back, &w, &h, err, sizeof err), 0);
    assert_memory_equal(back, packed, sizeof packed);
    free(back);
}

/* Known colours in each format, expected independently of lux_format_to_rgba8. */
static void check_known(const char *path, lux_format format, const void *pixels, int width,
                        const uint8_t (*expect)[4], int expect_color_type)
{
    char err[256] = "";
    if (lux_png_write(path, format, pixels, 0, width, 1, err, sizeof err) != 0)
        fail_msg("lux_png_write %s: %s", lux_format_name(format), err);
    uint32_t fw, fh;
    int depth, color_type;
    read_ihdr(path, &fw, &fh, &depth, &color_type);
    assert_int_equal(color_type, expect_color_type);
    assert_int_equal(depth, 8);
    uint8_t *back;
    int w, h;
    assert_int_equal(lux_png_read_rgba8(path, &back, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, width);
    assert_int_equal(h, 1);
    for (int x = 0; x < width; x++)
        if (memcmp(back + 4 * x, expect[x], 4) != 0)
            fail_msg("%s pixel %d: read %d,%d,%d,%d, want %d,%d,%d,%d", lux_format_name(format), x,
                     back[4 * x], back[4 * x + 1], back[4 * x + 2], back[4 * x + 3], expect[x][0],
                     expect[x][1], expect[x][2], expect[x][3]);
    free(back);
}

static void test_formats_known_colours(void **state)
{
    char path[4096];
    tu_join(path, sizeof path, *state, "known.png");
    static const uint8_t rgbw[4][4] = {
        {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};

    const uint8_t rgba[16] = {255, 0, 0, 10, 0, 255, 0, 20, 0, 0, 255, 30, 255, 255, 255, 40};
    const uint8_t rgba_expect[4][4] = {
        {255, 0, 0, 10}, {0, 255, 0, 20}, {0, 0, 255, 30}, {255, 255, 255, 40}};
    check_known(path, LUX_RGBA8888, rgba, 4, rgba_expect, PNG_COLOR_TYPE_RGBA);
    check_known(path, LUX_FORMAT_DEFAULT, rgba, 4, rgba_expect, PNG_COLOR_TYPE_RGBA);

    const uint8_t rgb[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    check_known(path, LUX_RGB888, rgb, 4, rgbw, PNG_COLOR_TYPE_RGB);

    const uint16_t rgb565[4] = {0xF800, 0x07E0, 0x001F, 0xFFFF}; /* native byte order */
    check_known(path, LUX_RGB565, rgb565, 4, rgbw, PNG_COLOR_TYPE_RGB);

    const uint8_t rgb565be[8] = {0xF8, 0x00, 0x07, 0xE0, 0x00, 0x1F, 0xFF, 0xFF};
    check_known(path, LUX_RGB565BE, rgb565be, 4, rgbw, PNG_COLOR_TYPE_RGB);

    const uint8_t rgb332[4] = {0xE0, 0x1C, 0x03, 0xFF};
    check_known(path, LUX_RGB332, rgb332, 4, rgbw, PNG_COLOR_TYPE_RGB);

    const uint8_t gray[4] = {0, 77, 200, 255};
    const uint8_t gray_expect[4][4] = {
        {0, 0, 0, 255}, {77, 77, 77, 255}, {200, 200, 200, 255}, {255, 255, 255, 255}};
    check_known(path, LUX_GRAY8, gray, 4, gray_expect, PNG_COLOR_TYPE_GRAY);

    const uint8_t mono[2] = {0xA5, 0x80}; /* 1010 0101 1: most significant bit leftmost */
    const uint8_t mono_expect[9][4] = {
        {255, 255, 255, 255}, {0, 0, 0, 255}, {255, 255, 255, 255}, {0, 0, 0, 255},
        {0, 0, 0, 255}, {255, 255, 255, 255}, {0, 0, 0, 255}, {255, 255, 255, 255},
        {255, 255, 255, 255}};
    check_known(path, LUX_MONO1, mono, 9, mono_expect, PNG_COLOR_TYPE_GRAY);
}

/* Every format, odd width, padded stride: the PNG holds what lux_format_to_rgba8 says. */
static void test_formats_match_core_conversion(void **state)
{
    char path[4096];
    tu_join(path, sizeof path, *state, "format.png");
    enum { W = 13, H = 3 };
    for (int f = LUX_RGBA8888; f < LUX_FORMAT_COUNT; f++) {
        lux_format format = (lux_format)f;
        int stride = (int)lux_format_row_bytes(format, W) + 3;
        uint8_t buf[(W * 4 + 3) * H];
        for (size_t i = 0; i < sizeof buf; i++)
            buf[i] = (uint8_t)(i * 37 + 11);
        uint8_t expect[W * H * 4];
        lux_format_to_rgba8(format, buf, stride, W, H, expect, W * 4);

        char err[256] = "";
        if (lux_png_write(path, format, buf, stride, W, H, err, sizeof err) != 0)
            fail_msg("lux_png_write %s: %s", lux_format_name(format), err);
        uint8_t *back;
        int w, h;
        assert_int_equal(lux_png_read_rgba8(path, &back, &w, &h, err, sizeof err), 0);
        assert_int_equal(w, W);
        assert_int_equal(h, H);
        for (int i = 0; i < W * H; i++)
            for (int c = 0; c < 4; c++) {
                int want = c < 3 || format == LUX_RGBA8888 ? expect[4 * i + c] : 255;
                if (back[4 * i + c] != want)
                    fail_msg("%s pixel (%d,%d) channel %d: PNG %d, buffer %d",
                             lux_format_name(format), i % W, i / W, c, back[4 * i + c], want);
            }
        free(back);
    }
}

/* Write a PNG with libpng directly, in a colour type lux_png does not write. */
typedef struct raw_png {
    int width, height, depth, color_type, interlace;
    const uint8_t *data;  /* rows as PNG stores them (16-bit samples big-endian) */
    size_t row_bytes;
    const png_color *palette;
    int npalette;
    const uint8_t *trns;
    int ntrns;
    const png_color_16 *trans_color; /* tRNS colour key of a grey or RGB image */
} raw_png;

static int write_raw(const char *path, const raw_png *r)
{
    FILE *fp = fopen(path, "wb");
    if (!fp)
        return -1;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(fp);
        return -1;
    }
    png_init_io(png, fp);
    png_set_IHDR(png, info, (png_uint_32)r->width, (png_uint_32)r->height, r->depth,
                 r->color_type, r->interlace, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (r->palette)
        png_set_PLTE(png, info, r->palette, r->npalette);
    if (r->trns || r->trans_color)
        png_set_tRNS(png, info, r->trns, r->ntrns, r->trans_color);
    png_write_info(png, info);
    png_bytep rows[64];
    for (int y = 0; y < r->height; y++)
        rows[y] = (png_bytep)(uintptr_t)(r->data + (size_t)y * r->row_bytes);
    png_write_image(png, rows);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return fclose(fp) == 0 ? 0 : -1;
}

static void expect_read(const char *path, int width, int height, const uint8_t *expect)
{
    char err[256] = "";
    uint8_t *back;
    int w, h;
    if (lux_png_read_rgba8(path, &back, &w, &h, err, sizeof err) != 0)
        fail_msg("read %s: %s", path, err);
    assert_int_equal(w, width);
    assert_int_equal(h, height);
    for (int i = 0; i < width * height * 4; i++)
        if (back[i] != expect[i])
            fail_msg("%s: pixel (%d,%d) channel %d: read %d, want %d", path, i / 4 % width,
                     i / 4 / width, i % 4, back[i], expect[i]);
    free(back);
}

static void test_read_other_png_types(void **state)
{
    char path[4096];
    tu_join(path, sizeof path, *state, "raw.png");

    /* 1-bit grey, 9 pixels (two bytes a row): 1 -> 255 */
    const uint8_t g1[2] = {0xA5, 0x80};
    raw_png r = {9, 1, 1, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, g1, 2, NULL, 0, NULL, 0, NULL};
    assert_int_equal(write_raw(path, &r), 0);
    uint8_t e1[9 * 4];
    for (int x = 0; x < 9; x++) {
        uint8_t v = (g1[x / 8] >> (7 - x % 8)) & 1 ? 255 : 0;
        e1[4 * x] = e1[4 * x + 1] = e1[4 * x + 2] = v;
        e1[4 * x + 3] = 255;
    }
    expect_read(path, 9, 1, e1);

    /* 8-bit grey with alpha, 2x2 */
    const uint8_t ga[8] = {10, 200, 20, 150, 30, 100, 40, 50};
    raw_png rga = {2, 2, 8, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_INTERLACE_NONE, ga, 4, NULL, 0, NULL, 0,
                   NULL};
    assert_int_equal(write_raw(path, &rga), 0);
    const uint8_t ega[16] = {10, 10, 10, 200, 20, 20, 20, 150, 30, 30, 30, 100, 40, 40, 40, 50};
    expect_read(path, 2, 2, ega);

    /* 4-bit palette with tRNS for the first two entries */
    const png_color pal[3] = {{255, 0, 0}, {0, 128, 0}, {1, 2, 3}};
    const uint8_t trns[2] = {0, 99};
    const uint8_t pix[2] = {0x01, 0x20}; /* indices 0 1 2 0 */
    raw_png rp = {4, 1, 4, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, pix, 2, pal, 3, trns, 2,
                  NULL};
    assert_int_equal(write_raw(path, &rp), 0);
    const uint8_t ep[16] = {255, 0, 0, 0, 0, 128, 0, 99, 1, 2, 3, 255, 255, 0, 0, 0};
    expect_read(path, 4, 1, ep);

    /* 8-bit RGB with a tRNS colour key: that colour becomes transparent */
    const uint8_t keyed[9] = {10, 20, 30, 10, 20, 31, 10, 20, 30};
    const png_color_16 key = {0, 10, 20, 30, 0};
    raw_png rk = {3, 1, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, keyed, 9, NULL, 0, NULL, 0,
                  &key};
    assert_int_equal(write_raw(path, &rk), 0);
    const uint8_t ek[12] = {10, 20, 30, 0, 10, 20, 31, 255, 10, 20, 30, 0};
    expect_read(path, 3, 1, ek);

    /* 16-bit RGB: rounded to 8 bits (0x12FF -> 19, where keeping the high byte would give 18) */
    const uint16_t s16[6] = {0x12FF, 0x8080, 0xFFFF, 0x0000, 0x00FF, 0xFE00};
    uint8_t d16[12];
    uint8_t e16[8];
    for (int i = 0; i < 6; i++) {
        d16[2 * i] = (uint8_t)(s16[i] >> 8);
        d16[2 * i + 1] = (uint8_t)s16[i];
        e16[i + i / 3] = (uint8_t)((s16[i] * 255u + 32767u) / 65535u);
    }
    e16[3] = e16[7] = 255;
    assert_int_equal(e16[0], 19);
    raw_png r16 = {2, 1, 16, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, d16, 12, NULL, 0, NULL, 0,
                   NULL};
    assert_int_equal(write_raw(path, &r16), 0);
    expect_read(path, 2, 1, e16);

    /* Adam7-interlaced RGB, the asymmetric test image */
    uint8_t rgb[IMG_W * IMG_H * 3], ergb[IMG_W * IMG_H * 4];
    for (int y = 0; y < IMG_H; y++)
        for (int x = 0; x < IMG_W; x++)
            for (int c = 0; c < 4; c++) {
                if (c < 3)
                    rgb[(y * IMG_W + x) * 3 + c] = test_channel(x, y, c);
                ergb[(y * IMG_W + x) * 4 + c] = c < 3 ? test_channel(x, y, c) : 255;
            }
    raw_png ri = {IMG_W, IMG_H, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_ADAM7, rgb, IMG_W * 3,
                  NULL, 0, NULL, 0, NULL};
    assert_int_equal(write_raw(path, &ri), 0);
    expect_read(path, IMG_W, IMG_H, ergb);
}

/* CRC-32 of the PNG specification (ISO/IEC 15948 annex D), bit by bit. */
static uint32_t png_crc(const uint8_t *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    while (n--) {
        c ^= *p++;
        for (int k = 0; k < 8; k++)
            c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
}

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24), p[1] = (uint8_t)(v >> 16), p[2] = (uint8_t)(v >> 8), p[3] = (uint8_t)v;
}

/* A PNG signature and an IHDR chunk claiming width x height, then IEND. */
static void write_header_only(const char *path, uint32_t width, uint32_t height)
{
    uint8_t f[8 + 25 + 12] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    put32(f + 8, 13);
    memcpy(f + 12, "IHDR", 4);
    put32(f + 16, width);
    put32(f + 20, height);
    f[24] = 8, f[25] = 6, f[26] = 0, f[27] = 0, f[28] = 0;
    put32(f + 29, png_crc(f + 12, 17));
    put32(f + 33, 0);
    memcpy(f + 37, "IEND", 4);
    put32(f + 41, png_crc(f + 37, 4));
    assert_int_equal(tu_write_file(path, f, sizeof f), 0);
}

static void expect_read_error(const char *path, const char *what)
{
    char err[256] = "";
    uint8_t *back = (uint8_t *)1;
    int w = -1, h = -1;
    assert_int_equal(lux_png_read_rgba8(path, &back, &w, &h, err, sizeof err), -1);
    assert_null(back);
    assert_int_equal(w, 0);
    assert_int_equal(h, 0);
    if (!strstr(err, path) || !strstr(err, what))
        fail_msg("error for %s should name it and say '%s': '%s'", path, what, err);
    assert_null(strchr(err, '\n'));
}

static void test_read_bad_files(void **state)
{
    const char *dir = *state;
    char path[4096];

    tu_join(path, sizeof path, dir, "missing.png");
    expect_read_error(path, "No such file");

    tu_join(path, sizeof path, dir, "text.png");
    assert_int_equal(tu_write_file(path, "hello, not a PNG\n", 17), 0);
    expect_read_error(path, "not a PNG");

    tu_join(path, sizeof path, dir, "empty.png");
    assert_int_equal(tu_write_file(path, "", 0), 0);
    expect_read_error(path, "not a PNG");

    tu_join(path, sizeof path, dir, "huge.png");
    write_header_only(path, 100000, 1);
    expect_read_error(path, "limit");
    write_header_only(path, 0, 5);
    expect_read_error(path, "zero");

    /* a valid file cut in half */
    tu_join(path, sizeof path, dir, "cut.png");
    uint8_t img[32 * 32 * 4];
    for (size_t i = 0; i < sizeof img; i++)
        img[i] = (uint8_t)(i * 7919 >> 3);
    char err[256];
    assert_int_equal(lux_png_write_rgba8(path, img, 32, 32, 0, err, sizeof err), 0);
    uint8_t *data;
    size_t size;
    assert_int_equal(tu_read_file(path, &data, &size), 0);
    assert_int_equal(tu_write_file(path, data, size / 2), 0);
    free(data);
    expect_read_error(path, "truncated");

    tu_join(path, sizeof path, dir, "dir.png");
    assert_int_equal(mkdir(path, 0755), 0);
    expect_read_error(path, ""); /* a directory: an error naming it, whatever the system says */
}

static void expect_arg_error(int r, const char *err, const char *what)
{
    assert_int_equal(r, -1);
    if (!strstr(err, what))
        fail_msg("error should say '%s': '%s'", what, err);
}

static void test_bad_arguments(void **state)
{
    const char *dir = *state;
    char path[4096], err[256];
    tu_join(path, sizeof path, dir, "bad.png");
    uint8_t px[4 * 4 * 4] = {0};

    expect_arg_error(lux_png_write_rgba8(NULL, px, 2, 2, 0, err, sizeof err), err, "path");
    expect_arg_error(lux_png_write_rgba8("", px, 2, 2, 0, err, sizeof err), err, "empty");
    expect_arg_error(lux_png_write_rgba8(path, NULL, 2, 2, 0, err, sizeof err), err, "NULL");
    expect_arg_error(lux_png_write_rgba8(path, px, 0, 2, 0, err, sizeof err), err, "size");
    expect_arg_error(lux_png_write_rgba8(path, px, 2, 0, 0, err, sizeof err), err, "size");
    expect_arg_error(lux_png_write_rgba8(path, px, -3, 2, 0, err, sizeof err), err, "size");
    expect_arg_error(lux_png_write_rgba8(path, px, LUX_PNG_MAX_SIZE + 1, 1, 0, err, sizeof err),
                     err, "size");
    expect_arg_error(lux_png_write_rgba8(path, px, 1, 1 << 30, 0, err, sizeof err), err, "size");
    expect_arg_error(lux_png_write_rgba8(path, px, 2, 2, 7, err, sizeof err), err, "stride");
    expect_arg_error(lux_png_write_rgba8(path, px, 2, 2, -8, err, sizeof err), err, "stride");
    expect_arg_error(lux_png_write(path, LUX_FORMAT_COUNT, px, 0, 2, 2, err, sizeof err), err,
                     "format");
    expect_arg_error(lux_png_write(path, (lux_format)-1, px, 0, 2, 2, err, sizeof err), err,
                     "format");
    expect_arg_error(lux_png_write(path, LUX_RGB565, px, 3, 2, 2, err, sizeof err), err,
                     "stride");
    expect_arg_error(lux_png_write(path, LUX_RGB565, NULL, 0, 2, 2, err, sizeof err), err,
                     "NULL");
    expect_arg_error(lux_png_write(NULL, LUX_RGB565, px, 0, 2, 2, err, sizeof err), err, "path");

    /* err may be NULL; err_size 0 writes nothing */
    assert_int_equal(lux_png_write_rgba8(path, NULL, 2, 2, 0, NULL, 0), -1);
    char sentinel[4] = "abc";
    assert_int_equal(lux_png_write_rgba8(path, px, 0, 0, 0, sentinel, 0), -1);
    assert_string_equal(sentinel, "abc");

    uint8_t *out;
    int w, h;
    expect_arg_error(lux_png_read_rgba8(NULL, &out, &w, &h, err, sizeof err), err, "path");
    expect_arg_error(lux_png_read_rgba8(path, NULL, &w, &h, err, sizeof err), err, "NULL");
    expect_arg_error(lux_png_read_rgba8(path, &out, NULL, &h, err, sizeof err), err, "NULL");
    expect_arg_error(lux_png_read_rgba8(path, &out, &w, NULL, NULL, 0), "", "");

    /* nothing was created */
    assert_int_equal(access(path, F_OK), -1);
}

/* A failed write leaves an existing file as it was and no temporary file. */
static void test_failed_write_keeps_existing(void **state)
{
    const char *dir = *state;
    char path[4096], err[256];
    tu_join(path, sizeof path, dir, "keep.png");
    uint8_t small[2 * 2 * 4] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    assert_int_equal(lux_png_write_rgba8(path, small, 2, 2, 0, err, sizeof err), 0);
    uint8_t *before;
    size_t before_size;
    assert_int_equal(tu_read_file(path, &before, &before_size), 0);

    /* Noise does not compress: the file needs far more than the limit set below. */
    enum { N = 128 };
    uint8_t *noise = malloc(N * N * 4);
    assert_non_null(noise);
    uint32_t x = 12345;
    for (int i = 0; i < N * N * 4; i++) {
        x = x * 1103515245u + 12345u;
        noise[i] = (uint8_t)(x >> 23);
    }

    /* The disk fills up mid-write: the file size limit makes write() fail with EFBIG. */
    struct rlimit old_limit, limit;
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    limit = old_limit;
    limit.rlim_cur = 4096;
    void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &limit), 0);
    err[0] = '\0';
    int r = lux_png_write_rgba8(path, noise, N, N, 0, err, sizeof err);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &old_limit), 0);
    signal(SIGXFSZ, old_handler);
    assert_int_equal(r, -1);
    if (!strstr(err, path) || !strstr(err, "File too large"))
        fail_msg("a write beyond the file size limit should say so: '%s'", err);
    assert_int_equal(tu_count_tmp(dir), 0);

    /* The same through lux_png_write (the converting path). */
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &limit), 0);
    old_handler = signal(SIGXFSZ, SIG_IGN);
    r = lux_png_write(path, LUX_RGB888, noise, 0, N, N, err, sizeof err);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &old_limit), 0);
    signal(SIGXFSZ, old_handler);
    assert_int_equal(r, -1);
    assert_int_equal(tu_count_tmp(dir), 0);

    /* PATH is a directory: the rename fails, the directory stays. */
    char subdir[4096];
    tu_join(subdir, sizeof subdir, dir, "adir");
    assert_int_equal(mkdir(subdir, 0755), 0);
    assert_int_equal(lux_png_write_rgba8(subdir, small, 2, 2, 0, err, sizeof err), -1);
    assert_non_null(strstr(err, "rename"));
    struct stat st;
    assert_int_equal(stat(subdir, &st), 0);
    assert_true(S_ISDIR(st.st_mode));
    assert_int_equal(tu_count_tmp(dir), 0);

    /* The directory does not exist. */
    char missing[4096];
    tu_join(missing, sizeof missing, dir, "no/such/dir.png");
    assert_int_equal(lux_png_write_rgba8(missing, small, 2, 2, 0, err, sizeof err), -1);
    assert_non_null(strstr(err, "No such file"));
    assert_non_null(strstr(err, missing));

    /* A directory we may not write (only meaningful when not root, who may write anywhere). */
    if (geteuid() != 0) {
        char ro[4096], ro_file[4096];
        tu_join(ro, sizeof ro, dir, "readonly");
        assert_int_equal(mkdir(ro, 0755), 0);
        tu_join(ro_file, sizeof ro_file, ro, "x.png");
        assert_int_equal(lux_png_write_rgba8(ro_file, small, 2, 2, 0, err, sizeof err), 0);
        assert_int_equal(chmod(ro, 0555), 0);
        assert_int_equal(lux_png_write_rgba8(ro_file, noise, N, N, 0, err, sizeof err), -1);
        assert_non_null(strstr(err, "Permission denied"));
        assert_int_equal(chmod(ro, 0755), 0);
        assert_int_equal(tu_count_tmp(ro), 0);
    }

    /* After all that, the original is byte for byte what it was. */
    uint8_t *after;
    size_t after_size;
    assert_int_equal(tu_read_file(path, &after, &after_size), 0);
    assert_int_equal(after_size, before_size);
    assert_memory_equal(after, before, before_size);
    free(after);
    free(before);

    /* and a good write still replaces it */
    assert_int_equal(lux_png_write_rgba8(path, noise, N, N, 0, err, sizeof err), 0);
    uint8_t *back;
    int w, h;
    assert_int_equal(lux_png_read_rgba8(path, &back, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, N);
    assert_memory_equal(back, noise, N * N * 4);
    free(back);
    free(noise);
}

/* The new file gets 0666 minus the umask, like any file fopen() creates. */
static void test_permissions_follow_umask(void **state)
{
    char path[4096], err[256];
    tu_join(path, sizeof path, *state, "mode.png");
    uint8_t px[4] = {1, 2, 3, 4};
    mode_t old = umask(022);
    int r1 = lux_png_write_rgba8(path, px, 1, 1, 0, err, sizeof err);
    struct stat st1;
    stat(path, &st1);
    umask(077);
    int r2 = lux_png_write_rgba8(path, px, 1, 1, 0, err, sizeof err);
    struct stat st2;
    stat(path, &st2);
    umask(old);
    assert_int_equal(r1, 0);
    assert_int_equal(r2, 0);
    assert_int_equal(st1.st_mode & 0777, 0644);
    assert_int_equal(st2.st_mode & 0777, 0600);
}

/* An existing output that is no regular file is written to, not replaced: a FIFO (as /dev/null
 * would be; writing through a rename had replaced /dev/null by a file, as root) stays a FIFO and
 * its reader gets the PNG. */
static void test_write_to_fifo(void **state)
{
    char path[4096], err[256];
    tu_join(path, sizeof path, *state, "pipe.png");
    assert_int_equal(mkfifo(path, 0600), 0);
    pid_t child = fork();
    assert_true(child >= 0);
    if (child == 0) {
        /* the reader: opened without waiting for a writer, then up to 10 s for the data (a FIFO
         * replaced by a file never gets any: the test fails instead of hanging), the PNG
         * signature, and everything to the end */
        int fd = open(path, O_RDONLY | O_NONBLOCK);
        if (fd < 0 || fcntl(fd, F_SETFL, 0) != 0) _exit(2);
        struct pollfd pfd = {fd, POLLIN, 0};
        if (poll(&pfd, 1, 10000) != 1) _exit(3);
        unsigned char sig[8], c;
        size_t got = 0;
        ssize_t n;
        while (got < 8 && (n = read(fd, sig + got, 8 - got)) > 0) got += (size_t)n;
        while (read(fd, &c, 1) > 0) {
        }
        _exit(got == 8 && memcmp(sig, "\x89PNG\r\n\x1a\n", 8) == 0 ? 0 : 1);
    }
    uint8_t px[4] = {1, 2, 3, 4};
    int r = lux_png_write_rgba8(path, px, 1, 1, 0, err, sizeof err);
    int status = 0;
    waitpid(child, &status, 0);
    if (r != 0) fail_msg("writing to a FIFO: %s", err);
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    struct stat st;
    assert_int_equal(lstat(path, &st), 0);
    assert_true(S_ISFIFO(st.st_mode));
    assert_int_equal(tu_count_tmp(*state), 0);
}

/* A name as long as a name may be (NAME_MAX) is written: the temporary file has a short name of
 * its own (PATH with a suffix was too long) */
static void test_longest_name(void **state)
{
    char name[512], path[4096], err[256];
    long max = pathconf((const char *)*state, _PC_NAME_MAX);
    if (max <= 8 || max >= (long)sizeof name) max = 255;
    memset(name, 'a', (size_t)max - 4);
    memcpy(name + max - 4, ".png", 5);
    tu_join(path, sizeof path, *state, name);
    uint8_t px[4] = {1, 2, 3, 4};
    if (lux_png_write_rgba8(path, px, 1, 1, 0, err, sizeof err) != 0) fail_msg("a %ld-byte name: %s", max, err);
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    assert_true(S_ISREG(st.st_mode) && st.st_size > 8);
    assert_int_equal(tu_count_tmp(*state), 0);
}

/* A symbolic link is followed: the file it names gets the new PNG and stays where it is, the link
 * stays a link (the link itself was replaced by the file; as root, -o /dev/stdout with stdout
 * redirected to a file replaced /dev/stdout); the temporary file goes in the target's folder. A
 * dangling link is replaced, as before. */
static void test_write_through_symlink(void **state)
{
    char sub[4096], target[4096], link1[4096], link2[4096], dangling[4096], err[256];
    tu_join(sub, sizeof sub, *state, "sub");
    assert_int_equal(mkdir(sub, 0700), 0);
    tu_join(target, sizeof target, sub, "real.png");
    tu_join(link1, sizeof link1, *state, "link.png");
    tu_join(link2, sizeof link2, *state, "link2.png");
    FILE *f = fopen(target, "wb");
    assert_non_null(f);
    fputs("old", f);
    fclose(f);
    assert_int_equal(symlink("sub/real.png", link1), 0);
    assert_int_equal(symlink("link.png", link2), 0); /* a link to a link */
    uint8_t px[4] = {9, 8, 7, 255};
    if (lux_png_write_rgba8(link2, px, 1, 1, 0, err, sizeof err) != 0) fail_msg("through a symlink: %s", err);
    struct stat st;
    assert_int_equal(lstat(link1, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    assert_int_equal(lstat(link2, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    uint8_t *rgba = NULL;
    int w = 0, h = 0;
    if (lux_png_read_rgba8(target, &rgba, &w, &h, err, sizeof err) != 0) fail_msg("the target: %s", err);
    assert_int_equal(w, 1);
    assert_memory_equal(rgba, px, 4);
    free(rgba);
    assert_int_equal(tu_count_tmp(*state), 0);
    assert_int_equal(tu_count_tmp(sub), 0);
    /* dangling: the link becomes the file */
    tu_join(dangling, sizeof dangling, *state, "dangling.png");
    assert_int_equal(symlink("sub/none/x.png", dangling), 0);
    if (lux_png_write_rgba8(dangling, px, 1, 1, 0, err, sizeof err) != 0) fail_msg("a dangling link: %s", err);
    assert_int_equal(lstat(dangling, &st), 0);
    assert_true(S_ISREG(st.st_mode));
    unlink(dangling);
    unlink(link2);
    unlink(link1);
    unlink(target);
    rmdir(sub);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_round_trip_rgba8, setup, teardown),
        cmocka_unit_test_setup_teardown(test_formats_known_colours, setup, teardown),
        cmocka_unit_test_setup_teardown(test_formats_match_core_conversion, setup, teardown),
        cmocka_unit_test_setup_teardown(test_read_other_png_types, setup, teardown),
        cmocka_unit_test_setup_teardown(test_read_bad_files, setup, teardown),
        cmocka_unit_test_setup_teardown(test_bad_arguments, setup, teardown),
        cmocka_unit_test_setup_teardown(test_failed_write_keeps_existing, setup, teardown),
        cmocka_unit_test_setup_teardown(test_permissions_follow_umask, setup, teardown),
        cmocka_unit_test_setup_teardown(test_write_to_fifo, setup, teardown),
        cmocka_unit_test_setup_teardown(test_longest_name, setup, teardown),
        cmocka_unit_test_setup_teardown(test_write_through_symlink, setup, teardown),
    };
    return cmocka_run_group_tests_name("lux_png", tests, NULL, NULL);
}
