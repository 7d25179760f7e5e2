/* lux_shape_sink_lux: shapes drawn through it give the same bytes as their recorded calls replayed
 * by hand with lux_begin / lux_normal3f / lux_vertex3f / lux_end (needs liblux). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shapes/lux_shapes.h"

#define W 48
#define H 40
#define MAX_CALLS 8192

/* A recording sink: the calls, in order. */
typedef struct call { char kind; unsigned mode; float v[3]; } call;
typedef struct recording { call c[MAX_CALLS]; int n; } recording;

static void push(recording *r, char kind, unsigned mode, float x, float y, float z)
{
    assert_true(r->n < MAX_CALLS);
    r->c[r->n].kind = kind;
    r->c[r->n].mode = mode;
    r->c[r->n].v[0] = x;
    r->c[r->n].v[1] = y;
    r->c[r->n].v[2] = z;
    r->n++;
}
static void r_begin(void *u, unsigned mode) { push(u, 'b', mode, 0, 0, 0); }
static void r_normal(void *u, float x, float y, float z) { push(u, 'n', 0, x, y, z); }
static void r_vertex(void *u, float x, float y, float z) { push(u, 'v', 0, x, y, z); }
static void r_end(void *u) { push(u, 'e', 0, 0, 0, 0); }

typedef struct target {
    lux_context *ctx;
    void *mem;
    uint8_t color[W * H * 4];
    uint32_t depth[W * H];
} target;

static target *target_new(void)
{
    lux_desc desc;
    const float pos[4] = {1, 2, 3, 0};
    target *t = calloc(1, sizeof *t);
    assert_non_null(t);
    t->mem = malloc(lux_context_size());
    assert_non_null(t->mem);
    memset(&desc, 0, sizeof desc);
    desc.width = W;
    desc.height = H;
    desc.color = t->color;
    desc.depth = t->depth;
    assert_int_equal(lux_init(&t->ctx, t->mem, lux_context_size(), &desc), LUX_OK);
    lux_clear(t->ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_enable(t->ctx, LUX_DEPTH_TEST);
    lux_enable(t->ctx, LUX_CULL_FACE);
    lux_enable(t->ctx, LUX_LIGHTING);
    lux_enable(t->ctx, LUX_LIGHT0);
    lux_lightfv(t->ctx, LUX_LIGHT0, LUX_POSITION, pos);
    lux_matrix_mode(t->ctx, LUX_PROJECTION);
    lux_orthof(t->ctx, -1.2f, 1.2f, -1, 1, -2, 2);
    lux_matrix_mode(t->ctx, LUX_MODELVIEW);
    lux_rotatef(t->ctx, 30, 1, 1, 0);
    return t;
}

static void draw(lux_shape_sink *s, int shape)
{
    switch (shape) {
    case 0: assert_int_equal(lux_shape_sphere(s, 0.9f, 12, 6), 0); break;
    case 1: assert_int_equal(lux_shape_torus(s, 0.25f, 0.6f, 8, 12), 0); break;
    case 2: assert_int_equal(lux_shape_cone(s, 0.6f, 0.9f, 10, 2), 0); break;
    default: assert_int_equal(lux_shape_teapot(s, 0.8f, 3), 0); break;
    }
}

static void test_sink_lux_matches_replay(void **state)
{
    static recording rec;
    int shape, i;
    (void)state;
    for (shape = 0; shape < 4; shape++) {
        target *a = target_new(), *b = target_new();
        lux_shape_sink s = lux_shape_sink_lux(a->ctx), r = {&rec, r_begin, r_normal, r_vertex, r_end};
        size_t drawn = 0;
        assert_ptr_equal(s.user, a->ctx);
        draw(&s, shape);
        rec.n = 0;
        draw(&r, shape);
        for (i = 0; i < rec.n; i++) {
            const call *c = &rec.c[i];
            switch (c->kind) {
            case 'b': lux_begin(b->ctx, c->mode); break;
            case 'n': lux_normal3f(b->ctx, c->v[0], c->v[1], c->v[2]); break;
            case 'v': lux_vertex3f(b->ctx, c->v[0], c->v[1], c->v[2]); break;
            default: lux_end(b->ctx); break;
            }
        }
        assert_int_equal(lux_get_error(a->ctx), LUX_NO_ERROR);
        assert_int_equal(lux_get_error(b->ctx), LUX_NO_ERROR);
        for (i = 0; i < W * H; i++)
            drawn += memcmp(a->color + 4 * i, "\0\0\0", 3) != 0;
        assert_true(drawn > W * H / 8);
        assert_memory_equal(a->color, b->color, sizeof a->color);
        free(a->mem);
        free(a);
        free(b->mem);
        free(b);
    }
}

/* A job runner that runs the jobs in reverse order: a different order than the one-thread loop, so
 * any dependence on job order shows up as different bytes. */
static void run_reversed(void *runner, lux_job_fn fn, void *arg, int count)
{
    (void)runner;
    for (int i = count - 1; i >= 0; i--) fn(arg, i);
}

static uint8_t batch_work[1 << 21];

/* Like target_new, with work memory (lit-once arrays), a numeric type, flat or smooth shading,
 * and optionally the deferred mode of a two-thread runner. */
static target *target_work(lux_numeric numeric, int flat, int threads)
{
    lux_desc desc;
    const float pos[4] = {1, 2, 3, 0};
    target *t = calloc(1, sizeof *t);
    assert_non_null(t);
    t->mem = malloc(lux_context_size());
    assert_non_null(t->mem);
    memset(&desc, 0, sizeof desc);
    desc.width = W;
    desc.height = H;
    desc.color = t->color;
    desc.depth = t->depth;
    desc.numeric = numeric;
    desc.work = batch_work;
    desc.work_size = sizeof batch_work;
    if (threads > 1) { desc.jobs.run = run_reversed; desc.jobs.threads = threads; }
    assert_int_equal(lux_init(&t->ctx, t->mem, lux_context_size(), &desc), LUX_OK);
    lux_clear(t->ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_enable(t->ctx, LUX_DEPTH_TEST);
    lux_enable(t->ctx, LUX_CULL_FACE);
    lux_enable(t->ctx, LUX_LIGHTING);
    lux_enable(t->ctx, LUX_LIGHT0);
    if (flat) lux_shade_model(t->ctx, LUX_FLAT);
    lux_lightfv(t->ctx, LUX_LIGHT0, LUX_POSITION, pos);
    lux_matrix_mode(t->ctx, LUX_PROJECTION);
    lux_orthof(t->ctx, -1.2f, 1.2f, -1, 1, -2, 2);
    lux_matrix_mode(t->ctx, LUX_MODELVIEW);
    lux_rotatef(t->ctx, 30, 1, 1, 0);
    return t;
}

/* The batching sink (merged vertices, multi-draw, parallel assembly) gives the bytes of the
 * immediate-mode sink, for both numerics, smooth and flat, one thread and a two-thread runner. */
static void test_batch_matches_immediate(void **state)
{
    (void)state;
    for (int numeric = LUX_FLOAT; numeric <= LUX_FIXED; numeric++)
        for (int flat = 0; flat < 2; flat++)
            for (int threads = 1; threads <= 2; threads++)
                for (int shape = 0; shape < 4; shape++) {
                    target *a = target_work((lux_numeric)numeric, flat, 1), *b = target_work((lux_numeric)numeric, flat, threads);
                    lux_shape_sink s = lux_shape_sink_lux(a->ctx);
                    draw(&s, shape);
                    lux_shape_batch *batch = lux_shape_batch_create(b->ctx);
                    assert_non_null(batch);
                    lux_shape_sink bs = lux_shape_sink_batch(batch);
                    draw(&bs, shape);
                    assert_int_equal(lux_shape_batch_draw(batch), 0);
                    lux_shape_batch_destroy(batch);
                    assert_int_equal(lux_finish(a->ctx), LUX_OK);
                    assert_int_equal(lux_finish(b->ctx), LUX_OK);
                    assert_int_equal(lux_get_error(b->ctx), LUX_NO_ERROR);
                    size_t drawn = 0;
                    for (int i = 0; i < W * H; i++) drawn += memcmp(b->color + 4 * i, "\0\0\0", 3) != 0;
                    assert_true(drawn > W * H / 8);
                    assert_memory_equal(a->color, b->color, sizeof a->color);
                    free(a->mem); free(a); free(b->mem); free(b);
                }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sink_lux_matches_replay),
        cmocka_unit_test(test_batch_matches_immediate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
