/* Lesson: one scene through lux's two pipelines. The same calls on a float context (LUX_FLOAT) and
 * on a fixed-point one (LUX_FIXED: S15.16 arithmetic all the way, as on a microcontroller without
 * a floating-point unit), and their difference, per channel, magnified 16 times.
 *
 * The scene: a red plastic sphere and a gold metal torus (lux_color_presetf) lit by a white point
 * light and a blue-grey directional fill, with global ambient 0.15.
 */
#include <stdlib.h>
#include <string.h>

#include "lesson.h"
#include "lux/color.h"
#include "shapes/lux_shapes.h"

#define MAGNIFY 16

static void material(lux_context *ctx, lux_preset kind, float r, float g, float b)
{
    const float base[3] = {r, g, b};
    lux_material_presetf m;
    if (lux_color_presetf(kind, base, &m) == 0)
        lux_color_apply_presetf(ctx, LUX_FRONT_AND_BACK, &m);
}

static int scene(lesson_panel *p, lux_numeric numeric)
{
    lux_context *ctx = lesson_panel_begin(p, FIXED_PANEL, FIXED_PANEL, numeric);
    const float key[4] = {-3.0f, 4.0f, 5.0f, 1.0f};
    const float fill[4] = {3.0f, 0.5f, 2.0f, 0.0f};
    lux_shape_sink sink;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lesson_camera(ctx, 34.0f, 0.0f, 1.5f, 6.0f, 0.0f, 0.0f, 0.0f);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lesson_ambient(ctx, 0.15f);
    lesson_light(ctx, 0, key, 1.0f, 1.0f, 1.0f, 1.0f);
    lesson_light(ctx, 1, fill, 0.25f, 0.3f, 0.45f, 0.0f);

    material(ctx, LUX_PRESET_PLASTIC, 0.8f, 0.1f, 0.08f);
    lux_push_matrix(ctx);
    lux_translatef(ctx, -0.7f, 0.3f, 0.0f);
    if (lux_shape_sphere(&sink, 0.8f, 48, 24) != 0)
        goto fail;
    lux_pop_matrix(ctx);

    material(ctx, LUX_PRESET_METAL, 1.0f, 0.78f, 0.3f);
    lux_push_matrix(ctx);
    lux_translatef(ctx, 0.8f, -0.5f, 0.5f);
    lux_rotatef(ctx, -60.0f, 1.0f, 0.0f, 0.0f);
    if (lux_shape_torus(&sink, 0.22f, 0.6f, 24, 48) != 0)
        goto fail;
    lux_pop_matrix(ctx);
    return lesson_panel_finish(p);
fail:
    return -1;
}

static int render(lesson_image *img)
{
    lesson_panel f, x;
    int rc = -1;
    memset(&f, 0, sizeof f);
    memset(&x, 0, sizeof x);
    if (scene(&f, LUX_FLOAT) == 0 && scene(&x, LUX_FIXED) == 0) {
        uint8_t *a = (uint8_t *)f.color, *b = (uint8_t *)x.color;
        size_t i, n = (size_t)FIXED_PANEL * FIXED_PANEL * 4;
        rc = lesson_panel_blit(&f, img, 0, 0) | lesson_panel_blit(&x, img, FIXED_PANEL, 0);
        /* the difference, into the float panel's buffer (already copied) */
        for (i = 0; i < n; i++) {
            int d = (int)a[i] - (int)b[i];
            d = (d < 0 ? -d : d) * MAGNIFY;
            a[i] = (uint8_t)((i % 4 == 3) ? 255 : (d > 255 ? 255 : d));
        }
        rc |= lesson_panel_blit(&f, img, 2 * FIXED_PANEL, 0);
    }
    lesson_panel_free(&f);
    lesson_panel_free(&x);
    lesson_caption(img, 0, FIXED_PANEL, FIXED_PANEL, "FLOAT");
    lesson_caption(img, FIXED_PANEL, FIXED_PANEL, FIXED_PANEL, "FIXED POINT (S15.16)");
    lesson_caption(img, 2 * FIXED_PANEL, FIXED_PANEL, FIXED_PANEL, "DIFFERENCE X 16");
    return rc;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "fixed_float",
                       "one scene in the float and fixed-point pipelines",
                       3 * FIXED_PANEL, FIXED_PANEL + LESSON_CAPTION_H, render);
}
