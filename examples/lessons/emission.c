/* Lesson: emission is light from the object itself (e_m in the lighting equation), "typically used
 * to represent internally lit objects". It does not light anything else: lighting is local, each
 * vertex sees only the light sources, and "if calculations are LOCAL the light from internally lit
 * objects does not light up the scene. This is what OpenGL does."
 *
 * Left: a glowing sphere (emission 1, 0.8, 0.3) beside a white matte sphere and a floor lit only by
 * a dim light. Right: the same without the emission. Apart from the glowing sphere itself, the two
 * pictures are identical to the last bit: its neighbour stays as dark as before.
 */
#include "lesson.h"
#include "shapes/lux_shapes.h"

static int scene(lesson_image *img, int glow, int x)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, EMIT_PW, EMIT_PH, LUX_NUMERIC_DEFAULT);
    const float dim[4] = {0.3f, 1.0f, 0.6f, 0.0f};
    const float emission[4] = {1.0f, 0.8f, 0.3f, 1.0f};
    lux_shape_sink sink;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lesson_camera(ctx, 36.0f, 0.0f, 1.2f, 6.0f, 0.0f, -0.2f, 0.0f);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lesson_ambient(ctx, 0.08f);
    lesson_light(ctx, 0, dim, 0.25f, 0.25f, 0.28f, 0.0f);

    lesson_material(ctx, 0.8f, 0.8f, 0.8f, 0.0f, 0.0f);
    lux_push_matrix(ctx);
    lux_translatef(ctx, 0.0f, -0.8f, 0.0f);
    lux_rotatef(ctx, -90.0f, 1.0f, 0.0f, 0.0f);
    lesson_grid(ctx, -4, -3, 4, 6, 32, 36, NULL, NULL);
    lux_pop_matrix(ctx);

    /* the white matte neighbour, right */
    lux_push_matrix(ctx);
    lux_translatef(ctx, 0.85f, -0.1f, 0.0f);
    if (lux_shape_sphere(&sink, 0.7f, 48, 24) != 0)
        goto fail;
    lux_pop_matrix(ctx);

    /* the lamp, left: dark material, bright emission */
    lesson_material(ctx, 0.1f, 0.1f, 0.1f, 0.0f, 0.0f);
    if (glow)
        lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, emission);
    lux_push_matrix(ctx);
    lux_translatef(ctx, -0.85f, -0.1f, 0.0f);
    if (lux_shape_sphere(&sink, 0.7f, 48, 24) != 0)
        goto fail;
    lux_pop_matrix(ctx);
    return lesson_panel_end(&p, img, x, 0);
fail:
    lesson_panel_free(&p);
    return -1;
}

static int render(lesson_image *img)
{
    if (scene(img, 1, 0) != 0 || scene(img, 0, EMIT_PW) != 0)
        return -1;
    lesson_caption(img, 0, EMIT_PH, EMIT_PW, "EMISSION ON: THE NEIGHBOUR STAYS DARK");
    lesson_caption(img, EMIT_PW, EMIT_PH, EMIT_PW, "EMISSION OFF");
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "emission",
                       "an emissive sphere that does not light its neighbour",
                       2 * EMIT_PW, EMIT_PH + LESSON_CAPTION_H, render);
}
