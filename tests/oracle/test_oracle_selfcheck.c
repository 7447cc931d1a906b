/* Checks of the brute-force oracle itself (no library calls), so that a
 * disagreement between oracle and library can be blamed correctly:
 *   1. the refiner's modified points equal SPEC §1's printed expansions of
 *      F̄_j and Ē_j in level k-1 points, its plain points the old-point form
 *      of the CC rules, and level 1 is never modified;
 *   2. the closed-form limit point (n²V + 4ΣE + ΣF)/(n(n+5)) is invariant
 *      under the refiner's steps (both rules);
 *   3. refining one level more does not change the surface the oracle
 *      reports anywhere it covers (refinement, ptex tracking, B-spline basis
 *      and chain rule together), and the same check FAILS near
 *      extraordinary vertices if the paper rule's stricter exactness test is
 *      dropped (so the check has teeth);
 *   4. at regular ptex corners the oracle reproduces the limit point of the
 *      vertex that the header's ptex convention names;
 *   5. delta*(n) from the closed-form spectrum matches SPEC §8's table. */
#include "testutil.h"
#include "bruteforce.h"
#include "cage.h"

#include <string.h>

static double vdiff(const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return sqrt(dx * dx + dy * dy + dz * dz);
}

static double mesh_size(const bf_mesh *m)
{
    double lo[3], hi[3];
    int v, k;
    for (k = 0; k < 3; ++k) lo[k] = hi[k] = m->pos[k];
    for (v = 0; v < m->nv; ++v)
        for (k = 0; k < 3; ++k) {
            if (m->pos[3 * v + k] < lo[k]) lo[k] = m->pos[3 * v + k];
            if (m->pos[3 * v + k] > hi[k]) hi[k] = m->pos[3 * v + k];
        }
    return vdiff(lo, hi);
}

static void axpy(double *y, double a, const double *x)
{
    y[0] += a * x[0];
    y[1] += a * x[1];
    y[2] += a * x[2];
}

/* 1. Modified step against SPEC §1's expanded formulas. */
static void check_expanded(int n, double delta)
{
    cage c;
    bf_mesh base, l1, l2, l2s;
    tu_rng rng;
    char err[200];
    double deltas[BF_MAX_VALENCE + 1], worst = 0, worst_plain = 0, size;
    int E[128], F[128], E2[128], F2[128], j, i, nn;
    rng.s = 12345u + (uint64_t)n;
    build_cage(&c, n, &rng);
    if (bf_mesh_build(&base, c.nv, c.pos, c.nf, c.sizes, c.verts, err, sizeof err)) {
        CHECK_MSG(0, "%s", err);
        free_cage(&c);
        return;
    }
    for (i = 0; i <= BF_MAX_VALENCE; ++i) deltas[i] = delta;
    CHECK(bf_refine(&base, &l1, NULL) == 0);
    CHECK(bf_refine(&l1, &l2, deltas) == 0);
    CHECK(bf_refine(&l1, &l2s, NULL) == 0);
    size = mesh_size(&base);
    nn = bf_vertex_ring(&l1, 0, E, F, 128);
    CHECK(nn == n);
    CHECK(bf_vertex_ring(&l2, 0, E2, F2, 128) == n);
    for (j = 0; j < n; ++j) {
        const double *V = l1.pos;
#define P1(ix) (l1.pos + 3 * (ix))
        int jm1 = (j + n - 1) % n, jp1 = (j + 1) % n, jp2 = (j + 2) % n,
            jm2 = (j + 2 * n - 2) % n;
        double fb[3] = {0, 0, 0}, eb[3] = {0, 0, 0}, fs[3] = {0, 0, 0},
               es[3] = {0, 0, 0};
        axpy(fb, 0.25, V);
        axpy(fb, (1 - delta) / 8, P1(E[jm1]));
        axpy(fb, (1 - delta) / 8, P1(E[jp2]));
        axpy(fb, (1 + delta) / 8, P1(E[j]));
        axpy(fb, (1 + delta) / 8, P1(E[jp1]));
        axpy(fb, (1 - delta) / 8, P1(F[jm1]));
        axpy(fb, (1 - delta) / 8, P1(F[jp1]));
        axpy(fb, delta / 4, P1(F[j]));
        axpy(eb, 3.0 / 8, V);
        axpy(eb, (1 - delta) / 32, P1(E[jm2]));
        axpy(eb, (1 - delta) / 32, P1(E[jp2]));
        axpy(eb, 1.0 / 16, P1(E[jm1]));
        axpy(eb, 1.0 / 16, P1(E[jp1]));
        axpy(eb, (5 + delta) / 16, P1(E[j]));
        axpy(eb, (1 - delta) / 32, P1(F[jm2]));
        axpy(eb, (1 - delta) / 32, P1(F[jp1]));
        axpy(eb, (1 + delta) / 32, P1(F[jm1]));
        axpy(eb, (1 + delta) / 32, P1(F[j]));
        /* plain CC in old points */
        axpy(fs, 0.25, V);
        axpy(fs, 0.25, P1(E[j]));
        axpy(fs, 0.25, P1(E[jp1]));
        axpy(fs, 0.25, P1(F[j]));
        axpy(es, 3.0 / 8, V);
        axpy(es, 3.0 / 8, P1(E[j]));
        axpy(es, 1.0 / 16, P1(E[jm1]));
        axpy(es, 1.0 / 16, P1(E[jp1]));
        axpy(es, 1.0 / 16, P1(F[jm1]));
        axpy(es, 1.0 / 16, P1(F[j]));
#undef P1
        if (vdiff(fb, l2.pos + 3 * F2[j]) > worst) worst = vdiff(fb, l2.pos + 3 * F2[j]);
        if (vdiff(eb, l2.pos + 3 * E2[j]) > worst) worst = vdiff(eb, l2.pos + 3 * E2[j]);
        if (vdiff(fs, l2s.pos + 3 * F2[j]) > worst_plain)
            worst_plain = vdiff(fs, l2s.pos + 3 * F2[j]);
        if (vdiff(es, l2s.pos + 3 * E2[j]) > worst_plain)
            worst_plain = vdiff(es, l2s.pos + 3 * E2[j]);
    }
    {
        /* the EV's own point is standard: old-point form */
        double vp[3] = {0, 0, 0};
        axpy(vp, 1 - 7.0 / (4 * n), l1.pos);
        for (j = 0; j < n; ++j) {
            axpy(vp, 3.0 / (2.0 * n * n), l1.pos + 3 * E[j]);
            axpy(vp, 1.0 / (4.0 * n * n), l1.pos + 3 * F[j]);
        }
        if (vdiff(vp, l2.pos) > worst) worst = vdiff(vp, l2.pos);
        if (vdiff(vp, l2s.pos) > worst_plain) worst_plain = vdiff(vp, l2s.pos);
    }
    worst /= size;
    worst_plain /= size;
    CHECK_MSG(worst < 1e-15, "n=%d delta=%g: modified ring off SPEC expansion by %.3g",
              n, delta, worst);
    CHECK_MSG(worst_plain < 1e-15, "n=%d: plain ring off CC by %.3g", n, worst_plain);
    /* Level 1 is never modified: bf_subdivide's first step is plain. */
    {
        bf_mesh s1;
        int iso = -1;
        CHECK(bf_subdivide(&base, deltas, 1, &s1, &iso) == 0);
        CHECK(iso == 0);
        CHECK(s1.nv == l1.nv && memcmp(s1.pos, l1.pos, sizeof(double) * 3 * (size_t)l1.nv) == 0);
        bf_mesh_free(&s1);
    }
    printf("expanded formulas n=%-2d delta=%.2f: modified %.2e, plain %.2e\n", n, delta,
           worst, worst_plain);
    bf_mesh_free(&l2s);
    bf_mesh_free(&l2);
    bf_mesh_free(&l1);
    bf_mesh_free(&base);
    free_cage(&c);
}

static int load_mesh(const char *name, bf_mesh *m)
{
    char path[512], err[256];
    int nv, nf, *sizes, *verts, rc;
    double *pos;
    snprintf(path, sizeof path, "%s/meshes/%s.obj", CCS_SHARED_DIR, name);
    if (bf_obj_load(path, &nv, &pos, &nf, &sizes, &verts, err, sizeof err)) {
        CHECK_MSG(0, "%s: %s", path, err);
        return -1;
    }
    rc = bf_mesh_build(m, nv, pos, nf, sizes, verts, err, sizeof err);
    CHECK_MSG(rc == 0, "%s: %s", path, err);
    free(pos);
    free(sizes);
    free(verts);
    return rc;
}

/* 2-4 on one mesh and rule. */
static void check_levels(const char *name, bf_mesh *base, int paper, double delta, int k)
{
    bf_mesh a, b;
    double deltas[BF_MAX_VALENCE + 1], size = mesh_size(base);
    double worst[3] = {0, 0, 0}, worst_loose = 0, worst_lim = 0, worst_corner = 0;
    int iso = -1, iso2 = -1, i, f, samples = 0, corners = 0;
    tu_rng rng;
    rng.s = 777u + (uint64_t)k * 31u + (uint64_t)paper;
    for (i = 0; i <= BF_MAX_VALENCE; ++i) deltas[i] = delta;
    if (bf_subdivide(base, paper ? deltas : NULL, k, &a, &iso) ||
        bf_subdivide(base, paper ? deltas : NULL, k + 1, &b, &iso2)) {
        CHECK_MSG(0, "%s: refinement failed", name);
        return;
    }
    CHECK(iso == iso2);
    /* 2. limit points at the finer level b: of every vertex for plain CC,
     * of the extraordinary vertices for the paper rule (the closed form of
     * a regular vertex next to one is not its limit once the modification
     * moves its neighbours) */
    for (i = 0; i < a.nv; ++i) {
        double la[3], lb[3];
        if (a.vhe[i] < 0 || (paper && a.valence[i] == 4)) continue;
        bf_limit_point(&a, i, la);
        bf_limit_point(&b, i, lb);
        if (vdiff(la, lb) / size > worst_lim) worst_lim = vdiff(la, lb) / size;
    }
    CHECK_MSG(worst_lim < 1e-14, "%s: limit point not invariant (%.3g)", name, worst_lim);
    /* 3. cross-level agreement on random points of exact faces of a */
    for (i = 0; i < 400; ++i) {
        double oa[18], ob[18], u, v, s = tu_uniform(&rng), t = tu_uniform(&rng);
        int g;
        f = (int)(tu_next(&rng) % (uint64_t)a.nf);
        if (!bf_eval_face(&a, paper, f, s, t, oa, &u, &v)) continue;
        CHECK_MSG(bf_eval(&b, paper, a.fptex[f], u, v, ob),
                  "%s: level %d covers (%d,%g,%g) but level %d does not", name, a.level,
                  a.fptex[f], u, v, b.level);
        ++samples;
        for (g = 0; g < 6; ++g) {
            /* derivatives scaled by the face size to the power of order */
            double scale = g == 0 ? 1.0 : (g < 3 ? 1.0 : 1.0);
            double d = vdiff(oa + 3 * g, ob + 3 * g) / size / scale;
            int slot = g == 0 ? 0 : (g < 3 ? 1 : 2);
            if (slot == 2) d /= ldexp(1.0, 2 * b.level);
            if (d > worst[slot]) worst[slot] = d;
        }
    }
    CHECK_MSG(samples > 100, "%s: only %d samples covered", name, samples);
    CHECK_MSG(worst[0] < 1e-13 && worst[1] < 1e-12 && worst[2] < 1e-13,
              "%s paper=%d: levels %d and %d disagree: P %.3g, D %.3g, D2 %.3g", name,
              paper, a.level, b.level, worst[0], worst[1], worst[2]);
    /* 3b. teeth: for the paper rule with delta != 1, the weaker (plain CC)
     * exactness test would accept faces next to an extraordinary vertex
     * whose surface the next modified step changes. */
    if (paper && delta != 1.0) {
        int ev_faces = 0;
        for (f = 0; f < a.nf; ++f) {
            int q;
            if (bf_face_exact(&a, 1, f) || !bf_face_exact(&a, 0, f)) continue;
            ++ev_faces;
            /* the step changes level-b points next to the vertex only, so
             * try the quarter of the face nearest to it; avoid level-b cell
             * corners, where the B-spline reads only the 3x3 around them */
            for (q = 0; q < 4; ++q) {
                double oa[18], ob[18], u, v, s = q & 1 ? 0.8 : 0.2, t = q & 2 ? 0.7 : 0.3;
                if (!bf_eval_face(&a, 0, f, s, t, oa, &u, &v)) continue;
                if (!bf_eval(&b, 1, a.fptex[f], u, v, ob)) continue;
                if (vdiff(oa, ob) / size > worst_loose) worst_loose = vdiff(oa, ob) / size;
            }
        }
        if (ev_faces)
            CHECK_MSG(worst_loose > 1e-8,
                      "%s: the loose exactness test was not caught (%.3g over %d faces)",
                      name, worst_loose, ev_faces);
    }
    /* 4. regular ptex corners of the input faces: the header's convention
     * names the vertex; the oracle must give its limit point there. */
    {
        int p = 0;
        for (f = 0; f < base->nf; ++f) {
            int sz = base->fofs[f + 1] - base->fofs[f], c;
            for (c = 0; c < (sz == 4 ? 4 : sz); ++c) {
                static const double cu[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                int ptex = sz == 4 ? p : p + c;
                int vert = base->hvert[base->fofs[f] + c];
                double u = sz == 4 ? cu[c][0] : 0.0, v = sz == 4 ? cu[c][1] : 0.0;
                double o[18], lim[3];
                if (base->valence[vert] != 4) continue;
                if (!bf_eval(&b, paper, ptex, u, v, o)) continue;
                bf_limit_point(&b, vert, lim);
                ++corners;
                if (vdiff(o, lim) / size > worst_corner) worst_corner = vdiff(o, lim) / size;
            }
            p += sz == 4 ? 1 : sz;
        }
        CHECK_MSG(worst_corner < 1e-13, "%s: ptex corner vs limit point %.3g", name,
                  worst_corner);
    }
    printf("%-22s %-5s delta=%.2f iso=%d levels %d/%d: samples %d, P %.2e D %.2e D2 %.2e,"
           " limit pt %.2e, corners %d: %.2e%s\n",
           name, paper ? "paper" : "cc", paper ? delta : 1.0, iso, a.level, b.level, samples,
           worst[0], worst[1], worst[2], worst_lim, corners, worst_corner,
           paper && delta != 1.0 ? "" : "");
    if (paper && delta != 1.0)
        printf("%-22s       loose exactness test would err by %.2e (must be large)\n", "",
               worst_loose);
    bf_mesh_free(&a);
    bf_mesh_free(&b);
}

static void check_spec_delta_table(void)
{
    static const struct { int n; double d, r; } spec[] = {
        {3, 0.9952, 1.000}, {5, 0.9476, 1.121}, {6, 0.9048, 1.194}, {7, 0.8647, 1.242},
        {8, 0.8254, 1.277}, {10, 0.7461, 1.326}, {12, 0.6651, 1.358}, {16, 0.4979, 1.400},
        {20, 0.3260, 1.425}, {24, 0.1511, 1.442}, {32, 0.0, -1}, {48, 0.0, -1}};
    static const struct { int n; double r; } cc[] = {
        {3, 0.991}, {5, 1.124}, {6, 1.220}, {7, 1.289}, {8, 1.339}, {10, 1.402},
        {12, 1.439}, {16, 1.477}, {20, 1.495}, {24, 1.505}};
    int i;
    for (i = 0; i < (int)(sizeof spec / sizeof spec[0]); ++i) {
        double d = bf_default_delta(spec[i].n);
        int c1;
        double r = bf_growth_ratio(spec[i].n, d, &c1);
        /* SPEC §8 calls its table approximate; the optimum sits on a very
         * flat kink (mu switches from omega = 0 to omega = 2) */
        CHECK_MSG(fabs(d - spec[i].d) <= 1e-4, "delta*(%d) = %.6f, SPEC %.4f", spec[i].n, d,
                  spec[i].d);
        if (spec[i].r > 0)
            CHECK_MSG(fabs(r - spec[i].r) <= 6e-4, "ratio at delta*(%d) = %.4f, SPEC %.3f",
                      spec[i].n, r, spec[i].r);
        CHECK(c1);
        printf("delta*(%d) = %.6f (SPEC %.4f), mu/lambda1^2 = %.4f\n", spec[i].n, d,
               spec[i].d, r);
    }
    for (i = 0; i < (int)(sizeof cc / sizeof cc[0]); ++i) {
        int c1;
        double r = bf_growth_ratio(cc[i].n, 1.0, &c1);
        CHECK_MSG(fabs(r - cc[i].r) <= 6e-4, "CC ratio(%d) = %.4f, SPEC %.3f", cc[i].n, r,
                  cc[i].r);
    }
    {
        int c1;
        bf_growth_ratio(5, 0.0, &c1);
        CHECK_MSG(!c1, "n=5, delta=0 must not be C1 (SPEC §5)");
    }
}

int main(void)
{
    static const int ns[] = {3, 5, 6, 8, 13};
    static const double ds[] = {0.0, 0.3, 0.5, 1.0};
    static const char *meshes[] = {"catmark_cube", "catmark_pyramid", "catmark_gregory_test8",
                                   "catmark_torus", "catmark_toroidal_tet"};
    int i, j;
    for (i = 0; i < (int)(sizeof ns / sizeof ns[0]); ++i)
        for (j = 0; j < (int)(sizeof ds / sizeof ds[0]); ++j) check_expanded(ns[i], ds[j]);
    for (i = 0; i < (int)(sizeof meshes / sizeof meshes[0]); ++i) {
        bf_mesh m;
        if (load_mesh(meshes[i], &m)) continue;
        check_levels(meshes[i], &m, 0, 1.0, 3);
        check_levels(meshes[i], &m, 1, 0.0, 3);
        check_levels(meshes[i], &m, 1, 0.5, 3);
        bf_mesh_free(&m);
    }
    {
        /* the cage itself, deeper */
        cage c;
        bf_mesh m;
        tu_rng rng;
        char err[200];
        rng.s = 99;
        build_cage(&c, 7, &rng);
        if (bf_mesh_build(&m, c.nv, c.pos, c.nf, c.sizes, c.verts, err, sizeof err) == 0) {
            check_levels("cage n=7", &m, 0, 1.0, 4);
            check_levels("cage n=7", &m, 1, 0.25, 4);
            bf_mesh_free(&m);
        }
        free_cage(&c);
    }
    check_spec_delta_table();
    return TEST_RESULT();
}
