// Suite 'cli': `ccsmooth curvature` (curvature growth along rays towards
// extraordinary points).
//   1. On examples/ev_cage.obj (valences 3, 5, 6, 7, 8, 12), levels 1..40:
//      - tuned: the growth per level of max |K| and max |H| over levels
//        30..40, (max(40)/max(30))^(1/10), is within 1 +- 2e-3 at every
//        extraordinary vertex; for n >= 5 so is every single step 30->31 ..
//        39->40. For n = 3 the single steps settle more slowly (docs/tuned.md: the
//        fixed eigenvalue 1/8 against lambda1^2 = 0.1445, rate 0.865 per
//        level): checked that each step's |growth - 1| shrinks by a factor
//        in [0.80, 0.93] and is below 1e-3 at 39->40.
//      - cc and paper (default delta*): growth of max |K| over 30..40 above
//        1 + 2e-3 at every vertex of valence >= 5 (curvature diverges); cc at
//        n = 3 below 1 - 2e-3 (a flat point).
//   2. The CSV's values at levels 1..6 against an independent computation
//      in the test: the same documented samples, curvature from
//      ccs_surface_evaluate's derivatives through the fundamental forms
//      (accurate at shallow levels), relative 1e-7.
//   3. --vertex gives the same rows as the full run; n-gon centres of a
//      pentagonal prism (corner (1,1) of every sub-face) are bounded with
//      tuned; a mesh without extraordinary points gives the header only;
//      bad arguments are usage errors.
//   4. Open meshes: boundary vertices of other than two faces and corners
//      (tagged, or of one face under edge-and-corner when asked for) are
//      targets named boundary / corner, without delta (the plain rules
//      apply there, so cc and tuned give the same rows).
// Usage: test_cli_ray_curvature PATH/TO/ccsmooth
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "ccsmooth.h"
#include "cli_test_util.h"
#include "surface_loader.h"

using namespace clitest;

namespace {

std::string g_tool;

struct Row {
    std::string scheme, delta, target;
    int index = 0, valence = 0, level = 0;
    double K = 0, H = 0;
};

// (target, index) -> rows by level (1-based, rows[0] unused).
using Table = std::map<std::pair<std::string, int>, std::vector<Row>>;

bool parse_csv(const std::string &text, Table &t, std::string &why)
{
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line) ||
        line != "scheme,delta,target,index,valence,level,max_abs_K,max_abs_H,growth_K,growth_H,samples") {
        why = "bad header: " + line;
        return false;
    }
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::vector<std::string> f;
        std::string cell;
        std::istringstream ls(line);
        while (std::getline(ls, cell, ',')) f.push_back(cell);
        if (line.back() == ',') f.push_back("");
        if (f.size() != 11) {
            why = "bad row: " + line;
            return false;
        }
        Row r;
        r.scheme = f[0];
        r.delta = f[1];
        r.target = f[2];
        r.index = std::atoi(f[3].c_str());
        r.valence = std::atoi(f[4].c_str());
        r.level = std::atoi(f[5].c_str());
        r.K = std::strtod(f[6].c_str(), nullptr);
        r.H = std::strtod(f[7].c_str(), nullptr);
        std::vector<Row> &v = t[{r.target, r.index}];
        if (v.empty()) v.resize(1);
        if (static_cast<int>(v.size()) != r.level) {
            why = "levels out of order: " + line;
            return false;
        }
        // The growth columns are the ratio of the values.
        if (r.level > 1) {
            double gk = std::strtod(f[8].c_str(), nullptr), gh = std::strtod(f[9].c_str(), nullptr);
            if (std::fabs(gk - r.K / v.back().K) > 1e-11 * (1 + gk) ||
                std::fabs(gh - r.H / v.back().H) > 1e-11 * (1 + gh)) {
                why = "growth column is not the ratio: " + line;
                return false;
            }
        } else if (!f[8].empty() || !f[9].empty()) {
            why = "growth at level 1: " + line;
            return false;
        }
        v.push_back(r);
    }
    return true;
}

Table run_table(const std::vector<std::string> &args)
{
    std::vector<std::string> argv = {g_tool, "curvature"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back("--quiet");
    RunResult r = run(argv);
    CHECK_MSG(r.status == 0, "curvature %s: exit %d: %s", args[0].c_str(), r.status, r.err.c_str());
    CHECK_MSG(r.err.empty(), "--quiet printed: %s", r.err.c_str());
    Table t;
    std::string why;
    CHECK_MSG(parse_csv(r.out, t, why), "%s", why.c_str());
    return t;
}

double geo_growth(const std::vector<Row> &v, int from, int to, bool K)
{
    double a = K ? v[static_cast<size_t>(from)].K : v[static_cast<size_t>(from)].H;
    double b = K ? v[static_cast<size_t>(to)].K : v[static_cast<size_t>(to)].H;
    return std::pow(b / a, 1.0 / (to - from));
}

double step(const std::vector<Row> &v, int m, bool K)
{
    return K ? v[static_cast<size_t>(m)].K / v[static_cast<size_t>(m - 1)].K
             : v[static_cast<size_t>(m)].H / v[static_cast<size_t>(m - 1)].H;
}

void check_growth(const std::string &mesh)
{
    Table tuned = run_table({mesh, "--scheme", "tuned"});
    Table cc = run_table({mesh, "--scheme", "cc"});
    Table paper = run_table({mesh, "--scheme", "paper"});
    std::map<int, int> valences;
    std::map<int, double> worst_tuned, worst_step;
    for (const auto &kv : tuned) {
        const std::vector<Row> &v = kv.second;
        CHECK_MSG(v.size() == 41, "%s %d: %zu levels", kv.first.first.c_str(), kv.first.second, v.size() - 1);
        if (v.size() != 41) continue;
        const int n = v[1].valence;
        ++valences[n];
        CHECK(v[1].scheme == "tuned" && v[1].delta.empty());
        for (int K = 0; K < 2; ++K) {
            double g = geo_growth(v, 30, 40, K);
            worst_tuned[n] = std::max(worst_tuned[n], std::fabs(g - 1));
            CHECK_MSG(std::fabs(g - 1) <= 2e-3, "tuned: vertex %d (valence %d): %s growth %.6f over 30..40",
                      kv.first.second, n, K ? "K" : "H", g);
            double prev = 0;
            for (int m = 31; m <= 40; ++m) {
                double d = std::fabs(step(v, m, K) - 1);
                worst_step[n] = std::max(worst_step[n], d);
                if (n >= 5) {
                    CHECK_MSG(d <= 2e-3, "tuned: vertex %d (valence %d): %s growth %.6f at level %d",
                              kv.first.second, n, K ? "K" : "H", step(v, m, K), m);
                } else if (m > 31) {
                    double rate = d / prev;
                    CHECK_MSG(rate >= 0.80 && rate <= 0.93,
                              "tuned: vertex %d (valence 3): %s |growth-1| %.3g after %.3g at level %d (rate %.3f)",
                              kv.first.second, K ? "K" : "H", d, prev, m, rate);
                }
                prev = d;
            }
            if (n < 5)
                CHECK_MSG(prev <= 1e-3, "tuned: vertex %d (valence 3): %s growth %.6f at level 40", kv.first.second,
                          K ? "K" : "H", step(v, 40, K));
        }
    }
    for (const auto &w : worst_tuned)
        std::printf("  tuned, valence %d (%d vertices): max |growth-1| over 30..40 %.2e, single steps %.2e\n",
                    w.first, valences[w.first], w.second, worst_step[w.first]);
    CHECK_MSG(valences.size() >= 4 && valences.count(3) && valences.count(5) && valences.count(6) &&
                  valences.count(8),
              "%s: valences 3, 5, 6, 8 expected", mesh.c_str());
    for (const Table *t : {&cc, &paper}) {
        std::map<int, double> least;
        for (const auto &kv : *t) {
            const std::vector<Row> &v = kv.second;
            if (v.size() != 41) continue;
            const int n = v[1].valence;
            double g = geo_growth(v, 30, 40, true);
            if (!least.count(n)) least[n] = g;
            least[n] = n >= 5 ? std::min(least[n], g) : std::max(least[n], g);
            if (n >= 5)
                CHECK_MSG(g > 1 + 2e-3, "%s: vertex %d (valence %d): K growth %.6f should diverge",
                          v[1].scheme.c_str(), kv.first.second, n, g);
            else if (t == &cc)
                CHECK_MSG(g < 1 - 2e-3, "cc: vertex %d (valence 3): K growth %.6f (flat point expected)",
                          kv.first.second, g);
        }
        for (const auto &l : least)
            std::printf("  %s, valence %d: K growth over 30..40 %s %.4f\n", t == &cc ? "cc" : "paper", l.first,
                        l.first >= 5 ? ">=" : "<=", l.second);
    }
}

double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The documented samples, written again here: in every ptex face around
// vertex v (corner k of a quad), 8 rays at (j + 1/2)/8 * 90 degrees from the
// face's first side at that corner, 4 distances 2^-m * 2^(i/4) (max norm).
void check_values(const std::string &mesh_path, int vertex, const std::vector<Row> &rows)
{
    ccs_cli::LoadedMesh mesh;
    std::string err;
    ccs_cli::SchemeChoice s;
    s.use_default = false;
    s.scheme = {ccs_rule_tuned, 0.0};
    CHECK_MSG(mesh.load(mesh_path, err) && mesh.build(s, err), "%s", err.c_str());
    const ccs_obj &o = mesh.obj();
    std::vector<std::pair<int, int>> corners;  // (ptex face, quad corner)
    for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f], ++f)
        for (int k = 0; k < 4; ++k)
            if (o.face_vertices[at + k] == vertex) corners.push_back({ccs_surface_ptex_first(mesh.surface(), f), k});
    CHECK(static_cast<int>(corners.size()) == rows[1].valence);
    double worst = 0;
    for (int m = 1; m <= 6; ++m) {
        std::vector<ccs_sample> q;
        for (const auto &c : corners)
            for (int j = 0; j < 8; ++j) {
                double a = std::atan(1.0) * 2 * (j + 0.5) / 8;
                double dx = std::cos(a) / std::max(std::cos(a), std::sin(a));
                double dy = std::sin(a) / std::max(std::cos(a), std::sin(a));
                for (int i = 0; i < 4; ++i) {
                    double r = std::pow(2.0, -m + i / 4.0), x = r * dx, y = r * dy;
                    double u = (c.second == 1 || c.second == 2) ? 1 - x : x;
                    double v = (c.second >= 2) ? 1 - y : y;
                    q.push_back({c.first, u, v});
                }
            }
        std::vector<double> D(18 * q.size()), N(3 * q.size());
        ccs_outputs out;
        std::memset(&out, 0, sizeof out);
        out.Su = &D[0];
        out.Sv = &D[3 * q.size()];
        out.Suu = &D[6 * q.size()];
        out.Suv = &D[9 * q.size()];
        out.Svv = &D[12 * q.size()];
        out.N = N.data();
        ccs_error e;
        CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(mesh.surface(), q.data(), q.size(), &out, &e)));
        double mk = 0, mh = 0;
        for (size_t i = 0; i < q.size(); ++i) {
            const double *su = &out.Su[3 * i], *sv = &out.Sv[3 * i], *n = &N[3 * i];
            double E = dot(su, su), F = dot(su, sv), G = dot(sv, sv);
            double L = dot(&out.Suu[3 * i], n), M = dot(&out.Suv[3 * i], n), NN = dot(&out.Svv[3 * i], n);
            double det = E * G - F * F;
            mk = std::max(mk, std::fabs((L * NN - M * M) / det));
            mh = std::max(mh, std::fabs((E * NN - 2 * F * M + G * L) / (2 * det)));
        }
        double dk = std::fabs(mk - rows[static_cast<size_t>(m)].K) / mk;
        double dh = std::fabs(mh - rows[static_cast<size_t>(m)].H) / mh;
        worst = std::max(worst, std::max(dk, dh));
    }
    std::printf("  vertex %d (valence %d): levels 1..6 against fundamental forms: relative %.2e\n", vertex,
                rows[1].valence, worst);
    CHECK_MSG(worst < 1e-7, "vertex %d: CSV differs from the fundamental forms by %.3g", vertex, worst);
}

std::string pentagonal_prism()
{
    std::string s = "# pentagonal prism\n";
    char line[96];
    for (int z = 0; z < 2; ++z)
        for (int i = 0; i < 5; ++i) {
            double a = 2 * 3.14159265358979323846 * (i + 0.1 * (i % 2)) / 5;
            std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", std::cos(a), std::sin(a) * 0.9,
                          z ? 0.8 + 0.05 * i : -0.8);
            s += line;
        }
    s += "f 5 4 3 2 1\nf 6 7 8 9 10\n";
    for (int i = 0; i < 5; ++i) {
        int a = i + 1, b = (i + 1) % 5 + 1;
        s += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(b + 5) + " " +
             std::to_string(a + 5) + "\n";
    }
    return s;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    g_tool = argv[1];
    const std::string cage = source_path("examples/ev_cage.obj");
    check_growth(cage);

    // 2. Values, and --vertex against the full run (one vertex per valence).
    Table all = run_table({cage, "--scheme", "tuned", "--levels", "6"});
    std::map<int, int> seen;
    for (const auto &kv : all) {
        int n = kv.second[1].valence;
        if (kv.first.first != "vertex" || seen.count(n)) continue;
        seen[n] = kv.first.second;
        check_values(cage, kv.first.second, kv.second);
        Table one = run_table({cage, "--scheme", "tuned", "--levels", "6", "--vertex", std::to_string(kv.first.second)});
        CHECK(one.size() == 1 && one.begin()->first == kv.first);
        if (one.size() == 1)
            for (int m = 1; m <= 6; ++m)
                CHECK(one.begin()->second[static_cast<size_t>(m)].K == kv.second[static_cast<size_t>(m)].K &&
                      one.begin()->second[static_cast<size_t>(m)].H == kv.second[static_cast<size_t>(m)].H);
    }

    // 3. n-gon centres: the pentagons of a prism (and its valence-3 corners).
    TempDir dir;
    const std::string prism = dir / "prism.obj";
    write_file(prism, pentagonal_prism());
    Table pt = run_table({prism, "--scheme", "tuned"});
    int centres = 0;
    for (const auto &kv : pt) {
        const std::vector<Row> &v = kv.second;
        if (kv.first.first == "centre") {
            ++centres;
            CHECK(v[1].valence == 5);
        }
        for (int K = 0; K < 2; ++K) {
            double g = geo_growth(v, 30, 40, K);
            CHECK_MSG(std::fabs(g - 1) <= 2e-3, "prism %s %d: %s growth %.6f", kv.first.first.c_str(),
                      kv.first.second, K ? "K" : "H", g);
        }
    }
    CHECK_MSG(centres == 2 && pt.size() == 12, "prism: %d centres, %zu points", centres, pt.size());
    Table pc = run_table({prism, "--scheme", "cc", "--centre", "0"});
    CHECK(pc.size() == 1);
    if (pc.size() == 1) {
        double g = geo_growth(pc.begin()->second, 30, 40, true);
        std::printf("  prism centre of face 0: cc K growth %.4f\n", g);
        CHECK_MSG(g > 1 + 2e-3, "cc pentagon centre K growth %.6f", g);
    }

    // No extraordinary points: the header alone.
    RunResult torus = run({g_tool, "curvature", data_mesh("catmark_torus")});
    CHECK_MSG(torus.status == 0 && torus.out.find('\n') == torus.out.size() - 1 && contains(torus.err, "no extraordinary"),
              "torus: exit %d: %s / %s", torus.status, torus.out.c_str(), torus.err.c_str());

    // 4. Open meshes. catmark_flap (4 boundary vertices of one face, 4 of
    // two): regular with edge-and-corner (no targets); with edge-only the
    // one-face vertices are boundary extraordinary points; --vertex 0 is a
    // corner. Boundary points follow the plain rules whatever the scheme:
    // same rows for cc and tuned, no delta.
    {
        RunResult flap = run({g_tool, "curvature", data_mesh("catmark_flap")});
        CHECK_MSG(flap.status == 0 && flap.out.find('\n') == flap.out.size() - 1 &&
                      contains(flap.err, "no extraordinary points"),
                  "flap: exit %d: %s / %s", flap.status, flap.out.c_str(), flap.err.c_str());
        Table eo = run_table({data_mesh("catmark_flap"), "--boundary", "edge-only", "--levels", "12"});
        CHECK_MSG(eo.size() == 4, "flap edge-only: %zu targets", eo.size());
        for (const auto &kv : eo) {
            const Row &r = kv.second[1];
            CHECK_MSG(kv.first.first == "boundary" && r.valence == 1 && r.delta.empty() && kv.second.size() == 13,
                      "flap edge-only %s %d: valence %d, delta '%s'", kv.first.first.c_str(), kv.first.second,
                      r.valence, r.delta.c_str());
        }
        Table c0 = run_table({data_mesh("catmark_flap"), "--vertex", "0", "--levels", "12"});
        CHECK_MSG(c0.size() == 1 && c0.count({"corner", 0}) && c0.begin()->second[1].valence == 1,
                  "flap --vertex 0: %zu targets", c0.size());

        // catmark_xord_boundary: boundary vertices of 3..6 faces.
        Table xc = run_table({data_mesh("catmark_xord_boundary"), "--scheme", "cc", "--levels", "20"});
        Table xt = run_table({data_mesh("catmark_xord_boundary"), "--scheme", "tuned", "--levels", "20"});
        std::map<int, int> faces;
        for (const auto &kv : xc) {
            const std::vector<Row> &v = kv.second;
            CHECK(kv.first.first == "boundary" && v[1].delta.empty());
            ++faces[v[1].valence];
            const auto it = xt.find(kv.first);
            bool same = it != xt.end() && it->second.size() == v.size();
            for (size_t m = 1; same && m < v.size(); ++m)
                same = v[m].K == it->second[m].K && v[m].H == it->second[m].H;
            CHECK_MSG(same, "xord_boundary %d: cc and tuned rows differ", kv.first.second);
            std::printf("  xord_boundary vertex %d (%d faces): growth per level 10..20 |K| %.4f, |H| %.4f\n",
                        kv.first.second, v[1].valence, geo_growth(v, 10, 20, true), geo_growth(v, 10, 20, false));
        }
        CHECK_MSG(xc.size() == xt.size() && faces[3] == 1 && faces[4] == 1 && faces[5] == 1 && faces[6] == 1,
                  "xord_boundary: %zu targets", xc.size());

        // The holed grid: an interior corner, a tagged boundary corner of
        // two faces, the hole's corners (three faces), boundary vertices of
        // three faces next to the split quad and the hexagon, and the
        // n-gon centres.
        const std::string holed = dir / "holed.obj";
        write_file(holed, holed_grid_obj());
        Table h = run_table({holed, "--levels", "10"});
        int corners = 0, boundary3 = 0, centres = 0;
        for (const auto &kv : h) {
            const Row &r = kv.second[1];
            if (kv.first.first == "corner") ++corners;
            if (kv.first.first == "boundary" && r.valence == 3) ++boundary3;
            if (kv.first.first == "centre") ++centres;
            CHECK_MSG(kv.first.first == "centre" || kv.first.first == "vertex" || r.delta.empty(),
                      "holed %s %d: delta '%s'", kv.first.first.c_str(), kv.first.second, r.delta.c_str());
        }
        CHECK_MSG(h.count({"corner", 8}) && h.at({"corner", 8})[1].valence == 4 && h.count({"corner", 45}) &&
                      h.at({"corner", 45})[1].valence == 2 && corners == 2 && centres == 4 && boundary3 >= 4,
                  "holed grid: %zu targets, %d corners, %d boundary of 3 faces, %d centres", h.size(), corners,
                  boundary3, centres);
    }

    // Errors.
    struct Bad {
        std::vector<std::string> args;
        int status;
        const char *message;
    } bad[] = {
        {{cage, "--levels", "0"}, 2, "--levels"},
        {{cage, "--levels", "51"}, 2, "--levels"},
        {{cage, "--vertex", "-1"}, 2, "--vertex"},
        {{cage, "--vertex", "1", "--centre", "0"}, 2, "exclude"},
        {{cage, "--scheme", "tuned", "--delta", "0.5"}, 2, "--delta"},
        {{cage, "--rays", "x"}, 2, "--rays"},
        {{}, 2, "no input"},
        {{cage, "--vertex", "100000"}, 1, "out of range"},
        {{cage, "--centre", "0"}, 1, "a quad"},
        {{dir / "missing.obj"}, 1, "No such file"},
        {{data_mesh("catmark_nonman_edge100")}, 1, "non_manifold_edge"},
        {{cage, "--boundary", "none"}, 2, "--boundary"},
    };
    for (const Bad &b : bad) {
        std::vector<std::string> argv = {g_tool, "curvature"};
        argv.insert(argv.end(), b.args.begin(), b.args.end());
        RunResult r = run(argv);
        CHECK_MSG(r.status == b.status && contains(r.err, b.message), "curvature %s: exit %d: %s",
                  b.args.empty() ? "" : b.args.back().c_str(), r.status, r.err.c_str());
    }
    return TEST_RESULT();
}
