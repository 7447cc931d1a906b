// Suite 'cli': `ccsmooth eval` round trip. Random and corner samples go
// through the tool; its %.17g output must parse back to exactly the doubles
// ccs_surface_evaluate gives in-process. Bad lines name their line number.
// Usage: test_cli_eval PATH/TO/ccsmooth
#include <cstring>
#include <sstream>

#include "ccsmooth.h"
#include "cli_test_util.h"
#include "surface_loader.h"

using namespace clitest;

namespace {

void round_trip(const std::string &tool, const std::string &mesh_path, const std::vector<std::string> &scheme_args,
                const ccs_cli::SchemeChoice &scheme)
{
    ccs_cli::LoadedMesh mesh;
    std::string err;
    if (!mesh.load(mesh_path, err) || !mesh.build(scheme, err)) {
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
    round_trip(tool, shared_mesh("catmark_pyramid"), {"--scheme", "cc"}, cc);
    round_trip(tool, shared_mesh("catmark_toroidal_tet"), {"--delta", "0.5"}, half);
    round_trip(tool, source_path("examples/cage.obj"), {"--scheme", "tuned"}, tuned);
    round_trip(tool, shared_mesh("catmark_righthanded"), {"--scheme", "tuned"}, tuned);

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
