/* The core's own message formatter (lib/format.c) against the C library's
 * snprintf: every message format the core uses, integers at their limits,
 * truncation at every buffer size, and %g over decades, random doubles
 * and exact ties (identical text required); values within ~1e-16 of a tie
 * may differ by one unit in the last digit. It also reads every
 * ccs__set_error / ccs__format call in the .c files of lib/ and fails on
 * a conversion the formatter does not know (a new message must not print
 * "%.3g"). */
#include "ccs_internal.h"
#include "testutil.h"

#include <dirent.h>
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

/* The conversions of one format literal (text between the quotes, C
 * escapes left in) that ccs__vformat does not support; returns their
 * number and names the first. */
static int unsupported(const char *lit, size_t len, const char *where)
{
    static const char *const ok[] = {"%d", "%i", "%u", "%c", "%s", "%g", "%%", "%zu", "%lld"};
    int bad = 0;
    for (size_t i = 0; i < len; ++i) {
        if (lit[i] != '%') continue;
        int found = 0;
        for (size_t k = 0; k < sizeof ok / sizeof ok[0] && !found; ++k) {
            size_t n = strlen(ok[k]);
            if (i + n <= len && strncmp(lit + i, ok[k], n) == 0) { found = 1; i += n - 1; }
        }
        if (!found) {
            fprintf(stderr, "%s: unsupported conversion in \"%.*s\"\n", where, (int)len, lit);
            ++bad;
        }
    }
    return bad;
}

/* Every string literal inside the argument lists of ccs__set_error( and
 * ccs__format( calls in one source file. */
static int scan_file(const char *path, int *literals)
{
    FILE *f = fopen(path, "rb");
    if (!f) { fprintf(stderr, "%s: cannot open\n", path); return 1; }
    static char text[1 << 20];
    size_t len = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[len] = 0;
    int bad = 0;
    static const char *const calls[] = {"ccs__set_error(", "ccs__format("};
    for (size_t c = 0; c < 2; ++c)
        for (const char *p = strstr(text, calls[c]); p; p = strstr(p + 1, calls[c])) {
            const char *q = p + strlen(calls[c]);
            int depth = 1;
            while (*q && depth) {
                if (*q == '(') ++depth;
                else if (*q == ')') --depth;
                else if (*q == '\'' && q[1]) { q += q[1] == '\\' ? 3 : 2; }
                else if (*q == '"') {
                    const char *e = q + 1;
                    while (*e && *e != '"') e += (*e == '\\' && e[1]) ? 2 : 1;
                    bad += unsupported(q + 1, (size_t)(e - q - 1), path);
                    ++*literals;
                    q = e;
                }
                if (*q) ++q;
            }
        }
    return bad;
}

static void check_core_formats(void)
{
    char dir[1024], path[2048];
    snprintf(dir, sizeof dir, "%s/lib", CCS_SOURCE_DIR);
    DIR *d = opendir(dir);
    CHECK_MSG(d != NULL, "cannot list %s", dir);
    if (!d) return;
    int literals = 0, bad = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        size_t n = strlen(e->d_name);
        if (n < 3 || strcmp(e->d_name + n - 2, ".c") != 0 || strcmp(e->d_name, "gen_tables.c") == 0) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        bad += scan_file(path, &literals);
    }
    closedir(d);
    printf("core messages: %d format literals in lib/*.c, %d unsupported conversions\n", literals, bad);
    CHECK(bad == 0);
    CHECK(literals >= 20);
}

int main(void)
{
    check_core_formats();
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
