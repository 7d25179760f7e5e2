/* lux-bench-handover: how long the machine's first two CPUs take to hand a cache line to each
 * other, as a round trip (CPU 0 writes, CPU 1 sees it and writes back, CPU 0 sees that).
 *
 * On a virtual machine the two vCPUs may sit on one host core's cache or on two that only meet
 * across the host's interconnect, and that changes from one minute to the next: every 2-thread
 * figure moves with it (session 17: llvmpipe's S1 1020 or 680 frames/s, lux's 2-thread S3 827 or
 * 755), so bench/run.py prints this beside each repetition. Median of --samples samples of
 * --rounds round trips each, in nanoseconds:
 *
 *   handover round trip ns: X
 *
 * usage: lux-bench-handover [--rounds N] [--samples N]; exit 1 when two CPUs cannot be used.
 */
#define _GNU_SOURCE /* pthread_setaffinity_np, CPU_SET */
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_SAMPLES 101

/* the bounced word on a 64-byte line of its own: 0 = CPU 0's turn to write 1, 1 = CPU 1's turn */
static struct {
    unsigned turn;
    char pad[64 - sizeof(unsigned)];
} line __attribute__((aligned(64)));
static long g_rounds = 20000;
static int g_cpu[2];

static int pin(int cpu)
{
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET((size_t)cpu, &set);
    return pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

static void *answer(void *arg)
{
    long n = *(const long *)arg;
    /* on a failed pin still answer every round (the other side waits for each), then say so */
    int unpinned = pin(g_cpu[1]) != 0;
    for (long i = 0; i < n; i++) {
        while (__atomic_load_n(&line.turn, __ATOMIC_ACQUIRE) != 1) {}
        __atomic_store_n(&line.turn, 0, __ATOMIC_RELEASE);
    }
    return unpinned ? (void *)&line : NULL;
}

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

/* One sample: ns per round trip over n rounds; < 0 if the helper thread failed. */
static double sample(long n)
{
    pthread_t t;
    void *rc = NULL;
    __atomic_store_n(&line.turn, 0, __ATOMIC_RELEASE);
    if (pthread_create(&t, NULL, answer, &n) != 0) return -1;
    double t0 = now_ns();
    for (long i = 0; i < n; i++) {
        __atomic_store_n(&line.turn, 1, __ATOMIC_RELEASE);
        while (__atomic_load_n(&line.turn, __ATOMIC_ACQUIRE) != 0) {}
    }
    double t1 = now_ns();
    pthread_join(t, &rc);
    return rc ? -1 : (t1 - t0) / (double)n;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    int samples = 7;
    for (int i = 1; i < argc; i++) {
        char *end = NULL;
        long v = i + 1 < argc ? strtol(argv[i + 1], &end, 10) : 0;
        int ok = end && *end == '\0' && v > 0;
        if (strcmp(argv[i], "--rounds") == 0 && ok && v <= 100000000L) g_rounds = v, i++;
        else if (strcmp(argv[i], "--samples") == 0 && ok && v <= MAX_SAMPLES) samples = (int)v, i++;
        else {
            fprintf(stderr, "usage: lux-bench-handover [--rounds 1..100000000] [--samples 1..%d]\n", MAX_SAMPLES);
            return 2;
        }
    }
    /* the first two CPUs this process may use */
    cpu_set_t allowed;
    int found = 0;
    if (sched_getaffinity(0, sizeof allowed, &allowed) == 0)
        for (int c = 0; c < CPU_SETSIZE && found < 2; c++)
            if (CPU_ISSET((size_t)c, &allowed)) g_cpu[found++] = c;
    if (found < 2 || pin(g_cpu[0]) != 0) {
        fprintf(stderr, "lux-bench-handover: needs two CPUs (found %d)\n", found);
        return 1;
    }
    double s[MAX_SAMPLES];
    sample(g_rounds / 10 + 1); /* warm-up */
    for (int i = 0; i < samples; i++) {
        s[i] = sample(g_rounds);
        if (s[i] < 0) {
            fprintf(stderr, "lux-bench-handover: the thread on CPU %d failed\n", g_cpu[1]);
            return 1;
        }
    }
    qsort(s, (size_t)samples, sizeof s[0], cmp_double);
    printf("cpus: %d %d\n", g_cpu[0], g_cpu[1]);
    printf("handover round trip ns: %.0f\n", s[samples / 2]);
    return 0;
}
