/* The frame: where finished triangles and clears go. Immediate mode rasterises them at once into the
 * whole frame; deferred mode records them (desc.work) and lux_finish replays the records band by band
 * (small RAM: one band of colour and depth at a time) or tile by tile on the caller's job runner
 * (threads: each tile is owned by one job, so no pixel is ever shared). */
#include "lux_internal.h"

uint32_t lux__frame_flags(const lux_context *ctx)
{
    uint32_t f = 0;
    if ((ctx->enabled & LUX__EN_DEPTH_TEST) && ctx->desc.depth_format != LUX_DEPTH_NONE) {
        f |= LUX__R_DEPTH_TEST | ((ctx->depth_func - LUX_NEVER) << LUX__R_FUNC_SHIFT);
        if (ctx->depth_write) f |= LUX__R_DEPTH_WRITE;
    }
    if (ctx->enabled & LUX__EN_DITHER) f |= LUX__R_DITHER;
    if (ctx->enabled & LUX__EN_AFFINE) f |= LUX__R_AFFINE;
    return f;
}

void *lux__work_borrow(lux_context *ctx, size_t bytes, size_t records)
{
    if (!ctx->work) return NULL;
    /* in deferred mode the records the borrower may still produce must fit in front of it */
    size_t keep = ctx->deferred ? ctx->sink.count + 1 + records : 0;
    if (keep > (size_t)(ctx->work_end - ctx->work) / sizeof(lux__rtri)) return NULL;
    uint8_t *used = ctx->deferred ? (uint8_t *)(ctx->sink.rec + keep) : ctx->work;
    if (bytes > (size_t)(ctx->work_end - used)) return NULL;
    uint8_t *p = (uint8_t *)((uintptr_t)(ctx->work_end - bytes) & ~(uintptr_t)7u);
    if (p < used) return NULL;
    if (ctx->deferred) ctx->sink.cap = (size_t)(p - (uint8_t *)ctx->sink.rec) / sizeof(lux__rtri);
    return p;
}

void lux__work_return(lux_context *ctx)
{
    ctx->sink.cap = ctx->rec_cap_full;
}

void lux__run_jobs(const lux_context *ctx, lux_job_fn fn, void *arg, int count)
{
    if (lux__threads(ctx) > 1 && count > 1) {
        ctx->desc.jobs.run(ctx->desc.jobs.runner, fn, arg, count);
        return;
    }
    for (int i = 0; i < count; i++) fn(arg, i);
}

static void replay(const lux__target *target, const lux__rtri *t)
{
    if (t->flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) lux__raster_clear(target, t);
    else lux__raster_triangle(target, t);
}

typedef char lux__varyings_fit[(sizeof(lux__varyings) <= sizeof(lux__rtri)) ? 1 : -1];

/* Whether a triangle record touches the frame (computing its bounding box): a viewport may lie
 * outside the frame, and what falls outside is not recorded at all. */
static int in_frame(const lux_context *ctx, lux__rtri *r)
{
    return lux__raster_bbox(r) && r->bbox[0] < ctx->desc.width && r->bbox[1] < ctx->desc.height;
}

/* n records that go together (a triangle and, for per-pixel shading, its varyings): rasterised now,
 * or recorded whole or not at all. */
static void emit(lux_context *ctx, lux__sink *sink, const lux__rtri *r, size_t n)
{
    if (!ctx->deferred) {
        replay(&ctx->full, r);
        return;
    }
    if (sink->count + n <= sink->cap) {
        memcpy(sink->rec + sink->count, r, n * sizeof *r);
        sink->count += n;
    } else {
        sink->overflow = 1;
    }
}

void lux__frame_emit(lux_context *ctx, lux__sink *sink, const lux__rtri *t)
{
    lux__rtri r = *t;
    if (!(r.flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) && !in_frame(ctx, &r)) return;
    emit(ctx, sink, &r, 1);
}

void lux__frame_emit_phong(lux_context *ctx, lux__sink *sink, const lux__rtri *t, const lux__varyings *v)
{
    lux__rtri r[2];
    r[0] = *t;
    if (!in_frame(ctx, &r[0])) return;
    memset(&r[1], 0, sizeof r[1]);
    memcpy(&r[1], v, sizeof *v);
    emit(ctx, sink, r, 2); /* only immediate mode shades per pixel (lux.h), but records stay whole */
}

static void replay_rect(const lux_context *ctx, const lux__target *target)
{
    for (size_t i = 0; i < ctx->sink.count; i++) {
        const lux__rtri *t = &ctx->sink.rec[i];
        if (!(t->flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) &&
            (t->bbox[1] >= target->y1 || t->bbox[3] <= target->y0 || t->bbox[0] >= target->x1 ||
             t->bbox[2] <= target->x0))
            continue;
        replay(target, t);
    }
}

/* Tiles are bands of LUX__TILE_ROWS rows; each record is listed in the bins of the tiles its bounding
 * box touches (clears in all), in recording order, so a tile job reads only its own triangles. */
typedef struct tile_bins {
    const lux_context *ctx;
    const uint32_t *entry;       /* NULL: no memory for bins, every tile scans all records */
    uint32_t start[LUX_MAX_SIZE / LUX__TILE_ROWS + 2];
} tile_bins;

static void tile_rows(const lux_context *ctx, int index, int *y0, int *y1)
{
    *y0 = index * LUX__TILE_ROWS;
    *y1 = *y0 + LUX__TILE_ROWS < ctx->desc.height ? *y0 + LUX__TILE_ROWS : ctx->desc.height;
}

static void tile_job(void *arg, int index)
{
    const tile_bins *b = (const tile_bins *)arg;
    const lux_context *ctx = b->ctx;
    lux__target t = ctx->full;
    tile_rows(ctx, index, &t.y0, &t.y1);
    if (!b->entry) { replay_rect(ctx, &t); return; }
    for (uint32_t i = b->start[index]; i < b->start[index + 1]; i++) replay(&t, &ctx->sink.rec[b->entry[i]]);
}

static int is_clear(const lux__rtri *t) { return (t->flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) != 0; }

/* The tiles a record touches, first and last (last < first: none). */
static void tile_span(const lux__rtri *r, int tiles, int *first, int *last)
{
    if (is_clear(r)) { *first = 0; *last = tiles - 1; return; }
    *first = r->bbox[1] / LUX__TILE_ROWS;
    *last = (r->bbox[3] - 1) / LUX__TILE_ROWS;
    if (*last > tiles - 1) *last = tiles - 1;
}

static void bin_records(lux_context *ctx, tile_bins *b, int tiles)
{
    b->ctx = ctx;
    b->entry = NULL;
    memset(b->start, 0, sizeof b->start);
    size_t total = 0;
    for (size_t i = 0; i < ctx->sink.count; i++) {
        const lux__rtri *r = &ctx->sink.rec[i];
        int a, z;
        tile_span(r, tiles, &a, &z);
        for (int k = a; k <= z; k++) b->start[k + 1]++;
        if (z >= a) total += (size_t)(z - a + 1);
    }
    if (total > UINT32_MAX) return;
    uint32_t *entry = (uint32_t *)lux__work_borrow(ctx, total * sizeof(uint32_t), 0);
    if (!entry) return;
    for (int k = 0; k < tiles; k++) b->start[k + 1] += b->start[k];
    uint32_t fill[LUX_MAX_SIZE / LUX__TILE_ROWS + 2];
    memcpy(fill, b->start, sizeof(uint32_t) * (size_t)(tiles + 1));
    for (size_t i = 0; i < ctx->sink.count; i++) {
        const lux__rtri *r = &ctx->sink.rec[i];
        int a, z;
        tile_span(r, tiles, &a, &z);
        for (int k = a; k <= z; k++) entry[fill[k]++] = (uint32_t)i;
    }
    b->entry = entry;
}

static void flush(const lux_context *ctx, int y, int rows, const uint8_t *color)
{
    if (!ctx->desc.flush) return;
    lux_band b;
    b.y = y;
    b.rows = rows;
    b.width = ctx->desc.width;
    b.format = ctx->desc.format;
    b.color = color;
    b.color_stride = ctx->desc.color_stride;
    ctx->desc.flush(ctx->desc.user, &b);
}

lux_status lux_finish(lux_context *ctx)
{
    LUX__CHECK_RET(ctx, LUX_ERR_ARGUMENT);
    if (ctx->prim_mode) { lux__error(ctx, LUX_INVALID_OPERATION); return LUX_ERR_ARGUMENT; }
    const lux_desc *d = &ctx->desc;
    if (!ctx->deferred) {
        flush(ctx, 0, d->height, ctx->full.color);
        return LUX_OK;
    }
    if (d->band_rows > 0) {
        for (int y = 0; y < d->height; y += d->band_rows) {
            lux__target t = ctx->full;
            t.buf_y0 = y;
            t.y0 = y;
            t.y1 = y + d->band_rows < d->height ? y + d->band_rows : d->height;
            /* a band starts as GL's initial frame: black, depth 1, whatever the last band left */
            lux__rtri init;
            memset(&init, 0, sizeof init);
            init.flags = LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH;
            init.v[0].z = LUX__Z_ONE;
            lux__raster_clear(&t, &init);
            replay_rect(ctx, &t);
            flush(ctx, y, t.y1 - y, t.color);
        }
    } else {
        int tiles = (d->height + LUX__TILE_ROWS - 1) / LUX__TILE_ROWS;
        tile_bins bins;
        bin_records(ctx, &bins, tiles);
        lux__run_jobs(ctx, tile_job, &bins, tiles);
        lux__work_return(ctx);
        flush(ctx, 0, d->height, ctx->full.color);
    }
    ctx->sink.count = 0;
    if (ctx->sink.overflow) {
        ctx->sink.overflow = 0;
        return LUX_ERR_WORK;
    }
    return LUX_OK;
}
