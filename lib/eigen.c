/* Eigen-structure of the modified local subdivision matrix Abar from its
 * Fourier blocks (docs/scheme.md §4, §5; Stam 1998 for the method). Abar is block
 * lower-triangular: the 1-ring (V, E, F) maps to itself, the 7 I points
 * depend on ring and I. The ring part is rotation-symmetric, so each
 * Fourier mode omega gives a 2x2 block (3x3 for omega = 0) read off by
 * applying Abar to the mode; its eigenvectors are extended to the I points
 * by solving (lambda I - C) y = B r. The I block C has the fixed spectrum
 * {1/8, 1/8, 1/16, 1/16, 1/32, 1/32, 1/64}. All eigenvalues are real
 * (docs/scheme.md §5), so every eigenspace has a real basis: the real and imaginary
 * parts of the complex Fourier eigenvectors. Nothing here depends on the
 * rule: the blocks are read from Abar. */
#include "ccs_internal.h"

#include <math.h>
#include <string.h>

static const double ccs_pi = 3.14159265358979323846;

typedef struct cplx { double re, im; } cplx;
static cplx cmul(cplx a, cplx b) { cplx r = {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; return r; }
static cplx csub(cplx a, cplx b) { cplx r = {a.re - b.re, a.im - b.im}; return r; }
static double cabs2(cplx a) { return a.re * a.re + a.im * a.im; }
static cplx csqrt_(cplx a)
{
    double m = sqrt(sqrt(cabs2(a)));
    double t = 0.5 * atan2(a.im, a.re);
    cplx r = {m * cos(t), m * sin(t)};
    return r;
}

size_t ccs__eigen_scratch(int n)
{
    return 4u * (2 * n + 1) + 64;
}

/* y = ring part of Abar applied to ring vector x. */
static void apply_ring(int n, const double *Abar, const double *x, double *y)
{
    int K = CCS_NET_SIZE(n), R = 2 * n + 1;
    for (int r = 0; r < R; ++r) {
        double s = 0.0;
        for (int c = 0; c < R; ++c) s += Abar[r * K + c] * x[c];
        y[r] = s;
    }
}

/* Extends ring eigenvector r (lambda) to the I points, writing column col
 * of X; returns 0 or -1. */
static int extend(int n, const double *Abar, double lambda, const double *r,
                  double *X, int col)
{
    int K = CCS_NET_SIZE(n), R = 2 * n + 1;
    double m[49], b[7], y[7];
    for (int i = 0; i < 7; ++i) {
        double s = 0.0;
        for (int c = 0; c < R; ++c) s += Abar[(R + i) * K + c] * r[c];
        b[i] = s;
        for (int j = 0; j < 7; ++j) m[i * 7 + j] = (i == j ? lambda : 0.0) - Abar[(R + i) * K + R + j];
    }
    if (ccs__solve_consistent(7, m, b, y, 1e-10)) return -1;
    double mx = 0.0;
    for (int k = 0; k < R; ++k) mx = fmax(mx, fabs(r[k]));
    for (int k = 0; k < 7; ++k) mx = fmax(mx, fabs(y[k]));
    if (!(mx > 0.0)) return -1;
    for (int k = 0; k < R; ++k) X[k * K + col] = r[k] / mx;
    for (int k = 0; k < 7; ++k) X[(R + k) * K + col] = y[k] / mx;
    return 0;
}

/* Null vector of a 3x3 matrix of rank 2: the largest cross product of two
 * rows. */
static void null3(const double m[9], double v[3])
{
    double best = -1.0;
    for (int a = 0; a < 3; ++a) {
        int b = (a + 1) % 3;
        const double *p = m + 3 * a, *q = m + 3 * b;
        double c[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
        double l = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        if (l > best) { best = l; v[0] = c[0]; v[1] = c[1]; v[2] = c[2]; }
    }
}

int ccs__eigen(int n, const double *Abar, double *lambda, double *X, double *scratch)
{
    int K = CCS_NET_SIZE(n), R = 2 * n + 1;
    double *xc = scratch, *xs = xc + R, *yc = xs + R, *ys = yc + R;
    int col = 3; /* 0: lambda = 1; 1, 2: subdominant pair */
    memset(X, 0, sizeof(double) * K * K);

    /* omega = 0: basis V, sum of E, sum of F. */
    double B3[9];
    for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < R; ++k) xc[k] = 0.0;
        if (c == 0) xc[0] = 1.0;
        else for (int j = 0; j < n; ++j) xc[(c == 1 ? 1 : n + 1) + j] = 1.0;
        apply_ring(n, Abar, xc, yc);
        B3[0 * 3 + c] = yc[0];
        B3[1 * 3 + c] = yc[1];
        B3[2 * 3 + c] = yc[n + 1];
    }
    {
        double tr = B3[0] + B3[4] + B3[8];
        double det = B3[0] * (B3[4] * B3[8] - B3[5] * B3[7]) - B3[1] * (B3[3] * B3[8] - B3[5] * B3[6])
                   + B3[2] * (B3[3] * B3[7] - B3[4] * B3[6]);
        double p = tr - 1.0, q = det, disc = p * p - 4.0 * q;
        if (disc < -1e-14) return -1;
        double sq = sqrt(disc > 0 ? disc : 0);
        double roots[3] = {1.0, 0.5 * (p + sq), 0.5 * (p - sq)};
        for (int e = 0; e < 3; ++e) {
            double m[9], v[3] = {0.0, 0.0, 0.0};
            memcpy(m, B3, sizeof m);
            for (int d = 0; d < 3; ++d) m[d * 4] -= roots[e];
            null3(m, v);
            for (int k = 0; k < R; ++k) xc[k] = 0.0;
            xc[0] = v[0];
            for (int j = 0; j < n; ++j) { xc[1 + j] = v[1]; xc[n + 1 + j] = v[2]; }
            int c0 = e == 0 ? 0 : col++;
            lambda[c0] = roots[e];
            if (extend(n, Abar, roots[e], xc, X, c0)) return -1;
        }
        /* Affine invariance: the lambda = 1 vector is all ones. */
        for (int k = 0; k < K; ++k) {
            if (fabs(X[k * K] / X[0] - 1.0) > 1e-10) return -1;
            X[k * K] = 1.0;
        }
    }

    /* omega = 1..n/2: 2x2 complex blocks on the E and F modes. */
    for (int w = 1; 2 * w <= n; ++w) {
        cplx M[2][2];
        for (int c = 0; c < 2; ++c) {
            for (int k = 0; k < R; ++k) xc[k] = xs[k] = 0.0;
            for (int j = 0; j < n; ++j) {
                double a = 2.0 * ccs_pi * w * j / n;
                xc[(c ? n + 1 : 1) + j] = cos(a);
                xs[(c ? n + 1 : 1) + j] = sin(a);
            }
            apply_ring(n, Abar, xc, yc);
            apply_ring(n, Abar, xs, ys);
            M[0][c].re = yc[1];     M[0][c].im = ys[1];
            M[1][c].re = yc[n + 1]; M[1][c].im = ys[n + 1];
        }
        cplx tr = {M[0][0].re + M[1][1].re, M[0][0].im + M[1][1].im};
        cplx det = csub(cmul(M[0][0], M[1][1]), cmul(M[0][1], M[1][0]));
        cplx four_det = {4.0 * det.re, 4.0 * det.im};
        cplx sq = csqrt_(csub(cmul(tr, tr), four_det));
        for (int e = 0; e < 2; ++e) {
            double sgn = e == 0 ? 1.0 : -1.0;
            cplx lam = {0.5 * (tr.re + sgn * sq.re), 0.5 * (tr.im + sgn * sq.im)};
            if (fabs(lam.im) > 1e-9) return -1;
            double l = lam.re;
            /* Null vector of M - l I. */
            cplx a1 = M[0][1], b1 = {l - M[0][0].re, -M[0][0].im};
            cplx a2 = {l - M[1][1].re, -M[1][1].im}, b2 = M[1][0];
            cplx zE, zF;
            double off = fmax(fmax(cabs2(a1), cabs2(b1)), fmax(cabs2(a2), cabs2(b2)));
            if (off < 1e-24) {
                /* M = l I (e.g. omega = n/2 of plain CC, both roots 1/4):
                 * every vector is an eigenvector; take the E and F modes. */
                cplx one = {1.0, 0.0}, zero = {0.0, 0.0};
                zE = e == 0 ? one : zero;
                zF = e == 0 ? zero : one;
            } else if (cabs2(a1) + cabs2(b1) >= cabs2(a2) + cabs2(b2)) { zE = a1; zF = b1; }
            else { zE = a2; zF = b2; }
            /* Rotate the phase so the larger component is real. */
            cplx big = cabs2(zE) >= cabs2(zF) ? zE : zF;
            double bm = sqrt(cabs2(big));
            if (!(bm > 0.0)) return -1;
            cplx ph = {big.re / bm, -big.im / bm};
            zE = cmul(zE, ph);
            zF = cmul(zF, ph);
            for (int k = 0; k < R; ++k) xc[k] = xs[k] = 0.0;
            for (int j = 0; j < n; ++j) {
                double a = 2.0 * ccs_pi * w * j / n;
                cplx m = {cos(a), sin(a)};
                cplx pe = cmul(zE, m), pf = cmul(zF, m);
                xc[1 + j] = pe.re; xs[1 + j] = pe.im;
                xc[n + 1 + j] = pf.re; xs[n + 1 + j] = pf.im;
            }
            int first = (w == 1 && e == 0) ? 1 : col;
            if (!(w == 1 && e == 0)) col += (2 * w == n) ? 1 : 2;
            lambda[first] = l;
            if (extend(n, Abar, l, xc, X, first)) return -1;
            if (2 * w != n) {
                lambda[first + 1] = l;
                if (extend(n, Abar, l, xs, X, first + 1)) return -1;
            }
        }
    }

    /* The I block. */
    static const double ib[4] = {1.0 / 8, 1.0 / 16, 1.0 / 32, 1.0 / 64};
    for (int e = 0; e < 4; ++e) {
        int d = e < 3 ? 2 : 1;
        double m[49], ns[14];
        for (int i = 0; i < 7; ++i)
            for (int j = 0; j < 7; ++j)
                m[i * 7 + j] = Abar[(R + i) * K + R + j] - (i == j ? ib[e] : 0.0);
        if (ccs__null_space(7, m, d, ns, 1e-9)) return -1;
        for (int v = 0; v < d; ++v) {
            lambda[col] = ib[e];
            for (int k = 0; k < 7; ++k) X[(R + k) * K + col] = ns[v * 7 + k];
            ++col;
        }
    }
    return col == K ? 0 : -1;
}
