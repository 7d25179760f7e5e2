/* Colour buffer formats (issue 6): each format's bit pattern for known colours, cleared and drawn,
 * worked out here by hand from the layouts in <lux/lux.h>; lux_format_to_rgba8 expansion; ordered
 * dithering keeps the average of a flat area. On a float and on a fixed-point context.
 *
 * The colours are chosen so that every reasonable quantisation agrees: 0.25 and 0.75 give 8-bit
 * 64 and 191 (round(c * 255)), and round(c * (2^n - 1)) equals the 8-bit value's top n bits for
 * n = 5, 6, 3 and 2: 0.25 -> 8/31, 16/63, 2/7, 1/3; 0.75 -> 23/31, 47/63, 5/7, 2/3. */
#include "util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define FW 12 /* 12 pixels: MONO1 rows are 2 bytes, the second one partly used */
#define FH 4

typedef struct known {
    const char *name;
    double r, g, b;
    unsigned char rgba[4];
    unsigned short rgb565;
    unsigned char rgb332, gray, mono;
} known;

/* luma = round(0.299 R + 0.587 G + 0.114 B) on 8-bit values:
 *   (64, 191, 255): 19.14 + 112.12 + 29.07 = 160.32 -> 160, mono 1
 *   (191, 64, 0):   57.11 + 37.57 = 94.68 -> 95, mono 0
 *   red 76.245 -> 76, green 149.685 -> 150, blue 29.07 -> 29 */
static const known colours[] = {
    /* name      r     g     b       R     G     B     A     565     332   grey mono */
    {"red", 1, 0, 0, {255, 0, 0, 255}, 0xF800, 0xE0, 76, 0},
    {"green", 0, 1, 0, {0, 255, 0, 255}, 0x07E0, 0x1C, 150, 1},
    {"blue", 0, 0, 1, {0, 0, 255, 255}, 0x001F, 0x03, 29, 0},
    {"white", 1, 1, 1, {255, 255, 255, 255}, 0xFFFF, 0xFF, 255, 1},
    {"black", 0, 0, 0, {0, 0, 0, 255}, 0x0000, 0x00, 0, 0},
    /* R 8 (01000), G 47 (101111), B 31: 0x4000 | 0x05E0 | 0x001F; 332: 010 101 11 */
    {"(0.25,0.75,1)", 0.25, 0.75, 1, {64, 191, 255, 255}, 0x45FF, 0x57, 160, 1},
    /* R 23 (10111), G 16 (010000), B 0: 0xB800 | 0x0200; 332: 101 010 00 */
    {"(0.75,0.25,0)", 0.75, 0.25, 0, {191, 64, 0, 255}, 0xBA00, 0xA8, 95, 0},
};

static const lux_format formats[] = {LUX_RGBA8888, LUX_RGB888, LUX_RGB565, LUX_RGB565BE,
                                     LUX_RGB332, LUX_GRAY8, LUX_MONO1};

static int bpp_bits(lux_format f)
{
    switch (f) {
    case LUX_RGBA8888: return 32;
    case LUX_RGB888: return 24;
    case LUX_RGB565:
    case LUX_RGB565BE: return 16;
    case LUX_RGB332:
    case LUX_GRAY8: return 8;
    case LUX_MONO1: return 1;
    default: return 0;
    }
}

/* The expected bytes of one pixel (for MONO1, the bit in the lowest bit of out[0]). */
static int expected_bytes(lux_format f, const known *k, unsigned char out[4])
{
    switch (f) {
    case LUX_RGBA8888: memcpy(out, k->rgba, 4); return 4;
    case LUX_RGB888: memcpy(out, k->rgba, 3); return 3;
    case LUX_RGB565: {
        uint16_t v = k->rgb565;
        memcpy(out, &v, 2); /* native byte order */
        return 2;
    }
    case LUX_RGB565BE:
        out[0] = (unsigned char)(k->rgb565 >> 8);
        out[1] = (unsigned char)(k->rgb565 & 0xFF);
        return 2;
    case LUX_RGB332: out[0] = k->rgb332; return 1;
    case LUX_GRAY8: out[0] = k->gray; return 1;
    case LUX_MONO1: out[0] = k->mono; return 0;
    default: return -1;
    }
}

/* Pixel (x, y), y from the bottom (GL window coordinates), of a w x h buffer of format f. */
static int pixel_matches(const unsigned char *buf, lux_format f, int w, int h, int x, int y, const known *k,
                         char *desc, size_t desc_size)
{
    unsigned char e[4];
    int n = expected_bytes(f, k, e), row = h - 1 - y, i;
    size_t stride = lux_format_row_bytes(f, w);
    const unsigned char *r = buf + (size_t)row * stride;
    if (n == 0) {
        int bit = (r[x / 8] >> (7 - x % 8)) & 1;
        snprintf(desc, desc_size, "bit %d (expected %d)", bit, e[0]);
        return bit == e[0];
    }
    snprintf(desc, desc_size, "bytes");
    for (i = 0; i < n; i++) {
        size_t len = strlen(desc);
        snprintf(desc + len, desc_size - len, " %02X", r[(size_t)x * (size_t)n + (size_t)i]);
    }
    {
        size_t len = strlen(desc);
        snprintf(desc + len, desc_size - len, " (expected");
        for (i = 0; i < n; i++) {
            len = strlen(desc);
            snprintf(desc + len, desc_size - len, " %02X", e[i]);
        }
        len = strlen(desc);
        snprintf(desc + len, desc_size - len, ")");
    }
    return memcmp(r + (size_t)x * (size_t)n, e, (size_t)n) == 0;
}

static void test_format_sizes(void **state)
{
    size_t i;
    (void)state;
    for (i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        lux_format f = formats[i];
        assert_int_equal(lux_format_bits(f), bpp_bits(f));
        assert_non_null(lux_format_name(f));
        assert_int_equal(lux_format_row_bytes(f, 12), f == LUX_MONO1 ? 2 : (size_t)(12 * bpp_bits(f) / 8));
        assert_int_equal(lux_format_row_bytes(f, 13), f == LUX_MONO1 ? 2 : (size_t)(13 * bpp_bits(f) / 8));
        assert_int_equal(lux_format_row_bytes(f, 17), f == LUX_MONO1 ? 3 : (size_t)(17 * bpp_bits(f) / 8));
    }
    assert_string_equal(lux_format_name(LUX_RGBA8888), "rgba8888");
    assert_string_equal(lux_format_name(LUX_RGB565), "rgb565");
    assert_null(lux_format_name(LUX_FORMAT_COUNT));
    assert_int_equal(lux_format_bits(LUX_FORMAT_COUNT), 0);
    for (i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        size_t j;
        for (j = 0; j < i; j++)
            assert_string_not_equal(lux_format_name(formats[i]), lux_format_name(formats[j]));
    }
}

static lux_context *open_format(lux_format f)
{
    lux_context *ctx = tu_open_fmt(&tu_fb0, FW, FH, f, tu_numeric);
    tu_window_coords(ctx, FW, FH);
    return ctx;
}

static void test_clear_patterns(void **state)
{
    size_t fi, ci;
    (void)state;
    for (fi = 0; fi < sizeof formats / sizeof formats[0]; fi++)
        for (ci = 0; ci < sizeof colours / sizeof colours[0]; ci++) {
            const known *k = &colours[ci];
            lux_context *ctx = open_format(formats[fi]);
            int x, y;
            lux_clear_color(ctx, (float)k->r, (float)k->g, (float)k->b, 1);
            lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
            lux_finish(ctx);
            assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
            for (y = 0; y < FH; y++)
                for (x = 0; x < FW; x++) {
                    char d[96];
                    if (!pixel_matches(tu_fb0.color.bytes, formats[fi], FW, FH, x, y, k, d, sizeof d))
                        fail_msg("clear %s in %s: pixel (%d,%d) %s [%s]", k->name, lux_format_name(formats[fi]), x, y,
                                 d, tu_numeric_label());
                }
        }
}

static void test_draw_patterns(void **state)
{
    size_t fi, ci;
    (void)state;
    for (fi = 0; fi < sizeof formats / sizeof formats[0]; fi++)
        for (ci = 0; ci < sizeof colours / sizeof colours[0]; ci++) {
            const known *k = &colours[ci], *bg = &colours[ci == 4 ? 3 : 4]; /* black, or white behind black */
            lux_context *ctx = open_format(formats[fi]);
            int x, y;
            lux_clear_color(ctx, (float)bg->r, (float)bg->g, (float)bg->b, 1);
            lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
            /* a quad on columns 1..2 and 9, top two rows (window y 2..3); lighting off */
            lux_color4f(ctx, (float)k->r, (float)k->g, (float)k->b, 1);
            lux_begin(ctx, LUX_QUADS);
            lux_vertex2f(ctx, 1, 2);
            lux_vertex2f(ctx, 3, 2);
            lux_vertex2f(ctx, 3, 4);
            lux_vertex2f(ctx, 1, 4);
            lux_vertex2f(ctx, 9, 2);
            lux_vertex2f(ctx, 10, 2);
            lux_vertex2f(ctx, 10, 4);
            lux_vertex2f(ctx, 9, 4);
            lux_end(ctx);
            lux_finish(ctx);
            assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
            for (y = 0; y < FH; y++)
                for (x = 0; x < FW; x++) {
                    int in = y >= 2 && (x == 1 || x == 2 || x == 9);
                    char d[96];
                    if (!pixel_matches(tu_fb0.color.bytes, formats[fi], FW, FH, x, y, in ? k : bg, d, sizeof d))
                        fail_msg("draw %s on %s in %s: pixel (%d,%d) (%s) %s [%s]", k->name, bg->name,
                                 lux_format_name(formats[fi]), x, y, in ? "inside" : "outside", d,
                                 tu_numeric_label());
                }
        }
}

/* Memory layout details that the per-pixel check above cannot see. */
static void test_layout_details(void **state)
{
    lux_context *ctx;
    (void)state;
    /* RGB565BE: red is the bytes F8 00; RGB565 holds it in native order */
    ctx = open_format(LUX_RGB565BE);
    lux_clear_color(ctx, 1, 0, 0, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
    lux_finish(ctx);
    assert_int_equal(tu_fb0.color.bytes[0], 0xF8);
    assert_int_equal(tu_fb0.color.bytes[1], 0x00);
    ctx = open_format(LUX_RGB565);
    lux_clear_color(ctx, 1, 0, 0, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
    lux_finish(ctx);
    {
        uint16_t v;
        memcpy(&v, tu_fb0.color.bytes, 2);
        assert_int_equal(v, 0xF800);
    }
    /* MONO1: white quad on columns 0..2 and 9 of the top row: byte 0 = 1110 0000, byte 1 = 0100 .... */
    ctx = open_format(LUX_MONO1);
    lux_clear_color(ctx, 0, 0, 0, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
    lux_color4f(ctx, 1, 1, 1, 1);
    lux_begin(ctx, LUX_QUADS);
    lux_vertex2f(ctx, 0, 3);
    lux_vertex2f(ctx, 3, 3);
    lux_vertex2f(ctx, 3, 4);
    lux_vertex2f(ctx, 0, 4);
    lux_vertex2f(ctx, 9, 3);
    lux_vertex2f(ctx, 10, 3);
    lux_vertex2f(ctx, 10, 4);
    lux_vertex2f(ctx, 9, 4);
    lux_end(ctx);
    lux_finish(ctx);
    assert_int_equal(tu_fb0.color.bytes[0], 0xE0);
    assert_int_equal(tu_fb0.color.bytes[1] & 0xF0, 0x40);
    assert_int_equal(tu_fb0.color.bytes[2], 0x00); /* second row (window y = 2) untouched */
    /* RGBA8888 alpha: the clear colour's alpha, rounded */
    ctx = open_format(LUX_RGBA8888);
    lux_clear_color(ctx, 0.25f, 0.75f, 1, 0.25f);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
    lux_finish(ctx);
    assert_int_equal(tu_fb0.color.bytes[0], 64);
    assert_int_equal(tu_fb0.color.bytes[1], 191);
    assert_int_equal(tu_fb0.color.bytes[2], 255);
    assert_int_equal(tu_fb0.color.bytes[3], 64);
    /* an explicit stride leaves the padding alone */
    {
        static unsigned char buf[FH * 20];
        static union {
            uint64_t a;
            unsigned char b[LUX_CONTEXT_SIZE_MAX];
        } mem;
        static uint32_t depth[FW * FH];
        lux_desc d;
        int r, i;
        memset(buf, 0xAB, sizeof buf);
        memset(&d, 0, sizeof d);
        d.width = FW;
        d.height = FH;
        d.numeric = tu_numeric;
        d.format = LUX_RGB332;
        d.color = buf;
        d.color_stride = 20;
        d.depth = depth;
        assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
        lux_clear_color(ctx, 0, 1, 0, 1);
        lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
        lux_finish(ctx);
        for (r = 0; r < FH; r++)
            for (i = 0; i < 20; i++)
                assert_int_equal(buf[r * 20 + i], i < FW ? 0x1C : 0xAB);
    }
}

static void expect_rgba(const char *what, const uint8_t *got, int r, int g, int b, int a)
{
    if (got[0] != r || got[1] != g || got[2] != b || got[3] != a)
        fail_msg("lux_format_to_rgba8 %s: (%d,%d,%d,%d), expected (%d,%d,%d,%d)", what, got[0], got[1], got[2], got[3], r,
                 g, b, a);
}

static void test_to_rgba8(void **state)
{
    uint8_t dst[2][8 * 4 + 4];
    (void)state;
    memset(dst, 0, sizeof dst);
    {
        /* RGB565, native: 5-bit v -> (v << 3) | (v >> 2), 6-bit v -> (v << 2) | (v >> 4) */
        const uint16_t src[2][4] = {{0xF800, 0x07E0, 0x001F, 0x45FF}, {0x8410, 0xBA00, 0x0000, 0xFFFF}};
        lux_format_to_rgba8(LUX_RGB565, src, (int)sizeof src[0], 4, 2, dst[0], (int)sizeof dst[0]);
        expect_rgba("565 red", dst[0], 255, 0, 0, 255);
        expect_rgba("565 green", dst[0] + 4, 0, 255, 0, 255);
        expect_rgba("565 blue", dst[0] + 8, 0, 0, 255, 255);
        expect_rgba("565 0x45FF: R 8 -> 66, G 47 -> 190", dst[0] + 12, 66, 190, 255, 255);
        expect_rgba("565 0x8410: R 16 -> 132, G 32 -> 130, B 16 -> 132", dst[1], 132, 130, 132, 255);
        expect_rgba("565 0xBA00: R 23 -> 189, G 16 -> 65", dst[1] + 4, 189, 65, 0, 255);
        expect_rgba("565 black", dst[1] + 8, 0, 0, 0, 255);
        expect_rgba("565 white", dst[1] + 12, 255, 255, 255, 255);
    }
    {
        const uint8_t src[2][6] = {{0xF8, 0x00, 0x45, 0xFF, 0x00, 0x1F}, {0x84, 0x10, 0x07, 0xE0, 0xFF, 0xFF}};
        lux_format_to_rgba8(LUX_RGB565BE, src, 6, 3, 2, dst[0], (int)sizeof dst[0]);
        expect_rgba("565BE F8 00", dst[0], 255, 0, 0, 255);
        expect_rgba("565BE 45 FF", dst[0] + 4, 66, 190, 255, 255);
        expect_rgba("565BE 00 1F", dst[0] + 8, 0, 0, 255, 255);
        expect_rgba("565BE 84 10", dst[1], 132, 130, 132, 255);
        expect_rgba("565BE 07 E0", dst[1] + 4, 0, 255, 0, 255);
    }
    {
        /* RGB332: 3-bit v -> (v << 5) | (v << 2) | (v >> 1); 2-bit v -> v * 0x55 */
        const uint8_t src[1][5] = {{0xE0, 0x57, 0xA8, 0x1C, 0x02}};
        lux_format_to_rgba8(LUX_RGB332, src, 5, 5, 1, dst[0], (int)sizeof dst[0]);
        expect_rgba("332 0xE0", dst[0], 255, 0, 0, 255);
        expect_rgba("332 0x57: R 2 -> 73, G 5 -> 182, B 3 -> 255", dst[0] + 4, 73, 182, 255, 255);
        expect_rgba("332 0xA8: R 5 -> 182, G 2 -> 73", dst[0] + 8, 182, 73, 0, 255);
        expect_rgba("332 0x1C", dst[0] + 12, 0, 255, 0, 255);
        expect_rgba("332 0x02: B 2 -> 170", dst[0] + 16, 0, 0, 170, 255);
    }
    {
        const uint8_t src[2][3] = {{0, 77, 255}, {128, 1, 254}};
        lux_format_to_rgba8(LUX_GRAY8, src, 3, 3, 2, dst[0], (int)sizeof dst[0]);
        expect_rgba("gray 0", dst[0], 0, 0, 0, 255);
        expect_rgba("gray 77", dst[0] + 4, 77, 77, 77, 255);
        expect_rgba("gray 255", dst[0] + 8, 255, 255, 255, 255);
        expect_rgba("gray 254 (second row)", dst[1] + 8, 254, 254, 254, 255);
    }
    {
        /* MONO1, most significant bit leftmost: 1010 0001 1... */
        const uint8_t src[1][2] = {{0xA1, 0x80}};
        static const int bits[9] = {1, 0, 1, 0, 0, 0, 0, 1, 1};
        int i;
        lux_format_to_rgba8(LUX_MONO1, src, 2, 9, 1, dst[0], (int)sizeof dst[0]);
        for (i = 0; i < 9; i++) { /* the ninth is the second byte's first */
            char what[32];
            int v = bits[i] ? 255 : 0;
            snprintf(what, sizeof what, "mono bit %d", i);
            expect_rgba(what, dst[0] + 4 * i, v, v, v, 255);
        }
    }
    {
        const uint8_t src[1][6] = {{1, 2, 3, 4, 5, 6}};
        const uint8_t src4[1][8] = {{1, 2, 3, 4, 5, 6, 7, 8}};
        lux_format_to_rgba8(LUX_RGB888, src, 6, 2, 1, dst[0], (int)sizeof dst[0]);
        expect_rgba("rgb888", dst[0], 1, 2, 3, 255);
        expect_rgba("rgb888", dst[0] + 4, 4, 5, 6, 255);
        lux_format_to_rgba8(LUX_RGBA8888, src4, 8, 2, 1, dst[0], (int)sizeof dst[0]);
        expect_rgba("rgba8888 keeps alpha", dst[0], 1, 2, 3, 4);
        expect_rgba("rgba8888 keeps alpha", dst[0] + 4, 5, 6, 7, 8);
    }
}

/* Every format's drawn pixels expand back to (nearly) the colour drawn. */
static void test_round_trip(void **state)
{
    size_t fi, ci;
    (void)state;
    for (fi = 0; fi < sizeof formats / sizeof formats[0]; fi++)
        for (ci = 0; ci < sizeof colours / sizeof colours[0]; ci++) {
            const known *k = &colours[ci];
            lux_context *ctx = open_format(formats[fi]);
            uint8_t out[FW * FH * 4];
            int e[3], i;
            lux_clear_color(ctx, (float)k->r, (float)k->g, (float)k->b, 1);
            lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
            lux_finish(ctx);
            lux_format_to_rgba8(formats[fi], tu_fb0.color.bytes, (int)lux_format_row_bytes(formats[fi], FW), FW, FH,
                                out, FW * 4);
            switch (formats[fi]) {
            case LUX_RGB565:
            case LUX_RGB565BE:
                e[0] = ((k->rgb565 >> 11) << 3) | ((k->rgb565 >> 11) >> 2);
                e[1] = (((k->rgb565 >> 5) & 63) << 2) | (((k->rgb565 >> 5) & 63) >> 4);
                e[2] = ((k->rgb565 & 31) << 3) | ((k->rgb565 & 31) >> 2);
                break;
            case LUX_RGB332: {
                int r3 = k->rgb332 >> 5, g3 = (k->rgb332 >> 2) & 7, b2 = k->rgb332 & 3;
                e[0] = (r3 << 5) | (r3 << 2) | (r3 >> 1);
                e[1] = (g3 << 5) | (g3 << 2) | (g3 >> 1);
                e[2] = b2 * 0x55;
                break;
            }
            case LUX_GRAY8: e[0] = e[1] = e[2] = k->gray; break;
            case LUX_MONO1: e[0] = e[1] = e[2] = k->mono ? 255 : 0; break;
            default: e[0] = k->rgba[0], e[1] = k->rgba[1], e[2] = k->rgba[2]; break;
            }
            for (i = 0; i < FW * FH; i++)
                if (out[4 * i] != e[0] || out[4 * i + 1] != e[1] || out[4 * i + 2] != e[2] || out[4 * i + 3] != 255)
                    fail_msg("%s round trip of %s: pixel %d expands to (%d,%d,%d,%d), expected (%d,%d,%d,255) [%s]",
                             lux_format_name(formats[fi]), k->name, i, out[4 * i], out[4 * i + 1], out[4 * i + 2],
                             out[4 * i + 3], e[0], e[1], e[2], tu_numeric_label());
        }
}

/* ---- dithering ---------------------------------------------------------------------------- */

#define DW 32
#define DH 32

/* Channel levels of pixel i in a DW x DH buffer. */
static void levels(lux_format f, const unsigned char *buf, int i, int lv[3])
{
    if (f == LUX_RGB565 || f == LUX_RGB565BE) {
        uint16_t v;
        if (f == LUX_RGB565)
            memcpy(&v, buf + 2 * i, 2);
        else
            v = (uint16_t)((buf[2 * i] << 8) | buf[2 * i + 1]);
        lv[0] = v >> 11, lv[1] = (v >> 5) & 63, lv[2] = v & 31;
    } else if (f == LUX_RGB332) {
        lv[0] = buf[i] >> 5, lv[1] = (buf[i] >> 2) & 7, lv[2] = buf[i] & 3;
    } else { /* MONO1: the bit, in every channel */
        int row = i / DW, x = i % DW;
        lv[0] = lv[1] = lv[2] = (buf[row * (DW / 8) + x / 8] >> (7 - x % 8)) & 1;
    }
}

static void dither_case(lux_format f, const int maxlv[3], const double target[3], double tol, int dither)
{
    lux_context *ctx = tu_open_fmt(&tu_fb0, DW, DH, f, tu_numeric);
    double sum[3] = {0, 0, 0}, c[3];
    int i, k, distinct = 0, first[3];
    tu_window_coords(ctx, DW, DH);
    if (dither)
        lux_enable(ctx, LUX_DITHER);
    for (k = 0; k < 3; k++)
        c[k] = target[k] / maxlv[k];
    if (f == LUX_MONO1)
        c[0] = c[1] = c[2] = target[0]; /* a grey: luma = the grey */
    lux_color4f(ctx, (float)c[0], (float)c[1], (float)c[2], 1);
    lux_begin(ctx, LUX_QUADS);
    lux_vertex2f(ctx, 0, 0);
    lux_vertex2f(ctx, DW, 0);
    lux_vertex2f(ctx, DW, DH);
    lux_vertex2f(ctx, 0, DH);
    lux_end(ctx);
    lux_finish(ctx);
    for (i = 0; i < DW * DH; i++) {
        int lv[3];
        levels(f, tu_fb0.color.bytes, i, lv);
        for (k = 0; k < 3; k++) {
            sum[k] += lv[k];
            if (i == 0)
                first[k] = lv[k];
            else if (lv[k] != first[k])
                distinct = 1;
        }
    }
    for (k = 0; k < 3; k++) {
        double mean = sum[k] / (DW * DH), want = f == LUX_MONO1 ? target[0] : target[k];
        if (dither && !(fabs(mean - want) <= tol))
            fail_msg("dithered %s, channel %d: mean level %.4f, target %.4f, tolerance %.4f [%s]", lux_format_name(f), k,
                     mean, want, tol, tu_numeric_label());
    }
    if (dither && !distinct)
        fail_msg("dithered %s: a colour between levels gives one flat value [%s]", lux_format_name(f), tu_numeric_label());
    if (!dither && distinct)
        fail_msg("undithered %s: a flat colour gives different values [%s]", lux_format_name(f), tu_numeric_label());
}

static void test_dithering(void **state)
{
    static const int m565[3] = {31, 63, 31}, m332[3] = {7, 7, 3}, m1[3] = {1, 1, 1};
    /* targets between levels (in levels of each channel) */
    static const double t565[3] = {10.5, 40.5, 20.25}, t332[3] = {3.5, 5.25, 1.5}, tgrey[3] = {0.3, 0.3, 0.3};
    int dither;
    (void)state;
    assert_false(lux_is_enabled(tu_open(&tu_fb0, 8, 8), LUX_DITHER));
    for (dither = 0; dither < 2; dither++) {
        /* within 0.1 level of the target (issue 6 asks for half a level; an undithered colour is
         * 0.25 or 0.5 level off these targets, so the mean alone catches a dither that does not
         * spread the levels) */
        dither_case(LUX_RGB565, m565, t565, 0.1, dither);
        dither_case(LUX_RGB565BE, m565, t565, 0.1, dither);
        dither_case(LUX_RGB332, m332, t332, 0.1, dither);
        /* MONO1: a 0.3 grey: the share of set bits within 1/16 (an ordered 4x4 matrix or larger) */
        dither_case(LUX_MONO1, m1, tgrey, 1.0 / 16, dither);
    }
}

/* A clear dithers as a triangle does (GL: dithering applies to glClear): with LUX_DITHER on, a
 * clear gives the very bytes of a quad over the whole frame in the same colour (colours of whole
 * 8-bit levels, between the format's levels); with it off, one flat value. Widths not a multiple
 * of the dither's 4 pixels. */
static void test_dithered_clear(void **state)
{
    static const lux_format fmts[] = {LUX_RGB565, LUX_RGB565BE, LUX_RGB332, LUX_MONO1};
    static const int widths[] = {DW, 13, 5};
    (void)state;
    for (size_t f = 0; f < sizeof fmts / sizeof fmts[0]; f++)
        for (size_t wi = 0; wi < sizeof widths / sizeof widths[0]; wi++)
            for (int dither = 0; dither < 2; dither++) {
                int w = widths[wi], h = 11;
                float c[3] = {87 / 255.0f, 161 / 255.0f, 210 / 255.0f};
                if (fmts[f] == LUX_MONO1) c[0] = c[1] = c[2] = 77 / 255.0f;
                lux_context *a = tu_open_fmt(&tu_fb0, w, h, fmts[f], tu_numeric);
                lux_context *b = tu_open_fmt(&tu_fb1, w, h, fmts[f], tu_numeric);
                tu_window_coords(b, w, h);
                if (dither) {
                    lux_enable(a, LUX_DITHER);
                    lux_enable(b, LUX_DITHER);
                }
                lux_clear_color(a, c[0], c[1], c[2], 1);
                lux_clear(a, LUX_COLOR_BUFFER_BIT);
                lux_color4f(b, c[0], c[1], c[2], 1);
                lux_begin(b, LUX_QUADS);
                lux_vertex2f(b, 0, 0);
                lux_vertex2f(b, (float)w, 0);
                lux_vertex2f(b, (float)w, (float)h);
                lux_vertex2f(b, 0, (float)h);
                lux_end(b);
                lux_finish(a);
                lux_finish(b);
                size_t row = lux_format_row_bytes(fmts[f], w);
                for (int y = 0; y < h; y++)
                    if (memcmp(tu_fb0.color.bytes + (size_t)y * row, tu_fb1.color.bytes + (size_t)y * row, row) != 0)
                        fail_msg("%s %dx%d, dither %s: the clear's row %d differs from the quad's [%s]",
                                 lux_format_name(fmts[f]), w, h, dither ? "on" : "off", y, tu_numeric_label());
                /* and the pattern is not flat when dithered (the quad's dithering: test_dithering) */
                int distinct = 0, bits = lux_format_bits(fmts[f]);
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++) {
                        const unsigned char *p = tu_fb0.color.bytes + (size_t)y * row, *q = tu_fb0.color.bytes;
                        if (bits == 1) distinct |= ((p[x / 8] >> (7 - x % 8)) & 1) != ((q[0] >> 7) & 1);
                        else distinct |= memcmp(p + (size_t)x * (size_t)(bits / 8), q, (size_t)(bits / 8)) != 0;
                    }
                if (dither != distinct)
                    fail_msg("%s %dx%d: dither %s but the clear is %s [%s]", lux_format_name(fmts[f]), w, h,
                             dither ? "on" : "off", distinct ? "patterned" : "flat", tu_numeric_label());
            }
}

#define T(f) cmocka_unit_test(f)
static const struct CMUnitTest tests[] = {
    T(test_format_sizes),
    T(test_clear_patterns),
    T(test_draw_patterns),
    T(test_layout_details),
    T(test_to_rgba8),
    T(test_round_trip),
    T(test_dithering),
    T(test_dithered_clear),
};

int main(void)
{
    int failed = 0;
    tu_set_numeric(LUX_FLOAT);
    failed += cmocka_run_group_tests_name("formats (float context)", tests, NULL, NULL);
    tu_set_numeric(LUX_FIXED);
    failed += cmocka_run_group_tests_name("formats (fixed context)", tests, NULL, NULL);
    return failed ? 1 : 0;
}
