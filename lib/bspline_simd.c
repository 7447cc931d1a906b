/* The bicubic B-spline for P + Su + Sv of a regular patch's own 16 points,
 * or of 16 read through indices (a grid patch's ids into the positions, a
 * cell of a level net): the kernel of nearly every random sample
 * (kernel_base.h ccsk_bspline16 without second derivatives,
 * ccsk_bspline16_ids, ccsk_bspline16_at). With AVX2 on x86-64 (chosen at
 * each call from the CPU's features), each point is one xyz_ vector: the
 * four points of a
 * column are contracted along v into two vectors, the columns then along
 * u into P, Su and Sv. Every lane adds the same products in the portable
 * kernel's order, with no FMA (none is written, and ISO C mode does not
 * contract): the same bits. The fourth lane is never loaded (masked
 * loads), so no point is read past. Elsewhere the portable kernels. */
#include "kernel_base.h"

#if CCSK_SIMD_X86
#include <immintrin.h>

#define AVX2 __attribute__((target("avx2")))

/* The contraction of ccsk_bspline16_ids with point k at base + 3 IDX(k);
 * P, Su, Sv accumulate column by column, which is the portable sums'
 * left-to-right order. */
#define BSPLINE16_AVX2(IDX)                                                               \
    double Ns[4], Ds[4], Nt[4], Dt[4];                                                    \
    ccsk_basis1(s, Ns, Ds);                                                               \
    ccsk_basis1(t, Nt, Dt);                                                               \
    const __m256i m3 = _mm256_set_epi64x(0, -1, -1, -1);                                  \
    __m256d nt0 = _mm256_set1_pd(Nt[0]), nt1 = _mm256_set1_pd(Nt[1]);                     \
    __m256d nt2 = _mm256_set1_pd(Nt[2]), nt3 = _mm256_set1_pd(Nt[3]);                     \
    __m256d dt0 = _mm256_set1_pd(Dt[0]), dt1 = _mm256_set1_pd(Dt[1]);                     \
    __m256d dt2 = _mm256_set1_pd(Dt[2]), dt3 = _mm256_set1_pd(Dt[3]);                     \
    __m256d P = _mm256_setzero_pd(), U = P, V = P;                                        \
    for (int a = 0; a < 4; ++a) {                                                         \
        __m256d p0 = _mm256_maskload_pd(base + 3 * IDX(a), m3);                           \
        __m256d p1 = _mm256_maskload_pd(base + 3 * IDX(4 + a), m3);                       \
        __m256d p2 = _mm256_maskload_pd(base + 3 * IDX(8 + a), m3);                       \
        __m256d p3 = _mm256_maskload_pd(base + 3 * IDX(12 + a), m3);                      \
        __m256d q0 = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(nt0, p0),    \
            _mm256_mul_pd(nt1, p1)), _mm256_mul_pd(nt2, p2)), _mm256_mul_pd(nt3, p3));    \
        __m256d q1 = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dt0, p0),    \
            _mm256_mul_pd(dt1, p1)), _mm256_mul_pd(dt2, p2)), _mm256_mul_pd(dt3, p3));    \
        __m256d ns = _mm256_set1_pd(Ns[a]), ds = _mm256_set1_pd(Ds[a]);                   \
        if (a == 0) {                                                                     \
            P = _mm256_mul_pd(ns, q0); U = _mm256_mul_pd(ds, q0); V = _mm256_mul_pd(ns, q1); \
        } else {                                                                          \
            P = _mm256_add_pd(P, _mm256_mul_pd(ns, q0));                                  \
            U = _mm256_add_pd(U, _mm256_mul_pd(ds, q0));                                  \
            V = _mm256_add_pd(V, _mm256_mul_pd(ns, q1));                                  \
        }                                                                                 \
    }                                                                                     \
    /* Overlapping stores: each fourth lane is overwritten by the next                    \
     * output, the last by the zeroed second derivatives. */                             \
    _mm256_storeu_pd(out, P);                                                             \
    _mm256_storeu_pd(out + 3, U);                                                         \
    _mm256_storeu_pd(out + 6, V);                                                         \
    for (int k = 9; k < 18; ++k) out[k] = 0.0;

#define IDS(k) ids[k]
#define CELL(k) idx[k]
#define OWN(k) (k)

AVX2 static void ids_avx2(const double *base, const int *ids, double s, double t, double *out)
{
    BSPLINE16_AVX2(IDS)
}

AVX2 static void at_avx2(const double *base, const signed char *idx, double s, double t, double *out)
{
    BSPLINE16_AVX2(CELL)
}

AVX2 static void pts_avx2(const double *base, double s, double t, double *out)
{
    BSPLINE16_AVX2(OWN)
}

static void ids_portable(const double *base, const int *ids, double s, double t, double *out)
{
    ccsk_bspline16_ids(base, ids, s, t, out);
}

static void at_portable(const double *base, const signed char *idx, double s, double t, double *out)
{
    ccsk_bspline16_at(base, idx, s, t, out);
}

static void pts_portable(const double *base, double s, double t, double *out)
{
    ccsk_bspline16(base, s, t, CCS_WANT_P | CCS_WANT_D1, out);
}

/* The machine's choice, each call: __builtin_cpu_supports reads the
 * features libgcc's constructor found before main (a load and a test; an
 * ifunc resolver, run by the loader before the sanitizers' runtimes are
 * up, crashed ASan builds). */
#define HAS_AVX2() __builtin_cpu_supports("avx2")

void ccs__bspline16_ids(const double *base, const int *ids, double s, double t, double *out)
{
    if (HAS_AVX2()) ids_avx2(base, ids, s, t, out);
    else ids_portable(base, ids, s, t, out);
}

void ccs__bspline16_at(const double *base, const signed char *idx, double s, double t, double *out)
{
    if (HAS_AVX2()) at_avx2(base, idx, s, t, out);
    else at_portable(base, idx, s, t, out);
}

void ccs__bspline16_pts(const double *pts, double s, double t, double *out)
{
    if (HAS_AVX2()) pts_avx2(pts, s, t, out);
    else pts_portable(pts, s, t, out);
}

int ccs__bspline16_simd_level(void) { return HAS_AVX2() ? 2 : 0; }

void ccs__bspline16_variant(int level, const double *base, const int *ids, const signed char *idx, double s,
                            double t, double *out)
{
    if (level >= 2 && ids) ids_avx2(base, ids, s, t, out);
    else if (level >= 2 && idx) at_avx2(base, idx, s, t, out);
    else if (level >= 2) pts_avx2(base, s, t, out);
    else if (ids) ids_portable(base, ids, s, t, out);
    else if (idx) at_portable(base, idx, s, t, out);
    else pts_portable(base, s, t, out);
}

#else

int ccs__bspline16_simd_level(void) { return 0; }

void ccs__bspline16_variant(int level, const double *base, const int *ids, const signed char *idx, double s,
                            double t, double *out)
{
    (void)level;
    if (ids) ccsk_bspline16_ids(base, ids, s, t, out);
    else if (idx) ccsk_bspline16_at(base, idx, s, t, out);
    else ccsk_bspline16(base, s, t, CCS_WANT_P | CCS_WANT_D1, out);
}

#endif
