/* Evaluation of a whole ptex face on a uniform grid (tessellation): the
 * grid points of each regular patch share their B-spline basis rows, so a
 * point costs the contraction of 4 column sums instead of a full bicubic
 * evaluation; extraordinary and fan patches go through the per-sample
 * kernel. Each grid point is owned by the patch ccs_surface_evaluate would
 * pick for it, and a regular patch's point gets the same value as there to
 * rounding. */
#include "surface.h"
#include "eval_kernels.h"

#include <math.h>
#include <string.h>

/* Largest grid resolution: 2^12 points a side per ptex face. */
#define GRID_MAX 4096
/* Sub-grids of up to this many intervals per patch share a basis table
 * (6.3 KB of stack); finer ones compute the basis per point. */
#define BASIS_MAX 64

static void put3(double *dst, size_t i, const double *v)
{
    if (dst) memcpy(dst + 3 * i, v, sizeof(double) * 3);
}

/* Points of one grid row handled together (stack: 3 x 64 x 24 bytes). */
#define ROW_CHUNK 64

/* Unit normals of m points from their Su, Sv (3 reals each, contiguous):
 * a pass of its own, so that consecutive points' square roots and
 * divisions overlap instead of each waiting on the last. */
static void unit_normals(int m, const double *Su, const double *Sv, double *N)
{
    double l2[ROW_CHUNK], inv[ROW_CHUNK];
    for (int k = 0; k < m; ++k) {
        const double *a = Su + 3 * k, *b = Sv + 3 * k;
        double n0 = a[1] * b[2] - a[2] * b[1], n1 = a[2] * b[0] - a[0] * b[2], n2 = a[0] * b[1] - a[1] * b[0];
        N[3 * k] = n0; N[3 * k + 1] = n1; N[3 * k + 2] = n2;
        l2[k] = n0 * n0 + n1 * n1 + n2 * n2;
    }
    /* Its own loop, so that it vectorises (-fno-math-errno: sqrt of a
     * negative would only set errno, and l2 >= 0). */
    for (int k = 0; k < m; ++k) inv[k] = 1.0 / sqrt(l2[k]);
    for (int k = 0; k < m; ++k) {
        if (l2[k] > 1e-280 && l2[k] < 1e280) {
            N[3 * k] *= inv[k]; N[3 * k + 1] *= inv[k]; N[3 * k + 2] *= inv[k];
        } else {
            ccsk_normalize3(N + 3 * k);  /* rescales, or (0,0,1) for 0 */
        }
    }
}

/* Points (i0..i1) x (j0..j1) of a regular patch whose local coordinates
 * are (i - base_i) / r, (j - base_j) / r. */
static void grid_regular(const double *pts, int res, int r, int i0, int i1, int j0, int j1, int base_i, int base_j,
                         double scale, int want, const ccs_outputs *out, const double *bs)
{
    const int d2 = (want & CCS_WANT_D2) != 0;
    for (int j = j0; j <= j1; ++j) {
        double t = (double)(j - base_j) / r, Nt[4], Dt[4], DDt[4];
        ccsk_basis(t, Nt, Dt, DDt);
        /* Column sums along t: value, d/dt, d2/dt2 at each of the 4 columns. */
        double c0[4][3], c1[4][3], c2[4][3];
        for (int a = 0; a < 4; ++a)
            for (int x = 0; x < 3; ++x) {
                double p0 = pts[3 * a + x], p1 = pts[12 + 3 * a + x], p2 = pts[24 + 3 * a + x], p3 = pts[36 + 3 * a + x];
                c0[a][x] = Nt[0] * p0 + Nt[1] * p1 + Nt[2] * p2 + Nt[3] * p3;
                c1[a][x] = Dt[0] * p0 + Dt[1] * p1 + Dt[2] * p2 + Dt[3] * p3;
                c2[a][x] = d2 ? DDt[0] * p0 + DDt[1] * p1 + DDt[2] * p2 + DDt[3] * p3 : 0.0;
            }
        for (int c0i = i0; c0i <= i1; c0i += ROW_CHUNK) {
            const int m = i1 - c0i + 1 < ROW_CHUNK ? i1 - c0i + 1 : ROW_CHUNK;
            double P[3 * ROW_CHUNK], Su[3 * ROW_CHUNK], Sv[3 * ROW_CHUNK];
            const size_t q0 = (size_t)j * (size_t)(res + 1) + (size_t)c0i;
            for (int k = 0; k < m; ++k) {
                const int i = c0i + k;
                double Nb[4], Db[4], DDb[4];
                const double *Ns = Nb, *Ds = Db, *DDs = DDb;
                if (bs) {
                    Ns = bs + 12 * (i - base_i); Ds = Ns + 4; DDs = Ns + 8;
                } else {
                    ccsk_basis((double)(i - base_i) / r, Nb, Db, DDb);
                }
                for (int x = 0; x < 3; ++x) {
                    P[3 * k + x] = Ns[0] * c0[0][x] + Ns[1] * c0[1][x] + Ns[2] * c0[2][x] + Ns[3] * c0[3][x];
                    Su[3 * k + x] = Ds[0] * c0[0][x] + Ds[1] * c0[1][x] + Ds[2] * c0[2][x] + Ds[3] * c0[3][x];
                    Sv[3 * k + x] = Ns[0] * c1[0][x] + Ns[1] * c1[1][x] + Ns[2] * c1[2][x] + Ns[3] * c1[3][x];
                }
                if (d2) {
                    double o[9];
                    const double s2 = scale * scale;
                    for (int x = 0; x < 3; ++x) {
                        o[x] = DDs[0] * c0[0][x] + DDs[1] * c0[1][x] + DDs[2] * c0[2][x] + DDs[3] * c0[3][x];
                        o[3 + x] = Ds[0] * c1[0][x] + Ds[1] * c1[1][x] + Ds[2] * c1[2][x] + Ds[3] * c1[3][x];
                        o[6 + x] = Ns[0] * c2[0][x] + Ns[1] * c2[1][x] + Ns[2] * c2[2][x] + Ns[3] * c2[3][x];
                    }
                    for (int x = 0; x < 9; ++x) o[x] *= s2;
                    put3(out->Suu, q0 + (size_t)k, o);
                    put3(out->Suv, q0 + (size_t)k, o + 3);
                    put3(out->Svv, q0 + (size_t)k, o + 6);
                }
            }
            if (out->N) unit_normals(m, Su, Sv, out->N + 3 * q0);
            if (out->P) memcpy(out->P + 3 * q0, P, sizeof(double) * 3 * (size_t)m);
            if (out->Su || out->Sv)
                for (int k = 0; k < 3 * m; ++k) { Su[k] *= scale; Sv[k] *= scale; }
            if (out->Su) memcpy(out->Su + 3 * q0, Su, sizeof(double) * 3 * (size_t)m);
            if (out->Sv) memcpy(out->Sv + 3 * q0, Sv, sizeof(double) * 3 * (size_t)m);
            if (out->flags) memset(out->flags + q0, 0, (size_t)m);
        }
    }
}

ccs_status ccs_surface_evaluate_grid(const ccs_surface *s, int face, int res, const ccs_outputs *out, ccs_error *err)
{
    if (!s || s->magic != CCS_SURFACE_MAGIC || !out) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL surface or outputs");
        return ccs_status_invalid_argument;
    }
    if (face < 0 || face >= s->ptex_count) {
        ccs__set_error(err, ccs_status_face_out_of_range, face, -1, -1, -1, "face %d outside [0,%d)", face, s->ptex_count);
        return ccs_status_face_out_of_range;
    }
    if (res < 1 || res > GRID_MAX || (res & (res - 1))) {
        ccs__set_error(err, ccs_status_invalid_argument, face, -1, -1, -1,
                       "grid resolution %d is not a power of two in [1,%d]", res, GRID_MAX);
        return ccs_status_invalid_argument;
    }
    int d = CCS_CAT(s, s->off_ptex_depth, unsigned char)[face], side = 1 << d;
    int want = CCS_WANT_P | CCS_WANT_D1 | ((out->Suu || out->Suv || out->Svv) ? CCS_WANT_D2 : 0) |
               (out->N ? CCS_WANT_N : 0);
    const ccs_patch *patches = CCS_CAT(s, s->off_patches, ccs_patch) + CCS_CAT(s, s->off_ptex_patch, int)[face];
    const double *data = CCS_CAT(s, s->off_data, double);
    /* Basis values (N, D, DD) at i / r, shared by every regular patch. */
    double basis[12 * (BASIS_MAX + 1)];
    int basis_r = 0;
    for (int cj = 0; cj < side; ++cj)
        for (int ci = 0; ci < side; ++ci) {
            /* Grid points owned by cell (ci, cj): floor(u 2^d) = ci, with the
             * last cell also taking u = 1 (as ccsk_ptex_cell). */
            int i0 = (int)(((long long)ci * res + side - 1) / side), i1 = (int)(((long long)(ci + 1) * res - 1) / side);
            int j0 = (int)(((long long)cj * res + side - 1) / side), j1 = (int)(((long long)(cj + 1) * res - 1) / side);
            if (ci == side - 1) i1 = res;
            if (cj == side - 1) j1 = res;
            if (i0 > i1 || j0 > j1) continue;
            const ccs_patch *pt = patches + (cj << d) + ci;
            if (CCS_REC_REGULAR(pt->word) && res >= side) {
                int r = res / side;
                if (r != basis_r) {
                    basis_r = r;
                    for (int i = 0; i <= r && r <= BASIS_MAX; ++i)
                        ccsk_basis((double)i / r, basis + 12 * i, basis + 12 * i + 4, basis + 12 * i + 8);
                }
                ccsk_patchv pv;
                double pts[48];
                ccsk_patch_decode(pt->word, pt->data, pt->ring, pt->coef, data, CCS_CAT(s, s->off_grid, int), &pv);
                ccsk_regular_points(&pv, pts);
                grid_regular(pts, res, r, i0, i1, j0, j1, ci * r, cj * r, (double)side, want, out,
                             r <= BASIS_MAX ? basis : NULL);
                continue;
            }
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i) {
                    ccs_sample q = {face, (double)i / res, (double)j / res};
                    size_t at = (size_t)j * (size_t)(res + 1) + (size_t)i;
                    double P[3], Su[3], Sv[3], Suu[3], Suv[3], Svv[3], N[3];
                    unsigned char fl;
                    ccs_outputs one = {out->P ? P : NULL, out->Su ? Su : NULL, out->Sv ? Sv : NULL,
                                       out->Suu ? Suu : NULL, out->Suv ? Suv : NULL, out->Svv ? Svv : NULL,
                                       out->N ? N : NULL, &fl};
                    ccs_surface_evaluate(s, &q, 1, &one, NULL);
                    put3(out->P, at, P);
                    put3(out->Su, at, Su);
                    put3(out->Sv, at, Sv);
                    put3(out->Suu, at, Suu);
                    put3(out->Suv, at, Suv);
                    put3(out->Svv, at, Svv);
                    put3(out->N, at, N);
                    if (out->flags) out->flags[at] = fl;
                }
        }
    return ccs_status_ok;
}
