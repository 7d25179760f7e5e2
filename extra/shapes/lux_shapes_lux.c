/* lux_shape_sink_lux: a shape sink that draws into a lux context (the only part of lux_shapes that
 * needs liblux). */
#include "shapes/lux_shapes.h"

static void sink_begin(void *user, unsigned mode)
{
    lux_begin((lux_context *)user, mode);
}

static void sink_normal(void *user, float x, float y, float z)
{
    lux_normal3f((lux_context *)user, x, y, z);
}

static void sink_vertex(void *user, float x, float y, float z)
{
    lux_vertex3f((lux_context *)user, x, y, z);
}

static void sink_end(void *user)
{
    lux_end((lux_context *)user);
}

lux_shape_sink lux_shape_sink_lux(lux_context *ctx)
{
    lux_shape_sink s;
    s.user = ctx;
    s.begin = sink_begin;
    s.normal = sink_normal;
    s.vertex = sink_vertex;
    s.end = sink_end;
    return s;
}

/* ---- the batching sink ---- */
#include <stdlib.h>
#include <string.h>

typedef struct batch_prim {
    unsigned mode;
    size_t start, count; /* into the index list */
} batch_prim;

struct lux_shape_batch {
    lux_context *ctx;
    float *pos, *nrm;           /* xyz per vertex */
    size_t nverts, cap_verts;
    uint32_t *index;
    size_t nindex, cap_index;
    batch_prim *prim;
    size_t nprim, cap_prim;
    uint32_t *hash;             /* open addressing: vertex id + 1, 0 = empty */
    size_t cap_hash;
    float normal[3];
    int failed;
};

static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap) return 1;
    size_t n = *cap ? *cap * 2 : 1024;
    while (n < need) n *= 2;
    if (n > SIZE_MAX / elem) return 0;
    void *q = realloc(*p, n * elem);
    if (!q) return 0;
    *p = q;
    *cap = n;
    return 1;
}

static uint32_t hash_vertex(const float *v)
{
    uint32_t h = 2166136261u, w;
    for (int i = 0; i < 6; i++) {
        memcpy(&w, &v[i], 4);
        h = (h ^ w) * 16777619u;
    }
    return h;
}

static int rehash(lux_shape_batch *b, size_t cap)
{
    uint32_t *t = (uint32_t *)calloc(cap, sizeof *t);
    if (!t) return 0;
    for (size_t i = 0; i < b->nverts; i++) {
        float v[6] = {b->pos[3 * i], b->pos[3 * i + 1], b->pos[3 * i + 2], b->nrm[3 * i], b->nrm[3 * i + 1], b->nrm[3 * i + 2]};
        size_t h = hash_vertex(v) & (cap - 1);
        while (t[h]) h = (h + 1) & (cap - 1);
        t[h] = (uint32_t)i + 1;
    }
    free(b->hash);
    b->hash = t;
    b->cap_hash = cap;
    return 1;
}

/* The id of vertex (position, normal), added if new. Bitwise equality: merging changes nothing. */
static long vertex_id(lux_shape_batch *b, const float v[6])
{
    if ((b->nverts + 1) * 2 > b->cap_hash && !rehash(b, b->cap_hash ? b->cap_hash * 2 : 4096)) return -1;
    size_t h = hash_vertex(v) & (b->cap_hash - 1);
    while (b->hash[h]) {
        size_t i = b->hash[h] - 1;
        if (!memcmp(&b->pos[3 * i], v, 12) && !memcmp(&b->nrm[3 * i], v + 3, 12)) return (long)i;
        h = (h + 1) & (b->cap_hash - 1);
    }
    if (b->nverts >= 0x7fffffffu) return -1;
    if (b->nverts + 1 > b->cap_verts) {
        size_t cap = b->cap_verts; /* positions and normals share one capacity */
        if (!grow((void **)&b->pos, &cap, b->nverts + 1, 3 * sizeof(float))) return -1;
        float *n = (float *)realloc(b->nrm, cap * 3 * sizeof(float));
        if (!n) return -1;
        b->nrm = n;
        b->cap_verts = cap;
    }
    memcpy(&b->pos[3 * b->nverts], v, 12);
    memcpy(&b->nrm[3 * b->nverts], v + 3, 12);
    b->hash[h] = (uint32_t)b->nverts + 1;
    return (long)b->nverts++;
}

static void batch_begin(void *user, unsigned mode)
{
    lux_shape_batch *b = (lux_shape_batch *)user;
    if (b->failed) return;
    if (!grow((void **)&b->prim, &b->cap_prim, b->nprim + 1, sizeof(batch_prim))) { b->failed = 1; return; }
    b->prim[b->nprim].mode = mode;
    b->prim[b->nprim].start = b->nindex;
    b->prim[b->nprim].count = 0;
    b->nprim++;
}

static void batch_normal(void *user, float x, float y, float z)
{
    lux_shape_batch *b = (lux_shape_batch *)user;
    b->normal[0] = x; b->normal[1] = y; b->normal[2] = z;
}

static void batch_vertex(void *user, float x, float y, float z)
{
    lux_shape_batch *b = (lux_shape_batch *)user;
    if (b->failed || !b->nprim) return;
    float v[6] = {x, y, z, b->normal[0], b->normal[1], b->normal[2]};
    long id = vertex_id(b, v);
    if (id < 0 || !grow((void **)&b->index, &b->cap_index, b->nindex + 1, sizeof(uint32_t))) { b->failed = 1; return; }
    b->index[b->nindex++] = (uint32_t)id;
    b->prim[b->nprim - 1].count++;
}

static void batch_end(void *user) { (void)user; }

lux_shape_batch *lux_shape_batch_create(lux_context *ctx)
{
    lux_shape_batch *b = (lux_shape_batch *)calloc(1, sizeof *b);
    if (b) { b->ctx = ctx; b->normal[2] = 1.0f; }
    return b;
}

lux_shape_sink lux_shape_sink_batch(lux_shape_batch *b)
{
    lux_shape_sink s;
    s.user = b;
    s.begin = batch_begin;
    s.normal = batch_normal;
    s.vertex = batch_vertex;
    s.end = batch_end;
    return s;
}

static int batch_draw_into(lux_shape_batch *b, lux_context *ctx)
{
    int ok = !b->failed;
    if (ok && b->nprim) {
        int *counts = (int *)malloc(b->nprim * sizeof(int));
        const void **lists = (const void **)malloc(b->nprim * sizeof(void *));
        if (!counts || !lists) ok = 0;
        if (ok) {
            lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, b->pos);
            lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, b->nrm);
            lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
            lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
            lux_disable_client_state(ctx, LUX_COLOR_ARRAY);
            /* one multi-draw per run of primitives of the same type, in emission order */
            size_t i = 0;
            while (i < b->nprim) {
                size_t j = i, n = 0;
                while (j < b->nprim && b->prim[j].mode == b->prim[i].mode) {
                    counts[n] = (int)b->prim[j].count;
                    lists[n] = b->index + b->prim[j].start;
                    n++, j++;
                }
                lux_multi_draw_elements(ctx, b->prim[i].mode, counts, LUX_UNSIGNED_INT, lists, (int)n);
                i = j;
            }
            lux_disable_client_state(ctx, LUX_VERTEX_ARRAY);
            lux_disable_client_state(ctx, LUX_NORMAL_ARRAY);
        }
        free(counts);
        free(lists);
    }
    return ok ? 0 : -1;
}

int lux_shape_batch_draw(lux_shape_batch *b)
{
    if (!b) return -1;
    int rc = batch_draw_into(b, b->ctx);
    b->nverts = b->nindex = b->nprim = 0;
    if (b->hash) memset(b->hash, 0, b->cap_hash * sizeof *b->hash);
    b->failed = 0;
    return rc;
}

int lux_shape_batch_draw_kept(lux_shape_batch *b, lux_context *ctx)
{
    return b ? batch_draw_into(b, ctx) : -1;
}

void lux_shape_batch_last_normal(const lux_shape_batch *b, float normal[3])
{
    if (b && normal) memcpy(normal, b->normal, sizeof b->normal);
}

void lux_shape_batch_destroy(lux_shape_batch *b)
{
    if (!b) return;
    free(b->pos); free(b->nrm); free(b->index); free(b->prim); free(b->hash);
    free(b);
}
