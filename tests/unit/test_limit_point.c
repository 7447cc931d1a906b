/* The corner (0,0) of an extraordinary patch.
 *  - P equals the closed-form Catmull-Clark limit point
 *    (n^2 V + 4 sum E + sum F) / (n (n+5))  (docs/scheme.md §1: the modification keeps it)
 *  - status ccs_status_ok_corner and all derivatives exactly 0
 *  - the unit normal of ccs_patch_normal equals an independent closed form:
 *    one plain CC step of the 1-ring (level 1, never modified), then the
 *    left eigenvector of the omega = 1 Fourier block of the modified step,
 *        M = [[1/4 + s(1+c)/8, s(1+conj z)/16], [s(1+z)/4, s/4]],
 *        z = exp(2 pi i/n), c = cos(2 pi/n), s = delta + (1-delta) c,
 *    applied to the Fourier coefficients (e^, f^) of the level-1 ring gives
 *    the complex tangent q; N ~ Im q x Re q (E_j counter-clockwise).
 *  - and the normal Su x Sv along rays (t,t), (t,0.3t), t = 2^-m, converges
 *    to it like rho^m, rho = (largest other eigenvalue)/lambda1 (docs/scheme.md §5).
 * For schemes without a static table (paper at a chosen delta, valence above
 * the static range) ccs_table_compute + ccs_patch_evaluate_table are used. */
#include "unit_util.h"

static double g_perturb = 0; /* set by --fail-demo: perturbs the oracle */

static void closed_form_limit(int n, const double *g, double out[3]) {
    int j, c;
    for (c = 0; c < 3; ++c) {
        double se = 0, sf = 0;
        for (j = 0; j < n; ++j) { se += g[3 * (1 + j) + c]; sf += g[3 * (1 + n + j) + c]; }
        out[c] = ((double)n * n * g[c] + 4 * se + sf) / ((double)n * (n + 5)) + g_perturb;
    }
}

/* Closed-form spectrum pieces of docs/scheme.md §5 for the omega block. */
static double omega_root(int n, double delta, int w, int larger) {
    double cw = cos(2 * M_PI * w / n), s = delta + (1 - delta) * cw;
    double tr = 0.25 + s * (3 + cw) / 8, det = s / 16;
    double disc = sqrt(fmax(tr * tr - 4 * det, 0));
    return larger ? (tr + disc) / 2 : (tr - disc) / 2;
}

/* Is lambda1 (omega = 1, larger root) strictly subdominant? *rho = the
 * largest other eigenvalue (below 1) over lambda1: the rate at which the
 * normal along a ray converges per level. */
static int c1_spectrum(int n, double delta, double *rho) {
    double l1 = omega_root(n, delta, 1, 1), mu = 0.125;
    double a = 0.75 - 7.0 / (4 * n), b = 1.0 / 16 - 3.0 / (16 * n);
    double mu0 = (a + sqrt(a * a - 4 * b)) / 2;
    int w;
    if (mu0 > mu) mu = mu0;
    for (w = 2; w <= n / 2; ++w) {
        double r1 = fabs(omega_root(n, delta, w, 1)), r2 = fabs(omega_root(n, delta, w, 0));
        if (r1 > mu) mu = r1;
        if (r2 > mu) mu = r2;
    }
    if (fabs(omega_root(n, delta, 1, 0)) > mu) mu = fabs(omega_root(n, delta, 1, 0));
    *rho = mu / l1;
    return l1 > mu * (1 + 1e-3);
}

static void closed_form_normal(int n, double delta, const double *g, double nrm[3]) {
    double F1[UU_MAXN][3], E1[UU_MAXN][3];
    double th = 2 * M_PI / n, c = cos(th), s = delta + (1 - delta) * c;
    double lam = omega_root(n, delta, 1, 1);
    double m00 = 0.25 + s * (1 + c) / 8;
    /* left eigenvector: le = s(1+z)/4 (complex), lf = lam - m00 (real) */
    double le_re = s * (1 + cos(th)) / 4, le_im = s * sin(th) / 4, lf = lam - m00;
    double qre[3] = {0, 0, 0}, qim[3] = {0, 0, 0}, len;
    int j, k;
    const double *V = g;
    for (j = 0; j < n; ++j) {
        const double *Ej = g + 3 * (1 + j), *Ej1 = g + 3 * (1 + (j + 1) % n), *Fj = g + 3 * (1 + n + j);
        for (k = 0; k < 3; ++k) F1[j][k] = (V[k] + Ej[k] + Ej1[k] + Fj[k]) / 4;
    }
    for (j = 0; j < n; ++j)
        for (k = 0; k < 3; ++k)
            E1[j][k] = (V[k] + g[3 * (1 + j) + k] + F1[(j + n - 1) % n][k] + F1[j][k]) / 4;
    /* e^ = sum_j E1_j z^-j, f^ = sum_j F1_j z^-j ; q = le e^ + lf f^ */
    for (j = 0; j < n; ++j) {
        double cr = cos(th * j), ci = -sin(th * j);
        for (k = 0; k < 3; ++k) {
            double er = E1[j][k] * cr, ei = E1[j][k] * ci;
            qre[k] += le_re * er - le_im * ei + lf * F1[j][k] * cr;
            qim[k] += le_re * ei + le_im * er + lf * F1[j][k] * ci;
        }
    }
    uu_cross(qim, qre, nrm);
    len = uu_norm(nrm);
    for (k = 0; k < 3; ++k) nrm[k] /= len;
}

typedef struct evaluator {
    const ccs_scheme *scheme; int n; const ccs_table *table;
} evaluator;

static ccs_status eval(const evaluator *e, const double *g, double u, double v, double out[18]) {
    return e->table ? ccs_patch_evaluate_table(e->table, g, u, v, out)
                    : ccs_patch_evaluate(e->scheme, e->n, g, u, v, out);
}

static double worst_p = 0, worst_n = 0, worst_ray = 0;

static void run_case(const evaluator *e, double delta, const char *label, tu_rng *r) {
    int trial, n = e->n;
    double g[3 * UU_K(UU_MAXN)];
    for (trial = 0; trial < 6; ++trial) {
        double out[18], ref[3], nref[3], G, rho = 1;
        ccs_status st;
        int i;
        if (trial < 3) uu_nice_net(n, r, 0.15, g); else uu_random_net(n, r, g);
        G = uu_maxabs(g, 3 * UU_K(n));
        for (i = 0; i < 18; ++i) out[i] = 12345.0;
        st = eval(e, g, 0, 0, out);
        CHECK_MSG(st == ccs_status_ok_corner, "%s n=%d: status %s, want ok_corner", label, n,
                  ccs_status_string(st));
        if (!CCS_SUCCEEDED(st)) return;
        closed_form_limit(n, g, ref);
        for (i = 0; i < 3; ++i) {
            double d = fabs(out[i] - ref[i]) / G;
            if (d > worst_p) worst_p = d;
            CHECK_MSG(d <= 1e-13, "%s n=%d: P[%d] = %.17g, closed form %.17g", label, n, i, out[i], ref[i]);
        }
        for (i = 3; i < 18; ++i)
            CHECK_MSG(out[i] == 0.0, "%s n=%d: derivative out[%d] = %g at the corner", label, n, i, out[i]);

        /* no tangent plane from lambda1 (n = 5, delta = 0), or a characteristic
         * map whose Jacobian changes sign (n = 3, delta = 0; docs/scheme.md §5) */
        if (!c1_spectrum(n, delta, &rho) || (n == 3 && delta == 0)) continue;
        closed_form_normal(n, delta, g, nref);
        if (!e->table) {
            double nn[3];
            st = ccs_patch_normal(e->scheme, n, g, 0, 0, nn);
            CHECK_MSG(CCS_SUCCEEDED(st), "%s n=%d: ccs_patch_normal: %s", label, n, ccs_status_string(st));
            if (CCS_SUCCEEDED(st)) {
                double a = uu_angle(nn, nref);
                if (a > worst_n) worst_n = a;
                CHECK_NEAR(uu_norm(nn), 1.0, 1e-14);
                CHECK_MSG(a <= 1e-9 && !g_perturb, "%s n=%d: corner normal off the closed form by %.3g rad", label, n, a);
            }
        }
        /* Rays towards the corner: Su x Sv (and ccs_patch_normal) approach the
         * closed form like rho^m (rho from the closed-form spectrum). Deepest
         * level D: where |Su| ~ (2 lambda1)^m stays far from under/overflow. */
        {
            double l1 = omega_root(n, delta, 1, 1);
            int D = (int)fmin(1000.0, 830.0 / fabs(log2(2 * l1)));
            int depth[2], d, q;
            static const double ratio[] = {1.0, 0.3};
            double a20[2] = {0, 0};
            depth[0] = 20; depth[1] = D;
            for (q = 0; q < 2; ++q)
                for (d = 0; d < 2; ++d) {
                    double t = ldexp(1.0, -depth[d]), nn[3], a, bound;
                    st = eval(e, g, t, ratio[q] * t, out);
                    CHECK_MSG(st == ccs_status_ok, "%s n=%d: ray t=2^-%d: %s", label, n, depth[d], ccs_status_string(st));
                    if (st != ccs_status_ok) break;
                    {   /* rescale: |Su| ranges from 1e-250 to 1e250 over these depths */
                        double su[3], sv[3], ms = uu_maxabs(out + 3, 3), mv = uu_maxabs(out + 6, 3);
                        int c;
                        for (c = 0; c < 3; ++c) { su[c] = out[3 + c] / ms; sv[c] = out[6 + c] / mv; }
                        uu_cross(su, sv, nn);
                    }
                    CHECK_MSG(isfinite(nn[0]) && uu_maxabs(nn, 3) > 0, "%s n=%d: degenerate Su x Sv at 2^-%d", label, n, depth[d]);
                    a = uu_angle(nn, nref);
                    if (d == 0) { a20[q] = a; continue; }
                    bound = 1e-9 + 30 * a20[q] * pow(rho, D - 20) + g_perturb;
                    if (a / bound > worst_ray) worst_ray = a / bound;
                    CHECK_MSG(a <= bound, "%s n=%d: Su x Sv at 2^-%d off by %.3g rad (angle at 2^-20 %.3g, rho %.4f, bound %.3g)",
                              label, n, D, a, a20[q], rho, bound);
                    if (!e->table) {
                        double pn[3];
                        CHECK(CCS_SUCCEEDED(ccs_patch_normal(e->scheme, n, g, t, ratio[q] * t, pn)));
                        CHECK_NEAR(uu_norm(pn), 1.0, 1e-14);
                        CHECK_MSG(uu_angle(pn, nref) <= bound, "%s n=%d: ccs_patch_normal at 2^-%d off by %.3g", label, n, D, uu_angle(pn, nref));
                    }
                }
        }
    }
}

int main(int argc, char **argv) {
    static const int static_n[] = {3, 5, 6, 7, 8, 12, 16, 32};
    static const int table_n[] = {3, 5, 8, 12, 33, 50, 128};
    static const double deltas[] = {0.0, 0.25, 0.5, 0.75, 1.0};
    tu_rng r = {99};
    int i, d;
    if (argc > 1 && strcmp(argv[1], "--fail-demo") == 0) g_perturb = 1e-12;
    for (i = 0; i < (int)(sizeof static_n / sizeof *static_n); ++i) {
        int n = static_n[i];
        ccs_scheme cc = {ccs_rule_catmull_clark, 0}, pd = {ccs_rule_paper, CCS_DELTA_DEFAULT};
        evaluator e;
        e.n = n; e.table = NULL;
        e.scheme = &cc; run_case(&e, 1.0, "CC static", &r);
        e.scheme = &pd; run_case(&e, ccs_default_delta(n), "paper default static", &r);
        e.scheme = NULL; run_case(&e, ccs_default_delta(n), "NULL scheme", &r);
    }
    for (i = 0; i < (int)(sizeof table_n / sizeof *table_n); ++i) {
        int n = table_n[i];
        size_t bytes = ccs_table_bytes(n);
        void *mem = malloc(bytes);
        CHECK(bytes > 0);
        for (d = -2; d < 5; ++d) {
            ccs_scheme s;
            const ccs_table *t = NULL;
            evaluator e;
            ccs_status st;
            char label[64];
            double delta;
            if (d == -2) { s.rule = ccs_rule_catmull_clark; s.delta = 0; delta = 1; }
            else if (d == -1) { s.rule = ccs_rule_paper; s.delta = CCS_DELTA_DEFAULT; delta = ccs_default_delta(n); }
            else { s.rule = ccs_rule_paper; s.delta = deltas[d]; delta = deltas[d]; }
            st = ccs_table_compute(&s, n, mem, bytes, &t);
            CHECK_MSG(st == ccs_status_ok, "table n=%d delta=%g: %s", n, delta, ccs_status_string(st));
            if (st != ccs_status_ok) continue;
            CHECK(ccs_table_valence(t) == n);
            CHECK(ccs_table_size(t) <= bytes);
            snprintf(label, sizeof label, "table rule %d delta %g", (int)s.rule, delta);
            e.scheme = &s; e.n = n; e.table = t;
            run_case(&e, delta, label, &r);
        }
        free(mem);
    }
    printf("test_limit_point: worst |P - closed form|/G %.3g, corner normal angle %.3g rad, "
           "deepest ray normal angle / predicted bound %.3g\n", worst_p, worst_n, worst_ray);
    return TEST_RESULT();
}
