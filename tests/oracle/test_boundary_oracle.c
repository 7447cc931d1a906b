/* Open meshes (issue 3): ccs_surface_build / ccs_surface_evaluate against
 * the boundary oracle bf_boundary.c (written from the rules, not from lib/;
 * validated against OpenSubdiv by test_osd_bf_boundary and by its own
 * self-check).
 *
 * Meshes: the synthetic set of bnd_meshes.h (k-sector fans around a
 * boundary vertex for k = 1..6, with and without a corner tag; disks around
 * interior EVs whose rings touch the boundary; an interior corner; grids
 * with holes; an L shape; a quad strip; a single quad; a cube without its
 * top; non-quads on the boundary) and the open / corner-tagged manifold
 * meshes of tests/data/meshes without crease, hole or edit tags. Both
 * boundary modes; rules plain CC, paper at delta*(n), paper at 0.5, tuned.
 *
 * Per (mesh, mode, rule) the oracle applies exactly
 * L = ccs_surface_isolation_level() plain steps, then the rule (modified on
 * the steps producing level >= 2), and the library is sampled at
 *   - random points of exact faces of the oracle's level L + k, stratified
 *     by patch type (the classes of the corners of the isolated-net face);
 *   - points near irregular vertices, max(s,t) in [2^-j, 2^(1-j)) for
 *     j = 1..8 in the corner's frame, evaluated by the oracle with local
 *     refinement, and exactly at the vertices (closed-form limit point;
 *     CCS_FLAG_CORNER and zero derivatives expected there);
 *   - every ptex corner that names an input vertex;
 *   - along every input boundary edge (u = j/8): the library's limit must
 *     be the cubic B-spline of the boundary polygon (corners interpolated
 *     through the phantom 2C - N) to 1e-12 of the diagonal, tangents to
 *     1e-11, and at corner vertices P = V to 4 ulps of the coordinates
 *     (the count of bitwise-exact corners is printed).
 * Tolerances (relative to the bounding-box diagonal `size`):
 *   P  1e-11;
 *   Su, Sv  1e-11 x max(size, |D_oracle|): near an irregular vertex the
 *     parametric derivatives scale like (2 lambda)^m, and any evaluator
 *     keeps relative, not absolute, precision there;
 *   Suu, Suv, Svv  1e-11 x max(size 4^L, |D2_oracle|), L the ptex level of
 *     the oracle's face (the chain-rule factor of any evaluator);
 *   N  from the derivative tolerance through the cross product.
 * Invalid open meshes of tests/data/meshes must be rejected with the named
 * status that the oracle's own validation finds. */
#include "ccsmooth.h"
#include "testutil.h"
#include "bruteforce.h"
#include "bf_boundary.h"
#include "bnd_meshes.h"

#include <float.h>
#include <limits.h>
#include <string.h>
#include <time.h>

#define TOL 1e-11
#define MAX_NEAR_VERTS 6

static double vdiff(const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return sqrt(dx * dx + dy * dy + dz * dz);
}

static double vnorm(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* ---------------------------------------------------------------------- */
/* patch types */

enum {
    PT_INT_REG, PT_BND_REG, PT_CORNER_REG, PT_BND_EV1, PT_BND_EV3, PT_BND_EV4, PT_BND_EV5,
    PT_CORNER_EV2, PT_CORNER_EV3, PT_INT_EV_NEAR_BND, PT_INT_EV, PT_INT_CORNER, PT_COUNT
};
static const char *pt_names[PT_COUNT] = {
    "interior regular", "boundary regular", "corner regular (1 face)",
    "boundary EV 1 face", "boundary EV 3 faces", "boundary EV 4 faces",
    "boundary EV 5+ faces", "corner 2 faces", "corner 3+ faces",
    "interior EV near boundary", "interior EV", "interior corner"};

typedef struct type_stats {
    int n, n_near, n_at, fails, n_side, bad_side;
    double p, d, d2, p_near, d_near, nangle;
} type_stats;

static type_stats g_types[PT_COUNT];

/* type of isolated-net face f from its corners; near_bnd[v]: within two
 * edges of the boundary */
static int face_type(const bb_mesh *m, int f, const unsigned char *near_bnd)
{
    int h, best = PT_INT_REG;
    for (h = m->fofs[f]; h < m->fofs[f + 1]; ++h) {
        int v = m->hvert[h], cls = bb_vertex_class(m, v), n = m->nfaces[v], t = PT_INT_REG;
        switch (cls) {
        case BB_C_INT_CORNER: t = PT_INT_CORNER; break;
        case BB_C_CORNER_EV: t = n == 2 ? PT_CORNER_EV2 : PT_CORNER_EV3; break;
        case BB_C_BND_EV: t = n == 1 ? PT_BND_EV1 : n == 3 ? PT_BND_EV3 : n == 4 ? PT_BND_EV4 : PT_BND_EV5; break;
        case BB_C_INT_EV: t = near_bnd[v] ? PT_INT_EV_NEAR_BND : PT_INT_EV; break;
        case BB_C_CORNER_REGULAR: t = PT_CORNER_REG; break;
        case BB_C_BND_REGULAR: t = PT_BND_REG; break;
        default: break;
        }
        /* irregular types first, then corner > boundary > interior */
        if (t >= PT_BND_EV1) {
            if (best < PT_BND_EV1 || t > best) best = t;
        } else if (best < PT_BND_EV1 && t > best)
            best = t;
    }
    return best;
}

static void near_boundary(const bb_mesh *m, unsigned char *out)
{
    int v, h, pass;
    for (v = 0; v < m->nv; ++v) out[v] = m->vtype[v] == BB_V_BOUNDARY;
    for (pass = 0; pass < 2; ++pass) {
        unsigned char *cp = (unsigned char *)malloc((size_t)m->nv);
        memcpy(cp, out, (size_t)m->nv);
        for (h = 0; h < m->nh; ++h) {
            int f = m->hface[h], a = m->hvert[h];
            int b = m->hvert[h + 1 < m->fofs[f + 1] ? h + 1 : m->fofs[f]];
            if (cp[a]) out[b] = 1;
            if (cp[b]) out[a] = 1;
        }
        free(cp);
    }
}

/* ---------------------------------------------------------------------- */

typedef struct sample {
    ccs_sample s;
    double ref[18];
    int at_vertex;   /* oracle: irregular vertex */
    int near;        /* sample near an irregular vertex (local refinement) */
    int level;       /* ptex level of the oracle's face */
    int type;
    int kind;        /* 0 random, 1 near vertex, 2 at vertex, 3 input corner */
    double nnear[3]; /* at a vertex: the oracle's unit normal at 2^-12 from
                        it, on the diagonal of the face (0 when unknown) */
} sample;

typedef struct sample_set {
    sample *s;
    int n, cap;
} sample_set;

static sample *push(sample_set *ss)
{
    if (ss->n == ss->cap) {
        ss->cap = ss->cap ? 2 * ss->cap : 1024;
        ss->s = (sample *)realloc(ss->s, sizeof(sample) * (size_t)ss->cap);
    }
    memset(&ss->s[ss->n], 0, sizeof(sample));
    return &ss->s[ss->n++];
}

static int type_at(const bb_mesh *lv0, const unsigned char *nb, int p, double u, double v)
{
    int faces[4];
    int n = bb_find_faces(lv0, p, u, v, faces, 4), i, t = -1;
    for (i = 0; i < n; ++i) {
        int ti = face_type(lv0, faces[i], nb);
        if (ti > t) t = ti;
    }
    return t < 0 ? PT_INT_REG : t;
}

/* oracle evaluation from the isolated net into a sample */
static int oracle_sample(const bb_mesh *lv0, const bb_rule *r, const unsigned char *nb,
                         int p, double u, double v, int kind, sample_set *ss)
{
    bb_result res;
    sample *s;
    if (!bb_eval(lv0, r, 0, p, u, v, 18, &res)) return 0;
    s = push(ss);
    s->s.face = p;
    s->s.u = u;
    s->s.v = v;
    memcpy(s->ref, res.out, sizeof res.out);
    s->at_vertex = res.at_vertex;
    s->near = kind == 1 || kind == 2;
    s->level = res.ptex_level;
    s->type = type_at(lv0, nb, p, u, v);
    s->kind = kind;
    return 1;
}

static void collect(const bb_mesh *m0, const bb_mesh *lv0, const bb_mesh *lvk, int k,
                    const bb_rule *r, tu_rng *rng, sample_set *ss)
{
    int paper_like = r->kind != BB_RULE_CC, f, v, i, t;
    unsigned char *nb = (unsigned char *)malloc((size_t)lv0->nv);
    int *bucket[PT_COUNT], nbk[PT_COUNT];
    int chosen[MAX_NEAR_VERTS], nch = 0;
    near_boundary(lv0, nb);
    /* 1. random points of exact faces of level L + k, by patch type */
    for (t = 0; t < PT_COUNT; ++t) {
        bucket[t] = (int *)malloc(sizeof(int) * (size_t)lvk->nf);
        nbk[t] = 0;
    }
    for (f = 0; f < lvk->nf; ++f) {
        double ctr[18], u, w;
        if (!bb_eval_face(lvk, f, paper_like, 0.5, 0.5, ctr, &u, &w)) continue;
        t = type_at(lv0, nb, lvk->fptex[f], u, w);
        bucket[t][nbk[t]++] = f;
    }
    for (t = 0; t < PT_COUNT; ++t) {
        for (i = 0; i < 16 && nbk[t] > 0; ++i) {
            sample *s;
            double u, w, a = tu_uniform(rng), b = tu_uniform(rng);
            f = bucket[t][tu_next(rng) % (uint64_t)nbk[t]];
            if (i % 4 == 1) a = 0.0; /* on face edges too */
            if (i % 4 == 2) b = 1.0;
            s = push(ss);
            bb_eval_face(lvk, f, paper_like, a, b, s->ref, &u, &w);
            s->s.face = lvk->fptex[f];
            s->s.u = u < 0 ? 0 : (u > 1 ? 1 : u);
            s->s.v = w < 0 ? 0 : (w > 1 ? 1 : w);
            s->level = lvk->level - lv0->level + 0;
            {
                const int *c = lvk->fuv + 8 * f;
                int size = abs(c[2] - c[0]) + abs(c[3] - c[1]), L = 0;
                while (L < BF_UV_BITS && (BF_UV_ONE >> L) > size) ++L;
                s->level = L;
            }
            s->type = t;
            s->kind = 0;
        }
        free(bucket[t]);
    }
    (void)k;
    /* 2. irregular vertices of the isolated net: one of each (class, faces)
     * first, then others */
    {
        int pass;
        for (pass = 0; pass < 2 && nch < MAX_NEAR_VERTS; ++pass)
            for (v = 0; v < lv0->nv && nch < MAX_NEAR_VERTS; ++v) {
                int cls = bb_vertex_class(lv0, v), j, dup = 0;
                if (cls == BB_C_UNUSED || bb_class_regular(cls)) continue;
                for (j = 0; j < nch; ++j) {
                    if (chosen[j] == v) dup = 2;
                    else if (bb_vertex_class(lv0, chosen[j]) == cls &&
                             lv0->nfaces[chosen[j]] == lv0->nfaces[v] &&
                             nb[chosen[j]] == nb[v])
                        dup = dup ? dup : 1;
                }
                if (dup == 2 || (pass == 0 && dup)) continue;
                chosen[nch++] = v;
            }
    }
    for (i = 0; i < nch; ++i) {
        int ptex[64], nc, c, j;
        double uv[128], un[128], up[128];
        v = chosen[i];
        nc = bb_vertex_corners(lv0, v, ptex, uv, un, up, 64);
        for (c = 0; c < nc; ++c) {
            /* at the vertex through every face, with the oracle's normal
             * close by on the face's diagonal */
            if (oracle_sample(lv0, r, nb, ptex[c], uv[2 * c], uv[2 * c + 1], 2, ss) &&
                ss->s[ss->n - 1].at_vertex) {
                double e = ldexp(1.0, -12), cr[3], cn;
                double pu = uv[2 * c] + e * (un[2 * c] - uv[2 * c]) + e * (up[2 * c] - uv[2 * c]);
                double pv = uv[2 * c + 1] + e * (un[2 * c + 1] - uv[2 * c + 1]) + e * (up[2 * c + 1] - uv[2 * c + 1]);
                bb_result nr;
                if (bb_eval(lv0, r, 0, ptex[c], pu, pv, 20, &nr)) {
                    cross3(nr.out + 3, nr.out + 6, cr);
                    cn = vnorm(cr);
                    if (cn > 0)
                        for (j = 0; j < 3; ++j) ss->s[ss->n - 1].nnear[j] = cr[j] / cn;
                }
            }
            if (c >= 3) continue;
            for (j = 1; j <= 8; ++j) {
                double m = ldexp(1.0, -j) * (1.0 + tu_uniform(rng)) * 0.999, a, b, pu, pv;
                if (tu_next(rng) & 1) {
                    a = m;
                    b = m * tu_uniform(rng);
                } else {
                    b = m;
                    a = m * tu_uniform(rng);
                }
                pu = uv[2 * c] + a * (un[2 * c] - uv[2 * c]) + b * (up[2 * c] - uv[2 * c]);
                pv = uv[2 * c + 1] + a * (un[2 * c + 1] - uv[2 * c + 1]) + b * (up[2 * c + 1] - uv[2 * c + 1]);
                if (!oracle_sample(lv0, r, nb, ptex[c], pu, pv, 1, ss))
                    CHECK_MSG(0, "oracle cannot evaluate near vertex %d (ptex %d (%g,%g))", v,
                              ptex[c], pu, pv);
            }
        }
    }
    /* 3. ptex corners naming input vertices */
    {
        static const double cu[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        int p = 0;
        for (f = 0; f < m0->nf; ++f) {
            int n = m0->fofs[f + 1] - m0->fofs[f], c;
            for (c = 0; c < (n == 4 ? 4 : n); ++c)
                if (!oracle_sample(lv0, r, nb, n == 4 ? p : p + c, n == 4 ? cu[c][0] : 0.0,
                                   n == 4 ? cu[c][1] : 0.0, 3, ss))
                    CHECK_MSG(0, "oracle cannot evaluate input corner of face %d", f);
            p += n == 4 ? 1 : n;
        }
    }
    free(nb);
}

/* ---------------------------------------------------------------------- */

typedef struct mesh_in {
    char name[64];
    int nv, nf, *sizes, *verts, ncorners, *corners;
    double *pos;
} mesh_in;

static const char *rule_label(int rule)
{
    static const char *n[4] = {"cc", "paper default", "paper d=0.5", "tuned"};
    return n[rule];
}

/* --swap-modes: the library gets the other boundary mode (a demonstration
 * that the test sees the difference; it must then fail) */
static int g_swap = 0;

static ccs_surface *build_lib(const mesh_in *mi, int mode, const ccs_scheme *sch, void **mem,
                              ccs_status *st_out, ccs_error *err)
{
    ccs_mesh cm;
    size_t bound = 0;
    ccs_surface *surf = NULL;
    ccs_status st;
    memset(&cm, 0, sizeof cm);
    cm.vertex_count = mi->nv;
    cm.positions = mi->pos;
    cm.face_count = mi->nf;
    cm.face_sizes = mi->sizes;
    cm.face_vertices = mi->verts;
    cm.boundary = (mode == BB_EDGE_ONLY) != g_swap ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner;
    cm.corner_count = mi->ncorners;
    cm.corner_vertices = mi->corners;
    memset(err, 0, sizeof *err);
    *mem = NULL;
    st = ccs_surface_memory_bound(&cm, sch, &bound);
    if (st != ccs_status_ok) {
        *st_out = st;
        return NULL;
    }
    *mem = malloc(bound ? bound : 8);
    st = ccs_surface_build(&cm, sch, *mem, bound, &surf, err);
    *st_out = st;
    if (st != ccs_status_ok) {
        free(*mem);
        *mem = NULL;
        return NULL;
    }
    return surf;
}

static double bbox(const mesh_in *mi)
{
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    int i, c, total = 0;
    for (i = 0; i < mi->nf; ++i) total += mi->sizes[i];
    for (i = 0; i < total; ++i)
        for (c = 0; c < 3; ++c) {
            double x = mi->pos[3 * mi->verts[i] + c];
            if (x < lo[c]) lo[c] = x;
            if (x > hi[c]) hi[c] = x;
        }
    return vdiff(lo, hi);
}

static int g_corner_count = 0, g_corner_exact = 0;

/* boundary curves and corners against the boundary polygon */
static void check_boundary_curves(const mesh_in *mi, const bb_mesh *m0, ccs_surface *surf,
                                  int mode, const char *rl, double size, double *wp, double *wd,
                                  double *wc)
{
    int h, j, k, n = 0, bad = 0;
    ccs_sample smp[9];
    double P[27], Su[27], Sv[27];
    unsigned char fl[9];
    ccs_outputs out;
    ccs_error err;
    memset(&out, 0, sizeof out);
    out.P = P;
    out.Su = Su;
    out.Sv = Sv;
    out.flags = fl;
    *wp = *wd = *wc = 0;
    for (h = 0; h < m0->nh; ++h) {
        int v, w, a, b, pv, nw, f = m0->hface[h], fk = h - m0->fofs[f];
        int fs = m0->fofs[f + 1] - m0->fofs[f];
        double pm[3], p2[3], duv[9][2];
        if (m0->htwin[h] != BB_OPEN) continue;
        v = m0->hvert[h];
        w = m0->hvert[fk + 1 < fs ? h + 1 : m0->fofs[f]];
        bb_boundary_neighbours(m0, v, &a, &b);
        pv = b;
        bb_boundary_neighbours(m0, w, &a, &b);
        nw = a;
        for (k = 0; k < 3; ++k) {
            pm[k] = bb_is_corner(m0, v) ? 2 * m0->pos[3 * v + k] - m0->pos[3 * w + k] : m0->pos[3 * pv + k];
            p2[k] = bb_is_corner(m0, w) ? 2 * m0->pos[3 * w + k] - m0->pos[3 * v + k] : m0->pos[3 * nw + k];
        }
        for (j = 0; j <= 8; ++j) {
            double t = j / 8.0;
            static const double cu[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            if (fs == 4) {
                int k1 = (fk + 1) & 3;
                smp[j].face = m0->fptex[f];
                smp[j].u = cu[fk][0] + t * (cu[k1][0] - cu[fk][0]);
                smp[j].v = cu[fk][1] + t * (cu[k1][1] - cu[fk][1]);
                duv[j][0] = cu[k1][0] - cu[fk][0];
                duv[j][1] = cu[k1][1] - cu[fk][1];
            } else if (j <= 4) {
                smp[j].face = m0->fptex[f] + fk;
                smp[j].u = 2 * t;
                smp[j].v = 0;
                duv[j][0] = 2;
                duv[j][1] = 0;
            } else {
                smp[j].face = m0->fptex[f] + (fk + 1) % fs;
                smp[j].u = 0;
                smp[j].v = 2 * (1 - t);
                duv[j][0] = 0;
                duv[j][1] = -2;
            }
        }
        if (!CCS_SUCCEEDED(ccs_surface_evaluate(surf, smp, 9, &out, &err))) {
            CHECK_MSG(0, "%s: evaluate on boundary failed: %s", mi->name, err.message);
            return;
        }
        for (j = 0; j <= 8; ++j) {
            double t = j / 8.0, c[3], dc[3], s1 = 1 - t, dp[3], e;
            double n0 = s1 * s1 * s1 / 6, n1 = (3 * t * t * t - 6 * t * t + 4) / 6;
            double n2 = (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6, n3 = t * t * t / 6;
            double d0 = -s1 * s1 / 2, d1 = (3 * t * t - 4 * t) / 2, d2 = (-3 * t * t + 2 * t + 1) / 2,
                   d3 = t * t / 2;
            for (k = 0; k < 3; ++k) {
                c[k] = n0 * pm[k] + n1 * m0->pos[3 * v + k] + n2 * m0->pos[3 * w + k] + n3 * p2[k];
                dc[k] = d0 * pm[k] + d1 * m0->pos[3 * v + k] + d2 * m0->pos[3 * w + k] + d3 * p2[k];
                dp[k] = Su[3 * j + k] * duv[j][0] + Sv[3 * j + k] * duv[j][1];
            }
            e = vdiff(P + 3 * j, c) / size;
            ++n;
            if (e > *wp) *wp = e;
            if (e > 1e-12 && bad++ < 3)
                fprintf(stderr, "  %s %s %s: boundary edge %d-%d t=%g (ptex %d (%g,%g)): P (%.15g %.15g "
                        "%.15g), cubic B-spline of the boundary polygon (%.15g %.15g %.15g), rel %.2e\n",
                        mi->name, mode ? "edge-only" : "edge+corner", rl, v, w, t, smp[j].face,
                        smp[j].u, smp[j].v, P[3 * j], P[3 * j + 1], P[3 * j + 2], c[0], c[1], c[2], e);
            if (j > 0 && j < 8) {
                double ed = vdiff(dp, dc) / (size > vnorm(dc) ? size : vnorm(dc));
                if (ed > *wd) *wd = ed;
                if (ed > TOL && bad++ < 3)
                    fprintf(stderr, "  %s %s: boundary tangent edge %d-%d t=%g: (%.15g %.15g %.15g) vs "
                            "(%.15g %.15g %.15g)\n", mi->name, rl, v, w, t, dp[0], dp[1], dp[2],
                            dc[0], dc[1], dc[2]);
            }
            if ((j == 0 && bb_is_corner(m0, v)) || (j == 8 && bb_is_corner(m0, w))) {
                /* interpolated: P = V up to the rounding of a B-spline sum
                 * of phantom points, a few ulps of the coordinates */
                const double *V = m0->pos + 3 * (j == 0 ? v : w);
                double vmax = fabs(V[0]), ec = 0;
                for (k = 1; k < 3; ++k)
                    if (fabs(V[k]) > vmax) vmax = fabs(V[k]);
                for (k = 0; k < 3; ++k)
                    if (fabs(P[3 * j + k] - V[k]) / (DBL_EPSILON * (vmax > 0 ? vmax : 1)) > ec)
                        ec = fabs(P[3 * j + k] - V[k]) / (DBL_EPSILON * (vmax > 0 ? vmax : 1));
                ++g_corner_count;
                if (ec == 0) ++g_corner_exact;
                if (ec > *wc) *wc = ec;
                if (ec > 4 && bad++ < 3)
                    fprintf(stderr, "  %s %s: corner vertex %d not interpolated: P (%.17g %.17g %.17g) "
                            "V (%.17g %.17g %.17g), %.1f ulp\n", mi->name, rl, j == 0 ? v : w, P[3 * j],
                            P[3 * j + 1], P[3 * j + 2], V[0], V[1], V[2], ec);
            }
        }
    }
    CHECK_MSG(bad == 0, "%s %s %s: boundary curve / corner mismatches", mi->name,
              mode ? "edge-only" : "edge+corner", rl);
    (void)n;
}

static int g_configs = 0, g_failed_configs = 0;
static double g_curve_p = 0, g_curve_d = 0, g_corner = 0;

static void run_config(const mesh_in *mi, int mode, int rule)
{
    ccs_scheme sch;
    ccs_surface *surf;
    ccs_status st;
    ccs_error err;
    void *mem;
    bb_mesh m0, lv0, lvk;
    bb_rule r;
    char emsg[200];
    unsigned probs;
    int L, k, n, i, fails = 0, flag_fails = 0, side_fails = 0;
    double e_side = 0;
    double size = bbox(mi), e_p = 0, e_d = 0, e_d2 = 0, e_pn = 0, e_dn = 0, e_n = 0, e_at = 0;
    sample_set ss = {NULL, 0, 0};
    tu_rng rng;
    double *P, *Su, *Sv, *Suu, *Suv, *Svv, *N;
    unsigned char *flags;
    ccs_sample *req;
    ccs_outputs out;
    clock_t t0 = clock();

    sch.rule = rule == 0 ? ccs_rule_catmull_clark : rule == 3 ? ccs_rule_tuned : ccs_rule_paper;
    sch.delta = rule == 1 ? CCS_DELTA_DEFAULT : rule == 2 ? 0.5 : 0.0;
    if (rule == 0) bb_rule_cc(&r);
    if (rule == 1) {
        /* the library's delta*(n), as test_mesh_oracle does (the default
         * delta itself is checked against docs/scheme.md §8 elsewhere) */
        int nmax = 4, c;
        bb_rule_paper(&r, 0.5);
        for (i = 0; i < mi->nf; ++i)
            if (mi->sizes[i] > nmax) nmax = mi->sizes[i];
        {
            int *val = (int *)calloc((size_t)mi->nv, sizeof(int));
            for (i = 0, c = 0; i < mi->nf; c += mi->sizes[i], ++i) {
                int q;
                for (q = 0; q < mi->sizes[i]; ++q) ++val[mi->verts[c + q]];
            }
            for (i = 0; i < mi->nv; ++i)
                if (val[i] + 1 > nmax) nmax = val[i] + 1;
            free(val);
        }
        for (i = 3; i <= nmax && i <= BF_MAX_VALENCE; ++i)
            if (i != 4) r.deltas[i] = ccs_default_delta(i);
    }
    if (rule == 2) bb_rule_paper(&r, 0.5);
    if (rule == 3) bb_rule_tuned(&r);

    ++g_configs;
    surf = build_lib(mi, mode, &sch, &mem, &st, &err);
    if (!surf) {
        CHECK_MSG(0, "%s %s %s: build: %s (%s)", mi->name, mode ? "edge-only" : "edge+corner",
                  rule_label(rule), ccs_status_string(st), err.message);
        ++g_failed_configs;
        return;
    }
    L = ccs_surface_isolation_level(surf);
    if (bb_mesh_build(&m0, mi->nv, mi->pos, mi->nf, mi->sizes, mi->verts, mode, mi->ncorners,
                      mi->corners, &probs, emsg, sizeof emsg)) {
        CHECK_MSG(0, "%s: oracle rejects: %s", mi->name, emsg);
        free(mem);
        return;
    }
    if (bb_subdivide(&m0, &r, L, 0, &lv0)) {
        CHECK_MSG(0, "%s %s: oracle cannot refine with %d plain steps (rule needs separated EVs)",
                  mi->name, rule_label(rule), L);
        bb_mesh_free(&m0);
        free(mem);
        ++g_failed_configs;
        return;
    }
    k = 2;
    while (k < 4 && lv0.nf * pow(4.0, k + 1) <= 20000) ++k;
    if (bb_subdivide(&lv0, &r, 0, k, &lvk)) {
        CHECK_MSG(0, "%s %s: oracle refinement failed (L = %d)", mi->name, rule_label(rule), L);
        bb_mesh_free(&m0);
        bb_mesh_free(&lv0);
        free(mem);
        ++g_failed_configs;
        return;
    }
    CHECK_MSG(ccs_surface_ptex_face_count(surf) == m0.ptex_count, "%s: %d ptex faces, oracle %d",
              mi->name, ccs_surface_ptex_face_count(surf), m0.ptex_count);
    rng.s = 0xC0FFEEULL + (uint64_t)(mi->nv * 977 + mode * 31 + rule);
    collect(&m0, &lv0, &lvk, k, &r, &rng, &ss);
    n = ss.n;

    req = (ccs_sample *)malloc(sizeof *req * (size_t)n);
    P = (double *)malloc(sizeof(double) * 3 * (size_t)n);
    Su = (double *)malloc(sizeof(double) * 3 * (size_t)n);
    Sv = (double *)malloc(sizeof(double) * 3 * (size_t)n);
    Suu = (double *)malloc(sizeof(double) * 3 * (size_t)n);
    Suv = (double *)malloc(sizeof(double) * 3 * (size_t)n);
    Svv = (double *)malloc(sizeof(double) * 3 * (size_t)n);
    N = (double *)malloc(sizeof(double) * 3 * (size_t)n);
    flags = (unsigned char *)malloc((size_t)n);
    for (i = 0; i < n; ++i) req[i] = ss.s[i].s;
    out.P = P;
    out.Su = Su;
    out.Sv = Sv;
    out.Suu = Suu;
    out.Suv = Suv;
    out.Svv = Svv;
    out.N = N;
    out.flags = flags;
    st = ccs_surface_evaluate(surf, req, (size_t)n, &out, &err);
    CHECK_MSG(CCS_SUCCEEDED(st), "%s %s: evaluate: %s (sample %lld: %s)", mi->name, rule_label(rule),
              ccs_status_string(st), err.sample, err.message);
    for (i = 0; CCS_SUCCEEDED(st) && i < n; ++i) {
        const sample *s = &ss.s[i];
        type_stats *ts = &g_types[s->type];
        double ep = vdiff(P + 3 * i, s->ref) / size;
        int bad = 0, fl = (flags[i] & CCS_FLAG_CORNER) != 0;
        ts->n++;
        if (s->near) ts->n_near++;
        if (fl != s->at_vertex) {
            if (flag_fails++ < 5)
                fprintf(stderr, "  %s %s %s: ptex %d (%.17g,%.17g) [%s]: flag %u, expected %s\n",
                        mi->name, mode ? "edge-only" : "edge+corner", rule_label(rule), s->s.face,
                        s->s.u, s->s.v, pt_names[s->type], flags[i],
                        s->at_vertex ? "CCS_FLAG_CORNER (irregular vertex)" : "none");
            ts->fails++;
        }
        CHECK_MSG(fabs(vnorm(N + 3 * i) - 1.0) < 1e-12, "%s: |N| = %.17g at sample %d", mi->name,
                  vnorm(N + 3 * i), i);
        if (s->at_vertex) {
            int zero = 1, c;
            ts->n_at++;
            if (ep > e_at) e_at = ep;
            if (ep > ts->p_near) ts->p_near = ep;
            for (c = 0; c < 3; ++c)
                if (Su[3 * i + c] != 0 || Sv[3 * i + c] != 0 || Suu[3 * i + c] != 0 ||
                    Suv[3 * i + c] != 0 || Svv[3 * i + c] != 0)
                    zero = 0;
            if (fl && !zero) {
                CHECK_MSG(zero, "%s %s: derivatives not 0 with CCS_FLAG_CORNER at ptex %d (%g,%g)",
                          mi->name, rule_label(rule), s->s.face, s->s.u, s->s.v);
            }
            /* the vertex normal must lie on the side of the surface: its
             * angle to the surface normal 2^-12 away is reported (a
             * boundary vertex whose normal converges slowly has no sharper
             * test) and must be below 90 degrees; corners below */
            if (vnorm(s->nnear) > 0) {
                double dot = N[3 * i] * s->nnear[0] + N[3 * i + 1] * s->nnear[1] +
                             N[3 * i + 2] * s->nnear[2];
                double c3[3], ang;
                cross3(N + 3 * i, s->nnear, c3);
                ang = atan2(vnorm(c3), dot);
                int sharp = s->type == PT_CORNER_EV2 || s->type == PT_CORNER_EV3 || s->type == PT_INT_CORNER;
                ts->n_side++;
                if (ang > ts->nangle) ts->nangle = ang;
                if (ang > e_side) e_side = ang;
                if (sharp) {
                    /* At a corner the normal may still turn by more than
                     * 90 degrees between 2^-12 and the vertex (a reflex
                     * corner curls up) and settles only slowly (0.05 rad
                     * between 2^-40 and 2^-44 at a 2-face corner): the
                     * library defines the vertex normal in each face as
                     * the normal 2^-40 along its diagonal. That definition
                     * is what is checked here (the oracle cannot refine
                     * so deep; positions there are checked against it). */
                    /* 2^-40 in patch units: the ptex face holds 2^d x 2^d
                     * patches, d = L for a quad, L - 1 for an n-gon's
                     * sub-face; either may apply here. */
                    double N2[3], P2[3], x3[3], best = 10;
                    int dd;
                    for (dd = 0; dd < 2; ++dd) {
                        double e = ldexp(1.0, -40 - (L - dd > 0 ? L - dd : 0)), a;
                        ccs_sample d = s->s;
                        ccs_outputs o2;
                        memset(&o2, 0, sizeof o2);
                        o2.P = P2; o2.N = N2;
                        d.u += d.u < 0.5 ? e : -e;
                        d.v += d.v < 0.5 ? e : -e;
                        if (!CCS_SUCCEEDED(ccs_surface_evaluate(surf, &d, 1, &o2, NULL))) continue;
                        cross3(N + 3 * i, N2, x3);
                        a = atan2(vnorm(x3), N[3 * i] * N2[0] + N[3 * i + 1] * N2[1] + N[3 * i + 2] * N2[2]);
                        if (a < best) best = a;
                    }
                    {
                        if (!(best < 1e-9)) {
                            ts->bad_side++;
                            ++side_fails;
                            fprintf(stderr, "  %s: corner normal at ptex %d (%g,%g) is not the diagonal limit: "
                                    "(%.6f %.6f %.6f) vs (%.6f %.6f %.6f) at 2^-40\n", mi->name, s->s.face, s->s.u,
                                    s->s.v, N[3 * i], N[3 * i + 1], N[3 * i + 2], N2[0], N2[1], N2[2]);
                        }
                    }
                } else if (!(dot > 0)) {
                    ts->bad_side++;
                    ++side_fails;
                    if (side_fails <= 4)
                        fprintf(stderr, "  %s %s %s: vertex normal at ptex %d (%g,%g) [%s] points away "
                                "from the surface: N (%.6f %.6f %.6f), oracle normal at 2^-12 (%.6f "
                                "%.6f %.6f), angle %.3f rad\n", mi->name,
                                mode ? "edge-only" : "edge+corner", rule_label(rule), s->s.face,
                                s->s.u, s->s.v, pt_names[s->type], N[3 * i], N[3 * i + 1],
                                N[3 * i + 2], s->nnear[0], s->nnear[1], s->nnear[2], ang);
                }
            }
            bad = ep > TOL;
        } else {
            double dref = vnorm(s->ref + 3) > vnorm(s->ref + 6) ? vnorm(s->ref + 3) : vnorm(s->ref + 6);
            double dsc = size > dref ? size : dref;
            double d2ref = 0, d2sc, ed, e2 = 0, cr[3], cn;
            int q;
            for (q = 3; q < 6; ++q)
                if (vnorm(s->ref + 3 * q) > d2ref) d2ref = vnorm(s->ref + 3 * q);
            d2sc = size * ldexp(1.0, 2 * s->level);
            if (d2ref > d2sc) d2sc = d2ref;
            ed = vdiff(Su + 3 * i, s->ref + 3) / dsc;
            if (vdiff(Sv + 3 * i, s->ref + 6) / dsc > ed) ed = vdiff(Sv + 3 * i, s->ref + 6) / dsc;
            if (vdiff(Suu + 3 * i, s->ref + 9) / d2sc > e2) e2 = vdiff(Suu + 3 * i, s->ref + 9) / d2sc;
            if (vdiff(Suv + 3 * i, s->ref + 12) / d2sc > e2) e2 = vdiff(Suv + 3 * i, s->ref + 12) / d2sc;
            if (vdiff(Svv + 3 * i, s->ref + 15) / d2sc > e2) e2 = vdiff(Svv + 3 * i, s->ref + 15) / d2sc;
            if (s->near) {
                if (ep > e_pn) e_pn = ep;
                if (ed > e_dn) e_dn = ed;
                if (ep > ts->p_near) ts->p_near = ep;
                if (ed > ts->d_near) ts->d_near = ed;
            } else {
                if (ep > e_p) e_p = ep;
                if (ed > e_d) e_d = ed;
                if (ep > ts->p) ts->p = ep;
                if (ed > ts->d) ts->d = ed;
            }
            if (e2 > e_d2) e_d2 = e2;
            if (e2 > ts->d2) ts->d2 = e2;
            cross3(s->ref + 3, s->ref + 6, cr);
            cn = vnorm(cr);
            if (cn > 0) {
                double nn[3] = {cr[0] / cn, cr[1] / cn, cr[2] / cn};
                double tol_n = 4 * TOL * dsc * (vnorm(s->ref + 3) + vnorm(s->ref + 6)) / cn;
                double en = vdiff(N + 3 * i, nn);
                if (en / (tol_n / TOL) > e_n) e_n = en / (tol_n / TOL);
                if (en > tol_n) bad = 1;
            }
            if (ep > TOL || ed > TOL || e2 > TOL) bad = 1;
            if (bad && fails < 8)
                fprintf(stderr,
                        "  %s %s %s: ptex %d (u,v)=(%.17g,%.17g) [%s, %s]: P (%.15g %.15g %.15g) oracle "
                        "(%.15g %.15g %.15g); Su (%.12g %.12g %.12g) oracle (%.12g %.12g %.12g); Sv "
                        "(%.12g %.12g %.12g) oracle (%.12g %.12g %.12g); rel err P %.2e D %.2e D2 %.2e\n",
                        mi->name, mode ? "edge-only" : "edge+corner", rule_label(rule), s->s.face,
                        s->s.u, s->s.v, pt_names[s->type],
                        s->kind == 0 ? "random" : s->kind == 1 ? "near vertex" : "input corner",
                        P[3 * i], P[3 * i + 1], P[3 * i + 2], s->ref[0], s->ref[1], s->ref[2],
                        Su[3 * i], Su[3 * i + 1], Su[3 * i + 2], s->ref[3], s->ref[4], s->ref[5],
                        Sv[3 * i], Sv[3 * i + 1], Sv[3 * i + 2], s->ref[6], s->ref[7], s->ref[8], ep,
                        ed, e2);
        }
        if (bad) {
            if (s->at_vertex && fails < 8)
                fprintf(stderr, "  %s %s %s: at vertex, ptex %d (%.17g,%.17g) [%s]: P (%.15g %.15g "
                        "%.15g), limit point (%.15g %.15g %.15g), rel %.2e\n",
                        mi->name, mode ? "edge-only" : "edge+corner", rule_label(rule), s->s.face,
                        s->s.u, s->s.v, pt_names[s->type], P[3 * i], P[3 * i + 1], P[3 * i + 2],
                        s->ref[0], s->ref[1], s->ref[2], ep);
            ++fails;
            ts->fails++;
        }
    }
    {
        double wp, wd, wc;
        check_boundary_curves(mi, &m0, surf, mode, rule_label(rule), size, &wp, &wd, &wc);
        if (wp > g_curve_p) g_curve_p = wp;
        if (wd > g_curve_d) g_curve_d = wd;
        if (wc > g_corner) g_corner = wc;
        CHECK_MSG(fails == 0, "%s %s %s: %d sample(s) beyond tolerance", mi->name,
                  mode ? "edge-only" : "edge+corner", rule_label(rule), fails);
        CHECK_MSG(flag_fails == 0, "%s %s %s: %d wrong corner flag(s)", mi->name,
                  mode ? "edge-only" : "edge+corner", rule_label(rule), flag_fails);
        CHECK_MSG(side_fails == 0, "%s %s %s: %d vertex normal(s) pointing away from the surface",
                  mi->name, mode ? "edge-only" : "edge+corner", rule_label(rule), side_fails);
        if (fails || flag_fails || side_fails) ++g_failed_configs;
        printf("%-24s %-11s %-13s L=%d n=%-4d P %.1e D %.1e D2 %.1e N %.1e | near-vertex P %.1e D "
               "%.1e | at vertices %.1e N %.2f rad | curve %.1e tangent %.1e corner %.1f ulp | %.2fs%s\n",
               mi->name, mode ? "edge-only" : "edge+corner", rule_label(rule), L, n, e_p, e_d, e_d2,
               e_n, e_pn, e_dn, e_at, e_side, wp, wd, wc, (double)(clock() - t0) / CLOCKS_PER_SEC,
               fails || flag_fails || side_fails ? "  FAIL" : "");
    }
    free(req);
    free(P);
    free(Su);
    free(Sv);
    free(Suu);
    free(Suv);
    free(Svv);
    free(N);
    free(flags);
    free(ss.s);
    free(mem);
    bb_mesh_free(&m0);
    bb_mesh_free(&lv0);
    bb_mesh_free(&lvk);
}

/* invalid open meshes: the named status of the oracle's own validation */
static void check_rejections(void)
{
    static const char *names[] = {"catmark_nonman_edge100", "catmark_nonman_quadpole8",
                                  "catmark_nonman_quadpole360", "catmark_nonman_verts",
                                  "catmark_val2_nonman", "catmark_fan", "catmark_gregory_test4",
                                  "catmark_val2_back2back"};
    int i;
    for (i = 0; i < (int)(sizeof names / sizeof names[0]); ++i) {
        char path[512], emsg[200];
        mesh_in mi;
        unsigned tags, probs = 0;
        bb_mesh m;
        int rc, mode, ok;
        memset(&mi, 0, sizeof mi);
        snprintf(mi.name, sizeof mi.name, "%s", names[i]);
        snprintf(path, sizeof path, "%s/meshes/%s.obj", CCS_DATA_DIR, names[i]);
        if (bf_obj_load(path, &mi.nv, &mi.pos, &mi.nf, &mi.sizes, &mi.verts, emsg, sizeof emsg) ||
            bb_obj_tags(path, &mi.ncorners, &mi.corners, &tags)) {
            CHECK_MSG(0, "%s: cannot read", path);
            continue;
        }
        rc = bb_mesh_build(&m, mi.nv, mi.pos, mi.nf, mi.sizes, mi.verts, 0, 0, NULL, &probs, emsg,
                           sizeof emsg);
        if (rc == 0) bb_mesh_free(&m);
        for (mode = 0; mode < 2; ++mode) {
            void *mem;
            ccs_status st;
            ccs_error err;
            ccs_scheme cc = {ccs_rule_catmull_clark, 0};
            ccs_surface *s = build_lib(&mi, mode, &cc, &mem, &st, &err);
            if (s) free(mem);
            ok = (st == ccs_status_non_manifold_edge && (probs & BB_BAD_NM_EDGE)) ||
                 (st == ccs_status_non_manifold_vertex && (probs & BB_BAD_NM_VERTEX)) ||
                 (st == ccs_status_inconsistent_orientation && (probs & BB_BAD_ORIENT)) ||
                 (st == ccs_status_repeated_vertex && (probs & BB_BAD_REPEATED)) ||
                 (st == ccs_status_invalid_valence && (probs & BB_BAD_VALENCE2));
            CHECK_MSG(ok && err.status == st,
                      "%s (%s): build answers %s ('%s'); the oracle finds problems 0x%x (%s)", names[i],
                      mode ? "edge-only" : "edge+corner", ccs_status_string(st), err.message, probs,
                      emsg);
            if (mode == 0)
                printf("rejected %-28s %s: '%s' (oracle: 0x%02x %s)\n", names[i],
                       ccs_status_string(st), err.message, probs, emsg);
        }
        free(mi.pos);
        free(mi.sizes);
        free(mi.verts);
        free(mi.corners);
    }
}

static int load_shared(const char *name, mesh_in *mi, unsigned *tags)
{
    char path[512], err[256];
    snprintf(path, sizeof path, "%s/meshes/%s.obj", CCS_DATA_DIR, name);
    memset(mi, 0, sizeof *mi);
    snprintf(mi->name, sizeof mi->name, "%s", name);
    if (bf_obj_load(path, &mi->nv, &mi->pos, &mi->nf, &mi->sizes, &mi->verts, err, sizeof err) ||
        bb_obj_tags(path, &mi->ncorners, &mi->corners, tags)) {
        CHECK_MSG(0, "%s: %s", path, err);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    bm_mesh syn[40];
    int ns, i, mode, rule, t;
    const char *only = NULL;
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--swap-modes")) g_swap = 1;
        else only = argv[i];
    }
    clock_t t0 = clock();
    check_rejections();
    ns = bm_make_all(syn, 40, 4242);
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
        if (only && !strstr(mi.name, only)) continue;
        for (mode = 0; mode < 2; ++mode)
            for (rule = 0; rule < 4; ++rule) run_config(&mi, mode, rule);
    }
    {
        static const char *shared[] = {
            "catmark_edgecorner", "catmark_edgeonly", "catmark_flap", "catmark_flap2",
            "catmark_fvar_bound0", "catmark_fvar_bound3", "catmark_gregory_test0",
            "catmark_gregory_test1", "catmark_gregory_test6", "catmark_nonman_bareverts",
            "catmark_nonquads", "catmark_pole8", "catmark_quadstrips", "catmark_tent",
            "catmark_xord_boundary", "catmark_cube_corner0", "catmark_cube_corner1",
            "catmark_cube_corner2"};
        for (i = 0; i < (int)(sizeof shared / sizeof shared[0]); ++i) {
            mesh_in mi;
            unsigned tags;
            if (only && !strstr(shared[i], only)) continue;
            if (load_shared(shared[i], &mi, &tags)) continue;
            for (mode = 0; mode < 2; ++mode)
                for (rule = 0; rule < 4; ++rule)
                    if (rule != 2 || mode == 0) run_config(&mi, mode, rule);
            free(mi.pos);
            free(mi.sizes);
            free(mi.verts);
            free(mi.corners);
        }
    }
    for (i = 0; i < ns; ++i) bm_free(&syn[i]);
    printf("\nby patch type (all meshes, modes, rules): samples (near vertex / at vertex), max rel err\n");
    for (t = 0; t < PT_COUNT; ++t) {
        type_stats *ts = &g_types[t];
        printf("  %-26s %6d (%5d / %4d)  P %.1e  D %.1e  D2 %.1e | near/at vertex P %.1e D %.1e | "
               "%d bad | vertex N vs N(2^-12): max %.3f rad, %d of %d on the wrong side\n",
               pt_names[t], ts->n, ts->n_near, ts->n_at, ts->p, ts->d, ts->d2, ts->p_near,
               ts->d_near, ts->fails, ts->nangle, ts->bad_side, ts->n_side);
    }
    printf("boundary curves: max rel err P %.2e, tangent %.2e; corners: P = V bitwise at %d of %d, "
           "max %.1f ulp\n", g_curve_p, g_curve_d, g_corner_exact, g_corner_count, g_corner);
    printf("test_boundary_oracle: %d configurations, %d failed, %.1f s\n", g_configs,
           g_failed_configs, (double)(clock() - t0) / CLOCKS_PER_SEC);
    return TEST_RESULT();
}
