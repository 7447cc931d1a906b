/* Valence-4 patches through ccs_patch_evaluate against the textbook uniform
 * bicubic B-spline (docs/scheme.md §2 basis) and its derivatives, for every rule.
 * Oracle: S(u,v) = sum_ab N_a(u) N_b(v) P[a][b], with P[a][b] the grid point
 * (a-1, b-1) of the 4x4 net, written out here independently. */
#include "unit_util.h"

/* Grid (i,j) -> index in the docs/scheme.md §2 order for n = 4. */
static int grid_index(int i, int j) {
    static const int tab[4][4] = {
        /* i=-1 */ {7, 3, 6, 15},   /* (-1,-1)=F3 (-1,0)=E3 (-1,1)=F2 (-1,2)=I7 */
        /* i= 0 */ {4, 0, 2, 14},   /* (0,-1)=E4 (0,0)=V (0,1)=E2 (0,2)=I6 */
        /* i= 1 */ {8, 1, 5, 13},   /* (1,-1)=F4 (1,0)=E1 (1,1)=F1 (1,2)=I5 */
        /* i= 2 */ {9, 10, 11, 12}, /* (2,-1)=I1 (2,0)=I2 (2,1)=I3 (2,2)=I4 */
    };
    return tab[i + 1][j + 1];
}

static void basis(double t, double b[4], double d[4], double dd[4]) {
    double s = 1 - t;
    b[0] = s * s * s / 6;
    b[1] = (3 * t * t * t - 6 * t * t + 4) / 6;
    b[2] = (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6;
    b[3] = t * t * t / 6;
    d[0] = -s * s / 2;
    d[1] = (9 * t * t - 12 * t) / 6;
    d[2] = (-9 * t * t + 6 * t + 3) / 6;
    d[3] = t * t / 2;
    dd[0] = s;
    dd[1] = 3 * t - 2;
    dd[2] = -3 * t + 1;
    dd[3] = t;
}

static void reference(const double *g, double u, double v, double out[18]) {
    double bu[4], du[4], ddu[4], bv[4], dv[4], ddv[4];
    int a, b, c;
    basis(u, bu, du, ddu);
    basis(v, bv, dv, ddv);
    memset(out, 0, 18 * sizeof(double));
    for (a = 0; a < 4; ++a)
        for (b = 0; b < 4; ++b) {
            const double *p = g + 3 * grid_index(a - 1, b - 1);
            for (c = 0; c < 3; ++c) {
                out[0 + c] += bu[a] * bv[b] * p[c];
                out[3 + c] += du[a] * bv[b] * p[c];
                out[6 + c] += bu[a] * dv[b] * p[c];
                out[9 + c] += ddu[a] * bv[b] * p[c];
                out[12 + c] += du[a] * dv[b] * p[c];
                out[15 + c] += bu[a] * ddv[b] * p[c];
            }
        }
}

static double g_perturb = 0;  /* --fail-demo: perturbs the oracle by 1e-13 */

int main(int argc, char **argv) {
    static const char *names[] = {"NULL (default)", "catmull_clark", "paper default",
                                  "paper 0", "paper 0.5", "paper 1", "tuned"};
    ccs_scheme schemes[7] = {{ccs_rule_catmull_clark, 0}, {ccs_rule_catmull_clark, 0},
                             {ccs_rule_paper, CCS_DELTA_DEFAULT}, {ccs_rule_paper, 0.0},
                             {ccs_rule_paper, 0.5}, {ccs_rule_paper, 1.0}, {ccs_rule_tuned, 0}};
    tu_rng r = {0x1234567ull};
    double tol = 1e-14;
    int s, trial, q;
    double worst = 0;
    if (argc > 1 && strcmp(argv[1], "--fail-demo") == 0) g_perturb = 1e-13;
    for (s = 0; s < 7; ++s) {
        const ccs_scheme *sch = s == 0 ? NULL : &schemes[s];
        for (trial = 0; trial < 20; ++trial) {
            double g[48];
            uu_random_net(4, &r, g);
            for (q = 0; q < 60; ++q) {
                double u, v, out[18], ref[18];
                ccs_status st;
                int i;
                if (q < 9) { u = 0.5 * (q % 3); v = 0.5 * (q / 3); }   /* corners, edges */
                else { u = tu_uniform(&r); v = tu_uniform(&r); }
                st = ccs_patch_evaluate(sch, 4, g, u, v, out);
                CHECK_MSG(st == ccs_status_ok, "%s: (%g,%g) status %s", names[s], u, v,
                          ccs_status_string(st));
                if (st != ccs_status_ok) break;
                reference(g, u, v, ref);
                ref[q % 18] += g_perturb;
                for (i = 0; i < 18; ++i) {
                    double d = fabs(out[i] - ref[i]);
                    if (d > worst) worst = d;
                    CHECK_MSG(d <= tol, "%s: (%.17g,%.17g) out[%d] = %.17g ref %.17g", names[s],
                              u, v, i, out[i], ref[i]);
                }
            }
        }
    }
    /* The table route for n = 4 (run-time table of plain CC) must agree too,
     * when the library offers a table for n = 4 at all. */
    {
        size_t bytes = ccs_table_bytes(4);
        if (bytes) {
            void *mem = malloc(bytes);
            const ccs_table *t = NULL;
            ccs_scheme cc = {ccs_rule_catmull_clark, 0};
            ccs_status st = ccs_table_compute(&cc, 4, mem, bytes, &t);
            if (st == ccs_status_ok) {
                double g[48], out[18], ref[18];
                int i;
                uu_random_net(4, &r, g);
                st = ccs_patch_evaluate_table(t, g, 0.3, 0.7, out);
                CHECK(st == ccs_status_ok);
                reference(g, 0.3, 0.7, ref);
                for (i = 0; i < 18 && st == ccs_status_ok; ++i) CHECK_NEAR(out[i], ref[i], tol);
            }
            free(mem);
        }
    }
    printf("test_bspline: max abs error %.3g (tolerance %.1g)\n", worst, tol);
    return TEST_RESULT();
}
