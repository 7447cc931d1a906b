/* The SIMD bicubic kernel (lib/bspline_simd.c) against the portable one
 * (kernel_base.h ccsk_bspline16_ids / _at), bit for bit: random points
 * and indices, (s,t) on a grid with the edges 0 and 1, values near 2^-40
 * and near 1, coordinates of mixed magnitude; read through grid ids and
 * through the level-net cells, and a regular patch's own 16 points. The point buffers are exactly sized
 * (malloc), so that a read past the last point shows under valgrind and
 * ASan. The portable kernel itself is checked against the textbook
 * B-spline by test_bspline and the surface tests. Also: the kernel the
 * loader chose is the one reported. Without AVX2 (or off x86-64 Linux/GCC)
 * the test reports itself skipped (exit 77). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kernel_base.h"

extern const signed char ccs__cell_points[4][4][16];

static unsigned long long rng = 88172645463325252ull;
static double urand(void)
{
    rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static int fails = 0;

static void check(int level, const double *base, const int *ids, const signed char *idx, double s, double t,
                  const char *what)
{
    double ref[18], got[18];
    ccs__bspline16_variant(0, base, ids, idx, s, t, ref);
    ccs__bspline16_variant(level, base, ids, idx, s, t, got);
    if (memcmp(ref, got, sizeof ref) != 0 && fails++ < 10) {
        for (int k = 0; k < 18; ++k)
            if (memcmp(ref + k, got + k, sizeof(double)) != 0) {
                fprintf(stderr, "%s (s,t) = (%.17g, %.17g): out[%d] %.17g, portable %.17g\n", what, s, t, k, got[k],
                        ref[k]);
                break;
            }
    }
}

int main(void)
{
    int level = ccs__bspline16_simd_level();
    const int npts = 2000;
    double *pos = malloc(sizeof(double) * 3 * npts), *net = malloc(sizeof(double) * 3 * 45);
    int *ids = malloc(sizeof(int) * 16 * 64);
    if (!pos || !net || !ids) return 1;
    for (int i = 0; i < 3 * npts; ++i) pos[i] = (urand() - 0.5) * pow(10.0, (double)(i % 7) - 3.0);
    for (int i = 0; i < 3 * 45; ++i) net[i] = urand() * 4.0 - 2.0;
    for (int i = 0; i < 16 * 64; ++i) ids[i] = (int)(urand() * npts);
    ids[15] = npts - 1;  /* the buffer's last point */
    const double edge[] = {0.0, 0x1p-40, 1e-9, 0.25, 0.5, 0.75, 1.0 - 0x1p-40, 1.0};
    const int ne = (int)(sizeof edge / sizeof edge[0]);
    long checks = 0;
    for (int p = 0; p < 64; ++p) {
        for (int i = 0; i < ne; ++i)
            for (int j = 0; j < ne; ++j, ++checks) check(level, pos, ids + 16 * p, NULL, edge[i], edge[j], "ids");
        for (int r = 0; r < 200; ++r, ++checks) check(level, pos, ids + 16 * p, NULL, urand(), urand(), "ids");
    }
    /* A regular patch's own 16 points: the last 48 of the buffer. */
    for (int i = 0; i < ne; ++i)
        for (int j = 0; j < ne; ++j, ++checks) check(level, pos + 3 * (npts - 16), NULL, NULL, edge[i], edge[j], "own");
    for (int r = 0; r < 2000; ++r, ++checks) check(level, pos + 3 * (npts - 16), NULL, NULL, urand(), urand(), "own");
    for (int cv = 0; cv < 4; ++cv)
        for (int cu = 0; cu < 4; ++cu) {
            const signed char *idx = ccs__cell_points[cv][cu];
            if (idx[0] < 0) continue;  /* the inner cells are the next level's */
            for (int i = 0; i < ne; ++i)
                for (int j = 0; j < ne; ++j, ++checks) check(level, net, NULL, idx, edge[i], edge[j], "cell");
            for (int r = 0; r < 200; ++r, ++checks) check(level, net, NULL, idx, urand(), urand(), "cell");
        }
    /* The loader's choice is the reported level's kernel. */
    for (int r = 0; r < 100; ++r, ++checks) {
        double s = urand(), t = urand(), want[18], got[18];
        ccs__bspline16_variant(level, pos, ids + 16 * (r % 64), NULL, s, t, want);
#if CCSK_SIMD_X86
        ccs__bspline16_ids(pos, ids + 16 * (r % 64), s, t, got);
#else
        ccsk_bspline16_ids(pos, ids + 16 * (r % 64), s, t, got);
#endif
        if (memcmp(want, got, sizeof want) != 0 && fails++ < 10) fprintf(stderr, "dispatched kernel differs\n");
    }
    free(pos); free(net); free(ids);
    if (level == 0) {
        printf("SIMD kernel: not available here (the portable kernel only): skipped\n");
        return 77;
    }
    printf("%ld checks at SIMD level %d against the portable kernel: %d differ\n", checks, level, fails);
    return fails ? 1 : 0;
}
