/* The core's own message formatter (lib/format.c) against the C library's
 * snprintf: every message format the core uses, integers at their limits,
 * truncation at every buffer size, and %g over decades, random doubles
 * and exact ties (identical text required); values within ~1e-16 of a tie
 * may differ by one unit in the last digit. */
#include "ccs_internal.h"
#include "testutil.h"

#include <float.h>
#include <limits.h>
#include <string.h>

static int same_g(double x)
{
    char a[64], b[64];
    ccs__format(a, sizeof a, "%g", x);
    snprintf(b, sizeof b, "%g", x);
    if (strcmp(a, b) == 0) return 1;
    fprintf(stderr, "%%g of %.17g: ccs '%s', libc '%s'\n", x, a, b);
    return 0;
}

/* Within one unit of the sixth significant digit of libc's text (values
 * within ~1e-16 of a rounding tie, where only exact arithmetic decides). */
static int near_g(double x, int *differ)
{
    char a[64], b[64];
    ccs__format(a, sizeof a, "%g", x);
    snprintf(b, sizeof b, "%g", x);
    if (strcmp(a, b) == 0) return 1;
    ++*differ;
    double va = strtod(a, NULL), vb = strtod(b, NULL);
    if (fabs(va - vb) <= 1.000001e-5 * fabs(vb)) return 1;
    fprintf(stderr, "%%g of %.17g: ccs '%s', libc '%s'\n", x, a, b);
    return 0;
}

int main(void)
{
    char a[200], b[200];
    /* The core's messages, with representative arguments. */
#define BOTH(...) do { \
        int na = ccs__format(a, sizeof a, __VA_ARGS__), nb = snprintf(b, sizeof b, __VA_ARGS__); \
        CHECK_MSG(na == nb && strcmp(a, b) == 0, "'%s' vs '%s'", a, b); } while (0)
    BOTH("face %d has %d vertices (at least 3 needed)", 17, 2);
    BOTH("face %d has %d vertices (at most %d)", INT_MAX, INT_MIN, 128);
    BOTH("face %d uses vertex index %d, outside [0,%d)", -1, 99, 8);
    BOTH("edge (%d,%d) is used by %d faces (face %d among them)", 3, 4, 3, 0);
    BOTH("sample %zu: (face %d, u %g, v %g) invalid", (size_t)123456789, 5, 0.25, 1.5);
    BOTH("sample %zu: (u,v) = (%g,%g) outside [0,1]^2", (size_t)-1, -0.0, 1e-300);
    BOTH("workspace of %zu bytes is too small: this mesh needs %zu", (size_t)0, (size_t)26600000);
    BOTH("%s", "invalid scheme (rule or delta)");
    BOTH("%u %lld %lld %c %% end", 4000000000u, LLONG_MIN, LLONG_MAX, 'x');
    BOTH("%g %g %g %g %g %g", NAN, INFINITY, -INFINITY, 0.0, DBL_MAX, DBL_MIN);
    BOTH("%g %g %g", 4.9406564584124654e-324, 100000.0, 999999.5);
    BOTH("%g %g %g %g", 0.0001, 0.00001, 123456.0, 1234567.0);
    /* Truncation: every size, NUL-terminated, same prefix, same count. */
    const char *fmt = "edge (%d,%d) of face %d is a boundary edge: %g";
    int full = snprintf(b, sizeof b, fmt, 12, 345, 6789, 0.125);
    for (size_t sz = 0; sz < (size_t)full + 3; ++sz) {
        char t[200];
        memset(t, 'Z', sizeof t);
        int n = ccs__format(t, sz, fmt, 12, 345, 6789, 0.125);
        CHECK(n == full);
        if (sz) {
            size_t want = sz - 1 < (size_t)full ? sz - 1 : (size_t)full;
            CHECK_MSG(strlen(t) == want && strncmp(t, b, want) == 0, "size %zu: '%s'", sz, t);
        }
        CHECK(t[sz] == 'Z');
    }
    /* %g over decades, random bit patterns and exact ties of the sixth
     * digit (x.5 in [1e5, 1e6) and binary scalings of them, still exact
     * decimal ties): the very text of libc. */
    int total = 0, bad = 0;
    for (int e = -320; e <= 308; ++e)
        for (int k = 1; k <= 9; ++k) {
            double x = k * pow(10.0, e);
            if (!isfinite(x)) continue;
            bad += !same_g(x);
            bad += !same_g(-x * 1.0000003);
            total += 2;
        }
    tu_rng r = {0x9e3779b97f4a7c15ull};
    for (int i = 0; i < 200000; ++i) {
        uint64_t bits = tu_next(&r);
        double x;
        memcpy(&x, &bits, sizeof x);
        if (!isfinite(x)) continue;
        bad += !same_g(x);
        bad += !same_g(tu_range(&r, -2.0, 2.0));
        total += 2;
    }
    for (int i = 0; i < 100000; ++i) {
        double x = (double)(100000 + 9 * i) + 0.5;
        for (int k = 0; k <= 4; ++k) { bad += !same_g(ldexp(x, -k)); ++total; }
    }
    /* Near ties: the same ties scaled by powers of ten (no longer exact). */
    int near_total = 0, near_differ = 0;
    for (int i = 0; i < 100000; ++i) {
        double x = ((double)(100000 + 9 * i) + 0.5) * pow(10.0, (double)((i % 41) - 20));
        bad += !near_g(x, &near_differ);
        ++near_total;
    }
    printf("%%g: %d values identical to libc's text (%d not); near ties: %d of %d differ in the last digit\n",
           total, bad, near_differ, near_total);
    CHECK(bad == 0);
    return TEST_RESULT();
}
