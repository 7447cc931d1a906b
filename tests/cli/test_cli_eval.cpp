// Suite 'cli': `ccsmooth eval` round trip. Random and corner samples go
// through the tool; its %.17g output must parse back to exactly the doubles
// ccs_surface_evaluate gives in-process. Bad lines name their line number.
// Open meshes also round-trip (both --boundary modes, and as tagged), and
// their boundary samples are the cubic B-spline of the boundary polygon:
// (V0 + 23 V1 + 23 V2 + V3) / 48 at the middle of an edge V1 V2, derivative
// (V3 - V0 + 5 (V2 - V1)) / 8, (E_prev + 4 V + E_next) / 6 at a vertex of
// two faces, V itself at a corner (edge-and-corner, one face).
// Usage: test_cli_eval PATH/TO/ccsmooth
#include <cmath>
#include <cstring>
#include <sstream>

#include "ccsmooth.h"
#include "cli_test_util.h"
#include "surface_loader.h"

using namespace clitest;

namespace {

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

void round_trip(const std::string &tool, const std::string &mesh_path, const std::vector<std::string> &scheme_args,
                const ccs_cli::SchemeChoice &scheme)
{
    ccs_cli::LoadedMesh mesh;
    std::string err;
    if (!mesh.load(mesh_path, err, boundary_of(scheme_args)) || !mesh.build(scheme, err)) {
        CHECK_MSG(false, "%s", err.c_str());
        return;
    }
    const int faces = ccs_surface_ptex_face_count(mesh.surface());
    tu_rng rng = {0x9e3779b97f4a7c15ull};
    std::vector<ccs_sample> s;
    std::string in = "# samples\n\n";
    for (int f = 0; f < faces; ++f) {
        const double corners[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
        for (const auto &c : corners) s.push_back({f, c[0], c[1]});
        for (int k = 0; k < 8; ++k) s.push_back({f, tu_uniform(&rng), tu_uniform(&rng)});
        s.push_back({f, 1e-300, 3e-17});
    }
    char line[128];
    for (const ccs_sample &x : s) {
        std::snprintf(line, sizeof line, "%d %.17g %.17g\n", x.face, x.u, x.v);
        in += line;
    }
    std::vector<std::string> argv = {tool, "eval", mesh_path};
    argv.insert(argv.end(), scheme_args.begin(), scheme_args.end());
    RunResult r = run(argv, in);
    CHECK_MSG(r.status == 0, "eval exit %d: %s", r.status, r.err.c_str());
    std::vector<double> P(3 * s.size()), Su(3 * s.size()), Sv(3 * s.size());
    ccs_outputs o;
    std::memset(&o, 0, sizeof o);
    o.P = P.data();
    o.Su = Su.data();
    o.Sv = Sv.data();
    ccs_error e;
    std::memset(&e, 0, sizeof e);
    CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(mesh.surface(), s.data(), s.size(), &o, &e)));
    std::istringstream out(r.out);
    size_t lines = 0, mismatches = 0;
    std::string l;
    while (std::getline(out, l)) {
        std::istringstream ls(l);
        double v[9];
        int n = 0;
        while (n < 9 && ls >> v[n]) ++n;
        if (n != 9 || lines >= s.size()) { ++mismatches; ++lines; continue; }
        for (int c = 0; c < 3; ++c)
            if (v[c] != P[3 * lines + static_cast<size_t>(c)] || v[3 + c] != Su[3 * lines + static_cast<size_t>(c)] ||
                v[6 + c] != Sv[3 * lines + static_cast<size_t>(c)])
                ++mismatches;
        ++lines;
    }
    CHECK_MSG(lines == s.size(), "%s: %zu lines for %zu samples", mesh_path.c_str(), lines, s.size());
    CHECK_MSG(mismatches == 0, "%s: %zu values differ from ccs_surface_evaluate", mesh_path.c_str(), mismatches);
    std::printf("  %s: %zu samples round-tripped exactly\n", mesh_path.c_str(), lines);
}

// P, Su, Sv of one sample through the tool.
bool eval_tool(const std::string &tool, const std::string &mesh, const std::vector<std::string> &args, int face,
               double u, double v, double out[9])
{
    std::vector<std::string> argv = {tool, "eval", mesh};
    argv.insert(argv.end(), args.begin(), args.end());
    char line[96];
    std::snprintf(line, sizeof line, "%d %.17g %.17g\n", face, u, v);
    RunResult r = run(argv, line);
    std::istringstream in(r.out);
    int n = 0;
    while (n < 9 && in >> out[n]) ++n;
    CHECK_MSG(r.status == 0 && n == 9, "eval %s face %d (%g, %g): exit %d: %s", mesh.c_str(), face, u, v, r.status,
              r.err.c_str());
    return r.status == 0 && n == 9;
}

double dist(const double *a, const double *b)
{
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Boundary samples of the holed grid (tests/cli/cli_test_util.h) against
// the B-spline of the boundary polygon, in both modes.
void boundary_samples(const std::string &tool, const std::string &holed)
{
    ccs_obj o;
    char msg[256];
    CHECK(ccs_obj_load(holed.c_str(), &o, msg, sizeof msg) == 0);
    ccs_cli::LoadedMesh mesh;
    std::string err;
    CHECK_MSG(mesh.load(holed, err) && mesh.build(ccs_cli::SchemeChoice(), err), "%s", err.c_str());
    auto V = [&](int i, int j) { return &o.positions[3 * static_cast<size_t>(j * 7 + i)]; };
    // Input face 3 is the quad (2,0) (3,0) (3,1) (2,1); face 0 the triangle
    // (0,0) (1,0) (0,1).
    const int quad = ccs_surface_ptex_first(mesh.surface(), 3), tri = ccs_surface_ptex_first(mesh.surface(), 0);
    for (const char *mode : {"edge-and-corner", "edge-only"}) {
        const std::vector<std::string> args = {"--boundary", mode};
        const bool ec = std::string(mode) == "edge-and-corner";
        double r[9], want[3], dwant[3];
        // Middle of boundary edge (2,0)-(3,0), between boundary vertices of
        // two faces: u runs along it.
        if (eval_tool(tool, holed, args, quad, 0.5, 0, r)) {
            for (int c = 0; c < 3; ++c) {
                want[c] = (V(1, 0)[c] + 23 * V(2, 0)[c] + 23 * V(3, 0)[c] + V(4, 0)[c]) / 48;
                dwant[c] = (V(4, 0)[c] - V(1, 0)[c] + 5 * (V(3, 0)[c] - V(2, 0)[c])) / 8;
            }
            CHECK_MSG(dist(r, want) < 1e-13 && dist(r + 3, dwant) < 1e-12,
                      "%s: edge middle P off by %.3g, Su by %.3g", mode, dist(r, want), dist(r + 3, dwant));
            std::printf("  holed grid, %s: boundary edge middle (V0 + 23 V1 + 23 V2 + V3)/48 to %.2g, Su to %.2g\n",
                        mode, dist(r, want), dist(r + 3, dwant));
        }
        // Vertex (3,0), two faces: corner (1,0) of the quad.
        if (eval_tool(tool, holed, args, quad, 1, 0, r)) {
            for (int c = 0; c < 3; ++c) want[c] = (V(2, 0)[c] + 4 * V(3, 0)[c] + V(4, 0)[c]) / 6;
            CHECK_MSG(dist(r, want) < 1e-13, "%s: boundary vertex off by %.3g", mode, dist(r, want));
        }
        // Vertex (0,0), one face (the triangle): interpolated by
        // edge-and-corner, else (E_prev + 4 V + E_next) / 6 like the others.
        if (eval_tool(tool, holed, args, tri, 0, 0, r)) {
            for (int c = 0; c < 3; ++c)
                want[c] = ec ? V(0, 0)[c] : (V(0, 1)[c] + 4 * V(0, 0)[c] + V(1, 0)[c]) / 6;
            CHECK_MSG(dist(r, want) < 1e-13, "%s: one-face vertex off by %.3g", mode, dist(r, want));
            std::printf("  holed grid, %s: one-face vertex %s to %.2g\n", mode,
                        ec ? "= V" : "= (E_prev + 4 V + E_next)/6", dist(r, want));
        }
        // Middle of the triangle's edge (0,0)-(1,0) (sub-face 0, u = 1 is
        // the edge midpoint): the phantom point 2 V0 - V1 at the corner.
        if (eval_tool(tool, holed, args, tri, 1, 0, r)) {
            for (int c = 0; c < 3; ++c) {
                double p = ec ? 2 * V(0, 0)[c] - V(1, 0)[c] : V(0, 1)[c];
                want[c] = (p + 23 * V(0, 0)[c] + 23 * V(1, 0)[c] + V(2, 0)[c]) / 48;
            }
            CHECK_MSG(dist(r, want) < 1e-13, "%s: triangle edge middle off by %.3g", mode, dist(r, want));
        }
        // The tagged vertices (3,6) (boundary, two faces) and (1,1) (inside)
        // stay put in both modes, seen from every face around them.
        for (int tagged : {45, 8}) {
            int seen = 0;
            for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f], ++f)
                for (int k = 0; k < o.face_sizes[f]; ++k) {
                    if (o.face_vertices[at + k] != tagged) continue;
                    const double uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                    const int first = ccs_surface_ptex_first(mesh.surface(), f);
                    const bool q = o.face_sizes[f] == 4;
                    if (!eval_tool(tool, holed, args, q ? first : first + k, q ? uv[k][0] : 0, q ? uv[k][1] : 0, r))
                        continue;
                    ++seen;
                    const double *x = &o.positions[3 * tagged];
                    CHECK_MSG(dist(r, x) < 1e-13, "%s: tagged vertex %d off by %.3g in face %d", mode, tagged,
                              dist(r, x), f);
                }
            CHECK_MSG(seen == (tagged == 45 ? 2 : 4), "%s: vertex %d in %d faces", mode, tagged, seen);
        }
    }
    ccs_obj_free(&o);
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    const std::string tool = argv[1];
    ccs_cli::SchemeChoice def, cc, half, tuned;
    cc.use_default = false;
    cc.scheme = {ccs_rule_catmull_clark, 1.0};
    half.use_default = false;
    half.scheme = {ccs_rule_paper, 0.5};
    tuned.use_default = false;
    tuned.scheme = {ccs_rule_tuned, 0.0};
    round_trip(tool, source_path("examples/cage.obj"), {}, def);
    round_trip(tool, data_mesh("catmark_pyramid"), {"--scheme", "cc"}, cc);
    round_trip(tool, data_mesh("catmark_toroidal_tet"), {"--delta", "0.5"}, half);
    round_trip(tool, source_path("examples/cage.obj"), {"--scheme", "tuned"}, tuned);
    round_trip(tool, data_mesh("catmark_righthanded"), {"--scheme", "tuned"}, tuned);
    // Open meshes.
    TempDir dir;
    const std::string holed = dir / "holed.obj";
    write_file(holed, holed_grid_obj());
    round_trip(tool, holed, {}, def);
    round_trip(tool, holed, {"--boundary", "edge-only", "--scheme", "tuned"}, tuned);
    round_trip(tool, data_mesh("catmark_edgeonly"), {}, def);
    round_trip(tool, data_mesh("catmark_xord_boundary"), {"--boundary", "edge-only", "--scheme", "cc"}, cc);
    round_trip(tool, data_mesh("catmark_nonquads"), {"--boundary", "edge-and-corner"}, def);
    boundary_samples(tool, holed);

    const std::string cage = source_path("examples/cage.obj");
    struct Bad {
        const char *input, *message;
    } bad[] = {
        {"0 0.5 0.5\n1 0.5\n", "<stdin>:2: expected 'face u v': no v"},
        {"0 0.5 0.5\n\n# c\n100000 0.5 0.5\n", "<stdin>:4: face 100000 out of range"},
        {"x y z\n", "<stdin>:1: expected 'face u v'"},
        {"0 1.5 0\n", "<stdin>:1: (u, v) = (1.5, 0) outside"},
        {"0 nan 0\n", "<stdin>:1:"},
        {"-1 0 0\n", "<stdin>:1: face index -1"},
        {"0 0 0 extra\n", "<stdin>:1: trailing text"},
    };
    for (const Bad &b : bad) {
        RunResult r = run({tool, "eval", cage}, b.input);
        CHECK_MSG(r.status == 1 && contains(r.err, b.message), "eval '%s': exit %d, stderr %s", b.input, r.status,
                  r.err.c_str());
    }
    RunResult empty = run({tool, "eval", cage}, "");
    CHECK(empty.status == 0 && empty.out.empty());
    return TEST_RESULT();
}
