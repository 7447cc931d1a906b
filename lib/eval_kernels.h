/* Evaluation kernels written once for the C99 core and the OpenCL C batch
 * evaluator (docs/scheme.md §2, §3, §4, §9; Stam 1998, "Exact Evaluation of
 * Catmull-Clark Subdivision Surfaces at Arbitrary Parameter Values", for the
 * eigen-basis method; the layout follows OpenSubdiv's osd/patchBasis.h,
 * which is shared the same way).
 *
 * A regular patch is a bicubic B-spline. An extraordinary patch is located
 * in its level-m ring of 12 B-spline subpatches; levels 1 and 2 use the
 * 45-point nets the surface build stores, levels m >= 2 of a bare patch and
 * m >= 3 of a surface the eigen expansion
 *     ctrl_b = sum_j lambda_j^(m-2) Phi_bj c_j,   c = Proj G.
 * Powers are taken relative to the largest |lambda_j| (j >= 1) so that
 * neither lambda^m nor the 2^m derivative scale under- or overflows before
 * they meet, and the lambda = 1 term is left out of derivatives (docs/scheme.md §4
 * Numerics).
 *
 * The macro layer (the only difference between the compilations):
 *   ccsk_real   double in C (float with CCSK_C_FLOAT: the patch level of
 *               real=float builds, lib/patch_evalf.c, math through
 *               <tgmath.h> so that no double operation is left); float in
 *               OpenCL C (double with CCSK_REAL)
 *   CCSK_G      address space of surface data and tables: empty / __global
 *   CCSK_C      address space of constant tables: empty / __constant
 *   CCSK_K(x)   a real literal: x / x##f
 *   CCSK_FN     static inline
 * Pointers without a qualifier are private (stack) memory in both.
 *
 * In C this file is included after ccs_internal.h and surface.h. For
 * OpenCL the build (opencl/cl_embed.c) prepends the #defines it needs
 * (CCS_NET45, CCS_WANT_*, CCS_EV_*, the cell point table) and embeds it,
 * followed by opencl/ccs_eval.cl, as a string in the OpenCL library. The C
 * results are bit-identical to the core's before this file existed: every
 * expression keeps its order of operations. */
#ifndef CCS_EVAL_KERNELS_H
#define CCS_EVAL_KERNELS_H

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

/* Normalises v in place; the zero vector becomes (0,0,1); an overflowing
 * length is rescaled first. */
CCSK_FN void ccsk_normalize3(ccsk_real *v)
{
    ccsk_real l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > CCSK_K(0.0) && isfinite(l)) { v[0] /= l; v[1] /= l; v[2] /= l; }
    else if (!(l > CCSK_K(0.0))) { v[0] = v[1] = CCSK_K(0.0); v[2] = CCSK_K(1.0); }
    else {
        ccsk_real m = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
        v[0] /= m; v[1] /= m; v[2] /= m;
        /* Now 1 <= |v| <= sqrt(3): the first branch (no recursion in CL). */
        l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        v[0] /= l; v[1] /= l; v[2] /= l;
    }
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

#ifdef __OPENCL_VERSION__
/* A regular patch's 16 points in their own order, for ccsk_bspline16_at. */
__constant signed char ccsk_identity16[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
#endif

/* x * 2^e for 0 <= e < 64 (exact): cheaper than ldexp's library call. */
CCSK_FN ccsk_real ccsk_pow2(int e) { return (ccsk_real)(1ull << e); }

/* Level m >= 1 and cell (cu,cv), local (s,t), of (u,v) != (0,0) in an EV
 * patch (docs/scheme.md §3). */
CCSK_FN int ccsk_locate(ccsk_real u, ccsk_real v, int *cu, int *cv, ccsk_real *s, ccsk_real *t)
{
    ccsk_real mx = u > v ? u : v, U, V;
    int m;
    /* Levels 1 and 2 hold 15/16 of the patch: no library call there. */
    if (mx >= CCSK_K(0.5)) { m = 1; U = CCSK_K(4.0) * u; V = CCSK_K(4.0) * v; }
    else if (mx >= CCSK_K(0.25)) { m = 2; U = CCSK_K(8.0) * u; V = CCSK_K(8.0) * v; }
    else {
        int e;
        (void)frexp(mx, &e);
        m = 1 - e;
        U = ldexp(u, m + 1); V = ldexp(v, m + 1);
    }
    int a = (int)U, b = (int)V;
    if (a > 3) a = 3;
    if (b > 3) b = 3;
    *cu = a; *cv = b;
    *s = U - a; *t = V - b;
    return m;
}

/* b^e by squaring. Once |b| < 1e-150 (|b| <= 1 here, e.g. a rounded zero
 * eigenvalue like -5e-17) the rest of the power is below 1e-300 and is
 * dropped: squaring on would only crawl through denormals, which cost
 * ~100 cycles each. */
CCSK_FN ccsk_real ccsk_ipow(ccsk_real b, unsigned e)
{
    ccsk_real r = CCSK_K(1.0);
    while (e) {
        if (e & 1u) r *= b;
        e >>= 1;
        if (e) {
            if (fabs(b) < CCSK_TINY) return CCSK_K(0.0);
            b *= b;
        }
    }
    return r;
}

CCSK_FN void ccsk_scale_out(ccsk_real *out, ccsk_real d1, ccsk_real d2, int want)
{
    for (int k = 3; k < 9; ++k) out[k] *= d1;
    if (want & CCS_WANT_D2)
        for (int k = 9; k < 18; ++k) out[k] *= d2;
}

/* Subpatch cell of a 45-point net (a stored level m = 1..3): out[18] in patch
 * (u,v) scaling, nrm = Su x Sv unnormalised (or NULL). */
CCSK_FN void ccsk_ev_net45(CCSK_G const ccsk_real *net45, int m, int cu, int cv, ccsk_real s,
                           ccsk_real t, int want, ccsk_real *out, ccsk_real *nrm)
{
    CCSK_C const signed char *idx = CCSK_CELL_POINTS[cv][cu];
    if (!(want & CCS_WANT_D2)) {
        ccsk_bspline16_at(net45, idx, s, t, out);
    } else {
        ccsk_real pts[48];
        for (int k = 0; k < 16; ++k)
            for (int x = 0; x < 3; ++x) pts[3 * k + x] = net45[3 * idx[k] + x];
        ccsk_bspline16(pts, s, t, want, out);
    }
    if (nrm) ccsk_cross3(out + 3, out + 6, nrm);
    ccsk_real d1 = ccsk_pow2(m + 1);
    ccsk_scale_out(out, d1, d1 * d1, want);
}

/* Level m >= 2 of an EV patch from its coefficient points c[K][3] (not
 * modified) and the table's lambda[K] and Phi (45 x K, row-major); L is the
 * largest |lambda_j|, j >= 1. The sum over j runs outermost so that c can
 * sit in any memory, and each control point still adds its terms in the
 * order j = 1..K-1. */
CCSK_FN void ccsk_ev_deep(int K, ccsk_real L, CCSK_G const ccsk_real *lambda, CCSK_G const ccsk_real *phi,
                          CCSK_G const ccsk_real *c, int m, int cu, int cv, ccsk_real s, ccsk_real tt,
                          int want, ccsk_real *out, ccsk_real *nrm)
{
    unsigned e = (unsigned)(m - 2);
    ccsk_real pts[48];
    CCSK_C const signed char *idx = CCSK_CELL_POINTS[cv][cu];
    for (int k = 0; k < 48; ++k) pts[k] = CCSK_K(0.0);
    for (int j = 1; j < K; ++j) {
        ccsk_real r = ccsk_ipow(lambda[j] / L, e);
        ccsk_real x = c[3 * j] * r, y = c[3 * j + 1] * r, z = c[3 * j + 2] * r;
        for (int k = 0; k < 16; ++k) {
            ccsk_real w = phi[idx[k] * K + j];
            pts[3 * k] += w * x;
            pts[3 * k + 1] += w * y;
            pts[3 * k + 2] += w * z;
        }
    }
    ccsk_bspline16(pts, s, tt, want, out);
    if (nrm) ccsk_cross3(out + 3, out + 6, nrm);
    ccsk_real lp = ccsk_ipow(L, e);
    for (int x = 0; x < 3; ++x) out[x] = c[x] + lp * out[x];
    ccsk_scale_out(out, CCSK_K(8.0) * ccsk_ipow(CCSK_K(2.0) * L, e), CCSK_K(64.0) * ccsk_ipow(CCSK_K(4.0) * L, e), want);
    /* Within ~1e-250 of the vertex the true second derivatives, about
     * (4 lambda1)^m, leave the floating-point range: saturate them (and
     * keep exact zeros) rather than return inf or inf * 0 = NaN. */
    for (int k = 9; k < 18 && (want & CCS_WANT_D2); ++k)
        if (!isfinite(out[k])) out[k] = isnan(out[k]) ? CCSK_K(0.0) : copysign(FLT_OR_DBL_MAX, out[k]);
}

/* ---- evaluation of a built surface (docs/scheme.md §2 frames, ptex addressing) ---- */

/* Cell (ci,cj) of a ptex face of depth d (a 2^d x 2^d grid of patches) and
 * the local coordinates (a,b) in it. */
CCSK_FN void ccsk_ptex_cell(int d, ccsk_real u, ccsk_real v, int *ci, int *cj, ccsk_real *a, ccsk_real *b)
{
    int side = 1 << d;
    ccsk_real U = u * (ccsk_real)side, V = v * (ccsk_real)side;
    int i = (int)U, j = (int)V;
    if (i >= side) i = side - 1;
    if (j >= side) j = side - 1;
    *ci = i; *cj = j;
    *a = U - i; *b = V - j;
}

/* (s,t) of patch rotation k from cell coordinates (a,b). */
CCSK_FN void ccsk_to_patch(int k, ccsk_real a, ccsk_real b, ccsk_real *s, ccsk_real *t)
{
    switch (k) {
    case 0: *s = a; *t = b; break;
    case 1: *s = b; *t = CCSK_K(1.0) - a; break;
    case 2: *s = CCSK_K(1.0) - a; *t = CCSK_K(1.0) - b; break;
    default: *s = CCSK_K(1.0) - b; *t = a; break;
    }
}

/* Patch-frame derivatives -> cell-frame derivatives for rotation k. */
CCSK_FN void ccsk_from_patch(int k, ccsk_real *o)
{
    ccsk_real Ss[3], St[3], Sss[3], Sst[3], Stt[3];
    for (int x = 0; x < 3; ++x) {
        Ss[x] = o[3 + x]; St[x] = o[6 + x];
        Sss[x] = o[9 + x]; Sst[x] = o[12 + x]; Stt[x] = o[15 + x];
    }
    for (int x = 0; x < 3; ++x) {
        switch (k) {
        case 0: break;
        case 1: o[3 + x] = -St[x]; o[6 + x] = Ss[x]; o[9 + x] = Stt[x]; o[12 + x] = -Sst[x]; o[15 + x] = Sss[x]; break;
        case 2: o[3 + x] = -Ss[x]; o[6 + x] = -St[x]; break;
        default: o[3 + x] = St[x]; o[6 + x] = -Ss[x]; o[9 + x] = Stt[x]; o[12 + x] = -Sst[x]; o[15 + x] = Sss[x]; break;
        }
    }
}

#include "fan_kernels.h"

/* One patch of a built surface, decoded from its record (surface.h). */
typedef struct ccsk_patchv {
    int valence;   /* 4: regular, data = its 4x4 grid; -k: a fan patch of
                      k faces, ring = its fan record (fan_kernels.h) */
    int flags;     /* fan: CCSK_FAN_OPEN | CCSK_FAN_CORNER */
    int rot;       /* EV at cell corner rot */
    int sector;    /* EV: E_1 is the ring's E_sector */
    CCSK_G const ccsk_real *data;  /* 48 reals, or CCS_EV_DOUBLES(n) (nets, I, c) */
    CCSK_G const ccsk_real *ring;  /* EV: ring record (CCS_RING_DOUBLES) */
    CCSK_G const ccsk_real *coef;  /* EV: c = Proj G, K x 3 (CCS_EV_COEF) */
} ccsk_patchv;

/* The parts of a valence's table the evaluation reads. */
typedef struct ccsk_tablev {
    int K;
    ccsk_real L;                      /* lambda_max */
    CCSK_G const ccsk_real *lambda;   /* K */
    CCSK_G const ccsk_real *phi;      /* 45 x K */
} ccsk_tablev;

#ifndef __OPENCL_VERSION__
/* c = proj * G, ctrl[K][3] contiguous. */
CCSK_FN void ccsk_coefficients(int K, const ccsk_real *proj, const ccsk_real *ctrl, ccsk_real *c)
{
    for (int j = 0; j < K; ++j) {
        const ccsk_real *row = proj + (size_t)j * K;
        ccsk_real x = 0, y = 0, z = 0;
        for (int q = 0; q < K; ++q) {
            x += row[q] * ctrl[3 * q];
            y += row[q] * ctrl[3 * q + 1];
            z += row[q] * ctrl[3 * q + 2];
        }
        c[3 * j] = x; c[3 * j + 1] = y; c[3 * j + 2] = z;
    }
}
#endif

/* One sample at cell coordinates (a,b) of a patch of a depth-d ptex face:
 * o[18] = P and derivatives in ptex (u,v) scaling, nrm[3] the unit normal;
 * returns CCS_FLAG_CORNER-style flags (1 at the EV itself). The deep
 * levels expand the patch's coefficients c = Proj G, which the surface
 * build stores (in double, converted to float by the OpenCL upload). */
CCSK_FN unsigned ccsk_eval_patch(const ccsk_patchv *pv, const ccsk_tablev *tv, int d, ccsk_real a,
                                 ccsk_real b, int want, ccsk_real *o, ccsk_real *nrm)
{
    int side = 1 << d;
    if (pv->valence == 4) {
#ifdef __OPENCL_VERSION__
        if (!(want & CCS_WANT_D2)) {
            ccsk_bspline16_at(pv->data, ccsk_identity16, a, b, o);
        } else {
            ccsk_real pts[48];
            for (int k = 0; k < 48; ++k) pts[k] = pv->data[k];
            ccsk_bspline16(pts, a, b, want, o);
        }
#else
        ccsk_bspline16(pv->data, a, b, want, o);
#endif
        ccsk_cross3(o + 3, o + 6, nrm);
    } else {
        ccsk_real ps, pt_t;
        ccsk_to_patch(pv->rot, a, b, &ps, &pt_t);
        if (ps == CCSK_K(0.0) && pt_t == CCSK_K(0.0)) {
            for (int k = 0; k < 18; ++k) o[k] = CCSK_K(0.0);
            int no = pv->valence < 0 ? CCSK_FAN_NORMALS_AT(-pv->valence) + 3 * pv->sector : 3;
            for (int x = 0; x < 3; ++x) { o[x] = pv->ring[x]; nrm[x] = pv->ring[no + x]; }
            return 1u;
        }
        int cu, cv;
        ccsk_real ss, tt;
        int m = pv->valence < 0 ? 0 : ccsk_locate(ps, pt_t, &cu, &cv, &ss, &tt);
        if (m == 0) {
#ifdef __OPENCL_VERSION__
            ccsk_real work[2 * 3 * CCSK_FAN_NET(CCS_FAN_CAP)];
#else
            /* Sized by this fan (at most 9.4 KB at CCS_FAN_CAP). */
            ccsk_real work[2 * 3 * CCSK_FAN_NET(-pv->valence)];
#endif
            ccsk_fan_eval(pv->ring, -pv->valence, pv->flags, pv->sector, ps, pt_t, want, work, o, nrm);
        } else if (m <= 3) {
            ccsk_ev_net45(pv->data + (m == 1 ? CCS_EV_NET1 : m == 2 ? CCS_EV_NET2 : CCS_EV_NET3), m, cu, cv, ss, tt,
                          want, o, nrm);
        } else {
            ccsk_ev_deep(tv->K, tv->L, tv->lambda, tv->phi, pv->coef, m, cu, cv, ss, tt, want, o, nrm);
        }
        if (pv->rot) ccsk_from_patch(pv->rot, o);
    }
    if (d) {
        ccsk_real d1 = (ccsk_real)side;
        ccsk_scale_out(o, d1, d1 * d1, want);
    }
    if (want & CCS_WANT_N) ccsk_normalize3(nrm);
    return 0u;
}

#endif
