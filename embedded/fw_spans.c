/* fw_spans: the RGB565 span loops with a 16-bit depth buffer (on a Cortex-M0+ the Armv6-M assembly
 * of lib/raster/raster.c) against the host's bytes, for `make test-cross`.
 *
 * Thousands of small random Gouraud triangles, unlit, at random sub-pixel positions and depths
 * under an orthographic projection (window = object coordinates), drawn into a 90 x 64 RGB565 frame
 * with the depth test LESS and then LEQUAL; every third triangle is drawn again with other colours
 * at the same depth, so that the two functions differ exactly where depths are equal; a third pass
 * (LESS) draws them into a viewport inside the frame, whose sides cut the boxes of the triangles
 * that reach past it, and a fourth (LESS) records them and draws them in bands of 5 rows, so that
 * most triangles continue in a second band from the set-up the first left (the colour bands put
 * together into the frame). The program prints the FNV-1a hash of the colour and depth buffers
 * after each pass; the same source on the
 * host (fw-spans-host) must print the same. The bunny frame (fw_scene.c) takes the LESS loop only,
 * and its rows (640 bytes) are whole blocks of the clears' store-multiple loop. */
#include <stddef.h>
#include <stdint.h>

#include <lux/lux.h>

#include "fw.h"

#define FW_W 90 /* rows of 180 bytes: the clears' block loop and its remainder loops */
#define FW_H 64
#define FW_TRIANGLES 3000

static union { uint64_t align; unsigned char bytes[LUX_CONTEXT_SIZE_MAX]; } fw_context_mem;
/* the banded pass: bands of FW_BAND_ROWS rows (5: most triangles reach into a second band, whose
 * rows continue the set-up of the band before), the recorded frame, the frame put together */
#define FW_BAND_ROWS 5
#define FW_WORK_BYTES (600u * 1024u)
static union { uint64_t align; unsigned char bytes[FW_WORK_BYTES]; } fw_work;
static uint16_t fw_color_band[FW_W * FW_BAND_ROWS];
static uint16_t fw_depth_band[FW_W * FW_BAND_ROWS];
static int fw_band_next;
static uint16_t fw_color[FW_W * FW_H];
static uint16_t fw_depth[FW_W * FW_H];
static uint32_t fw_rng = 0x2545f491u;

static uint32_t fw_next(void) { return fw_xorshift32(&fw_rng); }

static uint64_t fw_hash_buffers(void)
{
    uint64_t h = 0xcbf29ce484222325ull;
    const unsigned char *bytes[2] = { (const unsigned char *)fw_color, (const unsigned char *)fw_depth };
    for (int b = 0; b < 2; b++)
        for (size_t i = 0; i < sizeof fw_color; i++) {
            h ^= bytes[b][i];
            h *= 0x100000001b3ull;
        }
    return h;
}

/* a coordinate in S15.16: `extent` pixels around `centre`, with a random fraction */
static lux_fixed fw_coord(int32_t centre, uint32_t extent)
{
    int32_t whole = centre + (int32_t)(fw_next() % (2u * extent + 1u)) - (int32_t)extent;
    return (lux_fixed)(whole * 65536 + (int32_t)(fw_next() & 0xffffu));
}

static void fw_pass(lux_context *ctx, lux_enum func)
{
    lux_depth_func(ctx, func);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    for (int t = 0; t < FW_TRIANGLES; t++) {
        /* most of them a few pixels across, as a dense mesh's; one in eight up to 24 */
        const uint32_t extent = (fw_next() & 7u) == 0u ? 12u : 1u + fw_next() % 4u;
        const int32_t cx = (int32_t)(fw_next() % FW_W), cy = (int32_t)(fw_next() % FW_H);
        lux_fixed v[3][3];
        for (int k = 0; k < 3; k++) {
            v[k][0] = fw_coord(cx, extent);
            v[k][1] = fw_coord(cy, extent);
            v[k][2] = (lux_fixed)(fw_next() % 117965u) - 58982; /* within -0.9 .. 0.9 */
        }
        for (int again = 0; again < (t % 3 == 0 ? 2 : 1); again++) {
            lux_begin(ctx, LUX_TRIANGLES);
            for (int k = 0; k < 3; k++) {
                const uint32_t c = fw_next();
                lux_color4ub(ctx, (uint8_t)c, (uint8_t)(c >> 8), (uint8_t)(c >> 16), 255);
                lux_vertex3x(ctx, v[k][0], v[k][1], v[k][2]);
            }
            lux_end(ctx);
        }
    }
}

/* the frame's desc: FW_W x FW_H fixed point, RGB565 with 16-bit depth in these buffers */
static lux_desc fw_desc(uint16_t *color, uint16_t *depth)
{
    lux_desc desc = { 0 };
    desc.width = FW_W;
    desc.height = FW_H;
    desc.numeric = LUX_FIXED;
    desc.format = LUX_RGB565;
    desc.color = color;
    desc.depth_format = LUX_DEPTH16;
    desc.depth = depth;
    return desc;
}

/* window = object coordinates (an orthographic projection of the frame), the depth test on */
static void fw_view(lux_context *ctx)
{
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_orthox(ctx, 0, LUX_FX(90.0), 0, LUX_FX(64.0), LUX_FX(-1.0), LUX_FX(1.0));
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_enable(ctx, LUX_DEPTH_TEST);
}

/* a band's rows into fw_color (fw_depth keeps the immediate passes' depth: bands start at 1) */
static void fw_flush(void *user, const lux_band *band)
{
    (void)user;
    const unsigned char *row = band->color;
    for (int r = 0; r < band->rows && band->y + r < FW_H; r++, row += band->color_stride)
        for (int x = 0; x < FW_W; x++) fw_color[(band->y + r) * FW_W + x] = ((const uint16_t *)(const void *)row)[x];
    fw_band_next = band->y + band->rows;
}

/* The LESS pass again in bands (deferred): 0, or 1 after printing why not */
static int fw_banded(void)
{
    lux_desc desc = fw_desc(fw_color_band, fw_depth_band);
    lux_context *ctx = NULL;
    desc.band_rows = FW_BAND_ROWS;
    desc.flush = fw_flush;
    desc.work = fw_work.bytes;
    desc.work_size = lux_work_size(&desc, 2u * FW_TRIANGLES);
    if (desc.work_size > sizeof fw_work.bytes || lux_color_buffer_size(&desc) > sizeof fw_color_band) {
        fw_write("fw-spans: FAILED: the banded pass's buffers are too small\n");
        return 1;
    }
    if (lux_init(&ctx, fw_context_mem.bytes, sizeof fw_context_mem.bytes, &desc) != LUX_OK) {
        fw_write("fw-spans: FAILED: lux_init (banded)\n");
        return 1;
    }
    fw_view(ctx);
    fw_pass(ctx, LUX_LESS);
    if (lux_finish(ctx) != LUX_OK || lux_get_error(ctx) != LUX_NO_ERROR || fw_band_next < FW_H) {
        fw_write("fw-spans: FAILED: the banded pass\n");
        return 1;
    }
    return 0;
}

int main(void)
{
    lux_desc desc = fw_desc(fw_color, fw_depth);
    lux_context *ctx = NULL;
    lux_status status = lux_init(&ctx, fw_context_mem.bytes, sizeof fw_context_mem.bytes, &desc);
    if (status != LUX_OK) {
        fw_write("fw-spans: FAILED: ");
        fw_write(lux_status_string(status));
        fw_write("\n");
        return 1;
    }
    fw_view(ctx);
    fw_pass(ctx, LUX_LESS);
    const uint64_t less = fw_hash_buffers();
    fw_pass(ctx, LUX_LEQUAL);
    const uint64_t lequal = fw_hash_buffers();
    /* a viewport inside the frame: the triangles that reach past it have their boxes cut to it,
     * which the whole-triangle loop of the M0+ must leave to the span loops (it relies on the
     * pixels just outside a box being outside the triangle) */
    lux_viewport(ctx, 10, 6, 70, 52);
    fw_pass(ctx, LUX_LESS);
    const uint64_t inner = fw_hash_buffers();
    if (lux_finish(ctx) != LUX_OK || lux_get_error(ctx) != LUX_NO_ERROR) {
        fw_write("fw-spans: FAILED: lux reported an error\n");
        return 1;
    }
    if (fw_banded()) return 1;
    const uint64_t banded = fw_hash_buffers();
    fw_write("fw-spans: less=");
    fw_write_hex64(less);
    fw_write(" lequal=");
    fw_write_hex64(lequal);
    fw_write(" inner=");
    fw_write_hex64(inner);
    fw_write(" banded=");
    fw_write_hex64(banded);
    fw_write(" checksum=");
    fw_write_hex64(less ^ (lequal * 0x100000001b3ull) ^ (inner * 0x9e3779b97f4a7c15ull) ^ (banded * 0xff51afd7ed558ccdull));
    fw_write("\n");
    return less == lequal; /* the passes must differ: equal depths exist */
}
