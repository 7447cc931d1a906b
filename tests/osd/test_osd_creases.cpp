// Creases (issue 18): plain Catmull-Clark (ccs_rule_catmull_clark) with
// ccs_mesh.crease_* / sharp_vertices / crease_method against OpenSubdiv, as
// test_osd_boundary does for open meshes: Far::TopologyRefiner (Sdc CATMARK,
// the same creases and corners) refined uniformly to level L, positions
// interpolated with PrimvarRefiner and pushed to the limit with
// PrimvarRefiner::Limit; every refined vertex is mapped to (ptex face, u, v)
// through the parent/child relations (osd_common.h) and ccsmooth is
// evaluated there. Two modes:
//   - infinitely sharp: every tag made infinitely sharp, L = 3 (2 above
//     1000 face corners), both boundary modes;
//   - semi-sharp: the tags as given (sharpness values are floats in Sdc;
//     ccsmooth gets the same floats as doubles), both crease methods
//     (ccs_crease_uniform / CREASE_UNIFORM, ccs_crease_chaikin /
//     CREASE_CHAIKIN) and both boundary modes (one for closed meshes, where
//     they agree). L = max(3, ceil(max semi-sharp s) + 2): each level lowers
//     the largest value by at least 1 under either method, so at L every
//     sharpness is 0 or infinite, Limit's rules are those of the infinitely
//     sharp mode and the same criteria apply. Above 60000 vertices at L only
//     the vertices that are not smooth, regular and interior and every
//     stride-th other one are compared. File meshes above 6e6 faces at L
//     are skipped (none today: catmark_single_crease, 5.2e6 at L = 8, takes
//     3 GB).
//
// Infinitely sharp cases: every manifold mesh of tests/data/meshes with
// `t crease` or `t corner` tags (no holes, no hierarchical edits, no
// interior vertex of 2 faces; tags on pairs that are no edge are dropped,
// repeated ones kept once, the last value counting), and synthetic meshes
// (synthetic()):
// crease lines through regular vertices and through vertices of valence 3, 5
// and 6, closed loops on a torus and a cube, corners of 3 and 4 creases, a
// crease turning at a vertex (one face on one side), creases ending at a
// boundary, inside (darts, also at valence 3, 5 and 6) and single-edge
// creases, sharp vertices inside and on a crease, a crease tag on a boundary
// edge (no effect). Both boundary modes (ccs_boundary_edge_only /
// VTX_BOUNDARY_EDGE_ONLY, ccs_boundary_edge_and_corner / EDGE_AND_CORNER).
// ccsmooth gets the crease sharpness as 10, 12.5 or 1000 in turn (all
// infinite), OpenSubdiv 10.
// Semi-sharp cases: those of the files with a value in (0, 10) (16 today),
// and synthetic_semi(): lines and single edges of s = 0.5, 1, 2.5, 5 and
// 5.5 (L = 8), lines of varying values; vertex sharpness at valence 4 and 5,
// on an infinitely sharp and on a semi-sharp crease; semi-sharp edges ending
// on an infinitely sharp line on one side only (along a spoke, one edge,
// valence 5, across a regular crease vertex), on both sides (where
// Chaikin's mean spans the line), joining two lines, continuing one (a
// dart once decayed) and ending at a dart (also at valence 5); next to a
// boundary (a spoke into it, an edge ending on it, a tag on a boundary edge,
// vertex sharpness at boundary vertices of 1 and 2 faces); lines through
// valence 5 and 3, segments from valence 6, three spokes at valence 5;
// Chaikin with several values at a vertex (dyadic; non-dyadic, whose float
// sums depend on Sdc's order: five at a smooth vertex, four on both sides of
// an infinitely sharp line, four at a dart; each also renumbered twice),
// next to an infinitely sharp edge, and a value that grows (0.75 next to
// 5); a torus loop crossed by an open line, a cube corner of three values,
// a prism (a pentagon, triangles).
// Criteria, both modes:
//   - positions: |P_ccs - P_osd| <= 1e-12 x bounding-box diagonal;
//   - normals: angle(N_ccs, du x dv) <= 1e-9 rad where OpenSubdiv's limit
//     tangents are exact: smooth interior vertices of valence 4 and crease
//     vertices whose counter-clockwise span from the leading to the
//     trailing sharp edge (the side Sdc's crease tangent masks describe, in
//     which ccsmooth is evaluated there) has 2 faces; elsewhere only reported;
//   - darts: OpenSubdiv's Limit uses the smooth limit mask at a dart
//     (Sdc::Scheme::ComputeVertexLimitMask), which is not the limit of the
//     dart rules (the sharp edge's edge point is a midpoint, so the smooth
//     mask is no left eigenvector of the dart's subdivision matrix). There
//     the reference is the limit of OpenSubdiv's own refinement: the dart's
//     1-ring (V, E_i, D_i) maps to itself under one step, so a one-ring mesh
//     refined once by OpenSubdiv (PrimvarRefiner::Interpolate on unit
//     vectors) gives the 1-ring's subdivision matrix S, and S^(2^k) by
//     repeated squaring is 2^k more levels; k grows until two successive
//     powers move V by <= 1e-16 x diagonal (each power's rows renormalised
//     to sum 1, else rounding grows as (1 + eps)^(2^k)); checked again from
//     the dart's child at level L + 1. The distance of OpenSubdiv's
//     Limit there from this limit is printed (a finding, not a failure),
//     and so is the angle of ccsmooth's N there to OpenSubdiv's du x dv
//     (its dart tangents are the smooth masks too) and to the 1-ring's own
//     tangent plane (the left eigenvectors of S's two subdominant
//     eigenvalues, by subspace iteration): ccsmooth's N there must be within
//     1e-9 rad of the latter (its sector normals at (2^-40, 2^-40) were
//     ~1e-5 rad off at valence 6 before darts took their exact plane;
//     --no-check-dart-normals only reports it). The same construction at
//     smooth vertices must reproduce Limit and its tangent plane (a
//     self-check of the matrix);
//   - corners: `t corner` vertices given as corner_vertices and as
//     sharp_vertices (sharpness 10, 11 or 1e6) give equal P and N, bit for
//     bit (semi mode: the infinite ones); sharpness-0 crease tags change
//     nothing, bit for bit; semi mode: ccs_topology_build (no positions) +
//     ccs_surface_update gives the plain build's P and N, bit for bit;
//   - errors: a crease that is no edge, a repeated crease, negative, NaN or
//     infinite sharpness give ccs_status_invalid_crease naming the edge
//     (err.edge_v0/edge_v1); a repeated or negative sharp vertex
//     ccs_status_invalid_crease naming it (err.vertex); crease_method 2
//     ccs_status_invalid_argument; semi-sharp edge and vertex values and
//     Chaikin build (ccs_status_ok).
//
// --debug-perturb changes ccsmooth's mesh only (not OpenSubdiv's): in semi
// mode the first semi-sharp value (edge, else vertex) is raised by 0.25,
// else the first crease is dropped; the test must then fail
// (test_osd_creases_fails; every semi-sharp run fails but catmark_edgeonly's
// in edge+corner mode, whose semi-sharp vertices are boundary corners
// there). --quick: synthetic cases only. --no-check-dart-normals: N at darts
// only reported.
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyLevel.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "bf_crease.h"
#include "bruteforce.h"
#include "ccsmooth.h"
#include "osd_common.h"

using namespace OpenSubdiv;
using ccs_osd::Pt;
using ccs_osd::PtexLoc;

namespace {

const double pos_tol = 1e-12, nrm_tol = 1e-9, conv_tol = 1e-16;
int failures = 0;
bool perturb = false, quick = false, check_dart_normals = true;
// Figures of the infinitely sharp (0) and the semi-sharp (1) runs.
struct Stats {
    double worst_p, worst_n, worst_n_unchecked, worst_dart_osd, worst_selfcheck, worst_next_level, worst_selfcheck_n,
        worst_dart_n;
    int points, darts, runs, selfchecks;
} g_stats[2];
int g_semi_meshes = 0, g_semi_skipped = 0;
// OpenSubdiv's uniform refinement of a file mesh in semi mode is skipped above
// this many faces at level L (it holds every level: catmark_single_crease,
// 5.2e6 at L = 8, takes 3 GB and 7 s a run), as in test_osd_bf_crease.
const double max_faces_at_L = 6e6;

double norm3(const double *a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double dist3(const double *a, const double *b) {
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return norm3(d);
}
void cross3(const double *a, const double *b, double *c) {
    c[0] = a[1] * b[2] - a[2] * b[1]; c[1] = a[2] * b[0] - a[0] * b[2]; c[2] = a[0] * b[1] - a[1] * b[0];
}
// Angle between two lines (the sign of a normal is not compared).
double line_angle(const double *a, const double *b) {
    double c[3];
    cross3(a, b, c);
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return std::atan2(norm3(c), std::fabs(dot));
}

// A mesh with sharp edges (pairs) and vertices: infinitely sharp, or (semi)
// with the sharpness values given, each a float (OpenSubdiv's type) held
// exactly in a double.
struct Case {
    std::string name;
    int nv;
    std::vector<double> pos;
    std::vector<int> sizes, verts;
    std::vector<int> creases;   // 2 per crease
    std::vector<int> corners;
    std::vector<int> zero_tags; // 2 per edge tagged with sharpness 0 (smooth)
    bool semi;                  // csharp / vsharp as given, else all infinite
    std::vector<double> csharp; // 1 per crease (semi only)
    std::vector<double> vsharp; // 1 per corner (semi only); >= 10 infinite
    Case() : nv(0), semi(false) {}
};

double fl(double s) { return (double)(float)s; }

// Uniform refinement level: at least 3, and in semi mode deep enough that
// every semi-sharp value has decayed (each level lowers the largest by at
// least 1, both methods), so that Limit's rules there are those of the
// infinitely sharp case.
int semi_level(const Case &c) {
    double mx = 0;
    for (size_t i = 0; i < c.csharp.size(); ++i)
        if (c.csharp[i] < CCS_SHARPNESS_INFINITE) mx = std::max(mx, c.csharp[i]);
    for (size_t i = 0; i < c.vsharp.size(); ++i)
        if (c.vsharp[i] < CCS_SHARPNESS_INFINITE) mx = std::max(mx, c.vsharp[i]);
    return std::max(3, (int)std::ceil(mx) + 2);
}

// No boundary edge: both boundary modes give the same surface, and a semi
// mode case runs in one.
bool closed(const Case &c) {
    std::map<std::pair<int, int>, int> uses;
    for (size_t f = 0, o = 0; f < c.sizes.size(); o += c.sizes[f++])
        for (int k = 0; k < c.sizes[f]; ++k) {
            int a = c.verts[o + k], b = c.verts[o + (k + 1) % c.sizes[f]];
            ++uses[std::make_pair(std::min(a, b), std::max(a, b))];
        }
    for (std::map<std::pair<int, int>, int>::iterator it = uses.begin(); it != uses.end(); ++it)
        if (it->second != 2) return false;
    return true;
}

bool has_semi(const Case &c) {
    for (size_t i = 0; i < c.csharp.size(); ++i)
        if (c.csharp[i] > 0 && c.csharp[i] < CCS_SHARPNESS_INFINITE) return true;
    for (size_t i = 0; i < c.vsharp.size(); ++i)
        if (c.vsharp[i] > 0 && c.vsharp[i] < CCS_SHARPNESS_INFINITE) return true;
    return false;
}

double diagonal(const Case &c) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (size_t i = 0; i < c.verts.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], c.pos[3 * c.verts[i] + k]);
            hi[k] = std::max(hi[k], c.pos[3 * c.verts[i] + k]);
        }
    return dist3(lo, hi);
}

// ---------------------------------------------------------------- OpenSubdiv

Far::TopologyRefiner *make_osd(const Case &c, bool ec, int method = ccs_crease_uniform) {
    Sdc::Options opts;
    opts.SetVtxBoundaryInterpolation(ec ? Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER
                                        : Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    opts.SetCreasingMethod(method == ccs_crease_chaikin ? Sdc::Options::CREASE_CHAIKIN
                                                        : Sdc::Options::CREASE_UNIFORM);
    opts.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK);
    std::vector<int> pairs(c.creases);
    std::vector<float> cw(c.creases.size() / 2, Sdc::Crease::SHARPNESS_INFINITE);
    if (c.semi)
        for (size_t i = 0; i < cw.size(); ++i) cw[i] = (float)c.csharp[i];
    pairs.insert(pairs.end(), c.zero_tags.begin(), c.zero_tags.end());
    cw.resize(pairs.size() / 2, 0.0f);
    std::vector<float> vw(c.corners.size(), Sdc::Crease::SHARPNESS_INFINITE);
    if (c.semi)
        for (size_t i = 0; i < vw.size(); ++i) vw[i] = (float)c.vsharp[i];
    Far::TopologyDescriptor desc;
    desc.numVertices = c.nv;
    desc.numFaces = (int)c.sizes.size();
    desc.numVertsPerFace = &c.sizes[0];
    desc.vertIndicesPerFace = &c.verts[0];
    desc.numCreases = (int)cw.size();
    desc.creaseVertexIndexPairs = pairs.empty() ? 0 : &pairs[0];
    desc.creaseWeights = cw.empty() ? 0 : &cw[0];
    desc.numCorners = (int)vw.size();
    desc.cornerVertexIndices = vw.empty() ? 0 : &c.corners[0];
    desc.cornerWeights = vw.empty() ? 0 : &vw[0];
    typedef Far::TopologyRefinerFactory<Far::TopologyDescriptor> Factory;
    return Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, opts));
}

// A primvar of coefficients: the refined points as combinations of the
// 1-ring's points.
const int MAXW = 2 * CCS_FAN_CAP + 1;
struct W {
    double w[MAXW];
    void Clear(void * = 0) { std::memset(w, 0, sizeof w); }
    void AddWithWeight(W const &s, double x) {
        for (int k = 0; k < MAXW; ++k) w[k] += x * s.w[k];
    }
};

struct RingLimit {
    bool ok;
    double p[3];
    int squarings;   // limit taken at level L + 2^squarings
    double last_move; // |V| change of the last squaring / diagonal
    bool normal_ok;
    double normal[3]; // unit normal of the limit tangent plane
};

// The limit tangent plane of a 1-ring with subdivision matrix S (m x m,
// rows summing to 1) and points x: the limit tangents are y.x for the left
// eigenvectors y of the two subdominant eigenvalues, and any basis of their
// span gives the same plane. The span is found by subspace iteration with
// S^T on {y : sum y = 0} (invariant, as S 1 = 1; it excludes the dominant
// eigenvalue 1). Returns false unless the normal settles (to 1e-14 rad).
bool ring_normal(const std::vector<double> &S, int m, const std::vector<double> &x, double *normal) {
    std::vector<double> y[2], z(m);
    for (int a = 0; a < 2; ++a) {
        y[a].resize(m);
        for (int k = 0; k < m; ++k) y[a][k] = std::sin(1.0 + k * (a + 1.3) + a);  // generic start
    }
    double prev[3] = {0, 0, 0};
    int settled = 0;
    for (int it = 0; it < 5000; ++it) {
        for (int a = 0; a < 2; ++a) {
            for (int k = 0; k < m; ++k) {
                double sum = 0;
                for (int j = 0; j < m; ++j) sum += S[j * m + k] * y[a][j];
                z[k] = sum;
            }
            double mean = 0;
            for (int k = 0; k < m; ++k) mean += z[k] / m;
            for (int k = 0; k < m; ++k) y[a][k] = z[k] - mean;
        }
        for (int a = 0; a < 2; ++a) {  // Gram-Schmidt
            if (a == 1) {
                double d = 0;
                for (int k = 0; k < m; ++k) d += y[0][k] * y[1][k];
                for (int k = 0; k < m; ++k) y[1][k] -= d * y[0][k];
            }
            double nn = 0;
            for (int k = 0; k < m; ++k) nn += y[a][k] * y[a][k];
            nn = std::sqrt(nn);
            for (int k = 0; k < m; ++k) y[a][k] /= nn;
        }
        double t[2][3] = {{0, 0, 0}, {0, 0, 0}}, n[3];
        for (int a = 0; a < 2; ++a)
            for (int k = 0; k < m; ++k)
                for (int c = 0; c < 3; ++c) t[a][c] += y[a][k] * x[3 * k + c];
        cross3(t[0], t[1], n);
        double len = norm3(n);
        if (!(len > 0)) return false;
        for (int c = 0; c < 3; ++c) n[c] /= len;
        settled = line_angle(n, prev) <= 1e-14 ? settled + 1 : 0;
        std::memcpy(prev, n, sizeof n);
        if (settled >= 5) {
            std::memcpy(normal, n, sizeof n);
            return true;
        }
    }
    return false;
}

// Limit of vertex v of `lev` (interior, quads around it, the level's
// positions `pts`) under OpenSubdiv's own rules: S from one refinement of
// the 1-ring by OpenSubdiv (same sharp edges at v), then S^(2^k).
RingLimit ring_limit(const Far::TopologyLevel &lev, const std::vector<Pt> &pts, int v, bool ec, double diag) {
    RingLimit r;
    r.ok = false;
    r.squarings = 0;
    r.last_move = 0;
    r.normal_ok = false;
    Far::ConstIndexArray vf = lev.GetVertexFaces(v), ve = lev.GetVertexEdges(v);
    Far::ConstLocalIndexArray vfl = lev.GetVertexFaceLocalIndices(v);
    int n = vf.size();
    if (lev.IsVertexBoundary(v) || n != ve.size() || 2 * n + 1 > MAXW) return r;
    // local numbering: 0 = v, 1..n = edge ends, n+1..2n = face diagonals
    Case ring;
    std::vector<int> glob(1, v);
    std::vector<int> edge_end(n), diag_of(n);
    for (int i = 0; i < n; ++i) {
        Far::ConstIndexArray ev = lev.GetEdgeVertices(ve[i]);
        edge_end[i] = ev[0] == v ? ev[1] : ev[0];
        glob.push_back(edge_end[i]);
    }
    for (int i = 0; i < n; ++i) {
        Far::ConstIndexArray fv = lev.GetFaceVertices(vf[i]);
        if (fv.size() != 4) return r;
        diag_of[i] = fv[(vfl[i] + 2) % 4];
        glob.push_back(diag_of[i]);
    }
    std::vector<int> sorted(glob);
    std::sort(sorted.begin(), sorted.end());
    if (std::unique(sorted.begin(), sorted.end()) != sorted.end()) return r;  // not a disk
    int m = 2 * n + 1;
    std::vector<int> local_of(lev.GetNumVertices(), -1);
    for (int j = 0; j < m; ++j) local_of[glob[j]] = j;
    ring.name = "ring";
    ring.nv = m;
    for (int j = 0; j < m; ++j)
        for (int k = 0; k < 3; ++k) ring.pos.push_back(pts[glob[j]].p[k]);
    for (int i = 0; i < n; ++i) {
        Far::ConstIndexArray fv = lev.GetFaceVertices(vf[i]);
        ring.sizes.push_back(4);
        for (int q = 0; q < 4; ++q) ring.verts.push_back(local_of[fv[q]]);
    }
    for (int i = 0; i < n; ++i)
        if (lev.GetEdgeSharpness(ve[i]) >= Sdc::Crease::SHARPNESS_INFINITE) {
            ring.creases.push_back(0);
            ring.creases.push_back(1 + i);
        }
    Far::TopologyRefiner *ref = make_osd(ring, ec);
    if (!ref) return r;
    ref->RefineUniform(Far::TopologyRefiner::UniformOptions(1));
    const Far::TopologyLevel &l0 = ref->GetLevel(0), &l1 = ref->GetLevel(1);
    std::vector<W> src(m), dst(l1.GetNumVertices());
    for (int j = 0; j < m; ++j) { src[j].Clear(); src[j].w[j] = 1; }
    Far::PrimvarRefinerReal<double>(*ref).Interpolate(1, src, dst);
    // the child of each 1-ring point, in the same local order
    std::vector<int> child(m);
    child[0] = l0.GetVertexChildVertex(0);
    for (int i = 0; i < n; ++i) {
        child[1 + i] = l0.GetEdgeChildVertex(l0.FindEdge(0, 1 + i));
        Far::ConstIndexArray f0 = l0.GetVertexFaces(0);
        for (int q = 0; q < f0.size(); ++q) {
            Far::ConstIndexArray fv = l0.GetFaceVertices(f0[q]);
            if (std::find(fv.begin(), fv.end(), n + 1 + i) != fv.end()) child[n + 1 + i] = l0.GetFaceChildVertex(f0[q]);
        }
    }
    delete ref;
    std::vector<double> S(m * m), T(m * m);
    for (int j = 0; j < m; ++j)
        for (int k = 0; k < m; ++k) S[j * m + k] = dst[child[j]].w[k];
    // the tangents y.x (sum y = 0) from positions relative to v: at deep
    // levels the 1-ring is small next to its coordinates, and the
    // cancellation would keep the normal from settling
    std::vector<double> rel(ring.pos);
    for (int j = 0; j < m; ++j)
        for (int k = 0; k < 3; ++k) rel[3 * j + k] -= ring.pos[k];
    r.normal_ok = ring_normal(S, m, rel, r.normal);
    double prev[3] = {pts[v].p[0], pts[v].p[1], pts[v].p[2]};
    for (int it = 1; it <= 40; ++it) {
        for (int j = 0; j < m; ++j)
            for (int k = 0; k < m; ++k) {
                double s = 0;
                for (int q = 0; q < m; ++q) s += S[j * m + q] * S[q * m + k];
                T[j * m + k] = s;
            }
        // each row of S^k sums to 1 (affine invariance): renormalised, so
        // that rounding does not grow the eigenvalue 1 as (1 + eps)^(2^k)
        for (int j = 0; j < m; ++j) {
            double sum = 0;
            for (int k = 0; k < m; ++k) sum += T[j * m + k];
            for (int k = 0; k < m; ++k) T[j * m + k] /= sum;
        }
        S.swap(T);
        double p[3] = {0, 0, 0};
        for (int k = 0; k < m; ++k)
            for (int c = 0; c < 3; ++c) p[c] += S[k] * ring.pos[3 * k + c];
        r.last_move = dist3(p, prev) / diag;
        std::memcpy(r.p, p, sizeof p);
        std::memcpy(prev, p, sizeof p);
        r.squarings = it;
        if (it >= 4 && r.last_move <= conv_tol) { r.ok = true; break; }
    }
    return r;
}

// The two sharp edges of a crease vertex (Sdc's GetSharpEdgePairOfCrease:
// the first two in the vertex's edge order) and the faces between them.
bool crease_span(const Far::TopologyLevel &lev, int v, int &first_face, int &span) {
    Far::ConstIndexArray ve = lev.GetVertexEdges(v);
    int ends[2], k = 0;
    for (int i = 0; i < ve.size() && k < 2; ++i)
        if (lev.GetEdgeSharpness(ve[i]) >= Sdc::Crease::SHARPNESS_INFINITE) ends[k++] = i;
    if (k < 2) return false;
    first_face = ends[0];
    span = ends[1] - ends[0];
    return true;
}

// ------------------------------------------------------------------ ccsmooth

struct Built {
    std::vector<double> mem, topo_mem;
    ccs_surface *s;
};

enum CornerForm { CORNERS_AS_CORNERS, CORNERS_AS_SHARP };

bool infinite(double s) { return s >= CCS_SHARPNESS_INFINITE; }

// Semi mode: the values as given, infinitely sharp corners as
// corner_vertices (or, CORNERS_AS_SHARP, as sharp_vertices of sharpness 10,
// 11 or 1e6), the others as sharp_vertices. --debug-perturb: in semi mode
// the first semi-sharp value (edge, else vertex) is raised by 0.25 in
// ccsmooth's mesh only, else the first crease is dropped.
// update: through ccs_topology_build (positions not given) and
// ccs_surface_update instead of ccs_surface_build.
ccs_status build(const Case &c, bool ec, CornerForm cf, bool with_zero, int method, Built &b, ccs_error *err,
                 bool update = false) {
    static const double esharp[3] = {10.0, 12.5, 1000.0}, vsharp[3] = {10.0, 11.0, 1e6};
    std::vector<int> pairs(c.creases);
    std::vector<double> sh;
    for (size_t i = 0; i < pairs.size() / 2; ++i) sh.push_back(c.semi ? c.csharp[i] : esharp[i % 3]);
    std::vector<int> cv, sv;
    std::vector<double> vs;
    for (size_t i = 0; i < c.corners.size(); ++i) {
        bool inf = !c.semi || infinite(c.vsharp[i]);
        if (inf && cf == CORNERS_AS_CORNERS) {
            cv.push_back(c.corners[i]);
        } else {
            sv.push_back(c.corners[i]);
            vs.push_back(inf ? vsharp[i % 3] : c.vsharp[i]);
        }
    }
    if (perturb) {
        bool done = false;
        for (size_t i = 0; c.semi && i < sh.size() && !done; ++i)
            if (sh[i] > 0 && !infinite(sh[i])) { sh[i] += sh[i] < 9 ? 0.25 : -0.25; done = true; }
        for (size_t i = 0; c.semi && i < vs.size() && !done; ++i)
            if (vs[i] > 0 && !infinite(vs[i])) { vs[i] += vs[i] < 9 ? 0.25 : -0.25; done = true; }
        if (!done && pairs.size() >= 2) { pairs.erase(pairs.begin(), pairs.begin() + 2); sh.erase(sh.begin()); }
    }
    if (with_zero) {
        pairs.insert(pairs.end(), c.zero_tags.begin(), c.zero_tags.end());
        sh.resize(pairs.size() / 2, 0.0);
    }
    ccs_mesh m;
    std::memset(&m, 0, sizeof m);
    m.vertex_count = c.nv; m.positions = &c.pos[0];
    m.face_count = (int)c.sizes.size(); m.face_sizes = &c.sizes[0]; m.face_vertices = &c.verts[0];
    m.boundary = ec ? ccs_boundary_edge_and_corner : ccs_boundary_edge_only;
    m.crease_count = (int)sh.size();
    m.crease_vertices = pairs.empty() ? 0 : &pairs[0];
    m.crease_sharpness = sh.empty() ? 0 : &sh[0];
    m.corner_count = (int)cv.size();
    m.corner_vertices = cv.empty() ? 0 : &cv[0];
    m.sharp_vertex_count = (int)sv.size();
    m.sharp_vertices = sv.empty() ? 0 : &sv[0];
    m.vertex_sharpness = vs.empty() ? 0 : &vs[0];
    m.crease_method = method;
    ccs_scheme cc = {ccs_rule_catmull_clark, 0};
    size_t bound = 0;
    std::memset(err, 0, sizeof *err);
    ccs_status st = ccs_surface_memory_bound(&m, &cc, &bound);
    if (st != ccs_status_ok) return st;
    b.mem.assign(bound / 8 + 1, 0.0);
    if (!update) return ccs_surface_build(&m, &cc, &b.mem[0], bound, &b.s, err);
    m.positions = 0;
    size_t sb = ccs_topology_scratch_bytes(&m), tb = 0, ub = 0;
    std::vector<double> scratch(sb / 8 + 1);
    st = ccs_topology_measure(&m, &cc, &scratch[0], sb, &tb, &ub, err);
    if (st != ccs_status_ok) return st;
    b.topo_mem.assign(tb / 8 + 1, 0.0);
    ccs_topology *topo = 0;
    st = ccs_topology_build(&m, &cc, &b.topo_mem[0], tb, &scratch[0], sb, &topo, err);
    if (st != ccs_status_ok) return st;
    b.mem.assign(ub / 8 + 1, 0.0);
    return ccs_surface_update(topo, &c.pos[0], 0, &b.mem[0], ub, &b.s, err);
}

struct Eval {
    std::vector<double> P, N;
    std::vector<unsigned char> flags;
};

bool evaluate(const Built &b, const std::vector<ccs_sample> &smp, Eval &e, ccs_error *err) {
    size_t n = smp.size();
    e.P.assign(3 * n, 0); e.N.assign(3 * n, 0); e.flags.assign(n, 0);
    ccs_outputs out;
    std::memset(&out, 0, sizeof out);
    out.P = &e.P[0]; out.N = &e.N[0]; out.flags = &e.flags[0];
    return CCS_SUCCEEDED(ccs_surface_evaluate(b.s, &smp[0], n, &out, err));
}

// --------------------------------------------------------------- comparison

const char *rule_name(Sdc::Crease::Rule r) {
    switch (r) {
    case Sdc::Crease::RULE_SMOOTH: return "smooth";
    case Sdc::Crease::RULE_DART: return "dart";
    case Sdc::Crease::RULE_CREASE: return "crease";
    case Sdc::Crease::RULE_CORNER: return "corner";
    default: return "?";
    }
}

// The ccsmooth variants that must equal the plain build bit for bit.
void check_equal_variants(const Case &c, bool ec, int method, const std::vector<ccs_sample> &smp, const Eval &ref,
                          const char *mode, int &bad) {
    bool inf_corner = false;
    for (size_t i = 0; i < c.corners.size(); ++i) inf_corner = inf_corner || !c.semi || infinite(c.vsharp[i]);
    for (int variant = 0; variant < 3; ++variant) {
        if (variant == 0 && !inf_corner) continue;
        if (variant == 1 && c.zero_tags.empty()) continue;
        if (variant == 2 && !c.semi) continue;   // semi mode: topology + update
        Built b;
        ccs_error err;
        Eval e;
        ccs_status st = build(c, ec, variant == 0 ? CORNERS_AS_SHARP : CORNERS_AS_CORNERS, variant == 1, method, b,
                              &err, variant == 2);
        const char *what = variant == 0 ? "corners as sharp_vertices"
                           : variant == 1 ? "sharpness-0 tags" : "topology + ccs_surface_update";
        if (st != ccs_status_ok || !evaluate(b, smp, e, &err)) {
            std::printf("  %s %s: %s: %s (%s)  FAIL\n", c.name.c_str(), mode, what, ccs_status_string(st), err.message);
            ++bad;
        } else if (std::memcmp(&e.P[0], &ref.P[0], e.P.size() * sizeof(double)) ||
                   std::memcmp(&e.N[0], &ref.N[0], e.N.size() * sizeof(double))) {
            std::printf("  %s %s: %s differ from the plain build  FAIL\n", c.name.c_str(), mode, what);
            ++bad;
        }
    }
}

// The 1-ring limit of each dart at level L against that of its child at
// level L + 1 of the full refinement: equal when the one-ring mesh
// subdivides as the whole mesh does around the dart. Returns the largest
// difference / diagonal.
double check_darts_next_level(const Case &c, bool ec, int method, int level, const std::vector<int> &darts,
                              const std::vector<RingLimit> &limits, double diag, int &bad) {
    Far::TopologyRefiner *ref = make_osd(c, ec, method);
    std::vector<Pt> refined, lp, ldu, ldv;
    ccs_osd::refine_and_limit(*ref, level + 1, c.nv, &c.pos[0], refined, lp, ldu, ldv);
    double worst = 0;
    for (size_t k = 0; k < darts.size(); ++k) {
        int child = ref->GetLevel(level).GetVertexChildVertex(darts[k]);
        RingLimit r = ring_limit(ref->GetLevel(level + 1), refined, child, ec, diag);
        double d = r.ok ? dist3(r.p, limits[k].p) / diag : 1.0;
        worst = std::max(worst, d);
        if (!(d <= pos_tol) && bad++ < 6)
            std::printf("  %s: dart %d: 1-ring limit at level %d and at %d differ by %.3g  FAIL\n", c.name.c_str(),
                        darts[k], level, level + 1, d);
    }
    delete ref;
    return worst;
}

void run_case(const Case &c, bool ec, int level, int method = ccs_crease_uniform) {
    const char *mode = !c.semi ? (ec ? "edge+corner" : "edge-only")
                       : method == ccs_crease_chaikin ? (ec ? "edge+corner chaikin" : "edge-only chaikin")
                                                      : (ec ? "edge+corner uniform" : "edge-only uniform");
    double diag = diagonal(c);
    Built b;
    ccs_error err;
    ccs_status st = build(c, ec, CORNERS_AS_CORNERS, false, method, b, &err);
    Stats &S = g_stats[c.semi ? 1 : 0];
    ++S.runs;
    if (st != ccs_status_ok) {
        std::printf("%-30s %-11s ccs_surface_build: %s (%s)  FAIL\n", c.name.c_str(), mode, ccs_status_string(st),
                    err.message);
        ++failures;
        return;
    }
    Far::TopologyRefiner *ref = make_osd(c, ec, method);
    if (!ref) { std::printf("%s: OpenSubdiv refiner failed  FAIL\n", c.name.c_str()); ++failures; return; }
    std::vector<Pt> refined, lp, ldu, ldv;
    ccs_osd::refine_and_limit(*ref, level, c.nv, &c.pos[0], refined, lp, ldu, ldv);
    std::vector<PtexLoc> loc;
    std::vector<std::vector<PtexLoc> > fc;
    if (!ccs_osd::map_vertices_ptex(*ref, (int)c.sizes.size(), &c.sizes[0], loc, &fc)) {
        std::printf("%s: vertex mapping failed  FAIL\n", c.name.c_str()); ++failures; delete ref; return;
    }
    const Far::TopologyLevel &ll = ref->GetLevel(level);
    // one sample per used vertex; at a crease vertex in the face that starts
    // the span Sdc's crease tangents describe. Deep levels (semi mode) keep
    // every vertex that is not smooth, regular and interior, and of the
    // others every stride-th (index order mixes the whole surface), to keep
    // the number of points near max_points.
    const int max_points = 60000;
    int nll = ll.GetNumVertices(), stride = std::max(1, (nll + max_points - 1) / max_points);
    std::vector<int> idx;
    std::vector<ccs_sample> smp;
    std::vector<char> exact_tangents;
    for (int i = 0; i < nll; ++i) {
        Far::ConstIndexArray vf = ll.GetVertexFaces(i);
        if (vf.size() == 0) continue;
        Sdc::Crease::Rule rule = ll.GetVertexRule(i);
        if (stride > 1 && i % stride && rule == Sdc::Crease::RULE_SMOOTH && !ll.IsVertexBoundary(i) &&
            vf.size() == 4)
            continue;
        int face = 0, span = 0;
        bool exact = rule == Sdc::Crease::RULE_SMOOTH && !ll.IsVertexBoundary(i) && vf.size() == 4;
        if (rule == Sdc::Crease::RULE_CREASE && crease_span(ll, i, face, span)) exact = span == 2;
        PtexLoc q = fc[vf[face]][ll.GetVertexFaceLocalIndices(i)[face]];
        ccs_sample s = {q.ptex, q.u, q.v};
        smp.push_back(s);
        idx.push_back(i);
        exact_tangents.push_back(exact);
    }
    Eval e;
    if (!evaluate(b, smp, e, &err)) {
        std::printf("%s: evaluate: %s  FAIL\n", c.name.c_str(), err.message); ++failures; delete ref; return;
    }
    int n = (int)smp.size(), bad = 0, darts = 0, selfchecks = 0;
    double worst_p = 0, worst_n = 0, worst_nu = 0, worst_dart_osd = 0, worst_move = 0, worst_n_dart = 0,
           worst_n_dart_ring = 0;
    int max_sq = 0;
    std::vector<int> dart_ids;
    std::vector<RingLimit> dart_limits;
    for (int k = 0; k < n; ++k) {
        int i = idx[k];
        Sdc::Crease::Rule rule = ll.GetVertexRule(i);
        const double *want = lp[i].p;
        RingLimit rl;
        // self-check at every smooth extraordinary vertex and a few regular ones
        bool self = rule == Sdc::Crease::RULE_SMOOTH && !ll.IsVertexBoundary(i) &&
                    (ll.GetVertexFaces(i).size() != 4 || selfchecks < 4);
        if (rule == Sdc::Crease::RULE_DART || self) {
            rl = ring_limit(ll, refined, i, ec, diag);
            if (!rl.ok) {
                std::printf("  %s %s: vertex %d (%s): the 1-ring limit did not converge (%.3g after 2^%d levels)  FAIL\n",
                            c.name.c_str(), mode, i, rule_name(rule), rl.last_move, rl.squarings);
                ++bad;
                continue;
            }
            worst_move = std::max(worst_move, rl.last_move);
            max_sq = std::max(max_sq, rl.squarings);
            double dev = dist3(rl.p, lp[i].p) / diag;
            if (rule == Sdc::Crease::RULE_DART) {
                ++darts;
                worst_dart_osd = std::max(worst_dart_osd, dev);
                want = rl.p;
                dart_ids.push_back(i);
                dart_limits.push_back(rl);
                double da = rl.normal_ok ? line_angle(rl.normal, &e.N[3 * k]) : 10;
                worst_n_dart_ring = std::max(worst_n_dart_ring, da);
                if (check_dart_normals && !(da <= nrm_tol)) {
                    std::printf("  %s %s: dart %d at ptex %d (%.9g, %.9g): normal (%.17g %.17g %.17g), 1-ring's "
                                "(%.17g %.17g %.17g): %.3g rad%s  FAIL\n", c.name.c_str(), mode, i, smp[k].face,
                                smp[k].u, smp[k].v, e.N[3 * k], e.N[3 * k + 1], e.N[3 * k + 2], rl.normal[0],
                                rl.normal[1], rl.normal[2], da, rl.normal_ok ? "" : " (1-ring normal did not settle)");
                    ++bad;
                }
            } else {  // self-check: at a smooth vertex the 1-ring limit is Limit's
                ++selfchecks;
                double on[3];
                cross3(ldu[i].p, ldv[i].p, on);
                double sa = rl.normal_ok ? line_angle(rl.normal, on) : 10;
                S.worst_selfcheck = std::max(S.worst_selfcheck, dev);
                S.worst_selfcheck_n = std::max(S.worst_selfcheck_n, sa);
                if (!(dev <= pos_tol) || !(sa <= nrm_tol)) {
                    std::printf("  %s %s: self-check vertex %d: 1-ring limit %.3g from Limit, normal %.3g rad from "
                                "du x dv  FAIL\n", c.name.c_str(), mode, i, dev, sa);
                    ++bad;
                }
            }
        }
        double ep = dist3(&e.P[3 * k], want) / diag;
        double on[3];
        cross3(ldu[i].p, ldv[i].p, on);
        double ang = norm3(on) > 0 ? line_angle(on, &e.N[3 * k]) : 0;
        bool exact = exact_tangents[k] != 0;
        worst_p = std::max(worst_p, ep);
        if (exact) worst_n = std::max(worst_n, ang);
        else worst_nu = std::max(worst_nu, ang);
        if (rule == Sdc::Crease::RULE_DART) worst_n_dart = std::max(worst_n_dart, ang);
        if (!(ep <= pos_tol) || (exact && !(ang <= nrm_tol))) {
            if (bad++ < 6)
                std::printf("  %s %s: vertex %d [%s, %d faces] at ptex %d (%.9g, %.9g): ccs (%.17g %.17g %.17g) "
                            "want (%.17g %.17g %.17g) rel %.3g, normal angle %.3g rad%s  FAIL\n",
                            c.name.c_str(), mode, i, rule_name(rule), ll.GetVertexFaces(i).size(), smp[k].face,
                            smp[k].u, smp[k].v, e.P[3 * k], e.P[3 * k + 1], e.P[3 * k + 2], want[0], want[1], want[2],
                            ep, ang, exact ? "" : " (not checked)");
        }
    }
    check_equal_variants(c, ec, method, smp, e, mode, bad);
    double next_level =
        dart_ids.empty() ? 0 : check_darts_next_level(c, ec, method, level, dart_ids, dart_limits, diag, bad);
    S.worst_next_level = std::max(S.worst_next_level, next_level);
    failures += bad;
    S.points += n;
    S.darts += darts;
    S.selfchecks += selfchecks;
    S.worst_p = std::max(S.worst_p, worst_p);
    S.worst_n = std::max(S.worst_n, worst_n);
    S.worst_n_unchecked = std::max(S.worst_n_unchecked, worst_nu);
    S.worst_dart_osd = std::max(S.worst_dart_osd, worst_dart_osd);
    S.worst_dart_n = std::max(S.worst_dart_n, worst_n_dart_ring);
    char dart_note[320] = "";
    if (darts)
        std::snprintf(dart_note, sizeof dart_note, "; %d darts (limit at L+2^%d, last move %.1e): OSD Limit off by %.2e, level L+1 agrees to %.1e; "
                      "normal vs 1-ring %.1e rad, vs OSD %.1e rad",
                      darts, max_sq, worst_move, worst_dart_osd, next_level, worst_n_dart_ring, worst_n_dart);
    char of[48] = "";
    if (stride > 1) std::snprintf(of, sizeof of, " of %d", nll);
    std::printf("%-30s %-11s L=%d %6d%s points: max |dP|/diag %.2e, normal angle %.2e rad (elsewhere %.2e, not checked)%s%s\n",
                c.name.c_str(), mode, level, n, of, worst_p, worst_n, worst_nu, dart_note, bad ? "  FAIL" : "");
    delete ref;
}

// --------------------------------------------------------------- mesh files

// `t crease` pairs and `t corner` vertices of an OBJ file, with their values
// (used in semi mode only; the infinitely sharp case ignores them).
bool read_tags(const std::string &path, Case &c, unsigned &flags) {
    std::vector<float> csharp, vsharp;
    if (!ccs_osd::read_sharpness_tags(path, c.creases, csharp, c.corners, vsharp, flags)) return false;
    c.csharp.assign(csharp.begin(), csharp.end());
    c.vsharp.assign(vsharp.begin(), vsharp.end());
    return true;
}

// Keeps the crease tags on edges of the mesh, each edge once, and each
// corner once, with the value of the last tag (a later tag replaces an
// earlier one, as in OpenSubdiv). Returns the number of tags dropped.
int clean_tags(Case &c, const bc_mesh &m) {
    std::map<std::pair<int, int>, size_t> seen;  // edge -> its slot in keep
    std::vector<int> keep;
    std::vector<double> keep_sh;
    int dropped = 0;
    for (size_t i = 0; i + 1 < c.creases.size(); i += 2) {
        int a = c.creases[i], b = c.creases[i + 1];
        std::pair<int, int> key(std::min(a, b), std::max(a, b));
        if (a < 0 || b < 0 || a >= c.nv || b >= c.nv || bc_find_edge(&m, a, b) < 0) {
            ++dropped;
            continue;
        }
        std::map<std::pair<int, int>, size_t>::iterator it = seen.find(key);
        if (it != seen.end()) {
            ++dropped;
            keep_sh[it->second] = c.csharp[i / 2];
            continue;
        }
        seen[key] = keep_sh.size();
        keep.push_back(a);
        keep.push_back(b);
        keep_sh.push_back(c.csharp[i / 2]);
    }
    c.creases.swap(keep);
    c.csharp.swap(keep_sh);
    std::map<int, double> corner;
    for (size_t i = 0; i < c.corners.size(); ++i) corner[c.corners[i]] = c.vsharp[i];
    c.corners.clear();
    c.vsharp.clear();
    for (std::map<int, double>::iterator it = corner.begin(); it != corner.end(); ++it) {
        c.corners.push_back(it->first);
        c.vsharp.push_back(it->second);
    }
    return dropped;
}

int run_files() {
    std::string dir = std::string(CCS_DATA_DIR) + "/meshes";
    std::vector<std::string> names = ccs_osd::obj_names(dir);
    int meshes = 0;
    for (size_t i = 0; i < names.size(); ++i) {
        Case c;
        c.name = names[i];
        std::string path = dir + "/" + names[i] + ".obj";
        int nv = 0, nf = 0, *sizes = 0, *verts = 0;
        double *pos = 0;
        char err[256];
        unsigned flags = 0;
        if (bf_obj_load(path.c_str(), &nv, &pos, &nf, &sizes, &verts, err, sizeof err) || !read_tags(path, c, flags)) {
            std::printf("%s: cannot read  FAIL\n", names[i].c_str());
            ++failures;
            continue;
        }
        int total = 0;
        for (int f = 0; f < nf; ++f) total += sizes[f];
        c.nv = nv;
        c.pos.assign(pos, pos + 3 * nv);
        c.sizes.assign(sizes, sizes + nf);
        c.verts.assign(verts, verts + total);
        std::free(pos); std::free(sizes); std::free(verts);
        if (c.creases.empty() && c.corners.empty()) continue;
        if (flags) {
            std::printf("%-30s skipped (%s)\n", c.name.c_str(), flags & 1 ? "hole" : "hierarchical edit");
            continue;
        }
        bc_mesh probe;
        unsigned probs = 0;
        if (bc_mesh_build(&probe, c.nv, &c.pos[0], nf, &c.sizes[0], &c.verts[0], 0, 0, 0, 0, 0, 0, 0, 0, &probs,
                          err, sizeof err)) {  // frees itself
            std::printf("%-30s skipped (%s)\n", c.name.c_str(), err);
            continue;
        }
        int dropped = clean_tags(c, probe);
        bc_mesh_free(&probe);
        if (dropped) std::printf("%-30s note: %d crease tags on no edge or repeated, dropped\n", c.name.c_str(), dropped);
        for (int ec = 0; ec < 2; ++ec) run_case(c, ec == 0, total > 1000 ? 2 : 3);
        ++meshes;
        if (!has_semi(c)) continue;
        // the same tags with their values, both crease methods
        c.semi = true;
        int L = semi_level(c);
        double faces_at_L = total * std::pow(4.0, L - 1);
        if (faces_at_L > max_faces_at_L) {
            std::printf("%-30s semi-sharp L=%d skipped (%.3g faces at level L)\n", c.name.c_str(), L, faces_at_L);
            ++g_semi_skipped;
            continue;
        }
        for (int method = 0; method < 2; ++method)
            for (int ec = 0; ec < (closed(c) ? 1 : 2); ++ec) run_case(c, ec == 0, L, method);
        ++g_semi_meshes;
    }
    return meshes;
}

// ---------------------------------------------------------- synthetic cases

// A disk of n sectors, each an s x s grid of quads, around a centre of
// valence n (n = 4: a regular grid), with a bump in z. Vertex (k, i, j) of
// sector k sits at i e_k + j e_{k+1}; spoke k is the line i e_k.
struct Disk {
    int n, s;
    Case c;
    std::vector<int> id;
    int key(int k, int i, int j) const {
        k %= n;
        if (i == 0 && j == 0) return 0;
        if (i == 0) { k = (k + 1) % n; i = j; j = 0; }
        return (k * (s + 1) + i) * (s + 1) + j;
    }
    int at(int k, int i, int j) const { return id[key(k, i, j)]; }
    // spoke k from ring a to ring b made a crease (of sharpness sh in semi
    // mode)
    void spoke(int k, int a, int b, double sh = -1) {
        for (int i = a; i < b; ++i) {
            c.creases.push_back(at(k, i, 0)); c.creases.push_back(at(k, i + 1, 0));
            if (sh >= 0) c.csharp.push_back(fl(sh));
        }
    }
};

Disk make_disk(int n, int s, const std::string &name) {
    Disk d;
    d.n = n; d.s = s; d.c.name = name;
    d.id.assign(n * (s + 1) * (s + 1), -1);
    const double pi = 3.14159265358979323846;
    int nv = 0;
    for (int k = 0; k < n; ++k)
        for (int i = 0; i <= s; ++i)
            for (int j = 0; j <= s; ++j) {
                int &slot = d.id[d.key(k, i, j)];
                if (slot >= 0) continue;
                slot = nv++;
                double a0 = 2 * pi * k / n, a1 = 2 * pi * (k + 1) / n;
                double x = i * std::cos(a0) + j * std::cos(a1), y = i * std::sin(a0) + j * std::sin(a1);
                d.c.pos.push_back(x);
                d.c.pos.push_back(y);
                d.c.pos.push_back(0.3 * std::sin(0.9 * x + 0.2) * std::cos(0.7 * y - 0.1) + 0.05 * x * y);
            }
    d.c.nv = nv;
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < s; ++i)
            for (int j = 0; j < s; ++j) {
                int q[4] = {d.at(k, i, j), d.at(k, i + 1, j), d.at(k, i + 1, j + 1), d.at(k, i, j + 1)};
                d.c.sizes.push_back(4);
                d.c.verts.insert(d.c.verts.end(), q, q + 4);
            }
    return d;
}

// A torus of a x b quads (closed, regular); vertex (i, j) = ring i, point j.
struct Torus {
    int a, b;
    Case c;
    int at(int i, int j) const { return ((i % a + a) % a) * b + (j % b + b) % b; }
};

Torus make_torus(int a, int b, const std::string &name) {
    Torus t;
    t.a = a; t.b = b; t.c.name = name; t.c.nv = a * b;
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < a; ++i)
        for (int j = 0; j < b; ++j) {
            double u = 2 * pi * i / a, v = 2 * pi * j / b, r = 0.7 + 0.1 * std::sin(3 * u);
            t.c.pos.push_back((2 + r * std::cos(v)) * std::cos(u));
            t.c.pos.push_back((2 + r * std::cos(v)) * std::sin(u));
            t.c.pos.push_back(r * std::sin(v) + 0.05 * std::cos(2 * u));
        }
    for (int i = 0; i < a; ++i)
        for (int j = 0; j < b; ++j) {
            int q[4] = {t.at(i, j), t.at(i + 1, j), t.at(i + 1, j + 1), t.at(i, j + 1)};
            t.c.sizes.push_back(4);
            t.c.verts.insert(t.c.verts.end(), q, q + 4);
        }
    return t;
}

Case make_cube(const std::string &name) {
    static const double p[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                   {-1, -1, 1}, {1, -1, 1}, {1.2, 1.1, 0.9}, {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    Case c;
    c.name = name;
    c.nv = 8;
    c.pos.assign(&p[0][0], &p[0][0] + 24);
    for (int i = 0; i < 6; ++i) { c.sizes.push_back(4); c.verts.insert(c.verts.end(), f[i], f[i] + 4); }
    return c;
}

void add_edge(Case &c, int a, int b) { c.creases.push_back(a); c.creases.push_back(b); }
void add_edge(Case &c, int a, int b, double sh) { add_edge(c, a, b); c.csharp.push_back(fl(sh)); }
void add_vertex(Case &c, int v, double sh) { c.corners.push_back(v); c.vsharp.push_back(fl(sh)); }

std::vector<Case> synthetic() {
    std::vector<Case> out;
    {   // straight lines through a regular grid (boundary to boundary) and
        // through a crease vertex of valence 3, 5, 6
        Disk d = make_disk(4, 3, "syn_line_v4");
        d.spoke(0, 0, 3); d.spoke(2, 0, 3);
        // sharpness-0 tags on two other edges: smooth
        d.c.zero_tags.push_back(d.at(1, 0, 0)); d.c.zero_tags.push_back(d.at(1, 1, 0));
        d.c.zero_tags.push_back(d.at(1, 1, 1)); d.c.zero_tags.push_back(d.at(1, 2, 1));
        out.push_back(d.c);
        Disk e = make_disk(3, 3, "syn_crease_v3");   // sides of 1 and 2 faces
        e.spoke(0, 0, 3); e.spoke(1, 0, 3);
        out.push_back(e.c);
        Disk f = make_disk(5, 3, "syn_crease_v5");
        f.spoke(0, 0, 3); f.spoke(2, 0, 3);
        out.push_back(f.c);
        Disk g = make_disk(6, 3, "syn_crease_v6");
        g.spoke(0, 0, 3); g.spoke(3, 0, 3);
        out.push_back(g.c);
    }
    {   // a crease turning at a regular vertex: one face on one side
        Disk d = make_disk(4, 3, "syn_turn_v4");
        d.spoke(0, 0, 3); d.spoke(1, 0, 3);
        out.push_back(d.c);
        Disk e = make_disk(5, 3, "syn_turn_v5");
        e.spoke(0, 0, 3); e.spoke(1, 0, 2);   // the second leg ends inside: a dart
        out.push_back(e.c);
    }
    {   // corners where 3 creases meet (valence 4 and 5)
        Disk d = make_disk(4, 3, "syn_corner3_v4");
        d.spoke(0, 0, 3); d.spoke(1, 0, 3); d.spoke(2, 0, 3);
        out.push_back(d.c);
        Disk e = make_disk(5, 3, "syn_corner3_v5");
        e.spoke(0, 0, 2); e.spoke(2, 0, 3); e.spoke(3, 0, 1);
        out.push_back(e.c);
    }
    {   // creases ending inside (darts): at a regular vertex, a single edge,
        // at extraordinary vertices of valence 3, 5 and 6
        Disk d = make_disk(4, 3, "syn_dart_ends");
        d.spoke(0, 0, 2); d.spoke(2, 0, 1);
        out.push_back(d.c);
        Disk e = make_disk(4, 3, "syn_single_edge");
        e.spoke(1, 1, 2);
        out.push_back(e.c);
        Disk f = make_disk(5, 3, "syn_dart_v5");      // crease from the EV to the boundary
        f.spoke(0, 0, 3);
        out.push_back(f.c);
        Disk g = make_disk(3, 3, "syn_dart_v3");
        g.spoke(1, 0, 3);
        out.push_back(g.c);
        Disk h = make_disk(6, 3, "syn_dart_v6_inside");  // darts at the EV and inside
        h.spoke(0, 0, 2);
        out.push_back(h.c);
        Disk k = make_disk(5, 3, "syn_single_edge_v5");  // one edge at the EV
        k.spoke(3, 0, 1);
        out.push_back(k.c);
    }
    {   // sharp vertices: inside a regular grid, at a valence-5 centre, on a
        // crease, at a crease end
        Disk d = make_disk(4, 3, "syn_sharp_interior");
        d.c.corners.push_back(d.at(1, 1, 1));
        d.c.corners.push_back(d.at(3, 2, 1));
        out.push_back(d.c);
        Disk e = make_disk(5, 3, "syn_sharp_v5");
        e.c.corners.push_back(e.at(0, 0, 0));
        out.push_back(e.c);
        Disk f = make_disk(5, 3, "syn_sharp_on_crease");
        f.spoke(0, 0, 3); f.spoke(2, 0, 3);
        f.c.corners.push_back(f.at(0, 1, 0));
        f.c.corners.push_back(f.at(0, 0, 0));
        f.c.corners.push_back(f.at(4, 2, 1));
        out.push_back(f.c);
        Disk g = make_disk(4, 3, "syn_sharp_dart_end");
        g.spoke(0, 0, 2);
        g.c.corners.push_back(g.at(0, 2, 0));
        out.push_back(g.c);
    }
    {   // crease tags on boundary edges (no effect) and a crease into a
        // boundary vertex (3 sharp edges there)
        Disk d = make_disk(4, 2, "syn_boundary_tags");
        add_edge(d.c, d.at(1, 2, 0), d.at(1, 2, 1));
        add_edge(d.c, d.at(0, 2, 2), d.at(0, 1, 2));
        d.spoke(3, 0, 2);
        out.push_back(d.c);
    }
    {   // closed: loops on a torus (one meridian; a meridian and a
        // longitude crossing at a corner of 4 creases), creases on a cube
        Torus t = make_torus(8, 6, "syn_torus_loop");
        for (int j = 0; j < 6; ++j) add_edge(t.c, t.at(2, j), t.at(2, j + 1));
        out.push_back(t.c);
        Torus u = make_torus(8, 6, "syn_torus_cross");
        for (int j = 0; j < 6; ++j) add_edge(u.c, u.at(2, j), u.at(2, j + 1));
        for (int i = 0; i < 8; ++i) add_edge(u.c, u.at(i, 1), u.at(i + 1, 1));
        out.push_back(u.c);
        Torus w = make_torus(8, 6, "syn_torus_open_line");   // darts at both ends
        for (int i = 1; i < 5; ++i) add_edge(w.c, w.at(i, 3), w.at(i + 1, 3));
        out.push_back(w.c);
        Case c = make_cube("syn_cube_corner3");
        add_edge(c, 0, 1); add_edge(c, 0, 3); add_edge(c, 0, 4);
        out.push_back(c);
        Case d = make_cube("syn_cube_top_loop");   // crease vertices of valence 3
        add_edge(d, 4, 5); add_edge(d, 5, 6); add_edge(d, 6, 7); add_edge(d, 7, 4);
        d.corners.push_back(1);
        out.push_back(d);
    }
    return out;
}

// The same surface under another numbering: vertices and faces permuted
// (a fixed pseudo-random order) and each face's vertex list rotated. Sdc
// sums a vertex's float sharpness values in an order that starts from its
// lowest-numbered face, so the sums change with the numbering.
Case renumbered(const Case &c, unsigned seed, const std::string &name) {
    Case r(c);
    r.name = name;
    std::vector<int> vperm(c.nv), fperm(c.sizes.size());
    for (int i = 0; i < c.nv; ++i) vperm[i] = i;
    for (size_t f = 0; f < fperm.size(); ++f) fperm[f] = (int)f;
    unsigned x = seed;
    for (int i = c.nv - 1; i > 0; --i) { x = x * 1103515245u + 12345u; std::swap(vperm[i], vperm[(x >> 8) % (i + 1)]); }
    for (int i = (int)fperm.size() - 1; i > 0; --i) { x = x * 1103515245u + 12345u; std::swap(fperm[i], fperm[(x >> 8) % (i + 1)]); }
    std::vector<int> offs(c.sizes.size() + 1, 0);
    for (size_t f = 0; f < c.sizes.size(); ++f) offs[f + 1] = offs[f] + c.sizes[f];
    for (int i = 0; i < c.nv; ++i)
        for (int k = 0; k < 3; ++k) r.pos[3 * vperm[i] + k] = c.pos[3 * i + k];
    r.sizes.clear();
    r.verts.clear();
    for (size_t q = 0; q < fperm.size(); ++q) {   // new face q is old face fperm[q]
        int f = fperm[q], n = c.sizes[f], rot = (int)(q % n);
        r.sizes.push_back(n);
        for (int k = 0; k < n; ++k) r.verts.push_back(vperm[c.verts[offs[f] + (k + rot) % n]]);
    }
    for (size_t i = 0; i < r.creases.size(); ++i) r.creases[i] = vperm[c.creases[i]];
    for (size_t i = 0; i < r.corners.size(); ++i) r.corners[i] = vperm[c.corners[i]];
    for (size_t i = 0; i < r.zero_tags.size(); ++i) r.zero_tags[i] = vperm[c.zero_tags[i]];
    return r;
}

// Semi-sharp cases (semi mode; 10 = infinitely sharp). Chaikin equals
// uniform along a line of one value, so several cases vary it.
std::vector<Case> synthetic_semi() {
    std::vector<Case> out;
    static const double vals[4] = {0.5, 1.0, 2.5, 5.0};
    for (int q = 0; q < 4; ++q) {   // lines (boundary to boundary) and single edges
        char name[64];
        int g = vals[q] > 3 ? 2 : 3;   // smaller disks where L is deep
        std::snprintf(name, sizeof name, "syn_semi_line_%g", vals[q]);
        Disk d = make_disk(4, g, name);
        d.spoke(0, 0, g, vals[q]); d.spoke(2, 0, g, vals[q]);
        out.push_back(d.c);
        std::snprintf(name, sizeof name, "syn_semi_edge_%g", vals[q]);
        Disk e = make_disk(4, g, name);
        e.spoke(1, g - 2, g - 1, vals[q]);
        out.push_back(e.c);
    }
    {   // deep: 6 levels before patches (L = 8: 2.6e5 faces in OpenSubdiv)
        Disk d = make_disk(4, 1, "syn_semi_line_5.5");
        d.spoke(0, 0, 1, 5.5); d.spoke(2, 0, 1, 4.75);
        out.push_back(d.c);
    }
    {   // a line whose value varies along it
        Disk d = make_disk(4, 3, "syn_semi_line_varying");
        d.spoke(0, 0, 1, 2.25); d.spoke(0, 1, 2, 1); d.spoke(0, 2, 3, 0.5);
        d.spoke(2, 0, 1, 1.5); d.spoke(2, 1, 2, 2.25); d.spoke(2, 2, 3, 0.75);
        out.push_back(d.c);
    }
    {   // vertex sharpness: interior valence 4 and 5, on an infinitely sharp
        // crease (and at its valence-5 crossing), on a semi-sharp crease
        Disk d = make_disk(4, 3, "syn_semi_vertex_v4");
        add_vertex(d.c, d.at(1, 1, 1), 1.5); add_vertex(d.c, d.at(3, 1, 2), 0.5);
        out.push_back(d.c);
        Disk e = make_disk(5, 3, "syn_semi_vertex_v5");
        add_vertex(e.c, e.at(0, 0, 0), 1.5);
        out.push_back(e.c);
        Disk f = make_disk(5, 3, "syn_semi_vertex_on_crease");
        f.spoke(0, 0, 3, 10); f.spoke(2, 0, 3, 10);
        add_vertex(f.c, f.at(0, 1, 0), 1.5); add_vertex(f.c, f.at(0, 0, 0), 2.5);
        out.push_back(f.c);
        Disk g = make_disk(4, 3, "syn_semi_vertex_on_semi");
        g.spoke(0, 0, 3, 2.5); g.spoke(2, 0, 3, 2.5);
        add_vertex(g.c, g.at(0, 1, 0), 1.5);
        out.push_back(g.c);
    }
    {   // semi-sharp edges ending on an infinitely sharp crease line, on one
        // side only: along a spoke (corner rule there until it decays), a
        // single edge, at valence 5 (the side of 3 faces), across a regular
        // crease vertex
        Disk d = make_disk(4, 3, "syn_semi_meets_crease");
        d.spoke(1, 0, 3, 2.5); d.spoke(0, 0, 3, 10); d.spoke(2, 0, 3, 10);
        out.push_back(d.c);
        Disk e = make_disk(4, 3, "syn_semi_edge_on_crease");
        e.spoke(1, 0, 1, 0.5); e.spoke(0, 0, 3, 10); e.spoke(2, 0, 3, 10);
        out.push_back(e.c);
        Disk f = make_disk(5, 3, "syn_semi_meets_crease_v5");
        f.spoke(3, 0, 2, 1.5); f.spoke(0, 0, 3, 10); f.spoke(2, 0, 3, 10);
        out.push_back(f.c);
        Disk g = make_disk(4, 3, "syn_semi_across_crease");
        add_edge(g.c, g.at(0, 1, 0), g.at(0, 1, 1), 1.5); g.spoke(0, 0, 3, 10); g.spoke(2, 0, 3, 10);
        out.push_back(g.c);
        // a semi-sharp path from one infinitely sharp line to another
        Disk h = make_disk(4, 3, "syn_semi_bridge");
        add_edge(h.c, h.at(0, 1, 0), h.at(0, 1, 1), 2.25); add_edge(h.c, h.at(0, 1, 1), h.at(0, 0, 1), 0.75);
        h.spoke(0, 0, 3, 10); h.spoke(1, 0, 3, 10);
        out.push_back(h.c);
        // semi-sharp edges on both sides of an infinitely sharp line (a
        // vertex the line cuts in two: Chaikin's mean takes both sides'
        // edges), with a vertex sharpness there; at valence 5 (2 | 3)
        Disk k = make_disk(4, 3, "syn_semi_both_sides");
        k.spoke(1, 0, 2, 0.75); k.spoke(3, 0, 2, 2.25); k.spoke(0, 0, 3, 10); k.spoke(2, 0, 3, 10);
        add_vertex(k.c, k.at(0, 0, 0), 1.25);
        out.push_back(k.c);
        Disk l = make_disk(5, 3, "syn_semi_both_sides_v5");
        l.spoke(1, 0, 1, 1.5); l.spoke(3, 0, 2, 0.5); l.spoke(4, 0, 1, 2.75); l.spoke(0, 0, 3, 10); l.spoke(2, 0, 3, 10);
        out.push_back(l.c);
        // a corner that three infinitely sharp lines cut into three fans:
        // Chaikin's mean takes the semi-sharp edges of all of them; a dart
        // with two semi-sharp edges (renumbered: Sdc's order from the
        // lowest face against the fan's)
        Disk m3 = make_disk(6, 3, "syn_nondyadic_corner3_v6");
        m3.spoke(0, 0, 3, 10); m3.spoke(2, 0, 3, 10); m3.spoke(4, 0, 3, 10);
        m3.spoke(1, 0, 3, 2.5); m3.spoke(3, 0, 1, 0.5); m3.spoke(5, 0, 2, 1.25);
        out.push_back(m3.c);
        Disk m4 = make_disk(4, 3, "syn_nondyadic_dart_two_v4");
        m4.spoke(0, 0, 3, 10); m4.spoke(1, 0, 2, 2.0); m4.spoke(3, 0, 1, 0.5);
        out.push_back(m4.c);
    }
    {   // semi-sharp continuing an infinitely sharp crease (a dart once it
        // decays), and across the end of one (a dart)
        Disk d = make_disk(4, 3, "syn_semi_continues_crease");
        d.spoke(0, 0, 1, 2.5); d.spoke(0, 1, 3, 10);
        out.push_back(d.c);
        Disk e = make_disk(4, 3, "syn_semi_at_dart");
        add_edge(e.c, e.at(0, 2, 0), e.at(0, 2, 1), 1); e.spoke(0, 0, 2, 10);
        out.push_back(e.c);
        Disk f = make_disk(5, 3, "syn_semi_at_dart_v5");   // the dart at the EV
        f.spoke(2, 0, 2, 1.5); f.spoke(0, 0, 2, 10);
        out.push_back(f.c);
    }
    {   // next to the boundary: a spoke into it, an interior edge ending on
        // it, a tag on a boundary edge (no effect), a boundary corner's
        // vertex sharpness (kept in edge-only mode)
        Disk d = make_disk(4, 3, "syn_semi_boundary");
        d.spoke(1, 0, 3, 2.5);
        add_edge(d.c, d.at(3, 2, 1), d.at(3, 3, 1), 1.5);
        add_edge(d.c, d.at(0, 3, 1), d.at(0, 3, 2), 0.5);
        add_vertex(d.c, d.at(0, 3, 3), 1.5);
        add_vertex(d.c, d.at(2, 3, 1), 2.5);   // boundary vertex of 2 faces
        out.push_back(d.c);
    }
    {   // extraordinary vertices: lines through valence 5 and 3, segments
        // from valence 6, three semi-sharp spokes at valence 5 (a corner
        // until they decay)
        Disk d = make_disk(5, 3, "syn_semi_line_v5");
        d.spoke(0, 0, 3, 2.5); d.spoke(2, 0, 3, 2.5);
        out.push_back(d.c);
        Disk e = make_disk(3, 3, "syn_semi_line_v3");
        e.spoke(0, 0, 3, 1.5); e.spoke(1, 0, 3, 1.5);
        out.push_back(e.c);
        Disk f = make_disk(6, 3, "syn_semi_segments_v6");
        f.spoke(0, 0, 2, 2.5); f.spoke(3, 0, 1, 0.5);
        out.push_back(f.c);
        Disk g = make_disk(5, 3, "syn_semi_corner_v5");
        g.spoke(0, 0, 3, 1); g.spoke(1, 0, 3, 1); g.spoke(3, 0, 3, 1);
        out.push_back(g.c);
    }
    {   // Chaikin: several values at one vertex (dyadic: exact sums; five
        // non-dyadic: float sums in OpenSubdiv's order), mixed with an
        // infinitely sharp edge, a value that grows (0.75 next to 5:
        // 0.8125)
        Disk d = make_disk(5, 3, "syn_chaikin_mixed_v5");
        d.spoke(0, 0, 2, 0.5); d.spoke(1, 0, 2, 1.5); d.spoke(2, 0, 1, 2.25); d.spoke(3, 0, 3, 3);
        out.push_back(d.c);
        Disk e = make_disk(5, 2, "syn_chaikin_nondyadic_v5");
        static const double nd[5] = {0.3, 1.7, 2.9, 0.9, 2.2};
        for (int k = 0; k < 5; ++k) e.spoke(k, 0, 1, nd[k]);
        out.push_back(e.c);
        // non-dyadic values on both sides of an infinitely sharp line (the
        // sum spans the two copies of the cut vertex) and at a dart
        Disk h = make_disk(6, 3, "syn_chaikin_nondyadic_cut_v6");
        h.spoke(1, 0, 1, 0.3); h.spoke(2, 0, 2, 1.7); h.spoke(4, 0, 1, 2.9); h.spoke(5, 0, 2, 0.9);
        h.spoke(0, 0, 3, 10); h.spoke(3, 0, 3, 10);
        out.push_back(h.c);
        Disk k = make_disk(5, 3, "syn_chaikin_nondyadic_dart_v5");
        k.spoke(1, 0, 1, 2.2); k.spoke(2, 0, 2, 0.7); k.spoke(3, 0, 1, 1.3); k.spoke(4, 0, 1, 2.6);
        k.spoke(0, 0, 2, 10);
        out.push_back(k.c);
        Disk l = make_disk(4, 3, "syn_chaikin_nondyadic_cut_v4");   // off the centre too
        l.spoke(1, 0, 1, 0.7); l.spoke(3, 0, 1, 1.9); l.spoke(0, 0, 3, 10); l.spoke(2, 0, 3, 10);
        add_edge(l.c, l.at(0, 1, 0), l.at(0, 1, 1), 2.3); add_edge(l.c, l.at(3, 1, 0), l.at(3, 1, 1), 0.6);
        add_edge(l.c, l.at(3, 0, 1), l.at(3, 1, 1), 1.1);
        out.push_back(l.c);
        Disk f = make_disk(4, 3, "syn_chaikin_with_crease");
        f.spoke(1, 0, 2, 0.75); f.spoke(2, 0, 2, 2.25); f.spoke(3, 0, 1, 1.25); f.spoke(0, 0, 3, 10);
        out.push_back(f.c);
        Disk g = make_disk(4, 2, "syn_chaikin_grows");
        g.spoke(0, 0, 1, 0.75); g.spoke(2, 0, 1, 5);
        out.push_back(g.c);
    }
    {   // closed: a loop and a crossing open line on a torus (4 semi-sharp
        // edges at the crossing), a cube corner of three values and a
        // sharp vertex of valence 3; a prism with a pentagon and triangles
        Torus t = make_torus(8, 6, "syn_semi_torus");
        for (int j = 0; j < 6; ++j) add_edge(t.c, t.at(2, j), t.at(2, j + 1), 2.5);
        for (int i = 1; i < 5; ++i) add_edge(t.c, t.at(i, 1), t.at(i + 1, 1), 1.5);
        t.c.semi = true;
        out.push_back(t.c);
        Case p;   // a pentagonal prism: n-gons at level 0 (and a triangle cap)
        p.name = "syn_semi_prism";
        p.nv = 11;
        const double pi = 3.14159265358979323846;
        for (int z = 0; z < 2; ++z)
            for (int k = 0; k < 5; ++k) {
                p.pos.push_back(std::cos(2 * pi * k / 5) * (1 + 0.1 * z));
                p.pos.push_back(std::sin(2 * pi * k / 5));
                p.pos.push_back(1.5 * z + 0.05 * k);
            }
        p.pos.push_back(0.1); p.pos.push_back(0.2); p.pos.push_back(2.3);   // apex over the top
        p.sizes.push_back(5);
        for (int k = 4; k >= 0; --k) p.verts.push_back(k);   // bottom, facing down
        for (int k = 0; k < 5; ++k) {
            int q[4] = {k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k};
            p.sizes.push_back(4);
            p.verts.insert(p.verts.end(), q, q + 4);
        }
        for (int k = 0; k < 4; ++k) {   // the top: four triangles to the apex, one quad
            int t[3] = {5 + k, 5 + k + 1, 10};
            p.sizes.push_back(3);
            p.verts.insert(p.verts.end(), t, t + 3);
        }
        p.sizes.push_back(3);
        { int t[3] = {9, 5, 10}; p.verts.insert(p.verts.end(), t, t + 3); }
        add_edge(p, 0, 1, 1.5); add_edge(p, 1, 6, 0.5); add_edge(p, 6, 10, 2.25); add_edge(p, 7, 8, 10);
        add_vertex(p, 3, 2.25); add_vertex(p, 10, 0.75);
        out.push_back(p);
        Case c = make_cube("syn_semi_cube");
        add_edge(c, 0, 1, 0.5); add_edge(c, 0, 3, 1.5); add_edge(c, 0, 4, 2.25);
        add_vertex(c, 6, 1.5);
        c.semi = true;
        out.push_back(c);
    }
    for (size_t i = 0, n = out.size(); i < n; ++i)   // the non-dyadic sums under two other numberings
        if (out[i].name.find("nondyadic") != std::string::npos)
            for (unsigned seed = 1; seed <= 2; ++seed)
                out.push_back(renumbered(out[i], seed, out[i].name + (seed == 1 ? "_renum1" : "_renum2")));
    for (size_t i = 0; i < out.size(); ++i) out[i].semi = true;
    return out;
}

// ------------------------------------------------------------------ errors

// One bad tag on a 4 x 4 grid must give `want`, naming edge (a, b) or
// vertex v.
void expect_error(const char *what, const std::vector<int> &pairs, const std::vector<double> &esh,
                  const std::vector<int> &sv, const std::vector<double> &vsh, ccs_status want, int a, int b, int v,
                  int method = ccs_crease_uniform) {
    Disk d = make_disk(4, 2, "grid");
    ccs_mesh m;
    std::memset(&m, 0, sizeof m);
    m.vertex_count = d.c.nv; m.positions = &d.c.pos[0];
    m.face_count = (int)d.c.sizes.size(); m.face_sizes = &d.c.sizes[0]; m.face_vertices = &d.c.verts[0];
    m.crease_count = (int)esh.size();
    m.crease_vertices = pairs.empty() ? 0 : &pairs[0];
    m.crease_sharpness = esh.empty() ? 0 : &esh[0];
    m.sharp_vertex_count = (int)vsh.size();
    m.sharp_vertices = sv.empty() ? 0 : &sv[0];
    m.vertex_sharpness = vsh.empty() ? 0 : &vsh[0];
    m.crease_method = method;
    ccs_scheme cc = {ccs_rule_catmull_clark, 0};
    size_t bound = 0;
    ccs_error err;
    std::memset(&err, 0, sizeof err);
    ccs_status st = ccs_surface_memory_bound(&m, &cc, &bound);
    bool built = st == ccs_status_ok;   // memory_bound has no ccs_error
    std::vector<double> mem(bound / 8 + 1);
    ccs_surface *s = 0;
    if (built) st = ccs_surface_build(&m, &cc, &mem[0], bound, &s, &err);
    bool ok = st == want && (!built || err.status == want);
    if (a >= 0) ok = ok && ((err.edge_v0 == a && err.edge_v1 == b) || (err.edge_v0 == b && err.edge_v1 == a));
    if (v >= 0) ok = ok && err.vertex == v;
    if (!ok) ++failures;
    std::printf("error %-28s %s (edge %d-%d, vertex %d): '%s'%s\n", what, ccs_status_string(st), err.edge_v0,
                err.edge_v1, err.vertex, err.message, ok ? "" : "  FAIL (expected another status or element)");
}

void check_errors() {
    Disk d = make_disk(4, 2, "grid");
    int a = d.at(0, 0, 0), b = d.at(0, 1, 0), c = d.at(0, 1, 1), e = d.at(1, 1, 0);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    std::vector<int> none_i;
    std::vector<double> none_d;
    std::vector<int> ok_pair;
    ok_pair.push_back(a); ok_pair.push_back(b);
    std::vector<int> diag_pair(ok_pair);
    diag_pair.push_back(a); diag_pair.push_back(c);   // a quad's diagonal
    std::vector<double> two(2, 10.0);
    expect_error("crease on no edge", diag_pair, two, none_i, none_d, ccs_status_invalid_crease, a, c, -1);
    std::vector<int> rep(ok_pair);
    rep.push_back(b); rep.push_back(a);                // the same edge reversed
    expect_error("repeated crease", rep, two, none_i, none_d, ccs_status_invalid_crease, a, b, -1);
    std::vector<int> pair2(ok_pair);
    pair2.push_back(a); pair2.push_back(e);
    const double bads[3] = {-1.0, nan, inf};
    const char *names[3] = {"negative sharpness", "NaN sharpness", "infinite sharpness"};
    for (int i = 0; i < 3; ++i) {
        std::vector<double> sh(2, 10.0);
        sh[1] = bads[i];
        expect_error(names[i], pair2, sh, none_i, none_d, ccs_status_invalid_crease, a, e, -1);
    }
    std::vector<double> semi(2, 10.0);
    semi[1] = 0.5;
    expect_error("semi-sharp crease (valid)", pair2, semi, none_i, none_d, ccs_status_ok, -1, -1, -1);
    expect_error("chaikin (valid)", pair2, semi, none_i, none_d, ccs_status_ok, -1, -1, -1, ccs_crease_chaikin);
    expect_error("crease_method 2", pair2, semi, none_i, none_d, ccs_status_invalid_argument, -1, -1, -1, 2);
    std::vector<int> sv(2, c);
    std::vector<double> vs(2, 10.0);
    expect_error("repeated sharp vertex", none_i, none_d, sv, vs, ccs_status_invalid_crease, -1, -1, c);
    sv[1] = e;
    vs[1] = -2.0;
    expect_error("negative vertex sharpness", none_i, none_d, sv, vs, ccs_status_invalid_crease, -1, -1, e);
    vs[1] = 3.0;
    expect_error("semi-sharp vertex (valid)", none_i, none_d, sv, vs, ccs_status_ok, -1, -1, -1);
}

}  // namespace

int main(int argc, char **argv) {
    std::setvbuf(stdout, 0, _IOLBF, 0);
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--debug-perturb") == 0) perturb = true;
        else if (std::strcmp(argv[i], "--quick") == 0) quick = true;
        else if (std::strcmp(argv[i], "--check-dart-normals") == 0) check_dart_normals = true;
        else if (std::strcmp(argv[i], "--no-check-dart-normals") == 0) check_dart_normals = false;
    }
    check_errors();
    int meshes = quick ? 0 : run_files();
    std::vector<Case> syn = synthetic();
    for (size_t i = 0; i < syn.size(); ++i)
        for (int ec = 0; ec < 2; ++ec) run_case(syn[i], ec == 0, 3);
    std::vector<Case> semi = synthetic_semi();
    for (size_t i = 0; i < semi.size(); ++i)
        for (int method = 0; method < 2; ++method)
            for (int ec = 0; ec < (closed(semi[i]) ? 1 : 2); ++ec)
                run_case(semi[i], ec == 0, semi_level(semi[i]), method);
    for (int k = 0; k < 2; ++k) {
        const Stats &S = g_stats[k];
        char what[160];
        if (k == 0)
            std::snprintf(what, sizeof what, "%d meshes + %d synthetic cases, %d runs (both boundary modes)", meshes,
                          (int)syn.size(), S.runs);
        else
            std::snprintf(what, sizeof what, "%d meshes (%d skipped) + %d synthetic cases, %d runs (both crease "
                          "methods and, unless closed, boundary modes)", g_semi_meshes, g_semi_skipped,
                          (int)semi.size(), S.runs);
        std::printf("test_osd_creases%s: %s, %d points (%d darts): max |dP|/diag %.2e, max normal angle %.2e rad "
                    "(%.2e where not checked), at darts against the 1-ring %.2e rad; OSD Limit at darts off by up to "
                    "%.2e of the diagonal; 1-ring at %d smooth vertices within %.2e of Limit and %.2e rad of its "
                    "tangents, at darts across levels %.2e\n",
                    k ? " semi-sharp" : "", what, S.points, S.darts, S.worst_p, S.worst_n, S.worst_n_unchecked,
                    S.worst_dart_n, S.worst_dart_osd, S.selfchecks, S.worst_selfcheck, S.worst_selfcheck_n,
                    S.worst_next_level);
    }
    std::printf("test_osd_creases: %d failures\n", failures);
    return failures || (!quick && (meshes < 10 || g_semi_meshes < 10)) ? 1 : 0;
}
