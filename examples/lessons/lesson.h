/* The course's lessons as example programs: what they share (lesson.c).
 *
 * Every lesson is one program, examples/lessons/NAME.c, that renders one picture of the gallery:
 *
 *   build/lessons/NAME [--fixed] [-o OUT.png]        (default NAME.png)
 *
 * --fixed renders every panel through lux's fixed-point pipeline instead of the float one (the
 * tests check that the pictures show the same properties either way).
 *
 * A picture is a row of panels. Each panel is rendered by its own lux context (any size, float or
 * fixed point) and copied into the picture; under each panel is a strip for its caption, drawn with
 * the tiny 5x7 bitmap font below. The layout macros here are shared with tests/test_gallery.c,
 * which measures the properties each picture shows on the rendered pixels.
 */
#ifndef LUX_LESSON_H
#define LUX_LESSON_H

#include <stdint.h>

#include "lux/lux.h"

/* The picture background and the caption text colour (0..255). */
#define LESSON_BG_R 20
#define LESSON_BG_G 23
#define LESSON_BG_B 31
#define LESSON_TEXT 225

/* Height of the caption strip under each panel. */
#define LESSON_CAPTION_H 16

/* ---- geometry the tests measure ------------------------------------------------------------ */
/* filters: five rows, each a lit swatch and its caption */
#define FILTERS_W 690
#define FILTERS_ROW_H 44
#define FILTERS_TOP 26
#define FILTERS_SWATCH_X 12
#define FILTERS_SWATCH_W 96
#define FILTERS_SWATCH_H 34
#define FILTERS_H (FILTERS_TOP + 5 * FILTERS_ROW_H + 4)

/* additive and subtractive: one MIX_W x MIX_H panel (and a caption strip of two lines under it), an
 * orthographic view of the paper, x in -2..2 and y in -1.5..1.5; three discs of radius MIX_R whose
 * centres lie MIX_D from the middle at 90, 210 and 330 degrees (red or cyan at the top, green or
 * magenta lower left, blue or yellow lower right). The letters naming the regions sit at
 * MIX_LABEL_SINGLE (one disc, towards its centre), MIX_LABEL_PAIR (two discs, between their
 * centres) and at the middle; the tests sample at MIX_SAMPLE_SINGLE, MIX_SAMPLE_PAIR and
 * (0, -MIX_SAMPLE_MIDDLE), clear of the letters. */
#define MIX_W 400
#define MIX_H 300
#define MIX_CAPTION_H 28
#define MIX_R 0.85f
#define MIX_D 0.55f
#define MIX_LABEL_SINGLE 1.1f
#define MIX_LABEL_PAIR 0.72f
#define MIX_SAMPLE_SINGLE 0.8f
#define MIX_SAMPLE_PAIR 0.45f
#define MIX_SAMPLE_MIDDLE 0.15f

/* panels of the multi-panel pictures */
#define CVD_PANEL 160        /* cvd: 4 panels of 160 x 160 */
#define MAT_PANEL 180        /* materials: 3 panels of 180 x 180 */
#define PHONG_PW 240         /* phong_blinn: 2 panels of 240 x 200 */
#define PHONG_PH 200
#define FLAT_PANEL 200       /* flat_gouraud: 3 panels of 200 x 200 */
#define NORMALS_PANEL 160    /* normals: 4 panels of 160 x 160 */
#define LIGHTS_PW 200        /* light_types: 3 panels of 200 x 160 */
#define LIGHTS_PH 160
#define NEG_PW 240           /* negative_light: 2 panels of 240 x 180 */
#define NEG_PH 180
#define EMIT_PW 240          /* emission: 2 panels of 240 x 180 */
#define EMIT_PH 180
#define AMB_PANEL 160        /* ambient: 3 panels of 160 x 160 */
#define FIXED_PANEL 200      /* fixed_float: 3 panels of 200 x 200 */
#define HSV_PW 240           /* hsv_ramp: 2 panels of 240 x 180, a colour bar under them */
#define HSV_PH 180
#define HSV_BAR_H 30
#define REL_PW 200           /* relative: 2 panels of 200 x 160 */
#define REL_PH 160

/* ambient: sphere of radius 1 at the origin seen through an orthographic -AMB_VIEW..AMB_VIEW view;
 * the material's ambient = diffuse = AMB_MATERIAL grey, global ambient 0.1, 0.2, 0.3. */
#define AMB_VIEW 1.35f
#define AMB_MATERIAL 0.8f

/* light_types: the wall z = 0 seen through an orthographic view of x in -LIGHTS_VX..LIGHTS_VX,
 * y in -LIGHTS_VY..LIGHTS_VY; the point light at (0, 0, LIGHTS_POINT_H) with quadratic attenuation
 * 1 / (d^2 / LIGHTS_POINT_H^2), so that the wall right under it gets exactly the full light; the
 * spotlight at (0, 0, LIGHTS_SPOT_H) points at the wall, cutoff LIGHTS_SPOT_CUTOFF degrees. The
 * wall is white matte with a global ambient of LIGHTS_AMBIENT. */
#define LIGHTS_VX 2.0f
#define LIGHTS_VY 1.6f
#define LIGHTS_POINT_H 0.7f
#define LIGHTS_SPOT_H 3.0f
#define LIGHTS_SPOT_CUTOFF 20.0f
#define LIGHTS_AMBIENT 0.1f
#define LIGHTS_WALL 0.85f

/* ---- the picture ----------------------------------------------------------------------------- */
typedef struct lesson_image {
    int width, height;
    uint8_t *rgba;           /* width * 4 bytes a row, top row first */
} lesson_image;

/* ---- a panel: one lux context of its own --------------------------------------------------- */
typedef struct lesson_panel {
    lux_context *ctx;
    int width, height;
    void *mem, *color, *depth; /* color is RGBA8888, packed */
} lesson_panel;

/* Create a w x h context of the given numeric kind (LUX_NUMERIC_DEFAULT: the program's, float or
 * with --fixed fixed point), cleared to the background colour, with the
 * depth test on and the projection and modelview matrices at identity. Returns the context, or
 * NULL (after printing why) on failure. */
lux_context *lesson_panel_begin(lesson_panel *p, int w, int h, lux_numeric numeric);
/* Finish the frame and check that no GL error was raised. Returns 0 or -1 (printed). */
int lesson_panel_finish(lesson_panel *p);
/* Copy the panel's pixels into the picture with its top-left corner at (x, y); -1 (printed) if
 * the panel does not fit. */
int lesson_panel_blit(const lesson_panel *p, lesson_image *img, int x, int y);
/* Free the panel's storage (safe on a panel whose begin failed). */
void lesson_panel_free(lesson_panel *p);
/* finish + blit + free; returns 0 or -1. */
int lesson_panel_end(lesson_panel *p, lesson_image *img, int x, int y);

/* ---- text: a 5x7 bitmap font, upper case, digits and some punctuation ---------------------- */
/* Draw s with its top-left corner at (x, y); each glyph is 5 x 7 dots of scale x scale pixels and
 * advances 6 * scale pixels. Lower case is drawn as upper case, unknown characters as '?'. */
void lesson_text(lesson_image *img, int x, int y, int scale, const char *s, uint8_t r, uint8_t g,
                 uint8_t b);
int lesson_text_width(const char *s, int scale);
/* Centred on cx. */
void lesson_text_centred(lesson_image *img, int cx, int y, int scale, const char *s, uint8_t r,
                         uint8_t g, uint8_t b);
/* The caption of a panel whose left edge is x and width w: centred in the strip under it (the
 * strip's top is y). */
void lesson_caption(lesson_image *img, int x, int y, int w, const char *s);

/* ---- set-up helpers -------------------------------------------------------------------------- */
/* Light i (0..7) enabled with these colours (ambient 0) at pos (w = 0: a direction). */
void lesson_light(lux_context *ctx, int i, const float pos[4], float r, float g, float b,
                  float specular);
/* Material ambient = diffuse = (r, g, b), specular grey `specular`, shininess, no emission. */
void lesson_material(lux_context *ctx, float r, float g, float b, float specular, float shininess);
/* Perspective projection (fovy degrees, the panel's aspect) and a camera at eye looking at
 * `at`, y up; leaves the modelview matrix current. */
void lesson_camera(lux_context *ctx, float fovy, float ex, float ey, float ez, float ax, float ay,
                   float az);
/* Global ambient grey. */
void lesson_ambient(lux_context *ctx, float a);
/* A flat rectangle in the z = 0 plane, normal +z, of nx x ny quads (fine tessellation matters:
 * lighting is evaluated per vertex). With a colour function, each vertex gets lux_color3f of
 * colour(user, x, y) first (for LUX_COLOR_MATERIAL). */
typedef void (*lesson_color_fn)(void *user, float x, float y, float rgb[3]);
void lesson_grid(lux_context *ctx, float x0, float y0, float x1, float y1, int nx, int ny,
                 lesson_color_fn colour, void *user);

/* ---- the program ----------------------------------------------------------------------------- */
/* Parse [--fixed] [-o OUT.png], create a width x height picture filled with the background, call
 * render and write the picture as an RGB PNG. Returns the exit status: 0, 1 (failure, printed) or
 * 2 (usage). */
int lesson_main(int argc, char **argv, const char *name, const char *what, int width, int height,
                int (*render)(lesson_image *img));

#endif /* LUX_LESSON_H */
