/* Patches at boundary and corner vertices, evaluated by exact local
 * subdivision (shared with OpenCL, like eval_kernels.h).
 *
 * A fan is the k quads around a vertex B that is a boundary vertex of
 * other than two faces, a corner of more than one face, or an interior
 * corner (V' = V). Its net is B's neighbourhood of radius 2 in sector-grid
 * coordinates: sector i is face i, with a along B's edge e_i and b along
 * e_{i+1}. An open fan's lines e_0 and e_k are boundary edges; a closed
 * one stores e_0 twice (as line 0 and line k). Point order:
 *   0                          B
 *   1 + 2j + (d - 1)           line j = 0..k at distance d = 1, 2
 *   2k + 3 + 4i + 2(a-1) + (b-1)   sector i's (a, b), a, b in {1, 2}.
 * Every point of the net other than B is regular (the build isolates B),
 * so one plain Catmull–Clark step maps the net to the next level's net
 * (radius 2 again), and the three sub-cells of a sector that do not touch
 * B are uniform bicubic B-splines of points of the next level (radius 3,
 * with the phantom 2 P - Q across a boundary line). The nets are stored
 * relative to the limit point, which keeps their relative precision at
 * every level. */
#ifndef CCS_FAN_KERNELS_H
#define CCS_FAN_KERNELS_H

#include "kernel_base.h"

#define CCSK_FAN_NET(k) (6 * (k) + 3)
#define CCSK_FAN_OPEN 1
#define CCSK_FAN_CORNER 2
/* A dart: an open fan whose lines 0 and k are the two sides of one
 * infinitely sharp edge (same positions). Lines 0 and k subdivide as the
 * crease they are; B takes the smooth rule over lines 0..k-1. */
#define CCSK_FAN_DART 4

/* Index of sector i's (a, b), a, b in 0..2, in a fan net. */
CCSK_FN int ccsk_fan_index(int k, int i, int a, int b)
{
    if (b == 0) return a == 0 ? 0 : 1 + 2 * i + (a - 1);
    if (a == 0) return 1 + 2 * (i + 1) + (b - 1);
    return 2 * k + 3 + 4 * i + 2 * (a - 1) + (b - 1);
}

/* Neighbouring sector of a closed fan (the caller never asks across the
 * boundary of an open one). */
CCSK_FN int ccsk_fan_wrap(int k, int i) { return i < 0 ? i + k : (i >= k ? i - k : i); }

CCSK_FN void ccsk_fan_add(ccsk_real *acc, const ccsk_real *net, int k, int i, int a, int b, ccsk_real w)
{
    const ccsk_real *p = net + 3 * ccsk_fan_index(k, i, a, b);
    acc[0] += w * p[0]; acc[1] += w * p[1]; acc[2] += w * p[2];
}

/* New face point of face [a,a+1] x [b,b+1] (a, b in {0,1}) of sector i. */
CCSK_FN void ccsk_fan_face(const ccsk_real *net, int k, int i, int a, int b, ccsk_real *o)
{
    o[0] = o[1] = o[2] = CCSK_K(0.0);
    ccsk_fan_add(o, net, k, i, a, b, CCSK_K(0.25));
    ccsk_fan_add(o, net, k, i, a + 1, b, CCSK_K(0.25));
    ccsk_fan_add(o, net, k, i, a + 1, b + 1, CCSK_K(0.25));
    ccsk_fan_add(o, net, k, i, a, b + 1, CCSK_K(0.25));
}

/* Whether line j is a boundary edge of the fan. */
CCSK_FN int ccsk_fan_bline(int k, int flags, int j) { return (flags & CCSK_FAN_OPEN) && (j == 0 || j == k); }

/* New edge point of the edge of line j from distance d to d + 1 (d = 0, 1). */
CCSK_FN void ccsk_fan_line_edge(const ccsk_real *net, int k, int flags, int j, int d, ccsk_real *o)
{
    int s = j < k ? j : k - 1;   /* a sector holding line j */
    int on_a = j < k;            /* line j is that sector's a axis */
    o[0] = o[1] = o[2] = CCSK_K(0.0);
    if (ccsk_fan_bline(k, flags, j)) {
        ccsk_fan_add(o, net, k, s, on_a ? d : 0, on_a ? 0 : d, CCSK_K(0.5));
        ccsk_fan_add(o, net, k, s, on_a ? d + 1 : 0, on_a ? 0 : d + 1, CCSK_K(0.5));
        return;
    }
    /* Interior line: faces of sector j ([d,d+1] x [0,1]) and sector j-1
     * ([0,1] x [d,d+1]); j < k here, or a closed fan's line k = line 0. */
    int jj = ccsk_fan_wrap(k, j), jm = ccsk_fan_wrap(k, j - 1);
    ccsk_real f1[3], f2[3];
    ccsk_fan_face(net, k, jj, d, 0, f1);
    ccsk_fan_face(net, k, jm, 0, d, f2);
    ccsk_fan_add(o, net, k, jj, d, 0, CCSK_K(0.25));
    ccsk_fan_add(o, net, k, jj, d + 1, 0, CCSK_K(0.25));
    for (int x = 0; x < 3; ++x) o[x] += CCSK_K(0.25) * (f1[x] + f2[x]);
}

/* New vertex point of line j's point at distance 1. */
CCSK_FN void ccsk_fan_line_vertex(const ccsk_real *net, int k, int flags, int j, ccsk_real *o)
{
    int s = j < k ? j : k - 1, on_a = j < k;
    o[0] = o[1] = o[2] = CCSK_K(0.0);
    if (ccsk_fan_bline(k, flags, j)) {
        ccsk_fan_add(o, net, k, s, 0, 0, CCSK_K(0.125));
        ccsk_fan_add(o, net, k, s, on_a ? 1 : 0, on_a ? 0 : 1, CCSK_K(0.75));
        ccsk_fan_add(o, net, k, s, on_a ? 2 : 0, on_a ? 0 : 2, CCSK_K(0.125));
        return;
    }
    /* Valence 4: V/2 + (sum E + sum F') / 16. */
    int jj = ccsk_fan_wrap(k, j), jm = ccsk_fan_wrap(k, j - 1);
    ccsk_real f[3];
    const ccsk_real w = CCSK_K(0.0625);
    ccsk_fan_add(o, net, k, jj, 1, 0, CCSK_K(0.5));
    ccsk_fan_add(o, net, k, jj, 0, 0, w);
    ccsk_fan_add(o, net, k, jj, 2, 0, w);
    ccsk_fan_add(o, net, k, jj, 1, 1, w);
    ccsk_fan_add(o, net, k, jm, 1, 1, w);
    ccsk_fan_face(net, k, jj, 0, 0, f);
    for (int x = 0; x < 3; ++x) o[x] += w * f[x];
    ccsk_fan_face(net, k, jj, 1, 0, f);
    for (int x = 0; x < 3; ++x) o[x] += w * f[x];
    ccsk_fan_face(net, k, jm, 0, 0, f);
    for (int x = 0; x < 3; ++x) o[x] += w * f[x];
    ccsk_fan_face(net, k, jm, 0, 1, f);
    for (int x = 0; x < 3; ++x) o[x] += w * f[x];
}

/* A dart's new B: ((k - 2) B + sum E_j / k + sum F'_i / k) / k over its k
 * edges (lines 0..k-1) and the new face points of its k faces. */
CCSK_FN void ccsk_fan_dart_vertex(const ccsk_real *net, int k, ccsk_real *o)
{
    ccsk_real w = CCSK_K(1.0) / ((ccsk_real)k * (ccsk_real)k), f[3];
    o[0] = o[1] = o[2] = CCSK_K(0.0);
    for (int i = 0; i < k; ++i) {
        ccsk_fan_add(o, net, k, i, 1, 0, w);
        ccsk_fan_face(net, k, i, 0, 0, f);
        for (int x = 0; x < 3; ++x) o[x] += w * f[x];
    }
    ccsk_fan_add(o, net, k, 0, 0, 0, (ccsk_real)(k - 2) / (ccsk_real)k);
}

/* The next level's point at sector i's (A, B), A, B in 0..3, from the net
 * of this level. */
CCSK_FN void ccsk_fan_point(const ccsk_real *net, int k, int flags, int i, int A, int B, ccsk_real *o)
{
    int ao = A & 1, bo = B & 1;
    if (ao && bo) {
        ccsk_fan_face(net, k, i, A >> 1, B >> 1, o);
    } else if (ao) {
        /* Edge along a between (A-1)/2 and (A+1)/2 at b = B/2. */
        if (B == 0) {
            ccsk_fan_line_edge(net, k, flags, i, A >> 1, o);
        } else {
            ccsk_real f1[3], f2[3];
            int a = A >> 1;
            ccsk_fan_face(net, k, i, a, 0, f1);
            ccsk_fan_face(net, k, i, a, 1, f2);
            o[0] = o[1] = o[2] = CCSK_K(0.0);
            ccsk_fan_add(o, net, k, i, a, 1, CCSK_K(0.25));
            ccsk_fan_add(o, net, k, i, a + 1, 1, CCSK_K(0.25));
            for (int x = 0; x < 3; ++x) o[x] += CCSK_K(0.25) * (f1[x] + f2[x]);
        }
    } else if (bo) {
        if (A == 0) {
            ccsk_fan_line_edge(net, k, flags, i + 1, B >> 1, o);
        } else {
            ccsk_real f1[3], f2[3];
            int b = B >> 1;
            ccsk_fan_face(net, k, i, 0, b, f1);
            ccsk_fan_face(net, k, i, 1, b, f2);
            o[0] = o[1] = o[2] = CCSK_K(0.0);
            ccsk_fan_add(o, net, k, i, 1, b, CCSK_K(0.25));
            ccsk_fan_add(o, net, k, i, 1, b + 1, CCSK_K(0.25));
            for (int x = 0; x < 3; ++x) o[x] += CCSK_K(0.25) * (f1[x] + f2[x]);
        }
    } else if (A == 0 && B == 0) {
        o[0] = o[1] = o[2] = CCSK_K(0.0);
        if (flags & CCSK_FAN_CORNER) {
            ccsk_fan_add(o, net, k, 0, 0, 0, CCSK_K(1.0));
        } else if (flags & CCSK_FAN_DART) {
            ccsk_fan_dart_vertex(net, k, o);
        } else {
            /* Smooth boundary vertex: (E_0 + 6 B + E_k) / 8. */
            ccsk_fan_add(o, net, k, 0, 0, 0, CCSK_K(0.75));
            ccsk_fan_add(o, net, k, 0, 1, 0, CCSK_K(0.125));
            ccsk_fan_add(o, net, k, k - 1, 0, 1, CCSK_K(0.125));
        }
    } else if (B == 0) {
        ccsk_fan_line_vertex(net, k, flags, i, o);
    } else if (A == 0) {
        ccsk_fan_line_vertex(net, k, flags, i + 1, o);
    } else {
        /* Sector i's (1,1): valence 4 inside the sector. */
        ccsk_real f[3];
        const ccsk_real w = CCSK_K(0.0625);
        o[0] = o[1] = o[2] = CCSK_K(0.0);
        ccsk_fan_add(o, net, k, i, 1, 1, CCSK_K(0.5));
        ccsk_fan_add(o, net, k, i, 1, 0, w);
        ccsk_fan_add(o, net, k, i, 2, 1, w);
        ccsk_fan_add(o, net, k, i, 1, 2, w);
        ccsk_fan_add(o, net, k, i, 0, 1, w);
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) {
                ccsk_fan_face(net, k, i, a, b, f);
                for (int x = 0; x < 3; ++x) o[x] += w * f[x];
            }
    }
}

/* One subdivision step of a whole fan net: in -> out (distinct buffers). */
CCSK_FN void ccsk_fan_step(const ccsk_real *in, int k, int flags, ccsk_real *out)
{
    ccsk_fan_point(in, k, flags, 0, 0, 0, out);
    for (int j = 0; j <= k; ++j)
        for (int d = 1; d <= 2; ++d) {
            ccsk_real *o = out + 3 * (1 + 2 * j + (d - 1));
            if (j < k) ccsk_fan_point(in, k, flags, j, d, 0, o);
            else ccsk_fan_point(in, k, flags, k - 1, 0, d, o);
        }
    for (int i = 0; i < k; ++i)
        for (int a = 1; a <= 2; ++a)
            for (int b = 1; b <= 2; ++b)
                ccsk_fan_point(in, k, flags, i, a, b, out + 3 * (2 * k + 3 + 4 * i + 2 * (a - 1) + (b - 1)));
}

/* The 16 control points (row-major in t) of cell (cu, cv) != (0,0) of
 * sector i at the level after `net`'s. */
CCSK_FN void ccsk_fan_cell(const ccsk_real *net, int k, int flags, int i, int cu, int cv, ccsk_real *pts)
{
    int open = flags & CCSK_FAN_OPEN;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            int a = cu - 1 + x, b = cv - 1 + y;
            ccsk_real *o = pts + 3 * (4 * y + x);
            if (a >= 0 && b >= 0) {
                ccsk_fan_point(net, k, flags, i, a, b, o);
            } else if (b < 0) {
                /* Across line i: sector i-1's (1, a), or the phantom. */
                if (!open || i > 0) {
                    ccsk_fan_point(net, k, flags, ccsk_fan_wrap(k, i - 1), 1, a, o);
                } else {
                    ccsk_real p[3], q[3];
                    ccsk_fan_point(net, k, flags, i, a, 0, p);
                    ccsk_fan_point(net, k, flags, i, a, 1, q);
                    for (int c = 0; c < 3; ++c) o[c] = CCSK_K(2.0) * p[c] - q[c];
                }
            } else {
                /* Across line i+1: sector i+1's (b, 1), or the phantom. */
                if (!open || i < k - 1) {
                    ccsk_fan_point(net, k, flags, ccsk_fan_wrap(k, i + 1), b, 1, o);
                } else {
                    ccsk_real p[3], q[3];
                    ccsk_fan_point(net, k, flags, i, 0, b, p);
                    ccsk_fan_point(net, k, flags, i, 1, b, q);
                    for (int c = 0; c < 3; ++c) o[c] = CCSK_K(2.0) * p[c] - q[c];
                }
            }
        }
}

/* Fan record: limit point, the sectors' average unit normal at B, the net
 * of level 3 and the 16 control points of each cell (1,0), (0,1), (1,1) of
 * each sector at levels 1..3 (63/64 of the patch: most samples read one
 * stored cell), all relative to the limit point; then each sector's own
 * unit normal at B (its one-sided limit: at a corner the sectors differ). */
#define CCSK_FAN_CELL_LEVELS 3
#define CCSK_FAN_NET_AT 6
#define CCSK_FAN_CELLS_AT(k) (6 + 3 * CCSK_FAN_NET(k))
#define CCSK_FAN_NORMALS_AT(k) (CCSK_FAN_CELLS_AT(k) + CCSK_FAN_CELL_LEVELS * (k) * 3 * 48)
#define CCSK_FAN_DOUBLES(k) (CCSK_FAN_NORMALS_AT(k) + 3 * (k))

/* Offset in a fan record of the cell (cu, cv) of sector i at level m. */
CCSK_FN int ccsk_fan_cell_at(int k, int m, int i, int cu, int cv)
{
    return CCSK_FAN_CELLS_AT(k) + (((m - 1) * k + i) * 3 + (cu + 2 * cv - 1)) * 48;
}

/* Patch (s, t) != (0,0) of sector i, B at (0,0): o[18] in patch scaling
 * (P absolute), nrm = Su x Sv. `work` holds 2 * 3 * CCSK_FAN_NET(k) reals. */
CCSK_FN void ccsk_fan_eval(CCSK_G const ccsk_real *rec, int k, int flags, int i, ccsk_real s, ccsk_real t,
                           int want, ccsk_real *work, ccsk_real *o, ccsk_real *nrm)
{
    ccsk_real mx = s > t ? s : t;
    int m = 1;
    if (mx < CCSK_K(0.5)) {
        int e;
        (void)frexp(mx, &e);
        m = 1 - e;
    }
    ccsk_real U = ldexp(s, m), V = ldexp(t, m);
    int cu = U >= CCSK_K(1.0), cv = V >= CCSK_K(1.0);
    if (m <= CCSK_FAN_CELL_LEVELS) {
        CCSK_G const ccsk_real *cell = rec + ccsk_fan_cell_at(k, m, i, cu, cv);
#ifdef __OPENCL_VERSION__
        ccsk_real pts[48];
        for (int q = 0; q < 48; ++q) pts[q] = cell[q];
        ccsk_bspline16(pts, U - cu, V - cv, want | CCS_WANT_P, o);
#else
        ccsk_bspline16(cell, U - cu, V - cv, want | CCS_WANT_P, o);
#endif
    } else {
        int N = 3 * CCSK_FAN_NET(k);
        CCSK_G const ccsk_real *src = rec + CCSK_FAN_NET_AT;
        ccsk_real *a = work, *b = work + N;
        for (int q = 0; q < N; ++q) a[q] = src[q];
        for (int l = CCSK_FAN_CELL_LEVELS; l < m - 1; ++l) {
            ccsk_fan_step(a, k, flags, b);
            ccsk_real *tmp = a; a = b; b = tmp;
        }
        ccsk_real pts[48];
        ccsk_fan_cell(a, k, flags, i, cu, cv, pts);
        ccsk_bspline16(pts, U - cu, V - cv, want | CCS_WANT_P, o);
    }
    for (int x = 0; x < 3; ++x) o[x] += rec[x];
    if (nrm) ccsk_cross3(o + 3, o + 6, nrm);
    ccsk_real d1 = ldexp(CCSK_K(1.0), m);
    ccsk_scale_out(o, d1, d1 * d1, want);
    for (int q = 3; q < 18; ++q)
        if (!isfinite(o[q])) o[q] = isnan(o[q]) ? CCSK_K(0.0) : copysign(FLT_OR_DBL_MAX, o[q]);
}

#endif
