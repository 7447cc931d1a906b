/* Checks of the open-mesh oracle (bf_boundary.c) itself; no library calls.
 * These are what make it a reference for issue 3:
 *   1. closed meshes: bf_boundary refines exactly like the closed-mesh
 *      oracle bruteforce.c (same points, plain CC, paper at 0.5, tuned);
 *   2. refinement invariance: the B-spline-with-phantoms evaluation of an
 *      exact face at level k equals that of level k+1 (whole mesh) and the
 *      local (crop + refine) evaluation from the isolated net, on every
 *      synthetic and shared open mesh, both boundary modes, all rules. This
 *      is the numerical proof that the phantom construction 2B - I is the
 *      limit surface of the boundary rules; the same check FAILS when the
 *      phantoms are constant (P = B) or when 1-face boundary vertices in
 *      edge-only mode are taken for regular (the check has teeth);
 *   3. boundary curves: along every boundary edge of the input the oracle's
 *      limit is the uniform cubic B-spline of the boundary polygon (corners
 *      interpolated through the phantom 2C - N), position and tangent;
 *   4. limit points: at regular vertices the B-spline corner value equals
 *      the closed form ((E+4V+E)/6, V, the n = 4 formula); at irregular
 *      vertices samples at 2^-j approach the closed form;
 *   5. derivatives: Su, Sv, Suu, Suv, Svv against central differences;
 *   6. input validation: the non-manifold shapes of tests/data/meshes are
 *      flagged with the expected problem, bare vertices are accepted. */
#include "testutil.h"
#include "bruteforce.h"
#include "bf_boundary.h"
#include "bnd_meshes.h"

#include <string.h>

static double vdiff(const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return sqrt(dx * dx + dy * dy + dz * dz);
}

static double bbox_diag(int nv, const double *pos)
{
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    int v, k;
    for (v = 0; v < nv; ++v)
        for (k = 0; k < 3; ++k) {
            if (pos[3 * v + k] < lo[k]) lo[k] = pos[3 * v + k];
            if (pos[3 * v + k] > hi[k]) hi[k] = pos[3 * v + k];
        }
    return vdiff(lo, hi);
}

static const char *rule_name(const bb_rule *r)
{
    return r->kind == BB_RULE_CC ? "cc" : r->kind == BB_RULE_TUNED ? "tuned" : "paper";
}

/* ---------------------------------------------------------------------- */
/* 1. closed meshes against bruteforce.c */

static void check_closed(const char *name, int nv, double *pos, int nf, int *sizes, int *verts)
{
    bf_mesh b0, b;
    bb_mesh c0, c;
    char err[200];
    unsigned probs;
    int rule, iso, v;
    double size = bbox_diag(nv, pos), deltas[BF_MAX_VALENCE + 1];
    static bf_tuned tab[BF_MAX_VALENCE + 1];
    bb_rule r;
    bf_tuned_table(tab);
    for (v = 0; v <= BF_MAX_VALENCE; ++v) deltas[v] = 0.5;
    if (bf_mesh_build(&b0, nv, pos, nf, sizes, verts, err, sizeof err)) {
        CHECK_MSG(0, "%s: %s", name, err);
        return;
    }
    if (bb_mesh_build(&c0, nv, pos, nf, sizes, verts, BB_EDGE_ONLY, 0, NULL, &probs, err,
                      sizeof err)) {
        CHECK_MSG(0, "%s: %s", name, err);
        bf_mesh_free(&b0);
        return;
    }
    for (rule = 0; rule < 3; ++rule) {
        double worst = 0;
        int rc;
        if (rule == 0) bb_rule_cc(&r);
        if (rule == 1) bb_rule_paper(&r, 0.5);
        if (rule == 2) bb_rule_tuned(&r);
        rc = rule == 2 ? bf_subdivide_tuned(&b0, tab, 3, &b, &iso)
                       : bf_subdivide(&b0, rule ? deltas : NULL, 3, &b, &iso);
        CHECK(rc == 0);
        if (rc) continue;
        CHECK(bb_subdivide(&c0, &r, iso, 3, &c) == 0);
        CHECK(c.nv == b.nv && c.nf == b.nf);
        if (c.nv == b.nv)
            for (v = 0; v < b.nv; ++v) {
                double e = vdiff(b.pos + 3 * v, c.pos + 3 * v) / size;
                if (e > worst) worst = e;
            }
        CHECK_MSG(worst <= 1e-14, "%s %s: bf_boundary differs from bruteforce by %.3g", name,
                  rule_name(&r), worst);
        printf("closed %-20s %-5s iso %d + 3 levels: max |bf_boundary - bruteforce| / diag %.2e\n",
               name, rule_name(&r), iso, worst);
        bf_mesh_free(&b);
        bb_mesh_free(&c);
    }
    bf_mesh_free(&b0);
    bb_mesh_free(&c0);
}

/* ---------------------------------------------------------------------- */
/* 2. refinement invariance */

typedef struct inv_stats {
    double p, d, d2, local;
    int n, nlocal, fail_local;
} inv_stats;

/* Random points of exact faces of lvA (level iso + k), evaluated on lvB
 * (iso + k + 1, whole mesh) and locally from the isolated net lv0. */
static void invariance(const char *name, const bb_rule *r, const bb_mesh *lv0,
                       const bb_mesh *lvA, int kA, const bb_mesh *lvB, double size, int npts,
                       tu_rng *rng, inv_stats *st, int verbose)
{
    int i, tries = 0, paper_like = r->kind != BB_RULE_CC, printed = 0;
    memset(st, 0, sizeof *st);
    while (st->n < npts && tries < 40 * npts) {
        int f = (int)(tu_next(rng) % (uint64_t)lvA->nf);
        double a[18], u, v, s = tu_uniform(rng), t = tu_uniform(rng);
        bb_result rb, rl;
        ++tries;
        /* half the points on a face edge, where the phantoms act most */
        if (tries & 1) {
            if (tries & 2) s = (tries & 4) ? 0.0 : 1.0;
            else t = (tries & 4) ? 0.0 : 1.0;
        }
        if (!bb_eval_face(lvA, f, paper_like, s, t, a, &u, &v)) continue;
        if (!bb_eval(lvB, r, kA + 1, lvA->fptex[f], u, v, 0, &rb)) {
            CHECK_MSG(0, "%s %s: level %d exact at ptex %d (%g,%g) but not level %d", name,
                      rule_name(r), kA, lvA->fptex[f], u, v, kA + 1);
            continue;
        }
        ++st->n;
        {
            double sc2 = size * ldexp(1.0, 2 * rb.ptex_level);
            double ep = vdiff(a, rb.out) / size, ed = 0, e2 = 0;
            for (i = 1; i < 3; ++i) {
                double e = vdiff(a + 3 * i, rb.out + 3 * i) / size;
                if (e > ed) ed = e;
            }
            for (i = 3; i < 6; ++i) {
                double e = vdiff(a + 3 * i, rb.out + 3 * i) / sc2;
                if (e > e2) e2 = e;
            }
            if (ep > st->p) st->p = ep;
            if (ed > st->d) st->d = ed;
            if (e2 > st->d2) st->d2 = e2;
            if (verbose && (ep > 1e-13 || ed > 1e-12) && printed++ < 3)
                printf("  %s %s: ptex %d (%.6g,%.6g): level %d vs %d: dP %.3g dD %.3g\n", name,
                       rule_name(r), lvA->fptex[f], u, v, kA, kA + 1, ep, ed);
        }
        if (lv0 && st->nlocal < npts / 4) {
            ++st->nlocal;
            if (!bb_eval(lv0, r, 0, lvA->fptex[f], u, v, 12, &rl)) {
                ++st->fail_local;
            } else {
                double e = vdiff(a, rl.out) / size;
                for (i = 1; i < 3; ++i) {
                    double ed = vdiff(a + 3 * i, rl.out + 3 * i) / size;
                    if (ed > e) e = ed;
                }
                if (e > st->local) st->local = e;
            }
        }
    }
}

/* ---------------------------------------------------------------------- */
/* 3. boundary curves against the cubic B-spline of the input polygon */

static void bspline_curve(const double *pm, const double *p0, const double *p1,
                          const double *p2, double t, double out[3], double der[3])
{
    double s = 1 - t, n0 = s * s * s / 6, n1 = (3 * t * t * t - 6 * t * t + 4) / 6;
    double n2 = (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6, n3 = t * t * t / 6;
    double d0 = -s * s / 2, d1 = (3 * t * t - 4 * t) / 2, d2 = (-3 * t * t + 2 * t + 1) / 2,
           d3 = t * t / 2;
    int k;
    for (k = 0; k < 3; ++k) {
        out[k] = n0 * pm[k] + n1 * p0[k] + n2 * p1[k] + n3 * p2[k];
        der[k] = d0 * pm[k] + d1 * p0[k] + d2 * p1[k] + d3 * p2[k];
    }
}

/* For boundary half-edge h (v -> w) of the input mesh: ptex (face, uv) of
 * edge parameter t in [0,1] and d(uv)/dt. */
static void edge_ptex(const bb_mesh *m0, int h, double t, int *p, double uv[2], double duv[2])
{
    int f = m0->hface[h], k = h - m0->fofs[f], n = m0->fofs[f + 1] - m0->fofs[f];
    static const double cu[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    if (n == 4) {
        int k1 = (k + 1) & 3;
        *p = m0->fptex[f];
        uv[0] = cu[k][0] + t * (cu[k1][0] - cu[k][0]);
        uv[1] = cu[k][1] + t * (cu[k1][1] - cu[k][1]);
        duv[0] = cu[k1][0] - cu[k][0];
        duv[1] = cu[k1][1] - cu[k][1];
    } else if (t <= 0.5) { /* sub-face k: u towards the midpoint of (k, k+1) */
        *p = m0->fptex[f] + k;
        uv[0] = 2 * t;
        uv[1] = 0;
        duv[0] = 2;
        duv[1] = 0;
    } else { /* sub-face k+1: v towards the midpoint of (k, k+1) */
        *p = m0->fptex[f] + (k + 1) % n;
        uv[0] = 0;
        uv[1] = 2 * (1 - t);
        duv[0] = 0;
        duv[1] = -2;
    }
}

static void boundary_curves(const char *name, const bb_mesh *m0, const bb_mesh *lv0,
                            const bb_rule *r, double size, double *worst_p, double *worst_d)
{
    int h, j, bad = 0;
    *worst_p = *worst_d = 0;
    for (h = 0; h < m0->nh; ++h) {
        int v, w, a, b, pv, nw, f;
        double pm[3], p2[3];
        if (m0->htwin[h] != BB_OPEN) continue;
        f = m0->hface[h];
        v = m0->hvert[h];
        w = m0->hvert[h + 1 < m0->fofs[f + 1] ? h + 1 : m0->fofs[f]];
        bb_boundary_neighbours(m0, v, &a, &b);
        pv = b; /* the vertex before v along the boundary */
        bb_boundary_neighbours(m0, w, &a, &b);
        nw = a; /* the vertex after w */
        for (j = 0; j < 3; ++j) {
            pm[j] = bb_is_corner(m0, v) ? 2 * m0->pos[3 * v + j] - m0->pos[3 * w + j]
                                        : m0->pos[3 * pv + j];
            p2[j] = bb_is_corner(m0, w) ? 2 * m0->pos[3 * w + j] - m0->pos[3 * v + j]
                                        : m0->pos[3 * nw + j];
        }
        for (j = 0; j <= 8; ++j) {
            double t = j / 8.0, uv[2], duv[2], c[3], dc[3], dp[3];
            int p, k;
            bb_result res;
            edge_ptex(m0, h, t, &p, uv, duv);
            bspline_curve(pm, m0->pos + 3 * v, m0->pos + 3 * w, p2, t, c, dc);
            if (!bb_eval(lv0, r, 0, p, uv[0], uv[1], 14, &res)) {
                CHECK_MSG(0, "%s: boundary point not evaluated", name);
                continue;
            }
            {
                double e = vdiff(res.out, c) / size;
                if (e > *worst_p) *worst_p = e;
                if (e > 1e-13 && bad++ < 3)
                    printf("  %s %s: boundary edge %d-%d t=%g: oracle (%.15g %.15g %.15g) "
                           "B-spline (%.15g %.15g %.15g)\n",
                           name, rule_name(r), v, w, t, res.out[0], res.out[1], res.out[2], c[0],
                           c[1], c[2]);
            }
            if (!res.at_vertex) {
                double e;
                for (k = 0; k < 3; ++k) dp[k] = res.out[3 + k] * duv[0] + res.out[6 + k] * duv[1];
                e = vdiff(dp, dc) / size;
                if (e > *worst_d) *worst_d = e;
            }
        }
    }
}

/* ---------------------------------------------------------------------- */
/* 4. limit points */

static void limit_points(const char *name, const bb_mesh *lv0, const bb_rule *r, double size,
                         double *worst_reg, double *worst_conv, int *n_irr)
{
    int v, c;
    bb_mesh l2;
    *worst_reg = 0;
    *worst_conv = 0;
    *n_irr = 0;
    /* regular vertices of level 2: B-spline corner value = closed form */
    if (bb_subdivide(lv0, r, 0, 2, &l2)) {
        CHECK_MSG(0, "%s: refinement failed", name);
        return;
    }
    for (v = 0; v < l2.nv; ++v) {
        int ptex[64], nc, j;
        double uv[128], un[128], up[128], L[3];
        int cls = bb_vertex_class(&l2, v);
        if (!bb_class_regular(cls)) continue;
        if (bb_limit_point(&l2, v, r, 2, L)) continue;
        nc = bb_vertex_corners(&l2, v, ptex, uv, un, up, 64);
        for (j = 0; j < nc; ++j) {
            bb_result res;
            if (!bb_eval(&l2, r, 2, ptex[j], uv[2 * j], uv[2 * j + 1], 0, &res)) continue;
            if (vdiff(res.out, L) / size > *worst_reg) *worst_reg = vdiff(res.out, L) / size;
        }
    }
    bb_mesh_free(&l2);
    /* irregular vertices of the isolated net: the approach along a ray */
    for (v = 0; v < lv0->nv; ++v) {
        int ptex[64], nc, j, cls = bb_vertex_class(lv0, v);
        double uv[128], un[128], up[128];
        if (cls == BB_C_UNUSED || bb_class_regular(cls)) continue;
        ++*n_irr;
        nc = bb_vertex_corners(lv0, v, ptex, uv, un, up, 64);
        for (c = 0; c < nc && c < 2; ++c) {
            bb_result at, near6, near12;
            double pts[2][2];
            int ok = bb_eval(lv0, r, 0, ptex[c], uv[2 * c], uv[2 * c + 1], 3, &at);
            CHECK_MSG(ok && at.at_vertex, "%s %s: vertex %d (%s) not evaluated as a vertex", name,
                      rule_name(r), v, bb_class_name(cls));
            for (j = 0; j < 2; ++j) {
                double e = ldexp(1.0, j == 0 ? -6 : -12);
                pts[j][0] = uv[2 * c] + e * (0.7 * (un[2 * c] - uv[2 * c]) + 0.3 * (up[2 * c] - uv[2 * c]));
                pts[j][1] = uv[2 * c + 1] +
                            e * (0.7 * (un[2 * c + 1] - uv[2 * c + 1]) + 0.3 * (up[2 * c + 1] - uv[2 * c + 1]));
            }
            if (!ok) continue;
            if (!bb_eval(lv0, r, 0, ptex[c], pts[0][0], pts[0][1], 14, &near6) ||
                !bb_eval(lv0, r, 0, ptex[c], pts[1][0], pts[1][1], 20, &near12)) {
                CHECK_MSG(0, "%s %s: no evaluation near vertex %d", name, rule_name(r), v);
                continue;
            }
            {
                double e6 = vdiff(near6.out, at.out) / size, e12 = vdiff(near12.out, at.out) / size;
                CHECK_MSG(e12 < e6 && e12 < 2e-2, "%s %s: vertex %d (%s): |P - limit| at 2^-6 %.3g, "
                          "at 2^-12 %.3g", name, rule_name(r), v, bb_class_name(cls), e6, e12);
                if (e12 > *worst_conv) *worst_conv = e12;
            }
        }
    }
}

/* ---------------------------------------------------------------------- */
/* 5. finite differences */

static double fd_check(const bb_mesh *lv, const bb_rule *r, int steps, tu_rng *rng, int npts)
{
    int n = 0, tries = 0, k, paper_like = r->kind != BB_RULE_CC;
    double worst = 0;
    while (n < npts && tries++ < 50 * npts) {
        int f = (int)(tu_next(rng) % (uint64_t)lv->nf);
        double a[18], u, v, s = tu_range(rng, 0.2, 0.8), t = tu_range(rng, 0.2, 0.8);
        double h, P[4][18], fd[5][3], scale;
        int q, ok = 1;
        bb_result res;
        if (!bb_eval_face(lv, f, paper_like, s, t, a, &u, &v)) continue;
        h = 1e-4 * ldexp(1.0, -lv->level);
        for (q = 0; q < 4; ++q) {
            double du = q == 0 ? h : q == 1 ? -h : 0, dv = q == 2 ? h : q == 3 ? -h : 0;
            ok &= bb_eval(lv, r, steps, lv->fptex[f], u + du, v + dv, 0, &res);
            memcpy(P[q], res.out, sizeof res.out);
        }
        if (!ok) continue;
        for (k = 0; k < 3; ++k) {
            fd[0][k] = (P[0][k] - P[1][k]) / (2 * h);
            fd[1][k] = (P[2][k] - P[3][k]) / (2 * h);
            fd[2][k] = (P[0][3 + k] - P[1][3 + k]) / (2 * h);
            fd[3][k] = (P[0][6 + k] - P[1][6 + k]) / (2 * h);
            fd[4][k] = (P[2][6 + k] - P[3][6 + k]) / (2 * h);
        }
        scale = 1e-12;
        for (q = 0; q < 5; ++q) scale += sqrt(a[3 + 3 * q] * a[3 + 3 * q] + a[4 + 3 * q] * a[4 + 3 * q] +
                                              a[5 + 3 * q] * a[5 + 3 * q]);
        for (q = 0; q < 5; ++q) {
            double e = vdiff(fd[q], a + 3 + 3 * q) / scale;
            if (e > worst) worst = e;
        }
        ++n;
    }
    return worst;
}

/* ---------------------------------------------------------------------- */

typedef struct mesh_in {
    char name[64];
    int nv, nf, *sizes, *verts, ncorners, *corners;
    double *pos;
} mesh_in;

static double g_worst_inv = 0, g_worst_local = 0, g_worst_curve = 0, g_worst_reg = 0;

static void check_open(const mesh_in *mi, int fast)
{
    int mode, rule;
    double size = bbox_diag(mi->nv, mi->pos);
    for (mode = 0; mode < 2; ++mode)
        for (rule = 0; rule < 4; ++rule) {
            bb_mesh m0, lv0, lvA, lvB;
            bb_rule r;
            char err[200];
            unsigned probs;
            inv_stats st;
            tu_rng rng;
            int kA = 1, nirr;
            double wp, wd, wreg, wconv, wfd;
            if (fast && rule != 0 && rule != 3) continue;
            if (rule == 0) bb_rule_cc(&r);
            if (rule == 1) bb_rule_paper(&r, -1);
            if (rule == 2) bb_rule_paper(&r, 0.5);
            if (rule == 3) bb_rule_tuned(&r);
            if (bb_mesh_build(&m0, mi->nv, mi->pos, mi->nf, mi->sizes, mi->verts, mode,
                              mi->ncorners, mi->corners, &probs, err, sizeof err)) {
                CHECK_MSG(0, "%s: %s", mi->name, err);
                return;
            }
            /* two plain steps: every face a quad and EVs far apart */
            if (bb_subdivide(&m0, &r, 2, 0, &lv0) || bb_subdivide(&lv0, &r, 0, kA, &lvA) ||
                bb_subdivide(&lv0, &r, 0, kA + 1, &lvB)) {
                CHECK_MSG(0, "%s: refinement failed", mi->name);
                bb_mesh_free(&m0);
                return;
            }
            rng.s = 0x9E3779B97F4A7C15ULL ^ (uint64_t)(mi->nv * 131 + mode * 7 + rule);
            invariance(mi->name, &r, &lv0, &lvA, kA, &lvB, size, fast ? 60 : 150, &rng, &st, 1);
            CHECK_MSG(st.n > 10, "%s: only %d exact samples", mi->name, st.n);
            CHECK_MSG(st.p <= 1e-13 && st.d <= 1e-12 && st.d2 <= 1e-11,
                      "%s %s %s: refinement changes the oracle's surface: P %.3g D %.3g D2 %.3g",
                      mi->name, mode ? "edge-only" : "edge+corner", rule_name(&r), st.p, st.d, st.d2);
            CHECK_MSG(st.fail_local == 0 && st.local <= 1e-12,
                      "%s %s: local evaluation: %d failed, max err %.3g", mi->name, rule_name(&r),
                      st.fail_local, st.local);
            boundary_curves(mi->name, &m0, &lv0, &r, size, &wp, &wd);
            CHECK_MSG(wp <= 1e-13 && wd <= 1e-12, "%s %s: boundary curve off: P %.3g D %.3g",
                      mi->name, rule_name(&r), wp, wd);
            limit_points(mi->name, &lv0, &r, size, &wreg, &wconv, &nirr);
            CHECK_MSG(wreg <= 1e-14, "%s %s: regular limit points off by %.3g", mi->name,
                      rule_name(&r), wreg);
            wfd = fd_check(&lvA, &r, kA, &rng, 20);
            CHECK_MSG(wfd <= 1e-6, "%s %s: finite differences off by %.3g", mi->name, rule_name(&r),
                      wfd);
            if (st.p > g_worst_inv) g_worst_inv = st.p;
            if (st.local > g_worst_local) g_worst_local = st.local;
            if (wp > g_worst_curve) g_worst_curve = wp;
            if (wreg > g_worst_reg) g_worst_reg = wreg;
            printf("%-26s %-11s %-5s d=%-4s inv: %3d pts P %.1e D %.1e D2 %.1e | local %.1e | "
                   "curve P %.1e D %.1e | limit reg %.1e, %d irregular, |P(2^-12)-L| %.1e | FD %.1e\n",
                   mi->name, mode ? "edge-only" : "edge+corner", rule_name(&r),
                   rule == 1 ? "def" : rule == 2 ? "0.5" : "-", st.n, st.p, st.d, st.d2, st.local,
                   wp, wd, wreg, nirr, wconv, wfd);
            bb_mesh_free(&m0);
            bb_mesh_free(&lv0);
            bb_mesh_free(&lvA);
            bb_mesh_free(&lvB);
        }
}

/* The invariance check must fail without the phantom rule 2B - I, and when
 * a 1-face boundary vertex of edge-only mode is taken for regular. */
static void check_teeth(const mesh_in *mi, int flags, int mode)
{
    bb_mesh m0, lv0, lvA, lvB;
    bb_rule r;
    char err[200];
    unsigned probs;
    inv_stats st;
    tu_rng rng;
    double size = bbox_diag(mi->nv, mi->pos);
    bb_rule_cc(&r);
    if (bb_mesh_build(&m0, mi->nv, mi->pos, mi->nf, mi->sizes, mi->verts, mode, 0, NULL, &probs,
                      err, sizeof err))
        return;
    bb_debug_flags = flags;
    bb_subdivide(&m0, &r, 1, 0, &lv0);
    bb_subdivide(&lv0, &r, 0, 1, &lvA);
    bb_subdivide(&lv0, &r, 0, 2, &lvB);
    rng.s = 12345;
    invariance(mi->name, &r, NULL, &lvA, 1, &lvB, size, 200, &rng, &st, 0);
    bb_debug_flags = 0;
    CHECK_MSG(st.p > 1e-6, "%s: the invariance check does not see broken %s (dP %.3g)", mi->name,
              flags & 2 ? "phantoms" : "regularity", st.p);
    printf("teeth: %-20s with %-34s: refinement changes P by %.3g (must be large)\n", mi->name,
           flags & 2 ? "constant phantoms" : "1-face edge-only vertices regular", st.p);
    bb_mesh_free(&m0);
    bb_mesh_free(&lv0);
    bb_mesh_free(&lvA);
    bb_mesh_free(&lvB);
}

static int load_shared(const char *name, mesh_in *mi, unsigned *tags)
{
    char path[512], err[256];
    snprintf(path, sizeof path, "%s/meshes/%s.obj", CCS_DATA_DIR, name);
    memset(mi, 0, sizeof *mi);
    snprintf(mi->name, sizeof mi->name, "%s", name);
    if (bf_obj_load(path, &mi->nv, &mi->pos, &mi->nf, &mi->sizes, &mi->verts, err, sizeof err)) {
        CHECK_MSG(0, "%s: %s", path, err);
        return -1;
    }
    if (bb_obj_tags(path, &mi->ncorners, &mi->corners, tags)) {
        CHECK_MSG(0, "%s: tags", path);
        return -1;
    }
    return 0;
}

static void free_in(mesh_in *mi)
{
    free(mi->pos);
    free(mi->sizes);
    free(mi->verts);
    free(mi->corners);
}

static void check_validation(void)
{
    static const struct { const char *name; unsigned expect; } cases[] = {
        {"catmark_nonman_edge100", BB_BAD_NM_EDGE},
        {"catmark_nonman_quadpole8", BB_BAD_REPEATED},
        {"catmark_nonman_quadpole360", BB_BAD_REPEATED},
        {"catmark_nonman_verts", BB_BAD_NM_VERTEX},
        {"catmark_val2_nonman", BB_BAD_NM_EDGE},
        {"catmark_fan", BB_BAD_NM_EDGE},
        {"catmark_gregory_test4", BB_BAD_NM_VERTEX},
        {"catmark_nonman_bareverts", 0},
    };
    int i;
    for (i = 0; i < (int)(sizeof cases / sizeof cases[0]); ++i) {
        mesh_in mi;
        unsigned tags, probs = 0;
        bb_mesh m;
        char err[200];
        int rc;
        if (load_shared(cases[i].name, &mi, &tags)) continue;
        rc = bb_mesh_build(&m, mi.nv, mi.pos, mi.nf, mi.sizes, mi.verts, 0, 0, NULL, &probs, err,
                           sizeof err);
        if (rc == 0) bb_mesh_free(&m);
        CHECK_MSG(cases[i].expect ? (probs & cases[i].expect) != 0 : rc == 0,
                  "%s: problems 0x%x, expected 0x%x", cases[i].name, probs, cases[i].expect);
        printf("validation %-28s problems 0x%02x%s%s\n", cases[i].name, probs, rc ? ": " : "",
               rc ? err : "");
        free_in(&mi);
    }
}

int main(int argc, char **argv)
{
    bm_mesh syn[40];
    int ns, i;
    int fast = argc > 1 && !strcmp(argv[1], "--fast");
    /* 1 */
    {
        static const char *closed[] = {"catmark_cube", "catmark_pyramid", "catmark_torus",
                                       "catmark_gregory_test8"};
        for (i = 0; i < 4; ++i) {
            mesh_in mi;
            unsigned tags;
            if (load_shared(closed[i], &mi, &tags)) continue;
            if (i == 3) { /* valence-2: plain rules only make sense; skip */
                free_in(&mi);
                continue;
            }
            check_closed(mi.name, mi.nv, mi.pos, mi.nf, mi.sizes, mi.verts);
            free_in(&mi);
        }
    }
    /* 6 */
    check_validation();
    /* 2-5 on the synthetic meshes */
    ns = bm_make_all(syn, 40, 777);
    for (i = 0; i < ns; ++i) {
        mesh_in mi;
        memset(&mi, 0, sizeof mi);
        memcpy(mi.name, syn[i].name, sizeof mi.name);
        mi.nv = syn[i].nv;
        mi.pos = syn[i].pos;
        mi.nf = syn[i].nf;
        mi.sizes = syn[i].sizes;
        mi.verts = syn[i].verts;
        mi.ncorners = syn[i].ncorners;
        mi.corners = syn[i].corners;
        check_open(&mi, fast);
        if (i == 0) {
            check_teeth(&mi, 2, BB_EDGE_AND_CORNER);
            check_teeth(&mi, 1, BB_EDGE_ONLY);
        }
    }
    /* and on the open shared meshes without creases, holes or edits */
    {
        static const char *shared[] = {
            "catmark_edgecorner", "catmark_edgeonly", "catmark_flap", "catmark_flap2",
            "catmark_fvar_bound0", "catmark_fvar_bound1", "catmark_fvar_bound3",
            "catmark_gregory_test0", "catmark_gregory_test1",
            "catmark_gregory_test6", "catmark_nonman_bareverts", "catmark_nonquads",
            "catmark_pole8", "catmark_quadstrips", "catmark_tent", "catmark_xord_boundary",
            "catmark_cube_corner0", "catmark_cube_corner1", "catmark_cube_corner2"};
        for (i = 0; i < (int)(sizeof shared / sizeof shared[0]); ++i) {
            mesh_in mi;
            unsigned tags;
            if (load_shared(shared[i], &mi, &tags)) continue;
            CHECK_MSG(!(tags & (BB_TAG_CREASE | BB_TAG_HOLE | BB_TAG_HEDIT)), "%s: tags 0x%x",
                      shared[i], tags);
            check_open(&mi, 1);
            free_in(&mi);
        }
    }
    for (i = 0; i < ns; ++i) bm_free(&syn[i]);
    printf("bf_boundary self-check: worst refinement change %.2e, local vs whole %.2e, boundary "
           "curve %.2e, regular limit points %.2e (relative to the bounding-box diagonal)\n",
           g_worst_inv, g_worst_local, g_worst_curve, g_worst_reg);
    return TEST_RESULT();
}
