// Suite 'cli': `ccsmooth tessellate` on the example cage and closed
// OpenSubdiv shapes, read back through tinygltf and checked against the
// library and against the tool's own tessellator run in-process:
//   - the file holds exactly the tessellator's vertices and triangles;
//   - every position and normal equals ccs_surface_evaluate at the sample
//     the point was evaluated at (float of the double, bit for bit);
//   - every triangle corner also lies on the surface at its own face's
//     (u,v) (shared edges are parametrised alike from both sides);
//   - after welding bit-identical positions, every edge is used by exactly
//     two triangles in opposite directions, no triangle is degenerate, the
//     Euler characteristic equals the input's and the orientation (signed
//     volume) matches the input's;
//   - open meshes (both --boundary modes, and the OBJ's tag): the same,
//     except that the edges of one triangle are exactly those along the
//     mesh boundary: each lies on a ptex side over a boundary edge of the
//     control mesh, they cover every boundary edge once (parameter lengths
//     sum to 1), and their vertices lie on the limit boundary curve, the
//     cubic B-spline of the boundary polygon (phantom end points 2V - W at
//     corners), computed here from the control points;
//   - vertices are split only where TEXCOORD_0 differs (normals bit-equal),
//     or by normal along `t crease` edges, where each triangle corner's
//     normal is N in its own face (that side's, to 1e-6);
//   - normals are unit and agree with area-weighted normals of the output
//     (along creases, of the triangles on the vertex's side);
//   - adaptive mode keeps the chord error (the surface's height over each
//     triangle's plane at its edge midpoints and centroid) below the
//     tolerance;
//   - indices are uint16 exactly when the vertex count allows;
//   - the output does not depend on --threads.
// Usage: test_cli_tessellate PATH/TO/ccsmooth
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_map>

#include "ccsmooth.h"
#include "cli_test_util.h"
#include "gltf_load.h"
#include "surface_loader.h"
#include "tessellator.h"

using namespace clitest;

namespace {

// Sides of ptex faces that lie on an infinitely sharp crease edge (where
// the tool splits vertices; semi-sharp creases are smooth in the limit):
// (ptex face, side) with side
// 0 v = 0, 1 u = 1, 2 v = 1, 3 u = 0 (a quad's edges 01, 12, 23, 30; an
// n-gon's sub-face k has its half of edge k,k+1 at v = 0 and of k-1,k at
// u = 0).
std::vector<std::pair<int, int>> crease_ptex_sides(const ccs_obj &o, const ccs_cli::TagPlan &tags)
{
    std::vector<std::pair<int, int>> creased, out;
    const std::vector<int> sharp = ccs_cli::infinite_crease_vertices(tags);
    for (size_t i = 0; i + 1 < sharp.size(); i += 2)
        creased.emplace_back(std::min(sharp[i], sharp[i + 1]), std::max(sharp[i], sharp[i + 1]));
    std::sort(creased.begin(), creased.end());
    auto is_crease = [&](int a, int b) {
        return std::binary_search(creased.begin(), creased.end(), std::make_pair(std::min(a, b), std::max(a, b)));
    };
    for (int f = 0, at = 0, ptex = 0; f < o.face_count; at += o.face_sizes[f], ++f) {
        const int n = o.face_sizes[f];
        const int *fv = &o.face_vertices[at];
        if (n == 4) {
            for (int k = 0; k < 4; ++k)
                if (is_crease(fv[k], fv[(k + 1) % 4])) out.emplace_back(ptex, k);
            ++ptex;
            continue;
        }
        for (int k = 0; k < n; ++k, ++ptex) {
            if (is_crease(fv[k], fv[(k + 1) % n])) out.emplace_back(ptex, 0);
            if (is_crease(fv[(k + n - 1) % n], fv[k])) out.emplace_back(ptex, 3);
        }
    }
    return out;
}

bool on_crease(const std::vector<std::pair<int, int>> &sides, const ccs_sample &q)
{
    for (const auto &s : sides)
        if (s.first == q.face && ((s.second == 0 && q.v == 0) || (s.second == 1 && q.u == 1) ||
                                  (s.second == 2 && q.v == 1) || (s.second == 3 && q.u == 0)))
            return true;
    return false;
}

std::string g_tool;

struct Mode {
    std::string label;
    std::vector<std::string> args;  // tool options
    std::string ext;                // ".glb" or ".gltf"
    int level = 3;
    double tolerance_fraction = 0;  // of the bounding box diagonal
    bool ptex_uv = false;
    bool cc = false;
    bool tuned = false;
};

double bbox_diagonal(const ccs_obj &o)
{
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < o.vertex_count; ++i)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], o.positions[3 * i + c]);
            hi[c] = std::max(hi[c], o.positions[3 * i + c]);
        }
    return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                     (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

// Euler characteristic, signed volume and boundary edges of the control
// mesh.
void control_mesh_stats(const ccs_obj &o, long long *euler, double *volume, long long *boundary_edges)
{
    std::unordered_map<uint64_t, int> edges;
    std::vector<char> used(static_cast<size_t>(o.vertex_count), 0);
    double vol = 0;
    for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f], ++f) {
        int n = o.face_sizes[f];
        const double *p0 = &o.positions[3 * o.face_vertices[at]];
        for (int k = 0; k < n; ++k) {
            int a = o.face_vertices[at + k], b = o.face_vertices[at + (k + 1) % n];
            used[static_cast<size_t>(a)] = 1;
            uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
            edges[key]++;
            if (k >= 1 && k + 1 < n) {
                const double *p1 = &o.positions[3 * a], *p2 = &o.positions[3 * b];
                vol += (p0[0] * (p1[1] * p2[2] - p1[2] * p2[1]) - p0[1] * (p1[0] * p2[2] - p1[2] * p2[0]) +
                        p0[2] * (p1[0] * p2[1] - p1[1] * p2[0])) / 6;
            }
        }
    }
    long long v = std::count(used.begin(), used.end(), 1);
    *euler = v - static_cast<long long>(edges.size()) + o.face_count;
    *volume = vol;
    *boundary_edges = 0;
    for (const auto &kv : edges) *boundary_edges += kv.second == 1;
}

// The limit boundary of an open control mesh, from its control points
// alone: boundary edge x -> y (in its face's winding) is the uniform cubic
// B-spline segment of (p, x, y, q), p and q its neighbours along the
// boundary, replaced by the phantom points 2x - y, 2y - x at corners
// (`t corner` vertices of sharpness >= 10, the last tag of a vertex
// holding; with edge-and-corner also the boundary vertices of one face). A
// semi-sharp vertex (0 < s < 10) makes the curve near it neither the
// corner's nor the smooth one: near_semi_sharp names the segments it
// reaches, which are not compared.
class BoundaryCurves {
public:
    BoundaryCurves(const ccs_obj &o, int boundary) : o_(o)
    {
        std::unordered_map<uint64_t, int> uses;
        std::vector<int> faces(static_cast<size_t>(o.vertex_count), 0);
        for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f], ++f)
            for (int k = 0; k < o.face_sizes[f]; ++k) {
                int a = o.face_vertices[at + k], b = o.face_vertices[at + (k + 1) % o.face_sizes[f]];
                uses[key(std::min(a, b), std::max(a, b))]++;
                faces[static_cast<size_t>(a)]++;
            }
        std::vector<int> next(static_cast<size_t>(o.vertex_count), -1), prev(next);
        for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f], ++f)
            for (int k = 0; k < o.face_sizes[f]; ++k) {
                int a = o.face_vertices[at + k], b = o.face_vertices[at + (k + 1) % o.face_sizes[f]];
                if (uses[key(std::min(a, b), std::max(a, b))] != 1) continue;
                next[static_cast<size_t>(a)] = b;
                prev[static_cast<size_t>(b)] = a;
                edges_.push_back(key(a, b));
            }
        corner_.assign(static_cast<size_t>(o.vertex_count), 0);
        semi_.assign(static_cast<size_t>(o.vertex_count), 0);
        for (int i = 0; i < o.corner_count; ++i) {
            const double sharp = o.corner_sharpness[i];
            corner_[static_cast<size_t>(o.corner_vertices[i])] = sharp >= CCS_SHARPNESS_INFINITE;
            semi_[static_cast<size_t>(o.corner_vertices[i])] = sharp > 0 && sharp < CCS_SHARPNESS_INFINITE;
        }
        for (int v = 0; v < o.vertex_count; ++v)
            if (boundary == ccs_boundary_edge_and_corner && next[static_cast<size_t>(v)] >= 0 &&
                faces[static_cast<size_t>(v)] == 1)
                corner_[static_cast<size_t>(v)] = 1;
        for (int v = 0; v < o.vertex_count; ++v)
            if (corner_[static_cast<size_t>(v)]) semi_[static_cast<size_t>(v)] = 0;  // a corner anyway
        for (uint64_t e : edges_) {
            int x = static_cast<int>(e >> 32), y = static_cast<int>(e & 0xffffffffu);
            seg_[e] = {prev[static_cast<size_t>(x)], x, y, next[static_cast<size_t>(y)]};
        }
    }
    static uint64_t key(int a, int b) { return (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b); }
    const std::vector<uint64_t> &edges() const { return edges_; }
    bool is_boundary(int x, int y) const { return seg_.count(key(x, y)) != 0; }
    bool is_corner(int v) const { return corner_[static_cast<size_t>(v)] != 0; }
    // A semi-sharp vertex among the segment's four control points.
    bool near_semi_sharp(int x, int y) const
    {
        for (int v : seg_.at(key(x, y)))
            if (v >= 0 && semi_[static_cast<size_t>(v)]) return true;
        return false;
    }
    // The curve of boundary edge x -> y at parameter s in [0,1] from x.
    void point(int x, int y, double s, double out[3]) const
    {
        const std::array<int, 4> &c = seg_.at(key(x, y));
        const double *X = pos(x), *Y = pos(y);
        const double b[4] = {(1 - s) * (1 - s) * (1 - s) / 6, (3 * s * s * s - 6 * s * s + 4) / 6,
                             (-3 * s * s * s + 3 * s * s + 3 * s + 1) / 6, s * s * s / 6};
        for (int i = 0; i < 3; ++i) {
            double p = is_corner(x) ? 2 * X[i] - Y[i] : pos(c[0])[i];
            double q = is_corner(y) ? 2 * Y[i] - X[i] : pos(c[3])[i];
            out[i] = b[0] * p + b[1] * X[i] + b[2] * Y[i] + b[3] * q;
        }
    }

private:
    const double *pos(int v) const { return &o_.positions[3 * static_cast<size_t>(v)]; }
    const ccs_obj &o_;
    std::vector<uint64_t> edges_;
    std::unordered_map<uint64_t, std::array<int, 4>> seg_;
    std::vector<char> corner_, semi_;
};

// The control edge x -> y (in its face's winding) under the ptex side that
// holds the tessellation edge (u0,v0)-(u1,v1) of ptex face `ptex`, and the
// edge's parameters s0, s1 there; false when the two points share no side
// or the side is an n-gon's inner edge.
bool control_edge_of(const ccs_obj &o, const std::vector<int> &offset, const ccs_surface *surface, int ptex,
                     const double *uv0, const double *uv1, int *x, int *y, double *s0, double *s1)
{
    const int base = ccs_surface_ptex_base_face(surface, ptex);
    const int sub = ptex - ccs_surface_ptex_first(surface, base);
    const int n = o.face_sizes[base];
    const int *fv = &o.face_vertices[offset[static_cast<size_t>(base)]];
    int side;
    if (uv0[1] == 0 && uv1[1] == 0) side = 0;       // v = 0, along u
    else if (uv0[0] == 1 && uv1[0] == 1) side = 1;  // u = 1, along v
    else if (uv0[1] == 1 && uv1[1] == 1) side = 2;  // v = 1, along u
    else if (uv0[0] == 0 && uv1[0] == 0) side = 3;  // u = 0, along v
    else return false;
    double t0 = side == 0 || side == 2 ? uv0[0] : uv0[1], t1 = side == 0 || side == 2 ? uv1[0] : uv1[1];
    if (n == 4) {
        // Sides 0, 1 run with the winding (q0->q1, q1->q2), 2 and 3 against
        // it (q3->q2, q0->q3).
        const int from[4] = {0, 1, 2, 3}, to[4] = {1, 2, 3, 0};
        *x = fv[from[side]];
        *y = fv[to[side]];
        *s0 = side < 2 ? t0 : 1 - t0;
        *s1 = side < 2 ? t1 : 1 - t1;
        return true;
    }
    // Sub-face k: side 0 the half of edge (k, k+1) at k, side 3 the half of
    // edge (k-1, k) at k; sides 1 and 2 lie inside the face.
    if (side == 0) {
        *x = fv[sub];
        *y = fv[(sub + 1) % n];
        *s0 = t0 / 2;
        *s1 = t1 / 2;
        return true;
    }
    if (side == 3) {
        *x = fv[(sub + n - 1) % n];
        *y = fv[sub];
        *s0 = 1 - t0 / 2;
        *s1 = 1 - t1 / 2;
        return true;
    }
    return false;
}

// The boundary interpolation a run gets: --boundary, else the OBJ's tag.
ccs_cli::BoundaryChoice boundary_of(const std::vector<std::string> &args)
{
    ccs_cli::BoundaryChoice b;
    for (size_t i = 0; i + 1 < args.size(); ++i)
        if (args[i] == "--boundary") {
            b.given = true;
            b.mode = args[i + 1] == "edge-only" ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner;
        }
    return b;
}

uint64_t bits3(const float *p)
{
    uint32_t x[3];
    std::memcpy(x, p, sizeof x);
    uint64_t h = x[0];
    h = h * 0x9E3779B97F4A7C15ull ^ x[1];
    h = h * 0x9E3779B97F4A7C15ull ^ x[2];
    return h;
}

struct PosKey {
    float p[3];
    bool operator==(const PosKey &o) const { return std::memcmp(p, o.p, sizeof p) == 0; }
};
struct PosHash {
    size_t operator()(const PosKey &k) const { return static_cast<size_t>(bits3(k.p)); }
};

void check_run(const std::string &mesh_path, const Mode &mode, const TempDir &dir)
{
    const std::string tag = mesh_path.substr(mesh_path.find_last_of('/') + 1) + " [" + mode.label + "]";
    ccs_cli::LoadedMesh mesh;
    std::string err;
    CHECK_MSG(mesh.load(mesh_path, err, boundary_of(mode.args)), "%s: %s", tag.c_str(), err.c_str());
    ccs_cli::SchemeChoice scheme;
    if (mode.cc) {
        scheme.use_default = false;
        scheme.scheme.rule = ccs_rule_catmull_clark;
        scheme.scheme.delta = 1;
    }
    if (mode.tuned) {
        scheme.use_default = false;
        scheme.scheme.rule = ccs_rule_tuned;
        scheme.scheme.delta = 0;
    }
    const std::string out = dir / ("out" + mode.ext);
    // The tessellator's own order (test_cli_compact checks that the default
    // order is a permutation of it).
    std::vector<std::string> argv = {g_tool, "tessellate", mesh_path, "-o", out, "--quiet", "--no-optimize"};
    ccs_cli::TessOptions opt;
    opt.level = mode.level;
    opt.record_triangle_uv = true;
    const double diag = bbox_diagonal(mesh.obj());
    if (mode.tolerance_fraction > 0) {
        opt.tolerance = mode.tolerance_fraction * diag;
        char t[64];
        std::snprintf(t, sizeof t, "%.17g", opt.tolerance);
        argv.push_back("--tolerance");
        argv.push_back(t);
    } else {
        argv.push_back("--level");
        argv.push_back(std::to_string(mode.level));
    }
    for (const std::string &a : mode.args) argv.push_back(a);
    for (size_t k = 0; k + 1 < mode.args.size(); ++k)
        if (mode.args[k] == "--uv-interpolation")
            CHECK_MSG(ccs_cli::parse_uv_interpolation(mode.args[k + 1], &opt.uv_interpolation), "%s: %s", tag.c_str(),
                      mode.args[k + 1].c_str());
    opt.tex = mode.ptex_uv ? ccs_cli::TexMode::ptex
                           : (mesh.obj().face_texcoords ? ccs_cli::TexMode::obj : ccs_cli::TexMode::none);
    opt.tags = &mesh.tags();  // the UVs follow the boundary and corners as the tool honours them

    bool built = mesh.build(scheme, err);
    std::system(("rm -f " + quote(dir.path()) + "/*").c_str());
    RunResult r = run(argv);
    if (!built) {
        // The library rejects the mesh: the tool must say so and write nothing.
        std::printf("  %s: not supported by the library (%s); checking the tool refuses it\n",
                    tag.c_str(), err.c_str());
        CHECK_MSG(r.status == 1, "%s: exit %d", tag.c_str(), r.status);
        CHECK_MSG(contains(r.err, "ccsmooth: "), "%s: %s", tag.c_str(), r.err.c_str());
        CHECK_MSG(list_dir(dir.path()).empty(), "%s: files left behind", tag.c_str());
        return;
    }
    CHECK_MSG(r.status == 0, "%s: exit %d: %s", tag.c_str(), r.status, r.err.c_str());
    CHECK_MSG(r.err.empty(), "%s: --quiet printed: %s", tag.c_str(), r.err.c_str());
    if (r.status != 0) return;
    {
        std::vector<std::string> names = list_dir(dir.path());
        std::sort(names.begin(), names.end());
        std::vector<std::string> want = {"out" + mode.ext};
        if (mode.ext == ".gltf") want = {"out.bin", "out.gltf"};
        CHECK_MSG(names == want, "%s: unexpected files in the output folder", tag.c_str());
    }

    GltfData g;
    CHECK_MSG(load_gltf(out, g, err), "%s: %s", tag.c_str(), err.c_str());
    if (!g.has("POSITION")) return;

    ccs_cli::TessMesh tm;
    CHECK_MSG(ccs_cli::tessellate(mesh.obj(), mesh.surface(), opt, tm, err), "%s: %s", tag.c_str(), err.c_str());
    const size_t V = tm.vertex_count();

    // 1. The file is the tessellator's output.
    CHECK_MSG(g.vertex_count == V, "%s: %zu vertices in the file, %zu in-process", tag.c_str(), g.vertex_count, V);
    CHECK_MSG(g.indices == tm.indices, "%s: index buffers differ", tag.c_str());
    CHECK_MSG(g.index_component_type == (V <= 65535 ? 5123 : 5125), "%s: index type %d for %zu vertices",
              tag.c_str(), g.index_component_type, V);
    CHECK(g.has("NORMAL"));
    CHECK_MSG(g.has("TEXCOORD_0") == (opt.tex != ccs_cli::TexMode::none), "%s: TEXCOORD_0 presence", tag.c_str());
    if (g.vertex_count != V || !g.has("NORMAL")) return;
    long long pos_mismatch = 0;
    for (size_t v = 0; v < V; ++v) {
        size_t p = tm.vertex_point[v];
        if (std::memcmp(&g["POSITION"][3 * v], &tm.position[3 * p], 12) != 0 ||
            std::memcmp(&g["NORMAL"][3 * v], tm.normal_of_vertex(v), 12) != 0)
            ++pos_mismatch;
        if (opt.tex != ccs_cli::TexMode::none && g.has("TEXCOORD_0") &&
            std::memcmp(&g["TEXCOORD_0"][2 * v], &tm.texcoord[2 * v], 8) != 0)
            ++pos_mismatch;
    }
    CHECK_MSG(pos_mismatch == 0, "%s: %lld vertices differ between file and tessellator", tag.c_str(), pos_mismatch);

    // 2. Positions and normals are the library's values at the samples.
    const std::vector<ccs_sample> samples = tm.samples();
    const size_t P = samples.size();
    CHECK_MSG(P == tm.point_count && P == tm.position.size() / 3, "%s: %zu samples, %zu points", tag.c_str(), P,
              tm.point_count);
    std::vector<double> EP(3 * P), EN(3 * P);
    {
        ccs_outputs o;
        std::memset(&o, 0, sizeof o);
        o.P = EP.data();
        o.N = EN.data();
        ccs_error e;
        std::memset(&e, 0, sizeof e);
        ccs_status st = ccs_surface_evaluate(mesh.surface(), samples.data(), P, &o, &e);
        CHECK_MSG(CCS_SUCCEEDED(st), "%s: evaluate: %s", tag.c_str(), ccs_status_string(st));
        // The tessellator evaluates uniform grids through
        // ccs_surface_evaluate_grid, equal to ccs_surface_evaluate to
        // double rounding: the float it stores is the nearest float of
        // either, within one float ulp of the reference (plus 1e-14 of the
        // size for coordinates that are nearly 0).
        double lo = 1e300, hi = -1e300;
        for (size_t i = 0; i < 3 * P; ++i) { lo = std::min(lo, EP[i]); hi = std::max(hi, EP[i]); }
        const double size = hi - lo, ulp = std::ldexp(1.0, -23);
        long long bad = 0;
        for (size_t i = 0; i < 3 * P; ++i)
            if (!(std::fabs(EP[i] - tm.position[i]) <= ulp * std::fabs(EP[i]) + 1e-14 * size) ||
                !(std::fabs(EN[i] - tm.normal[i]) <= ulp * std::fabs(EN[i]) + 1e-14))
                ++bad;
        CHECK_MSG(bad == 0, "%s: %lld coordinates differ from ccs_surface_evaluate by more than a float ulp",
                  tag.c_str(), bad);
    }

    // 3. Triangle corners on the surface at their own face's (u,v); chord error.
    const size_t T = tm.indices.size() / 3;
    CHECK(tm.triangle_face.size() == T && tm.triangle_uv.size() == 6 * T);
    {
        std::vector<ccs_sample> s;
        s.reserve(6 * T);
        for (size_t t = 0; t < T; ++t) {
            const double *uv = &tm.triangle_uv[6 * t];
            for (int c = 0; c < 3; ++c) s.push_back({tm.triangle_face[t], uv[2 * c], uv[2 * c + 1]});
            // edge midpoints and centroid, for the chord error
            for (int c = 0; c < 2; ++c) {
                int d = c + 1;
                s.push_back({tm.triangle_face[t], (uv[2 * c] + uv[2 * d]) / 2, (uv[2 * c + 1] + uv[2 * d + 1]) / 2});
            }
            s.push_back({tm.triangle_face[t], (uv[0] + uv[2] + uv[4]) / 3, (uv[1] + uv[3] + uv[5]) / 3});
        }
        std::vector<double> SP(3 * s.size());
        ccs_outputs o;
        std::memset(&o, 0, sizeof o);
        o.P = SP.data();
        ccs_error e;
        std::memset(&e, 0, sizeof e);
        ccs_status st = ccs_surface_evaluate(mesh.surface(), s.data(), s.size(), &o, &e);
        CHECK_MSG(CCS_SUCCEEDED(st), "%s: evaluate corners: %s", tag.c_str(), ccs_status_string(st));
        double worst_corner = 0, worst_chord = 0;
        for (size_t t = 0; t < T; ++t) {
            double C[3][3];
            for (int c = 0; c < 3; ++c) {
                size_t p = tm.vertex_point[tm.indices[3 * t + static_cast<size_t>(c)]];
                for (int x = 0; x < 3; ++x) C[c][x] = EP[3 * p + static_cast<size_t>(x)];
                double d = 0;
                for (int x = 0; x < 3; ++x) d = std::max(d, std::fabs(SP[3 * (6 * t + static_cast<size_t>(c)) + static_cast<size_t>(x)] - C[c][x]));
                worst_corner = std::max(worst_corner, d);
            }
            // The chord error is the surface's height over the triangle's
            // plane: near extraordinary vertices the ptex parametrisation
            // slides the parameter midpoint along the surface by much more
            // (docs/cli.md, "Adaptive tessellation"), which is no distance
            // from the mesh.
            const double w[3][3] = {{0.5, 0.5, 0}, {0, 0.5, 0.5}, {1.0 / 3, 1.0 / 3, 1.0 / 3}};
            double n[3] = {(C[1][1] - C[0][1]) * (C[2][2] - C[0][2]) - (C[1][2] - C[0][2]) * (C[2][1] - C[0][1]),
                           (C[1][2] - C[0][2]) * (C[2][0] - C[0][0]) - (C[1][0] - C[0][0]) * (C[2][2] - C[0][2]),
                           (C[1][0] - C[0][0]) * (C[2][1] - C[0][1]) - (C[1][1] - C[0][1]) * (C[2][0] - C[0][0])};
            const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            for (int x = 0; x < 3 && len > 0; ++x) n[x] /= len;
            for (int m = 0; m < 3; ++m) {
                double h = 0;
                for (int x = 0; x < 3; ++x) {
                    double lin = w[m][0] * C[0][x] + w[m][1] * C[1][x] + w[m][2] * C[2][x];
                    h += (SP[3 * (6 * t + 3 + static_cast<size_t>(m)) + static_cast<size_t>(x)] - lin) * n[x];
                }
                h = std::fabs(h);
                if (h > worst_chord && std::getenv("CCS_DEBUG_CHORD"))
                    std::printf("    worst so far %.3g: face %d uv (%.4f,%.4f) (%.4f,%.4f) (%.4f,%.4f) m %d\n",
                                h, tm.triangle_face[t], tm.triangle_uv[6 * t], tm.triangle_uv[6 * t + 1],
                                tm.triangle_uv[6 * t + 2], tm.triangle_uv[6 * t + 3], tm.triangle_uv[6 * t + 4],
                                tm.triangle_uv[6 * t + 5], m);
                worst_chord = std::max(worst_chord, h);
            }
        }
        CHECK_MSG(worst_corner <= 1e-9 * diag, "%s: a corner is %.3g off the surface at its own face's (u,v)",
                  tag.c_str(), worst_corner);
        if (opt.tolerance > 0) {
            std::printf("  %s: chord error %.3g (tolerance %.3g, ratio %.2f)\n", tag.c_str(), worst_chord,
                        opt.tolerance, worst_chord / opt.tolerance);
            CHECK_MSG(worst_chord < opt.tolerance, "%s: chord error %.3g >= tolerance %.3g", tag.c_str(),
                      worst_chord, opt.tolerance);
        }
    }

    // 4. Watertight, consistently oriented 2-manifold after welding.
    std::unordered_map<PosKey, uint32_t, PosHash> weld;
    std::vector<uint32_t> wid(V);
    for (size_t v = 0; v < V; ++v) {
        PosKey k;
        std::memcpy(k.p, &g["POSITION"][3 * v], 12);
        auto it = weld.emplace(k, static_cast<uint32_t>(weld.size())).first;
        wid[v] = it->second;
    }
    std::unordered_map<uint64_t, int> directed;
    std::unordered_map<uint64_t, size_t> directed_corner;  // -> 3 * triangle + corner
    long long degenerate = 0;
    double volume = 0;
    const std::vector<float> &pos = g["POSITION"];
    // Mesh normals per side of a crease: summed over the triangles of the
    // welded vertices with one NORMAL (elsewhere all of a welded vertex's).
    std::map<std::pair<uint32_t, std::array<uint32_t, 3>>, uint32_t> shading;
    std::vector<uint32_t> sid(V);
    for (size_t v = 0; v < V; ++v) {
        std::array<uint32_t, 3> bits;
        std::memcpy(bits.data(), &g["NORMAL"][3 * v], 12);
        sid[v] = shading.emplace(std::make_pair(wid[v], bits), static_cast<uint32_t>(shading.size())).first->second;
    }
    std::vector<double> fd(3 * shading.size(), 0.0);
    for (size_t t = 0; t < T; ++t) {
        uint32_t a = wid[g.indices[3 * t]], b = wid[g.indices[3 * t + 1]], c = wid[g.indices[3 * t + 2]];
        if (a == b || b == c || a == c) ++degenerate;
        const uint32_t tri[3] = {a, b, c};
        for (int k = 0; k < 3; ++k) {
            const uint64_t d = (static_cast<uint64_t>(tri[k]) << 32) | tri[(k + 1) % 3];
            directed[d]++;
            directed_corner[d] = 3 * t + static_cast<size_t>(k);
        }
        const float *p0 = &pos[3 * g.indices[3 * t]], *p1 = &pos[3 * g.indices[3 * t + 1]],
                    *p2 = &pos[3 * g.indices[3 * t + 2]];
        double e1[3], e2[3], n[3];
        for (int x = 0; x < 3; ++x) {
            e1[x] = static_cast<double>(p1[x]) - p0[x];
            e2[x] = static_cast<double>(p2[x]) - p0[x];
        }
        n[0] = e1[1] * e2[2] - e1[2] * e2[1];
        n[1] = e1[2] * e2[0] - e1[0] * e2[2];
        n[2] = e1[0] * e2[1] - e1[1] * e2[0];
        volume += (p0[0] * n[0] + p0[1] * n[1] + p0[2] * n[2]) / 6;
        for (int k = 0; k < 3; ++k)
            for (int x = 0; x < 3; ++x) fd[3 * sid[g.indices[3 * t + static_cast<size_t>(k)]] + static_cast<size_t>(x)] += n[x];
    }
    long long euler_in, boundary_in;
    double volume_in;
    control_mesh_stats(mesh.obj(), &euler_in, &volume_in, &boundary_in);
    long long bad_edges = 0, edges_out = 0;
    std::vector<uint64_t> unpaired;  // directed edges of one triangle
    for (const auto &kv : directed) {
        uint64_t rev = (kv.first << 32) | (kv.first >> 32);
        auto it = directed.find(rev);
        if (kv.second != 1 || (it != directed.end() && it->second != 1)) ++bad_edges;
        if (it == directed.end()) {
            unpaired.push_back(kv.first);
            ++edges_out;
        } else if (kv.first < rev) {
            ++edges_out;
        }
    }
    CHECK_MSG(degenerate == 0, "%s: %lld degenerate triangles", tag.c_str(), degenerate);
    CHECK_MSG(bad_edges == 0, "%s: %lld directed edges used twice or paired more than once", tag.c_str(),
              bad_edges);
    CHECK_MSG(boundary_in > 0 || unpaired.empty(), "%s: closed input, %zu edges of one triangle", tag.c_str(),
              unpaired.size());
    CHECK_MSG(boundary_in == 0 || !unpaired.empty(), "%s: open input, no edge of one triangle", tag.c_str());
    long long euler_out = static_cast<long long>(weld.size()) - edges_out + static_cast<long long>(T);
    CHECK_MSG(euler_out == euler_in, "%s: Euler characteristic %lld, input %lld", tag.c_str(), euler_out, euler_in);
    // (An open surface has no volume to compare.)
    if (boundary_in == 0)
        CHECK_MSG((volume > 0) == (volume_in > 0), "%s: signed volume %.6g, input %.6g", tag.c_str(), volume,
                  volume_in);

    // 4b. Open meshes: the edges of one triangle are the limit boundary,
    // sampled once.
    if (boundary_in > 0) {
        const ccs_obj &o = mesh.obj();
        const BoundaryCurves curves(o, mesh.tags().boundary);
        std::vector<int> offset(static_cast<size_t>(o.face_count), 0);
        for (int f = 1; f < o.face_count; ++f)
            offset[static_cast<size_t>(f)] = offset[static_cast<size_t>(f - 1)] + o.face_sizes[f - 1];
        std::unordered_map<uint64_t, double> covered;  // boundary edge -> parameter length
        long long off_side = 0, inside = 0, near_semi = 0;
        double worst = 0;
        for (uint64_t d : unpaired) {
            const size_t c = directed_corner.at(d), t = c / 3, k = c % 3;
            const double *uv0 = &tm.triangle_uv[6 * t + 2 * k], *uv1 = &tm.triangle_uv[6 * t + 2 * ((k + 1) % 3)];
            int x, y;
            double s0, s1;
            if (!control_edge_of(o, offset, mesh.surface(), tm.triangle_face[t], uv0, uv1, &x, &y, &s0, &s1)) {
                ++off_side;
                continue;
            }
            if (!curves.is_boundary(x, y)) {
                ++inside;
                continue;
            }
            covered[BoundaryCurves::key(x, y)] += std::fabs(s1 - s0);
            if (curves.near_semi_sharp(x, y)) {
                ++near_semi;
                continue;
            }
            const double s[2] = {s0, s1};
            for (int e = 0; e < 2; ++e) {
                const size_t p = tm.vertex_point[tm.indices[3 * t + (k + static_cast<size_t>(e)) % 3]];
                double B[3];
                curves.point(x, y, s[e], B);
                for (int i = 0; i < 3; ++i) worst = std::max(worst, std::fabs(EP[3 * p + static_cast<size_t>(i)] - B[i]));
            }
        }
        long long badly_covered = 0;
        for (uint64_t e : curves.edges()) {
            auto it = covered.find(e);
            if (it == covered.end() || std::fabs(it->second - 1) > 1e-12) ++badly_covered;
        }
        CHECK_MSG(off_side == 0, "%s: %lld edges of one triangle not on a ptex side", tag.c_str(), off_side);
        CHECK_MSG(inside == 0, "%s: %lld edges of one triangle over interior control edges (cracks)", tag.c_str(),
                  inside);
        CHECK_MSG(badly_covered == 0 && covered.size() == curves.edges().size(),
                  "%s: %lld of %zu boundary edges not covered exactly once", tag.c_str(), badly_covered,
                  curves.edges().size());
        CHECK_MSG(worst <= 1e-10 * diag, "%s: a boundary vertex is %.3g off the limit boundary curve", tag.c_str(),
                  worst);
        std::printf("  %s: %zu boundary edges of the tessellation over %lld of the mesh (%s), on the boundary "
                    "curve to %.2g (%lld near semi-sharp vertices not compared)\n",
                    tag.c_str(), unpaired.size(), boundary_in, ccs_cli::boundary_name(mesh.tags().boundary), worst,
                    near_semi);
    }

    // 5. Splits only at attribute seams, and along creases (vertices whose
    // triangles meet a crease side) by normal.
    {
        const std::vector<std::pair<int, int>> ptex_sides = crease_ptex_sides(mesh.obj(), mesh.tags());
        std::vector<char> on_side(V, 0);
        for (size_t t = 0; t < T && !ptex_sides.empty(); ++t)
            for (size_t c = 0; c < 3; ++c) {
                const double *uv = &tm.triangle_uv[6 * t + 2 * c];
                if (on_crease(ptex_sides, {tm.triangle_face[t], uv[0], uv[1]})) on_side[tm.indices[3 * t + c]] = 1;
            }
        {
            std::vector<ccs_sample> cs;
            std::vector<uint32_t> cv;
            for (size_t i = 0; i < 3 * T; ++i)
                if (on_side[tm.indices[i]]) {
                    cs.push_back({tm.triangle_face[i / 3], tm.triangle_uv[2 * i], tm.triangle_uv[2 * i + 1]});
                    cv.push_back(tm.indices[i]);
                }
            std::vector<double> cp(3 * cs.size()), cn(3 * cs.size());
            ccs_outputs o;
            std::memset(&o, 0, sizeof o);
            o.P = cp.data();
            o.N = cn.data();
            ccs_error e;
            std::memset(&e, 0, sizeof e);
            CHECK(cs.empty() || CCS_SUCCEEDED(ccs_surface_evaluate(mesh.surface(), cs.data(), cs.size(), &o, &e)));
            double worst = 0;
            for (size_t i = 0; i < cv.size(); ++i)
                for (size_t x = 0; x < 3; ++x) worst = std::max(worst, std::fabs(cn[3 * i + x] - g["NORMAL"][3 * cv[i] + x]));
            CHECK_MSG(worst < 1e-6, "%s: a crease vertex's normal %.3g from N in its triangle's face", tag.c_str(),
                      worst);
            if (!cv.empty())
                std::printf("  %s: %zu triangle corners on creases, normals within %.2g of N in their face\n",
                            tag.c_str(), cv.size(), worst);
        }
        std::vector<std::vector<uint32_t>> group(weld.size());
        for (size_t v = 0; v < V; ++v) group[wid[v]].push_back(static_cast<uint32_t>(v));
        long long bad_split = 0, splits = 0;
        for (const auto &gr : group) {
            splits += static_cast<long long>(gr.size()) - 1;
            for (size_t i = 0; i < gr.size(); ++i)
                for (size_t j = i + 1; j < gr.size(); ++j) {
                    bool same_normal = std::memcmp(&g["NORMAL"][3 * gr[i]], &g["NORMAL"][3 * gr[j]], 12) == 0;
                    bool same_uv = !g.has("TEXCOORD_0") ||
                                   std::memcmp(&g["TEXCOORD_0"][2 * gr[i]], &g["TEXCOORD_0"][2 * gr[j]], 8) == 0;
                    if (same_normal ? same_uv : !(on_side[gr[i]] && on_side[gr[j]])) ++bad_split;
                }
        }
        CHECK_MSG(bad_split == 0, "%s: %lld vertex pairs split without a seam (or with different normals off creases)",
                  tag.c_str(), bad_split);
        std::printf("  %s: %zu vertices (%lld seam and crease copies), %zu triangles, euler %lld\n", tag.c_str(), V, splits,
                    T, euler_out);
    }

    // 6. Unit normals that agree with the output's own geometry (except at
    // `t corner` vertices, where the surface has no normal: inside the mesh
    // the tip of a spike, which every sector leaves in one direction; on the
    // boundary a kink between the sectors). Along creases each side's
    // vertices against that side's triangles.
    {
        const ccs_obj &o = mesh.obj();
        std::vector<const double *> spikes;
        for (int v : mesh.tags().corners) spikes.push_back(&o.positions[3 * static_cast<size_t>(v)]);
        double worst_len = 0, worst_angle = 0, sum_angle = 0;
        for (size_t v = 0; v < V; ++v) {
            const float *n = &g["NORMAL"][3 * v];
            double len = std::sqrt(static_cast<double>(n[0]) * n[0] + static_cast<double>(n[1]) * n[1] +
                                   static_cast<double>(n[2]) * n[2]);
            worst_len = std::max(worst_len, std::fabs(len - 1));
            bool spike = false;
            for (const double *x : spikes) {
                const float *p = &g["POSITION"][3 * v];
                spike = spike || std::fabs(p[0] - x[0]) + std::fabs(p[1] - x[1]) + std::fabs(p[2] - x[2]) < 1e-6 * diag;
            }
            if (spike) continue;
            const double *f = &fd[3 * sid[v]];
            double fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
            double c = (f[0] * n[0] + f[1] * n[1] + f[2] * n[2]) / (fl * len);
            double ang = std::acos(std::max(-1.0, std::min(1.0, c))) * 180 / 3.14159265358979323846;
            if (ang > worst_angle && std::getenv("CCS_DEBUG_NORMAL")) {
                ccs_sample q = tm.sample(tm.vertex_point[v]);
                std::printf("    worst so far %.2f deg: point %u, ptex %d (u,v) = (%.6f, %.6f), P %.6f %.6f %.6f, "
                            "N %.4f %.4f %.4f, mesh %.4f %.4f %.4f\n",
                            ang, tm.vertex_point[v], q.face, q.u, q.v, g["POSITION"][3 * v], g["POSITION"][3 * v + 1],
                            g["POSITION"][3 * v + 2], n[0], n[1], n[2], f[0] / fl, f[1] / fl, f[2] / fl);
            }
            worst_angle = std::max(worst_angle, ang);
            sum_angle += ang;
        }
        double mean_angle = sum_angle / static_cast<double>(V);
        std::printf("  %s: normals: |len-1| <= %.2g, angle to mesh normal mean %.2f, max %.2f deg\n",
                    tag.c_str(), worst_len, mean_angle, worst_angle);
        CHECK_MSG(worst_len < 1e-6, "%s: normal length off by %.3g", tag.c_str(), worst_len);
        // Coarse tessellations (level 1, adaptive) facet more.
        double mean_limit = mode.level >= 2 && mode.tolerance_fraction == 0 ? 5.0 : 12.0;
        // At level 0 (two triangles per ptex face) the mesh is too coarse
        // for its own normals to mean anything.
        if (mode.level >= 1 || mode.tolerance_fraction > 0) {
            CHECK_MSG(mean_angle < mean_limit, "%s: mean normal angle %.2f deg", tag.c_str(), mean_angle);
            CHECK_MSG(worst_angle < 45.0, "%s: worst normal angle %.2f deg", tag.c_str(), worst_angle);
        }
    }

    // 7. --ptex-uv: each vertex's TEXCOORD_0 is its (u,v) in a ptex face.
    if (mode.ptex_uv && g.has("TEXCOORD_0")) {
        long long bad = 0;
        for (size_t i = 0; i < 2 * V; ++i)
            if (!(g["TEXCOORD_0"][i] >= 0 && g["TEXCOORD_0"][i] <= 1)) ++bad;
        CHECK_MSG(bad == 0, "%s: %lld ptex uv components outside [0,1]", tag.c_str(), bad);
    }
}

// Positions of a tessellation of `mesh` (file bytes, and the positions).
std::string tessellate_bytes(const std::string &mesh, const std::vector<std::string> &args, const TempDir &dir,
                             std::vector<float> *positions, std::string *err_out = nullptr)
{
    const std::string out = dir / "modes.glb";
    std::vector<std::string> argv = {g_tool, "tessellate", mesh, "-o", out, "--level", "3"};
    argv.insert(argv.end(), args.begin(), args.end());
    RunResult r = run(argv);
    CHECK_MSG(r.status == 0, "%s: exit %d: %s", mesh.c_str(), r.status, r.err.c_str());
    if (err_out) *err_out = r.err;
    GltfData g;
    std::string err;
    if (positions && load_gltf(out, g, err) && g.has("POSITION")) *positions = g["POSITION"];
    return read_file(out);
}

// Smallest distance from control vertex v to a tessellation vertex.
double nearest(const std::vector<float> &P, const double *v)
{
    double best = 1e300;
    for (size_t i = 0; i + 2 < P.size(); i += 3) {
        double d = std::sqrt((P[i] - v[0]) * (P[i] - v[0]) + (P[i + 1] - v[1]) * (P[i + 1] - v[1]) +
                             (P[i + 2] - v[2]) * (P[i + 2] - v[2]));
        best = std::min(best, d);
    }
    return best;
}

// The boundary mode decides the surface where it should and nowhere else:
// a tag is what its --boundary value gives, byte for byte; a boundary
// vertex of one face is interpolated by edge-and-corner only; a tagged
// corner in both modes.
void check_boundary_modes(const std::string &holed, const TempDir &dir)
{
    std::vector<float> ec, eo, tag;
    // catmark_edgeonly: `t interpolateboundary 2` (edge-only).
    const std::string edgeonly = data_mesh("catmark_edgeonly");
    std::string b_tag = tessellate_bytes(edgeonly, {}, dir, &tag);
    std::string b_eo = tessellate_bytes(edgeonly, {"--boundary", "edge-only"}, dir, &eo);
    std::string b_ec = tessellate_bytes(edgeonly, {"--boundary", "edge-and-corner"}, dir, &ec);
    CHECK_MSG(!b_tag.empty() && b_tag == b_eo, "catmark_edgeonly: the tag does not give edge-only");
    CHECK_MSG(b_ec != b_eo, "catmark_edgeonly: the boundary modes give the same file");

    // The holed grid has no tag: edge-and-corner by default.
    ccs_obj o;
    char msg[256];
    CHECK(ccs_obj_load(holed.c_str(), &o, msg, sizeof msg) == 0);
    b_tag = tessellate_bytes(holed, {}, dir, &tag);
    b_ec = tessellate_bytes(holed, {"--boundary", "edge-and-corner"}, dir, &ec);
    b_eo = tessellate_bytes(holed, {"--boundary", "edge-only"}, dir, &eo);
    CHECK_MSG(b_tag == b_ec && b_ec != b_eo, "holed grid: default is not edge-and-corner");
    // One face: vertex 0, 6 ((6,0)), 13 ((6,1), in the hexagon), 49 (the
    // pentagon's bulge); tagged: 45 ((3,6), two faces), 8 ((1,1), inside);
    // smooth boundary vertices: 3 ((3,0)), 16 ((2,2), on the hole).
    struct Expect {
        int v;
        bool in_ec, in_eo;
    } expect[] = {{0, true, false},  {6, true, false}, {13, true, false}, {49, true, false},
                  {45, true, true},  {8, true, true},  {3, false, false}, {16, false, false}};
    for (const Expect &x : expect) {
        const double *p = &o.positions[3 * x.v];
        double d_ec = nearest(ec, p), d_eo = nearest(eo, p);
        CHECK_MSG((d_ec < 1e-6) == x.in_ec && (d_eo < 1e-6) == x.in_eo,
                  "holed grid vertex %d: nearest tessellation vertex %.3g (edge-and-corner), %.3g (edge-only)", x.v,
                  d_ec, d_eo);
        std::printf("  holed grid vertex %d: %s by edge-and-corner (%.2g), %s by edge-only (%.2g)\n", x.v,
                    d_ec < 1e-6 ? "interpolated" : "not interpolated", d_ec,
                    d_eo < 1e-6 ? "interpolated" : "not interpolated", d_eo);
    }
    ccs_obj_free(&o);
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s PATH/TO/ccsmooth\n", argv[0]);
        return 2;
    }
    g_tool = argv[1];
    const std::vector<std::string> meshes = {
        source_path("examples/cage.obj"),     data_mesh("catmark_cube"),
        data_mesh("catmark_toroidal_tet"),  data_mesh("catmark_torus"),
        data_mesh("catmark_pyramid"),       data_mesh("catmark_gregory_test8"),
        data_mesh("catmark_righthanded")};
    std::vector<Mode> modes;
    modes.push_back({"level 2 glb", {}, ".glb", 2});
    modes.push_back({"level 3 gltf", {}, ".gltf", 3});
    modes.push_back({"level 0 glb", {}, ".glb", 0});
    modes.push_back({"tolerance 0.002 diag", {}, ".glb", 0, 0.002});
    modes.push_back({"level 2 ptex-uv", {"--ptex-uv"}, ".glb", 2, 0, true});
    modes.push_back({"level 1 cc", {"--scheme", "cc"}, ".glb", 1, 0, false, true});
    modes.push_back({"level 2 tuned", {"--scheme", "tuned"}, ".glb", 2, 0, false, false, true});
    TempDir dir;
    for (const std::string &m : meshes)
        for (const Mode &mode : modes) check_run(m, mode, dir);

    // Open meshes, in both boundary modes and as their tags say.
    TempDir src;
    const std::string holed = src / "holed_grid.obj";
    write_file(holed, holed_grid_obj());
    const std::vector<std::string> open_meshes = {
        data_mesh("catmark_flap"),         data_mesh("catmark_edgeonly"),   data_mesh("catmark_edgecorner"),
        data_mesh("catmark_xord_boundary"), data_mesh("catmark_quadstrips"), data_mesh("catmark_nonquads"),
        data_mesh("catmark_pole8"),         data_mesh("catmark_tent"),       data_mesh("catmark_nonman_bareverts"),
        holed};
    std::vector<Mode> open_modes;
    open_modes.push_back({"level 2 edge-and-corner", {"--boundary", "edge-and-corner"}, ".glb", 2});
    open_modes.push_back({"level 2 edge-only", {"--boundary", "edge-only"}, ".glb", 2});
    open_modes.push_back({"level 3 gltf tag", {}, ".gltf", 3});
    open_modes.push_back({"tolerance edge-only", {"--boundary", "edge-only"}, ".glb", 0, 0.002});
    open_modes.push_back({"level 1 ptex-uv tuned", {"--ptex-uv", "--scheme", "tuned"}, ".glb", 1, 0, true, false,
                          true});
    open_modes.push_back({"level 2 cc edge-only", {"--scheme", "cc", "--boundary", "edge-only"}, ".glb", 2, 0,
                          false, true});
    for (const std::string &m : open_meshes)
        for (const Mode &mode : open_modes) check_run(m, mode, dir);
    // Face-varying UVs (tests/osd/test_osd_fvar checks their values against
    // OpenSubdiv): the same checks with seams splitting vertices.
    std::vector<Mode> uv_modes;
    for (const char *uvm : {"none", "corners-only", "corners-plus1", "corners-plus2", "boundaries", "all"})
        uv_modes.push_back({std::string("level 3 uv ") + uvm, {"--uv-interpolation", uvm}, ".glb", 3});
    uv_modes.push_back({"tolerance uv corners-plus2", {"--uv-interpolation", "corners-plus2"}, ".glb", 0, 0.002});
    for (const char *fvar : {"catmark_fvar_bound0", "catmark_fvar_bound1", "catmark_fvar_bound3", "catmark_fvar_project0"})
        for (const Mode &mode : uv_modes) check_run(data_mesh(fvar), mode, dir);
    // Streamed (uint32 indices) with a boundary.
    check_run(holed, {"level 6 glb streamed", {"--boundary", "edge-only"}, ".glb", 6}, dir);
    check_boundary_modes(holed, dir);
    // A large uniform level: uint32 indices, and the output streamed (no
    // curvature, no texture coordinates) while the in-process run keeps
    // its arrays.
    check_run(source_path("examples/cage.obj"), {"level 5 glb", {}, ".glb", 5}, dir);
    check_run(source_path("examples/cage.obj"), {"level 5 gltf tuned", {"--scheme", "tuned"}, ".gltf", 5, 0, false, false, true}, dir);
    check_run(source_path("examples/ev_cage.obj"), {"level 4 glb tuned", {"--scheme", "tuned"}, ".glb", 4, 0, false, false, true}, dir);
    // The evaluation threads do not change a byte of the output, in memory
    // (with curvature) or streamed (without: 480 x 15 x 15 inner points
    // give uint32 indices).
    for (int streamed = 0; streamed < 2; ++streamed) {
        std::string bytes[3];
        const char *threads[3] = {"1", "2", "5"};
        for (int k = 0; k < 3; ++k) {
            const std::string out = dir / ("threads" + std::to_string(k) + ".glb");
            std::vector<std::string> argv = {g_tool, "tessellate", source_path("examples/ev_cage.obj"), "-o", out,
                                             "--level", "4", "--scheme", "tuned", "--threads", threads[k], "--timings"};
            if (!streamed) argv.push_back("--curvature");
            RunResult r = run(argv);
            CHECK_MSG(r.status == 0 && contains(r.err, "timings") &&
                          contains(r.err, std::string("evaluation (") + threads[k] + " threads)") &&
                          contains(r.err, "(streamed") == (streamed == 1),
                      "--threads %s: exit %d: %s", threads[k], r.status, r.err.c_str());
            bytes[k] = read_file(out);
        }
        CHECK_MSG(!bytes[0].empty() && bytes[0] == bytes[1] && bytes[0] == bytes[2],
                  "outputs differ between thread counts (%zu, %zu, %zu bytes)", bytes[0].size(), bytes[1].size(),
                  bytes[2].size());
        std::printf("  ev_cage level 4%s: identical output with 1, 2 and 5 threads (%zu bytes)\n",
                    streamed ? " (streamed)" : " --curvature (in memory)", bytes[0].size());
    }
    // The big runs above were streamed.
    {
        RunResult r = run({g_tool, "tessellate", source_path("examples/cage.obj"), "-o", dir / "s.gltf", "--level", "5",
                           "--timings"});
        CHECK_MSG(r.status == 0 && contains(r.err, "(streamed"), "cage level 5: %s", r.err.c_str());
    }
    return TEST_RESULT();
}
