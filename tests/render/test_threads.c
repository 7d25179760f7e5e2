/* lux_threads: every index runs exactly once, run returns only when all have returned, the work
 * is really shared, each thread starts with its own indices, and the pool's threads are created
 * once (none per run). */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <pthread.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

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

/* The pool's locks, made through these (the link wraps pthread_mutex_init and pthread_cond_init):
 * with lock_inits_left >= 0, that many succeed and the next fails as the system may fail it. */
static int lock_inits_left = -1;
int __real_pthread_mutex_init(pthread_mutex_t *m, const pthread_mutexattr_t *a);
int __real_pthread_cond_init(pthread_cond_t *c, const pthread_condattr_t *a);
int __wrap_pthread_mutex_init(pthread_mutex_t *m, const pthread_mutexattr_t *a);
int __wrap_pthread_cond_init(pthread_cond_t *c, const pthread_condattr_t *a);
static int lock_init_fails(void)
{
    if (lock_inits_left < 0) return 0;
    return lock_inits_left-- == 0;
}
int __wrap_pthread_mutex_init(pthread_mutex_t *m, const pthread_mutexattr_t *a)
{
    return lock_init_fails() ? EAGAIN : __real_pthread_mutex_init(m, a);
}
int __wrap_pthread_cond_init(pthread_cond_t *c, const pthread_condattr_t *a)
{
    return lock_init_fails() ? ENOMEM : __real_pthread_cond_init(c, a);
}

/* A lock the system cannot make: no pool, and the reason, at each of the four */
static void test_lock_init_fails(void **state)
{
    char err[128];
    (void)state;
    for (int k = 0; k < 4; k++) {
        lock_inits_left = k;
        err[0] = 0;
        lux_thread_pool *pool = lux_thread_pool_create(2, err, sizeof err);
        lock_inits_left = -1;
        if (pool) {
            lux_thread_pool_destroy(pool);
            fail_msg("lock %d of 4 failed, yet the pool was made", k + 1);
        }
        assert_non_null(strstr(err, "cannot make the thread pool's locks: "));
    }
    lock_inits_left = 4; /* all four succeed */
    lux_thread_pool *pool = lux_thread_pool_create(2, err, sizeof err);
    lock_inits_left = -1;
    assert_non_null(pool);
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

/* Runs from two threads at once on one pool are serialised (every index of each once, no two
 * batches' jobs at the same time), and a pause between runs around the 0.3 ms the threads poll
 * for (so that they sometimes poll, sometimes sleep, sometimes fall asleep just as a batch comes)
 * loses no wake-up. */
typedef struct caller_arg {
    lux_thread_pool *pool;
    int seed, bad;
} caller_arg;

typedef struct batch {
    int count, calls[64];
} batch;

static pthread_mutex_t batch_lock = PTHREAD_MUTEX_INITIALIZER;
static const batch *batch_now; /* the batch whose jobs are running, with batch_left not returned */
static int batch_left, batches_overlapped;

static void batch_job(void *arg, int i)
{
    batch *b = (batch *)arg;
    pthread_mutex_lock(&batch_lock);
    if (batch_left == 0) {
        batch_now = b;
        batch_left = b->count;
    } else if (batch_now != b) {
        batches_overlapped++;
    }
    pthread_mutex_unlock(&batch_lock);
    b->calls[i]++;
    pthread_mutex_lock(&batch_lock);
    if (batch_now == b) batch_left--;
    pthread_mutex_unlock(&batch_lock);
}

static void *caller_main(void *p)
{
    caller_arg *a = (caller_arg *)p;
    unsigned r = (unsigned)a->seed;
    for (int run = 0; run < 300; run++) {
        batch b;
        memset(&b, 0, sizeof b);
        r = r * 1103515245u + 12345u;
        b.count = 2 + (int)((r >> 16) % 62);
        lux_thread_pool_run(a->pool, batch_job, &b, b.count);
        for (int i = 0; i < 64; i++)
            a->bad += b.calls[i] != (i < b.count ? 1 : 0);
        struct timespec gap = {0, (long)((r >> 8) % 600) * 1000L}; /* 0 to 0.6 ms */
        nanosleep(&gap, NULL);
    }
    return NULL;
}

/* A job that runs a batch on its own pool (on the caller's thread or a worker's): the inner batch
 * runs on that thread, every index once, and both batches finish (it used to deadlock: the caller
 * re-locked the pool's run lock, a worker waited for a lock the outer run held). In a child with
 * an alarm, so that a hang fails instead of stopping the suite. */
typedef struct nested {
    lux_thread_pool *pool;
    int inner[8][5];
} nested;

static void inner_job(void *arg, int i)
{
    int *row = (int *)arg;
    __atomic_fetch_add(&row[i], 1, __ATOMIC_RELAXED);
}

static void outer_job(void *arg, int i)
{
    nested *n = (nested *)arg;
    lux_thread_pool_run(n->pool, inner_job, n->inner[i], 5);
}

static void test_nested_run(void **state)
{
    (void)state;
    pid_t child = fork();
    assert_true(child >= 0);
    if (child == 0) {
        alarm(20);
        static nested n;
        char err[128];
        n.pool = lux_thread_pool_create(2, err, sizeof err);
        if (!n.pool) _exit(2);
        for (int round = 0; round < 200; round++) {
            memset(n.inner, 0, sizeof n.inner);
            lux_thread_pool_run(n.pool, outer_job, &n, 8);
            for (int i = 0; i < 8; i++)
                for (int k = 0; k < 5; k++)
                    if (n.inner[i][k] != 1) _exit(3);
        }
        lux_thread_pool_destroy(n.pool);
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (WIFSIGNALED(status)) fail_msg("a nested batch hung or crashed (signal %d)", WTERMSIG(status));
    assert_true(WIFEXITED(status));
    if (WEXITSTATUS(status) != 0) fail_msg("a nested batch: exit %d (3: an index not run once)", WEXITSTATUS(status));
}

static void test_two_callers(void **state)
{
    (void)state;
    for (int threads = 2; threads <= 3; threads++) {
        lux_thread_pool *pool = lux_thread_pool_create(threads, NULL, 0);
        pthread_t t[2];
        caller_arg a[2] = {{pool, 1, 0}, {pool, 2, 0}};
        assert_non_null(pool);
        batch_left = batches_overlapped = 0;
        for (int k = 0; k < 2; k++) assert_int_equal(pthread_create(&t[k], NULL, caller_main, &a[k]), 0);
        for (int k = 0; k < 2; k++) assert_int_equal(pthread_join(t[k], NULL), 0);
        lux_thread_pool_destroy(pool);
        if (a[0].bad || a[1].bad) fail_msg("%d threads: %d and %d indices ran other than once", threads, a[0].bad, a[1].bad);
        assert_int_equal(batches_overlapped, 0);
    }
}

/* The workers block every signal; the caller's mask is as it was. */
static int worker_blocks_all = 1;
static void mask_job(void *arg, int i)
{
    sigset_t m;
    (void)i;
    if (pthread_equal(*(const pthread_t *)arg, pthread_self())) return;
    pthread_sigmask(SIG_BLOCK, NULL, &m);
    if (!sigismember(&m, SIGINT) || !sigismember(&m, SIGTERM) || !sigismember(&m, SIGUSR1))
        worker_blocks_all = 0;
    struct timespec ms = {0, 1000000}; /* so that every worker takes one */
    nanosleep(&ms, NULL);
}

static void test_signal_masks(void **state)
{
    sigset_t before, after;
    pthread_t self = pthread_self();
    (void)state;
    pthread_sigmask(SIG_BLOCK, NULL, &before);
    lux_thread_pool *pool = lux_thread_pool_create(3, NULL, 0);
    assert_non_null(pool);
    pthread_sigmask(SIG_BLOCK, NULL, &after);
    assert_int_equal(sigismember(&after, SIGINT), sigismember(&before, SIGINT));
    assert_int_equal(sigismember(&after, SIGUSR1), sigismember(&before, SIGUSR1));
    lux_thread_pool_run(pool, mask_job, &self, 12);
    assert_true(worker_blocks_all);
    lux_thread_pool_destroy(pool);
}

/* A job that faults in a worker reaches the program's SIGSEGV handler: the workers block every
 * signal but the ones a fault raises (a fault while its signal is blocked is undefined in POSIX;
 * Linux then kills the process without calling the handler). In a child process. */
static pthread_t fault_caller;
static void on_segv(int sig)
{
    (void)sig;
    _exit(42);
}

static void fault_job(void *arg, int i)
{
    if (pthread_equal(fault_caller, pthread_self())) {
        if (i != 0) _exit(43); /* the worker never came for its index: inconclusive */
        struct timespec t = {0, 300000000}; /* 0.3 s for the worker to take index 1 */
        nanosleep(&t, NULL);
        return;
    }
    *(volatile char *)arg = 1; /* a PROT_NONE page */
}

static void test_fault_in_worker(void **state)
{
    (void)state;
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        struct rlimit no_core = {0, 0};
        setrlimit(RLIMIT_CORE, &no_core);
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_segv;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGSEGV, &sa, NULL);
        long size = sysconf(_SC_PAGESIZE);
        void *page = NULL;
        if (size <= 0 || posix_memalign(&page, (size_t)size, (size_t)size) != 0 ||
            mprotect(page, (size_t)size, PROT_NONE) != 0)
            _exit(44);
        lux_thread_pool *pool = lux_thread_pool_create(2, NULL, 0);
        if (!pool) _exit(44);
        fault_caller = pthread_self();
        lux_thread_pool_run(pool, fault_job, page, 2);
        _exit(45); /* no fault */
    }
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 43) skip();
    if (WIFSIGNALED(status))
        fail_msg("a fault in a worker killed the process by signal %d, the handler was not called", WTERMSIG(status));
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 42);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_index_once),
        cmocka_unit_test(test_really_parallel),
        cmocka_unit_test(test_home_indices),
        cmocka_unit_test(test_persistent_workers),
        cmocka_unit_test(test_jobs_and_errors),
        cmocka_unit_test(test_lock_init_fails),
        cmocka_unit_test(test_two_callers),
        cmocka_unit_test(test_nested_run),
        cmocka_unit_test(test_signal_masks),
        cmocka_unit_test(test_fault_in_worker),
    };
    return cmocka_run_group_tests_name("lux_threads", tests, NULL, NULL);
}
