/* The context and what the parts of the core share. Private: not installed. */
#ifndef LUX_INTERNAL_H
#define LUX_INTERNAL_H
#include <stddef.h>
#include <stdint.h>
#include "lux_compiler.h"
#include "lux_mem.h"
#include "lux/lux.h"
#include "raster/raster.h"
#include "math/fixed_matrix.h"

#if LUX__ARMV6M_ASM
/* primitive.inc's fixed-point project (window x, y, z and the reciprocal of w of clip
 * coordinates c with w > 0) in Armv6-M assembly: lib/pipeline/project_armv6m.c */
void lux__project_armv6m(const int32_t c[4], const int *vp, int height, lux__rvert *rv);
#endif

#define LUX__MAGIC 0x6c757821u        /* "lux!": catches an uninitialised or foreign pointer */
#define LUX__VCACHE_SIZE 32           /* draw_elements cache without work memory (power of two) */
#define LUX__VCACHE_SLACK 32          /* records a borrowed vertex cache leaves before it: more than one
                                         vertex can make (a quad's two triangles, each clipped into a fan
                                         of up to 7, per-pixel shading's two records each) */
#define LUX__TILE_ROWS 128            /* rows of a tile job when rendering with threads, at most */
#define LUX__TILE_ROWS_MIN 16         /* and at least (each tile a triangle touches sets it up again) */
/* lux_hint's bounds on the affine error, as log2 of 4 x the bound in 1/256 level (set_weights):
 * 1/8 level (128 = 2^7) and 1 level (1024 = 2^10); LUX_NICEST is -1. Both count in the target's
 * finest colour step (ctx->persp_step_bits more) unless it dithers. */
#define LUX__PERSP_SLACK_DONT_CARE 7
#define LUX__PERSP_SLACK_FASTEST 10
#define LUX__MAX_PARTS 32             /* jobs one draw is split into at most */
/* vertices (or triangles) a draw's part needs to be worth handing out: a host's threads take
 * microseconds to start a batch, a microcontroller's second core (embedded/dual_core.c) some
 * hundred instructions */
/* A draw's assembly in this many parts a thread: the parts' records join the frame closed up when
 * the next draw records (lux__frame_settle moves all but the first part's), and a
 * microcontroller's second core takes its jobs statically (dual_core.c): two a core there (the
 * two-core bunny in an RP2040-sized work area, drawn in runs: 8.48 M on the busier core against
 * 8.56 M with four; lit once, 7.45 M against 7.47 M), four on hosts, whose threads take jobs as
 * they come */
#if LUX__STRETCHED_JOBS
#define LUX__ASSEMBLY_PARTS 4
#else
#define LUX__ASSEMBLY_PARTS 2
#endif
#ifndef LUX__PART_MIN /* (test-halves sets the microcontrollers' on the host) */
#if LUX__STRETCHED_JOBS
#define LUX__PART_MIN 1024
#else
#define LUX__PART_MIN 256
#endif
#endif
#define LUX__PEND_MAX 8               /* a parallel draw's parts left where they were filled */

/* ctx->enabled bits */
#define LUX__EN_LIGHTING 0x001u
#define LUX__EN_DEPTH_TEST 0x002u
#define LUX__EN_CULL_FACE 0x004u
#define LUX__EN_NORMALIZE 0x008u
#define LUX__EN_RESCALE 0x010u
#define LUX__EN_COLOR_MATERIAL 0x020u
#define LUX__EN_DITHER 0x040u
#define LUX__EN_PHONG 0x080u
#define LUX__EN_AFFINE 0x100u

/* ctx->dirty bits: which derived state validate() must recompute */
#define LUX__DIRTY_NORMAL_MATRIX 0x1u
#define LUX__DIRTY_LIGHTS 0x2u

/* A matrix of each pipeline (MATRIX in scalar_*.h): the float one is 16 floats, column-major; the
 * fixed one keeps a mantissa per entry and an exponent per column (math/fixed_matrix.h). */
typedef struct lux__mat_f {
    float m[16];
} lux__mat_f;

#define SCALAR float
#define MATRIX lux__mat_f
#define TAG(name) name##_f
#include "pipeline/state_types.inc"
#undef SCALAR
#undef MATRIX
#undef TAG
#define SCALAR lux_fixed
#define MATRIX lux__mat_x
#define TAG(name) name##_x
#include "pipeline/state_types.inc"
#undef SCALAR
#undef MATRIX
#undef TAG

/* Where a pipeline puts finished triangles in deferred mode: the frame's records, or, while jobs
 * assemble in parallel, one job's share of them. */
typedef struct lux__sink {
    lux__rtri *rec;
    size_t count, cap;
    int overflow;
} lux__sink;

typedef struct lux__array {
    int enabled, size, stride;
    lux_enum type;
    const void *pointer;
} lux__array;

struct lux_context {
    uint32_t magic;
    lux_desc desc;                 /* as given, defaults filled in */
    lux_enum error;
    /* state both pipelines share (integers) */
    uint32_t enabled;              /* LUX__EN_* */
    uint32_t lights_on;            /* bit i: LUX_LIGHT0 + i enabled */
    uint32_t dirty;                /* LUX__DIRTY_* */
    lux_enum matrix_mode;
    int mv_top, proj_top;          /* stack tops (0 = one matrix) */
    lux_enum shade_model, front_face, cull_mode, depth_func;
    int depth_write;
    int local_viewer, two_side;
    lux_enum cm_face, cm_mode;
    int viewport[4];               /* x, y (from the bottom), width, height */
    uint8_t clear_color[4];
    uint32_t clear_depth;          /* units of 2^-30 */
    /* begin/end */
    lux_enum prim_mode;            /* 0 outside begin/end */
    uint32_t prim_count;           /* vertices received since begin */
    lux__array array[3];           /* vertex, normal, colour */
    /* frame */
    int deferred;                  /* clears and triangles are recorded, rendered by lux_finish */
    int lazy_lighting;             /* a draw on one thread lights only the vertices that drawn
                                      triangles use (draw_lit_once); LUX__LAZY_LIGHTING */
    lux__sink sink;                /* the recorded frame (deferred mode) */
    /* the last parallel draw's records, left in its parts' shares (lux__frame_add_parts): part p
     * holds pend_count[p] records from sink.rec + pend_start[p]; they follow the sink's count */
    int pend_parts;
    uint32_t pend_start[LUX__PEND_MAX], pend_count[LUX__PEND_MAX];
    uint8_t *work, *work_end;      /* desc.work, aligned: records from the start, a draw's lit
                                      vertices borrowed from the end */
    size_t rec_cap_full;           /* sink.cap when no draw borrows the end */
    int persp_slack;               /* lux_hint: log2 of 4 x the affine error allowed, in 1/256 level (-1: none) */
    int persp_step_bits;           /* log2 of the target's finest colour step in 8-bit levels, at
                                      most (8 - a channel's most bits: RGB565 2, its green steps
                                      being 255 / 63 levels); lux_hint's bounds are in those steps */
    uint32_t ahead_culled;         /* triangles culled ahead of their vertices' transform (fixed
                                      point's lazy lighting: primitive.inc), counted for the tests */
    uint32_t lit_runs;             /* runs of a triangle list lit once each (draw_runs), for the tests */
    union {
#ifndef LUX_NO_FLOAT
        lux__state_f f;
#endif
        lux__state_x x;
    } s;
    lux__target full;              /* immediate mode: the whole frame (after the pipelines' state:
                                      what the triangles read per draw stays near the start) */
};

static inline int lux__is_fixed(const lux_context *ctx)
{
#ifdef LUX_NO_FLOAT
    (void)ctx;
    return 1;
#else
    return ctx->desc.numeric == LUX_FIXED;
#endif
}

/* Record the first error only, as GL. */
static inline void lux__error(lux_context *ctx, lux_enum e)
{
    if (ctx->error == LUX_NO_ERROR) ctx->error = e;
}

/* A checked context or return: every entry point starts with this. */
#define LUX__CHECK(ctx) do { if (!(ctx) || (ctx)->magic != LUX__MAGIC) return; } while (0)
#define LUX__CHECK_RET(ctx, v) do { if (!(ctx) || (ctx)->magic != LUX__MAGIC) return (v); } while (0)
/* GL: most calls are INVALID_OPERATION between begin and end. */
#define LUX__OUTSIDE_BEGIN(ctx) do { LUX__CHECK(ctx); \
    if ((ctx)->prim_mode) { lux__error((ctx), LUX_INVALID_OPERATION); return; } } while (0)

/* frame.c: a finished triangle or a clear goes to the frame (raster now, or record into sink).
 * A triangle comes with its bounding box set and not empty (lux__raster_bbox or _of). t may be the
 * sink's next free record (lux__frame_slot): then recording copies nothing. */
void lux__frame_emit(lux_context *ctx, lux__sink *sink, lux__rtri *t);
/* Where to build the next triangle for lux__frame_emit: in deferred mode the sink's next free
 * record, so that the record is written once, else (or when the sink is full) scratch. */
static inline lux__rtri *lux__frame_slot(const lux_context *ctx, const lux__sink *sink, lux__rtri *scratch)
{
    if (!ctx->deferred || sink->count >= sink->cap) return scratch;
    /* the slot four records on, owned before it is written: with threads another core read it
     * when it replayed the last frame */
    if (sink->count + 4 < sink->cap) LUX__PREFETCH(&sink->rec[sink->count + 4], sizeof(lux__rtri), 1);
    return &sink->rec[sink->count];
}
/* frame.c: the records of a parallel draw's parts (filled in shares of the free records, in
 * order) join the frame. Up to LUX__PEND_MAX parts stay where they are, to be binned there; more
 * are closed up at once. lux__frame_settle closes them up; anything that records into ctx->sink
 * (a clear, begin/end, a draw) settles first. */
void lux__frame_add_parts(lux_context *ctx, const lux__sink *part, int parts);
void lux__frame_settle(lux_context *ctx);
/* frame.c: a per-pixel shaded triangle and its varyings (two records, or none when only one fits). */
void lux__frame_emit_phong(lux_context *ctx, lux__sink *sink, const lux__rtri *t, const lux__varyings *v);
/* frame.c: borrow `bytes` (aligned to 8) from the end of the work memory for the current draw, or
 * NULL when they do not fit beside the records and room for `records` more (the most the borrower
 * will record); lux__work_return gives them back. */
void *lux__work_borrow(lux_context *ctx, size_t bytes, size_t records);
void lux__work_return(lux_context *ctx);
/* Bytes a borrow could take now with no records reserved (lux__work_borrow's room, less alignment) */
size_t lux__work_room(const lux_context *ctx);
/* frame.c: run fn(arg, i) for i < count on the caller's job runner (or in this thread). */
void lux__run_jobs(const lux_context *ctx, lux_job_fn fn, void *arg, int count);
/* Lazy lighting's default (lux_init): on for microcontrollers, where a vertex that only culled
 * triangles use costs thousands of instructions to light (Cortex-M0+ bunny: 20.82 M -> 18.60 M a
 * frame); off on hosts, where the float lanes light a block whose lights all face away for little
 * and one thread lighting lazily while threads light eagerly would make the threads' speed-up a
 * comparison of two algorithms (the same bytes either way; tests switch it on). */
#ifndef LUX__LAZY_LIGHTING
#define LUX__LAZY_LIGHTING (!LUX__STRETCHED_JOBS)
#endif
static inline int lux__threads(const lux_context *ctx)
{
    return ctx->desc.jobs.run && ctx->desc.jobs.threads > 1 ? ctx->desc.jobs.threads : 1;
}
/* The part of a draw's vertices or triangles that job `job` of `parts` takes. The pthreads runner
 * (extra/threads) gives thread t of T the jobs t, t + T, t + 2T ... first, so job j takes part
 * (j mod T) parts / T + j / T: each thread lights and assembles one stretch of the draw, not every
 * T-th part. A triangle's vertices lie near it in most meshes' lists, so more of them were lit by
 * its own core (the bunny: 77% instead of 53%), and fewer lit vertices move between the caches:
 * S2 and S4 1.3-1.9% faster on 2 threads. Microcontrollers keep every T-th part
 * (LUX__STRETCHED_JOBS). */
static inline int lux__job_part(int job, int parts, int threads)
{
    if (!LUX__STRETCHED_JOBS || threads < 2 || parts % threads != 0) return job;
    return (job % threads) * (parts / threads) + job / threads;
}
/* Items [*lo, *hi) of job p when n items are split into `parts` jobs as evenly as they go. */
static inline void lux__part_range(int64_t n, int parts, int p, int64_t *lo, int64_t *hi)
{
    *lo = n * p / parts;
    *hi = n * (p + 1) / parts;
}
/* pipeline/indices.c: the smallest and largest index (*lo > *hi: none) of a draw's lists (NULL:
 * one list of consecutive vertices from `first`), nindices in all; with threads and many indices
 * as jobs. */
void lux__index_range(const lux_context *ctx, lux_enum type, int first, const int *counts, const void *const *lists,
                      int drawcount, int64_t nindices, int32_t *lo, int32_t *hi);
/* frame.c: the flags word of a triangle record under the current state. */
uint32_t lux__frame_flags(const lux_context *ctx);

/* For the tests (tests/core/test_light_lanes.c): the front and back colours and the clip
 * coordinates a float draw would give vertices first .. first + count - 1 of the arrays, eight at
 * a time (lanes; 0 when light_lanes does not apply to the state or is not compiled in) or one at
 * a time; 1 when done. */
#ifndef LUX_NO_FLOAT
int lux__light_arrays_f(lux_context *ctx, int first, int count, int lanes, float (*colors)[2][4], float (*clip)[4]);
#endif
/* Culling ahead of the transform, fixed point (primitive.inc): array vertex i's rough and exact window
 * positions, for tests/core/test_ahead.c */
int lux__ahead_probe_x(lux_context *ctx, int32_t i, int32_t out[6]);

/* The two pipelines' functions (pipe_float.c, pipe_fixed.c). */
#define SCALAR float
#define MAT_SCALAR float
#define TAG(name) name##_f
#include "pipeline/pipeline_decls.inc"
#undef SCALAR
#undef MAT_SCALAR
#undef TAG
#define SCALAR lux_fixed
#define MAT_SCALAR lux__wide
#define TAG(name) name##_x
#include "pipeline/pipeline_decls.inc"
#undef SCALAR
#undef MAT_SCALAR
#undef TAG

#endif
