/* Lesson: flat, Gouraud and Phong shading on the same low-polygon sphere (12 slices, 8 stacks).
 *
 * Both are lit per vertex with the sphere's true normals (radially out). Flat shading
 * (lux_shade_model LUX_FLAT) paints each triangle in one colour, its last vertex's, so the facets
 * show; Gouraud shading (LUX_SMOOTH, GL's default) interpolates the vertex colours across each
 * triangle (Henri Gouraud, 1971), so the sphere looks round although its outline stays polygonal.
 * Phong shading (LUX_PHONG, lux's extension: Bui Tuong Phong, 1973) interpolates the normals
 * instead and evaluates the lighting equation at every pixel, so the highlight is round and sits
 * where the true surface would put it, not only where a vertex happens to be.
 */
#include "lesson.h"
#include "shapes/lux_shapes.h"

static int sphere(lesson_image *img, lux_enum model, int x)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, FLAT_PANEL, FLAT_PANEL, LUX_NUMERIC_DEFAULT);
    const float key[4] = {-1.0f, 1.2f, 1.0f, 0.0f};
    lux_shape_sink sink;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lesson_camera(ctx, 30.0f, 0, 0, 5, 0, 0, 0);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lux_shade_model(ctx, model);
    lesson_ambient(ctx, 0.2f);
    lesson_light(ctx, 0, key, 1.0f, 1.0f, 1.0f, 1.0f);
    lesson_material(ctx, 0.25f, 0.55f, 0.9f, 0.6f, 24.0f);
    lux_rotatef(ctx, -70.0f, 1.0f, 0.0f, 0.0f); /* the poles tilted away: stacks and slices show */
    if (lux_shape_sphere(&sink, 1.0f, 12, 8) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    return lesson_panel_end(&p, img, x, 0);
}

static int render(lesson_image *img)
{
    if (sphere(img, LUX_FLAT, 0) != 0 || sphere(img, LUX_SMOOTH, FLAT_PANEL) != 0 ||
        sphere(img, LUX_PHONG, 2 * FLAT_PANEL) != 0)
        return -1;
    lesson_caption(img, 0, FLAT_PANEL, FLAT_PANEL, "FLAT: ONE COLOUR A FACET");
    lesson_caption(img, FLAT_PANEL, FLAT_PANEL, FLAT_PANEL, "GOURAUD: COLOURS INTERPOLATED");
    lesson_caption(img, 2 * FLAT_PANEL, FLAT_PANEL, FLAT_PANEL, "PHONG: LIT AT EVERY PIXEL");
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "flat_gouraud",
                       "flat, Gouraud and Phong shading of a low-polygon sphere",
                       3 * FLAT_PANEL, FLAT_PANEL + LESSON_CAPTION_H, render);
}
