/* Lesson: CMY is subtractive colour. Three discs of ink (or filters), cyan, magenta and yellow, on
 * white paper lit by one white light: each ink absorbs the light of its complementary primary, so
 * where inks overlap what is left is yellow + magenta = red, yellow + cyan = green,
 * cyan + magenta = blue, and all three = black; no ink = white.
 *
 * The ink mixture under each vertex of a fine grid (lux_color_mix_inksf) becomes the vertex's
 * material colour (LUX_COLOR_MATERIAL), and the lighting equation does the rest: the light's white
 * times the reflectance left after the inks.
 */
#include <math.h>

#include "lesson.h"
#include "lux/color.h"

#define PI_F 3.14159265f

static const float INKS[3][3] = {{0, 1, 1}, {1, 0, 1}, {1, 1, 0}}; /* cyan, magenta, yellow */
static const float PAPER[3] = {0.97f, 0.97f, 0.97f};
static const char *const SINGLE[3] = {"C", "M", "Y"};
static const char *const PAIRS[3] = {"B", "R", "G"}; /* cyan+magenta, magenta+yellow, yellow+cyan */

/* The reflectance of the paper under the inks covering (x, y). */
static void paper_colour(void *user, float x, float y, float rgb[3])
{
    float c[3] = {1, 1, 1};
    int i;
    (void)user;
    for (i = 0; i < 3; i++) {
        const float a = (90.0f + 120.0f * (float)i) * PI_F / 180.0f;
        const float dx = x - MIX_D * cosf(a), dy = y - MIX_D * sinf(a);
        if (dx * dx + dy * dy <= MIX_R * MIX_R)
            lux_color_mix_inksf(c, INKS[i], c);
    }
    lux_color_filterf(c, PAPER, rgb);
}

static void to_pixel(float x, float y, int *px, int *py)
{
    *px = (int)lrintf((x + 2.0f) / 4.0f * (float)MIX_W);
    *py = (int)lrintf((1.5f - y) / 3.0f * (float)MIX_H);
}

static void label(lesson_image *img, float r, float degrees, const char *s, uint8_t grey)
{
    int px, py;
    to_pixel(r * cosf(degrees * PI_F / 180.0f), r * sinf(degrees * PI_F / 180.0f), &px, &py);
    lesson_text_centred(img, px, py - 7, 2, s, grey, grey, grey);
}

static int render(lesson_image *img)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, MIX_W, MIX_H, LUX_NUMERIC_DEFAULT);
    const float dir[4] = {0.0f, 0.0f, 1.0f, 0.0f};
    int i;
    if (!ctx)
        return -1;
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_orthof(ctx, -2, 2, -1.5f, 1.5f, -1, 1);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_enable(ctx, LUX_LIGHTING);
    lesson_ambient(ctx, 0.0f);
    lesson_light(ctx, 0, dir, 1.0f, 1.0f, 1.0f, 0.0f);
    lesson_material(ctx, 1.0f, 1.0f, 1.0f, 0.0f, 0.0f);
    lux_color_material(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT_AND_DIFFUSE);
    lux_enable(ctx, LUX_COLOR_MATERIAL);
    lesson_grid(ctx, -2, -1.5f, 2, 1.5f, 400, 300, paper_colour, NULL);
    if (lesson_panel_end(&p, img, 0, 0) != 0)
        return -1;
    for (i = 0; i < 3; i++) {
        label(img, MIX_LABEL_SINGLE, 90.0f + 120.0f * (float)i, SINGLE[i], 0);
        label(img, MIX_LABEL_PAIR, 150.0f + 120.0f * (float)i, PAIRS[i], 255);
    }
    label(img, 0.0f, 0.0f, "K", 255);
    lesson_caption(img, 0, MIX_H, MIX_W, "SUBTRACTIVE (INK): Y+M = RED, Y+C = GREEN, C+M = BLUE");
    lesson_caption(img, 0, MIX_H + 12, MIX_W, "C+M+Y = BLACK (K), NO INK = WHITE");
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "subtractive", "cyan, magenta and yellow inks on white paper",
                       MIX_W, MIX_H + MIX_CAPTION_H, render);
}
