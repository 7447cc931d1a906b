/* Checks of the brute-force oracle itself (no library calls), so that a
 * disagreement between oracle and library can be blamed correctly:
 *   1. the refiner's modified points equal docs/scheme.md §1's printed expansions of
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
 *   5. delta*(n) from the closed-form spectrum matches docs/scheme.md §8's table;
 *   6-8. the tuned rule (docs/tuned.md): parameters against its check values and
 *      the spectrum they must produce, one tuned step against the rules
 *      (filter through its Fourier response), convergence of the refiner to
 *      docs/tuned.md's limit point; 2-4 also run with the tuned rule. */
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

/* 1. Modified step against docs/scheme.md §1's expanded formulas. */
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
    CHECK_MSG(worst < 1e-15, "n=%d delta=%g: modified ring off docs/scheme.md expansion by %.3g",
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
    snprintf(path, sizeof path, "%s/meshes/%s.obj", CCS_DATA_DIR, name);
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
/* rule: 0 plain CC, 1 paper at delta, 2 tuned (delta unused) */
static void check_levels(const char *name, bf_mesh *base, int rule, double delta, int k)
{
    bf_mesh a, b;
    static bf_tuned tab[BF_MAX_VALENCE + 1];
    int paper = rule != 0, tuned = rule == 2;
    double deltas[BF_MAX_VALENCE + 1], size = mesh_size(base);
    double worst[3] = {0, 0, 0}, worst_loose = 0, worst_lim = 0, worst_corner = 0;
    int iso = -1, iso2 = -1, i, f, samples = 0, corners = 0;
    tu_rng rng;
    rng.s = 777u + (uint64_t)k * 31u + (uint64_t)rule;
    for (i = 0; i <= BF_MAX_VALENCE; ++i) deltas[i] = delta;
    bf_tuned_table(tab);
    if (tuned ? (bf_subdivide_tuned(base, tab, k, &a, &iso) ||
                 bf_subdivide_tuned(base, tab, k + 1, &b, &iso2))
              : (bf_subdivide(base, paper ? deltas : NULL, k, &a, &iso) ||
                 bf_subdivide(base, paper ? deltas : NULL, k + 1, &b, &iso2))) {
        CHECK_MSG(0, "%s: refinement failed", name);
        return;
    }
    CHECK(iso == iso2);
    /* 2. limit points at the finer level b: of every vertex for plain CC,
     * of the extraordinary vertices for the paper rule (the closed form of
     * a regular vertex next to one is not its limit once the modification
     * moves its neighbours); for the tuned rule l . (V, avg E, avg F) of
     * docs/tuned.md at the extraordinary vertices */
    for (i = 0; i < a.nv; ++i) {
        double la[3], lb[3];
        if (a.vhe[i] < 0 || (paper && a.valence[i] == 4)) continue;
        if (tuned) {
            bf_tuned_limit_point(&a, i, &tab[a.valence[i]], la);
            bf_tuned_limit_point(&b, i, &tab[a.valence[i]], lb);
        } else {
            bf_limit_point(&a, i, la);
            bf_limit_point(&b, i, lb);
        }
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
              "%s rule=%d: levels %d and %d disagree: P %.3g, D %.3g, D2 %.3g", name,
              rule, a.level, b.level, worst[0], worst[1], worst[2]);
    /* 3b. teeth: for the paper rule with delta != 1, the weaker (plain CC)
     * exactness test would accept faces next to an extraordinary vertex
     * whose surface the next modified step changes. */
    if (tuned || (paper && delta != 1.0)) {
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
           name, tuned ? "tuned" : (paper ? "paper" : "cc"), paper && !tuned ? delta : 1.0,
           iso, a.level, b.level, samples, worst[0], worst[1], worst[2], worst_lim, corners,
           worst_corner, "");
    if (tuned || (paper && delta != 1.0))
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
        /* docs/scheme.md §8 calls its table approximate; the optimum sits on a very
         * flat kink (mu switches from omega = 0 to omega = 2) */
        CHECK_MSG(fabs(d - spec[i].d) <= 1e-4, "delta*(%d) = %.6f, docs/scheme.md %.4f", spec[i].n, d,
                  spec[i].d);
        if (spec[i].r > 0)
            CHECK_MSG(fabs(r - spec[i].r) <= 6e-4, "ratio at delta*(%d) = %.4f, docs/scheme.md %.3f",
                      spec[i].n, r, spec[i].r);
        CHECK(c1);
        printf("delta*(%d) = %.6f (docs/scheme.md %.4f), mu/lambda1^2 = %.4f\n", spec[i].n, d,
               spec[i].d, r);
    }
    for (i = 0; i < (int)(sizeof cc / sizeof cc[0]); ++i) {
        int c1;
        double r = bf_growth_ratio(cc[i].n, 1.0, &c1);
        CHECK_MSG(fabs(r - cc[i].r) <= 6e-4, "CC ratio(%d) = %.4f, docs/scheme.md %.3f", cc[i].n, r,
                  cc[i].r);
    }
    {
        int c1;
        bf_growth_ratio(5, 0.0, &c1);
        CHECK_MSG(!c1, "n=5, delta=0 must not be C1 (docs/scheme.md §5)");
    }
}

/* ------------------------------------------------------------------------ */
/* The tuned rule (docs/tuned.md). */

/* 6. Parameters: docs/tuned.md's check-value table (15 digits), the 20-digit
 * lambda1 of n = 3, and the spectrum they are meant to produce. */
static void check_tuned_params(void)
{
    static const struct { int n; double l1, kappa, sigma, alpha, beta, gamma; } tab[] = {
        {3, 0.380098410044118, 0.878634276358989, 0.878634276358989, 0.394474801318066,
         0.500000000000000, 0.105525198681934},
        {5, 0.549988354518297, 1.0, 0.780449003266359, 0.630012702966585, 0.312396203625740,
         0.057591093407675},
        {6, 0.579682326102211, 1.0, 0.680061656966381, 0.669364932528603, 0.275978933869820,
         0.054656133601577},
        {8, 0.611116526694538, 1.0, 0.594581457408712, 0.711622523392937, 0.236606373289793,
         0.051771103317270},
        {12, 0.634796412353932, 1.0, 0.541665539086870, 0.744385772469125, 0.205288728881409,
         0.050325498649466},
        {16, 0.643334922473186, 1.0, 0.524619692300433, 0.756554786780870, 0.193149617798029,
         0.050295595421101},
        {24, 0.649515097431418, 1.0, 0.512886328827428, 0.765619861791345, 0.183597603656491,
         0.050782534552164},
        {32, 0.651694298097927, 1.0, 0.508864489928718, 0.768936683434153, 0.179835874410996,
         0.051227442154852},
        {50, 0.653354115214352, 1.0, 0.505840485953564, 0.771586040903571, 0.176552760195089,
         0.051861198901340}};
    int i, n;
    double worst = 0, worst_spec = 0;
    bf_tuned t;
    CHECK(bf_tuned_params(4, &t) != 0 && bf_tuned_params(2, &t) != 0 &&
          bf_tuned_params(BF_MAX_VALENCE + 1, &t) != 0);
    for (i = 0; i < (int)(sizeof tab / sizeof tab[0]); ++i) {
        double got[6], want[6];
        int k;
        CHECK(bf_tuned_params(tab[i].n, &t) == 0);
        got[0] = t.lambda1; got[1] = t.kappa; got[2] = t.sigma;
        got[3] = t.alpha; got[4] = t.beta; got[5] = t.gamma;
        want[0] = tab[i].l1; want[1] = tab[i].kappa; want[2] = tab[i].sigma;
        want[3] = tab[i].alpha; want[4] = tab[i].beta; want[5] = tab[i].gamma;
        for (k = 0; k < 6; ++k) {
            double d = fabs(got[k] - want[k]);
            if (d > worst) worst = d;
            CHECK_MSG(d <= 1e-14, "tuned n=%d parameter %d: %.17g, docs/tuned.md %.15f (diff %.3g)",
                      tab[i].n, k, got[k], want[k], d);
        }
    }
    bf_tuned_params(3, &t);
    CHECK_MSG(fabs(t.lambda1 - 0.38009841004411783289) <= 1e-16,
              "tuned lambda1(3) = %.20f, docs/tuned.md 0.38009841004411783289", t.lambda1);
    /* Spectrum from the closed-form blocks, n = 3..BF_MAX_VALENCE. */
    for (n = 3; n <= BF_MAX_VALENCE; ++n) {
        double M[3][3], L, mu, l[3], x[3], e;
        int j, r;
        if (n == 4) continue;
        bf_tuned_params(n, &t);
        bf_tuned_block(n, &t, M, &L, &mu, l);
        CHECK_MSG(t.alpha > 0 && t.beta > 0 && t.gamma > 0, "tuned n=%d: weights not positive", n);
        /* det(M - x I) = 0 at x = 1, L, mu_minus */
        x[0] = 1.0; x[1] = L; x[2] = mu;
        for (j = 0; j < 3; ++j) {
            double a = M[0][0] - x[j], b = M[1][1] - x[j], c = M[2][2] - x[j];
            double det = a * (b * c - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * c - M[1][2] * M[2][0]) +
                         M[0][2] * (M[1][0] * M[2][1] - b * M[2][0]);
            if (fabs(det) > worst_spec) worst_spec = fabs(det);
        }
        /* l M = l, sum l = 1 */
        for (r = 0; r < 3; ++r) {
            e = l[0] * M[0][r] + l[1] * M[1][r] + l[2] * M[2][r] - l[r];
            if (fabs(e) > worst_spec) worst_spec = fabs(e);
        }
        e = l[0] + l[1] + l[2] - 1.0;
        if (fabs(e) > worst_spec) worst_spec = fabs(e);
        if (n == 3) {
            /* omega = 1 block with s = kappa, c = -1/2: roots lambda1 and L */
            double tr = 0.25 + t.kappa * (3.0 - 0.5) / 8.0, dt = t.kappa / 16.0;
            e = fabs(t.lambda1 + L - tr) + fabs(t.lambda1 * L - dt);
        } else {
            /* omega = 1 (s = kappa = 1): lambda1 the larger CC root;
             * omega = 2 (s = sigma): L the larger root */
            double c1 = cos(2 * 3.14159265358979323846 / n), c2 = cos(4 * 3.14159265358979323846 / n);
            double tr2 = 0.25 + t.sigma * (3.0 + c2) / 8.0, d2 = t.sigma / 16.0;
            double disc = tr2 * tr2 - 4 * d2;
            e = fabs(t.lambda1 * t.lambda1 - (5.0 + c1) / 8.0 * t.lambda1 + 1.0 / 16.0) +
                fabs((tr2 + sqrt(disc > 0 ? disc : 0)) / 2.0 - L);
            /* the other omega = 2 root stays below L */
            CHECK_MSG((tr2 - sqrt(disc > 0 ? disc : 0)) / 2.0 < L - 1e-3, "tuned n=%d: omega=2 roots", n);
        }
        if (e > worst_spec) worst_spec = e;
    }
    CHECK_MSG(worst_spec < 1e-14, "tuned closed-form spectrum residual %.3g", worst_spec);
    printf("tuned parameters: max |oracle - docs/tuned.md table| %.2e, spectrum residual (n=3..%d) %.2e\n",
           worst, BF_MAX_VALENCE, worst_spec);
}

/* 7. One tuned step (level 1 -> 2 of the cage) against docs/tuned.md's rules,
 * checked in other terms than the refiner computes them: the filtered ring
 * through its discrete Fourier transform (responses 1, kappa, sigma, 0),
 * the edge and vertex points by their formulas, every other point equal to
 * the plain step; level 1 plain; n = 3 is the paper's blend at
 * delta = (1 + 2 kappa)/3 plus the vertex rule. */
static void check_tuned_step(int n)
{
    cage c;
    bf_mesh base, l1, l2, l2s, l2p;
    static bf_tuned tab[BF_MAX_VALENCE + 1];
    tu_rng rng;
    char err[200];
    int E[128], F[128], E2[128], F2[128], j, i, w;
    unsigned char *ring;
    double size, worst_fft = 0, worst_e = 0, worst_v = 0, worst_other = 0, worst_paper = -1;
    const bf_tuned *t;
    rng.s = 4711u + (uint64_t)n;
    build_cage(&c, n, &rng);
    if (bf_mesh_build(&base, c.nv, c.pos, c.nf, c.sizes, c.verts, err, sizeof err)) {
        CHECK_MSG(0, "%s", err);
        free_cage(&c);
        return;
    }
    bf_tuned_table(tab);
    t = &tab[n];
    size = mesh_size(&base);
    CHECK(bf_refine(&base, &l1, NULL) == 0);
    CHECK(bf_refine_tuned(&l1, &l2, tab) == 0);
    CHECK(bf_refine(&l1, &l2s, NULL) == 0);
    CHECK(bf_vertex_ring(&l1, 0, E, F, 128) == n);
    CHECK(bf_vertex_ring(&l2, 0, E2, F2, 128) == n);
    /* Fourier: mode w of the filtered ring = s_w * mode w of the plain ring */
    for (w = 0; w < n; ++w) {
        int ww = w <= n / 2 ? w : n - w;
        double sw = ww == 0 ? 1.0 : (ww == 1 ? t->kappa : (ww == 2 ? t->sigma : 0.0));
        int k;
        if (n == 3 && ww == 1) sw = t->kappa;
        for (k = 0; k < 3; ++k) {
            double re = 0, im = 0, re0 = 0, im0 = 0;
            for (j = 0; j < n; ++j) {
                double a = 2 * 3.14159265358979323846 * w * j / n;
                re += cos(a) * l2.pos[3 * F2[j] + k];
                im -= sin(a) * l2.pos[3 * F2[j] + k];
                re0 += cos(a) * l2s.pos[3 * F2[j] + k];
                im0 -= sin(a) * l2s.pos[3 * F2[j] + k];
            }
            re -= sw * re0;
            im -= sw * im0;
            if (sqrt(re * re + im * im) / n / size > worst_fft)
                worst_fft = sqrt(re * re + im * im) / n / size;
        }
    }
    /* edge points from the filtered face points; vertex rule */
    for (j = 0; j < n; ++j) {
        double eb[3], *V = l1.pos, *Ej = l1.pos + 3 * E[j];
        double *Fm = l2.pos + 3 * F2[(j + n - 1) % n], *Fj = l2.pos + 3 * F2[j];
        int k;
        for (k = 0; k < 3; ++k) eb[k] = ((V[k] + Ej[k]) / 2 + (Fm[k] + Fj[k]) / 2) / 2;
        if (vdiff(eb, l2.pos + 3 * E2[j]) / size > worst_e)
            worst_e = vdiff(eb, l2.pos + 3 * E2[j]) / size;
    }
    {
        double vp[3] = {0, 0, 0};
        axpy(vp, t->alpha, l1.pos);
        for (j = 0; j < n; ++j) {
            axpy(vp, t->beta / n, l1.pos + 3 * E[j]);
            axpy(vp, t->gamma / n, l1.pos + 3 * F[j]);
        }
        worst_v = vdiff(vp, l2.pos) / size;
    }
    /* everything else is the plain step (the cage's other extraordinary
     * vertices, on the seam and at the south pole, are tuned as well) */
    ring = (unsigned char *)calloc((size_t)l2.nv, 1);
    for (i = 0; i < l1.nv; ++i) {
        int ne, E3[128], F3[128];
        if (l1.vhe[i] < 0 || l1.valence[i] == 4) continue;
        ring[i] = 2;
        ne = bf_vertex_ring(&l2, i, E3, F3, 128);
        for (j = 0; j < ne; ++j) ring[E3[j]] = ring[F3[j]] = 1;
    }
    CHECK(l2.nv == l2s.nv);
    for (i = 0; i < l2.nv; ++i)
        if (!ring[i] && vdiff(l2.pos + 3 * i, l2s.pos + 3 * i) > worst_other)
            worst_other = vdiff(l2.pos + 3 * i, l2s.pos + 3 * i);
    free(ring);
    ring = NULL;
    CHECK_MSG(worst_fft < 1e-15 && worst_e < 1e-15 && worst_v < 1e-15,
              "tuned step n=%d: filter %.3g, edge points %.3g, vertex point %.3g", n, worst_fft,
              worst_e, worst_v);
    CHECK_MSG(worst_other == 0.0, "tuned step n=%d: a point outside the 1-ring moved (%.3g)", n,
              worst_other);
    /* Level 1 is never modified. */
    {
        bf_mesh s1;
        int iso = -1;
        CHECK(bf_subdivide_tuned(&base, tab, 1, &s1, &iso) == 0);
        CHECK(iso == 0);
        CHECK(s1.nv == l1.nv && memcmp(s1.pos, l1.pos, sizeof(double) * 3 * (size_t)l1.nv) == 0);
        bf_mesh_free(&s1);
    }
    if (n == 3) {
        double deltas[BF_MAX_VALENCE + 1];
        for (i = 0; i <= BF_MAX_VALENCE; ++i) deltas[i] = (1.0 + 2.0 * t->kappa) / 3.0;
        CHECK(bf_refine(&l1, &l2p, deltas) == 0);
        worst_paper = 0;
        ring = (unsigned char *)calloc((size_t)l2.nv, 1);
        for (i = 0; i < l1.nv; ++i) ring[i] = l1.vhe[i] >= 0 && l1.valence[i] != 4;
        for (i = 0; i < l2.nv; ++i)
            if (!ring[i] && vdiff(l2.pos + 3 * i, l2p.pos + 3 * i) / size > worst_paper)
                worst_paper = vdiff(l2.pos + 3 * i, l2p.pos + 3 * i) / size;
        free(ring);
        CHECK_MSG(worst_paper < 1e-15, "tuned n=3 is not the paper at delta=(1+2kappa)/3: %.3g",
                  worst_paper);
        bf_mesh_free(&l2p);
    }
    printf("tuned step n=%-2d: filter (Fourier) %.2e, edge points %.2e, vertex point %.2e, "
           "outside 1-ring %.1e", n, worst_fft, worst_e, worst_v, worst_other);
    if (worst_paper >= 0) printf(", vs paper at delta=(1+2kappa)/3 %.2e", worst_paper);
    printf("\n");
    bf_mesh_free(&l2s);
    bf_mesh_free(&l2);
    bf_mesh_free(&l1);
    bf_mesh_free(&base);
    free_cage(&c);
}

/* 8. The refiner converges to docs/tuned.md's limit point l . (V, avg E, avg F)
 * of the level-1 net: the quantity stays put over the tuned steps, V^k
 * approaches it at the cup rate L = lambda1^2, and the exact three-level
 * extrapolation with the omega = 0 eigenvalues {L, mu_minus} lands on it.
 * It is not the Catmull–Clark closed form. */
static void check_tuned_limit(int n)
{
    cage c;
    bf_mesh cur, nxt;
    static bf_tuned tab[BF_MAX_VALENCE + 1];
    tu_rng rng;
    char err[200];
    double M[3][3], L, mu, l[3], lim[3], cc[3], Vk[12][3], size, inv = 0, ext = 0, ratio = 0;
    int k, K = 3;
    rng.s = 8086u + (uint64_t)n;
    build_cage(&c, n, &rng);
    if (bf_mesh_build(&cur, c.nv, c.pos, c.nf, c.sizes, c.verts, err, sizeof err)) {
        CHECK_MSG(0, "%s", err);
        free_cage(&c);
        return;
    }
    bf_tuned_table(tab);
    bf_tuned_block(n, &tab[n], M, &L, &mu, l);
    size = mesh_size(&cur);
    while (K < 8 && 8.0 * n * pow(4.0, K + 1) <= 150000.0) ++K;
    memcpy(Vk[0], cur.pos, sizeof Vk[0]);
    for (k = 1; k <= K; ++k) {
        int rc = k == 1 ? bf_refine(&cur, &nxt, NULL) : bf_refine_tuned(&cur, &nxt, tab);
        CHECK(rc == 0);
        if (rc) break;
        bf_mesh_free(&cur);
        cur = nxt;
        memcpy(Vk[k], cur.pos, sizeof Vk[k]); /* vertex 0 keeps its index */
        if (k == 1) {
            bf_tuned_limit_point(&cur, 0, &tab[n], lim);
            bf_limit_point(&cur, 0, cc);
        } else {
            double lk[3];
            bf_tuned_limit_point(&cur, 0, &tab[n], lk);
            if (vdiff(lk, lim) / size > inv) inv = vdiff(lk, lim) / size;
        }
    }
    for (k = 1; k + 2 <= K; ++k) {
        double x[3], e;
        int d;
        for (d = 0; d < 3; ++d)
            x[d] = (Vk[k + 2][d] - (L + mu) * Vk[k + 1][d] + L * mu * Vk[k][d]) /
                   ((1.0 - L) * (1.0 - mu));
        e = vdiff(x, lim) / size;
        if (e > ext) ext = e;
    }
    ratio = vdiff(Vk[K], lim) / vdiff(Vk[K - 1], lim);
    CHECK_MSG(inv < 1e-14, "tuned n=%d: l.(V, avg E, avg F) drifts by %.3g", n, inv);
    CHECK_MSG(ext < 1e-13, "tuned n=%d: extrapolated V^k misses the limit point by %.3g", n, ext);
    CHECK_MSG(fabs(ratio / L - 1.0) < 0.02, "tuned n=%d: |V^k - lim| ratio %.6f, L = %.6f", n,
              ratio, L);
    CHECK_MSG(vdiff(lim, cc) / size > 1e-6, "tuned n=%d: limit equals the CC closed form?", n);
    printf("tuned limit n=%-2d: levels 1..%d, invariant %.2e, extrapolation %.2e, "
           "|V^%d - lim| = %.2e, ratio %.6f (L = %.6f), CC closed form differs by %.2e\n",
           n, K, inv, ext, K, vdiff(Vk[K], lim) / size, ratio, L, vdiff(lim, cc) / size);
    bf_mesh_free(&cur);
    free_cage(&c);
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
        check_levels(meshes[i], &m, 2, 0.0, 3);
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
            check_levels("cage n=7", &m, 2, 0.0, 4);
            bf_mesh_free(&m);
        }
        free_cage(&c);
    }
    check_spec_delta_table();
    check_tuned_params();
    {
        static const int tn[] = {3, 5, 6, 8, 12, 16, 24, 32};
        for (i = 0; i < (int)(sizeof tn / sizeof tn[0]); ++i) {
            check_tuned_step(tn[i]);
            check_tuned_limit(tn[i]);
        }
    }
    return TEST_RESULT();
}
