/* Small dense linear algebra for table generation (no LAPACK): inversion,
 * null spaces and consistent singular solves, by Gauss–Jordan elimination
 * with pivoting. Sizes are at most 2*CCS_VALENCE_HARD_CAP+8. */
#include "ccs_internal.h"

#include <math.h>
#include <string.h>

int ccs__invert(int n, const double *a, double *inv, double *work)
{
    /* Gauss–Jordan on [a | I] with partial pivoting. */
    int w = 2 * n;
    double *m = work;
    for (int r = 0; r < n; ++r) {
        memcpy(m + (size_t)r * w, a + (size_t)r * n, sizeof(double) * n);
        for (int c = 0; c < n; ++c) m[(size_t)r * w + n + c] = r == c ? 1.0 : 0.0;
    }
    for (int c = 0; c < n; ++c) {
        int piv = c;
        for (int r = c + 1; r < n; ++r)
            if (fabs(m[(size_t)r * w + c]) > fabs(m[(size_t)piv * w + c])) piv = r;
        if (m[(size_t)piv * w + c] == 0.0) return -1;
        if (piv != c)
            for (int k = 0; k < w; ++k) {
                double t = m[(size_t)c * w + k];
                m[(size_t)c * w + k] = m[(size_t)piv * w + k];
                m[(size_t)piv * w + k] = t;
            }
        double d = 1.0 / m[(size_t)c * w + c];
        for (int k = 0; k < w; ++k) m[(size_t)c * w + k] *= d;
        for (int r = 0; r < n; ++r) {
            double f = m[(size_t)r * w + c];
            if (r == c || f == 0.0) continue;
            for (int k = 0; k < w; ++k) m[(size_t)r * w + k] -= f * m[(size_t)c * w + k];
        }
    }
    for (int r = 0; r < n; ++r)
        memcpy(inv + (size_t)r * n, m + (size_t)r * w + n, sizeof(double) * n);
    return 0;
}

/* Reduced row echelon form with full pivoting of the leading `cols`
 * columns of an r x w matrix. perm[k] = column of the k-th pivot. Returns
 * the rank. */
static int rref(int rows, int cols, int w, double *m, int *perm, double tol)
{
    double scale = 0.0;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) scale = fmax(scale, fabs(m[r * w + c]));
    int used[2 * CCS_VALENCE_HARD_CAP + 8] = {0};
    int rank = 0;
    for (; rank < rows && rank < cols; ++rank) {
        int pr = -1, pc = -1;
        double best = 0.0;
        for (int r = rank; r < rows; ++r)
            for (int c = 0; c < cols; ++c)
                if (!used[c] && fabs(m[r * w + c]) > best) { best = fabs(m[r * w + c]); pr = r; pc = c; }
        if (pr < 0 || best <= tol * scale) break;
        for (int k = 0; k < w; ++k) { double t = m[rank * w + k]; m[rank * w + k] = m[pr * w + k]; m[pr * w + k] = t; }
        double d = 1.0 / m[rank * w + pc];
        for (int k = 0; k < w; ++k) m[rank * w + k] *= d;
        for (int r = 0; r < rows; ++r) {
            double f = m[r * w + pc];
            if (r == rank || f == 0.0) continue;
            for (int k = 0; k < w; ++k) m[r * w + k] -= f * m[rank * w + k];
        }
        used[pc] = 1;
        perm[rank] = pc;
    }
    return rank;
}

int ccs__null_space(int n, double *m, int d, double *ns, double tol)
{
    int perm[2 * CCS_VALENCE_HARD_CAP + 8];
    int rank = rref(n, n, n, m, perm, tol);
    if (rank != n - d) return -1;
    int is_pivot[2 * CCS_VALENCE_HARD_CAP + 8] = {0};
    for (int k = 0; k < rank; ++k) is_pivot[perm[k]] = 1;
    int v = 0;
    for (int f = 0; f < n; ++f) {
        if (is_pivot[f]) continue;
        double *x = ns + (size_t)v * n;
        for (int k = 0; k < n; ++k) x[k] = 0.0;
        x[f] = 1.0;
        for (int k = 0; k < rank; ++k) x[perm[k]] = -m[k * n + f];
        double mx = 0.0;
        for (int k = 0; k < n; ++k) mx = fmax(mx, fabs(x[k]));
        for (int k = 0; k < n; ++k) x[k] /= mx;
        ++v;
    }
    return 0;
}

int ccs__solve_consistent(int n, double *m, double *b, double *x, double tol)
{
    /* Augment in place: build [m | b] in m's storage is not possible, so
     * eliminate on a local copy (n <= 7 here, the I block). */
    double aug[8 * 9];
    int perm[8];
    if (n > 8) return -1;
    double bs = 0.0;
    for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) aug[r * (n + 1) + c] = m[r * n + c];
        aug[r * (n + 1) + n] = b[r];
        bs = fmax(bs, fabs(b[r]));
    }
    int rank = rref(n, n, n + 1, aug, perm, tol);
    for (int r = rank; r < n; ++r)
        if (fabs(aug[r * (n + 1) + n]) > 1e-9 * (bs > 0 ? bs : 1.0)) return -1;
    for (int k = 0; k < n; ++k) x[k] = 0.0;
    for (int k = 0; k < rank; ++k) x[perm[k]] = aug[k * (n + 1) + n];
    return 0;
}

void ccs__matmul(int r, int k, int c, const double *a, const double *b, double *out)
{
    for (int i = 0; i < r; ++i)
        for (int j = 0; j < c; ++j) {
            double s = 0.0;
            for (int q = 0; q < k; ++q) s += a[(size_t)i * k + q] * b[(size_t)q * c + j];
            out[(size_t)i * c + j] = s;
        }
}
