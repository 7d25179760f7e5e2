/* Context creation, errors, and the state both pipelines share: enables, per-fragment state,
 * viewport, clears, begin/end and the client arrays. */
#include "lux_internal.h"

typedef char lux__context_fits[(sizeof(struct lux_context) <= LUX_CONTEXT_SIZE_MAX) ? 1 : -1];
typedef char lux__record_bytes[(sizeof(lux__rtri) == LUX_RECORD_BYTES) ? 1 : -1];
typedef char lux__lit_vertex_bytes[(sizeof(lux__lit_vertex_x) == LUX_LIT_VERTEX_BYTES) ? 1 : -1];
#ifndef LUX_NO_FLOAT
typedef char lux__lit_vertex_f_bytes[(sizeof(lux__lit_vertex_f) == LUX_LIT_VERTEX_BYTES) ? 1 : -1];
#endif

size_t lux_context_size(void) { return sizeof(struct lux_context); }

size_t lux_work_size(const lux_desc *desc, size_t triangles)
{
    (void)desc; /* the record size is the same for every configuration */
    if (triangles > (SIZE_MAX - 16) / sizeof(lux__rtri)) return SIZE_MAX;
    if (triangles == 0) triangles = 1; /* lux_init wants room for one record */
    return triangles * sizeof(lux__rtri) + 16; /* 16: room to align the start */
}

size_t lux_draw_work_size(const lux_desc *desc, size_t vertices)
{
    (void)desc;
    /* + 8: alignment; + two records: the borrowing keeps one record spare in front of the vertices
     * (lux__work_borrow), and a frame's clear takes one that a count of triangles leaves out */
    if (vertices > (SIZE_MAX - 8 - 2 * sizeof(lux__rtri)) / LUX_LIT_VERTEX_BYTES) return SIZE_MAX;
    return vertices * LUX_LIT_VERTEX_BYTES + 8 + 2 * sizeof(lux__rtri);
}

static int rows_of(const lux_desc *d)
{
    if (d->band_rows <= 0) return d->height;
    int n = d->band_buffers > 1 && d->band_buffers <= LUX_MAX_THREADS ? d->band_buffers : 1;
    int64_t rows = (int64_t)d->band_rows * n; /* (the frame holds the rows there are) */
    return rows < d->height ? (int)rows : d->height;
}

size_t lux_color_buffer_size(const lux_desc *d)
{
    if (!d || d->width < 1 || d->height < 1 || d->width > LUX_MAX_SIZE || d->height > LUX_MAX_SIZE) return 0;
    lux_format f = d->format ? d->format : LUX_RGBA8888;
    size_t stride = d->color_stride > 0 ? (size_t)d->color_stride : lux_format_row_bytes(f, d->width);
    return stride * (size_t)rows_of(d);
}

size_t lux_depth_buffer_size(const lux_desc *d)
{
    if (!d || d->width < 1 || d->height < 1 || d->width > LUX_MAX_SIZE || d->height > LUX_MAX_SIZE) return 0;
    lux_depth_format z = d->depth_format ? d->depth_format : LUX_DEPTH32;
    if (z == LUX_DEPTH_NONE) return 0;
    size_t bpp = z == LUX_DEPTH16 ? 2u : 4u;
    size_t stride = d->depth_stride > 0 ? (size_t)d->depth_stride : bpp * (size_t)d->width;
    return stride * (size_t)rows_of(d);
}

const char *lux_status_string(lux_status s)
{
    switch (s) {
    case LUX_OK: return "ok";
    case LUX_ERR_ARGUMENT: return "invalid argument";
    case LUX_ERR_STORAGE: return "context storage too small or misaligned";
    case LUX_ERR_WORK: return "work memory missing or too small";
    case LUX_ERR_UNSUPPORTED: return "unsupported in this build";
    }
    return "unknown status";
}

lux_status lux_init(lux_context **out, void *mem, size_t mem_size, const lux_desc *desc_in)
{
    if (!out) return LUX_ERR_ARGUMENT;
    *out = NULL;
    if (!desc_in) return LUX_ERR_ARGUMENT;
    if (!mem || mem_size < sizeof(lux_context) || ((uintptr_t)mem & 7u)) return LUX_ERR_STORAGE;
    lux_desc d = *desc_in;
    if (d.width < 1 || d.height < 1 || d.width > LUX_MAX_SIZE || d.height > LUX_MAX_SIZE) return LUX_ERR_ARGUMENT;
#ifdef LUX_NO_FLOAT
    if (d.numeric == LUX_NUMERIC_DEFAULT) d.numeric = LUX_FIXED;
    if (d.numeric != LUX_FIXED) return LUX_ERR_UNSUPPORTED;
#else
    if (d.numeric == LUX_NUMERIC_DEFAULT) d.numeric = LUX_FLOAT;
    if (d.numeric != LUX_FLOAT && d.numeric != LUX_FIXED) return LUX_ERR_ARGUMENT;
#endif
    if (d.format == LUX_FORMAT_DEFAULT) d.format = LUX_RGBA8888;
    if ((unsigned)d.format >= LUX_FORMAT_COUNT) return LUX_ERR_ARGUMENT;
    if (!((LUX_FORMATS >> d.format) & 1u)) return LUX_ERR_UNSUPPORTED;
    if (d.depth_format == LUX_DEPTH_DEFAULT) d.depth_format = LUX_DEPTH32;
    if (d.depth_format != LUX_DEPTH_NONE && d.depth_format != LUX_DEPTH16 && d.depth_format != LUX_DEPTH32)
        return LUX_ERR_ARGUMENT;
    if (!d.color) return LUX_ERR_ARGUMENT;
    size_t row = lux_format_row_bytes(d.format, d.width);
    if (d.color_stride == 0) d.color_stride = (int)row;
    if (d.color_stride < 0 || (size_t)d.color_stride < row) return LUX_ERR_ARGUMENT;
    if (d.depth_format != LUX_DEPTH_NONE) {
        if (!d.depth) return LUX_ERR_ARGUMENT;
        int zrow = (d.depth_format == LUX_DEPTH16 ? 2 : 4) * d.width;
        if (d.depth_stride == 0) d.depth_stride = zrow;
        if (d.depth_stride < zrow) return LUX_ERR_ARGUMENT;
        unsigned zalign = d.depth_format == LUX_DEPTH16 ? 2u : 4u; /* the rasteriser reads words */
        if (((uintptr_t)d.depth & (zalign - 1u)) || ((unsigned)d.depth_stride & (zalign - 1u))) return LUX_ERR_ARGUMENT;
    } else {
        d.depth = NULL;
        d.depth_stride = 0;
    }
    if (d.band_rows < 0 || d.band_buffers < 0 || d.band_buffers > LUX_MAX_THREADS) return LUX_ERR_ARGUMENT;
    if (d.band_rows >= d.height) d.band_rows = 0; /* one band holds the whole frame */
    if (d.band_buffers == 0) d.band_buffers = 1;
    /* (the job counts are multiples of the thread count, in int) */
    if (d.jobs.threads < 0 || d.jobs.threads > LUX_MAX_THREADS || (d.jobs.threads > 1 && !d.jobs.run))
        return LUX_ERR_ARGUMENT;
    if (d.jobs.threads == 0) d.jobs.threads = 1;

    lux_context *ctx = (lux_context *)mem;
    memset(ctx, 0, sizeof *ctx);
    ctx->desc = d;
    ctx->deferred = d.band_rows > 0 || d.jobs.threads > 1;
    ctx->lazy_lighting = LUX__LAZY_LIGHTING;
    if (d.work && d.work_size >= 16) {
        uintptr_t p = (uintptr_t)d.work, aligned = (p + 7u) & ~(uintptr_t)7u;
        ctx->work = (uint8_t *)aligned;
        ctx->work_end = (uint8_t *)d.work + d.work_size;
    }
    if (ctx->deferred) {
        if (!ctx->work || (size_t)(ctx->work_end - ctx->work) < sizeof(lux__rtri)) return LUX_ERR_WORK;
        ctx->sink.rec = (lux__rtri *)(void *)ctx->work;
        ctx->rec_cap_full = ctx->sink.cap = (size_t)(ctx->work_end - ctx->work) / sizeof(lux__rtri);
    }
    lux__target *t = &ctx->full;
    t->color = (uint8_t *)d.color;
    t->color_stride = d.color_stride;
    t->depth = (uint8_t *)d.depth;
    t->depth_stride = d.depth_stride;
    t->x1 = d.width;
    t->y1 = d.height;
    t->format = d.format;
    t->shade_user = ctx;
#ifndef LUX_NO_FLOAT
    t->shade = d.numeric == LUX_FLOAT ? lux__shade_pixel_f : lux__shade_pixel_x;
#else
    t->shade = lux__shade_pixel_x;
#endif
    t->depth_format = d.depth_format;

    ctx->matrix_mode = LUX_MODELVIEW;
    ctx->shade_model = LUX_SMOOTH;
    ctx->front_face = LUX_CCW;
    ctx->cull_mode = LUX_BACK;
    ctx->depth_func = LUX_LESS;
    ctx->depth_write = 1;
    ctx->persp_slack = LUX__PERSP_SLACK_DONT_CARE;
    switch (d.format) { /* 8 - the most bits of a channel */
    case LUX_RGB565: case LUX_RGB565BE: ctx->persp_step_bits = 2; break;
    case LUX_RGB332: ctx->persp_step_bits = 5; break;
    case LUX_MONO1: ctx->persp_step_bits = 7; break;
    default: ctx->persp_step_bits = 0; break;
    }
    ctx->cm_face = LUX_FRONT_AND_BACK;
    ctx->cm_mode = LUX_AMBIENT_AND_DIFFUSE;
    ctx->viewport[2] = d.width;
    ctx->viewport[3] = d.height;
    ctx->clear_depth = LUX__Z_ONE;
    for (int i = 0; i < 3; i++) ctx->array[i].size = 4;
    ctx->array[1].size = 3;
    for (int i = 0; i < 3; i++) ctx->array[i].type = LUX_FIXED_TYPE;
#ifndef LUX_NO_FLOAT
    for (int i = 0; i < 3; i++) ctx->array[i].type = LUX_FLOAT_TYPE;
    if (d.numeric == LUX_FLOAT) lux__reset_f(ctx);
    else
#endif
        lux__reset_x(ctx);
    ctx->magic = LUX__MAGIC;
    *out = ctx;
    return LUX_OK;
}

const lux_desc *lux_get_desc(const lux_context *ctx)
{
    LUX__CHECK_RET(ctx, NULL);
    return &ctx->desc;
}

const char *lux_numeric_name(const lux_context *ctx)
{
    LUX__CHECK_RET(ctx, "none");
    return lux__is_fixed(ctx) ? "fixed" : "float";
}

lux_enum lux_get_error(lux_context *ctx)
{
    LUX__CHECK_RET(ctx, LUX_INVALID_OPERATION);
    lux_enum e = ctx->error;
    ctx->error = LUX_NO_ERROR;
    return e;
}

const char *lux_error_string(lux_enum e)
{
    switch (e) {
    case LUX_NO_ERROR: return "no error";
    case LUX_INVALID_ENUM: return "invalid enum";
    case LUX_INVALID_VALUE: return "invalid value";
    case LUX_INVALID_OPERATION: return "invalid operation";
    case LUX_STACK_OVERFLOW: return "stack overflow";
    case LUX_STACK_UNDERFLOW: return "stack underflow";
    case LUX_OUT_OF_MEMORY: return "out of memory";
    default: return "unknown error";
    }
}

/* ---- enables ---- */

static uint32_t cap_bit(lux_enum cap)
{
    switch (cap) {
    case LUX_LIGHTING: return LUX__EN_LIGHTING;
    case LUX_DEPTH_TEST: return LUX__EN_DEPTH_TEST;
    case LUX_CULL_FACE: return LUX__EN_CULL_FACE;
    case LUX_NORMALIZE: return LUX__EN_NORMALIZE;
    case LUX_RESCALE_NORMAL: return LUX__EN_RESCALE;
    case LUX_COLOR_MATERIAL: return LUX__EN_COLOR_MATERIAL;
    case LUX_DITHER: return LUX__EN_DITHER;
    case LUX_PHONG_SPECULAR: return LUX__EN_PHONG;
    case LUX_AFFINE: return LUX__EN_AFFINE;
    default: return 0;
    }
}

static void track_color(lux_context *ctx)
{
#ifndef LUX_NO_FLOAT
    if (!lux__is_fixed(ctx)) { lux__track_color_f(ctx); return; }
#endif
    lux__track_color_x(ctx);
}

static void set_cap(lux_context *ctx, lux_enum cap, int on)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (cap >= LUX_LIGHT0 && cap < LUX_LIGHT0 + LUX_MAX_LIGHTS) {
        uint32_t bit = 1u << (cap - LUX_LIGHT0);
        ctx->lights_on = on ? (ctx->lights_on | bit) : (ctx->lights_on & ~bit);
        return;
    }
    uint32_t bit = cap_bit(cap);
    if (!bit) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    ctx->enabled = on ? (ctx->enabled | bit) : (ctx->enabled & ~bit);
    if (on && bit == LUX__EN_COLOR_MATERIAL) track_color(ctx);
    if (bit == LUX__EN_COLOR_MATERIAL) ctx->dirty |= LUX__DIRTY_LIGHTS; /* material x light products */
}

void lux_enable(lux_context *ctx, lux_enum cap) { set_cap(ctx, cap, 1); }
void lux_disable(lux_context *ctx, lux_enum cap) { set_cap(ctx, cap, 0); }

int lux_is_enabled(lux_context *ctx, lux_enum cap)
{
    LUX__CHECK_RET(ctx, 0);
    if (ctx->prim_mode) { lux__error(ctx, LUX_INVALID_OPERATION); return 0; } /* as GL, between begin and end */
    if (cap >= LUX_LIGHT0 && cap < LUX_LIGHT0 + LUX_MAX_LIGHTS) return (ctx->lights_on >> (cap - LUX_LIGHT0)) & 1u;
    uint32_t bit = cap_bit(cap);
    if (!bit) { lux__error(ctx, LUX_INVALID_ENUM); return 0; }
    return (ctx->enabled & bit) != 0;
}

/* ---- per-fragment state ---- */

void lux_shade_model(lux_context *ctx, lux_enum mode)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (mode != LUX_FLAT && mode != LUX_SMOOTH && mode != LUX_PHONG) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    ctx->shade_model = mode;
}

void lux_hint(lux_context *ctx, lux_enum target, lux_enum mode)
{
    LUX__OUTSIDE_BEGIN(ctx);
    int slack;
    switch (mode) {
    case LUX_DONT_CARE: slack = LUX__PERSP_SLACK_DONT_CARE; break;
    case LUX_FASTEST: slack = LUX__PERSP_SLACK_FASTEST; break;
    case LUX_NICEST: slack = -1; break;
    default: lux__error(ctx, LUX_INVALID_ENUM); return;
    }
    switch (target) {
    case LUX_PERSPECTIVE_CORRECTION_HINT: ctx->persp_slack = slack; break;
    /* GL's hints for what lux does not draw: accepted, nothing to change */
    case LUX_POINT_SMOOTH_HINT: case LUX_LINE_SMOOTH_HINT: case LUX_POLYGON_SMOOTH_HINT:
    case LUX_FOG_HINT: case LUX_GENERATE_MIPMAP_HINT: break;
    default: lux__error(ctx, LUX_INVALID_ENUM); break;
    }
}

void lux_front_face(lux_context *ctx, lux_enum mode)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (mode != LUX_CW && mode != LUX_CCW) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    ctx->front_face = mode;
}

void lux_cull_face(lux_context *ctx, lux_enum mode)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (mode != LUX_FRONT && mode != LUX_BACK && mode != LUX_FRONT_AND_BACK) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    ctx->cull_mode = mode;
}

void lux_depth_func(lux_context *ctx, lux_enum func)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (func < LUX_NEVER || func > LUX_ALWAYS) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    ctx->depth_func = func;
}

void lux_depth_mask(lux_context *ctx, int write)
{
    LUX__OUTSIDE_BEGIN(ctx);
    ctx->depth_write = write != 0;
}

void lux_color_material(lux_context *ctx, lux_enum face, lux_enum mode)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (face != LUX_FRONT && face != LUX_BACK && face != LUX_FRONT_AND_BACK) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (mode != LUX_AMBIENT && mode != LUX_DIFFUSE && mode != LUX_SPECULAR && mode != LUX_EMISSION &&
        mode != LUX_AMBIENT_AND_DIFFUSE) {
        lux__error(ctx, LUX_INVALID_ENUM);
        return;
    }
    ctx->cm_face = face;
    ctx->cm_mode = mode;
    track_color(ctx);
}

void lux_viewport(lux_context *ctx, int x, int y, int width, int height)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (width < 0 || height < 0) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    /* GL clamps the size to the implementation's maximum silently; the origin is kept in a range
     * that keeps every window coordinate inside the rasteriser's 64-bit products */
    if (width > LUX_MAX_SIZE) width = LUX_MAX_SIZE;
    if (height > LUX_MAX_SIZE) height = LUX_MAX_SIZE;
    if (x < -LUX_MAX_SIZE) x = -LUX_MAX_SIZE;
    if (x > LUX_MAX_SIZE) x = LUX_MAX_SIZE;
    if (y < -LUX_MAX_SIZE) y = -LUX_MAX_SIZE;
    if (y > LUX_MAX_SIZE) y = LUX_MAX_SIZE;
    ctx->viewport[0] = x; ctx->viewport[1] = y; ctx->viewport[2] = width; ctx->viewport[3] = height;
}

void lux_clear(lux_context *ctx, lux_bitfield mask)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (mask & ~(lux_bitfield)(LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    lux__rtri c;
    memset(&c, 0, sizeof c);
    /* GL: the depth write mask and dithering apply to clears too */
    if (mask & LUX_COLOR_BUFFER_BIT) c.flags |= LUX__R_CLEAR_COLOR;
    if ((mask & LUX_DEPTH_BUFFER_BIT) && ctx->desc.depth_format != LUX_DEPTH_NONE && ctx->depth_write)
        c.flags |= LUX__R_CLEAR_DEPTH;
    if (!c.flags) return;
    if (ctx->enabled & LUX__EN_DITHER) c.flags |= LUX__R_DITHER;
    for (int k = 0; k < 4; k++) c.v[0].c[k] = ctx->clear_color[k];
    c.v[0].z = ctx->clear_depth;
    lux__frame_settle(ctx);
    lux__frame_emit(ctx, &ctx->sink, &c);
}

/* ---- begin / end ---- */

static int valid_mode(lux_enum mode) { return mode >= LUX_TRIANGLES && mode <= LUX_POLYGON; }

void lux_begin(lux_context *ctx, lux_enum mode)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!valid_mode(mode)) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    lux__frame_settle(ctx); /* vertices between begin and end record into the sink's end */
    ctx->prim_mode = mode;
    ctx->prim_count = 0;
}

void lux_end(lux_context *ctx)
{
    LUX__CHECK(ctx);
    if (!ctx->prim_mode) { lux__error(ctx, LUX_INVALID_OPERATION); return; }
    ctx->prim_mode = 0; /* an unfinished triangle or quad is discarded, as GL */
    ctx->prim_count = 0;
}

/* ---- client arrays ---- */

static lux__array *array_of(lux_context *ctx, lux_enum a)
{
    switch (a) {
    case LUX_VERTEX_ARRAY: return &ctx->array[0];
    case LUX_NORMAL_ARRAY: return &ctx->array[1];
    case LUX_COLOR_ARRAY: return &ctx->array[2];
    default: return NULL;
    }
}

static void set_client(lux_context *ctx, lux_enum a, int on)
{
    LUX__OUTSIDE_BEGIN(ctx);
    lux__array *arr = array_of(ctx, a);
    if (!arr) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    arr->enabled = on;
}

void lux_enable_client_state(lux_context *ctx, lux_enum a) { set_client(ctx, a, 1); }
void lux_disable_client_state(lux_context *ctx, lux_enum a) { set_client(ctx, a, 0); }

static int scalar_type_ok(lux_enum type)
{
#ifndef LUX_NO_FLOAT
    if (type == LUX_FLOAT_TYPE) return 1;
#endif
    return type == LUX_FIXED_TYPE;
}

static void set_pointer(lux__array *a, int size, lux_enum type, int stride, const void *p)
{
    a->size = size; a->type = type; a->stride = stride; a->pointer = p;
}

void lux_vertex_pointer(lux_context *ctx, int size, lux_enum type, int stride, const void *p)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!scalar_type_ok(type)) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (size < 2 || size > 4 || stride < 0) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    set_pointer(&ctx->array[0], size, type, stride, p);
}

void lux_normal_pointer(lux_context *ctx, lux_enum type, int stride, const void *p)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!scalar_type_ok(type)) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (stride < 0) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    set_pointer(&ctx->array[1], 3, type, stride, p);
}

void lux_color_pointer(lux_context *ctx, int size, lux_enum type, int stride, const void *p)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!scalar_type_ok(type) && type != LUX_UNSIGNED_BYTE) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if ((size != 3 && size != 4) || stride < 0) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    set_pointer(&ctx->array[2], size, type, stride, p);
}

static void draw(lux_context *ctx, lux_enum mode, int first, const int *counts, lux_enum type,
                 const void *const *lists, int drawcount, const int32_t *range)
{
    for (int i = 0; i < 3; i++)
        if (ctx->array[i].enabled && !ctx->array[i].pointer) { lux__error(ctx, LUX_INVALID_OPERATION); return; }
    if (!ctx->array[0].enabled || drawcount == 0) return; /* GL: nothing is drawn without vertices */
#ifndef LUX_NO_FLOAT
    if (!lux__is_fixed(ctx)) { lux__draw_f(ctx, mode, first, counts, type, lists, drawcount, range); return; }
#endif
    lux__draw_x(ctx, mode, first, counts, type, lists, drawcount, range);
}

void lux_draw_arrays(lux_context *ctx, lux_enum mode, int first, int count)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!valid_mode(mode)) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (count < 0 || first < 0 || first > INT32_MAX - count) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (count > 0) draw(ctx, mode, first, &count, 0, NULL, 1, NULL);
}

static int valid_index_type(lux_enum type)
{
    return type == LUX_UNSIGNED_BYTE || type == LUX_UNSIGNED_SHORT || type == LUX_UNSIGNED_INT;
}

void lux_draw_elements(lux_context *ctx, lux_enum mode, int count, lux_enum type, const void *indices)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!valid_mode(mode) || !valid_index_type(type)) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (count < 0 || (count > 0 && !indices)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (count > 0) draw(ctx, mode, 0, &count, type, &indices, 1, NULL);
}

void lux_draw_range_elements(lux_context *ctx, lux_enum mode, unsigned start, unsigned end, int count, lux_enum type,
                             const void *indices)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!valid_mode(mode) || !valid_index_type(type)) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (end < start || count < 0 || (count > 0 && !indices)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    /* (indices are read as 31-bit numbers, as lux_draw_elements reads them) */
    const int32_t range[2] = {start > INT32_MAX ? INT32_MAX : (int32_t)start, end > INT32_MAX ? INT32_MAX : (int32_t)end};
    if (count > 0) draw(ctx, mode, 0, &count, type, &indices, 1, range);
}

void lux_multi_draw_elements(lux_context *ctx, lux_enum mode, const int *counts, lux_enum type,
                             const void *const *indices, int drawcount)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!valid_mode(mode) || !valid_index_type(type)) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (drawcount < 0 || (drawcount > 0 && (!counts || !indices))) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    for (int d = 0; d < drawcount; d++)
        if (counts[d] < 0 || (counts[d] > 0 && !indices[d])) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    draw(ctx, mode, 0, counts, type, indices, drawcount, NULL);
}
