/* C0/C1/C2 continuity.
 *
 * Inside an extraordinary patch (docs/scheme.md §3): at every cell boundary
 * u = k 2^-(m+1) (k = 1..3, which includes the level boundaries u = 2^-m)
 * and likewise in v, P and all first and second derivatives are evaluated on
 * both sides (the neighbouring doubles of the boundary value, so the two
 * evaluations use different cells) and must agree to 1e-9 relative (docs/scheme.md §3:
 * all cells are patches of one B-spline net, so the surface is C2 there).
 *
 * Across the edges of a mesh: a point at parameter tau along an input edge
 * (a,b) is evaluated from both faces with ccs_surface_evaluate, mapping tau to
 * each face's ptex (u,v) by the header's convention (quads: u along edge
 * 0->1, v along 0->n-1; an n-gon's sub-face k for the half of edge (k,k+1)
 * next to corner k, sub-face k+1 for the other half, at twice the rate).
 * Derivatives are compared in the common coordinates (tau, sigma): sigma
 * points into the first face, and it is scaled like tau on each side (one
 * unit = one input edge), which is the regular B-spline parametrisation of
 * the refined net near the edge, so the surface is C2 in (tau, sigma). */
#define UU_WITH_OBJ 1
#include "unit_util.h"

static double g_tol = 1e-9;
static double worst_patch = 0, worst_mesh = 0;

static double vdiff(const double *a, const double *b) { return uu_dist(a, b); }

static void patch_tests(void) {
    static const int valences[] = {3, 5, 6, 8, 12, 16};
    ccs_scheme schemes[3] = {{ccs_rule_catmull_clark, 0}, {ccs_rule_paper, CCS_DELTA_DEFAULT}, {ccs_rule_tuned, 0}};
    tu_rng r = {2024};
    int vi, si, m, k, dir, q, checked = 0;
    for (vi = 0; vi < 6; ++vi)
        for (si = 0; si < 3; ++si) {
            int n = valences[vi];
            double g[3 * UU_K(16)];
            uu_random_net(n, &r, g);
            for (m = 1; m <= 12; ++m)
                for (k = 1; k <= 3; ++k)
                    for (dir = 0; dir < 2; ++dir)
                        for (q = 0; q < 6; ++q) {
                            double b = k * ldexp(1.0, -(m + 1)), o = tu_uniform(&r) * ldexp(1.0, -m + 1);
                            double ua, va, ub, vb, A[18], B[18];
                            ccs_status sa, sb;
                            int d;
                            if (o > 1) o = 1;
                            if (q == 0) o = 0;
                            if (dir == 0) { ua = nextafter(b, 0); ub = nextafter(b, 2); va = vb = o; }
                            else { va = nextafter(b, 0); vb = nextafter(b, 2); ua = ub = o; }
                            sa = ccs_patch_evaluate(&schemes[si], n, g, ua, va, A);
                            sb = ccs_patch_evaluate(&schemes[si], n, g, ub, vb, B);
                            CHECK(sa == ccs_status_ok && sb == ccs_status_ok);
                            if (sa != ccs_status_ok || sb != ccs_status_ok) return;
                            ++checked;
                            for (d = 0; d < 6; ++d) {
                                double na = uu_norm(A + 3 * d), nb = uu_norm(B + 3 * d);
                                double scale = na > nb ? na : nb, jump = vdiff(A + 3 * d, B + 3 * d);
                                double rel = jump / (scale > 1e-300 ? scale : 1e-300);
                                if (scale == 0) rel = 0;
                                if (rel > worst_patch) worst_patch = rel;
                                CHECK_MSG(rel <= g_tol,
                                          "n=%d rule %d: block %d jumps by %.3g (rel %.3g) between (%.17g,%.17g) and (%.17g,%.17g)",
                                          n, (int)schemes[si].rule, d, jump, rel, ua, va, ub, vb);
                            }
                        }
        }
    printf("patch: %d boundary pairs, worst relative jump %.3g\n", checked, worst_patch);
}

/* One side of an input edge: ptex face, (u,v) and the derivative of (u,v)
 * with respect to tau (along) and sigma (inward), for the point at local
 * parameter t along the face's own edge k (from fv[k] to fv[k+1]). */
typedef struct side { int ptex; double uv[2], a[2], b[2]; } side;

static side side_of(const uu_mesh *mesh, const int *ptex_first, const int *face_off, int f, int k, double t) {
    side s;
    int n = mesh->sizes[f];
    double uv[2], al[2], in[2];
    (void)face_off;
    if (n == 4) {
        uu_edge_param(k, t, uv, al, in);
        s.ptex = ptex_first[f];
        s.uv[0] = uv[0]; s.uv[1] = uv[1];
        s.a[0] = al[0]; s.a[1] = al[1]; s.b[0] = in[0]; s.b[1] = in[1];
    } else if (t < 0.5) {
        uu_edge_param(0, 2 * t, uv, al, in);
        s.ptex = ptex_first[f] + k;
        s.uv[0] = uv[0]; s.uv[1] = uv[1];
        s.a[0] = 2 * al[0]; s.a[1] = 2 * al[1]; s.b[0] = 2 * in[0]; s.b[1] = 2 * in[1];
    } else {
        uu_edge_param(3, 2 * t - 1, uv, al, in);
        s.ptex = ptex_first[f] + (k + 1) % n;
        s.uv[0] = uv[0]; s.uv[1] = uv[1];
        s.a[0] = 2 * al[0]; s.a[1] = 2 * al[1]; s.b[0] = 2 * in[0]; s.b[1] = 2 * in[1];
    }
    return s;
}

/* Derivatives in (tau, sigma): out = P, S_t, S_s, S_tt, S_ts, S_ss. */
static void transform(const double *o, const double a[2], const double b[2], double out[18]) {
    int c;
    for (c = 0; c < 3; ++c) {
        double Su = o[3 + c], Sv = o[6 + c], Suu = o[9 + c], Suv = o[12 + c], Svv = o[15 + c];
        out[c] = o[c];
        out[3 + c] = a[0] * Su + a[1] * Sv;
        out[6 + c] = b[0] * Su + b[1] * Sv;
        out[9 + c] = a[0] * a[0] * Suu + 2 * a[0] * a[1] * Suv + a[1] * a[1] * Svv;
        out[12 + c] = a[0] * b[0] * Suu + (a[0] * b[1] + a[1] * b[0]) * Suv + a[1] * b[1] * Svv;
        out[15 + c] = b[0] * b[0] * Suu + 2 * b[0] * b[1] * Suv + b[1] * b[1] * Svv;
    }
}

static int seval(const ccs_surface *s, int face, const double uv[2], double out[18]) {
    ccs_sample smp;
    ccs_outputs o;
    ccs_error err;
    ccs_status st;
    smp.face = face; smp.u = uv[0]; smp.v = uv[1];
    memset(&o, 0, sizeof o);
    o.P = out; o.Su = out + 3; o.Sv = out + 6; o.Suu = out + 9; o.Suv = out + 12; o.Svv = out + 15;
    st = ccs_surface_evaluate(s, &smp, 1, &o, &err);
    if (st != ccs_status_ok) {
        fprintf(stderr, "evaluate %d (%.17g,%.17g): %s: %s\n", face, uv[0], uv[1], ccs_status_string(st), err.message);
        return 0;
    }
    return 1;
}

static void mesh_test(const uu_mesh *m, const ccs_scheme *sch, const char *sname) {
    void *mem;
    ccs_surface *s = uu_build(m, sch, &mem, NULL);
    int *ptex_first, *face_off, f, k, off = 0, p = 0, edges = 0;
    tu_rng r = {5};
    double diag = uu_bbox_diag(m), worst = 0;
    CHECK_MSG(s != NULL, "%s %s: build failed", m->name, sname);
    if (!s) return;
    ptex_first = (int *)malloc(sizeof(int) * (size_t)m->nf);
    face_off = (int *)malloc(sizeof(int) * (size_t)m->nf);
    for (f = 0; f < m->nf; ++f) {
        face_off[f] = off; ptex_first[f] = p;
        CHECK_MSG(ccs_surface_ptex_first(s, f) == p, "%s: ptex_first(%d) = %d, want %d", m->name, f,
                  ccs_surface_ptex_first(s, f), p);
        CHECK(ccs_surface_ptex_base_face(s, p) == f);
        off += m->sizes[f];
        p += m->sizes[f] == 4 ? 1 : m->sizes[f];
    }
    CHECK(ccs_surface_ptex_face_count(s) == p);
    /* each undirected edge a<b: find its two (face, local edge) uses */
    for (f = 0; f < m->nf; ++f)
        for (k = 0; k < m->sizes[f]; ++k) {
            int a = m->verts[face_off[f] + k], b = m->verts[face_off[f] + (k + 1) % m->sizes[f]];
            int g, l, found = 0, q;
            if (a > b) continue;
            for (g = 0; g < m->nf && !found; ++g)
                for (l = 0; l < m->sizes[g]; ++l)
                    if (m->verts[face_off[g] + l] == b && m->verts[face_off[g] + (l + 1) % m->sizes[g]] == a) {
                        found = 1;
                        break;
                    }
            if (!found) { CHECK_MSG(0, "%s: edge %d-%d has no twin", m->name, a, b); continue; }
            --g;
            ++edges;
            for (q = 0; q < 5; ++q) {
                double tau = q == 0 ? 0.25 : tu_range(&r, 0.03, 0.97), A[18], B[18], TA[18], TB[18];
                side sa, sb;
                int d;
                if (fabs(tau - 0.5) < 0.03) continue;
                sa = side_of(m, ptex_first, face_off, f, k, tau);
                sb = side_of(m, ptex_first, face_off, g, l, 1 - tau);
                /* on g, tau runs against its own edge, sigma points out of g */
                sb.a[0] = -sb.a[0]; sb.a[1] = -sb.a[1]; sb.b[0] = -sb.b[0]; sb.b[1] = -sb.b[1];
                if (!seval(s, sa.ptex, sa.uv, A) || !seval(s, sb.ptex, sb.uv, B)) { CHECK(0); goto done; }
                transform(A, sa.a, sa.b, TA);
                transform(B, sb.a, sb.b, TB);
                for (d = 0; d < 6; ++d) {
                    double na = uu_norm(TA + 3 * d), nb = uu_norm(TB + 3 * d);
                    double scale = na > nb ? na : nb, jump = vdiff(TA + 3 * d, TB + 3 * d), rel;
                    if (scale < diag) scale = diag;
                    rel = jump / scale;
                    if (rel > worst) worst = rel;
                    CHECK_MSG(rel <= g_tol, "%s %s: edge %d-%d tau %.6f block %d: face %d ptex %d (%.6f,%.6f) vs face %d ptex %d (%.6f,%.6f): jump %.3g rel %.3g",
                              m->name, sname, a, b, tau, d, f, sa.ptex, sa.uv[0], sa.uv[1], g, sb.ptex,
                              sb.uv[0], sb.uv[1], jump, rel);
                }
            }
        }
    /* the edges inside an n-gon: sub-face k's edge (1,0)-(1,1) (midpoint of
     * edge (k,k+1) to the centre) is sub-face k+1's edge (1,1)-(0,1) */
    for (f = 0; f < m->nf; ++f) {
        int n = m->sizes[f], q;
        if (n == 4) continue;
        for (k = 0; k < n; ++k)
            for (q = 0; q < 4; ++q) {
                double t = tu_range(&r, 0.03, 0.97), uv[2], al[2], in[2], A[18], B[18], TA[18], TB[18];
                side sa, sb;
                int d;
                uu_edge_param(1, t, uv, al, in);
                sa.ptex = ptex_first[f] + k; memcpy(sa.uv, uv, sizeof uv); memcpy(sa.a, al, sizeof al); memcpy(sa.b, in, sizeof in);
                uu_edge_param(2, 1 - t, uv, al, in);
                sb.ptex = ptex_first[f] + (k + 1) % n; memcpy(sb.uv, uv, sizeof uv);
                sb.a[0] = -al[0]; sb.a[1] = -al[1]; sb.b[0] = -in[0]; sb.b[1] = -in[1];
                if (!seval(s, sa.ptex, sa.uv, A) || !seval(s, sb.ptex, sb.uv, B)) { CHECK(0); goto done; }
                transform(A, sa.a, sa.b, TA);
                transform(B, sb.a, sb.b, TB);
                ++edges;
                for (d = 0; d < 6; ++d) {
                    double na = uu_norm(TA + 3 * d), nb = uu_norm(TB + 3 * d);
                    double scale = na > nb ? na : nb, jump = vdiff(TA + 3 * d, TB + 3 * d), rel;
                    if (scale < diag) scale = diag;
                    rel = jump / scale;
                    if (rel > worst) worst = rel;
                    CHECK_MSG(rel <= g_tol, "%s %s: face %d sub-faces %d|%d t %.6f block %d: jump %.3g rel %.3g",
                              m->name, sname, f, k, (k + 1) % n, t, d, jump, rel);
                }
            }
    }
done:
    if (worst > worst_mesh) worst_mesh = worst;
    printf("mesh %s %s: %d edges (input + inside n-gons), worst relative jump %.3g\n", m->name, sname, edges, worst);
    free(ptex_first); free(face_off); free(mem);
}

int main(int argc, char **argv) {
    ccs_scheme cc = {ccs_rule_catmull_clark, 0}, pd = {ccs_rule_paper, CCS_DELTA_DEFAULT},
               p5 = {ccs_rule_paper, 0.5}, tu = {ccs_rule_tuned, 0};
    static const char *objs[] = {"catmark_toroidal_tet", "catmark_smoothtris0", "catmark_pyramid"};
    uu_mesh m;
    int i;
    if (argc > 1 && strcmp(argv[1], "--fail-demo") == 0) g_tol = 1e-17;
    patch_tests();
    uu_cube(&m);
    mesh_test(&m, &cc, "CC"); mesh_test(&m, &pd, "paper-default"); mesh_test(&m, &p5, "paper-0.5");
    uu_mesh_free(&m);
    uu_pyramid(&m);
    mesh_test(&m, &cc, "CC"); mesh_test(&m, &pd, "paper-default");
    uu_mesh_free(&m);
    uu_prism(&m, 5);
    mesh_test(&m, &cc, "CC"); mesh_test(&m, &pd, "paper-default");
    uu_mesh_free(&m);
    uu_prism(&m, 7);
    mesh_test(&m, &p5, "paper-0.5");
    uu_mesh_free(&m);
    for (i = 0; i < 3; ++i) {
        if (uu_load_obj(objs[i], &m) != 0) { CHECK(0); continue; }
        mesh_test(&m, &cc, "CC"); mesh_test(&m, &pd, "paper-default"); mesh_test(&m, &tu, "tuned");
        uu_mesh_free(&m);
    }
    printf("test_continuity: worst patch %.3g, worst mesh %.3g (tolerance %.1g)\n", worst_patch, worst_mesh, g_tol);
    return TEST_RESULT();
}
