/* lux_threads: a persistent pthreads pool behind the core's lux_jobs interface (see lux/threads.h).
 *
 * Which thread runs which index: thread t (the caller is 0) first takes its own indices t, t + T,
 * t + 2T, ... in order, then takes the last unclaimed index of the thread with most left. lux
 * gives an index the same work every frame (a vertex range, a tile's rows), so the same thread
 * finds that work's memory in its own cache: when the two cores of a virtual machine sit on
 * different L3 caches, fetching lines the other core wrote last frame made every job 1.5 times
 * slower (S2, 2 threads). Interleaving keeps neighbouring tiles, which cost about the same, on
 * different threads; taking from others keeps the load even.
 *
 * No lock per job: a renderer runs a few short batches a frame (lighting, assembly, binning,
 * tiles), and on this VM a cache line goes from one core to the other and back in 200 to 600 ns,
 * so every line that moves costs. Thread t's unclaimed indices are one 64-bit word, head and tail
 * (its own indices t + T j for head <= j < tail), alone in a cache line: the owner claims its next
 * one by a compare-and-swap on its own line, a thread with nothing left takes another's last one
 * by a compare-and-swap on that line. Each thread counts the calls it ran and takes them off
 * `unfinished` once, when it finds nothing left to claim: one write to that shared line a thread
 * and a batch, not two locked ones a job (an 8-job batch of short jobs took 2.0-3.2 us with the
 * mutex, see the commit that made this change).
 *
 * A thread reads fn and arg only after it has claimed an index: the batch cannot end before that
 * call returns and is counted, so the caller cannot yet have written the next batch's; and the
 * caller publishes fn, arg and `unfinished` before it releases the indices, so a claim that sees
 * an index sees them too.
 *
 * Between batches a worker polls the batch counter for 0.3 ms (longer than a frame's serial parts
 * usually are: on S2 with 4000 rounds, about 75 us here, a worker slept in half the frames), and
 * the caller polls `unfinished` as long; then each sleeps on a condition variable under the
 * mutex, after saying so in `sleepers` or `caller_sleeps`. The other side writes its counter and
 * then reads that flag, the sleeper the other way round (both sequentially consistent), so at
 * least one of them sees the other's write and no wake-up is lost.
 */
#define _GNU_SOURCE /* sched_getaffinity */
#include "lux/threads.h"

#include <errno.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#if !defined(__GNUC__)
#error "lux_threads needs the GCC/Clang __atomic builtins"
#endif

#define LINE 64 /* bytes of a cache line: what two threads write goes in lines of its own */

/* Thread t's unclaimed own indices: head in the low word, tail in the high one */
typedef struct own_range {
    uint64_t ht;
    char pad[LINE - sizeof(uint64_t)];
} own_range;

struct lux_thread_pool {
    own_range own[LUX_THREADS_MAX]; /* first: the allocation is aligned to a line */
    /* written by the caller when a batch starts, read by the workers */
    lux_job_fn fn;
    void *arg;
    unsigned batch;           /* how many batches have started (and shutdown: one more) */
    int shutdown;
    char pad0[LINE];
    unsigned unfinished;      /* calls of the batch not yet counted as returned */
    unsigned caller_sleeps;   /* the caller waits on `done` */
    char pad1[LINE];
    unsigned sleepers;        /* workers waiting on `work` */
    char pad2[LINE];
    int threads;              /* the caller included */
    int started;              /* workers actually running */
    pthread_t *workers;
    pthread_mutex_t lock;     /* for the condition variables only */
    pthread_mutex_t run_lock; /* serialises lux_thread_pool_run callers */
    pthread_cond_t work;      /* a batch started, or shutdown */
    pthread_cond_t done;      /* the batch's last call was counted */
};

#define LOAD(p) __atomic_load_n(p, __ATOMIC_ACQUIRE)
#define STORE(p, v) __atomic_store_n(p, v, __ATOMIC_RELEASE)
/* the two sides of a sleep: a write, then a read of the other's (see the top) */
#define LOAD_SC(p) __atomic_load_n(p, __ATOMIC_SEQ_CST)
#define STORE_SC(p, v) __atomic_store_n(p, v, __ATOMIC_SEQ_CST)
#if defined(__x86_64__) || defined(__i386__)
#define RELAX() __builtin_ia32_pause()
#else
#define RELAX() ((void)0)
#endif
#define SPIN_ROUNDS 4000 /* of pause: some 10-100 microseconds, then sleep */
#define SPIN_NS 300000L  /* and at least this long by the clock */

/* Nanoseconds since t0 */
static long elapsed_ns(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (long)(t.tv_sec - t0->tv_sec) * 1000000000L + (t.tv_nsec - t0->tv_nsec);
}

/* Poll while *p equals `value`: 1 once it differs, 0 when the time runs out. */
static int spin_while(const unsigned *p, unsigned value)
{
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int i = 0;; i++) {
        if (LOAD(p) != value)
            return 1;
        RELAX();
        /* a pause lasts from a few to over a hundred cycles depending on the core: rounds alone
         * would spin for 10 or for 100 microseconds; the clock, read every 256 rounds, keeps
         * the spin as long as a frame's serial parts usually are */
        if (i >= SPIN_ROUNDS && (i & 255) == 0 && elapsed_ns(&t0) >= SPIN_NS)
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

#define HT(head, tail) ((uint64_t)(uint32_t)(head) | (uint64_t)(uint32_t)(tail) << 32)
#define HEAD(ht) ((int)(uint32_t)(ht))
#define TAIL(ht) ((int)((ht) >> 32))

/* Claim an index of the batch for thread `self`: its own next one, else the last one left of the
 * thread with most left. -1: none left (a thread may still be running one). */
static int claim(lux_thread_pool *pool, int self)
{
    const int t = pool->threads;
    uint64_t ht = LOAD(&pool->own[self].ht);
    while (HEAD(ht) < TAIL(ht)) {
        /* (acquire on success: the index comes with the batch's fn, arg and unfinished) */
        if (__atomic_compare_exchange_n(&pool->own[self].ht, &ht, HT(HEAD(ht) + 1, TAIL(ht)), 0,
                                        __ATOMIC_ACQUIRE, __ATOMIC_ACQUIRE))
            return self + t * HEAD(ht);
    }
    for (;;) {
        int victim = -1, most = 0;
        for (int u = 0; u < t; u++) {
            uint64_t v = LOAD(&pool->own[u].ht);
            if (TAIL(v) - HEAD(v) > most) {
                most = TAIL(v) - HEAD(v);
                victim = u;
                ht = v;
            }
        }
        if (victim < 0)
            return -1;
        if (__atomic_compare_exchange_n(&pool->own[victim].ht, &ht, HT(HEAD(ht), TAIL(ht) - 1), 0,
                                        __ATOMIC_ACQUIRE, __ATOMIC_ACQUIRE))
            return victim + t * (TAIL(ht) - 1);
    }
}

/* The pool whose job this thread is running, if any: a job that starts a batch on the same pool
 * gets it run on its own thread (waiting for the pool from inside it would never end). */
static __thread const lux_thread_pool *running_job_of;

/* Claim and run jobs of the current batch until none is left unclaimed, then count them off. */
static void take_jobs(lux_thread_pool *pool, int self)
{
    int index = claim(pool, self);
    if (index < 0)
        return;
    /* read after the claim: the batch cannot end (and the next one start) before this call is
     * counted off */
    lux_job_fn fn = pool->fn;
    void *arg = pool->arg;
    const lux_thread_pool *outer = running_job_of;
    unsigned ran = 0;
    running_job_of = pool;
    do {
        fn(arg, index);
        ran++;
    } while ((index = claim(pool, self)) >= 0);
    running_job_of = outer;
    /* (release: what the jobs wrote is seen by the caller that sees unfinished reach 0) */
    if (__atomic_sub_fetch(&pool->unfinished, ran, __ATOMIC_SEQ_CST) == 0 && self != 0 &&
        LOAD_SC(&pool->caller_sleeps)) {
        pthread_mutex_lock(&pool->lock);
        pthread_cond_signal(&pool->done);
        pthread_mutex_unlock(&pool->lock);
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
    unsigned seen = LOAD(&pool->batch);
    for (;;) {
        if (LOAD(&pool->shutdown))
            break;
        take_jobs(pool, self);
        if (!spin_while(&pool->batch, seen)) {
            pthread_mutex_lock(&pool->lock);
            __atomic_add_fetch(&pool->sleepers, 1, __ATOMIC_SEQ_CST);
            while (LOAD_SC(&pool->batch) == seen)
                pthread_cond_wait(&pool->work, &pool->lock);
            __atomic_sub_fetch(&pool->sleepers, 1, __ATOMIC_SEQ_CST);
            pthread_mutex_unlock(&pool->lock);
        }
        seen = LOAD(&pool->batch);
    }
    return NULL;
}

/* A new batch (or shutdown) is out: wake the workers that sleep */
static void wake_workers(lux_thread_pool *pool)
{
    if (LOAD_SC(&pool->sleepers) == 0)
        return;
    pthread_mutex_lock(&pool->lock);
    pthread_cond_broadcast(&pool->work);
    pthread_mutex_unlock(&pool->lock);
}

static void stop_workers(lux_thread_pool *pool)
{
    STORE(&pool->shutdown, 1);
    __atomic_add_fetch(&pool->batch, 1, __ATOMIC_SEQ_CST);
    wake_workers(pool);
    for (int i = 0; i < pool->started; i++)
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
    /* aligned to a cache line, so that each thread's indices have a line of their own */
    void *mem = NULL;
    if (posix_memalign(&mem, LINE, sizeof *pool) != 0)
        mem = NULL;
    pool = (lux_thread_pool *)mem;
    if (pool)
        memset(pool, 0, sizeof *pool);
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
    if (!pool || pool->started == 0 || count == 1 || running_job_of == pool) {
        for (i = 0; i < count; i++)
            fn(arg, i);
        return;
    }
    pthread_mutex_lock(&pool->run_lock);
    /* the last batch is over: every call counted off, so no thread reads fn or arg now */
    pool->fn = fn;
    pool->arg = arg;
    STORE(&pool->unfinished, (unsigned)count);
    for (i = 0; i < pool->threads; i++) /* thread i's own indices: i, i + T, ... below count */
        STORE(&pool->own[i].ht, HT(0, i < count ? (count - 1 - i) / pool->threads + 1 : 0));
    __atomic_add_fetch(&pool->batch, 1, __ATOMIC_SEQ_CST);
    wake_workers(pool);
    take_jobs(pool, 0);
    /* poll for as long as calls keep returning within a round of polls, then sleep */
    unsigned left;
    while ((left = LOAD(&pool->unfinished)) != 0 && spin_while(&pool->unfinished, left)) {
    }
    if (LOAD(&pool->unfinished) != 0) {
        pthread_mutex_lock(&pool->lock);
        STORE_SC(&pool->caller_sleeps, 1u);
        while (LOAD_SC(&pool->unfinished) != 0)
            pthread_cond_wait(&pool->done, &pool->lock);
        STORE_SC(&pool->caller_sleeps, 0u);
        pthread_mutex_unlock(&pool->lock);
    }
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
