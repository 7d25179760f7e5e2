/* dual_core: see dual_core.h. */
#include "dual_core.h"

/* A full barrier: the other core sees every store before it sees the next (GCC's builtin: dmb on
 * Armv6-M and v7-M, fence on RISC-V, mfence on x86-64). */
#ifndef LUX_DUAL_FENCE
#define LUX_DUAL_FENCE() __sync_synchronize()
#endif
#ifndef LUX_DUAL_IDLE
#define LUX_DUAL_IDLE() ((void)0)
#endif
#ifndef LUX_DUAL_WAKE
#define LUX_DUAL_WAKE() ((void)0)
#endif

void lux_dual_core_init(lux_dual_core *dc)
{
    dc->posted = dc->done = 0;
    dc->quit = 0;
    dc->fn = 0;
    dc->arg = 0;
    dc->count = 0;
    LUX_DUAL_FENCE();
}

void lux_dual_core_run(void *runner, lux_job_fn fn, void *arg, int count)
{
    lux_dual_core *dc = (lux_dual_core *)runner;
    if (count <= 0) return;
    if (count == 1) { fn(arg, 0); return; } /* nothing for core 1 */
    dc->fn = fn;
    dc->arg = arg;
    dc->count = count;
    uint32_t batch = dc->posted + 1u;
    LUX_DUAL_FENCE(); /* the batch is written before its number */
    dc->posted = batch;
    LUX_DUAL_WAKE();
    for (int i = 0; i < count; i += 2) fn(arg, i);
    while (dc->done != batch) LUX_DUAL_IDLE();
    LUX_DUAL_FENCE(); /* core 1's results are seen before what core 0 does next */
}

void lux_dual_core_worker(lux_dual_core *dc)
{
    /* from the last batch done, not the last posted: a core started late still runs a batch
     * posted before it looked (core 0 waits for each batch before it posts the next) */
    uint32_t seen = dc->done;
    for (;;) {
        while (dc->posted == seen) {
            if (dc->quit) return;
            LUX_DUAL_IDLE();
        }
        seen = dc->posted;
        LUX_DUAL_FENCE(); /* the batch after its number */
        lux_job_fn fn = dc->fn;
        void *arg = dc->arg;
        int count = dc->count;
        for (int i = 1; i < count; i += 2) fn(arg, i);
        LUX_DUAL_FENCE(); /* the results before the word that says so */
        dc->done = seen;
        LUX_DUAL_WAKE();
    }
}

void lux_dual_core_stop(lux_dual_core *dc)
{
    LUX_DUAL_FENCE();
    dc->quit = 1;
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
