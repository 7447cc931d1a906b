/* Affine invariance: for x -> A x + b applied to every control point, P maps
 * to A P + b and every derivative D to A D (subdivision weights sum to 1 and
 * derivative weights to 0). Checked at patch level (valences 3..16, all
 * rules, run-time table too) and on meshes through ccs_surface_evaluate
 * (with a non-default position stride). Tolerance 1e-11 relative to the
 * magnitude of the transformed quantity (a rounding bound with a wide
 * margin: the weights are O(cond(X)) = O(1e3) at worst). The normal is
 * checked to map to A^-T N normalised. */
#define UU_WITH_OBJ 1
#include "unit_util.h"

static double g_tol = 1e-11;
static double worst = 0;

static void affine(const double A[9], const double b[3], const double *x, double *y) {
    int i;
    for (i = 0; i < 3; ++i) y[i] = A[3 * i] * x[0] + A[3 * i + 1] * x[1] + A[3 * i + 2] * x[2] + (b ? b[i] : 0);
}

static void random_affine(tu_rng *r, double A[9], double b[3]) {
    int i;
    for (i = 0; i < 9; ++i) A[i] = tu_range(r, -2, 2) + (i % 4 == 0 ? 2.5 : 0);
    for (i = 0; i < 3; ++i) b[i] = tu_range(r, -10, 10);
}

/* cofactor matrix = det * A^-T */
static void cofactor(const double A[9], double C[9]) {
    C[0] = A[4] * A[8] - A[5] * A[7]; C[1] = A[5] * A[6] - A[3] * A[8]; C[2] = A[3] * A[7] - A[4] * A[6];
    C[3] = A[2] * A[7] - A[1] * A[8]; C[4] = A[0] * A[8] - A[2] * A[6]; C[5] = A[1] * A[6] - A[0] * A[7];
    C[6] = A[1] * A[5] - A[2] * A[4]; C[7] = A[2] * A[3] - A[0] * A[5]; C[8] = A[0] * A[4] - A[1] * A[3];
}

static void compare(const char *what, const double A[9], const double b[3], const double *o,
                    const double *t, double scaleP, double scaleD, int nblocks) {
    int d;
    for (d = 0; d < nblocks; ++d) {
        double ref[3], diff, tol;
        affine(A, d == 0 ? b : NULL, o + 3 * d, ref);
        diff = uu_dist(ref, t + 3 * d);
        tol = g_tol * (d == 0 ? scaleP : scaleD) * (1 + uu_norm(ref) / (d == 0 ? scaleP : scaleD));
        if (diff / tol > worst) worst = diff / tol;
        CHECK_MSG(diff <= tol, "%s: block %d differs by %.3g (tol %.3g)", what, d, diff, tol);
    }
}

static void patch_tests(void) {
    static const int valences[] = {3, 4, 5, 6, 7, 8, 12, 16};
    ccs_scheme schemes[4] = {{ccs_rule_catmull_clark, 0}, {ccs_rule_paper, CCS_DELTA_DEFAULT}, {ccs_rule_paper, 0.35}, {ccs_rule_tuned, 0}};
    tu_rng r = {11};
    int vi, si, q, i;
    for (vi = 0; vi < 8; ++vi)
        for (si = 0; si < 4; ++si) {
            int n = valences[vi];
            double g[3 * UU_K(16)], h[3 * UU_K(16)], A[9], b[3], C[9];
            const ccs_table *t = NULL;
            void *mem = NULL;
            char what[200];
            if (si == 2) {   /* run-time table */
                size_t bytes = ccs_table_bytes(n);
                ccs_status st;
                if (n == 4) continue;
                mem = malloc(bytes);
                st = ccs_table_compute(&schemes[si], n, mem, bytes, &t);
                CHECK_MSG(st == ccs_status_ok, "table n=%d: %s", n, ccs_status_string(st));
                if (st != ccs_status_ok) { free(mem); continue; }
            }
            uu_nice_net(n, &r, 0.2, g);
            random_affine(&r, A, b);
            cofactor(A, C);
            for (i = 0; i < UU_K(n); ++i) affine(A, b, g + 3 * i, h + 3 * i);
            for (q = 0; q < 40; ++q) {
                double u = tu_uniform(&r), v = tu_uniform(&r), o[18], tt[18];
                ccs_status s1, s2;
                if (q == 0) u = v = 0;
                if (q == 1) { u = 1e-7; v = 3e-8; }
                if (t) { s1 = ccs_patch_evaluate_table(t, g, u, v, o); s2 = ccs_patch_evaluate_table(t, h, u, v, tt); }
                else { s1 = ccs_patch_evaluate(&schemes[si], n, g, u, v, o); s2 = ccs_patch_evaluate(&schemes[si], n, h, u, v, tt); }
                CHECK(CCS_SUCCEEDED(s1) && s1 == s2);
                if (!CCS_SUCCEEDED(s1) || s1 != s2) break;
                snprintf(what, sizeof what, "patch n=%d scheme %d (%.6g,%.6g)", n, si, u, v);
                compare(what, A, b, o, tt, 1 + uu_maxabs(h, 3 * UU_K(n)), 1 + uu_maxabs(tt + 3, 15), 6);
                if (!t) {
                    double n1[3], n2[3], ref[3], len;
                    if (CCS_SUCCEEDED(ccs_patch_normal(&schemes[si], n, g, u, v, n1)) &&
                        CCS_SUCCEEDED(ccs_patch_normal(&schemes[si], n, h, u, v, n2))) {
                        affine(C, NULL, n1, ref);
                        len = uu_norm(ref);
                        for (i = 0; i < 3; ++i) ref[i] /= len;
                        CHECK_MSG(uu_angle(ref, n2) <= 1e-9, "%s: normal off by %.3g rad", what, uu_angle(ref, n2));
                    } else CHECK(0);
                }
            }
            free(mem);
        }
}

static void mesh_test(uu_mesh *m, const ccs_scheme *sch, const char *sname) {
    tu_rng r = {3};
    double A[9], b[3], *strided;
    uu_mesh tm;
    void *m1, *m2;
    ccs_surface *s1, *s2;
    ccs_mesh cm = {0};
    size_t bound;
    ccs_error err;
    int i, np;
    enum { NS = 400 };
    ccs_sample smp[NS];
    double o1[7][3 * NS], o2[7][3 * NS];
    ccs_outputs out1, out2;
    random_affine(&r, A, b);
    /* transformed copy, stored with a stride of 5 doubles */
    tm = *m;
    strided = (double *)malloc(sizeof(double) * 5 * (size_t)m->nv);
    for (i = 0; i < m->nv; ++i) {
        affine(A, b, m->pos + 3 * i, strided + 5 * i);
        strided[5 * i + 3] = NAN; strided[5 * i + 4] = NAN;  /* must not be read */
    }
    s1 = uu_build(m, sch, &m1, NULL);
    CHECK(s1 != NULL);
    cm = uu_ccs_mesh(&tm);
    cm.positions = strided;
    cm.position_stride = 5 * sizeof(double);
    CHECK(ccs_surface_memory_bound(&cm, sch, &bound) == ccs_status_ok);
    m2 = malloc(bound);
    s2 = NULL;
    CHECK_MSG(ccs_surface_build(&cm, sch, m2, bound, &s2, &err) == ccs_status_ok, "%s", err.message);
    if (!s1 || !s2) { free(strided); free(m1); free(m2); return; }
    np = ccs_surface_ptex_face_count(s1);
    for (i = 0; i < NS; ++i) {
        smp[i].face = (int)(tu_uniform(&r) * np);
        smp[i].u = tu_uniform(&r); smp[i].v = tu_uniform(&r);
        if (i % 20 == 0) { smp[i].u = (i / 20) % 2; smp[i].v = (i / 40) % 2; }
    }
    out1.P = o1[0]; out1.Su = o1[1]; out1.Sv = o1[2]; out1.Suu = o1[3]; out1.Suv = o1[4]; out1.Svv = o1[5]; out1.N = o1[6]; out1.flags = NULL;
    out2.P = o2[0]; out2.Su = o2[1]; out2.Sv = o2[2]; out2.Suu = o2[3]; out2.Suv = o2[4]; out2.Svv = o2[5]; out2.N = o2[6]; out2.flags = NULL;
    CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(s1, smp, NS, &out1, &err)));
    CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(s2, smp, NS, &out2, &err)));
    {
        double C[9], scaleP = 1 + uu_maxabs(o2[0], 3 * NS);
        char what[200];
        cofactor(A, C);
        for (i = 0; i < NS; ++i) {
            double a[18], t[18], ref[3], len;
            int d;
            for (d = 0; d < 6; ++d) { memcpy(a + 3 * d, o1[d] + 3 * i, 24); memcpy(t + 3 * d, o2[d] + 3 * i, 24); }
            snprintf(what, sizeof what, "%s %s sample %d face %d (%.6g,%.6g)", m->name, sname, i, smp[i].face, smp[i].u, smp[i].v);
            compare(what, A, b, a, t, scaleP, 1 + uu_maxabs(t + 3, 15), 6);
            affine(C, NULL, o1[6] + 3 * i, ref);
            len = uu_norm(ref);
            for (d = 0; d < 3; ++d) ref[d] /= len;
            CHECK_MSG(uu_angle(ref, o2[6] + 3 * i) <= 1e-9, "%s: normal off by %.3g", what, uu_angle(ref, o2[6] + 3 * i));
        }
    }
    free(strided); free(m1); free(m2);
}

int main(int argc, char **argv) {
    ccs_scheme cc = {ccs_rule_catmull_clark, 0}, pd = {ccs_rule_paper, CCS_DELTA_DEFAULT}, p3 = {ccs_rule_paper, 0.35};
    uu_mesh m;
    if (argc > 1 && strcmp(argv[1], "--fail-demo") == 0) g_tol = 1e-18;
    patch_tests();
    uu_prism(&m, 6);
    mesh_test(&m, &cc, "CC"); mesh_test(&m, &p3, "paper-0.35");
    uu_mesh_free(&m);
    uu_pyramid(&m);
    mesh_test(&m, &cc, "CC"); mesh_test(&m, &pd, "paper-default"); mesh_test(&m, &p3, "paper-0.35");
    uu_mesh_free(&m);
    if (uu_load_obj("catmark_smoothtris0", &m) == 0) {
        mesh_test(&m, &cc, "CC"); mesh_test(&m, &pd, "paper-default");
        uu_mesh_free(&m);
    } else CHECK(0);
    printf("test_affine: worst error/tolerance %.3g (tolerance %.1g relative)\n", worst, g_tol);
    return TEST_RESULT();
}
