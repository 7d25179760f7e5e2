/* The frame: where finished triangles and clears go. Immediate mode rasterises them at once into the
 * whole frame; deferred mode records them (desc.work) and lux_finish replays the records band by band
 * (small RAM: one band of colour and depth at a time) or tile by tile on the caller's job runner
 * (threads: each tile is owned by one job, so no pixel is ever shared), each band or tile reading
 * only the records binned to it. */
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

/* One past the last record in use: the sink's, or the last pending part's. */
static size_t records_end(const lux_context *ctx)
{
    int last = ctx->pend_parts - 1;
    return last < 0 ? ctx->sink.count : (size_t)ctx->pend_start[last] + ctx->pend_count[last];
}

/* The first byte a borrow may take: behind the records in use (deferred mode), one spare and
 * `records` that the borrower may still produce; NULL when even those do not fit. */
static uint8_t *work_free(const lux_context *ctx, size_t records)
{
    if (!ctx->work) return NULL;
    if (!ctx->deferred) return ctx->work;
    size_t keep = records_end(ctx) + 1 + records;
    if (keep > (size_t)(ctx->work_end - (uint8_t *)ctx->sink.rec) / sizeof(lux__rtri)) return NULL;
    return (uint8_t *)(ctx->sink.rec + keep);
}

void *lux__work_borrow(lux_context *ctx, size_t bytes, size_t records)
{
    uint8_t *used = work_free(ctx, records);
    if (!used || bytes > (size_t)(ctx->work_end - used)) return NULL;
    uint8_t *p = (uint8_t *)((uintptr_t)(ctx->work_end - bytes) & ~(uintptr_t)7u);
    if (p < used) return NULL;
    if (ctx->deferred) ctx->sink.cap = (size_t)(p - (uint8_t *)ctx->sink.rec) / sizeof(lux__rtri);
    return p;
}

/* Bytes a borrow could take in all (what lux__work_borrow would grant, records = 0). */
size_t lux__work_room(const lux_context *ctx)
{
    const uint8_t *used = work_free(ctx, 0);
    return used ? (size_t)(ctx->work_end - used) : 0;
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

/* Closing up: parts (records at from[p], n[p] of them, in order) move down to follow the sink's
 * records. */
typedef struct close_up {
    lux__rtri *rec;
    const uint32_t *from, *n;
    uint32_t to[LUX__MAX_PARTS];
    int parts, threads;
} close_up;

static void close_up_job(void *arg, int job)
{
    const close_up *c = (const close_up *)arg;
    const int part = lux__job_part(job, c->parts, c->threads); /* moved by the core that wrote it */
    if (c->n[part] && c->to[part] != c->from[part])
        memcpy(c->rec + c->to[part], c->rec + c->from[part], c->n[part] * sizeof(lux__rtri));
}

static void close_up_parts(lux_context *ctx, const uint32_t *from, const uint32_t *n, int parts)
{
    close_up c;
    c.rec = ctx->sink.rec;
    c.from = from;
    c.n = n;
    c.parts = parts;
    c.threads = lux__threads(ctx);
    size_t at = ctx->sink.count;
    for (int p = 0; p < parts; p++) {
        c.to[p] = (uint32_t)at;
        at += n[p];
    }
    /* when no part that moves starts below the end of the new places (the usual case: all the
     * records fit in the first share), no new place overlaps any part's records, so the parts
     * move in parallel (if there are enough to pay for handing out the jobs); else one by one,
     * in order (each moves down, over nothing still to be read) */
    int parallel = parts > 1 && at - ctx->sink.count >= 4096;
    for (int p = 0; p < parts; p++)
        if (n[p] && c.to[p] != from[p] && from[p] < at) parallel = 0;
    if (parallel) {
        lux__run_jobs(ctx, close_up_job, &c, parts);
    } else {
        for (int p = 0; p < parts; p++)
            if (n[p] && c.to[p] != from[p]) memmove(c.rec + c.to[p], c.rec + from[p], n[p] * sizeof(lux__rtri));
    }
    ctx->sink.count = at;
}

void lux__frame_settle(lux_context *ctx)
{
    if (!ctx->pend_parts) return;
    close_up_parts(ctx, ctx->pend_start, ctx->pend_count, ctx->pend_parts);
    ctx->pend_parts = 0;
}

void lux__frame_add_parts(lux_context *ctx, const lux__sink *part, int parts)
{
    lux__frame_settle(ctx);
    uint32_t from[LUX__MAX_PARTS], n[LUX__MAX_PARTS];
    for (int p = 0; p < parts; p++) {
        from[p] = (uint32_t)(part[p].rec - ctx->sink.rec);
        n[p] = (uint32_t)part[p].count;
    }
    if (parts > LUX__PEND_MAX) { close_up_parts(ctx, from, n, parts); return; }
    /* the parts wait where they are, empty ones too: binning then reads part p's records in job
     * p, which the job runner gives the core that assembled them (moving the records would cost
     * more than binning them in place) */
    for (int p = 0; p < parts; p++) {
        ctx->pend_start[p] = from[p];
        ctx->pend_count[p] = n[p];
    }
    ctx->pend_parts = parts;
}

static void replay(const lux__target *target, const lux__rtri *t)
{
    if (t->flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) lux__raster_clear(target, t);
    else lux__raster_triangle(target, t);
}

typedef char lux__varyings_fit[(sizeof(lux__varyings) <= sizeof(lux__rtri)) ? 1 : -1];

/* Whether a triangle record touches the frame and the viewport (its bounding box, which the
 * pipeline has set, cut to the viewport when the record may reach past it, LUX__R_CUT: a triangle
 * in the guard band, where GL's clipping would have cut it off): a viewport may lie outside the
 * frame, and what falls outside is not recorded. */
static int in_frame(const lux_context *ctx, lux__rtri *r)
{
    if (!(r->flags & LUX__R_CUT)) return r->bbox[0] < ctx->desc.width && r->bbox[1] < ctx->desc.height;
    const int *vp = ctx->viewport; /* x, y from the bottom, width, height (clamped by lux_viewport) */
    int x0 = vp[0], x1 = vp[0] + vp[2], y0 = ctx->desc.height - (vp[1] + vp[3]), y1 = ctx->desc.height - vp[1];
    /* (the box starts at 0 or more, so only its ends can need a floor) */
    if (r->bbox[0] < x0) r->bbox[0] = (uint16_t)x0;
    if (r->bbox[2] > x1) r->bbox[2] = (uint16_t)(x1 < 0 ? 0 : x1);
    if (r->bbox[1] < y0) r->bbox[1] = (uint16_t)y0;
    if (r->bbox[3] > y1) r->bbox[3] = (uint16_t)(y1 < 0 ? 0 : y1);
    return r->bbox[0] < r->bbox[2] && r->bbox[1] < r->bbox[3] && r->bbox[0] < ctx->desc.width &&
           r->bbox[1] < ctx->desc.height;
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

void lux__frame_emit(lux_context *ctx, lux__sink *sink, lux__rtri *t)
{
    if (!(t->flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) && !in_frame(ctx, t)) return;
    if (ctx->deferred && t == sink->rec + sink->count && sink->count < sink->cap) {
        sink->count++; /* built in place (lux__frame_slot) */
        return;
    }
    emit(ctx, sink, t, 1);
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

static int is_clear(const lux__rtri *t) { return (t->flags & (LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH)) != 0; }

static void replay_rect(const lux_context *ctx, const lux__target *target)
{
    for (size_t i = 0; i < ctx->sink.count; i++) {
        const lux__rtri *t = &ctx->sink.rec[i];
        if (!is_clear(t) && (t->bbox[1] >= target->y1 || t->bbox[3] <= target->y0 || t->bbox[0] >= target->x1 ||
                             t->bbox[2] <= target->x0))
            continue;
        replay(target, t);
    }
}

/* Tiles (threads) and bands are bins of `rows` rows; each record is listed in the bins its bounding
 * box touches (clears in all), in recording order, so a bin reads only its own triangles. The bins
 * live in borrowed work memory, 4 bytes per bin and per record in a bin; without the room every
 * bin scans all records (the same pixels, more time). */
#define LUX__BIN_RANGES (LUX__MAX_PARTS + LUX__PEND_MAX)
typedef struct bins {
    const lux_context *ctx;
    int rows;                    /* rows of a bin (the last one may be shorter) */
    uint32_t m;                  /* row / rows = (row * m) >> shift for rows 0..LUX_MAX_SIZE */
    int shift, count;
    const uint32_t *start;       /* bin i lists entry[start[i]] .. entry[start[i + 1] - 1] */
    const uint32_t *entry;       /* NULL: no memory for bins */
    size_t borrowed;             /* bytes of work memory the bins took (lux__work_borrow) */
#if !defined(__OPTIMIZE_SIZE__)
    /* binned in one pass (start NULL): range q's records in bin i are entry[pass_first(b, q, i)]
     * .. entry[end[q stride + i] - 1]: its block of len[q] entries a bin starts at base[q] */
    int ranges;
    size_t stride;
    const uint32_t *end;
    uint32_t len[LUX__BIN_RANGES], base[LUX__BIN_RANGES];
#endif
} bins;

#if !defined(__OPTIMIZE_SIZE__)
/* One pass: where range q's entries for bin i begin, and one past the last */
static uint32_t pass_first(const bins *b, int q, int i) { return b->base[q] + (uint32_t)i * b->len[q]; }
static uint32_t pass_end(const bins *b, int q, int i) { return b->end[(size_t)q * b->stride + (size_t)i]; }
#endif

/* The bins a record touches, first and last (last < first: none). */
static void bin_span(const bins *b, const lux__rtri *r, int *first, int *last)
{
    if (is_clear(r)) { *first = 0; *last = b->count - 1; return; }
    *first = (int)(((uint32_t)r->bbox[1] * b->m) >> b->shift);
    *last = (int)(((uint32_t)(r->bbox[3] - 1) * b->m) >> b->shift);
    if (*last > b->count - 1) *last = b->count - 1;
}

/* Binning is a counting sort of the records by bin, over ranges of records: the sink's (split
 * into pieces when there are many and threads to share them) and each pending part's. Each range
 * counts its records per bin (into its cursors), the counts are turned into each range's place in
 * each bin (bin by bin, range by range, so a bin still lists its records in recording order), and
 * each range fills in its entries. With threads and many records the ranges run as jobs. */
typedef struct bin_pass {
    bins *b;
    const lux__rtri *rec;
    int ranges, first_job;       /* first_job: the range job 0 takes (the first pending part's) */
    uint32_t lo[LUX__BIN_RANGES], hi[LUX__BIN_RANGES]; /* range q: records lo[q] .. hi[q] - 1 */
    size_t stride;               /* words from one range's cursors to the next: whole cache lines */
    uint32_t *cursor;            /* ranges x bins: counts, then where each range's next entry goes */
    uint32_t *entry;             /* NULL while counting */
} bin_pass;

/* One pass over range q of the records: without entries yet it counts them per bin (into its
 * cursors), else it fills them in at its cursors. */
static void bin_pass_job(void *arg, int job)
{
    bin_pass *p = (bin_pass *)arg;
    /* job j takes range (j + first_job) mod ranges: the pending parts' ranges come first, each
     * in the job numbered as the job that assembled it (lux__job_part), so that a part is binned
     * where it was assembled */
    int pending = p->first_job ? p->ranges - p->first_job : 0;
    int q = job < pending ? p->first_job + lux__job_part(job, pending, lux__threads(p->b->ctx))
          : job + p->first_job < p->ranges ? job + p->first_job : job + p->first_job - p->ranges;
    uint32_t *cur = p->cursor + (size_t)q * p->stride;
    if (!p->entry) memset(cur, 0, sizeof(uint32_t) * (size_t)p->b->count);
    for (uint32_t i = p->lo[q]; i < p->hi[q]; i++) {
        int a, z;
        /* the bounds of the record sixteen ahead (the other core assembled many of them) */
        if (i + 16 < p->hi[q]) LUX__PREFETCH(&p->rec[i + 16].bbox, sizeof p->rec[i].bbox, 0);
        bin_span(p->b, &p->rec[i], &a, &z);
        if (p->entry)
            for (int k = a; k <= z; k++) p->entry[cur[k]++] = i;
        else
            for (int k = a; k <= z; k++) cur[k]++;
    }
}

/* Every range's pass: as jobs when there are records enough to pay for them */
static void bin_pass_run(const lux_context *ctx, bin_pass *p, int parallel)
{
    if (parallel) lux__run_jobs(ctx, bin_pass_job, p, p->ranges);
    else for (int q = 0; q < p->ranges; q++) bin_pass_job(p, q);
}

static void add_range(bin_pass *p, size_t lo, size_t hi)
{
    p->lo[p->ranges] = (uint32_t)lo;
    p->hi[p->ranges] = (uint32_t)hi;
    p->ranges++;
}

static void bin_records(lux_context *ctx, bins *b, int rows, int count)
{
    /* a division per record is a library call on a Cortex-M0: with 2^c >= rows and shift = c + 14,
     * m = ceil(2^shift / rows) divides every row y <= 2^13 exactly (y (m rows - 2^shift) < 2^shift)
     * and y m stays below 2^29 */
    int c = 0;
    while ((1 << c) < rows) c++;
    b->ctx = ctx;
    b->rows = rows;
    b->shift = c + 14;
    b->m = (((uint32_t)1 << b->shift) + (uint32_t)rows - 1u) / (uint32_t)rows;
    b->count = count;
    b->start = b->entry = NULL;
    b->borrowed = 0;
    bin_pass p;
    p.b = b;
    p.rec = ctx->sink.rec;
    p.ranges = 0;
    size_t n = ctx->sink.count, records = n;
    for (int k = 0; k < ctx->pend_parts; k++) records += ctx->pend_count[k];
    /* enough records per job to pay for handing the jobs out */
    int threads = lux__threads(ctx), parallel = threads > 1 && records >= 4096;
    int pieces = parallel && n >= 4096 ? (threads * 2 < LUX__MAX_PARTS ? threads * 2 : LUX__MAX_PARTS) : n > 0;
    for (int q = 0; q < pieces; q++) {
        int64_t lo, hi;
        lux__part_range((int64_t)n, pieces, q, &lo, &hi);
        add_range(&p, (size_t)lo, (size_t)hi);
    }
    p.first_job = ctx->pend_parts ? p.ranges : 0;
    for (int k = 0; k < ctx->pend_parts; k++)
        add_range(&p, ctx->pend_start[k], (size_t)ctx->pend_start[k] + ctx->pend_count[k]);
    if (p.ranges < 2) parallel = 0;
    /* with jobs each range's cursors start a 64-byte line of their own: two ranges' counts in
     * one line would move it between the cores at every record (false sharing) */
    p.stride = parallel ? ((size_t)count + 15u) & ~(size_t)15u : (size_t)count;
    /* start (count + 1 words) and the cursors (ranges x stride, after up to 15 words to align
     * them) first; the entries then below them: a larger borrow from the same end of the work
     * memory leaves the first where it is (8 bytes for its alignment) */
    size_t head = (size_t)count + 1u + 16u + (size_t)p.ranges * p.stride;
#if !defined(__OPTIMIZE_SIZE__)
    /* Tiles on threads, with room: one pass. Each range lists its records for every bin in a block
     * of its own (its length entries a bin), so nothing is counted first: one batch of jobs and
     * one read of every record fewer, for 4 bytes per record and bin of memory (only when it is
     * spare: the counting sort below needs 4 per record in a bin). */
    if (parallel && ctx->desc.band_rows == 0 && records <= (UINT32_MAX / 4u - head - 4u) / (size_t)count) {
        uint32_t *mem = (uint32_t *)lux__work_borrow(ctx, sizeof(uint32_t) * (head + records * (size_t)count) + 8u, 0);
        if (mem) {
            p.cursor = mem + count + 1;
            p.cursor += (16u - ((uintptr_t)p.cursor / 4u) % 16u) % 16u;
            p.entry = mem + head;
            for (int q = 0; q < p.ranges; q++) {
                b->len[q] = p.hi[q] - p.lo[q];
                b->base[q] = q ? b->base[q - 1] + (uint32_t)count * b->len[q - 1] : 0u;
                for (int k = 0; k < count; k++) p.cursor[(size_t)q * p.stride + (size_t)k] = pass_first(b, q, k);
            }
            bin_pass_run(ctx, &p, parallel);
            b->borrowed = sizeof(uint32_t) * (head + records * (size_t)count) + 8u;
            b->entry = p.entry;
            b->ranges = p.ranges;
            b->stride = p.stride;
            b->end = p.cursor;
            return;
        }
    }
#endif
    /* every record is in one bin at least: without room for that many entries, counting them
     * would be in vain */
    if (records > (UINT32_MAX / 4u - head - 4u) || lux__work_room(ctx) < sizeof(uint32_t) * (head + records) + 8u) return;
    uint32_t *start = (uint32_t *)lux__work_borrow(ctx, sizeof(uint32_t) * head, 0);
    if (!start) return;
    b->borrowed = sizeof(uint32_t) * head;
    p.cursor = start + count + 1;
    if (parallel) p.cursor += (16u - ((uintptr_t)p.cursor / 4u) % 16u) % 16u;
    p.entry = NULL;
    bin_pass_run(ctx, &p, parallel);
    /* the counts become where each bin starts and where each range's entries go in it; their sum
     * is the number of entries (too many for 32-bit indices: no bins, every tile scans) */
    size_t total = 0;
    for (int k = 0; k < count; k++) {
        start[k] = (uint32_t)total;
        for (int q = 0; q < p.ranges; q++) {
            uint32_t *cur = &p.cursor[(size_t)q * p.stride + (size_t)k], m = *cur;
            *cur = (uint32_t)total;
            total += m;
        }
    }
    if (total > UINT32_MAX / 4u - head - 4u) return;
    start[count] = (uint32_t)total;
    p.entry = (uint32_t *)lux__work_borrow(ctx, sizeof(uint32_t) * (total + head) + 8u, 0);
    if (!p.entry) return;
    b->borrowed = sizeof(uint32_t) * (total + head) + 8u;
    bin_pass_run(ctx, &p, parallel);
    b->start = start;
    b->entry = p.entry;
}

/* Bins for lux_finish. Shares left in place hold the free records between them, so when the bins
 * do not fit behind the last share, the shares are closed up and the binning tried again; without
 * room even then every bin scans the records (replay_rect, which wants them closed up too). */
static void bin_frame(lux_context *ctx, bins *b, int rows, int count)
{
    bin_records(ctx, b, rows, count);
    if (b->entry || !ctx->pend_parts) return;
    lux__frame_settle(ctx);
    bin_records(ctx, b, rows, count);
}

/* Set-ups a band leaves to the next (lux__raster_prepare): a triangle that reaches past its band
 * is set up once and drawn from that set-up in every band it touches (in bands of 12 rows a third
 * of the bunny's set-ups were repeats, some 1,700 Cortex-M0 instructions each). The set-ups live
 * in slots in the work memory the records and bins leave free, up to LUX__CARRY_MAX of them; with
 * no room (or no slot free) a band sets a triangle up itself: the same bytes either way. A band
 * walks the list (record, slot) the band before left, in recording order as its bin is, and fills
 * the next band's. */
#define LUX__CARRY_MAX 512
typedef struct carry {
    uint8_t *slots;              /* cap set-ups, `stride` bytes apart */
    size_t stride;
    uint32_t *list[2];           /* (record, slot) pairs: list[in] the band's, list[!in] the next's */
    uint32_t *free_slot;         /* a stack of the slots not in use */
    int cap, nfree, in, n_in, at, n_out;
} carry;

static lux__rsetup *carry_slot(const carry *c, uint32_t slot) { return (lux__rsetup *)(void *)(c->slots + c->stride * slot); }

/* Borrows the slots below the bins (a larger borrow from the same end keeps the bins where they
 * are); cap 0 when there is no room for two. */
static void carry_init(lux_context *ctx, carry *c, const bins *b)
{
    c->cap = c->nfree = c->in = c->n_in = c->at = c->n_out = 0;
    if (!b->entry) return;
    c->stride = (lux__raster_setup_size() + 7u) & ~(size_t)7u;
    size_t per = c->stride + 5 * sizeof(uint32_t), room = lux__work_room(ctx), head = b->borrowed + 16u;
    size_t n = room > head ? (room - head) / per : 0;
    if (n > LUX__CARRY_MAX) n = LUX__CARRY_MAX;
    if (n < 2) return;
    c->slots = (uint8_t *)lux__work_borrow(ctx, head + n * per, 0);
    if (!c->slots) return;
    c->list[0] = (uint32_t *)(void *)(c->slots + n * c->stride);
    c->list[1] = c->list[0] + 2 * n;
    c->free_slot = c->list[1] + 2 * n;
    c->cap = (int)n;
    for (int i = 0; i < c->cap; i++) c->free_slot[i] = (uint32_t)(c->cap - 1 - i);
    c->nfree = c->cap;
}

/* The band is done: its list's slots not drawn again are free, the next band's list becomes its. */
static void carry_next(carry *c)
{
    for (; c->at < c->n_in; c->at++) c->free_slot[c->nfree++] = c->list[c->in][2 * c->at + 1];
    c->in = !c->in;
    c->n_in = c->n_out;
    c->at = c->n_out = 0;
}

/* Record `index` into band target t, from the band before's set-up when it left one. */
static void replay_carried(carry *c, const lux__target *t, const lux__rtri *rec, uint32_t index)
{
    const lux__rtri *r = &rec[index];
    if (is_clear(r) || (r->flags & LUX__R_PHONG)) { replay(t, r); return; }
    const uint32_t *in = c->list[c->in];
    /* (entries before this record are triangles the band does not draw: none with bins, but the
     * walk does not depend on it) */
    for (; c->at < c->n_in && in[2 * c->at] < index; c->at++) c->free_slot[c->nfree++] = in[2 * c->at + 1];
    uint32_t slot;
    if (c->at < c->n_in && in[2 * c->at] == index) {
        slot = in[2 * c->at++ + 1];
    } else {
        if (r->bbox[3] <= t->y1 || c->nfree == 0) { lux__raster_triangle(t, r); return; } /* ends in this band */
        slot = c->free_slot[--c->nfree];
        if (!lux__raster_prepare(t, r, carry_slot(c, slot))) { c->free_slot[c->nfree++] = slot; return; }
    }
    lux__raster_draw(t, r, carry_slot(c, slot));
    if (r->bbox[3] > t->y1) {
        uint32_t *out = c->list[!c->in] + 2 * c->n_out++;
        out[0] = index;
        out[1] = slot;
    } else {
        c->free_slot[c->nfree++] = slot;
    }
}

/* Replay bin `index` into its target, in recording order (bands: with the set-ups in c). */
static void replay_bin(const bins *b, const lux__target *t, int index, carry *c)
{
    const lux_context *ctx = b->ctx;
    if (!b->entry) { replay_rect(ctx, t); return; }
#if !defined(__OPTIMIZE_SIZE__)
    if (!b->start) { /* one pass: each range's list for this bin, range by range */
        for (int q = 0; q < b->ranges; q++) {
            const uint32_t end = pass_end(b, q, index);
            for (uint32_t i = pass_first(b, q, index); i < end; i++) {
                if (i + 10 < end) LUX__PREFETCH(&ctx->sink.rec[b->entry[i + 10]], sizeof(lux__rtri), 0);
                replay(t, &ctx->sink.rec[b->entry[i]]);
            }
        }
        return;
    }
#endif
    const uint32_t end = b->start[index + 1];
    for (uint32_t i = b->start[index]; i < end; i++) {
        /* the record ten ahead, while this one is drawn: another core assembled most of them (four
         * ahead measured S1 5% slower on 2 threads, sixteen no better) */
        if (i + 10 < end) LUX__PREFETCH(&ctx->sink.rec[b->entry[i + 10]], sizeof(lux__rtri), 0);
        if (c && c->cap) replay_carried(c, t, ctx->sink.rec, b->entry[i]);
        else replay(t, &ctx->sink.rec[b->entry[i]]);
    }
}

/* Records in bin i (what a tile costs, roughly) */
static uint32_t bin_records_in(const bins *b, int i)
{
    if (!b->entry) return 0;
#if !defined(__OPTIMIZE_SIZE__)
    if (!b->start) {
        uint32_t n = 0;
        for (int q = 0; q < b->ranges; q++) n += pass_end(b, q, i) - pass_first(b, q, i);
        return n;
    }
#endif
    return b->start[i + 1] - b->start[i];
}

/* Which tiles each thread takes (the runner gives thread t the jobs t, t + T, ...): tile = job
 * (interleaved), or thread t's k tiles as one run of rows, t k .. t k + k - 1 ("halves" on two
 * threads), chosen when their records split no worse between the threads. Interleaved tiles
 * balance a frame whose records crowd into one half (S1's bunny: runs cost it 4%); the runs are
 * faster where the records spread evenly (S3's full-screen quads: +7.6%, each thread's rows one
 * stretch of memory), the same elsewhere (S1, S2, S4 within 0.4%, interleaved, 2 threads). */
static int tile_order(const bins *b, int threads)
{
    int k = b->count / threads;
    if (threads < 2 || k < 2 || k * threads != b->count || !b->entry) return 0;
    uint32_t inter = 0, runs = 0;
    for (int t = 0; t < threads; t++) {
        uint32_t a = 0, c = 0;
        for (int j = 0; j < k; j++) {
            a += bin_records_in(b, t + threads * j);
            c += bin_records_in(b, t * k + j);
        }
        inter = a > inter ? a : inter;
        runs = c > runs ? c : runs;
    }
    return runs <= inter;
}

typedef struct tile_batch {
    const bins *b;
    int halves, threads;
} tile_batch;

static void tile_job(void *arg, int job)
{
    const tile_batch *p = (const tile_batch *)arg;
    const bins *b = p->b;
    int k = b->count / p->threads;
    int index = p->halves ? (job % p->threads) * k + job / p->threads : job;
    lux__target t = b->ctx->full;
    t.y0 = index * b->rows;
    t.y1 = t.y0 + b->rows < b->ctx->desc.height ? t.y0 + b->rows : b->ctx->desc.height;
    replay_bin(b, &t, index, NULL);
}

/* Rows of a tile for this frame: about LUX__TILE_ROWS, but at least two tiles a thread (so that the
 * runner can balance uneven tiles by taking from the busier thread) and as many as a whole number
 * per thread, so that when every tile costs the same (a full-screen fill) no thread waits for the
 * last one: 480 rows on 2 threads are 4 tiles of 120 rows. Taller tiles set up a triangle that
 * crosses them fewer times (a full-screen quad once per tile): against 8 tiles of 60, interleaved on
 * 2 threads, S1 +1.5% to +3%, S3 +0% to +3%, S2 +0.3% to +0.5%, S4 -0.2% to +1%, in either placement
 * of this VM's vCPUs, though 640 x 120 pixels of colour and depth no longer fit a 512 KB L2 cache. */
static int tile_rows(int height, int threads)
{
    int tiles = (height + LUX__TILE_ROWS - 1) / LUX__TILE_ROWS;
    if (tiles < 2 * threads) tiles = 2 * threads;
    tiles = (tiles + threads - 1) / threads * threads;
    /* no tile under LUX__TILE_ROWS_MIN rows: fewer tiles, still a whole number per thread */
    while (tiles > threads && (height + tiles - 1) / tiles < LUX__TILE_ROWS_MIN) tiles -= threads;
    int rows = (height + tiles - 1) / tiles;
    return rows < LUX__TILE_ROWS_MIN ? LUX__TILE_ROWS_MIN : rows;
}

/* Whether the first record a bin replays clears the colour and the depth of the whole target */
static int starts_with_clear(const bins *b, int index)
{
    const lux__sink *k = &b->ctx->sink;
    const lux__rtri *first = NULL;
    if (!b->entry) first = k->count ? &k->rec[0] : NULL;
    else if (b->start[index] < b->start[index + 1]) first = &k->rec[b->entry[b->start[index]]];
    const uint32_t both = LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH;
    return first && (first->flags & both) == both;
}

/* Band k's target: its rows (k band_rows ...) in buffer slot `slot` of the colour and depth
 * buffers */
static void band_place(const lux_context *ctx, int k, int slot, lux__target *t)
{
    const lux_desc *d = &ctx->desc;
    *t = ctx->full;
    t->buf_y0 = t->y0 = k * d->band_rows;
    t->y1 = t->y0 + d->band_rows < d->height ? t->y0 + d->band_rows : d->height;
    t->color += (size_t)slot * (size_t)d->band_rows * (size_t)d->color_stride;
    if (t->depth) t->depth += (size_t)slot * (size_t)d->band_rows * (size_t)d->depth_stride;
}

/* ... made ready: black with depth 1 unless the band starts with a clear of both */
static void band_target(const lux_context *ctx, const bins *b, int k, int slot, lux__target *t)
{
    band_place(ctx, k, slot, t);
    /* a band starts as GL's initial frame, black with depth 1, whatever the last band left,
     * unless its first record is a clear of both anyway (clears cover the whole band) */
    if (!starts_with_clear(b, k)) {
        lux__rtri init;
        memset(&init, 0, sizeof init);
        init.flags = LUX__R_CLEAR_COLOR | LUX__R_CLEAR_DEPTH;
        init.v[0].z = LUX__Z_ONE;
        lux__raster_clear(t, &init);
    }
}

/* Bands in flight (desc.band_buffers): job j renders band first + j into buffer slot j */
typedef struct band_batch {
    const bins *b;
    int first;
} band_batch;

static void band_job(void *arg, int j)
{
    const band_batch *p = (const band_batch *)arg;
    lux__target t;
    band_target(p->b->ctx, p->b, p->first + j, j, &t);
    replay_bin(p->b, &t, p->first + j, NULL);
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
        int count = (d->height + d->band_rows - 1) / d->band_rows;
        bins b;
        bin_frame(ctx, &b, d->band_rows, count);
        int threads = lux__threads(ctx), inflight = d->band_buffers < threads ? d->band_buffers : threads;
        if (inflight > 1) {
            /* several bands at once, one a job (no set-ups carried: a job's bands are not
             * neighbours), flushed in order */
            for (int k = 0; k < count; k += inflight) {
                band_batch p = {&b, k};
                int n = count - k < inflight ? count - k : inflight;
                lux__run_jobs(ctx, band_job, &p, n);
                for (int j = 0; j < n; j++) {
                    lux__target t;
                    band_place(ctx, k + j, j, &t);
                    flush(ctx, t.y0, t.y1 - t.y0, t.color);
                }
            }
        } else {
            carry c;
            carry_init(ctx, &c, &b);
            for (int k = 0; k < count; k++) {
                lux__target t;
                band_target(ctx, &b, k, 0, &t);
                replay_bin(&b, &t, k, &c);
                if (c.cap) carry_next(&c);
                flush(ctx, t.y0, t.y1 - t.y0, t.color);
            }
        }
        lux__work_return(ctx);
    } else {
        int rows = tile_rows(d->height, lux__threads(ctx));
        int tiles = (d->height + rows - 1) / rows;
        bins b;
        bin_frame(ctx, &b, rows, tiles);
        tile_batch tb = {&b, 0, lux__threads(ctx)};
        tb.halves = tile_order(&b, tb.threads);
        lux__run_jobs(ctx, tile_job, &tb, tiles);
        lux__work_return(ctx);
        flush(ctx, 0, d->height, ctx->full.color);
    }
    ctx->sink.count = 0;
    ctx->pend_parts = 0;
    if (ctx->sink.overflow) {
        ctx->sink.overflow = 0;
        return LUX_ERR_WORK;
    }
    return LUX_OK;
}
