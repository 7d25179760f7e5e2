/* lux-demo: the built-in scene, `make demo` (the README's first command).
 *
 *   lux-demo [-o OUT.png]        (default demo.png)
 *
 * Three solids of the course notes' three material types, lit by two lights in lux's float
 * pipeline at 640x480: a red plastic sphere (diffuse colour, white specular: a sharp white
 * highlight), a gold metal torus (low diffuse, coloured specular) and a green matte cube (diffuse
 * only). Shapes from liblux_shapes (analytic normals), materials from liblux_color's presets, the
 * file from liblux_png.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lux/color.h"
#include "lux/lux.h"
#include "lux/png.h"
#include "shapes/lux_shapes.h"

#define WIDTH 640
#define HEIGHT 480

static int usage(const char *argv0)
{
    fprintf(stderr, "usage: %s [-o OUT.png]\n  renders the built-in lit scene (default demo.png)\n",
            argv0);
    return 2;
}

static void material(lux_context *ctx, lux_preset kind, float r, float g, float b)
{
    const float base[3] = {r, g, b};
    lux_material_presetf m;
    if (lux_color_presetf(kind, base, &m) == 0)
        lux_color_apply_presetf(ctx, LUX_FRONT_AND_BACK, &m);
}

static void scene(lux_context *ctx)
{
    const float global_ambient[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    const float key_pos[4] = {-4.0f, 5.0f, 6.0f, 1.0f};      /* point light, upper left front */
    const float key_color[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float fill_pos[4] = {3.0f, 1.0f, 2.0f, 0.0f};      /* directional, from the right */
    const float fill_diffuse[4] = {0.25f, 0.3f, 0.45f, 1.0f}; /* cool and dim, no highlight */
    const float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    lux_shape_sink sink = lux_shape_sink_lux(ctx);

    lux_clear_color(ctx, 0.08f, 0.09f, 0.12f, 1.0f);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_CULL_FACE);

    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 40.0f, (float)WIDTH / (float)HEIGHT, 1.0f, 30.0f);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_look_atf(ctx, 0.0f, 2.2f, 8.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);

    lux_enable(ctx, LUX_LIGHTING);
    lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, global_ambient);
    lux_enable(ctx, LUX_LIGHT0);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_DIFFUSE, key_color);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_SPECULAR, key_color);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, key_pos);
    lux_enable(ctx, (LUX_LIGHT0 + 1));
    lux_lightfv(ctx, (LUX_LIGHT0 + 1), LUX_DIFFUSE, fill_diffuse);
    lux_lightfv(ctx, (LUX_LIGHT0 + 1), LUX_SPECULAR, black);
    lux_lightfv(ctx, (LUX_LIGHT0 + 1), LUX_POSITION, fill_pos);

    /* red plastic sphere, left */
    material(ctx, LUX_PRESET_PLASTIC, 0.8f, 0.08f, 0.06f);
    lux_push_matrix(ctx);
    lux_translatef(ctx, -2.3f, 0.0f, 0.0f);
    (void)lux_shape_sphere(&sink, 1.0f, 48, 24);
    lux_pop_matrix(ctx);

    /* gold metal torus, middle, tilted towards the viewer */
    material(ctx, LUX_PRESET_METAL, 1.0f, 0.78f, 0.3f);
    lux_push_matrix(ctx);
    lux_rotatef(ctx, -60.0f, 1.0f, 0.0f, 0.0f);
    lux_rotatef(ctx, 20.0f, 0.0f, 1.0f, 0.0f);
    (void)lux_shape_torus(&sink, 0.3f, 0.8f, 24, 48);
    lux_pop_matrix(ctx);

    /* green matte cube, right */
    material(ctx, LUX_PRESET_MATTE, 0.2f, 0.65f, 0.25f);
    lux_push_matrix(ctx);
    lux_translatef(ctx, 2.3f, 0.0f, 0.0f);
    lux_rotatef(ctx, 30.0f, 0.0f, 1.0f, 0.0f);
    lux_rotatef(ctx, 20.0f, 1.0f, 0.0f, 0.0f);
    (void)lux_shape_cube(&sink, 1.5f);
    lux_pop_matrix(ctx);
}

int main(int argc, char **argv)
{
    const char *out = "demo.png";
    lux_desc desc;
    lux_context *ctx = NULL;
    void *mem = NULL, *color = NULL, *depth = NULL;
    char err[512];
    lux_status st;
    lux_enum e;
    int i, rc = 1;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc && argv[i + 1][0])
            out = argv[++i];
        else if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            usage(argv[0]);
            return 0;
        } else
            return usage(argv[0]);
    }
    memset(&desc, 0, sizeof desc);
    desc.width = WIDTH;
    desc.height = HEIGHT;
    desc.numeric = LUX_FLOAT;
    desc.format = LUX_RGBA8888;
    desc.depth_format = LUX_DEPTH32;
    mem = malloc(lux_context_size());
    color = malloc(lux_color_buffer_size(&desc));
    depth = malloc(lux_depth_buffer_size(&desc));
    if (!mem || !color || !depth) {
        fprintf(stderr, "lux-demo: out of memory\n");
        goto done;
    }
    desc.color = color;
    desc.depth = depth;
    st = lux_init(&ctx, mem, lux_context_size(), &desc);
    if (st != LUX_OK) {
        fprintf(stderr, "lux-demo: lux_init: %s\n", lux_status_string(st));
        goto done;
    }
    scene(ctx);
    st = lux_finish(ctx);
    e = lux_get_error(ctx);
    if (st != LUX_OK || e != LUX_NO_ERROR) {
        fprintf(stderr, "lux-demo: rendering failed: %s\n",
                st != LUX_OK ? lux_status_string(st) : lux_error_string(e));
        goto done;
    }
    if (lux_png_write(out, LUX_RGBA8888, color, 0, WIDTH, HEIGHT, err, sizeof err) != 0) {
        fprintf(stderr, "lux-demo: %s\n", err);
        goto done;
    }
    printf("lux-demo: wrote %s (%dx%d, %s pipeline)\n", out, WIDTH, HEIGHT, lux_numeric_name(ctx));
    rc = 0;
done:
    free(depth);
    free(color);
    free(mem);
    return rc;
}
