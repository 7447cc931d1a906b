/* The fills that a surface's numbers come from, as header functions (C,
 * double only), so that the core (patch_fill.c) and the OpenCL device
 * update's host side (opencl/cl_update.c, which probes them with unit
 * positions for their linear maps) run the same code.
 *   ccsk_fill_regular      a regular patch's 48 reals, phantoms on a boundary
 *   ccsk_fill_fan_linear   a fan record but its normals
 *   ccsk_fan_net39 / ccsk_fan_tangents   what the normals are made of */
#ifndef CCS_FILL_KERNELS_H
#define CCS_FILL_KERNELS_H

#include "eval_kernels.h"

#ifndef __OPENCL_VERSION__

/* Scratch doubles of the fan fills. */
#define CCSK_FAN_WORK(k) ((2 + CCSK_FAN_CELL_LEVELS + 1) * 3 * (size_t)CCSK_FAN_NET(k))

/* The 4x4 B-spline grid (row-major in v, ptex-oriented) of a quad with four
 * regular corners from their 3x3 blocks (ccs__regular_blocks), missing
 * points extrapolated across the boundary (2 P - Q, first across y = 0
 * then across x = 0, which also gives a corner's diagonal phantom). */
CCSK_FN void ccsk_fill_regular(const double *pos, int blk4[4][3][3], double *grid)
{
    static const int cx[4] = {1, 2, 2, 1}, cy[4] = {1, 1, 2, 2};
    static const int xd[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (int r = 0; r < 4; ++r) {
        int (*blk)[3] = blk4[r];
        double p[3][3][3];
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 3; ++x)
                if (blk[y][x] >= 0) memcpy(p[y][x], pos + 3 * (size_t)blk[y][x], sizeof(double) * 3);
        if (blk[0][1] < 0)
            for (int x = 0; x < 3; ++x)
                if (x > 0 || blk[1][0] >= 0)
                    for (int c = 0; c < 3; ++c) p[0][x][c] = 2.0 * p[1][x][c] - p[2][x][c];
        if (blk[1][0] < 0)
            for (int y = 0; y < 3; ++y)
                for (int c = 0; c < 3; ++c) p[y][0][c] = 2.0 * p[y][1][c] - p[y][2][c];
        /* Block (x, y) -> grid C_r + (x-1) xdir_r + (y-1) ydir_r, ydir_r = xdir_{r+1}. */
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 3; ++x) {
                int gx = cx[r] + (x - 1) * xd[r][0] + (y - 1) * xd[(r + 1) & 3][0];
                int gy = cy[r] + (x - 1) * xd[r][1] + (y - 1) * xd[(r + 1) & 3][1];
                memcpy(grid + 3 * (4 * gy + gx), p[y][x], sizeof(double) * 3);
            }
    }
}

/* Steps of the dart's 1-ring taken for its limit point: the ring's
 * subdominant eigenvalue grows with the valence k, from 0.462 (k = 3) to
 * 0.652 (k = 32) (numpy on the ring matrix, docs/creases.md), so 128 steps
 * leave less than 1e-23 of the ring's size. */
#define CCSK_DART_STEPS 128

/* A dart's 1-ring: B, E_0..E_{k-1} (the lines' first points, E_0 on the
 * sharp edge), F_0..F_{k-1} (the sectors' (1,1) points), 2k + 1 points that
 * one step maps onto themselves. From a fan net, and one step a -> b. */
CCSK_FN void ccsk_dart_ring(const double *net, int k, double *a)
{
    for (int x = 0; x < 3; ++x) a[x] = net[x];
    for (int j = 0; j < k; ++j)
        for (int x = 0; x < 3; ++x) {
            a[3 * (1 + j) + x] = net[3 * ccsk_fan_index(k, j, 1, 0) + x];
            a[3 * (1 + k + j) + x] = net[3 * ccsk_fan_index(k, j, 1, 1) + x];
        }
}

CCSK_FN void ccsk_dart_ring_step(const double *a, int k, double *b)
{
    double w = 1.0 / ((double)k * k);
    for (int x = 0; x < 3; ++x) {
        double B = a[x], se = 0.0, sf = 0.0;
        for (int i = 0; i < k; ++i) {
            double Ei = a[3 * (1 + i) + x], En = a[3 * (1 + (i + 1) % k) + x], Fi = a[3 * (1 + k + i) + x];
            b[3 * (1 + k + i) + x] = 0.25 * (B + Ei + En + Fi);
        }
        for (int j = 0; j < k; ++j) {
            double Ej = a[3 * (1 + j) + x];
            b[3 * (1 + j) + x] = j == 0 ? 0.5 * (B + Ej)
                               : 0.25 * (B + Ej + b[3 * (1 + k + j - 1) + x] + b[3 * (1 + k + j) + x]);
            se += Ej;
            sf += b[3 * (1 + k + j) + x];
        }
        b[x] = (k - 2.0) / k * B + w * se + w * sf;
    }
}

/* A dart's limit point. Sdc (and so OpenSubdiv's Limit) gives a dart the
 * smooth vertex's limit mask, which is not a left eigenvector of the
 * dart's rules (its sharp edge point differs); the limit is that of B
 * under the dart's own rules, so the 1-ring is subdivided until B has
 * converged. Linear in the net; work: 6 (2k + 1). */
CCSK_FN void ccsk_fan_dart_limit(const double *net, int k, double *L, double *work)
{
    int R = 2 * k + 1;
    double *a = work, *b = work + 3 * R;
    ccsk_dart_ring(net, k, a);
    for (int step = 0; step < CCSK_DART_STEPS; ++step) {
        ccsk_dart_ring_step(a, k, b);
        double *t = a; a = b; b = t;
    }
    for (int x = 0; x < 3; ++x) L[x] = a[x];
}

/* Steps for a dart's tangent plane: the ring commutes with the reflection
 * in the sharp edge, and in each class (symmetric, antisymmetric) the
 * second eigenvalue must fade against the first; their ratio tends to 1
 * with k (0.49 and 0.37 at k = 3, 0.98 and 0.99 at k = 32: 2328 and 3032
 * steps for 1e-17, numpy), which 64 + 4 k^2 covers at every k. */
CCSK_FN int ccsk_dart_plane_steps(int k) { return 64 + 4 * k * k; }

/* The tangent plane of a dart from its net relative to the limit point:
 * t_s along the sharp edge (the ring's leading symmetric mode, read at
 * E_0) and t_a across it (the leading antisymmetric one, read at F_0),
 * both linear in the net (each step is scaled by a fixed 1/0.6 so that the
 * iteration stays in range, at most 1e150 at k = 32). Sector normals sampled near the vertex are
 * not the limit here: su and sv there both lean to the leading mode and
 * the plane converges only like (lambda_3 / lambda_2)^m. work: 12 (2k+1). */
CCSK_FN void ccsk_fan_dart_plane(const double *net, int k, double *t_s, double *t_a, double *work)
{
    int R = 2 * k + 1, n = ccsk_dart_plane_steps(k);
    double *ring = work, *s = work + 3 * R, *a = work + 6 * R, *tmp = work + 9 * R;
    ccsk_dart_ring(net, k, ring);
    /* Reflection: line j <-> line (k - j) mod k, sector i <-> k - 1 - i. */
    for (int x = 0; x < 3; ++x) { s[x] = ring[x]; a[x] = 0.0; }
    for (int j = 0; j < k; ++j)
        for (int x = 0; x < 3; ++x) {
            double e = ring[3 * (1 + j) + x], er = ring[3 * (1 + (k - j) % k) + x];
            double f = ring[3 * (1 + k + j) + x], fr = ring[3 * (1 + k + (k - 1 - j)) + x];
            s[3 * (1 + j) + x] = 0.5 * (e + er); a[3 * (1 + j) + x] = 0.5 * (e - er);
            s[3 * (1 + k + j) + x] = 0.5 * (f + fr); a[3 * (1 + k + j) + x] = 0.5 * (f - fr);
        }
    for (int pass = 0; pass < 2; ++pass) {
        double *v = pass ? a : s;
        for (int step = 0; step < n; ++step) {
            ccsk_dart_ring_step(v, k, tmp);
            /* Less B at every point: that changes only the eigenvalue-1
             * mode (the constant vector), which would otherwise outgrow
             * the others, rounding of the limit point amplified. */
            for (int q = 0; q < 3 * R; ++q) v[q] = (tmp[q] - tmp[q % 3]) / 0.6;
        }
    }
    for (int x = 0; x < 3; ++x) { t_s[x] = s[3 + x]; t_a[x] = a[3 * (1 + k) + x]; }
}

/* The same two linear maps as rows over the dart's 1-ring (ccsk_dart_ring
 * order, R = 2k + 1), once per valence: m[0..R) the limit point's weights
 * on the level-0 ring, m[R..2R) and m[2R..3R) t_s's and t_a's on the ring
 * of the level-3 net relative to the limit. The iterations run on row
 * vectors through the ring step's matrix S (R x R, probed from
 * ccsk_dart_ring_step), so a fill costs O(k) instead of O(k^3) ring steps.
 * work: R R + 3 R doubles. */
CCSK_FN void ccsk_dart_masks(int k, double *m, double *work)
{
    int R = 2 * k + 1, n = ccsk_dart_plane_steps(k);
    double *S = work, *a = work + (size_t)R * R, *b = a + R, *r = b + R;
    /* Column c of S: the step of unit point c (three at once, one per channel). */
    double ua[3 * (2 * CCS_FAN_CAP + 1)], ub[3 * (2 * CCS_FAN_CAP + 1)];
    for (int c0 = 0; c0 < R; c0 += 3) {
        for (int q = 0; q < 3 * R; ++q) ua[q] = 0.0;
        for (int x = 0; x < 3 && c0 + x < R; ++x) ua[3 * (c0 + x) + x] = 1.0;
        ccsk_dart_ring_step(ua, k, ub);
        for (int x = 0; x < 3 && c0 + x < R; ++x)
            for (int q = 0; q < R; ++q) S[(size_t)q * R + c0 + x] = ub[3 * q + x];
    }
    /* Limit: e_B S^steps. */
    for (int q = 0; q < R; ++q) a[q] = q == 0;
    for (int step = 0; step < CCSK_DART_STEPS; ++step) {
        for (int c = 0; c < R; ++c) {
            double t = 0.0;
            for (int q = 0; q < R; ++q) t += a[q] * S[(size_t)q * R + c];
            b[c] = t;
        }
        for (int q = 0; q < R; ++q) a[q] = b[q];
    }
    for (int q = 0; q < R; ++q) m[q] = a[q];
    /* Plane: e_E0 (resp. e_F0) M^n with M = (I - 1 e_B^T) S / 0.6 as in
     * ccsk_fan_dart_plane, then the class's symmetrisation (its own
     * transpose: the reflection is an involution). */
    for (int pass = 0; pass < 2; ++pass) {
        for (int q = 0; q < R; ++q) r[q] = q == (pass ? 1 + k : 1);
        for (int step = 0; step < n; ++step) {
            double sum = 0.0;
            for (int q = 0; q < R; ++q) sum += r[q];
            r[0] -= sum;
            for (int c = 0; c < R; ++c) {
                double t = 0.0;
                for (int q = 0; q < R; ++q) t += r[q] * S[(size_t)q * R + c];
                b[c] = t / 0.6;
            }
            for (int q = 0; q < R; ++q) r[q] = b[q];
        }
        double sg = pass ? -1.0 : 1.0, *o = m + (size_t)(1 + pass) * R;
        o[0] = pass ? 0.0 : r[0];
        for (int j = 0; j < k; ++j) {
            o[1 + j] = 0.5 * (r[1 + j] + sg * r[1 + (k - j) % k]);
            o[1 + k + j] = 0.5 * (r[1 + k + j] + sg * r[1 + k + (k - 1 - j)]);
        }
    }
}
CCSK_FN size_t ccsk_dart_masks_work(int k) { return (size_t)(2 * k + 1) * (2 * k + 1) + 3 * (size_t)(2 * k + 1); }

/* Row m (R weights) applied to a ring: the point. */
CCSK_FN void ccsk_dart_apply(const double *m, const double *ring, int R, double *o)
{
    for (int x = 0; x < 3; ++x) {
        double t = 0.0;
        for (int q = 0; q < R; ++q) t += m[q] * ring[3 * q + x];
        o[x] = t;
    }
}

/* A fan record of k faces from its net ids (-1 where no point is): the
 * net, the limit point, the cells of levels 1..3 and the level-3 net, all
 * relative to the limit point; not the normals (rec + 3, and
 * CCSK_FAN_NORMALS_AT). Linear in the positions. */
CCSK_FN void ccsk_fill_fan_linear(const double *pos, const int *ids, int k, int flags, const double *dart_m,
                                  double *rec, double *work)
{
    int N = 3 * CCSK_FAN_NET(k);
    double *net = rec + CCSK_FAN_NET_AT;
    for (int q = 0; q < CCSK_FAN_NET(k); ++q) {
        if (ids[q] >= 0) memcpy(net + 3 * q, pos + 3 * (size_t)ids[q], sizeof(double) * 3);
        else net[3 * q] = net[3 * q + 1] = net[3 * q + 2] = 0.0;
    }
    if (!(flags & CCSK_FAN_OPEN))  /* line k is line 0 again */
        memcpy(net + 3 * (1 + 2 * k), net + 3, sizeof(double) * 6);
    double *L = rec;
    if ((flags & (CCSK_FAN_DART | CCSK_FAN_CORNER)) == CCSK_FAN_DART && dart_m) {
        ccsk_dart_ring(net, k, work);
        ccsk_dart_apply(dart_m, work, 2 * k + 1, L);
    } else if ((flags & (CCSK_FAN_DART | CCSK_FAN_CORNER)) == CCSK_FAN_DART)
        ccsk_fan_dart_limit(net, k, L, work);
    else
        for (int x = 0; x < 3; ++x)
            L[x] = (flags & CCSK_FAN_CORNER) ? net[x]
                 : (net[3 + x] + 4.0 * net[x] + net[3 * (1 + 2 * k) + x]) / 6.0;
    for (int q = 0; q < N; ++q) net[q] -= L[q % 3];
    /* Levels 0..3 in the scratch (the record keeps level 3), and the
     * cells of levels 1..3 from the level before each. */
    double *lv = work + 2 * N;
    memcpy(lv, net, sizeof(double) * N);
    for (int l = 1; l <= CCSK_FAN_CELL_LEVELS; ++l) {
        ccsk_fan_step(lv + (size_t)(l - 1) * N, k, flags, lv + (size_t)l * N);
        for (int i = 0; i < k; ++i)
            for (int c = 1; c < 4; ++c)
                ccsk_fan_cell(lv + (size_t)(l - 1) * N, k, flags, i, c & 1, c >> 1,
                              rec + ccsk_fan_cell_at(k, l, i, c & 1, c >> 1));
    }
    memcpy(net, lv + (size_t)CCSK_FAN_CELL_LEVELS * N, sizeof(double) * N);
}

/* The relative net of level 39 (whose cells are level 40's) from a
 * record's level-3 net, in work (CCSK_FAN_WORK). */
CCSK_FN const double *ccsk_fan_net39(const double *rec, int k, int flags, double *work)
{
    int N = 3 * CCSK_FAN_NET(k);
    double *a = work, *b = work + N;
    memcpy(a, rec + CCSK_FAN_NET_AT, sizeof(double) * N);
    for (int l = CCSK_FAN_CELL_LEVELS; l < 39; ++l) {
        ccsk_fan_step(a, k, flags, b);
        double *t = a; a = b; b = t;
    }
    return a;
}

/* Sector i's tangents at its (1,1) point one level down (unscaled). */
CCSK_FN void ccsk_fan_tangents(const double *net, int k, int flags, int i, double *su, double *sv)
{
    double pts[48], o[18];
    ccsk_fan_cell(net, k, flags, i, 1, 1, pts);
    ccsk_bspline16(pts, 0.0, 0.0, CCS_WANT_P | CCS_WANT_D1, o);
    for (int x = 0; x < 3; ++x) { su[x] = o[3 + x]; sv[x] = o[6 + x]; }
}

#endif
#endif
