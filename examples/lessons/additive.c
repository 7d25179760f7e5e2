/* Lesson: RGB is additive colour. Three spotlights, red, green and blue, shine on white matte
 * paper; where they overlap their light adds, component by component: red + green = yellow,
 * green + blue = cyan, red + blue = magenta, all three = white, and where no light falls the paper
 * is black (no emission, no ambient).
 *
 * Each light is a spotlight high above the paper, pointing straight down, whose cutoff angle makes
 * a disc of radius MIX_R: atan(MIX_R / height). Lighting is per vertex, so the paper is a fine grid
 * (a pixel a cell) for the discs' edges to be sharp.
 */
#include <math.h>

#include "lesson.h"

#define HEIGHT 10.0f
#define PI_F 3.14159265f

static const float COLOURS[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
static const char *const SINGLE[3] = {"R", "G", "B"};
static const char *const PAIRS[3] = {"Y", "C", "M"}; /* red+green, green+blue, blue+red */

static void to_pixel(float x, float y, int *px, int *py)
{
    *px = (int)lrintf((x + 2.0f) / 4.0f * (float)MIX_W);
    *py = (int)lrintf((1.5f - y) / 3.0f * (float)MIX_H);
}

static void label(lesson_image *img, float r, float degrees, const char *s)
{
    int px, py;
    to_pixel(r * cosf(degrees * PI_F / 180.0f), r * sinf(degrees * PI_F / 180.0f), &px, &py);
    lesson_text_centred(img, px, py - 7, 2, s, 0, 0, 0);
}

static int render(lesson_image *img)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, MIX_W, MIX_H, LUX_NUMERIC_DEFAULT);
    const float down[3] = {0.0f, 0.0f, -1.0f};
    int i;
    if (!ctx)
        return -1;
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_orthof(ctx, -2, 2, -1.5f, 1.5f, -1, 1);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_enable(ctx, LUX_LIGHTING);
    lesson_ambient(ctx, 0.0f);
    for (i = 0; i < 3; i++) {
        const float a = (90.0f + 120.0f * (float)i) * PI_F / 180.0f;
        const float pos[4] = {MIX_D * cosf(a), MIX_D * sinf(a), HEIGHT, 1.0f};
        const lux_enum light = (lux_enum)(LUX_LIGHT0 + i);
        lesson_light(ctx, i, pos, COLOURS[i][0], COLOURS[i][1], COLOURS[i][2], 0.0f);
        lux_lightfv(ctx, light, LUX_SPOT_DIRECTION, down);
        lux_lightf(ctx, light, LUX_SPOT_CUTOFF, atanf(MIX_R / HEIGHT) * 180.0f / PI_F);
        lux_lightf(ctx, light, LUX_SPOT_EXPONENT, 0.0f);
    }
    lesson_material(ctx, 1.0f, 1.0f, 1.0f, 0.0f, 0.0f); /* white matte paper */
    lesson_grid(ctx, -2, -1.5f, 2, 1.5f, 400, 300, NULL, NULL);
    if (lesson_panel_end(&p, img, 0, 0) != 0)
        return -1;
    for (i = 0; i < 3; i++) {
        label(img, MIX_LABEL_SINGLE, 90.0f + 120.0f * (float)i, SINGLE[i]);
        label(img, MIX_LABEL_PAIR, 150.0f + 120.0f * (float)i, PAIRS[i]);
    }
    label(img, 0.0f, 0.0f, "W");
    lesson_caption(img, 0, MIX_H, MIX_W,
                   "ADDITIVE (LIGHT): R+G = YELLOW, G+B = CYAN, R+B = MAGENTA");
    lesson_caption(img, 0, MIX_H + 12, MIX_W, "R+G+B = WHITE, NO LIGHT = BLACK");
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "additive",
                       "three coloured spotlights overlapping on white paper",
                       MIX_W, MIX_H + MIX_CAPTION_H, render);
}
