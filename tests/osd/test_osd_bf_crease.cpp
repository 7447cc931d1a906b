// The crease oracle (tests/oracle/bf_crease.c) against OpenSubdiv, with no
// ccsmooth call (issue 18): OpenSubdiv is the first oracle, bf_crease the
// second, and this test shows that they agree, so that the library's crease
// evaluator can later be checked against either.
//
// Cases: every manifold mesh of tests/data/meshes with `t crease` or
// `t corner` tags or a boundary (no holes, no hierarchical edits, no
// interior vertex of 2 faces), and synthetic disks (below). Each case runs in both crease methods
// (Sdc::Options::CREASE_UNIFORM, CREASE_CHAIKIN) and both boundary modes
// (VTX_BOUNDARY_EDGE_AND_CORNER, VTX_BOUNDARY_EDGE_ONLY), whatever the file's
// own creasemethod / interpolateboundary tags say. Uniform refinement to level
// L = ceil(max semi-sharp value) + 2 (at least 2), where no semi-sharp value
// is left; at every level 1..L, vertex by vertex (matched through the
// parent/child relations, no ordering assumed):
//   - positions: Far::PrimvarRefiner::Interpolate (double) against
//     bc_refine: 1e-12 x bounding-box diagonal;
//   - sharpness of every edge and vertex: equal (both are single precision);
//   - the vertex rule (smooth / dart / crease / corner): equal;
// and at level L the limit positions: PrimvarRefiner::Limit against
// bc_limit: 1e-12 x diagonal.
//
// --debug N sets bc_debug_flags (1: a wrong Chaikin weight, 2: no
// fractional blend) and must make the test fail (test_osd_bf_crease_fails).
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyLevel.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <string>
#include <vector>

#include "bf_crease.h"
#include "bruteforce.h"
#include "osd_common.h"

using namespace OpenSubdiv;

namespace {

struct Pt {
    double p[3];
    void Clear(void * = 0) { p[0] = p[1] = p[2] = 0; }
    void AddWithWeight(Pt const &s, double w) {
        p[0] += w * s.p[0]; p[1] += w * s.p[1]; p[2] += w * s.p[2];
    }
};

struct Case {
    std::string name;
    int nv;
    std::vector<double> pos;
    std::vector<int> sizes, verts;
    std::vector<int> cverts;       // pairs
    std::vector<float> csharp;
    std::vector<int> corners;
    std::vector<float> vsharp;
};

int failures = 0;
bool quick = false;
const char *only = 0;  // --only SUBSTRING: the cases whose name holds it  // --quick: only cases with L <= 5 (the must-fail test)
const double pos_tol = 1e-12, lim_tol = 1e-12;
double worst_ref = 0, worst_lim = 0, worst_sharp = 0;
int total_vertices = 0, total_limits = 0, runs = 0;

double dist3(const double *a, const double *b) {
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

const char *rule_name(int r) {
    switch (r) {
    case BC_RULE_SMOOTH: return "smooth";
    case BC_RULE_DART: return "dart";
    case BC_RULE_CREASE: return "crease";
    case BC_RULE_CORNER: return "corner";
    default: return "?";
    }
}

bool read_tags(const std::string &path, Case &c, unsigned &flags) {
    return ccs_osd::read_sharpness_tags(path, c.cverts, c.csharp, c.corners, c.vsharp, flags);
}

Far::TopologyRefiner *make_osd(const Case &c, int mode, int method) {
    Sdc::Options opts;
    opts.SetVtxBoundaryInterpolation(mode == BC_EDGE_AND_CORNER ? Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER
                                                               : Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    opts.SetCreasingMethod(method == BC_CREASE_CHAIKIN ? Sdc::Options::CREASE_CHAIKIN
                                                        : Sdc::Options::CREASE_UNIFORM);
    opts.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK);
    Far::TopologyDescriptor desc;
    desc.numVertices = c.nv;
    desc.numFaces = (int)c.sizes.size();
    desc.numVertsPerFace = &c.sizes[0];
    desc.vertIndicesPerFace = &c.verts[0];
    desc.numCreases = (int)c.csharp.size();
    desc.creaseVertexIndexPairs = c.csharp.empty() ? 0 : &c.cverts[0];
    desc.creaseWeights = c.csharp.empty() ? 0 : &c.csharp[0];
    desc.numCorners = (int)c.vsharp.size();
    desc.cornerVertexIndices = c.vsharp.empty() ? 0 : &c.corners[0];
    desc.cornerWeights = c.vsharp.empty() ? 0 : &c.vsharp[0];
    typedef Far::TopologyRefinerFactory<Far::TopologyDescriptor> Factory;
    return Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, opts));
}

int levels_for(const Case &c) {
    float mx = 0;
    for (size_t i = 0; i < c.csharp.size(); ++i)
        if (c.csharp[i] < 10.0f) mx = std::max(mx, c.csharp[i]);
    for (size_t i = 0; i < c.vsharp.size(); ++i)
        if (c.vsharp[i] < 10.0f) mx = std::max(mx, c.vsharp[i]);
    return std::max(2, (int)std::ceil(mx) + 2);
}

// Checks level k of the oracle (m) against OpenSubdiv's (lev, pts) with the
// vertex map vmap (oracle -> OpenSubdiv). Returns the number of bad items.
int compare_level(const Case &c, const char *tag, int k, const bc_mesh &m, const Far::TopologyLevel &lev,
                  const std::vector<Pt> &pts, const std::vector<int> &vmap, double diag, double &w_ref,
                  float &w_sh) {
    int bad = 0;
    for (int v = 0; v < m.nv; ++v) {
        if (m.vfofs[v + 1] == m.vfofs[v]) continue;  // in no face
        int o = vmap[v];
        double e = dist3(m.pos + 3 * v, pts[o].p) / diag;
        w_ref = std::max(w_ref, e);
        float ds = std::fabs(m.vsharp[v] - lev.GetVertexSharpness(o));
        w_sh = std::max(w_sh, ds);
        int r = bc_vertex_rule(&m, v), orr = (int)lev.GetVertexRule(o);
        if (!(e <= pos_tol) || ds != 0.0f || r != orr) {
            if (bad++ < 4)
                std::printf("  %s %s level %d vertex %d: osd (%.15g %.15g %.15g) sharp %.9g %s; oracle "
                            "(%.15g %.15g %.15g) sharp %.9g %s (rel %.3g)\n",
                            c.name.c_str(), tag, k, v, pts[o].p[0], pts[o].p[1], pts[o].p[2],
                            lev.GetVertexSharpness(o), rule_name(orr), m.pos[3 * v], m.pos[3 * v + 1],
                            m.pos[3 * v + 2], m.vsharp[v], rule_name(r), e);
        }
    }
    ++total_vertices;
    for (int e = 0; e < m.ne; ++e) {
        Far::Index oe = lev.FindEdge(vmap[m.ev[2 * e]], vmap[m.ev[2 * e + 1]]);
        if (oe < 0) {
            if (bad++ < 4) std::printf("  %s %s level %d: edge %d missing in OpenSubdiv\n", c.name.c_str(), tag, k, e);
            continue;
        }
        float ds = std::fabs(m.esharp[e] - lev.GetEdgeSharpness(oe));
        w_sh = std::max(w_sh, ds);
        if (ds != 0.0f && bad++ < 4)
            std::printf("  %s %s level %d edge %d-%d: sharpness osd %.9g oracle %.9g\n", c.name.c_str(), tag, k,
                        m.ev[2 * e], m.ev[2 * e + 1], lev.GetEdgeSharpness(oe), m.esharp[e]);
    }
    return bad;
}

void run_case(const Case &c, int mode, int method) {
    const char *tag_m = method == BC_CREASE_CHAIKIN ? "chaikin" : "uniform";
    const char *tag_b = mode == BC_EDGE_AND_CORNER ? "edge+corner" : "edge-only";
    char tag[64];
    std::snprintf(tag, sizeof tag, "%s/%s", tag_m, tag_b);
    int nf = (int)c.sizes.size();
    // bounding box diagonal of the used vertices
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (size_t i = 0; i < c.verts.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], c.pos[3 * c.verts[i] + k]);
            hi[k] = std::max(hi[k], c.pos[3 * c.verts[i] + k]);
        }
    double diag = dist3(lo, hi);
    bc_mesh m0;
    unsigned probs = 0;
    char err[256];
    if (bc_mesh_build(&m0, c.nv, &c.pos[0], nf, &c.sizes[0], &c.verts[0], (int)c.csharp.size(),
                      c.csharp.empty() ? 0 : &c.cverts[0], c.csharp.empty() ? 0 : &c.csharp[0],
                      (int)c.vsharp.size(), c.vsharp.empty() ? 0 : &c.corners[0],
                      c.vsharp.empty() ? 0 : &c.vsharp[0], mode, method, &probs, err, sizeof err)) {
        std::printf("%s: oracle rejects: %s\n", c.name.c_str(), err);
        ++failures;
        return;
    }
    if (probs & BC_BAD_NO_EDGE) std::printf("  %s: note: %s (ignored, as OpenSubdiv does)\n", c.name.c_str(), err);
    int L = levels_for(c);
    double faces_at_L = (double)m0.fofs[nf] * std::pow(4.0, L - 1);
    if ((quick && L > 5) || faces_at_L > 6e6) {
        if (!quick) std::printf("%-28s %-19s L=%d skipped (%.3g faces at level L)\n", c.name.c_str(), tag, L, faces_at_L);
        bc_mesh_free(&m0);
        return;
    }
    Far::TopologyRefiner *ref = make_osd(c, mode, method);
    if (!ref) {
        std::printf("%s: OpenSubdiv refiner failed\n", c.name.c_str());
        ++failures;
        bc_mesh_free(&m0);
        return;
    }
    Far::TopologyRefiner::UniformOptions uo(L);
    uo.fullTopologyInLastLevel = true;
    ref->RefineUniform(uo);
    std::vector<Pt> all(ref->GetNumVerticesTotal());
    for (int i = 0; i < c.nv; ++i)
        for (int k = 0; k < 3; ++k) all[i].p[k] = c.pos[3 * i + k];
    Far::PrimvarRefinerReal<double> pr(*ref);
    std::vector<Pt *> lvl(L + 1);
    lvl[0] = &all[0];
    for (int k = 1; k <= L; ++k) {
        lvl[k] = lvl[k - 1] + ref->GetLevel(k - 1).GetNumVertices();
        pr.Interpolate(k, lvl[k - 1], lvl[k]);
    }
    // level 0: identity maps
    std::vector<int> vmap(c.nv), fmap(nf), emap(m0.ne);
    for (int v = 0; v < c.nv; ++v) vmap[v] = v;
    for (int f = 0; f < nf; ++f) fmap[f] = f;
    double w_ref = 0, w_lim = 0;
    float w_sh = 0;
    int bad = 0;
    bc_mesh cur = m0, nxt;
    {
        const Far::TopologyLevel &l0 = ref->GetLevel(0);
        std::vector<Pt> p0(lvl[0], lvl[0] + c.nv);
        bad += compare_level(c, tag, 0, cur, l0, p0, vmap, diag, w_ref, w_sh);
    }
    for (int k = 1; k <= L && !bad; ++k) {
        const Far::TopologyLevel &pl = ref->GetLevel(k - 1), &cl = ref->GetLevel(k);
        if (bc_refine(&cur, &nxt)) {
            std::printf("%s: oracle refinement failed\n", c.name.c_str());
            ++bad;
            break;
        }
        std::vector<int> cv(nxt.nv), cf(nxt.nf);
        for (int e = 0; e < cur.ne; ++e) emap[e] = pl.FindEdge(vmap[cur.ev[2 * e]], vmap[cur.ev[2 * e + 1]]);
        for (int f = 0; f < cur.nf; ++f) cv[f] = pl.GetFaceChildVertex(fmap[f]);
        for (int e = 0; e < cur.ne; ++e) cv[cur.nf + e] = emap[e] < 0 ? -1 : pl.GetEdgeChildVertex(emap[e]);
        for (int v = 0; v < cur.nv; ++v) cv[cur.nf + cur.ne + v] = pl.GetVertexChildVertex(vmap[v]);
        for (int i = 0; i < nxt.nv; ++i)
            if (cv[i] < 0) {
                std::printf("%s: vertex map failed at level %d\n", c.name.c_str(), k);
                ++bad;
                break;
            }
        if (bad) {
            bc_mesh_free(&nxt);
            break;
        }
        // child face at corner j of oracle face f: the OpenSubdiv child face of
        // fmap[f] holding the child vertex of that corner's vertex
        for (int f = 0; f < cur.nf && !bad; ++f) {
            Far::ConstIndexArray kids = pl.GetFaceChildFaces(fmap[f]);
            for (int i = cur.fofs[f]; i < cur.fofs[f + 1]; ++i) {
                int want = cv[cur.nf + cur.ne + cur.fv[i]], found = -1;
                for (int q = 0; q < kids.size() && found < 0; ++q) {
                    Far::ConstIndexArray kv = cl.GetFaceVertices(kids[q]);
                    for (int t = 0; t < kv.size(); ++t)
                        if (kv[t] == want) found = kids[q];
                }
                if (found < 0) {
                    std::printf("%s: face map failed at level %d\n", c.name.c_str(), k);
                    ++bad;
                    break;
                }
                cf[i] = found;
            }
        }
        bc_mesh_free(&cur);
        cur = nxt;
        vmap.swap(cv);
        fmap.swap(cf);
        emap.assign(cur.ne, -1);
        if (bad) break;
        std::vector<Pt> pk(lvl[k], lvl[k] + cl.GetNumVertices());
        bad += compare_level(c, tag, k, cur, cl, pk, vmap, diag, w_ref, w_sh);
    }
    int nlim = 0;
    if (!bad) {
        const Far::TopologyLevel &ll = ref->GetLevel(L);
        std::vector<Pt> src(lvl[L], lvl[L] + ll.GetNumVertices()), lp(ll.GetNumVertices());
        pr.Limit(src, lp);
        std::vector<double> mine(3 * (size_t)cur.nv);
        if (bc_limit(&cur, &mine[0])) {
            std::printf("%s %s: oracle limit failed at level %d (semi-sharp left: %d)\n", c.name.c_str(), tag, L,
                        bc_has_semisharp(&cur));
            ++bad;
        } else {
            for (int v = 0; v < cur.nv; ++v) {
                if (cur.vfofs[v + 1] == cur.vfofs[v]) continue;
                double e = dist3(&mine[3 * v], lp[vmap[v]].p) / diag;
                w_lim = std::max(w_lim, e);
                ++nlim;
                if (!(e <= lim_tol) && bad++ < 4)
                    std::printf("  %s %s limit vertex %d [%s]: osd (%.15g %.15g %.15g) oracle (%.15g %.15g %.15g)\n",
                                c.name.c_str(), tag, v, rule_name(bc_vertex_rule(&cur, v)), lp[vmap[v]].p[0],
                                lp[vmap[v]].p[1], lp[vmap[v]].p[2], mine[3 * v], mine[3 * v + 1], mine[3 * v + 2]);
            }
        }
    }
    failures += bad;
    total_limits += nlim;
    ++runs;
    worst_ref = std::max(worst_ref, w_ref);
    worst_lim = std::max(worst_lim, w_lim);
    worst_sharp = std::max(worst_sharp, (double)w_sh);
    long rss = 0;
    if (FILE *st = std::fopen("/proc/self/statm", "r")) {
        long a;
        if (std::fscanf(st, "%ld %ld", &a, &rss) != 2) rss = 0;
        std::fclose(st);
    }
    std::printf("%-28s %-19s L=%d %8d vertices: max rel |refined| %.2e |limit| %.2e  |sharpness| %.1e rss %ld MB%s\n",
                c.name.c_str(), tag, L, cur.nv, w_ref, w_lim, (double)w_sh, rss * 4 / 1024, bad ? "  FAIL" : "");
    bc_mesh_free(&cur);
    delete ref;
}

// A disk of n sectors, each an s x s grid of quads, around a centre vertex
// of valence n (n = 4: a regular grid); a smooth bump in z. Vertex (k, i, j)
// of sector k sits at i e_k + j e_{k+1}; spoke k is the line i e_k.
struct Disk {
    int n, s;
    Case c;
    std::vector<int> id;  // canonical (k, i, j) -> vertex
    int key(int k, int i, int j) const {
        k %= n;
        if (i == 0 && j == 0) return 0;
        if (i == 0) { k = (k + 1) % n; i = j; j = 0; }  // j e_{k+1} is on spoke k+1
        return (k * (s + 1) + i) * (s + 1) + j;
    }
    int at(int k, int i, int j) const { return id[key(k, i, j)]; }
};

Disk make_disk(int n, int s, const std::string &name) {
    Disk d;
    d.n = n;
    d.s = s;
    d.c.name = name;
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
                d.c.sizes.push_back(4);
                d.c.verts.push_back(d.at(k, i, j));
                d.c.verts.push_back(d.at(k, i + 1, j));
                d.c.verts.push_back(d.at(k, i + 1, j + 1));
                d.c.verts.push_back(d.at(k, i, j + 1));
            }
    return d;
}

// Renumbers the vertices of a case backwards (v -> nv - 1 - v): the
// oracle's edge order around a vertex follows the numbering, OpenSubdiv's
// follows the faces, so float sums of sharpness meet in other orders.
Case reversed(const Case &c, const std::string &name) {
    Case r = c;
    r.name = name;
    for (int v = 0; v < c.nv; ++v)
        for (int k = 0; k < 3; ++k) r.pos[3 * (c.nv - 1 - v) + k] = c.pos[3 * v + k];
    for (size_t i = 0; i < r.verts.size(); ++i) r.verts[i] = c.nv - 1 - c.verts[i];
    for (size_t i = 0; i < r.cverts.size(); ++i) r.cverts[i] = c.nv - 1 - c.cverts[i];
    for (size_t i = 0; i < r.corners.size(); ++i) r.corners[i] = c.nv - 1 - c.corners[i];
    return r;
}

// A deterministic shuffle of a case: vertex numbers, face order and each
// face's first corner (so every vertex's first face and edge change).
Case shuffled(const Case &c, const std::string &name, unsigned seed) {
    Case r = c;
    r.name = name;
    unsigned st = seed;
    std::vector<int> perm(c.nv);
    for (int v = 0; v < c.nv; ++v) perm[v] = v;
    for (int v = c.nv - 1; v > 0; --v) {
        st = st * 1103515245u + 12345u;
        std::swap(perm[v], perm[(int)((st >> 8) % (unsigned)(v + 1))]);
    }
    for (int v = 0; v < c.nv; ++v)
        for (int k = 0; k < 3; ++k) r.pos[3 * perm[v] + k] = c.pos[3 * v + k];
    int nf = (int)c.sizes.size();
    std::vector<int> first(nf + 1, 0), forder(nf);
    for (int f = 0; f < nf; ++f) {
        first[f + 1] = first[f] + c.sizes[f];
        forder[f] = f;
    }
    for (int f = nf - 1; f > 0; --f) {
        st = st * 1103515245u + 12345u;
        std::swap(forder[f], forder[(int)((st >> 8) % (unsigned)(f + 1))]);
    }
    r.sizes.clear();
    r.verts.clear();
    for (int q = 0; q < nf; ++q) {
        int f = forder[q], n = c.sizes[f];
        st = st * 1103515245u + 12345u;
        int rot = (int)((st >> 8) % (unsigned)n);
        r.sizes.push_back(n);
        for (int k = 0; k < n; ++k) r.verts.push_back(perm[c.verts[first[f] + (k + rot) % n]]);
    }
    for (size_t i = 0; i < r.cverts.size(); ++i) r.cverts[i] = perm[c.cverts[i]];
    for (size_t i = 0; i < r.corners.size(); ++i) r.corners[i] = perm[c.corners[i]];
    return r;
}

// Tags spoke k from ring a to ring b with sharpness sh.
void tag_spoke(Disk &d, int k, int a, int b, float sh) {
    for (int i = a; i < b; ++i) {
        d.c.cverts.push_back(d.at(k, i, 0));
        d.c.cverts.push_back(d.at(k, i + 1, 0));
        d.c.csharp.push_back(sh);
    }
}

void run_all(const Case &c) {
    if (only && c.name.find(only) == std::string::npos) return;
    for (int method = 0; method < 2; ++method)
        for (int mode = 0; mode < 2; ++mode) run_case(c, mode, method);
}

std::vector<Case> synthetic() {
    std::vector<Case> out;
    const float semis[4] = {0.5f, 1.0f, 2.5f, 5.0f};
    for (int q = 0; q < 4; ++q) {
        // a semi-sharp line across a regular grid (boundary to boundary)
        char nm[64];
        std::snprintf(nm, sizeof nm, "syn_line_s%g", semis[q]);
        Disk d = make_disk(4, 3, nm);
        tag_spoke(d, 0, 0, 3, semis[q]);
        tag_spoke(d, 2, 0, 3, semis[q]);
        out.push_back(d.c);
        // a semi-sharp segment ending inside (darts at both ends)
        std::snprintf(nm, sizeof nm, "syn_segment_s%g", semis[q]);
        Disk e = make_disk(4, 3, nm);
        tag_spoke(e, 0, 0, 2, semis[q]);
        tag_spoke(e, 2, 0, 1, semis[q]);
        out.push_back(e.c);
    }
    {   // a dart: one sharp edge in a regular grid, infinite and semi-sharp
        Disk d = make_disk(4, 3, "syn_dart_inf");
        tag_spoke(d, 1, 0, 1, 10.0f);
        out.push_back(d.c);
        Disk e = make_disk(4, 3, "syn_dart_s1.5");
        tag_spoke(e, 1, 1, 2, 1.5f);
        out.push_back(e.c);
    }
    {   // vertex sharpness: regular centre, valence-5 centre, on a crease
        Disk d = make_disk(4, 3, "syn_vertex_s1.5");
        d.c.corners.push_back(d.at(0, 0, 0));
        d.c.vsharp.push_back(1.5f);
        out.push_back(d.c);
        Disk e = make_disk(5, 3, "syn_vertex_v5_s0.5");
        e.c.corners.push_back(e.at(0, 0, 0));
        e.c.vsharp.push_back(0.5f);
        e.c.corners.push_back(e.at(2, 1, 1));
        e.c.vsharp.push_back(2.25f);
        out.push_back(e.c);
        Disk f = make_disk(5, 3, "syn_vertex_on_crease");
        tag_spoke(f, 0, 0, 3, 10.0f);
        tag_spoke(f, 2, 0, 3, 10.0f);
        f.c.corners.push_back(f.at(0, 0, 0));
        f.c.vsharp.push_back(1.25f);
        out.push_back(f.c);
    }
    {   // a crease ending at an extraordinary vertex (a dart there)
        Disk d = make_disk(5, 3, "syn_end_at_ev_inf");
        tag_spoke(d, 0, 0, 3, 10.0f);
        out.push_back(d.c);
        Disk e = make_disk(3, 3, "syn_end_at_v3_s2.5");
        tag_spoke(e, 1, 0, 3, 2.5f);
        out.push_back(e.c);
    }
    {   // crease vertices of valence 5, 3 and 6
        Disk d = make_disk(5, 3, "syn_crease_v5_inf");
        tag_spoke(d, 0, 0, 3, 10.0f);
        tag_spoke(d, 2, 0, 3, 10.0f);
        out.push_back(d.c);
        Disk e = make_disk(5, 3, "syn_crease_v5_s3");
        tag_spoke(e, 1, 0, 3, 3.0f);
        tag_spoke(e, 4, 0, 3, 3.0f);
        out.push_back(e.c);
        Disk f = make_disk(3, 3, "syn_crease_v3_s1.75");
        tag_spoke(f, 0, 0, 3, 1.75f);
        tag_spoke(f, 1, 0, 3, 1.75f);
        out.push_back(f.c);
        Disk g = make_disk(6, 2, "syn_crease_v6_mixed");
        tag_spoke(g, 0, 0, 2, 10.0f);
        tag_spoke(g, 3, 0, 2, 2.5f);
        out.push_back(g.c);
    }
    {   // Chaikin's averaging: sharpness varying along a crease and three
        // semi-sharp edges at one vertex (also an edge of sharpness > 1
        // whose halves both decay to 0 under Chaikin)
        Disk d = make_disk(4, 3, "syn_chaikin_varying");
        tag_spoke(d, 0, 0, 1, 3.0f);
        tag_spoke(d, 0, 1, 2, 1.0f);
        tag_spoke(d, 0, 2, 3, 0.5f);
        tag_spoke(d, 2, 0, 3, 2.0f);
        out.push_back(d.c);
        Disk e = make_disk(5, 3, "syn_chaikin_three");
        tag_spoke(e, 0, 0, 3, 1.25f);
        tag_spoke(e, 1, 0, 2, 0.25f);
        tag_spoke(e, 3, 0, 3, 2.5f);
        out.push_back(e.c);
        Disk g = make_disk(4, 2, "syn_chaikin_grows");  // 0.75 next to 5: 0.8125
        tag_spoke(g, 0, 0, 1, 5.0f);
        tag_spoke(g, 0, 1, 2, 0.75f);
        tag_spoke(g, 2, 0, 1, 0.75f);
        out.push_back(g.c);
        Disk h = make_disk(5, 2, "syn_chaikin_float_sums");  // non-dyadic values: float sums
        tag_spoke(h, 0, 0, 2, 0.3f);
        tag_spoke(h, 1, 0, 2, 2.2f);
        tag_spoke(h, 2, 0, 1, 0.7f);
        tag_spoke(h, 3, 0, 2, 0.6f);
        tag_spoke(h, 4, 0, 1, 1.1f);
        out.push_back(h.c);
        out.push_back(reversed(h.c, "syn_chaikin_float_sums_rev"));
        out.push_back(shuffled(h.c, "syn_chaikin_float_sums_shuf1", 1u));
        out.push_back(shuffled(h.c, "syn_chaikin_float_sums_shuf2", 2u));
        Disk h2 = make_disk(6, 2, "syn_uniform_float_blend");  // 4 decaying values at a corner
        tag_spoke(h2, 0, 0, 1, 0.3f);
        tag_spoke(h2, 1, 0, 1, 0.7f);
        tag_spoke(h2, 2, 0, 1, 0.6f);
        tag_spoke(h2, 4, 0, 1, 0.9f);
        h2.c.corners.push_back(h2.at(0, 0, 0));
        h2.c.vsharp.push_back(0.35f);
        out.push_back(shuffled(h2.c, "syn_uniform_float_blend_shuf", 3u));
        out.push_back(h2.c);
        Disk f = make_disk(4, 2, "syn_chaikin_decay_gt1");
        tag_spoke(f, 0, 0, 1, 1.125f);
        tag_spoke(f, 1, 0, 1, 0.25f);
        tag_spoke(f, 2, 0, 1, 0.25f);
        out.push_back(f.c);
    }
    {   // a corner of a semi-sharp boundary-meeting crease: sharp edge into a
        // boundary vertex (3 sharp edges) and a tag on a boundary edge
        Disk d = make_disk(4, 2, "syn_boundary_tags");
        tag_spoke(d, 1, 1, 2, 0.5f);   // on the boundary: made infinite
        d.c.corners.push_back(d.at(0, 2, 2));
        d.c.vsharp.push_back(0.75f);   // a boundary corner: made infinite in edge+corner
        tag_spoke(d, 3, 0, 2, 1.5f);
        out.push_back(d.c);
    }
    {   // sharpness >= 10 is infinite (12 and 10 alike; 2.75 semi-sharp), on
        // edges and on a vertex
        Disk d = make_disk(5, 3, "syn_sharpness_ge10");
        tag_spoke(d, 0, 0, 3, 12.0f);
        tag_spoke(d, 2, 0, 3, 10.0f);
        tag_spoke(d, 3, 1, 2, 2.75f);
        d.c.corners.push_back(d.at(1, 1, 1));
        d.c.vsharp.push_back(25.0f);
        out.push_back(d.c);
    }
    {   // a crease tag on a pair that is no edge (a quad's diagonal) and a
        // repeated tag on one edge (the later value holds)
        Disk d = make_disk(4, 2, "syn_tag_not_an_edge");
        d.c.cverts.push_back(d.at(0, 0, 0));
        d.c.cverts.push_back(d.at(0, 1, 1));
        d.c.csharp.push_back(2.0f);
        tag_spoke(d, 1, 0, 1, 3.0f);
        tag_spoke(d, 1, 0, 1, 1.5f);
        out.push_back(d.c);
    }
    return out;
}

}  // namespace

int main(int argc, char **argv) {
    std::setvbuf(stdout, 0, _IOLBF, 0);
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--debug") == 0) bc_debug_flags = std::atoi(argv[i + 1]);
        else if (std::strcmp(argv[i], "--only") == 0) only = argv[i + 1];
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    std::string dir = std::string(CCS_DATA_DIR) + "/meshes";
    const std::vector<std::string> names = ccs_osd::obj_names(dir);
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
            std::printf("%s: cannot read\n", names[i].c_str());
            ++failures;
            continue;
        }
        c.nv = nv;
        c.pos.assign(pos, pos + 3 * nv);
        c.sizes.assign(sizes, sizes + nf);
        int total = 0;
        for (int f = 0; f < nf; ++f) total += sizes[f];
        c.verts.assign(verts, verts + total);
        std::free(pos);
        std::free(sizes);
        std::free(verts);
        if (flags) {
            if (!c.csharp.empty() || !c.vsharp.empty())
                std::printf("%-28s skipped (%s)\n", c.name.c_str(), flags & 1 ? "hole" : "hierarchical edit");
            continue;
        }
        bc_mesh probe;
        unsigned probs = 0;
        if (bc_mesh_build(&probe, c.nv, &c.pos[0], nf, &c.sizes[0], &c.verts[0], 0, 0, 0, 0, 0, 0, 0, 0, &probs,
                          err, sizeof err)) {
            std::printf("%-28s skipped (%s)\n", c.name.c_str(), err);
            continue;
        }
        bool open = false;
        for (int e = 0; e < probe.ne; ++e) open |= probe.enf[e] == 1;
        bc_mesh_free(&probe);
        if (c.csharp.empty() && c.vsharp.empty() && !open) continue;  // smooth closed: test_osd_limit
        if (only && c.name.find(only) == std::string::npos) continue;
        run_all(c);
        ++meshes;
    }
    std::vector<Case> syn = synthetic();
    for (size_t i = 0; i < syn.size(); ++i) run_all(syn[i]);
    std::printf("test_osd_bf_crease: %d meshes + %d synthetic cases, %d runs (2 methods x 2 boundary modes): "
                "worst rel |refined| %.2e, |limit| %.2e (%d limit points), |sharpness| %.1e; %d bad items\n",
                meshes, (int)syn.size(), runs, worst_ref, worst_lim, total_limits, worst_sharp, failures);
    return failures || (!quick && !only && meshes < 20) ? 1 : 0;
}
