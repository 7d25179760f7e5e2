/* The two-core runner of embedded/dual_core.c (a microcontroller's second core plugged into
 * lux_desc.jobs), on the host with a thread standing in for core 1: every job of every batch runs
 * exactly once, jobs 0, 3, 4, 7, ... on core 0 and 1, 2, 5, 6, ... on core 1, a core 1 that starts late still takes
 * the batch waiting for it, and lux's tiles rendered through it give the bytes of one thread. */
#include <pthread.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <cmocka.h>

#include "lux/lux.h"
#include "dual_core.h"

static lux_dual_core dc;

static void *core1(void *delay_ms)
{
    if (delay_ms) {
        struct timespec t = {0, (long)(intptr_t)delay_ms * 1000000L};
        nanosleep(&t, NULL);
    }
    lux_dual_core_worker(&dc);
    return NULL;
}

#define MAXJ 64
typedef struct ran {
    int times[MAXJ];
    pthread_t who[MAXJ];
} ran;

static void job(void *arg, int i)
{
    ran *r = (ran *)arg;
    r->times[i]++;
    r->who[i] = pthread_self();
}

static void check_batch(ran *r, int count, pthread_t self, int batch)
{
    for (int i = 0; i < count; i++) {
        if (r->times[i] != 1) fail_msg("batch %d of %d jobs: job %d ran %d times", batch, count, i, r->times[i]);
        int mine = pthread_equal(r->who[i], self) != 0;
        /* ABBA: core 0 takes the jobs 0 and 3 of every four */
        if (mine != (i % 4 == 0 || i % 4 == 3)) fail_msg("batch %d: job %d ran on core %d", batch, i, mine ? 0 : 1);
    }
}

static void test_batches(void **state)
{
    (void)state;
    pthread_t t;
    lux_dual_core_init(&dc);
    assert_int_equal(pthread_create(&t, NULL, core1, (void *)(intptr_t)20), 0); /* 20 ms late */
    pthread_t self = pthread_self();
    static const int counts[] = {2, 3, 17, 1, 0, 64, 5};
    for (int b = 0; b < 3000; b++) {
        ran r;
        memset(&r, 0, sizeof r);
        int count = counts[b % 7];
        lux_dual_core_run(&dc, job, &r, count);
        if (count == 1) { assert_int_equal(r.times[0], 1); continue; } /* (the caller's alone) */
        check_batch(&r, count, self, b);
    }
    lux_dual_core_stop(&dc);
    assert_int_equal(pthread_join(t, NULL), 0);
}

/* A job that runs a batch itself (on core 0 and on core 1): the inner batch runs on the calling
 * core alone, every job once, and the outer batch still completes (it used to overwrite the
 * posted batch under core 1 and then wait forever for a batch number already passed). */
static ran inner[4];
static void outer_job(void *arg, int i)
{
    job(arg, i);
    if (i < 4) lux_dual_core_run(&dc, job, &inner[i], 5);
}

static void on_alarm(int sig)
{
    static const char msg[] = "test_dual_core: a nested batch hung\n";
    (void)sig;
    if (write(2, msg, sizeof msg - 1) < 0) { /* nothing more to do */ }
    _exit(1);
}

static void test_nested(void **state)
{
    (void)state;
    pthread_t t;
    lux_dual_core_init(&dc);
    assert_int_equal(pthread_create(&t, NULL, core1, NULL), 0);
    signal(SIGALRM, on_alarm);
    alarm(20);
    for (int b = 0; b < 200; b++) {
        ran r;
        memset(&r, 0, sizeof r);
        memset(inner, 0, sizeof inner);
        lux_dual_core_run(&dc, outer_job, &r, 7);
        check_batch(&r, 7, pthread_self(), b);
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 5; k++)
                if (inner[i].times[k] != 1 || !pthread_equal(inner[i].who[k], r.who[i]))
                    fail_msg("batch %d, outer job %d: inner job %d ran %d times (on its caller's core: %d)", b, i,
                             k, inner[i].times[k], pthread_equal(inner[i].who[k], r.who[i]) != 0);
        lux_dual_core_run(&dc, job, &r, 2); /* and the runner still works */
    }
    alarm(0);
    lux_dual_core_stop(&dc);
    assert_int_equal(pthread_join(t, NULL), 0);
}

/* a lit, depth-tested grid of quads across the frame, turned a little each frame */
#define W 96
#define H 72
static void scene(lux_context *ctx, int frame)
{
    lux_viewport(ctx, 0, 0, W, H);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 45, (float)W / H, 0.5f, 20);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_translatef(ctx, 0, 0, -3);
    lux_rotatef(ctx, 20.0f + 7.0f * (float)frame, 1, 0.3f, 0);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    for (int j = 0; j < 16; j++) {
        lux_begin(ctx, LUX_TRIANGLE_STRIP);
        for (int i = 0; i <= 16; i++)
            for (int k = 0; k < 2; k++) {
                float x = -1.5f + 3.0f * (float)i / 16, y = -1.5f + 3.0f * (float)(j + k) / 16;
                lux_normal3f(ctx, 0.3f * x, 0.2f * y, 1);
                lux_vertex3f(ctx, x, y, 0.2f * x * y);
            }
        lux_end(ctx);
    }
}

static void render(lux_numeric numeric, const lux_jobs *jobs, uint32_t *color, int frame)
{
    static union { uint64_t a; unsigned char b[LUX_CONTEXT_SIZE_MAX]; } mem;
    static uint32_t depth[W * H];
    static unsigned char work[1 << 20];
    lux_desc d;
    memset(&d, 0, sizeof d);
    d.width = W;
    d.height = H;
    d.numeric = numeric;
    d.color = color;
    d.depth = depth;
    if (jobs) {
        d.jobs = *jobs;
        d.work = work;
        d.work_size = sizeof work;
    }
    lux_context *ctx = NULL;
    assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    scene(ctx, frame);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
}

static void test_tiles_same_bytes(void **state)
{
    (void)state;
    static uint32_t one[W * H], two[W * H];
    pthread_t t;
    lux_dual_core_init(&dc);
    assert_int_equal(pthread_create(&t, NULL, core1, NULL), 0);
    lux_jobs jobs = lux_dual_core_jobs(&dc);
    assert_int_equal(jobs.threads, 2);
    for (int n = 0; n < 2; n++)
        for (int frame = 0; frame < 4; frame++) {
            lux_numeric numeric = n ? LUX_FIXED : LUX_FLOAT;
            render(numeric, NULL, one, frame);
            render(numeric, &jobs, two, frame);
            int lit = 0;
            for (int i = 0; i < W * H; i++) lit += one[i] != one[0];
            if (lit < W * H / 4) fail_msg("frame %d: the scene covers only %d pixels", frame, lit);
            if (memcmp(one, two, sizeof one))
                fail_msg("%s frame %d: two cores through dual_core differ from one thread", n ? "fixed" : "float", frame);
        }
    lux_dual_core_stop(&dc);
    assert_int_equal(pthread_join(t, NULL), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_batches), cmocka_unit_test(test_nested),
                                       cmocka_unit_test(test_tiles_same_bytes)};
    return cmocka_run_group_tests_name("dual_core (embedded/dual_core.c, a thread as core 1)", tests, NULL, NULL);
}
