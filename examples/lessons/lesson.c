/* What the lesson programs share: panels (one lux context each), the 5x7 font, set-up helpers and
 * main(). See lesson.h. */
#include "lesson.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lux/png.h"

/* ---------------------------------------------------------------------------------------------
 * Panels
 * ------------------------------------------------------------------------------------------- */
/* The pipeline of LUX_NUMERIC_DEFAULT panels: float, or fixed point with --fixed. */
static lux_numeric program_numeric = LUX_FLOAT;

lux_context *lesson_panel_begin(lesson_panel *p, int w, int h, lux_numeric numeric)
{
    lux_desc desc;
    lux_status st;
    memset(p, 0, sizeof *p);
    memset(&desc, 0, sizeof desc);
    desc.width = w;
    desc.height = h;
    desc.numeric = numeric == LUX_NUMERIC_DEFAULT ? program_numeric : numeric;
    desc.format = LUX_RGBA8888;
    desc.depth_format = LUX_DEPTH32;
    p->width = w;
    p->height = h;
    p->mem = malloc(lux_context_size());
    p->color = malloc(lux_color_buffer_size(&desc));
    p->depth = malloc(lux_depth_buffer_size(&desc));
    if (!p->mem || !p->color || !p->depth) {
        fprintf(stderr, "lesson: out of memory\n");
        lesson_panel_free(p);
        return NULL;
    }
    desc.color = p->color;
    desc.depth = p->depth;
    st = lux_init(&p->ctx, p->mem, lux_context_size(), &desc);
    if (st != LUX_OK) {
        fprintf(stderr, "lesson: lux_init: %s\n", lux_status_string(st));
        lesson_panel_free(p);
        return NULL;
    }
    lux_clear_colorx(p->ctx, LUX_FX(LESSON_BG_R / 255.0), LUX_FX(LESSON_BG_G / 255.0),
                     LUX_FX(LESSON_BG_B / 255.0), LUX_FIXED_ONE);
    lux_clear(p->ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_enable(p->ctx, LUX_DEPTH_TEST);
    return p->ctx;
}

int lesson_panel_finish(lesson_panel *p)
{
    lux_status st;
    lux_enum e;
    if (!p->ctx)
        return -1;
    st = lux_finish(p->ctx);
    e = lux_get_error(p->ctx);
    if (st != LUX_OK || e != LUX_NO_ERROR) {
        fprintf(stderr, "lesson: rendering failed: %s\n",
                st != LUX_OK ? lux_status_string(st) : lux_error_string(e));
        return -1;
    }
    return 0;
}

int lesson_panel_blit(const lesson_panel *p, lesson_image *img, int x, int y)
{
    int row, w = p->width;
    const uint8_t *src = (const uint8_t *)p->color;
    if (!src || x < 0 || y < 0 || x + w > img->width || y + p->height > img->height) {
        fprintf(stderr, "lesson: panel outside the picture (a bug in the lesson)\n");
        return -1;
    }
    for (row = 0; row < p->height; row++)
        memcpy(img->rgba + ((size_t)(y + row) * (size_t)img->width + (size_t)x) * 4,
               src + (size_t)row * (size_t)w * 4, (size_t)w * 4);
    return 0;
}

void lesson_panel_free(lesson_panel *p)
{
    free(p->depth);
    free(p->color);
    free(p->mem);
    p->depth = p->color = p->mem = NULL;
    p->ctx = NULL;
}

int lesson_panel_end(lesson_panel *p, lesson_image *img, int x, int y)
{
    int rc = lesson_panel_finish(p);
    if (rc == 0)
        rc = lesson_panel_blit(p, img, x, y);
    lesson_panel_free(p);
    return rc;
}

/* ---------------------------------------------------------------------------------------------
 * The 5x7 font: each glyph is 7 rows of 5 dots, '#' set.
 * ------------------------------------------------------------------------------------------- */
typedef struct glyph {
    char c;
    const char *rows; /* 35 characters */
} glyph;

static const glyph FONT[] = {
    {' ', "                                   "},
    {'!', "  #    #    #    #    #         #  "},
    {'\'', "  #    #   #                       "},
    {'(', "   #   #   #    #    #     #     # "},
    {')', " #     #     #    #    #   #   #   "},
    {'*', "       #  # # # ### # # #  #       "},
    {'+', "       #    #  #####  #    #       "},
    {',', "                    ##    #   #    "},
    {'-', "               #####               "},
    {'.', "                         ##   ##   "},
    {'/', "         #   #   #   #   #         "},
    {':', "      ##   ##        ##   ##       "},
    {'=', "          #####     #####          "},
    {'>', " #     #     #     #   #   #   #   "},
    {'<', "   #   #   #   #     #     #     # "},
    {'?', " ### #   #    #   #   #         #  "},
    {'^', "  #   # # #   #                    "},
    {'_', "                              #####"},
    {'%', "##   ##  #   #   #   #   #  ##   ##"},
    {'|', "  #    #    #    #    #    #    #  "},
    {'0', " ### #   ##  ### # ###  ##   # ### "},
    {'1', "  #   ##    #    #    #    #   ### "},
    {'2', " ### #   #    #   #   #   #   #####"},
    {'3', "#####   #   #     #     ##   # ### "},
    {'4', "   #   ##  # # #  # #####   #    # "},
    {'5', "######    ####     #    ##   # ### "},
    {'6', "  ##  #   #    #### #   ##   # ### "},
    {'7', "#####    #   #   #   #    #    #   "},
    {'8', " ### #   ##   # ### #   ##   # ### "},
    {'9', " ### #   ##   # ####    #   #  ##  "},
    {'A', " ### #   ##   #######   ##   ##   #"},
    {'B', "#### #   ##   ##### #   ##   ##### "},
    {'C', " ### #   ##    #    #    #   # ### "},
    {'D', "#### #   ##   ##   ##   ##   ##### "},
    {'E', "######    #    #### #    #    #####"},
    {'F', "######    #    #### #    #    #    "},
    {'G', " ### #   ##    # ####   ##   # ####"},
    {'H', "#   ##   ##   #######   ##   ##   #"},
    {'I', " ###   #    #    #    #    #   ### "},
    {'J', "  ###   #    #    #    ##  #  ##   "},
    {'K', "#   ##  # # #  ##   # #  #  # #   #"},
    {'L', "#    #    #    #    #    #    #####"},
    {'M', "#   ### ### # ## # ##   ##   ##   #"},
    {'N', "#   ##   ###  ## # ##  ###   ##   #"},
    {'O', " ### #   ##   ##   ##   ##   # ### "},
    {'P', "#### #   ##   ##### #    #    #    "},
    {'Q', " ### #   ##   ##   ## # ##  #  ## #"},
    {'R', "#### #   ##   ##### # #  #  # #   #"},
    {'S', " #####    #     ###     #    ##### "},
    {'T', "#####  #    #    #    #    #    #  "},
    {'U', "#   ##   ##   ##   ##   ##   # ### "},
    {'V', "#   ##   ##   ##   ##   # # #   #  "},
    {'W', "#   ##   ##   ## # ## # ## # # # # "},
    {'X', "#   ##   # # #   #   # # #   ##   #"},
    {'Y', "#   ##   # # #   #    #    #    #  "},
    {'Z', "#####    #   #   #   #   #    #####"},
};

static const char *glyph_rows(char c)
{
    size_t i;
    if (c >= 'a' && c <= 'z')
        c = (char)(c - 'a' + 'A');
    for (i = 0; i < sizeof FONT / sizeof FONT[0]; i++)
        if (FONT[i].c == c)
            return FONT[i].rows;
    return glyph_rows('?');
}

static void put_pixel(lesson_image *img, int x, int y, uint8_t r, uint8_t g, uint8_t b)
{
    uint8_t *p;
    if (x < 0 || y < 0 || x >= img->width || y >= img->height)
        return;
    p = img->rgba + ((size_t)y * (size_t)img->width + (size_t)x) * 4;
    p[0] = r;
    p[1] = g;
    p[2] = b;
    p[3] = 255;
}

void lesson_text(lesson_image *img, int x, int y, int scale, const char *s, uint8_t r, uint8_t g,
                 uint8_t b)
{
    int gx, gy, sx, sy;
    for (; *s; s++, x += 6 * scale) {
        const char *rows = glyph_rows(*s);
        for (gy = 0; gy < 7; gy++)
            for (gx = 0; gx < 5; gx++)
                if (rows[gy * 5 + gx] == '#')
                    for (sy = 0; sy < scale; sy++)
                        for (sx = 0; sx < scale; sx++)
                            put_pixel(img, x + gx * scale + sx, y + gy * scale + sy, r, g, b);
    }
}

int lesson_text_width(const char *s, int scale)
{
    int n = (int)strlen(s);
    return n > 0 ? (6 * n - 1) * scale : 0;
}

void lesson_text_centred(lesson_image *img, int cx, int y, int scale, const char *s, uint8_t r,
                         uint8_t g, uint8_t b)
{
    lesson_text(img, cx - lesson_text_width(s, scale) / 2, y, scale, s, r, g, b);
}

void lesson_caption(lesson_image *img, int x, int y, int w, const char *s)
{
    lesson_text_centred(img, x + w / 2, y + (LESSON_CAPTION_H - 7) / 2, 1, s, LESSON_TEXT,
                        LESSON_TEXT, LESSON_TEXT);
}

/* ---------------------------------------------------------------------------------------------
 * Set-up helpers
 * ------------------------------------------------------------------------------------------- */
void lesson_light(lux_context *ctx, int i, const float pos[4], float r, float g, float b,
                  float specular)
{
    const lux_enum light = (lux_enum)(LUX_LIGHT0 + i);
    const float zero[4] = {0, 0, 0, 1};
    const float diffuse[4] = {r, g, b, 1};
    const float spec[4] = {specular * r, specular * g, specular * b, 1};
    lux_enable(ctx, light);
    lux_lightfv(ctx, light, LUX_AMBIENT, zero);
    lux_lightfv(ctx, light, LUX_DIFFUSE, diffuse);
    lux_lightfv(ctx, light, LUX_SPECULAR, spec);
    lux_lightfv(ctx, light, LUX_POSITION, pos);
}

void lesson_material(lux_context *ctx, float r, float g, float b, float specular, float shininess)
{
    const float c[4] = {r, g, b, 1};
    const float s[4] = {specular, specular, specular, 1};
    const float zero[4] = {0, 0, 0, 1};
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT_AND_DIFFUSE, c);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, s);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, zero);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, shininess);
}

void lesson_camera(lux_context *ctx, float fovy, float ex, float ey, float ez, float ax, float ay,
                   float az)
{
    const lux_desc *d = lux_get_desc(ctx);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, fovy, (float)d->width / (float)d->height, 1.0f, 40.0f);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_look_atf(ctx, ex, ey, ez, ax, ay, az, 0.0f, 1.0f, 0.0f);
}

void lesson_ambient(lux_context *ctx, float a)
{
    const float c[4] = {a, a, a, 1};
    lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, c);
}

static void grid_vertex(lux_context *ctx, float x, float y, lesson_color_fn colour, void *user)
{
    if (colour) {
        float rgb[3];
        colour(user, x, y, rgb);
        lux_color3f(ctx, rgb[0], rgb[1], rgb[2]);
    }
    lux_vertex3f(ctx, x, y, 0.0f);
}

void lesson_grid(lux_context *ctx, float x0, float y0, float x1, float y1, int nx, int ny,
                 lesson_color_fn colour, void *user)
{
    int i, j;
    lux_normal3f(ctx, 0.0f, 0.0f, 1.0f);
    for (j = 0; j < ny; j++) {
        const float ya = y0 + (y1 - y0) * (float)j / (float)ny;
        const float yb = y0 + (y1 - y0) * (float)(j + 1) / (float)ny;
        lux_begin(ctx, LUX_QUAD_STRIP);
        for (i = 0; i <= nx; i++) {
            const float x = x0 + (x1 - x0) * (float)i / (float)nx;
            grid_vertex(ctx, x, yb, colour, user);
            grid_vertex(ctx, x, ya, colour, user);
        }
        lux_end(ctx);
    }
}

/* ---------------------------------------------------------------------------------------------
 * main
 * ------------------------------------------------------------------------------------------- */
static int usage(const char *argv0, const char *name, const char *what)
{
    fprintf(stderr,
            "usage: %s [--fixed] [-o OUT.png]\n  %s (default %s.png)\n"
            "  --fixed  render through the fixed-point pipeline\n",
            argv0, what, name);
    return 2;
}

int lesson_main(int argc, char **argv, const char *name, const char *what, int width, int height,
                int (*render)(lesson_image *img))
{
    char def[256], err[512];
    const char *out = NULL;
    lesson_image img;
    uint8_t *rgb = NULL;
    size_t i, n;
    int a, rc = 1;

    for (a = 1; a < argc; a++) {
        if (strcmp(argv[a], "-o") == 0 && a + 1 < argc && argv[a + 1][0])
            out = argv[++a];
        else if (strcmp(argv[a], "--fixed") == 0)
            program_numeric = LUX_FIXED;
        else if (strcmp(argv[a], "-h") == 0 || strcmp(argv[a], "--help") == 0) {
            usage(argv[0], name, what);
            return 0;
        } else
            return usage(argv[0], name, what);
    }
    if (!out) {
        snprintf(def, sizeof def, "%s.png", name);
        out = def;
    }
    img.width = width;
    img.height = height;
    n = (size_t)width * (size_t)height;
    img.rgba = malloc(n * 4);
    rgb = malloc(n * 3);
    if (!img.rgba || !rgb) {
        fprintf(stderr, "%s: out of memory\n", name);
        goto done;
    }
    for (i = 0; i < n; i++) {
        img.rgba[i * 4 + 0] = LESSON_BG_R;
        img.rgba[i * 4 + 1] = LESSON_BG_G;
        img.rgba[i * 4 + 2] = LESSON_BG_B;
        img.rgba[i * 4 + 3] = 255;
    }
    if (render(&img) != 0) {
        fprintf(stderr, "%s: rendering failed\n", name);
        goto done;
    }
    for (i = 0; i < n; i++)
        memcpy(rgb + i * 3, img.rgba + i * 4, 3);
    if (lux_png_write(out, LUX_RGB888, rgb, 0, width, height, err, sizeof err) != 0) {
        fprintf(stderr, "%s: %s\n", name, err);
        goto done;
    }
    printf("%s: wrote %s (%dx%d%s)\n", name, out, width, height,
           program_numeric == LUX_FIXED ? ", fixed-point pipeline" : "");
    rc = 0;
done:
    free(rgb);
    free(img.rgba);
    return rc;
}
