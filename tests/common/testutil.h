/* Shared test helpers: checks that stay on in release builds, a seeded
 * random generator. Test data (tests/data) are at CCS_DATA_DIR, set by
 * tests/meson.build. */
#ifndef CCS_TESTUTIL_H
#define CCS_TESTUTIL_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static int tu_failures = 0;

#define CHECK(cond) do { if (!(cond)) { \
    fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    ++tu_failures; } } while (0)

#define CHECK_MSG(cond, ...) do { if (!(cond)) { \
    fprintf(stderr, "%s:%d: CHECK failed: %s: ", __FILE__, __LINE__, #cond); \
    fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); ++tu_failures; } } while (0)

#define CHECK_NEAR(a, b, tol) do { double tu_a = (a), tu_b = (b); \
    if (!(fabs(tu_a - tu_b) <= (tol))) { \
    fprintf(stderr, "%s:%d: CHECK_NEAR failed: %s = %.17g, %s = %.17g, diff %.3g > %.3g\n", \
            __FILE__, __LINE__, #a, tu_a, #b, tu_b, fabs(tu_a - tu_b), (double)(tol)); \
    ++tu_failures; } } while (0)

/* Exit status for main(): 0 when every check passed. */
#define TEST_RESULT() (tu_failures ? (fprintf(stderr, "%d check(s) failed\n", tu_failures), 1) : 0)

/* xorshift64*: deterministic across platforms. */
typedef struct tu_rng { uint64_t s; } tu_rng;
static inline uint64_t tu_next(tu_rng *r) {
    r->s ^= r->s >> 12; r->s ^= r->s << 25; r->s ^= r->s >> 27;
    return r->s * 2685821657736338717ULL;
}
/* Uniform in [0,1). */
static inline double tu_uniform(tu_rng *r) { return (double)(tu_next(r) >> 11) * (1.0 / 9007199254740992.0); }
static inline double tu_range(tu_rng *r, double lo, double hi) { return lo + (hi - lo) * tu_uniform(r); }

#endif
