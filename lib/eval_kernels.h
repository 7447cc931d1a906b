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
 * The macro layer and the B-splines are kernel_base.h; the record and
 * data layout patch_layout.h; fan patches fan_kernels.h. Each kernel header
 * includes what it needs at its top, nothing mid-file, and relies on
 * nothing its includer defined (tests/unit/include_check.py).
 *
 * For OpenCL the build (opencl/cl_embed.c) embeds it with the headers it
 * includes, after the configuration #defines and the cell point table,
 * followed by opencl/ccs_eval.cl, as a string in the OpenCL library. The C
 * results are bit-identical to the core's before this file existed: every
 * expression keeps its order of operations. */
#ifndef CCS_EVAL_KERNELS_H
#define CCS_EVAL_KERNELS_H

#include "kernel_base.h"
#include "patch_layout.h"
#include "fan_kernels.h"

#ifndef __OPENCL_VERSION__
/* The 16 net45 indices of cell (cu,cv) (lib/sector_net.c). */
extern const signed char ccs__cell_points[4][4][16];
#endif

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

/* Subpatch cell of a 45-point net (a stored level m = 1..3): out[18] in patch
 * (u,v) scaling, nrm = Su x Sv unnormalised (or NULL). */
CCSK_FN void ccsk_ev_net45(CCSK_G const ccsk_real *net45, int m, int cu, int cv, ccsk_real s,
                           ccsk_real t, int want, ccsk_real *out, ccsk_real *nrm)
{
    CCSK_C const signed char *idx = CCSK_CELL_POINTS[cv][cu];
    if (!(want & CCS_WANT_D2)) {
        CCSK_BSPLINE16_AT(net45, idx, s, t, out);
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

/* One patch of a built surface, decoded from its record (surface.h). */
typedef struct ccsk_patchv {
    int valence;   /* 4: regular, data = its 4x4 grid (or, with grid, the
                      positions); -k: a fan patch of k faces, ring = its
                      fan record (fan_kernels.h) */
    int flags;     /* fan: CCSK_FAN_OPEN | CCSK_FAN_CORNER | CCSK_FAN_DART */
    int rot;       /* EV at cell corner rot */
    int sector;    /* EV: E_1 is the ring's E_sector */
    CCSK_G const ccsk_real *data;  /* 48 reals, or CCS_EV_DOUBLES(n) (nets, I, c) */
    CCSK_G const ccsk_real *ring;  /* EV: ring record (CCS_RING_DOUBLES) */
    CCSK_G const ccsk_real *coef;  /* EV: c = Proj G, K x 3 (CCS_EV_COEF) */
    CCSK_G const int *grid;        /* CCS_REC_GRID: 16 point ids into data; else 0 */
} ccsk_patchv;

/* A patch record (patch_layout.h) over the surface's data array and grid
 * ids. */
CCSK_FN void ccsk_patch_decode(int word, int data, int ring, int coef, CCSK_G const ccsk_real *base,
                               CCSK_G const int *grid_ids, ccsk_patchv *pv)
{
    pv->valence = CCS_REC_VALENCE(word);
    pv->flags = CCS_REC_FLAGS(word);
    pv->rot = CCS_REC_ROT(word);
    pv->sector = CCS_REC_SECTOR(word);
    pv->data = base + data;
    pv->ring = base + ring;
    pv->coef = coef ? base + coef : 0;
    pv->grid = CCS_REC_IS_GRID(word) ? grid_ids + ring : 0;
}

/* A regular patch's 16 points (48 reals) in grid order. */
CCSK_FN void ccsk_regular_points(const ccsk_patchv *pv, ccsk_real *pts)
{
    for (int k = 0; k < 16; ++k) {
        CCSK_G const ccsk_real *p = pv->grid ? pv->data + 3 * pv->grid[k] : pv->data + 3 * k;
        pts[3 * k] = p[0]; pts[3 * k + 1] = p[1]; pts[3 * k + 2] = p[2];
    }
}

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
            if (pv->grid) ccsk_bspline16_ids(pv->data, pv->grid, a, b, o);
            else ccsk_bspline16_at(pv->data, ccsk_identity16, a, b, o);
        } else {
            ccsk_real pts[48];
            ccsk_regular_points(pv, pts);
            ccsk_bspline16(pts, a, b, want, o);
        }
#else
        if (pv->grid && !(want & CCS_WANT_D2)) {
            CCSK_BSPLINE16_IDS(pv->data, pv->grid, a, b, o);
        } else if (pv->grid) {
            ccsk_real pts[48];
            ccsk_regular_points(pv, pts);
            ccsk_bspline16(pts, a, b, want, o);
        } else if (!(want & CCS_WANT_D2)) {
            CCSK_BSPLINE16_PTS(pv->data, a, b, o);
        } else {
            ccsk_bspline16(pv->data, a, b, want, o);
        }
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
