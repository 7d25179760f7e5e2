/* fw_bench: firmware variants that isolate the cost of a lit vertex and of a shaded pixel, for the
 * instruction counts of docs/embedded.md (`make cross-report`, counted by embedded/insn-count.c).
 *
 * Every experiment renders one whole frame in the bunny's configuration (320x240 RGB565, 16-bit
 * depth, bands of 12 rows, fixed point) between fw_mark_begin() and fw_mark_end(), and prints a line
 * "bench NAME COUNT" after it; the plugin writes one "window N" line per frame, in the same order.
 * Each quantity is measured at two sizes and the difference divided by the difference in size, so
 * everything a frame costs regardless of size (clears, bands, calls) cancels:
 *   vertex-*  N vertices as degenerate triangles (three vertices at one point, three normals):
 *             every vertex is transformed and lit, no pixel is drawn;
 *   pixel-*   one Gouraud quad, depth-tested, unlit, covering every row of the screen from column 0
 *             to about W (COUNT = the pixels drawn, counted in the flush callback outside the
 *             counting window): the per-row work is the same at both widths, so the difference is
 *             per pixel. pixel-affine: screen-aligned, constant w (affine interpolation);
 *             pixel-perspective: turned 60 degrees about the vertical axis under a perspective
 *             projection, so w changes along every row (perspective-correct interpolation). */
#include <stddef.h>
#include <stdint.h>

#include <lux/lux.h>

#include "fw.h"

#define FW_WIDTH 320
#define FW_HEIGHT 240
#define FW_BAND_ROWS 12
#define FW_MAX_VERTICES 3000
#define FW_WORK_BYTES (96u * 1024u)

static union { uint64_t align; unsigned char bytes[LUX_CONTEXT_SIZE_MAX]; } fw_context_mem;
static union { uint64_t align; unsigned char bytes[FW_WORK_BYTES]; } fw_work;
static uint16_t fw_color_band[FW_BAND_ROWS * FW_WIDTH];
static uint16_t fw_depth_band[FW_BAND_ROWS * FW_WIDTH];
static lux_fixed fw_positions[FW_MAX_VERTICES * 3];
static lux_fixed fw_normals[FW_MAX_VERTICES * 3];

/* Unit normals facing the viewer more or less (all components folded to S15.16 at compile time). */
static const lux_fixed fw_unit_normals[8][3] = {
    { 0, 0, LUX_FX(1.0) },
    { LUX_FX(0.6), 0, LUX_FX(0.8) },
    { 0, LUX_FX(0.6), LUX_FX(0.8) },
    { LUX_FX(-0.6), 0, LUX_FX(0.8) },
    { 0, LUX_FX(-0.6), LUX_FX(0.8) },
    { LUX_FX(0.48), LUX_FX(0.6), LUX_FX(0.64) },
    { LUX_FX(-0.48), LUX_FX(0.6), LUX_FX(0.64) },
    { LUX_FX(0.36), LUX_FX(-0.48), LUX_FX(0.8) },
};

static int fw_failed;
static uint32_t fw_drawn;     /* pixels not of the clear colour (0) in the last frame */

static void fw_count_flush(void *user, const lux_band *band)
{
    const unsigned char *row = band->color;
    (void)user;
    fw_mark_pause();
    for (int r = 0; r < band->rows; r++, row += band->color_stride) {
        const uint16_t *px = (const uint16_t *)(const void *)row;
        for (int x = 0; x < band->width; x++)
            fw_drawn += px[x] != 0u;
    }
    fw_mark_resume();
}

static void fw_check(lux_context *ctx, const char *where)
{
    lux_enum error = lux_get_error(ctx);
    if (error != LUX_NO_ERROR) {
        fw_write("fw-bench: FAILED: ");
        fw_write(where);
        fw_write(": ");
        fw_write(lux_error_string(error));
        fw_write("\n");
        fw_failed = 1;
    }
}

static void fw_label(const char *name, uint32_t count)
{
    fw_write("bench ");
    fw_write(name);
    fw_write(" ");
    fw_write_u32(count);
    fw_write("\n");
}

static lux_context *fw_context(void)
{
    lux_desc desc = { 0 };
    lux_context *ctx = NULL;
    lux_status status;
    desc.width = FW_WIDTH;
    desc.height = FW_HEIGHT;
    desc.numeric = LUX_FIXED;
    desc.format = LUX_RGB565;
    desc.color = fw_color_band;
    desc.depth_format = LUX_DEPTH16;
    desc.depth = fw_depth_band;
    desc.band_rows = FW_BAND_ROWS;
    desc.work = fw_work.bytes;
    desc.work_size = sizeof fw_work.bytes;
    desc.flush = fw_count_flush;
    fw_drawn = 0;
    status = lux_init(&ctx, fw_context_mem.bytes, sizeof fw_context_mem.bytes, &desc);
    if (status != LUX_OK) {
        fw_write("fw-bench: FAILED: lux_init: ");
        fw_write(lux_status_string(status));
        fw_write("\n");
        fw_exit(1);
    }
    return ctx;
}

static void fw_frame_end(lux_context *ctx, const char *where)
{
    lux_status status = lux_finish(ctx);
    fw_mark_end();
    if (status != LUX_OK) {
        fw_write("fw-bench: FAILED: lux_finish: ");
        fw_write(where);
        fw_write("\n");
        fw_failed = 1;
    }
    fw_check(ctx, where);
}

static void fw_vec4(lux_fixed v[4], lux_fixed a, lux_fixed b, lux_fixed c, lux_fixed d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

/* Lights: `positional` adds what makes the equation expensive: a local light with attenuation and
 * a spot cone, and a local viewer. */
static void fw_lights(lux_context *ctx, int lights, int positional)
{
    lux_fixed v[4];
    if (lights == 0) {
        lux_disable(ctx, LUX_LIGHTING);
        return;
    }
    lux_enable(ctx, LUX_LIGHTING);
    fw_vec4(v, LUX_FX(0.7), LUX_FX(0.6), LUX_FX(0.5), LUX_FIXED_ONE);
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, v);
    fw_vec4(v, LUX_FX(0.5), LUX_FX(0.5), LUX_FX(0.5), LUX_FIXED_ONE);
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, v);
    lux_materialx(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, LUX_FX(24.0));
    lux_light_modelx(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, positional ? LUX_FIXED_ONE : 0);
    for (int i = 0; i < LUX_MAX_LIGHTS; i++) {
        lux_enum light = (lux_enum)(LUX_LIGHT0 + i);
        if (i >= lights) {
            lux_disable(ctx, light);
            continue;
        }
        lux_enable(ctx, light);
        fw_vec4(v, LUX_FX(0.1) * (i + 1) / 8, LUX_FX(0.4), LUX_FX(0.3), LUX_FIXED_ONE);
        lux_lightxv(ctx, light, LUX_DIFFUSE, v);
        lux_lightxv(ctx, light, LUX_SPECULAR, v);
        if (positional) {
            fw_vec4(v, LUX_FX(1.0) * (i - 4), LUX_FX(2.0), LUX_FX(6.0), LUX_FIXED_ONE);
            lux_lightxv(ctx, light, LUX_POSITION, v);
            fw_vec4(v, -LUX_FX(0.1) * (i - 4), LUX_FX(-0.3), LUX_FX(-0.95), 0);
            lux_lightxv(ctx, light, LUX_SPOT_DIRECTION, v);
            lux_lightx(ctx, light, LUX_SPOT_CUTOFF, LUX_FX(60.0));
            lux_lightx(ctx, light, LUX_SPOT_EXPONENT, LUX_FX(8.0));
            lux_lightx(ctx, light, LUX_LINEAR_ATTENUATION, LUX_FX(0.05));
            lux_lightx(ctx, light, LUX_QUADRATIC_ATTENUATION, LUX_FX(0.01));
        } else {
            fw_vec4(v, LUX_FX(0.1) * (i - 4), LUX_FX(0.5), LUX_FX(0.8), 0);
            lux_lightxv(ctx, light, LUX_POSITION, v);
        }
    }
}

/* One frame of `count` lit vertices (count a multiple of 3) and no pixels. */
static void fw_vertex_frame(const char *name, int lights, int positional, int count)
{
    lux_context *ctx = fw_context();
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_perspectivex(ctx, LUX_FX(45.0), LUX_FX(4.0 / 3.0), LUX_FX(1.0), LUX_FX(50.0));
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    fw_lights(ctx, lights, positional);
    lux_translatex(ctx, 0, 0, LUX_FX(-10.0));
    lux_rotatex(ctx, LUX_FX(20.0), LUX_FIXED_ONE, LUX_FIXED_ONE, 0);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_vertex_pointer(ctx, 3, LUX_FIXED_TYPE, 0, fw_positions);
    lux_normal_pointer(ctx, LUX_FIXED_TYPE, 0, fw_normals);
    fw_check(ctx, name);
    fw_mark_begin();
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, count);
    fw_frame_end(ctx, name);
    if (fw_drawn != 0u) {
        fw_write("fw-bench: FAILED: degenerate triangles drew pixels\n");
        fw_failed = 1;
    }
    fw_label(name, (uint32_t)count);
}

/* One frame with a Gouraud quad from column 0 to about `width`, over every row; `perspective`:
 * turned about the vertical axis under a perspective projection. */
static void fw_pixel_frame(const char *name, int width, int perspective)
{
    lux_context *ctx = fw_context();
    lux_fixed x0, x1, y0, y1;
    lux_matrix_mode(ctx, LUX_PROJECTION);
    if (perspective) {
        /* Eye at the origin looking down -z; the quad's plane is turned 60 degrees about y at
         * depth 10 (S15.16 range: everything here is within +-100). Its vertical edges stay
         * vertical on screen, and y +-40 overshoots the view (clipped), so every row is covered. */
        lux_perspectivex(ctx, LUX_FX(45.0), LUX_FX(4.0 / 3.0), LUX_FX(1.0), LUX_FX(100.0));
        lux_matrix_mode(ctx, LUX_MODELVIEW);
        lux_load_identity(ctx);
        lux_translatex(ctx, 0, 0, LUX_FX(-10.0));
        lux_rotatex(ctx, LUX_FX(60.0), 0, LUX_FIXED_ONE, 0);
        x0 = LUX_FX(-40.0);
        x1 = width >= FW_WIDTH ? LUX_FX(40.0) : LUX_FX(0.0);
        y0 = LUX_FX(-40.0);
        y1 = LUX_FX(40.0);
    } else {
        lux_orthox(ctx, 0, FW_WIDTH * LUX_FIXED_ONE, 0, FW_HEIGHT * LUX_FIXED_ONE, -LUX_FIXED_ONE,
                   LUX_FIXED_ONE);
        lux_matrix_mode(ctx, LUX_MODELVIEW);
        lux_load_identity(ctx);
        x0 = 0;
        x1 = (lux_fixed)width * LUX_FIXED_ONE;
        y0 = 0;
        y1 = FW_HEIGHT * LUX_FIXED_ONE;
    }
    lux_enable(ctx, LUX_DEPTH_TEST);
    fw_check(ctx, name);
    fw_mark_begin();
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_begin(ctx, LUX_QUADS);
    lux_color4x(ctx, LUX_FIXED_ONE, 0, 0, LUX_FIXED_ONE);
    lux_vertex3x(ctx, x0, y0, 0);
    lux_color4x(ctx, 0, LUX_FIXED_ONE, 0, LUX_FIXED_ONE);
    lux_vertex3x(ctx, x1, y0, perspective ? 0 : LUX_FX(0.5));
    lux_color4x(ctx, 0, 0, LUX_FIXED_ONE, LUX_FIXED_ONE);
    lux_vertex3x(ctx, x1, y1, 0);
    lux_color4x(ctx, LUX_FIXED_ONE, LUX_FIXED_ONE, LUX_FIXED_ONE, LUX_FIXED_ONE);
    lux_vertex3x(ctx, x0, y1, perspective ? 0 : LUX_FX(-0.5));
    lux_end(ctx);
    fw_frame_end(ctx, name);
    fw_label(name, fw_drawn);
}

int main(void)
{
    static const struct { const char *name; int lights, positional; } configs[] = {
        { "vertex-unlit", 0, 0 },
        { "vertex-1-directional", 1, 0 },
        { "vertex-8-directional", 8, 0 },
        { "vertex-1-spot", 1, 1 },
        { "vertex-8-spot", 8, 1 },
    };
    static const int counts[2] = { 300, FW_MAX_VERTICES };

    /* Degenerate triangles on a grid in the view: one position, three different normals. */
    for (int i = 0; i < FW_MAX_VERTICES; i++) {
        int t = i / 3;
        fw_positions[i * 3 + 0] = (lux_fixed)((t % 32) - 16) * (LUX_FIXED_ONE / 4);
        fw_positions[i * 3 + 1] = (lux_fixed)((t / 32) % 32 - 16) * (LUX_FIXED_ONE / 5);
        fw_positions[i * 3 + 2] = (lux_fixed)(t % 7) * (LUX_FIXED_ONE / 8);
        for (int k = 0; k < 3; k++)
            fw_normals[i * 3 + k] = fw_unit_normals[i % 8][k];
    }
    if (lux_work_size(&(lux_desc){ .width = FW_WIDTH, .height = FW_HEIGHT, .band_rows = FW_BAND_ROWS },
                      FW_MAX_VERTICES / 3) > FW_WORK_BYTES) {
        fw_write("fw-bench: FAILED: FW_WORK_BYTES too small\n");
        return 1;
    }
    for (size_t c = 0; c < sizeof configs / sizeof configs[0]; c++)
        for (int k = 0; k < 2; k++)
            fw_vertex_frame(configs[c].name, configs[c].lights, configs[c].positional, counts[k]);
    fw_pixel_frame("pixel-affine", 160, 0);
    fw_pixel_frame("pixel-affine", 320, 0);
    fw_pixel_frame("pixel-perspective", 160, 1);
    fw_pixel_frame("pixel-perspective", 320, 1);
    fw_write(fw_failed ? "fw-bench: FAILED\n" : "fw-bench: done\n");
    return fw_failed;
}
