// Suite 'cli': `t crease` through the tool (issue 18).
//   1. Tag semantics, as OpenSubdiv reads them, seen through `info` and the
//      warnings: a later tag on an edge wins, negative sharpness is 0,
//      sharpness 0 is dropped, a pair that is no edge is ignored with a
//      file:line warning, semi-sharp values reach the library as they are,
//      with no warning, counted with the largest; darts, crease and corner
//      vertices counted; `t creasemethod`.
//   2. Reader errors reach the user as file:line: reason.
//   3. Tessellation: a 2x2-split cube with its equator creased (s = 10): the
//      glTF is watertight and its points on the equator lie on the uniform
//      cubic B-spline of the 8 crease vertices (computed here, and checked
//      on the open upper half, whose boundary it is); a cube with
//      all 12 edges creased is the cube itself (flat faces: every point on
//      the control cube, face centres at the face centroids).
//   4. Hard edges: vertices split along the creases, one per side (as many
//      extra vertices as crease points; none at a dart vertex), each side's
//      normal its own: on the all-sharp cube the face's flat normal at
//      every vertex of it (to 1e-5), on the equator the mean of that side's
//      triangles (a few degrees at level 3), which never cross the crease.
//   5. Semi-sharp creases and vertices (0 < s < 10) are evaluated: the
//      equator at sharpness 2 tessellates to a watertight mesh with no
//      vertex split (the limit is smooth there), whose equator lies
//      strictly between the smooth one (s = 0) and the crease's (s = 10);
//      `eval` tells s = 2 from s = 10 and s = 0, and chaikin from uniform
//      where it matters; a semi-sharp cube corner likewise. With a second
//      argument (validate_gltf.js) these outputs also pass the Khronos glTF
//      validator with no error or warning (77: skipped without node or it).
// Usage: test_cli_creases PATH/TO/ccsmooth [PATH/TO/validate_gltf.js]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>
#include <unordered_map>

#include "cli_test_util.h"
#include "gltf_load.h"
#include "obj_reader.h"

using namespace clitest;

namespace {

std::string g_tool;
std::vector<std::string> g_outputs;  // for the validator

// The cube [-1,1]^3 with each face split into 2x2 quads (26 vertices, all
// of valence 4 but the 8 cube corners), counter-clockwise from outside; the
// rows z = +-1 are shrunk by half in x and y, so that a crease along the
// equator z = 0 changes the limit there (on the plain cube the smooth
// equator is the crease's B-spline too).
struct SplitCube {
    std::map<std::array<int, 3>, int> index;  // lattice point -> 0-based vertex
    std::string obj;
    int at(int x, int y, int z) const { return index.at({x, y, z}); }
    // " a b" with OBJ tag (0-based) indices.
    std::string pair(std::array<int, 3> a, std::array<int, 3> b) const
    {
        return " " + std::to_string(index.at(a)) + " " + std::to_string(index.at(b));
    }
};

// upper_only: only the faces at z >= 0 (an open mesh whose boundary is the
// equator; its vertices below stay, in no face).
SplitCube split_cube(bool upper_only = false)
{
    SplitCube c;
    std::string verts, faces;
    auto vertex = [&](std::array<int, 3> p) {
        auto it = c.index.find(p);
        if (it != c.index.end()) return it->second;
        const int id = static_cast<int>(c.index.size());
        c.index[p] = id;
        const double shrink = p[2] == 0 ? 1.0 : 0.5;
        verts += "v " + std::to_string(p[0] * shrink) + " " + std::to_string(p[1] * shrink) + " " +
                 std::to_string(p[2]) + "\n";
        return id;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            // e_b x e_c = e_axis; swapping u and v for the negative face.
            const int b = (axis + 1) % 3, cc = (axis + 2) % 3;
            const int ua = sign > 0 ? b : cc, va = sign > 0 ? cc : b;
            for (int i = -1; i < 1; ++i)
                for (int j = -1; j < 1; ++j) {
                    int id[4];
                    bool below = false;
                    const int uv[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
                    for (int k = 0; k < 4; ++k) {
                        std::array<int, 3> p{};
                        p[static_cast<size_t>(axis)] = sign;
                        p[static_cast<size_t>(ua)] = uv[k][0];
                        p[static_cast<size_t>(va)] = uv[k][1];
                        id[k] = vertex(p);
                        below = below || p[2] < 0;
                    }
                    if (upper_only && below) continue;
                    faces += "f " + std::to_string(id[0] + 1) + " " + std::to_string(id[1] + 1) + " " +
                             std::to_string(id[2] + 1) + " " + std::to_string(id[3] + 1) + "\n";
                }
        }
    c.obj = verts + faces;
    return c;
}

// The equator z = 0, counter-clockwise seen from +z.
const std::array<int, 3> kEquator[8] = {{1, 0, 0},  {1, 1, 0},   {0, 1, 0},  {-1, 1, 0},
                                        {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}, {1, -1, 0}};

size_t line_count(const std::string &s)
{
    size_t n = 0;
    for (char ch : s) n += ch == '\n';
    return n;
}

// Uniform cubic B-spline of the closed polygon P at segment i, t in [0,1].
void bspline(const double (*P)[3], int n, int i, double t, double *out)
{
    const double w[4] = {(1 - t) * (1 - t) * (1 - t) / 6, (3 * t * t * t - 6 * t * t + 4) / 6,
                         (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6, t * t * t / 6};
    for (int x = 0; x < 3; ++x) {
        out[x] = 0;
        for (int k = 0; k < 4; ++k) out[x] += w[k] * P[((i + k - 1) % n + n) % n][x];
    }
}

double dist2(const double *a, const double *b)
{
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
}

// Distance from q to the closed B-spline: dense samples, then golden-section
// refinement around the best one.
double distance_to_bspline(const double (*P)[3], int n, const double *q)
{
    const int steps = 256;
    int bi = 0;
    double bt = 0, bd = 1e300, p[3];
    for (int i = 0; i < n; ++i)
        for (int s = 0; s <= steps; ++s) {
            bspline(P, n, i, static_cast<double>(s) / steps, p);
            const double d = dist2(p, q);
            if (d < bd) { bd = d; bi = i; bt = static_cast<double>(s) / steps; }
        }
    double lo = std::max(0.0, bt - 1.0 / steps), hi = std::min(1.0, bt + 1.0 / steps);
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 80; ++it) {
        const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
        double pa[3], pb[3];
        bspline(P, n, bi, a, pa);
        bspline(P, n, bi, b, pb);
        if (dist2(pa, q) < dist2(pb, q)) hi = b; else lo = a;
    }
    bspline(P, n, bi, (lo + hi) / 2, p);
    return std::sqrt(std::min(bd, dist2(p, q)));
}

// Closed and consistently oriented after welding equal positions: every
// directed edge once, with its reverse once. Returns the number of bad ones.
long long watertight_defects(const GltfData &g)
{
    std::map<std::array<float, 3>, uint32_t> weld;
    const std::vector<float> &pos = g["POSITION"];
    std::vector<uint32_t> id(g.vertex_count);
    for (size_t v = 0; v < g.vertex_count; ++v)
        id[v] = weld.emplace(std::array<float, 3>{pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]},
                             static_cast<uint32_t>(weld.size()))
                    .first->second;
    std::unordered_map<uint64_t, int> directed;
    long long bad = 0;
    for (size_t t = 0; 3 * t < g.indices.size(); ++t) {
        const uint32_t tri[3] = {id[g.indices[3 * t]], id[g.indices[3 * t + 1]], id[g.indices[3 * t + 2]]};
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) ++bad;
        for (int k = 0; k < 3; ++k) ++directed[(static_cast<uint64_t>(tri[k]) << 32) | tri[(k + 1) % 3]];
    }
    for (const auto &kv : directed) {
        auto rev = directed.find((kv.first << 32) | (kv.first >> 32));
        if (kv.second != 1 || rev == directed.end() || rev->second != 1) ++bad;
    }
    return bad;
}

bool tessellate(const std::string &obj, const std::string &glb, int level, GltfData &g, RunResult &r)
{
    r = run({g_tool, "tessellate", obj, "-o", glb, "--level", std::to_string(level)});
    std::string err;
    if (r.status != 0) return false;
    if (!load_gltf(glb, g, err)) {
        r.err += "load_gltf: " + err;
        return false;
    }
    return true;
}

void test_tags(const TempDir &dir)
{
    const SplitCube c = split_cube();
    std::string loop;
    for (int k = 0; k < 8; ++k) loop += c.pair(kEquator[k], kEquator[(k + 1) % 8]);
    const std::string tags =
        "t crease 16/1/0" + loop + " 10\n" +                                      // +1: the equator
        "t crease 2/1/0" + c.pair(kEquator[2], kEquator[3]) + " 3\n" +            // +2: later wins: semi-sharp
        "t crease 2/1/0" + c.pair({0, 0, 1}, {1, 0, 1}) + " 10\n" +               // +3: a dart at (0,0,1)
        "t crease 2/1/0" + c.pair({1, 0, 0}, {1, 0, 1}) + " 12\n" +               // +4: (1,0,0) a corner
        "t crease 4/2/0" + c.pair({0, 0, -1}, {1, 0, -1}) + c.pair({0, 0, -1}, {0, 1, -1}) + " 10 -2\n" +  // +5
        "t crease 2/1/0" + c.pair({0, 0, 1}, {1, 1, 1}) + " 10\n" +               // +6: a diagonal
        "t crease 2/1/0" + c.pair({0, 0, 1}, {0, 0, 1}) + " 10\n" +               // +7: no edge either
        "t crease 2/1/0" + c.pair({1, 0, -1}, {0, 0, -1}) + " 0\n";               // +8: the +5 edge smooth
    const std::string path = dir / "tags.obj";
    write_file(path, c.obj + tags);
    const size_t base = line_count(c.obj);
    auto at = [&](size_t k) { return path + ":" + std::to_string(base + k); };
    RunResult r = run({g_tool, "info", path});
    CHECK_MSG(r.status == 0, "info tags: exit %d: %s", r.status, r.err.c_str());
    const char *lines[] = {
        "crease edges: 10: 9 infinitely sharp, 1 semi-sharp (largest sharpness 3)\n",
        "crease tags: 16 pairs: 2 repeated (the later holds), 2 sharpness 0 (smooth), 2 not an edge (ignored)\n",
        "interior crease vertices: 10: darts (one crease edge) 1, creases (two) 8, corners (three or more) 1\n",
        "crease method: uniform (default)\n", "supported: yes\n"};
    for (const char *l : lines) CHECK_MSG(contains(r.out, l), "info tags: no line '%s' in:\n%s", l, r.out.c_str());
    const std::string not_edge = at(6) + ": warning: crease tag pair (" + std::to_string(c.at(0, 0, 1)) + ", " +
                                 std::to_string(c.at(1, 1, 1)) +
                                 ") is not an edge of the mesh: ignored (and 1 more such pairs)\n";
    for (const char *cmd : {"info", "eval"}) {
        RunResult w = run({g_tool, cmd, path}, "0 0.5 0.5\n");
        size_t warnings = 0;
        for (size_t i = w.err.find("warning:"); i != std::string::npos; i = w.err.find("warning:", i + 1)) ++warnings;
        CHECK_MSG(w.status == 0 && contains(w.err, not_edge) && warnings == 1 && !contains(w.err, "semi-sharp"),
                  "%s warnings:\n%s\nexpected:\n%s", cmd, w.err.c_str(), not_edge.c_str());
    }
    // `t creasemethod` is passed on, with no warning; info notes that it
    // changes nothing without semi-sharp values.
    write_file(dir / "chaikin.obj", c.obj + tags + "t creasemethod 0/0/1 chaikin\n");
    r = run({g_tool, "info", dir / "chaikin.obj"});
    CHECK_MSG(r.status == 0 && !contains(r.err, "creasemethod") &&
                  contains(r.out, "crease method: chaikin (t creasemethod at " + (dir / "chaikin.obj") + ":" +
                                      std::to_string(base + 9) + ")\n"),
              "chaikin: %s%s", r.err.c_str(), r.out.c_str());
    write_file(dir / "chaikin10.obj", c.obj + "t crease 16/1/0" + loop + " 10\nt creasemethod 0/0/1 chaikin\n");
    r = run({g_tool, "info", dir / "chaikin10.obj"});
    CHECK_MSG(r.status == 0 && r.err.empty() &&
                  contains(r.out, "crease method: chaikin (t creasemethod at " + (dir / "chaikin10.obj") + ":" +
                                      std::to_string(base + 2) + "; no semi-sharp value: no effect)\n") &&
                  contains(r.out, "crease edges: 8: 8 infinitely sharp, 0 semi-sharp\n"),
              "chaikin, s = 10: %s%s", r.err.c_str(), r.out.c_str());
}

void test_errors(const TempDir &dir)
{
    const SplitCube c = split_cube();
    const size_t base = line_count(c.obj);
    const struct {
        const char *tag, *reason;
    } cases[] = {
        {"t crease 2/1/0 0 26 10\n", "crease tag vertex 26 beyond 26 vertices"},
        {"t crease 3/1/0 0 1 2 10\n", "crease tag needs pairs of vertex indices, not 3"},
        {"t crease 2/1/0 0 1 sharp\n", "bad sharpness 'sharp' in crease tag"},
        {"t creasemethod 0/0/1 smooth\n", "unknown crease method 'smooth' (normal or chaikin)"},
    };
    for (const auto &k : cases) {
        const std::string path = dir / "bad.obj";
        write_file(path, c.obj + "# a comment\n" + k.tag);
        RunResult r = run({g_tool, "info", path});
        const std::string want = "ccsmooth: " + path + ":" + std::to_string(base + 2) + ": " + k.reason + "\n";
        CHECK_MSG(r.status == 1 && r.err == want, "%s: exit %d, '%s', expected '%s'", k.tag, r.status,
                  r.err.c_str(), want.c_str());
    }
}

// half: the upper half alone, whose boundary is the equator: the same curve
// (an infinitely sharp crease splits the surface into two open ones), a
// check of this test against the library's boundaries.
double angle_deg(const double *a, const float *b)
{
    const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double lb = std::sqrt(static_cast<double>(b[0]) * b[0] + static_cast<double>(b[1]) * b[1] +
                                static_cast<double>(b[2]) * b[2]);
    const double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
    return std::acos(std::max(-1.0, std::min(1.0, c))) * 180 / 3.14159265358979323846;
}

// Distinct positions (the points).
size_t welded_count(const GltfData &g)
{
    std::map<std::array<float, 3>, int> weld;
    const std::vector<float> &pos = g["POSITION"];
    for (size_t v = 0; v < g.vertex_count; ++v) weld.emplace(std::array<float, 3>{pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]}, 0);
    return weld.size();
}

// The equator crease (8 crease vertices, 8 << level points at z = 0): a
// vertex per side there, whose triangles stay on its side and whose normal
// is theirs.
void check_equator_sides(const GltfData &g, int level)
{
    const std::vector<float> &pos = g["POSITION"], &nrm = g["NORMAL"];
    const size_t points = welded_count(g), extra = static_cast<size_t>(8 << level);
    CHECK_MSG(g.vertex_count == points + extra, "equator: %zu vertices, %zu points + %zu expected", g.vertex_count,
              points, extra);
    std::vector<double> side(g.vertex_count, 0), mesh(3 * g.vertex_count, 0);
    long long crossing = 0;
    for (size_t t = 0; 3 * t < g.indices.size(); ++t) {
        const uint32_t *tri = &g.indices[3 * t];
        double z = 0, e[2][3], n[3];
        for (int k = 0; k < 3; ++k) z += pos[3 * tri[k] + 2];
        for (int k = 0; k < 2; ++k)
            for (int x = 0; x < 3; ++x) e[k][x] = pos[3 * tri[k + 1] + x] - pos[3 * tri[0] + x];
        n[0] = e[0][1] * e[1][2] - e[0][2] * e[1][1];
        n[1] = e[0][2] * e[1][0] - e[0][0] * e[1][2];
        n[2] = e[0][0] * e[1][1] - e[0][1] * e[1][0];
        for (int k = 0; k < 3; ++k) {
            if (side[tri[k]] * z < 0) ++crossing;
            side[tri[k]] = z;
            for (int x = 0; x < 3; ++x) mesh[3 * tri[k] + x] += n[x];
        }
    }
    CHECK_MSG(crossing == 0, "equator: %lld triangle corners on the other side of their vertex's", crossing);
    size_t on = 0;
    double worst = 0, least_kink = 180;
    std::map<std::array<float, 3>, size_t> other;
    for (size_t v = 0; v < g.vertex_count; ++v) {
        if (std::fabs(pos[3 * v + 2]) > 1e-6) continue;
        ++on;
        worst = std::max(worst, angle_deg(&mesh[3 * v], &nrm[3 * v]));
        auto it = other.emplace(std::array<float, 3>{pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]}, v);
        if (!it.second) {
            const double a[3] = {nrm[3 * it.first->second], nrm[3 * it.first->second + 1], nrm[3 * it.first->second + 2]};
            least_kink = std::min(least_kink, angle_deg(a, &nrm[3 * v]));
        }
    }
    std::printf("  equator crease: %zu vertices at z = 0 for %zu points; normals within %.2f deg of their side's "
                "triangles, the sides at least %.1f deg apart\n",
                on, other.size(), worst, least_kink);
    CHECK_MSG(on == 2 * extra && other.size() == extra, "equator: %zu vertices at %zu points at z = 0", on,
              other.size());
    CHECK_MSG(worst < 5.0, "equator: a crease vertex's normal %.2f deg from its side's triangles", worst);
    CHECK_MSG(least_kink > 10.0, "equator: the sides' normals only %.2f deg apart", least_kink);
}

void test_equator(const TempDir &dir, bool half)
{
    const SplitCube c = split_cube(half);
    const char *what = half ? "upper half (boundary)" : "equator crease";
    std::string loop;
    for (int k = 0; k < 8; ++k) loop += c.pair(kEquator[k], kEquator[(k + 1) % 8]);
    const std::string path = dir / "equator.obj";
    write_file(path, c.obj + (half ? std::string() : "t crease 16/1/0" + loop + " 10\n"));
    const int level = 3;
    GltfData g;
    RunResult r;
    if (!tessellate(path, dir / "equator.glb", level, g, r)) {
        CHECK_MSG(false, "%s: exit %d: %s", what, r.status, r.err.c_str());
        return;
    }
    if (!half) CHECK_MSG(watertight_defects(g) == 0, "equator: %lld watertightness defects", watertight_defects(g));
    if (!half) check_equator_sides(g, level);
    double P[8][3];
    for (int k = 0; k < 8; ++k)
        for (int x = 0; x < 3; ++x) P[k][x] = kEquator[k][static_cast<size_t>(x)];
    // The surface is symmetric in z, so its points at z = 0 are the crease.
    const std::vector<float> &pos = g["POSITION"];
    size_t on = 0;
    double worst = 0;
    std::map<std::array<float, 3>, int> distinct;
    for (size_t v = 0; v < g.vertex_count; ++v) {
        if (std::fabs(pos[3 * v + 2]) > 1e-6) continue;
        if (!distinct.emplace(std::array<float, 3>{pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]}, 0).second) continue;
        const double q[3] = {pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]};
        worst = std::max(worst, distance_to_bspline(P, 8, q));
        ++on;
    }
    std::printf("  %s: %zu points at z = 0, farthest %.3g from the B-spline\n", what, on, worst);
    CHECK_MSG(on == static_cast<size_t>(8 << level), "%s: %zu points at z = 0, expected %d", what, on, 8 << level);
    CHECK_MSG(worst < 1e-6, "%s: a point %.3g from the B-spline of the equator", what, worst);
}

// Every vertex of a triangle on a control face of the all-sharp cube has
// that face's flat normal, its crease border and corners included: each
// face is a grid of its own ((2^level + 1)^2 vertices).
void check_flat_normals(const ccs_obj &o, const GltfData &g, int level)
{
    std::vector<std::array<double, 3>> flat;
    for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f], ++f) {
        std::array<double, 3> n = {0, 0, 0};  // Newell
        for (int k = 0; k < o.face_sizes[f]; ++k) {
            const double *a = &o.positions[3 * o.face_vertices[at + k]];
            const double *b = &o.positions[3 * o.face_vertices[at + (k + 1) % o.face_sizes[f]]];
            n[0] += (a[1] - b[1]) * (a[2] + b[2]);
            n[1] += (a[2] - b[2]) * (a[0] + b[0]);
            n[2] += (a[0] - b[0]) * (a[1] + b[1]);
        }
        const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        flat.push_back({n[0] / l, n[1] / l, n[2] / l});
    }
    const std::vector<float> &pos = g["POSITION"], &nrm = g["NORMAL"];
    double worst = 0;
    std::vector<int> face_of(g.vertex_count, -1);
    long long shared = 0;
    for (size_t t = 0; 3 * t < g.indices.size(); ++t) {
        const uint32_t *tri = &g.indices[3 * t];
        double c[3] = {0, 0, 0};
        for (int k = 0; k < 3; ++k)
            for (int x = 0; x < 3; ++x) c[x] += pos[3 * tri[k] + x] / 3;
        // The control face whose plane (at distance 1) holds the triangle:
        // the others' are farther out along their normals.
        int best = -1;
        double bd = -1e300;
        for (size_t f = 0; f < flat.size(); ++f) {
            const double d = c[0] * flat[f][0] + c[1] * flat[f][1] + c[2] * flat[f][2];
            if (d > bd) { bd = d; best = static_cast<int>(f); }
        }
        for (int k = 0; k < 3; ++k) {
            if (face_of[tri[k]] >= 0 && face_of[tri[k]] != best) ++shared;
            face_of[tri[k]] = best;
            for (int x = 0; x < 3; ++x)
                worst = std::max(worst, std::fabs(nrm[3 * tri[k] + x] - flat[static_cast<size_t>(best)][static_cast<size_t>(x)]));
        }
    }
    const size_t grid = static_cast<size_t>(((1 << level) + 1) * ((1 << level) + 1));
    std::printf("  all-sharp cube: %zu vertices (%zu points), normals %.3g from their face's flat normal\n",
                g.vertex_count, welded_count(g), worst);
    CHECK_MSG(g.vertex_count == static_cast<size_t>(o.face_count) * grid, "sharp cube: %zu vertices, expected %zu",
              g.vertex_count, static_cast<size_t>(o.face_count) * grid);
    CHECK_MSG(shared == 0, "sharp cube: %lld vertices shared between faces", shared);
    CHECK_MSG(worst < 1e-5, "sharp cube: a normal %.3g from its face's flat normal", worst);
}

// A lone crease edge between two darts: only its inner points split.
void test_dart(const TempDir &dir)
{
    const SplitCube c = split_cube();
    const std::string path = dir / "dart.obj";
    write_file(path, c.obj + "t crease 2/1/0" + c.pair({0, 0, 1}, {1, 0, 1}) + " 10\n");
    const int level = 3;
    GltfData g;
    RunResult r;
    if (!tessellate(path, dir / "dart.glb", level, g, r)) {
        CHECK_MSG(false, "dart: exit %d: %s", r.status, r.err.c_str());
        return;
    }
    const size_t points = welded_count(g), extra = static_cast<size_t>((1 << level) - 1);
    std::printf("  dart edge: %zu vertices for %zu points\n", g.vertex_count, points);
    CHECK_MSG(g.vertex_count == points + extra, "dart: %zu vertices, %zu points + %zu expected", g.vertex_count,
              points, extra);
    CHECK_MSG(watertight_defects(g) == 0, "dart: %lld watertightness defects", watertight_defects(g));
}

void test_sharp_cube(const TempDir &dir)
{
    const std::string cube = data_mesh("catmark_cube");
    ccs_obj o;
    char msg[256];
    CHECK(ccs_obj_load(cube.c_str(), &o, msg, sizeof msg) == 0);
    std::string tags = "t crease 24/1/0";
    std::map<std::pair<int, int>, int> seen;
    for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f], ++f)
        for (int k = 0; k < o.face_sizes[f]; ++k) {
            const int a = o.face_vertices[at + k], b = o.face_vertices[at + (k + 1) % o.face_sizes[f]];
            if (seen.emplace(std::make_pair(std::min(a, b), std::max(a, b)), 0).second)
                tags += " " + std::to_string(a) + " " + std::to_string(b);
        }
    CHECK(seen.size() == 12);
    const std::string path = dir / "sharp_cube.obj";
    write_file(path, read_file(cube) + tags + " 10\n");
    GltfData g;
    RunResult r;
    if (tessellate(path, dir / "sharp_cube.glb", 3, g, r)) {
        CHECK_MSG(watertight_defects(g) == 0, "sharp cube: %lld watertightness defects", watertight_defects(g));
        // Every point on the plane of a control face, inside it: the control
        // cube (a square prism of half-diagonal sqrt 2 in xy, z in [-1, 1]).
        const std::vector<float> &pos = g["POSITION"];
        double worst = 0;
        for (size_t v = 0; v < g.vertex_count; ++v) {
            const double x = pos[3 * v], y = pos[3 * v + 1], z = pos[3 * v + 2];
            const double side = std::max(std::fabs(x + y), std::fabs(x - y)) / std::sqrt(2.0);
            worst = std::max(worst, std::fabs(std::max(side, std::fabs(z)) - 1.0));
        }
        std::printf("  all-sharp cube: points %.3g off the control cube\n", worst);
        CHECK_MSG(worst < 1e-6, "sharp cube: a point %.3g off the control cube", worst);
        check_flat_normals(o, g, 3);
    } else {
        CHECK_MSG(false, "sharp cube: exit %d: %s", r.status, r.err.c_str());
    }
    // Face centres: the centroid of the face's control points.
    std::string samples;
    for (int f = 0; f < o.face_count; ++f) samples += std::to_string(f) + " 0.5 0.5\n";
    r = run({g_tool, "eval", path}, samples);
    std::istringstream in(r.out);
    double worst = 0;
    bool ok = r.status == 0;
    for (int f = 0, at = 0; f < o.face_count && ok; at += o.face_sizes[f], ++f) {
        double p[9], centroid[3] = {0, 0, 0};
        for (int k = 0; k < 9 && ok; ++k) ok = static_cast<bool>(in >> p[k]);
        for (int k = 0; k < 4; ++k)
            for (int x = 0; x < 3; ++x) centroid[x] += o.positions[3 * o.face_vertices[at + k] + x] / 4;
        if (ok) worst = std::max(worst, std::sqrt(dist2(p, centroid)));
    }
    CHECK_MSG(ok, "sharp cube eval: exit %d: %s", r.status, r.err.c_str());
    std::printf("  all-sharp cube: face centres %.3g from the face centroids\n", worst);
    CHECK_MSG(worst < 1e-12, "sharp cube: a face centre %.3g from its face's centroid", worst);
    ccs_obj_free(&o);
}

// Mean distance from the z axis of the distinct points at z = 0 (the
// equator: the surface is symmetric in z), and their number.
double equator_radius(const GltfData &g, size_t *count)
{
    std::map<std::array<float, 3>, int> distinct;
    const std::vector<float> &pos = g["POSITION"];
    double sum = 0;
    for (size_t v = 0; v < g.vertex_count; ++v) {
        if (std::fabs(pos[3 * v + 2]) > 1e-6) continue;
        if (!distinct.emplace(std::array<float, 3>{pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]}, 0).second) continue;
        sum += std::hypot(static_cast<double>(pos[3 * v]), static_cast<double>(pos[3 * v + 1]));
    }
    *count = distinct.size();
    return distinct.empty() ? 0 : sum / static_cast<double>(distinct.size());
}

// `eval` of path at samples ("face u v" lines): the positions, 3 a sample;
// empty on failure (reported).
std::vector<double> eval_points(const std::string &path, const std::string &samples)
{
    RunResult r = run({g_tool, "eval", path}, samples);
    std::vector<double> out;
    std::istringstream in(r.out);
    double x[9];
    while (in >> x[0] >> x[1] >> x[2] >> x[3] >> x[4] >> x[5] >> x[6] >> x[7] >> x[8]) out.insert(out.end(), x, x + 3);
    CHECK_MSG(r.status == 0 && !out.empty(), "eval %s: exit %d: %s", path.c_str(), r.status, r.err.c_str());
    if (r.status != 0) out.clear();
    return out;
}

double max_difference(const std::vector<double> &a, const std::vector<double> &b)
{
    if (a.empty() || a.size() != b.size()) return -1;
    double d = 0;
    for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
    return d;
}

// Semi-sharp values reach the library (issue 18): an equator of sharpness 2
// is neither the smooth surface nor the crease, and smooth in the limit (no
// vertex split); chaikin differs from uniform where neighbouring edges'
// sharpness differs; a semi-sharp vertex lies between smooth and corner.
void test_semi_sharp(const TempDir &dir)
{
    const SplitCube c = split_cube();
    std::string loop;
    for (int k = 0; k < 8; ++k) loop += c.pair(kEquator[k], kEquator[(k + 1) % 8]);
    const int level = 3;
    const size_t expect = static_cast<size_t>(8 << level);
    double radius[3] = {0, 0, 0};  // s = 0, 2, 10
    const char *sharpness[3] = {"0", "2", "10"};
    for (int k = 0; k < 3; ++k) {
        const std::string path = dir / ("semi" + std::string(sharpness[k]) + ".obj");
        write_file(path, c.obj + "t crease 16/1/0" + loop + " " + sharpness[k] + "\n");
        const std::string glb = dir / ("semi" + std::string(sharpness[k]) + ".glb");
        GltfData g;
        RunResult r;
        if (!tessellate(path, glb, level, g, r)) {
            CHECK_MSG(false, "equator s = %s: exit %d: %s", sharpness[k], r.status, r.err.c_str());
            return;
        }
        CHECK_MSG(!contains(r.err, "warning"), "equator s = %s: %s", sharpness[k], r.err.c_str());
        CHECK_MSG(watertight_defects(g) == 0, "equator s = %s: %lld watertightness defects", sharpness[k],
                  watertight_defects(g));
        size_t on = 0;
        radius[k] = equator_radius(g, &on);
        CHECK_MSG(on == expect, "equator s = %s: %zu points at z = 0, expected %zu", sharpness[k], on, expect);
        if (k < 2)  // smooth in the limit: one vertex per point
            CHECK_MSG(g.vertex_count == welded_count(g), "equator s = %s: %zu vertices for %zu points", sharpness[k],
                      g.vertex_count, welded_count(g));
        if (k == 1) {
            g_outputs.push_back(glb);
            const std::string gltf = dir / "semi2_curv.gltf";
            r = run({g_tool, "tessellate", path, "-o", gltf, "--level", "2", "--curvature", "--quiet"});
            CHECK_MSG(r.status == 0, "equator s = 2 --curvature: exit %d: %s", r.status, r.err.c_str());
            if (r.status == 0) g_outputs.push_back(gltf);
            const std::string tol = dir / "semi2_tol.glb";
            r = run({g_tool, "tessellate", path, "-o", tol, "--tolerance", "0.002", "--quiet"});
            CHECK_MSG(r.status == 0, "equator s = 2 --tolerance: exit %d: %s", r.status, r.err.c_str());
            if (r.status == 0) {
                GltfData t;
                std::string err;
                CHECK_MSG(load_gltf(tol, t, err) && watertight_defects(t) == 0, "equator s = 2 --tolerance: %s",
                          err.c_str());
                g_outputs.push_back(tol);
            }
            r = run({g_tool, "info", path});
            // The mesh is refined ceil(2) = 2 steps (1 without semi-sharp values).
            CHECK_MSG(r.status == 0 &&
                          contains(r.out, "crease edges: 8: 0 infinitely sharp, 8 semi-sharp (largest sharpness 2)\n") &&
                          contains(r.out, "isolation level (plain Catmull-Clark steps before patching): 2 (semi-sharp "
                                          "values, largest sharpness 2, need 2 steps)\n"),
                      "info equator s = 2: exit %d: %s%s", r.status, r.err.c_str(), r.out.c_str());
        }
    }
    std::printf("  equator: mean radius at z = 0: %.6f smooth, %.6f at sharpness 2, %.6f at 10\n", radius[0],
                radius[1], radius[2]);
    CHECK_MSG(radius[0] + 1e-3 < radius[1] && radius[1] + 1e-3 < radius[2],
              "equator at sharpness 2 (radius %.6f) not between smooth (%.6f) and sharp (%.6f)", radius[1], radius[0],
              radius[2]);

    // eval: every ptex face's centre and corners.
    std::string samples;
    for (int f = 0; f < 24; ++f)
        for (const char *uv : {"0.5 0.5", "0 0", "1 0", "1 1", "0 1", "0.25 0"})
            samples += std::to_string(f) + " " + uv + "\n";
    const std::vector<double> p0 = eval_points(dir / "semi0.obj", samples),
                              p2 = eval_points(dir / "semi2.obj", samples),
                              p10 = eval_points(dir / "semi10.obj", samples);
    const double d0 = max_difference(p2, p0), d10 = max_difference(p2, p10);
    std::printf("  equator: eval at sharpness 2 differs from 0 by %.3g, from 10 by %.3g\n", d0, d10);
    CHECK_MSG(d0 > 1e-3 && d10 > 1e-3, "eval: sharpness 2 vs 0: %.3g, vs 10: %.3g", d0, d10);

    // Chaikin: the equator's edges alternately 1 and 3.
    std::string mixed;
    for (int k = 0; k < 8; ++k) mixed += "t crease 2/1/0" + c.pair(kEquator[k], kEquator[(k + 1) % 8]) + (k % 2 ? " 3\n" : " 1\n");
    write_file(dir / "mixed.obj", c.obj + mixed);
    write_file(dir / "mixed_chaikin.obj", c.obj + mixed + "t creasemethod 0/0/1 chaikin\n");
    write_file(dir / "semi2_chaikin.obj", c.obj + "t crease 16/1/0" + loop + " 2\nt creasemethod 0/0/1 chaikin\n");
    const double dc = max_difference(eval_points(dir / "mixed.obj", samples), eval_points(dir / "mixed_chaikin.obj", samples));
    const double dsame = max_difference(p2, eval_points(dir / "semi2_chaikin.obj", samples));
    std::printf("  chaikin against uniform: %.3g with sharpness 1 and 3 alternating, %.3g with 2 everywhere\n", dc,
                dsame);
    CHECK_MSG(dc > 1e-6, "chaikin gives the uniform surface (%.3g) with unequal sharpness", dc);
    CHECK_MSG(dsame >= 0 && dsame < 1e-12, "chaikin differs from uniform (%.3g) with equal sharpness", dsame);

    // A semi-sharp vertex: the cube corner (1, 1, 1) (at (0.5, 0.5, 1)).
    const int v = c.at(1, 1, 1);
    std::istringstream faces(c.obj);
    std::string line;
    int face = -1, corner = -1;
    for (int f = 0; std::getline(faces, line) && face < 0;) {
        if (line.compare(0, 2, "f ") != 0) continue;
        std::istringstream fl(line.substr(2));
        int id;
        for (int k = 0; fl >> id; ++k)
            if (id - 1 == v) { face = f; corner = k; }
        ++f;
    }
    CHECK(face >= 0);
    const char *corner_uv[4] = {"0 0", "1 0", "1 1", "0 1"};
    const std::string at = std::to_string(face) + " " + corner_uv[corner >= 0 ? corner : 0] + "\n";
    double off[3] = {0, 0, 0};
    const char *vs[3] = {"0", "1.5", "10"};
    for (int k = 0; k < 3; ++k) {
        const std::string path = dir / ("vertex" + std::string(vs[k]) + ".obj");
        write_file(path, c.obj + "t corner 1/1/0 " + std::to_string(v) + " " + vs[k] + "\n");
        const std::vector<double> p = eval_points(path, at);
        if (p.size() != 3) return;
        off[k] = std::fabs(p[0] - 0.5) + std::fabs(p[1] - 0.5) + std::fabs(p[2] - 1);
        if (k == 1) {
            const std::string glb = dir / "vertex1.5.glb";
            GltfData g;
            RunResult r;
            if (tessellate(path, glb, level, g, r)) {
                CHECK_MSG(watertight_defects(g) == 0, "vertex s = 1.5: %lld watertightness defects",
                          watertight_defects(g));
                g_outputs.push_back(glb);
            } else {
                CHECK_MSG(false, "vertex s = 1.5: exit %d: %s", r.status, r.err.c_str());
            }
            r = run({g_tool, "info", path});
            CHECK_MSG(r.status == 0 && contains(r.out, "sharp vertices (t corner): 1: 0 infinitely sharp (corners), 1 "
                                                       "semi-sharp (largest sharpness 1.5)\n"),
                      "info vertex s = 1.5: exit %d: %s%s", r.status, r.err.c_str(), r.out.c_str());
        }
    }
    std::printf("  cube corner: limit point %.3g from the control point at sharpness 1.5, %.3g at 0, %.2g at 10\n",
                off[1], off[0], off[2]);
    CHECK_MSG(off[2] < 1e-14 && off[1] > 1e-6 && off[1] < off[0],
              "cube corner: %.3g off at sharpness 1.5, %.3g at 0, %.3g at 10", off[1], off[0], off[2]);
}

// A mesh whose semi-sharp value needs more memory than there is: the error
// says which value it is, where, and what it costs (a malloc refused under
// a 512 MB address-space limit, whatever the machine's overcommit).
void test_semi_sharp_memory(const TempDir &dir)
{
    const int n = 60;
    std::string obj;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) obj += "v " + std::to_string(i) + " " + std::to_string(j) + " 0\n";
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            int a = j * (n + 1) + i + 1;
            obj += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + n + 2) + " " +
                   std::to_string(a + n + 1) + "\n";
        }
    // A crease across the grid: its region (the faces around it and their
    // ring, some 300 of the 3600) needs gigabytes at 7 steps.
    const int row = 30 * (n + 1), line = (n + 1) * (n + 1) + n * n + 1;
    obj += "t crease " + std::to_string(2 * n) + "/" + std::to_string(n) + "/0";
    for (int i = 0; i < n; ++i) obj += " " + std::to_string(row + i) + " " + std::to_string(row + i + 1);
    for (int i = 0; i < n; ++i) obj += " 6.5";
    obj += "\n";
    const std::string path = dir / "semi_big.obj", glb = dir / "semi_big.glb";
    write_file(path, obj);
    // A sanitizer build cannot start under the limit (its shadow memory).
    if (run({"sh", "-c", "ulimit -v 524288 && exec \"$0\" --version", g_tool}).status != 0) {
        std::printf("  semi-sharp out of memory: not checked (the tool does not start under a 512 MB limit)\n");
        return;
    }
    RunResult r = run({"sh", "-c", "ulimit -v 524288 && exec \"$0\" tessellate \"$1\" -o \"$2\"", g_tool, path, glb});
    const std::string want = "the semi-sharp value 6.5 at " + path + ":" + std::to_string(line) +
                             " refines the faces around it 7 steps (4^7 patches a face)";
    CHECK_MSG(r.status != 0 && contains(r.err, "out of memory") && contains(r.err, want) && !file_exists(glb),
              "semi-sharp out of memory: exit %d: %s", r.status, r.err.c_str());
}

int validate(const std::string &script)
{
    int r = validate_outputs(script, g_outputs);
    CHECK_MSG(r != 1, "the glTF validator found problems (above)");
    return r;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    g_tool = argv[1];
    TempDir dir;
    test_tags(dir);
    test_errors(dir);
    test_equator(dir, true);
    test_equator(dir, false);
    test_dart(dir);
    test_sharp_cube(dir);
    test_semi_sharp(dir);
    test_semi_sharp_memory(dir);
    if (argc > 2 && validate(argv[2]) == 77) return tu_failures ? 1 : 77;
    return TEST_RESULT();
}
