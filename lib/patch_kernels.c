/* Evaluation kernels shared by the patch and surface evaluators (SPEC §3,
 * §4, §9; Stam 1998 for the eigen-basis method). A regular patch is a
 * bicubic B-spline. An extraordinary patch is located in its level-m ring
 * of 12 B-spline subpatches; level 1 uses a 45-point net from W1 (plain
 * step, then modified step), levels m >= 2 the eigen expansion
 * ctrl_b = sum_j lambda_j^(m-2) Phi_bj c_j with c = Proj G. Powers are taken relative to the largest |lambda_j| (j >= 1)
 * so that neither lambda^m nor the 2^m derivative scale under- or
 * overflows before they meet, and the lambda = 1 term is left out of
 * derivatives (SPEC §4 Numerics). */
#include "ccs_internal.h"

#include <math.h>
#include <string.h>

void ccs__normalize3(double *v)
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0.0 && isfinite(l)) { v[0] /= l; v[1] /= l; v[2] /= l; }
    else if (!(l > 0.0)) { v[0] = v[1] = 0.0; v[2] = 1.0; }
    else {
        /* Overflowed length: rescale first. */
        double m = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
        v[0] /= m; v[1] /= m; v[2] /= m;
        ccs__normalize3(v);
    }
}

void ccs__cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static void basis(double t, double *N, double *D, double *DD)
{
    double t2 = t * t, t3 = t2 * t, s = 1.0 - t;
    N[0] = s * s * s / 6.0;
    N[1] = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
    N[2] = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
    N[3] = t3 / 6.0;
    D[0] = -0.5 * s * s;
    D[1] = 1.5 * t2 - 2.0 * t;
    D[2] = -1.5 * t2 + t + 0.5;
    D[3] = 0.5 * t2;
    DD[0] = s;
    DD[1] = 3.0 * t - 2.0;
    DD[2] = 1.0 - 3.0 * t;
    DD[3] = t;
}

void ccs__bspline16(const double *pts, double s, double t, int want, double *out)
{
    double Ns[4], Ds[4], DDs[4], Nt[4], Dt[4], DDt[4];
    basis(s, Ns, Ds, DDs);
    basis(t, Nt, Dt, DDt);
    /* Contract along u first: r0 = sum N p, r1 = sum N' p, r2 = sum N'' p. */
    double r0[4][3], r1[4][3], r2[4][3];
    for (int b = 0; b < 4; ++b)
        for (int x = 0; x < 3; ++x) {
            const double *p = pts + 12 * b + x;
            r0[b][x] = Ns[0] * p[0] + Ns[1] * p[3] + Ns[2] * p[6] + Ns[3] * p[9];
            r1[b][x] = Ds[0] * p[0] + Ds[1] * p[3] + Ds[2] * p[6] + Ds[3] * p[9];
            r2[b][x] = (want & CCS_WANT_D2) ? DDs[0] * p[0] + DDs[1] * p[3] + DDs[2] * p[6] + DDs[3] * p[9] : 0.0;
        }
    for (int x = 0; x < 3; ++x) {
        double P = 0, Su = 0, Sv = 0, Suu = 0, Suv = 0, Svv = 0;
        for (int b = 0; b < 4; ++b) {
            P += Nt[b] * r0[b][x];
            Su += Nt[b] * r1[b][x];
            Sv += Dt[b] * r0[b][x];
            Suu += Nt[b] * r2[b][x];
            Suv += Dt[b] * r1[b][x];
            Svv += DDt[b] * r0[b][x];
        }
        out[x] = P; out[3 + x] = Su; out[6 + x] = Sv;
        out[9 + x] = Suu; out[12 + x] = Suv; out[15 + x] = Svv;
    }
}

int ccs__locate(double u, double v, int *cu, int *cv, double *s, double *t)
{
    int e;
    (void)frexp(u > v ? u : v, &e);
    int m = 1 - e;
    if (m < 1) m = 1;
    double U = ldexp(u, m + 1), V = ldexp(v, m + 1);
    int a = (int)U, b = (int)V;
    if (a > 3) a = 3;
    if (b > 3) b = 3;
    *cu = a; *cv = b;
    *s = U - a; *t = V - b;
    return m;
}

static double ipow(double b, unsigned e)
{
    double r = 1.0;
    while (e) {
        if (e & 1u) r *= b;
        e >>= 1;
        if (e) b *= b;
    }
    return r;
}

static void scale_out(double *out, double d1, double d2)
{
    for (int k = 3; k < 9; ++k) out[k] *= d1;
    for (int k = 9; k < 18; ++k) out[k] *= d2;
}

void ccs__ev_net45(const double *net45, int m, int cu, int cv, double s,
                   double t, int want, double *out, double *nrm)
{
    double pts[48];
    const signed char *idx = ccs__cell_points[cv][cu];
    for (int k = 0; k < 16; ++k) memcpy(pts + 3 * k, net45 + 3 * idx[k], sizeof(double) * 3);
    ccs__bspline16(pts, s, t, want, out);
    if (nrm) ccs__cross3(out + 3, out + 6, nrm);
    double d1 = ldexp(1.0, m + 1);
    scale_out(out, d1, d1 * d1);
}

void ccs__ev_deep(const ccs_table *t, double *c, int m, int cu, int cv,
                  double s, double tt, int want, double *out, double *nrm)
{
    int K = t->K;
    const double *lambda = ccs__table_data(t), *phi = lambda + K + (size_t)K * K;
    double L = t->lambda_max;
    unsigned e = (unsigned)(m - 2);
    for (int j = 1; j < K; ++j) {
        double r = ipow(lambda[j] / L, e);
        c[3 * j] *= r; c[3 * j + 1] *= r; c[3 * j + 2] *= r;
    }
    double pts[48];
    const signed char *idx = ccs__cell_points[cv][cu];
    for (int k = 0; k < 16; ++k) {
        const double *row = phi + (size_t)idx[k] * K;
        double x = 0, y = 0, z = 0;
        for (int j = 1; j < K; ++j) {
            x += row[j] * c[3 * j];
            y += row[j] * c[3 * j + 1];
            z += row[j] * c[3 * j + 2];
        }
        pts[3 * k] = x; pts[3 * k + 1] = y; pts[3 * k + 2] = z;
    }
    ccs__bspline16(pts, s, tt, want, out);
    if (nrm) ccs__cross3(out + 3, out + 6, nrm);
    double lp = ipow(L, e);
    for (int x = 0; x < 3; ++x) out[x] = c[x] + lp * out[x];
    scale_out(out, 8.0 * ipow(2.0 * L, e), 64.0 * ipow(4.0 * L, e));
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
    int K = t->K;
    const double *proj = ccs__table_data(t) + K;
    for (int j = 0; j < K; ++j) {
        const double *row = proj + (size_t)j * K;
        double x = 0, y = 0, z = 0;
        for (int q = 0; q < K; ++q) {
            x += row[q] * ctrl[3 * q];
            y += row[q] * ctrl[3 * q + 1];
            z += row[q] * ctrl[3 * q + 2];
        }
        c[3 * j] = x; c[3 * j + 1] = y; c[3 * j + 2] = z;
    }
}

