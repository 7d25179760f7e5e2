/* Separate contexts used from separate threads at once render the same bytes as alone (issue 9):
 * lux has no global state, so sixteen threads (eight configurations, two threads each) driving
 * their own contexts (float and fixed, immediate, banded and tiled on a pthreads job runner,
 * several formats) must reproduce, frame after frame, the bytes each configuration renders when
 * nothing else runs. pthreads in this test only. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "rb.h"

#define TEST_SECONDS 120
#define FRAMES 6

static int setup(void **state) { (void)state; rb_watchdog("test_threads", TEST_SECONDS); return 0; }
static int teardown(void **state) { (void)state; rb_watchdog("test_threads", 0); return 0; }

/* A pthreads job runner: each run() starts `threads` workers that take indices from a counter. */
typedef struct pool_run {
    lux_job_fn fn;
    void *arg;
    int count;
    int next;
    pthread_mutex_t lock;
} pool_run;

static void *pool_worker(void *p)
{
    pool_run *r = (pool_run *)p;
    for (;;) {
        pthread_mutex_lock(&r->lock);
        int i = r->next++;
        pthread_mutex_unlock(&r->lock);
        if (i >= r->count) return NULL;
        r->fn(r->arg, i);
    }
}

static void pool_run_jobs(void *runner, lux_job_fn fn, void *arg, int count)
{
    int threads = *(const int *)runner;
    pool_run r;
    r.fn = fn; r.arg = arg; r.count = count; r.next = 0;
    pthread_mutex_init(&r.lock, NULL);
    pthread_t t[8];
    int started = 0;
    for (int i = 0; i < threads && i < 8; i++)
        if (pthread_create(&t[i], NULL, pool_worker, &r) == 0) started++;
    pool_worker(&r); /* the caller works too */
    for (int i = 0; i < started; i++) pthread_join(t[i], NULL);
    pthread_mutex_destroy(&r.lock);
}
static int pool_threads = 3;

/* A lit scene: a tessellated sphere (two-sided lighting, a spot light, colour material), a
 * perspective floor crossing the near plane, overlapping depth-tested strips. `frame` moves it. */
static void draw_scene(lux_context *ctx, int w, int h, int frame)
{
    lux_clear_color(ctx, 0.1f, 0.1f, 0.2f, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 50, (float)w / (float)h, 0.5f, 50);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_look_atf(ctx, 0, 1, 5, 0, 0, 0, 0, 1, 0);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, LUX_LIGHT1);
    lux_enable(ctx, LUX_NORMALIZE);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 1);
    const float p0[4] = {1, 2, 3, 0}, p1[4] = {-2, 2, 1, 1}, d1[3] = {1, -1, -0.5f}, spec[4] = {1, 1, 1, 1};
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, p0);
    lux_lightfv(ctx, LUX_LIGHT1, LUX_POSITION, p1);
    lux_lightfv(ctx, LUX_LIGHT1, LUX_SPOT_DIRECTION, d1);
    lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_CUTOFF, 40);
    lux_lightf(ctx, LUX_LIGHT1, LUX_SPOT_EXPONENT, 8);
    lux_lightf(ctx, LUX_LIGHT1, LUX_QUADRATIC_ATTENUATION, 0.1f);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, spec);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, 40);
    lux_enable(ctx, LUX_COLOR_MATERIAL);
    lux_rotatef(ctx, (float)frame * 17.0f, 0, 1, 0);
    const int slices = 24, stacks = 12;
    for (int i = 0; i < stacks; i++) {
        float a0 = 3.14159265f * (float)i / (float)stacks - 1.5707963f, a1 = 3.14159265f * (float)(i + 1) / (float)stacks - 1.5707963f;
        lux_begin(ctx, LUX_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            float b = 6.2831853f * (float)j / (float)slices;
            lux_color3f(ctx, 0.5f + 0.5f * cosf(b), 0.5f, 0.5f + 0.5f * sinf(a0));
            float x0 = cosf(a0) * cosf(b), y0 = sinf(a0), z0 = cosf(a0) * sinf(b);
            float x1 = cosf(a1) * cosf(b), y1 = sinf(a1), z1 = cosf(a1) * sinf(b);
            lux_normal3f(ctx, x1, y1, z1); lux_vertex3f(ctx, x1, y1, z1);
            lux_normal3f(ctx, x0, y0, z0); lux_vertex3f(ctx, x0, y0, z0);
        }
        lux_end(ctx);
    }
    lux_disable(ctx, LUX_COLOR_MATERIAL);
    lux_shade_model(ctx, frame & 1 ? LUX_FLAT : LUX_SMOOTH);
    lux_begin(ctx, LUX_QUADS);
    lux_normal3f(ctx, 0, 1, 0);
    lux_vertex3f(ctx, -10, -1, 10); lux_vertex3f(ctx, 10, -1, 10); lux_vertex3f(ctx, 10, -1, -10); lux_vertex3f(ctx, -10, -1, -10);
    lux_end(ctx);
    lux_shade_model(ctx, LUX_SMOOTH);
    lux_disable(ctx, LUX_LIGHTING);
    lux_begin(ctx, LUX_TRIANGLE_FAN);
    lux_color4f(ctx, 1, 0, 0, 1); lux_vertex3f(ctx, 0, 0, 0.5f);
    for (int j = 0; j <= 8; j++) {
        float b = 6.2831853f * (float)j / 8.0f;
        lux_color4f(ctx, 0, 1, (float)j / 8.0f, 1);
        lux_vertex3f(ctx, 2.5f * cosf(b), 2.5f * sinf(b), -0.5f);
    }
    lux_end(ctx);
}

typedef struct job {
    rb_config cfg;
    unsigned char *ref[FRAMES]; /* the frames rendered alone */
    size_t bytes;
    int mismatches;
    int failures;
} job;

static int render(const rb_config *cfg, int frame, unsigned char *out, size_t bytes)
{
    rb_fb fb;
    if (rb_open(&fb, cfg) != LUX_OK) { rb_close(&fb); return -1; }
    draw_scene(fb.ctx, cfg->width, cfg->height, frame);
    int ok = lux_finish(fb.ctx) == LUX_OK && lux_get_error(fb.ctx) == LUX_NO_ERROR && rb_guards_ok(&fb, "threads");
    if (ok) {
        size_t n = rb_frame_bytes(&fb);
        if (n != bytes) ok = 0;
        else memcpy(out, rb_frame(&fb), n);
    }
    rb_close(&fb);
    return ok ? 0 : -1;
}

static size_t frame_bytes(const rb_config *c)
{
    return lux_format_row_bytes(c->format ? c->format : LUX_RGBA8888, c->width) * (size_t)c->height;
}

static void *thread_main(void *p)
{
    job *j = (job *)p;
    unsigned char *buf = (unsigned char *)malloc(j->bytes);
    if (!buf) { j->failures++; return NULL; }
    for (int rep = 0; rep < 3; rep++)
        for (int f = 0; f < FRAMES; f++) {
            if (render(&j->cfg, f, buf, j->bytes) != 0) { j->failures++; continue; }
            if (memcmp(buf, j->ref[f], j->bytes) != 0) j->mismatches++;
        }
    free(buf);
    return NULL;
}

static void test_threads_same_bytes(void **state)
{
    (void)state;
    lux_jobs pool = {pool_run_jobs, &pool_threads, 4};
    const rb_config cfgs[] = {
        {LUX_FLOAT, LUX_RGBA8888, LUX_DEPTH32, 96, 72, 0, 0, {0}, 0},
        {LUX_FIXED, LUX_RGBA8888, LUX_DEPTH32, 96, 72, 0, 0, {0}, 0},
        {LUX_FLOAT, LUX_RGB565, LUX_DEPTH16, 80, 61, 9, 8000, {0}, 0},
        {LUX_FIXED, LUX_RGB565BE, LUX_DEPTH16, 80, 61, 0, 8000, {0}, 0},
        {LUX_FLOAT, LUX_RGB888, LUX_DEPTH32, 70, 100, 0, 8000, {pool_run_jobs, &pool_threads, 4}, 0},
        {LUX_FIXED, LUX_GRAY8, LUX_DEPTH32, 70, 100, 0, 8000, {pool_run_jobs, &pool_threads, 4}, 0},
        {LUX_FIXED, LUX_MONO1, LUX_DEPTH_NONE, 77, 33, 4, 8000, {0}, 0},
        {LUX_FLOAT, LUX_RGB332, LUX_DEPTH32, 64, 64, 0, 0, {0}, 0},
    };
    (void)pool;
    enum { NJ = sizeof cfgs / sizeof cfgs[0] };
    job jobs[NJ * 2];
    for (int i = 0; i < NJ * 2; i++) {
        memset(&jobs[i], 0, sizeof jobs[i]);
        jobs[i].cfg = cfgs[i % NJ];
        jobs[i].bytes = frame_bytes(&jobs[i].cfg);
        for (int f = 0; f < FRAMES; f++) {
            jobs[i].ref[f] = (unsigned char *)malloc(jobs[i].bytes);
            assert_non_null(jobs[i].ref[f]);
            if (i < NJ) assert_int_equal(render(&jobs[i].cfg, f, jobs[i].ref[f], jobs[i].bytes), 0);
            else memcpy(jobs[i].ref[f], jobs[i - NJ].ref[f], jobs[i].bytes);
        }
    }
    /* the references of the deferred modes equal the immediate mode's (lux.h's promise) */
    for (int f = 0; f < FRAMES; f++) {
        rb_config imm = cfgs[4]; imm.jobs.run = NULL; imm.jobs.threads = 0;
        unsigned char *b = (unsigned char *)malloc(jobs[4].bytes);
        assert_non_null(b);
        assert_int_equal(render(&imm, f, b, jobs[4].bytes), 0);
        assert_memory_equal(b, jobs[4].ref[f], jobs[4].bytes);
        free(b);
        imm = cfgs[2]; imm.band_rows = 0;
        b = (unsigned char *)malloc(jobs[2].bytes);
        assert_non_null(b);
        assert_int_equal(render(&imm, f, b, jobs[2].bytes), 0);
        assert_memory_equal(b, jobs[2].ref[f], jobs[2].bytes);
        free(b);
    }
    pthread_t t[NJ * 2];
    for (int i = 0; i < NJ * 2; i++) assert_int_equal(pthread_create(&t[i], NULL, thread_main, &jobs[i]), 0);
    for (int i = 0; i < NJ * 2; i++) pthread_join(t[i], NULL);
    int bad = 0;
    for (int i = 0; i < NJ * 2; i++) {
        if (jobs[i].failures || jobs[i].mismatches) {
            print_error("thread %d (config %d): %d failed renders, %d frames differ from the frame rendered alone\n", i,
                        i % NJ, jobs[i].failures, jobs[i].mismatches);
            bad = 1;
        }
        for (int f = 0; f < FRAMES; f++) free(jobs[i].ref[f]);
    }
    assert_false(bad);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_threads_same_bytes, setup, teardown),
    };
    return cmocka_run_group_tests_name("robust threads", tests, NULL, NULL);
}
