/* The index range of a draw: what both pipelines light before assembling. Not a template: it
 * depends on the index type alone, not on the pipeline's number type. */
#include "lux_internal.h"

/* The smallest and largest index of a list, folded into *lo and *hi: one loop per index type (a
 * serial pass before the lighting jobs, so it is kept to a few instructions an index). Indices as
 * the pipelines' index_at reads them (32-bit ones with the top bit cleared). */
static void list_range(lux_enum type, const void *indices, int first, int count, int32_t *lo, int32_t *hi)
{
    if (count <= 0) return;
    int32_t a = *lo, b = *hi;
    if (!indices) {
        a = first < a ? first : a;
        b = first + count - 1 > b ? first + count - 1 : b;
    } else if (type == LUX_UNSIGNED_BYTE) {
        const uint8_t *p = (const uint8_t *)indices;
        for (int k = 0; k < count; k++) { a = p[k] < a ? p[k] : a; b = p[k] > b ? p[k] : b; }
    } else if (type == LUX_UNSIGNED_SHORT) {
        const uint16_t *p = (const uint16_t *)indices;
        for (int k = 0; k < count; k++) { a = p[k] < a ? p[k] : a; b = p[k] > b ? p[k] : b; }
    } else {
        const uint32_t *p = (const uint32_t *)indices;
        for (int k = 0; k < count; k++) {
            int32_t i = (int32_t)(p[k] & 0x7fffffffu);
            a = i < a ? i : a;
            b = i > b ? i : b;
        }
    }
    *lo = a;
    *hi = b;
}

/* The lists (indices numbered across them) as jobs: part p folds the p-th of `parts` slices. */
typedef struct range_job {
    lux_enum type;
    const int *counts;
    const void *const *lists;
    int first, drawcount, parts;
    int64_t total;                 /* indices in all the lists */
    int32_t lo[LUX__MAX_PARTS], hi[LUX__MAX_PARTS];
} range_job;

static void range_part(void *arg, int part)
{
    range_job *r = (range_job *)arg;
    int64_t a, b, base = 0;
    lux__part_range(r->total, r->parts, part, &a, &b);
    int32_t lo = INT32_MAX, hi = -1;
    size_t size = r->type == LUX_UNSIGNED_BYTE ? 1u : r->type == LUX_UNSIGNED_SHORT ? 2u : 4u;
    for (int d = 0; d < r->drawcount && base < b; base += r->counts[d], d++) {
        int64_t k0 = a > base ? a - base : 0, k1 = b - base < r->counts[d] ? b - base : r->counts[d];
        if (k1 <= k0) continue;
        const uint8_t *ix = (const uint8_t *)r->lists[d] + (size_t)k0 * size;
        list_range(r->type, ix, r->first + (int)k0, (int)(k1 - k0), &lo, &hi);
    }
    r->lo[part] = lo;
    r->hi[part] = hi;
}

void lux__index_range(const lux_context *ctx, lux_enum type, int first, const int *counts, const void *const *lists,
                      int drawcount, int64_t nindices, int32_t *lo, int32_t *hi)
{
    *lo = INT32_MAX;
    *hi = -1;
    int threads = lux__threads(ctx);
    if (threads < 2 || !lists || nindices < 8192) {
        for (int d = 0; d < drawcount; d++) list_range(type, lists ? lists[d] : NULL, first, counts[d], lo, hi);
        return;
    }
    /* a serial pass that the other threads would wait for: in parts too */
    range_job r;
    r.type = type; r.counts = counts; r.lists = lists; r.first = first; r.drawcount = drawcount;
    r.total = nindices;
    r.parts = threads * 2 < LUX__MAX_PARTS ? threads * 2 : LUX__MAX_PARTS;
    lux__run_jobs(ctx, range_part, &r, r.parts);
    for (int p = 0; p < r.parts; p++) {
        *lo = r.lo[p] < *lo ? r.lo[p] : *lo;
        *hi = r.hi[p] > *hi ? r.hi[p] : *hi;
    }
}
