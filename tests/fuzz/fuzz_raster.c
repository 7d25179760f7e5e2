/* Fuzz target: bytes -> a configuration and a sequence of lux API calls (enables, depth function,
 * culling, shading, matrices, lights, materials, viewports, clears, begin/end with every primitive
 * type and extreme coordinates, client arrays, finish).
 *
 * The same calls go to three contexts of one numeric, format and size: immediate, banded (desc.band_rows)
 * and tiled on a job runner (desc.jobs). Findings (abort):
 *   - a guard byte around any buffer changed (a write outside what lux was given), or a sanitizer
 *     report, or a hang (libFuzzer's -timeout);
 *   - the three contexts disagree on an error code, or on a pixel of a finished frame (lux.h: "the
 *     bytes are identical to the immediate mode's, whatever the band height or thread count").
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "rb.h"

#define NCTX 3
#define MAX_VERTS 96

typedef struct reader {
    const uint8_t *p;
    size_t n;
} reader;

static unsigned u8(reader *r)
{
    if (!r->n) return 0;
    r->n--;
    return *r->p++;
}
static unsigned u16(reader *r) { unsigned a = u8(r); return a | (u8(r) << 8); }
static uint32_t u32(reader *r) { uint32_t a = u16(r); return a | ((uint32_t)u16(r) << 16); }

static float rfloat(reader *r)
{
    static const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 2.0f, 1e-30f, -1e-30f, 1e30f, -1e30f,
                                    3.4e38f, -3.4e38f, 32767.0f, -32768.0f, 65536.0f, 1e-45f, NAN, INFINITY,
                                    -INFINITY, 180.0f, 90.0f, 128.0f};
    unsigned k = u8(r);
    if (k < 128) return ((float)(int)u16(r) - 32768.0f) / 512.0f; /* -64 .. 64 */
    if (k < 200) return special[k % (sizeof special / sizeof special[0])];
    uint32_t bits = u32(r);
    float f;
    memcpy(&f, &bits, 4);
    return f;
}

static lux_fixed rfixed(reader *r)
{
    static const lux_fixed special[] = {0, 1, -1, LUX_FIXED_ONE, -LUX_FIXED_ONE, 0x8000, INT32_MAX,
                                        INT32_MIN, -INT32_MAX, 180 << 16, 90 << 16, 128 << 16};
    unsigned k = u8(r);
    if (k < 128) return (lux_fixed)(((int32_t)u16(r) - 32768) * 128); /* -64 .. 64 */
    if (k < 200) return special[k % (sizeof special / sizeof special[0])];
    return (lux_fixed)u32(r);
}

static lux_enum renum(reader *r, const lux_enum *list, size_t n)
{
    unsigned k = u8(r);
    if (k == 255) return (lux_enum)u16(r); /* anything, mostly invalid */
    return list[k % n];
}
#define ENUM(r, list) renum((r), (list), sizeof(list) / sizeof((list)[0]))

static const lux_enum caps[] = {LUX_CULL_FACE, LUX_LIGHTING, LUX_COLOR_MATERIAL, LUX_DEPTH_TEST, LUX_NORMALIZE,
                                LUX_DITHER, LUX_RESCALE_NORMAL, LUX_LIGHT0, LUX_LIGHT0 + 1, LUX_LIGHT0 + 7,
                                LUX_PHONG_SPECULAR, LUX_AFFINE};
static const lux_enum prims[] = {LUX_TRIANGLES, LUX_TRIANGLE_STRIP, LUX_TRIANGLE_FAN, LUX_QUADS, LUX_QUAD_STRIP,
                                 LUX_POLYGON};
static const lux_enum funcs[] = {LUX_NEVER, LUX_LESS, LUX_EQUAL, LUX_LEQUAL, LUX_GREATER, LUX_NOTEQUAL,
                                 LUX_GEQUAL, LUX_ALWAYS};
static const lux_enum faces[] = {LUX_FRONT, LUX_BACK, LUX_FRONT_AND_BACK};
static const lux_enum lights[] = {LUX_LIGHT0, LUX_LIGHT0 + 1, LUX_LIGHT0 + 2, LUX_LIGHT0 + 7};
static const lux_enum lparams[] = {LUX_AMBIENT, LUX_DIFFUSE, LUX_SPECULAR, LUX_POSITION, LUX_SPOT_DIRECTION,
                                   LUX_SPOT_EXPONENT, LUX_SPOT_CUTOFF, LUX_CONSTANT_ATTENUATION,
                                   LUX_LINEAR_ATTENUATION, LUX_QUADRATIC_ATTENUATION};
static const lux_enum mparams[] = {LUX_AMBIENT, LUX_DIFFUSE, LUX_SPECULAR, LUX_EMISSION, LUX_SHININESS,
                                   LUX_AMBIENT_AND_DIFFUSE};
static const lux_enum models[] = {LUX_LIGHT_MODEL_AMBIENT, LUX_LIGHT_MODEL_LOCAL_VIEWER, LUX_LIGHT_MODEL_TWO_SIDE};

typedef struct fuzz_state {
    rb_fb fb[NCTX];
    int overflow[NCTX];    /* the recording of the current frame overflowed */
    unsigned ops;
} fuzz_state;

static void die(const char *what, unsigned op)
{
    fprintf(stderr, "fuzz_raster: %s (after operation %u)\n", what, op);
    abort();
}

static void compare_two(fuzz_state *s, int i, int j)
{
    const lux_desc *d = &s->fb[0].desc;
    int w = d->width;
    uint8_t *a = (uint8_t *)malloc((size_t)w * 4), *b = (uint8_t *)malloc((size_t)w * 4);
    if (!a || !b) abort();
    for (int y = 0; y < d->height; y++) {
        lux_format_to_rgba8(d->format, rb_frame(&s->fb[i]) + (size_t)y * (size_t)d->color_stride, 0, w, 1, a, 0);
        lux_format_to_rgba8(d->format, rb_frame(&s->fb[j]) + (size_t)y * (size_t)d->color_stride, 0, w, 1, b, 0);
        for (int x = 0; x < w; x++)
            if (memcmp(a + 4 * x, b + 4 * x, 4) != 0) {
                fprintf(stderr, "fuzz_raster: %dx%d format %s: pixel (%d, %d) is %u,%u,%u,%u in context %d, "
                        "%u,%u,%u,%u in context %d (0 immediate, 1 banded, 2 tiled)\n", w, d->height,
                        lux_format_name(d->format), x, y, a[4 * x], a[4 * x + 1], a[4 * x + 2], a[4 * x + 3], i,
                        b[4 * x], b[4 * x + 1], b[4 * x + 2], b[4 * x + 3], j);
                die("frames differ between immediate, banded and tiled rendering", s->ops);
            }
    }
    free(a);
    free(b);
}

/* Pixels of the finished frames must agree (expanded to RGBA8888: a byte comparison would see
 * the unused bits of MONO1 rows). An overflowed recording renders the triangles that fitted: then
 * only the two deferred contexts (same records, same capacity) must agree. */
static void compare_frames(fuzz_state *s)
{
    if (s->overflow[1] != s->overflow[2]) die("only one of the deferred contexts overflowed its work memory", s->ops);
    if (!s->overflow[1]) { compare_two(s, 0, 1); compare_two(s, 0, 2); }
    else compare_two(s, 1, 2);
}

static void finish_all(fuzz_state *s)
{
    lux_status st[NCTX];
    for (int k = 0; k < NCTX; k++) {
        st[k] = lux_finish(s->fb[k].ctx);
        if (st[k] == LUX_ERR_WORK) s->overflow[k] = 1;
    }
    int finished = st[0] == LUX_OK;
    for (int k = 1; k < NCTX; k++) {
        lux_status norm = st[k] == LUX_ERR_WORK ? LUX_OK : st[k];
        if (norm != st[0]) die("lux_finish status differs between the contexts", s->ops);
    }
    for (int k = 0; k < NCTX; k++)
        if (!rb_guards_ok(&s->fb[k], "fuzz_raster")) die("a guard byte was overwritten", s->ops);
    if (!finished) return;
    compare_frames(s);
    for (int k = 0; k < NCTX; k++) {
        s->overflow[k] = 0;
        /* a new frame: the banded context starts black with depth 1, so every context clears both,
         * with depth writes on (a clear keeps the depth under lux_depth_mask(0), as GL's: the
         * immediate context then kept the last frame's, which a band cannot) */
        lux_depth_mask(s->fb[k].ctx, 1);
        lux_clear(s->fb[k].ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    }
}

/* One operation on every context, with the same arguments. */
#define ALL(call) do { for (int k_ = 0; k_ < NCTX; k_++) { lux_context *ctx = s->fb[k_].ctx; call; } } while (0)

static void one_op(fuzz_state *s, reader *r)
{
    unsigned op = u8(r) % 20;
    switch (op) {
    case 0: { lux_enum c = ENUM(r, caps); int on = (int)(u8(r) & 1);
        ALL(on ? lux_enable(ctx, c) : lux_disable(ctx, c)); break; }
    case 1: { lux_enum f = ENUM(r, funcs); ALL(lux_depth_func(ctx, f)); break; }
    case 2: { lux_enum f = ENUM(r, faces); unsigned w = u8(r);
        ALL(lux_cull_face(ctx, f)); ALL(lux_front_face(ctx, w & 1 ? LUX_CW : LUX_CCW)); break; }
    case 3: { unsigned m = u8(r); ALL(lux_shade_model(ctx, m & 1 ? LUX_FLAT : LUX_SMOOTH)); break; }
    case 4: { unsigned m = u8(r); ALL(lux_matrix_mode(ctx, m & 1 ? LUX_PROJECTION : LUX_MODELVIEW)); break; }
    case 5: { /* a matrix operation */
        unsigned k = u8(r) % 14;
        float f[16];
        lux_fixed x[16];
        int fx = (int)(k & 1);
        for (int i = 0; i < 16; i++) { if (fx) x[i] = rfixed(r); else f[i] = rfloat(r); }
        if (k < 2) { if (fx) ALL(lux_load_matrixx(ctx, x)); else ALL(lux_load_matrixf(ctx, f)); }
        else if (k < 4) { if (fx) ALL(lux_mult_matrixx(ctx, x)); else ALL(lux_mult_matrixf(ctx, f)); }
        else if (k < 6) { if (fx) ALL(lux_translatex(ctx, x[0], x[1], x[2])); else ALL(lux_translatef(ctx, f[0], f[1], f[2])); }
        else if (k < 8) { if (fx) ALL(lux_rotatex(ctx, x[0], x[1], x[2], x[3])); else ALL(lux_rotatef(ctx, f[0], f[1], f[2], f[3])); }
        else if (k < 10) { if (fx) ALL(lux_scalex(ctx, x[0], x[1], x[2])); else ALL(lux_scalef(ctx, f[0], f[1], f[2])); }
        else if (k == 10) ALL(lux_frustumf(ctx, f[0], f[1], f[2], f[3], f[4], f[5]));
        else if (k == 11) ALL(lux_orthox(ctx, x[0], x[1], x[2], x[3], x[4], x[5]));
        else if (k == 12) ALL(lux_perspectivef(ctx, f[0], f[1], f[2], f[3]));
        else ALL(lux_look_atx(ctx, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]));
        break; }
    case 6: { unsigned k = u8(r) % 3;
        if (k == 0) ALL(lux_load_identity(ctx)); else if (k == 1) ALL(lux_push_matrix(ctx)); else ALL(lux_pop_matrix(ctx));
        break; }
    case 7: { /* a light parameter */
        lux_enum l = ENUM(r, lights), p = ENUM(r, lparams);
        int fx = (int)(u8(r) & 1);
        float f[4]; lux_fixed x[4];
        for (int i = 0; i < 4; i++) { f[i] = rfloat(r); x[i] = rfixed(r); }
        if (fx) ALL(lux_lightxv(ctx, l, p, x)); else ALL(lux_lightfv(ctx, l, p, f));
        break; }
    case 8: { /* a material parameter */
        lux_enum fc = ENUM(r, faces), p = ENUM(r, mparams);
        int fx = (int)(u8(r) & 1);
        float f[4]; lux_fixed x[4];
        for (int i = 0; i < 4; i++) { f[i] = rfloat(r); x[i] = rfixed(r); }
        if (fx) ALL(lux_materialxv(ctx, fc, p, x)); else ALL(lux_materialfv(ctx, fc, p, f));
        break; }
    case 9: { lux_enum p = ENUM(r, models);
        float f[4]; for (int i = 0; i < 4; i++) f[i] = rfloat(r);
        ALL(lux_light_modelfv(ctx, p, f)); break; }
    case 10: { float c[4]; for (int i = 0; i < 4; i++) c[i] = rfloat(r);
        if (u8(r) & 1) ALL(lux_color4f(ctx, c[0], c[1], c[2], c[3]));
        else { unsigned char b[4] = {(unsigned char)u8(r), (unsigned char)u8(r), (unsigned char)u8(r), (unsigned char)u8(r)};
               ALL(lux_color4ub(ctx, b[0], b[1], b[2], b[3])); }
        break; }
    case 11: { float n[3]; for (int i = 0; i < 3; i++) n[i] = rfloat(r); ALL(lux_normal3f(ctx, n[0], n[1], n[2])); break; }
    case 12: case 13: case 14: { /* a primitive */
        lux_enum m = ENUM(r, prims);
        unsigned nv = u8(r) % MAX_VERTS;
        int end = u8(r) != 0xEE;
        ALL(lux_begin(ctx, m));
        for (unsigned i = 0; i < nv && r->n; i++) {
            unsigned kind = u8(r);
            if (kind & 0x80) { float c[4]; for (int j = 0; j < 4; j++) c[j] = rfloat(r) ; ALL(lux_color4f(ctx, c[0], c[1], c[2], c[3])); }
            if (kind & 0x40) { lux_fixed n[3]; for (int j = 0; j < 3; j++) n[j] = rfixed(r); ALL(lux_normal3x(ctx, n[0], n[1], n[2])); }
            switch (kind & 3) {
            case 0: { float a = rfloat(r), b = rfloat(r); ALL(lux_vertex2f(ctx, a, b)); break; }
            case 1: { float a = rfloat(r), b = rfloat(r), c = rfloat(r); ALL(lux_vertex3f(ctx, a, b, c)); break; }
            case 2: { float v[4]; for (int j = 0; j < 4; j++) v[j] = rfloat(r); ALL(lux_vertex4f(ctx, v[0], v[1], v[2], v[3])); break; }
            default: { lux_fixed v[4]; for (int j = 0; j < 4; j++) v[j] = rfixed(r);
                if (kind & 4) v[3] = LUX_FIXED_ONE;
                ALL(lux_vertex4x(ctx, v[0], v[1], v[2], v[3])); break; }
            }
        }
        if (end) ALL(lux_end(ctx));
        break; }
    case 15: { int v[4]; for (int i = 0; i < 4; i++) { unsigned k = u8(r); v[i] = k < 200 ? (int)(k % 80) - 20 : (int)u32(r); }
        ALL(lux_viewport(ctx, v[0], v[1], v[2], v[3])); break; }
    case 16: { float c[4]; for (int i = 0; i < 4; i++) c[i] = rfloat(r);
        float z = rfloat(r); unsigned m = u8(r);
        lux_bitfield mask = (m & 1 ? LUX_COLOR_BUFFER_BIT : 0u) | (m & 2 ? LUX_DEPTH_BUFFER_BIT : 0u) | (m == 0xFF ? 1u : 0u);
        ALL(lux_clear_color(ctx, c[0], c[1], c[2], c[3])); ALL(lux_clear_depth(ctx, z)); ALL(lux_clear(ctx, mask));
        break; }
    case 17: { /* client arrays: data from the input, indices in range (the caller's duty) */
        enum { N = 24 };
        float vf[N * 4], nf[N * 3], cf[N * 4];
        uint16_t idx[3 * N];
        unsigned fl = u8(r);
        for (int i = 0; i < N * 4; i++) { vf[i] = rfloat(r); cf[i] = (float)(u8(r)) / 200.0f; }
        for (int i = 0; i < N * 3; i++) nf[i] = (float)((int)u8(r) - 128) / 64.0f;
        for (int i = 0; i < 3 * N; i++) idx[i] = (uint16_t)(u8(r) % N);
        lux_enum m = ENUM(r, prims);
        int count = (int)(u8(r) % (3 * N));
        int size = 2 + (int)(fl % 3);
        ALL(lux_vertex_pointer(ctx, size, LUX_FLOAT_TYPE, 16, vf));
        ALL(lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, nf));
        ALL(lux_color_pointer(ctx, 4, LUX_FLOAT_TYPE, 0, cf));
        ALL(lux_enable_client_state(ctx, LUX_VERTEX_ARRAY));
        if (fl & 8) ALL(lux_enable_client_state(ctx, LUX_NORMAL_ARRAY)); else ALL(lux_disable_client_state(ctx, LUX_NORMAL_ARRAY));
        if (fl & 16) ALL(lux_enable_client_state(ctx, LUX_COLOR_ARRAY)); else ALL(lux_disable_client_state(ctx, LUX_COLOR_ARRAY));
        if (fl & 32) ALL(lux_draw_elements(ctx, m, count, LUX_UNSIGNED_SHORT, idx));
        else ALL(lux_draw_arrays(ctx, m, 0, count > N ? N : count));
        ALL(lux_disable_client_state(ctx, LUX_VERTEX_ARRAY));
        ALL(lux_disable_client_state(ctx, LUX_NORMAL_ARRAY));
        ALL(lux_disable_client_state(ctx, LUX_COLOR_ARRAY));
        break; }
    case 18: { unsigned k = u8(r);
        if (k & 1) ALL(lux_depth_mask(ctx, (int)(k & 2)));
        else { lux_enum f = ENUM(r, faces), p = ENUM(r, mparams); ALL(lux_color_material(ctx, f, p)); }
        break; }
    default: finish_all(s); break;
    }
    /* the contexts agree on the error of every call */
    lux_enum e0 = lux_get_error(s->fb[0].ctx);
    for (int k = 1; k < NCTX; k++)
        if (lux_get_error(s->fb[k].ctx) != e0) die("the error code differs between the contexts", s->ops);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const lux_format formats[] = {LUX_RGBA8888, LUX_RGB888, LUX_RGB565, LUX_RGB565BE, LUX_RGB332, LUX_GRAY8, LUX_MONO1};
    static const lux_depth_format depths[] = {LUX_DEPTH32, LUX_DEPTH16, LUX_DEPTH_NONE};
    reader r = {data, size};
    fuzz_state *s = (fuzz_state *)calloc(1, sizeof *s);
    if (!s) return 0;
    unsigned c0 = u8(&r), c1 = u8(&r), c2 = u8(&r), c3 = u8(&r);
    rb_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.numeric = c0 & 1 ? LUX_FIXED : LUX_FLOAT;
    cfg.format = formats[(c0 >> 1) % 7];
    cfg.depth_format = depths[(c0 >> 4) % 3];
    cfg.width = 1 + (int)(c1 % 40);
    cfg.height = 2 + (int)(c2 % 39); /* at least 2, so that bands of fewer rows exist */
    cfg.work_triangles = 1 + (c3 & 0x3f) * 16;
    rb_config band = cfg, tiles = cfg;
    band.band_rows = 1 + (int)((c3 >> 6) + (c2 >> 3)) % (cfg.height - 1);
    tiles.jobs.run = rb_run_serial;
    tiles.jobs.threads = 2 + (int)(c1 >> 7);
    const rb_config *cf[NCTX] = {&cfg, &band, &tiles};
    for (int k = 0; k < NCTX; k++) {
        if (rb_open(&s->fb[k], cf[k]) != LUX_OK) die("lux_init failed on a valid configuration", 0);
        lux_clear(s->fb[k].ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
        rb_window_coords(s->fb[k].ctx, cfg.width, cfg.height);
    }
    while (r.n && s->ops < 4000) {
        one_op(s, &r);
        s->ops++;
    }
    for (int k = 0; k < NCTX; k++) {
        lux_end(s->fb[k].ctx); /* close an open primitive, if any */
        lux_get_error(s->fb[k].ctx);
    }
    finish_all(s);
    for (int k = 0; k < NCTX; k++) rb_close(&s->fb[k]);
    free(s);
    return 0;
}
