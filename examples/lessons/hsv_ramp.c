/* Lesson: HSV is a colour progression model, "useful in translating values to range of colors".
 * lux_color_hsv_rampf maps a value in [lo, hi] to a fully saturated colour whose hue runs from 240
 * (blue, low) through cyan, green and yellow to 0 (red, high).
 *
 *   left   a height field coloured by its height (the vertex colour becomes the material colour,
 *          LUX_COLOR_MATERIAL) and lit by a white light, so the shading still shows its shape
 *   right  a sphere coloured by its n.L for a light at the upper left, lighting off: the ramp shows
 *          the value Lambert's law computes, blue where the light does not reach
 *   below  the ramp itself
 */
#include <math.h>

#include "lesson.h"
#include "lux/color.h"
#include "shapes/lux_shapes.h"

#define GRID 64

static float height(float x, float y)
{
    return 0.9f * expf(-((x - 0.6f) * (x - 0.6f) + (y - 0.3f) * (y - 0.3f)) / 0.45f) +
           0.5f * expf(-((x + 0.9f) * (x + 0.9f) + (y + 0.6f) * (y + 0.6f)) / 0.3f) -
           0.35f * expf(-((x + 0.5f) * (x + 0.5f) + (y - 1.0f) * (y - 1.0f)) / 0.4f);
}

#define H_LO (-0.35f)
#define H_HI 0.9f

static void vertex(lux_context *ctx, float x, float y)
{
    const float e = 1e-3f;
    const float z = height(x, y);
    const float dx = (height(x + e, y) - height(x - e, y)) / (2 * e);
    const float dy = (height(x, y + e) - height(x, y - e)) / (2 * e);
    float rgb[3];
    lux_color_hsv_rampf(z, H_LO, H_HI, 240.0f, 0.0f, rgb);
    lux_color3f(ctx, rgb[0], rgb[1], rgb[2]);
    lux_normal3f(ctx, -dx, -dy, 1.0f); /* the cross product of the tangents (1,0,dx) x (0,1,dy) */
    lux_vertex3f(ctx, x, y, z);
}

static int terrain(lesson_image *img)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, HSV_PW, HSV_PH, LUX_NUMERIC_DEFAULT);
    const float key[4] = {-1.0f, 1.0f, 1.0f, 0.0f};
    int i, j;
    if (!ctx)
        return -1;
    lesson_camera(ctx, 38.0f, 0.0f, 3.2f, 4.2f, 0.0f, -0.1f, 0.0f);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_NORMALIZE);
    lesson_ambient(ctx, 0.3f);
    lesson_light(ctx, 0, key, 0.8f, 0.8f, 0.8f, 0.0f);
    lesson_material(ctx, 1, 1, 1, 0.0f, 0.0f);
    lux_color_material(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT_AND_DIFFUSE);
    lux_enable(ctx, LUX_COLOR_MATERIAL);
    lux_rotatef(ctx, -90.0f, 1.0f, 0.0f, 0.0f); /* z up */
    for (j = 0; j < GRID; j++) {
        const float ya = -2.0f + 4.0f * (float)j / GRID, yb = -2.0f + 4.0f * (float)(j + 1) / GRID;
        lux_begin(ctx, LUX_QUAD_STRIP);
        for (i = 0; i <= GRID; i++) {
            const float x = -2.0f + 4.0f * (float)i / GRID;
            vertex(ctx, x, yb);
            vertex(ctx, x, ya);
        }
        lux_end(ctx);
    }
    return lesson_panel_end(&p, img, 0, 0);
}

/* A shape sink that colours each vertex by the n.L of its normal before passing it on to lux. */
typedef struct ndotl_sink {
    lux_context *ctx;
    float light[3];
} ndotl_sink;

static void s_begin(void *u, unsigned mode)
{
    lux_begin(((ndotl_sink *)u)->ctx, mode);
}

static void s_normal(void *u, float x, float y, float z)
{
    const ndotl_sink *s = (const ndotl_sink *)u;
    const float d = x * s->light[0] + y * s->light[1] + z * s->light[2];
    float rgb[3];
    lux_color_hsv_rampf(d > 0.0f ? d : 0.0f, 0.0f, 1.0f, 240.0f, 0.0f, rgb);
    lux_color3f(s->ctx, rgb[0], rgb[1], rgb[2]);
    lux_normal3f(s->ctx, x, y, z);
}

static void s_vertex(void *u, float x, float y, float z)
{
    lux_vertex3f(((ndotl_sink *)u)->ctx, x, y, z);
}

static void s_end(void *u)
{
    lux_end(((ndotl_sink *)u)->ctx);
}

static int ndotl(lesson_image *img)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, HSV_PW, HSV_PH, LUX_NUMERIC_DEFAULT);
    const float k = 0.57735027f; /* the light from (-1, 1, 1), normalised */
    ndotl_sink ns;
    lux_shape_sink sink;
    if (!ctx)
        return -1;
    ns.ctx = ctx;
    ns.light[0] = -k, ns.light[1] = k, ns.light[2] = k;
    sink.user = &ns;
    sink.begin = s_begin;
    sink.normal = s_normal;
    sink.vertex = s_vertex;
    sink.end = s_end;
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_orthof(ctx, -1.2f * HSV_PW / HSV_PH, 1.2f * HSV_PW / HSV_PH, -1.2f, 1.2f, -3, 3);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_enable(ctx, LUX_CULL_FACE);
    if (lux_shape_sphere(&sink, 1.0f, 64, 32) != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    return lesson_panel_end(&p, img, HSV_PW, 0);
}

static void bar(lesson_image *img)
{
    const int y0 = HSV_PH + LESSON_CAPTION_H, w = img->width, x0 = 40, x1 = w - 40;
    int x, y;
    for (x = x0; x < x1; x++) {
        float rgb[3];
        lux_color_hsv_rampf((float)(x - x0), 0.0f, (float)(x1 - x0 - 1), 240.0f, 0.0f, rgb);
        for (y = y0; y < y0 + 12; y++) {
            uint8_t *px = img->rgba + ((size_t)y * (size_t)w + (size_t)x) * 4;
            px[0] = (uint8_t)lrintf(rgb[0] * 255.0f);
            px[1] = (uint8_t)lrintf(rgb[1] * 255.0f);
            px[2] = (uint8_t)lrintf(rgb[2] * 255.0f);
        }
    }
    lesson_text(img, 8, y0 + 3, 1, "LOW", LESSON_TEXT, LESSON_TEXT, LESSON_TEXT);
    lesson_text(img, x1 + 6, y0 + 3, 1, "HIGH", LESSON_TEXT, LESSON_TEXT, LESSON_TEXT);
    lesson_text_centred(img, w / 2, y0 + 16, 1, "HUE 240 (BLUE) > CYAN > GREEN > YELLOW > 0 (RED)",
                        LESSON_TEXT, LESSON_TEXT, LESSON_TEXT);
}

static int render(lesson_image *img)
{
    if (terrain(img) != 0 || ndotl(img) != 0)
        return -1;
    lesson_caption(img, 0, HSV_PH, HSV_PW, "HEIGHT MAPPED TO HUE, THEN LIT");
    lesson_caption(img, HSV_PW, HSV_PH, HSV_PW, "N.L MAPPED TO HUE, UNLIT");
    bar(img);
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "hsv_ramp", "an HSV ramp mapping height and n.L to colour",
                       2 * HSV_PW, HSV_PH + LESSON_CAPTION_H + HSV_BAR_H, render);
}
