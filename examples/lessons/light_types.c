/* Lesson: local lighting per light type, on a white matte wall (seen straight on, orthographic)
 * with a sphere in front of it.
 *
 *   directional  w = 0: the same direction L everywhere, so a flat wall is lit evenly
 *   point        w = 1 with quadratic attenuation: "intensity decays inversely proportional to
 *                r^2".
 *                With k2 = 1 / h^2 (h the light's distance from the wall) the wall right under the
 *                light gets the full light and a point at distance d gets (h/d) * (h/d)^2: the
 *                cosine n.L times the inverse square
 *   spotlight    a point light with a direction, a cutoff (20 degrees: nothing outside the cone)
 *                and an exponent (cos^24 of the angle from the axis: a soft edge)
 *
 * Lighting is per vertex: the wall is a grid of 1-pixel cells. Global ambient 0.1 shows the wall
 * where no light reaches.
 */
#include "lesson.h"
#include "shapes/lux_shapes.h"

enum { DIRECTIONAL, POINT, SPOT };

static int scene(lesson_image *img, int type, int x)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, LIGHTS_PW, LIGHTS_PH, LUX_NUMERIC_DEFAULT);
    const float dir[4] = {-0.4f, 0.5f, 1.0f, 0.0f};
    const float point[4] = {0.0f, 0.0f, LIGHTS_POINT_H, 1.0f};
    const float spot[4] = {0.0f, 0.0f, LIGHTS_SPOT_H, 1.0f};
    const float down[3] = {0.0f, 0.0f, -1.0f};
    lux_shape_sink sink;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_orthof(ctx, -LIGHTS_VX, LIGHTS_VX, -LIGHTS_VY, LIGHTS_VY, -5, 5);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lesson_ambient(ctx, LIGHTS_AMBIENT);
    if (type == DIRECTIONAL)
        lesson_light(ctx, 0, dir, 1.0f, 1.0f, 1.0f, 0.0f);
    else if (type == POINT) {
        lesson_light(ctx, 0, point, 1.0f, 1.0f, 1.0f, 0.0f);
        lux_lightf(ctx, LUX_LIGHT0, LUX_CONSTANT_ATTENUATION, 0.0f);
        lux_lightf(ctx, LUX_LIGHT0, LUX_QUADRATIC_ATTENUATION,
                   1.0f / (LIGHTS_POINT_H * LIGHTS_POINT_H));
    } else {
        lesson_light(ctx, 0, spot, 1.0f, 1.0f, 1.0f, 0.0f);
        lux_lightfv(ctx, LUX_LIGHT0, LUX_SPOT_DIRECTION, down);
        lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_CUTOFF, LIGHTS_SPOT_CUTOFF);
        lux_lightf(ctx, LUX_LIGHT0, LUX_SPOT_EXPONENT, 24.0f);
    }
    lesson_material(ctx, LIGHTS_WALL, LIGHTS_WALL, LIGHTS_WALL, 0.0f, 0.0f);
    lesson_grid(ctx, -LIGHTS_VX, -LIGHTS_VY, LIGHTS_VX, LIGHTS_VY, 200, 160, NULL, NULL);

    /* a sphere in the lower right corner, clear of where the test measures the wall */
    lesson_material(ctx, 0.85f, 0.55f, 0.2f, 0.0f, 0.0f);
    lux_translatef(ctx, 1.35f, -0.95f, 0.5f);
    if (lux_shape_sphere(&sink, 0.45f, 48, 24) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    return lesson_panel_end(&p, img, x, 0);
}

static int render(lesson_image *img)
{
    if (scene(img, DIRECTIONAL, 0) != 0 || scene(img, POINT, LIGHTS_PW) != 0 ||
        scene(img, SPOT, 2 * LIGHTS_PW) != 0)
        return -1;
    lesson_caption(img, 0, LIGHTS_PH, LIGHTS_PW, "DIRECTIONAL: EVEN");
    lesson_caption(img, LIGHTS_PW, LIGHTS_PH, LIGHTS_PW, "POINT: 1/R^2 FALL-OFF");
    lesson_caption(img, 2 * LIGHTS_PW, LIGHTS_PH, LIGHTS_PW, "SPOT: CUTOFF 20, EXPONENT 24");
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "light_types", "directional, point and spot lights on a wall",
                       3 * LIGHTS_PW, LIGHTS_PH + LESSON_CAPTION_H, render);
}
