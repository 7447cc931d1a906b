/* The memory bound of random evaluation on this machine: no evaluator, only
 * the reads. Each "sample" reads one random block of `bytes` contiguous
 * bytes (one double per 64-byte line) from a set of `mb` MiB, the next
 * blocks prefetched 16 samples ahead as the evaluators do. A random sample
 * of the benchmark meshes reads 6-7 lines (a regular patch's 384 bytes in
 * double, 192 in float) to ~9 (the rows of a cell in an EV patch's level
 * net), from 4.5-20 MB (double, bench_eval) or 2.3-11 MB (float,
 * bench_cl), so these rates are what the evaluators could reach if their
 * arithmetic cost nothing. Run on a quiet machine; the last line is
 *   gather_per_s_1thread=<x> gather_per_s_threads=<y>
 * Run: build/tests/bench/bench_gather [mb] [bytes] [threads] */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define SAMPLES 8000000u
#define AHEAD 16

#if defined(__GNUC__) || defined(__clang__)
#  define PREFETCH(p) __builtin_prefetch((const void *)(p), 0, 3)
#else
#  define PREFETCH(p) ((void)(p))
#endif

typedef struct job {
    const double *set;
    const uint32_t *block;  /* block index per sample */
    size_t lines;           /* 64-byte lines per block */
    double sum;             /* keeps the reads alive */
} job;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void *run(void *arg)
{
    job *j = (job *)arg;
    size_t step = 8 * j->lines; /* doubles per block */
    double s = 0.0;
    for (size_t i = 0; i < SAMPLES; ++i) {
        if (i + AHEAD < SAMPLES) {
            const double *q = j->set + (size_t)j->block[i + AHEAD] * step;
            for (size_t l = 0; l < j->lines; ++l) PREFETCH(q + 8 * l);
        }
        const double *p = j->set + (size_t)j->block[i] * step;
        for (size_t l = 0; l < j->lines; ++l) s += p[8 * l];
    }
    j->sum = s;
    return NULL;
}

/* Best of 3 passes over SAMPLES samples on each of `threads` threads (each
 * its own random sequence over the one shared set): samples per second in
 * all. */
static double measure(const double *set, uint32_t **block, size_t lines, int threads, double *sink)
{
    double best = 1e300;
    job jobs[64];
    pthread_t tid[64];
    for (int r = 0; r < 3; ++r) {
        double t = now();
        for (int k = 0; k < threads; ++k) {
            jobs[k].set = set; jobs[k].block = block[k]; jobs[k].lines = lines; jobs[k].sum = 0.0;
            if (pthread_create(&tid[k], NULL, run, &jobs[k]) != 0) { fprintf(stderr, "pthread_create failed\n"); exit(1); }
        }
        for (int k = 0; k < threads; ++k) { pthread_join(tid[k], NULL); *sink += jobs[k].sum; }
        t = now() - t;
        if (t < best) best = t;
    }
    return (double)SAMPLES * threads / best;
}

int main(int argc, char **argv)
{
    double mb = argc > 1 ? atof(argv[1]) : 20.0;
    size_t bytes = argc > 2 ? (size_t)atol(argv[2]) : 512;
    int threads = argc > 3 ? atoi(argv[3]) : 2;
    if (!(mb > 0.0) || bytes < 64 || threads < 1 || threads > 64) {
        fprintf(stderr, "usage: bench_gather [mb > 0] [bytes >= 64] [threads 1..64]\n");
        return 2;
    }
    size_t lines = (bytes + 63) / 64;
    size_t total = (size_t)(mb * 1048576.0);
    size_t blocks = total / (64 * lines);
    if (blocks < 1) blocks = 1;
    double *set = malloc(blocks * 64 * lines);
    uint32_t *block[64];
    if (!set) { fprintf(stderr, "out of memory\n"); return 1; }
    for (size_t i = 0; i < blocks * 8 * lines; ++i) set[i] = (double)((i >> 3) & 7);
    uint64_t x = 0x9E3779B97F4A7C15ull;
    for (int k = 0; k < threads; ++k) {
        block[k] = malloc(sizeof(uint32_t) * SAMPLES);
        if (!block[k]) { fprintf(stderr, "out of memory\n"); return 1; }
        for (size_t i = 0; i < SAMPLES; ++i) {
            x ^= x << 13; x ^= x >> 7; x ^= x << 17;
            block[k][i] = (uint32_t)(x % blocks);
        }
    }
    double sink = 0.0;
    double one = measure(set, block, lines, 1, &sink);
    double all = threads > 1 ? measure(set, block, lines, threads, &sink) : one;
    printf("bench_gather: random %zu-byte reads (%zu lines) from %.1f MiB, prefetched %d ahead\n", lines * 64, lines,
           (double)(blocks * 64 * lines) / 1048576.0, AHEAD);
    printf("  1 thread: %.1f M reads/s; %d threads: %.1f M reads/s (sink %g)\n", one / 1e6, threads, all / 1e6, sink);
    printf("gather_per_s_1thread=%.4g gather_per_s_threads=%.4g\n", one, all);
    for (int k = 0; k < threads; ++k) free(block[k]);
    free(set);
    return 0;
}
