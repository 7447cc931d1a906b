/* Mesh-level oracle test: ccs_surface_memory_bound / ccs_surface_build /
 * ccs_surface_evaluate against whole-mesh brute-force subdivision
 * (bruteforce.c) on closed meshes from tests/data/meshes.
 *
 * Per mesh and scheme the oracle refines to level iso + k and the library
 * is sampled at
 *   - random points of exact faces, stratified by the distance of the face
 *     to the nearest extraordinary vertex (so that docs/scheme.md §3's levels near
 *     the vertices are exercised as much as the regular parts),
 *   - every ptex corner that the header's ptex convention names an input
 *     vertex (quad corners, n-gon sub-face corner 0), and every
 *     extraordinary corner of the isolated net: P must be the closed-form
 *     limit point, CCS_FLAG_CORNER must be set exactly at extraordinary
 *     vertices (and there every derivative is 0).
 * P, Su, Sv (with respect to the ptex face's (u,v)) must agree to 1e-11
 * of the bounding-box diagonal; second derivatives are checked
 * at the same relative tolerance on the scale size * 4^L of the level L of
 * the oracle's face (the chain-rule factor of any evaluator). Curvature
 * (ccs_surface_curvature) is compared with K, H from the oracle's
 * derivatives. Rules: plain CC, paper at delta*(n) and at 0.5, and the
 * tuned rule (docs/tuned.md), whose extraordinary corners must be docs/tuned.md's
 * limit point; the tuned rule also runs on the cages of cage.h for the
 * valences 8..32 that the shared meshes lack. */
#include "ccsmooth.h"
#include "testutil.h"
#include "bruteforce.h"
#include "cage.h"

#include <limits.h>
#include <string.h>

#define TOL 1e-11
#define MAX_FACES 420000.0

typedef struct sample_ref {
    ccs_sample s;
    double ref[18];
    int corner;     /* 0: regular sample; 1: regular vertex; 2: EV */
    int level;      /* ptex level of the oracle's face (for 2nd derivs) */
} sample_ref;

static double vdiff(const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return sqrt(dx * dx + dy * dy + dz * dz);
}

static double vnorm(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

static int ptex_level(const bf_mesh *m, int f)
{
    const int *c = m->fuv + 8 * f;
    int size = abs(c[2] - c[0]) + abs(c[3] - c[1]), L = 0;
    while (L < BF_UV_BITS && (BF_UV_ONE >> L) > size) ++L;
    return L;
}

/* Limit point of vertex v of a refined mesh (level >= 1): the closed form
 * of docs/scheme.md §1 (CC and paper), or docs/tuned.md's l . (V, avg E, avg F) at
 * extraordinary vertices for the tuned rule (tab != NULL). */
static void limit_point(const bf_mesh *m, int v, const bf_tuned *tab, double out[3])
{
    if (tab && m->valence[v] != 4)
        bf_tuned_limit_point(m, v, &tab[m->valence[v]], out);
    else
        bf_limit_point(m, v, out);
}

/* Samples on one refined mesh. */
static int collect_samples(bf_mesh *ref, int paper, const bf_tuned *tab, tu_rng *rng,
                           sample_ref *out, int cap)
{
    int *dist = (int *)malloc(sizeof(int) * (size_t)ref->nv);
    int *band_faces[24], band_count[24], f, b, count = 0, v, i;
    memset(band_count, 0, sizeof band_count);
    bf_ev_distance(ref, dist);
    for (b = 0; b < 24; ++b) band_faces[b] = (int *)malloc(sizeof(int) * (size_t)ref->nf);
    for (f = 0; f < ref->nf; ++f) {
        int h, dmin = INT_MAX;
        if (!bf_face_exact(ref, paper, f)) continue;
        for (h = ref->fofs[f]; h < ref->fofs[f + 1]; ++h)
            if (dist[ref->hvert[h]] < dmin) dmin = dist[ref->hvert[h]];
        if (dmin >= INT_MAX / 4) b = 23; /* no extraordinary vertex at all */
        else {
            b = 0;
            while (b < 22 && (2 << b) <= dmin) ++b;
        }
        band_faces[b][band_count[b]++] = f;
    }
    /* 24 random points per distance band (band b: distance in [2^b, 2^(b+1))) */
    for (b = 0; b < 24; ++b)
        for (i = 0; i < 24 && band_count[b] > 0 && count < cap; ++i) {
            sample_ref *s = &out[count];
            double u, w;
            f = band_faces[b][tu_next(rng) % (uint64_t)band_count[b]];
            if (!bf_eval_face(ref, paper, f, tu_uniform(rng), tu_uniform(rng), s->ref, &u, &w))
                continue;
            s->s.face = ref->fptex[f];
            s->s.u = u < 0 ? 0 : (u > 1 ? 1 : u);
            s->s.v = w < 0 ? 0 : (w > 1 ? 1 : w);
            s->corner = 0;
            s->level = ptex_level(ref, f);
            ++count;
        }
    /* Extraordinary corners (through every face around the vertex), with
     * the closed-form limit point. */
    for (v = 0; v < ref->nv && count < cap; ++v) {
        int ptex[BF_MAX_VALENCE];
        double uv[2 * BF_MAX_VALENCE];
        int nc, j;
        if (ref->vhe[v] < 0 || ref->valence[v] == 4) continue;
        nc = bf_vertex_corners(ref, v, ptex, uv, BF_MAX_VALENCE);
        for (j = 0; j < nc && count < cap; ++j) {
            sample_ref *s = &out[count++];
            memset(s->ref, 0, sizeof s->ref);
            limit_point(ref, v, tab, s->ref);
            s->s.face = ptex[j];
            s->s.u = uv[2 * j];
            s->s.v = uv[2 * j + 1];
            s->corner = 2;
            s->level = 0;
        }
    }
    for (b = 0; b < 24; ++b) free(band_faces[b]);
    free(dist);
    return count;
}

/* Corners named by the header convention on the INPUT faces (independent of
 * the oracle's ptex tracking): quad corners (0,0),(1,0),(1,1),(0,1) are
 * vertices 0..3, sub-face k of an n-gon has vertex k at (0,0). */
static int input_corner_samples(const int *sizes, const int *verts, int nf,
                                const bf_mesh *ref, const bf_tuned *tab, sample_ref *out,
                                int cap)
{
    static const double cu[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    int f, p = 0, ofs = 0, count = 0, c;
    for (f = 0; f < nf; ++f) {
        for (c = 0; c < (sizes[f] == 4 ? 4 : sizes[f]) && count < cap; ++c) {
            sample_ref *s = &out[count++];
            int vert = verts[ofs + c];
            memset(s->ref, 0, sizeof s->ref);
            limit_point(ref, vert, tab, s->ref);
            s->s.face = sizes[f] == 4 ? p : p + c;
            s->s.u = sizes[f] == 4 ? cu[c][0] : 0.0;
            s->s.v = sizes[f] == 4 ? cu[c][1] : 0.0;
            s->corner = ref->valence[vert] == 4 ? 1 : 2;
            s->level = 0;
        }
        p += sizes[f] == 4 ? 1 : sizes[f];
        ofs += sizes[f];
    }
    return count;
}

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* K and H from the oracle's derivatives (H > 0 bending away from Su x Sv,
 * +1/r on a sphere with outward normals). */
static int oracle_curvature(const double *r, double *K, double *H)
{
    const double *a = r + 3, *b = r + 6;
    double n[3], nn, E, F, G, L, M, N, den;
    n[0] = a[1] * b[2] - a[2] * b[1];
    n[1] = a[2] * b[0] - a[0] * b[2];
    n[2] = a[0] * b[1] - a[1] * b[0];
    nn = vnorm(n);
    if (!(nn > 0)) return 0;
    n[0] /= nn;
    n[1] /= nn;
    n[2] /= nn;
    E = dot3(a, a);
    F = dot3(a, b);
    G = dot3(b, b);
    L = dot3(r + 9, n);
    M = dot3(r + 12, n);
    N = dot3(r + 15, n);
    den = E * G - F * F;
    *K = (L * N - M * M) / den;
    *H = -(E * N - 2 * F * M + G * L) / (2 * den);
    return 1;
}

typedef struct lib_case {
    const char *name;
    int use_null;
    ccs_scheme s;
} lib_case;

static void run_library(const char *mesh_name, const lib_case *lc, const ccs_mesh *cm,
                        const bf_mesh *base, int iso, const sample_ref *smp, int ns,
                        double size)
{
    size_t bound = 0;
    void *mem;
    ccs_surface *surf = NULL;
    ccs_error err;
    ccs_status st;
    const ccs_scheme *sch = lc->use_null ? NULL : &lc->s;
    ccs_sample *req;
    double *P, *Su, *Sv, *Suu, *Suv, *Svv, *N;
    unsigned char *flags;
    ccs_outputs out;
    double e_p = 0, e_d = 0, e_d2 = 0, e_corner = 0, e_n = 0;
    int i, f, fails = 0, flag_fails = 0;

    st = ccs_surface_memory_bound(cm, sch, &bound);
    CHECK_MSG(st == ccs_status_ok, "%s %s: memory_bound: %s", mesh_name, lc->name,
              ccs_status_string(st));
    if (st != ccs_status_ok) return;
    mem = malloc(bound);
    memset(&err, 0, sizeof err);
    st = ccs_surface_build(cm, sch, mem, bound, &surf, &err);
    CHECK_MSG(st == ccs_status_ok, "%s %s: build: %s (%s)", mesh_name, lc->name,
              ccs_status_string(st), err.message);
    if (st != ccs_status_ok) {
        free(mem);
        return;
    }
    CHECK(ccs_surface_bytes(surf) <= bound);
    CHECK_MSG(ccs_surface_isolation_level(surf) == iso, "%s: isolation level %d, oracle %d",
              mesh_name, ccs_surface_isolation_level(surf), iso);
    CHECK_MSG(ccs_surface_ptex_face_count(surf) == base->ptex_count,
              "%s: %d ptex faces, oracle %d", mesh_name, ccs_surface_ptex_face_count(surf),
              base->ptex_count);
    for (f = 0; f < base->nf; ++f) {
        int first = base->fptex[f], k, sz = base->fofs[f + 1] - base->fofs[f];
        CHECK(ccs_surface_ptex_first(surf, f) == first);
        for (k = 0; k < (sz == 4 ? 1 : sz); ++k)
            CHECK(ccs_surface_ptex_base_face(surf, first + k) == f);
    }

    req = (ccs_sample *)malloc(sizeof *req * (size_t)ns);
    P = (double *)malloc(sizeof(double) * 3 * (size_t)ns);
    Su = (double *)malloc(sizeof(double) * 3 * (size_t)ns);
    Sv = (double *)malloc(sizeof(double) * 3 * (size_t)ns);
    Suu = (double *)malloc(sizeof(double) * 3 * (size_t)ns);
    Suv = (double *)malloc(sizeof(double) * 3 * (size_t)ns);
    Svv = (double *)malloc(sizeof(double) * 3 * (size_t)ns);
    N = (double *)malloc(sizeof(double) * 3 * (size_t)ns);
    flags = (unsigned char *)malloc((size_t)ns);
    for (i = 0; i < ns; ++i) req[i] = smp[i].s;
    out.P = P;
    out.Su = Su;
    out.Sv = Sv;
    out.Suu = Suu;
    out.Suv = Suv;
    out.Svv = Svv;
    out.N = N;
    out.flags = flags;
    st = ccs_surface_evaluate(surf, req, (size_t)ns, &out, &err);
    CHECK_MSG(CCS_SUCCEEDED(st), "%s %s: evaluate: %s (sample %lld: %s)", mesh_name,
              lc->name, ccs_status_string(st), err.sample, err.message);
    if (CCS_SUCCEEDED(st)) {
        for (i = 0; i < ns; ++i) {
            const sample_ref *s = &smp[i];
            int is_ev = s->corner == 2;
            double ep = vdiff(P + 3 * i, s->ref) / size;
            CHECK_MSG(fabs(vnorm(N + 3 * i) - 1.0) < 1e-12, "%s %s: |N| = %.17g at sample %d",
                      mesh_name, lc->name, vnorm(N + 3 * i), i);
            if (is_ev != ((flags[i] & CCS_FLAG_CORNER) != 0)) {
                if (flag_fails++ < 5)
                    fprintf(stderr, "  %s %s: ptex %d (%g,%g): flag %u, expected %s\n",
                            mesh_name, lc->name, s->s.face, s->s.u, s->s.v, flags[i],
                            is_ev ? "corner" : "none");
            }
            if (s->corner) {
                if (ep > e_corner) e_corner = ep;
                if (ep > TOL) {
                    if (fails++ < 10)
                        fprintf(stderr,
                                "  %s %s: corner ptex %d (%g,%g) valence-%s: P (%.15g %.15g "
                                "%.15g), limit point (%.15g %.15g %.15g)\n",
                                mesh_name, lc->name, s->s.face, s->s.u, s->s.v,
                                is_ev ? "EV" : "4", P[3 * i], P[3 * i + 1], P[3 * i + 2],
                                s->ref[0], s->ref[1], s->ref[2]);
                }
                if (is_ev) {
                    int k, zero = 1;
                    for (k = 0; k < 3; ++k)
                        if (Su[3 * i + k] != 0 || Sv[3 * i + k] != 0 || Suu[3 * i + k] != 0 ||
                            Suv[3 * i + k] != 0 || Svv[3 * i + k] != 0)
                            zero = 0;
                    CHECK_MSG(zero, "%s %s: derivatives not 0 at EV corner ptex %d (%g,%g)",
                              mesh_name, lc->name, s->s.face, s->s.u, s->s.v);
                }
                continue;
            }
            {
                double ed = vdiff(Su + 3 * i, s->ref + 3) / size;
                double ed_v = vdiff(Sv + 3 * i, s->ref + 6) / size;
                double sc2 = size * ldexp(1.0, 2 * s->level);
                double e2 = vdiff(Suu + 3 * i, s->ref + 9) / sc2;
                double e2b = vdiff(Suv + 3 * i, s->ref + 12) / sc2;
                double e2c = vdiff(Svv + 3 * i, s->ref + 15) / sc2;
                double cr[3], cn, en;
                const double *a = s->ref + 3, *b = s->ref + 6;
                if (ed_v > ed) ed = ed_v;
                if (e2b > e2) e2 = e2b;
                if (e2c > e2) e2 = e2c;
                if (ep > e_p) e_p = ep;
                if (ed > e_d) e_d = ed;
                if (e2 > e_d2) e_d2 = e2;
                /* unit normal from the oracle's Su x Sv; tolerance from the
                 * derivative tolerance through the cross product */
                cr[0] = a[1] * b[2] - a[2] * b[1];
                cr[1] = a[2] * b[0] - a[0] * b[2];
                cr[2] = a[0] * b[1] - a[1] * b[0];
                cn = vnorm(cr);
                if (cn > 0) {
                    double nn[3] = {cr[0] / cn, cr[1] / cn, cr[2] / cn};
                    double tol_n = 4 * TOL * size * (vnorm(a) + vnorm(b)) / cn;
                    en = vdiff(N + 3 * i, nn);
                    if (en / (tol_n / TOL) > e_n) e_n = en / (tol_n / TOL);
                    if (en > tol_n && fails++ < 10)
                        fprintf(stderr, "  %s %s: ptex %d (%.17g,%.17g): N off by %.3g (tol %.3g)\n",
                                mesh_name, lc->name, s->s.face, s->s.u, s->s.v, en, tol_n);
                }
                if (ep > TOL || ed > TOL || e2 > TOL) {
                    if (fails++ < 10)
                        fprintf(stderr,
                                "  %s %s: ptex %d (u,v)=(%.17g,%.17g): P (%.15g %.15g %.15g) "
                                "oracle (%.15g %.15g %.15g); Su (%.15g %.15g %.15g) oracle "
                                "(%.15g %.15g %.15g); Sv (%.15g %.15g %.15g) oracle (%.15g "
                                "%.15g %.15g); rel err P %.2e D %.2e D2 %.2e\n",
                                mesh_name, lc->name, s->s.face, s->s.u, s->s.v, P[3 * i],
                                P[3 * i + 1], P[3 * i + 2], s->ref[0], s->ref[1], s->ref[2],
                                Su[3 * i], Su[3 * i + 1], Su[3 * i + 2], s->ref[3], s->ref[4],
                                s->ref[5], Sv[3 * i], Sv[3 * i + 1], Sv[3 * i + 2], s->ref[6],
                                s->ref[7], s->ref[8], ep, ed, e2);
                }
            }
        }
    }
    /* Curvature (ccs_surface_curvature) against the oracle's derivatives at
     * the non-corner samples. Its conditioning is worse than that of the
     * derivatives (division by EG - F^2), so the tolerance is 1e-8 relative
     * to the value plus the mesh's own scale (1/size, 1/size^2): loose
     * enough for rounding, far too tight for any formula or sign error. */
    {
        double *K = (double *)malloc(sizeof(double) * (size_t)ns);
        double *H = (double *)malloc(sizeof(double) * (size_t)ns);
        double e_k = 0, e_h = 0;
        int cf = 0;
        st = ccs_surface_curvature(surf, req, (size_t)ns, K, H, &err);
        CHECK_MSG(CCS_SUCCEEDED(st), "%s %s: curvature: %s", mesh_name, lc->name,
                  ccs_status_string(st));
        for (i = 0; CCS_SUCCEEDED(st) && i < ns; ++i) {
            double ko, ho, dk, dh;
            if (smp[i].corner == 2) {
                CHECK_MSG(K[i] != K[i] && H[i] != H[i],
                          "%s %s: curvature at EV corner not NaN", mesh_name, lc->name);
                continue;
            }
            if (smp[i].corner || !oracle_curvature(smp[i].ref, &ko, &ho)) continue;
            dk = fabs(K[i] - ko) / (fabs(ko) + 1.0 / (size * size));
            dh = fabs(H[i] - ho) / (fabs(ho) + 1.0 / size);
            if (dk > e_k) e_k = dk;
            if (dh > e_h) e_h = dh;
            if ((dk > 1e-8 || dh > 1e-8) && cf++ < 5)
                fprintf(stderr, "  %s %s: ptex %d (%.17g,%.17g): K %.15g oracle %.15g, H %.15g "
                        "oracle %.15g\n", mesh_name, lc->name, smp[i].s.face, smp[i].s.u,
                        smp[i].s.v, K[i], ko, H[i], ho);
        }
        CHECK_MSG(cf == 0, "%s %s: %d curvature sample(s) beyond tolerance", mesh_name,
                  lc->name, cf);
        printf("%-22s %-16s curvature: max rel err K %.2e  H %.2e%s\n", mesh_name, lc->name,
               e_k, e_h, cf ? "  FAIL" : "");
        free(K);
        free(H);
    }
    CHECK_MSG(fails == 0, "%s %s: %d sample(s) beyond tolerance", mesh_name, lc->name, fails);
    CHECK_MSG(flag_fails == 0, "%s %s: %d wrong corner flag(s)", mesh_name, lc->name,
              flag_fails);
    printf("%-22s %-16s iso=%d samples=%-5d max rel err: P %.2e  Su/Sv %.2e  2nd %.2e  "
           "N %.2e  corners %.2e%s\n",
           mesh_name, lc->name, iso, ns, e_p, e_d, e_d2, e_n, e_corner,
           fails || flag_fails ? "  FAIL" : "");
    free(req);
    free(P);
    free(Su);
    free(Sv);
    free(Suu);
    free(Suv);
    free(Svv);
    free(N);
    free(flags);
    free(mem);
}

/* A closed n-gonal prism (two n-gons, n quads), slightly perturbed: the
 * shared meshes' only closed pentagon mesh (catmark_gregory_test8) has a
 * valence-2 vertex, which the scheme (n >= 3) does not cover. */
static void make_prism(int n, tu_rng *rng, int *nv, double **pos, int *nf, int **sizes,
                       int **verts)
{
    int i, f = 0, o = 0;
    *nv = 2 * n;
    *nf = n + 2;
    *pos = (double *)malloc(sizeof(double) * 6 * (size_t)n);
    *sizes = (int *)malloc(sizeof(int) * (size_t)(n + 2));
    *verts = (int *)malloc(sizeof(int) * (size_t)(6 * n));
    for (i = 0; i < n; ++i) {
        double a = 2 * 3.14159265358979323846 * i / n;
        (*pos)[3 * i] = cos(a) + tu_range(rng, -0.1, 0.1);
        (*pos)[3 * i + 1] = sin(a) + tu_range(rng, -0.1, 0.1);
        (*pos)[3 * i + 2] = 0.6 + tu_range(rng, -0.1, 0.1);
        (*pos)[3 * (n + i)] = cos(a) + tu_range(rng, -0.1, 0.1);
        (*pos)[3 * (n + i) + 1] = sin(a) + tu_range(rng, -0.1, 0.1);
        (*pos)[3 * (n + i) + 2] = -0.6 + tu_range(rng, -0.1, 0.1);
    }
    (*sizes)[f++] = n; /* top, CCW seen from +z */
    for (i = 0; i < n; ++i) (*verts)[o++] = i;
    (*sizes)[f++] = n; /* bottom, CCW seen from -z */
    for (i = 0; i < n; ++i) (*verts)[o++] = n + (n - i) % n;
    for (i = 0; i < n; ++i) {
        (*sizes)[f++] = 4;
        (*verts)[o++] = n + i;
        (*verts)[o++] = n + (i + 1) % n;
        (*verts)[o++] = (i + 1) % n;
        (*verts)[o++] = i;
    }
}

/* catmark_gregory_test8 has a valence-2 vertex: the build must reject it
 * with invalid_valence and name the vertex (header: on failure err says
 * which element and why). */
static int check_rejected_valence2(const char *name, const ccs_mesh *cm, const bf_mesh *base)
{
    int v, bad = -1;
    size_t bound = 0;
    void *mem;
    ccs_surface *surf = NULL;
    ccs_error err;
    ccs_status st;
    for (v = 0; v < base->nv; ++v)
        if (base->vhe[v] >= 0 && base->valence[v] < 3) bad = v;
    if (bad < 0) return 0;
    CHECK(ccs_surface_memory_bound(cm, NULL, &bound) == ccs_status_ok);
    mem = malloc(bound ? bound : 1);
    memset(&err, 0, sizeof err);
    st = ccs_surface_build(cm, NULL, mem, bound, &surf, &err);
    CHECK_MSG(st == ccs_status_invalid_valence, "%s: vertex %d has valence %d, build says %s",
              name, bad, base->valence[bad], ccs_status_string(st));
    CHECK_MSG(err.status == st && err.vertex >= 0 && base->valence[err.vertex] < 3,
              "%s: rejected (%s) but ccs_error does not name the valence-%d vertex: "
              "status %s, vertex %d, message '%s'",
              name, ccs_status_string(st), base->valence[bad], ccs_status_string(err.status),
              err.vertex, err.message);
    printf("%-22s vertex %d has valence %d: build answers %s (err: vertex %d, '%s')\n", name,
           bad, base->valence[bad], ccs_status_string(st), err.vertex, err.message);
    free(mem);
    return 1;
}

/* rules: bit 0 plain CC, 1 paper default, 2 paper 0.5, 3 tuned */
static void run_mesh(const char *name, int nv, double *pos, int nf, int *sizes, int *verts,
                     unsigned rules)
{
    char err[256];
    int iso = -1, k, i, c;
    double lo[3], hi[3], size, deltas[BF_MAX_VALENCE + 1];
    bf_mesh base, lvl0;
    ccs_mesh cm = {0};
    tu_rng rng;
    enum { CAP = 60000 };
    sample_ref *smp;
    /* oracle configuration -> library schemes that must match it */
    static const lib_case cc_cases[] = {{"cc", 0, {ccs_rule_catmull_clark, 0.0}}};
    static const lib_case def_cases[] = {{"paper default", 0, {ccs_rule_paper, CCS_DELTA_DEFAULT}},
                                         {"NULL (default)", 1, {ccs_rule_paper, 0}}};
    static const lib_case half_cases[] = {{"paper d=0.5", 0, {ccs_rule_paper, 0.5}}};
    static const lib_case tuned_cases[] = {{"tuned", 0, {ccs_rule_tuned, 0.0}}};
    static bf_tuned tab[BF_MAX_VALENCE + 1];
    bf_tuned_table(tab);

    if (bf_mesh_build(&base, nv, pos, nf, sizes, verts, err, sizeof err)) {
        CHECK_MSG(0, "%s: %s", name, err);
        return;
    }
    for (i = 0; i < 3; ++i) lo[i] = hi[i] = pos[i];
    for (i = 0; i < nv; ++i)
        for (c = 0; c < 3; ++c) {
            if (pos[3 * i + c] < lo[c]) lo[c] = pos[3 * i + c];
            if (pos[3 * i + c] > hi[c]) hi[c] = pos[3 * i + c];
        }
    size = vdiff(lo, hi);
    memset(&cm, 0, sizeof cm);
    cm.vertex_count = nv;
    cm.positions = pos;
    cm.face_count = nf;
    cm.face_sizes = sizes;
    cm.face_vertices = verts;
    if (check_rejected_valence2(name, &cm, &base)) {
        bf_mesh_free(&base);
        return;
    }

    /* isolated net, then as many levels as fit */
    if (bf_subdivide(&base, NULL, 0, &lvl0, &iso)) {
        CHECK_MSG(0, "%s: isolation failed", name);
        return;
    }
    k = 3;
    while (k < 7 && lvl0.nf * pow(4.0, k + 1) <= MAX_FACES) ++k;
    bf_mesh_free(&lvl0);

    smp = (sample_ref *)malloc(sizeof *smp * CAP);
    for (c = 0; c < 4; ++c) {
        bf_mesh ref;
        const lib_case *cases = c == 0 ? cc_cases : c == 1 ? def_cases : c == 2 ? half_cases
                                                                        : tuned_cases;
        int ncases = c == 1 ? 2 : 1, paper = c != 0, tuned = c == 3, ns, rc;
        if (!(rules & (1u << c))) continue;
        if (c == 1)
            for (i = 0; i <= BF_MAX_VALENCE; ++i)
                deltas[i] = i >= 3 ? ccs_default_delta(i) : 1.0;
        else
            for (i = 0; i <= BF_MAX_VALENCE; ++i) deltas[i] = 0.5;
        rc = tuned ? bf_subdivide_tuned(&base, tab, k, &ref, &iso)
                   : bf_subdivide(&base, paper ? deltas : NULL, k, &ref, &iso);
        if (rc) {
            CHECK_MSG(0, "%s: refinement failed", name);
            continue;
        }
        rng.s = 0x5DEECE66DULL + (uint64_t)c * 7919u + (uint64_t)nf;
        ns = collect_samples(&ref, paper, tuned ? tab : NULL, &rng, smp, CAP - 2000);
        ns += input_corner_samples(sizes, verts, nf, &ref, tuned ? tab : NULL, smp + ns,
                                   CAP - ns);
        printf("%-22s oracle: iso %d + %d levels, %d faces\n", name, iso, k, ref.nf);
        for (i = 0; i < ncases; ++i) run_library(name, &cases[i], &cm, &base, iso, smp, ns, size);
        bf_mesh_free(&ref);
    }
    free(smp);
    bf_mesh_free(&base);
}

int main(void)
{
    static const char *meshes[] = {"catmark_cube",         "catmark_toroidal_tet",
                                   "catmark_pyramid",      "catmark_gregory_test8",
                                   "catmark_smoothtris0",  "catmark_righthanded",
                                   "catmark_torus"};
    int i, n;
    for (i = 0; i < (int)(sizeof meshes / sizeof meshes[0]); ++i) {
        char path[512], err[256];
        int nv, nf, *sizes, *verts;
        double *pos;
        snprintf(path, sizeof path, "%s/meshes/%s.obj", CCS_DATA_DIR, meshes[i]);
        if (bf_obj_load(path, &nv, &pos, &nf, &sizes, &verts, err, sizeof err)) {
            CHECK_MSG(0, "%s: %s", path, err);
            continue;
        }
        run_mesh(meshes[i], nv, pos, nf, sizes, verts, 15u);
        free(pos);
        free(sizes);
        free(verts);
    }
    for (n = 5; n <= 6; ++n) {
        char name[32];
        int nv, nf, *sizes, *verts;
        double *pos;
        tu_rng rng;
        rng.s = 4242u + (uint64_t)n;
        make_prism(n, &rng, &nv, &pos, &nf, &sizes, &verts);
        snprintf(name, sizeof name, "prism n=%d", n);
        run_mesh(name, nv, pos, nf, sizes, verts, 15u);
        free(pos);
        free(sizes);
        free(verts);
    }
    /* The tuned rule at the higher valences: the patch test's cages (a
     * pole of valence n, 2n valence-3 seam vertices, the other pole). */
    {
        static const int cn[] = {8, 12, 16, 24, 32};
        for (i = 0; i < (int)(sizeof cn / sizeof cn[0]); ++i) {
            char name[32];
            cage cg;
            tu_rng rng;
            rng.s = 31337u + (uint64_t)cn[i];
            build_cage(&cg, cn[i], &rng);
            snprintf(name, sizeof name, "cage n=%d", cn[i]);
            run_mesh(name, cg.nv, cg.pos, cg.nf, cg.sizes, cg.verts, 8u);
            free_cage(&cg);
        }
    }
    return TEST_RESULT();
}
