/* Patch-level oracle test: ccs_patch_evaluate / ccs_patch_evaluate_table
 * against whole-mesh brute-force subdivision (bruteforce.c).
 *
 * For valence n the test uses the closed cage of cage.h around an n-valent
 * pole (two 2x2-sector disks glued with a twist; see there why the seam
 * carries valence-3 vertices and why they cannot reach the tested patch).
 *
 * The patch (V, E1, F1, E2) is input face 0, so its ptex (u,v) is the
 * patch's (u,v). After k brute-force levels, every level-k face of the
 * patch with a regular 16-point block is an exact B-spline patch; that
 * covers max(u,v) >= 2^(1-k), i.e. the docs/scheme.md §3 levels m = 1..k-1.
 *
 * The tuned rule (docs/tuned.md) is one more case: the oracle refines with its
 * own closed-form parameters (checked against docs/tuned.md's table in the
 * self-check, against ccs_tuned_parameters here), the corner must be
 * docs/tuned.md's limit point l . (V, avg E, avg F) of the level-1 net, and at
 * n = 3 and 5 every parameter moved by 1e-6 in the oracle must make the
 * comparison fail. */
#include "ccsmooth.h"
#include "testutil.h"
#include "bruteforce.h"
#include "cage.h"

#include <string.h>

#define TOL 1e-11

static double vdiff(const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return sqrt(dx * dx + dy * dy + dz * dz);
}

static int level_of(double u, double v)
{
    double w = u > v ? u : v;
    int m = 1;
    while (w < ldexp(1.0, -m)) ++m;
    return m;
}

/* Test samples: random ones stratified by docs/scheme.md §3 level m = 1..mmax, and
 * fixed ones on cell and patch boundaries. */
static int make_samples(tu_rng *rng, int mmax, double *uv, int cap)
{
    int count = 0, m, i;
    static const double fixed[][2] = {
        {1, 1}, {1, 0}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {0, 0.5}, {1, 0.3},
        {0.3, 1}, {0.75, 0.25}, {0.25, 0.75}, {0.625, 0.375}, {0.5, 1},
        {1, 0.5}, {0.875, 0.0625}};
    for (i = 0; i < (int)(sizeof fixed / sizeof fixed[0]) && count < cap; ++i) {
        uv[2 * count] = fixed[i][0];
        uv[2 * count + 1] = fixed[i][1];
        ++count;
    }
    for (m = 1; m <= mmax; ++m) {
        double lo = ldexp(1.0, -m), hi = ldexp(1.0, 1 - m);
        /* cell corners of this level */
        double edge[][2] = {{lo, 0}, {0, lo}, {lo, lo}, {lo, 0.75 * lo},
                            {0.5 * lo, lo}, {1.5 * lo, 1.5 * lo}};
        for (i = 0; i < 6 && count < cap; ++i) {
            uv[2 * count] = edge[i][0];
            uv[2 * count + 1] = edge[i][1];
            ++count;
        }
        for (i = 0; i < 14 && count < cap; ++i) {
            double w = tu_range(rng, lo, hi), o = tu_range(rng, 0, w);
            int swap = (int)(tu_next(rng) & 1);
            uv[2 * count] = swap ? o : w;
            uv[2 * count + 1] = swap ? w : o;
            ++count;
        }
    }
    return count;
}

typedef struct errs { double p, d, d2; } errs;

/* One library evaluation path against the oracle values. Returns the
 * number of failed samples. */
static int compare(const char *label, int n, double size, const double *ref,
                   const double *lib, int m, errs *e)
{
    int g, fails = 0;
    double ep = 0, ed = 0, ed2 = 0;
    ep = vdiff(ref, lib);
    for (g = 1; g <= 2; ++g) {
        double d = vdiff(ref + 3 * g, lib + 3 * g);
        if (d > ed) ed = d;
    }
    /* Second derivatives: the brute force itself loses a factor 4^k of
     * precision through the chain rule, and so does any evaluator; the
     * natural scale of their rounding error is size * 4^(m+1) * eps. */
    for (g = 3; g <= 5; ++g) {
        double d = vdiff(ref + 3 * g, lib + 3 * g) / ldexp(1.0, 2 * (m + 1));
        if (d > ed2) ed2 = d;
    }
    ep /= size;
    ed /= size;
    ed2 /= size;
    if (ep > e->p) e->p = ep;
    if (ed > e->d) e->d = ed;
    if (ed2 > e->d2) e->d2 = ed2;
    if (ep > TOL || ed > TOL || ed2 > TOL) {
        ++fails;
        (void)label;
        (void)n;
    }
    return fails;
}

/* Valence -> delta table for the oracle. */
static void fill_deltas(double *d, double delta)
{
    int i;
    for (i = 0; i <= BF_MAX_VALENCE; ++i)
        d[i] = delta >= 0 ? delta : (i >= 3 ? ccs_default_delta(i) : 1.0);
}

typedef struct scheme_case {
    const char *name;
    int use_null;
    ccs_scheme s;
} scheme_case;

/* Teeth for the tuned case: the oracle with one tuned parameter moved by
 * 1e-6 (which: 0 alpha, 1 beta, 2 gamma, 3 kappa, 4 sigma) refined to level
 * 4, against the library. Returns the largest relative error of P, Su, Sv
 * over the covered samples; the unperturbed comparison must pass and this
 * one must not. */
static double tuned_perturbed_err(const bf_mesh *base, int n, int which, const double *ctrl,
                                  const double *uv, int ns, double size)
{
    static bf_tuned tab[BF_MAX_VALENCE + 1];
    const ccs_scheme sch = {ccs_rule_tuned, 0.0};
    bf_mesh ref;
    double worst = 0, *p;
    int iso, j;
    bf_tuned_table(tab);
    p = which == 0 ? &tab[n].alpha : which == 1 ? &tab[n].beta : which == 2 ? &tab[n].gamma
        : which == 3 ? &tab[n].kappa : &tab[n].sigma;
    *p += 1e-6;
    if (bf_subdivide_tuned(base, tab, 4, &ref, &iso)) return -1;
    for (j = 0; j < ns; ++j) {
        double o[18], l[18];
        int g;
        if (!bf_eval(&ref, 1, 0, uv[2 * j], uv[2 * j + 1], o)) continue;
        if (ccs_patch_evaluate(&sch, n, ctrl, uv[2 * j], uv[2 * j + 1], l) != ccs_status_ok)
            continue;
        for (g = 0; g < 3; ++g)
            if (vdiff(o + 3 * g, l + 3 * g) / size > worst) worst = vdiff(o + 3 * g, l + 3 * g) / size;
    }
    bf_mesh_free(&ref);
    return worst;
}

static void run_valence(int n, int k)
{
    cage c;
    bf_mesh base, ref, ref_cc;
    char err[256];
    tu_rng rng;
    int iso = -1, i, si, ns, K = 2 * n + 8;
    double ctrl[3 * (2 * 128 + 8)], lo[3], hi[3], size, uv[2 * 256];
    double deltas[BF_MAX_VALENCE + 1];
    double limit[3], tlimit[3];
    static bf_tuned tab[BF_MAX_VALENCE + 1];
    static const scheme_case cases[] = {
        {"cc", 0, {ccs_rule_catmull_clark, 0.0}},
        {"paper d=1", 0, {ccs_rule_paper, 1.0}},
        {"paper d=0", 0, {ccs_rule_paper, 0.0}},
        {"paper d=0.5", 0, {ccs_rule_paper, 0.5}},
        {"paper default", 0, {ccs_rule_paper, CCS_DELTA_DEFAULT}},
        {"NULL (default)", 1, {ccs_rule_paper, CCS_DELTA_DEFAULT}},
        {"tuned", 0, {ccs_rule_tuned, 0.0}},
    };
    int ncases = (int)(sizeof cases / sizeof cases[0]);

    rng.s = 0x9E3779B97F4A7C15ULL ^ (uint64_t)n * 1000003u;
    build_cage(&c, n, &rng);
    if (bf_mesh_build(&base, c.nv, c.pos, c.nf, c.sizes, c.verts, err,
                      sizeof err)) {
        CHECK_MSG(0, "n=%d: cage mesh rejected: %s", n, err);
        free_cage(&c);
        return;
    }
    CHECK(base.valence[0] == n);
    for (i = 1; i <= 2 * n; ++i) CHECK(base.valence[c.net[i]] == 4);
    CHECK(bf_is_isolated(&base));
    for (i = 0; i < K; ++i) memcpy(ctrl + 3 * i, c.pos + 3 * c.net[i], 3 * sizeof(double));
    for (i = 0; i < 3; ++i) lo[i] = hi[i] = ctrl[i];
    for (i = 0; i < K; ++i) {
        int d;
        for (d = 0; d < 3; ++d) {
            if (ctrl[3 * i + d] < lo[d]) lo[d] = ctrl[3 * i + d];
            if (ctrl[3 * i + d] > hi[d]) hi[d] = ctrl[3 * i + d];
        }
    }
    size = vdiff(lo, hi);
    bf_limit_point(&base, 0, limit);
    /* docs/tuned.md: the tuned limit point is l . (V, avg E, avg F) of the
     * level-1 net (level 1 is plain) */
    bf_tuned_table(tab);
    {
        bf_mesh l1;
        if (bf_refine(&base, &l1, NULL) == 0) {
            bf_tuned_limit_point(&l1, 0, &tab[n], tlimit);
            bf_mesh_free(&l1);
        } else {
            CHECK_MSG(0, "n=%d: refinement failed", n);
            tlimit[0] = tlimit[1] = tlimit[2] = 0;
        }
    }
    ns = make_samples(&rng, k - 1, uv, 256);

    /* Plain CC reference, shared by "cc" and (self-check) "paper d=1". */
    if (bf_subdivide(&base, NULL, k, &ref_cc, &iso)) {
        CHECK_MSG(0, "n=%d: refinement failed", n);
        bf_mesh_free(&base);
        free_cage(&c);
        return;
    }
    CHECK(iso == 0);

    for (si = 0; si < ncases; ++si) {
        const scheme_case *sc = &cases[si];
        int tuned = sc->s.rule == ccs_rule_tuned;
        int paper = sc->s.rule == ccs_rule_paper || tuned; /* strict exactness */
        const double *want_limit = tuned ? tlimit : limit;
        double delta = sc->s.delta;
        const ccs_table *st = NULL, *ct = NULL;
        void *mem = NULL;
        size_t bytes;
        ccs_status cs;
        errs e_static = {0, 0, 0}, e_table = {0, 0, 0};
        int fails = 0, have_static, uncovered = 0, j;
        double selfcheck = 0, corner_err = 0, vlim_err = 0;
        bf_mesh *oracle = &ref_cc;
        const ccs_scheme *lib_s = sc->use_null ? NULL : &sc->s;

        if (n == 4 && !(si == 0 || si == 4)) continue; /* sanity case only */

        if (tuned) {
            if (bf_subdivide_tuned(&base, tab, k, &ref, &iso)) {
                CHECK_MSG(0, "n=%d %s: refinement failed", n, sc->name);
                continue;
            }
            oracle = &ref;
            /* docs/tuned.md: l . (V, avg E, avg F) is invariant under the tuned
             * steps (checked for convergence in the self-check) */
            {
                double lk[3];
                bf_tuned_limit_point(oracle, 0, &tab[n], lk);
                vlim_err = vdiff(lk, tlimit) / size;
                CHECK_MSG(vlim_err < 1e-13, "n=%d %s: limit point drifts by %.3g",
                          n, sc->name, vlim_err);
            }
        } else if (paper) {
            fill_deltas(deltas, delta);
            if (bf_subdivide(&base, deltas, k, &ref, &iso)) {
                CHECK_MSG(0, "n=%d %s: refinement failed", n, sc->name);
                continue;
            }
            oracle = &ref;
            /* docs/scheme.md §1: the limit point is invariant under the modified
             * steps, and V^k tends to it. */
            {
                double lk[3];
                bf_limit_point(oracle, 0, lk);
                vlim_err = vdiff(lk, limit) / size;
                CHECK_MSG(vlim_err < 1e-13, "n=%d %s: limit point drifts by %.3g",
                          n, sc->name, vlim_err);
            }
        }

        st = ccs_static_table(lib_s, n);
        /* n = 4 is the plain B-spline patch for every rule: the evaluator
         * needs no table (the header says so for ccs_patch_evaluate). */
        have_static = st != NULL || n == 4;
        bytes = ccs_table_bytes(n);
        mem = bytes ? malloc(bytes) : NULL;
        cs = ccs_table_compute(lib_s, n, mem, bytes, &ct);
        if (n == 4) {
            if (cs != ccs_status_ok)
                printf("note: n=4 %s: ccs_static_table %s, ccs_table_compute answers %s\n",
                       sc->name, st ? "non-NULL" : "NULL", ccs_status_string(cs));
        } else {
            CHECK(bytes > 0);
            CHECK_MSG(cs == ccs_status_ok, "n=%d %s: ccs_table_compute: %s", n, sc->name,
                      ccs_status_string(cs));
        }
        if (cs != ccs_status_ok) ct = NULL;
        if (ct) {
            ccs_scheme ts = ccs_table_scheme(ct);
            CHECK(ccs_table_valence(ct) == n);
            /* paper at delta = 1 is plain CC; either name is right */
            CHECK_MSG(ts.rule == sc->s.rule || (paper && delta == 1.0),
                      "n=%d %s: table rule %d", n, sc->name, (int)ts.rule);
            if (!tuned && paper && ts.rule == ccs_rule_paper) {
                double want = delta >= 0 ? delta : ccs_default_delta(n);
                CHECK_MSG(ts.delta == want, "n=%d %s: table delta %.17g, expected %.17g",
                          n, sc->name, ts.delta, want);
            }
        }
        if (st) {
            ccs_scheme ts = ccs_table_scheme(st);
            if (paper && delta < 0)
                CHECK_MSG(ts.rule == ccs_rule_paper && ts.delta == ccs_default_delta(n),
                          "n=%d: static default table delta %.17g != ccs_default_delta %.17g",
                          n, ts.delta, ccs_default_delta(n));
        }

        for (j = 0; j < ns; ++j) {
            double u = uv[2 * j], v = uv[2 * j + 1], o[18], l[18];
            int m = level_of(u, v);
            if (!bf_eval(oracle, paper, 0, u, v, o)) {
                ++uncovered;
                continue;
            }
            if (!tuned && paper && delta == 1.0) {
                double occ[18];
                if (bf_eval(&ref_cc, 0, 0, u, v, occ)) {
                    int g;
                    for (g = 0; g < 3; ++g) {
                        double d = vdiff(o + 3 * g, occ + 3 * g) / size;
                        if (d > selfcheck) selfcheck = d;
                    }
                }
            }
            cs = ccs_patch_evaluate(lib_s, n, ctrl, u, v, l);
            if (have_static) {
                CHECK_MSG(cs == ccs_status_ok, "n=%d %s (%g,%g): %s", n,
                          sc->name, u, v, ccs_status_string(cs));
                if (cs == ccs_status_ok && compare("static", n, size, o, l, m, &e_static)) {
                    ++fails;
                    fprintf(stderr,
                            "  n=%d %s static (u,v)=(%.17g,%.17g) m=%d: P lib (%.15g %.15g %.15g) "
                            "oracle (%.15g %.15g %.15g); Su lib (%.15g %.15g %.15g) oracle "
                            "(%.15g %.15g %.15g)\n",
                            n, sc->name, u, v, m, l[0], l[1], l[2], o[0], o[1], o[2], l[3],
                            l[4], l[5], o[3], o[4], o[5]);
                }
            } else {
                CHECK_MSG(cs == ccs_status_no_static_table,
                          "n=%d %s: no static table but ccs_patch_evaluate says %s", n,
                          sc->name, ccs_status_string(cs));
            }
            if (ct) {
                cs = ccs_patch_evaluate_table(ct, ctrl, u, v, l);
                CHECK_MSG(cs == ccs_status_ok, "n=%d %s table (%g,%g): %s", n,
                          sc->name, u, v, ccs_status_string(cs));
                if (cs == ccs_status_ok && compare("table", n, size, o, l, m, &e_table)) {
                    ++fails;
                    fprintf(stderr,
                            "  n=%d %s table (u,v)=(%.17g,%.17g) m=%d: P lib (%.15g %.15g %.15g) "
                            "oracle (%.15g %.15g %.15g); Su lib (%.15g %.15g %.15g) oracle "
                            "(%.15g %.15g %.15g)\n",
                            n, sc->name, u, v, m, l[0], l[1], l[2], o[0], o[1], o[2], l[3],
                            l[4], l[5], o[3], o[4], o[5]);
                }
            }
        }
        CHECK_MSG(uncovered == 0, "n=%d %s: %d samples not covered by the oracle",
                  n, sc->name, uncovered);
        CHECK_MSG(fails == 0, "n=%d %s: %d sample(s) beyond tolerance", n, sc->name, fails);
        if (!tuned && paper && delta == 1.0)
            CHECK_MSG(selfcheck < 1e-14, "n=%d: oracle paper d=1 differs from CC by %.3g",
                      n, selfcheck);

        /* The corner: limit point, ok_corner, zero derivatives. */
        if (n != 4) {
            double l[18];
            const ccs_table *t = st ? st : ct;
            if (t) {
                int g, zero = 1;
                cs = ccs_patch_evaluate_table(t, ctrl, 0.0, 0.0, l);
                CHECK_MSG(cs == ccs_status_ok_corner, "n=%d %s: (0,0) gives %s", n,
                          sc->name, ccs_status_string(cs));
                corner_err = vdiff(l, want_limit) / size;
                CHECK_MSG(corner_err <= TOL, "n=%d %s: corner P off by %.3g", n,
                          sc->name, corner_err);
                for (g = 3; g < 18; ++g) if (l[g] != 0.0) zero = 0;
                CHECK_MSG(zero, "n=%d %s: corner derivatives not zero", n, sc->name);
            }
        }

        {
            char sbuf[64] = "static: none           ", tbuf[64] = "table: none            ";
            if (have_static)
                snprintf(sbuf, sizeof sbuf, "static P %.2e D %.2e D2 %.2e", e_static.p,
                         e_static.d, e_static.d2);
            if (ct)
                snprintf(tbuf, sizeof tbuf, "table P %.2e D %.2e D2 %.2e", e_table.p,
                         e_table.d, e_table.d2);
            printf("n=%-2d k=%d %-15s samples=%d  max rel err: %s | %s | corner %.2e%s\n", n,
                   k, sc->name, ns, sbuf, tbuf, corner_err, fails ? "  FAIL" : "");
        }
        if (tuned && (n == 3 || n == 5) && ccs_static_table(lib_s, n)) {
            static const char *pname[5] = {"alpha", "beta", "gamma", "kappa", "sigma"};
            int w;
            printf("       teeth (oracle parameter + 1e-6, level 4):");
            for (w = 0; w < 5; ++w) {
                double e;
                if (n == 3 && w == 4) continue; /* sigma unused at n = 3 */
                e = tuned_perturbed_err(&base, n, w, ctrl, uv, ns, size);
                CHECK_MSG(e > 100 * TOL, "n=%d tuned: %s + 1e-6 not detected (max err %.3g)", n,
                          pname[w], e);
                printf(" %s %.1e", pname[w], e);
            }
            printf("\n");
        }
        if (!tuned && paper && delta == 1.0)
            printf("       oracle self-check: paper d=1 vs plain CC %.2e\n", selfcheck);
        free(mem);
        if (paper) bf_mesh_free(&ref);
    }
    bf_mesh_free(&ref_cc);
    bf_mesh_free(&base);
    free_cage(&c);
}

/* ccs_default_delta against the independent search of bruteforce.c and the
 * table of docs/scheme.md §8. */
static void check_default_delta(void)
{
    static const struct { int n; double d; } spec[] = {
        {3, 0.9952}, {5, 0.9476}, {6, 0.9048}, {7, 0.8647}, {8, 0.8254},
        {10, 0.7461}, {12, 0.6651}, {16, 0.4979}, {20, 0.3260},
        {24, 0.1511}, {32, 0.0}, {40, 0.0}, {64, 0.0}};
    int i, n;
    double worst = 0;
    for (i = 0; i < (int)(sizeof spec / sizeof spec[0]); ++i) {
        double d = bf_default_delta(spec[i].n);
        CHECK_MSG(fabs(d - spec[i].d) <= 1e-4, "oracle delta*(%d) = %.6f, docs/scheme.md %.4f",
                  spec[i].n, d, spec[i].d);
    }
    for (n = 3; n <= CCS_VALENCE_HARD_CAP; ++n) {
        double mine = bf_default_delta(n), lib = ccs_default_delta(n);
        double d = fabs(mine - lib);
        if (d > worst) worst = d;
        CHECK_MSG(d <= 1e-6, "delta*(%d): library %.12f, oracle %.12f", n, lib, mine);
    }
    CHECK(ccs_default_delta(4) == 1.0);
    printf("default delta: max |library - oracle| over n=3..%d: %.2e\n",
           CCS_VALENCE_HARD_CAP, worst);
}

/* ccs_tuned_parameters against the oracle's closed forms (the oracle's
 * own values are checked against docs/tuned.md's table in the self-check). */
static void check_tuned_parameters(void)
{
    int n;
    double worst = 0;
    ccs_tuned_params lp;
    bf_tuned bp;
    for (n = 3; n <= CCS_VALENCE_HARD_CAP && n <= BF_MAX_VALENCE; ++n) {
        double d[6];
        int i;
        ccs_status st;
        if (n == 4) continue;
        st = ccs_tuned_parameters(n, &lp);
        CHECK_MSG(st == ccs_status_ok, "ccs_tuned_parameters(%d): %s", n, ccs_status_string(st));
        if (st != ccs_status_ok) continue;
        bf_tuned_params(n, &bp);
        d[0] = fabs(lp.lambda1 - bp.lambda1);
        d[1] = fabs(lp.kappa - bp.kappa);
        d[2] = n == 3 ? 0.0 : fabs(lp.sigma - bp.sigma); /* sigma unused at n = 3 */
        d[3] = fabs(lp.alpha - bp.alpha);
        d[4] = fabs(lp.beta - bp.beta);
        d[5] = fabs(lp.gamma - bp.gamma);
        for (i = 0; i < 6; ++i) {
            if (d[i] > worst) worst = d[i];
            CHECK_MSG(d[i] <= 1e-14, "ccs_tuned_parameters(%d) field %d differs from the oracle "
                      "by %.3g", n, i, d[i]);
        }
        if (n == 3 && fabs(lp.sigma - bp.sigma) > 1e-14)
            printf("note: n=3 sigma (unused): library %.17g, oracle/docs/tuned.md table %.17g\n",
                   lp.sigma, bp.sigma);
    }
    printf("tuned parameters: max |library - oracle| over n=3..%d: %.2e\n",
           CCS_VALENCE_HARD_CAP, worst);
}

int main(void)
{
    /* 40: above the default static range (max_valence = 32), run-time tables */
    static const int valences[] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 16, 24, 32, 40};
    int i;
    check_default_delta();
    check_tuned_parameters();
    for (i = 0; i < (int)(sizeof valences / sizeof valences[0]); ++i) {
        int n = valences[i], k = 4;
        /* deepest level with at most ~450k faces; refinement cost is 4x
         * per level */
        while (k < 7 && 8.0 * n * pow(4.0, k + 1) <= 450000.0) ++k;
        run_valence(n, k);
    }
    return TEST_RESULT();
}
