/* Lesson: the notes' three kinds of material, made from one base colour (lux_color_presetf):
 *
 *   matte    high diffuse colour, low specular: no highlight
 *   plastic  diffuse colour with a white specular: a white highlight
 *   metal    low diffuse, high specular of the base colour: "colour is determined by specular for
 *            metals, diffuse for other materials"
 *
 * One white light (diffuse and specular 1), global ambient 0.2, as the notes' hints advise.
 */
#include "lesson.h"
#include "lux/color.h"
#include "shapes/lux_shapes.h"

static const float BASE[3] = {0.90f, 0.50f, 0.15f};

static int sphere(lesson_image *img, lux_preset kind, int x)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, MAT_PANEL, MAT_PANEL, LUX_NUMERIC_DEFAULT);
    const float key[4] = {-1.0f, 1.0f, 1.0f, 0.0f};
    lux_material_presetf m;
    lux_shape_sink sink;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lesson_camera(ctx, 30.0f, 0, 0, 5, 0, 0, 0);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lesson_ambient(ctx, 0.2f);
    lesson_light(ctx, 0, key, 1.0f, 1.0f, 1.0f, 1.0f);
    if (lux_color_presetf(kind, BASE, &m) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    lux_color_apply_presetf(ctx, LUX_FRONT_AND_BACK, &m);
    if (lux_shape_sphere(&sink, 1.0f, 64, 32) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    return lesson_panel_end(&p, img, x, 0);
}

static int render(lesson_image *img)
{
    if (sphere(img, LUX_PRESET_MATTE, 0) != 0 || sphere(img, LUX_PRESET_PLASTIC, MAT_PANEL) != 0 ||
        sphere(img, LUX_PRESET_METAL, 2 * MAT_PANEL) != 0)
        return -1;
    lesson_caption(img, 0, MAT_PANEL, MAT_PANEL, "MATTE: NO HIGHLIGHT");
    lesson_caption(img, MAT_PANEL, MAT_PANEL, MAT_PANEL, "PLASTIC: WHITE HIGHLIGHT");
    lesson_caption(img, 2 * MAT_PANEL, MAT_PANEL, MAT_PANEL, "METAL: COLOURED HIGHLIGHT");
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "materials", "matte, plastic and metal from one base colour",
                       3 * MAT_PANEL, MAT_PANEL + LESSON_CAPTION_H, render);
}
