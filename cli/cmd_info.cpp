// `ccsmooth info`: what is in a control mesh and whether it is supported.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "mesh_boundary.h"
#include "surface_loader.h"

namespace ccs_cli {

namespace {

const char kHelp[] =
    "Usage: ccsmooth info IN.obj [--scheme cc|paper|tuned] [--delta D]\n"
    "                  [--boundary edge-and-corner|edge-only]\n"
    "\n"
    "Prints vertex and face counts, faces by size, the valence histogram,\n"
    "extraordinary vertices, the boundary (edges, vertices, boundary vertices of\n"
    "other than two faces, corners, the boundary interpolation and where it came\n"
    "from), the creases (`t crease` edges, infinitely sharp and semi-sharp, the\n"
    "largest semi-sharp value; darts and crease vertices), the sharp vertices\n"
    "(`t corner`, likewise), the crease method, non-manifold problems, whether\n"
    "ccsmooth supports the mesh (the answer of ccs_surface_build) and, if so,\n"
    "the isolation level the build chose.\n"
    "Exit status: 0 supported, 1 not supported or unreadable, 2 bad arguments.\n"
    "\n"
    "Options:\n"
    CCS_CLI_SCHEME_HELP
    CCS_CLI_BOUNDARY_HELP;

struct Dsu {
    std::vector<int> parent;
    explicit Dsu(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int x)
    {
        while (parent[static_cast<size_t>(x)] != x) {
            parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
            x = parent[static_cast<size_t>(x)];
        }
        return x;
    }
    void unite(int a, int b) { parent[static_cast<size_t>(find(a))] = find(b); }
};

// ", largest sharpness S" for semi-sharp values, nothing without them.
std::string largest(double s)
{
    if (!(s > 0)) return "";
    char buf[64];
    std::snprintf(buf, sizeof buf, " (largest sharpness %g)", s);
    return buf;
}

std::string histogram(const std::map<int, long long> &h)
{
    std::string s;
    for (const auto &kv : h) s += (s.empty() ? "" : " ") + std::to_string(kv.first) + ":" + std::to_string(kv.second);
    return s.empty() ? "-" : s;
}

}  // namespace

int run_info(int argc, char **argv)
{
    const std::string cmd = "info";
    std::string input;
    SchemeChoice scheme;
    BoundaryChoice boundary_flag;
    bool rule_given = false, delta_given = false;
    for (int i = 0; i < argc; ++i) {
        std::string a = argv[i], err;
        if (a == "-h" || a == "--help") {
            std::fputs(kHelp, stdout);
            return kExitOk;
        }
        int s = parse_scheme_option(argc, argv, &i, scheme, &delta_given, err);
        if (s < 0) return usage_error(cmd, err);
        if (s > 0) {
            if (a == "--scheme") rule_given = true;
            continue;
        }
        s = parse_boundary_option(argc, argv, &i, boundary_flag, err);
        if (s < 0) return usage_error(cmd, err);
        if (s > 0) continue;
        if (!a.empty() && a[0] == '-') return usage_error(cmd, "unknown option '" + a + "'");
        if (!input.empty()) return usage_error(cmd, "unexpected argument '" + a + "'");
        input = a;
    }
    if (input.empty()) return usage_error(cmd, "no input OBJ file");
    std::string err;
    if (!finish_scheme(scheme, rule_given, delta_given, err)) return usage_error(cmd, err);

    LoadedMesh mesh;
    if (!mesh.load(input, err, boundary_flag)) {
        std::fprintf(stderr, "ccsmooth: %s\n", err.c_str());
        return kExitFailure;
    }
    std::fputs(mesh.tag_warnings().c_str(), stderr);
    const ccs_obj &o = mesh.obj();
    const TagPlan &tags = mesh.tags();

    // Corners, and the edges they start.
    std::vector<int> corner_face, corner_start;
    std::map<std::pair<int, int>, std::vector<int>> edges;  // (min,max) -> corners
    std::map<int, long long> sizes;
    long long repeated = 0;  // faces, not pairs of corners
    std::vector<int> used(static_cast<size_t>(o.vertex_count), 0);
    // last_face[v] = 1 + the last face that named v: a repeat in O(face size)
    std::vector<int> last_face(static_cast<size_t>(o.vertex_count), 0);
    for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f], ++f) {
        int n = o.face_sizes[f];
        ++sizes[n];
        corner_start.push_back(at);
        bool repeats = false;
        for (int k = 0; k < n; ++k) {
            int a = o.face_vertices[at + k], b = o.face_vertices[at + (k + 1) % n];
            used[static_cast<size_t>(a)] = 1;
            if (last_face[static_cast<size_t>(a)] == f + 1) repeats = true;
            last_face[static_cast<size_t>(a)] = f + 1;
            if (a != b) edges[{std::min(a, b), std::max(a, b)}].push_back(at + k);
        }
        repeated += repeats;
    }
    long long boundary = 0, nonmanifold_edges = 0, flipped = 0;
    std::vector<std::vector<int>> vertex_edges(static_cast<size_t>(o.vertex_count));
    size_t corners = static_cast<size_t>(std::accumulate(o.face_sizes, o.face_sizes + o.face_count, 0LL));
    std::vector<int> corner_vertex(corners), corner_next(corners), corner_prev(corners);
    for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f], ++f) {
        int n = o.face_sizes[f];
        for (int k = 0; k < n; ++k) {
            corner_vertex[static_cast<size_t>(at + k)] = o.face_vertices[at + k];
            corner_next[static_cast<size_t>(at + k)] = at + (k + 1) % n;
            corner_prev[static_cast<size_t>(at + k)] = at + (k + n - 1) % n;
        }
    }
    // Corners around a vertex joined across shared edges: more than one
    // group is a non-manifold vertex.
    Dsu fans(corners);
    std::vector<int> is_boundary_vertex(static_cast<size_t>(o.vertex_count), 0);
    for (const auto &kv : edges) {
        const std::vector<int> &c = kv.second;
        int a = kv.first.first, b = kv.first.second;
        vertex_edges[static_cast<size_t>(a)].push_back(b);
        vertex_edges[static_cast<size_t>(b)].push_back(a);
        if (c.size() == 1) {
            ++boundary;
            is_boundary_vertex[static_cast<size_t>(a)] = is_boundary_vertex[static_cast<size_t>(b)] = 1;
        } else if (c.size() > 2) {
            ++nonmanifold_edges;
        } else {
            int c0 = c[0], c1 = c[1];
            if (corner_vertex[static_cast<size_t>(c0)] == corner_vertex[static_cast<size_t>(c1)]) ++flipped;
            // c0 starts the edge at vertex x and ends at y (its next corner).
            int c0n = corner_next[static_cast<size_t>(c0)], c1n = corner_next[static_cast<size_t>(c1)];
            if (corner_vertex[static_cast<size_t>(c0)] == corner_vertex[static_cast<size_t>(c1n)]) {
                fans.unite(c0, c1n);
                fans.unite(c0n, c1);
            } else {
                fans.unite(c0, c1);
                fans.unite(c0n, c1n);
            }
        }
    }
    std::map<int, long long> valences;
    long long unused = 0, interior_ev = 0, boundary_vertices = 0, nonmanifold_vertices = 0;
    std::map<int, long long> ev_valences;
    std::vector<std::vector<int>> vertex_corners(static_cast<size_t>(o.vertex_count));
    for (size_t c = 0; c < corners; ++c) vertex_corners[static_cast<size_t>(corner_vertex[c])].push_back(static_cast<int>(c));
    for (int v = 0; v < o.vertex_count; ++v) {
        if (!used[static_cast<size_t>(v)]) { ++unused; continue; }
        int val = static_cast<int>(vertex_edges[static_cast<size_t>(v)].size());
        ++valences[val];
        if (is_boundary_vertex[static_cast<size_t>(v)]) ++boundary_vertices;
        else if (val != 4) { ++interior_ev; ++ev_valences[val]; }
        std::vector<int> roots;
        for (int c : vertex_corners[static_cast<size_t>(v)]) roots.push_back(fans.find(c));
        std::sort(roots.begin(), roots.end());
        if (std::unique(roots.begin(), roots.end()) - roots.begin() > 1) ++nonmanifold_vertices;
    }

    std::printf("file: %s\n", input.c_str());
    std::printf("vertices: %d (%lld in no face)\n", o.vertex_count, unused);
    std::printf("faces: %d, by size: %s\n", o.face_count, histogram(sizes).c_str());
    std::printf("edges: %zu\n", edges.size());
    std::printf("texture coordinates: %s\n", o.face_texcoords ? "yes" : "no");
    std::printf("valence histogram: %s\n", histogram(valences).c_str());
    std::printf("extraordinary vertices (interior, valence != 4): %lld, by valence: %s\n", interior_ev,
                histogram(ev_valences).c_str());
    std::printf("boundary edges: %lld (%lld boundary vertices)\n", boundary, boundary_vertices);
    const MeshBoundary mb = mesh_boundary(o, tags.boundary, tags.corners);
    {
        std::map<int, long long> bev;
        long long tagged = 0, one_face = 0;  // one_face: untagged
        for (int v = 0; v < o.vertex_count; ++v) {
            const size_t x = static_cast<size_t>(v);
            if (mb.on_boundary[x] && mb.faces[x] != 2) ++bev[mb.faces[x]];
            tagged += mb.tagged[x];
            one_face += mb.on_boundary[x] && mb.faces[x] == 1 && !mb.tagged[x];
        }
        long long bev_total = 0;
        for (const auto &kv : bev) bev_total += kv.second;
        std::printf("boundary extraordinary vertices (faces != 2): %lld, by faces: %s\n", bev_total,
                    histogram(bev).c_str());
        const bool ec = tags.boundary == ccs_boundary_edge_and_corner;
        std::string smooth = !ec && one_face ? " (edge-only keeps " + std::to_string(one_face) + " smooth)" : "";
        std::printf("corners (interpolated vertices): %lld: %lld tagged (t corner), %lld boundary vertices of one "
                    "face%s\n",
                    tagged + (ec ? one_face : 0), tagged, ec ? one_face : 0, smooth.c_str());
        if (!tags.error.empty())
            std::printf("boundary interpolation: not supported (%s)\n", tags.boundary_source.c_str());
        else
            std::printf("boundary interpolation: %s (%s)\n", boundary_name(tags.boundary),
                        tags.boundary_source.c_str());
    }
    {
        // Sdc's rule at an interior vertex from its crease edges: 1 dart,
        // 2 crease, 3 or more corner.
        std::vector<int> sharp(static_cast<size_t>(o.vertex_count), 0);
        for (int v : tags.crease_vertices) ++sharp[static_cast<size_t>(v)];
        long long by_rule[3] = {0, 0, 0};
        for (int v = 0; v < o.vertex_count; ++v) {
            const size_t x = static_cast<size_t>(v);
            if (sharp[x] > 0 && !mb.on_boundary[x]) ++by_rule[std::min(sharp[x], 3) - 1];
        }
        const size_t crease_edges = tags.crease_sharpness.size();
        std::printf("crease edges: %zu: %zu infinitely sharp, %d semi-sharp%s\n", crease_edges,
                    crease_edges - static_cast<size_t>(tags.crease_semi_sharp), tags.crease_semi_sharp,
                    largest(tags.crease_semi_sharp_max).c_str());
        std::printf("crease tags: %d pairs: %d repeated (the later holds), %d sharpness 0 (smooth), %d not an "
                    "edge (ignored)\n",
                    tags.crease_pairs, tags.crease_repeated, tags.crease_smooth, tags.crease_not_edges);
        std::printf("interior crease vertices: %lld: darts (one crease edge) %lld, creases (two) %lld, corners "
                    "(three or more) %lld\n",
                    by_rule[0] + by_rule[1] + by_rule[2], by_rule[0], by_rule[1], by_rule[2]);
        std::printf("sharp vertices (t corner): %zu: %zu infinitely sharp (corners), %d semi-sharp%s\n",
                    tags.corners.size() + tags.sharp_vertices.size(), tags.corners.size(), tags.semi_sharp,
                    largest(tags.semi_sharp_max).c_str());
        std::printf("corner tags: %d vertex entries: %d repeated (the later holds), %d sharpness 0 (smooth)\n",
                    o.corner_count, tags.corner_repeated, tags.smooth);
        std::printf("crease method: %s (%s%s)\n", tags.crease_method == ccs_crease_chaikin ? "chaikin" : "uniform",
                    tags.crease_method_source.c_str(),
                    tags.crease_method != ccs_crease_chaikin || tags.crease_semi_sharp || tags.semi_sharp
                        ? ""
                        : "; no semi-sharp value: no effect");
    }
    std::printf("non-manifold edges (more than two faces): %lld\n", nonmanifold_edges);
    std::printf("edges used twice in one direction (inconsistent orientation): %lld\n", flipped);
    std::printf("non-manifold vertices (faces form more than one fan): %lld\n", nonmanifold_vertices);
    std::printf("faces repeating a vertex: %lld\n", repeated);
    if (!tags.ignored.empty()) std::printf("tags not honoured: %s\n", tags.ignored.c_str());
    std::printf("scheme: %s\n", scheme.describe().c_str());

    ccs_status st;
    if (!mesh.build(scheme, err, &st)) {
        std::printf("supported: no (%s)\n",
                    tags.error.empty() ? ccs_status_string(st) : "boundary interpolation");
        std::printf("reason: %s\n", err.c_str());
        return kExitFailure;
    }
    std::printf("supported: yes\n");
    std::printf("ptex faces: %d\n", ccs_surface_ptex_face_count(mesh.surface()));
    // Semi-sharp values: the whole mesh is refined ceil(largest) steps (the
    // sharpness read as a float, as Sdc and the library read it) before
    // patches are formed, whatever the isolation would otherwise be.
    const float semi_top = static_cast<float>(std::max(tags.crease_semi_sharp_max, tags.semi_sharp_max));
    std::string why;
    if (semi_top > 0) {
        char buf[160];
        const int steps = static_cast<int>(std::ceil(semi_top));
        std::snprintf(buf, sizeof buf, " (semi-sharp values, largest sharpness %g, need %d step%s)",
                      static_cast<double>(semi_top), steps, steps == 1 ? "" : "s");
        why = buf;
    }
    std::printf("isolation level (plain Catmull-Clark steps before patching): %d%s\n",
                ccs_surface_isolation_level(mesh.surface()), why.c_str());
    std::printf("surface memory: %zu bytes (bound %zu)\n", mesh.surface_bytes(), mesh.bound_bytes());
    std::printf("euler characteristic: %lld\n",
                static_cast<long long>(o.vertex_count - unused) - static_cast<long long>(edges.size()) +
                    o.face_count);
    return kExitOk;
}

}  // namespace ccs_cli
