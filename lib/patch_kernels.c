/* Evaluation kernels shared by the patch and surface evaluators (docs/scheme.md §3,
 * §4, §9; Stam 1998 for the eigen-basis method). The kernels themselves
 * live in eval_kernels.h, written once for C99 and OpenCL C; these are the
 * core's entry points to them, on the core's table type. */
#include "ccs_internal.h"
#include "surface.h"
#include "eval_kernels.h"

#include <math.h>
#include <string.h>

void ccs__normalize3(double *v) { ccsk_normalize3(v); }

void ccs__cross3(const double *a, const double *b, double *c) { ccsk_cross3(a, b, c); }

void ccs__bspline16(const double *pts, double s, double t, int want, double *out)
{
    ccsk_bspline16(pts, s, t, want, out);
}

int ccs__locate(double u, double v, int *cu, int *cv, double *s, double *t)
{
    return ccsk_locate(u, v, cu, cv, s, t);
}

void ccs__ev_net45(const double *net45, int m, int cu, int cv, double s,
                   double t, int want, double *out, double *nrm)
{
    ccsk_ev_net45(net45, m, cu, cv, s, t, want, out, nrm);
}

void ccs__ev_deep(const ccs_table *t, double *c, int m, int cu, int cv,
                  double s, double tt, int want, double *out, double *nrm)
{
    int K = t->K;
    const double *lambda = ccs__table_data(t), *phi = lambda + K + (size_t)K * K;
    ccsk_ev_deep(K, t->lambda_max, lambda, phi, c, m, cu, cv, s, tt, want, out, nrm);
}

void ccs__ev_corner(const double *c, double *P, double *nrm)
{
    if (P) memcpy(P, c, sizeof(double) * 3);
    if (nrm) {
        ccs__cross3(c + 3, c + 6, nrm);
        ccs__normalize3(nrm);
    }
}

void ccs__coefficients(const ccs_table *t, const double *ctrl, double *c)
{
    ccsk_coefficients(t->K, ccs__table_data(t) + t->K, ctrl, c);
}
