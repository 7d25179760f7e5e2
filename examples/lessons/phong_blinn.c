/* Lesson: Phong's (r.v)^s highlight (Bui Tuong Phong, 1973; lux_enable(ctx, LUX_PHONG_SPECULAR))
 * next to Blinn's (n.h)^s (Jim Blinn, 1978; GL's and lux's default), with the same shininess 24.
 *
 * On the sphere the half-angle highlight is wider: the angle between n and h is half the angle
 * between r and v. On the floor, seen at a grazing angle with a local viewer, Blinn-Phong's
 * highlight stretches towards the viewer while Phong's stays round.
 */
#include "lesson.h"
#include "shapes/lux_shapes.h"

static int scene(lesson_image *img, int phong, int x)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, PHONG_PW, PHONG_PH, LUX_NUMERIC_DEFAULT);
    const float lamp[4] = {0.0f, 1.2f, -5.0f, 1.0f}; /* low, behind the scene */
    const float key[4] = {-1.0f, 1.0f, 1.0f, 0.0f};
    lux_shape_sink sink;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lesson_camera(ctx, 40.0f, 0.0f, 1.3f, 5.0f, 0.0f, -0.6f, 0.0f);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
    if (phong)
        lux_enable(ctx, LUX_PHONG_SPECULAR);
    lesson_ambient(ctx, 0.15f);
    lesson_light(ctx, 0, lamp, 0.7f, 0.7f, 0.7f, 1.0f / 0.7f);
    lesson_light(ctx, 1, key, 0.5f, 0.5f, 0.5f, 2.0f);

    /* the floor: y = -1, x in -5..5, z in -8..4, finely tessellated */
    lesson_material(ctx, 0.35f, 0.3f, 0.3f, 1.0f, 24.0f);
    lux_push_matrix(ctx);
    lux_translatef(ctx, 0.0f, -1.0f, 0.0f);
    lux_rotatef(ctx, -90.0f, 1.0f, 0.0f, 0.0f);
    lesson_grid(ctx, -5, -4, 5, 8, 100, 120, NULL, NULL);
    lux_pop_matrix(ctx);

    lesson_material(ctx, 0.2f, 0.35f, 0.8f, 1.0f, 24.0f);
    lux_push_matrix(ctx);
    lux_translatef(ctx, -1.05f, -0.4f, 0.4f);
    if (lux_shape_sphere(&sink, 0.6f, 64, 32) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    lux_pop_matrix(ctx);
    return lesson_panel_end(&p, img, x, 0);
}

static int render(lesson_image *img)
{
    if (scene(img, 1, 0) != 0 || scene(img, 0, PHONG_PW) != 0)
        return -1;
    lesson_caption(img, 0, PHONG_PH, PHONG_PW, "PHONG (R.V)^24");
    lesson_caption(img, PHONG_PW, PHONG_PH, PHONG_PW, "BLINN-PHONG (N.H)^24");
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "phong_blinn", "Phong and Blinn-Phong highlights side by side",
                       2 * PHONG_PW, PHONG_PH + LESSON_CAPTION_H, render);
}
