/* The bunny on a small display, the way a microcontroller draws it: fixed point, RGB565 in the
 * byte order SPI displays take (big-endian), 12-row bands of colour and 16-bit depth (15 KB in
 * all), each finished band sent to the display's own memory by the flush callback. Here the display
 * is simulated by an array; at the end its contents are written as a PNG, and the same frame
 * rendered at once (full frame) is compared with it byte for byte.
 *
 *   build/examples/display_bands [BUNNY.obj] [-o OUT.png]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lux/lux.h"
#include "lux/png.h"
#include "obj/lux_obj.h"

#define W 320
#define H 240
#define BAND 12

/* The display: 320x240 RGB565, big-endian, filled by "SPI transfers" of whole bands. */
typedef struct display {
    uint8_t ram[W * H * 2];
    int transfers;
} display;

static void send_band(void *user, const lux_band *b)
{
    display *d = (display *)user;
    /* a real driver would set the column/row window and DMA the rows; here: copy them */
    for (int r = 0; r < b->rows; r++)
        memcpy(d->ram + (size_t)(b->y + r) * W * 2, (const uint8_t *)b->color + (size_t)r * (size_t)b->color_stride, W * 2);
    d->transfers++;
}

static void draw_bunny(lux_context *ctx, const lux_obj_mesh *mesh)
{
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_perspectivex(ctx, LUX_FX(45), LUX_FX(4.0 / 3.0), LUX_FX(0.1), LUX_FX(100));
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    const lux_fixed light0[4] = {LUX_FX(1), LUX_FX(1), LUX_FX(1), 0};
    const lux_fixed light1[4] = {LUX_FX(-2), LUX_FX(2), LUX_FX(2), LUX_FX(1)};
    const lux_fixed blue[4] = {LUX_FX(0.6), LUX_FX(0.6), LUX_FX(0.9), LUX_FX(1)};
    const lux_fixed spec1[4] = {LUX_FX(0.3), LUX_FX(0.3), LUX_FX(0.3), LUX_FX(1)};
    lux_lightxv(ctx, LUX_LIGHT0, LUX_POSITION, light0);
    lux_lightxv(ctx, LUX_LIGHT1, LUX_POSITION, light1);
    lux_lightxv(ctx, LUX_LIGHT1, LUX_DIFFUSE, blue);
    lux_lightxv(ctx, LUX_LIGHT1, LUX_SPECULAR, spec1);
    lux_lightx(ctx, LUX_LIGHT1, LUX_QUADRATIC_ATTENUATION, LUX_FX(0.05));
    const lux_fixed copper[4] = {LUX_FX(0.8), LUX_FX(0.5), LUX_FX(0.3), LUX_FX(1)};
    const lux_fixed shine[4] = {LUX_FX(0.5), LUX_FX(0.5), LUX_FX(0.5), LUX_FX(1)};
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT_AND_DIFFUSE, copper);
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, shine);
    lux_materialx(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, LUX_FX(32));
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, LUX_LIGHT1);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_CULL_FACE);
    lux_enable(ctx, LUX_NORMALIZE);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    /* centre the bunny and scale its largest side to 2.5, 5 units in front of the eye */
    float size = 0, c[3];
    for (int i = 0; i < 3; i++) {
        float s = mesh->bounds_max[i] - mesh->bounds_min[i];
        if (s > size) size = s;
        c[i] = 0.5f * (mesh->bounds_max[i] + mesh->bounds_min[i]);
    }
    lux_translatex(ctx, 0, 0, LUX_FX(-5));
    lux_rotatex(ctx, LUX_FX(20), LUX_FIXED_ONE, 0, 0);
    lux_scalef(ctx, 2.5f / size, 2.5f / size, 2.5f / size);
    lux_translatef(ctx, -c[0], -c[1], -c[2]);
    lux_obj_draw(ctx, mesh, 0);
}

int main(int argc, char **argv)
{
    const char *obj = "examples/scenes/bunny.obj", *out = "display_bands.png";
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-o") && i + 1 < argc) out = argv[++i];
        else if (argv[i][0] != '-') obj = argv[i];
        else { fprintf(stderr, "usage: %s [BUNNY.obj] [-o OUT.png]\n", argv[0]); return 2; }
    }
    char err[256];
    lux_obj_mesh *mesh;
    if (lux_obj_load(obj, &mesh, err, sizeof err) != 0) { fprintf(stderr, "display_bands: %s\n", err); return 1; }

    /* the band buffers: all the pixel memory the renderer gets */
    static uint8_t band_color[W * BAND * 2];
    static uint16_t band_depth[W * BAND];
    static display disp;
    lux_desc desc;
    memset(&desc, 0, sizeof desc);
    desc.width = W;
    desc.height = H;
    desc.numeric = LUX_FIXED;
    desc.format = LUX_RGB565BE;
    desc.depth_format = LUX_DEPTH16;
    desc.color = band_color;
    desc.depth = band_depth;
    desc.band_rows = BAND;
    desc.flush = send_band;
    desc.user = &disp;
    /* records for every triangle (an upper bound: only the visible ones are kept) */
    size_t work_size = lux_work_size(&desc, (size_t)mesh->triangle_count + 1);
    void *work = malloc(work_size), *mem = malloc(lux_context_size());
    desc.work = work;
    desc.work_size = work_size;
    lux_context *ctx;
    lux_status st = lux_init(&ctx, mem, lux_context_size(), &desc);
    if (st != LUX_OK) { fprintf(stderr, "display_bands: lux_init: %s\n", lux_status_string(st)); return 1; }
    draw_bunny(ctx, mesh);
    st = lux_finish(ctx);
    if (st != LUX_OK || lux_get_error(ctx) != LUX_NO_ERROR) { fprintf(stderr, "display_bands: render failed\n"); return 1; }

    printf("memory: context %zu bytes, band colour %zu + depth %zu bytes (%d rows), work %zu bytes for %d triangles\n",
           lux_context_size(), lux_color_buffer_size(&desc), lux_depth_buffer_size(&desc), BAND, work_size,
           mesh->triangle_count);
    printf("bands sent to the display: %d\n", disp.transfers);

    /* the same frame at once, for comparison */
    lux_desc full = desc;
    uint8_t *fc = malloc((size_t)W * H * 2);
    uint16_t *fz = malloc((size_t)W * H * 2);
    full.color = fc;
    full.depth = fz;
    full.band_rows = 0;
    full.flush = NULL;
    full.work = NULL;
    full.work_size = 0;
    if (lux_init(&ctx, mem, lux_context_size(), &full) != LUX_OK) return 1;
    draw_bunny(ctx, mesh);
    lux_finish(ctx);
    int same = memcmp(fc, disp.ram, (size_t)W * H * 2) == 0;
    printf("identical to the full-frame render: %s\n", same ? "yes" : "NO");

    if (lux_png_write(out, LUX_RGB565BE, disp.ram, W * 2, W, H, err, sizeof err) != 0) {
        fprintf(stderr, "display_bands: %s\n", err);
        return 1;
    }
    printf("display_bands: wrote %s\n", out);
    free(fc); free(fz); free(work); free(mem);
    lux_obj_free(mesh);
    return same ? 0 : 1;
}
