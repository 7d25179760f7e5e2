/* lux_threads: a persistent pthreads pool behind the core's lux_jobs interface (see lux/threads.h).
 *
 * One mutex guards the batch: fn, arg, the indices not yet handed out and how many calls have
 * not returned yet. Workers sleep on `work` until a batch has unclaimed indices (or the pool shuts
 * down); the caller takes jobs too, then sleeps on `done` until every call of the batch has
 * returned. A worker reads fn and arg under the mutex together with its index, so a late worker can
 * never run a finished batch's function: once nothing is left it only goes back to sleep.
 *
 * Which thread runs which index: thread t (the caller is 0) first takes its own indices t, t + T,
 * t + 2T, ... in order, then takes the last unclaimed index of the thread with most left. lux
 * gives an index the same work every frame (a vertex range, a tile's rows), so the same thread
 * finds that work's memory in its own cache: when the two cores of a virtual machine sit on
 * different L3 caches, fetching lines the other core wrote last frame made every job 1.5 times
 * slower (S2, 2 threads). Interleaving keeps neighbouring tiles, which cost about the same, on
 * different threads; taking from others keeps the load even.
 *
 * A renderer runs a few short batches a frame (lighting, assembly, tiles), so sleeping on a
 * condition variable between them would cost a wake-up each time (tens of microseconds on a VM,
 * several per cent of a 1 ms frame). Before sleeping, a worker polls the batch counter for 0.3 ms
 * (longer than a frame's serial parts usually are: on S2 with 4000 rounds, about 75 us here, a
 * worker slept in half the frames), and the caller polls `unfinished` as long; both then sleep as
 * before. Those counters are
 * also read without the mutex, so every access to them is atomic (GCC/clang builtins).
 */
#define _GNU_SOURCE /* sched_getaffinity */
#include "lux/threads.h"

#include <errno.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

struct lux_thread_pool {
    int threads;              /* the caller included */
    int started;              /* workers actually running */
    pthread_t *workers;
    pthread_mutex_t lock;     /* guards everything below */
    pthread_mutex_t run_lock; /* serialises lux_thread_pool_run callers */
    pthread_cond_t work;      /* a batch has unclaimed jobs, or shutdown */
    pthread_cond_t done;      /* the batch's last call returned */
    lux_job_fn fn;
    void *arg;
    int head[LUX_THREADS_MAX], tail[LUX_THREADS_MAX]; /* thread t's own indices t + T j, head <= j < tail */
    unsigned unfinished;      /* calls of the batch not yet returned; atomic: polled without the mutex */
    unsigned batch;           /* atomic: how many batches have started */
    int shutdown;
};

#if defined(__GNUC__)
#define LOAD(p) __atomic_load_n(p, __ATOMIC_ACQUIRE)
#define STORE(p, v) __atomic_store_n(p, v, __ATOMIC_RELEASE)
#if defined(__x86_64__) || defined(__i386__)
#define RELAX() __builtin_ia32_pause()
#else
#define RELAX() ((void)0)
#endif
#define SPIN_ROUNDS 4000 /* of pause: some 10-100 microseconds, then sleep */
#define SPIN_NS 300000L  /* and at least this long by the clock */
#else /* no atomics: never poll, always sleep */
#define LOAD(p) (*(p))
#define STORE(p, v) (*(p) = (v))
#define RELAX() ((void)0)
#define SPIN_ROUNDS 0
#define SPIN_NS 0L
#endif

/* Nanoseconds since t0 */
static long elapsed_ns(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (long)(t.tv_sec - t0->tv_sec) * 1000000000L + (t.tv_nsec - t0->tv_nsec);
}

/* Poll while *p equals `value`: 1 once it differs, 0 when the time runs out. Called without the
 * mutex. */
static int spin_while(const unsigned *p, unsigned value)
{
    struct timespec t0;
    if (SPIN_NS > 0)
        clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int i = 0;; i++) {
        if (LOAD(p) != value)
            return 1;
        RELAX();
        /* a pause lasts from a few to over a hundred cycles depending on the core: rounds alone
         * would spin for 10 or for 100 microseconds; the clock, read every 256 rounds, keeps
         * the spin as long as a frame's serial parts usually are */
        if (i >= SPIN_ROUNDS && (SPIN_NS <= 0 || ((i & 255) == 0 && elapsed_ns(&t0) >= SPIN_NS)))
            return 0;
    }
}

static void set_err(char *err, size_t err_size, const char *msg, int code)
{
    if (err && err_size > 0) {
        if (code)
            snprintf(err, err_size, "%s: %s", msg, strerror(code));
        else
            snprintf(err, err_size, "%s", msg);
    }
}

int lux_thread_cpu_count(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
#ifdef CPU_COUNT
    /* the CPUs this process may run on (taskset, cgroups' cpusets): more threads than those
     * would only take turns */
    cpu_set_t allowed;
    if (sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) > 0 && CPU_COUNT(&allowed) < n)
        n = CPU_COUNT(&allowed);
#endif
    if (n < 1)
        return 1;
    if (n > LUX_THREADS_MAX)
        return LUX_THREADS_MAX;
    return (int)n;
}

/* Whether some index of the batch is not handed out yet. Called with the lock held. */
static int any_left(const lux_thread_pool *pool)
{
    for (int u = 0; u < pool->threads; u++)
        if (pool->head[u] < pool->tail[u]) return 1;
    return 0;
}

/* The next index for thread `self`: its own next one, else the last one left of the thread with
 * most left. Called with the lock held and any_left(pool). */
static int claim(lux_thread_pool *pool, int self)
{
    const int t = pool->threads;
    if (pool->head[self] < pool->tail[self])
        return self + t * pool->head[self]++;
    int victim = 0, most = 0;
    for (int u = 0; u < t; u++)
        if (pool->tail[u] - pool->head[u] > most) {
            most = pool->tail[u] - pool->head[u];
            victim = u;
        }
    return victim + t * --pool->tail[victim];
}

/* The pool whose job this thread is running, if any: a job that starts a batch on the same pool
 * gets it run on its own thread (waiting for the pool from inside it would never end). */
#if defined(__GNUC__)
static __thread const lux_thread_pool *running_job_of;
#define IN_JOB_OF(pool) (running_job_of == (pool))
#define ENTER_JOB(pool, outer) ((outer) = running_job_of, running_job_of = (pool))
#define LEAVE_JOB(outer) (running_job_of = (outer))
#else
#define IN_JOB_OF(pool) 0 /* without thread-local storage: the rule in threads.h */
#define ENTER_JOB(pool, outer) ((void)(pool), (outer) = NULL)
#define LEAVE_JOB(outer) ((void)(outer))
#endif

/* Claim and run jobs of the current batch until none is left unclaimed. Called with the lock held;
 * returns with it held. */
static void take_jobs(lux_thread_pool *pool, int self)
{
    while (any_left(pool)) {
        int index = claim(pool, self);
        lux_job_fn fn = pool->fn;
        void *arg = pool->arg;
        const lux_thread_pool *outer;
        pthread_mutex_unlock(&pool->lock);
        ENTER_JOB(pool, outer);
        fn(arg, index);
        LEAVE_JOB(outer);
        pthread_mutex_lock(&pool->lock);
        unsigned unfinished = LOAD(&pool->unfinished) - 1;
        STORE(&pool->unfinished, unfinished);
        if (unfinished == 0)
            pthread_cond_signal(&pool->done);
    }
}

typedef struct worker_arg {
    lux_thread_pool *pool;
    int self;
} worker_arg;

static void *worker_main(void *p)
{
    lux_thread_pool *pool = ((worker_arg *)p)->pool;
    const int self = ((worker_arg *)p)->self;
    free(p);
    pthread_mutex_lock(&pool->lock);
    for (;;) {
        while (!pool->shutdown && !any_left(pool)) {
            unsigned seen = LOAD(&pool->batch);
            pthread_mutex_unlock(&pool->lock);
            int started = spin_while(&pool->batch, seen);
            pthread_mutex_lock(&pool->lock);
            if (!started && !pool->shutdown && !any_left(pool) && LOAD(&pool->batch) == seen)
                pthread_cond_wait(&pool->work, &pool->lock);
        }
        if (pool->shutdown)
            break;
        take_jobs(pool, self);
    }
    pthread_mutex_unlock(&pool->lock);
    return NULL;
}

static void stop_workers(lux_thread_pool *pool)
{
    int i;
    pthread_mutex_lock(&pool->lock);
    pool->shutdown = 1;
    pthread_cond_broadcast(&pool->work);
    pthread_mutex_unlock(&pool->lock);
    for (i = 0; i < pool->started; i++)
        pthread_join(pool->workers[i], NULL);
    pool->started = 0;
}

lux_thread_pool *lux_thread_pool_create(int threads, char *err, size_t err_size)
{
    lux_thread_pool *pool;
    int i, rc;

    if (threads == 0)
        threads = lux_thread_cpu_count();
    if (threads < 1 || threads > LUX_THREADS_MAX) {
        char msg[96];
        snprintf(msg, sizeof msg, "thread count %d outside 1..%d", threads, LUX_THREADS_MAX);
        set_err(err, err_size, msg, 0);
        return NULL;
    }
    pool = (lux_thread_pool *)calloc(1, sizeof *pool);
    if (!pool) {
        set_err(err, err_size, "thread pool", ENOMEM);
        return NULL;
    }
    pool->threads = threads;
    if (threads > 1) {
        pool->workers = (pthread_t *)calloc((size_t)(threads - 1), sizeof *pool->workers);
        if (!pool->workers) {
            free(pool);
            set_err(err, err_size, "thread pool", ENOMEM);
            return NULL;
        }
    }
    /* (each can fail with EAGAIN or ENOMEM; what was made is undone) */
    rc = pthread_mutex_init(&pool->lock, NULL);
    if (rc == 0 && (rc = pthread_mutex_init(&pool->run_lock, NULL)) != 0)
        pthread_mutex_destroy(&pool->lock);
    if (rc == 0 && (rc = pthread_cond_init(&pool->work, NULL)) != 0) {
        pthread_mutex_destroy(&pool->run_lock);
        pthread_mutex_destroy(&pool->lock);
    }
    if (rc == 0 && (rc = pthread_cond_init(&pool->done, NULL)) != 0) {
        pthread_cond_destroy(&pool->work);
        pthread_mutex_destroy(&pool->run_lock);
        pthread_mutex_destroy(&pool->lock);
    }
    if (rc != 0) {
        free(pool->workers);
        free(pool);
        set_err(err, err_size, "cannot make the thread pool's locks", rc);
        return NULL;
    }
    /* the workers start with every signal blocked, so that signals go to the caller's threads
     * (a program's handler then runs where the program expects it, e.g. not in the middle of a
     * frame's job); but not the ones a fault in a job raises, which only the faulting thread
     * can take: blocked, POSIX leaves them undefined and Linux kills the process without calling
     * the program's handler */
    sigset_t all, old_mask;
    sigfillset(&all);
    sigdelset(&all, SIGSEGV);
    sigdelset(&all, SIGBUS);
    sigdelset(&all, SIGFPE);
    sigdelset(&all, SIGILL);
    pthread_sigmask(SIG_SETMASK, &all, &old_mask);
    for (i = 0; i < threads - 1; i++) {
        worker_arg *wa = (worker_arg *)malloc(sizeof *wa);
        rc = wa ? 0 : ENOMEM;
        if (wa) {
            wa->pool = pool;
            wa->self = i + 1; /* the caller is thread 0 */
            rc = pthread_create(&pool->workers[i], NULL, worker_main, wa);
            if (rc != 0)
                free(wa);
        }
        if (rc != 0) {
            pthread_sigmask(SIG_SETMASK, &old_mask, NULL);
            stop_workers(pool);
            lux_thread_pool_destroy(pool);
            set_err(err, err_size, "cannot start a worker thread", rc);
            return NULL;
        }
        pool->started++;
    }
    pthread_sigmask(SIG_SETMASK, &old_mask, NULL);
    return pool;
}

void lux_thread_pool_destroy(lux_thread_pool *pool)
{
    if (!pool)
        return;
    stop_workers(pool);
    pthread_cond_destroy(&pool->done);
    pthread_cond_destroy(&pool->work);
    pthread_mutex_destroy(&pool->run_lock);
    pthread_mutex_destroy(&pool->lock);
    free(pool->workers);
    free(pool);
}

int lux_thread_pool_threads(const lux_thread_pool *pool)
{
    return pool ? pool->threads : 1;
}

void lux_thread_pool_run(void *runner, lux_job_fn fn, void *arg, int count)
{
    lux_thread_pool *pool = (lux_thread_pool *)runner;
    int i;

    if (!fn || count <= 0)
        return;
    if (!pool || pool->started == 0 || count == 1 || IN_JOB_OF(pool)) {
        for (i = 0; i < count; i++)
            fn(arg, i);
        return;
    }
    pthread_mutex_lock(&pool->run_lock);
    pthread_mutex_lock(&pool->lock);
    pool->fn = fn;
    pool->arg = arg;
    STORE(&pool->unfinished, (unsigned)count);
    for (i = 0; i < pool->threads; i++) { /* thread i's own indices: i, i + T, ... below count */
        pool->head[i] = 0;
        pool->tail[i] = i < count ? (count - 1 - i) / pool->threads + 1 : 0;
    }
    STORE(&pool->batch, pool->batch + 1);
    pthread_cond_broadcast(&pool->work);
    take_jobs(pool, 0);
    if (LOAD(&pool->unfinished) != 0) {
        /* poll for as long as calls keep returning within a round of polls, then sleep */
        unsigned left;
        pthread_mutex_unlock(&pool->lock);
        while ((left = LOAD(&pool->unfinished)) != 0 && spin_while(&pool->unfinished, left)) {
        }
        pthread_mutex_lock(&pool->lock);
    }
    while (LOAD(&pool->unfinished) != 0)
        pthread_cond_wait(&pool->done, &pool->lock);
    pool->fn = NULL;
    pool->arg = NULL;
    pthread_mutex_unlock(&pool->lock);
    pthread_mutex_unlock(&pool->run_lock);
}

lux_jobs lux_thread_pool_jobs(lux_thread_pool *pool)
{
    lux_jobs jobs;
    jobs.run = lux_thread_pool_run;
    jobs.runner = pool;
    jobs.threads = lux_thread_pool_threads(pool);
    return jobs;
}
