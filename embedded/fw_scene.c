/* fw_scene: the embedded proof's test program. Renders the Stanford bunny (compiled in by obj2c)
 * through a fixed-point lux context, with the fixed-point (`x`) entry points only, at 320x240
 * RGB565 with a 16-bit depth buffer, in bands of FW_BAND_ROWS rows handed to a flush callback, lit
 * by two lights with specular highlights. The flush callback folds each band's rows, in order, into
 * a 64-bit FNV-1a hash of the frame; the program prints it with the context size and the stack used.
 *
 * The same source runs bare metal (semihost.c: under QEMU, for Cortex-M0+, M3, M4F and rv32) and on
 * the build machine (fw_host.c): `make test-cross` requires every checksum to equal the host's.
 * Nothing here uses floating point: lux is built with LUX_NO_FLOAT, and LUX_FX() constants are
 * folded by the compiler. RGB565 pixels are hashed as the bytes in memory: every target here is
 * little-endian. */
#include <stddef.h>
#include <stdint.h>

#include <lux/lux.h>

#include "fw.h"
#include "fw_mesh.h"
#ifdef FW_SCENE_SPLIT
#include "dual_core.h" /* lux_dual_core_side: which core runs a job */
#endif

#define FW_WIDTH 320
#define FW_HEIGHT 240
/* 12 rows: 12 * 320 * (2 colour + 2 depth) = 15360 bytes of pixel memory, under the 16 KB of
 * issue 6; 20 bands a frame. */
#define FW_BAND_ROWS 12
/* Deferred-mode storage: lux_work_size() for every triangle of the mesh, checked at run time. */
#define FW_WORK_BYTES (640u * 1024u)

static union { uint64_t align; unsigned char bytes[LUX_CONTEXT_SIZE_MAX]; } fw_context_mem;
static union { uint64_t align; unsigned char bytes[FW_WORK_BYTES]; } fw_work;
#ifdef FW_SCENE_SPLIT
#define FW_BANDS_IN_FLIGHT 2 /* one band a core (desc.band_buffers) */
#else
#define FW_BANDS_IN_FLIGHT 1
#endif
static uint16_t fw_color_band[FW_BAND_ROWS * FW_WIDTH * FW_BANDS_IN_FLIGHT];
static uint16_t fw_depth_band[FW_BAND_ROWS * FW_WIDTH * FW_BANDS_IN_FLIGHT];

typedef struct fw_hash {
    uint64_t state;
    int next_row;       /* bands must arrive top to bottom, without gaps */
    int bad_band;
} fw_hash;

#define FW_FNV_OFFSET 0xcbf29ce484222325u
#define FW_FNV_PRIME 0x100000001b3u

static void fw_flush(void *user, const lux_band *band)
{
    fw_hash *hash = user;
    fw_mark_pause();
    if (band->y != hash->next_row || band->rows <= 0 || band->width != FW_WIDTH ||
        band->format != LUX_RGB565) {
        hash->bad_band = 1;
    } else {
        const unsigned char *row = band->color;
        uint64_t h = hash->state;
        for (int r = 0; r < band->rows; r++, row += band->color_stride)
            for (int i = 0; i < FW_WIDTH * 2; i++)
                h = (h ^ row[i]) * FW_FNV_PRIME;
        hash->state = h;
        hash->next_row += band->rows;
        fw_show_rows(band->color, band->rows, band->width, FW_HEIGHT, band->color_stride);
    }
    fw_mark_resume();
}

#ifdef FW_SCENE_SPLIT
/* A build variant for the report's two-core estimate (RP2040): the frame with desc.jobs of two
 * threads, every job run here on the one emulated core, and the jobs the other core would run
 * left out of the count (embedded/dual_core.c's lux_dual_core_side: core 0 jobs 0, 3, 4, 7, ...,
 * core 1 jobs 1, 2, 5, 6, ...; a batch of one job runs on core 0, as everything outside the
 * jobs), two bands in flight (desc.band_buffers: each core rasterises one). FW_SCENE_SPLIT is the
 * side left out: 1 counts core 0's frame, 0 core 1's jobs with the serial part. The bytes are those of one thread (the
 * checksum is checked). */
static void fw_split_run(void *runner, lux_job_fn fn, void *arg, int count)
{
    (void)runner;
    for (int i = 0; i < count; i++) {
        int other = count > 1 && lux_dual_core_side((unsigned)i) == FW_SCENE_SPLIT;
        if (other) fw_mark_pause();
        fn(arg, i);
        if (other) fw_mark_resume();
    }
}
#endif

static int fw_fail(const char *what, uint32_t code)
{
    fw_write("fw-scene: FAILED: ");
    fw_write(what);
    fw_write(" (");
    fw_write_u32(code);
    fw_write(")\n");
    return 1;
}

static void fw_light(lux_context *ctx, lux_enum light, lux_enum pname, lux_fixed a, lux_fixed b,
                     lux_fixed c, lux_fixed d)
{
    const lux_fixed v[4] = { a, b, c, d };
    lux_lightxv(ctx, light, pname, v);
}

static void fw_material(lux_context *ctx, lux_enum pname, lux_fixed a, lux_fixed b, lux_fixed c,
                        lux_fixed d)
{
    const lux_fixed v[4] = { a, b, c, d };
    lux_materialxv(ctx, LUX_FRONT_AND_BACK, pname, v);
}

/* The camera and the model's place: the modelview an animation would specify before each frame
 * (here with the same values every time, so that each frame has the same bytes). */
static void fw_scene_pose(lux_context *ctx)
{
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_look_atx(ctx, LUX_FX(0.0), LUX_FX(6.0), LUX_FX(17.0), LUX_FX(0.0), LUX_FX(4.6), LUX_FX(0.0),
                 LUX_FX(0.0), LUX_FX(1.0), LUX_FX(0.0));
    /* the model: turned 25 degrees about y, standing on the origin */
    lux_rotatex(ctx, LUX_FX(25.0), 0, LUX_FIXED_ONE, 0);
}

/* Create the context with `work_size` bytes of work area and set up the scene (everything but the
 * frame itself). Returns 0, or 1 after printing why not. */
static int fw_scene_setup(lux_context **out, fw_hash *hash, size_t work_size)
{
    lux_desc desc = { 0 };
    lux_context *ctx = NULL;
    lux_status status;
    lux_enum error;

    desc.width = FW_WIDTH;
    desc.height = FW_HEIGHT;
#ifdef FW_SCENE_NUMERIC
    desc.numeric = FW_SCENE_NUMERIC; /* the same scene in float (its x calls converted on entry) */
#else
    desc.numeric = LUX_FIXED;
#endif
    desc.format = LUX_RGB565;
    desc.color = fw_color_band;
    desc.depth_format = LUX_DEPTH16;
    desc.depth = fw_depth_band;
    desc.band_rows = FW_BAND_ROWS;
    desc.flush = fw_flush;
    desc.user = hash;
    desc.work = fw_work.bytes;
    desc.work_size = work_size;
#ifdef FW_SCENE_SPLIT
    desc.jobs.run = fw_split_run;
    desc.jobs.threads = 2;
    desc.band_buffers = FW_BANDS_IN_FLIGHT;
#endif
    if (work_size > sizeof fw_work.bytes)
        return fw_fail("lux_work_size exceeds FW_WORK_BYTES", (uint32_t)work_size);
    if (lux_color_buffer_size(&desc) > sizeof fw_color_band ||
        lux_depth_buffer_size(&desc) > sizeof fw_depth_band)
        return fw_fail("band buffers too small", (uint32_t)lux_color_buffer_size(&desc));
    if (lux_context_size() > sizeof fw_context_mem.bytes)
        return fw_fail("lux_context_size exceeds LUX_CONTEXT_SIZE_MAX", (uint32_t)lux_context_size());
    status = lux_init(&ctx, fw_context_mem.bytes, sizeof fw_context_mem.bytes, &desc);
    if (status != LUX_OK)
        return fw_fail(lux_status_string(status), (uint32_t)status);

    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivex(ctx, LUX_FX(40.0), LUX_FX(4.0 / 3.0), LUX_FX(4.0), LUX_FX(40.0));
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_look_atx(ctx, LUX_FX(0.0), LUX_FX(6.0), LUX_FX(17.0), LUX_FX(0.0), LUX_FX(4.6), LUX_FX(0.0),
                 LUX_FX(0.0), LUX_FX(1.0), LUX_FX(0.0));
    /* Light 0: a white directional key light from the upper right, in eye space as set here. */
    fw_light(ctx, LUX_LIGHT0, LUX_POSITION, LUX_FX(0.5), LUX_FX(0.7), LUX_FX(0.6), 0);
    fw_light(ctx, LUX_LIGHT0, LUX_AMBIENT, LUX_FX(0.05), LUX_FX(0.05), LUX_FX(0.05), LUX_FIXED_ONE);
    fw_light(ctx, LUX_LIGHT0, LUX_DIFFUSE, LUX_FX(0.85), LUX_FX(0.8), LUX_FX(0.75), LUX_FIXED_ONE);
    fw_light(ctx, LUX_LIGHT0, LUX_SPECULAR, LUX_FX(0.9), LUX_FX(0.9), LUX_FX(0.9), LUX_FIXED_ONE);
    /* Light 1: a bluish positional fill light from the left, attenuated. */
    fw_light(ctx, LUX_LIGHT0 + 1, LUX_POSITION, LUX_FX(-9.0), LUX_FX(8.0), LUX_FX(6.0), LUX_FIXED_ONE);
    fw_light(ctx, LUX_LIGHT0 + 1, LUX_DIFFUSE, LUX_FX(0.3), LUX_FX(0.4), LUX_FX(0.8), LUX_FIXED_ONE);
    fw_light(ctx, LUX_LIGHT0 + 1, LUX_SPECULAR, LUX_FX(0.5), LUX_FX(0.5), LUX_FX(0.6), LUX_FIXED_ONE);
    lux_lightx(ctx, LUX_LIGHT0 + 1, LUX_LINEAR_ATTENUATION, LUX_FX(0.02));
    fw_material(ctx, LUX_AMBIENT, LUX_FX(0.25), LUX_FX(0.2), LUX_FX(0.15), LUX_FIXED_ONE);
    fw_material(ctx, LUX_DIFFUSE, LUX_FX(0.8), LUX_FX(0.62), LUX_FX(0.45), LUX_FIXED_ONE);
    fw_material(ctx, LUX_SPECULAR, LUX_FX(0.6), LUX_FX(0.6), LUX_FX(0.6), LUX_FIXED_ONE);
    lux_materialx(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, LUX_FX(32.0));
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, LUX_LIGHT0 + 1);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_CULL_FACE);
#ifdef FW_SCENE_HINT
    /* the report's variant: lux_hint(LUX_PERSPECTIVE_CORRECTION_HINT, FW_SCENE_HINT) */
    lux_hint(ctx, LUX_PERSPECTIVE_CORRECTION_HINT, FW_SCENE_HINT);
#endif
    lux_clear_colorx(ctx, LUX_FX(0.1), LUX_FX(0.12), LUX_FX(0.16), LUX_FIXED_ONE);

    fw_scene_pose(ctx);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_vertex_pointer(ctx, 3, LUX_FIXED_TYPE, 0, fw_mesh_positions);
    lux_normal_pointer(ctx, LUX_FIXED_TYPE, 0, fw_mesh_normals);
    error = lux_get_error(ctx);
    if (error != LUX_NO_ERROR)
        return fw_fail(lux_error_string(error), (uint32_t)error);
    *out = ctx;
    return 0;
}

/* One frame; `counted`: what the instruction counts of docs/embedded.md measure (hashing left
 * out). */
static lux_status fw_scene_frame(lux_context *ctx, int counted)
{
    lux_status status;
    if (counted) fw_mark_begin();
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    /* the mesh's index range is known, so the draw says it (GL 1.2's glDrawRangeElements) and
     * lux does not search the 11,022 indices for it each frame */
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, (unsigned)fw_mesh_vertex_count - 1u,
                            fw_mesh_triangle_count * 3, LUX_UNSIGNED_SHORT, fw_mesh_indices);
    status = lux_finish(ctx);
    if (counted) fw_mark_end();
    return status;
}

/* Two frames, as an animation draws them: the first (which also derives, once, what stays from
 * frame to frame: the shininess power's table, the lights' products), then the modelview specified
 * again and the second. Counted: the second, or with FW_SCENE_FIRST_FRAME the first. Both must
 * give the same bytes; *hash is the second's. Returns the first failing status. */
static lux_status fw_scene_frames(lux_context *ctx, fw_hash *hash)
{
#ifdef FW_SCENE_FIRST_FRAME
    const int count_first = 1;
#else
    const int count_first = 0;
#endif
    lux_status status = fw_scene_frame(ctx, count_first);
    if (status != LUX_OK) return status;
    const fw_hash first = *hash;
    hash->state = FW_FNV_OFFSET;
    hash->next_row = 0;
    fw_scene_pose(ctx);
    status = fw_scene_frame(ctx, !count_first);
    if (status == LUX_OK && (first.state != hash->state || first.bad_band || first.next_row != FW_HEIGHT))
        hash->bad_band = 1; /* the frames differ: reported as malformed bands below */
    return status;
}

#ifdef FW_SCENE_WORK_SEARCH
/* A build variant for the report: the smallest work area that renders this view unchanged (the
 * deferred mode records only the triangles left after culling and clipping). */
static void fw_work_search(uint64_t reference)
{
    lux_desc sizing = { 0 };
    size_t lo = 0, hi = (size_t)fw_mesh_triangle_count;
    sizing.width = FW_WIDTH;
    sizing.height = FW_HEIGHT;
    sizing.band_rows = FW_BAND_ROWS;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        fw_hash hash = { FW_FNV_OFFSET, 0, 0 };
        lux_context *ctx = NULL;
        if (fw_scene_setup(&ctx, &hash, lux_work_size(&sizing, mid)) != 0)
            return;
        if (fw_scene_frame(ctx, 0) == LUX_OK && hash.state == reference)
            hi = mid;
        else
            lo = mid + 1;
    }
    fw_write("fw-scene: visible_triangles=");
    fw_write_u32((uint32_t)lo);
    fw_write(" work_min=");
    fw_write_u32((uint32_t)lux_work_size(&sizing, lo));
    fw_write("\n");
}
#endif

int main(void)
{
    fw_hash hash = { FW_FNV_OFFSET, 0, 0 };
    lux_desc sizing = { 0 };
    lux_context *ctx = NULL;
    lux_status status;
    lux_enum error;
    size_t need;

    /* Work area for every triangle of the mesh (enough whatever the view), and room for the draw
     * to light each of the mesh's vertices once (lux_draw_work_size); without that room lux still
     * draws, through a small vertex cache, lighting shared vertices more than once. */
    sizing.width = FW_WIDTH;
    sizing.height = FW_HEIGHT;
    sizing.band_rows = FW_BAND_ROWS;
#ifdef FW_SCENE_RP2040
    /* the variant that fits an RP2040's 264 KB with the rest of this firmware: records for
     * FW_SCENE_RP2040 triangles, no room to light each vertex once (the draw then lights through a
     * vertex cache in the work memory the records leave); the same bytes */
    need = lux_work_size(&sizing, (size_t)FW_SCENE_RP2040);
#else
    need = lux_work_size(&sizing, (size_t)fw_mesh_triangle_count) +
           lux_draw_work_size(&sizing, (size_t)fw_mesh_vertex_count);
#endif
    if (fw_scene_setup(&ctx, &hash, need) != 0)
        return 1;
    status = fw_scene_frames(ctx, &hash);

    if (status != LUX_OK)
        return fw_fail(lux_status_string(status), (uint32_t)status);
    error = lux_get_error(ctx);
    if (error != LUX_NO_ERROR)
        return fw_fail(lux_error_string(error), (uint32_t)error);
    if (hash.bad_band || hash.next_row != FW_HEIGHT)
        return fw_fail("bands missing, out of order or malformed, or the two frames differ; rows seen",
                       (uint32_t)hash.next_row);

    fw_write("fw-scene: context=");
    fw_write_u32((uint32_t)lux_context_size());
    fw_write(" work=");
    fw_write_u32((uint32_t)need);
    fw_write(" draw=");
#ifdef FW_SCENE_RP2040
    fw_write_u32(0u);
#else
    fw_write_u32((uint32_t)lux_draw_work_size(&sizing, (size_t)fw_mesh_vertex_count));
#endif
    fw_write(" stack=");
    fw_write_u32(fw_stack_used());
    fw_write(" checksum=");
    fw_write_hex64(hash.state);
    fw_write("\n");
#ifdef FW_SCENE_WORK_SEARCH
    fw_work_search(hash.state);
#endif
    return 0;
}
