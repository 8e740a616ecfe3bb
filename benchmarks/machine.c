/* What one core of this machine does per element: the throughputs the limit estimates of
 * benchmarks/README.md are made of. Built and run by benchmarks/machine.py (gcc -O3
 * -march=native, the kernels' flags), which prints them; nothing here is timed by a test.
 *
 * Each line: the best of several passes over arrays that stay in the L1/L2 cache, in ns
 * per element (the loops vectorize as the kernels' pose loops do, with libmvec's vector
 * tan, atan2, acos and cos), and the memory write rates: fresh memory (mmap'ed for each
 * pass: page faults and the OS's zeroing) and warm memory (the same buffer again), with
 * regular and with non-temporal stores.
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((simd("notinbranch"))) double atan2(double, double);
__attribute__((simd("notinbranch"))) double tan(double);
__attribute__((simd("notinbranch"))) double acos(double);
__attribute__((simd("notinbranch"))) double cos(double);
#endif

#define N 4096
#define PASSES 2000
static double a[N], b[N], c[N], y[N];

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

#define PROBE(name, expr)                                                              \
    {                                                                                  \
        double best = 1e30;                                                            \
        for (int rep = 0; rep < 5; rep++) {                                            \
            double t0 = now();                                                         \
            for (int p = 0; p < PASSES; p++) {                                         \
                for (int i = 0; i < N; i++) y[i] = (expr);                             \
                __asm__ volatile("" : : "r"(y) : "memory");                            \
            }                                                                          \
            double t = (now() - t0) / ((double)PASSES * N);                            \
            if (t < best) best = t;                                                    \
        }                                                                              \
        printf("%s %.4f\n", name, best * 1e9);                                         \
    }

static void write_regular(double *dst, size_t n)
{
    for (size_t i = 0; i < n; i++) dst[i] = (double)i;
}

static void write_streaming(double *dst, size_t n)
{
#if defined(__SSE2__)
    for (size_t i = 0; i + 1 < n; i += 2) _mm_stream_pd(dst + i, _mm_set_pd(i + 1.0, (double)i));
    _mm_sfence();
#else
    write_regular(dst, n);
#endif
}

static void memory(const char *name, void (*write)(double *, size_t), int fresh)
{
    const size_t bytes = (size_t)64 << 20, n = bytes / sizeof(double);
    double best = 1e30;
    double *warm = NULL;
    if (!fresh) {
        warm = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (warm == MAP_FAILED) return;
        write(warm, n);
    }
    for (int rep = 0; rep < 5; rep++) {
        double t0 = now();
        double *dst = warm;
        if (fresh) {
            dst = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
            if (dst == MAP_FAILED) return;
        }
        write(dst, n);
        double t = now() - t0;
        if (fresh) munmap(dst, bytes);
        if (t < best) best = t;
    }
    if (warm) munmap(warm, bytes);
    printf("%s %.2f\n", name, bytes / best / 1e9);
}

int main(void)
{
    for (int i = 0; i < N; i++) {
        a[i] = 0.3 + 0.5 * i / N;
        b[i] = 1.1 + 0.7 * i / N;
        c[i] = -0.2 + 0.4 * i / N;
    }
    PROBE("fma_ns", a[i] * b[i] + c[i])
    PROBE("div_ns", a[i] / b[i])
    PROBE("sqrt_ns", sqrt(b[i]))
    PROBE("tan_ns", tan(a[i]))
    PROBE("atan2_ns", atan2(a[i], b[i]))
    PROBE("acos_ns", acos(c[i]))
    PROBE("cos_ns", cos(a[i]))
    memory("write_fresh_GBps", write_regular, 1);
    memory("write_warm_GBps", write_regular, 0);
    memory("stream_fresh_GBps", write_streaming, 1);
    memory("stream_warm_GBps", write_streaming, 0);
    return 0;
}
