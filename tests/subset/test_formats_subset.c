/* A core built with -DLUX_FORMATS=0x08 (RGB565 only, as a firmware for one display builds it,
 * <lux/lux.h>): lux_init refuses every other format with LUX_ERR_UNSUPPORTED and RGB565 draws. */
#include <stdarg.h>
#include <setjmp.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include <lux/lux.h>

#if LUX_FORMATS != 0x08
#error "build this test with -DLUX_FORMATS=0x08"
#endif

static union { uint64_t a; unsigned char b[LUX_CONTEXT_SIZE_MAX]; } mem;
static uint32_t color[16 * 16], depth[16 * 16];

static lux_status open_fmt(lux_context **ctx, lux_format f)
{
    lux_desc d;
    memset(&d, 0, sizeof d);
    d.width = d.height = 16;
    d.format = f;
    d.color = color;
    d.depth = depth;
    return lux_init(ctx, mem.b, sizeof mem.b, &d);
}

static void test_only_rgb565(void **state)
{
    (void)state;
    static const lux_format others[] = {LUX_RGBA8888, LUX_RGB888, LUX_RGB565BE, LUX_RGB332, LUX_GRAY8, LUX_MONO1};
    lux_context *ctx = NULL;
    for (size_t i = 0; i < sizeof others / sizeof others[0]; i++)
        assert_int_equal(open_fmt(&ctx, others[i]), LUX_ERR_UNSUPPORTED);
    assert_int_equal(open_fmt(&ctx, LUX_FORMAT_DEFAULT), LUX_ERR_UNSUPPORTED); /* the default is RGBA8888 */
    assert_int_equal(open_fmt(&ctx, LUX_RGB565), LUX_OK);
    memset(color, 0, sizeof color);
    lux_color4f(ctx, 1, 1, 1, 1);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex3f(ctx, -1, -1, 0);
    lux_vertex3f(ctx, 3, -1, 0);
    lux_vertex3f(ctx, -1, 3, 0);
    lux_end(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    const uint16_t *px = (const uint16_t *)(const void *)color;
    for (int i = 0; i < 16 * 16; i++)
        if (px[i] != 0xFFFFu) fail_msg("pixel %d is 0x%04x, white 0xffff expected", i, px[i]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_only_rgb565)};
    return cmocka_run_group_tests_name("formats subset (LUX_FORMATS=0x08)", tests, NULL, NULL);
}
