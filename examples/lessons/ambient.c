/* Lesson: ambient light, "the net result of multiple reflections". One white light of intensity 1
 * (the notes: "diffuse light should always be present, intensity 1") and a global ambient of 0.1,
 * 0.2 and 0.3, the notes' hint range. The side the light does not reach is lit by the ambient term
 * alone, a_m * a_s: 0.8 * 0.1, 0.8 * 0.2 and 0.8 * 0.3 of full scale.
 *
 * An orthographic view, so that the test knows where the sphere's far side is.
 */
#include <stdio.h>

#include "lesson.h"
#include "shapes/lux_shapes.h"

static int sphere(lesson_image *img, float ambient, int x)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, AMB_PANEL, AMB_PANEL, LUX_NUMERIC_DEFAULT);
    const float key[4] = {-1.0f, 1.0f, 0.5f, 0.0f};
    lux_shape_sink sink;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_orthof(ctx, -AMB_VIEW, AMB_VIEW, -AMB_VIEW, AMB_VIEW, -3, 3);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lesson_ambient(ctx, ambient);
    lesson_light(ctx, 0, key, 1.0f, 1.0f, 1.0f, 0.0f);
    lesson_material(ctx, AMB_MATERIAL, AMB_MATERIAL, AMB_MATERIAL, 0.0f, 0.0f);
    if (lux_shape_sphere(&sink, 1.0f, 64, 32) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    return lesson_panel_end(&p, img, x, 0);
}

static int render(lesson_image *img)
{
    static const float AMBIENT[3] = {0.1f, 0.2f, 0.3f};
    char s[64];
    int i;
    for (i = 0; i < 3; i++) {
        if (sphere(img, AMBIENT[i], i * AMB_PANEL) != 0)
            return -1;
        snprintf(s, sizeof s, "GLOBAL AMBIENT %.1f", (double)AMBIENT[i]);
        lesson_caption(img, i * AMB_PANEL, AMB_PANEL, AMB_PANEL, s);
    }
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "ambient", "global ambient 0.1, 0.2, 0.3 and one white light",
                       3 * AMB_PANEL, AMB_PANEL + LESSON_CAPTION_H, render);
}
