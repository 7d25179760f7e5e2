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

static void replay(const lux__target *target, const lux__rtri *t)
{
    if (t->flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) lux__raster_clear(target, t);
    else lux__raster_triangle(target, t);
}

void lux__frame_emit(lux_context *ctx, const lux__rtri *t)
{
    lux__rtri r = *t;
    int is_clear = (r.flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) != 0;
    if (!is_clear && !lux__raster_bbox(&r)) return;
    if (!ctx->deferred) {
        replay(&ctx->full, &r);
        return;
    }
    if (ctx->rec_count < ctx->rec_cap) ctx->rec[ctx->rec_count++] = r;
    else ctx->rec_overflow = 1;
}

static void replay_rect(const lux_context *ctx, const lux__target *target)
{
    for (size_t i = 0; i < ctx->rec_count; i++) {
        const lux__rtri *t = &ctx->rec[i];
        if (!(t->flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) &&
            (t->bbox[1] >= target->y1 || t->bbox[3] <= target->y0 || t->bbox[0] >= target->x1 ||
             t->bbox[2] <= target->x0))
            continue;
        replay(target, t);
    }
}

static void tile_job(void *arg, int index)
{
    const lux_context *ctx = (const lux_context *)arg;
    lux__target t = ctx->full;
    t.y0 = index * LUX__TILE_ROWS;
    t.y1 = t.y0 + LUX__TILE_ROWS < ctx->desc.height ? t.y0 + LUX__TILE_ROWS : ctx->desc.height;
    replay_rect(ctx, &t);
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
        if (d->jobs.run) d->jobs.run(d->jobs.runner, tile_job, ctx, tiles);
        else for (int i = 0; i < tiles; i++) tile_job(ctx, i);
        flush(ctx, 0, d->height, ctx->full.color);
    }
    ctx->rec_count = 0;
    if (ctx->rec_overflow) {
        ctx->rec_overflow = 0;
        return LUX_ERR_WORK;
    }
    return LUX_OK;
}
