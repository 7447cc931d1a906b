/* The numbers a surface stores per patch, from level-L positions and the
 * ids patch_gather.c finds: the build and the per-frame update
 * (surface_update.c) both call these, so their surfaces are the same to
 * the bit. All of it is linear in the positions except the stored normals. */
#include "surface.h"
#include "eval_kernels.h"
#include "fill_kernels.h"

#include <string.h>

void ccs__fill_regular(const double *pos, int blk4[4][3][3], double *grid) { ccsk_fill_regular(pos, blk4, grid); }

/* Grid ids of a quad whose blocks have no missing point: the same
 * placement as ccs__fill_regular, so copying pos[ids[i]] gives its grid.
 * Returns 0 when a point is missing (a boundary patch). */
int ccs__regular_grid_ids(int blk4[4][3][3], int ids[16])
{
    static const int cx[4] = {1, 2, 2, 1}, cy[4] = {1, 1, 2, 2};
    static const int xd[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (int r = 0; r < 4; ++r)
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 3; ++x) {
                if (blk4[r][y][x] < 0) return 0;
                int gx = cx[r] + (x - 1) * xd[r][0] + (y - 1) * xd[(r + 1) & 3][0];
                int gy = cy[r] + (x - 1) * xd[r][1] + (y - 1) * xd[(r + 1) & 3][1];
                ids[4 * gy + gx] = blk4[r][y][x];
            }
    return 1;
}

/* Fan record of a vertex of k faces (fan_kernels.h) from its net ids
 * (ccs__fan_ids): the net, the limit point, the nets of the stored levels
 * relative to it (fill_kernels.h), and the normals: each sector's at
 * (2^-40, 2^-40), where the relative net still has full precision, and
 * their average. At some boundary vertices the normals of the surface
 * approach their limit only like d^0.1 at distance d, so a closed-form
 * limit would not be what any tessellation shows. A dart's normal is its
 * exact tangent plane's; its limit point and plane come from its valence's
 * masks (dart_m, ccsk_dart_masks) when given. work: ccs__fan_work(k) doubles. */
void ccs__fill_fan(const double *pos, const int *ids, int k, int flags, const double *dart_m, double *rec,
                   double *work)
{
    ccsk_fill_fan_linear(pos, ids, k, flags, dart_m, rec, work);
    const double *net = ccsk_fan_net39(rec, k, flags, work);
    double nsum[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < k; ++i) {
        double su[3], sv[3], *nrm = rec + CCSK_FAN_NORMALS_AT(k) + 3 * i;
        ccsk_fan_tangents(net, k, flags, i, su, sv);
        ccs__cross3(su, sv, nrm);
        ccs__normalize3(nrm);
        for (int x = 0; x < 3; ++x) nsum[x] += nrm[x];
    }
    ccs__normalize3(nsum);
    if ((flags & (CCSK_FAN_DART | CCSK_FAN_CORNER)) == CCSK_FAN_DART) {
        /* A dart's surface is tangent-continuous: every sector takes the
         * exact plane (ccsk_fan_dart_plane), facing as the samples do. */
        double ts[3], ta[3], n[3];
        if (dart_m) {
            ccsk_dart_ring(rec + CCSK_FAN_NET_AT, k, work);
            ccsk_dart_apply(dart_m + (2 * k + 1), work, 2 * k + 1, ts);
            ccsk_dart_apply(dart_m + 2 * (2 * k + 1), work, 2 * k + 1, ta);
        } else {
            ccsk_fan_dart_plane(rec + CCSK_FAN_NET_AT, k, ts, ta, work + 6 * CCSK_FAN_NET(k));
        }
        ccs__cross3(ts, ta, n);
        ccs__normalize3(n);
        if (n[0] * nsum[0] + n[1] * nsum[1] + n[2] * nsum[2] < 0)
            for (int x = 0; x < 3; ++x) n[x] = -n[x];
        for (int i = 0; i < k; ++i) memcpy(rec + CCSK_FAN_NORMALS_AT(k) + 3 * i, n, sizeof n);
        memcpy(nsum, n, sizeof n);
    }
    memcpy(rec + 3, nsum, sizeof nsum);
}

size_t ccs__fan_work(int k) { return CCSK_FAN_WORK(k); }

/* An EV patch's data (surface.h: level-1..3 nets, I points, c) from its
 * gathered net G (K points); C receives c = Proj G. */
void ccs__fill_ev(const ccs_table *t, int n, const double *G, double *C, double *e)
{
    int K = CCS_NET_SIZE(n);
    ccs__coefficients(t, G, C);
    const double *td = ccs__table_data(t);
    const double *phi45 = td + K + (size_t)K * K, *w1 = phi45 + 45u * K;
    const double *lambda = td;
    for (int r = 0; r < CCS_NET45; ++r)
        for (int x = 0; x < 3; ++x) {
            /* net(m) = Phi45 Lambda^(m-2) c for m = 2, 3; W1 G for m = 1. */
            double s1 = 0.0, s2 = 0.0, s3 = 0.0;
            for (int j = 0; j < K; ++j) {
                s1 += w1[(size_t)r * K + j] * G[3 * j + x];
                s2 += phi45[(size_t)r * K + j] * C[3 * j + x];
                s3 += phi45[(size_t)r * K + j] * lambda[j] * C[3 * j + x];
            }
            e[CCS_EV_NET1 + 3 * r + x] = s1;
            e[CCS_EV_NET2 + 3 * r + x] = s2;
            e[CCS_EV_NET3 + 3 * r + x] = s3;
        }
    memcpy(e + CCS_EV_I, G + 3 * (2 * n + 1), sizeof(double) * 21);
    memcpy(e + CCS_EV_COEF, C, sizeof(double) * 3 * (size_t)K);
}

/* The same numbers as ccs__fill_ev from the table transposed
 * (ccs__ev_transpose): every sum still adds its terms in the same order
 * with the same products, so the result is bit-identical, but the loops run
 * along contiguous rows and vectorise, with the sums of a block of rows held
 * in registers. On x86-64 with GCC it is also compiled for AVX2 and
 * AVX-512, chosen when the program loads: wider vectors of the same
 * multiplies and adds (no FMA contraction in ISO C mode), the same bits. */
/* Not under ThreadSanitizer: its runtime is not up when the loader runs
 * the clones' resolver (test_update crashed at the first call). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && \
    !defined(CCS_NO_TARGET_CLONES) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void ccs__fill_ev_t(const ccs_table *t, int n, const double *tr, const double *G, double *C, double *e)
{
    enum { B = 16 };
    int K = CCS_NET_SIZE(n), KP = CCS_EV_TR_KP(K);
    const double *lambda = ccs__table_data(t);
    const double *w1t = tr, *phit = w1t + (size_t)CCS_EV_TR_ROWS * K, *projt = phit + (size_t)CCS_EV_TR_ROWS * K;
    /* C = Proj G: c_j = sum over q of Proj[j][q] G_q, q ascending. */
    for (int x = 0; x < 3; ++x)
        for (int j0 = 0; j0 < KP; j0 += 8) {
            double a[8] = {0, 0, 0, 0, 0, 0, 0, 0};
            for (int q = 0; q < K; ++q) {
                const double *pq = projt + (size_t)KP * q + j0;
                double g = G[3 * q + x];
                for (int i = 0; i < 8; ++i) a[i] += pq[i] * g;
            }
            for (int i = 0; i < 8 && j0 + i < K; ++i) C[3 * (j0 + i) + x] = a[i];
        }
    /* net(1) = W1 G, net(2) = Phi45 c, net(3) = Phi45 Lambda c, j ascending,
     * each term the same expression as ccs__fill_ev's (phi lambda_j c_j
     * left to right: with x87's excess precision a product rounded into a
     * table would differ). */
    for (int x = 0; x < 3; ++x)
        for (int r0 = 0; r0 < CCS_EV_TR_ROWS; r0 += B) {
            double s1[B], s2[B], s3[B];
            for (int i = 0; i < B; ++i) s1[i] = s2[i] = s3[i] = 0.0;
            for (int j = 0; j < K; ++j) {
                size_t at = (size_t)CCS_EV_TR_ROWS * j + (size_t)r0;
                const double *w = w1t + at, *p = phit + at;
                double g = G[3 * j + x], c = C[3 * j + x], l = lambda[j];
                for (int i = 0; i < B; ++i) {
                    s1[i] += w[i] * g;
                    s2[i] += p[i] * c;
                    s3[i] += p[i] * l * c;
                }
            }
            for (int i = 0; i < B && r0 + i < CCS_NET45; ++i) {
                int r = r0 + i;
                e[CCS_EV_NET1 + 3 * r + x] = s1[i];
                e[CCS_EV_NET2 + 3 * r + x] = s2[i];
                e[CCS_EV_NET3 + 3 * r + x] = s3[i];
            }
        }
    memcpy(e + CCS_EV_I, G + 3 * (2 * n + 1), sizeof(double) * 21);
    memcpy(e + CCS_EV_COEF, C, sizeof(double) * 3 * (size_t)K);
}

size_t ccs__ev_transpose_doubles(int n)
{
    int K = CCS_NET_SIZE(n);
    return 2 * (size_t)CCS_EV_TR_ROWS * K + (size_t)CCS_EV_TR_KP(K) * K;
}

void ccs__ev_transpose(const ccs_table *t, double *tr)
{
    int K = t->K, KP = CCS_EV_TR_KP(K);
    const double *td = ccs__table_data(t), *proj = td + K, *phi45 = proj + (size_t)K * K, *w1 = phi45 + 45u * K;
    memset(tr, 0, sizeof(double) * ccs__ev_transpose_doubles((K - 8) / 2));
    double *w1t = tr, *phit = w1t + (size_t)CCS_EV_TR_ROWS * K, *projt = phit + (size_t)CCS_EV_TR_ROWS * K;
    for (int j = 0; j < K; ++j) {
        for (int r = 0; r < CCS_NET45; ++r) {
            size_t at = (size_t)CCS_EV_TR_ROWS * j + (size_t)r;
            w1t[at] = w1[(size_t)r * K + j];
            phit[at] = phi45[(size_t)r * K + j];
        }
        for (int q = 0; q < K; ++q) projt[(size_t)KP * q + j] = proj[(size_t)j * K + q];
    }
}

/* A vertex's ring record (surface.h) from the ids of its ring (the first
 * 2n+1 of a net gathered from out_he) and the coefficients C of one of its
 * patches (for the limit point and normal). */
void ccs__fill_ring(const double *pos, const int *ring_ids, int n, const double *C, double *r)
{
    for (int k = 0; k < 2 * n + 1; ++k) memcpy(r + 6 + 3 * k, pos + 3 * (size_t)ring_ids[k], sizeof(double) * 3);
    ccs__ev_corner(C, r, r + 3);
}
