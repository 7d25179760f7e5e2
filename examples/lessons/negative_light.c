/* Lesson: light behaves algebraically, so "shadows can be made by subtracting light".
 *
 * Left: a sphere over a floor, lit by one white light: local lighting makes no shadow. Right: the
 * same plus a negative light (diffuse -0.75) at the sphere's centre, a spotlight pointing straight
 * down with a 35 degree cutoff: it subtracts light from the floor under the sphere, a fake shadow.
 * The sphere itself is untouched: its vertices all face away from a light inside it (n.L < 0, so
 * neither diffuse nor specular), and the light's ambient is 0.
 */
#include "lesson.h"
#include "shapes/lux_shapes.h"

static int scene(lesson_image *img, int negative, int x)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, NEG_PW, NEG_PH, LUX_NUMERIC_DEFAULT);
    const float key[4] = {1.5f, 5.0f, 3.0f, 1.0f};
    const float centre[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float down[3] = {0.0f, -1.0f, 0.0f};
    lux_shape_sink sink;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lesson_camera(ctx, 40.0f, 0.0f, 2.2f, 5.0f, 0.0f, -0.5f, 0.0f);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lesson_ambient(ctx, 0.15f);
    lesson_light(ctx, 0, key, 1.0f, 1.0f, 1.0f, 1.0f);
    if (negative) {
        lesson_light(ctx, 1, centre, -0.75f, -0.75f, -0.75f, 0.0f);
        lux_lightfv(ctx, LUX_LIGHT1, LUX_SPOT_DIRECTION, down);
        lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_CUTOFF, 35.0f);
        lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_EXPONENT, 2.0f);
    }

    lesson_material(ctx, 0.75f, 0.72f, 0.6f, 0.0f, 0.0f);
    lux_push_matrix(ctx);
    lux_translatef(ctx, 0.0f, -1.0f, 0.0f);
    lux_rotatef(ctx, -90.0f, 1.0f, 0.0f, 0.0f);
    lesson_grid(ctx, -4, -3, 4, 5, 200, 200, NULL, NULL);
    lux_pop_matrix(ctx);

    lesson_material(ctx, 0.8f, 0.2f, 0.15f, 0.6f, 32.0f);
    if (lux_shape_sphere(&sink, 0.6f, 48, 24) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    return lesson_panel_end(&p, img, x, 0);
}

static int render(lesson_image *img)
{
    if (scene(img, 0, 0) != 0 || scene(img, 1, NEG_PW) != 0)
        return -1;
    lesson_caption(img, 0, NEG_PH, NEG_PW, "ONE WHITE LIGHT: NO SHADOW");
    lesson_caption(img, NEG_PW, NEG_PH, NEG_PW, "+ A NEGATIVE LIGHT: A SHADOW");
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "negative_light", "a negative light that subtracts a shadow",
                       2 * NEG_PW, NEG_PH + LESSON_CAPTION_H, render);
}
