/* dual_core: a lux job runner (lux_desc.jobs) for a microcontroller with two cores that share RAM
 * without caches between them: the RP2040's two Cortex-M0+, an ESP32's two cores (for its
 * cached external RAM, use internal RAM for the context and work area). No atomic instruction is
 * needed (a Cortex-M0+ has no exclusive loads): each batch of jobs is split statically, core 0
 * (the caller of lux_finish / the draws) takes jobs 0, 3, 4, 7, 8, ... and core 1 jobs 1, 2, 5,
 * 6, ... (lux_dual_core_side: in pairs that alternate, ABBA, so that a cost that grows or falls
 * along a draw's parts, as it does along a mesh sorted for vertex locality, splits evenly; plain
 * even and odd jobs would give one core the larger of every pair); the same index lands on the
 * same core every frame, as lux's home indices ask (lux.h, lux_jobs). Two words hand batches over: `posted` (written by core 0 only) and `done` (by core 1
 * only), each a batch number, with a full memory barrier around them. A job that runs a batch
 * itself (on either core) gets it run on its own core alone, every job once.
 *
 *   static lux_dual_core dc;                    // in RAM both cores reach
 *   lux_dual_core_init(&dc);
 *   start core 1 on lux_dual_core_worker(&dc)   // Pico SDK: multicore_launch_core1(entry) with
 *                                               // static void entry(void) { lux_dual_core_worker(&dc); }
 *   desc.jobs = lux_dual_core_jobs(&dc);        // { lux_dual_core_run, &dc, 2 }
 *   ... lux_init, frames ...
 *   lux_dual_core_stop(&dc);                    // core 1's loop returns
 *
 * Core 1 spins between batches (LUX_DUAL_IDLE(), empty by default; define it as __WFE() with
 * __DSB(); __SEV() in LUX_DUAL_WAKE() on Arm to sleep instead: the DSB makes the word stored just
 * before visible before the event, else the other core may wake, still read the old word and
 * sleep again for good). Outside the core library: lux itself never
 * starts a core. Tested on the host with a thread standing in for core 1
 * (tests/render/test_dual_core.c); compiled for every cross target by `make cross`. */
#ifndef LUX_DUAL_CORE_H
#define LUX_DUAL_CORE_H

#include <stdint.h>

#include "lux/lux.h"

typedef struct lux_dual_core {
    volatile uint32_t posted; /* number of the last batch core 0 handed over */
    volatile uint32_t done;   /* number of the last batch core 1 finished */
    volatile uint32_t quit;
    int busy;                 /* core 0 has a batch in flight (written by core 0 only) */
    lux_job_fn fn;            /* the posted batch */
    void *arg;
    int count;
} lux_dual_core;

void lux_dual_core_init(lux_dual_core *dc);
/* lux_jobs.run: `runner` is a lux_dual_core. Runs on core 0; returns when both halves are done. */
void lux_dual_core_run(void *runner, lux_job_fn fn, void *arg, int count);
/* The core (0 or 1) that runs job i of a batch of more than one job: 0, 1, 1, 0, 0, 1, 1, 0, ... */
static inline int lux_dual_core_side(unsigned i) { return (int)((i ^ (i >> 1)) & 1u); }
/* Core 1's loop: runs its jobs (lux_dual_core_side) of every batch posted, until lux_dual_core_stop. */
void lux_dual_core_worker(lux_dual_core *dc);
/* Ends core 1's loop (from core 0, between batches). */
void lux_dual_core_stop(lux_dual_core *dc);
lux_jobs lux_dual_core_jobs(lux_dual_core *dc);

#endif
