/* dual_core: see dual_core.h. */
#include "dual_core.h"

/* A full barrier: the other core sees every store before it sees the next (GCC's builtin: dmb on
 * Armv6-M and v7-M, fence on RISC-V, memw on Xtensa, mfence on x86-64). */
#ifndef LUX_DUAL_FENCE
#define LUX_DUAL_FENCE() __sync_synchronize()
#define LUX_DUAL_ATOMIC 1
#endif
#ifndef LUX_DUAL_IDLE
#define LUX_DUAL_IDLE() ((void)0)
#endif
#ifndef LUX_DUAL_WAKE
#define LUX_DUAL_WAKE() ((void)0)
#endif

/* The words one core writes while the other reads them: a word load followed by the barrier, the
 * barrier followed by a word store. GCC's atomic builtins compile to exactly that (ldr + dmb,
 * dmb + str on Arm, lw + fence / fence + sw on rv32imc: no exclusive or AMO instruction, no
 * library call) and also tell the C memory model, and ThreadSanitizer in the host test, that the
 * words hand the batch over; plain volatile accesses would be a data race there. With a
 * LUX_DUAL_FENCE of the caller's, its barrier around volatile accesses. */
static uint32_t get(const volatile uint32_t *p)
{
#ifdef LUX_DUAL_ATOMIC
    return __atomic_load_n(p, __ATOMIC_ACQUIRE);
#else
    uint32_t v = *p;
    LUX_DUAL_FENCE();
    return v;
#endif
}

static void put(volatile uint32_t *p, uint32_t v)
{
#ifdef LUX_DUAL_ATOMIC
    __atomic_store_n(p, v, __ATOMIC_RELEASE);
#else
    LUX_DUAL_FENCE();
    *p = v;
#endif
}

void lux_dual_core_init(lux_dual_core *dc)
{
    dc->posted = dc->done = 0;
    dc->quit = 0;
    dc->busy = 0;
    dc->fn = 0;
    dc->arg = 0;
    dc->count = 0;
    LUX_DUAL_FENCE();
}

void lux_dual_core_run(void *runner, lux_job_fn fn, void *arg, int count)
{
    lux_dual_core *dc = (lux_dual_core *)runner;
    if (count <= 0) return;
    /* count 1: nothing for core 1; busy: a job of the batch in flight (on either core) runs a
     * batch of its own, which runs on that core alone (posting it would overwrite the batch core 1
     * is reading, and its waits would never end) */
    if (count == 1 || dc->busy) {
        for (int i = 0; i < count; i++) fn(arg, i);
        return;
    }
    dc->busy = 1;
    dc->fn = fn;
    dc->arg = arg;
    dc->count = count;
    uint32_t batch = dc->posted + 1u;
    put(&dc->posted, batch); /* the batch is written before its number */
    LUX_DUAL_WAKE();
    for (unsigned i = 0; i < (unsigned)count; i++)
        if (lux_dual_core_side(i) == 0) fn(arg, (int)i);
    while (get(&dc->done) != batch) LUX_DUAL_IDLE(); /* core 1's results are seen after it */
    dc->busy = 0;
}

void lux_dual_core_worker(lux_dual_core *dc)
{
    /* from the last batch done, not the last posted: a core started late still runs a batch
     * posted before it looked (core 0 waits for each batch before it posts the next) */
    uint32_t seen = dc->done, posted;
    for (;;) {
        while ((posted = get(&dc->posted)) == seen) { /* the batch after its number */
            if (get(&dc->quit)) return;
            LUX_DUAL_IDLE();
        }
        seen = posted;
        lux_job_fn fn = dc->fn;
        void *arg = dc->arg;
        int count = dc->count;
        for (unsigned i = 1; i < (unsigned)count; i++)
            if (lux_dual_core_side(i) == 1) fn(arg, (int)i);
        put(&dc->done, seen); /* the results before the word that says so */
        LUX_DUAL_WAKE();
    }
}

void lux_dual_core_stop(lux_dual_core *dc)
{
    put(&dc->quit, 1);
    LUX_DUAL_WAKE();
}

lux_jobs lux_dual_core_jobs(lux_dual_core *dc)
{
    lux_jobs j;
    j.run = lux_dual_core_run;
    j.runner = dc;
    j.threads = 2;
    return j;
}
