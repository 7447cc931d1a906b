/* Shared by the libFuzzer targets: a little-endian byte reader over the
 * fuzz input (reads past the end give zeros, so every input decodes), and
 * FUZZ_ASSERT, which aborts (a libFuzzer finding; a failure in the replay
 * test) with the reason on stderr. Only the public headers are used. */
#ifndef CCS_FUZZ_COMMON_H
#define CCS_FUZZ_COMMON_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FUZZ_ASSERT(cond, ...) do { if (!(cond)) { \
    fprintf(stderr, "%s:%d: invariant failed: %s: ", __FILE__, __LINE__, #cond); \
    fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); abort(); } } while (0)

typedef struct fz_reader { const uint8_t *p; size_t n, at; } fz_reader;

static inline int fz_left(const fz_reader *r) { return r->at < r->n; }
static inline unsigned fz_u8(fz_reader *r) { return r->at < r->n ? r->p[r->at++] : 0u; }
static inline unsigned fz_u16(fz_reader *r) { unsigned a = fz_u8(r); return a | fz_u8(r) << 8; }
static inline uint32_t fz_u32(fz_reader *r) { uint32_t a = fz_u16(r); return a | (uint32_t)fz_u16(r) << 16; }
static inline uint64_t fz_u64(fz_reader *r) { uint64_t a = fz_u32(r); return a | (uint64_t)fz_u32(r) << 32; }
static inline double fz_raw_double(fz_reader *r) {
    uint64_t b = fz_u64(r); double d; memcpy(&d, &b, sizeof d); return d;
}

/* A parameter in [0,1] or near it: one selector byte picks the special
 * values evaluators get wrong (0, 1, denormals, 1e-300, 1 - eps, just
 * outside, NaN), a uniform 32-bit value, or raw 8 bytes. */
static inline double fz_param(fz_reader *r) {
    unsigned sel = fz_u8(r);
    switch (sel & 15u) {
    case 0: return 0.0;
    case 1: return 1.0;
    case 2: return 4.9406564584124654e-324;       /* smallest denormal */
    case 3: return 2.2250738585072009e-308;       /* largest denormal */
    case 4: return 1e-300;
    case 5: return 1.0 - 1.1102230246251565e-16;  /* 1 - eps/2 */
    case 6: return ldexp(1.0, -(int)(fz_u8(r) % 60u) - 1);  /* cell boundary */
    case 7: return ldexp((double)fz_u16(r), -(int)(fz_u8(r) & 63u) - 16);
    case 8: return -0.0;
    case 9: return 1.0000000000000002;
    case 10: return -1e-300;
    case 11: return NAN;
    case 12: return fz_raw_double(r);
    default: return (double)fz_u32(r) / 4294967295.0;
    }
}

/* Control-point coordinate: a small grid value (mutations stay sensible),
 * or raw 8 bytes (anything, including NaN and 1e308). */
static inline double fz_coord(fz_reader *r, int raw) {
    if (raw) return fz_raw_double(r);
    return (double)(int16_t)fz_u16(r) / 256.0;
}

/* A scheme from the input: bits 0-1 the rule (cc, paper, tuned, paper),
 * bits 2-4 delta from a short list or raw; bit 7 set: a rule from -1..3
 * (invalid ones included). */
static inline void fz_scheme(fz_reader *r, int *rule, double *delta) {
    unsigned b = fz_u8(r);
    static const double d[7] = {-1.0, 1.0, 0.0, 0.5, 0.75, 0.9952, 1e-17};
    static const int rules[4] = {0, 1, 2, 1};
    *rule = rules[b & 3u];
    if (b & 0x80u) *rule = (int)((b >> 5) & 3u) + ((b & 4u) ? 2 : -1);  /* -1..5 */
    b = (b >> 2) & 7u;
    *delta = b < 7 ? d[b] : fz_raw_double(r);
}

/* Whether the public header documents (rule, delta) as valid: cc and tuned
 * ignore delta; paper takes [0,1] or CCS_DELTA_DEFAULT. */
static inline int fz_scheme_valid(int rule, double delta) {
    if (rule == 0 || rule == 2) return 1;
    return rule == 1 && (delta == -1.0 || (delta >= 0.0 && delta <= 1.0));
}

static inline int fz_all_finite(const double *a, size_t n) {
    for (size_t i = 0; i < n; ++i) if (!isfinite(a[i])) return 0;
    return 1;
}

static inline int fz_any_nan(const double *a, size_t n) {
    for (size_t i = 0; i < n; ++i) if (isnan(a[i])) return 1;
    return 0;
}

/* Whether NaN derivatives are checked at max(u,v) = mx. A long campaign
 * past a known, reported finding may build with
 * -DCCS_FUZZ_SKIP_NEAR_CORNER_NAN to keep searching for new ones; CI and
 * the replay tests never do. */
static inline int fz_check_nan_at(double mx) {
#ifdef CCS_FUZZ_SKIP_NEAR_CORNER_NAN
    return mx >= ldexp(1.0, -200);
#else
    (void)mx;
    return 1;
#endif
}

static inline double fz_maxabs(const double *a, size_t n) {
    double m = 0;
    for (size_t i = 0; i < n; ++i) if (fabs(a[i]) > m) m = fabs(a[i]);
    return m;
}

/* Byte pattern written into outputs before a call, to check that an error
 * leaves them untouched. */
#define FZ_PAT 0x5A

static inline int fz_untouched(const void *p, size_t bytes) {
    const unsigned char *c = (const unsigned char *)p;
    for (size_t i = 0; i < bytes; ++i) if (c[i] != FZ_PAT) return 0;
    return 1;
}

#endif
