/* Lesson: "color perception is relative". Two squares of the same grey paper, lit by the same
 * white light, one on dark paper and one on light paper: the pixels of the two squares are
 * identical, yet the one on the dark surround looks lighter (simultaneous contrast).
 */
#include "lesson.h"

static int scene(lesson_image *img, float surround, int x)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, REL_PW, REL_PH, LUX_NUMERIC_DEFAULT);
    const float front[4] = {0.0f, 0.0f, 1.0f, 0.0f};
    const float a = (float)REL_PW / (float)REL_PH;
    if (!ctx)
        return -1;
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_orthof(ctx, -a, a, -1, 1, -1, 1);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_enable(ctx, LUX_LIGHTING);
    lesson_ambient(ctx, 0.0f);
    lesson_light(ctx, 0, front, 1.0f, 1.0f, 1.0f, 0.0f);
    lux_depth_func(ctx, LUX_LEQUAL); /* the square, drawn second in the same plane, wins */
    lesson_material(ctx, surround, surround, surround, 0.0f, 0.0f);
    lesson_grid(ctx, -a, -1, a, 1, 1, 1, NULL, NULL);
    lesson_material(ctx, 0.5f, 0.5f, 0.5f, 0.0f, 0.0f);
    lesson_grid(ctx, -0.35f, -0.35f, 0.35f, 0.35f, 1, 1, NULL, NULL);
    return lesson_panel_end(&p, img, x, 0);
}

static int render(lesson_image *img)
{
    if (scene(img, 0.08f, 0) != 0 || scene(img, 0.92f, REL_PW) != 0)
        return -1;
    lesson_caption(img, 0, REL_PH, REL_PW, "GREY 0.5 ON DARK PAPER");
    lesson_caption(img, REL_PW, REL_PH, REL_PW, "THE SAME GREY ON LIGHT PAPER");
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "relative", "the same grey on dark and on light paper",
                       2 * REL_PW, REL_PH + LESSON_CAPTION_H, render);
}
