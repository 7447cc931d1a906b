/* The tuned rule (docs/tuned.md): its parameters against the check values
 * printed in docs/tuned.md, bounded curvature along rays towards the
 * extraordinary vertex (growth per level 1 +- 2e-3 over levels 40..60 for
 * K and H, where plain Catmull–Clark must fail for n >= 5), tangent
 * continuity, and the corner conventions of docs/scheme.md §2, §9. */
#include "ccsmooth.h"
#include "testutil.h"

#include <math.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

/* docs/tuned.md "Check values": n, lambda1, kappa, sigma, alpha, beta, gamma. */
static const double check[][7] = {
    {3, 0.380098410044118, 0.878634276358989, 0.878634276358989, 0.394474801318066, 0.500000000000000, 0.105525198681934},
    {5, 0.549988354518297, 1.0, 0.780449003266359, 0.630012702966585, 0.312396203625740, 0.057591093407675},
    {6, 0.579682326102211, 1.0, 0.680061656966381, 0.669364932528603, 0.275978933869820, 0.054656133601577},
    {8, 0.611116526694538, 1.0, 0.594581457408712, 0.711622523392937, 0.236606373289793, 0.051771103317270},
    {12, 0.634796412353932, 1.0, 0.541665539086870, 0.744385772469125, 0.205288728881409, 0.050325498649466},
    {16, 0.643334922473186, 1.0, 0.524619692300433, 0.756554786780870, 0.193149617798029, 0.050295595421101},
    {24, 0.649515097431418, 1.0, 0.512886328827428, 0.765619861791345, 0.183597603656491, 0.050782534552164},
    {32, 0.651694298097927, 1.0, 0.508864489928718, 0.768936683434153, 0.179835874410996, 0.051227442154852},
    {50, 0.653354115214352, 1.0, 0.505840485953564, 0.771586040903571, 0.176552760195089, 0.051861198901340},
};

static void test_parameters(void)
{
    for (size_t i = 0; i < sizeof check / sizeof check[0]; ++i) {
        ccs_tuned_params p;
        int n = (int)check[i][0];
        CHECK(ccs_tuned_parameters(n, &p) == ccs_status_ok);
        const double got[6] = {p.lambda1, p.kappa, p.sigma, p.alpha, p.beta, p.gamma};
        for (int k = 0; k < 6; ++k)
            CHECK_MSG(fabs(got[k] - check[i][k + 1]) <= 1e-14, "n=%d parameter %d: %.17g vs %.15g", n, k, got[k], check[i][k + 1]);
    }
    ccs_tuned_params p;
    CHECK(ccs_tuned_parameters(4, &p) == ccs_status_invalid_valence);
    CHECK(ccs_tuned_parameters(2, &p) == ccs_status_invalid_valence);
    CHECK(ccs_tuned_parameters(CCS_VALENCE_HARD_CAP + 1, &p) == ccs_status_valence_too_high);
}

/* A valence-n net (docs/scheme.md §2 order) laid out in the plane: E_j on the unit
 * circle, F_j between them, the I points by the patch sector's grid
 * vectors; z = quadratic height, or everything randomly perturbed. */
static void make_net(int n, int random, tu_rng *r, double *g)
{
    double th = 2 * PI / n;
    double e1[2] = {1, 0}, e2[2] = {cos(th), sin(th)};
    int K = 2 * n + 8, k = 0;
    double *p = g;
    /* V */
    p[0] = 0; p[1] = 0; p += 3;
    for (int j = 0; j < n; ++j, p += 3) { p[0] = cos(th * j); p[1] = sin(th * j); }
    for (int j = 0; j < n; ++j, p += 3) { p[0] = 1.3 * cos(th * (j + 0.5)); p[1] = 1.3 * sin(th * (j + 0.5)); }
    static const int I[7][2] = {{2, -1}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {-1, 2}};
    for (k = 0; k < 7; ++k, p += 3) {
        p[0] = I[k][0] * e1[0] + I[k][1] * e2[0];
        p[1] = I[k][0] * e1[1] + I[k][1] * e2[1];
    }
    for (k = 0; k < K; ++k) {
        double x = g[3 * k], y = g[3 * k + 1];
        if (random) {
            g[3 * k] += tu_range(r, -0.2, 0.2);
            g[3 * k + 1] += tu_range(r, -0.2, 0.2);
            g[3 * k + 2] = tu_range(r, -0.5, 0.5);
        } else {
            g[3 * k + 2] = 0.7 * x * x - 0.4 * x * y + 0.3 * y * y;
        }
    }
}

/* max |K| and max |H| over the level-m band of several rays. */
static void band_max(const ccs_scheme *s, int n, const double *g, int m, double *mk, double *mh)
{
    static const double dir[5][2] = {{1, 0.1}, {1, 0.5}, {1, 1}, {0.5, 1}, {0.1, 1}};
    *mk = *mh = 0;
    for (int d = 0; d < 5; ++d)
        for (int q = 0; q < 4; ++q) {
            double t = ldexp(1.0 + q / 4.0, -m), K, H;
            ccs_status st = ccs_patch_curvature(s, n, g, dir[d][0] * t, dir[d][1] * t, &K, &H);
            CHECK(st == ccs_status_ok);
            if (fabs(K) > *mk) *mk = fabs(K);
            if (fabs(H) > *mh) *mh = fabs(H);
        }
}

/* Worst |growth - 1| of max|K| and max|H| over levels lo..hi. */
static double worst_growth(const ccs_scheme *s, int n, const double *g, int lo, int hi)
{
    double pk, ph, worst = 0;
    band_max(s, n, g, lo, &pk, &ph);
    for (int m = lo + 1; m <= hi; ++m) {
        double k, h;
        band_max(s, n, g, m, &k, &h);
        double gk = k / pk, gh = h / ph;
        worst = fmax(worst, fmax(fabs(gk - 1), fabs(gh - 1)));
        if (!(pk > 0 && ph > 0)) worst = INFINITY;
        pk = k; ph = h;
    }
    return worst;
}

static void test_bounded_curvature(void)
{
    static const int valences[] = {3, 5, 6, 8, 12, 16, 24, 32};
    const ccs_scheme tuned = {ccs_rule_tuned, 0}, cc = {ccs_rule_catmull_clark, 1};
    tu_rng r = {2024};
    for (size_t i = 0; i < sizeof valences / sizeof valences[0]; ++i) {
        int n = valences[i];
        for (int random = 0; random < 2; ++random) {
            double g[3 * (2 * 32 + 8)];
            make_net(n, random, &r, g);
            double wt = worst_growth(&tuned, n, g, 40, 60);
            double wc = worst_growth(&cc, n, g, 40, 60);
            printf("n=%2d %s net: tuned growth within 1 +- %.2e, plain CC off by %.3f\n", n,
                   random ? "random   " : "quadratic", wt, wc);
            CHECK_MSG(wt <= 2e-3, "tuned n=%d: curvature growth off by %.3g", n, wt);
            if (n >= 5) CHECK_MSG(wc > 2e-3, "plain CC n=%d should diverge, growth off by only %.3g", n, wc);
        }
    }
}

static double angle(const double *a, const double *b)
{
    double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    return atan2(sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

static void test_tangent_continuity_and_corner(void)
{
    static const int valences[] = {3, 5, 6, 8, 12, 16, 24, 32};
    const ccs_scheme tuned = {ccs_rule_tuned, 0};
    tu_rng r = {77};
    for (size_t i = 0; i < sizeof valences / sizeof valences[0]; ++i) {
        int n = valences[i];
        double g[3 * (2 * 32 + 8)], out[18], n0[3], nn[3];
        make_net(n, 1, &r, g);
        CHECK(ccs_patch_evaluate(&tuned, n, g, 0, 0, out) == ccs_status_ok_corner);
        for (int k = 3; k < 18; ++k) CHECK(out[k] == 0.0);
        CHECK(ccs_patch_normal(&tuned, n, g, 0, 0, n0) == ccs_status_ok_corner);
        /* The normal converges like (lambda1^2 / lambda1)^m = lambda1^m (the
         * cup term over the tangent terms): 1e-9 rad at level 40 for n <= 6,
         * but 0.65^40 ~ 3e-8 is all there is to have for large n. */
        ccs_tuned_params tp;
        ccs_tuned_parameters(n, &tp);
        for (int level = 40; level <= 60; level += 20) {
            double worst = 0, bound = fmax(level == 40 ? 1e-9 : 1e-12, 20 * pow(tp.lambda1, level));
            for (int d = 0; d < 4; ++d) {
                double t = ldexp(1.0, -level), a = (d + 1) / 4.0;
                CHECK(ccs_patch_normal(&tuned, n, g, t, a * t, nn) == ccs_status_ok);
                worst = fmax(worst, angle(nn, n0));
                CHECK(ccs_patch_normal(&tuned, n, g, a * t, t, nn) == ccs_status_ok);
                worst = fmax(worst, angle(nn, n0));
            }
            printf("n=%2d: normal at level %d within %.2e rad of the limit normal (bound %.2e)\n", n, level, worst, bound);
            CHECK_MSG(worst <= bound, "tuned n=%d: normal at level %d is %.3g rad off the limit normal", n, level, worst);
        }
        /* Limit point: the lambda = 1 left eigenvector of the omega = 0 block
         * [[alpha, beta, gamma], [3/8, 1/2, 1/8], [1/4, 1/2, 1/4]] applied to
         * (V, avg E, avg F) of the level-1 (plain CC) net. */
        ccs_tuned_params p;
        ccs_tuned_parameters(n, &p);
        double a = p.alpha, b = p.beta, c = p.gamma;
        /* Left eigenvector l with l B = l: solve l = (1, y, z). */
        double y, z;
        {
            /* l0*a + y*3/8 + z/4 = l0 ; l0*b + y/2 + z/2 = y (l0 = 1) */
            double A11 = 3.0 / 8, A12 = 0.25, B1 = 1 - a;
            double A21 = -0.5, A22 = 0.5, B2 = -b;
            double det = A11 * A22 - A12 * A21;
            y = (B1 * A22 - A12 * B2) / det;
            z = (A11 * B2 - A21 * B1) / det;
            (void)c;
        }
        double w = 1 + y + z, lim[3];
        for (int x = 0; x < 3; ++x) {
            double V = g[x], sE = 0, sF = 0;
            for (int j = 0; j < n; ++j) { sE += g[3 * (1 + j) + x]; sF += g[3 * (1 + n + j) + x]; }
            /* Level-1 (plain) V, avg E and avg F in level-0 points. */
            double V1 = (1 - 7.0 / (4 * n)) * V + 1.5 / (n * n) * sE + 0.25 / (n * n) * sF;
            /* avg of edge points (V+E_j)3/8 + (E_{j-1}+E_{j+1}+F_{j-1}+F_j)/16 */
            double E1 = 3.0 / 8 * V + 3.0 / 8 * sE / n + (2 * sE / n + 2 * sF / n) / 16;
            double F1 = (V + 2 * sE / n + sF / n) / 4;
            lim[x] = (V1 + y * E1 + z * F1) / w;
        }
        for (int x = 0; x < 3; ++x) CHECK_NEAR(out[x], lim[x], 1e-12);
    }
}

int main(void)
{
    test_parameters();
    test_tangent_continuity_and_corner();
    test_bounded_curvature();
    return TEST_RESULT();
}
