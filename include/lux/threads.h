/* lux_threads: a pthreads job runner for lux_desc.jobs (outside the core: needs pthreads).
 *
 *   lux_thread_pool *pool = lux_thread_pool_create(0, err, sizeof err);   // 0: one per online CPU
 *   desc.jobs = lux_thread_pool_jobs(pool);
 *   ... lux_init, render many frames ...
 *   lux_thread_pool_destroy(pool);
 *
 * A pool of N threads is the calling thread plus N - 1 workers, created once by
 * lux_thread_pool_create and kept waiting between runs (polling for 0.3 ms, then on a condition
 * variable: a busy core for that long after each run, which a renderer's next batch usually ends): no thread is created per frame or per run. lux_thread_pool_run(pool, fn, arg, count)
 * calls fn(arg, i) exactly once for every i in 0..count-1, on the caller and the workers, and
 * returns when all calls have returned. Thread t of N (the caller is 0) takes its own indices t,
 * t + N, t + 2N, ... one at a time, then the last ones left by the thread with most left: the same
 * index lands on the same thread from run to run (its data stays in that core's cache), and long
 * and short jobs still balance.
 *
 * Rules: a job that calls lux_thread_pool_run on its own pool gets that batch run on its own
 * thread, every job once (with GCC or Clang, which have thread-local storage; elsewhere it must
 * not, since waiting for the pool from inside one of its jobs would never end).
 * Runs from several threads on one pool are serialised. Link with liblux_threads.a and -pthread.
 */
#ifndef LUX_THREADS_H
#define LUX_THREADS_H

#include <stddef.h>

#include "lux/lux.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most threads a pool has (the caller included): as many as lux_init accepts. */
#define LUX_THREADS_MAX LUX_MAX_THREADS

typedef struct lux_thread_pool lux_thread_pool;

/* Online CPUs (sysconf(_SC_NPROCESSORS_ONLN)), or fewer if the process may run on fewer (Linux:
 * sched_getaffinity, as set by taskset or a cpuset), at least 1, at most LUX_THREADS_MAX. */
int lux_thread_cpu_count(void);

/* A pool of `threads` threads (1..LUX_THREADS_MAX; 0 = lux_thread_cpu_count()). A pool of 1 runs
 * every job on the caller and starts no thread. The workers block every signal (signals go to the
 * program's own threads) but those of a fault (SIGSEGV, SIGBUS, SIGFPE, SIGILL). NULL and a message in err (may be NULL) when the count is out of range or
 * the system refuses memory or threads. */
lux_thread_pool *lux_thread_pool_create(int threads, char *err, size_t err_size);

/* Stop and join the workers and free the pool. NULL is ignored. Not while a run is in progress. */
void lux_thread_pool_destroy(lux_thread_pool *pool);

/* How many threads the pool runs at once (the caller included). */
int lux_thread_pool_threads(const lux_thread_pool *pool);

/* The lux_jobs run function: `runner` is a lux_thread_pool. count <= 0 does nothing. */
void lux_thread_pool_run(void *runner, lux_job_fn fn, void *arg, int count);

/* A lux_jobs for desc.jobs: { lux_thread_pool_run, pool, lux_thread_pool_threads(pool) }. */
lux_jobs lux_thread_pool_jobs(lux_thread_pool *pool);

#ifdef __cplusplus
}
#endif
#endif /* LUX_THREADS_H */
