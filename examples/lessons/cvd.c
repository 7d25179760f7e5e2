/* Lesson: colour blindness, "present to some degree in 8% of males". The same lit scene as seen
 * with normal colour vision and simulated for the three dichromacies (lux_color_cvd_rgba8:
 * Machado, Oliveira and Fernandes 2009, applied in linear light): protanopia (no red cones),
 * deuteranopia (no green cones: the notes' example) and tritanopia (no blue cones).
 *
 * The red and the green sphere, easy to tell apart with normal vision, become nearly the same
 * olive for protanopes and deuteranopes; tritanopes confuse blue with green instead.
 */
#include <stdlib.h>

#include "lesson.h"
#include "lux/color.h"
#include "shapes/lux_shapes.h"

static const float COLOURS[4][3] = {
    {0.80f, 0.22f, 0.12f}, /* red, top left */
    {0.38f, 0.58f, 0.12f}, /* green, top right */
    {0.15f, 0.30f, 0.85f}, /* blue, bottom left */
    {0.90f, 0.80f, 0.15f}, /* yellow, bottom right */
};

static int render(lesson_image *img)
{
    static const char *const NAMES[4] = {"NORMAL", "PROTANOPIA", "DEUTERANOPIA", "TRITANOPIA"};
    static const lux_cvd TYPES[3] = {LUX_CVD_PROTANOPIA, LUX_CVD_DEUTERANOPIA, LUX_CVD_TRITANOPIA};
    const float key[4] = {-1.0f, 1.0f, 1.5f, 0.0f};
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, CVD_PANEL, CVD_PANEL, LUX_NUMERIC_DEFAULT);
    lesson_panel view;
    lux_shape_sink sink;
    uint8_t *sim;
    int i;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_orthof(ctx, -1.1f, 1.1f, -1.1f, 1.1f, -3, 3);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lesson_ambient(ctx, 0.2f);
    lesson_light(ctx, 0, key, 1.0f, 1.0f, 1.0f, 0.6f);
    for (i = 0; i < 4; i++) {
        lesson_material(ctx, COLOURS[i][0], COLOURS[i][1], COLOURS[i][2], 0.6f, 32.0f);
        lux_push_matrix(ctx);
        lux_translatef(ctx, i % 2 ? 0.5f : -0.5f, i < 2 ? 0.5f : -0.5f, 0.0f);
        if (lux_shape_sphere(&sink, 0.45f, 48, 24) != 0) {
            lesson_panel_free(&p);
            return -1;
        }
        lux_pop_matrix(ctx);
    }
    if (lesson_panel_finish(&p) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    if (lesson_panel_blit(&p, img, 0, 0) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    /* The simulations go into a copy of the panel whose colour buffer is `sim`. */
    sim = malloc((size_t)CVD_PANEL * CVD_PANEL * 4);
    view = p;
    view.color = sim;
    for (i = 0; sim && i < 3; i++) {
        if (lux_color_cvd_rgba8(TYPES[i], 1.0f, (const uint8_t *)p.color, 0, sim, 0, CVD_PANEL,
                                CVD_PANEL) != 0 ||
            lesson_panel_blit(&view, img, (i + 1) * CVD_PANEL, 0) != 0)
            break;
    }
    free(sim);
    lesson_panel_free(&p);
    if (i < 3)
        return -1;
    for (i = 0; i < 4; i++)
        lesson_caption(img, i * CVD_PANEL, CVD_PANEL, CVD_PANEL, NAMES[i]);
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "cvd",
                       "one lit scene, normal and with three colour deficiencies",
                       4 * CVD_PANEL, CVD_PANEL + LESSON_CAPTION_H, render);
}
