/* Su, Sv, Suu, Suv, Svv against central finite differences.
 *
 * Patch level: inside one docs/scheme.md §3 cell the patch is a bicubic polynomial in
 * (u,v), so the 5-point central difference
 *     f'(x) ~ (f(x-2h) - 8 f(x-h) + 8 f(x+h) - f(x+2h)) / (12 h)
 * is EXACT for it (its error term is h^4 f^(5)/30 and f^(5) = 0). All four
 * stencil points are kept inside the cell of (u,v), so the only error left is
 * rounding: each evaluation of a derivative of order k carries an error of
 * about K eps G 2^(k(m+1)) (G = largest control coordinate, 2^(m+1) the
 * cell scale, K = 1e4 covering cond(X) <= 2e3 of docs/scheme.md §4 and the sums), and
 * the stencil amplifies it by (1+8+8+1)/12 / h. That is the tolerance; a
 * relative 1e-6 error in any derivative exceeds it by far (checked).
 *
 * Mesh level: the surface is C2 but only piecewise polynomial, so a stencil
 * may straddle a cell boundary. 3-point central differences with h = 1e-6
 * (ptex units) have truncation error <= h^2/6 |S'''| (|S'''| < 1e6 diag for
 * these meshes away from the extraordinary corners) plus rounding eps |P|/h:
 * both well under the 1e-6 x (1 + |ref|) x diag used. */
#define UU_WITH_OBJ 1
#include "unit_util.h"

static int g_fail_demo = 0; /* set to 1 to check the test can fail */

typedef struct evalctx { const ccs_scheme *s; int n; const double *g; } evalctx;

static int ev(const evalctx *c, double u, double v, double out[18]) {
    ccs_status st = ccs_patch_evaluate(c->s, c->n, c->g, u, v, out);
    if (st != ccs_status_ok) {
        fprintf(stderr, "n=%d (%.17g,%.17g): %s\n", c->n, u, v, ccs_status_string(st));
        return 0;
    }
    if (g_fail_demo) { int i; for (i = 3; i < 18; ++i) out[i] *= 1 + 1e-6; }
    return 1;
}

/* 5-point derivative of component block `src` (0 = P, 3 = Su, 6 = Sv) along
 * direction (du,dv) with step h. */
static int fd5(const evalctx *c, double u, double v, double du, double dv, double h,
               int src, double d[3]) {
    double a[18], b[18], e[18], f[18];
    int i;
    if (!ev(c, u - 2 * h * du, v - 2 * h * dv, a) || !ev(c, u - h * du, v - h * dv, b) ||
        !ev(c, u + h * du, v + h * dv, e) || !ev(c, u + 2 * h * du, v + 2 * h * dv, f))
        return 0;
    for (i = 0; i < 3; ++i)
        d[i] = (a[src + i] - 8 * b[src + i] + 8 * e[src + i] - f[src + i]) / (12 * h);
    return 1;
}

static double worst_ratio = 0;

static void cmp(const char *what, int n, const char *sch, double u, double v,
                const double *got, const double *fd, double tol) {
    int i;
    for (i = 0; i < 3; ++i) {
        double d = fabs(got[i] - fd[i]);
        if (d / tol > worst_ratio) worst_ratio = d / tol;
        CHECK_MSG(d <= tol, "%s n=%d %s (%.17g,%.17g)[%d]: eval %.17g fd %.17g diff %.3g tol %.3g",
                  what, n, sch, u, v, i, got[i], fd[i], d, tol);
    }
}

static void patch_tests(void) {
    static const int valences[] = {3, 5, 6, 8, 12, 16};
    ccs_scheme schemes[3] = {{ccs_rule_catmull_clark, 0}, {ccs_rule_paper, CCS_DELTA_DEFAULT}, {ccs_rule_tuned, 0}};
    const char *sname[3] = {"CC", "paper-default", "tuned"};
    tu_rng r = {42};
    int vi, si, trial, count = 0;
    const double K = 1e4, eps = DBL_EPSILON;
    for (vi = 0; vi < 6; ++vi)
        for (si = 0; si < 3; ++si) {
            int n = valences[vi];
            double g[3 * UU_K(32)];
            evalctx c;
            c.s = &schemes[si]; c.n = n; c.g = g;
            for (trial = 0; trial < 200; ++trial) {
                double u, v, h, hl = 0.05, out[18], d[3], G, s;
                uu_cell cell;
                if (trial % 50 == 0) uu_random_net(n, &r, g);
                if (trial % 50 == 25) uu_nice_net(n, &r, 0.1, g);
                G = uu_maxabs(g, 3 * UU_K(n));
                /* uniform (u,v) for most, log-uniform towards the corner for some */
                if (trial % 4 == 3) {
                    double t = ldexp(1.0, -(int)tu_range(&r, 2, 14));
                    u = t * tu_uniform(&r); v = t * tu_uniform(&r);
                } else {
                    u = tu_uniform(&r); v = tu_uniform(&r);
                }
                if (u == 0 && v == 0) continue;
                cell = uu_cell_of(u, v);
                /* keep the 5-point stencil (reach 2 hl) inside the cell */
                if (cell.lu < 2.2 * hl || cell.lu > 1 - 2.2 * hl ||
                    cell.lv < 2.2 * hl || cell.lv > 1 - 2.2 * hl) { --trial; continue; }
                if (!ev(&c, u, v, out)) { CHECK(0); return; }
                s = cell.scale;
                h = hl / s;
                ++count;
                /* order-k quantity error ~ K eps G s^k; FD divides by h */
                if (fd5(&c, u, v, 1, 0, h, 0, d)) cmp("Su", n, sname[si], u, v, out + 3, d, 1.5 * K * eps * G * s / h);
                if (fd5(&c, u, v, 0, 1, h, 0, d)) cmp("Sv", n, sname[si], u, v, out + 6, d, 1.5 * K * eps * G * s / h);
                if (fd5(&c, u, v, 1, 0, h, 3, d)) cmp("Suu", n, sname[si], u, v, out + 9, d, 1.5 * K * eps * G * s * s / h);
                if (fd5(&c, u, v, 0, 1, h, 3, d)) cmp("Suv(dv Su)", n, sname[si], u, v, out + 12, d, 1.5 * K * eps * G * s * s / h);
                if (fd5(&c, u, v, 1, 0, h, 6, d)) cmp("Suv(du Sv)", n, sname[si], u, v, out + 12, d, 1.5 * K * eps * G * s * s / h);
                if (fd5(&c, u, v, 0, 1, h, 6, d)) cmp("Svv", n, sname[si], u, v, out + 15, d, 1.5 * K * eps * G * s * s / h);
            }
        }
    printf("patch level: %d points, worst error/tolerance %.3g\n", count, worst_ratio);
}

/* Mesh level: ccs_surface_evaluate on whole meshes. */
static int seval(const ccs_surface *s, int face, double u, double v, double out[18]) {
    ccs_sample smp;
    ccs_outputs o;
    ccs_error err;
    ccs_status st;
    smp.face = face; smp.u = u; smp.v = v;
    memset(&o, 0, sizeof o);
    o.P = out; o.Su = out + 3; o.Sv = out + 6; o.Suu = out + 9; o.Suv = out + 12; o.Svv = out + 15;
    st = ccs_surface_evaluate(s, &smp, 1, &o, &err);
    if (st != ccs_status_ok) {
        fprintf(stderr, "evaluate face %d (%.17g,%.17g): %s %s\n", face, u, v,
                ccs_status_string(st), err.message);
        return 0;
    }
    if (g_fail_demo) { int i; for (i = 3; i < 18; ++i) out[i] *= 1 + 1e-5; }
    return 1;
}

static void mesh_test(uu_mesh *m, const ccs_scheme *sch, const char *sname) {
    void *mem;
    ccs_surface *s = uu_build(m, sch, &mem, NULL);
    tu_rng r = {7};
    double diag = uu_bbox_diag(m), h = 1e-6, worst = 0;
    int np, trial;
    CHECK_MSG(s != NULL, "%s %s: build failed", m->name, sname);
    if (!s) return;
    np = ccs_surface_ptex_face_count(s);
    CHECK(np == uu_ptex_count(m));
    for (trial = 0; trial < 300; ++trial) {
        int f = (int)(tu_uniform(&r) * np), i, k;
        double u = tu_range(&r, 0.1, 0.9), v = tu_range(&r, 0.1, 0.9);
        double o[18], a[18], b[18], fd[15];
        if (!seval(s, f, u, v, o)) { CHECK(0); break; }
        /* Su, Sv from P; Suu, Suv from Su; Svv from Sv */
        if (!seval(s, f, u - h, v, a) || !seval(s, f, u + h, v, b)) { CHECK(0); break; }
        for (i = 0; i < 3; ++i) { fd[i] = (b[i] - a[i]) / (2 * h); fd[6 + i] = (b[3 + i] - a[3 + i]) / (2 * h); }
        if (!seval(s, f, u, v - h, a) || !seval(s, f, u, v + h, b)) { CHECK(0); break; }
        for (i = 0; i < 3; ++i) {
            fd[3 + i] = (b[i] - a[i]) / (2 * h);
            fd[9 + i] = (b[3 + i] - a[3 + i]) / (2 * h);
            fd[12 + i] = (b[6 + i] - a[6 + i]) / (2 * h);
        }
        for (k = 0; k < 15; ++k) {
            double got = o[3 + k], d = fabs(got - fd[k]);
            double tol = 1e-6 * (diag + fabs(fd[k]));
            if (d / tol > worst) worst = d / tol;
            CHECK_MSG(d <= tol, "%s %s face %d (%.17g,%.17g) deriv %d[%d]: eval %.17g fd %.17g",
                      m->name, sname, f, u, v, k / 3, k % 3, got, fd[k]);
        }
    }
    printf("mesh %s %s: worst error/tolerance %.3g\n", m->name, sname, worst);
    free(mem);
}

int main(int argc, char **argv) {
    ccs_scheme cc = {ccs_rule_catmull_clark, 0}, pd = {ccs_rule_paper, CCS_DELTA_DEFAULT}, tu = {ccs_rule_tuned, 0};
    uu_mesh m;
    if (argc > 1 && strcmp(argv[1], "--fail-demo") == 0) g_fail_demo = 1;
    patch_tests();
    uu_cube(&m);
    mesh_test(&m, &cc, "CC"); mesh_test(&m, &pd, "paper-default");
    uu_mesh_free(&m);
    uu_pyramid(&m);
    mesh_test(&m, &cc, "CC"); mesh_test(&m, &pd, "paper-default");
    uu_mesh_free(&m);
    if (uu_load_obj("catmark_toroidal_tet", &m) == 0) {
        mesh_test(&m, &cc, "CC"); mesh_test(&m, &pd, "paper-default"); mesh_test(&m, &tu, "tuned");
        uu_mesh_free(&m);
    } else CHECK(0);
    return TEST_RESULT();
}
