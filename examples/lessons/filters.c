/* Lesson: the notes' five colour examples (transmission, absorption and reflection).
 *
 *   white source -> red glass -> white paper  = red
 *   white source -> white paper -> red glass  = red
 *   red source   -> white paper               = red
 *   white source -> red glass -> green paper  = dark
 *   red source   -> green glass               = dark   (seen on white paper)
 *
 * Each swatch is a quad of "paper" material lit by one light whose colour is the source's passed
 * through every glass on the way (lux_color_filterf), so the swatch's colour comes out of the
 * lighting equation: diffuse = (n.L) * d_material * d_light, with n.L = 1 (the light shines along
 * the quad's normal) and no ambient. Glass before or after the paper gives the same colour: every
 * step multiplies component by component, and multiplication commutes.
 */
#include <stdio.h>

#include "lesson.h"
#include "lux/color.h"

typedef struct example {
    const char *caption;
    const float *source;
    const float *glass;   /* NULL: no glass */
    const float *paper;
    int glass_after;      /* the glass is between the paper and the eye */
} example;

static const float WHITE_LIGHT[3] = {1.0f, 1.0f, 1.0f};
static const float RED_LIGHT[3] = {1.0f, 0.0f, 0.0f};
/* real glass and paper are not perfect filters */
static const float RED_GLASS[3] = {0.92f, 0.06f, 0.05f};
static const float GREEN_GLASS[3] = {0.08f, 0.85f, 0.10f};
static const float WHITE_PAPER[3] = {0.95f, 0.95f, 0.95f};
static const float GREEN_PAPER[3] = {0.10f, 0.75f, 0.12f};

static const example EXAMPLES[5] = {
    {"WHITE LIGHT > RED GLASS > WHITE PAPER = RED", WHITE_LIGHT, RED_GLASS, WHITE_PAPER, 0},
    {"WHITE LIGHT > WHITE PAPER > RED GLASS = RED", WHITE_LIGHT, RED_GLASS, WHITE_PAPER, 1},
    {"RED LIGHT > WHITE PAPER = RED", RED_LIGHT, NULL, WHITE_PAPER, 0},
    {"WHITE LIGHT > RED GLASS > GREEN PAPER = DARK", WHITE_LIGHT, RED_GLASS, GREEN_PAPER, 0},
    {"RED LIGHT > GREEN GLASS = DARK", RED_LIGHT, GREEN_GLASS, WHITE_PAPER, 0},
};

static int swatch(lesson_image *img, const example *ex, int x, int y)
{
    lesson_panel p;
    lux_context *ctx =
        lesson_panel_begin(&p, FILTERS_SWATCH_W, FILTERS_SWATCH_H, LUX_NUMERIC_DEFAULT);
    const float dir[4] = {0.0f, 0.0f, 1.0f, 0.0f}; /* along the quad's normal: n.L = 1 */
    float light[3];
    if (!ctx)
        return -1;
    if (ex->glass)
        lux_color_filterf(ex->source, ex->glass, light);
    else
        light[0] = ex->source[0], light[1] = ex->source[1], light[2] = ex->source[2];

    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_orthof(ctx, -1, 1, -1, 1, -1, 1);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_enable(ctx, LUX_LIGHTING);
    lesson_ambient(ctx, 0.0f);
    lesson_light(ctx, 0, dir, light[0], light[1], light[2], 0.0f);
    lesson_material(ctx, ex->paper[0], ex->paper[1], ex->paper[2], 0.0f, 0.0f);
    lesson_grid(ctx, -1, -1, 1, 1, 1, 1, NULL, NULL);
    return lesson_panel_end(&p, img, x, y);
}

static int render(lesson_image *img)
{
    char line[128];
    int i;
    lesson_text(img, FILTERS_SWATCH_X, 8, 1,
                "THE NOTES' COLOUR EXAMPLES: EACH SWATCH IS PAPER LIT BY THE LIGHT THAT CAME "
                "THROUGH THE GLASS",
                LESSON_TEXT, LESSON_TEXT, LESSON_TEXT);
    for (i = 0; i < 5; i++) {
        const example *ex = &EXAMPLES[i];
        const int y = FILTERS_TOP + i * FILTERS_ROW_H;
        const int tx = FILTERS_SWATCH_X + FILTERS_SWATCH_W + 14;
        float light[3];
        if (swatch(img, ex, FILTERS_SWATCH_X, y) != 0)
            return -1;
        lesson_text(img, tx, y + 2, 2, ex->caption, LESSON_TEXT, LESSON_TEXT, LESSON_TEXT);
        if (ex->glass)
            lux_color_filterf(ex->source, ex->glass, light);
        else
            light[0] = ex->source[0], light[1] = ex->source[1], light[2] = ex->source[2];
        if (ex->glass_after)
            snprintf(line, sizeof line,
                     "LIGHT %.2f %.2f %.2f  X  PAPER %.2f %.2f %.2f  X  GLASS %.2f %.2f %.2f: "
                     "THE SAME PRODUCT",
                     (double)ex->source[0], (double)ex->source[1], (double)ex->source[2],
                     (double)ex->paper[0], (double)ex->paper[1], (double)ex->paper[2],
                     (double)ex->glass[0], (double)ex->glass[1], (double)ex->glass[2]);
        else
            snprintf(line, sizeof line,
                     "LIGHT AT THE PAPER %.2f %.2f %.2f  X  PAPER %.2f %.2f %.2f",
                     (double)light[0], (double)light[1], (double)light[2], (double)ex->paper[0],
                     (double)ex->paper[1], (double)ex->paper[2]);
        lesson_text(img, tx, y + 22, 1, line, 150, 155, 165);
    }
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "filters", "the notes' five colour examples as lit swatches",
                       FILTERS_W, FILTERS_H, render);
}
