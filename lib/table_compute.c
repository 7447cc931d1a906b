/* Table generation for one (rule, delta, valence): the data of docs/scheme.md §7
 * (eigenvalues, Proj = X^-1 A, Phi45 = Psi X, W1), computed from the local
 * maps and the Fourier eigen-structure, with the residual checks that the
 * build and ccs_table_compute() rely on. */
#include "ccs_internal.h"

#include <math.h>
#include <string.h>

#define ALIGN8(x) (((x) + 7u) & ~(size_t)7u)

size_t ccs__table_scratch(int n)
{
    size_t K = CCS_NET_SIZE(n);
    size_t maps = ccs__local_maps_scratch(n), eig = ccs__eigen_scratch(n);
    return 6 * K * K + 45 * K + (maps > eig ? maps : eig);
}

ccs_status ccs__table_fill(const ccs_rule_params *p, ccs_table *t, double *data,
                           double *scratch, double tol, double residuals[2])
{
    int n = p->n, K = CCS_NET_SIZE(n);
    size_t KK = (size_t)K * K;
    double *lambda = data, *proj = data + K, *phi45 = proj + KK, *w1 = phi45 + 45 * K;
    double *A = scratch, *Abar = A + KK, *X = Abar + KK, *Xinv = X + KK;
    double *work = Xinv + KK; /* 2 K^2 */
    double *Psi = work + 2 * KK, *tmp = Psi + 45 * K;

    if (ccs__local_maps(p, A, Abar, w1, Psi, tmp)) return ccs_status_table_failed;
    if (ccs__eigen(n, Abar, lambda, X, tmp)) return ccs_status_table_failed;

    /* Orient the subdominant pair so the characteristic map has a positive
     * Jacobian: then the limit normal is c_1 x c_2 (docs/scheme.md §9). */
    {
        double pts[48], out[18];
        for (int k = 0; k < 16; ++k) {
            int r = ccs__cell_points[2][2][k];
            double a = 0.0, b = 0.0;
            for (int q = 0; q < K; ++q) {
                a += Psi[r * K + q] * X[q * K + 1];
                b += Psi[r * K + q] * X[q * K + 2];
            }
            pts[3 * k] = a; pts[3 * k + 1] = b; pts[3 * k + 2] = 0.0;
        }
        ccs__bspline16(pts, 0.5, 0.5, CCS_WANT_D1, out);
        if (out[3] * out[7] - out[4] * out[6] < 0.0)
            for (int q = 0; q < K; ++q) X[q * K + 2] = -X[q * K + 2];
    }

    if (ccs__invert(K, X, Xinv, work)) return ccs_status_table_failed;

    double r1 = 0.0, r2 = 0.0;
    for (int i = 0; i < K; ++i)
        for (int j = 0; j < K; ++j) {
            double ax = 0.0, xx = 0.0;
            for (int q = 0; q < K; ++q) {
                ax += Abar[i * K + q] * X[q * K + j];
                xx += Xinv[i * K + q] * X[q * K + j];
            }
            r1 = fmax(r1, fabs(ax - X[i * K + j] * lambda[j]));
            r2 = fmax(r2, fabs(xx - (i == j ? 1.0 : 0.0)));
        }
    if (residuals) { residuals[0] = r1; residuals[1] = r2; }
    if (!(r1 <= tol && r2 <= tol)) return ccs_status_table_failed;

    ccs__matmul(K, K, K, Xinv, A, proj);
    ccs__matmul(45, K, K, Psi, X, phi45);

    double lmax = 0.0, l1 = lambda[1];
    int c1 = l1 < 1.0;
    for (int j = 1; j < K; ++j) lmax = fmax(lmax, fabs(lambda[j]));
    for (int j = 3; j < K; ++j) if (!(fabs(lambda[j]) < l1 - 1e-12)) c1 = 0;
    t->magic = CCS_TABLE_MAGIC;
    t->valence = n;
    t->K = K;
    t->rule = p->rule;
    t->delta = p->delta;
    t->lambda_max = lmax;
    t->lambda1 = l1;
    t->c1_spectrum = c1;
    t->reserved = 0;
    return ccs_status_ok;
}

size_t ccs_table_bytes(int valence)
{
    if (valence < 3 || valence == 4 || valence > CCS_VALENCE_HARD_CAP) return 0;
    size_t K = CCS_NET_SIZE(valence);
    return ALIGN8(sizeof(ccs_table)) + sizeof(double) * (CCS_TABLE_DOUBLES(K) + ccs__table_scratch(valence));
}

ccs_status ccs_table_compute(const ccs_scheme *scheme, int valence, void *memory,
                             size_t bytes, const ccs_table **out_table)
{
    ccs_rule_params p;
    ccs_status st;
    if (!memory || !out_table) return ccs_status_invalid_argument;
    if (((size_t)memory & 7u) != 0) return ccs_status_invalid_argument;
    if ((st = ccs__rule_params(scheme, valence, &p)) != ccs_status_ok) return st;
    if (valence == 4) return ccs_status_invalid_valence; /* regular: no table */
    if (bytes < ccs_table_bytes(valence)) return ccs_status_workspace_too_small;
    ccs_table *t = (ccs_table *)memory;
    size_t off = ALIGN8(sizeof(ccs_table));
    double *data = (double *)((char *)memory + off);
    size_t K = CCS_NET_SIZE(valence);
    st = ccs__table_fill(&p, t, data, data + CCS_TABLE_DOUBLES(K), CCS_TABLE_TOL_RUNTIME, NULL);
    if (st != ccs_status_ok) return st;
    t->data = NULL;
    t->data_offset = off;
    t->size = off + sizeof(double) * CCS_TABLE_DOUBLES(K);
    *out_table = t;
    return ccs_status_ok;
}

size_t ccs_table_size(const ccs_table *table) { return table ? table->size : 0; }
int ccs_table_valence(const ccs_table *table) { return table ? table->valence : 0; }

ccs_scheme ccs_table_scheme(const ccs_table *table)
{
    ccs_scheme s = {ccs_rule_catmull_clark, 1.0};
    if (table) { s.rule = (ccs_rule)table->rule; s.delta = table->delta; }
    return s;
}
