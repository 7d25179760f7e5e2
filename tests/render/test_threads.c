/* lux_threads: every index runs exactly once, run returns only when all have returned, the work
 * is really shared, each thread starts with its own indices, and the pool's threads are created
 * once (none per run). */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cmocka.h>

#include "lux/threads.h"

#define JOBS 1000

typedef struct counts {
    int calls[JOBS];        /* each index is written by its one job only */
    pthread_t who[JOBS];
    int sleep_every;        /* jobs i % sleep_every == 0 sleep 1 ms (0: none) */
    pthread_mutex_t lock;
    int running, max_running;
} counts;

static void job(void *arg, int i)
{
    counts *c = (counts *)arg;
    pthread_mutex_lock(&c->lock);
    if (++c->running > c->max_running)
        c->max_running = c->running;
    pthread_mutex_unlock(&c->lock);
    c->calls[i]++;
    c->who[i] = pthread_self();
    if (c->sleep_every && i % c->sleep_every == 0) {
        struct timespec ts = {0, 1000000};
        nanosleep(&ts, NULL);
    }
    pthread_mutex_lock(&c->lock);
    c->running--;
    pthread_mutex_unlock(&c->lock);
}

static counts *new_counts(void)
{
    counts *c = (counts *)calloc(1, sizeof *c);
    assert_non_null(c);
    pthread_mutex_init(&c->lock, NULL);
    return c;
}

static void free_counts(counts *c)
{
    pthread_mutex_destroy(&c->lock);
    free(c);
}

static int threads_of_process(void)
{
    DIR *d = opendir("/proc/self/task");
    struct dirent *e;
    int n = 0;
    if (!d)
        return -1;
    while ((e = readdir(d)) != NULL)
        n += e->d_name[0] != '.';
    closedir(d);
    return n;
}

/* The thread count once it settles at `expected` (or after about a second): a joined thread may
 * still be listed in /proc/self/task for a moment, since pthread_join returns as soon as the
 * thread has cleared its id, before the kernel has released it. */
static int threads_settled(int expected)
{
    int n = threads_of_process(), tries;
    for (tries = 0; n != expected && tries < 1000; tries++) {
        struct timespec ms = {0, 1000000};
        nanosleep(&ms, NULL);
        n = threads_of_process();
    }
    return n;
}

static void test_each_index_once(void **state)
{
    static const int sizes[] = {1, 2, 3, 4, 8, 33};
    size_t s;
    (void)state;
    for (s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        char err[128];
        lux_thread_pool *pool = lux_thread_pool_create(sizes[s], err, sizeof err);
        int run, i;
        assert_non_null(pool);
        assert_int_equal(lux_thread_pool_threads(pool), sizes[s]);
        for (run = 0; run < 200; run++) {
            counts *c = new_counts();
            int count = (run * 37) % JOBS + (run % 3 == 0 ? 0 : 1);
            lux_thread_pool_run(pool, job, c, count);
            /* every call has returned: nothing is running any more */
            assert_int_equal(c->running, 0);
            for (i = 0; i < JOBS; i++)
                if (c->calls[i] != (i < count ? 1 : 0))
                    fail_msg("%d threads, run %d, count %d: index %d ran %d times", sizes[s], run,
                             count, i, c->calls[i]);
            free_counts(c);
        }
        lux_thread_pool_destroy(pool);
    }
}

static void test_really_parallel(void **state)
{
    lux_thread_pool *pool = lux_thread_pool_create(2, NULL, 0);
    counts *c = new_counts();
    int i, others = 0;
    pthread_t self = pthread_self();
    (void)state;
    assert_non_null(pool);
    c->sleep_every = 1; /* every job sleeps: both threads must take some */
    lux_thread_pool_run(pool, job, c, 40);
    for (i = 0; i < 40; i++)
        others += !pthread_equal(c->who[i], self);
    assert_true(others > 0);
    assert_true(others < 40); /* the caller works too */
    assert_int_equal(c->max_running, 2);
    free_counts(c);
    lux_thread_pool_destroy(pool);
}

/* Thread t takes its own indices t, t + T, ... first (the same work lands on the same thread every
 * frame, cache-warm), and only then the others' leftovers. */
static void test_home_indices(void **state)
{
    lux_thread_pool *pool = lux_thread_pool_create(2, NULL, 0);
    counts *c = new_counts();
    int i, odd_elsewhere = 0;
    pthread_t self = pthread_self();
    (void)state;
    assert_non_null(pool);
    c->sleep_every = 1; /* 1 ms a job: 20 ms before the caller runs out of even indices */
    lux_thread_pool_run(pool, job, c, 40);
    for (i = 0; i < 10; i += 2) /* the caller's first jobs are its own, however late the worker */
        assert_true(pthread_equal(c->who[i], self));
    for (i = 1; i < 40; i += 2)
        odd_elsewhere += !pthread_equal(c->who[i], self);
    /* the worker's 20 odd ones wait for it while the caller works through its own 20 ms: it takes
     * most of them even when it wakes 15 ms late (a loaded machine under make -j) */
    if (odd_elsewhere < 5) fail_msg("the worker ran %d of its 20 own jobs", odd_elsewhere);
    free_counts(c);
    lux_thread_pool_destroy(pool);
}

static void test_persistent_workers(void **state)
{
    int before = threads_settled(1), run; /* the earlier tests' pools gone */
    lux_thread_pool *pool;
    (void)state;
    if (before < 0)
        skip();
    pool = lux_thread_pool_create(4, NULL, 0);
    assert_non_null(pool);
    assert_int_equal(threads_of_process(), before + 3); /* N - 1 workers, created once */
    for (run = 0; run < 100; run++) {
        counts *c = new_counts();
        lux_thread_pool_run(pool, job, c, 64);
        free_counts(c);
        assert_int_equal(threads_of_process(), before + 3); /* none per run */
    }
    lux_thread_pool_destroy(pool);
    assert_int_equal(threads_settled(before), before);
    /* a pool of one starts no thread and runs on the caller */
    pool = lux_thread_pool_create(1, NULL, 0);
    assert_int_equal(threads_of_process(), before);
    {
        counts *c = new_counts();
        lux_thread_pool_run(pool, job, c, 5);
        assert_true(pthread_equal(c->who[4], pthread_self()));
        free_counts(c);
    }
    lux_thread_pool_destroy(pool);
}

static void test_jobs_and_errors(void **state)
{
    char err[128];
    lux_thread_pool *pool;
    lux_jobs jobs;
    counts *c = new_counts();
    (void)state;
    assert_null(lux_thread_pool_create(-1, err, sizeof err));
    assert_string_equal(err, "thread count -1 outside 1..256");
    assert_null(lux_thread_pool_create(LUX_THREADS_MAX + 1, err, sizeof err));
    assert_null(lux_thread_pool_create(1000, NULL, 0));
    assert_true(lux_thread_cpu_count() >= 1);
    pool = lux_thread_pool_create(0, err, sizeof err); /* 0: one per CPU */
    assert_non_null(pool);
    assert_int_equal(lux_thread_pool_threads(pool), lux_thread_cpu_count());
    jobs = lux_thread_pool_jobs(pool);
    assert_ptr_equal(jobs.runner, pool);
    assert_int_equal(jobs.threads, lux_thread_cpu_count());
    jobs.run(jobs.runner, job, c, 10);
    assert_int_equal(c->calls[9], 1);
    jobs.run(jobs.runner, job, c, 0);  /* nothing */
    jobs.run(jobs.runner, job, c, -5); /* nothing */
    jobs.run(jobs.runner, NULL, c, 5); /* nothing */
    assert_int_equal(c->calls[0], 1);
    lux_thread_pool_destroy(pool);
    lux_thread_pool_destroy(NULL);
    lux_thread_pool_run(NULL, job, c, 3); /* no pool: runs on the caller */
    assert_int_equal(c->calls[2], 2);
    free_counts(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_index_once),
        cmocka_unit_test(test_really_parallel),
        cmocka_unit_test(test_home_indices),
        cmocka_unit_test(test_persistent_workers),
        cmocka_unit_test(test_jobs_and_errors),
    };
    return cmocka_run_group_tests_name("lux_threads", tests, NULL, NULL);
}
