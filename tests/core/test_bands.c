/* Band and tile rendering (issue 6): one scene rendered into the whole frame (immediate mode) and
 * again band by band (desc.band_rows 16, 7, 1, with desc.work of lux_work_size bytes) or tile by
 * tile on a job runner, assembled from the flush callbacks, must give the same bytes. For both
 * numerics and for several formats. Also the memory figures and the work-overflow report. */
#include "util.h"
#include "splitmix.h"
#include "lux_internal.h" /* lux__job_part */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BW 40
#define BH 37 /* not a multiple of any band height tried: the last band is short */

static union {
    uint64_t a;
    unsigned char b[LUX_CONTEXT_SIZE_MAX];
} mem;

typedef struct assembly {
    unsigned char frame[BH * BW * 4];
    int stride;
    int rows_seen[BH];
    int calls, bad_band;
    lux_format format;
    int band_rows;
    char why[160];
} assembly;

static void flush_cb(void *user, const lux_band *band)
{
    assembly *a = user;
    int r;
    a->calls++;
    if (band->width != BW || band->format != a->format || band->rows < 1 || band->y < 0 ||
        band->y + band->rows > BH || (a->band_rows > 0 && band->rows > a->band_rows) || band->color == NULL ||
        band->color_stride < a->stride) {
        if (!a->bad_band)
            snprintf(a->why, sizeof a->why, "band y %d rows %d width %d format %d stride %d", band->y, band->rows,
                     band->width, (int)band->format, band->color_stride);
        a->bad_band = 1;
        return;
    }
    for (r = 0; r < band->rows; r++) {
        memcpy(a->frame + (size_t)(band->y + r) * (size_t)a->stride,
               (const unsigned char *)band->color + (size_t)r * (size_t)band->color_stride, (size_t)a->stride);
        a->rows_seen[band->y + r]++;
    }
}

/* With long_list, the scene ends with a draw of more than 8192 indices, which threads split into
 * parts even to find its index range: a strip across the frame whose first vertices are named only
 * at the start of the list and whose last only at its end (between them its middle vertex repeated
 * LONG_REPEAT times, degenerate triangles that draw nothing). A part's range left out would light
 * too few vertices and the strip's ends would come out wrong. */
#define LONG_QUADS 8
#define LONG_REPEAT 8400 /* even: the strip's winding continues as without it */
/* The first byte at which two RGBA8888 frames of BW x BH differ, or -1 */
static int first_difference(const unsigned char *got, const unsigned char *ref)
{
    for (int i = 0; i < BW * BH * 4; i++)
        if (got[i] != ref[i]) return i;
    return -1;
}

static int long_list;

static int draw_long_list(lux_context *ctx, float y)
{
    static float pos[2 * (LONG_QUADS + 1) * 3];
    static uint32_t idx[2 * (LONG_QUADS + 1) + LONG_REPEAT];
    int i, n = 0, nv = 2 * (LONG_QUADS + 1);
    for (i = 0; i < nv; i++) {
        pos[3 * i] = -1.6f + 3.2f * (float)(i / 2) / LONG_QUADS;
        pos[3 * i + 1] = (i & 1) ? 0.5f : -0.2f;
        pos[3 * i + 2] = -0.3f * (float)(i / 2) / LONG_QUADS;
    }
    for (i = 0; i < nv / 2; i++) idx[n++] = (uint32_t)i;
    for (i = 0; i < LONG_REPEAT; i++) idx[n++] = (uint32_t)(nv / 2 - 1);
    for (i = nv / 2; i < nv; i++) idx[n++] = (uint32_t)i;
    lux_load_identity(ctx);
    lux_translatef(ctx, 0, y, -3);
    lux_normal3f(ctx, 0.2f, 0.1f, 1);
    lux_color4f(ctx, 0.3f, 0.8f, 0.5f, 1);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, pos);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_draw_elements(ctx, LUX_TRIANGLE_STRIP, n, LUX_UNSIGNED_INT, idx);
    lux_disable_client_state(ctx, LUX_VERTEX_ARRAY);
    return n - 2;
}

/* The scene: a clear, a lit and depth-tested mesh crossing every band boundary, a triangle
 * clipped by the near plane, flat and smooth parts, two lights with specular. */
static int scene(lux_context *ctx)
{
    const float l0[4] = {1, 1, 2, 0}, l1[4] = {-2, 0.5f, -1, 1}, red[4] = {1, 0.3f, 0.2f, 1},
                spec[4] = {0.8f, 0.8f, 0.8f, 1};
    int i, j, tris = 0;
    lux_viewport(ctx, 0, 0, BW, BH);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 50, (float)BW / BH, 0.5f, 20);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_clear_color(ctx, 0.1f, 0.2f, 0.3f, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    if (long_list == 2) {
        /* threads leave a long draw's parts where they were filled: another draw, a clear and
         * begin/end after one must record behind them, not over them (each would overwrite the
         * last strip's first triangle, at the left edge, which nothing else covers) */
        tris += draw_long_list(ctx, 0.6f);
        tris += draw_long_list(ctx, -0.9f);
        lux_clear(ctx, LUX_DEPTH_BUFFER_BIT);
        tris += draw_long_list(ctx, -0.2f);
        lux_load_identity(ctx);
        lux_begin(ctx, LUX_TRIANGLES);
        lux_vertex3f(ctx, 0.6f, -1.2f, -3);
        lux_vertex3f(ctx, 1.2f, -1.2f, -3);
        lux_vertex3f(ctx, 1.0f, -0.6f, -3);
        lux_end(ctx);
        return tris + 1;
    }
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, (lux_enum)(LUX_LIGHT0 + 1));
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, l0);
    lux_lightfv(ctx, (lux_enum)(LUX_LIGHT0 + 1), LUX_POSITION, l1);
    lux_lightfv(ctx, (lux_enum)(LUX_LIGHT0 + 1), LUX_DIFFUSE, red);
    lux_lightfv(ctx, (lux_enum)(LUX_LIGHT0 + 1), LUX_SPECULAR, red);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, spec);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, 30);
    lux_enable(ctx, LUX_COLOR_MATERIAL);
    lux_translatef(ctx, 0, 0, -4);
    lux_rotatef(ctx, 25, 1, 0.5f, 0);
    /* a bumpy sheet, 6 x 6 quads as strips */
    for (j = 0; j < 6; j++) {
        lux_begin(ctx, LUX_TRIANGLE_STRIP);
        for (i = 0; i <= 6; i++) {
            int k;
            for (k = 0; k < 2; k++) {
                double x = -1.5 + 0.5 * i, y = -1.5 + 0.5 * (j + k), z = 0.3 * sin(2 * x) * cos(2 * y);
                lux_color4f(ctx, (float)(0.5 + 0.5 * sin(x)), (float)(0.5 + 0.4 * cos(y)), 0.6f, 1);
                lux_normal3f(ctx, (float)(-0.6 * cos(2 * x) * cos(2 * y)), (float)(0.6 * sin(2 * x) * sin(2 * y)), 1);
                lux_vertex3f(ctx, (float)x, (float)y, (float)z);
            }
        }
        lux_end(ctx);
        tris += 12;
    }
    /* an interpenetrating flat-shaded fan */
    lux_shade_model(ctx, LUX_FLAT);
    lux_begin(ctx, LUX_TRIANGLE_FAN);
    lux_normal3f(ctx, 0, 0, 1);
    for (i = 0; i < 7; i++) {
        double a = i * 0.9;
        lux_color4f(ctx, (float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1), 1);
        lux_vertex3f(ctx, i ? (float)(1.2 * cos(a)) : 0, i ? (float)(1.2 * sin(a)) : 0, i ? -0.2f : 0.4f);
    }
    lux_end(ctx);
    tris += 5;
    lux_shade_model(ctx, LUX_SMOOTH);
    /* a triangle reaching behind the eye (clipped by the near plane) */
    lux_load_identity(ctx);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_normal3f(ctx, 0, 1, 0);
    lux_color4f(ctx, 0.9f, 0.9f, 0.1f, 1);
    lux_vertex3f(ctx, -3, -1.2f, -6);
    lux_vertex3f(ctx, 3, -1.2f, -6);
    lux_vertex3f(ctx, 0.5f, -1.2f, 3);
    lux_end(ctx);
    tris += 3; /* clipping may split it */
    if (long_list) tris += draw_long_list(ctx, 0);
    return tris;
}

/* a's frame empty, for bands of `band_rows` rows (0: the frame) of format f */
static void assembly_start(assembly *a, lux_format f, int band_rows)
{
    memset(a, 0, sizeof *a);
    a->format = f;
    a->stride = (int)lux_format_row_bytes(f, BW);
    a->band_rows = band_rows;
}

static lux_desc base_desc(lux_format f, void *color, void *depth, assembly *a)
{
    lux_desc d;
    memset(&d, 0, sizeof d);
    d.width = BW;
    d.height = BH;
    d.numeric = tu_numeric;
    d.format = f;
    d.color = color;
    d.depth = depth;
    d.depth_format = LUX_DEPTH32;
    d.flush = flush_cb;
    d.user = a;
    return d;
}

static unsigned char full_color[BH * BW * 4];
static uint32_t full_depth[BH * BW];
static assembly asm_full, asm_band;
static int scene_tris;       /* what scene() returned for the last full frame: records needed, at most */
static int band_buffers = 1; /* desc.band_buffers of render_banded */

static void render_full(lux_format f)
{
    lux_desc d = base_desc(f, full_color, full_depth, &asm_full);
    lux_context *ctx = NULL;
    lux_status st;
    assembly_start(&asm_full, f, 0);
    memset(full_color, 0x5A, sizeof full_color);
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    scene_tris = scene(ctx);
    st = lux_finish(ctx);
    assert_int_equal(st, LUX_OK);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    /* immediate mode: flush is called once, with the whole frame */
    if (asm_full.calls != 1 || asm_full.bad_band)
        fail_msg("immediate mode flush: %d calls%s%s", asm_full.calls, asm_full.bad_band ? ", bad band: " : "",
                 asm_full.why);
    assert_memory_equal(asm_full.frame, full_color, (size_t)asm_full.stride * BH);
}

static void jobs_serial_reversed(void *runner, lux_job_fn fn, void *arg, int count)
{
    int i;
    (void)runner;
    for (i = count - 1; i >= 0; i--)
        fn(arg, i);
}

/* Render in bands of `rows` (or tiles on `threads` > 1 jobs) and compare with the full frame; with
 * `work_bytes` of work memory (0: enough for 128 triangles, more for the long list). */
static void render_banded_work(lux_format f, int rows, int threads, size_t work_bytes)
{
    size_t stride = lux_format_row_bytes(f, BW), work_size, cbytes, dbytes;
    lux_desc d = base_desc(f, NULL, NULL, &asm_band);
    lux_context *ctx = NULL;
    void *color, *depth, *work;
    lux_status st;
    int y, tris;
    d.band_rows = rows;
    d.band_buffers = band_buffers;
    if (threads > 1) {
        d.jobs.run = jobs_serial_reversed;
        d.jobs.threads = threads;
    }
    cbytes = lux_color_buffer_size(&d);
    dbytes = lux_depth_buffer_size(&d);
    if (rows > 0) {
        /* band_buffers bands of rows, or the frame if that is less */
        size_t held = (size_t)rows * (size_t)band_buffers < BH ? (size_t)rows * (size_t)band_buffers : BH;
        assert_int_equal(cbytes, stride * held);
        assert_int_equal(dbytes, (size_t)BW * 4 * held);
    } else {
        assert_int_equal(cbytes, stride * BH);
    }
    color = malloc(cbytes);
    depth = malloc(dbytes);
    work_size = work_bytes ? work_bytes : lux_work_size(&d, long_list ? 128 + 3 * (LONG_REPEAT + 2 * LONG_QUADS) : 128);
    work = malloc(work_size);
    assert_non_null(color);
    assert_non_null(depth);
    assert_non_null(work);
    memset(color, 0x5A, cbytes);
    d.color = color;
    d.depth = depth;
    d.work = work;
    d.work_size = work_size;
    assembly_start(&asm_band, f, rows);
    st = lux_init(&ctx, mem.b, sizeof mem.b, &d);
    if (st != LUX_OK)
        fail_msg("lux_init with band_rows %d, threads %d: %s", rows, threads, lux_status_string(st));
    tris = scene(ctx);
    assert_true(tris < 128 + (long_list ? 3 * (LONG_REPEAT + 2 * LONG_QUADS) : 0));
    st = lux_finish(ctx);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    if (st != LUX_OK)
        fail_msg("lux_finish with band_rows %d, threads %d: %s", rows, threads, lux_status_string(st));
    if (asm_band.bad_band)
        fail_msg("band_rows %d: a bad band: %s", rows, asm_band.why);
    if (rows > 0 && asm_band.calls != (BH + rows - 1) / rows)
        fail_msg("band_rows %d: %d flush calls, expected %d", rows, asm_band.calls, (BH + rows - 1) / rows);
    for (y = 0; y < BH; y++)
        if (asm_band.rows_seen[y] != 1)
            fail_msg("band_rows %d, threads %d: row %d flushed %d times", rows, threads, y, asm_band.rows_seen[y]);
    for (y = 0; y < BH; y++) {
        size_t off = (size_t)y * stride, x;
        for (x = 0; x < stride; x++)
            if (asm_band.frame[off + x] != full_color[off + x])
                fail_msg("%s, %s, band_rows %d, threads %d: row %d byte %zu = 0x%02x, the full frame has 0x%02x",
                         lux_format_name(f), tu_numeric_label(), rows, threads, y, x, asm_band.frame[off + x],
                         full_color[off + x]);
    }
    free(color);
    free(depth);
    free(work);
}

static void render_banded(lux_format f, int rows, int threads) { render_banded_work(f, rows, threads, 0); }

static void test_bands_identical(void **state)
{
    static const lux_format fmts[] = {LUX_RGBA8888, LUX_RGB565, LUX_RGB565BE, LUX_MONO1};
    static const int rows[] = {16, 7, 1, BH};
    size_t f, r;
    (void)state;
    for (f = 0; f < sizeof fmts / sizeof fmts[0]; f++) {
        int nonbg = 0, i;
        render_full(fmts[f]);
        /* the scene shows something other than the clear colour */
        for (i = 1; i < asm_full.stride * BH; i++)
            nonbg += full_color[i] != full_color[i % asm_full.stride];
        assert_true(nonbg > 0);
        for (r = 0; r < sizeof rows / sizeof rows[0]; r++)
            render_banded(fmts[f], rows[r], 1);
    }
}

/* Bands keep the set-up of a triangle that reaches into the next band in the work memory that the
 * records and bins leave free, as many as fit: from the records alone (no bins, no set-ups kept),
 * through bins and a few slots (then some triangles find no free slot), to plenty. Every amount
 * gives the full frame's bytes; bands of one row carry nearly every triangle through many bands. */
static void test_bands_carry_setups(void **state)
{
    static const int rows[] = {1, 7};
    size_t r, extra;
    (void)state;
    render_full(LUX_RGB565);
    for (r = 0; r < sizeof rows / sizeof rows[0]; r++)
        for (extra = 0; extra <= 6000; extra += 148) {
            lux_desc d = base_desc(LUX_RGB565, NULL, NULL, NULL);
            d.band_rows = rows[r];
            /* (scene counts triangles; the clear is a record too) */
            render_banded_work(LUX_RGB565, rows[r], 1, lux_work_size(&d, (size_t)scene_tris + 1) + extra);
        }
}

/* Banded or tiled renders of the scene (band_rows 0: tiles), each against the full frame of its
 * format (rendered again whenever the format changes). */
typedef struct variant {
    lux_format format;
    int rows, threads;
} variant;

static void render_variants(const variant *v, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        if (i == 0 || v[i].format != v[i - 1].format) render_full(v[i].format);
        render_banded(v[i].format, v[i].rows, v[i].threads);
    }
}

/* Bands in flight (desc.band_buffers): with a runner of several threads, that many bands are
 * rendered at once into their own slots of the buffers, one a job (the test's runner takes the
 * jobs in reverse order), and flushed in order: the full frame's bytes, every row once. */
static void test_bands_in_flight(void **state)
{
    static const variant v[] = {{LUX_RGBA8888, 1, 2}, {LUX_RGBA8888, 7, 2}, {LUX_RGBA8888, 16, 3},
                                {LUX_RGBA8888, 20, 2}, {LUX_RGB565, 9, 2}, {LUX_MONO1, 8, 3}, {LUX_RGB565, 5, 1}};
    static const int buffers[] = {2, 3};
    (void)state;
    for (size_t k = 0; k < 2; k++) {
        band_buffers = buffers[k];
        render_variants(v, sizeof v / sizeof v[0]);
    }
    band_buffers = 1;
}

static void test_tiles_identical(void **state)
{
    static const variant v[] = {{LUX_RGBA8888, 0, 4}, {LUX_RGBA8888, 0, 3}, {LUX_RGB565, 0, 4}, {LUX_RGB565, 16, 2}};
    (void)state;
    render_variants(v, sizeof v / sizeof v[0]);
}

/* A draw long enough that threads find its index range in parts (draw_long_list). */
static void test_tiles_identical_long_list(void **state)
{
    static const variant one[] = {{LUX_RGBA8888, 0, 2}, {LUX_RGBA8888, 0, 3}, {LUX_RGBA8888, 7, 2}};
    static const variant more[] = {{LUX_RGBA8888, 0, 2}, {LUX_RGBA8888, 0, 4}, {LUX_RGB565, 16, 2},
                                   {LUX_RGB565, 0, 2}};
    static unsigned char without[BH * BW * 4];
    int i, strip = 0;
    (void)state;
    long_list = 0; /* (a failed run of the other numeric may have left it set) */
    render_full(LUX_RGBA8888);
    memcpy(without, full_color, sizeof without);
    long_list = 1;
    render_full(LUX_RGBA8888);
    /* the strip is there: it changes most of the middle row */
    for (i = 0; i < BW; i++) {
        size_t at = ((size_t)(BH / 2) * BW + (size_t)i) * 4;
        strip += memcmp(full_color + at, without + at, 4) != 0;
    }
    if (strip < BW / 2) fail_msg("the long strip changes %d of %d pixels of the middle row", strip, BW);
    render_variants(one, sizeof one / sizeof one[0]);
    /* long draws, each followed by another draw, a clear or begin/end (scene, long_list 2) */
    long_list = 2;
    render_variants(more, sizeof more / sizeof more[0]);
    long_list = 0;
}

static void test_dithered_bands_identical(void **state)
{
    /* the ordered dither pattern follows the screen position, not the band's */
    static unsigned char c1[BH * BW * 2];
    size_t stride = lux_format_row_bytes(LUX_RGB565, BW);
    lux_desc d;
    lux_context *ctx = NULL;
    void *work;
    static unsigned char band[7 * BW * 2];
    static uint32_t depth[7 * BW];
    (void)state;
    d = base_desc(LUX_RGB565, full_color, full_depth, &asm_full);
    memset(&asm_full, 0, sizeof asm_full);
    asm_full.format = LUX_RGB565;
    asm_full.stride = (int)stride;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    lux_enable(ctx, LUX_DITHER);
    scene(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    memcpy(c1, full_color, stride * BH);
    d = base_desc(LUX_RGB565, band, depth, &asm_band);
    d.band_rows = 7;
    d.work_size = lux_work_size(&d, 128);
    work = malloc(d.work_size);
    assert_non_null(work);
    d.work = work;
    memset(&asm_band, 0, sizeof asm_band);
    asm_band.format = LUX_RGB565;
    asm_band.stride = (int)stride;
    asm_band.band_rows = 7;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    lux_enable(ctx, LUX_DITHER);
    scene(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    free(work);
    if (memcmp(asm_band.frame, c1, stride * BH))
        fail_msg("dithered RGB565 in bands of 7 differs from the full frame [%s]", tu_numeric_label());
}

/* A runner that records how many tile jobs lux_finish asks for, then runs them in order. */
static int jobs_seen;
static void jobs_counting(void *runner, lux_job_fn fn, void *arg, int count)
{
    int i;
    (void)runner;
    jobs_seen = count;
    for (i = 0; i < count; i++)
        fn(arg, i);
}

/* d (base_desc's) on a runner `run` that claims `threads` threads, without flushes; then lux_init
 * with `work_size` bytes of work memory, put in *work for the caller to free. The work memory
 * starts out as garbage (0xa5 bytes): whatever lux reads before writing it would show. */
typedef void (*runner_fn)(void *runner, lux_job_fn fn, void *arg, int count);
static void on_runner(lux_desc *d, runner_fn run, int threads)
{
    d->flush = NULL;
    d->jobs.run = run;
    d->jobs.threads = threads;
}
static lux_context *open_with_work(lux_desc *d, size_t work_size, void **work)
{
    lux_context *ctx = NULL;
    *work = malloc(work_size);
    assert_non_null(*work);
    memset(*work, 0xa5, work_size);
    d->work = *work;
    d->work_size = work_size;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, d), LUX_OK);
    return ctx;
}

/* Tiles divide among the threads: when every tile costs the same (a full-screen fill), no thread
 * is left one tile behind: 1080 rows in tiles of 128 would be 9, 5 for one thread and 4 for the
 * other on 2 threads (lux makes them 10 of 108). Tiles stay at most 128 rows tall
 * (LUX__TILE_ROWS), so there are never fewer than that gives, and there are two a thread at least
 * where the frame has the rows (16 a tile at least). */
static void test_tiles_divide_among_threads(void **state)
{
    static const int heights[] = {480, 240, 100, 1080, 37};
    static const int threads[] = {2, 3, 4};
    static uint32_t color[1080 * 4], depth[1080 * 4];
    size_t h, t;
    (void)state;
    for (h = 0; h < sizeof heights / sizeof heights[0]; h++)
        for (t = 0; t < sizeof threads / sizeof threads[0]; t++) {
            lux_desc d = base_desc(LUX_RGBA8888, color, depth, NULL);
            void *work;
            int min_tiles = (heights[h] + LUX__TILE_ROWS - 1) / LUX__TILE_ROWS;
            if (heights[h] >= 32 * threads[t] && min_tiles < 2 * threads[t]) min_tiles = 2 * threads[t];
            d.width = 4;
            d.height = heights[h];
            on_runner(&d, jobs_counting, threads[t]);
            lux_context *ctx = open_with_work(&d, lux_work_size(&d, 16), &work);
            lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
            jobs_seen = 0;
            assert_int_equal(lux_finish(ctx), LUX_OK);
            free(work);
            /* frames of fewer rows than 16 per thread cannot divide (tiles have at least 16) */
            if (jobs_seen < min_tiles || (heights[h] >= 16 * threads[t] && jobs_seen % threads[t] != 0))
                fail_msg("%d rows on %d threads: %d tile jobs (a multiple of %d, at least %d expected)",
                         heights[h], threads[t], jobs_seen, threads[t], min_tiles);
        }
}

/* Which tile each job of the tile batch draws (tile_order in lib/frame/frame.c): a runner that
 * claims `threads` threads runs the batch's jobs one by one, each into a colour buffer filled with
 * a sentinel, and reads back which rows it wrote. With the records spread evenly (a clear alone)
 * thread t (jobs t, t + T, ...) takes its tiles as one run of rows; with the records in the top
 * half, interleaved tiles (tile = job), which split them better between the threads. */
#define ORDER_ROWS 480
static uint32_t order_color[ORDER_ROWS * 4];
static int order_tile_of_job[16], order_jobs;
static void jobs_tile_rows(void *runner, lux_job_fn fn, void *arg, int count)
{
    (void)runner;
    order_jobs = count;
    for (int j = 0; j < count; j++) {
        for (size_t i = 0; i < sizeof order_color / sizeof order_color[0]; i++) order_color[i] = 0xababababu;
        fn(arg, j);
        int first = -1;
        for (int r = 0; r < ORDER_ROWS && first < 0; r++)
            if (order_color[4 * r] != 0xababababu) first = r;
        order_tile_of_job[j < 16 ? j : 15] = first;
    }
}

static void test_tile_order(void **state)
{
    static uint32_t depth[ORDER_ROWS * 4];
    (void)state;
    for (int threads = 2; threads <= 3; threads++)
        for (int top = 0; top <= 1; top++) {
            lux_desc d = base_desc(LUX_RGBA8888, order_color, depth, NULL);
            void *work;
            d.width = 4;
            d.height = ORDER_ROWS;
            on_runner(&d, jobs_tile_rows, threads);
            lux_context *ctx = open_with_work(&d, lux_work_size(&d, 64), &work);
            lux_viewport(ctx, 0, 0, 4, ORDER_ROWS);
            lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
            if (top) { /* 30 thin triangles across the top half (window y runs up: y > 0 is the top) */
                lux_begin(ctx, LUX_TRIANGLES);
                for (int i = 0; i < 30; i++) {
                    float y = 0.05f + 0.03f * (float)i;
                    lux_vertex3f(ctx, -1, y, 0);
                    lux_vertex3f(ctx, 1, y, 0);
                    lux_vertex3f(ctx, 0, y + 0.02f, 0);
                }
                lux_end(ctx);
            }
            order_jobs = 0;
            assert_int_equal(lux_finish(ctx), LUX_OK);
            free(work);
            int tiles = order_jobs, k = tiles / threads, rows = ORDER_ROWS / tiles;
            if (tiles < 2 * threads || tiles % threads != 0 || ORDER_ROWS % tiles != 0)
                fail_msg("%d threads: %d tile jobs", threads, tiles);
            for (int j = 0; j < tiles; j++) {
                int want = top ? j : (j % threads) * k + j / threads;
                if (order_tile_of_job[j] != want * rows)
                    fail_msg("%d threads, records %s: job %d drew from row %d, not tile %d's row %d", threads,
                             top ? "in the top half" : "spread evenly", j, order_tile_of_job[j], want, want * rows);
            }
        }
}

/* The figures documented in <lux/lux.h>: lux_work_size = LUX_RECORD_BYTES t + 16; colour and
 * depth buffers hold band_rows rows. */
static void test_memory_figures(void **state)
{
    lux_desc d;
    (void)state;
    memset(&d, 0, sizeof d);
    d.width = BW;
    d.height = BH;
    d.numeric = tu_numeric;
    d.band_rows = 16;
    d.format = LUX_RGB565;
    assert_int_equal(lux_color_buffer_size(&d), 16 * BW * 2);
    d.depth_format = LUX_DEPTH16;
    assert_int_equal(lux_depth_buffer_size(&d), 16 * BW * 2);
    d.depth_format = LUX_DEPTH32;
    assert_int_equal(lux_depth_buffer_size(&d), 16 * BW * 4);
    d.format = LUX_MONO1;
    assert_int_equal(lux_color_buffer_size(&d), 16 * 5);
    d.band_rows = 0;
    assert_int_equal(lux_color_buffer_size(&d), BH * 5);
    /* the documented formula: LUX_RECORD_BYTES t + 16, t = 0 counting as 1 */
    d.band_rows = 16;
    {
        size_t t;
        for (t = 0; t <= 100; t += 10) {
            size_t want = (size_t)LUX_RECORD_BYTES * (t ? t : 1) + 16;
            if (lux_work_size(&d, t) != want)
                fail_msg("lux_work_size(band_rows 16, one thread, %zu triangles) = %zu; <lux/lux.h> documents "
                         "LUX_RECORD_BYTES t + 16 = %zu", t, lux_work_size(&d, t), want);
        }
    }
}

static void test_work_overflow(void **state)
{
    lux_desc d;
    lux_context *ctx = NULL;
    static unsigned char band[16 * BW * 4];
    static uint32_t depth[16 * BW];
    void *work;
    (void)state;
    /* too little work: lux_init refuses a missing work area; lux_finish reports an overflow */
    d = base_desc(LUX_RGBA8888, band, depth, &asm_band);
    d.band_rows = 16;
    memset(&asm_band, 0, sizeof asm_band);
    asm_band.format = LUX_RGBA8888;
    asm_band.stride = BW * 4;
    asm_band.band_rows = 16;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_ERR_WORK);
    d.work_size = lux_work_size(&d, 4);
    work = malloc(d.work_size);
    assert_non_null(work);
    d.work = work;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    scene(ctx);
    assert_int_equal(lux_finish(ctx), LUX_ERR_WORK);
    /* the next frame starts afresh and fits */
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    free(work);
}

#define T(f) cmocka_unit_test(f)
/* ---- many records on threads: the parallel binning, in one pass or two, or none --------------- */

/* DENSE_TRIS small random triangles (a few pixels each, most inside one tile), depth-tested, in one
 * draw: more than 4096 records, so that lux_finish bins them as jobs. */
#define DENSE_TRIS 6000
static float dense_pos[3 * DENSE_TRIS][3];
static uint8_t dense_col[3 * DENSE_TRIS][4];

static void draw_dense(lux_context *ctx)
{
    static int made;
    if (!made) {
        uint64_t seed = 0x5eedu;
        for (int t = 0; t < DENSE_TRIS; t++) {
            /* a centre in the frame (window units), corners within 2.5 pixels of it */
            double cx = (double)(splitmix64(&seed) % (BW * 100)) / 100, cy = (double)(splitmix64(&seed) % (BH * 100)) / 100;
            double z = (double)(splitmix64(&seed) % 1800) / 1000 - 0.9;
            for (int k = 0; k < 3; k++) {
                double x = cx + (double)(splitmix64(&seed) % 500) / 100 - 2.5, y = cy + (double)(splitmix64(&seed) % 500) / 100 - 2.5;
                dense_pos[3 * t + k][0] = (float)(2 * x / BW - 1);
                dense_pos[3 * t + k][1] = (float)(2 * y / BH - 1);
                dense_pos[3 * t + k][2] = (float)(z + (double)k * 0.01);
                for (int c = 0; c < 4; c++) dense_col[3 * t + k][c] = (uint8_t)splitmix64(&seed);
                dense_col[3 * t + k][3] = 255;
            }
        }
        made = 1;
    }
    lux_viewport(ctx, 0, 0, BW, BH);
    lux_clear_color(ctx, 0.2f, 0.1f, 0.3f, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, dense_pos);
    lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, 0, dense_col);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_COLOR_ARRAY);
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 3 * DENSE_TRIS);
}

static int counting_batches, batches;
static void jobs_count_batches(void *runner, lux_job_fn fn, void *arg, int count)
{
    if (counting_batches) batches++;
    jobs_serial_reversed(runner, fn, arg, count);
}

/* The dense draw on `threads` with `work_size` bytes of work memory (SIZE_MAX: the records' room
 * and the room to light the draw's vertices once) must give the immediate mode's bytes; returns how
 * many batches of jobs lux_finish ran (-1: the records did not fit, LUX_ERR_WORK). */
static int render_dense(int threads, size_t work_size, const unsigned char *ref)
{
    static unsigned char color[BH * BW * 4];
    static uint32_t depth[BH * BW];
    lux_desc d = base_desc(LUX_RGBA8888, color, depth, NULL);
    void *work;
    on_runner(&d, jobs_count_batches, threads);
    if (work_size == SIZE_MAX) work_size = lux_work_size(&d, DENSE_TRIS + 2) + lux_draw_work_size(&d, 3 * DENSE_TRIS);
    lux_context *ctx = open_with_work(&d, work_size, &work);
    draw_dense(ctx);
    counting_batches = 1;
    batches = 0;
    lux_status st = lux_finish(ctx);
    counting_batches = 0;
    free(work);
    if (st == LUX_ERR_WORK) return -1;
    assert_int_equal(st, LUX_OK);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    int i = first_difference(color, ref);
    if (i >= 0)
        fail_msg("%d threads, %zu bytes of work memory: byte %d is 0x%02x, immediate mode's 0x%02x [%s]", threads,
                 work_size, i, color[i], ref[i], tu_numeric_label());
    return batches;
}

/* As the work memory grows past the records' room, lux_finish scans (no room for bins: the tiles'
 * batch alone), then counts and fills bins (three batches), then fills them in one pass (two); the
 * same bytes throughout. With room to light the draw's vertices once, the draw records in parallel
 * parts and the bins take the room the vertices leave: one pass. */
static void test_tiles_many_records(void **state)
{
    static unsigned char ref[BH * BW * 4];
    static uint32_t depth[BH * BW];
    (void)state;
    lux_desc d = base_desc(LUX_RGBA8888, ref, depth, NULL);
    d.flush = NULL;
    lux_context *ctx = NULL;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    draw_dense(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    for (int threads = 2; threads <= 4; threads++) {
        assert_int_equal(render_dense(threads, SIZE_MAX, ref), 2);
        /* the smallest work memory that holds the records */
        size_t lo = 1024, hi = lux_work_size(&d, DENSE_TRIS + 2);
        assert_int_equal(render_dense(threads, lo, ref), -1);
        assert_true(render_dense(threads, hi, ref) > 0);
        while (hi - lo > 1) {
            size_t mid = lo + (hi - lo) / 2;
            if (render_dense(threads, mid, ref) < 0) lo = mid;
            else hi = mid;
        }
        if (hi < 4096 * LUX_RECORD_BYTES) fail_msg("only %zu bytes of records: fewer than 4096", hi);
        /* phase 0: scans (1 batch; 2 when the counts ran but the entries then did not fit),
         * 1: counted and filled (3), 2: one pass (2), never back */
        int phase = 0, seen[4] = {0}, n = 0;
        for (size_t extra = 0; extra <= 96 * 1024; extra += 1024) {
            n = render_dense(threads, hi + extra, ref);
            if (n < 1 || n > 3) fail_msg("%d threads, %zu bytes more: %d batches", threads, extra, n);
            if (extra == 0 && n != 1) fail_msg("%d threads, no room for bins: %d batches, not 1", threads, n);
            if (n == 3) {
                if (phase == 2) fail_msg("%d threads, %zu bytes more: counted again after one pass", threads, extra);
                phase = 1;
            } else if (n == 2 && phase >= 1) {
                phase = 2;
            } else if (n == 1 && phase > 0) {
                fail_msg("%d threads, %zu bytes more: no bins after bins", threads, extra);
            }
            seen[n]++;
        }
        if (!seen[1] || !seen[3] || phase != 2)
            fail_msg("%d threads: scanned %d times, counted %d, ended in phase %d", threads, seen[1], seen[3], phase);
    }
}

/* Which part of a draw each job lights and assembles (lux__job_part): every part once, and with
 * runners that give thread t the jobs t, t + T ..., each thread one stretch of parts in order. */
static void test_job_parts(void **state)
{
    (void)state;
    for (int threads = 1; threads <= 8; threads++)
        for (int parts = 1; parts <= LUX__MAX_PARTS; parts++) {
            int seen[LUX__MAX_PARTS] = {0};
            for (int job = 0; job < parts; job++) {
                int p = lux__job_part(job, parts, threads);
                if (p < 0 || p >= parts || seen[p]++)
                    fail_msg("%d parts on %d threads: job %d takes part %d twice or out of range", parts, threads, job, p);
            }
            if (!LUX__STRETCHED_JOBS || threads < 2 || parts % threads != 0) continue;
            for (int t = 0; t < threads; t++)
                for (int k = 0; t + k * threads < parts; k++) {
                    int p = lux__job_part(t + k * threads, parts, threads);
                    if (p != t * (parts / threads) + k)
                        fail_msg("%d parts on %d threads: thread %d's job %d takes part %d, not part %d of its stretch",
                                 parts, threads, t, k, p, t * (parts / threads) + k);
                }
        }
}

/* ---- lazy lighting: with culling, only the vertices of triangles that may be drawn are lit ----- */

/* A lat-long sphere of LZ_SEG x LZ_RING quads (more than 1024 vertices and triangles, so that
 * threads split every pass of a draw): a 16-bit triangle list and a 32-bit quad list. */
#define LZ_SEG 40
#define LZ_RING 30
#define LZ_VERTS ((LZ_SEG + 1) * (LZ_RING + 1))
static float lz_pos[LZ_VERTS][3], lz_nrm[LZ_VERTS][3];
static uint8_t lz_col[LZ_VERTS][4];
static uint16_t lz_tri[LZ_SEG * LZ_RING * 6];
static uint32_t lz_quad[LZ_SEG * LZ_RING * 4];
/* the same sphere with its vertices shuffled, so that a triangle's corners lie far apart in the
 * arrays: they share slots of a small vertex cache */
static float lz_ppos[LZ_VERTS][3], lz_pnrm[LZ_VERTS][3];
static uint8_t lz_pcol[LZ_VERTS][4];
static uint16_t lz_ptri[LZ_SEG * LZ_RING * 6];

static void make_sphere(void)
{
    uint64_t seed = 0x1a2bu;
    for (int r = 0; r <= LZ_RING; r++)
        for (int s = 0; s <= LZ_SEG; s++) {
            int v = r * (LZ_SEG + 1) + s;
            const double pi = 3.14159265358979323846;
            double th = pi * r / LZ_RING, ph = 2 * pi * s / LZ_SEG;
            double n[3] = {sin(th) * cos(ph), cos(th), sin(th) * sin(ph)};
            for (int k = 0; k < 3; k++) { lz_nrm[v][k] = (float)n[k]; lz_pos[v][k] = (float)(0.9 * n[k]); }
            for (int k = 0; k < 4; k++) lz_col[v][k] = (uint8_t)(64 + splitmix64(&seed) % 192);
        }
    int t = 0, q = 0;
    for (int r = 0; r < LZ_RING; r++)
        for (int s = 0; s < LZ_SEG; s++) {
            int a = r * (LZ_SEG + 1) + s, b = a + 1, c = a + LZ_SEG + 2, d = a + LZ_SEG + 1; /* counter-clockwise outside */
            lz_tri[t++] = (uint16_t)a, lz_tri[t++] = (uint16_t)c, lz_tri[t++] = (uint16_t)b;
            lz_tri[t++] = (uint16_t)a, lz_tri[t++] = (uint16_t)d, lz_tri[t++] = (uint16_t)c;
            lz_quad[q++] = (uint32_t)a, lz_quad[q++] = (uint32_t)d, lz_quad[q++] = (uint32_t)c, lz_quad[q++] = (uint32_t)b;
        }
    static int perm[LZ_VERTS];
    for (int v = 0; v < LZ_VERTS; v++) perm[v] = v;
    for (int v = LZ_VERTS - 1; v > 0; v--) { /* Fisher-Yates */
        int w = (int)(splitmix64(&seed) % (uint64_t)(v + 1)), x = perm[v];
        perm[v] = perm[w];
        perm[w] = x;
    }
    for (int v = 0; v < LZ_VERTS; v++) {
        memcpy(lz_ppos[perm[v]], lz_pos[v], sizeof lz_ppos[0]);
        memcpy(lz_pnrm[perm[v]], lz_nrm[v], sizeof lz_pnrm[0]);
        memcpy(lz_pcol[perm[v]], lz_col[v], sizeof lz_pcol[0]);
    }
    for (int i = 0; i < t; i++) lz_ptri[i] = (uint16_t)perm[lz_tri[i]];
}

/* Variant v: bit 0 two-sided lighting with front faces culled (the inside shows), bit 1 flat
 * shading of quads (a quad's provoking vertex is its last, outside its first triangle), bit 2 the
 * sphere through the near plane (clipped triangles); colour material in half of them. Each draws
 * the sphere as a triangle list, a range of it, two lists at once, with its vertices shuffled, and
 * (bit 1) as quads. */
static void lazy_scene(lux_context *ctx, int v)
{
    static const float l0[4] = {0.3f, 0.8f, 0.6f, 0}, l1[4] = {-1.5f, 0.5f, 1.0f, 1}, spec[4] = {0.7f, 0.6f, 0.5f, 1};
    lux_viewport(ctx, 0, 0, BW, BH);
    lux_clear_color(ctx, 0.2f, 0.4f, 0.6f, 1); /* levels 51, 102, 153 */
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    tu_frustum(ctx, -0.25f, 0.25f, -0.25f, 0.25f, 0.5f, 20);
    lux_translatef(ctx, 0.2f, -0.1f, (v & 4) ? -1.3f : -3.5f);
    lux_rotatef(ctx, 25, 1, 0.5f, 0);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_CULL_FACE);
    lux_cull_face(ctx, (v & 1) ? LUX_FRONT : LUX_BACK);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, (float)(v & 1));
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, LUX_LIGHT1);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, l0);
    lux_lightfv(ctx, LUX_LIGHT1, LUX_POSITION, l1);
    lux_lightf(ctx, LUX_LIGHT1, LUX_QUADRATIC_ATTENUATION, 0.1f);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, spec);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, 24);
    if (v & 2) lux_enable(ctx, LUX_COLOR_MATERIAL);
    lux_shade_model(ctx, (v & 2) ? LUX_FLAT : LUX_SMOOTH);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, lz_pos);
    lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, lz_nrm);
    lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, 0, lz_col);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_enable_client_state(ctx, LUX_COLOR_ARRAY);
    const int ntri = (int)(sizeof lz_tri / sizeof lz_tri[0]), half = ntri / 6 * 3;
    lux_draw_elements(ctx, LUX_TRIANGLES, ntri, LUX_UNSIGNED_SHORT, lz_tri);
    lux_translatef(ctx, 0.5f, 0.3f, -0.4f);
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, LZ_VERTS / 2 + LZ_SEG + 2, half / 2, LUX_UNSIGNED_SHORT, lz_tri);
    lux_translatef(ctx, -1.0f, -0.2f, 0);
    const int counts[2] = {half, ntri - half};
    const void *lists[2] = {lz_tri + half, lz_tri};
    lux_multi_draw_elements(ctx, LUX_TRIANGLES, counts, LUX_UNSIGNED_SHORT, lists, 2);
    lux_translatef(ctx, 0.3f, -0.6f, 0.2f);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, lz_ppos);
    lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, lz_pnrm);
    lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, 0, lz_pcol);
    lux_draw_elements(ctx, LUX_TRIANGLES, ntri, LUX_UNSIGNED_SHORT, lz_ptri);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, lz_pos);
    lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, lz_nrm);
    lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, 0, lz_col);
    if (v & 2) {
        lux_translatef(ctx, 0.4f, 0.5f, 0.3f);
        lux_draw_elements(ctx, LUX_QUADS, (int)(sizeof lz_quad / sizeof lz_quad[0]), LUX_UNSIGNED_INT, lz_quad);
        /* four quads whose second triangle has no area (its last two corners coincide): only the
         * first triangle is drawn, in the colour of the quad's last vertex, which no drawn
         * triangle has among its corners */
        static float qpos[16][3], qnrm[16][3];
        static uint8_t qcol[16][4];
        for (int q = 0; q < 4; q++) {
            float x0 = -0.3f + 0.32f * (float)(q & 1), y0 = -0.3f + 0.32f * (float)(q >> 1), x1 = x0 + 0.2f, y1 = y0 + 0.2f;
            /* counter-clockwise (front) unless front faces are culled */
            const float c[4][2] = {{x0, y0}, {(v & 1) ? x0 : x1, (v & 1) ? y1 : y0}, {x1, y1}, {x1, y1}};
            for (int k = 0; k < 4; k++) {
                qpos[4 * q + k][0] = c[k][0]; qpos[4 * q + k][1] = c[k][1]; qpos[4 * q + k][2] = -0.7f;
                qnrm[4 * q + k][0] = qnrm[4 * q + k][1] = 0; qnrm[4 * q + k][2] = 1;
                for (int i = 0; i < 3; i++) qcol[4 * q + k][i] = (uint8_t)(k == 3 ? 200 - 40 * i - 25 * q : 30 + 20 * q);
                qcol[4 * q + k][3] = 255;
            }
        }
        lux_load_identity(ctx);
        lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, qpos);
        lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, qnrm);
        lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, 0, qcol);
        lux_draw_arrays(ctx, LUX_QUADS, 8, 8); /* (from a first vertex past 0: the lit range starts there) */
        lux_draw_arrays(ctx, LUX_QUADS, 0, 8);
    }
}

/* Renders lazy_scene(v) with `threads` (0: immediate mode without work memory, every vertex lit
 * through the vertex cache, the reference), lazy lighting on or off (the context's switch, whose
 * default depends on the target: lux_internal.h); bands of 8 rows when `bands`; with threads, work
 * memory for `records` triangle records and `verts` lit vertices. The work memory starts out as
 * garbage, so that a vertex left unlit would show. *runs (unless NULL): the draws' runs
 * (draw_runs). */
static void render_lazy_in(int v, int threads, int bands, int lazy, size_t records, int verts, unsigned char *color,
                           uint32_t *runs)
{
    static uint32_t depth[BH * BW];
    static assembly asm_lazy;
    lux_desc d = base_desc(LUX_RGBA8888, color, depth, &asm_lazy);
    if (threads > 0) on_runner(&d, jobs_serial_reversed, threads);
    else d.flush = NULL;
    if (bands) {
        d.band_rows = 8;
        d.flush = flush_cb;
        assembly_start(&asm_lazy, LUX_RGBA8888, 8);
    }
    void *work = NULL;
    lux_context *ctx = NULL;
    if (threads == 0) {
        assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    } else {
        ctx = open_with_work(&d, lux_work_size(&d, records) + lux_draw_work_size(&d, (size_t)verts), &work);
    }
    ctx->lazy_lighting = lazy;
    lazy_scene(ctx, v);
    if (runs) *runs = ctx->lit_runs;
    assert_int_equal(lux_finish(ctx), LUX_OK);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    if (bands) memcpy(color, asm_lazy.frame, sizeof asm_lazy.frame);
    free(work);
}
/* ... with room for every record and every vertex */
static void render_lazy(int v, int threads, int bands, int lazy, unsigned char *color)
{
    const size_t records = 2 * (sizeof lz_tri / sizeof lz_tri[0]) + sizeof lz_quad / sizeof lz_quad[0] + 64;
    render_lazy_in(v, threads, bands, lazy, records, LZ_VERTS, color, NULL);
}

/* Lighting only what is drawn (on one thread: lit on demand, whole frame or bands) gives the bytes
 * of lighting every vertex, as do one thread without it and threads (which light every vertex),
 * for each variant of the scene. */
static void test_lazy_lighting(void **state)
{
    static unsigned char ref[BH * BW * 4], got[BH * BW * 4];
    (void)state;
    make_sphere();
    for (int v = 0; v < 8; v++) {
        render_lazy(v, 0, 0, 0, ref);
        int shown = 0;
        for (int i = 0; i < BW * BH; i++) shown += ref[4 * i] != 51 || ref[4 * i + 1] != 102 || ref[4 * i + 2] != 153;
        if (shown < BW * BH / 4) fail_msg("variant %d: the sphere covers only %d pixels", v, shown);
        static const struct { int threads, bands, lazy; } runs[] = {{1, 0, 1}, {1, 1, 1}, {1, 0, 0}, {2, 0, 1}, {3, 1, 1}};
        for (size_t r = 0; r < sizeof runs / sizeof runs[0]; r++) {
            int t = runs[r].threads;
            render_lazy(v, t, runs[r].bands, runs[r].lazy, got);
            int i = first_difference(got, ref);
            if (i >= 0)
                fail_msg("variant %d, %d threads%s, lazy lighting %s: byte %d is 0x%02x, lighting every vertex gave 0x%02x [%s]",
                         v, t, runs[r].bands ? ", bands" : "", runs[r].lazy ? "on" : "off", i, got[i], ref[i],
                         tu_numeric_label());
        }
    }
}

/* lazy_scene(v) in bands of 8 rows on one thread with room for `records` triangle records, and
 * (vertex_room) to light each vertex once or not: without it the draws light through a vertex
 * cache in the spare work memory, which halves whenever the records need its room. Returns
 * lux_finish's status; the frame in color, the records it made in *made (the sink's count before
 * lux_finish). */
static lux_status render_records(int v, size_t records, int vertex_room, int lazy, unsigned char *color, size_t *made)
{
    static uint32_t depth[BH * BW];
    static assembly asm_rec;
    lux_desc d = base_desc(LUX_RGBA8888, color, depth, &asm_rec);
    d.band_rows = 8;
    d.flush = flush_cb;
    assembly_start(&asm_rec, LUX_RGBA8888, 8);
    void *work = NULL;
    lux_context *ctx =
        open_with_work(&d, lux_work_size(&d, records) + (vertex_room ? lux_draw_work_size(&d, LZ_VERTS) : 0), &work);
    ctx->lazy_lighting = lazy;
    lazy_scene(ctx, v);
    *made = ctx->sink.count;
    lux_status st = lux_finish(ctx);
    if (st == LUX_OK) assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    memcpy(color, asm_rec.frame, sizeof asm_rec.frame);
    free(work);
    return st;
}

/* A draw without room to light each vertex once borrows the spare work memory for its vertex cache
 * and gives it back as the records need it: in a work area just large enough for the frame's
 * records (the count the frame made with room to spare, plus the cache's LUX__VCACHE_SLACK of 32),
 * the frame succeeds, and its bytes are those of lighting every vertex, with lazy lighting (the
 * cache's triangle lists light a vertex when a drawn triangle needs it) and without, for every
 * variant of the scene. A cache that kept its memory would leave too little for the records
 * (LUX_ERR_WORK); one that did not leave it to them would overwrite them, or they it. */
static void test_vertex_cache_yields(void **state)
{
    static unsigned char ref[BH * BW * 4], got[BH * BW * 4];
    (void)state;
    make_sphere();
    for (int v = 0; v < 8; v++) {
        render_lazy(v, 0, 0, 0, ref);
        for (int lazy = 0; lazy < 2; lazy++) {
            size_t made = 0, again = 0;
            assert_int_equal(render_records(v, 65536, 0, lazy, got, &made), LUX_OK);
            if (made < 100) fail_msg("variant %d: only %zu records", v, made);
            /* room for the records alone (the cache ends in the context's 32 entries), and for 200 more
             * (it ends at 128 entries, where the shuffled sphere's corners share slots) */
            for (size_t extra = 32; extra <= 232; extra += 200) {
                lux_status st = render_records(v, made + extra, 0, lazy, got, &again);
                if (st != LUX_OK || again != made)
                    fail_msg("variant %d, lazy %d: in room for %zu records the vertex cache's frame gave status %d, %zu "
                             "records (%zu with room to spare) [%s]", v, lazy, made + extra, (int)st, again, made,
                             tu_numeric_label());
                int i = first_difference(got, ref);
                if (i >= 0)
                    fail_msg("variant %d, lazy %d, the vertex cache in %zu records' work memory: byte %d is 0x%02x, "
                             "lighting every vertex gave 0x%02x [%s]", v, lazy, made + extra, i, got[i], ref[i],
                             tu_numeric_label());
            }
        }
    }
}

/* Threads without room to light a draw's vertices once draw its triangle lists in runs (each run's
 * index range lit once, by the jobs): the bytes of lighting every vertex, for every variant, lazy
 * lighting on and off, in room for 90% of the sphere's vertices (long runs, whose passes split into
 * parts) and for 30% (shorter ones, or the cache where a run would be too short); and runs happen,
 * or the test proves nothing. */
static void test_lit_runs(void **state)
{
    static unsigned char ref[BH * BW * 4], got[BH * BW * 4];
    (void)state;
    make_sphere();
    for (int v = 0; v < 8; v++) {
        render_lazy(v, 0, 0, 0, ref);
        size_t made = 0;
        (void)render_records(v, 65536, 0, 0, got, &made);
        for (int threads = 2; threads <= 3; threads++)
            for (int lazy = 0; lazy < 2; lazy++) {
                for (int pct = 90; pct >= 30; pct -= 60) {
                    uint32_t runs = 0;
                    /* in bands of 8 rows, room for the frame's records (made, as counted with room to
                     * spare) and pct% of the vertices: a list whose range does not fit goes in runs
                     * (draw_runs), the shuffled sphere (no locality) through the vertex cache */
                    render_lazy_in(v, threads, 1, lazy, made + 64, LZ_VERTS * pct / 100, got, &runs);
                    int i = first_difference(got, ref);
                    if (i >= 0)
                        fail_msg("variant %d, %d threads, lazy %d, room for %d%% of the vertices: byte %d is 0x%02x, "
                                 "lighting every vertex gave 0x%02x [%s]", v, threads, lazy, pct, i, got[i], ref[i],
                                 tu_numeric_label());
                    /* (the draws that fit whole in the room the records leave early in the frame are
                     * lit once without runs) */
                    if (runs < 1)
                        fail_msg("variant %d, %d threads, lazy %d, room for %d%%: no runs [%s]", v, threads, lazy, pct,
                                 tu_numeric_label());
                }
            }
    }
}

static const struct CMUnitTest tests[] = {
    T(test_lazy_lighting),
    T(test_lit_runs),
    T(test_vertex_cache_yields),
    T(test_job_parts),
    T(test_tiles_many_records),
    T(test_tile_order),
    T(test_bands_identical),
    T(test_bands_carry_setups),
    T(test_bands_in_flight),
    T(test_tiles_identical),
    T(test_tiles_identical_long_list),
    T(test_tiles_divide_among_threads),
    T(test_dithered_bands_identical),
    T(test_memory_figures),
    T(test_work_overflow),
};

int main(void)
{
    int failed = 0;
    tu_set_numeric(LUX_FLOAT);
    failed += cmocka_run_group_tests_name("bands (float context)", tests, NULL, NULL);
    tu_set_numeric(LUX_FIXED);
    failed += cmocka_run_group_tests_name("bands (fixed context)", tests, NULL, NULL);
    return failed ? 1 : 0;
}
