/* The base layer of the kernels written once for the C99 core and the
 * OpenCL C evaluator: the macro layer that is the only difference between
 * the compilations, and the bicubic B-spline every patch kind ends in.
 *
 *   ccsk_real   double in C (float with CCSK_C_FLOAT: the patch level of
 *               real=float builds, lib/patch_evalf.c, math through
 *               <tgmath.h> so that no double operation is left); float in
 *               OpenCL C (double with CCSK_REAL)
 *   CCSK_G      address space of surface data and tables: empty / __global
 *   CCSK_C      address space of constant tables: empty / __constant
 *   CCSK_K(x)   a real literal: x / x##f
 *   CCSK_FN     static inline
 * Pointers without a qualifier are private (stack) memory in both.
 * Self-contained: it needs only patch_layout.h (the CCS_WANT_* flags). */
#ifndef CCS_KERNEL_BASE_H
#define CCS_KERNEL_BASE_H

#include "patch_layout.h"

#ifdef __OPENCL_VERSION__
#  ifndef CCSK_REAL
#    define CCSK_REAL float
#    define CCSK_K(x) x##f
#  else
#    define CCSK_K(x) x
#  endif
#  define CCSK_G __global
#  define CCSK_C __constant
#  define CCSK_CELL_POINTS ccsk_cell_points
#else
#  ifdef CCSK_C_FLOAT
#    include <tgmath.h>
/* <tgmath.h> brings <complex.h>, whose I and complex C99 lets a program
 * undefine; the kernels have a variable named I. */
#    undef I
#    undef complex
#    define CCSK_REAL float
#    define CCSK_K(x) x##f
#  else
#    include <math.h>
#    define CCSK_REAL double
#    define CCSK_K(x) x
#  endif
#  include <string.h>
#  define CCSK_G
#  define CCSK_C
#  define CCSK_CELL_POINTS ccs__cell_points
#endif
#define CCSK_FN static inline
#ifdef __OPENCL_VERSION__
#  define FLT_OR_DBL_MAX MAXFLOAT
#  define CCSK_TINY 1e-19f
#else
#  include <float.h>
#  ifdef CCSK_C_FLOAT
#    define FLT_OR_DBL_MAX FLT_MAX
#    define CCSK_TINY 1e-19f
#  else
#    define FLT_OR_DBL_MAX DBL_MAX
#    define CCSK_TINY 1e-150
#  endif
#endif

typedef CCSK_REAL ccsk_real;

/* Normalises v in place; the zero vector (and NaN) becomes (0,0,1). A
 * length that overflows, or is so small that the squares lose precision
 * in the subnormal range (below CCSK_TINY), is rescaled by the largest
 * component first. */
CCSK_FN void ccsk_normalize3(ccsk_real *v)
{
    ccsk_real l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > CCSK_TINY && isfinite(l)) { v[0] /= l; v[1] /= l; v[2] /= l; return; }
    ccsk_real m = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
    if (l != l || !(m > CCSK_K(0.0))) { v[0] = v[1] = CCSK_K(0.0); v[2] = CCSK_K(1.0); return; }
    v[0] /= m; v[1] /= m; v[2] /= m;
    /* Now 1 <= |v| <= sqrt(3): the plain division (no recursion in CL). */
    l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= l; v[1] /= l; v[2] /= l;
}

CCSK_FN void ccsk_cross3(const ccsk_real *a, const ccsk_real *b, ccsk_real *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* 1/6 rounded: a product instead of four divisions per basis (a division
 * costs ~4x a multiply here); the basis moves by at most an ulp. */
#define CCSK_SIXTH (CCSK_K(1.0) / CCSK_K(6.0))

/* Cubic B-spline basis N_0..N_3 of docs/scheme.md §2 and its first two derivatives. */
CCSK_FN void ccsk_basis(ccsk_real t, ccsk_real *N, ccsk_real *D, ccsk_real *DD)
{
    ccsk_real t2 = t * t, t3 = t2 * t, s = CCSK_K(1.0) - t;
    N[0] = s * s * s * CCSK_SIXTH;
    N[1] = (CCSK_K(3.0) * t3 - CCSK_K(6.0) * t2 + CCSK_K(4.0)) * CCSK_SIXTH;
    N[2] = (CCSK_K(-3.0) * t3 + CCSK_K(3.0) * t2 + CCSK_K(3.0) * t + CCSK_K(1.0)) * CCSK_SIXTH;
    N[3] = t3 * CCSK_SIXTH;
    D[0] = CCSK_K(-0.5) * s * s;
    D[1] = CCSK_K(1.5) * t2 - CCSK_K(2.0) * t;
    D[2] = CCSK_K(-1.5) * t2 + t + CCSK_K(0.5);
    D[3] = CCSK_K(0.5) * t2;
    DD[0] = s;
    DD[1] = CCSK_K(3.0) * t - CCSK_K(2.0);
    DD[2] = CCSK_K(1.0) - CCSK_K(3.0) * t;
    DD[3] = t;
}

/* Cubic B-spline basis and first derivative only (the common P + Su + Sv
 * request). */
CCSK_FN void ccsk_basis1(ccsk_real t, ccsk_real *N, ccsk_real *D)
{
    ccsk_real t2 = t * t, t3 = t2 * t, s = CCSK_K(1.0) - t;
    N[0] = s * s * s * CCSK_SIXTH;
    N[1] = (CCSK_K(3.0) * t3 - CCSK_K(6.0) * t2 + CCSK_K(4.0)) * CCSK_SIXTH;
    N[2] = (CCSK_K(-3.0) * t3 + CCSK_K(3.0) * t2 + CCSK_K(3.0) * t + CCSK_K(1.0)) * CCSK_SIXTH;
    N[3] = t3 * CCSK_SIXTH;
    D[0] = CCSK_K(-0.5) * s * s;
    D[1] = CCSK_K(1.5) * t2 - CCSK_K(2.0) * t;
    D[2] = CCSK_K(-1.5) * t2 + t + CCSK_K(0.5);
    D[3] = CCSK_K(0.5) * t2;
}

/* Bicubic B-spline of 16 xyz points (row-major in v: k = 4*b + a) at (s,t):
 * out[18] = P, Ss, St, Sss, Sst, Stt (unscaled; the second derivatives
 * are 0 unless want has CCS_WANT_D2). Contracted along u first. */
CCSK_FN void ccsk_bspline16(const ccsk_real *pts, ccsk_real s, ccsk_real t, int want, ccsk_real *out)
{
    ccsk_real Ns[4], Ds[4], Nt[4], Dt[4];
    if (!(want & CCS_WANT_D2)) {
        ccsk_basis1(s, Ns, Ds);
        ccsk_basis1(t, Nt, Dt);
        /* Along v first, over the 12 contiguous reals of a row (vector
         * friendly), then along u over the 4 points of the contracted
         * rows. */
        ccsk_real q0[12], q1[12];
        for (int k = 0; k < 12; ++k) {
            q0[k] = Nt[0] * pts[k] + Nt[1] * pts[12 + k] + Nt[2] * pts[24 + k] + Nt[3] * pts[36 + k];
            q1[k] = Dt[0] * pts[k] + Dt[1] * pts[12 + k] + Dt[2] * pts[24 + k] + Dt[3] * pts[36 + k];
        }
        for (int x = 0; x < 3; ++x) {
            out[x] = Ns[0] * q0[x] + Ns[1] * q0[3 + x] + Ns[2] * q0[6 + x] + Ns[3] * q0[9 + x];
            out[3 + x] = Ds[0] * q0[x] + Ds[1] * q0[3 + x] + Ds[2] * q0[6 + x] + Ds[3] * q0[9 + x];
            out[6 + x] = Ns[0] * q1[x] + Ns[1] * q1[3 + x] + Ns[2] * q1[6 + x] + Ns[3] * q1[9 + x];
            out[9 + x] = out[12 + x] = out[15 + x] = CCSK_K(0.0);
        }
        return;
    }
    ccsk_real DDs[4], DDt[4];
    ccsk_basis(s, Ns, Ds, DDs);
    ccsk_basis(t, Nt, Dt, DDt);
    /* The same order as above, so that P, Su and Sv do not depend on
     * whether second derivatives were asked for (bit for bit). */
    ccsk_real q0[12], q1[12], q2[12];
    for (int k = 0; k < 12; ++k) {
        q0[k] = Nt[0] * pts[k] + Nt[1] * pts[12 + k] + Nt[2] * pts[24 + k] + Nt[3] * pts[36 + k];
        q1[k] = Dt[0] * pts[k] + Dt[1] * pts[12 + k] + Dt[2] * pts[24 + k] + Dt[3] * pts[36 + k];
        q2[k] = DDt[0] * pts[k] + DDt[1] * pts[12 + k] + DDt[2] * pts[24 + k] + DDt[3] * pts[36 + k];
    }
    for (int x = 0; x < 3; ++x) {
        out[x] = Ns[0] * q0[x] + Ns[1] * q0[3 + x] + Ns[2] * q0[6 + x] + Ns[3] * q0[9 + x];
        out[3 + x] = Ds[0] * q0[x] + Ds[1] * q0[3 + x] + Ds[2] * q0[6 + x] + Ds[3] * q0[9 + x];
        out[6 + x] = Ns[0] * q1[x] + Ns[1] * q1[3 + x] + Ns[2] * q1[6 + x] + Ns[3] * q1[9 + x];
        out[9 + x] = DDs[0] * q0[x] + DDs[1] * q0[3 + x] + DDs[2] * q0[6 + x] + DDs[3] * q0[9 + x];
        out[12 + x] = Ds[0] * q1[x] + Ds[1] * q1[3 + x] + Ds[2] * q1[6 + x] + Ds[3] * q1[9 + x];
        out[15 + x] = Ns[0] * q2[x] + Ns[1] * q2[3 + x] + Ns[2] * q2[6 + x] + Ns[3] * q2[9 + x];
    }
}

/* ccsk_bspline16 for P + Su + Sv on the 16 points base + 3 idx[k] of a
 * 45-point net (or a patch's own 16, idx the identity), read in place: no
 * gather copy, which on OpenCL CPU devices also keeps the points out of
 * private memory (PoCL: 1.5x faster for regular patches). */
CCSK_FN void ccsk_bspline16_at(CCSK_G const ccsk_real *base, CCSK_C const signed char *idx, ccsk_real s, ccsk_real t,
                               ccsk_real *out)
{
    ccsk_real Ns[4], Ds[4], Nt[4], Dt[4], q0[12], q1[12];
    ccsk_basis1(s, Ns, Ds);
    ccsk_basis1(t, Nt, Dt);
    /* Along v first, as ccsk_bspline16 (the same bits as its gathered
     * copy). */
    for (int a = 0; a < 4; ++a) {
        CCSK_G const ccsk_real *p0 = base + 3 * idx[a], *p1 = base + 3 * idx[4 + a];
        CCSK_G const ccsk_real *p2 = base + 3 * idx[8 + a], *p3 = base + 3 * idx[12 + a];
        for (int x = 0; x < 3; ++x) {
            q0[3 * a + x] = Nt[0] * p0[x] + Nt[1] * p1[x] + Nt[2] * p2[x] + Nt[3] * p3[x];
            q1[3 * a + x] = Dt[0] * p0[x] + Dt[1] * p1[x] + Dt[2] * p2[x] + Dt[3] * p3[x];
        }
    }
    for (int x = 0; x < 3; ++x) {
        out[x] = Ns[0] * q0[x] + Ns[1] * q0[3 + x] + Ns[2] * q0[6 + x] + Ns[3] * q0[9 + x];
        out[3 + x] = Ds[0] * q0[x] + Ds[1] * q0[3 + x] + Ds[2] * q0[6 + x] + Ds[3] * q0[9 + x];
        out[6 + x] = Ns[0] * q1[x] + Ns[1] * q1[3 + x] + Ns[2] * q1[6 + x] + Ns[3] * q1[9 + x];
        out[9 + x] = out[12 + x] = out[15 + x] = CCSK_K(0.0);
    }
}

/* ccsk_bspline16_at with the 16 points at base + 3 ids[k] (a regular
 * patch read through its grid ids, patch_layout.h), in the same order. */
CCSK_FN void ccsk_bspline16_ids(CCSK_G const ccsk_real *base, CCSK_G const int *ids, ccsk_real s, ccsk_real t,
                                ccsk_real *out)
{
    ccsk_real Ns[4], Ds[4], Nt[4], Dt[4], q0[12], q1[12];
    ccsk_basis1(s, Ns, Ds);
    ccsk_basis1(t, Nt, Dt);
    for (int a = 0; a < 4; ++a) {
        CCSK_G const ccsk_real *p0 = base + 3 * ids[a], *p1 = base + 3 * ids[4 + a];
        CCSK_G const ccsk_real *p2 = base + 3 * ids[8 + a], *p3 = base + 3 * ids[12 + a];
        for (int x = 0; x < 3; ++x) {
            q0[3 * a + x] = Nt[0] * p0[x] + Nt[1] * p1[x] + Nt[2] * p2[x] + Nt[3] * p3[x];
            q1[3 * a + x] = Dt[0] * p0[x] + Dt[1] * p1[x] + Dt[2] * p2[x] + Dt[3] * p3[x];
        }
    }
    for (int x = 0; x < 3; ++x) {
        out[x] = Ns[0] * q0[x] + Ns[1] * q0[3 + x] + Ns[2] * q0[6 + x] + Ns[3] * q0[9 + x];
        out[3 + x] = Ds[0] * q0[x] + Ds[1] * q0[3 + x] + Ds[2] * q0[6 + x] + Ds[3] * q0[9 + x];
        out[6 + x] = Ns[0] * q1[x] + Ns[1] * q1[3 + x] + Ns[2] * q1[6 + x] + Ns[3] * q1[9 + x];
        out[9 + x] = out[12 + x] = out[15 + x] = CCSK_K(0.0);
    }
}

/* The C core's kernel for P + Su + Sv (own points, or through indices):
 * lib/bspline_simd.c (AVX2 where the machine has it, the same bits) on
 * x86-64 with GCC, elsewhere (OpenCL, the float patch level, other targets
 * and compilers, -DCCS_NO_TARGET_CLONES) the portable one inline. */
#if !defined(__OPENCL_VERSION__) && !defined(CCSK_C_FLOAT) && defined(__x86_64__) && defined(__GNUC__) && \
    !defined(__clang__) && !defined(CCS_NO_TARGET_CLONES)
#  define CCSK_SIMD_X86 1
void ccs__bspline16_ids(const double *base, const int *ids, double s, double t, double *out);
void ccs__bspline16_at(const double *base, const signed char *idx, double s, double t, double *out);
void ccs__bspline16_pts(const double *pts, double s, double t, double *out);
#  define CCSK_BSPLINE16_PTS ccs__bspline16_pts
#  define CCSK_BSPLINE16_IDS ccs__bspline16_ids
#  define CCSK_BSPLINE16_AT ccs__bspline16_at
#else
#  define CCSK_SIMD_X86 0
#  define CCSK_BSPLINE16_PTS(p, s, t, o) ccsk_bspline16(p, s, t, CCS_WANT_P | CCS_WANT_D1, o)
#  define CCSK_BSPLINE16_IDS ccsk_bspline16_ids
#  define CCSK_BSPLINE16_AT ccsk_bspline16_at
#endif

#ifndef __OPENCL_VERSION__
/* For tests: the SIMD level the loader chose (2: AVX2, 0: portable), and
 * the kernel of a given level (through ids, or idx when ids is NULL, or
 * on base's own 16 points when both are). */
int ccs__bspline16_simd_level(void);
void ccs__bspline16_variant(int level, const double *base, const int *ids, const signed char *idx, double s,
                            double t, double *out);
#endif

#ifdef __OPENCL_VERSION__
/* A regular patch's 16 points in their own order, for ccsk_bspline16_at. */
__constant signed char ccsk_identity16[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
#endif

/* x * 2^e for 0 <= e < 64 (exact): cheaper than ldexp's library call. */
CCSK_FN ccsk_real ccsk_pow2(int e) { return (ccsk_real)(1ull << e); }

CCSK_FN void ccsk_scale_out(ccsk_real *out, ccsk_real d1, ccsk_real d2, int want)
{
    for (int k = 3; k < 9; ++k) out[k] *= d1;
    if (want & CCS_WANT_D2)
        for (int k = 9; k < 18; ++k) out[k] *= d2;
}

#endif
